"""Rover files: a rover described in TOML, with the unit of every value in its key.

A rover file has four tables; every key is a :class:`~rbtools.rover.Rover` field name
followed by its unit, so the unit can never be forgotten::

    name = "paper"                    # optional: name and description (strings)

    [geometry]                        # lengths: _mm or _m; angles: _deg or _rad
    L1_mm = 72.5
    L2_mm = 72.5
    L3_mm = 126.46
    L4_mm = 56.23
    r_mm = 33.0
    gamma_deg = 90.0
    beta_deg = 120.0

    [mass]                            # masses: _kg or _g
    m_body_kg = 0.50
    m_wheel_kg = 0.052
    g_m_per_s2 = 9.81                 # optional, default 9.81
    e_mm = 0.0                        # optional, default 0 (toward wheel A > 0)

    [spring]                          # optional table, default: no spring
    spring_preload_Nmm = 0.0          # _Nmm or _Nm
    spring_k_Nmm_per_rad = 0.0        # _Nmm_per_rad or _Nm_per_rad
    spring_one_sided = false

    [friction]                        # optional table, dimensionless coefficients
    static = 0.55
    dynamic = 0.5

    [limits]                          # optional: joint stops, _deg or _rad, from the
    bogie_min_deg = -35.0             # flat pose; a pair (min < 0 < max) or none
    bogie_max_deg = 35.0              # the bogie about E (psi - psi0)
    rocker_min_deg = -20.0            # the rocker about D relative to the body
    rocker_max_deg = 20.0

    [motor]                           # optional: the wheel gearmotor's datasheet row
    voltage_V = 6.0                   # rated voltage (also the supply limit)
    no_load_speed_rpm = 45.0          # output shaft: _rpm or _rad_per_s
    no_load_current_A = 0.02          # _A or _mA
    stall_torque_Nmm = 196.2          # output shaft: _Nmm or _Nm
    stall_current_A = 0.36            # _A or _mA
    gear_ratio = 297.92               # motor turns per wheel turn (no unit)
    torque_limit_Nmm = 196.2          # optional: gearbox rating, default the stall torque
    current_limit_A = 0.36            # optional: driver limit, default the stall current
    rotor_inertia_kg_m2 = 1e-8        # optional (_kg_m2 or _g_cm2), default 1e-8

Without ``[motor]`` the simulation uses its default motor, the Pololu 298:1 Micro Metal
Gearmotor LP 6V (:data:`rbtools.motor.POLOLU_LP6V_298`, the figures above);
:func:`load_motor_file` returns the :class:`~rbtools.motor.GearMotor` of the
table (``None`` without one), whose gearbox efficiency follows from the stall torque
(:meth:`~rbtools.motor.GearMotor.from_figures`).  A ``[motor]`` value must be
a finite number within :data:`MOTOR_LIMITS` (in the key's unit), the no-load current
below the stall current, and the stall torque no more than the other figures give at
100 % gearbox efficiency; the error names the key and the limit.

Policy: a key that names a field without a unit (``L1 = 72.5``), with a unit not
accepted for it (``L1_deg``), twice (in one unit or two), in the wrong table, unknown, or
missing, raises :class:`RoverFileError` naming the key (and the file).  So does a value
that is not a finite number in the range of :data:`rbtools.rover.LIMITS` (stated in
the key's unit), a friction coefficient above :data:`FRICTION_MAX`, a wheel radius
not smaller than the bogie span (Eq. 20; the error names the keys that set both), and a
``[limits]`` pair given by half or not ``min < 0 < max`` (the error names both keys).
Without ``[limits]`` the rover has no stops (``bogie_range=None``, ``rocker_range=None``).  The
file itself must be a regular file of at most :data:`MAX_FILE_BYTES` bytes of UTF-8 TOML:
a directory, a FIFO or a device is refused without being opened.  Values are converted
to SI exactly (decimal shifts, so ``L4_mm = 56.23`` gives the float ``0.05623``).
:func:`load_rover_file` returns the :class:`~rbtools.rover.Rover` and the
:class:`Friction` (``None`` when the file has no ``[friction]`` table).
"""

from __future__ import annotations

import math
import os
import re
import stat
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

