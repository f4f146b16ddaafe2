"""Step 2, the spectrum: Table 6.4 or the paper's tri-linear construct, in the A–V–D form.

AS 1170.4–2007 Cl 6.4 and Table 6.4 (Ch(T) by site class, with the 0–0.1 s ramp for the
spectra and without it for the equivalent static analysis of Cl 6.2), or the unified model's
tri-linear construct (Sec. 2: Amax = 3·Z·Fa, Vmax = 1.8·750·Z·Fv mm/s, T_c2 = 1.5 s) with its
comparison against Table 6.4; Amax, Vmax, Dmax, the corner periods T_c1 and T_c2 (the paper's
T1 and T2) and C1–C3 (Eq. 1a–1c); RSA, RSV and RSD (Eq. 2a–2c) at the structure's period T1
and at listed periods.
"""

from __future__ import annotations

from actions_cli.citations import AS1170_4, PAPER, Ref, Refs
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from actions_cli.cases.seismic import SeismicCase
from actions_cli.commands.seismic.common import num
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.mechanics import spectrum as avd
from actions_cli.provisions import as1170_4
from actions_cli.sheet import CaseSheet, Quantity, Table
from actions_cli.units import format_number
from actions_cli.commands.seismic.results import RESULTS


@dataclass(frozen=True)
class _Layout:
    """How a construct's step is laid out: its title, a note, whether its LaTeX names the
    corner periods (written T_c1, T_c2), and a record to make just before it (called with the
    values computed so far, by key)."""

    title: str
    note: str = ""
    corner: bool = False
    before: Callable[[dict[str, float]], None] | None = None


def _replay(sheet: CaseSheet, trace: tuple[avd.TracedStep, ...], layout: dict[str, _Layout]) -> None:
    """Lay a construct's traced steps out on the sheet, in the order it computed them."""
    values: dict[str, float] = {}
    for traced in trace:
        how = layout[traced.key]
        if how.before is not None:
            how.before(values)
        f = avd.with_corner_symbols(traced.formula) if how.corner else traced.formula
        values[traced.key] = sheet.step(how.title, f, note=how.note, value=traced.value, **traced.arguments)


@dataclass(frozen=True)
class Comparison:
    """The paper's construct against Table 6.4 for the stated class (same kpZ)."""

    table: avd.TrilinearSpectrum  # Table 6.4, class as stated
    implied_fv: dict[str, float]  # the velocity-branch factor Table 6.4 implies for each class (c2/c2(Be))
    nearest: str  # the class whose velocity branch the construct's Fv matches


@dataclass(frozen=True)
class SiteSpectrum:
    """Step 2: the site's spectrum (SI), the steps of its construct, and what the sheet compares."""

    spec: avd.TrilinearSpectrum
    trace: tuple[avd.TracedStep, ...]
    comparison: Comparison | None  # the paper's construct only
    ordinates: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None  # (T, RSA, RSV, RSD) at listed periods


def solve_spectrum(case: SeismicCase, kpz: float) -> SiteSpectrum:
    """The site's spectrum: Table 6.4 or the paper's construct (pure)."""
    trace = avd.Trace()
    cls = case.site.subsoil_class
    comparison = None
    if case.spectrum.model == "as1170.4":
        spec = as1170_4.standard_spectrum(kpz, cls, step=trace)
    else:
        fv = case.spectrum.fv
        spec = avd.paper_spectrum(kpz, case.spectrum.fa, fv, step=trace)
        be = as1170_4.spectral_shape_coefficients("Be")
        implied = {c: as1170_4.spectral_shape_coefficients(c).c2 / be.c2 for c in as1170_4.SITE_CLASSES}
        nearest = min(implied, key=lambda c: abs(implied[c] - fv))
        comparison = Comparison(as1170_4.standard_spectrum(kpz, cls), implied, nearest)
    ordinates = None
    if case.spectrum.periods is not None:
        periods = np.asarray(case.spectrum.periods, dtype=float)
        rsa = spectral_rsa(case, spec, kpz, periods, ramp=True)
        ordinates = (periods, rsa, avd.rsv_from_rsa(rsa, periods), avd.rsd_from_rsa(rsa, periods))
    return SiteSpectrum(spec, tuple(trace.steps), comparison, ordinates)


