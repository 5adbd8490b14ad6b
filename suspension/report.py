"""Helpers for the notebooks: glue numbers into the book with stable digits.

A number glued into the book is stored in the notebook's outputs as text, and
the nbval suite compares that text on every run. Rounding to 12 significant
digits keeps it identical across runs and machines while keeping far more
precision than any number the book prints.
"""

import numbers
import re

import numpy as np

__all__ = ["Prose", "Table", "count", "glue", "glue_prose", "stable", "typeset"]

DIGITS = 12


def stable(value, digits=DIGITS):
    """Round a real number to ``digits`` significant digits (other values pass through).

    Parameters
    ----------
    value : object
        A real number, or anything else.
    digits : int, optional
        Significant digits kept.

    Returns
    -------
    object
        ``value`` rounded, as a float, if it is a real number (booleans excepted); else ``value``.

    Examples
    --------
    >>> stable(3065.7971432448894)
    3065.79714324
    >>> stable(-0.0)
    0.0
    """
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        return value
    value = float(value)
    if value == 0 or not np.isfinite(value):
        return abs(value) if value == 0 else value
    return float(f"{value:.{digits - 1}e}")


def glue(name, value, digits=DIGITS):  # numpydoc ignore=EX01
    """Glue ``value`` under ``name`` for ``{glue:text}`` in the book, without displaying it.

    Real numbers are rounded with :func:`stable`; anything else (text, a
    figure, a table) is glued as it is.

    Parameters
    ----------
    name : str
        The key of ``{glue:text}`name``` in the book.
    value : object
        The value glued.
    digits : int, optional
        Significant digits of a real number.
    """
    from myst_nb import glue as _glue

    _glue(name, stable(value, digits), display=False)


class Prose(str):
    """A sentence computed from the data, glued as Markdown for ``{glue:md}`` on its own page.

    Its plain-text form, which ``{glue:text}`` pastes on other pages, drops the Markdown marks
    (backticks and asterisks).

    Examples
    --------
    >>> Prose("the file `mine.csv` is **yours**")
    the file mine.csv is yours
    """

    def _repr_markdown_(self):
        return str(self)

    def __repr__(self):
        return re.sub(r"[`*]", "", str(self))


def glue_prose(name, text):  # numpydoc ignore=EX01
    """Glue a computed sentence (Markdown) under ``name``, without displaying it.

    Parameters
    ----------
    name : str
        The key in the book.
    text : str
        The sentence, in Markdown.
    """
    from myst_nb import glue as _glue

    _glue(name, Prose(text), display=False)


def count(n, singular, plural=None):
    """``n`` and the noun that agrees with it.

    Parameters
    ----------
    n : int
        The count.
    singular : str
        The noun for one.
    plural : str, optional
        The noun for other counts (default: ``singular`` + "s").

    Returns
    -------
    str
        Such as ``"3 claims"``.

    Examples
    --------
    >>> count(1, "claim"), count(3, "claim"), count(0, "mass", "masses")
    ('1 claim', '3 claims', '0 masses')
    """
    return f"{n} {singular if n == 1 else plural or singular + 's'}"


def p_value(p):
    """A p-value as the book prints it, two significant digits.

    Parameters
    ----------
    p : float
        The p-value.

    Returns
    -------
    str
        Such as ``"p = 0.84"``.

    Examples
    --------
    >>> p_value(0.8383), p_value(1.234e-7)
    ('p = 0.84', 'p = 1.2e-07')
    """
    return f"p = {p:.2g}"


def interval_sentence(fit, printed, unit, what):
    """Whether a fitted slope's confidence interval contains the paper's printed value, in words.

    Parameters
    ----------
    fit : suspension.fit.LineFit
        The fit whose ``slope_ci`` and ``level`` are read.
    printed : float
        The paper's value.
    unit : str
        Its unit, such as ``"N/m"``.
    what : str
        The paper's name of the value, such as ``"k"``.

    Returns
    -------
    str
        One sentence.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> interval_sentence(SimpleNamespace(slope_ci=(3059.3, 3072.3), level=0.95), 3065, "N/m", "k")
    "The paper's k = 3065 N/m lies inside the 95 % confidence interval."
    >>> interval_sentence(SimpleNamespace(slope_ci=(19800.0, 20400.0), level=0.95), 3065, "N/m", "k")
    "The paper's k = 3065 N/m lies outside the 95 % confidence interval: these data do not give the paper's value."
    """
    return intervals_sentence([(fit, printed, unit, what)])


