"""Tests of the bench data: the committed files, their descriptor, the generator and the loaders."""

import hashlib
import json
import os
import pathlib
import re
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest
from frictionless import validate

from suspension import data as suspension_data
from suspension import inputs
from suspension.data import UNITS, DataError, load_damper_test, load_spring_test, plausibility
from suspension.inputs import _shown_path as shown  # how a message names a file

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
SPRING = DATA / "spring_test.csv"
DAMPER = DATA / "damper_test.csv"


# --- the committed files ------------------------------------------------------------------------


def _descriptor():
    return json.loads((DATA / "datapackage.json").read_text())


@pytest.mark.parametrize("resource", ["spring_test", "damper_test"])
def test_committed_csv_matches_its_checksum(resource):
    """Any edit of a committed CSV changes its SHA-256 and fails here."""
    (entry,) = [r for r in _descriptor()["resources"] if r["name"] == resource]
    digest = hashlib.sha256((DATA / entry["path"]).read_bytes()).hexdigest()
    assert entry["hash"] == f"sha256:{digest}"


def test_datapackage_is_valid():
    """The Frictionless validator checks the schemas, the constraints and the hashes."""
    report = validate(DATA / "datapackage.json")
    assert report.valid, report.flatten(["rowNumber", "fieldName", "type", "note"])


def test_datapackage_validation_catches_an_edit(tmp_path):
    for name in ("datapackage.json", "spring_test.csv", "damper_test.csv"):
        (tmp_path / name).write_bytes((DATA / name).read_bytes())
    text = (tmp_path / "damper_test.csv").read_text().replace("rebound,", "rebond,", 1)
    (tmp_path / "damper_test.csv").write_text(text)
    report = validate(tmp_path / "datapackage.json")
    assert not report.valid
    assert {"constraint-error", "hash-count"} <= {e[0] for e in report.flatten(["type"])}


def test_reconstruction_is_labelled_as_such():
    assert "RECONSTRUCTION" in _descriptor()["description"]
    assert "not the measurements" in (DATA / "README.md").read_text()


def test_generator_reproduces_the_committed_files(tmp_path):
    subprocess.run([sys.executable, str(DATA / "generate.py"), "--out", str(tmp_path)], check=True)
    for path in (SPRING, DAMPER):
        assert (tmp_path / path.name).read_bytes() == path.read_bytes()


def test_generator_refuses_to_overwrite(tmp_path):
    run = [sys.executable, str(DATA / "generate.py"), "--out", str(tmp_path)]
    subprocess.run(run, check=True)
    (tmp_path / "spring_test.csv").write_text("mine\n")
    result = subprocess.run(run, capture_output=True, text=True)
    assert result.returncode == 1
    assert "not overwritten (use --force)" in result.stderr
    assert (tmp_path / "spring_test.csv").read_text() == "mine\n"
    subprocess.run([*run, "--force"], check=True)
    assert (tmp_path / "spring_test.csv").read_bytes() == SPRING.read_bytes()


def test_committed_files_load():
    spring, damper = load_spring_test(SPRING), load_damper_test(DAMPER)
    assert spring.force_N.min() == 0 and spring.force_N.max() == 300
    assert set(damper.stroke) == {"rebound", "compression"}
    assert damper.force_N.min() <= -400  # compression from about -400 N, as in the paper


# --- the loaders: bad input ---------------------------------------------------------------------

SPRING_OK = "force_N,displacement_m\n0,0.0\n100,0.0327\n200,0.0652\n300,0.0979\n"
DAMPER_OK = (
    "stroke,velocity_m_per_s,force_N\n"
    "compression,-0.2,-82\ncompression,-0.4,-149\ncompression,-0.6,-220\ncompression,-0.8,-286\n"
    "rebound,0.2,153\nrebound,0.4,294\nrebound,0.6,436\nrebound,0.8,568\n"
)


def _write(tmp_path, text, name="bench.csv", raw=None):
    path = tmp_path / name
    path.write_bytes(raw if raw is not None else text.encode())
    return path


