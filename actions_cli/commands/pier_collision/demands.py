"""The demand models side by side and the design force: momentum transfer (Unified model,
Eq. 4a), the hard model (Section 4, for reference only), the generalised model (Section 5,
Figure 13), EN 1991-1-7:2006 Annex C (force, Eq. (C.1), and duration), the 2DOF time history
(Section 5, Figure 9); the design force, the largest of the generalised model, Annex C and the
2DOF support reaction, and the model that governs it; no impact when the vehicle stops
before the pier (Annex C, C.3)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from actions_cli.commands import design_value
from actions_cli.errors import CalculationError
from actions_cli.mechanics import contact, twodof
from actions_cli.mechanics import impact as mech
from actions_cli.provisions import en1991_1_7 as en
from actions_cli.sheet import CaseSheet, Quantity, Table

from .common import q, shown
from .pier import PierModel

GOVERNING = {
    "generalised": "generalised model",
    "en": "EN 1991-1-7 Annex C",
    "th": "time history (2DOF)",
}
"""Text of the ``governing_model`` result, by model."""

RULE_MODEL = {"simplified": "generalised", "time-history": "th"}
"""The model a case's ``design_model`` names (``envelope``: the largest of the three)."""


def demand_curves(m, k, nu, M, K, zeta, v, rule=design_value.ENVELOPE):
    """The demand models against impact speed, vectorised (SI: kg, N/m, m/s → N).

    Returns a dict of arrays broadcast over the arguments: ``generalised`` (Section 5 with
    Eq. 4a), ``en`` (EN 1991-1-7 Annex C, vr·√(km)), ``th`` (2DOF peak support reaction with
    the contact honouring ν, :func:`contact.soft_peaks`), ``contact`` (2DOF peak contact
    force), ``complete`` (False where a 2DOF run could not finish: NaN values there) and
    ``design`` (by ``rule``, the case's ``design_model``: the largest of the first three, or
    the model it names). ``v`` must be positive.
    """
    m, k, nu, M, K, zeta, v = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (m, k, nu, M, K, zeta, v)))
    V = mech.target_velocity(m, nu, v, M)
    A, _ = mech.generalised_response(V, mech.natural_period(M, K), mech.projectile_period(m, k))
    curves = {"generalised": M * A, "en": en.annex_c_force(v, k, m)}
    th = contact.soft_peaks(m, k, M, K, zeta, v, nu)
    curves.update(th=th.reaction_force, contact=th.contact_force, complete=th.complete)
    if rule == design_value.ENVELOPE:
        curves["design"] = np.maximum(np.maximum(curves["generalised"], curves["en"]), curves["th"])
    else:
        curves["design"] = curves[RULE_MODEL[rule]]
    return curves


@dataclass(frozen=True)
class Demands:
    """The demand models' results for one case, and the design force they give."""

    Tm: float
    V: float
    F_h: float
    F_gen: float
    F_en: float
    F_th: float
    F_c: float
    th: Any
    F_d: float
    governing: str


def demand_models(sheet: CaseSheet, *, m, k, nu, vr, pier: PierModel, rule: str) -> Demands:
    """Every demand model on the sheet, then the design force and the model that governs it."""
    M, T = pier.M, pier.T
    Tm = sheet.step("Natural period of the vehicle on its crushing spring", mech.projectile_period, m=m, k=k)
    sheet.result("vehicle_period", "Vehicle period T_m", Tm, "s")

    V = sheet.step(
        "Velocity of the pier after impact (momentum transfer)", mech.target_velocity, m=m, nu=nu, v0=vr, M=M
    )
    sheet.result("target_velocity", "Pier velocity V (Eq. 4a)", V, "m/s")

    # Section 4: hard vehicle, for reference only.
    A_h = sheet.step("Hard model acceleration (for reference only)", mech.hard_acceleration, V=V, T=T)
    F_h = sheet.step(
        "Hard model force (for reference only)",
        mech.inertia_force,
        M=M,
        A=A_h,
        note="treats the vehicle as rigid; not used for the design force",
    )

    F_gen = _generalised(sheet, M=M, V=V, T=T, Tm=Tm)
    F_en = _en_annex_c(sheet, m=m, k=k, vr=vr)
    th = _two_dof(sheet, m=m, k=k, nu=nu, vr=vr, pier=pier)
    F_th, F_c = float(th.reaction_force), float(th.contact_force)
    governing, F_d = _design_force(sheet, {"generalised": F_gen, "en": F_en, "th": F_th}, rule)
    return Demands(Tm=Tm, V=V, F_h=F_h, F_gen=F_gen, F_en=F_en, F_th=F_th, F_c=F_c, th=th, F_d=F_d, governing=governing)


