"""The free response (Figures 4 and 5): the damping ratio, the regime and the decay of each mass.

Every quantity is computed twice where the paper's numbers allow it: with the spring rate and the
rebound damping coefficient fitted to the bench files in force, and with the paper's printed
``k = 3065 N/m`` and ``c = 700 N s/m``, from which all of the paper's numbers are derived.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> round(r.m_critical, 1), round(r.m_critical_paper, 3), round(r.m_fig5_paper, 2)
(39.7, 39.967, 639.48)
>>> r.regime_fit, r.circles_fig4
({30: 'overdamped', 40: 'underdamped', 50: 'underdamped'}, 'on the lines, at most 0.16\xa0mm off')
"""

import dataclasses

import numpy as np
import pandas as pd

from .. import measures, model, paper, quantities, uncertainty
from . import bench as _bench

__all__ = [
    "BAND",
    "ON_THE_LINE",
    "PAPER_MASSES",
    "T_FIG4",
    "T_FIG5",
    "FreeResponse",
    "across",
    "circles",
    "masses_phrase",
    "regime",
    "results",
    "roots_text",
]

#: The times of Figure 4 and of Figure 5 (s), at which the curves are drawn and compared.
T_FIG4 = np.linspace(0.0, 2.0, 801)
T_FIG5 = np.linspace(0.0, 12.0, 1201)
#: The paper's open circles lie "on the lines" when no point is further off than this share of
#: the largest displacement drawn (|x0| when the motion starts at rest).
ON_THE_LINE = 0.01
#: The band of the decay count: the envelope falls below this share of |x0|.
BAND = 0.02
#: The masses whose regime with the fitted k and c the page names: the paper's Figure 4 (30 and
#: 50 kg) and its critical mass (40 kg).
PAPER_MASSES = tuple(sorted((*paper.FIG4_MASSES, paper.CRITICAL_MASS)))


