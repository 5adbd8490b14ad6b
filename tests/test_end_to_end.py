"""The book is a function of its inputs: switch the bench files, and every data page follows.

Needs the book built on the committed data first (``make test`` does it). The build state of
``_build`` is copied to a temporary folder, and ``make book OUT=<folder>`` runs there: the same
incremental build a user gets after changing an environment variable. In turn:

1. the bench files are switched, through the environment, to a second data set that a seeded
   generator below writes (a stiffer, progressive spring in mm; a harder damper whose compression
   damping exceeds its rebound damping, in mm/s), under file names that hold Markdown, HTML, a
   substitution, maths, spaces and non-ASCII letters: every data page's numbers and figures
   change, the pages name the new files literally, and no page keeps a sentence that is false for
   them;
2. a build with nothing changed re-executes nothing; the damper file edited in place re-executes
   the notebooks that read it and not the spring notebook, and that build is killed while its
   pages are being written;
3. the next ``make book``, on the committed data, starts afresh and gives the same book as the
   original build.

Three builds execute notebooks (the switch, the edit, the fresh start), about three times the
notebooks of one clean build.
"""

import html.parser
import os
import pathlib
import re
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
MAKE = ["make", "-C", str(ROOT), "--no-print-directory", "book"]
VARIABLES = ("SUSPENSION_SPRING_CSV", "SUSPENSION_DAMPER_CSV")

# Pages computed from the bench files, and the pages among them whose figures are all data figures.
DATA_PAGES = [
    "notebooks/spring_test",
    "notebooks/damper_test",
    "notebooks/free_response",
    "notebooks/asymmetric_damper",
    "notebooks/plausibility",
    "notebooks/forced_response",
    "notebooks/ride_comfort",
    "notebooks/claims",
    "notebooks/key_numbers",
    "notebooks/environment",
    "notebooks/explorer",
    "book/index",
    "book/conclusion",
    "book/data",
]
FIGURE_PAGES = DATA_PAGES[:7]
# Pages that name the bench files they read (the banner, or the data page's sentence).
NAMING_PAGES = [name for name in DATA_PAGES if name not in ("book/conclusion",)]
# Sentences that are true of the committed reconstruction and false of the second data set.
FALSE_FOR_OTHER_DATA = [
    "a reconstruction, not the paper's measurements",
    "lies inside the interval",
    "the rebound damping is the larger",
    "lie on the line",  # the paper's k and c beside the fitted ones, in the captions of Figures 4 and 5
    "no significant bend",  # the spring: the second data set's is progressive
]
# The pages where a sentence above is true of the second data set: its damper is straight on both strokes, and
# the absorber page says what the shape test finds on each.
TRUE_THERE = {"no significant bend": {"notebooks/damper_test"}}
# A file name that is Markdown, HTML, a MyST substitution, maths and what smart quotes rewrite
# (quotes, "...", "--") at once, with spaces and letters beyond ASCII, Chinese ones among them, which
# the figures' font lacks (drawn in the fallback font, suspension.plots.FALLBACK_FONT; in the legends
# too, which keep the name's last 16 characters): every page must show it as it is.
AWKWARD = 'bench `one` <i>two {{ commit }} *three* $x$ and $y$ ü O\'Brien "q" wait... --x 弹簧'  # no "/"

pytestmark = pytest.mark.skipif(not (HTML / "index.html").exists(), reason="build the book first: make book")


def write_other_bench(folder, seed=8608):
    """A second bench data set, unlike the committed one: returns (spring path, damper path)."""
    rng = np.random.default_rng(seed)
    x = np.linspace(0.0, 0.12, 13)  # m
    force = 18000.0 * x + 40000.0 * x**2 + rng.normal(0.0, 2.0, x.size)  # progressive: stiffens
    force[0] = 0.0
    spring = folder / f"{AWKWARD} spring.csv"
    rows = [f"{f:.1f},{d * 1e3:.3f}" for f, d in zip(np.maximum(force, 0.0), x, strict=True)]
    spring.write_text("force_N,displacement_mm\n" + "\n".join(rows) + "\n")
    v = np.linspace(0.05, 1.0, 12)  # m/s
    lines = []
    for stroke, c, sign in (("compression", 1800.0, -1.0), ("rebound", 1500.0, 1.0)):
        f = sign * (c * v + 20.0) + rng.normal(0.0, 5.0, v.size)
        lines += [f"{stroke},{sign * s * 1e3:.1f},{force:.0f}" for s, force in zip(v, f, strict=True)]
    damper = folder / f"{AWKWARD} damper.csv"
    damper.write_text("stroke,velocity_mm_per_s,force_N\n" + "\n".join(lines) + "\n")
    return spring, damper


