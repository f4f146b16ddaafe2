"""Reading ground-acceleration records (actions_cli.records): columns files and PEER .AT2.

The expected numbers are written into the test texts (or are those of the shipped synthetic
record, read independently with numpy.loadtxt).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from actions_cli import records
from actions_cli.records import RecordError

DATA = Path(__file__).parent / "data"
G = 9.80665


def error(func, *args, **kwargs) -> RecordError:
    with pytest.raises(RecordError) as caught:
        func(*args, **kwargs)
    return caught.value


# ---------------------------------------------------------------------------------------
# PEER NGA .AT2
# ---------------------------------------------------------------------------------------


def test_at2_file_matches_the_two_column_file():
    rec = records.read_record(DATA / "synthetic_record.AT2")
    _, a = np.loadtxt(DATA / "synthetic_record.txt").T
    assert rec.format == "peer-at2"
    assert rec.npts == 2001 and rec.time_step == 0.01
    assert rec.units == "g0"
    assert rec.header[2] == "ACCELERATION TIME SERIES IN UNITS OF G"
    assert (rec.first_line, rec.last_line) == (5, 5 + 2001 // 5)
    # 7 significant digits in the AT2 file
    np.testing.assert_allclose(rec.values * G, a, rtol=1e-6, atol=1e-7 * np.max(np.abs(a)))


AT2 = """\
PEER NGA STRONG MOTION DATABASE RECORD
TEST EVENT, STATION, 090
ACCELERATION TIME SERIES IN UNITS OF G
NPTS=    7, DT=   .0050 SEC
  .1000000E-01 -.2000000E-01  .3000000E-01 -.4000000E-01  .5000000E-01
  .6000000E-01 -.7000000D-01
