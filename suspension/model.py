r"""The single-degree-of-freedom suspension model of Rusianto (2023).

The model is the free vibration of a mass on a spring and a viscous damper,

.. math:: m \ddot x + c \dot x + k x = 0, \qquad x(0) = x_0, \quad \dot x(0) = v_0,

eq. (7) of the paper, with ``x`` measured from the static equilibrium position
(so the weight does not appear). All functions take SI units (kg, N s/m, N/m,
m, m/s, s) and broadcast their arguments against each other in the usual numpy
way: parameters of shape ``(P, 1)`` against times of shape ``(N,)`` give
results of shape ``(P, N)``.

Notation used throughout:

* :math:`a = c / 2m`, the decay rate of the envelope (1/s);
* :math:`\omega_n = \sqrt{k/m}`, the undamped natural frequency (rad/s);
* :math:`\zeta = c / 2\sqrt{mk}`, the damping ratio;
* :math:`D = a^2 - \omega_n^2 = (c^2 - 4mk) / 4m^2`, whose sign decides the regime.
"""

import numpy as np

from ._validate import check_finite, check_nonnegative, check_positive

__all__ = [
    "characteristic_roots",
    "critical_damping",
    "critical_mass",
    "damped_frequency",
    "damping_ratio",
    "decay_envelope",
    "free_response",
    "free_velocity",
    "mass_for_damping_ratio",
    "natural_frequency",
    "regime",
]

#: Below this value of :math:`|D|\,t_{max}^2` the response is evaluated by the
#: critical-damping formula; the terms it leaves out are of relative size
#: :math:`|D| t^2 / 2`, below one rounding error of a double.
_SEAM = 2.0**-53


def _mass(m):
    return check_positive(m, "mass", "m", "kg")


def _stiffness(k):
    return check_positive(k, "stiffness", "k", "N/m")


def _damping(c):
    return check_nonnegative(c, "damping coefficient", "c", "N s/m")


def _params(m, c, k):
    return _mass(m), _damping(c), _stiffness(k)


def _state_and_time(t, x0, v0):
    return (
        check_nonnegative(t, "time", "t", "s"),
        check_finite(x0, "initial displacement", "x0", "m"),
        check_finite(v0, "initial velocity", "v0", "m/s"),
    )


def natural_frequency(m, k):
    r"""Undamped natural frequency :math:`\omega_n = \sqrt{k/m}`.

    Parameters
    ----------
    m : array_like
        Mass (kg), positive.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    ndarray
        :math:`\omega_n` in rad/s.

    Raises
    ------
    ValueError
        If ``m`` or ``k`` is not positive and finite.

    Examples
    --------
    >>> float(natural_frequency(50.0, 3065.0))
    7.829431652425353
    """
    m, k = _mass(m), _stiffness(k)
    return np.sqrt(k / m)


def critical_damping(m, k):
    r"""Critical damping coefficient :math:`c_c = 2\sqrt{mk}`.

    The damping at which the characteristic roots of eq. (8) coincide.

    Parameters
    ----------
    m : array_like
        Mass (kg), positive.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    ndarray
        :math:`c_c` in N s/m.

    Raises
    ------
    ValueError
        If ``m`` or ``k`` is not positive and finite.

    Examples
    --------
    >>> float(critical_damping(40.0, 3065.0))
    700.2856560004639
    """
    m, k = _mass(m), _stiffness(k)
    return 2.0 * np.sqrt(m) * np.sqrt(k)


def damping_ratio(m, c, k):
    r"""Damping ratio :math:`\zeta = c / c_c = c / 2\sqrt{mk}`, eq. (11).

    Parameters
    ----------
    m : array_like
        Mass (kg), positive.
    c : array_like
        Damping coefficient (N s/m), non-negative.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    ndarray
        :math:`\zeta`, dimensionless.

    Raises
    ------
    ValueError
        If ``m`` or ``k`` is not positive and finite, or ``c`` is negative or not finite.

    Examples
    --------
    >>> round(float(damping_ratio(40.0, 700.0, 3065.0)), 5)
    0.99959
    """
    m, c, k = _params(m, c, k)
    return c / (2.0 * np.sqrt(m) * np.sqrt(k))


