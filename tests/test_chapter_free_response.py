"""The free-response chapter's results (suspension.chapters.free_response) against independent computations.

The references read the CSVs with the csv module and fit them in exact rationals
(tests/test_fit.py's ``exact_fit``); the masses, damping ratios, rates and frequencies are closed
forms in exact rationals or mpmath; the roots come from numpy's companion-matrix solver and the
curves from a tight ``solve_ivp``, never from the package's model.
"""

import csv
import dataclasses
import math
import pathlib
import re
from fractions import Fraction

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from suspension import inputs, paper, quantities, report
from suspension.chapters import free_response
from suspension.chapters.bench import Name

from .test_fit import exact_fit

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING, DAMPER = ROOT / "data" / "spring_test.csv", ROOT / "data" / "damper_test.csv"
mpmath.mp.dps = 40


def _results(**environ):
    return free_response.results(inputs.current({f"SUSPENSION_{k.upper()}": str(v) for k, v in environ.items()}))


@pytest.fixture(scope="module")
def committed():
    return _results()


def _fits(spring=SPRING, damper=DAMPER):
    """k from the spring file and the rebound c from the damper file, read with csv, fitted exactly."""
    with open(spring, newline="") as f:
        rows = list(csv.DictReader(f))
    x = [float(r["displacement_m"]) for r in rows]
    k = exact_fit(x, [float(r["force_N"]) for r in rows])[0]
    with open(damper, newline="") as f:
        rebound = [r for r in csv.DictReader(f) if r["stroke"] == "rebound"]
    c = exact_fit([float(r["velocity_m_per_s"]) for r in rebound], [float(r["force_N"]) for r in rebound])[0]
    return k, c


def _ivp(t, m, c, k, x0, v0):
    """x(t) of m x'' + c x' + k x = 0 by a tight DOP853 integration (not the package's closed form)."""
    sol = solve_ivp(
        lambda _, y: [y[1], -(c * y[1] + k * y[0]) / m],
        (0, t[-1]),
        [x0, v0],
        "DOP853",
        t_eval=t,
        rtol=1e-12,
        atol=1e-15,
    )
    return sol.y[0]


def _gap(t, fitted, printed, x0=0.1, v0=0.0):
    return max(
        float(np.max(np.abs(_ivp(t, *f, x0, v0) - _ivp(t, *p, x0, v0)))) for f, p in zip(fitted, printed, strict=True)
    )


# --- the committed bench files ------------------------------------------------------------------


def test_the_fits_and_the_masses_against_exact_rationals(committed):
    r = committed
    k, c = _fits()
    assert (r.k_fit, r.c_fit) == (pytest.approx(k, rel=1e-12), pytest.approx(c, rel=1e-12))
    assert r.m_critical == pytest.approx(c * c / (4 * k), rel=1e-12)
    assert r.m_fig5 == pytest.approx(c * c / (4 * k * 0.25**2), rel=1e-12)
    assert r.m_critical_paper == pytest.approx(float(Fraction(700**2, 4 * 3065)), rel=1e-15)
    assert r.m_fig5_paper == pytest.approx(float(Fraction(700**2 * 16, 4 * 3065)), rel=1e-15)
    # as the errata print them: 39.967 kg (7) and 639.48 kg (10); the fitted ones to 0.1 kg
    shown = {
        key: report.rendered(key, getattr(r, key))
        for key in ("m_critical_paper", "m_fig5_paper", "m_critical", "m_fig5")
    }
    assert shown == {
        "m_critical_paper": "39.967\xa0kg",
        "m_fig5_paper": "639.48\xa0kg",
        "m_critical": "39.7\xa0kg",
        "m_fig5": "635.2\xa0kg",
    }
    assert r.tested_deflection == 0.09797 and r.paper_tested_deflection == pytest.approx(300 / 3065, rel=1e-15)
    assert r.bench_files == "data/spring_test.csv and data/damper_test.csv" and isinstance(r.bench_files, Name)
    assert r.bench_status == "a reconstruction, not the paper's measurements"


