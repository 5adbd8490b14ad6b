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
