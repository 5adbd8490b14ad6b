"""Fits of data of any size, and no fit whose interval would mean nothing (issue 25, item 3).

The fits scale their data by powers of two (exact), so data of any size are fitted as the same data of
ordinary size; a near-singular design, a result beyond the range of a double and a slope that its own
interval cannot tell from 0 (an R^2 near 0) are DataErrors that name the file; a compression
coefficient out of range is warned about as the rebound one is.
"""

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy import stats

from suspension import fit
from suspension.data import DataError, _file, load_damper_test, load_spring_test, plausibility
from suspension.inputs import _shown_path

X = np.array([0.0, 0.01, 0.02, 0.03, 0.04, 0.05])
F = np.array([0.0, 31.0, 59.0, 92.0, 118.0, 151.0])


def _write(tmp_path, text, name="bench.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.fixture
def no_bench_limits(monkeypatch):
    """The loaders' hard limits on the numbers lifted (suspension.data refuses forces over 1 MN, deflections of
    1e-300 m), so that files of any size reach the fits, whose own scaling and limits are tested here."""
    from suspension import data

    monkeypatch.setattr(data, "DEFLECTION_LIMITS", (0.0, math.inf))
    monkeypatch.setattr(data, "SPEED_LIMITS", (0.0, math.inf))
    monkeypatch.setattr(data, "MAX_FORCE", math.inf)


def _spring(tmp_path, x, f):
    rows = "".join(f"{float(b)!r},{float(a)!r}\n" for a, b in zip(x, f, strict=True))
    return _write(tmp_path, "force_N,displacement_m\n" + rows)


# --- data of any size -----------------------------------------------------------------------------


@pytest.mark.parametrize(("px", "py"), [(-1000, 0), (-1000, -1000), (-1060, -1060), (-600, 400), (600, 600), (0, 1000)])
def test_a_line_fit_of_scaled_data_is_the_fit_scaled(px, py):
    """x * 2^px, y * 2^py: the fit of 2^py / 2^px times the slope, bit for bit, down to subnormal sizes (-1060)."""
    bits_x, bits_y = np.arange(6) / 64, np.round(F / 16)  # numbers of few bits: exact as subnormals too
    plain, scaled = fit.line_fit(bits_x, bits_y), fit.line_fit(np.ldexp(bits_x, px), np.ldexp(bits_y, py))
    assert (scaled.slope, scaled.slope_se) == (math.ldexp(plain.slope, py - px), math.ldexp(plain.slope_se, py - px))
    assert (scaled.intercept, scaled.intercept_se) == (
        math.ldexp(plain.intercept, py),
        math.ldexp(plain.intercept_se, py),
    )
    assert scaled.r_squared == plain.r_squared
    np.testing.assert_array_equal(scaled.residuals, np.ldexp(plain.residuals, py))


@pytest.mark.parametrize("power", [-500, -300, 300, 500])
def test_a_curvature_test_of_scaled_data_is_the_test_scaled(power):
    """The t statistic and p-value do not depend on the units; q scales as y / x^2."""
    x = np.ldexp(X, power)
    plain, scaled = fit.curvature(X, F), fit.curvature(x, F)
    assert (scaled.t, scaled.p_value, scaled.dof) == (plain.t, plain.p_value, plain.dof)
    assert scaled.q == pytest.approx(math.ldexp(plain.q, -2 * power), rel=1e-15)


@pytest.mark.parametrize(
    "x", [X * 1e-300, np.arange(6) * 5e-324, np.array([0.0, 1e-320, 2e-320, 3e-320, 5e-320, 6e-320])]
)
def test_tiny_displacements_give_no_zero_division(x):
    """The issue's ZeroDivisionError: curvature() of displacements of 1e-300 or subnormal size. q is then beyond
    any double (force / displacement^2): a DataError that says so, not a ZeroDivisionError or an infinity."""
    with pytest.raises(DataError, match=r"^the fit of y against x: q, about [-0-9.e+]+, is beyond the largest double"):
        fit.curvature(x, F)


def test_forces_of_1e300_have_a_finite_standard_error(tmp_path, no_bench_limits):
    """The issue's infinite standard error: forces of 1e300 overflowed the sums of squares. (spring_rate refuses
    such a spring, 3e303 N/m, as no vehicle's, below; the line itself is finite.)"""
    path = _spring(tmp_path, X, F * 1e300)
    spring = load_spring_test(path)
    line = fit.line_fit(spring["displacement_m"], spring["force_N"])
    ordinary = fit.line_fit(X, F)
    assert np.isfinite(line.slope_se) and line.slope_se > 0
    assert line.slope == pytest.approx(ordinary.slope * 1e300, rel=1e-14)
    assert line.slope_se == pytest.approx(ordinary.slope_se * 1e300, rel=1e-12)
    assert line.r_squared == pytest.approx(ordinary.r_squared, rel=1e-14)


def test_a_slope_beyond_any_double_is_a_data_error_that_names_the_file(tmp_path, no_bench_limits):
    path = _spring(tmp_path, X * 1e-300, F * 1e300)
    with pytest.raises(DataError) as err:
        fit.spring_rate(load_spring_test(path))
    assert str(err.value).startswith(
        f"{_file(path)}, force_N against displacement_m: the slope, about 3e+603, is beyond the largest double"
    )
    assert str(err.value).endswith("check the units of 'force_N' and 'displacement_m'")


def test_the_curvature_of_a_loaded_file_names_the_file(tmp_path, no_bench_limits):
    spring = load_spring_test(_spring(tmp_path, X * 1e-300, F))
    with pytest.raises(
        DataError,
        match=r"bench\.csv'( \(\d+ characters\))?, force_N against displacement_m: q, about -?[0-9.]+e\+60[0-9]",
    ):
        fit.curvature(spring["displacement_m"], spring["force_N"])


ORDINARY = st.floats(-1e6, 1e6).map(lambda v: 0.0 if abs(v) < 1e-6 else v)  # the size of bench data


@given(st.lists(st.tuples(ORDINARY, ORDINARY), min_size=3, max_size=30))
def test_a_line_fit_is_scipys_linregress_to_the_last_bit(points):
    """For data of ordinary size the fit is linregress's: the scaling changes no bit of the book's numbers.

    (Constant y differs on purpose: linregress gives NaN standard errors, line_fit the exact flat line.)
    """
    x, y = (np.array(v) for v in zip(*points, strict=True))
    assume(max(x) - min(x) > 1e-6 * max(abs(x)) and len(set(y)) > 1)
    got, want = fit.line_fit(x, y), stats.linregress(x, y)
    assert (got.slope, got.intercept, got.slope_se, got.intercept_se) == (
        want.slope,
        want.intercept,
        want.stderr,
        want.intercept_stderr,
    )
    assert got.r_squared == want.rvalue**2


# --- near-singular designs ------------------------------------------------------------------------

# Displacements one or two units in the last place apart: distinct numbers, so the loader takes them, but the
# rounding of the decimals written, not the spring, sets their differences.
ULPS = [0.1, 0.10000000000000002, 0.10000000000000003, 0.10000000000000005, 0.10000000000000006]
NOISE = [100.0, 100.2, 99.9, 100.1, 99.8]


def test_a_near_singular_spring_test_is_a_data_error_that_names_the_file(tmp_path):
    """The issue's k = 5.5e15 with R^2 = 0.002: now an error naming the file, the column and the values."""
    path = _spring(tmp_path, ULPS, NOISE)
    spring = load_spring_test(path)
    with pytest.raises(DataError) as err:
        fit.spring_rate(spring)
    assert str(err.value) == (
        f"{_file(path)}, column displacement_m: the values spread from 0.1 to 0.10000000000000006, over less "
        "than 1.5e-08 "
        "of their size: the rounding of the numbers, not the data, would set the slope (a near-singular fit)"
    )
    with pytest.raises(
        DataError, match=r"bench\.csv'( \(\d+ characters\))?, column displacement_m: the values spread from 0\.1 to"
    ):
        fit.curvature(spring["displacement_m"], spring["force_N"])


def test_a_near_singular_stroke_names_the_stroke(tmp_path):
    rows = "".join(f"rebound,{v!r},{f!r}\n" for v, f in zip(ULPS, NOISE, strict=True))
    path = _write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + rows)
    with pytest.raises(
        DataError, match=r"bench\.csv'( \(\d+ characters\))?, column velocity_m_per_s on the rebound stroke: the values"
    ):
        fit.damping_coefficients(load_damper_test(path))


