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


def _settling_reference(m, c, k, x0, band):
    """Last time |x| = band |x0| after a release from rest, from the exact extremes.

    Released from rest, x(t) = x0 e^{-at} (cos w t + (a/w) sin w t) has its extremes at
    t_n = n pi / w, where |x| = |x0| e^{-a t_n}, and its zeros at t_n + (pi/2 + atan(a/w)) / w.
    After the last extreme above the band, |x| falls monotonically to that zero: the root lies
    there, and bisection at 40 digits finds it.
    """
    with mpmath.workdps(40):
        m, c, k, x0, band = (mpmath.mpf(v) for v in (m, c, k, x0, band))
        a = c / (2 * m)
        w = mpmath.sqrt(k / m - a * a)
        n = int(mpmath.floor(mpmath.log(1 / band) * w / (a * mpmath.pi)))
        while abs(x0) * mpmath.exp(-a * n * mpmath.pi / w) <= band * abs(x0):  # guard the floor
            n -= 1
        lo, hi = n * mpmath.pi / w, (n * mpmath.pi + mpmath.pi / 2 + mpmath.atan(a / w)) / w

        def g(t):
            return abs(x0 * mpmath.exp(-a * t) * (mpmath.cos(w * t) + a / w * mpmath.sin(w * t))) - band * abs(x0)

        for _ in range(200):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if g(mid) > 0 else (lo, mid)
        return float((lo + hi) / 2)


@pytest.mark.parametrize("zeta", ZETAS)
@pytest.mark.parametrize("band", [0.02, 0.05])
def test_settling_time_at_light_damping(zeta, band):
    c = _c(zeta)
    got = measures.settling_time(M, c, K, 0.1, 0.0, band=band)
    assert got == pytest.approx(_settling_reference(M, c, K, 0.1, band), rel=1e-10)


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
    """R e^{-at} >= |x| at every time, and |x| reaches it once per half period."""
    c = _c(zeta)
    wd = float(model.damped_frequency(M, c, K))
    half = np.pi / wd
    t = np.linspace(0, 6 * half, 6001)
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
