"""AS 1170.4–2007 (incl. Amendments 1 and 2) — earthquake actions in Australia.

Pure data and functions on SI floats or numpy arrays: no I/O, no pint. Periods in s, heights
in m, weights and forces in N, moments in N·m. The hazard factors Z and kpZ and the spectral
shape factor Ch(T) are dimensionless as printed in the standard; a spectral acceleration
kpZ·Ch(T)·g is in m/s² like every acceleration here (shown in g on a sheet: ``display="g0"``;
the symbol g in a formula template stands for standard gravity).

Edition: AS 1170.4–2007 as amended by Amendment 2 (2018); AS 1170.4:2024 is not
implemented. Tables 2.1 and 3.2 are built in in their 2007 form (Amendment 2 amended both;
the amended tables were not available), while the Amendment 2 minimum values of Z and kpZ are
applied. Only values confirmed from public sources are built in; the rest must be stated by
the user. Each function names its clause, table or equation. A lookup that fails raises
:class:`actions_cli.errors.ProvisionLookupError` naming the table or clause.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from actions_cli.citations import AS1170_4, Ref
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.errors import ProvisionLookupError
from actions_cli.formula import Branch, Piecewise, formula
from actions_cli.mechanics import spectrum as avd

STANDARD = "AS 1170.4–2007"
#: Amendment 2 (2018) to AS 1170.4–2007, cited by itself where it changed no clause number
#: that could be verified (the minimum Z = 0.08).
AMENDMENT_2 = Ref(AS1170_4, "Amdt 2 (2018)")
#: The edition every seismic sheet applies, and the one it does not.
EDITION = f"{STANDARD} including Amendment 2 (2018)"
NOT_IMPLEMENTED_EDITION = "AS 1170.4:2024"
#: The editions a case can choose (``edition:``): the 2007 edition with Amendment 2 (default),
#: and the 2024 edition, of which no value could be confirmed (see :data:`EDITION_2024_NOTE`).
EDITIONS: tuple[str, ...] = ("2007+A2", "2024")
DEFAULT_EDITION = "2007+A2"
EDITION_2024 = "AS 1170.4:2024"
#: What an ``edition: 2024`` sheet states: nothing specific to 2024 is built in.
EDITION_2024_NOTE = (
    f"Edition selected: {EDITION_2024}. No value specific to the 2024 edition is built in, because none "
    "could be confirmed from a published source: the hazard factor Z is given by the user, and every other "
    f"table and clause (Tables 2.1, 3.1, 3.3, 6.4 and 6.5(A), Cl 6.2–6.3) is applied as in {STANDARD} "
    "including Amendment 2 (2018), as public implementations of the 2024 edition do; the clause, table "
    f"and equation numbers cited are those of that edition. Check every step against {EDITION_2024}."
)


def refuse_2024_location(location: str) -> None:
    """AS 1170.4:2024: no Table 3.2 value is confirmed for the 2024 edition, so a built-in
    location is refused (ProvisionLookupError naming the table to read)."""
    raise ProvisionLookupError(
        f"{EDITION_2024}: the Table 3.2 hazard factor of {location!r} could not be confirmed for the 2024 "
        "edition (a public update changed several values without citing a source); read AS 1170.4:2024 "
        "Table 3.2 and give site.hazard_factor"
    )


#: The 2007 hazard table (Amendment 2 amended it: some entries were removed).
TABLE_3_2 = "Table 3.2 (2007)"
#: The 2007 earthquake design category table (Amendment 2 amended it).
TABLE_2_1 = "Table 2.1 (2007 form)"
#: The scope of the standard (the clause number could not be verified).
SCOPE = Ref(AS1170_4, "Section 1 (scope)", sep=", ")

# ---------------------------------------------------------------------------------------
# Name matching (case- and punctuation-insensitive) and suggestions
# ---------------------------------------------------------------------------------------

_NON_ALNUM = re.compile(r"[^0-9a-z]+")


def normalise_name(name: Any) -> str:
    """Key used to match names: lower case, letters and digits only.

    "ALBURY / WODONGA", "albury-wodonga" and "Albury/Wodonga" all give "alburywodonga".
    """
    return _NON_ALNUM.sub("", str(name).casefold())


def _suggest(name: Any, keys: dict[str, str], n: int) -> list[str]:
    """The ``n`` canonical names whose keys are nearest to ``name`` (difflib ratio)."""
    ranked = difflib.get_close_matches(normalise_name(name), list(keys), n=len(keys), cutoff=0.0)
    out: list[str] = []
    for key in ranked:
        canonical = keys[key]
        if canonical not in out:
            out.append(canonical)
        if len(out) == n:
            break
    return out


# ---------------------------------------------------------------------------------------
# Table 3.1 probability factor kp; Cl 3.3 and Table 3.3 minimum kpZ (Amendment 2)
# ---------------------------------------------------------------------------------------

#: Table 3.1: (return period 1/P in years, kp). High; the 1/50 to 1/20 rows Medium.
PROBABILITY_FACTORS: tuple[tuple[int, float], ...] = (
    (2500, 1.8),
    (2000, 1.7),
    (1500, 1.5),
    (1000, 1.3),
    (800, 1.25),
    (500, 1.0),
    (250, 0.75),
    (200, 0.7),
    (100, 0.5),
    (50, 0.35),
    (25, 0.25),
    (20, 0.20),
)

#: Cl 3.3 and Table 3.3 (Amendment 2, 2018): (return period 1/P in years, (kpZ)min). High.
MINIMUM_KPZ: tuple[tuple[int, float], ...] = (
    (500, 0.08),
    (1000, 0.10),
    (1500, 0.12),
    (2000, 0.14),
    (2500, 0.15),
)

#: Relative tolerance on the return period 1/P when matching a table row (1 %: adjacent
#: rows of Table 3.1 differ by 20 % or more, so 0.000667 still matches 1/1500).
RETURN_PERIOD_RTOL = 0.01


def _return_period(annual_probability: float, where: str) -> float:
    try:
        p = float(annual_probability)
    except (TypeError, ValueError):
        raise ProvisionLookupError(
            f"{STANDARD} {where}: annual probability of exceedance must be a number, got {annual_probability!r}"
        ) from None
    if not (math.isfinite(p) and 0.0 < p < 1.0):
        raise ProvisionLookupError(
            f"{STANDARD} {where}: annual probability of exceedance must lie between 0 and 1 "
            f"(for example 1/500 = 0.002), got {annual_probability!r}"
        )
    return 1.0 / p


def _match_row(annual_probability: float, rows: tuple[tuple[int, float], ...], where: str):
    rp = _return_period(annual_probability, where)
    for table_rp, value in rows:
        if math.isclose(rp, table_rp, rel_tol=RETURN_PERIOD_RTOL):
            return table_rp, value
    return None


def probability_factor(annual_probability: float) -> float:
    """Probability factor kp for an annual probability of exceedance P.

    AS 1170.4–2007 Table 3.1. ``annual_probability`` is P as a float (1/500 = 0.002); the
    row is found by its return period 1/P within a relative tolerance of 1 %. A probability
    not in the table raises ProvisionLookupError listing the allowed values.
    """
    row = _match_row(annual_probability, PROBABILITY_FACTORS, "Table 3.1")
    if row is None:
        allowed = ", ".join(f"1/{rp}" for rp, _ in PROBABILITY_FACTORS)
        rp = 1.0 / float(annual_probability)
        raise ProvisionLookupError(
            f"{STANDARD} Table 3.1: no probability factor kp for annual probability "
            f"P = {float(annual_probability):.6g} (1/{rp:.4g}); the table lists P = {allowed}. "
            "State probability_factor in the case file for another probability."
        )
    return row[1]


def minimum_kpz(annual_probability: float) -> float | None:
    """Minimum value of kpZ for an annual probability P, or None where none is set.

    AS 1170.4–2007 Amendment 2 (2018), Cl 3.3 and Table 3.3: P = 1/500 → 0.08, 1/1000 → 0.10,
    1/1500 → 0.12, 1/2000 → 0.14, 1/2500 → 0.15. Other probabilities: no floor (None).
    Rows are matched by return period within 1 %, as for Table 3.1.
    """
    row = _match_row(annual_probability, MINIMUM_KPZ, "Table 3.3")
    return None if row is None else row[1]


@formula(
    ref=Ref(AS1170_4, "Cl 3.1, Tables 3.1 and 3.2"),
    latex=r"k_pZ = k_p\,Z",
    subst=r"<kp> \times <z>",
    units={"kp": "", "z": ""},
    result_unit="",
)
def kpz_product(kp, z):
    """Product of the probability factor kp (Table 3.1) and hazard factor Z (Table 3.2)."""
    return kp * z


def kpz_with_minimum(kpz: float, annual_probability: float | None) -> tuple[float, float | None, bool]:
    """kpZ with the Amendment 2 floor applied: ``(kpz_used, floor_or_None, raised)``.

    AS 1170.4–2007 Amendment 2, Cl 3.3 and Table 3.3: kpZ is not taken less than (kpZ)min for
    the probabilities Table 3.3 lists. ``raised`` is True only when kpZ < (kpZ)min (a value
    exactly at the floor is not raised). With ``annual_probability=None`` (kp stated
    directly) or a probability not in Table 3.3, no floor is applied.
    """
    floor = None if annual_probability is None else minimum_kpz(annual_probability)
    if floor is None or kpz >= floor:
        return float(kpz), floor, False
    return float(floor), floor, True


# ---------------------------------------------------------------------------------------
# Table 3.2 (2007) hazard design factor Z; Amendment 2 minimum Z = 0.08
# ---------------------------------------------------------------------------------------

#: Table 3.2 (2007 table values; Amendment 2 removed some entries): location name → Z.
HAZARD_FACTORS: dict[str, float] = {
    # capital cities
    "Adelaide": 0.10,
    "Brisbane": 0.05,
    "Canberra": 0.08,
    "Darwin": 0.09,
    "Hobart": 0.03,
    "Melbourne": 0.08,
    "Perth": 0.09,
    "Sydney": 0.08,
    # other places
    "Albany": 0.08,
    "Albury/Wodonga": 0.09,
    "Alice Springs": 0.08,
    "Ballarat": 0.08,
    "Bathurst": 0.08,
    "Bendigo": 0.09,
    "Broome": 0.12,
    "Bundaberg": 0.11,
    "Burnie": 0.07,
    "Cairns": 0.06,
    "Camden": 0.09,
    "Carnarvon": 0.09,
    "Coffs Harbour": 0.05,
    "Cooma": 0.08,
    "Dampier": 0.12,
    "Derby": 0.09,
    "Dubbo": 0.08,
    "Esperance": 0.09,
    "Geelong": 0.10,
    "Geraldton": 0.09,
    "Gladstone": 0.09,
    "Gold Coast": 0.05,
    "Gosford": 0.09,
    "Grafton": 0.05,
    "Gippsland": 0.10,
    "Goulburn": 0.09,
    "Karratha": 0.12,
    "Katoomba": 0.09,
    "Latrobe Valley": 0.10,
    "Launceston": 0.04,
    "Lismore": 0.05,
    "Lorne": 0.10,
    "Mackay": 0.07,
    "Maitland": 0.10,
    "Mittagong": 0.09,
    "Morisset": 0.10,
    "Newcastle": 0.11,
    "Noosa": 0.08,
    "Orange": 0.08,
    "Port Augusta": 0.11,
    "Port Lincoln": 0.10,
    "Port Hedland": 0.12,
    "Port Macquarie": 0.06,
    "Port Pirie": 0.10,
    "Robe": 0.10,
    "Rockhampton": 0.08,
    "Shepparton": 0.09,
    "Tamworth": 0.07,
    "Taree": 0.08,
    "Tennant Creek": 0.13,
    "Toowoomba": 0.06,
    "Townsville": 0.07,
    "Tweed Heads": 0.05,
    "Uluru": 0.08,
    "Wagga Wagga": 0.09,
    "Wangaratta": 0.09,
    "Whyalla": 0.09,
    "Wollongong": 0.09,
    "Woomera": 0.08,
    "Wyndham": 0.09,
    "Wyong": 0.10,
    # Meckering region
    "Ballidu": 0.15,
    "Corrigin": 0.14,
    "Cunderdin": 0.22,
    "Dowerin": 0.20,
    "Goomalling": 0.16,
    "Kellerberrin": 0.14,
    "Meckering": 0.20,
    "Northam": 0.14,
    "Wongan Hills": 0.15,
    "Wickepin": 0.15,
    "York": 0.14,
    # islands
    "Christmas Island": 0.15,
    "Cocos Islands": 0.08,
    "Heard Island": 0.10,
    "Lord Howe Island": 0.06,
    "Macquarie Island": 0.60,
    "Norfolk Island": 0.08,
}

#: Other spellings accepted for a Table 3.2 entry. "Macquarie" alone is deliberately not an
#: alias: it could mean Macquarie Island (0.60) or Port Macquarie (0.06).
_LOCATION_ALIASES: dict[str, str] = {
    "Albury": "Albury/Wodonga",
    "Wodonga": "Albury/Wodonga",
    "Carnavon": "Carnarvon",
    "Christmas": "Christmas Island",
    "Cocos": "Cocos Islands",
    "Cocos Island": "Cocos Islands",
    "Cocos (Keeling) Islands": "Cocos Islands",
    "Heard": "Heard Island",
    "Lord Howe": "Lord Howe Island",
    "Norfolk": "Norfolk Island",
}

_LOCATION_KEYS: dict[str, str] = {normalise_name(k): k for k in HAZARD_FACTORS}
_LOCATION_KEYS.update({normalise_name(a): c for a, c in _LOCATION_ALIASES.items()})

#: Amendment 2 (2018): minimum hazard design factor for most of Australia.
MINIMUM_HAZARD_FACTOR = 0.08


def nearest_locations(name: str, n: int = 3) -> list[str]:
    """The ``n`` Table 3.2 (2007) location names nearest to ``name`` (difflib), nearest first.

    Matching ignores case and punctuation; aliases count towards their canonical name.
    """
    return _suggest(name, _LOCATION_KEYS, n)


def hazard_factor_for(location: str) -> tuple[str, float]:
    """Hazard design factor Z of a location: ``(canonical_name, Z_table)``.

    AS 1170.4–2007 Table 3.2 in its 2007 form (including the Meckering region and islands;
    Amendment 2 amended the table, so a value should be checked against the current table).
    Matching ignores case and punctuation ("wagga wagga", "ALBURY / WODONGA"). The value
    returned is the table value; apply :func:`hazard_factor_with_minimum` for Amendment 2.
    An unknown name raises ProvisionLookupError with the nearest listed names.
    """
    key = normalise_name(location)
    canonical = _LOCATION_KEYS.get(key)
    if canonical is None:
        suggestions = ", ".join(nearest_locations(location, 3))
        raise ProvisionLookupError(
            f"{STANDARD} {TABLE_3_2}: location {location!r} is not listed; nearest listed "
            f"names: {suggestions}. For another place state site.hazard_factor."
        )
    return canonical, HAZARD_FACTORS[canonical]


def hazard_factor_with_minimum(z: float) -> tuple[float, bool]:
    """Hazard factor with the Amendment 2 minimum applied: ``(Z_used, raised)``.

    AS 1170.4–2007 Amendment 2 (2018): minimum Z = 0.08 (the amendment did not amend Cl 3.2;
    it is cited as the amendment). It applies to "most of Australia" (the excluded areas are
    not encoded): this
    function raises *every* value below 0.08 to 0.08 and reports ``raised=True``; a value
    at or above 0.08 is returned unchanged. Callers that know the floor does not apply to a
    site skip this function (the sheet must then say so).
    """
    if z < MINIMUM_HAZARD_FACTOR:
        return MINIMUM_HAZARD_FACTOR, True
    return float(z), False


# ---------------------------------------------------------------------------------------
# Table 6.4 spectral shape factor Ch(T)
# ---------------------------------------------------------------------------------------

SITE_CLASSES: tuple[str, ...] = ("Ae", "Be", "Ce", "De", "Ee")
_SITE_CLASS_KEYS: dict[str, str] = {normalise_name(c): c for c in SITE_CLASSES}

#: End of the short-period ramp of Table 6.4 (s).
RAMP_END_PERIOD = 0.1
#: Second corner period T_c2 (s): start of the 1/T² branch of Table 6.4, all classes. The
#: corner periods are written T_c1 and T_c2 (the unified model paper calls them T1 and T2):
#: T1 is the structure's fundamental period, as in the standard.
SECOND_CORNER_PERIOD = 1.5


@dataclass(frozen=True)
class SpectralShapeBranches:
    """Coefficients of the Table 6.4 branches for one site sub-soil class.

    ramp: Ch = ramp_intercept + ramp_slope·T on 0 ≤ T ≤ 0.1 s (modal / time history);
    plateau and velocity: Ch = min(cap, c2/T) on 0.1 < T ≤ 1.5 s;
    displacement: Ch = c3/T² for T > 1.5 s. Corner periods: ``t1`` is T_c1, ``t2`` is T_c2.
    """

    site_class: str
    cap: float
    c2: float  # s
    c3: float  # s²
    ramp_intercept: float
    ramp_slope: float  # 1/s

    @property
    def t1(self) -> float:
        """First corner period T_c1 = c2/cap (s): the plateau ends here."""
        return self.c2 / self.cap

    @property
    def t2(self) -> float:
        """Second corner period T_c2 = 1.5 s."""
        return SECOND_CORNER_PERIOD


#: Table 6.4, 5 % damping (High).
SPECTRAL_SHAPE_BRANCHES: dict[str, SpectralShapeBranches] = {
    "Ae": SpectralShapeBranches("Ae", 2.35, 0.704, 1.056, 0.8, 15.5),
    "Be": SpectralShapeBranches("Be", 2.94, 0.88, 1.32, 1.0, 19.4),
    "Ce": SpectralShapeBranches("Ce", 3.68, 1.25, 1.874, 1.3, 23.8),
    "De": SpectralShapeBranches("De", 3.68, 1.98, 2.97, 1.1, 25.8),
    "Ee": SpectralShapeBranches("Ee", 3.68, 3.08, 4.62, 1.1, 25.8),
}


def site_class_name(site_class: str) -> str:
    """Canonical site sub-soil class name ("be", "B_e" → "Be").

    AS 1170.4–2007 Cl 4.2 / Table 6.4 classes Ae, Be, Ce, De, Ee; the user states the class
    (the classification rules are not encoded). Unknown names raise ProvisionLookupError.
    """
    canonical = _SITE_CLASS_KEYS.get(normalise_name(site_class))
    if canonical is None:
        near = _suggest(site_class, _SITE_CLASS_KEYS, 2)
        raise ProvisionLookupError(
            f"{STANDARD} Table 6.4: unknown site sub-soil class {site_class!r}; expected one "
            f"of {', '.join(SITE_CLASSES)} (nearest: {', '.join(near)})"
        )
    return canonical


def spectral_shape_coefficients(site_class: str) -> SpectralShapeBranches:
    """Branch coefficients of Table 6.4 for a site class (AS 1170.4–2007 Table 6.4)."""
    return SPECTRAL_SHAPE_BRANCHES[site_class_name(site_class)]


def corner_periods(site_class: str) -> tuple[float, float]:
    """First and second corner periods (T_c1, T_c2) in s: T_c1 = c2/cap, T_c2 = 1.5 s (Table 6.4)."""
    b = spectral_shape_coefficients(site_class)
    return b.t1, b.t2


@formula(
    ref=Ref(AS1170_4, "Table 6.4"),
    latex=r"T_{c1} = \frac{c_2}{C_{h,max}}",
    subst=r"\frac{<c2>}{<cap>}",
    units={"c2": "s", "cap": ""},
    result_unit="s",
)
def first_corner_period(c2, cap):
    """First corner period: the plateau cap meets the c2/T branch (Table 6.4)."""
    return c2 / cap


@formula(
    ref=Ref(AS1170_4, "Table 6.4 (0–0.1 s ramp)"),
    latex=r"C_h = a + b\,T",
    subst=r"<intercept> + <slope> \times <period>",
    units={"intercept": "", "slope": "1/s", "period": "s"},
    result_unit="",
)
def shape_factor_ramp(intercept, slope, period):
    """Ch = a + b·T on the short-period ramp 0 ≤ T ≤ 0.1 s (modal and time-history analysis)."""
    return intercept + slope * period


@formula(
    ref=Ref(AS1170_4, "Table 6.4 (plateau)"),
    latex=r"C_h = C_{h,max}",
    subst=r"<cap>",
    units={"cap": ""},
    result_unit="",
)
def shape_factor_plateau(cap):
    """Ch = Ch,max on the plateau, up to the first corner period T_c1 = c2/Ch,max."""
    return cap


@formula(
    ref=Ref(AS1170_4, "Table 6.4 (c2/T branch)"),
    latex=r"C_h = \frac{c_2}{T}",
    subst=r"\frac{<c2>}{<period>}",
    units={"c2": "s", "period": "s"},
    result_unit="",
)
def shape_factor_velocity(c2, period):
    """Ch = c2/T on T_c1 < T ≤ 1.5 s."""
    return c2 / period


@formula(
    ref=Ref(AS1170_4, "Table 6.4 (c3/T² branch)"),
    latex=r"C_h = \frac{c_3}{T^2}",
    subst=r"\frac{<c3>}{<period>^2}",
    units={"c3": "s^2", "period": "s"},
    result_unit="",
)
def shape_factor_displacement(c3, period):
    """Ch = c3/T² for T > 1.5 s."""
    return c3 / period**2


#: Table 6.4 Ch(T) as a piecewise formula, branches tried in order; its arguments are given
#: by :func:`shape_factor_arguments`. The ramp applies only with ``ramp=True`` (modal and
#: time-history analysis); without it (equivalent static analysis, Cl 6.2) the plateau runs
#: down to T = 0. T = 0.1 s belongs to the ramp, T = T_c1 to the plateau, T = 1.5 s to c2/T.
SHAPE_FACTOR = Piecewise(
    name="Ch(T)",
    ref=Ref(AS1170_4, "Table 6.4"),
    branches=(
        Branch(
            r"0 \le T \le 0.1\,\mathrm{s}",
            lambda period, ramp, **_: np.logical_and(ramp, np.asarray(period) <= RAMP_END_PERIOD),
            shape_factor_ramp,
        ),
        Branch(r"T \le T_{c1}", lambda period, t1, **_: np.asarray(period) <= t1, shape_factor_plateau),
        Branch(
            r"T_{c1} < T \le 1.5\,\mathrm{s}",
            lambda period, **_: np.asarray(period) <= SECOND_CORNER_PERIOD,
            shape_factor_velocity,
        ),
        Branch(
            r"T > 1.5\,\mathrm{s}",
            lambda period, **_: np.asarray(period) > SECOND_CORNER_PERIOD,
            shape_factor_displacement,
        ),
    ),
)


def shape_factor_arguments(site_class: str, period, ramp: bool = True) -> dict[str, Any]:
    """The keyword arguments of :data:`SHAPE_FACTOR` for a site class (Table 6.4 coefficients)
    at ``period`` (s, scalar or array; finite and ≥ 0, ValueError otherwise)."""
    b = spectral_shape_coefficients(site_class)
    t = np.asarray(period, dtype=float)
    if not np.all((t >= 0.0) & np.isfinite(t)):
        raise ValueError(f"{STANDARD} Table 6.4: periods must be finite and >= 0 s")
    return {
        "period": t,  # an array (0-d for a scalar): the branches not taken may divide by zero
        "cap": b.cap,
        "c2": b.c2,
        "c3": b.c3,
        "intercept": b.ramp_intercept,
        "slope": b.ramp_slope,
        "t1": b.t1,
        "ramp": ramp,
    }


def spectral_shape_factor(period, site_class: str, ramp: bool = True):
    """Spectral shape factor Ch(T), 5 % damping; vectorised over ``period`` (s).

    AS 1170.4–2007 Table 6.4, the branches of :data:`SHAPE_FACTOR` and the edges they include:

    * ``ramp=True`` (modal and time-history analysis): 0 ≤ T ≤ 0.1 s → a + b·T
      (T = 0 gives Ch(0) = a; T = 0.1 s belongs to the ramp, which equals the cap there);
    * ``ramp=False`` (equivalent static analysis): the plateau is used down to T = 0;
    * 0.1 < T ≤ 1.5 s → the cap for T ≤ T_c1 = c2/cap, c2/T above (T = 1.5 s belongs here);
    * T > 1.5 s → c3/T².

    A scalar period gives a float, an array an array of the same shape. Negative or
    non-finite periods raise ValueError.
    """
    return SHAPE_FACTOR(**shape_factor_arguments(site_class, period, ramp))


def spectral_shape_rule(period: float, site_class: str, ramp: bool = True) -> str:
    """Text of the Table 6.4 branch used for a scalar period, for a calculation sheet."""
    b = spectral_shape_coefficients(site_class)
    branch = SHAPE_FACTOR.choose(**shape_factor_arguments(site_class, float(period), ramp))
    c = b.site_class
    if branch.formula is shape_factor_ramp:
        return f"Table 6.4 class {c}, 0 ≤ T ≤ 0.1 s: Ch = {b.ramp_intercept:g} + {b.ramp_slope:g}·T"
    if branch.formula is shape_factor_plateau:
        lower = "0 ≤ T" if not ramp else "0.1 < T"
        return f"Table 6.4 class {c}, {lower} ≤ T_c1 = {b.t1:.3f} s: Ch = {b.cap:g} (plateau)"
    if branch.formula is shape_factor_velocity:
        return f"Table 6.4 class {c}, T_c1 < T ≤ 1.5 s: Ch = {b.c2:g}/T"
    return f"Table 6.4 class {c}, T > 1.5 s: Ch = {b.c3:g}/T²"


@formula(
    ref=Ref(AS1170_4, "Cl 6.4, Table 6.4"),
    latex=r"S_a = k_pZ\,C_h(T)\,g",
    subst=r"<kpz> \times <ch> \times g",
    units={"kpz": "", "ch": "", "g": "m/s^2"},
    result_unit="m/s^2",
    display="g0",
)
def elastic_spectral_acceleration(kpz, ch, g=STANDARD_GRAVITY):
    """Elastic site hazard spectral acceleration kpZ·Ch(T)·g (m/s²)."""
    return kpz * ch * g


@formula(
    ref=Ref(AS1170_4, "Cl 6.4 (RSA = kpZ·Ch(T)·g)"),
    latex=r"C_h = \frac{RSA}{k_pZ\,g}",
    subst=r"\frac{<rsa>}{<kpz> \times g}",
    units={"rsa": "m/s^2", "kpz": "", "g": "m/s^2"},
    result_unit="",
    show={"rsa": "g0"},
)
def shape_factor_from_acceleration(rsa, kpz, g=STANDARD_GRAVITY):
    """The spectral shape factor equivalent to a spectral acceleration RSA (m/s²) at kpZ."""
    return rsa / (kpz * g)


def standard_spectrum(kpz: float, site_class: str, step: avd.Step = avd.evaluate) -> avd.TrilinearSpectrum:
    """A–V–D form of AS 1170.4–2007 Table 6.4 scaled by kpZ (model "as1170.4"; Unified model, Sec. 2).

    T_c1 = c2/cap; Amax = kpZ·cap·g; Vmax = kpZ·c2·g/(2π); Dmax = kpZ·c3·g/(4π²);
    C1 = Amax; C2 = C1·T_c1 (= kpZ·c2·g); C3 = kpZ·c3·g (= C2·T_c2 except for Ce, see
    :func:`~actions_cli.mechanics.spectrum.standard_coefficient_c3`); T_c2 = 1.5 s. SI
    throughout. The tri-linear RSA equals kpZ·Ch(T)·g with ``ramp=False`` (the plateau runs
    down to T = 0). Each value is computed by ``step`` (see
    :mod:`actions_cli.mechanics.spectrum`), in this order: t1, amax, vmax, dmax, c2, c3.
    Unknown class: ProvisionLookupError.
    """
    b = spectral_shape_coefficients(site_class)
    t1 = step("t1", first_corner_period, c2=b.c2, cap=b.cap)
    amax = step("amax", avd.standard_max_acceleration, kpz=kpz, cap=b.cap)
    vmax = step("vmax", avd.standard_max_velocity, kpz=kpz, c2=b.c2)
    dmax = step("dmax", avd.standard_max_displacement, kpz=kpz, c3=b.c3)
    c2 = step("c2", avd.coefficient_c2, c1=amax, t1=t1)
    c3 = step("c3", avd.standard_coefficient_c3, kpz=kpz, c3=b.c3)
    return avd.TrilinearSpectrum("as1170.4", amax, vmax, dmax, t1, b.t2, amax, c2, c3)


# ---------------------------------------------------------------------------------------
# Clause 6.2 equivalent static analysis
# ---------------------------------------------------------------------------------------

#: Cl 6.2.3 coefficient kt by structural system (High).
PERIOD_COEFFICIENTS: dict[str, float] = {
    "steel_moment_frame": 0.11,
    "concrete_moment_frame": 0.075,
    "eccentrically_braced_steel_frame": 0.06,
    "other": 0.05,
}
_SYSTEM_KEYS: dict[str, str] = {normalise_name(k): k for k in PERIOD_COEFFICIENTS}


def period_coefficient(system: str) -> float:
    """Coefficient kt for the structural system (AS 1170.4–2007 Cl 6.2.3).

    steel_moment_frame 0.11, concrete_moment_frame 0.075, eccentrically_braced_steel_frame
    0.06, other 0.05 ("other" covers all other structures). Matching ignores case and
    punctuation ("Steel moment frame" works); unknown names raise ProvisionLookupError.
    """
    key = _SYSTEM_KEYS.get(normalise_name(system))
    if key is None:
        near = ", ".join(_suggest(system, _SYSTEM_KEYS, 2))
        raise ProvisionLookupError(
            f"{STANDARD} Cl 6.2.3: unknown structural system {system!r} for kt; expected one "
            f"of {', '.join(PERIOD_COEFFICIENTS)} (nearest: {near})"
        )
    return PERIOD_COEFFICIENTS[key]


@formula(
    ref=Ref(AS1170_4, "Cl 6.2.3, Eq. 6.2(7)"),
    latex=r"T_1 = 1.25\,k_t\,h_n^{0.75}",
    subst=r"1.25 \times <kt> \times <hn>^{0.75}",
    units={"kt": "", "hn": "m"},
    result_unit="s",
    empirical=True,
)
def fundamental_period(kt, hn):
    """Fundamental natural period T1 (s) from kt and the structure height hn (m)."""
    return 1.25 * kt * hn**0.75


@formula(
    ref=Ref(AS1170_4, "Cl 6.2.1"),
    latex=r"C_d = k_pZ\,C_h(T_1)\,\frac{S_p}{\mu}",
    subst=r"<kpz> \times <ch> \times \frac{<sp>}{<mu>}",
    units={"kpz": "", "ch": "", "sp": "", "mu": ""},
    result_unit="",
)
def base_shear_coefficient(kpz, ch, sp, mu):
    """Horizontal design action coefficient kpZ·Ch(T1)·Sp/μ (dimensionless)."""
    return kpz * ch * sp / mu


@formula(
    ref=Ref(AS1170_4, "Cl 6.2.1"),
    latex=r"V = C_d\,W_t",
    subst=r"<coefficient> \times <wt>",
    units={"coefficient": "", "wt": "N"},
    result_unit="N",
    display="kN",
)
def base_shear(coefficient, wt):
    """Horizontal equivalent static base shear V (N) from the coefficient and Wt (N)."""
    return coefficient * wt


@formula(
    ref=Ref(AS1170_4, "Cl 6.3"),
    latex=(r"k = \min\!\left(2,\ \max\!\left(1,\ 1 + \frac{T_1 - 0.5}{2}\right)\right)"),
    subst=r"\min\!\left(2,\ \max\!\left(1,\ 1 + \frac{<t1> - 0.5}{2}\right)\right)",
    units={"t1": "s"},
    result_unit="",
    empirical=True,
)
def distribution_exponent(t1):
    """Exponent k of the vertical distribution: 1 for T1 ≤ 0.5 s, 2 for T1 ≥ 2.5 s, linear
    between (k = 1 + (T1 − 0.5)/2, T1 in s: an empirical rule, its constants in seconds).
    Vectorised; a scalar gives a float."""
    k = np.clip(1.0 + (np.asarray(t1, dtype=float) - 0.5) / 2.0, 1.0, 2.0)
    return float(k) if k.ndim == 0 else k


def _array(x):
    """``x`` as an array; an array-like that has a shape already (numpy, or one carrying
    units) is kept as it is, so a quantity keeps its unit."""
    return x if hasattr(x, "shape") else np.asarray(x, dtype=float)


def _levels(weights, heights):
    w, h = _array(weights), _array(heights)
    if len(np.shape(w)) != 1 or np.shape(w) != np.shape(h) or np.size(w) == 0:
        raise ValueError("weights and heights must be 1-D arrays of the same, non-zero length")
    if np.any(w < 0 * w) or np.any(h < 0 * h) or not (np.all(np.isfinite(w)) and np.all(np.isfinite(h))):
        raise ValueError("level weights and heights must be finite and >= 0")
    return w, h


@formula(
    ref=Ref(AS1170_4, "Cl 6.3"),
    latex=r"F_i = V\,\frac{W_i\,h_i^{k}}{\sum_j W_j\,h_j^{k}}",
    subst=r"<v> \times \frac{W_i\,h_i^{<k>}}{\sum_j W_j\,h_j^{<k>}}",
    units={"v": "N", "weights": "N", "heights": "m", "k": ""},
    result_unit="N",
    display="kN",
)
def level_forces(v, weights, heights, k):
    """Horizontal equivalent static force Fi (N) at each level, in the order given.

    ``weights`` Wi (N) and ``heights`` hi above the base (m) are arrays of equal length;
    the forces sum to V. Raises ValueError for empty, negative or all-zero input.
    """
    w, h = _levels(weights, heights)
    share = w * h**k
    total = share.sum()
    if not total > 0 * total:
        raise ValueError("sum of Wi·hi^k is zero: at least one level needs weight and height")
    return v * share / total


def storey_shears(forces) -> np.ndarray:
    """Storey shear (N) below each level, bottom level first: V_i = Σ_{j ≥ i} F_j.

    ``forces`` (N) must be ordered bottom level first; element 0 is the base shear
    (statics of the AS 1170.4–2007 Cl 6.3 level forces).
    """
    f = np.asarray(forces, dtype=float)
    return np.cumsum(f[::-1])[::-1]


def overturning_moments(forces, heights) -> np.ndarray:
    """Overturning moments (N·m) at the base and at each level, base first.

    Returns n + 1 values: M at h = 0, then M at each level i, M_i = Σ_{j: h_j > h_i} F_j
    (h_j − h_i) (the top level gives 0). ``heights`` (m) must be ascending, bottom first.
    """
    f = np.asarray(forces, dtype=float)
    h = np.asarray(heights, dtype=float)
    if f.shape != h.shape or f.ndim != 1:
        raise ValueError("forces and heights must be 1-D arrays of the same length")
    if np.any(np.diff(h) < 0) or (h.size and h[0] < 0):
        raise ValueError("heights must be >= 0 and ascending (bottom level first)")
    at = np.concatenate(([0.0], h))
    lever = np.clip(h[None, :] - at[:, None], 0.0, None)
    return lever @ f


#: Cl 5.3 (EDC I): the horizontal force at a level is this fraction of the level's weight,
#: so it is also the coefficient V/Wt that produces the EDC I base shear.
EDC1_FORCE_COEFFICIENT = 0.1


@formula(
    ref=Ref(AS1170_4, "Cl 5.3 (EDC I)"),
    latex=r"F_i = 0.1\,W_i",
    subst=r"0.1 \times <weight>",
    units={"weight": "N"},
    result_unit="N",
    display="kN",
)
def edc1_level_force(weight):
    """EDC I simplified horizontal force Fi = 0.1·Wi (N) at a level.

    Vectorised over the level weights Wi (N): a scalar gives a float, an array an array."""
    return EDC1_FORCE_COEFFICIENT * weight


@formula(
    ref=Ref(AS1170_4, "Cl 5.3 (EDC I: the level forces 0.1 Wi summed)"),
    latex=r"V = \sum_i 0.1\,W_i = 0.1\,W_t",
    subst=r"0.1 \times <wt>",
    units={"wt": "N"},
    result_unit="N",
    display="kN",
)
def edc1_base_shear(wt):
    """EDC I base shear V = Σ 0.1·Wi = 0.1·Wt (N) from the seismic weight Wt (N)."""
    return edc1_level_force(wt)


# ---------------------------------------------------------------------------------------
# Table 6.5(A) structural ductility and performance factors (steel and concrete)
# ---------------------------------------------------------------------------------------

#: Table 6.5(A), steel and concrete: listed (μ, Sp) combinations (High). Masonry and
#: timber rows are not built in (Low).
SP_MU_STEEL_CONCRETE: tuple[tuple[float, float], ...] = (
    (4.0, 0.67),
    (3.0, 0.67),
    (2.0, 0.77),
    (1.0, 0.77),
)


@formula(
    ref=Ref(AS1170_4, "Table 6.5(A) (steel and concrete)"),
    latex=r"\frac{S_p}{\mu}",
    subst=r"\frac{<sp>}{<mu>}",
    units={"sp": "", "mu": ""},
    result_unit="",
)
def performance_over_ductility(sp, mu):
    """The ratio Sp/μ of the structural performance factor to the ductility (Cl 6.2.1)."""
    return sp / mu


def is_listed_sp_mu(mu: float, sp: float) -> bool:
    """Whether (μ, Sp) is a combination listed in AS 1170.4–2007 Table 6.5(A) for steel
    and concrete structures (μ = 4 or 3 with Sp = 0.67; μ = 2 or 1 with Sp = 0.77).

    Values match within 1e-6. An unlisted combination is not an error here: the command
    decides whether to warn.
    """
    return any(math.isclose(mu, m, abs_tol=1e-6) and math.isclose(sp, s, abs_tol=1e-6) for m, s in SP_MU_STEEL_CONCRETE)


# ---------------------------------------------------------------------------------------
# Section 1 scope (importance level 1); Table 2.1 earthquake design category (2007 form)
# ---------------------------------------------------------------------------------------


def exempt_from_earthquake_design(importance_level: int) -> bool:
    """Whether the structure is exempt from earthquake design by the standard's scope.

    AS 1170.4–2007, Section 1 (scope; the clause number could not be verified): structures
    of importance level 1 are not required to be designed for earthquake actions.
    """
    return importance_level == 1 and not isinstance(importance_level, bool)


def minimum_kpz_allowed(kp: float, annual_probability: float | None, minimum_z_applied: bool) -> float | None:
    """The smallest kpZ the Amendment 2 minimum values allow, or None where neither applies.

    The larger of kp·Zmin (Amendment 2 minimum Z = 0.08, when it is applied to the site) and
    (kpZ)min of Cl 3.3 and Table 3.3 for the probability P (when the table lists P).
    """
    floors = [kp * MINIMUM_HAZARD_FACTOR] if minimum_z_applied else []
    if annual_probability is not None:
        table = minimum_kpz(annual_probability)
        if table is not None:
            floors.append(table)
    return max(floors) if floors else None


#: Table 2.1, first kpZ row for IL2 (upper limits, inclusive) by site class.
EDC_KPZ_LOW: dict[str, float] = {"Ae": 0.14, "Be": 0.11, "Ce": 0.08, "De": 0.05, "Ee": 0.05}
#: Table 2.1, second kpZ row for IL2 and first row for IL3 (upper limits, inclusive).
EDC_KPZ_MID: dict[str, float] = {"Ae": 0.21, "Be": 0.17, "Ce": 0.12, "De": 0.08, "Ee": 0.08}

_EDGE_RTOL = 1e-9


def _le(a: float, b: float) -> bool:
    """a ≤ b, counting values within 1e-9 (relative) of b as on the boundary."""
    return a <= b or math.isclose(a, b, rel_tol=_EDGE_RTOL)


def _ge(a: float, b: float) -> bool:
    """a ≥ b, counting values within 1e-9 (relative) of b as on the boundary."""
    return a >= b or math.isclose(a, b, rel_tol=_EDGE_RTOL)


def unreachable_edc_rows(importance_level: int, kpz_floor: float | None) -> list[str]:
    """The kpZ bands of Table 2.1 (2007 form) for this importance level that a kpZ of at
    least ``kpz_floor`` can no longer reach, as text, e.g. "IL2, site classes De, Ee:
    kpZ ≤ 0.05" (the band of EDC I for hn ≤ 12 m).

    Table 2.1 is built in in its 2007 form while the Amendment 2 minimum values of Z and kpZ
    are applied: a band whose upper kpZ limit lies below the floor is never used (a limit
    equal to the floor, within 1e-9, is still reached). IL1 (no category) and IL4 (no kpZ
    bands) have none; with no floor there are none.
    """
    if kpz_floor is None or importance_level not in (2, 3):
        return []
    if importance_level == 2:
        bands = [(EDC_KPZ_LOW, None), (EDC_KPZ_MID, EDC_KPZ_LOW)]
    else:
        bands = [(EDC_KPZ_MID, None)]
    rows = []
    for upper, lower in bands:
        groups: dict[tuple[float, float | None], list[str]] = {}
        for cls in SITE_CLASSES:
            if upper[cls] < kpz_floor and not math.isclose(upper[cls], kpz_floor, rel_tol=_EDGE_RTOL):
                groups.setdefault((upper[cls], None if lower is None else lower[cls]), []).append(cls)
        for (hi, lo), classes in groups.items():
            band = f"kpZ ≤ {hi:g}" if lo is None else f"{lo:g} < kpZ ≤ {hi:g}"
            which = ("site class " if len(classes) == 1 else "site classes ") + ", ".join(classes)
            rows.append(f"IL{importance_level}, {which}: {band}")
    return rows


def earthquake_design_category(
    importance_level: int, kpz: float, site_class: str, height: float
) -> tuple[str | None, str]:
    """Earthquake design category from Table 2.1: ``(category, rule_text)``.

    AS 1170.4–2007 Table 2.1 in its 2007 form (Amendment 2 amended the table; the amended
    form is not built in, so a category should be checked against the current table and
    may be stated in the case). ``height`` is hn in m. kpZ limits and heights within 1e-9 (relative) of a
    boundary count as on it. Rows:

    * IL1: exempt from earthquake design by the standard's scope (Section 1; see
      :func:`exempt_from_earthquake_design`) → ``(None, text)`` (no exception: the command
      decides what to report).
    * IL2, kpZ ≤ low limit (De/Ee 0.05, Ce 0.08, Be 0.11, Ae 0.14):
      hn ≤ 12 m → "I"; 12 < hn < 50 m → "II"; hn ≥ 50 m → "III".
    * IL2, low < kpZ ≤ mid limit (0.08, 0.12, 0.17, 0.21): hn < 50 m → "II"; ≥ 50 m → "III".
    * IL2, kpZ above the mid limit: hn < 25 m → "II"; hn ≥ 25 m → "III".
    * IL3, kpZ ≤ mid limit: hn < 50 m → "II"; ≥ 50 m → "III"; above: < 25 m → "II",
      ≥ 25 m → "III".
    * IL4 (any kpZ): hn < 12 m → "II"; hn ≥ 12 m → "III".

    Unknown importance level or site class raises ProvisionLookupError; a negative height
    or kpZ raises ValueError.
    """
    if importance_level not in (1, 2, 3, 4) or isinstance(importance_level, bool):
        raise ProvisionLookupError(
            f"{STANDARD} Table 2.1: importance level must be 1, 2, 3 or 4, got {importance_level!r}"
        )
    il = int(importance_level)
    sc = site_class_name(site_class)
    kpz = float(kpz)
    hn = float(height)
    if not (math.isfinite(hn) and hn >= 0.0):
        raise ValueError(f"{STANDARD} Table 2.1: structure height hn must be >= 0 m, got {height!r}")
    if not (math.isfinite(kpz) and kpz >= 0.0):
        raise ValueError(f"{STANDARD} Table 2.1: kpZ must be >= 0, got {kpz!r}")

    head = f"{STANDARD} {TABLE_2_1}: IL{il}"
    if exempt_from_earthquake_design(il):
        return None, f"{SCOPE}: importance level 1 structures are exempt from earthquake design"
    if il == 4:
        cat = "II" if not _ge(hn, 12.0) else "III"
        rel = "<" if cat == "II" else "≥"
        return cat, f"{head}, any kpZ: hn = {hn:g} m {rel} 12 m → EDC {cat}"

    low, mid = EDC_KPZ_LOW[sc], EDC_KPZ_MID[sc]
    if il == 2 and _le(kpz, low):
        if _le(hn, 12.0):
            cat, hrule = "I", f"hn = {hn:g} m ≤ 12 m"
        elif _ge(hn, 50.0):
            cat, hrule = "III", f"hn = {hn:g} m ≥ 50 m"
        else:
            cat, hrule = "II", f"12 m < hn = {hn:g} m < 50 m"
        krule = f"kpZ = {kpz:g} ≤ {low:g}"
    elif _le(kpz, mid):
        cat = "III" if _ge(hn, 50.0) else "II"
        hrule = f"hn = {hn:g} m {'≥' if cat == 'III' else '<'} 50 m"
        krule = f"{low:g} < kpZ = {kpz:g} ≤ {mid:g}" if il == 2 else f"kpZ = {kpz:g} ≤ {mid:g}"
    else:
        cat = "III" if _ge(hn, 25.0) else "II"
        hrule = f"hn = {hn:g} m {'≥' if cat == 'III' else '<'} 25 m"
        krule = f"kpZ = {kpz:g} > {mid:g}"
    return cat, f"{head}, site class {sc}, {krule}, {hrule} → EDC {cat}"