@dataclasses.dataclass(frozen=True)
class FreeResponse:  # numpydoc ignore=EX01
    """What the free-response chapter shows.

    Attributes
    ----------
    spring_csv, damper_csv, bench_files : suspension.chapters.bench.Name
        The files read, shown literally.
    bench_status : str
        What the files are (:func:`suspension.chapters.bench.status`).
    masses : tuple of float
        The masses of Figure 4 (kg), an input (:func:`suspension.inputs.current`).
    masses_named : str
        The same, as a phrase (:func:`masses_phrase`).
    x0, v0 : float
        The initial displacement (m) and velocity (m/s), inputs.
    zeta_fig5 : float
        The damping ratio of Figure 5, an input.
    k_fit, c_fit : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m).
    tested_deflection, paper_tested_deflection : float
        The largest deflection of the spring test, and that of the paper's 300 N at its k (m).
    m_critical, m_critical_paper : float
        The critical mass c²/4k (kg), fitted and with the paper's k and c.
    m_fig5, m_fig5_paper : float
        The mass c²/(4kζ²) (kg): of the damping ratio of Figure 5 with the fitted k and c, and of
        the paper's ζ = 0.25 with its k and c (the paper's own computation, whatever the input).
    paper_m_fig5 : float
        The mass the paper takes for Figure 5, 640 kg.
    m_critical_ci, m_fig5_ci, sag_fig5_ci, fn_fig5_ci, fd_fig5_ci : tuple of float
        The 95 % intervals of the fitted critical mass and of the Figure 5 mass, its sag and its
        natural and damped frequencies, from the fits' uncertainty (:mod:`suspension.uncertainty`,
        the delta method).
    m_critical_vs_40, zeta_40_vs_1 : str
        Whether the fitted critical mass lies below or above the paper's 40 kg across its
        interval, and the damping ratio at 40 kg below or above 1 (or straddles them)
        (:func:`across`).
    regime_40_settled : str
        ``"settled by the fits"`` when the damping ratio at 40 kg lies on one side of 1 across
        its interval, else ``"not settled by the fits"``.
    regime_fit : dict of int to str
        The regime of the paper's 30, 40 and 50 kg with the fitted k and c (:func:`regime`).
    zeta_30_paper, zeta_40_paper, zeta_50_paper, zeta_640_paper : float
        The damping ratios of the paper's masses with its k and c.
    decay_fig5, wd_fig5, fd_fig5, period_fig5 : float
        The Figure 5 mass's decay rate c/2m (1/s), damped frequency (rad/s and Hz) and damped
        period (s), fitted k and c.
    periods_2pct_fig5 : float
        The damped periods after which its envelope is below :data:`BAND` of |x0|.
    sag_fig5, fn_fig5 : float
        Its static sag on the fitted spring (m) and its natural frequency (Hz).
    decay_640_paper, wd_640_paper : float
        The decay rate (1/s) and damped frequency (rad/s) of 640 kg with the paper's k and c.
    fn_640_paper, fd_640_paper : float
        The undamped natural and the damped frequency of 640 kg with the paper's k and c (Hz).
    sag_640_paper : float
        The static sag of 640 kg on the paper's spring (m).
    gap_fig4, gap_fig5 : float
        The largest distance (m) between a fitted curve and its printed one, over the figure's times.
    circles_fig4, circles_fig5 : str
        Where the printed curves lie against the fitted ones (:func:`circles`).
    t_fig4, t_fig5 : numpy.ndarray
        The figures' times (s).
    """

    spring_csv: _bench.Name
    damper_csv: _bench.Name
    bench_files: _bench.Name
    bench_status: str
    masses: tuple
    masses_named: str
    x0: float
    v0: float
    zeta_fig5: float
    k_fit: float
    c_fit: float
    tested_deflection: float
    paper_tested_deflection: float
    m_critical: float
    m_critical_paper: float
    m_fig5: float
    m_fig5_paper: float
    paper_m_fig5: float
    regime_fit: dict
    m_critical_ci: tuple
    m_fig5_ci: tuple
    sag_fig5_ci: tuple
    fn_fig5_ci: tuple
    fd_fig5_ci: tuple
    m_critical_vs_40: str
    zeta_40_vs_1: str
    regime_40_settled: str
    zeta_30_paper: float
    zeta_40_paper: float
    zeta_50_paper: float
    zeta_640_paper: float
    decay_fig5: float
    wd_fig5: float
    fd_fig5: float
    period_fig5: float
    periods_2pct_fig5: float
    sag_fig5: float
    fn_fig5: float
    decay_640_paper: float
    wd_640_paper: float
    fn_640_paper: float
    fd_640_paper: float
    sag_640_paper: float
    gap_fig4: float
    gap_fig5: float
    circles_fig4: str
    circles_fig5: str
    t_fig4: np.ndarray = dataclasses.field(repr=False)
    t_fig5: np.ndarray = dataclasses.field(repr=False)

    def _pairs(self):
        return (("fitted", self.k_fit, self.c_fit, "_fit"), ("paper's", paper.K, paper.C, "_paper"))

    def _masses(self):
        """Each mass of the table, with the key that renders it and why it is there."""
        zeta, zeta_paper = (quantities.text("zeta_fig5", z) for z in (self.zeta_fig5, paper.FIG5_ZETA))
        named = [(m, "m_fig4", _bench.mass_origin(m)) for m in self.masses]
        named += [
            (self.m_critical, "m_critical", "m_c, fitted"),
            (self.m_critical_paper, "m_critical_paper", "m_c, paper's"),
            (self.m_fig5, "m_fig5", f"ζ = {zeta}, fitted"),
            (self.m_fig5_paper, "m_fig5_paper", f"ζ = {zeta_paper}, paper's"),
            (self.paper_m_fig5, "paper_m_fig5", "Figure 5, paper's"),
        ]
        rows = {}
        for m, key, name in named:
            key0, names = rows.get(m, (key, []))
            rows[m] = (key0, names if name in names else [*names, name])
        return [(m, key, "; ".join(names)) for m, (key, names) in sorted(rows.items())]

    @property
    def table(self):  # numpydoc ignore=RT01,EX01
        """The cases: each mass, and with each pair of k and c its damping ratio over its regime, and its roots."""
        rows = []
        for m, key, name in self._masses():
            row = {"m (kg)": quantities.number(key, m), "case": name}
            for which, k, c, suffix in self._pairs():
                l1, l2 = model.characteristic_roots(m, c, k)
                state = regime(m, c, k)
                zeta = quantities.number("zeta" + suffix, float(model.damping_ratio(m, c, k)))  # one precision
                row[f"ζ, {which}"] = (zeta, state)
                row[f"λ, {which} (1/s)"] = roots_text(complex(l1), complex(l2), "root" + suffix, state, c / (2 * m))
            rows.append(row)
        return pd.DataFrame(rows)

    @property
    def table_fig5(self):  # numpydoc ignore=RT01,EX01
        """The two masses of Figure 5, a column each: decay rate, damped and natural frequencies, static sag.

        A row is one quantity, with its unit, and a column one pair of k and c: the fitted values
        are written to the digits of the fits and the paper's as its own roots are, and no column
        holds one quantity to two precisions (as a row per pair did: 0.549 above 0.5469).
        """
        rows = {
            "m (kg)": ("m_fig5", "paper_m_fig5"),
            "a = c/(2m) (1/s)": ("decay_fig5", "decay_640_paper"),
            "ω_d (rad/s)": ("wd_fig5", "wd_640_paper"),
            "f_d = ω_d/2π (Hz)": ("fd_fig5", "fd_640_paper"),
            "f_n = √(k/m)/2π (Hz)": ("fn_fig5", "fn_640_paper"),
            "sag mg/k (mm)": ("sag_fig5", "sag_640_paper"),
        }
        fitted, printed = zip(*rows.values(), strict=True)
        return pd.DataFrame(
            {
                "quantity": list(rows),
                "fitted k and c": [quantities.number(key, getattr(self, key)) for key in fitted],
                "paper's k and c": [quantities.number(key, getattr(self, key)) for key in printed],
            }
        )

    @property
    def fig4(self):  # numpydoc ignore=RT01,EX01
        """The arguments of :func:`suspension.plots.response_figure` for Figure 4."""
        start = dict(x0=self.x0, v0=self.v0)
        curves = []
        for m in self.masses:
            zeta = quantities.number("zeta_fit", float(model.damping_ratio(m, self.c_fit, self.k_fit)))
            label = f"{quantities.text('m_fig4', m)}, ζ = {zeta}"
            curves.append(dict(m=m, c=self.c_fit, k=self.k_fit, mass=m, label=label, **start))
            curves.append(dict(m=m, c=paper.C, k=paper.K, mass=m, printed=True, **start))
        critical = dict(m=self.m_critical, c=self.c_fit, k=self.k_fit, **start)
        label = f"{quantities.text('m_critical', self.m_critical)}, critical"
        curves.append(dict(critical, mass="critical", label=label))
        return dict(t=self.t_fig4, curves=curves, reference=critical)

    @property
    def fig5(self):  # numpydoc ignore=RT01,EX01
        """The arguments of :func:`suspension.plots.envelope_figure` for Figure 5."""
        zeta = quantities.text("zeta_fig5", self.zeta_fig5)
        zeta_640 = quantities.text("zeta_640_paper", self.zeta_640_paper)
        printed = dict(m=self.paper_m_fig5, c=paper.C, k=paper.K, x0=self.x0, v0=self.v0, mass="Figure 5")
        printed.update(
            printed=True,
            label=f"{quantities.text('paper_m_fig5', self.paper_m_fig5)}, the paper's k and c (ζ = {zeta_640})",
        )
        return dict(
            t=self.t_fig5,
            m=self.m_fig5,
            c=self.c_fit,
            k=self.k_fit,
            x0=self.x0,
            v0=self.v0,
            label=f"{quantities.text('m_fig5', self.m_fig5)}, fitted k and c (ζ = {zeta})",
            extra=[printed],
        )


