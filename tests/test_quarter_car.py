"""suspension.quarter_car: against a state-space model built here, the one-mass limit, the road integral."""

import warnings

import numpy as np
import pytest
from scipy import integrate, signal

from suspension import comfort, forced, quarter_car, scenario

# (m_s, m_u, k_s, c_s, k_t): a motorcycle rear corner per shock, a stiff heavy one, light damping,
# no damping, a heavy wheel
SETS = [
    (150.0, 7.5, 20e3, 1500.0, 75e3),
    (640.0, 15.0, 3065.0, 700.0, 150e3),
    (50.0, 7.5, 3065.0, 30.0, 200e3),
    (100.0, 10.0, 15e3, 0.0, 150e3),
    (40.0, 30.0, 8e3, 900.0, 60e3),
]
F = np.geomspace(0.01, 200.0, 400)


def state_space(m_s, m_u, k_s, c_s, k_t, output):
    """The two equations of motion, state (x_s, v_s, x_u, v_u), input y; one output row."""
    a = np.array(
        [
            [0.0, 1.0, 0.0, 0.0],
            [-k_s / m_s, -c_s / m_s, k_s / m_s, c_s / m_s],
            [0.0, 0.0, 0.0, 1.0],
            [k_s / m_u, c_s / m_u, -(k_s + k_t) / m_u, -c_s / m_u],
        ]
    )
    b = np.array([[0.0], [0.0], [0.0], [k_t / m_u]])
    rows = {
        "x_s": ([1.0, 0.0, 0.0, 0.0], 0.0),
        "x_u": ([0.0, 0.0, 1.0, 0.0], 0.0),
        "travel": ([1.0, 0.0, -1.0, 0.0], 0.0),
        "tyre": ([0.0, 0.0, -k_t, 0.0], k_t),  # k_t (y - x_u)
        "a_s": (a[1], 0.0),
    }
    c, d = rows[output]
    return signal.StateSpace(a, b, np.array([c]), np.array([[d]]))


