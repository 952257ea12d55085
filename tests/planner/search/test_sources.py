"""plan.json's parameters: every field of the effective profile, with the stage that set it."""

import json
from dataclasses import replace
from pathlib import Path

from stepover_cli.config import load_profile
from stepover_cli.planner.search.sources import parameter_sources

ROOT = Path(__file__).resolve().parents[3]
PAPER = load_profile(ROOT / "profiles" / "paper.yaml")


def test_each_field_names_the_last_stage_that_set_it():
    searched = replace(PAPER, step_over=replace(PAPER.step_over, swing_cap_above_box=0.06,
                                                single_support=1.7))
    effective = replace(searched, step_over=replace(searched.step_over, single_support=2.0,
                                                    root_drop=0.02))
    sources = parameter_sources(PAPER, searched, effective)
    assert sources["step_over.single_support"] == {"value": 2.0, "source": "adapted"}
    assert sources["step_over.root_drop"] == {"value": 0.02, "source": "adapted"}
    assert sources["step_over.swing_cap_above_box"] == {"value": 0.06, "source": "searched"}
    assert sources["margins.height"] == {"value": 0.03, "source": "profile"}
    assert sources["step_over.leading.time_factors"] == {"value": [2.0, 3.7, 1.0, 3.0],
                                                         "source": "profile"}


def test_every_profile_field_is_recorded_as_json_without_a_search():
    sources = parameter_sources(PAPER, PAPER, PAPER)
    assert {entry["source"] for entry in sources.values()} == {"profile"}
    assert "path" not in sources and "verify.joint_utilisation_max" in sources
    assert json.loads(json.dumps(sources)) == sources
