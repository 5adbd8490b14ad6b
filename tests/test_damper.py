"""The bilinear damper with Coulomb friction, against closed-form half cycles."""

import math

import numpy as np
import pytest

from suspension import damper, model

K, C, C_COMP = 3065.0, 700.0, 335.0


def coulomb_half_cycles(m, c_rebound, c_compression, k, x0, friction, n=200):
    """Exact half cycles of a mass released from rest at x0, with viscous and Coulomb damping.

    A half cycle from rest at x_s on the stroke of direction d (the sign of -x_s) is the linear
    underdamped oscillator about the offset equilibrium e = -d F_d / k: after pi / omega_d it is
    again at rest, at e - (x_s - e) exp(-zeta pi / sqrt(1 - zeta^2)). It starts only if
    |k x_s| > F_d; otherwise the mass sticks at x_s.

    Returns the starts (time, position, stroke coefficient, offset equilibrium) of the half
    cycles, and the time and position where the mass sticks (None if it has not after n).
    """
    f_rebound, f_compression = friction
    t, x, halves = 0.0, x0, []
    for _ in range(n):
        d = -np.sign(x)
        c, f = (c_rebound, f_rebound) if d > 0 else (c_compression, f_compression)
        if d == 0 or abs(k * x) <= f:
            return halves, t, x
        e = -d * f / k
        zeta = c / (2 * np.sqrt(m * k))
        halves.append((t, x, c, e))
        t += np.pi / (np.sqrt(k / m) * np.sqrt(1 - zeta * zeta))
        x = e - (x - e) * np.exp(-zeta * np.pi / np.sqrt(1 - zeta * zeta))
    return halves, None, None  # still moving after n half cycles


FRICTION_CASES = [
    (50.0, C, C_COMP, (15.6, 14.7)),  # the fitted intercepts of the committed bench file
    (640.0, C, C_COMP, (15.6, 14.7)),
    (200.0, C, C_COMP, (40.0, 0.0)),  # friction on rebound only
    (200.0, C, C_COMP, (0.0, 25.0)),  # on compression only
    (50.0, 0.0, 0.0, (20.0, 20.0)),  # pure Coulomb friction: no viscous damping
    (50.0, 0.0, C_COMP, (5.0, 30.0)),  # an undamped rebound stroke with friction
    # friction below 1 N and unequal: a reversal with a spring force of 0.31 N, between the two
    (640.0, C, C_COMP, (0.2, 0.5)),
]


@pytest.mark.parametrize(("m", "c_rebound", "c_compression", "friction"), FRICTION_CASES)
def test_friction_follows_the_closed_form_half_cycles_and_sticks(m, c_rebound, c_compression, friction):
    halves, t_stick, x_stick = coulomb_half_cycles(m, c_rebound, c_compression, K, 0.1, friction)
    assert t_stick is not None and len(halves) >= 2  # the cases reverse at least once before they stick
    t = np.linspace(0.0, t_stick + 1.0, 6001)
    result = damper.bilinear_response(t, m, c_rebound, c_compression, K, 0.1, 0.0, friction=friction)
    x, v, switches = result  # still unpacks as before
    starts = np.array([h[0] for h in halves])
    np.testing.assert_allclose(switches, starts[1:], rtol=1e-9)
    np.testing.assert_allclose(result.turning_points, [h[1] for h in halves[1:]], rtol=1e-8, atol=1e-12)
    assert result.stuck_time == pytest.approx(t_stick, rel=1e-9)
    assert result.stuck_at == pytest.approx(x_stick, rel=1e-8, abs=1e-12)
    assert abs(K * result.stuck_at) <= max(friction)  # held by friction, away from equilibrium
    # each half cycle is the linear free response about its offset equilibrium
    ends = np.append(starts[1:], t_stick)
    for (t0, x0, c, e), t1 in zip(halves, ends, strict=True):
        inside = (t > t0) & (t < t1)
        exact = e + model.free_response(t[inside] - t0, m, c, K, x0 - e, 0.0)
        np.testing.assert_allclose(x[inside], exact, atol=1e-9 * 0.1)
    after = t > t_stick * (1 + 1e-9)
    assert np.all(x[after] == result.stuck_at) and np.all(v[after] == 0.0)


