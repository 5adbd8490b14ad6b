"""Loading and validating the bench-test CSV files.

Two schemas, described in ``data/datapackage.json``:

* spring test: ``force_N`` (N, >= 0), ``displacement_m`` (m, >= 0);
* damper test: ``stroke`` (``rebound`` or ``compression``), ``velocity_m_per_s``
  (m/s) and ``force_N`` (N). Compression is negative: a compression row has
  velocity < 0 and force <= 0, a rebound row velocity > 0 and force >= 0.

Files are comma-separated UTF-8 with a header row and ``.`` as the decimal
separator. A byte-order mark, CRLF line ends, blanks around cells and trailing
blank lines are accepted; extra columns are kept but not checked. Anything else
raises :class:`DataError`, naming the file and, where there is one, the row
and column of the bad value. Rows are counted as a spreadsheet does: the
header is row 1, the first data row is row 2.
"""

import csv
import difflib
import pathlib
import re

import numpy as np
import pandas as pd

__all__ = ["MIN_ROWS", "STROKES", "DataError", "load_damper_test", "load_spring_test"]

#: The fewest data rows (per stroke, for the damper) that a line fit with a
#: standard error needs: two parameters and at least one residual degree of freedom.
MIN_ROWS = 3

#: The allowed values of the ``stroke`` column.
STROKES = ("rebound", "compression")

_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")
_DECIMAL_COMMA = re.compile(r"[+-]?\d+,\d+")
_NOT_FINITE = re.compile(r"[+-]?(nan|inf|infinity)", re.IGNORECASE)


# The sign convention (compression negative): what each stroke allows in each column, and why.
_SIGN_RULES = {
    ("rebound", "velocity_m_per_s"): (
        lambda v: v > 0,
        "rebound (extension) velocities are positive, compression negative",
    ),
    ("compression", "velocity_m_per_s"): (
        lambda v: v < 0,
        "compression velocities are negative, rebound (extension) positive",
    ),
    ("rebound", "force_N"): (lambda f: f >= 0, "rebound forces are positive, compression forces negative"),
    ("compression", "force_N"): (lambda f: f <= 0, "compression forces are negative, rebound forces positive"),
}


class DataError(ValueError):
    """A bench-data file is missing, malformed or physically inconsistent."""


def _read_rows(path):
    """Return (header, rows) of a CSV file, each row a (row number, cells) pair."""
    path = pathlib.Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise DataError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise DataError(f"{path}: is a directory, not a CSV file") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise DataError(f"{path}: not UTF-8 text (byte {err.start}: {raw[err.start : err.start + 1]!r})") from None
    lines = text.splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        raise DataError(f"{path}: file is empty")
    parsed = list(csv.reader(lines))
    header = [name.strip() for name in parsed[0]]
    if ";" in lines[0] and "," not in lines[0]:
        raise DataError(
            f"{path}, row 1: the header {lines[0]!r} is separated by ';'; the files are comma-separated, "
            "with '.' as the decimal separator"
        )
    rows = []
    for number, cells in enumerate(parsed[1:], start=2):
        if not any(cell.strip() for cell in cells):
            raise DataError(f"{path}, row {number}: blank row inside the data")
        if len(cells) != len(header):
            hint = (
                " (a decimal comma splits a number into two cells: write '.' for decimals)"
                if len(cells) > len(header)
                else ""
            )
            raise DataError(f"{path}, row {number}: {len(cells)} cells, but the header has {len(header)}{hint}")
        rows.append((number, [cell.strip() for cell in cells]))
    if not rows:
        raise DataError(f"{path}: has a header but no data rows")
    return header, rows


def _require_columns(path, header, required):
    duplicated = sorted({name for name in header if header.count(name) > 1})
    if duplicated:
        raise DataError(f"{path}, row 1: column {duplicated[0]!r} appears more than once")
    for name in required:
        if name not in header:
            close = difflib.get_close_matches(name, header, n=1, cutoff=0.6)
            hint = f"; is {close[0]!r} meant to be {name!r}?" if close else ""
            found = ", ".join(repr(h) for h in header)
            raise DataError(f"{path}, row 1: missing column {name!r} (found {found}){hint}")


