r"""The asymmetric (bilinear) damper: one coefficient in rebound, another in compression.

The paper uses the rebound coefficient for all motion. A real damper resists extension (rebound)
more than compression. With :math:`x` measured upward from static equilibrium, the mass moving up
(:math:`\dot x > 0`) extends the suspension, so

.. math::

    m\ddot x + c(\dot x)\,\dot x + F(\dot x) + kx = 0, \qquad
    c(\dot x), F(\dot x) = \begin{cases} c_r, +F_r & \dot x > 0 \ \text{(rebound)} \\
                                         c_c, -F_c & \dot x < 0 \ \text{(compression)} \end{cases}

with an optional Coulomb (seal) friction of magnitude :math:`F_r` or :math:`F_c` opposing the
motion on each stroke. The equation is linear between the instants where the velocity changes
sign: each half cycle is a linear oscillator about the offset equilibrium :math:`-F_r/k` (rebound)
or :math:`+F_c/k` (compression). It is integrated with scipy's ``solve_ivp``, stopping at each zero
of the velocity (an event). There the mass restarts on the other stroke if the spring force
:math:`|kx|` exceeds the friction of that stroke, and otherwise sticks, at rest, for good.
"""

import numpy as np
from scipy.integrate import solve_ivp

from ._validate import check_increasing, check_nonnegative, check_positive, scalar

__all__ = ["BilinearResponse", "bilinear_response", "count_reversals"]


class BilinearResponse(tuple):  # numpydoc ignore=EX01
    """The result of :func:`bilinear_response`: the tuple ``(x, v, switches)``, and more.

    It unpacks as the three-tuple the function always returned, ``x, v, switches = ...``.

    Attributes
    ----------
    x, v : ndarray
        Displacement (m) and velocity (m/s) at the requested times.
    switches : ndarray
        The times (s) at which the velocity changed sign (a reversal; not the final stop).
    turning_points : ndarray
        The displacement (m) at each of ``switches``.
    x0 : float
        The initial displacement (m).
    stuck_time : float or None
        The time (s) at which friction holds the mass at rest for good (the velocity zero after
        which :math:`|kx|` does not exceed the friction of the stroke it would start), 0.0 if it
        never moves, or None if it does not stick within the times asked for.
    stuck_at : float or None
        Where it sticks (m from the static equilibrium), or None.
    """

    def __new__(cls, x, v, switches, turning_points, x0, stuck_time=None, stuck_at=None):
        self = super().__new__(cls, (x, v, switches))
        self.turning_points = np.asarray(turning_points, dtype=float)
        self.x0 = float(x0)
        self.stuck_time = stuck_time
        self.stuck_at = stuck_at
        return self

    @property
    def x(self):  # numpydoc ignore=RT01,EX01
        """Displacement (m) at the times asked for."""
        return self[0]

    @property
    def v(self):  # numpydoc ignore=RT01,EX01
        """Velocity (m/s) at the times asked for."""
        return self[1]

    @property
    def switches(self):  # numpydoc ignore=RT01,EX01
        """The times (s) at which the velocity reverses and the damper changes coefficient."""
        return self[2]

    @property
    def swings(self):  # numpydoc ignore=RT01,EX01
        """The swing of each half cycle that ends in a reversal: |change of x| over it (m)."""
        return np.abs(np.diff(np.concatenate([[self.x0], self.turning_points])))


def _rhs(m, c, k, friction_force):
    def f(_, y):
        return [y[1], -(c * y[1] + k * y[0] + friction_force) / m]

    return f


def _velocity_zero(direction):
    """Event: the velocity crosses zero in the given direction (terminal)."""

    def event(_, y):
        return y[1]

    event.terminal, event.direction = True, direction
    return event


def _friction(friction):
    arr = np.asarray(friction, dtype=object)
    if arr.shape != (2,):
        raise ValueError(
            f"friction must be a pair (F_rebound, F_compression) of forces in N, got friction={friction!r}"
        )
    fr = scalar(arr[0], "rebound friction", "F_rebound", "N", check=check_nonnegative)
    fc = scalar(arr[1], "compression friction", "F_compression", "N", check=check_nonnegative)
    return fr, fc