def test_plain_arrays_are_named_by_the_parameter():
    with pytest.raises(DataError, match=r"^x: the values spread from 0\.1 to 0\.10000000000000006, over less"):
        fit.line_fit(ULPS, NOISE)


def test_the_relative_spread_at_which_a_fit_is_refused():
    """x spread over exactly 2^-26 of its size is fitted; a spread one unit in the last place less is refused."""
    assert fit.MIN_RELATIVE_SPREAD == 2.0**-26
    y = [0.0, 1.0, 2.1]
    at = np.array([0.75 - 3 * 2.0**-28, 0.75 - 3 * 2.0**-29, 0.75])  # max 0.75, spread 0.75 * 2^-26, exactly
    assert at.max() - at.min() == 2.0**-26 * 0.75
    fit.line_fit(at, y)
    with pytest.raises(DataError, match="near-singular"):
        fit.line_fit(np.nextafter(at, 1.0) * [1, 1, 0] + [0, 0, 0.75], y)


def test_a_quadratic_refused_at_a_condition_number_just_over_2_to_the_26():
    """x at 0, 1.6e-8 and 1: the design's condition number is 8.7e7, over 2^26 = 6.7e7 (its smallest singular
    value, 3.7e-8, is neither below 2^-26 / its largest nor below 2^-26 times its second)."""
    with pytest.raises(DataError, match=r"condition number of 8\.7e\+07\): the quadratic term is undetermined"):
        fit.curvature([0.0, 0.0, 1.6e-8, 1.0, 1.0], [0.0, 0.1, 0.0, 3.0, 3.1])
    fit.curvature([0.0, 0.0, 1e-6, 1.0, 1.0], [0.0, 0.1, 0.0, 3.0, 3.1])  # 1e-6 is far enough from 0


