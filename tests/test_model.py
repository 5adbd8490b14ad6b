"""Tests of suspension.model against independent references and physical properties."""

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.integrate import solve_ivp

from suspension import model

from .cases import C, K, hard_cases
from .reference import local_scale, pointwise_error, relative_error, response

#: Pointwise tolerance of each class of cases (tests/cases.py): the largest error at any time,
#: against the local scale of the solution (tests/reference.py: local_scale), measured over all
#: cases of the class and both x and x', times 1.5, rounded up to one significant digit.
#: Measured maxima (numpy 2.4.6, x86-64): paper 1.73e-12 (at the critical mass in double
#: precision), near-critical 2.64e-12, critical 1.64e-14, light 6.66e-11 (zeta = 1e-4: the phase
#: w_d t reaches 4e5 rad and carries its rounding), sweep 1.85e-12 (zeta = 1), scales 4.54e-13,
#: states 8.79e-13, undamped 6.11e-14.
TOL = {
    "paper": 3e-12,
    "near-critical": 4e-12,
    "critical": 3e-14,
    "light": 1e-10,
    "sweep": 3e-12,
    "scales": 7e-13,
    "states": 2e-12,
    "undamped": 1e-13,
}
CASES = hard_cases()


@pytest.fixture(autouse=True)
def _strict_floating_point():
    """Any overflow, invalid operation or division by zero is an error."""
    with np.errstate(over="raise", invalid="raise", divide="raise"):
        yield


# --- accuracy against the 60-digit mpmath reference ---------------------------------------------


@pytest.mark.parametrize("velocity", [False, True], ids=["x", "v"])
@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_matches_high_precision_reference(case, velocity):
    """At every time, to the tolerance of the case's class, against the local scale: tails count."""
    _, kind, m, c, k, x0, v0, t = case
    f = model.free_velocity if velocity else model.free_response
    got = f(t, m, c, k, x0, v0)
    assert np.all(np.isfinite(got))
    ref = response(t, m, c, k, x0, v0, velocity=velocity)
    scale = local_scale(t, m, c, k, x0, v0, velocity=velocity)
    assert pointwise_error(got, ref, scale) <= TOL[kind]


def test_local_scale_bounds_the_reference():
    """The scale is a bound of the solution (so an error against it is never flattered) and is
    tight: at the extremes of a light oscillation (zeta = 0.01) it exceeds |x| by a/w_d = 1 % at most."""
    for _, _, m, c, k, x0, v0, t in CASES[::7]:
        for velocity in (False, True):
            ref = response(t, m, c, k, x0, v0, velocity=velocity)
            assert np.all(np.abs(ref) <= local_scale(t, m, c, k, x0, v0, velocity=velocity) * (1 + 1e-12))
    m, c, k = 40.0, 0.01 * 2 * np.sqrt(40.0 * K), K
    t = np.pi / np.sqrt(K / m - (c / (2 * m)) ** 2) * np.arange(0, 20)  # the extremes, released from rest
    ratio = local_scale(t, m, c, k, 0.1, 0.0) / np.abs(response(t, m, c, k, 0.1, 0.0))
    assert np.all((ratio >= 1 - 1e-12) & (ratio <= 1.0101))


def test_pointwise_error_sees_a_wrong_tail():
    """The error measure of these tests fails a response zeroed after 34 time constants, which the
    maximum-normalised error of the earlier tests let pass."""
    _, _, m, c, k, x0, v0, t = next(case for case in CASES if case[0] == "paper m=640 kg")
    ref = response(t, m, c, k, x0, v0)
    wrong = np.where(t > 34 / (c / (2 * m)), 0.0, model.free_response(t, m, c, k, x0, v0))
    assert relative_error(wrong, ref) <= 1e-12
    assert pointwise_error(wrong, ref, local_scale(t, m, c, k, x0, v0)) > 0.5