def bilinear_response(t, m, c_rebound, c_compression, k, x0=0.1, v0=0.0, rtol=1e-11, atol=1e-14, friction=(0.0, 0.0)):
    """Free response with a bilinear damper and Coulomb friction, by ``solve_ivp`` with events at zero velocity.

    Parameters
    ----------
    t : array_like
        Increasing times (s) at which to return the state, at or after 0; the motion starts at
        t = 0 whatever the first time, and the grid may be sparser than the half cycles.
    m : float
        Mass (kg), positive.
    c_rebound, c_compression : float
        Damping coefficients (N s/m), non-negative, while extending (velocity > 0) and compressing
        (< 0). Zero gives an undamped stroke.
    k : float
        Spring stiffness (N/m), positive.
    x0, v0 : float, optional
        Initial displacement (m, upward) and velocity (m/s).
    rtol, atol : float, optional
        Tolerances of the integrator (DOP853), positive; ``atol`` is scaled by the initial
        amplitude.
    friction : pair of float, optional
        ``(F_rebound, F_compression)``, the magnitudes (N, non-negative) of a Coulomb friction
        opposing the motion on each stroke; none by default. At rest the mass sticks when
        :math:`|kx|` does not exceed the friction of the stroke it would start.

    Returns
    -------
    BilinearResponse
        Unpacks as ``x, v, switches``: displacement (m) and velocity (m/s) at ``t``, and the
        times (s) at which the velocity changed sign. Its attributes ``stuck_time`` and
        ``stuck_at`` give when and where friction holds the mass (None if it does not), and
        ``turning_points`` the displacement at each switch.

    Raises
    ------
    ValueError
        If a parameter is out of its physical range, or ``t`` is not increasing and >= 0.

    Examples
    --------
    >>> x, v, switches = bilinear_response([0.0, 1.0], 50.0, 700.0, 335.0, 3065.0)
    >>> float(x[0]), len(switches) > 0
    (0.1, True)
    >>> result = bilinear_response([0.0, 5.0], 50.0, 700.0, 335.0, 3065.0, friction=(15.0, 15.0))
    >>> round(result.stuck_at * 1e3, 2), result.stuck_time < 5.0
    (-4.87, True)
    """
    m = scalar(m, "mass", "m", "kg", check=check_positive)
    cr = scalar(c_rebound, "rebound damping coefficient", "c_rebound", "N s/m", check=check_nonnegative)
    cc = scalar(c_compression, "compression damping coefficient", "c_compression", "N s/m", check=check_nonnegative)
    k = scalar(k, "stiffness", "k", "N/m", check=check_positive)
    x0 = scalar(x0, "initial displacement", "x0", "m")
    v0 = scalar(v0, "initial velocity", "v0", "m/s")
    rtol = scalar(rtol, "relative tolerance", "rtol", check=check_positive)
    atol = scalar(atol, "absolute tolerance", "atol", check=check_positive)
    fr, fc = _friction(friction)
    t = check_increasing(check_nonnegative(t, "time", "t", "s"), "time", "t", "s")

    x, v = np.empty_like(t), np.empty_like(t)
    state, start, switches, turning = np.array([x0, v0]), 0.0, [], []
    done = np.zeros(t.shape, bool)
    end = float(t[-1])
    scale = abs(x0) + abs(v0) * np.sqrt(m / k)
    stuck_time = stuck_at = None

    def hold(position, when):
        x[~done], v[~done] = position, 0.0
        return when, position

    while True:
        if state[1] != 0:
            direction = np.sign(state[1])
        else:  # at rest: the spring starts the stroke it pulls towards, unless friction holds it
            spring = -k * state[0]
            direction = np.sign(spring)
            if direction == 0 or abs(spring) <= (fr if direction > 0 else fc):
                stuck_time, stuck_at = hold(float(state[0]), float(start))
                break
        c, friction_force = (cr, fr) if direction > 0 else (cc, -fc)
        sol = solve_ivp(
            _rhs(m, c, k, friction_force),
            (start, max(end, start)),
            state,
            method="DOP853",
            events=_velocity_zero(-direction),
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
        state = np.array([sol.y_events[0][0][0], 0.0])
        start = stop
        if fr == fc == 0 and abs(state[0]) <= 1e-15 * scale:  # decayed to rounding level
            switches.append(stop)
            turning.append(state[0])
            x[~done], v[~done] = 0.0, 0.0
            break
        spring = -k * state[0]
        if spring != 0 and abs(spring) > (fr if spring > 0 else fc):  # it moves on: a reversal
            switches.append(stop)
            turning.append(state[0])
    return BilinearResponse(x, v, np.array(switches), turning, x0, stuck_time, stuck_at)


def count_reversals(response, threshold):
    """Number of velocity reversals after a half cycle whose swing exceeds ``threshold``.

    The swing of a half cycle is the change of the displacement over it, from the start (or the
    previous reversal) to the reversal; reversals after swings of rounding size, or far below what
    could be measured, are not counted.

    Parameters
    ----------
    response : BilinearResponse
        As returned by :func:`bilinear_response`.
    threshold : float
        The smallest swing counted (m), non-negative.

    Returns
    -------
    int
        The number of reversals counted.

    Raises
    ------
    ValueError
        If ``threshold`` is negative or not a single finite number.
    TypeError
        If ``response`` is not a :class:`BilinearResponse`.

    Examples
    --------
    >>> result = bilinear_response([0.0, 5.0], 50.0, 700.0, 335.0, 3065.0)
    >>> count_reversals(result, 1e-4) < len(result.switches)
    True
    """
    if not isinstance(response, BilinearResponse):
        raise TypeError(f"response must be the result of bilinear_response, got {type(response).__name__}")
    threshold = scalar(threshold, "reversal threshold", "threshold", "m", check=check_nonnegative)
    return int(np.count_nonzero(response.swings > threshold))
