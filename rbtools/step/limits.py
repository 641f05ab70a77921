"""Design answers beyond the paper: the traction distribution that needs the least
friction (Iagnemma & Dubowsky's rough-terrain criterion), the minimum friction to climb
a step, and the highest step the rover can start to climb.

The suspension is statically indeterminate in traction: the general equilibrium
``M x = b`` (``derive/statics.py``; 4 equations, ``x = (N_A, N_B, N_C, T_A, T_B, T_C)``)
leaves a two-dimensional family of contact forces ``x = x_p + Z y``.  The distribution
that minimises the largest tangential/normal ratio ``max_i |T_i| / N_i`` is found by
a safeguarded secant on the ratio ``rho``; for each ``rho`` the feasibility of
``N_i >= 0, |T_i| <= rho w_i N_i`` is a linear programme in the two unknowns ``y``,
solved exactly by the chords the half-planes leave on each other's lines.  Both are
:mod:`rbtools.step.designs`'s (``feasible``, ``grip_scale``, ``climbable_height_designs``):
an answer here is one row of a batch of designs.

The drives are free in every answer here; ``drives`` says which signs they may take:
``"propel"`` (default, :data:`rbtools.assumptions.DRIVES`) only in the direction of
travel (``T_i >= 0`` in the travel frame), ``"brake"`` either (docs/model.md, "Drive
modes").
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, Line, MassModel
from rbtools.kernels.runtime import scalar
from rbtools.pose import WHEELS, Pose, check_pose
from rbtools.rover import Rover, h_max
from rbtools.spring import spring_moment
from rbtools.statics import line_factor, loads
from rbtools.step.designs import (
    check_drives,
    climbable_height_designs,
    design_rows,
    grip_scale,
)
from rbtools.step.phase import Direction, step_phase
from rbtools.step.problem import StepProblem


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
        travel (-x for :func:`traction_distribution`, the travel frame of the step's
        direction for a phase of :func:`min_friction`).  Where several distributions
        reach the optimum, one of them.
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


def _min_ratio(
    M: np.ndarray, b: np.ndarray, w: np.ndarray, rtol: float = 1e-11, drives: str = asm.DRIVES
):
    """(rho*, x*) minimising max_i |T_i| / (w_i N_i) subject to M x = b, N >= 0 (and
    T >= 0 with drives "propel"): one row of :func:`rbtools.step.designs.grip_scale`."""
    rho, x, regular = grip_scale(M[None], b[None], w[None], rtol, with_forces=True,
                                 drives=drives)  # fmt: skip
    if not regular[0]:
        raise ValueError("the equilibrium equations are rank deficient in this pose")
    if not np.isfinite(rho[0]):
        if drives == "propel":
            raise ValueError(
                "no equilibrium with every wheel pressed on its contact (N >= 0) and "
                "every drive in the direction of travel (drives='propel') in this pose; "
                "with wheels that may brake, drives='brake'"
            )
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
    drives: str = asm.DRIVES,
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
    drives : "propel" (default) or "brake"
        The signs the tangential forces may take: any, or only propelling (``T_i >= 0``,
        toward -x, the paper's direction of travel).

    Returns
    -------
    TractionDistribution
        ``ratio`` is the smallest friction coefficient with which the rover can hold this
        pose (0 on flat ground, ``tan(alpha)`` on a uniform slope).

    Raises
    ------
    ValueError
        if no equilibrium keeps every wheel pressed (N >= 0), with "propel" every drive
        propelling.
    """
    check_drives(drives)
    check_pose(pose)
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
    rho, x = _min_ratio(M, b, w, drives=drives)
    used = Assumptions(
        mass_model=mass_model, line=line, weight=rover.weight,
        spring_preload=rover.spring_preload, spring_k=rover.spring_k,
        spring_one_sided=rover.spring_one_sided, drive_rule="free (least friction)",
        drives=drives,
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
    drives: str = asm.DRIVES,
) -> MinFriction:
    """Minimum friction coefficient needed to start each phase of climbing a step.

    For each phase (a wheel pressed against the face, the wheels ahead on top) the
    drives are free (any split; either sign with ``drives="brake"``, only in the
    direction of travel with ``"propel"``): the friction needed is the least largest
    ratio ``|T_i| / N_i`` over the three contacts.  With the face's friction the
    ground's, ``f`` minus a phase's value here is the margin function of
    :func:`climbable_height` (:func:`rbtools.step.designs.phase_margins`).  The spring
    is the rover's (``M_k = M_k0 + k (psi - psi0)`` in each pose); use
    ``rover.with_(spring_preload=0, spring_k=0)`` for the suspension without spring.

    Parameters
    ----------
    rover : Rover
    step_height : float, optional
        Step height (m), default ``rover.r``.
    direction : "bogie_forward" (default) or "rocker_forward"
    mass_model : "wheels" (default) or "body"
    phases : tuple of wheel names, optional
        The pressed wheels to consider, default all three.
    drives : "propel" (default) or "brake"

    Raises
    ------
    ValueError
        if a phase's pose does not exist (step too high, Eq. 20), lies beyond the
        rover's joint limits (``bogie_range``: the message names the phase, the bogie's
        turn and the limit, "joint limit: bogie") or a phase has no equilibrium with
        every wheel loaded.
    """
    pb = StepProblem(
        rover, step_height=step_height, direction=direction, mass_model=mass_model, drives=drives
    )
    d = pb.direction
    wheels = d.order if phases is None else tuple(phases)
    out, dist = {}, {}
    w = np.ones(3)
    H = None
    for wheel in wheels:
        if wheel not in WHEELS:
            raise ValueError(f"phases must name wheels 'A', 'B' or 'C', got {wheel!r}")
        ph = step_phase(rover, wheel, step_height, d, mass_model)
        ph.raise_invalid()
        _raise_beyond_limits(ph)
        H = float(ph.step_height[0])
        rho, x = _min_ratio(ph.M_eq[0], ph.b_eq[0], w, drives=drives)
        out[f"{wheel} pressed"] = rho
        dist[f"{wheel} pressed"] = _distribution(rho, x, w)
    binding = max(out, key=out.get)
    a = pb.assumptions("free (least friction)", step_height=H)
    return MinFriction(out[binding], out, binding, dist, a)


