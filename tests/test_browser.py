"""The built book in a real browser, offline: it renders, it can be navigated, and it fits the screen.

Needs the book built first (`make test` does it) and Debian's chromium (`.ci/run` installs it).
Every page of ``_build/html`` is opened from disk in headless Chromium with every request that is
not a ``file://`` URL blocked and recorded, and checked for:

- rendering: math typeset, images loaded, no console or page errors, no request out;
- navigation: one header bar and one search entry point at 400, 800 and 1280 px; at 400 and 800 px
  the menu and contents buttons open their panels on screen, at 1280 px the menu button hides and
  shows the sidebar;
- width: at 400 px no page scrolls sideways, no table is wider than the screen (a table of three
  columns or more is a list of cards) and no line of code or printed output is cut off; at 1280 px
  no line of code or printed output is cut off, folded code cells opened;
- maths: at 400 px no maths is set below MATH_FLOOR_PX, the size of the text (book/_static/book.js
  shrinks a wide equation down to it, no further);
- figures: at 400 px no text in a figure, sub- and superscripts included, is drawn under 9 CSS px
  (measured in the browser); a figure opens full size; every image's alt text says what it shows
  (not a file name, not its caption's first sentence); in the dark theme a figure is shown
  inverted, not as a white box;
- tables: every table has a number and a caption;
- code: every code cell is folded, and one "show all code" switch per page opens and folds them all;
- names: a name the user supplies is isolated from the text around it (a right-to-left mark in it
  reorders only the name).

Screenshots of every page at 400 px and 1280 px, in the light and the dark theme, are saved under
``_build/screenshots/`` for a person to look at.
"""

import contextlib
import os
import pathlib
import shutil
import sys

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
IDS = [str(p.relative_to(HTML)) for p in PAGES]
PHONE, DESKTOP = 400, 1280

# Lines of code wider than the text column at 1280 px that this test lets pass: where each is, and
# why. The notebook ones are in folded figure and table cells, whose code belongs to the figure and
# table work (issue 12, items 4 and 6); the data/README.md ones are in the developer notes that the
# data page includes as they are. Wrapping a line there takes it off this list (a line that is gone
# fails test_allowed_long_lines_are_where_they_are_said_to_be). A new long line anywhere else fails.
FIGURE, TABLE, README = "folded figure cell", "folded table cell", "data/README.md"
ALLOWED_LONG_LINES = {
    ".venv/bin/python data/generate.py            # refuses to overwrite the committed files": README,
    ".venv/bin/python data/generate.py --force    # overwrites; then update the hashes in datapackage.json": README,
}

pytestmark = pytest.mark.browser

# The Chromium flags of an offline, headless run as root: the PDF printer's, one list for both.
sys.path.insert(0, str(ROOT / "book" / "_ext"))
from pdf_print import FLAGS  # noqa: E402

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
    theme: document.documentElement.dataset.theme,
  };
}
"""

# Shared by the scripts below: is an element drawn (not hidden, not in a closed dialog)?
SHOWN = """
const shown = el => {
  if (!el || el.closest('dialog:not([open])')) return false;
  const r = el.getBoundingClientRect(), s = getComputedStyle(el);
  return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && s.display !== 'none';
};
"""

# The header bars drawn and the search entry points a reader can see.
CHROME = (
    "() => {"
    + SHOWN
    + """
  const search = [...document.querySelectorAll(
    '.search-button-field, .search-button, form.bd-search, #searchbox, form[action$="search.html"]')]
    .filter(shown).map(el => el.className || el.tagName);
  const bars = [...document.querySelectorAll('#pst-header, .bd-header-article')]
    .filter(el => shown(el) && el.getBoundingClientRect().height > 1)
    .map(el => el.id === 'pst-header' ? 'top bar' : 'article header');
  return {search, bars};
}
"""
)

# A panel is open when it is drawn inside the viewport, wide enough to read, and its links are
# on screen.
PANEL = (
    "(selector) => {"
    + SHOWN
    + """
  const panel = document.querySelector(selector);
  if (!shown(panel)) return {open: false, why: 'not drawn'};
  const r = panel.getBoundingClientRect();
  const links = [...panel.querySelectorAll('a')].filter(shown);
  const onScreen = links.filter(a => {
    const q = a.getBoundingClientRect();
    return q.left >= 0 && q.right <= window.innerWidth + 1 && q.top >= 0 && q.top < window.innerHeight;
  });
  return {
    open: r.left >= -1 && r.right <= window.innerWidth + 1 && r.width >= 200 && onScreen.length > 0,
    why: `panel at ${Math.round(r.left)}..${Math.round(r.right)} px, ${onScreen.length} links on screen`,
  };
}
"""
)

# What sticks out to the right of the viewport without a scrolling box around it.
SIDEWAYS = """
() => {
  const vw = document.documentElement.clientWidth, out = [];
  for (const el of document.querySelectorAll('body *')) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.right <= vw + 1) continue;
    let p = el.parentElement, boxed = false;
    for (; p && p !== document.body; p = p.parentElement) {
      if (['auto', 'scroll', 'hidden', 'clip'].includes(getComputedStyle(p).overflowX)) { boxed = true; break; }
    }
    if (!boxed) out.push(`${el.tagName.toLowerCase()}.${el.className} to ${Math.round(r.right)} px`);
  }
  return {width: document.documentElement.scrollWidth, viewport: vw, out: out.slice(0, 5)};
}
"""

# Every block of code or printed output, folded cells opened: is any line wider than its box?
CUT_OFF = """
() => {
  document.querySelectorAll('details').forEach(d => { d.open = true; });
  const out = [];
  for (const pre of document.querySelectorAll('.bd-article pre')) {
    if (pre.scrollWidth <= pre.clientWidth) continue;
    const s = getComputedStyle(pre);
    const probe = document.createElement('span');
    probe.textContent = 'x'.repeat(100);
    pre.appendChild(probe);
    const char = probe.getBoundingClientRect().width / 100;
    probe.remove();
    const room = (pre.clientWidth - parseFloat(s.paddingLeft) - parseFloat(s.paddingRight)) / char;
    out.push({fits: Math.floor(room), text: pre.textContent, where: pre.closest('.cell_output') ? 'output' : 'code'});
  }
  return out;
}
"""


# Every displayed equation wider than its box (after book/_static/book.js has fitted them).
EQUATIONS = """
() => [...document.querySelectorAll('.bd-article mjx-container[display="true"]')]
  .filter(m => m.getBoundingClientRect().width > 0 && m.scrollWidth > m.clientWidth + 1)
  .map(m => ({need: m.scrollWidth, room: m.clientWidth, text: m.textContent.slice(0, 60)}))
