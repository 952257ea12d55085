"""Side view of the step over in the crossing (obstacle) frame: the paper's Figs. 2 and 3.

Obstacle frame (section III-A): origin at the centre of the obstacle's footprint, x across
the obstacle (the crossing direction), y along its length, z up. World points are taken to
it with eq. (4)'s last step (`to_obstacle_frame`) and drawn in its x-z plane.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from ..config.robot_config import Sole
from ..motion.record import FootstepRecord, SwingRecord
from ..planner.collision import SafetyBox, segment_box_distance, to_obstacle_frame
from ..robot import Robot
from ..robot.geometry import (
    rpy_to_matrix,
    shank_segments,
    sole_heel_and_toe,
    sole_rotation,
)
from ..robot.posture import configuration, frame_placements
from .scene import OVER, SIDES, Scene
from .style import OBSTACLE, SAFETY, SIDE_COLOUR, Margins, grid_box, new_figure, polygon, suptitle

CONTROL_POINTS = (("P1", "^", "eq. (6a-b)"), ("cap", "D", "cap height"),
                  ("P2", "v", "eq. (6c-d)"))
SWING_WORDS = {"over1": "first", "over2": "second"}
CORNERS = ("o₁", "o₂", "o₃", "o₄")
"""Names of the safety box corners o_1..o_4 (section III-A), subscripts as characters."""
SIZE = (9.5, 7.4)
"""inches, the figure."""
CROSSING_MARGINS = Margins(left=0.60, right=1.80, bottom=3.95, top=0.46)
"""The swing-path panel on top, its legend on the right."""
LAYOUT_MARGINS = Margins(left=0.55, right=0.10, bottom=0.88, top=4.31, wgap=0.45)
"""The row of the three leg-layout panels (two-line titles) above the figure legend."""


def obstacle_xz(points_world: np.ndarray, box: SafetyBox) -> np.ndarray:
    """World points (..., 3) to the obstacle frame's x-z plane (..., 2), eq. (4)."""
    return to_obstacle_frame(points_world, box)[..., [0, 2]]


def sole_line(position: np.ndarray, pitch: np.ndarray, yaw: np.ndarray,
              sole: Sole) -> tuple[np.ndarray, np.ndarray]:
    """Heel and toe (n, 3) of soles whose point beneath the ankle is ``position`` (n, 3),
    world frame, rotated by Rz(yaw) Ry(pitch) (pitch > 0 is toe down)."""
    return sole_heel_and_toe(sole, position, sole_rotation(pitch, yaw))


def configurations(robot: Robot, scene: Scene, index: np.ndarray) -> np.ndarray:
    """Pinocchio q (n, nq) of the motion's samples ``index``."""
    m = scene.motion
    return configuration(robot, m.root_xyz[index], rpy_to_matrix(m.root_rpy[index]),
                         m.joints[index])


def shank_clearance(robot: Robot, scene: Scene, index: np.ndarray) -> tuple[np.ndarray, list]:
    """Distances (n, S) of the leg-layout segments of both shanks to the safety box at the
    samples ``index`` (coal, section III-A), and the segments' names."""
    segments = _shanks(robot, configurations(robot, scene, index))
    distance = segment_box_distance(*segments.flat(), scene.box)
    return distance.reshape(len(index), -1), [i.label for i in segments.ids]


def _shanks(robot: Robot, q: np.ndarray):
    xyz, rot = frame_placements(robot, q, [robot.legs[s].shank_frame for s in SIDES])
    return shank_segments(robot, xyz, rot)


def closest_approach(robot: Robot, scene: Scene, kind: str) -> tuple[int, float, str]:
    """The sample of swing ``kind`` whose shank segments come closest to the safety box:
    its index, the distance (m) and the closest segment's name."""
    swing = scene.steps[kind]
    index = np.flatnonzero((scene.times >= swing.t_start) & (scene.times <= swing.t_end))
    distance, labels = shank_clearance(robot, scene, index)
    k, s = np.unravel_index(np.argmin(distance), distance.shape)
    return int(index[k]), float(distance[k, s]), labels[s]


