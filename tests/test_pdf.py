"""The PDF of the whole book (``make pdf``): every figure, the key numbers, typeset maths, no code.

Needs ``make pdf`` first (``make test`` runs it) and poppler-utils (``pdftotext``, ``pdfimages``;
``.ci/run`` installs them). The PDF is compared with the HTML book of the same build: the same
figures (pixel for pixel), the same figure and equation numbers, the same bibliography; its key
numbers are computed here again from the bench files with numpy, without the ``suspension``
package. The hook for interactive content and the guards of the printer are tried on small pages
and a small book built in a temporary folder.
"""

import collections
import hashlib
import html.parser
import itertools
import os
import pathlib
import posixpath
import re
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = ROOT / "_build"
PDF = BUILD / "pdf" / "book.pdf"
PAPER = BUILD / "pdf" / "paper.pdf"
HTML = BUILD / "html"
JB = pathlib.Path(sys.executable).with_name("jupyter-book")
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import pdf_fonts  # noqa: E402  (the text face, book/_ext/pdf_fonts.py)
import pdf_print  # noqa: E402  (the printer, book/_ext/pdf_print.py)

STANDARD_GRAVITY = 9.80665  # m/s^2, by definition
PAPER_K, PAPER_C = 3065.0, 700.0  # the paper's printed spring rate (N/m) and rebound damping (N s/m)


def _tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} not found: install Debian's poppler-utils (apt-get install poppler-utils)")
    return path


def _run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def squash(text):
    """Text without spaces, hyphens and soft breaks: pdftotext joins and splits lines its own way."""
    return re.sub(r"[\s\-\u00ad\u2010\u2011]+", "", text)


@pytest.fixture(scope="module")
def pdf_text():
    if not PDF.exists():
        pytest.fail(f"no {PDF.relative_to(ROOT)}: build it first (make pdf)")
    return _run(_tool("pdftotext"), "-enc", "UTF-8", str(PDF), "-")


class _Page(html.parser.HTMLParser):
    """The article of an HTML page: its text (without code inputs), images, captions, equation numbers."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.images, self.captions, self.equations, self.h1 = [], [], [], [], []
        self.pdf_links, self._caption, self._eqno, self._h1 = [], None, None, None
        self.citations, self._citation = [], None

    VOID = frozenset(("area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "wbr"))

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        classes = (attrs.get("class") or "").split()
        if tag in self.VOID:
            # an image in a block that the PDF leaves out (the home page's thumbnails) is not counted
            if tag == "img" and self._inside("article") and not any("pdf-hide" in c for _, c in self.stack):
                self.images.append(attrs["src"])
            return
        self.stack.append((tag, classes))
        if tag == "a" and "btn-download-book-pdf-button" in classes:
            self.pdf_links.append(attrs["href"])
        if tag == "span" and "caption-number" in classes:
            self._caption = ""
        if tag == "span" and "eqno" in classes:
            self._eqno = ""
        if tag == "h1" and self._inside("article") and self._h1 is None and not self.h1:
            self._h1 = ""
        if tag == "div" and "citation" in classes:
            self._citation = ""

    def _inside(self, tag):
        return any(t == tag for t, _ in self.stack)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in self.VOID:
            self.handle_endtag(tag)

    def handle_endtag(self, tag):
        if not self._inside(tag):
            return
        while self.stack:
            top, classes = self.stack.pop()
            if top == "figcaption" and self._caption is not None:
                self.captions.append(" ".join(self._caption.split()))
                self._caption = None
            if top == "span" and "eqno" in classes and self._eqno is not None:
                self.equations.append(self._eqno.strip())
                self._eqno = None
            if top == "h1" and self._h1 is not None:
                self.h1.append(" ".join(self._h1.split()))
                self._h1 = None
            if top == "div" and "citation" in classes and self._citation is not None:
                self.citations.append(" ".join(self._citation.split()))
                self._citation = None
            if top == tag:
                break

    def handle_data(self, data):
        if any("headerlink" in classes for _, classes in self.stack):
            return  # the "#" of a permalink
        if self._caption is not None:
            self._caption += data
        if self._eqno is not None:
            self._eqno += data
        if self._h1 is not None:
            self._h1 += data
        if self._citation is not None:
            self._citation += data


def page(docname):
    parser = _Page()
    parser.feed((HTML / f"{docname}.html").read_text())
    return parser


def toc():
    """The book's pages in reading order, as (docname, depth): chapters 1, their sections 2."""
    spec = yaml.safe_load((ROOT / "_toc.yml").read_text())
    order = [(spec["root"], 0)]
    for part in spec["parts"]:
        for chapter in part["chapters"]:
            order.append((chapter["file"], 1))
            order.extend((section["file"], 2) for section in chapter.get("sections", []))
    return order


@pytest.fixture(scope="module")
def pages():
    if not (HTML / "book" / "index.html").exists():
        pytest.fail("no HTML book: build it first (make pdf)")
    return {docname: page(docname) for docname, _ in toc()}


def test_the_pdf_is_built_and_copied_into_the_html_book():
    assert PDF.exists(), "build it first: make pdf"
    assert PDF.read_bytes()[:5] == b"%PDF-"
    copy = HTML / "book.pdf"
    assert copy.exists() and copy.read_bytes() == PDF.read_bytes(), "make pdf copies the PDF into _build/html"
    assert (HTML / "paper.pdf").read_bytes() == PAPER.read_bytes(), "make pdf copies paper.pdf into _build/html"
    home = (HTML / "book" / "index.html").read_text()
    assert 'href="../paper.pdf"' in home, "the home page does not link the paper-length version"
    info = _run(_tool("pdfinfo"), str(PDF))
    assert int(re.search(r"Pages:\s+(\d+)", info).group(1)) >= 20


def test_every_html_page_links_the_pdf(pages):
    for docname, parsed in pages.items():
        assert parsed.pdf_links, f"{docname}.html has no link to the PDF in its download menu"
        for href in parsed.pdf_links:
            target = posixpath.normpath(posixpath.join(posixpath.dirname(docname), href))
            assert (HTML / target).resolve() == (HTML / "book.pdf").resolve(), f"{docname}: {href}"


def _rgb_digest(image):
    from PIL import Image

    with Image.open(image) as im:
        return hashlib.sha256(im.convert("RGB").tobytes()).hexdigest()


def test_every_figure_of_the_html_book_is_in_the_pdf_pixel_for_pixel(pages, tmp_path):
    """Raster images pixel for pixel; SVG figures are printed as vector drawings, so they are
    counted by their numbered captions (next test), and each may add at most one raster image
    (a trace that the SVG itself holds rasterized)."""
    raster, vector = [], []
    for docname, parsed in pages.items():
        for src in parsed.images:
            if src.endswith(".svg"):
                vector.append((docname, src))
            else:
                raster.append((docname, src, _rgb_digest(HTML / posixpath.dirname(docname) / src)))
    assert len(raster) + len(vector) >= 10, f"only {len(raster) + len(vector)} images in the HTML book"
    _run(_tool("pdfimages"), "-png", str(PDF), str(tmp_path / "image"))
    in_pdf = collections.Counter(_rgb_digest(p) for p in tmp_path.glob("image-*.png"))
    wanted = collections.Counter(digest for _, _, digest in raster)
    missing = [(d, s) for d, s, digest in raster if in_pdf[digest] < wanted[digest]]
    assert missing == [], f"figures of the HTML book missing from the PDF: {missing}"
    # and nothing else printed as a raster image (a shadow, a screenshot of a widget)
    assert sum(in_pdf.values()) <= len(raster) + len(vector), f"{sum(in_pdf.values())} images in the PDF"


def test_figures_and_equations_are_numbered_as_in_the_html(pages, pdf_text):
    captions = [c for parsed in pages.values() for c in parsed.captions]
    equations = [e for parsed in pages.values() for e in parsed.equations]
    assert captions and equations
    numbers = [int(re.match(r"Fig\. (\d+)", c).group(1)) for c in captions]
    assert numbers == list(range(1, len(numbers) + 1)), f"the HTML figure numbers: {numbers}"
    _printed_in_order(captions, pdf_text, 60, "figure")
    pdf_equations = re.findall(r"^\((\d+)\)$", pdf_text, flags=re.M)
    assert pdf_equations == [e.strip("()") for e in equations]


def _fit_slope(x, y):
    return np.polyfit(np.asarray(x, float), np.asarray(y, float), 1)[0]


def test_the_key_numbers_are_stated(pdf_text):
    """The abstract's numbers, computed again here from the bench files the book read."""
    spring = pd.read_csv(os.environ.get("SUSPENSION_SPRING_CSV", ROOT / "data" / "spring_test.csv"))
    damper = pd.read_csv(os.environ.get("SUSPENSION_DAMPER_CSV", ROOT / "data" / "damper_test.csv"))
    k = _fit_slope(spring["displacement_m"], spring["force_N"])
    rebound = damper[damper["stroke"] == "rebound"]
    c = _fit_slope(rebound["velocity_m_per_s"], rebound["force_N"])
    zeta = 0.25  # the paper's Figure 5
    numbers = {
        "fitted spring rate (N/m)": f"{k:.1f}",
        "fitted rebound damping (N s/m)": f"{c:.1f}",
        "zeta at 40 kg, paper's k and c": f"{PAPER_C / (2 * np.sqrt(40 * PAPER_K)):.5f}",
        "static sag at 640 kg, paper's k (mm)": f"{640 * STANDARD_GRAVITY / PAPER_K * 1e3:.0f}",
        "natural frequency at 640 kg (Hz)": f"{np.sqrt(PAPER_K / 640) / (2 * np.pi):.3f}",
        "mass for zeta = 0.25, fitted (kg)": f"{c**2 / (4 * k * zeta**2):.1f}",
    }
    words = set(re.findall(r"\d+(?:\.\d+)?", pdf_text))
    missing = {name: value for name, value in numbers.items() if value not in words}
    assert missing == {}, f"numbers not stated in the PDF: {missing}"


