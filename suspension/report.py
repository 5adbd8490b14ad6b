"""The book's side of the notebooks: paste results into the pages, typeset tables and warnings.

Only the book imports this module (it needs MyST-NB); the numerics of :mod:`suspension` do not.

A chapter pastes what its prose needs with :func:`paste` or, for a whole results dataclass of
:mod:`suspension.chapters`, :func:`paste_results`:

- a number is pasted as :mod:`suspension.quantities` writes it, with its unit, so that it reads
  the same on every page (``{glue:text}`k_fit``` gives "3065.8 N/m");
- a phrase (a verdict word, "inside" or "outside") is pasted as it is, and may have at most
  :data:`MAX_WORDS` words: a sentence is written in the Markdown, not pasted;
- a name the user supplies (:class:`suspension.chapters.bench.Name`) is pasted as it is, and
  ``{glue:text}`` shows it literally, whatever characters it holds;
- a figure or a table is glued as it is, for ``{glue:figure}`` and ``{glue}``.

What is pasted is stored in the notebook as text at the precision the book shows, so that
nbval, which compares it, gives the same on every machine.
"""

import dataclasses
import html as _html
import numbers
import re

import numpy as np

from . import inputs, quantities
from .chapters.bench import Name

__all__ = [
    "LONG_DETAIL",
    "MAX_WORDS",
    "NAME_KEYS",
    "Table",
    "Text",
    "Warnings",
    "paste",
    "paste_results",
    "rendered",
    "hold_formulas",
    "show_warnings",
    "typeset",
]

#: The most words a pasted phrase may have: a longer text is a sentence, and belongs in the Markdown.
MAX_WORDS = 12


class Text(str):
    """Pasted text: its plain-text form, which ``{glue:text}`` shows, gives back the text exactly.

    MyST-NB reads a pasted plain text as a Python literal where it can, to drop the quotes of a
    string: "0.24990" would be read as the number 0.2499 and shown without its last digit. So a
    text that reads as a literal is stored quoted, and MyST-NB's reading gives back the text;
    any other text (with a unit, or words) is stored as it is.

    Examples
    --------
    >>> Text("697.8 N s/m"), Text("0.24990"), Text("a 'quoted' name")
    (697.8 N s/m, '0.24990', a 'quoted' name)
    """

    __slots__ = ()

    def __repr__(self):
        import ast

        try:
            ast.literal_eval(str(self))
        except (SyntaxError, ValueError):  # what MyST-NB catches, keeping the text as it is
            return str(self)
        except Exception:  # MyST-NB would raise it too: "{[1]: 2}", an unhashable key
            pass
        return repr(str(self))


#: The endings of the glue names of user-supplied names (:class:`Name`), which have no word limit.
NAME_KEYS = inputs.NAME_KEYS


def _phrase(name, value):
    if isinstance(value, Name):
        if not name.endswith(NAME_KEYS):
            raise ValueError(f"{name}: a name the user supplies is pasted under a key ending in {NAME_KEYS}")
        return Text(value)
    words = len(str(value).split())
    if words > MAX_WORDS:
        raise ValueError(
            f"{name}: a pasted text has at most {MAX_WORDS} words, this one {words} ({value!r}); "
            "write the sentence in the Markdown and paste only its data-dependent words"
        )
    return Text(value)


def rendered(name, value):
    """What :func:`paste` pastes for ``value`` under ``name``: text for numbers and phrases, else ``value``.

    Parameters
    ----------
    name : str
        The glue name; for a number, a key (or a family's key) of :mod:`suspension.quantities`.
        A pair of numbers under ``<key>_ci`` (or ``<key>_ci_<case>``, an item of a dict of
        intervals) is an interval of the quantity ``<key>``.
    value : object
        A real number, a pair of numbers (an interval), a phrase, a :class:`Name`, or anything
        else (a figure, a table), which passes through.

    Returns
    -------
    object
        A :class:`Text`, or ``value``.

    Raises
    ------
    KeyError
        If a number's name is not a key quantity.
    ValueError
        If a phrase has more than :data:`MAX_WORDS` words, or a pair of numbers is not named as
        an interval.

    Examples
    --------
    >>> rendered("k_fit", 3065.7971), rendered("k_fit_ci", (3059.34, 3072.26)), rendered("k_bend", "no bend")
    (3065.8\xa0N/m, 3059.3 to 3072.3\xa0N/m, no bend)
    """
    if isinstance(value, str):
        return _phrase(name, value)
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return Text(quantities.text(name, value))
    if _interval(value):
        if name.endswith("_ci"):
            return Text(quantities.interval(name.removesuffix("_ci"), *value))
        if "_ci_" in name:  # an item of a dict of intervals: <key>_ci_<case>
            return Text(quantities.interval(name.partition("_ci_")[0], *value))
        raise ValueError(
            f"{name}: a pair of numbers is pasted as an interval, under a name ending in '_ci' "
            "or holding '_ci_' before its case, so that it is written at the precision the book shows"
        )
    return value


