"""The assumptions of the chapters that go beyond the paper (none of them is the paper's).

A small twin-shock commuter motorcycle with one rider, ridden at a steady speed over ISO 8608
roads. Change them here and every chapter beyond the paper follows.
"""

__all__ = [
    "MACHINE_MASS",
    "REAR_SHARE",
    "REAR_SHOCKS",
    "REAR_UNSPRUNG_MASS",
    "RIDER_MASS",
    "ROAD_CLASSES",
    "SEED",
    "SPEED",
    "mass_per_shock",
]

MACHINE_MASS = 100.0  # kg, a small commuter motorcycle
RIDER_MASS = 70.0  # kg
REAR_SHARE = 0.6  # share of the total weight on the rear wheel
REAR_UNSPRUNG_MASS = 15.0  # kg, wheel, tyre, brake and swing arm below the rear shocks
REAR_SHOCKS = 2  # twin rear shocks share the load
SPEED = 50 / 3.6  # m/s, 50 km/h
ROAD_CLASSES = ("A", "B", "C")  # ISO 8608: very good, good, average
SEED = 2023  # seed of the random road profiles


def mass_per_shock():
    """Sprung mass carried by one rear shock (kg).

    Examples
    --------
    >>> mass_per_shock()
    43.5
    """
    return ((MACHINE_MASS + RIDER_MASS) * REAR_SHARE - REAR_UNSPRUNG_MASS) / REAR_SHOCKS
