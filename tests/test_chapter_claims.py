"""The claims chapter's results (suspension.chapters.claims) against independent computations.

The fitted slopes are checked against exact rational fits of the CSV as the csv module reads it,
the derived numbers against sympy, the tally against a count of the verdicts, and the phrases on
constructed data and settings that drive each of their branches.
"""

import collections
import csv
import dataclasses
import pathlib

import numpy as np
import pytest
import sympy as sp

from suspension import claims as table_module
from suspension import inputs, measures, paper, report
from suspension import quarter_car as qc
from suspension.chapters import claims
from suspension.comfort import judge_comfort

from .test_fit import exact_fit

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING, DAMPER = ROOT / "data" / "spring_test.csv", ROOT / "data" / "damper_test.csv"
K, C = sp.Integer(3065), sp.Integer(700)
G = sp.Rational(980665, 100000)


@pytest.fixture(scope="module")
def committed():
    return claims.results(inputs.current({}))


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_the_fitted_slopes_against_exact_fits_of_the_files(committed):
    spring = _rows(SPRING)
    k_slope, *_ = exact_fit([r["displacement_m"] for r in spring], [r["force_N"] for r in spring])
    rebound = [r for r in _rows(DAMPER) if r["stroke"] == "rebound"]
    c_slope, *_ = exact_fit([r["velocity_m_per_s"] for r in rebound], [r["force_N"] for r in rebound])
    assert committed.k_fit == pytest.approx(k_slope, rel=1e-12)
    assert committed.c_fit == pytest.approx(c_slope, rel=1e-12)
    lo, hi = committed.k_fit_ci
    assert lo < float(K) < hi and committed.k_paper_where == "inside"
    lo, hi = committed.c_fit_ci
    assert lo < float(C) < hi and committed.c_paper_where == "inside"
    assert committed.bench_status == "a reconstruction, not the paper's measurements"
    assert committed.bench_files == "data/spring_test.csv and data/damper_test.csv"


def test_the_tally_counts_the_verdicts_of_the_table(committed):
    counted = collections.Counter(committed.verdict.values())
    assert committed.n_claims == len(committed.verdict) == 14
    for verdict in table_module.VERDICTS:
        assert committed.tally[verdict.replace(" ", "_")] == counted[verdict]
    assert sum(committed.tally.values()) == committed.n_claims
    assert committed.tally_phrase["reproduced"] == "8 reproduce to the printed precision"
    # on the committed reconstruction, written from the paper's slopes, the two fits are not checked
    assert committed.tally_phrase["within_the_interval"] == "none lies within the 95 % confidence interval of its fit"
    assert committed.verdict["k"] == committed.verdict["c"] == "not checked"
    assert committed.tally_phrase["differs"] == "none differs"
    assert committed.tally_phrase["erratum"] == "1 is an erratum"
    assert committed.tally_phrase["not_applicable"] == "1 is not applicable"


def test_the_changed_verdicts_of_issue_22(committed):
    """Each fails on the old framing: the comfort row was "unsupported" (judged by a_w alone), the
    range of damping ratios "unsupported" with a reason of masses (444 to 999 kg)."""
    assert committed.verdict["comfort_640"] == "not applicable"
    assert committed.feasibility_640 == "impossible"
    row = committed.claims.loc["zeta_automotive"]
    assert row["verdict"] == "not checked" and "kg" not in row["note"] and row["reproduced"] == ()


def test_the_derived_numbers_against_sympy(committed):
    assert committed.mass_per_shock == 43.5
    zeta = C / (2 * sp.sqrt(sp.Rational(87, 2) * K))  # 43.5 kg with the paper's k and c
    assert committed.zeta_paper_shock == pytest.approx(float(zeta), rel=1e-14)
    assert round(committed.zeta_paper_shock, 2) == 0.96  # issue 22: "about 0.96"
    assert committed.zeta_paper_shock_where == "above the range the paper states"
    assert committed.sag_640_paper == pytest.approx(float(640 * G / K), rel=1e-15)
    assert committed.shock_length == 0.35


