"""The figures plot what they say: their line data against independent computations."""

import pathlib
import re

import numpy as np
import pytest

from suspension import plots, quantities
from suspension.data import load_damper_test, load_spring_test
from suspension.fit import damping_coefficients, spring_rate

from . import load_extension, reads_the_build
from .reference import relative_error, response
from .test_fit import exact_fit

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
K, C = 3065.0, 700.0


def _lines(ax):
    return {line.get_label(): line for line in ax.get_lines()}


def test_figure_2_plots_the_csv_and_its_least_squares_line():
    df = load_spring_test(DATA / "spring_test.csv")
    fig = plots.spring_figure(df, spring_rate(df))
    main, resid = fig.axes
    points, line = main.get_lines()[:2]
    np.testing.assert_array_equal(points.get_xdata(), df.displacement_m.to_numpy() * 1e3)
    np.testing.assert_array_equal(points.get_ydata(), df.force_N.to_numpy())
    slope, intercept, *_ = exact_fit(df.displacement_m, df.force_N)
    np.testing.assert_allclose(line.get_ydata(), slope * line.get_xdata() / 1e3 + intercept, rtol=1e-12)
    assert f"k = {float(slope):.1f}\xa0N/m" in line.get_label()
    residuals = resid.get_lines()[-1].get_ydata()
    np.testing.assert_allclose(residuals, df.force_N - (slope * df.displacement_m + intercept), atol=1e-9)


def test_the_paper_s_lines_are_drawn_against_the_fits_on_the_scale_of_the_residuals():
    """Figures 2 and 3: the printed slope's line less the fitted line, dashed under the residuals."""
    spring = load_spring_test(DATA / "spring_test.csv")
    (resid_line,) = [
        line
        for line in plots.spring_figure(spring, spring_rate(spring), paper_k=K).axes[1].get_lines()
        if line.get_linestyle() == "--"
    ]
    slope, intercept, *_ = exact_fit(spring.displacement_m, spring.force_N)
    x = resid_line.get_xdata() / 1e3
    np.testing.assert_allclose(resid_line.get_ydata(), K * x - (float(slope) * x + float(intercept)), atol=1e-9)
    assert resid_line.get_xdata()[0] == 0.0 and resid_line.get_xdata()[-1] >= spring.displacement_m.max() * 1e3
    damper = load_damper_test(DATA / "damper_test.csv")
    (resid_line,) = [
        line
        for line in plots.damper_figure(damper, damping_coefficients(damper), paper_c=C).axes[1].get_lines()
        if line.get_linestyle() == "--"
    ]
    rebound = damper[damper.stroke == "rebound"]
    slope, intercept, *_ = exact_fit(rebound.velocity_m_per_s, rebound.force_N)
    v = resid_line.get_xdata()
    np.testing.assert_allclose(resid_line.get_ydata(), C * v - (float(slope) * v + float(intercept)), atol=1e-9)
    assert v.max() >= rebound.velocity_m_per_s.max() and v.min() == 0.0
    # without the paper's values, no such line
    assert not [
        ln for ln in plots.spring_figure(spring, spring_rate(spring)).axes[1].get_lines() if ln.get_linestyle() == "--"
    ]


def test_figure_3_plots_both_strokes_with_their_lines():
    df = load_damper_test(DATA / "damper_test.csv")
    fig = plots.damper_figure(df, damping_coefficients(df))
    lines = _lines(fig.axes[0])
    for stroke in ("rebound", "compression"):
        rows = df[df.stroke == stroke]
        (points,) = [line for label, line in lines.items() if label.startswith(f"{stroke} (")]
        np.testing.assert_array_equal(points.get_ydata(), rows.force_N.to_numpy())
        (fitted,) = [line for label, line in lines.items() if label.startswith(f"{stroke}: c =")]
        slope, intercept, *_ = exact_fit(rows.velocity_m_per_s, rows.force_N)
        np.testing.assert_allclose(fitted.get_ydata(), slope * fitted.get_xdata() + intercept, rtol=1e-12)


def test_figure_4_curves_are_the_exact_responses():
    t = np.linspace(0, 2, 81)
    curves = [dict(m=m, c=C, k=K, x0=0.1, v0=0.0, label=f"{m} kg") for m in (30.0, 40.0, 50.0)]
    reference = dict(m=C * C / (4 * K), c=C, k=K, x0=0.1, v0=0.0)
    fig = plots.response_figure(t, [*curves, dict(reference, label="critical")], reference=reference)
    top, bottom = fig.axes
    x_ref = response(t, reference["m"], C, K, 0.1, 0.0)
    # below: the three differences and the zero line, not the reference's own difference over it
    assert len(top.get_lines()) == 5 and len(bottom.get_lines()) == 4
    assert [line.get_xydata()[:, 1].tolist() for line in bottom.get_lines()[3:]] == [[0.0, 0.0]]
    for m, line, diff in zip((30.0, 40.0, 50.0), top.get_lines(), bottom.get_lines(), strict=False):
        ref = response(t, m, C, K, 0.1, 0.0)
        assert relative_error(line.get_ydata() / 1e3, ref) < 1e-12
        np.testing.assert_allclose(diff.get_ydata() / 1e3, ref - x_ref, atol=1e-14)