@pytest.mark.parametrize("side", [0.25, 0.99, 1.01, 4.0])
@pytest.mark.parametrize("delta", [1e-7, -1e-7, 1e-4, -1e-4])
def test_near_critical_seam_of_the_evaluation(side, delta):
    """Where |D| t_max^2 crosses the switch to the critical formula, both sides are exact."""
    m = 40.0
    c = 2 * np.sqrt(m * K) * (1 + delta)
    a, wn2 = c / (2 * m), K / m
    tmax = np.sqrt(side * model._SEAM / abs(a * a - wn2))
    t = np.linspace(0, tmax, 50)
    for velocity, f in ((False, model.free_response), (True, model.free_velocity)):
        ref = response(t, m, c, K, 0.1, -1.0, velocity=velocity)
        scale = local_scale(t, m, c, K, 0.1, -1.0, velocity=velocity)
        assert pointwise_error(f(t, m, c, K, 0.1, -1.0), ref, scale) <= TOL["near-critical"]


def test_times_in_any_order_give_the_same_motion():
    """free_response does not assume sorted times: reversed times give the reversed response."""
    t = np.linspace(0.0, 3.0, 31)
    for m in (30.0, 40.0, 50.0, 640.0):
        forward = model.free_response(t, m, C, K)
        np.testing.assert_array_equal(model.free_response(t[::-1], m, C, K), forward[::-1])
        ref = response(t[::-1], m, C, K, 0.1, 0.0)
        assert (
            pointwise_error(model.free_response(t[::-1], m, C, K), ref, local_scale(t[::-1], m, C, K, 0.1, 0.0))
            <= 1e-13
        )


def test_the_near_critical_switch_does_not_depend_on_the_unit_of_time():
    """A slow system, m = 1 kg and k = 1e-12 N/m, just off critical: |D| t_max^2 = 5.6e-10 is far above the
    seam, so the exact form applies over 1e7 s; a switch on |D| t_max (5.6e-17, a time in the wrong power)
    would take the critical formula, 1e-10 off. Reference: 60 digits (tests/reference.py)."""
    m, k = 1.0, 1e-12
    c = 2 * m * np.sqrt(k / m + 5.55e-24)
    t = np.linspace(0.0, 1e7, 101)
    for velocity, f in ((False, model.free_response), (True, model.free_velocity)):
        ref = response(t, m, c, k, 0.1, 0.0, velocity=velocity)
        scale = local_scale(t, m, c, k, 0.1, 0.0, velocity=velocity)
        assert pointwise_error(f(t, m, c, k), ref, scale) <= TOL["near-critical"]


def test_paper_masses_match_sympy_dsolve():
    """The exact solution from sympy's dsolve, with the paper's integer parameters."""
    t = sp.symbols("t", nonnegative=True)
    x = sp.Function("x")
    times = np.linspace(0, 6, 121)
    for m in (30, 40, 50, 640):
        ode = sp.Eq(m * x(t).diff(t, 2) + 700 * x(t).diff(t) + 3065 * x(t), 0)
        ics = {x(0): sp.Rational(1, 10), x(t).diff(t).subs(t, 0): 0}
        sol = sp.dsolve(ode, x(t), ics=ics).rhs
        exact = sp.lambdify(t, sol, "mpmath")
        dexact = sp.lambdify(t, sol.diff(t), "mpmath")
        with mpmath.workdps(50):  # the reference to 50 digits, not to mpmath's default 15
            ref = np.array([float(mpmath.re(exact(mpmath.mpf(ti)))) for ti in times])
            dref = np.array([float(mpmath.re(dexact(mpmath.mpf(ti)))) for ti in times])
        x_scale, v_scale = (local_scale(times, m, 700, 3065, 0.1, 0.0, velocity=v) for v in (False, True))
        assert pointwise_error(model.free_response(times, m, 700, 3065), ref, x_scale) <= TOL["paper"]
        assert pointwise_error(model.free_velocity(times, m, 700, 3065), dref, v_scale) <= TOL["paper"]


