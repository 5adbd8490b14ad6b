"""Large bench files (issue 25, item 8): 10^7 rows in under 10 s and 1 GB, to the exact reader's result, and
no "pasted twice" warning on a long log whose values repeat because of a coarse resolution.

A plain file (no quotes, no NUL, no ASCII blanks, LF or CRLF line ends) is read by pandas' C parser, which
converts the numbers without a Python string per cell (``suspension.data._plain_cells``); any other file,
and any plain file with a fault, by the exact reader, which names the fault. The fast reader must give what
the exact one gives, frame or message: the property test below compares the two on random files.
"""

import importlib.util
import pathlib
import re

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suspension import data
from suspension.data import DataError, load_damper_test, load_spring_test, plausibility

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _write(tmp_path, text, name="bench.csv"):
    path = tmp_path / name
    path.write_bytes(text.encode() if isinstance(text, str) else text)
    return path


def _load(loader, path, exact):
    """The frame, or the message of the DataError, of ``loader(path)``; by the exact reader alone if ``exact``."""
    with pytest.MonkeyPatch.context() as patch:
        if exact:
            patch.setattr(data, "_plain_cells", lambda *args, **kwargs: None)
        try:
            return loader(path)
        except DataError as err:
            return str(err)


def _same(fast, exact):
    if isinstance(exact, str) or isinstance(fast, str):
        assert fast == exact
    else:
        pd.testing.assert_frame_equal(fast, exact, check_exact=True)
        assert fast.attrs == exact.attrs


# --- the fast reader gives the exact reader's result ----------------------------------------------

VALID = ["0", "1", "-0", "+1.5", ".5", "5.", "1e3", "1E-3", "2.5e+2", "0.0327", "300", "12345678901234567890", "1e-320"]
FAULTY = ["", "abc", "1e", "inf", "-inf", "nan", "NaN", "1e400", "+1e 5", " 1", "1 ", "\t2", "0x10", "1_0", "\u0661"]
FAULTY += ["1,5", "0,049", "\xa01", "1\xa0", "--1", "1.2.3", "+", ".", "e5", "1d3", "\x1c1", "1\x00", '"2"', '"1,5"']
NUMBERS = st.sampled_from(VALID + FAULTY)
STROKE = st.sampled_from(["rebound", "compression", "Rebound", " rebound", "rebound\xa0", "bump", "", '"rebound"'])
NOTE = st.sampled_from(["a", "05", "", "x y", "007", "ü", "0", '"q"'])
SEPARATORS = st.sampled_from(["\n", "\r\n", "\r"])
# Quotes that do not wrap a whole cell free of quotes, commas and line ends (the csv module reads each its own way)
QUOTE_FAULTS = ['"a""b"', '"1""5"', '"1', '1"', '"1"5', '1"5"', '"1\n2"', '"', '"""', '"1,5"', '" 1"', '"1\r"', '"0",']
QUOTE_FAULTS += ['"rebound', 'rebound"', '"re"bound"']


