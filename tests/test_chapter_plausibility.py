"""The plausibility chapter's results (suspension.chapters.plausibility) against independent computations.

The references read the CSVs with the csv module and fit with exact rational arithmetic
(tests/test_fit.py's ``exact_fit``); the sag, the frequencies and the decay measures are written
out from their textbook formulas, and the settling time is found by bisection on the mpmath
solution of tests/reference.py, never with the package's loaders, fits or measures.
"""

import csv
import math
import pathlib
import re

import numpy as np
import pytest

from suspension import inputs, paper, report
from suspension.chapters import plausibility

from . import reference
from .test_fit import exact_fit

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING, DAMPER = ROOT / "data" / "spring_test.csv", ROOT / "data" / "damper_test.csv"
G = 9.80665  # standard gravity, by hand


def bench_reference(spring=SPRING, damper=DAMPER):
    """(k, c, largest deflection, largest load) from the files, by the csv module and exact fits."""
    with open(spring, newline="") as f:
        rows = list(csv.DictReader(f))
    scale = 1e-3 if "displacement_mm" in rows[0] else 1.0
    x = [float(r.get("displacement_m") or r["displacement_mm"]) * scale for r in rows]
    force = [float(r["force_N"]) for r in rows]
    with open(damper, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["stroke"] == "rebound"]
    v_scale = 1e-3 if "velocity_mm_per_s" in rows[0] else 1.0
    v = [float(r.get("velocity_m_per_s") or r["velocity_mm_per_s"]) * v_scale for r in rows]
    k = exact_fit(x, force)[0]
    c = exact_fit(v, [float(r["force_N"]) for r in rows])[0]
    return k, c, max(x), max(force)


def settling_reference(m, c, k, x0=0.1, v0=0.0, band=0.02):
    """The last time |x| = band |x0|, by a scan of the mpmath solution and bisection."""
    zeta = c / (2 * math.sqrt(m * k))
    wn = math.sqrt(k / m)
    slow = zeta * wn if zeta < 1 else wn * (zeta - math.sqrt(zeta * zeta - 1))  # the slowest decay rate
    t = np.linspace(0.0, 12.0 / slow, 4001)
    outside = np.abs(reference.response(t, m, c, k, x0, v0)) > band * abs(x0)
    last = int(np.nonzero(outside)[0][-1])
    lo, hi = float(t[last]), float(t[last + 1])
    for _ in range(60):
        mid = (lo + hi) / 2
        if abs(float(reference.response(np.array([mid]), m, c, k, x0, v0)[0])) > band * abs(x0):
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def _results(**environ):
    return plausibility.results(inputs.current(environ))


