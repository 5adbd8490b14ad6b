"""The constants of Rusianto (2023), as printed.

These are the paper's values, for comparison with what the bench data give. The inputs
of the book (the bench files, the masses of Figures 4 and 5, the initial conditions) are
resolved by :mod:`suspension.inputs`, which takes its configured values from here.
"""

__all__ = [
    "C",
    "CRITICAL_MASS",
    "FIG4_MASSES",
    "FIG5_MASS",
    "FIG5_ZETA",
    "K",
    "SPRING_TEST_MAX_LOAD",
    "V0",
    "X0",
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
#: Masses of Figure 4 (kg), as its text names them: 30 kg (overdamped) and 50 kg (underdamped).
FIG4_MASSES = (30.0, 50.0)
#: The mass the paper finds for critical damping: "let c = 2 sqrt(mk) give solution for m = 40 kg".
CRITICAL_MASS = 40.0
#: Damping ratio and mass of Figure 5.
FIG5_ZETA = 0.25
FIG5_MASS = 640.0
