"""The rover at rest in MuJoCo, for the cross-checks with the statics: :func:`settle`
(a half rover's model on contact heights or a slope, against
:func:`rbtools.static_reactions`) and :func:`settle_full` (the whole rover on any six
contact heights under a gravity of any direction, against
:func:`rbtools.full_static_reactions`; :mod:`rbtools.dynamics.whole`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rbtools.dynamics.mjcf import Box, Terrain, spring_torque, to_model_frame
from rbtools.dynamics.model import (
    bad_state_warnings,
    build_model,
    contact_force_vectors,
    import_mujoco,
    mujoco_messages,
    set_pose,
    wheel_contacts,
)
from rbtools.dynamics.params import DynamicsParams
from rbtools.full.model import FullPose, FullRover, full_pose
from rbtools.pose import Profile, flat_pose, pose_on_profile, solve_pose
from rbtools.rover import Rover


# -- settling at rest (statics cross-check) ------------------------------------------
@dataclass(frozen=True)
class Settled:
    """Wheel normal forces (N) of the rover at rest, averaged over the final window."""

    normal: np.ndarray  # per wheel (wheel_names(variant) order)
    vertical: np.ndarray
    wheels: tuple[str, ...]
    weight: float  # N, of the simulated model (all bodies)
    residual_speed: float  # max |qvel| at the end (rad/s or m/s)
    max_sinkage: float  # m


def settle(
    rover: Rover,
    h: tuple[float, float, float] = (0.0, 0.0, 0.0),
    slope: float = 0.0,
    variant: str = "planar",
    params: DynamicsParams | None = None,
    friction: float = 1.0,
    lock_wheels: bool | None = None,
    duration: float = 1.5,
    window: float = 0.3,
) -> Settled:
    """Let the rover come to rest and measure the wheel normal forces.

    Either wheels on horizontal surfaces at contact heights ``h`` (m; blocks are added
    under the raised wheels), or a uniform ``slope`` (rad, rising toward +x).  On
    horizontal surfaces the wheels turn freely (no motor torque: each contact force
    passes through the wheel centre, as in the paper's tables); on a slope they are
    locked (wheel and link one body).

    Returns
    -------
    Settled
    """
    mj = import_mujoco()
    p = params or DynamicsParams()
    if slope != 0.0 and any(v != 0 for v in h):
        raise ValueError("settle: give either contact heights h or a slope, not both")
    if lock_wheels is None:
        lock_wheels = slope != 0.0
    if slope != 0.0:
        pose = pose_on_profile(rover, Profile.slope(slope), 0.0)
        terrain = Terrain(slope=slope)
    else:
        pose = solve_pose(rover, h)
        xs = [pose.A[0], pose.B[0], pose.C[0]]
        boxes = []
        for i, hi in enumerate(h):
            if hi > 0:  # a block under the wheel, up to half-way to its neighbours
                x0 = 0.5 * (xs[i - 1] + xs[i]) if i > 0 else xs[i] - 0.5
                x1 = 0.5 * (xs[i] + xs[i + 1]) if i < 2 else xs[i] + 0.5
                boxes.append(Box(x0, x1, hi))
        terrain = Terrain(tuple(boxes))
    hd = build_model(rover, p, terrain, variant, friction, lock_wheels)
    m, d = hd.model, hd.data
    set_pose(hd, rover, pose, variant)
    nsteps = int(round(duration / p.timestep))
    nwin = max(1, int(round(window / p.timestep)))
    fsum = np.zeros(len(hd.wheels))
    zsum = np.zeros(len(hd.wheels))
    cnt = 0
    const_spring = rover.spring_one_sided or rover.spring_k == 0
    zmin = math.inf
    with mujoco_messages() as messages:
        for k in range(nsteps):
            if const_spring:
                q = d.qpos[hd.bogie_qpos]
                d.qfrc_applied[hd.bogie_dofs] = [spring_torque(rover, float(qi)) for qi in q]
            mj.mj_step(m, d)
            if k >= nsteps - nwin:
                fn, fz = wheel_contacts(hd)
                fsum += fn
                zsum += fz
                cnt += 1
                wz = d.xpos[hd.wheel_bodies][:, 2]
                zmin = min(zmin, float(np.min(wz - np.array([h[i % 3] for i in range(len(wz))]))))
    _check_state("settle", d, p, messages)
    weight = float(np.sum(m.body_mass)) * rover.g
    sink = max(0.0, rover.r - zmin) if slope == 0.0 else math.nan
    return Settled(fsum / cnt, zsum / cnt, hd.wheels, weight, float(np.max(np.abs(d.qvel))), sink)


def _check_state(what: str, d, p: DynamicsParams, messages) -> None:
    """ValueError when MuJoCo counted a NaN/Inf/huge-value warning in a rest (the
    rest's numbers would be those of a reset model)."""
    bad = bad_state_warnings(d)
    if bad:
        said = "; ".join(dict.fromkeys(messages)) or ", ".join(bad)
        raise ValueError(
            f"{what}: the MuJoCo state went bad ({said}); the integration with timestep "
            f"= {p.timestep:.6g} s (DynamicsParams.timestep) diverged: use a smaller "
            "timestep, or check the rover's spring_k, masses and the contact solref"
        )


# -- the whole rover at rest (the cross-check with rbtools.full.model, rbtools.dynamics.whole) --
WHEEL_RULES = ("parallel", "free", "locked")


@dataclass(frozen=True)
class SettledFull:
    """The whole rover at rest in MuJoCo (per-wheel arrays in :data:`FULL_WHEELS` order,
    forces averaged over the final window).

    Attributes
    ----------
    normal : (6,) N
        Contact force normal to the ground (summed over the wheel's contacts).
    force : (6, 3) N
        Whole contact force on each wheel, in the rover frame (x forward, y left, z up
        of the level ground).
    min_normal : (6,) N
        Smallest normal force of each wheel over the final window (0: it lost contact).
    weight : float
        Weight of the simulated model (all bodies), N.
    gravity : (3,)
        Unit vector of gravity in the rover frame.
    body_pitch, body_roll : float
        The chassis' pitch (nose up) and roll (left side up), rad, at the end.
    rocker : (2,)
        Pitch (nose up) of the left and right rocker from the flat pose, rad.
    residual_speed : float
        Largest |qvel| at the end (rad/s or m/s).
    max_sinkage : float
        Deepest penetration of a wheel into its support over the final window (m).
    gap : (6,) m
        Height of each wheel's lowest point above its support at the end (negative: the
        contact's penetration): a wheel that lifted stands clear.
    turned : float
        Angle (rad) by which the chassis turned from its starting attitude (a rover that
        tips or slides away turns).
    wheels : str
        The wheel rule ("parallel", "free" or "locked").
    """

    normal: np.ndarray
    force: np.ndarray
    min_normal: np.ndarray
    weight: float
    gravity: np.ndarray
    body_pitch: float
    body_roll: float
    rocker: np.ndarray
    residual_speed: float
    max_sinkage: float
    gap: np.ndarray
    turned: float
    wheels: str


def _blocks(rover: FullRover, pose: FullPose, h: np.ndarray) -> tuple[Box, ...]:
    """A block under each raised wheel (model frame): its top at the wheel's contact
    height, reaching half-way to the wheel's neighbours on its side and half-way to the
    rover's middle."""
    C = to_model_frame(rover, pose.contacts)
    boxes = []
    for i, hi in enumerate(h):
        if hi <= 0:
            continue
        k, j = divmod(i, 3)
        xs = C[3 * k : 3 * k + 3, 0]
        gaps = [abs(xs[j] - xs[n]) / 2 for n in (j - 1, j + 1) if 0 <= n < 3]
        lo = 0.5 * (xs[j - 1] + xs[j]) if j > 0 else xs[j] - min(gaps)
        hi_x = 0.5 * (xs[j] + xs[j + 1]) if j < 2 else xs[j] + min(gaps)
        x0, x1 = sorted((lo, hi_x))
        y, half = C[i, 1], abs(C[i, 1]) / 2
        boxes.append(Box(x0, x1, float(hi), y - half, y + half))
    return tuple(boxes)


def _quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    )


def _place(hd, rover: FullRover, pose: FullPose, lift: float) -> None:
    """Initial state: the chassis at the pivots' midpoint of ``pose`` with its pitch and
    roll, the rockers and bogies at the pose's angles (the differential holds), at rest,
    ``lift`` (m) above it."""
    mj = import_mujoco()
    m, d = hd.model, hd.data
    mj.mj_resetData(m, d)
    Dm = to_model_frame(rover, pose.D.mean(axis=0))
    adr = m.jnt_qposadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, "root")]
    d.qpos[adr : adr + 3] = (Dm[0], Dm[1], Dm[2] + lift)
    # rover frame -> model frame: roll (left up) about -x, pitch (nose up) about +y
    r, p = pose.body_roll, pose.body_pitch
    q = _quat_mul(
        (math.cos(r / 2), -math.sin(r / 2), 0.0, 0.0), (math.cos(p / 2), 0.0, math.sin(p / 2), 0.0)
    )
    d.qpos[adr + 3 : adr + 7] = q
    psi0 = flat_pose(rover.side).psi
    for k, s in enumerate("LR"):
        j = mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"rocker_{s}")
        # joint angles count counter-clockwise in the planar drawing: minus the pitch
        d.qpos[m.jnt_qposadr[j]] = -(pose.rocker[k] - pose.body_pitch)
        d.qpos[hd.bogie_qpos[k]] = pose.psi[k] - psi0
    mj.mj_forward(m, d)


