"""Benchmark of suspension.model.free_response against other ways to get x(t).

Run with ``make bench``. On 1000 parameter sets x 10,000 time points it times

* ``free_response`` (the closed form, all three regimes);
* the floor of any exact closed form: numpy evaluating
  ``exp(-a t) (B1 cos(w t) + B2 sin(w t))`` on the same shapes, with the
  coefficients precomputed (valid only for underdamped sets; timed on all);
* scipy's ``solve_ivp`` (RK45, rtol 1e-10) and python-control's
  ``initial_response``, which run one parameter set at a time and are timed on
  a sample of sets and scaled to 1000;

and prints each method's worst error against the 60-digit mpmath reference of
``tests/reference.py`` on a sample of sets and times.
"""

import argparse
import pathlib
import sys
import time

import control
import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from suspension.model import free_response, free_velocity
from tests.cases import hard_cases
from tests.reference import relative_error, response

K, C, X0 = 3065.0, 700.0, 0.1


def best_of(fn, repeat):
    """Smallest wall time of ``repeat`` calls, and the last result."""
    best, out = np.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def floor(t, a, w, b1, b2):
    return np.exp(-a * t) * (b1 * np.cos(w * t) + b2 * np.sin(w * t))


def by_solve_ivp(t, m):
    sol = solve_ivp(
        lambda _, y: [y[1], -(C * y[1] + K * y[0]) / m], (0, t[-1]), [X0, 0.0], t_eval=t, rtol=1e-10, atol=1e-13
    )
    return sol.y[0]


def by_control(t, m):
    sys_ = control.ss([[0, 1], [-K / m, -C / m]], [[0], [1]], [[1, 0]], [[0]])
    return control.initial_response(sys_, T=t, X0=[X0, 0.0]).outputs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", type=int, default=1000)
    parser.add_argument("--points", type=int, default=10_000)
    parser.add_argument("--sample", type=int, default=10, help="parameter sets for the per-set methods")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()

    # Masses from 5 kg to 5000 kg with the paper's c and k: zeta from 2.8 to 0.09,
    # overdamped, near-critical and underdamped sets mixed.
    masses = np.geomspace(5.0, 5000.0, args.sets)[:, None]
    t = np.linspace(0.0, 10.0, args.points)

    a = C / (2 * masses)
    w = np.sqrt(np.abs(K / masses - a * a))
    b1, b2 = X0, a * X0 / w
    t_floor, _ = best_of(lambda: floor(t, a, w, b1, b2), args.repeat)
    t_ours, x = best_of(lambda: free_response(t, masses, C, K, X0, 0.0), args.repeat)

    pick = np.linspace(0, args.sets - 1, args.sample).astype(int)
    t_ivp, ivp = best_of(lambda: [by_solve_ivp(t, float(masses[i, 0])) for i in pick], 1)
    t_ctl, ctl = best_of(lambda: [by_control(t, float(masses[i, 0])) for i in pick], 1)
    scale = args.sets / args.sample

    # Errors against the 60-digit reference on the sampled sets, at 200 of the times.
    cols = np.linspace(0, args.points - 1, 200).astype(int)
    refs = [response(t[cols], float(masses[i, 0]), C, K, X0, 0.0) for i in pick]
    under = [j for j, i in enumerate(pick) if a[i, 0] ** 2 < K / masses[i, 0]]
    fl = floor(t, a[pick], w[pick], b1, b2[pick])
    err = {
        "free_response": max(relative_error(x[i, cols], r) for i, r in zip(pick, refs, strict=True)),
        "floor (underdamped sets)": max(relative_error(fl[j, cols], refs[j]) for j in under),
        "solve_ivp rtol=1e-10": max(relative_error(y[cols], r) for y, r in zip(ivp, refs, strict=True)),
        "control.initial_response": max(relative_error(y[cols], r) for y, r in zip(ctl, refs, strict=True)),
    }

    rows = [
        ("floor: exp(-at)(B1 cos wt + B2 sin wt)", t_floor, err["floor (underdamped sets)"]),
        ("suspension.model.free_response", t_ours, err["free_response"]),
        ("scipy solve_ivp, RK45, rtol 1e-10", t_ivp * scale, err["solve_ivp rtol=1e-10"]),
        ("python-control initial_response", t_ctl * scale, err["control.initial_response"]),
    ]
    print(f"{args.sets} parameter sets x {args.points} time points (per-set methods: {args.sample} sets, scaled)")
    print(f"{'method':42s} {'time (s)':>10s} {'x floor':>9s} {'worst rel. error':>17s}")
    for name, sec, e in rows:
        print(f"{name:42s} {sec:10.3f} {sec / t_floor:9.2f} {e:17.2e}")

    # Accuracy on the hard cases of the tests, x and x', against the 60-digit reference.
    worst = (0.0, "")
    for label, m, c, k, x0, v0, t in hard_cases():
        for f, velocity in ((free_response, False), (free_velocity, True)):
            err = relative_error(f(t, m, c, k, x0, v0), response(t, m, c, k, x0, v0, velocity=velocity))
            worst = max(worst, (err, f"{label}, {'velocity' if velocity else 'displacement'}"))
    print(f"hard cases of tests/cases.py: worst relative error {worst[0]:.2e} ({worst[1]})")


if __name__ == "__main__":
    main()
