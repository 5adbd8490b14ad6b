r"""Ride comfort: a random road of ISO 8608, the vertical acceleration, and ISO 2631-1's W_k and W_f.

* Road: ISO 8608:2016 displacement power spectral density
  :math:`G_d(n) = G_d(n_0)\,(n/n_0)^{-2}`, :math:`n_0 = 0.1` cycles/m, for
  :math:`0.011 \le n \le 2.83` cycles/m, with :math:`G_d(n_0)` the geometric mean of the class.
  At speed :math:`V` a spatial frequency :math:`n` becomes the temporal frequency :math:`f = nV`
  and the temporal PSD is :math:`G_d(f/V)/V`.
* Vehicle: the mass on the spring and damper, its lower end following the road
  (:mod:`suspension.forced`); body acceleration per unit road displacement
  :math:`(2\pi f)^2\,|H(2\pi i f)|`. The two-mass quarter car is in :mod:`suspension.quarter_car`.
* Weighting: ISO 2631-1:1997 Annex A. Each weighting is the product of a band limit (high pass
  at :math:`f_1`, low pass at :math:`f_2`, Butterworth, :math:`Q = 1/\sqrt 2`), an
  acceleration-velocity transition (:math:`f_3`, :math:`f_4`, :math:`Q_4`) and an upward step
  (:math:`f_5`, :math:`Q_5`, :math:`f_6`, :math:`Q_6`). W_k (vertical, seated, comfort and health):
  0.4 Hz, 100 Hz, 12.5 Hz, 12.5 Hz, 0.63, 2.37 Hz, 0.91, 3.35 Hz, 0.91. W_f (vertical, motion
  sickness): 0.08 Hz, 0.63 Hz, :math:`\infty`, 0.25 Hz, 0.86, 0.0625 Hz, 0.80, 0.1 Hz, 0.80.
* Comfort: the W_k-weighted r.m.s. acceleration against the likely reactions of ISO 2631-1
  Annex C (:func:`comfort_reactions`, :func:`comfort_margin`).
* Motion sickness: ISO 2631-1 Annex D, the motion sickness dose value
  :math:`\mathrm{MSDV}_z = a_{w,f}\,T^{1/2}` of a stationary motion (:func:`msdv`) and the
  percentage of people who may vomit, :math:`K_m\,\mathrm{MSDV}_z` (:func:`vomiting_percentage`).

Everything is computed with numpy and scipy (``scipy.signal`` for the filter, ``numpy.fft`` for
the road, ``scipy.signal.lsim`` for the response). Every public function checks its inputs and
raises ValueError naming the parameter, the value and its unit.
"""

from typing import NamedTuple

import numpy as np
from scipy import integrate, linalg, signal

from . import forced, measures, model
from ._validate import check_nonnegative, check_positive, scalar

__all__ = [
    "COMFORT_BANDS",
    "COMFORT_CLAIM",
    "COMFORT_EDGES",
    "ROAD_CLASSES",
    "WEIGHTINGS",
    "ComfortClaim",
    "ComfortJudgement",
    "ComfortMargin",
    "comfort_claim",
    "grade",
    "comfort_margin",
    "comfort_reactions",
    "judge_comfort",
    "msdv",
    "road_band",
    "road_profile",
    "road_psd",
    "simulate_ride",
    "temporal_psd",
    "vomiting_percentage",
    "weighted_rms",
    "weighting_magnitude",
    "wf_coefficients",
    "wf_weighting",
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
#: Each band is taken as half open, lower edge included: ``lo <= a_w < hi``.
COMFORT_BANDS = (
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, np.inf),
)
#: The accelerations (m/s^2) at which the list of likely reactions changes, in increasing order.
COMFORT_EDGES = tuple(sorted({edge for _, lo, hi in COMFORT_BANDS for edge in (lo, hi) if 0 < edge < np.inf}))

# ISO 2631-1:1997 Annex A, Table A.2 (parameters of the transfer functions of the principal
# weightings): band limits f1, f2 (Hz); transition f3, f4 (Hz), Q4; upward step f5 (Hz), Q5, f6 (Hz), Q6.
WK = dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91)
# W_f, motion sickness. The standard itself was not at hand. These parameters, and those of W_k
# above, are the ones tabulated for ISO 8041 in the Larson Davis HVM200 Reference Manual (Table
# 3.1, "Parameters and transfer functions of the frequency weightings (source: ISO 8041)"), and
# the same in an independent implementation of the ISO 2631-1:1997 filter constants (E. L.
# Zechmann's whole_body_filter for Matlab, 2007-2012). The factors of Table 3 that
# tests/test_comfort.py compares with |W_f| were recalled, not read from the standard. f3 = inf:
# the transition has no zero, a pure second-order low pass.
WF = dict(f1=0.08, f2=0.63, f3=np.inf, f4=0.25, q4=0.86, f5=0.0625, q5=0.80, f6=0.1, q6=0.80)
#: The weightings of :func:`weighted_rms` and :func:`suspension.quarter_car.weighted_rms`, by name.
WEIGHTINGS = {"k": WK, "f": WF}

