"""Least-squares line fits of the bench tests: the spring rate and the damping coefficients.

The paper takes k as the slope of the trendline of force against displacement
(Figure 2) and c as the slope of the trendline of force against velocity on
the rebound stroke (Figure 3). A trendline is the ordinary least-squares line
``y = slope * x + intercept``; here it comes with its standard errors, a 95 %
confidence interval from Student's t distribution with n - 2 degrees of
freedom, R^2 and the residuals.

Scaling. Both fits (:func:`line_fit` and :func:`curvature`) first scale ``x``
and ``y`` by powers of two, so that their largest magnitudes lie in [0.5, 1),
and scale the results back. A power of two scales a double exactly: for data
of ordinary size the results are those of the unscaled formulas to the last
bit, and data of any size (a displacement of 1e-300, a subnormal, forces of
1e300) are fitted without underflow or overflow in the sums.

What no fit returns. A fit whose numbers would not mean what they say raises
:class:`suspension.data.DataError` (a ``ValueError``), naming the file and
the column when the data come from a loaded frame (``attrs["path"]``, set by
the loaders of :mod:`suspension.data`), the parameter otherwise:

* a near-singular design: ``x`` spread over less than :data:`MIN_RELATIVE_SPREAD`
  of its largest magnitude (the rounding of the numbers as written, not the
  data, would set the slope), or, for the quadratic of :func:`curvature`,
  ``x`` values that stand at fewer than three places once rounding is
  allowed for;
* a result beyond the range of a double (an infinite slope, standard error or
  quadratic coefficient);
* in :func:`spring_rate` and :func:`damping_coefficients`, forces (or
  displacements, or a stroke's velocities) that are all one value: checked
  before the fit, whose flat line would fit constant forces exactly (R^2 = 1)
  and determine nothing;
* in the same two, an R^2 near 0: a
  slope that its own confidence interval does not tell from 0 (R^2 at most
  t^2 / (t^2 + n - 2), t the interval's Student quantile), so that the data do
  not determine the spring rate or damping coefficient whose interval the book
  would print;
* in the same two, an R^2 below :data:`MIN_R_SQUARED` (0.5) however many rows
  there are: the forces scatter about the line more than they vary along it,
  and a rate whose interval excludes 0 only by the number of rows is not one to
  test the paper's against;
* in the same two, a spring rate outside :data:`suspension.data.SPRING_RATE_LIMITS`
  (1 to 1e9 N/m) or a damping coefficient outside
  :data:`suspension.data.DAMPING_LIMITS` (0.01 to 1e8 N s/m): a factor of 1000
  beyond any vehicle's spring or damper, further than a unit slip takes one
  (forces scaled by 1e9, a stiffness of 3e12 N/m). Between those limits and the
  plausible ranges, :func:`suspension.data.plausibility` warns.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy import special  # Student's t: special, not scipy.stats, whose import takes 0.9 s of each kernel

from .data import DAMPING_LIMITS, DAMPING_RANGE, SPRING_RATE_LIMITS, SPRING_RATE_RANGE, STROKES, DataError, _file

# A line with a standard error: two parameters and at least one residual degree of freedom.
_MIN_POINTS = 3

__all__ = [
    "ALPHA",
    "MIN_RELATIVE_SPREAD",
    "MIN_R_SQUARED",
    "Curvature",
    "LineFit",
    "curvature",
    "damping_coefficients",
    "line_fit",
    "spring_rate",
]

#: Significance level of the curvature test: a p-value below it is called significant.
ALPHA = 0.05

#: The smallest spread of ``x`` (largest minus smallest), relative to its largest magnitude, that a fit accepts:
#: 2^-26, about 1.5e-8, where the x values differ in fewer than half the digits of a double and the rounding of the
#: numbers as written would set the slope as much as the data do.
MIN_RELATIVE_SPREAD = 2.0**-26


#: The smallest R^2 of a spring rate's or a damping coefficient's line: below 0.5 the residual variance of the forces is
#: larger than the variance the line explains, so the forces follow their scatter more than the displacements (or
#: velocities). A bench test of a spring or a damper explains nearly all of it (the committed files: 0.999 and more);
#: 5000 rows scattered by 2 kN about a line of 3065 N/m over 0.1 m give R^2 = 0.0014 and an interval of 642 to
#: 4496 N/m, which excludes 0 by the number of rows alone: this refuses them.
MIN_R_SQUARED = 0.5


@dataclass(frozen=True)
class _Source:
    """What the messages of a fit name: the file (None for plain arrays), the x and y columns, the stroke."""

    file: object
    x: str
    y: str
    on: str = ""

    @classmethod
    def of(cls, x, y, on=""):
        """The names of ``x`` and ``y``: their file and columns if they are columns of a loaded frame."""
        file = next((v.attrs["path"] for v in (x, y) if "path" in (getattr(v, "attrs", None) or {})), None)
        if file is None:
            return cls(None, "x", "y", on)
        return cls(_file(file), str(getattr(x, "name", "x")), str(getattr(y, "name", "y")), on)

    @property
    def x_column(self):
        """The x data: ``'file, column c'``, or the parameter ``x``."""
        return f"{self.file}, column {self.x}{self.on}" if self.file is not None else f"x{self.on}"

    @property
    def fit(self):
        """The fit: ``'file, f against v'``, or ``'the fit of y against x'``."""
        if self.file is None:
            return f"the fit of y against x{self.on}"
        return f"{self.file}, {self.y} against {self.x}{self.on}"


def _where(frame):
    """The file of a loaded frame for a message, quoted and escaped as the loaders quote it; else "the data"."""
    attrs = getattr(frame, "attrs", None) or {}
    return _file(attrs["path"]) if "path" in attrs else "the data"


def _exponent(values):
    """The power of two that brings the largest magnitude of ``values`` into [0.5, 1): ``frexp``'s exponent."""
    return math.frexp(float(np.max(np.abs(values))))[1]