def test_a_quadratic_at_two_places_is_refused_as_near_singular():
    """Three distinct x, one of them 1e-12 from another: the quadratic term is undetermined."""
    with pytest.raises(
        DataError, match=r"^x: the values stand at fewer than 3 places .* condition number of 1\.?\d*e\+1"
    ):
        fit.curvature([0.0, 0.0, 1e-12, 1.0, 1.0], [0.0, 0.1, 0.0, 3.0, 3.1])


# --- R^2 near 0: a slope the data do not determine ------------------------------------------------


def test_forces_that_do_not_follow_the_displacements_are_refused(tmp_path):
    """R^2 near 0: k's interval holds 0, and the sentence that the paper's k lies inside it would mean nothing."""
    path = _spring(tmp_path, X, [100.0, 99.0, 101.0, 100.0, 99.5, 100.5])
    with pytest.raises(DataError) as err:
        fit.spring_rate(load_spring_test(path))
    assert str(err.value).startswith(
        f"{_file(path)}: the spring rate k is undetermined: R² = 0.0514 from 6 rows, and the slope's 95 % interval "
        "[-42.5, 59.7] N/m holds 0: the forces do not follow the displacements; check the file's columns"
    )


def test_a_small_slope_is_refused_only_if_its_interval_holds_0(tmp_path):
    """k = 10 N/m within 0.01: the interval holds 10, not 0, and k is determined (however implausible: a rate
    below 1 N/m is refused as no vehicle's, below); flat forces scattered by 0.01 N give
    a standard error below 1 N/m, and an interval that holds 0."""
    x = np.arange(6.0) / 10
    small = fit.spring_rate(load_spring_test(_spring(tmp_path, x, 100 + 10 * x + [0.01, -0.01, 0.0, 0.01, -0.01, 0])))
    assert small.slope_ci[0] < 10 < small.slope_ci[1] and small.slope_ci[0] > 0
    path = _spring(tmp_path, X, [100.0, 100.01, 99.99, 100.0, 100.01, 99.99])
    spring = load_spring_test(path)
    line = fit.line_fit(spring["displacement_m"], spring["force_N"])
    assert 0 < line.slope_se < 1 and line.slope_ci[0] < 0 < line.slope_ci[1] < 1
    with pytest.raises(DataError, match="the spring rate k is undetermined"):
        fit.spring_rate(spring)