# The corner frequencies at which weighted_rms breaks its quadrature, for each weighting.
_CORNERS = {"k": ("f5", "f6", "f3"), "f": ("f1", "f4", "f5", "f6", "f2")}

#: K_m of ISO 2631-1 Annex D for a mixed population of men and women (% per m/s^1.5).
K_M_MIXED = 1 / 3


# --- argument checks --------------------------------------------------------------------------


def _scalar(value, name, symbol, unit, check=check_positive):
    """``check`` the value, then require a single number; return it as a float."""
    return scalar(value, name, symbol, unit, check)


def _road_class(road_class):
    if not isinstance(road_class, str) or road_class not in ROAD_CLASSES:
        raise ValueError(f"road_class must be one of {sorted(ROAD_CLASSES)}, got {road_class!r}")
    return road_class


def _speed(speed):
    return _scalar(speed, "speed", "speed", "m/s")


def _seed(seed):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative whole number, got seed={seed!r}")
    return int(seed)


def _weighting(weighting):
    """The parameters of the weighting named ``weighting`` ('k' or 'f')."""
    if not isinstance(weighting, str) or weighting not in WEIGHTINGS:
        raise ValueError(f"weighting must be one of {sorted(WEIGHTINGS)}, got weighting={weighting!r}")
    return WEIGHTINGS[weighting]


def _acceleration(a_w):
    """A single weighted r.m.s. acceleration (m/s^2), finite and >= 0."""
    return _scalar(a_w, "weighted r.m.s. acceleration", "a_w", "m/s^2", check_nonnegative)


# --- road ---------------------------------------------------------------------------------------


def road_psd(n, road_class="A"):
    """ISO 8608 displacement PSD G_d(n) (m^3) at spatial frequency ``n`` (cycles/m).

    Parameters
    ----------
    n : array_like
        Spatial frequency (cycles/m), positive.
    road_class : {'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'}
        ISO 8608 class: G_d(0.1 cycles/m) is 16e-6 m^3 for A, four times more from class to class.

    Returns
    -------
    ndarray
        :math:`G_d(n) = G_d(n_0)(n/n_0)^{-2}` (m^3), the shape of ``n``.

    Raises
    ------
    ValueError
        If ``n`` is not positive and finite, or ``road_class`` is not a class of ISO 8608.

    Examples
    --------
    >>> float(road_psd(0.1, "B"))
    6.4e-05
    """
    road_class = _road_class(road_class)
    n = check_positive(n, "spatial frequency", "n", "cycles/m")
    return ROAD_CLASSES[road_class] * (n / N0) ** -2.0


def road_band(speed):
    """The temporal frequencies (Hz) of ISO 8608's band of spatial frequencies at ``speed``.

    Parameters
    ----------
    speed : float
        Speed (m/s), positive.

    Returns
    -------
    lo : float
        :math:`f = n V` at the lower edge of :data:`N_BAND` (Hz).
    hi : float
        :math:`f = n V` at the upper edge of :data:`N_BAND` (Hz).

    Raises
    ------
    ValueError
        If ``speed`` is not a single positive number.

    Examples
    --------
    >>> [round(f, 3) for f in road_band(10.0)]
    [0.11, 28.3]
    """
    speed = _speed(speed)
    return N_BAND[0] * speed, N_BAND[1] * speed


def temporal_psd(f, road_class="A", speed=50 / 3.6):
    """The road's displacement PSD in time (m^2/Hz) at frequency ``f`` (Hz), driven at ``speed``.

    Parameters
    ----------
    f : array_like
        Frequency (Hz), positive.
    road_class : {'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'}
    speed : float
        Speed (m/s), positive.

    Returns
    -------
    ndarray
        :math:`G_d(f/V)/V`, the shape of ``f``.

    Raises
    ------
    ValueError
        As :func:`road_psd`, or if ``speed`` is not a single positive number.

    Examples
    --------
    >>> float(temporal_psd(1.0, "B", 10.0)) == float(road_psd(0.1, "B")) / 10.0
    True
    """
    speed = _speed(speed)
    return road_psd(np.asarray(f, dtype=float) / speed, road_class) / speed