def _draw_obstacle(ax: Axes, scene: Scene) -> None:
    half_w, height = 0.5 * scene.obstacle.width, scene.obstacle.height
    polygon(ax, np.array([[-half_w, 0], [half_w, 0], [half_w, height], [-half_w, height]]),
            "obstacle", f"obstacle {scene.obstacle.width:.2f} x {height:.2f} m",
            facecolor=OBSTACLE, edgecolor="black", lw=0.8, zorder=2)
    box = scene.box
    polygon(ax, np.vstack([box.corners_xz, box.corners_xz[:1]]), "safety_box",
            f"safety box {2 * box.half_width_x:.2f} x {box.height_z:.2f} m", fill=False,
            edgecolor=SAFETY, ls="--", lw=1.0, zorder=2)
    ax.axhline(0.0, gid="ground", color="black", lw=1.2, zorder=1)


def _swing_paths(ax: Axes, scene: Scene, faint: bool) -> None:
    for kind in OVER:
        step = scene.steps[kind]
        side = step.side
        window = (scene.times >= step.t_start) & (scene.times <= step.t_end)
        path = obstacle_xz(scene.motion.feet_position[side][window], scene.box)
        ax.plot(path[:, 0], path[:, 1], gid=f"{kind} path", color=SIDE_COLOUR[side],
                lw=0.8 if faint else 1.5, alpha=0.35 if faint else 1.0, zorder=3,
                label=f"{SWING_WORDS[kind]} swing ({side} foot)")


def _knots(step: FootstepRecord, swing: SwingRecord,
           box: SafetyBox) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """The control points and the extra spline knots of eq. (8) (the knots that are none of
    t0, P1, cap, P2, t3), in the obstacle's x-z plane."""
    marks = swing.control_points
    points = {name: obstacle_xz(np.array(marks[name].position), box)
              for name, _, _ in CONTROL_POINTS}
    knots = swing.knots
    times = np.asarray(knots.times, dtype=float)
    named = [step.t_start, step.t_end] + [marks[n].time for n, _, _ in CONTROL_POINTS]
    extra = ~np.isclose(times[:, None], np.array(named)[None, :], atol=1e-9).any(axis=1)
    xyz = np.column_stack([knots.x, knots.y, knots.z])[extra]
    return points, obstacle_xz(xyz, box)


def _knot_soles(ax: Axes, scene: Scene, kind: str) -> None:
    """The swing sole at P1 and at P2 (eq. (6): tip on o_2, heel on o_3 for the first leg)."""
    swing = scene.swings[kind]
    knots = swing.knots
    times = np.asarray(knots.times, dtype=float)
    for name in ("P1", "P2"):
        i = int(np.argmin(np.abs(times - swing.control_points[name].time)))
        heel, toe = sole_line(np.array([knots.x[i], knots.y[i], knots.z[i]]),
                              knots.pitch[i], knots.yaw[i], scene.robot.sole)
        line = obstacle_xz(np.stack([heel, toe]), scene.box)
        ax.plot(line[:, 0], line[:, 1], gid=f"{kind} sole at {name}",
                color=SIDE_COLOUR[scene.steps[kind].side], lw=3.0, alpha=0.45,
                solid_capstyle="butt", zorder=3,
                label="sole at P1 and P2" if (kind, name) == ("over1", "P1") else "_sole")


