"""The inputs of the book: one place, the environment over the configuration, tracked by content."""

import json
import os
import pathlib
import re
import shutil

import pytest

from suspension import data, inputs, paper, scenario

ROOT = pathlib.Path(__file__).resolve().parents[1]
SPRING = ROOT / "data" / "spring_test.csv"
DAMPER = ROOT / "data" / "damper_test.csv"


def test_configured_values_are_the_papers_and_the_scenarios():
    now = inputs.current({})
    assert now.spring_csv == SPRING and now.damper_csv == DAMPER
    assert now.masses == (30.0, 40.0, 50.0) and now.zeta == paper.FIG5_ZETA
    assert set(now.masses) == {*paper.FIG4_MASSES, paper.CRITICAL_MASS}
    assert (now.x0, now.v0) == (paper.X0, paper.V0)
    assert now.speed_kmh == scenario.SPEED_KMH and now.roads == scenario.ROAD_CLASSES
    assert now.rear_shocks == scenario.REAR_SHOCKS and now.seed == scenario.SEED
    # the scenario as suspension/scenario.py documents it: 50 km/h on classes A to C, two shocks,
    # a 150 kN/m tyre, the random roads seeded with 2023
    assert (now.speed_kmh, now.roads, now.rear_shocks) == (50.0, ("A", "B", "C"), 2)
    assert (now.tyre_stiffness, now.seed) == (150e3, 2023)
    # (100 + 70) kg x 0.6 - 15 kg, over two shocks
    assert now.mass_per_shock == pytest.approx(43.5, rel=1e-15)
    assert now.speed == pytest.approx(50 / 3.6, rel=1e-15)


def test_the_environment_overrides_every_setting(tmp_path):
    spring = tmp_path / "mine.csv"
    spring.write_text("force_N,displacement_m\n")
    environ = {
        "SUSPENSION_SPRING_CSV": str(spring),
        "SUSPENSION_MASSES": "35, 45",
        "SUSPENSION_ZETA": "0.3",
        "SUSPENSION_X0": "0.05",
        "SUSPENSION_V0": "-0.2",
        "SUSPENSION_MACHINE_MASS": "150",
        "SUSPENSION_RIDER_MASS": "0",
        "SUSPENSION_REAR_SHARE": "1",
        "SUSPENSION_UNSPRUNG_MASS": "20",
        "SUSPENSION_REAR_SHOCKS": "1",
        "SUSPENSION_SPEED_KMH": "72",
        "SUSPENSION_TYRE_STIFFNESS": "180000",
        "SUSPENSION_ROADS": "d,E",
        "SUSPENSION_SEED": "7",
        "SUSPENSION_MOTION_RATIO": "0.8",
        "SUSPENSION_SHOCK_LENGTH": "0.4",
    }
    now = inputs.current(environ)
    assert now.spring_csv == spring.resolve() and now.damper_csv == DAMPER
    assert now.masses == (35.0, 45.0) and now.zeta == 0.3 and (now.x0, now.v0) == (0.05, -0.2)
    assert now.mass_per_shock == 130.0 and now.speed == 20.0
    assert now.roads == ("D", "E") and now.seed == 7 and now.rear_shocks == 1
    assert now.tyre_stiffness == 180e3 and now.tyre_stiffness_per_shock == 180e3
    assert now.unsprung_mass_per_shock == 20.0
    assert now.motion_ratio == 0.8 and now.shock_length == 0.4
    assert {s.variable for s in inputs.SETTINGS} == set(environ) | {"SUSPENSION_DAMPER_CSV"}


def test_a_relative_path_is_taken_from_the_project_folder_wherever_python_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "spring_test.csv").write_text("not the project's\n")
    assert inputs.resolve("spring_csv", {"SUSPENSION_SPRING_CSV": "data/spring_test.csv"}) == SPRING
    assert inputs.resolve("spring_csv", {"SUSPENSION_SPRING_CSV": "./data/../data/spring_test.csv"}) == SPRING


