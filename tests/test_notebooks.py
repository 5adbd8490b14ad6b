"""The notebooks as a regression suite: committed executed, deterministic, and able to fail.

`make test` first runs ``pytest --nbval --nbval-current-env notebooks``, which re-executes every
notebook and compares each cell's stored text outputs. The tests here make sure that suite means
something: that there are outputs to compare, that the execution the strict build shows reproduces
them exactly (figures and pasted values included, which nbval skips), and that nbval does report a
changed number. Each notebook is executed once by ``make test``: nbval's execution is kept
(``tests/nbval_record.py``) and the build shows it (``book/_ext/book_build.py``).
"""

import base64
import io
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys

import matplotlib.image
import nbformat
import numpy as np
import pytest

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
execute = load_extension("execute")  # the executor of `make notebooks`: streams merged as the book merges them


def _read(path):
    return nbformat.read(path, as_version=4)


def _code_cells(nb):
    return [cell for cell in nb.cells if cell.cell_type == "code"]


def execution_problems(nb, name):
    """What makes a saved notebook unfit for nbval: unexecuted cells, errors, stderr, no outputs."""
    cells = _code_cells(nb)
    if not cells:
        return [f"{name} has no code cells"]
    problems = []
    counts = [cell.execution_count for cell in cells]
    if counts != list(range(1, len(cells) + 1)):
        problems.append(f"{name}: execution counts {counts}, not 1 to {len(cells)} in order")
    for cell in cells:
        for output in cell.outputs:
            if output.output_type == "error":
                problems.append(f"{name}, cell {cell.id}: error output")
            if output.get("name") == "stderr":
                problems.append(f"{name}, cell {cell.id}: stderr output")
    if not any(cell.outputs for cell in cells):
        problems.append(f"{name} is saved without outputs")
    return problems


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_committed_executed_without_errors(path):
    """Every code cell is saved executed, in order, with no error and nothing on stderr."""
    assert execution_problems(_read(path), path.name) == []


def test_the_check_catches_unexecuted_and_failed_notebooks():
    nb = _read(ROOT / "notebooks" / "claims.ipynb")
    stripped = nbformat.from_dict(json.loads(json.dumps(nb)))
    for cell in _code_cells(stripped):
        cell.execution_count, cell.outputs = None, []
    assert "claims is saved without outputs" in execution_problems(stripped, "claims")
    failed = nbformat.from_dict(json.loads(json.dumps(nb)))
    _code_cells(failed)[-1].outputs.append(
        nbformat.v4.new_output("error", ename="ValueError", evalue="bad", traceback=[])
    )
    assert any("error output" in p for p in execution_problems(failed, "claims"))


#: More decimals than any number of the book is shown with: a stored value that has them keeps the
#: last bits of the machine that computed it, and nbval fails on the next machine.
_MACHINE_DIGITS = re.compile(r"\d\.\d{9,}")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_stored_text_output_holds_a_number_with_every_digit(path):
    found = []
    for cell in _code_cells(_read(path)):
        for output in cell.outputs:
            for mime, text in output.get("data", {}).items():
                if mime.startswith("image/") or mime.endswith("html") or not isinstance(text, str):
                    continue
                name = output.get("metadata", {}).get("scrapbook", {}).get("name", mime)
                found += [f"{name}: {m}" for m in _MACHINE_DIGITS.findall(text)]
            found += [f"stream: {m}" for m in _MACHINE_DIGITS.findall(output.get("text", ""))]
    assert not found, f"{path.name} stores numbers with more digits than the book shows: {found[:5]}"


def test_every_notebook_is_in_the_book():
    toc = (ROOT / "_toc.yml").read_text()
    for path in NOTEBOOKS:
        assert f"notebooks/{path.stem}\n" in toc, f"{path.name} is not in _toc.yml"


def _png(data):
    return matplotlib.image.imread(io.BytesIO(base64.b64decode(data)), format="png")


def _comparable(nb):
    """Outputs of every code cell, images decoded, for an exact comparison."""
    out = []
    for cell in _code_cells(nb):
        for output in cell.outputs:
            item = {k: v for k, v in output.items() if k not in ("data", "metadata")}
            data = dict(output.get("data", {}))
            images = {k: _png(data.pop(k)) for k in list(data) if k.endswith("image/png")}
            out.append((cell.id, json.dumps(item, sort_keys=True), json.dumps(data, sort_keys=True), images))
    return out


