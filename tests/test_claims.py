"""The claims table: every reproduced value against an exact sympy computation, and its verdict."""

import pathlib
import re

import pytest
import sympy as sp

from suspension import claims as claims_mod
from suspension import paper
from suspension.comfort import judge_comfort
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
# a_w on each road (m/s^2), typed: the claims take the ride chapter's judgement, not its model
RIDE = {"A": 0.045, "B": 0.089, "C": 0.179}


EXPECTED = {
    "m_critical": ((float(c**2 / (4 * k)),), "reproduced"),
    "roots_30": ((roots(30)[1].real, roots(30)[0].real), "reproduced"),
    "x_30": ((float(sp.Rational(1, 20) * (-c / 30)),), "erratum"),  # A (l1 + l2) with A = x0/2, l1 + l2 = -c/m
    "regime_30": ((zeta(30),), "reproduced"),
    "roots_50": ((-7.0, roots(50)[1].imag), "reproduced"),
    "x_50": ((-7.0, roots(50)[1].imag), "reproduced"),
    "regime_50": ((zeta(50),), "reproduced"),
    "m_zeta_025": ((float(c**2 / (4 * k * sp.Rational(1, 4) ** 2)),), "reproduced"),
    "x_640": ((float(c / (2 * 640)), roots(640)[1].imag), "reproduced"),
    # issue 22: one shock cannot carry 640 kg (its static sag m g / k exceeds the shock's length),
    # so the claim of comfort is not applicable at this mass; the row shows the sag
    "comfort_640": ((float(640 * sp.Rational(980665, 100000) / k),), "not applicable"),
    # issue 22: no source at hand to grade the range by; no number of the book tests it
    "zeta_automotive": ((), "not checked"),
    "zeta_metal": ((), "not checked"),  # the sentence before it, graded alike
}


@pytest.fixture(scope="module")
def table():
    k_fit = spring_rate(load_spring_test(DATA / "spring_test.csv"))
    c_fit = damping_coefficients(load_damper_test(DATA / "damper_test.csv"))["rebound"]
    ride = (judge_comfort(RIDE), "a test ride")
    return claims_mod.claims_table(claims_mod.claims(k_fit, c_fit, ride=ride))


def test_every_claim_is_checked(table):
    assert set(table.index) == set(EXPECTED) | {"k", "c"}


@pytest.mark.parametrize("key", sorted(EXPECTED))
def test_reproduced_value_and_verdict(table, key):
    value, verdict = EXPECTED[key]
    row = table.loc[key]
    assert row.reproduced == pytest.approx(value, rel=1e-12)
    assert row.verdict == verdict


def test_one_statement_is_one_row(table):
    statements = table["claim"].str.replace(r"\s+", " ", regex=True)
    assert statements.is_unique
    assert "zeta_40" not in table.index and "zeta_640" not in table.index  # graded with m_critical, m_zeta_025


# Every printed value of the paper that is checked against its printed precision, with the
# tolerance the convention gives it, typed from the paper (trailing zeros of an integer are not
# significant digits): 40 and 640 are both rounded to the tens.
PRINTED = {
    "m_critical": {"40": 5.0},
    "roots_30": {"-5.84": 0.005, "-17.49": 0.005},
    "roots_50": {"-7": 0.5, "3.51": 0.005},
    "x_50": {"-7": 0.5, "3.5": 0.05},
    "m_zeta_025": {"640": 5.0},
    "x_640": {"0.55": 0.005, "2.12": 0.005},
}


def test_numeric_claims_are_all_listed_with_their_tolerances(table):
    numeric = table[[bool(v) for v in table["values"]]].drop(index=["k", "c"])
    assert sorted(numeric.index) == sorted(PRINTED)
    for key, printed in PRINTED.items():
        assert dict(zip(table.loc[key, "values"], table.loc[key, "tolerance"], strict=True)) == printed


