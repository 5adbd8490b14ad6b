"""The forced response: the transmissibility of road motion to the mass, and its resonance.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> round(r.resonance["fig5"], 4), round(r.t_peak["fig5"], 3), r.resonance_fig5_sickness
(0.3315, 2.283, 'within')
>>> r.damping["fig4_30"], r.damping["fig4_40"], r.damping["fig4_50"]
('overdamped', 'nearly critically damped', 'underdamped')
"""

import dataclasses
import math

import numpy as np
import pandas as pd

from .. import forced, model, paper, quantities
from . import bench as _bench
from .plausibility import SICKNESS_BAND, band_where, masses

__all__ = ["GAIN_FREQUENCY", "ZETAS", "ForcedResponse", "damping_words", "force_peak", "results"]

#: The frequency of the table's acceleration gain (Hz), in the band that ride comfort weights most.
GAIN_FREQUENCY = 5.0
#: The damping ratios of the dimensionless chart.
ZETAS = (0.1, 0.25, 0.5, 1.0, 1.5)
#: Within this share of critical damping (ζ = 1) a mass is "nearly critically damped" (or "just overdamped").
NEAR = 0.1
#: A damping ratio this close to 1 is critical: the mass c²/4k gives 1 up to rounding.
_CRITICAL = 1e-9
#: The damping ratio from which a force on the mass has no resonance: 1/sqrt(2).
NO_FORCE_PEAK = 1 / math.sqrt(2)


def damping_words(zeta):
    """The regime of a damping ratio in words, "nearly" within :data:`NEAR` (10 %) of critical.

    Parameters
    ----------
    zeta : float
        The damping ratio, positive.

    Returns
    -------
    str
        ``"underdamped"`` below 0.9, ``"nearly critically damped"`` from 0.9 to below 1,
        ``"critically damped"`` at 1 (within 1e-9), ``"just overdamped"`` up to 1.1 and
        ``"overdamped"`` above.

    Examples
    --------
    >>> [damping_words(z) for z in (0.25, 0.9, 0.996, 1.0, 1.1, 1.15)]  # doctest: +NORMALIZE_WHITESPACE
    ['underdamped', 'nearly critically damped', 'nearly critically damped', 'critically damped',
     'just overdamped', 'overdamped']
    """
    if abs(zeta - 1) <= _CRITICAL:
        return "critically damped"
    if zeta < 1:
        return "nearly critically damped" if zeta >= 1 - NEAR else "underdamped"
    return "just overdamped" if zeta <= 1 + NEAR else "overdamped"


def force_peak(f_peak, zeta):
    """Where the response to a harmonic force on the mass peaks, as a short phrase.

    Parameters
    ----------
    f_peak : float
        The frequency of the peak (Hz), from :func:`suspension.forced.force_resonance`.
    zeta : float
        The damping ratio.

    Returns
    -------
    str
        ``"at <f_peak>"`` (the frequency as the book writes a ``force_resonance``) below
        :data:`NO_FORCE_PEAK`, ``"nowhere, as ζ ≥ 0.707"`` from it on.

    Examples
    --------
    >>> force_peak(0.32712, 0.25), force_peak(0.0, 0.8)
    ('at 0.327\xa0Hz', 'nowhere, as ζ ≥ 0.707')
    """
    if zeta >= NO_FORCE_PEAK:
        return "nowhere, as ζ ≥ 0.707"
    return "at " + quantities.text("force_resonance", f_peak)


