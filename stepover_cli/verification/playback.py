"""Playing a motion in the simulation: interpolation, the joint servos, the optional stabilizer.

The joints are driven by PyBullet's POSITION_CONTROL motors, each capped at the URDF's effort
limit. Such a motor solves, within the step's constraint solver, for the joint velocity

    v* = kp (q_d - q) / dt + kd (qd_d - qd) + qd,

kp = ``position_gain``, kd = ``velocity_gain``, dt the time step: with kd = 1 the joint is
asked to move at the desired velocity plus kp of the position error per step, a stiff servo
whose position error decays with a time constant dt / kp (3.3 ms at 600 Hz, kp = 0.5), as the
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
from itertools import chain
from operator import itemgetter

import numpy as np

from .bullet import pybullet
from .measure import CONTACT_FORCE_MIN, contact_rows, contact_wrenches, zmp_from_wrench
from .world import World, sole_frames

STANCE_DELAY = 0.025
"""s a foot must have stood alone on the ground before the stabilizer corrects its ankle."""
CLEARANCE_CAP = 0.3
"""m: robot-obstacle distances beyond this are not resolved (getClosestPoints' search)."""
_POSITION, _DISTANCE = itemgetter(0), itemgetter(8)
"""The CoM position of a getLinkStates link state; the distance of a getClosestPoints point."""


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
    the pairs that touched ("LLEG_LINK5 / RLEG_LINK5"), counting only the points that carry a
    normal force (Bullet keeps points of its contact manifold while the shapes are a few mm
    apart: TALOS's thighs 6 mm apart gave 1171 points without force); ``correction`` (M, 2, 2)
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


def servo(world: World, playback: Playback) -> Callable[[list, list], None]:
    """The command of the joint servos: a function setting every joint's position servo to
    a target posture and velocity (.pos order, lists; rad, rad/s), its force capped at the
    effort limit. The joint indices, force caps and gains are built once."""
    client, robot, joints = world.client, world.robot, world.joints.tolist()
    forces = world.effort_limit.tolist()
    position_gains = [playback.position_gain] * len(joints)
    velocity_gains = [playback.velocity_gain] * len(joints)
    set_motors, mode = pybullet.setJointMotorControlArray, pybullet.POSITION_CONTROL

    def command(q: list, qd: list) -> None:
        set_motors(robot, joints, mode, targetPositions=q, targetVelocities=qd, forces=forces,
                   positionGains=position_gains, velocityGains=velocity_gains,
                   physicsClientId=client)

    return command


def settle(world: World, posture: np.ndarray, playback: Playback) -> None:
    """Stand for ``settle_time`` with the servos holding ``posture``."""
    command, step, client = servo(world, playback), pybullet.stepSimulation, world.client
    q, qd = posture.tolist(), [0.0] * len(posture)
    for _ in range(int(round(playback.settle_time / world.time_step))):
        command(q, qd)
        step(physicsClientId=client)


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

    Read at every step: the robot's contact points (the wrench is a period mean, and a contact
    with the obstacle or between the robot's own links may last a single step) and the joint
    states (the torques and velocities are period means); at each period's end the root pose,
    the link frames and the obstacle distance. Python objects live one period: its commands
    become lists at its start, a step only keeps what PyBullet returns, and that becomes
    numbers at its end, in arrays allocated for the whole run.
    """
    client, robot, dt, stride = world.client, world.robot, world.time_step, playback.stride
    joints = world.joints.tolist()
    step, contact_points = pybullet.stepSimulation, pybullet.getContactPoints
    joint_states = pybullet.getJointStates
    periods = len(plan.times) // stride
    shots = {int(round(t / (stride * dt))) - 1: t for t in snapshot_times}
    state = {"correction": np.zeros((2, 2)), "rate": np.zeros((2, 2)), "alone": np.zeros(2)}
    log = _allocate(periods, stride, len(joints))
    rows, snapshots, links = [], [], list(range(len(world.link_names) - 1))
    command = servo(world, playback)
    settle(world, plan.start, playback)
    fell_at, period = None, -1
    for period in range(periods):
        log["correction"][period] = state["correction"]
        points, states, first = [], [], period * stride
        q, qd = plan.q[first:first + stride].tolist(), plan.qd[first:first + stride].tolist()
        for k in range(stride):
            command(_corrected(playback.stabilizer, state, plan.q[first + k], ankles, dt)
                    if playback.stabilizer is not None else q[k], qd[k])
            step(physicsClientId=client)
            points.append(contact_points(robot, physicsClientId=client))
            states.append(joint_states(robot, joints, physicsClientId=client))
        rows.append(contact_rows(points, first))
        log["joints"][first:first + stride] = _joint_rows(states)
        _read_period(world, log, period, links)
        last = first + stride - 1
        if playback.stabilizer is not None:
            _stabilize(playback.stabilizer, state, _period_wrench(world, rows[-1], first, stride),
                       log["sole_quat"][period], plan.zmp_ref[last], stride * dt)
        if period in shots and snapshot is not None:
            snapshots.append((shots[period], snapshot()))
        if progress is not None:
            progress((period + 1) / periods)
        if plan.root_z[last] - (log["base_xyz"][period, 2] - world.root_inertial[0][2]) \
                > playback.fall_height:
            fell_at = float(plan.times[last])
            break
    return _recording(world, plan.times[stride - 1::stride][:period + 1], stride, log,
                      np.concatenate(rows), fell_at, tuple(snapshots))


def _allocate(periods: int, stride: int, joints: int) -> dict[str, np.ndarray]:
    """The arrays ``simulate`` fills: per step the joint angles, velocities and torques
    (steps, J, 3), per period the root pose, sole frames, CoM, obstacle distance and the
    stabilizer's corrections."""
    return {"joints": np.zeros((periods * stride, joints, 3)), "base_xyz": np.zeros((periods, 3)),
            "base_quat": np.zeros((periods, 4)), "sole_xyz": np.zeros((periods, 2, 3)),
            "sole_quat": np.zeros((periods, 2, 4)), "com": np.zeros((periods, 3)),
            "clearance": np.zeros(periods), "correction": np.zeros((periods, 2, 2))}


def _joint_rows(states: list) -> np.ndarray:
    """The angles, velocities and motor torques (steps, J, 3) of the joints from each step's
    ``getJointStates``."""
    angle, velocity, _, torque = zip(*chain.from_iterable(states))
    return np.array((angle, velocity, torque)).reshape(3, len(states), -1).transpose(1, 2, 0)


def _read_period(world: World, log: dict[str, np.ndarray], period: int, links: list) -> None:
    """Read the state at the end of ``period`` into ``log``: root pose, sole frames, CoM,
    robot-obstacle distance; ``links`` every link index but the root's."""
    client, robot = world.client, world.robot
    base_xyz, base_quat = pybullet.getBasePositionAndOrientation(robot, physicsClientId=client)
    frames = pybullet.getLinkStates(robot, links, physicsClientId=client)
    coms = np.array([base_xyz, *map(_POSITION, frames)])
    log["base_xyz"][period], log["base_quat"][period] = base_xyz, base_quat
    log["sole_xyz"][period], log["sole_quat"][period] = sole_frames(
        world, [frames[s] for s in world.soles])
    log["com"][period] = world.masses @ coms / world.mass
    log["clearance"][period] = min(map(_DISTANCE, pybullet.getClosestPoints(
        robot, world.obstacle, CLEARANCE_CAP, physicsClientId=client)), default=CLEARANCE_CAP)


def _corrected(stabilizer: Stabilizer, state: dict, q: np.ndarray, ankles: np.ndarray,
               dt: float) -> list:
    """The posture ``q`` with the stabilizer's ankle corrections, integrated over ``dt``."""
    state["correction"] = np.clip(state["correction"] + dt * state["rate"], -stabilizer.limit,
                                  stabilizer.limit)
    target = q.copy()
    target[ankles] += state["correction"]
    return target.tolist()


def _recording(world: World, times: np.ndarray, stride: int, log: dict[str, np.ndarray],
               rows: np.ndarray, fell_at: float | None, snapshots: tuple) -> Recording:
    """The Recording of the run that ``simulate`` read into ``log`` and the contact ``rows``
    (``contact_rows``), its periods ending at ``times``."""
    periods, names = len(times), world.link_names
    period_of = rows[:, 0].astype(int) // stride
    on = {body: rows[:, 1] == body for body in (world.ground, world.obstacle, world.robot)}
    for body in (world.obstacle, world.robot):
        on[body] &= rows[:, 10] > 0.0
    wrench = contact_wrenches(rows[on[world.ground]], world.feet, periods * stride)
    joint = log["joints"][:periods * stride].reshape(periods, stride, -1, 3)
    obstacle_links = {names[int(link) + 1] for link in rows[on[world.obstacle], 2]}
    self_links = {" / ".join(sorted((names[int(a) + 1], names[int(b) + 1])))
                  for a, b in rows[on[world.robot]][:, [2, 3]]}
    return Recording(
        times=times, wrench=wrench.reshape(periods, stride, 3, 6).mean(axis=1),
        q=joint[:, -1, :, 0], qd=joint[:, :, :, 1].sum(axis=1) / stride,
        tau=joint[:, :, :, 2].sum(axis=1) / stride,
        **{key: log[key][:periods] for key in ("base_xyz", "base_quat", "sole_xyz", "sole_quat",
                                               "com", "clearance", "correction")},
        obstacle_contacts=np.bincount(period_of[on[world.obstacle]], minlength=periods),
        obstacle_links=tuple(sorted(obstacle_links)),
        self_contacts=np.bincount(period_of[on[world.robot]], minlength=periods),
        self_links=tuple(sorted(self_links)), fell_at=fell_at, snapshots=snapshots)


def _period_wrench(world: World, rows: np.ndarray, first: int, stride: int) -> np.ndarray:
    """The mean contact wrench (3, 6) over the ``stride`` steps from ``first`` on, from their
    ``contact_rows``."""
    ground = rows[rows[:, 1] == world.ground]
    ground[:, 0] -= first
    return contact_wrenches(ground, world.feet, stride).mean(axis=0)


def _stabilize(stabilizer: Stabilizer, state: dict, wrench: np.ndarray, sole_quat: np.ndarray,
               zmp_ref: np.ndarray, period: float) -> None:
    """Update the stabilizer's ``state`` (``alone``: time each foot has stood alone on the
    ground, s; ``rate`` of the corrections) from the mean contact ``wrench`` (3, 6) of the
    last ``period`` (s) and the sole orientations (2, 4) at its end."""
    in_contact = wrench[:2, 2] > CONTACT_FORCE_MIN
    state["alone"] = np.where(in_contact & (in_contact.sum() == 1), state["alone"] + period, 0.0)
    error = zmp_from_wrench(wrench.sum(axis=0)) - zmp_ref
    stance = state["alone"] >= STANCE_DELAY
    if not np.isfinite(error).all():
        error, stance = np.zeros(2), np.zeros(2, dtype=bool)
    yaw = np.array([pybullet.getEulerFromQuaternion(q)[2] for q in sole_quat])
    state["rate"] = stabilizer.rate(state["correction"], error, yaw, stance)
