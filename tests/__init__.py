"""The project's tests (``make test``); ``tests/mutation.py`` is the mutation harness of ``make mutation``."""

import importlib.util
import pathlib


def load_book_build():
    """The book's Sphinx extension, ``book/_ext/book_build.py``, loaded from its file (it is not a package)."""
    path = pathlib.Path(__file__).resolve().parents[1] / "book" / "_ext" / "book_build.py"
    spec = importlib.util.spec_from_file_location("book_build", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
