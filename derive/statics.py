"""Static equilibrium of the half rover: bogie (A, B, E) and rocker (C, E, D).

One general model, derived once (paper Eqs. 1, 12-13, 15-16, 18-19, 21 are special cases):

* each wheel i in (A, B, C) receives one contact force ``f_i = N_i n_i + T_i t_i`` where
  ``n_i = (-sin a_i, cos a_i)`` is the outward normal of the surface it touches and
  ``t_i = (-cos a_i, -sin a_i)`` the tangent pointing in the direction of travel (-x);
  ``a_i = alpha_i`` on the ground, ``a_i = -pi/2`` on the vertical face of a step ahead,
  anything in between on a step edge.  ``T_i > 0`` is a driving (propelling) force,
  ``N_i >= 0`` for a unilateral contact;
* the force acts at ``centre_i - lam r n_i``: ``lam = 1`` puts it at the contact point
  (wheel and link as one body, the motor torque internal), ``lam = 0`` at the centre;
* weights: ``W_b`` (body-payload) at D shifted by ``e`` toward wheel A (the couple
  ``W_b e`` carried by the horizontal rod G-H, Fig. 5), ``W_w`` at each wheel centre;
* a torsion spring in hinge E exerting ``M_k`` clockwise on the bogie and
  counter-clockwise on the rocker (Eq. 14; ``M_k > 0`` unloads A and C, loads B).

The body carries no external horizontal force, so the horizontal ground forces add up to
zero.  Eliminating the hinge force at E leaves four equations, linear in the forces:
horizontal and vertical balance of the whole suspension and the moment balance of
bogie and rocker about E.
"""

from __future__ import annotations

import sympy as sp

from derive.kinematics import GEOMETRY, points, r

theta1, theta4 = sp.symbols("theta1 theta4", real=True)
a_A, a_B, a_C = sp.symbols("a_A a_B a_C", real=True)
lam = sp.Symbol("lam", nonnegative=True)
W_b, W_w, e = sp.symbols("W_b W_w e", real=True)
M_k = sp.Symbol("M_k", real=True)
N_A, N_B, N_C = sp.symbols("N_A N_B N_C", real=True)
T_A, T_B, T_C = sp.symbols("T_A T_B T_C", real=True)
Z_A, Z_B, Z_C = sp.symbols("Z_A Z_B Z_C", real=True)

ANGLES = (a_A, a_B, a_C)
LOADS = (W_b, W_w, e)
NORMALS = (N_A, N_B, N_C)
TANGENTIALS = (T_A, T_B, T_C)
VERTICALS = (Z_A, Z_B, Z_C)

# Heights do not enter the statics: the pose is given by theta1, theta4 (with any z_A).
_zero_heights = {s: 0 for s in sp.symbols("h1 alpha1", real=True)}


def _cross(u, v):
    """z-component of the planar cross product u x v."""
    return u[0] * v[1] - u[1] * v[0]


def normal(a):
    return sp.Matrix([-sp.sin(a), sp.cos(a)])


def tangent(a):
    return sp.Matrix([-sp.cos(a), -sp.sin(a)])


A_c, B_c, C_c, D_p, E_p = (p.subs(_zero_heights) for p in points(theta1, theta4))
CENTRES = (A_c, B_c, C_c)


def equilibrium(forces):
    """The four equilibrium residuals for wheel forces ``forces = (f_A, f_B, f_C)``
    (2-vectors, world frame) applied at ``centre - lam r n(a_i)``.

    Returns the residuals (horizontal, vertical, bogie moment about E, rocker moment
    about E); each is zero at equilibrium.
    """
    f_A, f_B, f_C = forces
    P = [c - lam * r * normal(a) for c, a in zip(CENTRES, ANGLES)]
    g = sp.Matrix([0, -W_w])
    fx = f_A[0] + f_B[0] + f_C[0]
    fz = f_A[1] + f_B[1] + f_C[1] - 3 * W_w - W_b
    # bogie about E: contact forces, wheel weights, spring moment (clockwise)
    m_bogie = (
        _cross(P[0] - E_p, f_A)
        + _cross(P[1] - E_p, f_B)
        + _cross(A_c - E_p, g)
        + _cross(B_c - E_p, g)
        - M_k
    )
    # rocker about E: contact force at C, weights, body at D with eccentricity, spring
    m_rocker = (
        _cross(P[2] - E_p, f_C)
        + _cross(C_c - E_p, g)
        + _cross(D_p - E_p, sp.Matrix([0, -W_b]))
        + W_b * e
        + M_k
    )
    return sp.Matrix([fx, fz, m_bogie, m_rocker])


def contact_forces():
    """Wheel forces in normal/tangential form, ``f_i = N_i n_i + T_i t_i``."""
    return [N * normal(a) + T * tangent(a) for N, T, a in zip(NORMALS, TANGENTIALS, ANGLES)]


def linear_system():
    """``M x = b`` with ``x = (N_A, N_B, N_C, T_A, T_B, T_C)``: the general model's
    equilibrium as a 4x6 linear system (statically indeterminate in traction)."""
    res = equilibrium(contact_forces())
    return sp.linear_eq_to_matrix(list(res), [*NORMALS, *TANGENTIALS])


def vertical_reactions():
    """Purely vertical wheel forces ``(0, Z_i)`` (the paper's Tables II-V, Fig. 10):
    solve vertical balance and the two moment balances for ``Z_A, Z_B, Z_C``."""
    res = equilibrium([sp.Matrix([0, Z]) for Z in VERTICALS])
    sol = sp.solve(list(res[1:]), VERTICALS, dict=True)[0]
    return [sol[Z] for Z in VERTICALS]


def pressed(wheel: int):
    """Wheel ``wheel`` (0=A, 1=B, 2=C) pressed against a step: its ground contact is
    negligible and its whole force comes from the face (angle ``a_wheel``), normal push
    ``N`` and tangential friction ``T`` (its own drive); the other two wheels drive with
    given ``T`` on their ground.  Unknowns: ``N_A, N_B, N_C`` and the pressed wheel's
    ``T``.  Returns the solution in that order (Eqs. 12-13, 15-16, 18, 21)."""
    res = equilibrium(contact_forces())
    unknowns = [*NORMALS, TANGENTIALS[wheel]]
    M, rhs = sp.linear_eq_to_matrix(list(res), unknowns)
    # Cramer's rule: a closed form with no symbolic pivot that could vanish numerically
    # (LU pivots on entries such as sin(a_A), zero on flat ground)
    det = M.det(method="berkowitz")
    sol = M.adjugate(method="berkowitz") * rhs
    return [sol[i] / det for i in range(4)]


INPUTS_COMMON = {
    "geom": GEOMETRY,
    "theta": (theta1, theta4),
    "angles": ANGLES,
    "lam": (lam,),
    "loads": LOADS,
    "M_k": (M_k,),
}
