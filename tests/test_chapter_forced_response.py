"""The forced-response chapter's results (suspension.chapters.forced_response) against independent computations.

The references fit the CSVs with exact rational arithmetic (tests/test_chapter_plausibility.py's
``bench_reference``), evaluate |H(j omega)| of H(s) = (c s + k)/(m s^2 + c s + k) with
scipy.signal, and find the peaks and the crossing T = 1 numerically (scipy.optimize on the
frequency response), never with suspension.forced.
"""

import math
import pathlib

import numpy as np
import pytest
from scipy import optimize, signal

from suspension import inputs, report
from suspension.chapters import forced_response

from .test_chapter_plausibility import SPRING, bench_reference, soft_spring


def _t(f, m, c, k):
    """|X/Y| at f (Hz), from scipy.signal's frequency response of the transfer function."""
    _, h = signal.freqresp(signal.lti([c, k], [m, c, k]), w=np.atleast_1d(2 * np.pi * np.asarray(f, float)))
    return np.abs(h)


def _argmax(fun, lo, hi):
    """The maximum of a one-peaked function on [lo, hi]: a scan, then a bounded Brent search."""
    grid = np.linspace(lo, hi, 2001)
    values = np.array([fun(x) for x in grid])
    i = int(np.argmax(values))
    bounds = (grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)])
    found = optimize.minimize_scalar(lambda x: -fun(x), bounds=bounds, method="bounded", options={"xatol": 1e-12})
    return float(found.x), float(-found.fun)


def _results(**environ):
    return forced_response.results(inputs.current(environ))


def _check(r, key, m, c, k):
    fn = math.sqrt(k / m) / (2 * math.pi)
    f_peak, t_peak = _argmax(lambda f: float(_t(f, m, c, k)[0]), 0.0, 2 * fn)
    assert r.resonance[key] == pytest.approx(f_peak, rel=1e-6)
    assert r.t_peak[key] == pytest.approx(t_peak, rel=1e-9)
    assert r.fn[key] == pytest.approx(fn, rel=1e-12)
    crossing = optimize.brentq(lambda f: float(_t(f, m, c, k)[0]) - 1, 1.01 * f_peak, 10 * fn, xtol=1e-14)
    assert r.isolation[key] == pytest.approx(crossing, rel=1e-9)  # T = 1 at sqrt(2) f_n
    assert r.accel_gain[key] == pytest.approx((2 * math.pi * 5.0) ** 2 * float(_t(5.0, m, c, k)[0]), rel=1e-9)

    def amplitude(f):  # the response to a unit force on the mass
        w = 2 * math.pi * f
        return 1 / math.hypot(k - m * w * w, c * w)

    zeta = c / (2 * math.sqrt(m * k))
    if zeta < 1 / math.sqrt(2):
        assert r.force_resonance[key] == pytest.approx(_argmax(amplitude, 1e-9, 2 * fn)[0], rel=1e-6)
    else:  # no peak: the amplitude only falls from its static value
        assert key not in r.force_resonance
        f = np.linspace(0.0, 3 * fn, 301)
        assert np.all(np.diff([amplitude(x) for x in f]) < 0)


def test_the_committed_bench_every_mass_against_the_frequency_response():
    k, c, _, _ = bench_reference()
    r = _results()
    m_fig5 = c * c / (4 * k * 0.25**2)
    masses = {"fig4_30": 30.0, "fig4_40": 40.0, "shock": 43.5, "fig4_50": 50.0, "fig5": m_fig5}
    assert [key for key, _ in r.rows] == [*masses, "640_paper"]
    for key, m in masses.items():
        _check(r, key, m, c, k)
    _check(r, "640_paper", 640.0, 700.0, 3065.0)
    assert r.m_fig5 == pytest.approx(m_fig5, rel=1e-12)
    assert r.zeta_fit["shock"] == pytest.approx(c / (2 * math.sqrt(43.5 * k)), rel=1e-12)
    assert r.zeta_640_paper == pytest.approx(700 / (2 * math.sqrt(640 * 3065)), rel=1e-12)
    assert r.damping == {
        "fig4_30": "overdamped",
        "fig4_40": "nearly critically damped",
        "shock": "nearly critically damped",
        "fig4_50": "underdamped",
        "fig5": "underdamped",
        "640_paper": "underdamped",
    }
    assert r.resonance_fig5_sickness == "within"  # 0.33 Hz
    assert r.force_peak_fig5 == "at " + report.rendered("force_resonance_fig5", r.force_resonance["fig5"])
    np.testing.assert_allclose(r.curves[-1][1], _t(r.f, m_fig5, c, k), rtol=1e-12)


def test_the_table_cells_are_short_and_say_none_without_a_force_peak():
    table = _results().table.set_index("mass")
    assert table.loc["30\xa0kg (Figure 4)", "force resonance (Hz)"] == "none"
    assert table.loc["635.2\xa0kg (Figure 5)"].tolist() == ["0.250", "0.332", "2.283", "0.327", "0.494", "35.0"]
    assert table.loc["640\xa0kg (paper's k and c)", "ζ"] == "0.250"  # one precision in the column (issue 23)
    assert {len(z.split(".")[1]) for z in table["ζ"]} == {3}
    assert "gain at 5 Hz ((m/s²)/m)" in table.columns
    assert max(len(str(v).split()) for v in table.reset_index().to_numpy().ravel()) <= 6