def _record_c1(sheet: CaseSheet) -> Callable[[dict[str, float]], None]:
    def record(values: dict[str, float]) -> None:
        # a rule: Eq. (1a) sets C1 equal to Amax (no computation)
        sheet.record(
            "Coefficient C1 of Eq. (1a)",
            Ref(PAPER, "Eq. (1a)"),
            r"C_1 = A_{max}",
            Quantity.from_si(values["amax"], "m/s^2", "g0"),
        )

    return record


def _standard(sheet: CaseSheet, cls: str, site: SiteSpectrum) -> None:
    b = as1170_4.spectral_shape_coefficients(cls)
    sheet.given_text(
        r"C_{h,max},\ c_2,\ c_3",
        f"Table 6.4 coefficients, class {cls}",
        f"{b.cap:g}; {b.c2:g} s; {b.c3:g} s²",
        Ref(AS1170_4, "Table 6.4", name="AS 1170.4"),
    )
    # a table look-up: the Table 6.4 coefficients of the class, beside the branches of Ch(T)
    # as as1170_4.SHAPE_FACTOR states them (the formula every Ch value on the sheet comes from)
    sheet.record(
        f"Spectral shape factor branches, site class {cls}",
        Ref(AS1170_4, "Cl 6.4, Table 6.4"),
        as1170_4.SHAPE_FACTOR.latex,
        f"Ch,max = {b.cap:g}; c2 = {b.c2:g} s; c3 = {b.c3:g} s²; "
        f"ramp Ch = {b.ramp_intercept:g} + {b.ramp_slope:g}·T for 0 ≤ T ≤ 0.1 s (spectra only)",
    )

    def tc2(_: dict[str, float]) -> None:
        # a table look-up: Table 6.4 starts its c3/T² branch at T = 1.5 s
        sheet.record(
            "Second corner period",
            Ref(AS1170_4, "Table 6.4 (c3/T² branch from T = 1.5 s)"),
            r"T_{c2}",
            Quantity(b.t2, "s"),
        )

    layout = {
        "t1": _Layout("First corner period (end of the plateau)"),
        "amax": _Layout("Maximum spectral acceleration (plateau)", before=tc2),
        "vmax": _Layout("Maximum spectral velocity (c2/T branch)"),
        "dmax": _Layout("Maximum spectral displacement (c3/T² branch)"),
        "c2": _Layout("Coefficient C2 of Eq. (1b)", corner=True, before=_record_c1(sheet)),
        "c3": _Layout("Coefficient C3 of Eq. (1c)"),
    }
    _replay(sheet, site.trace, layout)


def _paper(sheet: CaseSheet, case: SeismicCase, kpz: float, site: SiteSpectrum) -> None:

    def tc2(_: dict[str, float]) -> None:
        # a rule of the paper's construct: T_c2 = 1.5 s for every subsoil class in Australia
        sheet.record(
            "Second corner period (paper's construct)",
            Ref(PAPER, "Sec. 2 (iii)"),
            r"T_{c2}",
            Quantity(avd.PAPER_T2, "s"),
            note="1.5 s for all subsoil classes in Australia",
        )

    layout = {
        "amax": _Layout(
            "Maximum spectral acceleration (paper's construct)",
            note="Z of the paper's construct taken as kpZ (equal to Z for P = 1/500, kp = 1)",
        ),
        "vmax": _Layout("Maximum spectral velocity (paper's construct)", note="PGV on rock = 750·Z mm/s"),
        "dmax": _Layout("Maximum spectral displacement (paper's construct)", corner=True, before=tc2),
        "t1": _Layout("First corner period (plateau meets the constant-velocity branch)", corner=True),
        "c2": _Layout("Coefficient C2 of Eq. (1b)", corner=True, before=_record_c1(sheet)),
        "c3": _Layout("Coefficient C3 of Eq. (1c)", corner=True),
    }
    _replay(sheet, site.trace, layout)
    _compare_with_table_6_4(sheet, site, kpz, case.site.subsoil_class, case.spectrum.fa, case.spectrum.fv)