@pytest.mark.parametrize("m", [30.0, 40.0, 50.0, 640.0, 5.0])
def test_matches_tight_solve_ivp(m):
    """An independent numerical integration (DOP853, rtol 1e-13) agrees to 1e-9."""
    t = np.linspace(0, 8, 401)
    sol = solve_ivp(
        lambda _, y: [y[1], -(C * y[1] + K * y[0]) / m],
        (0, 8),
        [0.1, 0.0],
        method="DOP853",
        t_eval=t,
        rtol=1e-13,
        atol=1e-16,
    )
    assert sol.success
    assert relative_error(model.free_response(t, m, C, K), sol.y[0]) <= 1e-9
    assert relative_error(model.free_velocity(t, m, C, K), sol.y[1]) <= 1e-9


# --- properties ---------------------------------------------------------------------------------

zetas = st.one_of(
    st.floats(1e-3, 1e3),
    st.floats(-1e-6, 1e-6).map(lambda d: 1 + d),
    st.just(1.0),
)
masses = st.floats(1e-3, 1e4)
stiffnesses = st.floats(1e-1, 1e6)
states = st.floats(-10, 10)


def _params(zeta, m, k):
    return m, zeta * 2 * np.sqrt(m * k), k


@settings(max_examples=200, deadline=None)
@given(zetas, masses, stiffnesses, states, states)
def test_initial_conditions(zeta, m, k, x0, v0):
    m, c, k = _params(zeta, m, k)
    assert model.free_response(0.0, m, c, k, x0, v0) == pytest.approx(x0, abs=1e-15)
    assert model.free_velocity(0.0, m, c, k, x0, v0) == pytest.approx(v0, abs=1e-15)


@settings(max_examples=200, deadline=None)
@given(zetas, masses, stiffnesses, states, states, st.floats(0.0, 10.0), st.floats(0.0, 10.0))
def test_flow_property(zeta, m, k, x0, v0, t1, t2):
    """Restarting from the state at t1 and running t2 lands on the state at t1 + t2."""
    m, c, k = _params(zeta, m, k)
    wn = np.sqrt(k / m)
    t1, t2 = t1 / wn, t2 / wn  # times in units of 1/omega_n
    x1, v1 = model.free_response(t1, m, c, k, x0, v0), model.free_velocity(t1, m, c, k, x0, v0)
    scale_x = abs(x0) + abs(v0) / wn + 1e-300
    scale_v = abs(x0) * wn + abs(v0) + 1e-300
    direct = model.free_response(t1 + t2, m, c, k, x0, v0)
    restarted = model.free_response(t2, m, c, k, x1, v1)
    assert abs(direct - restarted) <= 1e-11 * scale_x
    direct_v = model.free_velocity(t1 + t2, m, c, k, x0, v0)
    restarted_v = model.free_velocity(t2, m, c, k, x1, v1)
    assert abs(direct_v - restarted_v) <= 1e-11 * scale_v


@settings(max_examples=100, deadline=None)
@given(zetas, masses, stiffnesses, states, states)
def test_ode_residual(zeta, m, k, x0, v0):
    """m x'' + c x' + k x = 0, with x'' from a central difference of the closed-form velocity."""
    m, c, k = _params(zeta, m, k)
    wn = np.sqrt(k / m)
    t = np.linspace(0.1, 10, 50) / wn
    h = 1e-5 / max(wn, c / m)
    acc = (model.free_velocity(t + h, m, c, k, x0, v0) - model.free_velocity(t - h, m, c, k, x0, v0)) / (2 * h)
    x, v = model.free_response(t, m, c, k, x0, v0), model.free_velocity(t, m, c, k, x0, v0)
    residual = m * acc + c * v + k * x
    scale = k * (abs(x0) + abs(v0) / wn) + c * (abs(v0) + abs(x0) * wn) + 1e-300
    assert np.max(np.abs(residual)) <= 1e-6 * scale