@dataclasses.dataclass(frozen=True)
class ForcedResponse:  # numpydoc ignore=EX01
    """What the forced-response chapter shows.

    The dicts are keyed by mass: ``fig4_30`` (a mass of Figure 4), ``shock`` (the scenario's
    mass per shock), ``fig5`` (the damping ratio of Figure 5), with the fitted k and c, and
    ``640_paper`` (the paper's 640 kg with its printed k and c).

    Attributes
    ----------
    bench_files : suspension.chapters.bench.Name
        The two bench files, for the page's banner.
    bench_status : str
        What they are (:func:`suspension.chapters.bench.status`).
    k_fit, c_fit : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m).
    mass_per_shock, m_fig5 : float
        The scenario's mass per shock and the mass of Figure 5 (kg).
    zeta_fig5 : float
        The damping ratio of Figure 5 (an input).
    gain_frequency : float
        The frequency of the table's acceleration gain (Hz), :data:`GAIN_FREQUENCY`.
    rows : tuple
        ``(key, label)`` of each mass, in the order of the table.
    zeta_fit : dict of float
        The damping ratio of each mass with the fitted k and c, but that of Figure 5
        (``zeta_fig5``).
    zeta_640_paper : float
        The damping ratio of the paper's 640 kg with its k and c.
    damping : dict of str
        Each mass's regime in words (:func:`damping_words`).
    fn, resonance, t_peak, isolation, accel_gain : dict of float
        Natural frequency (Hz); frequency (Hz) and height of the peak of the transmissibility
        (base excitation, :func:`suspension.forced.resonance`); the frequency above which the
        transmissibility is below 1, sqrt(2) f_n (Hz); the body's acceleration per unit road
        displacement at :data:`GAIN_FREQUENCY` ((m/s²)/m).
    force_resonance : dict of float
        Where the response to a force on the mass peaks (Hz), for the masses with a peak only
        (ζ below 1/sqrt 2).
    force_peak_fig5 : str
        That frequency at the mass of Figure 5, or that there is none (:func:`force_peak`).
    resonance_fig5_sickness : str
        Where the resonance of the mass of Figure 5 lies against
        :data:`suspension.chapters.plausibility.SICKNESS_BAND`: below, within or above.
    f, ratio : numpy.ndarray
        Frequencies (Hz) and frequency ratios of the figure's curves.
    curves : tuple
        For the figure's top panel: label, T(f), resonance (Hz), peak T and colour key of each mass.
    zeta_curves : tuple
        For its bottom panel: each damping ratio of :data:`ZETAS` and T(r).
    """

    bench_files: _bench.Name
    bench_status: str
    k_fit: float
    c_fit: float
    mass_per_shock: float
    m_fig5: float
    zeta_fig5: float
    gain_frequency: float
    rows: tuple
    zeta_fit: dict
    zeta_640_paper: float
    damping: dict
    fn: dict
    resonance: dict
    t_peak: dict
    force_resonance: dict
    isolation: dict
    accel_gain: dict
    force_peak_fig5: str
    resonance_fig5_sickness: str
    f: np.ndarray
    ratio: np.ndarray
    curves: tuple
    zeta_curves: tuple

    def _column(self, family):
        values = getattr(self, family)
        return [quantities.number(f"{family}_{key}", values[key]) for key, _ in self.rows]

    @property
    def table(self):  # numpydoc ignore=RT01,EX01
        """Each mass: zeta, resonance, peak, force resonance, isolation frequency and gain."""
        zetas = {**self.zeta_fit, "fig5": self.zeta_fig5, "640_paper": self.zeta_640_paper}
        zeta = [quantities.number("zeta_table", zetas[key]) for key, _ in self.rows]  # one precision
        force = [
            quantities.number(f"force_resonance_{key}", self.force_resonance[key])
            if key in self.force_resonance
            else "none"
            for key, _ in self.rows
        ]
        return pd.DataFrame(
            {
                "mass": [label for _, label in self.rows],
                "ζ": zeta,
                "resonance (Hz)": self._column("resonance"),
                "peak T": self._column("t_peak"),
                "force resonance (Hz)": force,
                "isolation above (Hz)": self._column("isolation"),
                f"gain at {self.gain_frequency:g} Hz ((m/s²)/m)": self._column("accel_gain"),
            }
        )


def results(inp):  # numpydoc ignore=EX01
    """The transmissibility and the resonances of the chapter's masses.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force.

    Returns
    -------
    ForcedResponse
        The chapter's results.
    """
    b = _bench.bench(inp)
    k, c = b.k, b.c
    colours = {"shock": "per shock", "fig5": "Figure 5"}
    cases = [(key, label, m, colours.get(key, m)) for key, label, m in masses(inp, k, c)]
    zeta, damping, fn, resonance, t_peak, force_resonance, isolation, gain = ({} for _ in range(8))
    paper_case = (
        "640_paper",
        quantities.text("paper_m_fig5", paper.FIG5_MASS) + " (paper's k and c)",
        paper.FIG5_MASS,
        None,
    )
    for key, _, m, _ in [*cases, paper_case]:
        k_, c_ = (paper.K, paper.C) if key == "640_paper" else (k, c)
        zeta[key] = float(model.damping_ratio(m, c_, k_))
        damping[key] = damping_words(zeta[key])
        fn[key] = float(model.natural_frequency(m, k_)) / (2 * math.pi)
        resonance[key], t_peak[key] = forced.resonance(m, c_, k_)
        if zeta[key] < NO_FORCE_PEAK:
            force_resonance[key] = forced.force_resonance(m, c_, k_)[0]
        isolation[key] = math.sqrt(2) * fn[key]
        gain[key] = float(forced.acceleration_gain(GAIN_FREQUENCY, m, c_, k_))
    f = np.geomspace(min(0.05, min(fn.values()) / 10), max(20.0, 10 * max(fn.values())), 600)
    curves = tuple(
        (label, forced.transmissibility(f, m, c, k), *forced.resonance(m, c, k), colour)
        for _, label, m, colour in cases
    )
    ratio = np.linspace(0.0, 3.0, 601)
    zeta_curves = []
    for z in ZETAS:
        m = float(model.mass_for_damping_ratio(z, c, k))  # a mass with this damping ratio
        zeta_curves.append(
            (z, forced.transmissibility(ratio * float(model.natural_frequency(m, k)) / (2 * math.pi), m, c, k))
        )
    return ForcedResponse(
        bench_files=b.files,
        bench_status=b.status,
        k_fit=k,
        c_fit=c,
        mass_per_shock=float(inp.mass_per_shock),
        m_fig5=next(m for key, _, m, _ in cases if key == "fig5"),
        zeta_fig5=float(inp.zeta),
        gain_frequency=GAIN_FREQUENCY,
        rows=tuple((key, label) for key, label, *_ in [*cases, paper_case]),
        zeta_fit={key: value for key, value in zeta.items() if key not in ("fig5", "640_paper")},
        zeta_640_paper=zeta["640_paper"],
        damping=damping,
        fn=fn,
        resonance=resonance,
        t_peak=t_peak,
        force_resonance=force_resonance,
        isolation=isolation,
        accel_gain=gain,
        force_peak_fig5=force_peak(force_resonance.get("fig5", 0.0), zeta["fig5"]),
        resonance_fig5_sickness=band_where(resonance["fig5"], SICKNESS_BAND),
        f=f,
        ratio=ratio,
        curves=curves,
        zeta_curves=tuple(zeta_curves),
    )
