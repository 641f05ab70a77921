"""Run the MuJoCo rover: step-climbing scenarios (paper Section 6).

:func:`simulate` puts the full rover on flat ground with the chosen wheels against a
step of height r (or ``params.step_height``), drives the six DC motors with the paper's
law (:mod:`rbtools.dynamics.motors`), checks every step (a tipped-over chassis ends the
run, a bad MuJoCo state is an error) and classifies the run from its trajectory
(:func:`rbtools.dynamics.outcome.classify`) into a
:class:`~rbtools.dynamics.result.SimResult`.  The climb of a design at a given height
is :mod:`rbtools.dynamics.climb`.  The rover at rest (``settle``,
``settle_full``, the cross-checks with the statics) is :mod:`rbtools.dynamics.rest`; the
model and its readings :mod:`rbtools.dynamics.model`.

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
from dataclasses import dataclass

import numpy as np

from rbtools.assumptions import DIRECTION
from rbtools.dynamics import cloop
from rbtools.dynamics.mjcf import Box, Terrain, spring_torque
from rbtools.dynamics.model import (
    Handles,
    active_contacts,
    bad_state_warnings,
    build_model,
    import_mujoco,
    mujoco_messages,
    set_pose,
    slip_speeds,
    warning_ids,
    wheel_contacts,
)
from rbtools.dynamics.motors import (
    OMEGA_EPS,
    SpeedLoop,
    libm_exp,
    motor_step,
    reference_speed,
)
from rbtools.dynamics.outcome import (
    CLIMB_CLEARANCE,
    FINAL_WINDOW,
    STUCK_PROGRESS,
    classify,
    climb_progress,
)
from rbtools.dynamics.params import DynamicsParams
from rbtools.dynamics.result import SimResult
from rbtools.motor import GearMotor
from rbtools.pose import Pose, flat_pose, solve_pose
from rbtools.rover import Rover
from rbtools.step.phase import Direction
from rbtools.traction import FRICTION_MAX

STARTS = ("front", "middle", "rear")
#: longest simulated time simulate() accepts (s): a day of rover time
DURATION_MAX = 86_400.0
DIRECTIONS = tuple(d.value for d in Direction)
#: MuJoCo integrates a joint's spring explicitly: a bogie of inertia I on a spring of
#: stiffness k (natural frequency omega = sqrt(k / I)) needs omega * timestep below
#: this.  The step diverges at 2 (the semi-implicit Euler limit); at 1 its frequency is
#: 5 % off and a run already tips over spuriously near 2 (the paper's rover at 0.5 ms:
#: 5e3 N*m/rad, omega * timestep = 1.9), so a run refuses beyond 1
SPRING_STEP_LIMIT = 1.0
#: the turn of the bogie (rad) the spring's preload alone gives it in one step, beyond
#: which an unstable run names the preload
PRELOAD_STEP_TURN = 0.1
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
    h = build_model(rover, p, terrain, "full", _initial_friction(friction, p))
    set_pose(h, rover, pose, "full")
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
    stop_when_stuck: float | None = None,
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
    stop_when_stuck : float, optional
        End the run once it has progressed less than :data:`STUCK_PROGRESS` r over the
        last ``stop_when_stuck`` s (>= :data:`FINAL_WINDOW`), counted from the end of
        the speed ramp: the run is then "stuck" as it would be later.  Progress is
        :func:`~rbtools.dynamics.outcome.climb_progress`, as in the classification: the
        chassis' forward travel, or the rise of a leading wheel if more (a wheel
        climbing the face of a step taller than r pulls the chassis back).  Default
        None: run the whole ``duration``.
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
        Every step is checked (both loops): a chassis tilted past
        ``params.tip_over_deg`` ends the run there, "tipped over".

    Raises
    ------
    ValueError
        On a bad argument; on a spring too stiff for the time step
        (:func:`spring_step_error`), before the run; when MuJoCo reports a bad state
        (NaN, Inf or huge values; :data:`~rbtools.dynamics.model.BAD_STATE_WARNINGS`)
        or qpos/qvel is not finite, with the time and the parameter most likely
        responsible (:func:`instability_error`).  MuJoCo's warnings are collected
        (:func:`~rbtools.dynamics.model.mujoco_messages`, in ``meta["mujoco_warnings"]``),
        never written to ``MUJOCO_LOG.TXT``.
    """
    import_mujoco()
    p = params or DynamicsParams()
    if motor is not None:
        if not isinstance(motor, GearMotor):
            raise ValueError(f"motor must be a GearMotor, got {motor!r}")
        p = p.with_(motor=motor)
    mu_s, mu_d = _checked_friction(friction)
    T = _checked_duration(rover, p, duration, record_dt, stop_when_stuck)
    cloop.requested(loop)  # validates
    direction = Direction.of(direction)
    pose, terrain, x_face = start_pose(rover, start, direction, p)
    run = _Run(
        rover=rover,
        start=start,
        friction=(mu_s, mu_d),
        duration=T,
        params=p,
        direction=direction,
        record_dt=record_dt,
        stop_when_climbed=stop_when_climbed,
        after_climb=after_climb,
        stop_when_stuck=stop_when_stuck,
        progress=progress,
        callback=callback,
        loop=loop,
        pose=pose,
        terrain=terrain,
        x_face=x_face,
    )
    with mujoco_messages() as messages:
        return _run(run, messages)