def test_the_paper_values_against_mpmath_and_the_errata(committed):
    r = committed
    K, C = mpmath.mpf(3065), mpmath.mpf(700)

    def zeta(m):
        return float(C / (2 * mpmath.sqrt(m * K)))

    assert [r.zeta_30_paper, r.zeta_40_paper, r.zeta_50_paper, r.zeta_640_paper] == [
        pytest.approx(zeta(m), rel=1e-14) for m in (30, 40, 50, 640)
    ]
    assert r.decay_640_paper == 0.546875  # errata 10: c/2m = 700/1280 exactly
    wd = mpmath.sqrt(K / 640 - (C / 1280) ** 2)
    assert r.wd_640_paper == pytest.approx(float(wd), rel=1e-14)
    assert r.fd_640_paper == pytest.approx(float(wd / (2 * mpmath.pi)), rel=1e-14)
    assert r.fn_640_paper == pytest.approx(float(mpmath.sqrt(K / 640) / (2 * mpmath.pi)), rel=1e-14)
    assert r.sag_640_paper == pytest.approx(640 * 9.80665 / 3065, rel=1e-15)
    shown = {
        key: report.rendered(key, getattr(r, key))
        for key in ("zeta_40_paper", "decay_640_paper", "wd_640_paper", "fn_640_paper", "fd_640_paper", "sag_640_paper")
    }
    # errata 7, 10 and 11; issue 22: the undamped 0.348 Hz is not the 0.337 Hz of the free oscillation
    assert shown == {
        "zeta_40_paper": "0.99959",
        "decay_640_paper": "0.547\xa01/s",
        "wd_640_paper": "2.119\xa0rad/s",
        "fn_640_paper": "0.348\xa0Hz",
        "fd_640_paper": "0.337\xa0Hz",
        "sag_640_paper": "2048\xa0mm",
    }


def test_the_figure_5_mass_against_closed_forms(committed):
    r = committed
    k, c = _fits()
    m = mpmath.mpf(c) ** 2 / (4 * mpmath.mpf(k) * mpmath.mpf("0.0625"))
    a = mpmath.mpf(c) / (2 * m)
    wd = mpmath.sqrt(k / m - a * a)
    assert r.decay_fig5 == pytest.approx(float(a), rel=1e-12)
    assert r.wd_fig5 == pytest.approx(float(wd), rel=1e-12)
    assert r.period_fig5 == pytest.approx(float(2 * mpmath.pi / wd), rel=1e-12)
    assert r.fn_fig5 == pytest.approx(float(mpmath.sqrt(k / m) / (2 * mpmath.pi)), rel=1e-12)
    assert r.sag_fig5 == pytest.approx(float(m * mpmath.mpf("9.80665") / k), rel=1e-12)
    # from rest, the count depends on zeta alone: R = x0 / sqrt(1 - zeta^2), a T_d = 2 pi zeta / sqrt(1 - zeta^2)
    z = mpmath.mpf("0.25")
    periods = (
        mpmath.log(1 / (mpmath.mpf("0.02") * mpmath.sqrt(1 - z * z))) * mpmath.sqrt(1 - z * z) / (2 * mpmath.pi * z)
    )
    assert r.periods_2pct_fig5 == pytest.approx(float(periods), rel=1e-12)


def test_the_regimes_of_the_papers_masses(committed):
    assert committed.regime_fit == {30: "overdamped", 40: "underdamped", 50: "underdamped"}


def test_the_gaps_against_an_integration_and_the_phrases(committed):
    r = committed
    k, c = _fits()
    t4, t5 = np.linspace(0, 2, 801), np.linspace(0, 12, 1201)
    gap4 = _gap(t4, [(m, c, k) for m in (30.0, 40.0, 50.0)], [(m, 700.0, 3065.0) for m in (30.0, 40.0, 50.0)])
    gap5 = _gap(t5, [(c * c / (k / 4), c, k)], [(640.0, 700.0, 3065.0)])
    assert r.gap_fig4 == pytest.approx(gap4, abs=1e-9) and r.gap_fig5 == pytest.approx(gap5, abs=1e-9)
    assert 1e-5 < r.gap_fig4 < 1e-3 and 1e-5 < r.gap_fig5 < 1e-3  # close, and not the same curves
    assert r.circles_fig4 == f"on the lines, at most {quantities.text('gap_fig4', gap4)} off"
    assert r.circles_fig5 == f"on the line, at most {quantities.text('gap_fig5', gap5)} off"
    assert r.circles_fig4 == "on the lines, at most 0.16\xa0mm off"


