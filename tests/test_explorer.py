"""The explorer page in a real browser: every curve it draws is the package's, control by control.

Needs the book built first (`make book`) and Debian's chromium. The page
``_build/html/notebooks/explorer.html`` is opened from disk, offline, in headless Chromium. Each
slider is dragged with the mouse and each button and check box clicked, then settings near
critical damping and at large damping ratios are set; after each, every curve the page plots
(its ``ColumnDataSource``: the current curve, the pinned ones, the paper's four cases, the decay
envelope) is compared with ``suspension.model.free_response`` (or ``decay_envelope``) at the
plotted times and the page's values, to 1e-9 of the curve's largest magnitude, and the readout
(damping ratio, regime, roots, damped period, overshoot, settling time) with ``suspension.model``
and ``suspension.measures``. The axes must stay as they are while a slider moves. The comparison
is shown to fail on a JavaScript that uses the textbook cosh/sinh form or leaves out the
critically damped branch.
"""

import math
import pathlib
import re

import numpy as np
import pytest

from suspension import inputs, measures, model, paper
from suspension.chapters import explorer as chapter

from .test_browser import CHROMIUM, FLAGS, HTML

pytestmark = pytest.mark.browser

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAGE = HTML / "notebooks" / "explorer.html"
SHOTS = ROOT / "_build" / "screenshots" / "explorer"  # beside test_browser's, which it empties
JS = ROOT / "notebooks" / "explorer.js"
TOLERANCE = 1e-9  # of max |x|, the response's scale
SLIDERS = ("m", "c", "k", "x0", "v0", "duration")
R = chapter.results(inputs.current({}))
PAPER = {"m": paper.CRITICAL_MASS, "c": paper.C, "k": paper.K, "x0": 1e3 * paper.X0, "v0": paper.V0}
FITTED = {**PAPER, "c": R.c_fit, "k": R.k_fit}

READY = """() => window.Bokeh && Bokeh.documents.length > 0
  && Bokeh.documents[0].get_model_by_name("readout").text.includes("ζ")"""
STATE = """async () => {
  await new Promise((resolve) => setTimeout(resolve, 30));  // the callbacks run as microtasks
  const doc = Bokeh.documents[0];
  const model = (name) => doc.get_model_by_name(name);
  const values = {};
  for (const name of ["m", "c", "k", "x0", "v0", "duration"]) values[name] = model(name).value;
  const plain = (column) => Array.from(column, (v) => (v.length === undefined ? v : Array.from(v)));
  const columns = (source) =>
    Object.fromEntries(Object.entries(model(source).data).map(([key, column]) => [key, plain(column)]));
  const plot = model("plot");
  return {
    values,
    response: columns("response"), cases: columns("cases"), envelope: columns("envelope"), pinned: columns("pinned"),
    visible: plot.renderers.filter((r) => r.visible && r.glyph.type === "Line").length,  // pinned apart
    x_range: [plot.x_range.start, plot.x_range.end], y_range: [plot.y_range.start, plot.y_range.end],
    mass_range: [model("m").start, model("m").end], duration_end: model("duration").end,
    readout: model("readout").text, message: model("message").text, pins: model("pins").text,
  };
}"""
SET = """async (values) => {
  const doc = Bokeh.documents[0];
  for (const [name, value] of Object.entries(values)) doc.get_model_by_name(name).value = value;
}"""
# The functions of explorer.js, defined in the page outside Bokeh (no `source`: nothing runs).
FUNCTIONS = """([code, name, args]) => new Function(code + `; return ${name};`)()(...args)"""


