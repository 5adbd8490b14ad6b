"""The figures plot what they say: their line data against independent computations."""

import pathlib

import numpy as np
import pytest

from suspension import plots
from suspension.data import load_damper_test, load_spring_test
from suspension.fit import damping_coefficients, spring_rate

from .reference import relative_error, response
from .test_fit import exact_fit

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
K, C = 3065.0, 700.0


def _lines(ax):
    return {line.get_label(): line for line in ax.get_lines()}


def test_figure_2_plots_the_csv_and_its_least_squares_line():
    df = load_spring_test(DATA / "spring_test.csv")
    fig = plots.spring_figure(df, spring_rate(df))
    main, resid = fig.axes
    points, line = main.get_lines()[:2]
    np.testing.assert_array_equal(points.get_xdata(), df.displacement_m.to_numpy() * 1e3)
    np.testing.assert_array_equal(points.get_ydata(), df.force_N.to_numpy())
    slope, intercept, *_ = exact_fit(df.displacement_m, df.force_N)
    np.testing.assert_allclose(line.get_ydata(), slope * line.get_xdata() / 1e3 + intercept, rtol=1e-12)
    assert f"k = {float(slope):.1f} N/m" in line.get_label()
    residuals = resid.get_lines()[-1].get_ydata()
    np.testing.assert_allclose(residuals, df.force_N - (slope * df.displacement_m + intercept), atol=1e-9)


def test_figure_3_plots_both_strokes_with_their_lines():
    df = load_damper_test(DATA / "damper_test.csv")
    fig = plots.damper_figure(df, damping_coefficients(df))
    lines = _lines(fig.axes[0])
    for stroke in ("rebound", "compression"):
        rows = df[df.stroke == stroke]
        (points,) = [line for label, line in lines.items() if label.startswith(f"{stroke} (")]
        np.testing.assert_array_equal(points.get_ydata(), rows.force_N.to_numpy())
        (fitted,) = [line for label, line in lines.items() if label.startswith(f"{stroke}: c =")]
        slope, intercept, *_ = exact_fit(rows.velocity_m_per_s, rows.force_N)
        np.testing.assert_allclose(fitted.get_ydata(), slope * fitted.get_xdata() + intercept, rtol=1e-12)


def test_figure_4_curves_are_the_exact_responses():
    t = np.linspace(0, 2, 81)
    curves = [dict(m=m, c=C, k=K, x0=0.1, v0=0.0, label=f"{m} kg") for m in (30.0, 40.0, 50.0)]
    reference = dict(m=C * C / (4 * K), c=C, k=K, x0=0.1, v0=0.0)
    fig = plots.response_figure(t, curves, "test", reference=reference)
    top, bottom = fig.axes
    x_ref = response(t, reference["m"], C, K, 0.1, 0.0)
    for m, line, diff in zip((30.0, 40.0, 50.0), top.get_lines(), bottom.get_lines(), strict=False):
        ref = response(t, m, C, K, 0.1, 0.0)
        assert relative_error(line.get_ydata() / 1e3, ref) < 1e-12
        np.testing.assert_allclose(diff.get_ydata() / 1e3, ref - x_ref, atol=1e-14)


def test_figure_5_envelope_bounds_the_response_and_touches_it():
    t = np.linspace(0, 12, 4001)
    fig = plots.envelope_figure(t, 640.0, C, K, 0.1, 0.0, label="640 kg", title="test")
    lines = _lines(fig.axes[0])
    x = lines["640 kg"].get_ydata()
    (env,) = [line for label, line in lines.items() if label.startswith("envelope")]
    upper = env.get_ydata()
    a = C / (2 * 640.0)
    wd = np.sqrt(K / 640.0 - a * a)
    amplitude = np.hypot(0.1, a * 0.1 / wd) * 1e3  # R = sqrt(x0^2 + ((v0 + a x0)/wd)^2), in mm
    np.testing.assert_allclose(upper, amplitude * np.exp(-a * t), rtol=1e-14)
    assert np.all(np.abs(x) <= upper * (1 + 1e-12))
    assert np.max(np.abs(x) / upper) > 0.9999  # touches once per half period


def test_figure_1_draws():
    fig = plots.schematic_figure()
    labels = {text.get_text() for text in fig.axes[0].texts}
    assert labels == {"m", "k", "c", "x(t)"}


def test_envelope_rejects_non_oscillating_motion():
    from suspension.model import decay_envelope

    with pytest.raises(ValueError, match=r"underdamped motion only, got zeta=1\.15"):
        decay_envelope(1.0, 30.0, C, K)


def test_figures_beyond_the_paper_plot_their_inputs():
    from scipy import signal

    from suspension import comfort, forced, measures

    t = np.linspace(0, 1, 11)
    fig = plots.bilinear_figure(t, [dict(title="a", linear=t * 0.1, bilinear=t * 0.2)])
    lin, bil = fig.axes[0].get_lines()[:2]
    np.testing.assert_allclose(lin.get_ydata(), t * 100, rtol=1e-15)
    np.testing.assert_allclose(bil.get_ydata(), t * 200, rtol=1e-15)

    masses = np.geomspace(10, 1000, 20)
    fig = plots.sag_frequency_figure(
        masses, measures.static_sag(masses, K), 300 / K, np.sqrt(K / masses) / (2 * np.pi), [("x", 50.0, 0.16, 1.2)]
    )
    np.testing.assert_allclose(fig.axes[0].get_lines()[0].get_ydata(), masses * 9.80665 / K * 1e3, rtol=1e-14)

    f = np.geomspace(0.1, 10, 50)
    _, h = signal.freqresp(signal.lti([C, K], [50.0, C, K]), w=2 * np.pi * f)
    curve = ("50 kg", forced.transmissibility(f, 50.0, C, K), *forced.resonance(50.0, C, K))
    fig = plots.transmissibility_figure(f, [curve], np.linspace(0, 3, 5), [(0.25, np.ones(5))])
    np.testing.assert_allclose(fig.axes[0].get_lines()[0].get_ydata(), np.abs(h), rtol=1e-12)

    ride = comfort.simulate_ride(50.0, C, K, "A", duration=5.0)
    fig = plots.ride_figure(ride, "test")
    np.testing.assert_array_equal(fig.axes[1].get_lines()[1].get_ydata(), ride["acc_w"])


def test_the_quarter_car_figure_plots_both_gains_and_their_ratio():
    from suspension import forced, quarter_car

    f = np.geomspace(0.1, 100.0, 50)
    one = forced.acceleration_gain(f, 43.5, 700.0, 3065.0)
    quarter = quarter_car.body_acceleration_gain(f, 43.5, 7.5, 3065.0, 700.0, 75e3)
    hop = float(quarter_car.wheel_hop_frequency(7.5, 3065.0, 75e3))
    fig = plots.quarter_car_gain_figure(f, one, quarter, hop, (0.2, 40.0), "title", parting=2.0)
    top, bottom = fig.axes
    curves = {line.get_label(): line.get_ydata() for line in top.get_lines()}
    np.testing.assert_array_equal(curves["one mass (the paper's model)"], one)
    np.testing.assert_array_equal(curves["quarter car"], quarter)
    assert f"wheel hop, {hop:.1f} Hz" in curves
    (ratio,) = [line.get_ydata() for line in bottom.get_lines() if len(line.get_ydata()) == f.size]
    np.testing.assert_allclose(ratio, quarter / one, rtol=1e-15)