@pytest.mark.parametrize(
    ("variable", "value", "message"),
    [
        ("SUSPENSION_SPRING_CSV", "", "SUSPENSION_SPRING_CSV is set but empty"),
        ("SUSPENSION_DAMPER_CSV", "  ", "SUSPENSION_DAMPER_CSV is set but empty"),
        ("SUSPENSION_SPRING_CSV", "no/such.csv", "SUSPENSION_SPRING_CSV='no/such.csv': no such file"),
        ("SUSPENSION_DAMPER_CSV", "data", "SUSPENSION_DAMPER_CSV='data': is a directory"),
        ("SUSPENSION_MASSES", "30,,50", "SUSPENSION_MASSES='30,,50': give masses in kg"),
        ("SUSPENSION_MASSES", "30,-4", r"SUSPENSION_MASSES \(item 2\)='-4': must be in \[1, 1000\] kg"),
        ("SUSPENSION_ZETA", "0", r"SUSPENSION_ZETA='0': must be in \[0.01, 0.99\]"),
        (
            "SUSPENSION_ZETA",
            "1.5",
            r"SUSPENSION_ZETA='1.5': must be in \[0.01, 0.99\]: Figure 5 is an underdamped decay",
        ),
        ("SUSPENSION_ZETA", "1", r"SUSPENSION_ZETA='1': must be in \[0.01, 0.99\]"),
        ("SUSPENSION_X0", "0", "SUSPENSION_X0='0': must not be 0"),
        ("SUSPENSION_X0", "abc", "SUSPENSION_X0='abc': not a number"),
        ("SUSPENSION_V0", "nan", "SUSPENSION_V0='nan': not a finite number"),
        ("SUSPENSION_REAR_SHARE", "1.5", r"SUSPENSION_REAR_SHARE='1.5': must be in \[0.1, 1\]"),
        ("SUSPENSION_REAR_SHOCKS", "1.5", "SUSPENSION_REAR_SHOCKS='1.5': not a whole number"),
        ("SUSPENSION_ROADS", "A,Z", "SUSPENSION_ROADS='A,Z': road classes are ISO 8608 letters"),
        ("SUSPENSION_SEED", "-1", r"SUSPENSION_SEED='-1': must be in \[0, 4294967295\]"),
    ],
)
def test_a_bad_input_names_its_variable_and_value(variable, value, message):
    with pytest.raises(inputs.InputError, match=message):
        inputs.current({variable: value})


def test_a_scenario_without_sprung_mass_is_refused_naming_the_settings_to_change():
    now = inputs.current({"SUSPENSION_MACHINE_MASS": "20", "SUSPENSION_RIDER_MASS": "0"})
    with pytest.raises(inputs.InputError) as err:
        _ = now.mass_per_shock
    assert str(err.value) == (
        "the scenario leaves no sprung mass on the rear shocks: (20 + 0) kg x 0.6 - 15 kg = -3 kg (set by "
        "SUSPENSION_MACHINE_MASS, SUSPENSION_RIDER_MASS, SUSPENSION_REAR_SHARE and SUSPENSION_UNSPRUNG_MASS: raise "
        "the first three or lower the unsprung mass)"
    )


@pytest.mark.parametrize(("x0", "length"), [("-1", "0.1"), ("0.36", "0.35"), ("-0.1", "0.0999")])
def test_an_initial_displacement_longer_than_the_shock_is_refused(x0, length):
    """Each in its range, together no suspension: |x0| beyond the length of the shock that travels it."""
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_X0": x0, "SUSPENSION_SHOCK_LENGTH": length})
    assert str(err.value) == (
        f"SUSPENSION_X0={x0!r}: the initial displacement, {abs(float(x0)):g} m, is more than the shock can travel, "
        f"its length {float(length):g} m (SUSPENSION_SHOCK_LENGTH={length!r}): set a smaller SUSPENSION_X0 or a "
        "longer SUSPENSION_SHOCK_LENGTH"
    )


@pytest.mark.parametrize(("x0", "length"), [("-0.1", "0.1"), ("0.1", "0.1"), ("1", "3")])
def test_an_initial_displacement_up_to_the_shock_length_is_accepted(x0, length):
    now = inputs.current({"SUSPENSION_X0": x0, "SUSPENSION_SHOCK_LENGTH": length})
    assert (now.x0, now.shock_length) == (float(x0), float(length))


def test_the_configured_x0_is_named_when_a_short_shock_refuses_it():
    with pytest.raises(inputs.InputError, match=r"^SUSPENSION_X0='0.1': the initial displacement, 0.1 m, is more"):
        inputs.current({"SUSPENSION_SHOCK_LENGTH": "0.05"})


@pytest.mark.parametrize(
    ("variable", "value", "message"),
    [
        ("SUSPENSION_MASSES", "30,30,50", "the mass 30 kg is given twice (items 1 and 2): each mass is one curve"),
        ("SUSPENSION_MASSES", "30, 50, 30.0", "the mass 30 kg is given twice (items 1 and 3)"),
        ("SUSPENSION_ROADS", "A,a", "road class A is given twice (items 1 and 2): each class is one road"),
        ("SUSPENSION_ROADS", "B,C,D,c", "road class C is given twice (items 2 and 4)"),
    ],
)
def test_a_mass_or_a_road_given_twice_is_refused_naming_it(variable, value, message):
    with pytest.raises(inputs.InputError) as err:
        inputs.current({variable: value})
    assert str(err.value).startswith(f"{variable}={value!r}: {message}")


def _log(tmp_path, monkeypatch):
    log = tmp_path / "inputs.jsonl"
    monkeypatch.setenv(inputs.LOG_VARIABLE, str(log))
    return log


def _records(log):
    return [json.loads(line) for line in log.read_text().splitlines()]


