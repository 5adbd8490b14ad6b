"""The resonance peaks of the forced response, against a high-precision numerical maximum."""

import mpmath as mp
import numpy as np
import pytest

from suspension import forced

M, K = 640.0, 3065.0
ZETAS = [1e-8, 1e-6, 1e-4, 1e-2, 0.1, 0.25, 0.5, 0.7, 0.75, 1.0, 1.5, 2.0]


def damping_for(zeta, m=M, k=K):
    return zeta * 2 * np.sqrt(m * k)


def argmax_by_bisection(g, lo, hi, steps=220):
    """The maximum of a unimodal ``g`` on [lo, hi], bisecting on the sign of its derivative (mpmath)."""
    lo, hi = mp.mpf(lo), mp.mpf(hi)
    for _ in range(steps):
        mid = (lo + hi) / 2
        if mp.diff(g, mid) > 0:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


@pytest.mark.parametrize("zeta", ZETAS)
def test_transmissibility_peak_is_the_high_precision_maximum(zeta):
    """Base excitation: the maximum of |(cs + k)/(ms^2 + cs + k)| at s = i w, found at 60 digits."""
    c = damping_for(zeta)
    f_peak, t_peak = forced.resonance(M, c, K)
    with mp.workdps(60):
        m, c_, k = mp.mpf(M), mp.mpf(c), mp.mpf(K)

        def gain(w):
            s = mp.mpc(0, w)
            return abs((c_ * s + k) / (m * s * s + c_ * s + k))

        wn = mp.sqrt(k / m)
        w = argmax_by_bisection(gain, 0, wn)  # the peak lies below the natural frequency
        assert f_peak == pytest.approx(float(w / (2 * mp.pi)), rel=1e-13)
        assert t_peak == pytest.approx(float(gain(w)), rel=1e-13)
    if zeta <= 1e-6:
        assert t_peak == pytest.approx(1 / (2 * zeta), rel=1e-6)  # the old formula gave 45021 at 1e-6


@pytest.mark.parametrize("zeta", ZETAS)
def test_force_resonance_is_the_high_precision_maximum(zeta):
    """Force on the mass: the maximum of F0 / sqrt((k - m w^2)^2 + (c w)^2), times k / F0."""
    c = damping_for(zeta)
    f_peak, amplification = forced.force_resonance(M, c, K)
    with mp.workdps(60):
        m, c_, k = mp.mpf(M), mp.mpf(c), mp.mpf(K)

        def amplitude(w):  # per unit force, m/N
            return 1 / mp.sqrt((k - m * w * w) ** 2 + (c_ * w) ** 2)

        wn = mp.sqrt(k / m)
        if mp.diff(amplitude, mp.mpf("1e-30")) <= 0 and mp.diff(amplitude, wn / 2) < 0:
            assert zeta >= 1 / np.sqrt(2)  # no peak: the amplitude falls from its static value
            assert (f_peak, amplification) == (0.0, 1.0)
            return
        w = argmax_by_bisection(amplitude, 0, wn)
        assert zeta < 1 / np.sqrt(2)
        assert f_peak == pytest.approx(float(w / (2 * mp.pi)), rel=1e-13)
        assert amplification == pytest.approx(float(k * amplitude(w)), rel=1e-13)


def test_the_two_peaks_differ():
    """The force peak lies at w_n sqrt(1 - 2 zeta^2), the road peak above it and below w_n."""
    c = damping_for(0.3)
    fn = np.sqrt(K / M) / (2 * np.pi)
    f_force, _ = forced.force_resonance(M, c, K)
    f_base, _ = forced.resonance(M, c, K)
    assert f_force == pytest.approx(fn * np.sqrt(1 - 2 * 0.3**2), rel=1e-14)
    assert f_force < f_base < fn


@pytest.mark.parametrize("function", [forced.resonance, forced.force_resonance])
@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((M, 0.0, K), r"infinite: c must be positive, got c=0\.0 N s/m"),
        ((0.0, 700.0, K), r"mass must be positive and finite, got m=0\.0 kg"),
        ((M, -1.0, K), r"damping coefficient must be non-negative and finite, got c=-1\.0 N s/m"),
        ((M, 700.0, np.inf), r"stiffness must be positive and finite, got k=inf N/m"),
        (([M, 50.0], 700.0, K), r"mass must be a single number in kg, got m of shape \(2,\)"),
        ((M, "soft", K), r"damping coefficient must be a real number"),
    ],
)
def test_resonances_reject(function, args, message):
    with pytest.raises(ValueError, match=message):
        function(*args)


@pytest.mark.parametrize(
    ("function", "peak"),
    [(forced.resonance, "transmissibility peak"), (forced.force_resonance, "force resonance peak")],
)
def test_an_undamped_resonance_names_its_own_peak(function, peak):
    with pytest.raises(ValueError, match=rf"without damping the {peak} is infinite"):
        function(M, 0.0, K)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: forced.transfer_function(M, 700.0, -1.0), r"stiffness must be positive and finite, got k=-1\.0 N/m"),
        (lambda: forced.transfer_function(M, [1.0, 2.0], K), r"damping coefficient must be a single number"),
        (lambda: forced.transfer_function(np.nan, 700.0, K), r"mass must be positive and finite, got m=nan kg"),
        (lambda: forced.transmissibility([1.0, -2.0], M, 700.0, K), r"got f=-2\.0 Hz \(at index 1\)"),
        (lambda: forced.transmissibility(1.0, -M, 700.0, K), r"mass must be positive and finite, got m=-640\.0 kg"),
        (
            lambda: forced.acceleration_gain(np.nan, M, 700.0, K),
            r"frequency must be non-negative and finite, got f=nan Hz",
        ),
        (lambda: forced.acceleration_gain(1.0, M, -7.0, K), r"got c=-7\.0 N s/m"),
    ],
)
def test_forced_functions_reject(call, message):
    with pytest.raises(ValueError, match=message):
        call()
