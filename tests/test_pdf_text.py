"""The PDF's figure text reads as words: set in the figures' own font, one run per word.

matplotlib writes a label with math one positioned glyph at a time; embedded as it is, the
PDF's text of such a label read "d e m a n d ,   c a p p e d … π V T m". This extracts the
text of a typeset sheet (pypdf) and fails on letter-spaced words.
"""

from __future__ import annotations

import io
import re
from pathlib import Path

import pypdf
from conftest import EXAMPLES, pdf_page_texts

from actions_cli import runner
from actions_cli.report import document, pdf

LETTER = r"[A-Za-zα-ωΑ-Ω]"
LETTER_SPACED = re.compile(rf"(?<!\S)(?:{LETTER} ){{3,}}{LETTER}(?!\S)|\b\d (?:\d )*[⁰¹²³⁴⁵⁶⁷⁸⁹⁻]")
"""Four or more single letters in a row separated by spaces ("d e m a n d"), or a power of ten
spaced out ("1 0 ²")."""


def _pdf_text(path) -> str:
    loaded = runner.load_file(path, None)
    sheets = runner.compute(loaded)
    part = document.part(loaded, sheets, runner.figures(loaded, sheets))
    data = pdf.pdf(document.build(runner.part_project(loaded), [part]))
    pages = pypdf.PdfReader(io.BytesIO(data)).pages
    return "\n".join(page.extract_text() for page in pages).replace("\xa0", " ")


def test_the_detector_finds_letter_spaced_words():
    assert LETTER_SPACED.findall("the d e m a n d ,   c a p p e d line; ticks 1 0 ² and 10³") == [
        "d e m a n d",
        "c a p p e d",
        "1 0 ²",
    ]
    assert not LETTER_SPACED.findall("T = 1 s; ζ = 5 %; 0 2 4 6 8; a b c")


def test_figure_labels_with_math_read_as_words_in_the_pdf():
    text = _pdf_text(EXAMPLES / "impact" / "section5-soft-projectile-capped.yaml")
    assert not LETTER_SPACED.findall(text)
    assert "demand, capped at 2πV/Tm = 7.27 m/s²" in text  # a label with math ($2\pi V/T_m$)
    assert "radial line for Tm = 0.628 s" in text


def test_glyph_runs_are_joined_in_order_of_position():
    svg = (
        "<text>\n"
        '<tspan x="0" y="-0.3" style="font-size: 7.5px">a</tspan>\n'
        '<tspan x="4.5" y="-0.3" style="font-size: 7.5px">b</tspan>\n'
        '<tspan x="12" y="-0.3" style="font-size: 7.5px">d</tspan>\n'
        '<tspan x="8.25" y="-0.3" style="font-style: oblique; font-size: 7.5px">c</tspan>\n'
        "</text>"
    )
    assert pdf._joined_text(svg) == (
        '<text><tspan x="0.0" y="-0.3" style="font-size: 7.5px">ab</tspan>'
        '<tspan x="8.25" y="-0.3" style="font-style: oblique; font-size: 7.5px">c</tspan>'
        '<tspan x="12.0" y="-0.3" style="font-size: 7.5px">d</tspan></text>'
    )
    plain = '<text x="3" y="4" style="font-size: 8px">capacity line</text>'
    assert pdf._joined_text(plain) == plain


def test_the_figures_font_is_given_to_typst():
    (folder,) = pdf.font_paths()
    assert folder.endswith("ttf")
    assert (Path(folder) / "DejaVuSans.ttf").is_file()


FOUR_CASES = """\
command: impact
project: {title: Headers, job: J-1}
cases:
""" + "".join(
    f"""  - name: M{n}
    projectile: {{mass: {5 * n} kg, velocity: 8 m/s, restitution: 0.5, stiffness: 40 kN/m}}
    target: {{mass: 100 kg, period: 0.2 s}}
"""
    for n in range(1, 5)
)


def test_running_headers_name_the_cases_whose_content_is_on_the_page(case_file):
    """Each page's header names every case with a step or a figure on the page (a page of case
    3's figures on which case 4 starts names both), and no case that is not on it."""
    path = case_file(FOUR_CASES)
    loaded = runner.load_file(path, None)
    sheets = runner.compute(loaded)
    part = document.part(loaded, sheets, runner.figures(loaded, sheets))
    data = pdf.pdf(document.build(runner.part_project(loaded), [part]))
    pages = pdf_page_texts(data)
    seen_both, started = False, False
    for n, text in enumerate(pages, start=1):
        (header,) = [line for line in text.splitlines() if "Rev —" in line]
        named = set(re.findall(r"([1-4])\. M\1", header))
        body = text.replace(header, "")
        headings = set(re.findall(r"^([1-4])\. M\1$", body, re.M))
        started |= bool(headings)
        if not started:  # the title block and summary: no case's content
            assert not named, f"page {n}: header {header!r}"
            continue
        content = set(re.findall(r"^([1-4])\.\d+ [A-Z]", body, re.M)) | set(re.findall(r"Figure ([1-4])\.\d", body))
        content |= headings
        assert content <= named, f"page {n}: header {header!r} misses cases {content - named}"
        assert named <= content or "References" in header, f"page {n}: header {header!r}, content {content}"
        seen_both |= len(named) > 1
    assert seen_both  # some page holds the end of one case and the start of the next