def test_no_raw_latex_or_dollar_signs(pdf_text):
    raw = [
        pdf_text[max(0, m.start() - 60) : m.end() + 20].replace("\n", " ")
        for m in re.finditer(r"\$|\\[A-Za-z]+|\\[()\[\]{}]|\^\{|_\{", pdf_text)
    ]
    assert raw == [], f"raw LaTeX or $ in the PDF text: {raw[:6]}"


def test_the_title_block_opens_the_pdf(pages):
    """The title, the authors of CITATION.cff, the version, the date of the build, the abstract."""
    first = _run(_tool("pdftotext"), "-enc", "UTF-8", "-f", "1", "-l", "1", str(PDF), "-")
    lines = [" ".join(line.split()) for line in first.splitlines()]
    (title,) = pages["book/index"].h1
    head = squash(" ".join(lines[:6]))
    assert squash(title) in head, f"the book's title is not at the top of page 1: {lines[:6]}"
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    names = [a.get("name") or f"{a['given-names']} {a['family-names']}" for a in cff["authors"]]
    assert ", ".join(names) in lines, f"no line with the authors {names} on page 1"
    version = re.search(r'^version = "(.+)"', (ROOT / "pyproject.toml").read_text(), re.M).group(1)
    dated = [line for line in lines if re.fullmatch(rf"Version {re.escape(version)} · \d{{4}}-\d{{2}}-\d{{2}}", line)]
    assert dated, f"no line 'Version {version} · date' on page 1"
    for pdf in (PDF, PAPER):  # the version once, in the title block (the web page's subtitle gives it too)
        page = _run(_tool("pdftotext"), "-enc", "UTF-8", "-f", "1", "-l", "1", str(pdf), "-")
        assert " ".join(page.split()).lower().count(f"version {version}") == 1, pdf.name
    assert "Abstract" in lines
    # and no running head above the title
    assert lines.index("Abstract") > 0 and not any("Paper-length" in line for line in lines)


def _pages(pdf):
    """The text of each page of ``pdf``, one string a page."""
    return _run(_tool("pdftotext"), "-enc", "UTF-8", str(pdf), "-").split("\f")[:-1]


def _lines(text):
    return [" ".join(line.split()) for line in text.splitlines() if line.strip()]


def _chapter_headings(pages):
    """The chapters' headings as printed: "N Title" (the bibliography without a number), in order."""
    headings, number = [], 0
    for docname, depth in toc()[1:]:
        if depth != 1:
            continue
        (title,) = pages[docname].h1
        if docname == "book/references":
            headings.append(title)
        else:
            number += 1
            headings.append(f"{number} {title}")
    return headings


def test_the_contents_list_every_chapter_with_the_page_it_starts_on(pages):
    texts = _pages(PDF)
    contents = next(i for i, text in enumerate(texts) if "Contents" in _lines(text))
    assert contents <= 2, f"the contents are on page {contents + 1}, not after the title block"
    layout = _run(
        _tool("pdftotext"), "-layout", "-enc", "UTF-8", "-f", str(contents + 1), "-l", str(contents + 1), str(PDF), "-"
    )
    listed = "\n".join(_lines(layout))
    spec = yaml.safe_load((ROOT / "_toc.yml").read_text())
    for part in spec["parts"]:
        if len(part["chapters"]) > 1:
            assert part["caption"] in listed, f"the part {part['caption']!r} is not in the contents"
    for heading in _chapter_headings(pages):
        # the page on which the chapter's heading is printed, after the contents
        start = next((i for i in range(contents + 1, len(texts)) if heading in _lines(texts[i])), None)
        assert start is not None, f"no heading {heading!r} in the PDF"
        entry = re.search(rf"^{re.escape(heading)} (\d+)$", listed, flags=re.M)
        assert entry, f"{heading!r} is not in the contents with a page number: {listed[:300]}"
        assert int(entry.group(1)) == start + 1, (
            f"{heading!r}: the contents say p. {entry.group(1)}, it is on p. {start + 1}"
        )


def test_every_page_has_a_running_head_and_its_number(pages):
    """Every page but the first prints its number and the book's title; from the first chapter on,
    the number and title of its chapter, in the order of the contents."""
    texts = _pages(PDF)
    headings = _chapter_headings(pages)
    (title,) = pages["book/index"].h1
    contents = next(i for i, text in enumerate(texts) if "Contents" in _lines(text))
    chapters = []
    for number, text in enumerate(texts[1:], 2):
        lines = _lines(text)
        assert str(number) in lines, f"page {number} does not print its number"
        assert title in lines, f"page {number} has no running head with the book's title"
        if number > contents + 1:
            heads = [i for i, heading in enumerate(headings) if heading in lines]
            assert heads, f"page {number} has no running head with its chapter"
            chapters.append(heads[-1])
    assert chapters == sorted(chapters) and set(chapters) == set(range(len(headings))), chapters


def test_the_text_face_is_latin_modern_the_face_of_the_maths():
    """pdffonts: the text in Latin Modern (LMRoman10, TrueType, embedded), no sans-serif face; the
    unnamed Type 3 fonts are MathJax's TeX fonts (Computer Modern) of the formulas."""
    for pdf in (PDF, PAPER):
        listing = _run(_tool("pdffonts"), str(pdf)).splitlines()[2:]
        names = {line.split()[0].split("+")[-1] for line in listing if not line.startswith("[none]")}
        assert {"LMRoman10-Regular", "LMRoman10-Bold", "LMRoman10-Italic"} <= names, f"{pdf.name}: {names}"
        # the fallbacks for what Latin Modern lacks: Greek letters in the text (Liberation Serif),
        # the verdict marks ✓ ○ ✗ (DejaVu Sans); no other face, no icon font
        others = {name for name in names if not name.startswith(("LMRoman10-", "LMMono10-"))}
        assert others <= {"LiberationSerif", "LiberationSerif-Bold", "LiberationSerif-Italic", "DejaVuSans"}, (
            f"{pdf.name}: text in other faces than Latin Modern: {others}"
        )
        for line in listing:
            if "LMRoman10" in line:
                assert "TrueType" in line and " yes yes yes " in f" {' '.join(line.split()[-5:-2])} ", line


def test_a_line_holds_about_70_characters():
    """The measure of the body text: the long lines of the chapters (not the last line of a
    paragraph, a table cell or a caption) hold 60 to 80 characters."""
    texts = _pages(PDF)
    lengths = sorted(len(line) for text in texts[3:-3] for line in _lines(text) if len(line) >= 40)
    assert len(lengths) > 500
    typical = lengths[int(0.8 * len(lengths))]
    assert 60 <= typical <= 80, f"the long lines hold {typical} characters"


WEB_ONLY = (
    "code is hidden here",
    "Show code cell",
    "Hide code cell",
    "download menu",
    "move the sliders",
    "Copy to clipboard",
    "Show all code",
    "Each slider sets",
    "the buttons set",
)


def test_no_web_only_content(pdf_text):
    text = " ".join(pdf_text.split())
    paper = " ".join(_run(_tool("pdftotext"), "-enc", "UTF-8", str(PAPER), "-").split())
    for phrase in WEB_ONLY:
        assert phrase.lower() not in text.lower(), f"web-only text in the PDF: {phrase!r}"
        assert phrase.lower() not in paper.lower(), f"web-only text in paper.pdf: {phrase!r}"


def _headings_of_the_page():
    """Every heading of the single page as printed in the book (number and title) and in the paper."""
    page = (BUILD / "singlehtml" / "book.html").read_text()
    book, paper = set(), set()
    for match in re.finditer(r"<(h[2-5])[^>]*>(.*?)</\1>", page, flags=re.S):
        inner = re.sub(r'<a class="headerlink".*?</a>', "", match.group(2), flags=re.S)
        as_book = re.sub(r'<span class="pdf-number pdf-paper-number">.*?</span>', "", inner)
        as_paper = re.sub(r'<span class="pdf-number pdf-book-number">.*?</span>', "", inner)
        for text, into in ((as_book, book), (as_paper, paper)):
            text = " ".join(html.unescape(re.sub(r"<[^>]+>", "", text)).split())
            if text:
                into.add(text)
    return book, paper


def _blocks(pdf):
    """Per page: its height and its text blocks, as (yMin, yMax, text) (pdftotext -bbox-layout)."""
    out = _run(_tool("pdftotext"), "-bbox-layout", str(pdf), "-")
    pages = []
    for page in re.finditer(r'<page width="([\d.]+)" height="([\d.]+)">(.*?)</page>', out, flags=re.S):
        blocks = []
        for block in re.finditer(
            r'<block xMin="[\d.]+" yMin="([\d.]+)" xMax="[\d.]+" yMax="([\d.]+)">(.*?)</block>',
            page.group(3),
            flags=re.S,
        ):
            words = [html.unescape(w) for w in re.findall(r"<word [^>]*>(.*?)</word>", block.group(3))]
            blocks.append((float(block.group(1)), float(block.group(2)), " ".join(words)))
        pages.append((float(page.group(2)), blocks))
    return pages


MM = 72 / 25.4  # PDF points per millimetre
TOP, BOTTOM = 24 * MM, 22 * MM  # the page margins of pdf_book.css, where the running heads are


@pytest.mark.parametrize("which", ["book", "paper"])
def test_no_heading_is_stranded_at_the_foot_of_a_page(which):
    book, paper = _headings_of_the_page()
    headings = book if which == "book" else paper
    assert len(headings) > 20
    stranded = []
    for number, (height, blocks) in enumerate(_blocks(PDF if which == "book" else PAPER), 1):
        body = [b for b in blocks if TOP <= b[0] and b[1] <= height - BOTTOM]
        # a heading (or its first lines: a heading split over two pages), or a table's caption without its
        # rows, as the last text of the page
        last = max(body)[2] if body else ""
        split = len(last) >= 10 and any(h.startswith(last) and h != last for h in headings)
        if body and (last in headings or split or re.match(r"Table \d+ ", last)):
            stranded.append((number, last[:60]))
    assert stranded == [], f"{which}: headings or table captions as the last text of a page: {stranded}"