def _raise_beyond_limits(ph) -> None:
    """A phase whose pose turns the bogie beyond the rover's ``bogie_range`` cannot
    start: its :meth:`rbtools.step.phase.Phase.limit_error`."""
    if not ph.within_limits[0]:
        raise ph.limit_error(0)


@dataclass(frozen=True)
class ClimbableHeight:
    """Result of :func:`climbable_height`.

    Attributes
    ----------
    height : float
        Highest step (m) such that every step up to it can be started (all three phases
        feasible for some drives): the end of the first of ``intervals`` (0 when the
        lowest height examined, ``1e-4 h_max``, cannot be started).
    limited_by : str
        What fails just above ``height``: ``"<W> pressed (grip)"`` (no drives keep every
        wheel within its grip), ``"<W> pressed (geometry: pose unreachable)"`` (the
        wheels ahead cannot stand on top, e.g. B while C touches the face),
        ``"<W> pressed (joint limit: bogie)"`` (the pose would turn the bogie beyond the
        rover's ``bogie_range``) or ``"geometry (Eq. 20)"``.
    geometric_limit : float
        Eq. 20's ``h_max`` (m).
    assumptions : Assumptions
        With ``drives``.
    intervals : tuple of (low, high)
        Every interval of step heights (m) that can be started, in order; the first
        starts at 0 when ``height`` > 0.  The set need not be one interval: a phase may
        fail in a window and recover above it (e.g. phase B about ``h = r``).  Each end
        is within ``tol`` of the boundary, on its feasible side.
    """

    height: float
    limited_by: str
    geometric_limit: float
    assumptions: Assumptions
    intervals: tuple[tuple[float, float], ...] = field(default=())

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
    n_scan: int | None = None,
    tol: float = 1e-5,
    drives: str = asm.DRIVES,
) -> ClimbableHeight:
    """Highest step the rover can start to climb with friction ``friction`` and the
    rover's spring: every phase has drives that keep every wheel loaded and within its
    grip (``|T| <= f N`` on ground and face), for every step height up to the answer;
    and every interval of heights that can be started.

    Each phase's margin (``f`` minus the least friction it needs at the height, the
    function :func:`min_friction` evaluates) is a function of the height with known
    breakpoints (``h = r``, where the face contact turns from the tyre's corner to its
    side; Eq. 20's ``h_max``; the heights where a pose becomes unreachable or a wheel on
    top no longer stands past the edge; the active-set changes of the linear programme):
    the boundaries are found by bracketing on those and on a grid, then bisection to
    ``tol`` (m), with nothing scanned; one design of
    :func:`rbtools.step.designs.climbable_height_designs`, which says how.

    Parameters
    ----------
    rover : Rover
    friction : float
        Ground friction coefficient f (-).
    face_friction : float, optional
        The face's, default ``friction``.
    direction : "bogie_forward" (default) or "rocker_forward"
    mass_model : "wheels" (default) or "body"
    n_scan : ignored
        Deprecated (a ``DeprecationWarning``): there is no scan.
    tol : float
        Precision of each boundary (m), finite and > 0.
    drives : "propel" (default) or "brake"
        The signs the free drives may take (docs/model.md, "Drive modes").

    Raises
    ------
    ValueError
        for a negative friction coefficient, a ``tol`` that is not finite and > 0, or
        an unknown ``drives``.
    """
    pb = StepProblem(
        rover, friction, face_friction, direction=direction, mass_model=mass_model, drives=drives
    )
    if n_scan is not None:
        warnings.warn(
            "climbable_height: n_scan is ignored (the heights are no longer scanned)",
            DeprecationWarning,
            stacklevel=2,
        )
    hg = h_max(rover)
    a = pb.assumptions("free (any admissible)")
    height, limited, _, iv = climbable_height_designs(
        design_rows([rover], mass_model),
        pb.friction,
        face_friction=pb.face,
        direction=pb.direction,
        tol=tol,
        drives=drives,
        with_intervals=True,
    )
    intervals = tuple((float(lo), float(hi)) for lo, hi in iv[0])
    return ClimbableHeight(float(height[0]), str(limited[0]), hg, a, intervals)


__all__ = [
    "ClimbableHeight",
    "MinFriction",
    "TractionDistribution",
    "climbable_height",
    "min_friction",
    "traction_distribution",
]