@st.composite
def files(draw, damper):
    """A bench file: mostly valid rows, with now and then a fault of any kind the loaders name."""
    header = ["stroke", "velocity_m_per_s", "force_N"] if damper else ["force_N", "displacement_m"]
    if draw(st.booleans()):
        header = draw(st.permutations(header))
    header = list(header)
    extra = draw(st.sampled_from([[], ["note"], ["", ""], [""], ["note", ""]]))
    if "note" in extra and draw(st.booleans()):  # a text column inside, after a number
        header.insert(draw(st.integers(1, len(header))), "note")
        extra = [e for e in extra if e != "note"]
    header += extra
    if draw(st.integers(0, 9)) == 0:
        header[0] = draw(st.sampled_from(["force_kN", "velocity_mm/s", "force_n", "Force_N"]))
    # quotes, as Excel, pandas or the csv module write them: none, around the names, the text cells, or every cell
    quoting = draw(st.sampled_from(["none", "none", "header", "text", "all", "some"]))
    if quoting != "none":
        header = [f'"{name}"' if quoting != "some" or draw(st.booleans()) else name for name in header]
    names = [name.strip('"') for name in header]
    rows = []
    for i in range(draw(st.integers(1, 14))):
        stroke = "rebound" if i % 2 else "compression"
        valid = {
            "stroke": stroke,
            "velocity_m_per_s": f"{(-1) ** (i % 2 + 1) * 0.1 * (i // 2 + 1):g}",
            "force_N": f"{(-1) ** (i % 2 + 1) * 70 * (i // 2 + 1) + i % 3:g}" if damper else f"{100 * i + i % 3:g}",
            "displacement_m": f"{0.01 * i:g}",
            "note": "",
            "force_kN": "0.5",
            "velocity_mm/s": "100",
        }
        row = []
        for name in names:
            if draw(st.integers(0, 12)) == 0:  # a fault in this cell
                row.append(draw(STROKE if name == "stroke" else NOTE if name in ("note", "") else NUMBERS))
            elif name == "note":
                row.append(draw(NOTE))
            else:
                row.append(valid.get(name, "" if name == "" else "1"))
            text = name in ("stroke", "note", "")
            if quoting == "all" or (quoting == "text" and text) or (quoting == "some" and draw(st.booleans())):
                row[-1] = f'"{row[-1]}"'
            if quoting != "none" and draw(st.integers(0, 40)) == 0:
                row[-1] = draw(st.sampled_from(QUOTE_FAULTS))
        if draw(st.integers(0, 25)) == 0:
            row = row[: draw(st.integers(0, len(row)))] if draw(st.booleans()) else [*row, draw(NUMBERS)]
        rows.append(",".join(row))
    end = draw(SEPARATORS) if draw(st.integers(0, 6)) == 0 else "\n"
    text = end.join([",".join(header), *rows])
    text += draw(st.sampled_from(["", end, end + end, end + "  " + end, ",,"]))
    raw = text.encode()
    return (b"\xef\xbb\xbf" if draw(st.integers(0, 8)) == 0 else b"") + raw


@settings(max_examples=200)
@given(st.data())
def test_the_fast_reader_gives_the_exact_readers_frame_or_message(tmp_path_factory, drawn):
    damper = drawn.draw(st.booleans())
    raw = drawn.draw(files(damper))
    path = _write(tmp_path_factory.mktemp("file"), raw)
    loader = load_damper_test if damper else load_spring_test
    _same(_load(loader, path, exact=False), _load(loader, path, exact=True))


def _without_the_exact_reader(monkeypatch):
    def refused(*args):
        raise AssertionError("the exact reader read a plain file")

    monkeypatch.setattr(data, "_read_cells", refused)


def _quoted(line):
    return ",".join(f'"{cell}"' for cell in line.split(","))


DAMPER_PLAIN = (
    "stroke,velocity_m_per_s,force_N\n"
    "compression,-0.2,-82\ncompression,-0.4,-149\ncompression,-0.6,-220\ncompression,-0.8,-286\n"
    "rebound,0.2,153\nrebound,0.4,294\nrebound,0.6,436\nrebound,0.8,568\n"
)


