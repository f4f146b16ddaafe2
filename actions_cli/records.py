"""Ground-acceleration records read from text files: ``columns`` and PEER NGA ``.AT2``.

The reader returns the numbers as written in the file (no units attached, no scale applied):
the command that uses a record converts them with the case's ``units`` and ``scale``. Every
problem is a :class:`RecordError` carrying the 1-based line number (None for the file as a
whole) and a message, which the command layer turns into a ``FILE:LINE: key: message`` line.

Formats:

* ``columns`` — numbers separated by whitespace and/or commas, one sample per line, the
  decimal mark a point; every field of a data line must be a finite number. Blank lines and
  lines whose first non-blank character is ``#``, ``%`` or ``!`` are comments; ``skip_rows``
  skips that many lines at the top first (a header).
  ``column`` (1-based) picks the acceleration; an optional ``time_column`` gives the times,
  which must be uniform: with Δt = (t_last − t_first)/(n − 1), every t_i lies within 1 % of Δt
  of t_first + i·Δt. Without a time column the time step comes from the case.
* ``peer-at2`` — the PEER NGA strong-motion database layout: four header lines (title, event
  and station, "ACCELERATION TIME SERIES IN UNITS OF G", "NPTS= n, DT= Δt SEC"; the older
  "n Δt NPTS, DT" form of the fourth line is accepted too), then the NPTS values, several per
  line. The unit named in line 3 is reported ("g0" for G).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

FORMATS = ("columns", "peer-at2")
COMMENT_MARKS = ("#", "%", "!")
#: Largest departure of a time from the uniform grid, as a fraction of the time step.
TIME_TOLERANCE = 0.01

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][+-]?\d+)?\Z")
_SEPARATOR = re.compile(r"[\s,]+")
#: An integer with a leading zero ("005"): what "0,005" leaves after splitting at the comma.
_DECIMAL_COMMA = re.compile(r"[+-]?0\d+\Z")
_NOT_FINITE = {"nan", "+nan", "-nan", "inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"}


class RecordError(ValueError):
    """A record file that cannot be used: ``line`` (1-based, or None) and ``message``."""

    def __init__(self, message: str, line: int | None = None):
        self.message = message
        self.line = line
        super().__init__(f"line {line}: {message}" if line else message)


@dataclass(frozen=True)
class Record:
    """Samples of a ground-acceleration record as read from a file.

    ``values``: the accelerations in the file's units; ``time_step`` (s) from the file (a time
    column or the AT2 header) or None; ``units`` the unit the file states (pint-parsable, e.g.
    "g0") or None; ``header`` the comment or header lines; ``start_time`` the first time of a
    time column (else 0); ``first_line``/``last_line`` the lines of the first and last sample.
    """

    values: np.ndarray
    time_step: float | None
    units: str | None
    header: tuple[str, ...]
    format: str
    start_time: float = 0.0
    first_line: int = 0
    last_line: int = 0

    @property
    def npts(self) -> int:
        """Number of samples."""
        return int(self.values.size)


def format_for(path: str | Path) -> str:
    """Default format from the file name: ``.at2`` (any case) is peer-at2, anything else columns."""
    return "peer-at2" if Path(path).suffix.lower() == ".at2" else "columns"


def resolve_path(base: str | Path, name: str | Path) -> Path:
    """``name`` relative to the folder ``base`` (the case file's folder), refused when it
    resolves (symbolic links followed) outside that folder tree."""
    root = Path(base).resolve()
    path = (root / name).resolve()
    if not path.is_relative_to(root):
        raise RecordError(f"the record file must be inside the case file's folder {root}")  # the caller names it
    return path


def read_record(
    path: str | Path,
    format: str | None = None,
    *,
    column: int = 1,
    time_column: int | None = None,
    skip_rows: int = 0,
) -> Record:
    """Read a record file (format from :func:`format_for` unless given); see the module notes."""
    fmt = format or format_for(path)
    if fmt not in FORMATS:
        raise RecordError(f"unknown record format {fmt!r}; expected one of {', '.join(FORMATS)}")
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise RecordError(f"cannot read {path}: {exc.strerror or exc}") from None
    if fmt == "peer-at2":
        return parse_peer_at2(text)
    return parse_columns(text, column=column, time_column=time_column, skip_rows=skip_rows)


def _number(token: str, line: int, what: str, hint: str = "") -> float:
    if _NUMBER.match(token):
        if _DECIMAL_COMMA.match(token):
            raise RecordError(
                f"{what}: {token!r} looks like the decimals of a decimal comma; use a decimal point", line
            )
        return float(token.replace("d", "e").replace("D", "e"))
    if token.lower() in _NOT_FINITE:
        raise RecordError(f"{what}: {token!r} is not a finite number", line)
    raise RecordError(f"{what}: {token!r} is not a number{hint}", line)


def _check_index(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise RecordError(f"{name} must be a whole number >= 1 (1-based), got {value!r}")
    return value


def parse_columns(text: str, *, column: int = 1, time_column: int | None = None, skip_rows: int = 0) -> Record:
    """A ``columns`` record from the text of a file (see the module notes)."""
    _check_index(column, "column")
    if time_column is not None:
        _check_index(time_column, "time_column")
        if time_column == column:
            raise RecordError(f"time_column and column are both {column}")
    if isinstance(skip_rows, bool) or not isinstance(skip_rows, int) or skip_rows < 0:
        raise RecordError(f"skip_rows must be a whole number >= 0, got {skip_rows!r}")
    lines = text.splitlines()
    header = list(lines[:skip_rows])
    values, times, numbers = [], [], []
    for number, raw in enumerate(lines[skip_rows:], start=skip_rows + 1):
        line = raw.strip()
        if not line or line.startswith(COMMENT_MARKS):
            if line:
                header.append(raw)
            continue
        fields = [f for f in _SEPARATOR.split(line) if f]
        wanted = max(column, time_column or 0)
        if len(fields) < wanted:
            raise RecordError(f"has {len(fields)} column(s); column {wanted} was asked for", number)
        # text before the first sample is most likely an unmarked header
        hint = "" if numbers else " (mark header lines with #, % or !, or give skip_rows)"
        row = [_number(field, number, f"column {i}", hint) for i, field in enumerate(fields, start=1)]
        values.append(row[column - 1])
        if time_column is not None:
            times.append(row[time_column - 1])
        numbers.append(number)
    if len(values) < 2:
        raise RecordError(f"the record needs at least 2 samples, found {len(values)}")
    time_step, start = None, 0.0
    if time_column is not None:
        time_step, start = _uniform_step(np.array(times), numbers)
    return Record(
        values=np.array(values),
        time_step=time_step,
        units=None,
        header=tuple(header),
        format="columns",
        start_time=start,
        first_line=numbers[0],
        last_line=numbers[-1],
    )


def _uniform_step(times: np.ndarray, lines: list[int]) -> tuple[float, float]:
    """Δt = (t_last − t_first)/(n − 1), each time within TIME_TOLERANCE·Δt of the grid."""
    steps = np.diff(times)
    if np.any(steps <= 0.0):
        i = int(np.argmax(steps <= 0.0)) + 1
        raise RecordError(f"time {times[i]:g} s does not increase (previous line: {times[i - 1]:g} s)", lines[i])
    dt = float((times[-1] - times[0]) / (times.size - 1))
    off = np.abs(times - (times[0] + dt * np.arange(times.size)))
    if np.any(off > TIME_TOLERANCE * dt):
        i = int(np.argmax(off > TIME_TOLERANCE * dt))
        raise RecordError(
            f"time {times[i]:g} s is off the uniform grid t0 + i·dt (dt = {dt:g} s from the first and last "
            f"times) by {off[i]:.3g} s; the record must be sampled at a constant time step",
            lines[i],
        )
    return dt, float(times[0])


_AT2_NPTS_DT = re.compile(r"NPTS\s*=\s*(\d+)\s*,?\s*DT\s*=\s*([0-9.Ee+-]+)", re.IGNORECASE)
_AT2_OLD = re.compile(r"^\s*(\d+)\s+([0-9.Ee+-]+)\s+NPTS\s*,\s*DT", re.IGNORECASE)
_AT2_UNITS = re.compile(r"UNITS\s+OF\s+(\S+)", re.IGNORECASE)
#: Units named by AT2 headers, as pint units.
AT2_UNITS = {"G": "g0", "CM/S/S": "cm/s^2", "CM/S^2": "cm/s^2", "CM/SEC/SEC": "cm/s^2", "CM/SEC^2": "cm/s^2"}


def parse_peer_at2(text: str) -> Record:
    """A PEER NGA ``.AT2`` record from the text of a file (see the module notes)."""
    lines = text.splitlines()
    if len(lines) < 4:
        raise RecordError("a PEER .AT2 file has 4 header lines before its values", len(lines) or None)
    found = _AT2_NPTS_DT.search(lines[3]) or _AT2_OLD.search(lines[3])
    if not found:
        raise RecordError(f"expected 'NPTS= n, DT= dt SEC' in the 4th header line, found {lines[3].strip()!r}", 4)
    npts = int(found.group(1))
    dt = _number(found.group(2), 4, "DT")
    if not (dt > 0.0 and math.isfinite(dt)) or npts < 2:
        raise RecordError(f"NPTS must be >= 2 and DT > 0, got NPTS = {npts}, DT = {found.group(2)}", 4)
    unit = _AT2_UNITS.search(lines[2])
    units = AT2_UNITS.get(unit.group(1).upper().rstrip(".,")) if unit else None
    values: list[float] = []
    first = last = 0
    for number, raw in enumerate(lines[4:], start=5):
        for token in raw.split():
            if len(values) == npts:
                raise RecordError(f"more values than NPTS = {npts} in the header", number)
            values.append(_number(token, number, "value"))
            first, last = first or number, number
    if len(values) < npts:
        raise RecordError(f"{len(values)} values, but the header gives NPTS = {npts}", last or len(lines))
    return Record(
        values=np.array(values),
        time_step=dt,
        units=units,
        header=tuple(lines[:4]),
        format="peer-at2",
        first_line=first,
        last_line=last,
    )
