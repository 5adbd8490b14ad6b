"""The book build: strict (a warning fails it), and the extension that tracks inputs and checks the project."""

import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]
#: What `make book` runs as `$(JUPYTER_BOOK)`: jupyter-book through its launcher.
JB = [sys.executable, str(ROOT / "book" / "_ext" / "jupyter_book_cli.py")]


def _book_flags():
    makefile = (ROOT / "Makefile").read_text()
    assert "$(JUPYTER_BOOK) build . --path-output $(OUT) $(BOOK_FLAGS)" in makefile, "the book target's call changed"
    return re.search(r"^BOOK_FLAGS := (.+)$", makefile, re.M).group(1).split()


def _tiny_book(tmp_path, body):
    tmp_path.mkdir()
    (tmp_path / "_config.yml").write_text("title: t\nexecute:\n  execute_notebooks: 'off'\n")
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: index\n")
    (tmp_path / "index.md").write_text(f"# Title\n\n{body}\n")
    return tmp_path


def test_the_makefile_build_is_strict():
    assert {"-W", "-n", "--keep-going"} <= set(_book_flags())


def test_the_launcher_is_jupyter_book_without_rfc3987_syntax():
    """`$(JUPYTER_BOOK)` is `jupyter-book` (its version report, its arguments), minus one slow import."""
    makefile = (ROOT / "Makefile").read_text()
    assert "JUPYTER_BOOK := $(BIN)/python book/_ext/jupyter_book_cli.py" in makefile
    ours = subprocess.run([sys.executable, "-X", "importtime", *JB[1:], "--version"], capture_output=True, text=True)
    plain = pathlib.Path(sys.executable).with_name("jupyter-book")
    theirs = subprocess.run([sys.executable, "-X", "importtime", plain, "--version"], capture_output=True, text=True)
    assert ours.returncode == theirs.returncode == 0
    assert ours.stdout == theirs.stdout and "Jupyter Book" in ours.stdout
    grammars = "rfc3987_syntax.syntax_helpers"  # imported (and its grammars compiled) by a real import only
    assert grammars in theirs.stderr and grammars not in ours.stderr
    usage = subprocess.run([*JB, "build", "--no-such-option"], capture_output=True, text=True)
    assert usage.returncode == 2 and "Usage: jupyter-book build" in usage.stderr


def test_a_warning_fails_the_build(tmp_path):
    good = subprocess.run([*JB, "build", _tiny_book(tmp_path / "good", "Fine."), *_book_flags()], capture_output=True)
    assert good.returncode == 0, good.stdout[-1500:]
    bad = subprocess.run(
        [*JB, "build", _tiny_book(tmp_path / "bad", "See {numref}`no-such-figure`."), *_book_flags()],
        capture_output=True,
        text=True,
    )
    assert bad.returncode != 0
    assert "no-such-figure" in bad.stdout + bad.stderr


def test_pages_that_paste_a_notebook_are_found():
    book_build = load_extension("book_build")
    text = (
        "k = {glue:text}`../notebooks/spring_test.ipynb::k_fit:.1f`\n"
        "```{glue} versions\n:doc: ../notebooks/environment.ipynb\n```"
    )
    assert book_build.glue_sources("book/index", text) == {"notebooks/spring_test", "notebooks/environment"}
    assert book_build.glue_sources("book/index", "no glue here") == set()


def test_the_outdated_notebooks_are_those_whose_inputs_changed_and_their_pages(tmp_path, monkeypatch):
    from types import SimpleNamespace

    from suspension import inputs

    book_build = load_extension("book_build")
    spring = tmp_path / "spring.csv"
    spring.write_text((ROOT / "data" / "spring_test.csv").read_text())
    monkeypatch.setenv("SUSPENSION_SPRING_CSV", str(spring))
    env = SimpleNamespace(
        suspension_inputs={
            "notebooks/spring_test": [
                {"setting": "spring_csv", "value": str(spring.resolve())},
                {"file": str(spring.resolve()), "sha256": inputs.sha256(spring)},
            ],
            "notebooks/damper_test": [{"setting": "damper_csv", "value": str(ROOT / "data" / "damper_test.csv")}],
        },
        suspension_glue={"book/index": {"notebooks/spring_test"}, "book/results": {"notebooks/damper_test"}},
    )
    assert book_build._outdated(None, env, set(), set(), set()) == []
    spring.write_text(spring.read_text() + "\n")  # edited in place
    assert book_build._outdated(None, env, set(), set(), set()) == ["book/index", "notebooks/spring_test"]
    monkeypatch.setenv("SUSPENSION_SPRING_CSV", str(ROOT / "data" / "spring_test.csv"))  # switched
    assert book_build._outdated(None, env, set(), set(), set()) == ["book/index", "notebooks/spring_test"]
    monkeypatch.delenv("SUSPENSION_SPRING_CSV")
    spring.write_text((ROOT / "data" / "spring_test.csv").read_text())
    monkeypatch.setenv("SUSPENSION_SPRING_CSV", str(spring))  # back as it was
    assert book_build._outdated(None, env, set(), set(), set()) == []
    # a notebook re-read for its own reasons (its source edited) rewrites the pages that paste it
    assert book_build._outdated(None, env, set(), {"notebooks/damper_test"}, set()) == ["book/results"]


