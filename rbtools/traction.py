"""Wheel-ground traction limit: the Mohr-Coulomb model (paper Eqs. 8-9)."""

from __future__ import annotations

import math
from dataclasses import dataclass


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
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"{name} must be a finite number, got {v!r}")
            if v < 0:
                raise ValueError(f"{name} must be >= 0, got {v!r}")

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
