r"""Harmonic base excitation: the road moves the wheel end of the suspension, y = Y sin(wt).

With the mass on a spring and damper whose lower end follows the road,
:math:`m\ddot x + c(\dot x - \dot y) + k(x - y) = 0`, the transfer function from road to mass is

.. math:: H(s) = \frac{X}{Y} = \frac{cs + k}{ms^2 + cs + k},

and the steady-state amplitude ratio at frequency ratio :math:`r = \omega/\omega_n` is the
transmissibility

.. math:: T(r) = \sqrt{\frac{1 + (2\zeta r)^2}{(1 - r^2)^2 + (2\zeta r)^2}},

the same for displacement and for acceleration (both sides are multiplied by :math:`\omega^2`).
It peaks, the resonance the paper's abstract names, at
:math:`r_p = \sqrt{\sqrt{1 + 8\zeta^2} - 1}\,/\,2\zeta`, evaluated as
:math:`r_p^2 = 2 / (\sqrt{1 + 8\zeta^2} + 1)` (multiply the numerator and the denominator by
:math:`\sqrt{1 + 8\zeta^2} + 1`), which does not cancel as :math:`\zeta \to 0`; with
:math:`s = \sqrt{1 + 8\zeta^2}` the height of the peak is
:math:`T(r_p) = (s + 1)/\sqrt{(s - 1)(s + 3)}`, and :math:`s - 1 = 8\zeta^2/(s + 1)`.

A harmonic force :math:`F_0 \sin\omega t` applied to the mass instead (:func:`force_resonance`)
gives the amplitude :math:`F_0/\sqrt{(k - m\omega^2)^2 + (c\omega)^2}`, which peaks at
:math:`\omega = \omega_n\sqrt{1 - 2\zeta^2}` when :math:`\zeta < 1/\sqrt 2`, at
:math:`1/(2\zeta\sqrt{1 - \zeta^2})` times the static deflection :math:`F_0/k`.
"""

import numpy as np

from . import model
from ._validate import check_nonnegative, scalar_parameters

__all__ = ["acceleration_gain", "force_resonance", "resonance", "transfer_function", "transmissibility"]


def _damped_ratio(m, c, k, what):
    """Damping ratio of scalar parameters, refusing c = 0, for which ``what`` is infinite."""
    m, c, k = scalar_parameters(m, c, k)
    if c == 0:
        raise ValueError(f"without damping the {what} is infinite: c must be positive, got c=0.0 N s/m")
    return m, c, k, c / (2 * np.sqrt(m) * np.sqrt(k))


def transfer_function(m, c, k):
    """Numerator and denominator of H(s) = (c s + k) / (m s^2 + c s + k), for scipy.signal.

    Base excitation: the road displacement to the displacement of the mass.

    Parameters
    ----------
    m : float
        Mass (kg), positive.
    c : float
        Damping coefficient (N s/m), non-negative.
    k : float
        Stiffness (N/m), positive.

    Returns
    -------
    num : list of float
        ``[c, k]``.
    den : list of float
        ``[m, c, k]``.

    Raises
    ------
    ValueError
        If ``m``, ``c`` or ``k`` is not a single number in its physical range.

    Examples
    --------
    >>> transfer_function(50.0, 700.0, 3065.0)
    ([700.0, 3065.0], [50.0, 700.0, 3065.0])
    """
    m, c, k = scalar_parameters(m, c, k)
    return [c, k], [m, c, k]


def transmissibility(f, m, c, k):
    """Displacement (and acceleration) transmissibility |X/Y| at frequency ``f`` (Hz).

    Base excitation: the road displacement Y sin(wt) to the displacement of the mass.

    Parameters
    ----------
    f : array_like
        Excitation frequency (Hz), non-negative.
    m, c, k : array_like
        Mass (kg), damping coefficient (N s/m), stiffness (N/m).

    Returns
    -------
    ndarray
        T, dimensionless.

    Raises
    ------
    ValueError
        If ``f`` is negative or not finite, or ``m``, ``c``, ``k`` out of their physical range.

    Examples
    --------
    >>> float(transmissibility(0.0, 50.0, 700.0, 3065.0))
    1.0
    """
    f = check_nonnegative(f, "frequency", "f", "Hz")
    zeta = model.damping_ratio(m, c, k)
    r = 2 * np.pi * f / model.natural_frequency(m, k)
    two_zr = 2 * zeta * r
    return np.sqrt((1 + two_zr**2) / ((1 - r * r) ** 2 + two_zr**2))