def _split_outputs():
    return [
        nbformat.v4.new_output("stream", name="stdout", text="k = 3065.8 N/m"),
        nbformat.v4.new_output("stream", name="stdout", text="\n"),
        nbformat.v4.new_output("stream", name="stdout", text="c = 697.8 N s/m\nR^2 = 0.99\n"),
        nbformat.v4.new_output("execute_result", data={"text/plain": "1"}, execution_count=1, metadata={}),
    ]


def test_the_build_and_nbval_merge_a_split_line_alike():
    """A line whose newline came in another message reads the same in the book and in nbval."""
    from myst_nb.core.utils import coalesce_streams as build_merge
    from nbval.plugin import coalesce_streams as nbval_merge

    expected = ["k = 3065.8 N/m\nc = 697.8 N s/m\nR^2 = 0.99\n", None]
    assert [o.get("text") for o in build_merge(_split_outputs())] == expected
    assert [o.get("text") for o in nbval_merge(_split_outputs())] == expected
    assert "nb_merge_streams: true" in (ROOT / "_config.yml").read_text()


def test_the_executor_stores_a_line_sent_in_two_messages_as_one_output(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_code_cell(
            "import sys, time\nsys.stdout.write('k = 3065'); sys.stdout.flush(); time.sleep(0.3)\nprint('.8 N/m')"
        )
    ]
    path = tmp_path / "split.ipynb"
    nbformat.write(nb, path)
    (cell,) = execute.execute(path).cells
    assert [(o.output_type, o.text) for o in cell.outputs] == [("stream", "k = 3065.8 N/m\n")]


def _small_notebook(path, *cells):
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(source) for source in cells])
    nb.metadata.kernelspec = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


