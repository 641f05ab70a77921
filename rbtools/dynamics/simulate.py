"""Run the MuJoCo rover: step-climbing scenarios (paper Section 6) and settled rests.

:func:`simulate` puts the full rover on flat ground with the chosen wheels against a
step of height r (or ``params.step_height``), drives the six DC motors with the paper's
law (:mod:`rbtools.dynamics.motors`) and classifies the run from its trajectory
(:func:`classify`).  :func:`settle` lets the rover come to rest on a step or slope
configuration and returns the wheel normal forces, for the cross-check with
:func:`rbtools.static_reactions`; :func:`settle_full` does the same for a
:class:`rbtools.FullRover` on any six contact heights under a gravity of any direction,
for the cross-check with :func:`rbtools.full_static_reactions`
(:mod:`rbtools.dynamics.whole`).

Directions
----------
``direction="bogie_forward"`` (default): travel toward -x, wheel order of contact with
the step A, B, C.  ``direction="rocker_forward"``: travel toward +x, wheel C first
(:class:`rbtools.step.phase.Direction`, as everywhere in rbtools).  ``start`` names the
leading wheels' position: "front" (the first wheels of the travel direction against the
step), "middle" (the middle wheels against it, the front ones on top), "rear" (the last
wheels against it, the others on top).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from rbtools.assumptions import DIRECTION
from rbtools.dynamics import cloop
from rbtools.dynamics.mjcf import Box, Terrain, mjcf, spring_torque, to_model_frame, wheel_names
from rbtools.dynamics.motors import (
    OMEGA_EPS,
    SpeedLoop,
    libm_exp,
    motor_step,
    reference_speed,
)
from rbtools.dynamics.params import DynamicsParams, GearMotor
from rbtools.full.model import FullPose, FullRover, full_pose
from rbtools.pose import Pose, Profile, flat_pose, pose_on_profile, solve_pose
from rbtools.rover import Rover
from rbtools.step.phase import Direction
from rbtools.traction import FRICTION_MAX

STARTS = ("front", "middle", "rear")
#: longest simulated time simulate() accepts (s): a day of rover time
DURATION_MAX = 86_400.0
DIRECTIONS = tuple(d.value for d in Direction)
#: contact heights (h_A, h_B, h_C) in units of the step height for each start, and the
#: index of the leading wheel (the one against the step)
_START_POSES = {
    ("bogie_forward", "front"): ((0, 0, 0), 0),
    ("bogie_forward", "middle"): ((1, 0, 0), 1),
    ("bogie_forward", "rear"): ((1, 1, 0), 2),
    ("rocker_forward", "front"): ((0, 0, 0), 2),
    ("rocker_forward", "middle"): ((0, 0, 1), 1),
    ("rocker_forward", "rear"): ((0, 1, 1), 0),
}


def _mujoco():
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - the dynamics extra is missing
        raise ImportError("rbtools.simulate needs MuJoCo: pip install 'rbtools[dynamics]'") from exc
    return mujoco


# -- classification ------------------------------------------------------------------
#: the thresholds of :func:`classify`, each written only here
#: climbed: every leading wheel centre over the step's top and this many r above it
CLIMB_CLEARANCE = 0.75
#: stuck: less forward travel than this many r over the final window
STUCK_PROGRESS = 0.05
#: wheels slipping: slip ratio ``1 - dx / (omega r dt)`` above this
SLIP_RATIO = 0.5
#: a motor is stalled when its mean torque over the final window is at least this
#: fraction of its peak torque (:attr:`GearMotor.peak_torque`) ...
STALL_TORQUE_FRACTION = 0.95
#: ... and its wheel turns at most this fraction of the drive law's wheel speed
STALL_SPEED_FRACTION = 0.05
#: the final window (s) over which progress, slip and the motors' end state are taken
FINAL_WINDOW = 1.0
#: the outcomes :func:`classify` gives
OUTCOMES = (
    "climbed",
    "stuck, motors stalled",
    "stuck, motors stalled and wheels slipping",
    "stuck, wheels slipping",
    "stuck",
    "climbing",
)
#: the state of each wheel at the end of a run (:attr:`Classification.wheel_states`)
WHEEL_STATES = ("stalled", "slipping", "rolling")


@dataclass(frozen=True)
class Classification:
    """Outcome of a run (one of :data:`OUTCOMES`) and the end state of its wheels.

    Attributes
    ----------
    outcome : str
        "climbed"; "stuck, motors stalled" (no progress, motors at their peak torque,
        wheels standing); "stuck, motors stalled and wheels slipping" (some of each);
        "stuck, wheels slipping" (no progress, wheels turning); "stuck" (no progress,
        neither); or "climbing" (still progressing when the run ended).
    climbed : bool
    t_climbed : float
        s, nan if not climbed.
    slip : float
        Mean slip ratio over the final window (1 = spinning in place).
    progress : float
        Forward travel over the final window (m).
    wheel_states : tuple of str
        Per wheel, one of :data:`WHEEL_STATES` ("stalled", "slipping", "rolling"); empty
        when :func:`classify` had no motor data.
    end_wheel_speed, end_torque, end_current : tuple of float
        Per wheel, the mean over the final window of the wheel speed (rad/s, positive
        rolling forward), the motor torque at the wheel (N*m) and the motor current (A);
        empty without motor data.
    """

    outcome: str
    climbed: bool
    t_climbed: float
    slip: float
    progress: float
    wheel_states: tuple[str, ...] = ()
    end_wheel_speed: tuple[float, ...] = ()
    end_torque: tuple[float, ...] = ()
    end_current: tuple[float, ...] = ()


def wheel_states(
    progress: float,
    window: float,
    r: float,
    wheel_speed: np.ndarray,
    torque: np.ndarray,
    peak_torque: float,
    drive_speed: float,
) -> tuple[str, ...]:
    """The state of each wheel over a final window.

    Parameters
    ----------
    progress : forward travel of the rover over the window (m)
    window : length of the window (s)
    r : wheel radius (m)
    wheel_speed : (w,) mean wheel speeds over the window (rad/s, positive forward)
    torque : (w,) mean motor torques at the wheels (N*m, positive driving forward)
    peak_torque : the motors' peak torque (N*m, :attr:`GearMotor.peak_torque`)
    drive_speed : the drive law's wheel speed (rad/s)

    Returns
    -------
    tuple of "stalled" (torque at least :data:`STALL_TORQUE_FRACTION` of the peak, speed
    at most :data:`STALL_SPEED_FRACTION` of the drive law's), "slipping" (slip ratio
    ``1 - progress / (omega r window)`` above :data:`SLIP_RATIO`) or "rolling".
    """
    if not (peak_torque > 0 and drive_speed > 0 and window > 0 and r > 0):
        raise ValueError(
            "wheel_states: peak_torque, drive_speed, window and r must be > 0, got "
            f"{peak_torque!r}, {drive_speed!r}, {window!r}, {r!r}"
        )
    out = []
    for w, tau in zip(np.asarray(wheel_speed, float), np.asarray(torque, float), strict=True):
        if abs(tau) >= STALL_TORQUE_FRACTION * peak_torque and (
            abs(w) <= STALL_SPEED_FRACTION * drive_speed
        ):
            out.append("stalled")
            continue
        rim = w * r * window
        turning = abs(w) > STALL_SPEED_FRACTION * drive_speed
        out.append("slipping" if turning and 1.0 - progress / rim > SLIP_RATIO else "rolling")
    return tuple(out)


def classify(
    t: np.ndarray,
    x: np.ndarray,
    lead_z: np.ndarray,
    lead_past_face: np.ndarray,
    wheel_rim_speed: np.ndarray,
    step_height: float,
    r: float,
    window: float = FINAL_WINDOW,
    wheel_speed: np.ndarray | None = None,
    torque: np.ndarray | None = None,
    current: np.ndarray | None = None,
    peak_torque: float | None = None,
    drive_speed: float | None = None,
) -> Classification:
    """Classify a run from its trajectory.

    Parameters
    ----------
    t : (n,) times (s)
    x : (n,) forward travel of the chassis (m)
    lead_z : (n, k) centre heights of the leading wheels (m)
    lead_past_face : (n, k) signed distance of the leading wheel centres beyond the step
        face in the travel direction (m); > 0 once the centre is over the step's top
    wheel_rim_speed : (n,) mean ``omega r`` of the driven wheels (m/s)
    step_height, r : step height and wheel radius (m)
    window : length of the final window for slip and progress (s)
    wheel_speed, torque, current : (n, w), optional
        Per wheel: speed (rad/s, positive forward), motor torque (N*m) and current (A);
        with ``peak_torque`` (N*m) and ``drive_speed`` (the drive law's wheel speed,
        rad/s) the wheels' end states are told (:func:`wheel_states`).

    Climbed: every leading wheel has its centre over the top of the step, at least
    :data:`CLIMB_CLEARANCE` r above it.  Otherwise, over the final ``window``: less than
    :data:`STUCK_PROGRESS` r of progress is stuck: "stuck, motors stalled" when some
    motors are stalled and no wheel slips, "stuck, motors stalled and wheels slipping"
    when some of each, else "stuck, wheels slipping" with a mean slip ratio ``1 - dx /
    (omega r dt)`` above :data:`SLIP_RATIO`, else "stuck"; more progress is
    "climbing".
    """
    t = np.asarray(t, float)
    lead_z = np.atleast_2d(np.asarray(lead_z, float).T).T
    past = np.atleast_2d(np.asarray(lead_past_face, float).T).T
    if not (len(t) == len(x) == len(lead_z) == len(past) == len(wheel_rim_speed)):
        raise ValueError("classify: all trajectories must have the same length")
    if len(t) < 2:
        raise ValueError("classify needs at least two samples")
    up = np.all((lead_z >= step_height + CLIMB_CLEARANCE * r) & (past > 0), axis=1)
    t_up = float(t[np.argmax(up)]) if up.any() else math.nan
    sel = t >= t[-1] - window
    if sel.sum() < 2:
        sel = np.ones_like(t, bool)
    span = float(t[sel][-1] - t[sel][0])
    progress = float(x[sel][-1] - x[sel][0])
    rim = float(np.trapezoid(wheel_rim_speed[sel], t[sel]))
    slip = 1.0 - progress / rim if rim > 1e-9 else 0.0
    states: tuple[str, ...] = ()
    end: dict[str, tuple[float, ...]] = {}
    if wheel_speed is not None and torque is not None:
        if peak_torque is None or drive_speed is None:
            raise ValueError("classify: wheel_speed and torque need peak_torque and drive_speed")
        for name, arr in (("end_wheel_speed", wheel_speed), ("end_torque", torque),
                          ("end_current", current)):  # fmt: skip
            if arr is None:
                continue
            a = np.asarray(arr, float).reshape(len(t), -1)[sel]
            end[name] = tuple(float(v) for v in np.mean(a, axis=0))
        states = wheel_states(
            progress, span, r, end["end_wheel_speed"], end["end_torque"], peak_torque,
            drive_speed,
        )  # fmt: skip
    cl = {"slip": slip, "progress": progress, "wheel_states": states, **end}
    if up.any():
        return Classification("climbed", True, t_up, **cl)
    if progress < STUCK_PROGRESS * r:
        if "stalled" in states:
            outcome = (
                "stuck, motors stalled and wheels slipping"
                if "slipping" in states
                else "stuck, motors stalled"
            )
        else:
            outcome = "stuck, wheels slipping" if slip > SLIP_RATIO else "stuck"
        return Classification(outcome, False, t_up, **cl)
    return Classification("climbing", False, t_up, **cl)


# -- results -------------------------------------------------------------------------
@dataclass(frozen=True)
class SimResult:
    """A simulated run (arrays sampled every ``record_dt``; per-wheel arrays have one
    column per name in ``wheels``: A_L, B_L, C_L, A_R, B_R, C_R).

    Attributes
    ----------
    climbed : bool
        The leading wheels got over the step (:func:`classify`).
    outcome : str
        One of :data:`OUTCOMES`: "climbed", "stuck, motors stalled", "stuck, motors
        stalled and wheels slipping", "stuck, wheels slipping", "stuck" or "climbing".
    t : (n,) time (s)
    x : (n,) longitudinal position: forward travel of the chassis (hinge D midpoint)
        from its start, positive in the direction of travel (m)
    y : (n,) lateral drift of the chassis (m)
    z : (n,) chassis height (m)
    pitch : (n,) chassis pitch, counter-clockwise in the x-z drawing (rad)
    wheel_speed : (n, 6) wheel speeds, positive rolling forward (rad/s)
    normal_forces : (n, 6) wheel contact normal force, summed over the wheel's contacts
        with ground and step, mean over the record interval before each sample (N)
    vertical_forces : (n, 6) vertical component of the wheel contact forces (N), same
    torque : (n, 6) motor torque at the wheel, positive driving forward (N*m)
    current : (n, 6) motor current, positive driving forward (A)
    psi : (n, 2) rocker-bogie angle psi of each side (rad)
    spring_moment : (n, 2) spring moment M_k of each side (N*m, positive unloads A, C)
    real_time_factor : float
        simulated time / wall-clock time of the stepping loop
    wheel_states : tuple of str
        Each wheel's state over the final :data:`FINAL_WINDOW` (:func:`wheel_states`):
        "stalled", "slipping" or "rolling".
    end_wheel_speed, end_torque, end_current : (6,)
        Each wheel's speed (rad/s), motor torque (N*m) and current (A), mean over the
        final window.
    motor_peak_torque : float
        The motors' peak torque (N*m, :attr:`GearMotor.peak_torque`), the stall
        threshold's reference.
    """

    climbed: bool
    outcome: str
    t_climbed: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    pitch: np.ndarray
    wheels: tuple[str, ...]
    wheel_speed: np.ndarray
    normal_forces: np.ndarray
    vertical_forces: np.ndarray
    torque: np.ndarray
    current: np.ndarray
    wheel_z: np.ndarray
    psi: np.ndarray
    spring_moment: np.ndarray
    real_time_factor: float
    wall_time: float
    start: str
    direction: str
    friction: tuple[float, float]
    spring_preload: float
    spring_k: float
    timestep: float
    max_sinkage: float
    slip: float
    wheel_states: tuple[str, ...]
    end_wheel_speed: np.ndarray
    end_torque: np.ndarray
    end_current: np.ndarray
    motor_peak_torque: float
    meta: dict = field(default_factory=dict)

    def summary(self) -> dict:
        """Scalars of the run (JSON-ready)."""
        return {
            "start": self.start,
            "direction": self.direction,
            "friction": list(self.friction),
            "spring_preload_Nmm": self.spring_preload * 1e3,
            "spring_k_Nmm_per_rad": self.spring_k * 1e3,
            "climbed": self.climbed,
            "outcome": self.outcome,
            "t_climbed": None if math.isnan(self.t_climbed) else self.t_climbed,
            "duration": float(self.t[-1]),
            "travel_m": float(self.x[-1]),
            "final_slip": self.slip,
            "wheel_states": list(self.wheel_states),
            "end_wheel_speed_rad_per_s": [float(v) for v in self.end_wheel_speed],
            "end_motor_torque_Nm": [float(v) for v in self.end_torque],
            "end_motor_current_A": [float(v) for v in self.end_current],
            "end_window_s": FINAL_WINDOW,
            "motor_peak_torque_Nm": self.motor_peak_torque,
            "lateral_drift_m": float(self.y[-1]),
            "max_sinkage_mm": self.max_sinkage * 1e3,
            "real_time_factor": self.real_time_factor,
            "wall_time_s": self.wall_time,
            "timestep": self.timestep,
            **self.meta,
        }

    def to_dict(self, every: int = 1) -> dict:
        """Summary and (decimated) time series, JSON-ready."""
        out = {"summary": self.summary(), "wheels": list(self.wheels)}
        for k in (
            "t",
            "x",
            "y",
            "z",
            "pitch",
            "wheel_speed",
            "normal_forces",
            "vertical_forces",
            "torque",
            "current",
            "wheel_z",
            "psi",
            "spring_moment",
        ):
            out[k] = np.round(np.asarray(getattr(self, k))[::every], 6).tolist()
        return out  # fmt: skip


# -- model assembly ------------------------------------------------------------------
@dataclass
class _Handles:
    model: object
    data: object
    wheels: tuple[str, ...]
    wheel_geoms: np.ndarray
    wheel_bodies: np.ndarray
    wheel_dofs: np.ndarray
    bogie_dofs: np.ndarray
    bogie_qpos: np.ndarray
    root_body: int
    wheel_lut: np.ndarray  # geom id -> wheel index, -1 for other geoms
    root_of: np.ndarray  # body id -> the root body of its kinematic tree (body_rootid)


def _lut(ngeom: int, gid: np.ndarray) -> np.ndarray:
    lut = np.full(ngeom, -1, dtype=int)
    lut[gid] = np.arange(len(gid))
    return lut


def _build(rover, params, terrain, variant, friction, lock_wheels=False) -> _Handles:
    mj = _mujoco()
    xml = mjcf(rover, params, terrain, variant, friction, lock_wheels)
    m = mj.MjModel.from_xml_string(xml)
    d = mj.MjData(m)
    names = wheel_names(variant)
    gid = np.array([mj.mj_name2id(m, mj.mjtObj.mjOBJ_GEOM, f"g_{w}") for w in names])
    bid = np.array([mj.mj_name2id(m, mj.mjtObj.mjOBJ_BODY, f"wheel_{w}") for w in names])
    jw = [mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"w_{w}") for w in names]
    sides = ("bogie_L", "bogie_R") if variant == "full" else ("bogie",)
    jb = [mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, s) for s in sides]
    return _Handles(
        m, d, names, gid, bid,
        np.array([m.jnt_dofadr[j] for j in jw]),
        np.array([m.jnt_dofadr[j] for j in jb]),
        np.array([m.jnt_qposadr[j] for j in jb]),
        mj.mj_name2id(m, mj.mjtObj.mjOBJ_BODY, "chassis"),
        _lut(m.ngeom, gid),
        np.asarray(m.body_rootid),
    )  # fmt: skip


def _set_pose(h: _Handles, rover: Rover, pose: Pose, variant: str) -> None:
    """Initial state: the rover in ``pose`` (both sides alike), at rest."""
    mj = _mujoco()
    m, d = h.model, h.data
    fp = flat_pose(rover)
    dth = pose.theta4 - fp.theta4
    dpsi = pose.psi - fp.psi
    mj.mj_resetData(m, d)
    if variant == "full":
        adr = m.jnt_qposadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, "root")]
        d.qpos[adr : adr + 3] = (pose.D[0], 0.0, pose.D[1])
        d.qpos[adr + 3 : adr + 7] = (math.cos(dth / 2), 0.0, -math.sin(dth / 2), 0.0)
    else:
        for name, v in (("root_x", pose.D[0] - fp.D[0]), ("root_z", pose.D[1] - fp.D[1]),
                        ("root_pitch", dth)):  # fmt: skip
            d.qpos[m.jnt_qposadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, name)]] = v
    d.qpos[h.bogie_qpos] = dpsi
    mj.mj_forward(m, d)


def _contacts(h: _Handles):
    """Active wheel contacts: (wheel index, contact index, +1 if the wheel is geom2 else
    -1) as arrays, from one vectorised read of ``d.contact``."""
    d = h.data
    if d.ncon == 0:
        e = np.zeros(0, int)
        return e, e, np.zeros(0)
    c = d.contact
    wl = h.wheel_lut[c.geom]  # (ncon, 2): wheel index of geom1, geom2, or -1
    w = np.where(wl[:, 1] >= 0, wl[:, 1], wl[:, 0])
    idx = np.flatnonzero((w >= 0) & (c.efc_address >= 0))
    return w[idx], idx, np.where(wl[idx, 1] >= 0, 1.0, -1.0)


def _wheel_contacts(h: _Handles, contacts=None):
    """Per wheel: summed contact normal force (N) and summed vertical component of the
    contact force on the wheel (N).  Reads the elliptic-cone constraint forces directly
    (what ``mj_contactForce`` returns for condim 3).  ``contacts``: :func:`_contacts`
    of the current data, if already at hand."""
    d = h.data
    nw = len(h.wheels)
    w, idx, sign = _contacts(h) if contacts is None else contacts
    if len(idx) == 0:
        return np.zeros(nw), np.zeros(nw)
    c = d.contact
    f = d.efc_force[c.efc_address[idx][:, None] + _XYZ]  # contact frame
    frame = c.frame[idx]  # rows: normal, tangent1, tangent2 (world)
    fw_z = frame[:, 2] * f[:, 0] + frame[:, 5] * f[:, 1] + frame[:, 8] * f[:, 2]
    fn = np.bincount(w, weights=f[:, 0], minlength=nw)
    fz = np.bincount(w, weights=sign * fw_z, minlength=nw)
    return fn, fz


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product, MuJoCo's ``mju_cross`` term by term."""
    return np.stack(
        (a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
         a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
         a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]), axis=1
    )  # fmt: skip


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _slip_speeds(h: _Handles, contacts=None) -> np.ndarray:
    """Largest contact-point slip speed of each wheel (m/s); 0 without contact.

    One pass over the wheel contacts: the wheel body's velocity (``mj_objectVelocity``'s
    arithmetic, vectorised: ``d.cvel`` shifted from the subtree centre of mass of the
    body's tree to the body origin) at each contact point, minus its normal component."""
    d = h.data
    out = np.zeros(len(h.wheels))
    w, idx, _ = _contacts(h) if contacts is None else contacts
    if len(idx) == 0:
        return out
    b = h.wheel_bodies[w]
    cv = d.cvel[b]
    rot = cv[:, :3]
    xp = d.xpos[b]
    lin = cv[:, 3:] - _cross(xp - d.subtree_com[h.root_of[b]], rot)  # at the body origin
    c = d.contact
    v = lin + _cross(rot, c.pos[idx] - xp)
    n = c.frame[idx][:, :3]
    vt = v - _dot(v, n)[:, None] * n
    np.maximum.at(out, w, np.sqrt(_dot(vt, vt)))
    return out