def _checked_friction(friction) -> tuple[float, float]:
    """``(static, dynamic)`` friction coefficients of ``friction`` as floats; a
    ValueError unless ``0 <= dynamic <= static <= FRICTION_MAX``."""
    try:
        mu_s, mu_d = (float(f) for f in friction)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"friction must be (static, dynamic), got {friction!r}") from exc
    if not (0 <= mu_d <= mu_s <= FRICTION_MAX):
        raise ValueError(
            f"friction must satisfy 0 <= dynamic <= static <= {FRICTION_MAX:g}, got {friction!r}"
        )
    return mu_s, mu_d


def _checked_duration(
    rover: Rover, p: DynamicsParams, duration, record_dt, stop_when_stuck
) -> float:
    """The run's duration (s): ``duration``, or :func:`_default_duration` for None; a
    ValueError for a duration outside (0, :data:`DURATION_MAX`], a ``record_dt`` (s)
    outside (0, duration] or a ``stop_when_stuck`` (s) neither None nor in
    [:data:`FINAL_WINDOW`, inf)."""
    T = _default_duration(rover, p) if duration is None else float(duration)
    if not (math.isfinite(T) and 0 < T <= DURATION_MAX):
        raise ValueError(f"duration must lie in (0, {DURATION_MAX:g}] s, got {duration!r}")
    if not (0 < record_dt <= T):
        raise ValueError(f"record_dt must lie in (0, duration] s, got {record_dt!r}")
    if stop_when_stuck is not None and not (
        isinstance(stop_when_stuck, (int, float))
        and not isinstance(stop_when_stuck, bool)
        and FINAL_WINDOW <= stop_when_stuck < math.inf
    ):
        raise ValueError(
            f"stop_when_stuck must be None or a time in [{FINAL_WINDOW:g}, inf) s, "
            f"got {stop_when_stuck!r}"
        )
    return T


@dataclass(frozen=True)
class _Run:
    """The checked arguments of a :func:`simulate` run and its start."""

    rover: Rover
    start: str
    friction: tuple[float, float]
    duration: float
    params: DynamicsParams
    direction: Direction
    record_dt: float
    stop_when_climbed: bool
    after_climb: float
    stop_when_stuck: float | None
    progress: object
    callback: object
    loop: str | None
    pose: Pose
    terrain: Terrain
    x_face: float


