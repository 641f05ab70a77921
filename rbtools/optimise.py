"""Spring preload design (paper Section 6): the minimum preload that lets the first
wheel start to climb a step, and the preload that maximises the grip margins of a
whole climb.

The first wheel against the step sits in the flat pose (all wheels on the lower level,
``Delta psi = 0``), so the spring moment is the preload ``M_k0``, and the forces of that
phase are affine in ``M_k0`` and the drives (:mod:`rbtools._phase_maps`).  The minimum
preload is therefore the root of a small linear system, solved exactly.
"""

from __future__ import annotations

import functools
import itertools
import math
import threading
from dataclasses import dataclass
from typing import Literal

import casadi as ca
import numpy as np

from rbtools._phase_maps import ORDER, flat_map, phase_map, scaled_loads
from rbtools.climbing import _step_margins
from rbtools.geometry import Rover
from rbtools.pose import WHEELS
from rbtools.statics import MassModel, loads
from rbtools.traction import Traction, as_traction

Direction = Literal["bogie_forward", "rocker_forward"]
DriveRule = Literal["grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best"]
DRIVE_RULES = ("grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best")

_TOL = 1e-9  # N: tolerance of the sign checks on forces of order 1 N


@dataclass(frozen=True)
class PreloadSolution:
    """The minimum preload of :func:`min_preload` with the forces at that instant.

    Attributes
    ----------
    preload : float
        Minimum spring preload ``M_k0`` (N*m); 0 (or, with ``signed``, negative) when the
        step can be started without a spring.
    wheel : str
        The first wheel against the step (A with the bogie forward, C with the rocker
        forward).
    drives : (F_A, F_B, F_C)
        Driving forces of the wheels on the ground (N; the pressed wheel's entry is 0).
    normal : (N_A, N_B, N_C)
        Normal forces (N): ground reactions, and the face push for the pressed wheel.
    face_friction_needed : float
        Tangential (vertical, for a face at least r tall) force the face gives the pressed
        wheel (N): ``R_AZ`` of Eq. 10.
    margins : dict
        Grip margins (N), as in :class:`rbtools.StepContact`: the pressed wheel's is 0
        (Eq. 10 as an equality).
    flat_loads : (R_A, R_B, R_C)
        Vertical reactions on flat ground with this preload (N), before the engagement.
    drive_rule, mass_model, ground_friction, face_friction, weight, step_height, direction
        The assumptions used.
    """

    preload: float
    wheel: str
    drives: tuple[float, float, float]
    normal: tuple[float, float, float]
    face_friction_needed: float
    margins: dict
    flat_loads: tuple[float, float, float]
    drive_rule: str
    mass_model: str
    ground_friction: Traction
    face_friction: float
    weight: float
    step_height: float
    direction: str

    @property
    def preload_nmm(self) -> float:
        """The preload in N*mm."""
        return 1000.0 * self.preload


def _check_choice(name: str, value, choices) -> None:
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r}")


def _coefficient(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{name} must be a friction coefficient (number), got {value!r}")
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"{name} must be a finite coefficient >= 0, got {value!r}")
    return float(value)