_XYZ = np.arange(3)


def _lead_index(direction: Direction, start: str) -> int:
    return _START_POSES[(direction.value, start)][1]


def start_pose(
    rover: Rover, start: str = "front", direction: Direction | str = DIRECTION, params=None
) -> tuple[Pose, Terrain, float]:
    """The starting pose (placed in x), the terrain with the step, and the step face
    abscissa (m) for a scenario."""
    if start not in STARTS:
        raise ValueError(f"start must be one of {STARTS}, got {start!r}")
    direction = Direction.of(direction)
    p = params or DynamicsParams()
    hs = rover.r if p.step_height is None else p.step_height
    if hs <= 0:
        raise ValueError(f"step_height must be > 0 for a step scenario, got {hs!r}")
    units, lead = _START_POSES[(direction.value, start)]
    pose = solve_pose(rover, tuple(u * hs for u in units))
    s = direction.sign  # the face lies at smaller x with the bogie forward
    reach = rover.r if hs >= rover.r else math.sqrt(rover.r**2 - (rover.r - hs) ** 2)
    x_face = 0.0
    lead_x = (pose.A, pose.B, pose.C)[lead][0]
    pose = pose.shifted(x_face + s * (reach + p.gap) - lead_x)
    box = Box(x_face - 1.5, x_face, hs) if s > 0 else Box(x_face, x_face + 1.5, hs)
    return pose, Terrain((box,)), x_face


