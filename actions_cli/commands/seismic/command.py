"""The declaration of `actions seismic` (:class:`actions_cli.commands.Command`)."""

from __future__ import annotations

from actions_cli.citations import AS1170_0, AS1170_4, BIGGS, Cite, Document, PAPER, Ref
from actions_cli.cases.seismic import SeismicCase
from actions_cli.commands import Command, Scope
from actions_cli.provisions import seismic as seismic_codes
from actions_cli.commands.seismic import record, solve
from actions_cli.commands.seismic.results import RESULTS, SUMMARY_KEYS


SCOPE = Scope(
    "seismic",
    "Earthquake actions",
    Cite(
        "Earthquake actions to ",
        Ref(AS1170_4, "incl. Amdt 2 (2018)", numbered=False),
        " by the equivalent static method (",
        Ref(AS1170_4, "Cl 6.2–6.3"),
        "), with the spectrum in the acceleration–velocity–displacement form (",
        Ref(PAPER, "Sec. 2"),
        ").",
    ),
    (
        Cite(
            "The structure is regular and responds in its first mode; its period is given or estimated by ",
            Ref(AS1170_4, "Cl 6.2.3", numbered=False),
            ".",
        ),
        "The site sub-soil class, hazard factor and importance level are as stated in the input.",
        Cite("Spectral values are at 5 % damping, as in ", Ref(AS1170_4, "Table 6.4").in_prose(), "."),
    ),
    (
        "Not covered: a minimum base shear, torsion and accidental eccentricity, inter-storey drift "
        "and P-delta effects, parts and components, vertical earthquake actions, and dynamic (modal "
        "or time-history) analysis.",
        "Table 6.5(A) is built in for steel and concrete only; the Cl 4.2 site classification rules are not encoded.",
        "AS 1170.4:2024 is not implemented.",
    ),
    ("base_shear", "spectral_acceleration", "impact_reaction_force"),
    "governing_action",
)

REFS: tuple[Document, ...] = (PAPER, AS1170_4, AS1170_0, BIGGS) + seismic_codes.documents()
"""The documents its sheets may cite (registered in actions_cli.citations)."""

COMMAND = Command(
    name="seismic",
    case_model=SeismicCase,
    solve=solve,
    record=record,  # adds the figures
    results=RESULTS,
    summary_keys=SUMMARY_KEYS,
    scope=SCOPE,
    references=REFS,
)