def test_only_the_inputs_read_are_recorded(tmp_path, monkeypatch):
    log = _log(tmp_path, monkeypatch)
    now = inputs.current({})
    assert not log.exists()  # resolving records nothing
    _ = now.spring_csv, now.masses
    assert _records(log) == [
        {"setting": "spring_csv", "value": str(SPRING)},
        {"setting": "masses", "value": [30.0, 40.0, 50.0]},
    ]


def test_a_loaded_file_is_recorded_with_its_checksum(tmp_path, monkeypatch):
    from suspension.data import load_spring_test

    log = _log(tmp_path, monkeypatch)
    load_spring_test(SPRING)
    assert _records(log) == [{"file": str(SPRING), "sha256": inputs.sha256(SPRING)}]


def test_without_the_log_variable_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.delenv(inputs.LOG_VARIABLE, raising=False)
    monkeypatch.chdir(tmp_path)
    _ = inputs.current({}).spring_csv
    inputs.record_file(SPRING, "0" * 64)
    assert list(tmp_path.iterdir()) == []


def test_changed_reports_a_switch_an_edit_a_removal_and_nothing_else(tmp_path):
    mine = tmp_path / "mine.csv"
    shutil.copy(SPRING, mine)
    records = [
        {"setting": "spring_csv", "value": str(SPRING)},
        {"setting": "masses", "value": [30.0, 40.0, 50.0]},
        {"file": str(mine), "sha256": inputs.sha256(mine)},
    ]
    assert inputs.changed(records, {}) == []
    switched = inputs.changed(records, {"SUSPENSION_SPRING_CSV": str(mine)})
    assert switched == [f"SUSPENSION_SPRING_CSV: {str(SPRING)!r} -> {str(mine.resolve())!r}"]
    assert inputs.changed(records, {"SUSPENSION_MASSES": "30,40"}) == [
        "SUSPENSION_MASSES: [30.0, 40.0, 50.0] -> [30.0, 40.0]"
    ]
    mine.write_text(mine.read_text().replace("\n150,", "\n151,"))
    assert inputs.changed(records, {}) == [f"{inputs._shown_path(mine)}: edited"]
    mine.unlink()
    assert inputs.changed(records, {}) == [f"{inputs._shown_path(mine)}: removed"]
    unusable = inputs.changed(records[:1], {"SUSPENSION_SPRING_CSV": ""})
    assert len(unusable) == 1 and "unusable" in unusable[0]


def test_an_edited_file_is_named_escaped_in_the_reason_to_re_execute(tmp_path):
    """The build log prints the reason ("re-executing notebooks/spring_test: ..."): a newline or an escape
    sequence in the file's name is shown escaped, as in the loaders' messages, not printed."""
    mine = tmp_path / "x\x1b[31mred\nmake: nothing to re-execute.csv"
    shutil.copy(SPRING, mine)
    records = [{"file": str(mine), "sha256": inputs.sha256(mine)}]
    mine.write_text(mine.read_text().replace("\n150,", "\n151,"))
    (reason,) = inputs.changed(records, {})
    assert reason.isprintable() and reason == f"{inputs._shown_path(mine)}: edited"


@pytest.mark.parametrize(
    ("where", "what"), [("missing/inputs.jsonl", "its folder does not exist"), ("", "is a directory")]
)
def test_an_input_log_that_cannot_be_written_is_named_in_one_line(tmp_path, monkeypatch, where, what):
    """It raised a raw FileNotFoundError or IsADirectoryError from inside the kernel."""
    target = str(tmp_path / where) if where else str(tmp_path)
    monkeypatch.setenv(inputs.LOG_VARIABLE, target)
    now = inputs.current({})
    with pytest.raises(inputs.InputError) as caught:
        _ = now.zeta
    assert str(caught.value) == (
        f"SUSPENSION_INPUT_LOG={inputs._shown_path(target)}: {what}{', not a file' if not where else ''} "
        "(a file of the inputs a kernel reads, which the build sets; unset it)"
    )


def test_a_warning_is_recorded_and_returned(tmp_path, monkeypatch):
    log = _log(tmp_path, monkeypatch)
    assert inputs.warn("k = 20 N/m") == "k = 20 N/m"
    assert _records(log) == [{"warning": "k = 20 N/m"}]


def test_the_committed_files_are_known_by_their_checksum_wherever_they_lie(tmp_path):
    copy = tmp_path / "renamed.csv"
    shutil.copy(DAMPER, copy)
    committed, moved = inputs.describe(DAMPER), inputs.describe(copy)
    assert committed.reconstruction and committed.name == "data/damper_test.csv"
    assert "a reconstruction" in committed.label
    assert moved.reconstruction and moved.name == str(copy.resolve())
    copy.write_bytes(copy.read_bytes() + b"\n")  # a blank line at the end: the same data, another file
    edited = inputs.describe(copy)
    assert not edited.reconstruction
    assert edited.label == f"`{copy.resolve()}`"
    assert edited.sha256 != committed.sha256 == inputs.sha256(DAMPER)


