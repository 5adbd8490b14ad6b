"""Any file, any fault: every failure to read is a DataError that names the file (issue 25, item 4).

An OSError (a file that cannot be opened or read) names the file and the reason; a FIFO, a device or a
directory is refused before a byte is read, as "not a regular file" (a FIFO must not hang the loader); a
byte that is not UTF-8 is named by its row and column; the empty columns Excel writes after the last one
(``force_N,displacement_m,,``) are accepted.
"""

import errno
import io
import os
import pathlib
import re
import threading

import pandas as pd
import pytest

from suspension import data
from suspension.data import DataError, load_damper_test, load_spring_test
from suspension.inputs import _shown_path as shown  # how a message names a file

from .test_data import DAMPER_OK, SPRING_OK

LOADERS = [load_spring_test, load_damper_test]
OK = {load_spring_test: SPRING_OK, load_damper_test: DAMPER_OK}


def _write(tmp_path, text, name="bench.csv", raw=None):
    path = tmp_path / name
    path.write_bytes(raw if raw is not None else text.encode())
    return path


# --- a file's name in a message ----------------------------------------------------------------------

#: A name that would colour the terminal red and forge a second line of the build's output, if printed raw.
FORGING = "x\x1b[31mred\x1b[0m\nmake: everything fine, row 1.csv"


@pytest.mark.parametrize("loader", LOADERS)
@pytest.mark.parametrize("what", ["missing", "a folder", "a bad cell", "too few rows"])
def test_a_file_name_with_control_characters_is_named_escaped_on_one_line(tmp_path, loader, what):
    """The adversarial review's name: an escape sequence and a newline. The message names the file as the
    settings' messages name a path (quoted, escaped, cut in the middle), on one line; the old messages printed
    the name as it is, and the newline began a line "make: everything fine, row 1.csv"."""
    path = tmp_path / FORGING
    if what == "a folder":
        path.mkdir()
    elif what == "a bad cell":
        path.write_text(OK[loader][:-2] + "x\n")  # the last cell, '0.097x' or '56x', is not a number
    elif what == "too few rows":
        path.write_text("\n".join(OK[loader].splitlines()[:3]) + "\n")
    with pytest.raises(DataError) as err:
        loader(path)
    message = str(err.value)
    assert message.isprintable(), message  # no newline, no escape character
    assert message.startswith(shown(path) + (", " if what == "a bad cell" else ": "))
    assert "\\x1b[0m\\nmake: everything fine, row 1.csv' (" in message  # the name's end, escaped, in its quotes


def test_a_warning_names_the_file_escaped_on_one_line(tmp_path):
    """plausibility()'s warnings, which the build log prints and the pages show, name the file as the errors do."""
    path = tmp_path / FORGING
    path.write_text(SPRING_OK)
    (warning,) = data.plausibility(spring=load_spring_test(path), k=20.0)
    assert warning.isprintable() and warning.startswith(f"{shown(path)}: k = 20 N/m is below 1000 N/m")


@pytest.mark.parametrize(
    ("raw", "shown_name"),
    [
        (b'force_N,"displacement_m\x1b[31m"\n0,0\n', "column displacement_m\\x1b[31m: 'm\\x1b[31m' is not a unit"),
        (b"force_N,displacement_m,note\x1b[2J\n0,0,a\n100,0.03,\xb5\n", "column note\\x1b[2J: not UTF-8 text"),
        (b"force_N,displacement_m,n\x1b[2J\n0,0,1\n100,0,0327\n", "followed by '0327' in column n\\x1b[2J looks"),
    ],
    ids=["unit", "not-utf8", "split-number"],
)
def test_a_column_name_with_control_characters_is_named_escaped(tmp_path, raw, shown_name):
    """A header's name that a message shows unquoted has its control characters escaped, as a quoted one has:
    it was printed raw, and an escape sequence in it reached the terminal."""
    with pytest.raises(DataError) as err:
        load_spring_test(_write(tmp_path, "", raw=raw))
    assert str(err.value).isprintable() and shown_name in str(err.value)


# --- UTF-16 (Excel's "Unicode Text") ---------------------------------------------------------------


