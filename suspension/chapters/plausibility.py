"""Static sag and decay measures: can the spring carry each mass, and how fast does each response decay.

Every mass of the chapter is weighed against the spring test (:func:`suspension.measures.feasibility`)
and against two frequency bands, and its free response is measured (:mod:`suspension.measures`).

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> r.verdict["fig4_30"], r.verdict["shock"], r.verdict["fig5"]
('tested', 'extrapolated', 'impossible')
>>> r.shock_sickness, r.shock_car, r.fig5_sickness, r.fig5_car
('above', 'within', 'within', 'below')
"""

import dataclasses
import math

import numpy as np
import pandas as pd

from .. import measures, model, paper, quantities, uncertainty
from . import bench as _bench

__all__ = [
    "across",
    "CAR_BAND",
    "SICKNESS_BAND",
    "VERDICTS",
    "Plausibility",
    "band_where",
    "masses",
    "results",
    "verdict",
]

#: The band of natural frequencies that ISO 2631-1 associates with motion sickness (Hz).
SICKNESS_BAND = (0.1, 0.5)
#: The natural frequencies typical of the ride of passenger cars, Gillespie (1992) (Hz).
CAR_BAND = (1.0, 1.5)
#: The word of the page for each verdict of :func:`suspension.measures.feasibility`, in its order:
#: within the tested deflection, an extrapolation beyond it, a sag longer than the whole shock.
VERDICTS = dict(zip(measures.FEASIBILITY, ("tested", "extrapolated", "impossible"), strict=True))
#: A damping ratio this close to 1 is critical: the mass c²/4k gives 1 up to rounding.
_CRITICAL = 1e-9


def band_where(f, band):
    """Where a frequency lies against a band: below it, within it (ends included) or above it.

    Parameters
    ----------
    f : float
        The frequency (Hz).
    band : tuple of float
        The band's lower and upper ends (Hz), such as :data:`SICKNESS_BAND`.

    Returns
    -------
    str
        ``"below"``, ``"within"`` or ``"above"``.

    Examples
    --------
    >>> [band_where(f, SICKNESS_BAND) for f in (0.05, 0.1, 0.35, 0.5, 1.3)]
    ['below', 'within', 'within', 'within', 'above']
    """
    lo, hi = band
    return "below" if f < lo else "above" if f > hi else "within"


def across(interval, tested, shock_length):
    """Whether a sag's grade (:func:`verdict`) holds across the sag's 95 % interval.

    Parameters
    ----------
    interval : suspension.uncertainty.Interval
        The sag's interval (m).
    tested, shock_length : float
        The edges of the grades (m): the largest tested deflection and a shock's length.

    Returns
    -------
    str
        ``"holds"`` when one grade covers the interval, else ``"straddles 97.97 mm"`` (the edge,
        written as its quantity is).

    Examples
    --------
    >>> from suspension.uncertainty import Interval
    >>> across(Interval(0.139, 0.1389, 0.1394, 1e-4, 11.0, "delta"), 0.098, 0.35)
    'holds'
    >>> across(Interval(0.097, 0.096, 0.099, 7e-4, 11.0, "delta"), 0.09797, 0.35)
    'straddles 97.97\xa0mm'
    """

    def grade(sag):
        return "tested" if sag <= tested else "extrapolated" if sag <= shock_length else "impossible"

    edges = (tested, shock_length)

    def write(edge):
        return quantities.text("tested_deflection" if edge == tested else "shock_length", edge)

    phrase = uncertainty.scale_verdict(interval, grade, edges, write=write)
    return "holds" if phrase.endswith("across the interval") else phrase