@pytest.mark.parametrize(
    ("loader", "text"),
    [
        (load_spring_test, "force_N,displacement_m\n0,0\n100,0.0327\n200,0.0652\n300,0.0979\n"),
        (load_spring_test, "force_N,displacement_m,,\r\n0,0,,\r\n100,0.0327,,\r\n200,0.0652,,\r\n300,0.0979,,\r\n"),
        (load_spring_test, "\ufeffforce_kN,displacement_mm,note\n0,0,a\n0.1,32.7,b\n0.2,65.2,ü\n0.3,97.9,\n"),
        (load_damper_test, DAMPER_PLAIN),
        (load_damper_test, DAMPER_PLAIN.replace("\n", ",,\n")),
        # quotes that wrap whole cells, as Excel, pandas or the csv module write them
        (load_spring_test, '"force_N","displacement_m"\n0,0\n100,0.0327\n200,0.0652\n300,0.0979\n'),
        (
            load_spring_test,
            '"force_N","displacement_m",,\r\n"0","0",,\r\n"100","0.0327",,\r\n"200","0.0652",,\r\n'
            '"300","0.0979","",""\r\n',
        ),
        (load_spring_test, 'force_N,displacement_m,"note"\n0,0,"a"\n"100",0.0327,""\n200,"0.0652",x\n300,0.0979,"ü"'),
        (load_damper_test, re.sub(r"(compression|rebound|stroke)", r'"\1"', DAMPER_PLAIN)),
        (load_damper_test, "\ufeff" + "".join(_quoted(line) + ",,\r\n" for line in DAMPER_PLAIN.splitlines())),
    ],
    ids=[
        "plain",
        "excel",
        "units-and-a-note",
        "damper",
        "damper-excel",
        "quoted-header",
        "quoted-cells-excel-crlf",
        "some-quoted",
        "damper-quoted-text",
        "damper-all-quoted-bom-crlf",
    ],
)
def test_a_plain_file_is_read_without_the_exact_reader(tmp_path, monkeypatch, loader, text):
    path = _write(tmp_path, text)
    exact = _load(loader, path, exact=True)
    _without_the_exact_reader(monkeypatch)
    _same(loader(path), exact)


@pytest.mark.parametrize(
    ("loader", "raw"),
    [
        (load_spring_test, b"\rforce_N,displacement_m\n0,0\n100,0.0327\n200,0.0652\n300,0.0979\n"),  # a CR first
        (load_spring_test, b'"note",force_N,displacement_m\na,0,0\nb,100,0.0327\nc,200,0.0652\nd,300,0.0979\n'),
        (load_spring_test, b"force_kN,displacement_m\n0,0\n-1e306,0.03\n0.2,0.06\n0.3,0.09\n"),  # -inf in N
        (load_damper_test, b"stroke,velocity_m_per_s,force_kN\nrebound,0.2,0.1\nrebound,0.4,1e306\n"),
        (load_damper_test, b"stroke,velocity_m_per_s,force_kN\ncompression,-0.2,-1e306\nrebound,0.4,1\n"),
        # no compression row, and a stroke that is neither: named as such, not read as compression
        (load_damper_test, b"stroke,velocity_m_per_s,force_N\nrebound,0.2,153\nbump,0.4,294\nrebound,0.6,436\n"),
    ],
    ids=["cr-first", "quoted-first-name", "negative-overflow", "overflow", "compression-overflow", "bump"],
)
def test_what_only_the_exact_reader_reads_right(tmp_path, loader, raw):
    """Files at the edge of plain: the fast reader must leave them to the exact one (or read them as it does)."""
    path = _write(tmp_path, raw)
    exact = _load(loader, path, exact=True)
    assert isinstance(exact, str) or "note" in exact.columns
    _same(_load(loader, path, exact=False), exact)


SPRING_ROWS = ["0,0", "100,0.0327", "200,0.0652", "300,0.0979"]