def paste(name, value):  # numpydoc ignore=EX01
    """Glue ``value`` under ``name`` for ``{glue:text}`` (or ``{glue:figure}``), without displaying it.

    Parameters
    ----------
    name : str
        The key in the book.
    value : object
        As for :func:`rendered`.
    """
    _glue(name, rendered(name, value))


#: The prefix MyST-NB gives a glued value's MIME types (``myst_nb.ext.glue.GLUE_PREFIX``).
GLUE_PREFIX = "application/papermill.record/"


def _glue(name, value):
    """Display ``value`` as ``myst_nb.glue(name, value, display=False)`` does: the same output.

    MyST-NB's module imports nbformat, whose schema checks import jsonschema with its format
    checkers, and one of them (rfc3987-syntax, which JupyterLab's dependencies bring) compiles
    its grammars on import: 1.8 s in each notebook's kernel, a third of a short notebook's
    execution. The output is checked against MyST-NB's own (tests/test_report.py).
    """
    from IPython.core.formatters import format_display_data
    from IPython.display import display

    bundle, metadata = format_display_data(value)
    metadata["scrapbook"] = {"name": name, "mime_prefix": GLUE_PREFIX}
    display({GLUE_PREFIX + k: v for k, v in bundle.items()}, raw=True, metadata=metadata)


def _interval(value):
    return isinstance(value, tuple) and len(value) == 2 and all(isinstance(v, numbers.Real) for v in value)


def _pasteable(value):
    if isinstance(value, str):
        return True
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return True
    return _interval(value)


def paste_results(results, prefix=""):  # numpydoc ignore=EX01
    """Paste every number, interval and phrase of a chapter's results, each under its field's name.

    A field holding a dict of numbers or phrases is pasted item by item, as
    ``<field>_<key>`` (``aw_shock_A``). Other fields (data frames, fits, ``None``) are not pasted.

    Parameters
    ----------
    results : dataclass instance
        A results dataclass of :mod:`suspension.chapters`.
    prefix : str, optional
        Put before every name.
    """
    for field in dataclasses.fields(results):
        value = getattr(results, field.name)
        if isinstance(value, dict):
            for key, item in value.items():
                if _pasteable(item):
                    suffix = "_".join(map(str, key)) if isinstance(key, tuple) else str(key)
                    paste(f"{prefix}{field.name}_{suffix}", item)
        elif _pasteable(value) and not (isinstance(value, tuple) and not field.name.endswith("_ci")):
            paste(prefix + field.name, value)


class Raster:
    """A figure as a PNG image only, with its alt text, for a page that shows another notebook's figure.

    MyST-NB shows a figure pasted from another notebook (``{glue}`` with ``:doc:``) only from a
    raster image, not from the SVG that the chapters show, and gives it no alt text: the home
    page's figure is pasted as this. Its plain-text form is its alt text, which the book's
    extension (``book/_ext/figures.py``) gives the image.

    Parameters
    ----------
    figure : suspension.plots.BookFigure
        The figure.
    alt : str
        What the figure shows, in a sentence.
    dpi : int, optional
        Dots per inch of the image: 144 is twice the figure's size on a page.

    Examples
    --------
    >>> from suspension.plots import BookFigure
    >>> shown = Raster(BookFigure(figsize=(2, 1)), "An empty figure.")
    >>> shown._repr_png_()[:4], shown
    (b'\\x89PNG', An empty figure.)
    """

    def __init__(self, figure, alt, dpi=144):
        self.png = figure.to_png(dpi)
        self.alt = str(alt)

    def _repr_png_(self):
        return self.png

    def __repr__(self):
        return self.alt