@settings(max_examples=150, deadline=None)
@given(st.one_of(st.just(0.0), zetas), masses, stiffnesses, states, states)
def test_energy_never_increases(zeta, m, k, x0, v0):
    m, c, k = _params(zeta, m, k)
    t = np.linspace(0, 30, 3001) / np.sqrt(k / m)
    x, v = model.free_response(t, m, c, k, x0, v0), model.free_velocity(t, m, c, k, x0, v0)
    energy = 0.5 * m * v**2 + 0.5 * k * x**2
    assert np.all(np.diff(energy) <= 1e-12 * energy[0] + 1e-300)


@pytest.mark.parametrize("velocity", [False, True])
@pytest.mark.parametrize("delta", [1e-3, 1e-6, 1e-9, 1e-12])
def test_continuity_across_the_critical_seam(delta, velocity):
    """Just under, at and just over critical damping the responses differ by O(delta)."""
    f = model.free_velocity if velocity else model.free_response
    m, k = 49.0, 100.0  # c = 140 is exactly critical
    t = np.linspace(0, 5, 501)
    at = f(t, m, 140.0, k)
    for zeta in (1 - delta, 1 + delta):
        other = f(t, m, 140.0 * zeta, k)
        assert np.max(np.abs(other - at)) <= 10 * delta * np.max(np.abs(at)) + 1e-15


# --- broadcasting -------------------------------------------------------------------------------


def test_broadcasting_parameters_against_times():
    masses = np.array([10.0, 30.0, 40.0, C * C / (4 * K), 50.0, 640.0])[:, None]
    t = np.linspace(0, 4, 7)
    x = model.free_response(t, masses, C, K)
    assert x.shape == (6, 7)
    for row, m in zip(x, masses[:, 0], strict=True):
        np.testing.assert_array_equal(row, model.free_response(t, m, C, K))


def test_general_broadcasting_mixes_regimes_elementwise():
    """Parameters varying along the same axis as time take the element-wise path."""
    t = np.linspace(0, 3, 6)
    masses = np.array([10.0, 30.0, 40.0, 50.0, 100.0, 640.0])
    x = model.free_response(t, masses, C, K, x0=np.array([[0.1], [0.2]]))
    assert x.shape == (2, 6)
    for i, x0 in enumerate((0.1, 0.2)):
        for j in range(6):
            assert x[i, j] == model.free_response(t[j], masses[j], C, K, x0=x0)


MIXED = np.array([10.0, 30.0, C * C / (4 * K), 50.0, 640.0])  # over, over, critical, under, under


@settings(max_examples=100)
@given(
    shapes=hnp.mutually_broadcastable_shapes(num_shapes=3, min_dims=0, max_dims=3, max_side=3),
    seed=st.integers(0, 2**32 - 1),
)
@example(shapes=hnp.BroadcastableShapes(((1, 1, 5), (3, 1), ()), (1, 3, 5)), seed=0)  # parameters: fewer axes
@example(shapes=hnp.BroadcastableShapes(((5,), (2, 3, 1), (3, 1)), (2, 3, 5)), seed=1)  # whole rows
@example(shapes=hnp.BroadcastableShapes(((2, 1, 4), (3, 1), ()), (2, 3, 4)), seed=2)  # time on a leading axis
@example(shapes=hnp.BroadcastableShapes(((3, 4), (3, 1), ()), (3, 4)), seed=3)  # time on the parameters' axis
@example(shapes=hnp.BroadcastableShapes(((2, 4), (2, 1), ()), (2, 4)), seed=4)
def test_every_broadcast_shape_gives_each_element_its_own_motion(shapes, seed):
    """Any shapes of t, m and x0 that broadcast: each element is the response of its own parameters.

    The reference evaluates one parameter set at all the times at once: the near-critical switch
    depends on the largest time, which must be the same.
    """
    rng = np.random.default_rng(seed)
    (t_shape, m_shape, x0_shape), shape = shapes.input_shapes, shapes.result_shape
    t = rng.uniform(0.0, 3.0, t_shape)
    m = np.array(rng.choice(MIXED, m_shape))
    m.flat[0], m.flat[-1] = MIXED[0], MIXED[-1]  # two regimes whenever m has two elements
    x0 = rng.choice([0.1, -0.05, 0.2], x0_shape)
    x = model.free_response(t, m, C, K, x0=x0)
    assert x.shape == shape
    times = np.broadcast_to(t, shape).ravel()
    for n, index in enumerate(np.ndindex(shape)):
        mi, xi = (np.broadcast_to(a, shape)[index] for a in (m, x0))
        assert x[index] == model.free_response(times, mi, C, K, x0=xi)[n], index