def road_profile(length, dx, road_class="A", seed=0):
    """A random road elevation of an ISO 8608 class, as a sum of cosines with random phases.

    Each spatial frequency :math:`n_i = i/L` in the ISO band gets the amplitude
    :math:`\\sqrt{2 G_d(n_i)\\,\\Delta n}` and a uniform random phase; the sum is evaluated by an
    inverse real FFT. Its mean square is exactly the integral of the PSD over the band (in its
    discrete form).

    Parameters
    ----------
    length : float
        Length of road (m), positive; the profile repeats with this period.
    dx : float
        Spacing of the samples (m), positive and at most 1/(2 * 2.83) m so that the band is resolved.
    road_class : {'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'}
    seed : int
        Seed of numpy's default generator, >= 0: the same seed gives the same road.

    Returns
    -------
    x : ndarray
        Distance (m).
    z, slope : ndarray
        Elevation (m) and its derivative dz/dx (dimensionless).

    Raises
    ------
    ValueError
        If ``length`` or ``dx`` is not a positive number, ``dx`` is too coarse, the road holds
        fewer than 16 samples, ``road_class`` is unknown or ``seed`` is not a whole number >= 0.

    Examples
    --------
    >>> x, z, slope = road_profile(100.0, 0.1, "A", seed=1)
    >>> x.size, float(x[1])
    (1000, 0.1)
    """
    length = _scalar(length, "road length", "length", "m")
    dx = _scalar(dx, "sample spacing", "dx", "m")
    road_class, seed = _road_class(road_class), _seed(seed)
    if not dx <= 1 / (2 * N_BAND[1]):
        raise ValueError(f"dx must be at most {1 / (2 * N_BAND[1]):.4f} m to resolve 2.83 cycles/m, got dx={dx!r} m")
    count = round(length / dx)
    if count < 16:
        raise ValueError(f"length must hold at least 16 samples of dx, got length={length!r} m")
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


# --- ISO 2631-1 weightings ----------------------------------------------------------------------


def _quadratic(f, q):
    """s^2 + (w/q) s + w^2 for the corner frequency f (Hz)."""
    w = 2 * np.pi * f
    return np.array([1.0, w / q, w * w])


def _coefficients(p):
    """Numerator and denominator of the Annex A weighting with the parameters ``p``.

    H_h = s^2 / (s^2 + w1 s / Q1 + w1^2), H_l = w2^2 / (s^2 + w2 s / Q1 + w2^2), Q1 = 1/sqrt 2;
    H_t = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2), with 1 + s/w3 = 1 when f3 is infinite;
    H_s = (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2).
    """
    q1 = 1 / np.sqrt(2)
    w2, w4 = 2 * np.pi * p["f2"], 2 * np.pi * p["f4"]
    num = np.polymul([1.0, 0.0, 0.0], [w2 * w2])  # H_h and H_l numerators
    den = np.polymul(_quadratic(p["f1"], q1), _quadratic(p["f2"], q1))
    transition = [w4 * w4] if np.isinf(p["f3"]) else np.array([1 / (2 * np.pi * p["f3"]), 1.0]) * w4 * w4
    num = np.polymul(num, transition)  # H_t, multiplied through by w4^2
    den = np.polymul(den, _quadratic(p["f4"], p["q4"]))
    num = np.polymul(num, _quadratic(p["f5"], p["q5"]))
    den = np.polymul(den, _quadratic(p["f6"], p["q6"]))
    return num, den


def weighting_magnitude(f, weighting="k"):
    """|W| at frequency ``f`` (Hz) of the ISO 2631-1 weighting named ``weighting``.

    Parameters
    ----------
    f : array_like
        Frequency (Hz), non-negative.
    weighting : {'k', 'f'}
        W_k (comfort, :func:`wk_weighting`) or W_f (motion sickness, :func:`wf_weighting`).

    Returns
    -------
    ndarray or numpy.float64
        The shape of ``f``; a numpy float for a scalar.

    Raises
    ------
    ValueError
        If ``weighting`` is unknown or ``f`` is negative or not finite.

    Examples
    --------
    >>> bool(weighting_magnitude(0.2, "f") == wf_weighting(0.2))
    True
    """
    return _magnitude(f, _weighting(weighting))


def _magnitude(f, p, coefficients=None):
    """|W| at ``f`` (Hz) for the parameters ``p``: the shape of ``f``, a numpy float for a scalar.

    ``coefficients``, :func:`_coefficients` of ``p`` computed once by a caller that evaluates
    the weighting at many single frequencies (a quadrature's integrand).
    """
    f = check_nonnegative(f, "frequency", "f", "Hz")
    num, den = _coefficients(p) if coefficients is None else coefficients
    s = 2j * np.pi * f
    return np.abs(np.polyval(num, s) / np.polyval(den, s))[()]


def wk_coefficients():
    """Numerator and denominator (descending powers of s) of the analogue W_k filter.

    The product of the four factors of ISO 2631-1 Annex A with W_k's parameters (:data:`WK`):
    H_h = s^2 / (s^2 + w1 s / Q1 + w1^2), H_l = w2^2 / (s^2 + w2 s / Q1 + w2^2), Q1 = 1/sqrt 2;
    H_t = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2);
    H_s = (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2).

    Returns
    -------
    num : ndarray
        Coefficients of the numerator for ``scipy.signal`` (s in rad/s), degree 5.
    den : ndarray
        Coefficients of the denominator, degree 8.

    Examples
    --------
    >>> num, den = wk_coefficients()
    >>> len(num), len(den)
    (6, 9)
    """
    return _coefficients(WK)