def _run(run: _Run, messages: list[str]) -> SimResult:
    """The run of :func:`simulate`, MuJoCo's warnings collected in ``messages``."""
    rover, p, direction = run.rover, run.params, run.direction
    hs = run.terrain.boxes[0].height
    h = _start_model(run)
    s = direction.sign
    lead = _lead_index(direction, run.start)
    lead_cols = [lead, lead + 3]
    x0 = float(h.data.xpos[h.root_body][0])
    stepper = _stepper(h, rover, p, s, run.friction, run.loop)
    bar = _progress_bar if run.progress is True else (run.progress or None)
    wall0 = time.perf_counter()
    rec, t_tipped = _drive(run, h, stepper, lead_cols, bar, messages)
    wall = time.perf_counter() - wall0
    if bar:
        bar(h.data.time, run.duration, done=True)
    arr = _series(rec, stepper.cols, s, x0, rover)
    cl = _classify_run(run, arr, lead_cols, t_tipped)
    peak = p.motor.peak_torque
    return SimResult(
        climbed=cl.climbed,
        outcome=cl.outcome,
        t_climbed=cl.t_climbed,
        t=arr["t"],
        x=arr["x"],
        y=arr["y"],
        z=arr["z"],
        pitch=arr["pitch"],
        tilt=arr["tilt"],
        t_tipped=t_tipped,
        wheels=h.wheels,
        wheel_speed=arr["ws"],
        normal_forces=arr["fn"],
        vertical_forces=arr["fz"],
        torque=arr["tau"],
        current=arr["cur"],
        wheel_z=arr["wz"],
        psi=arr["psi"],
        spring_moment=arr["mk"],
        real_time_factor=float(h.data.time / wall) if wall > 0 else math.inf,
        wall_time=wall,
        start=run.start,
        direction=direction.value,
        friction=run.friction,
        spring_preload=rover.spring_preload,
        spring_k=rover.spring_k,
        timestep=p.timestep,
        max_sinkage=_max_sinkage(arr["wz"], rover.r, hs),
        slip=cl.slip,
        wheel_states=cl.wheel_states,
        end_wheel_speed=np.array(cl.end_wheel_speed),
        end_torque=np.array(cl.end_torque),
        end_current=np.array(cl.end_current),
        motor_peak_torque=peak,
        meta={
            "friction_model": p.friction_model,
            "step_height_m": hs,
            "loop": stepper.name,
            "tip_over_deg": p.tip_over_deg,
            **({"mujoco_warnings": list(messages)} if messages else {}),
        },
    )


def _start_model(run: _Run) -> Handles:
    """The MuJoCo model of ``run`` with the rover in its starting pose; a ValueError when
    the spring is too stiff for the time step (:func:`spring_step_error`)."""
    rover, p, pose = run.rover, run.params, run.pose
    h = build_model(rover, p, run.terrain, "full", _initial_friction(run.friction, p))
    stiff = spring_step_error(h, rover, p, pose)
    if stiff is not None:
        raise ValueError(f"simulate: {stiff}")
    set_pose(h, rover, pose, "full")
    return h


@dataclass(frozen=True)
class _Watch:
    """What the loop of a run watches in the record rows (columns of
    :func:`rbtools.dynamics.cloop.record_columns`).

    ``s``: the travel direction's sign; ``x_face`` (m): the step face; ``up_z`` (m):
    the height the leading wheels' centres pass when they are up; ``lz_cols``,
    ``lx_cols``: the leading wheels' z and x columns; ``xc``: the chassis' x column;
    ``stuck_from`` (s): when the stuck test starts (inf: never), over ``stuck_rows``
    rows; ``r`` (m): the wheel radius."""

    s: float
    x_face: float
    up_z: float
    lz_cols: list[int]
    lx_cols: list[int]
    xc: int
    stuck_from: float
    stuck_rows: int
    r: float

    @classmethod
    def of(cls, run: _Run, col: dict, lead_cols: list[int]) -> _Watch:
        """The watch of ``run``, whose leading wheels are the columns ``lead_cols``."""
        p = run.params
        if run.stop_when_stuck is None:
            stuck_from, stuck_rows = math.inf, 0
        else:  # from the end of the speed ramp, over whole record intervals
            stuck_from = p.drive_delay + p.speed / p.acceleration + run.stop_when_stuck
            stuck_rows = max(1, int(round(run.stop_when_stuck / run.record_dt)))
        return cls(
            s=run.direction.sign,
            x_face=run.x_face,
            up_z=run.terrain.boxes[0].height + CLIMB_CLEARANCE * run.rover.r,
            lz_cols=[col["wz"].start + i for i in lead_cols],
            lx_cols=[col["wx"].start + i for i in lead_cols],
            xc=col["xpos"].start,
            stuck_from=stuck_from,
            stuck_rows=stuck_rows,
            r=run.rover.r,
        )

    def leads_up(self, row: np.ndarray) -> bool:
        """Whether the leading wheels are up: above ``up_z`` and past the face."""
        s, x_face = self.s, self.x_face
        return all(row[c] >= self.up_z for c in self.lz_cols) and all(
            s * (x_face - row[c]) > 0 for c in self.lx_cols
        )

    def stuck(self, buf: np.ndarray, j: int) -> bool:
        """Whether the run, at row ``j`` of ``buf``, progressed less than
        :data:`STUCK_PROGRESS` r over the last ``stuck_rows`` rows (from
        ``stuck_from``)."""
        row = buf[j]
        if not (float(row[0]) >= self.stuck_from and j >= self.stuck_rows):
            return False
        back = buf[j - self.stuck_rows]
        return (
            climb_progress(
                self.s * (back[self.xc] - row[self.xc]),
                [row[c] - back[c] for c in self.lz_cols],
            )
            < STUCK_PROGRESS * self.r
        )


