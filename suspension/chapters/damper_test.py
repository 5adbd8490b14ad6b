"""The absorber test (Figure 3): a line per stroke, what its intercept may mean, and whether a line is enough.

The paper's damping coefficient c is the slope of force against piston speed on the rebound
stroke. Each stroke of the file gets its own least-squares line ``F = c v + F_0``; the
compression stroke, when the file has one, gives ``c_c``. The intercept ``F_0`` has the sign of
seal friction on the committed data, but a digressive damper without any friction has one too
(:func:`digressive_intercept`), so the chapter reads it as friction only as one reading
(:func:`intercept_phrase`).

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> round(r.c_fit, 1), r.c_paper_where, r.c_larger
(697.8, 'inside', 'the rebound damping is the larger, 2.08 times the compression damping')
"""

import dataclasses

import numpy as np
import pandas as pd

from .. import data, fit, inputs, paper, quantities
from . import bench as _bench
from .spring_test import bend_phrases, where

__all__ = [
    "DIGRESSIVE_EXPONENT",
    "DamperTest",
    "comparison",
    "compression_text",
    "digressive_intercept",
    "familywise",
    "intercept_phrase",
    "results",
]

#: The exponent of the frictionless digressive damper ``F = c v^n`` that the chapter fits by a line.
DIGRESSIVE_EXPONENT = 0.8

#: The sign friction gives the force of each stroke: it opposes the motion.
FRICTION_SIGN = {"rebound": 1.0, "compression": -1.0}

#: What a significant quadratic term means on each stroke, for a positive and a negative term.
#: The compression forces are negative, so the signs are reversed there.
BENDS = {
    "rebound": (
        "progressive: the force grows faster than linearly with speed",
        "digressive: the force grows slower than linearly with speed",
    ),
    "compression": (
        "digressive: the force grows slower than linearly with speed",
        "progressive: the force grows faster than linearly with speed",
    ),
}

#: The phrases of a file without a compression stroke.
NO_COMPRESSION = "not measured, as the file has no compression stroke"
ONLY_REBOUND = "only the rebound stroke is in the file"


