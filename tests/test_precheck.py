"""make book checks its inputs first (book/_ext/precheck.py): a bad one stops it with its message alone."""

import os
import pathlib
import subprocess
import sys

import pytest

from . import EXTENSIONS, load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]
precheck = load_extension("precheck")


def test_the_committed_inputs_pass():
    assert precheck.problem({}) is None


@pytest.mark.parametrize(
    ("environ", "message"),
    [
        ({"SUSPENSION_ZETA": "abc"}, "SUSPENSION_ZETA='abc': not a number"),
        ({"SOURCE_DATE_EPOCH": "abc"}, "SOURCE_DATE_EPOCH='abc': not a build time"),
        ({"SOURCE_DATE_EPOCH": "1e9"}, "SOURCE_DATE_EPOCH='1e9': not a build time"),
        ({"SUSPENSION_SPRING_CSV": "{bad}"}, "row 3, column displacement_m: 'nan' is not a finite number"),
        ({"SUSPENSION_DAMPER_CSV": "{flat}"}, "the compression damping coefficient is undetermined"),
        ({"SUSPENSION_SPRING_CSV": "{mm}"}, "the spring test deflects 97.97 mm, more than the shock's length, 50 mm"),
    ],
)
def test_a_bad_setting_or_file_is_named(tmp_path, environ, message):
    bad = tmp_path / "spring.csv"
    bad.write_text("force_N,displacement_m\n0,0\n26,nan\n49,0.016\n")
    flat = tmp_path / "damper.csv"
    flat.write_text(
        "stroke,velocity_m_per_s,force_N\n"
        + "".join(f"rebound,{0.1 * i},{70.0 * i}\n" for i in range(1, 7))
        + "".join(f"compression,{-0.1 * i},0\n" for i in range(1, 7))
    )
    mm = tmp_path / "spring_mm.csv"  # the committed test, with SUSPENSION_SHOCK_LENGTH below its 98 mm
    mm.write_text((ROOT / "data" / "spring_test.csv").read_text())
    if "{mm}" in environ.values():
        environ = {**environ, "SUSPENSION_SHOCK_LENGTH": "0.05"}
    environ = {key: value.format(bad=bad, flat=flat, mm=mm) for key, value in environ.items()}
    before = os.environ.get("SOURCE_DATE_EPOCH")
    found = precheck.problem(environ)
    assert found is not None and message in found
    assert os.environ.get("SOURCE_DATE_EPOCH") == before  # the check leaves this process's environment as it was


def test_the_script_prints_one_line_and_no_traceback():
    """numpy itself fails on SOURCE_DATE_EPOCH=abc with a traceback: the check runs before numpy is imported."""
    env = {**os.environ, "SOURCE_DATE_EPOCH": "abc", "PYTHONPATH": str(ROOT)}
    run = subprocess.run(
        [sys.executable, str(EXTENSIONS / "precheck.py")], env=env, capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 1 and run.stdout == ""
    assert run.stderr.splitlines() == [
        "make: the book cannot be built: SOURCE_DATE_EPOCH='abc': not a build time (whole seconds since "
        "1970-01-01, such as 1700000000)"
    ]
    ok = subprocess.run(
        [sys.executable, str(EXTENSIONS / "precheck.py")],
        env={k: v for k, v in env.items() if k != "SOURCE_DATE_EPOCH"},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert (ok.returncode, ok.stdout, ok.stderr) == (0, "", "")


def test_make_book_runs_the_check_before_the_build_and_clean_takes_the_lock():
    makefile = (ROOT / "Makefile").read_text()
    book = makefile[makefile.index("\nbook:") :]
    assert book.index("book/_ext/precheck.py") < book.index("$(JUPYTER_BOOK) build")
    clean = makefile[makefile.index("\nclean:") :].splitlines()[2]
    assert clean.strip().startswith("@$(LOCKED)")
