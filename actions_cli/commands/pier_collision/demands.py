"""The demand models side by side and the design force: momentum transfer (Unified model,
Eq. 4a), the hard model (Section 4, for reference only), the generalised model (Section 5,
Figure 13), EN 1991-1-7:2006+A1:2014 Annex C (force, Eq. (C.1), and duration), the 2DOF time
history (Section 5, Figure 9); the design force, the largest of the generalised model, Annex C
and the 2DOF support reaction, and the model that governs it; no impact when the vehicle stops
before the pier (Annex C, C.3).

One engine: :func:`solve_demands` builds the collision as an ``actions impact`` problem
(:func:`impact_problem`: the vehicle the projectile, the pier the target) and solves it with the
impact command's :func:`~actions_cli.commands.impact.solve`; only EN Annex C and the design
choice among the three models are computed here. The steps are laid out in the pier's own words
(``record_demands``), from that solution. :func:`demand_curves` is the vectorised form of the
same models (:mod:`actions_cli.mechanics.collision`) for the design chart and covered speeds.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import ValidationError

from actions_cli.citations import EN1991_1_7, PAPER, Ref, Refs
from actions_cli.cases.impact import ImpactCase
from actions_cli.commands import design_value
from actions_cli.commands.impact import ImpactResult
from actions_cli.commands.impact import solve as solve_impact
from actions_cli.errors import CalculationError
from actions_cli.mechanics import collision, twodof
from actions_cli.mechanics import impact as mech
from actions_cli.provisions import en1991_1_7 as en
from actions_cli.sheet import CaseSheet, Quantity, Table

from .common import q, shown
from .pier import PierModel
from .results import RESULTS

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

    Returns a dict of arrays broadcast over the arguments: ``generalised`` and ``th``, ``contact``,
    ``complete`` (:func:`actions_cli.mechanics.collision.momentum_demand`: the generalised model
    with Eq. 4a; the 2DOF peak support reaction and contact force, False where a 2DOF run could
    not finish, NaN values there), ``en`` (EN 1991-1-7 Annex C, vr·√(km)) and ``design`` (by
    ``rule``, the case's ``design_model``: the largest of the generalised model, Annex C and the
    2DOF reaction, or the model it names). ``v`` must be positive.
    """
    demand = collision.momentum_demand(m, k, nu, M, K, zeta, v)
    curves = {
        "generalised": demand.generalised,
        "en": np.broadcast_to(en.annex_c_force(np.asarray(v, float), k, m), demand.generalised.shape),
        "th": demand.th,
        "contact": demand.contact,
        "complete": demand.complete,
    }
    if rule == design_value.ENVELOPE:
        curves["design"] = np.maximum(np.maximum(curves["generalised"], curves["en"]), curves["th"])
    else:
        curves["design"] = curves[RULE_MODEL[rule]]
    return curves


@dataclass(frozen=True)
class Demands:
    """The demand models' results for one case (SI), and the design force they give.

    ``impact`` is the impact command's solution of the collision (the vehicle the projectile,
    the pier the target): momentum transfer, the hard and generalised models and the 2DOF time
    history. EN 1991-1-7 Annex C and the design choice among the three models are the pier's own.
    """

    impact: ImpactResult
    F_en: float  # EN 1991-1-7 Annex C force [N]
    dt_en: float  # EN 1991-1-7 Annex C duration [s]
    models: tuple[design_value.ModelValue, ...]  # generalised, EN, 2DOF
    chosen: design_value.ModelValue

    @property
    def Tm(self) -> float:
        """The vehicle's period on its crushing spring [s]."""
        return self.impact.Tm  # type: ignore[return-value]

    @property
    def V(self) -> float:
        """The pier's velocity after impact, Eq. (4a) [m/s]."""
        return self.impact.V

    @property
    def A_h(self) -> float:
        """The hard model's acceleration [m/s²] (reference only)."""
        return self.impact.hard[0]

    @property
    def F_h(self) -> float:
        """The hard model's force [N] (reference only)."""
        return self.impact.hard[2]

    @property
    def F_cap(self) -> float:
        """The soft vehicle's force cap [N]."""
        return self.impact.simplified.F_cap  # type: ignore[return-value]

    @property
    def F_gen(self) -> float:
        """The generalised model's force [N]."""
        return self.impact.simplified.F

    @property
    def c(self) -> float:
        """The pier's dashpot [N·s/m]."""
        return self.impact.target.c

    @property
    def th(self) -> Any:
        """The 2DOF run (mechanics.contact.ContactRun)."""
        return self.impact.run

    @property
    def F_th(self) -> float:
        return float(self.th.reaction_force)

    @property
    def F_c(self) -> float:
        return float(self.th.contact_force)

    @property
    def F_d(self) -> float:
        return self.chosen.force

    @property
    def governing(self) -> str:
        """The governing model's short name ("generalised", "en" or "th")."""
        return next(n for n, text in GOVERNING.items() if text == self.chosen.name)