@dataclasses.dataclass(frozen=True)
class DamperTest:  # numpydoc ignore=EX01
    """What the absorber-test chapter shows.

    The fields ``c_comp_*`` are None when the file has no compression stroke (and are then not
    pasted); ``c_comp_text`` and ``c_larger`` say so in words.

    Attributes
    ----------
    source : suspension.inputs.Source
        The file read.
    data : pandas.DataFrame
        The test as loaded (``stroke``, ``velocity_m_per_s``, ``force_N``), indexed by the row of
        the file.
    fits : dict of str to suspension.fit.LineFit
        The least-squares line of each stroke in the file (``"rebound"``, ``"compression"``).
    bends : dict of str to suspension.fit.Curvature
        The t-test of a quadratic term fitted beside each line.
    conversions : tuple
        ``(original column, SI column, factor)`` for each column converted to SI units.
    warnings : tuple of str
        The plausibility warnings of :func:`suspension.data.plausibility`.
    damper_csv, bench_files : suspension.chapters.bench.Name
        The file's name, shown literally (the page's banner names its bench files).
    bench_status, units_note, rows_note : str
        What the file is (:func:`suspension.chapters.bench.status`), the columns converted to SI
        units on reading (:func:`suspension.chapters.bench.units_note`), and which rows the page
        lists (:func:`suspension.chapters.bench.rows_note`).
    c_fit, c_se, c_intercept, c_r2, c_n, c_p_curvature : float
        The rebound line: slope, its standard error, intercept (N), R², number of points, and
        the p-value of its curvature test.
    c_fit_ci, c_intercept_ci : tuple of float
        The 95 % confidence intervals of the rebound slope and intercept.
    c_comp_fit, c_comp_se, c_comp_intercept, c_comp_r2, c_comp_n, c_comp_p_curvature : float or None
        The same of the compression line.
    c_comp_fit_ci, c_comp_intercept_ci : tuple of float or None
        The intervals of the compression line.
    c_max_speed : float
        The largest piston speed of the test (m/s), either stroke.
    c_ratio, c_comp_ratio : float or None
        ``c / c_c`` and ``c_c / c``.
    c_paper_where : str
        Where the paper's 700 N s/m lies: ``"inside"`` or ``"outside"`` the rebound interval.
    c_comp_text : str
        The compression coefficient with its unit, or that it is not measured
        (:func:`compression_text`).
    c_larger : str
        Which stroke damps more, and by what factor (:func:`comparison`).
    c_intercept_reading, c_comp_intercept_reading : str or None
        Where each intercept's interval lies against zero and the sign of friction
        (:func:`intercept_phrase`).
    c_bend, c_bend_reading, c_comp_bend, c_comp_bend_reading : str or None
        Each stroke's curvature test and its reading
        (:func:`suspension.chapters.spring_test.bend_phrases`).
    c_comp_bend_text : str
        The compression stroke's curvature test, or that the file has no compression stroke.
    c_familywise : float
        The chance that a file of straight lines shows a significant bend on at least one of its
        strokes (:func:`familywise`).
    c_digressive_intercept : float
        The intercept (N) of the line fitted to a frictionless ``F = c v^0.8``, with ``c`` the
        fitted rebound slope, at the file's rebound speeds (:func:`digressive_intercept`).
    """

    source: inputs.Source
    data: pd.DataFrame
    fits: dict
    bends: dict
    conversions: tuple
    warnings: tuple
    damper_csv: _bench.Name
    bench_files: _bench.Name
    bench_status: str
    units_note: str
    rows_note: str
    c_fit: float
    c_se: float
    c_fit_ci: tuple
    c_intercept: float
    c_intercept_ci: tuple
    c_r2: float
    c_n: int
    c_p_curvature: float
    c_comp_fit: float | None
    c_comp_se: float | None
    c_comp_fit_ci: tuple | None
    c_comp_intercept: float | None
    c_comp_intercept_ci: tuple | None
    c_comp_r2: float | None
    c_comp_n: int | None
    c_comp_p_curvature: float | None
    c_max_speed: float
    c_ratio: float | None
    c_comp_ratio: float | None
    c_paper_where: str
    c_comp_text: str
    c_larger: str
    c_intercept_reading: str
    c_comp_intercept_reading: str | None
    c_bend: str
    c_bend_reading: str
    c_comp_bend: str | None
    c_comp_bend_reading: str | None
    c_comp_bend_text: str
    c_familywise: float
    c_digressive_intercept: float

    @property
    def table(self):  # numpydoc ignore=RT01,EX01
        """The data as the page shows them: row, stroke, piston speed (m/s), force (N), to the file's precision."""
        rows = _bench.shown_rows(self.data)
        return pd.DataFrame(
            {
                "row of the file": rows.index.to_numpy(),
                "stroke": rows["stroke"].to_numpy(),
                "piston speed v (m/s)": _bench.as_given(self.data, "velocity_m_per_s", rows=rows),
                "force F (N)": _bench.as_given(self.data, "force_N", rows=rows),
            }
        )

    @property
    def strokes(self):  # numpydoc ignore=RT01,EX01
        """One row per stroke: c and F_0,d over their 95 % intervals, R², n, the curvature test's p and its reading."""
        rows = []
        for stroke, prefix in (("rebound", "c"), ("compression", "c_comp")):
            if stroke not in self.fits:
                continue
            got = {name: getattr(self, f"{prefix}_{name}") for name in (*_STROKE_FIELDS, "bend_reading")}
            rows.append(
                {
                    "stroke": stroke,
                    "c (N s/m)": _cell(f"{prefix}_fit", got["fit"], got["fit_ci"]),
                    "F_0,d (N)": _cell(f"{prefix}_intercept", got["intercept"], got["intercept_ci"]),
                    "R²": quantities.number(f"{prefix}_r2", got["r2"]),
                    "n": quantities.number(f"{prefix}_n", got["n"]),
                    "p": quantities.number(f"{prefix}_p_curvature", got["p_curvature"]),
                    "shape": _shape(got["bend_reading"]),
                }
            )
        return pd.DataFrame(rows)


