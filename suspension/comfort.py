r"""Ride comfort: a random road of ISO 8608, the vertical acceleration, and ISO 2631-1's W_k.

* Road: ISO 8608:2016 displacement power spectral density
  :math:`G_d(n) = G_d(n_0)\,(n/n_0)^{-2}`, :math:`n_0 = 0.1` cycles/m, for
  :math:`0.011 \le n \le 2.83` cycles/m, with :math:`G_d(n_0)` the geometric mean of the class.
  At speed :math:`V` a spatial frequency :math:`n` becomes the temporal frequency :math:`f = nV`
  and the temporal PSD is :math:`G_d(f/V)/V`.
* Vehicle: the mass on the spring and damper, its lower end following the road
  (:mod:`suspension.forced`); body acceleration per unit road displacement
  :math:`(2\pi f)^2\,|H(2\pi i f)|`.
* Weighting: ISO 2631-1:1997 Annex A, W_k (vertical, seated), the product of a band limit
  (high pass at 0.4 Hz, low pass at 100 Hz, Butterworth, :math:`Q = 1/\sqrt 2`), an
  acceleration-velocity transition (12.5 Hz, :math:`Q_4 = 0.63`) and an upward step
  (2.37 Hz to 3.35 Hz, :math:`Q_5 = Q_6 = 0.91`).
* Comfort: the weighted r.m.s. acceleration against the likely reactions of ISO 2631-1 Annex C.

Everything is computed with numpy and scipy (``scipy.signal`` for the filter, ``numpy.fft`` for
the road, ``scipy.signal.lsim`` for the response).
"""

import numpy as np
from scipy import integrate, signal

from . import forced, model

__all__ = [
    "COMFORT_BANDS",
    "ROAD_CLASSES",
    "comfort_reactions",
    "road_profile",
    "road_psd",
    "simulate_ride",
    "weighted_rms",
    "wk_coefficients",
    "wk_filter",
    "wk_weighting",
]

#: Geometric mean G_d(n0) of the ISO 8608 road classes (m^3), n0 = 0.1 cycles/m.
#: Class A is 16e-6 m^3 and each class after it four times the one before, to H.
ROAD_CLASSES = {name: 16e-6 * 4.0**i for i, name in enumerate("ABCDEFGH")}
N0 = 0.1
N_BAND = (0.011, 2.83)  # cycles/m, the range of ISO 8608's classification

#: Likely reactions to a weighted r.m.s. acceleration (m/s^2), ISO 2631-1 Annex C; the bands overlap.
COMFORT_BANDS = (
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, np.inf),
)

# ISO 2631-1 Annex A, W_k: band limits f1, f2; transition f3, f4, Q4; upward step f5, Q5, f6, Q6.
WK = dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91)


def road_psd(n, road_class="A"):
    """ISO 8608 displacement PSD G_d(n) (m^3) at spatial frequency ``n`` (cycles/m).

    Examples
    --------
    >>> float(road_psd(0.1, "B"))
    6.4e-05
    """
    if road_class not in ROAD_CLASSES:
        raise ValueError(f"road_class must be one of {sorted(ROAD_CLASSES)}, got {road_class!r}")
    n = np.asarray(n, dtype=float)
    return ROAD_CLASSES[road_class] * (n / N0) ** -2.0


