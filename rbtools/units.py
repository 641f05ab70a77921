"""Units: the one table of unit spellings that rover files, the command line and the
reports read.

SI inside (m, kg, N, N*m, rad).  A value given in another unit carries the unit in its
name, as a suffix (``L1_mm``, ``spring_preload_Nmm``, ``gamma_deg``).  Each kind of
quantity maps its suffixes to the conversion to SI: a decimal exponent (an exact shift,
``mm`` -> -3), or a name for a conversion that is not a power of ten (``deg``, ``rpm``).
"""

from __future__ import annotations

import math
from decimal import Decimal

#: 1 revolution per minute in rad/s
RPM = 2 * math.pi / 60

#: kind of quantity -> {unit suffix: decimal exponent to SI, or "deg" / "rpm"}
UNITS: dict[str, dict[str, int | str]] = {
    "length": {"mm": -3, "m": 0},
    "angle": {"deg": "deg", "rad": 0},
    "mass": {"kg": 0, "g": -3},
    "accel": {"m_per_s2": 0},
    "moment": {"Nmm": -3, "Nm": 0},
    "stiffness": {"Nmm_per_rad": -3, "Nm_per_rad": 0},
    "voltage": {"V": 0},
    "speed": {"rpm": "rpm", "rad_per_s": 0},
    "current": {"A": 0, "mA": -3},
    "torque": {"Nm": 0, "Nmm": -3},
    "inertia": {"kg_m2": 0, "g_cm2": -7},
    "ratio": {},
}

#: the SI unit of each kind, as tables and JSON keys name it ("" dimensionless)
SI_UNIT = {
    "length": "m",
    "angle": "rad",
    "mass": "kg",
    "accel": "m_per_s2",
    "moment": "Nm",
    "stiffness": "Nm_per_rad",
    "voltage": "V",
    "speed": "rad_per_s",
    "current": "A",
    "torque": "Nm",
    "inertia": "kg_m2",
    "ratio": "",
}

#: a rover field -> its kind (the fields of :class:`rbtools.rover.Rover` that take units)
FIELD_KIND = {
    **dict.fromkeys(("L1", "L2", "L3", "L4", "r", "e"), "length"),
    "gamma": "angle",
    "beta": "angle",
    "m_body": "mass",
    "m_wheel": "mass",
    "g": "accel",
    "spring_preload": "moment",
    "spring_k": "stiffness",
}


def to_si(value: float, unit: int | str) -> float:
    """``value`` given in a unit (an entry of :data:`UNITS`) in SI; decimal shifts are
    exact (``72.5`` mm is ``0.0725`` m, not ``0.07250000000000001``)."""
    if unit == "deg":
        return math.radians(value)
    if unit == "rpm":
        return float(value) * RPM
    if unit == 0:
        return float(value)
    return float(Decimal(repr(float(value))).scaleb(unit))


def from_si(value: float, unit: int | str) -> float:
    """``value`` (SI) in a unit of :data:`UNITS`; decimal shifts are exact, as in
    :func:`to_si` (``0.0725`` m is ``72.5`` mm)."""
    if unit == "deg":
        return math.degrees(value)
    if unit == "rpm":
        return value / RPM
    if unit == 0:
        return float(value)
    return float(Decimal(repr(float(value))).scaleb(-unit))


def units_text(field: str, units: dict) -> str:
    """The accepted spellings of a key, ``L1_mm or L1_m``."""
    return " or ".join(f"{field}_{u}" for u in units)