#: A unit, as the book prints it after a number (a whole word).
UNIT = re.compile(r"(?:N s/m|kN/m|N/m|kg|mm/s|mm|m/s²|m/s|km/h|Hz|rad/s|1/s|kN|MN|N|m|s|h|%)(?![\w/²])")


def _lines_of(pdf):
    """Per page, its lines as (yMin, yMax, words) in reading order (pdftotext -bbox-layout)."""
    out = _run(_tool("pdftotext"), "-bbox-layout", str(pdf), "-")
    line = r'<line xMin="[\d.]+" yMin="([\d.]+)" xMax="[\d.]+" yMax="([\d.]+)">(.*?)</line>'
    return [
        [
            (float(y0), float(y1), [html.unescape(w) for w in re.findall(r"<word [^>]*>(.*?)</word>", words)])
            for y0, y1, words in re.findall(line, page, flags=re.S)
        ]
        for page in re.findall(r"<page .*?</page>", out, flags=re.S)
    ]


def number_unit_breaks(pages):
    """Where a line ends in a number and the line below it starts with a unit ("c = 700" | "N s/m"):
    ``(page, end of the line, start of the next)``. A line of a formula's sub- or superscript (set
    smaller) and a line that pdftotext splits beside another on the same height are not lines of
    the text."""
    found = []
    for number, lines in enumerate(pages, 1):
        for (top, bottom, words), (below_top, below_bottom, below) in itertools.pairwise(lines):
            if not (words and below and re.search(r"\d$", words[-1]) and UNIT.match(" ".join(below))):
                continue
            lower = below_top > (top + bottom) / 2  # below it, not beside it
            if lower and bottom - top >= 0.8 * (below_bottom - below_top):
                found.append((number, " ".join(words)[-40:], " ".join(below)[:20]))
    return found


@pytest.mark.parametrize("which", ["book", "paper"])
def test_no_line_ends_between_a_number_and_its_unit(which):
    """A formula and the unit typed after it ("$c = 700$ N s/m") are held together (book_build's
    span .number-unit), as a pasted number and its unit are: no line of the PDF ends in the number
    with the unit opening the next line (paper.pdf had three)."""
    pages = _lines_of(PDF if which == "book" else PAPER)
    assert sum(len(lines) for lines in pages) > 500
    assert number_unit_breaks(pages) == [], f"{which}.pdf: lines broken between a number and its unit"


def test_the_number_unit_check_finds_a_break_and_passes_a_superscript():
    text = (200.0, 212.0, ["damping", "coefficient", "c", "=", "700"])
    assert number_unit_breaks([[text, (214.0, 226.0, ["N", "s/m", "from", "two"])]]) == [
        (1, "damping coefficient c = 700", "N s/m from two")
    ]
    assert number_unit_breaks([[text, (200.0, 212.0, ["N", "s/m"])]]) == []  # beside it: the same line
    assert number_unit_breaks([[(210.0, 215.0, ["2"]), (216.0, 228.0, ["m", "from"])]]) == []  # a superscript
    assert number_unit_breaks([[text, (214.0, 226.0, ["Newton", "said"])]]) == []  # not a unit


# the text blocks of pdf_book.css: A4 less two margins of 40 mm (book.pdf) and of 47 mm (paper.pdf)
TEXT_WIDTH = {"book.pdf": (210 - 2 * 40) * MM, "paper.pdf": (210 - 2 * 47) * MM}


def _figure_widths(pdf, tmp_path):
    """The printed width of each figure of ``pdf``, as a fraction of the text width, by its number
    ("Fig. 4"): the ink between the caption ("Fig. N ...", a text block) and the text above it
    (the figures' own lettering is drawn, not text), on the page rendered at 72 dpi."""
    from PIL import Image

    _run(_tool("pdftoppm"), "-r", "72", "-gray", "-png", str(pdf), str(tmp_path / "w"))
    images = sorted(tmp_path.glob("w-*.png"))
    widths = {}
    for (height, blocks), png in zip(_blocks(pdf), images, strict=True):
        with Image.open(png) as im:
            grey = np.asarray(im.convert("L"))
        scale = grey.shape[0] / height  # pixels per point
        for top, _, words in blocks:
            number = re.match(r"(Fig\. \d+) ", words)
            if not number:
                continue
            above = [b[1] for b in blocks if TOP <= b[0] and b[1] <= top - 1]
            start = int(max(above, default=TOP) * scale) + 1
            band = grey[start : int(top * scale) - 1]
            columns = np.flatnonzero((band < 200).any(axis=0))
            if columns.size:
                widths[number.group(1)] = (columns.max() - columns.min() + 1) / scale / TEXT_WIDTH[pdf.name]
    return widths


@pytest.mark.parametrize("which", ["book", "paper"])
def test_every_figure_is_printed_at_the_width_of_the_text(which, tmp_path):
    """Each figure spans at least 85 % of the text width (its lettering then prints at about the
    size it was drawn at), unless the book gives it a width of its own (the model's drawing)."""
    page = (BUILD / "singlehtml" / "book.html").read_text()
    small = {re.search(r'id="([^"]+)"', tag).group(1) for tag in re.findall(r"<figure [^>]*style=\"width:[^>]*>", page)}
    assert small == {"fig-schematic"}, small
    widths = _figure_widths(PDF if which == "book" else PAPER, tmp_path)
    assert len(widths) >= (10 if which == "book" else 5), widths
    # the model's drawing is Fig. 1 of both PDFs (the first figure of the introduction)
    narrow = {n: f"{w:.0%}" for n, w in widths.items() if w < 0.85 and n != "Fig. 1"}
    assert narrow == {}, f"{which}.pdf: figures narrower than the text: {narrow}"


def _ink_bottom(png):
    """How far down the page the last non-white row of the text block is, as a fraction of the page."""
    from PIL import Image

    with Image.open(png) as im:
        grey = np.asarray(im.convert("L"))
    rows = np.flatnonzero((grey < 200).any(axis=1))
    height = grey.shape[0]
    top, bottom = int(height * TOP / (297 * MM)), int(height * (1 - BOTTOM / (297 * MM)))
    inside = rows[(rows >= top) & (rows < bottom)]
    return (inside.max() - top) / (bottom - top) if inside.size else 0.0


def _chapter_start_pages(texts, headings):
    """The page (from 0) on which each chapter starts: the first, after the contents and after the
    chapter before, that prints its heading as a line (the running heads repeat it on its other
    pages, so a page that merely holds the heading is not one that a chapter opens)."""
    at = next(i for i, text in enumerate(texts) if "Contents" in _lines(text)) + 1
    starts = []
    for heading in headings:
        at = next((i for i in range(at, len(texts)) if heading in _lines(texts[i])), None)
        assert at is not None, f"no chapter {heading!r} in the PDF after the one before it"
        starts.append(at)
    return starts


#: The least of the text block a page holds (but the last one), and the last page of a chapter,
#: before the next chapter, which opens a page: about eight lines (book/_ext/pdf_print.py: BLANK,
#: FLOOR; the printer sets a chapter tighter if that ends it a page earlier and its last page is
#: less than a third full).
FULL, CHAPTER_END = 0.7, 1 / 6


@pytest.mark.parametrize("which", ["book", "paper"])
def test_no_page_is_more_than_30_percent_blank_nor_a_chapter_s_last_more_than_two_thirds(which, pages, tmp_path):
    """Every page but the last is filled to at least FULL of its text block; the last page of a
    chapter of book.pdf (the next chapter opens a page), to at least CHAPTER_END (the contents' may
    end early): no chapter ends
    with a few lines on a page of their own (book.pdf's p. 20 held two lines, p. 9 a sixth of a page).
    The pages before a chapter were found by the chapter's heading on the next page, which the
    running heads repeat on every page: every page passed."""
    pdf = PDF if which == "book" else PAPER
    texts = _pages(pdf)
    # the pages the chapters open but the first, before which the contents may end early
    starts = _chapter_start_pages(texts, _chapter_headings(pages)) if which == "book" else [None]
    opening = set(starts[1:])
    assert which == "paper" or len(opening) > 15
    _run(_tool("pdftoppm"), "-r", "30", "-gray", "-png", str(pdf), str(tmp_path / "p"))
    images = sorted(tmp_path.glob("p-*.png"))
    assert len(images) == len(texts)
    blank, short = [], []
    for i, png in enumerate(images[:-1]):  # the last page may end where the text ends
        if i + 1 == starts[0]:
            continue
        filled = _ink_bottom(png)
        if i + 1 in opening and filled < CHAPTER_END:
            short.append((i + 1, f"{filled:.0%} full"))
        elif i + 1 not in opening and filled < FULL:
            blank.append((i + 1, f"{1 - filled:.0%} blank"))
    assert blank == [], f"{which}: pages more than {1 - FULL:.0%} blank: {blank}"
    assert short == [], f"{which}: chapters whose last page is less than {CHAPTER_END:.0%} full: {short}"


PAPER_HAS = (
    "Abstract",
    "Introduction and the model",
    "Method",
    "The spring load test (Figure 2)",
    "The absorber test (Figure 3)",
    "The free response (Figures 4 and 5)",
    "Conclusion",
    "Claims table",
    "Errata",
    "References",
)
PAPER_LACKS = ("Symbolic derivation", "Ride comfort on a random road", "The quarter car", "Contents", "Key numbers")


