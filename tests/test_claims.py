"""The claims table: every reproduced value against an exact sympy computation, and its verdict."""

import pathlib

import numpy as np
import pytest
import sympy as sp

from suspension import claims as claims_mod
from suspension import paper
from suspension.data import load_damper_test, load_spring_test
from suspension.fit import damping_coefficients, spring_rate

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
k, c = sp.Integer(3065), sp.Integer(700)
lam = sp.symbols("lambda")


def roots(m):
    """Roots of m lambda^2 + c lambda + k, exact, sorted by real then imaginary part."""
    found = sp.solve(m * lam**2 + c * lam + k, lam)
    return sorted((complex(sp.N(r, 40)) for r in found), key=lambda z: (z.real, z.imag))


def zeta(m):
    return float(sp.N(c / (2 * sp.sqrt(m * k)), 40))


# Independent values of every reproduced number, and the verdict each claim must have.
EXPECTED = {
    "m_critical": (float(c**2 / (4 * k)), "reproduced"),
    "zeta_40": (zeta(40), "erratum"),
    "l1_30": (roots(30)[1].real, "reproduced"),
    "l2_30": (roots(30)[0].real, "reproduced"),
    "x_30": (float(sp.Rational(1, 20) * (-c / 30)), "erratum"),  # A (l1 + l2) with A = x0/2, l1 + l2 = -c/m
    "regime_30": (zeta(30), "reproduced"),
    "regime_50": (zeta(50), "reproduced"),
    "re_50": (-7.0, "reproduced"),
    "im_50": (roots(50)[1].imag, "reproduced"),
    "wd_50_solution": (roots(50)[1].imag, "reproduced"),
    "m_zeta_025": (float(c**2 / (4 * k * sp.Rational(1, 4) ** 2)), "differs"),
    "decay_640": (float(c / (2 * 640)), "reproduced"),
    "wd_640": (roots(640)[1].imag, "reproduced"),
    "zeta_640": (zeta(640), "reproduced"),
    "comfort_640": (float(640 * sp.Rational("9.80665") / k), "erratum"),
    "zeta_automotive": (float(c**2 / (4 * k * sp.Rational(3, 10) ** 2)), "cited"),
}


@pytest.fixture(scope="module")
def table():
    k_fit = spring_rate(load_spring_test(DATA / "spring_test.csv"))
    c_fit = damping_coefficients(load_damper_test(DATA / "damper_test.csv"))["rebound"]
    return claims_mod.claims_table(claims_mod.claims(k_fit, c_fit))


def test_every_claim_is_checked(table):
    assert set(table.index) == set(EXPECTED) | {"k", "c"}


@pytest.mark.parametrize("key", sorted(EXPECTED))
def test_reproduced_value_and_verdict(table, key):
    value, verdict = EXPECTED[key]
    row = table.loc[key]
    assert row.reproduced == pytest.approx(value, rel=1e-12)
    assert row.verdict == verdict


NUMERIC_REPRODUCED = [
    "decay_640",
    "im_50",
    "l1_30",
    "l2_30",
    "m_critical",
    "re_50",
    "wd_50_solution",
    "wd_640",
    "zeta_640",
]


def test_numeric_reproduced_claims_are_all_listed(table):
    numeric = table[(table.verdict == "reproduced") & np.isfinite(table.tolerance)]
    assert sorted(numeric.index) == NUMERIC_REPRODUCED


@pytest.mark.parametrize("key", NUMERIC_REPRODUCED)
def test_reproduced_claims_are_within_printed_precision(table, key):
    """Fails when a reproduced value drifts beyond half a unit of the paper's last digit."""
    row = table.loc[key]
    assert abs(row.reproduced - float(row.paper)) <= row.tolerance


def test_fitted_slopes_bracket_the_paper(table):
    for key, value in (("k", paper.K), ("c", paper.C)):
        assert table.loc[key].verdict == "within 95 % CI"
        assert abs(table.loc[key].reproduced - value) < 0.01 * value


def test_a_drift_is_caught():
    """With k off by 2 %, the rounding claims that depend on it no longer reproduce."""
    drifted = claims_mod.claims_table(claims_mod.claims(k=paper.K * 1.02))
    assert drifted.loc["l1_30"].verdict == "differs"
    assert drifted.loc["im_50"].verdict == "differs"
    assert drifted.loc["m_critical"].verdict == "differs"  # 39.18 kg
    assert drifted.loc["wd_640"].verdict == "differs"


def test_printed_tolerance():
    assert claims_mod.printed_tolerance("640") == 0.5
    assert claims_mod.printed_tolerance("0.25") == 0.005
    assert claims_mod.printed_tolerance("-17.49") == 0.005
