"""The ride-comfort chapter's results (suspension.chapters.ride_comfort) against independent computations.

The references read the CSVs with the csv module and fit with exact rational arithmetic
(tests/test_fit.py's ``exact_fit``). The weightings W_k and W_f are written out here from the
four factors of ISO 2631-1 Annex A, the transfer functions of both models from their equations of
motion, and every a_w is an adaptive quadrature (``scipy.integrate.quad`` in ln f) of the road's
spectrum through them, never the package's gains, weightings or rules. The quarter car's modes
come from sympy's roots of its characteristic polynomial, the Annex C reactions from the table of
bands typed here.
"""

import csv
import itertools
import math
import pathlib

import numpy as np
import pytest
import sympy as sp
from scipy import integrate, optimize

from suspension import inputs, measures, paper, report
from suspension.chapters import ride_comfort
from suspension.chapters.ride_comfort import comfort_claim

from .test_fit import exact_fit

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING, DAMPER = ROOT / "data" / "spring_test.csv", ROOT / "data" / "damper_test.csv"
G = 9.80665
SPEED = 50 / 3.6
M_U, K_T = 7.5, 75e3  # the scenario's rear 15 kg and 150 kN/m shared by two shocks
G_D = {"A": 16e-6, "B": 64e-6, "C": 256e-6}  # ISO 8608 geometric means at n0 = 0.1 cycles/m
# ISO 2631-1 Annex C, typed here: (reaction, from, to) in m/s^2, lower edge included
ANNEX_C = [
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, math.inf),
]
# ISO 2631-1 Annex A parameters: f1, f2, f3, f4, Q4, f5, Q5, f6, Q6
W_K = (0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91)
W_F = (0.08, 0.63, math.inf, 0.25, 0.86, 0.0625, 0.80, 0.1, 0.80)


def weighting(f, p):
    """|W| at f (Hz): high pass, low pass, acceleration-velocity transition, upward step."""
    f1, f2, f3, f4, q4, f5, q5, f6, q6 = p
    s = 2j * np.pi * np.asarray(f, dtype=float)
    w = {n: 2 * np.pi * v for n, v in zip((1, 2, 3, 4, 5, 6), (f1, f2, f3, f4, f5, f6), strict=True)}
    high = 1 / (1 + math.sqrt(2) * w[1] / s + (w[1] / s) ** 2)
    low = 1 / (1 + math.sqrt(2) * s / w[2] + (s / w[2]) ** 2)
    transition = (1 + (0 if math.isinf(f3) else s / w[3])) / (1 + s / (q4 * w[4]) + (s / w[4]) ** 2)
    step = (s * s + s * w[5] / q5 + w[5] ** 2) / (s * s + s * w[6] / q6 + w[6] ** 2)
    return np.abs(high * low * transition * step)


def h_one(f, m, c, k):
    s = 2j * np.pi * f
    return (c * s + k) / (m * s * s + c * s + k)


def h_quarter(f, m_s, m_u, k, c, k_t):
    """X_s / Y from m_s x_s'' = -k(x_s - x_u) - c(x_s' - x_u'), m_u x_u'' = ... - k_t(x_u - y)."""
    s = 2j * np.pi * f
    a = np.array([[m_s * s * s + c * s + k, -(c * s + k)], [-(c * s + k), m_u * s * s + c * s + k + k_t]])
    return np.linalg.solve(a, np.array([0.0, k_t]))[0]


def aw_reference(h, road, p=W_K, speed=SPEED, lo=None, hi=None, g_factor=1.0):
    """sqrt of the integral of |W|^2 (2 pi f)^4 |H|^2 G_d(f/V)/V over the band, by quad in ln f."""
    lo = 0.011 * speed if lo is None else lo
    hi = 2.83 * speed if hi is None else hi

    def integrand(u):
        f = math.exp(u)
        psd = g_factor * G_D[road] * (f / speed / 0.1) ** -2 / speed
        return float(weighting(f, p) ** 2 * (2 * np.pi * f) ** 4 * abs(h(f)) ** 2 * psd * f)

    edges = np.log(np.geomspace(lo, hi, 60))
    return math.sqrt(
        sum(integrate.quad(integrand, a, b, epsabs=0, epsrel=1e-12, limit=200)[0] for a, b in itertools.pairwise(edges))
    )


def annex_c(a_w):
    return " / ".join(name for name, lo, hi in ANNEX_C if lo <= a_w < hi)


