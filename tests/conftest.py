"""Test configuration for hypothesis.

No deadline: a test's result, not its speed on a shared machine, decides whether it passes (the
benchmarks time the code). In CI hypothesis is also derandomized, so that a CI run is
reproducible.
"""

import os

from hypothesis import settings

settings.register_profile("local", deadline=None)
settings.register_profile("ci", derandomize=True, database=None, deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else "local")