def test_the_committed_bench_every_mass_against_the_formulas():
    k, c, tested, load = bench_reference()
    r = _results()
    assert r.k_fit == pytest.approx(k, rel=1e-12) and r.c_fit == pytest.approx(c, rel=1e-12)
    assert r.tested_deflection == tested and r.tested_load == load and r.tested_mass == pytest.approx(load / G)
    m_fig5 = c * c / (4 * k * 0.25**2)
    masses = {"fig4_30": 30.0, "fig4_40": 40.0, "shock": 43.5, "fig4_50": 50.0, "fig5": m_fig5}
    masses["640_paper"] = 640.0
    assert [key for key, _, _ in r.rows] == list(masses)  # lightest first, the paper's 640 kg last
    assert r.m_fig5 == pytest.approx(m_fig5, rel=1e-12)
    for key, m in masses.items():
        k_, c_, tested_ = (3065.0, 700.0, 300.0 / 3065.0) if key == "640_paper" else (k, c, tested)
        sag = m * G / k_
        assert r.sag[key] == pytest.approx(sag, rel=1e-12)
        assert r.fn[key] == pytest.approx(math.sqrt(k_ / m) / (2 * math.pi), rel=1e-12)
        assert r.verdict[key] == ("tested" if sag <= tested_ else "extrapolated" if sag <= 0.35 else "impossible")
        zeta = c_ / (2 * math.sqrt(m * k_))
        if zeta < 1 - 1e-9:
            wd = math.sqrt(k_ / m) * math.sqrt(1 - zeta * zeta)
            assert r.period[key] == pytest.approx(2 * math.pi / wd, rel=1e-12)
            assert r.decrement[key] == pytest.approx(2 * math.pi * zeta / math.sqrt(1 - zeta * zeta), rel=1e-12)
            assert r.overshoot[key] == pytest.approx(math.exp(-zeta * math.pi / math.sqrt(1 - zeta * zeta)), rel=1e-9)
        else:
            assert key not in r.period and key not in r.decrement and key not in r.overshoot
        assert r.settling[key] == pytest.approx(settling_reference(m, c_, k_), rel=1e-9)
    assert r.zeta_fit["fig4_40"] == pytest.approx(c / (2 * math.sqrt(40 * k)), rel=1e-12)
    assert r.zeta_640_paper == pytest.approx(700 / (2 * math.sqrt(640 * 3065)), rel=1e-12)
    assert r.settling_estimate_fig5 == pytest.approx(4 / (0.25 * math.sqrt(k / m_fig5)), rel=1e-12)
    assert r.paper_tested_deflection == 300.0 / 3065.0 and r.shock_length == 0.35
    # the scenario's own mass per shock is an extrapolation, not impossible (issue 22, item 2)
    assert (r.verdict["fig4_30"], r.verdict["shock"], r.verdict["fig5"]) == ("tested", "extrapolated", "impossible")
    assert (r.shock_sickness, r.shock_car, r.fig5_sickness, r.fig5_car) == ("above", "within", "within", "below")
    assert r.bench_status == "a reconstruction, not the paper's measurements"


def test_the_tables_show_every_mass_as_the_book_writes_it():
    r = _results()
    sag = r.sag_table.set_index("mass")
    assert sag.loc["43.5\xa0kg (per shock)"].tolist() == ["139.1", "138.9 to 139.4", "extrapolated", "holds"]
    # one precision a column (issue 23): the sags to 0.1 mm, heavy or light, the damping ratios to 0.001
    assert sag.loc["635.2\xa0kg (Figure 5)"].tolist() == ["2032.0", "1999.3 to 2064.7", "impossible", "holds"]
    assert sag.loc["640\xa0kg (paper's k and c)"].tolist() == ["2047.7", "–", "impossible", "–"]
    decay = r.decay_table.set_index("mass")
    assert decay.loc["30\xa0kg (Figure 4)"].tolist() == ["1.150", "–", "–", "–", "0.74"]
    assert decay.loc["40\xa0kg (the paper's critical mass)", "overshoot (%)"] == "<\xa00.001"
    assert (
        decay.loc["635.2\xa0kg (Figure 5)", "ζ"] == "0.250"
        and decay.loc["635.2\xa0kg (Figure 5)", "overshoot (%)"] == "44.4"
    )
    assert decay.loc["640\xa0kg (paper's k and c)", "ζ"] == "0.250"
    for column in ("sag m g/k (mm)", "95 % interval (mm)"):  # every number of a column to 0.1 mm
        numbers = re.findall(r"\d+(?:\.\d+)?", " ".join(sag[column]))
        assert numbers and all(re.fullmatch(r"\d+\.\d", n) for n in numbers), (column, numbers)
    assert {len(z.split(".")[1]) for z in decay["ζ"]} == {3}
    cells = [str(v) for frame in (r.sag_table, r.decay_table) for v in frame.to_numpy().ravel()]
    assert max(len(cell.split()) for cell in cells) <= 6  # no cell is a sentence


def test_a_longer_shock_makes_the_figure_5_mass_an_extrapolation():
    r = _results(SUSPENSION_SHOCK_LENGTH="2.5")
    assert r.verdict["fig5"] == "extrapolated" and r.verdict["640_paper"] == "extrapolated"
    assert r.shock_length == 2.5


