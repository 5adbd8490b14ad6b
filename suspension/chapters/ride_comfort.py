r"""Ride comfort on a random road: the quarter car and the paper's one mass, judged by ISO 2631-1.

The rear suspension rides over ISO 8608 roads at the scenario's speed. Its body acceleration,
weighted by ISO 2631-1's W_k, gives a_w, read against the likely reactions of Annex C; weighted by
W_f, it gives the motion sickness dose of Annex D. The quarter car (:mod:`suspension.quarter_car`)
carries the verdicts; the paper's one-mass model is computed beside it. The shock's k and c act at
the wheel through the motion ratio q (shock travel over wheel travel): :math:`q^2 k` and
:math:`q^2 c`. Whether one spring can carry a mass at all is judged from its static sag
(:func:`suspension.measures.feasibility`), and the paper's claim of comfort by
:func:`comfort_claim`.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> round(r.aw["shock", "A"], 3), r.reaction["shock", "A"], r.feasibility["shock"]
(0.681, 'fairly uncomfortable', 'an extrapolation beyond the tested deflection')
>>> r.comfort_verdict
'not applicable at this mass'
"""

import dataclasses
import types

import numpy as np
import pandas as pd

from .. import comfort, forced, measures, model, paper, quantities, uncertainty
from .. import quarter_car as qc
from ..comfort import COMFORT_CLAIM, ComfortClaim, comfort_claim
from . import bench as _bench

__all__ = [
    "COMFORT_CLAIM",
    "ComfortClaim",
    "Mass",
    "RideComfort",
    "Vehicle",
    "comfort_claim",
    "in_band",
    "margin_cells",
    "nearest_edge",
    "parting_phrase",
    "reactions",
    "results",
    "roads_phrase",
    "weighting_span",
    "aw_interval",
    "side",
]

#: The exposure of the motion sickness dose (s): an hour of riding.
EXPOSURE = 3600.0
#: Upper edges (Hz) of the road band compared with the band's own edge in the road-band study.
CUTS_HZ = (10.0, 20.0, 40.0, 80.0)
#: The two models' gains "part" where they differ by this share.
PART = 0.10
#: The factors by which the sensitivity study scales the unsprung mass and the tyre stiffness.
FACTORS = (0.5, 2.0)
#: The motion ratio of the sensitivity study, as a factor of the one in force (r^2 = 0.64 at r = 1).
MOTION_RATIO_FACTOR = 0.8
#: The simulated ride: its duration and the part of it the figure shows (s).
RIDE_DURATION, RIDE_WINDOW = 60.0, 10.0
#: ISO 2631-1 Annex D's band of motion sickness (Hz).
SICKNESS_BAND = (0.1, 0.5)
#: The frequencies of the gain figure (Hz): from 0.05 Hz to at least 200 Hz.
F_PLOT_LOW, F_PLOT_TOP = 0.05, 200.0

MINUS = quantities.MINUS


def weighting_span(weighting, share):
    """The frequencies where a weighting of ISO 2631-1 is at least ``share`` of its peak (Hz).

    Parameters
    ----------
    weighting : {"k", "f"}
        W_k (comfort) or W_f (motion sickness).
    share : float
        The share of the peak, in (0, 1).

    Returns
    -------
    tuple of float
        The lowest and highest frequency (Hz) where ``|W| >= share * max |W|``, on a grid of
        0.01 to 100 Hz (within 0.05 % of the edges).

    Examples
    --------
    >>> [round(f, 1) for f in weighting_span("k", 0.9)]
    [3.9, 11.2]
    """
    f = np.geomspace(0.01, 100.0, 40001)
    w = comfort.weighting_magnitude(f, weighting)
    kept = f[w >= share * w.max()]
    return float(kept[0]), float(kept[-1])


def reactions(a_w):
    """The likely reactions of ISO 2631-1 Annex C at ``a_w`` (m/s^2), as one phrase.

    Parameters
    ----------
    a_w : float
        W_k-weighted r.m.s. acceleration (m/s^2).

    Returns
    -------
    str
        One label, or the two labels of an overlap of the bands joined by " / ".

    Examples
    --------
    >>> reactions(0.2), reactions(0.55)
    ('not uncomfortable', 'a little uncomfortable / fairly uncomfortable')
    """
    return " / ".join(comfort.comfort_reactions(a_w))


def nearest_edge(a_w):
    """Where ``a_w`` lies from the nearest edge of the Annex C bands.

    Parameters
    ----------
    a_w : float
        W_k-weighted r.m.s. acceleration (m/s^2).

    Returns
    -------
    edge : str
        The edge as the standard prints it, with its unit, such as ``"0.63 m/s²"``.
    side : str
        ``"above"``, ``"below"`` or ``"on"``.
    relative : float
        The distance over the edge, not signed (0.0005 for 0.05 %).

    Examples
    --------
    >>> edge, where, relative = nearest_edge(0.6303)
    >>> edge, where, round(relative, 5)
    ('0.63\xa0m/s²', 'above', 0.00048)
    >>> nearest_edge(0.5)[1], nearest_edge(0.3)[1]
    ('on', 'below')
    """
    margin = comfort.comfort_margin(a_w)
    where = "on" if margin.distance == 0 else ("above" if margin.distance > 0 else "below")
    return quantities.with_unit(f"{margin.edge:g}", "m/s²"), where, abs(float(margin.relative))