def _compare_with_table_6_4(sheet: CaseSheet, site: SiteSpectrum, kpz: float, cls: str, fa: float, fv: float) -> None:
    """Table and notes: how the paper's construct differs from Table 6.4 for the stated class."""
    paper, table = site.spec, site.comparison.table  # type: ignore[union-attr]
    implied_fv, nearest = site.comparison.implied_fv, site.comparison.nearest  # type: ignore[union-attr]
    rows = []
    in_g = 1.0 / STANDARD_GRAVITY
    for label, attr, scale in (
        ("Amax = C1 (g)", "amax", in_g),
        ("Vmax (mm/s)", "vmax", 1e3),
        ("Dmax (mm)", "dmax", 1e3),
        ("T_c1 (s)", "t1", 1.0),
        ("T_c2 (s)", "t2", 1.0),
        ("C2 (g·s)", "c2", in_g),
        ("C3 (g·s²)", "c3", in_g),
    ):
        a, b = getattr(paper, attr) * scale, getattr(table, attr) * scale
        rows.append([label, num(a), num(b), num(a / b, 3)])
    sheet.tables.append(
        Table(
            f"Paper's tri-linear construct against AS 1170.4 Table 6.4, class {cls}, same kpZ = {num(kpz, 3)}",
            Refs(Ref(PAPER, "Sec. 2"), Ref(AS1170_4, "Table 6.4")),
            ["parameter", "paper (used)", f"Table 6.4 {cls}", "ratio"],
            rows,
        )
    )
    be = as1170_4.spectral_shape_coefficients("Be")
    b = as1170_4.spectral_shape_coefficients(cls)
    sheet.notes.append(
        f"Model used: the paper's tri-linear construct (Amax = 3·Z·Fa, Vmax = 1.8·750·Z·Fv mm/s, "
        f"Dmax = Vmax·T_c2/2π, T_c2 = 1.5 s), not AS 1170.4 Table 6.4. Differences from Table 6.4: "
        f"C1 = 3·Z·Fa = {3 * fa:g}·kpZ against the table's plateau cap {b.cap:g}·kpZ for class {cls}; "
        "no 0–0.1 s ramp (the plateau runs to T = 0); the velocity branch follows Fv."
    )
    sheet.notes.append(
        f"Fv = {fv:g} corresponds to the velocity branch of Table 6.4 class {nearest} "
        f"(c2 = {as1170_4.spectral_shape_coefficients(nearest).c2:g} s = {implied_fv[nearest]:.3g} × "
        f"{be.c2:g} s of class Be)"
        + (
            "."
            if nearest == cls
            else f", not the stated class {cls} (c2 = {b.c2:g} s, equivalent Fv = {implied_fv[cls]:.3g})."
        )
    )
    if nearest != cls:
        sheet.warn(
            f"The trilinear model with Fv = {fv:g} matches Table 6.4 class {nearest}'s velocity "
            f"branch, not the stated class {cls}: its Vmax is {paper.vmax / table.vmax:.2f} × that of "
            f"Table 6.4 class {cls}."
        )


def _record_results(sheet: CaseSheet, spec: avd.TrilinearSpectrum) -> None:
    sheet.report(RESULTS["max_acceleration"], spec.amax)
    sheet.report(RESULTS["max_velocity"], spec.vmax)
    sheet.report(RESULTS["max_displacement"], spec.dmax)
    sheet.report(RESULTS["corner_period_1"], spec.t1)
    sheet.report(RESULTS["corner_period_2"], spec.t2)
    sheet.report(RESULTS["c1"], spec.c1)
    sheet.report(RESULTS["c2"], spec.c2)
    sheet.report(RESULTS["c3"], spec.c3)


