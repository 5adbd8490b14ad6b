"""suspension.uncertainty: against sympy's derivatives, mpmath's Student quantiles, closed forms and the bootstrap.

Every reference is computed here without the module under test: the gradients by sympy from the
textbook formulas, the Welch-Satterthwaite degrees of freedom and the t quantiles with mpmath (the
t distribution's CDF through the regularized incomplete beta function), the slopes' own intervals
by :mod:`suspension.fit`. The bootstrap is the delta method's independent check on the book's
quantities with the committed bench files, and seeded noisy bench files written here show the
intervals widen and a verdict change.
"""

import dataclasses
import math
import pathlib
import time

import mpmath
import numpy as np
import pytest
import sympy as sp

from suspension import comfort, measures, model
from suspension import quarter_car as qc
from suspension import uncertainty as u
from suspension.data import load_damper_test, load_spring_test
from suspension.fit import damping_coefficients, spring_rate

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"
K_LINE = spring_rate(load_spring_test(DATA / "spring_test.csv"))
C_LINES = damping_coefficients(load_damper_test(DATA / "damper_test.csv"))
C_LINE, C_COMP = C_LINES["rebound"], C_LINES["compression"]
ZETA = 0.25  # the damping ratio of Figure 5, the input in force by default
G = 9.80665  # standard gravity, as ISO 80000-3 gives it

# --- independent references ---------------------------------------------------------------------


def t_quantile(p, nu):
    """Student's t quantile by mpmath: bisection on F(x) = p, F through the regularized incomplete beta."""
    with mpmath.workdps(40):
        nu, p = mpmath.mpf(nu), mpmath.mpf(p)

        def cdf(x):
            tail = mpmath.betainc(nu / 2, mpmath.mpf(1) / 2, 0, nu / (nu + x * x), regularized=True) / 2
            return 1 - tail if x >= 0 else tail

        lo, hi = mpmath.mpf(-1000), mpmath.mpf(1000)
        for _ in range(200):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if cdf(mid) < p else (lo, mid)
        return float((lo + hi) / 2)


def ws(variances, dofs):
    """Welch-Satterthwaite's effective degrees of freedom, written out."""
    return sum(variances) ** 2 / sum(v * v / d for v, d in zip(variances, dofs, strict=True) if v > 0)


k_, c_, m_, z_ = sp.symbols("k c m zeta", positive=True)
M_ZETA = c_**2 / (4 * k_ * z_**2)  # the mass for a damping ratio, eq. (11) solved for m


def wd_expr(mass):
    """The damped angular frequency sqrt(k/m - (c/2m)^2) of ``mass``."""
    return sp.sqrt(k_ / mass - c_**2 / (4 * mass**2))


# name, the function under test, its parameter, and the textbook formula of the quantity in k and c
CASES = [
    ("damping ratio, 30 kg", u.damping_ratio, 30.0, c_ / (2 * sp.sqrt(m_ * k_))),
    ("damping ratio, 40 kg", u.damping_ratio, 40.0, c_ / (2 * sp.sqrt(m_ * k_))),
    ("damping ratio, 43.5 kg", u.damping_ratio, 43.5, c_ / (2 * sp.sqrt(m_ * k_))),
    ("damping ratio, 50 kg", u.damping_ratio, 50.0, c_ / (2 * sp.sqrt(m_ * k_))),
    ("critical mass", u.critical_mass, None, c_**2 / (4 * k_)),
    ("mass for zeta", u.mass_for_damping_ratio, ZETA, M_ZETA),
    ("static sag, 43.5 kg", u.static_sag, 43.5, m_ * G / k_),
    ("static sag, 30 kg", u.static_sag, 30.0, m_ * G / k_),
    ("sag for zeta", u.sag_for_damping_ratio, ZETA, M_ZETA * G / k_),
    ("natural frequency, 43.5 kg", u.natural_frequency, 43.5, sp.sqrt(k_ / m_) / (2 * sp.pi)),
    ("natural frequency for zeta", u.natural_frequency_for_damping_ratio, ZETA, sp.sqrt(k_ / M_ZETA) / (2 * sp.pi)),
    ("damped frequency, 50 kg", u.damped_frequency, 50.0, wd_expr(m_) / (2 * sp.pi)),
    ("damped frequency, 43.5 kg", u.damped_frequency, 43.5, wd_expr(m_) / (2 * sp.pi)),
    ("damped frequency for zeta", u.damped_frequency_for_damping_ratio, ZETA, wd_expr(M_ZETA) / (2 * sp.pi)),
]
IDS = [case[0] for case in CASES]
#: The cases whose formula has no c (only k's fit enters).
K_ONLY = (u.static_sag, u.natural_frequency)