def margin_cells(a_w):
    """The nearest band edge to ``a_w`` and the signed distance to it, as two table cells.

    Parameters
    ----------
    a_w : float
        W_k-weighted r.m.s. acceleration (m/s^2).

    Returns
    -------
    edge : str
        The edge in m/s², as the standard prints it, such as ``"0.63"``.
    distance : str
        ``a_w`` over the edge less 1, signed, such as ``"+8.1 %"`` or ``"−4.8 %"``.

    Examples
    --------
    >>> margin_cells(0.681), margin_cells(0.3), margin_cells(0.5)
    (('0.63', '+8.1\xa0%'), ('0.315', '−4.8\xa0%'), ('0.5', '0.0\xa0%'))
    """
    edge, where, relative = nearest_edge(a_w)
    sign = {"above": "+", "below": MINUS, "on": ""}[where]
    return edge.removesuffix(quantities.NBSP + "m/s²"), sign + quantities.text("edge_margin", relative)


def side(value, reference, below="below", above="above"):
    """Which side of ``reference`` ``value`` lies on, as a word.

    Parameters
    ----------
    value, reference : float
        The two numbers.
    below, above : str, optional
        The words for ``value < reference`` and for ``value >= reference``.

    Returns
    -------
    str
        ``below`` or ``above``.

    Examples
    --------
    >>> side(10.8, 14.9), side(2.0, 1.0, "less", "more")
    ('below', 'more')
    """
    return below if value < reference else above


def in_band(f, band=SICKNESS_BAND):
    """Whether a frequency lies in a band, ends included.

    Parameters
    ----------
    f : float
        Frequency (Hz).
    band : tuple of float, optional
        The band's ends (Hz); by default Annex D's band of motion sickness, 0.1 to 0.5 Hz.

    Returns
    -------
    str
        ``"inside"`` or ``"outside"``.

    Examples
    --------
    >>> in_band(0.350), in_band(1.336)
    ('inside', 'outside')
    """
    return "inside" if band[0] <= f <= band[1] else "outside"


def roads_phrase(roads):
    """The road classes studied, as a phrase: ``"class A"`` or ``"classes A, B and C"``.

    Parameters
    ----------
    roads : sequence of str
        ISO 8608 classes, at least one.

    Returns
    -------
    str
        The phrase.

    Examples
    --------
    >>> roads_phrase(["B"]), roads_phrase(["A", "B", "C"]), roads_phrase(["A", "D"])
    ('class B', 'classes A, B and C', 'classes A and D')
    """
    roads = list(roads)
    if len(roads) == 1:
        return f"class {roads[0]}"
    return "classes " + ", ".join(roads[:-1]) + " and " + roads[-1]


def parting_phrase(f_part):
    """Where the two models' gains part, as the end of a sentence.

    Parameters
    ----------
    f_part : float or None
        The first frequency (Hz) where they differ by :data:`PART`, or None if they never do.

    Returns
    -------
    str
        ``"up to 2.3 Hz"``, or ``"over the whole range shown"``.

    Examples
    --------
    >>> parting_phrase(2.31), parting_phrase(None)
    ('up to 2.3\xa0Hz', 'over the whole range shown')
    """
    return "over the whole range shown" if f_part is None else f"up to {quantities.text('f_part', f_part)}"


@dataclasses.dataclass(frozen=True)
class Mass:  # numpydoc ignore=EX01
    """A mass whose ride is studied.

    Attributes
    ----------
    key : str
        Its name in the glue names: ``"shock"``, ``"fig5"``, ``"fig4_30"``.
    m : float
        The mass (kg).
    role : str
        What it is: ``"per shock"``, ``"Figure 5"`` or ``"Figure 4"``.
    """

    key: str
    m: float
    role: str

    @property
    def text(self):  # numpydoc ignore=RT01,EX01
        """The mass as the book writes it, through its key quantity."""
        key = {"shock": "mass_per_shock", "fig5": "m_fig5"}.get(self.key, "m_fig4")
        return quantities.text(key, self.m)

    @property
    def cell(self):  # numpydoc ignore=RT01,EX01
        """A table cell: the number over what the mass is."""
        return self.text.removesuffix(quantities.NBSP + "kg"), self.role


@dataclasses.dataclass(frozen=True)
class Vehicle:  # numpydoc ignore=EX01
    """One rear corner at the wheel: the rates there, the wheel, the tyre, the speed and the road.

    Attributes
    ----------
    k, c : float
        The spring rate (N/m) and damping coefficient (N s/m) at the wheel, :math:`r^2` times the shock's.
    m_u, k_t : float
        The unsprung mass (kg) and the tyre's radial stiffness (N/m) under one shock.
    speed : float
        The speed (m/s).
    g_factor : float
        A factor on the road's spectral density (1: the class's geometric mean); a_w scales with
        its square root.
    """

    k: float
    c: float
    m_u: float
    k_t: float
    speed: float
    g_factor: float = 1.0

    def aw(self, m, road, weighting="k"):  # numpydoc ignore=EX01
        """The quarter car's weighted r.m.s. body acceleration (m/s^2).

        Parameters
        ----------
        m : float or array_like
            Sprung mass (kg).
        road : str
            ISO 8608 class.
        weighting : {'k', 'f'}
            W_k (comfort) or W_f (motion sickness).

        Returns
        -------
        float or ndarray
            The a_w (m/s^2), of the shape of ``m``.
        """
        a = qc.weighted_rms(m, self.m_u, self.k, self.c, self.k_t, road, self.speed, weighting=weighting)
        return np.sqrt(self.g_factor) * a

    def aw_one(self, m, road, weighting="k"):  # numpydoc ignore=EX01
        """The one-mass model's weighted r.m.s. acceleration (m/s^2).

        Parameters
        ----------
        m : float
            Mass (kg).
        road : str
            ISO 8608 class.
        weighting : {'k', 'f'}
            W_k (comfort) or W_f (motion sickness).

        Returns
        -------
        float
            The a_w (m/s^2).
        """
        a = comfort.weighted_rms(m, self.c, self.k, road, self.speed, weighting=weighting)
        return float(np.sqrt(self.g_factor) * a)

    def gains(self, f, m):  # numpydoc ignore=EX01
        """Body acceleration per metre of road ((m/s^2)/m) of the one-mass model and the quarter car.

        Parameters
        ----------
        f : ndarray
            Frequencies (Hz).
        m : float
            Sprung mass (kg).

        Returns
        -------
        one_mass : ndarray
            The one-mass model's gain at ``f``.
        quarter : ndarray
            The quarter car's gain at ``f``.
        """
        one = forced.acceleration_gain(f, m, self.c, self.k)
        return one, qc.body_acceleration_gain(f, m, self.m_u, self.k, self.c, self.k_t)


