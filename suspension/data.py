"""Loading and validating the bench-test CSV files.

Two schemas, described in ``data/datapackage.json``:

* spring test: ``force_N`` (N, >= 0), ``displacement_m`` (m, >= 0);
* damper test: ``stroke`` (``rebound`` or ``compression``), ``velocity_m_per_s``
  (m/s) and ``force_N`` (N). Compression is negative: a compression row has
  velocity < 0 and force <= 0, a rebound row velocity > 0 and force >= 0. The
  rebound stroke is required (the paper's c is its slope); the compression
  stroke may be left out.

The file. A path must name a regular file: a directory, a FIFO (a named pipe),
a device (``/dev/null``) or a socket is refused as "not a regular file" before
a byte is read (the file is opened without waiting for a FIFO's writer, and
checked on the descriptor it is read from), and every failure to open or read
it (``PermissionError``, any ``OSError``) is a :class:`DataError` naming the
file and the reason. A file over :data:`MAX_FILE_BYTES` (1 GiB) is refused, by
its size on the descriptor, before a byte is read.

Files are comma-separated UTF-8 with a header row and ``.`` as the decimal
separator. A byte that is not UTF-8 is named by its row and column (with the
row read as Windows-1252, the usual other encoding); a UTF-16 file (Excel's
"Unicode Text", with a byte-order mark, or without one: a NUL as every other
byte of its start) is named as such. A byte-order mark, CRLF
(or CR) line ends, blanks around cells, quoted cells, trailing blank lines and
the empty columns that Excel writes after the last named one
(``force_N,displacement_m,,`` over rows ``0,0,,``: their cells must be empty)
are accepted; extra columns are kept (as text) but not checked, up to
:data:`MAX_COLUMNS` (1000) columns in all. Anything else
raises :class:`DataError`, naming the file and, where there is one, the row
and column of the bad value (the file is named as :mod:`suspension.inputs`
names a path: quoted, with its control characters escaped, and cut in its
middle past 60 characters): a blank row
inside the data, a row whose cell count is not the header's, a cell that is
not a finite number (``nan``, ``inf``, or a number such as ``1e400`` that
overflows), or a decimal comma. A decimal comma shows as a quoted cell
(``"0,049"``), as a row with more cells than the header, or, when an unchecked
column follows the number's, as an integer followed by digits with a leading
zero (``150,0,049`` under ``force_N,displacement_m,note``; see
``_check_split_numbers``). A comma followed by exactly three digits after a
leading group of one to three digits (``"1,000"``, ``"12,500"``) may as well be
a thousands separator: the message then names both readings (``1.000`` or
``1000``), since they differ by a factor of 1000. A header separated by ``;`` or
by tabs is named as such. Too few rows for the book's fits (see
:data:`MIN_ROWS`), or an x column (``displacement_m``; ``velocity_m_per_s`` on a
stroke) with fewer than 3 distinct values, is rejected too. Rows are counted as
a spreadsheet does: the header is row 1, the first data row is row 2. A cell
(or a header) that a message quotes is cut to its first :data:`SHOWN` (60)
characters, with its length. Of several bad cells, the first (in the
order of the columns, then of the rows) is named.

Large files. A plain file (no NUL or ASCII blank, LF or CRLF line ends, every
row of the header's cell count, quotes, if any, around whole cells free of
quotes, commas and line ends: what a logger, Excel, pandas or the csv module
writes) is read by pandas' C parser, which converts the numbers without making a
Python string of each cell, in two halves on two threads past 16 MB: 10^7 rows
in about 2 to 5 s of CPU and under 0.8 GB, with or without a byte-order mark,
quotes, CRLF or Excel's empty columns (``benchmarks/bench_loaders.py``). It is
used only where it gives the result of the exact reader, which reads every other
file, and any plain file in which something is wrong, to name it (see
``_plain_cells``).

Units. A number column is named ``<quantity>_<unit>``; the units accepted are
those of :data:`UNITS`:

* force: ``N``, ``kN``, ``daN``, ``kgf``, ``lbf``;
* displacement: ``m``, ``cm``, ``mm``, ``in``;
* velocity: ``m_per_s``, ``cm_per_s``, ``mm_per_s``, ``in_per_s``, where
  ``/`` may be written for ``_per_`` (``velocity_mm/s``).

Units are case-sensitive (``mm``, not ``MM``). A column in another unit than
the SI one is converted (its values multiplied by the factor of :data:`UNITS`)
and renamed to the SI name, so the loaders always return ``force_N`` and
``displacement_m`` (spring) or ``stroke``, ``velocity_m_per_s`` and
``force_N`` (damper). ``frame.attrs`` records the read:

* ``"path"``: the file, as given;
* ``"sha256"``: the SHA-256 of the bytes read, as hex;
* ``"conversions"``: one ``(original column, SI column, factor)`` tuple per
  column not already named in SI, in the order of the file (empty if none).

Magnitudes. A number that no bench test of a vehicle's spring or damper gives is
refused, naming the file, row, column and value (in the file's unit, and in SI):
a spring test whose largest deflection lies outside :data:`DEFLECTION_LIMITS`
(1 mm to 1 m) or any deflection over 1 m; a stroke whose fastest piston speed
is under 1 mm/s or any speed over 20 m/s (:data:`SPEED_LIMITS`); a force over
:data:`MAX_FORCE` (1 MN) in size. Where a unit slip is the likely cause
(millimetres under a metre header), the message names it.

After a successful load the file and its SHA-256 are passed to
:func:`suspension.inputs.record_file`. :func:`plausibility` flags numbers that
look like a unit mistake (millimetres under a metre header, for instance) and a
file whose rows are copies of one block, end to end (a table pasted twice).
"""

import codecs
import collections
import concurrent.futures
import csv
import dataclasses
import difflib
import functools
import hashlib
import io
import os
import re
import stat
import warnings

import numpy as np
import pandas as pd

from . import inputs

__all__ = [
    "MIN_ROWS",
    "STROKES",
    "UNITS",
    "SPRING_RATE_RANGE",
    "DAMPING_RANGE",
    "SPRING_RATE_LIMITS",
    "DAMPING_LIMITS",
    "MAX_DEFLECTION",
    "MAX_PISTON_SPEED",
    "MAX_FILE_BYTES",
    "MAX_COLUMNS",
    "DEFLECTION_LIMITS",
    "MAX_FORCE",
    "SPEED_LIMITS",
    "SHOWN",
    "DataError",
    "load_damper_test",
    "load_spring_test",
    "plausibility",
]

#: The fewest data rows (per stroke, for the damper) that the book's fits need. The book fits a line with a standard
#: error (two parameters and at least one residual degree of freedom: 3 points) AND tests its residuals for curvature
#: with a quadratic term (:func:`suspension.fit.curvature`: three parameters and at least one residual degree of
#: freedom), which needs 4 points at 3 distinct x (see _MIN_DISTINCT).
MIN_ROWS = 4
# The fewest distinct x values (displacement_m; velocity_m_per_s per stroke) the quadratic term of the curvature test
# needs: with 2, a parabola passes through any means of y at those x, and its coefficient is undetermined.
_MIN_DISTINCT = 3

#: The allowed values of the ``stroke`` column.
STROKES = ("rebound", "compression")

#: The units of each quantity, with the factor that converts a value to SI; the SI unit comes first.
#: The factors are the definitions: kgf with standard gravity (9.80665 m/s^2), lbf as 0.45359237 kg under
#: standard gravity, the inch as 0.0254 m.
UNITS = {
    "force": {"N": 1.0, "kN": 1e3, "daN": 10.0, "kgf": 9.80665, "lbf": 4.4482216152605},
    "displacement": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "in": 0.0254},
    "velocity": {"m_per_s": 1.0, "cm_per_s": 1e-2, "mm_per_s": 1e-3, "in_per_s": 0.0254},
}

# Plausible ranges, beyond which a number most likely carries a unit mistake (see plausibility()).
#: Spring rates of vehicle suspension springs (N/m), from a soft seat spring to a stiff truck spring.
SPRING_RATE_RANGE = (1e3, 1e6)
#: The longest plausible spring deflection (m): no vehicle suspension travels this far.
MAX_DEFLECTION = 0.5
#: The highest plausible piston speed (m/s): dampers are tested up to a few m/s.
MAX_PISTON_SPEED = 10.0
#: Damping coefficients of vehicle dampers (N s/m), from a light scooter damper to a heavy-truck damper: outside it
#: the numbers most likely carry a unit mistake (forces in kN, or speeds in mm/s, under an SI header, for instance).
DAMPING_RANGE = (10.0, 1e5)
# Beyond a factor of 1000 outside those ranges a fit is refused (suspension.fit raises a DataError): no unit slip the
# loaders know (the largest factor of UNITS is 1000: mm for m, kN for N) takes a vehicle's spring or damper that far,
# no motorcycle rides on such a spring or damper, and the chapters' time spans and samples, set by the slowest decay,
# grow without bound. Between a range and its limits a value is possible but unusual, and plausibility() warns.
#: The spring rates a fit may give (N/m).
SPRING_RATE_LIMITS = (SPRING_RATE_RANGE[0] / 1e3, SPRING_RATE_RANGE[1] * 1e3)
#: The damping coefficients a fit may give, on either stroke (N s/m).
DAMPING_LIMITS = (DAMPING_RANGE[0] / 1e3, DAMPING_RANGE[1] * 1e3)

