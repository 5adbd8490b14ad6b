"""The asymmetric damper: the paper's one coefficient against one per stroke, and seal friction.

Three masses are released as in the paper: the heaviest of Figure 4, the mass of Figure 5 (its
damping ratio with the fitted k and rebound c) and the sprung mass of one rear shock. Each moves
with the paper's single (rebound) coefficient, with the rebound coefficient while extending and
the compression coefficient while compressing (:func:`suspension.damper.bilinear_response`), and
with that damper plus a Coulomb friction read from the intercepts of the absorber lines, if they
are friction. The reversals, and when and where the mass sticks, come from the closed form of
the half cycles (:func:`suspension.damper.half_cycles`), not from the integrator.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> r.first_stroke, r.first_stroke_coefficient
('compression', 'the weaker of the two')
>>> r.reversals_friction["shock"], round(r.friction_stuck_at["shock"] * 1e3, 2)
(1, -5.1)
"""

import dataclasses
import math

import numpy as np
import pandas as pd

from .. import damper, model, quantities
from . import bench as _bench

__all__ = [
    "AsymmetricDamper",
    "Case",
    "coefficient_phrase",
    "damper_strokes",
    "first_stroke",
    "friction_forces",
    "friction_reading",
    "one_coefficient_reading",
    "overshoot",
    "results",
    "stick_entries",
]

#: What the page shows where a file gives no compression stroke.
NOT_COMPUTED = "not computed"
#: The masses, in the order of the tables and panels: key, what it is, its colour in every figure.
MASSES = (
    ("fig4", "the heaviest of Figure 4", None),
    ("fig5", "Figure 5", "Figure 5"),
    ("shock", "per shock", "per shock"),
)
#: Points per second of the time grid of the figure and of the largest differences.
RATE = 200
#: The most points of that grid: over a longer span (hours, with bench data far from the paper's) it is sparser.
MOST_POINTS = 20_001
#: The most half cycles a mass makes in the span: a lightly damped one (zeta = 1.6e-4, a 1000 kg mass on 1 MN/m and
#: 10 N s/m, reverses some 10^4 times before it decays to 2 %) shortens the span, since the integrator takes about
#: 4 ms a half cycle.
MOST_HALF_CYCLES = 500
# A swing decays to rounding (1e-15 of x0) after ln(1e15) / decrement half cycles, where the integrator stops.
_ROUNDING = math.log(1e15)


@dataclasses.dataclass(frozen=True)
class Case:  # numpydoc ignore=EX01
    """One mass and its responses.

    Attributes
    ----------
    key : str
        ``"fig4"``, ``"fig5"`` or ``"shock"``.
    label : tuple of str
        The mass and what it is, such as ``("43.5 kg", "per shock")``: a two-line table cell.
    mass : float
        The mass (kg).
    colour : float or str
        Its key for :func:`suspension.plots.mass_colour`.
    linear : ndarray
        x(t) (m) with the paper's one coefficient, the rebound one.
    bilinear, friction : suspension.damper.BilinearResponse or None
        The integrated responses with two coefficients, without and with friction (None without
        a compression stroke).
    closed_linear, closed_bilinear, closed_friction : suspension.damper.HalfCycles or None
        The same motions in closed form, half cycle by half cycle.
    """

    key: str
    label: tuple
    mass: float
    colour: object
    linear: np.ndarray
    bilinear: object
    friction: object
    closed_linear: damper.HalfCycles
    closed_bilinear: object
    closed_friction: object