def lines_of(function):
    return (K_LINE,) if function in K_ONLY else (K_LINE, C_LINE)


def call(function, parameter, k=K_LINE, c=C_LINE, **options):
    """The function under test on the estimates, its parameter first where it has one."""
    kw = dict(k=k) if function in K_ONLY else dict(k=k, c=c)
    args = () if parameter is None else (parameter,)
    return function(*args, **kw, **options)


def reference(expr, parameter, lines, level=0.95):
    """Value, sigma, effective dof and interval of ``expr`` by sympy's gradient and mpmath's t quantile."""
    symbols = (k_, c_)[: len(lines)]
    fixed = {m_: parameter, z_: parameter} if parameter is not None else {}
    point = {s: sp.Float(float(line.slope), 30) for s, line in zip(symbols, lines, strict=True)}
    expr = expr.subs(fixed)
    value = float(expr.evalf(30, subs=point))
    grads = [float(sp.diff(expr, s).evalf(30, subs=point)) for s in symbols]
    variances = [(g * float(line.slope_se)) ** 2 for g, line in zip(grads, lines, strict=True)]
    sigma = math.sqrt(sum(variances))
    nu = ws(variances, [line.dof for line in lines])
    half = t_quantile(0.5 + level / 2, nu) * sigma
    return value, sigma, nu, value - half, value + half


# --- the delta method against independent computations ------------------------------------------


@pytest.mark.parametrize(("name", "function", "parameter", "expr"), CASES, ids=IDS)
def test_each_quantity_against_sympy_gradient_and_mpmath_quantile(name, function, parameter, expr):
    """Catches a wrong analytic derivative, a missing term, a wrong dof or a normal quantile for t."""
    value, sigma, nu, low, high = reference(expr, parameter, lines_of(function))
    r = call(function, parameter)
    assert r.method == "delta"
    assert r.value == pytest.approx(value, rel=1e-12)
    assert r.sigma == pytest.approx(sigma, rel=1e-10)
    assert r.dof == pytest.approx(nu, rel=1e-10)
    assert (r.low, r.high) == pytest.approx((low, high), rel=1e-10)


@pytest.mark.parametrize(("name", "function", "parameter", "expr"), CASES, ids=IDS)
def test_differences_of_the_generic_path_against_sympy(name, function, parameter, expr):
    """The central differences of :func:`derived` on the formula, lambdified: catches a wrong step or stencil."""
    lines = lines_of(function)
    symbols = (k_, c_)[: len(lines)]
    fixed = {m_: parameter, z_: parameter} if parameter is not None else {}
    f = sp.lambdify(symbols, expr.subs(fixed), "numpy")
    value, sigma, nu, low, high = reference(expr, parameter, lines)
    r = u.derived(f, *lines)
    assert r.value == pytest.approx(value, rel=1e-12)
    assert r.sigma == pytest.approx(sigma, rel=1e-7)
    assert r.dof == pytest.approx(nu, rel=1e-6)
    assert (r.low, r.high) == pytest.approx((low, high), abs=1e-6 * (high - low))


def test_critical_mass_against_its_closed_form_variance():
    """var(c^2/4k) = (c/2k)^2 se_c^2 + (c^2/4k^2)^2 se_k^2, and its dof written out."""
    k, c, se_k, se_c = K_LINE.slope, C_LINE.slope, K_LINE.slope_se, C_LINE.slope_se
    terms = [(c / (2 * k)) ** 2 * se_c**2, (c * c / (4 * k * k)) ** 2 * se_k**2]
    sigma = math.sqrt(sum(terms))
    nu = ws(terms, [C_LINE.dof, K_LINE.dof])
    half = t_quantile(0.975, nu) * sigma
    for r in (u.critical_mass(k=K_LINE, c=C_LINE), u.derived(lambda k, c: c * c / (4 * k), K_LINE, C_LINE)):
        assert r.sigma == pytest.approx(sigma, rel=1e-8)
        assert r.dof == pytest.approx(nu, rel=1e-7)
        assert (r.low, r.high) == pytest.approx((c * c / (4 * k) - half, c * c / (4 * k) + half), rel=1e-10)
    # the committed data: c's term carries the variance, so nu is near c's 10, not k's 11 or their 21
    assert 10 < nu < 10.5


