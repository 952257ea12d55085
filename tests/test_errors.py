"""One error base; messages quote values as a person reads them, briefly."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from stepover_cli.cli import main
from stepover_cli.errors import (
    MAX_QUOTED,
    InfeasibleError,
    InputError,
    SolverError,
    StepoverError,
    quote,
)


@pytest.mark.parametrize("error, code", [
    (InputError("o.yaml", "height", "a positive length", -1), 2),
    (InfeasibleError("the knee straightens"), 3),
    (SolverError("the whole-body CoM fit did not converge"), 4),
])
def test_each_error_leaves_the_command_with_its_exit_code_and_one_line(error, code,
                                                                       monkeypatch):
    """Wherever the planner raises it, the command line turns it into its exit code."""
    import stepover_cli.api

    def fail(*args, **kwargs):
        raise error

    monkeypatch.setattr(stepover_cli.api, "plan", fail)
    result = CliRunner().invoke(main, ["plan", "paper-15x5", "--json"])
    assert result.exit_code == code and isinstance(error, StepoverError)
    assert len(result.stderr.strip().splitlines()) == 1
    assert json.loads(result.stdout)["exit_code"] == code


def test_numpy_numbers_are_quoted_as_plain_numbers():
    message = str(InputError("p.yaml", "walking.step_width", "a positive length",
                             np.float64(-0.5)))
    assert message == "p.yaml: walking.step_width: expected a positive length, got -0.5"


def test_a_long_value_is_cut():
    text = quote("x" * 10_000)
    assert len(text) == MAX_QUOTED and text.endswith("...")


def test_an_infeasible_error_names_its_binding_bound_and_keeps_its_message():
    import pickle

    plain = InfeasibleError("the left knee straightens")
    message = "LLEG_JOINT3 turns too fast"
    named = InfeasibleError(message, bound="joint speed", joint="LLEG_JOINT3")
    assert (plain.bound, plain.joint) == (None, None)
    assert str(named) == message and named.args == (message,)
    copy = pickle.loads(pickle.dumps(named))
    assert (str(copy), copy.bound, copy.joint) == (str(named), "joint speed", "LLEG_JOINT3")
