"""The effective profile written back as YAML reads back as the same profile, bit for bit."""

import dataclasses
import math
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stepover_cli.config import load_profile
from stepover_cli.config.profile_yaml import degrees_reading_back, profile_to_yaml
from stepover_cli.planner.search.space import STEP_OVER_SPACE, Choice, apply

ROOT = Path(__file__).resolve().parents[2]
PAPER = load_profile(ROOT / "profiles" / "paper.yaml")
EXAMPLES = settings(max_examples=60, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def read_back(text: str, directory: Path):
    path = directory / "profile.yaml"
    path.write_text(text, encoding="utf-8")
    return load_profile(path)


def shape(mapping):
    """The nesting of a mapping: its keys, and the shape of every nested mapping."""
    return {k: shape(v) if isinstance(v, dict) else None for k, v in mapping.items()}


def test_the_paper_profiles_read_back_equal(tmp_path):
    for name in ("paper", "paper-fig5"):
        profile = load_profile(ROOT / "profiles" / f"{name}.yaml")
        assert read_back(profile_to_yaml(profile), tmp_path) == profile


def test_every_field_in_the_nesting_of_the_paper_profile_angles_in_degrees():
    written = yaml.safe_load(profile_to_yaml(PAPER))
    assert shape(written) == shape(yaml.safe_load((ROOT / "profiles" / "paper.yaml").read_text()))
    assert written["step_over"]["waist_yaw_deg"] == 25.0
    assert written["step_over"]["arm_pitch_back_deg"] == 30.0
    assert written["step_over"]["trailing"]["omega1_deg"] == -20.0
    assert written["preview"]["r_input"] == 1e-9


def test_an_unset_field_is_written_null_and_reads_back_unset(tmp_path):
    from dataclasses import replace

    over = PAPER.step_over
    spent = replace(PAPER, step_over=replace(
        over, tall=replace(over.tall, height=None),
        towering=replace(over.towering, height=None)))
    text = profile_to_yaml(spent)
    assert "    height: null\n" in text and "!!null" not in text
    assert read_back(text, tmp_path) == spent


def test_an_angle_is_written_as_the_degrees_that_convert_to_it_exactly():
    for degrees in (25.0, 30.0, -20.0, 1e-7, 44.99999):
        assert math.radians(degrees_reading_back(math.radians(degrees), "x")) == \
            math.radians(degrees)
    assert degrees_reading_back(math.radians(30.0), "x") == 30.0


@st.composite
def searched_profiles(draw):
    """The paper profile with every searched field drawn inside the search space."""
    values = {}
    for d in STEP_OVER_SPACE:
        values[d] = (draw(st.sampled_from(d.options)) if isinstance(d, Choice) else
                     draw(st.floats(d.low, d.high, allow_nan=False)))
    return apply(PAPER, values)


@EXAMPLES
@given(profile=searched_profiles())
def test_random_searched_profiles_read_back_equal(profile, tmp_path):
    assert read_back(profile_to_yaml(profile), tmp_path) == profile


@EXAMPLES
@given(weight=st.floats(min_value=5e-324, max_value=1e300))
def test_any_float_reads_back_bit_for_bit_also_by_a_plain_yaml_reader(weight, tmp_path):
    profile = dataclasses.replace(PAPER, preview=dataclasses.replace(PAPER.preview, r_input=weight))
    text = profile_to_yaml(profile)
    assert read_back(text, tmp_path) == profile
    assert yaml.safe_load(text)["preview"]["r_input"] == weight