def _generalised(sheet: CaseSheet, *, M, V, T, Tm) -> float:
    """Section 5: the generalised model's force."""
    sheet.step(
        "Force cap of the soft vehicle (radial line for T_m meets the hyperbola)", mech.peak_force_cap, M=M, V=V, Tm=Tm
    )
    F_gen = sheet.step(
        "Generalised model: the force capped where T ≤ T_m, the hard-model force where T > T_m",
        mech.generalised_force,
        M=M,
        V=V,
        T=T,
        Tm=Tm,
        note=f"T = {q(T, 's')}, T_m = {q(Tm, 's')}",
    )
    sheet.result("generalised_force", "Generalised force", F_gen, "N")
    return F_gen


def _en_annex_c(sheet: CaseSheet, *, m, k, vr) -> float:
    """EN 1991-1-7 Annex C: the hard-impact force and its duration."""
    F_en = sheet.step(
        "EN 1991-1-7 Annex C hard-impact force (rigid, immobile structure)", en.annex_c_force, vr=vr, k=k, m=m
    )
    dt_en = sheet.step("EN 1991-1-7 Annex C force duration", en.annex_c_duration, m=m, k=k)
    sheet.result("en_annex_c_force", "EN Annex C force", F_en, "N")
    sheet.result("en_annex_c_duration", "EN Annex C duration Δt", dt_en, "s")
    return F_en


def _two_dof(sheet: CaseSheet, *, m, k, nu, vr, pier: PierModel):
    """Section 5, Figure 9: the 2DOF time history with the contact honouring ν (a :class:`contact.ContactRun`)."""
    M, K, zeta = pier.M, pier.K, pier.zeta
    sheet.step("Dashpot of the pier support", shown(twodof.dashpot_coefficient, K="MN/m"), zeta=zeta, K=K, M=M)
    try:
        th = contact.hysteretic_contact(m, k, M, K, zeta, vr, nu)
    except contact.IncompleteRunError as exc:
        raise CalculationError(f"{exc}; no peak is reported") from None
    F_th, t_th = th.reaction_force, th.time_of_peak_reaction
    F_c, t_c = th.contact_force, th.time_of_peak_contact
    x_th = th.displacement
    ref_2dof = (
        "Unified model, Section 5, Figure 9: 2DOF, compression-only contact (loading k, unloading "
        f"{'k' if nu == 1 else 'rigid' if nu == 0 else 'k/ν²'}: restitution ν = {nu:g}), support spring K with "
        "dashpot c; exact piecewise solution"
    )
    sheet.record(  # a peak of the exact time history: no closed form
        "2DOF time history: peak support reaction",
        ref_2dof,
        r"F_R = \max_t K\,x_t(t)",
        Quantity.from_si(F_th, "N"),
        substituted=rf"{Quantity.from_si(K, 'N/m', 'MN/m').latex()} \times "
        rf"{Quantity.from_si(x_th, 'm', 'mm').latex()}",
        note=f"at t = {t_th:.4g} s; peak pier displacement {q(x_th, 'm', 'mm')}",
    )
    sheet.record(  # a peak of the exact time history: no closed form
        "2DOF time history: peak contact force",
        ref_2dof,
        r"F_c = \max_t k\,(x_p - x_t)",
        Quantity.from_si(F_c, "N"),
        note=f"at t = {t_c:.4g} s; {th.contacts} contact(s); the run ends at t = {th.end_time:.4g} s",
    )
    sheet.record(  # a peak of the exact time history: no closed form
        "2DOF time history: largest reverse (rebound) support reaction",
        ref_2dof,
        r"F_{R,min} = \min_t K\,x_t(t)",
        Quantity.from_si(th.reaction_force_min, "N"),
        note=f"at t = {th.time_of_min_reaction:.4g} s",
    )
    sheet.result("th_reaction_force", "2DOF reaction", F_th, "N")
    sheet.result("th_contact_force", "2DOF contact force", F_c, "N")
    sheet.result("th_reaction_force_min", "2DOF reverse (rebound) reaction", th.reaction_force_min, "N")
    return th


