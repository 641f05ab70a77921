"""The wheel gearmotor: a brushed DC motor with a gearbox (:class:`GearMotor`), and the
default motor of every simulation.

A core type: the rover files (:mod:`rbtools.files.rover`, the ``[motor]`` table), the
command line and the MuJoCo model (:mod:`rbtools.dynamics`) all read it; it needs
neither NumPy nor MuJoCo.  SI units.

Motor data
----------
:class:`GearMotor` defaults are the Pololu **298:1 Micro Metal Gearmotor LP 6V** (items
#1094/#2208), row "297.92:1" of the performance table in *Pololu Micro Metal Gearmotors*
datasheet (Pololu Corporation, Rev 2.0 May 2018 / Rev 4.1 June 2019): at 6 V, no-load
45 RPM and 0.02 A, stall (extrapolated) 20 kg*mm and 0.36 A; Pololu's recommended upper
limit for the instantaneous output torque of gearboxes other than 380:1 and 1000:1 is
2 kg*cm.  The datasheet gives no rotor inertia and no inductance: ``rotor_inertia`` is an
assumed typical value for a 10 mm brushed motor (1e-8 kg*m^2) and the inductance is
neglected (electrical time constant far below the mechanical one).  The motor constants
follow from the datasheet in :meth:`GearMotor.from_datasheet`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from rbtools.units import RPM

KG_MM = 9.81e-3  # 1 kg*mm in N*m (Pololu's torque unit)


def _from_figures(voltage, no_load_speed, no_load_current, stall_torque, stall_current, gear_ratio):
    """(R, K_t, eta) from a datasheet row in SI (no-load speed in rad/s at the output);
    see :meth:`GearMotor.from_figures`.  eta may exceed 1 (figures that do not fit)."""
    R = voltage / stall_current
    k = (voltage - R * no_load_current) / (no_load_speed * gear_ratio)
    eta = stall_torque / (gear_ratio * k * (stall_current - no_load_current))
    return R, k, eta


#: Pololu 298:1 Micro Metal Gearmotor LP 6V datasheet row (V, RPM, A, N*m, A, ratio):
#: the default motor of every simulation (``GearMotor()``)
POLOLU_LP6V_298 = (6.0, 45.0, 0.02, 20 * KG_MM, 0.36, 297.92)
#: its name, for the text of results
POLOLU_LP6V_298_NAME = "Pololu 298:1 Micro Metal Gearmotor LP 6V"
_V, _RPM0, _I0, _TS, _IS, _N = POLOLU_LP6V_298
_R, _KT, _ETA = _from_figures(_V, _RPM0 * RPM, _I0, _TS, _IS, _N)


def check_numbers(obj, names, allow_zero=()):
    """Every number among the fields of the dataclass ``obj`` finite, those in ``names``
    > 0 and those in ``allow_zero`` >= 0; else ValueError naming the field (the checks
    of :class:`GearMotor` and :class:`rbtools.dynamics.params.DynamicsParams`)."""
    for f in fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            continue
        if not math.isfinite(v):
            raise ValueError(f"{f.name} must be finite, got {v!r}")
        if f.name in names and not v > 0:
            raise ValueError(f"{f.name} must be > 0, got {v!r}")
        if f.name in allow_zero and v < 0:
            raise ValueError(f"{f.name} must be >= 0, got {v!r}")


@dataclass(frozen=True)
class GearMotor:
    """A brushed DC motor with a gearbox, driving one wheel.

    Electrical: ``V = R i + K_e N omega`` (inductance neglected); mechanical: wheel torque
    ``tau = eta N (K_t i - K_t i0 sign(omega))`` clipped to ``torque_limit``; the driver
    clips ``|V| <= voltage`` and ``|i| <= current_limit``.  ``omega`` is the wheel speed.

    Attributes
    ----------
    resistance : float
        Armature resistance R (ohm).
    k_t : float
        Torque constant K_t (N*m/A) = back-EMF constant K_e (V*s/rad), SI.
    gear_ratio : float
        Gear ratio N (motor turns per wheel turn).
    efficiency : float
        Gearbox efficiency eta (0, 1].
    no_load_current : float
        i0 (A): the current that overcomes the motor's own friction.
    voltage : float
        Supply voltage limit (V).
    current_limit : float
        Driver current limit (A).
    torque_limit : float
        Maximum output torque at the wheel (N*m), the gearbox rating.
    rotor_inertia : float
        Rotor inertia (kg*m^2); the wheel joint gets ``N^2`` times this as armature.
    """

    resistance: float = _R
    k_t: float = _KT
    gear_ratio: float = POLOLU_LP6V_298[5]
    efficiency: float = _ETA
    no_load_current: float = POLOLU_LP6V_298[2]
    voltage: float = POLOLU_LP6V_298[0]
    current_limit: float = POLOLU_LP6V_298[4]
    torque_limit: float = POLOLU_LP6V_298[3]
    rotor_inertia: float = 1e-8

    def __post_init__(self):
        check_numbers(
            self,
            (
                "resistance",
                "k_t",
                "gear_ratio",
                "efficiency",
                "voltage",
                "current_limit",
                "torque_limit",
            ),
            ("no_load_current", "rotor_inertia"),
        )
        if self.efficiency > 1:
            raise ValueError(f"efficiency must be <= 1, got {self.efficiency!r}")

    @classmethod
    def from_datasheet(
        cls,
        voltage: float,
        no_load_rpm: float,
        no_load_current: float,
        stall_torque: float,
        stall_current: float,
        gear_ratio: float,
        **kw,
    ) -> GearMotor:
        """Motor constants from a datasheet row (torque at the output shaft in N*m, the
        no-load speed of the output shaft in RPM): :meth:`from_figures` with
        ``no_load_speed = no_load_rpm * 2 pi / 60``."""
        if not (math.isfinite(no_load_rpm) and no_load_rpm > 0):
            raise ValueError(f"no_load_rpm must be > 0, got {no_load_rpm!r}")
        return cls.from_figures(
            voltage,
            no_load_rpm * RPM,
            no_load_current,
            stall_torque,
            stall_current,
            gear_ratio,
            **kw,
        )

    @classmethod
    def from_figures(
        cls,
        voltage: float,
        no_load_speed: float,
        no_load_current: float,
        stall_torque: float,
        stall_current: float,
        gear_ratio: float,
        **kw,
    ) -> GearMotor:
        """Motor constants from a datasheet row in SI units.

        Parameters
        ----------
        voltage : float
            Rated voltage (V), also the supply limit.
        no_load_speed : float
            Output shaft speed at the rated voltage without load (rad/s).
        no_load_current : float
            Current without load (A), ``0 <= i0 < stall_current``.
        stall_torque : float
            Output shaft torque at zero speed (N*m); also the gearbox torque limit unless
            ``torque_limit`` is given.
        stall_current : float
            Current at zero speed (A); also the driver current limit unless
            ``current_limit`` is given.
        gear_ratio : float
            Motor turns per output turn.
        **kw
            Other :class:`GearMotor` fields (``torque_limit``, ``current_limit``,
            ``rotor_inertia``).

        ``R = V / i_stall``; ``K_e = (V - R i0) / (N omega0)``; the gearbox efficiency
        ``eta`` makes the stall torque ``eta N K_t (i_stall - i0)`` match the datasheet.

        Raises
        ------
        ValueError
            naming the figure: not finite, not > 0, ``no_load_current`` outside
            ``[0, stall_current)``, or a ``stall_torque`` above what the electrical
            figures give at 100 % gearbox efficiency.
        """
        for name, v in (
            ("voltage", voltage),
            ("no_load_speed", no_load_speed),
            ("stall_torque", stall_torque),
            ("stall_current", stall_current),
            ("gear_ratio", gear_ratio),
        ):
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be > 0, got {v!r}")
        if not 0 <= no_load_current < stall_current:
            raise ValueError(
                f"no_load_current must lie in [0, stall_current = {stall_current}) A, "
                f"got {no_load_current!r}"
            )
        R, k, eta = _from_figures(
            voltage, no_load_speed, no_load_current, stall_torque, stall_current, gear_ratio
        )
        if not eta <= 1:
            full = stall_torque / eta
            raise ValueError(
                f"stall_torque = {stall_torque!r} N*m is more than the other figures give "
                f"at 100 % gearbox efficiency (N K_t (i_stall - i0) = {full:.6g} N*m, "
                f"eta = {eta:.4g} > 1)"
            )
        kw.setdefault("torque_limit", stall_torque)
        kw.setdefault("current_limit", stall_current)
        return cls(R, k, gear_ratio, eta, no_load_current, voltage, **kw)

    @property
    def armature(self) -> float:
        """Rotor inertia reflected to the wheel, ``N^2 J_rotor`` (kg*m^2)."""
        return self.gear_ratio**2 * self.rotor_inertia

    @property
    def no_load_speed(self) -> float:
        """Wheel speed at full voltage and no load (rad/s), from the equations."""
        return (self.voltage - self.resistance * self.no_load_current) / (
            self.k_t * self.gear_ratio
        )

    def wheel_torque(self, current, friction_current=None):
        """Wheel torque (N*m) at the motor current ``current`` (A, a number or an array):
        ``eta N K_t (i - i_f)``, the friction current ``i_f`` by default the no-load
        current (the motor at rest or turning forward); before the torque limit."""
        i_f = self.no_load_current if friction_current is None else friction_current
        return self.efficiency * self.gear_ratio * self.k_t * (current - i_f)

    @property
    def stall_torque(self) -> float:
        """Wheel torque at zero speed and full voltage (N*m), from the equations, before
        the current and torque limits."""
        return self.wheel_torque(self.voltage / self.resistance)

    @property
    def peak_torque(self) -> float:
        """The largest wheel torque the motor gives (N*m): the stall torque
        :attr:`stall_torque`, within the current limit (``eta N K_t (i_max - i0)``)
        and the gearbox limit ``torque_limit``.  What a wheel can ask of its motor: a
        stalled motor sits at it (:func:`rbtools.dynamics.classify`), and the statics'
        wheel torques are compared with it (``rbtools climb``)."""
        tau = self.wheel_torque(min(self.voltage / self.resistance, self.current_limit))
        return min(tau, self.torque_limit)