def critical_mass(c, k):
    r"""Mass that makes the system critically damped, :math:`m = c^2 / 4k`.

    Solves :math:`c = 2\sqrt{mk}` for ``m``.

    Parameters
    ----------
    c : array_like
        Damping coefficient (N s/m), positive.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    ndarray
        The critical mass in kg.

    Raises
    ------
    ValueError
        If ``c`` or ``k`` is not positive and finite (with ``c = 0`` no positive
        mass is critically damped).

    Examples
    --------
    >>> round(float(critical_mass(700.0, 3065.0)), 3)
    39.967
    """
    c = check_positive(c, "damping coefficient", "c", "N s/m")
    k = _stiffness(k)
    return c * c / (4.0 * k)


def mass_for_damping_ratio(zeta, c, k):
    r"""Mass that gives the damping ratio ``zeta``, :math:`m = c^2 / (4 k \zeta^2)`.

    Solves eq. (11) for ``m``.

    Parameters
    ----------
    zeta : array_like
        Damping ratio, positive.
    c : array_like
        Damping coefficient (N s/m), positive.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    ndarray
        The mass in kg.

    Raises
    ------
    ValueError
        If ``zeta``, ``c`` or ``k`` is not positive and finite.

    Examples
    --------
    >>> round(float(mass_for_damping_ratio(0.25, 700.0, 3065.0)), 2)
    639.48
    """
    zeta = check_positive(zeta, "damping ratio", "zeta")
    c = check_positive(c, "damping coefficient", "c", "N s/m")
    k = _stiffness(k)
    return (c / zeta) ** 2 / (4.0 * k)


def _decay_and_discriminant(m, c, k):
    """Return a = c/2m, omega_n^2 = k/m and D = a^2 - omega_n^2."""
    a = c / (2.0 * m)
    wn2 = k / m
    return a, wn2, a * a - wn2


def damped_frequency(m, c, k):
    r"""Damped natural frequency :math:`\omega_d = \sqrt{4mk - c^2} / 2m`.

    The imaginary part of the characteristic roots (erratum 3 of the paper);
    zero where :math:`\zeta \ge 1`, where the motion does not oscillate.

    Parameters
    ----------
    m : array_like
        Mass (kg), positive.
    c : array_like
        Damping coefficient (N s/m), non-negative.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    ndarray
        :math:`\omega_d` in rad/s.

    Raises
    ------
    ValueError
        If ``m`` or ``k`` is not positive and finite, or ``c`` is negative or not finite.

    Examples
    --------
    >>> round(float(damped_frequency(50.0, 700.0, 3065.0)), 4)
    3.5071
    >>> float(damped_frequency(30.0, 700.0, 3065.0))
    0.0
    """
    m, c, k = _params(m, c, k)
    _, _, d = _decay_and_discriminant(m, c, k)
    return np.sqrt(np.maximum(-d, 0.0))