@dataclasses.dataclass(frozen=True)
class AsymmetricDamper:  # numpydoc ignore=EX01
    """What the asymmetric-damper chapter shows.

    Attributes
    ----------
    bench_files, damper_csv : suspension.chapters.bench.Name
        The bench files' names, and the absorber file's, shown literally.
    bench_status : str
        What the bench files are (:func:`suspension.chapters.bench.status`).
    k_fit, c_fit : float
        The fitted spring rate (N/m) and rebound coefficient (N s/m).
    c_comp_fit, c_comp_intercept : float or None
        The compression coefficient (N s/m) and its line's intercept (N); None without a
        compression stroke.
    c_intercept : float
        The intercept of the rebound line (N).
    friction_rebound : float
        The rebound friction read from the intercept (N), zero where it has not friction's sign.
    friction_compression : float or None
        Likewise on compression; None without a compression stroke.
    x0, v0 : float
        The initial displacement (m) and velocity (m/s).
    m_fig4_heaviest, m_fig5, mass_per_shock : float
        The three masses (kg).
    response_span : float
        The time span of the figure (s).
    first_stroke, first_stroke_coefficient : str
        The stroke of the first half cycle and what its coefficient is (:func:`first_stroke`,
        :func:`coefficient_phrase`).
    damper_strokes, one_coefficient_reading, friction_reading : str
        Phrases: :func:`damper_strokes`, :func:`one_coefficient_reading`, :func:`friction_reading`.
    overshoot_linear, overshoot_bilinear, overshoot_friction : dict
        Per mass key, the overshoot as a share of x(0) (:func:`overshoot`); the last two are
        :data:`NOT_COMPUTED` without a compression stroke.
    bilinear_difference : dict
        Per mass key, the largest difference (m) between the one- and two-coefficient responses.
    reversals_friction, friction_stuck_time, friction_stuck_at : dict
        Per mass key, with friction: the reversals before the mass stops, when (s) and where (m)
        it sticks, or phrases (:func:`stick_entries`).
    reversals_span_linear, reversals_span_bilinear : dict
        Per mass key, the reversals within the span without friction, by the closed form.
    t : ndarray
        The times of the figure (s).
    cases : tuple of Case
        The three masses and their responses.
    """

    bench_files: _bench.Name
    damper_csv: _bench.Name
    bench_status: str
    k_fit: float
    c_fit: float
    c_comp_fit: float | None
    c_intercept: float
    c_comp_intercept: float | None
    friction_rebound: float
    friction_compression: float | None
    x0: float
    v0: float
    m_fig4_heaviest: float
    m_fig5: float
    mass_per_shock: float
    response_span: float
    first_stroke: str
    first_stroke_coefficient: str
    damper_strokes: str
    one_coefficient_reading: str
    friction_reading: str
    overshoot_linear: dict
    overshoot_bilinear: dict
    overshoot_friction: dict
    bilinear_difference: dict
    reversals_friction: dict
    friction_stuck_time: dict
    friction_stuck_at: dict
    reversals_span_linear: dict
    reversals_span_bilinear: dict
    t: np.ndarray
    cases: tuple

    @property
    def two_strokes(self):  # numpydoc ignore=RT01,EX01
        """True when the absorber file has a compression stroke."""
        return self.c_comp_fit is not None

    @property
    def strokes_table(self):  # numpydoc ignore=RT01,EX01
        """The absorber lines: each stroke's slope and intercept, and the friction read from it."""
        n = quantities.number
        rows = [
            (
                "rebound",
                n("c_fit", self.c_fit),
                n("c_intercept", self.c_intercept),
                n("friction_rebound", self.friction_rebound),
            )
        ]
        if self.two_strokes:
            rows.append(
                (
                    "compression",
                    n("c_comp_fit", self.c_comp_fit),
                    n("c_comp_intercept", self.c_comp_intercept),
                    n("friction_compression", self.friction_compression),
                )
            )
        else:
            rows.append(("compression", "no compression stroke", "–", "–"))
        return pd.DataFrame(rows, columns=["stroke", "c (N s/m)", "intercept (N)", "read as friction (N)"])

    def _mass_column(self):
        return [case.label for case in self.cases]

    @property
    def overshoot_table(self):  # numpydoc ignore=RT01,EX01
        """Per mass: the overshoot with one and with two coefficients, and their largest difference."""
        n = quantities.number
        frame = {
            "mass": self._mass_column(),
            "overshoot, one c (% of x(0))": [n("overshoot_linear", self.overshoot_linear[c.key]) for c in self.cases],
        }
        if self.two_strokes:
            frame["overshoot, two c (% of x(0))"] = [
                n("overshoot_bilinear", self.overshoot_bilinear[c.key]) for c in self.cases
            ]
            frame["largest difference (mm)"] = [
                n("bilinear_difference", self.bilinear_difference[c.key]) for c in self.cases
            ]
        return pd.DataFrame(frame)

    @property
    def friction_table(self):  # numpydoc ignore=RT01,EX01
        """Per mass, with friction: the overshoot, the reversals, and when and where the mass sticks."""
        if not self.two_strokes:
            return pd.DataFrame(
                {"mass": self._mass_column(), "with friction": ["not computed: no compression stroke"] * 3}
            )

        return pd.DataFrame(
            {
                "mass": self._mass_column(),
                "overshoot (% of x(0))": [
                    _cell("overshoot_friction", self.overshoot_friction[c.key]) for c in self.cases
                ],
                "reversals before it sticks": [
                    _cell("reversals_friction", self.reversals_friction[c.key]) for c in self.cases
                ],
                "sticks at t (s)": [_cell("friction_stuck_time", self.friction_stuck_time[c.key]) for c in self.cases],
                "at x (mm)": [_cell("friction_stuck_at", self.friction_stuck_at[c.key]) for c in self.cases],
            }
        )

    @property
    def panels(self):  # numpydoc ignore=RT01,EX01
        """The cases of :func:`suspension.plots.bilinear_figure`, one panel per mass."""
        rubbing = self.two_strokes and (self.friction_rebound > 0 or self.friction_compression > 0)
        out = []
        for case in self.cases:
            closed = case.closed_friction
            sticks = rubbing and closed.outcome == "sticks" and closed.stuck_time <= self.t[-1]
            out.append(
                dict(
                    label=f"{case.label[0]} ({case.label[1]})",
                    mass=case.colour,
                    linear=case.linear,
                    bilinear=None if case.bilinear is None else case.bilinear.x,
                    friction=case.friction.x if rubbing else None,
                    stuck=(closed.stuck_time, closed.stuck_at) if sticks else None,
                )
            )
        return out


