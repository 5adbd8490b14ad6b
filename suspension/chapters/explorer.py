"""The explorer of the free response: its starting values, its controls, what its text quotes, its HTML.

The explorer starts at the spring rate and rebound damping coefficient fitted to the bench files
in force (so that a reader's own files open in it), at the paper's critical mass and initial
conditions; a button resets it to the paper's printed values. It computes in the browser with
``notebooks/explorer.js`` (read here, and recorded as an input of the page, so that the book
re-executes the page when the file changes). Displacements are in mm, as in every other figure.

Its text quotes the damping ratio and the first overshoot of each of the paper's masses; its
printed stand-in draws their curves.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> r.masses, round(r.zeta_50_paper, 5), round(r.overshoot_50_paper * r.paper_start["x0"], 2)
((30.0, 40.0, 50.0, 640.0), 0.89406, 0.19)
>>> round(r.k_fit, 1), round(r.c_fit, 1), r.time_shown, r.y_span
(3065.8, 697.8, 8.0, 110.0)
"""

import dataclasses
import math
import re

import numpy as np

from .. import inputs, measures, model, paper
from . import bench as _bench

__all__ = [
    "JS",
    "POINTS",
    "TIME_MARGIN",
    "Y_MARGIN",
    "Explorer",
    "nice_ceiling",
    "page",
    "results",
    "sliders_of",
    "standalone_html",
]

#: The callback of the page's sliders and buttons, beside the notebook.
JS = inputs.ROOT / "notebooks" / "explorer.js"
#: The points of each curve.
POINTS = 601
#: The shown time fits the slowest decay of the starting curves: this many times its settling time.
TIME_MARGIN = 1.1
#: The displacement axis spans this many times the largest |x0| of the starting curves.
Y_MARGIN = 1.1

#: The buttons beside the mass buttons: label, and name (the action of explorer.js, less ``reset-``).
_ACTIONS = (
    ("c²/4k", "critical"),
    ("Pin", "pin"),
    ("Clear pins", "clear"),
    ("Fit axes", "fit"),
    ("Paper's values", "reset-paper"),
    ("Fitted values", "reset-fitted"),
)
#: The texts under the plot: argument of explorer.js, and name.
_TEXTS = {"readout": "readout", "message": "message", "pinnedList": "pins"}
#: The paper's four cases on the plot (Okabe-Ito colours, four dashes).
_CASE_COLOURS = ("#E69F00", "#009E73", "#CC79A7", "#D55E00")
_CASE_DASHES = ("dashed", "dotted", "dashdot", "dashed")

_UUID = r"[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}"
#: On screen the printed stand-in is hidden; in print, the live explorer. The theme's "Back to
#: top" button, fixed at 90 % of the window's height, would cover whichever control is there
#: (at 400 px, the last slider once the page is scrolled to its end): this page has none.
_STYLE = (
    "<style>@media screen { .tag_explorer-print { display: none; } }"
    " @media print { .explorer-live { display: none; } }"
    " #pst-back-to-top { display: none !important; }</style>"
)


def nice_ceiling(value):
    """The smallest of 1, 2, 5 times a power of ten that is at least ``value`` (positive).

    Parameters
    ----------
    value : float
        A positive number.

    Returns
    -------
    float
        The ceiling: the end of a slider that must reach ``value``.

    Examples
    --------
    >>> nice_ceiling(2039.2), nice_ceiling(20000.0), nice_ceiling(0.03)
    (5000.0, 20000.0, 0.05)
    """
    power = 10.0 ** math.floor(math.log10(value))
    for step in (1.0, 2.0, 5.0, 10.0):
        if step * power >= value * (1 - 1e-12):
            return float(f"{step * power:.12g}")
    raise AssertionError(value)  # pragma: no cover: 10 * power > value always


