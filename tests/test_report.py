"""Calculation sheets: escaping, self-contained HTML, determinism, traceability, templates."""

from __future__ import annotations

import re

import pytest
from conftest import EXAMPLES, SECTION4

from actions_cli.report import render


def _run(cli, path, out):
    result = cli("impact", path, "-o", out)
    assert result.exit_code == 0, result.output
    return out


def test_script_in_project_title_is_escaped(tmp_path, cli, case_file):
    path = case_file(
        SECTION4.replace(
            "project: {title: Section 4}", 'project: {title: "<script>alert(1)</script>", client: "A & B <Pty>"}'
        )
    )
    out = _run(cli, path, tmp_path / "r")
    html = (out / "case.html").read_text()
    assert "<script>" not in html and "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "A &amp; B &lt;Pty&gt;" in html
    md = (out / "case.md").read_text()
    assert "<script>" not in md


def test_case_name_with_markup_is_escaped(tmp_path, cli, case_file):
    path = case_file(SECTION4.replace("name: Section 4 example", 'name: "<img src=x onerror=alert(1)>"'))
    html = (_run(cli, path, tmp_path / "r") / "case.html").read_text()
    assert "<img" not in html


def test_html_is_self_contained(tmp_path, cli):
    out = _run(cli, EXAMPLES / "impact" / "nonlinear-target.yaml", tmp_path / "r")
    html = (out / "nonlinear-target.html").read_text()
    assert "<svg" in html and "<math" in html  # figure inline, formulas as MathML
    assert not re.search(r'(src|href)\s*=\s*"(https?:)?//', html), "no network fetches"
    assert "<link" not in html and "@import" not in html
    assert "@page" in html and "A4" in html  # prints on A4
    assert "$$" not in html  # no unrendered LaTeX


def test_inline_svg_ids_are_unique(tmp_path, cli, case_file):
    two = (
        SECTION4 + "  - name: second\n    projectile: {mass: 5 kg, velocity: 10 m/s, restitution: 0}\n"
        "    target: {mass: 100 kg, period: 0.28 s}\n"
    )
    html = (_run(cli, case_file(two), tmp_path / "r") / "case.html").read_text()
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids))


def test_markdown_has_numbered_referenced_steps(tmp_path, cli):
    out = _run(cli, EXAMPLES / "impact" / "section4-hard-projectile.yaml", tmp_path / "r")
    md = (out / "section4-hard-projectile.md").read_text()
    assert "**Step 1.1 — Velocity of the target after impact" in md
    assert "*\\[1\\] Eq. (4a)*" in md  # [1]: the paper, in the references list
    assert "1\\. A Unified Code Model for Seismic and Impact Actions" in md
    assert r"$$ V = \frac{m(1+\nu)V_o}{m+M} = " in md
    assert "| $m$ | projectile mass | 10 kg | given |" in md
    assert "section4-hard-projectile_figures/01-section-4-example-action-diagram.svg" in md


def test_defaults_are_marked(tmp_path, cli, case_file):
    path = case_file(SECTION4.replace(", damping: 0.5 %", ""))
    md = (_run(cli, path, tmp_path / "r") / "case.md").read_text()
    assert "| $\\zeta$ | target damping ratio | 5 % | default |" in md


def test_warnings_on_the_sheet(tmp_path, cli):
    out = _run(cli, EXAMPLES / "impact" / "section5-soft-projectile-capped.yaml", tmp_path / "r")
    md = (out / "section5-soft-projectile-capped.md").read_text()
    assert "**Warning:** The Section 5 generalised model (1.455 kN) is below the time history (2DOF)" in md
    assert "m/M =" not in md  # 20 kg on 200 kg is "an order of magnitude smaller": no note


def test_heavy_projectile_warning(tmp_path, cli, case_file):
    path = case_file(SECTION4.replace("mass: 10 kg", "mass: 50 kg"))
    md = (_run(cli, path, tmp_path / "r") / "case.md").read_text()
    assert "m/M = 0.5: the projectile is not small compared with the target" in md


@pytest.mark.usefixtures("drawn_afresh")
def test_two_runs_give_identical_bytes(tmp_path, cli):
    src = EXAMPLES / "impact" / "nonlinear-target.yaml"
    a = _run(cli, src, tmp_path / "a")
    b = _run(cli, src, tmp_path / "b")
    files_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    files_b = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    assert files_a == files_b and len(files_a) == 4  # md, html, action diagram, time history
    for rel in files_a:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
    svg = next(a.rglob("*.svg")).read_text()
    assert "<dc:date>" not in svg


def test_templates_found():
    d = render.templates_dir()
    assert (d / "sheet.md.j2").is_file() and (d / "sheet.html.j2").is_file()


def test_no_temporary_files_left(tmp_path, cli, case_file):
    out = _run(cli, case_file(SECTION4), tmp_path / "r")
    assert not [p for p in out.rglob("*") if p.name.endswith(".tmp")]


def test_text_results_are_shown_as_text_not_typeset(tmp_path, cli):
    result = cli("seismic", EXAMPLES / "seismic" / "melbourne-office.yaml", "-o", tmp_path)
    assert result.exit_code == 0, result.output
    md = (tmp_path / "melbourne-office.md").read_text()
    assert "⇒ **II**" in md  # the earthquake design category
    assert r"\text{II}" not in md
    html = (tmp_path / "melbourne-office.html").read_text()
    assert '<div class="text-result">⇒ <strong>II</strong></div>' in html


def _template(tmp_path, monkeypatch, text: str):
    folder = tmp_path / "templates"
    folder.mkdir(exist_ok=True)
    (folder / "t.j2").write_text(text)
    monkeypatch.setattr(render, "templates_dir", lambda: folder)


def test_compiled_templates_are_cached_and_checked_against_their_source(tmp_path, monkeypatch):
    """The compiled templates are kept in the user's cache (XDG_CACHE_HOME), one entry per
    template and autoescape; an entry whose template changed is compiled again."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    _template(tmp_path, monkeypatch, "{{ x }} one\n")
    assert render.jinja(True).get_template("t.j2").render(x="<a>") == "&lt;a&gt; one\n"
    entries = sorted((tmp_path / "cache" / "actions-cli" / "templates").iterdir())
    assert len(entries) == 1
    assert render.jinja(False).get_template("t.j2").render(x="<a>") == "<a> one\n"  # its own entry
    assert len(list(entries[0].parent.iterdir())) == 2
    assert render.jinja(True).get_template("t.j2").render(x="<a>") == "&lt;a&gt; one\n"  # from the cache
    _template(tmp_path, monkeypatch, "{{ x }} two\n")
    assert render.jinja(True).get_template("t.j2").render(x="<a>") == "&lt;a&gt; two\n"


def test_a_cache_that_cannot_be_used_only_costs_time(tmp_path, monkeypatch):
    """A cache folder that cannot be made (a file in its way) is not used; an entry that cannot
    be written or read (a folder in its place) is compiled each time, without an error."""
    _template(tmp_path, monkeypatch, "{{ x }}\n")
    (tmp_path / "file").write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "file"))
    assert render.jinja(True).bytecode_cache is None
    assert render.jinja(True).get_template("t.j2").render(x="a") == "a\n"
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    env = render.jinja(True)
    render.jinja(True).get_template("t.j2")  # writes the entry: replace it by a folder
    (entry,) = (tmp_path / "cache" / "actions-cli" / "templates").iterdir()
    entry.unlink()
    entry.mkdir()
    assert env.get_template("t.j2").render(x="b") == "b\n"
    assert entry.is_dir()
