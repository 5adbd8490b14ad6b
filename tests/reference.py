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


def local_scale(t, m, c, k, x0, v0, velocity=False):
    """A bound on the solution at each time, its local scale: the error is measured against it.

    With a = c/2m, D = a^2 - k/m and the slow decay rate sigma = a - sqrt(D) (overdamped) or a
    (otherwise), every regime obeys e^{-at} |C(t)| <= e^{-sigma t} and
    e^{-at} |S(t)| <= e^{-sigma t} min(t, 1/sqrt|D|) (C = cos, 1, cosh; S = sin(wt)/w, t,
    sinh(st)/s), so

        |x(t)| <= e^{-sigma t} (|x0| + (|v0| + a |x0|) min(t, 1/sqrt|D|))
        |x'(t)| <= e^{-sigma t} (|v0| + (a |v0| + k/m |x0|) min(t, 1/sqrt|D|)),

    bounds that the oscillation touches at its peaks and that decay as the solution does, so an
    error in the tail counts as much as one at the start. Evaluated with mpmath, as float64.
    """
    with mpmath.workdps(DIGITS):
        m, c, k, x0, v0 = (_exact(v) for v in (m, c, k, x0, v0))
        a = c / (2 * m)
        wn2 = k / m
        disc = a * a - wn2
        root = mpmath.sqrt(abs(disc))
        sigma = wn2 / (a + root) if disc > 0 else a
        if velocity:
            p, q = abs(v0), a * abs(v0) + wn2 * abs(x0)
        else:
            p, q = abs(x0), abs(v0) + a * abs(x0)
        out = []
        for ti in np.ravel(t):
            ti = _exact(ti)
            reach = ti if root == 0 else min(ti, 1 / root)
            out.append(float(mpmath.exp(-sigma * ti) * (p + q * reach)))
        return np.array(out).reshape(np.shape(t))


def pointwise_error(value, reference, scale):
    """max_i |value_i - reference_i| / scale_i, the error at each time against the local scale.

    The scale is floored at 1e-30 of its maximum, for the instants where it vanishes (the velocity
    at t = 0 after a release from rest); the tails of the tests' cases, 40 time constants long,
    stay above e^-40 = 4e-18 of the maximum, far above the floor.
    """
    value, reference, scale = (np.asarray(v, float) for v in (value, reference, scale))
    scale = np.maximum(scale, 1e-30 * np.max(scale))
    return float(np.max(np.abs(value - reference) / scale))


def relative_error(value, reference):
    """max |value - reference| / max |reference|, the accuracy measure of the tests."""
    value, reference = np.asarray(value, float), np.asarray(reference, float)
    scale = np.max(np.abs(reference))
    return float(np.max(np.abs(value - reference)) / scale)