SPRING_BAD = [
    ("", "bench.csv: file is empty"),
    ("\n\n", "bench.csv: file is empty"),
    ("force_N,displacement_m\n", "bench.csv: has a header but no data rows"),
    (
        "force_N,displacement_m\n0,0\n100,0.03\n200,0.06\n",
        "bench.csv: 3 data rows; a line fit with a standard error and its test for curvature (a quadratic term) "
        "need at least 4",
    ),
    (
        "force_n,displacement_m\n0,0\n",
        "bench.csv, row 1, column force_n: 'n' is not a unit of force (units are case-sensitive: 'N'?); "
        "the accepted units are N, kN, daN, kgf, lbf, as in 'force_N'",
    ),
    ("force_N,deflection\n0,0\n", "bench.csv, row 1: missing column 'displacement_m' (found 'force_N', 'deflection')"),
    ("force_N,displacement_m\n0,0\n100,abc\n", "bench.csv, row 3, column displacement_m: 'abc' is not a number"),
    ("force_N,displacement_m\n0,0\n,0.03\n", "bench.csv, row 3, column force_N: empty cell, a number is required"),
    ("force_N,displacement_m\n0,0\n100,NaN\n", "bench.csv, row 3, column displacement_m: 'NaN' is not a finite number"),
    ("force_N,displacement_m\n0,0\n100,inf\n", "bench.csv, row 3, column displacement_m: 'inf' is not a finite number"),
    (
        "force_N,displacement_m\n0,0\n100,-Infinity\n",
        "bench.csv, row 3, column displacement_m: '-Infinity' is not a finite number",
    ),
    (
        'force_N,displacement_m\n0,0\n100,"0,0327"\n',
        "bench.csv, row 3, column displacement_m: '0,0327' uses a decimal comma; write '0.0327'",
    ),
    (
        "force_N,displacement_m\n0,0\n100,0,0327\n",
        "bench.csv, row 3: 3 cells, but the header has 2 (a decimal comma "
        "splits a number into two cells: write '.' for decimals)",
    ),
    (
        "force_N;displacement_m\n0;0\n100;0,0327\n",
        "bench.csv, row 1: the header 'force_N;displacement_m' is separated "
        "by ';'; the files are comma-separated, with '.' as the decimal separator",
    ),
    ("force_N,displacement_m\n0,0\n100\n", "bench.csv, row 3: 1 cells, but the header has 2"),
    ("force_N,displacement_m\n0,0\n\n100,0.03\n", "bench.csv, row 3: blank row inside the data"),
    ("force_N,displacement_m\n0,0\n100\n200,0.06\n\n300,0.09\n", "bench.csv, row 3: 1 cells, but the header has 2"),
    # the first bad row is named, whether it is the first row, the last (one character) or before a blank one
    ("force_N,displacement_m\n,\n100,0.03\n", "bench.csv, row 2: blank row inside the data"),
    ("force_N,displacement_m\n0,0\n100,0.03\n200,0.06\n300,0.09\n,", "bench.csv, row 6: blank row inside the data"),
    ("force_N,displacement_m\n0,0\n100\n,\n200,0.06\n", "bench.csv, row 3: 1 cells, but the header has 2"),
    ("force_N,displacement_m\n0,0\n-100,0.03\n", "bench.csv, row 3, column force_N: -100.0 N is negative"),
    ("force_N,displacement_m\n0,0\n100,1_000\n", "bench.csv, row 3, column displacement_m: '1_000' is not a number"),
    ("force_N,displacement_m\n0,0\n100,\u0661\n", "bench.csv, row 3, column displacement_m: '\u0661' is not a number"),
    ("force_N,displacement_m\n0,0\n100,0x1F\n", "bench.csv, row 3, column displacement_m: '0x1F' is not a number"),
    ("force_N,displacement_m\n0,0\n100,1e\n", "bench.csv, row 3, column displacement_m: '1e' is not a number"),
    ("force_N,force_N,displacement_m\n0,0,0\n", "bench.csv, row 1: column 'force_N' appears more than once"),
    # overflow: the cell is a number, but beyond the largest float
    (
        "force_N,displacement_m\n0,0\n100,1e400\n200,0.06\n",
        "bench.csv, row 3, column displacement_m: '1e400' overflows: it is beyond the largest number",
    ),
    (
        "force_kN,displacement_m\n0,0\n1e306,0.03\n0.2,0.06\n",
        "bench.csv, row 3, column force_kN: '1e306' kN overflows when converted to N",
    ),
    # a decimal comma whose fraction lands in an unchecked column: one row, then every row
    (
        "force_N,displacement_m,note\n0,0,start\n100,0,0327\n200,0.0652,\n300,0.0979,\n",
        "bench.csv, row 3, column displacement_m: '0' followed by '0327' in column note looks like the number "
        "0,0327 split by a decimal comma; write 0.0327",
    ),
    (  # two columns split, the later column in the earlier row: the earlier row is named
        "force_N,note,displacement_m,remark\n0,a,0,b\n100,a,0,0327\n200,05,0.06,c\n300,a,0.09,d\n",
        "bench.csv, row 3, column displacement_m: '0' followed by '0327' in column remark looks like the number "
        "0,0327 split by a decimal comma; write 0.0327",
    ),
    (
        "force_N,displacement_m,note\n0,0,000\n100,0,0327\n200,0,0652\n",
        "bench.csv, row 2, column displacement_m: '0' followed by '000' in column note looks like the number 0,000",
    ),
    # files with quotes (split by pandas; the csv module finds the row when a cell count is wrong)
    (
        'force_N,displacement_m\n0,"0"\n100,"0,03",1\n',
        "bench.csv, row 3: 3 cells, but the header has 2 (a decimal comma splits a number into two cells",
    ),
    ('force_N,displacement_m\n"0",0\n\n100,0.03\n', "bench.csv, row 3: blank row inside the data"),
    ('force_N,displacement_m\n"0",0\n"",""\n100,0.03\n', "bench.csv, row 3: blank row inside the data"),
    ('force_N,displacement_m\n"0","0",1\n100,0.03\n', "bench.csv, row 2: 3 cells, but the header has 2 (a decimal"),
    ('force_N,displacement_m\n"0","0"\n"100"\n', "bench.csv, row 3: 1 cells, but the header has 2"),
    ('force_N,displacement_m\n"0"\n"100"\n', "bench.csv, row 2: 1 cells, but the header has 2"),  # every row short
    (  # read as 12 if the line break were dropped
        'force_N,displacement_m\n0,0\n"1\n2",0.03\n',
        "bench.csv, row 3: a quoted cell runs past the end of its row "
        "(a line break inside quotes, or a '\"' left open)",
    ),
    ('force_N,displacement_m\n0,"0\n100,0.03\n', "bench.csv, row 2: a quoted cell runs past the end of its row"),
    ("force_N,displacement_m\n,0.03\n100,0.06\n", "bench.csv, row 2, column force_N: empty cell, a number is required"),
    ("force_N,displacement_m\n0,0\n\xa0\n100,0.03\n", "bench.csv, row 3: blank row inside the data"),
    ("force_N,displacement_m\n0,0\n , \n100,0.03\n", "bench.csv, row 3: blank row inside the data"),
    (
        'force_N,"displacement_m\n0,0\n',
        "bench.csv, row 1: the header 'force_N,\"displacement_m' opens a '\"' that it does not close",
    ),
    # units
    (
        "force_N,displacement_ft\n0,0\n",
        "bench.csv, row 1, column displacement_ft: 'ft' is not a unit of displacement; the accepted units are "
        "m, cm, mm, in, as in 'displacement_m'",
    ),
    (
        "force_N,displacement_inch\n0,0\n",
        "bench.csv, row 1, column displacement_inch: 'inch' is not a unit of displacement; the accepted units are "
        "m, cm, mm, in",
    ),
    (
        "force_N,displacement\n0,0\n",
        "bench.csv, row 1, column displacement: no unit; the accepted units are m, cm, mm, in, as in 'displacement_m'",
    ),
    (
        "force_N,force_kN,displacement_m\n0,0,0\n",
        "bench.csv, row 1: columns 'force_N' and 'force_kN' both hold the force; keep one",
    ),
    (
        "force_N,displacment_mm\n0,0\n",
        "bench.csv, row 1: missing column 'displacement_m' (found 'force_N', 'displacment_mm'); "
        "is 'displacment_mm' meant to be 'displacement_mm'?",
    ),
    (  # a similarity of exactly 0.6 (2 x 3 matching characters of 10) is close enough for a hint
        "for,displacement_m\n0,0\n",
        "bench.csv, row 1: missing column 'force_N' (found 'for', 'displacement_m'); is 'for' meant to be 'force_N'?",
    ),
    (
        "fo_N,displacement_m\n0,0\n",
        "bench.csv, row 1: missing column 'force_N' (found 'fo_N', 'displacement_m'); is 'fo_N' meant to be 'force_N'?",
    ),
    ("force_kN,displacement_mm\n0,0\n-0.1,30\n", "bench.csv, row 3, column force_kN: -0.1 kN is negative"),
]


@pytest.mark.parametrize(("text", "message"), SPRING_BAD, ids=[m.split(": ", 1)[-1][:40] for _, m in SPRING_BAD])
def test_spring_loader_rejects_bad_input(tmp_path, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert message.startswith("bench.csv")
    assert str(err.value).startswith(shown(tmp_path / "bench.csv") + message.removeprefix("bench.csv"))


DAMPER_BAD = [
    (
        DAMPER_OK.replace("rebound,0.4", "Rebound,0.4"),
        "row 7, column stroke: 'Rebound' is not a stroke (use 'rebound' or 'compression'); did you mean 'rebound'?",
    ),
    (DAMPER_OK.replace("rebound,0.4", "bump,0.4"), "row 7, column stroke: 'bump' is not a stroke"),
    (
        DAMPER_OK.replace("rebound,0.4,294", "rebound,0.4,-294"),
        "row 7, column force_N: -294.0 N on a rebound row; rebound forces are positive, compression forces negative",
    ),
    (
        DAMPER_OK.replace("compression,-0.4,-149", "compression,-0.4,149"),
        "row 3, column force_N: 149.0 N on a compression row; compression forces are negative, rebound forces positive",
    ),
    (DAMPER_OK.replace("rebound,0.4", "rebound,-0.4"), "row 7, column velocity_m_per_s: -0.4 m/s on a rebound row"),
    (
        DAMPER_OK.replace("compression,-0.4,-149", "compression,-0.4,0.5"),
        "row 3, column force_N: 0.5 N on a compression row",  # below 1 N, but positive
    ),
    (  # similarity 0.533 with 'compression': a hint from 0.5 on
        DAMPER_OK.replace("compression,-0.4", "comp,-0.4"),
        "row 3, column stroke: 'comp' is not a stroke (use 'rebound' or 'compression'); did you mean 'compression'?",
    ),
    (  # similarity 0.6 with 'stroke': a hint from 0.6 on
        DAMPER_OK.replace("stroke,", "Strk,", 1),
        "row 1: missing column 'stroke' (found 'Strk', 'velocity_m_per_s', 'force_N'); is 'Strk' meant to be 'stroke'?",
    ),
    (
        DAMPER_OK.replace("compression,-0.4", "compression,0.4"),
        "row 3, column velocity_m_per_s: 0.4 m/s on a compression row",
    ),
    (DAMPER_OK.replace("compression,-0.6,-220\n", ""), "3 data rows on the compression stroke; a line fit"),
    (DAMPER_OK.replace("stroke,", "direction,"), "row 1: missing column 'stroke'"),
    (
        DAMPER_OK.replace("velocity_m_per_s", "velocity_m_s"),
        "row 1, column velocity_m_s: 'm_s' is not a unit of velocity; the accepted units are m_per_s, cm_per_s, "
        "mm_per_s, in_per_s ('/' may be written for '_per_'), as in 'velocity_m_per_s'",
    ),
    (DAMPER_OK.replace("-149", "-1,49"), "row 3: 4 cells, but the header has 3 (a decimal comma"),
    (DAMPER_OK.replace("0.6,436", "0.6,"), "row 8, column force_N: empty cell"),
    (DAMPER_OK.replace("rebound,0.4,294", "rebound,0.4"), "row 7: 2 cells, but the header has 3"),
    (
        "stroke,velocity_m_per_s,force_N\ncompression,-0.2,-82\ncompression,-0.4,-149\ncompression,-0.6,-220\n",
        "no rebound rows; the paper's damping coefficient c is the slope of the rebound stroke",
    ),
    (DAMPER_OK.replace("rebound,0.6,436\n", ""), "3 data rows on the rebound stroke; a line fit"),
    (DAMPER_OK.replace("0.6,436", "0.6,1e400"), "row 8, column force_N: '1e400' overflows"),
    (DAMPER_OK.replace("-0.6,-220", "-0.6,-1E+999"), "row 4, column force_N: '-1E+999' overflows"),
    (
        "stroke,velocity_m_per_s,note,force_N\n"
        "compression,-0.2,,-82\ncompression,-0,099,-42\ncompression,-0.6,,-220\n"
        "rebound,0.2,,153\nrebound,0.4,,294\nrebound,0.6,,436\n",
        "row 3, column velocity_m_per_s: '-0' followed by '099' in column note looks like the number -0,099 split "
        "by a decimal comma; write -0.099",
    ),
    (
        "stroke,velocity_m_per_s,force_N,run\n"
        "compression,-0.2,-82,1\ncompression,-0.4,-149,2\ncompression,-0.6,-220,3\n"
        "rebound,0.2,153,4\nrebound,0.4,294,05\nrebound,0.6,436,6\n",
        "row 6, column force_N: '294' followed by '05' in column run looks like the number 294,05 split",
    ),
    (
        "stroke,velocity_mm_per_s,force_N\n"
        "compression,-200,-82\ncompression,-400,-149\ncompression,-600,-220\n"
        "rebound,200,153\nrebound,-400,294\nrebound,600,436\n",
        "row 6, column velocity_mm_per_s: -400.0 mm/s on a rebound row",
    ),
    (
        "stroke,velocity_m_per_s,force_N,velocity_mm/s\nrebound,0.2,153,200\n",
        "row 1: columns 'velocity_m_per_s' and 'velocity_mm/s' both hold the velocity; keep one",
    ),
]


@pytest.mark.parametrize(("text", "message"), DAMPER_BAD, ids=[m[:40] for _, m in DAMPER_BAD])
def test_damper_loader_rejects_bad_input(tmp_path, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_damper_test(path)
    assert str(err.value).startswith(
        f"{shown(path)}, {message}" if message.startswith("row") else f"{shown(path)}: {message}"
    )


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
def test_missing_file(tmp_path, loader):
    with pytest.raises(DataError, match=re.escape(f"{shown(tmp_path / 'nothere.csv')}: file not found")):
        loader(tmp_path / "nothere.csv")


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
def test_directory(tmp_path, loader):
    with pytest.raises(
        DataError, match=f"^{re.escape(shown(tmp_path))}: not a regular file \\(a directory\\), not a CSV"
    ):
        loader(tmp_path)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("force_N,displacement_m\n0,0\n100\n", "row 3: 1 cells, but the header has 2"),
        (
            "force_N,displacement_m\n0,0\n100,0,0327\n",
            "row 3: 3 cells, but the header has 2 (a decimal comma splits a number into two cells: "
            "write '.' for decimals)",
        ),
    ],
    ids=["fewer", "more"],
)
def test_cell_count_message(tmp_path, text, message):
    """Both counts and the row; the decimal-comma hint only when there are more cells than headers."""
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == f"{shown(path)}, {message}"


