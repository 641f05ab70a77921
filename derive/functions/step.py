"""A wheel against a step (derive/step.py): ``h_max``, the step phases
``step_phase_<wheel>_<direction>``, the face's forces ``face_force``, the grip conditions
``grip_<wheel>`` and the contact rows ``step_contact_<wheel>_<direction>``."""

from __future__ import annotations

import functools
import math

import casadi as ca
import sympy as sp

from derive import kinematics as K
from derive import statics as S
from derive import step as ST
from derive.functions.common import STATUS_BITS, finite, flag, function
from derive.functions.pose import build_pose, rotation
from derive.functions.statics import build_equilibrium, spring_moment
from derive.sympy_to_casadi import cse_to_casadi, to_casadi


@functools.cache
def build_h_max():
    return function(
        "h_max",
        {"geom": K.GEOMETRY},
        {"h_max": [ST.h_max()]},
        "Geometric limit of the step height (m), Eq. 20: sqrt(p^2 - r^2), p the bogie "
        "span (NaN where r >= p).",
    )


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
    ins, outs, _ = step_phase_sx(wheel, direction)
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


def step_phase_sx(wheel: str, direction: str) -> tuple[list, dict, dict]:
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
    rot, ok_flat = rotation(geom, spring[0], psi)
    Mk = spring_moment(ca.vertcat(M_k0, spring), rot)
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
        bits["ab_unreachable"] * flag(ca.fabs(s[0]) <= 1.0)
        + bits["c_unreachable"] * flag(ca.fabs(s[1]) <= 1.0)
        + bits["not_on_top"] * (1.0 - ok_top)
        # singular: the determinant is 0 (or not finite), or a numerator is not finite
        + bits["singular"]
        * (1.0 - finite(ca.vertcat(cn, ca.vec(Jn), d)) * ca.if_else(d != 0, 1.0, 0.0))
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
    (geom, loads, spring, H, M_k0), ph, parts = step_phase_sx(wheel, direction)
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
