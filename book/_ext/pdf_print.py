"""Print the single-page book (``_build/singlehtml/book.html``) to a PDF with Debian's Chromium.

Usage: ``python book/_ext/pdf_print.py _build/singlehtml/book.html _build/pdf/book.pdf``
(``make pdf`` runs it after the single-page build; see ``pdf_book.py``).

The page is opened from disk with every request that is not a ``file://`` URL refused, so the PDF
is what an offline reader's browser shows. Before printing, in print media, the script waits
until MathJax has typeset every formula and the web fonts are loaded, and stops with a message if
an image did not load, a formula is left as TeX, or the page shows something that a PDF cannot
hold (a form control, an iframe, a Bokeh root: see the hook in ``pdf_book.py``). Chromium's PDF
keeps the text as text, so the PDF is searchable; its outline (bookmarks) follows the headings.
"""

import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys

# Flags for a root, offline, headless run (tests/test_browser.py uses these too): without the
# background-networking ones Chromium tries to reach its own services at start-up.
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

# What a PDF cannot hold: form controls, embedded pages, Bokeh roots.
INTERACTIVE = "input, select, textarea, button, iframe, embed, object, .bk-root, [data-root-id]"

# What the page looks like once MathJax is done, in print media (called with INTERACTIVE).
STATE = """
async (interactive) => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  await document.fonts.ready;
  // an element is shown if it has a box, or its children do (Bokeh roots are display: contents)
  const shown = el => getComputedStyle(el).visibility !== 'hidden' &&
      (el.getClientRects().length > 0 || [...el.children].some(shown));
  const describe = el => el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') +
      (el.hasAttribute('data-root-id') ? '[data-root-id]' : '') +
      (el.className && typeof el.className === 'string' ? '.' + el.className.trim().split(/\\s+/).join('.') : '');
  const math = [...document.querySelectorAll('.math')];
  const text = document.body.innerText;
  const count = s => (s.match(/\\\\\\(|\\\\\\)|\\\\\\[|\\\\\\]|\\$/g) || []).length;
  return {
    math: math.length,
    raw: math.filter(el => !el.querySelector('mjx-container')).map(el => el.textContent.slice(0, 80)),
    broken: [...document.images].filter(img => !(img.complete && img.naturalWidth > 0)).map(img => img.src),
    images: [...document.images].filter(shown).length,
    interactive: [...document.querySelectorAll(interactive)].filter(shown).map(describe),
    // a name the user supplies (class pasted-name) is shown as typed, its "$" and "\\(" too
    leftover: count(text) - count([...document.querySelectorAll('.pasted-name')].map(el => el.innerText).join(' ')),
  };
}
"""

# The entries of the table of contents (pdf_book.py): the heading each one names, as printed.
CONTENTS = """
() => [...document.querySelectorAll('.pdf-contents .pdf-toc-chapter')].map(entry =>
  (entry.querySelector('.pdf-toc-number').textContent + ' ' +
   entry.querySelector('.pdf-toc-label').textContent.slice(entry.querySelector('.pdf-toc-number').textContent.length))
  .split(/\\s+/).join(' ').trim())
"""

# Fill in the page numbers of the table of contents.
FILL = """
(pages) => [...document.querySelectorAll('.pdf-contents .pdf-toc-page')].forEach((box, i) => {
  box.textContent = pages[i] === null ? '' : String(pages[i]);
})
"""


class PrintError(RuntimeError):
    """The page cannot be printed as it is; the message says what is wrong."""


