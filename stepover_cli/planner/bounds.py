"""One assessment of a planned motion against every bound the planner guards.

Each bound gives a normalised margin m per sample: m >= 0 inside the bound, m < 0 outside,
0 on the bound and 1 "far" from it; a Margin keeps the worst sample of one bound and one
joint or body. The worst margin over all of them is one continuous objective for a
parameter search, and the worst violation is the reason a motion is infeasible.

Normalisation by kind (q joint angle, rad; v speed, rad/s; tau torque, N m; lengths m):

- joint range: min(q - q_lower, q_upper - q) / ((q_upper - q_lower) / 2): 1 at mid-range.
- joint speed: 1 - |v| / (reserve v_max): 1 at rest, 0 at the reserved share of the URDF
  velocity limit (verify's ``joint_utilisation_max``).
- joint torque: 1 - |tau| / (reserve tau_max), the URDF effort and the same reserve.
- knee: (q_k - q_min) / ((q_k,upper - q_min) / 2): the knee's usable range [q_min, q_upper]
  (section III-A: q_k never below q_min, away from the singular overstretched knee; section
  IV: the landing leg's overstretch), 1 at its middle.
- leg reach: (1 - r) / (1 - r_mid), r the hip-to-ankle distance over the straight leg, r_mid
  that of a knee in the middle of its usable range: 0 for a straight leg, 1 where the knee
  margin is 1.
- safety box: the signed clearance to the obstacle's safety box (section III-A) over the
  safety margin: the distance outside the box, the depth inside it.
- leg clearance: (d - d_min) / d_min, d the distance between the legs, d_min the profile's
  ``margins.leg_clearance``.
- support polygon: the signed distance of the multibody ZMP inside the support polygon over
  half the sole width: 1 means the ZMP is half a sole width inside the edge.
- ground: (z + tolerance) / tolerance, z the height of a sole corner: 1 on the ground, 0 a
  tolerance below it.

Frames: world frame throughout; times in s.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..config.robot_config import Sole
from ..errors import InfeasibleError
from ..robot import LegSolution, Robot
from ..robot.geometry import SIDES, SOLE_CORNERS, Segments, rotate_xy
from ..robot.leg_ik import KNEE
from .footsteps import FootstepPlan
from .trajectories import FeetMotion

KINDS = ("joint range", "joint speed", "joint torque", "knee", "leg reach", "safety box",
         "leg clearance", "support polygon", "ground")
"""The bounds assessed, in the order of the report."""


@dataclass(frozen=True)
class Margin:
    """The worst sample of one bound for one joint or body.

    ``value`` is the quantity bounded at that sample and ``limit`` its bound (in ``unit``:
    "rad", "rad/s", "N m", "m" or "1" for the leg reach), ``reserve`` the share of ``limit``
    the bound allows (verify's reserve for speeds and torques, 1 for every other kind),
    ``time`` the sample's time (s) and ``margin`` the normalised margin (module docstring).
    """

    kind: str
    subject: str
    value: float
    limit: float
    unit: str
    reserve: float
    time: float
    margin: float

    def describe(self) -> str:
        """One clause naming the subject, its value against the bound, and the time."""
        return f"{PHRASES[self.kind](self)}, at t = {self.time:.3f} s"


@dataclass(frozen=True)
class Assessment:
    """The margins of one motion to every bound, one Margin per bound and joint or body."""

    margins: tuple[Margin, ...]

    @property
    def worst(self) -> Margin:
        """The smallest normalised margin (the first of equal ones)."""
        return min(self.margins, key=lambda m: m.margin)

    @property
    def violations(self) -> tuple[Margin, ...]:
        """The broken bounds (negative margins), worst first."""
        return tuple(sorted((m for m in self.margins if m.margin < 0.0), key=lambda m: m.margin))

    @property
    def objective(self) -> float:
        """The worst normalised margin: >= 0 when every bound holds; to be maximised."""
        return self.worst.margin

    def reason(self) -> str:
        """One line naming the worst violation, or the closest bound when none is broken."""
        if self.violations:
            return self.worst.describe()
        return f"every bound holds; the closest: {self.worst.describe()}"

    def counts(self) -> dict[str, int]:
        """The number of broken bounds (joints or bodies) by kind, in the order of KINDS."""
        broken = Counter(m.kind for m in self.violations)
        return {kind: broken[kind] for kind in KINDS if broken[kind]}

    def error(self) -> InfeasibleError:
        """The InfeasibleError of the worst violation, naming its bound and subject."""
        worst = self.worst
        return InfeasibleError(self.reason(), bound=worst.kind, joint=worst.subject)


@dataclass(frozen=True, eq=False)
class Dynamics:
    """Inverse dynamics of a motion: the joint torques (N, n_joints, N m, .pos order) and the
    contact wrenches (N, 2, 6) of the soles, right then left, each (force N, moment N m) at
    the sole frame's origin in world-aligned axes; a swinging foot's is zero."""

    torques: np.ndarray
    wrenches: np.ndarray


def _worst_per_column(kind: str, subjects, value: np.ndarray, limit: np.ndarray,
                      margin: np.ndarray, times: np.ndarray, unit: str,
                      reserve: float) -> tuple[Margin, ...]:
    """One Margin per column of the (N, S) series ``margin`` at its smallest sample;
    ``value`` and ``limit`` broadcast to (N, S)."""
    k = np.argmin(margin, axis=0)
    cols = np.arange(margin.shape[1])
    value, limit = (np.broadcast_to(x, margin.shape)[k, cols] for x in (value, limit))
    return tuple(Margin(kind, str(s), float(v), float(b), unit, reserve, float(times[i]),
                        float(margin[i, j]))
                 for s, v, b, i, j in zip(subjects, value, limit, k, cols, strict=True))


def _limited(limit: np.ndarray) -> np.ndarray:
    """Mask of the joints with a finite positive limit (URDFs write 0 or inf for none)."""
    return np.isfinite(limit) & (limit > 0.0)


def joint_speeds(robot: Robot, q: np.ndarray, times: np.ndarray) -> np.ndarray:
    """|joint speed| (N, joints in .pos order), rad/s, of the motion ``q`` at ``times``."""
    return np.abs(np.gradient(q[:, robot.pos_index], times, axis=0))


def joint_range_margins(robot: Robot, q: np.ndarray, times: np.ndarray) -> tuple[Margin, ...]:
    """The joints (.pos order) of configurations q (N, nq) against their URDF ranges (rad)."""
    lower = robot.model.lowerPositionLimit[robot.pos_index]
    upper = robot.model.upperPositionLimit[robot.pos_index]
    keep = _limited(upper - lower)
    angle = q[:, robot.pos_index[keep]]
    lower, upper = lower[keep], upper[keep]
    margin = np.minimum(angle - lower, upper - angle) / (0.5 * (upper - lower))
    nearer = np.where(angle - lower < upper - angle, lower, upper)
    names = np.array(robot.joint_names)[keep]
    return _worst_per_column("joint range", names, angle, nearer, margin, times, "rad", 1.0)


def joint_speed_margins(robot: Robot, v: np.ndarray, times: np.ndarray,
                        reserve: float) -> tuple[Margin, ...]:
    """The joint speeds of velocities v (N, nv) (``multibody_zmp.velocities``) against
    ``reserve`` times their URDF velocity limits (rad/s)."""
    limit = robot.model.velocityLimit[robot.v_index]
    keep = _limited(limit)
    speed = np.abs(v[:, robot.v_index[keep]])
    margin = 1.0 - speed / (reserve * limit[keep])
    names = np.array(robot.joint_names)[keep]
    return _worst_per_column("joint speed", names, speed, limit[keep], margin, times, "rad/s",
                             reserve)


def joint_torque_margins(robot: Robot, torques: np.ndarray, times: np.ndarray,
                         reserve: float) -> tuple[Margin, ...]:
    """Joint torques (N, n_joints, .pos order, N m) against ``reserve`` times the URDF
    efforts."""
    limit = robot.model.effortLimit[robot.v_index]
    keep = _limited(limit)
    torque = np.abs(torques[:, keep])
    margin = 1.0 - torque / (reserve * limit[keep])
    names = np.array(robot.joint_names)[keep]
    return _worst_per_column("joint torque", names, torque, limit[keep], margin, times, "N m",
                             reserve)


def stance(steps: FootstepPlan, times: np.ndarray) -> np.ndarray:
    """Which feet stand at ``times`` (N,): (N, 2) bool, right then left; a foot is in the air
    strictly between a step's lift-off and touch-down."""
    out = np.ones((len(times), len(SIDES)), dtype=bool)
    for step in steps.steps:
        out[:, SIDES.index(step.side)] &= ~((times > step.t_start) & (times < step.t_end))
    return out


def _sole_terms(robot: Robot, q: np.ndarray, v: np.ndarray, a: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per sample: RNEA's M(q) a + h(q, v) (N, nv), the soles' frame Jacobians (N, 2, 6, nv)
    in world-aligned axes at the sole frames' origins, and those origins (N, 2, 3)."""
    model = robot.model
    data = model.createData()
    frames = [robot.legs[side].sole_frame for side in SIDES]
    tau = np.empty((len(q), model.nv))
    jac = np.empty((len(q), len(frames), 6, model.nv))
    origin = np.empty((len(q), len(frames), 3))
    for k in range(len(q)):
        tau[k] = pin.rnea(model, data, q[k], v[k], a[k])
        pin.computeJointJacobians(model, data, q[k])
        for i, frame in enumerate(frames):
            origin[k, i] = pin.updateFramePlacement(model, data, frame).translation
            jac[k, i] = pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)
    return tau, jac, origin


def foot_weights(standing: np.ndarray, zmp: np.ndarray, soles_xy: np.ndarray) -> np.ndarray:
    """The share (N, 2) of the contact wrench each foot takes: the stance flags (N, 2) in
    single support; in double support (1 - alpha, alpha) with alpha the ZMP's (N, 2)
    position between the right (alpha = 0) and the left (alpha = 1) sole origins (N, 2, 2),
    its projection on the line through them clipped to [0, 1]."""
    span = soles_xy[:, 1] - soles_xy[:, 0]
    alpha = np.clip(np.einsum("ni,ni->n", zmp - soles_xy[:, 0], span)
                    / np.einsum("ni,ni->n", span, span), 0.0, 1.0)
    both = standing.all(axis=1)
    return np.where(both[:, None], np.column_stack([1.0 - alpha, alpha]), standing.astype(float))


def inverse_dynamics(robot: Robot, q: np.ndarray, v: np.ndarray, a: np.ndarray,
                     standing: np.ndarray, zmp: np.ndarray) -> Dynamics:
    """Joint torques tau = M(q) a + h(q, v) - J_c^T f_c of the floating-base robot.

    q (N, nq), v and a (N, nv) as ``multibody_zmp.velocities`` gives them; ``standing``
    (N, 2) the stance feet (``stance``), ``zmp`` (N, 2) the multibody ZMP. The contact
    wrenches f_c of the standing soles solve the 6 root rows A f = (M a + h)_root,
    A = [J_right,root^T J_left,root^T]: with the foot weights W = diag(w_r I, w_l I) of
    ``foot_weights``, the weighted minimum-norm solution f = W A^T (A W A^T)^-1 b. In single
    support the swing foot's weight is 0 and f is the unique wrench of the stance foot; in
    double support the ZMP's position between the feet shares it, so the torques run
    continuously through the support changes.
    """
    tau, jac, origin = _sole_terms(robot, q, v, a)
    weights = foot_weights(standing, zmp, origin[:, :, :2])
    rows = np.concatenate([jac[:, i, :, :6].transpose(0, 2, 1) for i in range(len(SIDES))],
                          axis=2)
    weighted = rows * np.repeat(weights, 6, axis=1)[:, None, :]
    gram = weighted @ rows.transpose(0, 2, 1)
    wrench = np.einsum("nji,nj->ni", weighted, np.linalg.solve(gram, tau[:, :6, None])[..., 0])
    wrenches = wrench.reshape(len(q), len(SIDES), 6)
    generalised = tau - np.einsum("nsij,nsi->nj", jac, wrenches)
    return Dynamics(torques=generalised[:, robot.v_index], wrenches=wrenches)


def _straight_share(thigh: float, shank: float, knee: float) -> float:
    """Hip-to-ankle distance over thigh + shank with the knee bent by ``knee`` (rad): the
    law of cosines C^2 = A^2 + B^2 + 2AB cos(q_k) of the leg IK."""
    return float(np.sqrt(thigh**2 + shank**2 + 2 * thigh * shank * np.cos(knee))
                 / (thigh + shank))


def knee_margins(robot: Robot, legs: dict[str, LegSolution],
                 times: np.ndarray) -> tuple[Margin, ...]:
    """Each knee q_k (rad) against q_min (section III-A: "a minimum angle (q_min) for the
    knee angle (q_k) which can not be exceeded in order to avoid the singular configuration
    of knee overstretch"; section IV: the landing leg overstretches when the hip lags),
    over half its usable range [q_min, q_upper]."""
    q_min = robot.config.knee_min
    out = []
    for side, solution in legs.items():
        half = 0.5 * (robot.legs[side].upper[KNEE] - q_min)
        knee = solution.knee[:, None]
        out += _worst_per_column("knee", [f"{side} knee"], knee, np.array(q_min),
                                 (knee - q_min) / half, times, "rad", 1.0)
    return tuple(out)


def reach_margins(robot: Robot, legs: dict[str, LegSolution],
                  times: np.ndarray) -> tuple[Margin, ...]:
    """Each leg's hip-to-ankle distance over its straight length (``LegSolution.reach``)
    against the straight leg (1), scaled so that 1 is a knee in the middle of its usable
    range [q_min, q_upper]."""
    out = []
    for side, solution in legs.items():
        leg = robot.legs[side]
        middle = 0.5 * (robot.config.knee_min + leg.upper[KNEE])
        scale = 1.0 - _straight_share(leg.thigh, leg.shank, middle)
        reach = solution.reach[:, None]
        out += _worst_per_column("leg reach", [f"{side} leg"], reach, np.array(1.0),
                                 (1.0 - reach) / scale, times, "1", 1.0)
    return tuple(out)


def signed_box_clearance(to_box: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """The signed clearance (m) of bodies to the safety box from their distances to the box
    (0 when touching or inside, as ``collision.segment_box_distance`` gives them) and the
    depths they reach into it (``collision.segment_box_depth``): the distance outside the
    box, minus the depth inside it."""
    return np.where(to_box > 0.0, to_box, -depth)


def clearance_margin(kind: str, distance: np.ndarray, bodies, times: np.ndarray,
                     minimum: float, scale: float) -> Margin:
    """The worst of the distances (N,) (m) of the bodies ``bodies`` (N labels) at ``times``
    (N,) against ``minimum`` (m), normalised by ``scale`` (m): (d - minimum) / scale.

    The safety box: ``signed_box_clearance``, minimum 0, scale the safety margin. Between
    the legs: the distance, minimum and scale ``margins.leg_clearance``. A minimum already
    found (``leg_clearance.LegClearance``) is the series of one sample.
    """
    distance = np.asarray(distance, dtype=float)
    k = int(np.argmin(distance))
    return Margin(kind, str(bodies[k]), float(distance[k]), minimum, "m", 1.0,
                  float(times[k]), float((distance[k] - minimum) / scale))


def _signed_inside(points: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """Signed distance (P,) of points (P, 2) inside the convex polygon ``hull`` (M, 2,
    counter-clockwise): the distance to its boundary, negative outside."""
    start, end = hull, np.roll(hull, -1, axis=0)
    edge = end - start
    rel = points[:, None, :] - start[None]
    s = np.clip(np.einsum("pmi,mi->pm", rel, edge) / np.einsum("mi,mi->m", edge, edge), 0, 1)
    gap = np.linalg.norm(rel - s[..., None] * edge, axis=-1).min(axis=1)
    left = edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]
    return np.where((left >= 0.0).all(axis=1), gap, -gap)


def support_margin(sole: Sole, zmp: np.ndarray, feet: FeetMotion, standing: np.ndarray,
                   times: np.ndarray) -> Margin:
    """The ZMP (N, 2) inside the support polygon: the convex hull of the standing soles
    (``standing`` (N, 2), the soles flat at the planned feet), over half the sole width."""
    from scipy.spatial import ConvexHull  # qhull: only when the support polygon is asked
    xy = np.stack([feet.position[side][:, :2] for side in SIDES], axis=1)
    yaw = np.stack([feet.yaw[side] for side in SIDES], axis=1)
    key = np.column_stack([standing, (xy * standing[..., None]).reshape(len(zmp), -1),
                           yaw * standing])
    _, first, group = np.unique(key, axis=0, return_index=True, return_inverse=True)
    signed = np.empty(len(zmp))
    group = group.ravel()
    for g, k in enumerate(first):
        corners = rotate_xy(sole.corners()[:, :2], yaw[k, standing[k], None]) \
            + xy[k, standing[k], None, :]
        points = corners.reshape(-1, 2)
        rows = group == g
        signed[rows] = _signed_inside(zmp[rows], points[ConvexHull(points).vertices])
    k = int(np.argmin(signed))
    feet_names = " and ".join(s for s, on in zip(SIDES, standing[k], strict=True) if on)
    return Margin("support polygon", f"{feet_names} sole", float(signed[k]), 0.0, "m", 1.0,
                  float(times[k]), float(signed[k] / (0.5 * sole.width)))


def ground_margins(segments: Segments, times: np.ndarray,
                   tolerance: float) -> tuple[Margin, ...]:
    """The sole corners (the start points of the sole edges of ``segments``, world frame)
    against the ground z = 0 less ``tolerance`` (m), one Margin per side."""
    out = []
    for side in SIDES:
        soles = [j for j, i in enumerate(segments.ids) if i.part == "sole" and i.side == side]
        z = segments.start[:, soles, 2]
        k, j = np.unravel_index(np.argmin(z), z.shape)
        corner = SOLE_CORNERS[side][segments.ids[soles[j]].index - 1]
        out.append(Margin("ground", f"{side} sole {corner} corner", float(z[k, j]), -tolerance,
                          "m", 1.0, float(times[k]), float((z[k, j] + tolerance) / tolerance)))
    return tuple(out)


def _percent(m: Margin) -> str:
    return (f"{100 * m.value / m.limit:.0f} % of its {m.limit:.2f} {m.unit} limit "
            f"({100 * m.reserve:.0f} % reserve)")


def _angle(m: Margin) -> str:
    side = "inside" if m.margin >= 0.0 else "past"
    return (f"{m.subject} at {np.degrees(m.value):.1f} deg, "
            f"{np.degrees(abs(m.value - m.limit)):.1f} deg {side} its "
            f"{np.degrees(m.limit):.1f} deg limit")


def _mm(length: float) -> str:
    return f"{1000 * abs(length):.1f} mm"


PHRASES = {
    "joint range": _angle,
    "joint speed": lambda m: f"{m.subject} turns at {m.value:.2f} rad/s, {_percent(m)}",
    "joint torque": lambda m: f"{m.subject} needs {m.value:.1f} N m, {_percent(m)}",
    "knee": lambda m: (f"the {m.subject} bends to {np.degrees(m.value):.1f} deg "
                       f"(q_min {np.degrees(m.limit):.1f} deg)"),
    "leg reach": lambda m: f"the {m.subject} reaches {m.value:.4f} of its straight length",
    "safety box": lambda m: (f"the {m.subject} comes {_mm(m.value)} "
                             f"{'outside' if m.value >= 0 else 'inside'} the obstacle's "
                             f"safety box" + (f" (touching to {_mm(m.limit)} allowed)"
                                              if m.limit < 0 else "")),
    "leg clearance": lambda m: (f"the legs come {_mm(m.value)} apart, {m.subject} (they "
                                f"must keep {_mm(m.limit)}, margins.leg_clearance)"),
    "support polygon": lambda m: (f"the multibody ZMP is {_mm(m.value)} "
                                  f"{'inside' if m.value >= 0 else 'outside'} the support "
                                  f"polygon of the {m.subject}"),
    "ground": lambda m: (f"the {m.subject} is {_mm(m.value)} "
                         f"{'above' if m.value >= 0 else 'below'} the ground "
                         f"(tolerance {_mm(m.limit)})"),
}
"""How a Margin of each kind reads in a reason (values in SI, shown in deg and mm)."""