@dataclasses.dataclass(frozen=True)
class Explorer:  # numpydoc ignore=EX01
    """What the explorer page starts from and quotes.

    Attributes
    ----------
    spring_csv, damper_csv, bench_files : suspension.chapters.bench.Name
        The bench files read, shown literally.
    bench_status : str
        What the files are (:func:`suspension.chapters.bench.status`).
    k_fit, c_fit : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m): the starting values.
    masses : tuple of float
        The paper's masses, for the buttons, the overlay and the printed figure (kg).
    time_shown : float
        The time shown at first (s): :data:`TIME_MARGIN` times the slowest 2 % settling time of
        the paper's four cases and of the starting curve, rounded up to a whole second.
    t : numpy.ndarray
        The times of the curve at first (s).
    m_critical_paper : float
        c²/4k with the paper's values (kg).
    zeta_30_paper, zeta_40_paper, zeta_50_paper, zeta_640_paper : float
        The damping ratio at each of the paper's masses, the paper's k and c.
    overshoot_50_paper, overshoot_640_paper : float
        The first overshoot after release from rest at 50 and 640 kg, as a share of x0.
    settling_640_paper : float
        The 2 % settling time at 640 kg with the paper's values (s), the slowest of its cases.
    """

    spring_csv: _bench.Name
    damper_csv: _bench.Name
    bench_files: _bench.Name
    bench_status: str
    k_fit: float
    c_fit: float
    masses: tuple
    time_shown: float
    t: np.ndarray
    m_critical_paper: float
    zeta_30_paper: float
    zeta_40_paper: float
    zeta_50_paper: float
    zeta_640_paper: float
    overshoot_50_paper: float
    overshoot_640_paper: float
    settling_640_paper: float

    @property
    def y_span(self):  # numpydoc ignore=RT01,EX01
        """The displacement axis runs at first from ``-y_span`` to ``y_span`` (mm): no curve from rest leaves |x0|."""
        return round(Y_MARGIN * abs(paper.X0) * 1e3, 9)

    @property
    def code(self):  # numpydoc ignore=RT01,EX01
        """The JavaScript of the callback (:data:`JS`), which :func:`results` recorded as an input."""
        return JS.read_text(encoding="utf-8")

    @property
    def paper_start(self):  # numpydoc ignore=RT01,EX01
        """The paper's printed values: ``m`` (its critical mass, kg), ``c``, ``k``, ``x0`` (mm), ``v0`` (m/s)."""
        return dict(m=paper.CRITICAL_MASS, c=paper.C, k=paper.K, x0=paper.X0 * 1e3, v0=paper.V0)

    @property
    def start(self):  # numpydoc ignore=RT01,EX01
        """The sliders' starting values: the paper's, with the fitted ``k`` and ``c``."""
        return {**self.paper_start, "c": self.c_fit, "k": self.k_fit}

    @property
    def curves(self):  # numpydoc ignore=RT01,EX01
        """The paper's four cases (x0 in m), for :func:`suspension.plots.response_figure`."""
        s = {**self.paper_start, "x0": paper.X0}
        return [{**s, "m": mass, "label": f"{mass:g} kg"} for mass in self.masses]


def sliders_of(r):
    """The explorer's sliders, each able to reach the starting values of ``r``.

    Parameters
    ----------
    r : Explorer
        The page's results.

    Returns
    -------
    list of tuple
        ``(argument of explorer.js, name, title, start, end, step, value)``, one per slider.

    Examples
    --------
    >>> from suspension import inputs
    >>> [row[:2] + row[3:5] for row in sliders_of(results(inputs.current({})))][:3]
    [('mass', 'm', 1.0, 800.0), ('damping', 'c', 0.0, 5000.0), ('stiffness', 'k', 100.0, 20000.0)]
    """
    s = r.start
    return [
        ("mass", "m", "mass m (kg)", 1.0, 800.0, 0.1, s["m"]),
        ("damping", "c", "damping c (N s/m)", 0.0, max(5000.0, nice_ceiling(2 * s["c"])), 1.0, s["c"]),
        ("stiffness", "k", "stiffness k (N/m)", 100.0, max(20000.0, nice_ceiling(2 * s["k"])), 5.0, s["k"]),
        ("x0", "x0", "initial displacement x0 (mm)", -200.0, 200.0, 1.0, s["x0"]),
        ("v0", "v0", "initial velocity v0 (m/s)", -2.0, 2.0, 0.01, s["v0"]),
        ("duration", "duration", "time shown (s)", 0.5, max(10.0, r.time_shown), 0.1, r.time_shown),
    ]