def characteristic_roots(m, c, k):
    r"""Compute the roots of the characteristic equation :math:`m\lambda^2 + c\lambda + k = 0`, eq. (8).

    .. math:: \lambda_{1,2} = \frac{-c \pm \sqrt{c^2 - 4mk}}{2m}

    The order is the paper's, eq. (8) and its 30 kg roots "-5.84 and -17.49": :math:`\lambda_1`
    takes the + sign. For :math:`c^2 > 4mk` both roots are real and :math:`\lambda_1` is the
    slow (less negative) one, computed as :math:`\lambda_1 = -\omega_n^2 / (a + \sqrt{D})`, which
    avoids the cancellation of the textbook formula at large damping; :math:`\lambda_2 = -(a +
    \sqrt{D})` is the fast one. For :math:`c^2 < 4mk` the roots are :math:`-a \pm i\omega_d`,
    :math:`\lambda_1` the one with the positive imaginary part.

    Parameters
    ----------
    m : array_like
        Mass (kg), positive.
    c : array_like
        Damping coefficient (N s/m), non-negative.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    l1 : ndarray of complex
        The first root, in 1/s: the slow one when both are real, else :math:`-a + i\omega_d`.
    l2 : ndarray of complex
        The second root, in 1/s: the fast one, or :math:`-a - i\omega_d`.

    Raises
    ------
    ValueError
        If ``m`` or ``k`` is not positive and finite, or ``c`` is negative or not finite.

    Examples
    --------
    >>> l1, l2 = characteristic_roots(30.0, 700.0, 3065.0)
    >>> round(float(l1.real), 4), round(float(l2.real), 3)
    (-5.8405, -17.493)
    >>> l1, l2 = characteristic_roots(50.0, 700.0, 3065.0)
    >>> complex(l1.round(4)), complex(l2.round(4))
    ((-7+3.5071j), (-7-3.5071j))
    """
    m, c, k = _params(m, c, k)
    a, wn2, d = _decay_and_discriminant(m, c, k)
    over = d > 0
    s = np.sqrt(np.where(over, d, 0.0))
    w = np.sqrt(np.where(over, 0.0, -d))
    fast = -(a + s)
    with np.errstate(divide="ignore", invalid="ignore"):
        slow = np.where(over, -wn2 / np.where(over, a + s, 1.0), -a)
    l1 = slow + 1j * w
    l2 = np.where(over, fast, -a) - 1j * w
    return l1, l2


def regime(m, c, k):
    """Damping regime from the sign of :math:`c^2 - 4mk`.

    Parameters
    ----------
    m : array_like
        Mass (kg), positive.
    c : array_like
        Damping coefficient (N s/m), non-negative.
    k : array_like
        Spring stiffness (N/m), positive.

    Returns
    -------
    str or ndarray of str
        ``'overdamped'`` (:math:`c^2 > 4mk`), ``'critical'`` (equal) or
        ``'underdamped'`` (:math:`c^2 < 4mk`); a string for scalar input, an
        array of strings otherwise. The sign is that of the expression
        evaluated in double precision.

    Raises
    ------
    ValueError
        If ``m`` or ``k`` is not positive and finite, or ``c`` is negative or not finite.

    Examples
    --------
    >>> regime(30.0, 700.0, 3065.0), regime(40.0, 700.0, 3065.0)
    ('overdamped', 'underdamped')
    >>> regime(40.0, 700.0, 3062.5)
    'critical'
    """
    m, c, k = _params(m, c, k)
    sign = np.sign(c * c - 4.0 * m * k).astype(int)
    names = np.array(["underdamped", "critical", "overdamped"])
    out = names[sign + 1]
    return str(out) if out.ndim == 0 else out


def _coefficients(m, c, k, x0, v0, tmax, velocity):
    """Per-parameter coefficients of the three evaluation branches.

    Returns ``(a, wn2, root, branch, p0, q)``: the decay rate, omega_n^2,
    sqrt(|D|), the branch (0 underdamped, 1 near-critical, 2 overdamped), the
    value at t = 0 (x0, or v0 for the velocity) and the coefficient of the
    second basis function of the branch.
    """
    a, wn2, d = _decay_and_discriminant(m, c, k)
    if velocity:
        # x' = e^{-at} [v0 C(t) - (a v0 + wn^2 x0) S(t)]
        p0, r = v0, -(a * v0 + wn2 * x0)
    else:
        # x = e^{-at} [x0 C(t) + (v0 + a x0) S(t)]
        p0, r = x0, v0 + a * x0
    # C = cos(wt), cosh(st) or 1, S = sin(wt)/w, sinh(st)/s or t: the three regimes.
    near = np.abs(d) * (tmax * tmax) <= _SEAM
    branch = np.where(near, 1, np.where(d > 0, 2, 0))
    root = np.sqrt(np.abs(d))
    safe = np.where(near, 1.0, root)
    # underdamped: x = e^{-at} (p0 cos wt + (r / w) sin wt)
    # near-critical: x = e^{-at} (p0 + r t)
    # overdamped: x = e^{l1 t} (p0 + (p0/2 - r/(2s)) expm1(-2 s t)), l1 the slow root
    q = np.where(near, r, np.where(d > 0, 0.5 * p0 - r / (2.0 * safe), r / safe))
    return a, wn2, root, branch, p0, q


