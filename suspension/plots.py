"""The figures of the book, as functions of named data, in one style.

Each function returns a :class:`BookFigure` (a :class:`matplotlib.figure.Figure` that Jupyter
shows, and MyST-NB stores and the book shows, as SVG) and draws nothing but what it is given
(data frames, fits, parameters), so a notebook cell makes each figure from named inputs and the
tests can read back what was plotted.

The style is the same in every figure:

- each mass has one colour, :func:`mass_colour`, from the Okabe-Ito palette, which the common
  colour-vision deficiencies can tell apart: the 30, 40 and 50 kg of the paper's Figure 4, the
  critical mass, the mass of Figure 5 and the realistic mass per shock;
- every other recurring role (the bench data, a least-squares line, the paper's printed value,
  the decay envelope, the shaded bands) has one colour, :data:`ROLE_COLOURS` and
  :data:`BAND_COLOURS`, none of them a mass's;
- the paper's model is drawn solid, a model that goes beyond it (two damping coefficients, the
  quarter car) dashed; a response computed with the paper's printed ``k`` and ``c`` is drawn as
  open markers over the fitted one, so that curves that coincide can both be seen;
- no figure has a title (the caption carries it); log axes are labelled with plain numbers;
- every chart is :data:`WIDTH` wide and no text in it is smaller than :data:`SMALLEST_FONT`, so
  that on a 400 px phone its smallest text has a font size of 9 CSS px (its digits are 0.73 of
  that high); no text has a sub- or superscript, which mathtext draws at 70 % of the size (a
  legend says "exp(−at)", not a power of e);
- the background is opaque white; the dark theme shows the figure with its lightness inverted
  (``book/_static/layout.css``), the hues kept.
"""

import functools
import io
import re
import subprocess
import zlib

import matplotlib as mpl
import numpy as np
from matplotlib import font_manager, ticker
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.text import Text

from . import model, quantities

__all__ = [
    "BAND_COLOURS",
    "DRAWN_POINTS",
    "FALLBACK_FONT",
    "MASS_COLOURS",
    "OKABE_ITO",
    "ROLE_COLOURS",
    "SMALLEST_FONT",
    "STYLE",
    "WIDTH",
    "BookFigure",
    "bilinear_figure",
    "damper_figure",
    "drawn",
    "envelope_figure",
    "literal",
    "mass_colour",
    "quarter_car_gain_figure",
    "response_figure",
    "ride_figure",
    "sag_frequency_figure",
    "schematic_figure",
    "spring_figure",
    "transmissibility_figure",
]

#: The Okabe-Ito palette (Okabe and Ito, "Color Universal Design", 2008).
OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky blue": "#56B4E9",
    "bluish green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish purple": "#CC79A7",
}

#: One colour per mass of the book, the same in every figure.
MASS_COLOURS = {
    "30 kg": OKABE_ITO["orange"],  # the paper's Figure 4
    "40 kg": OKABE_ITO["sky blue"],  # the paper's Figure 4, its "critical" mass
    "50 kg": OKABE_ITO["bluish green"],  # the paper's Figure 4
    "critical": OKABE_ITO["black"],  # the exact critical mass c^2/4k
    "Figure 5": OKABE_ITO["blue"],  # the mass of the damping ratio of Figure 5 (~640 kg)
    "per shock": OKABE_ITO["reddish purple"],  # the realistic sprung mass per shock
}

#: Colours of masses that are none of the above (another build's inputs), from Paul Tol's
#: "muted" scheme; which one a mass gets depends on its value only.
OTHER_MASS_COLOURS = ("#332288", "#999933", "#44AA99", "#AA4499")

#: One colour per recurring role other than a mass.
ROLE_COLOURS = {
    "data": "#000000",  # bench measurements, drawn as markers
    "fit": OKABE_ITO["vermillion"],  # least-squares lines
    "paper": "#6E6E6E",  # the paper's printed value, always dashed
    "envelope": "#882255",  # decay envelope (Tol's wine)
    "road": "#8C8C8C",  # road elevation
    "wheel hop": "#332288",  # the wheel-hop frequency (Tol's indigo), dash-dotted
    "threshold": "#6E6E6E",  # a derived frequency or level, dotted
    "reference": "#B0B0B0",  # zero lines, T = 1 and other axes furniture
    "model": "#3C3C3C",  # a curve over all masses, such as the static sag m g / k
    "unweighted": "#7A7A7A",  # a signal beneath its weighted version (Figure 10's acceleration)
}

#: One colour per shaded band (drawn with alpha 0.45 on the white background).
BAND_COLOURS = {
    "tested": "#BBBBBB",  # the deflection range of the spring test
    "motion sickness": "#FFAABB",  # 0.1-0.5 Hz, ISO 2631-1
    "car ride": "#EEDD88",  # 1-1.5 Hz, the ride of passenger cars
    "road band": "#99DDFF",  # the ISO 8608 band at the speed
}
_BAND_ALPHA = 0.45

#: The width of every chart, in inches (72 pt each). A phone shows it 352 px wide (400 px less the
#: margins), 1.02 px to the pt, so that its smallest text, 9 pt, is drawn at 9 CSS px; the
#: desktop shows it wider (book/_static/layout.css).
WIDTH = 4.8
#: The smallest font size of any text in a figure, in points (the legends and panel labels).
SMALLEST_FONT = 9

#: rcParams used by every figure: fixed size and fonts so that the output is stable.
STYLE = {
    "figure.figsize": (WIDTH, 4.2),
    "figure.dpi": 100,
    "figure.facecolor": "white",
    "savefig.dpi": 200,  # rasterized parts of an SVG, at twice the size shown
    "savefig.facecolor": "white",
    "savefig.transparent": False,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 10,
    "legend.frameon": False,
    "legend.fontsize": 9,
    "lines.linewidth": 1.6,
    "svg.hashsalt": "suspension",
    "svg.fonttype": "path",
}
_SVG_METADATA = {"Date": None}  # no build date in the file: the same figure gives the same bytes
#: Legend entry of the responses computed with the paper's printed values that have no label.
PRINTED_LABEL = "open circles: the paper's printed k and c"
_PAPER_MARKS = dict(linestyle="none", marker="o", markersize=4.5, markerfacecolor="none", markeredgewidth=1.0)


