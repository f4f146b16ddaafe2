"""Lay a calculation sheet or package out as PDF: a Jinja template of Typst source, compiled
by the ``typst`` package (its compiler and fonts are bundled: no browser, no TeX).

Each formula's LaTeX is converted to Typst math by the ``tex2typst`` package; SVG figures
are embedded as drawn (passed to the compiler as inputs, not re-drawn), their text set in the
DejaVu fonts matplotlib ships and drew them with. The PDF is A4 with its fonts embedded (only
Typst's bundled fonts and matplotlib's are used, whatever the machine has), its
metadata set (title, author = engineer, subject = calculation number) and no date, so the
same input gives the same bytes. typst and tex2typst are imported here only, on demand.
"""

from __future__ import annotations

import importlib.util
import re
from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2

from actions_cli.report.document import Document
from actions_cli.report.render import jinja


def typst_string(value: Any, lines: bool = False) -> str:
    """A Typst string literal of ``value`` (code mode): backslashes and quotes escaped; line
    breaks kept as ``\\n`` with ``lines``, else written as spaces."""
    text = str(value).replace("\\", "\\\\").replace('"', '\\"').replace("\r\n", "\n").replace("\r", "\n")
    return '"' + text.replace("\n", "\\n" if lines else " ") + '"'


def typst_text(value: Any) -> str:
    """User or computed text in Typst markup, shown exactly as written: an embedded string
    ended by ``;`` (so no character of it is read as markup)."""
    return "#" + typst_string(value) + ";"


@lru_cache(maxsize=4096)
def typst_math(latex: str) -> str | None:
    """The Typst math of a formula's LaTeX (tex2typst), without the ``$`` delimiters; None
    when it cannot be converted."""
    from tex2typst import tex2typst

    try:
        return tex2typst(latex)
    except Exception:  # noqa: BLE001 - the converter raises assorted errors on LaTeX it does not know
        return None


def _compiles(math: str) -> bool:
    import typst

    try:
        typst.compile(f"${math}$".encode(), format="svg", ignore_system_fonts=True)
    except Exception:  # noqa: BLE001 - typst raises TypstError (and others) on bad source
        return False
    return True


@lru_cache(maxsize=4096)
def compiles(math: str) -> bool:
    """Whether a Typst equation compiles on its own (checked only when a document did not).

    Compiled in a process of its own, as the document is: the compiler starts threads in the
    process it runs in, and a process forked after that (the document's own compile) would
    wait for ever on a lock one of them held."""
    from actions_cli import interrupts

    return interrupts.isolated(_compiles, math)


def _math(latex: str, display: bool, checked: bool) -> str:
    """A formula as Typst math, or as its LaTeX source in monospace when it cannot be
    converted (or, with ``checked``, does not compile) — as the HTML falls back to LaTeX."""
    math = typst_math(latex)
    if math is None or (checked and not compiles(math)):
        return f"#raw({typst_string(latex)});"
    return f"$ {math} $" if display else f"${math}$"


@lru_cache(maxsize=2)
def environment(checked: bool = False) -> jinja2.Environment:
    """The Typst environment; ``checked`` compiles each formula alone first (the slow path,
    taken only when a document does not compile)."""
    return jinja(
        False,
        t=typst_text,
        s=typst_string,
        s_block=lambda value: typst_string(value, lines=True),
        m=lambda latex: _math(latex, False, checked) if latex.strip() else "",
        dm=lambda latex: _math(latex, True, checked),
    )


_SVG_TEXT = re.compile(r"<text>((?:\s*<tspan [^>]*>[^<]*</tspan>)+\s*)</text>")
_SVG_TSPAN = re.compile(r'<tspan x="([-+0-9.eE]+)" y="([-+0-9.eE]+)" style="([^"]*)">([^<]*)</tspan>')


def _joined_text(svg: str) -> str:
    """The figure's SVG with each run of glyphs of one style on one baseline in one ``<tspan>``.

    matplotlib writes a label with math (``$T_m$``, a log axis' ``10²``) one positioned
    ``<tspan>`` per glyph, grouped by font: placed one by one, the PDF's text then reads
    letter-spaced and out of order ("d e m a n d … π V T m"). Joined, in order of position,
    each run is one word of text, drawn where the first glyph was (the glyphs keep their own
    advances, those of the DejaVu fonts the figure was laid out with: :func:`font_paths`)."""

    def joined(match: re.Match) -> str:
        spans = sorted(
            ((float(x), y, style, t) for x, y, style, t in _SVG_TSPAN.findall(match.group(1))), key=lambda s: s[0]
        )
        runs: list[list] = []
        for x, y, style, t in spans:
            if runs and runs[-1][1] == y and runs[-1][2] == style:
                runs[-1][3] += t
            else:
                runs.append([x, y, style, t])
        return (
            "<text>" + "".join(f'<tspan x="{x!r}" y="{y}" style="{st}">{t}</tspan>' for x, y, st, t in runs) + "</text>"
        )

    return _SVG_TEXT.sub(joined, svg)


@lru_cache(maxsize=1)
def font_paths() -> tuple[str, ...]:
    """The folder of the DejaVu fonts matplotlib ships and the figures are set in (found
    without importing matplotlib), so that Typst sets the figures' text in their own font."""
    spec = importlib.util.find_spec("matplotlib")
    if spec is None or spec.origin is None:
        return ()
    folder = Path(spec.origin).parent / "mpl-data" / "fonts" / "ttf"
    return (str(folder),) if (folder / "DejaVuSans.ttf").is_file() else ()


def figure_inputs(doc: Document) -> dict[str, str]:
    """The SVG figures of the document, keyed as the template reads them (``fig-<section>-<n>``),
    their text runs joined (:func:`_joined_text`)."""
    out = {}
    for sec in doc.sections:
        for n, fig in enumerate(sec.figures, start=1):
            if fig.kind == "svg":
                out[f"fig-{sec.number}-{n}"] = _joined_text(fig.svg)
    return out


def source(doc: Document, checked: bool = False) -> str:
    """The Typst source of the document."""
    template = environment(checked).get_template("sheet.typ.j2")
    return template.render(doc=doc, cite=doc.cite, project=doc.project)


def _compile(source_bytes: bytes, inputs: dict[str, str]) -> bytes:
    """Typst source to PDF bytes, with the bundled fonts and the figures' fonts only."""
    import typst

    return typst.compile(
        source_bytes, format="pdf", sys_inputs=inputs, ignore_system_fonts=True, font_paths=list(font_paths())
    )


def pdf(doc: Document) -> bytes:
    """The document as PDF bytes (deterministic: no date, bundled fonts only). A formula that
    does not compile is shown as its LaTeX source instead (the document is compiled again,
    each formula checked)."""
    import typst

    from actions_cli import interrupts

    def compile_(checked: bool) -> bytes:
        # in a process of its own: the compiler does not return to Python until it is done (a
        # long document takes seconds), and Ctrl-C or SIGTERM must stop the run at once
        return interrupts.isolated(_compile, source(doc, checked).encode("utf-8"), figure_inputs(doc))

    try:
        return compile_(False)
    except typst.TypstError:
        return compile_(True)