def test_not_utf8(tmp_path):
    path = _write(tmp_path, "", raw="force_N,displacement_m\n0,0\n100,0.03\xb5\n".encode("latin-1"))
    with pytest.raises(DataError, match="not UTF-8 text"):
        load_spring_test(path)


def test_data_error_is_a_value_error():
    assert issubclass(DataError, ValueError)


# --- the loaders: harmless variants -------------------------------------------------------------


@pytest.mark.parametrize(
    ("loader", "text"), [(load_spring_test, SPRING_OK), (load_damper_test, DAMPER_OK)], ids=["spring", "damper"]
)
@pytest.mark.parametrize(
    "variant",
    [
        lambda b: b"\xef\xbb\xbf" + b,  # UTF-8 byte-order mark (Excel's "CSV UTF-8")
        lambda b: b.replace(b"\n", b"\r\n"),  # CRLF line ends
        lambda b: b + b"\n\n  \n",  # trailing blank lines
        lambda b: b.replace(b",", b", "),  # blanks after the separators
        lambda b: b.rstrip(b"\n"),  # no final newline
        lambda b: b.replace(b"\n", b"\r"),  # CR line ends (classic Mac OS)
        lambda b: b.replace(b",", b"\t , \t"),  # blanks and tabs on both sides of the separators
        lambda b: re.sub(rb"([^,\n]+)", rb'"\1"', b),  # every cell quoted (read by the csv module)
        lambda b: b.replace(b"\n", b"\xc2\xa0\n"),  # a no-break space (U+00A0) ending each row
        lambda b: b.replace(b",", b" \t\x0b\x0c,\x1c\x1d\x1e\x1f"),  # every ASCII blank that str.strip removes
    ],
    ids=["bom", "crlf", "trailing-blank-lines", "blanks", "no-final-newline", "cr", "tabs", "quoted", "nbsp", "ascii"],
)
def test_harmless_variants_load_to_the_same_numbers(tmp_path, loader, text, variant):
    plain = loader(_write(tmp_path, text, "plain.csv"))
    other = loader(_write(tmp_path, "", "variant.csv", raw=variant(text.encode())))
    pd.testing.assert_frame_equal(plain, other)


def test_rows_are_numbered_as_in_the_file():
    df = load_spring_test(SPRING)
    assert df.index[0] == 2 and df.index.name == "row"
    assert np.all(np.diff(df.index) == 1)


def test_rows_of_a_converted_or_quoted_file_are_numbered_as_in_the_file(tmp_path):
    df = load_spring_test(_write(tmp_path, 'force_kN,displacement_mm\n"0","0"\n0.1,32.7\n0.2,65.2\n0.3,97.9\n'))
    assert list(df.index) == [2, 3, 4, 5] and df.index.name == "row"