@pytest.mark.parametrize("level", [0.95, 0.9, 0.99])
@pytest.mark.parametrize("which", ["k", "rebound", "compression"])
def test_linear_in_one_slope_is_that_slopes_own_interval_exactly(which, level):
    """f = the slope: the interval of suspension.fit to the last bit; catches a dof of n, a sum of dofs, z for t."""
    lines = {"k": K_LINE, "rebound": C_LINE, "compression": C_COMP}
    own = {
        "k": spring_rate(load_spring_test(DATA / "spring_test.csv"), level),
        **damping_coefficients(load_damper_test(DATA / "damper_test.csv"), level),
    }[which]
    at = list(lines).index(which)
    ests = [K_LINE, C_LINE, C_COMP]

    def f(*x):
        return x[at]

    def gradient(*x):
        return [1.0 if i == at else 0.0 for i in range(3)]

    for r in (u.delta_method(f, ests, level=level), u.delta_method(f, ests, gradient=gradient, level=level)):
        assert (r.low, r.high) == (float(own.slope_ci[0]), float(own.slope_ci[1]))
        assert r.dof == own.dof
        assert r.sigma == own.slope_se
        assert r.value == own.slope


def test_linear_in_one_slope_with_a_known_factor():
    """f = a k + b: the interval a k_ci + b (up to rounding), k's dof; the compression coefficient ignored."""
    a, b = -2.5, 100.0
    r = u.derived(lambda k, c, cc: a * k + b, K_LINE, C_LINE, C_COMP)
    lo, hi = sorted(a * x + b for x in K_LINE.slope_ci)
    assert (r.low, r.high) == pytest.approx((lo, hi), rel=1e-12)
    assert r.dof == K_LINE.dof
    scaled = u.estimate(K_LINE).scaled(0.64)
    r = u.derived(lambda k: k, scaled)
    assert (r.low, r.high) == pytest.approx(tuple(0.64 * x for x in K_LINE.slope_ci), rel=1e-15)


def test_welch_satterthwaite_against_the_formula_and_its_bounds():
    """Catches a sum of dofs, a mean of dofs, or variances taken for standard deviations."""
    rng = np.random.default_rng(3)
    for _ in range(50):
        v = list(rng.uniform(0.0, 5.0, 3) ** 3)
        d = list(rng.integers(2, 40, 3).astype(float))
        nu = u.welch_satterthwaite(v, d)
        assert nu == pytest.approx(ws(v, d), rel=1e-12)
        assert min(d) <= nu <= sum(d)
    assert u.welch_satterthwaite([3.0, 3.0], [10, 10]) == pytest.approx(20.0, rel=1e-14)
    assert u.welch_satterthwaite([7.0, 0.0], [11, 4]) == 11.0  # a term of 0 carries no dof
    assert u.welch_satterthwaite([0.0, 0.0], [11, 4]) == 4.0
    assert u.welch_satterthwaite([1e300, 1e300], [5, 5]) == pytest.approx(10.0)  # no overflow
    assert u.welch_satterthwaite([1.0, 1.0], [math.inf, 10]) == pytest.approx(40.0)


# --- the bootstrap against the delta method and closed forms -------------------------------------

#: Where the uncertainty is small against the curvature of f (every book quantity but the damped
#: frequencies near critical damping), the bootstrap's ends lie within this share of the delta
#: method's half-width of the delta method's ends. With 20 000 draws the Monte Carlo error of an
#: end is about 1 % of the half-width; measured with the committed files: at most 2.3 %.
AGREE = 0.05
#: The damped frequency of 43.5 kg (zeta = 0.955) bends visibly over its interval: measured 7 %.
AGREE_BENT = 0.10


def ends_apart(d, b):
    """The bootstrap's ends from the delta method's, in shares of the delta method's half-width."""
    half = d.width / 2
    return abs(b.low - d.low) / half, abs(b.high - d.high) / half


@pytest.mark.parametrize(("name", "function", "parameter", "expr"), CASES, ids=IDS)
def test_bootstrap_agrees_with_delta_on_the_books_quantities(name, function, parameter, expr):
    """Catches a bootstrap whose draws are normal, correlated, or scaled wrongly, and a delta method off."""
    d = call(function, parameter)
    b = call(function, parameter, method="bootstrap", seed=20240522)
    assert b.method == "bootstrap" and b.dof is None
    assert b.value == d.value
    tolerance = AGREE_BENT if name == "damped frequency, 43.5 kg" else AGREE
    assert max(ends_apart(d, b)) < tolerance


