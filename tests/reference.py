"""Independent high-precision reference for the free response.

Evaluates the solution of m x'' + c x' + k x = 0 with mpmath at 60 significant
digits, from the characteristic roots, in the form a textbook gives it:

    x(t) = (x0 (l2 e^{l1 t} - l1 e^{l2 t}) + v0 (e^{l2 t} - e^{l1 t})) / (l2 - l1)

(the exactly critical case, c^2 = 4mk evaluated exactly, by its own limit).
The float inputs are converted to mpmath exactly, so the reference is the true
solution for the very doubles that the code under test receives. Nothing here
imports :mod:`suspension`.
"""

import mpmath
import numpy as np

DIGITS = 60


def _exact(value):
    return mpmath.mpf(float(value))


def response(t, m, c, k, x0, v0, velocity=False):
    """Reference x(t) (or x'(t) with ``velocity=True``) for scalar parameters, as float64."""
    with mpmath.workdps(DIGITS):
        m, c, k, x0, v0 = (_exact(v) for v in (m, c, k, x0, v0))
        disc = c * c - 4 * m * k  # exact: 60 digits hold the product of two doubles
        out = []
        if disc == 0:
            a = c / (2 * m)
            for ti in np.ravel(t):
                ti = _exact(ti)
                e = mpmath.exp(-a * ti)
                if velocity:
                    out.append(e * (v0 - (a * v0 + k / m * x0) * ti))
                else:
                    out.append(e * (x0 + (v0 + a * x0) * ti))
        else:
            root = mpmath.sqrt(mpmath.mpc(disc))
            l1 = (-c - root) / (2 * m)
            l2 = (-c + root) / (2 * m)
            for ti in np.ravel(t):
                ti = _exact(ti)
                e1, e2 = mpmath.exp(l1 * ti), mpmath.exp(l2 * ti)
                if velocity:
                    val = (x0 * l1 * l2 * (e1 - e2) + v0 * (l2 * e2 - l1 * e1)) / (l2 - l1)
                else:
                    val = (x0 * (l2 * e1 - l1 * e2) + v0 * (e2 - e1)) / (l2 - l1)
                out.append(val.real)
        return np.array([float(v) for v in out]).reshape(np.shape(t))


def relative_error(value, reference):
    """max |value - reference| / max |reference|, the accuracy measure of the tests."""
    value, reference = np.asarray(value, float), np.asarray(reference, float)
    scale = np.max(np.abs(reference))
    return float(np.max(np.abs(value - reference)) / scale)