def test_the_interval_decides_above_the_smallest_r_squared(tmp_path):
    """The same R^2 (0.78, above fit.MIN_R_SQUARED) with more rows tells the slope from 0: t^2 / (t^2 + n - 2) falls
    as n grows. The noise is orthogonal to the line, so the slope is 6 N/m exactly and R^2 = 0.0125 / 0.0161."""
    noise = np.tile([0.06, -0.06, -0.06, 0.06], 50)
    x = np.linspace(0.0, 0.05, 4)
    few = fit.line_fit(x, 0.3 * x / 0.05 + noise[:4])
    assert few.r_squared == pytest.approx(0.0125 / 0.0161, abs=1e-3) and few.slope_ci[0] < 0 < few.slope_ci[1]
    with pytest.raises(DataError, match=r"the spring rate k is undetermined: R² = 0\.776 from 4 rows"):
        fit.spring_rate(load_spring_test(_spring(tmp_path, x, 100 + 0.3 * x / 0.05 + noise[:4])))
    many_x = np.tile(x, 50)
    path = _spring(tmp_path, many_x, 100 + 0.3 * many_x / 0.05 + noise)
    many = fit.spring_rate(load_spring_test(path))
    assert many.n == 200 and many.r_squared == pytest.approx(few.r_squared) and many.slope_ci[0] > 0


def test_forces_that_scatter_more_than_they_follow_the_displacements_are_refused(tmp_path):
    """A reviewer's 5000 rows, scattered by 2 kN about 10 kN + 3065 N/m x: R^2 = 0.0014, yet an interval of 642 to
    4496 N/m that excludes 0 (by the number of rows) and holds the paper's k. The pages said the paper's k "lies
    inside the interval"; R^2 below fit.MIN_R_SQUARED is refused, naming the file and R^2."""
    rng = np.random.default_rng(7)
    x = np.linspace(0.0, 0.1, 5000)
    path = _spring(tmp_path, x, 10_000 + 3065 * x + rng.normal(0, 2000, x.size))
    line = fit.line_fit(x, load_spring_test(path)["force_N"])
    assert line.slope_ci[0] > 0 and line.r_squared < 0.01  # determined by the interval, explained by nothing
    with pytest.raises(DataError) as err:
        fit.spring_rate(load_spring_test(path))
    message = str(err.value)
    assert message.startswith(
        f"{_file(path)}: the forces scatter more than they follow the displacements: the line of the "
    )
    assert f"R² = {line.r_squared:.3g} from 5000 rows, under 0.5" in message


def test_a_stroke_explained_at_r_squared_just_under_the_limit_is_refused_and_just_above_kept(tmp_path):
    """A damper's rebound line with noise orthogonal to it, scaled to R^2 = 0.49 and 0.51 (the limit 0.5)."""
    v = np.tile(np.linspace(0.1, 0.4, 4), 25)
    shape = np.tile([1.0, -1.0, -1.0, 1.0], 25)  # orthogonal to a line in v
    signal = 700 * v
    compression = "".join(f"compression,{-s:.3f},{-500 * s:.6f}\n" for s in np.linspace(0.1, 0.4, 8))
    for r2, refused in ((0.49, True), (0.51, False)):
        scale = np.sqrt(np.var(signal) * (1 - r2) / r2)  # residual variance / explained = (1 - R^2) / R^2
        rows = "".join(f"rebound,{a:.3f},{float(f)!r}\n" for a, f in zip(v, signal + scale * shape, strict=True))
        path = _write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + rows + compression)
        if refused:
            explains = r"velocities on the rebound stroke: the line of the rebound damping coefficient explains 49 %"
            with pytest.raises(DataError, match=explains):
                fit.damping_coefficients(load_damper_test(path))
        else:
            assert fit.damping_coefficients(load_damper_test(path))["rebound"].r_squared == pytest.approx(r2)