def _evaluate(t, a, wn2, root, p0, q, branch):
    """Evaluate one branch (``branch`` is a Python int) on broadcast arrays."""
    if branch == 0:
        wt = root * t
        return np.exp(-a * t) * (p0 * np.cos(wt) + q * np.sin(wt))
    if branch == 1:
        return np.exp(-a * t) * (p0 + q * t)
    slow = -wn2 / (a + root)
    return np.exp(slow * t) * (p0 + q * np.expm1((-2.0 * root) * t))


def _response(t, m, c, k, x0, v0, velocity):
    m, c, k = _params(m, c, k)
    t, x0, v0 = _state_and_time(t, x0, v0)
    m, c, k, x0, v0 = np.broadcast_arrays(m, c, k, x0, v0)
    shape = np.broadcast_shapes(m.shape, t.shape)
    if t.size == 0 or m.size == 0:
        return np.zeros(shape)
    tmax = float(np.max(t))
    a, wn2, root, branch, p0, q = _coefficients(m, c, k, x0, v0, tmax, velocity)
    coeffs = (a, wn2, root, p0, q)
    present = np.unique(branch)
    if present.size == 1:
        return np.broadcast_to(_evaluate(t, *coeffs, int(present[0])), shape).copy()

    # Mixed regimes: evaluate each branch only where it applies.
    ndim = len(shape)
    pshape = (1,) * (ndim - branch.ndim) + branch.shape
    tshape = (1,) * (ndim - t.ndim) + t.shape
    split = next((i for i in range(ndim + 1) if all(n == 1 for n in pshape[i:])), ndim)
    if all(n == 1 for n in tshape[:split]):
        # Parameters vary only over the leading axes, time only over the
        # trailing ones: select whole rows of parameters.
        rows = int(np.prod(shape[:split]))
        out = np.empty((rows, int(np.prod(shape[split:]))))
        tt = t.reshape(-1)
        flat = [np.broadcast_to(v.reshape(pshape), pshape).reshape(rows, -1)[:, :1] for v in (branch, *coeffs)]
        for b in present:
            sel = flat[0][:, 0] == b
            out[sel] = _evaluate(tt, *(v[sel] for v in flat[1:]), int(b))
        return out.reshape(shape)
    # General broadcasting: select single elements.
    out = np.empty(shape)
    full = np.broadcast_arrays(t, branch, *coeffs)
    for b in present:
        sel = full[1] == b
        out[sel] = _evaluate(full[0][sel], *(v[sel] for v in full[2:]), int(b))
    return out


def free_response(t, m, c, k, x0=0.1, v0=0.0):
    r"""Displacement :math:`x(t)` of the free vibration, the exact solution of eq. (7).

    .. math::

        x(t) = e^{-at}\left[x_0\,C(t) + (v_0 + a x_0)\,S(t)\right]

    with :math:`C = \cos\omega_d t,\ 1,\ \cosh st` and
    :math:`S = \sin(\omega_d t)/\omega_d,\ t,\ \sinh(st)/s` for the
    underdamped, critical and overdamped regimes (:math:`s = \sqrt{D}`).

    The overdamped case is evaluated as
    :math:`e^{\lambda_1 t}\,[x_0 + B\,\mathrm{expm1}(-2st)]` (:math:`\lambda_1` the slow root),
    :math:`B = x_0/2 - (v_0 + a x_0)/2s`, which neither overflows (no cosh or
    sinh) nor loses accuracy near critical damping or at large damping ratios;
    where :math:`|D|\,t_{max}^2` is below one rounding error the critical formula
    is exact to double precision and is used instead.

    Parameters
    ----------
    t : array_like
        Times (s), finite and non-negative.
    m : array_like
        Mass (kg), positive.
    c : array_like
        Damping coefficient (N s/m), non-negative; 0 is the undamped case.
    k : array_like
        Spring stiffness (N/m), positive.
    x0 : array_like, optional
        Initial displacement (m). The paper's value, 0.1 m, is the default.
    v0 : array_like, optional
        Initial velocity (m/s). The paper's value, 0, is the default.

    Returns
    -------
    ndarray
        :math:`x(t)` in m, of the broadcast shape of all arguments.

    Raises
    ------
    ValueError
        If a parameter is out of its physical range or not finite, or a time is
        negative or not finite.

    Examples
    --------
    >>> float(free_response(0.0, 50.0, 700.0, 3065.0))
    0.1
    >>> x = free_response([0.0, 0.5, 1.0], [[30.0], [50.0]], 700.0, 3065.0)
    >>> x.shape
    (2, 3)
    >>> round(float(x[0, 1]), 6)  # 0.15012 e^{-5.8405 t} - 0.050123 e^{-17.493 t}
    0.008087
    """
    return _response(t, m, c, k, x0, v0, velocity=False)


