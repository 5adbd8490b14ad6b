"""Least-squares line fits of the bench tests: the spring rate and the damping coefficients.

The paper takes k as the slope of the trendline of force against displacement
(Figure 2) and c as the slope of the trendline of force against velocity on
the rebound stroke (Figure 3). A trendline is the ordinary least-squares line
``y = slope * x + intercept``; here it comes with its standard errors, a 95 %
confidence interval from Student's t distribution with n - 2 degrees of
freedom, R^2 and the residuals.
"""

from dataclasses import dataclass

import numpy as np
from scipy import stats

from .data import STROKES

# A line with a standard error: two parameters and at least one residual degree of freedom.
_MIN_POINTS = 3

__all__ = ["ALPHA", "Curvature", "LineFit", "curvature", "damping_coefficients", "line_fit", "spring_rate"]

#: Significance level of the curvature test: a p-value below it is called significant.
ALPHA = 0.05


@dataclass(frozen=True)
class LineFit:  # numpydoc ignore=EX01
    """An ordinary least-squares line ``y = slope * x + intercept`` and its uncertainty.

    Attributes
    ----------
    slope, intercept : float
        The fitted coefficients.
    slope_se, intercept_se : float
        Their standard errors.
    slope_ci, intercept_ci : tuple of float
        Confidence intervals at ``level``.
    level : float
        The confidence level of the intervals, 0.95 by default.
    r_squared : float
        Coefficient of determination.
    residuals : ndarray
        ``y - (slope * x + intercept)``, in the order of the data.
    n : int
        Number of points.
    """

    slope: float
    intercept: float
    slope_se: float
    intercept_se: float
    slope_ci: tuple
    intercept_ci: tuple
    level: float
    r_squared: float
    residuals: np.ndarray
    n: int

    @property
    def dof(self):  # numpydoc ignore=RT01,EX01
        """Residual degrees of freedom, n - 2."""
        return self.n - 2

    def __eq__(self, other):
        """Equal when every field is, the residuals compared element by element."""
        if not isinstance(other, LineFit):
            return NotImplemented
        fields = [f for f in self.__dataclass_fields__ if f != "residuals"]
        return all(getattr(self, f) == getattr(other, f) for f in fields) and np.array_equal(
            self.residuals, other.residuals
        )

    __hash__ = None  # mutable residuals: not hashable