def _numbered_clip_ids(svg):
    """The SVG with its clip paths named clip1, clip2, ... in the order they are first named.

    matplotlib names a clip path by a hash of its rectangle's coordinates, all their digits: on
    another processor the layout's last bits differ, and so would the name, though no drawn
    coordinate (written to 6 digits) does.
    """
    names = {}

    def number(match):
        return names.setdefault(match.group(1), f"clip{len(names) + 1}")

    return re.sub(r"(?<=[\"#])(p[0-9a-f]{10})(?=[\")])", number, svg)


#: The font of the characters that the figures' font (DejaVu Sans, matplotlib's) lacks, such as those of a bench
#: file named in Chinese, Japanese or Korean (``弹簧.csv``): WenQuanYi Micro Hei, from Debian's
#: ``fonts-wqy-microhei`` (1.6 MB; ``.ci/run`` installs it), which covers the common CJK ideographs, kana and
#: Hangul (Droid Sans Fallback, the other small one, has no Hangul).
FALLBACK_FONT = "WenQuanYi Micro Hei"


@functools.cache
def _fallback_font_installed():
    """True if matplotlib knows :data:`FALLBACK_FONT`, looked up with fontconfig if its font list predates it."""
    if not any(font.name == FALLBACK_FONT for font in font_manager.fontManager.ttflist):
        try:  # installed after matplotlib wrote its font cache (MPLCONFIGDIR), which it does not scan again
            found = subprocess.run(
                ["fc-list", "-f", "%{file}\n", f"{FALLBACK_FONT}:style=Regular"],
                capture_output=True,
                text=True,
                check=False,
            ).stdout.split()
        except OSError:  # no fontconfig
            found = []
        for path in found:
            font_manager.fontManager.addfont(path)
    return any(font.name == FALLBACK_FONT for font in font_manager.fontManager.ttflist)


@functools.cache
def _lacks(font_file, char):
    """True if the font ``font_file`` has no glyph for ``char``."""
    return font_manager.get_font(font_file).get_char_index(ord(char)) == 0


def _with_fallback_font(text):
    """Give ``text`` :data:`FALLBACK_FONT` after its own fonts if they lack one of its characters.

    A text that its font draws whole (every ASCII text, and the Greek, minus signs and ellipses of the figures) is
    left as it is, so that its figure does not change by a byte.
    """
    props = text.get_fontproperties()
    if FALLBACK_FONT in props.get_family() or text.get_text().isascii():
        return
    font_file = font_manager.findfont(props)
    if any(_lacks(font_file, char) for char in set(text.get_text())) and _fallback_font_installed():
        props.set_family([*props.get_family(), FALLBACK_FONT])
        text.set_fontproperties(props)


#: The texts that :func:`literal` returned: a user's name, drawn as typed (its straight quotes too).
_LITERALS = set()


def _typographic_quotes(text):
    """A figure's words with the typographic quotes of prose ("the paper’s"), a user's name as typed.

    The figures' legends, titles and axis labels are prose
    (:func:`suspension.quantities.apostrophes`); a name passed through :func:`literal` keeps its
    straight quotes, as its page shows it.
    """
    shown = text.get_text()
    if "'" not in shown:
        return
    names = sorted((name for name in _LITERALS if name and name in shown), key=len, reverse=True)
    parts = re.split("(" + "|".join(map(re.escape, names)) + ")", shown) if names else [shown]
    typeset = "".join(part if i % 2 else quantities.apostrophes(part) for i, part in enumerate(parts))
    if typeset != shown:
        text.set_text(typeset)


class BookFigure(Figure):
    """A figure that Jupyter shows, and the book stores and shows, as SVG.

    IPython asks an object for ``_repr_svg_``; MyST-NB stores that output as ``image/svg+xml``
    (also when it is glued) and prefers it to PNG in HTML. A character that the figures' font
    lacks is drawn in :data:`FALLBACK_FONT` (matplotlib's font fallback, by a family list).

    Examples
    --------
    >>> fig = BookFigure()
    >>> ax = fig.subplots()
    >>> isinstance(fig, Figure), fig.to_svg().startswith("<?xml")
    (True, True)
    """

    def draw(self, renderer):
        """Draw the figure, each text in a font that has its every character (see :func:`_with_fallback_font`).

        Parameters
        ----------
        renderer : matplotlib.backend_bases.RendererBase
            The renderer.

        Examples
        --------
        A text that DejaVu Sans draws keeps its family (``"弹簧.csv"`` would get
        ``['sans-serif', 'WenQuanYi Micro Hei']``; tests/test_fonts.py):

        >>> fig = BookFigure(figsize=(2, 1))
        >>> ax = fig.subplots()
        >>> text = ax.text(0, 0, "spring ü … −1.csv")
        >>> fig.draw_without_rendering()
        >>> text.get_fontfamily()
        ['sans-serif']
        """
        for text in self.findobj(Text):
            _typographic_quotes(text)
            _with_fallback_font(text)
        super().draw(renderer)

    def to_svg(self):
        """The figure as an SVG document (text), in :data:`STYLE`.

        Returns
        -------
        str
            The SVG document, with no date in it: the same figure gives the same text.

        Examples
        --------
        >>> fig = BookFigure()
        >>> ax = fig.subplots()
        >>> fig.to_svg() == fig.to_svg()
        True
        """
        buffer = io.StringIO()
        with mpl.rc_context(STYLE):
            if self.get_layout_engine() is not None:
                # lay out once, then keep it: constrained layout placed again from its own
                # result can move an axes by a fraction of a point, and the bytes would change
                self.draw_without_rendering()
                self.set_layout_engine("none")
            self.savefig(buffer, format="svg", metadata=_SVG_METADATA)
        return _numbered_clip_ids(buffer.getvalue())

    def to_png(self, dpi=144):
        """The figure as a PNG image (bytes), in :data:`STYLE`, laid out as for :meth:`to_svg`.

        Parameters
        ----------
        dpi : int, optional
            Dots per inch.

        Returns
        -------
        bytes
            The PNG file, with no software name or date in it.

        Examples
        --------
        >>> fig = BookFigure(figsize=(2, 1))
        >>> ax = fig.subplots()
        >>> fig.to_png()[:4]
        b'\\x89PNG'
        """
        buffer = io.BytesIO()
        with mpl.rc_context(STYLE):
            if self.get_layout_engine() is not None:
                self.draw_without_rendering()
                self.set_layout_engine("none")
            self.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
        return buffer.getvalue()

    def _repr_svg_(self):
        return self.to_svg()


