"""Design-chart sweeps of an impact case: the 2DOF model over target and projectile periods.

For each projectile period Tm (or contact stiffness k) and each target period T of the
range, the target stiffness is K = M(2π/T)² and the two-degree-of-freedom model is run —
all analyses in one vectorised call. The sheet gets the paper's Figure 12 (2DOF points
against the simplified line on the action diagram), Figure 14a (acceleration demand against
T), Figure 14b (force ratio against T/Tm), Figure 15 (displacement demand against T), a
summary table, and a CSV of every analysis.
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np

from actions_cli.citations import PAPER, Ref
from actions_cli.cases.impact import ImpactCase
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, FigureSpec, Table


@dataclass(frozen=True)
class SweepData:
    """The sweep's grid (rows: projectile periods, columns: target periods) and results."""

    m: float
    M: float
    v0: float
    V: float  # Eq. (4a) target velocity with the case's ν
    zeta: float
    T: np.ndarray  # (nT,)
    Tm: np.ndarray  # (nTm,)
    k: np.ndarray  # (nTm,)
    reaction: np.ndarray  # (nTm, nT) 2DOF peak reaction [N]
    contact: np.ndarray  # (nTm, nT) 2DOF peak contact force [N]
    displacement: np.ndarray  # (nTm, nT) 2DOF peak displacement [m]
    time_of_peak: np.ndarray  # (nTm, nT) [s]
    generalised_force: np.ndarray  # (nTm, nT) [N]
    generalised_displacement: np.ndarray  # (nTm, nT) [m]


def periods(case: ImpactCase) -> np.ndarray:
    """The target periods of the sweep (linear or logarithmic spacing)."""
    r = case.sweep.target_period  # type: ignore[union-attr]
    if r.spacing == "log":
        return np.geomspace(r.start, r.stop, r.count)
    return np.linspace(r.start, r.stop, r.count)


def projectile_grid(case: ImpactCase) -> tuple[np.ndarray, np.ndarray]:
    """Projectile periods Tm and contact stiffnesses k of the sweep (Eq. 5 relates them)."""
    s, p = case.sweep, case.projectile  # type: ignore[union-attr]
    if s.projectile_period is not None:
        Tm = np.array(s.projectile_period, dtype=float)
        return Tm, mech.stiffness_from_period(p.mass, Tm)
    if s.projectile_stiffness is not None:
        k = np.array(s.projectile_stiffness, dtype=float)
    elif p.stiffness is not None:
        k = np.array([p.stiffness])
    else:
        return np.array([p.period]), mech.stiffness_from_period(p.mass, np.array([p.period]))
    return mech.projectile_period(p.mass, k), k


def compute(case: ImpactCase, v0: float) -> SweepData:
    """Run every analysis of the sweep: one vectorised call for elastic contact (ν = 1), else case by case.

    The contact honours the case's restitution ν (:func:`contact.soft_peaks`); as in the
    paper's charts, the projectile's weight is left out (the case's own time history has it).
    A point whose run could not finish is NaN.
    """
    return grid(case, v0, periods(case), *projectile_grid(case))


def grid(case: ImpactCase, v0: float, T: np.ndarray, Tm: np.ndarray, k: np.ndarray) -> SweepData:
    """The sweep's analyses over given target periods ``T`` and projectile periods ``Tm`` with
    their contact stiffnesses ``k`` (1-D arrays, SI), for the case's masses, damping and ν."""
    from actions_cli.mechanics import contact

    p, t = case.projectile, case.target
    K = mech.stiffness_from_period(t.mass, T)[None, :]
    peaks = contact.soft_peaks(p.mass, k[:, None], t.mass, K, t.damping, v0, p.restitution)
    V = float(mech.target_velocity(p.mass, p.restitution, v0, t.mass))
    A, D = mech.generalised_response(V, T[None, :], Tm[:, None])
    return SweepData(
        p.mass,
        t.mass,
        v0,
        V,
        t.damping,
        T,
        Tm,
        k,
        np.asarray(peaks.reaction_force),
        np.asarray(peaks.contact_force),
        np.asarray(peaks.displacement),
        np.asarray(peaks.time_of_peak_reaction),
        t.mass * A,
        D,
    )


