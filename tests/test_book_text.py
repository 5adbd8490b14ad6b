"""The book is written in words: thin notebooks, one folding rule, and nothing pasted is a sentence.

A chapter's computation lives in ``suspension.chapters``; its notebook reads the inputs, calls it,
pastes numbers and short phrases into its Markdown and draws its figures. These tests read the
committed notebooks (their sources and stored outputs) and fail on a notebook that is written in
code again.
"""

import json
import pathlib
import re

import pytest

from suspension import report

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
IDS = [p.stem for p in NOTEBOOKS]
GLUE_TEXT = "application/papermill.record/text/plain"
#: The most lines a code cell, and a whole notebook, may have.
CELL_LINES, NOTEBOOK_LINES = 30, 120


def _cells(path, kind):
    return [c for c in json.loads(path.read_text())["cells"] if c["cell_type"] == kind]


def _source(cell):
    return "".join(cell["source"])


def _pasted(path):
    """Every pasted value of a notebook's stored outputs: name -> its text."""
    out = {}
    for cell in _cells(path, "code"):
        for output in cell.get("outputs", []):
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if name is not None:
                out[name] = output["data"]
    return out


def problems(path):
    """Why a notebook breaks the rules (empty if it keeps them)."""
    found = []
    cells = json.loads(path.read_text())["cells"]
    # the first cell, removed from the page, checks for the project (tests/test_reader.py)
    check = cells[0] if cells[0].get("id") == "project-check" else None
    code = [c for c in _cells(path, "code") if c is not check and c != check]
    total = 0
    for cell in code:
        lines = len(_source(cell).splitlines())
        total += lines
        if lines > CELL_LINES:
            found.append(f"{cell['id']}: {lines} lines, more than {CELL_LINES}")
        tags = cell.get("metadata", {}).get("tags", [])
        if "hide-input" not in tags:
            found.append(f"{cell['id']}: its code is not folded (tag hide-input)")
        if "remove-cell" in tags:
            found.append(f"{cell['id']}: a cell removed from the page (remove-cell)")
    if total > NOTEBOOK_LINES:
        found.append(f"{total} lines of code, more than {NOTEBOOK_LINES}")
    for name, data in _pasted(path).items():
        text = data.get(GLUE_TEXT, "")
        if any(key.endswith(("image/svg+xml", "image/png", "text/html")) for key in data):
            continue  # a figure or a table
        if any(key.endswith("text/markdown") for key in data):
            found.append(f"pasted {name!r} is Markdown: paste plain text for {{glue:text}}")
        words = len(text.split())
        if words > report.MAX_WORDS and not name.endswith(report.NAME_KEYS):
            found.append(f"pasted {name!r} has {words} words, a sentence: {text[:60]!r}")
    for cell in _cells(path, "markdown"):
        for ref in re.findall(r"\{glue:text\}`([^`]+)`", _source(cell)):
            if re.search(r":[^:]*[a-z%]$", ref.split("::")[-1]) and not ref.endswith("::"):
                found.append(f"{cell['id']}: {{glue:text}}`{ref}` formats a number the package renders")
        if "{glue:md}" in _source(cell):
            found.append(f"{cell['id']}: {{glue:md}} pastes Markdown, not a number or a phrase")
    return found


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_the_notebook_is_thin_folded_and_pastes_no_sentence(path):
    assert problems(path) == []


def test_the_rules_catch_a_notebook_written_in_code(tmp_path):
    nb = json.loads((ROOT / "notebooks" / "spring_test.ipynb").read_text())
    code = next(c for c in nb["cells"] if c["cell_type"] == "code" and c["id"] != "project-check")
    code["source"] = ["x = 1\n"] * 31
    code["metadata"] = {"tags": ["remove-cell"]}
    pasted = next(
        o
        for c in nb["cells"]
        if c["cell_type"] == "code"
        for o in c["outputs"]
        if o["metadata"].get("scrapbook", {}).get("name") == "k_paper_where"
    )
    pasted["data"][GLUE_TEXT] = "The paper's k = 3065 N/m lies inside the 95 % confidence interval of the fit."
    markdown = next(c for c in nb["cells"] if c["cell_type"] == "markdown")
    markdown["source"] = ["k = {glue:text}`k_fit:.1f` and {glue:md}`k_text:myst`\n"]
    path = tmp_path / "spring_test.ipynb"
    path.write_text(json.dumps(nb))
    found = "\n".join(problems(path))
    for expected in ("31 lines", "not folded", "remove-cell", "16 words, a sentence", "formats a number", "glue:md"):
        assert expected in found