def test_a_notebooks_records_are_kept_and_its_warnings_printed(tmp_path, caplog):
    from types import SimpleNamespace

    book_build = load_extension("book_build")
    app = SimpleNamespace(
        suspension_logs=str(tmp_path), suspension_executed={}, env=SimpleNamespace(docname="notebooks/spring_test")
    )
    app.env.suspension_inputs = {}
    (tmp_path / "notebooks__spring_test.jsonl").write_text(
        '{"setting": "spring_csv", "value": "/x.csv"}\n{"warning": "k = 3.07 N/m is below 1000 N/m"}\n'
        '{"setting": "spring_csv", "value": "/x.csv"}\n'
    )
    with caplog.at_level("INFO"):
        book_build._doctree_read(app, None)
    assert app.env.suspension_inputs == {"notebooks/spring_test": [{"setting": "spring_csv", "value": "/x.csv"}]}
    assert "data warning (notebooks/spring_test): k = 3.07 N/m is below 1000 N/m" in caplog.text
    assert not (tmp_path / "notebooks__spring_test.jsonl").exists()


def test_a_build_of_another_folders_package_is_refused(tmp_path):
    from types import SimpleNamespace

    from sphinx.errors import ConfigError

    book_build = load_extension("book_build")
    with pytest.raises(ConfigError, match=r"suspension package is imported from .*not from the project being built"):
        book_build._check(SimpleNamespace(srcdir=str(tmp_path)))


def test_an_empty_input_variable_stops_the_build(monkeypatch):
    from types import SimpleNamespace

    from sphinx.errors import ConfigError

    book_build = load_extension("book_build")
    monkeypatch.setenv("SUSPENSION_DAMPER_CSV", "")
    with pytest.raises(ConfigError, match="input of the book: SUSPENSION_DAMPER_CSV is set but empty"):
        book_build._check(SimpleNamespace(srcdir=str(ROOT)))