def _root_cell(m, c, k, key):
    """The roots of m λ² + c λ + k by numpy's companion matrix, written as the table writes them."""
    roots = sorted(np.roots([m, c, k]), key=lambda z: (-z.real, z.imag))
    parts = [quantities.number(key, roots[0].real), quantities.number(key, abs(roots[0].imag))]
    if roots[0].imag == 0:
        return parts[0], f"and {quantities.number(key, roots[1].real)}"
    return parts[0], f"± {parts[1]}i"


def test_the_table_against_numpy_roots(committed):
    table = committed.table
    columns = ["m (kg)", "case", "ζ, fitted", "λ, fitted (1/s)", "ζ, paper's", "λ, paper's (1/s)"]
    assert list(table.columns) == columns
    masses = ["30", "39.7", "39.967", "40", "50", "635.2", "639.48", "640"]
    assert table["m (kg)"].tolist() == masses
    assert table["case"].tolist() == [
        "Figure 4",
        "m_c, fitted",
        "m_c, paper's",
        "the paper's critical mass",  # the paper's 40 kg: its text calls it critical; its Figure 4 has 30 and 50 kg
        "Figure 4",
        "ζ = 0.25, fitted",
        "ζ = 0.25, paper's",
        "Figure 5, paper's",
    ]
    rows = table.set_index("m (kg)")
    # errata 7 to 10: (damping ratio, regime) and the roots; the regime tells 0.99959 (underdamped)
    # from the critical 1 where the row's digits, the fitted ones', do not
    assert rows.loc["30", "λ, paper's (1/s)"] == ("−5.840", "and −17.493")
    assert rows.loc["40", ["ζ, paper's", "λ, paper's (1/s)"]].tolist() == [
        ("1.000", "underdamped"),
        ("−8.750", "± 0.250i"),
    ]
    assert rows.loc["50", "λ, paper's (1/s)"] == ("−7.000", "± 3.507i")
    assert rows.loc["640", ["ζ, paper's", "λ, paper's (1/s)"]].tolist() == [
        ("0.250", "underdamped"),
        ("−0.547", "± 2.119i"),
    ]
    assert rows.loc["39.967", ["ζ, paper's", "λ, paper's (1/s)"]].tolist() == [
        ("1.000", "critical"),
        ("−8.757", "double"),
    ]
    # the fitted critical mass is lighter than the paper's: overdamped with the paper's values
    assert rows.loc["39.7", "ζ, paper's"] == ("1.003", "overdamped")
    assert rows.loc["39.7", ["ζ, fitted", "λ, fitted (1/s)"]].tolist() == [("1.000", "critical"), ("−8.787", "double")]
    # a row compares like with like: the fitted and the paper's values to the same decimals (issue 23)
    for fitted, papers in (("ζ, fitted", "ζ, paper's"), ("λ, fitted (1/s)", "λ, paper's (1/s)")):
        for (a, a_detail), (b, b_detail) in zip(rows[fitted], rows[papers], strict=True):
            assert len(a.split(".")[1]) == len(b.split(".")[1]) == 3, (a, b)
            if "." in a_detail and "." in b_detail:  # a second root, or an imaginary part, in both
                assert len(a_detail.split(".")[1]) == len(b_detail.split(".")[1]), (a_detail, b_detail)
    k, c = _fits()
    for m, key in ((30.0, "30"), (40.0, "40"), (50.0, "50"), (640.0, "640")):
        assert rows.loc[key, "λ, fitted (1/s)"] == _root_cell(m, c, k, "root_fit")
        assert rows.loc[key, "λ, paper's (1/s)"] == _root_cell(m, 700.0, 3065.0, "root_paper")
        assert rows.loc[key, "ζ, fitted"][0] == quantities.number("zeta_fit", c / (2 * np.sqrt(m * k)))