def test_figure_5_envelope_bounds_the_response_and_touches_it():
    t = np.linspace(0, 12, 4001)
    fig = plots.envelope_figure(t, 640.0, C, K, 0.1, 0.0, label="640 kg")
    lines = _lines(fig.axes[0])
    x = lines["640 kg"].get_ydata()
    (env,) = [line for label, line in lines.items() if label.startswith("envelope")]
    upper = env.get_ydata()
    a = C / (2 * 640.0)
    wd = np.sqrt(K / 640.0 - a * a)
    amplitude = np.hypot(0.1, a * 0.1 / wd) * 1e3  # R = sqrt(x0^2 + ((v0 + a x0)/wd)^2), in mm
    np.testing.assert_allclose(upper, amplitude * np.exp(-a * t), rtol=1e-14)
    assert np.all(np.abs(x) <= upper * (1 + 1e-12))
    assert np.max(np.abs(x) / upper) > 0.9999  # touches once per half period


def test_figure_1_draws():
    fig = plots.schematic_figure()
    labels = {text.get_text() for text in fig.axes[0].texts}
    assert labels == {"m", "k", "c", "x(t)"}


def test_envelope_rejects_non_oscillating_motion():
    from suspension.model import decay_envelope

    with pytest.raises(ValueError, match=r"underdamped motion only, got zeta=1\.15"):
        decay_envelope(1.0, 30.0, C, K)


def test_figures_beyond_the_paper_plot_their_inputs():
    from scipy import signal

    from suspension import comfort, forced, measures

    t = np.linspace(0, 1, 11)
    fig = plots.bilinear_figure(t, [dict(label="a", linear=t * 0.1, bilinear=t * 0.2)])
    lin, bil = fig.axes[0].get_lines()[:2]
    np.testing.assert_allclose(lin.get_ydata(), t * 100, rtol=1e-15)
    np.testing.assert_allclose(bil.get_ydata(), t * 200, rtol=1e-15)
    fig = plots.bilinear_figure(t, [dict(label="a", linear=t * 0.1, bilinear=None)])  # no compression stroke
    assert [text.get_text() for text in fig.axes[0].get_legend().get_texts()] == ["one coefficient (the paper's model)"]

    masses = np.geomspace(10, 1000, 20)
    fig = plots.sag_frequency_figure(
        masses, measures.static_sag(masses, K), 300 / K, np.sqrt(K / masses) / (2 * np.pi), [("x", 50.0, 0.16, 1.2)]
    )
    np.testing.assert_allclose(fig.axes[0].get_lines()[0].get_ydata(), masses * 9.80665 / K * 1e3, rtol=1e-14)

    f = np.geomspace(0.1, 10, 50)
    _, h = signal.freqresp(signal.lti([C, K], [50.0, C, K]), w=2 * np.pi * f)
    curve = ("50 kg", forced.transmissibility(f, 50.0, C, K), *forced.resonance(50.0, C, K), 50.0)
    fig = plots.transmissibility_figure(f, [curve], np.linspace(0, 3, 5), [(0.25, np.ones(5))])
    np.testing.assert_allclose(fig.axes[0].get_lines()[0].get_ydata(), np.abs(h), rtol=1e-12)

    ride = comfort.simulate_ride(50.0, C, K, "A", duration=5.0)
    fig = plots.ride_figure(ride)
    np.testing.assert_array_equal(fig.axes[1].get_lines()[1].get_ydata(), ride["acc_w"])


def test_the_quarter_car_figure_plots_both_gains_and_their_ratio():
    from suspension import forced, quarter_car

    f = np.geomspace(0.1, 100.0, 50)
    one = forced.acceleration_gain(f, 43.5, 700.0, 3065.0)
    quarter = quarter_car.body_acceleration_gain(f, 43.5, 7.5, 3065.0, 700.0, 75e3)
    hop = float(quarter_car.wheel_hop_frequency(7.5, 3065.0, 75e3))
    fig = plots.quarter_car_gain_figure(f, one, quarter, hop, (0.2, 40.0), parting=2.0, apart=0.05, peak=(10.8, 1.33))
    top, bottom = fig.axes
    curves = {line.get_label(): line.get_ydata() for line in top.get_lines()}
    assert "5\xa0% apart, 2.0\xa0Hz" in curves
    marked = {line.get_label(): line.get_xydata().tolist() for line in bottom.get_lines()}
    assert marked["largest, 133\xa0% at 10.8\xa0Hz"] == [[10.8, 1.33]]
    np.testing.assert_array_equal(curves["one mass (the paper's model)"], one)
    np.testing.assert_array_equal(curves["quarter car"], quarter)
    assert f"wheel mode, {hop:.1f}\xa0Hz" in curves
    (ratio,) = [line.get_ydata() for line in bottom.get_lines() if len(line.get_ydata()) == f.size]
    np.testing.assert_allclose(ratio, quarter / one, rtol=1e-15)


