"""suspension.model equals the symbolic results of the derivation chapter.

The derivation (notebooks/derivation.ipynb) solves m x'' + c x' + k x = 0 with sympy; the figures
use the floating-point functions of :mod:`suspension.model`, which evaluate the same formulas
without dividing by omega_d or s and without cosh/sinh. This module derives the symbolic results
again, on its own (it does not read the notebook), and compares the package with them, evaluated by
mpmath at 30 digits: the characteristic roots, the damping ratio, the critical damping, the
critical mass, the mass for a damping ratio, and the free response and velocity over a grid of
masses that covers all three regimes and of times to 10 s.
"""

import functools

import mpmath
import numpy as np
import pytest
import sympy as sp

from suspension import model, paper

DIGITS = 30
# Masses (kg) with the paper's c and k: overdamped below about 40 kg, underdamped above.
MASSES = [5.0, 30.0, 39.0, 40.0, 49.0, 50.0, 100.0, 640.0, 2000.0]
TIMES = np.linspace(0.0, 10.0, 201)
X0, V0 = 0.1, -0.5  # a nonzero initial velocity, so that both constants of each solution count

m, c, k, zeta = sp.symbols("m c k zeta", positive=True)
t = sp.symbols("t", nonnegative=True)
x0, v0, lam = sp.symbols("x_0 v_0 lambda")
x = sp.Function("x")
a, w, s = sp.symbols("a omega_d s", positive=True)  # decay rate c/2m, omega_d, sqrt(a^2 - k/m)


@functools.cache
def symbolic():
    """The derivation, from the equation of motion, as mpmath functions of their parameters."""
    ode = m * x(t).diff(t, 2) + c * x(t).diff(t) + k * x(t)
    characteristic = sp.expand(sp.simplify(ode.subs(x(t), sp.exp(lam * t)).doit() / sp.exp(lam * t)))
    roots = sp.solve(characteristic, lam)
    discriminant = sp.discriminant(characteristic, lam)
    (c_crit,) = sp.solve(sp.Eq(discriminant, 0), c)
    (m_crit,) = sp.solve(sp.Eq(discriminant, 0), m)
    (m_zeta,) = sp.solve(sp.Eq(c / c_crit, zeta), m)
    ics = {x(0): x0, x(t).diff(t).subs(t, 0): v0}

    def solve(stiffness):  # the regime is fixed by writing k with positive symbols, c = 2 m a
        eq = sp.Eq(m * x(t).diff(t, 2) + 2 * m * a * x(t).diff(t) + stiffness * x(t), 0)
        return sp.simplify(sp.dsolve(eq, x(t), ics=ics).rhs)

    regimes = {
        "underdamped": ((t, a, w, x0, v0), solve(m * (a**2 + w**2))),
        "critical": ((t, a, x0, v0), solve(m * a**2)),
        "overdamped": ((t, a, s, x0, v0), solve(m * (a**2 - s**2))),
    }
    return {
        "roots": sp.lambdify((m, c, k), roots, "mpmath"),
        "damping_ratio": sp.lambdify((m, c, k), c / c_crit, "mpmath"),
        "critical_damping": sp.lambdify((m, k), c_crit, "mpmath"),
        "critical_mass": sp.lambdify((c, k), m_crit, "mpmath"),
        "mass_for_damping_ratio": sp.lambdify((zeta, c, k), m_zeta, "mpmath"),
        "x": {name: sp.lambdify(args, sol, "mpmath") for name, (args, sol) in regimes.items()},
        "v": {name: sp.lambdify(args, sol.diff(t), "mpmath") for name, (args, sol) in regimes.items()},
        "solutions": {name: sol for name, (_, sol) in regimes.items()},
    }


def symbolic_response(times, mass, damping, stiffness, xi, vi, velocity=False):
    """x(t) (or x'(t)) from the regime's symbolic solution, at 30 digits, as float64."""
    f = symbolic()["v" if velocity else "x"]
    with mpmath.workdps(DIGITS):
        a_ = mpmath.mpf(damping) / (2 * mpmath.mpf(mass))
        d_ = a_**2 - mpmath.mpf(stiffness) / mpmath.mpf(mass)
        if d_ < 0:
            values = [f["underdamped"](ti, a_, mpmath.sqrt(-d_), xi, vi) for ti in times]
        elif d_ == 0:
            values = [f["critical"](ti, a_, xi, vi) for ti in times]
        else:
            values = [f["overdamped"](ti, a_, mpmath.sqrt(d_), xi, vi) for ti in times]
        return np.array([float(mpmath.re(v)) for v in values])