def test_pure_coulomb_friction_loses_two_f_over_k_per_half_cycle():
    """Without viscous damping the amplitude falls by exactly 2F/k each half cycle of length pi/w_n."""
    m, f = 50.0, 30.0
    result = damper.bilinear_response([0.0, 10.0], m, 0.0, 0.0, K, 0.1, 0.0, friction=(f, f))
    n = len(result.switches)
    amplitudes = 0.1 - 2 * f / K * np.arange(1, n + 1)
    np.testing.assert_allclose(np.abs(result.turning_points), amplitudes, rtol=1e-9)
    np.testing.assert_allclose(result.switches, np.pi / np.sqrt(K / m) * np.arange(1, n + 1), rtol=1e-9)
    assert abs(result.stuck_at) == pytest.approx(0.1 - 2 * f / K * (n + 1), rel=1e-8)
    assert abs(result.stuck_at) <= f / K < abs(result.turning_points[-1])


def test_a_mass_inside_the_friction_band_never_moves():
    x, v, switches = result = damper.bilinear_response(
        [0.0, 1.0, 2.0], 50.0, C, C_COMP, K, 0.004, 0.0, friction=(0.0, 15.0)
    )
    assert result.stuck_time == 0.0 and result.stuck_at == 0.004
    assert np.all(x == 0.004) and np.all(v == 0.0) and switches.size == 0
    # the same position below equilibrium starts a rebound, which has no friction here: it moves
    assert damper.bilinear_response([0.0, 1.0], 50.0, C, C_COMP, K, -0.004, 0.0, friction=(0.0, 15.0)).stuck_time != 0.0


def test_without_friction_nothing_sticks():
    result = damper.bilinear_response(np.linspace(0, 3, 31), 50.0, C, C_COMP, K, 0.1, 0.0)
    assert result.stuck_time is None and result.stuck_at is None


def test_a_grid_that_starts_after_zero():
    """The motion starts at t = 0 from x0; the times asked for begin later."""
    m = 200.0
    halves, _, _ = coulomb_half_cycles(m, C, C_COMP, K, 0.1, (0.0, 0.0), n=6)
    t = np.linspace(0.7, 2.5, 37)
    x, _, switches = damper.bilinear_response(t, m, C, C_COMP, K, 0.1, 0.0)
    assert len(switches) == 2 and switches[0] > t[0]  # the first half cycle began before the grid
    np.testing.assert_allclose(switches, [h[0] for h in halves[1:3]], rtol=1e-9)
    starts = [h[0] for h in halves] + [np.inf]
    for (t0, x0, c, _), t1 in zip(halves, starts[1:], strict=False):
        inside = (t >= t0) & (t < t1)
        np.testing.assert_allclose(x[inside], model.free_response(t[inside] - t0, m, c, K, x0, 0.0), atol=1e-10)
    # equal coefficients: the linear closed form at the later times, not a restart from x0
    x, v, _ = damper.bilinear_response(t, m, C, C, K, 0.1, 0.2)
    np.testing.assert_allclose(x, model.free_response(t, m, C, K, 0.1, 0.2), atol=1e-10)
    np.testing.assert_allclose(v, model.free_velocity(t, m, C, K, 0.1, 0.2), atol=1e-9)


@pytest.mark.parametrize(("c_rebound", "c_compression"), [(0.0, C_COMP), (C, 0.0), (0.0, 0.0)])
def test_zero_damping_on_a_stroke(c_rebound, c_compression):
    """An undamped stroke is half a cycle of the undamped oscillator: it ends at minus its start."""
    m = 640.0
    halves, _, _ = coulomb_half_cycles(m, c_rebound, c_compression, K, 0.1, (0.0, 0.0), n=8)
    t = np.linspace(0.0, halves[-1][0] * 0.999, 4001)
    result = damper.bilinear_response(t, m, c_rebound, c_compression, K, 0.1, 0.0)
    np.testing.assert_allclose(result.switches, [h[0] for h in halves[1:-1]], rtol=1e-9)
    np.testing.assert_allclose(result.turning_points, [h[1] for h in halves[1:-1]], rtol=1e-8)
    starts = [h[0] for h in halves]
    for (t0, x0, c, _), t1 in zip(halves[:-1], starts[1:], strict=True):
        inside = (t > t0) & (t < t1)
        np.testing.assert_allclose(result.x[inside], model.free_response(t[inside] - t0, m, c, K, x0, 0.0), atol=1e-10)
    if c_rebound == c_compression == 0:  # energy is conserved
        np.testing.assert_allclose(0.5 * m * result.v**2 + 0.5 * K * result.x**2, 0.5 * K * 0.01, rtol=1e-9)


