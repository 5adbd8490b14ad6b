"""Helpers for the notebooks: glue numbers into the book with stable digits.

A number glued into the book is stored in the notebook's outputs as text, and
the nbval suite compares that text on every run. Rounding to 12 significant
digits keeps it identical across runs and machines while keeping far more
precision than any number the book prints.
"""

import numbers

import numpy as np

__all__ = ["glue", "stable"]

DIGITS = 12


def stable(value, digits=DIGITS):
    """Round a real number to ``digits`` significant digits (other values pass through).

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


def glue(name, value, digits=DIGITS):
    """Glue ``value`` under ``name`` for ``{glue:text}`` in the book, without displaying it.

    Real numbers are rounded with :func:`stable`; anything else (text, a
    figure, a table) is glued as it is.
    """
    from myst_nb import glue as _glue

    _glue(name, stable(value, digits), display=False)