def test_the_paper_length_version(pages):
    info = _run(_tool("pdfinfo"), str(PAPER))
    count = int(re.search(r"Pages:\s+(\d+)", info).group(1))
    assert 4 <= count <= 12, f"paper.pdf has {count} pages"
    texts = _pages(PAPER)
    lines = [line for text in texts for line in _lines(text)]
    numbered = [re.sub(r"^\d+ ", "", line) for line in lines if re.match(r"^\d+ \S", line)]
    for heading in PAPER_HAS:
        assert heading in lines or heading in numbered, f"paper.pdf has no heading {heading!r}"
    for heading in PAPER_LACKS:
        assert heading not in numbered and heading not in lines, (
            f"paper.pdf has {heading!r}, a chapter of the book only"
        )
    # the paper's chapters are numbered from 1, in order
    chapters = [line for line in lines if re.fullmatch(r"\d+ (" + "|".join(map(re.escape, PAPER_HAS)) + ")", line)]
    assert [int(c.split()[0]) for c in chapters] == list(range(1, len(chapters) + 1)), chapters
    text = squash(" ".join(lines))
    # Figures 2 to 5, with the captions of the HTML book
    captions = {c.split(" ", 2)[1]: c for parsed in pages.values() for c in parsed.captions}
    for number in "2345":
        words = captions[number].split("\\(")[0][:60]
        assert squash(words) in text, f"paper.pdf lacks Figure {number}: {words!r}"
    assert squash("book.pdf") in text, "paper.pdf does not point to the book"
    # the errata in brief: every erratum's heading, and no more than a few lines each
    errata = re.findall(r'"## (\d+)\. ', (ROOT / "notebooks" / "errata.ipynb").read_text())
    assert len(errata) >= 10
    for n in errata:
        assert re.search(rf"(^|\n){n}\. ", "\n".join(lines)), f"paper.pdf lacks erratum {n}"


def test_the_pdfs_link_within_themselves_not_to_files_of_the_building_machine():
    """A link to a part of the page is a link within the PDF; none names a file:// of the build."""
    for pdf in (PDF, PAPER):
        data = pdf.read_bytes()
        assert b"file://" not in data, f"{pdf.name} links files of the machine that built it"
        assert data.count(b"/Dest") >= 20, f"{pdf.name} has no links within itself"  # figures, equations, citations
    paper = " ".join(_run(_tool("pdftotext"), "-enc", "UTF-8", str(PAPER), "-").split())
    # a chapter that only the book prints is named as such, not linked to an unrelated page
    for title in ("Static sag and decay measures", "Forced response: the resonance"):
        assert f"the book\u2019s chapter \u201c{title}\u201d" in paper, title
    assert "comfortable?" in paper and "comfortable?." not in paper  # no full stop after a question


def test_the_dropdowns_of_the_web_book_are_printed(pdf_text):
    """What a web page folds in a dropdown is printed, under its title, in book.pdf (not in paper.pdf)."""
    titles = []
    for page in sorted(HTML.rglob("*.html")):
        for classes, body in re.findall(
            r'<details class="([^"]*sd-dropdown[^"]*)"[^>]*>(.*?)</summary>', page.read_text(), re.S
        ):
            if "pdf-hide" not in classes.split():
                titles.append(html.unescape(re.sub(r"<[^>]+>", "", body)).strip())
    assert len(titles) >= 8, titles
    book = squash(pdf_text)
    assert [t for t in titles if squash(t) not in book] == [], "dropdowns missing from book.pdf"
    paper = squash(_run(_tool("pdftotext"), "-enc", "UTF-8", str(PAPER), "-"))
    assert [t for t in titles if squash(t) in paper] == [], "dropdowns printed in paper.pdf"


def test_the_paper_numbers_its_own_tables_and_figures_and_prints_what_it_cites():
    """paper.pdf: tables and figures numbered 1, 2, ... as printed, each reference to one it prints,
    a bibliography of what it cites, and no erratum that leads into a result it leaves out."""
    lines = [line for text in _pages(PAPER) for line in _lines(text)]
    body = "\n".join(lines)
    for kind in ("Table", "Fig."):
        captions = [int(n) for n in re.findall(rf"^{re.escape(kind)} (\d+) ", body, flags=re.M)]
        assert captions == list(range(1, len(captions) + 1)), f"paper.pdf numbers its {kind} captions {captions}"
        referred = {int(n) for n in re.findall(rf"{re.escape(kind)} (\d+)", body)}
        assert referred <= set(captions), f"paper.pdf refers to {kind} {sorted(referred - set(captions))}"
    assert len(re.findall(r"^Fig\. \d+ ", body, flags=re.M)) >= 5  # the model and Figures 2 to 5
    # the bibliography: each entry printed is cited in the text before it, and the book has more
    text, _, bibliography = " ".join(lines).rpartition("References")
    labels = re.findall(r"\[([^\[\]]+?) (\d{4}|n\.d\.)\]", bibliography)
    assert labels, "paper.pdf prints no reference"
    uncited = [
        f"{name} {year}" for name, year in labels if f"{name}, {year}" not in text and f"{name} ({year})" not in text
    ]
    assert uncited == [], f"paper.pdf lists references it does not cite: {uncited}"
    # and each reference the text cites, "(Inman, 2014; Rao, 2017)", is listed (ids of citations repeat
    # across the pages of the single-page build: Rao's link once resolved to another page's citation)
    listed = {(name.split()[0], year) for name, year in labels}
    cited = set(re.findall(r"(?:\(|; )([A-Z][A-Za-z-]+)(?: et al\.| and [A-Z][A-Za-z-]+)?, (\d{4}|n\.d\.)", text))
    assert cited and cited <= listed, f"paper.pdf cites references it does not list: {sorted(cited - listed)}"
    book = re.findall(r"\[([^\[\]]+?) (\d{4}|n\.d\.)\]", " ".join(_pages(PDF)).rpartition("References")[2])
    assert len(book) > len(labels), "the book cites no more than the paper: the check above cannot fail"
    # an erratum whose text ends with "...:" is followed by what it introduces, not the next erratum
    errata = body[re.search(r"^\d+ Errata$", body, flags=re.M).end() :]
    dangling = re.findall(r":\n(\d+\. [^\n]{0,40})", errata)
    assert dangling == [], f"errata that lead into a result paper.pdf does not print: {dangling}"


def _table_captions(docname):
    """The numbered table captions of an HTML page ("Table 3 ..."), in order."""
    page = (HTML / f"{docname}.html").read_text()
    # a Markdown table's <caption>, and a glued table's caption paragraph (book/_ext/tables.py)
    captions = re.findall(r'<caption>(.*?)</caption>|<p class="caption">(.*?)</p>', page, flags=re.S)
    captions = [a or b for a, b in captions]
    texts = [" ".join(html.unescape(re.sub(r"<[^>]+>|#", "", c)).split()) for c in captions]
    return [t for t in texts if re.match(r"Table \d+", t)]


def test_the_tables_are_numbered_and_captioned_as_in_the_html(pages, pdf_text):
    """book.pdf prints every numbered table of the HTML book, in its order, under its number and
    caption, the home page's summary of the claims (Table 1) included; and no other: the captions
    it prints are those. Its references to a table are to one it prints."""
    captions = [c for docname in pages for c in _table_captions(docname)]
    assert len(captions) >= 20, captions
    numbers = [int(re.match(r"Table (\d+)", c).group(1)) for c in captions]
    assert numbers == list(range(1, len(numbers) + 1)), f"the HTML table numbers: {numbers}"
    _printed_in_order(captions, pdf_text, 50, "table")
    # every caption book.pdf prints ("Table N" opening a line, then its words) is the HTML's Table N
    # (up to the first formula, which the HTML holds as TeX)
    html_captions = {n: squash(c.split("\\(")[0])[:40] for n, c in zip(numbers, captions, strict=True)}
    lines = _lines(pdf_text)
    printed = {}
    for i, line in enumerate(lines):
        found = re.match(r"Table (\d+) (?=\S)", line)
        if found and squash(" ".join(lines[i : i + 3])).startswith(html_captions.get(int(found.group(1)), "-")):
            printed.setdefault(int(found.group(1)), line)
    assert sorted(printed) == numbers, f"book.pdf prints the captions of Tables {sorted(printed)}, the HTML {numbers}"
    referred = {int(n) for n in re.findall(r"Table (\d+)", " ".join(pdf_text.split()))}
    assert referred <= set(numbers), f"book.pdf refers to Table {sorted(referred - set(numbers))}"


def _positions(text, needle):
    """Where ``needle`` (squashed) starts in ``text`` (squashed), not followed by a digit."""
    return [m.start() for m in re.finditer(re.escape(squash(needle)) + r"(?!\d)", text)]


def test_each_figure_is_printed_in_the_chapter_that_first_refers_to_it(pages):
    """A chapter that refers to a figure before any other does prints it (the introduction's
    model, drawn by the derivation, is its Fig. 1); a reference from the front matter, which
    points ahead to the chapters, does not count."""
    texts = _pages(PDF)
    contents = next(i for i, text in enumerate(texts) if "Contents" in _lines(text))
    text = squash(" ".join(texts[contents + 1 :]))
    # where each chapter starts: its heading's first line (the running heads repeat it later)
    starts = [text.find(squash(heading)) for heading in _chapter_headings(pages)]
    assert all(s >= 0 for s in starts) and starts == sorted(starts), starts

    def chapter(position):
        return sum(1 for s in starts if s <= position) - 1

    captions = [c for parsed in pages.values() for c in parsed.captions]
    at = 0
    for caption in captions:
        number = caption.split(" ", 2)[1]
        at = text.find(squash(caption.split("\\(")[0][:60]), at)
        assert at >= 0, f"no caption {caption[:60]!r} in book.pdf"
        references = [p for p in _positions(text, f"Fig. {number}") if p != at and chapter(p) >= 0]
        if references:
            assert chapter(min(references)) >= chapter(at), (
                f"Fig. {number} is printed in chapter {chapter(at) + 1} but first referred to in chapter "
                f"{chapter(min(references)) + 1}"
            )


