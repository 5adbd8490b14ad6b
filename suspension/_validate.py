"""Argument checks shared by the modules of :mod:`suspension`.

Every public function checks its physical inputs here, so that a bad value
always produces the same kind of message: what was wrong, with which
parameter, and the offending value with its unit.
"""

import numpy as np

__all__ = ["as_float_array", "check_finite", "check_nonnegative", "check_positive"]


def as_float_array(value, name):
    """Return ``value`` as a float64 array, or raise ValueError naming it."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array of numbers, got {value!r}") from None
    return arr


def _first_bad(arr, bad):
    """Describe the first element of ``arr`` where ``bad`` is true."""
    if arr.ndim == 0:
        return repr(float(arr)), ""
    index = tuple(int(i) for i in np.argwhere(bad)[0])
    where = f" (at index {index[0] if len(index) == 1 else index})"
    return repr(float(arr[index])), where


def _check(value, name, symbol, unit, bad_of, requirement):
    arr = as_float_array(value, name)
    bad = ~np.isfinite(arr) | bad_of(arr)
    if np.any(bad):
        shown, where = _first_bad(arr, bad)
        unit_text = f" {unit}" if unit else ""
        raise ValueError(f"{name} must be {requirement}, got {symbol}={shown}{unit_text}{where}")
    return arr


def check_finite(value, name, symbol, unit=""):
    """Return ``value`` as an array; raise ValueError if any element is NaN or infinite."""
    return _check(value, name, symbol, unit, lambda a: np.zeros(a.shape, bool), "finite")


def check_positive(value, name, symbol, unit=""):
    """Return ``value`` as an array; raise ValueError unless every element is finite and > 0."""
    return _check(value, name, symbol, unit, lambda a: ~(a > 0), "positive and finite")


def check_nonnegative(value, name, symbol, unit=""):
    """Return ``value`` as an array; raise ValueError unless every element is finite and >= 0."""
    return _check(value, name, symbol, unit, lambda a: ~(a >= 0), "non-negative and finite")