def test_each_solution_solves_the_equation_and_its_initial_conditions():
    """The symbolic references themselves: residual zero, x(0) = x0, x'(0) = v0, limits agree."""
    sol = symbolic()["solutions"]
    stiffness = {"underdamped": m * (a**2 + w**2), "critical": m * a**2, "overdamped": m * (a**2 - s**2)}
    for name, xs in sol.items():
        residual = m * xs.diff(t, 2) + 2 * m * a * xs.diff(t) + stiffness[name] * xs
        assert sp.simplify(residual) == 0, name
        assert sp.simplify(xs.subs(t, 0) - x0) == 0, name
        assert sp.simplify(xs.diff(t).subs(t, 0) - v0) == 0, name
    assert sp.simplify(sp.limit(sol["underdamped"], w, 0) - sol["critical"]) == 0
    assert sp.simplify(sp.limit(sol["overdamped"], s, 0) - sol["critical"]) == 0


@pytest.mark.parametrize("velocity", [False, True], ids=["x", "v"])
@pytest.mark.parametrize("mass", MASSES)
def test_free_response_equals_the_symbolic_solution(mass, velocity):
    f = model.free_velocity if velocity else model.free_response
    ours = f(TIMES, mass, paper.C, paper.K, x0=X0, v0=V0)
    ref = symbolic_response(TIMES, mass, paper.C, paper.K, X0, V0, velocity=velocity)
    assert np.max(np.abs(ours - ref)) / np.max(np.abs(ref)) < 1e-12


@pytest.mark.parametrize("velocity", [False, True], ids=["x", "v"])
def test_exactly_critical_case(velocity):
    """c^2 = 4 m k exactly in binary (m = 4, c = 20, k = 25): the critical solution is the one used."""
    f = model.free_velocity if velocity else model.free_response
    ours = f(TIMES, 4.0, 20.0, 25.0, x0=X0, v0=V0)
    ref = symbolic_response(TIMES, 4.0, 20.0, 25.0, X0, V0, velocity=velocity)
    assert np.max(np.abs(ours - ref)) / np.max(np.abs(ref)) < 1e-12


def _ordered(roots):
    return sorted((complex(r) for r in roots), key=lambda z: (z.real, z.imag))


@pytest.mark.parametrize("mass", MASSES)
def test_characteristic_roots_equal_the_symbolic_roots(mass):
    with mpmath.workdps(DIGITS):
        expected = _ordered(symbolic()["roots"](mass, paper.C, paper.K))
    got = _ordered(model.characteristic_roots(mass, paper.C, paper.K))
    for g, e in zip(got, expected, strict=True):
        assert abs(g - e) <= 1e-13 * abs(e)


@pytest.mark.parametrize("mass", MASSES)
def test_damping_ratio_and_critical_damping(mass):
    with mpmath.workdps(DIGITS):
        zeta_ref = float(symbolic()["damping_ratio"](mass, paper.C, paper.K))
        c_c_ref = float(symbolic()["critical_damping"](mass, paper.K))
    assert float(model.damping_ratio(mass, paper.C, paper.K)) == pytest.approx(zeta_ref, rel=1e-15, abs=0)
    assert float(model.critical_damping(mass, paper.K)) == pytest.approx(c_c_ref, rel=1e-15, abs=0)


def test_critical_mass():
    with mpmath.workdps(DIGITS):
        ref = float(symbolic()["critical_mass"](paper.C, paper.K))
    assert float(model.critical_mass(paper.C, paper.K)) == pytest.approx(ref, rel=1e-15, abs=0)
    assert ref == pytest.approx(700.0**2 / (4 * 3065.0), rel=1e-15, abs=0)  # c^2 / 4k, by hand


@pytest.mark.parametrize("ratio", [0.1, 0.25, 1.0, 3.0])
def test_mass_for_damping_ratio(ratio):
    with mpmath.workdps(DIGITS):
        ref = float(symbolic()["mass_for_damping_ratio"](ratio, paper.C, paper.K))
    assert float(model.mass_for_damping_ratio(ratio, paper.C, paper.K)) == pytest.approx(ref, rel=1e-15, abs=0)