def _drive(run: _Run, h: Handles, stepper, lead_cols: list[int], bar, messages) -> tuple:
    """Step the run and record a row every record interval until it ends (tipped over,
    up and ``after_climb`` s on, stuck, or its duration).

    Returns
    -------
    rec : the rows recorded (the stepper's columns, time (s) first)
    t_tipped : float
        When the chassis tipped over (s), NaN if it did not.
    """
    p, T, callback = run.params, run.duration, run.callback
    nrec = int(round(T / run.record_dt))
    every = max(1, int(round(run.record_dt / p.timestep)))
    watch = _Watch.of(run, stepper.cols, lead_cols)
    buf = np.empty((min(nrec, 4095) + 1, stepper.cols["width"].stop))
    t_up = t_tipped = math.nan
    # the first sample: the rover at rest, before any step
    status = stepper.advance(0, buf, 0)
    j = 0
    while True:
        t_j = float(buf[j, 0])
        if status == cloop.BAD_STATE:
            raise instability_error(h, run.rover, p, run.pose, stepper.t_step, messages)
        if math.isnan(t_up) and watch.leads_up(buf[j]):
            t_up = t_j
        if callback is not None:
            callback(h.model, h.data)
        if bar and j % 20 == 0:
            bar(t_j, T)
        if status == cloop.TIPPED:
            t_tipped = t_j
            break
        if run.stop_when_climbed and not math.isnan(t_up) and t_j >= t_up + run.after_climb:
            break
        if watch.stuck(buf, j) or j == nrec:
            break
        j += 1
        if j == len(buf):
            more = np.empty((min(len(buf), nrec + 1 - len(buf)), buf.shape[1]))
            buf = np.concatenate([buf, more])
        status = stepper.advance(every, buf, j)
    return buf[: j + 1], t_tipped


def _series(rec: np.ndarray, col: dict, s: float, x0: float, rover: Rover) -> dict:
    """The time series of the recorded rows ``rec`` by short name: ``t`` (s), ``x``
    (m, forward travel of the chassis from ``x0``), ``y``, ``z`` (m), ``pitch``,
    ``tilt`` (rad), ``ws`` (rad/s, wheel speeds, positive driving forward), ``tau``
    (N*m), ``cur`` (A), ``fn``, ``fz`` (N), ``wz``, ``wx`` (m, wheel centres), ``psi``
    (rad) and ``mk`` (N*m, the spring moment)."""
    arr = {
        "t": rec[:, 0].copy(),
        "x": s * (x0 - rec[:, col["xpos"].start]),
        "y": rec[:, col["xpos"].start + 1].copy(),
        "z": rec[:, col["xpos"].start + 2].copy(),
        "pitch": np.array(
            [math.atan2(a, b) for a, b in rec[:, [col["r20"].start, col["r00"].start]]]
        ),
        "tilt": np.arccos(np.clip(rec[:, col["r22"].start], -1.0, 1.0)),
        "ws": s * rec[:, col["qvel"]],
        "tau": rec[:, col["tau"]].copy(),  # the motor law's: positive driving forward
        "cur": rec[:, col["cur"]].copy(),
        **{k: rec[:, col[k]].copy() for k in ("fn", "fz", "wz", "wx")},
    }
    q = rec[:, col["q"]]
    arr["psi"] = flat_pose(rover).psi + q
    arr["mk"] = np.array([[-spring_torque(rover, float(qi)) for qi in qs] for qs in q])
    return arr


