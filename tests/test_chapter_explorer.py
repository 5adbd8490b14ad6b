"""The explorer page's results (suspension.chapters.explorer) against independent computations.

The damping ratios and overshoots are checked against mpmath closed forms with the paper's
printed k and c; the page's HTML for being self-contained and the same at every execution.
"""

import hashlib
import json
import math
import re
import subprocess
import sys

import mpmath
import pytest

from suspension import inputs, measures, paper
from suspension.chapters import bench, explorer

mpmath.mp.dps = 30


@pytest.fixture(scope="module")
def r():
    return explorer.results(inputs.current({}))


def _zeta(m):
    return mpmath.mpf(700) / (2 * mpmath.sqrt(m * mpmath.mpf(3065)))


def test_the_damping_ratios_of_the_papers_masses(r):
    assert r.masses == (30.0, 40.0, 50.0, 640.0)
    for m in r.masses:
        assert getattr(r, f"zeta_{m:g}_paper") == pytest.approx(float(_zeta(m)), rel=1e-14)
    assert r.m_critical_paper == pytest.approx(float(mpmath.mpf(700) ** 2 / (4 * 3065)), rel=1e-15)


@pytest.mark.parametrize("m", [50.0, 640.0])
def test_the_overshoots_against_the_closed_form(r, m):
    zeta = _zeta(m)
    expected = mpmath.exp(-mpmath.pi * zeta / mpmath.sqrt(1 - zeta**2))
    assert getattr(r, f"overshoot_{m:g}_paper") == pytest.approx(float(expected), rel=1e-12)


def test_the_50_kg_overshoot_is_too_small_to_see_and_the_640_kg_one_is_not(r):
    """Issue 22: the page said "at 50 kg the overshoot shows"; it is 0.19 mm on a 100 mm curve."""
    x0_mm = r.paper_start["x0"]  # mm
    assert r.overshoot_50_paper * x0_mm == pytest.approx(0.19, abs=0.005)
    assert r.overshoot_50_paper < 0.005  # under half a per cent of the curve's height
    assert r.overshoot_640_paper > 0.4


def test_the_explorer_starts_at_the_fitted_values_of_the_bench_files_in_force(tmp_path):
    """A reader's own bench files open in the explorer: its k and c are theirs, the rest the paper's."""
    from .test_end_to_end import write_other_bench

    spring, damper = write_other_bench(tmp_path)
    environ = {"SUSPENSION_SPRING_CSV": str(spring), "SUSPENSION_DAMPER_CSV": str(damper), "SUSPENSION_X0": "0.05"}
    other = explorer.results(inputs.current(environ))
    b = bench.bench(inputs.current(environ))
    assert (other.k_fit, other.c_fit) == (b.k, b.c) and other.k_fit > 20000  # beyond the committed k slider
    assert other.start == dict(m=40.0, c=b.c, k=b.k, x0=100.0, v0=0.0)
    assert other.paper_start == dict(m=paper.CRITICAL_MASS, c=700.0, k=3065.0, x0=100.0, v0=0.0)
    assert other.bench_files == b.files and "files of your own" in other.bench_status
    assert [c["m"] for c in other.curves] == [30.0, 40.0, 50.0, 640.0]
    assert all(c["label"] == f"{c['m']:g} kg" and c["x0"] == 0.1 for c in other.curves)
    assert other.t[0] == 0.0 and other.t[-1] == other.time_shown and len(other.t) == explorer.POINTS
    for _, name, _, lo, hi, _, value in explorer.sliders_of(other):
        assert lo <= value <= hi, (name, lo, value, hi)  # every slider reaches its starting value
    committed = explorer.results(inputs.current({}))
    assert committed.start == dict(m=40.0, c=committed.c_fit, k=committed.k_fit, x0=100.0, v0=0.0)
    assert (committed.c_fit, committed.k_fit) == (bench.bench(inputs.current({})).c, bench.bench(inputs.current({})).k)


