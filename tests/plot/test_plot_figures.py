"""`stepover plot`: the figures drawn from a planned motion show the right physics and geometry."""

from __future__ import annotations

import json
import re
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image, rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.transforms import Bbox

from stepover_cli import InputError, read_motion
from stepover_cli.config import load_robot_config
from stepover_cli.motion.readers import read_record
from stepover_cli.motion.timeseries import read_timeseries
from stepover_cli.planner.collision import segments_intersect_2d, to_obstacle_frame
from stepover_cli.plot import plot_motion, render, save_figure
from stepover_cli.plot.render import DPI, DRAWERS
from stepover_cli.plot.scene import load_scene
from stepover_cli.plot.style import STYLE
from stepover_cli.plot.time_series import zmp_error
from stepover_cli.robot import load_robot

REPO = Path(__file__).resolve().parents[2]
SAMPLES = REPO / "samples"
FIGURES = ("fig4_zmp_com", "fig5_arm_cog", "side_view", "joints_legs", "zmp_error", "top_view")


@pytest.fixture(scope="module")
def motion_dir(paper_plan) -> Path:
    """The paper's sample as planned once for the test run."""
    return paper_plan[1]


@pytest.fixture(scope="module")
def motion(motion_dir):
    return read_motion(motion_dir)


@pytest.fixture(scope="module")
def plotted(motion_dir):
    return plot_motion(motion_dir)


@pytest.fixture(scope="module")
def paper(motion, plotted):
    return motion, plotted


@pytest.fixture(scope="module")
def yawed(yawed_plan):
    _, out = yawed_plan
    return read_motion(out), plot_motion(out)


def _footstep(md, kind: str):
    return md.record.footstep(kind)


def _box(md) -> tuple[float, float]:
    """Half width (across) and height of the safety box (m) from plan.json's obstacle."""
    obstacle = md.record.obstacle
    margin = obstacle.safety_margin
    return 0.5 * obstacle.width + margin.width, obstacle.height + margin.height


def _config(md):
    return load_robot_config(md.robot_config_path)


def _shoelace(corners: np.ndarray) -> float:
    x, y = corners[:, 0], corners[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


# --- files -----------------------------------------------------------------------------------

def test_every_figure_is_a_png_with_content(plotted, motion_dir):
    assert [p.name for p in plotted.files] == [f"{name}.png" for name in FIGURES]
    assert set(plotted.figures) == set(FIGURES)
    assert sorted(p.name for p in (motion_dir / "plots").iterdir()) == sorted(
        f"{name}.png" for name in FIGURES), "temporary files left behind"
    for path in plotted.files:
        pixels = image.imread(path)
        rgb = np.round(pixels[..., :3] * 255).astype(np.int64)
        colours = np.unique(rgb[..., 0] << 16 | rgb[..., 1] << 8 | rgb[..., 2])
        assert len(colours) > 50, f"{path.name} looks blank"
        assert min(pixels.shape[:2]) > 300


def test_pdf_figures_go_to_the_given_folder(motion_dir, tmp_path):
    result = plot_motion(motion_dir, output=tmp_path / "figures", fmt="pdf")
    assert [p.name for p in result.files] == [f"{name}.pdf" for name in FIGURES]
    for path in result.files:
        assert path.parent == tmp_path / "figures"
        assert path.read_bytes().startswith(b"%PDF-")


@pytest.mark.parametrize(("fmt", "header"), [("png", b"\x89PNG"), ("svg", b"<?xml"),
                                             ("pdf", b"%PDF-")])
def test_the_same_figure_gives_the_same_bytes(motion, tmp_path, fmt, header):
    scene = load_scene(motion)
    first, second = tmp_path / f"a.{fmt}", tmp_path / f"b.{fmt}"
    save_figure(zmp_error(scene), first, fmt)
    save_figure(zmp_error(scene), second, fmt)
    data = first.read_bytes()
    assert data.startswith(header) and data == second.read_bytes()
    if fmt == "svg":
        assert b"<svg" in data[:1000]
    assert sorted(p.name for p in tmp_path.iterdir()) == [first.name, second.name]


def test_one_process_draws_what_two_draw(plotted, motion_dir, tmp_path, monkeypatch):
    monkeypatch.setattr(render, "cores", lambda: 1)
    alone = plot_motion(motion_dir, output=tmp_path)
    assert [p.name for p in alone.files] == [p.name for p in plotted.files]
    for mine, theirs in zip(alone.files, plotted.files, strict=True):
        assert mine.read_bytes() == theirs.read_bytes(), mine.name
    for name, figure in alone.figures.items():
        other = plotted.figures[name]
        assert (figure.title, figure.legend, figure.notes) == (other.title, other.legend,
                                                               other.notes)
        for panel_name, panel in figure.panels.items():
            assert panel.artists.keys() == other.panel(panel_name).artists.keys()
            for artist_name, artist in panel.artists.items():
                np.testing.assert_array_equal(
                    artist.points, other.panel(panel_name).artist(artist_name).points)


def test_a_missing_motion_directory_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="plan.json"):
        plot_motion(tmp_path / "no-such-motion")