def scenario_model(
    rover: Rover,
    start: str = "front",
    friction: tuple[float, float] = (0.55, 0.5),
    params: DynamicsParams | None = None,
    direction: Direction | str = DIRECTION,
):
    """``(model, data)``: the MuJoCo model and data of a :func:`simulate` run as it
    starts (the rover at rest against the step, the wheels' friction coefficient of the
    first step), for benchmarks and loops of one's own."""
    p = params or DynamicsParams()
    pose, terrain, _ = start_pose(rover, start, direction, p)
    h = _build(rover, p, terrain, "full", _initial_friction(friction, p))
    _set_pose(h, rover, pose, "full")
    return h.model, h.data


def _initial_friction(friction, p: DynamicsParams) -> float:
    mu_s, mu_d = (float(f) for f in friction)
    return {"static": mu_s, "dynamic": mu_d, "stribeck": mu_s}[p.friction_model]


def _default_duration(rover: Rover, p: DynamicsParams) -> float:
    ramp = p.speed / p.acceleration
    return p.drive_delay + ramp + 5.0 * rover.r / p.speed


def simulate(
    rover: Rover,
    start: str = "front",
    friction: tuple[float, float] = (0.55, 0.5),
    duration: float | None = None,
    params: DynamicsParams | None = None,
    direction: Direction | str = DIRECTION,
    record_dt: float = 0.01,
    stop_when_climbed: bool = True,
    after_climb: float = 0.5,
    progress: Callable[[float, float], None] | bool | None = None,
    callback: Callable[[object, object], None] | None = None,
    loop: str | None = None,
    motor: GearMotor | None = None,
) -> SimResult:
    """Drive the full six-wheel rover into a step and classify the run.

    Parameters
    ----------
    rover : Rover
        Geometry, masses and spring (``spring_preload`` N*m at psi0, ``spring_k`` N*m/rad)
        of each side; the full rover is two such halves.
    start : "front", "middle" or "rear"
        Which wheels are against the step at t = 0 (see module docstring).
    friction : (static, dynamic)
        Friction coefficients for ground and step; how the pair becomes MuJoCo's single
        coefficient is ``params.friction_model``.
    duration : float, optional
        Simulated time (s); default: ``params.drive_delay``, the ramp time and the time
        to travel 5 r at full speed.
    params : DynamicsParams, optional
    direction : "bogie_forward" (default) or "rocker_forward"
    record_dt : sampling interval of the returned time series (s)
    stop_when_climbed : end ``after_climb`` s after the leading wheels are up
    progress : callable ``f(t, duration)``, True for a text bar on stderr, or None
    callback : callable ``f(model, data)`` called at every recorded sample (e.g. to
        render frames)
    loop : "auto" (default, ``$RBTOOLS_SIM_LOOP``), "c" or "numpy": where the work
        between two ``mj_step`` calls runs (:mod:`rbtools.dynamics.cloop`; same
        operations, "numpy" is the reference; a one-sided spring always runs in numpy)
    motor : GearMotor, optional
        The six wheel gearmotors instead of ``params.motor`` (default: the Pololu 298:1
        LP 6V); e.g. :func:`rbtools.files.rover.load_motor_file` of a rover file with a
        ``[motor]`` table.

    Returns
    -------
    SimResult
    """
    _mujoco()
    p = params or DynamicsParams()
    if motor is not None:
        if not isinstance(motor, GearMotor):
            raise ValueError(f"motor must be a GearMotor, got {motor!r}")
        p = p.with_(motor=motor)
    try:
        mu_s, mu_d = (float(f) for f in friction)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"friction must be (static, dynamic), got {friction!r}") from exc
    if not (0 <= mu_d <= mu_s <= FRICTION_MAX):
        raise ValueError(
            f"friction must satisfy 0 <= dynamic <= static <= {FRICTION_MAX:g}, got {friction!r}"
        )
    T = _default_duration(rover, p) if duration is None else float(duration)
    if not (math.isfinite(T) and 0 < T <= DURATION_MAX):
        raise ValueError(f"duration must lie in (0, {DURATION_MAX:g}] s, got {duration!r}")
    if not (0 < record_dt <= T):
        raise ValueError(f"record_dt must lie in (0, duration] s, got {record_dt!r}")
    cloop.requested(loop)  # validates
    direction = Direction.of(direction)
    pose, terrain, x_face = start_pose(rover, start, direction, p)
    hs = terrain.boxes[0].height
    h = _build(rover, p, terrain, "full", _initial_friction((mu_s, mu_d), p))
    m, d = h.model, h.data
    _set_pose(h, rover, pose, "full")
    s = direction.sign
    lead = _lead_index(direction, start)
    lead_cols = [lead, lead + 3]
    fp = flat_pose(rover)
    nrec = int(round(T / record_dt))
    every = max(1, int(round(record_dt / p.timestep)))
    x0 = float(d.xpos[h.root_body][0])
    stepper = _stepper(h, rover, p, s, (mu_s, mu_d), loop)
    col = stepper.cols
    bar = _progress_bar if progress is True else (progress or None)
    t_up = math.nan
    up_z = hs + CLIMB_CLEARANCE * rover.r
    lz_cols = [col["wz"].start + i for i in lead_cols]
    lx_cols = [col["wx"].start + i for i in lead_cols]
    buf = np.empty((min(nrec, 4095) + 1, col["width"].stop))
    wall0 = time.perf_counter()
    stepper.advance(0, buf, 0)  # the first sample: the rover at rest, before any step
    j = 0
    while True:
        row = buf[j]
        t_j = float(row[0])
        if (
            math.isnan(t_up)
            and all(row[c] >= up_z for c in lz_cols)
            and all(s * (x_face - row[c]) > 0 for c in lx_cols)
        ):
            t_up = t_j
        if callback is not None:
            callback(m, d)
        if bar and j % 20 == 0:
            bar(t_j, T)
        if stop_when_climbed and not math.isnan(t_up) and t_j >= t_up + after_climb:
            break
        if j == nrec:
            break
        j += 1
        if j == len(buf):
            more = np.empty((min(len(buf), nrec + 1 - len(buf)), buf.shape[1]))
            buf = np.concatenate([buf, more])
        stepper.advance(every, buf, j)
    wall = time.perf_counter() - wall0
    if bar:
        bar(d.time, T, done=True)
    rec = buf[: j + 1]
    arr = {
        "t": rec[:, 0].copy(),
        "x": s * (x0 - rec[:, col["xpos"].start]),
        "y": rec[:, col["xpos"].start + 1].copy(),
        "z": rec[:, col["xpos"].start + 2].copy(),
        "pitch": np.array(
            [math.atan2(a, b) for a, b in rec[:, [col["r20"].start, col["r00"].start]]]
        ),
        "ws": s * rec[:, col["qvel"]],
        "tau": rec[:, col["tau"]].copy(),  # the motor law's: positive driving forward
        "cur": rec[:, col["cur"]].copy(),
        **{k: rec[:, col[k]].copy() for k in ("fn", "fz", "wz", "wx")},
    }
    q = rec[:, col["q"]]
    arr["psi"] = fp.psi + q
    arr["mk"] = np.array([[-spring_torque(rover, float(qi)) for qi in qs] for qs in q])
    # sinkage of wheels resting on flat ground (centre below r)
    low = arr["wz"][arr["wz"] < 0.5 * (rover.r + hs)]
    min_z_wheels = float(np.min(low)) if low.size else math.inf
    rim = np.mean(arr["ws"], axis=1) * rover.r
    lead_past = s * (x_face - arr["wx"][:, lead_cols])
    peak = p.motor.peak_torque
    cl = classify(
        arr["t"], arr["x"], arr["wz"][:, lead_cols], lead_past, rim, hs, rover.r,
        wheel_speed=arr["ws"], torque=arr["tau"], current=arr["cur"], peak_torque=peak,
        drive_speed=p.speed / rover.r,
    )  # fmt: skip
    sink = max(0.0, rover.r - min_z_wheels) if math.isfinite(min_z_wheels) else 0.0
    return SimResult(
        climbed=cl.climbed, outcome=cl.outcome, t_climbed=cl.t_climbed,
        t=arr["t"], x=arr["x"], y=arr["y"], z=arr["z"], pitch=arr["pitch"],
        wheels=h.wheels, wheel_speed=arr["ws"], normal_forces=arr["fn"],
        vertical_forces=arr["fz"], torque=arr["tau"], current=arr["cur"],
        wheel_z=arr["wz"], psi=arr["psi"], spring_moment=arr["mk"],
        real_time_factor=float(d.time / wall) if wall > 0 else math.inf, wall_time=wall,
        start=start, direction=direction.value, friction=(mu_s, mu_d),
        spring_preload=rover.spring_preload, spring_k=rover.spring_k,
        timestep=p.timestep, max_sinkage=sink, slip=cl.slip, wheel_states=cl.wheel_states,
        end_wheel_speed=np.array(cl.end_wheel_speed), end_torque=np.array(cl.end_torque),
        end_current=np.array(cl.end_current), motor_peak_torque=peak,
        meta={"friction_model": p.friction_model, "step_height_m": hs,
              "loop": stepper.name},
    )  # fmt: skip