def _cell(key, value):
    """A number as its quantity writes it; a phrase as it is."""
    return quantities.number(key, value) if isinstance(value, int | float) else value


def first_stroke(x0, v0):
    """The stroke of the first half cycle: the way the mass first moves from its initial state.

    Parameters
    ----------
    x0, v0 : float
        Initial displacement (m, upward from the static equilibrium) and velocity (m/s).

    Returns
    -------
    str
        ``"rebound"`` if the mass first moves up (the suspension extends), ``"compression"`` if
        it moves down; ``"none"`` if it starts at rest at the equilibrium.

    Examples
    --------
    >>> first_stroke(0.1, 0.0), first_stroke(0.1, 0.5), first_stroke(-0.05, 0.0)
    ('compression', 'rebound', 'rebound')
    """
    direction = np.sign(v0) if v0 != 0 else -np.sign(x0)
    return {1.0: "rebound", -1.0: "compression"}.get(float(direction), "none")


def coefficient_phrase(stroke, c_rebound, c_compression):
    """What the coefficient of a stroke is, beside the other stroke's.

    Parameters
    ----------
    stroke : str
        ``"rebound"`` or ``"compression"`` (as :func:`first_stroke` gives it), or ``"none"``.
    c_rebound : float
        The rebound coefficient (N s/m).
    c_compression : float or None
        The compression coefficient, None when the file has no compression stroke.

    Returns
    -------
    str
        ``"the weaker of the two"``, ``"the stronger of the two"`` or ``"the same on both
        strokes"``; without a compression stroke ``"the only one fitted"`` (rebound) or
        ``"not fitted, the file has no compression stroke"``; ``"not used"`` for ``"none"``.

    Examples
    --------
    >>> coefficient_phrase("compression", 697.8, 336.2), coefficient_phrase("rebound", 697.8, 336.2)
    ('the weaker of the two', 'the stronger of the two')
    >>> coefficient_phrase("compression", 1500.0, 1800.0)
    'the stronger of the two'
    >>> coefficient_phrase("compression", 697.8, None)
    'not fitted, the file has no compression stroke'
    """
    if stroke == "none":
        return "not used"
    if c_compression is None:
        return "the only one fitted" if stroke == "rebound" else "not fitted, the file has no compression stroke"
    if math.isclose(c_rebound, c_compression, rel_tol=1e-9):
        return "the same on both strokes"
    mine, other = (c_rebound, c_compression) if stroke == "rebound" else (c_compression, c_rebound)
    return "the weaker of the two" if mine < other else "the stronger of the two"


