"""A wheel pressed against a step, and the grip conditions (paper Sections 4-5,
Eqs. 10-13, 15-19, 21).

Phases of a climb with the bogie forward (the paper's case, travel toward -x):

* wheel A against the face, all wheels on the lower level (Eqs. 10-13, 15-16);
* A on top, B against the face (Eqs. 17-19, Table IV);
* A and B on top, C against the face (Eq. 21, Table V).

With the rocker forward the order is C, B, A.  All phases are the one general model of
``derive/statics.py`` (generated ``pressed_A/B/C``) with a different pose and pressed
wheel; no per-figure formula.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from rbtools._generated import function
from rbtools.geometry import Rover, h_max
from rbtools.pose import WHEELS, Pose, solve_pose
from rbtools.spring import spring_moment
from rbtools.statics import MassModel, loads
from rbtools.traction import Traction, as_traction

Direction = Literal["bogie_forward", "rocker_forward"]

#: wheels on top of the step while the given wheel is pressed against it
_ON_TOP = {
    "bogie_forward": {"A": (), "B": ("A",), "C": ("A", "B")},
    "rocker_forward": {"C": (), "B": ("C",), "A": ("C", "B")},
}


@dataclass(frozen=True)
class StepContact:
    """Forces with one wheel pressed against a step (N), and the grip margins.

    Attributes
    ----------
    wheel : "A", "B" or "C", the pressed wheel
    vertical : (A, B, C)
        Vertical forces (N): ground reactions of the wheels on the ground, and for the
        pressed wheel the vertical force the face must give it (friction, for a face at
        least as tall as r; on a lower step edge the vertical component of the edge
        force).
    push : float
        Horizontal reaction of the face on the pressed wheel (N, >= 0 when pressed).
    normal, tangential : (A, B, C)
        Contact forces along the surface normal and tangent (N); tangential positive
        propels in the direction of travel; the pressed wheel's tangential force is the
        friction it needs on the face.
    margins : dict
        Each grip condition as a margin in N, >= 0 where it holds:
        ``"<W> grip"`` = limit - |tangential| (Eqs. 10, 11, 17, 21) and
        ``"<W> loaded"`` = normal force (unilateral contact).
    feasible : bool
        Every margin >= 0: the pressed wheel can start to climb without any wheel slipping
        or lifting off.
    binding : str
        The smallest margin's name.
    spring_moment : float
        Spring moment in hinge E used (N*m).
    pose : Pose
    """

    wheel: str
    vertical: tuple[float, float, float]
    push: float
    normal: tuple[float, float, float]
    tangential: tuple[float, float, float]
    margins: dict
    feasible: bool
    binding: str
    spring_moment: float
    pose: Pose
    step_height: float
    direction: str

    @property
    def min_margin(self) -> float:
        return self.margins[self.binding]


def face_angle(rover: Rover, step_height: float, direction: Direction = "bogie_forward") -> float:
    """Contact normal angle (rad) of a wheel pressed against a step of ``step_height`` (m).

    A face at least as tall as r is touched at the height of the wheel centre
    (``-pi/2`` with the face ahead, toward -x); a lower step is touched on its edge, with
    the normal from the edge to the centre at ``-acos((r - h)/r)``.  Mirrored (``+``)
    with the rocker forward.
    """
    if not math.isfinite(step_height) or step_height <= 0:
        raise ValueError(f"step_height must be a finite positive height in m, got {step_height!r}")
    r = rover.r
    a = -math.pi / 2 if step_height >= r else -math.acos((r - step_height) / r)
    return a if direction == "bogie_forward" else -a


def step_pose(
    rover: Rover, wheel: str, step_height: float, direction: Direction = "bogie_forward"
) -> Pose:
    """Pose with ``wheel`` pressed against a step of ``step_height`` (m) and the wheels
    ahead of it on top (Fig. 12, Fig. 20, Fig. 24); the pressed wheel still at the lower
    level, at the instant it starts to lift.

    Raises
    ------
    ValueError
        if the suspension cannot reach that pose, or a wheel said to be on top would not
        be past the edge of the step (the step is too high: Eq. 20).
    """
    _check_wheel(wheel)
    _check_direction(direction)
    if not math.isfinite(step_height) or step_height <= 0:
        raise ValueError(f"step_height must be a finite positive height in m, got {step_height!r}")
    top = _ON_TOP[direction][wheel]
    h = tuple(step_height if w in top else 0.0 for w in WHEELS)
    try:
        pose = solve_pose(rover, h)
    except ValueError as exc:
        raise ValueError(f"step_height = {step_height:.6g} m: {exc}") from exc
    # the wheels on top must stand beyond the edge: the pressed wheel's centre is r from
    # the face, a wheel on top has its contact point past the face
    centres = {"A": pose.A, "B": pose.B, "C": pose.C}
    sign = 1.0 if direction == "bogie_forward" else -1.0
    x_face = centres[wheel][0] - sign * rover.r * abs(math.sin(face_angle(rover, step_height)))
    for w in top:
        if sign * (x_face - centres[w][0]) < 0:
            limit = f" (geometric limit h_max = {h_max(rover):.6g} m, Eq. 20)" if top else ""
            raise ValueError(
                f"step_height = {step_height:.6g} m is too high: wheel {w} cannot stand on top "
                f"while wheel {wheel} touches the face{limit}"
            )
    return pose


def against_step(
    rover: Rover,
    wheel: str,
    drive: tuple[float, float, float],
    friction: float | Traction,
    mass_model: MassModel = "wheels",
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
) -> StepContact:
    """Forces and grip margins with ``wheel`` pressed against a step.

    Parameters
    ----------
    rover : Rover
        Spring from ``rover.spring_preload`` and ``rover.spring_k`` (Eq. 14).
    wheel : "A", "B" or "C"
        The wheel against the face (A: all wheels on the lower level; B: A on top;
        C: A and B on top, for the bogie forward).
    drive : (F_A, F_B, F_C)
        Driving forces of the wheels on the ground (N), positive propelling the rover
        toward the step; the pressed wheel's entry is not used (its torque is what
        produces its vertical force on the face).
    friction : float or Traction
        Friction coefficient f of ground and face (or a Mohr-Coulomb
        :class:`~rbtools.traction.Traction` for the ground; the face uses its f).
    mass_model : "wheels" (default) or "body" (whole weight at D, Section 4)
    step_height : float, optional
        Step height (m); default ``rover.r`` (the paper's case).
    direction : "bogie_forward" (default) or "rocker_forward"
    """
    _check_wheel(wheel)
    _check_direction(direction)
    tr = as_traction(friction)
    H = rover.r if step_height is None else float(step_height)
    F = _drive(drive)
    pose = step_pose(rover, wheel, H, direction)
    j = WHEELS.index(wheel)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    a_face = face_angle(rover, H, direction)
    angles = [0.0, 0.0, 0.0]
    angles[j] = a_face
    T_in = [sign * f for f in F]
    T_in[j] = 0.0
    Mk = spring_moment(rover, pose.psi)
    N, T_p = function(f"pressed_{wheel}")(
        rover.geometry, (pose.theta1, pose.theta4), angles, loads(rover, mass_model), Mk, T_in
    )
    N = [float(v) for v in np.asarray(N).ravel()]
    if not all(math.isfinite(v) for v in (*N, float(T_p))):
        raise ValueError(
            f"wheel {wheel} against a step of {H:.6g} m: the equilibrium is singular in this "
            "pose (no unique contact forces)"
        )
    T = [sign * t for t in T_in]
    T[j] = sign * float(T_p)  # friction the face must give, positive = lifting the wheel
    # world components of the pressed wheel's force f = N n + T t
    Tj_raw = float(T_p)
    fx = -N[j] * math.sin(a_face) - Tj_raw * math.cos(a_face)
    fz = N[j] * math.cos(a_face) - Tj_raw * math.sin(a_face)
    vertical = [N[i] if i != j else fz for i in range(3)]
    margins = {}
    for i, w in enumerate(WHEELS):
        if i == j:
            margins[f"{w} grip"] = tr.friction * N[i] - abs(T[i])
        else:
            margins[f"{w} grip"] = tr.limit(N[i]) - abs(T[i])
        margins[f"{w} loaded"] = N[i]
    binding = min(margins, key=margins.get)
    return StepContact(
        wheel=wheel,
        vertical=tuple(vertical),
        push=sign * fx,
        normal=tuple(N),
        tangential=tuple(T),
        margins=margins,
        feasible=all(m >= 0 for m in margins.values()),
        binding=binding,
        spring_moment=Mk,
        pose=pose,
        step_height=H,
        direction=direction,
    )


def _check_wheel(wheel: str) -> None:
    if wheel not in WHEELS:
        raise ValueError(f"wheel must be 'A', 'B' or 'C', got {wheel!r}")


def _check_direction(direction: str) -> None:
    if direction not in _ON_TOP:
        raise ValueError(
            f"direction must be 'bogie_forward' or 'rocker_forward', got {direction!r}"
        )


def _drive(drive) -> tuple[float, float, float]:
    try:
        F = tuple(float(x) for x in drive)
    except TypeError as exc:
        raise ValueError(f"drive must be (F_A, F_B, F_C) in N, got {drive!r}") from exc
    if len(F) != 3:
        raise ValueError(f"drive must have 3 entries (F_A, F_B, F_C) in N, got {len(F)}")
    for w, f in zip(WHEELS, F):
        if not math.isfinite(f):
            raise ValueError(f"drive force F_{w} must be finite, got {f!r}")
    return F