def test_a_stroke_whose_forces_do_not_follow_the_velocities_names_the_stroke(tmp_path):
    rows = "".join(f"rebound,{v},{f}\n" for v, f in zip([0.1, 0.2, 0.3, 0.4, 0.5], [50, 49, 51, 50, 49.5], strict=True))
    rows += "compression,-0.1,-30\ncompression,-0.2,-60\ncompression,-0.3,-91\ncompression,-0.4,-119\n"
    path = _write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + rows)
    with pytest.raises(
        DataError,
        match=r"bench\.csv'( \(\d+ characters\))?: the rebound damping coefficient is undetermined: R² = [-+.e\d]+ ",
    ):
        fit.damping_coefficients(load_damper_test(path))


# --- a compression stroke of zero forces ----------------------------------------------------------

ZERO_COMPRESSION = (
    "stroke,velocity_m_per_s,force_N\n"
    "compression,-0.2,0\ncompression,-0.4,0\ncompression,-0.6,0\ncompression,-0.8,0\n"
    "rebound,0.2,153\nrebound,0.4,294\nrebound,0.6,436\nrebound,0.8,568\n"
)


def test_a_compression_stroke_of_zero_forces_is_an_error_that_names_the_file(tmp_path):
    """The issue's damper file whose compression forces are all 0: it passed, and a chapter then divided by 0.

    The flat line fits every point (slope 0, no error, R² = 1), so the stroke determines no
    coefficient; the plausibility warning still says why.
    """
    from suspension.data import DataError

    path = _write(tmp_path, ZERO_COMPRESSION)
    damper = load_damper_test(path)
    with pytest.raises(DataError, match="compression") as raised:
        fit.damping_coefficients(damper)
    assert str(raised.value).startswith(
        f"{_file(path)}, column force_N on the compression stroke: the forces are all the same value, 0.0 N "
        "in each of the 4 "
        "rows"
    )
    (warning,) = plausibility(damper=damper, c=700.0)
    assert warning == (
        f"{_shown_path(path)}: the compression coefficient c = 0 N s/m is below 10 N s/m, softer than any vehicle "
        "damper: "
        "every compression force under 'force_N' is 0: was the force recorded on that stroke?"
    )


def test_a_spring_whose_force_falls_or_stays_flat_is_an_error_that_names_the_file(tmp_path):
    from suspension.data import DataError, load_spring_test

    falling = tmp_path / "falling.csv"
    falling.write_text("force_N,displacement_m\n" + "".join(f"{500.0 - 100.0 * i},{0.01 * i}\n" for i in range(6)))
    with pytest.raises(
        DataError, match=r"falling\.csv'( \(\d+ characters\))?: the spring rate k is negative, -1e\+04 N/m"
    ):
        fit.spring_rate(load_spring_test(falling))
    flat = tmp_path / "flat.csv"
    flat.write_text("force_N,displacement_m\n" + "".join(f"100,{0.01 * i}\n" for i in range(6)))
    with pytest.raises(
        DataError,
        match=r"flat\.csv'( \(\d+ characters\))?, column force_N: the forces are all the same value, 100\.0 N",
    ):
        fit.spring_rate(load_spring_test(flat))


@pytest.mark.parametrize(("c", "flagged"), [(9.9, True), (10.0, False), (1e5, False), (1.01e5, True)])
def test_the_compression_coefficient_has_the_rebound_range(c, flagged):
    warnings = plausibility(c=700.0, c_compression=c)
    assert bool(warnings) == flagged
    assert all(w.startswith("the damper test: the compression coefficient c = ") for w in warnings)


def test_the_committed_compression_stroke_is_plausible():
    from suspension.inputs import ROOT

    damper = load_damper_test(ROOT / "data" / "damper_test.csv")
    assert plausibility(damper=damper) == []


