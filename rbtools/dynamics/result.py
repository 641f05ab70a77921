"""A simulated run (:func:`rbtools.dynamics.simulate.simulate`): its time series,
outcome and summary (:class:`SimResult`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rbtools.dynamics.outcome import FINAL_WINDOW


@dataclass(frozen=True)
class SimResult:
    """A simulated run (arrays sampled every ``record_dt``; per-wheel arrays have one
    column per name in ``wheels``: A_L, B_L, C_L, A_R, B_R, C_R).

    Attributes
    ----------
    climbed : bool
        The leading wheels got over the step (:func:`classify`).
    outcome : str
        One of :data:`OUTCOMES`: "climbed", "tipped over", "stuck, motors stalled",
        "stuck, motors stalled and wheels slipping", "stuck, wheels slipping", "stuck"
        or "climbing".
    t : (n,) time (s)
    x : (n,) longitudinal position: forward travel of the chassis (hinge D midpoint)
        from its start, positive in the direction of travel (m)
    y : (n,) lateral drift of the chassis (m)
    z : (n,) chassis height (m)
    pitch : (n,) chassis pitch, counter-clockwise in the x-z drawing (rad)
    tilt : (n,) angle between the chassis' up axis and the vertical (rad, >= 0: roll,
        pitch or both); past ``DynamicsParams.tip_over_deg`` the run stops "tipped over"
    t_tipped : float
        Time (s) of the step at which the chassis tilted past the tip-over angle (the
        run's last sample), nan if it did not.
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
    tilt: np.ndarray = field(default_factory=lambda: np.zeros(0))
    t_tipped: float = math.nan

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
            "t_tipped": None if math.isnan(self.t_tipped) else self.t_tipped,
            "max_tilt_deg": float(np.degrees(np.max(self.tilt))) if len(self.tilt) else None,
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
            "tilt",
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
        return out