def test_a_copied_project_runs_its_own_code(tmp_path):
    """A copy whose environment is the original's (as after cp -a, .venv included) imports the copy's package."""
    copy = tmp_path / "copy"
    files = load_extension("archive").members(ROOT)  # git's files, or, outside git, those on disk less builds
    for name in files:
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, copy / name)
    (copy / ".venv").symlink_to(ROOT / ".venv")
    show = 'which: ; @$(BIN)/python -c "import suspension.inputs as i; print(i.ROOT)"'
    run = subprocess.run(
        ["make", "-s", "-C", str(copy), "-o", ".venv/.installed", "--eval", show, "which"],
        capture_output=True,
        text=True,
        env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"},
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == str(copy)


# --- nbval's execution, shown by the build ------------------------------------------------------


def _kept(folder, notebook, log, changes=None):
    """A record of nbval's execution of ``notebook`` as tests/nbval_record.py keeps it."""

    def sha256(path):
        return hashlib.sha256(path.read_bytes()).hexdigest()

    record = {
        "notebook": {f"notebooks/{notebook.name}": sha256(notebook)},
        "package": {p.relative_to(ROOT).as_posix(): sha256(p) for p in sorted((ROOT / "suspension").rglob("*.py"))},
        "log": log,
        "runtime": 1.0,
        "finished": 0.0,
    }
    for key, value in (changes or {}).items():
        record[key] = {name: value for name in record[key]} if isinstance(record[key], dict) else value
    folder.mkdir(exist_ok=True)
    (folder / f"{notebook.stem}.ipynb").write_text(notebook.read_text())
    (folder / f"{notebook.stem}.json").write_text(json.dumps(record))


def test_the_build_shows_nbval_s_execution_while_its_notebook_package_and_inputs_hold(tmp_path):
    """Taken as it is only if the notebook, every package file and every recorded input are unchanged."""
    book_build = load_extension("book_build")
    notebook, folder = ROOT / "notebooks" / "claims.ipynb", tmp_path / "nbval"
    spring = ROOT / "data" / "spring_test.csv"
    log = json.dumps({"file": str(spring), "sha256": hashlib.sha256(spring.read_bytes()).hexdigest()}) + "\n"
    log += json.dumps({"setting": "zeta", "value": 0.25}) + "\n" + json.dumps({"warning": "shown"}) + "\n"
    assert book_build.nbval_execution(folder, notebook) is None  # nothing kept
    _kept(folder, notebook, log)
    shown, record = book_build.nbval_execution(folder, notebook)
    assert shown["metadata"]["mystnb"] == {"execution_mode": "off"}  # not executed again
    assert shown["cells"] == json.loads(notebook.read_text())["cells"] and record["log"] == log
    for changes in (
        {"notebook": "0" * 64},  # the notebook was edited after nbval ran
        {"package": "0" * 64},  # so was the package
        {"log": log.replace(hashlib.sha256(spring.read_bytes()).hexdigest(), "0" * 64)},  # a data file
        {"log": log.replace('"value": 0.25', '"value": 0.3')},  # a setting
    ):
        _kept(folder, notebook, log, changes)
        assert book_build.nbval_execution(folder, notebook) is None, changes
    _kept(folder, notebook, log)
    (folder / "claims.ipynb").unlink()  # a record without its notebook
    assert book_build.nbval_execution(folder, notebook) is None


def test_the_input_logs_of_killed_builds_are_removed_and_those_of_running_ones_kept(tmp_path):
    import os

    book_build = load_extension("book_build")
    gone = _dead_pid()
    running = tmp_path / f"suspension-inputs-{os.getpid()}-abc"
    killed = tmp_path / f"suspension-inputs-{gone}-def"
    older = tmp_path / "suspension-inputs-x1y2z3"  # named before the process number was in the name
    other = tmp_path / "unrelated"
    for folder in (running, killed, older, other):
        folder.mkdir()
        (folder / "notebooks__x.jsonl").write_text("{}\n")
    assert sorted(book_build.remove_stale_logs(tmp_path)) == sorted([killed, older])
    assert running.is_dir() and other.is_dir() and not killed.exists() and not older.exists()


def test_a_log_folder_lives_while_its_lock_is_held_whatever_its_process_number():
    """A reviewer: a build in another process namespace sharing the temporary folder has a number not seen here,
    and its running build's folder was removed. The lock (flock) is seen across namespaces, and a free lock marks a
    killed build even when its number now belongs to another running process."""
    import os
    import tempfile

    book_build = load_extension("book_build")
    with tempfile.TemporaryDirectory() as top:
        top = pathlib.Path(top)
        elsewhere = top / f"suspension-inputs-{_dead_pid()}-abc"  # a running build whose number is not seen here
        reused = top / f"suspension-inputs-{os.getpid()}-def"  # a killed build's number, now a running process's
        for folder in (elsewhere, reused):
            folder.mkdir()
            (folder / book_build.ALIVE).write_text("")
        held = book_build._hold(elsewhere / book_build.ALIVE)  # as that build holds it
        try:
            assert book_build.remove_stale_logs(top) == [reused]
            assert elsewhere.is_dir()
        finally:
            held.close()
        assert book_build.remove_stale_logs(top) == [elsewhere]  # its build has ended: the lock is free


def test_a_build_holds_the_lock_of_its_log_folder_until_it_ends(tmp_path, monkeypatch):
    """The build's own folder: locked from its start (a second process cannot take the lock), freed at its end."""
    import fcntl
    import types

    book_build = load_extension("book_build")
    monkeypatch.setattr(book_build.tempfile, "tempdir", str(tmp_path))
    app = types.SimpleNamespace(srcdir=str(ROOT), env=types.SimpleNamespace())
    book_build._check(app)
    folder = pathlib.Path(app.suspension_logs)
    assert folder.parent == tmp_path and book_build._running(folder)
    with open(folder / book_build.ALIVE) as other, pytest.raises(BlockingIOError):
        fcntl.flock(other, fcntl.LOCK_EX | fcntl.LOCK_NB)
    book_build._remove_logs(app, None)
    assert not folder.exists() and app.suspension_alive.closed


def _dead_pid():
    """The number of a process that has just ended."""
    import subprocess

    child = subprocess.Popen(["true"])
    child.wait()
    return child.pid


def test_a_second_build_in_a_folder_waits_for_the_first_and_touches_nothing_meanwhile(tmp_path):
    """make book takes _build/.lock; while another holds it, it waits, leaving the folder as it is."""
    import fcntl
    import os
    import signal
    import subprocess
    import time

    build = tmp_path / "_build"
    (build / "html").mkdir(parents=True)
    (build / "html" / "index.html").write_text("the first build's page")
    (build / ".unfinished").write_text("")  # the first build's marker: it is still running
    with open(build / ".lock", "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # the first build
        second = subprocess.Popen(
            ["make", "-C", str(ROOT), "--no-print-directory", "book", f"OUT={tmp_path}"],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )
        try:
            line = second.stdout.readline()
            deadline = time.monotonic() + 60
            while "waiting" not in line and time.monotonic() < deadline:
                line = second.stdout.readline()
            assert "another build is running in" in line and "waiting for it to finish" in line, line
            time.sleep(1.0)
            assert second.poll() is None  # still waiting
            assert (build / "html" / "index.html").read_text() == "the first build's page"
            assert (build / ".unfinished").exists()
        finally:
            os.killpg(second.pid, signal.SIGKILL)
            second.wait()
            second.stdout.close()


def test_a_build_that_waited_on_a_lock_file_since_removed_waits_for_the_build_that_holds_the_new_one(tmp_path):
    """make clean (or rm -rf _build) removes .lock: a build waiting on the old file must not run beside a new one."""
    import fcntl
    import os
    import signal
    import subprocess
    import time

    build = tmp_path / "_build"
    build.mkdir()
    old = open(build / ".lock", "a")  # held across the steps below
    fcntl.flock(old, fcntl.LOCK_EX)  # the build that is cleaning
    second = subprocess.Popen(
        ["make", "-C", str(ROOT), "--no-print-directory", "book", f"OUT={tmp_path}"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    try:
        line, deadline = "", time.monotonic() + 60
        while "waiting" not in line and time.monotonic() < deadline:
            line = second.stdout.readline()
        assert "waiting for it to finish" in line, line
        shutil.rmtree(build)  # what make clean does, holding the lock
        (build / "html").mkdir(parents=True)  # a build started after the removal, which holds the new file
        (build / "html" / "index.html").write_text("the new build's page")
        (build / ".unfinished").write_text("")
        with open(build / ".lock", "a") as new:
            fcntl.flock(new, fcntl.LOCK_EX)
            old.close()  # the cleaning build ends
            time.sleep(2.0)
            assert second.poll() is None, second.stdout.read()  # it waits for the new build
            assert (build / "html" / "index.html").read_text() == "the new build's page"
            assert (build / ".unfinished").exists()
    finally:
        old.close()
        os.killpg(second.pid, signal.SIGKILL)
        second.wait()
        second.stdout.close()


def test_a_write_error_names_the_path_and_other_errors_are_left_to_sphinx():
    import errno

    book_build = load_extension("book_build")
    full = OSError(errno.ENOSPC, "No space left on device", "/out/_build/html/index.html")
    assert book_build.write_error(full) == (
        "the build could not write /out/_build/html/index.html: No space left on device "
        "(is the folder read-only, or the disk full?)"
    )
    read_only = PermissionError(errno.EROFS, "Read-only file system", "/out/_build/html")
    assert "/out/_build/html: Read-only file system" in book_build.write_error(read_only)
    assert book_build.write_error(ValueError("not a file problem")) is None
    assert book_build.write_error(None) is None


# --- the notebooks executed in parallel, in a small copy of the project --------------------------

ANSI = re.compile(r"\x1b\[[0-9;]*m")
# Two notebooks that each read one bench file and print when their kernel began and ended; the
# sleep makes each execution long enough that two run side by side only if they overlap.
TIMED = "import time\nstarted = time.time()\nfrom suspension import data, inputs\n"
SMALL_NOTEBOOKS = {
    "spring": [
        TIMED + "data.load_spring_test(inputs.current().spring_csv)",
        "time.sleep(2)\nprint(started, time.time())",
    ],
    "damper": [
        TIMED + "data.load_damper_test(inputs.current().damper_csv)",
        "time.sleep(2)\nprint(started, time.time())",
    ],
}


def _small_project(folder, notebooks):
    """A copy of the project whose book is ``index.md`` (MyST-NB's execution table) and ``notebooks``.

    ``notebooks``: ``{name: [code cell source, ...]}``, written as ``notebooks/<name>.ipynb`` under a title.
    """
    import nbformat

    for name in load_extension("archive").members(ROOT):
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, folder / name)
    (folder / ".venv").symlink_to(ROOT / ".venv")
    for old in (folder / "notebooks").glob("*.ipynb"):
        old.unlink()
    for name, cells in notebooks.items():
        title = nbformat.v4.new_markdown_cell(f"# The {name} notebook")
        nb = nbformat.v4.new_notebook(cells=[title, *(nbformat.v4.new_code_cell(source) for source in cells)])
        nb.metadata.kernelspec = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nbformat.write(nb, folder / "notebooks" / f"{name}.ipynb")
    (folder / "index.md").write_text("# A small book\n\n```{nb-exec-table}\n```\n")
    chapters = "".join(f"  - file: notebooks/{name}\n" for name in notebooks)
    (folder / "_toc.yml").write_text(f"format: jb-book\nroot: index\nchapters:\n{chapters}")
    return folder


def _make_book(folder, **variables):
    """``make book`` in ``folder``: (return code, its standard output and error, colours removed)."""
    env = {
        k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SUSPENSION_SPRING_CSV", "SUSPENSION_DAMPER_CSV")
    }
    run = subprocess.run(
        ["make", "-C", str(folder), "-o", ".venv/.installed", "--no-print-directory", "book"],
        capture_output=True,
        text=True,
        env={**env, **variables},
        timeout=600,
    )
    return run.returncode, ANSI.sub("", run.stdout), ANSI.sub("", run.stderr)


def _executions(folder, log):
    """The notebooks the build's log says were executed (MyST-NB's lines), each line counted."""
    started = re.findall(
        rf"^{re.escape(str(folder))}/(\S+)\.ipynb: Executing notebook using local CWD \[mystnb\]$", log, re.M
    )
    ended = re.findall(
        rf"^{re.escape(str(folder))}/(\S+)\.ipynb: Executed notebook in [0-9.]+ seconds \[mystnb\]$", log, re.M
    )
    return sorted(started), sorted(ended)


def _execution_table(folder):
    """MyST-NB's execution table in the built ``index.html``: ``{document: (method, runtime, status)}``."""
    page = (folder / "_build" / "html" / "index.html").read_text()
    cell = r"\s*<td><p>([^<]*)</p></td>"
    rows = re.findall(r'<tr[^>]*><td><p><a [^>]*href="([^"#]+)\.html"' + r".*?</a></p></td>" + cell * 4, page)
    return {document: (method, float(runtime), status) for document, _, method, runtime, status in rows}


def _environment(folder):
    import pickle

    with open(folder / "_build" / ".doctrees" / "environment.pickle", "rb") as f:
        return pickle.load(f)


def _spans(folder):
    """When each notebook's kernel began and ended, as it printed them: ``{name: [start, end]}``."""
    import nbformat

    spans = {}
    for name in SMALL_NOTEBOOKS:
        nb = nbformat.read(folder / "_build" / "jupyter_execute" / "notebooks" / f"{name}.ipynb", as_version=4)
        spans[name] = [float(t) for t in nb.cells[-1].outputs[0]["text"].split()]
    return spans


@pytest.fixture(scope="module")
def small_book(tmp_path_factory):
    """The small project built afresh, then again with nothing changed, then with another damper file."""
    folder = _small_project(tmp_path_factory.mktemp("small") / "project", SMALL_NOTEBOOKS)
    builds = {"clean": _make_book(folder)}
    builds["clean"] += (_environment(folder), _execution_table(folder), _spans(folder))
    builds["unchanged"] = _make_book(folder)
    damper = tmp_path_factory.mktemp("bench") / "damper.csv"
    damper.write_text((ROOT / "data" / "damper_test.csv").read_text() + "\n")  # the same rows, other bytes
    builds["switched"] = _make_book(folder, SUSPENSION_DAMPER_CSV=str(damper))
    builds["switched"] += (_environment(folder), _execution_table(folder))
    return folder, damper, builds


def test_a_clean_build_executes_the_notebooks_side_by_side_with_myst_nb_s_records(small_book):
    folder, _, builds = small_book
    code, log, err = builds["clean"][:3]
    assert code == 0, log[-3000:] + err[-3000:]
    assert _executions(folder, log) == (["notebooks/damper", "notebooks/spring"],) * 2  # each once, in the log
    assert "executing 2 notebooks, 2 at a time" in log
    spans = builds["clean"][5]
    (s0, e0), (s1, e1) = spans.values()
    assert s0 < e1 and s1 < e0, f"the two kernels ran one after the other: {spans}"
    table = builds["clean"][4]
    assert sorted(table) == ["notebooks/damper", "notebooks/spring"]
    for method, runtime, status in table.values():
        assert method == "force" and 2.0 <= runtime < 300 and status == "✅"
    assert "without encryption" not in log + err  # the kernels' transport is encrypted: no warning per notebook


def test_each_notebook_s_input_log_names_only_its_own_inputs(small_book):
    folder, _, builds = small_book
    recorded = builds["clean"][3].suspension_inputs
    spring, damper = (str((folder / "data" / f"{name}_test.csv").resolve()) for name in ("spring", "damper"))
    files = {name: {r["file"] for r in recorded[f"notebooks/{name}"] if "file" in r} for name in SMALL_NOTEBOOKS}
    settings = {
        name: {r["setting"] for r in recorded[f"notebooks/{name}"] if "setting" in r} for name in SMALL_NOTEBOOKS
    }
    assert files == {"spring": {spring}, "damper": {damper}}
    assert settings == {"spring": {"spring_csv"}, "damper": {"damper_csv"}}


def test_a_rebuild_executes_nothing_and_a_data_switch_exactly_the_notebook_that_reads_it(small_book):
    folder, damper, builds = small_book
    code, log, err = builds["unchanged"]
    assert code == 0, log[-3000:] + err[-3000:]
    assert _executions(folder, log) == ([], []) and "executing" not in log
    code, log, err, env, table = builds["switched"]
    assert code == 0, log[-3000:] + err[-3000:]
    assert re.findall(r"re-executing (\S+?):", log) == ["notebooks/damper"]
    assert _executions(folder, log) == (["notebooks/damper"], ["notebooks/damper"])
    assert {"file": str(damper.resolve()), "sha256": hashlib.sha256(damper.read_bytes()).hexdigest()} in (
        env.suspension_inputs["notebooks/damper"]
    )
    assert sorted(table) == ["notebooks/damper", "notebooks/spring"]  # both listed, as before
    assert table["notebooks/spring"] == builds["clean"][4]["notebooks/spring"]  # not executed again
    assert table["notebooks/damper"][0] == "force"


def test_a_notebook_whose_cell_fails_stops_the_strict_build_naming_it_and_the_cell(tmp_path):
    """As MyST-NB reports it: its ExecutionError names the notebook, after the cell's traceback."""
    notebooks = {"spring": SMALL_NOTEBOOKS["spring"], "broken": ["x = 1", "raise ValueError('bench broken')"]}
    folder = _small_project(tmp_path / "project", notebooks)
    code, log, err = _make_book(folder)
    assert code != 0
    assert f"myst_nb.core.execute.base.ExecutionError: {folder}/notebooks/broken.ipynb" in err
    assert "----> 1 raise ValueError('bench broken')" in err and "ValueError: bench broken" in err
    assert f"{folder}/notebooks/spring.ipynb: Executed notebook in" in log  # the other one ran beside it
    assert not (folder / "_build" / "html" / "notebooks" / "broken.html").exists()


def test_the_build_reads_the_inputs_without_importing_scipy_or_pandas():
    """``import suspension`` imports a module when it is named: the build, which reads only the inputs, starts fast."""
    code = (
        "import sys; sys.path.insert(0, 'book/_ext'); import book_build; import suspension;"
        "from suspension import inputs; inputs.current();"
        "print(sorted(m for m in ('scipy', 'pandas', 'suspension.comfort') if m in sys.modules));"
        "suspension.claims; print('suspension.claims' in sys.modules)"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split("\n")[:2] == ["[]", "True"]  # none of them, until a module is named


def test_an_edited_stylesheet_reaches_the_output_when_no_page_is_out_of_date(tmp_path):
    """book_build._copy_static: Sphinx copies static files only when it writes a page."""
    import types

    book_build = load_extension("book_build")
    (tmp_path / "static" / "img").mkdir(parents=True)
    (tmp_path / "out" / "_static").mkdir(parents=True)
    (tmp_path / "static" / "layout.css").write_text("new")
    (tmp_path / "static" / "img" / "a.svg").write_text("<svg/>")
    (tmp_path / "static" / "page.html_t").write_text("{{ template }}")
    (tmp_path / "out" / "_static" / "layout.css").write_text("old")
    app = types.SimpleNamespace(
        builder=types.SimpleNamespace(format="html"),
        outdir=str(tmp_path / "out"),
        confdir=str(tmp_path),
        config=types.SimpleNamespace(html_static_path=["static"]),
    )
    book_build._copy_static(app, RuntimeError("the build failed"))
    assert (tmp_path / "out" / "_static" / "layout.css").read_text() == "old"  # nothing after a failure
    book_build._copy_static(app, None)
    out = tmp_path / "out" / "_static"
    assert (out / "layout.css").read_text() == "new" and (out / "img" / "a.svg").read_text() == "<svg/>"
    assert not (out / "page.html_t").exists()  # a template is Sphinx's to render


def test_a_formula_ending_in_an_equals_sign_keeps_the_pasted_number_after_it():
    """A line ended between "(ζ =" and "0.99959)" (a reader's finding): formula, space and number are one
    nowrap span; a pasted phrase, a user's name or a formula not ending in "=" are left to break."""
    from docutils import nodes
    from docutils.core import publish_doctree

    book_build = load_extension("book_build")

    def paragraph(formula, pasted, *classes):
        para = nodes.paragraph()
        para += [nodes.Text("("), nodes.math(formula, formula), nodes.Text(" ")]
        para += nodes.inline(pasted, pasted, classes=["pasted-text", *classes])
        para += nodes.Text(")")
        return para

    doc = publish_doctree("")
    cases = [
        paragraph(r"\zeta =", "0.99959"),
        paragraph("m_c =", "−39.967 kg"),
        paragraph(r"\zeta =", "slightly underdamped, as the paper says"),
        paragraph("x =", "5 mm", "pasted-name"),
        paragraph(r"\zeta", "0.25"),
    ]
    doc += cases
    book_build.UnitSpaces(doc).apply()
    held = [[node for node in para.findall(nodes.inline) if "number-unit" in node["classes"]] for para in cases]
    assert [len(spans) for spans in held] == [1, 1, 0, 0, 0]
    assert held[0][0].astext() == "\\zeta =\xa00.99959" and isinstance(held[0][0][0], nodes.math)
    assert cases[0].astext() == "(\\zeta =\xa00.99959)" and cases[1].astext() == "(m_c =\xa0−39.967\xa0kg)"
    assert cases[2].astext() == "(\\zeta = slightly underdamped, as the paper says)"


def test_a_typed_number_keeps_its_unit_and_code_maths_and_names_stay_as_typed():
    """A line of the HTML or the PDF ended between "640" and "kg" typed in the Markdown (a reader's finding)."""
    from docutils import nodes
    from docutils.core import publish_doctree

    book_build = load_extension("book_build")
    doc = publish_doctree(
        "The paper takes 640 kg, c = 700 N s/m and 95 %; ``x = 5 kg`` in 2 steps; :math:`3 m`; :math:`k = 3065` N/m.\n"
    )
    name = nodes.inline("", "bench 5 kg.csv")  # a name the user supplies, as PasteNameRole marks it
    name["support_smartquotes"] = False
    doc[0] += name
    book_build.UnitSpaces(doc).apply()
    text = doc[0].astext()
    assert "640\xa0kg" in text and "700\xa0N\xa0s/m" in text and "95\xa0%" in text
    assert "k = 3065\xa0N/m" in text  # a formula's number and the unit typed after it,
    (together,) = [node for node in doc.findall(nodes.inline) if "number-unit" in node["classes"]]
    assert together.astext() == "k = 3065\xa0N/m" and isinstance(together[0], nodes.math)  # in one nowrap span
    assert "x = 5 kg" in text and "3 m" in text and "bench 5 kg.csv" in text  # code, maths, the name
    assert "in 2 steps" in text  # a word, not a unit
