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
of the velocity (an event): by DOP853, or by the implicit Radau on a stroke so overdamped
(:data:`STIFF_ZETA`) that an explicit method would crawl. There the mass restarts on the other
stroke if the spring force :math:`|kx|` exceeds the friction of that stroke, and otherwise sticks,
at rest, for good.

:func:`half_cycles` gives the same motion in closed form, half cycle by half cycle, without an
integrator: the times of the zeros of the velocity, the positions there, and where the mass sticks.
"""

import dataclasses
import math

import numpy as np
from scipy.integrate import solve_ivp

from ._validate import check_increasing, check_nonnegative, check_positive, scalar

#: The damping ratio of a stroke beyond which it is integrated by Radau, not DOP853: an explicit method's steps are
#: bounded by the fast time m/c, and an overdamped stroke creeps over the slow time c/k, about 4 zeta^2 fast times
#: (zeta = 223, a 50 kg mass on 1 kN/m and 100 kN s/m, took DOP853 over a minute; Radau takes 0.5 s, to 1e-13 m). Radau
#: is given the exact Jacobian of the linear equation.
STIFF_ZETA = 10.0

__all__ = ["STIFF_ZETA", "BilinearResponse", "HalfCycles", "bilinear_response", "count_reversals", "half_cycles"]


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
        Tolerances of the integrator (DOP853, or Radau on a stroke whose damping ratio exceeds
        :data:`STIFF_ZETA`), positive; ``atol`` is scaled by the initial amplitude.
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
        # the exact Jacobian: Radau's finite differences of it failed to converge against a large friction force
        stiff = {"method": "Radau", "jac": [[0.0, 1.0], [-k / m, -c / m]]}
        sol = solve_ivp(
            _rhs(m, c, k, friction_force),
            (start, max(end, start)),
            state,
            **(stiff if c > 2 * STIFF_ZETA * math.sqrt(m * k) else {"method": "DOP853"}),
            events=_velocity_zero(-direction),
            dense_output=True,
            rtol=rtol,
            atol=atol * scale,
        )
        if not sol.success:  # pragma: no cover - DOP853 does not fail on this smooth system
            raise RuntimeError(f"solve_ivp failed: {sol.message}")
        stop = sol.t[-1]
        if sol.status == 1 and stop <= start:
            # the velocity is zero again where the stroke began: the spring exceeds the friction by
            # less than the solver resolves (a knife edge), so the mass stays where it is
            stuck_time, stuck_at = hold(float(state[0]), float(start))
            break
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


@dataclasses.dataclass(frozen=True)
class HalfCycles:  # numpydoc ignore=EX01
    """The result of :func:`half_cycles`: the motion, one half cycle (one stroke) at a time.

    Attributes
    ----------
    starts, ends : ndarray
        When each half cycle starts and ends (s): at a zero of the velocity, or ``inf`` for a
        half cycle that creeps towards its equilibrium without stopping.
    strokes : ndarray
        +1 for a rebound half cycle (the velocity positive), -1 for a compression one.
    x_start, x_end : ndarray
        The displacement (m) at the start and at the end of each half cycle (for one that
        creeps, the equilibrium it tends to).
    reversals : ndarray
        The times (s) at which the mass, at rest, starts the other stroke: every end of a half
        cycle after which the motion goes on.
    outcome : str
        ``"sticks"`` (friction holds the mass at rest for good), ``"creeps"`` (an overdamped
        stroke that never stops), or ``"continues"`` (it still moves at ``until``).
    stuck_time, stuck_at : float or None
        When (s) and where (m) the mass sticks, 0.0 and ``x0`` if it never moves; None unless
        ``outcome`` is ``"sticks"``.
    """

    starts: np.ndarray
    ends: np.ndarray
    strokes: np.ndarray
    x_start: np.ndarray
    x_end: np.ndarray
    reversals: np.ndarray
    outcome: str
    stuck_time: float | None
    stuck_at: float | None

    @property
    def turning_points(self):  # numpydoc ignore=RT01,EX01
        """The displacement (m) at each reversal."""
        return self.x_end[: len(self.reversals)]

    @property
    def swings(self):  # numpydoc ignore=RT01,EX01
        """The swing of each half cycle that ends in a reversal: |x_end - x_start| (m)."""
        n = len(self.reversals)
        return np.abs(self.x_end[:n] - self.x_start[:n])

    def reversals_until(self, time):
        """The number of reversals at or before ``time``.

        Parameters
        ----------
        time : float
            The time (s).

        Returns
        -------
        int
            How many reversals come at or before it.

        Examples
        --------
        >>> half_cycles(640.0, 700.0, 700.0, 3065.0, until=10.0).reversals_until(10.0)  # pi / omega_d = 1.48 s
        6
        """
        return int(np.count_nonzero(self.reversals <= time))


def _stroke(m, c, k, y0, v0):
    """One half cycle of ``m y'' + c y' + k y = 0`` from ``(y0, v0)``: its duration and where it ends.

    The duration is the time of the first zero of the velocity after 0 (``inf`` if there is none:
    an overdamped or critically damped stroke that starts at rest creeps to ``y = 0``).
    """
    wn2 = k / m
    sigma = c / (2 * m)
    zeta = c / (2 * math.sqrt(m * k))
    if zeta < 1:
        wd = math.sqrt(wn2) * math.sqrt((1 - zeta) * (1 + zeta))
        if v0 == 0:  # from rest: half a damped period, and the swing shrinks by the decrement
            return math.pi / wd, -y0 * math.exp(-sigma * math.pi / wd)
        # y'(t) = exp(-sigma t) (v0 cos(wd t) - q sin(wd t)): zero where wd t + phi = pi/2 (mod pi)
        q = (sigma * v0 + wn2 * y0) / wd
        theta = (math.pi / 2 - math.atan2(q, v0)) % math.pi or math.pi
        tau = theta / wd
        b = (v0 + sigma * y0) / wd
        return tau, math.exp(-sigma * tau) * (y0 * math.cos(theta) + b * math.sin(theta))
    if v0 == 0:  # overdamped or critical from rest: the velocity keeps its sign, the mass creeps to 0
        return math.inf, 0.0
    if zeta == 1:
        w = math.sqrt(wn2)
        slope = v0 + w * y0
        tau = v0 / (w * slope) if slope != 0 else -1.0
        if not tau > 0:
            return math.inf, 0.0
        return tau, (y0 + slope * tau) * math.exp(-w * tau)
    mu = math.sqrt(wn2) * math.sqrt((zeta - 1) * (zeta + 1))
    slow, fast = -wn2 / (sigma + mu), -(sigma + mu)
    a = (v0 - fast * y0) / (slow - fast)
    b = (slow * y0 - v0) / (slow - fast)
    ratio = -b * fast / (a * slow) if a != 0 else 0.0
    if not ratio > 1:  # the velocity a r1 exp(r1 t) + b r2 exp(r2 t) has no zero after 0
        return math.inf, 0.0
    tau = math.log(ratio) / (slow - fast)
    return tau, a * math.exp(slow * tau) + b * math.exp(fast * tau)


def half_cycles(m, c_rebound, c_compression, k, x0=0.1, v0=0.0, friction=(0.0, 0.0), until=math.inf, limit=100_000):
    r"""The bilinear motion with Coulomb friction in closed form, one half cycle at a time.

    Between two zeros of the velocity the equation of :mod:`suspension.damper` is linear: on a
    stroke of coefficient :math:`c` and friction :math:`F` it is the free oscillator
    :math:`m\ddot y + c\dot y + ky = 0` in :math:`y = x - e`, about the equilibrium
    :math:`e = -F/k` (rebound) or :math:`+F/k` (compression). Started at rest at :math:`x_s` with
    :math:`\zeta = c / 2\sqrt{mk} < 1`, the half cycle ends at rest after :math:`\pi/\omega_d`, at

    .. math:: x_e = e - (x_s - e) \exp\left(-\pi\zeta / \sqrt{1 - \zeta^2}\right);

    started with a velocity, at the first zero of
    :math:`\dot y = e^{-\sigma t}(v_0\cos\omega_d t - q\sin\omega_d t)`; an overdamped stroke
    that starts at rest never stops, it creeps to :math:`e`. At each rest the mass starts the
    stroke the spring pulls it into if :math:`|kx|` exceeds that stroke's friction, and otherwise
    sticks. No integrator is used: the times and positions are those of the closed form.

    Parameters
    ----------
    m : float
        Mass (kg), positive.
    c_rebound, c_compression : float
        Damping coefficients (N s/m), non-negative, while extending and compressing.
    k : float
        Spring stiffness (N/m), positive.
    x0, v0 : float, optional
        Initial displacement (m, upward) and velocity (m/s).
    friction : pair of float, optional
        ``(F_rebound, F_compression)``, the magnitudes (N, non-negative) of the Coulomb friction.
    until : float, optional
        Start no half cycle after this time (s): without friction the motion reverses without
        end, and ``until`` stops the count.
    limit : int, optional
        The most half cycles computed.

    Returns
    -------
    HalfCycles
        The half cycles, the reversals and how the motion ends.

    Raises
    ------
    ValueError
        If a parameter is out of its physical range.

    Examples
    --------
    >>> h = half_cycles(50.0, 700.0, 335.0, 3065.0, friction=(15.0, 15.0))
    >>> h.outcome, len(h.reversals), round(h.stuck_at * 1e3, 2)
    ('sticks', 1, -4.87)
    >>> half_cycles(43.5, 697.8, 336.2, 3065.8, until=9.0).reversals_until(9.0)  # without friction
    11
    """
    m = scalar(m, "mass", "m", "kg", check=check_positive)
    cr = scalar(c_rebound, "rebound damping coefficient", "c_rebound", "N s/m", check=check_nonnegative)
    cc = scalar(c_compression, "compression damping coefficient", "c_compression", "N s/m", check=check_nonnegative)
    k = scalar(k, "stiffness", "k", "N/m", check=check_positive)
    x, v = scalar(x0, "initial displacement", "x0", "m"), scalar(v0, "initial velocity", "v0", "m/s")
    fr, fc = _friction(friction)
    until = float(until)
    t, rows, reversals = 0.0, [], []
    outcome, stuck_time, stuck_at = "continues", None, None
    while True:
        if v == 0:
            spring = -k * x
            direction = 1 if spring > 0 else -1 if spring < 0 else 0
            if direction == 0 or abs(spring) <= (fr if direction > 0 else fc):
                outcome, stuck_time, stuck_at = "sticks", t, x
                break
        else:
            direction = 1 if v > 0 else -1
        if t > until or len(rows) >= limit:
            break
        if rows:
            reversals.append(t)
        c, force = (cr, fr) if direction > 0 else (cc, fc)
        e = -direction * force / k
        duration, y_end = _stroke(m, c, k, x - e, v)
        rows.append((t, t + duration, direction, x, e + y_end))
        if math.isinf(duration):
            outcome = "creeps"
            break
        t, x, v = t + duration, e + y_end, 0.0
    columns = [np.array(col, dtype=float) for col in zip(*rows, strict=True)] if rows else [np.empty(0)] * 5
    starts, ends, strokes, x_start, x_end = columns
    return HalfCycles(starts, ends, strokes, x_start, x_end, np.array(reversals), outcome, stuck_time, stuck_at)