def _spring(*rows, header="force_N,displacement_m"):
    return "\n".join([header, *rows]) + "\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # pandas, told index_col=False, drops an empty last cell from every row if the first row has one
        (_spring(*(row + "," for row in SPRING_ROWS)), "row 2: 3 cells, but the header has 2"),
        (_spring(*SPRING_ROWS[:2], SPRING_ROWS[2] + ",", SPRING_ROWS[3]), "row 4: 3 cells, but the header has 2"),
        (_spring(*SPRING_ROWS, header="force_N,displacement_m,note").replace("\n1", ",a\n1"), "row 3: 2 cells"),
        (_spring(*SPRING_ROWS[:3], '"300","0,0979"'), "row 5, column displacement_m: '0,0979' uses a decimal comma"),
        (
            _spring(*SPRING_ROWS[:2], '"200","0.0652', SPRING_ROWS[3]),
            "row 4: a quoted cell runs past the end of its row",
        ),
        (_spring(*SPRING_ROWS[:3], '"300","0.0979\n"'), "row 5: a quoted cell runs past the end of its row"),
        (_spring(*SPRING_ROWS[:3], '"300"x,0.0979'), "row 5, column force_N: '300x' is not a number"),
        (_spring(*SPRING_ROWS[:3], '300,0.0"9"79'), "row 5, column displacement_m: '0.0\"9\"79' is not a number"),
        (_spring(*SPRING_ROWS, header='"force_N","displacement_m""'), 'the header \'"force_N","displacement_m""\''),
    ],
    ids=[
        "every-row-a-cell-more",
        "one-row-a-cell-more",
        "a-row-a-cell-short",
        "quoted-decimal-comma",
        "quote-left-open",
        "quoted-line-break",
        "after-the-quote",
        "quotes-inside",
        "header-quote-open",
    ],
)
def test_a_file_whose_cells_pandas_splits_otherwise_gets_the_exact_readers_message(tmp_path, text, expected):
    """Rows of more or fewer cells than the header, and quotes that do not wrap a whole cell: pandas' C parser
    would split such a row otherwise than the csv module; the exact reader names the row."""
    message = _load(load_spring_test, _write(tmp_path, text), exact=False)
    assert isinstance(message, str) and expected in message, message
    assert message == _load(load_spring_test, _write(tmp_path, text), exact=True)


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        (b"\xef\xbb\xbf", ": file is empty"),  # a byte-order mark, then nothing
        (b"\xef\xbb\xbfforce_N,displacement_m\n0,0\n100,\xff\n", ", row 3, column displacement_m: not UTF-8 text"),
    ],
    ids=["only-a-bom", "a-bom-then-latin-1"],
)
def test_a_file_with_a_byte_order_mark_is_checked_as_utf_8(tmp_path, raw, expected):
    """After a byte-order mark, an ASCII file is checked in one pass; any other byte is decoded as before."""
    message = _load(load_spring_test, _write(tmp_path, raw), exact=False)
    assert isinstance(message, str) and expected in message, message


def test_quotes_that_the_csv_module_reads_its_own_way_are_read_as_it_does(tmp_path):
    """A doubled quote inside a quoted cell is one quote; a quote inside an unquoted cell is a quote."""
    text = _spring(
        *(f"{row},{note}" for row, note in zip(SPRING_ROWS, ['"a""b",', 'x"y,', '"",""', '"1"2,'], strict=True)),
        header="force_N,displacement_m,note,",
    )
    path = _write(tmp_path, text)
    frame = _load(load_spring_test, path, exact=False)
    assert list(frame["note"]) == ['a"b', 'x"y', "", "12"]
    _same(frame, _load(load_spring_test, path, exact=True))


def test_a_damper_file_with_an_unknown_stroke_and_no_compression_row(tmp_path):
    path = _write(tmp_path, b"stroke,velocity_m_per_s,force_N\nrebound,0.2,153\nbump,0.4,294\nrebound,0.6,436\n")
    with pytest.raises(DataError, match=r"row 3, column stroke: 'bump' is not a stroke"):
        load_damper_test(path)


def test_the_parser_refuses_fewer_rows_than_lines():
    """_parse_plain is told how many lines to read: a parse that yields fewer (a line pandas skipped) fails."""
    raw = b"force_N,displacement_m\n0,0\n1,1\n"
    with pytest.raises(ValueError, match="fewer rows than lines"):
        data._parse_plain(raw, 23, len(raw) - 1, 3, {0: "float64", 1: "float64"}, header=None, names=range(2))


def _large_damper_text(quoted):
    block = "".join(
        f"compression,-{v / 1000:.3f},-{0.7 * v:.1f}\nrebound,{v / 1000:.3f},{0.7 * v:.1f}\n" for v in range(1, 501)
    )
    text = "stroke,velocity_m_per_s,force_N\n" + block + block.replace("rebound,0.5", "rebound,0.6")
    return "".join(_quoted(line) + "\r\n" for line in text.splitlines()) if quoted else text