def test_the_time_shown_fits_the_slowest_decay(r):
    slowest = max(
        [measures.settling_time(m, paper.C, paper.K, paper.X0) for m in r.masses]
        + [measures.settling_time(paper.CRITICAL_MASS, r.c_fit, r.k_fit, paper.X0)]
    )
    assert slowest == r.settling_640_paper  # 640 kg with the paper's values
    assert r.time_shown == math.ceil(explorer.TIME_MARGIN * slowest) and r.time_shown >= slowest
    assert r.y_span == pytest.approx(explorer.Y_MARGIN * 100.0, rel=1e-15)


@pytest.mark.parametrize(
    "value, expected",
    [(1.0, 1.0), (1.0000001, 2.0), (2039.2, 5000.0), (20000.0, 20000.0), (62500.0, 1e5), (3e-3, 5e-3)],
)
def test_nice_ceiling(value, expected):
    assert explorer.nice_ceiling(value) == expected


def test_the_callback_file_is_recorded_as_an_input(tmp_path, monkeypatch):
    log = tmp_path / "inputs.jsonl"
    monkeypatch.setenv(inputs.LOG_VARIABLE, str(log))
    r = explorer.results(inputs.current({}))
    records = [json.loads(line) for line in log.read_text().splitlines()]
    digest = hashlib.sha256(explorer.JS.read_bytes()).hexdigest()
    assert {"file": str(explorer.JS.resolve()), "sha256": digest} in records
    assert "function freeResponse" in r.code


_SCRIPT = """
from suspension import inputs
from suspension.chapters import explorer

print(explorer.page(explorer.results(inputs.current({}))))
"""


@pytest.mark.slow  # executes the chapter twice, each in an interpreter of its own: make test runs it
def test_the_html_is_self_contained_and_the_same_at_every_execution():
    """Two executions, each in a fresh interpreter as a kernel is, give the same page."""
    first, second = (
        subprocess.run([sys.executable, "-c", _SCRIPT], capture_output=True, text=True, check=True).stdout
        for _ in range(2)
    )
    assert first == second
    uuid = r"[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}"
    assert re.search(uuid, first) is None and "explorer-0" in first
    assert "cdn.bokeh.org" not in first and "Bokeh" in first  # the library inlined, no network
    assert first.startswith("<style>@media screen { .tag_explorer-print { display: none; } }")
    assert '<div class="explorer-live">' in first


def _chapters_with_results():
    import importlib
    import pkgutil

    import suspension.chapters

    names = sorted(m.name for m in pkgutil.iter_modules(suspension.chapters.__path__))
    return [n for n in names if hasattr(importlib.import_module(f"suspension.chapters.{n}"), "results")]


@pytest.mark.parametrize("chapter", _chapters_with_results())
def test_every_chapter_pastes_a_bench_file_path_of_many_words(tmp_path, monkeypatch, chapter):
    """A path is a name the user supplies (bench.Name), not a phrase: report's 12-word limit is not for it.

    The explorer pasted the two file names as plain strings, and a 13-word path stopped `make book`.
    """
    import importlib
    import shutil

    from suspension import report

    folder = tmp_path / "a b c d e f g h i j k l m"
    folder.mkdir()
    environ = {}
    for variable, name in (("SUSPENSION_SPRING_CSV", "spring_test.csv"), ("SUSPENSION_DAMPER_CSV", "damper_test.csv")):
        environ[variable] = str(shutil.copy(inputs.ROOT / "data" / name, folder / f"n o p q r s {name}"))
    pasted = {}
    monkeypatch.setattr(report, "paste", lambda name, value: pasted.setdefault(name, report.rendered(name, value)))
    report.paste_results(importlib.import_module(f"suspension.chapters.{chapter}").results(inputs.current(environ)))
    shown = [name for name, text in pasted.items() if str(folder) in str(text)]
    if chapter in ("damper_test", "environment", "errata", "explorer", "free_response", "asymmetric_damper"):
        assert shown, f"{chapter} pastes no bench file's name"  # so that the test pastes a long path at all
    assert all(name.endswith(report.NAME_KEYS) for name in shown)