def band_rms(gain, f_lo, f_top, road, speed, points=8193):
    """The a_w with the road band cut or extended to ``[f_lo, f_top]`` (Hz), by the trapezoid rule in ln f.

    Parameters
    ----------
    gain : callable
        Body acceleration per metre of road ((m/s^2)/m) as a function of frequency (Hz).
    f_lo, f_top : float
        The band's ends (Hz).
    road : str
        ISO 8608 class; above the band's own edge its :math:`n^{-2}` spectrum is extrapolated.
    speed : float
        Speed (m/s).
    points : int, optional
        Frequencies of the rule, uniform in ln f.

    Returns
    -------
    float
        The W_k-weighted r.m.s. acceleration (m/s^2).

    Examples
    --------
    >>> from suspension import forced
    >>> lo, hi = comfort.road_band(50 / 3.6)
    >>> a = band_rms(lambda f: forced.acceleration_gain(f, 50.0, 700.0, 3065.0), lo, hi, "A", 50 / 3.6)
    >>> round(a, 4)
    0.5551
    """
    f = np.geomspace(f_lo, f_top, points)
    psd = comfort.road_psd(f / speed, road) / speed
    integrand = (comfort.wk_weighting(f) * gain(f)) ** 2 * psd * f
    return float(np.sqrt(np.trapezoid(integrand, np.log(f))))