# Hard limits on the numbers of a bench file, beyond which the loaders refuse it (a DataError naming the file, the
# column, the row and the value): no bench test of a vehicle's spring or damper measures such numbers, and the fits
# and the pages would print nonsense (forces of 1e-300 N over deflections of 1e-303 m give k = 1000 N/m, and a table
# of zeros). Between the plausible bounds above and these limits, plausibility() warns.
#: The largest deflection of a spring test must lie in this range (m). Below 1 mm the test measured nothing of a
#: suspension spring, which travels tens of millimetres (and a page, which shows millimetres to two decimals, would
#: say the test reached 0.00 mm); beyond 1 m, twice MAX_DEFLECTION, no bench deflects a vehicle's spring, and the
#: numbers are most likely millimetres under a metre header. Every deflection must be at most the upper limit.
DEFLECTION_LIMITS = (1e-3, 1.0)
#: The largest piston speed of each stroke of a damper test must lie in this range (m/s), and every speed must be at
#: most the upper limit. Below 1 mm/s a stroke measured no damping (damper dynos test from some 10 mm/s); beyond
#: 20 m/s, twice MAX_PISTON_SPEED, no damper dyno drives a piston, and the numbers are most likely mm/s under an m/s
#: header.
SPEED_LIMITS = (1e-3, 20.0)
#: The largest force (N, in magnitude) of either test: the stiffest plausible damper (DAMPING_RANGE, 1e5 N s/m) at
#: the fastest plausible piston speed (MAX_PISTON_SPEED, 10 m/s), twice the stiffest plausible spring
#: (SPRING_RATE_RANGE, 1e6 N/m) at the longest plausible deflection (MAX_DEFLECTION, 0.5 m): 1 MN, some 100 tonnes.
MAX_FORCE = DAMPING_RANGE[1] * MAX_PISTON_SPEED

#: The largest bench file the loaders read (bytes), 1 GiB: checked with ``fstat`` before a byte is read, so that a
#: file of many gigabytes is a DataError, not a MemoryError. The loaders read 10^7 rows (about 0.3 GB) in under
#: 1 GB of memory (tests/test_large_files.py); a bench test has some hundreds of rows, a logger's some millions.
MAX_FILE_BYTES = 1 << 30

#: The most columns (cells of the header, Excel's empty ones included) of a bench file the loaders read: a file
#: with more is refused, naming the count and the limit, before its rows are parsed. A bench test has two or three
#: columns, a logger's some dozens; each column costs pandas about half a millisecond in each step of the read, so
#: that 1000 columns load in well under a second, where the review's 20,000 took 13 s.
MAX_COLUMNS = 1000

_NUMBER = re.compile(r"[+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?")  # ASCII digits only
_DECIMAL_COMMA = re.compile(r"[+-]?\d+,\d+")
# A decimal comma that may as well be a thousands separator: a leading group of 1 to 3 digits (no leading zero, as
# thousands are written) and exactly three digits after the comma ('1,000', '12,500'). The two readings differ by a
# factor of 1000, so the message names both and chooses neither. ('0,049' or '1234,567' is not written with a
# thousands separator: it is a decimal comma.)
_THOUSANDS = re.compile(r"[+-]?[1-9][0-9]{0,2},[0-9]{3}")
_NOT_FINITE = re.compile(r"[+-]?(nan|inf|infinity)", re.IGNORECASE)
# A character that no number of _NUMBER has. A cell free of them that float() parses matches _NUMBER: float()
# accepts more (blanks, '_' between digits, 'inf', 'nan', non-ASCII digits), but only with other characters.
_NOT_A_NUMBER_CHAR = re.compile(r"[^0-9eE.+-]")

#: The most characters of a cell (or a header) that a message quotes, the cut of a setting's value
#: (:data:`suspension.inputs.SHOWN`): a cell may be megabytes long, and the message is read on one line of a build log.
SHOWN = inputs.SHOWN
#: A cell quoted for a message, cut as a setting's value is (``inputs._shown``).
_shown = inputs._shown


def _file(path):
    """The bench file ``path`` for a message, as :mod:`suspension.inputs` shows a path: quoted, its control
    characters escaped (a newline or an escape sequence in a name cannot forge or colour a line of the build's
    output), and a long path cut in its middle."""
    return inputs._shown_path(path)


def _bare(text):
    """``text`` (a header's name) for a message, unquoted, cut as :func:`_shown` cuts it; a character that is not
    printable (a control character, a line end) is escaped as :func:`repr` escapes it."""
    text = str(text)
    cut = text[:SHOWN]
    if not cut.isprintable():
        cut = "".join(c if c.isprintable() else repr(c)[1:-1] for c in cut)
    return cut if len(text) <= SHOWN else f"{cut}... ({len(text)} characters)"


# Bytes that a blank row may start with: ASCII blanks and the separator (a row of blanks and commas is blank);
# a row may also start with a non-ASCII blank, whose first byte is 0x80 or above.
_BLANK_START = b" \t\x0b\x0c\x1c\x1d\x1e\x1f,"
# The ASCII blanks that str.strip() removes from a cell; an ASCII file without them needs no stripping.
_ASCII_BLANKS = " \t\x0b\x0c\x1c\x1d\x1e\x1f"
# A cell added to each row of a file with quotes, to count its cells (see _cells_by_quoted_scan).
_SENTINEL = "\x01end"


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


class DataError(inputs.UnusableInput):  # numpydoc ignore=EX01,PR01
    """A bench-data file is missing, malformed or physically inconsistent."""


# --- reading the cells --------------------------------------------------------------------------


def _count_message(path, row, n, header):
    hint = " (a decimal comma splits a number into two cells: write '.' for decimals)" if n > len(header) else ""
    return f"{_file(path)}, row {row}: {n} cells, but the header has {len(header)}{hint}"


def _stripped(cells, body):
    """The cells without the blanks around them (only a file with blanks, or non-ASCII text, has some)."""
    if body.isascii() and not any(blank in body for blank in _ASCII_BLANKS):
        return cells
    return cells.apply(lambda column: column.str.strip())


def _cells_by_scan(path, header, body):
    """The cells of the data rows of a file without quotes, where every comma separates two cells.

    numpy finds the commas and line ends in the bytes, which gives each row's cell count; pandas then splits
    the rows into cells of text.
    """
    buf = np.frombuffer(body.encode("utf-8"), dtype=np.uint8)
    ends = np.flatnonzero(buf == ord("\n"))
    starts, stops = np.concatenate([[0], ends + 1]), np.concatenate([ends, [len(buf)]])
    commas = np.flatnonzero(buf == ord(","))
    counts = np.searchsorted(commas, stops) - np.searchsorted(commas, starts) + 1
    wrong = np.flatnonzero(counts != len(header))
    last = wrong[0] if len(wrong) else len(counts) - 1  # the rows to check for blanks: up to the first bad count
    # A blank row is empty or starts with a blank or a comma; the few candidates are checked one by one.
    first = buf[np.minimum(starts, len(buf) - 1)]
    maybe_blank = (starts == stops) | np.isin(first, list(_BLANK_START)) | (first >= 0x80)
    for i in np.flatnonzero(maybe_blank[: last + 1]):
        line = buf[starts[i] : stops[i]].tobytes().decode("utf-8")
        if not any(cell.strip() for cell in line.split(",")):
            raise DataError(f"{_file(path)}, row {i + 2}: blank row inside the data")
    if len(wrong):
        raise DataError(_count_message(path, int(wrong[0]) + 2, int(counts[wrong[0]]), header))
    cells = pd.read_csv(
        io.StringIO(body),
        header=None,
        names=range(len(header)),
        dtype=str,
        na_filter=False,
        skip_blank_lines=False,
        quoting=csv.QUOTE_NONE,
        engine="c",
    )
    return _stripped(cells, body)


def _cells_by_quoted_scan(path, header, body):
    """The cells of the data rows of a file with quotes, split by pandas; None if a row's count may be wrong.

    pandas pads a short row with empty cells, so a sentinel cell is first added at the end of each line: when
    every row has the header's count, it lands in the column after the last, and there are as many rows as
    lines (a line end inside quotes merges two lines). Otherwise the csv module is left to find the bad row.
    """
    if _SENTINEL in body:
        return None
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", pd.errors.ParserWarning)  # warns if the first row has too many cells
            cells = pd.read_csv(
                io.StringIO(body.replace("\n", f",{_SENTINEL}\n") + f",{_SENTINEL}"),
                header=None,
                names=range(len(header) + 1),
                index_col=False,
                dtype=str,
                na_filter=False,
                skip_blank_lines=False,
                engine="c",
            )
    except (pd.errors.ParserError, pd.errors.ParserWarning):  # a row with too many cells
        return None
    if len(cells) != body.count("\n") + 1 or not (cells.pop(len(header)) == _SENTINEL).all():
        return None
    cells = _stripped(cells, body)
    blank = np.flatnonzero((cells == "").all(axis=1))
    if len(blank):
        raise DataError(f"{_file(path)}, row {blank[0] + 2}: blank row inside the data")
    return cells


def _cells_by_csv(path, header, body):
    """The cells of the data rows, parsed one row at a time by :mod:`csv` (slow, but exact, for any file)."""
    rows = []
    reader = csv.reader(io.StringIO(body))
    for number, cells in enumerate(reader, start=2):
        if reader.line_num != number - 1:  # the record took more than its line
            raise DataError(
                f"{_file(path)}, row {number}: a quoted cell runs past the end of its row (a line break inside quotes, "
                "or a '\"' left open)"
            )
        if not any(cell.strip() for cell in cells):
            raise DataError(f"{_file(path)}, row {number}: blank row inside the data")
        if len(cells) != len(header):
            raise DataError(_count_message(path, number, len(cells), header))
        rows.append([cell.strip() for cell in cells])
    return pd.DataFrame(rows, dtype=str)


def _kind(mode):
    """What a file that is not a regular file is, in words."""
    kinds = [
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISFIFO, "a FIFO, a named pipe"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ]
    return next((name for test, name in kinds if test(mode)), "not a file of data")


def _reason(err):
    """The reason of an OSError, in words: its strerror, in lower case ('permission denied')."""
    reason = err.strerror or str(err) or type(err).__name__
    return reason[:1].lower() + reason[1:]


