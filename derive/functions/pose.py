"""The loop closure (derive/kinematics.py): ``pose`` and its row kernel ``pose_rows``,
and the spring's rotation from the flat pose that the row kernels share."""

from __future__ import annotations

import functools
import math

import casadi as ca
import sympy as sp

from derive import kinematics as K
from derive.functions.common import STATUS_BITS, flag, function


@functools.cache
def build_pose():
    A, B, C, D, E = K.points(K.theta1_upper, K.theta4_upper)
    pts = [c for P in (A, B, C, D, E) for c in P]
    return function(
        "pose",
        {"geom": K.GEOMETRY, "h": K.HEIGHTS, "alpha": K.ALPHAS},
        {
            "theta": [K.theta1_upper, K.theta1_upper + K.gamma, K.theta3_upper, K.theta4_upper],
            "psi": [K.theta1_upper - K.theta4_upper],
            "s": [K.s4, K.s5],
            "points": pts,
            "theta_lower": [K.theta1_lower, K.theta4_lower],
        },
        "Loop closure, Eqs. 2-7, upper branch. theta=(theta1..theta4) rad; psi rad; "
        "s=(s4, s5) = -C/R of Eqs. 6 and 7 (|s|<=1 reachable); points = (x,z) of "
        "A,B,C,D,E in m with A's centre at x=0; theta_lower = (theta1, theta4) of the "
        "lower branches (theta4 with the upper theta1).",
    )


def rotation(geom, k, psi) -> tuple[ca.SX, ca.SX]:
    """``(psi - psi0, ok)``: the rotation from the flat pose that Eq. 14 multiplies by k,
    and 0 where k != 0 but the flat pose does not exist (its psi0 is NaN).  With k = 0
    the rotation is not needed and taken as 0 (a rover whose flat pose is unreachable
    can still stand on other ground)."""
    pose, _ = build_pose()
    psi0 = pose(geom, ca.DM.zeros(3), ca.DM.zeros(3))[1]
    rot = ca.if_else(k == 0, 0.0, psi - psi0)
    return rot, ca.if_else(k == 0, 1.0, ca.if_else(ca.fabs(psi0) < math.inf, 1.0, 0.0))


def pose_status(s, alpha) -> ca.SX:
    half_pi = float(sp.pi.evalf(20)) / 2
    ok_alpha = ca.logic_and(
        ca.logic_and(ca.fabs(alpha[0]) <= half_pi, ca.fabs(alpha[1]) <= half_pi),
        ca.fabs(alpha[2]) <= half_pi,
    )
    b = STATUS_BITS
    return (
        b["ab_unreachable"] * flag(ca.fabs(s[0]) <= 1.0)
        + b["c_unreachable"] * flag(ca.fabs(s[1]) <= 1.0)
        + b["alpha_range"] * flag(ok_alpha)
    )


def build_pose_rows():
    pose, _ = build_pose()
    geom, h, alpha = (ca.SX.sym(n, pose.size1_in(n)) for n in ("geom", "h", "alpha"))
    theta, psi, s, _pts, _lower = pose(geom, h, alpha)
    f = ca.Function(
        "pose_rows",
        [geom, h, alpha],
        [theta, psi, pose_status(s, alpha)],
        ["geom", "h", "alpha"],
        ["theta", "psi", "status"],
    )
    meta = {
        "doc": "One row of a pose batch: `pose` (theta, psi) and a status (sum of "
        "the STATUS_BITS ab_unreachable, c_unreachable, alpha_range; 0 = reachable, alpha "
        "in range; NaN or "
        "infinite input is flagged as unreachable).",
        "inputs": {"geom": [str(x) for x in K.GEOMETRY], "h": ["h1", "h2", "h3"],
                   "alpha": ["alpha1", "alpha2", "alpha3"]},
        "outputs": {"theta": 4, "psi": 1, "status": 1},
        "row_inputs": ["h", "alpha"],
    }  # fmt: skip
    return f, meta