def bench_reference(spring=SPRING, damper=DAMPER):
    """(k, c rebound, c compression or None, largest deflection), by the csv module and exact fits."""
    with open(spring, newline="") as f:
        rows = list(csv.DictReader(f))
    scale = 1e-3 if "displacement_mm" in rows[0] else 1.0
    x = [float(r.get("displacement_m") or r["displacement_mm"]) * scale for r in rows]
    k = exact_fit(x, [float(r["force_N"]) for r in rows])[0]
    with open(damper, newline="") as f:
        rows = list(csv.DictReader(f))
    v_scale = 1e-3 if "velocity_mm_per_s" in rows[0] else 1.0
    slopes = {}
    for stroke in ("rebound", "compression"):
        mine = [r for r in rows if r["stroke"] == stroke]
        if mine:
            v = [float(r.get("velocity_m_per_s") or r["velocity_mm_per_s"]) * v_scale for r in mine]
            slopes[stroke] = exact_fit(v, [float(r["force_N"]) for r in mine])[0]
    return k, slopes["rebound"], slopes.get("compression"), max(x)


def _results(**environ):
    return ride_comfort.results(inputs.current(environ))


@pytest.fixture(scope="module")
def committed():
    return _results()


@pytest.fixture(scope="module")
def reference_bench():
    return bench_reference()


def _write_other_bench(folder, rebound_only=False):
    """A stiff progressive spring in mm and a harder damper in mm/s, compression above rebound."""
    rng = np.random.default_rng(8608)
    x = np.linspace(0.0, 0.12, 13)
    force = np.maximum(18000.0 * x + 40000.0 * x**2 + rng.normal(0.0, 2.0, x.size), 0.0)
    force[0] = 0.0
    spring = folder / "stiff $spring$.csv"
    spring.write_text(
        "force_N,displacement_mm\n" + "".join(f"{f:.1f},{d * 1e3:.3f}\n" for f, d in zip(force, x, strict=True))
    )
    v = np.linspace(0.05, 1.0, 12)
    lines = []
    strokes = (("rebound", 1500.0, 1.0),) if rebound_only else (("compression", 1800.0, -1.0), ("rebound", 1500.0, 1.0))
    for stroke, c, sign in strokes:
        f = sign * (c * v + 20.0) + rng.normal(0.0, 5.0, v.size)
        lines += [f"{stroke},{sign * s * 1e3:.1f},{value:.0f}\n" for s, value in zip(v, f, strict=True)]
    damper = folder / ("rebound_only.csv" if rebound_only else "hard_damper.csv")
    damper.write_text("stroke,velocity_mm_per_s,force_N\n" + "".join(lines))
    return spring, damper


# --- the committed data ------------------------------------------------------------------------


def test_the_rates_are_the_exact_fits_of_the_two_files(committed, reference_bench):
    k, c, c_comp, tested = reference_bench
    assert committed.k_fit == pytest.approx(k, rel=1e-12) and committed.c_fit == pytest.approx(c, rel=1e-12)
    assert committed.c_comp_fit == pytest.approx(c_comp, rel=1e-12)
    assert committed.tested_deflection == tested
    assert committed.bench_status == "a reconstruction, not the paper's measurements"
    assert committed.bench_files == "data/spring_test.csv and data/damper_test.csv"
    assert committed.m_fig5 == pytest.approx(c * c / (4 * k * 0.25**2), rel=1e-12)
    assert committed.fn_fig5 == pytest.approx(math.sqrt(k / committed.m_fig5) / (2 * math.pi), rel=1e-12)


def test_the_quarter_car_and_the_one_mass_a_w_against_a_quadrature(committed, reference_bench):
    k, c, _, _ = reference_bench
    masses = {mass.key: mass.m for mass in committed.masses}
    assert list(masses) == ["shock", "fig5", "fig4_30", "fig4_40", "fig4_50"]
    assert masses["shock"] == 43.5 and masses["fig4_40"] == 40.0
    for key in ("shock", "fig5", "fig4_30"):
        m = masses[key]
        for road in ("A", "C"):
            quarter = aw_reference(lambda f, m=m: h_quarter(f, m, M_U, k, c, K_T), road)
            one = aw_reference(lambda f, m=m: h_one(f, m, c, k), road)
            assert committed.aw[key, road] == pytest.approx(quarter, rel=1e-6), (key, road)
            assert committed.aw_one[key, road] == pytest.approx(one, rel=1e-7), (key, road)
    # a linear model on roads four times rougher from class to class: a_w doubles
    for key in masses:
        assert committed.aw[key, "B"] == pytest.approx(2 * committed.aw[key, "A"], rel=1e-12)
    assert round(committed.aw["shock", "A"], 3) == 0.681


def test_every_reaction_is_read_from_annex_c(committed):
    assert len(committed.aw) == committed.n_ride_cases == 15
    for case, a_w in committed.aw.items():
        assert committed.reaction[case] == annex_c(a_w), case
    same = sum(annex_c(committed.aw[case]) == annex_c(committed.aw_one[case]) for case in committed.aw)
    assert committed.n_same_labels == same == 15
    assert committed.reaction_best["shock"] == annex_c(committed.aw["shock", "A"]) == "fairly uncomfortable"
    assert committed.reaction_worst["fig5"] == "not uncomfortable"
    cells = committed.comfort_table
    assert (cells.loc[0, "nearest edge (m/s²)"], cells.loc[0, "distance to it"]) == ("0.63", "+8.1\xa0%")
    assert (cells.loc[3, "nearest edge (m/s²)"], cells.loc[3, "distance to it"]) == ("0.315", "\N{MINUS SIGN}86\xa0%")
    assert cells.loc[0, "a_w one mass (m/s²)"] == "0.630"


