"""The small helpers: what the notebooks paste into the book, tables, and the book extension's script clean-up."""

import pathlib

import pytest

from suspension import report

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]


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


def test_the_package_exposes_its_public_modules():
    import pathlib as _pathlib

    import suspension

    modules = {p.stem for p in _pathlib.Path(suspension.__file__).parent.glob("*.py") if not p.stem.startswith("_")}
    book_only = {"plots", "report"}  # imported by the notebooks, not by `import suspension`
    assert set(suspension.__all__) == modules - book_only
    assert all(hasattr(suspension, name) for name in modules - book_only)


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


def _shown(text):
    """What {glue:text} shows for a pasted value: MyST-NB's own reading of its plain text."""
    from myst_nb.core.variables import format_plain_text

    return format_plain_text(repr(text), "")


@pytest.mark.parametrize(
    "text",
    [
        "697.8\xa0N\xa0s/m",
        "0.24990",
        "1.00",
        "13",
        "−0.03\xa0N",
        "None",
        "'quoted'",
        "1e5",
        "a b",
        "1.2 × 10⁻⁷",
        "{[1]: 2}",
        "{{}: 1}",
    ],
)
def test_a_pasted_text_is_shown_exactly_as_it_was_pasted(text):
    assert _shown(report.Text(text)) == text


def test_paste_renders_numbers_intervals_and_phrases_and_refuses_sentences():
    from suspension.chapters.bench import Name

    assert report.rendered("k_fit", 3065.7971) == "3065.8\xa0N/m"
    assert report.rendered("c_fit_ci", (690.04, 705.46)) == "690.0 to 705.5\xa0N\xa0s/m"
    assert report.rendered("k_bend", "no significant bend") == "no significant bend"
    with pytest.raises(ValueError, match="at most 12 words"):
        report.rendered("k_text", "The paper's k = 3065 N/m lies inside the 95 % confidence interval of the fit.")
    long_name = Name("a b c d e f g h i j k l m n o.csv")
    assert report.rendered("spring_csv", long_name) == long_name  # a name has no word limit
    with pytest.raises(ValueError, match="a key ending in"):
        report.rendered("k_bend", long_name)
    with pytest.raises(KeyError, match="not a key quantity"):
        report.rendered("no_such_quantity", 1.0)
    figure = object()
    assert report.rendered("fig-x", figure) is figure


def test_paste_results_pastes_fields_families_and_intervals_and_skips_the_rest(monkeypatch):
    import dataclasses

    pasted = {}
    monkeypatch.setattr(report, "paste", lambda name, value: pasted.setdefault(name, report.rendered(name, value)))

    @dataclasses.dataclass(frozen=True)
    class Results:
        k_fit: float
        k_fit_ci: tuple
        k_bend: str
        sag: dict
        frame: object
        c_comp_fit: object
        masses: tuple
        sag_ci: dict

    report.paste_results(
        Results(
            3065.79,
            (3059.3, 3072.3),
            "a bend",
            {"shock": 0.139, ("fig5", "A"): 2.03},
            [],
            None,
            (30.0, 40.0),
            {"shock": (0.13885139451092587, 0.13943790844568854)},
        )
    )
    assert pasted == {
        "k_fit": "3065.8\xa0N/m",
        "k_fit_ci": "3059.3 to 3072.3\xa0N/m",
        "k_bend": "a bend",
        "sag_shock": "139.0\xa0mm",
        "sag_fig5_A": "2030\xa0mm",  # the family of sag_fig5, which has its own digits
        "sag_ci_shock": "138.9 to 139.4\xa0mm",  # an item of a dict of intervals, at the book's digits
    }


def test_a_pair_of_numbers_not_named_as_an_interval_is_refused():
    """A pair would be stored with all its digits, which differ in the last bits between machines."""
    with pytest.raises(ValueError, match="pasted as an interval"):
        report.rendered("sag_shock", (0.1388, 0.1394))


def test_warnings_are_escaped_in_the_page():
    shown = report.Warnings(["the file <img src=x onerror=alert(1)>.csv: k is 20 N/m"])
    assert "<img" not in shown._repr_html_() and "&lt;img src=x" in shown._repr_html_()
    assert repr(shown) == "WARNING: the file <img src=x onerror=alert(1)>.csv: k is 20 N/m"


def _displayed(glue, name, value):
    """The outputs that ``glue(name, value)`` displays in an IPython shell: (data, metadata) pairs."""
    from IPython.core.interactiveshell import InteractiveShell
    from IPython.utils.capture import capture_output

    InteractiveShell.instance()
    with capture_output() as captured:
        glue(name, value)
    return [(out.data, out.metadata) for out in captured.outputs]


@pytest.mark.parametrize(
    "value",
    ["text", "table", "figure"],
)
def test_a_pasted_value_is_displayed_as_myst_nb_s_glue_displays_it(value):
    import pandas as pd
    from myst_nb import glue

    if value == "text":
        value = report.Text("3065.8 N/m")
    elif value == "table":
        value = report.Table(pd.DataFrame({"m (kg)": [30.0, 640.0], "overdamped": [True, False]}))
    else:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        value, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
    ours = _displayed(report._glue, "key", value)
    theirs = _displayed(lambda n, v: glue(n, v, display=False), "key", value)
    assert ours == theirs and ours and all(k.startswith(report.GLUE_PREFIX) for k in ours[0][0])


def test_pasting_does_not_import_nbformat():
    """A kernel that pastes skips nbformat, whose schema checks compile grammars for 1.8 s on import."""
    import subprocess
    import sys

    script = """
import sys
from IPython.core.interactiveshell import InteractiveShell
InteractiveShell.instance()
from suspension import report
report.paste("k_fit", 3065.7971)
print(sorted(m for m in ("nbformat", "jsonschema", "myst_nb.ext.glue") if m in sys.modules))
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[]"


def test_the_numerics_import_without_matplotlib_or_myst_nb():
    """`import suspension` and every chapter's computation need neither: only the book imports them."""
    import subprocess
    import sys

    script = """
import importlib, pathlib, sys
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("matplotlib", "myst_nb", "IPython"):
            raise ImportError(f"blocked: {name}")
sys.meta_path.insert(0, Block())
import suspension
root = pathlib.Path(suspension.__file__).parent / "chapters"
for path in sorted(root.glob("*.py")):
    importlib.import_module(f"suspension.chapters.{path.stem}")
print("imported", len(list(root.glob("*.py"))))
try:
    import suspension.plots
except ImportError as error:
    print(error)
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("imported ")
    assert run.stdout.splitlines()[1].startswith("blocked: matplotlib")  # the check can fail: the figures need it


def test_a_table_shows_a_name_as_it_is_and_typesets_the_rest():
    import pandas as pd

    from suspension.chapters.bench import Name

    table = report.Table(pd.DataFrame({"variable": [Name("SUSPENSION_SPEED_KMH <b>")], "symbol": ["omega_d"]}))
    html = table._repr_html_()
    # the name escaped and as it is, a line break allowed after each underscore; the symbol typeset
    assert "SUSPENSION_<wbr>SPEED_<wbr>KMH &lt;b&gt;" in html and "<sub>" in html.split("SUSPENSION")[1]
    # marked as a name, which the PDF's check for leftover "$" passes over (book/_ext/pdf_print.py)
    assert '<span class="pasted-name">SUSPENSION_<wbr>SPEED_<wbr>KMH &lt;b&gt;</span>' in html
    assert "SPEED<sub>" not in html and "SUSPENSION_SPEED_KMH <b>" in repr(table)