"""

#: The smallest size (CSS px) maths may be set at on a phone: the size of the body text. book.js sets
#: a displayed equation wider than the column smaller until it fits, but not below the text around
#: it; one still too wide scrolls sideways (issue 23: errata 9 and 10 were shrunk to 60 %).
MATH_FLOOR_PX = 16
#: The smallest font size (CSS px) of any text in a figure on a phone (issue 23), a sub- or
#: superscript's too: the size of its em, as CSS sizes text (the digits of 9 px text are 6.6 px high).
FIGURE_FLOOR_PX = 9

# The size every drawn formula of the article is set at (a displayed one as book.js fitted it).
MATH_SIZES = """
() => [...document.querySelectorAll('.bd-article mjx-container')]
  .filter(m => m.getBoundingClientRect().width > 0)
  .map(m => ({size: parseFloat(getComputedStyle(m).fontSize), display: m.getAttribute('display') === 'true',
              text: m.textContent.slice(0, 60)}))
"""

# Every table of the article: its width against the viewport's, whether its box scrolls, and
# whether it has a number and a caption (Sphinx's numfig: a <caption> or a .numbered-table's).
TABLES = """
() => [...document.querySelectorAll('.bd-article table')].map(t => {
  const box = t.closest('.pst-scrollable-table-container') || t.parentElement;
  const numbered = t.closest('.numbered-table');
  const caption = numbered ? numbered.querySelector(':scope > .caption') : t.querySelector('caption');
  return {
    right: t.getBoundingClientRect().right, width: t.getBoundingClientRect().width,
    viewport: document.documentElement.clientWidth, scrolls: box.scrollWidth > box.clientWidth + 1,
    number: caption && caption.querySelector('.caption-number')
      ? caption.querySelector('.caption-number').textContent.trim() : null,
    caption: caption ? (caption.querySelector('.caption-text') || caption).textContent.trim() : null,
    head: (t.querySelector('th') || t).textContent.trim().slice(0, 40),
  };
})
"""

# Every image of the article: its file, its alt text, the size it is drawn at, the caption of its
# figure (or the paragraph after it, as the home page's figure has), and the link around it.
#: Each explorer's CSS filter and the background of the output box around it.
EXPLORERS = """() => Array.from(document.querySelectorAll('.explorer-live'), (e) => ({
  filter: getComputedStyle(e).filter,
  box: getComputedStyle(e.closest('div.output')).backgroundColor,
}))"""

IMAGES = """
() => [...document.querySelectorAll('.bd-article img')].map(img => {
  const figure = img.closest('figure');
  let caption = figure ? figure.querySelector('figcaption .caption-text') : null;
  if (!caption) {
    const block = img.closest('.output, .cell_output, p') || img;
    caption = block.nextElementSibling;
  }
  const link = img.closest('a');
  return {
    src: img.getAttribute('src'), file: decodeURIComponent(new URL(img.src).pathname),
    alt: img.getAttribute('alt'), width: img.getBoundingClientRect().width, figure: Boolean(figure),
    caption: caption ? caption.textContent.trim() : '', link: link ? link.href : null, href: img.src,
    filter: getComputedStyle(img).filter,
  };
})
"""


#: Each text of an SVG figure drawn in the page, as a reader sees it: the size its glyphs are drawn at,
#: in CSS px. matplotlib draws a text as a group of glyphs (``<use>`` of a glyph path), each path in
#: units of which 100 are the font's em (its own ``scale(1/64)`` aside), so a glyph's font size is 100
#: times the vertical scale that the browser draws it with (``getScreenCTM``): the group's scale, a
#: sub- or superscript's own ``scale(0.7)``, the SVG's viewBox on the width it is drawn at. ``height``
#: is the glyph's drawn height (its box on the screen), which a ruler on a screenshot measures: the
#: digits of DejaVu Sans are 0.73 em high, so text of 10 CSS px has digits 7.3 px high.
GLYPHS = """
() => [...document.querySelectorAll('svg g[id^="text_"]')].map(g => {
  const comment = [...g.childNodes].find(n => n.nodeType === Node.COMMENT_NODE);
  const glyphs = [...g.querySelectorAll('use')].map(use => {
    const m = use.getScreenCTM();
    return { size: 100 * Math.hypot(m.c, m.d), height: use.getBoundingClientRect().height,
             glyph: use.getAttribute('xlink:href') || use.getAttribute('href') };
  });
  return { text: comment ? comment.textContent.trim() : '', glyphs };
}).filter(t => t.glyphs.length)
"""


def drawn_text(context, file, width):
    """The texts of the SVG figure ``file`` drawn ``width`` CSS px wide, as :data:`GLYPHS` returns them.

    The file is drawn inline in a page of ``context`` (an ``<img>``'s SVG has no DOM to measure),
    at the width the figure has in the book's page."""
    import re

    svg = pathlib.Path(file).read_text()
    svg = svg[svg.index("<svg") :]
    # drawn at the image's width: matplotlib gives the SVG its size in pt, and a viewBox
    svg, found = re.subn(r'^<svg([^>]*?) width="[^"]*" height="[^"]*"', rf'<svg\1 width="{width}px"', svg, count=1)
    assert found, f"{file}: no width and height in its <svg> tag"
    probe = context.new_page()
    try:
        probe.set_content(f'<html><body style="margin: 0">{svg}</body></html>')
        return probe.evaluate(GLYPHS)
    finally:
        probe.close()


def alt_text_faults(images):
    """What is wrong with the alt texts of a page's images: missing, a file name, or the caption again."""
    import re

    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    from figures import first_sentence

    def words(text):
        return re.findall(r"\w+", text.lower())

    wrong = []
    for image in images:
        alt, name = (image["alt"] or "").strip(), pathlib.PurePosixPath(image["file"]).name
        caption = re.sub(r"^(Fig\.|Figure) \d+\s*", "", image["caption"])
        if not alt:
            wrong.append(f"{name}: no alt text")
        elif name in alt or re.search(r"\.(svg|png|jpe?g|csv|ipynb)\b|[0-9a-f]{16}", alt):
            wrong.append(f"{name}: a file name as alt text: {alt!r}")
        elif caption and words(alt) == words(first_sentence(caption)):
            wrong.append(f"{name}: the alt text is the caption's first sentence: {alt!r}")
    return wrong


@pytest.fixture(scope="module")
def browser():
    if not pathlib.Path(CHROMIUM).exists():
        pytest.fail(f"no Chromium at {CHROMIUM}: install Debian's package (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        instance = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield instance
        instance.close()


@pytest.fixture(scope="module")
def shots():
    """_build/screenshots, emptied of pages: the screenshots there are this run's, of pages that exist.

    Only the pages' screenshots go; the folder of test_explorer's, which may run at the same time
    (make test runs the tests in parallel), stays.
    """
    SHOTS.mkdir(parents=True, exist_ok=True)
    for old in SHOTS.glob("*.png"):
        old.unlink()
    return SHOTS


@contextlib.contextmanager
def opened(browser, page_path, width, mode="light"):
    """The page at a viewport width in a colour mode; yields (page, problems seen while loading)."""
    context = browser.new_context(viewport={"width": width, "height": 900}, service_workers="block")
    problems = {"outside": [], "console": [], "page": [], "failed": []}

    def route(request_route):
        url = request_route.request.url
        if url.startswith(("file://", "data:", "blob:", "about:")):
            request_route.continue_()
        else:
            problems["outside"].append(url)
            request_route.abort()

    context.route("**/*", route)
    # the reader's choice of the theme's colour mode, as its switch stores it
    context.add_init_script(f"localStorage.setItem('mode', '{mode}'); localStorage.setItem('theme', '{mode}');")
    page = context.new_page()
    page.on("console", lambda msg: problems["console"].append(msg.text) if msg.type == "error" else None)
    page.on("pageerror", lambda err: problems["page"].append(str(err)))
    page.on("requestfailed", lambda req: problems["failed"].append(req.url) if req.url.startswith("file://") else None)
    page.goto(page_path.as_uri(), wait_until="load")
    if page_path == HTML / "index.html":  # it redirects to book/index.html: wait for that page
        page.wait_for_url("**/book/index.html", wait_until="load")
    try:
        yield page, problems
    finally:
        context.close()


def shot_name(page_path, width, mode):
    return f"{str(page_path.relative_to(HTML)).replace('/', '_').removesuffix('.html')}-{width}-{mode}.png"


def test_the_book_is_built():
    assert (HTML / "index.html").exists(), "build the book first: make book"
    assert len(PAGES) >= 10


# Each page is opened twice: at 1280 px (rendering, the header, the tables, the dark theme, then the
# code widths), and at 400 px (the widths, the figures, the maths, the header and panels, the dark
# theme, the code widths), then turned to 800 px (the header and panels). Each test collects what
# is wrong and reports it all at once.


def rendering(problems, state):
    """What is wrong with how the page loaded and rendered, offline."""
    wrong = [
        f"{what}: {problems[key]}"
        for key, what in (
            ("outside", "requests outside file://"),
            ("failed", "files that failed to load"),
            ("console", "console errors"),
            ("page", "page errors"),
        )
        if problems[key]
    ]
    if state["broken"]:
        wrong.append(f"images that did not load: {state['broken']}")
    if state["math"] and not state["mathjax"]:
        wrong.append("the page has math but MathJax did not load")
    if state["math"] and state["raw"]:
        wrong.append(f"math left as raw TeX: {state['raw']}")
    if state["leftover"]:
        wrong.append("TeX delimiters left in the page text")
    return wrong


# The theme's own switch, pressed as a reader presses it (it goes round auto, light and dark) until
# the page is dark; the theme it gives.
TO_DARK = """() => {
  const button = document.querySelector('.theme-switch-button');
  for (let press = 0; button && press < 3 && document.documentElement.dataset.theme !== 'dark'; press++) {
    button.click();
  }
  return document.documentElement.dataset.theme;
}"""


def in_the_dark(page, shot):
    """The page switched to the dark theme, screenshot to ``shot`` for a person to look at: what is wrong.

    A figure shown as it is drawn, on white, or the explorer (drawn by Bokeh on white) not inverted
    as the figures are, or in a grey box.
    """
    theme = page.evaluate(TO_DARK)
    if theme != "dark":
        return [f"the theme's switch gives the theme {theme!r}, never 'dark'"]
    page.screenshot(path=shot, full_page=True)
    white = [pathlib.Path(i["file"]).name for i in page.evaluate(IMAGES) if "invert" not in i["filter"]]
    wrong = [f"figures shown as they are drawn, on white, in the dark theme: {white}"] if white else []
    explorers = page.evaluate(EXPLORERS)
    if not all("invert" in e["filter"] and e["box"] == "rgba(0, 0, 0, 0)" for e in explorers):
        wrong.append(f"the explorer, in the dark theme: {explorers}")
    return wrong


def header_and_search(page):
    """What is wrong with the page's header: more than one bar, or not one search entry point."""
    chrome = page.evaluate(CHROME)
    wrong = []
    if chrome["bars"] != ["article header"]:
        wrong.append(f"header bars drawn: {chrome['bars']}")
    if len(chrome["search"]) != 1:
        wrong.append(f"{len(chrome['search'])} search entry points shown: {chrome['search']}")
    return wrong


def click_opens(page, button, panel):
    """Click the visible `button`: what is wrong if `panel` does not open on screen, or stays open."""
    buttons = [b for b in page.query_selector_all(button) if b.is_visible()]
    if len(buttons) != 1:
        return [f"{len(buttons)} visible {button} buttons"]
    buttons[0].click()
    if not becomes(page, panel, True):  # within the dialog's opening transition
        return [f"{button} did not open {panel}: {page.evaluate(PANEL, panel)['why']}"]
    page.keyboard.press("Escape")
    return [] if becomes(page, panel, False) else [f"{panel} did not close on Escape"]


def becomes(page, panel, is_open, seconds=2.0):
    """Whether ``panel`` is open (or closed) within ``seconds``, as ``PANEL`` judges it."""
    from playwright.sync_api import TimeoutError as Timeout

    try:
        page.wait_for_function(
            f"(s) => ({PANEL})(s).open === {str(is_open).lower()}", arg=panel, timeout=seconds * 1000
        )
    except Timeout:
        return False
    return True


def panels(page):
    """Below the desktop layout the sidebars are panels: their buttons open them, Escape closes them."""
    wrong = click_opens(page, ".primary-toggle", "#pst-primary-sidebar-modal")
    if page.query_selector(".bd-sidebar-secondary .page-toc"):  # a page with sections
        wrong += click_opens(page, ".secondary-toggle", "#pst-secondary-sidebar-modal")
    elif any(b.is_visible() for b in page.query_selector_all(".secondary-toggle")):
        wrong.append("a contents button on a page without sections")
    return wrong


@pytest.mark.parametrize("page_path", PAGES, ids=IDS)
def test_on_a_phone_and_a_tablet(browser, shots, page_path):
    """At 400 px: nothing scrolls sideways, one header, one search, and the menu and contents open;
    then turned to 800 px, still without the sidebars: one header, one search, the panels open."""
    with opened(browser, page_path, PHONE) as (page, _):
        page.evaluate(WAIT_FOR_MATHJAX)
        page.screenshot(path=shots / shot_name(page_path, PHONE, "light"), full_page=True)
        # the dark shot at once, of the page as the light one shows it: the checks below open panels
        wrong = in_the_dark(page, shots / shot_name(page_path, PHONE, "dark"))
        wide = page.evaluate(SIDEWAYS)
        wrong += [] if wide["width"] <= wide["viewport"] else [f"page {wide['width']} px wide: {wide['out']}"]
        wrong += [
            f"table {t['number']} ({t['head']!r}): {round(t['width'])} px wide, scrolls sideways"
            for t in page.evaluate(TABLES)
            if t["scrolls"] or t["right"] > t["viewport"] + 1
        ]
        wrong += figure_text(page.context, page.evaluate(IMAGES))
        wrong += small_maths(page.evaluate(MATH_SIZES))
        wrong += header_and_search(page) + panels(page)
        blocks = page.evaluate(CUT_OFF)  # opens the folded cells: last
        wrong += [f"equation cut off, {m['need']} > {m['room']} px: {m['text']}" for m in page.evaluate(EQUATIONS)]
        page.set_viewport_size({"width": 800, "height": 900})
        wrong += [f"at 800 px: {fault}" for fault in header_and_search(page) + panels(page)]
    wrong += cut_off(blocks)
    assert wrong == [], "\n".join(wrong)


def small_maths(sizes):
    """The formulas set smaller than MATH_FLOOR_PX."""
    return [
        f"{'displayed' if m['display'] else 'inline'} maths at {m['size']:.1f} px < {MATH_FLOOR_PX} px: {m['text']}"
        for m in sizes
        if m["size"] < MATH_FLOOR_PX - 0.05
    ]


def figure_text(context, images):
    """The figures whose smallest text is drawn under 9 CSS px, sub- and superscripts included
    (measured in the browser, at the width the figure is drawn: :func:`drawn_text`)."""
    wrong = []
    for image in images:
        if not image["file"].endswith(".svg"):
            continue
        name = pathlib.Path(image["file"]).name
        texts = drawn_text(context, image["file"], image["width"])
        if not texts:
            wrong.append(f"{name}: no text found in the SVG")
            continue
        size, text = min((min(g["size"] for g in t["glyphs"]), t["text"]) for t in texts)
        if size < FIGURE_FLOOR_PX - 0.05:
            wrong.append(f"{name}: text drawn at {size:.1f} px, under {FIGURE_FLOOR_PX} px: {text!r}")
    return wrong


def cut_off(blocks):
    """The lines of code or output wider than their box, but for the allowed ones."""
    return [
        f"{block['where']} cut off, {len(line)} > {block['fits']} characters: {line.strip()}"
        for block in blocks
        for line in block["text"].split("\n")
        if len(line) > block["fits"] and line.strip() not in ALLOWED_LONG_LINES
    ]


@pytest.mark.parametrize("page_path", PAGES, ids=IDS)
def test_on_the_desktop(browser, shots, page_path):
    """At 1280 px, offline: it renders, one header, one search, no line of code or output cut off."""
    with opened(browser, page_path, DESKTOP) as (page, problems):
        state = page.evaluate(WAIT_FOR_MATHJAX)
        page.screenshot(path=shots / shot_name(page_path, DESKTOP, "light"), full_page=True)
        # the dark shot at once, of the page as the light one shows it: the checks below press switches
        wrong = in_the_dark(page, shots / shot_name(page_path, DESKTOP, "dark"))
        wrong += header_and_search(page) + code_switch(page)
        wrong += [
            f"a table ({t['head']!r}) without a number and a caption: {t['number']!r}, {t['caption']!r}"
            for t in page.evaluate(TABLES)
            if not (t["number"] or "").startswith("Table") or not t["caption"]
        ]
        images = page.evaluate(IMAGES)
        wrong += alt_text_faults(images)
        wrong += [
            f"{pathlib.Path(i['file']).name}: a tap does not open it full size (link {i['link']})"
            for i in images
            if i["figure"] and i["link"] != i["href"]
        ]
        # layout.css: a wide table is set smaller on a desktop, a checksum breaks; none overflows its box
        wrong += [
            f"a table wider than the text column: {table}"
            for table in page.evaluate(
                """() => [...document.querySelectorAll('.bd-article .pst-scrollable-table-container')]
                    .filter(box => box.scrollWidth > box.clientWidth + 1)
                    .map(box => [box.closest('.numbered-table')?.id, box.scrollWidth, box.clientWidth])"""
            )
        ]
        wrong += [
            f"a supplied name not isolated from the text around it (unicode-bidi: {bidi})"
            for bidi in page.evaluate(
                "() => [...document.querySelectorAll('.pasted-name')].map(el => getComputedStyle(el).unicodeBidi)"
            )
            if bidi != "isolate"
        ]
        blocks = page.evaluate(CUT_OFF)  # opens the folded cells: after the screenshots
    wrong += rendering(problems, state) + cut_off(blocks)
    assert wrong == [], "\n".join(wrong)


SWITCH = """
() => {
  const folds = [...document.querySelectorAll('.bd-article details.hide.above-input')];
  const bare = [...document.querySelectorAll('.bd-article .cell_input')].filter(el => !el.closest('details.hide'));
  const switches = [...document.querySelectorAll('.bd-article button.code-switch')];
  const open = () => folds.filter(d => d.open).length;
  const state = {folds: folds.length, bare: bare.length, switches: switches.length, open: open()};
  if (switches.length === 1) {
    switches[0].click();
    state.opened = open();
    state.label = switches[0].textContent;
    switches[0].click();
    state.closed = open();
  }
  return state;
}
"""


def code_switch(page):
    """What is wrong with the page's code: a cell not folded, or no one switch that opens and folds all."""
    state = page.evaluate(SWITCH)
    wrong = [f"{state['bare']} code cells shown unfolded"] if state["bare"] else []
    if state["folds"] == 0:
        return wrong + ([f"{state['switches']} code switches on a page without code"] if state["switches"] else [])
    if state["switches"] != 1:
        return [*wrong, f"{state['switches']} 'show all code' switches for {state['folds']} code cells"]
    if state["open"] != 0:
        wrong.append(f"{state['open']} of {state['folds']} code cells open on load")
    if state["opened"] != state["folds"] or state["label"] != "Hide all code":
        wrong.append(f"the switch opened {state['opened']} of {state['folds']} code cells ({state['label']!r})")
    if state["closed"] != 0:
        wrong.append(f"the switch, pressed again, left {state['closed']} code cells open")
    return wrong


def test_menu_button_hides_and_shows_the_sidebar_on_the_desktop(browser):
    with opened(browser, HTML / "notebooks" / "free_response.html", DESKTOP) as (page, _):
        sidebar = "#pst-primary-sidebar"
        assert page.evaluate(PANEL, sidebar)["open"], "the sidebar is not shown on the desktop"
        assert page.evaluate(PANEL, ".bd-sidebar-secondary")["open"], "the contents are not shown"
        page.locator(".primary-toggle").first.click()
        assert becomes(page, sidebar, False), "the menu button did not hide the sidebar"
        page.locator(".primary-toggle").first.click()
        assert becomes(page, sidebar, True), "the menu button did not show the sidebar again"


def test_allowed_long_lines_are_where_they_are_said_to_be():
    """The allowance covers folded notebook cells and the included README only, and no line that is gone."""
    import nbformat

    found = {README: [line.strip() for line in (ROOT / "data" / "README.md").read_text().split("\n")]}
    found[FIGURE] = found[TABLE] = []
    for path in (ROOT / "notebooks").glob("*.ipynb"):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "code" and "hide-input" in cell.metadata.get("tags", []):
                found[FIGURE] += [line.strip() for line in cell.source.split("\n")]
    elsewhere = [line for line, where in ALLOWED_LONG_LINES.items() if line not in found[where]]
    assert elsewhere == [], f"allowed long lines not where the allowance says (or gone: remove them): {elsewhere}"


def test_pasted_text_reads_in_the_weight_of_the_text_around_it(browser):
    """Bold is emphasis: a pasted number or phrase is drawn in the weight of its sentence."""
    with opened(browser, HTML / "notebooks" / "spring_test.html", DESKTOP) as (page, _):
        weights = page.evaluate(
            """() => [...document.querySelectorAll("span.pasted-text")].map((el) => [
                el.textContent, Number(getComputedStyle(el).fontWeight),
                Number(getComputedStyle(el.parentElement).fontWeight)])"""
        )
    assert len(weights) > 10
    assert all(own == around for _, own, around in weights), weights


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


def test_the_checks_report_a_broken_page(browser, tmp_path):
    """What the page tests look for, on a page that has each fault: every one is reported."""
    page_path = tmp_path / "broken.html"
    page_path.write_text(
        "<html><body><p>$$ x $$</p><div class='math'>\\(x^2\\)</div>"
        "<img src='missing.png'><img src='https://example.org/figure.png'>"
        "<script>console.error('boom'); throw new Error('bad');</script></body></html>"
    )
    with opened(browser, page_path, DESKTOP) as (page, problems):
        state = page.evaluate(WAIT_FOR_MATHJAX)
        never = becomes(page, "#no-such-panel", True, seconds=0.2)
        closed = becomes(page, "#no-such-panel", False, seconds=0.2)
    wrong = "\n".join(rendering(problems, state))
    for fault in (
        "requests outside file://: ['https://example.org/figure.png']",
        "files that failed to load: ['" + (tmp_path / "missing.png").as_uri(),
        "page errors: ['bad']",
        "images that did not load",
        "the page has math but MathJax did not load",
        "math left as raw TeX: ['\\\\(x^2\\\\)']",
        "TeX delimiters left in the page text",
    ):
        assert fault in wrong, (fault, wrong)
    assert any(line.startswith("console errors:") and "'boom'" in line for line in wrong.split("\n")), wrong
    assert (never, closed) == (False, True)


# A displayed equation far wider than a phone, added to a page of the book and fitted by book.js.
WIDE_EQUATION = r"""
async () => {
  const div = document.createElement('div');
  div.className = 'math notranslate nohighlight';
  div.textContent = '\\[' + Array.from({length: 12}, (_, i) => `a_{${i}} \\cos(${i + 1}.2345 t)`).join(' + ') + '\\]';
  document.querySelector('.bd-article section').append(div);
  await MathJax.typesetPromise([div]);
  fitEquations();
  const math = div.querySelector('mjx-container');
  return {size: parseFloat(getComputedStyle(math).fontSize), scrolls: math.classList.contains('scrolls'),
          overflow: getComputedStyle(math).overflowX, need: math.scrollWidth, room: math.clientWidth};
}
"""


def test_an_equation_too_wide_for_a_phone_scrolls_at_the_size_of_the_text(browser):
    """book.js shrinks a wide equation no further than the text's size, then lets it scroll sideways."""
    with opened(browser, HTML / "notebooks" / "errata.html", PHONE) as (page, _):
        page.evaluate(WAIT_FOR_MATHJAX)
        wide = page.evaluate(WIDE_EQUATION)
        sizes = page.evaluate(MATH_SIZES)
    assert wide["need"] > 2 * wide["room"], wide  # still far wider than the column at that size
    assert wide["size"] == pytest.approx(MATH_FLOOR_PX, abs=0.05), wide
    assert wide["scrolls"] and wide["overflow"] == "auto", wide
    # the check of every page reports it if it were smaller
    assert small_maths([{**sizes[0], "size": MATH_FLOOR_PX - 1}]) != [] and small_maths(sizes) == []


@pytest.mark.parametrize("mode", ["light", "dark"])
def test_captions_are_in_the_colour_of_the_text(browser, mode):
    """book/_static/layout.css: a figure's caption is as dark (or light) as the paragraphs, not muted."""
    with opened(browser, HTML / "notebooks" / "free_response.html", DESKTOP, mode) as (page, _):
        colours = page.evaluate(
            """() => ({
                caption: [...document.querySelectorAll('.bd-article figcaption')].map(el => getComputedStyle(el).color),
                text: getComputedStyle(document.querySelector('.bd-article p')).color,
            })"""
        )
    assert colours["caption"], "no figure caption on the page"
    assert set(colours["caption"]) == {colours["text"]}, colours


CARDS = """
() => {
  const table = document.querySelector('.bd-article .numbered-table table.cards');
  const heads = [...table.querySelectorAll('thead th')].map(th => th.textContent.trim());
  const headsHtml = [...table.querySelectorAll('thead th')].map(th => th.innerHTML);
  const rows = [...table.querySelectorAll('tbody tr')];
  const cell = td => ({
    label: td.querySelector(':scope > .label').checkVisibility() ? td.querySelector(':scope > .label').textContent : '',
    labelHtml: td.querySelector(':scope > .label').innerHTML,
    blank: td.classList.contains('blank'),
    display: getComputedStyle(td).display,
  });
  const reasons = [...table.querySelectorAll('details.detail')].map(d => ({
    open: d.open, summary: d.querySelector('summary').getBoundingClientRect().height,
    shown: d.querySelector('small').checkVisibility(),
  }));
  return {
    heads, headsHtml, headShown: getComputedStyle(table.querySelector('thead')).display !== 'none',
    rows: rows.map(tr => ({display: getComputedStyle(tr).display, cells: [...tr.children].map(cell)})),
    reasons, width: table.getBoundingClientRect().width, viewport: document.documentElement.clientWidth,
  };
}
"""


@pytest.mark.parametrize("mode", ["light", "dark"])
def test_on_a_phone_the_claims_table_is_a_list_of_cards(browser, mode):
    """book/_static/layout.css: at 400 px each statement is a card, each value under its column's
    name, the reason folded; at 1280 px a table with its header, the reason shown."""
    with opened(browser, HTML / "notebooks" / "claims.html", PHONE, mode) as (page, _):
        phone = page.evaluate(CARDS)
    with opened(browser, HTML / "notebooks" / "claims.html", DESKTOP, mode) as (page, _):
        desktop = page.evaluate(CARDS)
    assert len(phone["rows"]) >= 10 and phone["width"] <= phone["viewport"]
    assert not phone["headShown"] and {row["display"] for row in phone["rows"]} == {"block"}
    for row in phone["rows"]:  # the first cell names the card; the others carry their column's name
        shown = [
            (c["label"], head) for c, head in zip(row["cells"][1:], phone["heads"][1:], strict=True) if not c["blank"]
        ]
        assert shown and all(label == head for label, head in shown), row
        assert all(c["display"] == "none" for c in row["cells"] if c["blank"]), row  # a "–" left out
        assert row["cells"][0]["label"] == "", row
        assert [c["labelHtml"] for c in row["cells"]] == phone["headsHtml"], row  # sub- and superscripts kept
    assert phone["reasons"] and all(not r["open"] and r["summary"] > 0 and not r["shown"] for r in phone["reasons"])
    assert desktop["headShown"] and {row["display"] for row in desktop["rows"]} == {"table-row"}
    assert {c["label"] for row in desktop["rows"] for c in row["cells"]} == {""}  # the header names the columns
    assert all(r["summary"] == 0 and r["shown"] for r in desktop["reasons"]), desktop["reasons"]


@pytest.mark.parametrize("mode", ["light", "dark"])
def test_a_table_a_cell_prints_sits_on_the_page_without_a_frame(browser, mode):
    """book/_static/layout.css: no output frame around the plausibility chapter's tables, in either theme."""
    with opened(browser, HTML / "notebooks" / "plausibility.html", DESKTOP, mode) as (page, _):
        frames = page.evaluate(
            """() => [...document.querySelectorAll('.bd-article div.output')]
                .filter(box => box.querySelector(':scope > .pst-scrollable-table-container'))
                .map(box => [getComputedStyle(box).backgroundColor, getComputedStyle(box).paddingLeft])"""
        )
    assert len(frames) >= 2, "the chapter's two tables were not found"
    assert set(map(tuple, frames)) == {("rgba(0, 0, 0, 0)", "0px")}, frames


def test_the_figure_check_measures_what_the_browser_draws_subscripts_included(browser, tmp_path):
    """figure_text reads each glyph's size as the browser draws it: a label of 10 pt in a figure of
    plots.WIDTH, drawn 352 px wide, is 10.2 px, but its subscript, at 70 %, is 7.1 px, and fails (a
    measure of the texts' own sizes, as this test made before, passed it); drawn 1000 px wide it
    passes. The digits' drawn height is DejaVu Sans's 0.73 em of that size: what a ruler reads."""
    from suspension.plots import WIDTH, BookFigure

    fig = BookFigure(figsize=(WIDTH, 3.0))
    axes = fig.subplots()
    axes.set_xlabel(r"time and $x_\mathrm{critical}$", fontsize=10)
    axes.text(0.5, 0.5, "0123", fontsize=10)
    axes.set_xticks([])
    axes.set_yticks([])
    svg = tmp_path / "0123456789abcdef0123.svg"
    svg.write_text(fig.to_svg())
    context = browser.new_context()
    try:
        texts = {t["text"]: t["glyphs"] for t in drawn_text(context, svg, 352.0)}
        scale = 352.0 / (WIDTH * 72)
        sizes = sorted({round(g["size"], 2) for g in texts[r"time and $x_\mathrm{critical}$"]})
        assert sizes == [pytest.approx(7 * scale, abs=0.02), pytest.approx(10 * scale, abs=0.02)], sizes
        digits = texts["0123"]
        assert len(digits) == 4 and all(g["size"] == pytest.approx(10 * scale, abs=0.02) for g in digits)
        assert all(g["height"] == pytest.approx(0.73 * 10 * scale, rel=0.08) for g in digits), digits
        image = {"file": str(svg), "width": 352.0}
        (small,) = figure_text(context, [image])
        assert "7.1 px, under 9 px" in small and "critical" in small, small
        assert figure_text(context, [dict(image, width=1000.0)]) == []  # the subscript 7 pt at 1000 / 345.6
    finally:
        context.close()


def test_the_alt_text_check_reports_a_missing_one_a_file_name_and_the_caption_again():
    """alt_text_faults, on images that have each fault: every one is reported."""
    image = {"file": "0123456789abcdef0123.svg", "caption": "Fig. 4 The free response at 30 kg. Below, more."}
    faults = alt_text_faults(
        [
            dict(image, alt=""),
            dict(image, alt="0123456789abcdef0123.svg"),
            dict(image, alt="The free response at 30 kg."),
            dict(image, alt="Displacement against time, one curve per mass."),
        ]
    )
    assert [f.split(": ", 1)[1][:20] for f in faults] == ["no alt text", "a file name as alt t", "the alt text is the "]


@pytest.mark.parametrize("scheme", ["light", "dark"])
def test_a_first_visit_follows_the_reader_s_system_colour_scheme(browser, scheme):
    """No theme chosen yet (nothing stored): the page takes the system's scheme, as _config.yml asks."""
    context = browser.new_context(viewport={"width": DESKTOP, "height": 900}, color_scheme=scheme)
    context.route("**/*", lambda r: r.continue_() if r.request.url.startswith("file://") else r.abort())
    try:
        page = context.new_page()
        page.goto((HTML / "book" / "introduction.html").as_uri(), wait_until="load")
        theme = page.evaluate("() => document.documentElement.dataset.theme")
    finally:
        context.close()
    assert theme == scheme