@pytest.mark.parametrize("quoted", [False, True], ids=["plain", "quoted-crlf"])
def test_a_large_plain_file_is_read_in_two_halves_to_the_same_frame(tmp_path, monkeypatch, quoted):
    """Past 2 x 8 MB (here 2 x 4 kB) the rows are parsed on two threads, in pieces of 2^18 rows (here 100), and
    checked in pieces of 4 MB (here 1 kB): the frame is the one the exact reader makes, with no row lost or doubled
    where the halves and the pieces meet."""
    path = _write(tmp_path, _large_damper_text(quoted))
    exact = _load(load_damper_test, path, exact=True)
    monkeypatch.setattr(data, "_HALF", 4096)
    monkeypatch.setattr(data, "_CHUNK", 100)
    monkeypatch.setattr(data, "_ROWS_PIECE", 1000)
    assert path.stat().st_size > 2 * data._HALF
    _without_the_exact_reader(monkeypatch)
    _same(load_damper_test(path), exact)


@pytest.mark.parametrize(
    ("fault", "expected"),
    [
        (("rebound,0.499,349.3", "rebound,0.499,349.3,"), "row 1999: 4 cells, but the header has 3"),
        (("rebound,0.499,349.3", '"rebound,0.499",349.3'), "row 1999: 2 cells, but the header has 3"),
        (("rebound,0.499,349.3", 'rebound,0.499,"349.3'), "row 1999: a quoted cell runs past the end of its row"),
    ],
    ids=["a-cell-more", "a-quoted-comma", "a-quote-left-open"],
)
def test_a_fault_in_the_last_piece_of_a_large_file_is_named(tmp_path, monkeypatch, fault, expected):
    """The rows are checked piece after piece: a fault in the last piece (here of 1 kB) is found and named."""
    text = _large_damper_text(quoted=False)
    head, _, last = text.rpartition(fault[0])
    path = _write(tmp_path, head + fault[1] + last + "compression,-0.1,-70\n")
    monkeypatch.setattr(data, "_ROWS_PIECE", 1000)
    message = _load(load_damper_test, path, exact=False)
    assert isinstance(message, str) and expected in message, message


def test_pandas_converts_numbers_as_float_does():
    """The fast reader is used only if pandas' C parser rounds as float() does (pandas 3.1 does)."""
    assert data._pandas_reads_floats_exactly()


# --- no "pasted twice" on quantised logs ----------------------------------------------------------


def _spring_log(rows):
    """A slow ramp logged at 0.1 mm and 1 N: each pair of values on many consecutive rows, none pasted."""
    x = np.round(np.linspace(0.0, 0.1, rows), 4)
    force = np.round(3065 * x)
    return "force_N,displacement_m\n" + "".join(f"{f:g},{d:g}\n" for f, d in zip(force, x, strict=True))


def test_a_long_quantised_spring_log_is_not_a_table_pasted_twice(tmp_path):
    """The issue's false warning: every row of the log appears many times, as its resolution makes it."""
    spring = load_spring_test(_write(tmp_path, _spring_log(200_000)))
    assert spring.duplicated(keep=False).all()  # what the former rule took for a table pasted twice
    assert plausibility(spring=spring, k=3065.0) == []


def test_a_long_quantised_damper_log_is_not_a_table_pasted_twice(tmp_path):
    t = np.arange(100_000) / 1000
    v = np.round(0.5 * np.sin(2 * np.pi * 1.2345 * np.sqrt(2) * t), 2)
    v = v[v != 0]
    force = np.round(700 * v, -1)
    rows = "".join(f"{'rebound' if a > 0 else 'compression'},{a:g},{f:g}\n" for a, f in zip(v, force, strict=True))
    damper = load_damper_test(_write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + rows))
    assert damper.duplicated(keep=False).all()
    assert plausibility(damper=damper, c=700.0) == []


@pytest.mark.parametrize("copies", [2, 3, 7])
def test_a_table_pasted_several_times_is_flagged(tmp_path, copies):
    header, _, rows = (ROOT / "data" / "spring_test.csv").read_text().partition("\n")
    path = _write(tmp_path, header + "\n" + rows * copies)
    (warning,) = plausibility(spring=load_spring_test(path))
    times = "twice" if copies == 2 else f"{copies} times"
    assert f"the rows are {copies} copies of the first 13, in order, as if the table were pasted {times}" in warning


