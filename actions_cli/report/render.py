"""Lay calculation sheets out as Markdown and HTML through the Jinja2 templates (PDF: :mod:`.pdf`).

The templates live in the top-level ``templates/`` folder of the repository and are
shipped inside the wheel as ``actions_cli/templates``; :func:`templates_dir` finds either.
Templates compute nothing: they lay out a :class:`~actions_cli.report.document.Document`.
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import jinja2
from markupsafe import Markup

from actions_cli.report.document import Document
from actions_cli.sheet import Quantity, value_text


def templates_dir() -> Path:
    """The templates folder: inside the installed package, else the repository's top level."""
    packaged = resources.files("actions_cli") / "templates"
    if packaged.is_dir():
        return Path(str(packaged))
    source = Path(__file__).resolve().parents[2] / "templates"
    if source.is_dir():
        return source
    raise FileNotFoundError("actions-cli templates not found (broken installation?)")


@dataclass
class FigureFile:
    """A rendered figure or data file: where it goes (relative to the sheet) and its text."""

    relpath: str
    caption: str
    svg: str  # the file's text (SVG for a figure, CSV for data)
    kind: str = "svg"


def _mathml(latex: str) -> Markup:
    """LaTeX → MathML (offline), falling back to the escaped LaTeX source."""
    from latex2mathml.converter import convert

    try:
        return Markup(convert(latex, display="block"))
    except Exception:  # noqa: BLE001 - latex2mathml raises assorted errors on LaTeX it does not know
        return Markup('<code class="tex">') + latex + Markup("</code>")


_MD_INLINE = re.compile(r"[\\`*_\[\]#~$|]")  # emphasis, code, links/images, headings, strike, math, cells
_MD_AUTOLINK = re.compile(r"(?<=[A-Za-z0-9])(:)(?=//)|(?<=\bwww)(\.)", re.IGNORECASE)  # GFM bare-URL links
_MD_BLOCK = re.compile(r"^(\s*\d*)([-+.)])(?=\s|$)")  # a list marker ("- ", "+ ", "1. ", "2) ") at the start


def md_text(value: Any) -> str:
    """User or computed text made inert in Markdown: one line, HTML escaped, and every
    character that could start Markdown syntax (a link, an image, emphasis, a code span, a
    table cell, math, a bare-URL autolink, a list) backslash-escaped, so it reads as written."""
    text = html.escape(str(value), quote=False).replace("\r", " ").replace("\n", " ")
    text = _MD_AUTOLINK.sub(r"\\\g<0>", _MD_INLINE.sub(r"\\\g<0>", text))
    return _MD_BLOCK.sub(r"\1\\\2", text)