def regime(m, c, k):
    """The damping regime of one mass, with c²/4k itself read as critical, whatever the rounding.

    Parameters
    ----------
    m, c, k : float
        Mass (kg), damping coefficient (N s/m) and spring rate (N/m).

    Returns
    -------
    str
        ``"overdamped"``, ``"critical"`` or ``"underdamped"``: critical when ``m`` is c²/4k to
        1e-12 of it (the critical mass computed in double precision may land on either side),
        otherwise the sign of c² - 4mk (:func:`suspension.model.regime`).

    Examples
    --------
    >>> regime(30.0, 700.0, 3065.0), regime(40.0, 700.0, 3065.0), regime(700.0**2 / (4 * 3065.0), 700.0, 3065.0)
    ('overdamped', 'underdamped', 'critical')
    """
    if np.isclose(m, model.critical_mass(c, k), rtol=1e-12, atol=0.0):
        return "critical"
    return model.regime(m, c, k)


def roots_text(l1, l2, key, state, decay):
    """The two characteristic roots as a two-line table cell, each part written as the quantity ``key`` is.

    Parameters
    ----------
    l1, l2 : complex
        The roots (1/s), in either order (:func:`suspension.model.characteristic_roots` gives the
        paper's: the slow or the upper one first).
    key : str
        The key of :mod:`suspension.quantities` that renders a root's parts.
    state : str
        The regime (:func:`regime`): at ``"critical"`` the double root ``-decay`` is shown,
        without the rounding's residue of an imaginary or a second real part.
    decay : float
        The decay rate c/2m (1/s).

    Returns
    -------
    tuple of str
        ``(main, detail)`` (:class:`suspension.report.Table` sets the detail below, smaller): the
        real part and ``"± bi"`` for a complex pair, the slow root and ``"and"`` the fast one for two
        real roots (as the paper writes them, -5.84 and -17.49), the root and ``"double"`` at critical
        damping.

    Examples
    --------
    >>> roots_text(-7 + 3.5071j, -7 - 3.5071j, "root_paper", "underdamped", 7.0)
    ('−7.000', '± 3.507i')
    >>> roots_text(-5.8405 + 0j, -17.4929 + 0j, "root_paper", "overdamped", 11.67)
    ('−5.840', 'and −17.493')
    >>> roots_text(-8.75 + 1e-8j, -8.75 - 1e-8j, "root_fit", "critical", 8.75)
    ('−8.750', 'double')
    """
    if state == "critical":
        return quantities.number(key, -decay), "double"
    if l1.imag != 0:
        return quantities.number(key, l1.real), f"± {quantities.number(key, abs(l1.imag))}i"
    slow, fast = sorted((l1.real, l2.real), reverse=True)
    return quantities.number(key, slow), f"and {quantities.number(key, fast)}"


