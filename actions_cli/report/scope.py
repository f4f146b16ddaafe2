"""The scope statement of a file's sheets: its command's (:class:`actions_cli.commands.Scope`,
declared with the command), or the variant its cases are under (one the command declares, such
as a member analysed with its modes; or a seismic code other than AS 1170.4, from the code's own
statement)."""

from __future__ import annotations

from actions_cli import commands
from actions_cli.citations import AS1170_4, Cite, PAPER, Ref
from actions_cli.commands import Scope


def _code_scope(name: str) -> Scope:
    """The seismic scope of a case under a pluggable code (provisions.seismic), from the code's own statement."""
    from actions_cli.provisions import seismic as codes

    code = codes.code(name)
    base = commands.load("seismic").scope
    return Scope(
        "seismic",
        base.title,
        Cite(
            "Earthquake actions to ",
            code.title,
            ": the site hazard and the elastic site spectrum in the acceleration–velocity–displacement form (",
            Ref(PAPER, "Sec. 2"),
            "), and the code's equivalent static method where this tool builds it in.",
        ),
        (
            "The structure is regular and responds in its first mode; its period is given.",
            Cite(
                "The site's parameters and class are as stated in the input; built-in values are those the sheet "
                "cites (",
                code.built_in,
                ").",
            ),
        ),
        (code.scope, "Load factors and load combinations are not applied."),
        base.design_actions,
        base.governing_key,
    )


def scope_of(command: str, keys: list[str]) -> Scope:
    """The scope of a file's sheets: its command's, or the variant its cases are under (one
    seismic code other than AS 1170.4); cases under different codes share a general statement."""
    declared = commands.load(command)
    base = declared.scope
    variants = {k for k in keys if k}
    own = variants & set(declared.variants)
    if own:  # a variant the command declares (a member analysed multi-mode); it covers its other cases too
        return declared.variants[min(own)]
    if not variants:
        return base
    if len(variants) == 1 and not any(k == "" for k in keys):
        return _code_scope(variants.pop().split(":", 1)[1])
    return Scope(
        command,
        base.title,
        Cite(
            "Earthquake actions under the seismic code each case names (",
            Ref(AS1170_4, "incl. Amdt 2 (2018) unless stated"),
            "), with the spectrum in the acceleration–velocity–displacement form (",
            Ref(PAPER, "Sec. 2"),
            ").",
        ),
        base.assumptions,
        base.limitations + tuple(_code_scope(k.split(":", 1)[1]).limitations[0] for k in sorted(variants)),
        base.design_actions,
        base.governing_key,
    )