class Warnings:
    """Warnings about the data, shown as the book's warning boxes, their text escaped.

    Each warning is also written to the build log (:func:`suspension.inputs.warn`) when shown.

    Parameters
    ----------
    messages : iterable of str
        The warnings, in plain text.

    Examples
    --------
    >>> Warnings(["the file <x>.csv: k is 20 N/m"])._repr_html_()[:40]
    '<div class="admonition warning"><p class'
    """

    def __init__(self, messages):
        self.messages = [str(m) for m in messages]

    def __repr__(self):
        return "\n".join(f"WARNING: {m}" for m in self.messages)

    def _repr_html_(self):
        return "".join(
            f'<div class="admonition warning"><p class="admonition-title">Warning</p><p>{_html.escape(m)}</p></div>'
            for m in self.messages
        )


def show_warnings(messages):  # numpydoc ignore=EX01
    """Display the data's warnings in the page and write each to the build log.

    Parameters
    ----------
    messages : iterable of str
        The warnings.
    """
    from IPython.display import display

    from . import inputs

    messages = [inputs.warn(m) for m in messages]
    if messages:
        display(Warnings(messages))


# --- tables ---------------------------------------------------------------------------------

_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
_GREEK = {"zeta": "ζ", "lambda": "λ", "omega": "ω", "pi": "π"}
_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def typeset(text, html=True):
    """ASCII maths of the package's prose as Unicode, with HTML super- and subscripts.

    Greek names become letters, ``sqrt(`` a radical, digit subscripts Unicode subscripts, a
    minus before a number the minus sign, ``^2`` a superscript; ``e^{...}`` and letter
    subscripts such as ``omega_d`` become ``<sup>``/``<sub>`` (kept as ``^{...}``/``_d`` with
    ``html=False``). Text that is HTML is escaped first; in HTML a typed number is held to its
    unit by a no-break space (:func:`suspension.quantities.hold_units`). Straight quotes of
    prose become typographic ones (:func:`suspension.quantities.apostrophes`): "the paper’s".

    Parameters
    ----------
    text : str
        The text, with the package's ASCII maths.
    html : bool, default True
        Escape the text and write super- and subscripts as HTML; else plain Unicode text.

    Returns
    -------
    str
        The typeset text.

    Examples
    --------
    >>> typeset("zeta = 0.25 gives lambda_1 = -5.84 and c = 2 sqrt(mk)", html=False)
    'ζ = 0.25 gives λ₁ = −5.84 and c = 2 √(mk)'
    >>> typeset("x(t) = A(e^{-5.84t} + e^{-17.49t})")
    'x(t)\xa0=\xa0A(e<sup>−5.84t</sup> + e<sup>−17.49t</sup>)'
    >>> typeset("omega_d in m/s^2 and m/s^1.5, a_w < 1, zeta >= 0.707")
    'ω<sub>d</sub> in m/s² and m/s<sup>1.5</sup>, a<sub>w</sub> &lt; 1, ζ\xa0≥\xa00.707'
    >>> typeset("F_{0,d} and a_{w,f}, R_c^2")
    'F<sub>0,d</sub> and a<sub>w,f</sub>, R<sub>c</sub>²'
    """
    import html as _html

    text = quantities.apostrophes(text)  # prose: the paper’s (a user's name is not typeset: _shown)
    if html:
        text = _html.escape(text, quote=False)
    for name, letter in _GREEK.items():
        text = re.sub(rf"\b{name}(?=\b|_)", letter, text)
    text = re.sub(r"\bsqrt\(", "√(", text)
    text = re.sub(r"(?<![\w.)])-(?=\d|\.\d)", "−", text)
    text = text.replace(" - ", " − ")
    for ascii_, sign in ((">=", "≥"), ("<=", "≤")):
        text = text.replace(_html.escape(ascii_) if html else ascii_, sign)
    text = re.sub(r"_(\d+)\b", lambda m: m.group(1).translate(_SUBSCRIPTS), text)
    text = re.sub(r"\^(\d)(?![\d.])", lambda m: m.group(1).translate(_SUPERSCRIPTS), text)
    if html:
        text = re.sub(r"\^\{([^{}]*)\}", r"<sup>\1</sup>", text)
        text = re.sub(r"(?<=[A-Za-zα-ω])_\{([^{}]*)\}", r"<sub>\1</sub>", text)
        text = re.sub(r"\^([\d.]+)", r"<sup>\1</sup>", text)
        text = re.sub(r"(?<=[A-Za-zα-ω])_([A-Za-z]{1,4})(?=\b|[²³])", r"<sub>\1</sub>", text)  # R_c²
        text = quantities.hold_units(text)  # a page's line never ends between "640" and "kg"
        text = hold_formulas(text)  # nor inside "ω_d = 2.119" or "cos 2.12t"
    return text


