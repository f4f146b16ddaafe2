"""The calculation of a spectrum case, in SI: the excitation, its ground motion, its spectra,
the tri-linear fit and the AS 1170.4 overlay. No sheet, no pint: :func:`solve` returns a
:class:`SpectrumResult` that :mod:`.record` lays out (every value it shows is solved here)
and :mod:`.figures` draws."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actions_cli.cases.spectrum import STEPS_PER_PERIOD, SpectrumCase, work_problem
from actions_cli.errors import CalculationError
from actions_cli.mechanics import contact
from actions_cli.mechanics import impact as impact_mech
from actions_cli.mechanics import response_spectrum as rs
from actions_cli.mechanics.collision_pulse import CollisionPulse, collision_pulse
from actions_cli.provisions import as1170_4
from actions_cli.provisions import seismic as codes

#: A record whose peak is at most this fraction of its peak before the baseline correction
#: is zero (rounding noise of a record that was all drift).
ZERO_RECORD = 1e-9
#: Annual probability of the overlay when none is given (AS 1170.4 Table 3.1: kp = 1.0).
DEFAULT_ANNUAL_PROBABILITY = 1 / 500


@dataclass(frozen=True)
class Excitation:
    """The ground acceleration as computed with: samples a (m/s², after scale and baseline) at
    Δt (s), what it is (``kind``: "record" or the pulse shape), and its closed-form values
    (pulses: the parameters of the pulse, SI) and baseline coefficients."""

    acceleration: np.ndarray
    time_step: float
    kind: str
    baseline_coefficients: tuple[float, ...] = ()
    amplitude: float | None = None  # half-sine or rectangular A, ground pulse 2πD/td² (m/s²)
    terminal_velocity: float | None = None  # half-sine closed form 2At_d/π (m/s)
    collision: CollisionPulse | None = None
    impact_velocity: float | None = None  # V0 of a collision (m/s)
    peak_velocity: float | None = None  # ground pulse closed form (m/s)
    peak_acceleration: float | None = None  # collision: peak contact force over the target mass (m/s²)
    peak_before_baseline: float = 0.0  # max|a| before the baseline correction (m/s²)

    @property
    def npts(self) -> int:
        return int(self.acceleration.size)

    @property
    def duration(self) -> float:
        """Time from the first to the last sample (s)."""
        return (self.npts - 1) * self.time_step


@dataclass(frozen=True)
class CodeSpectrum:
    """AS 1170.4–2007 Table 6.4 spectrum at the site (5 % damping, modal form with the
    0–0.1 s ramp), on the grid and at the requested periods; kpZ and where it came from."""

    site_class: str
    location: str | None
    z_table: float
    z: float
    annual_probability: float
    kp: float
    kpz_product: float  # kp·Z, before the minimum
    kpz: float
    kpz_floor: float | None
    rsa: np.ndarray  # on the grid, m/s²
    rsa_at: np.ndarray  # at at_periods, m/s²
    shape_at: np.ndarray  # the spectral shape factor Ch(T) at at_periods (scalar rule, as the sheet shows it)
    ratio_at: np.ndarray  # the record's RSA over the code's at at_periods (empty without at_periods)


@dataclass(frozen=True)
class Ratios:
    """The ratios of the paper's Sec. 3 the sheet gives (None where one does not apply: no
    PGV, no displacement plateau or no PGD, a ground motion or no terminal velocity)."""

    velocity_amplification: float | None  # Vmax/PGV
    displacement_amplification: float | None  # Dmax/PGD
    terminal_velocity_ratio: float | None  # Vmax/|V_T| of a pulse


@dataclass(frozen=True)
class SiteCodeSpectrum:
    """The elastic site spectrum of a pluggable seismic code (``code:`` other than as1170.4) on the
    grid and at the requested periods, with the code's steps (provisions.seismic)."""

    log: codes.Log
    spectrum: codes.ElasticSpectrum
    rsa: np.ndarray  # on the grid, m/s²
    rsa_at: np.ndarray  # at at_periods, m/s²
    ratio_at: np.ndarray  # the record's RSA over the code's at at_periods (empty without at_periods)

    @property
    def label(self) -> str:
        return self.spectrum.label