def test_the_table_of_figure_5(committed):
    table = committed.table_fig5
    # a row a quantity, a column a pair of k and c, each row to one precision: 0.549 beside 0.547,
    # not beside 0.5469 (issue 23)
    shown = table.set_index("quantity")
    assert shown.to_dict("index") == {
        "m (kg)": {"fitted k and c": "635.2", "paper's k and c": "640"},
        "a = c/(2m) (1/s)": {
            "fitted k and c": quantities.number("decay_fig5", committed.decay_fig5),
            "paper's k and c": "0.547",
        },
        "ω_d (rad/s)": {"fitted k and c": quantities.number("wd_fig5", committed.wd_fig5), "paper's k and c": "2.119"},
        "f_d = ω_d/2π (Hz)": {
            "fitted k and c": quantities.number("fd_fig5", committed.fd_fig5),
            "paper's k and c": "0.337",
        },
        "f_n = √(k/m)/2π (Hz)": {
            "fitted k and c": quantities.number("fn_fig5", committed.fn_fig5),
            "paper's k and c": "0.348",
        },
        "sag mg/k (mm)": {"fitted k and c": "2032", "paper's k and c": "2048"},
    }
    assert committed.fd_fig5 == pytest.approx(committed.wd_fig5 / (2 * np.pi), rel=1e-15)


def test_the_legends_write_masses_and_damping_ratios_as_the_prose(committed):
    r = committed
    labels = [curve.get("label") for curve in r.fig4["curves"]]
    assert labels == [
        "30\xa0kg, ζ = 1.150",
        None,
        "40\xa0kg, ζ = 0.996",
        None,
        "50\xa0kg, ζ = 0.891",
        None,
        "39.7\xa0kg, critical",
    ]
    assert [curve.get("printed", False) for curve in r.fig4["curves"]] == [False, True] * 3 + [False]
    assert r.fig4["reference"]["m"] == r.m_critical
    assert r.fig5["label"] == f"{report.rendered('m_fig5', r.m_fig5)}, fitted k and c (ζ = 0.25)"
    assert r.fig5["extra"][0]["label"] == "640\xa0kg, the paper's k and c (ζ = 0.24990)"


def test_the_figures_draw_from_the_results(committed):
    from suspension import plots

    fig4 = plots.response_figure(**committed.fig4)
    legend = [text.get_text() for text in fig4.axes[0].get_legend().get_texts()]
    assert legend[:4] == ["30\xa0kg, ζ = 1.150", "40\xa0kg, ζ = 0.996", "50\xa0kg, ζ = 0.891", "39.7\xa0kg, critical"]
    fig5 = plots.envelope_figure(**committed.fig5)
    assert fig5.axes[0].get_legend().get_texts()[0].get_text().startswith("635.2\xa0kg")


def _pasted(r):
    """What paste_results would paste, rendered (without MyST-NB): a KeyError names a missing quantity."""
    out = {}
    for field in dataclasses.fields(r):
        value = getattr(r, field.name)
        items = (
            {f"{field.name}_{key}": item for key, item in value.items()}
            if isinstance(value, dict)
            else {field.name: value}
        )
        for name, item in items.items():
            if isinstance(item, (str, float, int)) and not isinstance(item, bool):
                out[name] = report.rendered(name, item)
    return out


def test_every_pasted_field_is_a_number_with_its_unit_or_a_short_phrase(committed):
    pasted = _pasted(committed)
    assert pasted["x0"] == "0.1\xa0m" and pasted["v0"] == "0\xa0m/s" and pasted["zeta_fig5"] == "0.25"
    assert pasted["regime_fit_40"] == "underdamped" and pasted["paper_m_fig5"] == "640\xa0kg"
    assert all(
        len(text.split()) <= report.MAX_WORDS for name, text in pasted.items() if not name.endswith(report.NAME_KEYS)
    )


