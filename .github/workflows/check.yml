# Every pull request: the fast tier, `make check` (lint, nbval, the unit and doctests that need no
# build; about 80 s on two cores once the environment is installed).
name: check

on:
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: check-${{ github.ref }}
  cancel-in-progress: true

jobs:
  check:
    runs-on: ubuntu-24.04
    # Debian with the exact Python of the stored outputs: the environment page prints the Python
    # version, and nbval compares it (tests/test_publishing.py checks the two agree).
    container: python:3.11.7-bookworm
    timeout-minutes: 30
    env:
      PIP_CACHE_DIR: /tmp/pip-cache
    steps:
      - uses: actions/checkout@v7
      - name: Restore pip's download cache
        uses: actions/cache@v5
        with:
          path: /tmp/pip-cache
          key: pip-${{ hashFiles('requirements.txt', 'pyproject.toml') }}
      - name: make check
        run: make check