def _classify_run(run: _Run, arr: dict, lead_cols: list[int], t_tipped: float):
    """:func:`~rbtools.dynamics.outcome.classify` of the series ``arr``
    (:func:`_series`), the leading wheels in ``lead_cols``."""
    rover, p, s = run.rover, run.params, run.direction.sign
    rim = np.mean(arr["ws"], axis=1) * rover.r
    lead_past = s * (run.x_face - arr["wx"][:, lead_cols])
    return classify(
        arr["t"],
        arr["x"],
        arr["wz"][:, lead_cols],
        lead_past,
        rim,
        run.terrain.boxes[0].height,
        rover.r,
        wheel_speed=arr["ws"],
        torque=arr["tau"],
        current=arr["cur"],
        peak_torque=p.motor.peak_torque,
        drive_speed=p.speed / rover.r,
        t_tipped=t_tipped,
    )


def _max_sinkage(wz: np.ndarray, r: float, hs: float) -> float:
    """The largest sinkage (m) of the wheels resting on flat ground (centres ``wz`` (m)
    below ``(r + hs) / 2``, ``hs`` the step height), 0 when none does."""
    low = wz[wz < 0.5 * (r + hs)]
    min_z_wheels = float(np.min(low)) if low.size else math.inf
    return max(0.0, r - min_z_wheels) if math.isfinite(min_z_wheels) else 0.0


def tip_cosine(p: DynamicsParams) -> float:
    """``cos(tip_over_deg)``: a chassis whose ``xmat[2, 2]`` (the vertical component of
    its up axis) falls below it is tipped over (the same number in both loops)."""
    return math.cos(math.radians(p.tip_over_deg))


def bogie_inertia(h: Handles, rover: Rover, pose: Pose) -> float:
    """The bogie's effective inertia about hinge E (kg*m^2) in ``pose``: ``1 /
    (M^-1)_ii`` of the joint-space inertia at the bogie joints (the smallest of the
    sides), what the spring drives.  Resets ``h.data`` to the pose."""
    mj = import_mujoco()
    m = h.model
    set_pose(h, rover, pose, "full")
    M = np.zeros((m.nv, m.nv))
    try:
        mj.mj_fullM(m, h.data, M)  # MuJoCo >= 3.4: (m, d, dst)
    except TypeError:  # pragma: no cover - older MuJoCo: (m, dst, qM)
        mj.mj_fullM(m, M, h.data.qM)
    Minv = np.linalg.inv(M)
    return float(min(1.0 / Minv[i, i] for i in h.bogie_dofs))


def spring_step_error(h: Handles, rover: Rover, p: DynamicsParams, pose: Pose) -> str | None:
    """Why the bogie's spring is too stiff for the time step, or None.

    MuJoCo integrates a joint's spring explicitly: on a bogie of effective inertia I
    (:func:`bogie_inertia`, in ``pose``) a spring of stiffness k oscillates at omega =
    sqrt(k / I), which the step follows only while omega * timestep <
    :data:`SPRING_STEP_LIMIT` (resets ``h.data`` to the pose)."""
    k, dt = rover.spring_k, p.timestep
    if not k > 0:
        return None
    I_b = bogie_inertia(h, rover, pose)
    omega = math.sqrt(k / I_b)
    if omega * dt < SPRING_STEP_LIMIT:
        return None
    k_max = I_b * (SPRING_STEP_LIMIT / dt) ** 2
    return (
        f"spring_k = {k:.6g} N*m/rad is too stiff for timestep = {dt:.6g} s: the bogie "
        f"(I = {I_b:.4g} kg*m^2 about hinge E) springs at omega = sqrt(spring_k / I) = "
        f"{omega:.4g} rad/s and MuJoCo integrates the spring explicitly, which follows it "
        f"only for omega * timestep < {SPRING_STEP_LIMIT:g} (here {omega * dt:.4g}; the "
        "run would be unstable, or wrong): use "
        f"spring_k < {k_max:.4g} N*m/rad at this timestep, or timestep < "
        f"{SPRING_STEP_LIMIT / omega:.4g} s (DynamicsParams.timestep)"
    )


