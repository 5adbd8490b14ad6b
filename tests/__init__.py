"""The project's tests (``make test``); ``tests/mutation.py`` is the mutation harness of ``make mutation``."""

import importlib.util
import pathlib

import pytest

EXTENSIONS = pathlib.Path(__file__).resolve().parents[1] / "book" / "_ext"


def load_extension(name):
    """A module of ``book/_ext`` (the book's Sphinx extensions and tools), loaded afresh from its file.

    The folder is not a package: Sphinx and ``make`` run its files by path.
    """
    spec = importlib.util.spec_from_file_location(name, EXTENSIONS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def reads_the_build(page):
    """Mark a test that reads the built book: skipped until ``page`` exists, and ``slow``.

    ``make check`` builds nothing, so it runs none of them even where an earlier ``make book``
    left a build; ``make test`` runs them on the build it has just made.
    """

    def mark(test):
        return pytest.mark.slow(pytest.mark.skipif(not page.exists(), reason="the book is not built: make book")(test))

    return mark


def lift_fig5_mass_check(monkeypatch):
    """Let the chapters take any mass of Figure 5, as they did before it was checked against the masses' range.

    For the tests of a chapter's numerics on bench files beyond what the inputs now let through (no damping
    ratio of ``SUSPENSION_ZETA``'s range gives them a Figure 5 mass of 1 to 1000 kg): the chapters stay bounded
    there too. The chapters read ``suspension.chapters.bench.fig5_mass`` when they run, so the patch reaches them.
    """
    from suspension import model
    from suspension.chapters import bench

    monkeypatch.setattr(
        bench, "fig5_mass", lambda zeta, k, c, files=None: float(model.mass_for_damping_ratio(zeta, c, k))
    )