def masses_phrase(masses):
    """Write masses as a phrase, each as an input is written: ``"30 and 50 kg"``.

    Parameters
    ----------
    masses : sequence of float
        The masses (kg), at least one.

    Returns
    -------
    str
        The phrase, its unit once, after the last mass.

    Examples
    --------
    >>> masses_phrase([30.0]), masses_phrase([30.0, 50.0]), masses_phrase([30.0, 42.5, 50.0])
    ('30\xa0kg', '30 and 50\xa0kg', '30, 42.5 and 50\xa0kg')
    """
    shown = [quantities.number("m_fig4", m) for m in masses]
    listed = shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + " and " + shown[-1]
    return quantities.with_unit(listed, quantities.get("m_fig4").unit)


def circles(gap, scale, key, lines):
    """Where the paper's open circles lie against the fitted lines, as a short phrase.

    Parameters
    ----------
    gap : float
        The largest distance between a fitted and a printed curve (m).
    scale : float
        The largest displacement drawn (m): the circles lie on the lines when ``gap`` is at most
        :data:`ON_THE_LINE` of it.
    key : str
        The key of :mod:`suspension.quantities` that renders ``gap``.
    lines : str
        ``"lines"`` or ``"line"``.

    Returns
    -------
    str
        ``"on the lines, at most 0.16 mm off"`` or ``"up to 35 mm off the lines"``, to follow
        "which lie".

    Examples
    --------
    >>> circles(0.000163, 0.1, "gap_fig4", "lines")
    'on the lines, at most 0.16\xa0mm off'
    >>> circles(0.0352, 0.1, "gap_fig5", "line")
    'up to 35\xa0mm off the line'
    """
    shown = quantities.text(key, gap)
    if gap <= ON_THE_LINE * abs(scale):
        return f"on the {lines}, at most {shown} off"
    return f"up to {shown} off the {lines}"


