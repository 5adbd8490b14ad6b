"""The asymmetric-damper chapter (suspension.chapters.asymmetric_damper) against independent computations.

The references read the CSVs with the csv module and fit them in exact rationals
(tests/test_fit.py's ``exact_fit``); they follow the motion half cycle by half cycle with a tight
``solve_ivp`` of their own (each half cycle integrated from a unit start: the equation is linear,
so the scale is exact), or use the textbook closed forms, never the package's damper code. The
package's integrator (``bilinear_response``) is then held to the closed form of ``half_cycles``.
"""

import csv
import math
import pathlib

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from suspension import damper, inputs, quantities, report
from suspension.chapters import asymmetric_damper as chapter
from suspension.chapters.bench import Name

from . import lift_fig5_mass_check
from .test_fit import exact_fit

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING, DAMPER = ROOT / "data" / "spring_test.csv", ROOT / "data" / "damper_test.csv"
KEYS = ("fig4", "fig5", "shock")


def _read_damper(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    strokes = {}
    for row in rows:
        strokes.setdefault(row["stroke"], ([], []))
        strokes[row["stroke"]][0].append(float(row["velocity_m_per_s"]))
        strokes[row["stroke"]][1].append(float(row["force_N"]))
    return strokes


def _read_spring(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["displacement_m"]) for r in rows], [float(r["force_N"]) for r in rows]


def _write_damper(path, lines):
    """A damper file of (stroke, c, intercept) lines: F = c v + intercept at 0.1 ... 1.2 m/s, exactly."""
    rows = []
    for stroke, c, intercept in lines:
        sign = 1.0 if stroke == "rebound" else -1.0
        rows += [f"{stroke},{sign * v:.3f},{c * sign * v + intercept:.6f}" for v in np.arange(1, 13) / 10]
    path.write_text("stroke,velocity_m_per_s,force_N\n" + "\n".join(rows) + "\n")
    return path


def _results(damper_csv=DAMPER, **environ):
    env = {"SUSPENSION_DAMPER_CSV": str(damper_csv), **{f"SUSPENSION_{k.upper()}": str(v) for k, v in environ.items()}}
    return chapter.results(inputs.current(env))


def reference_motion(m, cr, cc, k, x0, v0=0.0, friction=(0.0, 0.0), until=math.inf, most=400):
    """Reversal times, and how the motion ends, by a tight solve_ivp of each half cycle (no package code).

    Returns ``(reversals, turning points, outcome, time, position)``; the outcome is "sticks" (at
    that time and position), "creeps" (an overdamped stroke that never stops) or "continues".
    """
    fr, fc = friction
    t, x, v = 0.0, float(x0), float(v0)
    reversals, turning = [], []
    wn = math.sqrt(k / m)
    for _ in range(most):
        if v == 0:
            d = 1.0 if -k * x > 0 else -1.0 if -k * x < 0 else 0.0
            if d == 0 or abs(k * x) <= (fr if d > 0 else fc):
                return reversals, turning, "sticks", t, x
        else:
            d = math.copysign(1.0, v)
        if t > until:
            return reversals, turning, "continues", None, None
        if t > 0:
            reversals.append(t)
            turning.append(x)
        c, force = (cr, fr) if d > 0 else (cc, fc)
        e = -d * force / k
        scale = abs(x - e) + abs(v) / wn

        def stop(_, y):
            return y[1]

        stop.terminal, stop.direction = True, -d
        # long enough for the event of an underdamped stroke; short enough that a creeping one
        # does not decay to the tolerance, where rounding would make its velocity change sign
        sigma, zeta = c / (2 * m), c / (2 * math.sqrt(m * k))
        slow = sigma if zeta < 1 else wn * wn / (sigma + wn * math.sqrt(zeta * zeta - 1))
        horizon = max(2 * math.pi / (wn * math.sqrt(1 - zeta * zeta)) if zeta < 1 else 0.0, 25 / slow)
        sol = solve_ivp(
            lambda _, y, c=c: [y[1], -(c * y[1] + k * y[0]) / m],
            (0.0, horizon),
            [(x - e) / scale, v / scale],
            method="DOP853",
            events=stop,
            rtol=1e-13,
            atol=1e-15,
        )
        if not sol.t_events[0].size:
            return reversals, turning, "creeps", None, None
        t, x, v = t + sol.t_events[0][0], e + scale * sol.y_events[0][0][0], 0.0
    return reversals, turning, "continues", None, None