def freqresp(params, output, f=F):
    """scipy's frequency response of one output. freqresp converts the state space to a transfer
    function, whose leading numerator coefficients are zero but for rounding (the outputs have
    relative degree 1 to 4); scipy trims them and warns, and the trimming is right."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", signal.BadCoefficients)
        _, h = signal.freqresp(state_space(*params, output), w=2 * np.pi * f)
    return h


@pytest.mark.parametrize("params", SETS)
def test_frequency_response_matches_scipy_freqresp_of_the_state_space(params):
    h_s, h_u = quarter_car.frequency_response(F, *params)
    np.testing.assert_allclose(h_s, freqresp(params, "x_s"), rtol=1e-8, atol=1e-14)
    np.testing.assert_allclose(h_u, freqresp(params, "x_u"), rtol=1e-8, atol=1e-14)


@pytest.mark.parametrize("params", SETS)
def test_helpers_match_scipy_freqresp_of_the_state_space(params):
    k_t = params[-1]
    np.testing.assert_allclose(
        quarter_car.body_acceleration_gain(F, *params), np.abs(freqresp(params, "a_s")), rtol=1e-8, atol=1e-12
    )
    np.testing.assert_allclose(
        quarter_car.suspension_travel(F, *params), np.abs(freqresp(params, "travel")), rtol=1e-8, atol=1e-14
    )
    # scipy's transfer function of k_t (y - x_u) has a direct term k_t and cancels at low frequency,
    # where the load is a millionth of k_t; quarter_car's form does not, so compare on the scale of k_t
    np.testing.assert_allclose(
        quarter_car.dynamic_tyre_load(F, *params), np.abs(freqresp(params, "tyre")), rtol=1e-8, atol=1e-12 * k_t
    )


def test_helpers_are_the_differences_of_the_responses():
    params = SETS[0]
    f = np.geomspace(0.5, 100.0, 100)  # away from f = 0, where the differences cancel
    h_s, h_u = quarter_car.frequency_response(f, *params)
    np.testing.assert_allclose(quarter_car.suspension_travel(f, *params), np.abs(h_s - h_u), rtol=1e-9)
    np.testing.assert_allclose(quarter_car.dynamic_tyre_load(f, *params), params[-1] * np.abs(h_u - 1), rtol=1e-9)
    np.testing.assert_allclose(quarter_car.body_acceleration_gain(f, *params), (2 * np.pi * f) ** 2 * np.abs(h_s))


@pytest.mark.parametrize("params", SETS)
def test_static_gain_is_one(params):
    h_s, h_u = quarter_car.frequency_response(0.0, *params)
    assert complex(h_s) == 1.0
    assert complex(h_u) == 1.0
    h_s, h_u = quarter_car.frequency_response(1e-6, *params)
    assert abs(h_s - 1) < 1e-6
    assert abs(h_u - 1) < 1e-6
    for helper in (quarter_car.body_acceleration_gain, quarter_car.suspension_travel, quarter_car.dynamic_tyre_load):
        assert float(helper(0.0, *params)) == 0.0


@pytest.mark.parametrize(("m", "c", "k"), [(50.0, 700.0, 3065.0), (640.0, 700.0, 3065.0), (50.0, 30.0, 3065.0)])
def test_one_mass_limit_is_the_transmissibility(m, c, k):
    """m_u -> 0 and k_t -> infinity: the wheel follows the road, the body sees the one-mass model."""
    f = np.geomspace(0.01, 100.0, 300)
    h_s, h_u = quarter_car.frequency_response(f, m, 1e-6, k, c, 1e12)
    np.testing.assert_allclose(np.abs(h_s), forced.transmissibility(f, m, c, k), rtol=1e-6)
    np.testing.assert_allclose(h_u, 1.0, atol=1e-6)
    np.testing.assert_allclose(
        quarter_car.body_acceleration_gain(f, m, 1e-6, k, c, 1e12), forced.acceleration_gain(f, m, c, k), rtol=1e-6
    )


def test_broadcasting_like_suspension_model():
    """Parameters of shape (P, 1) against frequencies of shape (N,) give (P, N), each row one set."""
    params = np.array(SETS)
    columns = [params[:, i : i + 1] for i in range(5)]
    h_s, h_u = quarter_car.frequency_response(F, *columns)
    assert h_s.shape == h_u.shape == (len(SETS), F.size)
    for row, one in enumerate(SETS):
        np.testing.assert_array_equal(h_s[row], quarter_car.frequency_response(F, *one)[0])
    for helper in (quarter_car.body_acceleration_gain, quarter_car.suspension_travel, quarter_car.dynamic_tyre_load):
        assert helper(F, *columns).shape == (len(SETS), F.size)
    assert quarter_car.frequency_response(1.0, *SETS[0])[0].shape == ()
    assert quarter_car.wheel_hop_frequency(columns[1], columns[2], columns[4]).shape == (len(SETS), 1)


def test_wheel_hop_frequency():
    m_u, k_s, k_t = 7.5, 20e3, 75e3
    assert float(quarter_car.wheel_hop_frequency(m_u, k_s, k_t)) == pytest.approx(
        np.sqrt(95e3 / 7.5) / (2 * np.pi), rel=1e-15
    )


def test_wheel_hop_frequency_is_near_the_second_peak_of_the_wheel_motion():
    """With m_u << m_s the second resonance of |H_u| is close to the wheel-hop frequency."""
    m_s, m_u, k_s, c_s, k_t = 300.0, 10.0, 20e3, 300.0, 150e3
    f_hop = float(quarter_car.wheel_hop_frequency(m_u, k_s, k_t))
    f = np.linspace(0.5 * f_hop, 1.5 * f_hop, 20001)
    _, h_u = quarter_car.frequency_response(f, m_s, m_u, k_s, c_s, k_t)
    assert f[np.argmax(np.abs(h_u))] == pytest.approx(f_hop, rel=0.03)


# --- the r.m.s. over an ISO 8608 road -----------------------------------------------------------


def _integrand(params, road_class, speed, weighting):
    """The integrand of a_w^2 in ln f: |W H_a|^2 G_d(n) / V f, with G_d typed from ISO 8608."""
    table = {"k": comfort.wk_weighting, "f": comfort.wf_weighting, None: lambda f: 1.0}
    g_d = {"A": 16e-6, "B": 64e-6, "C": 256e-6}[road_class]

    def integrand(log_f):
        f = np.exp(log_f)
        gain = quarter_car.body_acceleration_gain(f, *params) * table[weighting](f)
        return gain**2 * g_d * (f / speed / 0.1) ** -2 / speed * f

    return integrand


def rms_by_quad(params, road_class, speed, weighting):
    """The integral written out here with scipy's quad, one parameter set."""
    integrand = _integrand(params, road_class, speed, weighting)
    lo, hi = 0.011 * speed, 2.83 * speed
    m_s, m_u, k_s, _, k_t = params
    marks = [np.sqrt(k_s / m_s) / (2 * np.pi), float(quarter_car.wheel_hop_frequency(m_u, k_s, k_t))]
    marks = [np.log(x) for x in marks if lo < x < hi]
    value, _ = integrate.quad(
        lambda u: float(integrand(u)), np.log(lo), np.log(hi), points=marks, limit=400, epsabs=0, epsrel=1e-11
    )
    return np.sqrt(value)