def test_first_bad_cell_of_a_long_file_is_named(tmp_path):
    """Of many bad cells, the message names the first (in the order of the rows), with its text."""
    rows = ["100,0.0327"] * 100_000
    rows[50_000], rows[80_000] = "100,abc", "100,1e400"
    path = _write(tmp_path, "force_N,displacement_m\n" + "\n".join(rows) + "\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == f"{shown(path)}, row 50002, column displacement_m: 'abc' is not a number"
    rows[50_000] = "100,0.0327"
    path = _write(tmp_path, "force_N,displacement_m\n" + "\n".join(rows) + "\n")
    with pytest.raises(DataError, match="row 80002, column displacement_m: '1e400' overflows"):
        load_spring_test(path)


def test_unit_hint_keeps_the_unit(tmp_path):
    """A misspelt header in mm is meant to be displacement_mm: the hint must never drop the unit to metres."""
    path = _write(tmp_path, "force_N,displacment_mm\n0,0\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert "meant to be 'displacement_mm'?" in str(err.value)
    assert "meant to be 'displacement_m'?" not in str(err.value)


# --- units --------------------------------------------------------------------------------------

# Each accepted header, what is written under it, and the same values written by hand in SI with the factor.
SPRING_UNITS = [
    ("force_N", ["0", "100", "200", "300"], "force_N", [0, 100, 200, 300], None),
    ("force_kN", ["0", "0.1", "0.2", "0.3"], "force_N", [0, 100, 200, 300], 1000.0),
    ("force_daN", ["0", "10", "20.5", "30"], "force_N", [0, 100, 205, 300], 10.0),
    ("force_kgf", ["0", "1", "10", "20"], "force_N", [0, 9.80665, 98.0665, 196.133], 9.80665),
    ("force_lbf", ["0", "1", "2", "10"], "force_N", [0, 4.4482216152605, 8.896443230521, 44.482216152605], None),
    ("displacement_m", ["0", "0.0327", "0.0652", "0.0979"], "displacement_m", [0, 0.0327, 0.0652, 0.0979], None),
    ("displacement_cm", ["0", "3.27", "6.52", "9.79"], "displacement_m", [0, 0.0327, 0.0652, 0.0979], 0.01),
    ("displacement_mm", ["0", "32.7", "65.2", "97.9"], "displacement_m", [0, 0.0327, 0.0652, 0.0979], 0.001),
    ("displacement_in", ["0", "1", "2", "3.5"], "displacement_m", [0, 0.0254, 0.0508, 0.0889], 0.0254),
]
V = np.array([0.2, 0.4, 0.6, 0.8])  # the speeds of the damper cases below, in m/s
IN = np.array([0.127, 0.254, 0.508, 0.762])  # 5, 10, 20 and 30 in/s, in m/s
DAMPER_UNITS = [
    ("velocity_m_per_s", ["-0.2", "-0.4", "-0.6", "-0.8", "0.2", "0.4", "0.6", "0.8"], [*-V, *V], None),
    ("velocity_m/s", ["-0.2", "-0.4", "-0.6", "-0.8", "0.2", "0.4", "0.6", "0.8"], [*-V, *V], 1.0),
    ("velocity_cm_per_s", ["-20", "-40", "-60", "-80", "20", "40", "60", "80"], [*-V, *V], 0.01),
    ("velocity_mm_per_s", ["-200", "-400", "-600", "-800", "200", "400", "600", "800"], [*-V, *V], 0.001),
    ("velocity_mm/s", ["-200", "-400", "-600", "-800", "200", "400", "600", "800"], [*-V, *V], 0.001),
    ("velocity_in_per_s", ["-5", "-10", "-20", "-30", "5", "10", "20", "30"], [*-IN, *IN], 0.0254),
]
LBF = 0.45359237 * 9.80665  # the pound-force: the avoirdupois pound under standard gravity


def _factor(header, factor):
    return LBF if header == "force_lbf" else factor


@pytest.mark.parametrize(
    ("header", "written", "si", "values", "factor"), SPRING_UNITS, ids=[c[0] for c in SPRING_UNITS]
)
def test_spring_units_convert_to_si(tmp_path, header, written, si, values, factor):
    other = "displacement_m" if si == "force_N" else "force_N"
    text = f"{header},{other}\n" + "".join(
        f"{w},{i / 100 if other == 'displacement_m' else i}\n" for i, w in enumerate(written)
    )
    df = load_spring_test(_write(tmp_path, text))
    assert list(df.columns) == [si, other]
    # float(cell) * factor: within three roundings (each under 1.2e-16) of the value written in SI
    np.testing.assert_allclose(df[si].to_numpy(), values, rtol=1e-15, atol=0)
    factor = _factor(header, factor)
    assert df.attrs["conversions"] == ([] if factor is None else [(header, si, factor)])


@pytest.mark.parametrize(("header", "written", "values", "factor"), DAMPER_UNITS, ids=[c[0] for c in DAMPER_UNITS])
def test_damper_units_convert_to_si(tmp_path, header, written, values, factor):
    strokes = ["compression"] * 4 + ["rebound"] * 4
    forces = ["-0.082", "-0.149", "-0.220", "-0.286", "0.153", "0.294", "0.436", "0.568"]
    text = f"stroke,{header},force_kN\n" + "".join(
        f"{s},{w},{f}\n" for s, w, f in zip(strokes, written, forces, strict=True)
    )
    df = load_damper_test(_write(tmp_path, text))
    assert list(df.columns) == ["stroke", "velocity_m_per_s", "force_N"]
    np.testing.assert_allclose(df["velocity_m_per_s"].to_numpy(), values, rtol=1e-15, atol=0)
    forces_n = [-82, -149, -220, -286, 153, 294, 436, 568]
    np.testing.assert_allclose(df["force_N"].to_numpy(), forces_n, rtol=1e-15, atol=0)
    expected = [] if factor is None else [(header, "velocity_m_per_s", factor)]
    assert df.attrs["conversions"] == [*expected, ("force_kN", "force_N", 1000.0)]


def test_every_unit_is_tested():
    """A unit added to the table needs a case above, with its values written by hand in SI."""
    tested = {c[0] for c in SPRING_UNITS} | {c[0] for c in DAMPER_UNITS}
    assert {f"{quantity}_{unit}" for quantity, units in UNITS.items() for unit in units} <= tested


def test_attrs_of_the_committed_files():
    for loader, path in ((load_spring_test, SPRING), (load_damper_test, DAMPER)):
        df = loader(path)
        assert df.attrs["path"] == str(path)
        assert df.attrs["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
        assert df.attrs["conversions"] == []


def test_sha256_is_of_the_bytes_read(tmp_path):
    raw = b"\xef\xbb\xbf" + SPRING_OK.replace("\n", "\r\n").encode() + b"\r\n\r\n"
    df = load_spring_test(_write(tmp_path, "", raw=raw))
    assert df.attrs["sha256"] == hashlib.sha256(raw).hexdigest()


# --- the record of the read ---------------------------------------------------------------------


def test_a_load_is_recorded(tmp_path, monkeypatch):
    log = tmp_path / "inputs.jsonl"
    monkeypatch.setenv(inputs.LOG_VARIABLE, str(log))
    load_spring_test(SPRING)
    load_damper_test(DAMPER)
    with pytest.raises(DataError):
        load_spring_test(_write(tmp_path, "force_N,displacement_m\n0,abc\n"))
    records = [json.loads(line) for line in log.read_text().splitlines()]
    assert records == [
        {"file": str(SPRING.resolve()), "sha256": inputs.sha256(SPRING)},
        {"file": str(DAMPER.resolve()), "sha256": inputs.sha256(DAMPER)},
    ]


def test_no_record_without_the_variable(tmp_path, monkeypatch):
    monkeypatch.delenv(inputs.LOG_VARIABLE, raising=False)
    monkeypatch.chdir(tmp_path)
    load_spring_test(SPRING)
    assert os.listdir(tmp_path) == []


# --- the damper's strokes, the extra columns ----------------------------------------------------


def test_a_rebound_only_damper_file_loads(tmp_path):
    text = "stroke,velocity_m_per_s,force_N\nrebound,0.2,153\nrebound,0.4,294\nrebound,0.6,436\nrebound,0.8,568\n"
    df = load_damper_test(_write(tmp_path, text))
    assert list(df.stroke) == ["rebound"] * 4 and not (df.stroke == "compression").any()
    assert list(df.index) == [2, 3, 4, 5]


@pytest.mark.parametrize(
    ("loader", "text"),
    [
        (load_spring_test, "force_N,displacement_m,run\n0,0,1\n100,0.0327,2\n200,0.0652,3\n300,0.0979,10\n"),
        (load_spring_test, "displacement_m,force_N,run\n0,0,0\n0.01,100,1\n0.02,200,2\n0.03,300,3\n"),
        (load_spring_test, "force_N,displacement_m,note\n0,0,start\n100,0.0327,\n200,0.0652,0.03\n300,0.1,x\n"),
        (
            load_damper_test,
            "stroke,velocity_m_per_s,force_N,run\n"
            "compression,-0.2,-82,1\ncompression,-0.4,-149,2\ncompression,-0.6,-220,3\ncompression,-0.8,-286,4\n"
            "rebound,0.2,153,5\nrebound,0.4,294,6\nrebound,0.6,436,7\nrebound,0.8,568,10\n",
        ),
    ],
    ids=["run-numbers", "run-numbers-after-integers", "notes", "damper-run-numbers"],
)
def test_an_integer_extra_column_is_not_a_decimal_comma(tmp_path, loader, text):
    """A run number after an integer cell is not the fraction of a split number: only a leading zero is."""
    df = loader(_write(tmp_path, text))
    extra = df.columns[-1]
    assert extra in ("run", "note")
    assert list(df[extra]) == [line.rsplit(",", 1)[1] for line in text.strip().split("\n")[1:]]


# --- plausibility -------------------------------------------------------------------------------


def test_millimetres_under_a_metre_header_are_refused_naming_the_slip(tmp_path):
    """97.9 'm' is no bench deflection: the loader refuses it, with the likely slip (it was a warning only)."""
    path = _write(tmp_path, "force_N,displacement_m\n0,0\n100,32.7\n200,65.2\n300,97.9\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == (
        f"{shown(path)}, row 3, column displacement_m: 32.7 m is over 1 m, more than any bench deflects a vehicle's "
        "suspension spring: are the deflections in mm under the header 'displacement_m'? Use 'displacement_mm'"
    )


def test_plausibility_flags_millimetres_under_a_metre_header():
    """A frame of millimetres under a metre header (the loader refuses such a file; plausibility still reads)."""
    spring = _spring_frame([0.0, 100.0, 200.0, 300.0], [0.0, 32.7, 65.2, 97.9])
    spring.attrs["path"] = "mm.csv"
    spring.index = pd.RangeIndex(2, 6, name="row")
    k = np.polyfit(spring.displacement_m, spring.force_N, 1)[0]
    rate, deflection = plausibility(spring=spring, k=k)
    assert rate.startswith("'mm.csv': k = 3.07 N/m is below 1000 N/m")
    # Both readings, deflections in mm first: 97.9 m is no deflection, so the metres are the likely mistake.
    assert rate.endswith(
        ": are the deflections in mm under the header 'displacement_m'? Use 'displacement_mm'; "
        "or are the loads in kN under the header 'force_N'? Use 'force_kN'"
    )
    assert deflection.startswith("'mm.csv', row 5, column displacement_m: a deflection of 97.9 m is over 0.5 m")
    assert deflection.endswith("Use 'displacement_mm'")


def test_metres_under_a_millimetre_header_are_refused_naming_the_slip(tmp_path):
    path = _write(tmp_path, "force_N,displacement_mm\n0,0\n100,0.0327\n200,0.0652\n300,0.0979\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 5, column displacement_mm: the largest deflection, 0.0979 mm (9.79e-05 m), is under 0.001 m: "
        "a spring test deflects a suspension spring by millimetres at least: are the deflections in m under the "
        "header 'displacement_mm'? Use 'displacement_m'"
    )


def test_plausibility_flags_metres_under_a_millimetre_header():
    spring = _spring_frame([0.0, 100.0, 200.0, 300.0], [0.0, 0.0327e-3, 0.0652e-3, 0.0979e-3])
    spring.attrs.update(path="m.csv", conversions=[("displacement_mm", "displacement_m", 1e-3)])
    k = np.polyfit(spring.displacement_m, spring.force_N, 1)[0]
    (rate,) = plausibility(spring=spring, k=k)
    assert rate.startswith("'m.csv': k = 3.07e+06 N/m is above 1e+06 N/m")
    assert rate.endswith("are the deflections in m under the header 'displacement_mm'? Use 'displacement_m'")


def test_millimetres_per_second_under_a_metre_header_are_refused_naming_the_slip(tmp_path):
    text = DAMPER_OK
    for v in ("0.2", "0.4", "0.6", "0.8"):
        text = text.replace(f"{v},", f"{float(v) * 1000:.0f},")
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_damper_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 2, column velocity_m_per_s: -200.0 m/s is below -20 m/s, faster than any damper dyno drives a "
        f"piston: {IN_MM_PER_S}"
    )


def test_plausibility_flags_millimetres_per_second_under_a_metre_header(tmp_path):
    """A frame of mm/s under an m/s header (the loader refuses such a file; plausibility still reads)."""
    damper = load_damper_test(_write(tmp_path, DAMPER_OK))
    damper["velocity_m_per_s"] *= 1000
    path = damper.attrs["path"]
    compression, speed = plausibility(damper=damper)
    assert speed.startswith(f"{shown(path)}, row 5, column velocity_m_per_s: a piston speed of 800 m/s is over 10 m/s")
    assert speed.endswith("Use 'velocity_mm_per_s'")
    # the compression coefficient, fitted by plausibility itself, is 1000 times too small as well
    assert compression.startswith(f"{shown(path)}: the compression coefficient c = 0.342 N s/m is below 10 N s/m")
    assert compression.endswith(f"{IN_MM_PER_S}; or {IN_KN}")


def test_a_damper_file_of_strokes_alone_names_the_missing_column_without_a_hint(tmp_path):
    path = _write(tmp_path, "stroke\nrebound\nrebound\n")
    with pytest.raises(DataError) as err:
        load_damper_test(path)
    assert str(err.value) == f"{shown(path)}, row 1: missing column 'velocity_m_per_s' (found 'stroke')"


def _spring_frame(force, displacement):
    return pd.DataFrame({"force_N": force, "displacement_m": displacement})


KN_FIRST = "are the loads in kN under the header 'force_N'? Use 'force_kN'; or are the deflections in mm"
MM_FIRST = "are the deflections in mm under the header 'displacement_m'? Use 'displacement_mm'; or are the loads in kN"


@pytest.mark.parametrize(
    ("force", "deflection", "first"),
    [(49.9, 0.5, KN_FIRST), (50.0, 0.5, MM_FIRST), (50.5, 0.5, MM_FIRST), (49.9, 0.5 + 1e-12, MM_FIRST)],
)
def test_a_soft_spring_names_the_kilonewton_reading_first_below_50_newtons_and_within_the_travel(
    force, deflection, first
):
    """Loads below 50 N with deflections up to 0.5 m (both plausible in metres): kN is the likelier mistake."""
    warnings = plausibility(spring=_spring_frame([0.0, force], [0.0, deflection]), k=3.0)
    assert first in warnings[0]
    assert len(warnings) == (1 if deflection <= 0.5 else 2)  # 0.5 m itself is within the travel


def _damper_frame(speed):
    return pd.DataFrame({"stroke": ["rebound"] * 2, "velocity_m_per_s": [0.5, speed], "force_N": [1.0, 2.0]})


IN_KN = "are the forces in kN under the header 'force_N'? Use 'force_kN'"
IN_MM_PER_S = "are the speeds in mm/s under the header 'velocity_m_per_s'? Use 'velocity_mm_per_s'"


def test_a_soft_damper_names_the_millimetre_per_second_reading_first_beyond_10_metres_per_second():
    """Up to 10 m/s the speeds can be m/s: kN comes first; beyond, mm/s comes first, with a warning of its own."""
    (at_limit,) = plausibility(damper=_damper_frame(10.0), c=1.0)
    assert at_limit.endswith(f"{IN_KN}; or {IN_MM_PER_S}")
    rate, speed = plausibility(damper=_damper_frame(10.5), c=1.0)
    assert rate.endswith(f"{IN_MM_PER_S}; or {IN_KN}")
    assert speed.startswith("the damper test, row 1, column velocity_m_per_s: a piston speed of 10.5 m/s is over 10")


def test_two_equal_rows_are_flagged_as_pasted_twice():
    (warning,) = plausibility(spring=_spring_frame([10.0, 10.0], [0.1, 0.1]))
    assert warning.startswith("the spring test: every data row appears at least twice (1 of the 2 rows repeat")
    assert plausibility(spring=_spring_frame([10.0], [0.1])) == []
    assert plausibility(spring=_spring_frame([10.0, 20.0], [0.1, 0.2])) == []


def test_plausibility_passes_the_committed_files():
    spring, damper = load_spring_test(SPRING), load_damper_test(DAMPER)
    k = np.polyfit(spring.displacement_m, spring.force_N, 1)[0]
    rebound = damper[damper.stroke == "rebound"]
    c = np.polyfit(rebound.velocity_m_per_s, rebound.force_N, 1)[0]
    assert 690 < c < 705  # about 698 N s/m
    assert plausibility(spring=spring, damper=damper, k=k) == []
    assert plausibility(spring=spring, damper=damper, k=k, c=c) == []
    assert plausibility(k=3065.0) == []
    assert plausibility() == []


@pytest.mark.parametrize(("k", "flagged"), [(999.0, True), (1e3, False), (1e6, False), (1.01e6, True)])
def test_plausibility_limits(k, flagged):
    assert bool(plausibility(k=k)) == flagged


# --- speed --------------------------------------------------------------------------------------

ROWS = 10**6


def _best_of_2(fn):
    best = np.inf
    for _ in range(2):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


# 1000 distinct valid rows, repeated to a million.
SPRING_BLOCK = "force_N,displacement_m\n", "".join(f"{f / 10:.1f},{f / 30650:.6f}\n" for f in range(1000))
DAMPER_BLOCK = (
    "stroke,velocity_m_per_s,force_N\n",
    "".join(
        f"compression,-{v / 1000:.3f},-{0.7 * v:.1f}\nrebound,{v / 1000:.3f},{0.7 * v:.1f}\n" for v in range(1, 501)
    ),
)


@pytest.mark.timing
@pytest.mark.parametrize(
    ("loader", "block"), [(load_spring_test, SPRING_BLOCK), (load_damper_test, DAMPER_BLOCK)], ids=["spring", "damper"]
)
def test_a_loader_reads_a_million_rows_in_under_2_s(tmp_path, loader, block):
    header, rows = block
    path = _write(tmp_path, header + rows * (ROWS // 1000))
    seconds, df = _best_of_2(lambda: loader(path))
    assert len(df) == ROWS and df.index[-1] == ROWS + 1
    assert seconds < 2, f"{loader.__name__} took {seconds:.2f} s for {ROWS} rows"


# --- the reviewer's bench files -----------------------------------------------------------------


def _rejects(tmp_path, loader, text):
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        loader(path)
    return path, str(err.value)


def test_min_rows_is_what_the_curvature_test_needs():
    """A line with a standard error needs 3 points; its curvature test (a quadratic term) needs 4 at 3 distinct x."""
    from suspension import data

    assert data.MIN_ROWS == 4


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "force_N,displacement_m\n100,0.03\n100,0.03\n100,0.03\n100,0.03\n",
            "column displacement_m: x is constant (0.03 m in every row); a line fit with a standard error and its "
            "test for curvature (a quadratic term) need at least 3 distinct values",
        ),
        (
            "force_N,displacement_mm\n0,0\n100,30\n0,0\n100,30\n",
            "column displacement_mm: only 2 distinct values (0.0 and 30.0 mm); a line fit with a standard error and "
            "its test for curvature (a quadratic term) need at least 3 distinct values",
        ),
    ],
    ids=["constant", "two-values"],
)
def test_spring_file_needs_three_distinct_displacements(tmp_path, text, message):
    path, error = _rejects(tmp_path, load_spring_test, text)
    assert error == f"{shown(path)}, {message}"


def test_three_distinct_displacements_in_four_rows_load(tmp_path):
    df = load_spring_test(_write(tmp_path, "force_N,displacement_m\n0,0\n100,0.03\n100,0.03\n200,0.06\n"))
    assert len(df) == 4


TWO_SPEEDS = {
    "rebound": "rebound,0.2,153\nrebound,0.6,436\nrebound,0.2,150\nrebound,0.6,440\n",
    "compression": "compression,-0.2,-82\ncompression,-0.6,-220\ncompression,-0.2,-80\ncompression,-0.6,-222\n",
}


@pytest.mark.parametrize(
    ("stroke", "message"),
    [
        ("rebound", "column velocity_m_per_s on the rebound stroke: only 2 distinct values (0.2 and 0.6 m/s)"),
        (
            "compression",
            "column velocity_m_per_s on the compression stroke: only 2 distinct values (-0.6 and -0.2 m/s)",
        ),
    ],
)
def test_damper_stroke_needs_three_distinct_velocities(tmp_path, stroke, message):
    """Four rows, but at two speeds: the other stroke is fine, and the stroke at fault is named."""
    strokes = DAMPER_OK.split("\n", 1)[1].splitlines(keepends=True)
    other = "".join(line for line in strokes if not line.startswith(stroke))
    path, error = _rejects(tmp_path, load_damper_test, DAMPER_OK.split("\n", 1)[0] + "\n" + other + TWO_SPEEDS[stroke])
    assert error == (
        f"{shown(path)}"
        f", {message}; a line fit with a standard error and its test for curvature (a quadratic term) need at "
        "least 3 distinct values"
    )


def test_damper_stroke_with_constant_velocity(tmp_path):
    text = "stroke,velocity_mm/s,force_N\n" + "rebound,200,150\n" * 3 + "rebound,200,155\n"
    path, error = _rejects(tmp_path, load_damper_test, text)
    assert error.startswith(
        f"{shown(path)}, column velocity_mm/s on the rebound stroke: x is constant (200.0 mm/s in every row); "
    )


@pytest.mark.parametrize(
    ("cell", "dot", "plain"),
    [("1,000", "1.000", "1000"), ("12,500", "12.500", "12500"), ("-1,000", "-1.000", "-1000")],
)
def test_a_comma_before_three_digits_is_named_both_ways(tmp_path, cell, dot, plain):
    """'1,000' is 1 (decimal comma) or 1000 (thousands separator): the message names both and chooses neither."""
    text = f'force_N,displacement_m\n0,0\n"{cell}",0.03\n200,0.06\n300,0.09\n'
    path, error = _rejects(tmp_path, load_spring_test, text)
    assert error == (
        f"{shown(path)}, row 3, column force_N: {cell!r} has a comma that is either a decimal comma or a thousands "
        f"separator; write {dot!r} (if a decimal comma) or {plain!r} (if a thousands separator)"
    )


@pytest.mark.parametrize("cell", ["0,049", "1,5", "12,5000", "1234,567"])
def test_other_decimal_commas_keep_their_message(tmp_path, cell):
    text = f'force_N,displacement_m\n0,0\n100,"{cell}"\n200,0.06\n300,0.09\n'
    path, error = _rejects(tmp_path, load_spring_test, text)
    dot = cell.replace(",", ".")
    assert error == f"{shown(path)}, row 3, column displacement_m: {cell!r} uses a decimal comma; write {dot!r}"


def test_a_split_number_with_three_digits_is_named_both_ways(tmp_path):
    """'1,000' unquoted lines up when an unchecked column follows: the split is named both ways too."""
    text = "force_N,note,displacement_m\n0,,0\n1,000,0.03\n200,,0.06\n300,,0.09\n"
    path, error = _rejects(tmp_path, load_spring_test, text)
    assert error == (
        f"{shown(path)}, row 3, column force_N: '1' followed by '000' in column note looks like the number 1,000 "
        "split by a comma that is either a decimal comma or a thousands separator; write 1.000 (if a decimal comma) "
        "or 1000 (if a thousands separator)"
    )


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
def test_a_tab_separated_file_is_named_as_such(tmp_path, loader):
    text = (SPRING_OK if loader is load_spring_test else DAMPER_OK).replace(",", "\t")
    path, error = _rejects(tmp_path, loader, text)
    header = text.partition("\n")[0]
    assert error == (
        f"{shown(path)}"
        f", row 1: the header {header!r} is separated by tabs; the files are comma-separated, with '.' as the "
        "decimal separator"
    )


def _damper_c(damper):
    rebound = damper[damper.stroke == "rebound"]
    return np.polyfit(rebound.velocity_m_per_s, rebound.force_N, 1)[0]


def test_plausibility_flags_a_damper_in_kilonewtons_under_a_newton_header(tmp_path):
    lines = DAMPER.read_text().splitlines()
    in_kn = [lines[0]] + [f"{s},{v},{float(f) / 1000:.3f}" for s, v, f in (line.split(",") for line in lines[1:])]
    path = _write(tmp_path, "\n".join(in_kn) + "\n")
    damper = load_damper_test(path)
    c = _damper_c(damper)
    warning, compression = plausibility(damper=damper, c=c)
    hints = (
        "softer than any vehicle damper: are the forces in kN under the header 'force_N'? Use 'force_kN'; or are the "
        "speeds in mm/s under the header 'velocity_m_per_s'? Use 'velocity_mm_per_s'"
    )
    assert warning == f"{shown(path)}: c = 0.698 N s/m is below 10 N s/m, {hints}"
    assert compression == f"{shown(path)}: the compression coefficient c = 0.336 N s/m is below 10 N s/m, {hints}"


def test_plausibility_damping_limits():
    from suspension.data import DAMPING_RANGE

    assert DAMPING_RANGE == (10.0, 1e5)
    assert [bool(plausibility(c=c)) for c in (9.9, 10.0, 1e5, 1.01e5)] == [True, False, False, True]
    (high,) = plausibility(c=2e5)
    assert high.startswith("the damper test: c = 2e+05 N s/m is above 100000 N s/m")
    assert high.endswith("check the units of 'force_N' and 'velocity_m_per_s'")


def test_plausibility_flags_metres_per_second_under_a_millimetre_per_second_header(tmp_path):
    """The committed damper file with its speeds labelled mm/s: c comes out 1000 times too high."""
    lines = DAMPER.read_text().splitlines()
    path = _write(tmp_path, "\n".join([lines[0].replace("velocity_m_per_s", "velocity_mm_per_s"), *lines[1:]]) + "\n")
    damper = load_damper_test(path)
    rebound, compression = [w for w in plausibility(damper=damper, c=_damper_c(damper)) if "N s/m is above" in w]
    for warning in (rebound, compression):
        assert warning.endswith("are the speeds in m/s under the header 'velocity_mm_per_s'? Use 'velocity_m_per_s'")
    assert rebound.startswith(f"{shown(path)}: c = 6.98e+05 N s/m is above 100000 N s/m")
    assert compression.startswith(
        f"{shown(path)}: the compression coefficient c = 3.36e+05 N s/m is above 100000 N s/m"
    )


def test_plausibility_flags_a_spring_in_kilonewtons_under_a_newton_header_kn_first(tmp_path):
    """Plausible deflections (metres) under loads of a few newtons: the loads in kN are the likelier mistake."""
    lines = SPRING.read_text().splitlines()
    in_kn = [lines[0]] + [f"{float(f) / 1000:.3f},{x}" for f, x in (line.split(",") for line in lines[1:])]
    path = _write(tmp_path, "\n".join(in_kn) + "\n")
    spring = load_spring_test(path)
    k = np.polyfit(spring.displacement_m, spring.force_N, 1)[0]
    (rate,) = plausibility(spring=spring, k=k)
    assert rate == (
        f"{shown(path)}"
        ": k = 3.07 N/m is below 1000 N/m, softer than any vehicle suspension spring: are the loads in kN "
        "under the header 'force_N'? Use 'force_kN'; or are the deflections in mm under the header "
        "'displacement_m'? Use 'displacement_mm'"
    )


def test_plausibility_of_a_soft_spring_names_the_kilonewton_reading_alone_under_a_millimetre_header(tmp_path):
    path = _write(tmp_path, "force_N,displacement_mm\n0,0\n0.1,32.7\n0.2,65.2\n0.3,97.9\n")
    spring = load_spring_test(path)
    k = np.polyfit(spring.displacement_m, spring.force_N, 1)[0]
    (rate,) = plausibility(spring=spring, k=k)
    assert rate.startswith(f"{shown(path)}: k = 3.07 N/m")
    assert rate.endswith(": are the loads in kN under the header 'force_N'? Use 'force_kN'")


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
def test_plausibility_flags_a_table_pasted_twice(tmp_path, loader):
    committed = SPRING if loader is load_spring_test else DAMPER
    header, _, rows = committed.read_text().partition("\n")
    path = _write(tmp_path, header + "\n" + rows + rows)
    frame = loader(path)
    n = len(rows.splitlines())
    (warning,) = plausibility(**{"spring" if loader is load_spring_test else "damper": frame})
    assert warning.startswith(
        f"{shown(path)}: every data row appears at least twice ({n} of the {2 * n} rows repeat an earlier row)"
    )


def test_plausibility_accepts_some_repeated_measurements(tmp_path):
    """Repeating some points is legitimate; only a file with every row repeated is flagged."""
    text = SPRING_OK + "100,0.0327\n200,0.0652\n300,0.0979\n"  # all but the first row twice
    assert plausibility(spring=load_spring_test(_write(tmp_path, text))) == []


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("rebound,0.2,153", "rebound,0.0,153", "rebound (extension) velocities are positive"),
        ("compression,-0.2,-82", "compression,0.0,-82", "compression velocities are negative"),
    ],
)
def test_a_stroke_at_zero_velocity_is_refused(tmp_path, old, new, message):
    """The sign convention is strict for velocities: a row at 0 m/s belongs to neither stroke."""
    _, error = _rejects(tmp_path, load_damper_test, DAMPER_OK.replace(old, new))
    assert message in error