def test_bootstrap_and_delta_must_differ_near_critical_damping():
    """The damped frequency of 40 kg, zeta = 0.996: draws beyond critical give 0, the delta method goes below 0."""
    d = u.damped_frequency(40.0, k=K_LINE, c=C_LINE)
    b = u.damped_frequency(40.0, k=K_LINE, c=C_LINE, method="bootstrap", seed=1)
    assert d.low < 0.0  # a negative frequency: the linearisation fails
    assert b.low == 0.0  # over 2.5 % of the draws do not oscillate
    assert (d.high - b.high) / (d.width / 2) > 0.2  # and the upper ends differ by a fifth of the half-width


def test_bootstrap_of_a_square_against_its_closed_form():
    """f = (c - c_hat)^2: the delta method's gradient is 0 (a zero width), the bootstrap's ends are se^2 t^2."""
    c, se, nu = C_LINE.slope, C_LINE.slope_se, C_LINE.dof

    def f(k, c_):
        return (c_ - c) ** 2

    d = u.derived(f, K_LINE, C_LINE, gradient=lambda k, c_: (0.0, 2 * (c_ - c)))
    b = u.derived(f, K_LINE, C_LINE, method="bootstrap", size=200_000, seed=5)
    assert d.width == 0.0 and d.value == 0.0
    # P(T^2 <= q) = p for q = t_{(1 + p)/2}^2: the 2.5 % and 97.5 % points of T^2
    low, high = se**2 * t_quantile(0.5125, nu) ** 2, se**2 * t_quantile(0.9875, nu) ** 2
    assert b.high == pytest.approx(high, rel=0.03)
    assert b.low == pytest.approx(low, rel=0.2)  # a quantile near 0 of a density that is infinite there
    assert b.value < b.low  # the value itself lies outside the percentiles


def test_bootstrap_draws_are_student_t_with_each_fits_dof():
    """f = k: the percentiles are k's own interval, and the draws' sd is se sqrt(nu / (nu - 2)) (normal draws: 1)."""
    for line in (K_LINE, C_LINE):
        b = u.bootstrap(lambda x: x, [line], size=400_000, seed=11)
        half = (line.slope_ci[1] - line.slope_ci[0]) / 2
        assert abs(b.low - line.slope_ci[0]) / half < 0.01
        assert abs(b.high - line.slope_ci[1]) / half < 0.01
        assert b.sigma == pytest.approx(line.slope_se * math.sqrt(line.dof / (line.dof - 2)), rel=0.01)


def test_bootstrap_draws_are_independent():
    """The sum and the difference of the standardised draws have one sd: catches k and c drawn from one T."""
    k, c = K_LINE, C_LINE

    def z(sign):
        return lambda x, y: (x - k.slope) / k.slope_se + sign * (y - c.slope) / c.slope_se

    expected = math.sqrt(k.dof / (k.dof - 2) + c.dof / (c.dof - 2))
    for sign in (1, -1):
        b = u.bootstrap(z(sign), [k, c], size=400_000, seed=2)
        assert b.sigma == pytest.approx(expected, rel=0.01)


def test_bootstrap_is_reproducible_and_seeded():
    f = lambda k, c: c * c / (4 * k)  # noqa: E731
    one = u.bootstrap(f, [K_LINE, C_LINE], size=1000, seed=9)
    assert one == u.bootstrap(f, [K_LINE, C_LINE], size=1000, seed=9)
    assert one == u.bootstrap(f, [K_LINE, C_LINE], size=1000, seed=np.random.default_rng(9))
    assert one != u.bootstrap(f, [K_LINE, C_LINE], size=1000, seed=10)
    # one call per draw gives the same draws as one call on the arrays
    assert one == u.bootstrap(f, [K_LINE, C_LINE], size=1000, seed=9, vectorized=False)


def test_the_verdict_of_the_committed_critical_mass():
    """The fitted critical mass, 39.70 kg, is not below 40 kg across its interval, by either method."""
    for method in ("delta", "bootstrap"):
        r = u.critical_mass(k=K_LINE, c=C_LINE, method=method)
        assert 39.0 < r.low < 39.1 and 40.3 < r.high < 40.4
        assert u.threshold_verdict(r, 40.0, "kg") == "straddles 40\xa0kg"
    zeta = u.damping_ratio(40.0, k=K_LINE, c=C_LINE)
    assert u.threshold_verdict(zeta, 1.0) == "straddles 1"  # the regime of 40 kg, the same question


