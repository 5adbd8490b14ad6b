r"""The asymmetric (bilinear) damper: one coefficient in rebound, another in compression.

The paper uses the rebound coefficient for all motion. A real damper resists extension (rebound)
more than compression. With :math:`x` measured upward from static equilibrium, the mass moving up
(:math:`\dot x > 0`) extends the suspension, so

.. math::

    m\ddot x + c(\dot x)\,\dot x + kx = 0, \qquad
    c(\dot x) = \begin{cases} c_r & \dot x > 0 \ \text{(rebound)} \\
                               c_c & \dot x < 0 \ \text{(compression)} \end{cases}

The equation is linear between the instants where the velocity changes sign; it is integrated
with scipy's ``solve_ivp``, stopping at each zero of the velocity (an event) and restarting with
the other coefficient.
"""

import numpy as np
from scipy.integrate import solve_ivp

from ._validate import check_finite, check_nonnegative, check_positive

__all__ = ["bilinear_response"]


def _rhs(m, c, k):
    def f(_, y):
        return [y[1], -(c * y[1] + k * y[0]) / m]

    return f


def _velocity_zero(direction):
    """Event: the velocity crosses zero in the given direction (terminal)."""

    def event(_, y):
        return y[1]

    event.terminal, event.direction = True, direction
    return event


def bilinear_response(t, m, c_rebound, c_compression, k, x0=0.1, v0=0.0, rtol=1e-11, atol=1e-14):
    """Free response with a bilinear damper, by ``solve_ivp`` with events at zero velocity.

    Parameters
    ----------
    t : array_like
        Increasing times (s) at which to return the state, starting at or after 0.
    m : float
        Mass (kg), positive.
    c_rebound, c_compression : float
        Damping coefficients (N s/m) while extending (velocity > 0) and compressing (< 0).
    k : float
        Spring stiffness (N/m), positive.
    x0, v0 : float, optional
        Initial displacement (m, upward) and velocity (m/s).
    rtol, atol : float, optional
        Tolerances of the integrator (DOP853); ``atol`` is scaled by the initial amplitude.

    Returns
    -------
    x, v : ndarray
        Displacement (m) and velocity (m/s) at ``t``.
    switches : ndarray
        The times (s) at which the velocity changed sign.

    Raises
    ------
    ValueError
        If a parameter is out of its physical range, or ``t`` is not increasing and >= 0.

    Examples
    --------
    >>> x, v, switches = bilinear_response([0.0, 1.0], 50.0, 700.0, 335.0, 3065.0)
    >>> float(x[0]), len(switches) > 0
    (0.1, True)
    """
    m = float(check_positive(m, "mass", "m", "kg"))
    cr = float(check_nonnegative(c_rebound, "rebound damping coefficient", "c_rebound", "N s/m"))
    cc = float(check_nonnegative(c_compression, "compression damping coefficient", "c_compression", "N s/m"))
    k = float(check_positive(k, "stiffness", "k", "N/m"))
    x0 = float(check_finite(x0, "initial displacement", "x0", "m"))
    v0 = float(check_finite(v0, "initial velocity", "v0", "m/s"))
    t = np.atleast_1d(check_nonnegative(t, "time", "t", "s")).astype(float)
    if t.ndim != 1 or np.any(np.diff(t) <= 0):
        raise ValueError("times t must be a 1-D array of increasing values")
    scale = abs(x0) + abs(v0) * np.sqrt(m / k)
    if scale == 0:
        return np.zeros_like(t), np.zeros_like(t), np.array([])

    x, v = np.empty_like(t), np.empty_like(t)
    state, start, switches = np.array([x0, v0]), 0.0, []
    done = np.zeros(t.shape, bool)
    end = float(t[-1])
    while True:
        # direction of the coming motion: the sign of v, or of the acceleration when at rest
        direction = np.sign(state[1]) or np.sign(-k * state[0])
        if direction == 0:  # at rest in equilibrium: stays there
            x[~done], v[~done] = 0.0, 0.0
            break
        c = cr if direction > 0 else cc
        event = _velocity_zero(-direction)
        sol = solve_ivp(
            _rhs(m, c, k),
            (start, end),
            state,
            method="DOP853",
            events=event,
            dense_output=True,
            rtol=rtol,
            atol=atol * scale,
        )
        if not sol.success:  # pragma: no cover - DOP853 does not fail on this smooth system
            raise RuntimeError(f"solve_ivp failed: {sol.message}")
        stop = sol.t[-1]
        here = ~done & (t <= stop)
        if np.any(here):  # a half cycle may fall between two times of a sparse grid
            x[here], v[here] = sol.sol(t[here])
        done |= here
        if sol.status != 1 or stop >= end:
            break
        switches.append(stop)
        state = np.array([sol.y_events[0][0][0], 0.0])
        start = stop
        if abs(state[0]) <= 1e-15 * scale:  # decayed to rounding level
            x[~done], v[~done] = 0.0, 0.0
            break
    return x, v, np.array(switches)