def test_the_same_labels_are_given_with_their_margin_to_the_knife_edge(committed):
    """All 15 cases agree, but one value sits 0.05 % above the 0.63 m/s² edge: the page says so."""
    edges = sorted({e for _, lo, hi in ANNEX_C for e in (lo, hi) if 0 < e < math.inf})
    values = [*committed.aw.values(), *committed.aw_one.values()]
    nearest = min(values, key=lambda a: min(abs(a / e - 1) for e in edges))
    assert committed.aw_nearest == nearest == committed.aw_one["shock", "A"]
    assert round(committed.aw_nearest, 4) == 0.6303
    assert committed.edge_margin_nearest == pytest.approx(nearest / 0.63 - 1, rel=1e-12)
    assert (committed.nearest_side, committed.nearest_edge) == ("above", "0.63\xa0m/s²")
    assert committed.nearest_case == "one mass, 43.5\xa0kg, class A"
    assert report.rendered("edge_margin_nearest", committed.edge_margin_nearest) == "0.052\xa0%"


def test_the_quarter_car_modes_are_the_roots_of_its_quartic(committed, reference_bench):
    k, c, _, _ = reference_bench
    m_s = 43.5
    s = sp.Symbol("s")
    quartic = sp.Poly(
        sp.expand(
            sp.Matrix([[m_s * s**2 + c * s + k, -(c * s + k)], [-(c * s + k), M_U * s**2 + c * s + k + K_T]]).det()
        ),
        s,
    )
    roots = [complex(z) for z in quartic.nroots(n=30)]
    pairs = sorted((abs(z), -z.real / abs(z), abs(z.imag)) for z in roots if z.imag > 0)
    (w_body, z_body, d_body), (w_wheel, z_wheel, d_wheel) = pairs
    two_pi = 2 * math.pi
    assert committed.f_body == pytest.approx(w_body / two_pi, rel=1e-9)
    assert committed.zeta_body == pytest.approx(z_body, rel=1e-9)
    assert committed.fd_body == pytest.approx(d_body / two_pi, rel=1e-9)
    assert committed.f_wheel == pytest.approx(w_wheel / two_pi, rel=1e-9)
    assert committed.zeta_wheel == pytest.approx(z_wheel, rel=1e-9)
    assert committed.fd_wheel == pytest.approx(d_wheel / two_pi, rel=1e-9)
    assert committed.f_hop == pytest.approx(math.sqrt((k + K_T) / M_U) / two_pi, rel=1e-12)
    shown = [report.rendered(name, getattr(committed, name)) for name in ("f_wheel", "zeta_wheel", "fd_wheel", "f_hop")]
    assert shown == ["14.9\xa0Hz", "0.49", "13.0\xa0Hz", "16.2\xa0Hz"]


def test_modes_of_an_overdamped_pair_and_of_a_nearly_rigid_wheel():
    from suspension import quarter_car

    # a stiff damper: the body's roots are real; sympy's roots paired in order of size
    m_s, m_u, k, c, k_t = 43.5, 7.5, 3065.0, 20000.0, 75e3
    s = sp.Symbol("s")
    roots = sorted(
        (
            complex(z)
            for z in sp.Poly(
                m_s * m_u * s**4
                + (m_s + m_u) * c * s**3
                + ((m_s + m_u) * k + k_t * m_s) * s**2
                + k_t * c * s
                + k_t * k,
                s,
            ).nroots(n=30)
        ),
        key=abs,
    )
    real = [z.real for z in roots if abs(z.imag) < 1e-9]
    assert len(real) == 2
    body, wheel = quarter_car.modes(m_s, m_u, k, c, k_t)
    w = math.sqrt(real[0] * real[1])
    assert body.natural == pytest.approx(w / (2 * math.pi), rel=1e-9)
    assert body.zeta == pytest.approx(-(real[0] + real[1]) / (2 * w), rel=1e-9) and body.damped == 0.0
    assert wheel.zeta < 1 < body.zeta
    # a light wheel on a stiff tyre: the body mode is the one-mass model's
    body, _ = quarter_car.modes(50.0, 1e-3, 3065.0, 700.0, 1e9)
    assert body.natural == pytest.approx(math.sqrt(3065.0 / 50.0) / (2 * math.pi), rel=1e-5)
    assert body.zeta == pytest.approx(700.0 / (2 * math.sqrt(3065.0 * 50.0)), rel=1e-5)
    with pytest.raises(ValueError, match="single numbers"):
        quarter_car.modes([43.5, 50.0], 7.5, k, 700.0, k_t)