def md_code(value: Any) -> str:
    """Text as one Markdown code span, shown exactly as written: the fence is one backtick
    longer than any run of backticks inside, padded when the text starts or ends with one."""
    text = str(value).replace("\r", " ").replace("\n", " ")
    longest = max((len(run) for run in re.findall(r"`+", text)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if text[:1] in ("`", " ") or text[-1:] in ("`", " ") else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def css_string(value: Any) -> Markup:
    """Text as a CSS string literal (for ``content:`` in a ``<style>``): backslash, quote and
    "<" escaped (so the style element cannot be closed early), line breaks as spaces."""
    text = str(value).replace("\\", "\\\\").replace('"', '\\"').replace("<", "\\3c ")
    return Markup('"' + text.replace("\r", " ").replace("\n", " ") + '"')


def yaml_html(text: str) -> Markup:
    """A YAML file as highlighted HTML (pygments, inline styles), shown verbatim."""
    from pygments import highlight
    from pygments.formatters import HtmlFormatter
    from pygments.lexers import YamlLexer

    formatter = HtmlFormatter(noclasses=True, nowrap=True, style="default")
    return Markup('<pre class="yaml">') + Markup(highlight(text, YamlLexer(), formatter)) + Markup("</pre>")


_SVG_ID = re.compile(r'\bid="([^"]+)"')


def inline_svg(svg: str, prefix: str) -> Markup:
    """SVG text ready to inline in HTML: no XML prolog, ids namespaced by ``prefix``."""
    start = svg.find("<svg")
    body = svg[start:] if start >= 0 else svg
    ids = set(_SVG_ID.findall(body))
    if ids:
        pattern = re.compile(
            r'(id="|#)(' + "|".join(re.escape(i) for i in sorted(ids, key=len, reverse=True)) + r')(?=["\)])'
        )
        body = pattern.sub(lambda m: f"{m.group(1)}{prefix}-{m.group(2)}", body)
    return Markup(body)


def _result_text(value: Any) -> str:
    return value_text(value)


def _input_text(value: Any) -> str:
    return value_text(value, sig=6, trim=True)


def _latex_result(value: Any) -> str:
    if isinstance(value, Quantity):
        return value.latex()
    if isinstance(value, list):
        return r",\ ".join(v.latex() for v in value)
    return r"\text{" + str(value) + "}"


def step_latex(step: Any) -> str:
    """The displayed equation of a step: symbolic = substituted = result (or ⇒ result).

    A text result (a category, a rule) is not typeset: the templates show it as text below.
    """
    if isinstance(step.result, str):
        return f"{step.latex} = {step.substituted}" if step.substituted else step.latex
    result = _latex_result(step.result)
    if step.substituted:
        return f"{step.latex} = {step.substituted} = {result}"
    named = f"{step.symbol} = {result}" if step.symbol else result
    return f"{step.latex} \\;\\Rightarrow\\; {named}"


def cache_folder() -> Path:
    """The tool's folder in the user's cache (:func:`actions_cli.cache.folder`)."""
    from actions_cli import cache

    return cache.folder()


class _TemplateCache(jinja2.FileSystemBytecodeCache):
    """Jinja2's compiled templates kept between runs (compiling them all takes about a tenth
    of a second, more than rendering a sheet): each entry is checked against its template's
    source and the Jinja2 and Python versions, so an edited template is compiled again. A
    cache that cannot be written (a read-only home, say) is only not kept."""

    def dump_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        try:
            super().dump_bytecode(bucket)
        except OSError:
            pass


_OPTIONS = {"trim_blocks": True, "lstrip_blocks": True, "keep_trailing_newline": True}
"""The Jinja2 options of every environment (besides ``autoescape``): the compiled code
depends on them, so they name the cache entries too."""


def _template_cache(autoescape: bool) -> jinja2.BytecodeCache | None:
    """The compiled-template cache of the environments with ``autoescape`` and :data:`_OPTIONS`
    (the compiled code depends on them), or None where the cache folder cannot be made."""
    try:
        folder = cache_folder() / "templates"
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    except (OSError, RuntimeError):  # RuntimeError: no home folder to be found
        return None
    options = "".join("1" if v else "0" for v in (autoescape, *_OPTIONS.values()))
    return _TemplateCache(str(folder), pattern=f"{options}-%s.cache")


def jinja(autoescape: bool, **filters: Any) -> jinja2.Environment:
    """A Jinja2 environment on the templates folder with the filters every layout shares
    (values, the displayed equation of a step) and ``filters``; compiled templates are kept
    in the user's cache (:class:`_TemplateCache`)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir())),
        bytecode_cache=_template_cache(autoescape),
        autoescape=autoescape,
        undefined=jinja2.StrictUndefined,
        **_OPTIONS,
    )
    env.filters.update(value=_result_text, input_value=_input_text, step_latex=step_latex, **filters)
    return env


@lru_cache(maxsize=4)
def environment(autoescape: bool) -> jinja2.Environment:
    return jinja(
        autoescape,
        mathml=_mathml,
        md=md_text,
        md_code=md_code,
        latex_value=_latex_result,
        inline_svg=inline_svg,
        css=css_string,
        yaml_html=yaml_html,
    )


def _context(doc: Document) -> dict[str, Any]:
    return {"doc": doc, "project": doc.project, "cite": doc.cite}


def markdown(doc: Document) -> str:
    """The sheet as Markdown with LaTeX formulas ($$…$$) and SVG figure links."""
    return environment(False).get_template("sheet.md.j2").render(**_context(doc))


def html_page(doc: Document) -> str:
    """The sheet as one self-contained HTML file (MathML, inline SVG, embedded CSS)."""
    return environment(True).get_template("sheet.html.j2").render(**_context(doc))
