"""The impact sheet's figures: the action diagram, the time history (and the sweep's, via .sweep)."""

from __future__ import annotations

from actions_cli.cases.impact import ImpactCase
from actions_cli.sheet import CaseSheet, FigureSpec


def add_figures(sheet: CaseSheet, case: ImpactCase, result) -> None:
    """The action diagram, the sweep's charts (if any) and the time history (``result``: an ImpactResult)."""
    M, th, nonlinear = case.target.mass, result.run, result.nonlinear
    V, T, Tm, design = result.V, result.target.T, result.Tm, (result.design.D, result.design.A)
    extra = [(th.displacement, th.reaction_force / M, "time-history peak reaction")]
    A_h, D_h, _ = result.hard
    if nonlinear is not None:
        nonlinear = (nonlinear.D, nonlinear.F, nonlinear.D_energy)
    sheet.figures.append(
        FigureSpec(
            "action-diagram",
            "Acceleration–displacement action diagram: demand hyperbola A·Δ = V², capacity line, design point",
            lambda: _figure(
                V=V, M=M, T=T, Tm=Tm, design=design, hard=(D_h, A_h), case=case, nonlinear=nonlinear, extra=extra
            ),
        )
    )
    if case.sweep is not None:
        from actions_cli.commands.impact import sweep

        sweep.add_to_sheet(sheet, case, result.momentum.v0)
    sheet.figures.append(
        FigureSpec(
            "time-history",
            "Time history of the impact (2DOF model, contact honouring ν): reaction force, target displacement "
            + ("and contact force" if case.projectile.is_soft else "(rigid contact: the impacts are impulses)"),
            lambda: _time_history_figure(case, th),
        )
    )


def _time_history_figure(case: ImpactCase, run) -> str:
    import numpy as np

    from actions_cli.report.figures import impact as figures

    end = float(case.time_history.duration or 1.25 * run.end_time)
    samples = 1201
    if case.projectile.is_downward:  # a long run to rest: 40 samples per period of the target alone
        period = 2.0 * np.pi * np.sqrt(case.target.mass / run.phases[0][1].s.K)
        samples = int(np.clip(np.ceil(40.0 * end / period), 1201, 20001))
    times = np.linspace(0.0, end, samples)
    h = run.time_history(times)
    soft = case.projectile.is_soft
    return figures.time_history_figure(
        figures.TimeHistoryData(
            t=times,
            contact_force=h["contact_force"] if soft else None,
            reaction_force=h["reaction_force"],
            displacement=h["x_target"],
            peak_reaction=(run.time_of_peak_reaction, run.reaction_force),
            peak_contact=(run.time_of_peak_contact, run.contact_force) if soft else None,
            rebound=(run.time_of_min_reaction, run.reaction_force_min),
        )
    )


def _figure(*, V, M, T, Tm, design, hard, case: ImpactCase, nonlinear, extra) -> str:
    from actions_cli.report.figures import impact as figures

    capacity = None
    if case.target.capacity is not None:
        capacity = [(d, f / M) for d, f in case.target.capacity]
    return figures.impact_action_diagram(
        figures.ActionDiagramData(
            V=V,
            T=T,
            Tm=Tm,
            M=M,
            design=design,
            hard=hard,
            capacity=capacity,
            nonlinear=None if nonlinear is None else (nonlinear[0], nonlinear[1] / M),
            energy_displacement=None if nonlinear is None else nonlinear[2],
            extra_points=extra,
        )
    )
