"""The errata chapter's results (suspension.chapters.errata) against independent computations.

The numbers are checked against sympy with the paper's printed k and c, the bench-file
illustrations against exact fits of the CSV as the csv module reads it, on the committed files
and on constructed ones that drive every phrase; the sympy helpers against closed forms.
"""

import csv
import pathlib

import numpy as np
import pytest
import sympy as sp

from suspension import inputs
from suspension.chapters import errata

from .test_fit import exact_fit

ROOT = pathlib.Path(__file__).resolve().parents[1]
DAMPER = ROOT / "data" / "damper_test.csv"
K, C = sp.Integer(3065), sp.Integer(700)
G = sp.Rational(980665, 100000)


@pytest.fixture(scope="module")
def committed():
    return errata.results(inputs.current({}))


def test_the_derived_numbers_against_sympy(committed):
    assert committed.m_critical_paper == pytest.approx(float(C**2 / (4 * K)), rel=1e-15)
    assert committed.m_fig5_paper == pytest.approx(float(C**2 / (4 * K * sp.Rational(1, 16))), rel=1e-15)
    assert committed.zeta_40_paper == pytest.approx(float(C / (2 * sp.sqrt(40 * K))), rel=1e-14)
    assert committed.zeta_640_paper == pytest.approx(float(C / (2 * sp.sqrt(640 * K))), rel=1e-14)
    assert committed.sag_640_paper == pytest.approx(float(640 * G / K), rel=1e-15)
    assert committed.fn_640_paper == pytest.approx(float(sp.sqrt(K / 640) / (2 * sp.pi)), rel=1e-14)
    assert committed.paper_tested_deflection == pytest.approx(300 / 3065, rel=1e-15)


def test_the_sag_of_640_kg_is_judged_against_the_shock(committed):
    assert committed.shock_length == 0.35
    assert committed.feasibility_640 == "impossible"
    longer = errata.results(inputs.current({"SUSPENSION_SHOCK_LENGTH": "2.5"}))
    assert longer.feasibility_640 == "extrapolated"  # 2.05 m < 2.5 m


