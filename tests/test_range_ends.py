"""Every chapter finishes at the ends of the input ranges and of the fits' limits (issue 25).

An adversarial run found absurd settings and bench data that hung or crashed chapters; the inputs now refuse
them (``tests/test_inputs.py``, ``tests/test_robust_fits.py``). What they accept must be computable: here the
chapters that read the settings run with every numeric setting at its lower end, then at its upper end, and the
asymmetric damper (the chapter that hung inside the plausible ranges) at the four corners of the fits' limits.
A chapter that hangs fails by the timeout; one that raises fails with its traceback; a warning fails too
(``filterwarnings = error``). Slow (a few minutes on a loaded machine): ``make test`` runs it, ``make check``
does not (``tests/mutation.py``, ``FAST_TIER_EXCLUDES``).
"""

import importlib
import math
import pathlib

import numpy as np
import pandas as pd
import pytest

from suspension import data, inputs

ROOT = pathlib.Path(__file__).resolve().parents[1]
#: The chapters whose results read a numeric setting.
CHAPTERS = (
    "free_response",
    "asymmetric_damper",
    "plausibility",
    "forced_response",
    "claims",
    "errata",
    "ride_comfort",
    "scenario",
)
RANGES = inputs.RANGES


def _end(name, which):
    allowed = RANGES[name]
    value = allowed.low if which == "low" else allowed.high
    return str(int(value)) if allowed.integer else repr(float(value))


def _settings(which):
    """Every numeric setting at one end of its range, but for those the scenario's sprung mass per shock (which
    must itself lie in 1 to 1000 kg), the spring test (98 mm: the shock must be longer) and the damping ratio of
    Figure 5 (its mass too: 0.01 gives 397,000 kg with the committed fits, from 0.2 on it is 1000 kg or less) hold
    elsewhere."""
    from suspension.chapters import bench

    names = ("zeta", "x0", "v0", "tyre_stiffness", "motion_ratio", "speed_kmh", "seed", "rider_mass")
    environ = {f"SUSPENSION_{name.upper()}": _end(name, which) for name in names}
    fitted = bench.bench(inputs.current({}))
    low, high = bench.zeta_range(fitted.k, fitted.c)
    environ["SUSPENSION_ZETA"] = repr(low if which == "low" else high)
    if which == "low":
        # 20 kg x 0.1 - 1 kg on one shock: 1 kg, the lower end of the masses' range
        scenario = {"MACHINE_MASS": "20", "REAR_SHARE": "0.1", "UNSPRUNG_MASS": "1", "REAR_SHOCKS": "1"}
        masses, roads = _end("masses", "low"), "A"
    else:
        # (1000 + 300) kg - 100 kg on four shocks: 300 kg each; ten masses up to 1000 kg; all eight roads
        scenario = {"MACHINE_MASS": "1000", "REAR_SHARE": "1", "UNSPRUNG_MASS": "100", "REAR_SHOCKS": "4"}
        masses = ",".join(str(m) for m in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000))
        roads = "A,B,C,D,E,F,G,H"
    environ.update({f"SUSPENSION_{key}": value for key, value in scenario.items()})
    environ.update({"SUSPENSION_MASSES": masses, "SUSPENSION_ROADS": roads, "SUSPENSION_SHOCK_LENGTH": "3"})
    return environ


def test_the_settings_at_the_ends_are_what_they_say():
    low, high = inputs.current(_settings("low")), inputs.current(_settings("high"))
    assert (low.speed_kmh, low.x0, low.v0, low.zeta, low.mass_per_shock) == (1.0, 1e-6, -10.0, 0.2, 1.0)
    assert high.zeta == 0.99
    assert (high.speed_kmh, high.x0, high.tyre_stiffness, high.seed, len(high.masses)) == (
        400.0,
        1.0,
        1e7,
        2**32 - 1,
        10,
    )
    assert high.mass_per_shock == 300.0 and high.motion_ratio == 2.0 and low.motion_ratio == 0.1


