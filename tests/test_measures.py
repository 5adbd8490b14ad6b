"""suspension.measures and model.decay_envelope at light damping (zeta down to 1e-3), against
references computed here with mpmath from the closed form of a release from rest."""

import mpmath
import numpy as np
import pytest

from suspension import measures, model

from .reference import response

K = 3065.0
M = 50.0
ZETAS = [1e-3, 3e-3, 1e-2, 0.05, 0.25, 0.6, 0.95]


def _c(zeta, m=M, k=K):
    return float(zeta * 2 * np.sqrt(m * k))


def _bisect(g, lo, hi):
    """The root of g between lo, where g > 0, and hi, where g <= 0: 200 halvings at the working precision."""
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if g(mid) > 0 else (lo, mid)
    return lo


def _settling_reference(m, c, k, x0, band, v0=0.0):
    """Last time |x| = band |x0|, from the exact extremes of x = R e^{-at} cos(wt - phi).

    With R cos(phi) = x0 and R sin(phi) = (v0 + a x0) / w, x' = 0 where tan(wt - phi) = -a/w: at
    t_n = (phi - atan(a/w) + n pi) / w, where |x| = R e^{-a t_n} cos(atan(a/w)), each e^{-a pi/w}
    times the one before. The last extreme outside the band is the last n with R e^{-a t_n}
    cos(atan(a/w)) > band |x0|; from it |x| falls monotonically to the next zero, at
    t_n + (pi/2 + atan(a/w)) / w: the root lies there, and bisection at 40 digits finds it. (Before
    the first extreme, |x| may fall from |x0| through the band: then that is the root.)
    """
    with mpmath.workdps(40):
        m, c, k, x0, v0, band = (mpmath.mpf(v) for v in (m, c, k, x0, v0, band))
        a = c / (2 * m)
        w = mpmath.sqrt(k / m - a * a)
        r, phi = mpmath.hypot(x0, (v0 + a * x0) / w), mpmath.atan2((v0 + a * x0) / w, x0)
        level, tilt = band * abs(x0), mpmath.atan(a / w)

        def extreme(n):
            return (phi - tilt + n * mpmath.pi) / w

        n = int(mpmath.ceil(-(phi - tilt) / mpmath.pi))  # the first extreme at t >= 0
        if r * mpmath.exp(-a * extreme(n)) * mpmath.cos(tilt) <= level:
            lo, hi = mpmath.mpf(0), extreme(n)
        else:
            while r * mpmath.exp(-a * extreme(n + 1)) * mpmath.cos(tilt) > level:
                n += 1
            lo, hi = extreme(n), extreme(n) + (mpmath.pi / 2 + tilt) / w

        def g(t):
            return abs(r * mpmath.exp(-a * t) * mpmath.cos(w * t - phi)) - level

        return float(_bisect(g, lo, hi))


@pytest.mark.parametrize("zeta", ZETAS)
@pytest.mark.parametrize("band", [0.02, 0.05])
def test_settling_time_at_light_damping(zeta, band):
    c = _c(zeta)
    got = measures.settling_time(M, c, K, 0.1, 0.0, band=band)
    assert got == pytest.approx(_settling_reference(M, c, K, 0.1, band), rel=1e-10)


@pytest.mark.parametrize("zeta", [1e-3, 1e-2, 0.25, 0.9])
@pytest.mark.parametrize("v0", [-3.0, -0.5, 0.5])
def test_settling_time_of_an_underdamped_push(zeta, v0):
    """Pushed at the start, light to heavy damping: the extremes shift, the first possibly inside the band."""
    c = _c(zeta)
    got = measures.settling_time(M, c, K, 0.1, v0)
    assert got == pytest.approx(_settling_reference(M, c, K, 0.1, 0.02, v0), rel=1e-10)


