"""Ground-acceleration records read from text files: ``columns`` and PEER NGA ``.AT2``.

The reader returns the numbers as written in the file (no units attached, no scale applied):
the command that uses a record converts them with the case's ``units`` and ``scale``. Every
problem is a :class:`RecordError` carrying the 1-based line number (None for the file as a
whole) and a message, which the command layer turns into a ``FILE:LINE: key: message`` line.

Formats:

* ``columns`` — one sample per line, the decimal mark a point. The separator is the first
  data line's, for the whole file: commas if it has one (spaces around them allowed), else
  whitespace; every data line has as many fields as the first, each a finite number (a
  value that overflows, 1e400, is refused with its line). A file that has more than one
  column needs ``column`` (1-based: a decimal-comma export, 12,5, reads as two columns),
  and a comma-separated file whose every line is two whole numbers (12,5) is refused as
  decimal commas. Blank lines and lines whose first non-blank character is ``#``, ``%`` or
  ``!`` are comments; ``skip_rows`` skips that many lines at the top first (a header).
  An optional ``time_column`` gives the times,
  which must be uniform: with Δt = (t_last − t_first)/(n − 1), every t_i lies within 1 % of Δt
  of t_first + i·Δt. Without a time column the time step comes from the case.
* ``peer-at2`` — the PEER NGA strong-motion database layout: four header lines (title, event
  and station, "ACCELERATION TIME SERIES IN UNITS OF G", "NPTS= n, DT= Δt SEC"; the older
  "n Δt NPTS, DT" form of the fourth line is accepted too), then the NPTS values, several per
  line. The unit named in line 3 is reported ("g0" for G).

The numbers are parsed by numpy in one pass; only a file that pass refuses is read again
line by line, to name its first bad line.
"""

from __future__ import annotations

import hashlib
import io
import math
import re
import warnings
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

FORMATS = ("columns", "peer-at2")
COMMENT_MARKS = ("#", "%", "!")
#: Largest departure of a time from the uniform grid, as a fraction of the time step.
TIME_TOLERANCE = 0.01

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][+-]?\d+)?\Z")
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
    column: int = 1
    separator: str = "whitespace"
    sha256: str = ""
    size: int = 0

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
    column: int | None = None,
    time_column: int | None = None,
    skip_rows: int = 0,
) -> Record:
    """Read a record file (format from :func:`format_for` unless given); see the module notes.
    The Record carries the SHA-256 and size of the bytes read (the input hash of the sheet)."""
    fmt = format or format_for(path)
    if fmt not in FORMATS:
        raise RecordError(f"unknown record format {fmt!r}; expected one of {', '.join(FORMATS)}")
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise RecordError(f"cannot read {path}: {exc.strerror or exc}") from None
    text = data.decode("utf-8", errors="replace")
    if fmt == "peer-at2":
        rec = parse_peer_at2(text)
    else:
        rec = parse_columns(text, column=column, time_column=time_column, skip_rows=skip_rows)
    return replace(rec, sha256=hashlib.sha256(data).hexdigest(), size=len(data))


def _number(token: str, line: int, what: str, hint: str = "", comma: bool = False) -> float:
    """``token`` as a finite float (``comma``: the file is separated by commas, where an integer
    with a leading zero is what a decimal comma leaves), else RecordError at ``line``."""
    if _NUMBER.match(token):
        if comma and _DECIMAL_COMMA.match(token):
            raise RecordError(
                f"{what}: {token!r} looks like the decimals of a decimal comma; use a decimal point", line
            )
        value = float(token.replace("d", "e").replace("D", "e"))
        if not math.isfinite(value):  # 1e400, 1D999: beyond the largest double (about 1.8e308)
            raise RecordError(f"{what}: {token!r} overflows (beyond ±1.8e308): not a finite number", line)
        return value
    if token.lower() in _NOT_FINITE:
        raise RecordError(f"{what}: {token!r} is not a finite number", line)
    raise RecordError(f"{what}: {token!r} is not a number{hint}", line)