def spectral_rsa(case: SeismicCase, spec: avd.TrilinearSpectrum, kpz: float, periods, ramp: bool):
    """RSA (m/s²) at ``periods``: kpZ·Ch(T)·g of Table 6.4 (with or without the ramp), or the paper's."""
    if case.spectrum.model == "as1170.4":
        ch = np.asarray(as1170_4.spectral_shape_factor(periods, case.site.subsoil_class, ramp=ramp))
        return np.asarray(as1170_4.elastic_spectral_acceleration(kpz, ch))
    return np.asarray(spec.rsa(periods))


def _ordinates_table(sheet: CaseSheet, case: SeismicCase, site: SiteSpectrum, kpz: float) -> None:
    spec = site.spec
    periods, rsa, rsv, rsd = site.ordinates  # type: ignore[misc]
    standard = case.spectrum.model == "as1170.4"
    rows = []
    for t, a, v, d in zip(periods, rsa / STANDARD_GRAVITY, rsv, rsd, strict=True):
        first = num(a / kpz) if standard else avd.trilinear_region(float(t), spec.t1, spec.t2)
        rows.append([format_number(float(t), 4, True), first, num(a), num(v * 1e3), num(d * 1e3)])
    if standard:
        title = (
            f"Spectral ordinates, Table 6.4 class {case.site.subsoil_class} with the 0–0.1 s ramp "
            "(modal analysis form; equivalent static analysis uses the plateau)"
        )
        ref = Refs(Ref(AS1170_4, "Table 6.4"), Ref(PAPER, "Eq. (2a), (2c)"))
        header = ["T (s)", "Ch(T)", "RSA (g)", "RSV (mm/s)", "RSD (mm)"]
    else:
        title = "Spectral ordinates, the paper's tri-linear construct"
        ref = "Unified model, Eq. (1a)–(1c), (2a), (2c)"
        header = ["T (s)", "segment", "RSA (g)", "RSV (mm/s)", "RSD (mm)"]
    sheet.tables.append(Table(title, ref, header, rows))


@dataclass(frozen=True)
class AtPeriod:
    """The spectrum at the structure's period T1 (SI)."""

    t: float
    ch: float  # Ch(T1) (Table 6.4, equivalent static: no ramp), or RSA/kpZ of the construct
    rsa: float  # [m/s²]
    rsv: float  # [m/s]
    rsd: float  # [m]
    ch_ramp: float | None  # Table 6.4 with the ramp (the modal form), where T1 ≤ 0.1 s
    region: str  # the tri-linear segment T1 lies on


def solve_at_period(case: SeismicCase, spec: avd.TrilinearSpectrum, kpz: float, t: float) -> AtPeriod:
    """Ch(T1) (or its equivalent) and RSA, RSV, RSD at the structure's period (pure)."""
    cls, ch_ramp = case.site.subsoil_class, None
    if case.spectrum.model == "as1170.4":
        ch = float(as1170_4.SHAPE_FACTOR(**as1170_4.shape_factor_arguments(cls, t, ramp=False)))
        rsa = float(as1170_4.elastic_spectral_acceleration(kpz=kpz, ch=ch))
        if t <= as1170_4.RAMP_END_PERIOD:
            ch_ramp = float(as1170_4.spectral_shape_factor(t, cls, ramp=True))
    else:
        rsa = float(avd.TRILINEAR_RSA(**_trilinear_arguments(spec, t)))
        ch = float(as1170_4.shape_factor_from_acceleration(rsa=rsa, kpz=kpz))
    rsv, rsd = float(avd.rsv_from_rsa(rsa=rsa, period=t)), float(avd.rsd_from_rsa(rsa=rsa, period=t))
    return AtPeriod(t, ch, rsa, rsv, rsd, ch_ramp, avd.trilinear_region(t, spec.t1, spec.t2))