def test_the_executor_runs_as_many_kernels_at_once_as_it_is_told_each_with_its_own_environment(tmp_path):
    timed = (
        "import os, time\nstarted = time.time()\ntime.sleep(1.5)\n"
        "print(started, time.time(), os.environ['WHICH'], os.getcwd())"
    )
    paths = [_small_notebook(tmp_path / name / f"{name}.ipynb", timed) for name in ("first", "second")]

    def spans(jobs):
        results = execute.execute_all(paths, jobs=jobs, env=lambda path: {**os.environ, "WHICH": path.stem})
        assert [r.path for r in results] == paths and all(r.error is None for r in results)
        printed = [r.notebook.cells[0].outputs[0]["text"].split() for r in results]
        assert [(which, cwd) for _, _, which, cwd in printed] == [(p.stem, str(p.parent)) for p in paths]
        return [(float(start), float(end)) for start, end, _, _ in printed]

    (s0, e0), (s1, e1) = spans(jobs=2)
    assert s0 < e1 and s1 < e0, "two kernels at a time, side by side"
    (s0, e0), (s1, e1) = spans(jobs=1)
    assert e0 <= s1, "one at a time: the second starts after the first ends"
    assert execute.cores() == len(os.sched_getaffinity(0))


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_stops_the_executions_and_their_kernels(tmp_path, signum):
    """nbclient's handlers shut one kernel down and let the run go on; a build told to stop went on for a minute."""
    import time

    pids = tmp_path / "kernels"
    pids.mkdir()
    paths = [
        _small_notebook(
            tmp_path / f"{name}.ipynb",
            f"import os, time\nopen({str(pids / name)!r}, 'w').write(str(os.getpid()))",
            "time.sleep(120)",
        )
        for name in ("first", "second")
    ]
    script = (
        "import sys\nsys.path.insert(0, sys.argv[1])\nimport execute\n"
        "execute.execute_all(sys.argv[2:], jobs=2)\nprint('went on')"
    )
    run = subprocess.Popen(
        [sys.executable, "-c", script, str(ROOT / "book" / "_ext"), *map(str, paths)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while len(list(pids.iterdir())) < 2 or any(not p.read_text() for p in pids.iterdir()):
            assert run.poll() is None and time.monotonic() < deadline, run.communicate()
            time.sleep(0.2)
        kernels = [int(p.read_text()) for p in pids.iterdir()]
        run.send_signal(signum)
        out, err = run.communicate(timeout=30)  # not the 120 s of the cells
    finally:
        run.kill()
    assert "went on" not in out
    assert "ZMQError" not in err  # a kernel killed, not left to fail on a closed socket
    assert run.returncode == (143 if signum == signal.SIGTERM else -signal.SIGINT), err  # SIGINT: Python re-raises it
    for pid in kernels:  # each kernel was shut down, not left running
        with pytest.raises(ProcessLookupError):
            for _ in range(50):
                os.kill(pid, 0)
                time.sleep(0.2)


def test_make_notebooks_writes_each_notebook_that_runs_and_reports_the_one_that_fails(tmp_path, capsys):
    good = _small_notebook(tmp_path / "good.ipynb", "print('k = 3065.8 N/m')")
    bad = _small_notebook(tmp_path / "bad.ipynb", "x = 1", "raise ValueError('bench broken')")
    before = bad.read_bytes()
    assert execute.main([bad, good]) == 1
    assert bad.read_bytes() == before  # left as it was
    assert [o["text"] for o in _read(good).cells[0].outputs] == ["k = 3065.8 N/m\n"]  # executed beside it
    err = re.sub(r"\x1b\[[0-9;]*m", "", capsys.readouterr().err)  # the kernel's traceback is in colour
    assert f"{bad}: execution failed, the notebook is left as it was" in err and "ValueError: bench broken" in err
    assert f"1 of 2 notebooks failed: {bad}" in err


GLUE_PREFIX = "application/papermill.record/"
BUILT = ROOT / "_build" / "jupyter_execute" / "notebooks"


def _split_glue(nb):
    """The outputs of ``nb`` as MyST-NB writes them into the build: the pasted ones apart, by name.

    The build's copy of an executed notebook (``_build/jupyter_execute``) keeps every output but
    those of ``glue``, which go to ``<name>.glue.json`` with the MIME prefix removed.
    """
    glue, rest = {}, nbformat.from_dict(nb)
    for cell in _code_cells(rest):
        kept = []
        for output in cell.outputs:
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if name is None:
                kept.append(output)
                continue
            data = {k.removeprefix(GLUE_PREFIX): v for k, v in output.data.items()}
            glue[name] = nbformat.from_dict({**output, "data": data})
        cell.outputs = kept
    return rest, glue


def _stale(built):
    """Why the build's copy of a notebook may not be its latest execution (Sphinx's own test: times)."""
    inputs = [ROOT / "notebooks" / built.name, *(ROOT / "suspension").rglob("*.py"), *(ROOT / "data").glob("*.csv")]
    newer = [p.relative_to(ROOT).as_posix() for p in inputs if p.stat().st_mtime > built.stat().st_mtime]
    return f"{', '.join(newer)} changed after the book was built: run make book" if newer else None


@pytest.fixture(scope="module")
def executed():
    """Each notebook as the strict build shows it: nbval's execution in ``make test``, else its own.

    The build's kernels start with Python's own random hash seed, not the one the committed
    outputs were made with, so a set's order or an unseeded random number shows as a difference.
    The build's copy leaves the pasted outputs in ``.glue.json``; they are compared by name.
    """
    if not BUILT.is_dir():
        pytest.skip("the book is not built (make book)")
    out = {}
    for path in NOTEBOOKS:
        built = BUILT / path.name
        reason = _stale(built) if built.exists() else f"{path.name} is not in the build: run make book"
        if reason:
            pytest.fail(reason)
        glue = (
            json.loads(built.with_suffix(".glue.json").read_text()) if built.with_suffix(".glue.json").exists() else {}
        )
        out[path.name] = (_read(built), {name: nbformat.from_dict(o) for name, o in glue.items()})
    return out


def compare(committed, built, built_glue, where):
    """Raise AssertionError where the build's execution differs from the committed notebook."""
    stored, stored_glue = _split_glue(committed)
    assert [c.source for c in _code_cells(stored)] == [c.source for c in _code_cells(built)], f"{where}: sources"
    _same_outputs(_comparable(stored), _comparable(built), where)
    assert sorted(stored_glue) == sorted(built_glue), f"{where}: pasted names"
    for name in stored_glue:
        _same_outputs(
            _comparable(
                nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(id=name, outputs=[stored_glue[name]])])
            ),
            _comparable(
                nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(id=name, outputs=[built_glue[name]])])
            ),
            f"{where}, pasted {name!r}",
        )


