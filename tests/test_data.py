"""Tests of the bench data: the committed files, their descriptor, the generator and the loaders."""

import hashlib
import json
import pathlib
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from frictionless import validate

from suspension.data import DataError, load_damper_test, load_spring_test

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
    "compression,-0.2,-82\ncompression,-0.4,-149\ncompression,-0.6,-220\n"
    "rebound,0.2,153\nrebound,0.4,294\nrebound,0.6,436\n"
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
        "force_N,displacement_m\n0,0\n100,0.03\n",
        "bench.csv: 2 data rows; a line fit with a standard error needs at least 3",
    ),
    (
        "force_n,displacement_m\n0,0\n",
        "bench.csv, row 1: missing column 'force_N' (found 'force_n', 'displacement_m'); "
        "is 'force_n' meant to be 'force_N'?",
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
    ("force_N,displacement_m\n0,0\n-100,0.03\n", "bench.csv, row 3, column force_N: -100.0 N is negative"),
    ("force_N,displacement_m\n0,0\n100,1_000\n", "bench.csv, row 3, column displacement_m: '1_000' is not a number"),
    ("force_N,force_N,displacement_m\n0,0,0\n", "bench.csv, row 1: column 'force_N' appears more than once"),
]


@pytest.mark.parametrize(("text", "message"), SPRING_BAD, ids=[m.split(": ", 1)[-1][:40] for _, m in SPRING_BAD])
def test_spring_loader_rejects_bad_input(tmp_path, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_spring_test(path)
    assert str(err.value).startswith(f"{tmp_path}/{message}")


DAMPER_BAD = [
    (
        DAMPER_OK.replace("rebound,0.4", "Rebound,0.4"),
        "row 6, column stroke: 'Rebound' is not a stroke (use 'rebound' or 'compression'); did you mean 'rebound'?",
    ),
    (DAMPER_OK.replace("rebound,0.4", "bump,0.4"), "row 6, column stroke: 'bump' is not a stroke"),
    (
        DAMPER_OK.replace("rebound,0.4,294", "rebound,0.4,-294"),
        "row 6, column force_N: -294.0 N on a rebound row; rebound forces are positive, compression forces negative",
    ),
    (
        DAMPER_OK.replace("compression,-0.4,-149", "compression,-0.4,149"),
        "row 3, column force_N: 149.0 N on a compression row; compression forces are negative, rebound forces positive",
    ),
    (DAMPER_OK.replace("rebound,0.4", "rebound,-0.4"), "row 6, column velocity_m_per_s: -0.4 m/s on a rebound row"),
    (
        DAMPER_OK.replace("compression,-0.4", "compression,0.4"),
        "row 3, column velocity_m_per_s: 0.4 m/s on a compression row",
    ),
    (DAMPER_OK.replace("compression,-0.6,-220\n", ""), "2 data rows on the compression stroke; a line fit"),
    (DAMPER_OK.replace("stroke,", "direction,"), "row 1: missing column 'stroke'"),
    (
        DAMPER_OK.replace("velocity_m_per_s", "velocity_m_s"),
        "row 1: missing column 'velocity_m_per_s' (found "
        "'stroke', 'velocity_m_s', 'force_N'); is 'velocity_m_s' meant to be 'velocity_m_per_s'?",
    ),
    (DAMPER_OK.replace("-149", "-1,49"), "row 3: 4 cells, but the header has 3 (a decimal comma"),
    (DAMPER_OK.replace("0.6,436", "0.6,"), "row 7, column force_N: empty cell"),
]


@pytest.mark.parametrize(("text", "message"), DAMPER_BAD, ids=[m[:40] for _, m in DAMPER_BAD])
def test_damper_loader_rejects_bad_input(tmp_path, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(DataError) as err:
        load_damper_test(path)
    assert str(err.value).startswith(f"{path}, {message}" if message.startswith("row") else f"{path}: {message}")


@pytest.mark.parametrize("loader", [load_spring_test, load_damper_test])
def test_missing_file(tmp_path, loader):
    with pytest.raises(DataError, match=r"nothere\.csv: file not found"):
        loader(tmp_path / "nothere.csv")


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
    ],
    ids=["bom", "crlf", "trailing-blank-lines", "blanks", "no-final-newline"],
)
def test_harmless_variants_load_to_the_same_numbers(tmp_path, loader, text, variant):
    plain = loader(_write(tmp_path, text, "plain.csv"))
    other = loader(_write(tmp_path, "", "variant.csv", raw=variant(text.encode())))
    pd.testing.assert_frame_equal(plain, other)


def test_rows_are_numbered_as_in_the_file():
    df = load_spring_test(SPRING)
    assert df.index[0] == 2 and df.index.name == "row"
    assert np.all(np.diff(df.index) == 1)
