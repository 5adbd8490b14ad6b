"""The numerics that go beyond the paper, each against an independent reference."""

import numpy as np
import pytest
from scipy import integrate, optimize, signal

from suspension import comfort, damper, forced, measures, model

from .reference import relative_error, response

K, C = 3065.0, 700.0
C_COMP = 335.0


# --- the bilinear damper ------------------------------------------------------------------------


def half_cycles(m, c_rebound, c_compression, k, x0, n):
    """Exact extremes and switch times of a bilinear damper released from rest at x0.

    Each half cycle starts at rest and is a linear underdamped motion that ends at rest after
    exactly pi/omega_d, at -x_start * exp(-zeta pi / sqrt(1 - zeta^2)).
    """
    times, extremes, t, x = [0.0], [x0], 0.0, x0
    for _ in range(n):
        c = c_compression if x > 0 else c_rebound  # from above equilibrium the mass moves down
        zeta = c / (2 * np.sqrt(m * k))
        wd = np.sqrt(k / m) * np.sqrt(1 - zeta * zeta)
        t += np.pi / wd
        x = -x * np.exp(-zeta * np.pi / np.sqrt(1 - zeta * zeta))
        times.append(t)
        extremes.append(x)
    return np.array(times), np.array(extremes)


@pytest.mark.parametrize("m", [50.0, 640.0, 200.0])
def test_bilinear_switches_at_the_exact_half_cycles(m):
    times, extremes = half_cycles(m, C, C_COMP, K, 0.1, 6)
    t = np.linspace(0, times[-1] * 0.999, 4001)
    x, _, switches = damper.bilinear_response(t, m, C, C_COMP, K, 0.1, 0.0)
    n = 5  # the grid ends inside the sixth half cycle: five switches, no more, no fewer
    assert len(switches) == n
    np.testing.assert_allclose(switches[:n], times[1 : n + 1], rtol=1e-9)
    # between switches the motion is the linear free response from the last extreme
    for i in range(n):
        inside = (t > times[i]) & (t < times[i + 1])
        c = C_COMP if extremes[i] > 0 else C
        exact = model.free_response(t[inside] - times[i], m, c, K, extremes[i], 0.0)
        np.testing.assert_allclose(x[inside], exact, atol=1e-9 * 0.1)


def test_bilinear_with_equal_coefficients_is_the_linear_response():
    t = np.linspace(0, 10, 1001)
    x, v, _ = damper.bilinear_response(t, 640.0, C, C, K, 0.1, 0.3)
    assert relative_error(x, response(t, 640.0, C, K, 0.1, 0.3)) < 1e-9
    assert relative_error(v, response(t, 640.0, C, K, 0.1, 0.3, velocity=True)) < 1e-9


def test_bilinear_energy_never_increases():
    t = np.linspace(0, 15, 3001)
    x, v, _ = damper.bilinear_response(t, 640.0, C, C_COMP, K, 0.1, 0.0)
    energy = 0.5 * 640.0 * v**2 + 0.5 * K * x**2
    assert np.all(np.diff(energy) <= 1e-12 * energy[0])


def test_bilinear_overdamped_never_switches():
    t = np.linspace(0, 3, 301)
    x, _, switches = damper.bilinear_response(t, 30.0, C, 2 * C, K, 0.1, 0.0)
    assert switches.size == 0
    assert relative_error(x, response(t, 30.0, 2 * C, K, 0.1, 0.0)) < 1e-9  # compression only


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(m=0.0), "mass must be positive"),
        (dict(c_compression=-1.0), "compression damping coefficient must be non-negative"),
        (dict(t=[0.0, 2.0, 1.0]), "increasing"),
    ],
)
def test_bilinear_rejects(kwargs, message):
    args = dict(t=[0.0, 1.0], m=50.0, c_rebound=C, c_compression=C_COMP, k=K) | kwargs
    with pytest.raises(ValueError, match=message):
        damper.bilinear_response(**args)


# --- decay measures -----------------------------------------------------------------------------


@pytest.mark.parametrize("m", [45.0, 50.0, 200.0, 640.0])
def test_decay_measures_against_the_reference_response(m):
    td = measures.damped_period(m, C, K)
    t = np.array([0.0, td, 2 * td])
    x = response(t, m, C, K, 0.1, 0.0)  # released from rest: maxima one period apart
    assert np.log(x[0] / x[1]) == pytest.approx(measures.log_decrement(m, C, K), rel=1e-10)
    assert np.log(x[1] / x[2]) == pytest.approx(measures.log_decrement(m, C, K), rel=1e-8)
    first_minimum = response(np.array([td / 2]), m, C, K, 0.1, 0.0)[0]
    assert -first_minimum / 0.1 == pytest.approx(measures.overshoot(m, C, K), rel=1e-10)


