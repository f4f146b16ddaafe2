"""The sheet's figures as FigureSpecs: the acceleration–displacement action diagram (Unified
model, Sections 4–5), the 2DOF time history (Section 5, Figure 9) and the design chart (design
force against impact speed for several vehicle masses, code loads as lines). The drawing is in
:mod:`actions_cli.report.figures.pier`, imported only when a figure is rendered."""

from __future__ import annotations

import math

import numpy as np

from actions_cli.sheet import CaseSheet, FigureSpec

from .code_loads import CodeLoadRow
from .common import q
from .demands import Demands, demand_curves
from .pier import PierModel

CHART_SPREAD = (0.5, 0.75, 1.0, 1.5, 2.0)
"""The design chart's vehicle masses as multiples of the case's vehicle mass (unless the case
gives ``chart.masses``)."""

CHART_SPEEDS = 100
"""Impact speeds per curve of the design chart."""


def chart_masses(m: float, given=None) -> np.ndarray:
    """The design chart's vehicle masses (kg): those given (with the case's own added), or a
    spread around the case's vehicle mass m (:data:`CHART_SPREAD`)."""
    masses = {float(x) for x in given} if given else {float(f * m) for f in CHART_SPREAD}
    return np.asarray(sorted(masses | {float(m)}))


def chart_data(*, m, k, nu, M, K, zeta, v_max, masses=None, n_speeds=CHART_SPEEDS, rule="envelope"):
    """The design chart's curves: design force (N) for each mass (rows) at each speed (columns).

    Every demand model is positively homogeneous of degree 1 in the impact speed (linear
    springs, a contact law whose branches scale with the motion), so each curve is one run at
    1 m/s scaled by the speed. Returns (masses [kg], speeds [m/s], forces [N]); ``masses`` as
    :func:`chart_masses` takes them (the case's own mass always among them); a mass whose 2DOF
    run could not finish has a row of NaN.
    """
    masses = chart_masses(m, masses)
    speeds = np.linspace(v_max / n_speeds, v_max, n_speeds)
    per_speed = demand_curves(masses, k, nu, M, K, zeta, 1.0, rule)["design"]
    return masses, speeds, np.outer(per_speed, speeds)


def _chart(sheet: CaseSheet, *, m, k, nu, pier: PierModel, v_max, rule, masses=None):
    """The design chart's data, computed now so that a curve that could not be run is a sheet warning."""
    chart = chart_data(m=m, k=k, nu=nu, M=pier.M, K=pier.K, zeta=pier.zeta, v_max=v_max, rule=rule, masses=masses)
    missing = [f"{mass / 1e3:g} t" for mass, row in zip(chart[0], chart[2], strict=True) if np.isnan(row).any()]
    if missing:
        sheet.warn(
            "Design chart: the 2DOF time history could not be completed for the vehicle mass(es) "
            f"{', '.join(missing)}; those curves are left out of the chart."
        )
    return chart


def add_figures(
    sheet: CaseSheet,
    d: Demands,
    *,
    m,
    k,
    nu,
    vr,
    pier: PierModel,
    loads: list[CodeLoadRow],
    speeds: list[float],
    rule: str = "envelope",
    masses=None,
) -> None:
    """The three figures of a case with an impact (``masses``: the chart's, or None for a spread)."""
    chart = _chart(sheet, m=m, k=k, nu=nu, pier=pier, v_max=1.5 * vr, rule=rule, masses=masses)
    sheet.figures.append(
        FigureSpec(
            "action-diagram",
            "Acceleration–displacement action diagram of the pier: demand (hyperbola A·Δ = V² capped at "
            "2πV/T_m), capacity line, and the models' forces on it",
            lambda: _action_figure(d, pier),
        )
    )
    sheet.figures.append(
        FigureSpec(
            "time-history",
            "2DOF time history: contact force and support reaction K·x + c·ẋ against time, pier displacement "
            "on the right-hand axis",
            lambda: _time_history_figure(d, m=m, k=k, vr=vr, pier=pier),
        )
    )
    sheet.figures.append(
        FigureSpec(
            "design-chart",
            f"Design force against impact speed for vehicles of several masses (k = {q(k, 'N/m')}, this pier, "
            "design rule as above; each curve from the 2DOF model and the closed forms), code loads as "
            "horizontal lines, this case marked",
            lambda: _design_chart_figure(chart, m=m, vr=vr, F_d=d.F_d, loads=loads, speeds=speeds),
        )
    )


def add_no_impact_figure(
    sheet: CaseSheet, *, m, k, nu, v0, pier: PierModel, loads: list[CodeLoadRow], rule: str = "envelope", masses=None
) -> None:
    """The design chart of a case whose vehicle stops before the pier."""
    chart = _chart(sheet, m=m, k=k, nu=nu, pier=pier, v_max=1.5 * v0, rule=rule, masses=masses)
    sheet.figures.append(
        FigureSpec(
            "design-chart",
            f"Design force against impact speed for vehicles of several masses (k = {q(k, 'N/m')}, this pier); "
            "code loads as horizontal lines. This vehicle stops before the pier.",
            lambda: _design_chart_figure(chart, m=m, vr=0.0, F_d=0.0, loads=loads, speeds=None),
        )
    )


def _action_figure(d: Demands, pier: PierModel) -> str:
    from actions_cli.report.figures import pier as pier_figures

    return pier_figures.pier_action_diagram(
        pier_figures.PierDiagramData(
            V=d.V,
            T=pier.T,
            Tm=d.Tm,
            M=pier.M,
            K=pier.K,
            hard=d.F_h,
            generalised=d.F_gen,
            en_annex_c=d.F_en,
            th_reaction=d.F_th,
            governing=d.governing,
        )
    )


def _time_history_figure(d: Demands, *, m, k, vr, pier: PierModel) -> str:
    from actions_cli.report.figures import impact as figures

    th, T, Tm = d.th, pier.T, d.Tm
    t_end = 1.25 * th.end_time
    n = int(np.clip(math.ceil(t_end / (min(T, Tm) / 40.0)), 800, 20000))
    t = np.linspace(0.0, t_end, n)
    h = th.time_history(t)
    return figures.time_history_figure(
        figures.TimeHistoryData(
            t=t,
            contact_force=h["contact_force"],
            reaction_force=h["reaction_force"],
            displacement=h["x_target"],
            peak_reaction=(th.time_of_peak_reaction, th.reaction_force),
            peak_contact=(th.time_of_peak_contact, th.contact_force),
            rebound=(th.time_of_min_reaction, th.reaction_force_min),
            body="pier",
        )
    )


def _design_chart_figure(chart, *, m, vr, F_d, loads, speeds) -> str:
    from actions_cli.report.figures import pier as pier_figures

    masses, v, forces = chart
    keep = ~np.isnan(forces).any(axis=1)
    masses, forces, v_max = masses[keep], forces[keep], v[-1]
    covered = []
    if speeds:
        covered = [(vc, r.force) for vc, r in zip(speeds, loads, strict=True) if vc <= v_max]
    return pier_figures.design_chart(
        pier_figures.DesignChartData(
            masses=masses,
            speeds=v,
            forces=forces,
            case_mass=m,
            case_point=(vr, F_d) if vr > 0 else None,
            code_loads=[(f"{r.name}: {q(r.force, 'N')}", r.force) for r in loads],
            covered=covered,
        )
    )
