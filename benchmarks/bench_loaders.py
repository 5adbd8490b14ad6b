"""Benchmark of the bench-data loaders of suspension.data against pandas.read_csv alone.

Run with ``make bench`` (10^6 rows), or for the large files of the loaders' promise (10^7 rows in under
10 s and 1 GB, in every variant of the file)::

    python benchmarks/bench_loaders.py --rows 10000000 --repeat 1 --memory

It writes a valid spring test and a valid damper test of ``--rows`` rows each (1000 distinct rows,
repeated) to a temporary folder and prints, for each, the best wall time of

* ``pandas.read_csv`` alone (no validation: the floor of any loader);
* ``load_spring_test`` or ``load_damper_test`` (validation, units, checksum);

and the ratio of the two. With ``--memory`` it also loads each file, and each variant of it (see
:data:`VARIANTS`: a quoted header, every cell quoted, CRLF line ends, a byte-order mark, Excel's empty
columns after the last named one, and all of these at once), once in a fresh Python process and prints
that load's wall time, its CPU time and the process's peak resident memory (Linux's ``VmHWM``: the
package's imports included, which the column "imports" gives alone). ``--variants`` picks some.
"""

import argparse
import json
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
import pandas as pd

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from suspension.data import load_damper_test, load_spring_test

LOADERS = {"spring": load_spring_test, "damper": load_damper_test}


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


def _quoted(line):
    return ",".join(f'"{cell}"' for cell in line.split(","))


#: The variants of a file that the loaders must read as fast as a plain one (what a spreadsheet, a logger or
#: Python's csv module writes), as options of :func:`file_bytes`.
VARIANTS = {
    "plain": {},
    "quoted-header": {"quoted_header": True},
    "quoted-text": {"quoted_header": True, "quoted_text": True},  # csv.QUOTE_NONNUMERIC: the strokes in quotes
    "quoted-cells": {"quoted_header": True, "quoted_cells": True},  # csv.QUOTE_ALL
    "crlf": {"crlf": True},
    "bom": {"bom": True},
    "excel": {"empty_columns": 2},  # force_N,displacement_m,, over 0,0,,
    "all": {"bom": True, "quoted_header": True, "quoted_cells": True, "crlf": True, "empty_columns": 2},
}


def _quoted_text(line):
    return ",".join(cell if cell[-1].isdigit() else f'"{cell}"' for cell in line.split(","))


def file_bytes(
    kind, rows, bom=False, quoted_header=False, quoted_text=False, quoted_cells=False, crlf=False, empty_columns=0
):
    """The bytes of a valid ``kind`` file (``"spring"`` or ``"damper"``) of ``rows`` rows, written as the options say.

    A byte-order mark first (``bom``), the header's names in quotes (``quoted_header``), the text cells
    (``quoted_text``) or every data cell (``quoted_cells``) in quotes, CRLF line ends (``crlf``), and
    ``empty_columns`` empty columns after the last named one.
    """
    header, _, block = (spring_text if kind == "spring" else damper_text)(1000).partition("\n")
    end = "," * empty_columns + ("\r\n" if crlf else "\n")
    head = ("\ufeff" if bom else "") + (_quoted(header) if quoted_header else header) + end
    quote = _quoted if quoted_cells else _quoted_text if quoted_text else lambda line: line
    block = "".join(quote(line) + end for line in block.splitlines())
    return (head + block * (rows // 1000)).encode()


def peak_mb():
    """The peak resident memory of this process so far, in MB.

    Linux's VmHWM (in /proc/self/status) where there is one: ru_maxrss keeps, across the exec of a fresh
    process, the peak of the process that started it.
    """
    status = pathlib.Path("/proc/self/status")
    if status.exists():
        line = next(line for line in status.read_text().splitlines() if line.startswith("VmHWM:"))
        return int(line.split()[1]) / 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # kB on Linux, bytes on macOS


def child(kind, path):
    """In a fresh process: load ``path`` once; print the seconds (wall and CPU), the peak memory and that of the
    imports."""
    imports = peak_mb()
    start, cpu = time.perf_counter(), time.process_time()
    frame = LOADERS[kind](path)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    print(
        json.dumps(
            {"rows": len(frame), "seconds": seconds, "cpu_seconds": cpu, "peak_mb": peak_mb(), "imports_mb": imports}
        )
    )


def in_fresh_process(kind, path):
    """The load of ``path`` by the ``kind`` loader in a fresh Python process, as :func:`child` reports it."""
    command = [sys.executable, __file__, "--child", kind, str(path)]
    return json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=10**6, help="data rows per file (a multiple of 1000)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--memory", action="store_true", help="also one load per file and variant in a fresh process")
    parser.add_argument("--variants", nargs="+", choices=VARIANTS, default=list(VARIANTS), help="with --memory")
    parser.add_argument("--skip-floor", action="store_true", help="with --memory: only the loads in fresh processes")
    parser.add_argument("--child", nargs=2, metavar=("KIND", "PATH"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return

    if not args.skip_floor:
        with tempfile.TemporaryDirectory() as folder:
            cases = [
                ("spring", pathlib.Path(folder) / "spring.csv", spring_text),
                ("damper", pathlib.Path(folder) / "damper.csv", damper_text),
            ]
            print(f"{args.rows} data rows per file, best of {args.repeat}")
            print(
                f"{'file':8s} {'MB':>6s} {'read_csv (s)':>13s} {'loader':>17s} {'loader (s)':>11s} {'x read_csv':>11s}"
            )
            for name, path, text in cases:
                path.write_text(text(args.rows))
                loader = LOADERS[name]
                t_pandas, _ = best_of(lambda path=path: pd.read_csv(path), args.repeat)
                t_loader, frame = best_of(lambda path=path, loader=loader: loader(path), args.repeat)
                assert len(frame) == args.rows
                del frame
                size = path.stat().st_size / 1e6
                print(
                    f"{name:8s} {size:6.1f} {t_pandas:13.3f} {loader.__name__:>17s} {t_loader:11.3f} "
                    f"{t_loader / t_pandas:11.1f}"
                )
    if args.memory:
        print("one load in a fresh process:")
        print(
            f"{'file':8s} {'variant':14s} {'MB':>6s} {'loader (s)':>11s} {'CPU (s)':>8s} {'peak (MB)':>10s} "
            f"{'imports (MB)':>13s}"
        )
        for name in LOADERS:
            for variant in args.variants:
                with tempfile.TemporaryDirectory() as folder:
                    path = pathlib.Path(folder) / f"{name}.csv"
                    path.write_bytes(file_bytes(name, args.rows, **VARIANTS[variant]))
                    got = in_fresh_process(name, path)
                    assert got["rows"] == args.rows
                    print(
                        f"{name:8s} {variant:14s} {path.stat().st_size / 1e6:6.1f} {got['seconds']:11.2f} "
                        f"{got['cpu_seconds']:8.2f} {got['peak_mb']:10.0f} {got['imports_mb']:13.0f}",
                        flush=True,
                    )


if __name__ == "__main__":
    main()