# Overdamped (30 kg): released from rest; pushed towards 0 without passing it (no extreme); pushed
# away (its one extreme beyond x0); pushed through zero to an extreme outside the band, and to one
# inside it (-0.0017 m against 0.002 m); just overdamped (39.9 kg) through zero. Underdamped: 40,
# 50 and 640 kg from rest; 50 kg pushed through zero to a first extreme inside the band (-0.0003 m)
# and outside it (-0.0042 m), and away from it; 40 and 640 kg pushed.
SETTLING = [(30.0, 0.0), (30.0, -1.0), (30.0, 1.0), (30.0, -5.0), (30.0, -1.9), (39.9, -3.0)]
SETTLING += [(40.0, 0.0), (50.0, 0.0), (640.0, 0.0), (50.0, -0.5), (50.0, -1.0), (50.0, 0.5), (40.0, -5.0)]
SETTLING += [(640.0, -1.0)]


def _settles_at(ts, m, v0):
    """|x(ts)| is on the band, and the 60-digit reference stays inside it at 4000 later times."""
    level = 0.02 * 0.1
    assert abs(response(np.array([ts]), m, C, K, 0.1, v0)[0]) == pytest.approx(level, rel=1e-9)
    later = np.linspace(ts * (1 + 1e-9), ts + 20 * measures.damped_period(640.0, C, K), 4000)
    assert np.all(np.abs(response(later, m, C, K, 0.1, v0)) < level)


@pytest.mark.parametrize(("m", "v0"), SETTLING)
def test_settling_time_against_a_dense_reference(m, v0):
    _settles_at(measures.settling_time(m, C, K, 0.1, v0), m, v0)


def test_measures_reject_non_oscillating_motion():
    with pytest.raises(ValueError, match="underdamped motion only"):
        measures.log_decrement(30.0, C, K)
    assert measures.overshoot(30.0, C, K) == 0.0


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: measures.damped_period(0.0, C, K), r"mass must be positive and finite, got m=0\.0 kg"),
        (
            lambda: measures.damped_period([50.0, 60.0], C, K),
            r"mass must be a single number in kg, got m of shape \(2,\)",
        ),
        (
            lambda: measures.log_decrement(50.0, -1.0, K),
            r"damping coefficient must be non-negative and finite, got c=-1\.0 N s/m",
        ),
        (lambda: measures.overshoot(50.0, C, np.nan), r"stiffness must be positive and finite, got k=nan N/m"),
        (lambda: measures.overshoot(50.0, [C, C], K), r"damping coefficient must be a single number in N s/m"),
        (lambda: measures.settling_time(50.0, C, -K), r"stiffness must be positive and finite, got k=-3065\.0 N/m"),
        (lambda: measures.settling_time(50.0, C, K, x0=np.inf), r"initial displacement must be finite, got x0=inf m"),
        (lambda: measures.settling_time(50.0, C, K, x0=0.0), r"non-zero initial displacement, got x0=0\.0 m"),
        (lambda: measures.settling_time(50.0, C, K, v0=np.nan), r"initial velocity must be finite, got v0=nan m/s"),
        (lambda: measures.settling_time(50.0, C, K, v0=[0.0, 1.0]), r"initial velocity must be a single number in m/s"),
        (
            lambda: measures.settling_time(50.0, C, K, band=1.5),
            r"band must be in \(0, 1\) \(a fraction of \|x0\|\), got band=1\.5",
        ),
        (lambda: measures.settling_time(50.0, C, K, band="2 %"), r"band must be a real number"),
        (lambda: measures.static_sag(50.0, 0.0), r"stiffness must be positive and finite, got k=0\.0 N/m"),
        (lambda: measures.static_sag(-1.0, K), r"mass must be positive and finite, got m=-1\.0 kg"),
    ],
)
def test_measures_reject(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_static_sag():
    assert measures.static_sag(640.0, K) == pytest.approx(640 * 9.80665 / 3065, rel=1e-15)


@pytest.mark.parametrize(
    ("m", "deflection", "carried"),
    # 30 kg on 3065 N/m sags 30 * 9.80665 / 3065 = 0.0959868 m; 640 kg sags 2.0477 m
    [(30.0, 0.0960, True), (30.0, 0.0959, False), (640.0, 0.0979, False), (640.0, 2.048, True)],
)
def test_sag_within_the_tested_deflection(m, deflection, carried):
    assert measures.sag_within(m, K, deflection) is carried


def test_a_sag_equal_to_the_deflection_is_within_it():
    """1 kg on 9.80665 N/m sags exactly 1 m (both products are exact in floating point)."""
    assert measures.sag_within(1.0, 9.80665, 1.0) is True
    assert measures.sag_within(1.0, 9.80665, np.nextafter(1.0, 0.0)) is False


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((30.0, K, 0.0), r"deflection must be positive and finite, got deflection=0\.0 m"),
        ((30.0, -1.0, 0.1), r"stiffness must be positive and finite, got k=-1\.0 N/m"),
        (([30.0, 40.0], K, 0.1), r"mass must be a single number in kg, got m of shape \(2,\)"),
    ],
)
def test_sag_within_names_a_bad_argument(args, message):
    with pytest.raises(ValueError, match=message):
        measures.sag_within(*args)


