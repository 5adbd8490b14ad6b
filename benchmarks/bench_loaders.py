"""Benchmark of the bench-data loaders of suspension.data against pandas.read_csv alone.

Run with ``make bench``. It writes a valid spring test and a valid damper test of
10^6 rows each (1000 distinct rows, repeated) to a temporary folder and prints,
for each, the best wall time of

* ``pandas.read_csv`` alone (no validation: the floor of any loader);
* ``load_spring_test`` or ``load_damper_test`` (validation, units, checksum);

and the ratio of the two.
"""

import argparse
import pathlib
import sys
import tempfile
import time

import numpy as np
import pandas as pd

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from suspension.data import load_damper_test, load_spring_test


def best_of(fn, repeat):
    """Smallest wall time of ``repeat`` calls, and the last result."""
    best, out = np.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def spring_text(rows):
    """A spring test of ``rows`` rows: forces from 0 to 99.9 N, deflections of a 3065 N/m spring."""
    block = "".join(f"{f / 10:.1f},{f / 30650:.6f}\n" for f in range(1000))
    return "force_N,displacement_m\n" + block * (rows // 1000)


def damper_text(rows):
    """A damper test of ``rows`` rows: both strokes, velocities up to 0.5 m/s, c = 700 N s/m."""
    block = "".join(
        f"compression,-{v / 1000:.3f},-{0.7 * v:.1f}\nrebound,{v / 1000:.3f},{0.7 * v:.1f}\n" for v in range(1, 501)
    )
    return "stroke,velocity_m_per_s,force_N\n" + block * (rows // 1000)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=10**6, help="data rows per file (a multiple of 1000)")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as folder:
        cases = [
            ("spring", pathlib.Path(folder) / "spring.csv", spring_text(args.rows), load_spring_test),
            ("damper", pathlib.Path(folder) / "damper.csv", damper_text(args.rows), load_damper_test),
        ]
        print(f"{args.rows} data rows per file, best of {args.repeat}")
        print(f"{'file':8s} {'MB':>6s} {'read_csv (s)':>13s} {'loader':>17s} {'loader (s)':>11s} {'x read_csv':>11s}")
        for name, path, text, loader in cases:
            path.write_text(text)
            t_pandas, _ = best_of(lambda path=path: pd.read_csv(path), args.repeat)
            t_loader, frame = best_of(lambda path=path, loader=loader: loader(path), args.repeat)
            assert len(frame) == args.rows
            size = path.stat().st_size / 1e6
            print(
                f"{name:8s} {size:6.1f} {t_pandas:13.3f} {loader.__name__:>17s} {t_loader:11.3f} "
                f"{t_loader / t_pandas:11.1f}"
            )


if __name__ == "__main__":
    main()