_SYMBOLS = {"generalised": "F_{gen}", "en": "F_{EN}", "th": "F_R"}
_RULE_KEYS = {"generalised": "simplified", "en": "en", "th": "time-history"}


def _design_force(sheet: CaseSheet, candidates: dict[str, float], rule: str) -> tuple[str, float]:
    """The design force by the case's rule (default: the largest of the candidates); returns (model, F_d)."""
    models = [design_value.ModelValue(_RULE_KEYS[n], GOVERNING[n], _SYMBOLS[n], f) for n, f in candidates.items()]
    title = (
        "Design force: the largest of the generalised model, EN 1991-1-7 Annex C and the 2DOF reaction"
        if rule == design_value.ENVELOPE
        else "Design force"
    )
    chosen, F_d = design_value.record_design_force(sheet, models, rule, title=title, symbol="F_d")
    governing = next(n for n in candidates if GOVERNING[n] == chosen.name)
    sheet.result("design_force", "Design force F_d", F_d, "N")
    sheet.result("governing_model", "Governing model", GOVERNING[governing])
    how = (
        "largest of the generalised model, EN 1991-1-7 Annex C and the 2DOF time history"
        if rule == design_value.ENVELOPE
        else f"design_model: {rule}"
    )
    sheet.model = f"Vehicle collision on a pier: design force from the {GOVERNING[governing]} ({how})"
    return governing, F_d


def no_impact(sheet: CaseSheet, *, v0, a, s) -> None:
    """The vehicle stops before the pier (Annex C, C.3): a warning, and a design force of 0."""
    s_b = v0**2 / (2.0 * a)
    message = (
        f"The vehicle stops before it reaches the pier: at {q(v0, 'm/s', 'km/h')} with a deceleration "
        f"of {q(a, 'm/s^2')} it stops in {q(s_b, 'm')}, within the {q(s, 'm')} to the pier "
        "(EN 1991-1-7 Annex C, C.3). No impact: impact speed and design force are 0."
    )
    sheet.warn(message)
    sheet.model = "Vehicle collision on a pier: no impact (the vehicle stops before the pier)"
    sheet.record(  # a rule: no impact, no force (Annex C, C.3)
        "Design force: no impact",
        "EN 1991-1-7:2006 Annex C, C.3 (v_r = 0)",
        r"F_d = 0",
        Quantity.from_si(0.0, "N"),
        note="no demand model or 2DOF run is made",
    )
    sheet.result("design_force", "Design force F_d", 0.0, "N")
    sheet.result("governing_model", "Governing model", "none: the vehicle stops before the pier")


