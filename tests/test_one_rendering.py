"""One rendering per quantity: a key quantity reads the same on every page, in the HTML and the PDF.

Each chapter's results are computed here on the committed data (``suspension.chapters``), and
every key quantity among them (``suspension.quantities``) is written in every way the book could
have written it: with more or fewer decimals, or in the other unit of a length (2.03 m for
2032 mm). The text a reader reads, the pages of the HTML book (code left out) and the PDF, must
hold none of those other renderings. A rendering of fewer than three significant digits is
sought only with its unit, since such short numbers also stand for other things.
"""

import dataclasses
import importlib
import pathlib
import re
import shutil
import subprocess

from suspension import inputs, quantities

from . import reads_the_build
from .test_end_to_end import _Page

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
PDF = ROOT / "_build" / "pdf" / "book.pdf"
CHAPTERS = sorted(
    p.stem for p in (ROOT / "suspension" / "chapters").glob("*.py") if p.stem not in ("__init__", "bench")
)
MINUS = quantities.MINUS


def key_values():
    """Every key quantity of every chapter's results on the committed data: (glue name, value)."""
    environ = {}
    out = {}
    for name in CHAPTERS:
        module = importlib.import_module(f"suspension.chapters.{name}")
        results = module.results(inputs.current(environ))
        for field in dataclasses.fields(results):
            value = getattr(results, field.name)
            items = value.items() if isinstance(value, dict) else [(None, value)]
            for key, item in items:
                if isinstance(item, bool) or not isinstance(item, int | float):
                    continue
                glue = (
                    field.name
                    if key is None
                    else f"{field.name}_{'_'.join(map(str, key)) if isinstance(key, tuple) else key}"
                )
                try:
                    quantities.get(glue)
                except KeyError:
                    continue
                out[glue] = float(item)
    return out


def _significant(text):
    digits = re.sub(r"\D", "", text).lstrip("0")
    return len(digits)


def _printed_by_the_paper():
    """The numbers the paper prints (its claims' values and constants): quoted as printed, not renderings."""
    from suspension import claims, paper

    printed = {v.lstrip("-") for claim in claims.claims() for v in claim.values}
    return printed | {f"{v:g}" for v in (paper.K, paper.C, paper.X0, paper.SPRING_TEST_MAX_LOAD, *paper.FIG4_MASSES)}


PRINTED = _printed_by_the_paper()

#: The quantities that are a column of a table of masses, written to one precision (issue 23: a
#: damping ratio of 0.25 among 3-decimal ones): a value of another quantity of their symbol (the
#: input zeta = 0.25 in a column of damping ratios) or of their family (sag_fig5 among the sags)
#: stands in them to the column's digits, as the column writes it.
COLUMNS = ("zeta_fit", "zeta_paper", "zeta_table", "sag")


def _as_its_columns_write_it(name, value):
    q = quantities.get(name)
    columns = [quantities.QUANTITIES[key] for key in COLUMNS]
    return {
        column.number(value)
        for column in columns
        if (q.symbol and (column.symbol, column.unit) == (q.symbol, q.unit)) or name.startswith(column.key + "_")
    }


def other_renderings(name, value):
    """The renderings of ``value`` that the book does not use: (text, needs its unit, unit).

    Only renderings of three significant digits or more are sought (a shorter number stands for
    too many things), those of three with their unit, and four for a number without one; a count
    is not sought with decimals, nor a whole number with decimals (1.000), and a number the paper
    prints is its own.
    """
    q = quantities.get(name)
    chosen = q.number(value)
    shown = value * q.scale
    found = set()
    count = q.decimals == 0 and float(shown).is_integer()
    in_columns = _as_its_columns_write_it(name, value)
    for decimals in range(0, 1 if count else 7):
        text = f"{shown:.{decimals}f}".replace("-", MINUS)
        digits = _significant(text)
        whole = decimals > 0 and float(text.replace(MINUS, "-")).is_integer()  # 1.000 stands for exactly 1
        enough = digits >= (3 if q.unit else 4)  # a number without a unit needs more digits to be this one
        if text != chosen and enough and not whole and text.lstrip(MINUS) not in PRINTED and text not in in_columns:
            found.add((text, digits < 4, q.unit))
    if q.unit == "mm":  # the same length in metres
        for decimals in range(2, 5):
            text = f"{value:.{decimals}f}".replace("-", MINUS)
            if _significant(text) >= 3:
                found.add((text, True, "m"))
    return sorted(found)


