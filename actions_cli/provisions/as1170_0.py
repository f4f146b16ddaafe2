"""AS/NZS 1170.0:2002 — structural design actions, general principles (earthquake parts only).

Pure data and functions: no I/O, no pint. The annual probabilities of exceedance for
Australia are those of Appendix F, Table F2 (Table 3.3 of the standard is the New Zealand
table); only the values that could be confirmed are built in, the rest must be stated by
the user.
"""

from __future__ import annotations

import math

from actions_cli.citations import AS1170_0, Ref
from actions_cli.errors import ProvisionLookupError

STANDARD = "AS/NZS 1170.0"
#: Where the Australian annual probabilities of exceedance are tabulated.
TABLE_F2 = Ref(AS1170_0, "Appendix F, Table F2", name=STANDARD)

#: Annual probability of exceedance of the ultimate-limit-state earthquake, Australia,
#: 50-year design working life (Appendix F, Table F2):
#: importance level → P.
EARTHQUAKE_ANNUAL_PROBABILITY_50Y: dict[int, float] = {
    1: 1 / 250,
    2: 1 / 500,
    3: 1 / 1000,
}

#: Design working life (years) for which the table above holds.
DESIGN_WORKING_LIFE = 50.0

_STATE_IT = f"read {TABLE_F2} (and the applicable building regulations) and state annual_probability in the case file"


def earthquake_annual_probability(importance_level: int, design_working_life: float = 50.0) -> float:
    """Annual probability of exceedance P for the earthquake ultimate limit state.

    AS/NZS 1170.0 Appendix F, Table F2 (Australia), 50-year design working life:
    IL1 → 1/250, IL2 → 1/500, IL3 → 1/1000. Returns P as a float
    (1/500 = 0.002).

    Raises ProvisionLookupError, telling the user to state ``annual_probability``, for
    importance level 4 (sources disagree, 1/1500 vs 1/2500: not built in), for a design
    working life other than 50 years, and for an importance level outside 1–4.
    """
    if importance_level not in (1, 2, 3, 4) or isinstance(importance_level, bool):
        raise ProvisionLookupError(f"{TABLE_F2}: importance level must be 1, 2, 3 or 4, got {importance_level!r}")
    life = float(design_working_life)
    if not math.isclose(life, DESIGN_WORKING_LIFE, rel_tol=1e-9):
        raise ProvisionLookupError(
            f"{TABLE_F2}: the annual probability of exceedance for earthquake is "
            f"built in only for a 50-year design working life (got {life:g} years); {_STATE_IT}"
        )
    if int(importance_level) == 4:
        raise ProvisionLookupError(
            f"{TABLE_F2}: the annual probability of exceedance for earthquake for "
            f"importance level 4 is not built in (sources give 1/1500 or 1/2500); {_STATE_IT}"
        )
    return EARTHQUAKE_ANNUAL_PROBABILITY_50Y[int(importance_level)]