def acceleration_gain(f, m, c, k):
    """Body acceleration per unit road displacement, :math:`(2\\pi f)^2 T` ((m/s^2)/m).

    Base excitation, as :func:`transmissibility`.

    Parameters
    ----------
    f : array_like
        Frequency (Hz), non-negative.
    m : float
        Mass (kg), positive.
    c : float
        Damping coefficient (N s/m), non-negative.
    k : float
        Stiffness (N/m), positive.

    Returns
    -------
    ndarray
        The gain in (m/s^2)/m, the shape of ``f``.

    Examples
    --------
    >>> float(acceleration_gain(0.0, 50.0, 700.0, 3065.0))
    0.0
    """
    w = 2 * np.pi * check_nonnegative(f, "frequency", "f", "Hz")
    return w * w * transmissibility(f, m, c, k)


def resonance(m, c, k):
    """Frequency (Hz) and height of the peak of the transmissibility, for base excitation.

    The road moves the lower end of the spring and damper (:func:`transmissibility`); the peak is
    the closed form :math:`r_p^2 = 2/(\\sqrt{1 + 8\\zeta^2} + 1)` at every damping ratio (there is
    a peak at every :math:`\\zeta > 0`). For a force on the mass see :func:`force_resonance`.

    Parameters
    ----------
    m, c, k : float
        Mass (kg, > 0), damping coefficient (N s/m, > 0), stiffness (N/m, > 0).

    Returns
    -------
    f_peak : float
        Frequency of the maximum of T (Hz); it lies below the natural frequency and tends to it as
        the damping vanishes.
    t_peak : float
        The maximum of T, the amplification of the road input at resonance; about
        :math:`1/2\\zeta` for light damping.

    Raises
    ------
    ValueError
        If c = 0 (without damping the peak is infinite), or a parameter is not a single number in
        its physical range.

    Examples
    --------
    >>> f, peak = resonance(640.0, 700.0, 3065.0)
    >>> round(f, 4), round(peak, 3)
    (0.3302, 2.284)
    """
    m, c, k, zeta = _damped_ratio(m, c, k, "transmissibility peak")
    s = np.sqrt(1 + 8 * zeta * zeta)
    s_minus_1 = 8 * zeta * zeta / (s + 1)  # s - 1 without cancellation
    r_peak = np.sqrt(2 / (s + 1))
    f_peak = float(r_peak * np.sqrt(k / m) / (2 * np.pi))
    t_peak = float((s + 1) / np.sqrt(s_minus_1 * (s + 3)))
    return f_peak, t_peak


def force_resonance(m, c, k):
    """Frequency (Hz) and height of the peak of the response to a harmonic force on the mass.

    Force excitation: :math:`F_0 \\sin\\omega t` applied to the mass, whose amplitude is
    :math:`X = F_0/\\sqrt{(k - m\\omega^2)^2 + (c\\omega)^2}` (not the road input of
    :func:`resonance`). It peaks at :math:`\\omega = \\omega_n\\sqrt{1 - 2\\zeta^2}` when
    :math:`\\zeta < 1/\\sqrt 2`; from :math:`\\zeta = 1/\\sqrt 2` on it falls from its static value
    at every frequency, and there is no peak.

    Parameters
    ----------
    m, c, k : float
        Mass (kg, > 0), damping coefficient (N s/m, > 0), stiffness (N/m, > 0).

    Returns
    -------
    f_peak : float
        Frequency of the maximum amplitude (Hz); 0.0 when :math:`\\zeta \\ge 1/\\sqrt 2`.
    amplification : float
        The maximum amplitude as a multiple of the static deflection :math:`F_0/k`,
        :math:`1/(2\\zeta\\sqrt{1 - \\zeta^2})`; 1.0 when :math:`\\zeta \\ge 1/\\sqrt 2`.

    Raises
    ------
    ValueError
        If c = 0 (without damping the peak is infinite), or a parameter is not a single number in
        its physical range.

    Examples
    --------
    >>> f, peak = force_resonance(640.0, 700.0, 3065.0)
    >>> round(f, 4), round(peak, 3)
    (0.3258, 2.066)
    >>> force_resonance(30.0, 700.0, 3065.0)
    (0.0, 1.0)
    """
    m, c, k, zeta = _damped_ratio(m, c, k, "force resonance peak")
    if 2 * zeta * zeta >= 1:
        return 0.0, 1.0
    f_peak = float(np.sqrt(k / m) * np.sqrt(1 - 2 * zeta * zeta) / (2 * np.pi))
    return f_peak, float(1 / (2 * zeta * np.sqrt(1 - zeta * zeta)))