# -- the loop between two mj_step calls ----------------------------------------------
class _NumpyStepper:
    """The per-step work of :func:`simulate` in numpy, the reference for the C loop
    (:mod:`rbtools.dynamics.cloop`, same operations in the same order).

    Each step: the wheel speeds, the drive law and the motor law
    (:func:`~rbtools.dynamics.motors.motor_step`, :class:`~.motors.SpeedLoop`) give the
    six wheel torques in ``ctrl``; with the "stribeck" friction model each wheel's
    coefficient follows from the largest slip speed of its contact points; a constant
    or one-sided spring moment goes into ``qfrc_applied``; ``mj_step``; the wheel
    contact forces are summed for the record (mean over the record interval)."""

    name = "numpy"

    def __init__(self, h: _Handles, rover: Rover, p: DynamicsParams, s: float, mu):
        self.h, self.rover, self.p, self.s = h, rover, p, s
        self.mu_s, self.mu_d = mu
        nw, nb = len(h.wheels), len(h.bogie_dofs)
        self.cols = cloop.record_columns(nw, nb)
        self.omega_max = p.speed / rover.r
        self.alpha_max = p.acceleration / rover.r
        self.ms = motor_step(p.motor, 0.0, np.zeros(nw), p.speed_gain)
        self.loop = SpeedLoop(nw, p.speed_gain_i)
        self.acc_n, self.acc_z, self.n_acc = np.zeros(nw), np.zeros(nw), 0
        self.const_spring = rover.spring_one_sided or rover.spring_k == 0
        m = h.model
        if m.nu != nw or np.any(m.actuator_trnid[:, 0] != [m.dof_jntid[i] for i in h.wheel_dofs]):
            raise AssertionError("the actuators must be the wheel motors, in wheel order")

    def _accumulate(self):
        self.con = _contacts(self.h)  # also the next step's, for the slip speeds
        fn, fz = _wheel_contacts(self.h, self.con)
        self.acc_n += fn
        self.acc_z += fz
        self.n_acc += 1

    def advance(self, n: int, buf: np.ndarray, j: int) -> None:
        """``n`` steps (n = 0: sum the current contact forces only), then record row
        ``j`` of ``buf``."""
        mj = _mujoco()
        h, p, s, rover = self.h, self.p, self.s, self.rover
        m, d = h.model, h.data
        if n == 0:
            self._accumulate()
        for _ in range(n):
            omega = s * d.qvel[h.wheel_dofs]
            ref = reference_speed(d.time - p.drive_delay, self.omega_max, self.alpha_max)
            ms = motor_step(p.motor, ref, omega, p.speed_gain, self.loop.integral)
            self.loop.update(p.motor, ms, ref - omega, p.timestep)
            self.ms = ms
            d.ctrl[:] = s * ms.torque
            if p.friction_model == "stribeck":
                v = _slip_speeds(h, self.con)
                x = v / p.stribeck_velocity
                mu = self.mu_d + (self.mu_s - self.mu_d) * libm_exp(-(x * x))
                m.geom_friction[h.wheel_geoms, 0] = mu
            if self.const_spring:
                q = d.qpos[h.bogie_qpos]
                d.qfrc_applied[h.bogie_dofs] = [spring_torque(rover, float(qi)) for qi in q]
            mj.mj_step(m, d)
            self._accumulate()
        c, row = self.cols, buf[j]
        row[0] = d.time
        row[c["xpos"]] = d.xpos[h.root_body]
        R = d.xmat[h.root_body]
        row[c["r20"]], row[c["r00"]] = R[6], R[0]
        row[c["qvel"]] = d.qvel[h.wheel_dofs]
        row[c["fn"]] = self.acc_n / self.n_acc
        row[c["fz"]] = self.acc_z / self.n_acc
        row[c["tau"]] = self.ms.torque
        row[c["cur"]] = self.ms.current
        row[c["wz"]] = d.xpos[h.wheel_bodies][:, 2]
        row[c["wx"]] = d.xpos[h.wheel_bodies][:, 0]
        row[c["q"]] = d.qpos[h.bogie_qpos]
        self.acc_n, self.acc_z, self.n_acc = np.zeros_like(self.acc_n), np.zeros_like(self.acc_z), 0


