r"""The uncertainty of the quantities derived from the fitted k and c: the delta method and a parametric bootstrap.

The spring rate k and the damping coefficients c (rebound, and compression where one is used)
are slopes of least-squares lines (:mod:`suspension.fit`), each with a standard error and
``n - 2`` residual degrees of freedom. They come from independent tests (the spring test and
the absorber test; the two strokes of the absorber are fitted to disjoint rows), so their
estimates are taken as independent. A quantity derived from them, :math:`f(k, c)`, gets a
95 % interval in one of two ways.

The delta method (:func:`delta_method`)
    :math:`\sigma_f^2 = \sum_i (\partial f / \partial x_i)^2 s_i^2`, with the gradient analytic
    where it is given, else by central differences with the step :data:`STEP` times each
    standard error :math:`s_i`. The effective degrees of freedom are Welch-Satterthwaite's,
    :math:`\nu = \sigma_f^4 / \sum_i (\partial_i f\, s_i)^4 / \nu_i`
    (:func:`welch_satterthwaite`), and the interval is
    :math:`f \pm t_{\nu, 0.975}\, \sigma_f`. For ``f`` linear in one slope it is that slope's own
    confidence interval, to the last bit.

The parametric bootstrap (:func:`bootstrap`)
    Each estimate is drawn as :math:`x_i^* = x_i + s_i T_{\nu_i}` (Student's t, independent
    draws, a seeded :class:`numpy.random.Generator`), ``f`` is evaluated on the draws and the
    interval is their 2.5 and 97.5 percentiles. It is the independent check of the delta
    method: where the uncertainty is small the two agree; where ``f`` is strongly nonlinear over
    the spread of the draws (the damped frequency of a mass near critical damping) they differ,
    and the bootstrap is the one to believe.

The book's derived quantities have one function each (:func:`damping_ratio`,
:func:`critical_mass`, :func:`mass_for_damping_ratio`, :func:`static_sag`,
:func:`sag_for_damping_ratio`, :func:`natural_frequency`,
:func:`natural_frequency_for_damping_ratio`, :func:`damped_frequency`,
:func:`damped_frequency_for_damping_ratio`), and :func:`derived` takes any callable (a_w and the
motion sickness dose, which the ride chapter computes numerically). Each returns an
:class:`Interval`. Whether a verdict holds across an interval is said by
:func:`threshold_verdict`, :func:`band_verdict` and :func:`scale_verdict`, in phrases of at most
twelve words.

Examples
--------
>>> from suspension.data import load_damper_test, load_spring_test
>>> from suspension.fit import damping_coefficients, spring_rate
>>> from suspension.inputs import ROOT
>>> k = spring_rate(load_spring_test(ROOT / "data" / "spring_test.csv"))
>>> c = damping_coefficients(load_damper_test(ROOT / "data" / "damper_test.csv"))["rebound"]
>>> m_c = critical_mass(k=k, c=c)
>>> round(m_c.value, 2), round(m_c.low, 2), round(m_c.high, 2)
(39.7, 39.07, 40.33)
>>> threshold_verdict(m_c, 40.0, unit="kg")
'straddles 40\xa0kg'
"""

import dataclasses
import math
import numbers

import numpy as np
from scipy import special

from . import model, quantities
from .measures import G

__all__ = [
    "BOOTSTRAP_SIZE",
    "LEVEL",
    "MAX_WORDS",
    "STEP",
    "Estimate",
    "Interval",
    "estimate",
    "welch_satterthwaite",
    "delta_method",
    "bootstrap",
    "derived",
    "damping_ratio",
    "critical_mass",
    "mass_for_damping_ratio",
    "static_sag",
    "sag_for_damping_ratio",
    "natural_frequency",
    "natural_frequency_for_damping_ratio",
    "damped_frequency",
    "damped_frequency_for_damping_ratio",
    "side",
    "band_side",
    "scale_labels",
    "threshold_verdict",
    "band_verdict",
    "scale_verdict",
]

#: The confidence level of the intervals.
LEVEL = 0.95
#: The step of the central differences, as a share of each estimate's standard error: small
#: enough that the differences' own error (of order ``STEP**2``) is far below the delta method's
#: linearisation, large enough that rounding does not show (a step of 1e-5 of k for the book's fit).
STEP = 1e-2
#: The bootstrap's number of draws: the Monte Carlo error of a 2.5 % percentile is then about
#: 0.02 standard deviations, 1 % of the interval's half-width.
BOOTSTRAP_SIZE = 20_000
#: The longest verdict phrase, in words.
MAX_WORDS = 12
#: The fewest bootstrap draws accepted.
_MIN_SIZE = 100
_METHODS = ("delta", "bootstrap")


