"""`actions spectrum`: response spectra of ground records and pulses (paper Section 3).

Turns a validated :class:`~actions_cli.cases.spectrum.SpectrumCase` into a sheet:
:func:`~.solve.solve` computes the excitation, its ground motion, the exact spectra
(Nigam & Jennings 1969), the tri-linear A–V–D fit and the AS 1170.4 overlay in SI
(:class:`~.solve.SpectrumResult`); :func:`~.record.record` lays them out as steps;
:mod:`.figures` adds the figures and the CSV of every ordinate, and the comparison of a
ground and a collision pulse of one file (the paper's Figure 6). :mod:`.command` declares
the command (its sheet: solve, record, then the figures).
"""

from __future__ import annotations

from actions_cli.results import prefix_units, reporting_units

from .record import record
from .results import AT_PERIOD, RESULTS, SUMMARY_KEYS
from .solve import SpectrumResult, solve

COMMAND = "spectrum"

RESULT_KEYS = reporting_units(RESULTS)  # result key → the unit it is reported in (commands.RESULT_KEYS_DOC)

RESULT_KEY_PREFIXES = prefix_units(AT_PERIOD)  # per requested period T: "<name>@<T>s", T in seconds written with {:g}

__all__ = ["RESULTS", "RESULT_KEYS", "RESULT_KEY_PREFIXES", "SUMMARY_KEYS", "SpectrumResult", "record", "solve"]