@pytest.mark.parametrize(
    ("zeta", "words"),
    [
        (0.5, "underdamped"),
        (0.93, "nearly critically damped"),
        (1.0, "critically damped"),
        (1.05, "just overdamped"),
        (1.3, "overdamped"),
    ],
)
def test_the_damping_words_of_masses_chosen_for_each_damping_ratio(zeta, words):
    k, c, _, _ = bench_reference()
    m = c * c / (4 * k * zeta * zeta)  # the mass with this damping ratio
    r = _results(SUSPENSION_MASSES=repr(m))
    (key,) = [key for key, _ in r.rows if key.startswith("fig4_")]
    assert r.zeta_fit[key] == pytest.approx(zeta, rel=1e-12)
    assert r.damping[key] == words
    assert forced_response.damping_words(zeta) == words


def test_the_edges_of_the_damping_words():
    words = forced_response.damping_words
    assert [words(z) for z in (0.8999, 0.9, 1 - 1e-10, 1 + 1e-10, 1.1, 1.1001)] == [
        "underdamped",
        "nearly critically damped",
        "critically damped",
        "critically damped",
        "just overdamped",
        "overdamped",
    ]


# a spring of a tenth of the committed rate: below the band, the committed files' Figure 5 mass is over 1000 kg
@pytest.mark.parametrize(
    ("zeta", "scale", "where"), [("0.65", 0.1, "below"), ("0.25", 1, "within"), ("0.6", 1, "above")]
)
def test_where_the_figure_5_resonance_lies_against_the_motion_sickness_band(tmp_path, zeta, scale, where):
    spring = SPRING if scale == 1 else soft_spring(tmp_path, scale)
    k, c, _, _ = bench_reference(spring)
    m = c * c / (4 * k * float(zeta) ** 2)
    r = _results(SUSPENSION_ZETA=zeta, SUSPENSION_SPRING_CSV=str(spring))
    f_peak = _argmax(lambda f: float(_t(f, m, c, k)[0]), 0.0, 2 * math.sqrt(k / m) / (2 * math.pi))[0]
    assert r.resonance["fig5"] == pytest.approx(f_peak, rel=1e-6)
    assert r.resonance_fig5_sickness == where


def test_a_figure_5_damping_ratio_above_the_force_peak_limit():
    r = _results(SUSPENSION_ZETA="0.8")
    assert r.force_peak_fig5 == "nowhere, as ζ ≥ 0.707" and "fig5" not in r.force_resonance
    assert r.table.set_index("mass").filter(like="Figure 5", axis=0)["force resonance (Hz)"].tolist() == ["none"]
    assert forced_response.force_peak(0.2, 0.7071) == "at 0.200\xa0Hz"  # just below 1/sqrt(2)


def test_other_bench_data_a_stiff_spring_in_mm_and_a_hard_damper(tmp_path):
    x = np.linspace(0.0, 0.12, 13)
    force = np.maximum(18000.0 * x + 40000.0 * x**2, 0)
    spring = tmp_path / "stiff.csv"
    spring.write_text(
        "force_N,displacement_mm\n" + "".join(f"{f:.3f},{d * 1e3:.4f}\n" for f, d in zip(force, x, strict=True))
    )
    v = np.linspace(0.05, 1.0, 12)
    lines = [f"compression,{-s * 1e3:.1f},{-(1800.0 * s + 20.0):.1f}" for s in v]
    lines += [f"rebound,{s * 1e3:.1f},{1500.0 * s + 20.0:.1f}" for s in v]
    damper = tmp_path / "hard.csv"
    damper.write_text("stroke,velocity_mm_per_s,force_N\n" + "\n".join(lines) + "\n")
    k, c, _, _ = bench_reference(spring, damper)
    r = _results(SUSPENSION_SPRING_CSV=str(spring), SUSPENSION_DAMPER_CSV=str(damper))
    _check(r, "shock", 43.5, c, k)
    _check(r, "fig5", c * c / (4 * k * 0.0625), c, k)
    assert r.damping["fig4_30"] == forced_response.damping_words(c / (2 * math.sqrt(30 * k)))
    assert r.resonance_fig5_sickness == "above"  # a stiff spring: the Figure 5 mass resonates above 0.5 Hz
    assert r.bench_status == "files of your own, not the committed reconstruction"


def test_a_rebound_only_damper_file(tmp_path):
    damper = tmp_path / "rebound only.csv"
    lines = (pathlib.Path(__file__).resolve().parents[1] / "data" / "damper_test.csv").read_text().splitlines(True)
    damper.write_text("".join(line for line in lines if not line.startswith("compression")))
    k, c, _, _ = bench_reference(damper=damper)
    r = _results(SUSPENSION_DAMPER_CSV=str(damper))
    _check(r, "fig5", c * c / (4 * k * 0.0625), c, k)
    assert r.resonance_fig5_sickness == "within" and r.force_peak_fig5.startswith("at ")


def test_the_gain_frequency_is_where_the_comfort_weighting_is_near_its_peak():
    # The page says so: W_k (ISO 2631-1, comfort) is within 90 % of its peak there.
    from suspension import comfort

    peak = comfort.weighting_magnitude(np.geomspace(0.1, 100.0, 20001), "k").max()
    at = comfort.weighting_magnitude(np.array([forced_response.GAIN_FREQUENCY]), "k")[0]
    assert at >= 0.9 * peak
