"""The whole rover (derive/full.py): ``full_pose``, ``full_statics``, ``full_body`` and
``full_traction``."""

from __future__ import annotations

import functools

from derive import full as FULL
from derive import kinematics as K
from derive.functions.common import function

_FULL_H = (*FULL.H["L"], *FULL.H["R"])
_FULL_ALPHA = (*FULL.ALPHA["L"], *FULL.ALPHA["R"])
_FULL_THETA = (*FULL.THETA["L"], *FULL.THETA["R"])
#: the inputs of a settled whole-rover pose, first in the functions on one
_FULL_POSED = {
    "geom": K.GEOMETRY, "theta": _FULL_THETA, "h": _FULL_H, "alpha": _FULL_ALPHA,
    "y": FULL.Y, "cg": FULL.CG,
}  # fmt: skip


@functools.cache
def build_full_pose():
    theta, s_ratio, pts, pitch, roll, cg, com = FULL.full_pose()
    vec = lambda ps: [c for P in ps for c in P]  # noqa: E731
    return function(
        "full_pose",
        {
            "geom": K.GEOMETRY,
            "h": _FULL_H,
            "alpha": _FULL_ALPHA,
            "y": FULL.Y,
            "cg": FULL.CG,
            "masses": FULL.MASSES,
        },
        {
            "theta": [*theta["L"], *theta["R"]],
            "s": s_ratio,
            "pitch": [pitch],
            "roll": [roll],
            "centres": vec([*pts["L"][0], *pts["R"][0]]),
            "contacts": vec([*pts["L"][1], *pts["R"][1]]),
            "E": vec([pts["L"][2], pts["R"][2]]),
            "D": vec([pts["L"][3], pts["R"][3]]),
            "body_cg": list(cg),
            "centre_of_mass": list(com),
        },
        "The whole rover (derive/full.py): upper branches of each side's loop closure "
        "(Eqs. 4-7) for contact heights h and tangent angles alpha of (A_L, B_L, C_L, A_R, "
        "B_R, C_R); y = half tracks of A, B, C and the pivots D (m); cg the body's centre "
        "of mass in the body frame from the pivot midpoint (m); masses = (m_body, m_wheel) "
        "(kg, the body and each wheel-motor unit). theta = (theta1, theta4) left then right "
        "(rad); s = (s4, s5) left then right (|s| <= 1 reachable); pitch (nose up) and roll "
        "(left side up) of the body (rad); centres, contacts (6 x 3), E and D (2 x 3), "
        "body_cg (the body's centre of mass, carried by its pitch and roll) and "
        "centre_of_mass (the whole rover's, the wheel-motor units at their centres) in the "
        "rover frame (m).",
    )


@functools.cache
def build_full_statics():
    A, b = FULL.linear_system()
    return function(
        "full_statics",
        {
            **_FULL_POSED,
            "u": FULL.U,
            "e1": FULL.E1,
            "e2": FULL.E2,
            "loads": (FULL.W_b, FULL.W_w),
            "M_k": (FULL.M_k["L"], FULL.M_k["R"]),
        },  # fmt: skip
        {"A": [A[i, j] for j in range(7) for i in range(7)], "b": list(b)},
        "Equilibrium of the whole rover with contact forces parallel to gravity (unit "
        "vector u; e1, e2 unit vectors normal to it): A x = b, x = (Z_AL, Z_BL, Z_CL, "
        "Z_AR, Z_BR, Z_CR, tau) in N and N*m, A 7x7 column-major; rows: force along "
        "gravity, moment along e1 and e2, left bogie about E, left side about D, right "
        "bogie, right side. loads = (W_b body, W_w per wheel) N; cg (m) in the body frame "
        "from the pivot midpoint; M_k the two spring moments (N*m, Eq. 14).",
    )


@functools.cache
def build_full_body():
    theta = {s: FULL.THETA[s] for s in FULL.SIDES}
    x_cg, y_cg, PL, PR, tau = FULL.body_loads(theta)
    return function(
        "full_body",
        {
            **_FULL_POSED,
            "W_b": (FULL.W_b,),
            "rho": FULL.RHO,
        },  # fmt: skip
        {"cg_xy": [x_cg, y_cg], "P": [PL, PR], "tau": [tau]},
        "The loads the body puts on the two sides of the whole rover, gravity straight "
        "down (derive/full.py body_loads): cg_xy = (x, y) of the body's centre of mass in "
        "the rover frame (m); P = vertical pivot loads (P_L, P_R) (N) from the body's "
        "force and roll balance (no longitudinal force through the pivots), rho = each "
        "side's roll moment of its wheels' vertical forces about its pivot line (N*m); "
        "tau = the differential's torque on each rocker (N*m), W_b x_cg / 2.",
    )


@functools.cache
def build_full_traction():
    A, b = FULL.traction_system()
    return function(
        "full_traction",
        {
            **_FULL_POSED,
            "u": FULL.U,
            "loads": (FULL.W_b, FULL.W_w),
            "M_k": (FULL.M_k["L"], FULL.M_k["R"]),
        },  # fmt: skip
        {
            "A": [A[i, j] for j in range(19) for i in range(10)],
            "b": list(b),
            "normal": [c for a in _FULL_ALPHA for c in FULL.contact_frame(a)[0]],
            "tangent": [c for a in _FULL_ALPHA for c in FULL.contact_frame(a)[1]],
        },
        "Equilibrium of the whole rover with general contact forces (derive/full.py "
        "traction_equilibrium): A x = b, x = (N (6), T (6), L (6), tau) in N and N*m, "
        "wheels (A_L, B_L, C_L, A_R, B_R, C_R), N along the contact normal, T along the "
        "ground in the side's plane (forward), L lateral (+y); A 10x19 column-major; rows: "
        "force (x, y, z) and moment (x, y, z) of the whole rover, left bogie about E, left "
        "side about D, right bogie, right side; normal and tangent (6 x 3): each contact's "
        "unit normal and forward tangent in the rover frame. u = unit vector of gravity; "
        "loads, cg and M_k as `full_statics`.",
    )