_SYMBOLS = {"generalised": "F_{gen}", "en": "F_{EN}", "th": "F_R"}
_RULE_KEYS = {"generalised": "simplified", "en": "en", "th": "time-history"}


def _si(value: float, unit: str) -> str:
    """An SI value as the quantity text a case takes (``repr`` keeps every bit of the float)."""
    return f"{value!r} {unit}"


def impact_problem(*, m, k, nu, vr, pier: PierModel, rule: str) -> ImpactCase:
    """The collision as an impact problem: the vehicle (m, k, ν) at the impact speed vr the
    projectile, the pier's lumped model the target (validated as an ``actions impact`` case).

    The target is given by the pier's primary value (its period where that is what was given
    or derived first, else its stiffness), so that the impact solution's T and K are the pier's."""
    target: dict[str, Any] = {"mass": _si(pier.M, "kg"), "damping": pier.zeta}
    if pier.primary == "period":
        target["period"] = _si(pier.T, "s")
    else:
        target["stiffness"] = _si(pier.K, "N/m")
    projectile = {"mass": _si(m, "kg"), "velocity": _si(vr, "m/s"), "stiffness": _si(k, "N/m"), "restitution": nu}
    data = {"name": "pier collision", "projectile": projectile, "target": target, "design_model": rule}
    try:
        return ImpactCase.model_validate(data)
    except ValidationError as exc:  # a derived value (a column's K, say) beyond the range computed with
        first = exc.errors()[0]
        where = ".".join(str(x) for x in first["loc"])
        raise CalculationError(f"the collision as an impact problem: {where}: {first['msg']}") from None


def solve_demands(*, m, k, nu, vr, pier: PierModel, rule: str) -> Demands:
    """Every demand model at the impact speed, and the design force by the case's rule (pure):
    the impact command's solve of the collision, with EN 1991-1-7 Annex C beside it."""
    impact = solve_impact(impact_problem(m=m, k=k, nu=nu, vr=vr, pier=pier, rule=rule))
    F_en, dt_en = float(en.annex_c_force(vr=vr, k=k, m=m)), float(en.annex_c_duration(m=m, k=k))
    forces = {"generalised": impact.simplified.F, "en": F_en, "th": float(impact.run.reaction_force)}
    models = tuple(design_value.ModelValue(_RULE_KEYS[n], GOVERNING[n], _SYMBOLS[n], f) for n, f in forces.items())
    chosen, _ = design_value.choose(list(models), rule)
    return Demands(impact, F_en, dt_en, models, chosen)


def record_demands(sheet: CaseSheet, d: Demands, *, m, k, nu, vr, pier: PierModel, rule: str) -> None:
    """Every demand model on the sheet, then the design force and the model that governs it."""
    M, T = pier.M, pier.T
    sheet.step("Natural period of the vehicle on its crushing spring", mech.projectile_period, value=d.Tm, m=m, k=k)
    sheet.report(RESULTS["vehicle_period"], d.Tm)
    sheet.step(
        "Velocity of the pier after impact (momentum transfer)",
        mech.target_velocity,
        value=d.V,
        m=m,
        nu=nu,
        v0=vr,
        M=M,
    )
    sheet.report(RESULTS["target_velocity"], d.V)
    # Section 4: hard vehicle, for reference only.
    sheet.step("Hard model acceleration (for reference only)", mech.hard_acceleration, value=d.A_h, V=d.V, T=T)
    sheet.step(
        "Hard model force (for reference only)",
        mech.inertia_force,
        value=d.F_h,
        M=M,
        A=d.A_h,
        note="treats the vehicle as rigid; not used for the design force",
    )
    _record_generalised(sheet, d, M=M, T=T)
    sheet.step(
        "EN 1991-1-7 Annex C hard-impact force (rigid, immobile structure)",
        en.annex_c_force,
        value=d.F_en,
        vr=vr,
        k=k,
        m=m,
    )
    sheet.step("EN 1991-1-7 Annex C force duration", en.annex_c_duration, value=d.dt_en, m=m, k=k)
    sheet.report(RESULTS["en_annex_c_force"], d.F_en)
    sheet.report(RESULTS["en_annex_c_duration"], d.dt_en)
    _record_two_dof(sheet, d, nu=nu, pier=pier)
    _record_design_force(sheet, d, rule)


def _record_generalised(sheet: CaseSheet, d: Demands, *, M, T) -> None:
    """Section 5: the generalised model's force."""
    sheet.step(
        "Force cap of the soft vehicle (radial line for T_m meets the hyperbola)",
        mech.peak_force_cap,
        value=d.F_cap,
        M=M,
        V=d.V,
        Tm=d.Tm,
    )
    sheet.step(
        "Generalised model: the force capped where T ≤ T_m, the hard-model force where T > T_m",
        mech.generalised_force,
        value=d.F_gen,
        M=M,
        V=d.V,
        T=T,
        Tm=d.Tm,
        note=f"T = {q(T, 's')}, T_m = {q(d.Tm, 's')}",
    )
    sheet.report(RESULTS["generalised_force"], d.F_gen)