# --- One figure style -------------------------------------------------------------------------

#: The colour of each mass in every figure: the Okabe-Ito palette as published (Okabe and Ito,
#: "Color Universal Design", 2008), typed here from the palette, not from suspension.plots.
BOOK_MASSES = {
    30.0: "#E69F00",  # orange
    40.0: "#56B4E9",  # sky blue
    50.0: "#009E73",  # bluish green
    "critical": "#000000",
    "Figure 5": "#0072B2",  # blue
    "per shock": "#CC79A7",  # reddish purple
}
M_CRITICAL = C * C / (4 * K)
M_FIG5 = C * C / (4 * K * 0.25**2)
M_SHOCK = 43.5
VALUE = {"critical": M_CRITICAL, "Figure 5": M_FIG5, "per shock": M_SHOCK}


def _value(key):
    return VALUE.get(key, key)


def _hex(colour):
    from matplotlib.colors import to_hex

    return to_hex(colour).upper()


def _book_figures():
    """Every plotting function of suspension.plots, on the book's masses.

    Returns (name, figure, {mass key: the lines that must have its colour}).
    """
    from suspension import comfort, forced, quarter_car

    spring, damper = load_spring_test(DATA / "spring_test.csv"), load_damper_test(DATA / "damper_test.csv")
    figures = [
        ("schematic", plots.schematic_figure(), {}),
        ("spring", plots.spring_figure(spring, spring_rate(spring), paper_k=K), {}),
        ("damper", plots.damper_figure(damper, damping_coefficients(damper), paper_c=C), {}),
    ]
    t = np.linspace(0, 2, 401)
    fig4 = [30.0, 40.0, 50.0]
    curves = [dict(m=m, c=C, k=K, x0=0.1, v0=0.0, mass=m, label=f"{m:g} kg") for m in fig4]
    curves += [dict(m=m, c=700.0, k=3065.0, x0=0.1, v0=0.0, mass=m, printed=True) for m in fig4]
    critical = dict(m=M_CRITICAL, c=C, k=K, x0=0.1, v0=0.0)
    curves.append(dict(critical, mass="critical", label="critical"))
    fig = plots.response_figure(t, curves, reference=critical)
    top, bottom = fig.axes
    lines = {m: [top.get_lines()[i], top.get_lines()[i + 3], bottom.get_lines()[i]] for i, m in enumerate(fig4)}
    lines["critical"] = [top.get_lines()[6]]
    figures.append(("response", fig, lines))

    fig = plots.envelope_figure(np.linspace(0, 12, 601), M_FIG5, C, K, 0.1, 0.0, label="Figure 5")
    figures.append(("envelope", fig, {"Figure 5": [_lines(fig.axes[0])["Figure 5"]]}))

    keys = [*fig4, "per shock", "Figure 5"]
    masses = np.geomspace(10, 1000, 50)
    marks = [(str(key), _value(key), _value(key) * 9.80665 / K, np.sqrt(K / _value(key)) / 6.283, key) for key in keys]
    fig = plots.sag_frequency_figure(masses, masses * 9.80665 / K, 0.1, np.sqrt(K / masses) / 6.283, marks)
    dots = [line for line in fig.axes[0].get_lines() if len(line.get_xdata()) == 1]
    dots_below = [line for line in fig.axes[1].get_lines() if len(line.get_xdata()) == 1]
    figures.append(("sag", fig, {key: [dots[i], dots_below[i]] for i, key in enumerate(keys)}))

    f = np.geomspace(0.1, 20, 200)
    curves = [
        (str(key), forced.transmissibility(f, _value(key), C, K), *forced.resonance(_value(key), C, K), key)
        for key in keys
    ]
    fig = plots.transmissibility_figure(f, curves, np.linspace(0, 3, 61), [(z, np.ones(61)) for z in (0.1, 0.25, 1.0)])
    top = fig.axes[0].get_lines()
    figures.append(("transmissibility", fig, {key: [top[2 * i], top[2 * i + 1]] for i, key in enumerate(keys)}))

    x = np.linspace(0, 1, 11)
    cases = [
        dict(label=str(key), linear=x, bilinear=x, friction=x, stuck=(0.5, 0.0), mass=key)
        for key in (50.0, "Figure 5", "per shock")
    ]
    fig = plots.bilinear_figure(x, cases)
    figures.append(
        ("bilinear", fig, {case["mass"]: ax.get_lines()[:4] for case, ax in zip(cases, fig.axes, strict=True)})
    )

    ride = comfort.simulate_ride(M_SHOCK, C, K, "A", duration=3.0)
    fig = plots.ride_figure(ride)
    # the body's displacement and its weighted acceleration (the unweighted one beneath is grey)
    figures.append(("ride", fig, {"per shock": [fig.axes[0].get_lines()[1], fig.axes[1].get_lines()[1]]}))

    f = np.geomspace(0.1, 100.0, 200)
    one = forced.acceleration_gain(f, M_SHOCK, C, K)
    quarter = quarter_car.body_acceleration_gain(f, M_SHOCK, 7.5, K, C, 75e3)
    hop = float(quarter_car.wheel_hop_frequency(7.5, K, 75e3))
    fig = plots.quarter_car_gain_figure(f, one, quarter, hop, (0.2, 40.0), parting=2.0)
    curves = [line for ax in fig.axes for line in ax.get_lines() if len(line.get_xdata()) == f.size]
    figures.append(("quarter car", fig, {"per shock": curves}))
    return figures