def damper_strokes(c_compression):
    """What the absorber file gives, and so what the page shows.

    Parameters
    ----------
    c_compression : float or None
        The compression coefficient, None when the file has no compression stroke.

    Returns
    -------
    str
        A phrase that completes "The absorber file ...".

    Examples
    --------
    >>> damper_strokes(336.2)
    'has both strokes, and each gets its own coefficient'
    >>> damper_strokes(None)
    'has no compression stroke, so the page shows one coefficient only'
    """
    if c_compression is None:
        return "has no compression stroke, so the page shows one coefficient only"
    return "has both strokes, and each gets its own coefficient"


def one_coefficient_reading(c_rebound, c_compression):
    """What the paper's single (rebound) coefficient does to the compression stroke.

    Parameters
    ----------
    c_rebound : float
        The rebound coefficient (N s/m).
    c_compression : float or None
        The compression coefficient, None when the file has no compression stroke.

    Returns
    -------
    str
        A phrase that completes "The paper's single coefficient ...".

    Examples
    --------
    >>> one_coefficient_reading(697.8, 336.2)
    'overstates the damping of the compression stroke'
    >>> one_coefficient_reading(1500.0, 1800.0)
    'understates the damping of the compression stroke'
    >>> one_coefficient_reading(700.0, 700.0), one_coefficient_reading(700.0, None)
    ('describes both strokes', 'cannot be checked without a compression stroke')
    """
    if c_compression is None:
        return "cannot be checked without a compression stroke"
    if math.isclose(c_rebound, c_compression, rel_tol=1e-9):
        return "describes both strokes"
    word = "overstates" if c_compression < c_rebound else "understates"
    return f"{word} the damping of the compression stroke"


def friction_forces(intercept_rebound, intercept_compression):
    """The Coulomb friction the intercepts give, if they are friction.

    Friction opposes the motion, so it shifts the rebound line up (a positive intercept) and the
    compression line down (a negative one); an intercept of the other sign gives no friction.

    Parameters
    ----------
    intercept_rebound : float
        The intercept of the rebound line (N).
    intercept_compression : float or None
        The intercept of the compression line (N), None without a compression stroke.

    Returns
    -------
    tuple
        ``(F_rebound, F_compression)``, magnitudes in N (``F_compression`` None without a
        compression stroke).

    Examples
    --------
    >>> friction_forces(15.6, -14.7)
    (15.6, 14.7)
    >>> friction_forces(-3.0, 2.0), friction_forces(15.6, None)
    ((0.0, 0.0), (15.6, None))
    """
    rebound = max(float(intercept_rebound), 0.0)
    compression = None if intercept_compression is None else max(-float(intercept_compression), 0.0)
    return rebound, compression


def friction_reading(friction_rebound, friction_compression):
    """Which intercepts can be read as friction, as a phrase.

    Parameters
    ----------
    friction_rebound : float
        The rebound friction of :func:`friction_forces` (N).
    friction_compression : float or None
        The compression friction, None without a compression stroke.

    Returns
    -------
    str
        A phrase of at most twelve words.

    Examples
    --------
    >>> friction_reading(15.6, 14.7)
    'both intercepts have the sign of friction'
    >>> friction_reading(0.0, 14.7)
    'only the compression intercept has the sign of friction'
    >>> friction_reading(0.0, 0.0)
    'neither intercept has the sign of friction, so friction changes nothing'
    >>> friction_reading(15.6, None)
    'there is no compression line, so no friction response is computed'
    """
    if friction_compression is None:
        return "there is no compression line, so no friction response is computed"
    signs = [
        name for name, force in (("rebound", friction_rebound), ("compression", friction_compression)) if force > 0
    ]
    if len(signs) == 2:
        return "both intercepts have the sign of friction"
    if signs:
        return f"only the {signs[0]} intercept has the sign of friction"
    return "neither intercept has the sign of friction, so friction changes nothing"