class _CStepper:
    """The same per-step work in C (:data:`rbtools.dynamics.cloop.SOURCE`), one call
    per record interval."""

    name = "c"

    def __init__(self, fn, h: _Handles, rover: Rover, p: DynamicsParams, s: float, mu):
        ref = _NumpyStepper(h, rover, p, s, mu)  # validates, initial motor state
        self.cols = ref.cols
        m = h.model
        nw, nb = len(h.wheels), len(h.bogie_dofs)
        mot = p.motor
        N, R, k = mot.gear_ratio, mot.resistance, mot.k_t
        const_moment = rover.spring_k == 0  # k = 0 (a one-sided spring: numpy loop)
        self.iv = np.concatenate([
            [nw, nb, h.root_body, p.friction_model == "stribeck", const_moment],
            h.wheel_dofs, h.wheel_bodies, h.wheel_geoms, h.bogie_dofs, h.bogie_qpos,
            h.wheel_lut,
        ]).astype(np.intc)  # fmt: skip
        assert len(h.wheel_lut) == m.ngeom
        self.pv = np.array([
            s, ref.omega_max, ref.alpha_max, p.drive_delay, p.timestep,
            k * N, R * mot.no_load_current, R, mot.voltage, mot.current_limit,
            mot.efficiency * N * k, mot.torque_limit, mot.no_load_current, OMEGA_EPS,
            p.speed_gain, p.speed_gain_i, ref.mu_s, ref.mu_d, p.stribeck_velocity,
            spring_torque(rover, 0.0) if const_moment else 0.0,
        ], dtype=float)  # fmt: skip
        self.st = np.zeros(5 * nw + 1)
        self.st[nw : 2 * nw] = ref.ms.torque
        self.st[2 * nw : 3 * nw] = ref.ms.current
        self.fn = fn
        self.args = (m._address, h.data._address, self.iv.ctypes.data, self.pv.ctypes.data,
                     self.st.ctypes.data)  # fmt: skip

    def advance(self, n: int, buf: np.ndarray, j: int) -> None:
        if not buf.flags.c_contiguous:
            raise ValueError("the record buffer must be C-contiguous")
        rc = self.fn(*self.args, n, buf.ctypes.data + j * buf.strides[0])
        if rc != 0:
            raise RuntimeError(f"rb_advance failed ({rc})")


