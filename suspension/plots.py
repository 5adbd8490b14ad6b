"""The figures of the book, as functions of named data.

Each function returns a :class:`matplotlib.figure.Figure` and draws nothing
but what it is given (data frames, fits, parameters), so a notebook cell makes
each figure from named inputs and the tests can read back what was plotted.
"""

import matplotlib as mpl
import numpy as np
from matplotlib.figure import Figure

from . import model

__all__ = [
    "STYLE",
    "bilinear_figure",
    "damper_figure",
    "envelope_figure",
    "response_figure",
    "quarter_car_gain_figure",
    "ride_figure",
    "sag_frequency_figure",
    "schematic_figure",
    "spring_figure",
    "transmissibility_figure",
]

#: rcParams used by every figure: fixed size and fonts so that the output is stable.
STYLE = {
    "figure.figsize": (7.0, 5.2),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "svg.hashsalt": "suspension",
}

_STROKE_COLOURS = {"rebound": "tab:blue", "compression": "tab:orange"}


def _two_panels():
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained")
        main, resid = fig.subplots(2, 1, sharex=True, height_ratios=(3, 1))
    return fig, main, resid


def spring_figure(spring_test, fit, source="data/spring_test.csv", paper_k=None):
    """Figure 2: load against deflection of the spring test, with the least-squares line.

    Parameters
    ----------
    spring_test : pandas.DataFrame
        From :func:`suspension.data.load_spring_test`.
    fit : suspension.fit.LineFit
        From :func:`suspension.fit.spring_rate`.
    source : str
        Name of the data, shown in the legend as it is given.
    paper_k : float, optional
        The paper's printed spring rate (N/m): if given, the line ``F = paper_k x`` is drawn
        dashed, for comparison.

    Returns
    -------
    matplotlib.figure.Figure
        Top: the data and the line; bottom: the residuals.
    """
    fig, main, resid = _two_panels()
    x_mm = spring_test["displacement_m"].to_numpy() * 1e3
    force = spring_test["force_N"].to_numpy()
    line = np.array([0.0, x_mm.max() * 1.02])
    lo, hi = fit.slope_ci
    main.plot(x_mm, force, "o", color="black", label=source)
    main.plot(
        line,
        fit.slope * line / 1e3 + fit.intercept,
        "-",
        color="tab:red",
        label=f"least squares: k = {fit.slope:.1f} N/m (95 % CI {lo:.1f} to {hi:.1f})",
    )
    if paper_k is not None:
        main.plot(line, paper_k * line / 1e3, "--", color="grey", label=f"the paper's printed k = {paper_k:g} N/m")
    main.set_ylabel("load F (N)")
    main.set_title("Spring load test: load against deflection")
    main.legend(loc="upper left")
    resid.axhline(0, color="tab:red", lw=1)
    resid.plot(x_mm, fit.residuals, "o", color="black")
    resid.set_xlabel("deflection x (mm)")
    resid.set_ylabel("residual (N)")
    return fig


def damper_figure(damper_test, fits, source="data/damper_test.csv", paper_c=None):
    """Figure 3: damper force against piston velocity, both strokes, each with its line.

    Parameters
    ----------
    damper_test : pandas.DataFrame
        From :func:`suspension.data.load_damper_test`.
    fits : dict of str to suspension.fit.LineFit
        From :func:`suspension.fit.damping_coefficients`.
    source : str
        Name of the data, shown in the legend as it is given.
    paper_c : float, optional
        The paper's printed rebound coefficient (N s/m): if given, ``F = paper_c v`` is drawn
        dashed over the rebound speeds, for comparison.

    Returns
    -------
    matplotlib.figure.Figure
        Top: the data and the lines; bottom: the residuals of each stroke.
    """
    fig, main, resid = _two_panels()
    for stroke, fit in fits.items():
        rows = damper_test[damper_test["stroke"] == stroke]
        v, f = rows["velocity_m_per_s"].to_numpy(), rows["force_N"].to_numpy()
        colour = _STROKE_COLOURS[stroke]
        span = np.array([0.0, v[np.argmax(np.abs(v))] * 1.03])
        main.plot(v, f, "o", color=colour, label=f"{stroke} ({source})")
        main.plot(
            span,
            fit.slope * span + fit.intercept,
            "-",
            color=colour,
            label=f"{stroke}: c = {fit.slope:.1f} N s/m (95 % CI {fit.slope_ci[0]:.1f} to {fit.slope_ci[1]:.1f})",
        )
        resid.plot(v, fit.residuals, "o", color=colour)
        if stroke == "rebound" and paper_c is not None:
            main.plot(span, paper_c * span, "--", color="grey", label=f"the paper's printed c = {paper_c:g} N s/m")
    main.axhline(0, color="grey", lw=0.8)
    main.axvline(0, color="grey", lw=0.8)
    main.set_ylabel("damper force F (N)")
    main.set_title("Absorber test: force against velocity (compression negative)")
    main.legend(loc="upper left", fontsize=8)
    resid.axhline(0, color="grey", lw=1)
    resid.set_xlabel("piston velocity v (m/s)")
    resid.set_ylabel("residual (N)")
    return fig