@pytest.mark.parametrize("key", sorted(PRINTED))
def test_reproduced_claims_are_within_printed_precision(table, key):
    """Fails when a reproduced value drifts beyond half a unit of the paper's last significant digit."""
    value, _ = EXPECTED[key]
    for (printed, tol), reproduced in zip(PRINTED[key].items(), value, strict=True):
        assert abs(reproduced - float(printed)) <= tol


def test_fitted_slopes_bracket_the_paper(table):
    for key, value in (("k", paper.K), ("c", paper.C)):
        assert table.loc[key].verdict == "within the interval"
        assert table.loc[key].tolerance == ()  # judged by the interval, not the printed digits
        assert abs(table.loc[key].reproduced[0] - value) < 0.01 * value


def test_a_drift_is_caught():
    """With k off by 2 %, the claims printed to hundredths no longer reproduce; off by 20 %, the tens."""
    drifted = claims_mod.claims_table(claims_mod.claims(k=paper.K * 1.02))
    assert drifted.loc["roots_30"].verdict == "differs"
    assert drifted.loc["roots_50"].verdict == "differs"
    assert drifted.loc["x_640"].verdict == "differs"
    assert drifted.loc["m_critical"].verdict == "reproduced"  # 39.18 kg still rounds to 40
    far = claims_mod.claims_table(claims_mod.claims(k=paper.K * 1.2))
    assert far.loc["m_critical"].verdict == "differs"  # 33.3 kg
    assert far.loc["m_zeta_025"].verdict == "differs"  # 533 kg
    assert far.loc["regime_50"].verdict == "reproduced" and far.loc["regime_30"].verdict == "reproduced"


def test_a_fitted_slope_outside_its_interval_differs():
    from types import SimpleNamespace

    fit = SimpleNamespace(slope=20000.0, slope_ci=(19800.0, 20200.0))
    (row,) = [c for c in claims_mod.claims(k_fit=fit) if c.key == "k"]
    assert row.verdict == "differs" and "lies outside the 95 % confidence interval" in row.note


def test_a_slope_fitted_to_the_reconstruction_is_not_checked():
    """Issue 21's review: the files were written from the paper's slopes, so their interval cannot test them."""
    k_fit = spring_rate(load_spring_test(DATA / "spring_test.csv"))
    c_fit = damping_coefficients(load_damper_test(DATA / "damper_test.csv"))["rebound"]
    rows = {r.key: r for r in claims_mod.claims(k_fit, c_fit, reconstruction=(True, False))}
    assert rows["k"].verdict == "not checked" and "written from this slope" in rows["k"].note
    assert rows["c"].verdict == "within the interval"


def test_the_tally_counts_every_verdict(table):
    counts = claims_mod.tally(table)
    assert list(counts) == list(claims_mod.VERDICTS)
    assert sum(counts.values()) == len(table)
    assert counts == {
        "reproduced": 8,
        "within the interval": 2,
        "differs": 0,
        "erratum": 1,
        "unsupported": 0,  # issue 22: the two rows graded so before are not applicable and not checked
        "not applicable": 1,
        "not checked": 2,  # the damping ratios of metal structures and of automotive suspensions
    }


def test_printed_tolerance():
    assert claims_mod.printed_tolerance("0") == 0.5
    assert claims_mod.printed_tolerance("0.0") == 0.05
    assert claims_mod.printed_tolerance("640") == 5.0
    assert claims_mod.printed_tolerance("40") == 5.0
    assert claims_mod.printed_tolerance("3065") == 0.5
    assert claims_mod.printed_tolerance("0.25") == 0.005
    assert claims_mod.printed_tolerance("-17.49") == 0.005
    assert claims_mod.printed_tolerance("3.5") == 0.05


def test_an_unknown_verdict_is_refused():
    bad = claims_mod.Claim("x", "Sec. 1", "a statement", "1", ("1",), (1.0,), "", "cited", "")
    with pytest.raises(ValueError, match="verdict 'cited' is not one of"):
        claims_mod.claims_table([bad])