def _other_bench(folder):
    """A stiff progressive spring in mm and a harder damper in mm/s whose compression exceeds rebound."""
    rng = np.random.default_rng(8608)
    x = np.linspace(0.0, 0.12, 13)
    force = np.maximum(18000.0 * x + 40000.0 * x**2 + rng.normal(0.0, 2.0, x.size), 0.0)
    force[0] = 0.0
    spring = folder / "progressive $spring$.csv"
    spring.write_text(
        "force_N,displacement_mm\n" + "".join(f"{f:.1f},{d * 1e3:.3f}\n" for f, d in zip(force, x, strict=True))
    )
    v = np.linspace(0.05, 1.0, 12)
    lines = []
    for stroke, c, sign in (("compression", 1800.0, -1.0), ("rebound", 1500.0, 1.0)):
        f = sign * (c * v + 20.0) + rng.normal(0.0, 5.0, v.size)
        lines += [f"{stroke},{sign * s * 1e3:.1f},{g:.0f}" for s, g in zip(v, f, strict=True)]
    damper = folder / "hard_damper.csv"
    damper.write_text("stroke,velocity_mm_per_s,force_N\n" + "\n".join(lines) + "\n")
    return spring, damper


def _si_copy(spring, damper, folder):
    """The same files with SI columns, for the csv-module reference."""
    with open(spring, newline="") as f:
        rows = list(csv.DictReader(f))
    s = folder / "spring_si.csv"
    s.write_text(
        "force_N,displacement_m\n" + "".join(f"{r['force_N']},{float(r['displacement_mm']) / 1e3!r}\n" for r in rows)
    )
    with open(damper, newline="") as f:
        rows = list(csv.DictReader(f))
    d = folder / "damper_si.csv"
    d.write_text(
        "stroke,velocity_m_per_s,force_N\n"
        + "".join(f"{r['stroke']},{float(r['velocity_mm_per_s']) / 1e3!r},{r['force_N']}\n" for r in rows)
    )
    return s, d


def test_other_bench_data_put_the_circles_off_the_lines(tmp_path):
    spring, damper = _other_bench(tmp_path)
    r = _results(spring_csv=spring, damper_csv=damper)
    k, c = _fits(*_si_copy(spring, damper, tmp_path))
    assert (r.k_fit, r.c_fit) == (pytest.approx(k, rel=1e-9), pytest.approx(c, rel=1e-9))
    assert r.m_critical == pytest.approx(c * c / (4 * k), rel=1e-9) and r.m_critical < 30.0
    assert r.regime_fit == {30: "underdamped", 40: "underdamped", 50: "underdamped"}
    assert r.gap_fig4 > 0.01 * 0.1 and r.gap_fig5 > 0.01 * 0.1
    for phrase, lines, key in ((r.circles_fig4, "lines", "gap_fig4"), (r.circles_fig5, "line", "gap_fig5")):
        assert phrase == f"up to {quantities.text(key, getattr(r, key))} off the {lines}"
        assert "on the line" not in f"which lie {phrase}"
    # the paper's numbers do not move with the bench files
    assert (r.m_critical_paper, r.zeta_40_paper, r.decay_640_paper) == (
        pytest.approx(39.9673735725938, rel=1e-13),
        pytest.approx(0.9995920864606948, rel=1e-13),
        0.546875,
    )
    assert r.spring_csv == str(spring) and r.bench_status == "files of your own, not the committed reconstruction"
    assert "$" in r.bench_files  # shown literally: the page's banner pastes it as a name
    _pasted(r)


def test_a_rebound_only_damper_file_is_all_the_chapter_needs(tmp_path):
    lines = DAMPER.read_text().splitlines()
    damper = tmp_path / "rebound_only.csv"
    damper.write_text("\n".join([lines[0], *(line for line in lines[1:] if line.startswith("rebound"))]) + "\n")
    r = _results(damper_csv=damper)
    assert r.c_fit == pytest.approx(_fits(SPRING, damper)[1], rel=1e-12) == pytest.approx(_results().c_fit, rel=1e-12)
    assert r.bench_status == "only the spring test is the committed reconstruction"


