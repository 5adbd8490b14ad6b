"""The small helpers: stable glue values and the bench-data locations."""

import pathlib

import pytest

from suspension import paper, report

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


def test_bench_csv_defaults_to_the_committed_data(monkeypatch):
    monkeypatch.delenv("SUSPENSION_SPRING_CSV", raising=False)
    assert paper.bench_csv("spring") == ROOT / "data" / "spring_test.csv"
    assert paper.bench_csv("damper") == ROOT / "data" / "damper_test.csv"


def test_bench_csv_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("SUSPENSION_DAMPER_CSV", str(tmp_path / "mine.csv"))
    assert paper.bench_csv("damper") == tmp_path / "mine.csv"


def test_bench_csv_rejects_other_names():
    with pytest.raises(ValueError, match="which must be 'spring' or 'damper', got 'tyre'"):
        paper.bench_csv("tyre")


def test_book_extension_registers_the_data_and_the_package(monkeypatch, tmp_path):
    """Every page depends on these files, so that editing one re-executes the notebooks."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("book_build", ROOT / "book" / "_ext" / "book_build.py")
    book_build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(book_build)
    monkeypatch.delenv("SUSPENSION_SPRING_CSV", raising=False)
    monkeypatch.setenv("SUSPENSION_DAMPER_CSV", str(tmp_path / "mine.csv"))
    inputs = book_build.inputs()
    assert ROOT / "data" / "spring_test.csv" in inputs
    assert (tmp_path / "mine.csv").resolve() in inputs
    assert ROOT / "suspension" / "model.py" in inputs


def test_book_extension_drops_the_cdn_thebe_script():
    import importlib.util

    from sphinx.builders.html._assets import _JavaScript

    spec = importlib.util.spec_from_file_location("book_build", ROOT / "book" / "_ext" / "book_build.py")
    book_build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(book_build)
    thebe = _JavaScript("", body='const THEBE_JS_URL = "https://unpkg.com/thebe"')
    keep = _JavaScript("_static/a.js")
    context = {
        "script_files": [thebe, keep, thebe, _JavaScript("_static/a.js"), _JavaScript("_static/sphinx-thebe.js")]
    }
    book_build._clean_scripts(None, "page", "page.html", context, None)
    assert [s.filename for s in context["script_files"]] == ["_static/a.js"]
