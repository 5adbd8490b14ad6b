"""The absorber-test chapter's results (suspension.chapters.damper_test) against independent computations.

The references read the CSV with the csv module, fit with exact rational arithmetic
(tests/test_fit.py's ``exact_fit``) and test the quadratic term with numpy's least squares on the
raw design matrix, never with the package's loaders or fits. The counter-example of issue 22
(a frictionless digressive damper whose line has an intercept with the sign of friction) is
computed with numpy on the formula and in closed form.
"""

import csv
import pathlib

import numpy as np
import pytest
from scipy import stats

from suspension import inputs, report
from suspension.chapters import damper_test
from suspension.chapters.bench import Name

from .test_fit import exact_fit, t_quantile

ROOT = pathlib.Path(__file__).resolve().parents[1]
COMMITTED = ROOT / "data" / "damper_test.csv"
DIGRESSIVE = "digressive: the force grows slower than linearly with speed"
PROGRESSIVE = "progressive: the force grows faster than linearly with speed"
WITH_FRICTION = "excludes zero, with the sign that friction would give"


def _read(path):
    """{stroke: (speeds, forces)} of a file in SI columns, by the csv module."""
    out = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            v, force = out.setdefault(row["stroke"], ([], []))
            v.append(float(row["velocity_m_per_s"]))
            force.append(float(row["force_N"]))
    return out


def _results(path, **environ):
    return damper_test.results(inputs.current({"SUSPENSION_DAMPER_CSV": str(path), **environ}))