def _stepper(h, rover, p, s, mu, loop):
    info, fn = cloop.loop(loop)
    if fn is None or rover.spring_one_sided:  # the one-sided law is evaluated in Python
        return _NumpyStepper(h, rover, p, s, mu)
    return _CStepper(fn, h, rover, p, s, mu)


def _progress_bar(t: float, total: float, done: bool = False) -> None:
    frac = min(1.0, t / total) if total > 0 else 1.0
    n = int(30 * frac)
    sys.stderr.write(f"\r  [{'#' * n}{'.' * (30 - n)}] {t:6.2f} / {total:.2f} s")
    if done:
        sys.stderr.write("\n")
    sys.stderr.flush()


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
    mj = _mujoco()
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
    hd = _build(rover, p, terrain, variant, friction, lock_wheels)
    m, d = hd.model, hd.data
    _set_pose(hd, rover, pose, variant)
    nsteps = int(round(duration / p.timestep))
    nwin = max(1, int(round(window / p.timestep)))
    fsum = np.zeros(len(hd.wheels))
    zsum = np.zeros(len(hd.wheels))
    cnt = 0
    const_spring = rover.spring_one_sided or rover.spring_k == 0
    zmin = math.inf
    for k in range(nsteps):
        if const_spring:
            q = d.qpos[hd.bogie_qpos]
            d.qfrc_applied[hd.bogie_dofs] = [spring_torque(rover, float(qi)) for qi in q]
        mj.mj_step(m, d)
        if k >= nsteps - nwin:
            fn, fz = _wheel_contacts(hd)
            fsum += fn
            zsum += fz
            cnt += 1
            wz = d.xpos[hd.wheel_bodies][:, 2]
            zmin = min(zmin, float(np.min(wz - np.array([h[i % 3] for i in range(len(wz))]))))
    weight = float(np.sum(m.body_mass)) * rover.g
    sink = max(0.0, rover.r - zmin) if slope == 0.0 else math.nan
    return Settled(fsum / cnt, zsum / cnt, hd.wheels, weight, float(np.max(np.abs(d.qvel))), sink)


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
    mj = _mujoco()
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
    mj = _mujoco()
    if wheels not in WHEEL_RULES:
        raise ValueError(f"wheels must be one of {WHEEL_RULES}, got {wheels!r}")
    if not isinstance(rover, FullRover):
        raise ValueError(f"rover must be a FullRover, got {rover!r}")
    p = params or DynamicsParams.crosscheck()
    H = np.zeros(6) if h is None else np.asarray(h, dtype=float)
    if H.shape != (6,) or not np.all(np.isfinite(H)) or np.any(H < 0):
        raise ValueError(f"h must be 6 heights >= 0 (m), got {h!r}")
    pose = full_pose(rover, H)
    u = np.array([0.0, 0.0, -1.0]) if gravity is None else np.asarray(gravity, dtype=float)
    u = u / np.linalg.norm(u)
    if u[2] >= 0:
        raise ValueError(f"gravity must press the rover onto its ground, got {gravity!r}")
    um = np.array([-u[0], -u[1], u[2]])  # in the model frame
    terrain = Terrain(_blocks(rover, pose, H), gravity=tuple(um))
    hd = _build(rover, p, terrain, "full", friction, lock_wheels=(wheels == "locked"))
    m, d = hd.model, hd.data
    sd = rover.side
    mass = float(np.sum(m.body_mass))
    if damping_time > 0:  # the rover rolling at v: 6 c v / r^2 = mass v / damping_time
        m.dof_damping[hd.wheel_dofs] = mass * sd.r**2 / (6 * damping_time)
    _place(hd, rover, pose, lift)
    adr = m.jnt_qposadr[m.body_jntadr[hd.root_body]]
    q0 = np.array(d.qpos[adr + 3 : adr + 7])
    ratio = um[0] / um[2] if wheels == "parallel" else 0.0
    if abs(ratio) < 1e-12:  # e.g. cos(pi/2) of a cross slope: free wheels
        ratio = 0.0
    nsteps = int(round(duration / p.timestep))
    nwin = max(1, int(round(window / p.timestep)))
    const_spring = sd.spring_one_sided or sd.spring_k == 0
    fn = np.zeros(6)
    fsum, Fsum, fmin = np.zeros(6), np.zeros((6, 3)), np.full(6, np.inf)
    support = np.array([H[i] for i in range(6)])
    zmin = math.inf
    for k in range(nsteps):
        if const_spring:
            q = d.qpos[hd.bogie_qpos]
            d.qfrc_applied[hd.bogie_dofs] = [spring_torque(sd, float(qi)) for qi in q]
        if ratio != 0.0:
            # brake: the wheel's moment about its axle r F_x + tau = 0 with F_x = ratio N
            d.qfrc_applied[hd.wheel_dofs] = -sd.r * ratio * fn
        mj.mj_step(m, d)
        fn, _ = _wheel_contacts(hd)
        if k >= nsteps - nwin:
            fsum += fn
            fmin = np.minimum(fmin, fn)
            Fsum += _contact_force_vectors(hd)
            zmin = min(zmin, float(np.min(d.xpos[hd.wheel_bodies][:, 2] - support)))
    n = fsum / nwin
    F = Fsum / nwin
    F_rover = np.column_stack([-F[:, 0], -F[:, 1], F[:, 2]])
    pitch, roll = _attitude(np.asarray(d.xmat[hd.root_body]))
    dot = abs(float(np.dot(q0, d.qpos[adr + 3 : adr + 7])))
    turned = 2 * math.acos(min(1.0, dot / np.linalg.norm(d.qpos[adr + 3 : adr + 7])))
    rock = []
    for s in "LR":
        # world pitch of each rocker: the chassis' plus its joint angle (clockwise)
        j = mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"rocker_{s}")
        rock.append(pitch - float(d.qpos[m.jnt_qposadr[j]]))
    return SettledFull(
        normal=n, force=F_rover, min_normal=fmin, weight=mass * sd.g, gravity=u,
        body_pitch=pitch, body_roll=roll, rocker=np.array(rock),
        residual_speed=float(np.max(np.abs(d.qvel))), max_sinkage=max(0.0, sd.r - zmin),
        gap=d.xpos[hd.wheel_bodies][:, 2] - support - sd.r, turned=turned, wheels=wheels,
    )  # fmt: skip


def _contact_force_vectors(hd) -> np.ndarray:
    """Whole contact force on each wheel (6, 3), model frame."""
    d = hd.data
    out = np.zeros((len(hd.wheels), 3))
    w, idx, sign = _contacts(hd)
    if len(idx) == 0:
        return out
    c = d.contact
    f = d.efc_force[c.efc_address[idx][:, None] + _XYZ]
    frame = c.frame[idx].reshape(-1, 3, 3)  # rows: normal, tangent1, tangent2
    Fw = np.einsum("ni,nij->nj", f, frame) * sign[:, None]
    np.add.at(out, w, Fw)
    return out