def test_the_notebooks_take_their_inputs_from_one_place():
    """No notebook reads a path or an input constant of its own: every one goes through inputs.current()."""
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(path.read_text())["cells"]
        source = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        for stale in ("paper.SPRING_CSV", "paper.DAMPER_CSV", "data/spring_test", "data/damper_test"):
            # code only: the text may name suspension/scenario.py
            assert stale not in source, f"{path.name} uses {stale}"
        assert not re.search(r"\bscenario\.[A-Z]", source), f"{path.name} reads a constant of suspension.scenario"
        if "load_spring_test(" in source or "load_damper_test(" in source:
            assert "inputs.current()" in source, path.name


def test_the_environment_is_not_changed_by_resolving():
    before = dict(os.environ)
    inputs.current()
    assert dict(os.environ) == before


def test_the_quarter_car_takes_each_shock_s_share_of_the_tyre_and_the_unsprung_mass():
    """The scenario: 150 kN/m and 15 kg at the rear wheel, shared by 2 shocks (suspension/scenario.py)."""
    default = inputs.current({})
    assert (default.rear_shocks, default.tyre_stiffness_per_shock, default.unsprung_mass_per_shock) == (2, 75e3, 7.5)
    other = inputs.current({"SUSPENSION_TYRE_STIFFNESS": "180000", "SUSPENSION_UNSPRUNG_MASS": "20"})
    assert (other.tyre_stiffness_per_shock, other.unsprung_mass_per_shock) == (90e3, 10.0)


# --- the ranges of the numeric settings (issue 25: absurd values hung or crashed chapters) ---------

#: The values of the adversarial run that hung or crashed chapters, and a few more of the kind.
ABSURD = [
    ("SUSPENSION_SPEED_KMH", "1e-300"),
    ("SUSPENSION_X0", "1e-320"),  # subnormal
    ("SUSPENSION_REAR_SHOCKS", "1000000"),
    ("SUSPENSION_SHOCK_LENGTH", "1e-9"),
    ("SUSPENSION_TYRE_STIFFNESS", "1e-300"),
    ("SUSPENSION_TYRE_STIFFNESS", "1e300"),
    ("SUSPENSION_MASSES", "1e-300"),
    ("SUSPENSION_MASSES", "1e12"),
    ("SUSPENSION_MACHINE_MASS", "1e-300"),
    ("SUSPENSION_MACHINE_MASS", "1e12"),
    ("SUSPENSION_RIDER_MASS", "1e12"),
    ("SUSPENSION_UNSPRUNG_MASS", "1e-300"),
    ("SUSPENSION_UNSPRUNG_MASS", "1e12"),
    ("SUSPENSION_MOTION_RATIO", "1e-9"),
    ("SUSPENSION_MOTION_RATIO", "1e9"),
    ("SUSPENSION_SEED", str(10**30)),
    ("SUSPENSION_V0", "1e300"),
    ("SUSPENSION_ZETA", "1e-300"),
    ("SUSPENSION_REAR_SHARE", "1e-300"),
]
NUMERIC = [setting for setting in inputs.SETTINGS if setting.allowed is not None]
BY_VARIABLE = {setting.variable: setting for setting in inputs.SETTINGS}


def _named(setting):
    """How a message names the setting's value: a mass of SUSPENSION_MASSES by its item."""
    return f"{setting.variable} (item 1)" if setting.name == "masses" else setting.variable


@pytest.mark.parametrize(("variable", "value"), ABSURD)
def test_an_absurd_value_is_refused_naming_the_variable_the_value_and_the_range(variable, value):
    """Fails if a bound is removed or widened to the value, or the message stops naming any of the three."""
    setting = BY_VARIABLE[variable]
    with pytest.raises(inputs.InputError) as err:
        inputs.current({variable: value})
    assert str(err.value) == f"{_named(setting)}={value!r}: must be in {setting.allowed}: {setting.allowed.why}"


def _ends(setting):
    """The values at the ends of a setting's range (both signs for x0), as text, and just beyond them."""
    allowed = setting.allowed
    if allowed.integer:
        inside, outside = [allowed.low, allowed.high], [allowed.low - 1, allowed.high + 1]
        return [str(v) for v in inside], [str(v) for v in outside]
    step = 1e-9
    inside = [allowed.low, allowed.high]
    outside = [allowed.low - max(abs(allowed.low), 1.0) * step, allowed.high + max(abs(allowed.high), 1.0) * step]
    if allowed.magnitude:
        outside = [allowed.low * (1 - step), allowed.high * (1 + step)]
        inside, outside = inside + [-v for v in inside], outside + [-v for v in outside]
    return [repr(float(v)) for v in inside], [repr(float(v)) for v in outside]