def test_an_unknown_format_is_an_input_error(motion_dir, tmp_path):
    with pytest.raises(InputError, match="png, svg, pdf"):
        plot_motion(motion_dir, output=tmp_path, fmt="jpeg")


# --- Fig. 4 ----------------------------------------------------------------------------------

def test_fig4_zmp_and_cog_cover_every_sample_and_stay_over_the_footholds(plotted, motion):
    fig = plotted.figures["fig4_zmp_com"]
    footholds = np.array([f.position for f in motion.record.footsteps])
    sole = _config(motion).sole
    n = len(motion.times)
    for axis, name in enumerate(("zmp_com_x", "zmp_com_y")):
        panel = fig.panel(name)
        assert panel.xlabel in ("", "t (s)") and panel.ylabel == f"{'xy'[axis]} (m)"
        for line in ("zmp_ref", "zmp_mb1", "zmp_mb2", "com"):
            points = panel.artist(line).points
            assert len(points) == n
            np.testing.assert_allclose(points[:, 0], motion.times)
        zmp = panel.artist("zmp_ref").points[:, 1]
        com = panel.artist("com").points[:, 1]
        low, high = footholds[:, axis].min(), footholds[:, axis].max()
        if axis == 0:
            # The ZMP goes from midway between the initial feet to midway between the last ones.
            assert zmp.min() == pytest.approx(low, abs=0.01)
            assert zmp.max() == pytest.approx(high, abs=sole.ankle_to_tip)
            assert low - sole.heel_to_ankle <= com.min() and com.max() <= high + sole.ankle_to_tip
        else:
            assert np.abs(zmp).max() <= high + 0.5 * sole.width
            assert np.abs(com).max() < np.abs(zmp).max()


def test_fig4_marks_the_support_phases_and_the_double_support_over_the_obstacle(plotted,
                                                                                motion):
    fig = plotted.figures["fig4_zmp_com"]
    t0, t1 = _footstep(motion, "over1").t_end, _footstep(motion, "over2").t_start
    swings = [f for f in motion.record.footsteps if f.t_end > f.t_start]
    assert len(fig.panels) == 4
    for panel in fig.panels.values():
        band = panel.artist("double support over the obstacle").points
        assert band[:, 0].min() == pytest.approx(t0) and band[:, 0].max() == pytest.approx(t1)
        for side, other in (("right", "left"), ("left", "right")):
            single = panel.artist(f"{side} single support")
            assert len(single.paths) == sum(f.side == other for f in swings)
    assert "double support over the obstacle" in fig.legend


def test_fig4_swing_feet_rise_above_the_safety_box_only_in_their_step_over(plotted, motion):
    panel = plotted.figures["fig4_zmp_com"].panel("feet_z")
    _, top = _box(motion)
    assert panel.artist("safety_box_top").points[0, 1] == pytest.approx(top)
    t0, t1 = _footstep(motion, "over1").t_end, _footstep(motion, "over2").t_start
    for side, kind in (("right", "over1"), ("left", "over2")):
        t, z = panel.artist(f"{side}_foot").points.T
        step = _footstep(motion, kind)
        high = z > top
        assert high.any()
        assert np.all((t[high] > step.t_start) & (t[high] < step.t_end))
        during_ds = (t >= t0) & (t <= t1)
        np.testing.assert_allclose(z[during_ds], 0.0, atol=1e-9)


# --- Fig. 5 ----------------------------------------------------------------------------------

def test_fig5_without_the_no_arm_hip_says_so(plotted):
    fig = plotted.figures["fig5_arm_cog"]
    panel = fig.panel("x")
    assert {"zmp_ref", "right_foot", "left_foot", "com", "hip"} <= set(panel.artists)
    assert "hip_no_arms" not in panel.artists
    assert any("record_without_arms" in note for note in fig.notes)
    assert [m for m in plotted.missing if m.startswith("fig5_arm_cog")]


