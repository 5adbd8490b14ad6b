"""Write the reconstructed bench data, data/spring_test.csv and data/damper_test.csv.

THESE ARE NOT THE PAPER'S MEASUREMENTS. Rusianto (2023) publishes only the
fitted slopes, k = 3065 N/m and c = 700 N s/m (rebound). This script makes a
data set consistent with them, from the assumptions stated below, with a fixed
seed so that it is reproducible byte for byte. Because the generator uses the
paper's slopes, recovering them from these files checks the fitting method and
the code, not the paper's bench.

Usage::

    python data/generate.py            # writes the CSVs next to this script, unless they exist
    python data/generate.py --out DIR  # somewhere else
    python data/generate.py --force    # overwrite existing files

Each file is written to a temporary file and renamed into place, so an
interrupted run leaves either the old file or the new one, never half of one.
"""

import argparse
import os
import pathlib
import sys
import tempfile

import numpy as np

SEED = 2023

# --- spring load test (paper, section 2: load from 0 to 300 N, displacement recorded) ---------------
SPRING_RATE = 3065.0  # N/m, the paper's fitted slope (Figure 2)
SPRING_LOADS = np.arange(0.0, 300.0 + 1, 25.0)  # N, 13 load steps of 25 N
SPRING_FORCE_SD = 0.5  # N, scatter of the applied load about its nominal value
SPRING_FORCE_RESOLUTION = 1.0  # N, a bench scale reads to about 1 N
SPRING_DISPLACEMENT_SD = 0.05e-3  # m, seating and friction of the fixture
SPRING_DISPLACEMENT_RESOLUTION = 0.01e-3  # m, a dial gauge reads to 0.01 mm

# --- absorber test (paper, section 2: compression from F = -400 N, then rebound) ---------------------
REBOUND_COEFFICIENT = 700.0  # N s/m, the paper's fitted slope of the rebound stroke (Figure 3)
# Compression damping from the rebound:compression ratio of a KYB damper tested to SNI 09-0885-1989:
# 3964.75 N s/m rebound against 1899.81 N s/m compression (bench-data.md).
ASYMMETRY = 3964.75 / 1899.81
COMPRESSION_COEFFICIENT = REBOUND_COEFFICIENT / ASYMMETRY  # N s/m, about 335
PISTON_SPEEDS = np.round(np.arange(0.1, 1.2 + 1e-9, 0.1), 10)  # m/s, one crank speed per point, both strokes
FRICTION = 15.0  # N, seal friction, below the 55 N at low speed allowed by a damper specification
DAMPER_FORCE_SD = 3.0  # N, load-cell scatter
DAMPER_FORCE_RESOLUTION = 1.0  # N
DAMPER_VELOCITY_SD = 0.002  # m/s, scatter of the peak piston speed
DAMPER_VELOCITY_RESOLUTION = 0.001  # m/s

HEADER_SPRING = "force_N,displacement_m"
HEADER_DAMPER = "stroke,velocity_m_per_s,force_N"


def _quantize(values, step):
    return np.round(values / step) * step


def spring_rows(rng):
    """Rows (force_N, displacement_m) of the spring test."""
    applied = SPRING_LOADS + rng.normal(0.0, SPRING_FORCE_SD, SPRING_LOADS.size)
    applied[0] = 0.0  # no load is exactly no load
    displacement = applied / SPRING_RATE + rng.normal(0.0, SPRING_DISPLACEMENT_SD, SPRING_LOADS.size)
    displacement[0] = 0.0  # the gauge is zeroed at no load
    force = _quantize(applied, SPRING_FORCE_RESOLUTION)
    displacement = _quantize(np.maximum(displacement, 0.0), SPRING_DISPLACEMENT_RESOLUTION)
    return [f"{f:.0f},{x:.5f}" for f, x in zip(force, displacement, strict=True)]


def damper_rows(rng):
    """Rows (stroke, velocity_m_per_s, force_N): compression first (negative), then rebound."""
    rows = []
    for stroke, sign, coefficient in (
        ("compression", -1.0, COMPRESSION_COEFFICIENT),
        ("rebound", 1.0, REBOUND_COEFFICIENT),
    ):
        speed = PISTON_SPEEDS + rng.normal(0.0, DAMPER_VELOCITY_SD, PISTON_SPEEDS.size)
        force = coefficient * speed + FRICTION + rng.normal(0.0, DAMPER_FORCE_SD, PISTON_SPEEDS.size)
        speed = _quantize(speed, DAMPER_VELOCITY_RESOLUTION)
        force = _quantize(force, DAMPER_FORCE_RESOLUTION)
        rows += [f"{stroke},{sign * v:.3f},{sign * f:.0f}" for v, f in zip(speed, force, strict=True)]
    return rows


def tables(seed=SEED):
    """The two files' contents, as {file name: text}."""
    rng = np.random.default_rng(seed)
    spring = "\n".join([HEADER_SPRING, *spring_rows(rng)]) + "\n"
    damper = "\n".join([HEADER_DAMPER, *damper_rows(rng)]) + "\n"
    return {"spring_test.csv": spring, "damper_test.csv": damper}


def write(out, force=False, seed=SEED):
    """Write the CSVs into ``out``; refuse to overwrite unless ``force``. Returns the paths written."""
    out = pathlib.Path(out)
    contents = tables(seed)
    existing = [out / name for name in contents if (out / name).exists()]
    if existing and not force:
        names = ", ".join(str(p) for p in existing)
        raise FileExistsError(f"{names} already exist(s); committed data are not overwritten (use --force)")
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in contents.items():
        fd, tmp = tempfile.mkstemp(dir=out, prefix=f".{name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
                fh.write(text)
            os.replace(tmp, out / name)
        except BaseException:
            os.unlink(tmp)
            raise
        written.append(out / name)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description="Write the reconstructed bench data (not the paper's measurements).")
    parser.add_argument("--out", default=pathlib.Path(__file__).resolve().parent, help="output folder")
    parser.add_argument("--force", action="store_true", help="overwrite existing CSVs")
    parser.add_argument("--seed", type=int, default=SEED)
    args = parser.parse_args(argv)
    try:
        for path in write(args.out, force=args.force, seed=args.seed):
            print(f"wrote {path}")
    except FileExistsError as err:
        print(f"generate.py: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