def verdict(m, k, tested, shock_length):
    """The page's word for whether one spring can carry ``m`` (:data:`VERDICTS`).

    Parameters
    ----------
    m, k : float
        Mass (kg) and spring rate (N/m).
    tested : float
        The largest deflection of the spring test (m).
    shock_length : float
        The length of a shock (m), the bound on the compression of a spring without preload.

    Returns
    -------
    str
        ``"tested"``, ``"extrapolated"`` or ``"impossible"``, as
        :func:`suspension.measures.feasibility` judges the static sag ``m g / k``.

    Examples
    --------
    >>> [verdict(m, 3065.0, 0.098, 0.35) for m in (30.0, 43.5, 640.0)]
    ['tested', 'extrapolated', 'impossible']
    """
    return VERDICTS[measures.feasibility(m, k, tested, shock_length)]


def masses(inp, k, c):
    """The chapter's masses with the fitted k and c, lightest first: key, row label, mass (kg).

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force: the masses of Figure 4, the damping ratio of Figure 5 and the
        scenario's mass per shock.
    k, c : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m).

    Returns
    -------
    list of tuple
        ``(key, label, mass)``; the keys are ``fig4_<mass>`` (a point written ``p``),
        ``shock`` and ``fig5``.

    Examples
    --------
    >>> from suspension import inputs
    >>> [key for key, _, _ in masses(inputs.current({}), 3065.0, 700.0)]
    ['fig4_30', 'fig4_40', 'shock', 'fig4_50', 'fig5']
    """
    rows = {
        f"fig4_{m:g}".replace(".", "p"): (f"{quantities.text('m_fig4', m)} ({_bench.mass_origin(m)})", float(m))
        for m in inp.masses
    }
    m_fig5 = _bench.fig5_mass(float(inp.zeta), k, c, files=(inp.spring_csv, inp.damper_csv))
    rows["shock"] = (quantities.text("mass_per_shock", inp.mass_per_shock) + " (per shock)", inp.mass_per_shock)
    rows["fig5"] = (quantities.text("m_fig5", m_fig5) + " (Figure 5)", m_fig5)
    return sorted(((key, label, m) for key, (label, m) in rows.items()), key=lambda row: row[2])