def test_the_fits_and_the_friction_are_those_of_the_files():
    strokes = _read_damper(DAMPER)
    c_r, intercept_r, *_ = exact_fit(*strokes["rebound"])
    c_c, intercept_c, *_ = exact_fit(*strokes["compression"])
    k, *_ = exact_fit(*_read_spring(SPRING))
    r = _results()
    assert r.k_fit == pytest.approx(k, rel=1e-12)
    assert (r.c_fit, r.c_comp_fit) == pytest.approx((c_r, c_c), rel=1e-12)
    assert (r.c_intercept, r.c_comp_intercept) == pytest.approx((intercept_r, intercept_c), rel=1e-9)
    assert intercept_r > 0 > intercept_c  # the committed file: both have the sign of friction
    assert (r.friction_rebound, r.friction_compression) == pytest.approx((intercept_r, -intercept_c), rel=1e-9)
    assert r.m_fig5 == pytest.approx(c_r**2 / (4 * k * 0.25**2), rel=1e-12)
    assert (r.m_fig4_heaviest, r.mass_per_shock) == (50.0, 43.5)
    assert r.bench_status == "a reconstruction, not the paper's measurements"
    assert r.damper_csv == "data/damper_test.csv" and isinstance(r.damper_csv, Name)
    assert r.friction_reading == "both intercepts have the sign of friction"


def _decrement(m, c, k):
    zeta = c / (2 * math.sqrt(m * k))
    return math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))


def test_the_overshoots_are_those_of_the_textbook_decrement():
    """From rest at x0 > 0 the first half cycle compresses: its end is the overshoot, x0 times the decrement."""
    r = _results()
    for case in r.cases:
        m = case.mass
        assert r.overshoot_linear[case.key] == pytest.approx(_decrement(m, r.c_fit, r.k_fit), rel=1e-12)
        assert r.overshoot_bilinear[case.key] == pytest.approx(_decrement(m, r.c_comp_fit, r.k_fit), rel=1e-12)
        # with friction the compression half cycle swings about +F_c/k: e - (x0 - e) decrement
        e = r.friction_compression / r.k_fit
        far = -(e - (0.1 - e) * _decrement(m, r.c_comp_fit, r.k_fit))
        assert r.overshoot_friction[case.key] == pytest.approx(far / 0.1, rel=1e-12)
    assert r.first_stroke == "compression" and r.first_stroke_coefficient == "the weaker of the two"
    assert r.one_coefficient_reading == "overstates the damping of the compression stroke"


def test_where_and_when_the_mass_sticks_against_a_tight_integration():
    r = _results()
    friction = (r.friction_rebound, r.friction_compression)
    for case in r.cases:
        reversals, _, outcome, when, where = reference_motion(
            case.mass, r.c_fit, r.c_comp_fit, r.k_fit, 0.1, 0.0, friction
        )
        assert outcome == "sticks"
        assert r.reversals_friction[case.key] == len(reversals)
        assert r.friction_stuck_time[case.key] == pytest.approx(when, rel=1e-9)
        assert r.friction_stuck_at[case.key] == pytest.approx(where, rel=1e-7)
        assert abs(r.k_fit * where) <= max(friction)  # held by friction
    assert [r.reversals_friction[key] for key in KEYS] == [1, 3, 1]