def _real(value, name, *, positive=False, nonnegative=False, infinite=False):
    """``value`` as a float, checked: a real number, finite (or +inf if ``infinite``), and of its sign."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if math.isnan(value) or (math.isinf(value) and not (infinite and value > 0)):
        raise ValueError(f"{name} must be finite, got {name}={value!r}")
    if positive and not value > 0:
        raise ValueError(f"{name} must be positive, got {name}={value!r}")
    if nonnegative and not value >= 0:
        raise ValueError(f"{name} must be >= 0, got {name}={value!r}")
    return value


def _level(level):
    level = _real(level, "level")
    if not 0 < level < 1:
        raise ValueError(f"level must be in (0, 1), got level={level!r}")
    return level


@dataclasses.dataclass(frozen=True)
class Estimate:
    """A fitted parameter: its value, standard error and degrees of freedom.

    Attributes
    ----------
    value : float
        The estimate (a slope: N/m for k, N s/m for c).
    se : float
        Its standard error, >= 0.
    dof : float
        The degrees of freedom of the standard error, positive (``n - 2`` for a line's slope;
        ``math.inf`` for a standard error known exactly).

    Examples
    --------
    >>> k = Estimate(3065.8, 2.94, 11)
    >>> k.scaled(0.64)
    Estimate(value=1962.112, se=1.8816, dof=11.0)
    """

    value: float
    se: float
    dof: float

    def __post_init__(self):
        object.__setattr__(self, "value", _real(self.value, "value"))
        object.__setattr__(self, "se", _real(self.se, "se", nonnegative=True))
        object.__setattr__(self, "dof", _real(self.dof, "dof", positive=True, infinite=True))

    @classmethod
    def of(cls, line):
        """The slope of a least-squares line as an estimate.

        Parameters
        ----------
        line : suspension.fit.LineFit
            A fitted line (anything with ``slope``, ``slope_se`` and ``dof``).

        Returns
        -------
        Estimate
            ``Estimate(line.slope, line.slope_se, line.dof)``.

        Examples
        --------
        >>> from suspension.fit import line_fit
        >>> Estimate.of(line_fit([0.0, 1.0, 2.0, 3.0], [0.0, 2.0, 4.0, 6.0]))
        Estimate(value=2.0, se=0.0, dof=2.0)
        """
        return cls(line.slope, line.slope_se, line.dof)

    def scaled(self, factor):
        """The estimate times a known factor (a motion ratio squared, a unit): value and error scale.

        Parameters
        ----------
        factor : float
            A known, exact factor, positive.

        Returns
        -------
        Estimate
            ``factor * value``, ``factor * se``, the same degrees of freedom.

        Examples
        --------
        >>> Estimate(700.0, 2.5, 10).scaled(2.0)
        Estimate(value=1400.0, se=5.0, dof=10.0)
        """
        factor = _real(factor, "factor", positive=True)
        return Estimate(factor * self.value, factor * self.se, self.dof)


def estimate(x):
    """An :class:`Estimate` from a fitted line, an estimate or a ``(value, se, dof)`` triple.

    Parameters
    ----------
    x : suspension.fit.LineFit or Estimate or tuple
        A line (its slope is the estimate), an estimate, or ``(value, se, dof)``.

    Returns
    -------
    Estimate
        The estimate.

    Raises
    ------
    TypeError
        If ``x`` is none of these.

    Examples
    --------
    >>> estimate((700.0, 2.5, 10))
    Estimate(value=700.0, se=2.5, dof=10.0)
    """
    if isinstance(x, Estimate):
        return x
    if all(hasattr(x, name) for name in ("slope", "slope_se", "dof")):
        return Estimate.of(x)
    if isinstance(x, tuple) and len(x) == 3:
        return Estimate(*x)
    raise TypeError(f"an estimate is a LineFit, an Estimate or a (value, se, dof) tuple, got {x!r}")


@dataclasses.dataclass(frozen=True)
class Interval:
    """A derived quantity with its confidence interval.

    Attributes
    ----------
    value : float
        The quantity at the estimates.
    low, high : float
        The interval's ends.
    sigma : float
        The standard uncertainty: the delta method's :math:`\\sigma_f`, or the standard
        deviation of the bootstrap's values (larger, for a linear ``f``, by
        :math:`\\sqrt{\\nu / (\\nu - 2)}`, the standard deviation of Student's t: compare the
        intervals, not the sigmas, of the two methods).
    dof : float or None
        Welch-Satterthwaite's effective degrees of freedom of the delta method; None for the
        bootstrap, whose percentiles use none.
    method : str
        ``"delta"`` or ``"bootstrap"``.
    level : float
        The confidence level, 0.95 by default.

    Examples
    --------
    >>> i = Interval(39.7, 39.07, 40.34, 0.284, 10.4, "delta")
    >>> round(i.width, 2), i.level
    (1.27, 0.95)
    """

    value: float
    low: float
    high: float
    sigma: float
    dof: float | None
    method: str
    level: float = LEVEL

    @property
    def width(self):  # numpydoc ignore=RT01,EX01
        """``high - low``."""
        return self.high - self.low


def welch_satterthwaite(variances, dofs):
    """The effective degrees of freedom of a sum of independent variance terms.

    :math:`\\nu = (\\sum_i v_i)^2 / \\sum_i v_i^2 / \\nu_i`, over the terms with ``v_i > 0``. It
    lies between the smallest and the sum of their :math:`\\nu_i`; it is brought into those
    bounds against rounding, so that a single term gives its own degrees of freedom exactly.

    Parameters
    ----------
    variances : sequence of float
        The terms :math:`v_i = (\\partial_i f\\, s_i)^2`, >= 0.
    dofs : sequence of float
        Their degrees of freedom, positive (``math.inf`` allowed), of the same length.

    Returns
    -------
    float
        :math:`\\nu`; when every term is 0, the smallest of ``dofs`` (which a zero-width
        interval does not use).

    Raises
    ------
    ValueError
        If the lengths differ, there is no term, or a value is out of its range.

    Examples
    --------
    >>> welch_satterthwaite([4.0, 0.0], [11, 10])
    11.0
    >>> round(welch_satterthwaite([1.0, 1.0], [10, 10]), 6)
    20.0
    """
    variances = [_real(v, "variance", nonnegative=True) for v in variances]
    dofs = [_real(d, "dof", positive=True, infinite=True) for d in dofs]
    if len(variances) != len(dofs) or not variances:
        raise ValueError(f"need as many dofs as variances, at least one, got {len(variances)} and {len(dofs)}")
    terms = [(v, d) for v, d in zip(variances, dofs, strict=True) if v > 0]
    if not terms:
        return min(dofs)
    top = max(v for v, _ in terms)  # scaled by the largest term, against overflow of v^2
    total = sum(v / top for v, _ in terms)
    denominator = sum((v / top) ** 2 / d for v, d in terms)
    low, high = min(d for _, d in terms), sum(d for _, d in terms)
    nu = total * total / denominator if denominator > 0 else math.inf
    return float(min(max(nu, low), high))


def _call(f, args, what):
    """``f(*args)`` as a float; a ValueError if it is not a finite number."""
    out = np.asarray(f(*args), dtype=float)
    if out.size != 1 or not np.isfinite(out).all():
        raise ValueError(f"f must return one finite number {what}, got {out!r}")
    return float(out.reshape(()))


def _differences(f, values, ses, step):
    """The gradient of ``f`` at ``values`` by central differences, each step ``step`` times its standard error."""
    gradient = []
    for i, (x, se) in enumerate(zip(values, ses, strict=True)):
        if se == 0:  # the term is 0 whatever the derivative
            gradient.append(0.0)
            continue
        up, down = list(values), list(values)
        up[i], down[i] = x + step * se, x - step * se
        dx = up[i] - down[i]  # the step as represented, so that a linear f gives its slope exactly
        gradient.append((_call(f, up, "at a step of the differences") - _call(f, down, "at a step")) / dx)
    return gradient


def _estimates(estimates):
    estimates = [estimate(e) for e in estimates]
    if not estimates:
        raise ValueError("need at least one estimate")
    return estimates


def delta_method(f, estimates, gradient=None, level=LEVEL, step=STEP):
    """The delta method's interval of ``f`` at the estimates, with Welch-Satterthwaite's degrees of freedom.

    Parameters
    ----------
    f : callable
        ``f(x_1, ..., x_n)``, one finite number, taking the estimates' values in their order.
    estimates : sequence of Estimate or suspension.fit.LineFit or tuple
        The independent estimates (:func:`estimate`).
    gradient : callable, optional
        ``gradient(x_1, ..., x_n)``, the partial derivatives of ``f``; by default central
        differences with the step ``step`` times each standard error.
    level : float, optional
        The confidence level, in (0, 1).
    step : float, optional
        The step of the differences, as a share of each standard error, positive.

    Returns
    -------
    Interval
        ``f ± t sigma_f``, ``t`` the Student quantile at ``0.5 + level / 2`` with the effective
        degrees of freedom; ``method="delta"``.

    Raises
    ------
    ValueError
        If ``f`` or a derivative is not a finite number, the gradient has the wrong length, or
        an argument is out of its range.

    Examples
    --------
    >>> k, c = Estimate(3065.8, 2.94, 11), Estimate(697.8, 2.48, 10)
    >>> r = delta_method(lambda k, c: c * c / (4 * k), [k, c])
    >>> round(r.value, 2), round(r.sigma, 3), round(r.dof, 2)
    (39.71, 0.285, 10.36)
    >>> delta_method(lambda k, c: k, [k, c]).dof
    11.0
    """
    estimates = _estimates(estimates)
    level = _level(level)
    step = _real(step, "step", positive=True)
    values = [e.value for e in estimates]
    ses = [e.se for e in estimates]
    value = _call(f, values, "at the estimates")
    if gradient is None:
        partials = _differences(f, values, ses, step)
    else:
        partials = [float(g) for g in np.asarray(gradient(*values), dtype=float).ravel()]
        if len(partials) != len(values):
            raise ValueError(f"the gradient has {len(partials)} components for {len(values)} estimates")
    if not all(math.isfinite(g) for g in partials):
        raise ValueError(f"the gradient of f at the estimates is not finite: {partials}")
    terms = [g * se for g, se in zip(partials, ses, strict=True)]
    sigma = math.hypot(*terms)  # |term| exactly when one term is not 0
    nu = welch_satterthwaite([t * t for t in terms], [e.dof for e in estimates])
    half = special.stdtrit(nu, 0.5 + level / 2)  # t quantile, as suspension.fit computes a slope's interval
    return Interval(
        value=value,
        low=float(value - half * sigma),
        high=float(value + half * sigma),
        sigma=float(sigma),
        dof=float(nu),
        method="delta",
        level=level,
    )


def _generator(seed):
    if isinstance(seed, np.random.Generator):
        return seed
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be an int or a numpy.random.Generator, got {seed!r}")
    return np.random.default_rng(seed)


def _draws(rng, e, size):
    """``value + se * T`` with T of Student's t with the estimate's degrees of freedom (normal at infinity)."""
    t = rng.standard_normal(size) if math.isinf(e.dof) else rng.standard_t(e.dof, size)
    return e.value + e.se * t


def bootstrap(f, estimates, size=BOOTSTRAP_SIZE, seed=0, level=LEVEL, vectorized=True):
    """The parametric bootstrap's interval of ``f``: percentiles of ``f`` at Student-t draws of the estimates.

    Each estimate is drawn independently as ``value + se * T`` with ``T`` of Student's t with its
    degrees of freedom, which is the distribution its own confidence interval rests on.

    Parameters
    ----------
    f : callable
        ``f(x_1, ..., x_n)`` in the estimates' order: one finite number per draw.
    estimates : sequence of Estimate or suspension.fit.LineFit or tuple
        The independent estimates (:func:`estimate`).
    size : int, optional
        The number of draws, at least 100.
    seed : int or numpy.random.Generator, optional
        The seed of the draws (the draws of estimate i come after those of estimate i - 1).
    level : float, optional
        The confidence level, in (0, 1).
    vectorized : bool, optional
        True when ``f`` takes arrays of draws and returns an array of the same length (numpy's
        broadcasting); False to call it once per draw.

    Returns
    -------
    Interval
        The value of ``f`` at the estimates, the ``(1 - level) / 2`` and ``(1 + level) / 2``
        percentiles of its draws, their standard deviation; ``dof=None``, ``method="bootstrap"``.
        For a strongly nonlinear ``f`` the value need not lie inside the percentiles.

    Raises
    ------
    ValueError
        If ``f`` raises one on a draw (a draw outside its domain, such as a negative c, when a
        standard error is large against its value) or returns a value that is not finite, or an
        argument is out of its range.

    Examples
    --------
    >>> k, c = Estimate(3065.8, 2.94, 11), Estimate(697.8, 2.48, 10)
    >>> r = bootstrap(lambda k, c: c * c / (4 * k), [k, c], seed=1)
    >>> round(r.low, 1), round(r.high, 1), r.method
    (39.1, 40.4, 'bootstrap')
    """
    estimates = _estimates(estimates)
    level = _level(level)
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or size < _MIN_SIZE:
        raise ValueError(f"size must be a whole number of at least {_MIN_SIZE}, got size={size!r}")
    size = int(size)
    rng = _generator(seed)
    value = _call(f, [e.value for e in estimates], "at the estimates")
    draws = [_draws(rng, e, size) for e in estimates]
    try:
        if vectorized:
            out = np.broadcast_to(np.asarray(f(*draws), dtype=float), (size,))
        else:
            out = np.array([float(f(*(d[j] for d in draws))) for j in range(size)])
    except ValueError as err:
        raise ValueError(f"f rejects a bootstrap draw of the estimates (a standard error too large?): {err}") from err
    if not np.isfinite(out).all():
        bad = int(np.count_nonzero(~np.isfinite(out)))
        raise ValueError(f"f is not finite at {bad} of {size} bootstrap draws of the estimates")
    low, high = np.quantile(out, [(1 - level) / 2, (1 + level) / 2])
    return Interval(
        value=value,
        low=float(low),
        high=float(high),
        sigma=float(np.std(out, ddof=1)),
        dof=None,
        method="bootstrap",
        level=level,
    )


def derived(
    f, *estimates, gradient=None, method="delta", level=LEVEL, step=STEP, size=BOOTSTRAP_SIZE, seed=0, vectorized=True
):
    """The interval of any quantity ``f(k, c, ...)`` of the fitted estimates, by either method.

    Parameters
    ----------
    f : callable
        ``f(k, c, ...)`` with the arguments in the order of ``estimates``, one finite number; for
        the bootstrap it broadcasts over arrays (the model functions of the package do), unless
        ``vectorized=False``.
    *estimates : Estimate or suspension.fit.LineFit or tuple
        The estimates, such as the spring rate's line, the rebound line and the compression line.
    gradient : callable, optional
        The partial derivatives of ``f``, for the delta method; central differences by default.
    method : {'delta', 'bootstrap'}, optional
        :func:`delta_method` or :func:`bootstrap`.
    level : float, optional
        The confidence level.
    step : float, optional
        The delta method's step of differences, as a share of each standard error.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.
    vectorized : bool, optional
        Whether ``f`` broadcasts over arrays of draws (the bootstrap calls it once per draw if not).

    Returns
    -------
    Interval
        The value and its interval.

    Raises
    ------
    ValueError
        If ``method`` is unknown, or as :func:`delta_method` and :func:`bootstrap`.

    Examples
    --------
    >>> k, c = Estimate(3065.8, 2.94, 11), Estimate(697.8, 2.48, 10)
    >>> decay = derived(lambda k, c: c / (2 * 639.5), k, c)
    >>> round(decay.value, 4), round(decay.low, 4), round(decay.high, 4)
    (0.5456, 0.5413, 0.5499)
    """
    if method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got method={method!r}")
    if method == "delta":
        return delta_method(f, estimates, gradient=gradient, level=level, step=step)
    return bootstrap(f, estimates, size=size, seed=seed, level=level, vectorized=vectorized)


def _quantity(f, gradient, estimates, method, level, size, seed):
    return derived(f, *estimates, gradient=gradient, method=method, level=level, size=size, seed=seed)


def _mass(m):
    return _real(m, "m", positive=True)


def _zeta(zeta, below_one=False):
    zeta = _real(zeta, "zeta", positive=True)
    if below_one and not zeta < 1:
        raise ValueError(f"a damped frequency needs zeta < 1, got zeta={zeta!r}")
    return zeta


def damping_ratio(m, *, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The damping ratio :math:`c / 2\\sqrt{mk}` at a known mass, with its interval.

    Parameters
    ----------
    m : float
        The mass (kg), positive and known exactly.
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The damping ratio, dimensionless.

    Examples
    --------
    >>> k, c = Estimate(3065.8, 2.94, 11), Estimate(697.8, 2.48, 10)
    >>> z = damping_ratio(40.0, k=k, c=c)
    >>> round(z.value, 4), round(z.low, 4), round(z.high, 4)
    (0.9963, 0.9884, 1.0042)
    """
    m = _mass(m)

    def f(k, c):
        return model.damping_ratio(m, c, k)

    def gradient(k, c):
        zeta = c / (2 * math.sqrt(m * k))
        return -zeta / (2 * k), 1 / (2 * math.sqrt(m * k))

    return _quantity(f, gradient, (k, c), method, level, size, seed)


