"""The project's tests (``make test``); ``tests/mutation.py`` is the mutation harness of ``make mutation``."""

import importlib.util
import pathlib

EXTENSIONS = pathlib.Path(__file__).resolve().parents[1] / "book" / "_ext"


def load_extension(name):
    """A module of ``book/_ext`` (the book's Sphinx extensions and tools), loaded afresh from its file.

    The folder is not a package: Sphinx and ``make`` run its files by path.
    """
    spec = importlib.util.spec_from_file_location(name, EXTENSIONS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