def _record_two_dof(sheet: CaseSheet, d: Demands, *, nu, pier: PierModel) -> None:
    """Section 5, Figure 9: the 2DOF time history with the contact honouring ν."""
    M, K, zeta, th = pier.M, pier.K, pier.zeta, d.th
    sheet.step(
        "Dashpot of the pier support", shown(twodof.dashpot_coefficient, K="MN/m"), value=d.c, zeta=zeta, K=K, M=M
    )
    F_th, t_th = th.reaction_force, th.time_of_peak_reaction
    F_c, t_c = th.contact_force, th.time_of_peak_contact
    x_th = th.displacement
    unloading = "k" if nu == 1 else "rigid" if nu == 0 else "k/ν²"
    ref_2dof = Refs(
        Ref(
            PAPER,
            f"Section 5, Figure 9: 2DOF, compression-only contact (loading k, unloading {unloading}: "
            f"restitution ν = {nu:g}), support spring K with dashpot c",
        ),
        "exact piecewise solution",
    )
    sheet.record(  # a peak of the exact time history: no closed form
        "2DOF time history: peak support reaction",
        ref_2dof,
        r"F_R = \max_t \left(K\,x_t(t) + c\,\dot{x}_t(t)\right)",
        Quantity.from_si(F_th, "N"),
        note=f"at t = {t_th:.4g} s; spring and dashpot; peak pier displacement {q(x_th, 'm', 'mm')}",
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
        r"F_{R,min} = \min_t \left(K\,x_t(t) + c\,\dot{x}_t(t)\right)",
        Quantity.from_si(th.reaction_force_min, "N"),
        note=f"at t = {th.time_of_min_reaction:.4g} s",
    )
    sheet.report(RESULTS["th_reaction_force"], F_th)
    sheet.report(RESULTS["th_contact_force"], F_c)
    sheet.report(RESULTS["th_reaction_force_min"], th.reaction_force_min)


def _record_design_force(sheet: CaseSheet, d: Demands, rule: str) -> None:
    """The design force by the case's rule (default: the largest of the models)."""
    title = (
        "Design force: the largest of the generalised model, EN 1991-1-7 Annex C and the 2DOF reaction"
        if rule == design_value.ENVELOPE
        else "Design force"
    )
    design_value.record_choice(sheet, list(d.models), d.chosen, rule, title=title, symbol="F_d")
    sheet.report(RESULTS["design_force"], d.F_d)
    sheet.report(RESULTS["governing_model"], d.chosen.name)
    how = (
        "largest of the generalised model, EN 1991-1-7 Annex C and the 2DOF time history"
        if rule == design_value.ENVELOPE
        else f"design_model: {rule}"
    )
    sheet.model = f"Vehicle collision on a pier: design force from the {d.chosen.name} ({how})"


def no_impact(sheet: CaseSheet, *, v0, a, s, s_b) -> None:
    """The vehicle stops before the pier (Annex C, C.3): a warning, and a design force of 0."""
    message = (
        f"The vehicle stops before it reaches the pier: at {q(v0, 'm/s', 'km/h')} with a deceleration "
        f"of {q(a, 'm/s^2')} it stops in {q(s_b, 'm')}, within the {q(s, 'm')} to the pier "
        "(EN 1991-1-7 Annex C, C.3). No impact: impact speed and design force are 0."
    )
    sheet.warn(message)
    sheet.model = "Vehicle collision on a pier: no impact (the vehicle stops before the pier)"
    sheet.record(  # a rule: no impact, no force (Annex C, C.3)
        "Design force: no impact",
        Ref(EN1991_1_7, "Annex C, C.3 (v_r = 0)"),
        r"F_d = 0",
        Quantity.from_si(0.0, "N"),
        note="no demand model or 2DOF run is made",
    )
    sheet.report(RESULTS["design_force"], 0.0)
    sheet.report(RESULTS["governing_model"], "none: the vehicle stops before the pier")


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
        "The design force is the equivalent static force at the impact point of the idealised pier (the 2DOF "
        "reaction K·x + c·ẋ of spring and dashpot); base shear and moments follow from applying it to the pier "
        "at the impact height."
    )
    sheet.notes.append(
        "The 2DOF contact spring unloads elastically, returning the crushing energy (about ν = 1 on a rigid "
        f"pier); the momentum models use ν = {nu:g} and EN Annex C has none. Where the peak reaction comes after "
        "separation the 2DOF value is conservative for a vehicle that crushes plastically."
    )
    if not damping_given:
        sheet.notes.append(f"Damping ζ = {pier.zeta * 100:g} % (the default) is used by the 2DOF dashpot only.")