from rbtools._resources import data_dir
from rbtools.motor import GearMotor
from rbtools.rover import LIMITS, Rover
from rbtools.traction import FRICTION_MAX
from rbtools.units import UNITS, from_si, to_si, units_text

#: The rover that ships with rbtools (the paper's, Table I) and the CLI's default.
PAPER_ROVER_FILE = data_dir("rovers") / "paper.toml"

# unit suffix -> (decimal exponent to SI, or "deg" for degrees): rbtools.units
_LENGTH, _ANGLE, _MASS = UNITS["length"], UNITS["angle"], UNITS["mass"]
_ACCEL, _MOMENT, _STIFFNESS = UNITS["accel"], UNITS["moment"], UNITS["stiffness"]

#: table -> field -> (accepted units, required, description of the quantity)
SCHEMA: dict[str, dict[str, tuple[dict, bool, str]]] = {
    "geometry": {
        "L1": (_LENGTH, True, "bogie link A-E"),
        "L2": (_LENGTH, True, "bogie link E-B"),
        "L3": (_LENGTH, True, "rocker link C-D"),
        "L4": (_LENGTH, True, "rocker link E-D"),
        "r": (_LENGTH, True, "wheel radius"),
        "gamma": (_ANGLE, True, "bogie angle AEB"),
        "beta": (_ANGLE, True, "rocker angle EDC"),
    },
    "mass": {
        "m_body": (_MASS, True, "body-payload mass of the half rover at D"),
        "m_wheel": (_MASS, True, "mass of each wheel-motor unit"),
        "g": (_ACCEL, False, "gravity"),
        "e": (_LENGTH, False, "eccentricity of the body-payload weight toward A"),
    },
    "spring": {
        "spring_preload": (_MOMENT, False, "spring preload M_k0 at psi0"),
        "spring_k": (_STIFFNESS, False, "spring stiffness k"),
        "spring_one_sided": ({}, False, "spring only pushes (true/false)"),
    },
    "limits": {
        "bogie_min": (_ANGLE, False, "bogie stop below the flat pose (psi - psi0 < 0)"),
        "bogie_max": (_ANGLE, False, "bogie stop above the flat pose (psi - psi0 > 0)"),
        "rocker_min": (_ANGLE, False, "rocker stop about D relative to the body (< 0)"),
        "rocker_max": (_ANGLE, False, "rocker stop about D relative to the body (> 0)"),
    },
}
#: [limits] pairs: the Rover field -> its (min, max) keys' fields
RANGE_KEYS = {
    "bogie_range": ("bogie_min", "bogie_max"),
    "rocker_range": ("rocker_min", "rocker_max"),
}
_FRICTION_KEYS = ("static", "dynamic")

_VOLTAGE, _SPEED, _CURRENT = UNITS["voltage"], UNITS["speed"], UNITS["current"]
_TORQUE, _INERTIA, _RATIO = UNITS["torque"], UNITS["inertia"], UNITS["ratio"]

#: [motor] field -> (accepted units, required, description): the datasheet row of
#: :meth:`rbtools.motor.GearMotor.from_figures` and its optional limits
MOTOR_SCHEMA: dict[str, tuple[dict, bool, str]] = {
    "voltage": (_VOLTAGE, True, "rated voltage"),
    "no_load_speed": (_SPEED, True, "output shaft speed without load"),
    "no_load_current": (_CURRENT, True, "current without load"),
    "stall_torque": (_TORQUE, True, "output shaft torque at zero speed"),
    "stall_current": (_CURRENT, True, "current at zero speed"),
    "gear_ratio": (_RATIO, True, "motor turns per wheel turn"),
    "torque_limit": (_TORQUE, False, "gearbox torque rating"),
    "current_limit": (_CURRENT, False, "driver current limit"),
    "rotor_inertia": (_INERTIA, False, "rotor inertia"),
}
#: [motor] field -> (lower, upper) in SI; the lower bound is exclusive except for
#: no_load_current and rotor_inertia (>= 0)
MOTOR_LIMITS: dict[str, tuple[float, float]] = {
    "voltage": (0.0, 1000.0),
    "no_load_speed": (0.0, 10_000.0),
    "no_load_current": (0.0, 1000.0),
    "stall_torque": (0.0, 10_000.0),
    "stall_current": (0.0, 1000.0),
    "gear_ratio": (0.0, 100_000.0),
    "torque_limit": (0.0, 10_000.0),
    "current_limit": (0.0, 1000.0),
    "rotor_inertia": (0.0, 1.0),
}
_MOTOR_ZERO_OK = ("no_load_current", "rotor_inertia")
_TOP_LEVEL_STRINGS = ("name", "description")