def test_the_gain_ratio_peaks_where_a_scalar_search_finds_it(committed, reference_bench):
    k, c, _, _ = reference_bench

    def ratio(f):
        return abs(h_quarter(f, 43.5, M_U, k, c, K_T) / h_one(f, 43.5, c, k))

    found = optimize.minimize_scalar(
        lambda u: -ratio(math.exp(u)), bounds=(math.log(3), math.log(30)), method="bounded", options={"xatol": 1e-10}
    )
    assert committed.gain_ratio["max"] == pytest.approx(ratio(math.exp(found.x)), rel=1e-5)
    assert committed.f_ratio_max == pytest.approx(math.exp(found.x), rel=3e-3)
    assert report.rendered("gain_ratio_max", committed.gain_ratio["max"]) == "133\xa0%"
    assert report.rendered("f_ratio_max", committed.f_ratio_max) == "10.8\xa0Hz"
    assert committed.peak_side == "below"
    np.testing.assert_allclose(committed.gain_qc / committed.gain_one, [ratio(f) for f in committed.f], rtol=1e-9)
    assert committed.gain_ratio["top"] == pytest.approx(ratio(committed.f_plot_top), rel=1e-9)
    apart = [f for f in committed.f if abs(ratio(f) - 1) > 0.1]
    assert committed.f_part == apart[0] and committed.parting == "up to 2.3\xa0Hz"


def test_the_wf_weighting_peaks_where_its_docstring_says():
    from suspension import comfort

    found = optimize.minimize_scalar(
        lambda u: -weighting(math.exp(u), W_F),
        bounds=(math.log(0.05), math.log(1.0)),
        method="bounded",
        options={"xatol": 1e-12},
    )
    peak, at = float(weighting(math.exp(found.x), W_F)), math.exp(found.x)
    assert (round(peak, 3), round(at, 3)) == (1.014, 0.174)  # "about 1.014 at about 0.175 Hz"
    assert float(comfort.wf_weighting(at)) == pytest.approx(peak, rel=1e-12)
    assert "about 1.014, at about\n    0.175 Hz" in comfort.wf_weighting.__doc__
    for f in (0.1, 1.0, 6.3, 20.0):
        assert float(comfort.wk_weighting(f)) == pytest.approx(float(weighting(f, W_K)), rel=1e-12)


def test_the_motion_sickness_dose_against_its_formulas(committed, reference_bench):
    k, c, _, _ = reference_bench
    for key, m in (("shock", 43.5), ("fig5", committed.m_fig5)):
        a_wf = aw_reference(lambda f, m=m: h_quarter(f, m, M_U, k, c, K_T), "C", p=W_F)
        assert committed.awf[key, "C"] == pytest.approx(a_wf, rel=1e-6)
        assert committed.msdv[key, "C"] == pytest.approx(a_wf * 60.0, rel=1e-6)  # T = 3600 s
        assert committed.vomit[key, "C"] == pytest.approx(a_wf * 60.0 / 3, rel=1e-6)
    worst = max(committed.msdv, key=committed.msdv.get)
    assert worst == ("fig5", "C") and committed.msdv_max == committed.msdv[worst]
    assert committed.msdv_max_case == "635.2\xa0kg, class C"
    assert committed.fn_fig5_band == "inside" and committed.vomit_worst["fig5"] == committed.vomit["fig5", "C"]
    assert report.rendered("ms_exposure", committed.ms_exposure) == "1\xa0h"


def test_the_spring_carries_the_masses_per_shock_only_by_extrapolation(committed, reference_bench):
    k, _, _, tested = reference_bench
    for mass in committed.masses:
        sag = mass.m * G / k
        assert committed.sag[mass.key] == pytest.approx(sag, rel=1e-12)
        expected = measures.FEASIBILITY[0 if sag <= tested else 1 if sag <= 0.35 else 2]
        assert committed.feasibility[mass.key] == expected
    assert committed.feasibility["shock"] == "an extrapolation beyond the tested deflection"
    assert committed.feasibility["fig4_30"] == "within the tested deflection"
    assert committed.feasibility["fig5"] == "longer than a whole shock: impossible"


def test_the_paper_comfort_claim_is_not_applicable_at_the_figure_5_mass(committed, reference_bench):
    """Issue 22: one shock cannot carry the zeta = 0.25 mass, so its comfort claim is not graded on comfort."""
    assert committed.comfort_verdict == "not applicable at this mass"
    assert committed.comfort_verdict_paper == "not applicable at this mass"
    assert committed.claim.judgement.verdict == "not contradicted"  # the numbers, kept as an illustration
    assert committed.claim.judgement.largest == committed.aw["fig5", "C"] == committed.aw_worst["fig5"]
    assert committed.claim_paper.sag == pytest.approx(640.0 * G / 3065.0, rel=1e-12)
    assert committed.feasibility_paper == "longer than a whole shock: impossible"
    paper_aw = aw_reference(lambda f: h_quarter(f, 640.0, M_U, 3065.0, 700.0, K_T), "C")
    assert committed.claim_paper.judgement.largest == pytest.approx(paper_aw, rel=1e-6)