def test_the_ride_of_the_comfort_row_is_the_papers_640_kg_on_the_scenarios_roads(committed):
    inp = inputs.current({})
    expected = {
        road: float(
            qc.weighted_rms(
                640.0, inp.unsprung_mass_per_shock, 3065.0, 700.0, inp.tyre_stiffness_per_shock, road, inp.speed
            )
        )
        for road in ("A", "B", "C")
    }
    assert committed.aw_640_paper == max(expected.values()) == expected["C"]
    # a linear model on ISO 8608 roads: G_d grows fourfold a class, so a_w doubles
    assert expected["B"] == pytest.approx(2 * expected["A"], rel=1e-9)
    assert committed.judgement.road == "C" and committed.speed_kmh == 50.0


@pytest.mark.parametrize(
    ("environ", "feasible", "verdict"),
    [
        ({}, "impossible", "not applicable"),
        ({"SUSPENSION_SHOCK_LENGTH": "3"}, "extrapolated", "unsupported"),
        # class D doubles class C's 0.177 m/s^2: above 0.315, where Annex C's second band begins
        (
            {"SUSPENSION_SHOCK_LENGTH": "3", "SUSPENSION_ROADS": "C,D"},
            "extrapolated",
            "differs",
        ),
    ],
)
def test_the_comfort_verdict_follows_the_shock_and_the_roads(environ, feasible, verdict):
    r = claims.results(inputs.current(environ))
    assert r.feasibility_640 == feasible
    assert r.verdict["comfort_640"] == verdict
    sag = float(640 * G / K)
    tested = 300 / 3065
    length = float(environ.get("SUSPENSION_SHOCK_LENGTH", 0.35))
    assert (sag > length) == (verdict == "not applicable") and sag > tested


def _write_spring(path, k):
    x = np.linspace(0.0, 0.1, 11)
    path.write_text(
        "force_N,displacement_m\n" + "".join(f"{k * d + (-1) ** i * 0.3:.4f},{d:.4f}\n" for i, d in enumerate(x))
    )
    return path


def _write_damper(path, c_rebound, c_compression=None):
    v = np.linspace(0.1, 1.0, 10)
    lines = [f"rebound,{s:.3f},{c_rebound * s + 20 + (-1) ** i:.3f}" for i, s in enumerate(v)]
    if c_compression is not None:
        lines += [f"compression,{-s:.3f},{-(c_compression * s + 20):.3f}" for s in v]
    path.write_text("stroke,velocity_m_per_s,force_N\n" + "\n".join(lines) + "\n")
    return path


def test_other_bench_files_move_the_slopes_outside_and_the_phrases_follow(tmp_path):
    env = {
        "SUSPENSION_SPRING_CSV": str(_write_spring(tmp_path / "stiff.csv", 20000.0)),
        "SUSPENSION_DAMPER_CSV": str(_write_damper(tmp_path / "hard.csv", 1500.0, 1800.0)),
    }
    r = claims.results(inputs.current(env))
    assert (r.k_paper_where, r.c_paper_where) == ("outside", "outside")
    assert r.verdict["k"] == r.verdict["c"] == "differs"
    assert r.tally["differs"] == 2 and r.tally_phrase["differs"] == "2 differ"
    assert r.tally_phrase["within_the_interval"] == "none lies within the 95 % confidence interval of its fit"
    assert r.bench_status == "files of your own, not the committed reconstruction"
    # the derived rows use the paper's printed k and c: the bench files do not move them
    assert r.verdict["m_critical"] == "reproduced" and r.tally["reproduced"] == 8


def test_a_rebound_only_damper_file_gives_the_claims(tmp_path):
    env = {"SUSPENSION_DAMPER_CSV": str(_write_damper(tmp_path / "rebound_only.csv", 700.0))}
    r = claims.results(inputs.current(env))
    assert r.c_fit == pytest.approx(700.0, rel=1e-3) and r.verdict["c"] in ("within the interval", "differs")


