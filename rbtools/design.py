"""Design answers beyond the paper: the traction distribution that needs the least
friction (Iagnemma & Dubowsky's rough-terrain criterion), the minimum friction to climb
a step, and the highest step the rover can start to climb.

The suspension is statically indeterminate in traction: the general equilibrium
``M x = b`` (``derive/statics.py``; 4 equations, ``x = (N_A, N_B, N_C, T_A, T_B, T_C)``)
leaves a two-dimensional family of contact forces ``x = x_p + Z y``.  The distribution
that minimises the largest tangential/normal ratio ``max_i |T_i| / N_i`` is found by
bisection on the ratio ``rho``; for each ``rho`` the feasibility of
``N_i >= 0, |T_i| <= rho w_i N_i`` is a linear programme in the two unknowns ``y``,
solved exactly by checking the vertices of the half-plane intersection.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace

import numpy as np

from rbtools import assumptions as asm
from rbtools._generated import scalar
from rbtools.assumptions import Assumptions, Line, MassModel
from rbtools.geometry import Rover, h_max
from rbtools.phase import Direction, check_wheel, step_phase
from rbtools.pose import WHEELS, Pose
from rbtools.spring import spring_moment
from rbtools.statics import line_factor, loads
from rbtools.traction import FRICTION_MAX

_PAIRS = np.array(list(itertools.combinations(range(9), 2)))


@dataclass(frozen=True)
class TractionDistribution:
    """Contact forces that minimise the largest tangential/normal ratio over the wheels.

    Attributes
    ----------
    ratio : float
        ``min over equilibria of max_i |T_i| / (w_i N_i)`` (-): with unit weights the
        smallest friction coefficient with which the rover can stand (or start) in this
        pose without any wheel slipping.
    normal, tangential : (A, B, C)
        One optimal distribution (N); tangential positive propels in the direction of
        travel.  Where several distributions reach the optimum, one of them.
    ratios : (A, B, C)
        ``|T_i| / N_i`` of that distribution (0 for an unloaded wheel).
    binding : tuple of str
        Wheels whose ratio equals the optimum.
    assumptions : Assumptions or None
        Those of :func:`traction_distribution` (None for a phase of :func:`min_friction`,
        whose result carries them).
    """

    ratio: float
    normal: tuple[float, float, float]
    tangential: tuple[float, float, float]
    ratios: tuple[float, float, float]
    binding: tuple[str, ...]
    assumptions: Assumptions | None = None


def _nullspace(M: np.ndarray, b: np.ndarray):
    u, s, vt = np.linalg.svd(M)
    if s[3] <= 1e-12 * s[0]:
        raise ValueError("the equilibrium equations are rank deficient in this pose")
    xp = vt[:4].T @ ((u.T @ b) / s)
    return xp, vt[4:].T


def _constraints(xp, Z, rho_w):
    """Half-planes ``a . y + c >= 0``: N_i >= 0, rho w_i N_i -/+ T_i >= 0 (9 rows)."""
    aN, cN = Z[:3], xp[:3]
    aT, cT = Z[3:], xp[3:]
    rw = rho_w[:, None]
    a = np.vstack([aN, rw * aN - aT, rw * aN + aT])
    c = np.concatenate([cN, rho_w * cN - cT, rho_w * cN + cT])
    n = np.linalg.norm(a, axis=1)
    n[n == 0] = 1.0
    return a / n[:, None], c / n


def _feasible_point(xp, Z, rho_w, tol):
    """A point y with every constraint >= -tol, or None (2-D LP feasibility by vertices)."""
    a, c = _constraints(xp, Z, rho_w)
    p, q = _PAIRS[:, 0], _PAIRS[:, 1]
    det = a[p, 0] * a[q, 1] - a[p, 1] * a[q, 0]
    ok = np.abs(det) > 1e-14
    det = np.where(ok, det, 1.0)
    y = np.stack(
        [(-c[p] * a[q, 1] + c[q] * a[p, 1]) / det, (-a[p, 0] * c[q] + a[q, 0] * c[p]) / det],
        axis=1,
    )[ok]
    # feet of the perpendiculars from the origin (a region without vertices) and the origin
    y = np.vstack([y, -c[:, None] * a, np.zeros((1, 2))])
    slack = y @ a.T + c
    worst = slack.min(axis=1)
    i = int(np.argmax(worst))
    return y[i] if worst[i] >= -tol else None


def _min_ratio(M: np.ndarray, b: np.ndarray, w: np.ndarray, rtol: float = 1e-11):
    """(rho*, x*) minimising max_i |T_i| / (w_i N_i) subject to M x = b, N >= 0."""
    xp, Z = _nullspace(M, b)
    tol = 1e-11 * max(1.0, float(np.abs(b).max()))
    y = _feasible_point(xp, Z, 0.0 * w, tol)
    if y is not None:
        return 0.0, xp + Z @ y
    lo, hi = 0.0, 1.0
    while (y := _feasible_point(xp, Z, hi * w, tol)) is None:
        lo, hi = hi, 2 * hi
        if hi > 1e6:
            raise ValueError(
                "no equilibrium with every wheel pressed on its contact (N >= 0) in this pose"
            )
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        ym = _feasible_point(xp, Z, mid * w, tol)
        if ym is None:
            lo = mid
        else:
            hi, y = mid, ym
    return hi, xp + Z @ y


def _distribution(rho: float, x: np.ndarray, w: np.ndarray) -> TractionDistribution:
    N, T = x[:3], x[3:]
    ratios = tuple(float(abs(t) / (wi * n)) if n > 1e-12 else 0.0 for n, t, wi in zip(N, T, w))
    binding = tuple(W for W, r in zip(WHEELS, ratios) if r >= rho * (1 - 1e-6) and rho > 0)
    return TractionDistribution(
        float(rho),
        tuple(float(v) for v in N),
        tuple(float(v) for v in T),
        tuple(r * wi for r, wi in zip(ratios, w)),
        binding,
    )


def _equilibrium(geometry, theta, angles, lam, wl, Mk):
    out = scalar("equilibrium").call(geom=geometry, theta=theta, angles=angles, lam=lam,
                                     loads=wl, M_k=Mk)  # fmt: skip
    return np.array(out[:24]).reshape(6, 4).T, np.array(out[24:])


def traction_distribution(
    rover: Rover,
    pose: Pose,
    *,
    mass_model: MassModel = asm.MASS_MODEL,
    angles: tuple[float, float, float] | None = None,
    spring: float | None = None,
    line: Line = asm.LINE,
) -> TractionDistribution:
    """The contact forces that minimise the largest tangential/normal force ratio over the
    wheels (Iagnemma & Dubowsky), from the general equilibrium ``M x = b`` in ``pose``.

    Parameters
    ----------
    rover : Rover
    pose : Pose
        E.g. from :func:`rbtools.pose_on_profile` or :func:`rbtools.step_pose`.
    mass_model : "wheels" (default) or "body"
    angles : (a_A, a_B, a_C), optional
        Contact normal angles (rad); default ``pose.alpha`` (each wheel on its ground);
        give ``-pi/2`` for a wheel pressed against a vertical face ahead.
    spring : float, optional
        Spring moment in hinge E (N*m); default the rover's at ``pose.psi`` (Eq. 14).
    line : "contact" (default) or "centre": where the contact forces act

    Returns
    -------
    TractionDistribution
        ``ratio`` is the smallest friction coefficient with which the rover can hold this
        pose (0 on flat ground, ``tan(alpha)`` on a uniform slope).

    Raises
    ------
    ValueError
        if no equilibrium keeps every wheel pressed (N >= 0).
    """
    a = tuple(pose.alpha) if angles is None else tuple(float(v) for v in angles)
    Mk = spring_moment(rover, pose.psi) if spring is None else float(spring)
    M, b = _equilibrium(
        rover.geometry,
        (pose.theta1, pose.theta4),
        a,
        line_factor(line),
        loads(rover, mass_model),
        Mk,
    )
    w = np.ones(3)
    rho, x = _min_ratio(M, b, w)
    used = Assumptions(
        mass_model=mass_model, line=line, weight=rover.weight,
        spring_preload=rover.spring_preload, spring_k=rover.spring_k,
        spring_one_sided=rover.spring_one_sided, drive_rule="free (least friction)",
    )  # fmt: skip
    return replace(_distribution(rho, x, w), assumptions=used)


# -- step phases ---------------------------------------------------------------------------
@dataclass(frozen=True)
class MinFriction:
    """Result of :func:`min_friction`.

    Attributes
    ----------
    friction : float
        Smallest friction coefficient (ground and face alike) with which every phase of
        the climb can start (-).
    phases : dict
        Phase (``"A pressed"``, ...) -> the friction that phase needs.
    binding : str
        The phase that needs the most.
    distributions : dict
        Phase -> :class:`TractionDistribution` (the pressed wheel's normal force is the
        face push, its tangential force the friction the face gives it).
    assumptions : Assumptions
    """

    friction: float
    phases: dict
    binding: str
    distributions: dict
    assumptions: Assumptions


def min_friction(
    rover: Rover,
    step_height: float | None = None,
    *,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    phases: tuple[str, ...] | None = None,
) -> MinFriction:
    """Minimum friction coefficient needed to start each phase of climbing a step.

    For each phase (a wheel pressed against the face, the wheels ahead on top) the
    drives are free (any split, either sign): the friction needed is the least largest
    ratio ``|T_i| / N_i`` over the three contacts.  The spring is the rover's
    (``M_k = M_k0 + k (psi - psi0)`` in each pose); use ``rover.with_(spring_preload=0,
    spring_k=0)`` for the suspension without spring.

    Parameters
    ----------
    rover : Rover
    step_height : float, optional
        Step height (m), default ``rover.r``.
    direction : "bogie_forward" (default) or "rocker_forward"
    mass_model : "wheels" (default) or "body"
    phases : tuple of wheel names, optional
        The pressed wheels to consider, default all three.

    Raises
    ------
    ValueError
        if a phase's pose does not exist (step too high, Eq. 20) or a phase has no
        equilibrium with every wheel loaded.
    """
    d = Direction.of(direction)
    wheels = d.order if phases is None else tuple(phases)
    out, dist = {}, {}
    w = np.ones(3)
    H = None
    for wheel in wheels:
        if wheel not in WHEELS:
            raise ValueError(f"phases must name wheels 'A', 'B' or 'C', got {wheel!r}")
        ph = step_phase(rover, wheel, step_height, d, mass_model)
        ph.raise_invalid()
        H = float(ph.step_height[0])
        rho, x = _min_ratio(ph.M_eq[0], ph.b_eq[0], w)
        out[f"{wheel} pressed"] = rho
        dist[f"{wheel} pressed"] = _distribution(rho, x, w)
    binding = max(out, key=out.get)
    a = Assumptions(
        mass_model=mass_model, line="contact", direction=d.value, step_height=H,
        weight=rover.weight, spring_preload=rover.spring_preload, spring_k=rover.spring_k,
        spring_one_sided=rover.spring_one_sided, drive_rule="free (least friction)",
    )  # fmt: skip
    return MinFriction(out[binding], out, binding, dist, a)


@dataclass(frozen=True)
class ClimbableHeight:
    """Result of :func:`climbable_height`.

    Attributes
    ----------
    height : float
        Highest step (m) such that every step up to it can be started (all three phases
        feasible for some drives).
    limited_by : str
        What fails just above ``height``: ``"<W> pressed (grip)"`` (no drives keep every
        wheel within its grip), ``"<W> pressed (geometry: pose unreachable)"`` (the
        wheels ahead cannot stand on top, e.g. B while C touches the face) or
        ``"geometry (Eq. 20)"``.
    geometric_limit : float
        Eq. 20's ``h_max`` (m).
    assumptions : Assumptions
    """

    height: float
    limited_by: str
    geometric_limit: float
    assumptions: Assumptions

    @property
    def height_mm(self) -> float:
        return 1000.0 * self.height


def _phase_failures(rover, wheel, heights, direction, mass_model, w) -> list[str | None]:
    """For each step height: None if the phase can start there, else why not."""
    ph = step_phase(rover, wheel, np.asarray(heights, dtype=float), direction, mass_model)
    out = []
    for i in range(len(ph)):
        if not ph.valid[i]:
            out.append(f"{wheel} pressed (geometry: pose unreachable)")
            continue
        M, b = ph.M_eq[i], ph.b_eq[i]
        try:
            xp, Z = _nullspace(M, b)
        except ValueError:
            out.append(f"{wheel} pressed (singular equilibrium)")
            continue
        tol = 1e-11 * max(1.0, float(np.abs(b).max()))
        ok = _feasible_point(xp, Z, w, tol) is not None
        out.append(None if ok else f"{wheel} pressed (grip)")
    return out


def climbable_height(
    rover: Rover,
    friction: float,
    *,
    face_friction: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: MassModel = asm.MASS_MODEL,
    n_scan: int = 48,
    tol: float = 1e-5,
) -> ClimbableHeight:
    """Highest step the rover can start to climb with friction ``friction`` and the
    rover's spring: every phase has drives that keep every wheel loaded and within its
    grip (``|T| <= f N`` on ground and face), for every step height up to the answer.

    Heights are scanned on ``n_scan`` points up to Eq. 20's geometric limit, then the
    first failure is refined by bisection to ``tol`` (m).

    Raises
    ------
    ValueError
        for a negative friction coefficient.
    """
    f = float(friction)
    ff = f if face_friction is None else float(face_friction)
    if not (math.isfinite(f + ff) and 0 <= f <= FRICTION_MAX and 0 <= ff <= FRICTION_MAX):
        raise ValueError(
            f"friction coefficients must be finite and >= 0 (at most {FRICTION_MAX:g}), "
            f"got {f!r}, {ff!r}"
        )
    hg = h_max(rover)
    d = Direction.of(direction)
    a = Assumptions(
        mass_model=mass_model, line="contact", direction=d.value, friction=f,
        face_friction=ff, weight=rover.weight, spring_preload=rover.spring_preload,
        spring_k=rover.spring_k, spring_one_sided=rover.spring_one_sided,
        drive_rule="free (any admissible)",
    )  # fmt: skip

    def failing(hs) -> list[str | None]:
        """The first failing phase's reason at each height (None: all can start)."""
        why: list[str | None] = [None] * len(hs)
        for wheel in d.order:
            w = np.full(3, f)
            w[check_wheel(wheel)] = ff
            for i, reason in enumerate(_phase_failures(rover, wheel, hs, d, mass_model, w)):
                if why[i] is None:
                    why[i] = reason
        return why

    hs = np.linspace(hg / n_scan, hg * (1 - 1e-9), n_scan)
    scan = failing(hs)
    lo = 0.0
    for h, why in zip(hs, scan):
        if why is not None:
            hi = float(h)
            while hi - lo > tol:
                mid = 0.5 * (lo + hi)
                w2 = failing([mid])[0]
                if w2 is None:
                    lo = mid
                else:
                    hi, why = mid, w2
            return ClimbableHeight(lo, why, hg, a)
        lo = float(h)
    return ClimbableHeight(lo, "geometry (Eq. 20)", hg, a)


__all__ = [
    "ClimbableHeight",
    "MinFriction",
    "TractionDistribution",
    "climbable_height",
    "min_friction",
    "traction_distribution",
]
