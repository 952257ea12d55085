"""Pinocchio's model of the robot with the joints a computation does not need locked.

A configuration series that holds some joints at one angle throughout (the head, the hands,
most of the arms) moves the same bodies as a model in which those joints are locked at that
angle, their links merged into their parents' (``pin.buildReducedModel``): the same masses,
inertias and frames, placed the same, and Pinocchio's algorithms run over fewer joints (on
HRP-2, 17 of 32 for the planned motions: the CoM and the centroidal momentum rate in about
half the time). The results agree with the full model's to rounding: the merged inertias are
summed in another order (the CoM to 2e-16 m, the centroidal momentum rate to 1e-16 of the
robot's weight). A frame's placement needs only the joints between the root and the frame,
and is the same to the bit with every other joint locked.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pinocchio as pin

from .model import Robot

ROOT_JOINT = 1
"""The free-flyer root's joint id (0 is the universe): never locked."""


@dataclass(frozen=True, eq=False)
class ReducedModel:
    """A model of the robot with some joints locked: ``q_index`` (nq_r,) and ``v_index``
    (nv_r,) are the columns of the full model's q and v that its own q and v hold."""

    model: pin.Model
    q_index: np.ndarray
    v_index: np.ndarray

    def frame(self, full_id: int, full: pin.Model) -> int:
        """The id in this model of the full model's frame ``full_id``."""
        return self.model.getFrameId(full.frames[full_id].name)


def locked_where_still(robot: Robot, q: np.ndarray, moving: tuple[int, ...] = ()
                       ) -> ReducedModel:
    """The model with every joint that the series q (N, nq) holds at one angle locked at it,
    except the joints of the columns ``moving`` of q (those a solver will still turn)."""
    model = robot.model
    q = np.atleast_2d(q)
    still = (q == q[0]).all(axis=0)
    still[list(moving)] = False
    locked = tuple(j for j in range(ROOT_JOINT + 1, model.njoints)
                   if still[_q_columns(model, j)].all())
    values = tuple(float(v) for j in locked for v in q[0, _q_columns(model, j)])
    return _reduced(robot, locked, values)


def carrying(robot: Robot, frames: tuple[int, ...]) -> ReducedModel:
    """The model with every joint locked (at the neutral configuration) but those between
    the root and the frames ``frames`` (frame ids of the full model): the frames' placements
    are those of the full model to the bit."""
    model = robot.model
    chain = {j for f in frames for j in model.supports[model.frames[f].parentJoint]}
    locked = tuple(j for j in range(ROOT_JOINT + 1, model.njoints) if j not in chain)
    neutral = pin.neutral(model)
    values = tuple(float(v) for j in locked for v in neutral[_q_columns(model, j)])
    return _reduced(robot, locked, values)


def _q_columns(model: pin.Model, joint: int) -> slice:
    start = model.joints[joint].idx_q
    return slice(start, start + model.joints[joint].nq)


def _v_columns(model: pin.Model, joint: int) -> slice:
    start = model.joints[joint].idx_v
    return slice(start, start + model.joints[joint].nv)


@lru_cache(maxsize=16)
def _reduced(robot: Robot, locked: tuple[int, ...], values: tuple[float, ...]) -> ReducedModel:
    """``robot``'s model with the joints ``locked`` at ``values`` (their coordinates in
    order), and the columns of q and v it keeps."""
    model = robot.model
    reference = pin.neutral(model)
    at = 0
    for j in locked:
        columns = _q_columns(model, j)
        width = columns.stop - columns.start
        reference[columns] = values[at:at + width]
        at += width
    kept = [j for j in range(1, model.njoints) if j not in locked]
    q_index = np.concatenate([np.arange(model.nq)[_q_columns(model, j)] for j in kept])
    v_index = np.concatenate([np.arange(model.nv)[_v_columns(model, j)] for j in kept])
    return ReducedModel(model=pin.buildReducedModel(model, list(locked), reference),
                        q_index=q_index, v_index=v_index)
