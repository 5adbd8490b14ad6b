"""Provenance in every page of the book: version, commit, build date, licences, how to cite.

Loaded by ``book_build``. At ``config-inited`` it reads the version from ``pyproject.toml``,
the commit from git (``git describe``-like: the short hash, with ``+changes`` when the
working tree differs from it; "not a git checkout" in an unpacked archive) and the build date
(``SOURCE_DATE_EPOCH`` when set, for reproducible builds, else today, UTC). It writes them
into the page footer and offers them to the pages as MyST substitutions: ``{{ version }}``,
``{{ commit }}``, ``{{ build_date }}`` and ``{{ citation }}`` (the text of
``CITATION.cff``'s preferred form). Numbers that the build pastes into the text are set in
bold (class ``pasted-number``, ``static/provenance.css``); pasted sentences are not.
"""

import datetime
import os
import pathlib
import re
import subprocess
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
AUTHORS = "The suspension reproduction project"
LICENCES = "code MIT, text and figures CC BY 4.0, data CC0 1.0"


def version(root=ROOT):
    """The project's version, from ``pyproject.toml``."""
    return tomllib.loads((root / "pyproject.toml").read_text())["project"]["version"]


def commit(root=ROOT):
    """The commit the book is built from: short hash, ``+changes`` if the tree differs."""
    try:
        head = subprocess.run(
            ["git", "rev-parse", "--short=12", "HEAD"], cwd=root, capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"], cwd=root, capture_output=True, text=True
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "not a git checkout"
    return head + ("+changes" if dirty else "")


def build_date():
    """Today (UTC), or the date of ``SOURCE_DATE_EPOCH`` when set."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    moment = datetime.datetime.fromtimestamp(int(epoch), datetime.UTC) if epoch else datetime.datetime.now(datetime.UTC)
    return moment.date().isoformat()


def citation(root=ROOT, when=None):
    """How to cite the reproduction, from ``CITATION.cff`` (title, version, year)."""
    text = (root / "CITATION.cff").read_text()
    fields = dict(
        line.split(":", 1)
        for line in text.splitlines()
        if line and not line.startswith((" ", "-", "#")) and ":" in line
    )
    title = fields["title"].strip().strip('"')
    year = (when or build_date())[:4]
    return f"{AUTHORS} ({year}). *{title}*, version {version(root)}."


def _config_inited(app, config):
    facts = dict(version=version(), commit=commit(), build_date=build_date(), citation=citation())
    substitutions = dict(getattr(config, "myst_substitutions", {}) or {})
    substitutions.update(facts)
    config.myst_substitutions = substitutions
    options = dict(config.html_theme_options or {})
    options["extra_footer"] = (
        f"<p>{AUTHORS}. Version {facts['version']}, commit <code>{facts['commit']}</code>, "
        f"built {facts['build_date']}. Licences: {LICENCES}. "
        "A reproduction of T. Rusianto (2023), Int. J. of Difference Equations 18(1), 49–57.</p>"
    )
    config.html_theme_options = options
    config.html_static_path = [*config.html_static_path, str(pathlib.Path(__file__).parent / "static")]


def _mark_numbers(app, doctree, docname):
    """Class ``pasted-number`` on pasted text that is a number (and its unit), not a sentence."""
    from docutils import nodes

    for node in doctree.findall(nodes.inline):
        if "pasted-text" in node["classes"] and not re.search(r"[A-Za-z]{3,}", node.astext()):
            node["classes"].append("pasted-number")


def _titles_for_docnames(app, doctree, docname):
    """Links that show a bare docname (MyST-NB's execution table) show the page's title."""
    from docutils import nodes

    titles = app.env.titles
    for node in list(doctree.findall(nodes.inline)):
        text = node.astext()
        if "doc" in node["classes"] and text in titles and isinstance(node.parent, nodes.reference):
            node.children = [nodes.Text(titles[text].astext())]


def setup(app):
    app.connect("config-inited", _config_inited, priority=900)
    app.connect("doctree-resolved", _mark_numbers)
    app.connect("doctree-resolved", _titles_for_docnames, priority=900)
    app.add_css_file("provenance.css")  # numbers pasted in by the build, in bold
    return {"parallel_read_safe": True, "parallel_write_safe": True}