def _crossing_panel(ax: Axes, scene: Scene) -> None:
    """Fig. 3: both step-over swing paths with their control points and extra knots."""
    _draw_obstacle(ax, scene)
    _swing_paths(ax, scene, faint=False)
    for kind in OVER:
        colour = SIDE_COLOUR[scene.steps[kind].side]
        points, extra = _knots(scene.steps[kind], scene.swings[kind], scene.box)
        first = kind == "over1"
        for name, marker, words in CONTROL_POINTS:
            ax.plot(*points[name], marker=marker, ms=7, ls="none", gid=f"{kind} {name}",
                    markerfacecolor=colour, markeredgecolor="black", zorder=5,
                    label=f"{name} ({words})" if first else f"_{name}")
            ax.annotate(name, points[name], xytext=(7, -10) if first else (-7, 6),
                        textcoords="offset points", ha="left" if first else "right",
                        fontsize=7.5, color=colour)
        ax.plot(extra[:, 0], extra[:, 1], marker="o", ms=4, ls="none", gid=f"{kind} knots",
                markerfacecolor="white", markeredgecolor=colour, zorder=4,
                label="extra knots (eq. 8)" if first else "_knots")
        _knot_soles(ax, scene, kind)
    for i, (x, z) in enumerate(scene.box.corners_xz):
        ax.annotate(CORNERS[i], (x, z), xytext=(-12 if x < 0 else 4, 3 if z > 0 else -10),
                    textcoords="offset points", fontsize=9, fontstyle="italic")
    ax.set_title("(a) step-over swing paths of the sole point beneath the ankle", loc="left")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def _legs(ax: Axes, robot: Robot, scene: Scene, k: int) -> None:
    """Fig. 2 at sample k: thigh and shank sticks, leg-layout segments and soles."""
    m, box = scene.motion, scene.box
    q = configurations(robot, scene, np.array([k]))
    shanks = _shanks(robot, q)
    root_rot = rpy_to_matrix(m.root_rpy[k:k + 1])[0]
    for side in SIDES:
        leg = robot.legs[side]
        mine = shanks.of_side(side)
        segments = np.stack([obstacle_xz(shanks.start[0, mine], box),
                             obstacle_xz(shanks.end[0, mine], box)], axis=1)
        colour = SIDE_COLOUR[side]
        ax.add_collection(LineCollection(segments, colors=colour, lw=1.8, zorder=5,
                                         gid=f"{side} leg layout",
                                         label=f"{side} leg layout"))
        xyz, rot = frame_placements(robot, q, [leg.shank_frame, leg.sole_frame])
        hip = m.root_xyz[k] + root_rot @ leg.hip_joint_offset
        ankle = xyz[0, 1] + rot[0, 1] @ np.array([0.0, 0.0, leg.ankle_height])
        stick = obstacle_xz(np.stack([hip, xyz[0, 0], ankle]), box)
        ax.plot(stick[:, 0], stick[:, 1], gid=f"{side} leg", color=colour, lw=0.8,
                marker="o", ms=3, alpha=0.6, zorder=4, label=f"{side} thigh and shank")
        heel, toe = sole_line(m.feet_position[side][k], m.feet_pitch[side][k],
                              m.feet_yaw[side][k], scene.robot.sole)
        sole = obstacle_xz(np.stack([heel, toe]), box)
        ax.plot(sole[:, 0], sole[:, 1], gid=f"{side} sole", color=colour, lw=3.0,
                solid_capstyle="butt", zorder=5, label=f"{side} sole")


def moments(robot: Robot, scene: Scene) -> list[tuple[str, str, int]]:
    """The three leg layouts drawn: panel name, title and sample index (closest approach of
    each step-over swing, middle of the double support over the obstacle)."""
    out = []
    for kind, letter in (("over1", "b"), ("over2", "d")):
        k, distance, segment = closest_approach(robot, scene, kind)
        out.append((f"closest_{kind}", f"({letter}) {SWING_WORDS[kind]} swing, closest "
                    f"approach\nt = {scene.times[k]:.3f} s: {1000 * distance:.1f} mm "
                    f"({segment})", k))
    t0, t1 = scene.over_double_support
    k = int(np.argmin(np.abs(scene.times - 0.5 * (t0 + t1))))
    out.insert(1, ("double_support", f"(c) double support over the obstacle\n"
                   f"t = {scene.times[k]:.3f} s", k))
    return out


def side_view(scene: Scene, robot: Robot) -> Figure:
    """Side view in the obstacle frame: swing paths (Fig. 3) and leg layouts (Fig. 2)."""
    fig = new_figure(*SIZE, CROSSING_MARGINS)
    top = fig.add_subplot()
    top.set_gid("crossing")
    _crossing_panel(top, scene)
    row = fig.add_gridspec(1, 3, **grid_box(*SIZE, LAYOUT_MARGINS, cols=3))
    first = None
    for column, (name, title, k) in enumerate(moments(robot, scene)):
        ax = fig.add_subplot(row[0, column], sharex=first, sharey=first)
        first = first or ax
        ax.set_gid(name)
        _draw_obstacle(ax, scene)
        _swing_paths(ax, scene, faint=True)
        _legs(ax, robot, scene, k)
        ax.set_title(title, loc="left")
        ax.set_aspect("equal")
        ax.set_xlabel("x across the obstacle (m)")
    first.set_ylabel("z (m)")
    first.autoscale_view()
    top.set_aspect("equal")
    top.set_xlabel("x across the obstacle (m)")
    top.set_ylabel("z (m)")
    handles, labels = first.get_legend_handles_labels()
    keep = [i for i, label in enumerate(labels) if not label.startswith(("first", "second"))]
    fig.legend([handles[i] for i in keep], [labels[i] for i in keep],
               loc="lower center", ncols=4, frameon=False)
    suptitle(fig, f"Side view of the step over in the obstacle frame: {scene.name}")
    return fig