def test_the_reversals_without_friction_are_counted_in_closed_form_and_never_end():
    """The audit's count: 11 reversals in 9 s for the mass per shock with two coefficients."""
    r = _results()
    assert r.response_span == 9.0
    for case in r.cases:
        m = case.mass
        half = math.pi / math.sqrt(r.k_fit / m - (r.c_fit / (2 * m)) ** 2)  # one coefficient: equal half cycles
        assert r.reversals_span_linear[case.key] == math.floor(r.response_span / half)
        reversals, *_ = reference_motion(m, r.c_fit, r.c_comp_fit, r.k_fit, 0.1, until=r.response_span)
        assert r.reversals_span_bilinear[case.key] == sum(t <= r.response_span for t in reversals)
        longer = damper.half_cycles(m, r.c_fit, r.c_comp_fit, r.k_fit, until=2 * r.response_span)
        assert longer.reversals_until(2 * r.response_span) > r.reversals_span_bilinear[case.key]  # without end
    assert r.reversals_span_bilinear["shock"] == 11


def test_the_largest_difference_against_the_reference_motion():
    r = _results()
    for case in r.cases:
        m = case.mass
        reversals, turning, *_ = reference_motion(m, r.c_fit, r.c_comp_fit, r.k_fit, 0.1, until=r.response_span)
        starts, froms = [0.0, *reversals], [0.1, *turning]
        x = np.empty_like(r.t)
        for i, (t0, x_s) in enumerate(zip(starts, froms, strict=True)):
            c = r.c_comp_fit if x_s > 0 else r.c_fit
            a, wd = c / (2 * m), math.sqrt(r.k_fit / m - (c / (2 * m)) ** 2)
            inside = (r.t >= t0) & (r.t < (starts[i + 1] if i + 1 < len(starts) else np.inf))
            s = r.t[inside] - t0
            x[inside] = x_s * np.exp(-a * s) * (np.cos(wd * s) + a / wd * np.sin(wd * s))
        a, wd = r.c_fit / (2 * m), math.sqrt(r.k_fit / m - (r.c_fit / (2 * m)) ** 2)
        linear = 0.1 * np.exp(-a * r.t) * (np.cos(wd * r.t) + a / wd * np.sin(wd * r.t))
        assert r.bilinear_difference[case.key] == pytest.approx(np.max(np.abs(x - linear)), abs=1e-9)


def test_the_integrator_follows_the_closed_form_of_the_half_cycles():
    """bilinear_response's reversals, turning points and stops are those of half_cycles."""
    r = _results()
    friction = (r.friction_rebound, r.friction_compression)
    for case in r.cases:
        closed = case.closed_bilinear
        switches = case.bilinear.switches
        n = len(switches)
        # the integrator stops where the swing falls to rounding size (1e-15 of the start), and
        # the times of its last reversals, at swings of picometres, drift from the closed form
        # (its tolerance is relative to the start): they agree while the swing is above 1 nm
        assert 0 < n <= len(closed.reversals)
        sound = np.abs(closed.turning_points[:n]) > 1e-8 * 0.1
        assert sound[:2].all()
        np.testing.assert_allclose(switches[sound], closed.reversals[:n][sound], rtol=1e-8)
        np.testing.assert_allclose(case.bilinear.turning_points[sound], closed.turning_points[:n][sound], rtol=1e-6)
        if n < len(closed.reversals):
            assert abs(closed.turning_points[n]) <= 1e-15 * 0.1
        for threshold in (0.0, 1e-4, 1e-2):
            counted = np.count_nonzero(closed.swings[: len(switches)] > threshold)
            assert damper.count_reversals(case.bilinear, threshold) == counted
        rubbing = case.closed_friction
        assert case.friction.stuck_time == pytest.approx(rubbing.stuck_time, rel=1e-9)
        assert case.friction.stuck_at == pytest.approx(rubbing.stuck_at, rel=1e-8)
        np.testing.assert_allclose(case.friction.switches, rubbing.reversals, rtol=1e-9)
        assert len(
            damper.bilinear_response([0.0, 20.0], case.mass, r.c_fit, r.c_comp_fit, r.k_fit, friction=friction).switches
        ) == len(rubbing.reversals)