FIGURES = _book_figures()
FUNCTIONS = {name for name in plots.__all__ if name.endswith("_figure")}


def test_every_plotting_function_is_rendered_here():
    rendered = {type(fig).__name__ for _, fig, _ in FIGURES}
    assert rendered == {"BookFigure"}
    assert len(FIGURES) == len(FUNCTIONS), "a plotting function of suspension.plots has no rendering test"


@pytest.mark.parametrize(("name", "fig", "lines"), FIGURES, ids=[name for name, *_ in FIGURES])
def test_each_figure_is_svg_on_white_with_no_title(name, fig, lines):
    import xml.etree.ElementTree as ET

    from IPython.core.formatters import format_display_data

    svg = fig._repr_svg_()
    root = ET.fromstring(svg.encode())
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert float(root.get("width").removesuffix("pt")) > 200
    assert svg == fig._repr_svg_(), "the same figure gives other bytes: a rebuilt notebook would differ"
    assert "<dc:date>" not in svg
    background = root.find(".//{http://www.w3.org/2000/svg}g[@id='patch_1']/{http://www.w3.org/2000/svg}path")
    assert "fill: #ffffff" in background.get("style"), "the figure must be opaque white, for the dark theme"
    bundle, _ = format_display_data(fig)
    assert "image/svg+xml" in bundle, "Jupyter (and MyST-NB's glue) would not store the figure as SVG"
    assert not fig._suptitle
    assert all(not ax.get_title(loc) for ax in fig.axes for loc in ("left", "center", "right")), (
        "the captions carry the titles: no figure has one"
    )


#: The width of the text column on a 400 px phone, in CSS px, at which a figure is shown
#: (book/_static/layout.css: as wide as the column); tests/test_browser.py measures it.
PHONE_COLUMN = 352


def glyph_sizes(svg):
    """The font size (pt) each glyph of a matplotlib SVG is drawn at, by text: a text is a group
    ``<g id="text_N">`` with the text in a comment, around ``<g transform="translate(x y) scale(s -s)">``
    of glyphs (``<use>``) whose paths are 100 units to the em; a sub- or superscript's glyph has
    its own ``scale(0.7)``."""
    import xml.etree.ElementTree as ET

    svg_ns = "{http://www.w3.org/2000/svg}"
    root = ET.fromstring(svg.encode(), parser=ET.XMLParser(target=ET.TreeBuilder(insert_comments=True)))
    sizes = {}
    for text in root.iter(svg_ns + "g"):
        if not text.get("id", "").startswith("text_"):
            continue
        words = next((c.text.strip() for c in text if c.tag is ET.Comment), text.get("id"))
        for group in text.iter(svg_ns + "g"):
            scale = re.search(r"scale\(([\d.]+) -\1\)", group.get("transform", ""))
            for use in group.iter(svg_ns + "use") if scale else ():
                own = re.search(r"scale\(([\d.]+)\)", use.get("transform", ""))
                size = 100 * float(scale.group(1)) * (float(own.group(1)) if own else 1.0)
                sizes.setdefault(words, []).append(size)
    return sizes


def test_glyph_sizes_reads_a_subscript_at_70_percent():
    fig = plots.BookFigure(figsize=(plots.WIDTH, 2.0))
    axes = fig.subplots()
    axes.set_xticks([])
    axes.set_yticks([])
    axes.set_xlabel(r"$x_\mathrm{n}$ (mm)", fontsize=10)
    sizes = glyph_sizes(fig.to_svg())
    assert sorted(set(np.round(sizes[r"$x_\mathrm{n}$ (mm)"], 3))) == [7.0, 10.0], sizes


