"""Dynamic verification of step climbing in MuJoCo (paper Section 6).

``rbtools.dynamics`` imports MuJoCo; ``import rbtools`` does not (``rbtools.simulate``
loads this package on first use).  See docs/dynamics.md.
"""

from rbtools.dynamics.climb import (
    ClimbCheck,
    DynamicAgreement,
    check_climb,
    dynamic_agreement,
)
from rbtools.dynamics.mjcf import (
    Box,
    Terrain,
    bogie_stops,
    full_rover_of,
    mjcf,
    spring_attributes,
    wheel_names,
)
from rbtools.dynamics.motors import motor_step, reference_speed, steady_speed
from rbtools.dynamics.outcome import OUTCOMES, Classification, classify, wheel_states
from rbtools.dynamics.params import DynamicsParams
from rbtools.dynamics.rest import Settled, SettledFull, settle, settle_full
from rbtools.dynamics.result import SimResult
from rbtools.dynamics.simulate import simulate, start_pose
from rbtools.motor import POLOLU_LP6V_298, GearMotor

__all__ = [
    "OUTCOMES",
    "POLOLU_LP6V_298",
    "Box",
    "Classification",
    "ClimbCheck",
    "DynamicAgreement",
    "DynamicsParams",
    "GearMotor",
    "Settled",
    "SettledFull",
    "SimResult",
    "Terrain",
    "bogie_stops",
    "check_climb",
    "classify",
    "dynamic_agreement",
    "full_rover_of",
    "mjcf",
    "motor_step",
    "reference_speed",
    "settle",
    "settle_full",
    "simulate",
    "spring_attributes",
    "start_pose",
    "steady_speed",
    "wheel_names",
    "wheel_states",
]