def test_values_are_the_chapters_own_numbers():
    """The value of each interval is, to the bit, what the chapters compute without uncertainty."""
    k, c = float(K_LINE.slope), float(C_LINE.slope)
    m5 = float(model.mass_for_damping_ratio(ZETA, c, k))
    assert u.critical_mass(k=K_LINE, c=C_LINE).value == float(model.critical_mass(c, k))
    assert u.mass_for_damping_ratio(ZETA, k=K_LINE, c=C_LINE).value == m5
    assert u.damping_ratio(30.0, k=K_LINE, c=C_LINE).value == float(model.damping_ratio(30.0, c, k))
    assert u.static_sag(43.5, k=K_LINE).value == float(measures.static_sag(43.5, k))
    assert u.sag_for_damping_ratio(ZETA, k=K_LINE, c=C_LINE).value == float(measures.static_sag(m5, k))
    fn5 = float(model.natural_frequency(m5, k)) / (2 * np.pi)
    assert u.natural_frequency_for_damping_ratio(ZETA, k=K_LINE, c=C_LINE).value == fn5
    fd5 = float(model.damped_frequency(m5, c, k)) / (2 * np.pi)
    assert u.damped_frequency_for_damping_ratio(ZETA, k=K_LINE, c=C_LINE).value == fd5


# --- the generic path on the ride chapter's numerical quantities ---------------------------------

M_U, K_T, SPEED = 7.5, 75e3, 50 / 3.6  # the scenario's unsprung mass and tyre per shock, 50 km/h
#: The bootstrap's draws for the quarter car: 4000 draws of 8193 frequencies, a third of a second.
QC_SIZE = 4000
#: With 4000 draws the Monte Carlo error of an end is about 2.7 % of the half-width.
QC_AGREE = 0.12


def aw_shock(k, c, weighting="k"):
    return qc.weighted_rms(43.5, M_U, k, c, K_T, "A", SPEED, weighting=weighting)


def aw_fig5(k, c):
    return qc.weighted_rms(c * c / (4 * k * ZETA**2), M_U, k, c, K_T, "A", SPEED)


def msdv_shock(k, c):
    return comfort.msdv(aw_shock(k, c, "f"), 3600.0)


@pytest.mark.parametrize("f", [aw_shock, aw_fig5, msdv_shock], ids=["a_w 43.5 kg", "a_w Figure 5", "MSDV 43.5 kg"])
def test_generic_path_on_the_quarter_car(f):
    """a_w and MSDV, computed numerically: the delta method by differences against a small bootstrap."""
    start = time.perf_counter()
    d = u.derived(f, K_LINE, C_LINE)
    b = u.derived(f, K_LINE, C_LINE, method="bootstrap", size=QC_SIZE, seed=31)
    assert time.perf_counter() - start < 20.0
    assert d.value == float(f(K_LINE.slope, C_LINE.slope))
    assert 0 < d.width < 0.05 * d.value
    assert max(ends_apart(d, b)) < QC_AGREE
    assert K_LINE.dof <= d.dof + 1 and d.dof <= K_LINE.dof + C_LINE.dof  # near c's 10: c carries a_w


def test_generic_path_with_the_compression_coefficient():
    """A third estimate: a_w on the compression coefficient, the rebound one unused (its term 0)."""
    d = u.derived(lambda k, c, cc: aw_shock(k, cc), K_LINE, C_LINE, C_COMP)
    two = u.derived(lambda k, cc: aw_shock(k, cc), K_LINE, C_COMP)
    assert (d.low, d.high, d.sigma, d.dof) == pytest.approx((two.low, two.high, two.sigma, two.dof), rel=1e-12)


def test_the_shock_a_w_label_holds_across_its_interval():
    """Class A at 43.5 kg: 0.681 m/s², 8 % above the 0.63 edge, 'fairly uncomfortable' across the interval."""
    d = u.derived(aw_shock, K_LINE, C_LINE)
    verdict = u.scale_verdict(d, lambda a: " / ".join(comfort.comfort_reactions(a)), comfort.COMFORT_EDGES)
    assert verdict == "fairly uncomfortable across the interval"


# --- verdicts --------------------------------------------------------------------------------------


def interval(low, high):
    return u.Interval((low + high) / 2, low, high, (high - low) / 4, 10.0, "delta")


