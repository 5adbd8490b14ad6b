"""The built book in a real browser, offline: math typeset, images loaded, no errors, no requests out.

Needs the book built first (`make test` does it) and Debian's chromium (`.ci/run` installs it).
Every page of ``_build/html`` is opened from disk in headless Chromium with every request that is
not a ``file://`` URL blocked and recorded. A screenshot of each page is saved under
``_build/screenshots/`` for a person to look at.
"""

import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = os.environ.get("CHROMIUM", shutil.which("chromium") or "/usr/bin/chromium")
# Every page of the book; _static holds the theme's own fragments, not pages.
PAGES = (
    sorted(p for p in HTML.rglob("*.html") if p.relative_to(HTML).parts[0] not in ("_static", "_sources"))
    if HTML.exists()
    else []
)

pytestmark = pytest.mark.browser

# Flags for a root, offline, headless run: without the background-networking ones Chromium tries
# to reach its own services at start-up.
FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--proxy-server=127.0.0.1:9",  # any request that escaped the router would fail, not leave
]

WAIT_FOR_MATHJAX = """
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  const math = [...document.querySelectorAll('.math')];
  const raw = math.filter(el => !el.querySelector('mjx-container')).map(el => el.textContent.slice(0, 80));
  const images = [...document.images].filter(img => !(img.complete && img.naturalWidth > 0)).map(img => img.src);
  const text = document.body.innerText;
  return {
    mathjax: Boolean(window.MathJax && MathJax.version), math: math.length, raw: raw, broken: images,
    images: document.images.length, leftover: (text.match(/\\\\\\(|\\\\\\[|\\$\\$/g) || []).length,
  };
}
"""


def test_the_book_is_built():
    assert (HTML / "index.html").exists(), "build the book first: make book"
    assert len(PAGES) >= 10


@pytest.fixture(scope="module")
def browser():
    if not pathlib.Path(CHROMIUM).exists():
        pytest.fail(f"no Chromium at {CHROMIUM}: install Debian's package (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        instance = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield instance
        instance.close()


@pytest.mark.parametrize("page_path", PAGES, ids=[str(p.relative_to(HTML)) for p in PAGES])
def test_page_renders_offline(browser, page_path):
    context = browser.new_context(viewport={"width": 1280, "height": 900}, service_workers="block")
    outside, console_errors, page_errors, failed = [], [], [], []

    def route(request_route):
        url = request_route.request.url
        if url.startswith(("file://", "data:", "blob:", "about:")):
            request_route.continue_()
        else:
            outside.append(url)
            request_route.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("console", lambda msg: console_errors.append(msg.text) if msg.type == "error" else None)
    page.on("pageerror", lambda err: page_errors.append(str(err)))
    page.on("requestfailed", lambda req: failed.append(req.url) if req.url.startswith("file://") else None)
    page.goto(page_path.as_uri(), wait_until="load")
    page.wait_for_load_state("networkidle")  # index.html redirects to book/index.html: wait for it
    state = page.evaluate(WAIT_FOR_MATHJAX)
    SHOTS.mkdir(parents=True, exist_ok=True)
    name = str(page_path.relative_to(HTML)).replace("/", "_").removesuffix(".html")
    page.screenshot(path=SHOTS / f"{name}.png", full_page=True)
    context.close()

    assert outside == [], f"requests outside file://: {outside}"
    assert failed == [], f"files that failed to load: {failed}"
    assert console_errors == [], f"console errors: {console_errors}"
    assert page_errors == [], f"page errors: {page_errors}"
    assert state["broken"] == [], f"images that did not load: {state['broken']}"
    if state["math"]:
        assert state["mathjax"], "the page has math but MathJax did not load"
        assert state["raw"] == [], f"math left as raw TeX: {state['raw']}"
    assert state["leftover"] == 0, "TeX delimiters left in the page text"


def test_pages_with_math_and_figures_have_them(browser):
    """The chapters that should show math and figures really do (guards against an empty page)."""
    expected = {
        "book/introduction.html": ("math", 11),
        "notebooks/derivation.html": ("math", 10),
        "notebooks/spring_test.html": ("images", 1),
        "notebooks/damper_test.html": ("images", 1),
        "notebooks/free_response.html": ("images", 2),
    }
    context = browser.new_context()
    context.route("**/*", lambda r: r.continue_() if r.request.url.startswith("file://") else r.abort())
    page = context.new_page()
    for rel, (kind, at_least) in expected.items():
        page.goto((HTML / rel).as_uri(), wait_until="load")
        state = page.evaluate(WAIT_FOR_MATHJAX)
        assert state[kind] >= at_least, f"{rel}: {state[kind]} {kind}, expected at least {at_least}"
    context.close()