@pytest.mark.parametrize(
    ("a_w", "m", "ratio", "verdict", "feasible"),
    [
        ({"A": 0.2, "B": 0.3}, 25.0, 1.0, "not contradicted", 0),  # sag 80 mm
        ({"A": 0.2, "B": 0.4}, 25.0, 1.0, "contradicted", 0),
        ({"A": 0.2, "B": 0.4}, 43.5, 1.0, "contradicted", 1),  # sag 139 mm
        ({"A": 0.1}, 43.5, 1.0, "not contradicted", 1),
        ({"A": 0.1}, 640.0, 1.0, "not applicable at this mass", 2),  # sag 2.05 m
        ({"A": 2.0}, 640.0, 1.0, "not applicable at this mass", 2),
        ({"A": 0.1}, 25.0, 0.8, "not contradicted", 1),  # the spring carries 25/0.8 kg: sag 100 mm
        ({"A": 0.1}, 100.0, 1.0, "not contradicted", 2 - 1),  # sag 320 mm, within the 350 mm shock
        ({"A": 0.1}, 112.0, 1.0, "not applicable at this mass", 2),  # sag 358 mm
    ],
)
def test_comfort_claim_grades_each_branch(a_w, m, ratio, verdict, feasible):
    claim = comfort_claim(a_w, m, 3065.0, 0.098, 0.35, ratio)
    assert claim.verdict == verdict and claim.feasibility == measures.FEASIBILITY[feasible]
    assert claim.sag == pytest.approx(m * G / (ratio * 3065.0), rel=1e-12)
    assert claim.verdict in ride_comfort.COMFORT_CLAIM


def test_comfort_claim_refuses_bad_arguments():
    with pytest.raises(ValueError, match="motion_ratio"):
        comfort_claim({"A": 0.1}, 40.0, 3065.0, 0.098, 0.35, 0.0)
    with pytest.raises(ValueError, match="at least one road"):
        comfort_claim({}, 40.0, 3065.0, 0.098, 0.35)
    with pytest.raises(ValueError, match="shorter than the tested deflection"):
        comfort_claim({"A": 0.1}, 40.0, 3065.0, 0.5, 0.35)


def test_the_road_band_study_against_a_quadrature(committed, reference_bench):
    k, c, _, _ = reference_bench
    frame = committed.band_values
    assert list(frame["f_top"]) == pytest.approx([10.0, 20.0, 2.83 * SPEED, 40.0, 80.0])
    assert list(frame["band"]) == ["cut", "cut", "whole band", "extended", "extended"]
    lo = 0.011 * SPEED
    for i, top in enumerate(frame["f_top"]):
        one = aw_reference(lambda f: h_one(f, 43.5, c, k), "B", lo=lo, hi=top)
        quarter = aw_reference(lambda f: h_quarter(f, 43.5, M_U, k, c, K_T), "B", lo=lo, hi=top)
        assert frame["a_w one mass (m/s²)"][i] == pytest.approx(one, rel=1e-6)
        assert frame["a_w quarter car (m/s²)"][i] == pytest.approx(quarter, rel=1e-6)
    whole = frame.iloc[2]
    assert committed.band_change["cut_one"] == pytest.approx(1 - frame.iloc[0, 2] / whole.iloc[2], rel=1e-12)
    assert committed.band_change["ext_qc"] == pytest.approx(frame.iloc[-1, 3] / whole.iloc[3] - 1, rel=1e-9)
    assert committed.f_band_top == {"lo": 10.0, "hi": 80.0}
    # the one-mass model passes what the tyre filters: it depends more on the band's upper edge
    assert committed.band_change["ext_one"] > 10 * committed.band_change["ext_qc"]