def _check_index(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise RecordError(f"{name} must be a whole number >= 1 (1-based), got {value!r}")
    return value


def _is_data(line: str) -> bool:
    """A line with samples: not blank and not a comment."""
    line = line.strip()
    return bool(line) and not line.startswith(COMMENT_MARKS)


def _fields(line: str, delimiter: str | None) -> list[str]:
    line = line.strip()
    return line.split() if delimiter is None else [f.strip() for f in line.split(delimiter)]


_SEPARATORS = {None: "whitespace", ",": "commas"}


def parse_columns(
    text: str, *, column: int | None = None, time_column: int | None = None, skip_rows: int = 0
) -> Record:
    """A ``columns`` record from the text of a file (see the module notes).

    The separator (commas if the first data line has one, else whitespace) and the number of
    fields are those of the first data line, for every line. ``column`` may be left out only
    when the file has one column. The numbers are parsed by numpy in one pass; a file it
    cannot read, or whose values are not all finite, is read again line by line to report the
    first bad line (:func:`_rows`).
    """
    if column is not None:
        _check_index(column, "column")
    if time_column is not None:
        _check_index(time_column, "time_column")
        if time_column == column:
            raise RecordError(f"time_column and column are both {column}")
    if isinstance(skip_rows, bool) or not isinstance(skip_rows, int) or skip_rows < 0:
        raise RecordError(f"skip_rows must be a whole number >= 0, got {skip_rows!r}")
    text = _one_line_break(text)
    header, pos, first = _header(text, skip_rows)  # first: the line number of the first data line
    end = text.find("\n", pos)
    first_text = text[pos:] if end < 0 else text[pos:end]
    delimiter = "," if "," in first_text else None
    width = len(_fields(first_text, delimiter))
    column = _resolve_column(column, time_column, width, delimiter, first)
    data, body = text[pos:], None
    if any(mark in data for mark in COMMENT_MARKS):
        body = data.split("\n")
        header += [x for x in body if x.strip().startswith(COMMENT_MARKS)]
        data = "\n".join(x for x in body if _is_data(x))
    table, numbers = _fast_table(data, delimiter, width), None
    if table is None:
        body = body or text[pos:].split("\n")
        table, numbers = _rows(body, first, delimiter, width)
    if table.shape[0] < 2:
        raise RecordError(f"the record needs at least 2 samples, found {table.shape[0]}")
    if delimiter == "," and width == 2 and not _NOT_DECIMAL_COMMAS.search(data):
        raise RecordError(
            f"every line is two whole numbers separated by a comma ({first_text.strip()!r}): decimal commas? "
            "Write numbers with a decimal point (12.5, or 12.0,5 for two columns)",
            first,
        )
    time_step, start = None, 0.0
    if time_column is not None:
        times = table[:, time_column - 1]
        time_step, start = _uniform_step(times, numbers or _data_lines(body or text[pos:].split("\n"), first))
    return Record(
        values=np.ascontiguousarray(table[:, column - 1]),
        time_step=time_step,
        units=None,
        header=tuple(header),
        format="columns",
        start_time=start,
        first_line=first,
        last_line=_last_data_line(text),
        column=column,
        separator=_SEPARATORS[delimiter],
    )


_OTHER_BREAKS = re.compile(r"[\r\v\f\x1c-\x1e\x85\u2028\u2029]")


def _one_line_break(text: str) -> str:
    """The text with every line break (as str.splitlines counts them) written \\n."""
    if not _OTHER_BREAKS.search(text):
        return text
    return "\n".join(text.replace("\r\n", "\n").splitlines())


def _header(text: str, skip_rows: int) -> tuple[list[str], int, int]:
    """The header lines (``skip_rows`` lines, then comments) of a text whose line breaks are
    all \\n; the offset and line number of its first data line."""
    header: list[str] = []
    pos, number = 0, 1
    while True:
        end = text.find("\n", pos)
        line = text[pos:] if end < 0 else text[pos:end]
        if number > skip_rows and _is_data(line):
            return header, pos, number
        if number <= skip_rows or line.strip():
            header.append(line)
        if end < 0:
            raise RecordError("the record needs at least 2 samples, found 0")
        pos, number = end + 1, number + 1


def _last_data_line(text: str) -> int:
    """The line number of the last data line (there is one)."""
    end = len(text)
    while True:
        start = text.rfind("\n", 0, end) + 1
        if _is_data(text[start:end]):
            return text.count("\n", 0, start) + 1
        end = start - 1


def _resolve_column(column: int | None, time_column: int | None, width: int, delimiter: str | None, line: int) -> int:
    """The column of accelerations: as given (it must exist), or 1 for a one-column file."""
    wanted = max(column or 1, time_column or 0)
    if wanted > width:
        raise RecordError(
            f"has {width} column(s) (separated by {_SEPARATORS[delimiter]}); column {wanted} was asked for", line
        )
    if column is None:
        if width > 1:
            raise RecordError(
                f"has {width} columns (separated by {_SEPARATORS[delimiter]}): give 'column' (1-based) for the "
                "accelerations (a decimal comma, 12,5, reads as two columns: use a decimal point)",
                line,
            )
        return 1
    return column


#: A character that neither a number nor the separator has (comment lines set aside).
_UNUSUAL = {None: re.compile(r"[^0-9+\-.eEdD \t\n]"), ",": re.compile(r"[^0-9+\-.eEdD, \t\n]")}
#: An integer with a leading zero in a comma-separated file: what "0,005" leaves after the comma.
_LEADING_ZERO = re.compile(r"(?<![\w.+-])[+-]?0\d+(?![\w.])")
_TWO_FIELDS = re.compile(r"\S[ \t]+\S")
#: A data line that is not two whole numbers joined by a comma ("12,5": a decimal comma).
_NOT_DECIMAL_COMMAS = re.compile(r"^(?![ \t]*(?:[#%!]|$))(?![ \t]*[+-]?\d+[ \t]*,[ \t]*\d+[ \t]*$)", re.M)
_D_TO_E = str.maketrans("dD", "eE")


def _fast_table(data: str, delimiter: str | None, width: int) -> np.ndarray | None:
    """The samples (rows × width) of the data lines ``data`` (no comment lines) parsed by
    numpy in one pass, or None where the text must be read line by line (:func:`_rows`) to
    find its first bad line: a character a number never has, a line of other fields, a value
    that is not finite."""
    if _UNUSUAL[delimiter].search(data) or (delimiter == "," and _LEADING_ZERO.search(data)):
        return None
    data = data.translate(_D_TO_E)
    try:
        if delimiter is None and width == 1:  # the usual large file: one number a line
            if (" " in data or "\t" in data) and _TWO_FIELDS.search(data):
                return None
            table = np.array(data.split(), dtype=float).reshape(-1, 1)
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                table = np.loadtxt(io.StringIO(data), delimiter=delimiter, ndmin=2)
    except ValueError:
        return None
    if table.shape[1] != width or not np.all(np.isfinite(table)):
        return None
    return table


def _rows(body: list[str], start: int, delimiter: str | None, width: int) -> tuple[np.ndarray, list[int]]:
    """The samples read line by line (``body`` begins at line ``start``), and their line
    numbers; raises RecordError at the first line that is not ``width`` finite numbers."""
    rows, numbers = [], []
    separator = _SEPARATORS[delimiter]
    for number, raw in enumerate(body, start=start):
        if not _is_data(raw):
            continue
        fields = _fields(raw, delimiter)
        if len(fields) != width:
            raise RecordError(
                f"has {len(fields)} field(s) separated by {separator}, the first data line (line {start}) has "
                f"{width}: every line must have the same columns",
                number,
            )
        # text before the first sample is most likely an unmarked header
        hint = "" if numbers else " (mark header lines with #, % or !, or give skip_rows)"
        rows.append(
            [
                _number(f, number, f"column {i}", hint + _mixed(f, delimiter), delimiter == ",")
                for i, f in enumerate(fields, 1)
            ]
        )
        numbers.append(number)
    return np.array(rows, dtype=float).reshape(len(rows), width), numbers


def _mixed(field: str, delimiter: str | None) -> str:
    """What to say of a field holding the other separator (a decimal comma, mixed separators)."""
    if delimiter is None and "," in field:
        return (
            " (the file's fields are separated by whitespace, as on its first data line: a decimal comma? use a point)"
        )
    if delimiter == "," and not field:
        return " (an empty field between commas)"
    if delimiter == "," and any(c.isspace() for c in field):
        return " (the file's fields are separated by commas, as on its first data line, not by spaces)"
    return ""


def _data_lines(body: list[str], start: int) -> list[int]:
    """The line numbers of the data lines of ``body`` (which begins at line ``start``)."""
    return [number for number, raw in enumerate(body, start=start) if _is_data(raw)]


def _uniform_step(times: np.ndarray, lines: list[int]) -> tuple[float, float]:
    """Δt = (t_last − t_first)/(n − 1), each time within TIME_TOLERANCE·Δt of the grid
    (``lines``: the line of each time)."""
    with np.errstate(all="ignore"):  # times near ±1.8e308 overflow in the differences: refused below
        steps = np.diff(times)
        dt = float((times[-1] - times[0]) / (times.size - 1))
        off = np.abs(times - (times[0] + dt * np.arange(times.size)))
    if not (np.all(np.isfinite(steps)) and math.isfinite(dt)):
        raise RecordError(f"the times ({times[0]:g} s to {times[-1]:g} s) are too large to compute with", lines[0])
    if np.any(steps <= 0.0):
        i = int(np.argmax(steps <= 0.0)) + 1
        raise RecordError(f"time {times[i]:g} s does not increase (previous line: {times[i - 1]:g} s)", lines[i])
    if np.any(off > TIME_TOLERANCE * dt):
        i = int(np.argmax(off > TIME_TOLERANCE * dt))
        raise RecordError(
            f"time {times[i]:g} s is off the uniform grid t0 + i·dt (dt = {dt:g} s from the first and last "
            f"times) by {off[i]:.3g} s; the record must be sampled at a constant time step",
            lines[i],
        )
    return dt, float(times[0])


_AT2_NPTS_DT = re.compile(r"NPTS\s*=\s*(\d+)\s*,?\s*DT\s*=\s*([0-9.EeDd+-]+)", re.IGNORECASE)
_AT2_OLD = re.compile(r"^\s*(\d+)\s+([0-9.EeDd+-]+)\s+NPTS\s*,\s*DT", re.IGNORECASE)
_AT2_UNITS = re.compile(r"UNITS\s+OF\s+(\S+)", re.IGNORECASE)
#: Units named by AT2 headers, as pint units.
AT2_UNITS = {"G": "g0", "CM/S/S": "cm/s^2", "CM/S^2": "cm/s^2", "CM/SEC/SEC": "cm/s^2", "CM/SEC^2": "cm/s^2"}


def _fast_values(data: str, npts: int) -> np.ndarray | None:
    """The NPTS values of an AT2 file parsed in one pass, or None where they must be read one
    by one to report the first bad one (:func:`_at2_values`)."""
    if _UNUSUAL[None].search(data):
        return None
    try:
        values = np.array(data.translate(_D_TO_E).split(), dtype=float)
    except ValueError:
        return None
    return values if values.size == npts and np.all(np.isfinite(values)) else None


def _at2_values(lines: list[str], npts: int) -> list[float]:
    """The values read one by one: RecordError at the first that is not a finite number, or
    where there are more or fewer than NPTS."""
    values: list[float] = []
    last = 0
    for number, raw in enumerate(lines[4:], start=5):
        for token in raw.split():
            if len(values) == npts:
                raise RecordError(f"more values than NPTS = {npts} in the header", number)
            values.append(_number(token, number, "value"))
            last = number
    if len(values) < npts:
        raise RecordError(f"{len(values)} values, but the header gives NPTS = {npts}", last or len(lines))
    return values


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
    values = _fast_values("\n".join(lines[4:]), npts)
    if values is None:
        values = np.array(_at2_values(lines, npts))
    first = next(i for i in range(4, len(lines)) if lines[i].strip()) + 1
    last = next(i for i in range(len(lines) - 1, 3, -1) if lines[i].strip()) + 1
    return Record(
        values=values,
        time_step=dt,
        units=units,
        header=tuple(lines[:4]),
        format="peer-at2",
        first_line=first,
        last_line=last,
    )