def _gap(t, fitted, printed, x0, v0):
    """The largest distance between pairs of curves (m), and the largest displacement of the fitted ones."""
    gap, scale = 0.0, 0.0
    for (m, c, k), (mp, cp, kp) in zip(fitted, printed, strict=True):
        x = model.free_response(t, m, c, k, x0, v0)
        gap = max(gap, float(np.max(np.abs(x - model.free_response(t, mp, cp, kp, x0, v0)))))
        scale = max(scale, float(np.max(np.abs(x))))
    return gap, scale


def across(interval, threshold, written):
    """Where a 95 % interval lies against a threshold, as the end of a sentence about the quantity.

    Parameters
    ----------
    interval : suspension.uncertainty.Interval
        The quantity's interval.
    threshold : float
        The threshold.
    written : str
        The threshold as the sentence writes it, such as ``"40 kg"``.

    Returns
    -------
    str
        ``"lies below 40 kg across its interval"``, ``"lies above ..."``, or ``"straddles 40 kg"``
        (:func:`suspension.uncertainty.side`).

    Examples
    --------
    >>> from suspension.uncertainty import Interval
    >>> across(Interval(39.7, 39.07, 40.34, 0.28, 10.1, "delta"), 40.0, "40 kg")
    'straddles 40 kg'
    >>> across(Interval(37.7, 37.1, 38.3, 0.27, 10.1, "delta"), 40.0, "40 kg")
    'lies below 40 kg across its interval'
    """
    where = uncertainty.side(interval, threshold)
    return f"straddles {written}" if where == "straddles" else f"lies {where} {written} across its interval"


