"""Sphinx extension for this book: re-execute what the inputs feed, build from this project, stay offline.

1. **Inputs tracked by content.** While a notebook executes, its kernel records every input it
   uses in a log (``suspension.inputs``: each setting read, such as the path of a bench file,
   and each file loaded, with the SHA-256 of its bytes). The records are kept with the build
   environment. At the next build a notebook is re-executed when one of its records no longer
   holds: an environment variable now names another file or value, or a file it read was
   edited, including a switch back to an earlier file. Pages that paste results of a
   re-executed notebook (``{glue:text}`` with ``notebook.ipynb::key``) are rewritten with it.
   Every notebook also depends on the ``suspension`` package, so an edit of the package
   re-executes them all. Inputs are checked before anything is read: an empty variable or a
   missing file stops the build with a message naming the variable.
2. **This project's code.** The build stops if the ``suspension`` it imports is not the one in
   the folder being built (a copied project whose environment still points at the original).
3. **Notebooks executed in parallel.** Before Sphinx reads the pages it found outdated, the
   notebooks among them that MyST-NB would execute are executed, as many at a time as there are
   cores, each in a fresh kernel of its own, started in its folder, with an input log of its own
   (``execute.py``, :func:`execute.execute_all`). Each page is then read from that execution, as
   from nbval's below, instead of MyST-NB executing it. MyST-NB executes notebooks one after
   another, and most of a notebook's time is its kernel starting and importing, which two cores
   do two at a time. The records are MyST-NB's: the log says ``Executing notebook using local
   CWD`` and ``Executed notebook in ... seconds`` for each notebook, and the execution table
   names the method ``force``, the configured one, with the runtime and the time it finished.
   A notebook whose execution fails there is left to MyST-NB, which executes it again and
   reports the error as a build without this step does (the strict build stops, naming the
   notebook, with the failing cell's traceback). Notebooks that set their own execution
   options in their metadata, and any execution mode but ``force``, are left to MyST-NB.
4. **One execution per notebook in make test.** ``make test`` runs nbval before the build, and
   keeps nbval's execution of each notebook (``tests/nbval_record.py``: ``_build/nbval``). A
   notebook is then shown as nbval executed it, not executed again, if the notebook file, every
   file of the package and every input that execution recorded are still what they were. The
   execution table names the method ``nbval``.
5. **Data warnings.** A notebook's warnings about its data (``suspension.inputs.warn``) are
   printed in the build log as they are shown in the book.
6. **Names shown as typed.** A name the user supplies (a bench file's path, pasted under a key
   ending in ``suspension.inputs.NAME_KEYS``) is kept from Sphinx's smart quotes, which would
   print ``O'Brien "q"...--x.csv`` as ``O’Brien “q”…–x.csv``: ``{glue:text}`` is MyST-NB's role,
   whose node for such a key is marked not smart-quotable, and of class ``pasted-name``.
7. **A number keeps its unit.** A number typed in the Markdown before its unit ("640 kg",
   "700 N s/m") is joined to it by a no-break space, as :mod:`suspension.quantities` joins the
   pasted ones (:class:`UnitSpaces`), so that no line of the HTML or the PDF ends between them.
   Code, maths, raw HTML and the names the user supplies are left as they are.
8. Jupyter Book 1 always loads sphinx-thebe, which writes an inline script naming a CDN copy of
   thebe into every page (twice, which raises "Identifier 'THEBE_JS_URL' has already been
   declared" in the browser). This book has no live-code buttons, so those scripts are dropped,
   and any other script registered twice is kept once.
"""

import fcntl
import json
import os
import pathlib
import posixpath
import re
import shutil
import tempfile

from docutils import nodes
from myst_nb.ext.glue.roles import PasteTextRole
from myst_nb.sphinx_ import NbMetadataCollector
from sphinx.errors import ConfigError
from sphinx.transforms import SphinxTransform
from sphinx.util import logging
from sphinx.util.console import bold, red

from suspension import inputs, quantities

LOGGER = logging.getLogger(__name__)
PACKAGE = pathlib.Path(inputs.__file__).resolve().parent
# A page pastes results of a notebook: {glue:text}`../notebooks/x.ipynb::key` or :doc: ../notebooks/x.ipynb
GLUE_SOURCE = re.compile(r"([\w./-]+)\.ipynb::|:doc:\s*([\w./-]+)\.ipynb")


def package_files():
    """The files of the ``suspension`` package: every notebook depends on them."""
    return sorted(PACKAGE.rglob("*.py"))  # the chapters subpackage included