def test_a_harder_rebound_makes_40_kg_overdamped(tmp_path):
    """Rebound forces scaled by 1.1: c = 767.5 N s/m gives m_c = 48 kg, between 40 and 50 kg."""
    header, *rows = DAMPER.read_text().splitlines()
    scaled = [row.rsplit(",", 1) for row in rows]
    scaled = [f"{head},{float(f) * 1.1 if head.startswith('rebound') else float(f)!r}" for head, f in scaled]
    damper = tmp_path / "harder.csv"
    damper.write_text("\n".join([header, *scaled]) + "\n")
    r = _results(damper_csv=damper)
    assert 40.0 < r.m_critical < 50.0
    assert r.regime_fit == {30: "overdamped", 40: "overdamped", 50: "underdamped"}


def test_other_masses_damping_ratio_and_start(committed):
    r = _results(masses="25,42.5,640", zeta="0.3", x0="-0.05", v0="0.2")
    k, c = r.k_fit, r.c_fit
    assert r.masses == (25.0, 42.5, 640.0) and (r.x0, r.v0, r.zeta_fig5) == (-0.05, 0.2, 0.3)
    table = r.table.set_index("case")
    # an input mass that is also the paper's Figure 5 mass is named once, for both
    assert table.loc["an input; Figure 5, paper's", "m (kg)"] == "640"
    assert table.loc["an input", "m (kg)"].tolist() == ["25", "42.5"]  # an input, as given
    assert {"ζ = 0.3, fitted", "ζ = 0.25, paper's"} <= set(table.index)  # the input as given
    assert r.m_fig5 == pytest.approx(c * c / (4 * k * 0.09), rel=1e-12)
    assert r.m_fig5_paper == committed.m_fig5_paper  # the paper's 0.25, whatever the input
    assert r.fig5["label"].endswith("fitted k and c (ζ = 0.3)") and r.fig5["x0"] == -0.05
    zeta_25 = quantities.number("zeta_fit", c / (2 * np.sqrt(25 * k)))
    assert r.fig4["curves"][0]["label"] == f"25\xa0kg, ζ = {zeta_25}"
    # the envelope from a moving start: R = sqrt(x0^2 + ((v0 + a x0)/wd)^2), and the count of periods
    a = mpmath.mpf(c) / (2 * mpmath.mpf(r.m_fig5))
    wd = mpmath.sqrt(mpmath.mpf(k) / mpmath.mpf(r.m_fig5) - a * a)
    amplitude = mpmath.sqrt(mpmath.mpf("0.0025") + ((mpmath.mpf("0.2") - a * mpmath.mpf("0.05")) / wd) ** 2)
    periods = mpmath.log(amplitude / mpmath.mpf("0.001")) / a / (2 * mpmath.pi / wd)
    assert r.periods_2pct_fig5 == pytest.approx(float(periods), rel=1e-10)
    # Figure 5 now compares the fitted mass of 0.3 with the paper's 640 kg of 0.25: far apart
    gap5 = _gap(r.t_fig5, [(r.m_fig5, c, k)], [(640.0, 700.0, 3065.0)], -0.05, 0.2)
    assert r.gap_fig5 == pytest.approx(gap5, abs=1e-9)
    assert r.circles_fig5.startswith("up to ")


@pytest.mark.parametrize(
    "chapter", ["free_response", "plausibility", "forced_response", "asymmetric_damper", "ride_comfort"]
)
def test_a_damping_ratio_whose_figure_5_mass_is_outside_the_masses_range_is_refused(chapter):
    """ζ = 0.01 is in SUSPENSION_ZETA's range, but c²/(4kζ²) with the fitted k and c is 397,000 kg (1270 m of sag)."""
    import importlib

    k, c = (float(v) for v in _fits())
    module = importlib.import_module(f"suspension.chapters.{chapter}")
    with pytest.raises(inputs.InputError) as caught:
        module.results(inputs.current({"SUSPENSION_ZETA": "0.01"}))
    message = str(caught.value)
    mass = round(c * c / (4 * k * 0.01**2))  # 397030 kg, its whole part
    low = math.ceil(c / (2 * math.sqrt(1000 * k)) * 1000) / 1000  # the mass at 1000 kg, rounded up: 0.2
    assert message.startswith(
        f"The damping ratio ζ = 0.01 (SUSPENSION_ZETA) gives Figure 5 a mass c²/(4kζ²) of {mass} kg with the fitted"
    )
    assert f"(from {str(inputs.ROOT / 'data' / 'spring_test.csv')!r} and " in message  # the files fitted
    assert message.endswith(
        f"outside {inputs.MASS} ({inputs.MASS.why}): with these k and c, set SUSPENSION_ZETA in [{low:g}, 0.99]"
    )