def _attitude(R: np.ndarray) -> tuple[float, float]:
    """(pitch nose up, roll left up) of a model-frame rotation Rot(x, -roll) Rot(y, pitch)."""
    R = R.reshape(3, 3)
    roll = math.atan2(-R[2, 1], R[1, 1])
    cr, sr = math.cos(roll), math.sin(roll)
    return math.atan2(-R[2, 0] * cr - R[1, 0] * sr, R[0, 0]), roll


def settle_full(
    rover: FullRover,
    h=None,
    gravity=None,
    params: DynamicsParams | None = None,
    friction: float = 2.0,
    wheels: str = "parallel",
    duration: float = 1.5,
    window: float = 0.3,
    lift: float = 2e-5,
    damping_time: float = 0.05,
) -> SettledFull:
    """Let the whole rover come to rest and measure its wheel forces.

    Parameters
    ----------
    rover : FullRover
    h : (6,), optional
        Contact heights (m) in :data:`FULL_WHEELS` order: a block under each raised
        wheel; default all 0.
    gravity : (3,), optional
        Direction of gravity in the rover frame (x forward, y left, z up of the ground),
        as :func:`rbtools.full_static_reactions`; default straight down.  E.g.
        :func:`rbtools.full.model.slope_gravity` for a uniform slope.
    params : DynamicsParams, optional
        Default :meth:`DynamicsParams.crosscheck` (sphere wheels, link masses on the
        axles).
    friction : float
        Wheel friction coefficient (large enough that nothing slides).
    wheels : "parallel" (default), "free" or "locked"
        "parallel": free wheels with the brake torque that makes each longitudinal
        contact force the statics' share ``F_x = N u_x / u_z`` of the normal force N
        (zero on level ground and cross slopes: free wheels); "free": no torque;
        "locked": every wheel held at its angle (joint equality).
    duration, window : float
        Simulated time and the final averaging window (s).
    lift : float
        The rover starts this far (m) above the quasi-static pose and settles onto the
        ground.
    damping_time : float
        Time constant (s) of a viscous damping on the wheel joints that stops the rover
        rolling (no torque at rest).

    Returns
    -------
    SettledFull
    """
    import_mujoco()
    if wheels not in WHEEL_RULES:
        raise ValueError(f"wheels must be one of {WHEEL_RULES}, got {wheels!r}")
    if not isinstance(rover, FullRover):
        raise ValueError(f"rover must be a FullRover, got {rover!r}")
    p = params or DynamicsParams.crosscheck()
    H = _contact_heights(h)
    pose = full_pose(rover, H)
    u = _gravity_direction(gravity)
    um = np.array([-u[0], -u[1], u[2]])  # in the model frame
    terrain = Terrain(_blocks(rover, pose, H), gravity=tuple(um))
    hd = build_model(rover, p, terrain, "full", friction, lock_wheels=(wheels == "locked"))
    m, d = hd.model, hd.data
    sd = rover.side
    mass = float(np.sum(m.body_mass))
    if damping_time > 0:  # the rover rolling at v: 6 c v / r^2 = mass v / damping_time
        m.dof_damping[hd.wheel_dofs] = mass * sd.r**2 / (6 * damping_time)
    _place(hd, rover, pose, lift)
    adr = m.jnt_qposadr[m.body_jntadr[hd.root_body]]
    q0 = np.array(d.qpos[adr + 3 : adr + 7])
    ratio = _brake_ratio(um, wheels)
    nsteps = int(round(duration / p.timestep))
    nwin = max(1, int(round(window / p.timestep)))
    with mujoco_messages() as messages:
        fsum, Fsum, fmin, zmin = _settle_steps(hd, sd, ratio, H, nsteps, nwin)
    _check_state("settle_full", d, p, messages)
    F = Fsum / nwin
    pitch, roll = _attitude(np.asarray(d.xmat[hd.root_body]))
    return SettledFull(
        normal=fsum / nwin,
        force=np.column_stack([-F[:, 0], -F[:, 1], F[:, 2]]),
        min_normal=fmin,
        weight=mass * sd.g,
        gravity=u,
        body_pitch=pitch,
        body_roll=roll,
        rocker=_rocker_pitches(hd, pitch),
        residual_speed=float(np.max(np.abs(d.qvel))),
        max_sinkage=max(0.0, sd.r - zmin),
        gap=d.xpos[hd.wheel_bodies][:, 2] - H - sd.r,
        turned=_turned(q0, d.qpos[adr + 3 : adr + 7]),
        wheels=wheels,
    )


