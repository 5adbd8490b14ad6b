"""The assumptions of the chapters that go beyond the paper (none of them is the paper's).

A small twin-shock commuter motorcycle with one rider, ridden at a steady speed over ISO 8608
roads. These are the configured values; `suspension.inputs` resolves them, an environment
variable overriding each (``SUSPENSION_RIDER_MASS`` and so on), and derives the mass per shock.
"""

__all__ = [
    "MACHINE_MASS",
    "REAR_SHARE",
    "REAR_SHOCKS",
    "REAR_UNSPRUNG_MASS",
    "RIDER_MASS",
    "ROAD_CLASSES",
    "SEED",
    "SPEED_KMH",
    "TYRE_STIFFNESS",
]

MACHINE_MASS = 100.0  # kg, a small commuter motorcycle
RIDER_MASS = 70.0  # kg
REAR_SHARE = 0.6  # share of the total weight on the rear wheel
REAR_UNSPRUNG_MASS = 15.0  # kg, wheel, tyre, brake and swing arm below the rear shocks
REAR_SHOCKS = 2  # twin rear shocks share the load
# N/m, radial (vertical) stiffness of the rear tyre of a small motorcycle, for the quarter car
# (suspension.quarter_car). An assumption without a checked source: no table of tyre stiffness
# was available to this project. The ride-comfort chapter halves and doubles it and reports what
# changes. Per shock of the twin-shock rear, a quarter car takes half of it, as it takes half of
# REAR_UNSPRUNG_MASS.
TYRE_STIFFNESS = 150e3
SPEED_KMH = 50.0  # km/h
ROAD_CLASSES = ("A", "B", "C")  # ISO 8608: very good, good, average
SEED = 2023  # seed of the random road profiles