def test_the_30_kg_solution_is_an_erratum_by_an_independent_computation(table):
    """The paper's x(t) = A(e^{l1 t} + e^{l2 t}) with one constant A: sympy finds no A that meets
    x(0) = 0.1 m and x'(0) = 0, and the velocity left over with A = x0/2 is far beyond any rounding
    of the printed roots -- so the statement is wrong whatever the rounding: an erratum."""
    a_sym, t = sp.symbols("A t")
    l1, l2 = (sp.nsimplify(r) for r in sp.solve(30 * lam**2 + c * lam + k, lam))
    x = a_sym * (sp.exp(l1 * t) + sp.exp(l2 * t))
    assert sp.solve([x.subs(t, 0) - sp.Rational(1, 10), sp.diff(x, t).subs(t, 0)], a_sym, dict=True) == []
    left_over = float(sp.diff(x, t).subs({t: 0, a_sym: sp.Rational(1, 20)}))
    # the printed roots -5.84 and -17.49 are off by 0.005 at most: x'(0) by 0.05 * 0.01 m/s at most
    assert abs(left_over) > 100 * 0.05 * 0.01
    row = table.loc["x_30"]
    assert row.reproduced == pytest.approx((left_over,), rel=1e-12)
    assert row.verdict == "erratum"


def test_claims_table_names_the_item_that_is_not_a_claim():
    good = claims_mod.claims()[0]
    with pytest.raises(TypeError, match="claims_table takes Claim items, got dict"):
        claims_mod.claims_table([good, {"key": "x"}])
    bad = claims_mod.Claim("x_bad", "Sec. 1", "a statement", "1", ("1",), (1.0,), "", "cited", "")
    with pytest.raises(ValueError, match=r"claim 'x_bad': verdict 'cited'"):
        claims_mod.claims_table([good, bad])


@pytest.mark.parametrize(
    ("a_w", "verdict", "found"),
    [
        ({"A": 0.314}, "unsupported", "not uncomfortable (Annex C) on every road"),
        # 0.315 m/s^2 is where 'a little uncomfortable' begins (ISO 2631-1 Annex C)
        ({"A": 0.2, "B": 0.315}, "differs", "worse than not uncomfortable (Annex C) on B"),
        ({"A": 0.7, "B": 0.1, "C": 1.4}, "differs", "on A, C, which contradicts it"),
    ],
)
def test_where_one_shock_can_carry_the_mass_the_claim_of_comfort_follows_the_ride(a_w, verdict, found):
    """With a shock 3 m long the 2.05 m sag is an extrapolation, not impossible: the ride is judged."""
    rows = claims_mod.claims(ride=(judge_comfort(a_w), "a test ride"), shock_length=3.0)
    (row,) = [r for r in rows if r.key == "comfort_640"]
    assert row.verdict == verdict
    assert row.detail.startswith(f"largest a_w {max(a_w.values()):.3f}\xa0m/s²")
    assert found in row.note and "a test ride" in row.note
    assert "the sag is an extrapolation beyond the tested deflection" in row.note


@pytest.mark.parametrize("a_w", [{"A": 0.045}, {"A": 0.2, "B": 0.4}, {"A": 3.0}])
def test_the_claim_of_comfort_is_not_applicable_where_one_shock_cannot_carry_640_kg(a_w):
    """Issue 22: fails on the old framing, which graded the row by a_w alone ("unsupported", "differs").

    The paper's spring would sag by 640 g / 3065 = 2.05 m, more than the 0.35 m shock of the
    scenario: whatever the ride model gives, there is no ride at this mass to judge.
    """
    (row,) = [r for r in claims_mod.claims(ride=(judge_comfort(a_w), "a test ride")) if r.key == "comfort_640"]
    assert row.verdict == "not applicable"
    assert row.note.startswith("at this mass")
    assert row.reproduced == pytest.approx((640 * 9.80665 / 3065,), rel=1e-15)
    assert row.erratum == 11