def _gib(size):
    """``size`` (bytes) in GiB, to 3 significant digits or as many more as it takes to differ from the limit's
    (``1.000000001`` for one byte over 1 GiB: not ``1``, the limit's own)."""
    for digits in range(3, 18):  # 17 significant digits tell any two doubles apart
        shown = f"{size / 2**30:.{digits}g}"
        if shown != f"{MAX_FILE_BYTES / 2**30:.{digits}g}":
            break
    return shown


def _too_large(path, size, at_least=""):
    """The message of a file over MAX_FILE_BYTES."""
    return (
        f"{_file(path)}: the file is {at_least}{size} bytes ({_gib(size)} GiB), over the limit of "
        f"{MAX_FILE_BYTES} bytes ({MAX_FILE_BYTES / 2**30:g} GiB) that the loaders read; a bench test needs far "
        "fewer rows"
    )


def _read_bytes(path):
    """The bytes of the file ``path``, which must be a regular file; any failure is a DataError naming it.

    The file is opened without blocking (``O_NONBLOCK``: opening a FIFO does not wait for a writer) and checked
    with ``fstat`` on the open descriptor, before a byte is read: a FIFO, a device (``/dev/null``), a socket or
    a directory is refused as "not a regular file", and the file checked is the file read. A file over
    :data:`MAX_FILE_BYTES` is refused before it is read.
    """
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(path, flags)
    except FileNotFoundError:
        raise DataError(f"{_file(path)}: file not found") from None
    except NotADirectoryError:
        raise DataError(f"{_file(path)}: file not found (a folder of its path is a file)") from None
    except IsADirectoryError:  # where a directory cannot be opened (Windows)
        raise DataError(f"{_file(path)}: not a regular file (a directory), not a CSV file") from None
    except PermissionError as err:
        raise DataError(f"{_file(path)}: cannot be read: {_reason(err)} (check the file's permissions)") from None
    except OSError as err:
        raise DataError(f"{_file(path)}: cannot be opened: {_reason(err)}") from None
    except ValueError as err:  # a NUL character in the name
        raise DataError(f"{_file(path)}: not a file name: {err}") from None
    try:
        status = os.fstat(fd)
        if not stat.S_ISREG(status.st_mode):
            raise DataError(f"{_file(path)}: not a regular file ({_kind(status.st_mode)}), not a CSV file")
        if status.st_size > MAX_FILE_BYTES:
            raise DataError(_too_large(path, status.st_size))
        with open(fd, "rb", closefd=False) as file:
            raw = file.read(MAX_FILE_BYTES + 1)  # a file that grew since fstat is not read past the limit
        if len(raw) > MAX_FILE_BYTES:
            raise DataError(_too_large(path, len(raw), "at least "))
        return raw
    except OSError as err:
        raise DataError(f"{_file(path)}: cannot be read: {_reason(err)}") from None
    finally:
        os.close(fd)


def _line_of(raw, offset):
    """The row (1 for the header) of the byte at ``offset``, counting LF, CRLF and CR line ends as the reader does."""
    crlf = raw.count(b"\r\n", 0, offset)
    return raw.count(b"\n", 0, offset) + raw.count(b"\r", 0, offset) - crlf + 1


#: The bytes of a file that is not ASCII decoded at a time to check it (then up to the next line end).
_PIECE = 1 << 24


#: The bytes at the start of a file that are looked at for UTF-16 text without a byte-order mark.
_UTF16_SAMPLE = 4096


