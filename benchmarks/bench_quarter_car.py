"""Benchmark of suspension.quarter_car.weighted_rms against a loop over scipy.signal.freqs.

Run with ``python benchmarks/bench_quarter_car.py``. On 1000 parameter sets x 10^5 frequencies it
times

* ``quarter_car.weighted_rms``, the W_k-weighted r.m.s. body acceleration over an ISO 8608 class B
  road at 50 km/h, vectorised over the sets (with one thread, and with ``--workers`` threads);
* a loop that, one set at a time, builds the state space of the two equations of motion, turns it
  into a transfer function (``scipy.signal.ss2tf``), evaluates it on the same frequencies with
  ``scipy.signal.freqs`` and sums the same quadrature; timed on a sample of sets and scaled to all;

and prints the worst relative difference of the two a_w on the sampled sets. The target: under 1 s
for the vectorised a_w on 2 cores.
"""

import argparse
import os
import pathlib
import sys
import time
import warnings

import numpy as np
from scipy import signal

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from suspension import comfort, quarter_car

ROAD, SPEED = "B", 50 / 3.6


def best_of(fn, repeat):
    """Smallest wall time of ``repeat`` calls, and the last result."""
    best, out = np.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def parameter_sets(count, seed=0):
    """Random sets around a motorcycle rear corner per shock: m_s, m_u, k_s, c_s, k_t as (count, 1)."""
    rng = np.random.default_rng(seed)
    m_s = rng.uniform(40.0, 400.0, count)
    m_u = rng.uniform(5.0, 20.0, count)
    k_s = rng.uniform(3e3, 40e3, count)
    zeta = rng.uniform(0.1, 0.6, count)
    c_s = 2 * zeta * np.sqrt(k_s * m_s)
    k_t = rng.uniform(60e3, 120e3, count)
    return [a[:, None] for a in (m_s, m_u, k_s, c_s, k_t)]


def by_freqs(params, f, g):
    """a_w of one set from the transfer function of its state space, scipy.signal.freqs."""
    m_s, m_u, k_s, c_s, k_t = params
    a = [
        [0.0, 1.0, 0.0, 0.0],
        [-k_s / m_s, -c_s / m_s, k_s / m_s, c_s / m_s],
        [0.0, 0.0, 0.0, 1.0],
        [k_s / m_u, c_s / m_u, -(k_s + k_t) / m_u, -c_s / m_u],
    ]
    with warnings.catch_warnings():  # ss2tf leaves rounding-level leading numerator terms
        warnings.simplefilter("ignore", signal.BadCoefficients)
        num, den = signal.ss2tf(a, [[0.0], [0.0], [0.0], [k_t / m_u]], [a[1]], [[0.0]])  # output: body acc.
        _, h = signal.freqs(num[0], den, worN=2 * np.pi * f)
    return np.sqrt(np.sum(g * np.abs(h) ** 2))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", type=int, default=1000)
    parser.add_argument("--points", type=int, default=100_000)
    parser.add_argument("--sample", type=int, default=20, help="parameter sets for the loop over freqs")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()

    params = parameter_sets(args.sets)
    t_one, a_one = best_of(lambda: quarter_car.weighted_rms(*params, ROAD, SPEED, "k", args.points), args.repeat)
    t_par, a_par = best_of(
        lambda: quarter_car.weighted_rms(*params, ROAD, SPEED, "k", args.points, workers=args.workers), args.repeat
    )
    assert np.array_equal(a_one, a_par)

    # the same grid and weights for the loop: frequencies uniform in ln f, the trapezoid rule in ln f
    lo, hi = comfort.road_band(SPEED)
    f = np.exp(np.linspace(np.log(lo), np.log(hi), args.points))
    f[0], f[-1] = lo, hi
    h = np.full(args.points, np.log(hi / lo) / (args.points - 1))
    h[[0, -1]] /= 2
    g = h * f * comfort.wk_weighting(f) ** 2 * comfort.road_psd(f / SPEED, ROAD) / SPEED

    pick = np.linspace(0, args.sets - 1, args.sample).astype(int)
    sets = [tuple(float(p[i, 0]) for p in params) for i in pick]
    t_loop, loop = best_of(lambda: [by_freqs(s, f, g) for s in sets], 1)
    t_loop *= args.sets / args.sample
    worst = max(abs(a / float(a_one[i, 0]) - 1) for i, a in zip(pick, loop, strict=True))

    print(f"{args.sets} parameter sets x {args.points} frequencies, W_k, ISO 8608 class {ROAD}, {SPEED * 3.6:g} km/h")
    print(f"(loop over scipy.signal.freqs: {args.sample} sets, scaled; {os.cpu_count()} cores)")
    print(f"{'method':46s} {'time (s)':>10s} {'x fastest':>10s}")
    rows = [
        ("quarter_car.weighted_rms, 1 thread", t_one),
        (f"quarter_car.weighted_rms, workers={args.workers}", t_par),
        ("loop: ss2tf + scipy.signal.freqs per set", t_loop),
    ]
    fastest = min(t for _, t in rows)
    for name, sec in rows:
        print(f"{name:46s} {sec:10.3f} {sec / fastest:10.1f}")
    print(f"a_w from {float(a_one.min()):.3f} to {float(a_one.max()):.3f} m/s^2")
    print(f"worst relative difference, vectorised vs freqs loop (sampled sets): {worst:.2e}")
    verdict = "met" if min(t_one, t_par) < 1.0 else "NOT met"
    print(f"target, under 1 s for the vectorised a_w: {verdict}")


if __name__ == "__main__":
    main()
