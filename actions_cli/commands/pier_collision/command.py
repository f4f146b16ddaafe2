"""The declaration of `actions pier-collision` (:class:`actions_cli.commands.Command`)."""

from __future__ import annotations

from dataclasses import replace

from actions_cli.citations import (
    AASHTO_LRFD,
    AS1170_1,
    AS3600,
    AS4100,
    AS5100_2,
    BIGGS,
    CHOPRA,
    CLOUGH_PENZIEN,
    Cite,
    Document,
    EN1991_1_7,
    JCSS,
    PAPER,
    PRZEMIENIECKI,
    ROARK,
    Ref,
)
from actions_cli.cases.pier_collision import PierCollisionCase
from actions_cli.commands import Command, Scope
from actions_cli.commands.pier_collision import record, solve
from actions_cli.commands.pier_collision.results import PER_CODE_LOAD, RESULTS, SUMMARY_KEYS


SCOPE = Scope(
    "pier-collision",
    "Vehicle collision with a bridge pier",
    Cite(
        "Vehicle collision actions on a bridge pier from first principles (",
        Ref(PAPER, "Section 5"),
        ") and to ",
        Ref(EN1991_1_7, "Annex C", numbered=False),
        ", compared with code equivalent static loads.",
    ),
    (
        "The vehicle is a mass on a linear crushing spring; the pier is a lumped mass on a spring "
        "(given, or from an Euler–Bernoulli column with its Rayleigh effective mass at the impact "
        "point).",
        "Contact is compression-only: loading on the vehicle's crushing stiffness, unloading by "
        "the coefficient of restitution ν (the preset's or as given); the pier's support has "
        "viscous damping.",
        Cite(
            "The speed at the pier follows the stated approach distance and deceleration (",
            Ref(EN1991_1_7, "Annex C, C.3"),
            ").",
        ),
    ),
    (
        "No member capacity check and no local effects at the contact: the sheet gives actions, not resistances.",
        "The design force is a first-principles demand; the code loads it is compared with are quoted, not re-derived.",
        "Load factors and load combinations are not applied.",
    ),
    ("design_force",),
    "governing_model",
)

MULTI_MODE_SCOPE = replace(
    SCOPE,
    assumptions=(
        SCOPE.assumptions[0]
        + " A member pier with analysis: multi-mode is also analysed with its modes (modal superposition of a "
        "linear elastic Euler–Bernoulli finite-element model, modal damping), the vehicle on them at the impact "
        "height; its reactions, moment, shear and base actions are the envelope of the equivalent static and "
        "multi-mode values.",
        *SCOPE.assumptions[1:],
    ),
)
"""The scope of a file with a member pier analysed multi-mode (``analysis: multi-mode``)."""

REFS: tuple[Document, ...] = (
    PAPER,
    EN1991_1_7,
    AASHTO_LRFD,
    AS5100_2,
    AS1170_1,
    JCSS,
    BIGGS,
    ROARK,
    PRZEMIENIECKI,
    AS4100,
    AS3600,
    CLOUGH_PENZIEN,
    CHOPRA,
)
"""The documents its sheets may cite (registered in actions_cli.citations)."""

COMMAND = Command(
    name="pier-collision",
    case_model=PierCollisionCase,
    solve=solve,
    record=record,  # adds the figures
    results=RESULTS,
    summary_keys=SUMMARY_KEYS,
    scope=SCOPE,
    references=REFS,
    per_item=tuple(PER_CODE_LOAD),
    variants={"multi-mode": MULTI_MODE_SCOPE},
)
