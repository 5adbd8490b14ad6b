"""The constants of Rusianto (2023), as printed, and the locations of the bench data.

Every notebook takes its inputs from here, so that one change (or one
environment variable) points the whole book at other data.
"""

import os
import pathlib

__all__ = [
    "C",
    "DAMPER_CSV",
    "FIG4_MASSES",
    "FIG5_MASS",
    "FIG5_ZETA",
    "K",
    "SPRING_CSV",
    "SPRING_TEST_MAX_LOAD",
    "V0",
    "X0",
    "bench_csv",
]

#: Spring rate reported from the spring load test, Figure 2 (N/m).
K = 3065.0
#: Damping coefficient reported from the rebound stroke, Figure 3 (N s/m).
C = 700.0
#: Largest load of the spring test (N): "the load apply from 0 to 300 N".
SPRING_TEST_MAX_LOAD = 300.0
#: Initial displacement (m) and velocity (m/s), the paper's "boundary conditions".
X0 = 0.1
V0 = 0.0
#: Masses of Figure 4 (kg): 30 kg (overdamped), 40 kg (the paper's "critical" mass), 50 kg.
FIG4_MASSES = (30.0, 40.0, 50.0)
#: Damping ratio and mass of Figure 5.
FIG5_ZETA = 0.25
FIG5_MASS = 640.0

_DATA = pathlib.Path(__file__).resolve().parents[1] / "data"


def bench_csv(which):
    """Path of a bench CSV: ``$SUSPENSION_SPRING_CSV`` / ``$SUSPENSION_DAMPER_CSV`` if set, else ``data/``.

    Parameters
    ----------
    which : {'spring', 'damper'}

    Returns
    -------
    pathlib.Path
    """
    if which not in ("spring", "damper"):
        raise ValueError(f"which must be 'spring' or 'damper', got {which!r}")
    default = _DATA / f"{which}_test.csv"
    return pathlib.Path(os.environ.get(f"SUSPENSION_{which.upper()}_CSV", default))


#: The committed (reconstructed) bench data, unless overridden by the environment.
SPRING_CSV = bench_csv("spring")
DAMPER_CSV = bench_csv("damper")