def models_table(sheet: CaseSheet, d: Demands, pier: PierModel) -> None:
    """The table of the demand models side by side, saying which enter the design force."""
    T, Tm = pier.T, d.Tm
    used = {"generalised": "yes", "en": "yes", "th": "yes"}
    used[d.governing] = "yes — governs"
    if T <= Tm:
        hard_why = (
            "no, reference only: it treats the vehicle as rigid (instantaneous momentum transfer); the vehicle "
            f"crushes over T_m = {Tm:.3g} s ≥ T = {T:.3g} s, which delays the transfer (Section 5), so it "
            "overstates the force"
        )
    else:
        hard_why = (
            f"no, reference only: it treats the vehicle as rigid; with T = {T:.3g} s > T_m = {Tm:.3g} s "
            "the generalised model equals it"
        )
    rows = [
        ["Hard model (rigid vehicle)", "Unified model, Section 4", q(d.F_h, "N"), hard_why],
        ["Generalised model", "Unified model, Section 5", q(d.F_gen, "N"), used["generalised"]],
        ["EN 1991-1-7 Annex C", "EN 1991-1-7 Annex C, Eq. (C.1)", q(d.F_en, "N"), used["en"]],
        ["2DOF support reaction", "Unified model, Section 5 (2DOF)", q(d.F_th, "N"), used["th"]],
        [
            "2DOF contact force",
            "Unified model, Section 5 (2DOF)",
            q(d.F_c, "N"),
            "no: the force on the pier face, for local checks at the impact point",
        ],
    ]
    sheet.tables.append(
        Table(
            "Demand models side by side", "steps above", ["Model", "Reference", "Force", "In the design force?"], rows
        )
    )


def model_warnings(sheet: CaseSheet, d: Demands, pier: PierModel, *, m, nu, damping_given: bool) -> None:
    """Warnings and notes on the models: the generalised model below the 2DOF, the contact force, damping."""
    M, T, Tm = pier.M, pier.T, d.Tm
    F_gen, F_th, F_c, F_d = d.F_gen, d.F_th, d.F_c, d.F_d
    if F_gen < F_th:
        if T <= Tm:
            heavy = "a heavy vehicle (m ≳ M) on a stiff pier" if m >= 0.5 * M else "a stiff pier"
            why = (
                f"{heavy} (m/M = {m / M:.3g}, T = {T:.3g} s ≤ T_m = {Tm:.3g} s). Its cap (1+ν)·v·√(k·m)·M/(m+M) "
                "comes from 2DOF analyses of light projectiles and is unconservative here, where the vehicle "
                "crushes against an almost immobile pier as EN 1991-1-7 Annex C assumes."
            )
        else:
            why = (
                f"T = {T:.3g} s > T_m = {Tm:.3g} s, so the generalised model is the hard model with ν = {nu:g}, "
                "while the 2DOF contact spring rebounds elastically and delivers more momentum: review the "
                "coefficient of restitution."
            )
        sheet.warn(
            f"The generalised model ({q(F_gen, 'N')}) is below the 2DOF time history ({q(F_th, 'N')}): "
            f"{why} It is not used alone for design: the design force is the largest of the three."
        )
    if F_c > F_d:
        sheet.notes.append(
            f"The 2DOF peak contact force ({q(F_c, 'N')}) exceeds the design force ({q(F_d, 'N')}): use it for "
            "local checks at the impact point (shear, punching); the design force is the equivalent static force "
            "on the idealised pier."
        )
    sheet.notes.append(
        "The design force is the equivalent static force at the impact point of the idealised pier (spring force "
        "K·x); base shear and moments follow from applying it to the pier at the impact height."
    )
    sheet.notes.append(
        "The 2DOF contact spring unloads elastically, returning the crushing energy (about ν = 1 on a rigid "
        f"pier); the momentum models use ν = {nu:g} and EN Annex C has none. Where the peak reaction comes after "
        "separation the 2DOF value is conservative for a vehicle that crushes plastically."
    )
    if not damping_given:
        sheet.notes.append(f"Damping ζ = {pier.zeta * 100:g} % (the default) is used by the 2DOF dashpot only.")
