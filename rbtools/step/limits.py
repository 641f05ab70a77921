"""Design answers beyond the paper: the traction distribution that needs the least
friction (Iagnemma & Dubowsky's rough-terrain criterion), the minimum friction to climb
a step, and the highest step the rover can start to climb.

The suspension is statically indeterminate in traction: the general equilibrium
``M x = b`` (``derive/statics.py``; 4 equations, ``x = (N_A, N_B, N_C, T_A, T_B, T_C)``)
leaves a two-dimensional family of contact forces ``x = x_p + Z y``.  The distribution
that minimises the largest tangential/normal ratio ``max_i |T_i| / N_i`` is found by
bisection on the ratio ``rho``; for each ``rho`` the feasibility of
``N_i >= 0, |T_i| <= rho w_i N_i`` is a linear programme in the two unknowns ``y``,
solved exactly by checking the vertices of the half-plane intersection.  Both are
:mod:`rbtools.step.designs`'s (``feasible``, ``grip_scale``, ``climbable_height_designs``):
an answer here is one row of a batch of designs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, Line, MassModel
from rbtools.kernels.runtime import scalar
from rbtools.pose import WHEELS, Pose
from rbtools.rover import Rover, h_max
from rbtools.spring import spring_moment
from rbtools.statics import line_factor, loads
from rbtools.step.designs import climbable_height_designs, design_rows, grip_scale
from rbtools.step.phase import Direction, step_phase
from rbtools.traction import FRICTION_MAX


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


def _min_ratio(M: np.ndarray, b: np.ndarray, w: np.ndarray, rtol: float = 1e-11):
    """(rho*, x*) minimising max_i |T_i| / (w_i N_i) subject to M x = b, N >= 0: one row
    of :func:`rbtools.step.designs.grip_scale`."""
    rho, x, regular = grip_scale(M[None], b[None], w[None], rtol, with_forces=True)
    if not regular[0]:
        raise ValueError("the equilibrium equations are rank deficient in this pose")
    if not np.isfinite(rho[0]):
        raise ValueError(
            "no equilibrium with every wheel pressed on its contact (N >= 0) in this pose"
        )
    return float(rho[0]), x[0]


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
    first failure is refined by bisection to ``tol`` (m): one design of
    :func:`rbtools.step.designs.climbable_height_designs`.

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

    height, limited, _ = climbable_height_designs(
        design_rows([rover], mass_model), f, face_friction=ff, direction=d, n_scan=n_scan,
        tol=tol,
    )  # fmt: skip
    return ClimbableHeight(float(height[0]), str(limited[0]), hg, a)


__all__ = [
    "ClimbableHeight",
    "MinFriction",
    "TractionDistribution",
    "climbable_height",
    "min_friction",
    "traction_distribution",
]