"""


def test_at2_text():
    rec = records.parse_peer_at2(AT2)
    np.testing.assert_array_equal(rec.values, [0.01, -0.02, 0.03, -0.04, 0.05, 0.06, -0.07])
    assert rec.time_step == 0.005 and rec.units == "g0"
    assert (rec.first_line, rec.last_line) == (5, 6)


def test_at2_old_header_and_cm_units():
    text = AT2.replace("IN UNITS OF G", "IN UNITS OF CM/S/S").replace(
        "NPTS=    7, DT=   .0050 SEC", "    7   .0050    NPTS, DT"
    )
    rec = records.parse_peer_at2(text)
    assert rec.time_step == 0.005 and rec.units == "cm/s^2" and rec.npts == 7


def test_at2_unknown_units_are_left_to_the_case():
    rec = records.parse_peer_at2(AT2.replace("IN UNITS OF G", "IN UNITS OF FURLONGS"))
    assert rec.units is None


def test_at2_bad_header():
    err = error(records.parse_peer_at2, AT2.replace("NPTS=    7, DT=   .0050 SEC", "SEVEN POINTS"))
    assert err.line == 4 and "NPTS" in err.message
    assert error(records.parse_peer_at2, "PEER\nONLY TWO LINES\n").line == 2


def test_at2_count_must_match_npts():
    err = error(records.parse_peer_at2, AT2.replace("NPTS=    7", "NPTS=    9"))
    assert err.line == 6 and "7 values" in err.message and "NPTS = 9" in err.message
    err = error(records.parse_peer_at2, AT2.replace("NPTS=    7", "NPTS=    5"))
    assert err.line == 6 and "more values than NPTS = 5" in err.message


def test_at2_nan_and_text_refused_with_the_line():
    err = error(records.parse_peer_at2, AT2.replace("-.7000000D-01", "NaN"))
    assert err.line == 6 and "'NaN' is not a finite number" in err.message
    err = error(records.parse_peer_at2, AT2.replace("-.4000000E-01", "-.4000O00E-01"))
    assert err.line == 5 and "is not a number" in err.message
    assert str(err).startswith("line 5: ")


# ---------------------------------------------------------------------------------------
# columns
# ---------------------------------------------------------------------------------------


def test_two_column_csv_with_comments():
    text = "# station X\n% exported\n! units cm/s^2\n\ntime,acc\n0.000,0.5\n0.005,-1.5e-1\n0.010, 2\n0.015 ,1E-2\n"
    # 'time,acc' is a header without a comment mark: refused, with a hint, unless skipped
    err = error(records.parse_columns, text, column=2, time_column=1)
    assert err.line == 5 and "column 1: 'time' is not a number" in err.message and "skip_rows" in err.message
    text = text.replace("time,acc\n", "")
    rec = records.parse_columns(text, column=2, time_column=1)
    np.testing.assert_array_equal(rec.values, [0.5, -0.15, 2.0, 0.01])
    assert rec.time_step == pytest.approx(0.005, rel=1e-12)
    assert rec.start_time == 0.0
    assert rec.header == ("# station X", "% exported", "! units cm/s^2")
    assert (rec.first_line, rec.last_line) == (5, 8)
    assert rec.units is None


def test_skip_rows():
    text = "time acc\n(s) (g)\n0 1\n0.01 2\n0.02 3\n"
    rec = records.parse_columns(text, column=2, time_column=1, skip_rows=2)
    np.testing.assert_array_equal(rec.values, [1.0, 2.0, 3.0])
    assert rec.header == ("time acc", "(s) (g)")
    assert rec.first_line == 3


def test_one_column_without_times():
    rec = records.parse_columns("# one column, dt from the case\n0.1\n0.2\n-0.3\n")
    np.testing.assert_array_equal(rec.values, [0.1, 0.2, -0.3])
    assert rec.time_step is None


def test_multi_column_picks_the_column():
    rec = records.parse_columns("1 2 3\n4 5 6\n", column=3)
    np.testing.assert_array_equal(rec.values, [3.0, 6.0])


def test_time_column_may_start_late_and_carry_rounding():
    # dt = 1/300 s printed with 7 decimals: off the grid by up to 5e-8 s, 1.5e-5 of a step
    text = "".join(f"{2.0 + i / 300:.7f} {i}\n" for i in range(5))
    rec = records.parse_columns(text, column=2, time_column=1)
    assert rec.start_time == 2.0
    assert rec.time_step == pytest.approx(1 / 300, rel=1e-5)


def test_non_uniform_time_column_refused_with_the_line():
    text = "0.00 1\n0.01 2\n0.02 3\n0.035 4\n0.04 5\n0.05 6\n"
    err = error(records.parse_columns, text, column=2, time_column=1)
    assert err.line == 4 and "uniform grid" in err.message and "0.035" in err.message


def test_decreasing_time_refused_with_the_line():
    err = error(records.parse_columns, "0 1\n0.02 2\n0.01 3\n0.03 4\n", column=2, time_column=1)
    assert err.line == 3 and "does not increase" in err.message


@pytest.mark.parametrize("bad", ["nan", "NaN", "inf", "-Infinity"])
def test_nan_refused_with_the_line(bad):
    err = error(records.parse_columns, f"# header\n0.1\n0.2\n{bad}\n0.3\n")
    assert err.line == 4 and "is not a finite number" in err.message


@pytest.mark.parametrize("bad", ["abc", "1,5;2", "0.1#", "1_000", "0x10"])
def test_text_refused_with_the_line(bad):
    err = error(records.parse_columns, f"0.1\n{bad}\n0.3\n")
    assert err.line == 2 and "is not a number" in err.message


def test_decimal_comma_refused():
    err = error(records.parse_columns, "0.1 0.2\n0,005 0,13\n", column=2, time_column=1)
    assert err.line == 2 and "column 1: '0,005' is not a number" in err.message and "decimal comma" in err.message
    err = error(records.parse_columns, "0.0,0.2\n0,005\n", column=2, time_column=1)
    assert err.line == 2 and "column 2: '005' looks like the decimals of a decimal comma" in err.message


def test_a_decimal_comma_export_is_never_read_as_two_columns():
    # a European export of one column, 12.5, -30.25, 41.0, -7.75, written with decimal commas
    text = "# acc (g)\n12,5\n-30,25\n41,0\n-7,75\n"
    err = error(records.parse_columns, text)  # two columns: 'column' must be given
    assert err.line == 2 and "has 2 columns (separated by commas): give 'column'" in err.message
    for column in (1, 2):
        err = error(records.parse_columns, text, column=column)
        assert err.line == 2 and "two whole numbers separated by a comma" in err.message
    # two genuine columns of whole numbers written with a point are read
    rec = records.parse_columns("0.0,5\n1.0,-3\n", column=2, time_column=1)
    np.testing.assert_array_equal(rec.values, [5.0, -3.0])
    assert rec.separator == "commas" and rec.column == 2


@pytest.mark.parametrize(
    ("text", "field"),
    [("0.00 12.5\n0.01 -30,25\n", "2: '-30,25'"), ("0.00,12.5\n0.01 -30,25\n", "1: '0.01 -30'")],
)
def test_mixed_separators_are_refused(text, field):
    # the separator is the first data line's, for every line of the file
    err = error(records.parse_columns, text, column=2, time_column=1)
    assert err.line == 2 and f"column {field} is not a number" in err.message


def test_column_is_needed_only_when_the_file_has_several():
    assert records.parse_columns("0.1\n0.2\n").column == 1
    err = error(records.parse_columns, "# h\n0 0.1\n0.01 0.2\n")
    assert err.line == 2 and "has 2 columns (separated by whitespace): give 'column'" in err.message


def test_missing_column_refused_with_the_line():
    err = error(records.parse_columns, "1 2\n3 4\n", column=3)
    assert err.line == 1 and "has 2 column(s) (separated by whitespace); column 3 was asked for" in err.message


@pytest.mark.parametrize("bad", ["5", "5 6 7", "0.1 2 STATION"])
def test_a_line_with_other_fields_than_the_first_is_refused(bad):
    err = error(records.parse_columns, f"# t a\n1 2\n3 4\n{bad}\n", column=2)
    assert err.line == 4 and "the first data line (line 2) has 2: every line must have the same columns" in err.message


def test_too_few_samples_and_bad_options():
    assert "at least 2 samples" in error(records.parse_columns, "# nothing\n0.1\n").message
    assert error(records.parse_columns, "1\n2\n", column=0).line is None
    assert "both 1" in error(records.parse_columns, "1 2\n3 4\n", column=1, time_column=1).message
    assert "skip_rows" in error(records.parse_columns, "1\n2\n", skip_rows=-1).message


# ---------------------------------------------------------------------------------------
# files and paths
# ---------------------------------------------------------------------------------------


def test_format_from_the_extension(tmp_path):
    assert records.format_for("quake.AT2") == "peer-at2"
    assert records.format_for("quake.at2") == "peer-at2"
    assert records.format_for("quake.csv") == "columns"
    path = tmp_path / "record.csv"
    path.write_text("0,1\n0.01,2\n", encoding="utf-8")
    rec = records.read_record(path, column=2, time_column=1)
    assert rec.time_step == pytest.approx(0.01) and rec.format == "columns"


def test_missing_file_and_unknown_format(tmp_path):
    err = error(records.read_record, tmp_path / "nope.txt")
    assert err.line is None and "cannot read" in err.message
    assert "unknown record format" in error(records.read_record, DATA / "synthetic_record.txt", "wav").message


def test_paths_outside_the_case_folder_are_refused(tmp_path):
    case_dir = tmp_path / "cases"
    (case_dir / "records").mkdir(parents=True)
    inside = case_dir / "records" / "a.txt"
    inside.write_text("1\n2\n", encoding="utf-8")
    (tmp_path / "secret.txt").write_text("1\n2\n", encoding="utf-8")
    assert records.resolve_path(case_dir, "records/a.txt") == inside.resolve()
    assert records.resolve_path(case_dir, "records/../records/a.txt") == inside.resolve()
    for name in ("../secret.txt", str(tmp_path / "secret.txt"), "records/../../secret.txt"):
        err = error(records.resolve_path, case_dir, name)
        assert "inside the case file's folder" in err.message and err.line is None
    if hasattr(os, "symlink"):
        (case_dir / "link.txt").symlink_to(tmp_path / "secret.txt")
        assert "inside" in error(records.resolve_path, case_dir, "link.txt").message


# ---------------------------------------------------------------------------------------
# overflow and the one-pass parse
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("big", ["1e400", "-1E999", "1D999", "1d400"])
def test_a_number_that_overflows_is_refused_with_its_line(big, recwarn):
    # float("1e400") is inf: the parsed values are checked, not the words nan/inf
    err = error(records.parse_columns, f"# acc\n0.1\n{big}\n0.3\n")
    assert err.line == 3 and f"column 1: {big!r} overflows" in err.message
    err = error(records.parse_columns, f"0 0.1\n0.01 0.2\n{big} 0.3\n", column=2, time_column=1)
    assert err.line == 3 and f"column 1: {big!r} overflows" in err.message
    at2 = "t\ne\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    3, DT=   .0100 SEC\n 0.1 0.2\n {big}\n"
    err = error(records.parse_peer_at2, at2.replace("{big}", big))
    assert err.line == 6 and "overflows" in err.message
    err = error(records.parse_peer_at2, at2.replace(".0100", big).replace("{big}", "0.3"))
    assert err.line == 4 and "overflows" in err.message
    assert not recwarn.list  # no numpy warning reaches the terminal


def test_times_whose_differences_overflow_are_refused(recwarn):
    err = error(records.parse_columns, "-1.7e308 1\n0 2\n1.7e308 3\n", column=2, time_column=1)
    assert err.line == 1 and "too large to compute with" in err.message
    assert not recwarn.list


def test_the_one_pass_parse_equals_the_line_by_line_reading():
    # numpy's one-pass parse (_fast_table) and the line-by-line reading (_rows) give the same numbers
    rng = np.random.default_rng(7)
    table = rng.normal(size=(500, 3)) * 10.0 ** rng.integers(-30, 30, size=(500, 3))
    for delimiter, join in ((None, "  "), (",", ", ")):
        body = [join.join(f"{x:.17g}".replace("e", "D") for x in row) for row in table]
        fast = records._fast_table("\n".join(body), delimiter, 3)
        slow, numbers = records._rows(body, 1, delimiter, 3)
        np.testing.assert_array_equal(fast, table)
        np.testing.assert_array_equal(slow, table)
        assert numbers == list(range(1, 501))
    one = [f"{x:.17g}" for x in table[:, 0]]
    np.testing.assert_array_equal(records._fast_table("\n".join(one), None, 1)[:, 0], table[:, 0])


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r", "\u2028"])
def test_line_numbers_whatever_the_line_breaks(newline):
    text = newline.join(["# h", "", "0.1", "0.2", "abc", "0.3", ""])
    err = error(records.parse_columns, text)
    assert err.line == 5 and "'abc' is not a number" in err.message
    rec = records.parse_columns(newline.join(["# h", "", "0.1", "0.2", "# c", "0.3", "", ""]))
    assert (rec.first_line, rec.last_line, rec.header) == (3, 6, ("# h", "# c"))
    np.testing.assert_array_equal(rec.values, [0.1, 0.2, 0.3])