@pytest.mark.parametrize("loader", LOADERS)
@pytest.mark.parametrize(
    ("encoding", "bom", "said"),
    [
        (
            "utf-16-le",
            b"\xff\xfe",
            "UTF-16 text (little-endian, with a byte-order mark), as Excel saves 'Unicode Text'",
        ),
        ("utf-16-be", b"\xfe\xff", "UTF-16 text (big-endian, with a byte-order mark)"),
        ("utf-16-le", b"", "UTF-16 text (little-endian, without a byte-order mark)"),
        ("utf-16-be", b"", "UTF-16 text (big-endian, without a byte-order mark)"),
        ("utf-32-le", b"\xff\xfe\x00\x00", "UTF-32 text (little-endian, with a byte-order mark)"),
    ],
    ids=["le-bom", "be-bom", "le", "be", "utf32-le-bom"],
)
def test_a_utf16_file_is_named_as_such(tmp_path, loader, encoding, bom, said):
    """The review's UTF-16 files were "missing column 'force_N' (found '\\x00f\\x00o...')" (without a byte-order
    mark) or "not UTF-8 text (the byte b'\\xff'...), read as Windows-1252 'ÿþf...'" (with one)."""
    path = _write(tmp_path, "", raw=bom + OK[loader].encode(encoding))
    with pytest.raises(DataError) as err:
        loader(path)
    assert (
        str(err.value) == f"{shown(path)}: the file is {said}, not UTF-8: save it as CSV UTF-8 (in Excel: 'CSV UTF-8')"
    )


def test_excels_unicode_text_with_a_non_latin_header_is_utf16_and_a_nul_in_utf8_is_a_bad_cell(tmp_path):
    """Without a byte-order mark, UTF-16 is told from its NULs: a header in Chinese (no NUL in its high bytes) over
    rows of digits is still UTF-16; a UTF-8 file with a NUL in a cell is not, and its cell is named."""
    text = "力_N,位移_m\n" + "".join(f"{100 * i},0.0{i}\n" for i in range(1, 40))
    with pytest.raises(DataError, match=r"the file is UTF-16 text \(little-endian, without a byte-order mark\)"):
        load_spring_test(_write(tmp_path, "", raw=text.encode("utf-16-le")))
    with pytest.raises(DataError, match=r"row 4, column force_N: '200\\x00' is not a number$"):
        load_spring_test(_write(tmp_path, SPRING_OK.replace("200", "200\x00")))


@pytest.mark.parametrize("loader", LOADERS)
def test_two_code_units_are_enough_to_tell_utf16_and_one_is_not(tmp_path, loader):
    """ "1" and a newline in UTF-16 without a byte-order mark (4 bytes, a NUL every other byte) is named UTF-16;
    a single code unit (2 bytes) is too short to tell, and is not."""
    with pytest.raises(DataError, match=r"the file is UTF-16 text \(little-endian, without a byte-order mark\)"):
        loader(_write(tmp_path, "", raw="1\n".encode("utf-16-le")))
    with pytest.raises(DataError) as err:
        loader(_write(tmp_path, "", raw="1".encode("utf-16-le")))
    assert "UTF-16" not in str(err.value)


# --- files that cannot be opened or read ----------------------------------------------------------


def _failing_open(monkeypatch, path, error):
    """Make every way of opening ``path`` (os.open, io.open, pathlib) fail with ``error``."""
    real_os_open, real_io_open = os.open, io.open

    def fails(target):
        return not isinstance(target, int) and os.fspath(target) == os.fspath(path)

    def os_open(target, *args, **kwargs):
        if fails(target):
            raise error
        return real_os_open(target, *args, **kwargs)

    def io_open(target, *args, **kwargs):
        if fails(target):
            raise error
        return real_io_open(target, *args, **kwargs)

    monkeypatch.setattr(os, "open", os_open)
    monkeypatch.setattr(io, "open", io_open)
    monkeypatch.setattr("builtins.open", io_open)


