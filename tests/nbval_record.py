"""pytest plugin of ``make test``: nbval's execution of each notebook, kept for the book's build.

Loaded with ``-p tests.nbval_record`` beside ``--nbval``. While nbval executes a notebook, its
kernel records every input it reads (``suspension.inputs``, as in the build). When every cell of
the notebook has passed, the notebook with nbval's fresh outputs is written to
``_build/nbval/<name>.ipynb`` (``--nbval-record DIR``: elsewhere), and what it was executed from to
``<name>.json``: the SHA-256 of the
notebook file and of each file of the package, the input records, the run time. The build
(``book/_ext/book_build.py``) then shows that execution instead of executing the notebook a second
time, as long as all of these still hold. A notebook with a failed cell leaves nothing there: the
build executes it itself.
"""

import copy
import json
import os
import pathlib
import time

import nbformat
import pytest
from nbval.plugin import IPyNbCell

from suspension import inputs

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]

_runs = {}  # notebook node id -> what its run has given so far


book_build = load_extension("book_build")  # the extension reads what this plugin keeps: one definition of the record


def pytest_addoption(parser):
    parser.addoption(
        "--nbval-record",
        default=str(ROOT / "_build" / "nbval"),
        help="where nbval's executions of the notebooks are kept for the build (default _build/nbval)",
    )


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_setup(item):
    """Before nbval starts a notebook's kernel (in its first cell's setup), point its input log here."""
    if isinstance(item, IPyNbCell) and item.parent.nodeid not in _runs:
        path, out = pathlib.Path(item.parent.fspath), pathlib.Path(item.config.getoption("nbval_record"))
        out.mkdir(parents=True, exist_ok=True)
        for suffix in (".ipynb", ".json"):  # a run that fails must not leave an earlier one behind
            (out / f"{path.stem}{suffix}").unlink(missing_ok=True)
        log = out / f"{path.stem}.log.jsonl"
        log.write_text("")
        os.environ[inputs.LOG_VARIABLE] = str(log)
        _runs[item.parent.nodeid] = {
            "path": path,
            "out": out,
            "log": log,
            **book_build.execution_digests(path),
            "cells": [],
            "failed": False,
            "start": time.monotonic(),
        }
    yield


def pytest_runtest_logreport(report):
    run = _runs.get(report.nodeid.split("::")[0])
    if run is not None and (report.failed or report.skipped):
        run["failed"] = True


@pytest.hookimpl(trylast=True)
def pytest_runtest_teardown(item, nextitem):
    if not isinstance(item, IPyNbCell) or item.parent.nodeid not in _runs:
        return
    run = _runs[item.parent.nodeid]
    run["cells"].append(item)
    if nextitem is not None and nextitem.parent is item.parent:
        return
    os.environ.pop(inputs.LOG_VARIABLE, None)
    log = run["log"].read_text()
    run["log"].unlink()
    code = [c for c in item.parent.nb.cells if c.cell_type == "code"]
    if run["failed"] or len(run["cells"]) != len(code) or any(i.test_outputs is None for i in run["cells"]):
        return
    nb = copy.deepcopy(item.parent.nb)
    cells = [c for c in nb.cells if c.cell_type == "code"]
    for count, (cell, executed) in enumerate(zip(cells, run["cells"], strict=True), 1):
        cell.outputs = [nbformat.from_dict(output) for output in executed.test_outputs]
        cell.execution_count = count
        for output in cell.outputs:  # nbval executes without history: its results are numbered 0
            if output.output_type == "execute_result":
                output.execution_count = count
    stem, out = run["path"].stem, run["out"]
    nbformat.write(nb, out / f"{stem}.ipynb")
    record = {
        "notebook": run["notebook"],
        "package": run["package"],
        "log": log,
        "runtime": time.monotonic() - run["start"],
        "finished": time.time(),
    }
    (out / f"{stem}.json").write_text(json.dumps(record, indent=1))
