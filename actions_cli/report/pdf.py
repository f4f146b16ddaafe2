"""Lay a calculation sheet or package out as PDF: a Jinja template of Typst source, compiled
by the ``typst`` package (its compiler and fonts are bundled: no browser, no TeX).

Each formula's LaTeX is converted to Typst math by the ``tex2typst`` package; SVG figures
are embedded as they are (passed to the compiler as inputs, not re-drawn). The PDF is A4
with its fonts embedded (only the bundled fonts are used, whatever the machine has), its
metadata set (title, author = engineer, subject = calculation number) and no date, so the
same input gives the same bytes. typst and tex2typst are imported here only, on demand.
"""

from __future__ import annotations

from functools import lru_cache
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


@lru_cache(maxsize=4096)
def compiles(math: str) -> bool:
    """Whether a Typst equation compiles on its own (checked only when a document did not)."""
    import typst

    try:
        typst.compile(f"${math}$".encode(), format="svg", ignore_system_fonts=True)
    except Exception:  # noqa: BLE001 - typst raises TypstError (and others) on bad source
        return False
    return True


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


def figure_inputs(doc: Document) -> dict[str, str]:
    """The SVG figures of the document, keyed as the template reads them (``fig-<section>-<n>``)."""
    out = {}
    for sec in doc.sections:
        for n, fig in enumerate(sec.figures, start=1):
            if fig.kind == "svg":
                out[f"fig-{sec.number}-{n}"] = fig.svg
    return out


def source(doc: Document, checked: bool = False) -> str:
    """The Typst source of the document."""
    template = environment(checked).get_template("sheet.typ.j2")
    return template.render(doc=doc, cite=doc.cite, project=doc.project)


def _compile(source_bytes: bytes, inputs: dict[str, str]) -> bytes:
    """Typst source to PDF bytes, with the bundled fonts only."""
    import typst

    return typst.compile(source_bytes, format="pdf", sys_inputs=inputs, ignore_system_fonts=True)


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