def execution_digests(path):
    """What an execution of the notebook ``path`` is made from, besides the inputs it reads.

    ``{"notebook": {name: sha256}, "package": {name: sha256}}``: the SHA-256 of the notebook file
    and of each file of the package, named by their paths in the project. tests/nbval_record.py
    keeps it with nbval's execution, and :func:`nbval_execution` shows that execution only while
    it still holds.
    """
    root = PACKAGE.parent

    def named(paths):
        return {
            (p.resolve().relative_to(root).as_posix() if p.resolve().is_relative_to(root) else str(p)): inputs.sha256(p)
            for p in paths
        }

    return {"notebook": named([path]), "package": named(package_files())}


def glue_sources(docname, text):
    """The notebooks (as docnames) whose results the page ``docname`` pastes."""
    folder = posixpath.dirname(docname)
    return {posixpath.normpath(posixpath.join(folder, a or b)) for a, b in GLUE_SOURCE.findall(text)}


def _check(app):
    root = pathlib.Path(app.srcdir).resolve()
    if inputs.ROOT != root:
        raise ConfigError(
            f"the suspension package is imported from {inputs.ROOT}, not from the project being built "
            f"({root}): its code and data would be the other folder's. Run make book, which puts this "
            f"project first on PYTHONPATH, or reinstall: rm -rf .venv && make book"
        )
    try:
        inputs.current()
    except inputs.InputError as err:
        raise ConfigError(f"input of the book: {err}") from None
    remove_stale_logs()
    app.suspension_logs = tempfile.mkdtemp(prefix=f"{LOG_PREFIX}{os.getpid()}-")
    app.suspension_alive = _hold(pathlib.Path(app.suspension_logs) / ALIVE)
    app.suspension_executed = {}  # docname: (notebook, record) of an execution the build shows
    app.suspension_ahead = {}  # docname: the same, executed in parallel before the reading
    for attribute in ("suspension_inputs", "suspension_glue"):
        if not hasattr(app.env, attribute):
            setattr(app.env, attribute, {})


#: The temporary folders of the input logs are named for the process of the build that made them.
LOG_PREFIX = "suspension-inputs-"
#: The file in such a folder that its build holds locked (flock) while it runs: the kernel lets the lock go
#: when the process ends, however it ends, and it is seen from any process that shares the folder.
ALIVE = ".alive"


def _hold(path):
    """Open ``path`` and lock it (flock, exclusive): the open file, which holds the lock while it stays open."""
    held = open(path, "w")
    fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
    return held


