"""The modelling assumptions every answer is computed with, and their defaults.

One set of defaults for every function and command, chosen for physics; the paper's
own readings stay available as explicit options (the reproduction report uses them):

* ``mass_model="wheels"``: the body-payload at D and each wheel-motor unit at its wheel
  centre (paper Section 2.2).  The wheel-motor units have mass; lumping it at D
  ("body", the paper's Sections 4-6) moves load from the wheels to the rocker pivot.
* ``line="contact"``: a ground force acts at the wheel's contact point.  The motor
  torque is internal to the wheel-link body, so nothing puts the force on the wheel
  centre; the step phases always use the contact point.  "centre" is the reading that
  reproduces the paper's Tables II-III (docs/errata.md#e4).
* ``direction="bogie_forward"``: the paper's direction of travel (wheel A first).
* ``step_height=None``: the wheel radius ``r`` (the paper's step).
* ``drive_rule="grip_limit"``: while the first wheel is pressed against the face, the
  wheels on the ground drive at their grip limit (Eq. 11 as equalities, the largest
  push); the other readings of the paper's "increase together" are explicit options.
* ``face_friction=None``: the ground's friction coefficient also on the face.
* ``drives="propel"``: where the drives are free (the least friction, the climbable
  height), every wheel's tangential force pushes in the direction of travel (no wheel
  brakes, as a climbing rover drives); ``"brake"`` lets a wheel brake as well, which
  never needs more friction (docs/model.md, "Drive modes").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal

MassModel = Literal["wheels", "body"]
Line = Literal["centre", "contact"]

MASS_MODEL: MassModel = "wheels"
LINE: Line = "contact"
DIRECTION = "bogie_forward"
DRIVE_RULE = "grip_limit"
DRIVES = "propel"

MASS_MODELS = ("wheels", "body")
LINES = ("centre", "contact")
DRIVE_MODES = ("brake", "propel")


def check_choice(name: str, value, choices) -> None:
    """ValueError naming ``name`` and the allowed ``choices`` unless ``value`` is one."""
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r}")


def check_flag(name: str, value) -> bool:
    """``value`` as a bool; TypeError naming ``name`` unless it is True or False (a
    numpy bool too): ``{}``, ``"abc"`` or 1 are not flags."""
    if isinstance(value, bool):
        return value
    if type(value).__module__ == "numpy" and type(value).__name__ in ("bool", "bool_"):
        return bool(value)
    raise TypeError(f"{name} must be True or False, got {value!r}")


def check_mass_model(mass_model) -> str:
    if mass_model not in MASS_MODELS:
        raise ValueError(f"mass_model must be 'wheels' or 'body', got {mass_model!r}")
    return mass_model


def check_line(line) -> str:
    if line not in LINES:
        raise ValueError(f"line must be 'centre' or 'contact', got {line!r}")
    return line


@dataclass(frozen=True)
class Assumptions:
    """What a result was computed with (SI units); ``None`` where it does not apply.

    Attributes
    ----------
    mass_model : "wheels" or "body"
    line : "centre" or "contact", where the ground forces act
    direction : "bogie_forward" or "rocker_forward"
    step_height : float, m
    friction : float, ground friction coefficient f (-); the static one in a simulation
    dynamic_friction : float, dynamic friction coefficient of a simulation (-)
    cohesion_force : float, cohesion times contact area ``c A`` (N)
    face_friction : float, friction coefficient on the face of the step (-)
    weight : float, half-rover weight W used (N)
    drive_rule : str, how the drives of the wheels on the ground are chosen
    spring_preload, spring_k : float, N*m and N*m/rad (Eq. 14)
    spring_one_sided : bool
    drives : "brake" or "propel", the signs the free drives may take
    """

    mass_model: str | None = None
    line: str | None = None
    direction: str | None = None
    step_height: float | None = None
    friction: float | None = None
    dynamic_friction: float | None = None
    cohesion_force: float | None = None
    face_friction: float | None = None
    weight: float | None = None
    drive_rule: str | None = None
    spring_preload: float | None = None
    spring_k: float | None = None
    spring_one_sided: bool | None = None
    drives: str | None = None

    def to_dict(self) -> dict:
        """The assumptions that apply, keys with their units (JSON-ready)."""
        units = {
            "step_height": "step_height_m",
            "cohesion_force": "cohesion_force_N",
            "weight": "weight_N",
            "spring_preload": "spring_preload_Nm",
            "spring_k": "spring_k_Nm_per_rad",
        }
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if v is not None:
                out[units.get(f.name, f.name)] = str(v) if isinstance(v, str) else v
        return out

    def describe(self) -> str:
        """One line for a reader: ``assumptions: mass model wheels, line contact, ...``
        (``assumptions: none`` when none applies)."""
        parts = []
        for f in fields(self):
            v = getattr(self, f.name)
            if v is None:
                continue
            name = f.name.replace("_", " ")
            if f.name == "step_height":
                parts.append(f"{name} {1000 * v:.6g} mm")
            elif f.name == "weight":
                parts.append(f"{name} {v:.6g} N")
            elif f.name == "cohesion_force":
                parts.append(f"{name} {v:.6g} N")
            elif f.name == "spring_preload":
                parts.append(f"{name} {1000 * v:.6g} N*mm")
            elif f.name == "spring_k":
                parts.append(f"{name} {1000 * v:.6g} N*mm/rad")
            elif isinstance(v, float):
                parts.append(f"{name} {v:.6g}" if math.isfinite(v) else f"{name} {v}")
            else:
                parts.append(f"{name} {v}")
        return "assumptions: " + (", ".join(parts) or "none")