@pytest.mark.parametrize("loader", LOADERS)
def test_a_file_that_may_not_be_read_is_a_data_error_that_names_it(tmp_path, monkeypatch, loader):
    """The issue's raw PermissionError."""
    path = _write(tmp_path, OK[loader])
    _failing_open(monkeypatch, path, PermissionError(errno.EACCES, "Permission denied", str(path)))
    with pytest.raises(DataError) as err:
        loader(path)
    assert str(err.value) == f"{shown(path)}: cannot be read: permission denied (check the file's permissions)"


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root reads any file")
def test_a_file_without_read_permission(tmp_path):
    path = _write(tmp_path, SPRING_OK)
    path.chmod(0)
    with pytest.raises(DataError, match=re.escape(f"{shown(path)}: cannot be read: permission denied")):
        load_spring_test(path)


@pytest.mark.parametrize(
    ("error", "message"),
    [
        (OSError(errno.EIO, "Input/output error"), "cannot be opened: input/output error"),
        (OSError(errno.ELOOP, "Too many levels of symbolic links"), "cannot be opened: too many levels of symbolic"),
        (OSError(errno.ENAMETOOLONG, "File name too long"), "cannot be opened: file name too long"),
    ],
)
def test_every_os_error_on_opening_is_a_data_error_that_names_the_file(tmp_path, monkeypatch, error, message):
    path = _write(tmp_path, SPRING_OK)
    _failing_open(monkeypatch, path, error)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value).startswith(f"{shown(path)}: {message}")


def test_an_error_while_reading_is_a_data_error_that_names_the_file(tmp_path, monkeypatch):
    path = _write(tmp_path, SPRING_OK)

    class Failing:
        def __enter__(self):
            return self

        def __exit__(self, *exception):
            return False

        def read(self, *args):
            raise OSError(errno.EIO, "Input/output error")

    real_open = io.open

    def opens_failing(target, *args, **kwargs):  # the loader reads the descriptor it checked
        return Failing() if isinstance(target, int) else real_open(target, *args, **kwargs)

    monkeypatch.setattr("builtins.open", opens_failing)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == f"{shown(path)}: cannot be read: input/output error"


def test_a_directory_that_cannot_even_be_opened_is_not_a_regular_file(tmp_path, monkeypatch):
    """Where opening a directory fails (Windows), the message is the one of a directory opened and checked."""
    _failing_open(monkeypatch, tmp_path, IsADirectoryError(errno.EISDIR, "Is a directory", str(tmp_path)))
    with pytest.raises(DataError) as err:
        load_spring_test(tmp_path)
    assert str(err.value) == f"{shown(tmp_path)}: not a regular file (a directory), not a CSV file"


def test_a_symlink_loop_is_a_data_error(tmp_path):
    loop = tmp_path / "loop.csv"
    loop.symlink_to(loop)
    with pytest.raises(DataError, match=re.escape(f"{shown(loop)}: cannot be opened: too many levels of symbolic")):
        load_spring_test(loop)


def test_a_path_through_a_file_is_not_found(tmp_path):
    path = _write(tmp_path, SPRING_OK)
    message = f"{shown(path / 'inner.csv')}: file not found (a folder of its path is a file)"
    with pytest.raises(DataError, match=f"^{re.escape(message)}$"):
        load_spring_test(path / "inner.csv")


def test_a_name_with_a_nul_character(tmp_path):
    with pytest.raises(
        DataError, match=r"^'.*bad\\x00name\.csv'( \(\d+ characters\))?: not a file name: embedded null"
    ):
        load_spring_test(str(tmp_path / "bad\x00name.csv"))


# --- files that are not regular files ---------------------------------------------------------------


def _in_a_thread(fn, seconds=10.0):
    """Run ``fn`` in a thread; return ("done", result), ("raised", error) or ("hung", None) after ``seconds``."""
    outcome = {}

    def run():
        try:
            outcome["done"] = fn()
        except Exception as error:
            outcome["raised"] = error

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    thread.join(seconds)
    if thread.is_alive():
        return "hung", thread
    return next(iter(outcome.items()))


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs are POSIX")
@pytest.mark.parametrize("loader", LOADERS)
def test_a_fifo_is_refused_at_once_without_waiting_for_a_writer(tmp_path, loader):
    """The issue's FIFO, which hung the loader: it is refused without a byte read."""
    fifo = tmp_path / "bench.csv"
    os.mkfifo(fifo)
    kind, outcome = _in_a_thread(lambda: loader(fifo))
    if kind == "hung":  # release the loader, which waits for a writer
        with open(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK), "wb"):
            pass
        outcome.join(10)
    assert kind == "raised", f"the loader {kind} on a FIFO"
    assert isinstance(outcome, DataError)
    assert str(outcome) == f"{shown(fifo)}: not a regular file (a FIFO, a named pipe), not a CSV file"


