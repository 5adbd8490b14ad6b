"""The scenario chapter (suspension.chapters.scenario): every assumption listed, as the inputs give it."""

import pytest

from suspension import inputs
from suspension import scenario as configured
from suspension.chapters import scenario


def test_the_configured_scenario_and_its_mass_per_shock():
    r = scenario.results(inputs.current({}))
    assert (r.machine_mass, r.rider_mass, r.rear_share) == (100.0, 70.0, 0.6)
    assert r.mass_per_shock == pytest.approx(((100 + 70) * 0.6 - 15) / 2, rel=1e-15)  # 43.5 kg
    assert (r.m_unsprung, r.k_tyre) == (7.5, 75e3)
    assert r.roads_named == "classes A, B and C" and r.seed == configured.SEED
    assert list(r.table["value"]) == [
        "100\xa0kg", "70\xa0kg", "0.6", "15\xa0kg", "2", "150\xa0kN/m", "50\xa0km/h",
        "classes A, B and C", "1", "350\xa0mm", "2023",
    ]  # fmt: skip


def test_every_scenario_input_is_listed_once_and_an_override_shows():
    environ = {"SUSPENSION_RIDER_MASS": "92.5", "SUSPENSION_ROADS": "D", "SUSPENSION_REAR_SHOCKS": "1"}
    r = scenario.results(inputs.current(environ))
    rows = dict(zip(r.table["variable"], r.table["value"], strict=True))
    assert rows["SUSPENSION_RIDER_MASS"] == "92.5\xa0kg" and rows["SUSPENSION_ROADS"] == "class D"
    assert r.mass_per_shock == pytest.approx((100 + 92.5) * 0.6 - 15, rel=1e-15)
    scenario_inputs = {s.variable for s in inputs.SETTINGS} - {
        "SUSPENSION_SPRING_CSV", "SUSPENSION_DAMPER_CSV", "SUSPENSION_MASSES", "SUSPENSION_ZETA",
        "SUSPENSION_X0", "SUSPENSION_V0",
    }  # fmt: skip
    assert sorted(rows) == sorted(scenario_inputs) and len(r.table) == len(scenario_inputs)
