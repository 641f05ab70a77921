"""Wheel-ground traction limit: the Mohr-Coulomb model (paper Eqs. 8-9)."""

from __future__ import annotations

import math
from dataclasses import dataclass

#: The largest friction coefficient accepted anywhere (library, rover files, command
#: line): far beyond any real wheel-ground pair (~0.1-2), small enough that ``f N`` and
#: the programmes built on it stay finite (docs/reliability.md).
FRICTION_MAX = 1e3
#: the largest drive force (N) of a wheel: weights stay below 4e9 N (rbtools.rover.LIMITS)
DRIVE_MAX = 1e12
#: the largest cohesion (Pa) and contact area (m^2) of a :class:`Traction`
COHESION_MAX = 1e9
CONTACT_AREA_MAX = 1e6


def _finite(v: int | float) -> bool:
    """``math.isfinite`` that calls an int beyond the float range (``10**400``) not
    finite instead of raising OverflowError."""
    try:
        return math.isfinite(v)
    except OverflowError:
        return False


@dataclass(frozen=True)
class Traction:
    """Mohr-Coulomb soil-wheel traction ``T_max = c A + f N`` (Eq. 9).

    Attributes
    ----------
    friction : float
        Friction coefficient ``f = tan(phi)`` (-), >= 0.
    cohesion : float
        Soil cohesion ``c`` (Pa), >= 0; 0 for the paper's incoherent (sandy) soil.
    contact_area : float
        Wheel-ground contact area ``A`` (m^2), >= 0.
    """

    friction: float
    cohesion: float = 0.0
    contact_area: float = 0.0

    def __post_init__(self) -> None:
        for name in ("friction", "cohesion", "contact_area"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not _finite(v):
                raise ValueError(f"{name} must be a finite number, got {v!r}")
            if v < 0:
                raise ValueError(f"{name} must be >= 0, got {v!r}")
        for name, hi in (
            ("friction", FRICTION_MAX),
            ("cohesion", COHESION_MAX),
            ("contact_area", CONTACT_AREA_MAX),
        ):
            if getattr(self, name) > hi:
                raise ValueError(f"{name} must be <= {hi:g}, got {getattr(self, name)!r}")

    def limit(self, normal: float) -> float:
        """Largest tangential force (N) the contact can carry under ``normal`` (N), Eq. 9.

        A contact that is not pressed (``normal <= 0``) carries nothing."""
        if normal <= 0:
            return 0.0
        return self.cohesion * self.contact_area + self.friction * normal


def as_traction(friction: float | Traction) -> Traction:
    """Accept a bare friction coefficient or a :class:`Traction`."""
    if isinstance(friction, Traction):
        return friction
    return Traction(friction)


def friction_coefficient(name: str, value) -> float:
    """``value`` as a friction coefficient (a number in ``[0, FRICTION_MAX]``), or
    ValueError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{name} must be a friction coefficient (number), got {value!r}")
    if not (0 <= value <= FRICTION_MAX):
        raise ValueError(
            f"{name} must be a finite coefficient >= 0 (at most {FRICTION_MAX:g}), got {value!r}"
        )
    return float(value)