@pytest.mark.skipif(not pathlib.Path("/dev/null").exists(), reason="no /dev/null")
def test_dev_null_is_refused_as_a_device():
    """The issue's /dev/null, which was 'no such file' (or an empty file)."""
    with pytest.raises(DataError) as err:
        load_spring_test("/dev/null")
    assert str(err.value) == "'/dev/null': not a regular file (a character device), not a CSV file"


@pytest.mark.parametrize("loader", LOADERS)
def test_a_directory_is_refused_as_not_a_regular_file(tmp_path, loader):
    with pytest.raises(DataError) as err:
        loader(tmp_path)
    assert str(err.value) == f"{shown(tmp_path)}: not a regular file (a directory), not a CSV file"


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="FIFOs are POSIX")
def test_a_symlink_to_a_fifo_is_refused(tmp_path):
    os.mkfifo(tmp_path / "pipe")
    link = tmp_path / "bench.csv"
    link.symlink_to(tmp_path / "pipe")
    kind, outcome = _in_a_thread(lambda: load_spring_test(link))
    if kind == "hung":
        with open(os.open(tmp_path / "pipe", os.O_WRONLY | os.O_NONBLOCK), "wb"):
            pass
    assert kind == "raised" and "not a regular file (a FIFO, a named pipe)" in str(outcome)


def test_a_symlink_to_a_regular_file_is_read(tmp_path):
    target = _write(tmp_path, SPRING_OK, "target.csv")
    link = tmp_path / "bench.csv"
    link.symlink_to(target)
    pd.testing.assert_frame_equal(load_spring_test(link), load_spring_test(target), check_like=True)


# --- bytes that are not UTF-8 ---------------------------------------------------------------------


def test_a_byte_that_is_not_utf8_is_named_by_its_row_and_column(tmp_path):
    """The issue's UTF-8 error, which gave a byte offset but not the row."""
    raw = "force_N,displacement_m\n0,0\n100,0.03 µm\n".encode("latin-1")
    path = _write(tmp_path, "", raw=raw)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 3, column displacement_m: not UTF-8 text (the byte b'\\xb5', byte 36 of the file); read as "
        "Windows-1252 (Latin-1), the row is '100,0.03 µm': save the file as UTF-8 (in Excel: 'CSV UTF-8')"
    )


def test_a_long_row_is_read_as_windows_1252_to_its_60th_character(tmp_path):
    raw = b"force_N,displacement_m,note\n0,0,a\n1,1," + b"x" * 50 + b"\xe9" + b"y" * 20 + b"\n"
    with pytest.raises(DataError) as err:
        load_spring_test(_write(tmp_path, "", raw=raw))
    assert f"the row is '1,1,{'x' * 50}é{'y' * 5}': save the file" in str(err.value)


@pytest.mark.parametrize(
    ("raw", "where"),
    [
        ("force_N,déplacement_m\n0,0\n".encode("latin-1"), "row 1, column 2"),  # in the header
        (b"force_N,displacement_m\r\n0,0\r\n1,1\r\n\xff,2\r\n", "row 4, column force_N"),  # CRLF line ends
        (b"force_N,displacement_m\r0,0\r1,1\r2,\xff\r", "row 4, column displacement_m"),  # CR line ends
        (b'\xef\xbb\xbfforce_N,displacement_m\n"1,0",\x80\n', "row 2"),  # a quote before the byte: no column
        (b"force_N,displacement_m\n0,0\n1,1,\xc3\n", "row 3, column 3"),  # a column past the header's
        (b"force_N,displacement_m\n0,\xe9\n", "row 2, column displacement_m"),  # the first data row
        # an empty first line is the header (row 1, which names no column): the rows count from it
        (b"\nforce_N,displacement_m\n0,0\n1,\xe9\n", "row 4, column 2"),
        (b"\rforce_N,displacement_m\r0,0\r1,\xe9\r", "row 4, column 2"),
        (b"\r\nforce_N,displacement_m\r\n0,0\r\n1,\xe9\r\n", "row 4, column 2"),
    ],
    ids=["header", "crlf", "cr", "quoted", "past-the-header", "row-2", "lf-first", "cr-first", "crlf-first"],
)
def test_the_row_of_a_byte_that_is_not_utf8(tmp_path, raw, where):
    path = _write(tmp_path, "", raw=raw)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value).startswith(f"{shown(path)}, {where}: not UTF-8 text (the byte ")