def _scaled(values, exponent):
    """``values * 2**-exponent``, exact for every value that stays a normal double."""
    with np.errstate(under="ignore"):
        return np.ldexp(values, -exponent)


def _about(value, exponent):
    """``value * 2**exponent`` in decimal, to 2 digits, for a value beyond the range of a double."""
    digits = math.log10(abs(value)) + exponent * math.log10(2)
    power = math.floor(digits)
    return f"{math.copysign(10 ** (digits - power), value):.2g}e{power:+d}"


def _unscaled(value, exponent, what, source):
    """``value * 2**exponent`` as a float; a DataError naming the fit if it is beyond the largest double."""
    try:
        return math.ldexp(float(value), exponent)
    except OverflowError:
        check = f"; check the units of {source.y!r} and {source.x!r}" if source.file is not None else ""
        raise DataError(
            f"{source.fit}: {what}, about {_about(value, exponent)}, is beyond the largest double (about 1.8e+308)"
            f"{check}"
        ) from None


def _check_spread(x, xs, source):
    """Raise if the scaled x values ``xs`` spread over less than MIN_RELATIVE_SPREAD of their largest magnitude."""
    if float(np.max(xs) - np.min(xs)) < MIN_RELATIVE_SPREAD * float(np.max(np.abs(xs))):
        raise DataError(
            f"{source.x_column}: the values spread from {float(np.min(x))!r} to {float(np.max(x))!r}, over less "
            f"than {MIN_RELATIVE_SPREAD:.2g} of their size: the rounding of the numbers, not the data, would set "
            "the slope (a near-singular fit)"
        )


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
        Coefficient of determination; 1 for constant ``y``, which the flat
        line fits exactly.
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


def _least_squares(xs, ys):
    """Slope, intercept, their standard errors and r of the scaled data, by the formulas of scipy's linregress.

    The formulas and their order are linregress's (scipy 1.17), so that a fit is the one linregress gives, to the
    last bit; only constant ``ys`` differs: the flat line fits it exactly (standard errors 0, r^2 = 1), where
    linregress gives NaN.
    """
    n = xs.size
    if np.all(ys == ys[0]):
        return 0.0, float(ys[0]), 0.0, 0.0, 1.0
    xmean, ymean = np.mean(xs), np.mean(ys)
    ssxm, ssxym, _, ssym = np.cov(xs, ys, bias=1).flat
    r = min(max(float(ssxym / np.sqrt(ssxm * ssym)), -1.0), 1.0)
    slope = ssxym / ssxm
    intercept = ymean - slope * xmean
    slope_se = np.sqrt((1 - r**2) * ssym / ssxm / (n - 2))
    intercept_se = slope_se * np.sqrt(ssxm + xmean**2)
    return float(slope), float(intercept), float(slope_se), float(intercept_se), r