def test_the_range_of_damping_ratios_is_not_graded_by_a_mass():
    """Issue 22: the old row was "unsupported" with a reason of masses (444 to 999 kg on one damper)."""
    (row,) = [r for r in claims_mod.claims() if r.key == "zeta_automotive"]
    assert row.verdict == "not checked" and row.verdict != "unsupported"
    assert row.note.startswith("no source at hand")
    assert row.reproduced == () and "kg" not in row.note and not re.search(r"\d", row.note)


def test_without_a_ride_the_claim_of_comfort_is_left_out():
    assert "comfort_640" not in {r.key for r in claims_mod.claims()}


@pytest.mark.parametrize(
    ("c_value", "k_value", "verdict"), [(0.29, 5e-4, "reproduced"), (0.31, 5e-4, "erratum"), (700.0, 3065.0, "erratum")]
)
def test_the_30_kg_erratum_is_judged_by_the_rounding_of_the_printed_roots(c_value, k_value, verdict):
    """x'(0) = (x0/2)(l1 + l2) = -0.05 c/30 m/s; the printed roots (each to 0.005) allow 0.05 * 0.01 m/s.

    So the statement would stand for c below 0.3 N s/m (with a k soft enough to leave 30 kg
    overdamped, k < c^2/120) and is an erratum above it.
    """
    (row,) = [r for r in claims_mod.claims(c=c_value, k=k_value) if r.key == "x_30"]
    assert row.reproduced == pytest.approx((-0.05 * c_value / 30,), rel=1e-12)
    assert row.verdict == verdict


def test_a_value_half_a_unit_away_still_rounds_to_the_printed_one():
    """The tolerance is inclusive: a critical mass of 45 kg (c = 30, k = 5: 900/20 exactly) printed as
    "40" (tolerance 5 kg) is reproduced; 45.5 kg (c^2 = 910) is not."""
    verdicts = []
    for c_value in (30.0, 910.0**0.5):
        (row,) = [r for r in claims_mod.claims(c=c_value, k=5.0) if r.key == "m_critical"]
        verdicts.append((row.reproduced[0], row.verdict))
    assert verdicts[0] == (45.0, "reproduced")
    assert verdicts[1][0] == pytest.approx(45.5, rel=1e-15) and verdicts[1][1] == "differs"


def test_an_interval_contains_its_end_points():
    from types import SimpleNamespace

    for ci in [(3065.0, 3070.0), (3060.0, 3065.0)]:
        fit = SimpleNamespace(slope=3066.0, slope_ci=ci)
        (row,) = [r for r in claims_mod.claims(k_fit=fit) if r.key == "k"]
        assert row.verdict == "within the interval", ci


def test_the_critical_mass_note_gives_zeta_at_exactly_40_kg(table):
    assert f"at exactly 40 kg zeta = {zeta(40):.5f}" in table.loc["m_critical", "note"]


def test_the_reading_table_shows_each_value_with_its_unit_and_each_reason(table):
    rows = claims_mod.reading(table)
    assert rows.loc["roots_30", "The paper prints"] == "-5.84, -17.49\xa01/s"  # numbers: with the unit
    # a formula: as printed, without the unit
    assert rows.loc["x_50", "The paper prints"] == "x(t) = e^{-7t}(A_1 cos 3.5t + A_2 sin 3.5t)"
    # zeta at 30 kg as suspension.quantities writes zeta_30_paper everywhere (5 decimals); no unit
    assert rows.loc["regime_30", "Recomputed"] == f"zeta = {zeta(30):.5f}"
    for key in table.index:  # the reason, and the erratum its claim names (a field, not the text)
        erratum = table.loc[key, "erratum"]
        cited = "" if erratum is None or erratum != erratum else f" (erratum {int(erratum)})"
        assert rows.loc[key, "Verdict and reason"][1] == table.loc[key, "note"] + cited
    formatted = claims_mod.formatted(table)
    assert formatted.loc["regime_30", "reproduced"] == f"{zeta(30):.5f}"
    assert formatted.loc["x_30", "reproduced"].endswith("\xa0m/s")


