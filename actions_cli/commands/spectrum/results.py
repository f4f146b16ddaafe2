"""The spectrum command's results: key, label and reporting unit, declared once (the README lists them)."""

from __future__ import annotations

from actions_cli.results import PerItemSpec, ResultSpec, declare

RESULTS = declare(
    ResultSpec("peak_ground_acceleration", "Peak ground acceleration PGA", "g0", "m/s^2"),
    ResultSpec("peak_ground_velocity", "Peak ground velocity PGV", "mm/s", "m/s"),
    ResultSpec("peak_ground_displacement", "Peak ground displacement PGD", "mm", "m"),
    ResultSpec("terminal_velocity", "Terminal velocity V_T", "mm/s", "m/s"),
    ResultSpec("max_acceleration", "Maximum spectral acceleration Amax", "g0", "m/s^2", design_action=True),
    ResultSpec("max_velocity", "Maximum spectral velocity Vmax", "mm/s", "m/s", design_action=True),
    ResultSpec("max_displacement", "Maximum spectral displacement Dmax", "mm", "m", design_action=True),
    ResultSpec("corner_period_1", "First corner period T_c1", "s"),
    ResultSpec("corner_period_2", "Second corner period T_c2", "s"),
)
"""Every result a spectrum sheet can give, in the README's order (per requested period: :data:`AT_PERIOD`)."""

SPECTRAL_ACCELERATION = PerItemSpec("spectral_acceleration", "RSA at T = {t:g} s", "g0", "m/s^2", "@")
SPECTRAL_VELOCITY = PerItemSpec("spectral_velocity", "RSV at T = {t:g} s", "mm/s", "m/s", "@")
SPECTRAL_DISPLACEMENT = PerItemSpec("spectral_displacement", "RSD at T = {t:g} s", "mm", "m", "@")
AT_PERIOD = (SPECTRAL_ACCELERATION, SPECTRAL_VELOCITY, SPECTRAL_DISPLACEMENT)
"""Results per requested period T: ``<name>@<T>s``, T in seconds written with ``{:g}``."""

SUMMARY_KEYS = ("peak_ground_velocity", "max_acceleration", "max_velocity", "corner_period_1", "corner_period_2")