# --- a spring or damper that no vehicle has (issue 25: forces scaled by 1e9 or 1e-6 hung later chapters) ------


def _scaled_spring(tmp_path, k, header="force_N,displacement_m", factor=1.0):
    """A spring file of F = k x (in N), 0 to 0.1 m, with a scatter of 0.1 % of the largest force; forces written
    divided by ``factor`` (1000 under a force_kN header)."""
    x = np.linspace(0.0, 0.1, 11)
    force = k * x * (1 + 1e-3 * np.array([0, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1]))
    rows = "".join(f"{float(f / factor)!r},{float(d)!r}\n" for f, d in zip(force, x, strict=True))
    return _write(tmp_path, f"{header}\n" + rows, name=f"spring {k:g}.csv")


def _scaled_damper(tmp_path, c_rebound, c_compression=None):
    c_compression = c_rebound if c_compression is None else c_compression
    v = np.linspace(0.1, 1.0, 10)
    scatter = 1 + 1e-3 * np.tile([1, -1], 5)
    rows = [f"rebound,{float(s)!r},{float(c_rebound * s * e)!r}" for s, e in zip(v, scatter, strict=True)]
    rows += [f"compression,{float(-s)!r},{float(-c_compression * s * e)!r}" for s, e in zip(v, scatter, strict=True)]
    return _write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + "\n".join(rows) + "\n", name="damper.csv")


def test_the_fits_limits_are_a_factor_of_1000_beyond_the_plausible_ranges():
    from suspension import data

    assert data.SPRING_RATE_LIMITS == (1.0, 1e9) and data.DAMPING_LIMITS == (0.01, 1e8)
    assert data.SPRING_RATE_LIMITS == (data.SPRING_RATE_RANGE[0] / 1e3, data.SPRING_RATE_RANGE[1] * 1e3)
    assert data.DAMPING_LIMITS == (data.DAMPING_RANGE[0] / 1e3, data.DAMPING_RANGE[1] * 1e3)
    assert max(max(units.values()) for units in data.UNITS.values()) == 1e3  # the largest unit slip, kN for N


@pytest.mark.parametrize(
    ("k", "shown"),
    [(3065.0 * 1e9, "3.06e+12"), (3e12, "3e+12"), (3065.0 * 1e-6, "0.00306"), (0.99, "0.99"), (1.01e9, "1.01e+09")],
)
def test_a_spring_rate_beyond_the_limits_is_a_data_error_naming_the_file_the_value_and_the_range(
    tmp_path, no_bench_limits, k, shown
):
    """The committed spring's forces scaled by 1e9 or 1e-6, the issue's 3e12 N/m, and 1 % beyond each limit. Fails if
    spring_rate loses its check (the value is accepted), or the limits are loosened."""
    path = _scaled_spring(tmp_path, k)
    with pytest.raises(DataError) as err:
        fit.spring_rate(load_spring_test(path))
    assert str(err.value).startswith(
        f"{_file(path)}: the spring rate k is {shown} N/m, outside the range allowed, 1 to 1e+09 N/m: 1000 "
        "times beyond any "
        "vehicle's (1000 to 1e+06 N/m); check the units of 'force_N' and 'displacement_m'"
    )


@pytest.mark.parametrize("k", [1.01, 500.0, 2e6, 0.99e9])
def test_a_spring_rate_within_the_limits_but_no_vehicles_is_fitted_and_warned_of(tmp_path, no_bench_limits, k):
    """Between the plausible range and the limits a spring exists, and a unit slip is the likely cause: a warning,
    not an error. Fails if the limits are drawn at the plausible range."""
    spring = load_spring_test(_scaled_spring(tmp_path, k))
    line = fit.spring_rate(spring)
    assert line.slope == pytest.approx(k, rel=1e-2)
    (warning, *_) = plausibility(spring=spring, k=line.slope)
    assert "softer than any vehicle suspension spring" in warning or "stiffer than any" in warning