@pytest.mark.parametrize(
    ("m", "cr", "cc", "x0", "v0", "friction"),
    [
        (43.5, 697.8, 336.2, 0.1, 0.0, (0.0, 0.0)),
        (50.0, 697.8, 336.2, -0.05, 0.3, (0.0, 0.0)),  # below equilibrium, moving up
        (50.0, 697.8, 336.2, 0.1, 0.4, (15.6, 14.7)),  # moving away first: a rebound stroke
        (200.0, 1800.0, 1500.0, 0.1, -0.2, (20.0, 20.0)),
        (10.0, 697.8, 336.2, 0.1, -2.0, (0.0, 0.0)),  # rebound overdamped, entered with a velocity
        (5.0, 1200.0, 700.0, 0.1, 0.0, (5.0, 5.0)),  # compression overdamped from rest: it creeps
    ],
)
def test_half_cycles_against_a_tight_integration(m, cr, cc, x0, v0, friction):
    closed = damper.half_cycles(m, cr, cc, 3065.8, x0, v0, friction=friction, until=6.0)
    reversals, turning, outcome, when, where = reference_motion(m, cr, cc, 3065.8, x0, v0, friction, until=6.0)
    assert closed.outcome == outcome
    np.testing.assert_allclose(closed.reversals, reversals, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(closed.turning_points, turning, rtol=1e-8, atol=1e-15)
    if outcome == "sticks":
        assert (closed.stuck_time, closed.stuck_at) == pytest.approx((when, where), rel=1e-9)


def test_the_first_zero_of_the_velocity_by_sympy():
    """The closed form's first half cycle with a velocity, against sympy's solution of the ODE."""
    t = sp.Symbol("t", positive=True)
    x = sp.Function("x")
    for m, c, x0, v0 in [(50, 336, sp.Rational(1, 10), sp.Rational(3, 10)), (10, 700, sp.Rational(1, 10), -2)]:
        ode = sp.Eq(m * x(t).diff(t, 2) + c * x(t).diff(t) + 3065 * x(t), 0)
        solution = sp.dsolve(ode, x(t), ics={x(0): x0, x(t).diff(t).subs(t, 0): v0}).rhs
        velocity = sp.lambdify(t, solution.diff(t), "mpmath")
        closed = damper.half_cycles(m, c, c, 3065, float(x0), float(v0), until=0.0)
        import mpmath

        guess = closed.ends[0]
        root = mpmath.findroot(velocity, guess)
        assert float(root) == pytest.approx(guess, rel=1e-12)
        assert float(solution.subs(t, root)) == pytest.approx(closed.x_end[0], rel=1e-10)


def test_a_rebound_only_file_gives_the_single_coefficient_responses_only(tmp_path):
    lines = DAMPER.read_text().splitlines()
    path = tmp_path / "rebound only.csv"
    path.write_text("\n".join([lines[0], *(line for line in lines[1:] if line.startswith("rebound"))]) + "\n")
    r = _results(path)
    assert r.c_comp_fit is None and r.c_comp_intercept is None and r.friction_compression is None
    assert r.damper_strokes == "has no compression stroke, so the page shows one coefficient only"
    assert r.first_stroke_coefficient == "not fitted, the file has no compression stroke"
    assert r.one_coefficient_reading == "cannot be checked without a compression stroke"
    assert r.friction_reading == "there is no compression line, so no friction response is computed"
    for name in (
        "overshoot_bilinear",
        "overshoot_friction",
        "bilinear_difference",
        "reversals_friction",
        "reversals_span_bilinear",
    ):
        assert getattr(r, name) == dict.fromkeys(KEYS, chapter.NOT_COMPUTED)
    assert all(case.bilinear is None and case.friction is None for case in r.cases)
    assert [panel["bilinear"] for panel in r.panels] == [None] * 3 and all(p["friction"] is None for p in r.panels)
    assert list(r.overshoot_table.columns) == ["mass", "overshoot, one c (% of x(0))"]
    assert (
        "no compression stroke" in r.strokes_table.iloc[1, 1] and "no compression stroke" in r.friction_table.iloc[0, 1]
    )
    assert r.overshoot_linear["shock"] == pytest.approx(_decrement(43.5, r.c_fit, r.k_fit), rel=1e-12)
    assert str(path) in r.bench_files and r.bench_status == "only the spring test is the committed reconstruction"


def test_a_harder_damper_whose_compression_exceeds_rebound(tmp_path):
    from .test_end_to_end import write_other_bench

    spring, hard = write_other_bench(tmp_path)
    r = chapter.results(inputs.current({"SUSPENSION_SPRING_CSV": str(spring), "SUSPENSION_DAMPER_CSV": str(hard)}))
    assert r.c_comp_fit > r.c_fit
    assert r.first_stroke_coefficient == "the stronger of the two"
    assert r.one_coefficient_reading == "understates the damping of the compression stroke"
    assert r.overshoot_bilinear["shock"] < r.overshoot_linear["shock"]  # the stronger stroke first
    assert r.bench_status == "files of your own, not the committed reconstruction"


@pytest.mark.parametrize(
    ("intercepts", "reading", "forces"),
    [
        ((15.0, -20.0), "both intercepts have the sign of friction", (15.0, 20.0)),
        ((15.0, 5.0), "only the rebound intercept has the sign of friction", (15.0, 0.0)),
        ((-5.0, -20.0), "only the compression intercept has the sign of friction", (0.0, 20.0)),
        ((-5.0, 5.0), "neither intercept has the sign of friction, so friction changes nothing", (0.0, 0.0)),
    ],
)
def test_the_friction_read_from_each_sign_of_the_intercepts(tmp_path, intercepts, reading, forces):
    path = _write_damper(tmp_path / "d.csv", [("rebound", 700.0, intercepts[0]), ("compression", 335.0, intercepts[1])])
    r = _results(path)
    assert r.friction_reading == reading
    assert (r.friction_rebound, r.friction_compression) == pytest.approx(forces, abs=1e-6)
    if forces == (0.0, 0.0):  # no friction: the motion reverses without end, nothing sticks
        assert r.reversals_friction == dict.fromkeys(KEYS, "without end")
        assert r.friction_stuck_time == dict.fromkeys(KEYS, "never")
        assert all(panel["friction"] is None for panel in r.panels)
    else:
        for key, case in zip(KEYS, r.cases, strict=True):
            reversals, _, outcome, when, _where = reference_motion(
                case.mass, r.c_fit, r.c_comp_fit, r.k_fit, 0.1, 0.0, forces
            )
            assert outcome == "sticks" and r.reversals_friction[key] == len(reversals)
            assert r.friction_stuck_time[key] == pytest.approx(when, rel=1e-8)


def test_an_overdamped_stroke_creeps_and_a_start_inside_the_friction_band_never_moves(tmp_path):
    # compression overdamped at the masses of Figure 4 (c_c = 2000 N s/m, 2 sqrt(50 k) = 783 N s/m)
    path = _write_damper(tmp_path / "thick.csv", [("rebound", 700.0, 15.0), ("compression", 2000.0, -15.0)])
    r = _results(path)
    assert r.reversals_friction["fig4"] == 0 and r.friction_stuck_time["fig4"] == "never: it creeps to rest"
    assert r.overshoot_bilinear["fig4"] == 0.0 and r.overshoot_friction["fig4"] == 0.0
    # released inside the friction band: |k x0| <= F_c, it never moves (sticks at t = 0, at x0)
    r = _results(
        _write_damper(tmp_path / "sticky.csv", [("rebound", 700.0, 15.0), ("compression", 335.0, -15.0)]), x0=0.004
    )
    assert r.reversals_friction["shock"] == 0
    assert (r.friction_stuck_time["shock"], r.friction_stuck_at["shock"]) == (0.0, 0.004)
    assert all(panel["stuck"] == (0.0, 0.004) for panel in r.panels)


@pytest.mark.parametrize(
    ("x0", "v0", "stroke", "coefficient"),
    [
        (0.1, 0.0, "compression", "the weaker of the two"),
        (-0.05, 0.0, "rebound", "the stronger of the two"),
        (0.1, 0.5, "rebound", "the stronger of the two"),
        (-0.05, -0.5, "compression", "the weaker of the two"),
    ],
)
def test_the_first_stroke_follows_the_initial_state(x0, v0, stroke, coefficient):
    r = _results(x0=x0, v0=v0)
    assert (r.first_stroke, r.first_stroke_coefficient) == (stroke, coefficient)
    assert (r.x0, r.v0) == (x0, v0)


def test_equal_coefficients_and_the_phrases_of_the_edge_cases():
    assert chapter.coefficient_phrase("rebound", 700.0, 700.0) == "the same on both strokes"
    assert chapter.coefficient_phrase("rebound", 700.0, None) == "the only one fitted"
    assert chapter.coefficient_phrase("none", 700.0, 335.0) == "not used"
    assert chapter.first_stroke(0.0, 0.0) == "none"
    assert chapter.one_coefficient_reading(700.0, 700.0) == "describes both strokes"
    assert chapter.damper_strokes(335.0) == "has both strokes, and each gets its own coefficient"


@pytest.mark.parametrize("damper_csv", ["committed", "rebound only"])
def test_every_pasted_field_is_a_key_quantity_or_a_short_phrase(tmp_path, damper_csv):
    path = DAMPER
    if damper_csv == "rebound only":
        lines = DAMPER.read_text().splitlines()
        path = tmp_path / "r.csv"
        path.write_text("\n".join([lines[0], *(line for line in lines[1:] if line.startswith("rebound"))]) + "\n")
    r = _results(path)
    import dataclasses

    for field in dataclasses.fields(r):
        value = getattr(r, field.name)
        items = value.items() if isinstance(value, dict) else [(None, value)]
        for key, item in items:
            name = field.name if key is None else f"{field.name}_{key}"
            if isinstance(item, str):
                assert isinstance(item, Name) or len(item.split()) <= report.MAX_WORDS, name
            elif isinstance(item, int | float) and not isinstance(item, bool):
                quantities.get(name)  # raises for a number without its quantity
                report.rendered(name, item)
    shown = {n: report.rendered(n, getattr(r, n)) for n in ("k_fit", "c_fit", "response_span", "x0", "v0")}
    if damper_csv == "committed":
        assert shown == {
            "k_fit": "3065.8\xa0N/m",
            "c_fit": "697.8\xa0N\xa0s/m",
            "response_span": "9\xa0s",
            "x0": quantities.text("x0", 0.1),  # the inputs, as the free-response chapter writes them
            "v0": quantities.text("v0", 0.0),
        }
        assert report.rendered("overshoot_bilinear_shock", r.overshoot_bilinear["shock"]) == "19.6\xa0%"
        assert (
            report.rendered("friction_stuck_at_shock", r.friction_stuck_at["shock"]) == f"{quantities.MINUS}5.10\xa0mm"
        )
        assert list(r.friction_table.iloc[2]) == [
            ("43.5\xa0kg", "per shock"),
            "13.9",
            "1",
            "1.69",
            f"{quantities.MINUS}5.10",
        ]
        assert [panel["label"] for panel in r.panels] == [
            "50\xa0kg (heaviest of Figure 4)",
            "635.2\xa0kg (Figure 5)",
            "43.5\xa0kg (per shock)",
        ]


def _write_spring(path, k):
    """A spring file of F = k x at 0 ... 0.1 m, exactly."""
    path.write_text("force_N,displacement_m\n" + "".join(f"{k * x / 100:.6f},{x / 100:.4f}\n" for x in range(11)))
    return path


def _half_period(m, c, k):
    zeta = c / (2 * math.sqrt(m * k))
    return math.pi / (math.sqrt(k / m) * math.sqrt(1 - zeta**2))


@pytest.mark.timeout(120)
def test_a_lightly_damped_mass_bounds_the_span_to_its_most_half_cycles(tmp_path, monkeypatch):
    """k = 1 MN/m and c = 10 N s/m (the plausible ranges' corner): the mass per shock, zeta = 7.6e-4, would reverse
    about 2000 times before the 1000 kg mass decays, at some 4 ms each; the span stops at MOST_HALF_CYCLES of its
    half periods (10.4 s, not 54 s). Fails (by the timeout, or the span) if _span loses that bound. No damping
    ratio gives these files a Figure 5 mass of 1 kg or more (0.005 would), and the inputs refuse them: the check is
    lifted, so that the bound is still tried."""
    spring = _write_spring(tmp_path / "stiff.csv", 1e6)
    damper_csv = _write_damper(tmp_path / "light.csv", [("rebound", 10.0, 0.0), ("compression", 10.0, 0.0)])
    with pytest.raises(inputs.InputError, match=r"no damping ratio in .* gives such a mass"):
        _results(damper_csv, spring_csv=spring, masses="1000")
    lift_fig5_mass_check(monkeypatch)
    r = _results(damper_csv, spring_csv=spring, masses="1000")
    shock = r.mass_per_shock
    assert r.response_span == pytest.approx(chapter.MOST_HALF_CYCLES * _half_period(shock, 10.0, 1e6), rel=1e-9)
    assert r.reversals_span_linear["shock"] <= chapter.MOST_HALF_CYCLES
    assert r.reversals_span_linear["fig4"] < chapter.MOST_HALF_CYCLES  # the slower mass binds nothing
    assert len(r.t) == int(chapter.RATE * r.response_span) + 1


@pytest.mark.timeout(120)
def test_a_long_span_is_drawn_on_at_most_most_points(tmp_path, monkeypatch):
    """Overdamped far beyond critical (k = 1 kN/m, c = 100 kN s/m): Figure 5's mass, c^2 / (4 k 0.25^2) = 4e7 kg,
    decays over an hour, and 200 points a second would be 780,000 of them for each response. Fails if the grid
    loses its MOST_POINTS bound (or, by the timeout, if the 50 kg mass's stiff creep is integrated by DOP853). The
    inputs refuse such a Figure 5 mass (none of 1 to 1000 kg has a damping ratio below 1 with these files): the
    check is lifted, so that the bound is still tried."""
    spring = _write_spring(tmp_path / "soft.csv", 1e3)
    damper_csv = _write_damper(tmp_path / "hard.csv", [("rebound", 1e5, 0.0), ("compression", 1e5, 0.0)])
    with pytest.raises(inputs.InputError, match=r"no damping ratio in .* gives such a mass"):
        _results(damper_csv, spring_csv=spring)
    lift_fig5_mass_check(monkeypatch)
    r = _results(damper_csv, spring_csv=spring)
    m_fig5 = 1e5**2 / (4 * 1e3 * 0.25**2)
    assert r.m_fig5 == pytest.approx(m_fig5, rel=1e-9)
    assert r.response_span == math.ceil(1.25 * math.log(50) / (1e5 / (2 * m_fig5)))  # 3913 s
    assert len(r.t) == chapter.MOST_POINTS and r.t[-1] == r.response_span


def test_the_committed_spans_bound_nothing():
    """With the committed files no mass rings past MOST_HALF_CYCLES (zeta >= 0.25): the span is the decay's, 9 s."""
    r = _results()
    assert r.response_span == 9.0 and len(r.t) == 9 * chapter.RATE + 1
    for key in KEYS:
        assert r.reversals_span_linear[key] < chapter.MOST_HALF_CYCLES


def _zeta_for_half_cycles(n):
    """The damping ratio whose swing decays to 1e-15 of its start in ``n`` half cycles: each half cycle multiplies it
    by exp(-pi zeta / sqrt(1 - zeta^2)) (the logarithmic decrement), so ln(1e15) sqrt(1 - zeta^2) / (pi zeta) = n."""
    return math.log(1e15) / math.hypot(math.pi * n, math.log(1e15))


@pytest.mark.parametrize(("n", "bound"), [(499.9, False), (500.1, True)])
def test_a_mass_bounds_the_span_only_if_it_swings_past_500_half_cycles(n, bound):
    """A 10 kg mass damped to decay to rounding (1e-15) in 499.9 or 500.1 half cycles, beside a 1000 kg one (ten times
    its half period, and swinging some 5000 half cycles: it always bounds the span). At 500.1 the 10 kg mass bounds the
    span to 500 of its own half periods; at 499.9 it does not, and the 1000 kg mass's 500 half periods are the span.
    Fails if every underdamped mass bounds the span (zeta == 0 or ...: == for !=), or the count moves by 0.05 %
    (sqrt(1 - zeta^2) divided, not multiplied; 500 or 1e15 changed)."""
    k, light, heavy = 3065.0, 10.0, 1000.0
    zeta = _zeta_for_half_cycles(n)
    c = 2 * zeta * math.sqrt(light * k)
    binding = light if bound else heavy
    zeta_binding = c / (2 * math.sqrt(binding * k))
    expected = 500 * math.pi / (math.sqrt(k / binding) * math.sqrt(1 - zeta_binding**2))
    assert chapter._span([light, heavy], c, k) == pytest.approx(expected, rel=1e-12)


def test_the_lighter_stroke_s_coefficient_decides_which_mass_swings_on():
    """Rebound 100 N s/m, compression 1 N s/m on 3065 N/m: on the rebound coefficient alone neither 1 kg (zeta 0.9) nor
    1000 kg (0.029, some 380 half cycles to rounding) swings past 500 half cycles, and the span would be the 1000 kg
    mass's decay to 2 %, 98 s; on the compression stroke's 1 N s/m the 1 kg mass (zeta 0.009) swings some 1200, and
    bounds the span to 500 of its half periods, 28 s. Fails if _span ignores c_lighter."""
    k, c_rebound, c_compression = 3065.0, 100.0, 1.0
    assert chapter._span([1.0, 1000.0], c_rebound, k) == math.ceil(1.25 * math.log(50) / (c_rebound / (2 * 1000.0)))
    zeta = c_compression / (2 * math.sqrt(1.0 * k))
    expected = 500 * math.pi / (math.sqrt(k / 1.0) * math.sqrt(1 - zeta**2))
    assert chapter._span([1.0, 1000.0], c_rebound, k, c_compression) == pytest.approx(expected, rel=1e-12)


def test_an_undamped_stroke_bounds_the_span_to_500_half_periods():
    """c_lighter = 0: the swing never decays, and the 1 kg mass's 500 undamped half periods, 500 pi sqrt(m / k) = 28 s,
    bound the span (the 1000 kg mass's decay on 100 N s/m, 98 s); a ratio of 0 is not divided by."""
    k = 3065.0
    assert chapter._span([1.0, 1000.0], 100.0, k, 0.0) == pytest.approx(500 * math.pi * math.sqrt(1.0 / k), rel=1e-12)


def test_an_overdamped_mass_does_not_swing_and_its_span_is_its_creep_s():
    """30 kg on 3065 N/m and 700 N s/m (zeta 1.15, the paper's lightest mass on the committed rebound): no half cycle
    to count; the span is its slow root's decay to 2 %, with a margin: ceil(1.25 ln 50 / (sigma - sqrt(sigma^2-k/m))).
    Fails if the check of a swing takes in overdamped ratios (zeta < 2 for < 1: the square root of a negative)."""
    m, c, k = 30.0, 700.0, 3065.0
    sigma = c / (2 * m)
    assert c / (2 * math.sqrt(m * k)) > 1
    assert chapter._span([m], c, k) == math.ceil(1.25 * math.log(50) / (sigma - math.sqrt(sigma**2 - k / m)))