def test_a_heavy_scenario_brings_the_damping_ratio_into_the_papers_range():
    """zeta = 0.25 needs c^2/(4 k 0.25^2) = 639.5 kg on one shock: a scenario of 1300 kg per shock pair (the
    heaviest machine and riders the inputs allow, all on the rear wheel: (1000 + 300) kg - 15 kg over 2 shocks)."""
    env = {"SUSPENSION_MACHINE_MASS": "1000", "SUSPENSION_RIDER_MASS": "300", "SUSPENSION_REAR_SHARE": "1"}
    r = claims.results(inputs.current(env))
    inp = inputs.current(env)
    zeta = float(C / (2 * sp.sqrt(sp.nsimplify(inp.mass_per_shock) * K)))
    assert r.zeta_paper_shock == pytest.approx(zeta, rel=1e-14)
    assert 0.2 <= round(zeta, 5) <= 0.3 and r.zeta_paper_shock_where == "inside the range the paper states"


def test_range_phrase_every_branch_and_its_rounding():
    assert claims.range_phrase(0.31) == "above the range the paper states"
    assert claims.range_phrase(0.1999999) == "inside the range the paper states"  # written 0.200
    assert claims.range_phrase(0.19949) == "below the range the paper states"  # written 0.199
    assert claims.range_phrase(0.2) == claims.range_phrase(0.3) == "inside the range the paper states"


@pytest.mark.parametrize("verdict", table_module.VERDICTS)
def test_tally_phrase_agrees_with_its_count(verdict):
    phrases = [claims.tally_phrase(n, verdict) for n in (0, 1, 2, 13)]
    assert phrases[0].startswith("none ") and phrases[1].startswith("1 ") and phrases[3].startswith("13 ")
    assert phrases[0].split(" ", 1)[1] == phrases[1].split(" ", 1)[1]  # none and 1 take the singular
    assert phrases[2].split(" ", 1)[1] == phrases[3].split(" ", 1)[1] != phrases[1].split(" ", 1)[1]
    assert all(len(p.split()) <= 11 for p in phrases)


def test_tally_phrase_refuses_what_is_not_a_count_of_a_verdict():
    with pytest.raises(ValueError, match="verdict must be one of"):
        claims.tally_phrase(1, "cited")
    with pytest.raises(ValueError, match="a count is zero or more"):
        claims.tally_phrase(-1, "differs")


def test_the_tables_write_the_numbers_as_the_book_does_everywhere(committed):
    """The critical mass, the zeta = 0.25 mass and zeta at 40 kg with the paper's values, as
    quantities.py writes m_critical_paper, m_fig5_paper and zeta_40_paper on every page."""
    shown = committed.table
    assert shown.loc["m_critical", "Recomputed"][0] == "39.967\xa0kg"
    assert shown.loc["m_zeta_025", "Recomputed"][0] == "639.48\xa0kg"
    assert "zeta = 0.99959" in shown.loc["m_critical", "Verdict and reason"][1]
    assert shown.loc["c", "Recomputed"][0] == f"{committed.c_fit:.1f}\xa0N\xa0s/m"  # c_fit, 0.1 N s/m
    assert shown.loc["comfort_640", "Recomputed"][0] == f"static sag = {1e3 * committed.sag_640_paper:.0f}\xa0mm"


def test_the_summary_cites_the_erratum_of_the_claim_not_of_its_text(committed):
    brief = committed.summary
    assert list(brief.columns) == ["Statement of the paper", "Verdict", "The paper prints", "Recomputed"]
    assert brief.loc["m_critical", "Verdict"] == ("✓ reproduced", "see erratum 7")
    assert brief.loc["comfort_640", "Verdict"] == ("⊘ not applicable", "see erratum 11")
    assert brief.loc["zeta_automotive", "Verdict"] == "○ not checked"
    # a reason that mentions an erratum does not make the summary cite it: the field does
    item = dataclasses.replace(committed.items[0], note="see (erratum 3) in the text", erratum=None)
    shown = table_module.summary(table_module.claims_table([item]))
    assert shown.iloc[0]["Verdict"] == f"{table_module.MARKS[item.verdict]} {item.verdict}"


def test_a_complex_pair_is_shown_as_one_by_its_field_not_its_text(committed):
    pair = next(item for item in committed.items if item.key == "roots_50")
    as_text = dataclasses.replace(pair, form="text")
    renamed = dataclasses.replace(pair, printed="the roots -7 and 3.51 (as a pair)")
    shown = table_module.reading(table_module.claims_table([pair, as_text, renamed]))
    assert shown.iloc[0]["Recomputed"][0] == "−7.000 ± 3.507i\xa01/s"
    assert shown.iloc[1]["Recomputed"][0] == "−7.000, 3.507\xa01/s"
    assert shown.iloc[2]["Recomputed"][0] == "−7.000 ± 3.507i\xa01/s"