def test_other_bench_data_a_stiff_spring_in_mm_and_a_hard_damper(tmp_path):
    x = np.linspace(0.0, 0.12, 13)
    force = np.maximum(18000.0 * x + 40000.0 * x**2 + np.random.default_rng(1).normal(0.0, 2.0, x.size), 0)
    spring = tmp_path / "stiff $x$.csv"
    spring.write_text(
        "force_N,displacement_mm\n" + "".join(f"{f:.3f},{d * 1e3:.4f}\n" for f, d in zip(force, x, strict=True))
    )
    v = np.linspace(0.05, 1.0, 12)
    lines = [f"compression,{-s * 1e3:.1f},{-(1800.0 * s + 20.0):.1f}" for s in v]
    lines += [f"rebound,{s * 1e3:.1f},{1500.0 * s + 20.0:.1f}" for s in v]
    damper = tmp_path / "hard.csv"
    damper.write_text("stroke,velocity_mm_per_s,force_N\n" + "\n".join(lines) + "\n")
    k, c, tested, _ = bench_reference(spring, damper)
    r = _results(SUSPENSION_SPRING_CSV=str(spring), SUSPENSION_DAMPER_CSV=str(damper))
    assert r.k_fit == pytest.approx(k, rel=1e-9) and r.tested_deflection == pytest.approx(tested, rel=1e-12)
    m_fig5 = c * c / (4 * k * 0.0625)
    sag = m_fig5 * G / k
    assert tested < sag < 0.35 and r.verdict["fig5"] == "extrapolated"  # a heavy mass, no longer impossible
    assert r.verdict["fig4_30"] == "tested" and r.fn["fig5"] == pytest.approx(math.sqrt(k / m_fig5) / (2 * math.pi))
    assert (r.fig5_sickness, r.fig5_car) == ("above", "within")
    assert r.bench_status == "files of your own, not the committed reconstruction"
    assert r.bench_files == f"{spring} and {damper}"


def soft_spring(tmp_path, scale):
    """The committed spring test with its forces times ``scale``: a softer spring, whose Figure 5 mass is lighter."""
    import pandas as pd

    frame = pd.read_csv(SPRING)
    frame["force_N"] *= scale
    path = tmp_path / "soft_spring.csv"
    frame.to_csv(path, index=False)
    return path


# below the sickness band the Figure 5 mass of the committed files is over 1000 kg (zeta < 0.072), refused: a
# spring of a tenth of their rate puts zeta = 0.65 (939 kg) at 0.091 Hz
@pytest.mark.parametrize(
    ("zeta", "scale", "sickness", "car"),
    [
        ("0.65", 0.1, "below", "below"),
        ("0.25", 1, "within", "below"),
        ("0.6", 1, "above", "below"),
        ("0.99", 1, "above", "within"),
    ],
)
def test_the_frequency_words_of_the_figure_5_mass_follow_its_frequency(tmp_path, zeta, scale, sickness, car):
    spring = SPRING if scale == 1 else soft_spring(tmp_path, scale)
    k, c, _, _ = bench_reference(spring)
    r = _results(SUSPENSION_ZETA=zeta, SUSPENSION_SPRING_CSV=str(spring))
    fn = k * float(zeta) / (math.pi * c)  # sqrt(k/m)/2 pi at m = c^2/(4 k zeta^2)
    assert r.fn["fig5"] == pytest.approx(fn, rel=1e-12)
    assert (r.fig5_sickness, r.fig5_car) == (sickness, car)


def test_band_where_includes_the_ends_and_a_mass_above_both_bands():
    assert [plausibility.band_where(f, (1.0, 1.5)) for f in (0.999, 1.0, 1.5, 1.501)] == [
        "below",
        "within",
        "within",
        "above",
    ]
    k, _, _, _ = bench_reference()
    # a light mass per shock, on a wheel lighter still (the inputs refuse a sprung mass below the unsprung)
    r = _results(SUSPENSION_RIDER_MASS="1", SUSPENSION_MACHINE_MASS="40", SUSPENSION_UNSPRUNG_MASS="5")
    m = ((40 + 1) * 0.6 - 5) / 2
    assert r.mass_per_shock == pytest.approx(m) and r.fn["shock"] == pytest.approx(math.sqrt(k / m) / (2 * math.pi))
    assert (r.shock_sickness, r.shock_car, r.verdict["shock"]) == ("above", "above", "tested")