def response_figure(t, curves, title, reference=None):
    """x(t) of the free vibration for several parameter sets (Figure 4).

    Parameters
    ----------
    t : ndarray
        Times (s).
    curves : sequence of dict
        Each with keys ``m``, ``c``, ``k``, ``x0``, ``v0`` and optionally ``label`` (no
        legend entry without it), ``style`` (a matplotlib format string) and ``color``.
    title : str
    reference : dict, optional
        A parameter set (keys as in ``curves``); if given, a lower panel shows
        each curve's difference from it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(7.0, 5.6 if reference else 4.2))
        if reference:
            ax, diff = fig.subplots(2, 1, sharex=True, height_ratios=(2, 1))
        else:
            ax, diff = fig.subplots(), None
    if reference:
        x_ref = model.free_response(t, reference["m"], reference["c"], reference["k"], reference["x0"], reference["v0"])
    for curve in curves:
        x = model.free_response(t, curve["m"], curve["c"], curve["k"], curve["x0"], curve["v0"])
        style, colour = curve.get("style", "-"), curve.get("color")
        ax.plot(t, x * 1e3, style, color=colour, label=curve.get("label"))
        if diff is not None:
            diff.plot(t, (x - x_ref) * 1e3, style, color=colour)
    ax.axhline(0, color="grey", lw=0.8)
    ax.set_ylabel("displacement x (mm)")
    ax.set_title(title)
    ax.legend()
    bottom = ax
    if diff is not None:
        diff.axhline(0, color="grey", lw=0.8)
        diff.set_ylabel("x - x_critical (mm)")
        bottom = diff
    bottom.set_xlabel("time t (s)")
    return fig


def envelope_figure(t, m, c, k, x0, v0, label, title, extra=()):
    """x(t) with its exponential decay envelope (Figure 5).

    Parameters
    ----------
    t : ndarray
        Times (s).
    m, c, k, x0, v0 : float
        The parameter set whose envelope is drawn.
    label : str
        Legend entry of that response.
    title : str
    extra : sequence of dict
        Further responses, as in :func:`response_figure`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = response_figure(t, [dict(m=m, c=c, k=k, x0=x0, v0=v0, label=label, color="tab:blue"), *extra], title)
    fig.axes[0].set_xlabel("time t (s)")
    ax = fig.axes[0]
    env = model.decay_envelope(t, m, c, k, x0, v0) * 1e3
    ax.plot(t, env, "--", color="tab:red", lw=1, label=r"envelope $\pm R\,e^{-ct/2m}$")
    ax.plot(t, -env, "--", color="tab:red", lw=1)
    ax.legend()
    return fig


def schematic_figure():
    """Figure 1: the mass-spring-damper model of the suspension, drawn as a sketch.

    Returns
    -------
    matplotlib.figure.Figure
        The mass ``m`` on a spring ``k`` and a viscous damper ``c`` in
        parallel, with the displacement ``x`` measured upward from static
        equilibrium.
    """
    from matplotlib.patches import FancyArrowPatch, Rectangle

    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(4.2, 3.6))
        ax = fig.subplots()
    ax.set_axis_off()
    ax.set_aspect("equal")
    ax.set_xlim(-0.2, 4.2)
    ax.set_ylim(-0.5, 4.0)
    # ground with hatching
    ax.plot([0.2, 3.8], [0, 0], color="black", lw=1.5)
    for xh in np.linspace(0.3, 3.8, 15):
        ax.plot([xh - 0.2, xh], [-0.25, 0], color="black", lw=0.8)
    # mass
    ax.add_patch(Rectangle((0.6, 2.4), 2.8, 1.0, facecolor="#dde6f0", edgecolor="black", lw=1.5))
    ax.text(2.0, 2.9, "m", ha="center", va="center", fontsize=16, style="italic")
    # spring: zigzag from y = 0 to y = 2.4 at x = 1.2
    ys = np.linspace(0.35, 2.05, 13)
    xs = 1.2 + 0.22 * np.array([0, *[(-1) ** i for i in range(11)], 0])
    ax.plot([1.2, 1.2], [0, 0.35], color="black", lw=1.3)
    ax.plot(xs, ys, color="black", lw=1.3)
    ax.plot([1.2, 1.2], [2.05, 2.4], color="black", lw=1.3)
    ax.text(0.7, 1.2, "k", ha="center", va="center", fontsize=15, style="italic")
    # damper: cylinder and piston at x = 2.8
    ax.plot([2.8, 2.8], [0, 0.6], color="black", lw=1.3)
    ax.plot([2.5, 2.5, 3.1, 3.1], [1.6, 0.6, 0.6, 1.6], color="black", lw=1.3)
    ax.plot([2.58, 3.02], [1.25, 1.25], color="black", lw=2.5)
    ax.plot([2.8, 2.8], [1.25, 2.4], color="black", lw=1.3)
    ax.text(3.45, 1.1, "c", ha="center", va="center", fontsize=15, style="italic")
    # displacement arrow
    ax.add_patch(FancyArrowPatch((3.8, 2.9), (3.8, 3.8), arrowstyle="-|>", mutation_scale=14, color="black"))
    ax.plot([3.55, 4.05], [2.9, 2.9], color="black", lw=0.8, ls=":")
    ax.text(4.0, 3.45, "x(t)", ha="left", va="center", fontsize=12, style="italic")
    return fig