def test_a_claim_refuses_a_form_or_keys_that_do_not_fit():
    with pytest.raises(ValueError, match="form 'table' is not one of"):
        table_module.Claim("x", "Sec. 1", "s", "1", ("1",), (1.0,), "kg", "reproduced", "", form="table")
    with pytest.raises(ValueError, match="2 keys for 1 values"):
        table_module.Claim("x", "Sec. 1", "s", "1", ("1",), (1.0,), "kg", "reproduced", "", keys=("m_fig5", "m_fig5"))
    with pytest.raises(ValueError, match="quantity 'sag_fig5' is scaled"):
        table_module.Claim("x", "Sec. 1", "s", "1", ("1",), (1.0,), "mm", "reproduced", "", keys=("sag_fig5",))


def test_the_comfort_verdict_refuses_an_unknown_feasibility():
    with pytest.raises(ValueError, match="feasible must be one of"):
        table_module.comfort_verdict("fine", judge_comfort({"A": 0.1}))
    assert measures.FEASIBILITY[-1].endswith("impossible")


def test_every_pasted_field_renders_as_a_number_or_a_phrase(committed):
    for field in dataclasses.fields(committed):
        value = getattr(committed, field.name)
        items = value.items() if isinstance(value, dict) else [(None, value)]
        for key, item in items:
            name = field.name if key is None else f"{field.name}_{key}"
            if isinstance(item, str | int | float) or (isinstance(item, tuple) and name.endswith("_ci")):
                shown = report.rendered(name, item)
                assert len(str(shown).split()) <= report.MAX_WORDS, name
    assert str(report.rendered("zeta_paper_shock", committed.zeta_paper_shock)) == f"{committed.zeta_paper_shock:.3f}"
    assert str(report.rendered("aw_640_paper", committed.aw_640_paper)) == f"{committed.aw_640_paper:.3f}\xa0m/s²"
    assert str(report.rendered("tally_not_checked", 1)) == "1" and paper.FIG5_MASS == 640.0


def test_a_zero_width_interval_at_the_printed_value_agrees_with_the_page_s_phrase():
    """A perfect line in a user's file: the slope 3065 N/m up to rounding, an interval of zero width."""
    from types import SimpleNamespace

    from suspension.chapters.spring_test import where

    line = SimpleNamespace(slope=3065.0 * (1 + 1e-13), slope_ci=(3065.0 * (1 + 1e-13),) * 2)
    (row,) = [r for r in table_module.claims(k_fit=line) if r.key == "k"]
    assert where(line, 3065.0) == "inside" and row.verdict == "within the interval"
    far = SimpleNamespace(slope=3065.0 * (1 + 1e-6), slope_ci=(3065.0 * (1 + 1e-6),) * 2)
    (row,) = [r for r in table_module.claims(k_fit=far) if r.key == "k"]
    assert where(far, 3065.0) == "outside" and row.verdict == "differs"


@pytest.mark.parametrize("shock_length", [0.35, 3.0])
@pytest.mark.parametrize("a_w", [{"A": 0.045}, {"A": 0.2, "B": 0.4}])
def test_the_claims_table_grades_comfort_as_the_ride_chapter_does(shock_length, a_w):
    """Two chapters, one rule: the row's verdict and ride_comfort.comfort_claim's grade agree."""
    from suspension.chapters import ride_comfort

    graded = ride_comfort.comfort_claim(a_w, 640.0, 3065.0, 300 / 3065, shock_length)
    words = {
        "not applicable at this mass": "not applicable",
        "contradicted": "differs",
        "not contradicted": "unsupported",
    }
    rows = table_module.claims(ride=(judge_comfort(a_w), "a test ride"), shock_length=shock_length)
    (row,) = [r for r in rows if r.key == "comfort_640"]
    assert row.verdict == words[graded.verdict]
    assert row.reproduced == pytest.approx((graded.sag,), rel=1e-15)