def test_the_sensitivity_study_against_a_quadrature(committed, reference_bench):
    k, c, c_comp, _ = reference_bench
    frame = committed.sensitivity.set_index(["key", "change", "value"])
    shock = frame.loc["shock"]
    assert list(committed.sensitivity_table["a_w A (m/s²)"]) == [f"{a:.3f}" for a in shock["A"]]
    cases = {
        ("unsprung mass", "3.75\xa0kg (÷ 2)"): dict(m_u=3.75),
        ("tyre stiffness", "150\xa0kN/m (× 2)"): dict(k_t=150e3),
        ("motion ratio", "0.8"): dict(k=0.64 * k, c=0.64 * c),
        ("damping", "compression c"): dict(c=c_comp),
    }
    for (change, value), over in cases.items():
        p = dict(m_u=M_U, k_t=K_T, k=k, c=c) | over
        for road in ("A", "C"):
            want = aw_reference(lambda f, p=p: h_quarter(f, 43.5, p["m_u"], p["k"], p["c"], p["k_t"]), road)
            assert shock.loc[(change, value), road] == pytest.approx(want, rel=1e-6), (change, road)
    for value, factor in (("lower bound, G_d ÷ 2", 0.5), ("upper bound, G_d × 2", 2.0)):
        want = aw_reference(lambda f: h_quarter(f, 43.5, M_U, k, c, K_T), "A", g_factor=factor)
        assert shock.loc[("road in its class", value), "A"] == pytest.approx(want, rel=1e-6)
        assert want == pytest.approx(committed.aw["shock", "A"] * math.sqrt(factor), rel=1e-6)
    moved = 0
    for (key, change, _), row in frame.iterrows():
        if change == "as configured":
            continue
        roads = [road for road in "ABC" if annex_c(row[road]) != annex_c(committed.aw[key, road])]
        assert row["changed"] == (", ".join(roads) or "none")
        moved += len(roads)
    assert sum(committed.n_changed.values()) == moved and committed.n_variant_cases == {"shock": 24, "fig5": 24}
    assert committed.n_changed["fig5"] == 0  # the stiff body of 635 kg stays "not uncomfortable" throughout
    # issue 22: with r^2 = 0.64 class A goes from 0.681 to 0.527 m/s^2 and its label changes
    assert (round(committed.aw["shock", "A"], 3), round(committed.aw_mr["shock"], 3)) == (0.681, 0.527)
    assert (
        committed.reaction_mr["shock"]
        == "a little uncomfortable / fairly uncomfortable"
        != committed.reaction_best["shock"]
    )


def test_the_time_domain_ride_agrees_with_the_spectrum(committed):
    assert committed.ride_road == "B" and committed.aw_spectral == committed.aw_one["shock", "B"]
    assert committed.aw_time == committed.ride["rms_w"]
    assert committed.ride_gap == pytest.approx(abs(committed.aw_time / committed.aw_spectral - 1), rel=1e-12)
    assert committed.ride_gap < 0.01
    trace = committed.ride_trace
    assert trace["t"][-1] <= 10.0 < committed.ride["t"][-1] and trace["rms_w"] == committed.aw_time
    acc_w = np.asarray(committed.ride["acc_w"])
    assert math.sqrt(float(np.mean(acc_w**2))) == pytest.approx(committed.aw_time, rel=1e-12)


# --- other settings and other data ---------------------------------------------------------------


def test_a_motion_ratio_scales_the_rates_at_the_wheel_and_the_spring_s_load(committed, reference_bench):
    k, c, _, _ = reference_bench
    r = _results(SUSPENSION_MOTION_RATIO="0.8")
    want = aw_reference(lambda f: h_quarter(f, 43.5, M_U, 0.64 * k, 0.64 * c, K_T), "A")
    assert r.aw["shock", "A"] == pytest.approx(want, rel=1e-6)
    assert r.aw["shock", "A"] == pytest.approx(committed.aw_mr["shock"], rel=1e-12)
    assert r.reaction["shock", "A"] == "a little uncomfortable / fairly uncomfortable"
    assert r.sag["shock"] == pytest.approx(43.5 * G / (0.8 * k), rel=1e-12)
    assert r.motion_ratio == 0.8 and r.motion_ratio_variant == pytest.approx(0.64)
    assert r.m_fig5 == committed.m_fig5  # the Figure 5 mass is the paper's construction, at the shock
    assert r.fn_fig5 == pytest.approx(0.8 * committed.fn_fig5, rel=1e-12)


def test_a_single_road_and_a_longer_shock(committed):
    r = _results(SUSPENSION_ROADS="B", SUSPENSION_SHOCK_LENGTH="3")
    assert (r.roads_named, r.road_best, r.road_worst, r.ride_road) == ("class B", "B", "B", "B")
    assert r.n_ride_cases == 5 and list(r.sensitivity_table.columns)[2] == "a_w B (m/s²)"
    # with a 3 m shock the Figure 5 mass is only an extrapolation, so the claim is graded by comfort
    assert r.feasibility["fig5"] == "an extrapolation beyond the tested deflection"
    assert r.comfort_verdict == "not contradicted"
    assert r.aw["shock", "B"] == committed.aw["shock", "B"]


def test_other_bench_data_a_stiff_spring_and_a_hard_damper(tmp_path):
    spring, damper = _write_other_bench(tmp_path)
    k, c, c_comp, tested = bench_reference(spring, damper)
    r = _results(SUSPENSION_SPRING_CSV=str(spring), SUSPENSION_DAMPER_CSV=str(damper))
    assert r.k_fit == pytest.approx(k, rel=1e-12) and r.c_comp_fit == pytest.approx(c_comp, rel=1e-12)
    assert c_comp > c
    assert r.bench_status == "files of your own, not the committed reconstruction"
    m5 = c * c / (4 * k * 0.25**2)
    assert r.m_fig5 == pytest.approx(m5, rel=1e-12)
    sag = m5 * G / k
    assert tested < sag < 0.35 and r.feasibility["fig5"] == "an extrapolation beyond the tested deflection"
    a_w = {road: aw_reference(lambda f: h_quarter(f, m5, M_U, k, c, K_T), road) for road in "ABC"}
    worse = [road for road in "ABC" if annex_c(a_w[road]) != "not uncomfortable"]
    assert r.comfort_verdict == ("contradicted" if worse else "not contradicted")
    assert r.comfort_verdict_paper == "not applicable at this mass"
    assert "damping" in set(r.sensitivity["change"])
    for case, value in r.aw.items():
        assert r.reaction[case] == annex_c(value)