def _line_fit(x, y, level, source):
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
    ex, ey = _exponent(x), _exponent(y)
    xs, ys = _scaled(x, ex), _scaled(y, ey)
    _check_spread(x, xs, source)
    slope_s, intercept_s, slope_se_s, intercept_se_s, r = _least_squares(xs, ys)
    slope = _unscaled(slope_s, ey - ex, "the slope", source)
    slope_se = _unscaled(slope_se_s, ey - ex, "the slope's standard error", source)
    intercept = _unscaled(intercept_s, ey, "the intercept", source)
    intercept_se = _unscaled(intercept_se_s, ey, "the intercept's standard error", source)
    half = special.stdtrit(x.size - 2, 0.5 + level / 2)  # = scipy.stats.t.ppf
    with np.errstate(under="ignore"):
        residuals = np.ldexp(ys - (slope_s * xs + intercept_s), ey)
    return LineFit(
        slope=slope,
        intercept=intercept,
        slope_se=slope_se,
        intercept_se=intercept_se,
        slope_ci=(slope - half * slope_se, slope + half * slope_se),
        intercept_ci=(intercept - half * intercept_se, intercept + half * intercept_se),
        level=level,
        r_squared=float(r**2),
        residuals=residuals,
        n=int(x.size),
    )


def line_fit(x, y, level=0.95):
    """Fit ``y = slope * x + intercept`` by ordinary least squares.

    The data are scaled by powers of two before the sums (see the module
    notes): the fit of data of any size is that of the same data of ordinary
    size, scaled back.

    Parameters
    ----------
    x, y : array_like
        The data, 1-D, of equal length, at least 3 points, finite, with ``x``
        not all equal. A column of a frame from :mod:`suspension.data` (a
        ``pandas.Series`` with ``attrs["path"]``) is named by its file and
        column in the messages.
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
    suspension.data.DataError
        (a ``ValueError``) If ``x`` spreads over less than
        :data:`MIN_RELATIVE_SPREAD` of its magnitude (a near-singular fit),
        or a coefficient or standard error is beyond the range of a double.

    Examples
    --------
    >>> fit = line_fit([0.0, 1.0, 2.0, 3.0], [1.0, 3.1, 4.9, 7.0])
    >>> round(fit.slope, 3), round(fit.intercept, 3)
    (1.98, 1.03)
    >>> tiny = line_fit([0.0, 1e-300, 2e-300, 3e-300], [1.0, 3.1, 4.9, 7.0])
    >>> float(f"{tiny.slope:.3g}")
    1.98e+300
    """
    return _line_fit(x, y, level, _Source.of(x, y))


def _determined(line, frame, what, unit, x_name):
    """Raise if the slope's interval holds 0 (an R^2 near 0) or lies below it, or R^2 < MIN_R_SQUARED.

    Constant forces give a slope of exactly 0 with no error, which the interval holds too.
    """
    lo, hi = line.slope_ci
    where = _where(frame)
    if hi < 0:
        raise DataError(
            f"{where}: {what} is negative, {line.slope:.4g} {unit} (interval [{lo:.3g}, {hi:.3g}]): the forces "
            f"fall as the {x_name} grow; check the signs of the file's columns"
        )
    if lo <= 0 <= hi:
        raise DataError(
            f"{where}: {what} is undetermined: R² = {line.r_squared:.3g} from {line.n} rows, and the slope's "
            f"{100 * line.level:g} % interval [{lo:.3g}, {hi:.3g}] {unit} holds 0: the forces do not follow the "
            f"{x_name}; check the file's columns"
        )
    if line.r_squared < MIN_R_SQUARED:
        raise DataError(
            f"{where}: the forces scatter more than they follow the {x_name}: the line of {what} explains "
            f"{100 * line.r_squared:.2g} % of their variance (R² = {line.r_squared:.3g} from {line.n} rows, under "
            f"{MIN_R_SQUARED:g}), so its {100 * line.level:g} % interval [{lo:.4g}, {hi:.4g}] {unit} is no test of a "
            "printed value; check the file's columns and the bench's noise"
        )


#: The rounding allowed a fitted rate at a limit, in units in the last place: the fit of data exactly at a limit (forces
#: of 0.001 to 0.005 N at 0.1 to 0.5 m/s, c = 0.01 N s/m) gives the limit to a few ulps (0.009999999999999998).
_LIMIT_ULPS = 4