def _trilinear_arguments(spec: avd.TrilinearSpectrum, t: float) -> dict[str, float]:
    return {"period": t, "c1": spec.c1, "c2": spec.c2, "c3": spec.c3, "t1": spec.t1, "t2": spec.t2}


def record_at_period(
    sheet: CaseSheet, case: SeismicCase, spec: avd.TrilinearSpectrum, kpz: float, at: AtPeriod
) -> None:
    """The spectrum at the structure's period on the sheet, and its results."""
    cls, t = case.site.subsoil_class, at.t
    if case.spectrum.model == "as1170.4":
        sheet.step(
            "Spectral shape factor at the structure's period (equivalent static: no ramp)",
            as1170_4.SHAPE_FACTOR,
            ref=Ref(AS1170_4, "Table 6.4, Cl 6.2"),
            note=as1170_4.spectral_shape_rule(t, cls, ramp=False),
            value=at.ch,
            **as1170_4.shape_factor_arguments(cls, t, ramp=False),
        )
        sheet.step(
            "Elastic spectral acceleration at T1",
            as1170_4.elastic_spectral_acceleration,
            value=at.rsa,
            kpz=kpz,
            ch=at.ch,
        )
        if at.ch_ramp is not None:
            sheet.notes.append(
                f"T1 = {t:.3g} s ≤ 0.1 s: the equivalent static plateau is used; the modal "
                f"spectrum (with the ramp) gives Ch = {at.ch_ramp:.4g}."
            )
    else:
        sheet.step(
            "Spectral acceleration at T1 (paper's tri-linear construct)",
            avd.piecewise_with_corner_symbols(avd.TRILINEAR_RSA),
            note=f"{at.region}-controlled segment",
            value=at.rsa,
            **_trilinear_arguments(spec, t),
        )
        sheet.step(
            "Equivalent spectral shape factor of the tri-linear construct",
            as1170_4.shape_factor_from_acceleration,
            value=at.ch,
            rsa=at.rsa,
            kpz=kpz,
        )
    sheet.step("Spectral velocity at T1", avd.rsv_from_rsa, value=at.rsv, rsa=at.rsa, period=t, display="mm/s")
    sheet.step("Spectral displacement at T1", avd.rsd_from_rsa, value=at.rsd, rsa=at.rsa, period=t, display="mm")
    sheet.notes.append(
        f"T1 = {t:.3g} s lies on the {at.region}-controlled segment of the spectrum "
        f"(corner periods T_c1 = {spec.t1:.3g} s, T_c2 = {spec.t2:.3g} s; Unified model, Sec. 2)."
    )
    label = (
        "Spectral shape factor Ch(T1)"
        if case.spectrum.model == "as1170.4"
        else "Spectral shape factor Ch(T1) (tri-linear: RSA/kpZ)"
    )
    sheet.report(RESULTS["spectral_shape_factor"], at.ch, label)
    sheet.report(RESULTS["spectral_acceleration"], at.rsa)
    sheet.report(RESULTS["spectral_velocity"], at.rsv)
    sheet.report(RESULTS["spectral_displacement"], at.rsd)


def record_spectrum(sheet: CaseSheet, case: SeismicCase, kpz: float, site: SiteSpectrum) -> None:
    """Step 2 on the sheet: the site's spectrum (Table 6.4 or the paper's construct), its results
    and any ordinates table."""
    if case.spectrum.model == "as1170.4":
        _standard(sheet, case.site.subsoil_class, site)
    else:
        _paper(sheet, case, kpz, site)
        sheet.warn(
            "The spectrum is the paper's tri-linear construct, not AS 1170.4 Table 6.4: values "
            "derived from it are for comparison, not AS 1170.4 design values."
        )
    _record_results(sheet, site.spec)
    if site.ordinates is not None:
        _ordinates_table(sheet, case, site, kpz)