@pytest.fixture(scope="module")
def browser():
    if not PAGE.exists():
        pytest.fail(f"no {PAGE}: build the book first (make book)")
    if not pathlib.Path(CHROMIUM).exists():
        pytest.fail(f"no Chromium at {CHROMIUM}: install Debian's package (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        instance = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield instance
        instance.close()


def _open(browser, width=1280):
    """The explorer page, offline, ready; and the list that collects, for as long as the page is
    used, its console errors and warnings (Bokeh warns of a data source whose columns differ in
    length) and any request outside file://."""
    context = browser.new_context(viewport={"width": width, "height": 900}, service_workers="block")
    problems = []

    def route(request_route):
        url = request_route.request.url
        if url.startswith(("file://", "data:", "blob:", "about:")):
            request_route.continue_()
        else:
            problems.append(url)
            request_route.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("console", lambda msg: problems.append(msg.text) if msg.type in ("error", "warning") else None)
    page.on("pageerror", lambda err: problems.append(str(err)))
    page.goto(PAGE.as_uri(), wait_until="commit")
    page.wait_for_function(READY, polling=20, timeout=60_000)  # the machine may be busy
    return context, page, problems


@pytest.fixture(scope="module")
def explorer(browser):
    context, page, problems = _open(browser)
    yield page
    context.close()
    assert problems == [], f"console errors or requests outside file://: {problems}"


def _error(x, expected):
    """max |x - expected| / max |expected| (inf if not finite)."""
    x, expected = np.asarray(x, dtype=float), np.asarray(expected, dtype=float)
    assert x.shape == expected.shape
    scale = np.max(np.abs(expected))
    assert scale > 0
    with np.errstate(invalid="ignore"):
        error = np.max(np.abs(x - expected)) / scale
    return float(error) if np.isfinite(error) else np.inf


def response_mm(t, s):
    """free_response in mm of settings s (x0 in mm, v0 in m/s, as the sliders give them)."""
    return 1e3 * model.free_response(np.asarray(t), s["m"], s["c"], s["k"], 1e-3 * s["x0"], s["v0"])


def mismatch(state):
    """The largest error of the current curve, and of the drawn pinned and paper's curves, against the package."""
    v, t = state["values"], np.array(state["response"]["t"])
    assert t[0] == 0.0 and t[-1] == pytest.approx(v["duration"], rel=1e-15) and np.all(np.diff(t) > 0)
    errors = [_error(state["response"]["x"], response_mm(t, v))]
    pinned = state["pinned"]
    for i, ys in enumerate(pinned["ys"]):
        assert pinned["xs"][i] == list(t)
        errors.append(_error(ys, response_mm(t, {name: pinned[name][i] for name in ("m", "c", "k", "x0", "v0")})))
    assert state["cases"]["t"] == list(t)
    for m in R.masses:
        errors.append(_error(state["cases"][f"x{m:g}"], response_mm(t, {**PAPER, "m": m})))
    return max(errors)


MINUS = "\N{MINUS SIGN}"  # the page prints minus signs as such
#: A number as the page writes it: 0.662, −8.7221, 1.68 × 10⁻¹⁴ (never 1.68e−14).
NUMBER = rf"{MINUS}?\d+(?:\.\d+)?(?: × 10[⁻]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?"
_DIGITS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


def _number(text):
    mantissa, _, power = text.replace(MINUS, "-").partition(" × 10")
    return float(mantissa) * (10.0 ** int(power.translate(_DIGITS)) if power else 1.0)


def _significant(shown, value):
    """``shown`` is ``value`` to three significant digits (half a unit in the third, and some slack)."""
    assert _number(shown) == pytest.approx(value, rel=5.01e-3, abs=0), (shown, value)


def check_readout(state):
    """The readout states the damping ratio, regime, roots, damped period, overshoot and settling time."""
    v, text = state["values"], re.sub(r"<[^>]+>", "", state["readout"])
    assert not re.search(r"\de[+\-−]?\d", text), f"a number in a computer's notation: {text}"
    m, c, k = v["m"], v["c"], v["k"]
    zeta = _number(re.search(rf"ζ = ({NUMBER})", text).group(1))
    assert zeta == pytest.approx(float(model.damping_ratio(m, c, k)), rel=0, abs=5.01e-6), text  # 5 decimals
    names = {"overdamped": "overdamped", "underdamped": "underdamped", "critical": "critically damped"}
    assert names[model.regime(m, c, k)] in text
    assert ("underdamped" in text) + ("overdamped" in text) + ("critically damped" in text) == 1, text
    roots = re.search(r"λ₁ = (.*?) 1/s, λ₂ = (.*?) 1/s", text)
    for shown, root in zip(roots.groups(), model.characteristic_roots(m, c, k), strict=True):
        parts = re.fullmatch(rf"({NUMBER})(?: ([+{MINUS}]) ({NUMBER}) i)?", shown.strip())
        assert parts, shown
        real = _number(parts.group(1))
        imag = 0.0 if parts.group(2) is None else (1 if parts.group(2) == "+" else -1) * _number(parts.group(3))
        assert real == pytest.approx(float(root.real), rel=0, abs=5.01e-5), text  # 4 decimals
        assert imag == pytest.approx(float(root.imag), rel=0, abs=5.01e-5), text
    critical = _number(re.search(rf"c²/4k = ({NUMBER}) kg", text).group(1))
    # suspension.model and suspension.measures, which refuse c = 0: then c²/4k = 0, and the
    # motion rings for ever (its period 2 pi/omega_n, its overshoot the whole of x0)
    assert critical == pytest.approx(float(model.critical_mass(c, k)) if c > 0 else 0.0, rel=0, abs=5.01e-4)
    period = re.search(rf"damped period Td = ({NUMBER}) s", text)
    try:
        expected = measures.damped_period(m, c, k) if c > 0 else 2 * np.pi / float(model.natural_frequency(m, k))
    except ValueError:  # zeta >= 1: measures.damped_period is not defined
        assert period is None and "damped period Td = none, no oscillation" in text
    else:
        assert _number(period.group(1)) == pytest.approx(expected, rel=0, abs=5.01e-4)
    overshoot = measures.overshoot(m, c, k) if c > 0 else 1.0
    _significant(re.search(rf"overshoot from rest ({NUMBER}) % of x0", text).group(1), 100 * overshoot)
    settling = re.search(rf"settling time \(2 % of \|x0\|\) ({NUMBER}) s", text)
    if c == 0:
        assert settling is None and "settling time (2 % of |x0|) never (c = 0)" in text
    elif v["x0"] == 0:
        assert settling is None and "not defined (x0 = 0)" in text
    else:
        _significant(settling.group(1), measures.settling_time(m, c, k, 1e-3 * v["x0"], v["v0"]))


def test_opens_with_the_fitted_values(explorer):
    """The default k and c are those fitted to the bench files in force; the axes span the slowest decay."""
    state = explorer.evaluate(STATE)
    assert state["values"] == {**FITTED, "duration": R.time_shown}
    assert (R.c_fit, R.k_fit) != (paper.C, paper.K)
    assert state["x_range"] == [0.0, R.time_shown] and state["y_range"] == [-R.y_span, R.y_span]
    slowest = max(measures.settling_time(m, paper.C, paper.K) for m in R.masses)
    assert slowest < R.time_shown < slowest + 2  # every case of the paper settles inside it
    assert mismatch(state) <= TOLERANCE
    check_readout(state)
    assert state["visible"] == 1 and state["pinned"]["m"] == []  # the current curve only
    assert "underdamped" in state["readout"]  # 40 kg is just under the critical mass with these k, c


@pytest.mark.timing
def test_interactive_within_two_seconds(browser):
    """From the start of navigation to a drawn curve with its readout and sliders, on a fresh page.

    Timed by the page's own clock (``performance.now()`` counts from the start of navigation);
    the best of five, as the machine may be busy with other work: right after the rest of
    ``make test`` the same page has measured 1.3 s and 2.1 s as best of three.
    """
    elapsed = []
    for _ in range(5):
        context, page, _ = _open(browser)
        page.locator(".noUi-handle").first.wait_for()
        elapsed.append(page.evaluate("performance.now()") / 1e3)
        context.close()
    print(f"explorer interactive after {min(elapsed):.2f} s (best of 5; {max(elapsed):.2f} s at worst)")
    assert min(elapsed) < 2.0


BASE = {"m": 50.0, "c": 700.0, "k": 3065.0, "x0": 100.0, "v0": 0.0, "duration": 3.0}


def _reset_view(page, values=BASE):
    """Settings, then the starting axes (the paper's values button), then the settings again."""
    page.get_by_role("button", name="Clear pins", exact=True).click()
    page.get_by_role("button", name="Paper's values", exact=True).click()
    page.evaluate(SET, values)
    return page.evaluate(STATE)


def _drag(page, index, dx=60):
    handle = page.locator(".noUi-handle").nth(index)
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + dx, box["y"] + box["height"] / 2, steps=5)
    page.mouse.up()


