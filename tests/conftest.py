"""Test configuration: hypothesis is derandomized in CI, so that a CI run is reproducible."""

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, database=None)
if os.environ.get("CI"):
    settings.load_profile("ci")