def intercept_phrase(line, stroke):
    """Where a stroke's intercept lies against zero and against the sign friction would give it.

    Seal friction opposes the motion, so it would shift the rebound line up and the compression
    line down. The phrase says only where the interval lies: an intercept with the sign of
    friction is not proof of friction (:func:`digressive_intercept`).

    Parameters
    ----------
    line : suspension.fit.LineFit
        The stroke's line, whose ``intercept_ci`` is read.
    stroke : str
        ``"rebound"`` or ``"compression"``.

    Returns
    -------
    str
        ``"includes zero"``, ``"excludes zero, with the sign that friction would give"`` or
        ``"excludes zero, with the sign opposite to friction"``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> intercept_phrase(SimpleNamespace(intercept_ci=(11.6, 19.7)), "rebound")
    'excludes zero, with the sign that friction would give'
    >>> intercept_phrase(SimpleNamespace(intercept_ci=(11.6, 19.7)), "compression")
    'excludes zero, with the sign opposite to friction'
    >>> intercept_phrase(SimpleNamespace(intercept_ci=(-3.0, 4.0)), "rebound")
    'includes zero'
    """
    lo, hi = (FRICTION_SIGN[stroke] * v for v in line.intercept_ci)
    lo, hi = min(lo, hi), max(lo, hi)
    if lo <= 0 <= hi:
        return "includes zero"
    return (
        "excludes zero, with the sign that friction would give"
        if lo > 0
        else "excludes zero, with the sign opposite to friction"
    )


def digressive_intercept(speeds, c, exponent=DIGRESSIVE_EXPONENT):
    """The intercept of the least-squares line through a frictionless power-law damper.

    A damper whose force is ``F = c v^exponent`` has no force at zero speed and no friction.
    With ``exponent < 1`` (digressive) the line fitted to it at positive speeds still cuts the
    force axis above zero, with the sign that seal friction gives a rebound line.

    Parameters
    ----------
    speeds : array_like
        The piston speeds (m/s), positive, at least three distinct.
    c : float
        The coefficient of the power law, in N at 1 m/s.
    exponent : float, optional
        The power of the speed.

    Returns
    -------
    float
        The intercept of the line (N).

    Examples
    --------
    >>> round(digressive_intercept([0.1 * i for i in range(1, 13)], 700.0), 1)
    75.5
    >>> round(digressive_intercept([0.5, 1.0, 1.5], 700.0, exponent=1.0), 9)
    0.0
    """
    v = np.abs(np.asarray(speeds, dtype=float))
    return float(fit.line_fit(v, c * v**exponent).intercept)


def familywise(tests):
    """The chance that straight-line data give a significant bend on at least one of ``tests`` strokes.

    Parameters
    ----------
    tests : int
        The number of independent curvature tests, each at :data:`suspension.fit.ALPHA`.

    Returns
    -------
    float
        ``1 - (1 - ALPHA) ** tests``.

    Examples
    --------
    >>> round(familywise(1), 4), round(familywise(2), 4)
    (0.05, 0.0975)
    """
    return 1.0 - (1.0 - fit.ALPHA) ** tests


def compression_text(line):
    """The compression coefficient as the page says it, or that the file has no compression stroke.

    Parameters
    ----------
    line : suspension.fit.LineFit or None
        The compression line, or None for a rebound-only file.

    Returns
    -------
    str
        Such as ``"336.2 N s/m"``, or ``"not measured, as the file has no compression stroke"``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> compression_text(SimpleNamespace(slope=336.21)), compression_text(None)
    ('336.2\xa0N\xa0s/m', 'not measured, as the file has no compression stroke')
    """
    return NO_COMPRESSION if line is None else quantities.text("c_comp_fit", line.slope)


def comparison(c, c_comp):
    """Which stroke damps more, and how many times more, as a phrase.

    Road-vehicle dampers are usually built to damp rebound more than compression; a larger
    compression coefficient is the reverse of that asymmetry.

    Parameters
    ----------
    c : float
        The rebound coefficient (N s/m).
    c_comp : float or None
        The compression coefficient, or None when the file has no compression stroke.

    Returns
    -------
    str
        ``"the rebound damping is the larger, 2.08 times the compression damping"``, the same
        with the strokes exchanged, ``"the two strokes damp alike, to two decimals"`` when the
        ratio reads 1.00, or ``"only the rebound stroke is in the file"``.

    Examples
    --------
    >>> comparison(697.8, 336.2)
    'the rebound damping is the larger, 2.08 times the compression damping'
    >>> comparison(1500.0, 1800.0)
    'the compression damping is the larger, 1.20 times the rebound damping'
    >>> comparison(700.0, 700.9), comparison(700.0, None)
    ('the two strokes damp alike, to two decimals', 'only the rebound stroke is in the file')
    """
    if c_comp is None:
        return ONLY_REBOUND
    if quantities.number("c_ratio", c / c_comp) == quantities.number("c_ratio", 1.0):
        return "the two strokes damp alike, to two decimals"
    if c > c_comp:
        times = quantities.number("c_ratio", c / c_comp)
        return f"the rebound damping is the larger, {times} times the compression damping"
    times = quantities.number("c_comp_ratio", c_comp / c)
    return f"the compression damping is the larger, {times} times the rebound damping"


