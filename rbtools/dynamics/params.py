"""Parameters the dynamic model needs beyond :class:`rbtools.Rover` (SI units).

The statics (:mod:`rbtools.statics`) and the MuJoCo model share one
:class:`rbtools.Rover` for every length, mass and spring value; what only dynamics needs
(track width, inertias, link masses, the DC gearmotors, the drive law, contact and
integration settings, the friction law) lives here, in :class:`DynamicsParams`.  The
gearmotor, :class:`~rbtools.motor.GearMotor`, and the default Pololu motor
(:data:`~rbtools.motor.POLOLU_LP6V_298`) are :mod:`rbtools.motor`'s, also found here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from rbtools.motor import POLOLU_LP6V_298, POLOLU_LP6V_298_NAME, GearMotor, check_numbers

#: GearMotor and the Pololu default are defined in rbtools.motor
__all__ = ["POLOLU_LP6V_298", "POLOLU_LP6V_298_NAME", "DynamicsParams", "GearMotor"]


@dataclass(frozen=True)
class DynamicsParams:
    """Everything the MuJoCo model needs that :class:`rbtools.Rover` does not hold.

    Attributes
    ----------
    track : float
        Lateral distance between the left and right wheel planes (m).
    wheel_width : float
        Width of the cylinder wheels (m).
    link_mass : float
        Mass of each rocker and each bogie (kg); the paper neglects them, MuJoCo needs
        a positive inertia for a jointed body, so they are small.
    link_mass_on_axles : bool
        Put each link's mass on its wheel axles and take it off those wheels (the
        rocker's at C's centre, the bogie's midway between A's and B's, half off each):
        the model's masses then load the rover exactly as the statics' wheel masses do
        (only the inertias differ, which the statics do not see).  Default False.
    wheel_shape : "cylinder" or "sphere"
        Collision shape of the wheels (radius r).  "cylinder" (default, width
        ``wheel_width``) touches flat ground along a line across its width, at its edge
        once the side rolls; "sphere" touches it at one point, the centre minus r along
        the ground normal, whatever the roll: the contact of the statics (the
        whole-rover cross-check).
    link_radius : float
        Radius of the (visual, non-colliding) link capsules (m).
    chassis_size : (float, float, float)
        Full length, width and height of the chassis box (m): inertia and picture only,
        the chassis does not collide.
    bogie_stops : (float, float) or None
        Mechanical stops of the bogie about hinge E: the range of ``psi - psi0`` (rad);
        None for none.  Only for a rover without stops of its own: the rover's
        ``bogie_range`` (and ``rocker_range``), where given, is the model's
        (:mod:`rbtools.dynamics.mjcf`).  Default +-35 deg, beyond every pose of the
        statics (Tables IV-V turn it by -13.5 and +12.9 deg); without stops the bogie
        flips over when the rover drives rocker-forward into the step.
    tip_over_deg : float
        Tip-over angle (deg): a run whose chassis tilts further than this from the
        level (the angle between the chassis' up axis and the vertical: roll, pitch or
        both) stops at that step and is "tipped over"
        (:func:`rbtools.dynamics.simulate`).  Default 90 deg: the chassis on its side,
        nose or tail; in (0, 180].
    motor : GearMotor
        The six wheel gearmotors.
    speed : float
        Maximum rover speed of the drive law (m/s); the wheel speed limit is ``speed / r``.
        Default 2 cm/s, the speed the paper's introduction gives for rovers.
    acceleration : float
        Maximum acceleration of the drive law (m/s^2) of the reference speed ramp.
    drive_delay : float
        Time (s) the motors wait before the speed ramp starts, so that the rover first
        rests on the ground under its weight (and spring) alone (Fig. 34's first 0.1 s).
    speed_gain : float
        Proportional gain of the wheel speed loop (V per rad/s), on top of the
        back-EMF feed-forward.
    speed_gain_i : float
        Integral gain of the wheel speed loop (V per rad).
    timestep : float
        Integration step (s).
    solref : (float, float)
        Contact time constant (s) and damping ratio (MuJoCo ``solref``).
    solimp : (float, float, float)
        Contact impedance (MuJoCo ``solimp`` first three values).
    impratio : float
        Ratio of frictional to normal constraint impedance (stiffer friction if > 1).
    friction_model : "stribeck", "static" or "dynamic"
        How the paper's static/dynamic pair becomes MuJoCo's one coefficient:
        "stribeck" (default) updates each wheel's coefficient every step from its slip
        speed, ``mu = mu_d + (mu_s - mu_d) exp(-(v/v_s)^2)`` (the paper's Eq. 22,
        mu(V_r) continuous); "static"/"dynamic" use one of the two throughout.
    stribeck_velocity : float
        v_s of the "stribeck" law (m/s).
    step_height : float or None
        Height of the step (m); None means the wheel radius (the paper's case).
    gap : float
        Initial clearance between the leading wheels and the step face (m).
    """

    track: float = 0.20
    wheel_width: float = 0.02
    link_mass: float = 0.005
    link_mass_on_axles: bool = False
    wheel_shape: str = "cylinder"
    link_radius: float = 0.004
    chassis_size: tuple[float, float, float] = (0.20, 0.16, 0.05)
    bogie_stops: tuple[float, float] | None = (-math.radians(35.0), math.radians(35.0))
    tip_over_deg: float = 90.0
    motor: GearMotor = field(default_factory=GearMotor)
    speed: float = 0.02
    acceleration: float = 0.1
    drive_delay: float = 0.1
    speed_gain: float = 5.0
    speed_gain_i: float = 50.0
    timestep: float = 5e-4
    solref: tuple[float, float] = (0.004, 1.0)
    solimp: tuple[float, float, float] = (0.95, 0.99, 0.001)
    impratio: float = 10.0
    friction_model: str = "stribeck"
    stribeck_velocity: float = 2e-3
    step_height: float | None = None
    gap: float = 2e-4

    def __post_init__(self):
        check_numbers(
            self,
            (
                "track",
                "wheel_width",
                "link_mass",
                "link_radius",
                "speed",
                "acceleration",
                "timestep",
                "impratio",
                "stribeck_velocity",
            ),
            ("speed_gain", "speed_gain_i", "gap", "drive_delay"),
        )
        if self.wheel_shape not in ("cylinder", "sphere"):
            raise ValueError(
                f"wheel_shape must be 'cylinder' or 'sphere', got {self.wheel_shape!r}"
            )
        if self.friction_model not in ("stribeck", "static", "dynamic"):
            raise ValueError(
                "friction_model must be 'stribeck', 'static' or 'dynamic', "
                f"got {self.friction_model!r}"
            )
        if self.step_height is not None and not (
            math.isfinite(self.step_height) and self.step_height >= 0
        ):
            raise ValueError(f"step_height must be >= 0 (m) or None, got {self.step_height!r}")
        if self.bogie_stops is not None and not (
            len(self.bogie_stops) == 2 and self.bogie_stops[0] < 0 < self.bogie_stops[1]
        ):
            raise ValueError(
                f"bogie_stops must be (lower < 0 < upper) rad or None, got {self.bogie_stops!r}"
            )
        t = self.tip_over_deg
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not (0 < t <= 180):
            raise ValueError(f"tip_over_deg must lie in (0, 180] deg, got {t!r}")
        if len(self.solref) != 2 or not all(v > 0 for v in self.solref):
            raise ValueError(f"solref must be two positive numbers, got {self.solref!r}")
        if len(self.chassis_size) != 3 or not all(v > 0 for v in self.chassis_size):
            raise ValueError(
                f"chassis_size must be three positive lengths, got {self.chassis_size!r}"
            )
        if self.solref[0] < 2 * self.timestep:
            raise ValueError(
                f"solref time constant {self.solref[0]} s must be >= 2 * timestep "
                f"= {2 * self.timestep} s (MuJoCo would clamp it)"
            )

    def with_(self, **changes) -> DynamicsParams:
        return replace(self, **changes)

    @classmethod
    def crosscheck(cls, **changes) -> DynamicsParams:
        """The model of the whole-rover cross-check with the statics
        (:mod:`rbtools.dynamics.whole`): sphere wheels (the statics' point contact),
        rockers and bogies of 1 g with their masses on the wheel axles (the statics'
        mass distribution); ``changes`` as :meth:`with_`."""
        return cls(wheel_shape="sphere", link_mass=1e-3, link_mass_on_axles=True, **changes)