def test_a_pasted_table_with_a_row_of_its_own_is_not_flagged(tmp_path):
    """Only copies end to end are flagged: a row measured after the paste makes it a log of its own."""
    header, _, rows = (ROOT / "data" / "spring_test.csv").read_text().partition("\n")
    assert plausibility(spring=load_spring_test(_write(tmp_path, header + "\n" + rows + rows + "150,0.05\n"))) == []


def _frame(rows):
    return pd.DataFrame(rows, columns=["force_N", "displacement_m"], dtype=float)


@pytest.mark.parametrize(("block", "copies"), [(2, 2), (3, 3), (2, 7), (1, 9), (5, 4), (13, 11)], ids=lambda v: str(v))
def test_every_count_of_copies_is_found(block, copies):
    """n = 4, 9, 14, 9, 20, 143 rows: powers of a prime, a prime above the square root, a product of two."""
    rows = [(10.0 * i, 0.01 * i) for i in range(block)]
    (warning,) = plausibility(spring=_frame(rows * copies))
    times = "twice" if copies == 2 else f"{copies} times"
    assert f"the rows are {copies} copies of the first {block}, in order, as if the table were pasted {times}" in (
        warning
    )


def test_rows_that_repeat_only_at_first_are_not_copies():
    """Two halves alike in their first 64 rows, and no further: not a table pasted twice."""
    half = [(10.0 * i, 0.001 * i) for i in range(100)]
    assert plausibility(spring=_frame([*half, *half[:-1], (5.0, 0.05)])) == []


def test_a_block_pasted_within_its_own_copies_is_found_at_its_shortest(tmp_path):
    """12 rows as 4 copies of 3: the warning names the block of 3, not 6."""
    block = ["0,0", "100,0.0327", "200,0.0652"]
    path = _write(tmp_path, "force_N,displacement_m\n" + "\n".join(block * 4) + "\n")
    (warning,) = plausibility(spring=load_spring_test(path))
    assert "the rows are 4 copies of the first 3, in order" in warning


# --- 10^7 rows in under 10 s and 1 GB -------------------------------------------------------------