def _contact_heights(h) -> np.ndarray:
    """The six contact heights (m) of ``h`` (None: all 0) as floats; a ValueError unless
    they are six finite heights >= 0."""
    H = np.zeros(6) if h is None else np.asarray(h, dtype=float)
    if H.shape != (6,) or not np.all(np.isfinite(H)) or np.any(H < 0):
        raise ValueError(f"h must be 6 heights >= 0 (m), got {h!r}")
    return H


def _gravity_direction(gravity) -> np.ndarray:
    """The unit direction of ``gravity`` (rover frame; None: straight down); a
    ValueError unless it presses the rover onto its ground (z < 0)."""
    u = np.array([0.0, 0.0, -1.0]) if gravity is None else np.asarray(gravity, dtype=float)
    u = u / np.linalg.norm(u)
    if u[2] >= 0:
        raise ValueError(f"gravity must press the rover onto its ground, got {gravity!r}")
    return u


def _brake_ratio(um: np.ndarray, wheels: str) -> float:
    """The ratio F_x / N of the wheels' longitudinal to normal contact forces the brake
    holds: ``u_x / u_z`` of the model-frame gravity direction ``um`` for the "parallel"
    rule, else (and below 1e-12) 0, free wheels."""
    ratio = um[0] / um[2] if wheels == "parallel" else 0.0
    if abs(ratio) < 1e-12:  # e.g. cos(pi/2) of a cross slope: free wheels
        ratio = 0.0
    return ratio


