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


def pytest_collection_modifyitems(config, items):
    """Mark ``slow`` the tests of the modules that build, print, unpack or execute.

    The modules are those the mutation harness leaves out of its fast tier
    (``tests/mutation.py``, ``FAST_TIER_EXCLUDES``); ``make check`` runs the rest.
    """
    import pathlib

    import pytest

    from .mutation import FAST_TIER_EXCLUDES, ROOT

    slow = {ROOT / path for path in FAST_TIER_EXCLUDES}
    for item in items:
        if pathlib.Path(str(item.fspath)) in slow:
            item.add_marker(pytest.mark.slow)