@pytest.mark.parametrize(
    ("low", "high", "side", "phrase"),
    [
        (37.1, 38.3, "below", "below 40\xa0kg across the interval"),
        (40.5, 41.0, "above", "above 40\xa0kg across the interval"),
        (39.07, 40.33, "straddles", "straddles 40\xa0kg"),
        (39.0, 40.0, "straddles", "straddles 40\xa0kg"),  # an end on the threshold does not hold across it
        (40.0, 41.0, "straddles", "straddles 40\xa0kg"),
        (np.nextafter(40.0, 0), np.nextafter(40.0, 0), "below", "below 40\xa0kg across the interval"),
    ],
)
def test_threshold_verdict(low, high, side, phrase):
    """Catches < for <= at the ends, the value read instead of the ends, swapped words."""
    r = interval(low, high)
    assert u.side(r, 40.0) == side
    assert u.threshold_verdict(r, 40.0, "kg") == phrase
    assert u.threshold_verdict(r, 40.0, write=lambda v: f"{v:.1f}\xa0kg") == phrase.replace("40\xa0kg", "40.0\xa0kg")
    assert len(phrase.split()) <= u.MAX_WORDS


@pytest.mark.parametrize(
    ("low", "high", "side", "phrase"),
    [
        (0.347, 0.352, "inside", "inside 0.1 to 0.5\xa0Hz across the interval"),
        (0.1, 0.5, "inside", "inside 0.1 to 0.5\xa0Hz across the interval"),  # the ends belong to the band
        (1.33, 1.34, "outside", "outside 0.1 to 0.5\xa0Hz across the interval"),
        (0.05, 0.09, "outside", "outside 0.1 to 0.5\xa0Hz across the interval"),
        (0.47, 0.51, "straddles", "straddles the band's edge at 0.5\xa0Hz"),
        (0.09, 0.2, "straddles", "straddles the band's edge at 0.1\xa0Hz"),
        (0.05, 0.6, "straddles", "straddles both edges of 0.1 to 0.5\xa0Hz"),
    ],
)
def test_band_verdict(low, high, side, phrase):
    r = interval(low, high)
    assert u.band_side(r, (0.1, 0.5)) == side
    assert u.band_verdict(r, (0.1, 0.5), "Hz") == phrase
    assert len(phrase.split()) <= u.MAX_WORDS


def feasibility_label(sag):
    """The plausibility chapter's grading of a sag, as suspension.measures does it (closed at the upper end)."""
    return "tested" if sag <= 0.098 else "extrapolated" if sag <= 0.35 else "impossible"


@pytest.mark.parametrize(
    ("low", "high", "labels", "phrase"),
    [
        (0.1389, 0.1394, ("extrapolated",), "extrapolated across the interval"),
        (0.096, 0.098, ("tested",), "tested across the interval"),  # on the edge: still tested (<=)
        (0.096, 0.099, ("tested", "extrapolated"), "straddles 0.098\xa0m"),
        (0.098, 0.099, ("tested", "extrapolated"), "straddles 0.098\xa0m"),
        (0.05, 2.0, ("tested", "extrapolated", "impossible"), "straddles 2 edges, 0.098 to 0.35\xa0m"),
    ],
)
def test_scale_verdict_on_the_feasibility_of_a_sag(low, high, labels, phrase):
    r = interval(low, high)
    assert u.scale_labels(r, feasibility_label, (0.098, 0.35)) == labels
    assert u.scale_verdict(r, feasibility_label, (0.098, 0.35), "m") == phrase


def test_scale_verdict_on_the_half_open_bands_of_annex_c():
    """Annex C's bands start at their edge: 0.63 itself is 'fairly uncomfortable' alone."""

    def label(a):
        return " / ".join(comfort.comfort_reactions(a))

    edges = comfort.COMFORT_EDGES
    assert u.scale_labels(interval(0.63, 0.7), label, edges) == ("fairly uncomfortable",)
    both = ("a little uncomfortable / fairly uncomfortable", "fairly uncomfortable")
    assert u.scale_labels(interval(0.6, 0.7), label, edges) == both
    assert u.scale_verdict(interval(0.6, 0.7), label, edges, "m/s²") == "straddles 0.63\xa0m/s²"
    assert u.scale_verdict(interval(0.45, 0.7), label, edges, "m/s²") == "straddles 2 edges, 0.5 to 0.63\xa0m/s²"
    every = [u.scale_verdict(interval(a, a), label, edges) for a in np.linspace(0.0, 3.0, 61)]
    assert max(len(p.split()) for p in every) <= u.MAX_WORDS


