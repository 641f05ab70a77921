"""The step problem: a rover in front of a step and what an answer about it assumes.

:class:`StepProblem` holds the settings that every step answer repeats (the frictions of
the ground and of the face, the step height, the direction of travel, the mass model and
the drive mode), checked once when it is made, so that the private chains below the
public functions (:func:`rbtools.climbable_height`, :func:`rbtools.min_friction`) take
one object instead of five keywords, and the answer's :class:`Assumptions` come from it.

Units: SI (m, N).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel
from rbtools.rover import Rover
from rbtools.step.designs import check_drives
from rbtools.step.phase import Direction
from rbtools.traction import FRICTION_MAX


@dataclass(frozen=True)
class StepProblem:
    """A rover and the conditions of a step answer, checked.

    Attributes
    ----------
    rover : Rover
    friction : float or None
        Ground friction coefficient f (-); None where the answer is a friction
        (:func:`rbtools.min_friction`).
    face_friction : float or None
        Friction coefficient on the step's face (-); None: the ground's
        (:attr:`face`).
    step_height : float or None
        Step height (m); None: the wheel radius, or not fixed (the climbable height).
    direction : Direction
        The direction of travel (a name is turned into a :class:`Direction`).
    mass_model : "wheels" or "body"
    drives : "propel" or "brake"
        The signs the free drives may take (:data:`rbtools.assumptions.DRIVES`).

    Raises
    ------
    ValueError
        for a friction coefficient that is not finite or outside ``[0, FRICTION_MAX]``,
        an unknown direction, mass model or drive mode.
    """

    rover: Rover
    friction: float | None = None
    face_friction: float | None = None
    step_height: float | None = None
    direction: Direction | str = asm.DIRECTION
    mass_model: MassModel = asm.MASS_MODEL
    drives: str = asm.DRIVES

    def __post_init__(self) -> None:
        if self.friction is not None:
            f = float(self.friction)
            ff = f if self.face_friction is None else float(self.face_friction)
            if not (math.isfinite(f + ff) and 0 <= f <= FRICTION_MAX and 0 <= ff <= FRICTION_MAX):
                raise ValueError(
                    f"friction coefficients must be finite and >= 0 (at most "
                    f"{FRICTION_MAX:g}), got {f!r}, {ff!r}"
                )
            object.__setattr__(self, "friction", f)
            object.__setattr__(self, "face_friction", None if self.face_friction is None else ff)
        object.__setattr__(self, "direction", Direction.of(self.direction))
        check_drives(self.drives)
        asm.check_mass_model(self.mass_model)

    @property
    def face(self) -> float | None:
        """The face's friction coefficient (-): the ground's where none is given."""
        return self.friction if self.face_friction is None else self.face_friction

    def assumptions(self, drive_rule: str, **extra) -> Assumptions:
        """The :class:`Assumptions` of an answer to this problem, line "contact", with
        the rover's weight and spring, the drives chosen by ``drive_rule`` and the
        fields ``extra`` (e.g. the step height an answer settled on, m)."""
        r = self.rover
        return Assumptions(
            mass_model=self.mass_model,
            line="contact",
            direction=self.direction.value,
            friction=self.friction,
            face_friction=self.face,
            weight=r.weight,
            spring_preload=r.spring_preload,
            spring_k=r.spring_k,
            spring_one_sided=r.spring_one_sided,
            drive_rule=drive_rule,
            drives=self.drives,
            **extra,
        )


__all__ = ["StepProblem"]