def test_empty_input():
    assert model.free_response(np.array([]), 40.0, C, K).shape == (0,)


# --- the scalar quantities ----------------------------------------------------------------------

m_, c_, k_, zeta_ = sp.symbols("m c k zeta", positive=True)


@pytest.mark.parametrize(
    ("m", "rtol"),
    # At the critical mass the root is double: a rounding of D by eps moves it by sqrt(eps).
    [(30, 1e-13), (40, 1e-13), (50, 1e-13), (640, 1e-13), (sp.Rational(490000, 12260), 2 * np.sqrt(2**-52))],
)
def test_scalar_quantities_match_sympy(m, rtol):
    lam = sp.symbols("lambda")
    roots = sp.solve(sp.Rational(float(m)) * lam**2 + 700 * lam + 3065, lam)
    roots = sorted((complex(sp.N(r, 30)) for r in roots), key=lambda z: (z.real, z.imag))
    l1, l2 = model.characteristic_roots(float(m), C, K)
    got = sorted((complex(l1), complex(l2)), key=lambda z: (z.real, z.imag))
    for g, r in zip(got, roots, strict=True):
        assert abs(g - r) <= rtol * abs(r)
    zeta = sp.N(700 / (2 * sp.sqrt(m * 3065)), 30)
    assert float(model.damping_ratio(float(m), C, K)) == pytest.approx(float(zeta), rel=1e-15)
    assert float(model.natural_frequency(float(m), K)) == pytest.approx(float(sp.sqrt(3065 / m)), rel=1e-15)
    assert float(model.critical_damping(float(m), K)) == pytest.approx(float(2 * sp.sqrt(m * 3065)), rel=1e-15)
    wd = sp.sqrt(sp.Max(4 * m * 3065 - 700**2, 0)) / (2 * m)
    assert float(model.damped_frequency(float(m), C, K)) == pytest.approx(float(wd), rel=1e-12, abs=1e-12)


def test_roots_stable_at_large_damping():
    """The slow root is -omega_n^2/(a + s): at zeta = 1e8 the textbook form would cancel to 0."""
    m, k = 1.0, 1.0
    c = 2e8
    l1, l2 = model.characteristic_roots(m, c, k)
    with_mp = sp.N(sp.Rational(-c, 2) + sp.sqrt(sp.Rational(c, 2) ** 2 - 1), 30)
    assert l1.real == pytest.approx(float(with_mp), rel=1e-15)
    assert l2.real == pytest.approx(-c, rel=1e-15)


def test_masses_from_the_damping_ratio():
    crit = sp.Rational(700**2, 4 * 3065)
    assert float(model.critical_mass(C, K)) == pytest.approx(float(crit), rel=1e-15)
    assert float(model.mass_for_damping_ratio(0.25, C, K)) == pytest.approx(float(crit * 16), rel=1e-15)
    assert float(model.damping_ratio(model.mass_for_damping_ratio(0.3, C, K), C, K)) == pytest.approx(0.3)