def test_scale_labels_find_a_piece_that_neither_of_its_edges_carries():
    """A label open at both ends of a piece (1 < x < 2): only the points beside the edges show it."""

    def label(x):
        return "low" if x <= 1 else "mid" if x < 2 else "high"

    assert u.scale_labels(interval(0.0, 3.0), label, (1.0, 2.0)) == ("low", "mid", "high")
    assert u.scale_verdict(interval(0.0, 3.0), label, (1.0, 2.0)) == "straddles 2 edges, 1 to 2"


def test_a_verdict_longer_than_twelve_words_is_refused():
    long = "one two three four five six seven eight nine ten"
    with pytest.raises(ValueError, match="at most 12 words"):
        u.scale_verdict(interval(1.0, 2.0), lambda v: long, ())
    with pytest.raises(ValueError, match="none of the edges"):
        u.scale_verdict(interval(1.0, 2.0), lambda v: "a" if v < 1.5 else "b", (3.0,))


# --- noisy bench files ---------------------------------------------------------------------------

K_TRUE, C_TRUE, C_COMP_TRUE, FRICTION = 3065.0, 680.0, 335.0, 15.0  # m_c = 37.7 kg, below 40 kg
SD_LOAD, SD_FORCE = 0.5, 3.0  # N: the scatter of the committed files' loads and damper forces (data/generate.py)


def residual_noise(rng, x, sd):
    """Normal noise of sd ``sd`` with its components along 1 and ``x`` taken out: it moves no fitted line."""
    e = sd * rng.standard_normal(x.size)
    design = np.column_stack([np.ones_like(x), x])
    return e - design @ np.linalg.lstsq(design, e, rcond=None)[0]


def write_bench(directory, scale, seed=2024):
    """A spring file and an absorber file whose lines are K_TRUE and C_TRUE, with ``scale`` times the scatter.

    The noise of the spring's loads and of the rebound forces is orthogonal to the lines (the same
    draws at every scale), so that the fitted k and c stay at the truth, whatever the scale, and
    only their standard errors grow with it: a verdict that changes does so by the width of its
    interval. The compression stroke keeps the committed scatter.
    """
    rng = np.random.default_rng(seed)
    loads = np.arange(0.0, 301.0, 25.0)
    x = np.round(loads / K_TRUE, 6)
    force = loads.copy()
    force[1:] += residual_noise(rng, x[1:], scale * SD_LOAD)  # no load is exactly no load
    spring = directory / f"spring_{scale:g}.csv"
    spring.write_text("force_N,displacement_m\n" + "".join(f"{f:.3f},{d:.6f}\n" for f, d in zip(force, x, strict=True)))
    v = np.arange(1, 13) / 10
    compression = -(C_COMP_TRUE * v + FRICTION) + SD_FORCE * rng.standard_normal(v.size)
    rebound = C_TRUE * v + FRICTION + residual_noise(rng, v, scale * SD_FORCE)
    rows = [f"compression,{-s:.3f},{f:.3f}\n" for s, f in zip(v, compression, strict=True)]
    rows += [f"rebound,{s:.3f},{f:.3f}\n" for s, f in zip(v, rebound, strict=True)]
    damper = directory / f"damper_{scale:g}.csv"
    damper.write_text("stroke,velocity_m_per_s,force_N\n" + "".join(rows))
    return spring_rate(load_spring_test(spring)), damping_coefficients(load_damper_test(damper))["rebound"]


def book_intervals(k, c):
    """The book's derived quantities away from critical damping, delta method."""
    return {
        "critical mass": u.critical_mass(k=k, c=c),
        "mass for zeta": u.mass_for_damping_ratio(ZETA, k=k, c=c),
        "zeta 30": u.damping_ratio(30.0, k=k, c=c),
        "zeta 50": u.damping_ratio(50.0, k=k, c=c),
        "sag 43.5": u.static_sag(43.5, k=k),
        "sag for zeta": u.sag_for_damping_ratio(ZETA, k=k, c=c),
        "fn 43.5": u.natural_frequency(43.5, k=k),
        "fn for zeta": u.natural_frequency_for_damping_ratio(ZETA, k=k, c=c),
        "fd 50": u.damped_frequency(50.0, k=k, c=c),
        "fd for zeta": u.damped_frequency_for_damping_ratio(ZETA, k=k, c=c),
        "a_w 43.5": u.derived(aw_shock, k, c),
    }


def test_noisy_bench_files_widen_every_interval(tmp_path):
    """Ten times the committed scatter: every interval at least three times as wide as the committed files'."""
    noisy = book_intervals(*write_bench(tmp_path, 10))
    committed = book_intervals(K_LINE, C_LINE)
    for name, r in noisy.items():
        assert r.width > 3 * committed[name].width, name