_RELATION = re.compile(r" ([=±≥≤]) (?=\S)")
_FUNCTION = re.compile(r"\b(cos|sin|cosh|sinh|exp|ln) (?=\S)")


def hold_formulas(text):
    """A typed formula held together by no-break spaces: no line ends at its "=" or inside "cos 2.12t".

    A line may still end after a formula's comma, or at its "+": "c/2m = 0.547 1/s, ω_d = 2.119
    rad/s" breaks, if it must, after "1/s,".

    Parameters
    ----------
    text : str
        Typeset text (:func:`typeset`).

    Returns
    -------
    str
        ``text`` with a no-break space each side of ``=``, ``±``, ``≥`` and ``≤`` and after a
        function's name.

    Examples
    --------
    >>> hold_formulas("ω_d = 2.119 rad/s, x = A cos 2.12t, −7 ± 3.5i")
    'ω_d\xa0=\xa02.119 rad/s, x\xa0=\xa0A cos\xa02.12t, −7\xa0±\xa03.5i'
    """
    nbsp = quantities.NBSP
    return _FUNCTION.sub(rf"\1{nbsp}", _RELATION.sub(rf"{nbsp}\1{nbsp}", text))


#: A two-line cell's detail with more words than this is a reason: folded under a summary on a phone.
LONG_DETAIL = 6

# a cell that reads as a number (with a unit or a note after it): aligned like one
_NUMBER = re.compile(r"[−+-]?(\d|\.\d)")


def _cell_text(value):
    """A text cell: a string, or a (main, detail) pair of strings shown as two lines."""
    if isinstance(value, tuple):
        if len(value) != 2:
            raise ValueError(f"a two-line cell is a (main, detail) pair, got {value!r}")
        return tuple(str(v) for v in value)
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return "–"
    return value if isinstance(value, Name) else str(value)


def _shown(text, html=True):
    """A cell's text as the table shows it: a :class:`Name` literally (escaped), else :func:`typeset`."""
    if isinstance(text, Name):  # a line may break after an underscore (SUSPENSION_<wbr>MACHINE_<wbr>MASS)
        shown = _html.escape(text, quote=False).replace("_", "_<wbr>")
        return f'<span class="pasted-name">{shown}</span>' if html else str(text)
    return typeset(text, html=html)


def _decimals(values, significant=3, most=6):
    """Decimals that give the smallest non-zero magnitude ``significant`` digits, at most ``most``."""
    finite = [abs(v) for v in values if np.isfinite(v) and v != 0]
    if not finite:
        return 0
    return int(min(most, max(0, significant - 1 - np.floor(np.log10(min(finite))))))


#: A table of this many columns or more is set smaller on a desktop (``wide``, layout.css).
WIDE = 7