def bilinear_figure(t, cases):
    """The bilinear damper against the paper's single coefficient, one panel per mass.

    Parameters
    ----------
    t : ndarray
        Times (s).
    cases : sequence of dict
        Each with ``title`` and the curves ``linear`` and ``bilinear``, arrays of x(t) in m.

    Returns
    -------
    matplotlib.figure.Figure
    """
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(7.0, 2.4 * len(cases)))
        axes = fig.subplots(len(cases), 1, sharex=True, squeeze=False)[:, 0]
    for ax, case in zip(axes, cases, strict=True):
        ax.plot(t, case["linear"] * 1e3, "-", color="tab:blue", label="one coefficient (the paper's model)")
        ax.plot(t, case["bilinear"] * 1e3, "--", color="tab:red", label="rebound and compression coefficients")
        ax.axhline(0, color="grey", lw=0.8)
        ax.set_title(case["title"], fontsize=10)
        ax.set_ylabel("x (mm)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time t (s)")
    return fig


def sag_frequency_figure(masses, sag, tested, fn, marks):
    """Static sag and natural frequency against the mass, with the tested range and two frequency bands.

    Parameters
    ----------
    masses : ndarray
        Masses (kg) of the curves.
    sag, fn : ndarray
        Static sag (m) and natural frequency (Hz) at those masses.
    tested : float
        Largest deflection of the spring test (m).
    marks : sequence of (str, float, float, float)
        Labelled points: name, mass (kg), sag (m), natural frequency (Hz).

    Returns
    -------
    matplotlib.figure.Figure
    """
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(7.0, 5.4))
        top, bottom = fig.subplots(2, 1, sharex=True)
    top.loglog(masses, sag * 1e3, color="black")
    top.axhspan(0, tested * 1e3, color="tab:green", alpha=0.15, label="deflection range of the spring test")
    bottom.semilogx(masses, fn, color="black")
    bottom.axhspan(0.1, 0.5, color="tab:red", alpha=0.15, label="0.1-0.5 Hz: motion sickness (ISO 2631-1)")
    bottom.axhspan(1.0, 1.5, color="tab:green", alpha=0.15, label="1-1.5 Hz: passenger cars (Gillespie 1992)")
    for i, (name, m, s, f) in enumerate(marks):
        top.plot(m, s * 1e3, "o", color="tab:blue")
        offset = (6, -12) if i % 2 == 0 else (-10, 8)  # alternate, so that neighbours do not overlap
        top.annotate(name, (m, s * 1e3), textcoords="offset points", xytext=offset, fontsize=8)
        bottom.plot(m, f, "o", color="tab:blue")
    top.set_ylabel("static sag m g / k (mm)")
    top.set_ylim(sag.min() * 1e3 / 2, sag.max() * 1e3 * 2)
    top.legend(loc="upper left", fontsize=8)
    bottom.set_ylabel("natural frequency (Hz)")
    bottom.set_xlabel("mass m (kg)")
    bottom.set_ylim(0, max(2.0, float(fn.max()) * 1.05))
    bottom.legend(loc="upper right", fontsize=8)
    return fig