ENDS = [(setting.variable, value) for setting in NUMERIC for value in _ends(setting)[0]]
BEYOND = [(setting.variable, value) for setting in NUMERIC for value in _ends(setting)[1]]


@pytest.mark.parametrize(("variable", "value"), ENDS)
def test_each_end_of_a_range_is_accepted(variable, value):
    """Fails if a bound is tightened past its stated end, or an end is excluded (< for <=)."""
    setting = BY_VARIABLE[variable]
    # |x0| may be no longer than the shock: each end of one is taken with the other at a compatible value
    companion = {"x0": {"SUSPENSION_SHOCK_LENGTH": "3"}, "shock_length": {"SUSPENSION_X0": "0.05"}}
    resolved = getattr(inputs.current({variable: value, **companion.get(setting.name, {})}), setting.name)
    assert resolved == ((float(value),) if setting.name == "masses" else type(resolved)(value))


@pytest.mark.parametrize(("variable", "value"), BEYOND)
def test_a_value_just_beyond_an_end_is_refused(variable, value):
    """A billionth beyond each end (one beyond, for a whole number): fails if a bound is loosened at all."""
    setting = BY_VARIABLE[variable]
    with pytest.raises(
        inputs.InputError, match=re.escape(f"{_named(setting)}={value!r}: must be in {setting.allowed}")
    ):
        inputs.current({variable: value})


def _well_inside(value, allowed):
    """A tenth of the range's width from each end, or a factor of 2 from it (for a range of positive ends)."""
    low, high = allowed.low, allowed.high
    size = abs(value) if allowed.magnitude else value
    linear = min(size - low, high - size) >= 0.1 * (high - low)
    logarithmic = low > 0 and size >= 2 * low and high >= 2 * size
    return linear or logarithmic


def test_the_papers_and_the_scenarios_values_lie_well_inside_the_ranges():
    """Fails if a range is drawn so tight that a configured value (or the paper's Figure 5 mass, or the scenario's
    mass per shock) sits at or near an end. The seed, a label not a quantity, needs only to lie inside."""
    for setting in NUMERIC:
        configured = setting.configured if isinstance(setting.configured, tuple) else (setting.configured,)
        for value in configured:
            assert setting.allowed.low <= abs(value) if setting.allowed.magnitude else setting.allowed.low <= value
            assert setting.name == "seed" or _well_inside(value, setting.allowed), (setting.variable, value)
    assert _well_inside(paper.FIG5_MASS, inputs.MASS) and _well_inside(inputs.current({}).mass_per_shock, inputs.MASS)
    assert _well_inside(paper.FIG5_ZETA, inputs.RANGES["zeta"])


def test_a_setting_with_a_range_says_so_when_set_but_empty():
    with pytest.raises(inputs.InputError, match=r"or give a speed in km/h, in \[1, 400\] km/h$"):
        inputs.current({"SUSPENSION_SPEED_KMH": ""})


def test_the_initial_velocity_is_bounded_by_the_piston_speeds_the_bench_checks_accept():
    from suspension import data

    assert inputs.RANGES["v0"].low == -data.MAX_PISTON_SPEED and inputs.RANGES["v0"].high == data.MAX_PISTON_SPEED


def test_ten_masses_are_accepted_and_a_long_list_is_refused_at_once_in_one_short_line():
    """The adversarial run's 10^5 masses: refused by their count, the value quoted cut to SHOWN characters."""
    ten = ",".join(str(m) for m in range(10, 110, 10))
    assert inputs.current({"SUSPENSION_MASSES": ten}).masses == tuple(float(m) for m in range(10, 110, 10))
    with pytest.raises(inputs.InputError, match=r"^SUSPENSION_MASSES='10,20,.*: 11 masses, at most 10 allowed"):
        inputs.current({"SUSPENSION_MASSES": ten + ",110"})
    many = ",".join(["50"] * 10**5)
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_MASSES": many})
    message = str(err.value)
    assert message.startswith(f"SUSPENSION_MASSES={many[: inputs.SHOWN]!r}... ({len(many)} characters): 100000 masses")
    assert "\n" not in message and len(message) < 300


def test_eight_road_classes_are_accepted_and_a_ninth_is_refused():
    assert inputs.current({"SUSPENSION_ROADS": "A,B,C,D,E,F,G,H"}).roads == tuple("ABCDEFGH")
    with pytest.raises(inputs.InputError, match=r"^SUSPENSION_ROADS='A,B,C,D,E,F,G,H,A': 9 classes, at most 8"):
        inputs.current({"SUSPENSION_ROADS": "A,B,C,D,E,F,G,H,A"})


def test_a_long_value_that_is_no_number_is_quoted_cut():
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_SEED": "1" * 5000})
    assert str(err.value) == f"SUSPENSION_SEED={'1' * inputs.SHOWN!r}... (5000 characters): not a whole number"