def test_fig5_with_the_no_arm_hip_draws_both_hips(motion_dir, tmp_path):
    copy = tmp_path / "motion"
    shutil.copytree(motion_dir, copy, ignore=shutil.ignore_patterns("plots"))
    record = read_record(copy)
    robot = replace(record.robot, urdf=str((motion_dir / record.robot.urdf).resolve()),
                    config=str((motion_dir / record.robot.config).resolve()))
    (copy / "plan.json").write_text(json.dumps(replace(record, robot=robot).to_dict()))
    csv = copy / "timeseries.csv"
    cols = read_timeseries(csv)
    t = cols["t"]
    bump = np.exp(-0.5 * ((t - 7.0) / 0.5) ** 2)
    no_arms_x = cols["root_x"] - 0.012 * bump
    lines = csv.read_text().splitlines()
    rows = [f"{line},{x:.10g},{y:.10g}" for line, x, y in
            zip(lines[1:], no_arms_x, cols["root_y"], strict=True)]
    csv.write_text("\n".join([lines[0] + ",root_no_arms_x,root_no_arms_y", *rows]) + "\n")

    result = plot_motion(copy)
    panel = result.figures["fig5_arm_cog"].panel("x")
    assert result.missing == ()
    hip, no_arms = panel.artist("hip").points, panel.artist("hip_no_arms").points
    assert len(hip) == len(no_arms) > 0
    window = np.isin(np.round(t, 6), np.round(no_arms[:, 0], 6))
    np.testing.assert_allclose(no_arms[:, 1], no_arms_x[window], atol=1e-9)
    np.testing.assert_allclose(hip[:, 1] - no_arms[:, 1], 0.012 * bump[window], atol=1e-9)
    assert re.search(r"max shift 12\.0 mm", panel.artist("hip_no_arms").label)


def test_fig5_shows_the_step_over_window(plotted, motion):
    panel = plotted.figures["fig5_arm_cog"].panel("x")
    t = panel.artist("zmp_ref").points[:, 0]
    assert t[0] < _footstep(motion, "over1").t_start
    assert t[-1] > _footstep(motion, "over2").t_end
    assert t[-1] - t[0] < motion.times[-1]


# --- side view -------------------------------------------------------------------------------

@pytest.mark.parametrize("sample", ["paper", "yawed"])
def test_side_view_swing_paths_pass_above_the_safety_box(request, sample):
    md, result = request.getfixturevalue(sample)
    panel = result.figures["side_view"].panel("crossing")
    half_width, top = _box(md)
    assert panel.equal_aspect
    for kind in ("over1", "over2"):
        x, z = panel.artist(f"{kind} path").points.T
        assert x[0] < -half_width and x[-1] > half_width
        assert z[0] == pytest.approx(0.0, abs=1e-9) and z[-1] == pytest.approx(0.0, abs=1e-9)
        over = np.abs(x) <= half_width
        assert over.any() and np.all(z[over] > top)


@pytest.mark.parametrize("sample", ["paper", "yawed"])
def test_side_view_soles_at_p1_and_p2_touch_the_box_corners(request, sample):
    """Eq. (6): at P1 the tip is on o_2, at P2 the heel is on o_3 (obstacle frame)."""
    motion, plotted = request.getfixturevalue(sample)
    panel = plotted.figures["side_view"].panel("crossing")
    half_width, top = _box(motion)
    for kind in ("over1", "over2"):
        at_p1 = panel.artist(f"{kind} sole at P1").points
        at_p2 = panel.artist(f"{kind} sole at P2").points
        np.testing.assert_allclose(at_p1[1], [-half_width, top], atol=1e-6)
        np.testing.assert_allclose(at_p2[0], [half_width, top], atol=1e-6)
        sole = _config(motion).sole
        assert np.linalg.norm(at_p1[1] - at_p1[0]) == pytest.approx(sole.length)


@pytest.mark.parametrize("sample", ["paper", "yawed"])
def test_side_view_control_points_and_extra_knots_lie_on_the_swing_path(request, sample):
    motion, plotted = request.getfixturevalue(sample)
    panel = plotted.figures["side_view"].panel("crossing")
    _, top = _box(motion)
    for kind in ("over1", "over2"):
        path = panel.artist(f"{kind} path").points
        swing = motion.record.swing(kind)
        knots = panel.artist(f"{kind} knots").points
        assert len(knots) == len(swing.knots.times) - 5 > 0
        for point in np.vstack([knots] + [panel.artist(f"{kind} {n}").points
                                          for n in ("P1", "cap", "P2")]):
            assert np.linalg.norm(path - point, axis=1).min() < 0.005
        cap = panel.artist(f"{kind} cap").points[0]
        assert cap[1] > top