def results(inp):  # numpydoc ignore=EX01
    """The explorer's starting values and quoted numbers; records the callback's file as an input.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force: the bench files whose fitted k and c the explorer starts from.

    Returns
    -------
    Explorer
        The page's results.
    """
    inputs.record_file(JS, inputs.sha256(JS))
    b = _bench.bench(inp)
    c, k = paper.C, paper.K

    def zeta(m):
        return float(model.damping_ratio(m, c, k))

    masses = tuple(sorted({*paper.FIG4_MASSES, paper.CRITICAL_MASS, paper.FIG5_MASS}))
    settling = [measures.settling_time(m, c, k, paper.X0, paper.V0) for m in masses]
    settling.append(measures.settling_time(paper.CRITICAL_MASS, b.c, b.k, paper.X0, paper.V0))
    time_shown = float(math.ceil(TIME_MARGIN * max(settling)))
    return Explorer(
        spring_csv=_bench.Name(b.spring_source.name),
        damper_csv=_bench.Name(b.damper_source.name),
        bench_files=b.files,
        bench_status=b.status,
        k_fit=b.k,
        c_fit=b.c,
        masses=masses,
        time_shown=time_shown,
        t=np.linspace(0.0, time_shown, POINTS),
        m_critical_paper=float(model.critical_mass(c, k)),
        zeta_30_paper=zeta(30.0),
        zeta_40_paper=zeta(paper.CRITICAL_MASS),
        zeta_50_paper=zeta(50.0),
        zeta_640_paper=zeta(paper.FIG5_MASS),
        overshoot_50_paper=float(measures.overshoot(50.0, c, k)),
        overshoot_640_paper=float(measures.overshoot(paper.FIG5_MASS, c, k)),
        settling_640_paper=float(measures.settling_time(paper.FIG5_MASS, c, k, paper.X0, paper.V0)),
    )


def _plot(r, wide):
    """The plot, its four sources and its renderers; the curves are drawn by explorer.js."""
    from bokeh.models import ColumnDataSource, Legend, LegendItem, Range1d
    from bokeh.plotting import figure

    # explorer.js draws the curves as the page loads: a curve stored here would carry this
    # machine's last bits into the page, which nbval compares on the next machine
    zero = 0.0 * r.t
    sources = {
        "source": ColumnDataSource({"t": r.t, "x": zero}, name="response"),
        "caseSource": ColumnDataSource({"t": r.t, **{f"x{m:g}": zero for m in r.masses}}, name="cases"),
        "envelopeSource": ColumnDataSource({"t": r.t, "upper": zero, "lower": zero}, name="envelope"),
        "pinnedSource": ColumnDataSource({k: [] for k in ("xs", "ys", "m", "c", "k", "x0", "v0")}, name="pinned"),
    }
    plot = figure(
        height=320,
        x_range=Range1d(0.0, r.time_shown, name="x-range"),
        y_range=Range1d(-r.y_span, r.y_span, name="y-range"),
        x_axis_label="time t (s)",
        y_axis_label="displacement x (mm)",
        tools="pan,box_zoom,reset,save",
        name="plot",
        **wide,
    )
    grey = plot.multi_line("xs", "ys", source=sources["pinnedSource"], color="#777777", width=2)
    styles = zip(r.masses, _CASE_COLOURS, _CASE_DASHES, strict=True)
    cases = [
        plot.line("t", f"x{m:g}", source=sources["caseSource"], color=color, dash=dash, width=2, visible=False)
        for m, color, dash in styles
    ]
    bounds = [
        plot.line("t", side, source=sources["envelopeSource"], color="#56B4E9", dash="dotted", width=1.5, visible=False)
        for side in ("upper", "lower")
    ]
    line = plot.line("t", "x", source=sources["source"], line_width=2.5, color="#0072B2")
    items = {
        "current": LegendItem(label="current settings", renderers=[line]),
        "pinned": LegendItem(label="pinned", renderers=[grey], visible=False),
        "cases": [
            LegendItem(label=f"paper, {m:g} kg", renderers=[line], visible=False)
            for m, line in zip(r.masses, cases, strict=True)
        ],
        "envelope": LegendItem(label="decay envelope", renderers=bounds, visible=False),
    }
    shown = [items["current"], items["pinned"], *items["cases"], items["envelope"]]
    plot.add_layout(Legend(items=shown, ncols=2, location="top_left", padding=4, spacing=2), "below")
    drawn = {"caseLines": cases, "envelopeLines": bounds, "legendItems": items}
    return plot, {**sources, **drawn, "xRange": plot.x_range, "yRange": plot.y_range}


