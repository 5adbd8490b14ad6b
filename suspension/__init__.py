"""Numerics for the reproduction of Rusianto (2023), a damped motorcycle suspension.

Modules
-------
model
    The free vibration m x'' + c x' + k x = 0: roots, damping ratio, exact response.
"""

from . import model

__all__ = ["model"]
__version__ = "0.1.0"