def min_preload(
    rover: Rover,
    friction: float | Traction,
    *,
    face_friction: float | None = None,
    drive_rule: DriveRule = "grip_limit",
    mass_model: MassModel = "body",
    weight: float | None = None,
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
    signed: bool = False,
) -> float:
    """Minimum spring preload ``M_k0`` (N*m) that lets the first wheel start to climb a
    step (paper Section 6): Eq. (10) as an equality at the instant the wheel is pressed
    against the face, the drives of the other wheels at their adhesion limits.

    All wheels are on the lower level (``Delta psi = 0``, so ``M_k = M_k0`` and the
    spring stiffness does not enter).  The paper states neither the drives at engagement
    nor which friction applies where; each is a parameter.  See
    :func:`min_preload_solution` for the forces at that instant.

    Parameters
    ----------
    rover : Rover
        Geometry and masses (the rover's own spring is ignored: the preload is the answer).
    friction : float or Traction
        Wheel-ground traction of the driving wheels (Eq. 9; a bare number is ``f``).
    face_friction : float, optional
        Friction coefficient between the pressed wheel and the face of the step (Eq. 10);
        default the ground's ``f``.
    drive_rule : str
        How the drives of the two wheels on the ground "increase together in observance of
        the adhesion limits":

        * ``"grip_limit"`` (default): both at their grip limit, ``F_i = T_max(R_iZ)``
          (Eq. 11 as equalities; drives proportional to the loads reach the limits
          together; the largest push);
        * ``"equal"``: equal drives rising until the first reaches its limit;
        * ``"static_limit"``: each at the limit of its flat-ground load (with the preload)
          before the engagement;
        * ``"rear_only"`` / ``"middle_only"``: only the rear (C, bogie forward) or the
          middle wheel drives, at its limit, the other idle (Section 4's F_B = 0);
        * ``"best"``: the smallest preload for which any admissible drives (0 <= F_i <=
          T_max) satisfy Eq. 10 (a linear programme, solved by vertex enumeration).
    mass_model : "body" (default: the whole weight at D, as Eqs. 10-16 assume) or "wheels"
    weight : float, optional
        Half-rover weight W (N) to use instead of ``rover.weight`` (mass distribution
        kept); e.g. the 6.656 N of the printed tables (docs/errata.md#e3).
    step_height : float, optional
        Step height (m), default ``rover.r``; a lower step is touched on its edge and
        Eq. 10 becomes ``|t| <= f_face N`` along the edge normal.
    direction : "bogie_forward" (default, wheel A first) or "rocker_forward" (C first)
    signed : bool
        If False (default) a step that needs no preload gives 0.0 (also when the rule's
        own end point unloads a wheel but admissible drives start the climb without
        preload); if True the root of
        Eq. 10 itself, negative when the step could be started even with a preload of that
        size in the other sense (clockwise on the rocker, loading A and C).

    Returns
    -------
    float
        ``M_k0`` in N*m (``>= 0`` unless ``signed``).

    Raises
    ------
    ValueError
        for bad input, or when no preload makes the step climbable under the rule: the
        preload needed lifts a wheel off flat ground, unloads a wheel or needs a negative
        drive in the pressed pose, or more preload does not relieve the first wheel.
    """
    return _solve_or_zero(
        rover, friction, face_friction, drive_rule, mass_model, weight, step_height, direction,
        signed,
    )[0][0]  # fmt: skip


def _solve_or_zero(*args):
    """(:func:`_solve`, the rule used), except that a rule whose own end point fails
    (e.g. both drives at their grip limit unload a wheel) answers "no preload" when
    admissible drives on the way already satisfy Eq. 10 without preload (then solved with
    the "best" rule)."""
    *head, drive_rule, mass_model, weight, step_height, direction, signed = args
    try:
        return _solve(*args), drive_rule
    except ValueError:
        if signed or drive_rule == "best":
            raise
        try:
            best = _solve(*head, "best", mass_model, weight, step_height, direction, False)
        except ValueError:
            best = None
        if best is not None and best[0] == 0.0:
            return best, "best"
        raise


def min_preload_solution(
    rover: Rover,
    friction: float | Traction,
    *,
    face_friction: float | None = None,
    drive_rule: DriveRule = "grip_limit",
    mass_model: MassModel = "body",
    weight: float | None = None,
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
    signed: bool = False,
) -> PreloadSolution:
    """:func:`min_preload` with the drives, forces and margins at that instant.

    Where the rule's own end point fails but no preload is needed, the solution is that of
    the "best" rule and its ``drive_rule`` says so."""
    (M, x, q, fl, ctx), rule_used = _solve_or_zero(
        rover,
        friction,
        face_friction,
        drive_rule,
        mass_model,
        weight,
        step_height,
        direction,
        signed,
    )
    tr, ff, pm, W = ctx
    j = WHEELS.index(pm.wheel)
    drives = [0.0, 0.0, 0.0]
    for k, i in enumerate(pm.drivers):
        drives[i] = float(x[1 + k])
    T = list(drives)
    T[j] = q[3]  # the pressed wheel's tangential force: the friction it needs on the face
    margins = _step_margins(q, T, j, ff, tr)
    return PreloadSolution(
        preload=M,
        wheel=pm.wheel,
        drives=tuple(drives),
        normal=tuple(float(v) for v in q[:3]),
        face_friction_needed=float(q[3]),
        margins=margins,
        flat_loads=tuple(float(v) for v in fl),
        drive_rule=rule_used,
        mass_model=mass_model,
        ground_friction=tr,
        face_friction=ff,
        weight=W,
        step_height=pm.step_height,
        direction=direction,
    )


@dataclass(frozen=True)
class _FirstPhase:
    """The first pressed wheel's affine map ``q = c + G x``, ``x = (M_k0, F_i1, F_i2)``,
    and the flat-ground map, as numpy arrays and as Python floats (the scalar path)."""

    pm: object  # rbtools._phase_maps.PhaseMap
    fm: object  # rbtools._phase_maps.FlatMap
    j: int
    i1: int
    i2: int
    G: np.ndarray
    Gl: tuple
    cl: tuple
    fcl: tuple
    fsl: tuple