@pytest.mark.parametrize("name", SLIDERS)
def test_each_slider_dragged(explorer, name):
    """Drag a slider's handle: its value changes, the curve follows it exactly, and the axes stay."""
    before = _reset_view(explorer)
    _drag(explorer, SLIDERS.index(name))
    after = explorer.evaluate(STATE)
    assert after["values"][name] != before["values"][name], f"dragging {name} did not change it"
    assert after["response"]["x"] != before["response"]["x"]
    assert mismatch(after) <= TOLERANCE
    check_readout(after)
    assert after["y_range"] == before["y_range"] == [-R.y_span, R.y_span], "the displacement axis moved"
    expected_x = [0.0, after["values"]["duration"]] if name == "duration" else before["x_range"]
    assert after["x_range"] == expected_x, "the time axis moved"


CRITICAL = paper.C**2 / (4 * paper.K)
SETTINGS = {
    "critical mass": {"m": CRITICAL},  # c^2 - 4mk is 0 in exact arithmetic, D = 1.4e-14 in doubles
    "exactly critical": {"m": 25.0, "c": 1000.0, "k": 10000.0},  # D = 0 in doubles: the critical formula
    "1e-15 over": {"m": CRITICAL * (1 - 1e-15)},
    "1e-15 under": {"m": CRITICAL * (1 + 1e-15)},
    "1e-12 over": {"m": CRITICAL * (1 - 1e-12)},
    "1e-9 under": {"m": CRITICAL * (1 + 1e-9)},
    "1e-6 over": {"m": CRITICAL * (1 - 1e-6)},
    "zeta 1.0001": {"m": CRITICAL / 1.0001**2},
    "zeta 250": {"m": 1.0, "c": 5000.0, "k": 100.0},
    "zeta 250, 10 s": {"m": 1.0, "c": 5000.0, "k": 100.0, "duration": 10.0},
    "zeta 45, v0 < 0": {"m": 1.0, "c": 5000.0, "k": 3065.0, "v0": -2.0},
    "undamped": {"c": 0.0, "duration": 10.0},
    "640 kg, v0 > 0": {"m": 640.0, "v0": 1.5, "x0": -50.0},
    "light and stiff": {"m": 1.0, "c": 10.0, "k": 20000.0},
    "x0 = 0, v0 > 0": {"x0": 0.0, "v0": 0.5},
}
START = {**PAPER, "duration": 3.0}