def test_the_message_names_the_columns_as_the_file_writes_them(tmp_path, no_bench_limits):
    """Kilonewtons under force_kN, converted: the message names force_kN, the column a reader fixes."""
    path = _scaled_spring(tmp_path, 3e12, header="force_kN,displacement_m", factor=1e3)
    with pytest.raises(DataError, match=r"check the units of 'force_kN' and 'displacement_m'$"):
        fit.spring_rate(load_spring_test(path))


@pytest.mark.parametrize(
    ("c_rebound", "c_compression", "message"),
    [
        (700.0 * 1e9, 336.0, "the rebound damping coefficient is 7e+11 N s/m"),
        (700.0 * 1e-6, 336.0, "the rebound damping coefficient is 0.0007 N s/m"),
        (700.0, 0.0099, "the compression damping coefficient is 0.0099 N s/m"),
        (700.0, 1.01e8, "the compression damping coefficient is 1.01e+08 N s/m"),
    ],
)
def test_a_damping_coefficient_beyond_the_limits_is_a_data_error_naming_the_stroke(
    tmp_path, no_bench_limits, c_rebound, c_compression, message
):
    """Either stroke, either limit. Fails if damping_coefficients loses its check or checks the rebound alone."""
    path = _scaled_damper(tmp_path, c_rebound, c_compression)
    with pytest.raises(DataError) as err:
        fit.damping_coefficients(load_damper_test(path))
    assert str(err.value).startswith(
        f"{_file(path)}: {message}, outside the range allowed, 0.01 to 1e+08 N s/m: 1000 times beyond any vehicle's "
        "(10 to 100000 N s/m); check the units of 'force_N' and 'velocity_m_per_s'"
    )


@pytest.mark.parametrize("c", [0.0101, 5.0, 2e5, 0.99e8])
def test_a_damping_coefficient_within_the_limits_is_fitted(tmp_path, no_bench_limits, c):
    fits = fit.damping_coefficients(load_damper_test(_scaled_damper(tmp_path, c)))
    assert [fits[stroke].slope for stroke in ("rebound", "compression")] == pytest.approx([c, c], rel=1e-2)


@pytest.mark.parametrize("k", [1.0, 1e9])
def test_a_spring_rate_exactly_at_a_limit_is_fitted(tmp_path, no_bench_limits, k):
    """The limits are 'both ends included': F = k x at deflections of whole eighths of a metre (binary fractions, so
    every force and the least-squares slope are exact) gives k to the last bit, which is fitted, not refused. Fails
    if an end is excluded (< for <= in fit._within)."""
    x = [0.0, 0.125, 0.25, 0.375, 0.5]
    path = _write(tmp_path, "force_N,displacement_m\n" + "".join(f"{k * d!r},{d!r}\n" for d in x))
    assert fit.spring_rate(load_spring_test(path)).slope == k


@pytest.mark.parametrize("c", [0.01, 1e8])
def test_a_damping_coefficient_exactly_at_a_limit_is_fitted_on_either_stroke(tmp_path, no_bench_limits, c):
    """F = c v on both strokes at 0.25 to 1 m/s in quarters: the slope is c to the last bit (checked), and fitted."""
    v = [0.25, 0.5, 0.75, 1.0]
    rows = [f"rebound,{s!r},{c * s!r}" for s in v] + [f"compression,{-s!r},{-c * s!r}" for s in v]
    path = _write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + "\n".join(rows) + "\n")
    fits = fit.damping_coefficients(load_damper_test(path))
    assert [fits[stroke].slope for stroke in ("rebound", "compression")] == [c, c]


# --- a rate at a limit is accepted, and no refused value prints as the limit ----------------------


def test_a_damping_coefficient_at_the_limit_to_rounding_is_accepted(tmp_path):
    """The reviewer's file: c exactly 0.01 N s/m, fitted to 0.009999999999999998, was refused as 'c is 0.01 N s/m,
    outside the range allowed, 0.01 to ...'. Fails if the limits are compared without a tolerance."""
    rows = "".join(f"rebound,{v / 10!r},{v / 1000!r}\n" for v in range(1, 6))
    damper = load_damper_test(_write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + rows))
    line = fit.damping_coefficients(damper)["rebound"]
    assert line.slope != 0.01 and line.slope == pytest.approx(0.01, rel=1e-15)  # the case: the limit, rounded


