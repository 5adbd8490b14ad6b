"""Provenance in every page of the book: version, commit, build date, licences, how to cite.

Loaded by ``book_build``. It reads the version from ``pyproject.toml``, the commit from git
(``git describe``-like: the short hash, with ``+changes`` when the working tree differs from it;
"not a git checkout" in an unpacked archive) and the build date (``SOURCE_DATE_EPOCH`` when set,
for reproducible builds, else today, UTC), and writes them into the page footer. The pages name
them with the role ``{provenance}`commit``` (also ``build_date``, ``version`` and ``citation``,
the text of ``CITATION.cff``'s preferred form), which is filled in as each page is written: the
commit and the date are not part of what Sphinx reads, so a new commit, an edited data file or a
new day changes the pages' footers and these words, and re-executes no notebook. What the build
pastes into the text takes the weight of the text around it (``static/provenance.css``): bold is
emphasis, not a mark of computed numbers.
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
    """Today (UTC), or the date of ``SOURCE_DATE_EPOCH`` when set (whole seconds since 1970)."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is None:
        return datetime.datetime.now(datetime.UTC).date().isoformat()
    try:
        if not re.fullmatch(r"[0-9]+", epoch.strip()):  # int() reads '１７００' and '1_700' too
            raise ValueError
        seconds = int(epoch.strip())
        return datetime.datetime.fromtimestamp(seconds, datetime.UTC).date().isoformat()
    except (ValueError, OverflowError, OSError):
        from suspension.inputs import _shown  # the value quoted as a setting's is: a long one cut, with its length

        raise ValueError(
            f"SOURCE_DATE_EPOCH={_shown(epoch)}: not a build time (whole seconds since 1970-01-01, such as 1700000000)"
        ) from None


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


def facts():
    """The provenance of this build, by the names the role ``{provenance}`` takes."""
    return dict(version=version(), commit=commit(), build_date=build_date(), citation=citation())


def _config_inited(app, config):
    from sphinx.errors import ConfigError

    try:
        app.provenance = facts()
    except ValueError as err:
        raise ConfigError(str(err)) from None
    # only the version, which changes with a release, is read with the pages
    substitutions = dict(getattr(config, "myst_substitutions", {}) or {})
    substitutions["version"] = app.provenance["version"]
    config.myst_substitutions = substitutions
    facts_ = app.provenance
    options = dict(config.html_theme_options or {})
    options["extra_footer"] = (
        f"<p>{AUTHORS}. Version {facts_['version']}, commit <code>{facts_['commit']}</code>, "
        f"built {facts_['build_date']}. Licences: {LICENCES}. "
        "A reproduction of T. Rusianto (2023), Int. J. of Difference Equations 18(1), 49–57.</p>"
    )
    config.html_theme_options = options
    config.html_static_path = [*config.html_static_path, str(pathlib.Path(__file__).parent / "static")]


def provenance_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``{provenance}`commit```: a placeholder that :func:`_fill_provenance` fills as the page is written."""
    from docutils import nodes

    if text not in ("version", "commit", "build_date", "citation"):
        message = inliner.reporter.error(f"provenance: unknown fact {text!r} (version, commit, build_date, citation)")
        return [inliner.problematic(rawtext, rawtext, message)], [message]
    return [nodes.inline(rawtext, text, classes=["provenance"], provenance=text)], []


def _fill_provenance(app, doctree, docname):
    """Write the commit, the date, the version and the citation of this build into their placeholders."""
    from docutils import nodes

    for node in list(doctree.findall(nodes.inline)):
        name = node.get("provenance")
        if name is None:
            continue
        value = app.provenance[name]
        if name == "citation":  # the title in italics, as CITATION.cff's preferred form has it
            before, title, after = value.split("*")
            node.children = [nodes.Text(before), nodes.emphasis(title, title), nodes.Text(after)]
        else:
            node.children = [nodes.Text(value)]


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
    app.add_role("provenance", provenance_role)
    app.connect("doctree-resolved", _fill_provenance)
    app.connect("doctree-resolved", _titles_for_docnames, priority=900)
    app.add_css_file("provenance.css")  # pasted text in the weight of the text around it
    return {"parallel_read_safe": True, "parallel_write_safe": True}
