"""Top view (world frame x-y): footsteps, support polygons, ZMP reference, CoM, obstacle."""

from __future__ import annotations

import numpy as np
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

from ..motion.record import FootstepRecord
from ..planner.collision import SafetyBox
from ..robot.geometry import rotate_xy, sole_corners_xy
from .scene import Scene
from .style import (
    COM,
    OBSTACLE,
    SAFETY,
    SIDE_COLOUR,
    ZMP_REF,
    ZMP_STAGE,
    Margins,
    new_figure,
    polygon,
    suptitle,
)

LABEL_INSET = 0.02
"""m from the sole's outer edge to the footstep's label."""

MARGINS = Margins(left=0.72, right=0.22, bottom=0.90, top=0.30)


def sole_point(step: FootstepRecord, x: float, y: float) -> np.ndarray:
    """The point (x, y) of the sole frame of footstep ``step`` in the world frame."""
    return rotate_xy(np.array([x, y]), step.yaw) + np.asarray(step.position, dtype=float)


def footprint(box: SafetyBox, half_x: float, half_y: float) -> np.ndarray:
    """A rectangle (4, 2) of half sizes (half_x across, half_y along the obstacle) centred on
    the obstacle's position and turned by its yaw, world frame."""
    local = np.array([[-half_x, -half_y], [half_x, -half_y], [half_x, half_y],
                      [-half_x, half_y]])
    return rotate_xy(local, box.yaw) + np.asarray(box.position_xy)


def double_support_polygons(scene: Scene) -> list[np.ndarray]:
    """The support polygon (convex hull of both soles) of every double-support phase, from
    the initial stance to the final one (world frame)."""
    return [scene.record.support_polygon(0.5 * (t0 + t1), scene.robot.support_polygon)
            for t0, t1 in scene.record.double_support()]


def top_view(scene: Scene) -> Figure:
    """Footsteps, double-support polygons, desired ZMP and CoM paths, obstacle footprint and
    its safety box seen from above (world frame)."""
    fig = new_figure(8.0, 6.4, MARGINS)
    ax = fig.subplots()
    ax.set_gid("top")
    box, obstacle = scene.box, scene.obstacle
    polygon(ax, footprint(box, 0.5 * obstacle.width, 0.5 * obstacle.length), "obstacle",
            "obstacle", facecolor=OBSTACLE, edgecolor="black", lw=0.8, zorder=2)
    polygon(ax, footprint(box, box.half_width_x, box.half_length_y), "safety_box", "safety box",
            fill=False, edgecolor=SAFETY, ls="--", lw=1.0, zorder=2)
    ax.add_collection(PolyCollection(double_support_polygons(scene), gid="double_support",
                                     label="double-support polygons", facecolor="#bdbdbd",
                                     edgecolor="#7f7f7f", alpha=0.35, lw=0.6, zorder=1))
    labelled = set()
    for i, step in enumerate(scene.record.footsteps):
        side = step.side
        label = f"{side} soles (single-support polygons)" if side not in labelled else "_"
        labelled.add(side)
        polygon(ax, sole_corners_xy(scene.robot.sole, step.position, step.yaw),
                f"footstep {i}", label, facecolor=SIDE_COLOUR[side], alpha=0.25,
                edgecolor=SIDE_COLOUR[side], lw=1.0, zorder=3)
        outer = 0.5 * scene.robot.sole.width - LABEL_INSET
        where = sole_point(step, scene.robot.sole.centre_x, outer if side == "left" else -outer)
        ax.text(*where, step.kind if step.kind.startswith("over") else str(i),
                ha="center", va="center", fontsize=7, color="black", zorder=6)
    m = scene.motion
    ax.plot(m.zmp_ref[:, 0], m.zmp_ref[:, 1], gid="zmp_ref", color=ZMP_REF, lw=1.0,
            label="ZMP desired", zorder=4)
    ax.plot(m.zmp_multibody_stage2[:, 0], m.zmp_multibody_stage2[:, 1], gid="zmp_mb2",
            color=ZMP_STAGE[2], lw=0.7, alpha=0.8, label="ZMP multibody, stage 2", zorder=4)
    ax.plot(m.com[:, 0], m.com[:, 1], gid="com", color=COM, lw=1.6, label="CoM", zorder=5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.legend(loc="lower center", ncols=4, frameon=False)
    suptitle(fig, f"Footsteps, support polygons, ZMP and CoM from above: {scene.name}")
    return fig