@dataclasses.dataclass(frozen=True)
class RideComfort:  # numpydoc ignore=EX01
    """What the ride-comfort chapter shows.

    Dicts keyed by a mass's key (:class:`Mass`) or by ``(mass key, road)`` are families of glue
    names: ``aw[("shock", "A")]`` is pasted as ``aw_shock_A``.

    Attributes
    ----------
    bench_files : suspension.chapters.bench.Name
        The two bench files, named in the page's banner.
    bench_status : str
        What they are (:func:`suspension.chapters.bench.status`).
    k_fit, c_fit : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m) of the shock.
    c_comp_fit : float or None
        The compression coefficient, or None when the absorber file has no compression stroke.
    speed_kmh, mass_per_shock, m_unsprung, k_tyre, motion_ratio, shock_length, ms_exposure : float
        The scenario: km/h, kg, kg, N/m (under one shock), shock travel over wheel travel, m, s.
    tested_deflection : float
        The largest deflection of the spring test (m).
    m_fig5, zeta_fig5, fn_fig5 : float
        The Figure 5 mass (kg) for its damping ratio with the fitted k and c, and its natural
        frequency at the wheel (Hz).
    roads : tuple of str
        The road classes, in the order given.
    roads_named, road_best, road_worst, ride_road : str
        The classes as a phrase; the smoothest and the roughest given; the class of the simulated ride.
    f_band_lo, f_band_hi : float
        The ISO 8608 band at the speed (Hz).
    wk_lo, wk_hi, wf_hi : float
        Where the weightings weigh most (Hz): W_k within 90 % of its peak from ``wk_lo`` to
        ``wk_hi``, W_f above half its peak below ``wf_hi`` (:func:`weighting_span`).
    masses : tuple of Mass
        The mass per shock, the Figure 5 mass and the masses of Figure 4.
    sag, feasibility : dict
        By mass: the spring's static sag :math:`m g / (r k)` (m), and whether the spring can carry
        the mass (:func:`suspension.measures.feasibility`).
    f_hop : float
        The wheel hop's uncoupled, undamped estimate (Hz, :func:`suspension.quarter_car.wheel_hop_frequency`).
    f_body, zeta_body, fd_body, f_wheel, zeta_wheel, fd_wheel : float
        The quarter car's two modes for the mass per shock (:func:`suspension.quarter_car.modes`):
        natural frequency (Hz), damping ratio, damped frequency (Hz).
    f, gain_one, gain_qc : ndarray
        The gain figure's frequencies (Hz) and the two models' gains ((m/s^2)/m), mass per shock.
    gain_part, f_part, parting : float, float or None, str
        The share at which the gains part, the first frequency where they do, and that as a phrase.
    gain_ratio : dict
        The quarter car's gain over the one-mass gain: its maximum (``"max"``), at the wheel
        mode (``"wheel"``) and at the figure's top frequency (``"top"``).
    f_ratio_max, f_plot_top : float
        Where the ratio peaks, and the figure's top frequency (Hz).
    peak_side : str
        Whether the peak of the ratio lies below or above the wheel mode.
    aw, aw_one, reaction : dict
        By (mass, road): a_w of the quarter car and of the one-mass model (m/s^2), and the
        quarter car's reactions of Annex C.
    aw_best, aw_worst, reaction_best, reaction_worst : dict
        By mass: a_w and reactions on the smoothest and the roughest road.
    aw_ci, reaction_across : dict
        By (mass, road): the 95 % interval of the quarter car's a_w from the fits' uncertainty of
        k and c alone (:func:`aw_interval`), and whether its reactions hold across it
        (``"holds"``, or the band edge it straddles).
    n_same_labels, n_ride_cases : int
        The cases where both models give the same reactions, of all the cases.
    aw_nearest, edge_margin_nearest : float
        The a_w (either model) nearest to an edge of the bands, and its relative distance.
    nearest_case, nearest_side, nearest_edge : str
        Whose it is, which side of the edge, and the edge.
    nearest_across : str
        Whether that edge lies ``"inside"`` or ``"outside"`` the 95 % interval that the fits'
        uncertainty of k and c gives that a_w (:func:`nearest_across`).
    comfort_verdict, comfort_verdict_paper : str
        The paper's claim graded at the Figure 5 mass, fitted and printed k and c (:func:`comfort_claim`).
    feasibility_paper : str
        Whether the paper's spring carries its 640 kg.
    claim, claim_paper : ComfortClaim
        The two gradings.
    aw_paper_largest : float
        The largest a_w over the roads of the paper's 640 kg on its k and c (m/s^2), the number
        the claims table's comfort row gives.
    awf, msdv, vomit : dict
        By (mass, road): the quarter car's W_f-weighted a_w (m/s^2), its dose over the exposure
        (m/s^1.5) and the percentage who may vomit.
    vomit_worst : dict
        By mass: the percentage on the roughest road.
    msdv_max, vomit_max : float
        The largest dose and its percentage; ``msdv_max_case`` says whose.
    msdv_max_case, fn_fig5_band : str
        Whose the largest dose is; whether the Figure 5 mass's frequency is inside Annex D's band.
    ride : types.MappingProxyType
        The simulated ride (:func:`suspension.comfort.simulate_ride`), one mass, mass per shock.
    ride_duration, ride_window, aw_time, aw_spectral, ride_gap : float
        Its duration and the part shown (s), its a_w in time and from the spectrum (m/s^2), and
        their relative difference.
    band_values : pandas.DataFrame
        a_w with the band cut or extended, by upper edge, for the mass per shock and both models.
    f_band_top, band_change : dict
        The lowest and highest upper edges compared (Hz); the mass per shock's relative change of
        a_w from the whole band when it is cut to the lowest or extended to the highest edge.
    sensitivity : pandas.DataFrame
        a_w with one assumption changed at a time, for the mass per shock and the Figure 5 mass.
    motion_ratio_variant : float
        The motion ratio of the sensitivity study.
    aw_mr, reaction_mr : dict
        By mass: a_w and reactions on the smoothest road at that motion ratio.
    n_changed, n_variant_cases : dict
        By mass (the mass per shock and the Figure 5 mass): the cases of the sensitivity study
        (change and road) whose reactions change, and all of them.
    """

    bench_files: _bench.Name
    bench_status: str
    k_fit: float
    c_fit: float
    c_comp_fit: float | None
    speed_kmh: float
    mass_per_shock: float
    m_unsprung: float
    k_tyre: float
    motion_ratio: float
    shock_length: float
    ms_exposure: float
    tested_deflection: float
    m_fig5: float
    zeta_fig5: float
    fn_fig5: float
    roads: tuple
    roads_named: str
    road_best: str
    road_worst: str
    ride_road: str
    f_band_lo: float
    f_band_hi: float
    wk_lo: float
    wk_hi: float
    wf_hi: float
    masses: tuple
    sag: dict
    feasibility: dict
    f_hop: float
    f_body: float
    zeta_body: float
    fd_body: float
    f_wheel: float
    zeta_wheel: float
    fd_wheel: float
    f: np.ndarray
    gain_one: np.ndarray
    gain_qc: np.ndarray
    gain_part: float
    f_part: float | None
    parting: str
    gain_ratio: dict
    f_ratio_max: float
    f_plot_top: float
    peak_side: str
    aw: dict
    aw_one: dict
    reaction: dict
    aw_best: dict
    aw_worst: dict
    aw_ci: dict
    reaction_across: dict
    reaction_best: dict
    reaction_worst: dict
    n_same_labels: int
    n_ride_cases: int
    aw_nearest: float
    edge_margin_nearest: float
    nearest_case: str
    nearest_side: str
    nearest_edge: str
    nearest_across: str
    comfort_verdict: str
    comfort_verdict_paper: str
    feasibility_paper: str
    claim: ComfortClaim
    claim_paper: ComfortClaim
    aw_paper_largest: float
    awf: dict
    msdv: dict
    vomit: dict
    vomit_worst: dict
    msdv_max: float
    vomit_max: float
    msdv_max_case: str
    fn_fig5_band: str
    ride: types.MappingProxyType
    ride_duration: float
    ride_window: float
    aw_time: float
    aw_spectral: float
    ride_gap: float
    band_values: pd.DataFrame
    f_band_top: dict
    band_change: dict
    sensitivity: pd.DataFrame
    motion_ratio_variant: float
    aw_mr: dict
    reaction_mr: dict
    n_changed: dict
    n_variant_cases: dict

    @property
    def assumptions(self):  # numpydoc ignore=RT01,EX01
        """The assumptions of the chapter, where each acts: a table of short cells."""
        rows = [
            ("sprung mass per rear shock", quantities.text("mass_per_shock", self.mass_per_shock), "body"),
            ("unsprung mass per shock", quantities.text("m_unsprung", self.m_unsprung), "wheel"),
            ("tyre stiffness per shock", quantities.text("k_tyre", self.k_tyre), "wheel"),
            ("motion ratio q", quantities.text("motion_ratio", self.motion_ratio), "wheel rates q²k, q²c"),
            ("length of a shock", quantities.text("shock_length", self.shock_length), "largest sag"),
            ("speed", quantities.text("speed_kmh", self.speed_kmh), "road frequencies f = nV"),
            ("road classes", ", ".join(self.roads), "one G_d(n₀) each"),
            ("exposure", quantities.text("ms_exposure", self.ms_exposure), "sickness dose"),
        ]
        return pd.DataFrame(rows, columns=["assumption", "value", "acts on"])

    @property
    def comfort_table(self):  # numpydoc ignore=RT01,EX01
        """The a_w of both models for the mass per shock and the Figure 5 mass, on every road.

        With the reactions and the nearest band edge. A mass's first row says what it is ("per
        shock", "Figure 5"); the others give the number only. The masses of Figure 4 are in
        :attr:`comfort_table_fig4`.
        """
        return self._comfort_rows(self.masses[:2])

    @property
    def comfort_table_fig4(self):  # numpydoc ignore=RT01,EX01
        """:attr:`comfort_table` for the masses of Figure 4."""
        return self._comfort_rows(self.masses[2:])

    def _comfort_rows(self, masses):
        rows = []
        for mass in masses:
            for i, road in enumerate(self.roads):
                a_w = self.aw[mass.key, road]
                rows.append(
                    {
                        "mass (kg)": mass.cell if i == 0 else mass.cell[0],
                        "road": road,
                        "a_w quarter car (m/s²)": quantities.number("aw", a_w),
                        "95 % interval": (
                            quantities.interval("aw", *self.aw_ci[mass.key, road]).removesuffix(
                                quantities.NBSP + "m/s²"
                            )
                            if (mass.key, road) in self.aw_ci
                            else "–"
                        ),
                        "a_w one mass (m/s²)": quantities.number("aw", self.aw_one[mass.key, road]),
                        "reaction (Annex C)": self.reaction[mass.key, road],
                        "across the k, c interval": self.reaction_across.get((mass.key, road), "–"),
                        "nearest edge (m/s²)": margin_cells(a_w)[0],
                        "distance to it": margin_cells(a_w)[1],
                    }
                )
        return pd.DataFrame(rows)

    @property
    def sickness_table(self):  # numpydoc ignore=RT01,EX01
        """The quarter car's W_f-weighted a_w, its dose and the share who may vomit: mass per shock, Figure 5."""
        rows = []
        for mass in self.masses[:2]:
            for i, road in enumerate(self.roads):
                rows.append(
                    {
                        "mass (kg)": mass.cell if i == 0 else mass.cell[0],
                        "road": road,
                        "a_w,f (m/s²)": quantities.number("awf", self.awf[mass.key, road]),
                        "MSDV_z (m/s¹·⁵)": quantities.number("msdv", self.msdv[mass.key, road]),
                        "may vomit (%)": quantities.number("vomit", self.vomit[mass.key, road]),
                    }
                )
        return pd.DataFrame(rows)

    @property
    def band_table(self):  # numpydoc ignore=RT01,EX01
        """The road-band study as the page shows it."""
        out = pd.DataFrame(
            {
                "upper edge (Hz)": [quantities.number("f_band_top", f) for f in self.band_values["f_top"]],
                "band": self.band_values["band"],
            }
        )
        for column in self.band_values.columns[2:]:
            out[column] = [quantities.number("aw", a) for a in self.band_values[column]]
        return out

    @property
    def sensitivity_table(self):  # numpydoc ignore=RT01,EX01
        """The sensitivity study of the mass per shock as the page shows it: a_w on the smoothest road.

        A linear model's a_w doubles from class to class (each class's G_d is four times the one
        before), so one class shows the change; the last column names every class whose
        reactions change.
        """
        shock = self.sensitivity[self.sensitivity["key"] == "shock"]
        out = shock[["change", "value"]].reset_index(drop=True)
        out[f"a_w {self.road_best} (m/s²)"] = [quantities.number("aw", a) for a in shock[self.road_best]]
        out["reactions change on"] = list(shock["changed"])
        return out

    @property
    def ride_trace(self):  # numpydoc ignore=RT01,EX01
        """The first :attr:`ride_window` seconds of the ride, with the whole ride's r.m.s. values."""
        shown = self.ride["t"] <= self.ride_window
        return {key: (value[shown] if isinstance(value, np.ndarray) else value) for key, value in self.ride.items()}