def test_the_damping_ratios_allowed_give_masses_in_range_and_the_next_ones_do_not():
    from suspension.chapters import bench

    for k, c in [(3065.8, 697.8), (20000.0, 900.0), (3065.8, 8000.0), (1e5, 20.0)]:
        allowed = bench.zeta_range(k, c)
        exact = (max(0.01, c / (2 * math.sqrt(1000 * k))), min(0.99, c / (2 * math.sqrt(k))))
        if exact[0] > exact[1]:
            assert allowed is None
            with pytest.raises(inputs.InputError, match=r"no damping ratio in .0\.01, 0\.99. gives such a mass"):
                bench.fig5_mass(0.5, k, c)
            continue
        low, high = allowed
        assert exact[0] <= low < exact[0] * 1.01 and exact[1] * 0.99 < high <= exact[1]  # inside, 3 digits
        for zeta in (low, high):
            assert 1 <= bench.fig5_mass(zeta, k, c) <= 1000
        for zeta in (exact[0] * 0.999, exact[1] * 1.001):
            if 0.01 <= zeta <= 0.99:
                with pytest.raises(inputs.InputError, match=re.escape(f"set SUSPENSION_ZETA in [{low:g}, {high:g}]")):
                    bench.fig5_mass(zeta, k, c)


def test_the_caption_of_the_figure_5_table_glues_its_damping_ratio():
    """The caption said "The mass of ζ = 0.25" in typed text, whatever SUSPENSION_ZETA was."""
    import json

    cells = json.loads((ROOT / "notebooks" / "free_response.ipynb").read_text())["cells"]
    caption = next(
        "".join(c["source"]) for c in cells if "".join(c["source"]).startswith("```{glued-table} tbl-figure-5")
    )
    assert "{glue:text}`zeta_fig5`" in caption and "0.25" not in caption


# --- the phrase and cell functions --------------------------------------------------------------


@pytest.mark.parametrize("seed", range(5))
def test_the_critical_mass_is_critical_whatever_the_rounding(seed):
    rng = np.random.default_rng(seed)
    for c, k in zip(rng.uniform(100, 3000, 200), rng.uniform(1000, 50000, 200), strict=True):
        m = c * c / (4 * k)
        assert free_response.regime(m, c, k) == "critical"
        assert free_response.regime(m * (1 + 1e-9), c, k) == "underdamped"
        assert free_response.regime(m * (1 - 1e-9), c, k) == "overdamped"


def test_the_circles_phrase_at_its_edge():
    scale = 0.1
    assert free_response.circles(0.001, scale, "gap_fig4", "lines") == "on the lines, at most 1.0\xa0mm off"
    assert free_response.circles(0.001 * (1 + 1e-9), scale, "gap_fig4", "lines") == "up to 1.0\xa0mm off the lines"
    assert free_response.circles(0.0005, -0.05, "gap_fig5", "line") == "on the line, at most 0.50\xa0mm off"
    assert free_response.ON_THE_LINE == 0.01


def test_the_roots_cell():
    assert free_response.roots_text(-1 - 2j, -1 + 2j, "root_fit", "underdamped", 1.0) == ("−1.000", "± 2.000i")
    assert free_response.roots_text(-9 + 0j, -1 + 0j, "root_fit", "overdamped", 5.0) == ("−1.000", "and −9.000")
    assert free_response.roots_text(-5 + 1e-7j, -5 - 1e-7j, "root_paper", "critical", 5.0) == ("−5.000", "double")


def test_the_paper_constants_are_the_papers():
    assert (paper.K, paper.C, paper.FIG5_MASS, paper.FIG5_ZETA) == (3065.0, 700.0, 640.0, 0.25)
    assert free_response.PAPER_MASSES == (30.0, 40.0, 50.0)


