"""The impact's time history: the 2DOF model with contact honouring ν (rigid or hysteretic), exact."""

from __future__ import annotations

from actions_cli.cases.impact import ImpactCase, Projectile
from actions_cli.errors import CalculationError
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, Quantity


def contact_note(case: ImpactCase) -> tuple[str, str]:
    """Title and statement of the contact law the time history uses."""
    nu = case.projectile.restitution
    if not case.projectile.is_soft:
        return (
            "rigid-contact limit (2DOF)",
            "Rigid contact (the limit k → ∞ of the 2DOF model of Section 5, Figure 9): each impact is "
            f"instantaneous, conserves momentum and reverses the relative velocity times ν = {nu:g} (Newton's "
            "restitution, as in Eq. 4a); with ν = 0 the bodies move together on K with mass m + M while the "
            "contact force m(Kx + cẋ)/(m + M) is compressive, then separate. Every impact is found.",
        )
    law = (
        "the elastic contact spring k of the paper"
        if nu == 1.0
        else f"loading along k; unloading and reloading along k/ν² = {1 / nu**2:.4g}·k from the permanent "
        "indentation δmax(1 − ν²), which returns the fraction ν² of the stored energy (an isolated impact on a "
        "rigid wall rebounds with exactly ν)"
        if nu > 0.0
        else "loading along k and rigid unloading (ν = 0): the bodies then move together while the contact "
        "force is compressive and below k·δmax"
    )
    return (
        "time history (2DOF)",
        "2DOF model (Section 5, Figure 9) with a compression-only bilinear hysteretic contact that honours the "
        f"restitution ν = {nu:g}: {law}.",
    )


def run_time_history(sheet: CaseSheet, case: ImpactCase, *, v0: float, K: float):
    """The time history of the impact: rigid contact (hard) or hysteretic contact (soft), exact."""
    from actions_cli.mechanics import contact, twodof

    p, t = case.projectile, case.target
    sheet.step(
        "Dashpot of the target's support (2DOF model)", twodof.dashpot_coefficient, zeta=t.damping, K=K, M=t.mass
    )
    duration = case.time_history.duration
    try:
        if p.is_soft:
            k = contact_stiffness(p)
            run = contact.hysteretic_contact(p.mass, k, t.mass, K, t.damping, v0, p.restitution, duration)
        else:
            run = contact.rigid_contact(p.mass, t.mass, K, t.damping, v0, p.restitution, duration)
    except contact.IncompleteRunError as exc:
        raise CalculationError(f"{exc}; no peak is reported") from None
    name, law = contact_note(case)
    _record_run(sheet, case, run, name=name, K=K, v0=v0)
    sheet.result("th_reaction_force", "Time-history peak reaction", run.reaction_force, "N")
    sheet.result("th_displacement", "Time-history peak displacement", run.displacement, "m", "mm")
    if p.is_soft:
        sheet.result("th_contact_force", "Time-history peak contact force", run.contact_force, "N")
    sheet.result("th_time_of_peak_reaction", "Time of the peak reaction", run.time_of_peak_reaction, "s")
    sheet.result("th_reaction_force_min", "Largest reverse (rebound) reaction", run.reaction_force_min, "N")
    if not run.peak_found:
        sheet.warn(
            f"The time history ends at {run.end_time:.4g} s (the duration given) before the target's first "
            "displacement peak: its values are those at the end of the duration, not peaks. Lengthen "
            "time_history.duration or omit it."
        )
    end = (
        " (the duration given)."
        if duration
        else ", once the projectile cannot reach the target again and the target has passed its first peak "
        "and its first reverse peak after the last separation."
    )
    sheet.notes.append(
        f"{law} The target's dashpot c = 2ζ√(KM) acts in parallel with K; {run.contacts} contact(s). "
        f"The run ends at {run.end_time * 1e3:.4g} ms{end}"
    )
    return run


def _record_run(sheet: CaseSheet, case: ImpactCase, run, *, name: str, K: float, v0: float) -> None:
    """The time history's peaks as steps (exact values of the run; the rule is each step's symbol)."""
    p, t = case.projectile, case.target
    ref = "Unified model, Section 5, Figure 9: 2DOF model solved exactly phase by phase"
    run_text = f"m = {p.mass:g} kg, M = {t.mass:g} kg, K = {K / 1e3:.4g} kN/m, ζ = {t.damping * 100:.3g} %, "
    run_text += f"V0 = {v0:.4g} m/s, ν = {p.restitution:g}"
    if p.is_soft:
        run_text += f", k = {contact_stiffness(p) / 1e3:.4g} kN/m"
    records = [
        ("peak reaction force K·x", r"F_{TH} = \max_t K\,x(t)", run.reaction_force, "N", None, "F_{TH}"),
        ("time of the peak reaction", r"t_{peak}", run.time_of_peak_reaction, "s", None, "t_{peak}"),
        ("peak target displacement", r"\Delta_{TH} = \max_t x(t)", run.displacement, "m", "mm", r"\Delta_{TH}"),
        (
            "largest reverse (rebound) reaction",
            r"F_{TH,min} = \min_t K\,x(t)",
            run.reaction_force_min,
            "N",
            None,
            r"F_{TH,min}",
        ),
    ]
    if p.is_soft:
        records.insert(2, ("peak contact force", r"P_{max} = \max_t P(t)", run.contact_force, "N", None, "P_{max}"))
    for i, (what, latex, value, unit, display, symbol) in enumerate(records):
        sheet.record(  # a peak of the exact time history: no closed form to substitute
            f"{name[0].upper()}{name[1:]}: {what}",
            ref,
            latex,
            Quantity.from_si(value, unit, display),
            symbol=symbol,
            note=run_text if i == 0 else "",
        )


def contact_stiffness(p: Projectile) -> float:
    return p.stiffness if p.stiffness is not None else float(mech.stiffness_from_period(p.mass, p.period))
