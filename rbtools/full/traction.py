"""The least-friction contact forces of the whole rover (``derive/full.py``
``traction_equilibrium``, generated ``full_traction``): the indeterminate traction
and lateral forces, the 3-D counterpart of
:func:`rbtools.step.limits.traction_distribution`.

Each wheel's contact force is ``f_i = N_i n_i + T_i t_i + L_i y`` (normal, longitudinal
along the ground in the side's plane, lateral).  The balance ``A x = b``, ``x = (N, T,
L, tau)``, has ten rows (force and moment of the whole rover; each side's bogie about E
with its spring and each side about D with the differential's torque) and nineteen
unknowns: its solutions are ``x = x_p + Z y`` over the nine-dimensional null space
``Z`` of ``A`` (``x_p`` the forces parallel to gravity of
:func:`rbtools.full_static_reactions`, an exact solution).  The admissible set for a
friction coefficient ``mu`` is ``{y : N_i >= 0, ||(T_i, L_i)|| <= mu N_i}`` (the
friction cone; ``friction="pyramid"``: ``|T_i|, |L_i| <= mu N_i``), convex, growing
with ``mu``.  The least ``mu`` with a nonempty set is found by bisection on ``mu`` over
linear programmes (HiGHS through ``casadi.conic``) in which the cone is an outer
polygon, refined by a cut along each wheel's tangential force wherever the solution
leaves the exact cone (Kelley's cutting planes) until the polygon's bound and the
exact ratio of the distribution found agree to ``rtol``.  The pyramid needs no
refinement (its four faces are the cuts).

Units: SI (N, N*m, m, rad).
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rbtools.assumptions import Assumptions
from rbtools.full.model import FULL_WHEELS, FullPose, FullRover, full_pose, full_static_reactions
from rbtools.kernels.runtime import scalar

__all__ = ["FullTractionDistribution", "full_traction_distribution"]

_FRICTION_MODELS = ("cone", "pyramid")
#: the least normal load of the linear programmes, a fraction of the weight: a reported
#: distribution never has a negative normal force from the solver's tolerance
_N_FLOOR = 1e-10


@dataclass(frozen=True)
class FullTractionDistribution:
    """Contact forces of the whole rover that need the least friction.

    Attributes
    ----------
    normal, longitudinal, lateral : (6,)
        N_i (along the contact normal), T_i (along the ground in the side's plane,
        forward positive) and L_i (left positive) of (A_L, B_L, C_L, A_R, B_R, C_R), N.
    differential_torque : float
        The differential's torque on each rocker (N*m).
    forces : (6, 3)
        The contact forces in the rover frame (N).
    mu_min : float
        ``max_i ratio_i`` of this distribution (-): the least friction coefficient with
        which the rover holds the pose, within ``gap``.
    lower_bound : float
        A proven lower bound of the least friction (the outer polygon's, -).
    gap : float
        ``mu_min - lower_bound`` (-).
    ratio : (6,)
        ``sqrt(T_i^2 + L_i^2) / N_i`` (cone) or ``max(|T_i|, |L_i|) / N_i`` (pyramid) of
        each wheel (0 for an unloaded wheel).
    binding : tuple of str
        Wheels whose ratio is ``mu_min`` (within 1e-6 relative).
    friction_model : str
        "cone" or "pyramid".
    balance_matrix : (10, 19), balance_rhs : (10,)
        The balance ``A x = b``, ``x = (N, T, L, tau)`` in N and N*m (rows: force x, y, z
        and moment x, y, z of the whole rover about the frame's origin, left bogie about
        E, left side about D, right bogie, right side).  With ``N_i >= 0`` and the
        friction constraint they describe the admissible set.
    residual : (10,)
        ``A x - b`` of this distribution (N, N*m).
    gravity : (3,)
        Unit vector of gravity in the rover frame.
    spring_moment : (2,)
        The springs' moments of the left and right hinge E (N*m, Eq. 14).
    weight : float, N
    assumptions : Assumptions
    """

    normal: np.ndarray
    longitudinal: np.ndarray
    lateral: np.ndarray
    differential_torque: float
    forces: np.ndarray
    mu_min: float
    lower_bound: float
    gap: float
    ratio: np.ndarray
    binding: tuple[str, ...]
    friction_model: str
    balance_matrix: np.ndarray
    balance_rhs: np.ndarray
    residual: np.ndarray
    gravity: np.ndarray
    spring_moment: np.ndarray
    weight: float
    assumptions: Assumptions

    def admissible(self, mu: float) -> bool:
        """Whether the friction coefficient ``mu`` admits a distribution (every wheel
        pressed and within its friction): ``mu >= mu_min`` (this distribution; to
        1e-12, the rounding of the ratios).  The
        admissible sets grow with ``mu``, so a smaller ``mu`` is refused; one within
        ``gap`` below ``mu_min`` is refused although it may admit one."""
        if isinstance(mu, bool) or not isinstance(mu, (int, float)) or not math.isfinite(mu):
            raise ValueError(f"mu must be a finite friction coefficient, got {mu!r}")
        return mu >= self.mu_min * (1 - 1e-12)


def _ratios(N, T, L, model: str, tiny: float) -> np.ndarray:
    tang = np.hypot(T, L) if model == "cone" else np.maximum(np.abs(T), np.abs(L))
    out = np.zeros(6)
    for i in range(6):
        if N[i] > tiny:
            out[i] = tang[i] / N[i]
        elif tang[i] > tiny:
            out[i] = math.inf
    return out


class _Programme:
    """The feasibility LPs ``min s`` over ``(y, s)``: ``N_i(y) >= floor`` and, for each
    cut ``c = (cos t, sin t)`` of wheel i, ``c . (T_i, L_i)(y) - mu N_i(y) <= s``
    (``s >= -1``), in units of the weight."""

    def __init__(self, xp: np.ndarray, Z: np.ndarray):
        self.xp, self.Z = xp, Z
        self.k = Z.shape[1]
        self._solvers: dict[int, ca.Function] = {}

    def _solver(self, m: int) -> ca.Function:
        S = self._solvers.get(m)
        if S is None:
            opts = {
                "highs": {
                    "output_flag": False,
                    "primal_feasibility_tolerance": 1e-10,
                    "dual_feasibility_tolerance": 1e-10,
                },
                "error_on_fail": False,
            }
            sp_a = ca.Sparsity.dense(m, self.k + 1)
            S = ca.conic(
                "full_traction",
                "highs",
                {"h": ca.Sparsity(self.k + 1, self.k + 1), "a": sp_a},
                opts,
            )
            self._solvers[m] = S
        return S

    def solve(self, mu: float, cuts: list[list[float]]):
        """(s*, y) of the LP at ``mu`` (s* = inf where it fails)."""
        xp, Z = self.xp, self.Z
        wheel = np.concatenate([np.full(len(c), i) for i, c in enumerate(cuts)])
        t = np.concatenate([np.asarray(c, dtype=float) for c in cuts])
        c, s_ = np.cos(t)[:, None], np.sin(t)[:, None]
        g = c * Z[6 + wheel] + s_ * Z[12 + wheel] - mu * Z[wheel]
        g0 = c[:, 0] * xp[6 + wheel] + s_[:, 0] * xp[12 + wheel] - mu * xp[wheel]
        a = np.block([[Z[:6], np.zeros((6, 1))], [g, -np.ones((len(t), 1))]])
        lo = np.concatenate([_N_FLOOR - xp[:6], np.full(len(t), -math.inf)])
        hi = np.concatenate([np.full(6, math.inf), -g0])
        S = self._solver(a.shape[0])
        g = np.zeros(self.k + 1)
        g[-1] = 1.0
        lbx = np.full(self.k + 1, -math.inf)
        lbx[-1] = -1.0
        out = S(
            h=ca.DM(self.k + 1, self.k + 1),
            g=g,
            a=a,
            lba=lo,
            uba=hi,
            lbx=lbx,
            ubx=np.full(self.k + 1, math.inf),
        )
        if not S.stats().get("success", False):
            return math.inf, None
        v = np.array(out["x"]).ravel()
        return float(v[-1]), v[:-1]


#: the polishing NLPs, one per number of free directions and thread (IPOPT instances are
#: not shared between threads), built under the module lock
_POLISH_LOCK = threading.RLock()
_polishers = threading.local()


def _polisher(n: int, k: int):
    """IPOPT on ``min mu`` s.t. ``T_i^2 + L_i^2 <= mu^2 N_i^2``, ``N_i >= floor`` over
    ``x = xp + Z y`` (``n`` unknowns, the forces first) with ``(xp, Z)`` its parameter
    ``p = (xp, vec(Z))``: the problem is built once per shape ``(n, k)`` of ``Z`` and
    thread, under the module lock."""
    cache = getattr(_polishers, "by_k", None)
    if cache is None:
        cache = _polishers.by_k = {}
    if (n, k) not in cache:
        with _POLISH_LOCK:
            v = ca.SX.sym("v", k + 1)
            p = ca.SX.sym("p", n + n * k)
            x = p[:n] + ca.mtimes(ca.reshape(p[n:], n, k), v[:k])
            mu = v[k]
            g = ca.vertcat(x[:6], x[6:12] ** 2 + x[12:18] ** 2 - mu**2 * x[:6] ** 2)
            opts = {
                "ipopt.print_level": 0,
                "ipopt.sb": "yes",
                "ipopt.tol": 1e-14,
                "ipopt.acceptable_tol": 1e-14,
                "ipopt.constr_viol_tol": 1e-14,
                "ipopt.max_iter": 500,
                "print_time": False,
                "error_on_fail": False,
            }
            cache[n, k] = ca.nlpsol(
                "full_traction_polish", "ipopt", {"x": v, "f": mu, "g": g, "p": p}, opts
            )
    return cache[n, k]


def _polish(xp: np.ndarray, Z: np.ndarray, x0: np.ndarray, mu0: float) -> np.ndarray | None:
    """The least ``mu`` with ``T_i^2 + L_i^2 <= mu^2 N_i^2``, ``N_i >= floor`` over
    ``x = xp + Z y`` (IPOPT from ``x0``), or None where IPOPT fails."""
    k = Z.shape[1]
    S = _polisher(len(xp), k)
    y0 = np.linalg.lstsq(Z, x0 - xp, rcond=None)[0]
    out = S(
        x0=np.append(y0, mu0),
        p=np.concatenate([xp, Z.ravel(order="F")]),
        lbg=np.concatenate([np.full(6, _N_FLOOR), np.full(6, -np.inf)]),
        ubg=np.concatenate([np.full(6, np.inf), np.zeros(6)]),
        lbx=np.append(np.full(k, -np.inf), 0.0),
        ubx=np.full(k + 1, np.inf),
    )
    if not S.stats().get("success", False):
        return None
    return xp + Z @ np.array(out["x"]).ravel()[:k]


#: the normal load (in units of the weight) below which a wheel counts as unloaded in
#: its friction ratio, and the LP's least slack that counts as infeasible
_TINY = 1e-9
_LP_TOL = 1e-12


def _check_arguments(rover, pose, friction, rtol, max_cuts) -> FullPose:
    """The pose to balance (default the flat pose); an error for bad input."""
    if not isinstance(rover, FullRover):
        raise ValueError(f"rover must be a FullRover, got {type(rover).__name__}")
    if friction not in _FRICTION_MODELS:
        raise ValueError(f"friction must be one of {', '.join(_FRICTION_MODELS)}, got {friction!r}")
    if isinstance(rtol, bool) or not isinstance(rtol, (int, float)) or not 1e-13 <= rtol < 1:
        raise ValueError(f"rtol must be a number in [1e-13, 1), got {rtol!r}")
    if isinstance(max_cuts, bool) or not isinstance(max_cuts, int) or max_cuts < 0:
        raise ValueError(f"max_cuts must be a whole number >= 0, got {max_cuts!r}")
    if pose is None:
        return full_pose(rover, np.zeros(6))
    if not isinstance(pose, FullPose):
        raise ValueError(f"pose must be a FullPose (rbtools.full_pose), got {type(pose).__name__}")
    return pose


@dataclass(frozen=True)
class _Balance:
    """The balance ``A x = b`` of a pose (``derive/full.py``'s generated
    ``full_traction``) and its solutions ``x = scale * (xp + Z y)``.

    Attributes
    ----------
    A : (10, 19), b : (10,)
        The balance in N and N*m (:class:`FullTractionDistribution`'s
        ``balance_matrix`` and ``balance_rhs``).
    normals, tangents : (6, 3)
        Each wheel's contact normal and longitudinal direction in the rover frame.
    scale : (19,)
        The unknowns' units: the weight (N), and for the differential's torque the
        weight times a length of the rover (N*m).
    xp : (19,)
        The forces parallel to gravity (an exact solution), in units of ``scale``.
    Z : (19, k)
        An orthonormal basis of the null space of ``A * scale``.
    """

    A: np.ndarray
    b: np.ndarray
    normals: np.ndarray
    tangents: np.ndarray
    scale: np.ndarray
    xp: np.ndarray
    Z: np.ndarray


def _balance(rover: FullRover, pose: FullPose, R) -> _Balance:
    """The balance of ``pose`` with the springs' moments and the forces parallel to
    gravity of ``R`` (:func:`rbtools.full_static_reactions`)."""
    u = R.gravity
    sd = rover.side
    W = rover.weight
    loads = (rover.m_body * sd.g, sd.m_wheel * sd.g)
    out = np.array(
        scalar("full_traction").call(
            geom=sd.geometry,
            theta=pose.theta.ravel(),
            h=pose.h,
            alpha=pose.alpha,
            y=rover.half_tracks,
            cg=rover.cg,
            u=u,
            loads=loads,
            M_k=R.spring_moment,
        )
    )
    A = out[:190].reshape(19, 10).T  # stored column-major
    nrm = out[200:218].reshape(6, 3)
    tan = out[218:236].reshape(6, 3)
    # the forces parallel to gravity, Z_i (-u): an exact solution of A x = b
    n = -u
    xg = np.concatenate(
        [R.normal * (nrm @ n), R.normal * (tan @ n), R.normal * n[1], [R.differential_torque]]
    )
    # unknowns in units of the weight (tau over a length of the rover)
    length = max(float(np.abs(pose.contacts).max()), sd.r)
    scale = np.full(19, W)
    scale[18] = W * length
    _, sv, Vt = np.linalg.svd(A * scale)
    rank = int((sv > 1e-12 * sv[0]).sum())
    return _Balance(A, out[190:200], nrm, tan, scale, xg / scale, Vt[rank:].T)


def _wheel_ratios(x: np.ndarray, friction: str, tiny: float = _TINY) -> np.ndarray:
    """:func:`_ratios` of the unknowns ``x = (N, T, L, tau)``."""
    return _ratios(x[:6], x[6:12], x[12:18], friction, tiny)


@dataclass
class _Best:
    """The pressed distribution (``x`` in units of the weight) with the least friction
    ``mu`` found so far; ``x`` None before one is found."""

    x: np.ndarray | None = None
    mu: float = math.inf

    def offer(self, x: np.ndarray, r: np.ndarray) -> None:
        """Keep ``x`` (ratios ``r``) if every wheel is pressed and it needs less."""
        if (x[:6] >= 0).all() and r.max() < self.mu:
            self.x, self.mu = x, float(r.max())


def _initial_cuts(xp: np.ndarray, friction: str) -> list[list[float]]:
    """The first polygon's faces of each wheel (angles in the (T, L) plane, rad): the
    pyramid's four; for the cone an octagon and a face along the tangential force of
    the forces parallel to gravity (on a uniform slope that face alone proves their
    optimality)."""
    if friction == "pyramid":
        return [[0.0, math.pi / 2, math.pi, 1.5 * math.pi] for _ in range(6)]
    cuts = [[2 * math.pi * j / 8 for j in range(8)] for _ in range(6)]
    for i in range(6):
        if math.hypot(xp[6 + i], xp[12 + i]) > 0:
            cuts[i].append(math.atan2(xp[12 + i], xp[6 + i]))
    return cuts


def _feasible_friction(prog: _Programme, cuts: list[list[float]]) -> float:
    """A friction coefficient whose polygon admits a pressed distribution: 1, times 4
    until it does; an error where none up to 1e6 does."""
    hi = 1.0
    while prog.solve(hi, cuts)[0] > _LP_TOL:
        hi *= 4.0
        if hi > 1e6:
            raise ValueError(
                "no distribution of the contact forces keeps every wheel pressed "
                "(N >= 0) in this pose"
            )
    return hi


def _polygon_bisection(
    prog: _Programme, cuts, lo: float, top: float, friction: str, rtol: float
) -> tuple[float, np.ndarray]:
    """Bisection of the polygon's least friction in ``[lo, top]`` (``top`` feasible):
    the new lower bound and the solution ``y`` of the feasible end.  The bound need
    only be sharper than the gap (the pyramid's is final)."""
    s, y = prog.solve(top, cuts)
    if y is None or s > _LP_TOL:  # the polygon contains the cone: top is feasible
        raise ValueError("the linear programme of the friction polygon failed")
    width = 0.0 if friction == "pyramid" else 0.05 * (top - lo)
    while top - lo > max(0.25 * rtol * max(top, 1e-12), width):
        mid = 0.5 * (lo + top)
        s, ym = prog.solve(mid, cuts)
        if ym is not None and s <= _LP_TOL:
            top, y = mid, ym
        else:
            lo = mid
    return lo, y


def _polished(bal: _Balance, best: _Best, x, r, friction: str):
    """The exact cone's optimum from the best distribution (a quasiconvex programme:
    its local optimum is global), offered to ``best``: its unknowns and ratios, or
    ``(x, r)`` where IPOPT fails."""
    xq = _polish(bal.xp, bal.Z, best.x, best.mu)
    if xq is None:
        return x, r
    rq = _wheel_ratios(xq, friction)
    best.offer(xq, rq)
    return xq, rq


def _add_cuts(cuts: list[list[float]], x, r, lo: float, rtol: float) -> None:
    """A face along the tangential force of every wheel that needs more than the
    lower bound ``lo`` (Kelley's cutting planes)."""
    for i in range(6):
        if r[i] > lo * (1 + 0.1 * rtol):
            cuts[i].append(math.atan2(x[12 + i], x[6 + i]))


def _least_friction(bal: _Balance, friction: str, rtol: float, max_cuts: int):
    """The pressed distribution with the least friction (module docstring) and a
    proven lower bound of that friction: ``(best, lo)``."""
    xp, Z = bal.xp, bal.Z
    prog = _Programme(xp, Z)
    best = _Best()
    if (xp[:6] >= 0).all():
        best = _Best(xp, float(_wheel_ratios(xp, friction).max()))
    cuts = _initial_cuts(xp, friction)
    lo = 0.0
    if not (best.x is None or best.mu > 0):
        return best, lo
    hi = best.mu if math.isfinite(best.mu) else _feasible_friction(prog, cuts)
    polished = False
    for _ in range(max_cuts + 1):
        if best.x is not None and best.mu - lo <= rtol * max(best.mu, 1e-12):
            break
        lo, y = _polygon_bisection(prog, cuts, lo, min(hi, best.mu), friction, rtol)
        x = xp + Z @ y
        r = _wheel_ratios(x, friction)
        best.offer(x, r)
        if friction == "pyramid":
            return best, min(lo, best.mu)
        if not polished and best.x is not None:
            # the exact cone's optimum, then faces along its tangential forces, which
            # prove it in the next bisection
            polished = True
            x, r = _polished(bal, best, x, r, friction)
        _add_cuts(cuts, x, r, lo, rtol)
    return best, lo


def _distribution(
    rover: FullRover, R, bal: _Balance, x: np.ndarray, lo: float, friction: str
) -> FullTractionDistribution:
    """The distribution of the unknowns ``x`` (N, N*m) with the lower bound ``lo``."""
    sd = rover.side
    W = rover.weight
    r = _wheel_ratios(x, friction, _TINY * W)
    mu = float(r.max())
    lower = min(lo, mu)
    lateral = np.array([0.0, 1.0, 0.0])
    forces = x[:6, None] * bal.normals + x[6:12, None] * bal.tangents + x[12:18, None] * lateral
    binding = tuple(w for w, ri in zip(FULL_WHEELS, r) if mu > 0 and ri >= mu * (1 - 1e-6))
    a = Assumptions(
        mass_model="wheels",
        line="contact",
        weight=W,
        spring_preload=sd.spring_preload,
        spring_k=sd.spring_k,
        spring_one_sided=sd.spring_one_sided,
        drive_rule=f"free (least friction, {friction})",
    )
    return FullTractionDistribution(
        normal=x[:6],
        longitudinal=x[6:12],
        lateral=x[12:18],
        differential_torque=float(x[18]),
        forces=forces,
        mu_min=mu,
        lower_bound=float(lower),
        gap=float(mu - lower),
        ratio=r,
        binding=binding,
        friction_model=friction,
        balance_matrix=bal.A,
        balance_rhs=bal.b,
        residual=bal.A @ x - bal.b,
        gravity=R.gravity,
        spring_moment=np.asarray(R.spring_moment),
        weight=W,
        assumptions=a,
    )


def full_traction_distribution(
    rover: FullRover,
    pose: FullPose | None = None,
    gravity=None,
    *,
    friction: str = "cone",
    rtol: float = 1e-9,
    max_cuts: int = 200,
) -> FullTractionDistribution:
    """The contact forces of the six wheels (normal, longitudinal, lateral) that balance
    the whole rover and each side's mechanism with the least friction coefficient
    ``max_i sqrt(T_i^2 + L_i^2) / N_i``, every ``N_i >= 0``.

    Parameters
    ----------
    rover : FullRover
        Its springs (``rover.side``) load the bogie hinges as in
        :func:`rbtools.full_static_reactions`.
    pose : FullPose, optional
        From :func:`rbtools.full_pose` (its ``alpha`` are the ground's angles under the
        wheels); default the flat pose.
    gravity : (3,), optional
        Direction of gravity in the rover frame, default straight down; a uniform slope:
        :func:`rbtools.full.model.slope_gravity`.
    friction : "cone" (default) or "pyramid"
        The exact Coulomb cone ``||(T, L)|| <= mu N`` or the pyramid ``|T|, |L| <= mu N``.
    rtol : float
        Relative tolerance of ``mu_min`` against the proven lower bound (cone).
    max_cuts : int
        Most refinements of the cone's polygon; the answer then carries a larger ``gap``.

    Returns
    -------
    FullTractionDistribution
        ``mu_min`` is 0 on level ground and ``tan(s)`` on a uniform slope of angle s in
        any direction (the forces parallel to gravity are optimal there).

    Raises
    ------
    ValueError
        for bad input, or where no distribution keeps every wheel pressed (N >= 0).
    """
    pose = _check_arguments(rover, pose, friction, rtol, max_cuts)
    R = full_static_reactions(rover, pose, gravity)  # validates gravity
    bal = _balance(rover, pose, R)
    best, lo = _least_friction(bal, friction, rtol, max_cuts)
    if best.x is None:
        raise ValueError(
            "no distribution of the contact forces keeps every wheel pressed (N >= 0) "
            f"within {max_cuts} refinements of the friction polygon"
        )
    return _distribution(rover, R, bal, best.x * bal.scale, lo, friction)