def _inside(fit, printed):
    lo, hi = fit.slope_ci
    slack = 1e-9 * max(abs(lo), abs(hi), abs(printed))  # rounding of an interval of zero width
    return lo - slack <= printed <= hi + slack


def intervals_sentence(items):
    """:func:`interval_sentence` for several fitted slopes, as one sentence where they agree.

    Parameters
    ----------
    items : sequence of tuple
        ``(fit, printed, unit, what)`` for each slope, as the arguments of
        :func:`interval_sentence`; the fits have the same ``level``.

    Returns
    -------
    str
        One sentence if every printed value lies inside its interval, or every one outside;
        otherwise one sentence per slope.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> k_fit = SimpleNamespace(slope_ci=(3059.3, 3072.3), level=0.95)
    >>> c_fit = SimpleNamespace(slope_ci=(696.0, 703.0), level=0.95)
    >>> intervals_sentence([(k_fit, 3065, "N/m", "k"), (c_fit, 700, "N s/m", "c")])
    "The paper's k = 3065 N/m and c = 700 N s/m lie inside the 95 % confidence intervals of their fits."
    """
    levels = {fit.level for fit, *_ in items}
    if len(levels) != 1:
        raise ValueError(f"the fits have different confidence levels: {sorted(levels)}")
    level = f"{100 * levels.pop():g} %"
    inside = [_inside(fit, printed) for fit, printed, *_ in items]
    if len(set(inside)) > 1:
        return " ".join(intervals_sentence([item]) for item in items)
    values = [f"{what} = {printed:g} {unit}".rstrip() for _, printed, unit, what in items]
    where = "inside" if inside[0] else "outside"
    if len(items) == 1:
        text = f"The paper's {values[0]} lies {where} the {level} confidence interval"
    else:
        listed = f"{', '.join(values[:-1])} and {values[-1]}"
        text = f"The paper's {listed} lie {where} the {level} confidence intervals of their fits"
    if not inside[0]:
        text += ": these data do not give the paper's " + ("value" if len(items) == 1 else "values")
    return text + "."


def curvature_sentence(test, bends_up, bends_down, alpha, generated_linear=False):
    """The curvature test of a line fit (:func:`suspension.fit.curvature`), in words.

    Parameters
    ----------
    test : suspension.fit.Curvature
        The test's result.
    bends_up, bends_down : str
        What a significant positive or negative quadratic term means for these data, such as
        ``"progressive: it stiffens as it is loaded"``.
    alpha : float
        The significance level.
    generated_linear : bool, optional
        Whether the data were generated from a line (the committed reconstruction): a
        significant bend is then said to be a false positive of the test.

    Returns
    -------
    str
        One or two sentences.

    Examples
    --------
    >>> from suspension.fit import curvature
    >>> test = curvature([0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 2.1, 2.9, 4.0])
    >>> curvature_sentence(test, "bent up", "bent down", 0.05)[:30]
    'The residuals show no signific'
    """
    name = "the t-test of a quadratic term fitted beside the line"
    if not test.significant:
        return (
            f"The residuals show no significant bend by {name} ({p_value(test.p_value)}, not below "
            f"{alpha:g}): a straight line is enough for these data."
        )
    shape = bends_up if test.q > 0 else bends_down
    found = f"The residuals bow: by {name} the bend is significant ({p_value(test.p_value)} < {alpha:g}). "
    if generated_linear:
        return found + (
            f"These data were generated from a line, so the bend is a false positive, which the test "
            f"gives one time in {1 / alpha:.0f} by design; in measured data it would mean that they "
            f"are {shape}."
        )
    return found + f"Over the tested range the data are {shape}, and the slope of a line is an average over it."


# --- tables ---------------------------------------------------------------------------------