@pytest.mark.parametrize(("name", "fig", "lines"), FIGURES, ids=[name for name, *_ in FIGURES])
def test_each_figure_s_text_reads_on_a_phone(name, fig, lines):
    """At most plots.WIDTH wide, no glyph under plots.SMALLEST_FONT, sub- and superscripts
    included: on a phone no text under 9 px (tests/test_browser.py measures it there)."""
    width = fig.get_figwidth()
    assert width <= plots.WIDTH, f"{name}: {width} in wide"
    sizes = glyph_sizes(fig.to_svg())
    assert sizes, f"{name}: no text found in its SVG"
    smallest, text = min((min(drawn), text) for text, drawn in sizes.items())
    assert smallest >= plots.SMALLEST_FONT - 1e-6, f"{name}: {text!r} drawn at {smallest:.1f} pt"
    on_a_phone = smallest * PHONE_COLUMN / (width * 72)
    assert on_a_phone >= 9, f"{name}: {text!r} drawn {on_a_phone:.1f} px high on a phone"


@pytest.mark.parametrize(("name", "fig", "lines"), [f for f in FIGURES if f[2]], ids=[f[0] for f in FIGURES if f[2]])
def test_each_mass_has_its_colour_in_every_figure(name, fig, lines):
    for key, drawn in lines.items():
        for line in drawn:
            assert _hex(line.get_color()) == BOOK_MASSES[key], f"{name}: {key} drawn in {line.get_color()}"


def test_the_masses_of_the_book_and_their_colours():
    for key, colour in BOOK_MASSES.items():
        assert plots.mass_colour(key).upper() == colour
    assert plots.mass_colour(40) == plots.mass_colour(40.0)
    other = plots.mass_colour(75.0)  # an input of another build: a colour no book mass has
    assert other == plots.mass_colour(75.0) and other not in BOOK_MASSES.values()
    with pytest.raises(ValueError, match="mass must be a number or one of"):
        plots.mass_colour("Figure 4")
    with pytest.raises(ValueError, match=r"mass must be positive, got mass=-1\.0 kg"):
        plots.mass_colour(-1.0)


def _linear_rgb(colour):
    from matplotlib.colors import to_rgb

    rgb = np.array(to_rgb(colour))
    return np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)


def _lab(linear):
    # sRGB (D65) to CIE L*a*b*
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]) @ linear
    xyz = xyz / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


#: Machado, Oliveira and Fernandes (2009), severity 1.0, on linear RGB.
DEFICIENCIES = {
    "none": np.eye(3),
    "protanopia": np.array(
        [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]]
    ),
    "deuteranopia": np.array(
        [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]]
    ),
    "tritanopia": np.array(
        [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]]
    ),
}


@pytest.mark.parametrize("deficiency", DEFICIENCIES)
def test_the_mass_colours_stay_apart_for_colour_blind_readers(deficiency):
    matrix = DEFICIENCIES[deficiency]
    names = list(plots.MASS_COLOURS)
    lab = {name: _lab(np.clip(matrix @ _linear_rgb(plots.MASS_COLOURS[name]), 0, 1)) for name in names}
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            distance = np.linalg.norm(lab[a] - lab[b])
            assert distance > 12, f"{a} and {b} differ by Delta E {distance:.1f} under {deficiency}"


def test_roles_and_bands_have_colours_no_mass_has():
    masses = {c.upper() for c in plots.MASS_COLOURS.values()}
    roles = {role: c.upper() for role, c in plots.ROLE_COLOURS.items() if role != "data"}  # data: black markers
    assert not masses & set(roles.values()), roles
    bands = [c.upper() for c in plots.BAND_COLOURS.values()]
    assert len(set(bands)) == len(bands) and not masses & set(bands)
    assert plots.ROLE_COLOURS["fit"] != plots.ROLE_COLOURS["paper"] != plots.ROLE_COLOURS["envelope"]