def _number(path, row, column, cell):
    if _NUMBER.fullmatch(cell):
        return float(cell)
    where = f"{path}, row {row}, column {column}"
    if cell == "":
        raise DataError(f"{where}: empty cell, a number is required")
    if _DECIMAL_COMMA.fullmatch(cell):
        raise DataError(f"{where}: {cell!r} uses a decimal comma; write {cell.replace(',', '.')!r}")
    if _NOT_FINITE.fullmatch(cell):
        raise DataError(f"{where}: {cell!r} is not a finite number")
    raise DataError(f"{where}: {cell!r} is not a number")


def _frame(path, header, rows, numeric):
    index = {name: header.index(name) for name in header}
    columns = {}
    for name in header:
        cells = [(number, cells[index[name]]) for number, cells in rows]
        if name in numeric:
            columns[name] = np.array([_number(path, r, name, cell) for r, cell in cells])
        else:
            columns[name] = [cell for _, cell in cells]
    frame = pd.DataFrame(columns)
    frame.index = pd.Index([number for number, _ in rows], name="row")
    return frame


def _too_few(path, n, what=""):
    if n < MIN_ROWS:
        raise DataError(f"{path}: {n} data rows{what}; a line fit with a standard error needs at least {MIN_ROWS}")


def load_spring_test(path):
    """Load a spring load test: applied force against the spring's deflection.

    Parameters
    ----------
    path : str or path-like
        A CSV file with columns ``force_N`` and ``displacement_m``.

    Returns
    -------
    pandas.DataFrame
        The columns of the file (numbers as float), indexed by the row number
        in the file (the header is row 1).

    Raises
    ------
    DataError
        If the file is missing or empty, a column is missing, a cell is not a
        finite number, a value is negative, or there are fewer than
        :data:`MIN_ROWS` rows.

    Examples
    --------
    >>> import pathlib
    >>> df = load_spring_test(pathlib.Path(__file__).parents[1] / "data" / "spring_test.csv")
    >>> list(df.columns), float(df.force_N.max())
    (['force_N', 'displacement_m'], 300.0)
    """
    required = ("force_N", "displacement_m")
    header, rows = _read_rows(path)
    _require_columns(path, header, required)
    frame = _frame(path, header, rows, numeric=required)
    for name, unit in (("force_N", "N"), ("displacement_m", "m")):
        negative = frame.index[frame[name] < 0]
        if len(negative):
            row = negative[0]
            raise DataError(
                f"{path}, row {row}, column {name}: {float(frame.at[row, name])!r} {unit} is negative; the spring is "
                "loaded from 0 and its deflection counted from the unloaded length"
            )
    _too_few(path, len(frame))
    return frame


def load_damper_test(path):
    """Load a damper (shock absorber) test: force against piston velocity, per stroke.

    Parameters
    ----------
    path : str or path-like
        A CSV file with columns ``stroke`` (``rebound`` or ``compression``),
        ``velocity_m_per_s`` and ``force_N``. Compression is negative.

    Returns
    -------
    pandas.DataFrame
        The columns of the file (numbers as float), indexed by the row number
        in the file (the header is row 1).

    Raises
    ------
    DataError
        If the file is missing or empty, a column is missing, a cell is not a
        finite number, a stroke label is unknown, the sign of a velocity or
        force contradicts its stroke, or a stroke has fewer than
        :data:`MIN_ROWS` rows.

    Examples
    --------
    >>> import pathlib
    >>> df = load_damper_test(pathlib.Path(__file__).parents[1] / "data" / "damper_test.csv")
    >>> sorted(df.stroke.unique())
    ['compression', 'rebound']
    """
    required = ("stroke", "velocity_m_per_s", "force_N")
    header, rows = _read_rows(path)
    _require_columns(path, header, required)
    frame = _frame(path, header, rows, numeric=("velocity_m_per_s", "force_N"))
    for row, stroke in frame.stroke.items():
        if stroke not in STROKES:
            close = difflib.get_close_matches(stroke.lower(), STROKES, n=1, cutoff=0.5)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise DataError(
                f"{path}, row {row}, column stroke: {stroke!r} is not a stroke (use 'rebound' or 'compression'){hint}"
            )
        for column, unit in (("velocity_m_per_s", "m/s"), ("force_N", "N")):
            value = float(frame.at[row, column])
            allowed, rule = _SIGN_RULES[stroke, column]
            if not allowed(value):
                raise DataError(f"{path}, row {row}, column {column}: {value!r} {unit} on a {stroke} row; {rule}")
    for stroke in STROKES:
        _too_few(path, int((frame.stroke == stroke).sum()), f" on the {stroke} stroke")
    return frame