def line_fit(x, y, level=0.95):
    """Fit ``y = slope * x + intercept`` by ordinary least squares.

    Parameters
    ----------
    x, y : array_like
        The data, 1-D, of equal length, at least 3 points, finite, with ``x``
        not all equal.
    level : float, optional
        Confidence level of the intervals, in (0, 1).

    Returns
    -------
    LineFit
        The estimates, their standard errors and intervals, the residuals.

    Raises
    ------
    ValueError
        If the arrays differ in length, have fewer than 3 points, contain a
        non-finite value, ``x`` is constant, or ``level`` is outside (0, 1).

    Examples
    --------
    >>> fit = line_fit([0.0, 1.0, 2.0, 3.0], [1.0, 3.1, 4.9, 7.0])
    >>> round(fit.slope, 3), round(fit.intercept, 3)
    (1.98, 1.03)
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.ndim != 1 or x.shape != y.shape:
        raise ValueError(f"x and y must be 1-D arrays of equal length, got shapes {x.shape} and {y.shape}")
    if x.size < _MIN_POINTS:
        raise ValueError(f"a line fit with a standard error needs at least {_MIN_POINTS} points, got {x.size}")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("x and y must be finite")
    if np.all(x == x[0]):
        raise ValueError(f"x is constant ({float(x[0])!r}): the slope is undetermined")
    if not 0 < level < 1:
        raise ValueError(f"level must be in (0, 1), got level={level!r}")
    res = stats.linregress(x, y)
    half = stats.t.ppf(0.5 + level / 2, x.size - 2)
    slope, intercept = float(res.slope), float(res.intercept)
    slope_se, intercept_se = float(res.stderr), float(res.intercept_stderr)
    return LineFit(
        slope=slope,
        intercept=intercept,
        slope_se=slope_se,
        intercept_se=intercept_se,
        slope_ci=(slope - half * slope_se, slope + half * slope_se),
        intercept_ci=(intercept - half * intercept_se, intercept + half * intercept_se),
        level=level,
        r_squared=float(res.rvalue**2),
        residuals=y - (slope * x + intercept),
        n=int(x.size),
    )


def spring_rate(spring_test, level=0.95):
    """The spring rate k: slope of force against displacement (paper, Figure 2).

    Parameters
    ----------
    spring_test : pandas.DataFrame
        As returned by :func:`suspension.data.load_spring_test`.
    level : float, optional
        Confidence level.

    Returns
    -------
    LineFit
        ``slope`` is k in N/m, ``intercept`` the force at zero deflection in N.

    Examples
    --------
    >>> from suspension.data import load_spring_test
    >>> from suspension.inputs import ROOT
    >>> fit = spring_rate(load_spring_test(ROOT / "data" / "spring_test.csv"))
    >>> fit.n, bool(fit.slope_ci[0] < fit.slope < fit.slope_ci[1])
    (13, True)
    """
    return line_fit(spring_test["displacement_m"], spring_test["force_N"], level)


def damping_coefficients(damper_test, level=0.95):
    """Damping coefficients: slope of force against velocity on each stroke (paper, Figure 3).

    Parameters
    ----------
    damper_test : pandas.DataFrame
        As returned by :func:`suspension.data.load_damper_test`.
    level : float, optional
        Confidence level.

    Returns
    -------
    dict of str to LineFit
        ``{'rebound': ..., 'compression': ...}``; each ``slope`` is a damping
        coefficient in N s/m, each ``intercept`` the force extrapolated to zero
        velocity (friction) in N. The paper's c is the rebound slope. A stroke
        without rows (a rebound-only test) has no entry.

    Examples
    --------
    >>> from suspension.data import load_damper_test
    >>> from suspension.inputs import ROOT
    >>> fits = damping_coefficients(load_damper_test(ROOT / "data" / "damper_test.csv"))
    >>> sorted(fits)
    ['compression', 'rebound']
    """
    out = {}
    for stroke in STROKES:
        rows = damper_test[damper_test["stroke"] == stroke]
        if len(rows):
            out[stroke] = line_fit(rows["velocity_m_per_s"], rows["force_N"], level)
    return out


@dataclass(frozen=True)
class Curvature:  # numpydoc ignore=EX01
    """The t-test of the quadratic term of ``y = b0 + b1 x + q x^2``, which asks if a line is enough.

    Attributes
    ----------
    q, q_se : float
        The least-squares quadratic coefficient and its standard error.
    t : float
        ``q / q_se``.
    p_value : float
        Two-sided, from Student's t with ``n - 3`` degrees of freedom.
    dof : int
        ``n - 3``.
    """

    q: float
    q_se: float
    t: float
    p_value: float
    dof: int

    @property
    def significant(self):  # numpydoc ignore=RT01,EX01
        """True when ``p_value < ALPHA``: the data bend away from a straight line."""
        return self.p_value < ALPHA


def curvature(x, y):
    """Test the residuals of a line for a trend: the t-test of a quadratic term.

    Fits ``y = b0 + b1 x + q x^2`` by ordinary least squares and tests ``q = 0``. A line
    that leaves a bow in its residuals (a progressive spring, a digressive damper) gives a
    significant ``q``; scatter about a straight line does not.

    Parameters
    ----------
    x, y : array_like
        The data, 1-D, of equal length, at least 4 points with at least 3 distinct ``x``.

    Returns
    -------
    Curvature
        The estimate of ``q``, its standard error, t statistic, two-sided p-value and degrees of
        freedom.

    Raises
    ------
    ValueError
        If the arrays differ in length, have fewer than 4 points or fewer than 3 distinct
        ``x``, or contain a non-finite value.

    Examples
    --------
    >>> x = [0.0, 1.0, 2.0, 3.0, 4.0]
    >>> round(curvature(x, [0.0, 1.1, 4.0, 8.9, 16.0]).p_value, 6) < 0.05
    True
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.ndim != 1 or x.shape != y.shape:
        raise ValueError(f"x and y must be 1-D arrays of equal length, got shapes {x.shape} and {y.shape}")
    if x.size < 4 or np.unique(x).size < 3:
        raise ValueError(f"a test of a quadratic term needs 4 points at 3 distinct x, got {x.size} points")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("x and y must be finite")
    scale = float(np.max(np.abs(x)))  # fit in x / scale, so that the columns are of one size
    u = x / scale
    design = np.column_stack([np.ones_like(u), u, u**2])
    coef, *_ = np.linalg.lstsq(design, y, rcond=None)
    dof = x.size - 3
    residual = y - design @ coef
    sigma2 = float(residual @ residual) / dof
    cov = sigma2 * np.linalg.inv(design.T @ design)
    q, q_se = float(coef[2]) / scale**2, float(np.sqrt(cov[2, 2])) / scale**2
    t = q / q_se if q_se > 0 else (0.0 if q == 0 else float(np.copysign(np.inf, q)))
    return Curvature(q=q, q_se=q_se, t=t, p_value=float(2 * stats.t.sf(abs(t), dof)), dof=dof)