def test_the_defaults_are_the_paper_s_start_and_a_two_percent_band():
    c = _c(0.25)
    assert measures.settling_time(M, c, K) == measures.settling_time(M, c, K, band=0.02)
    assert measures.settling_time(M, c, K) != measures.settling_time(M, c, K, band=0.022)
    # x0 = 0.1 m: released from rest the settling time does not depend on x0, pushed it does
    assert measures.settling_time(M, c, K, v0=-1.0) == measures.settling_time(M, c, K, 0.1, -1.0)
    assert measures.settling_time(M, c, K, v0=-1.0) != measures.settling_time(M, c, K, 0.11, -1.0)


@pytest.mark.parametrize(("x0", "v0"), [(1.0, 0.0), (1.0, -3.0), (-1.0, 0.5), (1.0, -1.0)])
@pytest.mark.parametrize("band", [0.02, 0.3])
def test_settling_time_at_exactly_critical_damping(x0, v0, band):
    """m = k = 1, c = 2: x = e^{-t} (x0 + (v0 + x0) t), solved here at 40 digits past its extreme."""
    with mpmath.workdps(40):

        def excess(t):
            return abs(mpmath.exp(-t) * (x0 + (v0 + x0) * t)) - band * abs(x0)

        # x' = e^{-t} (v0 - (v0 + x0) t); v0 = -x0: x = x0 e^{-t}, no extreme after t = 0
        extreme = max(mpmath.mpf(0), mpmath.mpf(v0) / (v0 + x0)) if v0 + x0 else mpmath.mpf(0)
        lo, hi = (extreme, mpmath.mpf(60)) if excess(extreme) > 0 else (mpmath.mpf(0), extreme)
        expected = float(_bisect(excess, lo, hi))  # |x| falls monotonically from lo to hi
    assert measures.settling_time(1.0, 2.0, 1.0, x0, v0, band) == pytest.approx(expected, rel=1e-12)


def _overdamped_settling_reference(m, c, k, x0, v0, band):
    """Last time |x| = band |x0| for x = A e^{l1 t} + B e^{l2 t}, at 40 digits.

    x' = A l1 e^{l1 t} + B l2 e^{l2 t} vanishes at most once, at t_e = ln(-B l2 / (A l1)) / (l1 - l2);
    x has no zero after it. After t_e (or after 0 without one) |x| falls monotonically to 0, unless
    |x(t_e)| is inside the band: then |x| left it before t_e. The root is bisected there.
    """
    with mpmath.workdps(40):
        m, c, k, x0, v0, band = (mpmath.mpf(v) for v in (m, c, k, x0, v0, band))
        a, r = c / (2 * m), mpmath.sqrt((c / (2 * m)) ** 2 - k / m)
        l1, l2 = -a + r, -a - r
        big_a = (v0 - l2 * x0) / (l1 - l2)
        big_b = x0 - big_a

        def g(t):
            return abs(big_a * mpmath.exp(l1 * t) + big_b * mpmath.exp(l2 * t)) - band * abs(x0)

        ratio = -big_b * l2 / (big_a * l1) if big_a != 0 else mpmath.mpf(-1)
        extreme = mpmath.log(ratio) / (l1 - l2) if ratio > 0 else mpmath.mpf(0)
        if extreme > 0 and g(extreme) <= 0:
            lo, hi = mpmath.mpf(0), extreme
        else:
            lo, hi = max(extreme, mpmath.mpf(0)), mpmath.mpf(1)
            while g(hi) > 0:
                hi *= 2
        return float(_bisect(g, lo, hi))


@pytest.mark.parametrize("band", [0.02, 0.18, 0.52, 0.88])
@pytest.mark.parametrize("v0", [-13.0, -7.5, -4.4, -1.5, -1.0, 0.0, 1.0, 3.0])
@pytest.mark.parametrize("m", [7.0, 16.0, 34.0, 39.9])
def test_settling_time_of_an_overdamped_push(m, v0, band):
    """Through zero to an extreme outside the band or inside it, to none, or away from zero first."""
    got = measures.settling_time(m, 700.0, K, 0.1, v0, band)
    assert got == pytest.approx(_overdamped_settling_reference(m, 700.0, K, 0.1, v0, band), rel=1e-10)