@pytest.mark.parametrize("setting", SETTINGS.values(), ids=SETTINGS.keys())
def test_near_critical_and_large_damping_ratios(explorer, setting):
    values = {**START, **setting}
    explorer.evaluate(SET, values)
    state = explorer.evaluate(STATE)
    assert state["values"] == values
    assert mismatch(state) <= TOLERANCE
    check_readout(state)


@pytest.mark.parametrize("setting", [s for s in SETTINGS.values() if s.get("c") != 0.0 and s.get("x0") != 0.0])
def test_the_settling_time_is_the_packages(explorer, setting):
    """explorer.js's settlingTime, called in the page, against measures.settling_time, to 1e-9."""
    v = {**START, **setting}
    args = [v["m"], v["c"], v["k"], v["x0"], 1e3 * v["v0"]]  # mm and mm/s
    shown = explorer.evaluate(FUNCTIONS, [JS.read_text(), "settlingTime", args])
    assert shown == pytest.approx(measures.settling_time(v["m"], v["c"], v["k"], 1e-3 * v["x0"], v["v0"]), rel=1e-9)


@pytest.mark.parametrize("preset", ["30", "40", "50", "640"])
def test_mass_buttons(explorer, preset):
    """A mass button sets the mass, and only the mass."""
    values = {"m": 100.0, "c": 650.0, "k": 2900.0, "x0": 80.0, "v0": 0.2, "duration": 3.0}
    before = _reset_view(explorer, values)
    explorer.get_by_role("button", name=f"{preset} kg", exact=True).click()
    state = explorer.evaluate(STATE)
    assert state["values"] == {**values, "m": float(preset)}
    assert mismatch(state) <= TOLERANCE
    check_readout(state)
    assert (state["x_range"], state["y_range"]) == (before["x_range"], before["y_range"])