def mass_colour(mass):
    """The colour of a mass, the same in every figure of the book.

    Parameters
    ----------
    mass : float or str
        A mass in kg (the masses of the paper's Figure 4, 30, 40 and 50 kg, by value), or the
        name of a mass derived from the data: ``"critical"``, ``"Figure 5"``, ``"per shock"``.

    Returns
    -------
    str
        A hex colour from :data:`MASS_COLOURS`; a mass not named there gets one of
        :data:`OTHER_MASS_COLOURS`, chosen by its value.

    Raises
    ------
    ValueError
        For a name that is not a key of :data:`MASS_COLOURS`, or a mass that is not positive.

    Examples
    --------
    >>> mass_colour(40.0), mass_colour("per shock")
    ('#56B4E9', '#CC79A7')
    """
    if isinstance(mass, str):
        if mass not in MASS_COLOURS:
            raise ValueError(f"mass must be a number or one of {sorted(MASS_COLOURS)}, got mass={mass!r}")
        return MASS_COLOURS[mass]
    value = float(mass)
    if not value > 0:
        raise ValueError(f"mass must be positive, got mass={mass!r} kg")
    name = f"{value:g} kg"
    if name in MASS_COLOURS:
        return MASS_COLOURS[name]
    return OTHER_MASS_COLOURS[zlib.crc32(name.encode()) % len(OTHER_MASS_COLOURS)]


#: The most points of a bench file a figure draws: beyond it, evenly spaced rows are drawn.
DRAWN_POINTS = 2000


