"""The whole rover: two rocker-bogie sides joined to the body by a differential.

Frame (the rover's, on the ground plane): x forward (toward wheel A), y left, z up,
origin on the ground plane below the midpoint of the two rocker pivots D.  Each side
is the planar half rover of ``derive/kinematics.py`` in its own plane: the planar frame
(x_p toward the rear, z up) maps to ``x = -(x_p - x_pD)`` so that both pivots D lie at
``x = 0``; the left side at ``y = +y_i``, the right at ``y = -y_i`` (``y_i`` the half
track of wheel i, ``y_D`` that of the pivots).  The side planes stay perpendicular to
the ground plane: exact on any uniform slope (given by the direction of gravity); on
uneven ground an approximation whose error is first order in the body's roll (the real
wheels swing sideways with it: about 0.27 % of the weight for one wheel on a step of
r/2, MuJoCo cross-check in docs/dynamics.md).  The body's roll is taken from the pivots'
heights over the pivot track, which overstates it when the wheels' track is wider.

Differential (bar or gear, ratio 1): the body pitch is the mean of the two rockers'
pitch; by virtual work it applies the same torque ``tau`` to both rockers.  The body
rolls about x with its pivot axis through D_L and D_R.

Statics (the paper's assumption, Eq. 1 / Tables II-V, in three dimensions): every
wheel's contact force is parallel to gravity, ``f_i = Z_i n`` with ``n = -u``, ``u`` the
unit vector of gravity, acting at the contact point.  Weights: the body ``W_b`` at its
centre of mass, each wheel-motor ``W_w`` at its wheel centre.  Unknowns: the six
``Z_i`` and ``tau``; equations: the force along gravity and the moment of the whole
rover (two components normal to gravity, along ``e1`` and ``e2``), each bogie about its
hinge E (with the spring moment, Eq. 14's sign as in ``derive/statics.py``) and each
rocker-bogie side about its pivot D (with ``tau``).  Seven linear equations: the normal
loads are statically determinate (the traction forces are not).
"""

from __future__ import annotations

import sympy as sp

from derive import kinematics as K

SIDES = ("L", "R")
WHEEL_ORDER = ("A_L", "B_L", "C_L", "A_R", "B_R", "C_R")

H = {s: sp.symbols(f"h_A{s} h_B{s} h_C{s}", real=True) for s in SIDES}
ALPHA = {s: sp.symbols(f"alpha_A{s} alpha_B{s} alpha_C{s}", real=True) for s in SIDES}
THETA = {s: sp.symbols(f"theta1_{s} theta4_{s}", real=True) for s in SIDES}
Y = sp.symbols("y_A y_B y_C y_D", positive=True)  # half tracks of A, B, C and the pivots
CG = sp.symbols("cg_x cg_y cg_z", real=True)  # body centre of mass from the pivot midpoint
U = sp.symbols("u_x u_y u_z", real=True)  # unit vector of gravity
E1 = sp.symbols("e1_x e1_y e1_z", real=True)  # two unit vectors normal to gravity
E2 = sp.symbols("e2_x e2_y e2_z", real=True)
W_b, W_w = sp.symbols("W_b W_w", real=True)  # body and per-wheel weights
MASSES = sp.symbols("m_body m_wheel", real=True)  # body and per-wheel masses
M_k = {s: sp.Symbol(f"M_k{s}", real=True) for s in SIDES}  # spring moments (Eq. 14)
Z = sp.symbols("Z_AL Z_BL Z_CL Z_AR Z_BR Z_CR", real=True)
tau = sp.Symbol("tau", real=True)


def _planar_sub(side):
    """Substitutions making ``derive/kinematics.py``'s wheel-A height and angle those of
    ``side``."""
    return {K.h1: H[side][0], K.alpha1: ALPHA[side][0]}


def side_points(side, t1, t4):
    """World points of one side for link angles ``t1``, ``t4``: wheel centres (A, B, C),
    contact points (A, B, C), E and D, each a 3-vector (Eqs. 2-3)."""
    sgn = 1 if side == "L" else -1
    A, B, C, D, E = (p.subs(_planar_sub(side)) for p in K.points(t1, t4))
    xD = D[0]

    def world(p, y):
        return sp.Matrix([-(p[0] - xD), sgn * y, p[1]])

    centres = [world(P, y) for P, y in zip((A, B, C), Y[:3])]
    contacts = []
    for P, y, a in zip((A, B, C), Y[:3], ALPHA[side]):
        # planar contact = centre - r n(alpha), n = (-sin a, cos a)  (Eq. 3)
        contacts.append(world(sp.Matrix([P[0] + K.r * sp.sin(a), P[1] - K.r * sp.cos(a)]), y))
    return centres, contacts, world(E, Y[3]), world(D, Y[3])


def _flat_theta4():
    zero = {**{h: 0 for h in K.HEIGHTS}, **{a: 0 for a in K.ALPHAS}}
    return K.theta4_upper.subs(zero)