def _shape(reading):
    """The curvature test's reading in one word, for the table: linear, progressive or digressive."""
    return "linear" if reading == "a straight line is enough" else reading.split(":")[0]


def _cell(key, value, ci):
    """A table cell: the value over its interval, both written as the quantity ``key`` is."""
    return quantities.number(key, value), f"{quantities.number(key, ci[0])} to {quantities.number(key, ci[1])}"


_STROKE_FIELDS = ("fit", "se", "fit_ci", "intercept", "intercept_ci", "r2", "n", "p_curvature")


def _stroke(fits, bends, stroke):
    """The fields of one stroke's line and tests, None when the file has no such stroke."""
    line, bend = fits.get(stroke), bends.get(stroke)
    if line is None:
        return dict.fromkeys(_STROKE_FIELDS)
    return {
        "fit": float(line.slope),
        "se": float(line.slope_se),
        "fit_ci": tuple(float(v) for v in line.slope_ci),
        "intercept": float(line.intercept),
        "intercept_ci": tuple(float(v) for v in line.intercept_ci),
        "r2": float(line.r_squared),
        "n": int(line.n),
        "p_curvature": float(bend.p_value),
    }


def results(inp):  # numpydoc ignore=EX01
    """Fit the absorber test in force, stroke by stroke (the spring file is not read).

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force.

    Returns
    -------
    DamperTest
        The chapter's results.

    Examples
    --------
    >>> from suspension import inputs
    >>> r = results(inputs.current({}))
    >>> r.c_comp_text, r.c_bend, r.c_comp_bend
    ('336.2\xa0N\xa0s/m', 'no significant bend', 'a significant bend')
    """
    source = inputs.describe(inp.damper_csv)
    damper = data.load_damper_test(inp.damper_csv)
    fits = fit.damping_coefficients(damper)
    bends = {}
    phrases = {}
    for stroke, line in fits.items():
        rows = damper[damper["stroke"] == stroke]
        bends[stroke] = fit.curvature(rows["velocity_m_per_s"], rows["force_N"])
        phrases[stroke] = (*bend_phrases(bends[stroke], *BENDS[stroke]), intercept_phrase(line, stroke))
    rebound, compression = fits["rebound"], fits.get("compression")
    reb, comp = _stroke(fits, bends, "rebound"), _stroke(fits, bends, "compression")
    comp_phrases = phrases.get("compression", (None, None, None))
    conversions = tuple(damper.attrs.get("conversions", ()))
    c, c_comp = reb["fit"], comp["fit"]
    return DamperTest(
        source=source,
        data=damper,
        fits=fits,
        bends=bends,
        conversions=conversions,
        warnings=tuple(
            data.plausibility(damper=damper, c=c, friction={stroke: line.intercept for stroke, line in fits.items()})
        ),
        damper_csv=_bench.Name(source.name),
        bench_files=_bench.Name(source.name),
        bench_status=_bench.status(source, source),
        units_note=_bench.units_note(conversions),
        rows_note=_bench.rows_note(len(damper)),
        **{f"c_{name}": value for name, value in reb.items()},
        **{f"c_comp_{name}": value for name, value in comp.items()},
        c_max_speed=float(damper["velocity_m_per_s"].abs().max()),
        c_ratio=None if compression is None else c / c_comp,
        c_comp_ratio=None if compression is None else c_comp / c,
        c_paper_where=where(rebound, paper.C),
        c_comp_text=compression_text(compression),
        c_larger=comparison(c, c_comp),
        c_intercept_reading=phrases["rebound"][2],
        c_comp_intercept_reading=comp_phrases[2],
        c_bend=phrases["rebound"][0],
        c_bend_reading=phrases["rebound"][1],
        c_comp_bend=comp_phrases[0],
        c_comp_bend_reading=comp_phrases[1],
        c_comp_bend_text=comp_phrases[0] or "no test: the file has no compression stroke",
        c_familywise=familywise(len(fits)),
        c_digressive_intercept=digressive_intercept(damper.loc[damper["stroke"] == "rebound", "velocity_m_per_s"], c),
    )