def page(r):
    """The explorer as HTML for the page (:func:`standalone_html`): plot, readouts, buttons, sliders.

    Every slider, button and check box runs :data:`JS` with an ``action`` naming it (``update``,
    ``preset``, ``critical``, ``paper``, ``fitted``, ``pin``, ``clear``, ``fit``), and the page
    runs it once as it loads. Bokeh is imported here only.

    Parameters
    ----------
    r : Explorer
        The page's results.

    Returns
    -------
    str
        The HTML, the same at every execution.

    Examples
    --------
    >>> from suspension import inputs
    >>> html = page(results(inputs.current({})))
    >>> [label in html for label in ("Pin", "Clear pins", "Fit axes", "Fitted values")], "cdn.bokeh.org" in html
    ([True, True, True, True], False)
    """
    from bokeh.document import Document
    from bokeh.layouts import column, row
    from bokeh.models import Button, CheckboxGroup, CustomJS, Div, Slider

    wide = {"sizing_mode": "stretch_width"}
    sliders = {
        key: Slider(name=name, title=title, start=lo, end=hi, step=step, value=v, **wide)
        for key, name, title, lo, hi, step, v in sliders_of(r)
    }
    plot, drawn = _plot(r, wide)
    texts = {key: Div(text="", name=name, visible=key == "readout", **wide) for key, name in _TEXTS.items()}
    overlays = CheckboxGroup(labels=["the paper's four cases", "decay envelope"], name="overlays")
    start = {"time_shown": r.time_shown, "y_span": r.y_span, "time_margin": TIME_MARGIN, "y_margin": Y_MARGIN}
    fitted = {"c": r.c_fit, "k": r.k_fit}
    args = {**drawn, **texts, **sliders, "overlays": overlays, "masses": list(r.masses), "start": start}
    args.update(paper=r.paper_start, fitted=fitted)

    def callback(action, **more):
        return CustomJS(args={**args, "action": action, **more}, code=r.code)

    redraw = callback("update")
    for widget in sliders.values():
        widget.js_on_change("value", redraw)
    overlays.js_on_change("active", redraw)

    def button(label, name, action, **more):
        b = Button(label=label, name=name)
        b.js_on_click(callback(action, **more))
        return b

    masses = [button(f"{m:g} kg", f"preset-{m:g}", "preset", preset=m) for m in r.masses]
    actions = [button(label, name, name.removeprefix("reset-")) for label, name in _ACTIONS]
    flex = {"styles": {"flex-wrap": "wrap", "gap": "4px"}, **wide}
    controls = [row(*masses, **flex), row(*actions, **flex), overlays]
    layout = column(plot, *texts.values(), *controls, *sliders.values(), **wide)
    document = Document()
    document.add_root(layout)
    document.js_on_event("document_ready", redraw)  # the readout, and the curves
    return standalone_html(layout)


def standalone_html(layout):
    """A Bokeh layout as HTML that needs no server and no network, the same at every execution.

    Bokeh's JavaScript is inlined (the page works from ``file://``), and Bokeh's random element
    ids are replaced by ``explorer-0``, ``explorer-1``, ... in order of appearance, so that a
    re-execution stores the same output. Bokeh is imported here only: ``suspension`` does not
    need it.

    Parameters
    ----------
    layout : bokeh.model.Model
        The explorer's root, already added to a document.

    Returns
    -------
    str
        The HTML: a style that hides the printed stand-in on screen and this explorer in print,
        and the explorer in a ``div`` of class ``explorer-live``.

    Examples
    --------
    >>> from bokeh.models import Div
    >>> html = standalone_html(Div(text="hello"))
    >>> html.startswith("<style>") and 'id="explorer-0"' in html, re.search(_UUID, html)
    (True, None)
    """
    from bokeh.embed import components
    from bokeh.embed.bundle import bundle_for_objs_and_resources
    from bokeh.resources import INLINE

    script, div = components(layout)
    bundle = "".join(bundle_for_objs_and_resources([layout], INLINE))
    html = f'{_STYLE}<div class="explorer-live">{bundle}{div}{script}</div>'
    ids = {u: f"explorer-{i}" for i, u in enumerate(dict.fromkeys(re.findall(_UUID, html)))}
    return re.sub(_UUID, lambda match: ids[match.group(0)], html)