def road_profile(length, dx, road_class="A", seed=0):
    """A random road elevation of an ISO 8608 class, as a sum of cosines with random phases.

    Each spatial frequency :math:`n_i = i/L` in the ISO band gets the amplitude
    :math:`\\sqrt{2 G_d(n_i)\\,\\Delta n}` and a uniform random phase; the sum is evaluated by an
    inverse real FFT. Its mean square is exactly the integral of the PSD over the band (in its
    discrete form).

    Parameters
    ----------
    length : float
        Length of road (m); the profile repeats with this period.
    dx : float
        Spacing of the samples (m), at most 1/(2 * 2.83) m so that the band is resolved.
    road_class : {'A', 'B', 'C', 'D'}
    seed : int
        Seed of numpy's default generator: the same seed gives the same road.

    Returns
    -------
    x : ndarray
        Distance (m).
    z, slope : ndarray
        Elevation (m) and its derivative dz/dx (dimensionless).
    """
    if not dx <= 1 / (2 * N_BAND[1]):
        raise ValueError(f"dx must be at most {1 / (2 * N_BAND[1]):.4f} m to resolve 2.83 cycles/m, got dx={dx!r}")
    count = round(length / dx)
    if count < 16:
        raise ValueError(f"length must hold at least 16 samples of dx, got length={length!r}")
    rng = np.random.default_rng(seed)
    n = np.fft.rfftfreq(count, d=dx)
    dn = n[1]
    inside = (n >= N_BAND[0]) & (n <= N_BAND[1])
    amplitude = np.where(inside, np.sqrt(2 * road_psd(np.where(inside, n, N0), road_class) * dn), 0.0)
    phase = rng.uniform(0, 2 * np.pi, n.size)
    spectrum = amplitude * np.exp(1j * phase) * count / 2
    z = np.fft.irfft(spectrum, count)
    slope = np.fft.irfft(spectrum * 2j * np.pi * n, count)
    return np.arange(count) * dx, z, slope


def _quadratic(f, q):
    """s^2 + (w/q) s + w^2 for the corner frequency f (Hz)."""
    w = 2 * np.pi * f
    return np.array([1.0, w / q, w * w])


def wk_coefficients():
    """Numerator and denominator (descending powers of s) of the analogue W_k filter.

    H_h = s^2 / (s^2 + w1 s / Q1 + w1^2), H_l = w2^2 / (s^2 + w2 s / Q1 + w2^2), Q1 = 1/sqrt 2;
    H_t = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2);
    H_s = (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2).
    """
    p, q1 = WK, 1 / np.sqrt(2)
    w2, w3, w4 = (2 * np.pi * p[f] for f in ("f2", "f3", "f4"))
    num = np.polymul([1.0, 0.0, 0.0], [w2 * w2])  # H_h and H_l numerators
    den = np.polymul(_quadratic(p["f1"], q1), _quadratic(p["f2"], q1))
    num = np.polymul(num, np.array([1 / w3, 1.0]) * w4 * w4)  # H_t, multiplied through by w4^2
    den = np.polymul(den, _quadratic(p["f4"], p["q4"]))
    num = np.polymul(num, _quadratic(p["f5"], p["q5"]))
    den = np.polymul(den, _quadratic(p["f6"], p["q6"]))
    return num, den


def wk_weighting(f):
    """|W_k| at frequency ``f`` (Hz), from the analogue filter (scipy.signal.freqs).

    Examples
    --------
    >>> round(float(wk_weighting(1.0)), 3), round(float(wk_weighting(6.3)), 3)
    (0.482, 1.054)
    """
    f = np.atleast_1d(np.asarray(f, dtype=float))
    num, den = wk_coefficients()
    _, h = signal.freqs(num, den, worN=2 * np.pi * f)
    out = np.abs(h)
    return out if out.size > 1 else out[0]


def wk_filter(fs):
    """W_k as a digital filter for sample rate ``fs`` (Hz): second-order sections (bilinear transform).

    ``fs`` must be well above the 100 Hz band limit (at least 1000 Hz) for the warping of the
    bilinear transform to stay small below 80 Hz.
    """
    if not fs >= 1000:
        raise ValueError(f"fs must be at least 1000 Hz for the W_k filter, got fs={fs!r}")
    num, den = wk_coefficients()
    z, p, k = signal.tf2zpk(num, den)
    zd, pd, kd = signal.bilinear_zpk(z, p, k, fs)
    return signal.zpk2sos(zd, pd, kd)