def drawn(n, most=DRAWN_POINTS):
    """Which of ``n`` points a data figure draws, and how its legend says so.

    Parameters
    ----------
    n : int
        The points of the data.
    most : int, optional
        The most points drawn.

    Returns
    -------
    step : int
        Every ``step``-th point is drawn (1: all).
    note : str
        ``""``, or such as ``" (every 5000th of 10000000 points)"`` for the legend.

    Examples
    --------
    >>> drawn(13), drawn(10_000_000)
    ((1, ''), (5000, ' (every 5000th of 10000000 points)'))
    """
    step = max(1, -(-n // most))
    return step, ("" if step == 1 else f" (every {step}th of {n} points)")


def literal(text):
    """A user-supplied text (a file name) as matplotlib shows it literally: ``$`` not read as maths.

    Parameters
    ----------
    text : str
        The text.

    Returns
    -------
    str
        ``text`` with every ``$`` escaped, so that matplotlib's mathtext leaves it alone, and a
        zero-width space before a leading ``_``, which would otherwise hide it from the legend.

    Examples
    --------
    >>> print(literal("a $b$ c.csv"))
    a \\$b\\$ c.csv
    >>> literal("_under.csv")
    '\u200b_under.csv'
    """
    text = str(text).replace("$", r"\$")
    text = "\u200b" + text if text.startswith("_") else text
    _LITERALS.add(text)  # drawn as typed: its quotes stay straight (_typographic_quotes)
    return text


#: The most characters of a file name a legend shows; a longer one is shortened in its middle.
LEGEND_NAME_LENGTH = 32


def legend_name(source):
    """A bench file as a legend names it: its name without its folders, at most :data:`LEGEND_NAME_LENGTH` long.

    The page names the whole path in its text; a legend of a long path would be wider than the
    figure (matplotlib's layout then gives up, with a warning).

    Parameters
    ----------
    source : str
        The file, as the page names it.

    Returns
    -------
    str
        The file's name, shortened in the middle with "…" if it is long, shown literally
        (:func:`literal`).

    Examples
    --------
    >>> legend_name("data/spring_test.csv")
    'spring_test.csv'
    >>> legend_name("/tmp/a/" + "b" * 40 + ".csv")
    'bbbbbbbbbbbbbbb…bbbbbbbbbbbb.csv'
    """
    name = str(source).rstrip("/").rsplit("/", 1)[-1] or str(source)
    if len(name) > LEGEND_NAME_LENGTH:
        keep = LEGEND_NAME_LENGTH - 1
        name = name[: keep // 2] + "…" + name[len(name) - (keep - keep // 2) :]
    return literal(name)


def _new_figure(figsize, rows=1, **kwargs):
    with mpl.rc_context(STYLE):
        fig = BookFigure(layout="constrained", figsize=figsize)
        axes = fig.subplots(rows, 1, **kwargs)
    return fig, axes


def _two_panels(height=4.2):
    fig, (main, resid) = _new_figure((WIDTH, height), 2, sharex=True, height_ratios=(3, 1))
    return fig, main, resid


def _plain(value, _position=None):
    """A log-axis tick as a plain number (0.01, 1, 300), or 10^n beyond 10^-3 to 10^4."""
    if value <= 0:
        return ""
    exponent = np.log10(value)
    if -3 <= exponent <= 4:
        return f"{value:.0f}" if value >= 1 else f"{value:.6g}"
    if np.isclose(exponent, round(exponent)):
        return rf"$10^{{{round(exponent)}}}$"
    return ""


def _plain_log(axis, minor=None):
    """Label a log axis with plain numbers.

    ``minor`` labels 2 and 5 of each decade too; by default, when the axis spans less than two
    decades, where the decades alone would leave one or two labels.
    """
    axis.set_major_formatter(ticker.FuncFormatter(_plain))
    axis.set_minor_locator(ticker.LogLocator(base=10, subs=(2.0, 5.0)))

    def label_minor(value, position=None):
        lo, hi = sorted(axis.get_view_interval())
        narrow = lo > 0 and np.log10(hi / lo) < 2
        return _plain(value) if (minor if minor is not None else narrow) else ""

    axis.set_minor_formatter(ticker.FuncFormatter(label_minor))


def _reference_line(ax, horizontal=0.0):
    ax.axhline(horizontal, color=ROLE_COLOURS["reference"], lw=0.8, zorder=1)


def _band(ax, lo, hi, role, label=None, vertical=False):
    span = ax.axvspan if vertical else ax.axhspan
    return span(lo, hi, color=BAND_COLOURS[role], alpha=_BAND_ALPHA, lw=0, label=label, zorder=0)


def spring_figure(spring_test, fit, source="data/spring_test.csv", paper_k=None):
    """Figure 2: load against deflection of the spring test, with the least-squares line.

    Parameters
    ----------
    spring_test : pandas.DataFrame
        From :func:`suspension.data.load_spring_test`.
    fit : suspension.fit.LineFit
        From :func:`suspension.fit.spring_rate`.
    source : str
        Name of the data, shown in the legend as it is given.
    paper_k : float, optional
        The paper's printed spring rate (N/m): if given, the line ``F = paper_k x`` is drawn
        dashed, for comparison, and below, dashed, its difference from the fitted line.

    Returns
    -------
    BookFigure
        Top: the data and the line; bottom: the residuals (and the paper's line less the fitted one).

    Examples
    --------
    >>> import pandas as pd
    >>> from suspension.fit import spring_rate
    >>> test = pd.DataFrame({"displacement_m": [0.0, 0.01, 0.02, 0.03], "force_N": [0.0, 31.0, 60.0, 92.0]})
    >>> fig = spring_figure(test, spring_rate(test), source="bench", paper_k=3065.0)
    >>> len(fig.axes), [text.get_text() for text in fig.axes[0].get_legend().get_texts()][::2]
    (2, ['bench', "the paper's printed k = 3065\xa0N/m"])
    """
    fig, main, resid = _two_panels()
    step, note = drawn(len(spring_test))
    x_mm = spring_test["displacement_m"].to_numpy() * 1e3
    force = spring_test["force_N"].to_numpy()
    line = np.array([0.0, x_mm.max() * 1.02])
    lo, hi = fit.slope_ci
    x_mm, force, residuals = x_mm[::step], force[::step], np.asarray(fit.residuals)[::step]
    main.plot(x_mm, force, "o", color=ROLE_COLOURS["data"], markersize=4, label=legend_name(source) + note, zorder=3)
    main.plot(
        line,
        fit.slope * line / 1e3 + fit.intercept,
        "-",
        color=ROLE_COLOURS["fit"],
        label=(
            # the interval on a line of its own: the legend stays narrow enough for a phone
            f"least squares: k = {quantities.text('k_fit', fit.slope)}"
            f"\n(95 % CI {quantities.interval('k_fit', lo, hi)})"
        ),
    )
    if paper_k is not None:
        main.plot(
            line,
            paper_k * line / 1e3,
            "--",
            color=ROLE_COLOURS["paper"],
            label=f"the paper's printed k = {quantities.text('paper_k', paper_k)}",
        )
    main.set_ylabel("load F (N)")
    main.legend(loc="upper left")
    resid.axhline(0, color=ROLE_COLOURS["fit"], lw=1)
    resid.plot(x_mm, residuals, "o", color=ROLE_COLOURS["data"], markersize=4)
    if paper_k is not None:  # on the scale of the residuals, where the two lines part
        resid.plot(line, (paper_k - fit.slope) * line / 1e3 - fit.intercept, "--", color=ROLE_COLOURS["paper"])
    resid.set_xlabel("deflection x (mm)")
    resid.set_ylabel("residual (N)")
    return fig


#: Markers of the two strokes of the absorber test (the data colour, told apart by shape).
STROKE_MARKERS = {"rebound": dict(marker="o"), "compression": dict(marker="s", markerfacecolor="none")}


def damper_figure(damper_test, fits, source="data/damper_test.csv", paper_c=None):
    """Figure 3: damper force against piston velocity, both strokes, each with its line.

    Parameters
    ----------
    damper_test : pandas.DataFrame
        From :func:`suspension.data.load_damper_test`.
    fits : dict of str to suspension.fit.LineFit
        From :func:`suspension.fit.damping_coefficients`.
    source : str
        Name of the data, shown in the legend literally (:func:`literal`).
    paper_c : float, optional
        The paper's printed rebound coefficient (N s/m): if given, ``F = paper_c v`` is drawn
        dashed over the rebound speeds, for comparison, and below, dashed, its difference from
        the rebound line.

    Returns
    -------
    BookFigure
        Top: the data (filled circles: rebound, open squares: compression) and the lines;
        bottom: the residuals of each stroke.

    Examples
    --------
    >>> import pandas as pd
    >>> from suspension.fit import damping_coefficients
    >>> test = pd.DataFrame(
    ...     {
    ...         "stroke": ["rebound"] * 3 + ["compression"] * 3,
    ...         "velocity_m_per_s": [0.1, 0.2, 0.3, -0.1, -0.2, -0.3],
    ...         "force_N": [70.0, 141.0, 209.0, -40.0, -81.0, -119.0],
    ...     }
    ... )
    >>> fig = damper_figure(test, damping_coefficients(test), source="bench")
    >>> (legend,) = fig.legends  # above the panels, one entry a stroke
    >>> len(fig.axes), fig.axes[0].get_legend(), [text.get_text().split(":")[0] for text in legend.get_texts()]
    (2, None, ['rebound (bench)', 'compression (bench)'])
    """
    fig, main, resid = _two_panels(height=4.8)  # 0.6 in of it for the legend above
    handles, labels = [], []
    for stroke, fit in fits.items():
        rows = damper_test[damper_test["stroke"] == stroke]
        v, f = rows["velocity_m_per_s"].to_numpy(), rows["force_N"].to_numpy()
        step, note = drawn(len(rows))
        span = np.array([0.0, v[np.argmax(np.abs(v))] * 1.03])
        v, f, residuals = v[::step], f[::step], np.asarray(fit.residuals)[::step]
        marks = dict(linestyle="none", color=ROLE_COLOURS["data"], markersize=4, **STROKE_MARKERS[stroke])
        (points,) = main.plot(v, f, label=f"{stroke} ({legend_name(source)})", zorder=3, **marks)
        key = "c_fit" if stroke == "rebound" else "c_comp_fit"
        c = f"c = {quantities.text(key, fit.slope)}"
        line_label = f"{stroke}: {c}"
        (line,) = main.plot(span, fit.slope * span + fit.intercept, "-", color=ROLE_COLOURS["fit"], label=line_label)
        # one entry a stroke, its points on its line, one line of text (the intervals are in the
        # table below the figure): narrow enough for a phone
        handles.append((points, line))
        label = f"{stroke} ({legend_name(source)}): {c}"
        labels.append(label + (f"\n{note.strip()}" if note else ""))
        resid.plot(v, residuals, **marks)
        if stroke == "rebound" and paper_c is not None:
            printed = f"the paper's printed c = {quantities.text('paper_c', paper_c)}"
            (paper,) = main.plot(span, paper_c * span, "--", color=ROLE_COLOURS["paper"], label=printed)
            handles.append(paper)
            labels.append(printed)
            resid.plot(span, (paper_c - fit.slope) * span - fit.intercept, "--", color=ROLE_COLOURS["paper"])
    main.axhline(0, color=ROLE_COLOURS["reference"], lw=0.8)
    main.axvline(0, color=ROLE_COLOURS["reference"], lw=0.8)
    main.set_ylabel("damper force F (N)")
    # above the panels: inside, its entries covered the rebound points near zero speed, and a
    # user's bench file may fill any corner of the panel; three entries of one line each, the
    # points of each stroke drawn on its line, keep it to an eighth of the figure's height
    fig.legend(handles, labels, loc="outside upper left", ncols=1, handler_map={tuple: HandlerTuple(ndivide=1)})
    resid.axhline(0, color=ROLE_COLOURS["fit"], lw=1)
    resid.set_xlabel("piston velocity v (m/s)")
    resid.set_ylabel("residual (N)")
    return fig


def _curve_style(curve, index, count, samples):
    """Line keywords of a response: its mass's colour; open markers for the paper's k and c."""
    colour = curve.get("color") or mass_colour(curve.get("mass", curve["m"]))
    if curve.get("printed"):
        step = max(1, samples // 24)
        return dict(color=colour, markevery=(index * step // max(count, 1), step), zorder=4, **_PAPER_MARKS)
    if curve.get("mass") == "critical":  # thin, on top: a curve it coincides with shows beneath
        return dict(color=colour, lw=1.0, zorder=3)
    return dict(color=colour, lw=curve.get("lw", 2.4), zorder=2)


def response_figure(t, curves, title=None, reference=None):
    """Figure 4: x(t) of the free vibration for several parameter sets.

    Each curve is drawn in the colour of its mass (:func:`mass_colour`): a wide solid line, or,
    for the critical mass, a thin black one on top, so that a curve under it stays visible; a
    curve computed with the paper's printed values (``printed``) is drawn as open markers.

    Parameters
    ----------
    t : ndarray
        Times (s).
    curves : sequence of dict
        Each with keys ``m``, ``c``, ``k``, ``x0``, ``v0`` and optionally ``label`` (no legend
        entry without it), ``mass`` (the key of its colour for :func:`mass_colour`, by default
        ``m``), ``printed`` (true: open markers) and ``color`` (overrides the mass's colour).
    title : str, optional
        Drawn above the figure if given; the book's figures have none (the caption is the title).
    reference : dict, optional
        A parameter set (keys as in ``curves``); if given, a lower panel shows
        each curve's difference from it.

    Returns
    -------
    BookFigure
        Top: x(t) of each curve (mm); with ``reference``, below it each curve's x(t) less the
        reference's (mm), but for a curve equal to the reference: that is the zero line, and a
        curve close to it stays in view.

    Examples
    --------
    >>> t = np.linspace(0.0, 1.0, 51)
    >>> curves = [dict(m=m, c=700.0, k=3065.0, x0=0.1, v0=0.0, label=f"{m:g} kg") for m in (30.0, 50.0)]
    >>> fig = response_figure(t, curves, reference=dict(curves[0], label=None))
    >>> len(fig.axes), [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    (2, ['30 kg', '50 kg'])
    >>> float(fig.axes[0].get_lines()[0].get_ydata()[0])  # x0 = 0.1 m, drawn in mm
    100.0
    """
    if reference:
        fig, (ax, diff) = _new_figure((WIDTH, 4.6), 2, sharex=True, height_ratios=(2, 1))
        x_ref = model.free_response(t, reference["m"], reference["c"], reference["k"], reference["x0"], reference["v0"])
    else:
        fig, ax = _new_figure((WIDTH, 3.5))
        diff = None
    printed = [curve for curve in curves if curve.get("printed")]
    for curve in curves:
        x = model.free_response(t, curve["m"], curve["c"], curve["k"], curve["x0"], curve["v0"])
        index = printed.index(curve) if curve.get("printed") else 0
        style = _curve_style(curve, index, len(printed), len(t))
        ax.plot(t, x * 1e3, label=curve.get("label"), **style)
        if diff is not None and not np.array_equal(x, x_ref):  # the reference itself is the zero line
            diff.plot(t, (x - x_ref) * 1e3, **style)
    _reference_line(ax)
    ax.set_ylabel("displacement x (mm)")
    if title:
        ax.set_title(title)
    if any(not curve.get("label") for curve in printed):  # one legend entry for them all
        ax.plot([], [], color=ROLE_COLOURS["data"], label=PRINTED_LABEL, **_PAPER_MARKS)
    ax.legend()
    bottom = ax
    if diff is not None:
        _reference_line(diff)
        diff.set_ylabel("difference (mm)")  # each curve less the critical one
        bottom = diff
    bottom.set_xlabel("time t (s)")
    return fig


def envelope_figure(t, m, c, k, x0, v0, label, title=None, extra=(), mass="Figure 5"):
    """Figure 5: x(t) with its exponential decay envelope.

    Parameters
    ----------
    t : ndarray
        Times (s).
    m, c, k, x0, v0 : float
        The parameter set whose envelope is drawn.
    label : str
        Legend entry of that response.
    title : str, optional
        As in :func:`response_figure`.
    extra : sequence of dict
        Further responses, as in :func:`response_figure`.
    mass : float or str
        The key of the response's colour for :func:`mass_colour`.

    Returns
    -------
    BookFigure
        The responses as in :func:`response_figure` (without ``reference``), between the
        envelope :math:`\\pm R e^{-at}`, a = c/(2m) (mm), dashed.

    Examples
    --------
    >>> t = np.linspace(0.0, 3.0, 301)
    >>> fig = envelope_figure(t, 640.0, 700.0, 3065.0, 0.1, 0.0, label="640 kg")
    >>> [text.get_text()[:8] for text in fig.axes[0].get_legend().get_texts()]
    ['640 kg', 'envelope']
    """
    fig = response_figure(t, [dict(m=m, c=c, k=k, x0=x0, v0=v0, label=label, mass=mass), *extra], title)
    ax = fig.axes[0]
    env = model.decay_envelope(t, m, c, k, x0, v0) * 1e3
    ax.plot(t, env, "--", color=ROLE_COLOURS["envelope"], lw=1.2, label="envelope ±R exp(−at)", zorder=5)
    ax.plot(t, -env, "--", color=ROLE_COLOURS["envelope"], lw=1.2, zorder=5)
    ax.legend()
    return fig


def schematic_figure():
    """Figure 1: the mass-spring-damper model of the suspension, drawn as a sketch.

    Returns
    -------
    BookFigure
        The mass ``m`` on a spring ``k`` and a viscous damper ``c`` in
        parallel, with the displacement ``x`` measured upward from static
        equilibrium.

    Examples
    --------
    >>> fig = schematic_figure()
    >>> sorted(text.get_text() for text in fig.axes[0].texts)
    ['c', 'k', 'm', 'x(t)']
    """
    from matplotlib.patches import FancyArrowPatch, Rectangle

    fig, ax = _new_figure((4.2, 3.6))
    ax.set_axis_off()
    ax.set_aspect("equal")
    ax.set_xlim(-0.2, 4.2)
    ax.set_ylim(-0.5, 4.0)
    # ground with hatching
    ax.plot([0.2, 3.8], [0, 0], color="black", lw=1.5)
    for xh in np.linspace(0.3, 3.8, 15):
        ax.plot([xh - 0.2, xh], [-0.25, 0], color="black", lw=0.8)
    # mass
    ax.add_patch(Rectangle((0.6, 2.4), 2.8, 1.0, facecolor="#dde6f0", edgecolor="black", lw=1.5))
    ax.text(2.0, 2.9, "m", ha="center", va="center", fontsize=16, style="italic")
    # spring: zigzag from y = 0 to y = 2.4 at x = 1.2
    ys = np.linspace(0.35, 2.05, 13)
    xs = 1.2 + 0.22 * np.array([0, *[(-1) ** i for i in range(11)], 0])
    ax.plot([1.2, 1.2], [0, 0.35], color="black", lw=1.3)
    ax.plot(xs, ys, color="black", lw=1.3)
    ax.plot([1.2, 1.2], [2.05, 2.4], color="black", lw=1.3)
    ax.text(0.7, 1.2, "k", ha="center", va="center", fontsize=15, style="italic")
    # damper: cylinder and piston at x = 2.8
    ax.plot([2.8, 2.8], [0, 0.6], color="black", lw=1.3)
    ax.plot([2.5, 2.5, 3.1, 3.1], [1.6, 0.6, 0.6, 1.6], color="black", lw=1.3)
    ax.plot([2.58, 3.02], [1.25, 1.25], color="black", lw=2.5)
    ax.plot([2.8, 2.8], [1.25, 2.4], color="black", lw=1.3)
    ax.text(3.45, 1.1, "c", ha="center", va="center", fontsize=15, style="italic")
    # displacement arrow
    ax.add_patch(FancyArrowPatch((3.8, 2.9), (3.8, 3.8), arrowstyle="-|>", mutation_scale=14, color="black"))
    ax.plot([3.55, 4.05], [2.9, 2.9], color="black", lw=0.8, ls=":")
    ax.text(4.0, 3.45, "x(t)", ha="left", va="center", fontsize=12, style="italic")
    return fig


def _panel_label(ax, text, colour):
    ax.text(0.99, 0.95, text, transform=ax.transAxes, ha="right", va="top", color=colour, fontsize=9)


def bilinear_figure(t, cases):
    """The bilinear damper against the paper's single coefficient, one panel per mass.

    In each panel the curves have the colour of its mass: solid, one coefficient (the paper's
    model); dashed, the rebound and compression coefficients; dotted, the same with the friction
    read from the intercepts of the absorber lines, a dot where the mass sticks.

    Parameters
    ----------
    t : ndarray
        Times (s).
    cases : sequence of dict
        Each with ``label`` (named in the panel), the curves ``linear`` and ``bilinear``, arrays
        of x(t) in m (``bilinear`` None for a damper file without a compression stroke: the
        panel shows the paper's model alone), and optionally ``mass`` (the key of the colour for
        :func:`mass_colour`; without it, black), ``friction`` (x(t) in m with seal friction) and
        ``stuck`` (time in s and x in m where it sticks).

    Returns
    -------
    BookFigure
        One panel per case, in the order of ``cases``, x in mm over a shared time axis; the
        legend is in the top panel.

    Examples
    --------
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> cases = [
    ...     dict(label=f"{m:g} kg", linear=0.1 * np.cos(5 * t), bilinear=0.1 * np.cos(6 * t), mass=m)
    ...     for m in (30.0, 50.0)
    ... ]
    >>> fig = bilinear_figure(t, cases)
    >>> len(fig.axes), fig.axes[0].get_lines()[0].get_color() == mass_colour(30.0)
    (2, True)
    """
    fig, axes = _new_figure((WIDTH, 2.0 * len(cases)), len(cases), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, case in zip(axes, cases, strict=True):
        colour = mass_colour(case["mass"]) if "mass" in case else "black"
        ax.plot(t, case["linear"] * 1e3, "-", color=colour, lw=2.2, label="one coefficient (the paper's model)")
        if case.get("bilinear") is not None:
            ax.plot(t, case["bilinear"] * 1e3, "--", color=colour, lw=1.4, label="rebound and compression coefficients")
        if case.get("friction") is not None:
            label = "the same, with friction from the intercepts"
            ax.plot(t, case["friction"] * 1e3, ":", color=colour, lw=1.4, label=label)
            if case.get("stuck") is not None:
                ax.plot(case["stuck"][0], case["stuck"][1] * 1e3, "o", color=colour, markersize=5)
        _reference_line(ax)
        _panel_label(ax, case["label"], colour)
        ax.set_ylabel("x (mm)")
    axes[0].legend(loc="center right")
    axes[-1].set_xlabel("time t (s)")
    return fig


def sag_frequency_figure(masses, sag, tested, fn, marks, shock_length=None):
    """Static sag and natural frequency against the mass, with the tested range and two frequency bands.

    Parameters
    ----------
    masses : ndarray
        Masses (kg) of the curves.
    sag : ndarray
        Static sag (m) at those masses.
    tested : float
        Largest deflection of the spring test (m).
    fn : ndarray
        Natural frequency (Hz) at those masses.
    marks : sequence of tuple
        Labelled points: name, mass (kg), sag (m), natural frequency (Hz) and optionally the
        key of the point's colour for :func:`mass_colour` (by default the mass).
    shock_length : float, optional
        The length of a shock (m): if given, a dashed line at that sag, which a spring without
        preload cannot reach.

    Returns
    -------
    BookFigure
        Top: the static sag (mm, log-log) with the tested range shaded; bottom: the natural
        frequency with the bands of motion sickness and of passenger cars shaded; the points in
        both.

    Examples
    --------
    >>> masses = np.geomspace(10.0, 1000.0, 20)
    >>> sag, fn = masses * 9.80665 / 3065.0, np.sqrt(3065.0 / masses) / (2 * np.pi)
    >>> fig = sag_frequency_figure(masses, sag, 0.1, fn, [("50 kg", 50.0, 0.16, 1.24)], shock_length=0.35)
    >>> len(fig.axes), len(fig.axes[0].patches), len(fig.axes[1].patches), fig.axes[0].get_lines()[1].get_ydata()[0]
    (2, 1, 2, 350.0)
    """
    fig, (top, bottom) = _new_figure((WIDTH, 5.6), 2, sharex=True)
    top.loglog(masses, sag * 1e3, color=ROLE_COLOURS["model"])
    _band(top, 0, tested * 1e3, "tested", "deflection range of the spring test")
    if shock_length is not None:
        label = f"shock length, {quantities.text('shock_length', shock_length)} (assumed)"
        top.axhline(shock_length * 1e3, color=ROLE_COLOURS["threshold"], lw=1.0, ls="--", label=label, zorder=1)
    bottom.semilogx(masses, fn, color=ROLE_COLOURS["model"])
    _band(bottom, 0.1, 0.5, "motion sickness", "0.1-0.5 Hz: motion sickness (ISO 2631-1)")
    _band(bottom, 1.0, 1.5, "car ride", "1-1.5 Hz: passenger cars (Gillespie 1992)")
    dot = dict(marker="o", markersize=7, markeredgecolor="black", markeredgewidth=0.6, linestyle="none", zorder=4)
    for name, m, s, f, *key in marks:  # named in the legend: neighbours' labels would overlap
        colour = mass_colour(key[0] if key else m)
        top.plot(m, s * 1e3, color=colour, label=name, **dot)
        bottom.plot(m, f, color=colour, **dot)
    top.set_ylabel("static sag m g / k (mm)")
    top.set_ylim(sag.min() * 1e3 / 2, sag.max() * 1e3 * 2)
    # above the panel: inside, its many entries would cover the curve and the dots
    top.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), borderaxespad=0.2)
    _plain_log(top.yaxis)
    bottom.set_ylabel("natural frequency (Hz)")
    bottom.set_xlabel("mass m (kg)")
    bottom.set_ylim(0, max(2.0, float(fn.max()) * 1.05))
    bottom.legend(loc="upper right")
    _plain_log(bottom.xaxis, minor=True)
    return fig


#: Line styles of the curves of the dimensionless chart, one per damping ratio (greys: no mass).
_ZETA_STYLES = [
    dict(color="#000000", ls="-"),
    dict(color="#444444", ls="--"),
    dict(color="#777777", ls="-."),
    dict(color="#999999", ls=":"),
    dict(color="#555555", ls=(0, (5, 1, 1, 1, 1, 1))),
    dict(color="#888888", ls=(0, (8, 2))),
]


def transmissibility_figure(f, curves, r, zeta_curves):
    """Transmissibility against frequency for given masses, and against r for given damping ratios.

    Parameters
    ----------
    f : ndarray
        Frequencies (Hz).
    curves : sequence of tuple
        Label, T(f), resonance frequency (Hz), peak T and the key of the curve's colour for
        :func:`mass_colour` (a mass in kg or the name of one).
    r : ndarray
        Frequency ratios.
    zeta_curves : sequence of (float, ndarray)
        Damping ratio and T(r).

    Returns
    -------
    BookFigure
        Top: T(f) of each curve (log-log), a dot at its resonance; bottom: T(r) of each damping
        ratio, with the line :math:`r = \\sqrt{2}`.

    Examples
    --------
    >>> from suspension import forced
    >>> f = np.geomspace(0.1, 10.0, 50)
    >>> curve = ("50 kg", forced.transmissibility(f, 50.0, 700.0, 3065.0), *forced.resonance(50.0, 700.0, 3065.0), 50.0)
    >>> r = np.linspace(0.0, 3.0, 31)
    >>> tr = np.sqrt((1 + (0.5 * r) ** 2) / ((1 - r**2) ** 2 + (0.5 * r) ** 2))  # zeta = 0.25
    >>> fig = transmissibility_figure(f, [curve], r, [(0.25, tr)])
    >>> len(fig.axes), [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    (2, ['50 kg'])
    """
    fig, (top, bottom) = _new_figure((WIDTH, 5.0), 2)
    for label, tf, fp, tp, mass in curves:
        colour = mass_colour(mass)
        top.loglog(f, tf, color=colour, label=label)
        top.plot(fp, tp, "o", color=colour, markeredgecolor="black", markeredgewidth=0.6, zorder=4)
    _reference_line(top, 1.0)
    top.set_xlabel("road excitation frequency f (Hz)")
    top.set_ylabel("transmissibility |X/Y|")
    top.legend()
    _plain_log(top.xaxis)
    _plain_log(top.yaxis)
    for i, (zeta, tr) in enumerate(zeta_curves):
        bottom.semilogy(r, tr, label=rf"$\zeta$ = {zeta:g}", lw=1.4, **_ZETA_STYLES[i % len(_ZETA_STYLES)])
    _reference_line(bottom, 1.0)
    bottom.axvline(np.sqrt(2), color=ROLE_COLOURS["threshold"], lw=0.8, ls=":")
    bottom.set_xlabel("frequency ratio r")  # r = ω/ωn, which the text defines
    bottom.set_ylabel("transmissibility |X/Y|")
    bottom.legend()
    _plain_log(bottom.yaxis)
    return fig


def ride_figure(ride, title=None, mass="per shock"):
    """A ride over a random road: road elevation, and body acceleration unweighted and weighted.

    Parameters
    ----------
    ride : dict
        From :func:`suspension.comfort.simulate_ride`.
    title : str, optional
        As in :func:`response_figure`.
    mass : float or str
        The key of the body's colour for :func:`mass_colour`.

    Returns
    -------
    BookFigure
        The long traces are rasterized (at twice the size shown) inside the SVG.

    Examples
    --------
    >>> from suspension import comfort
    >>> ride = comfort.simulate_ride(43.5, 700.0, 3065.0, "A", duration=1.0)
    >>> fig = ride_figure(ride)
    >>> len(fig.axes), [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    (2, ['road elevation', 'body displacement'])
    """
    fig, (top, bottom) = _new_figure((WIDTH, 4.0), 2, sharex=True)
    t, colour = ride["t"], mass_colour(mass)
    dense = dict(rasterized=len(t) > 2000)
    top.plot(t, ride["road"] * 1e3, color=ROLE_COLOURS["road"], lw=0.8, label="road elevation", **dense)
    top.plot(t, ride["x"] * 1e3, color=colour, lw=1.2, label="body displacement", **dense)
    top.set_ylabel("mm")
    if title:
        top.set_title(title)
    # the legends above their panels: the ride fills each panel from side to side
    top.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=2, borderaxespad=0.2)
    unweighted = f"body acceleration (r.m.s. {quantities.text('a_rms_ride', ride['rms'])})"
    # unweighted in grey, opaque: a pale (translucent) trace was lost in the dark theme's inversion
    bottom.plot(t, ride["acc"], color=ROLE_COLOURS["unweighted"], lw=0.6, label=unweighted, **dense)
    weighted = f"comfort-weighted (r.m.s. {quantities.text('aw', ride['rms_w'])})"
    bottom.plot(t, ride["acc_w"], color=colour, lw=0.8, label=weighted, **dense)
    bottom.set_ylabel("m/s²")
    bottom.set_xlabel("time t (s)")
    bottom.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=1, borderaxespad=0.2)
    return fig


def quarter_car_gain_figure(
    f, one_mass, quarter, hop, band, title=None, parting=None, apart=0.1, mass="per shock", peak=None
):
    """Body-acceleration gain of the one-mass model and of the quarter car against frequency.

    Both curves have the colour of the sprung mass: solid, the one-mass model (the paper's);
    dashed, the quarter car.

    Parameters
    ----------
    f : ndarray
        Frequencies (Hz) of the curves, positive and increasing.
    one_mass, quarter : ndarray
        Body acceleration per unit road displacement ((m/s^2)/m) at ``f``: of the one-mass model
        (:func:`suspension.forced.acceleration_gain`) and of the quarter car
        (:func:`suspension.quarter_car.body_acceleration_gain`).
    hop : float
        Frequency of the wheel mode (Hz), marked by a dash-dotted line labelled "wheel mode":
        the natural frequency of the quarter car's wheel mode (:func:`suspension.quarter_car.modes`),
        or the uncoupled wheel-hop estimate (:func:`suspension.quarter_car.wheel_hop_frequency`).
    band : tuple of float
        Lowest and highest frequency (Hz) of the road band at the speed, shaded.
    title : str, optional
        As in :func:`response_figure`.
    parting : float, optional
        The frequency (Hz) where the two curves first differ by ``apart``, marked dotted if given.
    apart : float
        The relative difference of the two gains at ``parting`` (0.1: 10 %), for its legend entry.
    mass : float or str
        The key of the curves' colour for :func:`mass_colour`.
    peak : tuple of float, optional
        ``(frequency in Hz, ratio)`` of the largest ratio of the two gains, marked in the bottom
        panel if given.

    Returns
    -------
    BookFigure
        Top: the two gains (log-log); bottom: the quarter car's gain over the one-mass gain.

    Examples
    --------
    >>> from suspension import forced, quarter_car
    >>> f = np.geomspace(0.1, 100.0, 50)
    >>> one = forced.acceleration_gain(f, 43.5, 700.0, 3065.0)
    >>> quarter = quarter_car.body_acceleration_gain(f, 43.5, 7.5, 3065.0, 700.0, 75e3)
    >>> hop = float(quarter_car.wheel_hop_frequency(7.5, 3065.0, 75e3))
    >>> fig = quarter_car_gain_figure(f, one, quarter, hop, (0.2, 40.0))
    >>> labels = [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    >>> len(fig.axes), labels[1:]
    (2, ['wheel mode, 16.2\xa0Hz', "one mass (the paper's model)", 'quarter car'])
    """
    fig, (top, bottom) = _new_figure((WIDTH, 5.3), 2, sharex=True, height_ratios=(3, 2))
    colour = mass_colour(mass)
    for ax in (top, bottom):
        _band(ax, *band, "road band", "road band (ISO 8608) at this speed", vertical=True)
        hop_label = f"wheel mode, {quantities.text('f_wheel', hop)}"  # f_hop, the wheel hop, is uncoupled
        ax.axvline(hop, color=ROLE_COLOURS["wheel hop"], lw=1.0, ls="-.", label=hop_label)
        if parting is not None:
            label = f"{quantities.text('gain_part', apart)} apart, {quantities.text('f_part', parting)}"
            ax.axvline(parting, color=ROLE_COLOURS["threshold"], lw=1.0, ls=":", label=label)
    top.loglog(f, one_mass, "-", color=colour, lw=2.2, label="one mass (the paper's model)")
    top.loglog(f, quarter, "--", color=colour, lw=1.4, label="quarter car")
    top.set_ylabel("body acceleration / road\n((m/s²)/m)")
    if title:
        top.set_title(title)
    top.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), borderaxespad=0.2)  # above: clear of the curves
    bottom.semilogx(f, quarter / one_mass, "--", color=colour, lw=1.4)
    if peak is not None:
        at, ratio = peak
        label = f"largest, {quantities.text('gain_ratio', ratio)} at {quantities.text('f_ratio_max', at)}"
        (marker,) = bottom.plot([at], [ratio], "o", color=colour, markersize=5, label=label)
        bottom.legend(handles=[marker], loc="lower left")
    _reference_line(bottom, 1.0)
    bottom.set_yscale("log")
    bottom.set_ylabel("quarter car / one mass")
    bottom.set_xlabel("frequency f (Hz)")
    for axis in (top.xaxis, top.yaxis, bottom.xaxis, bottom.yaxis):
        _plain_log(axis)
    return fig