def test_a_caption_names_only_what_its_table_prints():
    """The claims table's caption lists what its rows give; paper.pdf leaves out the places, the
    reasons, the differences and the tolerances, and its caption does not promise them."""
    evidence = {  # what the caption may promise -> what a row that gives it prints
        "where it is made": "Sec. 3",
        "the reason": "no bench data published",
        "the difference": "difference",
        "the tolerance": "tolerance",
    }
    promised_in_the_book = None
    for pdf in (PDF, PAPER):
        text = " ".join(_run(_tool("pdftotext"), "-enc", "UTF-8", str(pdf), "-").split())
        caption = re.search(r"Table \d+ (Every numeric statement of the paper[,:].*?\.) ", text)
        assert caption, f"{pdf.name}: no caption of the claims table"
        table = text[caption.end() : text.index("The verdicts, with the number", caption.end())]
        promised = [p for p in evidence if squash(p) in squash(caption.group(1))]
        missing = [p for p in promised if squash(evidence[p]) not in squash(table)]
        assert missing == [], f"{pdf.name}: the caption {caption.group(1)!r} promises {missing}, which the table lacks"
        if pdf == PDF:
            promised_in_the_book = promised
    assert promised_in_the_book == list(evidence), "book.pdf's caption no longer names what its table gives"


def test_the_introduction_s_notes_are_printed_where_it_promises_them():
    """The introduction says that a note marks each wrong equation: where it says so (the web
    pages, book.pdf), the notes are printed after it; paper.pdf, which leaves them out, points
    to its errata instead."""
    source = (ROOT / "book" / "introduction.md").read_text()
    notes = re.findall(r"^```\{admonition\} (.+)\n:class: warning$", source, flags=re.M)
    assert len(notes) >= 3, notes
    promise = squash("; a note marks each wrong one")
    for pdf in (PDF, PAPER):
        text = squash(_run(_tool("pdftotext"), "-enc", "UTF-8", str(pdf), "-").replace("\u2019", "'"))
        at = text.find(squash("The equations keep the paper's numbers"))
        assert at >= 0, f"{pdf.name} does not print the introduction's sentence on its equations"
        section = text[at : at + 6000]
        printed = [note for note in notes if squash(note) in section]
        if section.startswith(promise, len(squash("The equations keep the paper's numbers"))):
            assert printed == notes, f"{pdf.name} promises a note on each wrong equation and prints {printed}"
        else:
            assert printed == [], f"{pdf.name} prints notes {printed} that its sentence does not announce"
            assert squash("checked with the errata (Section") in section[:400], f"{pdf.name}: {section[:200]!r}"


# A sentence that points at a code cell: the PDF prints no code, and the HTML hides it by default.
POINTS_AT_A_CELL = re.compile(
    r"\b(?:last|next|previous|preceding|following|first|above|below|hidden)\s+(?:code\s+)?cells?\b"
    r"|\bcells?\s+(?:above|below)\b|\bcode\s+(?:below|above)\b",
    flags=re.I,
)


def test_no_sentence_points_at_a_code_cell():
    import nbformat

    assert POINTS_AT_A_CELL.search("The last cell checks the package")  # the pattern finds what it is for
    found = []
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "markdown":
                found += [f"{path.name}: {m.group(0)!r}" for m in POINTS_AT_A_CELL.finditer(cell.source)]
    for path in sorted((ROOT / "book").glob("*.md")):
        found += [f"{path.name}: {m.group(0)!r}" for m in POINTS_AT_A_CELL.finditer(path.read_text())]
    assert found == [], f"sentences that point at a code cell the reader does not see: {found}"


def _printed_in_order(captions, pdf_text, length, what):
    """Each caption's number and first words (up to its first formula, which the HTML holds as
    TeX, and at most ``length`` characters) are in the PDF, in the order of the HTML book."""
    text, position = squash(pdf_text), 0
    for caption in captions:
        words = caption.split("\\(")[0][:length]
        found = text.find(squash(words), position)
        assert found >= 0, f"not in the PDF after the previous {what}: {words!r}"
        position = found


def test_the_paper_states_the_key_numbers():
    test_the_key_numbers_are_stated(_run(_tool("pdftotext"), "-enc", "UTF-8", str(PAPER), "-"))


def test_chapters_and_sections_are_numbered_in_the_order_of_the_toc(pages, pdf_text):
    lines = [" ".join(line.split()) for line in pdf_text.splitlines()]
    chapter = 0
    for docname, depth in toc()[1:]:
        (title,) = pages[docname].h1
        if docname == "book/references":
            assert title in lines, "the bibliography has no heading"
            continue
        if depth == 1:
            chapter += 1
            assert f"{chapter} {title}" in lines, f"no heading {chapter} {title!r} in the PDF"
        else:  # a section of the chapter, after the sections of the chapter's own page
            heading = re.compile(rf"{chapter}\.\d+ {re.escape(title)}")
            assert any(heading.fullmatch(line) for line in lines), f"no heading {chapter}.n {title!r} in the PDF"


def test_the_bibliography_is_that_of_the_html_book(pages, pdf_text):
    entries = pages["book/references"].citations
    assert len(entries) >= 5
    references = squash(pdf_text[pdf_text.rindex("References") :])
    for entry in entries:
        entry = re.sub(r"^\[\d+\]\s*", "", entry)
        assert squash(entry[:80]) in references, f"not in the PDF's bibliography: {entry[:80]!r}"
    bib = (ROOT / "book" / "references.bib").read_text()
    title = re.search(r"@article\{rusianto2023,.*?title\s*=\s*\{(.+?)\},", bib, flags=re.S).group(1)
    assert squash(title.replace("{", "").replace("}", "")).lower() in references.lower()


def test_the_code_of_the_notebooks_is_hidden(pdf_text):
    import nbformat

    text = squash(pdf_text)
    shown = []
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type != "code":
                continue
            for line in cell.source.splitlines():
                line = line.strip()
                if len(line) >= 30 and not line.startswith("#") and squash(line) in text:
                    shown.append(f"{path.name}: {line}")
    assert shown == [], f"code inputs printed in the PDF: {shown[:5]}"


def _make_recipe(target):
    """The commands of a Makefile target, with the Makefile's variables for this folder."""
    makefile = (ROOT / "Makefile").read_text()
    recipe = re.search(rf"^{target}:.*\n((?:\t.*\n)+)", makefile, flags=re.M)
    assert recipe, f"the Makefile has no {target} target"
    return [line.strip().lstrip("@") for line in recipe.group(1).splitlines()]


def test_the_single_page_build_executes_no_notebook(tmp_path):
    """The PDF reuses make book's executed notebooks: a second single-page build reads no page.

    The build runs on a copy of ``_build``, so that it writes nothing another test reads.
    """
    if not (BUILD / ".doctrees" / "environment.pickle").exists():
        pytest.fail("no build environment: build the book first (make pdf)")
    shutil.copytree(BUILD, tmp_path / "_build", symlinks=True, ignore=shutil.ignore_patterns("screenshots", "pdf"))
    (command,) = [line for line in _make_recipe("pdf") if "$(JUPYTER_BOOK) build" in line]
    assert "--builder singlehtml" in command
    flags = re.search(r"^BOOK_FLAGS := (.+)$", (ROOT / "Makefile").read_text(), re.M).group(1)
    command = command.replace("$(BOOK_FLAGS)", flags).split("&&")[0]
    launcher = f"{sys.executable} {ROOT / 'book/_ext/jupyter_book_cli.py'}"
    args = command.replace("$(JUPYTER_BOOK)", launcher).replace("$(OUT)", str(tmp_path)).split()
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert "0 added, 0 changed, 0 removed" in done.stdout
    assert "Executing notebook" not in done.stdout + done.stderr


# The printer's guards and the hook for interactive content, on small pages.

CSS = ROOT / "book" / "_ext" / "pdf_static" / "pdf_book.css"


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        instance = pdf_print.launch(p)
        yield instance
        instance.close()


def _print(browser, tmp_path, body, name="page"):
    page = tmp_path / f"{name}.html"
    # the style sheet with its fonts, as the single-page build lays them out
    shutil.copy(CSS, tmp_path / CSS.name)
    pdf_fonts.install(tmp_path / "pdf_fonts")
    page.write_text(
        f'<!DOCTYPE html><html><head><meta charset="utf-8"><title>t</title>'
        f'<link rel="stylesheet" href="{CSS.name}"></head><body>{body}</body></html>'
    )
    out = tmp_path / f"{name}.pdf"
    pdf_print.print_pdf(page, out, browser)
    return _run(_tool("pdftotext"), str(out), "-")


@pytest.mark.browser
def test_the_printer_refuses_interactive_content_and_prints_it_hidden(browser, tmp_path):
    slider = '<p>Before the explorer.</p><input type="range" id="mass">'
    with pytest.raises(pdf_print.PrintError, match=r"interactive content.*input#mass.*pdf-hide"):
        _print(browser, tmp_path, slider)
    with pytest.raises(pdf_print.PrintError, match=r"iframe"):
        _print(browser, tmp_path, '<iframe src="about:blank"></iframe>')
    bokeh = '<div data-root-id="p1001" style="display: contents;"><div>a plot</div></div>'  # as Bokeh 3 embeds
    with pytest.raises(pdf_print.PrintError, match=r"div\[data-root-id\]"):
        _print(browser, tmp_path, bokeh)
    assert "a plot" not in _print(browser, tmp_path, f'<div class="pdf-hide">{bokeh}</div>')
    text = _print(browser, tmp_path, f'<div class="pdf-hide">{slider}</div><p>A static figure instead.</p>')
    assert "A static figure instead." in text and "Before the explorer" not in text
    text = _print(browser, tmp_path, f'<div class="cell tag_pdf-hide">{slider}</div><p>After.</p>')
    assert "After." in text and "Before the explorer" not in text


