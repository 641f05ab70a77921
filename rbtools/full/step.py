"""One-sided obstacles: one wheel of one side of the whole rover pressed against a step,
the other side on its own ground, through the step-phase engine (:mod:`rbtools.step.phase`).

The statics (docs/model.md, "One-sided obstacles"):

* the pressed side's pose is the step-phase kernel's (the wheels ahead of the pressed one
  on top of the step, the others below); the other side's is its own on the contact
  heights ``other_heights`` (flat by default); the body pitch is the mean of the rockers'
  (ratio-1 differential) and its roll follows the pivots' heights (:func:`rbtools.full_pose`);
* the body's own equilibrium (generated ``full_body``, ``derive/full.py body_loads``):
  the differential puts the same torque ``tau = W_b x_cg / 2`` on both rockers; the
  pivots carry vertical loads ``P_L + P_R = W_b`` split by the roll balance of the whole
  rover, ``y_D (P_L - P_R) + rho_L - rho_R = W_b y_cg`` (``rho_s`` the roll moment of a
  side's wheel forces about its pivot line, zero when the wheels run in the pivots'
  planes);
* each side is then the half rover of the step-phase engine with the body load ``P_s`` at
  D and the moment ``tau`` (an effective half rover: ``m_body = P_s / g``,
  ``e = tau / P_s``, the kernel's existing inputs).  The pressed side's forces are affine
  in its spring moment and drives (the engine's map); through ``rho_L`` so is ``P_L``,
  and substituting it keeps the map affine and exact.  The other side stands still:
  vertical reactions (no drive, no longitudinal force), its spring at its own ``psi``
  with the same preload.

Assumptions: gravity straight down; each side balances its own longitudinal forces (the
body passes no longitudinal force from one side to the other, so the other side's drives
cannot help the pressed side); the yaw moment of the longitudinal forces (nonzero only
when a side's wheels have different half tracks) is taken by lateral wheel forces, not
modelled, and nothing couples the sides in yaw; both springs have the same preload.
With every wheel in its pivot's plane (one track, ``pivot_track`` = track) ``rho`` is zero,
``P_L`` does not depend on the climb's forces, and the problem decouples exactly into the
per-side problem of the effective half rover (``FullStepPreload.effective_side``).

Units: SI (m, N, N*m, rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions
from rbtools.full.model import FullPose, FullRover, full_pose, full_static_reactions, half_rover
from rbtools.kernels.runtime import scalar
from rbtools.pose import Pose, flat_pose, solve_pose
from rbtools.rover import Rover
from rbtools.spring import spring_moment
from rbtools.statics import static_reactions
from rbtools.step import joints
from rbtools.step.phase import Direction, Phase, check_wheel, column, step_phase
from rbtools.step.preload import DriveRule, PreloadBatch, min_preload, min_preload_of_phase
from rbtools.step.preload_lp import (
    DriveSplit,
    PreloadOptimum,
    check_lp_options,
    optimise_preload,
    optimise_preload_of_phases,
)
from rbtools.traction import Traction, as_traction

__all__ = [
    "FullStepPhase",
    "FullStepPreload",
    "FullStepOptimum",
    "full_min_preload",
    "full_optimise_preload",
    "full_step_phase",
]

_SIDES = ("left", "right")

#: the statics' assumptions, carried by every result
STATICS = (
    "gravity straight down",
    "pressed side: the step-phase engine's pose and forces (Eqs. 9-11)",
    "other side: standing still on its heights, vertical reactions, no drive",
    "body pitch = mean of the rockers' (ratio-1 differential), roll from the pivots",
    "each side balances its own longitudinal forces (none through the body)",
    "no yaw coupling through the body (lateral wheel forces not modelled)",
    "both springs with the same preload",
)


#: the smallest slack range (N*m) of a one-sided spring given its own branch; also the
#: balance (per N of weight) an answer must meet
_SLACK_MIN = 1e-6


def _side(side) -> int:
    if side not in _SIDES:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    return _SIDES.index(side)


def _effective(rover: FullRover, P: float, tau: float, preload: float = 0.0) -> Rover:
    """One side as a half rover carrying the body load ``P`` (N) at D with the moment
    ``tau`` (N*m): ``m_body = P / g``, ``e = tau / P``."""
    sd = rover.side
    if not P > 0:
        raise ValueError(f"pivot load {P!r} N must be > 0 for an effective half rover")
    return sd.with_(m_body=P / sd.g, e=tau / P, spring_preload=preload)


@dataclass(frozen=True)
class FullStepPhase:
    """One phase of the whole rover with ``wheel`` of ``side`` pressed against a step.

    Attributes
    ----------
    phase : Phase
        The pressed side's phase (one row) with the body's pivot load substituted: its
        ``q0``, ``J`` are the exact affine map of ``(M_k, F_A, F_B, F_C)`` to
        ``(N_A, N_B, N_C, t)`` for the whole rover (both springs with the preload
        ``M_k - dM``, ``dM = phase.spring_moment`` at zero preload).  Only ``q0``, ``J``
        and ``loads`` are substituted: ``phase.rover``, ``M_eq`` and ``b_eq`` are those of
        the effective half rover at the probe load the map was built from, not the
        whole rover's.
    side : "left" or "right"
    other_heights : (3,) m
        Contact heights of the other side's wheels (A, B, C).
    pose : FullPose
        The whole rover's pose (pressed side as the kernel's, the pressed wheel at its
        centre height r above the lower level).
    tau : float
        The differential's torque on each rocker (N*m).
    pivot_map : (5,)
        ``P_pressed = pivot_map[0] + pivot_map[1:] . (M_k, F_A, F_B, F_C)`` (N).
    body_weight, wheel_weight : float, N
    decoupled : bool
        Every wheel in its pivot's plane: the pivot load does not depend on the forces
        and the phase is the effective half rover's exactly.
    other_slack_below : float
        With a one-sided spring (``spring_one_sided``): the preload (N*m) below which the
        other side's spring is slack (its ``psi`` below ``psi0``: Eq. 14 would pull), 0
        otherwise.  The map holds for preloads at or above it; with
        ``other_spring_slack`` for preloads at or below it (the other side's spring
        moment zero).
    other_spring_slack : bool
        The branch of the one-sided spring the map was built for (see above).
    """

    phase: Phase
    side: str
    other_heights: tuple[float, float, float]
    pose: FullPose
    tau: float
    pivot_map: np.ndarray
    body_weight: float
    wheel_weight: float
    decoupled: bool
    _other: tuple = ()
    other_slack_below: float = 0.0
    other_spring_slack: bool = False

    @property
    def pressed(self) -> int:
        """Index of the pressed side: 0 left, 1 right."""
        return _side(self.side)

    def pivot_loads(self, z) -> tuple[float, float]:
        """(P_pressed, P_other) (N) at ``z = (M_k, F_A, F_B, F_C)``."""
        P = float(self.pivot_map[0] + self.pivot_map[1:] @ np.asarray(z, dtype=float))
        return P, self.body_weight - P

    def other_loads(self, P_other: float, preload: float) -> np.ndarray:
        """The other side's vertical reactions (A, B, C) (N) with pivot load ``P_other``
        and both springs at ``preload`` (N*m): the half-rover statics of its effective
        rover in its pose (Eq. 14 at its own psi)."""
        rover, pose_o = self._other
        R = static_reactions(
            _effective(rover, P_other, self.tau, preload), pose_o, "wheels", "contact", "report"
        )
        return np.array(R.vertical)


def _check_joint_limits(sd: Rover, pose: FullPose, pose_o, ho) -> None:
    """The other side's bogie within the rover's ``bogie_range`` and the rockers within
    ``rocker_range`` relative to the body (the differential turns the body by the mean
    of the rockers' turns ``theta4 - theta4_flat``: the left rocker by half their
    difference relative to it, the right by the opposite, as the MuJoCo model's joints
    ``rocker_L = -rocker_R``); a ``ValueError`` naming the limit otherwise (docs/model.md,
    "Joint limits")."""
    flat = flat_pose(sd)
    if sd.bogie_range is not None:
        t = float(joints.turn(pose_o.psi, flat.psi))
        if not joints.within(t, *sd.bogie_range):
            lo, hi = (math.degrees(v) for v in sd.bogie_range)
            raise ValueError(
                f"the other side on heights {tuple(float(v) for v in ho)} m turns its bogie "
                f"by {math.degrees(t):.4g} deg from its flat pose, outside bogie_range = "
                f"({lo:.4g}, {hi:.4g}) deg ({joints.BOGIE_LIMIT})"
            )
    if sd.rocker_range is not None:
        d4 = [float(joints.turn(pose.theta[s][1], flat.theta4)) for s in (0, 1)]
        q = (d4[0] - d4[1]) / 2  # the left rocker relative to the body
        if not joints.within(q, *sd.rocker_range):
            lo, hi = (math.degrees(v) for v in sd.rocker_range)
            raise ValueError(
                f"the rockers turn by {math.degrees(q):+.4g} deg (left) and "
                f"{-math.degrees(q):+.4g} deg (right) relative to the body, the left "
                f"outside rocker_range = ({lo:.4g}, {hi:.4g}) deg ({joints.ROCKER_LIMIT})"
            )


def _rho_row(ph: Phase, y: tuple[float, ...]) -> np.ndarray:
    """``rho = c . q`` of the pressed side, q = (N_A, N_B, N_C, t): the roll moment of its
    wheels' vertical forces about the pivot line (N*m), the pressed wheel's vertical
    force from the face (:meth:`Phase.face_force`)."""
    c = np.zeros(4)
    for i in range(3):
        if i != ph.j:
            c[i] = y[i] - y[3]
    for k, (N, T) in enumerate(((1.0, 0.0), (0.0, 1.0))):
        Nv, Tv = np.zeros((1, 3)), np.zeros((1, 3))
        Nv[0, ph.j], Tv[0, ph.j] = N, T
        fz = float(ph.face_force(Nv, Tv)[1][0])
        c[ph.j if k == 0 else 3] = (y[ph.j] - y[3]) * fz
    return c


def _check_other_heights(other_heights) -> np.ndarray:
    """The other side's contact heights (A, B, C) as a (3,) array (m), flat (zeros) for
    None; a ``ValueError`` unless they are three finite heights."""
    ho = np.zeros(3) if other_heights is None else np.asarray(other_heights, dtype=float)
    if ho.shape != (3,) or not np.isfinite(ho).all():
        raise ValueError(
            f"other_heights must be 3 finite heights (A, B, C) in m, got {other_heights!r}"
        )
    return ho


def _step_poses(
    rover: FullRover, wheel: str, H: float, d: Direction, k: int, ho: np.ndarray
) -> tuple[FullPose, Pose]:
    """The whole rover's pose with ``wheel`` of side ``k`` (0 left, 1 right) pressed
    against a step of height ``H`` (m) and the other side's wheels on the heights ``ho``
    (m, (A, B, C)), and the other side's own pose on ``ho`` (:func:`rbtools.solve_pose`).

    The pressed side's pose is the step-phase kernel's (at any load: the pose does not
    depend on it); both sides within their joint limits (:func:`_check_joint_limits`).

    Raises
    ------
    ValueError
        for a pose either side cannot reach or a joint beyond its limit.
    """
    sd = rover.side
    probe = step_phase(_effective(rover, 1.0, 0.0), wheel, H, d, "wheels", 0.0)
    probe.raise_invalid()
    if not probe.within_limits[0]:  # the pressed side's bogie stops, links clear
        raise probe.limit_error(0)
    hp = probe.heights(0)
    h6 = np.array([*hp, *ho] if k == 0 else [*ho, *hp])
    try:
        pose = full_pose(rover, h6)
    except ValueError as exc:
        raise ValueError(f"other side on heights {tuple(ho)} m: {exc}") from None
    th = pose.theta[k]
    if not np.allclose(th, probe.theta[0, [0, 3]], atol=1e-9):  # pragma: no cover
        raise RuntimeError("the step-phase pose and the full pose disagree")
    pose_o = solve_pose(sd, tuple(ho))
    _check_joint_limits(sd, pose, pose_o, ho)
    return pose, pose_o


def _other_slack_below(sd: Rover, pose_o: Pose, other_spring_slack: bool) -> float:
    """The preload (N*m) below which a one-sided spring of the other side is slack (its
    ``psi`` below ``psi0``: Eq. 14 would pull), 0 for a linear spring or one that is
    never slack; a ``ValueError`` when ``other_spring_slack`` asks for a slack branch
    that does not exist."""
    slack_below = 0.0
    if sd.spring_one_sided and sd.spring_k != 0:
        linear = sd.with_(spring_preload=0.0, spring_one_sided=False)
        slack_below = max(0.0, -spring_moment(linear, pose_o.psi))
    if other_spring_slack and not slack_below > 0:
        raise ValueError(
            "other_spring_slack: the other side's spring is never slack here (a linear "
            "spring, or its psi not below psi0)"
        )
    return slack_below


def _body_map(
    rover: FullRover, pose: FullPose, k: int, W_b: float
) -> tuple[float, float, float, float]:
    """The body's loads (generated ``full_body``) in the pose ``pose`` with side ``k``
    (0 left, 1 right) pressed and the body weight ``W_b`` (N), affine in the roll
    moments ``(rho_pressed, rho_other)`` (N*m) of the sides' wheel forces about their
    pivot lines.

    Returns
    -------
    P0, tau, gp, go : float
        ``P_pressed = P0 + gp rho_pressed + go rho_other`` (N, gp and go in 1/m) and the
        differential's torque ``tau`` on each rocker (N*m).
    """
    sd = rover.side
    y = rover.half_tracks

    def body(rho_p, rho_o):
        rho = (rho_p, rho_o) if k == 0 else (rho_o, rho_p)
        out = scalar("full_body").call(
            geom=sd.geometry,
            theta=pose.theta.ravel(),
            h=pose.h,
            alpha=pose.alpha,
            y=y,
            cg=rover.cg,
            W_b=[W_b],
            rho=rho,
        )
        return out[2 + k], out[4]

    P0, tau = body(0.0, 0.0)
    gp, go = body(1.0, 0.0)[0] - P0, body(0.0, 1.0)[0] - P0
    return P0, tau, gp, go


def _pressed_map(
    rover: FullRover, wheel: str, H: float, d: Direction, tau: float, s: float
) -> tuple[Phase, np.ndarray, np.ndarray, np.ndarray]:
    """The pressed side's forces ``q = (N_A, N_B, N_C, t)`` (N), affine in its pivot load
    P (N) at the differential's torque ``tau`` (N*m): the step phase of the effective half
    rover at the two loads ``s`` and ``2 s`` (N).

    Returns
    -------
    ph1 : Phase
        The phase at the load ``s``.
    a, b : (4,)
        ``q = a + b P + J z`` at the drives and spring moment ``z = (M_k, F_A, F_B, F_C)``:
        ``a`` in N, ``b = dq / dP`` (-).
    J : (4, 4)
        The phase's map of ``z`` (:attr:`Phase.J`, the same at every load).
    """
    ph1 = step_phase(_effective(rover, s, tau), wheel, H, d, "wheels", 0.0)
    ph2 = step_phase(_effective(rover, 2 * s, tau), wheel, H, d, "wheels", 0.0)
    ph1.raise_invalid()
    b = (ph2.q0[0] - ph1.q0[0]) / s  # d q / d P
    a = ph1.q0[0] - b * s  # q at P = 0
    return ph1, a, b, ph1.J[0]


def _other_rho_map(
    rover: FullRover, pose_o: Pose, tau: float, s: float, slack_below: float, slack: bool
) -> tuple[float, float, float]:
    """The other side's roll moment about its pivot line, affine in its pivot load P (N)
    and the preload M0 (N*m) on one branch of the spring law: ``rho_other = r0 + rP P +
    rM M0`` (N*m).

    On the slack branch (``slack``) the spring's moment is zero and ``rM = 0``;
    otherwise the line through two preloads at and above ``slack_below`` (N*m), exact
    there.  ``s`` is the probe pivot load (N), ``tau`` the differential's torque (N*m).

    Returns
    -------
    r0, rP, rM : float
        In N*m, m and - respectively.
    """
    y = rover.half_tracks

    def rho_other(P, M0):
        R = static_reactions(_effective(rover, P, tau, M0), pose_o, "wheels", "contact", "report")
        return sum((y[i] - y[3]) * R.vertical[i] for i in range(3))

    m1 = 0.0 if slack else slack_below
    r0 = rho_other(s, m1)
    rP = (rho_other(2 * s, m1) - r0) / s
    rM = 0.0 if slack else rho_other(s, m1 + 1.0) - r0
    r0 -= rP * s + rM * m1
    return r0, rP, rM


def full_step_phase(
    rover: FullRover,
    wheel: str,
    side: str = "left",
    step_height: float | None = None,
    other_heights=None,
    direction: Direction | str = asm.DIRECTION,
    *,
    other_spring_slack: bool = False,
) -> FullStepPhase:
    """``wheel`` of ``side`` pressed against a step of ``step_height`` (m, default r),
    the other side's wheels on contact heights ``other_heights`` (m, (A, B, C), default
    flat): the pressed side's exact affine force map for the whole rover.

    A one-sided spring (``spring_one_sided``) is piecewise linear in the preload: where
    the other side's ``psi`` lies below ``psi0`` its spring is slack for preloads below
    ``FullStepPhase.other_slack_below``.  The map is built for the branch at or above
    that preload, or with ``other_spring_slack=True`` for the one below it (the other
    side's spring moment zero); a linear spring has one branch.

    Raises
    ------
    ValueError
        for bad input, a pose either side cannot reach, or a pivot that the body would
        have to pull down (its centre of mass too far to the other side).
    """
    check_wheel(wheel)
    k = _side(side)
    d = Direction.of(direction)
    sd = rover.side
    H = sd.r if step_height is None else float(column("step_height", step_height, "m", True)[0])
    ho = _check_other_heights(other_heights)
    W_b, W_w = rover.m_body * sd.g, sd.m_wheel * sd.g
    y = rover.half_tracks
    pose, pose_o = _step_poses(rover, wheel, H, d, k, ho)
    slack_below = _other_slack_below(sd, pose_o, other_spring_slack)
    P0, tau, gp, go = _body_map(rover, pose, k, W_b)
    s = max(W_b / 2, W_w, 1e-3)  # the probe pivot load (N)
    ph1, a, b, J = _pressed_map(rover, wheel, H, d, tau, s)
    r0, rP, rM = _other_rho_map(rover, pose_o, tau, s, slack_below, other_spring_slack)
    # P = P0 + gp rho_p + go rho_o, rho_p = c . (a + b P + J z), rho_o = r0 + rP (W_b - P)
    # + rM M0 with M0 = M_k - dM: one linear equation for P, affine in z
    c = _rho_row(ph1, y)
    dM = float(ph1.spring_moment[0])
    den = 1.0 - gp * (c @ b) + go * rP
    p0 = (P0 + gp * (c @ a) + go * (r0 + rP * W_b - rM * dM)) / den
    pz = (gp * (c @ J) + go * rM * np.array([1.0, 0.0, 0.0, 0.0])) / den
    q0 = a + b * p0
    Jn = J + np.outer(b, pz)
    phase = replace(
        ph1,
        q0=q0[None, :],
        J=Jn[None],
        loads=(p0, W_w, tau / p0 if p0 else 0.0),
    )
    decoupled = all(v == y[3] for v in y[:3])
    return FullStepPhase(
        phase,
        _SIDES[k],
        tuple(float(v) for v in ho),
        pose,
        float(tau),
        np.concatenate([[p0], pz]),
        W_b,
        W_w,
        decoupled,
        (rover, pose_o),
        slack_below,
        bool(other_spring_slack),
    )


def _residuals(fp: FullStepPhase, M0: float, drives) -> dict:
    """Balance residuals of the whole rover at preload ``M0`` and ``drives`` (N): the
    vertical force, the roll moment about x and each side's own pivot load against the
    body's (N, N*m)."""
    ph, k = fp.phase, fp.pressed
    Mk = M0 + float(ph.spring_moment[0])
    z = np.array([Mk, *np.asarray(drives, dtype=float)])
    z[1 + ph.j] = 0.0
    N, T = ph.forces(z[None, 1:], np.array([Mk]))
    _, fz = ph.face_force(N, T)
    Fz = N[0].copy()
    Fz[ph.j] = fz[0]
    P, Po = fp.pivot_loads(z)
    Zo = fp.other_loads(Po, M0)
    rover = fp._other[0]
    y = rover.half_tracks
    W = fp.body_weight + 6 * fp.wheel_weight
    sign = (1.0, -1.0) if k == 0 else (-1.0, 1.0)
    roll = sign[0] * sum(y[i] * Fz[i] for i in range(3)) + sign[1] * sum(
        y[i] * Zo[i] for i in range(3)
    )
    x_cg_y = float(
        scalar("full_body").call(
            geom=rover.side.geometry,
            theta=fp.pose.theta.ravel(),
            h=fp.pose.h,
            alpha=fp.pose.alpha,
            y=y,
            cg=rover.cg,
            W_b=[fp.body_weight],
            rho=(0.0, 0.0),
        )[1]
    )
    return {
        "vertical_N": float(Fz.sum() + Zo.sum() - W),
        "roll_Nm": float(roll - fp.body_weight * x_cg_y),
        "pressed_side_N": float(Fz.sum() - 3 * fp.wheel_weight - P),
        "other_side_N": float(Zo.sum() - 3 * fp.wheel_weight - Po),
    }


@dataclass(frozen=True)
class FullStepPreload:
    """:func:`full_min_preload`'s answer with the forces at that instant.

    Attributes
    ----------
    preload : float
        Minimum preload ``M_k0`` of both springs (N*m).
    wheel, side : the pressed wheel and its side
    drives : (F_A, F_B, F_C)
        The pressed side's drives (N; the pressed wheel's entry 0).
    normal : (6,)
        Loads of (A_L, B_L, C_L, A_R, B_R, C_R) (N): the pressed wheel's entry is the
        normal force of its contact with the step (the horizontal face push for a step at
        least r tall, along the edge's normal for a lower one), the others' the normal
        reactions.
    face_friction_needed : float
        The friction the step gives the pressed wheel along its contact's tangent (N;
        vertical for a step at least r tall).
    pivot_loads : (P_L, P_R)
        The body's vertical loads on the left and right pivots (N).
    differential_torque : float
        The torque on each rocker (N*m).
    body_pitch, body_roll : float, rad
    half_rover : float or None
        :func:`rbtools.min_preload` of :func:`rbtools.half_rover` (one side, half the body,
        the same options; None where it raises, with the reason in ``half_rover_error``).
    effective_side : Rover
        The pressed side's effective half rover at the answer (``m_body = P / g``,
        ``e = tau / P``); when ``decoupled`` its :func:`rbtools.min_preload` is this answer.
    decoupled : bool
    residuals : dict
        Balance residuals of the whole rover at the answer (N, N*m).
    statics : tuple of str
        The statics' assumptions (:data:`STATICS`).
    assumptions : Assumptions
    """

    preload: float
    wheel: str
    side: str
    drives: tuple[float, float, float]
    normal: np.ndarray
    face_friction_needed: float
    pivot_loads: tuple[float, float]
    differential_torque: float
    body_pitch: float
    body_roll: float
    half_rover: float | None
    half_rover_error: str | None
    effective_side: Rover
    decoupled: bool
    residuals: dict
    statics: tuple[str, ...]
    assumptions: Assumptions

    @property
    def preload_nmm(self) -> float:
        """:attr:`preload` in N*mm."""
        return 1000.0 * self.preload


def _frictions(friction, face_friction):
    tr = as_traction(friction)
    if face_friction is None:
        return tr, tr.friction
    if isinstance(face_friction, bool) or not isinstance(face_friction, (int, float)):
        raise ValueError(f"face_friction must be a friction coefficient, got {face_friction!r}")
    try:
        ff = as_traction(float(face_friction)).friction
    except ValueError as exc:
        raise ValueError(f"face_friction: {exc}") from None
    return tr, ff


def _flat_map(rover: FullRover, fp: FullStepPhase):
    """The pressed side's flat-ground loads ``fc + fs M_k0`` (N) before the engagement
    (the first phase's pose, every wheel on the ground, vertical reactions of the whole
    rover: :func:`rbtools.full_static_reactions` at two preloads on the branch of the
    spring law ``fp`` was built for, :attr:`FullStepPhase.other_spring_slack`)."""
    t = fp.other_slack_below
    M1, M2 = (0.0, t) if fp.other_spring_slack else (t, t + 1.0)
    Z = [
        full_static_reactions(rover.with_(side=rover.side.with_(spring_preload=M)), fp.pose).normal
        for M in (M1, M2)
    ]
    k = fp.pressed
    fs = (Z[1][3 * k : 3 * k + 3] - Z[0][3 * k : 3 * k + 3]) / (M2 - M1)
    return Z[0][3 * k : 3 * k + 3] - fs * M1, fs


def _other_check(fp: FullStepPhase, M0: float, z, what: str) -> np.ndarray:
    Po = fp.pivot_loads(z)[1]
    if not Po > 0:
        raise ValueError(
            f"{what}: the body would pull the other side's pivot down (P = {Po:.4g} N): "
            "its centre of mass lies too far to the pressed side"
        )
    Zo = fp.other_loads(Po, M0)
    if (Zo <= 0).any():
        i = int(np.argmin(Zo))
        w = "ABC"[i] + ("_R" if fp.pressed == 0 else "_L")
        raise ValueError(f"{what} lifts wheel {w} of the other side (load {Zo[i]:.4g} N <= 0)")
    return Zo


def _six(fp: FullStepPhase, q, Zo) -> np.ndarray:
    out = np.empty(6)
    k = fp.pressed
    out[3 * k : 3 * k + 3] = q[:3]
    out[3 * (1 - k) : 3 * (1 - k) + 3] = Zo
    return out


def _first_wheel(wheel: str | None, d: Direction) -> str:
    """The wheel first against the step with direction ``d`` (``wheel`` None), or a
    ``ValueError`` when ``wheel`` is another one (the later phases are in
    :func:`full_optimise_preload`)."""
    first = d.order[0]
    if wheel is None:
        wheel = first
    check_wheel(wheel)
    if wheel != first:
        raise ValueError(
            f"wheel {wheel!r} is not the first against the step with direction {d.value!r} "
            f"(that is {first!r}); the later phases are in full_optimise_preload"
        )
    return wheel


def _phase_min_preload(
    rover: FullRover,
    fp: FullStepPhase,
    tr: Traction,
    ff: float,
    tr0: Traction | None,
    drive_rule: DriveRule,
    invalid: str,
) -> PreloadBatch:
    """:func:`rbtools.step.preload.min_preload_of_phase` of the pressed side's phase of
    ``fp`` with its flat-ground loads (:func:`_flat_map`), ground friction ``tr`` and
    face friction ``ff`` (-); ``invalid`` "raise" or "mask" (an answer-less phase marked
    invalid)."""
    return min_preload_of_phase(
        fp.phase,
        *_flat_map(rover, fp),
        np.array([tr.friction]),
        np.array([ff]),
        tr0,
        drive_rule,
        False,
        invalid,
    )


def _min_preload_on_its_branch(
    rover: FullRover,
    wheel: str,
    side: str,
    step_height: float | None,
    other_heights,
    d: Direction,
    tr: Traction,
    ff: float,
    tr0: Traction | None,
    drive_rule: DriveRule,
) -> tuple[FullStepPhase, PreloadBatch]:
    """The least preload with the map of the branch of the other side's spring law it
    lies on.

    With a one-sided spring slack on the other side below ``other_slack_below`` (N*m)
    the slack branch's answer is taken when it lies there (a kink below
    :data:`_SLACK_MIN` moves the answer's balance by less than that moment); otherwise
    the answer of the branch at and above the kink, which must not lie below it.

    Returns
    -------
    fp : FullStepPhase
        The phase of the branch of the answer.
    b : PreloadBatch
        Its answer (one row, :func:`rbtools.step.preload.min_preload_of_phase`).

    Raises
    ------
    ValueError
        as :func:`full_step_phase`, when the pressed side has no answer, or when the
        answer lies below the kink where the slack branch has none.
    """
    fp = full_step_phase(rover, wheel, side, step_height, other_heights, d)
    b = None
    if fp.other_slack_below > _SLACK_MIN:
        fs_ = full_step_phase(
            rover, wheel, side, step_height, other_heights, d, other_spring_slack=True
        )
        bs = _phase_min_preload(rover, fs_, tr, ff, tr0, drive_rule, "mask")
        if bs.valid[0] and float(bs.preload[0]) <= fp.other_slack_below:
            fp, b = fs_, bs
    if b is None:
        b = _phase_min_preload(rover, fp, tr, ff, tr0, drive_rule, "raise")
        if float(b.preload[0]) < fp.other_slack_below - _SLACK_MIN:
            # below the kink the other spring is slack, where the slack branch has no answer
            why = bs.error(0) or f"its least preload lies above {fp.other_slack_below:.6g} N*m"
            raise ValueError(
                f"with the other side's one-sided spring slack (preload below "
                f"{1000 * fp.other_slack_below:.4g} N*mm): {why}"
            )
    return fp, b


def _half_rover_min_preload(
    rover: FullRover, friction, face_friction, drive_rule: DriveRule, step_height, d: Direction
) -> tuple[float | None, str | None]:
    """:func:`rbtools.min_preload` (N*m) of :func:`rbtools.half_rover` with the same
    options, and None; or None and the reason where it raises a ``ValueError``."""
    half, half_err = None, None
    try:
        half = min_preload(
            half_rover(rover),
            friction,
            face_friction=face_friction,
            drive_rule=drive_rule,
            step_height=step_height,
            direction=d,
        )
    except ValueError as exc:
        half_err = str(exc)
    return half, half_err


def _balanced_residuals(fp: FullStepPhase, M0: float, drives, weight: float) -> dict:
    """:func:`_residuals` at the answer (preload ``M0`` in N*m, ``drives`` in N), checked:
    every one within :data:`_SLACK_MIN` of the weight ``weight`` (N, at least 1 N)."""
    res = _residuals(fp, M0, drives)
    worst = max(abs(v) for v in res.values())
    if not worst <= _SLACK_MIN * max(weight, 1.0):  # pragma: no cover - a broken map
        raise RuntimeError(f"the whole rover does not balance at the answer: {res}")
    return res


def _min_preload_assumptions(
    rover: FullRover, fp: FullStepPhase, tr: Traction, ff: float, d: Direction, rule: str
) -> Assumptions:
    """The assumptions of :func:`full_min_preload`'s answer (SI units; ``weight`` the
    whole rover's, N; ``rule`` the drive rule used)."""
    return Assumptions(
        mass_model="wheels",
        line="contact",
        direction=d.value,
        step_height=float(fp.phase.step_height[0]),
        friction=tr.friction,
        cohesion_force=tr.cohesion * tr.contact_area,
        face_friction=ff,
        weight=rover.weight,
        drive_rule=rule,
        spring_k=rover.side.spring_k,
        spring_one_sided=rover.side.spring_one_sided,
    )


def full_min_preload(
    rover: FullRover,
    wheel: str | None = None,
    side: str = "left",
    step_height: float | None = None,
    friction: float | Traction | None = None,
    *,
    other_heights=None,
    face_friction: float | None = None,
    drive_rule: DriveRule = asm.DRIVE_RULE,
    direction: Direction | str = asm.DIRECTION,
) -> FullStepPreload:
    """The least preload of both springs that lets the first wheel of ``side`` start to
    climb a step while the other side stands on ``other_heights`` (Eq. 10 as an equality,
    the drives by ``drive_rule``; :func:`rbtools.min_preload` for the whole rover).

    Parameters
    ----------
    rover : FullRover
    wheel : str, optional
        The first wheel against the step: A with the bogie forward, C with the rocker
        forward (the default; any other wheel is not the first and raises).
    side : "left" (default) or "right"
    step_height : float, optional
        Step height (m), default r.
    friction : float or Traction
        Wheel-ground traction (Eq. 9), required.
    other_heights : (3,), optional
        Contact heights (m) of the other side's A, B, C, default flat.
    face_friction, drive_rule, direction
        As :func:`rbtools.min_preload`.

    Returns
    -------
    FullStepPreload
        With the half rover's answer beside it.

    Raises
    ------
    ValueError
        for bad input, a pose either side cannot reach, or when no preload makes the step
        climbable (the pressed side's reason, or the other side losing a wheel).
    """
    d = Direction.of(direction)
    wheel = _first_wheel(wheel, d)
    if friction is None:
        raise ValueError("friction is required (a coefficient or a Traction)")
    tr, ff = _frictions(friction, face_friction)
    tr0 = tr if isinstance(friction, Traction) else None
    fp, b = _min_preload_on_its_branch(
        rover, wheel, side, step_height, other_heights, d, tr, ff, tr0, drive_rule
    )
    M0 = float(b.preload[0])
    drives = b.drives[0]
    z = np.array([M0 + float(fp.phase.spring_moment[0]), *drives])
    what = f"the preload needed (M_k0 = {1000 * M0:.4g} N*mm)"
    Zo = _other_check(fp, M0, z, what)
    q = b.normal[0]
    P, Po = fp.pivot_loads(z)
    half, half_err = _half_rover_min_preload(
        rover, friction, face_friction, drive_rule, step_height, d
    )
    k = fp.pressed
    res = _balanced_residuals(fp, M0, drives, rover.weight)
    a = _min_preload_assumptions(rover, fp, tr, ff, d, str(b.rule_used[0]))
    return FullStepPreload(
        preload=M0,
        wheel=wheel,
        side=fp.side,
        drives=tuple(float(v) for v in drives),
        normal=_six(fp, q, Zo),
        face_friction_needed=float(q[3]),
        pivot_loads=(P, Po) if k == 0 else (Po, P),
        differential_torque=fp.tau,
        body_pitch=fp.pose.body_pitch,
        body_roll=fp.pose.body_roll,
        half_rover=half,
        half_rover_error=half_err,
        effective_side=_effective(rover, P, fp.tau),
        decoupled=fp.decoupled,
        residuals=res,
        statics=STATICS,
        assumptions=a,
    )


@dataclass(frozen=True)
class FullStepOptimum:
    """:func:`full_optimise_preload`'s answer.

    Attributes
    ----------
    optimum : PreloadOptimum
        The pressed side's linear programme over the three phases (``preload`` the
        preload of both springs, N*m; margins, drives and active constraints per phase).
    side : str
    pivot_loads : dict
        Phase -> (P_L, P_R) (N) at the optimum.
    other_loads : dict
        Phase -> the other side's loads (A, B, C) (N) at the optimum.
    differential_torque : dict
        Phase -> the differential's torque on each rocker (N*m): ``W_b x_cg / 2`` with
        the centre of mass carried by that phase's body pitch and roll.
    body_attitude : dict
        Phase -> (pitch, roll) of the body (rad).
    half_rover : PreloadOptimum or None
        :func:`rbtools.optimise_preload` of :func:`rbtools.half_rover` with the same
        options (None where it raises, the reason in ``half_rover_error``).
    decoupled : bool
        Every phase decoupled (see :class:`FullStepPhase`).
    statics : tuple of str
    """

    optimum: PreloadOptimum
    side: str
    pivot_loads: dict
    other_loads: dict
    differential_torque: dict
    body_attitude: dict
    half_rover: PreloadOptimum | None
    half_rover_error: str | None
    decoupled: bool
    statics: tuple[str, ...]

    @property
    def preload(self) -> float:
        """The optimal preload of both springs (N*m)."""
        return self.optimum.preload

    @property
    def assumptions(self) -> Assumptions:
        """The assumptions of the optimum (``weight`` the whole rover's, N)."""
        return self.optimum.assumptions


def full_optimise_preload(
    rover: FullRover,
    friction: float | Traction,
    side: str = "left",
    step_height: float | None = None,
    *,
    other_heights=None,
    face_friction: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    max_disparity: float = 1.0,
    drive_split: DriveSplit = "free",
    preload_bounds: tuple[float, float] = (0.0, math.inf),
    max_drive: float = math.inf,
    allow_infeasible: bool = False,
    solver: str = "highs",
) -> FullStepOptimum:
    """The preload of both springs (and the pressed side's drives) that maximises the
    smallest grip margin over the three phases of a one-sided climb
    (:func:`rbtools.optimise_preload` for the whole rover): each phase is the pressed
    side's exact affine map with the body's pivot load substituted
    (:func:`full_step_phase`), the flat-ground disparity that of the pressed side's
    three loads against a third of their sum.  The other side's loads are checked at
    the optimum.

    Parameters
    ----------
    As :func:`rbtools.optimise_preload` and :func:`full_min_preload`.

    Raises
    ------
    ValueError
        as :func:`rbtools.optimise_preload`, or when the other side loses a wheel at the
        optimum.
    """
    d = Direction.of(direction)
    if rover.side.spring_one_sided:
        raise ValueError("full_optimise_preload needs spring_one_sided=False (a linear spring)")
    tr, ff = _frictions(friction, face_friction)
    md, (lo, hi) = check_lp_options(max_disparity, preload_bounds, max_drive, drive_split, solver)
    fps = [full_step_phase(rover, w, side, step_height, other_heights, d) for w in d.order]
    fc, fs = _flat_map(rover, fps[0])
    opt = optimise_preload_of_phases(
        [fp.phase for fp in fps],
        fc,
        fs,
        float(fc.sum()),
        tr,
        ff,
        md,
        drive_split,
        (lo, hi),
        max_drive,
        allow_infeasible,
        solver,
        rover.side.spring_k,
    )
    # the disparity refers to the pressed side's flat loads; the weight is the rover's
    opt = replace(opt, assumptions=replace(opt.assumptions, weight=rover.weight))
    M0 = opt.preload
    pivots, others = {}, {}
    for fp in fps:
        label = f"{fp.phase.wheel} pressed"
        z = np.array([opt.spring_moments[label], *opt.drives[label]])
        Zo = _other_check(fp, M0, z, f"{label}: the optimal preload (M_k0 = {1000 * M0:.4g} N*mm)")
        P, Po = fp.pivot_loads(z)
        pivots[label] = (P, Po) if fp.pressed == 0 else (Po, P)
        others[label] = tuple(float(v) for v in Zo)
    half, half_err = None, None
    try:
        half = optimise_preload(
            half_rover(rover),
            friction,
            face_friction=face_friction,
            step_height=step_height,
            direction=d,
            max_disparity=max_disparity,
            drive_split=drive_split,
            preload_bounds=preload_bounds,
            max_drive=max_drive,
            allow_infeasible=allow_infeasible,
            solver=solver,
        )
    except ValueError as exc:
        half_err = str(exc)
    labels = [f"{fp.phase.wheel} pressed" for fp in fps]
    return FullStepOptimum(
        opt,
        fps[0].side,
        pivots,
        others,
        {lb: fp.tau for lb, fp in zip(labels, fps)},
        {lb: (fp.pose.body_pitch, fp.pose.body_roll) for lb, fp in zip(labels, fps)},
        half,
        half_err,
        all(fp.decoupled for fp in fps),
        STATICS,
    )
