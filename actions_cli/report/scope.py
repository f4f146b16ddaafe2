"""What each command's sheet covers, written once per command: the one-line scope on page 1,
the assumptions and limitations section, and which results are its governing design actions.

This is the sheet's statement of method, shared by every case of a command; a case's own
remarks are its warnings and notes. The wording follows the commands' docstrings and the
models they run (see the module of each command).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Scope:
    """One command's statement of scope, assumptions and limitations."""

    command: str
    title: str
    scope: str  # one line, page 1
    assumptions: tuple[str, ...]
    limitations: tuple[str, ...]
    design_actions: tuple[str, ...]  # result keys shown in the page-1 summary, when present
    governing_key: str | None  # the text result naming the governing model, if any


SCOPES: dict[str, Scope] = {
    s.command: s
    for s in (
        Scope(
            "impact",
            "Impact of a projectile or falling object",
            "Impact actions of a projectile or falling object on a target (Unified model, Sections 4–5), "
            "with a two-degree-of-freedom time history.",
            (
                "The target is a single-degree-of-freedom oscillator: an effective mass on a linear spring "
                "(or a stated capacity backbone), with viscous damping in the time history.",
                "Momentum is transferred at the instant of contact with the stated coefficient of "
                "restitution (Unified model, Eq. (4a)); the projectile is rigid unless a contact stiffness "
                "or period is given.",
                "The design values are the envelope of the models the sheet runs, unless the case names "
                "one model (design_model).",
            ),
            (
                "No local effects (penetration, punching, perforation, spalling) and no member capacity "
                "check: the sheet gives actions, not resistances.",
                "No strain-rate effects on the target's stiffness or strength. Higher modes are not analysed: a "
                "member target is idealised by its static shape (Rayleigh) or its first mode, and the sheet "
                "warns where the two differ enough for higher modes to matter.",
                "Load factors and load combinations are not applied.",
            ),
            ("reaction_force", "displacement"),
            "governing_model",
        ),
        Scope(
            "seismic",
            "Earthquake actions",
            "Earthquake actions to AS 1170.4–2007 incl. Amdt 2 (2018) by the equivalent static method "
            "(AS 1170.4–2007 Cl 6.2–6.3), with the spectrum in the acceleration–velocity–displacement form "
            "(Unified model, Sec. 2).",
            (
                "The structure is regular and responds in its first mode; its period is given or "
                "estimated by AS 1170.4–2007 Cl 6.2.3.",
                "The site sub-soil class, hazard factor and importance level are as stated in the input.",
                "Spectral values are at 5 % damping, as in AS 1170.4–2007 Table 6.4.",
            ),
            (
                "Not covered: a minimum base shear, torsion and accidental eccentricity, inter-storey drift "
                "and P-delta effects, parts and components, vertical earthquake actions, and dynamic (modal "
                "or time-history) analysis.",
                "Table 6.5(A) is built in for steel and concrete only; the Cl 4.2 site classification rules "
                "are not encoded.",
                "AS 1170.4:2024 is not implemented.",
            ),
            ("base_shear", "spectral_acceleration", "impact_reaction_force"),
            "governing_action",
        ),
        Scope(
            "pier-collision",
            "Vehicle collision with a bridge pier",
            "Vehicle collision actions on a bridge pier from first principles (Unified model, Section 5) and "
            "to EN 1991-1-7:2006 Annex C, compared with code equivalent static loads.",
            (
                "The vehicle is a mass on a linear crushing spring; the pier is a lumped mass on a spring "
                "(given, or from an Euler–Bernoulli column with its Rayleigh effective mass at the impact "
                "point).",
                "Contact is compression-only: loading on the vehicle's crushing stiffness, unloading by "
                "the coefficient of restitution ν (the preset's or as given); the pier's support has "
                "viscous damping.",
                "The speed at the pier follows the stated approach distance and deceleration "
                "(EN 1991-1-7:2006 Annex C, C.3).",
            ),
            (
                "No member capacity check and no local effects at the contact: the sheet gives actions, "
                "not resistances.",
                "The design force is a first-principles demand; the code loads it is compared with are "
                "quoted, not re-derived.",
                "Load factors and load combinations are not applied.",
            ),
            ("design_force",),
            "governing_model",
        ),
        Scope(
            "spectrum",
            "Response spectra of a ground record or pulse",
            "Elastic response spectra of a ground-acceleration record or pulse in the four formats of the "
            "Unified model, Sec. 3 (RSA, RSV, RSD, acceleration–displacement), with the tri-linear A–V–D fit.",
            (
                "The record is piecewise linear between its samples and zero after its end; the oscillator "
                "response is exact for that excitation (Nigam & Jennings (1969)), free vibration after the "
                "end included.",
                "Linear single-degree-of-freedom oscillators with viscous damping at the stated ratio.",
                "The tri-linear fit takes Amax, Vmax and Dmax as the peaks over the period grid; a "
                "displacement plateau is recognised only within the grid (the rule is stated on the sheet).",
            ),
            (
                "No record processing beyond the stated scale and optional polynomial baseline correction "
                "(no filtering, no instrument correction).",
                "The AS 1170.4 overlay is the code's elastic spectrum for comparison; it is not a design "
                "check of any structure.",
                "Inelastic (constant-ductility) spectra are not computed.",
            ),
            ("max_acceleration", "max_velocity", "max_displacement"),
            None,
        ),
    )
}


def _code_scope(name: str) -> Scope:
    """The seismic scope of a case under a pluggable code (provisions.seismic), from the code's own statement."""
    from actions_cli.provisions import seismic as codes

    code = codes.code(name)
    base = SCOPES["seismic"]
    return Scope(
        "seismic",
        base.title,
        f"Earthquake actions to {code.title}: the site hazard and the elastic site spectrum in the "
        "acceleration–velocity–displacement form (Unified model, Sec. 2), and the code's equivalent static "
        "method where this tool builds it in.",
        (
            "The structure is regular and responds in its first mode; its period is given.",
            "The site's parameters and class are as stated in the input; built-in values are those the "
            f"sheet cites ({code.built_in}).",
        ),
        (code.scope, "Load factors and load combinations are not applied."),
        base.design_actions,
        base.governing_key,
    )


def scope_of(command: str, keys: list[str]) -> Scope:
    """The scope of a file's sheets: its command's, or the variant its cases are under (one
    seismic code other than AS 1170.4); cases under different codes share a general statement."""
    variants = {k for k in keys if k}
    if not variants:
        return SCOPES[command]
    if len(variants) == 1 and not any(k == "" for k in keys):
        return _code_scope(variants.pop().split(":", 1)[1])
    base = SCOPES[command]
    return Scope(
        command,
        base.title,
        "Earthquake actions under the seismic code each case names (AS 1170.4–2007 incl. Amdt 2 (2018) "
        "unless stated), with the spectrum in the acceleration–velocity–displacement form (Unified model, Sec. 2).",
        base.assumptions,
        base.limitations + tuple(_code_scope(k.split(":", 1)[1]).limitations[0] for k in sorted(variants)),
        base.design_actions,
        base.governing_key,
    )
