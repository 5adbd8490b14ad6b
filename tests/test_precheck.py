"""make book checks its inputs first (book/_ext/precheck.py): a bad one stops it with its message alone."""

import os
import pathlib
import subprocess
import sys
import time

import pandas as pd
import pytest

from suspension import inputs

from . import EXTENSIONS, load_extension
from .test_inputs import ABSURD

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING, DAMPER = ROOT / "data" / "spring_test.csv", ROOT / "data" / "damper_test.csv"
precheck = load_extension("precheck")


def test_the_committed_inputs_pass():
    assert precheck.problem({}) is None


@pytest.mark.parametrize(
    ("environ", "message"),
    [
        ({"SUSPENSION_ZETA": "abc"}, "SUSPENSION_ZETA='abc': not a number"),
        # in SUSPENSION_ZETA's range, but its Figure 5 mass with the fitted k and c is not (1270 m of sag)
        (
            {"SUSPENSION_ZETA": "0.01"},
            "The damping ratio ζ = 0.01 (SUSPENSION_ZETA) gives Figure 5 a mass c²/(4kζ²) of 397030 kg with the "
            f"fitted k = 3065.8 N/m and c = 697.8 N s/m (from {str(ROOT / 'data' / 'spring_test.csv')!r} and "
            f"{str(ROOT / 'data' / 'damper_test.csv')!r}), outside [1, 1000] kg",
        ),
        # a stiff spring (k = 2e6 N/m): the mass, 0.974 kg, is not rounded to the limit, and the files are named
        (
            {"SUSPENSION_SPRING_CSV": "{stiff}"},
            "of 0.974 kg with the fitted k = 2000000.0 N/m and c = 697.8 N s/m (from '/tmp/",  # the path, cut
        ),
        (
            {"SUSPENSION_SPRING_CSV": "{stiff}", "SUSPENSION_DAMPER_CSV": "{sticky}"},
            "(their critical mass, c²/4k, is 5e-05 kg): check the bench files",
        ),
        ({"SUSPENSION_ZETA": "0.199"}, "with these k and c, set SUSPENSION_ZETA in [0.2, 0.99]"),
        # a mistyped setting was ignored, and the book built with the configured value
        ({"SUSPENSION_ZETTA": "0.5"}, "SUSPENSION_ZETTA is no setting of the book: did you mean SUSPENSION_ZETA?"),
        ({"suspension_masses": "30"}, "suspension_masses is no setting of the book: did you mean SUSPENSION_MASSES?"),
        ({"SUSPENSION_SPRING": "x.csv"}, "did you mean SUSPENSION_SPRING_CSV?"),
        ({"SUSPENSION_INPUT_LOG": "{tmp}/no/such/inputs.jsonl"}, "SUSPENSION_INPUT_LOG='/"),
        ({"SUSPENSION_INPUT_LOG": "{tmp}/no/such/inputs.jsonl"}, ": its folder does not exist (a file of the inputs"),
        ({"SUSPENSION_INPUT_LOG": "{tmp}"}, ": is a directory, not a file (a file of the inputs a kernel reads"),
        ({"SOURCE_DATE_EPOCH": "abc"}, "SOURCE_DATE_EPOCH='abc': not a build time"),
        ({"SOURCE_DATE_EPOCH": "1e9"}, "SOURCE_DATE_EPOCH='1e9': not a build time"),
        # int() reads other scripts' digits and underscores; a build time is ASCII digits
        ({"SOURCE_DATE_EPOCH": "１７００００００００"}, "SOURCE_DATE_EPOCH='１７００００００００': not a build time"),
        ({"SOURCE_DATE_EPOCH": "1_700_000_000"}, "SOURCE_DATE_EPOCH='1_700_000_000': not a build time"),
        ({"SUSPENSION_ZETA": "０.５"}, "SUSPENSION_ZETA='０.５': not a number in ASCII decimal notation"),
        # a newline in a path stays on the message's one line
        ({"SUSPENSION_SPRING_CSV": "{mm}\n"}, "spring_mm.csv\\n' ("),
        ({"SUSPENSION_SPRING_CSV": "{mm}\n"}, " characters): no such file (a relative path is taken from"),
        ({"SUSPENSION_SPRING_CSV": "{bad}"}, "row 3, column displacement_m: 'nan' is not a finite number"),
        (
            {"SUSPENSION_DAMPER_CSV": "{flat}"},
            "column force_N on the compression stroke: the forces are all the same value, 0.0 N",
        ),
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
    stiff = tmp_path / "stiff.csv"  # k = 2e6 N/m: ζ = 0.25 gives Figure 5 c²/(4kζ²) = 0.974 kg with c = 697.8 N s/m
    stiff.write_text("force_N,displacement_m\n" + "".join(f"{2e6 * x:g},{x:g}\n" for x in (0, 0.01, 0.02, 0.03, 0.04)))
    sticky = tmp_path / "sticky.csv"  # c = 20 N s/m: with k = 2e6 N/m, c²/4k = 5e-5 kg, under 1 kg at ζ = 0.01
    sticky.write_text(
        "stroke,velocity_m_per_s,force_N\n"
        + "".join(
            f"{stroke},{sign * v:g},{sign * 20 * v:g}\n"
            for v in (0.1, 0.2, 0.3, 0.4)
            for stroke, sign in (("rebound", 1), ("compression", -1))
        )
    )
    mm = tmp_path / "spring_mm.csv"  # the committed test, with SUSPENSION_SHOCK_LENGTH below its 98 mm
    mm.write_text((ROOT / "data" / "spring_test.csv").read_text())
    if "{mm}" in environ.values():
        environ = {**environ, "SUSPENSION_SHOCK_LENGTH": "0.05", "SUSPENSION_X0": "0.05"}
    names = {"bad": bad, "flat": flat, "mm": mm, "tmp": tmp_path, "stiff": stiff, "sticky": sticky}
    environ = {key: value.format(**names) for key, value in environ.items()}
    message = message.format(**names)
    before = os.environ.get("SOURCE_DATE_EPOCH")
    found = precheck.problem(environ)
    assert found is not None and message in found
    assert os.environ.get("SOURCE_DATE_EPOCH") == before  # the check leaves this process's environment as it was


def test_every_known_setting_and_the_input_log_pass(tmp_path):
    """The check of the names refuses no setting of the book, nor a log in an existing folder."""
    from suspension import inputs

    environ = {setting.variable: "" for setting in inputs.SETTINGS}
    assert inputs.unknown(environ) is None
    assert inputs.log_problem({inputs.LOG_VARIABLE: str(tmp_path / "inputs.jsonl")}) is None
    assert precheck.problem({inputs.LOG_VARIABLE: str(tmp_path / "inputs.jsonl"), "SUSPENSION_ZETA": "0.3"}) is None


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


def test_a_bench_file_named_with_a_newline_and_an_escape_sequence_is_one_line_of_the_script(tmp_path):
    """The adversarial review's repro: a bad bench file whose name holds a colour and a newline before
    "make: everything fine, row 1.csv". The script's message names it escaped, on its one line; it printed the
    name raw, and the terminal showed a red word and a second line saying that all was fine."""
    path = tmp_path / "x\x1b[31mred\x1b[0m\nmake: everything fine, row 1.csv"
    path.write_text("force_N,displacement_m\n0,0\n26,nan\n49,0.016\n")
    env = {**os.environ, "SUSPENSION_SPRING_CSV": str(path), "PYTHONPATH": str(ROOT)}
    env.pop("SOURCE_DATE_EPOCH", None)
    run = subprocess.run(
        [sys.executable, str(EXTENSIONS / "precheck.py")], env=env, capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 1 and run.stdout == ""
    (line,) = run.stderr.splitlines()
    assert line.isprintable(), line
    assert line == (
        f"make: the book cannot be built: {inputs._shown_path(path)}, row 3, column displacement_m: 'nan' is not a "
        "finite number"
    )


def test_make_book_runs_the_check_before_the_build_and_clean_takes_the_lock():
    makefile = (ROOT / "Makefile").read_text()
    book = makefile[makefile.index("\nbook:") :]
    assert book.index("book/_ext/precheck.py") < book.index("$(JUPYTER_BOOK) build")
    clean = makefile[makefile.index("\nclean:") :].splitlines()[2]
    assert clean.strip().startswith("@$(LOCKED)")


# --- absurd but well-formed values (issue 25): one line, exit 1, before numpy is imported -----------


def _run(environ):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SUSPENSION_") and k != "SOURCE_DATE_EPOCH"}
    env.update({"PYTHONPATH": str(ROOT), **environ})
    start = time.perf_counter()
    run = subprocess.run(
        [sys.executable, str(EXTENSIONS / "precheck.py")], env=env, capture_output=True, text=True, timeout=120
    )
    return run, time.perf_counter() - start


@pytest.mark.parametrize(("variable", "value"), ABSURD)
def test_the_script_names_an_absurd_setting_in_one_line(variable, value):
    """Fails if a range is lost (the check passes, exit 0), or the message is no longer the InputError's one line."""
    run, _ = _run({variable: value})
    assert (run.returncode, run.stdout) == (1, "")
    (line,) = run.stderr.splitlines()
    assert line.startswith(f"make: the book cannot be built: {variable}") and f"={value!r}: must be in [" in line


def test_a_scenario_that_leaves_a_shock_too_little_mass_stops_the_check():
    """Every setting in range, their sprung mass per shock (0.5 kg) not: the check reads it, as the chapters do.
    Fails if precheck stops reading mass_per_shock (the build would then fail inside a notebook)."""
    environ = {"SUSPENSION_MACHINE_MASS": "20", "SUSPENSION_RIDER_MASS": "0", "SUSPENSION_REAR_SHARE": "0.1"}
    environ.update({"SUSPENSION_UNSPRUNG_MASS": "1", "SUSPENSION_REAR_SHOCKS": "2"})
    found = precheck.problem(environ)
    assert found is not None and found.startswith("the scenario's sprung mass per rear shock") and "= 0.5 kg" in found


def test_a_hundred_thousand_masses_are_refused_in_one_short_line():
    """The adversarial run's 10^5 masses (too long for one variable of a command's environment: 128 KiB)."""
    found = precheck.problem({"SUSPENSION_MASSES": ",".join(["50"] * 10**5)})
    assert "100000 masses, at most 10 allowed" in found and len(found) < 300


@pytest.mark.parametrize(
    ("spring_scale", "damper_scale", "message"),
    [
        (1e9, 1, ", row 3, column force_N: 26000000000.0 N is over 1e+06 N, more than any bench loads"),
        (1e-6, 1, ": the spring rate k is 0.00307 N/m, outside the range allowed, 1 to 1e+09 N/m"),
        (1, 1e9, ", row 2, column force_N: -42000000000.0 N is below -1e+06 N, more than any bench loads"),
        (1, 1e-6, ": the rebound damping coefficient is 0.000698 N s/m, outside the range allowed, 0.01 to 1e+08"),
    ],
)
def test_bench_forces_scaled_beyond_any_vehicle_stop_the_check_naming_the_file(
    tmp_path, spring_scale, damper_scale, message
):
    """The issue's forces scaled by 1e9 or 1e-6: fitted, they hung or crashed later chapters. Fails if the loaders
    lose their limit on forces (suspension.data.MAX_FORCE: 1e9 times the committed forces) or the fits theirs
    (suspension.data.SPRING_RATE_LIMITS, DAMPING_LIMITS: 1e-6 times)."""
    environ = {}
    for name, scale, variable in ((SPRING, spring_scale, "SPRING"), (DAMPER, damper_scale, "DAMPER")):
        if scale != 1:
            path = tmp_path / f"scaled {name.name}"
            frame = pd.read_csv(name)
            frame["force_N"] = frame["force_N"] * scale
            frame.to_csv(path, index=False)
            environ[f"SUSPENSION_{variable}_CSV"] = str(path)
    found = precheck.problem(environ)
    # the loaders' and the fits' messages quote the path as the settings' do
    assert found is not None and found.startswith(f"{inputs._shown_path(path)}{message}")


@pytest.mark.timing
def test_an_absurd_setting_is_named_in_well_under_a_second():
    """The settings are checked before numpy, pandas and scipy are imported: about 0.15 s on an idle machine."""
    for variable, value in ABSURD:
        run, seconds = _run({variable: value})
        assert run.returncode == 1 and seconds < 1.0, (variable, value, seconds)