def body_attitude(theta, points):
    """(pitch, roll) of the body: pitch (nose up) the mean of the rockers' pitch from the
    flat pose (the differential), roll from the heights of the pivots D."""
    t4_flat = _flat_theta4()
    pitch = -sp.Rational(1, 2) * ((theta["L"][1] - t4_flat) + (theta["R"][1] - t4_flat))
    zL, zR = points["L"][3][2], points["R"][3][2]
    roll = sp.asin((zL - zR) / (2 * Y[3]))
    return pitch, roll


def rotation(pitch, roll):
    """Body to rover frame: roll about x, then pitch (nose up) about the rolled y."""
    cr, sr, cp, sp_ = sp.cos(roll), sp.sin(roll), sp.cos(pitch), sp.sin(pitch)
    Rx = sp.Matrix([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = sp.Matrix([[cp, 0, -sp_], [0, 1, 0], [sp_, 0, cp]])  # x -> (cos p, 0, sin p)
    return Rx * Ry


def pose_points(theta):
    """Every point of the full rover for the four link angles ``theta``."""
    pts = {s: side_points(s, *theta[s]) for s in SIDES}
    pitch, roll = body_attitude(theta, pts)
    zD = (pts["L"][3][2] + pts["R"][3][2]) / 2
    cg = sp.Matrix([0, 0, zD]) + rotation(pitch, roll) * sp.Matrix(CG)
    return pts, pitch, roll, cg


def equilibrium(theta):
    """The seven equilibrium residuals, linear in ``Z`` and ``tau``."""
    pts, _pitch, _roll, cg = pose_points(theta)
    u = sp.Matrix(U)
    n = -u
    centres = [c for s in SIDES for c in pts[s][0]]
    contacts = [c for s in SIDES for c in pts[s][1]]
    y = sp.Matrix([0, 1, 0])
    res = [sum(Z) - (W_b + 6 * W_w)]  # force along gravity
    M = sp.zeros(3, 1)
    for P, z in zip(contacts, Z):
        M += P.cross(z * n)
    for Q in centres:
        M += Q.cross(W_w * u)
    M += cg.cross(W_b * u)
    res += [M.dot(sp.Matrix(E1)), M.dot(sp.Matrix(E2))]  # moment normal to gravity
    for k, s in enumerate(SIDES):
        cen, con, E, D = pts[s]
        zs = Z[3 * k : 3 * k + 3]
        # bogie about E: wheels A, B and the spring (clockwise on the bogie in the planar
        # frame, derive/statics.py)
        mb = sum(((con[i] - E).cross(zs[i] * n) + (cen[i] - E).cross(W_w * u) for i in (0, 1)),
                 sp.zeros(3, 1))  # fmt: skip
        res.append(mb.dot(y) - M_k[s])
        # the rocker-bogie side about its pivot D: three wheels and the differential
        mr = sum(((con[i] - D).cross(zs[i] * n) + (cen[i] - D).cross(W_w * u) for i in range(3)),
                 sp.zeros(3, 1))  # fmt: skip
        res.append(mr.dot(y) + tau)
    return res


def linear_system():
    """``A x = b`` with ``x = (Z_AL, Z_BL, Z_CL, Z_AR, Z_BR, Z_CR, tau)``."""
    theta = {s: THETA[s] for s in SIDES}
    return sp.linear_eq_to_matrix(equilibrium(theta), [*Z, tau])


def centre_of_mass(pts, cg):
    """The whole rover's centre of mass: the body (mass ``m_body``) at ``cg`` and the six
    wheel-motor units (``m_wheel`` each) at their wheel centres."""
    m_body, m_wheel = MASSES
    centres = sum((c for s in SIDES for c in pts[s][0]), sp.zeros(3, 1))
    return (m_body * cg + m_wheel * centres) / (m_body + 6 * m_wheel)


def full_pose():
    """Outputs of the full pose from the twelve contact inputs (upper branches, Eqs. 4-7
    per side): the four link angles, body pitch and roll, reachability ratios, every
    point, the body's centre of mass (its ``CG`` carried by the pitch and roll) and the
    whole rover's (:func:`centre_of_mass`)."""
    theta, s_ratio = {}, []
    for s in SIDES:
        sub = {**dict(zip(K.HEIGHTS, H[s])), **dict(zip(K.ALPHAS, ALPHA[s]))}
        theta[s] = (K.theta1_upper.subs(sub), K.theta4_upper.subs(sub))
        s_ratio += [K.s4.subs(sub), K.s5.subs(sub)]
    pts, pitch, roll, cg = pose_points(theta)
    return theta, s_ratio, pts, pitch, roll, cg, centre_of_mass(pts, cg)


RHO = sp.symbols("rho_L rho_R", real=True)  # each side's roll moment about its pivot line


def body_loads(theta):
    """The loads the body puts on the two sides, gravity straight down (the step phases).

    The body's own equilibrium, its weight ``W_b`` at its centre of mass (x_cg, y_cg in
    the rover frame, carried by the body's pitch and roll): about the pivot axis (y
    through D_L and D_R, both at x = 0) the differential takes the weight's moment, the
    same torque ``tau`` on each rocker (ratio 1): ``2 tau = W_b x_cg``; the pivots carry
    no longitudinal force (each side balances its own), so their vertical forces P_L,
    P_R (at y = +-y_D) hold the rest: ``P_L + P_R = W_b`` and the roll of the whole rover
    about x, ``y_D (P_L - P_R) + rho_L - rho_R = W_b y_cg``, where
    ``rho_s = sum_i (y_i - y_D) Fz_i`` is side s's roll moment of its wheels' vertical
    forces about its pivot line (zero when the wheels run in the pivots' planes; the
    wheel-motor weights cancel between the sides).  Returns (x_cg, y_cg, P_L, P_R, tau).
    """
    _pts, _pitch, _roll, cg = pose_points(theta)
    x_cg, y_cg = cg[0], cg[1]
    PL, PR = sp.symbols("P_L P_R", real=True)
    sol = sp.solve(
        [PL + PR - W_b, Y[3] * (PL - PR) + RHO[0] - RHO[1] - W_b * y_cg], [PL, PR], dict=True
    )[0]
    return x_cg, y_cg, sol[PL], sol[PR], W_b * x_cg / 2


N_ = sp.symbols("N_AL N_BL N_CL N_AR N_BR N_CR", real=True)  # normal forces
T_ = sp.symbols("T_AL T_BL T_CL T_AR T_BR T_CR", real=True)  # longitudinal (forward)
L_ = sp.symbols("L_AL L_BL L_CL L_AR L_BR L_CR", real=True)  # lateral (+y, left)


def contact_frame(a):
    """The contact's normal and forward tangent (world) for a local ground angle ``a``
    (rad, rising toward the rear): the planar normal n(a) = (-sin a, cos a) of Eq. 3 and
    its tangent toward wheel A, in the rover frame."""
    return (sp.Matrix([sp.sin(a), 0, sp.cos(a)]), sp.Matrix([sp.cos(a), 0, -sp.sin(a)]))


def traction_equilibrium(theta):
    """The ten equilibrium residuals of the whole rover with general contact forces
    ``f_i = N_i n_i + T_i t_i + L_i y`` (normal, longitudinal along the ground in the
    side's plane, lateral), gravity ``u`` (unit vector) on the weights: the force (3)
    and moment (3) of the whole rover about the origin, each bogie about its hinge E
    (with the spring moment, as :func:`equilibrium`) and each side about its pivot D
    (with the differential's torque ``tau``).  Linear in (N, T, L, tau); the lateral
    forces have no moment about the hinges' axes (y), so they enter only the whole
    rover's balance.  With ``f_i = Z_i (-u)`` it reduces to :func:`equilibrium`."""
    pts, _pitch, _roll, cg = pose_points(theta)
    u = sp.Matrix(U)
    y = sp.Matrix([0, 1, 0])
    centres = [c for s in SIDES for c in pts[s][0]]
    contacts = [c for s in SIDES for c in pts[s][1]]
    alphas = [a for s in SIDES for a in ALPHA[s]]
    forces = []
    for a, n, t, lat in zip(alphas, N_, T_, L_):
        nv, tv = contact_frame(a)
        forces.append(n * nv + t * tv + lat * y)
    F = sum(forces, sp.zeros(3, 1)) + (W_b + 6 * W_w) * u
    M = sp.zeros(3, 1)
    for P, f in zip(contacts, forces):
        M += P.cross(f)
    for Q in centres:
        M += Q.cross(W_w * u)
    M += cg.cross(W_b * u)
    res = [*F, *M]
    for k, s in enumerate(SIDES):
        cen, con, E, D = pts[s]
        fs = forces[3 * k : 3 * k + 3]
        mb = sum(((con[i] - E).cross(fs[i]) + (cen[i] - E).cross(W_w * u) for i in (0, 1)),
                 sp.zeros(3, 1))  # fmt: skip
        res.append(mb.dot(y) - M_k[s])
        mr = sum(((con[i] - D).cross(fs[i]) + (cen[i] - D).cross(W_w * u) for i in range(3)),
                 sp.zeros(3, 1))  # fmt: skip
        res.append(mr.dot(y) + tau)
    return res


def traction_system():
    """``A x = b`` of :func:`traction_equilibrium` with ``x = (N (6), T (6), L (6),
    tau)`` in the wheel order :data:`WHEEL_ORDER`: 10 equations, 19 unknowns (the
    contact forces are statically indeterminate)."""
    theta = {s: THETA[s] for s in SIDES}
    return sp.linear_eq_to_matrix(traction_equilibrium(theta), [*N_, *T_, *L_, tau])