@pytest.mark.parametrize(
    ("old", "new"), [("rebound,0.2,153", "rebound,0.2,0"), ("compression,-0.2,-82", "compression,-0.2,0")]
)
def test_a_force_of_zero_is_allowed_in_either_stroke(tmp_path, old, new):
    """A force of 0 N (a damper that does not yet resist) has either sign: the rule is f >= 0, f <= 0."""
    damper = load_damper_test(_write(tmp_path, DAMPER_OK.replace(old, new)))
    assert (damper["force_N"] == 0).sum() == 1


# --- a long cell is quoted cut, saying how long it was ---------------------------------------------


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("force_N,displacement_m\n0,0\n{cell},0.01\n20,0.02\n30,0.03\n", "is not a number"),
        ('force_N,displacement_m\n0,0\n"{cell}1",0.01\n20,0.02\n30,0.03\n', "uses a decimal comma"),
        ("stroke,velocity_m_per_s,force_N\n{cell},0.1,10\n", "is not a stroke"),
        ("force_N,displacement_m,,\n0,0,,{cell}\n", "lies in a column without a name"),
    ],
)
def test_a_cell_of_100000_characters_is_quoted_cut_to_60(tmp_path, text, what):
    """The reviewer's 100,000-character cell, quoted in full. Fails if a message quotes a cell uncut."""
    from suspension import data

    cell = "x" * 100_000 if "decimal" not in what else "1" * 99_998 + ","
    path = tmp_path / "long.csv"
    path.write_text(text.format(cell=cell))
    loader = load_damper_test if text.startswith("stroke") else load_spring_test
    with pytest.raises(DataError) as err:
        loader(path)
    message = str(err.value)
    assert what in message and len(message) < 400
    assert f"{cell[: data.SHOWN]!r}... ({len(cell) + (what == 'uses a decimal comma')} characters)" in message


