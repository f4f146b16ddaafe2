"""A package whose cases miss expectations says so: appendix B lists every unmet expectation
(file, case, key, expected, got), and the cover and the summary say "N of M expectations not
met"."""

from __future__ import annotations

import re
import shutil

from conftest import EXAMPLES, pdf_page_texts

from actions_cli import package


def _folder(tmp_path):
    folder = tmp_path / "job"
    folder.mkdir()
    for rel in ("impact/section4-hard-projectile.yaml", "seismic/paper-table-1.yaml"):
        shutil.copy(EXAMPLES / rel, folder / rel.split("/")[1])
    impact = folder / "section4-hard-projectile.yaml"
    text = impact.read_text(encoding="utf-8")
    impact.write_text(re.sub(r"reaction_force: [^\n]+", "reaction_force: 5 kN ± 1%", text, count=1), encoding="utf-8")
    seismic = folder / "paper-table-1.yaml"
    text = seismic.read_text(encoding="utf-8")
    seismic.write_text(re.sub(r"c1: [^\n]+", "c1: 0.5 g0 ± 1%", text, count=1), encoding="utf-8")
    return folder


def test_every_unmet_expectation_is_listed_and_counted(tmp_path):
    folder = _folder(tmp_path)
    built = package.build([folder], tmp_path / "job.html")
    unmet = [o for o in built.outcomes if not o.ok]
    assert {(o.key, o.expected) for o in unmet} >= {("reaction_force", "5 kN ± 1%")}
    assert any(o.key == "c1" for o in unmet)
    total = len(built.outcomes)
    statement = f"{len(unmet)} of {total} expectations not met (appendix B)"
    assert built.document.not_met_statement == statement
    html = built.content
    cover, rest = html.split('<section class="summary"', 1)
    summary = rest.split('<section class="assumptions"', 1)[0]
    assert statement in cover and statement in summary
    appendix = html.split('id="appendix-b"', 1)[1]
    rows = re.findall(
        r"<tr><td><code>([^<]+)</code></td><td>([^<]+)</td><td><code>([^<]+)</code></td><td>([^<]+)</td><td>([^<]+)</td></tr>",
        appendix,
    )
    assert len(rows) == len(unmet)
    for o in unmet:
        assert (o.file, o.case, o.key, o.expected, o.got) in rows


def test_a_package_meeting_every_expectation_says_nothing_of_unmet_ones(tmp_path):
    folder = tmp_path / "job"
    folder.mkdir()
    shutil.copy(EXAMPLES / "impact" / "section4-hard-projectile.yaml", folder)
    built = package.build([folder], tmp_path / "job.html")
    assert built.document.not_met_statement == ""
    assert "expectations not met" not in built.content and "Expectations not met" not in built.content


def test_the_pdf_package_lists_them_too(tmp_path):
    folder = _folder(tmp_path)
    built = package.build([folder], tmp_path / "job.pdf")
    (tmp_path / "job.pdf").write_bytes(built.content)
    pages = pdf_page_texts(built.content)
    statement = built.document.not_met_statement
    assert statement in pages[0]
    assert any("Summary" in p and statement in p for p in pages[1:4])
    last = "\n".join(pages[-2:])
    assert "Expectations not met" in last and "reaction_force" in last and "5 kN ± 1%" in last
