"""The outcome of a simulated run (:func:`rbtools.dynamics.simulate.simulate`): the
thresholds, each written only here, the end state of each wheel (:func:`wheel_states`)
and the classification of a run from its trajectory (:func:`classify`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: the thresholds of :func:`classify`, each written only here
#: climbed: every leading wheel centre over the step's top and this many r above it
CLIMB_CLEARANCE = 0.75
#: stuck: less progress (:func:`climb_progress`: forward travel of the chassis, or the
#: rise of a leading wheel) than this many r over the final window
STUCK_PROGRESS = 0.05
#: wheels slipping: slip ratio ``1 - progress / (omega r dt)`` above this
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
    "tipped over",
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
        "climbed"; "tipped over" (the chassis tilted past the tip-over angle,
        :attr:`~rbtools.dynamics.params.DynamicsParams.tip_over_deg`: the run stopped
        there, whatever the wheels had done before); "stuck, motors stalled" (no
        progress, motors at their peak torque, wheels standing); "stuck, motors
        stalled and wheels slipping" (some of each); "stuck, wheels slipping" (no
        progress, wheels turning); "stuck" (no progress, neither); or "climbing"
        (still progressing when the run ended).
    climbed : bool
    t_climbed : float
        s, nan if not climbed.
    slip : float
        Mean slip ratio over the final window (1 = spinning in place).
    progress : float
        Progress over the final window (m, :func:`climb_progress`): the chassis'
        forward travel, or the largest rise of a leading wheel's centre if more.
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


def climb_progress(dx: float, lead_rise) -> float:
    """The progress of a run over a window (m): the chassis' forward travel ``dx`` or
    the largest rise of a leading wheel's centre (``lead_rise``, one per leading wheel),
    whichever is more.

    A wheel climbing the face of a step pivots its bogie about its contact with the
    face: on a step taller than the wheel radius the chassis rolls back while the wheel
    rises (the README's robust optimum with +-35 deg stops at 71.9 mm: 16.6 mm back
    over the first 3.3 s while wheel A rises 46 mm at about 15 mm/s), so forward travel
    alone would call a climbing rover stuck.  The same measure ends a run early
    (``simulate(stop_when_stuck=)``) and classifies it (:func:`classify`)."""
    rise = np.asarray(lead_rise, float)
    return max(float(dx), float(np.max(rise))) if rise.size else float(dx)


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
    progress : progress of the rover over the window (m, :func:`climb_progress`)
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
    t_tipped: float = math.nan,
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
    t_tipped : time (s) at which the chassis tilted past the tip-over angle, nan if it
        did not: the run is then "tipped over" (not climbed).

    Climbed: every leading wheel has its centre over the top of the step, at least
    :data:`CLIMB_CLEARANCE` r above it.  Otherwise, over the final ``window``: less than
    :data:`STUCK_PROGRESS` r of progress (:func:`climb_progress`: the chassis' forward
    travel, or a leading wheel's rise up the face if more) is stuck: "stuck, motors
    stalled" when some motors are stalled and no wheel slips, "stuck, motors stalled
    and wheels slipping" when some of each, else "stuck, wheels slipping" with a mean
    slip ratio ``1 - progress / (omega r dt)`` above :data:`SLIP_RATIO`, else "stuck";
    more progress is "climbing".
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
    zs = lead_z[sel]
    progress = climb_progress(float(x[sel][-1] - x[sel][0]), zs[-1] - zs[0])
    rim = float(np.trapezoid(wheel_rim_speed[sel], t[sel]))
    slip = 1.0 - progress / rim if rim > 1e-9 else 0.0
    states: tuple[str, ...] = ()
    end: dict[str, tuple[float, ...]] = {}
    if wheel_speed is not None and torque is not None:
        if peak_torque is None or drive_speed is None:
            raise ValueError("classify: wheel_speed and torque need peak_torque and drive_speed")
        for name, arr in (
            ("end_wheel_speed", wheel_speed),
            ("end_torque", torque),
            ("end_current", current),
        ):
            if arr is None:
                continue
            a = np.asarray(arr, float).reshape(len(t), -1)[sel]
            end[name] = tuple(float(v) for v in np.mean(a, axis=0))
        states = wheel_states(
            progress,
            span,
            r,
            end["end_wheel_speed"],
            end["end_torque"],
            peak_torque,
            drive_speed,
        )
    cl = {"slip": slip, "progress": progress, "wheel_states": states, **end}
    if not math.isnan(t_tipped):
        return Classification("tipped over", False, math.nan, **cl)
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