def _masses(inp, m_fig5):
    masses = [Mass("shock", float(inp.mass_per_shock), "per shock"), Mass("fig5", m_fig5, "Figure 5")]
    for m in dict.fromkeys(inp.masses):
        masses.append(Mass(f"fig4_{m:g}".replace(".", "_"), float(m), _bench.mass_origin(m)))
    return tuple(masses)


def _best_worst(roads):
    ordered = sorted(roads, key=lambda road: comfort.ROAD_CLASSES[road])
    return ordered[0], ordered[-1]


def _quarter_car(vehicle, m):
    """The gain figure's data and what the prose says of it, for the mass ``m``."""
    body, wheel = qc.modes(m, vehicle.m_u, vehicle.k, vehicle.c, vehicle.k_t)
    hop = float(qc.wheel_hop_frequency(vehicle.m_u, vehicle.k, vehicle.k_t))
    f = np.geomspace(F_PLOT_LOW, max(F_PLOT_TOP, 3 * hop), 4000)
    one, quarter = vehicle.gains(f, m)
    ratio = quarter / one
    apart = np.abs(ratio - 1) > PART
    f_part = float(f[np.argmax(apart)]) if apart.any() else None
    peak = int(np.argmax(ratio))
    return dict(
        f_hop=hop,
        f_body=body.natural,
        zeta_body=body.zeta,
        fd_body=body.damped,
        f_wheel=wheel.natural,
        zeta_wheel=wheel.zeta,
        fd_wheel=wheel.damped,
        f=f,
        gain_one=one,
        gain_qc=quarter,
        gain_part=PART,
        f_part=f_part,
        parting=parting_phrase(f_part),
        gain_ratio={
            "max": float(ratio[peak]),
            "wheel": float(np.interp(np.log(wheel.natural), np.log(f), ratio)),
            "top": float(ratio[-1]),
        },
        f_ratio_max=float(f[peak]),
        f_plot_top=float(f[-1]),
        peak_side=side(float(f[peak]), wheel.natural),
    )