@pytest.mark.browser
def test_the_printer_refuses_a_missing_image_and_untypeset_maths(browser, tmp_path):
    with pytest.raises(pdf_print.PrintError, match="images that did not load"):
        _print(browser, tmp_path, '<img src="no-such-figure.png">')
    with pytest.raises(pdf_print.PrintError, match="raw TeX"):
        _print(browser, tmp_path, '<span class="math">\\(m \\ddot x\\)</span>')
    assert "fine" in _print(browser, tmp_path, "<p>fine</p>")


@pytest.mark.browser
def test_the_printer_refuses_an_unnumbered_figure_and_a_table_left_out(browser, tmp_path):
    """A figure the PDF prints has a number and a caption (the home page's copy of Figure 5 had
    neither); the tables are printed under the HTML's numbers, none left out (book.pdf left out the
    HTML's Table 1 and numbered the rest one lower)."""
    (tmp_path / "f.png").write_bytes(_grey_png())

    def figure(number):
        caption = f'<figcaption><p><span class="caption-number">Fig. {number} </span>A figure.</p></figcaption>'
        return f'<figure><img src="f.png" alt="a">{caption}</figure>'

    def table(number, hidden=False):
        caption = f'<p class="caption"><span class="caption-number">Table {number} </span>A table.</p>'
        classes = "numbered-table pdf-hide" if hidden else "numbered-table"
        return f'<div class="{classes}">{caption}<table><tr><td>1</td></tr></table></div>'

    with pytest.raises(pdf_print.PrintError, match=r"images outside a numbered figure: \['f.png'\]"):
        _print(browser, tmp_path, figure(1) + '<p><img src="f.png" alt="a"></p>')
    with pytest.raises(pdf_print.PrintError, match=r"prints Table \[2, 3\]: it leaves out Table \[1\]"):
        _print(browser, tmp_path, table(1, hidden=True) + table(2) + table(3))
    text = _print(browser, tmp_path, figure(1) + table(1) + table(2) + figure(2))
    assert re.findall(r"(?:Fig\.|Table) \d", text) == ["Fig. 1", "Table 1", "Table 2", "Fig. 2"], text


def _grey_png():
    """A small PNG image (grey), for a figure of the printer's tests."""
    import io

    from PIL import Image

    buffer = io.BytesIO()
    Image.new("RGB", (40, 20), "grey").save(buffer, format="PNG")
    return buffer.getvalue()


def _chapters(*chapters):
    """A page as the single-page build lays out chapters: the contents, then each chapter on pages
    of its own name; ``chapters`` are (title, body) pairs."""
    contents = "".join(
        f'<p class="pdf-toc-chapter"><a class="pdf-toc-label"><span class="pdf-toc-number">{n}</span>{title}</a>'
        f'<span class="pdf-toc-page"></span></p>'
        for n, (title, _) in enumerate(chapters, 1)
    )
    pages = "".join(f".pdf-page-{n} {{ page: pdf-chapter-{n}; }}" for n in range(1, len(chapters) + 1))
    sections = "".join(
        f'<section class="pdf-chapter pdf-page-{n}"><h2>{n} {title}</h2>{body}</section>'
        for n, (title, body) in enumerate(chapters, 1)
    )
    return (
        f"<style>@media print {{ {pages} }}</style><div class='bd-article'>"
        f'<div class="pdf-contents"><p class="rubric pdf-contents-title">Contents</p>{contents}</div>{sections}</div>'
    )


@pytest.mark.browser
def test_a_chapter_that_would_end_in_a_line_or_two_on_a_page_is_set_tighter(browser, tmp_path, monkeypatch):
    """34 one-line paragraphs fill a page and a line or two of the next at the book's spacing: the
    printer sets the chapter tighter, and it ends on its first page; the contents say so."""
    lines = "".join(f"<p>Line {n} of the first chapter.</p>" for n in range(1, 35))
    body = _chapters(("First", lines), ("Second", "<p>The end.</p>"))

    def printed():
        _print(browser, tmp_path, body)
        state = pdf_print.print_pdf(tmp_path / "page.html", tmp_path / "again.pdf", browser)
        return state, [[line for line in _lines(text) if not line.isdigit()] for text in _pages(tmp_path / "again.pdf")]

    monkeypatch.setattr(pdf_print, "TIGHT_LEVELS", 0)
    state, texts = printed()  # not set tighter: the last lines on a page of their own
    assert len(texts) == 4 and 1 <= len(texts[2]) <= 2, texts
    assert all(line.startswith("Line 3") for line in texts[2]), texts[2]
    assert state["book"]["short"] == [3] and state["contents"] == {"1 First": 2, "2 Second": 4}
    monkeypatch.setattr(pdf_print, "TIGHT_LEVELS", 2)
    state, texts = printed()
    assert state["book"]["tightened"] == ["1 First (level 1)"] and state["book"]["short"] == []
    assert len(texts) == 3 and "Line 34 of the first chapter." in texts[1] and "2 Second" in texts[2]
    assert state["contents"] == {"1 First": 2, "2 Second": 3}


def test_a_chapter_is_set_tighter_level_by_level_and_as_it_was_if_that_does_not_end_it_earlier():
    """pdf_print._tighten: a chapter whose last page is short by a few per cent of its length is
    set a level tighter each round it still ends there, then, the tightest level tried, as it was
    (its last page would be shorter still); a chapter of one page, or short by more than SQUEEZE
    of its length, is left as it is."""
    calls = []

    class Page:
        def evaluate(self, script, args):
            calls.append(args)
            return True

    done = pdf_print.Layout()
    levels = [pdf_print._tighten(Page(), done, "2 X", "pdf-page-3", 3, 0.1) for _ in range(4)]
    assert levels == [True, True, True, False] and calls == [["pdf-page-3", 1], ["pdf-page-3", 2], ["pdf-page-3", 0]]
    assert done.tightened == {} and done.given_up == {"2 X"}
    assert not pdf_print._tighten(Page(), done, "3 Y", "pdf-page-4", 3, 0.3)  # 13 % of its length
    assert not pdf_print._tighten(Page(), done, "4 Z", "pdf-page-5", 1, 0.1)  # one page
    assert len(calls) == 3


@pytest.mark.browser
def test_a_figure_that_does_not_fit_moves_past_the_blocks_that_fill_the_page_in_one_round(browser, tmp_path):
    """A figure too tall for the room left below the text goes after as many of the one-line
    paragraphs that follow it as fill that room, at once: printed twice (laid out, then checked),
    not once a paragraph (the printer moved a figure one block a round)."""
    (tmp_path / "f.png").write_bytes(_grey_png())
    before = "".join(f"<p>Text {n} before the figure.</p>" for n in range(1, 21))
    after = "".join(f"<p>Text {n} after the figure.</p>" for n in range(1, 41))
    figure = (
        '<figure><img src="f.png" alt="a" style="height: 150mm">'
        '<figcaption><p><span class="caption-number">Fig. 1 </span>A tall figure.</p></figcaption></figure>'
    )
    _print(browser, tmp_path, f'<div class="bd-article">{before}{figure}{after}</div>')
    state = pdf_print.print_pdf(tmp_path / "page.html", tmp_path / "again.pdf", browser)
    assert state["book"]["floated"] == ["Fig. 1 later"] and state["book"]["blank"] == []
    assert state["book"]["prints"] == 2
    first = _lines(_pages(tmp_path / "again.pdf")[0])
    assert "Text 1 after the figure." in first and not any(line.startswith("Fig. 1") for line in first)


@pytest.mark.browser
def test_the_count_of_leftover_dollar_signs_passes_over_a_name_the_user_supplied(browser, tmp_path):
    """A bench file named with "$" is shown as typed (class pasted-name): not a page's untypeset maths."""

    def leftover(body):
        _print(browser, tmp_path, body)  # writes page.html, with the style sheet and its fonts
        return pdf_print.print_pdf(tmp_path / "page.html", tmp_path / "again.pdf", browser)["leftover"]

    assert leftover("<p>Read from <span class='pasted-name'>$x$ and $y$.csv</span>.</p>") == 0
    assert leftover("<p>Read from <span class='pasted-name'>$x$.csv</span>, where $k$ is.</p>") == 2


def test_the_single_page_build_keeps_only_pdf_blocks_and_links_its_images(tmp_path):
    """A small book whose root is in a folder (like book/index): the html and singlehtml builds."""
    book = tmp_path / "small"
    (book / "pages").mkdir(parents=True)
    shutil.copy(HTML / "_images" / next(p.name for p in (HTML / "_images").glob("*.png")), book / "pages" / "f.png")
    (book / "_config.yml").write_text(
        "title: Small\nauthor: A. Author\nexecute:\n  execute_notebooks: 'off'\n"
        f"sphinx:\n  local_extensions:\n    pdf_book: {ROOT / 'book' / '_ext'}\n"
    )
    (book / "_toc.yml").write_text(
        "format: jb-book\nroot: pages/index\nparts:\n  - caption: First part\n    chapters:\n      - file: pages/one\n"
    )
    (book / "pages" / "index.md").write_text("# Small\n\nSubtitle.\n\n## Abstract\n\nShort.\n")
    (book / "pages" / "one.md").write_text(
        "# One\n\n```{figure} f.png\nA figure.\n```\n\n"
        "```{only} not pdf\nINTERACTIVE-ONLY\n```\n\n```{only} pdf\nSTATIC-FALLBACK\n```\n"
    )
    for builder in ("html", "singlehtml"):
        done = subprocess.run([JB, "build", book, "--builder", builder, "-W", "-n"], capture_output=True, text=True)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    one = (book / "_build" / "html" / "pages" / "one.html").read_text()
    assert "INTERACTIVE-ONLY" in one and "STATIC-FALLBACK" not in one
    assert 'href="../book.pdf"' in one
    single = (book / "_build" / "singlehtml" / "book.html").read_text()
    assert "STATIC-FALLBACK" in single and "INTERACTIVE-ONLY" not in single
    assert "A. Author" in single and "First part" in single
    # what a browser loads: images, scripts, style sheets
    sources = re.findall(r'<(?:img|script)[^>]+src="([^"#?]+)', single)
    sources += re.findall(r'<link[^>]+rel="stylesheet"[^>]+href="([^"#?]+)', single)
    sources += re.findall(r'<link[^>]+href="([^"#?]+)"[^>]+rel="stylesheet"', single)
    local = [s for s in sources if not s.startswith(("http:", "https:", "data:"))]
    assert any(s.endswith(".png") for s in local) and "_static/pdf_book.css" in local
    missing = [s for s in local if not (book / "_build" / "singlehtml" / s).exists()]
    assert missing == [], f"files the single page links that are not in the build: {missing}"