def test_no_notebook_uses_the_old_prose_helpers():
    for path in NOTEBOOKS:
        for cell in _cells(path, "code"):
            assert not re.search(r"glue_prose|report\.glue\(|Prose\(", _source(cell)), f"{path.name}: {cell['id']}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_figures_and_mathematics_are_stored_as_vectors_and_text(path):
    """No output is a PNG (sympy's equations are LaTeX, the figures SVG), but for the home page's
    figure (suspension.report.Raster), which is pasted with its alt text."""
    for cell in _cells(path, "code"):
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if not any(key.endswith("image/png") for key in data):
                continue
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            assert name is not None, f"{path.name}, {cell['id']}: a PNG output"
            alt = data.get(GLUE_TEXT, "")
            assert alt.endswith(".") and len(alt.split()) >= 5, f"{path.name}: pasted PNG {name!r} without alt text"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_no_line_of_code_is_wider_than_the_books_code_column(path):
    """80 characters fit the code column at 1280 px (notebooks/ruff.toml); a longer line is cut off."""
    wide = [line for cell in _cells(path, "code") for line in _source(cell).splitlines() if len(line) > 80]
    assert wide == []


#: A figure directive of MyST: its options (":name: ...") and then its caption, to the closing fence.
FIGURE = re.compile(r"^(`{3,})\{(?:glue:)?figure\}[^\n]*\n((?::[^\n]*\n)*)(.*?)^\1\s*$", re.M | re.S)
#: Where a sentence ends: a stop before a capital, not the stop of an abbreviation ("Fig. 4", "Sec. 3").
SENTENCE_END = re.compile(r"(?<!\bFig)(?<!\bSec)(?<!\be\.g)(?<!\bi\.e)[.!?](?=\s+[A-Z(])")


def _figure_blocks(text):
    """Each figure of a page's Markdown: its name and its caption on one line."""
    for match in FIGURE.finditer(text):
        name = re.search(r":name: *(\S+)", match[2])
        yield name[1] if name else "?", " ".join(match[3].split())


def _captions():
    sources = [(p.stem, "\n".join(_source(c) for c in _cells(p, "markdown"))) for p in NOTEBOOKS]
    sources += [(p.stem, p.read_text()) for p in sorted((ROOT / "book").glob("*.md"))]
    return [(page, name, caption) for page, text in sources for name, caption in _figure_blocks(text)]


def test_the_caption_pattern_counts_sentences_and_reads_a_figure():
    block = "```{glue:figure} fig-x\n:name: fig-x\n:alt: A line.\n\nFig. 2 and Sec. 3 first. Second one.\n```\n"
    ((name, caption),) = _figure_blocks(block)
    assert (name, caption) == ("fig-x", "Fig. 2 and Sec. 3 first. Second one.")
    assert len(SENTENCE_END.findall(caption)) + 1 == 2


@pytest.mark.parametrize(("page", "name", "caption"), _captions(), ids=[f"{p}:{n}" for p, n, _ in _captions()])
def test_a_caption_is_at_most_two_sentences_and_says_what_is_drawn(page, name, caption):
    """Issue 23: captions of at most two sentences; Figs. 4 and 5 said "(an input)" and "the fitted
    mass of the damping ratio of Figure 5", naming a figure by the figure itself."""
    assert caption, f"{page}: {name} has no caption"
    assert len(SENTENCE_END.findall(caption)) + 1 <= 2, caption
    assert "(an input)" not in caption and not re.search(r"\bof Figure \d", caption), caption
    # Fig. 4 said "open circles with the paper's, on the lines": a possessive without its noun
    assert not re.search(r"\bthe paper's[,.;)]", caption), caption


def test_every_figure_is_captioned_here():
    names = {name for _, name, _ in _captions()}
    assert {"fig-response", "fig-zeta", "fig-schematic"} <= names and len(names) >= 9, names


#: Words that name the software to a reader of the book: a module of the package, sympy's
#: function, the tests. A page says what was computed and how (method, tolerance, reference).
CODE_WORDS = re.compile(
    r"`suspension(\.\w+)*`|\bsuspension\.[a-z_]+|\bdsolve\b|\bthe tests\b|\ba test of the book\b"
    r"|\bthe book's code\b|\bin code\b|\bthe package\b"
)
#: The page about the build itself, which names the tools that ran it.
BUILD_PAGES = {"environment"}


def _prose():
    """Each page's Markdown (notebooks' Markdown cells and book/*.md), by page."""
    pages = {p.stem: "\n".join(_source(c) for c in _cells(p, "markdown")) for p in NOTEBOOKS}
    pages.update({p.stem: p.read_text() for p in sorted((ROOT / "book").glob("*.md")) if not p.stem.startswith("_")})
    return pages


def test_the_code_words_pattern_finds_a_module_a_function_and_the_tests():
    said = ["(`suspension.fit`)", "the tests check `x`", "sympy's `dsolve` and", "the book's code", "in code (sympy"]
    assert all(CODE_WORDS.search(text) for text in said)
    assert not CODE_WORDS.search("the spring test and the t-test; suspension of a motorcycle; a test of its shape")


@pytest.mark.parametrize("page", sorted(set(_prose()) - BUILD_PAGES))
def test_no_page_names_the_code_to_its_reader(page):
    """Issue 23: pages said `suspension.model`, "the tests check", "dsolve needs the regime"."""
    text = _prose()[page]
    found = [text[max(0, m.start() - 30) : m.end() + 20] for m in CODE_WORDS.finditer(text)]
    assert found == []