def overshoot(closed, x0, v0):
    """The overshoot: the farthest the mass goes past the equilibrium, as a share of ``|x0|``.

    Within a half cycle the displacement is monotonic, so the farthest point beyond the
    equilibrium, on the side opposite the start, is a turning point of the closed form, the
    point where the mass sticks, or the equilibrium a creeping stroke tends to.

    Parameters
    ----------
    closed : suspension.damper.HalfCycles
        The motion, in closed form.
    x0, v0 : float
        The initial state (m, m/s); the start's side is that of ``x0`` (of ``v0`` if ``x0`` is 0).

    Returns
    -------
    float
        The overshoot over ``|x0|`` (over the largest ``|x|`` if ``x0`` is 0), 0 if the mass
        never crosses the equilibrium.

    Examples
    --------
    >>> from suspension import damper
    >>> closed = damper.half_cycles(640.0, 700.0, 700.0, 3065.0, 0.1, 0.0, until=20.0)
    >>> round(overshoot(closed, 0.1, 0.0), 4)  # exp(-pi zeta / sqrt(1 - zeta^2)), zeta = 0.2499
    0.4445
    """
    side = np.sign(x0) or np.sign(v0) or 1.0
    points = [closed.x_end]
    if closed.stuck_at is not None:
        points.append([closed.stuck_at])
    far = -side * np.concatenate([np.asarray(p, dtype=float) for p in points])
    reach = max(0.0, float(far.max())) if far.size else 0.0
    scale = abs(x0) or max([reach, *np.abs(closed.x_end)]) or 1.0
    return reach / scale


def stick_entries(closed):
    """With friction: the reversals before the mass stops, and when and where it sticks.

    Parameters
    ----------
    closed : suspension.damper.HalfCycles
        The motion with friction, in closed form.

    Returns
    -------
    tuple
        ``(reversals, time, position)``: an int and two floats (s, m) when the mass sticks;
        otherwise phrases for the table and the page.

    Examples
    --------
    >>> from suspension import damper
    >>> reversals, when, where = stick_entries(damper.half_cycles(50.0, 700.0, 335.0, 3065.0, friction=(15.0, 15.0)))
    >>> reversals, round(when, 3), round(where * 1e3, 2)
    (1, 1.34, -4.87)
    >>> stick_entries(damper.half_cycles(20.0, 2000.0, 2000.0, 3065.0, friction=(5.0, 5.0)))
    (0, 'never: it creeps to rest', 'never: it creeps to rest')
    >>> stick_entries(damper.half_cycles(50.0, 700.0, 335.0, 3065.0, until=5.0))
    ('without end', 'never', 'never')
    """
    if closed.outcome == "sticks":
        return len(closed.reversals), float(closed.stuck_time), float(closed.stuck_at)
    if closed.outcome == "creeps":
        return len(closed.reversals), "never: it creeps to rest", "never: it creeps to rest"
    return "without end", "never", "never"


def _span(masses, c, k, c_lighter=None):
    """Long enough for the slowest one-coefficient response to decay to 2 %, with a margin (s).

    A mass that would still swing after :data:`MOST_HALF_CYCLES` half cycles, on the stroke of the lighter
    coefficient ``c_lighter`` (default ``c``), bounds the span to that many of its half periods.
    """
    slowest = min(-float(model.characteristic_roots(m, c, k)[0].real) for m in masses)
    span = float(np.ceil(1.25 * np.log(50) / slowest))
    c_lighter = c if c_lighter is None else c_lighter
    for m in masses:
        zeta = float(model.damping_ratio(m, c_lighter, k))
        if zeta < 1:
            root = math.sqrt((1 - zeta) * (1 + zeta))
            if zeta == 0 or _ROUNDING * root / (math.pi * zeta) > MOST_HALF_CYCLES:  # it rings for longer
                half_period = math.pi / (math.sqrt(k / m) * root)
                span = min(span, MOST_HALF_CYCLES * half_period)
    return span