def to_csv(data: SweepData) -> str:
    """One row per analysis, SI units named in the header."""
    out = io.StringIO()
    out.write(
        "projectile_period_s,contact_stiffness_N_per_m,target_period_s,target_stiffness_N_per_m,"
        "th_reaction_force_N,th_contact_force_N,th_displacement_m,th_time_of_peak_reaction_s,"
        "generalised_force_N,generalised_displacement_m,force_ratio_reaction_to_contact\n"
    )
    K = mech.stiffness_from_period(data.M, data.T)
    for i, (tm, k) in enumerate(zip(data.Tm, data.k, strict=True)):
        for j, T in enumerate(data.T):
            row = (
                tm,
                k,
                T,
                K[j],
                data.reaction[i, j],
                data.contact[i, j],
                data.displacement[i, j],
                data.time_of_peak[i, j],
                data.generalised_force[i, j],
                data.generalised_displacement[i, j],
                data.reaction[i, j] / data.contact[i, j],
            )
            out.write(",".join("" if x != x else f"{x:.10g}" for x in row) + "\n")  # NaN: a run that failed
    return out.getvalue()


def add_to_sheet(sheet: CaseSheet, case: ImpactCase, v0: float) -> SweepData:
    """Run the sweep and put its table, figures and CSV on the sheet."""
    data = compute(case, v0)
    n = data.reaction.size
    failed = int(np.isnan(data.reaction).sum())
    if failed:
        sheet.warn(
            f"Sweep: {failed} of {n} analyses could not run to their end condition; they are left out of the "
            "summary and the charts and are empty in the CSV."
        )
    r = case.sweep.target_period  # type: ignore[union-attr]
    sheet.record(  # a rule: the grid of the sweep (its values are in the table and the CSV)
        "Design-chart sweep of the 2DOF model",
        Ref(PAPER, "Section 5, Figures 12, 14 and 15"),
        r"K_j = M\left(\frac{2\pi}{T_j}\right)^2,\; k_i = m\left(\frac{2\pi}{T_{m,i}}\right)^2",
        f"{n} analyses",
        note=f"{len(data.Tm)} projectile periods × {len(data.T)} target periods from {r.start:g} s to "
        f"{r.stop:g} s ({r.spacing} spacing); V0 = {v0:.4g} m/s, ζ = {data.zeta * 100:.3g} %, contact with "
        f"restitution ν = {case.projectile.restitution:g}"
        + (
            "; as in the paper's charts the projectile's weight is left out (the case's time history above includes it)"
            if case.projectile.is_downward
            else ""
        ),
    )
    _summary_table(sheet, data)
    sheet.figures.extend(
        [
            FigureSpec(
                "sweep-action-diagram",
                "Sweep: 2DOF peak reactions against the generalised model on the action diagram (cf. paper Figure 12)",
                lambda: _figures().action_diagram(data),
            ),
            FigureSpec(
                "sweep-acceleration",
                "Sweep: acceleration demand (peak reaction / M) against the target period for each Tm (cf. Figure 14a)",
                lambda: _figures().acceleration_spectrum(data),
            ),
            FigureSpec(
                "sweep-force-ratio",
                "Sweep: force ratio (peak reaction / peak contact force) against T/Tm (cf. Figure 14b)",
                lambda: _figures().force_ratio(data),
            ),
            FigureSpec(
                "sweep-displacement",
                "Sweep: displacement demand against the target period for each Tm, "
                "with the hard benchmark Δ = V·T/2π (cf. Figure 15)",
                lambda: _figures().displacement_spectrum(data),
            ),
            FigureSpec("sweep-data", "every analysis of the sweep (SI units)", lambda: to_csv(data), kind="csv"),
        ]
    )
    return data


def _summary_table(sheet: CaseSheet, data: SweepData) -> None:
    """One row per projectile period: the largest reaction and the generalised model's ratio to it."""
    rows = []
    for i, tm in enumerate(data.Tm):
        j = int(np.nanargmax(data.reaction[i]))
        ratio = data.generalised_force[i] / data.reaction[i]
        rows.append(
            [
                f"{tm:.4g}",
                f"{data.k[i] / 1e3:.4g}",
                f"{data.reaction[i, j] / 1e3:.4g}",
                f"{data.T[j]:.4g}",
                f"{np.nanmax(data.displacement[i]) * 1e3:.4g}",
                f"{np.nanmin(ratio):.3g}",
                f"{np.nanmax(ratio):.3g}",
            ]
        )
        if np.nanmin(ratio) < 1.0:
            sheet.warn(
                f"Sweep, Tm = {tm:.4g} s: the generalised model is below the 2DOF reaction for some "
                f"target periods (smallest ratio {np.nanmin(ratio):.3g})."
            )
    sheet.tables.append(
        Table(
            "Sweep summary (2DOF model)",
            Ref(PAPER, "Section 5, Figures 12–15"),
            [
                "Tm (s)",
                "k (kN/m)",
                "max reaction (kN)",
                "at T (s)",
                "max Δ (mm)",
                "min F_gen/F_2DOF",
                "max F_gen/F_2DOF",
            ],
            rows,
        )
    )


def _figures():
    """The sweep's figure module, imported only when a figure is rendered (matplotlib)."""
    from actions_cli.report.figures import sweep

    return sweep