def _outside(value, low, high):
    """True if ``value`` lies outside [low, high] by more than _LIMIT_ULPS units in the last place of the limit."""
    return value < low - _LIMIT_ULPS * math.ulp(low) or value > high + _LIMIT_ULPS * math.ulp(high)


def _shown_beside(value, limit):
    """``value`` to 3 significant digits, or to as many more as tell it from ``limit`` (0.0099999, not 0.01)."""
    for digits in range(3, 18):
        text = f"{value:.{digits}g}"
        if text != f"{limit:.{digits}g}":
            return text
    return repr(value)


def _within(line, frame, what, unit, limits, plausible, columns):
    """Raise if the slope lies outside ``limits``: ``what`` is no rate of a vehicle's spring or damper (see data).

    A slope within _LIMIT_ULPS of a limit is the limit, rounded (see _LIMIT_ULPS); a slope refused is shown
    with the digits that tell it from the limit, so that no message calls the limit itself outside the range.
    """
    low, high = limits
    if _outside(line.slope, low, high):
        where = _where(frame)
        conversions = frame.attrs.get("conversions", ()) if hasattr(frame, "attrs") else ()
        named = [next((o for o, si, _ in conversions if si == column), column) for column in columns]
        shown = _shown_beside(line.slope, low if line.slope < low else high)
        raise DataError(
            f"{where}: {what} is {shown} {unit}, outside the range allowed, {low:g} to {high:g} {unit}: "
            f"1000 times beyond any vehicle's ({plausible[0]:g} to {plausible[1]:g} {unit}); check the units of "
            f"{named[0]!r} and {named[1]!r}"
        )


