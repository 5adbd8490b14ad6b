"""The spring load test (Figure 2): the spring rate, its interval, and whether a line is enough.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> round(r.k_fit, 1), r.k_paper_where, r.k_bend
(3065.8, 'inside', 'no significant bend')
"""

import dataclasses

import numpy as np
import pandas as pd

from .. import data, fit, inputs, paper
from . import bench as _bench

__all__ = ["SpringTest", "bend_phrases", "results", "where"]


@dataclasses.dataclass(frozen=True)
class SpringTest:  # numpydoc ignore=EX01
    """What the spring-test chapter shows.

    Attributes
    ----------
    source : suspension.inputs.Source
        The file read.
    data : pandas.DataFrame
        The test as loaded (``force_N``, ``displacement_m``), indexed by the row of the file.
    line : suspension.fit.LineFit
        The least-squares line ``F = k x + F_0``.
    bend : suspension.fit.Curvature
        The t-test of a quadratic term fitted beside the line.
    conversions : tuple
        ``(original column, SI column, factor)`` for each column converted to SI units.
    warnings : tuple of str
        The plausibility warnings of :func:`suspension.data.plausibility`.
    spring_csv, bench_files : suspension.chapters.bench.Name
        The file's name, shown literally (the page's banner names its bench files).
    bench_status, units_note, rows_note : str
        What the file is (:func:`suspension.chapters.bench.status`), and the columns converted to
        SI units on reading (:func:`suspension.chapters.bench.units_note`), and which rows the
        page lists (:func:`suspension.chapters.bench.rows_note`).
    k_fit, k_se, k_intercept, k_r2, k_n, k_residual_max, k_p_curvature : float
        The slope, its standard error, the intercept, R², the number of points, the largest
        residual (N) and the p-value of the curvature test.
    k_fit_ci : tuple of float
        The slope's 95 % confidence interval.
    tested_load, tested_deflection : float
        The largest load (N) and deflection (m) of the test.
    k_paper_where : str
        Where the paper's 3065 N/m lies: ``"inside"`` or ``"outside"`` the interval.
    k_bend, k_bend_reading : str
        The curvature test's finding, and what it means for this spring (:func:`bend_phrases`).
    """

    source: inputs.Source
    data: pd.DataFrame
    line: fit.LineFit
    bend: fit.Curvature
    conversions: tuple
    warnings: tuple
    spring_csv: _bench.Name
    bench_files: _bench.Name
    bench_status: str
    units_note: str
    rows_note: str
    k_fit: float
    k_se: float
    k_fit_ci: tuple
    k_intercept: float
    k_r2: float
    k_n: int
    k_residual_max: float
    k_p_curvature: float
    tested_load: float
    tested_deflection: float
    k_paper_where: str
    k_bend: str
    k_bend_reading: str

    @property
    def table(self):  # numpydoc ignore=RT01,EX01
        """The data as the page shows them: row of the file, load (N), deflection (mm), to the file's precision."""
        rows = _bench.shown_rows(self.data)
        return pd.DataFrame(
            {
                "row of the file": rows.index.to_numpy(),
                "load F (N)": _bench.as_given(self.data, "force_N", rows=rows),
                "deflection x (mm)": _bench.as_given(self.data, "displacement_m", scale=1e3, rows=rows),
            }
        )


def where(line, printed):
    """Whether a printed value lies inside the confidence interval of a fitted slope.

    Parameters
    ----------
    line : suspension.fit.LineFit
        The fit, whose ``slope_ci`` is read.
    printed : float
        The paper's value.

    Returns
    -------
    str
        ``"inside"`` or ``"outside"``; an end of the interval counts as inside, with a slack of
        1e-9 of the numbers for the rounding of an interval of zero width.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> where(SimpleNamespace(slope_ci=(3059.3, 3072.3)), 3065.0)
    'inside'
    >>> where(SimpleNamespace(slope_ci=(19800.0, 20400.0)), 3065.0)
    'outside'
    """
    lo, hi = line.slope_ci
    slack = 1e-9 * max(abs(lo), abs(hi), abs(printed))
    return "inside" if lo - slack <= printed <= hi + slack else "outside"


def bend_phrases(test, bends_up, bends_down):
    """The curvature test's finding and its reading, as two short phrases.

    Parameters
    ----------
    test : suspension.fit.Curvature
        The test's result.
    bends_up, bends_down : str
        What a significant positive or negative quadratic term means for these data, such as
        ``"progressive: it stiffens under load"``.

    Returns
    -------
    finding : str
        ``"no significant bend"`` or ``"a significant bend"`` (at :data:`suspension.fit.ALPHA`).
    reading : str
        ``"a straight line is enough"``, or ``bends_up`` or ``bends_down`` by the sign of the
        quadratic term.

    Examples
    --------
    >>> from suspension.fit import curvature
    >>> bend_phrases(curvature([0, 1, 2, 3, 4], [0, 1.1, 4, 8.9, 16]), "progressive", "degressive")
    ('a significant bend', 'progressive')
    """
    if not test.significant:
        return "no significant bend", "a straight line is enough"
    return "a significant bend", bends_up if test.q > 0 else bends_down


def results(inp):  # numpydoc ignore=EX01
    """Fit the spring test in force (the absorber file is not read).

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force.

    Returns
    -------
    SpringTest
        The chapter's results.
    """
    source = inputs.describe(inp.spring_csv)
    spring = data.load_spring_test(inp.spring_csv)
    line = fit.spring_rate(spring)
    bend = fit.curvature(spring["displacement_m"], spring["force_N"])
    finding, reading = bend_phrases(
        bend, "progressive: the spring stiffens under load", "degressive: the spring softens under load"
    )
    return SpringTest(
        source=source,
        data=spring,
        line=line,
        bend=bend,
        conversions=tuple(spring.attrs.get("conversions", ())),
        warnings=tuple(data.plausibility(spring=spring, k=line.slope, preload=line.intercept)),
        spring_csv=_bench.Name(source.name),
        bench_files=_bench.Name(source.name),
        bench_status=_bench.status(source, source),
        units_note=_bench.units_note(spring.attrs.get("conversions", ())),
        rows_note=_bench.rows_note(len(spring)),
        k_fit=float(line.slope),
        k_se=float(line.slope_se),
        k_fit_ci=tuple(float(v) for v in line.slope_ci),
        k_intercept=float(line.intercept),
        k_r2=float(line.r_squared),
        k_n=int(line.n),
        k_residual_max=float(np.max(np.abs(line.residuals))),
        k_p_curvature=float(bend.p_value),
        tested_load=float(spring["force_N"].max()),
        tested_deflection=float(spring["displacement_m"].max()),
        k_paper_where=where(line, paper.K),
        k_bend=finding,
        k_bend_reading=reading,
    )