def instability_error(
    h: Handles, rover: Rover, p: DynamicsParams, pose: Pose, t: float, messages
) -> ValueError:
    """The error of a run whose MuJoCo state went bad (NaN, Inf or huge values) in the
    step from time ``t``, naming the parameter most likely responsible: the spring when
    its frequency outruns the time step (:func:`spring_step_error`), else the time
    step."""
    counted = bad_state_warnings(h.data)
    said = "; ".join(dict.fromkeys(messages)) or ", ".join(counted) or "non-finite qpos/qvel"
    head = f"simulate: the MuJoCo state went bad in the step from t = {t:.6g} s ({said})"
    why = spring_step_error(h, rover, p, pose)
    if why is not None:
        return ValueError(f"{head}: {why}")
    I_b = bogie_inertia(h, rover, pose)
    turn = abs(rover.spring_preload) / I_b * p.timestep**2
    if turn > PRELOAD_STEP_TURN:
        return ValueError(
            f"{head}: spring_preload = {rover.spring_preload:.6g} N*m is too large for "
            f"timestep = {p.timestep:.6g} s: alone it would turn the bogie (I = "
            f"{I_b:.4g} kg*m^2 about hinge E) by M_k0 / I * timestep^2 = {turn:.4g} rad in "
            f"one step (more than {PRELOAD_STEP_TURN:g} rad a step does not integrate): use "
            f"|spring_preload| < {PRELOAD_STEP_TURN * I_b / p.timestep**2:.4g} N*m at this "
            "timestep"
        )
    return ValueError(
        f"{head}: the integration with timestep = {p.timestep:.6g} s "
        "(DynamicsParams.timestep) diverged; use a smaller timestep, or check the "
        f"rover's masses (m_body = {rover.m_body:.6g} kg, m_wheel = {rover.m_wheel:.6g} "
        f"kg), spring_preload = {rover.spring_preload:.6g} N*m and the contact solref = "
        f"{p.solref}"
    )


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

    def __init__(self, h: Handles, rover: Rover, p: DynamicsParams, s: float, mu):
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
        self.t_step = h.data.time  # the time at the start of the last step
        self.cos_tip = tip_cosine(p)
        # live views of the data: the warning counters of a bad state, qpos and qvel
        d = h.data
        self.bad_counts = d.warning.number
        self.bad_ids = np.array(warning_ids())
        self.qpos, self.qvel = d.qpos, d.qvel
        m = h.model
        if m.nu != nw or np.any(m.actuator_trnid[:, 0] != [m.dof_jntid[i] for i in h.wheel_dofs]):
            raise AssertionError("the actuators must be the wheel motors, in wheel order")

    def _accumulate(self):
        self.con = active_contacts(self.h)  # also the next step's, for the slip speeds
        fn, fz = wheel_contacts(self.h, self.con)
        self.acc_n += fn
        self.acc_z += fz
        self.n_acc += 1

    def _check(self) -> int:
        """:data:`~rbtools.dynamics.cloop.BAD_STATE` when MuJoCo counted a bad-state
        warning or qpos/qvel is not finite, :data:`~.cloop.TIPPED` when the chassis'
        up axis tilts past the tip-over angle, else :data:`~.cloop.RUNNING` (the C
        loop's ``check``)."""
        if self.bad_counts[self.bad_ids].any():
            return cloop.BAD_STATE
        if not (np.isfinite(self.qpos).all() and np.isfinite(self.qvel).all()):
            return cloop.BAD_STATE
        if self.h.data.xmat[self.h.root_body][8] < self.cos_tip:
            return cloop.TIPPED
        return cloop.RUNNING

    def advance(self, n: int, buf: np.ndarray, j: int) -> int:
        """``n`` steps (n = 0: sum the current contact forces only), each checked
        (:meth:`_check`), then record row ``j`` of ``buf``; a failed check ends the
        steps there.  Returns the check's code."""
        mj = import_mujoco()
        h, p, s, rover = self.h, self.p, self.s, self.rover
        m, d = h.model, h.data
        rc = cloop.RUNNING
        if n == 0:
            self._accumulate()
            rc = self._check()
        for _ in range(n if rc == cloop.RUNNING else 0):
            omega = s * d.qvel[h.wheel_dofs]
            ref = reference_speed(d.time - p.drive_delay, self.omega_max, self.alpha_max)
            ms = motor_step(p.motor, ref, omega, p.speed_gain, self.loop.integral)
            self.loop.update(p.motor, ms, ref - omega, p.timestep)
            self.ms = ms
            d.ctrl[:] = s * ms.torque
            if p.friction_model == "stribeck":
                v = slip_speeds(h, self.con)
                x = v / p.stribeck_velocity
                mu = self.mu_d + (self.mu_s - self.mu_d) * libm_exp(-(x * x))
                m.geom_friction[h.wheel_geoms, 0] = mu
            if self.const_spring:
                q = d.qpos[h.bogie_qpos]
                d.qfrc_applied[h.bogie_dofs] = [spring_torque(rover, float(qi)) for qi in q]
            self.t_step = d.time
            mj.mj_step(m, d)
            self._accumulate()
            rc = self._check()
            if rc != cloop.RUNNING:
                break
        c, row = self.cols, buf[j]
        row[0] = d.time
        row[c["xpos"]] = d.xpos[h.root_body]
        R = d.xmat[h.root_body]
        row[c["r20"]], row[c["r00"]], row[c["r22"]] = R[6], R[0], R[8]
        row[c["qvel"]] = d.qvel[h.wheel_dofs]
        row[c["fn"]] = self.acc_n / self.n_acc
        row[c["fz"]] = self.acc_z / self.n_acc
        row[c["tau"]] = self.ms.torque
        row[c["cur"]] = self.ms.current
        row[c["wz"]] = d.xpos[h.wheel_bodies][:, 2]
        row[c["wx"]] = d.xpos[h.wheel_bodies][:, 0]
        row[c["q"]] = d.qpos[h.bogie_qpos]
        self.acc_n, self.acc_z, self.n_acc = np.zeros_like(self.acc_n), np.zeros_like(self.acc_z), 0
        return rc