def _same_outputs(stored, fresh, where):
    assert len(stored) == len(fresh), where
    for (cell, meta, data, images), (_, meta2, data2, images2) in zip(stored, fresh, strict=True):
        assert meta == meta2, f"{where}, cell {cell}"
        assert data == data2, f"{where}, cell {cell}"
        assert images.keys() == images2.keys()
        for key in images:
            assert images[key].shape == images2[key].shape
            assert np.max(np.abs(images[key] - images2[key])) <= 1 / 255, f"{where}, cell {cell}: {key}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_reexecution_reproduces_every_output(executed, path):
    """The build's execution gives the committed outputs: no timestamps, addresses or unseeded randomness.

    Text outputs must be identical, pasted ones included; figures must match pixel for pixel
    (nbval does not compare them).
    """
    compare(_read(path), *executed[path.name], path.name)


def _pasted(nb, name):
    (output,) = [
        o for c in _code_cells(nb) for o in c.outputs if o.get("metadata", {}).get("scrapbook", {}).get("name") == name
    ]
    return output


@pytest.mark.parametrize(
    "change",
    ["a table's number", "a pasted number", "a pasted name gone", "a figure's drawing"],
)
def test_the_comparison_with_the_build_fails_on_each_kind_of_change(executed, change):
    path = ROOT / "notebooks" / "spring_test.ipynb"
    committed = _read(path)
    compare(committed, *executed[path.name], "unchanged")  # the unchanged notebook passes
    if change == "a table's number":
        key = GLUE_PREFIX + "text/plain"
        table = _pasted(committed, "tbl-spring-data")  # the data table, pasted into a dropdown
        load = re.compile(r"(?<![\d.])150(?![\d.])")  # the load of 150 N, to the file's whole newtons
        assert load.search(table.data[key])
        table.data[key] = load.sub("151", table.data[key], count=1)
    elif change == "a pasted number":
        key = GLUE_PREFIX + "text/plain"
        output = _pasted(committed, "k_fit")
        output.data[key] = output.data[key].replace("3065.8", "3065.9")
    elif change == "a pasted name gone":
        output = _pasted(committed, "k_fit")
        output.metadata.scrapbook.name = "k_fit_renamed"
    else:
        key = GLUE_PREFIX + "image/svg+xml"
        output = _pasted(committed, "fig-spring")
        drawn = re.findall(r'd="M (\d+\.\d+)', output.data[key])[5]  # a point of one of its paths
        output.data[key] = output.data[key].replace(f'd="M {drawn}', f'd="M {float(drawn) + 0.5:.6f}', 1)
    with pytest.raises(AssertionError):
        compare(committed, *executed[path.name], change)


def _nbval(path, env=None, record=None, sanitize=None):
    """nbval on one notebook; with ``record``, keeping its execution there (tests/nbval_record.py).

    ``sanitize``, a file of nbval's sanitize patterns, masks text that the test changed on purpose.
    """
    keep = ["-p", "tests.nbval_record", "--nbval-record", str(record)] if record else []
    keep += ["--nbval-sanitize-with", str(sanitize)] if sanitize else []
    return subprocess.run(
        [sys.executable, "-m", "pytest", "--nbval", "--nbval-current-env", "-p", "no:cacheprovider", "-q", *keep, path],
        capture_output=True,
        text=True,
        cwd=path.parent,
        env={**os.environ, "PYTHONPATH": str(ROOT), **(env or {})},
    )


def _copy(tmp_path, name):
    target = tmp_path / "notebooks"
    target.mkdir(exist_ok=True)
    shutil.copy(ROOT / "notebooks" / name, target / name)
    return target / name


def test_nbval_passes_on_an_unchanged_copy_and_keeps_its_execution_for_the_build(tmp_path):
    """The kept notebook has nbval's outputs, the committed ones; the record names its inputs."""
    path = _copy(tmp_path, "claims.ipynb")
    result = _nbval(path, record=tmp_path / "kept")
    assert result.returncode == 0, result.stdout[-2000:]
    compare(_read(path), *_split_glue(_read(tmp_path / "kept" / "claims.ipynb")), "kept")
    record = json.loads((tmp_path / "kept" / "claims.json").read_text())
    assert list(record["notebook"]) == [str(path)] and "suspension/model.py" in record["package"]
    assert json.dumps({"setting": "spring_csv", "value": str(ROOT / "data" / "spring_test.csv")}) in record["log"]
    assert sorted(p.name for p in (tmp_path / "kept").iterdir()) == ["claims.ipynb", "claims.json"]


