"""The pier-collision command's results: key, label and reporting unit, declared once (the README lists them)."""

from __future__ import annotations

from actions_cli.commands import member_target
from actions_cli.results import TEXT, PerItemSpec, ResultSpec, declare

RESULTS = declare(
    ResultSpec("impact_speed", "Impact speed v_r", "km/h", "m/s"),
    ResultSpec("pier_mass", "Pier effective mass M", "t", "kg"),
    ResultSpec("pier_stiffness", "Pier stiffness K", "MN/m", "N/m"),
    ResultSpec("pier_period", "Pier period T", "s"),
    ResultSpec("vehicle_period", "Vehicle period T_m", "s"),
    ResultSpec("target_velocity", "Pier velocity V (Eq. 4a)", "m/s"),
    ResultSpec("generalised_force", "Generalised force", "kN", "N"),
    ResultSpec("en_annex_c_force", "EN Annex C force", "kN", "N"),
    ResultSpec("en_annex_c_duration", "EN Annex C duration Δt", "s"),
    ResultSpec("th_reaction_force", "2DOF reaction", "kN", "N"),
    ResultSpec("th_contact_force", "2DOF contact force", "kN", "N"),
    ResultSpec("th_reaction_force_min", "2DOF reverse (rebound) reaction", "kN", "N"),
    ResultSpec("design_force", "Design force F_d", "kN", "N", design_action=True, at="the point of impact on the pier"),
    ResultSpec("governing_model", "Governing model", TEXT, design_action=True),
    *member_target.RESULTS.values(),
    ResultSpec("target_period", "Period of the pier's idealisation the design uses", "s"),
    *member_target.EFFECT_RESULTS.values(),
)
"""Every result a pier-collision sheet can give (per code load: :data:`PER_CODE_LOAD`)."""

CODE_LOAD = PerItemSpec("code_load", "Code load: {name}", "kN", "N")
UTILISATION = PerItemSpec("utilisation", "Demand / code-load ratio F_d / F_code for {key}", "")
COVERED_SPEED = PerItemSpec("covered_speed", "Impact speed covered by {key}", "km/h", "m/s")
PER_CODE_LOAD = (CODE_LOAD, UTILISATION, COVERED_SPEED)
"""The results given once per code load compared, keys ``<prefix>:<code load id>``."""

SUMMARY_KEYS = (
    "impact_speed",
    "generalised_force",
    "en_annex_c_force",
    "th_reaction_force",
    "design_force",
    "governing_model",
)