@pytest.mark.parametrize(
    "c, k",
    [(650.0, 2900.0), (5000.0, 3065.0), (5000.0, 100.0), (10.0, 20000.0)],
    ids=["inside the range", "2039 kg", "62500 kg", "1.25 g"],
)
def test_the_critical_mass_button_for_any_c_and_k(explorer, c, k):
    """c²/4k sets the mass to it, the slider's range widened to reach it, and says so."""
    _reset_view(explorer, {**BASE, "c": c, "k": k})
    explorer.get_by_role("button", name="c²/4k", exact=True).click()
    state = explorer.evaluate(STATE)
    target = c * c / (4.0 * k)
    assert state["values"]["m"] == target
    low, high = state["mass_range"]
    assert low <= target <= high
    assert low == min(1.0, target) and high == max(800.0, chapter.nice_ceiling(target))
    assert f"m = c²/4k = {target:.3f} kg." in state["message"]
    assert ("The mass slider now runs from" in state["message"]) == (not 1.0 <= target <= 800.0)
    assert mismatch(state) <= TOLERANCE
    check_readout(state)
    assert abs(float(model.damping_ratio(target, c, k)) - 1) < 1e-12
    text = re.sub(r"<[^>]+>", "", state["readout"])
    exact = model.regime(target, c, k) == "critical"  # c² − 4mk exactly 0 in doubles
    assert ("critical to rounding" in text) == (not exact), text  # a rounding's sign is said to be one
    explorer.evaluate(SET, {"c": c + 1})  # the message holds for the settings it was given
    assert explorer.evaluate(STATE)["message"] == ""
    explorer.evaluate("""() => { const m = Bokeh.documents[0].get_model_by_name("m");
                                 m.start = 1.0; m.end = 800.0; }""")


def test_the_critical_mass_button_says_why_not_without_damping(explorer):
    _reset_view(explorer, {**BASE, "c": 0.0, "m": 123.0})
    explorer.get_by_role("button", name="c²/4k", exact=True).click()
    state = explorer.evaluate(STATE)
    assert state["values"]["m"] == 123.0
    assert "With c = 0 no mass is critically damped" in state["message"]
    assert "(undamped: c = 0)" in re.sub(r"<[^>]+>", "", state["readout"])


@pytest.mark.parametrize("which", ["Paper's values", "Fitted values"])
def test_the_resets(explorer, which):
    """Each reset gives its k and c, the paper's mass and initial conditions, and the starting axes."""
    _reset_view(explorer, {"m": 300.0, "c": 2000.0, "k": 9000.0, "x0": -30.0, "v0": 1.0, "duration": 2.0})
    explorer.get_by_role("button", name="Fit axes", exact=True).click()
    explorer.get_by_role("button", name=which, exact=True).click()
    state = explorer.evaluate(STATE)
    expected = PAPER if which == "Paper's values" else FITTED
    assert state["values"] == {**expected, "duration": R.time_shown}
    assert state["x_range"] == [0.0, R.time_shown] and state["y_range"] == [-R.y_span, R.y_span]
    assert mismatch(state) <= TOLERANCE
    check_readout(state)


def test_a_pinned_curve_stays_when_the_settings_change(explorer):
    _reset_view(explorer, {**BASE, "m": 640.0})
    explorer.get_by_role("button", name="Pin", exact=True).click()
    pinned = {**BASE, "m": 640.0}
    explorer.evaluate(SET, {"m": 200.0, "c": 1500.0, "x0": 60.0})
    _drag(explorer, SLIDERS.index("k"))
    _drag(explorer, SLIDERS.index("duration"))  # the pinned curve is drawn over the new time span
    state = explorer.evaluate(STATE)
    p = state["pinned"]
    assert [{name: p[name][0] for name in ("m", "c", "k", "x0", "v0")}] == [
        {name: pinned[name] for name in ("m", "c", "k", "x0", "v0")}
    ]
    assert len(p["ys"]) == 1 and p["xs"][0] == state["response"]["t"]
    assert mismatch(state) <= TOLERANCE  # the pinned curve is the package's too
    assert state["visible"] == 1
    assert "Pinned (grey): m = 640 kg, c = 700 N s/m, k = 3065 N/m, x0 = 100 mm, v0 = 0 m/s" in state["pins"]
    explorer.get_by_role("button", name="Pin", exact=True).click()
    explorer.get_by_role("button", name="Pin", exact=True).click()  # the same curve again: pinned once
    assert explorer.evaluate(STATE)["pinned"]["m"] == [640.0, 200.0]
    for i in range(chapter_max_pinned() + 1):  # other curves: the oldest goes first
        explorer.evaluate(SET, {"m": 300.0 + 10 * i})
        explorer.get_by_role("button", name="Pin", exact=True).click()
    masses = explorer.evaluate(STATE)["pinned"]["m"]
    assert masses == [300.0 + 10 * i for i in range(chapter_max_pinned() + 1)][-chapter_max_pinned() :]
    explorer.get_by_role("button", name="Clear pins", exact=True).click()
    state = explorer.evaluate(STATE)
    assert state["pinned"]["m"] == [] and state["pins"] == "" and state["visible"] == 1