def test_nbval_reports_a_changed_stored_number(tmp_path):
    """Edit one number in a stored output: nbval must fail on that cell."""
    path = _copy(tmp_path, "spring_test.ipynb")
    nb = _read(path)
    output = _pasted(nb, "k_fit")
    assert output.data[GLUE_PREFIX + "text/plain"] == "3065.8\xa0N/m"  # number and unit held by a no-break space
    output.data[GLUE_PREFIX + "text/plain"] = "3065.9 N/m"
    nbformat.write(nb, path)
    kept = tmp_path / "kept"
    kept.mkdir()
    (kept / "spring_test.json").write_text("{}")  # an earlier run's record: a failed run removes it
    result = _nbval(path, record=kept)
    assert result.returncode != 0
    assert "3065.9" in result.stdout and "3065.8" in result.stdout
    assert list(kept.iterdir()) == []  # nothing kept for the build, which executes it itself


def test_nbval_reports_a_changed_input_value(tmp_path):
    """Point the spring notebook at a copy of the bench data with one load changed: nbval must fail."""
    data = tmp_path / "spring_test.csv"
    data.write_text((ROOT / "data" / "spring_test.csv").read_text().replace("\n150,", "\n152,"))
    names = tmp_path / "sanitize.cfg"  # the file's name differs too: masked, so that the numbers are compared
    names.write_text(f"[the bench file]\nregex: {re.escape(str(data))}\nreplace: data/spring_test.csv\n")
    result = _nbval(_copy(tmp_path, "spring_test.ipynb"), env={"SUSPENSION_SPRING_CSV": str(data)}, sanitize=names)
    assert result.returncode != 0
    assert "a reconstruction, not the paper's measurements" in result.stdout  # a changed file is not the committed one


@pytest.mark.parametrize("name", ["damper_test", "asymmetric_damper", "errata"])
def test_a_rebound_only_damper_file_is_reported_not_failed(tmp_path, monkeypatch, name):
    """The chapters that need the compression stroke say that the file has none."""
    lines = (ROOT / "data" / "damper_test.csv").read_text().splitlines()
    rebound_only = tmp_path / "rebound_only.csv"
    rebound_only.write_text("\n".join([lines[0], *(line for line in lines[1:] if line.startswith("rebound"))]) + "\n")
    monkeypatch.setenv("SUSPENSION_DAMPER_CSV", str(rebound_only))
    nb = execute.execute(ROOT / "notebooks" / f"{name}.ipynb")
    assert execution_problems(nb, name) == []
    shown = json.dumps([cell.outputs for cell in _code_cells(nb)])
    assert "no compression stroke" in shown
    assert str(rebound_only) in shown or "rebound_only.csv" in shown


def test_millimetres_under_a_metre_header_stop_the_page_naming_the_file_and_the_unit(tmp_path, monkeypatch):
    """Deflections in mm under 'displacement_m' exceed the loader's 1 m limit (data.DEFLECTION_LIMITS):
    the page stops with the file, the row and the header to use, not a spring of 3 N/m with a warning."""
    from nbclient.exceptions import CellExecutionError

    lines = (ROOT / "data" / "spring_test.csv").read_text().splitlines()
    in_mm = [lines[0]] + [f"{f},{float(x) * 1e3:.2f}" for f, x in (line.split(",") for line in lines[1:])]
    spring = tmp_path / "spring_mm.csv"
    spring.write_text("\n".join(in_mm) + "\n")
    monkeypatch.setenv("SUSPENSION_SPRING_CSV", str(spring))
    monkeypatch.setenv("SUSPENSION_INPUT_LOG", str(tmp_path / "inputs.jsonl"))
    with pytest.raises(CellExecutionError) as raised:
        execute.execute(ROOT / "notebooks" / "spring_test.ipynb")
    message = re.sub(r"\x1b\[[0-9;]*m", "", str(raised.value))
    from suspension.inputs import _shown_path

    assert "DataError" in message and f"{_shown_path(spring)}, row 3, column displacement_m" in message
    assert "Use 'displacement_mm'" in message


