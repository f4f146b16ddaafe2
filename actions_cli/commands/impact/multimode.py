"""``member.analysis: multi-mode``: the member's modes in a time history with the projectile
(:mod:`actions_cli.mechanics.multimode`), and the design support reactions and moment as the
envelope of the equivalent static values and the multi-mode ones.

:func:`solve` → :class:`MultiModeResult` (SI, no sheet) → :func:`record`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actions_cli.citations import CHOPRA, CLOUGH_PENZIEN, Cite, PRZEMIENIECKI, Ref
from actions_cli.cases.impact import ImpactCase
from actions_cli.commands import member_target
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.errors import CalculationError
from actions_cli.mechanics import multimode
from actions_cli.mechanics.contact import IncompleteRunError
from actions_cli.mechanics.member_target import MemberSolution
from actions_cli.sheet import CaseSheet, FigureSpec, Quantity, Table

from .solve import projectile_period

CLOUGH = Ref(CLOUGH_PENZIEN, "Dynamics of Structures, 2nd ed., 1993", name="Clough & Penzien")
METHOD = Cite(
    "Modal superposition of the member's finite-element modes with modal damping, the projectile on the "
    "contact law, solved exactly phase by phase (",
    CLOUGH,
    "; ",
    Ref(CHOPRA).in_prose(),
    ")",
)
FORCES = Cite(
    "Mode-acceleration method: the member in equilibrium under the contact force and its inertia forces at "
    "every instant (",
    CLOUGH,
    ")",
)
MODAL = member_target.MODAL_RESULTS
ENVELOPE_MOMENT_LABEL = "Largest bending moment (envelope of the equivalent static and multi-mode)"
MULTI = "multi-mode"
STATIC = "equivalent static"


@dataclass(frozen=True)
class MultiModeResult:
    """The multi-mode analysis and the design envelope (SI).

    ``reactions`` / ``reactions_governing`` the design reaction at each support and which model
    gives it; ``max_moment``, ``max_moment_at``, ``moment_governing`` likewise for the moment;
    ``weight`` a downward projectile's weight m·g, which acts in every phase (0: horizontal).
    """

    fe: multimode.MemberFE
    selection: multimode.ModeSelection
    zeta: float
    residual_flexibility: float
    static: member_target.Effects
    reactions: tuple[float, ...]
    reactions_governing: tuple[str, ...]
    max_moment: float
    max_moment_at: float
    moment_governing: str
    weight: float = 0.0
    max_shear: float = 0.0  # the design shear: the larger of the static max |R_j| and max |V(x, t)|
    shear_governing: str = STATIC

    @property
    def run(self) -> multimode.ModalRun:
        return self.selection.used


def solve(case: ImpactCase, solution: MemberSolution, static: member_target.Effects, v0: float) -> MultiModeResult:
    """The multi-mode analysis of the impact's member target and the envelope with the equivalent
    static effects (pure); a downward projectile keeps its weight in every phase."""
    member = case.target.member
    assert member is not None
    p = case.projectile
    _, k = projectile_period(p)
    assert k is not None  # the case refuses a hard projectile with a multi-mode analysis
    g = STANDARD_GRAVITY if p.is_downward else 0.0
    return solve_member(
        solution,
        member.modes,
        static,
        m=p.mass,
        k=k,
        nu=p.restitution,
        zeta=case.target.damping,
        v0=v0,
        duration=case.time_history.duration,
        g=g,
    )


def solve_member(
    solution: MemberSolution, modes_used, static: member_target.Effects, *, m, k, nu, zeta, v0, duration=None, g=0.0
) -> MultiModeResult:
    """The multi-mode analysis of a member struck by a soft body (m, k, ν at v0, ``g`` the gravity on
    a downward one) and the envelope with the equivalent static effects ``static`` (pure; both
    commands: the impact's projectile, the pier's vehicle)."""
    model = solution.model
    fe = multimode.member_fe(model.support, model.EI, model.mu, model.L, model.a, model.lumped)
    try:
        selection = multimode.select_modes(fe, modes_used, m, k, nu, zeta, v0, duration, g=g)
    except (IncompleteRunError, ValueError) as exc:
        raise CalculationError(f"multi-mode analysis of the member: {exc}; no peak is reported") from None
    run = selection.used
    n = run.modes
    r_a = fe.flexibility - float(np.sum(fe.phi_a[:n] ** 2 / fe.omega[:n] ** 2))
    reactions, governing = envelope([abs(r) for r in static.loads.reactions], run.reactions)
    static_m = abs(static.loads.max_moment)
    if run.max_moment > static_m:
        moment, at, moment_governing = run.max_moment, run.max_moment_at, MULTI
    else:
        moment, at, moment_governing = static_m, static.loads.max_moment_at, STATIC
    static_v = max(abs(r) for r in static.loads.reactions)  # a point load's shear takes the reactions' values
    shear, shear_governing = (run.max_shear, MULTI) if run.max_shear > static_v else (static_v, STATIC)
    return MultiModeResult(
        fe,
        selection,
        zeta,
        max(r_a, 0.0),
        static,
        reactions,
        governing,
        moment,
        at,
        moment_governing,
        m * g,
        shear,
        shear_governing,
    )


def envelope(static, modal) -> tuple[tuple[float, ...], tuple[str, ...]]:
    """The larger of each pair of equivalent static and multi-mode magnitudes, and which model gives it."""
    values = tuple(max(s, d) for s, d in zip(static, modal, strict=True))
    governing = tuple(MULTI if d > s else STATIC for s, d in zip(static, modal, strict=True))
    return values, governing


def record(sheet: CaseSheet, result: MultiModeResult, body: str = "target") -> None:
    """The modes, the convergence, the multi-mode peaks and the design envelope, each a step
    (``body``: "target" on an impact sheet, "pier" on a pier-collision sheet)."""
    run, fe, sel = result.run, result.fe, result.selection
    n = run.modes
    sheet.scope = "multi-mode"  # the statement of scope: the member is analysed with its modes
    sheet.given_text(r"\text{analysis}", "member analysis", "multi-mode")
    sheet.given_text(r"n_{modes}", "modes of the multi-mode analysis", "auto" if sel.auto else str(n))
    sheet.given(r"\zeta", f"modal damping ratio, the same in every mode (the {body}'s damping)", result.zeta, "")
    sheet.tables.append(
        Table(
            f"Modes of the member used (the {n} lowest that move at the impact point)",
            Cite(
                "Hermite finite-element modes (",
                Ref(PRZEMIENIECKI, "Theory of Matrix Structural Analysis, 1968", name="Przemieniecki"),
                "); effective mass 1/φᵢ(a)² and share φᵢ(a)²/(ωᵢ² · 1/K) of the static flexibility at a (",
                Ref(CHOPRA, "Dynamics of Structures, 5th ed., 2017: modal contribution factors", name="Chopra"),
                ")",
            ),
            ["mode", "period T (s)", "ω (rad/s)", "share of the static flexibility at a", "effective mass at a (kg)"],
            [
                [
                    str(i + 1),
                    f"{fe.periods[i]:.4g}",
                    f"{fe.omega[i]:.4g}",
                    f"{fe.share[i]:.4f}",
                    f"{fe.effective_mass[i]:.4g}",
                ]
                for i in range(n)
            ],
        )
    )
    sheet.record(  # the eigen solution and the static flexibility of the finite-element model
        "Static flexibility at the impact point of the modes left out (static correction)",
        Cite(
            "Mode-acceleration method (",
            Ref(CLOUGH_PENZIEN, "Dynamics of Structures, 2nd ed., 1993", name="Clough & Penzien"),
            "); the modes above act as a spring in series with the contact",
        ),
        r"r_a = \frac{1}{K} - \sum_{i=1}^{n} \frac{\phi_i(a)^2}{\omega_i^2}",
        Quantity.from_si(result.residual_flexibility, "m/N", "mm/kN"),
    )
    labels = [f"R_{j + 1} (kN)" for j in range(run.reactions.size)]
    sheet.tables.append(
        Table(
            "Convergence of the multi-mode peaks with the number of modes",
            "This sheet's rule (modes: auto): modes added until the contact force, every reaction and the largest "
            f"moment change by less than {multimode.CONVERGENCE:.0%}",
            ["modes", "contact force (kN)", *labels, "largest moment (kN·m)", "largest change"],
            [
                [
                    str(r.modes),
                    f"{r.contact_force / 1e3:.4g}",
                    *[f"{v / 1e3:.4g}" for v in r.reactions],
                    f"{r.max_moment / 1e3:.4g}",
                    "—" if i == 0 else f"{sel.change(i):.2%}",
                ]
                for i, r in enumerate(sel.runs)
            ],
        )
    )
    rule = (
        f"This sheet's rule (modes: auto): the fewest modes whose peaks changed by less than "
        f"{multimode.CONVERGENCE:.0%} from one mode fewer"
        if sel.auto
        else "Given (modes: N)"
    )
    sheet.record(  # the count of the run used
        "Number of modes used",
        rule,
        "n",
        Quantity(float(n), ""),
        note="modes with a node at the impact point are not excited and are not counted",
    )
    sheet.report(MODAL["modal_modes"], float(n))
    what = "vehicle" if body == "pier" else "projectile"
    if run.settled:  # a bouncing run to rest: its end, after many small bounces, is shown to 2 figures
        end = (
            f"about {run.end_time:.2g} s after first contact, once the {what} rests on the member for good and the "
            "energy bound of the motion about that static state is below every peak"
        )
    else:
        end = (
            f"{run.end_time:.4g} s after first contact, once the {what} cannot return and the free vibration's "
            "energy bound is below every peak"
        )
    if result.weight > 0.0:
        end += (
            f"; the {what}'s weight m·g = {result.weight / 1e3:.4g} kN acts in every phase, the member's own weight "
            "is taken as in equilibrium"
        )
    note = f"modal damping ζ = {result.zeta:.3g} in every mode; the run ends {end}"
    sheet.record(  # the exact time history's peak
        "Peak contact force, multi-mode",
        METHOD,
        r"N_{max}",
        Quantity.from_si(run.contact_force, "N", "kN"),
        note=note,
    )
    sheet.report(MODAL["modal_contact_force"], run.contact_force)
    sheet.record(  # the same run
        "Largest displacement at the impact point, multi-mode",
        METHOD,
        r"w_{max}(a)",
        Quantity.from_si(run.displacement, "m", "mm"),
    )
    sheet.report(MODAL["modal_displacement"], run.displacement)
    sheet.record(  # the same run, by the mode-acceleration method
        "Largest support reactions (from the first support), multi-mode",
        FORCES,
        r"R_{j,max}",
        [Quantity.from_si(float(r), "N", "kN") for r in run.reactions],
        note="each the largest magnitude at that support over the whole time history",
    )
    sheet.report(MODAL["modal_support_reactions"], [float(r) for r in run.reactions])
    sheet.record(  # the same run
        "Largest bending moment along the member, multi-mode",
        FORCES,
        r"\max_{x,t}|M(x,t)|",
        Quantity.from_si(run.max_moment, "N*m", "kN*m"),
        note=f"at x = {run.max_moment_at:.4g} m",
    )
    sheet.report(MODAL["modal_max_moment"], run.max_moment)
    sheet.report(MODAL["modal_max_moment_at"], run.max_moment_at)
    sheet.record(  # the same run
        "Largest shear along the member, multi-mode",
        FORCES,
        r"\max_{x,t}|V(x,t)|",
        Quantity.from_si(run.max_shear, "N", "kN"),
        note=f"at x = {run.max_shear_at:.4g} m",
    )
    sheet.report(MODAL["modal_shear"], run.max_shear)
    _envelope(sheet, result)
    sheet.figures.append(
        FigureSpec(
            f"{body}-member-envelopes",
            "Multi-mode envelopes of the bending moment and shear along the member (largest and smallest over "
            "the time history), with the equivalent static diagrams of the design force",
            lambda: _envelopes_figure(result, body),
        )
    )
    sheet.figures.append(
        FigureSpec(
            f"{body}-member-histories",
            "Multi-mode time histories of the contact force and the support reactions"
            + (
                f" (to {SETTLED_HISTORY:g} times the time of the latest peak; the smaller bounces that follow, down "
                "to rest, are not drawn)"
                if result.run.settled and history_end(result.run) < result.run.end_time
                else ""
            ),
            lambda: _histories_figure(result, body),
        )
    )


def _envelope(sheet: CaseSheet, result: MultiModeResult) -> None:
    """The design reactions and moment: the envelope of the equivalent static and multi-mode values."""
    run, static = result.run, result.static.loads
    sheet.record(  # a rule: the larger of two values
        "Design support reactions: the envelope of the equivalent static and multi-mode reactions",
        "Design rule of this sheet: the envelope of the models it runs",
        r"R_j = \max(|R_{j,static}|,\ R_{j,max})",
        [Quantity.from_si(r, "N", "kN") for r in result.reactions],
        note="; ".join(f"R_{j + 1}: {g}" for j, g in enumerate(result.reactions_governing)),
    )
    sheet.record(  # a rule: the larger of two values
        "Design bending moment: the envelope of the equivalent static and multi-mode moments",
        "Design rule of this sheet: the envelope of the models it runs",
        r"M = \max(|M_{static}|,\ \max_{x,t}|M(x,t)|)",
        Quantity.from_si(result.max_moment, "N*m", "kN*m"),
        note=f"{result.moment_governing} governs, at x = {result.max_moment_at:.4g} m",
    )
    sheet.record(  # a rule: the larger of two values
        "Design shear: the envelope of the equivalent static and multi-mode shears",
        "Design rule of this sheet: the envelope of the models it runs; the static shear of a point load takes "
        "the values of the support reactions (Statics)",
        r"V = \max(\max_j|R_{j,static}|,\ \max_{x,t}|V(x,t)|)",
        Quantity.from_si(result.max_shear, "N", "kN"),
        note=f"{result.shear_governing} governs",
    )
    static_v = max(abs(r) for r in static.reactions)
    if static_v < run.max_shear:
        sheet.warn(
            f"The equivalent static shear ({static_v / 1e3:.4g} kN) is below the multi-mode one "
            f"({run.max_shear / 1e3:.4g} kN at x = {run.max_shear_at:.4g} m): the design shear uses the multi-mode "
            "value."
        )
    for j, (s, d) in enumerate(zip(static.reactions, run.reactions, strict=True)):
        if abs(s) < d:
            sheet.warn(
                f"The equivalent static reaction at support {j + 1} ({abs(s) / 1e3:.4g} kN) is below the multi-mode "
                f"one ({d / 1e3:.4g} kN): the design uses the multi-mode value."
            )
    if abs(static.max_moment) < run.max_moment:
        sheet.warn(
            f"The equivalent static moment ({abs(static.max_moment) / 1e3:.4g} kN·m) is below the multi-mode one "
            f"({run.max_moment / 1e3:.4g} kN·m at x = {run.max_moment_at:.4g} m): the design uses the multi-mode value."
        )
    sheet.report(member_target.EFFECT_RESULTS["support_reactions"], list(result.reactions))
    sheet.report(member_target.EFFECT_RESULTS["max_moment"], result.max_moment, label=ENVELOPE_MOMENT_LABEL)
    sheet.report(member_target.EFFECT_RESULTS["max_moment_at"], result.max_moment_at)
    sheet.report(MODAL["max_shear"], result.max_shear)


PIER_SUPPORTS = ("base", "top")
"""A pier's supports, from the first (x = 0, the base) up."""


