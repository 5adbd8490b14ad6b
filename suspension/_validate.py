"""Argument checks shared by the modules of :mod:`suspension`.

Every public function checks its physical inputs here, so that a bad value
always produces the same kind of message: what was wrong, with which
parameter, and the offending value with its unit.
"""

import numpy as np

__all__ = [
    "as_float_array",
    "check_finite",
    "check_increasing",
    "check_nonnegative",
    "check_parameters",
    "check_positive",
    "check_scalar",
    "scalar",
    "scalar_parameters",
]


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


def check_parameters(m, c, k):
    """Check the mass (kg, > 0), damping coefficient (N s/m, >= 0) and stiffness (N/m, > 0).

    The public form of the check every function of :mod:`suspension.model` applies; returns the
    three as arrays.
    """
    return (
        check_positive(m, "mass", "m", "kg"),
        check_nonnegative(c, "damping coefficient", "c", "N s/m"),
        check_positive(k, "stiffness", "k", "N/m"),
    )


def check_scalar(value, name, symbol, unit=""):
    """Return ``value`` (already checked) as a float; raise ValueError unless it is a single number."""
    arr = as_float_array(value, name)
    if arr.size != 1:
        unit_text = f" in {unit}" if unit else ""
        raise ValueError(f"{name} must be a single number{unit_text}, got {symbol} of shape {arr.shape}")
    return float(arr.reshape(()))


def scalar(value, name, symbol, unit="", check=check_finite):
    """Apply ``check`` (one of the checks above), then require a single number; return a float.

    ``scalar(m, "mass", "m", "kg", check_positive)`` is ``check_scalar(check_positive(m, ...), ...)``
    with the same name, symbol and unit in both messages.
    """
    return check_scalar(check(value, name, symbol, unit), name, symbol, unit)


def scalar_parameters(m, c, k):
    """:func:`check_parameters`, then each a single number: ``m``, ``c`` and ``k`` as floats."""
    m, c, k = check_parameters(m, c, k)
    return (
        check_scalar(m, "mass", "m", "kg"),
        check_scalar(c, "damping coefficient", "c", "N s/m"),
        check_scalar(k, "stiffness", "k", "N/m"),
    )


def check_increasing(value, name, symbol, unit=""):
    """Return ``value`` as a 1-D array; raise ValueError naming the first element not above its predecessor."""
    arr = np.atleast_1d(as_float_array(value, name))
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array of increasing values, got {symbol} of shape {arr.shape}")
    bad = np.nonzero(~(np.diff(arr) > 0))[0]
    if bad.size:
        i = int(bad[0]) + 1
        unit_text = f" {unit}" if unit else ""
        raise ValueError(
            f"{name} must be increasing, got {symbol}[{i}]={float(arr[i])!r}{unit_text} "
            f"after {symbol}[{i - 1}]={float(arr[i - 1])!r}{unit_text}"
        )
    return arr