def test_a_curve_under_the_critical_one_stays_visible():
    _, fig, lines = next(f for f in FIGURES if f[0] == "response")
    critical = lines["critical"][0]
    under = lines[40.0][0]  # the paper's 40 kg, within 0.1 % of the critical mass
    assert critical.get_linewidth() < under.get_linewidth() / 2 and critical.get_zorder() > under.get_zorder()
    printed = lines[40.0][1]  # the paper's k and c: open markers, no line
    assert printed.get_linestyle() == "None" and printed.get_marker() == "o"
    assert printed.get_markerfacecolor() == "none"
    marked = [
        line.get_markevery()[0]
        for line in fig.axes[0].get_lines()
        if line.get_marker() == "o" and len(line.get_xdata())
    ]
    legend = [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    assert legend.count(quantities.apostrophes(plots.PRINTED_LABEL)) == 1, "one legend entry for the paper's k and c"
    assert len(set(marked)) == len(marked), "markers of the printed curves would stack on each other"


def test_the_sag_band_colours_are_not_reused():
    _, fig, _ = next(f for f in FIGURES if f[0] == "sag")
    fills = [_hex(patch.get_facecolor()) for ax in fig.axes for patch in ax.patches]
    assert len(fills) == 3 and len(set(fills)) == 3


@pytest.mark.parametrize("name", ["sag", "transmissibility", "quarter car"])
def test_log_axes_read_as_plain_numbers(name):
    _, fig, _ = next(f for f in FIGURES if f[0] == name)
    fig.draw_without_rendering()
    labels = []
    for ax in fig.axes:
        for axis, ticks in ((ax.xaxis, ax.get_xticklabels()), (ax.yaxis, ax.get_yticklabels())):
            if axis.get_scale() == "log":
                labels += [(tick.get_position(), tick.get_text()) for tick in ticks if tick.get_text()]
    assert labels
    for position, text in labels:
        value = position[0] or position[1]
        if 1e-3 <= value <= 1e4:
            assert "10^" not in text and "e" not in text.lower(), text
            assert float(text) == pytest.approx(value), text


def test_legends_round_as_the_prose():
    df = load_spring_test(DATA / "spring_test.csv")
    fit = spring_rate(df)
    labels = [line.get_label() for line in plots.spring_figure(df, fit, paper_k=K).axes[0].get_lines()]
    assert any(f"k = {fit.slope:.1f}\xa0N/m" in label for label in labels)  # the prose: k_fit:.1f
    assert not any(f"k = {fit.slope:.0f}\xa0N/m" in label for label in labels)


# --- The built book ---------------------------------------------------------------------------

HTML = pathlib.Path(__file__).resolve().parents[1] / "_build" / "html"
BOOK_FIGURES = {
    "fig-schematic",
    "fig-spring",
    "fig-damper",
    "fig-response",
    "fig-zeta",
    "fig-sag",
    "fig-transmissibility",
    "fig-bilinear",
    "fig-quarter-car",
    "fig-ride",
}


def _built_figures():
    from bs4 import BeautifulSoup

    for page in sorted(HTML.rglob("*.html")):
        if page.relative_to(HTML).parts[0] in ("_static", "_sources"):
            continue
        soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")
        for figure in soup.select("main figure"):
            yield page.relative_to(HTML), figure


def _words(text):
    return [word for word in re.findall(r"[A-Za-z]+", text) if len(word) > 1]


@reads_the_build(HTML / "index.html")
def test_every_figure_of_the_book_is_svg_and_its_alt_text_says_what_it_shows():
    """The alt text is a sentence of its own: not a file name, not the caption's first sentence again."""
    found = set()
    for page, figure in _built_figures():
        caption = figure.select_one("figcaption .caption-text")
        if caption is None:
            continue
        found.add(figure.get("id"))
        (image,) = figure.find_all("img")
        where = f"{page}#{figure.get('id')}"
        assert image["src"].endswith(".svg"), f"{where}: {image['src']}"
        alt = image.get("alt", "")
        assert alt.endswith("."), f"{where}: alt text {alt!r} is not a sentence"
        assert not any(mark in alt for mark in ("$", "\\", "{", "}")), f"{where}: LaTeX in the alt text {alt!r}"
        assert not re.search(r"\.(svg|png|csv|ipynb)\b", alt), f"{where}: a file name as alt text {alt!r}"
        alt_words = _words(alt)
        assert len(alt_words) >= 5, f"{where}: alt text {alt!r}"
        text = caption.get_text(" ")
        first = re.split(r"(?<=[a-z)\]])\.\s+(?=[A-Z])", text.strip())[0]
        prose = _words(re.sub(r"\\[A-Za-z]+", " ", first))
        assert alt_words != prose, f"{where}: the alt text {alt!r} repeats the caption's first sentence"
    assert BOOK_FIGURES <= found, f"figures not found in the built book: {sorted(BOOK_FIGURES - found)}"


def test_a_figure_without_alt_text_or_with_its_captions_first_sentence_is_reported():
    from docutils import nodes

    figures = load_extension("figures")

    def figure(name, alt=None):
        caption = nodes.caption(
            "",
            nodes.Text("Free response from "),
            nodes.math("", r"\dot x(0) = 0"),
            nodes.Text(" m/s at 0.1 m (top, e.g. 30 kg). Dotted: "),
            nodes.math("", r"r = \sqrt 2"),
            nodes.Text("."),
        )
        image = nodes.image(uri="_images/0123abcd.svg", **({"alt": alt} if alt else {}))
        return nodes.figure("", nodes.container("", image), caption, names=[name])

    doctree = nodes.document(None, None)
    doctree += [
        figure("fig-none"),
        figure("fig-repeats", "Free response from ẋ(0) = 0 m/s at 0.1 m (top, e.g. 30 kg)."),
        figure("fig-good", "Displacement against time, one curve per mass."),
        nodes.figure("", nodes.image(uri="_images/logo.svg")),  # no caption: not a figure of the book
    ]
    found = figures.alt_text_problems(doctree)
    assert [line.split(":")[0] for line in found] == ["fig-none", "fig-repeats"], found
    assert "no alt text" in found[0] and "repeats the caption's first sentence" in found[1]
    assert figures.first_sentence("Fig. 2 shows it. Then more.") == "Fig. 2 shows it."
    assert figures.plain_math(r"\mathrm{MSDV}_z, \zeta = 0.25, \omega_d") == "MSDV_z, ζ = 0.25, ω_d"


@pytest.mark.parametrize("name", ["bench $x$ and $y$.csv", "one $ dollar.csv", r"$\frac{a}{b}$ `x` <i> ü.csv"])
def test_a_file_name_in_a_legend_is_drawn_literally(name):
    """Two $ in a file name would be typeset as maths (or crash mathtext): the legend shows the name."""
    import pandas as pd

    from suspension.data import load_damper_test
    from suspension.fit import damping_coefficients, spring_rate

    root = pathlib.Path(__file__).resolve().parents[1]
    test = pd.DataFrame({"displacement_m": [0.0, 0.01, 0.02, 0.03], "force_N": [0.0, 31.0, 60.0, 92.0]})
    damper_test = load_damper_test(root / "data" / "damper_test.csv")
    figures = [
        plots.spring_figure(test, spring_rate(test), source=name, paper_k=3065.0),
        plots.damper_figure(damper_test, damping_coefficients(damper_test), source=name, paper_c=700.0),
    ]
    for fig in figures:
        fig.to_svg()  # draws every text: mathtext would raise on the lone \frac
        (legend,) = fig.legends or [fig.axes[0].get_legend()]  # Figure 3's is above its panels
        shown = [t._preprocess_math(t.get_text()) for t in legend.get_texts()]
        drawn = [(text, math) for text, math in shown if name in text]
        assert drawn and all(math is False for _, math in drawn), shown  # drawn as text, the name as it is


def test_a_large_bench_file_is_drawn_by_evenly_spaced_points_and_the_legend_says_so():
    import pandas as pd

    from suspension.fit import damping_coefficients, spring_rate

    n = 10_001
    x = np.linspace(0.0, 0.1, n)
    test = pd.DataFrame({"displacement_m": x, "force_N": 3000.0 * x + np.sin(np.arange(n))})
    fig = plots.spring_figure(test, spring_rate(test), source="big.csv")
    data_line = fig.axes[0].get_lines()[0]
    step = -(-n // plots.DRAWN_POINTS)
    assert len(data_line.get_xdata()) == len(range(0, n, step)) <= plots.DRAWN_POINTS
    np.testing.assert_array_equal(data_line.get_xdata(), 1e3 * x[::step])
    assert fig.axes[0].get_legend().get_texts()[0].get_text() == f"big.csv (every {step}th of {n} points)"
    v = np.linspace(0.1, 1.0, n)
    damper = pd.DataFrame({"stroke": "rebound", "velocity_m_per_s": v, "force_N": 700.0 * v + np.cos(np.arange(n))})
    fig = plots.damper_figure(damper, damping_coefficients(damper), source="big.csv")
    assert len(fig.axes[0].get_lines()[0].get_xdata()) <= plots.DRAWN_POINTS
    few = pd.DataFrame({"displacement_m": [0.0, 0.01, 0.02, 0.03], "force_N": [0.0, 31.0, 60.0, 92.0]})
    small = plots.spring_figure(few, spring_rate(few), source="small.csv")
    assert small.axes[0].get_legend().get_texts()[0].get_text() == "small.csv"


def test_a_file_name_that_begins_with_an_underscore_keeps_its_legend_entry():
    """matplotlib leaves out of the legend every label that begins with '_'."""
    import matplotlib.pyplot as plt

    from suspension.plots import literal

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label=literal("_under.csv"))
    ax.legend()
    (text,) = ax.get_legend().get_texts()
    assert text.get_text().lstrip("\u200b") == "_under.csv"
    plt.close(fig)


def test_the_svg_does_not_change_with_the_last_bits_of_the_layout():
    """A clip path is named by matplotlib from all the digits of its rectangle; the book numbers them."""
    import io

    import matplotlib

    from suspension.plots import BookFigure

    def drawn(left):
        fig = BookFigure(figsize=(3, 2), layout=None)
        ax = fig.add_axes((left, 0.1, 0.8, 0.8))
        ax.fill_between([0.0, 1.0], [0.0, 1.0])
        raw = io.StringIO()
        with matplotlib.rc_context({"svg.hashsalt": "fixed"}):
            fig.savefig(raw, format="svg", metadata={"Date": None})
        return raw.getvalue(), fig.to_svg()

    (raw_a, svg_a), (raw_b, svg_b) = drawn(0.1), drawn(0.1 + 1e-13)
    assert raw_a != raw_b  # matplotlib's own names differ
    assert svg_a == svg_b and 'id="clip1"' in svg_a and "url(#clip1)" in svg_a


def test_a_long_bench_path_gives_a_short_legend_and_a_laid_out_figure(recwarn):
    """A 67-character path ran off the figure, or collapsed its layout with a warning on stderr."""
    from suspension.fit import damping_coefficients
    from suspension.plots import LEGEND_NAME_LENGTH, damper_figure

    test = load_damper_test(DATA / "damper_test.csv")
    path = "/tmp/bk/home/alice/bench-data/2024-05-12 rear shock/a rather long damper test name.csv"
    fig = damper_figure(test, damping_coefficients(test), source=path)
    fig.to_svg()
    (legend,) = fig.legends  # above the panels
    labels = [t.get_text() for t in legend.get_texts()]
    names = [
        label.split("(", 1)[1].split(")", 1)[0] for label in labels if label.startswith(("rebound (", "compression ("))
    ]
    assert names and all(len(name) == LEGEND_NAME_LENGTH and "…" in name and "/" not in name for name in names)
    assert names[0].startswith("a rather long") and names[0].endswith("name.csv")
    assert not [w for w in recwarn if "constrained_layout" in str(w.message)]


def test_the_bench_figures_legends_cover_no_data_point():
    """Figures 2 and 3: no measured point lies under a legend (Figure 3's once covered the rebound points)."""
    import pathlib

    import numpy as np

    from suspension import plots
    from suspension.data import load_damper_test, load_spring_test
    from suspension.fit import damping_coefficients, spring_rate

    root = pathlib.Path(__file__).resolve().parents[1]
    spring = load_spring_test(root / "data" / "spring_test.csv")
    damper = load_damper_test(root / "data" / "damper_test.csv")
    figures = {
        "Figure 2": plots.spring_figure(spring, spring_rate(spring), paper_k=3065.0),
        "Figure 3": plots.damper_figure(damper, damping_coefficients(damper), paper_c=700.0),
    }
    for name, fig in figures.items():
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        renderer = FigureCanvasAgg(fig).get_renderer()
        fig.draw(renderer)
        boxes = [
            legend.get_window_extent(renderer)
            for legend in [*fig.legends, *(a.get_legend() for a in fig.axes)]
            if legend
        ]
        assert boxes, name
        for ax in fig.axes:
            for line in ax.get_lines():
                if line.get_linestyle() not in ("None", "none", ""):
                    continue  # a line, not measured points
                points = ax.transData.transform(np.column_stack(line.get_data()))
                covered = [tuple(p) for p in points for box in boxes if box.contains(*p)]
                assert covered == [], f"{name}: points of {line.get_label()!r} under a legend: {covered[:3]}"


def test_figure_3_s_legend_is_compact_and_whole():
    """Figure 3's legend, above its panels, takes at most a sixth of the figure's height (its eight
    lines of text once took a quarter, a third of the printed figure with its caption): one entry a
    stroke, its points drawn on its line, and the paper's line; and it lies within the figure."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from suspension.data import load_damper_test
    from suspension.fit import damping_coefficients

    damper = load_damper_test(DATA / "damper_test.csv")
    fig = plots.damper_figure(damper, damping_coefficients(damper), source="data/damper_test.csv", paper_c=700.0)
    renderer = FigureCanvasAgg(fig).get_renderer()
    fig.draw(renderer)
    (legend,) = fig.legends
    box, whole = legend.get_window_extent(renderer), fig.bbox
    assert box.height <= whole.height / 6, f"the legend takes {box.height / whole.height:.0%} of the figure's height"
    assert whole.x0 <= box.x0 and box.x1 <= whole.x1 and box.y1 <= whole.y1, (box, whole)
    assert len(legend.get_texts()) == 3 and all(t.get_fontsize() >= plots.SMALLEST_FONT for t in legend.get_texts())


def test_a_legend_s_prose_has_typographic_quotes_and_a_file_name_its_own():
    """The figures' words are prose ("the paper’s printed k"); a bench file's name is drawn as typed."""
    df = load_spring_test(DATA / "spring_test.csv")
    fig = plots.spring_figure(df, spring_rate(df), source="data/rider's spring.csv", paper_k=K)
    drawn = re.findall(r"<!-- (.*?) -->", fig.to_svg())
    assert any("the paper’s printed k" in text for text in drawn), drawn
    assert "rider's spring.csv" in drawn and not any("'" in text for text in drawn if "rider" not in text)