#: the largest rover file read (bytes); a rover file is a few hundred bytes
MAX_FILE_BYTES = 1_000_000


class RoverFileError(ValueError):
    """A rover file that cannot be read: the message names the file and the key."""


class Friction(NamedTuple):
    """Wheel-ground friction coefficients (dimensionless), ``0 < dynamic <= static``.

    A tuple ``(static, dynamic)``, so it can be passed as ``friction=`` to
    ``rbtools.simulate``.
    """

    static: float
    dynamic: float


def _number(where: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise RoverFileError(f"{where} must be a number, got {v!r}")
    if isinstance(v, int) and abs(v) > 1e300:  # float(v) would overflow
        raise RoverFileError(f"{where} must be finite, got an integer of {len(str(abs(v)))} digits")
    if not math.isfinite(v):
        raise RoverFileError(f"{where} must be finite, got {v!r}")
    return float(v)


def _check_range(where: str, field: str, key_unit: str, unit, v: float, si: float) -> None:
    """``si`` within :data:`rbtools.rover.LIMITS`, the error in the key's unit."""
    if field in ("gamma", "beta"):  # open range (0, pi) rad
        if not 0 < si < math.pi:
            raise RoverFileError(
                f"{where} = {v!r} is out of range: {field} must lie in "
                f"(0, {from_si(math.pi, unit):g}) {key_unit}"
            )
        return
    if field not in LIMITS:
        return
    lo, hi, _ = LIMITS[field]
    if not lo <= si <= hi:
        raise RoverFileError(
            f"{where} = {v!r} is out of range: {field} must lie in "
            f"[{from_si(lo, unit):g}, {from_si(hi, unit):g}] {key_unit.replace('_', '/')} "
            "(rbtools.rover.LIMITS)"
        )


def _split_key(table: str, key: str) -> tuple[str, str | None]:
    """(field, unit) of a key; unit None when the key is a bare field name."""
    fields = SCHEMA[table]
    if key in fields:
        return key, None
    for field in sorted(fields, key=len, reverse=True):  # longest match first
        if key.startswith(field + "_"):
            return field, key[len(field) + 1 :]
    return "", None


def _where_else(field: str) -> str | None:
    for table, fields in SCHEMA.items():
        if field in fields:
            return table
    return None


def _unknown_top_key_error(source: str, key: str) -> RoverFileError:
    """The error of a top-level key that is neither a table nor a string, with a hint
    to the table a field of that name belongs in."""
    hint = ""
    for table in SCHEMA:
        f, _ = _split_key(table, key)
        if f:
            hint = f" (put it in the [{table}] table)"
    return RoverFileError(
        f"{source}: unknown key {key!r}{hint}; expected the tables "
        "[geometry], [mass], [spring], [friction], [limits], [motor], optionally [full] (a "
        "whole rover, rbtools.files.full_rover) and name, description"
    )


def _check_top_level(data: dict, source: str) -> None:
    """Every top-level key is a known table (a TOML table) or a string (name,
    description).

    A whole-rover file's ``[full]`` table (:mod:`rbtools.files.full_rover`) describes
    the second side and the body; its other tables are one side with half the body,
    read here as a half rover.
    """
    known = (*SCHEMA, "friction", "motor", "full", *_TOP_LEVEL_STRINGS)
    for key, v in data.items():
        if key in _TOP_LEVEL_STRINGS:
            if not isinstance(v, str):
                raise RoverFileError(f"{source}: {key} must be a string, got {v!r}")
            continue
        if key not in known:
            raise _unknown_top_key_error(source, key)
        if not isinstance(v, dict):
            raise RoverFileError(f"{source}: {key} must be a table [{key}], got {v!r}")


def _unknown_field_error(where: str, table: str, key: str) -> RoverFileError:
    """The error of a key that names no field of ``[table]``, with a hint to the table
    it belongs in and the keys ``[table]`` takes."""
    fields = SCHEMA[table]
    other = [t for t in SCHEMA if t != table and _split_key(t, key)[0]]
    other += ["friction"] if key in _FRICTION_KEYS else []
    hint = f" (it belongs in [{other[0]}])" if other else ""
    return RoverFileError(
        f"{where}: unknown key{hint}; [{table}] takes "
        + ", ".join(units_text(f, u) if u else f for f, (u, _, _) in fields.items())
    )


def check_once(
    where: str, field: str, key: str, key_of: dict, error: type = RoverFileError
) -> None:
    """``field`` not yet given by another key (``key_of``: field -> the key that gave
    it); ``error`` the exception class raised (a :class:`RoverFileError`)."""
    if field in key_of:
        raise error(f"{where}: {field} is given twice ({key_of[field]} and {key}); keep one")


def unit_exponent(
    where: str, field: str, unit: str | None, units: dict, error: type = RoverFileError
):
    """The SI conversion of ``unit`` (:data:`rbtools.units.UNITS`: a decimal exponent
    or "deg") for a field that takes one of ``units``; an ``error`` (a
    :class:`RoverFileError`) for a missing or a not accepted unit."""
    if unit is None:
        raise error(f"{where}: the unit is missing; write {units_text(field, units)}")
    if unit not in units:
        raise error(
            f"{where}: unit {unit!r} is not accepted for {field}; write {units_text(field, units)}"
        )
    return units[unit]


def _flag(where: str, field: str, unit: str | None, v) -> bool:
    """A true/false field (no unit)."""
    if unit is not None:
        raise RoverFileError(f"{where}: {field} takes no unit; write {field}")
    if not isinstance(v, bool):
        raise RoverFileError(f"{where} must be true or false, got {v!r}")
    return v


def _field_value(where: str, field: str, unit: str | None, units: dict, v) -> float | bool:
    """The value of one key of a side table: a flag, or a number in SI units (within
    :data:`rbtools.rover.LIMITS`, the error in the key's unit)."""
    if not units:  # a flag
        return _flag(where, field, unit, v)
    scale = unit_exponent(where, field, unit, units)
    si = to_si(_number(where, v), scale)
    _check_range(where, field, unit, scale, v, si)
    return si


def _read_table(table: str, tab: dict, source: str, values: dict, key_of: dict) -> None:
    """Read ``[table]`` (one of :data:`SCHEMA`) into ``values`` (field -> SI value) and
    ``key_of`` (field -> key); an error for a bad key or value, or a required field
    missing."""
    fields = SCHEMA[table]
    for key, v in tab.items():
        field, unit = _split_key(table, key)
        where = f"{source}: [{table}] {key}"
        if not field:
            raise _unknown_field_error(where, table, key)
        check_once(where, field, key, key_of)
        values[field] = _field_value(where, field, unit, fields[field][0], v)
        key_of[field] = key
    for field, (units, required, what) in fields.items():
        if required and field not in values:
            raise RoverFileError(
                f"{source}: [{table}] {units_text(field, units)} ({what}) is missing"
            )


def _rover_error_label(msg: str, key_of: dict) -> str:
    """The keys that a :class:`~rbtools.rover.Rover` error ``msg`` is about: its first
    word names the field (the total mass check names both masses)."""
    if msg.startswith("m_body + 3*m_wheel"):
        return " and ".join(f"[mass] {key_of.get(f, f + '_kg')}" for f in ("m_body", "m_wheel"))
    field = msg.split(" ", 1)[0]
    key = key_of.get(field)
    return f"[{_where_else(field)}] {key}" if key else "rover"


def _ranges(values: dict, key_of: dict, source: str) -> None:
    """The ``[limits]`` pairs of ``values`` as the rover's range fields (in place): both
    keys of a pair or neither; ``key_of`` names the pair for the rover's errors."""
    for name, (lo, hi) in RANGE_KEYS.items():
        given = [f for f in (lo, hi) if f in values]
        if len(given) == 1:
            other = hi if given[0] == lo else lo
            raise RoverFileError(
                f"{source}: [limits] {key_of[given[0]]} is given without "
                f"{units_text(other, _ANGLE)}: a stop needs both ends (min < 0 < max)"
            )
        if given:
            values[name] = (values.pop(lo), values.pop(hi))
            key_of[name] = f"{key_of[lo]} and {key_of[hi]}"


def _build_rover(values: dict, key_of: dict, source: str) -> Rover:
    """The rover of the side tables' values (SI), its own checks' errors naming the
    keys."""
    _ranges(values, key_of, source)
    try:
        return Rover(**values)
    except ValueError as exc:
        msg = str(exc)
        field = msg.split(" ", 1)[0]
        label = f"[limits] {key_of[field]}" if field in RANGE_KEYS and field in key_of else None
        label = label or _rover_error_label(msg, key_of)
        raise RoverFileError(f"{source}: {label}: {msg} (SI units)") from None


def parse_rover(data: dict, source: str = "<rover file>") -> tuple[Rover, Friction | None]:
    """Build the rover and friction from an already parsed TOML document.

    Parameters
    ----------
    data : dict
        The TOML document (see the module docstring for its keys and units).
    source : str
        Name used in error messages (the file path).

    Raises
    ------
    RoverFileError
        naming the offending key: unknown, missing, without or with a wrong unit,
        given twice, not a number, or rejected by :class:`~rbtools.rover.Rover`.
    """
    if not isinstance(data, dict):
        raise RoverFileError(f"{source}: the document must be a TOML table")
    _check_top_level(data, source)
    values: dict[str, float | bool] = {}
    key_of: dict[str, str] = {}
    for table in SCHEMA:
        _read_table(table, data.get(table, {}), source, values, key_of)
    rover = _build_rover(values, key_of, source)
    _check_span(rover, data, key_of, source)
    friction = _parse_friction(data.get("friction"), source)
    if "motor" in data:
        parse_motor(data, source)  # a bad [motor] table is the file's error everywhere
    return rover, friction


def _check_span(rover: Rover, data: dict, key_of: dict, source: str) -> None:
    """The wheel radius must be smaller than the bogie span p (Eq. 20: h_max, the
    step pose and the wheels of the bogie need it); the error names the keys."""
    p = rover.bogie_span
    if rover.r < p:
        return
    geo = data.get("geometry", {})

    def shown(field: str) -> str:
        key = key_of[field]
        return f"{key} = {geo[key]!r}"

    hint = ""
    key = key_of["gamma"]
    if key.endswith("_deg") and rover.gamma < math.radians(math.pi + 0.01):
        hint = f" ({key} = {geo[key]!r} deg: an angle in rad? write gamma_rad)"
    raise RoverFileError(
        f"{source}: [geometry] {shown('r')} must be smaller than the bogie span "
        f"p = {p * 1000:.6g} mm that {shown('L1')}, {shown('L2')} and {shown('gamma')} "
        f"give (Eq. 20){hint}"
    )


def _parse_friction(tab: dict | None, source: str) -> Friction | None:
    if tab is None:
        return None
    for key in tab:
        if key not in _FRICTION_KEYS:
            raise RoverFileError(
                f"{source}: [friction] {key}: unknown key; [friction] takes static, dynamic "
                "(dimensionless coefficients)"
            )
    vals = {}
    for key in _FRICTION_KEYS:
        if key not in tab:
            raise RoverFileError(f"{source}: [friction] {key} is missing")
        v = _number(f"{source}: [friction] {key}", tab[key])
        if v <= 0:
            raise RoverFileError(f"{source}: [friction] {key} must be > 0, got {v!r}")
        if v > FRICTION_MAX:
            raise RoverFileError(
                f"{source}: [friction] {key} = {v!r} is out of range: a friction "
                f"coefficient must be <= {FRICTION_MAX:g} (rbtools.traction.FRICTION_MAX)"
            )
        vals[key] = v
    if vals["dynamic"] > vals["static"]:
        raise RoverFileError(
            f"{source}: [friction] dynamic = {vals['dynamic']} must not exceed "
            f"static = {vals['static']}"
        )
    return Friction(vals["static"], vals["dynamic"])


def _motor_key(key: str) -> tuple[str, str | None]:
    """(field, unit) of a [motor] key; unit None for a bare field name, field "" if
    unknown."""
    if key in MOTOR_SCHEMA:
        return key, None
    for field in sorted(MOTOR_SCHEMA, key=len, reverse=True):
        if key.startswith(field + "_"):
            return field, key[len(field) + 1 :]
    return "", None


def _motor_keys_text() -> str:
    return ", ".join(
        (units_text(f, u) if u else f) + ("" if req else " (optional)")
        for f, (u, req, _) in MOTOR_SCHEMA.items()
    )


def _motor_unit_text(unit: str) -> str:
    return {
        "Nm": "N*m",
        "Nmm": "N*mm",
        "kg_m2": "kg*m^2",
        "g_cm2": "g*cm^2",
        "rad_per_s": "rad/s",
    }.get(unit, unit)


@dataclass(frozen=True)
class _MotorTable:
    """A read ``[motor]`` table: ``values`` field -> SI value, ``key_of`` field -> the
    key that gave it, ``shown`` field -> ``"key = value"`` as written (for errors)."""

    values: dict[str, float]
    key_of: dict[str, str]
    shown: dict[str, str]


def _unknown_motor_key_error(where: str, key: str) -> RoverFileError:
    """The error of a key that names no [motor] field (an efficiency: it follows from
    the stall torque)."""
    hint = " (the gearbox efficiency follows from the stall torque)" if "efficiency" in key else ""
    return RoverFileError(f"{where}: unknown key{hint}; [motor] takes {_motor_keys_text()}")


def _motor_unit_exponent(where: str, field: str, unit: str | None):
    """The SI conversion of a [motor] key's unit (0 for a plain number such as the
    gear ratio, which takes no unit)."""
    units = MOTOR_SCHEMA[field][0]
    if units:
        return unit_exponent(where, field, unit, units)
    if unit is not None:
        raise RoverFileError(f"{where}: {field} takes no unit; write {field}")
    return 0


def _check_motor_range(where: str, field: str, unit: str | None, unit_si, v, si: float) -> None:
    """``si`` within :data:`MOTOR_LIMITS` (the lower bound exclusive except for
    :data:`_MOTOR_ZERO_OK`), the error in the key's unit."""
    lo, hi = MOTOR_LIMITS[field]
    zero_ok = field in _MOTOR_ZERO_OK
    if (lo <= si if zero_ok else lo < si) and si <= hi:
        return
    u = "" if unit is None else " " + _motor_unit_text(unit)
    left = "[" if zero_ok else "("
    raise RoverFileError(
        f"{where} = {v!r} is out of range: {field} must lie in {left}"
        f"{from_si(lo, unit_si):g}, {from_si(hi, unit_si):g}]{u} "
        "(rbtools.files.rover.MOTOR_LIMITS)"
    )


def _read_motor_table(tab: dict, source: str) -> _MotorTable:
    """The values (SI) of a ``[motor]`` table, every key checked (known, once, its unit,
    a finite number within :data:`MOTOR_LIMITS`) and every required field given."""
    values: dict[str, float] = {}
    key_of: dict[str, str] = {}
    shown: dict[str, str] = {}
    for key, v in tab.items():
        where = f"{source}: [motor] {key}"
        field, unit = _motor_key(key)
        if not field:
            raise _unknown_motor_key_error(where, key)
        check_once(where, field, key, key_of)
        unit_si = _motor_unit_exponent(where, field, unit)
        si = to_si(_number(where, v), unit_si)
        _check_motor_range(where, field, unit, unit_si, v, si)
        values[field] = si
        key_of[field] = key
        shown[field] = f"{key} = {v!r}"
    for field, (units, required, what) in MOTOR_SCHEMA.items():
        if required and field not in values:
            name = units_text(field, units) if units else field
            raise RoverFileError(f"{source}: [motor] {name} ({what}) is missing")
    return _MotorTable(values, key_of, shown)


def _check_motor_currents(read: _MotorTable, source: str) -> None:
    """The no-load current below the stall current."""
    if not read.values["no_load_current"] < read.values["stall_current"]:
        raise RoverFileError(
            f"{source}: [motor] {read.shown['no_load_current']} must be below "
            f"{read.shown['stall_current']} (the current without load is less than at stall)"
        )


def _gear_motor_error(exc: ValueError, read: _MotorTable, source: str) -> RoverFileError:
    """A :meth:`GearMotor.from_figures` error naming the keys: a stall torque the other
    figures cannot give names them all."""
    msg = str(exc)
    field = msg.split(" ", 1)[0]
    label = read.shown.get(field, "")
    if field == "stall_torque":
        others = ", ".join(
            read.key_of[f] for f in ("voltage", "no_load_speed", "no_load_current", "stall_current")
        )
        return RoverFileError(
            f"{source}: [motor] {label}: {msg.split(' ', 4)[-1]}, from {others} and gear_ratio"
        )
    return RoverFileError(f"{source}: [motor] {label or 'table'}: {msg} (SI units)")


def _build_motor(read: _MotorTable, source: str):
    """The :class:`~rbtools.motor.GearMotor` of the table's figures."""
    values = read.values
    opt = {f: values[f] for f in ("torque_limit", "current_limit", "rotor_inertia") if f in values}
    try:
        return GearMotor.from_figures(
            values["voltage"],
            values["no_load_speed"],
            values["no_load_current"],
            values["stall_torque"],
            values["stall_current"],
            values["gear_ratio"],
            **opt,
        )
    except ValueError as exc:
        raise _gear_motor_error(exc, read, source) from None


def parse_motor(data: dict, source: str = "<rover file>"):
    """The gearmotor of a parsed rover file's ``[motor]`` table (see the module
    docstring), or ``None`` without one.

    Returns
    -------
    rbtools.motor.GearMotor or None

    Raises
    ------
    RoverFileError
        naming the key: unknown, missing, given twice, without or with a wrong unit, not
        a finite number, outside :data:`MOTOR_LIMITS`, a no-load current not below the
        stall current, or a stall torque the other figures cannot give.
    """
    tab = data.get("motor") if isinstance(data, dict) else None
    if tab is None:
        return None
    if not isinstance(tab, dict):
        raise RoverFileError(f"{source}: motor must be a table [motor], got {tab!r}")
    read = _read_motor_table(tab, source)
    _check_motor_currents(read, source)
    return _build_motor(read, source)


def load_motor_file(path: str | Path):
    """The gearmotor of a rover file's ``[motor]`` table (:func:`parse_motor`), or
    ``None`` without one (the simulation then uses its default, the Pololu 298:1 LP 6V
    of :data:`rbtools.motor.POLOLU_LP6V_298`).

    Returns
    -------
    rbtools.motor.GearMotor or None
    """
    path = Path(path)
    data = read_toml(path)
    parse_rover(data, str(path))  # the whole file is checked, as for the rover
    return parse_motor(data, str(path))


def load_rover_file(path: str | Path) -> tuple[Rover, Friction | None]:
    """Read a rover file (TOML, units in the keys; see the module docstring).

    Parameters
    ----------
    path : str or Path
        The file, e.g. ``rovers/paper.toml``.

    Returns
    -------
    (Rover, Friction or None)
        The rover in SI units and its friction coefficients (``None`` without a
        ``[friction]`` table).

    Raises
    ------
    RoverFileError
        (a ``ValueError``) naming the file and the key for a missing file, a path that
        is not a regular file (directory, FIFO, device: refused without opening it), a
        file larger than :data:`MAX_FILE_BYTES`, text that is not UTF-8, invalid TOML
        (with the line, and the key for a key given twice), an unknown or missing key, a
        missing or wrong unit, or a value out of range.
    """
    path = Path(path)
    return parse_rover(read_toml(path), str(path))


def _file_kind(mode: int) -> str:
    for test, kind in (
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISFIFO, "a FIFO (named pipe)"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return kind
    return "not a regular file"


_TOML_LINE = re.compile(r"\(at line (\d+), column (\d+)\)")


def _toml_error(path: Path, text: str, exc: tomllib.TOMLDecodeError) -> RoverFileError:
    """The TOML error with its line, and the key when one is defined twice."""
    msg = str(exc)
    m = _TOML_LINE.search(msg)
    lines = text.splitlines()
    if not m or not 0 < int(m.group(1)) <= len(lines):
        return RoverFileError(f"{path}: not valid TOML: {msg}")
    n = int(m.group(1))
    line = lines[n - 1].strip()
    if msg.startswith(("Cannot overwrite a value", "Cannot declare")):
        key = line.split("=", 1)[0].strip().strip("[]").strip() or line
        return RoverFileError(
            f"{path}: line {n}: {key} is given twice (a key or table may appear only once)"
        )
    shown = line if len(line) <= 60 else line[:57] + "..."
    return RoverFileError(f"{path}: line {n}: not valid TOML: {msg} in {shown!r}")


def read_toml(path: Path) -> dict:
    """The parsed TOML of a rover file (also a whole-rover file, rbtools.files.full_rover): a
    regular file of at most MAX_FILE_BYTES of UTF-8; every failure a RoverFileError
    naming it (a FIFO or a device is refused before it is opened)."""
    try:
        st = os.stat(path)  # never open a FIFO or a device: that could block
    except FileNotFoundError:
        raise RoverFileError(f"rover file {path} does not exist") from None
    except OSError as exc:
        raise RoverFileError(f"rover file {path} cannot be read: {exc.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        raise RoverFileError(f"rover file {path} is {_file_kind(st.st_mode)}, not a regular file")
    if st.st_size > MAX_FILE_BYTES:
        raise RoverFileError(
            f"rover file {path} has {st.st_size} bytes; a rover file may have at most "
            f"{MAX_FILE_BYTES} (rbtools.files.rover.MAX_FILE_BYTES)"
        )
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise RoverFileError(f"rover file {path} cannot be read: {exc.strerror}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise RoverFileError(
            f"rover file {path} has more than {MAX_FILE_BYTES} bytes "
            "(rbtools.files.rover.MAX_FILE_BYTES)"
        )
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise RoverFileError(
            f"{path}: not UTF-8 text (byte 0x{raw[exc.start]:02x} at line {line}); "
            "a rover file is TOML, which is UTF-8"
        ) from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _toml_error(path, text, exc) from None


def read_rover(path: str | Path) -> Rover:
    """The rover of a rover file, without its friction (:meth:`Rover.from_toml`)."""
    return load_rover_file(path)[0]


def _fmt(v: float) -> str:
    return repr(float(v))


def dump_rover(rover: Rover, friction: Friction | None = None, name: str = "") -> str:
    """A rover file (TOML text) for ``rover``, in mm, deg, kg, N*mm; the inverse of
    :func:`parse_rover` (round-trips exactly for values with few decimals)."""

    def mm(v: float) -> str:
        return _fmt(from_si(v, UNITS["length"]["mm"]))

    lines = []
    if name:
        lines.append(f'name = "{name}"\n')
    lines.append("[geometry]")
    for f in ("L1", "L2", "L3", "L4", "r"):
        lines.append(f"{f}_mm = {mm(getattr(rover, f))}")
    for f in ("gamma", "beta"):
        lines.append(f"{f}_deg = {_fmt(round(math.degrees(getattr(rover, f)), 12))}")
    lines += [
        "",
        "[mass]",
        f"m_body_kg = {_fmt(rover.m_body)}",
        f"m_wheel_kg = {_fmt(rover.m_wheel)}",
        f"g_m_per_s2 = {_fmt(rover.g)}",
        f"e_mm = {mm(rover.e)}",
        "",
        "[spring]",
        f"spring_preload_Nmm = {mm(rover.spring_preload)}",
        f"spring_k_Nmm_per_rad = {mm(rover.spring_k)}",
        f"spring_one_sided = {'true' if rover.spring_one_sided else 'false'}",
    ]
    if friction is not None:
        lines += [
            "",
            "[friction]",
            f"static = {_fmt(friction[0])}",
            f"dynamic = {_fmt(friction[1])}",
        ]
    lines += _dump_limits(rover)
    return "\n".join(lines) + "\n"


def _dump_limits(rover: Rover) -> list[str]:
    """The ``[limits]`` table of a rover with stops (none without): each end in deg
    where that reads back exactly, else in rad."""
    out = []
    for name, keys in RANGE_KEYS.items():
        rng = getattr(rover, name)
        for k, v in zip(keys, rng or ()):
            deg = round(math.degrees(v), 12)
            exact = to_si(deg, _ANGLE["deg"]) == v
            out.append(f"{k}_deg = {_fmt(deg)}" if exact else f"{k}_rad = {_fmt(v)}")
    return ["", "[limits]", *out] if out else []