def wf_coefficients():
    """Numerator and denominator (descending powers of s) of the analogue W_f filter (motion sickness).

    As :func:`wk_coefficients`, with W_f's parameters (:data:`WF`); f3 is infinite, so the
    transition is a plain second-order low pass.

    Returns
    -------
    num : ndarray
        Coefficients of the numerator for ``scipy.signal`` (s in rad/s), degree 4.
    den : ndarray
        Coefficients of the denominator, degree 8.

    Examples
    --------
    >>> num, den = wf_coefficients()
    >>> len(num), len(den)
    (5, 9)
    """
    return _coefficients(WF)


def wk_weighting(f):
    """|W_k| at frequency ``f`` (Hz), from the analogue filter of ISO 2631-1 Annex A.

    Parameters
    ----------
    f : array_like
        Frequency (Hz), non-negative.

    Returns
    -------
    numpy.float64 or ndarray
        |W_k|, dimensionless: a numpy float (0-d) for a scalar ``f``, else an array of the shape of
        ``f`` (of length 1 for a length-1 array).

    Raises
    ------
    ValueError
        If ``f`` is negative or not finite.

    Examples
    --------
    >>> round(float(wk_weighting(1.0)), 3), round(float(wk_weighting(6.3)), 3)
    (0.482, 1.054)
    >>> wk_weighting([1.0]).shape
    (1,)
    """
    return _magnitude(f, WK)


def wf_weighting(f):
    """|W_f| at frequency ``f`` (Hz): ISO 2631-1's weighting for motion sickness (vertical).

    W_f passes 0.1 Hz to 0.5 Hz, the band of motion sickness, with its peak, about 1.014, at about
    0.175 Hz, and falls off steeply above 0.63 Hz.

    Parameters
    ----------
    f : array_like
        Frequency (Hz), non-negative.

    Returns
    -------
    numpy.float64 or ndarray
        |W_f|, dimensionless: a numpy float (0-d) for a scalar ``f``, else an array of the shape of
        ``f``.

    Raises
    ------
    ValueError
        If ``f`` is negative or not finite.

    Examples
    --------
    >>> round(float(wf_weighting(0.1)), 3), round(float(wf_weighting(0.16)), 3)
    (0.695, 1.006)
    >>> f = np.geomspace(0.05, 1.0, 20001)
    >>> round(float(wf_weighting(f).max()), 3), round(float(f[np.argmax(wf_weighting(f))]), 3)
    (1.014, 0.174)
    """
    return _magnitude(f, WF)


def wk_filter(fs):
    """W_k as a digital filter for sample rate ``fs`` (Hz): second-order sections (bilinear transform).

    Parameters
    ----------
    fs : float
        Sample rate (Hz). It must be well above the 100 Hz band limit (at least 1000 Hz) for the
        warping of the bilinear transform to stay small below 80 Hz.

    Returns
    -------
    ndarray
        Second-order sections for ``scipy.signal.sosfilt``, shape (4, 6).

    Raises
    ------
    ValueError
        If ``fs`` is not a number of at least 1000 Hz.

    Examples
    --------
    >>> wk_filter(1000.0).shape
    (4, 6)
    """
    fs = _scalar(fs, "sample rate", "fs", "Hz")
    if not fs >= 1000:
        raise ValueError(f"fs must be at least 1000 Hz for the W_k filter, got fs={fs!r} Hz")
    num, den = wk_coefficients()
    z, p, k = signal.tf2zpk(num, den)
    zd, pd, kd = signal.bilinear_zpk(z, p, k, fs)
    return signal.zpk2sos(zd, pd, kd)


# --- the mass on the spring and damper over a random road --------------------------------------