def _settle_steps(hd, sd: Rover, ratio: float, H: np.ndarray, nsteps: int, nwin: int):
    """Step the settling whole rover ``nsteps`` times: the side's spring moment applied
    when MuJoCo's joint spring cannot give it (one-sided or k = 0), each wheel braked so
    that its longitudinal force is ``ratio`` times its normal force N (none for ratio =
    0).

    Returns
    -------
    fsum : (6,) the wheel normal forces (N) summed over the last ``nwin`` steps
    Fsum : (6, 3) the wheel contact force vectors (N, model frame) summed likewise
    fmin : (6,) the least normal force (N) over those steps
    zmin : float
        The least height (m) of a wheel centre over its support ``H`` (m) in them.
    """
    mj = import_mujoco()
    m, d = hd.model, hd.data
    const_spring = sd.spring_one_sided or sd.spring_k == 0
    fn = np.zeros(6)
    fsum, Fsum, fmin = np.zeros(6), np.zeros((6, 3)), np.full(6, np.inf)
    zmin = math.inf
    for k in range(nsteps):
        if const_spring:
            q = d.qpos[hd.bogie_qpos]
            d.qfrc_applied[hd.bogie_dofs] = [spring_torque(sd, float(qi)) for qi in q]
        if ratio != 0.0:
            # brake: the wheel's moment about its axle r F_x + tau = 0 with F_x = ratio N
            d.qfrc_applied[hd.wheel_dofs] = -sd.r * ratio * fn
        mj.mj_step(m, d)
        fn, _ = wheel_contacts(hd)
        if k >= nsteps - nwin:
            fsum += fn
            fmin = np.minimum(fmin, fn)
            Fsum += contact_force_vectors(hd)
            zmin = min(zmin, float(np.min(d.xpos[hd.wheel_bodies][:, 2] - H)))
    return fsum, Fsum, fmin, zmin


def _turned(q0: np.ndarray, q: np.ndarray) -> float:
    """The angle (rad) the chassis turned from quaternion ``q0`` to ``q``."""
    dot = abs(float(np.dot(q0, q)))
    return 2 * math.acos(min(1.0, dot / np.linalg.norm(q)))


def _rocker_pitches(hd, pitch: float) -> np.ndarray:
    """The world pitch (rad) of the left and right rockers: the chassis' ``pitch`` plus
    each rocker joint's angle (clockwise)."""
    mj = import_mujoco()
    m, d = hd.model, hd.data
    rock = []
    for s in "LR":
        j = mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"rocker_{s}")
        rock.append(pitch - float(d.qpos[m.jnt_qposadr[j]]))
    return np.array(rock)
