"""The spectrum sheet: the source, the ground motion, the spectra, the tri-linear fit, the
ratios the paper discusses (Sec. 3), the ordinates at the requested periods and the AS 1170.4
overlay, each a numbered step with its reference."""

from __future__ import annotations

from actions_cli.citations import AS1170_4, NIGAM_JENNINGS, PAPER, Ref, Refs
import math

import numpy as np

from actions_cli.mechanics.spectrum import with_corner_symbols
from actions_cli.cases.spectrum import STEPS_PER_PERIOD, SpectrumCase, period_key
from actions_cli.commands.spectrum.solve import SiteCodeSpectrum, SpectrumResult
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.mechanics import impact as impact_mech
from actions_cli.mechanics import response_spectrum as rs
from actions_cli.mechanics import spectrum as avd
from actions_cli.provisions import as1170_4
from actions_cli.sheet import CaseSheet, Quantity, Table
from actions_cli.units import format_number
from .results import RESULTS, SPECTRAL_ACCELERATION, SPECTRAL_DISPLACEMENT, SPECTRAL_VELOCITY

NJ = Ref(NIGAM_JENNINGS)
INTEGRATION = "Exact integration of the piecewise-linear record (trapezoid rule for velocity, cubic for displacement)"
PLATEAU_RULE = (
    f"Displacement plateau rule: SD(T) is judged over the grid's last octave, T_max/2 to T_max; when it grows "
    f"faster than T^{rs.PLATEAU_EXPONENT:g} there (p > {rs.PLATEAU_EXPONENT:g}) the spectrum has no "
    "displacement-controlled segment in range and T_c2 lies beyond the period range (the paper's ground pulse "
    "grows about as T^0.15 there, its collision pulse as T^1.0); Dmax and T_c2 are then not reported."
)
T_C2_WARNING = "T_c2 beyond the period range: no displacement plateau (no max_displacement, no corner_period_2)"


def _q(value: float, si: str, display: str | None = None) -> Quantity:
    return Quantity.from_si(float(value), si, display)


def _periods_text(case: SpectrumCase) -> str:
    p = case.periods
    return f"{p.count} periods from {p.start:g} s to {p.stop:g} s ({p.spacing} spacing)"


# --- inputs and the source --------------------------------------------------------------------


