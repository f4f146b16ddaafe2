"""Sheet furniture: title block, sign-off, revisions, page-1 summary,
assumptions and limitations, references and "[n] …" citations, in Markdown and HTML alike."""

from __future__ import annotations

import hashlib
import json
import re

import pytest
from conftest import EXAMPLES, ROOT, SECTION4, assert_rejected

from actions_cli.report.render import md_text
from actions_cli.citations import AS1170_4, DOCUMENTS, EN1991_1_7, PAPER, Cite, Ref, Refs
from actions_cli.report.references import References
from actions_cli import commands
from actions_cli.units import format_number

FULL = """\
command: impact
project:
  title: Canopy check
  job: J-1234
  calc_number: C-017
  engineer: A. Designer
  date: 2026-12-01
  checker: B. Checker
  checked_date: 2026-12-03
  approver: C. Approver
  revision: B
  revisions:
    - {rev: A, date: 2026-11-20, description: First issue for comment, by: AD}
    - {rev: B, date: 2026-12-01, description: Issued for construction, by: AD}
cases:
  - name: Light tool
    projectile: {mass: 10 kg, velocity: 10 m/s, restitution: 1.0}
    target: {mass: 100 kg, period: 0.28 s, damping: 0.5 %}
  - name: Heavy tool
    projectile: {mass: 40 kg, velocity: 10 m/s, restitution: 0}
    target: {mass: 100 kg, period: 0.28 s, damping: 0.5 %}
"""


def _sheets(cli, path, out, fmt="md,html"):
    result = cli("impact", path, "-o", out, "--format", fmt)
    assert result.exit_code == 0, result.output
    return (out / f"{path.stem}.md").read_text(encoding="utf-8"), (out / f"{path.stem}.html").read_text(
        encoding="utf-8"
    )


# --------------------------------------------------------------------------- the project: block


def test_new_project_fields_are_validated_with_keyed_errors(tmp_path, cli, case_file):
    text = SECTION4.replace(
        "project: {title: Section 4}",
        "project:\n  calc_number: [1]\n  approver: {a: 1}\n  revisions:\n"
        "    - {rev: A}\n    - {rev: '', description: x, extra: 1}\n    - 5",
    )
    path = case_file(text)
    result = cli("impact", path, "-o", tmp_path / "r")
    assert_rejected(
        result,
        path,
        tmp_path / "r",
        [
            f"{path}:3: project.calc_number: expected text",
            f"{path}:4: project.approver: expected text",
            f"{path}:6: project.revisions[0].description: required key is missing",
            f"{path}:7: project.revisions[1].rev: cannot be empty",
            f"{path}:7: project.revisions[1].extra: unknown key 'extra'",
            f"{path}:8: project.revisions[2]: expected a mapping of keys",
        ],
    )


def test_title_block_sign_off_and_revisions(tmp_path, cli, case_file):
    path = case_file(FULL, "canopy.yaml")
    md, html = _sheets(cli, path, tmp_path / "r")
    sha = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
    assert "| J-1234 | C-017 | — | B | " in md and f"`{sha}`" in md
    assert "| Designed | A. Designer | 2026-12-01 | |" in md
    assert "| Checked | B. Checker | 2026-12-03 | |" in md
    assert "| Approved | C. Approver |  | |" in md  # no date given: a blank box
    assert "| A | 2026-11-20 | First issue for comment | AD |" in md
    assert "| B | 2026-12-01 | Issued for construction | AD |" in md
    assert "<th>Approved</th><td>C. Approver</td><td></td>" in html
    assert "<td>A</td><td>2026-11-20</td><td>First issue for comment</td><td>AD</td>" in html
    assert f"<code>{sha}</code>" in html and "C-017" in html


def test_calc_number_defaults_to_the_file_name_and_blank_sign_off(tmp_path, cli, case_file):
    path = case_file(SECTION4, "s4-falling.yaml")
    md, html = _sheets(cli, path, tmp_path / "r")
    assert "| — | s4-falling | — | — | " in md
    for role in ("Designed", "Checked", "Approved"):
        assert f"| {role} |  |  | |" in md
        assert f"<th>{role}</th><td></td><td></td>" in html
    assert "No revision history given" in md


def _pier_sheet(cli, tmp_path):
    out = tmp_path / "pier"
    path = EXAMPLES / "pier-collision" / "motorway-lorry-cantilever-pier.yaml"
    assert cli("pier-collision", path, "-o", out, "--format", "md").exit_code == 0
    return (out / f"{path.stem}.md").read_text(encoding="utf-8")


# --------------------------------------------------------------------------- page-1 summary