def results(inp):  # numpydoc ignore=EX01
    """The free response with the fitted and with the paper's k and c (both bench files are read).

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force.

    Returns
    -------
    FreeResponse
        The chapter's results.

    Examples
    --------
    >>> from suspension import inputs
    >>> r = results(inputs.current({"SUSPENSION_MASSES": "45"}))
    >>> r.masses, r.regime_fit[40], r.table["m (kg)"].tolist()[:3]
    ((45.0,), 'underdamped', ['39.7', '39.967', '45'])
    """
    b = _bench.bench(inp)
    k, c, x0, v0, zeta = b.k, b.c, float(inp.x0), float(inp.v0), float(inp.zeta)
    masses = tuple(float(m) for m in inp.masses)
    m_fig5 = _bench.fig5_mass(zeta, k, c, files=(inp.spring_csv, inp.damper_csv))
    m640 = paper.FIG5_MASS
    wd = float(model.damped_frequency(m_fig5, c, k))
    decay = c / (2 * m_fig5)
    amplitude = float(model.decay_envelope(0.0, m_fig5, c, k, x0, v0))
    wd_640 = float(model.damped_frequency(m640, paper.C, paper.K))
    gap4, scale4 = _gap(T_FIG4, [(m, c, k) for m in masses], [(m, paper.C, paper.K) for m in masses], x0, v0)
    gap5, scale5 = _gap(T_FIG5, [(m_fig5, c, k)], [(m640, paper.C, paper.K)], x0, v0)

    def zeta_paper(m):
        return float(model.damping_ratio(m, paper.C, paper.K))

    k_u, c_u = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    m_c = uncertainty.critical_mass(k=k_u, c=c_u)
    zeta_40 = uncertainty.damping_ratio(paper.CRITICAL_MASS, k=k_u, c=c_u)
    intervals = {
        "m_fig5": uncertainty.mass_for_damping_ratio(zeta, k=k_u, c=c_u),
        "sag_fig5": uncertainty.sag_for_damping_ratio(zeta, k=k_u, c=c_u),
        "fn_fig5": uncertainty.natural_frequency_for_damping_ratio(zeta, k=k_u, c=c_u),
        "fd_fig5": uncertainty.damped_frequency_for_damping_ratio(zeta, k=k_u, c=c_u),
    }

    return FreeResponse(
        spring_csv=_bench.Name(b.spring_source.name),
        damper_csv=_bench.Name(b.damper_source.name),
        bench_files=b.files,
        bench_status=b.status,
        masses=masses,
        masses_named=masses_phrase(masses),
        x0=x0,
        v0=v0,
        zeta_fig5=zeta,
        k_fit=k,
        c_fit=c,
        tested_deflection=b.tested_deflection,
        paper_tested_deflection=paper.SPRING_TEST_MAX_LOAD / paper.K,
        m_critical=float(model.critical_mass(c, k)),
        m_critical_paper=float(model.critical_mass(paper.C, paper.K)),
        m_fig5=m_fig5,
        m_fig5_paper=float(model.mass_for_damping_ratio(paper.FIG5_ZETA, paper.C, paper.K)),
        paper_m_fig5=m640,
        regime_fit={int(m): regime(m, c, k) for m in PAPER_MASSES},
        m_critical_ci=(m_c.low, m_c.high),
        **{f"{key}_ci": (i.low, i.high) for key, i in intervals.items()},
        m_critical_vs_40=across(m_c, paper.CRITICAL_MASS, quantities.text("m_fig4", paper.CRITICAL_MASS)),
        zeta_40_vs_1=across(zeta_40, 1.0, "1"),
        regime_40_settled=(
            "not settled by the fits" if uncertainty.side(zeta_40, 1.0) == "straddles" else "settled by the fits"
        ),
        zeta_30_paper=zeta_paper(30.0),
        zeta_40_paper=zeta_paper(paper.CRITICAL_MASS),
        zeta_50_paper=zeta_paper(50.0),
        zeta_640_paper=zeta_paper(m640),
        decay_fig5=decay,
        wd_fig5=wd,
        fd_fig5=wd / (2 * np.pi),
        period_fig5=2 * np.pi / wd,
        periods_2pct_fig5=float(np.log(amplitude / (BAND * abs(x0))) / decay / (2 * np.pi / wd)),
        sag_fig5=float(measures.static_sag(m_fig5, k)),
        fn_fig5=float(model.natural_frequency(m_fig5, k)) / (2 * np.pi),
        decay_640_paper=paper.C / (2 * m640),
        wd_640_paper=wd_640,
        fn_640_paper=float(model.natural_frequency(m640, paper.K)) / (2 * np.pi),
        fd_640_paper=wd_640 / (2 * np.pi),
        sag_640_paper=float(measures.static_sag(m640, paper.K)),
        gap_fig4=gap4,
        gap_fig5=gap5,
        circles_fig4=circles(gap4, scale4, "gap_fig4", "lines"),
        circles_fig5=circles(gap5, scale5, "gap_fig5", "line"),
        t_fig4=T_FIG4,
        t_fig5=T_FIG5,
    )