# The paper-length version read as a reader reads it: what each table row, erratum and sentence
# gives, the sizes it is set in, the measure of its lines.

Run = collections.namedtuple("Run", "top left width size face bold italic text")


def _runs(pdf):
    """Per page, the text runs of ``pdf`` in reading order (top, then left): position and width in
    pixels at 4 × 72 dpi, the font's size (in thirds of a point: 10 pt is 30), its family
    (``LMRoman10``, ``LMMono10``; MathJax's glyphs are Type 3 fonts that pdftohtml calls ``Times``),
    bold or not, italic or not, and the text (pdftohtml -xml, from poppler-utils)."""
    out = _run(_tool("pdftohtml"), "-xml", "-stdout", "-i", "-zoom", "4", str(pdf))
    fonts = {  # declared on the first page that uses each, used on later ones by its id
        number: (int(size), family.split("+")[-1])
        for number, size, family in re.findall(r'<fontspec id="(\d+)" size="(-?\d+)" family="([^"]+)"', out)
    }
    pages = []
    for page in re.finditer(r"<page number=.*?</page>", out, flags=re.S):
        runs = []
        for top, left, width, font, inner in re.findall(
            r'<text top="(-?\d+)" left="(-?\d+)" width="(\d+)" height="\d+" font="(\d+)">(.*?)</text>', page.group(0)
        ):
            size, face = fonts[font]
            text = " ".join(html.unescape(re.sub(r"<[^>]+>", "", inner)).split())
            runs.append(Run(int(top), int(left), int(width), size, face, "<b>" in inner, "<i>" in inner, text))
        pages.append(sorted(runs, key=lambda r: (r.top, r.left)))
    return pages


def _body_size(pages):
    """The size most of the text is set in (by characters of Latin Modern's upright face)."""
    sizes = collections.Counter()
    for runs in pages:
        for run in runs:
            if run.face == "LMRoman10" and not (run.bold or run.italic):
                sizes[run.size] += len(run.text)
    return sizes.most_common(1)[0][0]


@pytest.mark.parametrize("pdf", [PAPER, PDF], ids=["paper", "book"])
def test_the_tables_set_each_cell_s_lines_at_one_size(pdf):
    """A table's header, its cells and each cell's second line (a regime below its damping ratio, an
    interval below its value, a verdict's reason) at one size, exponents aside. The theme sets <small>
    in rem, and the second lines of paper.pdf's Tables 2 and 3, and of book.pdf's tables, were once
    larger than the first."""
    pages = _runs(pdf)
    body = _body_size(pages)
    tables = 0
    for runs in pages:
        if not any(r.size == body for r in runs):
            continue  # a page of figures
        left = min(r.left for r in runs if r.size == body)  # a table's cells are padded: they start right of it
        for i, caption in enumerate(runs):
            if not (caption.bold and re.fullmatch(r"Table \d+", caption.text)):
                continue
            # from the header (the first bold text after the caption) to the next paragraph or heading
            start = next((j for j in range(i + 1, len(runs)) if runs[j].bold and runs[j].top > caption.top + 5), None)
            if start is None:
                continue  # the caption's rows begin on the next page
            sizes = collections.Counter()
            for run in runs[start:]:
                paragraph = run.size >= body and run.left <= left + 2
                figure = run.bold and re.fullmatch(r"Fig\. \d+", run.text)  # a figure after the table
                if paragraph or figure or (run.bold and run.size > body):
                    break
                # a subscript (m_c) or a lone letter is smaller or says nothing of its cell; nor does a sub- or
                # superscript (the exponent of e^{-5.84t}), a smaller run that goes on from the end of another
                continues = any(
                    abs(other.left + other.width - run.left) <= 4
                    and abs(other.top - run.top) < 15
                    and other.size > run.size
                    for other in runs
                )
                if run.face.startswith("LMRoman") and len(re.sub(r"\W", "", run.text)) >= 3 and not continues:
                    sizes[run.size] += 1
            assert len(sizes) == 1, f"{pdf.name} {caption.text}: its text in {len(sizes)} sizes {dict(sizes)}"
            tables += 1
    assert tables >= 5, f"only {tables} tables measured in {pdf.name}"


def test_the_paper_sets_its_errata_at_the_body_s_size():
    """The errata in brief are text of the paper, not a footnote: the same size as the body."""
    pages = _runs(PAPER)
    body = _body_size(pages)
    sizes, inside = collections.Counter(), False
    for runs in pages:
        for run in runs:
            if re.fullmatch(r"\d+ (Errata|Conclusion)", run.text):
                inside = run.text.endswith("Errata")
            elif inside and run.face == "LMRoman10" and not (run.bold or run.italic):
                sizes[run.size] += len(run.text)
    assert sum(sizes.values()) > 2000, "no errata found in paper.pdf"
    assert sizes.most_common(1)[0][0] == body, f"the errata are set at {dict(sizes)}, the body at {body}"


def test_the_paper_names_no_module_of_the_package():
    """An article speaks of its methods: a module of the package (suspension.fit) is the book's code."""
    named = [r.text for runs in _runs(PAPER) for r in runs if r.face.startswith("LMMono") and "suspension" in r.text]
    assert named == [], f"paper.pdf names the package's modules: {named}"
    text = " ".join(" ".join(_pages(PAPER)).split())
    assert not re.search(r"\bsuspension\.[a-z_]", text), re.search(r".{60}\bsuspension\.[a-z_].{20}", text)
    assert "the book's code" not in text.replace("\u2019", "'")  # nor says that it has code


def test_the_paper_calls_itself_a_paper_and_cites_its_own_sections():
    """Issue 23: paper.pdf said "this book" of itself and cited chapters by name ("(Method)")."""
    text = " ".join(" ".join(_pages(PAPER)).split()).replace("\u2019", "'")
    assert not re.search(r"\b[Tt]his book\b", text), re.search(r".{40}\b[Tt]his book\b.{20}", text)
    for title in ("Method", "Errata", "Claims table"):
        assert f"({title})" not in text, title
    assert re.search(r"\(Section \d\)", text), "paper.pdf cites none of its sections by number"


def _line_boxes(pdf):
    """Per page, its lines as lists of words (xMin, yMin, xMax, yMax, text) (pdftotext -bbox-layout)."""
    out = _run(_tool("pdftotext"), "-bbox-layout", str(pdf), "-")
    word = r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">(.*?)</word>'
    return [
        [
            [(float(a), float(b), float(c), float(d), html.unescape(t)) for a, b, c, d, t in re.findall(word, line)]
            for line in re.findall(r"<line [^>]*>(.*?)</line>", page, flags=re.S)
        ]
        for page in re.findall(r"<page [^>]*>(.*?)</page>", out, flags=re.S)
    ]


def test_a_line_of_the_paper_holds_65_to_75_characters():
    """The measure of paper.pdf's body text: a full line of a paragraph (as wide as the text block)
    without a formula (whose glyphs pdftotext counts its own way) holds 65 to 75 characters,
    spaces included, as the median; at 10 pt on the book's 130 mm it held about 80."""
    pages = _line_boxes(PAPER)
    heights = collections.Counter(round(w[3] - w[1], 1) for page in pages for line in page for w in line)
    body = heights.most_common(1)[0][0]
    plain = [line for page in pages[1:] for line in page if line and all(abs(w[3] - w[1] - body) < 0.3 for w in line)]
    width = max(line[-1][2] - line[0][0] for line in plain)
    assert abs(width / TEXT_WIDTH[PAPER.name] - 1) < 0.01, f"paper.pdf's lines are {width / MM:.1f} mm wide"
    full = [len(" ".join(w[4] for w in line)) for line in plain if line[-1][2] - line[0][0] > 0.97 * width]
    assert len(full) >= 30, f"only {len(full)} full lines of text in paper.pdf"
    median = float(np.median(full))
    assert 65 <= median <= 75, f"paper.pdf's full lines hold {median:.0f} characters (median of {len(full)})"


def _alnum(text):
    return re.sub(r"[^A-Za-z0-9]", "", text)


def _in_order(words, text):
    """Whether the ASCII words of ``words`` are in ``text`` (squashed to letters and digits), in
    order: pdftotext gives a Greek letter's subscript (the d of omega_d) elsewhere, or not at all."""
    at = 0
    for word in re.findall(r"[A-Za-z0-9]{2,}", words):
        at = text.find(word, at)
        if at < 0:
            return False
        at += len(word)
    return True


def _paper_claims_table():
    """The claims table as paper.pdf prints it: the text from its caption to the legend of the verdicts."""
    text = " ".join(" ".join(_pages(PAPER)).split())
    caption = re.search(r"Table \d+ Every numeric statement of the paper[,:]", text)
    assert caption, "paper.pdf has no claims table"
    return text[caption.start() : text.index("The verdicts, with the number", caption.end())]


