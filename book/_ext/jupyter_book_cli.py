"""Jupyter Book's command line, ``jupyter-book``, started 1.8 s sooner: ``make book`` and ``make pdf`` run it.

``python book/_ext/jupyter_book_cli.py build ...`` is ``jupyter-book build ...``: the same
``main`` of ``jupyter_book.cli.main``, the same arguments, the same exit status. The one
difference: the module ``rfc3987_syntax`` cannot be imported. jsonschema, which Jupyter Book
imports to validate ``_config.yml``, imports it when it is installed (JupyterLab's dependencies
install it, for ``make lab``) to check the "iri" string format, and it compiles 39 grammars as
it is imported, 1.8 s on this machine: a third of a build with nothing to do. Without it,
jsonschema registers no "iri" format check (its own fallback for a missing optional dependency),
and Jupyter Book validates its configuration without format checks in any case
(``jupyter_book.config.validate_yaml``), so nothing checked changes.
"""

import sys

sys.modules["rfc3987_syntax"] = None  # `import rfc3987_syntax` raises ImportError, which jsonschema catches

from jupyter_book.cli.main import main  # noqa: E402  (after the block above)

if __name__ == "__main__":
    sys.argv[0] = "jupyter-book"  # its messages name the command a reader knows
    sys.exit(main())