def weighted_rms(m, c, k, road_class="A", speed=50 / 3.6, weighted=True):
    """W_k-weighted r.m.s. vertical acceleration of the mass on an ISO 8608 road (m/s^2).

    Computed in the frequency domain, the square root of
    :math:`\\int |W_k(f)|^2 \\,[(2\\pi f)^2 |H|]^2\\, G_d(f/V)/V\\, df` over the ISO band.

    Parameters
    ----------
    m, c, k : float
        Mass (kg), damping coefficient (N s/m), stiffness (N/m).
    road_class : {'A', 'B', 'C', 'D'}
    speed : float
        Speed (m/s), positive.
    weighted : bool
        False gives the unweighted r.m.s. acceleration.
    """
    if not speed > 0:
        raise ValueError(f"speed must be positive, got speed={speed!r} m/s")
    lo, hi = N_BAND[0] * speed, N_BAND[1] * speed

    def integrand(log_f):
        f = np.exp(log_f)
        gain = forced.acceleration_gain(f, m, c, k) * (wk_weighting(f) if weighted else 1.0)
        return float(gain**2 * road_psd(f / speed, road_class) / speed * f)

    fn = float(model.natural_frequency(m, k)) / (2 * np.pi)
    points = [np.log(p) for p in (fn, WK["f5"], WK["f6"], WK["f3"]) if lo < p < hi]
    value, _ = integrate.quad(integrand, np.log(lo), np.log(hi), points=points, limit=200, epsabs=0, epsrel=1e-10)
    return float(np.sqrt(value))


def simulate_ride(m, c, k, road_class="A", speed=50 / 3.6, duration=60.0, fs=1000.0, seed=0):
    """Time-domain ride over a random road: body acceleration, unweighted and W_k-weighted.

    The road (:func:`road_profile`, one period of ``speed * duration`` metres) is sampled at
    ``fs``; the response to the road elevation and its rate is computed by ``scipy.signal.lsim``
    on the state space of :math:`m\\ddot x = -c(\\dot x - \\dot y) - k(x - y)`, started from the
    periodic steady state by running the road twice and keeping the second pass.

    Returns
    -------
    dict
        ``t`` (s), ``road`` (m), ``x`` (m), ``acc`` and ``acc_w`` (m/s^2), and the r.m.s. values
        ``rms`` and ``rms_w`` (m/s^2).
    """
    length = speed * duration
    dx = speed / fs
    _, z, slope = road_profile(length, dx, road_class, seed)
    zdot = slope * speed
    a_mat = [[0.0, 1.0], [-k / m, -c / m]]
    b_mat = [[0.0, 0.0], [k / m, c / m]]
    c_mat = [[1.0, 0.0], [-k / m, -c / m]]
    d_mat = [[0.0, 0.0], [k / m, c / m]]
    system = signal.StateSpace(a_mat, b_mat, c_mat, d_mat)
    t = np.arange(2 * z.size) / fs
    u = np.column_stack([np.tile(z, 2), np.tile(zdot, 2)])
    _, y, _ = signal.lsim(system, u, t)
    second = slice(z.size, None)
    acc = y[second, 1]
    sos = wk_filter(fs)
    acc_w = signal.sosfilt(sos, np.tile(acc, 2))[z.size :]  # filter also started in its steady state
    return {
        "t": t[: z.size],
        "road": z,
        "x": y[second, 0],
        "acc": acc,
        "acc_w": acc_w,
        "rms": float(np.sqrt(np.mean(acc**2))),
        "rms_w": float(np.sqrt(np.mean(acc_w**2))),
    }


def comfort_reactions(a_w):
    """The likely reactions of ISO 2631-1 Annex C whose band contains ``a_w`` (m/s^2).

    Examples
    --------
    >>> comfort_reactions(0.2)
    ['not uncomfortable']
    >>> comfort_reactions(0.55)
    ['a little uncomfortable', 'fairly uncomfortable']
    """
    if not a_w >= 0:
        raise ValueError(f"a weighted r.m.s. acceleration must be >= 0, got {a_w!r} m/s^2")
    return [name for name, lo, hi in COMFORT_BANDS if lo <= a_w < hi]
