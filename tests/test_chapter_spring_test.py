"""The spring-test chapter's results (suspension.chapters.spring_test) against independent computations.

The references read the CSV with the csv module and fit with exact rational arithmetic
(tests/test_fit.py's ``exact_fit``), never with the package's loaders or fits.
"""

import csv
import pathlib

import numpy as np
import pytest

from suspension import inputs, report
from suspension.chapters import spring_test
from suspension.chapters.bench import Name

from .test_fit import exact_fit, t_quantile

ROOT = pathlib.Path(__file__).resolve().parents[1]
COMMITTED = ROOT / "data" / "spring_test.csv"


def _read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["displacement_m"]) for r in rows], [float(r["force_N"]) for r in rows]


def _results(path):
    return spring_test.results(inputs.current({"SUSPENSION_SPRING_CSV": str(path)}))


def test_the_committed_spring_test_against_an_exact_fit():
    x, force = _read(COMMITTED)
    slope, intercept, slope_se, _, r2 = exact_fit(x, force)
    r = _results(COMMITTED)
    assert r.k_fit == pytest.approx(slope, rel=1e-12)
    assert r.k_se == pytest.approx(slope_se, rel=1e-9)
    assert r.k_intercept == pytest.approx(intercept, abs=1e-9 * slope)
    assert r.k_r2 == pytest.approx(r2, rel=1e-12)
    half = t_quantile(0.975, len(x) - 2) * slope_se
    assert r.k_fit_ci == pytest.approx((slope - half, slope + half), rel=1e-9)
    assert r.k_n == len(x) and r.tested_load == max(force) and r.tested_deflection == max(x)
    residuals = np.asarray(force) - (slope * np.asarray(x) + intercept)
    assert r.k_residual_max == pytest.approx(np.max(np.abs(residuals)), abs=1e-9)
    assert r.k_paper_where == "inside"  # 3065 N/m: the reconstruction was written from it
    assert r.bench_status == "a reconstruction, not the paper's measurements"
    assert r.spring_csv == "data/spring_test.csv" and r.units_note == "none, the columns are in SI units"
    assert r.warnings == ()


def _write(path, x, force, header="force_N,displacement_m", scale=1.0):
    path.write_text(header + "\n" + "".join(f"{f:.6f},{d * scale:.9f}\n" for f, d in zip(force, x, strict=True)))
    return path


def _quadratic_p(x, y):
    """Two-sided p-value of the quadratic term of y = b0 + b1 x + q x^2, by the textbook formulas."""
    from scipy import stats

    x, y = np.asarray(x), np.asarray(y)
    design = np.column_stack([np.ones_like(x), x, x**2])
    beta = np.linalg.solve(design.T @ design, design.T @ y)
    resid = y - design @ beta
    dof = len(x) - 3
    cov = (resid @ resid / dof) * np.linalg.inv(design.T @ design)
    return float(2 * stats.t.sf(abs(beta[2] / np.sqrt(cov[2, 2])), dof))


def test_a_stiff_progressive_spring_in_mm_is_outside_and_bends_up(tmp_path):
    x = np.linspace(0.0, 0.12, 13)
    force = 18000.0 * x + 40000.0 * x**2 + np.random.default_rng(1).normal(0.0, 2.0, x.size)
    force[0] = 0.0
    path = _write(tmp_path / "stiff `spring` $x$.csv", x, np.maximum(force, 0), "force_N,displacement_mm", 1e3)
    r = _results(path)
    assert r.k_paper_where == "outside"
    assert r.k_p_curvature == pytest.approx(_quadratic_p(x, np.maximum(force, 0)), rel=1e-6)
    assert (r.k_bend, r.k_bend_reading) == ("a significant bend", "progressive: the spring stiffens under load")
    assert r.units_note == "displacement_mm to displacement_m (× 0.001)"
    assert r.bench_status == "files of your own, not the committed reconstruction"
    assert r.spring_csv == str(path) and isinstance(r.spring_csv, Name)


def test_a_softening_spring_bends_down(tmp_path):
    x = np.linspace(0.0, 0.1, 11)
    force = 3000.0 * x - 8000.0 * x**2
    r = _results(_write(tmp_path / "soft.csv", x, force))
    assert (r.k_bend, r.k_bend_reading) == ("a significant bend", "degressive: the spring softens under load")


def test_a_value_on_the_edge_of_the_interval_is_inside():
    from types import SimpleNamespace

    line = SimpleNamespace(slope_ci=(3059.3, 3065.0))
    assert spring_test.where(line, 3065.0) == "inside"
    assert spring_test.where(line, 3065.0 + 1e-3) == "outside"
    assert spring_test.where(SimpleNamespace(slope_ci=(3065.0, 3065.0)), 3065.0 * (1 + 1e-12)) == "inside"


def test_every_pasted_field_is_a_number_an_interval_or_a_short_phrase():
    r = _results(COMMITTED)
    shown = {name: report.rendered(name, getattr(r, name)) for name in ("k_fit", "k_fit_ci", "tested_deflection")}
    assert shown == {
        "k_fit": "3065.8\xa0N/m",
        "k_fit_ci": "3059.3 to 3072.3\xa0N/m",
        "tested_deflection": "97.97\xa0mm",
    }


def test_a_long_file_is_listed_by_its_first_and_last_rows(tmp_path):
    n = 5000
    x = np.linspace(0.0, 0.1, n)
    path = _write(tmp_path / "long.csv", x, 3065.0 * x + 0.001 * np.sin(np.arange(n)))
    r = _results(path)
    assert r.rows_note == "the first 20 and the last 20 of 5000 rows"
    rows = r.table["row of the file"].tolist()
    assert rows == [*range(2, 22), *range(n - 18, n + 2)]  # spreadsheet rows: the header is row 1
    assert _results(COMMITTED).rows_note == "all 13 rows" and len(_results(COMMITTED).table) == 13


def _decimals(cell):
    return len(cell.partition(".")[2])


def test_the_data_are_listed_to_the_precision_the_file_gives(tmp_path):
    """Loads recorded to 1 N are listed as 26, not 26.0; metres to 0.00001 m as millimetres to 0.01 mm."""
    with open(COMMITTED, newline="") as f:
        rows = list(csv.DictReader(f))
    table = _results(COMMITTED).table
    loads = table["load F (N)"].tolist()
    assert loads == [r["force_N"] for r in rows]  # the file's cells, whole newtons
    deflections = table["deflection x (mm)"].tolist()
    assert {_decimals(v) for v in deflections} == {max(_decimals(r["displacement_m"]) for r in rows) - 3}
    assert [float(v) for v in deflections] == pytest.approx([1e3 * float(r["displacement_m"]) for r in rows])
    # a file in millimetres to 0.1 mm, loads to 0.5 N: listed as written, in the table's units
    path = tmp_path / "mm.csv"
    path.write_text("force_N,displacement_mm\n0,0.0\n40.5,13.2\n80,26.4\n120.5,39.7\n160,52.9\n")
    table = _results(path).table
    assert table["load F (N)"].tolist() == ["0.0", "40.5", "80.0", "120.5", "160.0"]
    assert table["deflection x (mm)"].tolist() == ["0.0", "13.2", "26.4", "39.7", "52.9"]