def _pattern(text, with_unit, unit):
    number = re.escape(text).replace(MINUS, f"[{MINUS}-]")
    tail = rf"\s*{re.escape(unit)}(?![\w/])" if with_unit and unit else r"(?![\w]|[.,]\d)"
    return re.compile(rf"(?<![\d.,{MINUS}-]){number}{tail}")


class _Cells(_Page):
    """The text a reader reads, with a space between table cells and between blocks, maths left out.

    An equation that sympy typesets (the exact solutions of the derivation and the errata) writes
    its coefficients to the digits of its own printing, said in the text beside it; the prose,
    the tables and the legends are what must agree.
    """

    _BLOCKS = ("td", "th", "p", "li", "div", "tr", "h1", "h2", "h3", "dd", "dt", "figcaption")

    def __init__(self):
        super().__init__()
        self._math = []  # the open elements, True for those of mathematics

    def handle_starttag(self, tag, attrs):
        super().handle_starttag(tag, attrs)
        if tag not in ("br", "img", "hr", "input", "meta", "link"):
            classes = (dict(attrs).get("class") or "").split()
            self._math.append("math" in classes or bool(self._math and self._math[-1]))

    def handle_endtag(self, tag):
        super().handle_endtag(tag)
        if tag not in ("br", "img", "hr", "input", "meta", "link") and self._math:
            self._math.pop()
        if tag in self._BLOCKS:
            self.text.append(" ")

    def handle_data(self, data):
        if not (self._math and self._math[-1]):
            super().handle_data(data)


def _texts():
    texts = {}
    for path in sorted([*(HTML / "book").glob("*.html"), *(HTML / "notebooks").glob("*.html")]):
        parsed = _Cells()
        parsed.feed(path.read_text())
        texts[path.relative_to(HTML).as_posix()] = re.sub(r"\s+", " ", "".join(parsed.text))
    if PDF.exists() and shutil.which("pdftotext"):
        pdf = subprocess.run(["pdftotext", "-layout", str(PDF), "-"], capture_output=True, text=True).stdout
        # "The file as read" (a web page's dropdown) lists the bench file's rows as the file gives
        # them: data, not a quantity of the book. In the HTML pages a minus sign keeps its number
        # (−1.2020 is not 1.2020); pdftotext sets it apart in a table's right-aligned column.
        texts["book.pdf"] = re.sub(r"\nThe file as read\n.*?(?=\n\s*\d+\.\d+ +[A-Z])", "\n", pdf, flags=re.S)
    return texts


def test_other_renderings_are_those_a_reader_would_take_for_the_same_quantity():
    others = {text for text, _, _ in other_renderings("c_fit", 697.77123)}
    assert {"698", "697.77", "697.771"} <= others and "697.8" not in others
    assert ("2.03", True, "m") in other_renderings("sag_fig5", 2.0321)
    assert _pattern("697.77", False, "N s/m").search("c = 697.77 N s/m")
    assert not _pattern("697.77", False, "N s/m").search("c = 1697.771")
    assert not _pattern("2.03", True, "m").search("2.03 mm") and _pattern("2.03", True, "m").search("2.03 m,")
    # the input zeta = 0.25 in the paper's column of damping ratios, but not to another precision
    zeta = {text for text, _, _ in other_renderings("zeta_fig5", 0.25)}
    assert "0.250" not in zeta and "0.2500" in zeta and "0.25000" in zeta
    sag = {text for text, _, _ in other_renderings("sag_640_paper", 2.047748)}
    assert "2047.7" not in sag and "2047.75" in sag
    assert "3066" in {text for text, _, _ in other_renderings("k_fit", 3065.8)}  # no column of spring rates


@reads_the_build(HTML / "index.html")
def test_no_key_quantity_is_written_two_ways():
    values = key_values()
    assert len(values) > 50
    texts = _texts()
    found = []
    for name, value in values.items():
        for text, with_unit, unit in other_renderings(name, value):
            pattern = _pattern(text, with_unit, unit)
            digits = text.lstrip(MINUS)  # in every match: a page without it is not searched
            for where, body in texts.items():
                for match in pattern.finditer(body) if digits in body else ():
                    context = body[max(0, match.start() - 40) : match.end() + 20].replace("\n", " ")
                    found.append(f"{where}: {name} = {quantities.text(name, value)} written {text!r}: ...{context}...")
    assert not found, "\n".join(found[:40])