def _envelopes_figure(result: MultiModeResult, body: str) -> str:
    from actions_cli.report.figures import multimode as figure

    run, fe, st = result.run, result.fe, result.static
    x = fe.x
    return figure.envelopes_figure(
        figure.EnvelopesData(
            x=x,
            moment_max=run.moment_max,
            moment_min=run.moment_min,
            shear_x=fe.shear_x,
            shear_max=run.shear_max,
            shear_min=run.shear_min,
            static_moment=st.F * fe.moment_N,
            static_shear=st.F * fe.shear_N,
            a=fe.a,
            **({"x_label": "height above the pier's base, x (m)"} if body == "pier" else {}),
        )
    )


SETTLED_HISTORY = 2.0
"""A run that ends with the projectile resting on the member is drawn to this multiple of the time of
its latest peak (the bounces that follow, each smaller, down to rest, are not drawn)."""


def history_end(run: multimode.ModalRun) -> float:
    """Where the histories figure ends: the run's end, or for a projectile that came to rest on the
    member :data:`SETTLED_HISTORY` times the time of its latest peak (if that is sooner)."""
    if run.settled:
        return min(run.end_time, SETTLED_HISTORY * run.time_of_last_peak)
    return run.end_time


def _histories_figure(result: MultiModeResult, body: str) -> str:
    from actions_cli.report.figures import multimode as figure

    run = result.run
    t = np.linspace(0.0, history_end(run), 1201)
    th = run.time_history(t)
    supports = PIER_SUPPORTS if body == "pier" else ()
    return figure.histories_figure(figure.HistoriesData(t, th["contact_force"], th["reactions"], supports))