@pytest.mark.parametrize("weighting", ["k", "f", None])
@pytest.mark.parametrize("params", [s for s in SETS if s[3] > 0])
def test_weighted_rms_matches_quadrature(params, weighting):
    expected = rms_by_quad(params, "B", 50 / 3.6, weighting)
    got = quarter_car.weighted_rms(*params, "B", 50 / 3.6, weighting)
    assert float(got) == pytest.approx(expected, rel=2e-6)
    fine = quarter_car.weighted_rms(*params, "B", 50 / 3.6, weighting, points=100_001)
    assert float(fine) == pytest.approx(expected, rel=1e-8)


@pytest.mark.parametrize("points", [3, 5, 8193])
def test_weighted_rms_is_the_trapezoid_rule_in_log_frequency(points):
    """The documented rule: ``points`` equally spaced in ln f from 0.011 V to 2.83 V, the end points halved."""
    params, speed = SETS[0], 50 / 3.6
    u = np.linspace(np.log(0.011 * speed), np.log(2.83 * speed), points)
    weights = np.full(points, u[1] - u[0])
    weights[0] = weights[-1] = (u[1] - u[0]) / 2
    expected = np.sqrt(np.sum(weights * _integrand(params, "B", speed, "k")(u)))
    got = quarter_car.weighted_rms(*params, "B", speed, "k", points=points)
    assert float(got) == pytest.approx(expected, rel=1e-12)
    if points == 8193:  # the documented default
        assert quarter_car.weighted_rms(*params, "B", speed, "k") == got


@pytest.mark.parametrize("weighting", ["k", "f"])
@pytest.mark.parametrize("m", [50.0, 640.0])
def test_weighted_rms_one_mass_limit_is_comfort_weighted_rms(m, weighting):
    c, k = 700.0, 3065.0
    quarter = quarter_car.weighted_rms(m, 1e-6, k, c, 1e12, "A", weighting=weighting, points=32769)
    assert float(quarter) == pytest.approx(comfort.weighted_rms(m, c, k, "A", weighting=weighting), rel=1e-7)
    unweighted = quarter_car.weighted_rms(m, 1e-6, k, c, 1e12, "A", weighting=None, points=32769)
    assert float(unweighted) == pytest.approx(comfort.weighted_rms(m, c, k, "A", weighted=False), rel=1e-7)


def test_weighted_rms_is_vectorised_over_parameter_sets():
    sets = np.array([s for s in SETS if s[3] > 0])
    columns = [sets[:, i : i + 1] for i in range(5)]
    together = quarter_car.weighted_rms(*columns, "C")
    assert together.shape == (len(sets), 1)
    one_by_one = [float(quarter_car.weighted_rms(*s, "C")) for s in sets]
    np.testing.assert_allclose(together[:, 0], one_by_one, rtol=1e-13)
    threaded = quarter_car.weighted_rms(*columns, "C", workers=2)
    np.testing.assert_array_equal(threaded, together)
    many = quarter_car.weighted_rms(np.linspace(100.0, 300.0, 200), 7.5, 20e3, 1500.0, 75e3, points=4001, workers=2)
    assert many.shape == (200,)
    assert np.all(np.diff(many) < 0)  # a heavier body on the same suspension rides softer
    assert quarter_car.weighted_rms(*SETS[0]).shape == ()


def test_weighted_rms_scales_with_the_road_class():
    a = quarter_car.weighted_rms(*SETS[0], "A")
    assert float(quarter_car.weighted_rms(*SETS[0], "B")) == pytest.approx(2 * float(a), rel=1e-12)