def test_summary_lists_the_governing_actions_and_every_warning(tmp_path, cli, case_file):
    path = case_file(FULL, "canopy.yaml")
    md, _ = _sheets(cli, path, tmp_path / "r")
    data = json.loads(cli("impact", path, "--format", "none", "--json").stdout)
    summary = md[md.index("## Summary") : md.index("## Assumptions")]
    for case in data["cases"]:
        force = case["results"]["reaction_force"]
        shown = format_number(force["value"], 4)
        assert f"| {case['name']} | Design reaction force F | **{shown} kN** |" in summary
        assert f"| {case['name']} | Governing model | **{case['results']['governing_model']}** |" in summary
        for w in case["warnings"]:
            assert f"- {case['name']}: {md_text(w)}" in summary
    assert summary.count("**Scope (impact):**") == 1
    assert "[1\\] Sections 4–5" in summary
    # a warning of one case appears in the summary
    assert sum(len(c["warnings"]) for c in data["cases"]) >= 1
    assert "**Warnings**" in summary


def test_summary_cites_the_step_that_gives_each_value(tmp_path, cli):
    out = tmp_path / "r"
    assert cli("seismic", EXAMPLES / "seismic" / "melbourne-office.yaml", "-o", out, "--format", "md").exit_code == 0
    md = (out / "melbourne-office.md").read_text(encoding="utf-8")
    row = next(line for line in md.splitlines() if line.startswith("| ") and "| Base shear V |" in line)
    step = re.search(r"Step (\d+)\.(\d+), (.*) \|$", row)
    assert step, row
    heading = f"**Step {step[1]}.{step[2]} — "
    assert heading in md
    after = md[md.index(heading) :].splitlines()[1]
    assert step[3].replace("\\", "") in after.replace("\\", "")


def test_assumptions_are_written_once_per_command(tmp_path, cli, case_file):
    path = case_file(FULL, "canopy.yaml")
    md, _ = _sheets(cli, path, tmp_path / "r")
    scope = commands.load("impact").scope
    assert md.count("## Assumptions and limitations") == 1
    for text in scope.assumptions + scope.limitations:
        cited = References.of([Ref(PAPER)]).cite(text)
        assert md.count(cited.replace("_", "\\_").replace("[", "\\[").replace("]", "\\]")) == 1


# --------------------------------------------------------------------------- references


def test_references_numbered_with_full_citations(tmp_path, cli, case_file):
    path = case_file(FULL, "canopy.yaml")
    md, html = _sheets(cli, path, tmp_path / "r")
    refs = md[md.index("## References") :]
    assert "1\\. A Unified Code Model for Seismic and Impact Actions" in refs
    assert "*\\[1\\] Eq. (4a)*" in md  # steps cite "[1] Eq. (4a)"
    assert "Unified model, Eq." not in md  # every such citation is numbered
    assert '<li value="1">[1] A Unified Code Model for Seismic and Impact Actions' in html
    assert '<div class="ref">[1] Eq. (4a)</div>' in html


def test_standards_are_listed_with_number_and_edition(tmp_path, cli):
    md = _pier_sheet(cli, tmp_path)
    refs = md[md.index("## References") :]
    assert "EN 1991-1-7:2006+A1:2014, Eurocode 1: Actions on structures — Part 1-7" in refs
    assert "consolidated with Amendment A1 (2014)" in refs
    assert "AS 5100.2-2004, Bridge design — Part 2: Design loads" in refs
    # each number cited on the sheet is in the list
    cited = {int(n) for n in re.findall(r"\\\[(\d+)\\\]", md[: md.index("## References")])}
    listed = {int(n) for n in re.findall(r"^(\d+)\\\. ", refs, re.M)}
    assert cited <= listed and listed == set(range(1, len(listed) + 1))


def test_seismic_edition_and_amendment(tmp_path, cli):
    out = tmp_path / "r"
    assert cli("seismic", EXAMPLES / "seismic" / "melbourne-office.yaml", "-o", out, "--format", "md").exit_code == 0
    md = (out / "melbourne-office.md").read_text(encoding="utf-8")
    assert "AS 1170.4–2007, Structural design actions — Part 4: Earthquake actions in Australia" in md
    assert "incorporating Amendments 1 and 2 (Amendment 2, 2018)" in md