@functools.lru_cache(maxsize=4096)
def _first_phase(geometry, wl, wheel, H, direction) -> _FirstPhase:
    pm = phase_map(geometry, wl, wheel, H, direction)
    fm = flat_map(geometry, wl)
    i1, i2 = pm.drivers
    G = pm.J[:, [0, 1 + i1, 1 + i2]]
    G.setflags(write=False)
    return _FirstPhase(
        pm, fm, WHEELS.index(wheel), i1, i2, G,
        tuple(tuple(row) for row in G.tolist()), tuple(pm.c.tolist()),
        tuple(fm.c.tolist()), tuple(fm.s.tolist()),
    )  # fmt: skip


_TRACTIONS: dict = {}


def _traction(friction) -> Traction:
    """:func:`as_traction`, with the Traction of a plain float coefficient kept (it is
    immutable): its validation costs more than the rest of a scalar solve."""
    if type(friction) is float and friction != 0.0:
        tr = _TRACTIONS.get(friction)
        if tr is None:
            tr = as_traction(friction)
            if len(_TRACTIONS) < 4096:
                _TRACTIONS[friction] = tr
        return tr
    return as_traction(friction)


def _solve(
    rover, friction, face_friction, drive_rule, mass_model, weight, step_height, direction, signed
):
    if drive_rule not in DRIVE_RULES:
        _check_choice("drive_rule", drive_rule, DRIVE_RULES)
    if direction not in ORDER:
        _check_choice("direction", direction, tuple(ORDER))
    tr = _traction(friction)
    ff = tr.friction if face_friction is None else _coefficient("face_friction", face_friction)
    wl = scaled_loads(loads(rover, mass_model), weight)
    H = rover.r if step_height is None else float(step_height)
    wheel = ORDER[direction][0]
    ph = _first_phase(rover.geometry, wl, wheel, H, direction)
    pm, fm = ph.pm, ph.fm
    j, i1, i2 = ph.j, ph.i1, ph.i2
    # q = c + G x with x = (M, F_i1, F_i2), in Python floats
    G, c = ph.Gl, ph.cl
    cA = tr.cohesion * tr.contact_area
    fg = tr.friction
    Gj, G3 = G[j], G[3]
    face_row = (ff * Gj[0] - G3[0], ff * Gj[1] - G3[1], ff * Gj[2] - G3[2])
    face_rhs = -(ff * c[j] - c[3])  # margin of Eq. 10: ff * push - t
    e1, e2 = (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
    rear, middle = (i1, i2) if direction == "rocker_forward" else (i2, i1)

    def limit_row(i, e):  # F_i - (cA + fg N_i) = 0
        g = G[i]
        return (e[0] - fg * g[0], e[1] - fg * g[1], e[2] - fg * g[2]), cA + fg * c[i]

    def static_row(i, e):  # F_i - (cA + fg R_i^flat(M)) = 0
        return (e[0] - fg * ph.fsl[i], e[1], e[2]), cA + fg * ph.fcl[i]

    def idle_row(e):
        return e, 0.0

    if drive_rule == "best":
        x = _best(
            ph.G, pm.c, np.array(face_row), face_rhs, fm, fg, cA, (i1, i2), wheel, signed
        ).tolist()
    else:
        # (the two drive equations, the wheel that must stay within its limit or None)
        if drive_rule == "grip_limit":
            candidates = [((limit_row(i1, e1), limit_row(i2, e2)), None)]
        elif drive_rule == "static_limit":
            candidates = [((static_row(i1, e1), static_row(i2, e2)), None)]
        elif drive_rule == "equal":
            eq = ((0.0, 1.0, -1.0), 0.0)
            candidates = [((eq, limit_row(i1, e1)), i2), ((eq, limit_row(i2, e2)), i1)]
        else:
            drv = rear if drive_rule == "rear_only" else middle
            e_drv, e_idle = (e1, e2) if drv == i1 else (e2, e1)
            candidates = [((limit_row(drv, e_drv), idle_row(e_idle)), None)]
        x = None
        for rows, other in candidates:
            (r1, b1), (r2, b2) = rows
            A = (face_row, r1, r2)
            b = (face_rhs, b1, b2)

            def within(xc, other=other):  # equal drives: the other wheel within its limit
                if other is None:
                    return True
                g = G[other]
                n = c[other] + (g[0] * xc[0] + g[1] * xc[1] + g[2] * xc[2])
                return cA + fg * n - xc[1] >= -_TOL

            B = ((r1[1], r1[2]), (r2[1], r2[2]))
            if not signed:  # no preload needed if the rule's drives at M_k0 = 0 suffice
                det_b, F0 = _gauss(B, (b1, b2))
                if abs(det_b) > 1e-14:
                    x0 = [0.0, F0[0], F0[1]]
                    margin0 = face_row[0] * 0.0 + face_row[1] * F0[0] + face_row[2] * F0[1]
                    if margin0 - face_rhs >= 0 and within(x0):
                        x = x0
                        break
            xc = _solve3(A, b)
            if xc is None or not within(xc):
                continue
            # the drives as functions of M along the rule: more preload must help the face
            slope = _margin_slope(A)
            if slope is None or slope <= 0:
                raise ValueError(
                    f"drive_rule={drive_rule!r}: more preload does not relieve wheel {wheel} "
                    f"(Eq. 10 margin slope {0.0 if slope is None else slope:.4g} N per N*m "
                    "<= 0), so no minimum preload exists"
                )
            x = xc
            break
        if x is None:
            raise ValueError(
                f"drive_rule={drive_rule!r}: Eq. 10 cannot be made an equality by the preload "
                f"for wheel {wheel} (singular system, or the other wheel's grip fails first)"
            )
    if not signed and x[0] < 0:  # round-off of the LP vertex at the bound M_k0 >= 0
        x = [0.0, x[1], x[2]]
    M = float(x[0])
    q = [ci + (g[0] * x[0] + g[1] * x[1] + g[2] * x[2]) for ci, g in zip(c, G)]
    fl = [a + s * M for a, s in zip(ph.fcl, ph.fsl)]
    _validate(M, x, q, fl, (i1, i2), j, wheel, drive_rule, cA, fg)
    return M, x, q, fl, (tr, ff, pm, float(wl[0] + 3 * wl[1]))


def _gauss(A, b):
    """``(det A, x)`` of ``A x = b`` for a small dense system (tuples of floats), by
    Gaussian elimination with partial pivoting (as LAPACK's ``getrf``/``getrs``, so the
    determinant is the product of the pivots like ``numpy.linalg.det``); ``x`` is None
    when a pivot is zero or not finite."""
    n = len(b)
    M = [list(row) + [bi] for row, bi in zip(A, b)]
    det = 1.0
    for k in range(n):
        p = max(range(k, n), key=lambda i: abs(M[i][k]))
        if p != k:
            M[k], M[p] = M[p], M[k]
            det = -det
        piv = M[k][k]
        det *= piv
        if piv == 0.0 or not math.isfinite(piv):
            return (det if math.isfinite(det) else math.nan), None
        rk = M[k]
        for i in range(k + 1, n):
            ri = M[i]
            f = ri[k] / piv
            if f != 0.0:
                for m in range(k + 1, n + 1):
                    ri[m] -= f * rk[m]
    x = [0.0] * n
    for k in range(n - 1, -1, -1):
        rk = M[k]
        s = rk[n]
        for m in range(k + 1, n):
            s -= rk[m] * x[m]
        x[k] = s / rk[k]
    return det, x


def _solve3(A, b):
    det, x = _gauss(A, b)
    amax = max(abs(v) for row in A for v in row)
    if x is None or not math.isfinite(det) or abs(det) < 1e-12 * max(1.0, amax**3):
        return None
    return x


def _margin_slope(A) -> float | None:
    """d(face margin)/dM along the two drive equations (rows 1, 2 of A): solve them with
    M = 1 and zero right-hand side, then evaluate row 0."""
    B = ((A[1][1], A[1][2]), (A[2][1], A[2][2]))
    det, dF = _gauss(B, (-A[1][0], -A[2][0]))
    if dF is None or abs(det) < 1e-14:
        return None
    return float(A[0][0] + (A[0][1] * dF[0] + A[0][2] * dF[1]))


def _validate(M, x, q, fl, drivers, j, wheel, rule, cA, fg) -> None:
    W = WHEELS
    where = f"the preload needed (M_k0 = {1000 * M:.4g} N*mm, drive_rule={rule!r})"
    never = "under this drive rule no preload makes the step climbable"
    for i in range(3):
        if fl[i] <= 0:
            raise ValueError(
                f"{where} lifts wheel {W[i]} off flat ground before the step "
                f"(R_{W[i]}Z = {fl[i]:.4g} N <= 0): {never}"
            )
    for k, i in enumerate(drivers):
        if x[1 + k] < -_TOL:
            raise ValueError(
                f"{where} needs a negative drive F_{W[i]} = {x[1 + k]:.4g} N on the ground: {never}"
            )
        if q[i] < -_TOL:
            raise ValueError(
                f"{where} unloads wheel {W[i]} in the pressed pose (N_{W[i]} = {q[i]:.4g} N "
                f"< 0): {never}"
            )
        if x[1 + k] > cA + fg * q[i] + _TOL:
            raise ValueError(
                f"{where}: wheel {W[i]} slips first, its drive F_{W[i]} = {x[1 + k]:.4g} N "
                f"exceeds its grip limit {cA + fg * q[i]:.4g} N in the pressed pose (Eq. 11): "
                f"{never}"
            )
    if q[j] <= 0:
        raise ValueError(f"{where}: wheel {wheel} is not pressed against the face (push <= 0)")
    if q[3] < -_TOL:
        raise ValueError(f"{where}: the face would have to pull wheel {wheel} down ({q[3]:.4g} N)")


@functools.cache
def _triples(n: int) -> np.ndarray:
    """All ``combinations(range(n), 3)`` as an (m, 3) index array."""
    return np.array(list(itertools.combinations(range(n), 3)), dtype=np.intp).reshape(-1, 3)


def _best(G, c, face_row, face_rhs, fm, fg, cA, drivers, wheel, signed):
    """min M s.t. face margin >= 0, 0 <= F_i <= cA + fg N_i, N >= 0, flat loads > 0:
    a 3-variable LP solved exactly by enumerating its vertices."""
    rows, rhs = [face_row], [face_rhs]  # row . x >= rhs
    for k, i in enumerate(drivers):
        e = np.zeros(3)
        e[1 + k] = 1.0
        rows += [fg * G[i] - e, e, G[i]]
        rhs += [-(cA + fg * c[i]), 0.0, -c[i]]
    rows.append(G[WHEELS.index(wheel)])
    rhs.append(-c[WHEELS.index(wheel)])
    for i in range(3):
        rows.append(np.array([fm.s[i], 0.0, 0.0]))
        rhs.append(-fm.c[i])
    if not signed:
        rows.append(np.array([1.0, 0.0, 0.0]))
        rhs.append(0.0)
    R, h = np.array(rows), np.array(rhs)
    # every vertex at once (the same LAPACK calls per 3x3 system as one at a time);
    # among the feasible ones the first of least M, in the order of the combinations
    tri = _triples(len(R))
    A = R[tri]
    with np.errstate(all="ignore"):
        det = np.linalg.det(A)
    scale = np.maximum(1.0, np.abs(A).max(axis=(1, 2)) ** 3)
    ok = np.isfinite(det) & ~(np.abs(det) < 1e-12 * scale)
    best = None
    if ok.any():
        X = np.linalg.solve(A[ok], h[tri[ok]][:, :, None])[:, :, 0]
        X = X[~np.any(X @ R.T - h < -1e-9, axis=1)]
        if len(X):
            best = X[int(np.argmin(X[:, 0]))]
    if best is None:
        raise ValueError(
            f"drive_rule='best': no preload and drives 0 <= F_i <= T_max satisfy Eq. 10 for "
            f"wheel {wheel} with every wheel loaded"
        )
    return best


# -- the preload that maximises the grip margins of a whole climb -----------------------
DriveSplit = Literal["free", "equal"]


@dataclass(frozen=True)
class PreloadOptimum:
    """Result of :func:`optimise_preload`.

    Attributes
    ----------
    preload : float
        Optimal spring preload ``M_k0`` (N*m).
    min_margin : float
        The smallest grip margin over all phases (N): the objective.
    margins : dict
        ``{"A pressed": {"A grip": ..., "A loaded": ..., ...}, "B pressed": ..., ...}``,
        the margins (N) of every phase as in :class:`rbtools.StepContact`.
    drives : dict
        Phase -> (F_A, F_B, F_C), the optimal drives (N; the pressed wheel's entry 0).
        Where several drives give the same smallest margin the solver's choice is returned.
    spring_moments : dict
        Phase -> spring moment ``M_k0 + k (psi - psi0)`` in that pose (N*m).
    flat_loads : (R_A, R_B, R_C)
        Vertical reactions on flat ground with the optimal preload (N).
    disparity : float
        ``max_i |R_i - W/3| / (W/3)`` on flat ground.
    active : tuple of str
        The constraints that hold as equalities at the optimum (grip conditions equal to
        the smallest margin, unloaded wheels, the disparity bound, preload bounds, ...).
    binding : str
        The smallest margin's name, e.g. ``"A pressed: A grip"``.
    feasible : bool
        ``min_margin >= 0``: with this preload every phase can be started.
    status : str
        The solver's return status.
    solver : str
    """

    preload: float
    min_margin: float
    margins: dict
    drives: dict
    spring_moments: dict
    flat_loads: tuple[float, float, float]
    disparity: float
    active: tuple[str, ...]
    binding: str
    feasible: bool
    status: str
    solver: str

    @property
    def preload_nmm(self) -> float:
        """The preload in N*mm."""
        return 1000.0 * self.preload


@dataclass(frozen=True)
class _LPStructure:
    """Variables, constraint rows and sparsity of the :func:`optimise_preload` LP for one
    drive split (the same for every rover, friction and bound)."""

    free: bool
    nx: int
    ng: int
    drive_cols: tuple  # per phase, the x column of each of the two drivers' drives
    sparsity: ca.Sparsity
    rows: np.ndarray  # nonzeros of the sparsity (column-major), row and column indices
    cols: np.ndarray
    cost: np.ndarray  # linear objective: -t

    def names_x(self, order) -> list[str]:
        names = ["preload", "t"]
        for wheel in order:
            drivers = [w for w in WHEELS if w != wheel]
            if self.free:
                names += [f"{wheel} pressed: F_{w}" for w in drivers]
            else:
                names.append(f"{wheel} pressed: F (both)")
        return names

    def names_g(self, order) -> list[str]:
        names = []
        for wheel in order:
            label = f"{wheel} pressed"
            names += [f"{label}: {wheel} grip", f"{label}: {wheel} grip (downward)"]
            names += [f"{label}: {w} grip" for w in WHEELS if w != wheel]
            names += [f"{label}: {w} loaded" for w in WHEELS]
        return names + [f"flat: R_{w} disparity" for w in WHEELS]


@functools.cache
def _lp_structure(free: bool) -> _LPStructure:
    per = 2 if free else 1
    nx = 2 + 3 * per
    drive_cols = tuple((2 + 2 * p, 3 + 2 * p) if free else (2 + p, 2 + p) for p in range(3))
    mask = np.zeros((3 * 7 + 3, nx), dtype=bool)
    for p in range(3):
        r = 7 * p
        mask[r : r + 4, [0, 1, *drive_cols[p]]] = True  # the grip rows (with t)
        mask[r + 4 : r + 7, [0, *drive_cols[p]]] = True  # the loaded rows
    mask[21:, 0] = True  # flat-ground loads: the preload only
    rows, cols = np.nonzero(mask.T)[::-1]  # column-major, as CasADi stores nonzeros
    sp = ca.Sparsity.triplet(mask.shape[0], nx, rows.tolist(), cols.tolist())
    r2, c2 = sp.get_triplet()
    if list(r2) != rows.tolist() or list(c2) != cols.tolist():  # pragma: no cover
        raise RuntimeError("unexpected nonzero order of the LP sparsity")
    cost = np.zeros(nx)
    cost[1] = -1.0
    return _LPStructure(free, nx, mask.shape[0], drive_cols, sp, rows, cols, cost)


_lp_solvers = threading.local()


def _lp_solver(solver: str, free: bool) -> ca.Function:
    """A CasADi LP solver (``conic``, the ``qpsol`` plugins) for the
    :func:`optimise_preload` structure, the problem data passed as inputs.

    HiGHS is built once per thread and reused (each call passes the whole model, which
    resets its basis: the answer does not depend on earlier calls; tested).  qpOASES
    hot-starts from its previous solution when reused, which would make a degenerate
    optimum depend on the call history, so it is built afresh (about 12 us)."""
    cache = getattr(_lp_solvers, "cache", None)
    if cache is None:
        cache = _lp_solvers.cache = {}
    S = cache.get((solver, free))
    if S is None:
        st = _lp_structure(free)
        opts = {"highs": {"output_flag": False}} if solver == "highs" else {"printLevel": "none"}
        opts["error_on_fail"] = False
        S = ca.conic(
            "optimise_preload", solver, {"h": ca.Sparsity(st.nx, st.nx), "a": st.sparsity}, opts
        )
        if solver == "highs":
            cache[(solver, free)] = S
    return S


def optimise_preload(
    rover: Rover,
    friction: float | Traction,
    *,
    face_friction: float | None = None,
    mass_model: MassModel = "wheels",
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
    max_disparity: float = 1.0,
    drive_split: DriveSplit = "free",
    preload_bounds: tuple[float, float] = (0.0, math.inf),
    max_drive: float = math.inf,
    allow_infeasible: bool = False,
    solver: str = "highs",
) -> PreloadOptimum:
    """The spring preload (and drives) that maximise the smallest grip margin over the
    three phases of a step climb (first, middle and last wheel pressed against the face),
    with a bound on the load disparity on flat ground.

    A linear programme, assembled from the exact affine maps of the generated
    ``pressed_A|B|C`` functions (their CasADi Jacobians, cached per pose) and solved by
    CasADi's LP/QP interface (``casadi.conic``, the ``qpsol`` plugins), the solver built
    once per problem structure with the data passed as inputs.  In each phase the spring
    moment is ``M_k0 + k (psi - psi0)`` with the phase's ``psi`` and the rover's stiffness
    ``rover.spring_k`` (the rover's own preload is ignored: it is the unknown).

    Parameters
    ----------
    rover : Rover
        Geometry, masses and spring stiffness (``spring_one_sided`` is not supported: the
        problem would no longer be linear).
    friction : float or Traction
        Wheel-ground traction (Eq. 9).
    face_friction : float, optional
        Friction coefficient of the pressed wheel on the face; default the ground's f.
    mass_model : "wheels" (default) or "body"
    step_height : float, optional
        Step height (m), default ``rover.r``.
    direction : "bogie_forward" (default) or "rocker_forward"
    max_disparity : float
        Bound on ``max_i |R_i - W/3| / (W/3)`` on flat ground with the preload (the paper:
        too much preload spoils the balance of the loads); 1.0 (default) only keeps every
        wheel loaded.
    drive_split : "free" (default) or "equal"
        Whether the two wheels on the ground may share the drive freely in each phase, or
        must drive equally.
    preload_bounds : (lower, upper)
        Bounds on ``M_k0`` (N*m), default ``(0, inf)``.
    max_drive : float
        Upper bound on each drive (N), e.g. the motor torque over r; default none.
    allow_infeasible : bool
        If False (default) raise when even the best preload leaves a grip margin < 0;
        if True return that best (``feasible`` False).
    solver : str
        A CasADi ``qpsol`` plugin for LPs: "highs" (default) or "qpoases".

    Raises
    ------
    ValueError
        for bad input, a step the suspension cannot reach, a solver failure, or (unless
        ``allow_infeasible``) when no preload within the bounds makes every phase
        climbable, naming the binding condition.
    """
    _check_choice("direction", direction, tuple(ORDER))
    _check_choice("drive_split", drive_split, ("free", "equal"))
    _check_choice("solver", solver, ("highs", "qpoases"))
    if rover.spring_one_sided:
        raise ValueError("optimise_preload needs spring_one_sided=False (a linear spring)")
    tr = as_traction(friction)
    ff = tr.friction if face_friction is None else _coefficient("face_friction", face_friction)
    md = float(max_disparity)
    if not md >= 0:
        raise ValueError(f"max_disparity must be >= 0, got {max_disparity!r}")
    lo, hi = (float(v) for v in preload_bounds)
    if math.isnan(lo) or math.isnan(hi) or lo > hi:
        raise ValueError(f"preload_bounds must be (lower, upper) with lower <= upper, got {lo, hi}")
    if not float(max_drive) > 0:
        raise ValueError(f"max_drive must be > 0 N, got {max_drive!r}")
    H = rover.r if step_height is None else float(step_height)
    wl = loads(rover, mass_model)
    W = wl[0] + 3 * wl[1]
    fm = flat_map(rover.geometry, wl)
    cA, fg, k = tr.cohesion * tr.contact_area, tr.friction, rover.spring_k
    sign = 1.0 if direction == "bogie_forward" else -1.0
    free = drive_split == "free"

    # The LP  max t  s.t.  lbg <= A x + a0 <= ubg,  lbx <= x <= ubx  over
    # x = (M0, t, the drives of each phase), assembled from the exact affine phase maps
    # (q = c + J (M_k, F_A, F_B, F_C), M_k = M0 + k (psi - psi0)); the constraint rows and
    # their order are those of the formulation on CasADi symbols (see _lp_structure)
    st = _lp_structure(free)
    nx, ng = st.nx, st.ng
    A = np.zeros((ng, nx))
    a0 = np.zeros(ng)
    phases = []
    r = 0
    for p, wheel in enumerate(ORDER[direction]):
        label = f"{wheel} pressed"
        pm = phase_map(rover.geometry, wl, wheel, H, direction)
        j = WHEELS.index(wheel)
        drivers = [i for i in range(3) if i != j]
        cols = st.drive_cols[p]  # the x column of each driver's drive
        dM = k * (pm.psi - fm.psi0)
        # q as an affine function of x: constant qc (4,), coefficients Q (4, nx)
        Q = np.zeros((4, nx))
        Q[:, 0] = pm.J[:, 0]
        for i, col in zip(drivers, cols):
            Q[:, col] += pm.J[:, 1 + i]
        qc = pm.c + pm.J[:, 0] * dM
        Tc, TQ = sign * qc[3], sign * Q[3]  # the generated T_pressed (raw sign)
        # ff N_j -/+ T_p - t >= 0
        A[r], a0[r] = ff * Q[j] - TQ, ff * qc[j] - Tc
        A[r + 1], a0[r + 1] = ff * Q[j] + TQ, ff * qc[j] + Tc
        A[r : r + 2, 1] -= 1.0
        r += 2
        for i, col in zip(drivers, cols):  # cA + fg N_i - F_i - t >= 0
            A[r], a0[r] = fg * Q[i], cA + fg * qc[i]
            A[r, col] -= 1.0
            A[r, 1] -= 1.0
            r += 1
        for i in range(3):  # N_i >= 0
            A[r], a0[r] = Q[i], qc[i]
            r += 1
        phases.append((label, j, drivers, cols, pm, Q, qc))
    A[r:, 0] = fm.s
    a0[r:] = fm.c
    lbg = np.concatenate([np.zeros(ng - 3), np.full(3, W / 3 * (1 - md))])
    ubg = np.concatenate([np.full(ng - 3, math.inf), np.full(3, W / 3 * (1 + md))])
    lbx = np.concatenate([[lo, -math.inf], np.zeros(nx - 2)])
    ubx = np.concatenate([[hi, math.inf], np.full(nx - 2, float(max_drive))])
    S = _lp_solver(solver, free)
    sol = S(
        g=st.cost,
        a=ca.DM(st.sparsity, A[st.rows, st.cols]),
        lba=lbg - a0,
        uba=ubg - a0,
        lbx=lbx,
        ubx=ubx,
    )
    stats = S.stats()
    status = str(stats.get("return_status", ""))
    if not stats.get("success", False):
        raise ValueError(
            f"optimise_preload: the LP solver {solver!r} failed ({status}); check the "
            "bounds (preload_bounds, max_disparity) for consistency"
        )
    xv = np.asarray(sol["x"], dtype=float).ravel()
    gv = A @ xv + a0
    M = float(xv[0])
    tv = float(xv[1])
    # margins and drives per phase, evaluated at the solution
    margins, drives, moments = {}, {}, {}
    for label, j, drivers, cols, pm, Q, qc in phases:
        q = qc + Q @ xv
        q[3] *= sign
        d = [0.0, 0.0, 0.0]
        for i, col in zip(drivers, cols):
            d[i] = float(xv[col])
        T = list(d)
        T[j] = q[3]
        margins[label] = _step_margins(q, T, j, ff, tr)
        drives[label] = tuple(d)
        moments[label] = float(M + k * (pm.psi - fm.psi0))
    names_x = st.names_x(ORDER[direction])
    names_g = st.names_g(ORDER[direction])
    grips = {f"{p}: {n}": v for p, m in margins.items() for n, v in m.items() if "grip" in n}
    binding = min(grips, key=grips.get)
    # active constraints: equalities at the optimum
    tol = 1e-7
    active = []
    for name, val, lb, ub in zip(names_g, gv, lbg, ubg):
        at_lb = math.isfinite(lb) and abs(val - lb) <= tol * (1 + abs(lb))
        at_ub = math.isfinite(ub) and abs(val - ub) <= tol * (1 + abs(ub))
        if at_lb or at_ub:
            active.append(name if "disparity" not in name else f"{name} {'<=' if at_ub else '>='}")
    for name, val, lb, ub in zip(names_x, xv, lbx, ubx):
        if name == "t":
            continue
        if abs(val - lb) <= tol * (1 + abs(lb)):
            active.append(f"{name} >= {lb:g}")
        elif math.isfinite(ub) and abs(val - ub) <= tol * (1 + abs(ub)):
            active.append(f"{name} <= {ub:g}")
    fl = tuple(float(v) for v in fm.c + fm.s * M)
    disparity = max(abs(r - W / 3) for r in fl) / (W / 3)
    feasible = tv >= -1e-9
    if not feasible and not allow_infeasible:
        raise ValueError(
            f"no preload in [{lo:g}, {hi:g}] N*m with max_disparity = {md:g} makes every phase "
            f"climbable: the best leaves {binding} at {grips[binding]:.4g} N < 0 "
            f"(M_k0 = {1000 * M:.4g} N*mm)"
        )
    return PreloadOptimum(
        preload=M,
        min_margin=tv,
        margins=margins,
        drives=drives,
        spring_moments=moments,
        flat_loads=fl,
        disparity=disparity,
        active=tuple(active),
        binding=binding,
        feasible=feasible,
        status=status,
        solver=solver,
    )