def test_a_rebound_only_damper_has_no_compression_row(tmp_path):
    _, damper = _write_other_bench(tmp_path, rebound_only=True)
    # with the committed spring, this damper's Figure 5 mass at 0.25 is 2900 kg, refused; at 0.5, 726 kg
    r = _results(SUSPENSION_DAMPER_CSV=str(damper), SUSPENSION_ZETA="0.5")
    assert r.c_comp_fit is None and "damping" not in set(r.sensitivity["change"])
    assert r.n_variant_cases == {"shock": 21, "fig5": 21}
    assert r.bench_status == "only the spring test is the committed reconstruction"


def test_a_stiff_spring_carries_the_figure_5_mass_within_its_test(tmp_path):
    spring, _ = _write_other_bench(tmp_path)
    k, c, _, tested = bench_reference(spring, DAMPER)
    r = _results(SUSPENSION_SPRING_CSV=str(spring))
    m5 = c * c / (4 * k * 0.25**2)
    assert r.m_fig5 == pytest.approx(m5, rel=1e-12) and m5 * G / k < tested
    assert r.feasibility["fig5"] == "within the tested deflection"
    assert r.comfort_verdict == r.claim.judgement.verdict in ("contradicted", "not contradicted")
    assert r.bench_status == "only the absorber test is the committed reconstruction"


# --- what the page pastes -------------------------------------------------------------------------


def _pasted(results):
    """Every name and rendered value that report.paste_results would paste."""
    import dataclasses

    out = {}
    for field in dataclasses.fields(results):
        value = getattr(results, field.name)
        items = (
            {
                f"{field.name}_{'_'.join(map(str, key)) if isinstance(key, tuple) else key}": v
                for key, v in value.items()
            }
            if isinstance(value, dict)
            else {field.name: value}
        )
        for name, item in items.items():
            if isinstance(item, (str, int, float)) and not isinstance(item, bool):
                out[name] = report.rendered(name, item)
    return out


def test_every_pasted_value_is_a_number_with_its_unit_or_a_short_phrase(committed):
    shown = _pasted(committed)
    assert all(len(str(text).split()) <= report.MAX_WORDS for text in shown.values())
    assert shown["aw_shock_A"] == "0.681\xa0m/s²" and shown["aw_one_shock_A"] == "0.630\xa0m/s²"
    assert shown["sag_shock"] == "139.1\xa0mm" and shown["sag_fig5"] == "2032\xa0mm"
    assert shown["k_tyre"] == "75\xa0kN/m" and shown["m_unsprung"] == "7.5\xa0kg"
    assert shown["shock_length"] == "350\xa0mm" and shown["motion_ratio"] == "1"
    assert shown["msdv_max"] == "2.75\xa0m/s¹·⁵" and shown["vomit_max"] == "0.92\xa0%"
    assert shown["f_band_lo"] == "0.153\xa0Hz" and shown["f_band_hi"] == "39.3\xa0Hz"
    assert shown["gain_ratio_top"] == "0.64\xa0%" and shown["n_same_labels"] == "15"
    assert shown["roads_named"] == "classes A, B and C" and shown["feasibility_fig5"] == measures.FEASIBILITY[2]
    for table in (
        committed.assumptions,
        committed.comfort_table,
        committed.comfort_table_fig4,
        committed.sickness_table,
        committed.band_table,
        committed.sensitivity_table,
    ):
        for cell in table.to_numpy().ravel():
            text = " ".join(cell) if isinstance(cell, tuple) else str(cell)
            assert len(text.split()) <= 6, text  # short cells, no sentences


def test_the_paper_s_printed_values_are_those_of_suspension_paper():
    assert (paper.K, paper.C, paper.FIG5_MASS, paper.SPRING_TEST_MAX_LOAD) == (3065.0, 700.0, 640.0, 300.0)