def test_count_reversals_counts_swings_above_the_threshold():
    m = 640.0
    halves, t_stick, _ = coulomb_half_cycles(m, C, C_COMP, K, 0.1, (15.6, 14.7))
    result = damper.bilinear_response([0.0, t_stick + 1.0], m, C, C_COMP, K, 0.1, 0.0, friction=(15.6, 14.7))
    positions = np.array([h[1] for h in halves])  # the start, then every reversal
    swings = np.abs(np.diff(positions))
    np.testing.assert_allclose(result.swings, swings, rtol=1e-8)
    for threshold in [0.0, 1e-4, 0.5 * swings[-1], 0.5 * (swings[-1] + swings[-2]), 0.05, 1.0]:
        assert damper.count_reversals(result, threshold) == np.count_nonzero(swings > threshold)
    # the swing, not the excursion: the last reversal is closer to equilibrium than its swing is long
    between = 0.5 * (abs(positions[-1]) + swings[-1])
    assert abs(positions[-1]) < between < swings[-1]
    assert damper.count_reversals(result, between) == len(swings)
    # a swing equal to the threshold is not above it
    assert damper.count_reversals(result, float(result.swings[0])) == np.count_nonzero(result.swings > result.swings[0])
    # the final stop is not a reversal
    assert damper.count_reversals(result, 0.0) == len(result.switches) == len(halves) - 1


def test_count_reversals_ignores_rounding_level_swings():
    """Without friction a light damper reverses forever; swings below the threshold are not counted."""
    m = 640.0
    t = np.linspace(0.0, 60.0, 601)
    result = damper.bilinear_response(t, m, C, C_COMP, K, 0.1, 0.0)
    halves, _, _ = coulomb_half_cycles(m, C, C_COMP, K, 0.1, (0.0, 0.0), n=60)
    swings = np.abs(np.diff([h[1] for h in halves]))
    assert len(result.switches) > 30
    assert damper.count_reversals(result, 1e-4) == np.count_nonzero(swings > 1e-4) < 20


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (dict(m=[50.0, 60.0]), r"mass must be a single number in kg, got m of shape \(2,\)"),
        (dict(k=0.0), r"stiffness must be positive and finite, got k=0\.0 N/m"),
        (
            dict(c_rebound=np.nan),
            r"rebound damping coefficient must be non-negative and finite, got c_rebound=nan N s/m",
        ),
        (dict(c_compression=-2.0), r"got c_compression=-2\.0 N s/m"),
        (
            dict(x0=np.inf),
            r"initial displacement must be finite, got x0=inf m",
        ),
        (dict(v0="fast"), r"initial velocity must be a real number"),
        (dict(t=[-1.0, 1.0]), r"time must be non-negative and finite, got t=-1\.0 s \(at index 0\)"),
        (dict(t=[0.0, 2.0, 1.0]), r"time must be increasing, got t\[2\]=1\.0 s after t\[1\]=2\.0 s"),
        (dict(t=[0.0, 1.0, 1.0]), r"got t\[2\]=1\.0 s after t\[1\]=1\.0 s"),
        (dict(t=[[0.0, 1.0]]), r"time must be a 1-D array of increasing values, got t of shape \(1, 2\)"),
        (dict(friction=(-1.0, 0.0)), r"rebound friction must be non-negative and finite, got F_rebound=-1\.0 N"),
        (
            dict(friction=(0.0, np.nan)),
            r"compression friction must be non-negative and finite, got F_compression=nan N",
        ),
        (dict(friction=5.0), r"friction must be a pair \(F_rebound, F_compression\) of forces in N, got friction=5\.0"),
        (dict(friction=(1.0, 2.0, 3.0)), r"friction must be a pair"),
        (dict(friction=([1.0, 2.0], 3.0)), r"rebound friction must be a single number"),
        (dict(rtol=0.0), r"relative tolerance must be positive and finite, got rtol=0\.0"),
        (dict(atol=-1.0), r"absolute tolerance must be positive and finite, got atol=-1\.0"),
    ],
)
def test_bilinear_response_rejects(kwargs, message):
    args = dict(t=[0.0, 1.0], m=50.0, c_rebound=C, c_compression=C_COMP, k=K) | kwargs
    with pytest.raises(ValueError, match=message):
        damper.bilinear_response(**args)