# --- forced response ----------------------------------------------------------------------------


@pytest.mark.parametrize("m", [30.0, 50.0, 640.0])
def test_transmissibility_matches_scipy_freqresp(m):
    f = np.geomspace(0.01, 50, 300)
    _, h = signal.freqresp(signal.lti(*forced.transfer_function(m, C, K)), w=2 * np.pi * f)
    np.testing.assert_allclose(forced.transmissibility(f, m, C, K), np.abs(h), rtol=1e-12)
    np.testing.assert_allclose(forced.acceleration_gain(f, m, C, K), (2 * np.pi * f) ** 2 * np.abs(h), rtol=1e-12)


@pytest.mark.parametrize("m", [30.0, 50.0, 640.0, 5000.0])
def test_resonance_is_the_numerical_maximum(m):
    f_peak, t_peak = forced.resonance(m, C, K)
    found = optimize.minimize_scalar(
        lambda f: -forced.transmissibility(f, m, C, K), bounds=(1e-4, 20), method="bounded", options={"xatol": 1e-12}
    )
    assert f_peak == pytest.approx(found.x, rel=1e-5)
    assert t_peak == pytest.approx(-found.fun, rel=1e-12)
    assert f_peak < float(model.natural_frequency(m, K)) / (2 * np.pi)


def test_steady_state_amplitude_by_integration():
    """Integrate the base-excited ODE through the transient; the amplitude is T at that frequency."""
    m = 640.0
    f, t_peak = forced.resonance(m, C, K)
    w = 2 * np.pi * f

    def rhs(t, s):
        y, ydot = np.sin(w * t), w * np.cos(w * t)
        return [s[1], (-C * (s[1] - ydot) - K * (s[0] - y)) / m]

    period = 1 / f
    t_end = 40 / (C / (2 * m))  # forty time constants: the free part has died out
    t_eval = np.linspace(t_end - 2 * period, t_end, 2001)
    sol = integrate.solve_ivp(rhs, (0, t_end), [0, 0], method="DOP853", t_eval=t_eval, rtol=1e-11, atol=1e-13)
    assert np.max(np.abs(sol.y[0])) == pytest.approx(t_peak, rel=1e-5)


# --- ride comfort -------------------------------------------------------------------------------

# W_k weighting factors at the one-third-octave band centres, ISO 2631-1:1997 (tabulated there as
# factors x 1000), transcribed to three decimals.
WK_TABLE = {
    0.5: 0.418, 0.63: 0.459, 0.8: 0.477, 1.0: 0.482, 1.25: 0.484, 1.6: 0.494, 2.0: 0.531, 2.5: 0.631,
    3.15: 0.804, 4.0: 0.967, 5.0: 1.039, 6.3: 1.054, 8.0: 1.036, 10.0: 0.988, 12.5: 0.902, 16.0: 0.768,
    20.0: 0.636, 25.0: 0.513, 31.5: 0.405, 40.0: 0.314, 50.0: 0.246, 63.0: 0.186, 80.0: 0.132,
}  # fmt: skip


def test_wk_matches_the_tabulated_factors():
    """Within one unit of the table's last (third) decimal at every band centre."""
    f = np.array(list(WK_TABLE))
    np.testing.assert_allclose(comfort.wk_weighting(f), list(WK_TABLE.values()), rtol=0, atol=1e-3)


def test_wk_matches_an_independent_evaluation_of_its_transfer_function():
    """The product of the four factors of Annex A, evaluated directly at s = 2 pi i f."""
    f = np.geomspace(0.1, 200, 200)
    s = 2j * np.pi * f
    w = {key: 2 * np.pi * value for key, value in comfort.WK.items() if key.startswith("f")}
    q1 = 1 / np.sqrt(2)
    hh = s**2 / (s**2 + w["f1"] * s / q1 + w["f1"] ** 2)
    hl = w["f2"] ** 2 / (s**2 + w["f2"] * s / q1 + w["f2"] ** 2)
    ht = (1 + s / w["f3"]) / (1 + s / (0.63 * w["f4"]) + s**2 / w["f4"] ** 2)
    hs = (s**2 + w["f5"] * s / 0.91 + w["f5"] ** 2) / (s**2 + w["f6"] * s / 0.91 + w["f6"] ** 2)
    np.testing.assert_allclose(comfort.wk_weighting(f), np.abs(hh * hl * ht * hs), rtol=1e-12)