_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
_GREEK = {"zeta": "ζ", "lambda": "λ", "omega": "ω", "pi": "π"}
_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def typeset(text, html=True):
    """ASCII maths of the package's prose as Unicode, with HTML super- and subscripts.

    Greek names become letters, ``sqrt(`` a radical, digit subscripts Unicode subscripts, a
    minus before a number the minus sign, ``^2`` a superscript; ``e^{...}`` and letter
    subscripts such as ``omega_d`` become ``<sup>``/``<sub>`` (kept as ``^{...}``/``_d`` with
    ``html=False``). Text that is HTML is escaped first.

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
    'x(t) = A(e<sup>−5.84t</sup> + e<sup>−17.49t</sup>)'
    >>> typeset("omega_d in m/s^2 and m/s^1.5, a_w < 1, zeta >= 0.707")
    'ω<sub>d</sub> in m/s² and m/s<sup>1.5</sup>, a<sub>w</sub> &lt; 1, ζ ≥ 0.707'
    """
    import html as _html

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
        text = re.sub(r"\^([\d.]+)", r"<sup>\1</sup>", text)
        text = re.sub(r"(?<=[A-Za-zα-ω])_([A-Za-z]{1,3})\b", r"<sub>\1</sub>", text)
    return text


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
    return str(value)


def _decimals(values, significant=3, most=6):
    """Decimals that give the smallest non-zero magnitude ``significant`` digits, at most ``most``."""
    finite = [abs(v) for v in values if np.isfinite(v) and v != 0]
    if not finite:
        return 0
    return int(min(most, max(0, significant - 1 - np.floor(np.log10(min(finite))))))


class Table:
    """A table for the book: no index, one format per column, booleans as yes and no.

    Numbers of a column share their decimals and are right-aligned in tabular figures, so
    their decimal points line up; text is typeset with :func:`typeset`. The HTML form sits in
    the theme's scrolling container, so a wide table scrolls in its own box and not the page;
    the plain-text form, which nbval compares, holds the same cells.

    Parameters
    ----------
    frame : pandas.DataFrame
        The rows; a named index becomes the first column, an unnamed one is dropped.
    formats : dict, optional
        Column name -> format spec (``".3f"``) or callable giving the cell's text. Real
        columns without one get the decimals that give their smallest value 3 significant
        digits. A text cell may be a ``(main, detail)`` pair: two lines in HTML, the detail
        smaller, and ``main (detail)`` as plain text.

    Examples
    --------
    >>> import pandas as pd
    >>> t = Table(pd.DataFrame({"m (kg)": [30.0, 640.0], "overdamped": [True, False]}))
    >>> print(repr(t))
    m (kg) overdamped
      30.0        yes
     640.0         no
    """

    def __init__(self, frame, formats=None):
        import pandas as pd

        if frame.index.name is not None or any(name is not None for name in frame.index.names[1:]):
            frame = frame.reset_index()
        formats = dict(formats or {})
        unknown = sorted(set(formats) - set(frame.columns))
        if unknown:
            raise ValueError(f"formats name columns the table does not have: {unknown}")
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
        frame = frame.map(lambda v: typeset(f"{v[0]} ({v[1]})" if isinstance(v, tuple) else v, html=False))
        return frame.to_string(index=False)

    def _repr_html_(self):
        def cell(tag, text, numeric):
            # a number keeps its line; a header, or a cell of words after its number, may wrap, so
            # that a wide table's columns stay in view
            words = " " in (text[0] if isinstance(text, tuple) else text)
            style = ' style="text-align: right; font-variant-numeric: tabular-nums'
            style += '; white-space: nowrap"' if tag == "td" and not words else '"'
            if isinstance(text, tuple):
                main, detail = (typeset(part) for part in text)
                content = f'{main}<br><small style="opacity: 0.8">{detail}</small>'
            else:
                content = typeset(text)
            return f"<{tag}{style if numeric else ''}>{content}</{tag}>"

        head = "".join(cell("th", c, n) for c, n in zip(self.columns, self.numeric, strict=True))
        body = "".join(
            "<tr>" + "".join(cell("td", v, n) for v, n in zip(row, self.numeric, strict=True)) + "</tr>"
            for row in self.rows
        )
        return (
            # a minimum width per column, at most the width of the text column at 1280 px: on a
            # phone a wide table scrolls in its box rather than squash its columns
            '<div class="pst-scrollable-table-container">'
            f'<table class="table" style="min-width: {min(7 * len(self.columns), 40)}em">'
            f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>"
        )