@pytest.mark.parametrize(
    ("text", "cited"),
    [
        (Ref(PAPER, "Eq. (4a)"), "[1] Eq. (4a)"),
        (
            Refs(Ref(AS1170_4, "Table 6.4 (c2/T branch)"), Ref(PAPER, "Eq. (2a)")),
            "[2] Table 6.4 (c2/T branch); [1] Eq. (2a)",
        ),
        (Ref(PAPER, "Section 5, Figure 9 (2DOF model)", name=""), "[1] Section 5, Figure 9 (2DOF model)"),
        (Ref(AS1170_4, "Amdt 2 (2018), Cl 3.3 and Table 3.3"), "[2] Amdt 2 (2018), Cl 3.3 and Table 3.3"),
        (Cite("momentum (", Ref(PAPER, "Eq. (4a)"), ") only"), "momentum ([1] Eq. (4a)) only"),
        ("Newton's second law on the effective mass", "Newton's second law on the effective mass"),
        (Refs(Ref(EN1991_1_7, "Annex C, C.3 (a; b)", name="EN 1991-1-7:2006"), "x"), "[3] Annex C, C.3 (a; b); x"),
        (Ref(EN1991_1_7, "Annex C, Eq. (C.1)"), "[3] Annex C, Eq. (C.1)"),
        (Cite("the ", Ref(AS1170_4, "Cl 6.4", numbered=False), " spectrum"), "the AS 1170.4–2007 Cl 6.4 spectrum"),
    ],
)
def test_cite(text, cited):
    refs = References.of([Ref(PAPER), Ref(AS1170_4), Ref(EN1991_1_7)])
    assert refs.cite(text) == cited


def test_the_references_list_is_built_from_the_citations_not_from_text():
    refs = References.of([Ref(EN1991_1_7, "Annex C"), "given (AS/NZS 1170.1 Cl 3.8)", Ref(PAPER, "Eq. (4a)")])
    assert [d.key for d in refs.documents] == ["paper", "en1991-1-7"]  # registry order; plain text cites nothing
    assert refs.cite(Ref(AS1170_4, "Table 6.4")) == "AS 1170.4–2007 Table 6.4"  # not on the list: written in full


def test_registry_cites_only_published_documents():
    from actions_cli.provisions import seismic

    for d in (*DOCUMENTS, *seismic.documents()):
        assert "provisions" not in d.citation.lower() and "shared" not in d.citation.lower()
    paper = DOCUMENTS[0]
    assert paper.citation.startswith("A Unified Code Model for Seismic and Impact Actions")


# --------------------------------------------------------------------------- legends and hygiene


def test_confidence_tags_are_explained_where_they_appear(tmp_path, cli):
    md = _pier_sheet(cli, tmp_path)
    assert "(Medium)" in md and "A tag (High) or (Medium) after a source grades" in md
    out2 = tmp_path / "s"
    assert cli("impact", EXAMPLES / "impact" / "section4-hard-projectile.yaml", "-o", out2).exit_code == 0
    md2 = (out2 / "section4-hard-projectile.md").read_text(encoding="utf-8")
    assert "(Medium)" not in md2 and "A tag (High)" not in md2


def test_no_template_cites_unpublished_notes():
    for path in sorted((ROOT / "templates").iterdir()):
        assert "provisions" not in path.read_text(encoding="utf-8").lower(), path.name


# --------------------------------------------------------------------------- HTML print (A4)


def test_html_print_css_has_a4_running_header_and_footer(tmp_path, cli, case_file):
    path = case_file(FULL, "canopy.yaml")
    _, html = _sheets(cli, path, tmp_path / "r")
    sha = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
    assert "size: A4 portrait" in html
    assert '@top-left { content: "Canopy check · Job J-1234 · Calc C-017 · Rev B"' in html
    assert '@top-right { content: "Sheet " counter(page) " of " counter(pages)' in html
    assert f'@bottom-left {{ content: "actions-cli 0.1.0 · input SHA-256 {sha}"' in html
    # headings kept with what follows, figures and steps never split, wide tables wrap
    assert "h1, h2, h3, .step-head, caption { break-after: avoid;" in html
    assert "figure { margin: 4mm 0; break-inside: avoid;" in html
    assert "table.data td, code { overflow-wrap: anywhere; }" in html
    assert "td.num { white-space: normal; }" in html


def test_running_header_text_cannot_close_the_style_element(tmp_path, cli, case_file):
    path = case_file(
        SECTION4.replace("project: {title: Section 4}", "project: {title: 'a \"b\" </style><script>x</script>'}")
    )
    _, html = _sheets(cli, path, tmp_path / "r")
    style = html[html.index("<style>") : html.index("</style>")]
    assert '@top-left { content: "a \\"b\\" \\3c /style>\\3c script>x\\3c /script> · Job' in style
    assert "<script>" not in html