def _not_constant(frame, rows, column, what, on=""):
    """Raise, before a fit, if the column ``column`` of ``rows`` holds one value: ``what`` (the forces) are all it.

    Constant forces fit the flat line exactly (R^2 = 1, slope 0 with no error), which determines no rate; constant
    x leave the slope undetermined. The message names the file, the column as the file writes it, and the value.
    """
    values = rows[column].to_numpy(dtype=float)
    if len(values) and np.all(values == values[0]):
        attrs = getattr(frame, "attrs", None) or {}
        where = _where(frame)
        named = next((o for o, si, _ in attrs.get("conversions", ()) if si == column), column)
        unit = column.partition("_")[2].replace("_per_", "/")
        raise DataError(
            f"{where}, column {named}{on}: the {what} are all the same value, {float(values[0])!r} {unit} in each of "
            f"the {len(values)} rows: a line through them determines no slope; check the file's columns"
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

    Raises
    ------
    suspension.data.DataError
        If the forces or the displacements are all one value, the fit is
        near-singular or overflows (see :func:`line_fit`), the
        slope's confidence interval holds 0 (an R^2 near 0: the forces do not
        determine a spring rate), R^2 is under :data:`MIN_R_SQUARED`, or the
        rate is outside
        :data:`suspension.data.SPRING_RATE_LIMITS`; the message names the file.

    Examples
    --------
    >>> from suspension.data import load_spring_test
    >>> from suspension.inputs import ROOT
    >>> fit = spring_rate(load_spring_test(ROOT / "data" / "spring_test.csv"))
    >>> fit.n, bool(fit.slope_ci[0] < fit.slope < fit.slope_ci[1])
    (13, True)
    """
    _not_constant(spring_test, spring_test, "displacement_m", "displacements")
    _not_constant(spring_test, spring_test, "force_N", "forces")
    line = line_fit(spring_test["displacement_m"], spring_test["force_N"], level)
    _determined(line, spring_test, "the spring rate k", "N/m", "displacements")
    columns = ("force_N", "displacement_m")
    _within(line, spring_test, "the spring rate k", "N/m", SPRING_RATE_LIMITS, SPRING_RATE_RANGE, columns)
    return line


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

    Raises
    ------
    suspension.data.DataError
        If a stroke's forces or velocities are all one value, its fit is
        near-singular or overflows (see :func:`line_fit`),
        its slope's confidence interval holds 0 (an R^2 near 0), its R^2 is
        under :data:`MIN_R_SQUARED`, or its
        coefficient is outside :data:`suspension.data.DAMPING_LIMITS`; the
        message names the file and the stroke.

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
            on = f" on the {stroke} stroke"
            _not_constant(damper_test, rows, "velocity_m_per_s", "velocities", on)
            _not_constant(damper_test, rows, "force_N", "forces", on)
            v, f = rows["velocity_m_per_s"], rows["force_N"]
            line = _line_fit(v, f, level, _Source.of(v, f, on))
            what = f"the {stroke} damping coefficient"
            _determined(line, damper_test, what, "N s/m", f"velocities{on}")
            columns = ("force_N", "velocity_m_per_s")
            _within(line, damper_test, what, "N s/m", DAMPING_LIMITS, DAMPING_RANGE, columns)
            out[stroke] = line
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


def _three_distinct(x):
    """True if ``x`` holds at least 3 distinct values (without sorting it)."""
    other = x != x[0]
    if not other.any():
        return False
    return bool((other & (x != x[int(np.argmax(other))])).any())


def curvature(x, y):
    """Test the residuals of a line for a trend: the t-test of a quadratic term.

    Fits ``y = b0 + b1 x + q x^2`` by ordinary least squares and tests ``q = 0``. A line
    that leaves a bow in its residuals (a progressive spring, a digressive damper) gives a
    significant ``q``; scatter about a straight line does not. The fit is made in ``x``
    centred and scaled to [-1, 1] and ``y`` scaled by a power of two, so that data of any
    size are fitted alike (see the module notes).

    Parameters
    ----------
    x, y : array_like
        The data, 1-D, of equal length, at least 4 points with at least 3 distinct ``x``.
        A column of a frame from :mod:`suspension.data` is named by its file and column in
        the messages.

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
    suspension.data.DataError
        (a ``ValueError``) If ``x`` spreads over less than :data:`MIN_RELATIVE_SPREAD` of
        its magnitude, its values stand at fewer than 3 places to rounding (a near-singular
        quadratic), or ``q`` or its standard error is beyond the range of a double.

    Examples
    --------
    >>> x = [0.0, 1.0, 2.0, 3.0, 4.0]
    >>> round(curvature(x, [0.0, 1.1, 4.0, 8.9, 16.0]).p_value, 6) < 0.05
    True
    """
    source = _Source.of(x, y)
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.ndim != 1 or x.shape != y.shape:
        raise ValueError(f"x and y must be 1-D arrays of equal length, got shapes {x.shape} and {y.shape}")
    if x.size < 4 or not _three_distinct(x):
        raise ValueError(f"a test of a quadratic term needs 4 points at 3 distinct x, got {x.size} points")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("x and y must be finite")
    ex, ey = _exponent(x), _exponent(y)
    xs, ys = _scaled(x, ex), _scaled(y, ey)
    _check_spread(x, xs, source)
    low, high = float(np.min(xs)), float(np.max(xs))
    middle, half = (low + high) / 2, (high - low) / 2
    u = (xs - middle) / half  # in [-1, 1]: the columns 1, u, u^2 are of one size, whatever x's offset
    design = np.column_stack([np.ones_like(u), u, u**2])
    coef, _, _, singular = np.linalg.lstsq(design, ys, rcond=None)
    if singular[-1] < MIN_RELATIVE_SPREAD * singular[0]:
        condition = float(singular[0]) / float(singular[-1]) if singular[-1] > 0 else math.inf
        raise DataError(
            f"{source.x_column}: the values stand at fewer than 3 places once rounding is allowed for (the "
            f"quadratic's design has a condition number of {condition:.2g}): the quadratic term is undetermined "
            "(a near-singular fit)"
        )
    dof = x.size - 3
    residual = ys - design @ coef
    sigma2 = float(residual @ residual) / dof
    cov = sigma2 * np.linalg.inv(design.T @ design)
    q, q_se = float(coef[2]) / half**2, float(np.sqrt(cov[2, 2])) / half**2
    t = q / q_se if q_se > 0 else (0.0 if q == 0 else float(np.copysign(np.inf, q)))
    p_value = float(2 * special.stdtr(dof, -abs(t)))  # = 2 scipy.stats.t.sf(|t|)
    q_unit = ey - 2 * ex  # q and q_se above are in units of y / 2^ey per (x / 2^ex)^2
    q, q_se = (_unscaled(value, q_unit, what, source) for value, what in ((q, "q"), (q_se, "q's standard error")))
    return Curvature(q=q, q_se=q_se, t=t, p_value=p_value, dof=dof)