def test_a_spring_rate_at_each_limit_to_rounding_is_accepted(monkeypatch):
    """k 4 ulps beside 1 and 1e9 N/m is accepted; 5 ulps beyond is refused, shown with the digits that tell it from
    the limit (not '1' or '1e+09'). The fitted slope is set (a fit gives the limit to some ulps, not chosen ones).
    Fails if the tolerance is dropped or widened, or the message rounds to 3 digits."""
    import dataclasses

    x = np.array([0.0, 0.001, 0.002, 0.003])
    spring = pd.DataFrame({"force_N": 500.0 * x, "displacement_m": x})
    spring.attrs["path"] = "k.csv"
    real = fit.line_fit(spring["displacement_m"], spring["force_N"])
    for limit, sign in ((1.0, -1), (1e9, 1)):
        for steps, accepted in ((4, True), (5, False)):
            k = limit + sign * steps * math.ulp(limit)
            line = dataclasses.replace(real, slope=k, slope_ci=(0.5 * k, 2 * k))
            monkeypatch.setattr(fit, "line_fit", lambda *args, line=line: line)
            if accepted:
                assert fit.spring_rate(spring).slope == k
                continue
            with pytest.raises(DataError) as err:
                fit.spring_rate(spring)
            shown = str(err.value).removeprefix("'k.csv': the spring rate k is ").partition(" N/m")[0]
            assert float(shown) != limit and float(shown) == pytest.approx(k, rel=1e-15)


# --- constant forces: refused before the fit, whose flat line would report R² = 1 ------------------


@pytest.mark.parametrize("force", [100.0, 0.0, 2.5e-3])
def test_constant_spring_forces_are_refused_naming_the_file_and_the_value(tmp_path, force):
    """The reviewer's 'undetermined: R² = 1 from 5 rows ... holds 0'. Fails if the check is dropped (the fit's own
    message, which calls a perfect fit undetermined) or names no value."""
    path = _spring(tmp_path, [0.0, 0.01, 0.02, 0.03, 0.04], [force] * 5)
    with pytest.raises(DataError) as err:
        fit.spring_rate(load_spring_test(path))
    assert str(err.value) == (
        f"{_file(path)}, column force_N: the forces are all the same value, {force!r} N in each of the 5 rows: a line "
        "through them determines no slope; check the file's columns"
    )


def test_constant_forces_are_named_under_the_files_header():
    """A frame in kN (converted): the column as the file writes it, and the value in SI."""
    spring = pd.DataFrame({"force_N": [500.0] * 4, "displacement_m": [0.0, 0.01, 0.02, 0.03]})
    spring.attrs.update(path="k.csv", conversions=[("force_kN", "force_N", 1e3)])
    with pytest.raises(DataError, match=r"^'k\.csv', column force_kN: the forces are all the same value, 500\.0 N"):
        fit.spring_rate(spring)


def test_constant_displacements_of_a_frame_are_refused_naming_it():
    """The loader refuses constant x; a frame made otherwise gets the same check before the fit (not the plain
    ValueError of line_fit, which names no file)."""
    spring = pd.DataFrame({"force_N": [0.0, 10.0, 20.0, 30.0], "displacement_m": [0.02] * 4})
    spring.attrs["path"] = "x.csv"
    with pytest.raises(
        DataError, match=r"^'x\.csv', column displacement_m: the displacements are all the same value, "
    ):
        fit.spring_rate(spring)


def test_constant_rebound_forces_name_the_stroke(tmp_path):
    rows = "".join(f"rebound,{0.1 * i!r},150\n" for i in range(1, 6))
    path = _write(tmp_path, "stroke,velocity_m_per_s,force_N\n" + rows)
    with pytest.raises(DataError) as err:
        fit.damping_coefficients(load_damper_test(path))
    assert str(err.value).startswith(
        f"{_file(path)}, column force_N on the rebound stroke: the forces are all the same value, 150.0 N in "
        "each of the 5 "
        "rows"
    )