@pytest.mark.parametrize("sample", ["paper", "yawed"])
def test_side_view_leg_layouts_stay_outside_the_safety_box(request, sample):
    motion, plotted = request.getfixturevalue(sample)
    fig = plotted.figures["side_view"]
    half_width, top = _box(motion)
    corners = np.array([[-half_width, 0.0], [-half_width, top], [half_width, top],
                        [half_width, 0.0]])
    edges = np.stack([corners, np.roll(corners, -1, axis=0)], axis=1)
    for name in ("closest_over1", "double_support", "closest_over2"):
        panel = fig.panel(name)
        assert panel.equal_aspect
        for side in ("right", "left"):
            segments = np.array(panel.artist(f"{side} leg layout").paths)
            assert segments.shape == (5, 2, 2)
            hits = segments_intersect_2d(segments[:, None, 0], segments[:, None, 1],
                                         edges[None, :, 0], edges[None, :, 1])
            assert not hits.any(), f"{side} leg layout enters the safety box in {name}"
            inside = (np.abs(segments[..., 0]) < half_width) & (segments[..., 1] < top)
            assert not inside.any()
    soles = fig.panel("double_support")
    rear = soles.artist(f"{_footstep(motion, 'pre').side} sole").points
    front = soles.artist(f"{_footstep(motion, 'over1').side} sole").points
    np.testing.assert_allclose(np.r_[rear[:, 1], front[:, 1]], 0.0, atol=1e-9)
    assert rear[:, 0].max() <= -half_width + 1e-9
    assert front[:, 0].min() == pytest.approx(half_width, abs=1e-6)


# --- joints and ZMP error --------------------------------------------------------------------

def test_joint_panels_show_each_leg_joint_and_the_knee_bound(plotted, motion):
    fig = plotted.figures["joints_legs"]
    names = motion.record.joint_names
    legs = [f"{leg}LEG_JOINT{i}" for leg in "RL" for i in range(6)]
    assert set(fig.panels) == set(legs)
    knee_min = _config(motion).knee_min
    assert knee_min == pytest.approx(np.radians(15.0))
    for joint in legs:
        angle = fig.panel(joint).artist("angle").points
        np.testing.assert_allclose(angle[:, 1], motion.pos[:, names.index(joint)])
    for side, joint in (("right", "RLEG_JOINT3"), ("left", "LLEG_JOINT3")):
        panel = fig.panel(joint)
        q_min = panel.artist("q_min").points
        np.testing.assert_allclose(q_min[:, 1], knee_min)
        knee = panel.artist("angle").points[:, 1]
        assert knee.min() > knee_min
        np.testing.assert_allclose(knee, motion.motion.knee[side], atol=1e-6)
    assert "q_min" not in fig.panel("RLEG_JOINT2").artists


def test_zmp_error_shrinks_in_the_second_stage_and_reports_the_planner_figures(plotted, motion):
    panel = plotted.figures["zmp_error"].panel("error")
    assert panel.yscale == "log"
    before, after = panel.artist("stage1").points, panel.artist("stage2").points
    assert len(before) == len(after) == len(motion.times)
    assert after[:, 1].max() < before[:, 1].max()
    summary = motion.record.summary
    for line, planned in (("stage1", summary.zmp_error_max_stage1),
                          ("stage2", summary.zmp_error_max_stage2)):
        label = panel.artist(line).label
        millimetres = float(re.search(r"max ([0-9.]+) mm", label).group(1))
        assert millimetres == pytest.approx(1000 * planned, abs=0.06)


# --- top view --------------------------------------------------------------------------------