def test_a_cell_of_60_characters_is_quoted_whole(tmp_path):
    """At the limit the cell is quoted as it is: fails if the cut comes a character early."""
    from suspension import data

    cell = "y" * data.SHOWN
    path = tmp_path / "sixty.csv"
    path.write_text(f"force_N,displacement_m\n0,0\n{cell},0.01\n20,0.02\n30,0.03\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == f"{shown(path)}, row 3, column force_N: {cell!r} is not a number"


def test_a_long_header_is_quoted_cut(tmp_path):
    path = tmp_path / "header.csv"
    path.write_text("force_N;" + "z" * 5000 + "\n0;0\n")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert "... (5008 characters) is separated by ';'" in str(err.value) and len(str(err.value)) < 300


# --- hard limits on the numbers (the reviewer's absurd magnitudes, accepted silently) -------------


def _spring_file(tmp_path, forces, displacements, header="force_N,displacement_m"):
    rows = "".join(f"{f!r},{x!r}\n" for f, x in zip(forces, displacements, strict=True))
    return _write(tmp_path, f"{header}\n{rows}")


def _damper_file(tmp_path, rebound, compression=(), header="stroke,velocity_m_per_s,force_N"):
    rows = [f"rebound,{v!r},{f!r}" for v, f in rebound] + [f"compression,{v!r},{f!r}" for v, f in compression]
    return _write(tmp_path, header + "\n" + "\n".join(rows) + "\n")


REBOUND = [(0.1, 70.0), (0.2, 140.0), (0.3, 210.0), (0.4, 280.0)]


def test_the_hard_limits_are_stated_and_lie_beyond_the_plausible_bounds():
    assert suspension_data.DEFLECTION_LIMITS == (1e-3, 1.0) and suspension_data.SPEED_LIMITS == (1e-3, 20.0)
    assert suspension_data.MAX_FORCE == 1e6
    assert (
        suspension_data.DEFLECTION_LIMITS[1] > suspension_data.MAX_DEFLECTION
        and suspension_data.SPEED_LIMITS[1] > suspension_data.MAX_PISTON_SPEED
    )


def test_forces_of_1e300_over_deflections_of_1e303_are_refused(tmp_path):
    """The reviewer's file: k = 1000 N/m, and a page of zeros ('the spring test reached 0.00 mm')."""
    path = _spring_file(tmp_path, [1e-300, 2e-300, 3e-300, 4e-300], [1e-303, 2e-303, 3e-303, 4e-303])
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 5, column displacement_m: the largest deflection, 4e-303 m, is under 0.001 m: a spring test "
        "deflects a suspension spring by millimetres at least: check the file's numbers and the unit of "
        "'displacement_m'"
    )