def _claims_rows():
    """The claims table of the single page: per row, the text of each cell's lines (main, detail)."""
    page = (BUILD / "singlehtml" / "book.html").read_text()
    at = page.index("Every numeric statement of the paper", page.index("pdf-doc-notebooks-claims"))
    table = page[at : page.index("</table>", at)]

    def text(fragment):
        return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", fragment)).split())

    rows = []
    for row in re.findall(r"<tr>(.*?)</tr>", table.split("<tbody>", 1)[1], flags=re.S):
        cells = []
        for cell in re.findall(r'<span class="value">(.*?)</span></td>', row, flags=re.S):
            main, _, detail = re.sub(r"<summary>.*?</summary>", "", cell).partition("<small")
            cells.append((text(main), text("<small" + detail) if detail else ""))
        rows.append(cells)
    return rows


def test_the_paper_s_claims_table_gives_the_reason_of_every_verdict():
    """Its column is 'Verdict and reason': every row prints its reason (x'(0) = -1.1667 m/s cannot
    be judged without "one constant cannot meet both initial conditions")."""
    rows = _claims_rows()
    assert len(rows) >= 10 and all(len(cells) == 4 for cells in rows), rows[:2]
    table = _alnum(_paper_claims_table())
    assert _alnum("Verdict and reason") in table
    missing = [cells[1] for cells in rows if not cells[1][1] or not _in_order(cells[1][1], table)]
    assert missing == [], f"paper.pdf's claims table prints these verdicts without their reasons: {missing}"


def test_the_paper_s_claims_table_gives_each_kind_of_quantity_in_one_unit():
    """A root in 1/s, a damped frequency in rad/s (as the notation's table has them), each value of
    a solution's row named: the 50 kg row once gave omega_d in 1/s and the 640 kg row in rad/s."""
    table = _paper_claims_table().replace("\u2212", "-")
    for mass in (50, 640):  # omega_d of the paper's k and c, here from numpy
        wd = np.sqrt(4 * mass * PAPER_K - PAPER_C**2) / (2 * mass)
        shown = re.findall(rf"{wd:.3f}(i?) ?(1/s|rad/s)", table)
        assert ("", "rad/s") in shown, f"omega_d at {mass} kg, {wd:.3f}, not in rad/s in Table 5: {shown}"
        assert ("", "1/s") not in shown, f"omega_d at {mass} kg, {wd:.3f}, given in 1/s in Table 5: {shown}"
    assert "3.507i 1/s" in table  # the imaginary part of a root stays a root's, in 1/s


def test_erratum_2_labels_the_paper_s_root_beside_the_correct_ones():
    """The growing root of the force balance as written (m x'' + c x' - k x = 0, at 50 kg) is
    labelled as such, beside the decaying roots of eq. (7): it once followed the corrected equation
    and read as its root."""
    grow = max(np.roots([50.0, PAPER_C, -PAPER_K]).real)
    decay = np.roots([50.0, PAPER_C, PAPER_K])
    for pdf in (PDF, PAPER):
        text = " ".join(" ".join(_pages(pdf)).split()).replace("\u2212", "-")
        start = text.index("2. Signs of the force balance")
        erratum = text[start : text.index("3. The damped frequency", start)]
        at = erratum.find(f"{grow:.3f}")
        assert at >= 0, f"{pdf.name}: erratum 2 does not give the growing root {grow:.3f}"
        assert "as written" in erratum[max(0, at - 30) : at], f"{pdf.name}: {erratum[max(0, at - 80) : at + 20]!r}"
        assert f"{abs(decay[0].imag):.3f}" in erratum[at:], f"{pdf.name}: no root of eq. (7) beside it"


def test_the_paper_s_conclusion_derives_or_prints_each_number_it_gives():
    """paper.pdf's conclusion cites only what the paper prints (not the book's sensitivity study)
    and each of its numbers is printed earlier in the paper or derived in it: the load on one
    shock from the scenario's masses and shares, computed here again."""
    from suspension import inputs

    text = " ".join(" ".join(_pages(PAPER)).split())
    head = re.search(r"\b\d+ Conclusion ", text)
    conclusion, rest = text[head.end() : text.rindex("References")], text[: head.start()]
    assert "sensitivity" not in conclusion, "paper.pdf's conclusion cites the book's sensitivity study"
    scenario = inputs.current()
    per_shock = (
        (scenario.machine_mass + scenario.rider_mass) * scenario.rear_share - scenario.unsprung_mass
    ) / scenario.rear_shocks
    derived = [f"{v:g}" for v in (scenario.machine_mass, scenario.rider_mass, scenario.rear_share)]
    derived += [f"{scenario.unsprung_mass:g}", f"{scenario.rear_shocks:g}", f"{per_shock:.1f}"]
    number = r"(?<![\w.])\d+(?:\.\d+)?"
    given = re.findall(number, conclusion)
    assert set(derived) <= set(given), f"the conclusion does not derive the load per shock from {derived}"
    elsewhere = set(re.findall(number, rest)) | set(derived)
    assert [n for n in given if n not in elsewhere] == [], f"numbers the paper neither prints nor derives: {given}"


def _words_of(pdf):
    """Per page, its lines as lists of words (xMin, yMin, xMax, yMax, text) (pdftotext -bbox-layout)."""
    out = _run(_tool("pdftotext"), "-bbox-layout", str(pdf), "-")
    word = r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">(.*?)</word>'
    return [
        [
            [(*map(float, w[:4]), html.unescape(w[4])) for w in re.findall(word, line)]
            for line in re.findall(r"<line .*?</line>", page, flags=re.S)
        ]
        for page in re.findall(r"<page .*?</page>", out, flags=re.S)
    ]


def wide_unit_spaces(pages, most=0.3, cells=0.6):
    """Where a number and its unit on one line are set farther apart than ``most`` of the unit's
    height: a justified line stretches a no-break space as it does a space ("700   N   s/m"), and the
    print's face sets a no-break space half as wide again as a space. (The unit's box, not the
    number's: a formula's number has a box of its own height.) A gap of ``cells`` or more is two
    cells of a table's row ("39.7" and "m_c, fitted"), not a space."""
    found = []
    for number, lines in enumerate(pages, 1):
        for line in lines:
            for (_, _, x1, _, text), (x2, y0, _, y1, after) in itertools.pairwise(line):
                if re.fullmatch(r"[−-]?\d+(\.\d+)?", text) and UNIT.fullmatch(after.rstrip(".,;:)")):
                    if most * (y1 - y0) < x2 - x1 < cells * (y1 - y0):
                        found.append((number, f"{text} {after}", round((x2 - x1) / (y1 - y0), 2)))
    return found


@pytest.mark.parametrize("which", ["book", "paper"])
def test_a_number_and_its_unit_are_not_spread_apart_by_justification(which):
    """Issue 23: "640  kg" and "700  N  s/m" in justified lines (pdf_print.JOIN holds them in one box)."""
    pages = _words_of(PDF if which == "book" else PAPER)
    found = wide_unit_spaces(pages)
    assert found == [], f"{which}.pdf: numbers set apart from their units: {found[:10]}"


def test_the_unit_space_check_finds_a_wide_space():
    line = [(100.0, 200.0, 112.0, 210.0, "700"), (117.0, 200.0, 124.0, 210.0, "N")]
    assert wide_unit_spaces([[line]]) == [(1, "700 N", 0.5)]
    assert wide_unit_spaces([[[line[0], (120.0, 200.0, 124.0, 210.0, "N")]]]) == []  # two cells of a row
    assert wide_unit_spaces([[[line[0], (114.0, 200.0, 120.0, 210.0, "N")]]]) == []
    assert wide_unit_spaces([[[line[0], (114.0, 200.0, 120.0, 210.0, "Newton")]]]) == []  # not a unit


@pytest.mark.parametrize("which", ["book", "paper"])
def test_no_line_ends_in_an_opening_quote_nor_starts_with_a_full_stop(which):
    """Issue 23: 'Paper: “' at a line's end, its formula on the next (pdf_print.JOIN's span.pdf-open);
    and a number held to its unit keeps the full stop after it ("40 kg" | ". The damping ratio")."""
    ends = []
    for number, lines in enumerate(_lines_of(PDF if which == "book" else PAPER), 1):
        for _, _, words in lines:
            if words and (words[-1][-1] in "“‘" or re.match(r"\. [A-Z]", " ".join(words))):
                ends.append((number, " ".join(words)[:40]))
    assert ends == [], f"{which}.pdf: lines that end in an opening quote or start with a full stop: {ends}"


def test_the_execution_table_s_header_reads_as_its_columns():
    """Issue 23: "Run Time (s)" justified over its column, "Run" and "Time" set apart ("Run ... Time")."""
    for lines in _words_of(PDF):
        texts = {w[4] for line in lines for w in line}
        if not {"Document", "Modified", "Method", "Status"} <= texts:
            continue
        line = next(line for line in lines if "Run" in [w[4] for w in line])
        run = [w[4] for w in line].index("Run")
        assert [w[4] for w in line][run + 1 : run + 2] == ["Time"], line
        gap = line[run + 1][0] - line[run][2]
        assert gap < 0.5 * (line[run][3] - line[run][1]), f"'Run' and 'Time' {gap:.1f} pt apart"
        return
    pytest.fail("no header of the execution table (Document, Modified, ...) in book.pdf")


def test_the_paper_s_notation_heading_starts_below_the_model_s_drawing():
    """Issue 23: paper.pdf set the model's floated drawing beside "1.1 Notation"; a heading clears it."""
    seen = False
    for lines in _words_of(PAPER):
        words = [w for line in lines for w in line]
        heading = [w for before, w in itertools.pairwise(words) if (before[4], w[4]) == ("1.1", "Notation")]
        caption = [w for before, w in itertools.pairwise(words) if (before[4], w[4]) == ("Fig.", "1")]
        seen = seen or bool(heading)
        if heading and caption:  # on one page: the heading below the drawing and its caption
            below = [w[3] for line in lines if any(w in caption for w in line) for w in line]
            assert heading[0][1] > max(below), "the Notation heading sits beside Figure 1"
    assert seen, "no heading 1.1 Notation in paper.pdf"
