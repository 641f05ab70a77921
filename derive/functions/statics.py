"""The equilibria of one side (derive/statics.py, derive/spring.py): ``vertical``,
``pressed_<wheel>``, ``equilibrium``, ``spring_moment`` and the reactions row kernels
``reactions_rows_<line>``."""

from __future__ import annotations

import functools

import casadi as ca

from derive import kinematics as K
from derive import spring as SP
from derive import statics as S
from derive.functions.common import STATUS_BITS, function
from derive.functions.pose import build_pose, pose_status, rotation


def _static_groups(with_lam=True, with_T=False):
    g = {"geom": K.GEOMETRY, "theta": (S.theta1, S.theta4), "angles": S.ANGLES}
    if with_lam:
        g["lam"] = (S.lam,)
    g["loads"] = S.LOADS
    g["M_k"] = (S.M_k,)
    if with_T:
        g["T"] = S.TANGENTIALS
    return g


@functools.cache
def build_vertical():
    return function(
        "vertical",
        _static_groups(),
        {"Z": S.vertical_reactions()},
        "Vertical wheel reactions Z_A, Z_B, Z_C (N) for purely vertical wheel forces "
        "acting through centre - lam*r*n(angles); loads=(W_b, W_w, e) in N, N, m; "
        "M_k spring moment in N*m (Tables II-V, Fig. 10, Eq. 1).",
    )


@functools.cache
def build_pressed(wheel: int):
    letter = "ABC"[wheel]
    sol = [s.subs(S.lam, 1) for s in S.pressed(wheel)]
    return function(
        f"pressed_{letter}",
        _static_groups(with_lam=False, with_T=True),
        {"N": sol[:3], "T_pressed": [sol[3]]},
        f"Wheel {letter} pressed against a step face (angles[{wheel}] = its contact "
        "normal angle, -pi/2 for a vertical face), the other wheels driving with "
        "tangential forces T (N; the pressed wheel's entry unused). Forces at the "
        "contact points. Returns normals N_A, N_B, N_C (N) and the pressed wheel's "
        "tangential force (N) (Eqs. 10-13, 15-19, 21).",
    )


def build_equilibrium():
    M, b = S.linear_system()
    return function(
        "equilibrium",
        _static_groups(),
        {"M": [M[i, j] for j in range(6) for i in range(4)], "b": list(b)},
        "General equilibrium M x = b, x = (N_A, N_B, N_C, T_A, T_B, T_C) in N; M is "
        "4x6 stored column-major; rows: horizontal, vertical, bogie moment about E, "
        "rocker moment about E.",
    )


@functools.cache
def build_spring():
    return function(
        "spring_moment",
        {"spring": SP.SPRING, "dpsi": (SP.dpsi,)},
        {"M_k": [SP.M_k]},
        "Spring moment in hinge E, Eq. 14: M_k = M_k0 + k dpsi (N*m), dpsi = psi - psi0 "
        "(rad); spring = (M_k0 N*m, k N*m/rad, one_sided 0/1): clipped at 0 if one-sided.",
    )


def spring_moment(spring, dpsi) -> ca.SX:
    """Eq. 14 through the generated ``spring_moment`` (derive/spring.py)."""
    f, _ = build_spring()
    return f(spring, dpsi)


def build_reactions_rows(line: str):
    """``line`` "centre" (lam = 0) or "contact" (lam = 1), fixed so that the terms it
    removes are not evaluated."""
    pose, _ = build_pose()
    vertical, _ = build_vertical()
    geom, h, alpha = (ca.SX.sym(n, pose.size1_in(n)) for n in ("geom", "h", "alpha"))
    lam, loads = {"centre": 0.0, "contact": 1.0}[line], ca.SX.sym("loads", 3)
    spring = ca.SX.sym("spring", 3)  # (M_k0, k, one_sided)
    theta, psi, s, _pts, _lower = pose(geom, h, alpha)
    rot, ok_flat = rotation(geom, spring[1], psi)
    Mk = spring_moment(spring, rot)
    Z = vertical(geom, ca.vertcat(theta[0], theta[3]), alpha, lam, loads, Mk)
    b = STATUS_BITS
    status = pose_status(s, alpha) + sum(b[f"lift_{w}"] * (Z[i] < 0) for i, w in enumerate("ABC"))
    status = status + b["no_flat_pose"] * (1.0 - ok_flat)
    f = ca.Function(
        f"reactions_rows_{line}",
        [geom, h, alpha, loads, spring],
        [theta, psi, Mk, Z, status],
        ["geom", "h", "alpha", "loads", "spring"],
        ["theta", "psi", "M_k", "Z", "status"],
    )
    meta = {
        "doc": "One row of a reactions batch: `pose` then the spring moment "
        "(`spring_moment`, spring = (M_k0 N*m, k N*m/rad, one_sided 0/1), psi0 the flat "
        "pose's) then `vertical` with "
        f"angles = alpha and lam = {lam} (line {line!r}); status = sum of STATUS_BITS "
        "(lift-off: Z < 0).",
        "inputs": {"geom": [str(x) for x in K.GEOMETRY], "h": ["h1", "h2", "h3"],
                   "alpha": ["alpha1", "alpha2", "alpha3"],
                   "loads": ["W_b", "W_w", "e"], "spring": ["M_k0", "k", "one_sided"]},
        "outputs": {"theta": 4, "psi": 1, "M_k": 1, "Z": 3, "status": 1},
        "row_inputs": ["h", "alpha"],
    }  # fmt: skip
    return f, meta