def _slope_se(x, y):
    """Slope, its standard error and degrees of freedom of a least-squares line, by the textbook sums."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    xm, ym = x.mean(), y.mean()
    sxx = ((x - xm) ** 2).sum()
    slope = ((x - xm) * (y - ym)).sum() / sxx
    resid = y - ym - slope * (x - xm)
    dof = len(x) - 2
    return slope, float(np.sqrt((resid @ resid) / dof / sxx)), dof


def _read(path, stroke=None):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if stroke is None or r["stroke"] == stroke]
    if stroke is None:
        return [float(r["displacement_m"]) for r in rows], [float(r["force_N"]) for r in rows]
    return [float(r["velocity_m_per_s"]) for r in rows], [float(r["force_N"]) for r in rows]


def test_the_critical_mass_interval_against_its_closed_form_variance(committed):
    """var(c^2/4k) = (c/2k)^2 se_c^2 + (c^2/4k^2)^2 se_k^2, Welch-Satterthwaite dof, Student's t."""
    from scipy import stats

    k, se_k, dof_k = _slope_se(*_read(SPRING))
    c, se_c, dof_c = _slope_se(*_read(DAMPER, "rebound"))
    terms = [((c / (2 * k)) * se_c) ** 2, ((c**2 / (4 * k**2)) * se_k) ** 2]
    var = sum(terms)
    nu = var**2 / (terms[0] ** 2 / dof_c + terms[1] ** 2 / dof_k)
    half = stats.t.ppf(0.975, nu) * np.sqrt(var)
    m_c = c**2 / (4 * k)
    assert committed.m_critical_ci == pytest.approx((m_c - half, m_c + half), rel=1e-9)
    assert m_c - half < 40.0 < m_c + half  # 39.1 to 40.3 kg on the committed data
    assert committed.m_critical_vs_40 == "straddles 40\xa0kg"
    assert committed.regime_40_settled == "not settled by the fits" and committed.zeta_40_vs_1 == "straddles 1"
    for key in ("m_fig5", "sag_fig5", "fn_fig5", "fd_fig5"):
        lo, hi = getattr(committed, f"{key}_ci")
        assert lo < getattr(committed, key) < hi, key


def test_a_stiff_spring_puts_the_critical_mass_below_40_kg_across_its_interval(tmp_path):
    from .test_end_to_end import write_other_bench

    spring, damper = write_other_bench(tmp_path)
    r = _results(spring_csv=spring, damper_csv=damper)
    assert r.m_critical_ci[1] < 40.0 and r.m_critical_vs_40 == "lies below 40\xa0kg across its interval"
    assert r.zeta_40_vs_1 == "lies below 1 across its interval" and r.regime_40_settled == "settled by the fits"


def test_noisy_bench_files_widen_the_interval_and_the_words_follow_it(tmp_path, committed):
    """A seeded spring and damper file with ten times the committed scatter, about the same lines."""
    rng = np.random.default_rng(21)
    x = np.linspace(0.0, 0.098, 13)
    spring = tmp_path / "noisy_spring.csv"
    spring.write_text("force_N,displacement_m\n" + "".join(
        f"{max(0.0, 3065.0 * d + rng.normal(0, 5.0)):.2f},{d:.5f}\n" for d in x
    ))  # fmt: skip
    v = np.linspace(0.1, 1.2, 12)
    damper = tmp_path / "noisy_damper.csv"
    damper.write_text("stroke,velocity_m_per_s,force_N\n" + "".join(
        f"rebound,{s:.3f},{700.0 * s + 15 + rng.normal(0, 30.0):.1f}\n" for s in v
    ))  # fmt: skip
    r = _results(spring_csv=spring, damper_csv=damper)
    width = r.m_critical_ci[1] - r.m_critical_ci[0]
    assert width > 3 * (committed.m_critical_ci[1] - committed.m_critical_ci[0])
    lo, hi = r.m_critical_ci
    assert r.m_critical_vs_40 == (
        "straddles 40\xa0kg"
        if lo <= 40.0 <= hi
        else f"lies {'below' if hi < 40 else 'above'} 40\xa0kg across its interval"
    )
