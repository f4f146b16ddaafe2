"""Which files are case files: the folders searched, the folders skipped, and the package cover.

Used by `actions check`, `actions package` and the calculation commands (a folder named on
the command line), below all of them.
"""

from __future__ import annotations

import os
from pathlib import Path

from actions_cli.errors import InputError, Problem

SKIPPED_FOLDERS = frozenset({"node_modules", "venv", "__pycache__", "site-packages"})
"""Folders never searched for case files (besides hidden ones and virtual environments)."""


def _skipped(folder: Path) -> bool:
    """A hidden folder, a virtual environment (has pyvenv.cfg) or a package folder."""
    return folder.name.startswith(".") or folder.name in SKIPPED_FOLDERS or (folder / "pyvenv.cfg").exists()


PACKAGE_FILE = "package.yaml"
"""The cover of a calculation package (`actions package`): not a case file."""


def _case_files(folder: Path, with_package: bool = False) -> list[Path]:
    """*.yaml and *.yml files under ``folder``, not entering skipped folders (see _skipped);
    a package.yaml only ``with_package``."""
    found = []
    for root, dirs, files in os.walk(folder):  # symbolic links to folders are not followed
        dirs[:] = sorted(d for d in dirs if not _skipped(Path(root) / d))
        found.extend(
            Path(root) / f
            for f in sorted(files)
            if Path(f).suffix in (".yaml", ".yml") and not f.startswith(".") and (with_package or f != PACKAGE_FILE)
        )
    return found


def discover(paths: list[Path], with_package: bool = False) -> tuple[list[Path], list[Problem]]:
    """Case files under the given paths, sorted, each once; and the paths that do not exist.

    A folder named explicitly is searched even if it would be skipped inside another one; a
    file named explicitly is read whatever its name (the loader refuses what is not a file).
    A package.yaml inside a folder is not a case file: it is returned only ``with_package``.
    """
    found: list[Path] = []
    problems = []
    for p in paths:
        if p.is_dir():
            found.extend(_case_files(p, with_package))
        elif p.exists() or p.is_symlink():
            found.append(p)
        else:
            problems.append(Problem(str(p), None, "", "no such file or folder"))
    unique = list(dict.fromkeys(found))
    if not unique and not problems:
        raise InputError([Problem(", ".join(map(str, paths)), None, "", "no case files (*.yaml, *.yml) found")])
    return unique, problems
