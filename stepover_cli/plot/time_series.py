"""Figures against time: the paper's Figs. 4 and 5, the leg joints and the ZMP error.

Every signal is in the world frame (m) or a joint angle (rad), sampled as in timeseries.csv.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, NullFormatter

from ..config.robot_config import LEG_ROLES
from .scene import SIDES, Scene
from .style import (
    COM,
    HIP,
    HIP_NO_ARMS,
    SIDE_COLOUR,
    ZMP_REF,
    ZMP_STAGE,
    Margins,
    mark_phases,
    new_figure,
    note,
    phase_legend,
    suptitle,
)

FIG5_MARGIN = 0.6
"""s shown before the first and after the second step-over swing in Fig. 5."""

ZMP_ERROR_FLOOR = 1e-5
"""m, lower end of the ZMP error's log axis."""

FIG4_MARGINS = Margins(left=0.64, right=1.80, bottom=0.72, top=0.46, hgap=0.32)
FIG5_MARGINS = {True: Margins(left=0.62, right=2.95, bottom=0.72, top=0.30),
                False: Margins(left=0.62, right=1.62, bottom=0.72, top=0.30)}
"""By whether the hip without arm motion is recorded: its legend label is the longest."""
JOINTS_MARGINS = Margins(left=0.60, right=0.08, bottom=0.72, top=0.46, hgap=0.32, wgap=0.50)
ZMP_ERROR_MARGINS = Margins(left=0.62, right=2.75, bottom=0.72, top=0.30)

SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")

NO_ARM_NOTE = ("hip without arm motion not recorded:\n"
               "plan with step_over.record_without_arms: true")


def power_of_ten(value: float, _position: int) -> str:
    """A log axis tick label: 10ⁿ in superscript characters for a power of ten (no math
    text), the number itself otherwise."""
    exponent = np.log10(value)
    if not np.isclose(exponent, np.round(exponent)):
        return f"{value:g}"
    return "10" + str(int(np.round(exponent))).translate(SUPERSCRIPTS)


def _legend_right(ax: Axes) -> None:
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def _zmp_com_panel(ax: Axes, scene: Scene, axis: int, letter: str) -> None:
    """Desired ZMP, multibody ZMP before and after the second preview stage and whole-body
    CoG along ``axis`` (0: x, 1: y), the quantities eqs. (1a-b) link (world frame)."""
    m, t, name = scene.motion, scene.times, "xy"[axis]
    ax.plot(t, m.zmp_ref[:, axis], gid="zmp_ref", color=ZMP_REF, lw=1.0, label="ZMP desired")
    ax.plot(t, m.zmp_multibody_stage1[:, axis], gid="zmp_mb1", color=ZMP_STAGE[1], lw=0.9,
            ls="--", label="ZMP multibody, stage 1")
    ax.plot(t, m.zmp_multibody_stage2[:, axis], gid="zmp_mb2", color=ZMP_STAGE[2], lw=0.9,
            label="ZMP multibody, stage 2")
    ax.plot(t, m.com[:, axis], gid="com", color=COM, lw=1.6, label="CoG")
    ax.set_ylabel(f"{name} (m)")
    ax.set_title(f"({letter}) ZMP and CoG, {name}", loc="left")


def _feet_panel(ax: Axes, scene: Scene, axis: int, letter: str) -> None:
    """Both feet's sole points beneath the ankles along ``axis`` (0: x, 2: z)."""
    m, t, name = scene.motion, scene.times, "xyz"[axis]
    for side in SIDES:
        ax.plot(t, m.feet_position[side][:, axis], gid=f"{side}_foot", color=SIDE_COLOUR[side],
                label=f"{side} foot")
    ax.set_ylabel(f"{name} (m)")
    ax.set_title(f"({letter}) feet (sole point beneath the ankle), {name}", loc="left")


def fig4_zmp_com(scene: Scene) -> Figure:
    """The paper's Fig. 4: ZMP and CoG in x and y, feet x and z, against time (world frame)."""
    fig = new_figure(8.5, 8.8, FIG4_MARGINS, rows=4)
    axes = fig.subplots(4, 1, sharex=True)
    for ax, gid in zip(axes, ("zmp_com_x", "zmp_com_y", "feet_x", "feet_z"), strict=True):
        ax.set_gid(gid)
        mark_phases(ax, scene)
    _zmp_com_panel(axes[0], scene, 0, "a")
    _zmp_com_panel(axes[1], scene, 1, "b")
    _feet_panel(axes[2], scene, 0, "c")
    _feet_panel(axes[3], scene, 2, "d")
    top = scene.box.height_z
    axes[3].axhline(top, gid="safety_box_top", color="#404040", ls=":", lw=1.0,
                    label=f"safety box top, {top:.2f} m")
    for ax in axes:
        _legend_right(ax)
    axes[-1].set_xlabel("t (s)")
    axes[-1].set_xlim(scene.times[0], scene.times[-1])
    suptitle(fig, f"ZMP, CoG and foot motion: {scene.name} "
                  f"(obstacle {100 * scene.obstacle.height:.0f} cm high, "
                  f"{100 * scene.obstacle.width:.0f} cm wide)")
    phase_legend(fig)
    return fig