def critical_mass(*, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The critical mass :math:`c^2 / 4k`, with its interval.

    Parameters
    ----------
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The mass (kg).

    Examples
    --------
    >>> r = critical_mass(k=(3065.8, 2.94, 11), c=(697.8, 2.48, 10))
    >>> round(r.value, 2), round(r.low, 2), round(r.high, 2)
    (39.71, 39.07, 40.34)
    """

    def f(k, c):
        return model.critical_mass(c, k)

    def gradient(k, c):
        return -(c * c) / (4 * k * k), c / (2 * k)

    return _quantity(f, gradient, (k, c), method, level, size, seed)


def mass_for_damping_ratio(zeta, *, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The mass :math:`c^2 / (4 k \\zeta^2)` that has the damping ratio ``zeta`` (Figure 5's), with its interval.

    Parameters
    ----------
    zeta : float
        The damping ratio, positive and known exactly (an input).
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The mass (kg).

    Examples
    --------
    >>> r = mass_for_damping_ratio(0.25, k=(3065.8, 2.94, 11), c=(697.8, 2.48, 10))
    >>> round(r.value, 1), round(r.low, 1), round(r.high, 1)
    (635.3, 625.2, 645.4)
    """
    zeta = _zeta(zeta)

    def f(k, c):
        return model.mass_for_damping_ratio(zeta, c, k)

    def gradient(k, c):
        return -(c * c) / (4 * k * k * zeta * zeta), c / (2 * k * zeta * zeta)

    return _quantity(f, gradient, (k, c), method, level, size, seed)


def static_sag(m, *, k, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The static sag :math:`m g / k` of a known mass, with its interval (only k enters).

    Parameters
    ----------
    m : float
        The mass on the spring (kg), positive and known exactly (divided by the motion ratio
        where the chapter does so).
    k : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The sag (m); its degrees of freedom are k's.

    Examples
    --------
    >>> r = static_sag(43.5, k=(3065.8, 2.94, 11))
    >>> round(1e3 * r.value, 2), round(1e3 * r.low, 2), round(1e3 * r.high, 2), r.dof
    (139.14, 138.85, 139.44, 11.0)
    """
    m = _mass(m)

    def f(k):
        return m * G / k

    def gradient(k):
        return (-m * G / (k * k),)

    return _quantity(f, gradient, (k,), method, level, size, seed)


def sag_for_damping_ratio(zeta, *, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The static sag of the mass for the damping ratio ``zeta``, :math:`c^2 g / (4 k^2 \\zeta^2)`, with its interval.

    Both k and c enter: the mass :func:`mass_for_damping_ratio` itself depends on them.

    Parameters
    ----------
    zeta : float
        The damping ratio, positive and known exactly (an input).
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The sag (m).

    Examples
    --------
    >>> r = sag_for_damping_ratio(0.25, k=(3065.8, 2.94, 11), c=(697.8, 2.48, 10))
    >>> round(r.value, 3), round(r.low, 3), round(r.high, 3)
    (2.032, 1.999, 2.065)
    """
    zeta = _zeta(zeta)

    def f(k, c):
        return model.mass_for_damping_ratio(zeta, c, k) * G / k

    def gradient(k, c):
        sag = c * c * G / (4 * k * k * zeta * zeta)
        return -2 * sag / k, 2 * sag / c

    return _quantity(f, gradient, (k, c), method, level, size, seed)


def natural_frequency(m, *, k, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The natural frequency :math:`\\sqrt{k/m} / 2\\pi` (Hz) of a known mass, with its interval.

    Parameters
    ----------
    m : float
        The mass (kg), positive and known exactly.
    k : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m); at the wheel, the shock's times the motion ratio squared
        (:meth:`Estimate.scaled`).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The frequency (Hz); times 2 pi for rad/s.

    Examples
    --------
    >>> r = natural_frequency(43.5, k=(3065.8, 2.94, 11))
    >>> round(r.value, 4), round(r.low, 4), round(r.high, 4)
    (1.3361, 1.3347, 1.3375)
    """
    m = _mass(m)

    def f(k):
        return model.natural_frequency(m, k) / (2 * np.pi)

    def gradient(k):
        return (1 / (4 * np.pi * math.sqrt(m * k)),)

    return _quantity(f, gradient, (k,), method, level, size, seed)


def natural_frequency_for_damping_ratio(zeta, *, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The natural frequency (Hz) of the mass for the damping ratio ``zeta``: :math:`k \\zeta / \\pi c`.

    Parameters
    ----------
    zeta : float
        The damping ratio, positive and known exactly (Figure 5's, an input).
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The frequency (Hz), computed as the chapter does, :math:`\\sqrt{k/m}/2\\pi` at
        :math:`m = c^2/(4 k \\zeta^2)`.

    Examples
    --------
    >>> r = natural_frequency_for_damping_ratio(0.25, k=(3065.8, 2.94, 11), c=(697.8, 2.48, 10))
    >>> round(r.value, 4), round(r.low, 4), round(r.high, 4)
    (0.3496, 0.3468, 0.3524)
    """
    zeta = _zeta(zeta)

    def f(k, c):
        return model.natural_frequency(model.mass_for_damping_ratio(zeta, c, k), k) / (2 * np.pi)

    def gradient(k, c):
        fn = k * zeta / (np.pi * c)
        return fn / k, -fn / c

    return _quantity(f, gradient, (k, c), method, level, size, seed)


def damped_frequency(m, *, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The damped frequency :math:`\\sqrt{4mk - c^2} / (4 \\pi m)` (Hz) of a known mass, with its interval.

    Near critical damping the frequency is a strongly nonlinear function of c and k (it falls to
    0 at :math:`c^2 = 4mk`): the delta method's interval is then too wide and may reach below 0,
    and the bootstrap's (whose draws beyond critical damping give 0) is the one to use.

    Parameters
    ----------
    m : float
        The mass (kg), positive and known exactly, underdamped at the estimates.
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The frequency (Hz); times 2 pi for rad/s.

    Raises
    ------
    ValueError
        If the mass does not oscillate at the estimates (damping ratio of 1 or more).

    Examples
    --------
    >>> r = damped_frequency(50.0, k=(3065.8, 2.94, 11), c=(697.8, 2.48, 10))
    >>> round(r.value, 4), round(r.low, 4), round(r.high, 4)
    (0.5655, 0.5481, 0.5829)
    """
    m = _mass(m)
    k_value, c_value = estimate(k).value, estimate(c).value
    if not c_value * c_value < 4 * m * k_value:
        raise ValueError(f"m = {m:g} kg does not oscillate at the estimates: it has no damped frequency")

    def f(k, c):
        return model.damped_frequency(m, c, k) / (2 * np.pi)

    def gradient(k, c):
        wd = math.sqrt(k / m - c * c / (4 * m * m))
        return 1 / (4 * np.pi * m * wd), -c / (8 * np.pi * m * m * wd)

    return _quantity(f, gradient, (k, c), method, level, size, seed)


def damped_frequency_for_damping_ratio(zeta, *, k, c, method="delta", level=LEVEL, size=BOOTSTRAP_SIZE, seed=0):
    """The damped frequency (Hz) of the mass for the damping ratio ``zeta``: :math:`k\\zeta\\sqrt{1-\\zeta^2}/\\pi c`.

    Parameters
    ----------
    zeta : float
        The damping ratio, in (0, 1), known exactly (Figure 5's, an input).
    k, c : Estimate or suspension.fit.LineFit or tuple
        The spring rate (N/m) and the damping coefficient (N s/m).
    method : {'delta', 'bootstrap'}, optional
        The delta method (analytic gradient) or the parametric bootstrap.
    level : float, optional
        The confidence level.
    size : int, optional
        The bootstrap's number of draws.
    seed : int or numpy.random.Generator, optional
        The bootstrap's seed.

    Returns
    -------
    Interval
        The frequency (Hz), computed as the chapter does, :math:`\\omega_d / 2\\pi` at
        :math:`m = c^2/(4 k \\zeta^2)`.

    Raises
    ------
    ValueError
        If ``zeta`` is not in (0, 1).

    Examples
    --------
    >>> r = damped_frequency_for_damping_ratio(0.25, k=(3065.8, 2.94, 11), c=(697.8, 2.48, 10))
    >>> round(r.value, 4), round(r.low, 4), round(r.high, 4)
    (0.3385, 0.3358, 0.3413)
    """
    zeta = _zeta(zeta, below_one=True)

    def f(k, c):
        return model.damped_frequency(model.mass_for_damping_ratio(zeta, c, k), c, k) / (2 * np.pi)

    def gradient(k, c):
        fd = k * zeta * math.sqrt(1 - zeta * zeta) / (np.pi * c)
        return fd / k, -fd / c

    return _quantity(f, gradient, (k, c), method, level, size, seed)


# --- verdicts across an interval -----------------------------------------------------------------


def _phrase(text):
    """``text``, checked to be at most :data:`MAX_WORDS` words."""
    if len(text.split()) > MAX_WORDS:
        raise ValueError(f"a verdict is at most {MAX_WORDS} words, got {text!r}: give shorter labels or texts")
    return text


def _writer(unit, write):
    if write is not None:
        return write
    return lambda v: quantities.with_unit(f"{v:g}", unit)  # a no-break space before the unit


def side(interval, threshold):
    """Where an interval lies against a threshold: wholly below it, wholly above it, or across it.

    Parameters
    ----------
    interval : Interval
        The interval.
    threshold : float
        The threshold.

    Returns
    -------
    str
        ``"below"`` when ``high < threshold``, ``"above"`` when ``low > threshold``, otherwise
        ``"straddles"`` (an end on the threshold straddles it).

    Examples
    --------
    >>> side(Interval(39.7, 39.07, 40.34, 0.28, 10.1, "delta"), 40.0)
    'straddles'
    >>> side(Interval(37.7, 37.1, 38.3, 0.27, 10.1, "delta"), 40.0)
    'below'
    """
    threshold = _real(threshold, "threshold")
    if interval.high < threshold:
        return "below"
    if interval.low > threshold:
        return "above"
    return "straddles"


def band_side(interval, band):
    """Where an interval lies against a band (ends included): inside it, outside it, or across an edge.

    Parameters
    ----------
    interval : Interval
        The interval.
    band : tuple of float
        The band's lower and upper ends, such as the 0.1 to 0.5 Hz of motion sickness.

    Returns
    -------
    str
        ``"inside"`` when ``lo <= low`` and ``high <= hi``; ``"outside"`` when the interval lies
        wholly below ``lo`` or wholly above ``hi``; otherwise ``"straddles"``.

    Raises
    ------
    ValueError
        If the band's ends are not in increasing order.

    Examples
    --------
    >>> band_side(Interval(0.35, 0.347, 0.352, 0.001, 10.1, "delta"), (0.1, 0.5))
    'inside'
    >>> band_side(Interval(1.34, 1.33, 1.34, 0.001, 11.0, "delta"), (0.1, 0.5))
    'outside'
    """
    lo, hi = (_real(v, "band") for v in band)
    if not lo < hi:
        raise ValueError(f"a band's ends are in increasing order, got {band!r}")
    if lo <= interval.low and interval.high <= hi:
        return "inside"
    if interval.high < lo or interval.low > hi:
        return "outside"
    return "straddles"


def threshold_verdict(interval, threshold, unit="", write=None):
    """Whether a value lies on one side of a threshold across its interval, as a short phrase.

    Parameters
    ----------
    interval : Interval
        The value's interval.
    threshold : float
        The threshold, in the interval's units.
    unit : str, optional
        The unit written after the threshold, such as ``"kg"``.
    write : callable, optional
        Writes the threshold instead (such as ``functools.partial(quantities.text, "m_critical")``).

    Returns
    -------
    str
        ``"below 40 kg across the interval"``, ``"above 40 kg across the interval"`` or
        ``"straddles 40 kg"`` (:func:`side`); at most :data:`MAX_WORDS` words.

    Raises
    ------
    ValueError
        If the phrase would exceed :data:`MAX_WORDS` words.

    Examples
    --------
    >>> threshold_verdict(Interval(37.7, 37.1, 38.3, 0.27, 10.1, "delta"), 40.0, "kg")
    'below 40\xa0kg across the interval'
    >>> threshold_verdict(Interval(39.7, 39.07, 40.34, 0.28, 10.1, "delta"), 40.0, "kg")
    'straddles 40\xa0kg'
    """
    where = side(interval, threshold)
    shown = _writer(unit, write)(threshold)
    return _phrase(f"straddles {shown}" if where == "straddles" else f"{where} {shown} across the interval")


def band_verdict(interval, band, unit="", write=None):
    """Whether a value lies inside or outside a band across its interval, as a short phrase.

    Parameters
    ----------
    interval : Interval
        The value's interval.
    band : tuple of float
        The band's ends (ends included), in the interval's units.
    unit : str, optional
        The unit written after the band, such as ``"Hz"``.
    write : callable, optional
        Writes each end instead (with its unit).

    Returns
    -------
    str
        ``"inside 0.1 to 0.5 Hz across the interval"``, ``"outside 0.1 to 0.5 Hz across the
        interval"``, ``"straddles the band's edge at 0.5 Hz"``, or, for an interval wider than
        the band, ``"straddles both edges of 0.1 to 0.5 Hz"`` (:func:`band_side`); at most
        :data:`MAX_WORDS` words.

    Raises
    ------
    ValueError
        If the band is not in increasing order or the phrase would exceed :data:`MAX_WORDS` words.

    Examples
    --------
    >>> band_verdict(Interval(0.35, 0.347, 0.352, 0.001, 10.1, "delta"), (0.1, 0.5), "Hz")
    'inside 0.1 to 0.5\xa0Hz across the interval'
    >>> band_verdict(Interval(0.49, 0.47, 0.51, 0.01, 10.1, "delta"), (0.1, 0.5), "Hz")
    "straddles the band's edge at 0.5\xa0Hz"
    """
    where = band_side(interval, band)
    lo, hi = (float(v) for v in band)
    if write is None:
        text = quantities.with_unit(f"{lo:g} to {hi:g}", unit)
        write = _writer(unit, None)
    else:
        text = f"{write(lo)} to {write(hi)}"
    if where != "straddles":
        return _phrase(f"{where} {text} across the interval")
    crossed = [e for e in (lo, hi) if interval.low <= e <= interval.high]
    if len(crossed) == 2:
        return _phrase(f"straddles both edges of {text}")
    return _phrase(f"straddles the band's edge at {write(crossed[0])}")


def scale_labels(interval, label, edges):
    """The labels of a graded scale that an interval covers, from its low end to its high end.

    A scale is a function ``label`` of the value, constant between consecutive ``edges``
    (the verdict of :func:`suspension.measures.feasibility` on a sag, the reactions of ISO 2631-1
    Annex C on an a_w). It is evaluated at both ends of the interval, and at each edge within it
    and its neighbours on either side, so that either convention at an edge (the label below or
    the label above) is followed.

    Parameters
    ----------
    interval : Interval
        The interval.
    label : callable
        ``label(value)``, a string.
    edges : sequence of float
        The values at which the label changes.

    Returns
    -------
    tuple of str
        The labels met, in order of the value, each once.

    Examples
    --------
    >>> def grade(sag):
    ...     return "tested" if sag <= 0.098 else "extrapolated" if sag <= 0.35 else "impossible"
    >>> scale_labels(Interval(0.139, 0.1389, 0.1394, 0.0001, 11.0, "delta"), grade, (0.098, 0.35))
    ('extrapolated',)
    >>> scale_labels(Interval(0.097, 0.096, 0.099, 0.0007, 11.0, "delta"), grade, (0.098, 0.35))
    ('tested', 'extrapolated')
    """
    low, high = float(interval.low), float(interval.high)
    points = {low, high}
    for e in (float(e) for e in edges):
        for x in (np.nextafter(e, -math.inf), e, np.nextafter(e, math.inf)):
            if low <= x <= high:
                points.add(float(x))
    return tuple(dict.fromkeys(str(label(x)) for x in sorted(points)))


def scale_verdict(interval, label, edges, unit="", write=None):
    """Whether a value keeps its label on a graded scale across its interval, as a short phrase.

    Parameters
    ----------
    interval : Interval
        The value's interval.
    label : callable
        ``label(value)``, a string of at most nine words (:func:`scale_labels`).
    edges : sequence of float
        The values at which the label changes.
    unit : str, optional
        The unit written after an edge, such as ``"m/s²"``.
    write : callable, optional
        Writes an edge instead (with its unit).

    Returns
    -------
    str
        ``"<label> across the interval"`` when one label covers it; otherwise
        ``"straddles 0.63 m/s²"`` for the one edge it crosses, or ``"straddles 2 edges, 0.5 to
        0.63 m/s²"``; at most :data:`MAX_WORDS` words.

    Raises
    ------
    ValueError
        If the phrase would exceed :data:`MAX_WORDS` words, or the label changes within the
        interval at none of ``edges``.

    Examples
    --------
    >>> def grade(sag):
    ...     return "tested" if sag <= 0.098 else "extrapolated" if sag <= 0.35 else "impossible"
    >>> scale_verdict(Interval(0.139, 0.1389, 0.1394, 0.0001, 11.0, "delta"), grade, (0.098, 0.35))
    'extrapolated across the interval'
    >>> scale_verdict(Interval(0.097, 0.096, 0.099, 0.0007, 11.0, "delta"), grade, (0.098, 0.35), "m")
    'straddles 0.098\xa0m'
    """
    labels = scale_labels(interval, label, edges)
    if len(labels) == 1:
        return _phrase(f"{labels[0]} across the interval")
    crossed = sorted(float(e) for e in edges if interval.low <= e <= interval.high)
    if not crossed:
        raise ValueError(f"the label changes within the interval, at none of the edges {edges!r}: give them all")
    if len(crossed) == 1:
        return _phrase(f"straddles {_writer(unit, write)(crossed[0])}")
    if write is None:
        text = quantities.with_unit(f"{crossed[0]:g} to {crossed[-1]:g}", unit)
    else:
        text = f"{write(crossed[0])} to {write(crossed[-1])}"
    return _phrase(f"straddles {len(crossed)} edges, {text}")