class Table:
    """A table for the book: no index, one format per column, booleans as yes and no.

    Numbers of a column share their decimals and are right-aligned in tabular figures, so
    their decimal points line up; text is typeset with :func:`typeset`. In HTML each cell
    carries its column's name (a ``span.label``, typeset as the header is and hidden from screen
    readers, which have the header): on a phone a table of three columns or more is
    shown as one card per row, each value under its column's name (``book/_static/layout.css``),
    so that no column hides behind a sideways scroll. The plain-text form, which nbval
    compares, holds the same cells.

    Parameters
    ----------
    frame : pandas.DataFrame
        The rows; a named index becomes the first column, an unnamed one is dropped.
    formats : dict, optional
        Column name -> format spec (``".3f"``) or callable giving the cell's text. Real
        columns without one get the decimals that give their smallest value 3 significant
        digits. A text cell may be a ``(main, detail)`` pair: two lines in HTML, the detail
        smaller, and ``main (detail)`` as plain text.
    folded : dict, optional
        Column name -> the summary (``"the reason"``) under which a detail of more than
        :data:`LONG_DETAIL` words in that column is folded (``<details>``) on a phone, where the
        rows are cards; a desktop shows it open.

    Examples
    --------
    >>> import pandas as pd
    >>> t = Table(pd.DataFrame({"m (kg)": [30.0, 640.0], "overdamped": [True, False]}))
    >>> print(repr(t))
    m (kg) overdamped
      30.0        yes
     640.0         no
    """

    def __init__(self, frame, formats=None, folded=None):
        import pandas as pd

        self.folded = {str(name): _html.escape(str(summary)) for name, summary in (folded or {}).items()}

        if frame.index.name is not None or any(name is not None for name in frame.index.names[1:]):
            frame = frame.reset_index()
        formats = dict(formats or {})
        unknown = sorted(set(formats) - set(frame.columns))
        if unknown:
            raise ValueError(f"formats name columns the table does not have: {unknown}")
        unknown = sorted(set(self.folded) - {str(c) for c in frame.columns})
        if unknown:
            raise ValueError(f"folded names columns the table does not have: {unknown}")
        self.columns = [str(c) for c in frame.columns]
        self.numeric = []
        cells = {}
        for name in frame.columns:
            column = frame[name]
            spec = formats.get(name)
            is_bool = pd.api.types.is_bool_dtype(column)
            is_real = pd.api.types.is_numeric_dtype(column) and not is_bool
            if callable(spec):
                text = [spec(v) for v in column]
            elif is_bool:
                text = ["yes" if v else "no" for v in column]
            elif is_real:
                whole = pd.api.types.is_integer_dtype(column)
                spec = spec or ("d" if whole else f".{_decimals(column.astype(float))}f")
                text = ["–" if pd.isna(v) else format(v, spec).replace("-", "−") for v in column]
            else:
                text = [_cell_text(v) for v in column]
                mains = [v[0] if isinstance(v, tuple) else v for v in text]
                is_real = all(_NUMBER.match(v) or v in ("", "–") for v in mains) and any(mains)
            self.numeric.append(is_real)
            cells[str(name)] = text
        self.rows = [list(row) for row in zip(*cells.values(), strict=True)] if cells else []

    def __repr__(self):
        import pandas as pd

        frame = pd.DataFrame(self.rows, columns=[typeset(c, html=False) for c in self.columns])
        frame = frame.map(
            lambda v: typeset(f"{v[0]} ({v[1]})", html=False) if isinstance(v, tuple) else _shown(v, False)
        )
        return frame.to_string(index=False)

    def _repr_html_(self):
        def cell(tag, text, numeric, label):
            # a number keeps its line; a header, or a cell of words after its number, may wrap, so
            # that a wide table's columns stay in view
            words = " " in (text[0] if isinstance(text, tuple) else text)
            classes = (["number"] if numeric else []) + (["nowrap"] if tag == "td" and numeric and not words else [])
            if tag == "td" and text in ("", "–"):  # nothing to give: a phone's card leaves the line out
                classes.append("blank")
            main = text[0] if isinstance(text, tuple) else text
            if tag == "td" and max(map(len, str(main).split()), default=0) > 24:  # a checksum, a path
                classes.append("breakable")  # may break anywhere (layout.css)
            attributes = f' class="{" ".join(classes)}"' if classes else ""
            if isinstance(text, tuple):
                main, detail = (typeset(part) for part in text)
                if label in self.folded and len(text[1].split()) > LONG_DETAIL:  # folded on a phone only
                    summary = f"<summary>{self.folded[label]}</summary>"
                    content = f'{main}<details class="detail">{summary}<small>{detail}</small></details>'
                else:
                    content = f'{main}<br><small class="detail">{detail}</small>'
            else:
                content = _shown(text)
            if tag == "td":  # one box beside the column's name, which a phone's card shows (layout.css)
                name = f'<span class="label" aria-hidden="true">{_shown(label)}</span>'
                content = f'{name}<span class="value">{content}</span>'
            return f"<{tag}{attributes}>{content}</{tag}>"

        columns = list(zip(self.columns, self.numeric, strict=True))
        head = "".join(cell("th", c, n, c) for c, n in columns)
        body = "".join(
            "<tr>" + "".join(cell("td", v, n, c) for v, (c, n) in zip(row, columns, strict=True)) + "</tr>"
            for row in self.rows
        )
        # a table of three columns or more becomes a list of cards on a phone (layout.css); its
        # column count sets its least width on a wider screen
        kind = "book-table cards" if len(self.columns) >= 3 else "book-table"
        if len(self.columns) >= WIDE:  # set smaller on a desktop, to fit the text column (layout.css)
            kind += " wide"
        return (
            '<div class="pst-scrollable-table-container">'
            f'<table class="table {kind}" style="--columns: {len(self.columns)}">'
            f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>"
        )