class _Page(html.parser.HTMLParser):
    """The text a reader reads (code cells left out), the pasted numbers and the images of a built page."""

    def __init__(self):
        super().__init__()
        self.text, self.pasted, self.images, self._in_pasted, self._skip = [], [], [], 0, 0
        self._divs, self._code_from = 0, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag in ("script", "style"):
            self._skip += 1
        if tag == "div":
            self._divs += 1
            if self._code_from is None and "cell_input" in (attrs.get("class") or ""):
                self._code_from = self._divs
        if tag == "img" and "_images/" in attrs.get("src", ""):
            self.images.append(attrs["src"].rsplit("/", 1)[-1])
        if tag == "span" and "pasted-text" in (attrs.get("class") or ""):
            self._in_pasted += 1
            self.pasted.append("")

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self._skip -= 1
        if tag == "div":
            if self._code_from == self._divs:
                self._code_from = None
            self._divs -= 1
        if tag == "span" and self._in_pasted:
            self._in_pasted -= 1

    def handle_data(self, data):
        if self._skip or self._code_from is not None:
            return
        self.text.append(data)
        if self._in_pasted:
            self.pasted[-1] += data


def page(html_dir, name):
    parsed = _Page()
    parsed.feed((html_dir / f"{name}.html").read_text())
    parsed.text = re.sub(r"\s+", " ", "".join(parsed.text))
    return parsed


def _environ(**switch):
    env = {k: v for k, v in os.environ.items() if k not in VARIABLES}
    env.update({k: str(v) for k, v in switch.items()})
    return env


def _build(out, **switch):
    """``make book`` into ``out``; it leaves nothing in the temporary folder it is given."""
    temporary = out / "tmp"
    temporary.mkdir()
    env = {**_environ(**switch), "TMPDIR": str(temporary)}
    run = subprocess.run([*MAKE, f"OUT={out}"], capture_output=True, text=True, env=env, timeout=900)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    left = sorted(p.name for p in temporary.iterdir())
    assert not left, f"the build left {left} in its temporary folder"
    temporary.rmdir()
    return run.stdout


def _reexecuted(log):
    return set(re.findall(r"re-executing (\S+?):", log))


@pytest.fixture(scope="module")
def switched(tmp_path_factory):
    """The committed build copied, then rebuilt with the second data set."""
    out = tmp_path_factory.mktemp("book")
    shutil.copytree(ROOT / "_build", out / "_build", symlinks=True, ignore=shutil.ignore_patterns("screenshots"))
    spring, damper = write_other_bench(tmp_path_factory.mktemp("bench"))
    log = _build(out, SUSPENSION_SPRING_CSV=spring, SUSPENSION_DAMPER_CSV=damper)
    return out, spring, damper, log


def test_switching_the_files_reexecutes_the_notebooks_that_read_them(switched):
    log = switched[3]
    reexecuted = _reexecuted(log)
    assert {name for name in DATA_PAGES if name.startswith("notebooks/")} <= reexecuted, log[-3000:]
    assert "notebooks/derivation" not in reexecuted  # it reads no bench file
    assert "build succeeded" in log


@pytest.mark.parametrize("name", DATA_PAGES)
def test_every_data_page_changed(switched, name):
    before, after = page(HTML, name), page(switched[0] / "_build" / "html", name)
    if before.pasted:
        assert after.pasted != before.pasted, f"{name}: no glued number changed"
    else:  # the page shows computed tables, not pasted numbers
        assert after.text != before.text, f"{name}: nothing changed"
    if name in FIGURE_PAGES:
        assert after.images and not set(after.images) & set(before.images), f"{name}: a figure did not change"


@pytest.mark.parametrize("name", DATA_PAGES)
def test_no_page_keeps_a_sentence_false_for_the_new_data(switched, name):
    text = page(switched[0] / "_build" / "html", name).text
    for sentence in FALSE_FOR_OTHER_DATA:
        if name not in TRUE_THERE.get(sentence, ()):
            assert sentence not in text, f"{name}: {sentence!r}"


def test_the_fit_pages_name_the_new_files_and_say_what_they_show(switched):
    out = switched[0]
    html_dir = out / "_build" / "html"
    spring_page, damper_page = (
        page(html_dir, "notebooks/spring_test").text,
        page(html_dir, "notebooks/damper_test").text,
    )
    assert "displacement_mm to displacement_m (× 0.001)" in spring_page
    assert "velocity_mm_per_s to velocity_m_per_s (× 0.001)" in damper_page
    assert "lies outside the interval" in spring_page  # k is about 23 kN/m, not 3065
    assert "progressive: the spring stiffens under load" in spring_page
    assert "the compression damping is the larger" in damper_page
    assert "on compression, no significant bend" in damper_page  # its straight compression stroke, not the committed
    assert "files of your own, not the committed reconstruction" in page(html_dir, "book/index").text


