"""Side-view snapshots of the simulated robot passing the obstacle, as the paper's Fig. 6
(images every 0.64 s over the step-over), rendered by PyBullet's software renderer."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..motion.record import ObstacleRecord, PlanRecord
from .bullet import pybullet
from .world import World

PERIOD = 0.64
"""s between snapshots (Verrelst et al. 2006, Fig. 6)."""
WIDTH, HEIGHT = 240, 320
"""Pixels of one snapshot (portrait: the robot standing)."""
DISTANCE = 3.2
"""m from the camera to the obstacle, across the walking direction."""
FIELD_OF_VIEW = 35.0
"""deg, vertical."""
TARGET_HEIGHT = 0.75
"""m above the ground the camera looks at (the robot's middle)."""


def snapshot_times(record: PlanRecord, end: float) -> tuple[float, ...]:
    """Every ``PERIOD`` from the lift-off of the "pre" step to the touch-down of the "post"
    step (the whole motion up to ``end`` when the plan has no step-over steps)."""
    pre, post = record.footstep("pre"), record.footstep("post")
    start = pre.t_start if pre is not None else 0.0
    stop = post.t_end if post is not None else end
    return tuple(float(t) for t in np.arange(start, min(stop, end) + 1e-9, PERIOD))


def side_camera(world: World, obstacle: ObstacleRecord) -> Callable[[], np.ndarray]:
    """A function rendering the scene (H, W, 3 RGB, uint8) from the robot's right, looking
    at the obstacle across the walking direction (the obstacle's x axis)."""
    x, y = obstacle.position
    yaw = obstacle.yaw
    target = (x, y, TARGET_HEIGHT)
    eye = (x + DISTANCE * np.sin(yaw), y - DISTANCE * np.cos(yaw), TARGET_HEIGHT)
    view = pybullet.computeViewMatrix(eye, target, (0.0, 0.0, 1.0))
    projection = pybullet.computeProjectionMatrixFOV(FIELD_OF_VIEW, WIDTH / HEIGHT, 0.1, 10.0)

    def render() -> np.ndarray:
        image = pybullet.getCameraImage(WIDTH, HEIGHT, view, projection,
                                        renderer=pybullet.ER_TINY_RENDERER,
                                        physicsClientId=world.client)[2]
        return np.asarray(image, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3]

    return render