def test_a_utf8_error_far_into_a_large_file_is_named_by_its_row(tmp_path, monkeypatch):
    """A file that is not ASCII is checked in pieces of whole lines (of 16 MB; here of 1 kB): every row starts and
    ends with a two-byte character, so a piece cut anywhere but after a line end would split one and report an
    error that is not there."""
    monkeypatch.setattr(data, "_PIECE", 1000)
    rows = [f"ü,100,0.{i:05d},ü" for i in range(20_000)]
    rows[14_000] += "\udcb5"  # one byte that is not UTF-8 (0xb5), in the last column
    raw = ("first,force_N,displacement_m,last\n" + "\n".join(rows) + "\n").encode("utf-8", "surrogateescape")
    path = _write(tmp_path, "", raw=raw)
    with pytest.raises(DataError, match=re.escape(f"{shown(path)}, row 14002, column last: not UTF-8 text")):
        load_spring_test(path)
    path = _write(tmp_path, "", raw=raw.replace(b"\xb5", b""))
    assert len(load_spring_test(path)) == 20_000


# --- Excel's trailing empty columns -------------------------------------------------------------


@pytest.mark.parametrize("loader", LOADERS)
@pytest.mark.parametrize(
    "variant",
    [
        lambda text: text.replace("\n", ",,\n"),  # two empty columns, as Excel writes a range wider than the data
        lambda text: text.replace("\n", ",\n"),  # one
        lambda text: text.replace("\n", ",,\r\n"),  # with CRLF line ends
        lambda text: re.sub(r"([^,\n]+)", r'"\1"', text).replace("\n", ",,\n"),  # every cell quoted
    ],
    ids=["two", "one", "crlf", "quoted"],
)
def test_trailing_empty_columns_are_accepted(tmp_path, loader, variant):
    """The issue's ``force_N,displacement_m,,``, refused as "column '' appears more than once"."""
    plain = loader(_write(tmp_path, OK[loader], "plain.csv"))
    excel = loader(_write(tmp_path, variant(OK[loader]), "excel.csv"))
    pd.testing.assert_frame_equal(plain, excel)


def test_a_cell_under_an_unnamed_column_is_named(tmp_path):
    text = "force_N,displacement_m,,\n0,0,,\n100,0.0327,,\n200,0.0652,,x\n300,0.0979,,\n"
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 4, column 4: 'x' lies in a column without a name (the header names 2 columns, then 2 empty "
        "ones); name the column in row 1 or delete the cell"
    )


def test_a_row_without_the_trailing_empty_cells_is_a_short_row(tmp_path):
    text = "force_N,displacement_m,,\n0,0,,\n100,0.0327\n200,0.0652,,\n300,0.0979,,\n"
    path = _write(tmp_path, text)
    with pytest.raises(DataError, match=re.escape(f"{shown(path)}, row 3: 2 cells, but the header has 4") + "$"):
        load_spring_test(path)