@pytest.mark.browser
def test_the_explorer_opens_with_the_new_files_fitted_k_and_c(switched):
    """The explorer built on the second data set starts at its fitted k and c (before the builds below)."""
    from playwright.sync_api import sync_playwright

    from suspension import inputs
    from suspension.chapters import bench

    from .test_browser import CHROMIUM, FLAGS

    out, spring, damper, _ = switched
    fitted = bench.bench(inputs.current({"SUSPENSION_SPRING_CSV": str(spring), "SUSPENSION_DAMPER_CSV": str(damper)}))
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        page = browser.new_page()
        page.goto((out / "_build" / "html" / "notebooks" / "explorer.html").as_uri())
        page.wait_for_function("() => window.Bokeh && Bokeh.documents.length > 0", timeout=10_000)
        state = page.evaluate(
            """async () => { await new Promise((resolve) => setTimeout(resolve, 50));
                 const doc = Bokeh.documents[0], value = (name) => doc.get_model_by_name(name).value;
                 return {c: value("c"), k: value("k"), m: value("m"), x0: value("x0"),
                         x: Array.from(doc.get_model_by_name("response").data.x)}; }"""
        )
        browser.close()
    assert (state["c"], state["k"]) == (fitted.c, fitted.k) and fitted.k > 20000
    assert (state["m"], state["x0"]) == (40.0, 100.0) and state["x"][0] == 100.0


@pytest.mark.parametrize("name", NAMING_PAGES)
def test_every_page_shows_the_file_names_literally(switched, name):
    """The names as they are: no code span, emphasis, HTML, substitution or maths made of them."""
    out, spring, damper, _ = switched
    built = (out / "_build" / "html" / f"{name}.html").read_text()
    text = page(out / "_build" / "html", name).text
    assert str(spring) in text or str(damper) in text, name
    assert "<i>two" not in built and "&lt;i&gt;two" in built  # escaped, not an element
    assert "{{ commit }}" in text and "*three*" in text and "`one`" in text and "$x$ and $y$" in text
    assert 'O\'Brien "q" wait... --x' in text  # not O’Brien “q” wait… –x
    assert "--x 弹簧" in text and "missing from font" not in built  # matplotlib's warning, had a figure a box for 弹


def _killed_while_writing(out, **switch):
    """Run ``make book`` until it has written a few pages, then kill it; return what it printed."""
    seen, deadline = [], time.monotonic() + 600
    with subprocess.Popen(
        [*MAKE, f"OUT={out}"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={**_environ(**switch), "PYTHONUNBUFFERED": "1"},  # each line as it is printed
        start_new_session=True,
    ) as build:
        for line in build.stdout:
            seen.append(line)
            if "writing output" in line and len([s for s in seen if "writing output" in s]) > 3:
                break
            assert time.monotonic() < deadline, "".join(seen[-50:])
        os.killpg(build.pid, signal.SIGKILL)
        build.wait()
    log = "".join(seen)
    assert "writing output" in log, log[-3000:]
    return log


def test_a_rebuild_with_nothing_changed_reexecutes_nothing_and_an_edit_reexecutes_its_readers(switched):
    """The edited file's readers are re-executed, the others not; that build is killed as it writes pages."""
    out, spring, damper, _ = switched
    switch = dict(SUSPENSION_SPRING_CSV=spring, SUSPENSION_DAMPER_CSV=damper)
    assert _reexecuted(_build(out, **switch)) == set()
    damper.write_text(damper.read_text().replace("rebound,50.0,", "rebound,50.0,1", 1))
    reexecuted = _reexecuted(_killed_while_writing(out, **switch))  # said before the notebooks run
    assert "notebooks/damper_test" in reexecuted and "notebooks/spring_test" not in reexecuted
    assert (out / "_build" / ".unfinished").exists()


def test_a_killed_build_is_followed_by_a_complete_one(switched):
    """After the killed build, make book on the committed data starts afresh and gives the original book."""
    out = switched[0]
    marker = out / "_build" / ".unfinished"
    assert marker.exists(), "the build before was not killed"
    log = _build(out)
    assert "the last build did not finish: building from scratch" in log
    assert not marker.exists()
    # on the committed data again, the notebooks nbval executed (in make test) are not executed again
    book_build = load_extension("book_build")
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        kept = book_build.nbval_execution(out / "_build" / "nbval", path) is not None
        assert (f"not executing notebooks/{path.stem}:" in log) == kept, path.stem
        assert (f"{path}: Executing notebook" in log) != kept, path.stem
    html_dir = out / "_build" / "html"
    pages = sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html") if "_static" not in p.parts)
    assert (
        sorted(p.relative_to(html_dir).as_posix() for p in html_dir.rglob("*.html") if "_static" not in p.parts)
        == pages
    )
    for name in [p.removesuffix(".html") for p in pages if p.startswith(("book/", "notebooks/"))]:
        before, after = page(HTML, name), page(html_dir, name)
        assert after.images == before.images, name
        if name != "notebooks/environment":  # the execution table gives times
            assert after.pasted == before.pasted, name
        for image in after.images:
            assert (html_dir / "_images" / image).is_file(), f"{name}: {image} missing"
    for key in ("docnames", "titles"):  # every page in the search index
        pattern = rf'"{key}": ?\[([^\]]*)\]'
        assert re.search(pattern, (html_dir / "searchindex.js").read_text()).group(1) == re.search(
            pattern, (HTML / "searchindex.js").read_text()
        ).group(1)


def test_the_generator_is_seeded(tmp_path):
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir(), second.mkdir()
    for a, b in zip(write_other_bench(first), write_other_bench(second), strict=True):
        assert a.read_bytes() == b.read_bytes()