def weighted_rms(m, c, k, road_class="A", speed=50 / 3.6, weighted=True, weighting="k"):
    """Weighted r.m.s. vertical acceleration of the mass on an ISO 8608 road (m/s^2).

    Computed in the frequency domain, the square root of
    :math:`\\int |W(f)|^2 \\,[(2\\pi f)^2 |H|]^2\\, G_d(f/V)/V\\, df` over the ISO band
    :math:`0.011 V \\le f \\le 2.83 V` (adaptive quadrature in :math:`\\ln f`).

    Parameters
    ----------
    m, c, k : float
        Mass (kg, > 0), damping coefficient (N s/m, > 0: without damping the r.m.s. is infinite),
        stiffness (N/m, > 0).
    road_class : {'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'}
    speed : float
        Speed (m/s), positive.
    weighted : bool
        False gives the unweighted r.m.s. acceleration (``weighting`` is then ignored).
    weighting : {'k', 'f'}
        ISO 2631-1's W_k (comfort, the default) or W_f (motion sickness). The road band starts at
        0.011 V, so at low speed part of W_f's band (0.08 Hz to 0.63 Hz) lies below the road's.

    Returns
    -------
    float
        :math:`a_w` (m/s^2), or :math:`a_{w,f}` with ``weighting='f'``.

    Raises
    ------
    ValueError
        If a parameter is not a single number in its range, or ``road_class`` or ``weighting`` is
        unknown.

    Examples
    --------
    >>> round(weighted_rms(50.0, 700.0, 3065.0, "A"), 4)
    0.5551
    >>> round(weighted_rms(640.0, 700.0, 3065.0, "A", weighting="f"), 4)
    0.0111
    """
    m = _scalar(m, "mass", "m", "kg")
    c = _scalar(c, "damping coefficient", "c", "N s/m")
    k = _scalar(k, "stiffness", "k", "N/m")
    road_class, speed = _road_class(road_class), _speed(speed)
    if not isinstance(weighted, (bool, np.bool_)):
        raise ValueError(f"weighted must be True or False, got weighted={weighted!r}")
    p = _weighting(weighting)
    lo, hi = road_band(speed)
    coefficients = _coefficients(p)

    def integrand(log_f):
        f = np.exp(log_f)
        gain = forced.acceleration_gain(f, m, c, k) * (_magnitude(f, p, coefficients) if weighted else 1.0)
        return float(gain**2 * temporal_psd(f, road_class, speed) * f)

    fn = float(model.natural_frequency(m, k)) / (2 * np.pi)
    corners = [p[name] for name in _CORNERS[weighting]] if weighted else []
    points = [np.log(q) for q in (fn, *corners) if lo < q < hi]
    value, _ = integrate.quad(integrand, np.log(lo), np.log(hi), points=points, limit=200, epsabs=0, epsrel=1e-10)
    return float(np.sqrt(value))


def _lsim(a, b, c, d, u, dt):
    """``scipy.signal.lsim``'s response of a two-state system from rest, its loop run by ``lfilter``.

    The same exact discretization as ``lsim``'s, with the inputs ``u`` (one row per sample, ``dt``
    apart) linear between samples: the state obeys x[i] = A_d x[i-1] + w[i], with w from the
    inputs at samples i-1 and i. ``lsim`` runs that recurrence in a Python loop, 0.5 s for a
    minute at 1000 Hz; here it is the filter (I - A_d z^-1)^-1 = adj(I - A_d z^-1) / det, the
    same to about 1e-10 of the largest value (``tests/test_comfort.py``) and 50 times faster.
    """
    a, b, c, d = (np.asarray(v, dtype=float) for v in (a, b, c, d))
    n, p = b.shape
    augmented = np.zeros((n + 2 * p, n + 2 * p))  # d/dt [x, u, u'] for u linear over a step
    augmented[:n, :n], augmented[:n, n : n + p], augmented[n : n + p, n + p :] = a * dt, b * dt, np.eye(p)
    step = linalg.expm(augmented)
    ad, bd1 = step[:n, :n], step[:n, n + p :]
    bd0 = step[:n, n : n + p] - bd1
    w = np.zeros((u.shape[0], n))
    w[1:] = u[:-1] @ bd0.T + u[1:] @ bd1.T
    det = [1.0, -(ad[0, 0] + ad[1, 1]), ad[0, 0] * ad[1, 1] - ad[0, 1] * ad[1, 0]]
    x = np.column_stack(
        [
            signal.lfilter([1.0, -ad[1, 1]], det, w[:, 0]) + signal.lfilter([0.0, ad[0, 1]], det, w[:, 1]),
            signal.lfilter([0.0, ad[1, 0]], det, w[:, 0]) + signal.lfilter([1.0, -ad[0, 0]], det, w[:, 1]),
        ]
    )
    return x @ c.T + u @ d.T


