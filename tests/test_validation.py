"""Validation and boundary branches: each bad input is refused with a message that names the
parameter (or the element) and the value; each boundary value on the allowed side is accepted."""

import numpy as np
import pytest
from scipy import stats

from suspension import comfort, damper, fit, forced

K, C = 3065.0, 700.0


# --- road_profile -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((100.0, 0.2), r"dx must be at most 0\.1767 m to resolve 2\.83 cycles/m, got dx=0\.2 m"),
        ((1.5, 0.1), r"length must hold at least 16 samples of dx, got length=1\.5 m"),
        ((100.0, 0.1, "A", -1), r"seed must be a non-negative whole number, got seed=-1"),
        ((100.0, 0.1, "A", 1.5), r"seed must be a non-negative whole number, got seed=1\.5"),
        ((100.0, 0.1, "Z"), r"road_class must be one of \['A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'\], got 'Z'"),
        (([100.0, 200.0], 0.1), r"road length must be a single number in m, got length of shape \(2,\)"),
        ((100.0, 0.0), r"sample spacing must be positive and finite, got dx=0\.0 m"),
    ],
)
def test_road_profile_rejects(args, message):
    with pytest.raises(ValueError, match=message):
        comfort.road_profile(*args)


def test_road_profile_boundaries_are_accepted():
    dx = 1 / (2 * 2.83)  # exactly the coarsest spacing that resolves the band
    assert comfort.road_profile(100.0, dx)[0].size == round(100.0 / dx)
    assert comfort.road_profile(1.6, 0.1)[0].size == 16  # exactly 16 samples
    assert comfort.road_profile(1.6, 0.1, seed=0)[1].size == 16


# --- line_fit and curvature ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("x", "y", "kwargs", "message"),
    [
        ([0, 1, 2], [0, 1], {}, r"x and y must be 1-D arrays of equal length, got shapes \(3,\) and \(2,\)"),
        ([[0, 1, 2]], [[0, 1, 2]], {}, r"got shapes \(1, 3\) and \(1, 3\)"),
        ([0, 1], [0, 1], {}, r"a line fit with a standard error needs at least 3 points, got 2"),
        ([0, 1, np.nan], [0, 1, 2], {}, r"x and y must be finite"),
        ([0, 1, 2], [0, np.inf, 2], {}, r"x and y must be finite"),
        ([2, 2, 2], [0, 1, 2], {}, r"x is constant \(2\.0\): the slope is undetermined"),
        ([0, 1, 2], [0, 1, 3], {"level": 0.0}, r"level must be in \(0, 1\), got level=0\.0"),
        ([0, 1, 2], [0, 1, 3], {"level": 1.0}, r"level must be in \(0, 1\), got level=1\.0"),
    ],
)
def test_line_fit_rejects(x, y, kwargs, message):
    with pytest.raises(ValueError, match=message):
        fit.line_fit(x, y, **kwargs)


def test_line_fit_intervals_from_the_textbook_formulas():
    """Slope and intercept with their standard errors and intervals, from the normal equations:
    s^2 = SSE/(n-2), se(b) = s/sqrt(Sxx), se(a) = s sqrt(1/n + xbar^2/Sxx), t_{n-2} quantile."""
    x = np.array([0.0, 1.0, 2.0, 3.0, 4.5, 6.0])
    y = np.array([1.0, 2.9, 5.2, 6.8, 10.1, 12.6])
    n = x.size
    xbar, ybar = x.mean(), y.mean()
    sxx = np.sum((x - xbar) ** 2)
    b = np.sum((x - xbar) * (y - ybar)) / sxx
    a = ybar - b * xbar
    s = np.sqrt(np.sum((y - a - b * x) ** 2) / (n - 2))
    se_b, se_a = s / np.sqrt(sxx), s * np.sqrt(1 / n + xbar**2 / sxx)
    for level in (0.9, 0.95, 0.99):
        q = stats.t.ppf(0.5 + level / 2, n - 2)
        got = fit.line_fit(x, y, level=level)
        assert got.slope == pytest.approx(b, rel=1e-13) and got.intercept == pytest.approx(a, rel=1e-13)
        assert got.slope_se == pytest.approx(se_b, rel=1e-12)
        assert got.intercept_se == pytest.approx(se_a, rel=1e-12)
        np.testing.assert_allclose(got.slope_ci, (b - q * se_b, b + q * se_b), rtol=1e-12)
        np.testing.assert_allclose(got.intercept_ci, (a - q * se_a, a + q * se_a), rtol=1e-12)
        assert got.level == level and got.n == n
        np.testing.assert_allclose(got.residuals, y - (b * x + a), atol=1e-12)
        r2 = 1 - np.sum((y - a - b * x) ** 2) / np.sum((y - ybar) ** 2)
        assert got.r_squared == pytest.approx(r2, rel=1e-12)


@pytest.mark.parametrize(
    ("x", "y", "message"),
    [
        ([0, 1, 2, 3], [0, 1, 2], r"x and y must be 1-D arrays of equal length, got shapes \(4,\) and \(3,\)"),
        ([0, 1, 2], [0, 1, 4], r"a test of a quadratic term needs 4 points at 3 distinct x, got 3 points"),
        ([0, 0, 1, 1], [0, 0, 1, 1], r"needs 4 points at 3 distinct x, got 4 points"),
        ([0, 1, 2, np.nan], [0, 1, 4, 9], r"x and y must be finite"),
    ],
)
def test_curvature_rejects(x, y, message):
    with pytest.raises(ValueError, match=message):
        fit.curvature(x, y)