def test_subnormal_displacements_are_refused(tmp_path):
    path = _spring_file(tmp_path, [0.0, 10.0, 20.0, 30.0], [0.0, 1e-313, 2e-313, 3e-313])
    with pytest.raises(DataError, match=r"row 5, column displacement_m: the largest deflection, 3e-313 m, is under"):
        load_spring_test(path)


@pytest.mark.parametrize(("largest", "refused"), [(1e-3, False), (0.999e-3, True), (1.0, False), (1.0000001, True)])
def test_the_deflection_limits_are_inclusive(tmp_path, largest, refused):
    """Fails if a limit moves, or becomes exclusive."""
    path = _spring_file(tmp_path, [0.0, 10.0, 20.0, 30.0], [0.0, largest / 3, largest / 2, largest])
    if refused:
        with pytest.raises(DataError, match=rf"row 5, column displacement_m: .*{largest!r} m"):
            load_spring_test(path)
    else:
        assert load_spring_test(path)["displacement_m"].max() == largest


def test_a_deflection_over_1_m_in_another_unit_is_named_in_both_units(tmp_path):
    path = _spring_file(tmp_path, [0.0, 10.0, 20.0, 30.0], [0.0, 500.0, 1500.0, 900.0], "force_N,displacement_mm")
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value) == (
        f"{shown(path)}, row 4, column displacement_mm: 1500.0 mm (1.5 m) is over 1 m, more than any bench deflects a "
        "vehicle's suspension spring: check the unit of 'displacement_mm'"
    )


