r"""Harmonic base excitation: the road moves the wheel end of the suspension, y = Y sin(wt).

With the mass on a spring and damper whose lower end follows the road,
:math:`m\ddot x + c(\dot x - \dot y) + k(x - y) = 0`, the transfer function from road to mass is

.. math:: H(s) = \frac{X}{Y} = \frac{cs + k}{ms^2 + cs + k},

and the steady-state amplitude ratio at frequency ratio :math:`r = \omega/\omega_n` is the
transmissibility

.. math:: T(r) = \sqrt{\frac{1 + (2\zeta r)^2}{(1 - r^2)^2 + (2\zeta r)^2}},

the same for displacement and for acceleration (both sides are multiplied by :math:`\omega^2`).
It peaks, the resonance the paper's abstract names, at
:math:`r_p = \sqrt{\sqrt{1 + 8\zeta^2} - 1}\,/\,2\zeta`.
"""

import numpy as np

from . import model
from ._validate import check_nonnegative

__all__ = ["acceleration_gain", "resonance", "transfer_function", "transmissibility"]


def transfer_function(m, c, k):
    """Numerator and denominator of H(s) = (c s + k) / (m s^2 + c s + k), for scipy.signal.

    Examples
    --------
    >>> transfer_function(50.0, 700.0, 3065.0)
    ([700.0, 3065.0], [50.0, 700.0, 3065.0])
    """
    m, c, k = model._params(m, c, k)
    return [float(c), float(k)], [float(m), float(c), float(k)]


def transmissibility(f, m, c, k):
    """Displacement (and acceleration) transmissibility |X/Y| at frequency ``f`` (Hz).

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

    Examples
    --------
    >>> float(acceleration_gain(0.0, 50.0, 700.0, 3065.0))
    0.0
    """
    w = 2 * np.pi * check_nonnegative(f, "frequency", "f", "Hz")
    return w * w * transmissibility(f, m, c, k)


def resonance(m, c, k):
    """Frequency (Hz) and height of the peak of the transmissibility.

    Returns
    -------
    f_peak : float
        Frequency of the maximum of T (Hz); it lies below the natural frequency and tends to it as
        the damping vanishes.
    t_peak : float
        The maximum of T, the amplification of the road input at resonance.

    Raises
    ------
    ValueError
        If c = 0: without damping the peak is infinite.

    Examples
    --------
    >>> f, peak = resonance(640.0, 700.0, 3065.0)
    >>> round(f, 4), round(peak, 3)
    (0.3302, 2.284)
    """
    zeta = float(model.damping_ratio(m, c, k))
    if zeta == 0:
        raise ValueError("without damping (c = 0) the transmissibility peak is infinite")
    r_peak = np.sqrt(np.sqrt(1 + 8 * zeta * zeta) - 1) / (2 * zeta)
    f_peak = float(r_peak * model.natural_frequency(m, k) / (2 * np.pi))
    return f_peak, float(transmissibility(f_peak, m, c, k))