@dataclass(frozen=True)
class SpectrumResult:
    """Everything a spectrum case computes (SI)."""

    excitation: Excitation
    ground: rs.GroundMotion
    spectrum: rs.ResponseSpectrum  # on the period grid
    at: rs.ResponseSpectrum | None  # at at_periods (None when none are asked for)
    fit: rs.TrilinearFit
    code: CodeSpectrum | SiteCodeSpectrum | None
    is_ground: bool
    ratios: Ratios


def _shortest_period(case: SpectrumCase) -> float:
    return min([case.periods.start, *case.at_periods])


def excitation(case: SpectrumCase) -> Excitation:
    """The record (scaled, baseline-corrected) or the sampled pulse."""
    if case.record is not None:
        acc, dt, kind = case.record.acceleration, case.record.dt, "record"
        extra: dict = {}
    else:
        acc, dt, kind, extra = _pulse(case)
    corrected, coefficients = rs.baseline_correction(acc, dt, case.baseline)
    peak = float(np.max(np.abs(acc)))
    return Excitation(corrected, dt, kind, coefficients, peak_before_baseline=peak, **extra)


def _pulse(case: SpectrumCase):
    p = case.pulse
    t_min = _shortest_period(case)
    if p.shape == "collision":
        pr, tg = p.projectile, p.target
        v0 = pr.velocity if pr.velocity is not None else float(impact_mech.drop_velocity(pr.drop_height))
        k = pr.stiffness if pr.stiffness is not None else float(impact_mech.stiffness_from_period(pr.mass, pr.period))
        K = tg.stiffness if tg.stiffness is not None else float(impact_mech.stiffness_from_period(tg.mass, tg.period))

        def limit(steps: int, time_step: float) -> None:
            problem = work_problem("the pulse", steps + 1, time_step, case.period_grid())
            if problem:
                raise CalculationError(problem)

        try:
            c = collision_pulse(pr.mass, k, tg.mass, K, tg.damping, v0, pr.restitution, t_min, limit)
        except contact.IncompleteRunError as exc:
            raise CalculationError(f"the impact's time history did not complete: {exc}") from None
        a_max = float(rs.collision_peak_acceleration(c.peak_contact_force, tg.mass))
        extra = {"collision": c, "impact_velocity": v0, "peak_acceleration": a_max}
        return c.pulse.acceleration, c.pulse.time_step, p.shape, extra
    steps = rs.pulse_steps(p.duration, t_min)
    if p.shape == "ground-displacement":
        pulse = rs.ground_displacement_pulse(p.displacement, p.duration, steps)
        amplitude = float(rs.ground_pulse_peak_acceleration(p.displacement, p.duration))
        v_peak = float(rs.ground_pulse_peak_velocity(p.displacement, p.duration))
        return pulse.acceleration, pulse.time_step, p.shape, {"amplitude": amplitude, "peak_velocity": v_peak}
    if p.shape == "half-sine":
        pulse = rs.half_sine_pulse(p.duration, steps, amplitude=p.amplitude, terminal_velocity=p.terminal_velocity)
        amplitude = (
            p.amplitude if p.amplitude is not None else float(rs.half_sine_amplitude(p.terminal_velocity, p.duration))
        )
        vt = float(rs.half_sine_terminal_velocity(amplitude, p.duration))
        return pulse.acceleration, pulse.time_step, p.shape, {"amplitude": amplitude, "terminal_velocity": vt}
    pulse = rs.rectangular_pulse(p.amplitude, p.duration, steps)
    return pulse.acceleration, pulse.time_step, p.shape, {"amplitude": p.amplitude}