def test_settling_time_is_not_the_envelope_estimate():
    """At zeta = 1e-3 the last crossing lies up to half a period before ln(1/band)/(zeta w_n)."""
    c = _c(1e-3)
    wn = np.sqrt(K / M)
    estimate = np.log(50.0) / (1e-3 * wn)
    got = measures.settling_time(M, c, K)
    assert estimate - np.pi / wn <= got <= estimate


def test_settling_time_with_an_initial_velocity_that_first_grows_the_motion():
    """Starting at the band with a large v0: the excursion comes later, and is found."""
    c = _c(0.02)
    got = measures.settling_time(M, c, K, x0=1e-3, v0=5.0, band=0.5)
    level = 0.5e-3
    assert abs(response(np.array([got]), M, c, K, 1e-3, 5.0)[0]) == pytest.approx(level, rel=1e-9)
    later = np.linspace(got * (1 + 1e-12), got + 200.0, 200001)
    assert np.all(np.abs(response(later[::50], M, c, K, 1e-3, 5.0)) < level)
    earlier = np.linspace(0, got, 2001)
    assert np.max(np.abs(response(earlier, M, c, K, 1e-3, 5.0))) > 100 * level


@pytest.mark.parametrize("zeta", ZETAS)
def test_period_decrement_and_overshoot_at_light_damping(zeta):
    """From the 60-digit response: maxima one period apart, the first minimum half a period in."""
    c = _c(zeta)
    with mpmath.workdps(40):
        td = float(2 * mpmath.pi / mpmath.sqrt(mpmath.mpf(K) / M - (mpmath.mpf(c) / (2 * M)) ** 2))
    assert measures.damped_period(M, c, K) == pytest.approx(td, rel=1e-13)
    x = response(np.array([0.0, td / 2, td]), M, c, K, 0.1, 0.0)
    assert measures.log_decrement(M, c, K) == pytest.approx(np.log(x[0] / x[2]), rel=1e-9)
    assert measures.overshoot(M, c, K) == pytest.approx(-x[1] / 0.1, rel=1e-12)


@pytest.mark.parametrize("zeta", ZETAS)
@pytest.mark.parametrize("v0", [0.0, 0.7, -2.0])
def test_decay_envelope_bounds_and_touches_the_response(zeta, v0):
    """R e^{-at} >= |x| at every time, and |x| reaches it once per half period.

    |x| / (R e^{-at}) is |cos(w_d t - phi)|: 500 samples a half period put one within pi/1000 of
    its peak, where it is at least cos(pi/1000) = 1 - 4.9e-6.
    """
    c = _c(zeta)
    wd = float(model.damped_frequency(M, c, K))
    half = np.pi / wd
    t = np.linspace(0, 6 * half, 3001)
    x = response(t, M, c, K, 0.1, v0)
    env = model.decay_envelope(t, M, c, K, 0.1, v0)
    assert np.all(np.abs(x) <= env * (1 + 1e-12))
    ratio = np.abs(x) / env
    for i in range(6):
        inside = (t >= i * half) & (t < (i + 1) * half)
        assert np.max(ratio[inside]) == pytest.approx(1.0, abs=1e-5)
    # the amplitude at t = 0, an independent closed form: sqrt(x0^2 + ((v0 + a x0) / w_d)^2)
    a = c / (2 * M)
    assert env[0] == pytest.approx(np.hypot(0.1, (v0 + a * 0.1) / wd), rel=1e-14)