def test_digital_wk_filter_follows_the_analogue_one():
    f = np.geomspace(0.3, 40, 50)
    _, h = signal.sosfreqz(comfort.wk_filter(1000.0), worN=f, fs=1000.0)
    np.testing.assert_allclose(np.abs(h), comfort.wk_weighting(f), rtol=1e-2)


def test_road_profile_has_the_iso_8608_mean_square():
    """ISO 8608: G_d(n) = G_d(n0) (n/n0)^-2, n0 = 0.1 cycles/m, G_d(n0) = 64e-6 m^3 for class B
    (the standard's table), summed over the lines n = i/L of the band 0.011 to 2.83 cycles/m."""
    x, z, slope = comfort.road_profile(1000.0, 0.005, "B", seed=3)
    n = np.arange(1, 20000) / 1000.0
    inside = (n >= 0.011) & (n <= 2.83)
    expected = np.sum(64e-6 * (n[inside] / 0.1) ** -2 * (1 / 1000.0))
    assert np.mean(z**2) == pytest.approx(expected, rel=1e-10)
    # the slope is the derivative of the elevation (central differences, 70 samples per shortest wave)
    np.testing.assert_allclose(np.gradient(z, x)[1:-1], slope[1:-1], atol=0.01 * np.std(slope))


def test_road_profile_psd_falls_as_n_squared():
    _, z, _ = comfort.road_profile(4000.0, 0.05, "C", seed=7)
    n, psd = signal.welch(z, fs=1 / 0.05, nperseg=8192)
    band = (n > 0.05) & (n < 2.0)
    slope = np.polyfit(np.log(n[band]), np.log(psd[band]), 1)[0]
    assert slope == pytest.approx(-2.0, abs=0.15)


def test_road_profile_is_seeded():
    assert np.array_equal(comfort.road_profile(100.0, 0.1, "A", 5)[1], comfort.road_profile(100.0, 0.1, "A", 5)[1])
    assert not np.array_equal(comfort.road_profile(100.0, 0.1, "A", 5)[1], comfort.road_profile(100.0, 0.1, "A", 6)[1])


@pytest.mark.parametrize(("m", "road_class"), [(50.0, "A"), (640.0, "C")])
def test_time_domain_ride_agrees_with_the_spectral_rms(m, road_class):
    ride = comfort.simulate_ride(m, C, K, road_class, duration=40.0, seed=2)
    assert ride["rms_w"] == pytest.approx(comfort.weighted_rms(m, C, K, road_class), rel=0.01)
    assert ride["rms"] == pytest.approx(comfort.weighted_rms(m, C, K, road_class, weighted=False), rel=0.01)


def test_rms_scales_with_the_road_class():
    """G_d quadruples from class to class, so the r.m.s. doubles."""
    a = comfort.weighted_rms(50.0, C, K, "A")
    assert comfort.weighted_rms(50.0, C, K, "B") == pytest.approx(2 * a, rel=1e-9)


def test_comfort_reactions_and_errors():
    assert comfort.comfort_reactions(0.0) == ["not uncomfortable"]
    assert comfort.comfort_reactions(0.9) == ["fairly uncomfortable", "uncomfortable"]
    assert comfort.comfort_reactions(3.0) == ["extremely uncomfortable"]
    with pytest.raises(ValueError, match="road_class must be one of"):
        comfort.road_psd(0.1, "I")
    with pytest.raises(ValueError, match="speed must be positive"):
        comfort.weighted_rms(50.0, C, K, "A", speed=0.0)
    with pytest.raises(ValueError, match="fs must be at least 1000 Hz"):
        comfort.wk_filter(200.0)


def test_road_classes_are_those_of_iso_8608():
    """G_d(n0) of ISO 8608's classes A to H, as tabulated in the standard (10^-6 m^3)."""
    table = {"A": 16, "B": 64, "C": 256, "D": 1024, "E": 4096, "F": 16384, "G": 65536, "H": 262144}
    assert comfort.ROAD_CLASSES.keys() == table.keys()
    for name, value in table.items():
        assert comfort.ROAD_CLASSES[name] == pytest.approx(value * 1e-6, rel=1e-15)


def test_bilinear_response_on_a_grid_sparser_than_its_half_cycles():
    """Light damping, two times ten seconds apart: many velocity reversals fall between them."""
    t = np.array([0.0, 10.0])
    x, v, switches = damper.bilinear_response(t, 50.0, 0.7, 0.7, 3065.0, 0.1, 0.0)
    assert len(switches) > 10
    # equal coefficients: the linear closed form
    np.testing.assert_allclose(x, model.free_response(t, 50.0, 0.7, 3065.0, 0.1, 0.0), atol=1e-9)
    np.testing.assert_allclose(v, model.free_velocity(t, 50.0, 0.7, 3065.0, 0.1, 0.0), atol=1e-8)