def test_a_claim_without_a_note_or_values_reads_plainly():
    bare = claims_mod.Claim("bare", "Sec. 1", "a statement", "text", (), (0.0, float("nan")), "kg", "unsupported", "")
    rows = claims_mod.reading(claims_mod.claims_table([bare]))
    assert rows.loc["bare", "Recomputed"] == "0\xa0kg"  # 0 prints as 0; a value that is not finite is left out
    assert rows.loc["bare", "Verdict and reason"] == ("? unsupported", "every value rounds to the printed one")
    assert claims_mod.formatted(claims_mod.claims_table([bare])).loc["bare", "reproduced"] == "0\xa0kg"


def test_the_claim_of_comfort_names_the_road_of_the_largest_a_w():
    rows = claims_mod.claims(ride=(judge_comfort({"A": 0.2, "B": 0.1}), "a test ride"))
    (row,) = [r for r in rows if r.key == "comfort_640"]
    assert row.detail == "largest a_w 0.200\xa0m/s² (class A)"


def test_the_zeta_025_note_gives_zeta_at_exactly_640_kg(table):
    assert f"at 640 kg zeta = {zeta(640):.5f}" in table.loc["m_zeta_025", "note"]  # 0.24990, not 0.25


def test_a_fitted_row_shows_its_interval_as_the_fit_s_chapter_writes_it():
    """The reconstruction's caveat is said once, on the page; the row gives the interval."""
    fit = spring_rate(load_spring_test(DATA / "spring_test.csv"))
    (row,) = [r for r in claims_mod.claims(k_fit=fit) if r.key == "k"]
    lo, hi = fit.slope_ci
    assert row.detail == f"95 % CI {lo:.1f} to {hi:.1f}\xa0N/m"
    assert "reconstruction" not in row.note


def test_a_row_of_two_kinds_of_quantity_names_each_in_its_unit(table):
    """The solutions at 50 and 640 kg check a rate of decay and the damped frequency: the rate in
    1/s, omega_d in rad/s in both rows (as the notation's table has it), each value named; the
    50 kg row once gave omega_d in 1/s beside the 640 kg row's rad/s."""
    rows = claims_mod.reading(table)
    for key, mass in (("x_50", 50), ("x_640", 640)):
        found = rows.loc[key, "Recomputed"][0]
        assert f"omega_d = {abs(roots(mass)[0].imag):.3f}\xa0rad/s" in found, found
        assert re.search(r"(?<![/\w])a = \S+\xa01/s, omega_d", found), found
    for key, cell in rows["Recomputed"].items():  # a cell of several units names each value
        units = set(re.findall(r"\xa0(1/s|rad/s)\b", cell[0] if isinstance(cell, tuple) else cell))
        if len(units) > 1:
            assert len(table.loc[key, "names"]) == 2, key


def test_a_solution_whose_constants_the_paper_leaves_open_is_reproduced_in_its_roots_only():
    """Issue 23: the 50 and 640 kg general solutions showed a bare check mark, as if the whole
    solution were reproduced; the paper gives no constants, so only its exponent and frequency
    (the roots) are checked, and the reason must say so."""
    open_constants = [c for c in claims_mod.claims() if "A_1" in c.printed]
    assert {c.key for c in open_constants} == {"x_50", "x_640"}
    for claim in open_constants:
        assert claim.verdict == "reproduced", claim.key
        assert re.search(r"\bonly the .+ checked\b", claim.note), (claim.key, claim.note)
        assert "no constants" in claim.note, (claim.key, claim.note)