@pytest.mark.parametrize(("force", "refused"), [(1e6, False), (1.000001e6, True)])
def test_a_spring_force_over_1_mn_is_refused(tmp_path, force, refused):
    path = _spring_file(tmp_path, [0.0, force / 3, force / 2, force], [0.0, 0.01, 0.02, 0.03])
    if refused:
        with pytest.raises(DataError) as err:
            load_spring_test(path)
        assert str(err.value) == (
            f"{shown(path)}, row 5, column force_N: {force!r} N is over 1e+06 N, more than any bench loads a vehicle's "
            "suspension spring or damper: check the unit of 'force_N'"
        )
    else:
        assert load_spring_test(path)["force_N"].max() == force


def test_newtons_under_a_kilonewton_header_are_named_as_the_slip(tmp_path):
    path = _spring_file(tmp_path, [0.0, 1000.0, 2000.0, 3000.0], [0.0, 0.01, 0.02, 0.03], "force_kN,displacement_m")
    with pytest.raises(DataError, match=r"2000\.0 kN \(2e\+06 N\) is over .* Use 'force_N'$"):
        load_spring_test(path)


def test_a_piston_speed_of_5e300_is_refused_not_warned_of(tmp_path):
    """The reviewer's 5.5e300 m/s, which gave only a warning suggesting mm/s."""
    path = _damper_file(tmp_path, [*REBOUND[:3], (5.5e300, 300.0)])
    with pytest.raises(DataError) as err:
        load_damper_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 5, column velocity_m_per_s: 5.5e+300 m/s is over 20 m/s, faster than any damper dyno drives a "
        "piston: are the speeds in mm/s under the header 'velocity_m_per_s'? Use 'velocity_mm_per_s'"
    )


@pytest.mark.parametrize(("speed", "refused"), [(20.0, False), (20.000001, True)])
def test_the_speed_limit_is_inclusive_on_either_stroke(tmp_path, speed, refused):
    compression = [(-0.1, -30.0), (-0.2, -60.0), (-0.3, -90.0), (-speed, -120.0)]
    path = _damper_file(tmp_path, REBOUND, compression)
    if refused:
        with pytest.raises(DataError, match=rf"row 9, column velocity_m_per_s: {-speed!r} m/s is below -20 m/s"):
            load_damper_test(path)
    else:
        assert load_damper_test(path)["velocity_m_per_s"].min() == -speed


def test_damper_speeds_of_1e300_are_refused_naming_the_stroke(tmp_path):
    path = _damper_file(tmp_path, [(i * 1e-300, i * 10.0) for i in range(1, 5)])
    with pytest.raises(DataError) as err:
        load_damper_test(path)
    assert str(err.value) == (
        f"{shown(path)}"
        ", row 5, column velocity_m_per_s: the largest piston speed on the rebound stroke, 4e-300 m/s, is "
        "under 0.001 m/s: a damper test drives its piston at some 10 mm/s at least: check the file's numbers and the "
        "unit of 'velocity_m_per_s'"
    )


def test_a_slow_compression_stroke_is_refused_beside_a_good_rebound(tmp_path):
    """Each stroke's largest speed is checked: fails if only the file's largest is."""
    compression = [(-1e-5, -1.0), (-2e-5, -2.0), (-3e-5, -3.0), (-4e-5, -4.0)]
    path = _damper_file(tmp_path, REBOUND, compression)
    with pytest.raises(DataError, match=r"row 9, .* the largest piston speed on the compression stroke, -4e-05 m/s"):
        load_damper_test(path)


def test_metres_per_second_under_a_millimetre_header_are_named_as_the_slip(tmp_path):
    path = _damper_file(tmp_path, REBOUND, header="stroke,velocity_mm_per_s,force_N")
    with pytest.raises(DataError, match=r"0\.4 mm/s \(0\.0004 m/s\), is under .* Use 'velocity_m_per_s'$"):
        load_damper_test(path)


def test_a_damper_force_over_1_mn_is_refused(tmp_path):
    path = _damper_file(tmp_path, [*REBOUND[:3], (0.4, 2e6)])
    with pytest.raises(DataError, match=r"row 5, column force_N: 2000000\.0 N is over 1e\+06 N"):
        load_damper_test(path)


# --- a preload or friction (a line's intercept) beyond every force measured ------------------------

OFFSET_SPRING = "force_N,displacement_m\n0,0.5\n100,0.51\n200,0.52\n300,0.53\n"  # deflections from 0.5 m, not 0


def test_a_spring_line_that_meets_zero_far_from_the_origin_is_warned_of(tmp_path):
    """k = 10000 N/m, intercept -5000 N against loads up to 300 N: the deflections are counted from elsewhere.
    Fails if the warning is dropped, or compares the intercept with anything but the largest force."""
    path = _write(tmp_path, OFFSET_SPRING)
    spring = load_spring_test(path)
    warnings = plausibility(spring=spring)
    preload = [w for w in warnings if "at zero deflection" in w]
    assert preload == [
        f"{shown(path)}"
        ": the line of force against deflection gives -5e+03 N at zero deflection (a preload), more in size "
        "than the largest force measured, 300 N; it meets 0 N at 0.5 m: are the deflections counted from the "
        "spring's unloaded length, and the loads from 0?"
    ]
    assert [w for w in plausibility(spring=spring, k=1e4, preload=-5000.0) if "at zero deflection" in w] == preload


@pytest.mark.parametrize(("preload", "warned"), [(-300.0, False), (-300.5, True), (300.5, True), (0.0, False)])
def test_a_preload_is_warned_of_beyond_the_largest_force_only(preload, warned):
    spring = _spring_frame([0.0, 100.0, 200.0, 300.0], [0.0, 0.01, 0.02, 0.03])
    warnings = plausibility(spring=spring, k=1e4, preload=preload)
    assert any("at zero deflection (a preload)" in w for w in warnings) == warned


def test_a_stroke_whose_friction_exceeds_its_forces_is_warned_of_naming_the_stroke(tmp_path):
    """Rebound speeds from 1 m/s (not from rest): the line gives -700 N at zero speed against forces up to 210 N."""
    text = "stroke,velocity_m_per_s,force_N\n" + "".join(f"rebound,{1 + i / 10},{70.0 * i}\n" for i in range(4))
    path = _write(tmp_path, text)
    warnings = plausibility(damper=load_damper_test(path))
    assert warnings == [
        f"{shown(path)}"
        ": the rebound line gives -700 N at zero speed (its friction), more in size than the largest rebound "
        "force measured, 210 N; it meets 0 N at 1 m/s: are the velocities counted from rest, and the forces from 0?"
    ]


def test_friction_given_is_compared_with_its_own_strokes_forces():
    """The compression stroke's forces, not the rebound's: fails if the strokes' forces are mixed."""
    damper = pd.DataFrame(
        {
            "stroke": ["rebound"] * 4 + ["compression"] * 4,
            "velocity_m_per_s": [0.1, 0.2, 0.3, 0.4, -0.1, -0.2, -0.3, -0.4],
            "force_N": [70.0, 140.0, 210.0, 2800.0, -3.0, -6.0, -9.0, -12.0],
        }
    )
    warnings = plausibility(damper=damper, c=700.0, c_compression=30.0, friction={"rebound": 0.0, "compression": 20.0})
    (friction,) = [w for w in warnings if "friction" in w]
    assert friction.startswith("the damper test: the compression line gives 20 N at zero speed (its friction), more in")
    assert "largest compression force measured, 12 N" in friction


def test_the_committed_files_give_no_preload_or_friction_warning():
    assert plausibility(spring=load_spring_test(SPRING), damper=load_damper_test(DAMPER)) == []