def code_spectrum(case: SpectrumCase, periods, at_periods, psa_at=()) -> CodeSpectrum | SiteCodeSpectrum | None:
    """The code spectrum of the case's site (None without ``site``): AS 1170.4 Table 6.4, or
    the elastic site spectrum of the case's code through the seismic-code interface."""
    site = case.site
    if site is None:
        return None
    if case.code != codes.DEFAULT:
        code, log = codes.code(case.code), codes.Log()
        spec = code.spectrum(case, code.hazard(case, log), log)

        def site_rsa(t):
            t = np.asarray(t, dtype=float)
            return np.atleast_1d(np.asarray(spec.rsa(t), dtype=float)) if t.size else np.zeros(0)

        code_at = site_rsa(at_periods)
        ratio_at = np.array([float(rs.code_ratio(float(a), float(c))) for a, c in zip(psa_at, code_at, strict=True)])
        return SiteCodeSpectrum(log, spec, site_rsa(periods), code_at, ratio_at)
    location = None
    if site.location is not None:
        location, z_table = as1170_4.hazard_factor_for(site.location)
    else:
        z_table = float(site.hazard_factor)
    z = as1170_4.hazard_factor_with_minimum(z_table)[0] if site.minimum_hazard_factor else z_table
    p = case.annual_probability if case.annual_probability is not None else DEFAULT_ANNUAL_PROBABILITY
    kp = as1170_4.probability_factor(p)
    product = float(as1170_4.kpz_product(kp, z))
    kpz, floor, _ = as1170_4.kpz_with_minimum(product, p)

    def rsa(t):
        t = np.asarray(t, dtype=float)
        if t.size == 0:
            return np.zeros(0)
        ch = as1170_4.spectral_shape_factor(t, site.subsoil_class, ramp=True)
        return np.atleast_1d(np.asarray(as1170_4.elastic_spectral_acceleration(kpz, ch), dtype=float))

    cls = site.subsoil_class
    shape_at = np.array(
        [float(as1170_4.SHAPE_FACTOR(**as1170_4.shape_factor_arguments(cls, t, ramp=True))) for t in at_periods]
    )
    code_at = rsa(at_periods)
    ratio_at = np.array([float(rs.code_ratio(float(a), float(c))) for a, c in zip(psa_at, code_at, strict=True)])
    grid = rsa(periods)
    return CodeSpectrum(cls, location, z_table, z, p, kp, product, kpz, floor, grid, code_at, shape_at, ratio_at)


def ratios(ground: rs.GroundMotion, fit: rs.TrilinearFit, is_ground: bool) -> Ratios:
    """The ratios of Sec. 3 that apply to this motion (see :class:`Ratios`)."""
    vt = abs(ground.terminal_velocity)
    return Ratios(
        float(rs.velocity_amplification(fit.vmax, ground.pgv)) if ground.pgv > 0 else None,
        float(rs.displacement_amplification(fit.dmax, ground.pgd)) if fit.dmax is not None and ground.pgd > 0 else None,
        float(rs.terminal_velocity_ratio(fit.vmax, vt)) if not is_ground and vt != 0 else None,
    )


def solve(case: SpectrumCase) -> SpectrumResult:
    """Ground motion, spectra (exact, Nigam & Jennings 1969), tri-linear fit and the overlay."""
    ex = excitation(case)
    periods = rs.period_grid(case.periods.start, case.periods.stop, case.periods.count, case.periods.spacing)
    ground = rs.ground_motion(ex.acceleration, ex.time_step)
    if ground.pga <= ZERO_RECORD * ex.peak_before_baseline:
        after = "" if case.baseline == "none" else " after the baseline correction"
        raise CalculationError(f"the record is zero throughout{after}: there is no response to compute")
    spec = rs.response_spectrum(ex.acceleration, ex.time_step, periods, case.damping, steps_per_period=STEPS_PER_PERIOD)
    at = None
    if case.at_periods:
        at = rs.response_spectrum(
            ex.acceleration, ex.time_step, case.at_periods, case.damping, steps_per_period=STEPS_PER_PERIOD
        )
    try:
        fit = rs.trilinear_fit(periods, spec.sd, spec.psv, spec.psa)
    except ValueError as exc:
        raise CalculationError(f"tri-linear fit: {exc}") from None
    code = code_spectrum(case, periods, case.at_periods, at.psa if at is not None else ())
    return SpectrumResult(ex, ground, spec, at, fit, code, case.is_ground, ratios(ground, fit, case.is_ground))
