"""The spring preload that maximises the grip margins of a whole climb (paper Section 6):
a linear programme over the three phases of a step (first, middle and last wheel
pressed against the face), with a bound on the load disparity on flat ground.

Each phase's forces are the exact affine maps of the step-phase engine
(:mod:`rbtools.step.phase`), so the problem is an LP in the preload, the smallest margin
and the drives, solved by CasADi's LP/QP interface; the minimum preload of the first
phase alone is :mod:`rbtools.step.preload`.
"""

from __future__ import annotations

import functools
import math
import threading
from dataclasses import dataclass
from typing import Literal

import casadi as ca
import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel, check_choice
from rbtools.pose import WHEELS
from rbtools.rover import Rover
from rbtools.statics import loads
from rbtools.step.phase import Direction, Phase, grip_margins, grip_rows, step_phase
from rbtools.step.preload_rows import flat_loads_map
from rbtools.traction import Traction, as_traction, friction_coefficient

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
        the margins (N) of every phase as in :class:`rbtools.step.contact.StepContact`.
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
    assumptions : Assumptions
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
    assumptions: Assumptions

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


def check_lp_options(max_disparity, preload_bounds, max_drive, drive_split, solver):
    """The options of the preload LP (:func:`optimise_preload` and the whole rover's),
    checked: ``(max_disparity, (lower, upper))`` as floats, or ValueError naming the
    option and its limit."""
    check_choice("drive_split", drive_split, ("free", "equal"))
    check_choice("solver", solver, ("highs", "qpoases"))
    md = float(max_disparity)
    if not md >= 0:
        raise ValueError(f"max_disparity must be >= 0, got {max_disparity!r}")
    lo, hi = (float(v) for v in preload_bounds)
    if math.isnan(lo) or math.isnan(hi) or lo > hi:
        raise ValueError(f"preload_bounds must be (lower, upper) with lower <= upper, got {lo, hi}")
    if not float(max_drive) > 0:
        raise ValueError(f"max_drive must be > 0 N, got {max_drive!r}")
    return md, (lo, hi)