@dataclasses.dataclass(frozen=True)
class Plausibility:  # numpydoc ignore=EX01
    """What the chapter on static sag and decay shows.

    The dicts are keyed by mass: ``fig4_30`` (a mass of Figure 4), ``shock`` (the scenario's
    mass per shock), ``fig5`` (the damping ratio of Figure 5), all with the fitted k and c, and
    ``640_paper`` (the paper's 640 kg, k, c and 300 N test).

    Attributes
    ----------
    bench_files : suspension.chapters.bench.Name
        The two bench files, for the page's banner.
    bench_status : str
        What they are (:func:`suspension.chapters.bench.status`).
    k_fit, c_fit : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m).
    tested_load, tested_deflection : float
        The largest load (N) and deflection (m) of the spring test.
    tested_mass : float
        The mass whose weight is the largest load (kg).
    shock_length : float
        The length of a shock (m), an assumption of the book (``inp.shock_length``).
    mass_per_shock, m_fig5 : float
        The scenario's mass per shock and the mass of Figure 5 (kg).
    zeta_fig5 : float
        The damping ratio of Figure 5.
    paper_tested_deflection : float
        The deflection of the paper's 300 N test at its printed k (m).
    rows : tuple
        ``(key, label, mass)`` of each mass, lightest first and the paper's 640 kg last; the
        label as the tables show it, such as ``"30 kg (Figure 4)"``.
    sag, fn : dict of float
        Static sag m g / k (m) and natural frequency sqrt(k/m)/2 pi (Hz).
    zeta_fit : dict of float
        The damping ratio of each mass with the fitted k and c, but that of Figure 5
        (``zeta_fig5``, the input it is computed from).
    zeta_640_paper : float
        The damping ratio of the paper's 640 kg with its k and c.
    sag_ci : dict of tuple of float
        The 95 % interval of each fitted mass's sag, from the fit's uncertainty
        (:mod:`suspension.uncertainty`; the Figure 5 mass's own uncertainty included).
    verdict_across : dict of str
        Whether each fitted mass's grade holds across its sag's interval: ``"holds"``, or the
        edge it straddles (:func:`across`).
    verdict : dict of str
        Whether the spring can carry the mass (:func:`verdict`).
    period, decrement, overshoot : dict of float
        Damped period (s), logarithmic decrement and first overshoot from rest (fraction of
        x0), for the masses that oscillate (damping ratio below 1) only.
    settling : dict of float
        The 2 % settling time (s) of :func:`suspension.measures.settling_time`, from the
        initial conditions in force.
    settling_estimate_fig5 : float
        The envelope estimate 4/(zeta omega_n) of the settling time at the mass of Figure 5 (s).
    shock_sickness, shock_car, fig5_sickness, fig5_car : str
        Where the natural frequency of the mass per shock and of the mass of Figure 5 lies
        against :data:`SICKNESS_BAND` and :data:`CAR_BAND` (:func:`band_where`).
    grid, grid_sag, grid_fn : numpy.ndarray
        Masses (kg), their sag (m) and natural frequency (Hz), for the figure's curves.
    marks : tuple
        The figure's points: label, mass (kg), sag (m), natural frequency (Hz), colour key.
    """

    bench_files: _bench.Name
    bench_status: str
    k_fit: float
    c_fit: float
    tested_load: float
    tested_deflection: float
    tested_mass: float
    shock_length: float
    mass_per_shock: float
    m_fig5: float
    zeta_fig5: float
    paper_tested_deflection: float
    rows: tuple
    sag: dict
    fn: dict
    zeta_fit: dict
    zeta_640_paper: float
    verdict: dict
    sag_ci: dict
    verdict_across: dict
    period: dict
    decrement: dict
    overshoot: dict
    settling: dict
    settling_estimate_fig5: float
    shock_sickness: str
    shock_car: str
    fig5_sickness: str
    fig5_car: str
    grid: np.ndarray
    grid_sag: np.ndarray
    grid_fn: np.ndarray
    marks: tuple

    def _column(self, family):
        # a column has one precision, its family's: sag_fig5 alone is written to the mm in the text
        values = getattr(self, family)
        return [quantities.number(family, values[key]) if key in values else "–" for key, _, _ in self.rows]

    def _zeta_column(self):
        zetas = {**self.zeta_fit, "fig5": self.zeta_fig5, "640_paper": self.zeta_640_paper}
        return [quantities.number("zeta_table", zetas[key]) for key, _, _ in self.rows]

    @property
    def sag_table(self):  # numpydoc ignore=RT01,EX01
        """The static load of each mass: its sag (mm) and the verdict on it."""
        return pd.DataFrame(
            {
                "mass": [label for _, label, _ in self.rows],
                "sag m g/k (mm)": self._column("sag"),
                "95 % interval (mm)": [
                    quantities.interval("sag", *self.sag_ci[key]).removesuffix(quantities.NBSP + "mm")
                    if key in self.sag_ci
                    else "–"
                    for key, _, _ in self.rows
                ],
                "verdict": [self.verdict[key] for key, _, _ in self.rows],
                "across the interval": [self.verdict_across.get(key, "–") for key, _, _ in self.rows],
            }
        )

    @property
    def decay_table(self):  # numpydoc ignore=RT01,EX01
        """The decay of each mass's free response: zeta, T_d (s), delta, overshoot (%), settling (s)."""
        return pd.DataFrame(
            {
                "mass": [label for _, label, _ in self.rows],
                "ζ": self._zeta_column(),
                "T_d (s)": self._column("period"),
                "δ": self._column("decrement"),
                "overshoot (%)": self._column("overshoot"),
                "2 % settling (s)": self._column("settling"),
            }
        )


def _mark_colour(key, m):
    return {"shock": "per shock", "fig5": "Figure 5"}.get(key, m)