def _record_inputs(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    src = case.record
    rec = src.record
    header = next((line.strip() for line in rec.header if line.strip()), "(none)")
    given_units = "given" if src.units is not None else "the AT2 header"
    sheet.given_text("a_g", "record file", f"{src.file} ({rec.format}, column {rec.column})")
    sheet.given_text(r"\text{header}", "record header (first line)", header, "the file")
    sheet.given_text("N", "number of samples", str(r.excitation.npts), "the file")
    sheet.given(r"\Delta t", "time step", r.excitation.time_step, "s", "given" if src.time_step else "the file")
    sheet.given("t_r", "record duration (N − 1)·Δt", r.excitation.duration, "s", "computed")
    sheet.given_text("u", "unit of the file's values", src.unit, given_units)
    sheet.given("s", "scale factor", src.scale, "", "given" if src.given("scale") else "default")
    sheet.notes.append(
        f"Record: {src.file} — header '{header}'; {rec.npts} samples (lines {rec.first_line}–{rec.last_line}) at "
        f"Δt = {format_number(r.excitation.time_step, 6, True)} s, duration "
        f"{format_number(r.excitation.duration, 6, True)} s; values in {src.unit}, scale {src.scale:g}."
    )


def _pulse_inputs(sheet: CaseSheet, case: SpectrumCase) -> None:
    p = case.pulse
    sheet.given_text("a_g(t)", "pulse shape", p.shape)
    if p.displacement is not None:
        sheet.given("D", "ground translation", p.displacement, "m", display="mm")
    if p.duration is not None:
        sheet.given("t_d", "pulse duration", p.duration, "s")
    if p.amplitude is not None:
        sheet.given("A", "pulse amplitude", p.amplitude, "m/s^2")
    if p.terminal_velocity is not None:
        sheet.given("V_T", "terminal velocity", p.terminal_velocity, "m/s", display="mm/s")
    if p.shape == "collision":
        from actions_cli.commands.impact import projectile_inputs

        projectile_inputs(sheet, p.projectile, "impact: ")
        t = p.target
        sheet.given("M", "target mass", t.mass, "kg")
        if t.period is not None:
            sheet.given("T", "target natural period", t.period, "s")
        if t.stiffness is not None:
            sheet.given("K", "target stiffness", t.stiffness, "N/m")
        sheet.given(r"\zeta_t", "target (support) damping", t.damping, "", display="%")


def _inputs(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    if case.record is not None:
        _record_inputs(sheet, case, r)
    else:
        _pulse_inputs(sheet, case)
    sheet.given(
        r"\zeta",
        "oscillator damping ratio",
        case.damping,
        "",
        "given" if case.given("damping") else "default",
        display="%",
    )
    sheet.given_text("T", "period grid", _periods_text(case), "given" if case.given("periods") else "default")
    sheet.given_text("v_b", "baseline correction", case.baseline, "given" if case.given("baseline") else "default")


# --- the pulse's closed forms -------------------------------------------------------------------


def _pulse_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    p, ex = case.pulse, r.excitation
    if p.shape == "ground-displacement":
        sheet.step(
            "Peak acceleration of the ground pulse",
            rs.ground_pulse_peak_acceleration,
            value=ex.amplitude,
            displacement=p.displacement,
            duration=p.duration,
        )
        sheet.step(
            "Peak velocity of the ground pulse",
            rs.ground_pulse_peak_velocity,
            value=ex.peak_velocity,
            displacement=p.displacement,
            duration=p.duration,
        )
    elif p.shape == "half-sine":
        if p.amplitude is None:
            sheet.step(
                "Amplitude of the half-sine pulse",
                rs.half_sine_amplitude,
                value=ex.amplitude,
                terminal_velocity=p.terminal_velocity,
                duration=p.duration,
            )
        else:
            sheet.step(
                "Terminal velocity of the half-sine pulse",
                rs.half_sine_terminal_velocity,
                value=ex.terminal_velocity,
                amplitude=p.amplitude,
                duration=p.duration,
            )
    elif p.shape == "collision":
        _collision_steps(sheet, case, r)
    steps = ex.npts - 1
    sheet.notes.append(
        f"The pulse is sampled as a piecewise-linear record: {steps} steps of Δt = "
        f"{format_number(ex.time_step, 4)} s over {format_number(ex.duration, 6, True)} s "
        f"(at least {rs.PULSE_MIN_STEPS} steps, and {rs.PULSE_STEPS_PER_PERIOD} per shortest period); zero after it."
    )


def _collision_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    p, ex, c = case.pulse, r.excitation, r.excitation.collision
    pr = p.projectile
    if pr.velocity is None:
        sheet.step(
            "Impact velocity of the falling object",
            impact_mech.drop_velocity,
            value=ex.impact_velocity,
            h=pr.drop_height,
            g=STANDARD_GRAVITY,
        )
    sheet.record(  # the exact 2DOF run: a time history, no closed form
        "Collision pulse: contact force of the 2DOF impact model over the target mass",
        Refs(
            Ref(PAPER, "Sec. 3, Figure 4"),
            Ref(PAPER, "Section 5, Figure 9 (2DOF model solved exactly phase by phase)", name=""),
        ),
        r"a_g(t) = \frac{P(t)}{M}",
        _q(ex.duration, "s"),
        symbol="t_c",
        note=f"contact duration t_c to the last separation; {c.contacts} contact(s); V0 = {ex.impact_velocity:.4g} m/s",
    )
    sheet.step(
        "Peak acceleration of the collision pulse",
        rs.collision_peak_acceleration,
        value=ex.peak_acceleration,
        pmax=c.peak_contact_force,
        M=p.target.mass,
    )


# --- ground motion ----------------------------------------------------------------------------


def _ground_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    ex, g = r.excitation, r.ground
    if case.baseline != "none":
        terms = {"linear": r"v_b = c_1 t", "quadratic": r"v_b = c_1 t + c_2 t^2"}[case.baseline]
        coefficients = "; ".join(f"c{i} = {c:.6g} m/s^{i + 1}" for i, c in enumerate(ex.baseline_coefficients, 1))
        sheet.record(  # a least-squares fit (rule of the baseline correction)
            f"Baseline correction ({case.baseline}): velocity polynomial removed",
            "Least-squares fit of the ground velocity through the origin; its derivative subtracted from a_g",
            terms,
            coefficients,
        )
    rows = [
        (
            "Peak ground acceleration",
            r"PGA = \max_t |a_g(t)|",
            g.pga,
            "m/s^2",
            "g0",
            "peak_ground_acceleration",
            "PGA",
        ),
        (
            "Peak ground velocity",
            r"PGV = \max_t \left|\int_0^t a_g\,d\tau\right|",
            g.pgv,
            "m/s",
            "mm/s",
            "peak_ground_velocity",
            "PGV",
        ),
        ("Peak ground displacement", r"PGD = \max_t |d_g(t)|", g.pgd, "m", "mm", "peak_ground_displacement", "PGD"),
        ("Terminal velocity", r"V_T = v_g(t_{end})", g.terminal_velocity, "m/s", "mm/s", "terminal_velocity", "V_T"),
    ]
    for title, latex, value, si, display, key, symbol in rows:
        sheet.record(title, INTEGRATION, latex, _q(value, si, display), symbol=symbol)  # a peak of the exact integral
        sheet.report(RESULTS[key], value)
    if r.is_ground and abs(g.terminal_velocity) > 0.05 * g.pgv:
        sheet.warn(
            f"The ground velocity does not return to zero (V_T = {g.terminal_velocity * 1e3:.3g} mm/s against "
            f"PGV = {g.pgv * 1e3:.3g} mm/s): the record may need a baseline correction ('baseline: linear')."
        )


# --- spectra and the fit -----------------------------------------------------------------------


def _spectrum_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    s, fit = r.spectrum, r.fit
    sheet.record(  # the exact recursion over every period: a solve
        "Response of the oscillators (exact for the piecewise-linear excitation)",
        Refs(NJ, "exact state transition"),
        r"\ddot u + 2\zeta\omega\dot u + \omega^2 u = -a_g(t),\quad \omega = 2\pi/T",
        f"{_periods_text(case)}, ζ = {case.damping * 100:g} %",
        note=(
            f"from rest; the exact free-vibration peak after the excitation ends is included; peaks searched at "
            f"least {STEPS_PER_PERIOD} times per period (steps subdivided exactly where T < {STEPS_PER_PERIOD}Δt)"
        ),
    )
    sheet.record(  # definitions of the three spectra
        "Spectra in the paper's formats: RSD, RSV, RSA",
        Refs(Ref(PAPER, "Sec. 3, Eq. (2b), (2c)"), Ref(PAPER, "Figures 3 and 5", name="")),
        r"RSD = \max_t |u|,\ RSV = \frac{2\pi}{T} RSD,\ RSA = \left(\frac{2\pi}{T}\right)^2 RSD",
        "RSA, RSV (log–log), RSD and the A–D diagram in the figures; every ordinate in the CSV",
    )
    amax = sheet_peak(
        sheet,
        "Maximum spectral acceleration (peak of the RSA)",
        r"A_{max} = \max_T RSA",
        fit.amax,
        "m/s^2",
        "g0",
        fit.period_amax,
    )
    vmax = sheet_peak(
        sheet,
        "Maximum spectral velocity (peak of the RSV)",
        r"V_{max} = \max_T RSV",
        fit.vmax,
        "m/s",
        "mm/s",
        fit.period_vmax,
    )
    sheet.report(RESULTS["max_acceleration"], amax)
    sheet.report(RESULTS["max_velocity"], vmax)
    t1 = sheet.step(
        "First corner period (plateau meets the constant-velocity segment)",
        with_corner_symbols(avd.corner_period_1),
        value=fit.t1,
        vmax=vmax,
        amax=amax,
    )
    sheet.report(RESULTS["corner_period_1"], t1)
    _, sd_end, sd_half = rs.last_octave(s.periods, s.sd)
    p = sheet.step(
        "Growth exponent of RSD over the last octave of the grid",
        rs.octave_exponent,
        value=fit.octave_exponent,
        sd_end=sd_end,
        sd_half=sd_half,
    )
    p_limit = f"{rs.PLATEAU_EXPONENT:g}"
    sheet.record(  # the rule that decides whether a plateau exists in range
        "Displacement plateau rule",
        Ref(PAPER, "Sec. 3 (the collision pulse has no displacement-controlled segment)"),
        rf"p \le {p_limit} \;\Rightarrow\; D_{{max}} = \max_T RSD;\quad "
        rf"p > {p_limit} \;\Rightarrow\; T_{{c2}} > T_{{max}}",
        "displacement plateau in range"
        if fit.displacement_plateau
        else "no displacement plateau: T_c2 beyond the period range",
        note=f"p = {p:.3g}",
    )
    sheet.notes.append(PLATEAU_RULE)
    if fit.displacement_plateau:
        dmax = sheet_peak(
            sheet,
            "Maximum spectral displacement (peak of the RSD)",
            r"D_{max} = \max_T RSD",
            fit.dmax,
            "m",
            "mm",
            fit.period_dmax,
        )
        t2 = sheet.step(
            "Second corner period (constant velocity meets the displacement plateau)",
            with_corner_symbols(rs.corner_period_2),
            value=fit.t2,
            dmax=dmax,
            vmax=vmax,
        )
        sheet.report(RESULTS["max_displacement"], dmax)
        sheet.report(RESULTS["corner_period_2"], t2)
    else:
        sheet.warn(T_C2_WARNING)
    _ratio_steps(sheet, r)


def sheet_peak(sheet: CaseSheet, title: str, latex: str, value: float, si: str, display: str, period: float) -> float:
    """A spectral peak over the grid (a search: no formula to substitute), recorded with its period."""
    sheet.record(
        title,
        Ref(PAPER, "Sec. 2 (i)–(iii) and Sec. 3"),
        latex,
        _q(value, si, display),
        note=f"at T = {period:.4g} s",
    )
    return value


def _ratio_steps(sheet: CaseSheet, r: SpectrumResult) -> None:
    g, fit, ratios = r.ground, r.fit, r.ratios
    if ratios.velocity_amplification is not None:
        sheet.step(
            "Velocity plateau over the peak ground velocity",
            rs.velocity_amplification,
            value=ratios.velocity_amplification,
            vmax=fit.vmax,
            pgv=g.pgv,
        )
    if ratios.displacement_amplification is not None:
        sheet.step(
            "Displacement plateau over the peak ground displacement",
            rs.displacement_amplification,
            value=ratios.displacement_amplification,
            dmax=fit.dmax,
            pgd=g.pgd,
        )
    if ratios.terminal_velocity_ratio is not None:
        sheet.step(
            "Velocity plateau over the terminal velocity",
            rs.terminal_velocity_ratio,
            value=ratios.terminal_velocity_ratio,
            vmax=fit.vmax,
            vt=abs(g.terminal_velocity),
        )


# --- ordinates at the requested periods, and the code -----------------------------------------------


def _at_period_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    if r.at is None:
        return
    for i, t in enumerate(case.at_periods):
        key = period_key(t)
        sd = float(r.at.sd[i])
        sheet.record(  # the peak of the exact response at this period
            f"Spectral displacement at T = {t:g} s",
            Refs(NJ, Ref(PAPER, "Sec. 3")),
            rf"RSD({t:g}\,\mathrm{{s}}) = \max_t |u|",
            _q(sd, "m", "mm"),
            symbol="RSD",
        )
        v, a = float(r.at.psv[i]), float(r.at.psa[i])  # ω·SD and ω²·SD, as solved
        sheet.step(f"Spectral velocity at T = {t:g} s", avd.rsv_from_rsd, value=v, rsd=sd, period=t, display="mm/s")
        sheet.step(f"Spectral acceleration at T = {t:g} s", avd.rsa_from_rsd, value=a, rsd=sd, period=t)
        sheet.report(SPECTRAL_ACCELERATION.item(key, t=t), a)
        sheet.report(SPECTRAL_VELOCITY.item(key, t=t), v)
        sheet.report(SPECTRAL_DISPLACEMENT.item(key, t=t), sd)


def _site_code_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult, c: SiteCodeSpectrum) -> None:
    """The overlay of a pluggable code: its steps, then the record against it at at_periods."""
    from actions_cli.commands.seismic.codes import replay

    replay(sheet, c.log, report=False, prefix="Code overlay: ")
    spec = c.spectrum
    if not math.isclose(case.damping, spec.damping):
        sheet.warn(
            f"The {spec.label} spectrum is {spec.damping * 100:g} % damped; the record's spectra are computed at ζ = "
            f"{case.damping * 100:g} %: the ratios compare different dampings."
        )
    rows = []
    for i, t in enumerate(case.at_periods):
        args = spec.arguments(t)
        code = sheet.step(
            f"Code spectral acceleration at T = {t:g} s",
            spec.piecewise,  # the step writes the condition of the branch that applies
            value=float(c.rsa_at[i]),
            **args,
        )
        ratio = sheet.step(
            f"Record over code at T = {t:g} s",
            rs.code_ratio,
            value=float(c.ratio_at[i]),
            rsa=float(r.at.psa[i]),
            rsa_code=code,
        )
        g = STANDARD_GRAVITY
        rows.append([f"{t:g}", format_number(float(r.at.psa[i]) / g), format_number(code / g), format_number(ratio, 3)])
    sheet.notes.append(
        f"Code overlay: the {spec.label} elastic site spectrum, drawn in the same four formats (RSV = RSA·T/2π, "
        "RSD = RSA·(T/2π)², Eq. 2a, 2c); the CSV gives the record/code ratio at every period. " + spec.construct
    )
    sheet.notes.extend(c.log.notes)
    for w in c.log.warnings:
        sheet.warn(w)
    if rows:
        sheet.tables.append(
            Table(
                f"Record against the {spec.label} spectrum",
                Refs(spec.piecewise.ref, Ref(PAPER, "Eq. (2c)")),
                ["T (s)", "RSA record (g)", "RSA code (g)", "record/code"],
                rows,
            )
        )


def _code_steps(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    c = r.code
    if c is None:
        return
    if isinstance(c, SiteCodeSpectrum):
        _site_code_steps(sheet, case, r, c)
        return
    if c.location is not None:
        sheet.given(
            "Z",
            f"hazard design factor, {c.location}",
            c.z_table,
            "",
            Ref(AS1170_4, as1170_4.TABLE_3_2, name="AS 1170.4"),
        )
    else:
        sheet.given("Z", "hazard design factor", c.z_table, "")
    if c.z != c.z_table:
        sheet.record(
            "Amendment 2 minimum hazard design factor", as1170_4.AMENDMENT_2, r"Z = \max(Z, 0.08)", Quantity(c.z, "")
        )
    sheet.given(
        "k_p",
        f"probability factor, P = 1/{1 / c.annual_probability:.6g}",
        c.kp,
        "",
        Ref(AS1170_4, "Table 3.1", name="AS 1170.4"),
    )
    kpz = sheet.step("Hazard: kp times Z", as1170_4.kpz_product, value=c.kpz_product, kp=c.kp, z=c.z)
    if c.kpz != kpz:
        sheet.record(
            "Minimum kpZ",
            as1170_4.AMENDMENT_2.plus(", Cl 3.3 and Table 3.3"),
            r"k_pZ = \max(k_pZ, (k_pZ)_{min})",
            Quantity(c.kpz, ""),
        )
    if not math.isclose(case.damping, 0.05):
        sheet.warn(
            f"AS 1170.4 Table 6.4 is a 5 % damped spectrum; the record's spectra are computed at ζ = "
            f"{case.damping * 100:g} %: the ratios compare different dampings."
        )
    rows = []
    for i, t in enumerate(case.at_periods):
        ch = sheet.step(
            f"Spectral shape factor at T = {t:g} s (modal form, with the 0–0.1 s ramp)",
            as1170_4.SHAPE_FACTOR,
            value=float(c.shape_at[i]),
            ref=Ref(AS1170_4, "Table 6.4"),
            note=as1170_4.spectral_shape_rule(t, c.site_class, ramp=True),
            **as1170_4.shape_factor_arguments(c.site_class, t, ramp=True),
        )
        code = sheet.step(
            f"AS 1170.4 spectral acceleration at T = {t:g} s",
            as1170_4.elastic_spectral_acceleration,
            value=float(c.rsa_at[i]),
            kpz=c.kpz,
            ch=ch,
        )
        ratio = sheet.step(
            f"Record over code at T = {t:g} s",
            rs.code_ratio,
            value=float(c.ratio_at[i]),
            rsa=float(r.at.psa[i]),
            rsa_code=code,
        )
        rows.append(
            [
                f"{t:g}",
                format_number(float(r.at.psa[i]) / STANDARD_GRAVITY),
                format_number(code / STANDARD_GRAVITY),
                format_number(ratio, 3),
            ]
        )
    edition = as1170_4.EDITION
    if case.edition != as1170_4.DEFAULT_EDITION:
        edition = f"{as1170_4.EDITION_2024}, with the hazard factor given and the steps of {as1170_4.EDITION}"
        sheet.notes.append(as1170_4.EDITION_2024_NOTE)
        sheet.warn(
            f"Edition {as1170_4.EDITION_2024} selected for the overlay: no value specific to it is built in (none "
            f"could be confirmed); Z is as given and every other step applies {as1170_4.EDITION}: check each "
            "against the 2024 edition."
        )
    sheet.notes.append(
        f"AS 1170.4 overlay ({edition}): Table 6.4 class {c.site_class}, kpZ = {c.kpz:.4g}, "
        "the modal form (0–0.1 s ramp), "
        "drawn in the same four formats (RSV = RSA·T/2π, RSD = RSA·(T/2π)², Eq. 2a, 2c); the CSV gives the "
        "record/code ratio at every period."
    )
    if rows:
        sheet.tables.append(
            Table(
                f"Record against AS 1170.4 Table 6.4 class {c.site_class} (kpZ = {c.kpz:.4g})",
                Refs(Ref(AS1170_4, "Cl 6.4, Table 6.4"), Ref(PAPER, "Eq. (2c)")),
                ["T (s)", "RSA record (g)", "RSA code (g)", "record/code"],
                rows,
            )
        )


def record(sheet: CaseSheet, case: SpectrumCase, r: SpectrumResult) -> None:
    """Lay out a solved spectrum case on its sheet."""
    kind = "ground record" if case.record is not None else f"{case.pulse.shape} pulse"
    sheet.model = f"Elastic response spectra of a {kind} (Unified model, Sec. 3) and the tri-linear A–V–D fit"
    _inputs(sheet, case, r)
    if case.pulse is not None:
        _pulse_steps(sheet, case, r)
    _ground_steps(sheet, case, r)
    _spectrum_steps(sheet, case, r)
    _at_period_steps(sheet, case, r)
    _code_steps(sheet, case, r)
    if np.any(r.spectrum.free_vibration_governs):
        n = int(np.count_nonzero(r.spectrum.free_vibration_governs))
        sheet.notes.append(
            f"At {n} of the {r.spectrum.periods.size} periods the peak displacement is reached in the free "
            "vibration after the excitation ends (included exactly)."
        )