def aw_interval(vehicle, m, road, k, c, motion_ratio, zeta=None, model_name="quarter car"):
    """The 95 % interval of a model's a_w (the quarter car's by default) from the uncertainty of the fitted k and c.

    Parameters
    ----------
    vehicle : Vehicle
        The corner, its k and c at the wheel those of the fits (times the motion ratio squared).
    m : float
        The sprung mass (kg); ignored when ``zeta`` is given.
    road : str
        ISO 8608 class.
    k, c : suspension.uncertainty.Estimate
        The fitted spring rate and rebound coefficient, with their standard errors.
    motion_ratio : float
        Shock travel over wheel travel.
    zeta : float, optional
        For the mass that k and c damp at this damping ratio (the Figure 5 mass), which moves
        with them.
    model_name : {'quarter car', 'one mass'}, optional
        Whose a_w.

    Returns
    -------
    suspension.uncertainty.Interval
        By the delta method, with central differences.

    Examples
    --------
    >>> from suspension import inputs, uncertainty
    >>> from suspension.chapters.bench import bench
    >>> b = bench(inputs.current({}))
    >>> k, c = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    >>> i = aw_interval(Vehicle(b.k, b.c, 7.5, 75e3, 50 / 3.6), 43.5, "A", k, c, 1.0)
    >>> round(i.low, 3), round(i.high, 3)
    (0.678, 0.684)
    """
    if model_name not in ("quarter car", "one mass"):
        raise ValueError(f"model_name must be 'quarter car' or 'one mass', got {model_name!r}")

    def a_w(k_, c_):
        mass = m if zeta is None else float(model.mass_for_damping_ratio(zeta, c_, k_))
        corner = dataclasses.replace(vehicle, k=motion_ratio**2 * k_, c=motion_ratio**2 * c_)
        return float(corner.aw(mass, road) if model_name == "quarter car" else corner.aw_one(mass, road))

    return uncertainty.derived(a_w, k, c)


def nearest_across(vehicle, model_name, m, road, k, c, motion_ratio, zeta=None):
    """Whether the nearest band edge of one case's a_w lies inside the interval of that a_w.

    The interval is :func:`aw_interval`'s, of the a_w of ``model_name`` ("quarter car" or
    "one mass").

    Parameters
    ----------
    vehicle : Vehicle
        The configured quarter car.
    model_name : {'quarter car', 'one mass'}
        Whose a_w.
    m : float
        Sprung mass (kg), unless ``zeta`` is given.
    road : str
        ISO 8608 class.
    k, c : suspension.uncertainty.Estimate
        The fitted spring rate and rebound coefficient, with their standard errors.
    motion_ratio : float
        Shock travel over wheel travel.
    zeta : float, optional
        For the mass that k and c damp at this damping ratio, which moves with them.

    Returns
    -------
    str
        ``"inside"`` or ``"outside"``.

    Examples
    --------
    >>> from suspension import inputs, uncertainty
    >>> from suspension.chapters.bench import bench
    >>> b = bench(inputs.current({}))
    >>> k, c = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    >>> car = Vehicle(b.k, b.c, 7.5, 75e3, 50 / 3.6)
    >>> nearest_across(car, "one mass", 43.5, "A", k, c, 1.0), nearest_across(car, "quarter car", 43.5, "A", k, c, 1.0)
    ('inside', 'outside')
    """
    interval = aw_interval(vehicle, m, road, k, c, motion_ratio, zeta, model_name)
    edge = comfort.comfort_margin(interval.value).edge
    return "inside" if interval.low <= edge <= interval.high else "outside"


def _uncertain(b, inp, vehicle, masses, roads):
    """The a_w intervals of the mass per shock and the Figure 5 mass, and the reactions across them."""
    k, c = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    r = float(inp.motion_ratio)
    intervals = {
        (mass.key, road): aw_interval(vehicle, mass.m, road, k, c, r, zeta=inp.zeta if mass.key == "fig5" else None)
        for mass in masses
        for road in roads
    }

    def held(interval):
        phrase = uncertainty.scale_verdict(
            interval, reactions, comfort.COMFORT_EDGES, write=lambda e: quantities.text("aw_edge", e)
        )
        return "holds" if phrase.endswith("across the interval") else phrase

    return {
        "aw_ci": {case: (i.low, i.high) for case, i in intervals.items()},
        "reaction_across": {case: held(i) for case, i in intervals.items()},
    }


