"""Playing a motion in the simulation: interpolation, the joint servos, the optional stabilizer.

The joints are driven by PyBullet's POSITION_CONTROL motors, each capped at the URDF's effort
limit. Such a motor solves, within the step's constraint solver, for the joint velocity

    v* = kp (q_d - q) / dt + kd (qd_d - qd) + qd,

kp = ``position_gain``, kd = ``velocity_gain``, dt the time step: with kd = 1 the joint is
asked to move at the desired velocity plus kp of the position error per step, a stiff servo
whose position error decays with a time constant dt / kp (3.3 ms at 1 kHz, kp = 0.3), as the
high-gain position servos of HRP-2. The motors' velocity is not capped at the URDF's
velocity limit: a capped motor would hide a demand beyond the limit behind a tracking lag,
whereas the velocity check reports it.

Nothing holds or resets the root or the joints once the motion starts. Signals are recorded
once per period of the motion files (``stride`` steps): positions at the end of the period,
forces, torques and velocities averaged over it, like a 200 Hz controller reading its sensors.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .bullet import pybullet
from .measure import CONTACT_FORCE_MIN, contact_rows, contact_wrenches, zmp_from_wrench
from .world import World

STANCE_DELAY = 0.025
"""s a foot must have stood alone on the ground before the stabilizer corrects its ankle."""
CLEARANCE_CAP = 0.3
"""m: robot-obstacle distances beyond this are not resolved (getClosestPoints' search)."""


@dataclass(frozen=True)
class Stabilizer:
    """ZMP feedback at the stance ankle, after the ankle damping control of HRP-2's stabilizer
    (Kajita et al., "Biped walking stabilization based on linear inverted pendulum tracking",
    IROS 2010): in single support, from ``STANCE_DELAY`` after the other foot left the ground,
    the ankle angle correction theta of the stance foot follows

        d theta / dt = -gain * e - theta / time_constant,   |theta| <= limit,

    with e the measured-minus-planned ZMP in the foot frame (x for the pitch, -y for the
    roll): a ZMP ahead of the plan lifts the toes, one to the left lifts the left edge, which
    moves the pressure back towards the plan. The delay keeps out the load transfers, where
    the planned ZMP crosses between the feet in 20 ms. The other corrections relax to zero: in
    double support the two feet and the stiff servos close a kinematic loop in which an
    ankle-only correction fights the other leg. Without the body-level loop of the full
    stabilizer, the leaning of the body that the correction causes feeds back positively at
    low frequencies: the loop stays stable while gain * time_constant * CoM height < 1.
    """

    gain: float
    time_constant: float
    limit: float

    def rate(self, correction: np.ndarray, error_world: np.ndarray, foot_yaw: np.ndarray,
             stance: np.ndarray) -> np.ndarray:
        """d theta / dt (2 feet, [pitch, roll]) in rad/s at the corrections ``correction``.

        ``error_world`` (2,) the ZMP error in the world frame (m), ``foot_yaw`` (2,) rad,
        ``stance`` (2,) which foot is corrected (at most one); right foot first.
        """
        cos, sin = np.cos(foot_yaw), np.sin(foot_yaw)
        along = cos * error_world[0] + sin * error_world[1]
        across = -sin * error_world[0] + cos * error_world[1]
        drive = np.column_stack([-along, across]) * self.gain * stance[:, None]
        return drive - correction / self.time_constant


@dataclass(frozen=True)
class Playback:
    """How the motion is played: servo gains, standing time before, fall detection."""

    position_gain: float
    velocity_gain: float
    settle_time: float
    stride: int
    fall_height: float
    stabilizer: Stabilizer | None = None


@dataclass(frozen=True, eq=False)
class Schedule:
    """The commands at the simulation rate: ``times`` (K,) are the ends of the steps (s);
    ``q`` (K, J) the postures to reach by then and ``qd`` their velocities (rad, rad/s, .pos
    order); ``zmp_ref`` (K, 2) the planned ZMP and ``root_z`` (K,) the planned WAIST height
    (world frame, m); ``start`` (J,) the first posture of the motion.
    """

    times: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    zmp_ref: np.ndarray
    root_z: np.ndarray
    start: np.ndarray


def interpolate(times: np.ndarray, values: np.ndarray, at: np.ndarray):
    """Linear interpolation of ``values`` (N, D) sampled at ``times`` (N,), and its slope,
    at ``at`` (K,); the last sample holds (zero slope) after the end."""
    segment = np.clip(np.searchsorted(times, at, side="right") - 1, 0, len(times) - 2)
    span = times[segment + 1] - times[segment]
    weight = np.clip((at - times[segment]) / span, 0.0, 1.0)
    slope = (values[segment + 1] - values[segment]) / span[:, None]
    inside = (at <= times[-1])[:, None]
    return values[segment] + weight[:, None] * slope * span[:, None], np.where(inside, slope, 0.0)


def schedule(times, pos, zmp_ref, root_z, time_step: float, hold_time: float) -> Schedule:
    """Commands every ``time_step`` from the first step to ``hold_time`` after the last sample:
    the 5 ms samples linearly interpolated, then the last posture held."""
    count = int(round((times[-1] - times[0] + hold_time) / time_step))
    at = times[0] + time_step * np.arange(1, count + 1)
    q, qd = interpolate(times, pos, at)
    zmp, _ = interpolate(times, zmp_ref, at)
    z, _ = interpolate(times, np.asarray(root_z)[:, None], at)
    return Schedule(times=at, q=q, qd=qd, zmp_ref=zmp, root_z=z[:, 0], start=pos[0])


@dataclass(frozen=True, eq=False)
class Recording:
    """What the simulation measured, once per period (``stride`` steps) at ``times`` (M,) s.

    World frame throughout. ``wrench`` (M, 3, 6): contact force and moment about the world
    origin on the right foot, the left foot and any other link (N, N m), period means;
    ``q`` (M, J) joint angles at the period's end, ``qd`` and ``tau`` (M, J) period means of
    the joint velocities and applied motor torques; ``base_xyz``/``base_quat`` PyBullet's root
    CoM frame; ``sole_xyz`` (M, 2, 3), ``sole_quat`` (M, 2, 4) the sole frames; ``com``
    (M, 3) the whole-body CoM; ``clearance`` (M,) the robot-obstacle distance (capped at
    ``CLEARANCE_CAP``); ``obstacle_contacts`` (M,) contact points with the obstacle summed over
    the period and ``obstacle_links`` the robot links that touched it; ``self_contacts`` (M,)
    contact points between two links of the robot summed over the period and ``self_links``
    the pairs that touched ("LLEG_LINK5 / RLEG_LINK5"); ``correction`` (M, 2, 2)
    the stabilizer's ankle pitch and roll corrections (rad); ``fell_at`` the time the run was
    stopped because the robot fell, or None; ``snapshots`` (time, RGB image) pairs.
    """

    times: np.ndarray
    wrench: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    base_xyz: np.ndarray
    base_quat: np.ndarray
    sole_xyz: np.ndarray
    sole_quat: np.ndarray
    com: np.ndarray
    clearance: np.ndarray
    obstacle_contacts: np.ndarray
    obstacle_links: tuple[str, ...]
    self_contacts: np.ndarray
    self_links: tuple[str, ...]
    correction: np.ndarray
    fell_at: float | None
    snapshots: tuple[tuple[float, np.ndarray], ...]


def settle(world: World, posture: np.ndarray, playback: Playback) -> None:
    """Stand for ``settle_time`` with the servos holding ``posture``."""
    for _ in range(int(round(playback.settle_time / world.time_step))):
        command(world, posture, np.zeros_like(posture), playback)
        world.client.stepSimulation()


def command(world: World, q: np.ndarray, qd: np.ndarray, playback: Playback) -> None:
    """Set every joint's position servo: target ``q``, ``qd``, force capped at the effort."""
    count = len(world.joints)
    world.client.setJointMotorControlArray(
        world.robot, world.joints.tolist(), pybullet.POSITION_CONTROL, targetPositions=q.tolist(),
        targetVelocities=qd.tolist(), forces=world.effort_limit.tolist(),
        positionGains=[playback.position_gain] * count,
        velocityGains=[playback.velocity_gain] * count)


def simulate(world: World, plan: Schedule, playback: Playback, ankles: np.ndarray,
             snapshot: Callable[[], np.ndarray] | None = None, snapshot_times=(),
             progress: Callable[[float], None] | None = None) -> Recording:
    """Settle, then play ``plan``; stop early once the robot has fallen (its WAIST, taken as
    upright, ``fall_height`` below the plan).

    ``ankles`` (2, 2): .pos columns of the ankle pitch and roll joints, right leg first, where
    the stabilizer adds its corrections. The stabilizer's rate is updated once per period from
    the period's mean ZMP and integrated at every step, so that the commands stay continuous.
    ``snapshot`` renders the scene at the periods nearest ``snapshot_times``; ``progress``
    receives the fraction played once per period.
    """
    stride, dt = playback.stride, world.time_step
    periods = len(plan.times) // stride
    shots = {int(round(t / (stride * dt))) - 1: t for t in snapshot_times}
    state = {"correction": np.zeros((2, 2)), "rate": np.zeros((2, 2)), "alone": np.zeros(2)}
    log: dict[str, list] = {key: [] for key in Recording.__dataclass_fields__}
    touched: dict[str, set[str]] = {"obstacle": set(), "self": set()}
    settle(world, plan.start, playback)
    fell_at = None
    for period in range(periods):
        log["correction"].append(state["correction"])
        steps = range(period * stride, (period + 1) * stride)
        sums = _play(world, plan, playback, ankles, steps, state, touched)
        sample = _sample(world, plan.times[steps[-1]], sums, stride)
        for key, value in sample.items():
            log[key].append(value)
        if playback.stabilizer is not None:
            _stabilize(playback.stabilizer, state, sample, plan.zmp_ref[steps[-1]], stride * dt)
        if period in shots and snapshot is not None:
            log["snapshots"].append((shots[period], snapshot()))
        if progress is not None:
            progress((period + 1) / periods)
        waist_z = sample["base_xyz"][2] - world.root_inertial[0][2]
        if plan.root_z[steps[-1]] - waist_z > playback.fall_height:
            fell_at = float(plan.times[steps[-1]])
            break
    arrays = {key: np.array(log[key], dtype=float) for key in log
              if key not in ("snapshots", "obstacle_links", "self_links", "fell_at")}
    return Recording(**arrays, obstacle_links=tuple(sorted(touched["obstacle"])),
                     self_links=tuple(sorted(touched["self"])), fell_at=fell_at,
                     snapshots=tuple(log["snapshots"]))


def _play(world: World, plan: Schedule, playback: Playback, ankles: np.ndarray, steps,
          state: dict, touched: dict[str, set[str]]) -> dict:
    """Run the simulation over ``steps``: the period's mean contact wrench, sums of the joint
    velocities and torques, of the obstacle contacts and of the contacts between the robot's
    own links, the last joint angles; the links that touched added to ``touched``."""
    c, robot, dt, joints = world.client, world.robot, world.time_step, world.joints.tolist()
    stabilizer = playback.stabilizer
    sums = {"tau": 0.0, "qd": 0.0, "obstacle": 0, "self": 0}
    rows = []
    for k in steps:
        target = plan.q[k]
        if stabilizer is not None:
            state["correction"] = np.clip(state["correction"] + dt * state["rate"],
                                          -stabilizer.limit, stabilizer.limit)
            target = target.copy()
            target[ankles] += state["correction"]
        command(world, target, plan.qd[k], playback)
        c.stepSimulation()
        rows += contact_rows(c.getContactPoints(robot, world.ground), k - steps[0])
        states = c.getJointStates(robot, joints)
        sums["tau"] = sums["tau"] + np.array([s[3] for s in states])
        sums["qd"] = sums["qd"] + np.array([s[1] for s in states])
        hits = c.getContactPoints(robot, world.obstacle)
        sums["obstacle"] += len(hits)
        touched["obstacle"].update(world.link_names[h[3] + 1] for h in hits)
        own = c.getContactPoints(robot, robot)
        sums["self"] += len(own)
        touched["self"].update(" / ".join(sorted((world.link_names[h[3] + 1],
                                                  world.link_names[h[4] + 1]))) for h in own)
    sums["wrench"] = contact_wrenches(np.array(rows), world.feet, len(steps)).mean(axis=0)
    sums["q"] = np.array([s[0] for s in states])
    return sums


def _sample(world: World, t: float, sums: dict, stride: int) -> dict:
    """One recorded sample: period means of the sums, the state at the period's end."""
    c, robot = world.client, world.robot
    base_xyz, base_quat = c.getBasePositionAndOrientation(robot)
    frames = c.getLinkStates(robot, list(range(len(world.link_names) - 1)))
    coms = np.vstack([base_xyz, [f[0] for f in frames]])
    soles = [frames[s] for s in world.soles]
    distances = [p[8] for p in c.getClosestPoints(robot, world.obstacle, CLEARANCE_CAP)]
    return {"times": t, "wrench": sums["wrench"], "q": sums["q"],
            "qd": sums["qd"] / stride, "tau": sums["tau"] / stride, "base_xyz": base_xyz,
            "base_quat": base_quat, "sole_xyz": [s[4] for s in soles],
            "sole_quat": [s[5] for s in soles], "com": world.masses @ coms / world.mass,
            "clearance": min(distances, default=CLEARANCE_CAP),
            "obstacle_contacts": sums["obstacle"], "self_contacts": sums["self"]}


def _stabilize(stabilizer: Stabilizer, state: dict, sample: dict, zmp_ref: np.ndarray,
               period: float) -> None:
    """Update the stabilizer's ``state`` (``alone``: time each foot has stood alone on the
    ground, s; ``rate`` of the corrections) from the period's mean contact wrench."""
    wrench = sample["wrench"]
    in_contact = wrench[:2, 2] > CONTACT_FORCE_MIN
    state["alone"] = np.where(in_contact & (in_contact.sum() == 1), state["alone"] + period, 0.0)
    error = zmp_from_wrench(wrench.sum(axis=0)) - zmp_ref
    stance = state["alone"] >= STANCE_DELAY
    if not np.isfinite(error).all():
        error, stance = np.zeros(2), np.zeros(2, dtype=bool)
    yaw = np.array([pybullet.getEulerFromQuaternion(q)[2] for q in sample["sole_quat"]])
    state["rate"] = stabilizer.rate(state["correction"], error, yaw, stance)
