"""The impact's time history: the 2DOF model with contact honouring ν (rigid or hysteretic), exact."""

from __future__ import annotations

from actions_cli.citations import PAPER, Ref
from actions_cli.cases.impact import ImpactCase
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, Quantity

from .results import RESULTS


def contact_note(case: ImpactCase) -> tuple[str, str]:
    """Title and statement of the contact law the time history uses."""
    nu = case.projectile.restitution
    if not case.projectile.is_soft:
        return (
            "rigid-contact limit (2DOF)",
            "Rigid contact (the limit k → ∞ of the 2DOF model of Section 5, Figure 9): each impact is "
            f"instantaneous, conserves momentum and reverses the relative velocity times ν = {nu:g} (Newton's "
            "restitution, as in Eq. 4a); with ν = 0 the bodies move together on K with mass m + M while the "
            f"contact force {'m(Mg + Kx + cẋ)' if case.projectile.is_downward else 'm(Kx + cẋ)'}/(m + M) is "
            "compressive, then separate. Every impact is found.",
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


def record_time_history(sheet: CaseSheet, case: ImpactCase, result) -> None:
    """The time history's steps, results, warning and note (``result``: an ImpactResult)."""
    from actions_cli.mechanics import twodof

    p, t, run = case.projectile, case.target, result.run
    K = result.target.K
    sheet.step(
        "Dashpot of the target's support (2DOF model)",
        twodof.dashpot_coefficient,
        value=result.target.c,
        zeta=t.damping,
        K=K,
        M=t.mass,
    )
    if result.weight is not None:
        w = result.weight
        sheet.step(
            "Weight of the downward projectile (acts on it throughout the time history)",
            mech.projectile_weight,
            value=w.W,
            m=p.mass,
            g=w.g,
        )
        sheet.step(
            "Static deflection of the target under the projectile at rest (from its own static position)",
            mech.static_deflection,
            value=w.x_static,
            W=w.W,
            K=K,
        )
    name, law = contact_note(case)
    _record_run(sheet, case, result, name=name)
    member = t.member is not None
    sheet.report(RESULTS["th_reaction_force"], run.reaction_force, label=MEMBER_TH_LABEL if member else None)
    sheet.report(RESULTS["th_displacement"], run.displacement)
    if p.is_soft:
        sheet.report(RESULTS["th_contact_force"], run.contact_force)
    sheet.report(RESULTS["th_time_of_peak_reaction"], run.time_of_peak_reaction)
    sheet.report(RESULTS["th_reaction_force_min"], run.reaction_force_min)
    sheet.report(RESULTS["th_acceleration"], run.acceleration)
    duration = case.time_history.duration
    if not run.peak_found:
        sheet.warn(
            f"The time history ends at {run.end_time:.4g} s (the duration given) before the target's first "
            "displacement peak: its values are those at the end of the duration, not peaks. Lengthen "
            "time_history.duration or omit it."
        )
    if duration:
        end = " (the duration given)."
    elif result.weight is not None:
        end = (
            ", once the projectile rests on the target for good: the energy of the motion about the static "
            "position under the projectile's weight no longer lets the contact force fall to zero, nor any later "
            "displacement, reaction, acceleration or contact force exceed the peaks found. Every re-contact is "
            "found up to then (an impact slower than 10⁻⁹ of the first impact speed counts as plastic); a run "
            "still bouncing after 2000 contact phases fails rather than report a partial peak."
        )
    else:
        end = (
            ", once the projectile cannot reach the target again and the target has passed its first peak "
            "and its first reverse peak after the last separation."
        )
    reaction = (
        "The support reaction is the whole force the support carries, R = K·x + c·ẋ (spring and dashpot); "
        "the displacement-derived force is K·Δ."
    )
    if member:
        reaction = (
            "The time history's force at the impact point is K·x + c·ẋ of the idealised member (spring and "
            "dashpot); the design force is applied as an equivalent static load there."
        )
    accel = (
        "The peak target acceleration is the physical |ẍ| of the target in the time history"
        + (" between impacts (a rigid impact is a jump in velocity)" if not p.is_soft else "")
        + "; the design acceleration A = F/M is a pseudo-acceleration."
    )
    sheet.notes.append(
        f"{law} The target's dashpot c = 2ζ√(KM) acts in parallel with K; {run.contacts} contact(s). {reaction} "
        f"{accel} The run ends at {run.end_time * 1e3:.4g} ms{end}"
    )
    if result.weight is not None:
        sheet.notes.append(weight_note(result))


MEMBER_TH_LABEL = "Time-history peak force K·x + c·ẋ at the impact point"


def weight_note(result) -> str:
    """What the time history assumes about weight (a downward projectile)."""
    w = result.weight
    return (
        f"Downward projectile: its weight mg = {w.W / 1e3:.4g} kN acts on it in every phase of the time history — "
        "in contact, moving with the target, and in flight after a separation, so that it falls back and strikes "
        "again. The target's own weight is in equilibrium with its support before the impact: its displacement "
        f"is measured from that static position, and the projectile at rest deflects it by mg/K = "
        f"{w.x_static * 1e3:.4g} mm more. The paper's simplified models (Sections 4 and 5) neglect the "
        "projectile's weight; the design envelope takes the time history where it is larger."
    )


def _record_run(sheet: CaseSheet, case: ImpactCase, result, *, name: str) -> None:
    """The time history's peaks as steps (exact values of the run; the rule is each step's symbol)."""
    p, t, run = case.projectile, case.target, result.run
    K, v0 = result.target.K, result.momentum.v0
    ref = Ref(PAPER, "Section 5, Figure 9: 2DOF model solved exactly phase by phase")
    run_text = f"m = {p.mass:g} kg, M = {t.mass:g} kg, K = {K / 1e3:.4g} kN/m, ζ = {t.damping * 100:.3g} %, "
    run_text += f"V0 = {v0:.4g} m/s, ν = {p.restitution:g}"
    if p.is_soft:
        run_text += f", k = {result.k / 1e3:.4g} kN/m"
    if result.weight is not None:
        run_text += f", the projectile's weight mg = {result.weight.W / 1e3:.4g} kN acting throughout"
    records = [
        (
            "peak support reaction K·x + c·ẋ (spring and dashpot)",
            r"F_{TH} = \max_t \left(K\,x(t) + c\,\dot{x}(t)\right)",
            run.reaction_force,
            "N",
            None,
            "F_{TH}",
        ),
        ("time of the peak reaction", r"t_{peak}", run.time_of_peak_reaction, "s", None, "t_{peak}"),
        ("peak target displacement", r"\Delta_{TH} = \max_t x(t)", run.displacement, "m", "mm", r"\Delta_{TH}"),
        (
            "largest reverse (rebound) reaction",
            r"F_{TH,min} = \min_t \left(K\,x(t) + c\,\dot{x}(t)\right)",
            run.reaction_force_min,
            "N",
            None,
            r"F_{TH,min}",
        ),
        (
            "peak target acceleration (physical)",
            r"a_{TH} = \max_t |\ddot{x}(t)|",
            run.acceleration,
            "m/s^2",
            None,
            r"a_{TH}",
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