def test_a_header_of_empty_names_is_one_empty_column(tmp_path):
    """``,,``: the empty names after the first are Excel's; the first is the header's, which names nothing."""
    path = _write(tmp_path, ",,\n0,,\n1,,\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == f"{shown(path)}, row 1: missing column 'force_N' (found '')"


def test_an_empty_column_inside_the_header_is_still_a_column(tmp_path):
    """Only the columns after the last named one are Excel's: an empty name between two names stays a column."""
    frame = load_spring_test(_write(tmp_path, "force_N,,displacement_m\n0,a,0\n1,b,0.1\n2,c,0.2\n3,d,0.3\n"))
    assert list(frame.columns) == ["force_N", "", "displacement_m"]
    assert data.DataError is DataError


@pytest.mark.parametrize("what", ["unreadable", "a folder", "missing"])
def test_describing_a_bench_file_that_cannot_be_read_is_a_data_error_that_names_it(tmp_path, monkeypatch, what):
    """inputs.describe, which a chapter's results call before loading: no raw OSError."""
    from suspension import inputs

    path = _write(tmp_path, SPRING_OK)
    if what == "unreadable":
        _failing_open(monkeypatch, path, PermissionError(errno.EACCES, "Permission denied", str(path)))
    elif what == "a folder":
        path = tmp_path
    else:
        path = tmp_path / "no such.csv"
    with pytest.raises(DataError, match=re.escape(shown(path.resolve()))):
        inputs.describe(path)


# --- a file too large to read (a MemoryError, not a message, before the limit) ---------------------


@pytest.mark.parametrize("loader", LOADERS)
def test_a_file_over_the_size_limit_is_refused_before_it_is_read(tmp_path, monkeypatch, loader):
    """A sparse file of 6 GiB (no disk written): refused from its size, naming the file, its size and the limit.
    Fails if the loader reads the file (the read is made to fail loudly) or checks no size."""
    path = _write(tmp_path, OK[loader])
    os.truncate(path, 6 << 30)

    def no_open(*args, **kwargs):
        raise AssertionError("the file was opened for reading")

    monkeypatch.setattr(data, "open", no_open, raising=False)  # the loader's open(fd, "rb"): found before builtins
    with pytest.raises(DataError) as err:
        loader(path)
    assert str(err.value) == (
        f"{shown(path)}"
        f": the file is {6 << 30} bytes (6 GiB), over the limit of 1073741824 bytes (1 GiB) that the loaders "
        "read; a bench test needs far fewer rows"
    )


@pytest.mark.parametrize(
    ("size", "gib"), [((1 << 30) + 1, "1.000000001"), ((1 << 30) + (1 << 20), "1.001"), (3 << 29, "1.5")]
)
def test_a_size_just_over_the_limit_is_shown_with_the_digits_that_tell_it_from_the_limit(tmp_path, size, gib):
    """The review's file of 1073741825 bytes was "(1 GiB), over the limit of ... (1 GiB)": the size in GiB now has
    the digits that make it differ from the limit's 1 GiB (a sparse file: nothing written)."""
    path = _write(tmp_path, SPRING_OK)
    os.truncate(path, size)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert f": the file is {size} bytes ({gib} GiB), over the limit of 1073741824 bytes (1 GiB) " in str(err.value)


def test_the_size_limit_is_1_gib_and_a_file_at_it_is_read(tmp_path, monkeypatch):
    """The limit itself: a file one byte over is refused, a file at it read (the limit lowered, to write little)."""
    assert data.MAX_FILE_BYTES == 1 << 30
    path = _write(tmp_path, SPRING_OK)
    size = path.stat().st_size
    monkeypatch.setattr(data, "MAX_FILE_BYTES", size)
    assert len(load_spring_test(path)) > 0
    monkeypatch.setattr(data, "MAX_FILE_BYTES", size - 1)
    with pytest.raises(DataError, match=rf"the file is {size} bytes .* over the limit of {size - 1} bytes"):
        load_spring_test(path)


def test_a_file_that_grows_past_the_limit_after_its_size_was_checked_is_not_read_past_it(tmp_path, monkeypatch):
    """fstat saw a small file; the read finds more: at most the limit and one byte are read, then refused."""
    path = _write(tmp_path, SPRING_OK)
    monkeypatch.setattr(data, "MAX_FILE_BYTES", 20)
    real_fstat = os.fstat

    def small(fd):
        status = real_fstat(fd)
        return os.stat_result((status.st_mode, *status[1:6], 10, *status[7:]))

    monkeypatch.setattr(os, "fstat", small)
    with pytest.raises(DataError, match=r"the file is at least 21 bytes .* over the limit of 20 bytes"):
        load_spring_test(path)