def chromium():
    path = os.environ.get("CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not pathlib.Path(path).exists():
        raise PrintError(f"no Chromium at {path}: install Debian's package (apt-get install chromium)")
    return path


def problems(state):
    """What prevents printing, from the page state returned by ``STATE``."""
    found = []
    if state["broken"]:
        found.append(f"images that did not load: {state['broken']}")
    if state["raw"]:
        found.append(f"math left as raw TeX (did MathJax load?): {state['raw'][:5]}")
    if state["interactive"]:
        found.append(
            "interactive content the PDF cannot hold: "
            + ", ".join(state["interactive"][:10])
            + " (put it in an ```{only} not pdf``` block with a static figure in ```{only} pdf```, "
            "or tag its cell pdf-hide: see book/_ext/pdf_book.py)"
        )
    return found


def launch(playwright):
    """Debian's Chromium, headless and offline."""
    return playwright.chromium.launch(executable_path=chromium(), args=FLAGS)


def _print(page, path):
    # page size, margins, running heads and page numbers are the style sheet's (@page)
    page.pdf(path=path, prefer_css_page_size=True, print_background=True, outline=True, tagged=True)


def pages_text(pdf):
    """The text of each page of ``pdf`` (pdftotext, from poppler-utils)."""
    tool = shutil.which("pdftotext")
    if tool is None:
        raise PrintError("pdftotext not found: install Debian's poppler-utils (apt-get install poppler-utils)")
    done = subprocess.run([tool, "-enc", "UTF-8", str(pdf), "-"], capture_output=True, text=True)
    if done.returncode != 0:
        raise PrintError(f"pdftotext could not read {pdf}: {done.stderr.strip()}")
    return done.stdout.split("\f")


def start_pages(texts, headings):
    """The page (from 1) on which each heading of ``headings`` is first printed as a line of its own,
    after the table of contents and after the heading before it; ``None`` if it is not found."""
    lines = [{" ".join(line.split()) for line in text.splitlines()} for text in texts]
    contents = next((i for i, page in enumerate(lines) if "Contents" in page), -1)
    found, at = [], contents + 1
    for heading in headings:
        page = next((i for i in range(at, len(lines)) if heading in lines[i]), None)
        found.append(None if page is None else page + 1)
        if page is not None:
            at = page
    return found


# Line breaks of the printed prose (justified): what a no-break space joins ("640 kg", "700 N s/m",
# quantities.NBSP) is one box (span.pdf-held, inline-block), since Chromium stretches a no-break
# space to justify a line as it does a space, and in the box the no-break space (half an em in the
# print's face, half as wide again as its space) is a space; an opening quote, bracket or minus sign at the end of
# a text before a formula keeps it (span.pdf-open: no line ends at 'Paper: “' or '−'); and a
# name the user supplies, or inline code, may break after a '/' or '_' (<wbr>), not stretch its
# line's spaces. The words are unchanged (pdftotext reads a gap either way).
JOIN = r"""
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  const prose = '.bd-article';  // its paragraphs, headings, captions, cells and references
  const skip = 'pre, code, kbd, samp, .math, mjx-container, script, style, svg, .pasted-name';
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const texts = [];
  while (walker.nextNode()) texts.push(walker.currentNode);
  let held = 0, opened = 0, breaks = 0;
  for (const node of texts) {
    const parent = node.parentElement;
    if (!parent || !parent.closest(prose) || parent.closest(skip)) continue;
    const text = node.nodeValue;
    const next = node.nextSibling;
    const opener = /[\u201c\u2018(\[\u2212]$/.exec(text);
    if (opener && next && next.nodeType === 1 && next.matches('.math, mjx-container, span.math')) {
      const box = document.createElement('span');
      box.className = 'pdf-open';
      const tail = node.splitText(text.length - 1);
      tail.replaceWith(box);
      box.append(tail, next);
      opened += 1;
    }
    const value = node.nodeValue;
    const runs = [...value.matchAll(/[^\s\u00a0]+(?:\u00a0[^\s\u00a0]+)+/g)];
    if (!runs.length) continue;
    const parts = [];
    let at = 0;
    for (const run of runs) {
      parts.push(document.createTextNode(value.slice(at, run.index)));
      const box = document.createElement('span');
      box.className = 'pdf-held';
      box.textContent = run[0].replace(/\u00a0/g, ' ');  // the box holds them: a space of the text's width
      parts.push(box);
      at = run.index + run[0].length;
      held += 1;
    }
    parts.push(document.createTextNode(value.slice(at)));
    node.replaceWith(...parts);
  }
  // a formula and its unit (book_build's span.number-unit, nowrap): a space of the text's width too
  for (const el of document.querySelectorAll('.number-unit')) {
    for (const node of el.childNodes) {
      if (node.nodeType === 3) node.nodeValue = node.nodeValue.replace(/\u00a0/g, ' ');
    }
  }
  // a box keeps the punctuation after it (a line may end after a box, and "." would open the
  // next): the full stop of "... straddles 40 kg." in the text after a pasted number
  for (const box of document.querySelectorAll('.pdf-held, .number-unit')) {
    let el = box;
    while (!el.nextSibling && el.parentElement && el.parentElement.matches('span, a, em, strong')) {
      el = el.parentElement;
    }
    const next = el.nextSibling;
    const stop = next && next.nodeType === 3 && /^[.,;:!?)\]\u2019\u201d]+/.exec(next.nodeValue);
    if (stop) {
      next.nodeValue = next.nodeValue.slice(stop[0].length);
      box.append(stop[0]);
    }
  }
  for (const el of document.querySelectorAll('.pasted-name, p code, li code, figcaption code')) {
    if (el.closest('pre')) continue;
    for (const node of [...el.childNodes]) {
      if (node.nodeType !== 3 || !/[\/_]./.test(node.nodeValue)) continue;
      const parts = [];
      for (const piece of node.nodeValue.split(/(?<=[\/_])(?=.)/)) {
        if (parts.length) { parts.push(document.createElement('wbr')); breaks += 1; }
        parts.push(document.createTextNode(piece));
      }
      node.replaceWith(...parts);
    }
  }
  return { held, opened, breaks };
}
"""


# The web book's dropdowns (sphinx-design's details.sd-dropdown), unfolded into blocks of the
# text: a title and the content, with the dropdown's own pdf-* classes (pdf-hide). Chromium
# prints an opened <details> box as grey raster images; a div is printed as text.
UNFOLD = """
() => {
  for (const dropdown of document.querySelectorAll('details.sd-dropdown')) {
    const block = document.createElement('div');
    block.classList.add('pdf-dropdown', ...[...dropdown.classList].filter((c) => c.startsWith('pdf-')));
    const title = document.createElement('p');
    title.className = 'pdf-dropdown-title';
    const text = dropdown.querySelector('summary .sd-summary-text') || dropdown.querySelector('summary');
    title.textContent = text.textContent.trim();
    block.append(title, ...dropdown.querySelector('.sd-summary-content').childNodes);
    dropdown.replaceWith(block);
  }
}
"""

# Links in the PDF: one to a place of this page (the single page links its parts as files of the
# build, book/index.html#id6) becomes a link within the PDF (#id6); one to another file of the
# build (a bench file's download) loses its link, which would name a file of the building machine.
# Links to the web (https) stay. Returns how many of each.
LINKS = """
() => {
  const counts = { internal: 0, unlinked: 0 };
  // a citation's entry in the references gets an id of its own: the single page joins the pages,
  // whose citations repeat docutils' ids ("id3"), and "#id3" found another page's citation first
  const entries = new Set();
  for (const entry of document.querySelectorAll('div.citation[id]')) {
    entry.id = 'reference-' + entry.id;
    entries.add(entry.id);
  }
  for (const a of document.querySelectorAll('a[href]')) {
    const url = new URL(a.getAttribute('href'), document.baseURI);
    if (url.protocol !== 'file:') continue;
    let id = decodeURIComponent(url.hash.slice(1));
    if (a.closest('.bibtex-citation') && entries.has('reference-' + id)) id = 'reference-' + id;
    if (id && document.getElementById(id)) {
      a.setAttribute('href', '#' + id);
      counts.internal += 1;
    } else {
      a.removeAttribute('href');
      counts.unlinked += 1;
    }
  }
  return counts;
}
"""

# paper.pdf's tables and figures numbered from 1 in the order printed, in their captions and in the
# references to them: what the paper leaves out (the home page's summary of the claims table, the
# chapters beyond the paper) takes no number: the HTML's Table 21 is the paper's Table 5. (book.pdf
# prints every numbered table and figure of the HTML book, under the HTML's numbers: NUMBERED.)
# Returns the numbers changed ("Table 2" -> "Table 1") and the references to a table or figure that
# is not printed (none should be).
NUMBER = """
() => {
  const shown = (el) => el.getClientRects().length > 0;
  const numbers = {};
  const counts = {};
  for (const span of document.querySelectorAll('span.caption-number')) {
    const found = span.textContent.trim().match(/^(Table|Fig\\.) (\\d+)$/);
    if (found && shown(span)) {
      counts[found[1]] = (counts[found[1]] || 0) + 1;
      numbers[found[0]] = `${found[1]} ${counts[found[1]]}`;
      span.textContent = `${numbers[found[0]]} `;
    }
  }
  const elsewhere = [];
  for (const ref of document.querySelectorAll('span.std-numref')) {
    const key = ref.textContent.trim();
    if (!shown(ref)) continue;
    if (key in numbers) { ref.textContent = numbers[key]; } else { elsewhere.push(key); }
  }
  return { numbers: Object.fromEntries(Object.entries(numbers).filter(([a, b]) => a !== b)), elsewhere };
}
"""

# The numbers of the tables and figures the page prints, by kind ("Table": [1, 2, ...]), and the
# images it prints outside a numbered figure (their src): book.pdf prints what the HTML book numbers
# under the same numbers, 1, 2, 3 ..., and a figure it prints has a number and a caption.
NUMBERED = """
() => {
  const shown = (el) => el.getClientRects().length > 0;
  const numbers = { Table: [], 'Fig.': [] };
  for (const span of document.querySelectorAll('span.caption-number')) {
    const found = span.textContent.trim().match(/^(Table|Fig\\.) (\\d+)$/);
    if (found && shown(span)) numbers[found[1]].push(Number(found[2]));
  }
  const unnumbered = [...document.images].filter(shown)
      .filter((img) => !(img.closest('figure') && img.closest('figure').querySelector('span.caption-number')))
      .map((img) => img.getAttribute('src'));
  return { numbers, unnumbered };
}
"""


def unnumbered(numbered, name):
    """What breaks the rule of :data:`NUMBERED` in its result ``numbered``, for the PDF ``name``."""
    found = []
    for kind, numbers in numbered["numbers"].items():
        if numbers != list(range(1, len(numbers) + 1)):
            left_out = sorted(set(range(1, max(numbers, default=0) + 1)) - set(numbers))
            found.append(f"{name} prints {kind} {numbers}: it leaves out {kind} {left_out}, which the HTML numbers")
    if numbered["unnumbered"]:
        found.append(
            f"{name} prints images outside a numbered figure: {numbered['unnumbered'][:5]} (give each a "
            "numbered caption, or leave it out of the PDF: an ```{only} not pdf``` block, or the class pdf-hide)"
        )
    return found


# The page as book.pdf: a figure that a chapter refers to before the chapter that draws it (the
# model's drawing, in the derivation, is the introduction's Fig. 1) is printed in the chapter of
# its first reference, after the block of the text that holds it. A reference from the front
# matter (the home page's summary) points ahead and moves nothing. Returns the figures moved.
BOOK = """
() => {
  const shown = (el) => el.getClientRects().length > 0;
  const chapters = [...document.querySelectorAll('section.pdf-chapter')];
  const chapter = (el) => chapters.indexOf(el.closest('section.pdf-chapter'));
  const first = new Map();
  for (const ref of document.querySelectorAll('a.reference[href*="#"] > span.std-numref')) {
    const id = decodeURIComponent(ref.parentElement.getAttribute('href').split('#').pop());
    if (!first.has(id) && shown(ref) && chapter(ref) >= 0) first.set(id, ref);
  }
  const moved = [];
  for (const [id, ref] of first) {
    const figure = document.getElementById(id);
    if (!figure || figure.tagName !== 'FIGURE' || !shown(figure) || chapter(ref) >= chapter(figure)) continue;
    let block = ref.closest('p, li, td, dd') || ref;
    while (block.parentElement && block.parentElement.tagName !== 'SECTION') block = block.parentElement;
    block.after(figure);
    figure.classList.add('pdf-moved');
    moved.push(id);
  }
  return moved;
}
"""

# The page as the paper-length version: html.paper (pdf_book.css), then, on what it prints: a
# figure that the text refers to from a chapter that the paper leaves out printed beside the
# paragraph that first refers to it (the model's drawing, which book.pdf prints after it); then
# (NUMBER) the tables and figures numbered as printed; then (PAPER_LINKS) the links to what only
# the book prints made plain text, and the references that nothing printed cites left out.
PAPER = """
() => {
  document.documentElement.classList.add('paper');
  const shown = (el) => el.getClientRects().length > 0;
  // an erratum's run-in heading gets a full stop after it, unless it ends with one ("...comfortable?")
  for (const h of document.querySelectorAll('.pdf-doc-notebooks-errata > section > h3')) {
    if (/[.?!:]$/.test(h.textContent.replace(/#$/, '').trim())) h.classList.add('pdf-punctuated');
  }
  const moved = [];
  for (const ref of document.querySelectorAll('a.reference > span.std-numref')) {
    const target = document.getElementById(ref.parentElement.getAttribute('href').split('#').pop());
    const elsewhere = target && (!shown(target) || target.classList.contains('pdf-moved'));
    if (shown(ref) && target && target.tagName === 'FIGURE' && elsewhere) {
      ref.closest('p, li, td').before(target);
      target.classList.remove('pdf-moved');
      moved.push(target.id);
    }
  }
  return { moved };
}
"""

# The paper's links (see PAPER). Returns the links to a chapter it prints, now "Section N"
# (its number in the paper), the links made plain text, and the references left out.
PAPER_LINKS = """
() => {
  const shown = (el) => el.getClientRects().length > 0;
  // a link to a chapter that the paper prints names the chapter by its section number there
  // ("(Section 2)", not "(Method)"); a link to what only the book prints (a chapter beyond the
  // paper) is not a link of the paper: a chapter's title becomes "the book's chapter 'Title'";
  // other words ("scenario") stay plain text
  const bookOnly = [];
  const sections = [];
  for (const a of document.querySelectorAll('a[href^="#"]')) {
    let target = document.getElementById(decodeURIComponent(a.getAttribute('href').slice(1)));
    if (target && target.id.startsWith('document-')) target = target.nextElementSibling;  // a chapter's mark
    if (!shown(a) || !target || a.closest('.citation')) continue;
    const text = a.textContent.trim();
    const chapterTitle = a.querySelector('span.doc') && /^[A-Z]/.test(text);
    if (shown(target)) {
      const number = target.classList.contains('pdf-chapter') && chapterTitle
          && target.querySelector(':scope > h1 .pdf-paper-number, :scope > h2 .pdf-paper-number');
      if (number) {
        a.textContent = `Section ${number.textContent.trim()}`;
        sections.push(text);
      }
      continue;
    }
    a.removeAttribute('href');
    if (chapterTitle) a.textContent = `the book\u2019s chapter \u201c${text}\u201d`;
    bookOnly.push(text);
  }
  const cited = new Set([...document.querySelectorAll('a[href*="#"]')].filter(shown)
      .map((a) => a.getAttribute('href').split('#').pop()));
  const uncited = [];
  for (const entry of document.querySelectorAll('div.citation')) {
    if (!cited.has(entry.id)) {
      entry.classList.add('pdf-uncited');
      uncited.push(entry.querySelector('.label') ? entry.querySelector('.label').textContent : entry.id);
    }
  }
  return { uncited, bookOnly, sections };
}
"""


# A figure moved by blocks of the text: later, after the next siblings that are blocks of text (a
# paragraph, a list, an equation, a table), not a heading or another figure (the figures keep their
# order; the tables are numbered on their own), or at the end of its section after the next
# section's heading and first block, within its chapter; if it cannot go later (it ends its
# chapter), earlier, before the blocks of text before it. Later, it passes as many blocks as fill
# ``room``, the space (CSS px) left blank at the foot of the page before it; earlier, as many as it
# takes for it to fit there, its height less ``room`` (the page is laid out at the width of the text
# block, so the heights are nearly those printed; the next print tells). Returns "later",
# "earlier" or "" (not moved). Called with the figure's number as printed ("Fig. 4"), whether it has
# been moved earlier before (then it goes on that way), and ``room``.
MOVE = """
([number, back, room]) => {
  const shown = (el) => el.getClientRects().length > 0 && !(el.id || '').startsWith('document-');
  const step = (el, way) => { let n = el[way]; while (n && !shown(n)) n = n[way]; return n; };
  const fixed = 'section, figure, h1, h2, h3, h4, h5, h6, .pdf-part, .pdf-contents';
  const text = (el) => el && !el.matches(fixed) && !el.querySelector(fixed);
  const height = (el) => el.getBoundingClientRect().height;
  const span = [...document.querySelectorAll('figure span.caption-number')]
      .find((s) => shown(s) && s.textContent.trim() === number);
  if (!span) return '';
  const figure = span.closest('figure');
  let after = step(figure, 'nextElementSibling');
  for (let up = figure.parentElement; !after && up && up.tagName === 'SECTION' && !up.classList.contains('pdf-chapter');
       up = up.parentElement) {
    after = step(up, 'nextElementSibling');
  }
  if (after && after.tagName === 'SECTION' && !after.classList.contains('pdf-chapter')) {
    const heading = [...after.children].find(shown);
    after = heading && /^H[1-6]$/.test(heading.tagName) ? step(heading, 'nextElementSibling') : null;
  }
  if (text(after) && !back) {
    let filled = height(after);
    for (let next = step(after, 'nextElementSibling'); text(next) && filled < room;
         next = step(next, 'nextElementSibling')) {
      after = next;
      filled += height(next);
    }
    after.after(figure);
    return 'later';
  }
  let before = step(figure, 'previousElementSibling');
  if (!text(before)) return '';
  let passed = height(before);
  for (let next = step(before, 'previousElementSibling'); text(next) && passed + room < height(figure);
       next = step(next, 'previousElementSibling')) {
    before = next;
    passed += height(next);
  }
  before.before(figure);
  return 'earlier';
}
"""

# A chapter set tighter, at a level (1, 2: pdf_book.css's .pdf-tight-1, .pdf-tight-2): its lines,
# paragraphs and equations closer; at level 0, as the rest. Called with the chapter's page class
# (pdf-page-N) and the level.
TIGHTEN = """
([chapter, level]) => {
  const section = document.querySelector(`section.${chapter}`);
  if (!section) return false;
  section.classList.remove('pdf-tight-1', 'pdf-tight-2');
  if (level) section.classList.add(`pdf-tight-${level}`);
  return true;
}
"""

# The text block of pdf_book.css's A4 page: the margins above and below it and its width, in mm.
PAGE_HEIGHT, TOP, BOTTOM, TEXT_WIDTH = 297.0, 24.0, 22.0, 130.0
PAPER_TEXT_WIDTH = 210.0 - 2 * 47.0  # paper.pdf's (pdf_book.css: @page pdf-paper)
PX = 96 / 25.4  # CSS px per mm
# The most of a page's text block that may stay blank below its last line, and the least of it
# that the last page of a chapter (before a chapter that opens a page) holds, about eight lines
# (tests/test_pdf.py); a chapter whose last page holds less than SHORT is set tighter if it may
# then end a page earlier (lay_out).
BLANK, FLOOR, SHORT = 0.3, 1 / 6, 1 / 3
# A line of text reaches a little below its ink (the box of its descenders): the printer, which
# measures the lines (filled), asks this much more of a page than the test, which measures the ink.
MARGIN = 0.012  # the most seen: 0.011 of the block
# The levels of tightness a chapter whose last page is short may be set at (TIGHTEN), and the most
# of its length that it is tried for (the tightest level saved 7 % of the derivation, with its many
# equations, 4 % of the scenario's page, mostly a table, and not 9 % of the absorber test, whose
# Figure 3 takes two thirds of a page).
TIGHT_LEVELS, SQUEEZE = 2, 0.08


def filled(pdf):
    """How far down the text block of each page of ``pdf`` its last line of text is, as a fraction
    of the block (pdftotext -bbox-layout, from poppler-utils: a seventh of the time of rendering
    the pages). A figure ends with its caption, so a page's last ink (tests/test_pdf.py measures
    it) is a line of text, within its descent (MARGIN)."""
    import html

    tool = shutil.which("pdftotext")
    if tool is None:
        raise PrintError("pdftotext not found: install Debian's poppler-utils (apt-get install poppler-utils)")
    done = subprocess.run([tool, "-bbox-layout", str(pdf), "-"], capture_output=True, text=True)
    if done.returncode != 0:
        raise PrintError(f"pdftotext could not read {pdf}: {done.stderr.strip()}")
    out = []
    for height, page in re.findall(r'<page width="[\d.]+" height="([\d.]+)">(.*?)</page>', done.stdout, flags=re.S):
        mm = float(height) / PAGE_HEIGHT  # points per mm
        top, bottom = TOP * mm, float(height) - BOTTOM * mm
        lines = [
            float(y1)
            for y0, y1, words in re.findall(
                r'<line xMin="[\d.]+" yMin="([\d.]+)" xMax="[\d.]+" yMax="([\d.]+)">(.*?)</line>', page, flags=re.S
            )
            if top <= float(y0) and float(y1) <= bottom + 1 and html.unescape(re.sub(r"<[^>]+>", "", words)).strip()
        ]
        out.append((max(lines) - top) / (bottom - top) if lines else 0.0)
    return out


class Layout:
    """What :func:`lay_out` did: the figures moved, the chapters set tighter, the pages still too
    blank (none should be), the chapters' last pages still too short (none should be), the page
    on which each chapter starts, and how many times the page was printed."""

    def __init__(self):
        self.moved, self.tightened, self.blank, self.short, self.starts, self.prints = [], {}, [], [], [], 0
        self.given_up = set()  # the chapters that the tightest level did not end a page earlier


def lay_out(page, partial, headings=(), rounds=6):
    """Print the page to ``partial`` until it is laid out, and return the :class:`Layout`.

    1. No page is more than ``BLANK`` blank because the figure that opens the next page did not
       fit on it: such a figure is moved after the blocks of text that follow it (MOVE), which
       then fill the page, as a typesetter floats a figure, or, at the end of a chapter, before the
       blocks before it. The last page and a page before a chapter (one of ``headings``, which
       open a page) may end early, but
    2. the last page of a chapter (not the contents') holds at least ``FLOOR`` of the text block:
       a chapter that would end with a few lines on a page of their own (its last page less than
       ``SHORT`` full) is set tighter (TIGHTEN), level by level, until it ends a page earlier (a
       chapter that opens a page ends one, as its running head is its page's name: a later
       chapter's layout does not depend on it).
    3. The table of contents (if ``headings``) gives the page on which each chapter starts: the
       numbers of a print are filled in (FILL) for the next, and a print whose numbers are its own
       ends the layout; a number has a box of its own width, so filling it in moves nothing.

    The moves, the tightening and the numbers of one print are made together, for the next: the
    page is printed twice when nothing moves, and once more for each round of changes. (It was
    printed once a block a figure moved, and once more for the contents: seven times where four do.)
    """
    done, contents = Layout(), None
    chapters = (
        page.evaluate(
            "() => [...document.querySelectorAll('section.pdf-chapter')].map(s => "
            "[...s.classList].find(c => /^pdf-page-\\d+$/.test(c)))"
        )
        if headings
        else []
    )
    printed = None  # the numbers in the contents of the last print
    for _ in range(rounds):
        _print(page, partial)
        done.prints, printed = done.prints + 1, contents
        texts = pages_text(partial)[:-1]
        done.starts = start_pages(texts, headings) if headings else []
        opening = {p for p in done.starts if p is not None}  # the pages a chapter opens, from 1
        changes, done.blank, done.short = 0, [], []
        for i, fill in enumerate(filled(partial)[:-1]):  # page i + 1; the last page may end early
            if i + 2 in opening:  # the last page of a chapter, or of the contents (which may end early)
                # the chapter that ends on the page
                chapter = max((n for n, p in enumerate(done.starts) if p is not None and p <= i + 1), default=None)
                if chapter is None or fill >= SHORT + MARGIN:
                    continue
                if fill < FLOOR + MARGIN:
                    done.short.append(i + 1)
                pages = i + 2 - done.starts[chapter]  # the chapter's pages
                if chapter < len(chapters) and _tighten(page, done, headings[chapter], chapters[chapter], pages, fill):
                    changes += 1
                continue
            if fill >= 1 - BLANK + MARGIN:
                continue
            done.blank.append(i + 1)
            figures = [line.split(" ", 2)[:2] for line in texts[i + 1].splitlines() if line.startswith("Fig. ")]
            numbers = [" ".join(f) for f in figures if len(f) == 2 and f[1].isdigit()]
            room = (1 - fill) * (PAGE_HEIGHT - TOP - BOTTOM) * PX
            way = page.evaluate(MOVE, [numbers[0], f"{numbers[0]} earlier" in done.moved, room]) if numbers else ""
            if way:
                done.moved.append(f"{numbers[0]} {way}")
                changes += 1
        if headings and done.starts != contents:  # the contents of the next print: this one's numbers
            page.evaluate(FILL, done.starts)
            contents = done.starts
            changes += 1
        if not changes:
            break
    if headings and done.starts != printed:
        raise PrintError(f"the contents of the PDF give the pages {printed}, the chapters start on {done.starts}")
    return done


def _tighten(page, done, heading, chapter, pages, fill):
    """Set the chapter ``heading`` (of page class ``chapter``), whose last of ``pages`` pages is
    ``fill`` full, a level tighter if that may end it a page earlier: if it is no more than
    ``SQUEEZE`` of its length. A chapter that the tightest level did not end a page earlier is set
    as it was (tighter, its last page would be shorter still). Returns whether anything changed."""
    level = done.tightened.get(heading, 0)
    if level == 0 and (heading in done.given_up or pages < 2 or fill / (pages - 1 + fill) > SQUEEZE):
        return False
    if level < TIGHT_LEVELS:
        done.tightened[heading] = level + 1
    else:
        done.tightened.pop(heading, None)
        done.given_up.add(heading)
        if level == 0:  # no level to try
            return False
    return page.evaluate(TIGHTEN, [chapter, done.tightened.get(heading, 0)])


def _layout_state(layout):
    return {
        "floated": layout.moved,
        "tightened": [f"{heading} (level {level})" for heading, level in layout.tightened.items()],
        "blank": layout.blank,
        "short": layout.short,
        "prints": layout.prints,
    }


def print_pdf(page_path, pdf_path, browser=None, paper_path=None):
    """Print the HTML file ``page_path`` to ``pdf_path``; returns the page state.

    ``browser``: a playwright Chromium to print with (one is launched, and closed, without it).
    ``paper_path``: where to print the paper-length version too (the page with ``html.paper``).
    """
    if browser is None:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            browser = launch(p)
            try:
                return print_pdf(page_path, pdf_path, browser, paper_path)
            finally:
                browser.close()

    page_path, pdf_path = pathlib.Path(page_path).resolve(), pathlib.Path(pdf_path)
    if not page_path.exists():
        raise PrintError(f"{page_path} does not exist: build it first (make pdf)")
    outside, failed, errors = [], [], []

    def route(request_route):
        url = request_route.request.url
        if url.startswith(("file://", "data:", "blob:", "about:")):
            request_route.continue_()
        else:
            outside.append(url)
            request_route.abort()

    # laid out at the width of the printed text block, so that the heights MOVE reads are nearly
    # those printed (the print itself is laid out on its pages whatever the window)
    context = browser.new_context(
        service_workers="block", viewport={"width": round(TEXT_WIDTH * PX), "height": round(PAGE_HEIGHT * PX)}
    )
    try:
        context.route("**/*", route)
        page = context.new_page()
        # the single page is large (every chapter, 400+ formulas): on a loaded machine it takes
        # longer to load and lay out than playwright's default 30 s
        page.set_default_timeout(300_000)
        page.on("pageerror", lambda err: errors.append(str(err)))
        page.on("requestfailed", lambda req: failed.append(req.url) if req.url.startswith("file://") else None)
        page.emulate_media(media="print")
        page.goto(page_path.as_uri(), wait_until="load")
        page.wait_for_load_state("networkidle")
        page.evaluate(UNFOLD)  # before the checks: what the dropdowns hold is printed too
        joins = page.evaluate(JOIN)
        links = page.evaluate(LINKS)
        state = page.evaluate(STATE, INTERACTIVE)
        state["links"] = links
        state["joins"] = joins
        found = problems(state)
        if outside:
            found.append(f"requests outside file:// (refused): {outside[:5]}")
        if failed:
            found.append(f"files that failed to load: {failed[:5]}")
        if errors:
            found.append(f"page errors: {errors[:5]}")
        if found:
            raise PrintError(f"{page_path}: " + "; ".join(found))
        pdf_path.parent.mkdir(parents=True, exist_ok=True)
        partial = pdf_path.with_suffix(".partial.pdf")
        state["book"] = {"moved": page.evaluate(BOOK)}
        found = unnumbered(page.evaluate(NUMBERED), pdf_path.name)
        if found:
            raise PrintError(f"{page_path}: " + "; ".join(found))
        headings = page.evaluate(CONTENTS)
        layout = lay_out(page, partial, headings)
        state["book"].update(_layout_state(layout))
        if headings:  # the table of contents: where each chapter starts
            state["contents"] = dict(zip(headings, layout.starts, strict=True))
        partial.replace(pdf_path)  # a killed run leaves no half-written book.pdf
        if paper_path is not None:  # the same page, with the paper-length version's style
            paper_path = pathlib.Path(paper_path)
            state["paper"] = {**page.evaluate(PAPER), **page.evaluate(NUMBER), **page.evaluate(PAPER_LINKS)}
            if state["paper"]["elsewhere"]:
                raise PrintError(
                    f"{page_path}: paper.pdf refers to what it does not print: {state['paper']['elsewhere']}"
                )
            found = unnumbered(page.evaluate(NUMBERED), paper_path.name)
            if found:
                raise PrintError(f"{page_path}: " + "; ".join(found))
            partial = paper_path.with_suffix(".partial.pdf")
            page.set_viewport_size({"width": round(PAPER_TEXT_WIDTH * PX), "height": round(PAGE_HEIGHT * PX)})
            state["paper"].update(_layout_state(lay_out(page, partial)))
            partial.replace(paper_path)
    finally:
        context.close()
    return state


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("page", help="the single-page book, _build/singlehtml/book.html")
    parser.add_argument("pdf", help="the PDF to write, _build/pdf/book.pdf")
    parser.add_argument("--paper", help="the paper-length version to write too, _build/pdf/paper.pdf")
    args = parser.parse_args(argv)
    try:
        state = print_pdf(args.page, args.pdf, paper_path=args.paper)
    except PrintError as err:
        sys.exit(f"pdf_print: {err}")
    print(f"{args.pdf}: {state['images']} images, {state['math']} formulas typeset")
    for name in ("book", "paper"):
        if state.get(name, {}).get("floated"):
            print(f"pdf_print: {name}: figures moved to fill a page: {', '.join(state[name]['floated'])}")
        if state.get(name, {}).get("tightened"):
            print(f"pdf_print: {name}: set tighter to end a page earlier: {', '.join(state[name]['tightened'])}")
        if state.get(name, {}).get("blank"):  # tests/test_pdf.py fails on it
            print(f"pdf_print: warning: {name}: pages more than {BLANK:.0%} blank: {state[name]['blank']}")
        if state.get(name, {}).get("short"):  # tests/test_pdf.py fails on it
            print(
                f"pdf_print: warning: {name}: last pages of chapters less than {FLOOR:.0%} full: {state[name]['short']}"
            )
        if name in state:
            print(f"pdf_print: {name}: printed {state[name]['prints']} times")
    missing = [heading for heading, page in state.get("contents", {}).items() if page is None]
    if missing:  # tests/test_pdf.py fails on it
        print(f"pdf_print: warning: chapters not found in the PDF for its contents: {missing}")
    if state["leftover"]:  # a defect of a page, not of the printing: tests/test_pdf.py fails on it
        print(f"pdf_print: warning: {state['leftover']} TeX delimiters or dollar signs left in the text")


if __name__ == "__main__":
    main()