def test_a_value_of_sixty_characters_is_quoted_whole_and_one_of_sixty_one_is_cut():
    """SHOWN's documented 60 characters, at its edge, written out: fails if the cut moves by one either way
    (``SHOWN = 61``, ``len(text) < SHOWN``), which the tests above, reading SHOWN, cannot see."""
    sixty = "x" * 60
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_ZETA": sixty})
    assert str(err.value) == "SUSPENSION_ZETA='" + sixty + "': not a number"
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_ZETA": sixty + "y"})
    assert str(err.value) == "SUSPENSION_ZETA='" + sixty + "'... (61 characters): not a number"


# (machine, rider, share, unsprung, shocks) and the sprung mass per shock they leave
LIGHTEST = {"MACHINE_MASS": "20", "RIDER_MASS": "0", "REAR_SHARE": "0.1", "UNSPRUNG_MASS": "1", "REAR_SHOCKS": "1"}
HEAVIEST = {"MACHINE_MASS": "1000", "RIDER_MASS": "100", "REAR_SHARE": "1", "UNSPRUNG_MASS": "100", "REAR_SHOCKS": "1"}


def _scenario(values, **changed):
    return {f"SUSPENSION_{key}": value for key, value in {**values, **changed}.items()}


def test_a_sprung_mass_per_shock_at_either_end_of_the_mass_range_is_accepted():
    """20 kg x 0.1 - 1 kg = 1 kg on one shock; 1100 kg - 100 kg = 1000 kg: the ends of MASS, both taken."""
    assert inputs.current(_scenario(LIGHTEST)).mass_per_shock == 1.0
    assert inputs.current(_scenario(HEAVIEST)).mass_per_shock == 1000.0


@pytest.mark.parametrize(
    ("environ", "per_shock"),
    [
        (_scenario(LIGHTEST, UNSPRUNG_MASS="1.01"), "0.99 kg"),
        (_scenario(LIGHTEST, REAR_SHOCKS="2"), "0.5 kg"),
        (_scenario(HEAVIEST, RIDER_MASS="101"), "1001 kg"),
    ],
)
def test_a_sprung_mass_per_shock_outside_the_mass_range_is_refused_naming_the_settings(environ, per_shock):
    """Each setting is in its range, the mass they leave on a shock is not: fails if mass_per_shock loses its check
    (precheck reads it, so a build stops before any chapter; tests/test_precheck.py)."""
    now = inputs.current(environ)
    with pytest.raises(inputs.InputError) as err:
        _ = now.mass_per_shock
    message = str(err.value)
    assert f"= {per_shock}, must be in {inputs.MASS}" in message
    for variable in ("MACHINE_MASS", "RIDER_MASS", "REAR_SHARE", "UNSPRUNG_MASS", "REAR_SHOCKS"):
        assert f"SUSPENSION_{variable}" in message


@pytest.mark.parametrize(
    ("environ", "sprung", "unsprung"),
    [
        # 1 kg sprung on a 100 kg wheel: each setting, and the sprung mass, in range
        (_scenario(HEAVIEST, RIDER_MASS="0", REAR_SHARE="0.101"), "1 kg", "100 kg / 1 = 100 kg"),
        (_scenario(LIGHTEST, MACHINE_MASS="40", UNSPRUNG_MASS="2.1", REAR_SHOCKS="1"), "1.9 kg", "2.1 kg / 1 = 2.1 kg"),
    ],
)
def test_a_sprung_mass_lighter_than_the_unsprung_mass_it_rides_on_is_refused(environ, sprung, unsprung):
    now = inputs.current(environ)
    with pytest.raises(inputs.InputError) as err:
        _ = now.mass_per_shock
    message = str(err.value)
    assert f"= {sprung}, is less than the unsprung mass it rides on, {unsprung}" in message
    for variable in ("MACHINE_MASS", "RIDER_MASS", "REAR_SHARE", "UNSPRUNG_MASS"):
        assert f"SUSPENSION_{variable}" in message


def test_a_sprung_mass_as_heavy_as_the_unsprung_mass_is_accepted():
    """20 kg x 0.1 - 1 kg = 1 kg on one shock, over 1 kg: the ratio's end, taken (the range-ends test rides it)."""
    now = inputs.current(_scenario(LIGHTEST))
    assert now.mass_per_shock == now.unsprung_mass_per_shock == 1.0


def _configured(value):
    if isinstance(value, tuple):
        return inputs._text(value)
    return f"{value:g}" if isinstance(value, float) else str(value)