def test_decay_envelope_names_the_element_that_is_not_underdamped():
    """With masses [50, 30] kg only the second is overdamped: its zeta is the one named."""
    zeta = float(700.0 / (2 * np.sqrt(30.0 * K)))
    with pytest.raises(ValueError, match=rf"underdamped motion only, got zeta={zeta!r}$"):
        model.decay_envelope(0.0, np.array([50.0, 30.0]), 700.0, K)
    with pytest.raises(ValueError, match=r"underdamped motion only, got zeta=1\.0"):
        model.decay_envelope(0.0, 49.0, 140.0, 100.0)  # exactly critical: c^2 = 4mk
    np.testing.assert_array_equal(model.decay_envelope([0.0, 1.0], 50.0, 0.0, K, 0.1, 0.0), [0.1, 0.1])


def test_measures_of_an_undamped_and_an_overdamped_system():
    assert measures.overshoot(M, 0.0, K) == 1.0
    assert measures.log_decrement(M, 0.0, K) == 0.0
    assert measures.damped_period(M, 0.0, K) == pytest.approx(2 * np.pi * np.sqrt(M / K), rel=1e-15)
    with pytest.raises(ValueError, match=r"damped period is defined for underdamped motion only, got zeta=1\.0"):
        measures.damped_period(49.0, 140.0, 100.0)
    assert measures.overshoot(49.0, 140.0, 100.0) == 0.0  # critical: no overshoot


def test_settling_time_band_limits():
    for band in (0.0, 1.0, -0.1):
        with pytest.raises(ValueError, match=rf"band must be in \(0, 1\).*got band={band!r}"):
            measures.settling_time(M, 700.0, K, band=band)
    # a negative x0: the band is a fraction of |x0|, and the response is the mirror image
    assert measures.settling_time(M, 700.0, K, x0=-0.1) == measures.settling_time(M, 700.0, K, x0=0.1)


def test_settling_time_refuses_an_undamped_system():
    """Without damping |x| returns to |x0| every period: no settling time, and an error that says so
    (the scan for a horizon used to run to infinity and report t=nan)."""
    with pytest.raises(ValueError, match=r"without damping the motion never settles: c must be positive, got c=0\.0"):
        measures.settling_time(M, 0.0, K)


@pytest.mark.parametrize(
    ("mass", "verdict"),
    [
        (30.0, "within the tested deflection"),  # 96.0 mm
        (30.6, "within the tested deflection"),  # 97.9 mm: below the edge
        (31.0, "an extrapolation beyond the tested deflection"),  # 99.2 mm
        (43.5, "an extrapolation beyond the tested deflection"),  # 139 mm
        (109.0, "an extrapolation beyond the tested deflection"),  # 348.7 mm
        (110.0, "longer than a whole shock: impossible"),  # 352 mm
        (640.0, "longer than a whole shock: impossible"),  # 2.05 m
    ],
)
def test_feasibility_against_the_sag_written_out(mass, verdict):
    from suspension.measures import feasibility

    k, tested, length = 3065.0, 0.098, 0.35
    sag = mass * 9.80665 / k  # standard gravity, by hand
    assert (sag <= tested, sag <= length) == {
        "within the tested deflection": (True, True),
        "an extrapolation beyond the tested deflection": (False, True),
        "longer than a whole shock: impossible": (False, False),
    }[verdict]
    assert feasibility(mass, k, tested, length) == verdict


def test_feasibility_at_the_edges_and_with_bad_arguments():
    from suspension.measures import feasibility

    k = 9.80665  # a sag of one metre per kilogram
    assert feasibility(0.5, k, 0.5, 1.0) == "within the tested deflection"
    assert feasibility(1.0, k, 0.5, 1.0) == "an extrapolation beyond the tested deflection"
    assert feasibility(1.0 + 1e-12, k, 0.5, 1.0).endswith("impossible")
    with pytest.raises(ValueError, match="shorter than the tested deflection"):
        feasibility(1.0, k, 0.5, 0.4)
    with pytest.raises(ValueError, match="shock_length"):
        feasibility(1.0, k, 0.5, -1.0)