def _rebound_and_compression(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    slope = {}
    for stroke in ("rebound", "compression"):
        chosen = [r for r in rows if r["stroke"] == stroke]
        if chosen:
            slope[stroke], *_ = exact_fit([r["velocity_m_per_s"] for r in chosen], [r["force_N"] for r in chosen])
    return slope


def test_erratum_13_on_the_committed_absorber_file(committed):
    slope = _rebound_and_compression(DAMPER)
    ratio = slope["rebound"] / slope["compression"]
    assert committed.c_asymmetry == f"the rebound damping is the larger, {ratio:.2f} times the compression damping"
    assert committed.damper_csv == "data/damper_test.csv"


def test_erratum_13_refers_to_the_strokes_table_instead_of_repeating_it():
    """The coefficients of both strokes are the absorber test's table: the erratum points to it."""
    import nbformat

    notebook = nbformat.read(ROOT / "notebooks" / "errata.ipynb", as_version=4)
    markdown = "\n".join(c.source for c in notebook.cells if c.cell_type == "markdown")
    code = "\n".join(c.source for c in notebook.cells if c.cell_type == "code")
    erratum = markdown[markdown.index("## 13.") : markdown.index("## 14.")]
    assert "{numref}`tbl-damper-strokes`" in erratum
    assert "glued-table" not in erratum and "r.strokes" not in code  # no second table of the same rows


def _write_damper(path, c_rebound, c_compression=None):
    v = np.linspace(0.1, 1.0, 10)
    lines = [f"rebound,{s:.3f},{c_rebound * s + 20 + (-1) ** i:.3f}" for i, s in enumerate(v)]
    if c_compression is not None:
        lines += [f"compression,{-s:.3f},{-(c_compression * s + 20):.3f}" for s in v]
    path.write_text("stroke,velocity_m_per_s,force_N\n" + "\n".join(lines) + "\n")
    return path


@pytest.mark.parametrize(
    ("c_compression", "phrase"),
    [
        (1800.0, "the compression damping is the larger, 1.20 times the rebound damping"),
        (None, "the file has no compression stroke, so the two cannot be compared"),
        (1500.0, "the two strokes damp alike, to two decimals"),
    ],
)
def test_erratum_13_on_other_absorber_files(tmp_path, c_compression, phrase):
    path = _write_damper(tmp_path / "my `damper` $1$.csv", 1500.0, c_compression)
    r = errata.results(inputs.current({"SUSPENSION_DAMPER_CSV": str(path)}))
    assert r.c_asymmetry == phrase
    assert r.damper_csv == path.name or r.damper_csv == str(path)  # a user's file, named literally
    assert r.bench_status == "only the spring test is the committed reconstruction"


def test_erratum_15_on_the_committed_spring_file(committed):
    with open(ROOT / "data" / "spring_test.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    slope, *_ = exact_fit([r["displacement_m"] for r in rows], [r["force_N"] for r in rows])
    assert committed.k_fit == pytest.approx(slope, rel=1e-12)
    assert committed.k_sign == "positive, as for any spring"


def test_erratum_15_on_a_file_whose_load_falls_with_the_deflection(tmp_path):
    path = tmp_path / "falling.csv"
    path.write_text(
        "force_N,displacement_m\n" + "".join(f"{300 - 3000 * d:.3f},{d:.3f}\n" for d in (0.0, 0.02, 0.04, 0.06))
    )
    from suspension.data import DataError

    # a spring whose load falls is refused where the file is fitted, naming it (make book stops on it)
    with pytest.raises(
        DataError, match=r"falling\.csv'( \(\d+ characters\))?: the spring rate k is negative, -3000 N/m"
    ):
        errata.results(inputs.current({"SUSPENSION_SPRING_CSV": str(path)}))


def test_the_roots_are_the_closed_form_and_ordered():
    lam = sp.symbols("lambda")
    for mass in (30, 40, 50, 640):
        found = errata.roots(mass)
        assert all(sp.simplify(mass * r**2 + C * r + K) == 0 for r in found)
        disc = C**2 - 4 * mass * K
        expected = [(-C + sp.sqrt(disc)) / (2 * mass), (-C - sp.sqrt(disc)) / (2 * mass)]
        assert [complex(r) for r in found] == pytest.approx([complex(e) for e in expected], rel=1e-14)
    assert sp.Symbol("lambda") == lam


@pytest.mark.parametrize("mass", [30, 40, 50])
def test_the_ivp_solution_meets_the_equation_and_the_initial_conditions(mass):
    x = errata.ivp_solution(mass)
    t = errata.t
    assert sp.simplify(mass * x.diff(t, 2) + C * x.diff(t) + K * x) == 0
    assert sp.simplify(x.subs(t, 0) - sp.Rational(1, 10)) == 0 and sp.simplify(x.diff(t).subs(t, 0)) == 0


def test_numeric_writes_each_number_as_its_quantity_one_precision_each():
    """Issue 23: e^{-7.0t} beside 3.5071 and 2.119 (5 digits, its zero dropped) in one erratum; now
    every rate to the roots' 0.001 1/s, the fitted roots' digits (a row of a table compares like with like)."""
    t = errata.t
    shown = errata.numeric(sp.Rational(1, 3) * sp.exp(-sp.Rational(35, 4) * t) * sp.sin(sp.sqrt(2) * t))
    assert sp.latex(shown, full_prec=True) == r"0.33333 e^{- 8.75 t} \sin{\left(1.414 t \right)}"
    # an exact number as it is, any other to its quantity's decimals, trailing zeros kept
    rates = [sp.latex(errata.written(v, "root_paper"), full_prec=True) for v in (-7, sp.Rational(1, 10), 2.11998)]
    assert rates == ["-7", "0.1", "2.120"]
    x50 = errata.numeric(errata.ivp_solution(50))
    assert x50.atoms(sp.exp) == {sp.exp(-7 * t)}  # e^{-7 t}, not e^{-7.0 t}
    assert {sp.latex(f, full_prec=True) for f in x50.atoms(sp.Float)} == {"0.1", "3.507", "0.19959"}


@pytest.mark.parametrize("mass", [30, 50, 640])
def test_numeric_keeps_the_value_of_the_solution(mass):
    """The numbers as written (read back from their text: a Float of one digit is 0.0996 in binary)."""
    exact = errata.ivp_solution(mass)
    shown = sp.sympify(str(errata.numeric(exact)), locals={"t": errata.t})
    for time in (0.0, 0.3, 1.7):
        assert float(shown.subs(errata.t, time)) == pytest.approx(float(exact.subs(errata.t, time)), abs=3e-5)