def _running(folder):
    """Whether the build that made ``folder`` still runs: its lock is held, or, in a folder without one (an older
    build's, or one made a moment ago), its process number is that of a running process."""
    try:
        with open(folder / ALIVE) as alive:
            fcntl.flock(alive, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except FileNotFoundError:
        pass
    except BlockingIOError:
        return True  # another process holds it: a build in another process namespace, say
    else:
        return False  # nobody holds it: the build ended (a number seen running is another process's)
    pid = folder.name.removeprefix(LOG_PREFIX).split("-", 1)[0]
    if not pid.isdigit():
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # another user's running process
    return True


def remove_stale_logs(folder=None):
    """Remove the input-log folders of builds that were killed (their lock is free, or their process gone).

    A folder is named ``suspension-inputs-<pid>-<random>`` and holds the file :data:`ALIVE`, which its
    build keeps locked. A folder whose lock nobody holds is removed; one without the file (an older
    build's) is removed if its process no longer runs or its name carries no process number.

    Parameters
    ----------
    folder : path-like, optional
        Where to look; the temporary folder by default.

    Returns
    -------
    list of pathlib.Path
        The folders removed.
    """
    removed = []
    for path in pathlib.Path(folder or tempfile.gettempdir()).glob(f"{LOG_PREFIX}*"):
        if path.is_dir() and not _running(path):
            shutil.rmtree(path, ignore_errors=True)
            removed.append(path)
    return removed


def nbval_execution(folder, path):
    """nbval's execution of the notebook ``path`` kept in ``folder``, if it still holds, else None.

    Returns ``(notebook, record)``: the executed notebook (a dict, marked not to be executed again)
    and its record (``tests/nbval_record.py``).
    """
    try:
        record = json.loads((folder / f"{path.stem}.json").read_text())
        notebook = json.loads((folder / f"{path.stem}.ipynb").read_text())
    except (OSError, ValueError):
        return None
    if {key: record.get(key) for key in ("notebook", "package")} != execution_digests(path):
        return None
    records = [json.loads(line) for line in record["log"].splitlines() if line.strip()]
    if inputs.changed([r for r in records if "warning" not in r]):
        return None
    notebook.setdefault("metadata", {}).setdefault("mystnb", {})["execution_mode"] = "off"
    return notebook, record


def _log_path(app, docname, suffix=".jsonl"):
    return pathlib.Path(app.suspension_logs) / (docname.replace("/", "__") + suffix)


def _nbval_folder(app):
    return pathlib.Path(app.outdir).parent / "nbval"


def to_execute(app, env, docnames):
    """The notebooks among ``docnames`` that MyST-NB would execute, and this extension does: ``[(docname, path)]``.

    Those whose execution nbval kept are shown as it is; those that MyST-NB would not execute
    (an exclude pattern), and those that it executes its own way (an execution mode other than
    ``force``, execution in a temporary folder, options in the notebook's metadata), are left to
    MyST-NB.
    """
    config = env.mystnb_config  # MyST-NB's settings (nb_execution_mode and the others)
    if config.execution_mode != "force" or config.execution_in_temp:
        return []
    todo = []
    for docname in docnames:
        path = pathlib.Path(env.doc2path(docname))
        if path.suffix != ".ipynb" or nbval_execution(_nbval_folder(app), path) is not None:
            continue
        if any(pathlib.PurePosixPath(path.as_posix()).match(p) for p in config.execution_excludepatterns):
            continue
        try:
            metadata = json.loads(path.read_text(encoding="utf-8")).get("metadata", {})
        except (OSError, ValueError):
            continue  # MyST-NB reports what is wrong with the file
        if config.metadata_key in metadata or "execution" in metadata:
            continue  # the notebook sets options of its own: MyST-NB applies them
        todo.append((docname, path))
    return todo


def _execute_ahead(app, env, docnames):
    """Execute the notebooks about to be read, as many at a time as there are cores (module notes, 3)."""
    import execute  # book/_ext/execute.py, beside this file (Sphinx puts the folder on sys.path)

    app.suspension_ahead = {}
    exec_data = {name: data.get("exec_data") or {} for name, data in NbMetadataCollector.get_doc_data(env).items()}

    def slowest_first(item):  # by the last build's runtimes, so that a short one ends the build's wait
        return -(exec_data.get(item[0], {}).get("runtime") or float("inf"))  # never executed: first

    todo = {path: docname for docname, path in sorted(to_execute(app, env, docnames), key=slowest_first)}
    if not todo:
        return
    jobs = min(execute.cores(), len(todo))
    LOGGER.info(bold(f"executing {len(todo)} notebooks, {jobs} at a time: ") + "each in a kernel of its own")
    logs = {path: _log_path(app, docname, ".ahead.jsonl") for path, docname in todo.items()}
    base = {key: value for key, value in os.environ.items() if key != inputs.LOG_VARIABLE}

    def environment(path):
        logs[path].write_text("")
        return {**base, inputs.LOG_VARIABLE: str(logs[path])}  # this kernel's own input log

    def started(path):
        LOGGER.info("Executing notebook using local CWD [mystnb]", location=todo[path])

    def finished(result):
        docname, log = todo[result.path], logs[result.path]
        text = log.read_text() if log.exists() else ""
        log.unlink(missing_ok=True)
        if result.error is not None:
            LOGGER.info(
                bold(f"execution failed ({type(result.error).__name__}): ")
                + "MyST-NB executes the notebook again, to report the error",
                location=docname,
            )
            return
        LOGGER.info(f"Executed notebook in {result.runtime:.2f} seconds [mystnb]", location=docname)
        result.notebook.setdefault("metadata", {})[env.mystnb_config.metadata_key] = {"execution_mode": "off"}
        record = {"log": text, "runtime": result.runtime, "finished": result.finished, "method": "force"}
        app.suspension_ahead[docname] = (result.notebook, record)

    execute.execute_all(
        todo,
        jobs=jobs,
        timeout=env.mystnb_config.execution_timeout,
        env=environment,
        started=started,
        finished=finished,
        kernel_name="",  # the notebook's own, as MyST-NB executes it
        allow_errors=env.mystnb_config.execution_allow_errors,
    )


def _source_read(app, docname, source):
    env = app.env
    env.suspension_glue[docname] = glue_sources(docname, source[0])
    os.environ.pop(inputs.LOG_VARIABLE, None)
    path = pathlib.Path(env.doc2path(docname))
    app.suspension_executed.pop(docname, None)
    if path.suffix == ".ipynb":
        for package_file in package_files():
            env.note_dependency(str(package_file))
        log = _log_path(app, docname)
        executed = nbval_execution(_nbval_folder(app), path)
        if executed is not None:
            LOGGER.info(bold(f"not executing {docname}: ") + "nbval executed it in make test, on the same inputs")
        else:
            executed = app.suspension_ahead.pop(docname, None)  # executed in parallel, just before
        if executed is None:  # MyST-NB executes it
            log.write_text("")
            os.environ[inputs.LOG_VARIABLE] = str(log)  # the kernel, started after this, inherits it
        else:
            source[0] = json.dumps(executed[0])
            log.write_text(executed[1]["log"])  # its inputs, as if it had been executed here
            app.suspension_executed[docname] = executed[1]


def _doctree_read(app, doctree):
    env, docname = app.env, app.env.docname
    log = _log_path(app, docname)
    os.environ.pop(inputs.LOG_VARIABLE, None)
    if not log.exists():
        env.suspension_inputs.pop(docname, None)
        return
    records, seen = [], set()
    for line in log.read_text().splitlines():
        key = line.strip()
        if key and key not in seen:
            seen.add(key)
            records.append(json.loads(key))
    log.unlink()
    for record in records:
        if "warning" in record:
            LOGGER.info(bold(red(f"data warning ({docname}): {record['warning']}")))
    env.suspension_inputs[docname] = [r for r in records if "warning" not in r]
    record = app.suspension_executed.get(docname)
    if record is not None:
        NbMetadataCollector.set_exec_data(
            env,
            docname,
            {
                "mtime": record["finished"],
                "runtime": record["runtime"],
                "method": record.get("method", "nbval"),
                "succeeded": True,
                "error": None,
                "traceback": None,
            },
        )


def _outdated(app, env, added, changed, removed):
    stale = set()
    for docname, records in env.suspension_inputs.items():
        if docname in removed or docname in added or docname in changed:
            continue
        reasons = inputs.changed(records)
        if reasons:
            LOGGER.info(bold(f"re-executing {docname}: ") + "; ".join(reasons))
            stale.add(docname)
    reread = stale | set(added) | set(changed)
    for docname, sources in env.suspension_glue.items():
        if docname not in removed and docname not in reread and sources & reread:
            LOGGER.info(bold(f"rewriting {docname}: ") + "it pastes results of " + ", ".join(sorted(sources & reread)))
            stale.add(docname)
    return sorted(stale)


def _remove_logs(app, exception):
    shutil.rmtree(getattr(app, "suspension_logs", ""), ignore_errors=True)
    if hasattr(app, "suspension_alive"):
        app.suspension_alive.close()


def write_error(exception):
    """The message for a build stopped by the file system (a read-only folder, a full disk), naming the path."""
    if not isinstance(exception, OSError):
        return None
    path = exception.filename or "a file of the build"
    reason = exception.strerror or str(exception)
    return f"the build could not write {path}: {reason} (is the folder read-only, or the disk full?)"


def _report_write_error(app, exception):
    message = write_error(exception)
    if message:
        LOGGER.error(bold(red(message)))


def _purge(app, env, docname):
    for attribute in ("suspension_inputs", "suspension_glue"):
        getattr(env, attribute, {}).pop(docname, None)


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


def _copy_static(app, exception):
    """Copy the book's own static files (``html_static_path``) that the output lacks or holds older.

    Sphinx copies them when it writes pages; a build in which no page is out of date writes none
    and stops early ("no targets are out of date"), so that an edit of ``book/_static/layout.css``
    alone would not reach ``_build/html/_static`` until some page changed. Only plain files are
    copied (a ``_t`` template needs Sphinx); a file that is the same is left as it is.
    """
    if exception is not None or app.builder.format != "html":
        return
    target = pathlib.Path(app.outdir) / "_static"
    if not target.is_dir():
        return
    for folder in app.config.html_static_path:
        source = pathlib.Path(app.confdir) / folder
        for path in sorted(source.rglob("*")) if source.is_dir() else []:
            if not path.is_file() or path.name.endswith("_t"):
                continue
            out = target / path.relative_to(source)
            if not out.exists() or out.read_bytes() != path.read_bytes():
                out.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(path, out)


class PasteNameRole(PasteTextRole):
    """MyST-NB's ``{glue:text}``, whose pasted user-supplied name is not smart-quoted (module notes, 6)."""

    def run(self):
        pasted, messages = super().run()
        if self.text.strip().endswith(inputs.NAME_KEYS):
            for node in pasted:
                node["support_smartquotes"] = False  # sphinx.util.nodes.is_smartquotable reads it
                node["classes"].append("pasted-name")  # the PDF's check of leftover "$" passes over it
        return pasted, messages


#: A unit after a formula that ends in a number ("$k = 3065$ N/m"), at the start of the text after it.
AFTER_FORMULA = re.compile(rf" {quantities.UNITS}")
#: The nodes whose text is left as it is: code, maths, raw HTML, literal blocks.
AS_TYPED = (nodes.FixedTextElement, nodes.literal, nodes.math, nodes.raw, nodes.math_block)


class UnitSpaces(SphinxTransform):
    """A number typed before its unit is joined to it by a no-break space (module notes, 7)."""

    default_priority = 760  # after the smart quotes (750), which leave digits and spaces alone

    def apply(self, **kwargs):
        self._hold_pasted_values()
        for text in list(self.document.findall(nodes.Text)):
            parent = text.parent
            if parent is None or any(_as_typed(node) for node in _lineage(parent)):
                continue
            place = parent.index(text)
            before = parent[place - 1] if place > 0 else None
            unit = AFTER_FORMULA.match(str(text))
            if isinstance(before, nodes.math) and before.astext().rstrip()[-1:].isdigit() and unit:
                # $k = 3065$ N/m: a browser breaks after a formula's box whatever space follows, so the
                # formula and its unit are one unbreakable span (layout.css: .number-unit)
                together = nodes.inline("", "", classes=["number-unit"])
                parent.remove(before)
                together += before
                together += nodes.Text(quantities.hold_units(unit.group(0), after_number=True))
                parent.insert(place - 1, together)
                rest = str(text)[unit.end() :]
                if rest:
                    parent.replace(text, nodes.Text(quantities.hold_units(rest)))
                else:
                    parent.remove(text)
                continue
            joined = quantities.hold_units(str(text))
            if joined != str(text):
                parent.replace(text, nodes.Text(joined))

    def _hold_pasted_values(self):
        """``$\\zeta =$ {glue:text}`zeta_40```: the formula, the space and a pasted number in one nowrap span.

        A line ended between "(ζ =" and "0.99959)" (a reader's finding). Only a pasted number short
        enough to move to the next line with its formula (a phrase or a name breaks as text does).
        """
        for math in list(self.document.findall(nodes.math)):
            parent = math.parent
            if parent is None or not math.astext().rstrip().endswith(("=", "<", ">", r"\approx")):
                continue
            place = parent.index(math)
            if place + 2 >= len(parent):
                continue
            space, value = parent[place + 1], parent[place + 2]
            classes = value.get("classes", []) if isinstance(value, nodes.inline) else []
            if not (isinstance(space, nodes.Text) and str(space).isspace() and "pasted-text" in classes):
                continue
            if "pasted-name" in classes or len(value.astext()) > PASTED_HELD or not NUMBER_FIRST.match(value.astext()):
                continue
            together = nodes.inline("", "", classes=["number-unit"])
            for node in (math, space, value):
                parent.remove(node)
            together += [math, nodes.Text("\u00a0"), value]
            parent.insert(place, together)


#: The longest pasted number held to the formula before it (``_hold_pasted_values``), in characters:
#: a value with its unit and interval ("639.48 kg"), not a phrase.
PASTED_HELD = 24
NUMBER_FIRST = re.compile(r"[−+-]?\d")


def _as_typed(node):  # code, maths, raw HTML, or a name the user supplies (module notes, 6)
    return isinstance(node, AS_TYPED) or (isinstance(node, nodes.Element) and node.get("support_smartquotes") is False)


def _lineage(node):
    while node is not None:
        yield node
        node = node.parent


def setup(app):
    app.add_transform(UnitSpaces)
    app.add_role_to_domain("glue", "text", PasteNameRole(), override=True)
    app.setup_extension("provenance")  # version, commit, date and licences in every page
    app.setup_extension("citations")  # author and year, in the text and in the list
    app.connect("builder-inited", _check)
    app.connect("env-get-outdated", _outdated)
    app.connect("env-before-read-docs", _execute_ahead)
    app.connect("env-purge-doc", _purge)
    app.connect("source-read", _source_read)
    app.connect("doctree-read", _doctree_read)
    app.connect("html-page-context", _clean_scripts, priority=900)
    app.connect("build-finished", _remove_logs)  # the folder of the input logs, emptied by then
    app.connect("build-finished", _report_write_error)  # a read-only or full output folder, by its path
    app.connect("build-finished", _copy_static)  # an edited stylesheet, when no page was out of date
    return {"parallel_read_safe": False, "parallel_write_safe": True}
