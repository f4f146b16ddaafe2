"""The declaration of `actions spectrum` (:class:`actions_cli.commands.Command`)."""

from __future__ import annotations

from actions_cli.citations import AS1170_0, AS1170_4, Cite, Document, NIGAM_JENNINGS, PAPER, Ref
from actions_cli.cases.spectrum import SpectrumCase
from actions_cli.commands import Command, Scope
from actions_cli.provisions import seismic as seismic_codes
from actions_cli.commands.spectrum.figures import add_comparisons, add_figures
from actions_cli.commands.spectrum.record import record
from actions_cli.commands.spectrum.results import AT_PERIOD, RESULTS, SUMMARY_KEYS
from actions_cli.commands.spectrum.solve import solve


SCOPE = Scope(
    "spectrum",
    "Response spectra of a ground record or pulse",
    Cite(
        "Elastic response spectra of a ground-acceleration record or pulse in the four formats of the ",
        Ref(PAPER, "Sec. 3", numbered=False),
        " (RSA, RSV, RSD, acceleration–displacement), with the tri-linear A–V–D fit.",
    ),
    (
        Cite(
            "The record is piecewise linear between its samples and zero after its end; the oscillator response "
            "is exact for that excitation (",
            Ref(NIGAM_JENNINGS, "(1969)", name="Nigam & Jennings", numbered=False),
            "), free vibration after the end included.",
        ),
        "Linear single-degree-of-freedom oscillators with viscous damping at the stated ratio.",
        "The tri-linear fit takes Amax, Vmax and Dmax as the peaks over the period grid; a "
        "displacement plateau is recognised only within the grid (the rule is stated on the sheet).",
    ),
    (
        "No record processing beyond the stated scale and optional polynomial baseline correction "
        "(no filtering, no instrument correction).",
        Cite(
            "The ",
            Ref(AS1170_4, name="AS 1170.4", numbered=False),
            " overlay is the code's elastic spectrum for comparison; it is not a design check of any structure.",
        ),
        "Inelastic (constant-ductility) spectra are not computed.",
    ),
    ("max_acceleration", "max_velocity", "max_displacement"),
    None,
)

REFS: tuple[Document, ...] = (PAPER, AS1170_4, AS1170_0, NIGAM_JENNINGS) + seismic_codes.documents()
"""The documents its sheets may cite (registered in actions_cli.citations)."""

COMMAND = Command(
    name="spectrum",
    case_model=SpectrumCase,
    solve=solve,
    record=record,
    results=RESULTS,
    summary_keys=SUMMARY_KEYS,
    scope=SCOPE,
    references=REFS,
    figures=add_figures,
    per_item=tuple(AT_PERIOD),
    finish=add_comparisons,  # after a file's cases: each collision pulse against the file's first ground motion
)