def chapter_max_pinned():
    return int(re.search(r"const MAX_PINNED = (\d+);", JS.read_text()).group(1))


def test_the_overlays(explorer):
    """The paper's four cases, its values whatever the sliders say; the envelope of the current curve."""
    _reset_view(explorer, {**BASE, "m": 300.0, "c": 900.0, "k": 5000.0, "v0": 0.3})
    boxes = explorer.locator(".bk-input-group input[type=checkbox]")
    boxes.nth(0).check()
    state = explorer.evaluate(STATE)
    assert state["visible"] == 1 + 4
    assert mismatch(state) <= TOLERANCE  # the four cases against free_response with the paper's values
    boxes.nth(1).check()
    state = explorer.evaluate(STATE)
    assert state["visible"] == 1 + 4 + 2
    v, env = state["values"], state["envelope"]
    t = np.array(env["t"])
    expected = 1e3 * model.decay_envelope(t, v["m"], v["c"], v["k"], 1e-3 * v["x0"], v["v0"])
    assert _error(env["upper"], expected) <= TOLERANCE and _error(env["lower"], -expected) <= TOLERANCE
    x = np.array(state["response"]["x"])
    assert np.all(np.abs(x) <= np.array(env["upper"]) * (1 + 1e-12))  # the curve inside its envelope
    boxes.nth(0).uncheck()
    explorer.evaluate(SET, {"m": 20.0})  # overdamped: no envelope to draw
    state = explorer.evaluate(STATE)
    assert state["envelope"]["t"] == [] and state["visible"] == 1
    boxes.nth(1).uncheck()


def test_fit_axes_fits_the_slowest_decay(explorer):
    """The time axis to 1.1 times the slowest settling time drawn; the displacement axis to the largest |x|."""
    _reset_view(explorer, {**BASE, "m": 640.0, "v0": 1.5})
    explorer.get_by_role("button", name="Pin", exact=True).click()  # it rings past x0
    slow = {"m": 1.0, "c": 5000.0, "k": 100.0, "v0": 0.5}  # zeta 250: it settles in about 200 s
    explorer.evaluate(SET, slow)
    explorer.get_by_role("button", name="Fit axes", exact=True).click()
    state = explorer.evaluate(STATE)
    settling = measures.settling_time(1.0, 5000.0, 100.0, 0.1, 0.5)
    duration = math.ceil(chapter.TIME_MARGIN * settling * 10) / 10
    assert state["values"]["duration"] == pytest.approx(duration, rel=1e-12)
    assert state["duration_end"] >= duration and state["x_range"] == [0.0, state["values"]["duration"]]
    largest = max(np.max(np.abs(state["response"]["x"])), np.max(np.abs(state["pinned"]["ys"][0])))
    assert largest > 150.0  # v0 carries the pinned curve past x0
    assert state["y_range"] == pytest.approx([-chapter.Y_MARGIN * largest, chapter.Y_MARGIN * largest], rel=1e-12)
    assert mismatch(state) <= TOLERANCE
    explorer.get_by_role("button", name="Clear pins", exact=True).click()
    explorer.evaluate("() => { Bokeh.documents[0].get_model_by_name('duration').end = 10.0; }")


