"""The robot layer: Pinocchio model, leg inverse kinematics, whole-body configurations."""

from .leg_ik import IKError, LegSolution, check_solution, solve_closed_form, solve_numerical
from .model import LegGeometry, Robot, load_robot
from .posture import root_rotation

__all__ = ["IKError", "LegGeometry", "LegSolution", "Robot", "check_solution", "load_robot",
           "root_rotation", "solve_closed_form", "solve_numerical", "solve_leg"]


def solve_leg(robot: Robot, side: str, q, root_rot, sole_xyz, sole_rot,
              previous: LegSolution | None = None) -> LegSolution:
    """Leg IK for ``side``: closed form where the model allows it (``LegGeometry.closed_form``),
    the numerical solver otherwise.

    ``q`` (N, nq) gives the root pose (and the initial guess for the numerical solver),
    ``root_rot`` (N, 3, 3) its root rotations, ``root_rotation(q)`` (a caller moving only the
    root's position between calls converts the quaternions once). ``previous``, a solution
    of the same N samples, lends the numerical solver its last evaluations (used where a
    sample starts at exactly its angles: the same motion, fewer Pinocchio calls).
    """
    leg = robot.legs[side]
    if leg.closed_form:
        return solve_closed_form(leg, q[:, :3], root_rot, sole_xyz, sole_rot)
    return solve_numerical(robot, leg, q, sole_xyz, sole_rot,
                           None if previous is None else previous.evaluations)