def test_count_reversals_rejects():
    result = damper.bilinear_response([0.0, 1.0], 50.0, C, C_COMP, K)
    with pytest.raises(ValueError, match=r"reversal threshold must be non-negative and finite, got threshold=-1e-05 m"):
        damper.count_reversals(result, -1e-5)
    with pytest.raises(ValueError, match=r"reversal threshold must be a single number in m"):
        damper.count_reversals(result, [1e-4, 1e-3])
    with pytest.raises(TypeError, match="response must be the result of bilinear_response, got tuple"):
        damper.count_reversals(tuple(result), 1e-4)


@pytest.mark.timeout(60)
def test_a_creep_onto_the_friction_band_ends_instead_of_restarting_forever():
    """30 kg: the overdamped rebound creeps to x = -F_r/k, where the spring just equals the friction.

    There the velocity reaches zero with the spring exceeding the friction by rounding only, and
    each new stroke found its velocity zero at its own start, for ever (a build hung on
    SUSPENSION_MASSES=30). The mass now stays there; the closed form says it creeps to that point.
    """
    k, c, c_comp, f_r, f_c = 3065.7971432448894, 697.7716924360905, 336.20117806248385, 15.630619096092516, 14.7
    t = np.linspace(0.0, 9.0, 1801)
    result = damper.bilinear_response(t, 30.0, c, c_comp, k, 0.1, 0.0, friction=(f_r, f_c))
    closed = damper.half_cycles(30.0, c, c_comp, k, 0.1, 0.0, friction=(f_r, f_c))
    assert closed.outcome == "creeps" and closed.x_end[-1] == pytest.approx(-f_r / k, rel=1e-9)
    assert result.stuck_at == pytest.approx(-f_r / k, rel=1e-6) and result.stuck_time < 9.0
    assert np.all(result.x[t >= result.stuck_time] == result.stuck_at) and np.all(result.v[t >= result.stuck_time] == 0)


def _creep(t, m, c, k, x0, equilibrium):
    """The overdamped creep from rest at x0 towards ``equilibrium``, in closed form (the two real roots)."""
    sigma, mu = c / (2 * m), math.sqrt((c / (2 * m)) ** 2 - k / m)
    slow, fast = -sigma + mu, -sigma - mu
    y0 = x0 - equilibrium
    return equilibrium + y0 * (fast * np.exp(slow * t) - slow * np.exp(fast * t)) / (fast - slow)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("friction", [(0.0, 0.0), (2.2e6, 4.3e6)])
def test_a_stroke_overdamped_far_beyond_critical_is_integrated_in_seconds(friction):
    """zeta = 222 (50 kg on 1e9 N/m and 1e8 N s/m, a corner of the fits' limits): DOP853 took minutes for the stiff
    creep, and Radau with finite differences of the Jacobian did not converge against a friction of 4.3 MN. Fails
    (by the timeout) if STIFF_ZETA's switch to Radau, or its exact Jacobian, is lost; and if the creep is wrong."""
    m, k, c = 50.0, 9.9e8, 9.9e7
    assert c / (2 * math.sqrt(m * k)) > damper.STIFF_ZETA
    t = np.linspace(0.0, 4.0, 801)
    result = damper.bilinear_response(t, m, c, c, k, 0.1, 0.0, friction=friction)
    equilibrium = friction[1] / k  # compression (the spring pushes down from x0 > 0): about +F_c/k
    np.testing.assert_allclose(result.x, _creep(t, m, c, k, 0.1, equilibrium), rtol=0, atol=1e-9 * 0.1)
    assert damper.half_cycles(m, c, c, k, 0.1, 0.0, friction=friction).outcome == "creeps"


def test_a_stroke_just_below_the_stiff_ratio_is_integrated_by_dop853_as_before(monkeypatch):
    """The default book never reaches STIFF_ZETA (its strokes have zeta <= 1.2): their integration is unchanged."""
    methods = []
    real = damper.solve_ivp

    def spy(*args, **kwargs):
        methods.append(kwargs["method"])
        return real(*args, **kwargs)

    monkeypatch.setattr(damper, "solve_ivp", spy)
    m, k = 50.0, K
    c = 2 * damper.STIFF_ZETA * math.sqrt(m * k)
    damper.bilinear_response(np.linspace(0.0, 1.0, 11), m, c, c, k)
    damper.bilinear_response(np.linspace(0.0, 1.0, 11), m, C, C_COMP, k)
    damper.bilinear_response(np.linspace(0.0, 1.0, 11), m, c * (1 + 1e-12), c * (1 + 1e-12), k)
    assert set(methods[:-1]) == {"DOP853"} and methods[-1] == "Radau"
