"""DC gearmotor equations and the paper's drive law (Section 6), vectorised over wheels.

Every step, for each wheel with speed ``omega`` (rad/s):

1. reference speed (the drive law): ``omega_ref(t) = min(omega_max, a_max (t - t0) / r)``
   after a delay ``t0`` (zero before), the speed rising to its maximum without exceeding
   the maximum acceleration;
2. speed loop: ``V = K_e N omega_ref + R i0 sign(omega_ref) + G e + G_i int(e) dt``
   with ``e = omega_ref - omega``, clipped to the supply voltage (back-EMF feed-forward
   plus a PI term whose integral stops growing while the voltage or current saturates);
3. electrical equation (inductance neglected): ``i = (V - K_e N omega) / R``, clipped
   to the driver current limit;
4. mechanical equation: ``tau = eta N K_t (i - i0 s(omega))`` with ``s`` a smooth sign,
   clipped to the gearbox torque limit (the torque capacity).

The rotor inertia enters the MuJoCo model as the wheel joint's armature ``N^2 J``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rbtools.motor import GearMotor

#: wheel speed (rad/s) below which the motor's own friction is smoothed toward zero
OMEGA_EPS = 1e-3

#: tanh and exp of the C library, element by element (numpy's own SIMD versions differ
#: in the last bit): the compiled loop of :mod:`rbtools.dynamics.cloop` calls the same
#: functions, so the two loops agree to the bit
_libm_tanh = np.frompyfunc(math.tanh, 1, 1)
_libm_exp = np.frompyfunc(math.exp, 1, 1)


def libm_tanh(x) -> np.ndarray:
    """``tanh`` of the C library (``math.tanh``) element by element, as a float array."""
    return np.asarray(_libm_tanh(x), dtype=float)


def libm_exp(x) -> np.ndarray:
    """``exp`` of the C library (``math.exp``) element by element, as a float array."""
    return np.asarray(_libm_exp(x), dtype=float)


@dataclass(frozen=True)
class MotorState:
    """Motor outputs for each wheel at one instant (arrays over wheels)."""

    voltage: np.ndarray  # V
    current: np.ndarray  # A
    torque: np.ndarray  # N*m at the wheel


def reference_speed(t: float, omega_max: float, alpha_max: float) -> float:
    """Drive law: wheel speed reference (rad/s) at time ``t`` (s), a ramp of slope
    ``alpha_max`` (rad/s^2) up to ``omega_max`` (rad/s)."""
    return min(omega_max, alpha_max * max(t, 0.0))


def motor_step(
    motor: GearMotor,
    omega_ref: np.ndarray | float,
    omega: np.ndarray,
    gain: float,
    integral: np.ndarray | float = 0.0,
) -> MotorState:
    """Voltage, current and wheel torque of the motors for the wheel speeds ``omega``.

    Parameters
    ----------
    motor : GearMotor
    omega_ref : reference wheel speed(s) (rad/s)
    omega : measured wheel speeds (rad/s)
    gain : speed-loop proportional gain (V per rad/s of wheel speed error)
    integral : the speed loop's integral term (V), see :class:`SpeedLoop`
    """
    omega = np.asarray(omega, dtype=float)
    N, R, k = motor.gear_ratio, motor.resistance, motor.k_t
    ref = np.asarray(omega_ref, dtype=float)
    v = k * N * ref + R * motor.no_load_current * np.sign(ref) + gain * (ref - omega) + integral
    v = np.clip(v, -motor.voltage, motor.voltage)
    i = np.clip((v - k * N * omega) / R, -motor.current_limit, motor.current_limit)
    fr = motor.no_load_current * libm_tanh(omega / OMEGA_EPS)
    tau = motor.wheel_torque(i, fr)
    tau = np.clip(tau, -motor.torque_limit, motor.torque_limit)
    return MotorState(v, i, tau)


def steady_speed(motor: GearMotor, voltage: float, load_torque: float) -> float:
    """Wheel speed (rad/s) at a constant ``voltage`` (V) and wheel load torque (N*m) in
    steady state, from the electrical and mechanical equations (no limits)."""
    N, R, k, eta = motor.gear_ratio, motor.resistance, motor.k_t, motor.efficiency
    i = load_torque / (eta * N * k) + motor.no_load_current
    return (voltage - R * i) / (k * N)


class SpeedLoop:
    """Integral state of the wheel speed loops (anti-windup: the integral is frozen on
    wheels whose voltage or current is at its limit)."""

    def __init__(self, n: int, gain_i: float):
        if not gain_i >= 0:
            raise ValueError(f"gain_i must be >= 0 (V per rad), got {gain_i!r}")
        self.gain_i = gain_i
        self.integral = np.zeros(n)

    def update(self, motor: GearMotor, state: MotorState, error: np.ndarray, dt: float):
        free = (np.abs(state.voltage) < motor.voltage) & (
            np.abs(state.current) < motor.current_limit
        )
        self.integral = self.integral + np.where(free, self.gain_i * error * dt, 0.0)
