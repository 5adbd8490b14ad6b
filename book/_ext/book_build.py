"""Sphinx extension for this book: rebuild what the data and the code feed, and stay offline.

1. Every page depends on the bench CSVs it reads (``suspension.paper.bench_csv``, so an
   environment override counts) and on the ``suspension`` package. Notebooks are executed when
   they are read, so an edit of a CSV or of the package makes the next ``make book`` re-read and
   re-execute every notebook and rewrite every page that pastes their results; a rebuild with
   nothing changed re-executes nothing.
2. Jupyter Book 1 always loads sphinx-thebe, which writes an inline script naming a CDN copy of
   thebe into every page (twice, which raises "Identifier 'THEBE_JS_URL' has already been
   declared" in the browser). This book has no live-code buttons, so those scripts are dropped,
   and any other script registered twice is kept once.
"""

import pathlib

from suspension import paper

PACKAGE = pathlib.Path(paper.__file__).resolve().parent


def inputs():
    """The files whose change must re-execute the notebooks."""
    return sorted({paper.bench_csv("spring").resolve(), paper.bench_csv("damper").resolve(), *PACKAGE.glob("*.py")})


def _note_inputs(app, docname, source):
    for path in inputs():
        app.env.note_dependency(str(path))


def _clean_scripts(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, kept = set(), []
    for script in scripts:
        filename = str(getattr(script, "filename", script))  # Sphinx 7 wraps scripts in _JavaScript
        attributes = getattr(script, "attributes", {})
        if "THEBE_JS_URL" in attributes.get("body", "") or filename.endswith("sphinx-thebe.js"):
            continue
        key = (filename, tuple(sorted(attributes.items())))
        if key not in seen:
            seen.add(key)
            kept.append(script)
    context["script_files"] = kept


def setup(app):
    app.connect("source-read", _note_inputs)
    app.connect("html-page-context", _clean_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
