"""One error base; messages quote values as a person reads them, briefly."""

import numpy as np

from stepover_cli.errors import (
    MAX_QUOTED,
    InfeasibleError,
    InputError,
    SolverError,
    StepoverError,
    quote,
)


def test_every_error_has_its_exit_code():
    codes = {cls: cls.exit_code for cls in (InputError, InfeasibleError, SolverError)}
    assert codes == {InputError: 2, InfeasibleError: 3, SolverError: 4}
    assert all(issubclass(cls, StepoverError) for cls in codes)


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