def simulate_ride(m, c, k, road_class="A", speed=50 / 3.6, duration=60.0, fs=1000.0, seed=0):
    """Time-domain ride over a random road: body acceleration, unweighted and W_k-weighted.

    The road (:func:`road_profile`, one period of ``speed * duration`` metres) is sampled at
    ``fs``; the response to the road elevation and its rate is that of ``scipy.signal.lsim`` (the
    inputs linear between samples, :func:`_lsim`) on the state space of
    :math:`m\\ddot x = -c(\\dot x - \\dot y) - k(x - y)`, started from the periodic steady state by
    running the road twice and keeping the second pass.

    Parameters
    ----------
    m, c, k : float
        Mass (kg, > 0), damping coefficient (N s/m, >= 0), stiffness (N/m, > 0).
    road_class : {'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'}
    speed : float
        Speed (m/s), positive.
    duration : float
        Length of the ride (s), positive; the road is ``speed * duration`` metres long.
    fs : float
        Sample rate (Hz), at least 1000 Hz (:func:`wk_filter`).
    seed : int
        Seed of the road (:func:`road_profile`), >= 0.

    Returns
    -------
    dict
        ``t`` (s), ``road`` (m), ``x`` (m), ``acc`` and ``acc_w`` (m/s^2), and the r.m.s. values
        ``rms`` and ``rms_w`` (m/s^2).

    Raises
    ------
    ValueError
        If a parameter is not a single number in its range, ``road_class`` is unknown or ``seed``
        is not a whole number >= 0.

    Examples
    --------
    >>> ride = simulate_ride(50.0, 700.0, 3065.0, "A", duration=5.0)
    >>> ride["acc"].size, bool(0 < ride["rms_w"] < ride["rms"])
    (5000, True)
    """
    m = _scalar(m, "mass", "m", "kg")
    c = _scalar(c, "damping coefficient", "c", "N s/m", check_nonnegative)
    k = _scalar(k, "stiffness", "k", "N/m")
    road_class, speed, seed = _road_class(road_class), _speed(speed), _seed(seed)
    duration = _scalar(duration, "duration", "duration", "s")
    sos = wk_filter(fs)
    fs = float(fs)
    length = speed * duration
    dx = speed / fs
    _, z, slope = road_profile(length, dx, road_class, seed)
    zdot = slope * speed
    a_mat = [[0.0, 1.0], [-k / m, -c / m]]
    b_mat = [[0.0, 0.0], [k / m, c / m]]
    c_mat = [[1.0, 0.0], [-k / m, -c / m]]
    d_mat = [[0.0, 0.0], [k / m, c / m]]
    t = np.arange(2 * z.size) / fs
    u = np.column_stack([np.tile(z, 2), np.tile(zdot, 2)])
    y = _lsim(a_mat, b_mat, c_mat, d_mat, u, 1 / fs)
    second = slice(z.size, None)
    acc = y[second, 1]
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


# --- ISO 2631-1 Annex C: comfort ----------------------------------------------------------------


def comfort_reactions(a_w):
    """The likely reactions of ISO 2631-1 Annex C whose band contains ``a_w`` (m/s^2).

    The bands overlap, so a value in an overlap gets both labels, in increasing order. Each band
    is taken as half open, ``lo <= a_w < hi`` (:data:`COMFORT_BANDS`): a value on an edge belongs
    to the band that starts there.

    Parameters
    ----------
    a_w : float
        W_k-weighted r.m.s. acceleration (m/s^2), finite and >= 0.

    Returns
    -------
    list of str
        One or two labels.

    Raises
    ------
    ValueError
        If ``a_w`` is not a single finite number >= 0.

    Examples
    --------
    >>> comfort_reactions(0.2)
    ['not uncomfortable']
    >>> comfort_reactions(0.55)
    ['a little uncomfortable', 'fairly uncomfortable']
    """
    a_w = _acceleration(a_w)
    return [name for name, lo, hi in COMFORT_BANDS if lo <= a_w < hi]


class ComfortMargin(NamedTuple):  # numpydoc ignore=EX01
    """How far a weighted acceleration lies from the nearest edge of the Annex C bands."""

    #: The nearest edge (m/s^2), one of :data:`COMFORT_EDGES`.
    edge: float
    #: ``a_w - edge`` (m/s^2): positive above the edge, negative below it.
    distance: float
    #: ``distance / edge``, dimensionless (0.003 for 0.3 % above the edge).
    relative: float


def comfort_margin(a_w):
    """The signed distance from ``a_w`` (m/s^2) to the nearest edge of ISO 2631-1 Annex C's bands.

    The edges are the accelerations at which the labels of :func:`comfort_reactions` change,
    :data:`COMFORT_EDGES` = 0.315, 0.5, 0.63, 0.8, 1, 1.25, 1.6, 2 and 2.5 m/s^2: the nearer edge of
    a band found, or the start of the next band, at which a label is added. Within
    ``|distance|`` of ``a_w`` the labels stay the same (a value on an edge takes the labels above
    it, and its distance is 0). Of two edges equally near, the lower is returned.

    Parameters
    ----------
    a_w : float
        W_k-weighted r.m.s. acceleration (m/s^2), finite and >= 0.

    Returns
    -------
    ComfortMargin
        ``edge`` (m/s^2), ``distance = a_w - edge`` (m/s^2; positive above the edge) and
        ``relative = distance / edge``.

    Raises
    ------
    ValueError
        If ``a_w`` is not a single finite number >= 0.

    Examples
    --------
    >>> margin = comfort_margin(0.632)
    >>> margin.edge, round(margin.distance, 6), f"{margin.relative:+.1%}"
    (0.63, 0.002, '+0.3%')
    >>> comfort_reactions(0.632)
    ['fairly uncomfortable']
    >>> round(comfort_margin(0.3).distance, 6)
    -0.015
    """
    a_w = _acceleration(a_w)
    edge = min(COMFORT_EDGES, key=lambda e: (abs(a_w - e), e))
    return ComfortMargin(edge, a_w - edge, (a_w - edge) / edge)


# --- ISO 2631-1 Annex D: motion sickness -------------------------------------------------------