@pytest.mark.timeout(600)
@pytest.mark.parametrize("which", ["low", "high"])
@pytest.mark.parametrize("chapter", CHAPTERS)
def test_a_chapter_finishes_with_every_setting_at_an_end_of_its_range(chapter, which):
    """Fails if a chapter hangs or raises at the ends: then the range is too wide, or the chapter needs a fix."""
    module = importlib.import_module(f"suspension.chapters.{chapter}")
    result = module.results(inputs.current(_settings(which)))
    assert result is not None


def _scaled(source, path, column, target, groups, largest=None):
    """The committed file with the forces of each group of rows scaled so that its slope is ``target``; with
    ``largest``, the x of each group first scaled so that its largest magnitude is ``largest`` (the loaders refuse a
    force over 1 MN, so that a steep slope needs small x)."""
    frame = pd.read_csv(source)
    frame["force_N"] = frame["force_N"].astype(float)
    frame[column] = frame[column].astype(float)
    for rows in groups(frame):
        if largest is not None:
            frame.loc[rows, column] *= largest / frame.loc[rows, column].abs().max()
        slope = np.polyfit(frame.loc[rows, column], frame.loc[rows, "force_N"], 1)[0]
        frame.loc[rows, "force_N"] *= target / slope
    frame.to_csv(path, index=False, float_format="%.17g")
    return path


def _strokes(frame):
    return [frame["stroke"] == stroke for stroke in ("rebound", "compression")]


@pytest.mark.timeout(600)
@pytest.mark.parametrize("k", [data.SPRING_RATE_LIMITS[0] * 1.01, data.SPRING_RATE_LIMITS[1] * 0.99])
@pytest.mark.parametrize("c", [data.DAMPING_LIMITS[0] * 1.01, data.DAMPING_LIMITS[1] * 0.99])
def test_the_asymmetric_damper_finishes_at_the_corners_of_the_fits_limits(tmp_path, monkeypatch, k, c):
    """The committed files scaled to each corner (both strokes to c), their intercepts, read as friction, scaled
    with them; with the heaviest mass, the damping ratios reach 1e-10 and 1e5. Fails if the chapter's span, grid or
    stiff integration loses its bound (suspension.chapters.asymmetric_damper, suspension.damper.STIFF_ZETA).

    At these corners no damping ratio gives Figure 5 a mass of 1 to 1000 kg, and the chapter refuses the files
    (suspension.chapters.bench.fig5_mass); the check is lifted here, so that the integration is still tried at
    damping ratios far beyond those that the inputs now let through."""
    from suspension.chapters import asymmetric_damper

    from . import lift_fig5_mass_check

    # At the high corners, deflections of 1 mm and speeds of 5 mm/s (the loaders' smallest are 1 mm and 1 mm/s) keep
    # the forces under the loaders' 1 MN (suspension.data.MAX_FORCE).
    spring = _scaled(
        ROOT / "data" / "spring_test.csv",
        tmp_path / "spring.csv",
        "displacement_m",
        k,
        lambda f: [f.index],
        largest=1.001e-3 if k > data.SPRING_RATE_RANGE[1] else None,
    )
    damper = _scaled(
        ROOT / "data" / "damper_test.csv",
        tmp_path / "damper.csv",
        "velocity_m_per_s",
        c,
        _strokes,
        largest=5e-3 if c > data.DAMPING_RANGE[1] else None,
    )
    environ = {"SUSPENSION_SPRING_CSV": str(spring), "SUSPENSION_DAMPER_CSV": str(damper), "SUSPENSION_MASSES": "1000"}
    with pytest.raises(inputs.InputError, match=r"no damping ratio in .* gives such a mass"):
        asymmetric_damper.results(inputs.current(environ))
    lift_fig5_mass_check(monkeypatch)
    r = asymmetric_damper.results(inputs.current(environ))
    assert r.k_fit == pytest.approx(k, rel=1e-9) and r.c_fit == pytest.approx(c, rel=1e-9)
    assert len(r.t) <= asymmetric_damper.MOST_POINTS and math.isfinite(r.response_span)