def results(inp):  # numpydoc ignore=EX01
    """Weigh each mass against the spring test and measure its decay, with the fitted k and c.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force.

    Returns
    -------
    Plausibility
        The chapter's results.
    """
    b = _bench.bench(inp)
    k, c, tested = b.k, b.c, b.tested_deflection
    x0, v0, length = inp.x0, inp.v0, inp.shock_length
    paper_tested = paper.SPRING_TEST_MAX_LOAD / paper.K
    cases = [(key, label, m, k, c, tested) for key, label, m in masses(inp, k, c)]
    cases.append(
        (
            "640_paper",
            quantities.text("paper_m_fig5", paper.FIG5_MASS) + " (paper's k and c)",
            paper.FIG5_MASS,
            paper.K,
            paper.C,
            paper_tested,
        )
    )
    mass = {key: float(m) for key, _, m, *_ in cases}
    k_u, c_u = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    sag_interval = {
        key: (
            uncertainty.sag_for_damping_ratio(float(inp.zeta), k=k_u, c=c_u)
            if key == "fig5"
            else uncertainty.static_sag(m, k=k_u)
        )
        for key, _, m, *_ in cases
        if key != "640_paper"  # the paper's printed k: no fit, no interval
    }
    sag, fn, zeta, verdicts, period, decrement, overshoot, settling = {}, {}, {}, {}, {}, {}, {}, {}
    for key, _, m, k_, c_, tested_ in cases:
        sag[key] = float(measures.static_sag(m, k_))
        fn[key] = float(model.natural_frequency(m, k_)) / (2 * math.pi)
        zeta[key] = float(model.damping_ratio(m, c_, k_))
        verdicts[key] = verdict(m, k_, tested_, length)
        if zeta[key] < 1 - _CRITICAL:
            period[key] = float(measures.damped_period(m, c_, k_))
            decrement[key] = float(measures.log_decrement(m, c_, k_))
            overshoot[key] = float(measures.overshoot(m, c_, k_))
        settling[key] = float(measures.settling_time(m, c_, k_, x0, v0))
    m_fig5 = mass["fig5"]
    grid = np.geomspace(min(10.0, 0.8 * min(mass.values())), max(1000.0, 1.25 * max(mass.values())), 200)
    labels = {key: label for key, label, *_ in cases}
    marked = [key for key in mass if key.startswith("fig4_")] + ["shock", "fig5"]
    marks = tuple((labels[key], mass[key], sag[key], fn[key], _mark_colour(key, mass[key])) for key in marked)
    return Plausibility(
        bench_files=b.files,
        bench_status=b.status,
        k_fit=k,
        c_fit=c,
        tested_load=float(b.spring_test["force_N"].max()),
        tested_deflection=tested,
        tested_mass=float(b.spring_test["force_N"].max()) / measures.G,
        shock_length=float(length),
        mass_per_shock=float(inp.mass_per_shock),
        m_fig5=m_fig5,
        zeta_fig5=float(inp.zeta),
        paper_tested_deflection=paper_tested,
        rows=tuple((key, label, mass[key]) for key, label, *_ in cases),
        sag=sag,
        fn=fn,
        zeta_fit={key: value for key, value in zeta.items() if key not in ("fig5", "640_paper")},
        zeta_640_paper=zeta["640_paper"],
        verdict=verdicts,
        sag_ci={key: (i.low, i.high) for key, i in sag_interval.items()},
        verdict_across={key: across(i, tested, length) for key, i in sag_interval.items()},
        period=period,
        decrement=decrement,
        overshoot=overshoot,
        settling=settling,
        settling_estimate_fig5=4 / (zeta["fig5"] * float(model.natural_frequency(m_fig5, k))),
        shock_sickness=band_where(fn["shock"], SICKNESS_BAND),
        shock_car=band_where(fn["shock"], CAR_BAND),
        fig5_sickness=band_where(fn["fig5"], SICKNESS_BAND),
        fig5_car=band_where(fn["fig5"], CAR_BAND),
        grid=grid,
        grid_sag=np.asarray(measures.static_sag(grid, k)),
        grid_fn=np.asarray(model.natural_frequency(grid, k)) / (2 * np.pi),
        marks=marks,
    )