def msdv(a_wf_rms, duration):
    """Motion sickness dose value of a stationary motion, :math:`a_{w,f}\\,T^{1/2}` (m/s^1.5).

    ISO 2631-1 Annex D: :math:`\\mathrm{MSDV}_z = (\\int_0^T a_w^2(t)\\,dt)^{1/2}` with the W_f-weighted
    vertical acceleration, which for a motion of constant r.m.s. :math:`a_{w,f}` over the period
    :math:`T` is :math:`a_{w,f} T^{1/2}`. Broadcasts.

    Parameters
    ----------
    a_wf_rms : array_like
        W_f-weighted r.m.s. vertical acceleration (m/s^2), >= 0.
    duration : array_like
        Exposure time T (s), >= 0.

    Returns
    -------
    ndarray
        :math:`\\mathrm{MSDV}_z` (m/s^1.5).

    Raises
    ------
    ValueError
        If either argument is negative or not finite.

    Examples
    --------
    >>> float(msdv(0.1, 3600.0))
    6.0
    """
    a = check_nonnegative(a_wf_rms, "W_f-weighted r.m.s. acceleration", "a_wf_rms", "m/s^2")
    t = check_nonnegative(duration, "duration", "duration", "s")
    return a * np.sqrt(t)


def vomiting_percentage(msdv, k_m=K_M_MIXED):
    """The percentage of people who may vomit, :math:`K_m\\,\\mathrm{MSDV}_z` (ISO 2631-1 Annex D).

    A linear estimate for exposures of up to about six hours; the standard gives
    :math:`K_m = 1/3` for a mixed population of adult men and women, and notes that it may vary
    with the population. The value is not capped at 100 %. Broadcasts.

    Parameters
    ----------
    msdv : array_like
        Motion sickness dose value :math:`\\mathrm{MSDV}_z` (m/s^1.5), >= 0 (:func:`msdv`).
    k_m : array_like
        :math:`K_m` (% per m/s^1.5), positive.

    Returns
    -------
    ndarray
        Percentage (%).

    Raises
    ------
    ValueError
        If ``msdv`` is negative or not finite, or ``k_m`` not positive and finite.

    Examples
    --------
    >>> float(vomiting_percentage(6.0))
    2.0
    """
    dose = check_nonnegative(msdv, "motion sickness dose value", "MSDV_z", "m/s^1.5")
    k_m = check_positive(k_m, "K_m", "k_m", "% per m/s^1.5")
    return k_m * dose


# --- a claim of comfort -----------------------------------------------------------------------


class ComfortJudgement(NamedTuple):  # numpydoc ignore=EX01
    """Whether ISO 2631-1 comfort contradicts a claim of comfort (:func:`judge_comfort`)."""

    #: ``"not contradicted"`` or ``"contradicted"``.
    verdict: str
    #: The roads, in the order given, on which ``a_w`` is worse than "not uncomfortable".
    worse: tuple
    #: The largest ``a_w`` (m/s^2) and the road it is found on (the first, of equal values).
    largest: float
    road: str

    @property
    def contradicted(self):  # numpydoc ignore=RT01,EX01
        """True when a road is worse than "not uncomfortable"."""
        return bool(self.worse)


def judge_comfort(a_w):
    """Judge a claim that a ride "gives comfortable", from its ``a_w`` on each road.

    The criterion is the standard's alone: comfortable means the likely reaction of ISO 2631-1
    Annex C is "not uncomfortable" and nothing else (:func:`comfort_reactions`, so
    ``a_w < 0.315`` m/s^2), on every road given. A claim that holds on every road is
    ``"not contradicted"``: Annex C's bands are approximate indications, and the ``a_w`` comes from
    a model, so this is not a proof of comfort. A road worse than that ``"contradicted"`` it.

    Parameters
    ----------
    a_w : mapping of str to float
        The W_k-weighted r.m.s. acceleration (m/s^2, finite and >= 0) on each road, such as
        ``{"A": 0.045, "B": 0.089}``; at least one road.

    Returns
    -------
    ComfortJudgement
        The verdict, the roads worse than "not uncomfortable", and the largest ``a_w`` with
        its road.

    Raises
    ------
    ValueError
        If no road is given, or an ``a_w`` is not a single finite number >= 0 (the message
        names the road).

    Examples
    --------
    >>> judge_comfort({"A": 0.045, "B": 0.089, "C": 0.179})
    ComfortJudgement(verdict='not contradicted', worse=(), largest=0.179, road='C')
    >>> judge_comfort({"A": 0.2, "B": 0.4}).worse
    ('B',)
    """
    if not a_w:
        raise ValueError("judge_comfort needs a_w on at least one road, got none")
    reactions = {}
    for road, value in a_w.items():
        try:
            reactions[road] = comfort_reactions(value)
        except ValueError as err:
            raise ValueError(f"road {road!r}: {err}") from None
    worse = tuple(road for road, found in reactions.items() if found != ["not uncomfortable"])
    road = max(a_w, key=lambda r: float(a_w[r]))
    verdict = "contradicted" if worse else "not contradicted"
    return ComfortJudgement(verdict, worse, float(a_w[road]), road)