def _utf16(raw):
    """What UTF-16 (or UTF-32) text ``raw`` is, in words (``"UTF-16 text (little-endian, with a byte-order mark)"``),
    or None if it is not: a byte-order mark says it, and without one, text of a Latin alphabet and digits in UTF-16
    has a NUL as every other byte (its first ones: the high bytes of the code units). UTF-8 text has a NUL only
    where the text has one."""
    marks = [
        (codecs.BOM_UTF32_LE, "UTF-32 text (little-endian"),  # before UTF-16's: it starts with the same two bytes
        (codecs.BOM_UTF32_BE, "UTF-32 text (big-endian"),
        (codecs.BOM_UTF16_LE, "UTF-16 text (little-endian"),
        (codecs.BOM_UTF16_BE, "UTF-16 text (big-endian"),
    ]
    for mark, name in marks:
        if raw.startswith(mark):
            return f"{name}, with a byte-order mark)"
    sample = raw[: min(len(raw), _UTF16_SAMPLE) // 2 * 2]
    half = len(sample) // 2
    if half < 2:
        return None
    first, second = sample[0::2].count(0), sample[1::2].count(0)  # NULs at even and at odd offsets
    for high, low, order in ((first, second, "big"), (second, first, "little")):
        if 2 * high >= half and 20 * low <= half:  # half or more of one, a twentieth or less of the other
            return f"UTF-16 text ({order}-endian, without a byte-order mark)"
    return None


def _check_utf8(path, raw):
    """Raise a DataError naming the row, the column and the byte if ``raw`` is not UTF-8.

    UTF-16 text (what Excel saves as "Unicode Text") is named as such first: read as UTF-8, its byte-order mark
    is a bad byte, and without one its NULs make the header's names unknown. An ASCII file (the usual bench file)
    is checked in one pass over its bytes; any other file is decoded in pieces of whole lines, which bounds the
    memory a large file needs.
    """
    encoding = _utf16(raw)
    if encoding is not None:
        excel = ", as Excel saves 'Unicode Text'" if raw.startswith(codecs.BOM_UTF16_LE) and "16" in encoding else ""
        raise DataError(
            f"{_file(path)}: the file is {encoding}{excel}, not UTF-8: save it as CSV UTF-8 (in Excel: 'CSV UTF-8')"
        )
    if raw.isascii():
        return
    if (
        raw.startswith(codecs.BOM_UTF8)
        and np.frombuffer(raw, dtype=np.uint8)[len(codecs.BOM_UTF8) :].max(initial=0) < 0x80
    ):
        return  # ASCII after a byte-order mark (Excel's "CSV UTF-8"): one pass, no decoding
    start = 0
    while start < len(raw):
        stop = raw.find(b"\n", start + _PIECE)
        stop = len(raw) if stop < 0 else stop + 1
        try:
            raw[start:stop].decode("utf-8")
        except UnicodeDecodeError as err:
            _not_utf8(path, raw, start + err.start)
        start = stop


def _not_utf8(path, raw, offset):
    """Raise the DataError of a byte that is not UTF-8 at ``offset``: its row, column, and what it may be."""
    row = _line_of(raw, offset)
    line_start = max(raw.rfind(b"\n", 0, offset), raw.rfind(b"\r", 0, offset)) + 1
    before = raw[line_start:offset]
    where = f"{_file(path)}, row {row}"
    if b'"' not in before:  # without quotes, the commas before the byte count the cells before it
        position = before.count(b",")
        header = raw[: min(i for i in (raw.find(b"\n"), raw.find(b"\r"), len(raw)) if i >= 0)]
        names = header.decode("utf-8-sig", errors="replace").split(",") if row > 1 else []
        name = names[position].strip() if position < len(names) and names[position].strip() else None
        where += f", column {_bare(name)}" if name else f", column {position + 1}"
    bad = raw[offset : offset + 1]
    line_end = min(i for i in (raw.find(b"\n", offset), raw.find(b"\r", offset), len(raw)) if i >= 0)
    try:  # the usual other encoding, one byte a character: the row (its first 60) as its author may have written it
        reading = raw[line_start : min(line_end, line_start + 60)].decode("cp1252")
        hint = f"; read as Windows-1252 (Latin-1), the row is {reading!r}"
    except UnicodeDecodeError:  # a byte Windows-1252 leaves undefined (0x81, 0x8d, 0x8f, 0x90, 0x9d)
        hint = ""
    raise DataError(
        f"{where}: not UTF-8 text (the byte {bad!r}, byte {offset} of the file){hint}: save the file as UTF-8 "
        "(in Excel: 'CSV UTF-8')"
    )


def _drop_unnamed_columns(path, header, cells):
    """Drop the columns after the last named one (Excel writes them as ``,,``), which must be empty."""
    named = len(header)
    while named > 1 and header[named - 1] == "":
        named -= 1
    if named == len(header):
        return header, cells
    extra = cells.iloc[:, named:]
    filled = np.flatnonzero((extra != "").to_numpy().any(axis=1))
    if len(filled):
        i = int(filled[0])
        j = int(np.argmax((extra.iloc[i] != "").to_numpy()))
        raise DataError(
            f"{_file(path)}, row {i + 2}, column {named + j + 1}: {_shown(extra.iat[i, j])} lies in a column without "
            f"a name (the header names {named} columns, then {len(header) - named} empty ones); name the column in "
            "row 1 or delete the cell"
        )
    return header[:named], cells.iloc[:, :named]


def _read_cells(path, raw):
    """Return (header, cells) of the bytes of a CSV file; cells is a frame of stripped text indexed by row number.

    The exact reader, for any file (the module notes say what it accepts); :func:`_plain_cells` reads a plain
    file faster, to the same result.
    """
    text = raw.decode("utf-8-sig")  # checked by _check_utf8
    text = text.rstrip()  # trailing blank lines
    if not text:
        raise DataError(f"{_file(path)}: file is empty")
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    first, _, body = text.partition("\n")
    if ";" in first and "," not in first:
        raise DataError(
            f"{_file(path)}, row 1: the header {_shown(first)} is separated by ';'; the files are comma-separated, "
            "with '.' as the decimal separator"
        )
    if "\t" in first and "," not in first:
        raise DataError(
            f"{_file(path)}, row 1: the header {_shown(first)} is separated by tabs; the files are comma-separated, "
            "with '.' as the decimal separator"
        )
    parsed = list(csv.reader([first, ""]))  # a quote left open in the header swallows the next line
    if len(parsed) == 1:
        raise DataError(f"{_file(path)}, row 1: the header {_shown(first)} opens a '\"' that it does not close")
    header = [name.strip() for name in parsed[0]]
    if len(header) > MAX_COLUMNS:
        raise DataError(
            f"{_file(path)}, row 1: the header has {len(header)} columns, more than the {MAX_COLUMNS} that the loaders "
            "read; a bench test has a few: delete the columns the book does not read"
        )
    if not body:
        raise DataError(f"{_file(path)}: has a header but no data rows")
    if '"' not in body:
        cells = _cells_by_scan(path, header, body)
    else:
        cells = _cells_by_quoted_scan(path, header, body)
        if cells is None:
            cells = _cells_by_csv(path, header, body)
    header, cells = _drop_unnamed_columns(path, header, cells)
    cells.index = pd.Index(np.arange(2, len(cells) + 2), name="row")
    return header, cells


# --- the fast reader of plain files -------------------------------------------------------------

# What sends a file to the exact reader: a NUL (which ends a cell in pandas' C parser), an ASCII blank (pandas'
# number parser skips some blanks inside a number, as in '+1e 5', which float() refuses), or a quote that does not
# wrap a whole cell (see _simple_quotes). A file without them, with LF or CRLF line ends, is "plain"; the other
# blanks that str.strip() removes (0x1c to 0x1f, Unicode spaces) are no number's part for pandas either, and are
# stripped from the text cells.
_NOT_PLAIN = (b"\x00", b" ", b"\t", b"\x0b", b"\x0c")
# The bytes that end a file after its last row (trailing blank lines), as str.rstrip() removes them.
_TRAILING = frozenset(b" \t\n\r\x0b\x0c\x1c\x1d\x1e\x1f")
# Numbers whose conversion a parser that is not correctly rounded gets wrong (halfway cases, long mantissas,
# subnormals, the largest double): pandas' must give float()'s value for each, or the fast reader is not used.
_HARD_NUMBERS = (
    "2.2250738585072011e-308",
    "9007199254740993",
    "0.1000000000000000055511151231257827021181583404541015625",
    "0.10000000000000000555111512312578270211815834045410156250000001",
    "4.9e-324",
    "2.4703282292062328e-324",
    "1e23",
    "8.533e+68",
    "1.7976931348623157e308",
    "123456789012345678901234567890e-20",
    "7.038531e-26",
)


@functools.cache
def _pandas_reads_floats_exactly():
    """True if pandas' C parser converts numbers as float() does (correctly rounded), on the hard cases."""
    body = ("\n".join(_HARD_NUMBERS) + "\n").encode()
    values = pd.read_csv(io.BytesIO(body), header=None, names=[0], dtype={0: "float64"}, engine="c")[0]
    return [float(v) for v in values] == [float(s) for s in _HARD_NUMBERS]


#: The bytes of a plain file checked at a time by _cells_in_place (then up to the next line end).
_ROWS_PIECE = 1 << 22
_QUOTE, _COMMA, _CR, _LF = b'"'[0], b","[0], b"\r"[0], b"\n"[0]


def _cells_in_place(raw, start, end, width, quoted):
    """True if every line of ``raw[start:end]`` has ``width`` cells, and every quote wraps a whole cell.

    A quote (if ``quoted``) must be the first or the last byte of its cell, with its pair at the other end:
    ``"force_N","x"`` or ``"rebound",0.2,153`` (what Excel, pandas or the csv module write when they quote),
    not ``"a""b"``, ``"1,5"``, ``a"b`` or a quoted line break. pandas' C parser then splits each row into the cells
    that the csv module finds, no more and no fewer (pandas, told ``index_col=False``, reads a row with one empty
    cell too many, such as ``0,0,``, as if the comma were not there, where the exact reader names the row). The
    bytes are looked at with numpy, in pieces of whole lines: the commas and line ends must follow the pattern of
    ``width - 1`` commas, then a line end; the quotes, taken in pairs, must follow a comma or a line end (or start
    the piece) and precede one (or a CR, which the caller has checked is one of a CRLF), with no comma or line end
    between the two.
    """
    piece = start
    while piece < end:
        stop = raw.find(b"\n", min(piece + _ROWS_PIECE, end), end)
        stop = end if stop < 0 else stop + 1
        buf = np.frombuffer(raw, dtype=np.uint8, count=stop - piece, offset=piece)
        separator = buf == _COMMA
        separator |= buf == _LF
        at = np.flatnonzero(separator)
        if buf[-1] != _LF:  # the last line, without its line end
            at = np.append(at, len(buf))
        if len(at) % width:
            return False
        kinds = buf[np.minimum(at, len(buf) - 1)]
        ends = kinds[width - 1 :: width]
        ends[-1] = _LF  # the line end added above, or the last one
        if not (ends == _LF).all() or np.count_nonzero(kinds == _LF) > len(ends):
            return False
        if quoted:
            quotes = np.flatnonzero(buf == _QUOTE)
            if len(quotes) % 2:
                return False
            opens, closes = quotes[0::2], quotes[1::2]
            before = buf[np.maximum(opens - 1, 0)]  # the piece starts a line: so does a quote first in it
            after = buf[np.minimum(closes + 1, len(buf) - 1)]  # a CR is one of a CRLF (checked before)
            starts_cell = (before == _COMMA) | (before == _LF) | (opens == 0)
            ends_cell = (after == _COMMA) | (after == _LF) | (after == _CR) | (closes == len(buf) - 1)
            if not (starts_cell.all() and ends_cell.all()):
                return False
            # from each quote to the next, whether a separator lies between: none from an opening quote
            if np.logical_or.reduceat(separator, quotes)[0::2].any():
                return False
        del separator
        piece = stop
    return True


def _stripped_labels(found, codes):
    """The labels ``found`` of a text column without their blanks (equal ones merged), and each row's index."""
    merged_codes, merged = pd.factorize(np.array([label.strip() for label in found], dtype=object))
    return np.asarray(merged, dtype=object), merged_codes[codes]


def _text_column(labels, codes):
    """A text column of the frame, as pandas' string type (the type it gives a column of Python strings)."""
    return pd.array(labels, dtype="str").take(np.asarray(codes, dtype=np.intp))  # intp: 3 times faster a take


#: A plain file's data rows of more than twice this many bytes are parsed in two halves, on two threads (pandas'
#: C parser releases the GIL while it parses).
_HALF = 1 << 23
#: The rows pandas parses at a time, each piece copied into the array of its column.
_CHUNK = 1 << 18


def _parse_plain(raw, body, end, rows, kinds, **options):
    """Parse the ``rows`` data rows ``raw[body:end]`` with pandas' C parser: ``{position: array}``, or raise.

    ``kinds`` gives each column's type: ``"float64"``, a ``pandas.CategoricalDtype`` (whose codes are returned,
    -1 for a label outside it) or ``object``. Each piece of rows parsed is copied into an array of the whole
    column, so the parse needs little more memory than its result.
    """
    columns = {}
    for position, kind in kinds.items():
        if isinstance(kind, pd.CategoricalDtype):
            columns[position] = np.empty(rows, dtype=np.int8 if len(kind.categories) < 127 else np.int32)
        else:
            columns[position] = np.empty(rows, dtype=float if kind == "float64" else object)

    def part(start, first, count):
        buffer = io.BytesIO(raw)  # shares the bytes: no copy
        buffer.seek(start)
        row = first
        with pd.read_csv(buffer, nrows=count, chunksize=_CHUNK, dtype=kinds, **options) as reader:
            for piece in reader:  # at most count rows, as nrows says
                for position, column in columns.items():
                    values = piece[position]
                    is_category = isinstance(values.dtype, pd.CategoricalDtype)
                    column[row : row + len(piece)] = values.cat.codes if is_category else values.to_numpy()
                row += len(piece)
        if row != first + count:
            raise ValueError("fewer rows than lines")  # a line pandas skipped

    middle = raw.find(b"\n", body + (end - body) // 2, end) + 1 if end - body > 2 * _HALF else 0
    if middle <= 0:
        part(body, 0, rows)
        return columns
    first = raw.count(b"\n", body, middle)
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        halves = [pool.submit(part, body, 0, first), pool.submit(part, middle, first, rows - first)]
        for half in halves:
            half.result()
    return columns


def _plain_cells(path, raw, quantities, text, labels=None):
    """Read a plain file with pandas' C parser: ``(header, columns, written, texts, rows)``, or None.

    The exact reader (:func:`_read_cells`, then :func:`_checked_columns`) makes a Python string of every cell,
    which for 10^7 rows takes seconds and gigabytes; pandas converts the numbers without them. It is used only where
    it gives the exact reader's result: on a plain file (see _NOT_PLAIN) whose every row has the header's cell
    count and whose quotes wrap whole cells (see _cells_in_place), whose number cells pandas reads as finite
    numbers (and finite in SI), whose text columns of known labels (``labels``, ``{"stroke": STROKES}``) hold only
    those, and where no decimal comma may have split a number.
    Anything else returns None, without a message: the exact reader then reads the file, and names what is wrong.
    """
    if not _pandas_reads_floats_exactly():
        return None
    start = len(codecs.BOM_UTF8) if raw.startswith(codecs.BOM_UTF8) else 0
    end = len(raw)
    while end > start and raw[end - 1] in _TRAILING:
        end -= 1
    newline = raw.find(b"\n", start, end)
    if newline < 0 or any(raw.find(byte, start, end) >= 0 for byte in _NOT_PLAIN):
        return None
    body = newline + 1
    if raw.find(b"\r", start, end) >= 0 and raw.count(b"\r", start, end) != raw.count(b"\r\n", start, end):
        return None  # CR line ends, or a CR inside a row
    first = raw[start:newline].decode("utf-8").removesuffix("\r")
    quoted = raw.find(b'"', start, end) >= 0
    width, rows = first.count(",") + 1, raw.count(b"\n", body, end) + 1
    if width > MAX_COLUMNS or not _cells_in_place(raw, start, end, width, quoted):  # too many: the exact reader says so
        return None
    names = [(name[1:-1] if name.startswith('"') else name).strip() for name in first.split(",")]  # a quoted name whole
    header = list(names)
    while len(header) > 1 and header[-1] == "":
        header.pop()
    try:
        columns = _find_columns(path, header, quantities, text)
    except DataError:
        return None
    numbers = {column.position: column for column in columns.values()}
    floats = set(numbers) | set(range(len(header), width))  # the numbers, and the unnamed columns (all empty)
    known = {name: pd.CategoricalDtype(list(values)) for name, values in (labels or {}).items()}
    kinds = {i: "float64" if i in floats else known.get(header[i], object) for i in range(width)}
    try:
        with warnings.catch_warnings():
            # a first row longer than the header (ParserWarning), a label not among the categories (Pandas4Warning)
            warnings.simplefilter("error")
            cells = _parse_plain(
                raw,
                body,
                end,
                rows,
                kinds,
                header=None,
                names=range(width),
                index_col=False,
                keep_default_na=False,
                na_values={i: [""] for i in floats},
                skip_blank_lines=False,
                quoting=csv.QUOTE_MINIMAL if quoted else csv.QUOTE_NONE,
                encoding="utf-8",
                engine="c",
            )
    except (ValueError, OverflowError, Warning):  # a cell not a number, a new label
        return None
    if not all(np.isnan(cells[i]).all() for i in range(len(header), width)):  # an unnamed column holds a cell
        return None
    written, texts = {}, {}
    for position in range(len(header)):
        values = cells.pop(position)
        if position in numbers:
            column = numbers[position]
            if not np.all(np.isfinite(values)):
                return None
            with np.errstate(over="ignore"):  # overflow in SI: the exact reader names the cell
                if column.factor > 1 and not np.isfinite(max(values.max(), -values.min()) * column.factor):
                    return None
            written[column.si] = values
        elif header[position] in known:
            if len(values) and values.min() < 0:  # a label not among the known ones
                return None
            texts[header[position]] = np.asarray(known[header[position]].categories, dtype=object), values
        else:
            codes, found = pd.factorize(values, use_na_sentinel=True)
            texts[header[position]] = _stripped_labels(found, codes)
    checked = set(text) | {column.name for column in columns.values()}
    for position in numbers:  # a decimal comma may have split a number: the exact reader decides (see below)
        after = position + 1
        if after < len(header) and header[after] not in checked:
            if any(re.fullmatch(_DECIMALS, label) for label in texts[header[after]][0]):
                return None
    return header, columns, written, texts, rows


# --- the columns --------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class _Column:
    """A number column of the file: where it is, its name and unit in the file, and its SI name."""

    position: int
    name: str
    unit: str
    factor: float
    si: str


def _find_columns(path, header, quantities, text=()):
    """Find the column of each quantity (and each text column) in the header.

    Returns ``{quantity: _Column}``; raises if a column is duplicated, missing, of an unknown unit, or if two
    columns hold the same quantity.
    """
    duplicated = sorted(name for name, n in collections.Counter(header).items() if n > 1)  # linear in the columns
    if duplicated:
        raise DataError(f"{_file(path)}, row 1: column {_shown(duplicated[0])} appears more than once")
    found = {}
    for position, name in enumerate(header):
        quantity, _, unit = name.partition("_")
        if quantity not in quantities:
            continue
        units = UNITS[quantity]
        si = f"{quantity}_{next(iter(units))}"
        unit = unit.replace("/", "_per_")
        if unit not in units:
            what = f"{_shown(unit)} is not a unit of {quantity}" if unit else "no unit"
            same = [u for u in units if u.lower() == unit.lower()]
            if same:
                what += f" (units are case-sensitive: {same[0]!r}?)"
            accepted = ", ".join(units) + (" ('/' may be written for '_per_')" if quantity == "velocity" else "")
            raise DataError(
                f"{_file(path)}, row 1, column {_bare(name)}: {what}; the accepted units are {accepted}, as in {si!r}"
            )
        if quantity in found:
            raise DataError(
                f"{_file(path)}, row 1: columns {_shown(found[quantity].name)} and {_shown(name)} both hold the "
                f"{quantity}; keep one"
            )
        found[quantity] = _Column(position, name, unit, units[unit], si)
    found_names = ", ".join(_shown(h) for h in header[:SHOWN])
    if len(header) > SHOWN:
        found_names += f", ... ({len(header)} columns)"
    for name in text:
        if name not in header:
            close = difflib.get_close_matches(name, header, n=1, cutoff=0.6)
            hint = f"; is {_shown(close[0])} meant to be {name!r}?" if close else ""
            raise DataError(f"{_file(path)}, row 1: missing column {name!r} (found {found_names}){hint}")
    for quantity in quantities:
        if quantity not in found:
            # The hint compares each other header with every accepted name of the quantity, in all its units:
            # 'displacment_mm' is meant to be 'displacement_mm', not 'displacement_m' (millimetres under a metre
            # header is the very mistake to avoid).
            si = f"{quantity}_{next(iter(UNITS[quantity]))}"
            accepted = [f"{quantity}_{unit}" for unit in UNITS[quantity]]
            others = [name for name in header if name not in text]
            pairs = [(difflib.SequenceMatcher(None, name, a).ratio(), name, a) for name in others for a in accepted]
            ratio, name, meant = max(pairs, default=(0, "", ""))
            hint = f"; is {_shown(name)} meant to be {meant!r}?" if ratio >= 0.6 else ""
            raise DataError(f"{_file(path)}, row 1: missing column {si!r} (found {found_names}){hint}")
    return found


# --- the numbers --------------------------------------------------------------------------------


def _number(path, row, column, cell):
    """The number in one cell, or a DataError saying what is wrong with it."""
    where = f"{_file(path)}, row {row}, column {column}"
    if _NUMBER.fullmatch(cell):
        value = float(cell)
        if not np.isfinite(value):
            raise DataError(f"{where}: {_shown(cell)} overflows: it is beyond the largest number, about 1.8e308")
        return value
    if cell == "":
        raise DataError(f"{where}: empty cell, a number is required")
    if _THOUSANDS.fullmatch(cell):
        raise DataError(
            f"{where}: {_shown(cell)} has a comma that is either a decimal comma or a thousands separator; write "
            f"{_shown(cell.replace(',', '.'))} (if a decimal comma) or {_shown(cell.replace(',', ''))} (if a thousands "
            "separator)"
        )
    if _DECIMAL_COMMA.fullmatch(cell):
        raise DataError(f"{where}: {_shown(cell)} uses a decimal comma; write {_shown(cell.replace(',', '.'))}")
    if _NOT_FINITE.fullmatch(cell):
        raise DataError(f"{where}: {_shown(cell)} is not a finite number")
    raise DataError(f"{where}: {_shown(cell)} is not a number")


def _numbers(path, column, cells):
    """The numbers of a column of cells, as :func:`float` reads them; raises at the first bad cell."""
    texts = cells.to_numpy(dtype=object)
    values = None
    if _NOT_A_NUMBER_CHAR.search("".join(texts)) is None:
        try:
            values = texts.astype(float)
        except ValueError:  # a cell such as '1e' or '.'
            values = None
    if values is not None and np.all(np.isfinite(values)):
        return values
    # A bad cell: find the first, without a loop, and word its message with _number.
    numbers = cells.str.fullmatch(_NUMBER.pattern).to_numpy(dtype=bool)
    values = np.full(len(texts), np.nan)
    values[numbers] = texts[numbers].astype(float)
    # There is one: the fast path fails only on a cell outside _NUMBER or on one that overflows to inf.
    first = np.flatnonzero(~np.isfinite(values))[0]
    return _number(path, cells.index[first], column, texts[first])  # raises


# A decimal comma in an unquoted cell splits the number in two: '0,049' becomes a cell '0' and a cell '049'. The
# cell count then exceeds the header's, unless the header has an unchecked column right after the number: the
# fraction lands, unread, in that column, and the number loses its decimals. We flag a row whose number is an
# integer (digits, with an optional sign) and whose next cell, in an unchecked column, is digits starting with a
# zero ('049', '00836'): an integer column is not written with leading zeros, but the decimals of a number often
# start with one. A run number ('1', '2', '3') is not flagged. The price: a zero-padded label ('007') after an
# integer-valued column is flagged (write it without the zeros, or move the column), and a split whose decimals do
# not start with a zero ('150,5') looks like an integer column and is not flagged.
_INTEGER = r"[+-]?[0-9]+"
_DECIMALS = r"0[0-9]+"


def _check_split_numbers(path, header, cells, columns, checked):
    """Raise at the first row that looks like a number split by a decimal comma (see the rule above)."""
    found = []
    for column in columns.values():
        after = column.position + 1
        if after == len(header) or header[after] in checked:
            continue
        decimals = cells[after].str.fullmatch(_DECIMALS).to_numpy(dtype=bool)
        if decimals.any():
            split = decimals & cells[column.position].str.fullmatch(_INTEGER).to_numpy(dtype=bool)
            if split.any():
                found.append((int(np.argmax(split)), column, header[after]))
    if found:
        i, column, after = min(found, key=lambda item: (item[0], item[1].position))
        number, decimals = cells.iat[i, column.position], cells.iat[i, column.position + 1]
        where = (
            f"{_file(path)}, row {cells.index[i]}, column {column.name}: {_shown(number)} followed by "
            f"{_shown(decimals)} in column"
        )
        if _THOUSANDS.fullmatch(f"{number},{decimals}"):
            raise DataError(
                f"{where} {_bare(after)} looks like the number {number},{decimals} split by a comma that is either a "
                f"decimal comma or a thousands separator; write {number}.{decimals} (if a decimal comma) or "
                f"{number}{decimals} (if a thousands separator)"
            )
        raise DataError(
            f"{where} {_bare(after)} looks like the number {_bare(f'{number},{decimals}')} split by a decimal comma; "
            f"write {_bare(f'{number}.{decimals}')}"
        )


def _unit_text(unit):
    return unit.replace("_per_", "/")


def _load(path, quantities, text=(), labels=None):
    """Read the file, check its header and numbers, and build the frame in SI (see the module notes).

    Returns the frame; for each quantity, its _Column; the numbers as written (in the file's unit); the SHA-256;
    and, for each text column, its distinct labels and the index of each row's label among them. ``labels`` gives
    the labels a text column may hold (``{"stroke": STROKES}``), which lets the fast reader read it as categories.
    """
    raw = _read_bytes(path)
    _check_utf8(path, raw)
    digest = hashlib.sha256(raw).hexdigest()
    plain = _plain_cells(path, raw, quantities, text, labels)
    if plain is not None:
        del raw  # before the frame is built: a large file's bytes need not stay beside it
        header, columns, written, texts, rows = plain
    else:
        header, cells = _read_cells(path, raw)
        del raw
        columns, written, texts = _checked_columns(path, header, cells, quantities, text)
        rows = len(cells)
    by_position = {column.position: column for column in columns.values()}
    data = {}
    for position, name in enumerate(header):
        column = by_position.get(position)
        if column is None:
            data[name] = _text_column(*texts[name])
        else:  # in SI; a factor of 1 leaves the numbers as they are, without a copy
            data[column.si] = written[column.si] if column.factor == 1 else written[column.si] * column.factor
    frame = pd.DataFrame(data, index=pd.RangeIndex(2, rows + 2, name="row"), copy=False)  # copy=False: no copies
    frame.attrs["path"] = str(path)
    frame.attrs["sha256"] = digest
    frame.attrs["conversions"] = [
        (column.name, column.si, column.factor)
        for column in sorted(columns.values(), key=lambda c: c.position)
        if column.name != column.si
    ]
    return frame, columns, written, digest, texts


def _checked_columns(path, header, cells, quantities, text):
    """The columns of the exact reader's cells, ``(columns, written, texts)``; a DataError at the first bad cell."""
    columns = _find_columns(path, header, quantities, text)
    checked = set(text) | {column.name for column in columns.values()}
    written = {}
    for column in sorted(columns.values(), key=lambda c: c.position):
        written[column.si] = _numbers(path, column.name, cells[column.position])
    _check_split_numbers(path, header, cells, columns, checked)
    texts = {}
    by_position = {column.position: column for column in columns.values()}
    for position, name in enumerate(header):
        column = by_position.get(position)
        if column is None:
            codes, found = pd.factorize(cells[position].to_numpy(dtype=object))
            texts[name] = np.asarray(found, dtype=object), codes
            continue
        with np.errstate(over="ignore"):  # checked here, with the cell named
            values = written[column.si] * column.factor
        if not np.all(np.isfinite(values)):
            i = int(np.argmax(~np.isfinite(values)))
            raise DataError(
                f"{_file(path)}, row {cells.index[i]}, column {column.name}: {_shown(cells.iat[i, position])} "
                f"{_unit_text(column.unit)} overflows when converted to {_unit_text(column.si.partition('_')[2])}"
            )
    return columns, written, texts


_FITS = "a line fit with a standard error and its test for curvature (a quadratic term) need"


def _too_few(path, n, what=""):
    if n < MIN_ROWS:
        raise DataError(f"{_file(path)}: {n} data rows{what}; {_FITS} at least {MIN_ROWS}")


def _too_few_distinct(path, column, written, what=""):
    """Raise if the x column has fewer than _MIN_DISTINCT distinct values (vectorised: no sort of the column).

    ``written`` holds the numbers as written in the file (in the column's unit); ``what`` names the stroke.
    """
    first = written[0]
    other = written != first
    if not other.any():
        raise DataError(
            f"{_file(path)}, column {column.name}{what}: x is constant ({float(first)!r} {_unit_text(column.unit)} "
            f"in every row); {_FITS} at least {_MIN_DISTINCT} distinct values"
        )
    second = written[int(np.argmax(other))]
    if not (other & (written != second)).any():
        low, high = sorted((float(first), float(second)))
        raise DataError(
            f"{_file(path)}, column {column.name}{what}: only 2 distinct values ({low!r} and {high!r} "
            f"{_unit_text(column.unit)}); {_FITS} at least {_MIN_DISTINCT} distinct values"
        )


def _value_text(column, written, si):
    """A value as the file writes it, with its unit, and in SI if the column is converted: ``'97.0 m'``."""
    text = f"{float(written)!r} {_unit_text(column.unit)}"
    if column.factor != 1:
        text += f" ({si:.3g} {_unit_text(column.si.partition('_')[2])})"
    return text


def _unit_hint(column, slip, meant, noun):
    """The likely unit slip of ``column``, if it is written under the header ``slip``; else 'check the unit'."""
    if column.name == slip:
        return f"are the {noun} in {_unit_text(meant.partition('_')[2])} under the header {slip!r}? Use {meant!r}"
    return f"check the unit of {column.name!r}"


def _small_hint(column, slips, meant, noun):
    """The likely unit slip of numbers too small for ``column``: SI numbers under a millimetre (or cm) header."""
    if column.unit.replace("/", "_per_") in [slip.partition("_")[2] for slip in slips]:
        return (
            f"are the {noun} in {_unit_text(meant.partition('_')[2])} under the header {column.name!r}? Use {meant!r}"
        )
    return f"check the file's numbers and the unit of {column.name!r}"


def _check_magnitudes(path, frame, column, written, limits, beyond, hint, on=None, what=""):
    """Raise if a value of ``column`` exceeds ``limits[1]`` in magnitude, or (``limits[0]`` not None) if its largest
    magnitude (of the rows of ``on``, a stroke) is below ``limits[0]``: a DataError naming the row and the value.

    Two reductions (the largest and the smallest value) decide; the row is looked for only when one is refused.
    """
    low, high = limits
    values = frame[column.si].to_numpy()
    chosen = values if on is None else values[on]
    if not chosen.size:
        return
    largest = max(float(chosen.max()), -float(chosen.min()))
    si_unit = _unit_text(column.si.partition("_")[2])
    if largest > high:
        over = np.abs(values) > high
        if on is not None:
            over &= on
        i = int(np.argmax(over))
        value = values[i]
        bound = f"over {high:g} {si_unit}" if value > 0 else f"below {-high:g} {si_unit}"
        raise DataError(
            f"{_file(path)}, row {frame.index[i]}, column {column.name}: {_value_text(column, written[i], value)} is "
            f"{bound}, {beyond}: {hint}"
        )
    if low is not None and largest < low:
        magnitude = np.abs(values)
        if on is not None:
            magnitude = np.where(on, magnitude, -1.0)
        i = int(np.argmax(magnitude))
        raise DataError(
            f"{_file(path)}, row {frame.index[i]}, column {column.name}: the largest {what}, "
            f"{_value_text(column, written[i], values[i])}, is under {low:g} {si_unit}: {hint}"
        )


def load_spring_test(path):
    """Load a spring load test: applied force against the spring's deflection.

    Parameters
    ----------
    path : str or path-like
        A CSV file with a force column and a displacement column, such as
        ``force_N`` and ``displacement_m``, in any unit of :data:`UNITS`.

    Returns
    -------
    pandas.DataFrame
        The columns of the file, with ``force_N`` and ``displacement_m`` in SI
        (numbers as float), indexed by the row number in the file (the header
        is row 1). ``attrs`` holds ``path``, ``sha256`` and ``conversions``
        (see the module notes).

    Raises
    ------
    DataError
        If the file is missing, not a regular file, cannot be read, is empty or
        is not UTF-8; a row is blank or its cell count differs from the header's
        (a cell under an unnamed trailing column is not empty); a column is
        missing, duplicated or in
        an unknown unit; a cell is not a finite number, overflows, or looks like
        a number split by a decimal comma; a value is negative; there are
        fewer than :data:`MIN_ROWS` rows; the displacements have fewer than 3
        distinct values (the fit and its curvature test need 4 rows at 3
        distinct x); or a number is beyond its limit
        (:data:`DEFLECTION_LIMITS`, :data:`MAX_FORCE`).

    Examples
    --------
    >>> import pathlib
    >>> df = load_spring_test(pathlib.Path(__file__).parents[1] / "data" / "spring_test.csv")
    >>> list(df.columns), float(df.force_N.max()), df.attrs["conversions"]
    (['force_N', 'displacement_m'], 300.0, [])
    """
    frame, columns, written, digest, _ = _load(path, ("force", "displacement"))
    for quantity in ("force", "displacement"):
        column = columns[quantity]
        negative = np.flatnonzero(frame[column.si].to_numpy() < 0)
        if len(negative):
            i = negative[0]
            raise DataError(
                f"{_file(path)}, row {frame.index[i]}, column {column.name}: {float(written[column.si][i])!r} "
                f"{_unit_text(column.unit)} is negative; the spring is loaded from 0 and its deflection counted "
                "from the unloaded length"
            )
    _too_few(path, len(frame))
    _too_few_distinct(path, columns["displacement"], written["displacement_m"])
    displacement, force = columns["displacement"], columns["force"]
    _check_magnitudes(
        path,
        frame,
        displacement,
        written["displacement_m"],
        (None, DEFLECTION_LIMITS[1]),
        "more than any bench deflects a vehicle's suspension spring",
        _unit_hint(displacement, "displacement_m", "displacement_mm", "deflections"),
    )
    _check_magnitudes(
        path,
        frame,
        displacement,
        written["displacement_m"],
        (DEFLECTION_LIMITS[0], np.inf),
        "",
        "a spring test deflects a suspension spring by millimetres at least: "
        + _small_hint(displacement, ("displacement_mm", "displacement_cm"), "displacement_m", "deflections"),
        what="deflection",
    )
    _check_magnitudes(
        path,
        frame,
        force,
        written["force_N"],
        (None, MAX_FORCE),
        "more than any bench loads a vehicle's suspension spring or damper",
        _unit_hint(force, "force_kN", "force_N", "forces"),
    )
    inputs.record_file(path, digest)
    return frame


def load_damper_test(path):
    """Load a damper (shock absorber) test: force against piston velocity, per stroke.

    Parameters
    ----------
    path : str or path-like
        A CSV file with columns ``stroke`` (``rebound`` or ``compression``), a
        velocity column and a force column, such as ``velocity_m_per_s`` and
        ``force_N``, in any unit of :data:`UNITS`. Compression is negative. The
        compression rows may be left out (a rebound-only test).

    Returns
    -------
    pandas.DataFrame
        The columns of the file, with ``velocity_m_per_s`` and ``force_N`` in
        SI (numbers as float), indexed by the row number in the file (the
        header is row 1). ``attrs`` holds ``path``, ``sha256`` and
        ``conversions`` (see the module notes).

    Raises
    ------
    DataError
        If the file is missing, not a regular file, cannot be read, is empty or
        is not UTF-8; a row is blank or its cell count differs from the header's
        (a cell under an unnamed trailing column is not empty); a column is
        missing, duplicated or in
        an unknown unit; a cell is not a finite number, overflows, or looks like
        a number split by a decimal comma; a stroke label is unknown; the sign
        of a velocity or force contradicts its stroke; the rebound stroke has
        fewer than :data:`MIN_ROWS` rows; the compression stroke has some
        rows, but fewer than :data:`MIN_ROWS`; the velocities of a stroke
        have fewer than 3 distinct values (the fit and its curvature test need
        4 rows at 3 distinct x); or a number is beyond its limit
        (:data:`SPEED_LIMITS`, :data:`MAX_FORCE`).

    Examples
    --------
    >>> import pathlib
    >>> df = load_damper_test(pathlib.Path(__file__).parents[1] / "data" / "damper_test.csv")
    >>> sorted(df.stroke.unique()), list(df.columns)
    (['compression', 'rebound'], ['stroke', 'velocity_m_per_s', 'force_N'])
    """
    frame, columns, written, digest, texts = _load(
        path, ("velocity", "force"), text=("stroke",), labels={"stroke": STROKES}
    )
    labels, codes = texts["stroke"]
    index = {label: i for i, label in enumerate(labels)}
    on = {name: codes == index.get(name, -1) for name in STROKES}
    known = on["rebound"] | on["compression"]
    # Each row is checked in turn, as a reader would: its stroke, then its velocity, then its force.
    bad = ~known
    for name in ("rebound", "compression"):
        for si in ("velocity_m_per_s", "force_N"):
            allowed, _ = _SIGN_RULES[name, si]
            bad |= on[name] & ~allowed(frame[si].to_numpy())
    if bad.any():
        i = int(np.argmax(bad))
        row, label = frame.index[i], labels[codes[i]]
        if not known[i]:
            close = difflib.get_close_matches(label.lower(), STROKES, n=1, cutoff=0.5)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise DataError(
                f"{_file(path)}, row {row}, column stroke: {_shown(label)} is not a stroke (use 'rebound' or "
                f"'compression'){hint}"
            )
        for quantity in ("velocity", "force"):
            column = columns[quantity]
            allowed, rule = _SIGN_RULES[label, column.si]
            if not allowed(frame[column.si].iat[i]):
                value = float(written[column.si][i])
                raise DataError(
                    f"{_file(path)}, row {row}, column {column.name}: {value!r} {_unit_text(column.unit)} on a "
                    f"{label} row; {rule}"
                )
    n_rebound, n_compression = int(on["rebound"].sum()), int(on["compression"].sum())
    if n_rebound == 0:
        raise DataError(
            f"{_file(path)}: no rebound rows; the paper's damping coefficient c is the slope of the rebound stroke"
        )
    _too_few(path, n_rebound, " on the rebound stroke")
    if n_compression:
        _too_few(path, n_compression, " on the compression stroke")
    velocity = written["velocity_m_per_s"]
    for name, n in (("rebound", n_rebound), ("compression", n_compression)):
        if n:
            _too_few_distinct(path, columns["velocity"], velocity[on[name]], f" on the {name} stroke")
    speed, force = columns["velocity"], columns["force"]
    _check_magnitudes(
        path,
        frame,
        speed,
        velocity,
        (None, SPEED_LIMITS[1]),
        "faster than any damper dyno drives a piston",
        _unit_hint(speed, "velocity_m_per_s", "velocity_mm_per_s", "speeds"),
    )
    _check_magnitudes(
        path,
        frame,
        force,
        written["force_N"],
        (None, MAX_FORCE),
        "more than any bench loads a vehicle's suspension spring or damper",
        _unit_hint(force, "force_kN", "force_N", "forces"),
    )
    for name, n in (("rebound", n_rebound), ("compression", n_compression)):
        if n:
            _check_magnitudes(
                path,
                frame,
                speed,
                velocity,
                (SPEED_LIMITS[0], np.inf),
                "",
                "a damper test drives its piston at some 10 mm/s at least: "
                + _small_hint(speed, ("velocity_mm_per_s", "velocity_cm_per_s"), "velocity_m_per_s", "speeds"),
                on=on[name],
                what=f"piston speed on the {name} stroke",
            )
    inputs.record_file(path, digest)
    return frame


# --- plausibility -------------------------------------------------------------------------------


def _name_in_file(frame, si):
    """The header under which the file gave the SI column ``si``."""
    conversions = frame.attrs.get("conversions", ()) if frame is not None else ()
    return next((original for original, to, _ in conversions if to == si), si)


def _source(frame, what):
    """How a warning names the file of ``frame`` (as the loaders' messages do), or ``what`` without one."""
    return _file(frame.attrs["path"]) if frame is not None and "path" in frame.attrs else what


def _either(hints, fallback):
    """The likely mistakes, most likely first, joined with 'or'; the fallback when none applies."""
    return "; or ".join(hints) if hints else fallback


def _prime_factors(n):
    """The distinct prime factors of ``n``, smallest first."""
    factors, p = [], 2
    while p * p <= n:
        if n % p == 0:
            factors.append(p)
            while n % p == 0:
                n //= p
        p += 1
    return factors + ([n] if n > 1 else [])


def _period(columns, n):
    """The shortest block whose copies, end to end, make the ``n`` rows of ``columns``: a divisor of n.

    A block of p rows repeats when row i equals row i + p for every i. The blocks that divide n are closed under
    the greatest common divisor, so dividing p by each prime factor of n while the rows still repeat finds the
    shortest. A first look at the first rows rejects a block cheaply.
    """
    period = n
    for prime in _prime_factors(n):
        while period % prime == 0:
            p = period // prime
            head = min(p, 64)
            if not all(np.array_equal(c[p : p + head], c[:head]) and np.array_equal(c[p:], c[:-p]) for c in columns):
                break
            period = p
    return period


def _repeated(frame, name):
    """A warning if the data rows are copies of one block, end to end (a table pasted twice or more), else None.

    Rows that repeat elsewhere are not flagged: a long log at a coarse resolution repeats its values without being
    a copy of itself.
    """
    if frame is None or len(frame) < 2:
        return None
    n = len(frame)
    period = _period([frame[column].to_numpy() for column in frame.columns], n)
    if period == n:
        return None
    copies = int(frame.duplicated(keep="first").sum())
    times = "twice" if n == 2 * period else f"{n // period} times"
    return (
        f"{name}: every data row appears at least twice ({copies} of the {n} rows repeat an earlier row): the rows "
        f"are {n // period} copies of the first {period}, in order, as if the table were pasted {times}: each copy "
        "counts as a new measurement and narrows the confidence interval; remove the copies, unless each point was "
        "measured again"
    )


def _compression_coefficient(damper):
    """The slope of force against velocity on the compression stroke, or None without a fit (too few rows)."""
    from .fit import line_fit  # suspension.fit imports this module

    rows = damper[damper["stroke"] == "compression"]
    if len(rows) < MIN_ROWS:
        return None
    try:
        return line_fit(rows["velocity_m_per_s"], rows["force_N"]).slope
    except ValueError:  # a fit the book's own call refuses, with its message
        return None


def _lines(spring, damper):
    """The least-squares lines of the frames given: ``{"spring": line, "rebound": line, ...}``, without the fits that
    the book's own calls refuse (too few rows, constant x)."""
    from .fit import line_fit  # suspension.fit imports this module

    sets = []
    if spring is not None:
        sets.append(("spring", spring["displacement_m"], spring["force_N"]))
    if damper is not None:
        for stroke in STROKES:
            rows = damper[damper["stroke"] == stroke]
            sets.append((stroke, rows["velocity_m_per_s"], rows["force_N"]))
    lines = {}
    for name, x, y in sets:
        if len(x) >= MIN_ROWS:
            try:
                lines[name] = line_fit(x, y)
            except ValueError:  # a fit the book's own call refuses, with its message
                pass
    return lines


def _intercept_warning(name, intercept, slope, forces, what, at_zero, x_unit, origin, measured="force"):
    """A warning if the line's force at zero x, ``intercept``, exceeds in size every force measured, else None.

    A spring's line meets 0 N near no deflection, a damper stroke's near no speed: an intercept beyond the largest
    force means the line meets zero force far from the origin (the x values are counted from elsewhere).
    """
    largest = float(np.max(np.abs(forces))) if len(forces) else 0.0
    if abs(intercept) <= largest:
        return None
    crossing = f"; it meets 0 N at {-intercept / slope:.3g} {x_unit}" if slope else ""
    return (
        f"{name}: {what} gives {intercept:.3g} N at zero {at_zero}, more in size than the largest {measured} "
        f"measured, {largest:.3g} N{crossing}: {origin}"
    )


def _damping_warnings(c, stroke, damper, damper_name, velocity, damper_force, too_fast):
    """The warnings about a damping coefficient ``c`` of the ``stroke``, outside DAMPING_RANGE."""
    name = "c" if stroke == "rebound" else "the compression coefficient c"
    damper_units = f"check the units of {damper_force!r} and {velocity!r}"
    low, high = DAMPING_RANGE
    found = []
    if c < low:
        hints = []
        if damper_force == "force_N":
            hints.append(f"are the forces in kN under the header {damper_force!r}? Use 'force_kN'")
        if velocity == "velocity_m_per_s":
            # Speeds beyond any damper test make mm/s the more likely mistake.
            in_mm_per_s = f"are the speeds in mm/s under the header {velocity!r}? Use 'velocity_mm_per_s'"
            hints.insert(0 if too_fast else len(hints), in_mm_per_s)
        forces = damper.loc[damper["stroke"] == stroke, "force_N"].to_numpy() if damper is not None else ()
        if len(forces) and not forces.any():  # no unit makes a force of 0 anything else: say so alone
            hints = [f"every {stroke} force under {damper_force!r} is 0: was the force recorded on that stroke?"]
        found.append(
            f"{damper_name}: {name} = {c:.3g} N s/m is below {low:g} N s/m, softer than any vehicle damper: "
            f"{_either(hints, damper_units)}"
        )
    if c > high:
        hints = []
        if velocity in ("velocity_mm_per_s", "velocity_cm_per_s", "velocity_mm/s", "velocity_cm/s"):
            hints.append(f"are the speeds in m/s under the header {velocity!r}? Use 'velocity_m_per_s'")
        if damper_force == "force_kN":
            hints.append(f"are the forces in N under the header {damper_force!r}? Use 'force_N'")
        found.append(
            f"{damper_name}: {name} = {c:.3g} N s/m is above {high:g} N s/m, stiffer than any vehicle damper: "
            f"{_either(hints, damper_units)}"
        )
    return found


def _intercept_warnings(spring, damper, spring_name, damper_name, preload, friction, slopes):
    """The warnings about a spring's preload or a stroke's friction (the lines' intercepts) beyond every force."""
    friction = dict(friction or {})
    lines = {}
    if (spring is not None and preload is None) or (damper is not None and not friction):
        lines = _lines(spring if preload is None else None, damper if not friction else None)
    found = []
    if spring is not None and (preload is not None or "spring" in lines):
        b = preload if preload is not None else lines["spring"].intercept
        slope = lines["spring"].slope if "spring" in lines else slopes.get("spring")
        found.append(
            _intercept_warning(
                spring_name,
                b,
                slope,
                spring["force_N"].to_numpy(),
                "the line of force against deflection",
                "deflection (a preload)",
                "m",
                "are the deflections counted from the spring's unloaded length, and the loads from 0?",
            )
        )
    for stroke in STROKES if damper is not None else ():
        if stroke not in friction and stroke not in lines:
            continue
        b = friction[stroke] if stroke in friction else lines[stroke].intercept
        slope = lines[stroke].slope if stroke in lines else slopes.get(stroke)
        forces = damper.loc[damper["stroke"] == stroke, "force_N"].to_numpy()
        found.append(
            _intercept_warning(
                damper_name,
                b,
                slope,
                forces,
                f"the {stroke} line",
                "speed (its friction)",
                "m/s",
                "are the velocities counted from rest, and the forces from 0?",
                f"{stroke} force",
            )
        )
    return [warning for warning in found if warning]


def plausibility(spring=None, damper=None, k=None, c=None, c_compression=None, preload=None, friction=None):
    """Warn about bench data whose numbers look like a unit mistake, or a table pasted twice.

    Millimetres under a metre header load without error (the numbers are
    valid) but give a spring rate a thousand times too small. This flags a
    spring rate outside :data:`SPRING_RATE_RANGE`, a damping coefficient of
    either stroke outside :data:`DAMPING_RANGE` (a compression stroke whose
    forces are all 0 among them), a spring deflection over
    :data:`MAX_DEFLECTION` and a piston speed over :data:`MAX_PISTON_SPEED`;
    a spring line whose force at zero deflection (a preload), or a stroke's
    line whose force at zero speed (its friction), is larger in size than
    every force measured: the line meets 0 N far from the origin, as when
    the deflections are not counted from the unloaded length. It also flags a file whose data rows are copies of one block of rows, end
    to end: the whole table pasted twice (or more), which the fits would take
    for twice as many measurements. Rows that repeat otherwise are
    legitimate and not flagged: some points measured again, or a long log
    whose values repeat because of a coarse resolution.

    Parameters
    ----------
    spring : pandas.DataFrame, optional
        A spring test, as returned by :func:`load_spring_test`.
    damper : pandas.DataFrame, optional
        A damper test, as returned by :func:`load_damper_test`.
    k : float, optional
        The spring rate fitted to ``spring``, in N/m.
    c : float, optional
        The rebound damping coefficient fitted to ``damper``, in N s/m.
    c_compression : float, optional
        The compression damping coefficient, in N s/m; by default the slope
        of the compression rows of ``damper``, if it has at least
        :data:`MIN_ROWS` of them. It is checked against the same
        :data:`DAMPING_RANGE` as ``c``.
    preload : float, optional
        The intercept of the spring's line, in N; by default fitted to
        ``spring``.
    friction : dict of str to float, optional
        The intercept of each stroke's line, in N (``{"rebound": ...}``); by
        default fitted to the rows of each stroke of ``damper``.

    Returns
    -------
    list of str
        One warning per implausible finding, naming the file (``attrs["path"]``)
        and the likely unit mistakes, most likely first; empty if nothing is
        implausible.

    Examples
    --------
    >>> plausibility(k=3065.0, c=698.0)
    []
    >>> print(*plausibility(k=20.1)[0].split(": "), sep="\\n")
    the spring test
    k = 20.1 N/m is below 1000 N/m, softer than any vehicle suspension spring
    are the deflections in mm under the header 'displacement_m'? Use 'displacement_mm'; or are the loads in kN under the header 'force_N'? Use 'force_kN'
    """  # noqa: E501
    found = []
    spring_name, damper_name = _source(spring, "the spring test"), _source(damper, "the damper test")
    force, displacement = _name_in_file(spring, "force_N"), _name_in_file(spring, "displacement_m")
    velocity, damper_force = _name_in_file(damper, "velocity_m_per_s"), _name_in_file(damper, "force_N")
    in_mm = f"are the deflections in mm under the header {displacement!r}? Use 'displacement_mm'"
    in_kn = f"are the loads in kN under the header {force!r}? Use 'force_kN'"
    units = f"check the units of {force!r} and {displacement!r}"
    low, high = SPRING_RATE_RANGE
    if k is not None and k < low:
        hints = [in_mm] if displacement == "displacement_m" else []
        if force == "force_N":
            # Deflections that are plausible in metres, under loads of a few newtons: the loads are more likely kN.
            kn_first = (
                spring is not None and spring["displacement_m"].max() <= MAX_DEFLECTION and spring["force_N"].max() < 50
            )
            hints.insert(0 if kn_first else len(hints), in_kn)
        found.append(
            f"{spring_name}: k = {k:.3g} N/m is below {low:g} N/m, softer than any vehicle suspension spring: "
            f"{_either(hints, units)}"
        )
    if k is not None and k > high:
        in_m = f"are the deflections in m under the header {displacement!r}? Use 'displacement_m'"
        likely = in_m if displacement in ("displacement_mm", "displacement_cm") else units
        found.append(
            f"{spring_name}: k = {k:.3g} N/m is above {high:g} N/m, stiffer than any vehicle suspension spring: "
            f"{likely}"
        )
    if spring is not None and spring["displacement_m"].max() > MAX_DEFLECTION:
        row = spring["displacement_m"].idxmax()
        value = spring.at[row, "displacement_m"]
        likely = in_mm if displacement == "displacement_m" else f"check the unit of {displacement!r}"
        found.append(
            f"{spring_name}, row {row}, column {displacement}: a deflection of {value:.3g} m is over "
            f"{MAX_DEFLECTION:g} m, more than any vehicle suspension travels: {likely}"
        )
    too_fast = damper is not None and damper["velocity_m_per_s"].abs().max() > MAX_PISTON_SPEED
    if c_compression is None and damper is not None:
        c_compression = _compression_coefficient(damper)
    for value, stroke in ((c, "rebound"), (c_compression, "compression")):
        if value is not None:
            found.extend(_damping_warnings(value, stroke, damper, damper_name, velocity, damper_force, too_fast))
    if too_fast:
        row = damper["velocity_m_per_s"].abs().idxmax()
        value = abs(damper.at[row, "velocity_m_per_s"])
        likely = (
            f"are the velocities in mm/s under the header {velocity!r}? Use 'velocity_mm_per_s'"
            if velocity == "velocity_m_per_s"
            else f"check the unit of {velocity!r}"
        )
        found.append(
            f"{damper_name}, row {row}, column {velocity}: a piston speed of {value:.3g} m/s is over "
            f"{MAX_PISTON_SPEED:g} m/s, beyond any damper test: {likely}"
        )
    slopes = {"spring": k, "rebound": c, "compression": c_compression}
    found.extend(_intercept_warnings(spring, damper, spring_name, damper_name, preload, friction, slopes))
    for frame, name in ((spring, spring_name), (damper, damper_name)):
        repeated = _repeated(frame, name)
        if repeated:
            found.append(repeated)
    return found