# The checks above, given a JavaScript with a known flaw, must fail: the textbook overdamped
# solution (cosh, sinh: it overflows at large damping ratios), or no critically damped branch
# (0/0 where D is 0).
FLAWS = {
    "cosh and sinh": (
        "x[i] = Math.exp(slow * t[i]) * (p0 + q * Math.expm1(-2.0 * root * t[i]));",
        "x[i] = Math.exp(-a * t[i]) * (p0 * Math.cosh(root * t[i]) + (r / root) * Math.sinh(root * t[i]));",
        SETTINGS["zeta 250"],
    ),
    "no critical branch": (
        "const near = Math.abs(d) * (tmax * tmax) <= SEAM;",
        "const near = false;",
        SETTINGS["exactly critical"],
    ),
}


@pytest.mark.parametrize("flaw", FLAWS, ids=FLAWS.keys())
def test_the_comparison_fails_on_a_flawed_formula(browser, flaw):
    old, new, setting = FLAWS[flaw]
    code = JS.read_text()
    assert code.count(old) == 1
    context, page, _ = _open(browser)
    page.evaluate(
        """(code) => { for (const model of Bokeh.documents[0].all_models)
                         if (model.type == "CustomJS") model.code = code; }""",
        code.replace(old, new),
    )
    values = {**START, **setting}
    page.evaluate(SET, {**values, "duration": 2.0})
    page.evaluate(SET, values)
    state = page.evaluate(STATE)
    context.close()
    assert state["values"] == values
    assert _error(state["response"]["x"], response_mm(state["response"]["t"], values)) > TOLERANCE


CONTROLS = ".bk-btn, .noUi-handle, .bk-input-group input[type=checkbox]"
# the theme's "Back to top" button, shown when the reader scrolls up
BACK_TO_TOP = """() => { const b = document.querySelector("#pst-back-to-top");
  if (!b || getComputedStyle(b).display === "none") return null;
  const r = b.getBoundingClientRect(); return {x: r.x, y: r.y, width: r.width, height: r.height}; }"""


def _overlap(a, b):
    return (
        a["x"] < b["x"] + b["width"]
        and b["x"] < a["x"] + a["width"]
        and a["y"] < b["y"] + b["height"]
        and (b["y"] < a["y"] + a["height"])
    )


@pytest.mark.parametrize("width", [400, 1280])
def test_fits_the_page_and_screenshot(browser, width):
    """No control is wider than the page or under the "Back to top" button; a screenshot to look at."""
    context, page, problems = _open(browser, width)
    overflow = page.evaluate("document.documentElement.scrollWidth - document.documentElement.clientWidth")
    controls = page.locator(CONTROLS)
    edges = [controls.nth(i).bounding_box() for i in range(controls.count())]
    outside = [box for box in edges if box["x"] < 0 or box["x"] + box["width"] > width]
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.locator(".explorer-live").screenshot(path=SHOTS / f"explorer-{width}px.png")
    static = page.evaluate(
        "getComputedStyle(document.querySelector('.tag_explorer-print')).display"
    )  # the print figure
    covered = []
    height = page.viewport_size["height"]
    page.mouse.move(width / 2, height / 2)
    for i in range(controls.count()):  # each control in turn just below 90 % of the window, scrolling up
        top = page.evaluate("(e) => e.getBoundingClientRect().top + window.scrollY", controls.nth(i).element_handle())
        page.evaluate("(y) => window.scrollTo(0, y)", top - 0.9 * height + 30)
        page.wait_for_timeout(50)
        page.mouse.wheel(0, -40)  # the theme shows its button when the reader scrolls up
        page.wait_for_timeout(100)
        button = page.evaluate(BACK_TO_TOP)
        if button is not None:
            covered += [j for j in range(controls.count()) if _overlap(button, controls.nth(j).bounding_box())]
    context.close()
    assert problems == []
    assert overflow <= 0, f"the page scrolls sideways by {overflow} px at {width} px"
    assert len(edges) == 10 + 6 + 2 and outside == [], f"controls cut off at {width} px: {outside}"
    assert static == "none", "the static figure for print shows on screen"
    assert covered == [], f"the Back to top button covers controls {sorted(set(covered))} at {width} px"
