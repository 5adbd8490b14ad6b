"""The small helpers: stable glue values, computed prose, and the book extension's script clean-up."""

import pathlib

import pytest

from suspension import report

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (3065.7971432448894, 3065.79714324),
        (1 / 3, 0.333333333333),
        (-0.0, 0.0),
        (12, 12.0),
        (1e-300 / 3, 3.33333333333e-301),
    ],
)
def test_stable_rounds_to_twelve_digits(value, expected):
    assert report.stable(value) == expected


def test_stable_leaves_other_values_alone():
    assert report.stable("text") == "text"
    assert report.stable(True) is True


def test_book_extension_drops_the_cdn_thebe_script():
    from sphinx.builders.html._assets import _JavaScript

    book_build = load_extension("book_build")
    thebe = _JavaScript("", body='const THEBE_JS_URL = "https://unpkg.com/thebe"')
    keep = _JavaScript("_static/a.js")
    context = {
        "script_files": [thebe, keep, thebe, _JavaScript("_static/a.js"), _JavaScript("_static/sphinx-thebe.js")]
    }
    book_build._clean_scripts(None, "page", "page.html", context, None)
    assert [s.filename for s in context["script_files"]] == ["_static/a.js"]


def test_prose_glues_markdown_and_plain_text():
    prose = report.Prose("read `mine.csv`, **not** the reconstruction")
    assert prose._repr_markdown_() == "read `mine.csv`, **not** the reconstruction"
    assert repr(prose) == "read mine.csv, not the reconstruction"


def test_count_agrees_with_its_noun():
    assert [report.count(n, "claim") for n in (0, 1, 2)] == ["0 claims", "1 claim", "2 claims"]
    assert report.count(1, "mass", "masses") == "1 mass" and report.count(7, "mass", "masses") == "7 masses"


def test_interval_sentence_follows_the_interval():
    from types import SimpleNamespace

    inside = report.interval_sentence(SimpleNamespace(slope_ci=(690.0, 710.0), level=0.95), 700, "N s/m", "c")
    outside = report.interval_sentence(SimpleNamespace(slope_ci=(1480.0, 1530.0), level=0.95), 700, "N s/m", "c")
    edge = report.interval_sentence(SimpleNamespace(slope_ci=(700.0, 710.0), level=0.9), 700, "N s/m", "c")
    assert "inside the 95 %" in inside and "outside" not in inside
    assert "outside the 95 %" in outside and "do not give the paper's value" in outside
    assert "inside the 90 %" in edge
    exact = report.interval_sentence(SimpleNamespace(slope_ci=(700.0 + 1e-13, 700.0 + 2e-13), level=0.95), 700, "", "c")
    assert "inside" in exact  # exactly linear data: an interval of zero width, off by rounding
    assert "outside" in report.interval_sentence(SimpleNamespace(slope_ci=(700.01, 700.02), level=0.95), 700, "", "c")


def test_intervals_sentence_joins_slopes_that_agree_and_parts_those_that_do_not():
    from types import SimpleNamespace

    k_in, k_out = (SimpleNamespace(slope_ci=ci, level=0.95) for ci in ((3000.0, 3100.0), (20000.0, 21000.0)))
    c_in, c_out = (SimpleNamespace(slope_ci=ci, level=0.95) for ci in ((690.0, 710.0), (1480.0, 1530.0)))
    k, c = (3065, "N/m", "k"), (700, "N s/m", "c")
    assert report.intervals_sentence([(k_in, *k), (c_in, *c)]) == (
        "The paper's k = 3065 N/m and c = 700 N s/m lie inside the 95 % confidence intervals of their fits."
    )
    assert report.intervals_sentence([(k_out, *k), (c_out, *c)]) == (
        "The paper's k = 3065 N/m and c = 700 N s/m lie outside the 95 % confidence intervals of their fits: "
        "these data do not give the paper's values."
    )
    assert report.intervals_sentence([(k_in, *k), (c_out, *c)]) == (
        "The paper's k = 3065 N/m lies inside the 95 % confidence interval. The paper's c = 700 N s/m lies "
        "outside the 95 % confidence interval: these data do not give the paper's value."
    )
    with pytest.raises(ValueError, match=r"different confidence levels: \[0.9, 0.95\]"):
        report.intervals_sentence([(k_in, *k), (SimpleNamespace(slope_ci=(690.0, 710.0), level=0.9), *c)])


def test_curvature_sentence_follows_the_test():
    from suspension.fit import ALPHA, curvature

    x = [0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
    straight = curvature(x, [0.0, 30.1, 59.8, 90.2, 119.9, 150.1, 180.0])
    bowed = curvature(x, [0.0, 30.5, 62.0, 94.5, 128.0, 162.5, 198.0])
    say = lambda test: report.curvature_sentence(test, "progressive", "degressive", ALPHA)  # noqa: E731
    assert not straight.significant and "no significant bend" in say(straight) and "progressive" not in say(straight)
    assert bowed.significant and bowed.q > 0 and "progressive" in say(bowed) and "no significant" not in say(bowed)
    assert "false positive" not in say(bowed)
    # on data generated from a line, a significant bend is the test's false positive, and said to be one
    made = report.curvature_sentence(bowed, "progressive", "degressive", ALPHA, generated_linear=True)
    assert (
        "false positive, which the test gives one time in 20" in made and "would mean that they are progressive" in made
    )
    assert report.curvature_sentence(straight, "progressive", "degressive", ALPHA, generated_linear=True) == say(
        straight
    )


def test_the_package_exposes_its_public_modules():
    import pathlib as _pathlib

    import suspension

    modules = {p.stem for p in _pathlib.Path(suspension.__file__).parent.glob("*.py") if not p.stem.startswith("_")}
    assert set(suspension.__all__) == modules
    assert all(hasattr(suspension, name) for name in modules)


def test_line_fits_compare_by_value():
    from suspension.fit import line_fit

    a = line_fit([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 3.1])
    b = line_fit([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 3.1])
    c = line_fit([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 3.2])
    assert a == b and a != c and a != "a fit"


@pytest.mark.parametrize(
    ("values", "decimals"),
    [
        ([1.0], 2),  # three significant digits of the smallest non-zero value: 1.00
        ([0.0, 0.5, float("inf")], 3),  # zeros and infinities do not count: 0.500
        ([123.0, 4567.0], 0),  # never fewer than none
        ([1e-9], 6),  # never more than six
        ([0.0], 0),
        ([], 0),
    ],
)
def test_decimals_give_three_significant_digits_of_the_smallest_value(values, decimals):
    assert report._decimals(values) == decimals


def test_an_interval_of_zero_width_contains_its_printed_value_up_to_rounding():
    from types import SimpleNamespace

    def inside(lo, hi, printed):
        return "lies inside" in report.interval_sentence(
            SimpleNamespace(slope_ci=(lo, hi), level=0.95), printed, "N/m", "k"
        )

    assert inside(0.0, 0.0, 0.0)
    assert inside(3065 * (1 + 1e-10), 3065 * (1 + 1e-10), 3065.0)  # rounding: 1e-9 relative
    assert not inside(3065 * (1 + 1e-8), 3065 * (1 + 1e-8), 3065.0)


@pytest.mark.parametrize(("q", "shape"), [(0.5, "bent up"), (-0.5, "bent down")])
def test_the_sign_of_a_significant_bend_names_its_shape(q, shape):
    from types import SimpleNamespace

    test = SimpleNamespace(significant=True, p_value=0.001, q=q)
    assert f"the data are {shape}," in report.curvature_sentence(test, "bent up", "bent down", 0.05)
