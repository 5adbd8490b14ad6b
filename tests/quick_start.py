"""A pytest plugin that starts every pytest process (and xdist worker) about 2 s sooner.

``pyproject.toml`` loads it with ``-p`` in ``addopts``, so it runs before the installed plugins.
nbval imports nbformat, which imports jsonschema, which imports ``rfc3987_syntax`` when it is
installed (JupyterLab's dependencies install it) and compiles 39 grammars as it is imported.
The module is made unimportable here, as ``book/_ext/jupyter_book_cli.py`` does for the book's
builds, and for the same reason: jsonschema then registers no "iri" string-format check (its own
fallback for a missing optional dependency), and the notebook schema that nbformat validates
against uses no such format, so nothing checked changes.
"""

import sys

sys.modules.setdefault("rfc3987_syntax", None)  # `import rfc3987_syntax` raises ImportError, which jsonschema catches
