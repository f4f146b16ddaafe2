"""The spectrum sheet's figures and data file: time histories, the four formats, the CSV of
every ordinate, and the ground-against-collision comparison of one file (Figure 6).

Figures are drawn only when a report is written (:class:`~actions_cli.sheet.FigureSpec`), so
``--json`` and ``actions check`` never import matplotlib.
"""

from __future__ import annotations

import io

import numpy as np

from actions_cli.cases.spectrum import SpectrumCase
from actions_cli.commands.spectrum.solve import SiteCodeSpectrum, SpectrumResult
from actions_cli.mechanics import spectrum as avd
from actions_cli.sheet import CaseSheet, FigureSpec

#: Samples of the drawn time history at most (the record is drawn at its samples up to this).
MAX_DRAWN_SAMPLES = 20_000


def _label(case_name: str, r: SpectrumResult) -> str:
    kind = "record" if r.excitation.kind == "record" else f"{r.excitation.kind} pulse"
    return f"{case_name} ({kind}, ζ = {r.spectrum.damping * 100:g} %)"


def _code_label(code) -> str:
    if isinstance(code, SiteCodeSpectrum):
        return code.label
    return f"AS 1170.4 Table 6.4, class {code.site_class}, kpZ = {code.kpz:.3g}"


def curves(case_name: str, r: SpectrumResult):
    """The typed input of the spectrum figures."""
    from actions_cli.report.figures.spectrum import SpectrumCurves

    s, code = r.spectrum, r.code
    return SpectrumCurves(
        label=_label(case_name, r),
        periods=s.periods,
        sd=s.sd,
        psv=s.psv,
        psa=s.psa,
        fit=r.fit.as_trilinear(),
        code_rsa=None if code is None else code.rsa,
        code_label="" if code is None else _code_label(code),
    )


def _time_history(case_name: str, r: SpectrumResult) -> str:
    from actions_cli.report.figures import spectrum as figures

    ex, g = r.excitation, r.ground
    every = max(1, -(-ex.npts // MAX_DRAWN_SAMPLES))
    t = np.arange(ex.npts) * ex.time_step
    pick = slice(None, None, every)
    return figures.time_history_figure(
        figures.TimeHistory(
            t[pick],
            ex.acceleration[pick],
            g.velocity[pick],
            g.displacement[pick],
            f"{case_name}\nPGA = {g.pga:.3g} m/s², PGV = {g.pgv * 1e3:.3g} mm/s, PGD = {g.pgd * 1e3:.3g} mm, "
            f"V_T = {_rounded(g.terminal_velocity, g.pgv) * 1e3:.3g} mm/s",
        )
    )


def _rounded(value: float, scale: float) -> float:
    """``value``, or 0 where it is rounding noise against ``scale`` (a ground pulse's V_T)."""
    return 0.0 if abs(value) <= 1e-9 * abs(scale) else value


def to_csv(r: SpectrumResult, at_periods) -> str:
    """Every ordinate: the grid, then the requested periods (SI units named in the header)."""
    out = io.StringIO()
    header = ["set", "period_s", "rsd_m", "rsv_m_per_s", "rsa_m_per_s2", "sv_m_per_s", "sa_m_per_s2"]
    header += ["free_vibration_governs", "fit_rsa_m_per_s2", "fit_rsv_m_per_s", "fit_rsd_m"]
    code = r.code
    if code is not None:
        header += ["code_rsa_m_per_s2", "code_rsv_m_per_s", "code_rsd_m", "record_over_code"]
    out.write(",".join(header) + "\n")
    model = r.fit.as_trilinear()
    blocks = [("grid", r.spectrum, None if code is None else code.rsa)]
    if r.at is not None:
        blocks.append(("at_periods", r.at, None if code is None else code.rsa_at))
    for name, s, code_rsa in blocks:
        t = s.periods
        columns = [t, s.sd, s.psv, s.psa, s.sv, s.sa, s.free_vibration_governs.astype(float)]
        columns += [model.rsa(t), model.rsv(t), model.rsd(t)]
        if code_rsa is not None:
            columns += [code_rsa, avd.rsv_from_rsa(code_rsa, t), avd.rsd_from_rsa(code_rsa, t), s.psa / code_rsa]
        for row in zip(*(np.atleast_1d(np.asarray(c, dtype=float)) for c in columns), strict=True):
            out.write(name + "," + ",".join(f"{x:.10g}" for x in row) + "\n")
    return out.getvalue()


def add_figures(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    """The time history, the four formats and the CSV of the case."""
    name = case.name

    def draw(function: str):
        def render() -> str:
            from actions_cli.report.figures import spectrum as figures

            return getattr(figures, function)(curves(name, r))

        return render

    overlay = ""
    if r.code is not None:
        overlay = (
            f" and the {r.code.label} spectrum"
            if isinstance(r.code, SiteCodeSpectrum)
            else " and the AS 1170.4 spectrum"
        )
    sheet.figures += [
        FigureSpec(
            "time-history",
            "Ground acceleration, velocity and displacement of the excitation (paper Figures 2 and 4)",
            lambda: _time_history(name, r),
        ),
        FigureSpec(
            "rsa",
            f"Acceleration response spectrum RSA with the tri-linear fit{overlay} (Figures 3a, 5a)",
            draw("rsa_figure"),
        ),
        FigureSpec(
            "rsv",
            f"Velocity response spectrum RSV, log–log, with the tri-linear fit{overlay} (Figures 3b, 5b)",
            draw("rsv_figure"),
        ),
        FigureSpec(
            "rsd",
            f"Displacement response spectrum RSD with the tri-linear fit{overlay} (Figures 3c, 5c)",
            draw("rsd_figure"),
        ),
        FigureSpec(
            "ad",
            f"Acceleration–displacement diagram with radial period lines and the tri-linear fit{overlay} "
            "(Figures 3d, 5d)",
            draw("ad_figure"),
        ),
        FigureSpec(
            "spectrum-data", "every ordinate of the spectra (SI units)", lambda: to_csv(r, case.at_periods), kind="csv"
        ),
    ]


def add_comparisons(sheets: list[CaseSheet]) -> None:
    """Each collision pulse's sheet gets the comparison with the file's first ground motion."""
    ground = next((s for s in sheets if s.solution is not None and s.solution.is_ground), None)
    if ground is None:
        return
    for sheet in sheets:
        r = sheet.solution
        if r is None or r.is_ground:
            continue

        def render(g=ground, c=sheet) -> str:
            from actions_cli.report.figures import spectrum as figures

            return figures.comparison_figure(curves(g.name, g.solution), curves(c.name, c.solution))

        sheet.figures.append(
            FigureSpec(
                "comparison",
                f"Response spectra of this collision pulse and of the ground motion of case '{ground.name}' "
                "in the four formats, with their tri-linear fits (paper Figure 6)",
                render,
            )
        )
