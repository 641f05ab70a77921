"""``make derive``: turn the SymPy derivations into serialized CasADi functions.

Writes ``generated/<name>.casadi`` (``casadi.Function.save``) for every function in
``BUILDERS``, ``generated/kernels.c`` (CasADi C code of the same functions, reloaded from
the saved files, plus chunked ``Function.map`` versions of the row kernels for batch
evaluation), ``generated/manifest.json`` (SHA-256 of the derivation sources, of each
artifact, and the library versions) and ``generated/README.md``.  When a C compiler is
present it also compiles ``kernels.c`` into the runtime's cache
(``rbtools.kernels.runtime.compile_c``), so the first use does not have to.  Run as
``python -m derive.export [--out DIR] [--no-compile]``.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import itertools
import json
import math
import platform
import sys
from pathlib import Path

import casadi as ca
import sympy as sp

from derive import full as FULL
from derive import kinematics as K
from derive import spring as SP
from derive import statics as S
from derive import step as ST
from derive.simd import soa_source
from derive.sympy_to_casadi import cse_to_casadi, to_casadi
from rbtools.kernels.freshness import artifact_file, tables_hash

ROOT = Path(__file__).resolve().parent.parent
DERIVE_DIR = ROOT / "derive"
DEFAULT_OUT = ROOT / "generated"


def source_hash(derive_dir: Path = DERIVE_DIR) -> tuple[str, dict[str, str]]:
    """SHA-256 over the derivation sources (``derive/*.py``, sorted by name)."""
    files = {}
    total = hashlib.sha256()
    for p in sorted(derive_dir.glob("*.py")):
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        files[p.name] = digest
        total.update(p.name.encode() + b"\0" + digest.encode() + b"\n")
    return total.hexdigest(), files


def _sx_inputs(groups: dict[str, tuple]):
    """One SX vector per named input group, and the SymPy->SX symbol map."""
    mapping, args = {}, []
    for name, syms in groups.items():
        v = ca.SX.sym(name, len(syms))
        args.append(v)
        for i, s in enumerate(syms):
            mapping[s] = v[i]
    return args, mapping


def _function(name, groups, outputs: dict[str, list], doc: str) -> tuple[ca.Function, dict]:
    args, mapping = _sx_inputs(groups)
    flat = [e for exprs in outputs.values() for e in exprs]
    sx = cse_to_casadi(flat, mapping)
    outs, i = [], 0
    for exprs in outputs.values():
        outs.append(ca.vertcat(*sx[i : i + len(exprs)]))
        i += len(exprs)
    f = ca.Function(name, args, outs, list(groups), list(outputs))
    meta = {
        "doc": doc,
        "inputs": {k: [str(s) for s in v] for k, v in groups.items()},
        "outputs": {k: len(v) for k, v in outputs.items()},
    }
    return f, meta


@functools.cache
def build_pose():
    A, B, C, D, E = K.points(K.theta1_upper, K.theta4_upper)
    pts = [c for P in (A, B, C, D, E) for c in P]
    return _function(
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
    return _function(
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
    return _function(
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
    return _function(
        "equilibrium",
        _static_groups(),
        {"M": [M[i, j] for j in range(6) for i in range(4)], "b": list(b)},
        "General equilibrium M x = b, x = (N_A, N_B, N_C, T_A, T_B, T_C) in N; M is "
        "4x6 stored column-major; rows: horizontal, vertical, bogie moment about E, "
        "rocker moment about E.",
    )


@functools.cache
def build_h_max():
    return _function(
        "h_max",
        {"geom": K.GEOMETRY},
        {"h_max": [ST.h_max()]},
        "Geometric limit of the step height (m), Eq. 20: sqrt(p^2 - r^2), p the bogie "
        "span (NaN where r >= p).",
    )


@functools.cache
def build_spring():
    return _function(
        "spring_moment",
        {"spring": SP.SPRING, "dpsi": (SP.dpsi,)},
        {"M_k": [SP.M_k]},
        "Spring moment in hinge E, Eq. 14: M_k = M_k0 + k dpsi (N*m), dpsi = psi - psi0 "
        "(rad); spring = (M_k0 N*m, k N*m/rad, one_sided 0/1): clipped at 0 if one-sided.",
    )


# -- the whole rover (derive/full.py) --------------------------------------------------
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
    theta, s_ratio, pts, pitch, roll = FULL.full_pose()
    vec = lambda ps: [c for P in ps for c in P]  # noqa: E731
    return _function(
        "full_pose",
        {"geom": K.GEOMETRY, "h": _FULL_H, "alpha": _FULL_ALPHA, "y": FULL.Y},
        {
            "theta": [*theta["L"], *theta["R"]],
            "s": s_ratio,
            "pitch": [pitch],
            "roll": [roll],
            "centres": vec([*pts["L"][0], *pts["R"][0]]),
            "contacts": vec([*pts["L"][1], *pts["R"][1]]),
            "E": vec([pts["L"][2], pts["R"][2]]),
            "D": vec([pts["L"][3], pts["R"][3]]),
        },
        "The whole rover (derive/full.py): upper branches of each side's loop closure "
        "(Eqs. 4-7) for contact heights h and tangent angles alpha of (A_L, B_L, C_L, A_R, "
        "B_R, C_R); y = half tracks of A, B, C and the pivots D (m). theta = (theta1, "
        "theta4) left then right (rad); s = (s4, s5) left then right (|s| <= 1 "
        "reachable); pitch (nose up) and roll (left side up) of the body (rad); centres, "
        "contacts (6 x 3), E and D (2 x 3) in the rover frame (m).",
    )


@functools.cache
def build_full_statics():
    A, b = FULL.linear_system()
    return _function(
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
    return _function(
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
    return _function(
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


# -- row kernels: compositions of the functions above, for batch evaluation -------------
#: status bits of a row (a float holding a sum of these; 0 = valid), by name
STATUS_BITS = {
    "ab_unreachable": 1,  # A-B unreachable (|s4| > 1, Eq. 6)
    "c_unreachable": 2,  # C unreachable (|s5| > 1, Eq. 7)
    "alpha_range": 4,  # alpha out of [-pi/2, pi/2]
    "lift_A": 8,  # A lifts off (Z_A < 0)
    "lift_B": 16,  # B lifts off (Z_B < 0)
    "lift_C": 32,  # C lifts off (Z_C < 0)
    "not_on_top": 64,  # a wheel said to be on top is not past the edge (Eq. 20)
    "singular": 128,  # the pressed-wheel equilibrium has no unique solution
    "no_flat_pose": 256,  # k != 0 but the flat pose (the spring's reference psi0) fails
}


def _flag(cond_ok) -> ca.SX:
    """1 where ``cond_ok`` is false (NaN compares false, so NaN is flagged), else 0."""
    return ca.if_else(cond_ok, 0.0, 1.0)


def _spring_moment(spring, dpsi) -> ca.SX:
    """Eq. 14 through the generated ``spring_moment`` (derive/spring.py)."""
    f, _ = build_spring()
    return f(spring, dpsi)


def _rotation(geom, k, psi) -> tuple[ca.SX, ca.SX]:
    """``(psi - psi0, ok)``: the rotation from the flat pose that Eq. 14 multiplies by k,
    and 0 where k != 0 but the flat pose does not exist (its psi0 is NaN).  With k = 0
    the rotation is not needed and taken as 0 (a rover whose flat pose is unreachable
    can still stand on other ground)."""
    pose, _ = build_pose()
    psi0 = pose(geom, ca.DM.zeros(3), ca.DM.zeros(3))[1]
    rot = ca.if_else(k == 0, 0.0, psi - psi0)
    return rot, ca.if_else(k == 0, 1.0, ca.if_else(ca.fabs(psi0) < math.inf, 1.0, 0.0))


def _pose_status(s, alpha) -> ca.SX:
    half_pi = float(sp.pi.evalf(20)) / 2
    ok_alpha = ca.logic_and(
        ca.logic_and(ca.fabs(alpha[0]) <= half_pi, ca.fabs(alpha[1]) <= half_pi),
        ca.fabs(alpha[2]) <= half_pi,
    )
    b = STATUS_BITS
    return (
        b["ab_unreachable"] * _flag(ca.fabs(s[0]) <= 1.0)
        + b["c_unreachable"] * _flag(ca.fabs(s[1]) <= 1.0)
        + b["alpha_range"] * _flag(ok_alpha)
    )


def build_pose_rows():
    pose, _ = build_pose()
    geom, h, alpha = (ca.SX.sym(n, pose.size1_in(n)) for n in ("geom", "h", "alpha"))
    theta, psi, s, _pts, _lower = pose(geom, h, alpha)
    f = ca.Function(
        "pose_rows",
        [geom, h, alpha],
        [theta, psi, _pose_status(s, alpha)],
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


def build_reactions_rows(line: str):
    """``line`` "centre" (lam = 0) or "contact" (lam = 1), fixed so that the terms it
    removes are not evaluated."""
    pose, _ = build_pose()
    vertical, _ = build_vertical()
    geom, h, alpha = (ca.SX.sym(n, pose.size1_in(n)) for n in ("geom", "h", "alpha"))
    lam, loads = {"centre": 0.0, "contact": 1.0}[line], ca.SX.sym("loads", 3)
    spring = ca.SX.sym("spring", 3)  # (M_k0, k, one_sided)
    theta, psi, s, _pts, _lower = pose(geom, h, alpha)
    rot, ok_flat = _rotation(geom, spring[1], psi)
    Mk = _spring_moment(spring, rot)
    Z = vertical(geom, ca.vertcat(theta[0], theta[3]), alpha, lam, loads, Mk)
    b = STATUS_BITS
    status = _pose_status(s, alpha) + sum(b[f"lift_{w}"] * (Z[i] < 0) for i, w in enumerate("ABC"))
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


def _finite(x) -> ca.SX:
    """1 where every entry of ``x`` is finite (NaN compares false), else 0."""
    ok = ca.SX(1.0)
    for i in range(x.numel()):
        ok = ok * ca.if_else(ca.fabs(x[i]) < math.inf, 1.0, 0.0)
    return ok


#: the cosine and sine of the pressed wheel's contact angle in :func:`_pressed_on_flat`
COS_FACE, SIN_FACE = sp.symbols("cos_face sin_face")


@functools.cache
def _pressed_on_flat(j: int) -> tuple[list, sp.Expr]:
    """``pressed_<wheel>``'s solution (derive/statics.py, Cramer's rule, contact line)
    as its numerators and their common determinant, with the other wheels on flat
    contacts (angle 0: cosine 1, sine 0, exactly) and the pressed wheel's cosine and
    sine as :data:`COS_FACE`, :data:`SIN_FACE`: the step phase then needs no
    trigonometry of the face angle (derive/step.py ``face_cos_sin``), and one division
    per force."""
    subs = {S.lam: 1}
    for i, a in enumerate(S.ANGLES):
        subs[sp.cos(a)] = COS_FACE if i == j else 1
        subs[sp.sin(a)] = SIN_FACE if i == j else 0
    nums, dets = [], set()
    for e in S.pressed(j):  # each sol_i * det**-1
        inv = [a for a in e.args if a.is_Pow and a.exp == -1]
        assert e.is_Mul and len(inv) == 1, "pressed(): expected numerator / determinant"
        dets.add(inv[0].base)
        nums.append(sp.Mul(*(a for a in e.args if a is not inv[0])).subs(subs))
    assert len(dets) == 1, "pressed(): the forces do not share one determinant"
    det = dets.pop().subs(subs)
    assert not set().union(det.free_symbols, *(e.free_symbols for e in nums)) & set(S.ANGLES)
    return nums, det


def build_step_phase(wheel: str, direction: str):
    ins, outs, _ = _step_phase_sx(wheel, direction)
    name = f"step_phase_{wheel}_{direction}"
    names_in = ["geom", "loads", "spring", "H", "M_k0"]
    f = ca.Function(name, ins, list(outs.values()), names_in, list(outs))
    meta = {
        "doc": f"Wheel {wheel} pressed against a step of height H (m), {direction}: "
        "q = q0 + J z with q = (N_A, N_B, N_C, t) in N and z = (M_k N*m, F_A, F_B, F_C N, "
        "travel frame); q0 = c and J (4x4) stored column-major; M_k the spring moment "
        "(`spring_moment`, spring = (k N*m/rad, one_sided 0/1), preload M_k0 N*m) in this "
        "pose; face_angle (rad); theta, psi, points, theta_lower as `pose`; M_eq (4x6, "
        "column-major) and b_eq: the general equilibrium M x = b in this pose with "
        "tangential forces in the travel frame; s = (s4, s5) of `pose` (|s| <= 1 "
        "reachable); edge_gap (m, >= 0 where it holds): how far each wheel on top (in the "
        "order of the step's on_top, padded with 1 m) stands past the edge "
        "(derive/step.py past_edge); status = sum of STATUS_BITS.",
        "inputs": {n: int(f.nnz_in(i)) for i, n in enumerate(names_in)},
        "outputs": {n: int(f.nnz_out(i)) for i, n in enumerate(outs)},
        "row_inputs": ["H", "M_k0"],
        "status_bits": {k: v for k, v in STATUS_BITS.items()
                        if k in ("ab_unreachable", "c_unreachable", "not_on_top", "singular",
                                 "no_flat_pose")},
    }  # fmt: skip
    return f, meta


def _step_phase_sx(wheel: str, direction: str) -> tuple[list, dict, dict]:
    """One row of a step phase: ``wheel`` pressed against a step of height ``H``,
    travelling ``direction`` (derive/step.py), as an exact affine map.

    The pose has the wheels ahead on top (contact heights H) and the others on the lower
    level, all on flat contacts; the pressed wheel touches the face at ``face_angle``.
    With ``z = (M_k, F_A, F_B, F_C)`` (spring moment N*m, drives N in the travel frame,
    positive propelling toward the step) the generated ``pressed_<wheel>`` solution
    ``q = (N_A, N_B, N_C, t)`` (normal forces, the pressed wheel's entry the face push;
    t the friction the face gives the pressed wheel, positive lifting it) is
    ``q = q0 + J z`` exactly: the equilibrium is linear in z and J is its symbolic
    Jacobian (both over the solution's one determinant).  The pressed wheel's drive
    column of J is zero.  Returns the inputs, the outputs and the parts
    ``q0_num, J_num, det`` (``q0 = q0_num / det``, ``J = J_num / det``) and the face's
    ``cos_face, sin_face``."""
    j = "ABC".index(wheel)
    sgn = ST.DIRECTIONS[direction]
    top = ST.ON_TOP[direction][wheel]
    pose, _ = build_pose()
    equilibrium, _ = build_equilibrium()
    geom, loads = ca.SX.sym("geom", 7), ca.SX.sym("loads", 3)
    spring = ca.SX.sym("spring", 2)  # (k, one_sided)
    H, M_k0 = ca.SX.sym("H"), ca.SX.sym("M_k0")
    h = ca.vertcat(*(H if w in top else 0.0 for w in "ABC"))
    theta, psi, s, pts, lower = pose(geom, h, ca.DM.zeros(3))
    rot, ok_flat = _rotation(geom, spring[0], psi)
    Mk = _spring_moment(ca.vertcat(M_k0, spring), rot)
    syms = {K.r: geom[4], ST.H: H, ST.sign: ca.SX(float(sgn))}
    a_face = to_casadi(ST.face_angle(ST.H, ST.sign), syms)
    c_face, s_face = (to_casadi(e, syms) for e in ST.face_cos_sin(ST.H, ST.sign))
    angles = ca.vertcat(*(a_face if i == j else 0.0 for i in range(3)))
    theta14 = ca.vertcat(theta[0], theta[3])
    z = ca.SX.sym("z", 4)
    T = ca.vertcat(*(sgn * z[1 + i] if i != j else 0.0 for i in range(3)))
    mapping = {**dict(zip(K.GEOMETRY, ca.vertsplit(geom))), S.theta1: theta[0],
               S.theta4: theta[3], **dict(zip(S.LOADS, ca.vertsplit(loads))), S.M_k: z[0],
               **dict(zip(S.TANGENTIALS, ca.vertsplit(T))), COS_FACE: c_face,
               SIN_FACE: s_face}  # fmt: skip
    nums, det = _pressed_on_flat(j)
    *qn, d = cse_to_casadi([*nums, det], mapping)
    qn = ca.vertcat(*qn[:3], sgn * qn[3])  # numerators of q; q = qn / d
    zero = ca.DM.zeros(4)
    cn = ca.substitute(qn, z, zero)
    Jn = ca.substitute(ca.jacobian(qn, z), z, zero)
    c, J = cn / d, Jn / d
    # the general equilibrium in this pose (contact line), tangential forces in the
    # travel frame: M x = b, x = (N_A, N_B, N_C, T_A, T_B, T_C)
    Mv, bv = equilibrium(geom, theta14, angles, 1.0, loads, Mk)
    Mm = ca.reshape(Mv, 4, 6)
    Mm = ca.horzcat(Mm[:, :3], sgn * Mm[:, 3:])
    ok_top = ca.SX(1.0)
    gaps = []
    for w in top:
        i = "ABC".index(w)
        gap = ST.past_edge(sp.Symbol("xp"), sp.Symbol("xt"), sp.Symbol("a"), ST.sign)
        gap = gap.subs(sp.sin(sp.Symbol("a")), SIN_FACE)
        g = to_casadi(gap, {**syms, sp.Symbol("xp"): pts[2 * j], sp.Symbol("xt"): pts[2 * i],
                            SIN_FACE: s_face})  # fmt: skip
        gaps.append(g)
        ok_top = ok_top * ca.if_else(g >= 0, 1.0, 0.0)
    gaps += [ca.SX(1.0)] * (2 - len(gaps))  # no wheel on top: a gap of 1 m, never binding
    bits = STATUS_BITS
    status = (
        bits["ab_unreachable"] * _flag(ca.fabs(s[0]) <= 1.0)
        + bits["c_unreachable"] * _flag(ca.fabs(s[1]) <= 1.0)
        + bits["not_on_top"] * (1.0 - ok_top)
        # singular: the determinant is 0 (or not finite), or a numerator is not finite
        + bits["singular"]
        * (1.0 - _finite(ca.vertcat(cn, ca.vec(Jn), d)) * ca.if_else(d != 0, 1.0, 0.0))
        + bits["no_flat_pose"] * (1.0 - ok_flat)
    )
    outs = {
        "q0": c, "J": ca.vec(J), "M_k": Mk, "face_angle": a_face, "theta": theta, "psi": psi,
        "points": pts, "theta_lower": lower, "M_eq": ca.vec(Mm), "b_eq": bv, "s": s,
        "edge_gap": ca.vertcat(*gaps), "status": status,
    }  # fmt: skip
    outs = {k: ca.densify(v) for k, v in outs.items()}  # structural zeros kept as entries
    parts = {"q0_num": cn, "J_num": Jn, "det": d, "cos_face": c_face, "sin_face": s_face}
    return [geom, loads, spring, H, M_k0], outs, parts


def build_face_force():
    """The face's forces on the pressed wheel (derive/step.py ``face_force``), one row per
    contact: every input a row input."""
    n_, t_ = sp.symbols("n t")
    n, t, c, sn, sgn = (ca.SX.sym(k) for k in ("n", "t", "cos_face", "sin_face", "sign"))
    syms = {n_: n, t_: t, COS_FACE: c, SIN_FACE: sn, ST.sign: sgn}
    push, fz = (to_casadi(e, syms) for e in ST.face_force(n_, t_, COS_FACE, SIN_FACE, ST.sign))
    names_in = ["n", "t", "cos_face", "sin_face", "sign"]
    fn = ca.Function("face_force", [n, t, c, sn, sgn], [push, fz], names_in, ["push", "fz"])
    meta = {
        "doc": "The face's forces on the pressed wheel (derive/step.py): n its normal force, "
        "t its tangential force (travel frame, N), cos_face and sin_face of its contact "
        "angle, sign +1 bogie forward, -1 rocker forward; push (N, horizontal, travel "
        "frame, >= 0 when pressed) and fz (N, vertical).",
        "inputs": {k: 1 for k in names_in},
        "outputs": {"push": 1, "fz": 1},
        "row_inputs": names_in,
    }
    return fn, meta


GRIP_SYMBOLS = (
    sp.symbols("N_A N_B N_C"), sp.symbols("T_A T_B T_C"), sp.Symbol("f"), sp.Symbol("f_face"),
    sp.Symbol("cA"),
)  # fmt: skip


@functools.cache
def build_grip(wheel: str):
    """The grip conditions with ``wheel`` pressed against the face (derive/step.py
    ``grip_rows``, ``grip_limits``, ``grip_margins``), one row per set of forces: every
    input a row input, so that an affine form is evaluated column by column (the
    conditions are linear in the forces and the cohesion)."""
    j = "ABC".index(wheel)
    N, T = ca.SX.sym("N", 3), ca.SX.sym("T", 3)
    f, ff, cA = ca.SX.sym("friction"), ca.SX.sym("face_friction"), ca.SX.sym("cohesion")
    sN, sT, sf, sff, scA = GRIP_SYMBOLS
    syms = {**dict(zip(sN, ca.vertsplit(N))), **dict(zip(sT, ca.vertsplit(T))),
            sf: f, sff: ff, scA: cA}  # fmt: skip
    outs = {
        "rows": ST.grip_rows(sN, sT, j, sf, sff, scA),
        "limits": ST.grip_limits(sN, j, sf, sff, scA),
        "margins": ST.grip_margins(sN, sT, j, sf, sff, scA),
    }
    outs = {k: ca.vertcat(*(to_casadi(e, syms) for e in v)) for k, v in outs.items()}
    names_in = ["N", "T", "friction", "face_friction", "cohesion"]
    fn = ca.Function(f"grip_{wheel}", [N, T, f, ff, cA], list(outs.values()), names_in, list(outs))
    meta = {
        "doc": f"The grip conditions with wheel {wheel} pressed against the face "
        "(derive/step.py): N, T (N) the normal and tangential (travel frame) forces of A, "
        "B, C, friction and face_friction (-), cohesion = c A (N, on the ground); rows "
        "(9, >= 0 where they hold, linear in N, T and cohesion): for each wheel limit - T, "
        "limit + T, N; limits (3): cohesion + friction N on the ground (0 when N <= 0), "
        "face_friction N on the face; margins (6): limit - |T| and N of each wheel.",
        "inputs": {n: int(fn.nnz_in(i)) for i, n in enumerate(names_in)},
        "outputs": {n: int(fn.nnz_out(i)) for i, n in enumerate(outs)},
        "row_inputs": names_in,
    }
    return fn, meta


def build_step_contact(wheel: str, direction: str):
    """One row of :func:`rbtools.against_step_batch`: the step phase ``step_phase_<wheel>_
    <direction>`` (its affine map ``q = q0 + J z`` at ``z = (M_k, drive)``, its spring
    moment ``M_k`` and status; drives in the travel frame, the pressed wheel's entry
    unused), the face's forces
    (derive/step.py ``face_force``) and the grip margins (``grip_<wheel>``, face friction
    = ground friction), whose ``loaded`` entries are the normal forces.  Forces and
    margins are NaN where the status is not 0."""
    j = "ABC".index(wheel)
    sgn = float(ST.DIRECTIONS[direction])
    (geom, loads, spring, H, M_k0), ph, parts = _step_phase_sx(wheel, direction)
    grip, _ = build_grip(wheel)
    cA, F, f = ca.SX.sym("cohesion"), ca.SX.sym("drive", 3), ca.SX.sym("friction")
    status, Mk = ph["status"], ph["M_k"]
    c_face, s_face = parts["cos_face"], parts["sin_face"]
    z = ca.vertcat(Mk, *(F[i] if i != j else 0.0 for i in range(3)))
    q = (parts["q0_num"] + ca.mtimes(parts["J_num"], z)) / parts["det"]  # q0 + J z
    nan = ca.if_else(status == 0, 0.0, math.nan)  # NaN forces where there is no phase
    N = q[:3] + nan
    T = ca.vertcat(*(q[3] if i == j else F[i] for i in range(3))) + nan
    n_, t_ = sp.symbols("n t")
    syms = {n_: N[j], t_: T[j], COS_FACE: c_face, SIN_FACE: s_face, ST.sign: ca.SX(sgn)}
    push, fz = (to_casadi(e, syms) for e in ST.face_force(n_, t_, COS_FACE, SIN_FACE, ST.sign))
    vertical = ca.vertcat(*(fz if i == j else N[i] for i in range(3)))
    margins = grip(N=N, T=T, friction=f, face_friction=f, cohesion=cA)["margins"]
    low = margins[0]
    for k in range(1, 6):
        low = ca.fmin(low, margins[k])
    outs = {
        "tangential": T, "vertical": vertical, "push": push, "M_k": Mk,
        "margins": margins, "min_margin": low + nan, "status": status,
    }  # fmt: skip
    outs = {k: ca.densify(v) for k, v in outs.items()}
    names_in = ["geom", "loads", "spring", "cohesion", "H", "M_k0", "drive", "friction"]
    fn = ca.Function(
        f"step_contact_{wheel}_{direction}", [geom, loads, spring, cA, H, M_k0, F, f],
        list(outs.values()), names_in, list(outs),
    )  # fmt: skip
    meta = {
        "doc": f"Wheel {wheel} pressed against a step of height H (m), {direction}, at the "
        "drives drive = (F_A, F_B, F_C) N (travel frame, the pressed wheel's entry unused): "
        f"`step_phase_{wheel}_{direction}` (spring = (k N*m/rad, one_sided 0/1), preload "
        "M_k0 N*m) with q = q0 + J z at z = (M_k, drives); tangential (the pressed "
        "wheel's the face's friction) and vertical (the pressed wheel's the face's vertical "
        "force) forces (N, columns A, B, C), push (N, the face's horizontal reaction), M_k "
        f"(N*m), margins (6, `grip_{wheel}` with face friction = friction, cohesion = c A "
        "N; its `<W> loaded` entries are the normal forces), min_margin; forces and "
        "margins NaN where status (the phase's) is not 0.",
        "inputs": {n: int(fn.nnz_in(i)) for i, n in enumerate(names_in)},
        "outputs": {n: int(fn.nnz_out(i)) for i, n in enumerate(outs)},
        "row_inputs": ["H", "M_k0", "drive", "friction"],
    }
    return fn, meta


#: drive rules with a generated kernel (``"best"``, a linear programme, is numpy)
PRELOAD_RULES = ("grip_limit", "static_limit", "equal", "rear_only", "middle_only")
#: error codes of a :func:`build_min_preload` row, in the order its checks run
#: (rbtools/step/preload.py uses the same numbers); -1: the phase itself is not valid
PRELOAD_CODES = ("ok", "slope", "no_eq", "lift", "neg_drive", "unloads", "slips",
                 "not_pressed", "pulls", "no_lp")  # fmt: skip
_PRELOAD_TOL = 1e-9  # N: the sign checks on forces of order 1 N
_CODE = {n: float(k) for k, n in enumerate(PRELOAD_CODES)}


def _affine(e, x) -> ca.SX:
    """``e``, affine in the SX vector ``x``, as the row ``(constant, coefficients)``."""
    zero = ca.DM.zeros(x.numel())
    return ca.horzcat(ca.substitute(e, x, zero), ca.substitute(ca.jacobian(e, x), x, zero))


@functools.cache
def _preload_rows(wheel: str, direction: str) -> dict:
    """The first phase of :func:`build_min_preload` as affine forms in ``x = (M_k0, F_1,
    F_2)`` (the two drivers in wheel order; ``M_k = M_k0``: every wheel on the lower
    level): the step phase's ``q = q0 + J z`` at ``z = (M_k0, drives)``, and the grip
    rows of ``grip_<wheel>`` (derive/step.py) in the pressed pose and with the
    flat-ground loads ``fc + fs M_k0`` (``flat = (fc, fs)``), each a row ``(r0, r_M,
    r_F1, r_F2)`` of ``r0 + r . x >= 0``."""
    j = "ABC".index(wheel)
    i1, i2 = (i for i in range(3) if i != j)
    (geom, loads, spring, H, _M_k0), ph, _parts = _step_phase_sx(wheel, direction)
    grip, _ = build_grip(wheel)
    cA, flat = ca.SX.sym("cohesion"), ca.SX.sym("flat", 6)
    fg, ff = ca.SX.sym("friction"), ca.SX.sym("face_friction")
    fc, fs = flat[:3], flat[3:]
    x = ca.SX.sym("x", 3)
    G = ca.reshape(ph["J"], 4, 4)
    q = ph["q0"] + ca.mtimes(ca.horzcat(G[:, 0], G[:, 1 + i1], G[:, 1 + i2]), x)
    drives = {i1: x[1], i2: x[2]}
    T = ca.vertcat(*(q[3] if i == j else drives[i] for i in range(3)))
    args = {"friction": fg, "face_friction": ff, "cohesion": cA}
    pressed = grip(N=q[:3], T=T, **args)["rows"]
    flat_rows = grip(N=fc + fs * x[0], T=T, **args)["rows"]
    return {
        "j": j, "drivers": (i1, i2), "x": x, "q": q, "status": ph["status"],
        "inputs": {"geom": geom, "loads": loads, "spring": spring, "cohesion": cA,
                   "flat": flat, "H": H, "friction": fg, "face_friction": ff},
        "face": _affine(pressed[3 * j], x),
        "limit": {i: _affine(pressed[3 * i], x) for i in (i1, i2)},
        "static_limit": {i: _affine(flat_rows[3 * i], x) for i in (i1, i2)},
        "loaded": {i: _affine(pressed[3 * i + 2], x) for i in range(3)},
        "drive": [_affine(x[1], x), _affine(x[2], x)],
    }  # fmt: skip


def _preload_checks(P: dict, xs, code) -> tuple[ca.SX, ca.SX, ca.SX]:
    """``(q, flat loads, code)`` at the solution ``xs`` with ``code`` 0 (ok): the checks
    of :func:`rbtools.step.preload._validate` in its order, the first failure's code."""
    tol = _PRELOAD_TOL
    (i1, i2), j = P["drivers"], P["j"]
    fc, fs = P["inputs"]["flat"][:3], P["inputs"]["flat"][3:]
    cA, fg = P["inputs"]["cohesion"], P["inputs"]["friction"]
    qs = ca.substitute(P["q"], P["x"], xs)
    fl = fc + fs * xs[0]
    F1, F2, q1, q2 = xs[1], xs[2], qs[i1], qs[i2]
    checks = [  # (holds, error code), in order
        (ca.logic_and(ca.logic_and(fl[0] > 0, fl[1] > 0), fl[2] > 0), "lift"),
        (F1 >= -tol, "neg_drive"), (q1 >= -tol, "unloads"), (F1 <= cA + fg * q1 + tol, "slips"),
        (F2 >= -tol, "neg_drive"), (q2 >= -tol, "unloads"), (F2 <= cA + fg * q2 + tol, "slips"),
        (qs[j] > 0, "not_pressed"), (qs[3] >= -tol, "pulls"),
    ]  # fmt: skip
    first = ca.SX(0.0)
    for holds, name in reversed(checks):
        first = ca.if_else(holds, first, _CODE[name])
    return qs, fl, ca.if_else(code == 0, first, code)


def _preload_function(name: str, P: dict, extra: dict, outs: dict, doc: str):
    """The :func:`build_min_preload` kernels' function and manifest entry: the shared
    inputs (geometry, loads, spring, cohesion, flat, then ``extra``) and the row inputs
    H, friction, face_friction."""
    ins = dict(P["inputs"])
    rows = {k: ins.pop(k) for k in ("H", "friction", "face_friction")}
    ins = {**ins, **extra, **rows}
    outs = {k: ca.densify(v) for k, v in outs.items()}
    fn = ca.Function(name, list(ins.values()), list(outs.values()), list(ins), list(outs))
    meta = {
        "doc": doc,
        "inputs": {n: int(fn.nnz_in(i)) for i, n in enumerate(ins)},
        "outputs": {n: int(fn.nnz_out(i)) for i, n in enumerate(outs)},
        "row_inputs": list(rows),
        "codes": list(PRELOAD_CODES),
    }
    return fn, meta


def build_min_preload(wheel: str, direction: str, rule: str):
    """One row of :func:`rbtools.step.preload.min_preload_batch` for a drive rule other than
    "best" (:func:`_preload_rows`: the step phase and the grip rows as affine forms in
    ``x = (M_k0, F_1, F_2)``): the rule's two drive equations solved by Cramer's rule as
    ``F(M) = F0 + dF M`` (each candidate in turn: "equal" has two), Eq. 10's margin
    ``m0 + slope M`` and its root ``M* = -m0 / slope`` (``slope > 0`` needed), the
    zero-preload case (unless ``signed``: the rule's drives at ``M = 0`` suffice), and
    the checks of the solution (:func:`_preload_checks`), as an error code
    (:data:`PRELOAD_CODES`), the same as ``rbtools.step.preload._solve_rule``."""
    P = _preload_rows(wheel, direction)
    i1, i2 = P["drivers"]
    signed = ca.SX.sym("signed")
    face, limit, drive = P["face"], P["limit"], P["drive"]
    if rule == "grip_limit":
        cands = [(limit[i1], limit[i2], None)]
    elif rule == "static_limit":
        cands = [(P["static_limit"][i1], P["static_limit"][i2], None)]
    elif rule == "equal":
        eq = drive[0] - drive[1]
        cands = [(eq, limit[i1], limit[i2]), (eq, limit[i2], limit[i1])]
    else:
        rear, middle = (i1, i2) if direction == "rocker_forward" else (i2, i1)
        drv = rear if rule == "rear_only" else middle
        cands = [(limit[drv], drive[1 if drv == i1 else 0], None)]
    tol = _PRELOAD_TOL
    xs = ca.vertcat(0.0, 0.0, 0.0)  # kept where no candidate answers (codes 1, 2)
    code, slope_out, open_ = ca.SX(_CODE["no_eq"]), ca.SX(0.0), ca.SX(1.0)
    for r1, r2, within in cands:
        b00, b01, b10, b11 = r1[2], r1[3], r2[2], r2[3]
        det = b00 * b11 - b01 * b10
        okB = ca.fabs(det) > 1e-14
        inv = ca.if_else(okB, 1.0 / det, 0.0)
        sol = []
        for k in (0, 1):  # F0 (at M = 0), dF (per unit M)
            s0, s1 = -r1[k], -r2[k]
            sol.append(((s0 * b11 - b01 * s1) * inv, (b00 * s1 - s0 * b10) * inv))
        (F0a, F0b), (dFa, dFb) = sol
        m0 = face[0] + (face[2] * F0a + face[3] * F0b)
        slope = face[1] + (face[2] * dFa + face[3] * dFb)

        def okw(xc, w=within):  # equal drives: the other wheel within its limit
            if w is None:
                return ca.SX(1.0)
            return w[0] + (w[1] * xc[0] + w[2] * xc[1] + w[3] * xc[2]) >= -tol

        x0 = ca.vertcat(0.0, F0a, F0b)
        zero = ca.logic_and(ca.logic_and(ca.logic_and(open_, signed == 0), okB),
                            ca.logic_and(m0 >= 0, okw(x0)))  # fmt: skip
        xs = ca.if_else(zero, x0, xs)
        code = ca.if_else(zero, 0.0, code)
        open_ = ca.logic_and(open_, ca.logic_not(zero))
        scale = ca.fmax(ca.fmax(1.0, ca.fabs(face[1])), ca.fmax(ca.fabs(face[2]), ca.fabs(face[3])))
        solvable = ca.logic_and(okB, ca.fabs(slope) > 1e-12 * scale)
        M = ca.if_else(solvable, -m0 / slope, 0.0)
        xc = ca.vertcat(M, F0a + dFa * M, F0b + dFb * M)
        cand = ca.logic_and(ca.logic_and(open_, solvable), okw(xc))
        bad = ca.logic_and(cand, ca.logic_not(slope > 0))
        good = ca.logic_and(cand, ca.logic_not(bad))
        code = ca.if_else(bad, _CODE["slope"], ca.if_else(good, 0.0, code))
        slope_out = ca.if_else(bad, slope, slope_out)
        xs = ca.if_else(good, xc, xs)
        open_ = ca.logic_and(open_, ca.logic_not(cand))
    # unless signed, round-off of a vertex at the bound M_k0 >= 0
    xs = ca.vertcat(ca.if_else(ca.logic_and(signed == 0, xs[0] < 0), 0.0, xs[0]), xs[1:])
    qs, fl, code = _preload_checks(P, xs, code)
    status = P["status"]
    none = ca.if_else(status == 0, 0.0, math.nan)  # NaN where there is no phase
    outs = {
        "x": xs + none, "q": qs + none, "flat_loads": fl + none, "slope": slope_out,
        "code": ca.if_else(status == 0, code, -1.0), "status": status,
    }  # fmt: skip
    doc = (
        f"One row of min_preload_batch with drive_rule={rule!r}, wheel {wheel} the first "
        f"against a step of height H (m), {direction} (`step_phase_{wheel}_{direction}` at "
        f"M_k = M_k0, the grip rows of `grip_{wheel}`): x = (M_k0 N*m, F_1, F_2 N, the two "
        "drivers in wheel order), q = (N_A, N_B, N_C, t) N at x, flat_loads = fc + fs M_k0 "
        "N (flat = (fc, fs), N and N per N*m), slope (N per N*m, Eq. 10's margin per unit "
        "preload where code is 1, else 0), code (PRELOAD_CODES: 0 ok, 1 slope, 2 no_eq, 3 lift, "
        "4 neg_drive, 5 unloads, 6 slips, 7 not_pressed, 8 pulls; -1 where status, the "
        "phase's, is not 0: then x, q, flat_loads NaN; with codes 1 and 2 no candidate "
        "answers and x = 0, q and flat_loads at it); cohesion = c A (N), signed 0/1."
    )
    return _preload_function(f"min_preload_{rule}_{wheel}_{direction}", P,
                             {"signed": signed}, outs, doc)  # fmt: skip


def build_min_preload_zero(wheel: str, direction: str):
    """The zero-preload case of the "best" rule on the rows of
    :func:`build_min_preload` (``rbtools.step.preload._solve_best`` with ``zero_only``, at
    ``M_k0 = 0``, where the flat-ground loads bound the preload from below at 0): the
    general rows (Eq. 10's, each driver's grip limit, ``F_i >= 0``, every wheel loaded)
    at ``M_k0 = 0`` are lines in the drives' plane; their intersections in pair order,
    the first that satisfies every row (1e-9 N), are the drives; then the checks
    (:func:`_preload_checks`)."""
    P = _preload_rows(wheel, direction)
    i1, i2 = P["drivers"]
    rows = [P["face"]]
    for k, i in enumerate((i1, i2)):
        rows += [P["limit"][i], P["drive"][k], P["loaded"][i]]
    rows.append(P["loaded"][P["j"]])
    g = [(r[0], r[2], r[3]) for r in rows]  # at M = 0
    amax = ca.SX(0.0)
    for r in g:
        amax = ca.fmax(amax, ca.fmax(ca.fabs(r[1]), ca.fabs(r[2])))
    floor = 1e-14 * ca.fmax(1.0, amax) ** 2
    y, found = ca.vertcat(0.0, 0.0), ca.SX(0.0)  # y kept where no vertex is feasible
    for a, b in reversed(list(itertools.combinations(range(len(g)), 2))):
        (a0, a1, a2), (b0, b1, b2) = g[a], g[b]
        det = a1 * b2 - a2 * b1
        ok = ca.logic_and(ca.fabs(det) < math.inf, ca.fabs(det) > floor)
        inv = 1.0 / ca.if_else(ok, det, 1.0)
        yv = ((a2 * b0 - a0 * b2) * inv, (a0 * b1 - a1 * b0) * inv)
        feas = ok
        for r in g:
            feas = ca.logic_and(feas, (r[0] + yv[0] * r[1]) + yv[1] * r[2] >= -1e-9)
        y = ca.if_else(feas, ca.vertcat(*yv), y)  # the first feasible pair wins
        found = ca.if_else(feas, 1.0, found)
    xs = ca.vertcat(0.0, y)
    qs, fl, code = _preload_checks(P, xs, ca.if_else(found == 1, 0.0, _CODE["no_lp"]))
    ok = ca.logic_and(P["status"] == 0, code == 0)
    outs = {"x": xs, "q": qs, "flat_loads": fl, "ok": ok}
    doc = (
        f"The zero-preload case of drive_rule='best' for `min_preload_<rule>_{wheel}_"
        f"{direction}`'s rows (inputs as there), valid where the flat-ground loads bound "
        "M_k0 from below at 0: x = (0, F_1, F_2) the drives (N; the first feasible "
        "vertex of the plane problem, 0 where none is feasible), q and flat_loads at x, "
        "ok = 1 where such drives exist and pass the checks."
    )
    return _preload_function(f"min_preload_zero_{wheel}_{direction}", P, {}, outs, doc)


ROW_KERNELS = {
    "pose_rows": build_pose_rows,
    "reactions_rows_centre": lambda: build_reactions_rows("centre"),
    "reactions_rows_contact": lambda: build_reactions_rows("contact"),
}
for _dir, _order in ST.ORDER.items():
    for _w in _order:
        ROW_KERNELS[f"step_phase_{_w}_{_dir}"] = functools.partial(build_step_phase, _w, _dir)
        ROW_KERNELS[f"step_contact_{_w}_{_dir}"] = functools.partial(build_step_contact, _w, _dir)
    for _rule in PRELOAD_RULES:  # the first wheel against the step only
        ROW_KERNELS[f"min_preload_{_rule}_{_order[0]}_{_dir}"] = functools.partial(
            build_min_preload, _order[0], _dir, _rule
        )
    ROW_KERNELS[f"min_preload_zero_{_order[0]}_{_dir}"] = functools.partial(
        build_min_preload_zero, _order[0], _dir
    )


@functools.cache
def hoisted(name: str):
    """Row kernel ``name`` split in two with ``casadi.extract_parametric``: the parts
    that depend only on the shared inputs (geometry, loads, spring: the same for every
    row) become ``<name>_consts(shared) -> c``, evaluated once per batch, and the row
    kernel takes ``c`` as an extra (shared) first input.  Returns
    ``((rows, meta), (consts, meta))``."""
    f, meta = ROW_KERNELS[name]()
    rows = meta["row_inputs"]
    syms = [ca.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    shared = [i for i in range(f.n_in()) if f.name_in(i) not in rows]
    expr, symbols, parametric = ca.extract_parametric(f.call(syms), [syms[i] for i in shared])
    c = ca.vertcat(*symbols)
    if c.numel() == 0:
        raise RuntimeError(f"{name}: nothing to hoist")
    shared_names = [f.name_in(i) for i in shared]
    consts = ca.Function(
        f"{name}_consts", [syms[i] for i in shared], [ca.vertcat(*parametric)],
        shared_names, ["c"],
    )  # fmt: skip
    rows_f = ca.Function(name, [c, *syms], ca.cse(expr), ["c", *f.name_in()], f.name_out())
    meta = dict(meta)
    meta["doc"] += f" Its shared-input-only parts are hoisted into c = `{name}_consts`."
    meta["inputs"] = {"c": int(c.numel()), **meta["inputs"]}
    meta["consts"] = f"{name}_consts"
    cmeta = {
        "doc": f"The parts of `{name}` that depend only on its shared inputs "
        "(casadi.extract_parametric), its input c.",
        "inputs": {n: meta["inputs"][n] for n in shared_names},
        "outputs": {"c": int(c.numel())},
    }
    return (rows_f, meta), (consts, cmeta)


BUILDERS = {
    "pose": build_pose,
    "vertical": build_vertical,
    "pressed_A": lambda: build_pressed(0),
    "pressed_B": lambda: build_pressed(1),
    "pressed_C": lambda: build_pressed(2),
    "equilibrium": build_equilibrium,
    "spring_moment": build_spring,
    "h_max": build_h_max,
    "full_pose": build_full_pose,
    "full_statics": build_full_statics,
    "full_body": build_full_body,
    "full_traction": build_full_traction,
    **{f"grip_{w}": functools.partial(build_grip, w) for w in "ABC"},
    "face_force": build_face_force,
}
for _name in ROW_KERNELS:
    BUILDERS[_name] = functools.partial(lambda n: hoisted(n)[0], _name)
    BUILDERS[f"{_name}_consts"] = functools.partial(lambda n: hoisted(n)[1], _name)

# -- C code ----------------------------------------------------------------------------
C_FILE = "kernels.c"
SIMD_FILE = "kernels_simd.c"
#: rows per call of the mapped functions in kernels.c; a batch runs whole chunks of the
#: largest size, then of the next, then single rows (the scalar function)
CHUNKS = (4096, 128)


def mapped_name(name: str, n: int) -> str:
    """CasADi's own name of ``f.map(n, "serial")``."""
    return f"map{n}_{name}"


def mapped(f: ca.Function, row_inputs, n: int) -> ca.Function:
    """``f`` evaluated on ``n`` rows at once, every input widened to ``n`` columns (one
    column per row).  The shared inputs are not declared ``reduce_in``: CasADi would
    then copy them ``n`` times on every call (``repmat``) and copy the outputs through
    work vectors (so does any named map, an MX wrapper); the runtime passes them tiled
    ``n`` times once per batch instead, which measured about 15% faster.  ``row_inputs``
    only documents the rows."""
    del row_inputs
    m = f.map(n, "serial")
    assert m.name() == mapped_name(f.name(), n)
    return m


def write_c(out: Path, functions: dict[str, ca.Function], metas: dict[str, dict]) -> Path:
    """Generate ``kernels.c``: every function, and the chunked maps of the row kernels."""
    cg = ca.CodeGenerator(C_FILE, {"with_header": False})
    for name, f in functions.items():
        cg.add(f)
        rows = metas[name].get("row_inputs")
        if rows:
            for n in CHUNKS:
                cg.add(mapped(f, rows, n))
    code = cg.dump()
    path = out / C_FILE
    path.write_text(code)
    return path


README = """# generated/ — do not edit

Everything in this folder is written by `make derive` (`python -m derive.export`) from
the SymPy derivations in `derive/`. Edit `derive/` and run `make derive` instead.
`manifest.json` records the SHA-256 of the derivation sources and of every artifact and
the library versions; `tests/test_generated.py` fails when it is stale.

Functions (CasADi `Function.save` format; the same functions as C in `kernels.c`, with
chunked maps `map<n>_<name>` of the row kernels, compiled on first use into a cache
keyed by the hash of the C file when a compiler is present: see `rbtools.backend()`):
"""

TRUST = """
What is verified, and when (`rbtools.kernels.runtime`, `rbtools.kernels.freshness`; details in
`docs/reliability.md`, "The generated-code chain"):

- `manifest.json` must parse (a truncated or invalid one is an error naming it), and
  its `functions`, `c_code` and `step` tables must hash to its `tables_sha256`, so an
  edit that keeps every entry consistent with its file (two entries swapped, file and
  hash together) is refused. Every `file` is a plain file name in this folder (no
  directory, no `..`, no absolute path).
- Each `.casadi` file is hash-checked when it is first loaded, and must hold the
  function its manifest key names, with the inputs and outputs (names and sizes) the
  manifest records.
- The C backend, once per process, hash-checks `kernels.c` and every `.casadi` file.
  A compiled library (`kernels-<key>.so` in the cache) has its SHA-256 recorded beside
  it (`.so.sha256`, written by atomic rename) as soon as the compiler has written it,
  and is loaded only when it hashes as recorded: a truncated, empty or replaced file is
  never opened. On its first load every function it exports, the scalar ones and each
  `map<n>_<row kernel>` on all n rows, must reproduce the serialized function on
  deterministic probe inputs to 1e-12 relative; the pass is recorded (`.so.checked`,
  with the library's hash, `tables_sha256`, the CasADi version and the checker's hash),
  so later processes only hash. A library that fails is recompiled into a new file,
  checked before it replaces the old one; when that is impossible or fails too, the
  serialized functions are used, with one WARNING (`RBTOOLS_BACKEND=c`: an error).
- `rbtools derive-check` (exit 1 when stale) and `tests/test_freshness.py` check the
  same without SymPy: every hash, `tables_sha256`, the file names and the function
  names; the command line reports a broken artifact in one line (exit 2).
"""


def export(out: Path = DEFAULT_OUT) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    src_hash, src_files = source_hash()
    manifest = {
        "generator": "derive/export.py",
        "source_hash": src_hash,
        "sources": src_files,
        "versions": {
            "python": platform.python_version(),
            "sympy": sp.__version__,
            "casadi": ca.__version__,
        },
        "functions": {},
    }
    lines = [README]
    loaded = {}
    for name, build in BUILDERS.items():
        f, meta = build()
        path = out / f"{name}.casadi"
        f.save(str(path))
        meta["file"] = path.name
        meta["sha256"] = hashlib.sha256(path.read_bytes()).hexdigest()
        manifest["functions"][name] = meta
        lines.append(f"- `{path.name}`: {meta['doc']}")
        loaded[name] = ca.Function.load(str(path))  # C from exactly what was saved
    cpath = write_c(out, loaded, manifest["functions"])
    simd = {n: (loaded[n], m["row_inputs"]) for n, m in manifest["functions"].items()
            if m.get("row_inputs")}  # fmt: skip
    spath = out / SIMD_FILE
    spath.write_text(soa_source(simd))
    manifest["c_code"] = {
        "file": cpath.name,
        "sha256": hashlib.sha256(cpath.read_bytes()).hexdigest(),
        "chunks": list(CHUNKS),
        "status_bits": STATUS_BITS,
        "simd": {
            "file": spath.name,
            "sha256": hashlib.sha256(spath.read_bytes()).hexdigest(),
            "kernels": sorted(simd),
        },
    }
    manifest["step"] = {"order": ST.ORDER, "on_top": ST.ON_TOP, "sign": ST.DIRECTIONS}
    lines.append(
        f"- `{cpath.name}`: C code (CasADi CodeGenerator) of all the functions above, and "
        f"`map<n>_<row kernel>` for n in {list(CHUNKS)}."
    )
    lines.append(
        f"- `{spath.name}`: the row kernels as structure-of-arrays loops `<name>_soa` "
        "(derive/simd.py), for the compiler to vectorise."
    )
    lines.append(TRUST)
    for meta in [*manifest["functions"].values(), manifest["c_code"], manifest["c_code"]["simd"]]:
        artifact_file(out, meta["file"])  # a plain file name inside out/, as the runtime asks
    # the tables' hash, over what the runtime reads back (JSON: tuples become lists)
    manifest["tables_sha256"] = tables_hash(json.loads(json.dumps(manifest)))
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    (out / "README.md").write_text("\n".join(lines) + "\n")
    # generated/ holds only what this run wrote: drop artifacts of functions since removed
    written = {m["file"] for m in manifest["functions"].values()}
    written |= {cpath.name, spath.name, "manifest.json", "README.md"}
    for stale in out.iterdir():
        if stale.is_file() and stale.name not in written:
            stale.unlink()
    return manifest


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument(
        "--no-compile", action="store_true", help="do not compile kernels.c into the cache"
    )
    args = ap.parse_args(argv)
    m = export(args.out)
    print(f"wrote {len(m['functions'])} functions to {args.out} (sources {m['source_hash'][:12]})")
    if not args.no_compile and args.out.resolve() == DEFAULT_OUT.resolve():
        from rbtools.kernels import runtime as _generated

        cc = _generated.find_compiler()
        if cc is None:
            print("no C compiler found: the runtime will use the serialized functions")
        else:
            print(f"compiled {C_FILE} -> {_generated.compile_c(cc=cc)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