def test_the_readme_tables_every_setting_with_its_configured_value_its_range_and_why():
    """The README's table of the settings against SETTINGS and RANGES: fails if a range, a reason or a configured
    value changes on one side only, or a setting is added or removed without its row."""
    readme = (ROOT / "README.md").read_text()
    rows = re.findall(r"^\| `(SUSPENSION_\w+)` \| ([^|]+) \| `([^`]*)` \| ([^|]+) \| ([^|]+) \|$", readme, re.MULTILINE)
    assert [row[0] for row in rows] == [setting.variable for setting in inputs.SETTINGS]
    for (variable, _, configured, allowed, why), setting in zip(rows, inputs.SETTINGS, strict=True):
        assert configured == _configured(setting.configured), variable
        if setting.name == "masses":
            assert allowed.strip() == f"{setting.allowed} each, at most {inputs.MOST_MASSES}"
        elif setting.name == "roads":
            assert allowed.strip() == f"letters A to H, at most {len(inputs.ROAD_CLASSES)}"
        elif setting.allowed is not None:
            assert allowed.strip() == str(setting.allowed), variable
        if setting.allowed is not None:
            assert why.strip() == setting.allowed.why, variable


def test_the_readme_states_the_derived_and_the_fitted_limits():
    from suspension import data
    from suspension.chapters import bench

    readme = " ".join((ROOT / "README.md").read_text().split())
    assert f"must lie in the range of the masses, {inputs._g(inputs.MASS.low)} to {inputs._g(inputs.MASS.high)} kg" in (
        readme
    )
    assert "no lighter than the unsprung mass per shock (unsprung / shocks)" in readme
    assert "displacement no longer than the shock (|`SUSPENSION_X0`| up to `SUSPENSION_SHOCK_LENGTH`)" in readme
    assert "a mass of `SUSPENSION_MASSES` or a class of `SUSPENSION_ROADS` is given once" in readme
    fitted = bench.bench(inputs.current({}))
    zeta_low, zeta_high = bench.zeta_range(fitted.k, fitted.c)
    assert "the mass of Figure 5 that the damping ratio gives with the fitted k and c, c²/(4kζ²): with the " in readme
    assert f"committed bench files, ζ from {zeta_low:g} to {zeta_high:g}" in readme
    (k_low, k_high), (c_low, c_high) = data.SPRING_RATE_LIMITS, data.DAMPING_LIMITS
    assert f"spring rate outside {inputs._g(k_low)} to {inputs._g(k_high)} N/m" in readme
    assert f"outside {inputs._g(c_low)} to {inputs._g(c_high)} N s/m" in readme
    assert f"more than {data.MAX_COLUMNS} columns (`suspension.data.MAX_COLUMNS`)" in readme


def test_the_paper_module_holds_the_printed_values():
    """Typed from Rusianto (2023): k and c (Figures 2 and 3), the 0-300 N spring test, the initial
    conditions, the masses of Figure 4 and of critical damping, and Figure 5's zeta and mass."""
    assert (paper.K, paper.C, paper.SPRING_TEST_MAX_LOAD) == (3065.0, 700.0, 300.0)
    assert (paper.X0, paper.V0, paper.FIG4_MASSES, paper.CRITICAL_MASS) == (0.1, 0.0, (30.0, 50.0), 40.0)
    assert (paper.FIG5_ZETA, paper.FIG5_MASS) == (0.25, 640.0)


def test_the_inputs_show_every_value():
    shown = repr(inputs.current({"SUSPENSION_MASSES": "35, 45"}))
    assert shown.startswith("Inputs(spring_csv=PosixPath(") and shown.endswith(")")
    assert "masses=(35.0, 45.0), zeta=0.25, x0=0.1, v0=0.0, machine_mass=100.0" in shown
    assert [name for name in re.findall(r"(\w+)=", shown) if name in {s.name for s in inputs.SETTINGS}] == [
        s.name for s in inputs.SETTINGS
    ]


def test_one_committed_file_beside_one_of_the_user_s_is_not_called_a_reconstruction(tmp_path):
    mine = tmp_path / "mine.csv"
    mine.write_bytes(DAMPER.read_bytes() + b"\n")  # the same numbers, another file
    phrase, sentence = inputs.bench_files(inputs.describe(SPRING), inputs.describe(mine))
    assert phrase == "spring test `data/spring_test.csv`, a reconstruction, not the paper's measurements; " + (
        f"absorber test `{mine.resolve()}`"
    )
    assert "**reconstruction**" not in sentence and sentence.endswith(f"the absorber test from `{mine.resolve()}`.")
    both, _ = inputs.bench_files(inputs.describe(SPRING), inputs.describe(DAMPER))
    assert both == "`data/spring_test.csv` and `data/damper_test.csv`, a reconstruction, not the paper's measurements"


def test_the_road_classes_read_are_those_comfort_knows():
    from suspension import comfort

    assert inputs.ROAD_CLASSES == tuple(comfort.ROAD_CLASSES)