def _comfort(vehicle, masses, roads):
    """a_w of both models for every mass and road, and what the prose says of them."""
    aw, aw_one = {}, {}
    for road in roads:
        values = vehicle.aw(np.array([mass.m for mass in masses]), road)
        for mass, value in zip(masses, values, strict=True):
            aw[mass.key, road] = float(value)
            aw_one[mass.key, road] = vehicle.aw_one(mass.m, road)
    reaction = {case: reactions(a) for case, a in aw.items()}
    same = sum(comfort.comfort_reactions(aw[case]) == comfort.comfort_reactions(aw_one[case]) for case in aw)
    by_key = {mass.key: mass for mass in masses}
    cases = [("quarter car", case, a) for case, a in aw.items()] + [("one mass", case, a) for case, a in aw_one.items()]
    who, (key, road), a_near = min(cases, key=lambda item: nearest_edge(item[2])[2])
    edge, where, relative = nearest_edge(a_near)
    return dict(
        aw=aw,
        aw_one=aw_one,
        reaction=reaction,
        n_same_labels=int(same),
        n_ride_cases=len(aw),
        aw_nearest=a_near,
        edge_margin_nearest=relative,
        nearest_case=f"{who}, {by_key[key].text}, class {road}",
        nearest_side=where,
        nearest_edge=edge,
        nearest=(who, by_key[key], road),
    )


def _sickness(vehicle, masses, roads):
    awf, dose, share = {}, {}, {}
    for road in roads:
        values = vehicle.aw(np.array([mass.m for mass in masses]), road, weighting="f")
        for mass, value in zip(masses, values, strict=True):
            awf[mass.key, road] = float(value)
            dose[mass.key, road] = float(comfort.msdv(value, EXPOSURE))
            share[mass.key, road] = float(comfort.vomiting_percentage(dose[mass.key, road]))
    worst = max(dose, key=dose.get)
    by_key = {mass.key: mass for mass in masses}
    return dict(
        awf=awf,
        msdv=dose,
        vomit=share,
        msdv_max=dose[worst],
        vomit_max=share[worst],
        msdv_max_case=f"{by_key[worst[0]].text}, class {worst[1]}",
    )


def _band_study(vehicle, m, road, band):
    """a_w with the road band cut or extended, for the mass ``m`` (the mass per shock)."""
    lo, hi = band
    tops = sorted({*(f for f in CUTS_HZ if f > lo), hi})
    gains = {
        "one mass": lambda f: forced.acceleration_gain(f, m, vehicle.c, vehicle.k),
        "quarter car": lambda f: qc.body_acceleration_gain(f, m, vehicle.m_u, vehicle.k, vehicle.c, vehicle.k_t),
    }
    rows = []
    for top in tops:
        row = {"f_top": top, "band": "whole band" if top == hi else ("cut" if top < hi else "extended")}
        for name, gain in gains.items():
            row[f"a_w {name} (m/s²)"] = band_rms(gain, lo, top, road, vehicle.speed)
        rows.append(row)
    frame = pd.DataFrame(rows)
    whole = frame[frame["f_top"] == hi].iloc[0]
    change = {}
    for model_key, name in (("one", "one mass"), ("qc", "quarter car")):
        column = f"a_w {name} (m/s²)"
        change["cut", model_key] = float(abs(frame[column].iloc[0] / whole[column] - 1))
        change["ext", model_key] = float(abs(frame[column].iloc[-1] / whole[column] - 1))
    return frame, {"lo": tops[0], "hi": tops[-1]}, change


def _times(factor):
    """A factor of the sensitivity study as the table writes it: "× 2", "÷ 2"."""
    return f"× {factor:g}" if factor >= 1 else f"÷ {1 / factor:g}"


def _sensitivity(vehicle, masses, roads, aw, inp, shock_k, shock_c, c_comp):
    """a_w with one assumption changed at a time, for the mass per shock and the Figure 5 mass."""
    r = inp.motion_ratio * MOTION_RATIO_FACTOR
    changes = [("as configured", "", vehicle)]
    for factor in FACTORS:
        m_u = vehicle.m_u * factor
        label = f"{quantities.text('m_unsprung', m_u)} ({_times(factor)})"
        changes.append(("unsprung mass", label, dataclasses.replace(vehicle, m_u=m_u)))
    for factor in FACTORS:
        k_t = vehicle.k_t * factor
        label = f"{quantities.text('k_tyre', k_t)} ({_times(factor)})"
        changes.append(("tyre stiffness", label, dataclasses.replace(vehicle, k_t=k_t)))
    at_r = dataclasses.replace(vehicle, k=r * r * shock_k, c=r * r * shock_c)
    changes.append(("motion ratio", quantities.text("motion_ratio", r), at_r))
    changes.append(("road in its class", "lower bound, G_d ÷ 2", dataclasses.replace(vehicle, g_factor=0.5)))
    changes.append(("road in its class", "upper bound, G_d × 2", dataclasses.replace(vehicle, g_factor=2.0)))
    if c_comp is not None:
        c_w = inp.motion_ratio**2 * c_comp
        changes.append(("damping", "compression c", dataclasses.replace(vehicle, c=c_w)))
    rows = []
    for mass in masses[:2]:
        for change, value, variant in changes:
            row = {"mass (kg)": mass.cell, "key": mass.key, "change": change, "value": value}
            moved = []
            for road in roads:
                a_w = float(variant.aw(mass.m, road)) if variant is not vehicle else aw[mass.key, road]
                row[road] = a_w
                if comfort.comfort_reactions(a_w) != comfort.comfort_reactions(aw[mass.key, road]):
                    moved.append(road)
            row["changed"] = ", ".join(moved) if moved else "none"
            row["n_changed"] = len(moved)
            rows.append(row)
    frame = pd.DataFrame(rows)
    varied = frame[frame["change"] != "as configured"]
    moved = {mass.key: int(varied.loc[varied["key"] == mass.key, "n_changed"].sum()) for mass in masses[:2]}
    cases = {mass.key: int((varied["key"] == mass.key).sum() * len(roads)) for mass in masses[:2]}
    return frame, r, at_r, moved, cases


