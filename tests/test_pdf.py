"""`--format pdf`: Typst-typeset sheets, read back with pypdf."""

from __future__ import annotations

import hashlib

import importlib
import io
import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import pypdf
import pytest
from conftest import EXAMPLES, SECTION4, assert_rejected, computed, pdf_page_texts

from actions_cli import discovery, interrupts, runner
from actions_cli.citations import PAPER, Ref
from actions_cli.formula import Formula, Piecewise
from actions_cli.report import pdf
from actions_cli.report.render import step_latex
from actions_cli.units import format_number

S4 = EXAMPLES / "impact" / "section4-hard-projectile.yaml"


def _pdf(cli, path: Path, out: Path, command: str = "impact") -> bytes:
    result = cli(command, path, "-o", out, "--format", "pdf")
    assert result.exit_code == 0, result.output
    return (out / f"{path.stem}.pdf").read_bytes()


@pytest.fixture(scope="module")
def s4_pdf(tmp_path_factory) -> bytes:
    """The Section 4 example's PDF sheet, typeset once for the module's tests that read it."""
    from typer.testing import CliRunner

    from actions_cli.cli import app

    out = tmp_path_factory.mktemp("s4")
    result = CliRunner().invoke(app, ["impact", str(S4), "-o", str(out), "--format", "pdf"], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return (out / f"{S4.stem}.pdf").read_bytes()


def _pages(data: bytes) -> list[str]:
    return pdf_page_texts(data)


# --------------------------------------------------------------------------- what a PDF sheet must be


def test_every_page_has_the_header_and_sheet_number(s4_pdf):
    pages = _pages(s4_pdf)
    assert len(pages) >= 2
    for n, text in enumerate(pages, start=1):
        assert "EX-IMPACT-1" in text, n  # the job number
        assert f"Sheet {n} of {len(pages)}" in text, n
        assert "Calc section4-hard-projectile" in text and "Rev A" in text
        digest = hashlib.sha256(S4.read_bytes()).hexdigest()[:12]
        assert "actions-cli 0.1.0" in text and digest in text  # footer: tool, input SHA-256


@pytest.mark.usefixtures("drawn_afresh")
def test_two_runs_give_identical_bytes(tmp_path, cli, s4_pdf):
    assert _pdf(cli, S4, tmp_path / "a") == s4_pdf


def test_summary_values_and_references_are_in_the_text(cli, s4_pdf):
    text = "\n".join(_pages(s4_pdf))
    data = json.loads(cli("impact", S4, "--format", "none", "--json").stdout)
    results = data["cases"][0]["results"]
    for key in ("reaction_force", "displacement"):
        assert f"{format_number(results[key]['value'], 4)} {results[key]['unit']}" in text
    assert "Summary" in text and results["governing_model"] in text
    assert "References" in text
    assert "[1] A Unified Code Model for Seismic and Impact Actions" in text
    assert "[1] Eq. (4a)" in text


def test_a4_metadata_and_embedded_fonts(tmp_path, cli, case_file):
    path = case_file(
        SECTION4.replace(
            "project: {title: Section 4}", "project: {title: Canopy, engineer: A. Designer, calc_number: C-9}"
        )
    )
    reader = pypdf.PdfReader(io.BytesIO(_pdf(cli, path, tmp_path / "r")))
    meta = reader.metadata
    assert (meta.title, meta.author, meta.subject) == ("Canopy", "A. Designer", "C-9")
    assert meta.creation_date is None  # no timestamp: the bytes depend on the input only
    for page in reader.pages:
        assert (round(float(page.mediabox.width)), round(float(page.mediabox.height))) == (595, 842)  # A4 in pt
    fonts = []
    for page in reader.pages:
        for ref in page["/Resources"]["/Font"].values():
            font = ref.get_object()
            descendant = font["/DescendantFonts"][0].get_object() if "/DescendantFonts" in font else font
            fonts.append(descendant["/FontDescriptor"].get_object())
    assert fonts and all(any(k in f for k in ("/FontFile", "/FontFile2", "/FontFile3")) for f in fonts)


def test_formats_combine(tmp_path, cli):
    out = tmp_path / "r"
    assert cli("impact", S4, "-o", out, "--format", "md,html,pdf").exit_code == 0
    for suffix in (".md", ".html", ".pdf"):
        assert (out / f"{S4.stem}{suffix}").is_file()
    assert (out / f"{S4.stem}.pdf").read_bytes().startswith(b"%PDF-")


def test_bad_input_writes_no_pdf(tmp_path, cli, case_file):
    path = case_file(SECTION4.replace("mass: 10 kg", "mass: 10 m"))
    assert_rejected(cli("impact", path, "-o", tmp_path / "r", "--format", "pdf"), path, tmp_path / "r", ["mass"])


@pytest.mark.slow
def test_every_command_and_figure_compiles(tmp_path, cli):
    for command, path in (
        ("seismic", EXAMPLES / "seismic" / "unified-earthquake-and-impact.yaml"),
        ("pier-collision", EXAMPLES / "pier-collision" / "motorway-lorry-cantilever-pier.yaml"),
    ):
        text = "\n".join(_pages(_pdf(cli, path, tmp_path / path.stem, command)))
        assert "Figure 1.1:" in text and "References" in text


def test_user_text_is_not_read_as_typst(tmp_path, cli, case_file):
    title = 'Shed #1 "A" $x$ *b* _c_ \\d [e] <f> @g // h'
    path = case_file(SECTION4.replace("project: {title: Section 4}", f"project: {{title: '{title}'}}"))
    text = _pages(_pdf(cli, path, tmp_path / "r"))[0]
    assert title in text


# --------------------------------------------------------------------------- formulas to Typst math


def _all_formulas() -> list[str]:
    """The LaTeX of every Formula in the code and of every step and symbol on the example sheets."""
    found = []
    for name in ("actions_cli.mechanics", "actions_cli.provisions", "actions_cli.commands"):
        package = importlib.import_module(name)
        for info in pkgutil.walk_packages(package.__path__, name + "."):
            for obj in vars(importlib.import_module(info.name)).values():
                if isinstance(obj, Formula):
                    found.append(obj.latex)
                elif isinstance(obj, Piecewise):
                    found += [b.formula.latex for b in obj.branches] + [b.when for b in obj.branches]
    files, _ = discovery.discover([EXAMPLES])
    for path in files:
        for sheet in computed(path)[1]:
            found += [step_latex(s) for s in sheet.steps] + [i.symbol for i in sheet.inputs]
    return sorted({f for f in found if f and f.strip()})


def test_every_formula_converts_and_compiles():
    formulas = _all_formulas()  # computed here, not when the file is collected (in every worker)
    assert len(formulas) > 300
    bad = [f for f in formulas if pdf.typst_math(f) is None]
    assert not bad
    body = "\n\n".join(f"$ {pdf.typst_math(f)} $" for f in formulas)
    # in a process of its own, as the tool compiles: the compiler leaves threads in the process it
    # runs in, and a later fork of this process (the next test's compile) would wait on their locks
    out = interrupts.isolated(pdf._compile, body.encode(), {})  # raises on any error
    assert out.startswith(b"%PDF-")


@pytest.mark.parametrize(
    ("latex", "math"),
    [
        (r"\frac{m(1+\nu)V_o}{m+M}", "(m(1 + nu) V_o)/(m + M)"),
        (r"4.080\,\mathrm{kN}", "4.080 thin upright(k N)"),  # units upright
        (r"2\zeta\sqrt{KM}", "2 zeta sqrt(K M)"),
        (r"F_{TH} = \max_t K\,x(t)", "F_(T H) = max_t K thin x(t)"),
        (r"\tfrac{1}{2} M V^2", "frac(1, 2) M V^2"),
        (r"T \le T_m \;\Rightarrow\; F", "T <= T_m thick => thick F"),
        (r"40.80\,\mathrm{m/s^{2}}", r"40.80 thin upright(m \/ s^2)"),
    ],
)
def test_conversion(latex, math):
    assert pdf.typst_math(latex) == math


def test_a_formula_that_does_not_compile_falls_back_to_its_latex():
    bad = r"\text{a\\}"  # a backslash at the end of \text: tex2typst writes an unterminated Typst string
    math = pdf.typst_math(bad)
    assert math == '"a\\"' and not pdf.compiles(math)
    assert pdf._math(bad, True, checked=True) == "#raw(" + pdf.typst_string(bad) + ");"
    assert pdf.typst_math(r"\frac{1}") is None  # LaTeX the converter refuses
    assert pdf._math(r"\frac{1}", True, checked=False).startswith("#raw(")
    assert pdf.compiles(pdf.typst_math(r"\frac{1}{2}"))


def test_a_document_with_a_bad_formula_still_compiles(tmp_path):
    sheets, lf = _sheets(S4)
    sheets[0].record("A text step", Ref(PAPER, "Eq. (4a)"), r"\text{a\\}", "done")
    from actions_cli.report import document

    doc = document.build(runner.part_project(lf), [document.part(lf, sheets, {})])
    text = "\n".join(_pages(pdf.pdf(doc)))
    assert "\\text{a\\\\}" in text  # shown as its LaTeX source


def _sheets(path):
    (lf,) = runner.load_files([path], None)
    return runner.compute(lf), lf


def test_typst_text_escapes():
    assert pdf.typst_text('a"b\\c\nd') == '#"a\\"b\\\\c d";'
    assert pdf.typst_string('a\r\nb"\n', lines=True) == '"a\\nb\\"\\n"'  # a verbatim file keeps its lines


# --------------------------------------------------------------------------- cost


def test_typst_is_imported_only_for_pdf(tmp_path):
    code = (
        "import sys; from actions_cli.cli import app; from typer.testing import CliRunner;"
        f"r = CliRunner().invoke(app, ['impact', {str(S4)!r}, '-o', {str(tmp_path / 'r')!r}, '--format', 'md,html']);"
        "assert r.exit_code == 0, r.output;"
        "print('typst' in sys.modules, 'tex2typst' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
