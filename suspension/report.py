"""Helpers for the notebooks: glue numbers into the book with stable digits.

A number glued into the book is stored in the notebook's outputs as text, and
the nbval suite compares that text on every run. Rounding to 12 significant
digits keeps it identical across runs and machines while keeping far more
precision than any number the book prints.
"""

import numbers
import re

import numpy as np

__all__ = ["Prose", "count", "glue", "glue_prose", "stable"]

DIGITS = 12


def stable(value, digits=DIGITS):
    """Round a real number to ``digits`` significant digits (other values pass through).

    Parameters
    ----------
    value : object
        A real number, or anything else.
    digits : int, optional
        Significant digits kept.

    Returns
    -------
    object
        ``value`` rounded, as a float, if it is a real number (booleans excepted); else ``value``.

    Examples
    --------
    >>> stable(3065.7971432448894)
    3065.79714324
    >>> stable(-0.0)
    0.0
    """
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        return value
    value = float(value)
    if value == 0 or not np.isfinite(value):
        return abs(value) if value == 0 else value
    return float(f"{value:.{digits - 1}e}")


def glue(name, value, digits=DIGITS):  # numpydoc ignore=EX01
    """Glue ``value`` under ``name`` for ``{glue:text}`` in the book, without displaying it.

    Real numbers are rounded with :func:`stable`; anything else (text, a
    figure, a table) is glued as it is.

    Parameters
    ----------
    name : str
        The key of ``{glue:text}`name``` in the book.
    value : object
        The value glued.
    digits : int, optional
        Significant digits of a real number.
    """
    from myst_nb import glue as _glue

    _glue(name, stable(value, digits), display=False)


class Prose(str):
    """A sentence computed from the data, glued as Markdown for ``{glue:md}`` on its own page.

    Its plain-text form, which ``{glue:text}`` pastes on other pages, drops the Markdown marks
    (backticks and asterisks).

    Examples
    --------
    >>> Prose("the file `mine.csv` is **yours**")
    the file mine.csv is yours
    """

    def _repr_markdown_(self):
        return str(self)

    def __repr__(self):
        return re.sub(r"[`*]", "", str(self))


def glue_prose(name, text):  # numpydoc ignore=EX01
    """Glue a computed sentence (Markdown) under ``name``, without displaying it.

    Parameters
    ----------
    name : str
        The key in the book.
    text : str
        The sentence, in Markdown.
    """
    from myst_nb import glue as _glue

    _glue(name, Prose(text), display=False)


def count(n, singular, plural=None):
    """``n`` and the noun that agrees with it.

    Parameters
    ----------
    n : int
        The count.
    singular : str
        The noun for one.
    plural : str, optional
        The noun for other counts (default: ``singular`` + "s").

    Returns
    -------
    str
        Such as ``"3 claims"``.

    Examples
    --------
    >>> count(1, "claim"), count(3, "claim"), count(0, "mass", "masses")
    ('1 claim', '3 claims', '0 masses')
    """
    return f"{n} {singular if n == 1 else plural or singular + 's'}"


def p_value(p):
    """A p-value as the book prints it, two significant digits.

    Parameters
    ----------
    p : float
        The p-value.

    Returns
    -------
    str
        Such as ``"p = 0.84"``.

    Examples
    --------
    >>> p_value(0.8383), p_value(1.234e-7)
    ('p = 0.84', 'p = 1.2e-07')
    """
    return f"p = {p:.2g}"


def interval_sentence(fit, printed, unit, what):
    """Whether a fitted slope's confidence interval contains the paper's printed value, in words.

    Parameters
    ----------
    fit : suspension.fit.LineFit
        The fit whose ``slope_ci`` and ``level`` are read.
    printed : float
        The paper's value.
    unit : str
        Its unit, such as ``"N/m"``.
    what : str
        The paper's name of the value, such as ``"k"``.

    Returns
    -------
    str
        One sentence.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> interval_sentence(SimpleNamespace(slope_ci=(3059.3, 3072.3), level=0.95), 3065, "N/m", "k")
    "The paper's k = 3065 N/m lies inside the 95 % confidence interval."
    >>> interval_sentence(SimpleNamespace(slope_ci=(19800.0, 20400.0), level=0.95), 3065, "N/m", "k")
    "The paper's k = 3065 N/m lies outside the 95 % confidence interval: these data do not give the paper's value."
    """
    lo, hi = fit.slope_ci
    level = f"{100 * fit.level:g} %"
    slack = 1e-9 * max(abs(lo), abs(hi), abs(printed))  # rounding of an interval of zero width
    if lo - slack <= printed <= hi + slack:
        return f"The paper's {what} = {printed:g} {unit} lies inside the {level} confidence interval."
    return (
        f"The paper's {what} = {printed:g} {unit} lies outside the {level} confidence interval: "
        "these data do not give the paper's value."
    )


def curvature_sentence(test, bends_up, bends_down, alpha):
    """The curvature test of a line fit (:func:`suspension.fit.curvature`), in words.

    Parameters
    ----------
    test : suspension.fit.Curvature
        The test's result.
    bends_up, bends_down : str
        What a significant positive or negative quadratic term means for these data, such as
        ``"progressive: it stiffens as it is loaded"``.
    alpha : float
        The significance level.

    Returns
    -------
    str
        One or two sentences.

    Examples
    --------
    >>> from suspension.fit import curvature
    >>> test = curvature([0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 2.1, 2.9, 4.0])
    >>> curvature_sentence(test, "bent up", "bent down", 0.05)[:30]
    'The residuals show no trend by'
    """
    name = "the t-test of a quadratic term fitted beside the line"
    if not test.significant:
        return (
            f"The residuals show no trend by {name} ({p_value(test.p_value)}, not below {alpha:g}): "
            "a straight line describes these data."
        )
    shape = bends_up if test.q > 0 else bends_down
    return (
        f"The residuals bow: by {name} the bend is significant ({p_value(test.p_value)} < {alpha:g}). "
        f"Over the tested range the data are {shape}, and the slope of a line is an average over it."
    )