def results(inp):  # numpydoc ignore=EX01
    """Ride the rear suspension over the roads in force and judge its comfort.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force (both bench files are read).

    Returns
    -------
    RideComfort
        The chapter's results.
    """
    b = _bench.bench(inp)
    k, c, r = b.k, b.c, float(inp.motion_ratio)
    tested, length = b.tested_deflection, float(inp.shock_length)
    vehicle = Vehicle(r * r * k, r * r * c, inp.unsprung_mass_per_shock, inp.tyre_stiffness_per_shock, inp.speed)
    roads = tuple(dict.fromkeys(inp.roads))
    best, worst = _best_worst(roads)
    ride_road = roads[len(roads) // 2]
    band = comfort.road_band(inp.speed)
    m_fig5 = _bench.fig5_mass(float(inp.zeta), k, c, files=(inp.spring_csv, inp.damper_csv))
    masses = _masses(inp, m_fig5)
    shock = masses[0]

    gains = _quarter_car(vehicle, shock.m)
    rated = _comfort(vehicle, masses, roads)
    aw = rated["aw"]
    who, near_mass, near_road = rated.pop("nearest")
    k_est, c_est = uncertainty.estimate(b.k_fit), uncertainty.estimate(b.c_fits["rebound"])
    zeta_near = inp.zeta if near_mass.key == "fig5" else None
    rated["nearest_across"] = nearest_across(vehicle, who, near_mass.m, near_road, k_est, c_est, r, zeta_near)
    sick = _sickness(vehicle, masses, roads)

    claim = comfort_claim({road: aw["fig5", road] for road in roads}, m_fig5, k, tested, length, r)
    paper_vehicle = dataclasses.replace(vehicle, k=r * r * paper.K, c=r * r * paper.C)
    paper_aw = {road: float(paper_vehicle.aw(paper.FIG5_MASS, road)) for road in roads}
    claim_paper = comfort_claim(
        paper_aw, paper.FIG5_MASS, paper.K, paper.SPRING_TEST_MAX_LOAD / paper.K, length, inp.motion_ratio
    )

    ride = comfort.simulate_ride(
        shock.m, vehicle.c, vehicle.k, ride_road, inp.speed, duration=RIDE_DURATION, seed=inp.seed
    )
    spectral = vehicle.aw_one(shock.m, ride_road)
    band_values, tops, change = _band_study(vehicle, shock.m, ride_road, band)
    c_comp = b.c_compression
    sensitivity, r_variant, at_r, n_changed, n_cases = _sensitivity(vehicle, masses, roads, aw, inp, k, c, c_comp)
    mr = {mass.key: float(at_r.aw(mass.m, best)) for mass in masses[:2]}

    feasibility, sag = {}, {}
    for mass in masses:
        feasibility[mass.key] = measures.feasibility(mass.m / r, k, tested, length)
        sag[mass.key] = float(measures.static_sag(mass.m / r, k))
    fn_fig5 = float(model.natural_frequency(m_fig5, vehicle.k)) / (2 * np.pi)
    return RideComfort(
        bench_files=b.files,
        bench_status=b.status,
        k_fit=k,
        c_fit=c,
        c_comp_fit=c_comp,
        speed_kmh=float(inp.speed_kmh),
        mass_per_shock=shock.m,
        m_unsprung=float(vehicle.m_u),
        k_tyre=float(vehicle.k_t),
        motion_ratio=r,
        shock_length=length,
        ms_exposure=EXPOSURE,
        tested_deflection=tested,
        m_fig5=m_fig5,
        zeta_fig5=float(inp.zeta),
        fn_fig5=fn_fig5,
        roads=roads,
        roads_named=roads_phrase(roads),
        road_best=best,
        road_worst=worst,
        ride_road=ride_road,
        f_band_lo=float(band[0]),
        f_band_hi=float(band[1]),
        wk_lo=weighting_span("k", 0.9)[0],
        wk_hi=weighting_span("k", 0.9)[1],
        wf_hi=weighting_span("f", 0.5)[1],
        masses=masses,
        sag=sag,
        feasibility=feasibility,
        **gains,
        **rated,
        **_uncertain(b, inp, vehicle, masses, roads),
        aw_best={mass.key: aw[mass.key, best] for mass in masses},
        aw_worst={mass.key: aw[mass.key, worst] for mass in masses},
        reaction_best={mass.key: rated["reaction"][mass.key, best] for mass in masses},
        reaction_worst={mass.key: rated["reaction"][mass.key, worst] for mass in masses},
        comfort_verdict=claim.verdict,
        comfort_verdict_paper=claim_paper.verdict,
        feasibility_paper=claim_paper.feasibility,
        claim=claim,
        claim_paper=claim_paper,
        aw_paper_largest=max(paper_aw.values()),
        **sick,
        vomit_worst={mass.key: sick["vomit"][mass.key, worst] for mass in masses},
        fn_fig5_band=in_band(fn_fig5),
        ride=types.MappingProxyType(ride),
        ride_duration=RIDE_DURATION,
        ride_window=RIDE_WINDOW,
        aw_time=float(ride["rms_w"]),
        aw_spectral=spectral,
        ride_gap=float(abs(ride["rms_w"] / spectral - 1)),
        band_values=band_values,
        f_band_top=tops,
        band_change={f"{what}_{model_key}": value for (what, model_key), value in change.items()},
        sensitivity=sensitivity,
        motion_ratio_variant=r_variant,
        aw_mr=mr,
        reaction_mr={key: reactions(a) for key, a in mr.items()},
        n_changed=n_changed,
        n_variant_cases=n_cases,
    )