def _bench():
    spec = importlib.util.spec_from_file_location("bench_loaders", ROOT / "benchmarks" / "bench_loaders.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# A plain large file, and one written every way at once that the loaders read as fast as a plain one (see
# bench_loaders.VARIANTS: a quoted header and cells, CRLF, a byte-order mark, Excel's empty columns): a quote in the
# header or around the cells once sent a file to the exact reader (9.7 s of CPU and 1.9 GB for 10^7 spring rows with
# a quoted header, 2.8 GB for the damper's). That each way alone takes the fast reader is tested above on small
# files (test_a_plain_file_is_read_without_the_exact_reader); the file with all of them is the largest to read.
LARGE = [(kind, variant) for kind in ("spring", "damper") for variant in ("plain", "all")]


@pytest.mark.timing
@pytest.mark.parametrize(("kind", "variant"), LARGE, ids=[f"{kind}-{variant}" for kind, variant in LARGE])
def test_a_loader_reads_ten_million_rows_in_under_10_s_and_1_gb(tmp_path, kind, variant):
    """Each load in a fresh process (its peak memory is the load's, the imports included: the child's own VmHWM,
    not ru_maxrss, which a child started by this process inherits from it)."""
    bench = _bench()
    rows = 10**7
    path = tmp_path / f"{kind}.csv"
    path.write_bytes(bench.file_bytes(kind, rows, **bench.VARIANTS[variant]))
    got = bench.in_fresh_process(kind, path)
    assert got["rows"] == rows
    said = (
        f"{kind}, {variant}: {got['seconds']:.1f} s ({got['cpu_seconds']:.1f} s of CPU), peak {got['peak_mb']:.0f} MB"
    )
    assert got["seconds"] < 10, said
    assert got["peak_mb"] < 1024, said


# --- wide files: a limit on the columns, and no step quadratic in them (the adversarial review's 20,000 columns) ---


def _wide(columns, loader, quoted=False):
    """A bench file of 13 rows whose header has ``columns`` cells: the loader's, then notes ``c0``, ``c1``..."""
    named = ["force_N", "displacement_m"] if loader is load_spring_test else ["stroke", "velocity_m_per_s", "force_N"]
    note = '"a b"' if quoted else "x"  # a quoted cell with a blank: the exact reader
    rows = []
    for i in range(1, 14):
        stroke = "rebound" if i > 6 else "compression"
        sign = 1 if i > 6 else -1
        cells = [str(100 * i), f"0.0{i:02d}"] if loader is load_spring_test else [stroke, f"{sign * 0.1 * i:.1f}"]
        if loader is load_damper_test:
            cells.append(str(sign * 70 * i))
        rows.append(",".join(cells + [note] * (columns - len(named))))
    header = named + [f"c{i}" for i in range(columns - len(named))]
    return ",".join(header) + "\n" + "\n".join(rows) + "\n"


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
@pytest.mark.parametrize("quoted", [False, True], ids=["plain", "quoted"])
def test_a_header_of_more_than_max_columns_is_refused_before_a_row_is_parsed(tmp_path, monkeypatch, loader, quoted):
    """One column over the limit: refused, naming the count and the limit, and no reader of the rows runs (the
    review's file of 20,000 columns took 13 s, most of it in them). Fails if the limit is lost or moved."""
    assert data.MAX_COLUMNS == 1000
    path = _write(tmp_path, _wide(data.MAX_COLUMNS + 1, loader, quoted))

    def no_parse(*args, **kwargs):
        raise AssertionError("the rows were parsed")

    for reader in ("_cells_by_scan", "_cells_by_quoted_scan", "_cells_by_csv", "_parse_plain"):
        monkeypatch.setattr(data, reader, no_parse)
    with pytest.raises(DataError) as err:
        loader(path)
    assert str(err.value) == (
        f"{data._file(path)}, row 1: the header has 1001 columns, more than the 1000 that the loaders read; a bench "
        "test has a few: delete the columns the book does not read"
    )


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
@pytest.mark.parametrize("quoted", [False, True], ids=["plain", "quoted"])
def test_a_header_of_max_columns_loads_every_column(tmp_path, loader, quoted):
    frame = loader(_write(tmp_path, _wide(data.MAX_COLUMNS, loader, quoted)))
    assert frame.shape == (13, data.MAX_COLUMNS) and set(frame["c0"]) == {"a b" if quoted else "x"}


class _Counted(str):
    """A header's name that counts the comparisons made with it."""

    comparisons = 0

    def __eq__(self, other):
        _Counted.comparisons += 1
        return str.__eq__(self, other)

    __hash__ = str.__hash__


@pytest.mark.parametrize(
    ("quantities", "text"),
    [(("force", "displacement"), ()), (("velocity", "force"), ("stroke",))],
    ids=["spring", "damper"],
)
def test_finding_the_columns_compares_each_name_a_bounded_number_of_times(monkeypatch, quantities, text):
    """The duplicate check counted each name in the whole header (list.count): n² comparisons, 4e8 for the
    review's file. Counted here, without a clock: a few per name, not one per pair of names."""
    names = [f"{quantity}_{next(iter(data.UNITS[quantity]))}" for quantity in quantities] + list(text)
    header = [_Counted(f"c{i}") for i in range(data.MAX_COLUMNS - len(names))] + names
    monkeypatch.setattr(_Counted, "comparisons", 0)
    found = data._find_columns("bench.csv", header, quantities, text)
    assert set(found) == set(quantities)
    assert _Counted.comparisons <= 5 * len(header), _Counted.comparisons  # n² would be 10^6


@pytest.mark.timing
@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
@pytest.mark.parametrize("quoted", [False, True], ids=["plain", "quoted"])
def test_a_file_of_max_columns_loads_in_under_3_s(tmp_path, loader, quoted):
    """A generous bound (about 0.3 s here, alone): the review's 20,000 columns, refused now, took 13 s."""
    import time

    path = _write(tmp_path, _wide(data.MAX_COLUMNS, loader, quoted))
    start = time.perf_counter()
    loader(path)
    assert time.perf_counter() - start < 3