def test_a_bench_path_that_is_no_regular_file_or_no_usable_path_is_named(tmp_path):
    """A FIFO or a device was reported as 'no such file'; a symlink loop or ~nouser raised a raw error."""
    import os

    fifo = tmp_path / "bench.csv"
    os.mkfifo(fifo)
    loop = tmp_path / "loop.csv"
    loop.symlink_to(loop)
    cases = {
        str(fifo): "not a regular file (a device, pipe or socket)",
        "/dev/null": "not a regular file (a device, pipe or socket)",
        str(loop): "not a usable path",
        "~no-such-user-here/x.csv": "not a usable path",
    }
    for value, message in cases.items():
        with pytest.raises(
            inputs.InputError, match=re.escape(f"SUSPENSION_SPRING_CSV={inputs._shown_path(value)}: {message}")
        ):
            inputs.current({"SUSPENSION_SPRING_CSV": value})


# --- numbers in ASCII decimal notation, as the CSV loader reads them ---------------------------------


@pytest.mark.parametrize(
    ("variable", "value", "kind"),
    [
        ("SUSPENSION_ZETA", "０.５", "a number"),  # full-width digits, which float() reads as 0.5
        ("SUSPENSION_ZETA", "0.٣", "a number"),  # an Arabic-Indic digit
        ("SUSPENSION_SPEED_KMH", "5_0", "a number"),  # float() reads 50
        ("SUSPENSION_X0", "1_0e-2", "a number"),
        ("SUSPENSION_REAR_SHOCKS", "٢", "a whole number"),  # int() reads 2
        ("SUSPENSION_SEED", "1_000", "a whole number"),
        ("SUSPENSION_SEED", "２０２３", "a whole number"),
    ],
)
def test_a_number_in_other_digits_or_with_underscores_is_refused(variable, value, kind):
    """Python's float() and int() read these; suspension.data's loader, and so the bench files, do not."""
    with pytest.raises(inputs.InputError) as err:
        inputs.current({variable: value})
    assert str(err.value).startswith(f"{variable}={value!r}: not {kind} in ASCII decimal notation (digits 0 to 9")


def test_a_mass_in_other_digits_is_refused_naming_its_item():
    with pytest.raises(inputs.InputError, match=re.escape("SUSPENSION_MASSES (item 2)='４０': not a number in ASCII")):
        inputs.current({"SUSPENSION_MASSES": "30,４０"})


@pytest.mark.parametrize("value", ["0.3", " 0.3 ", "+0.3", ".3", "0.30", "3e-1", "3E-1", "30e-2", "0.3\n"])
def test_a_number_in_decimal_notation_is_read(value):
    assert inputs.current({"SUSPENSION_ZETA": value}).zeta == 0.3


@pytest.mark.parametrize("value", ["2", "+2", " 2 ", "02"])
def test_a_whole_number_in_decimal_notation_is_read(value):
    assert inputs.current({"SUSPENSION_REAR_SHOCKS": value}).rear_shocks == 2


# --- paths in messages: control characters escaped, long paths cut -------------------------------------


def test_a_path_with_a_trailing_newline_is_shown_escaped_in_one_line():
    """The newline split the one-line message, and was invisible in it."""
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_SPRING_CSV": "data/spring_test.csv\n"})
    message = str(err.value)
    assert "\n" not in message and message.startswith("SUSPENSION_SPRING_CSV='data/spring_test.csv\\n': no such file")


@pytest.mark.parametrize("value", ["/tmp/" + "x" * 5245, "x/" * 2625])
def test_a_long_path_is_cut_in_the_message(value):
    """A path of 5,250 characters was printed twice in full: 10,621 characters of message."""
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_DAMPER_CSV": value})
    message = str(err.value)
    assert len(message) < 300 and f"({len(value)} characters)" in message
    assert message.startswith(f"SUSPENSION_DAMPER_CSV={value[:20]!r}...{value[-40:]!r} ({len(value)} characters): ")


def test_a_relative_path_is_shown_as_given_and_as_resolved():
    with pytest.raises(inputs.InputError) as err:
        inputs.current({"SUSPENSION_SPRING_CSV": "no/such.csv"})
    assert str(err.value) == (
        f"SUSPENSION_SPRING_CSV='no/such.csv': no such file ({str(inputs.ROOT / 'no' / 'such.csv')!r}; a relative "
        f"path is taken from {inputs.ROOT})"
    )


@pytest.mark.parametrize("error", [inputs.InputError, data.DataError])
def test_both_errors_of_user_input_share_one_base_and_read_in_a_terminal(error):
    # one `except UnusableInput` catches a bad setting and a bad file; the message a page's quantity
    # lent its no-break spaces to ("0.5\xa0m") has plain ones, as a terminal shows them
    with pytest.raises(inputs.UnusableInput) as caught:
        raise error("x0 = 0.5\xa0m is longer than the shock")
    assert str(caught.value) == "x0 = 0.5 m is longer than the shock"
    assert isinstance(caught.value, ValueError)