def test_curvature_at_its_smallest_size_and_on_an_exact_line():
    """Four points at three distinct x are enough; an exact line has q = 0 to rounding."""
    c4 = fit.curvature([0.0, 1.0, 2.0, 2.0], [0.0, 1.0, 4.0, 4.2])
    assert c4.dof == 1
    line = fit.curvature([1.0, 2.0, 3.0, 4.0, 5.0], [2.0, 4.0, 6.0, 8.0, 10.0])
    assert abs(line.q) < 1e-12


# --- the damper ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("friction", "message"),
    [
        ((1.0,), r"friction must be a pair \(F_rebound, F_compression\) of forces in N, got friction=\(1\.0,\)"),
        ((1.0, 2.0, 3.0), r"got friction=\(1\.0, 2\.0, 3\.0\)"),
        ((-1.0, 2.0), r"rebound friction must be non-negative and finite, got F_rebound=-1\.0 N"),
        ((1.0, np.nan), r"compression friction must be non-negative and finite, got F_compression=nan N"),
    ],
)
def test_bilinear_response_rejects_friction(friction, message):
    with pytest.raises(ValueError, match=message):
        damper.bilinear_response([0.0, 1.0], 50.0, C, 335.0, K, friction=friction)


def test_count_reversals_refuses_a_plain_tuple():
    with pytest.raises(TypeError, match="response must be the result of bilinear_response, got tuple"):
        damper.count_reversals((np.zeros(2), np.zeros(2), np.zeros(0)), 0.0)


# --- forced response ----------------------------------------------------------------------------


def test_undamped_transmissibility_is_the_textbook_one():
    """c = 0 is allowed for T: T = 1/|1 - r^2|, and the peak functions refuse it by name."""
    f = np.array([0.1, 0.5, 2.0])
    fn = np.sqrt(K / 50.0) / (2 * np.pi)
    np.testing.assert_allclose(forced.transmissibility(f, 50.0, 0.0, K), 1 / np.abs(1 - (f / fn) ** 2), rtol=1e-13)
    with pytest.raises(ValueError, match=r"without damping the transmissibility peak is infinite: c must be positive"):
        forced.resonance(50.0, 0.0, K)


@pytest.mark.parametrize("n", [1, 2, 5])
def test_transmissibility_keeps_the_shape_of_f(n):
    f = np.linspace(0.5, 3.0, n)
    assert forced.transmissibility(f, 50.0, C, K).shape == (n,)
    assert np.ndim(forced.transmissibility(1.0, 50.0, C, K)) == 0


# --- return shapes ------------------------------------------------------------------------------

from suspension import measures, model, quarter_car  # noqa: E402

QC = (250.0, 35.0, 20000.0, 1500.0, 200000.0)
ARRAY_FUNCTIONS = {
    "wk_weighting": lambda f: comfort.wk_weighting(f + 0.5),
    "wf_weighting": lambda f: comfort.wf_weighting(f + 0.5),
    "weighting_magnitude": lambda f: comfort.weighting_magnitude(f + 0.5, "k"),
    "road_psd": lambda f: comfort.road_psd(f + 0.1),
    "temporal_psd": lambda f: comfort.temporal_psd(f + 0.5),
    "msdv": lambda f: comfort.msdv(f, 60.0),
    "vomiting_percentage": lambda f: comfort.vomiting_percentage(f),
    "transmissibility": lambda f: forced.transmissibility(f + 0.5, 50.0, C, K),
    "acceleration_gain": lambda f: forced.acceleration_gain(f + 0.5, 50.0, C, K),
    "body_acceleration_gain": lambda f: quarter_car.body_acceleration_gain(f + 0.5, *QC),
    "suspension_travel": lambda f: quarter_car.suspension_travel(f + 0.5, *QC),
    "dynamic_tyre_load": lambda f: quarter_car.dynamic_tyre_load(f + 0.5, *QC),
    "free_response": lambda t: model.free_response(t, 50.0, C, K),
    "free_velocity": lambda t: model.free_velocity(t, 50.0, C, K),
    "decay_envelope": lambda t: model.decay_envelope(t, 50.0, C, K),
    "static_sag": lambda m: measures.static_sag(m + 1.0, K),
}


@pytest.mark.parametrize("shape", [(1,), (1, 1), (3,)])
def test_regime_gives_an_array_of_labels_for_an_array_of_masses(shape):
    """c^2 - 4mk = 490000 - 4 * 30 * 3065 > 0: 30 kg is overdamped; an array stays an array."""
    got = model.regime(np.full(shape, 30.0), C, K)
    assert isinstance(got, np.ndarray) and got.shape == shape and set(got.ravel()) == {"overdamped"}
    assert model.regime(30.0, C, K) == "overdamped"


@pytest.mark.parametrize("n", [1, 2, 7])
@pytest.mark.parametrize("name", sorted(ARRAY_FUNCTIONS))
def test_an_array_of_any_length_gives_an_array_of_that_length(name, n):
    """A length-1 array gives a length-1 array, not a scalar; a scalar gives a 0-d result."""
    f = ARRAY_FUNCTIONS[name]
    got = f(np.linspace(0.0, 2.0, n))
    assert isinstance(got, np.ndarray) and got.shape == (n,)
    assert np.ndim(f(1.0)) == 0