@pytest.mark.parametrize("sample", ["paper", "yawed"])
def test_top_view_footsteps_stay_off_the_safety_box(request, sample):
    md, result = request.getfixturevalue(sample)
    panel = result.figures["top_view"].panel("top")
    obstacle = md.record.obstacle
    sole = _config(md).sole
    assert panel.equal_aspect
    footprint = panel.artist("obstacle").points[:-1]
    assert _shoelace(footprint) == pytest.approx(obstacle.width * obstacle.length)
    edge = footprint[1] - footprint[0]
    assert np.arctan2(edge[1], edge[0]) == pytest.approx(obstacle.yaw)
    half_width, _ = _box(md)
    box = load_scene(md).box
    for i, step in enumerate(md.record.footsteps):
        corners = panel.artist(f"footstep {i}").points[:-1]
        assert _shoelace(corners) == pytest.approx(sole.length * sole.width)
        across = to_obstacle_frame(np.column_stack([corners, np.zeros(4)]), box)[:, 0]
        assert np.all(across >= half_width - 1e-9) or np.all(across <= -half_width + 1e-9), \
            f"footstep {i} ({step.kind}) overlaps the safety box"
    assert len(panel.artist("zmp_ref").points) == len(md.times)
    assert len(panel.artist("double_support").paths) == sum(
        f.t_end > f.t_start for f in md.record.footsteps) + 1



# --- layout ----------------------------------------------------------------------------------

def _drawn(scene, name):
    """Figure ``name`` of ``scene`` laid out as at save, and the renderer that measured it."""
    with rc_context(STYLE):
        fig = DRAWERS[name](scene, load_robot(scene.robot))
        fig.set_dpi(DPI)
        renderer = FigureCanvasAgg(fig).get_renderer()
        fig.draw(renderer)
    return fig, renderer


def _overlap(a: Bbox, b: Bbox, tolerance: float = 0.5) -> bool:
    width = min(a.x1, b.x1) - max(a.x0, b.x0)
    height = min(a.y1, b.y1) - max(a.y0, b.y0)
    return width > tolerance and height > tolerance


def _inside(box: Bbox, canvas: Bbox, tolerance: float = 0.5) -> bool:
    return (box.x0 >= canvas.x0 - tolerance and box.y0 >= canvas.y0 - tolerance
            and box.x1 <= canvas.x1 + tolerance and box.y1 <= canvas.y1 + tolerance)


def _layout_faults(fig, renderer) -> list[str]:
    """Panels whose tick labels, axis labels, titles or legends leave the canvas or run into
    another panel's; figure titles and legends that leave it or cover a panel."""
    canvas = fig.bbox
    panels = [(ax.get_gid() or f"axes {i}", ax.get_tightbbox(renderer))
              for i, ax in enumerate(fig.axes)]
    extras = [(f"text {t.get_text()[:30]!r}", t.get_window_extent(renderer))
              for t in fig.texts if t.get_text()]
    extras += [(f"legend {i}", lg.get_window_extent(renderer))
               for i, lg in enumerate(fig.legends)]
    faults = [f"{name} leaves the canvas" for name, box in panels + extras
              if not _inside(box, canvas)]
    faults += [f"{a} overlaps {b}" for i, (a, box_a) in enumerate(panels)
               for b, box_b in panels[i + 1:] if _overlap(box_a, box_b)]
    faults += [f"{a} overlaps {b}" for a, box_a in extras for b, box_b in panels
               if _overlap(box_a, box_b)]
    return faults


@pytest.mark.parametrize("sample", ["paper", "yawed"])
@pytest.mark.parametrize("name", FIGURES)
def test_labels_titles_and_legends_stay_on_the_canvas_and_apart(request, sample, name):
    md, _ = request.getfixturevalue(sample)
    fig, renderer = _drawn(load_scene(md), name)
    assert fig.get_layout_engine() is None
    assert _layout_faults(fig, renderer) == []


def test_fig5_layout_holds_the_label_of_the_hip_without_arm_motion(motion):
    scene = load_scene(motion)
    shifted = replace(scene.motion, root_no_arms=scene.motion.root_xyz[:, :2] - 0.1234)
    fig, renderer = _drawn(replace(scene, motion=shifted), "fig5_arm_cog")
    legend = fig.axes[0].get_legend().get_texts()
    assert any("max shift 123.4 mm" in text.get_text() for text in legend)
    assert _layout_faults(fig, renderer) == []


def test_the_layout_check_sees_a_legend_off_the_canvas_and_overlapping_panels(motion):
    fig, renderer = _drawn(load_scene(motion), "joints_legs")
    fig.subplots_adjust(right=0.99, hspace=0.0)
    fig.draw(renderer)
    faults = _layout_faults(fig, renderer)
    assert any("overlaps" in fault for fault in faults)
    fig, renderer = _drawn(load_scene(motion), "zmp_error")
    fig.subplots_adjust(right=0.9)
    fig.draw(renderer)
    assert "error leaves the canvas" in _layout_faults(fig, renderer)