#: The grades of :func:`comfort_claim`.
COMFORT_CLAIM = ("not applicable at this mass", "not contradicted", "contradicted")


class ComfortClaim(NamedTuple):  # numpydoc ignore=EX01
    """A claim that a ride at a mass "gives comfortable", graded (:func:`comfort_claim`)."""

    #: One of :data:`COMFORT_CLAIM`.
    verdict: str
    #: Whether the spring can carry the mass: a verdict of :func:`suspension.measures.feasibility`.
    feasibility: str
    #: The ISO 2631-1 judgement of the ride's a_w, whatever the feasibility.
    judgement: ComfortJudgement
    #: The spring's static sag under the mass, :math:`m g / (r k)` (m).
    sag: float


def comfort_claim(a_w, m, k, tested, shock_length, motion_ratio=1.0):
    """Grade a claim that a suspension "gives comfortable" at the mass ``m``.

    A claim about a mass the spring cannot carry, whose static sag exceeds a whole shock's
    length, is ``"not applicable at this mass"``, whatever the ride's numbers. Otherwise the
    grade is ISO 2631-1's alone (:func:`judge_comfort`): ``"not contradicted"``
    when the likely reaction of Annex C is "not uncomfortable" and nothing else on every road,
    ``"contradicted"`` when a road is worse. A sag beyond the tested deflection but within the
    shock is an extrapolation, reported in ``feasibility``, and does not change the grade.

    The spring carries the wheel's load times the wheel's travel over the shock's, so with the
    motion ratio ``r`` (shock travel over wheel travel) it compresses by :math:`m g / (r k)`.

    Parameters
    ----------
    a_w : mapping of str to float
        The W_k-weighted r.m.s. acceleration (m/s^2) at the mass on each road, such as
        ``{"A": 0.045, "B": 0.089}``.
    m : float
        The mass (kg) on one shock.
    k : float
        The shock's spring rate (N/m).
    tested : float
        The largest deflection of the spring test (m).
    shock_length : float
        The shock's length (m), the bound on its spring's compression.
    motion_ratio : float, optional
        Shock travel over wheel travel, positive (1: the shock acts at the wheel).

    Returns
    -------
    ComfortClaim
        The grade, the feasibility verdict, the ISO 2631-1 judgement and the sag.

    Raises
    ------
    ValueError
        As :func:`suspension.measures.feasibility` and :func:`judge_comfort`,
        or if ``motion_ratio`` is not positive.

    Examples
    --------
    >>> claim = comfort_claim({"A": 0.045, "B": 0.089}, 640.0, 3065.0, 0.0979, 0.35)
    >>> claim.verdict, claim.judgement.verdict, round(claim.sag, 3)
    ('not applicable at this mass', 'not contradicted', 2.048)
    >>> comfort_claim({"A": 0.2, "B": 0.4}, 43.5, 3065.0, 0.0979, 0.35).verdict
    'contradicted'
    >>> comfort_claim({"A": 0.2}, 20.0, 3065.0, 0.0979, 0.35).verdict
    'not contradicted'
    """
    if not (np.isfinite(motion_ratio) and motion_ratio > 0):
        raise ValueError(f"motion_ratio must be positive and finite, got motion_ratio={motion_ratio!r}")
    load = m / motion_ratio  # the mass whose weight the spring carries
    feasible = measures.feasibility(load, k, tested, shock_length)
    judgement = judge_comfort(a_w)
    return ComfortClaim(grade(feasible, judgement), feasible, judgement, float(measures.static_sag(load, k)))


def grade(feasible, judgement):
    """The rule of :func:`comfort_claim`: the grade from the feasibility and the ISO 2631-1 judgement.

    Parameters
    ----------
    feasible : str
        One of :data:`suspension.measures.FEASIBILITY`.
    judgement : ComfortJudgement
        The ride's judgement (:func:`judge_comfort`).

    Returns
    -------
    str
        One of :data:`COMFORT_CLAIM`.

    Raises
    ------
    ValueError
        If ``feasible`` is not one of :data:`suspension.measures.FEASIBILITY`.

    Examples
    --------
    >>> [grade(f, judge_comfort({"A": 0.1, "B": 0.4})) for f in measures.FEASIBILITY]
    ['contradicted', 'contradicted', 'not applicable at this mass']
    """
    if feasible not in measures.FEASIBILITY:
        raise ValueError(f"feasible must be one of {measures.FEASIBILITY}, got {feasible!r}")
    if feasible == measures.FEASIBILITY[2]:
        return COMFORT_CLAIM[0]
    return COMFORT_CLAIM[2] if judgement.contradicted else COMFORT_CLAIM[1]