def test_scenario_tyre_and_unsprung_mass():
    assert 100e3 <= scenario.TYRE_STIFFNESS <= 250e3
    assert scenario.REAR_UNSPRUNG_MASS == 15.0
    # per shock of the twin-shock rear: the wheel hops well above the body's 1 to 3 Hz
    per_shock = float(
        quarter_car.wheel_hop_frequency(
            scenario.REAR_UNSPRUNG_MASS / scenario.REAR_SHOCKS, 3065.0, scenario.TYRE_STIFFNESS / scenario.REAR_SHOCKS
        )
    )
    assert 10.0 < per_shock < 30.0


# --- input checks -------------------------------------------------------------------------------

GOOD = dict(m_s=150.0, m_u=7.5, k_s=20e3, c_s=1500.0, k_t=75e3)
BAD_PARAMS = [
    ("m_s", 0.0, "sprung mass must be positive and finite, got m_s=0.0 kg"),
    ("m_s", -150.0, "sprung mass must be positive and finite, got m_s=-150.0 kg"),
    ("m_u", np.nan, "unsprung mass must be positive and finite, got m_u=nan kg"),
    ("k_s", -1.0, "suspension stiffness must be positive and finite, got k_s=-1.0 N/m"),
    ("c_s", -1.0, "suspension damping coefficient must be non-negative and finite, got c_s=-1.0 N s/m"),
    ("k_t", np.inf, "tyre stiffness must be positive and finite, got k_t=inf N/m"),
    ("k_t", [75e3, 0.0], r"tyre stiffness must be positive and finite, got k_t=0.0 N/m \(at index 1\)"),
    ("m_s", "heavy", "sprung mass must be a real number"),
]
RESPONSES = [
    quarter_car.frequency_response,
    quarter_car.body_acceleration_gain,
    quarter_car.suspension_travel,
    quarter_car.dynamic_tyre_load,
]


@pytest.mark.parametrize("function", RESPONSES)
@pytest.mark.parametrize(("name", "value", "message"), BAD_PARAMS)
def test_responses_name_a_bad_parameter(function, name, value, message):
    with pytest.raises(ValueError, match=message):
        function(1.0, **{**GOOD, name: value})


@pytest.mark.parametrize("function", RESPONSES)
def test_responses_name_a_bad_frequency(function):
    with pytest.raises(ValueError, match=r"frequency must be non-negative and finite, got f=-1\.0 Hz"):
        function(-1.0, **GOOD)


@pytest.mark.parametrize(("name", "value", "message"), BAD_PARAMS)
def test_weighted_rms_names_a_bad_parameter(name, value, message):
    with pytest.raises(ValueError, match=message):
        quarter_car.weighted_rms(**{**GOOD, name: value})


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(c_s=0.0), "without damping the r.m.s. acceleration is infinite: c_s must be positive, got c_s=0.0 N s/m"),
        (dict(road_class="X"), "road_class must be one of"),
        (dict(speed=0.0), "speed must be positive and finite, got speed=0.0 m/s"),
        (dict(weighting="d"), r"weighting must be one of \['f', 'k'\], got weighting='d'"),
        (dict(points=2), "points must be a whole number of at least 3, got points=2"),
        (dict(points=1000.0), "points must be a whole number of at least 3, got points=1000.0"),
        (dict(workers=0), "workers must be a whole number of at least 1, got workers=0"),
    ],
)
def test_weighted_rms_names_a_bad_option(kwargs, message):
    with pytest.raises(ValueError, match=message):
        quarter_car.weighted_rms(**{**GOOD, **kwargs})


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((0.0, 20e3, 75e3), "unsprung mass must be positive and finite, got m_u=0.0 kg"),
        ((7.5, -20e3, 75e3), "suspension stiffness must be positive and finite, got k_s=-20000.0 N/m"),
        ((7.5, 20e3, np.nan), "tyre stiffness must be positive and finite, got k_t=nan N/m"),
    ],
)
def test_wheel_hop_frequency_names_a_bad_parameter(args, message):
    with pytest.raises(ValueError, match=message):
        quarter_car.wheel_hop_frequency(*args)


def test_weighted_rms_refuses_a_set_without_damping_among_damped_ones():
    """Without damping the r.m.s. is infinite: one undamped set in an array is an error, not a number."""
    with pytest.raises(ValueError, match="c_s"):
        quarter_car.weighted_rms(150.0, 7.5, 20e3, [1500.0, 0.0], 75e3)