def transmissibility_figure(f, curves, r, zeta_curves):
    """Transmissibility against frequency for given masses, and against r for given damping ratios.

    Parameters
    ----------
    f : ndarray
        Frequencies (Hz).
    curves : sequence of (str, ndarray, float, float)
        Label, T(f), resonance frequency (Hz) and peak T.
    r : ndarray
        Frequency ratios.
    zeta_curves : sequence of (float, ndarray)
        Damping ratio and T(r).

    Returns
    -------
    matplotlib.figure.Figure
    """
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(7.0, 6.0))
        top, bottom = fig.subplots(2, 1)
    for label, tf, fp, tp in curves:
        (line,) = top.loglog(f, tf, label=label)
        top.plot(fp, tp, "o", color=line.get_color())
    top.axhline(1, color="grey", lw=0.8)
    top.set_xlabel("road excitation frequency f (Hz)")
    top.set_ylabel("transmissibility |X/Y|")
    top.legend(fontsize=8)
    for zeta, tr in zeta_curves:
        bottom.semilogy(r, tr, label=rf"$\zeta$ = {zeta:g}")
    bottom.axvline(np.sqrt(2), color="grey", lw=0.8, ls=":")
    bottom.set_xlabel(r"frequency ratio r = $\omega/\omega_n$")
    bottom.set_ylabel("transmissibility |X/Y|")
    bottom.legend(fontsize=8)
    return fig


def ride_figure(ride, title):
    """A ride over a random road: road elevation, and body acceleration unweighted and weighted.

    Parameters
    ----------
    ride : dict
        From :func:`suspension.comfort.simulate_ride`.
    title : str

    Returns
    -------
    matplotlib.figure.Figure
    """
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(7.0, 4.8))
        top, bottom = fig.subplots(2, 1, sharex=True)
    t = ride["t"]
    top.plot(t, ride["road"] * 1e3, color="grey", lw=0.8, label="road elevation")
    top.plot(t, ride["x"] * 1e3, color="tab:blue", lw=1, label="body displacement")
    top.set_ylabel("mm")
    top.set_title(title, fontsize=10)
    top.legend(fontsize=8)
    bottom.plot(t, ride["acc"], color="grey", lw=0.6, label=f"body acceleration (r.m.s. {ride['rms']:.3f} m/s²)")
    bottom.plot(t, ride["acc_w"], color="tab:red", lw=0.6, label=f"W_k weighted (r.m.s. {ride['rms_w']:.3f} m/s²)")
    bottom.set_ylabel("m/s²")
    bottom.set_xlabel("time t (s)")
    bottom.legend(fontsize=8)
    return fig


def quarter_car_gain_figure(f, one_mass, quarter, hop, band, title, parting=None):
    """Body-acceleration gain of the one-mass model and of the quarter car against frequency.

    Parameters
    ----------
    f : ndarray
        Frequencies (Hz) of the curves, positive and increasing.
    one_mass, quarter : ndarray
        Body acceleration per unit road displacement ((m/s^2)/m) at ``f``: of the one-mass model
        (:func:`suspension.forced.acceleration_gain`) and of the quarter car
        (:func:`suspension.quarter_car.body_acceleration_gain`).
    hop : float
        Wheel-hop frequency (Hz), marked by a vertical line
        (:func:`suspension.quarter_car.wheel_hop_frequency`).
    band : tuple of float
        Lowest and highest frequency (Hz) of the road band at the speed, shaded.
    title : str
        Title of the top panel, shown as it is given.
    parting : float, optional
        A frequency (Hz) from which the two curves differ (such as by 10 %), marked if given.

    Returns
    -------
    matplotlib.figure.Figure
        Top: the two gains (log-log); bottom: the quarter car's gain over the one-mass gain.
    """
    with mpl.rc_context(STYLE):
        fig = Figure(layout="constrained", figsize=(7.0, 5.4))
        top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=(3, 2))
    for ax in (top, bottom):
        ax.axvspan(*band, color="tab:green", alpha=0.1, label="road band (ISO 8608) at this speed")
        ax.axvline(hop, color="tab:red", lw=0.9, ls="--", label=f"wheel hop, {hop:.1f} Hz")
        if parting is not None:
            ax.axvline(parting, color="grey", lw=0.9, ls=":", label=f"the curves part, {parting:.2g} Hz")
    top.loglog(f, one_mass, color="black", label="one mass (the paper's model)")
    top.loglog(f, quarter, color="tab:blue", label="quarter car")
    top.set_ylabel("body acceleration / road\n((m/s²)/m)")
    top.set_title(title, fontsize=10)
    top.legend(fontsize=8)
    bottom.semilogx(f, quarter / one_mass, color="tab:blue")
    bottom.axhline(1.0, color="black", lw=0.8)
    bottom.set_yscale("log")
    bottom.set_ylabel("quarter car / one mass")
    bottom.set_xlabel("frequency f (Hz)")
    return fig