def _quadratic(x, y):
    """(q, two-sided p) of the quadratic term of y = b0 + b1 x + q x^2, by the textbook formulas."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    design = np.column_stack([np.ones_like(x), x, x**2])
    beta = np.linalg.solve(design.T @ design, design.T @ y)
    resid = y - design @ beta
    dof = len(x) - 3
    cov = (resid @ resid / dof) * np.linalg.inv(design.T @ design)
    return float(beta[2]), float(2 * stats.t.sf(abs(beta[2] / np.sqrt(cov[2, 2])), dof))


def _write(path, strokes, header="stroke,velocity_m_per_s,force_N", v_scale=1.0, f_scale=1.0):
    """A damper file: strokes = {stroke: (speeds in m/s, forces in N)}."""
    lines = [header]
    for stroke, (v, force) in strokes.items():
        lines += [f"{stroke},{s * v_scale:.6f},{f * f_scale:.6f}" for s, f in zip(v, force, strict=True)]
    path.write_text("\n".join(lines) + "\n")
    return path


def _power_law(c, exponent, friction=0.0, speeds=None):
    """Both strokes of a noiseless damper F = sign(v) (c |v|^exponent + friction)."""
    v = np.linspace(0.1, 1.2, 12) if speeds is None else np.asarray(speeds)
    force = c * v**exponent + friction
    return {"compression": (-v, -force), "rebound": (v, force)}


def test_the_committed_absorber_test_against_an_exact_fit():
    strokes = _read(COMMITTED)
    r = _results(COMMITTED)
    for stroke, prefix in (("rebound", "c"), ("compression", "c_comp")):
        v, force = strokes[stroke]
        slope, intercept, slope_se, intercept_se, r2 = exact_fit(v, force)
        t = t_quantile(0.975, len(v) - 2)
        got = {name: getattr(r, f"{prefix}_{name}") for name in ("fit", "se", "intercept", "r2", "n")}
        assert got["fit"] == pytest.approx(slope, rel=1e-12)
        assert got["se"] == pytest.approx(slope_se, rel=1e-9)
        assert got["intercept"] == pytest.approx(intercept, abs=1e-9 * slope)
        assert got["r2"] == pytest.approx(r2, rel=1e-12)
        assert got["n"] == len(v)
        assert getattr(r, f"{prefix}_fit_ci") == pytest.approx((slope - t * slope_se, slope + t * slope_se), rel=1e-9)
        assert getattr(r, f"{prefix}_intercept_ci") == pytest.approx(
            (intercept - t * intercept_se, intercept + t * intercept_se), rel=1e-9
        )
        assert getattr(r, f"{prefix}_p_curvature") == pytest.approx(_quadratic(v, force)[1], rel=1e-6)
    c, c_comp = exact_fit(*strokes["rebound"])[0], exact_fit(*strokes["compression"])[0]
    assert r.c_ratio == pytest.approx(c / c_comp, rel=1e-12) and r.c_comp_ratio == pytest.approx(c_comp / c, rel=1e-12)
    assert r.c_max_speed == max(abs(s) for v, _ in strokes.values() for s in v)
    assert r.c_paper_where == "inside"  # 700 N s/m: the reconstruction was written from it
    assert r.c_comp_text == "336.2\xa0N\xa0s/m"
    assert r.c_larger == f"the rebound damping is the larger, {c / c_comp:.2f} times the compression damping"
    # the generator put 15 N of friction on each stroke: both intervals exclude zero on the side of friction
    assert (r.c_intercept_reading, r.c_comp_intercept_reading) == (WITH_FRICTION, WITH_FRICTION)
    assert (r.c_bend, r.c_bend_reading) == ("no significant bend", "a straight line is enough")
    # a false positive of the committed data: its compression term is positive, which is digressive there
    assert _quadratic(*strokes["compression"])[0] > 0
    assert (r.c_comp_bend, r.c_comp_bend_reading) == ("a significant bend", DIGRESSIVE)
    assert r.c_comp_bend_text == "a significant bend"  # the page says it, beside the reconstruction's straight lines
    assert r.c_familywise == pytest.approx(1 - 0.95**2, rel=1e-12)
    speeds = np.asarray(strokes["rebound"][0])
    assert r.c_digressive_intercept == pytest.approx(np.polyfit(speeds, c * speeds**0.8, 1)[1], rel=1e-9)
    assert r.bench_status == "a reconstruction, not the paper's measurements"
    assert r.damper_csv == r.bench_files == "data/damper_test.csv" and isinstance(r.damper_csv, Name)
    assert r.units_note == "none, the columns are in SI units" and r.warnings == ()


def test_a_frictionless_digressive_damper_has_an_intercept_with_the_sign_of_friction():
    """Issue 22, item 4: F = c v^0.8 fitted by a line over 0.1 to 1.2 m/s, with numpy on the formula.

    The issue says "about +71 N". With the paper's c = 700 and twelve speeds 0.1, 0.2, ..., 1.2 m/s
    (the committed file's design) the intercept is +75.5 N; over a continuous, uniform spread of
    speeds on the same range it is +79.9 N (the closed form below); +71 N is what six equally
    spaced speeds give (+70.5 N). The claim holds in kind: tens of newtons, with friction's sign.
    """
    c, n = 700.0, 0.8
    v = np.linspace(0.1, 1.2, 12)
    slope, intercept = np.polyfit(v, c * v**n, 1)
    assert intercept == pytest.approx(75.53, abs=0.01) and slope == pytest.approx(626.8, abs=0.1)
    six = np.linspace(0.1, 1.2, 6)
    assert np.polyfit(six, c * six**n, 1)[1] == pytest.approx(70.54, abs=0.01)
    # the least-squares line over v uniform on [a, b], from the moments of v^n, in closed form
    a, b = 0.1, 1.2
    mean_v, var_v = (a + b) / 2, (b - a) ** 2 / 12
    moment = lambda p: (b ** (p + 1) - a ** (p + 1)) / ((p + 1) * (b - a))  # noqa: E731  E[v^p]
    cov = c * (moment(n + 1) - mean_v * moment(n))
    assert c * moment(n) - cov / var_v * mean_v == pytest.approx(79.87, abs=0.01)
    assert damper_test.digressive_intercept(v, c) == pytest.approx(intercept, rel=1e-9)
    assert damper_test.digressive_intercept(v, c, exponent=1.0) == pytest.approx(0.0, abs=1e-9)
    assert damper_test.digressive_intercept(v, c, exponent=1.5) < 0  # progressive: the other side
    assert damper_test.digressive_intercept(-v, c) == pytest.approx(intercept, rel=1e-9)  # speeds as magnitudes


def test_the_chapter_reads_a_frictionless_digressive_file_as_it_is(tmp_path):
    """The page's phrases for such a file claim no friction, and find it digressive on both strokes."""
    r = _results(_write(tmp_path / "digressive.csv", _power_law(700.0, 0.8)))
    assert r.c_intercept > 50 and r.c_comp_intercept < -50  # the signs friction would give, with none
    assert (r.c_intercept_reading, r.c_comp_intercept_reading) == (WITH_FRICTION, WITH_FRICTION)
    assert "friction" not in r.c_intercept_reading.replace("the sign that friction would give", "")
    assert (r.c_bend, r.c_comp_bend) == ("a significant bend", "a significant bend")
    assert (r.c_bend_reading, r.c_comp_bend_reading) == (DIGRESSIVE, DIGRESSIVE)
    assert r.c_digressive_intercept == pytest.approx(r.c_fit / 700.0 * 75.53, rel=1e-3)


def test_a_progressive_damper_is_progressive_on_both_strokes(tmp_path):
    r = _results(_write(tmp_path / "progressive.csv", _power_law(700.0, 1.5, friction=15.0)))
    assert (r.c_bend_reading, r.c_comp_bend_reading) == (PROGRESSIVE, PROGRESSIVE)
    assert list(r.strokes["shape"]) == ["progressive", "progressive"]
    # the line of a progressive curve cuts the axis on the far side: against the sign of friction
    assert r.c_intercept < 0 and r.c_intercept_reading == "excludes zero, with the sign opposite to friction"
    assert r.c_comp_intercept_reading == "excludes zero, with the sign opposite to friction"


def test_each_stroke_has_its_own_intercept_reading(tmp_path):
    """Friction on rebound only: the compression line's interval includes zero, the rebound one does not."""
    v = np.linspace(0.1, 1.2, 12)
    scatter = 3.0 * np.array([1, -1, -1, 1] * 3)  # deterministic, orthogonal to neither 1 nor v
    path = _write(
        tmp_path / "one-sided.csv", {"compression": (-v, -336.0 * v + scatter), "rebound": (v, 700 * v + 15.0)}
    )
    r = _results(path)
    _, intercept, _, intercept_se, _ = exact_fit(-v, -336.0 * v + scatter)
    t = t_quantile(0.975, v.size - 2)
    assert intercept - t * intercept_se < 0 < intercept + t * intercept_se  # the reference: it includes zero
    assert (r.c_intercept_reading, r.c_comp_intercept_reading) == (WITH_FRICTION, "includes zero")


def test_a_rebound_only_file(tmp_path):
    strokes = _read(COMMITTED)
    path = _write(tmp_path / "rebound only.csv", {"rebound": strokes["rebound"]})
    r = _results(path)
    assert r.c_fit == pytest.approx(exact_fit(*strokes["rebound"])[0], rel=1e-12)
    texts = ("c_comp_text", "c_comp_bend_text")  # the phrases that say the stroke is missing
    comp = [f.name for f in r.__dataclass_fields__.values() if f.name.startswith("c_comp_") and f.name not in texts]
    assert comp and all(getattr(r, name) is None for name in comp)
    assert r.c_comp_bend_text == "no test: the file has no compression stroke"
    assert r.c_ratio is None and "compression" not in r.fits
    assert r.c_comp_text == "not measured, as the file has no compression stroke"
    assert "no compression stroke" in r.c_comp_text
    assert r.c_larger == "only the rebound stroke is in the file"
    assert r.c_familywise == pytest.approx(0.05, rel=1e-12)
    assert list(r.strokes["stroke"]) == ["rebound"]
    assert r.c_max_speed == max(strokes["rebound"][0])
    assert r.damper_csv == str(path)


def test_a_harder_damper_in_mm_per_s_whose_compression_damps_more(tmp_path):
    """The end-to-end test's second damper: compression 1800, rebound 1500 N s/m, 20 N offsets, noise."""
    rng = np.random.default_rng(8608)
    v = np.linspace(0.05, 1.0, 12)
    strokes = {}
    for stroke, c, sign in (("compression", 1800.0, -1.0), ("rebound", 1500.0, 1.0)):
        strokes[stroke] = (sign * v, sign * (c * v + 20.0) + rng.normal(0.0, 5.0, v.size))
    path = _write(tmp_path / "hard `damper` $v$.csv", strokes, "stroke,velocity_mm_per_s,force_N", v_scale=1e3)
    r = _results(path)
    c, c_comp = exact_fit(*strokes["rebound"])[0], exact_fit(*strokes["compression"])[0]
    assert r.c_fit == pytest.approx(c, rel=1e-9) and r.c_comp_fit == pytest.approx(c_comp, rel=1e-9)
    assert r.c_paper_where == "outside"
    assert r.c_larger == f"the compression damping is the larger, {c_comp / c:.2f} times the rebound damping"
    assert "rebound damping is" not in r.c_larger  # the end-to-end test's false-for-other-data sentence
    assert r.units_note == "velocity_mm_per_s to velocity_m_per_s (× 0.001)"
    assert r.bench_status == "files of your own, not the committed reconstruction"
    assert r.damper_csv == str(path) and isinstance(r.damper_csv, Name)
    assert r.c_max_speed == pytest.approx(1.0)


def test_forces_in_kn_under_a_newton_header_are_warned_of(tmp_path):
    strokes = {s: (v, [f / 1e3 for f in force]) for s, (v, force) in _read(COMMITTED).items()}
    r = _results(_write(tmp_path / "kN.csv", strokes))
    assert r.warnings and "kN.csv" in r.warnings[0] and "force_kN" in r.warnings[0]


def test_the_chapter_does_not_read_the_spring_file(tmp_path):
    """A spring file that any loader would reject: the chapter's results are computed without it."""
    broken = tmp_path / "broken spring.csv"
    broken.write_text("this is not a spring test\n")
    r = _results(COMMITTED, SUSPENSION_SPRING_CSV=str(broken))
    assert r.c_n == 12
    from suspension.chapters import spring_test
    from suspension.data import DataError

    with pytest.raises(DataError):  # the file is broken indeed
        spring_test.results(inputs.current({"SUSPENSION_SPRING_CSV": str(broken)}))


def test_the_phrases_choose_by_the_numbers():
    from types import SimpleNamespace

    line = lambda lo, hi: SimpleNamespace(intercept_ci=(lo, hi))  # noqa: E731
    assert damper_test.intercept_phrase(line(-9.0, -2.0), "compression") == WITH_FRICTION
    assert (
        damper_test.intercept_phrase(line(-9.0, -2.0), "rebound") == "excludes zero, with the sign opposite to friction"
    )
    assert damper_test.intercept_phrase(line(-1.0, 3.0), "compression") == "includes zero"
    assert damper_test.intercept_phrase(line(0.0, 3.0), "rebound") == "includes zero"  # an end at zero
    assert damper_test.comparison(700.0, 698.0) == "the two strokes damp alike, to two decimals"
    assert damper_test.comparison(700.0, 690.0).startswith("the rebound damping is the larger, 1.01 times")
    assert damper_test.comparison(690.0, 700.0).startswith("the compression damping is the larger, 1.01 times")
    assert damper_test.familywise(3) == pytest.approx(1 - 0.95**3)


def test_every_pasted_field_is_a_number_an_interval_or_a_short_phrase(tmp_path):
    strokes = _read(COMMITTED)
    for r in (_results(COMMITTED), _results(_write(tmp_path / "r.csv", {"rebound": strokes["rebound"]}))):
        for name in r.__dataclass_fields__:
            value = getattr(r, name)
            if isinstance(value, str | int | float | tuple) and not (
                isinstance(value, tuple) and not name.endswith("_ci")
            ):
                shown = report.rendered(name, value)
                assert len(str(shown).split()) <= report.MAX_WORDS or name.endswith(report.NAME_KEYS), name
    r = _results(COMMITTED)
    shown = {
        name: report.rendered(name, getattr(r, name))
        for name in ("c_fit", "c_fit_ci", "c_intercept_ci", "c_max_speed", "c_familywise", "c_digressive_intercept")
    }
    assert shown == {
        "c_fit": "697.8\xa0N\xa0s/m",
        "c_fit_ci": "692.3 to 703.3\xa0N\xa0s/m",
        "c_intercept_ci": "11.6 to 19.7\xa0N",
        "c_max_speed": "1.20\xa0m/s",
        "c_familywise": "9.8\xa0%",
        "c_digressive_intercept": "75.5\xa0N",
    }


def test_the_stroke_table_renders_each_value_as_the_prose_does():
    r = _results(COMMITTED)
    rows = r.strokes.set_index("stroke")
    assert rows.loc["rebound", "c (N s/m)"] == ("697.8", "692.3 to 703.3")
    assert rows.loc["compression", "F_0,d (N)"] == ("−14.7", "−19.9 to −9.5")
    assert rows.loc["compression", "shape"] == "digressive" and rows.loc["rebound", "shape"] == "linear"
    assert rows.loc["rebound", "n"] == "12" and rows.loc["compression", "p"] == "0.028"
    assert str(report.Table(r.strokes))  # the book's table accepts it


def test_figure_3_names_the_file_literally_and_renders_c_through_the_quantities(tmp_path):
    from suspension import paper, plots

    strokes = _read(COMMITTED)
    r = _results(_write(tmp_path / "a $b$ file.csv", strokes))
    fig = plots.damper_figure(r.data, r.fits, source=r.damper_csv, paper_c=paper.C)
    (legend,) = fig.legends  # above the panels
    labels = [t.get_text() for t in legend.get_texts()]
    escaped = r"a \$b\$ file.csv"  # the file's name without its folders (the page gives the path), $ escaped
    # one entry a stroke (its points drawn on its line), and the paper's line
    assert labels == [
        f"rebound ({escaped}): c = 697.8\xa0N\xa0s/m",
        "the paper's printed c = 700\xa0N\xa0s/m",
        f"compression ({escaped}): c = 336.2\xa0N\xa0s/m",
    ]
    fig.canvas.draw()  # mathtext would fail on an unescaped "$b$ file" only when drawn


def test_the_data_are_listed_to_the_precision_the_file_gives():
    """Forces recorded to 1 N are listed as −42, not −42.0; speeds to 0.001 m/s with three decimals."""
    with open(COMMITTED, newline="") as f:
        rows = list(csv.DictReader(f))
    table = _results(COMMITTED).table
    assert table["force F (N)"].tolist() == [r["force_N"].replace("-", "−") for r in rows]
    assert table["piston speed v (m/s)"].tolist() == [r["velocity_m_per_s"].replace("-", "−") for r in rows]