# For each check of the errata chapter, a wrong input that the check must reject: the cell, the
# text replaced and its replacement. Errata 13 and 15 report what the bench file shows and assert
# nothing about it (illustrations, not checks).
ERRATA_MUTATIONS = {
    1: ("cell-03", "m * g - k * y - c * y.diff(t)", "m * g - k * y + c * y.diff(t)"),
    2: ("cell-05", "(-k * x(t))", "(k * x(t))"),
    3: ("cell-07", "sp.sqrt(-(c**2 + 4 * m * k)) * sp.sqrt(-1)", "sp.sqrt(-(c**2 - 4 * m * k)) * sp.sqrt(-1)"),
    4: (
        "cell-09",
        "eq9 = sp.exp(l1 * t) + sp.exp(l2 * t)",
        "eq9 = ivp_solution(50)",
    ),
    5: ("cell-11", "T = sp.pi / sp.sqrt(K / 50)", "T = sp.pi / 2 / sp.sqrt(K / 50)"),
    6: ("cell-13", "700 * u.newton * u.second / u.meter", "700 * u.newton * u.second"),
    7: ("cell-15", "zeta40 = C / (2 * sp.sqrt(40 * K))", "zeta40 = C / (2 * sp.sqrt(39 * K))"),
    8: (
        "cell-17",
        "one_constant = A * (sp.exp(l1 * t) + sp.exp(l2 * t))",
        "one_constant = A * (l2 * sp.exp(l1 * t) - l1 * sp.exp(l2 * t))",
    ),
    9: ("cell-19", "x50 = ivp_solution(50)", "x50 = sp.exp(-7 * t) * X0 * sp.cos(3 * t)"),
    10: ("cell-21", "m_quarter = C**2 / (4 * K * sp.Rational(1, 4) ** 2)", "m_quarter = sp.Integer(640)"),
    11: ("cell-23", "static_sag(640.0, float(K))", "static_sag(40.0, float(K))"),
    12: ("cell-25", "(c * Omega) ** 2", "(2 * c * Omega) ** 2"),
    14: ("cell-29", "+ 0.5 * float(K) * xs**2", "+ float(K) * xs**2"),
}


def test_every_erratum_check_fails_on_a_wrong_input(tmp_path):
    """Each check of the errata chapter, given a wrong input, raises its AssertionError."""
    from nbclient import NotebookClient

    nb = _read(ROOT / "notebooks" / "errata.ipynb")
    cells = {cell.id: cell for cell in nb.cells}
    mutated = nbformat.v4.new_notebook()
    mutated.cells = [nbformat.v4.new_code_cell(cells["cell-01"].source)]  # the set-up
    for number, (cell_id, old, new) in sorted(ERRATA_MUTATIONS.items()):
        source = cells[cell_id].source
        assert source.count(old) == 1, f"erratum {number}: {old!r} is not once in {cell_id}"
        mutated.cells.append(nbformat.v4.new_code_cell(source.replace(old, new), metadata={"erratum": number}))
    NotebookClient(mutated, timeout=300, kernel_name="python3", allow_errors=True).execute(cwd=str(ROOT / "notebooks"))
    assert not any(o.output_type == "error" for o in mutated.cells[0].outputs)
    for cell in mutated.cells[1:]:
        errors = [o.ename for o in cell.outputs if o.output_type == "error"]
        assert errors == ["AssertionError"], f"erratum {cell.metadata['erratum']}: {errors}"


def test_every_check_of_the_errata_chapter_has_a_mutation():
    nb = _read(ROOT / "notebooks" / "errata.ipynb")
    checked = {cell.id for cell in _code_cells(nb) if "assert " in cell.source and cell.id != "cell-01"}
    assert checked == {cell_id for cell_id, _, _ in ERRATA_MUTATIONS.values()}


def _other_code_paths():
    """NPY_DISABLE_CPU_FEATURES switching off every SIMD extension numpy dispatches to here, or None."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    features = [name for name in __cpu_dispatch__ if __cpu_features__.get(name)]
    return " ".join(features) or None


def test_the_stored_outputs_hold_on_other_code_paths_of_numpy():
    """nbval passes on every notebook with numpy's SIMD code paths switched off, as on an older CPU.

    numpy's exp, sin and log give other last bits on another instruction set; a stored output that
    kept more digits than the book shows (or a machine-dependent blob, such as a curve stored in the
    explorer's page) fails here, as it would on the next machine. The switch must change numpy's
    arithmetic, or the test would show nothing.
    """
    disabled = _other_code_paths()
    if disabled is None:
        pytest.skip("numpy dispatches to no SIMD extension on this CPU: there is no other code path")
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": disabled, "PYTHONPATH": str(ROOT)}
    probe = "import numpy as np; x = np.linspace(-30, 30, 100001); print(np.exp(x).tobytes().hex()[-4000:])"
    bits = [
        subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=e).stdout
        for e in (os.environ, env)
    ]
    assert bits[0] and bits[0] != bits[1], "switching the code paths off does not change numpy's results here"
    run = subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "--nbval", "--nbval-current-env", "notebooks"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
    )
    assert run.returncode == 0, run.stdout[-4000:]