SCALES = (1, 2, 4, 8, 16)


def test_noise_turns_the_critical_mass_verdict_from_holding_to_straddling(tmp_path):
    """The same draws scaled: the interval widens with the scatter, and 'below 40 kg' gives way to 'straddles'."""
    widths, verdicts = [], []
    for scale in SCALES:
        k, c = write_bench(tmp_path, scale)
        r = u.critical_mass(k=k, c=c)
        b = u.critical_mass(k=k, c=c, method="bootstrap", seed=4)
        widths.append(r.width)
        verdicts.append(u.threshold_verdict(r, 40.0, "kg"))
        assert u.threshold_verdict(b, 40.0, "kg") == verdicts[-1]  # the bootstrap reaches the same verdict
    assert widths == pytest.approx([scale * widths[0] for scale in SCALES], rel=1e-3)  # se grows with the scatter
    assert verdicts[0] == "below 40\xa0kg across the interval"
    assert verdicts[-1] == "straddles 40\xa0kg"
    flip = verdicts.index("straddles 40\xa0kg")
    assert all(v == "straddles 40\xa0kg" for v in verdicts[flip:])


# --- arguments -------------------------------------------------------------------------------------


def test_estimates_and_intervals():
    assert u.estimate(K_LINE) == u.Estimate(K_LINE.slope, K_LINE.slope_se, 11)
    assert u.estimate((1.0, 0.1, 5)) == u.Estimate(1.0, 0.1, 5.0)
    r = u.critical_mass(k=K_LINE, c=C_LINE)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.low = 0.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        u.estimate(K_LINE).se = 0.0
    assert r.level == 0.95 and r.width == r.high - r.low
    normal = u.delta_method(lambda x: x, [(1.0, 0.1, math.inf)])
    assert normal.high == pytest.approx(1.0 + 0.1 * 1.959963984540054, rel=1e-12)
    assert u.bootstrap(lambda x: x, [(1.0, 0.1, math.inf)], size=1000).high > 1.0


@pytest.mark.parametrize(
    ("call_", "error", "match"),
    [
        (lambda: u.Estimate(1.0, -0.1, 5), ValueError, "se must be >= 0"),
        (lambda: u.Estimate(1.0, 0.1, 0), ValueError, "dof must be positive"),
        (lambda: u.Estimate(math.nan, 0.1, 5), ValueError, "value must be finite"),
        (lambda: u.estimate([1.0, 0.1]), TypeError, "an estimate is"),
        (lambda: u.critical_mass(k=K_LINE, c=C_LINE, level=1.0), ValueError, "level must be in"),
        (lambda: u.critical_mass(k=K_LINE, c=C_LINE, method="jackknife"), ValueError, "method must be one of"),
        (lambda: u.critical_mass(k=K_LINE, c=C_LINE, method="bootstrap", size=10), ValueError, "size must be"),
        (lambda: u.damping_ratio(0.0, k=K_LINE, c=C_LINE), ValueError, "m must be positive"),
        (lambda: u.damped_frequency(30.0, k=K_LINE, c=C_LINE), ValueError, "does not oscillate"),
        (lambda: u.damped_frequency_for_damping_ratio(1.0, k=K_LINE, c=C_LINE), ValueError, "zeta < 1"),
        (lambda: u.derived(lambda k, c: math.inf, K_LINE, C_LINE), ValueError, "one finite number"),
        (lambda: u.derived(lambda k, c: k, K_LINE, C_LINE, gradient=lambda k, c: [1.0]), ValueError, "components"),
        (lambda: u.bootstrap(lambda x: x, [(1.0, 0.1, 5)], seed=1.5), TypeError, "seed must be"),
        (lambda: u.band_side(interval(0.0, 1.0), (0.5, 0.1)), ValueError, "increasing order"),
        (lambda: u.welch_satterthwaite([1.0], [1.0, 2.0]), ValueError, "as many dofs"),
    ],
)
def test_arguments_out_of_range(call_, error, match):
    with pytest.raises(error, match=match):
        call_()


def test_a_bootstrap_draw_outside_the_domain_is_reported():
    """A standard error as large as c itself: some draws of c are negative, which the model refuses."""
    wild = (700.0, 700.0, 3)
    with pytest.raises(ValueError, match="rejects a bootstrap draw"):
        u.critical_mass(k=K_LINE, c=wild, method="bootstrap")
    with pytest.raises(ValueError, match="not finite at"):
        u.bootstrap(lambda x: np.where(x > 0, 1.0, np.inf), [wild])