def results(inp):  # numpydoc ignore=EX01
    """The responses of the three masses with one coefficient, two, and two with friction.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force (both bench files are read).

    Returns
    -------
    AsymmetricDamper
        The chapter's results.

    Examples
    --------
    >>> from suspension import inputs
    >>> r = results(inputs.current({}))
    >>> r.overshoot_table["overshoot, two c (% of x(0))"].tolist()
    ['22.5', '68.3', '19.6']
    """
    b = _bench.bench(inp)
    k, c_r, c_c = b.k, b.c, b.c_compression
    intercept_r = float(b.c_fits["rebound"].intercept)
    intercept_c = None if c_c is None else float(b.c_fits["compression"].intercept)
    f_r, f_c = friction_forces(intercept_r, intercept_c)
    x0, v0 = float(inp.x0), float(inp.v0)
    m_fig4 = float(max(inp.masses))
    m_fig5 = _bench.fig5_mass(float(inp.zeta), k, c_r, files=(inp.spring_csv, inp.damper_csv))
    m_shock = float(inp.mass_per_shock)
    masses = {"fig4": m_fig4, "fig5": m_fig5, "shock": m_shock}
    labels = {
        "fig4": (quantities.text("m_fig4", m_fig4), "heaviest of Figure 4"),
        "fig5": (quantities.text("m_fig5", m_fig5), "Figure 5"),
        "shock": (quantities.text("mass_per_shock", m_shock), "per shock"),
    }
    span = _span(masses.values(), c_r, k, c_r if c_c is None else min(c_r, c_c))
    t = np.linspace(0.0, span, min(int(RATE * span), MOST_POINTS - 1) + 1)
    cases, out = [], {name: {} for name in ("ol", "ob", "of", "diff", "rev", "when", "where", "span_l", "span_b")}
    for key, _, colour in MASSES:
        m = masses[key]
        linear = model.free_response(t, m, c_r, k, x0, v0)
        closed_linear = damper.half_cycles(m, c_r, c_r, k, x0, v0, until=span)
        out["ol"][key] = overshoot(closed_linear, x0, v0)
        out["span_l"][key] = closed_linear.reversals_until(span)
        plain = rubbing = closed_plain = closed_rubbing = None
        if c_c is None:
            for name in ("ob", "of", "diff", "rev", "when", "where", "span_b"):
                out[name][key] = NOT_COMPUTED
        else:
            plain = damper.bilinear_response(t, m, c_r, c_c, k, x0, v0)
            rubbing = damper.bilinear_response(t, m, c_r, c_c, k, x0, v0, friction=(f_r, f_c))
            closed_plain = damper.half_cycles(m, c_r, c_c, k, x0, v0, until=span)
            # friction ends the motion (it sticks, or creeps to rest): follow it to the end
            closed_rubbing = (
                damper.half_cycles(m, c_r, c_c, k, x0, v0, friction=(f_r, f_c)) if f_r or f_c else closed_plain
            )
            out["ob"][key] = overshoot(closed_plain, x0, v0)
            out["of"][key] = overshoot(closed_rubbing, x0, v0)
            out["diff"][key] = float(np.max(np.abs(plain.x - linear)))
            out["rev"][key], out["when"][key], out["where"][key] = stick_entries(closed_rubbing)
            out["span_b"][key] = closed_plain.reversals_until(span)
        cases.append(
            Case(
                key,
                labels[key],
                m,
                m if colour is None else colour,
                linear,
                plain,
                rubbing,
                closed_linear,
                closed_plain,
                closed_rubbing,
            )
        )
    stroke = first_stroke(x0, v0)
    return AsymmetricDamper(
        bench_files=b.files,
        damper_csv=_bench.Name(b.damper_source.name),
        bench_status=b.status,
        k_fit=k,
        c_fit=c_r,
        c_comp_fit=c_c,
        c_intercept=intercept_r,
        c_comp_intercept=intercept_c,
        friction_rebound=f_r,
        friction_compression=f_c,
        x0=x0,
        v0=v0,
        m_fig4_heaviest=m_fig4,
        m_fig5=m_fig5,
        mass_per_shock=m_shock,
        response_span=span,
        first_stroke=stroke,
        first_stroke_coefficient=coefficient_phrase(stroke, c_r, c_c),
        damper_strokes=damper_strokes(c_c),
        one_coefficient_reading=one_coefficient_reading(c_r, c_c),
        friction_reading=friction_reading(f_r, f_c),
        overshoot_linear=out["ol"],
        overshoot_bilinear=out["ob"],
        overshoot_friction=out["of"],
        bilinear_difference=out["diff"],
        reversals_friction=out["rev"],
        friction_stuck_time=out["when"],
        friction_stuck_at=out["where"],
        reversals_span_linear=out["span_l"],
        reversals_span_bilinear=out["span_b"],
        t=t,
        cases=tuple(cases),
    )