def test_regime():
    assert model.regime(30.0, C, K) == "overdamped"
    assert model.regime(40.0, C, K) == "underdamped"  # zeta = 0.99959, not critical
    assert model.regime(50.0, C, K) == "underdamped"
    assert model.regime(49.0, 140.0, 100.0) == "critical"
    assert model.regime(1.0, 0.0, 1.0) == "underdamped"
    np.testing.assert_array_equal(
        model.regime(np.array([30.0, 49.0, 50.0]), np.array([C, 140.0, C]), np.array([K, 100.0, K])),
        ["overdamped", "critical", "underdamped"],
    )


# --- invalid input ------------------------------------------------------------------------------

BAD = [
    (dict(m=-1.0), "mass must be positive and finite, got m=-1.0 kg"),
    (dict(m=0.0), "mass must be positive and finite, got m=0.0 kg"),
    (dict(m=np.nan), "mass must be positive and finite, got m=nan kg"),
    (dict(k=0.0), "stiffness must be positive and finite, got k=0.0 N/m"),
    (dict(k=-5.0), "stiffness must be positive and finite, got k=-5.0 N/m"),
    (dict(c=-700.0), "damping coefficient must be non-negative and finite, got c=-700.0 N s/m"),
    (dict(c=np.inf), "damping coefficient must be non-negative and finite, got c=inf N s/m"),
    (dict(x0=np.nan), "initial displacement must be finite, got x0=nan m"),
    (dict(v0=-np.inf), "initial velocity must be finite, got v0=-inf m/s"),
    (dict(t=[0.0, -1.0]), "time must be non-negative and finite, got t=-1.0 s (at index 1)"),
    (dict(t=[0.0, np.nan]), "time must be non-negative and finite, got t=nan s (at index 1)"),
    (dict(m=[40.0, -2.0]), "mass must be positive and finite, got m=-2.0 kg (at index 1)"),
    (dict(m="heavy"), "mass must be a real number or array of numbers, got 'heavy'"),
]


@pytest.mark.parametrize("f", [model.free_response, model.free_velocity])
@pytest.mark.parametrize(("bad", "message"), BAD, ids=[m for _, m in BAD])
def test_response_rejects_invalid_physics(f, bad, message):
    args = dict(t=[0.0, 1.0], m=40.0, c=C, k=K, x0=0.1, v0=0.0) | bad
    with pytest.raises(ValueError) as err:
        f(**args)
    assert str(err.value) == message


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: model.damping_ratio(0.0, C, K), "mass must be positive and finite, got m=0.0 kg"),
        (lambda: model.natural_frequency(40.0, -1.0), "stiffness must be positive and finite, got k=-1.0 N/m"),
        (lambda: model.critical_damping(np.inf, K), "mass must be positive and finite, got m=inf kg"),
        (lambda: model.damped_frequency(40.0, -1.0, K), "damping coefficient must be non-negative"),
        (lambda: model.characteristic_roots(40.0, C, np.nan), "stiffness must be positive and finite"),
        (lambda: model.regime(-40.0, C, K), "mass must be positive and finite, got m=-40.0 kg"),
        (lambda: model.critical_mass(0.0, K), "damping coefficient must be positive and finite, got c=0.0"),
        (lambda: model.mass_for_damping_ratio(0.0, C, K), "damping ratio must be positive and finite, got zeta=0.0"),
        (lambda: model.mass_for_damping_ratio(0.25, C, 0.0), "stiffness must be positive and finite, got k=0.0"),
    ],
)
def test_scalar_functions_reject_invalid_physics(call, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        call()


def test_undamped_is_valid():
    t = np.linspace(0, 10, 11)
    wn = np.sqrt(K / 40.0)
    np.testing.assert_allclose(model.free_response(t, 40.0, 0.0, K), 0.1 * np.cos(wn * t), rtol=0, atol=1e-15)