def fig5_arm_cog(scene: Scene) -> Figure:
    """The paper's Fig. 5: desired ZMP x, feet x, CoG x and the hip (root) x with and without
    the backward arm motion around the step over (world frame). The pattern generator plans
    the CoG "represented by the hip motion" (section II); with the arms going back the second
    preview stage keeps the ZMP by moving the hip forward (section IV)."""
    m, t = scene.motion, scene.times
    start = scene.steps["over1"].t_start - FIG5_MARGIN
    end = scene.steps["over2"].t_end + FIG5_MARGIN
    window = (t >= start) & (t <= end)
    fig = new_figure(8.5, 4.2, FIG5_MARGINS[m.root_no_arms is not None])
    ax = fig.subplots()
    ax.set_gid("x")
    mark_phases(ax, scene)
    tw = t[window]
    ax.plot(tw, m.zmp_ref[window, 0], gid="zmp_ref", color=ZMP_REF, lw=1.0, label="ZMP desired")
    for side in SIDES:
        ax.plot(tw, m.feet_position[side][window, 0], gid=f"{side}_foot",
                color=SIDE_COLOUR[side], lw=1.0, label=f"{side} foot")
    ax.plot(tw, m.com[window, 0], gid="com", color=COM, lw=1.0, ls="-.", label="CoG")
    ax.plot(tw, m.root_xyz[window, 0], gid="hip", color=HIP, lw=1.8,
            label="hip with arm motion")
    if m.root_no_arms is None:
        note(ax, NO_ARM_NOTE)
    else:
        shift = np.abs(m.root_xyz[window, 0] - m.root_no_arms[window, 0]).max()
        ax.plot(tw, m.root_no_arms[window, 0], gid="hip_no_arms", color=HIP_NO_ARMS, lw=1.8,
                ls="--", label=f"hip without arm motion (max shift {1000 * shift:.1f} mm)")
    ax.set_xlim(tw[0], tw[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x (m)")
    _legend_right(ax)
    suptitle(fig, f"Hip shift induced by the upper-body (arm) motion: {scene.name}")
    phase_legend(fig)
    return fig


def joints_legs(scene: Scene) -> Figure:
    """The twelve leg joint angles (rad) against time, the knee bound q_min on the knees."""
    config = scene.robot
    fig = new_figure(9.0, 10.0, JOINTS_MARGINS, rows=len(LEG_ROLES), cols=2)
    axes = fig.subplots(len(LEG_ROLES), 2, sharex=True)
    knee = LEG_ROLES.index("knee")
    for column, (side, leg) in enumerate((("right", config.right_leg),
                                          ("left", config.left_leg))):
        for row, (role, joint) in enumerate(zip(LEG_ROLES, leg.joints, strict=True)):
            ax = axes[row, column]
            ax.set_gid(joint)
            mark_phases(ax, scene)
            angle = scene.motion.joints[:, scene.joint_names.index(joint)]
            ax.plot(scene.times, angle, gid="angle", color=SIDE_COLOUR[side], label=joint)
            if row == knee:
                ax.axhline(config.knee_min, gid="q_min", color="black", ls="--", lw=1.0,
                           label=f"qₘᵢₙ = {config.knee_min:.3f} rad "
                                 f"({np.degrees(config.knee_min):.0f} deg)")
                ax.legend(handles=ax.get_lines()[-1:], loc="upper left")
            low, high = np.round([angle.min(), angle.max()], 3) + 0.0
            ax.set_title(f"{joint} ({role.replace('_', ' ')}): {low:.3f} to {high:.3f} rad",
                         loc="left")
        axes[-1, column].set_xlabel("t (s)")
    for ax in axes[:, 0]:
        ax.set_ylabel("angle (rad)")
    axes[-1, 0].set_xlim(scene.times[0], scene.times[-1])
    suptitle(fig, f"Leg joint angles: {scene.name} (right leg left column, left leg right)")
    phase_legend(fig)
    return fig


def zmp_error(scene: Scene) -> Figure:
    """|ZMP_multibody - ZMP_ref| (m) before and after the second preview stage (Fig. 1)."""
    fig = new_figure(8.5, 3.8, ZMP_ERROR_MARGINS)
    ax = fig.subplots()
    ax.set_gid("error")
    mark_phases(ax, scene)
    for stage, words in ((1, "before"), (2, "after")):
        error = scene.motion.zmp_error(stage)
        ax.plot(scene.times, error, gid=f"stage{stage}", color=ZMP_STAGE[stage], lw=0.9,
                label=f"{words} the second stage (max {1000 * error.max():.1f} mm)")
    ax.set_yscale("log")
    ax.yaxis.set_major_formatter(FuncFormatter(power_of_ten))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_ylim(bottom=ZMP_ERROR_FLOOR)
    ax.set_xlim(scene.times[0], scene.times[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|multibody ZMP − desired ZMP| (m)")
    _legend_right(ax)
    suptitle(fig, f"Multibody ZMP error: {scene.name}")
    phase_legend(fig)
    return fig