class _CStepper:
    """The same per-step work in C (:data:`rbtools.dynamics.cloop.SOURCE`), one call
    per record interval."""

    name = "c"

    def __init__(self, fn, h: Handles, rover: Rover, p: DynamicsParams, s: float, mu):
        ref = _NumpyStepper(h, rover, p, s, mu)  # validates, initial motor state
        self.cols = ref.cols
        m = h.model
        nw, nb = len(h.wheels), len(h.bogie_dofs)
        mot = p.motor
        N, R, k = mot.gear_ratio, mot.resistance, mot.k_t
        const_moment = rover.spring_k == 0  # k = 0 (a one-sided spring: numpy loop)
        self.iv = np.concatenate(
            [
                [nw, nb, h.root_body, p.friction_model == "stribeck", const_moment],
                h.wheel_dofs,
                h.wheel_bodies,
                h.wheel_geoms,
                h.bogie_dofs,
                h.bogie_qpos,
                h.wheel_lut,
            ]
        ).astype(np.intc)
        assert len(h.wheel_lut) == m.ngeom
        self.pv = np.array(
            [
                s,
                ref.omega_max,
                ref.alpha_max,
                p.drive_delay,
                p.timestep,
                k * N,
                R * mot.no_load_current,
                R,
                mot.voltage,
                mot.current_limit,
                mot.efficiency * N * k,
                mot.torque_limit,
                mot.no_load_current,
                OMEGA_EPS,
                p.speed_gain,
                p.speed_gain_i,
                ref.mu_s,
                ref.mu_d,
                p.stribeck_velocity,
                spring_torque(rover, 0.0) if const_moment else 0.0,
                ref.cos_tip,
            ],
            dtype=float,
        )
        self.st = np.zeros(5 * nw + 2)
        self.st[nw : 2 * nw] = ref.ms.torque
        self.st[2 * nw : 3 * nw] = ref.ms.current
        self.fn = fn
        self.args = (
            m._address,
            h.data._address,
            self.iv.ctypes.data,
            self.pv.ctypes.data,
            self.st.ctypes.data,
        )

    def advance(self, n: int, buf: np.ndarray, j: int) -> int:
        if not buf.flags.c_contiguous:
            raise ValueError("the record buffer must be C-contiguous")
        rc = self.fn(*self.args, n, buf.ctypes.data + j * buf.strides[0])
        if rc not in (cloop.RUNNING, cloop.TIPPED, cloop.BAD_STATE):
            raise RuntimeError(f"rb_advance failed ({rc})")
        return rc

    @property
    def t_step(self) -> float:
        """The time at the start of the last step (s)."""
        return float(self.st[-1])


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