def optimise_preload(
    rover: Rover,
    friction: float | Traction,
    *,
    face_friction: float | None = None,
    mass_model: MassModel = asm.MASS_MODEL,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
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
    d = Direction.of(direction)
    md, (lo, hi) = check_lp_options(max_disparity, preload_bounds, max_drive, drive_split, solver)
    if rover.spring_one_sided:
        raise ValueError("optimise_preload needs spring_one_sided=False (a linear spring)")
    tr = as_traction(friction)
    ff = (
        tr.friction
        if face_friction is None
        else friction_coefficient("face_friction", face_friction)
    )
    wl = loads(rover, mass_model)
    fc, fs = flat_loads_map(rover, wl)
    phases = []
    for wheel in d.order:
        ph = step_phase(rover, wheel, step_height, d, mass_model, 0.0)
        ph.raise_invalid()
        phases.append(ph)
    return optimise_preload_of_phases(
        phases,
        fc,
        fs,
        wl[0] + 3 * wl[1],
        tr,
        ff,
        md,
        drive_split,
        (lo, hi),
        max_drive,
        allow_infeasible,
        solver,
        rover.spring_k,
    )


@dataclass(frozen=True)
class _Grip:
    """The traction of the grip rows: the ground's friction coefficient (Eq. 9), the
    face's (Eq. 10) and the cohesion force ``cohesion * contact_area`` (N)."""

    friction: float
    face_friction: float
    cohesion: float


@dataclass(frozen=True)
class _PhaseForm:
    """One phase of the LP: the pressed wheel's contact forces as affine forms of the
    LP's variables ``x = (M_k0, t, the drives)``.

    Attributes
    ----------
    label : str
        ``"<wheel> pressed"``.
    phase : Phase
    cols : tuple of int
        The column of ``x`` of each driver's drive (:attr:`Phase.drivers`' order).
    Qf : (4, 1 + nx) array
        ``q = (N_A, N_B, N_C, T_pressed) = Qf[:, 0] + Qf[:, 1:] @ x`` (N).
    dM : float
        The spring's part in the phase's pose, ``k (psi - psi0)`` (N*m).
    """

    label: str
    phase: Phase
    cols: tuple
    Qf: np.ndarray
    dM: float


@dataclass(frozen=True)
class _PreloadLP:
    """The LP ``max t  s.t.  lbg <= A x + a0 <= ubg,  lbx <= x <= ubx`` (N, the preload
    in N*m) and the scales it is solved in: ``scale`` of each variable (N; ``F_s r`` for
    the preload) and the force scale ``Fs`` (N, the weight)."""

    A: np.ndarray
    a0: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    scale: np.ndarray
    Fs: float


def _phase_form(ph: Phase, cols: tuple, nx: int) -> _PhaseForm:
    """The affine forms of the forces of phase ``ph`` (one row, linear spring, preload
    0), from its exact affine map ``q = q0 + J (M_k, F_A, F_B, F_C)`` with
    ``M_k = M_k0 + dM``."""
    J = ph.J[0]
    dM = float(ph.spring_moment[0])  # linear spring, preload 0: k (psi - psi0)
    # q as an affine form over x: column 0 the constant, then x's columns
    Qf = np.zeros((4, 1 + nx))
    Qf[:, 0] = ph.q0[0] + J[:, 0] * dM
    Qf[:, 1] = J[:, 0]
    for i, col in zip(ph.drivers, cols):
        Qf[:, 1 + col] += J[:, 1 + i]
    return _PhaseForm(f"{ph.wheel} pressed", ph, cols, Qf, dM)


def _phase_rows(form: _PhaseForm, grip: _Grip, nx: int) -> np.ndarray:
    """(7, 1 + nx) the LP's rows of one phase as affine forms over ``x``: the face grip
    both ways and the drivers' grip (F >= 0 bounds the other side), each minus ``t``,
    then every wheel loaded (:func:`rbtools.step.phase.grip_rows`)."""
    j, drivers = form.phase.j, form.phase.drivers
    Nf = form.Qf[None, :3]
    Tf = np.zeros((1, 3, 1 + nx))
    for i, col in zip(drivers, form.cols):
        Tf[0, i, 1 + col] = 1.0
    Tf[0, j] = form.Qf[3]
    g = grip_rows(Nf, Tf, j, grip.friction, grip.face_friction, grip.cohesion)[0]  # (9, 1 + nx)
    sel = [3 * j, 3 * j + 1, *(3 * i for i in drivers), 2, 5, 8]
    block = g[sel]
    block[:4, 2] -= 1.0
    return block


def _constraint_rows(phases_in: list, st: _LPStructure, grip: _Grip, fc, fs):
    """``(A, a0, forms)``: the LP's rows ``A x + a0`` (N), seven per phase
    (:func:`_phase_rows`) then the flat-ground loads ``fc + fs M_k0``, and each phase's
    :class:`_PhaseForm`."""
    A = np.zeros((st.ng, st.nx))
    a0 = np.zeros(st.ng)
    forms = []
    r = 0
    for p, ph in enumerate(phases_in):
        form = _phase_form(ph, st.drive_cols[p], st.nx)
        block = _phase_rows(form, grip, st.nx)
        a0[r : r + 7], A[r : r + 7] = block[:, 0], block[:, 1:]
        r += 7
        forms.append(form)
    A[r:, 0] = fs
    a0[r:] = fc
    return A, a0, forms


def _lp_bounds(st: _LPStructure, W: float, md: float, bounds, max_drive: float) -> tuple:
    """``(lbg, ubg, lbx, ubx)`` of the LP: every grip row >= t and every wheel loaded,
    the flat-ground loads within ``W / 3 (1 +- md)`` (N); the preload within ``bounds``
    (N*m), ``t`` free, the drives within ``[0, max_drive]`` (N)."""
    nx, ng = st.nx, st.ng
    lo, hi = bounds
    lbg = np.concatenate([np.zeros(ng - 3), np.full(3, W / 3 * (1 - md))])
    ubg = np.concatenate([np.full(ng - 3, math.inf), np.full(3, W / 3 * (1 + md))])
    lbx = np.concatenate([[lo, -math.inf], np.zeros(nx - 2)])
    ubx = np.concatenate([[hi, math.inf], np.full(nx - 2, float(max_drive))])
    return lbg, ubg, lbx, ubx


def _lp_scales(W: float, r: float, nx: int) -> tuple[np.ndarray, float]:
    """``(scale, Fs)``: the rover's scales the LP is solved in (forces over the weight
    ``W``, N; the preload over ``W r``, N*m), so that the solver's tolerances are
    relative to the rover whatever its units or size."""
    Fs = W if W > 0 else 1.0
    scale = np.full(nx, Fs)
    scale[0] = Fs * float(r)
    return scale, Fs


def _solve_lp(lp: _PreloadLP, st: _LPStructure, solver: str) -> tuple[np.ndarray, str]:
    """``(x, status)``: the LP solved in its scales by ``solver``, ``x`` in SI;
    ValueError where the solver fails."""
    As = lp.A * lp.scale[None, :] / lp.Fs
    S = _lp_solver(solver, st.free)
    sol = S(
        g=st.cost,
        a=ca.DM(st.sparsity, As[st.rows, st.cols]),
        lba=(lp.lbg - lp.a0) / lp.Fs,
        uba=(lp.ubg - lp.a0) / lp.Fs,
        lbx=lp.lbx / lp.scale,
        ubx=lp.ubx / lp.scale,
    )
    stats = S.stats()
    status = str(stats.get("return_status", ""))
    if not stats.get("success", False):
        raise ValueError(
            f"optimise_preload: the LP solver {solver!r} failed ({status}); check the "
            "bounds (preload_bounds, max_disparity) for consistency"
        )
    return np.asarray(sol["x"], dtype=float).ravel() * lp.scale, status


def _phase_results(forms: list, xv: np.ndarray, grip: _Grip) -> tuple[dict, dict, dict]:
    """Per phase at the solution ``xv``: the grip margins (N), the drives ``(F_A, F_B,
    F_C)`` (N; the pressed wheel's 0) and the spring moment ``M_k0 + dM`` (N*m)."""
    M = float(xv[0])
    margins, drives, moments = {}, {}, {}
    for form in forms:
        ph = form.phase
        q = form.Qf[:, 0] + form.Qf[:, 1:] @ xv
        dr = np.zeros(3)
        for i, col in zip(ph.drivers, form.cols):
            dr[i] = xv[col]
        T = dr.copy()
        T[ph.j] = q[3]
        _, m = grip_margins(
            q[None, :3], T[None], ph.j, grip.friction, grip.face_friction, grip.cohesion
        )
        margins[form.label] = {n: float(v[0]) for n, v in m.items()}
        drives[form.label] = tuple(float(v) for v in dr)
        moments[form.label] = M + form.dM
    return margins, drives, moments


def _active(lp: _PreloadLP, names_g: list, gv: np.ndarray, names_x: list, xv) -> list:
    """The constraints and bounds that hold as equalities at the solution (rows ``gv``,
    variables ``xv``), to 1e-7 of the rover's scales; the disparity rows with their
    side, the bounds with their value."""
    tol = 1e-7
    active = []
    for name, val, lb, ub in zip(names_g, gv, lp.lbg, lp.ubg):
        at_lb = math.isfinite(lb) and abs(val - lb) <= tol * (lp.Fs + abs(lb))
        at_ub = math.isfinite(ub) and abs(val - ub) <= tol * (lp.Fs + abs(ub))
        if at_lb or at_ub:
            active.append(name if "disparity" not in name else f"{name} {'<=' if at_ub else '>='}")
    for name, val, lb, ub, sc in zip(names_x, xv, lp.lbx, lp.ubx, lp.scale):
        if name == "t":
            continue
        if abs(val - lb) <= tol * (sc + abs(lb)):
            active.append(f"{name} >= {lb:g}")
        elif math.isfinite(ub) and abs(val - ub) <= tol * (sc + abs(ub)):
            active.append(f"{name} <= {ub:g}")
    return active


def optimise_preload_of_phases(
    phases_in: list[Phase],
    fc,
    fs,
    W: float,
    tr: Traction,
    ff: float,
    md: float,
    drive_split: DriveSplit,
    preload_bounds: tuple[float, float],
    max_drive: float,
    allow_infeasible: bool,
    solver: str,
    spring_k: float,
) -> PreloadOptimum:
    """:func:`optimise_preload` on given phases (one row each, in the order the wheels
    meet the step, linear spring) with the flat-ground loads ``fc + fs M_k0`` (N) of
    their three wheels and the weight ``W`` (N) the disparity refers to (``W / 3`` each);
    the whole rover (:mod:`rbtools.full.step`) calls it with the pressed side's phases."""
    check_choice("drive_split", drive_split, ("free", "equal"))
    check_choice("solver", solver, ("highs", "qpoases"))
    d, mass_model = phases_in[0].direction, phases_in[0].mass_model
    lo, hi = preload_bounds
    grip = _Grip(tr.friction, ff, tr.cohesion * tr.contact_area)
    # The LP  max t  s.t.  lbg <= A x + a0 <= ubg,  lbx <= x <= ubx  over
    # x = (M0, t, the drives of each phase): the grip rows of rbtools.step.phase.grip_rows over
    # the exact affine phase maps (q = q0 + J (M_k, F_A, F_B, F_C), M_k = M0 + dM with
    # dM = k (psi - psi0) the spring's part in the phase's pose), minus t
    st = _lp_structure(drive_split == "free")
    A, a0, forms = _constraint_rows(phases_in, st, grip, fc, fs)
    lp = _PreloadLP(
        A,
        a0,
        *_lp_bounds(st, W, md, (lo, hi), max_drive),
        *_lp_scales(W, phases_in[0].rover.r, st.nx),
    )
    xv, status = _solve_lp(lp, st, solver)
    gv = lp.A @ xv + lp.a0
    M = float(xv[0])
    tv = float(xv[1])
    margins, drives, moments = _phase_results(forms, xv, grip)
    grips = {f"{p}: {n}": v for p, m in margins.items() for n, v in m.items() if "grip" in n}
    binding = min(grips, key=grips.get)
    active = _active(lp, st.names_g(d.order), gv, st.names_x(d.order), xv)
    fl = tuple(float(v) for v in fc + fs * M)
    disparity = max(abs(r - W / 3) for r in fl) / (W / 3)
    feasible = tv >= -1e-9 * lp.Fs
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
        assumptions=Assumptions(
            mass_model=mass_model,
            line="contact",
            direction=d.value,
            step_height=float(forms[0].phase.step_height[0]),
            friction=grip.friction,
            cohesion_force=grip.cohesion,
            face_friction=ff,
            weight=W,
            spring_k=spring_k,
            spring_one_sided=False,
        ),
    )