def test_the_aw_intervals_agree_with_a_bootstrap_and_the_reactions_hold_across_them(committed):
    """The delta method's interval of a_w against a parametric bootstrap of the two fits."""
    from suspension import uncertainty
    from suspension.chapters.bench import bench

    b = bench(inputs.current({}))
    k, c = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    vehicle = ride_comfort.Vehicle(b.k, b.c, 7.5, 75e3, 50 / 3.6)

    def a_w(k_, c_):
        return float(vehicle.__class__(k_, c_, 7.5, 75e3, 50 / 3.6).aw(43.5, "A"))

    boot = uncertainty.bootstrap(a_w, [k, c], size=600, seed=1, vectorized=False)
    lo, hi = committed.aw_ci["shock", "A"]
    half = (hi - lo) / 2
    assert abs(lo - boot.low) < 0.15 * half and abs(hi - boot.high) < 0.15 * half
    assert lo < committed.aw["shock", "A"] < hi and vehicle.k == b.k
    masses = ("shock", "fig5", "fig4_30", "fig4_40", "fig4_50")
    assert set(committed.reaction_across) == {(m, r) for m in masses for r in "ABC"}
    assert committed.reaction_across["shock", "A"] == "holds"  # 0.678 to 0.684 keeps "fairly uncomfortable"
    # the audit of issue 22: 30 kg on class A (0.993 to 1.002 m/s^2) straddles Annex C's 1 m/s^2
    assert committed.reaction_across["fig4_30", "A"] == "straddles 1\xa0m/s²"
    lo, hi = committed.aw_ci["fig4_30", "A"]
    assert lo < 1.0 < hi


def test_a_reaction_straddles_a_band_edge_inside_its_interval():
    from suspension.chapters.ride_comfort import reactions
    from suspension.comfort import COMFORT_EDGES
    from suspension.uncertainty import Interval, scale_verdict

    near = Interval(0.6303, 0.620, 0.640, 0.005, 10.0, "delta")
    assert scale_verdict(near, reactions, COMFORT_EDGES, "m/s²") == "straddles 0.63\xa0m/s²"


def _slope_and_se(x, y):
    """Least-squares slope and its standard error, written out (n - 2 degrees of freedom)."""
    n, mx, my = len(x), sum(x) / len(x), sum(y) / len(y)
    sxx = sum((a - mx) ** 2 for a in x)
    slope = sum((a - mx) * (b - my) for a, b in zip(x, y, strict=True)) / sxx
    residual = sum((b - my - slope * (a - mx)) ** 2 for a, b in zip(x, y, strict=True))
    return slope, math.sqrt(residual / (n - 2) / sxx)


def test_the_closest_call_says_whether_its_edge_lies_inside_the_interval_of_k_and_c(committed):
    """The closest call (one mass, 43.5 kg, class A: 0.05 % above 0.63 m/s²) is not settled by k and c.

    Its interval comes from a delta method written here: central differences of the quadrature
    a_w in k and c, with the standard errors of the two slopes computed from the CSVs.
    """
    from scipy import stats

    with open(SPRING, newline="") as f:
        rows = list(csv.DictReader(f))
    k, sk = _slope_and_se([float(r["displacement_m"]) for r in rows], [float(r["force_N"]) for r in rows])
    spring_dof = len(rows) - 2.0
    with open(DAMPER, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["stroke"] == "rebound"]
    c, sc = _slope_and_se([float(r["velocity_m_per_s"]) for r in rows], [float(r["force_N"]) for r in rows])

    def a_w(k_, c_):
        return aw_reference(lambda f: h_one(f, 43.5, c_, k_), "A")

    centre = a_w(k, c)
    dk = (a_w(k + 1e-3 * sk, c) - a_w(k - 1e-3 * sk, c)) / (2e-3 * sk)
    dc = (a_w(k, c + 1e-3 * sc) - a_w(k, c - 1e-3 * sc)) / (2e-3 * sc)
    half = stats.t.ppf(0.975, len(rows) - 2) * math.hypot(dk * sk, dc * sc)
    assert committed.nearest_case == "one mass, 43.5\xa0kg, class A"
    assert committed.aw_nearest == pytest.approx(centre, rel=1e-6)
    assert centre - half < 0.63 < centre + half  # the edge is inside: the closest call is not settled
    assert committed.nearest_across == "inside"
    # the quarter car's a_w of the same case is 8 % above its edge, far outside its interval
    vehicle = ride_comfort.Vehicle(k, c, M_U, K_T, SPEED)
    from suspension import uncertainty

    ke, ce = uncertainty.Estimate(k, sk, spring_dof), uncertainty.Estimate(c, sc, len(rows) - 2.0)
    assert ride_comfort.nearest_across(vehicle, "quarter car", 43.5, "A", ke, ce, 1.0) == "outside"
    with pytest.raises(ValueError, match="model_name must be"):
        ride_comfort.nearest_across(vehicle, "two masses", 43.5, "A", ke, ce, 1.0)


def test_the_papers_640_kg_is_given_its_largest_a_w_as_in_the_claims_table(committed):
    want = aw_reference(lambda f: h_quarter(f, 640.0, M_U, 3065.0, 700.0, K_T), "C")
    assert committed.aw_paper_largest == pytest.approx(want, rel=1e-6)
    assert report.rendered("aw_paper_largest", committed.aw_paper_largest) == "0.177\xa0m/s²"