def free_velocity(t, m, c, k, x0=0.1, v0=0.0):
    r"""Velocity :math:`\dot x(t)` of the free vibration, the derivative of :func:`free_response`.

    .. math::

        \dot x(t) = e^{-at}\left[v_0\,C(t) - (a v_0 + \omega_n^2 x_0)\,S(t)\right]

    with the same :math:`C`, :math:`S` and evaluation strategy as
    :func:`free_response`.

    Parameters
    ----------
    t : array_like
        Times (s), finite and non-negative.
    m : array_like
        Mass (kg), positive.
    c : array_like
        Damping coefficient (N s/m), non-negative.
    k : array_like
        Spring stiffness (N/m), positive.
    x0 : array_like, optional
        Initial displacement (m), default 0.1.
    v0 : array_like, optional
        Initial velocity (m/s), default 0.

    Returns
    -------
    ndarray
        :math:`\dot x(t)` in m/s, of the broadcast shape of all arguments.

    Raises
    ------
    ValueError
        If a parameter is out of its physical range or not finite, or a time is
        negative or not finite.

    Examples
    --------
    >>> float(free_velocity(0.0, 50.0, 700.0, 3065.0, x0=0.1, v0=-0.3))
    -0.3
    """
    return _response(t, m, c, k, x0, v0, velocity=True)


def decay_envelope(t, m, c, k, x0=0.1, v0=0.0):
    r"""Exponential envelope :math:`R e^{-at}` of an underdamped free response.

    With :math:`x(t) = e^{-at}(x_0\cos\omega_d t + B\sin\omega_d t)`,
    :math:`B = (v_0 + a x_0)/\omega_d`, the amplitude is
    :math:`R = \sqrt{x_0^2 + B^2}`, and :math:`|x(t)| \le R e^{-at}` with
    equality once per half period.

    Parameters
    ----------
    t : array_like
        Times (s), finite and non-negative.
    m, c, k : array_like
        Mass (kg), damping coefficient (N s/m) and stiffness (N/m); the motion
        must be underdamped (:math:`c^2 < 4mk`).
    x0, v0 : array_like, optional
        Initial displacement (m) and velocity (m/s).

    Returns
    -------
    ndarray
        :math:`R e^{-at}` in m.

    Raises
    ------
    ValueError
        If a parameter is invalid, or the motion is not underdamped.

    Examples
    --------
    >>> round(float(decay_envelope(0.0, 640.0, 700.0, 3065.0)), 6)
    0.103277
    """
    m, c, k = _params(m, c, k)
    t, x0, v0 = _state_and_time(t, x0, v0)
    a, _, d = _decay_and_discriminant(m, c, k)
    if np.any(d >= 0):
        zeta = damping_ratio(m, c, k)
        shown = float(np.broadcast_to(zeta, d.shape)[d >= 0].flat[0])
        raise ValueError(f"the decay envelope is defined for underdamped motion only, got zeta={shown!r}")
    b = (v0 + a * x0) / np.sqrt(-d)
    return np.hypot(x0, b) * np.exp(-a * t)