def test_a_mass_of_figure_4_with_a_point_and_the_pasted_fields():
    r = _results(SUSPENSION_MASSES="37.5")
    assert [key for key, _, _ in r.rows][:2] == ["fig4_37p5", "shock"]
    shown = {
        name: report.rendered(name, value)
        for name, value in (("sag_shock", r.sag["shock"]), ("fn_shock", r.fn["shock"]))
    }
    assert shown == {"sag_shock": "139.1\xa0mm", "fn_shock": "1.336\xa0Hz"}
    assert report.rendered("settling_fig5", r.settling["fig5"]) == "6.43\xa0s"
    assert report.rendered("shock_length", r.shock_length) == "350\xa0mm"
    assert report.rendered("paper_tested_deflection", r.paper_tested_deflection) == "98\xa0mm"
    assert r.verdict["fig4_37p5"] == ("tested" if 37.5 * G / r.k_fit <= r.tested_deflection else "extrapolated")
    assert paper.FIG5_MASS == 640.0


def test_a_critically_damped_mass_has_no_period_decrement_or_overshoot():
    k, c, _, _ = bench_reference()
    r = _results(SUSPENSION_MASSES=repr(c * c / (4 * k)))  # zeta = 1 up to rounding
    (key,) = [key for key, _, _ in r.rows if key.startswith("fig4_")]
    assert r.zeta_fit[key] == pytest.approx(1.0, abs=1e-12)
    assert key not in r.period and key not in r.decrement and key not in r.overshoot
    assert r.settling[key] == pytest.approx(settling_reference(c * c / (4 * k), c, k), rel=1e-9)
    row = r.decay_table.set_index("mass").iloc[0].tolist()
    assert row[:4] == ["1.000", "–", "–", "–"]


def test_a_rebound_only_damper_file_gives_the_same_masses(tmp_path):
    rows = [line for line in DAMPER.read_text().splitlines(keepends=True) if not line.startswith("compression")]
    damper = tmp_path / "rebound only.csv"
    damper.write_text("".join(rows))
    k, c, _, _ = bench_reference(SPRING, damper)
    r = _results(SUSPENSION_DAMPER_CSV=str(damper))
    assert r.c_fit == pytest.approx(c, rel=1e-12) and r.m_fig5 == pytest.approx(c * c / (4 * k * 0.0625), rel=1e-12)
    assert r.verdict == _results().verdict
    assert r.bench_status == "only the spring test is the committed reconstruction"


def test_the_sag_intervals_and_whether_each_grade_holds_across_them():
    """The sag m g / k of a fixed mass varies with k alone: its interval is m g over k's interval,
    whose ends the fit gives (Student's t); the grade straddles an edge that the interval crosses."""
    from suspension import fit
    from suspension.data import load_spring_test
    from suspension.uncertainty import Interval

    line = fit.spring_rate(load_spring_test(inputs.ROOT / "data" / "spring_test.csv"))
    r = _results()
    lo, hi = r.sag_ci["shock"]
    g = 9.80665
    # the delta method is linear in 1/k: m g / k -+ t s_k m g / k^2, close to m g / (k +- t s_k)
    half = (line.slope_ci[1] - line.slope) * r.mass_per_shock * g / line.slope**2
    assert (lo, hi) == pytest.approx((r.sag["shock"] - half, r.sag["shock"] + half), rel=1e-9)
    assert r.verdict_across["shock"] == "holds" and "640_paper" not in r.sag_ci
    edge = Interval(0.0979, 0.0975, 0.0985, 2e-4, 11.0, "delta")
    assert plausibility.across(edge, 0.09797, 0.35) == "straddles 97.97\xa0mm"
    assert plausibility.across(Interval(0.3, 0.2, 0.4, 0.05, 11.0, "delta"), 0.098, 0.35) == "straddles 350\xa0mm"
