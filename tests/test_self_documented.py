"""The project documents itself: nothing a user receives cites the team's design note or an
issue tracker's numbers (users have neither); the README and docs/ are the authority."""

from __future__ import annotations

import re

from conftest import ROOT

CITATION = re.compile(r"DESIGN\.md|\b[Ii]ssue [0-9]+")
FOLDERS = ("actions_cli", "tests", "docs", "examples", "templates")


def test_no_file_cites_the_design_note_or_an_issue_number():
    files = [ROOT / "README.md"] + [
        p for folder in FOLDERS for p in (ROOT / folder).rglob("*") if p.suffix in {".py", ".md", ".yaml", ".j2"}
    ]
    found = []
    for path in files:
        if path.name == "test_self_documented.py":
            continue
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            if CITATION.search(line):
                found.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not found, "\n".join(found)


CONFLICT = re.compile(r"^(<{7}|>{7})( |$)|^={7}$")
"""A line git writes into a file whose merge it could not finish."""


def test_no_file_holds_an_unresolved_merge():
    files = [ROOT / "README.md", ROOT / "pyproject.toml"] + [
        p
        for folder in FOLDERS
        for p in (ROOT / folder).rglob("*")
        if p.suffix in {".py", ".md", ".yaml", ".j2", ".css"}
    ]
    found = [
        f"{path.relative_to(ROOT)}:{n}"
        for path in files
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
        if CONFLICT.match(line)
    ]
    assert not found, "unresolved merge markers at " + ", ".join(found)
