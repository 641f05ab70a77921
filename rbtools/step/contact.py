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

import functools
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel
from rbtools.pose import WHEELS, Pose
from rbtools.rover import Rover
from rbtools.step.phase import (
    GRIP_NAMES,
    Direction,
    Phase,
    check_wheel,
    column,
    grip_margins,
    grip_rows,
    single,
    step_contact,
    step_phase,
)
from rbtools.traction import DRIVE_MAX, FRICTION_MAX, Traction, as_traction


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
        Every margin >= 0 and the pose within the rover's limits (its bogie's stops,
        its links clear of the step): the pressed wheel can start to climb without any
        wheel slipping or lifting off.
    binding : str
        The smallest margin's name.
    spring_moment : float
        Spring moment in hinge E used (N*m).
    pose : Pose
    step_height : float, m
    direction : str
    assumptions : Assumptions
    wheel_radius : float, m
        r of the rover, for :attr:`wheel_torque`.
    bogie_turn : float, rad
        The pose's bogie turn from the flat pose, ``psi - psi0`` (what the rover's
        ``bogie_range`` bounds).
    within_limits : bool
        The pose respects the rover's limits: the bogie within ``bogie_range`` (no
        limit without stops) and every link clear of the step; where it does not,
        ``feasible`` is False and :attr:`limited_by` names the limit.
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
    assumptions: Assumptions
    wheel_radius: float
    bogie_turn: float = 0.0
    within_limits: bool = True
    limit: str | None = None

    @property
    def min_margin(self) -> float:
        return self.margins[self.binding]

    @property
    def limited_by(self) -> str | None:
        """The limit the pose breaks, ``"joint limit: bogie"`` (beyond the rover's
        stops) or ``"interference: link D-C inside the step"``, else None."""
        return self.limit

    @property
    def wheel_torque(self) -> tuple[float, float, float]:
        """Drive torque each wheel's motor must give (N*m, positive propelling):
        :func:`wheel_torque` of the tangential forces; the pressed wheel's is the torque
        that produces its friction on the face."""
        return tuple(float(v) for v in wheel_torque(self.tangential, self.wheel_radius))


def wheel_torque(tangential, wheel_radius: float) -> np.ndarray:
    """Drive torque at each wheel (N*m): the tangential contact force (N, positive
    propelling) times the wheel radius (m), the moment about the axle that the motor
    gives a wheel which neither speeds up nor slows down.

    Parameters
    ----------
    tangential : (..., 3) array
        Tangential contact forces (F_A, F_B, F_C), N.
    wheel_radius : float
        r, m.
    """
    return np.asarray(tangential, dtype=float) * wheel_radius


def face_angle(
    rover: Rover, step_height: float, direction: Direction | str = asm.DIRECTION
) -> float:
    """Contact normal angle (rad) of a wheel pressed against a step of ``step_height`` (m).

    A face at least as tall as r is touched at the height of the wheel centre
    (``-pi/2`` with the face ahead, toward -x); a lower step is touched on its edge, with
    the normal from the edge to the centre at ``-acos((r - h)/r)``.  Mirrored (``+``)
    with the rocker forward (``derive/step.py``).
    """
    d = Direction.of(direction)
    return float(step_phase(rover, d.order[0], step_height, d).face_angle[0])


def step_pose(
    rover: Rover, wheel: str, step_height: float, direction: Direction | str = asm.DIRECTION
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
    return step_phase(rover, wheel, step_height, direction).pose(0)


def _assumptions(ph: Phase, i: int, tr: Traction | None, face_friction=None) -> Assumptions:
    rv = ph.rover
    return Assumptions(
        mass_model=ph.mass_model,
        line="contact",
        direction=ph.direction.value,
        step_height=float(ph.step_height[i]),
        friction=None if tr is None else tr.friction,
        cohesion_force=None if tr is None else tr.cohesion * tr.contact_area,
        face_friction=None
        if tr is None
        else (tr.friction if face_friction is None else float(face_friction)),
        weight=ph.loads[0] + 3 * ph.loads[1],
        spring_preload=float(ph.preload[i]),
        spring_k=rv.spring_k,
        spring_one_sided=rv.spring_one_sided,
    )


def against_step(
    rover: Rover,
    wheel: str,
    drive: tuple[float, float, float],
    friction: float | Traction,
    mass_model: MassModel = asm.MASS_MODEL,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
) -> StepContact:
    """Forces and grip margins with ``wheel`` pressed against a step: one row of
    :func:`against_step_batch`.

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
    single("step_height", step_height, "against_step_batch")
    tr = as_traction(friction)
    F = _drive(drive)
    b = against_step_batch(rover, wheel, F, tr, mass_model, step_height, direction)
    margins = {n: float(m[0]) for n, m in b.margins.items()}
    binding = min(margins, key=margins.get)
    inside = bool(b.within_limits[0])
    limit = None if inside else b.phase.limited_by(0)
    return StepContact(
        wheel=wheel,
        vertical=tuple(float(v) for v in b.vertical[0]),
        push=float(b.push[0]),
        normal=tuple(float(v) for v in b.normal[0]),
        tangential=tuple(float(v) for v in b.tangential[0]),
        margins=margins,
        feasible=all(m >= 0 for m in margins.values()) and inside,
        binding=binding,
        spring_moment=float(b.spring_moment[0]),
        pose=b.phase.pose(0),
        step_height=float(b.step_height[0]),
        direction=b.direction,
        assumptions=b.assumptions,
        wheel_radius=rover.r,
        bogie_turn=float(b.phase.bogie_turn[0]),
        within_limits=inside,
        limit=limit,
    )


@dataclass(frozen=True)
class StepBatch:
    """:func:`against_step` for N rows (forces in N), as arrays.

    Attributes
    ----------
    wheel, direction, mass_model : str
    step_height : (N,) m
    vertical, normal, tangential : (N, 3)
        As :class:`StepContact` (columns A, B, C).
    push : (N,) N, the face's horizontal reaction on the pressed wheel
    margins : dict of (N,) arrays
        ``"<W> grip"`` and ``"<W> loaded"`` (N, >= 0 where the condition holds), in the
        order of :attr:`StepContact.margins`.
    min_margin : (N,) N
    feasible : (N,) bool
        Every margin >= 0 and the pose within the rover's joint limits (False on
        invalid rows).
    spring_moment : (N,) N*m
    valid : (N,) bool
        False where the pose is unreachable, the step too high for the wheels on top, or
        the equilibrium singular (only with ``on_invalid="mask"``; the forces are NaN
        there).
    assumptions : Assumptions
        Those of the first row (step height and preload may vary by row).
    rover : Rover
    preload : (N,) N*m, the spring preload of each row
    phase : Phase
        The step-phase rows the forces were computed from (evaluated on first use).
    within_limits : (N,) bool
        The pose within the rover's limits (``bogie_range``, the links clear of the
        step; False on invalid rows): where not, ``feasible`` is False ("joint limit:
        bogie", "interference: link ... inside the step").
    """

    wheel: str
    direction: str
    mass_model: str
    step_height: np.ndarray
    vertical: np.ndarray
    push: np.ndarray
    normal: np.ndarray
    tangential: np.ndarray
    margins: dict
    min_margin: np.ndarray
    feasible: np.ndarray
    spring_moment: np.ndarray
    valid: np.ndarray
    assumptions: Assumptions
    rover: Rover
    preload: np.ndarray

    def __len__(self) -> int:
        return len(self.push)

    @functools.cached_property
    def within_limits(self) -> np.ndarray:
        return np.broadcast_to(self.phase.within_limits, (len(self),)) & self.valid

    @property
    def bogie_turn(self) -> np.ndarray:
        """(N,) the pose's bogie turn from the flat pose, ``psi - psi0`` (rad)."""
        return np.broadcast_to(self.phase.bogie_turn, (len(self),))

    @functools.cached_property
    def phase(self) -> Phase:
        """The step-phase rows the forces were computed from (:func:`rbtools.step.phase.
        step_phase`, evaluated on first use)."""
        H, M0 = self.step_height, self.preload
        if len(H) > 1 and (H == H[0]).all() and (M0 == M0[0]).all():
            H, M0 = H[:1], M0[:1]
        H, M0 = np.ascontiguousarray(H, dtype=float), np.ascontiguousarray(M0, dtype=float)
        return step_phase(self.rover, self.wheel, H, self.direction, self.mass_model, M0)


def against_step_batch(
    rover: Rover,
    wheel: str,
    drive,
    friction,
    mass_model: MassModel = asm.MASS_MODEL,
    step_height=None,
    direction: Direction | str = asm.DIRECTION,
    preload=None,
    on_invalid: Literal["raise", "mask"] = "raise",
    threads: int | None = None,
) -> StepBatch:
    """:func:`against_step` over N rows of drives, frictions, step heights and spring
    preloads (each a single value or one per row), from the step-phase engine in one
    vectorised pass (:func:`rbtools.step.phase.step_contact`: the phase of
    :func:`rbtools.step.phase.step_phase` at the drives, the face's forces and the grip
    margins).

    Parameters
    ----------
    rover, wheel, mass_model, direction : as :func:`against_step`
    drive : (3,) or (N, 3) array
        Driving forces F_A, F_B, F_C (N); the pressed wheel's entry is not used.
    friction : float, Traction or (N,) array
        Friction coefficient f of ground and face (an array: per row, no cohesion; a
        :class:`rbtools.Traction`: the same Mohr-Coulomb ground for every row).
    step_height : float or (N,) array, optional
        Step height (m), default ``rover.r``.
    preload : float or (N,) array, optional
        Spring preload M_k0 (N*m) replacing ``rover.spring_preload`` (Eq. 14).
    on_invalid : "raise" (default) or "mask"
        For a row whose phase does not exist (unreachable, step too high, singular):
        raise its ``ValueError`` (prefixed by ``row <i>:`` in a batch), or set ``valid``
        False.
    threads : int, optional
        Worker threads; default ``$RBTOOLS_NUM_THREADS`` or the CPU count.

    Raises
    ------
    ValueError
        for bad arguments (naming the row for a non-positive or non-finite step height,
        friction or drive), or an invalid row with ``on_invalid="raise"``.
    """
    check_wheel(wheel)
    d = Direction.of(direction)
    if on_invalid not in ("raise", "mask"):
        raise ValueError(f"on_invalid must be 'raise' or 'mask', got {on_invalid!r}")
    F = np.asarray(drive, dtype=float)
    if F.shape[-1:] != (3,) or F.ndim > 2:
        raise ValueError(f"drive must have shape (3,) or (N, 3) (F_A, F_B, F_C), got {F.shape}")
    if isinstance(friction, Traction):
        tr, fr = friction, np.array([friction.friction])
    else:
        fr = column("friction", friction, "(-)")
        tr = None
        if not (fr.min() >= 0 and fr.max() <= FRICTION_MAX):
            i = int(np.flatnonzero((fr < 0) | (fr > FRICTION_MAX))[0])
            raise ValueError(
                f"row {i}: friction must be finite and >= 0 (at most {FRICTION_MAX:g}), "
                f"got {float(fr[i])!r}"
            )
    cA = 0.0 if tr is None else tr.cohesion * tr.contact_area
    c = step_contact(rover, wheel, F, fr, cA, step_height, d, mass_model, preload, threads)
    n = len(c.step_height)
    if not (F.max() <= DRIVE_MAX and F.min() >= -DRIVE_MAX):  # NaN fails too
        bad_f = ~(np.abs(F) <= DRIVE_MAX)
        i, k = (int(x) for x in np.argwhere(np.atleast_2d(bad_f))[0])
        where = f"row {i}: " if n > 1 else ""
        bad = float(np.atleast_2d(F)[i, k])
        raise ValueError(
            f"{where}drive force F_{WHEELS[k]} must be finite, |F| <= {DRIVE_MAX:g} N, got {bad!r}"
        )
    if on_invalid == "raise" and not c.valid.all():
        i = int(np.flatnonzero(~c.valid)[0])
        ph = step_phase(rover, wheel, float(c.step_height[i]), d, mass_model, float(c.preload[i]))
        exc = ph.error(0)
        raise (ValueError(f"row {i}: {exc}") if c.phase_rows > 1 else exc)
    ph0 = step_phase(rover, wheel, float(c.step_height[0]), d, mass_model, float(c.preload[0]))
    tr0 = tr if tr is not None else Traction(float(fr[0]))
    batch = StepBatch(
        wheel=wheel,
        direction=d.value,
        mass_model=mass_model,
        step_height=c.step_height,
        vertical=c.vertical,
        push=c.push,
        normal=c.normal,
        tangential=c.tangential,
        margins={name: c.margins[:, k] for k, name in enumerate(GRIP_NAMES)},
        min_margin=c.min_margin,
        feasible=c.min_margin >= 0,  # and within the rover's limits: below
        spring_moment=c.spring_moment,
        valid=c.valid,
        assumptions=_assumptions(ph0, 0, tr0),
        rover=rover,
        preload=c.preload,
    )
    if c.phase_rows == 1:  # the phase is that of row 0
        batch.__dict__["phase"] = ph0
    batch.__dict__["feasible"] = batch.feasible & batch.within_limits
    return batch


def _drive(drive) -> tuple[float, float, float]:
    try:
        F = tuple(float(x) for x in drive)
    except TypeError as exc:
        raise ValueError(f"drive must be (F_A, F_B, F_C) in N, got {drive!r}") from exc
    if len(F) != 3:
        raise ValueError(f"drive must have 3 entries (F_A, F_B, F_C) in N, got {len(F)}")
    for w, f in zip(WHEELS, F):
        if not abs(f) <= DRIVE_MAX:
            raise ValueError(f"drive force F_{w} must be finite, |F| <= {DRIVE_MAX:g} N, got {f!r}")
    return F


@dataclass(frozen=True)
class StepResponse:
    """The forces of :func:`against_step` as an exact affine function of the drives and
    of the spring moment (the equilibrium is linear in both; the pose does not depend on
    them).

    With ``F = (F_A, F_B, F_C)`` (N, positive propelling toward the step):

    * ``normal = normal0 + normal_per_drive @ F + normal_per_moment * (M_k - spring_moment)``
    * pressed wheel's tangential force ``pressed0 + pressed_per_drive @ F + ...``

    Attributes
    ----------
    wheel, direction, step_height, mass_model, pose
    spring_moment : float
        M_k of the rover in this pose (N*m, Eq. 14), included in ``normal0``/``pressed0``.
    normal0 : (3,) N
        Normal forces at zero drive (the pressed wheel's entry is the face push).
    pressed0 : float
        The pressed wheel's tangential (vertical, on a face) friction at zero drive (N).
    normal_per_drive : 3x3 tuple, N/N
        ``[i][k] = d normal_i / d F_k``; the pressed wheel's column is zero.
    pressed_per_drive : (3,) N/N
    normal_per_moment : (3,) 1/m
        ``d normal_i / d M_k`` (N per N*m): the spring terms (Eq. 15 in phase A).
    pressed_per_moment : float, 1/m
    assumptions : Assumptions
    wheel_radius : float, m
        r of the rover, for :meth:`wheel_torque`.
    """

    wheel: str
    direction: str
    step_height: float
    mass_model: str
    pose: Pose
    spring_moment: float
    normal0: tuple[float, float, float]
    pressed0: float
    normal_per_drive: tuple[tuple[float, float, float], ...]
    pressed_per_drive: tuple[float, float, float]
    normal_per_moment: tuple[float, float, float]
    pressed_per_moment: float
    assumptions: Assumptions
    wheel_radius: float

    def normal(self, drive) -> np.ndarray:
        """Normal forces (N) for drives ``drive`` (3,) or (n, 3): shape (3,) or (n, 3)."""
        F = np.asarray(drive, dtype=float)
        return np.asarray(self.normal0) + F @ np.asarray(self.normal_per_drive).T

    def pressed(self, drive) -> np.ndarray | float:
        """The pressed wheel's tangential friction (N) for ``drive`` (3,) or (n, 3)."""
        F = np.asarray(drive, dtype=float)
        return self.pressed0 + F @ np.asarray(self.pressed_per_drive)

    def wheel_torque(self, drive) -> np.ndarray:
        """Drive torque per wheel (N*m) for drives ``drive`` (3,) or (n, 3):
        :func:`wheel_torque` of the drives of the wheels on the ground and the pressed
        wheel's face friction :meth:`pressed`."""
        F = np.array(drive, dtype=float)
        F[..., WHEELS.index(self.wheel)] = self.pressed(drive)
        return wheel_torque(F, self.wheel_radius)


def step_response(
    rover: Rover,
    wheel: str,
    mass_model: MassModel = asm.MASS_MODEL,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
) -> StepResponse:
    """The exact affine map from drives (and spring moment) to the contact forces with
    ``wheel`` pressed against a step (same conventions and arguments as
    :func:`against_step`): the step-phase engine's ``q = q0 + J z``."""
    ph = step_phase(rover, wheel, step_height, direction, mass_model)
    ph.raise_invalid()
    q0, J, Mk = ph.q0[0], ph.J[0], float(ph.spring_moment[0])
    q = q0 + J[:, 0] * Mk
    G = J[:, 1:]
    return StepResponse(
        wheel=wheel,
        direction=ph.direction.value,
        step_height=float(ph.step_height[0]),
        mass_model=mass_model,
        pose=ph.pose(0),
        spring_moment=Mk,
        normal0=tuple(float(v) for v in q[:3]),
        pressed0=float(q[3]),
        normal_per_drive=tuple(tuple(float(v) for v in row) for row in G[:3]),
        pressed_per_drive=tuple(float(v) for v in G[3]),
        normal_per_moment=tuple(float(v) for v in J[:3, 0]),
        pressed_per_moment=float(J[3, 0]),
        assumptions=_assumptions(ph, 0, None),
        wheel_radius=rover.r,
    )


def _driver_index(wheel: str, driver: str) -> int:
    if driver not in WHEELS:
        raise ValueError(f"driver must be 'A', 'B' or 'C', got {driver!r}")
    if driver == wheel:
        raise ValueError(
            f"driver must be a wheel on the ground, not the pressed wheel {wheel!r} "
            "(its own drive is what produces its friction on the face)"
        )
    return WHEELS.index(driver)


def unloading_drive(
    rover: Rover,
    wheel: str = "A",
    driver: str = "C",
    drive: tuple[float, float, float] = (0.0, 0.0, 0.0),
    mass_model: MassModel = asm.MASS_MODEL,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    unloads: str | None = None,
) -> float:
    """The drive force ``F_<driver>*`` (N) at which wheel ``unloads`` loses contact,
    with ``wheel`` pressed against the step and the other drives as in ``drive``
    (paper Figs. 13-16: F_C*, where the middle wheel B unloads, Fig. 14).

    The normal force is affine in the drive, so this is its exact zero, not a search.

    Parameters
    ----------
    rover, wheel, mass_model, step_height, direction : as :func:`against_step`
    driver : "A", "B" or "C"
        The wheel whose drive force varies (not the pressed wheel).
    drive : (F_A, F_B, F_C)
        The other drive forces (N); the driver's own entry is ignored.
    unloads : "A", "B", "C" or None
        The wheel whose normal force goes to zero.  Default: the first wheel to unload
        as the driver's force grows (the middle wheel B with A pressed, Fig. 14).

    Returns
    -------
    float
        ``F*`` in N.  The normal force of ``unloads`` is positive on one side of it (below
        F* when it decreases with the drive); a negative F* means the wheel is already
        unloaded at zero drive.

    Raises
    ------
    ValueError
        if ``unloads``' normal force does not depend on the driver, or (``unloads=None``)
        no wheel's normal force decreases as the drive grows.
    """
    k = _driver_index(wheel, driver)
    resp = step_response(rover, wheel, mass_model, step_height, direction)
    return _unloading(resp, k, _drive(drive), unloads)[0]


def _unloading(resp: StepResponse, k: int, drive, unloads: str | None) -> tuple[float, str]:
    F = list(drive)
    F[k] = 0.0
    driver, wheel = WHEELS[k], resp.wheel
    n_at0 = resp.normal(F)
    rate = np.asarray(resp.normal_per_drive)[:, k]
    scale = max(1.0, float(np.max(np.abs(np.asarray(resp.normal_per_drive)))))
    if unloads is None:
        cand = [
            (float(-n_at0[i] / rate[i]), w)
            for i, w in enumerate(WHEELS)
            if w != wheel and rate[i] < -1e-12 * scale
        ]
        if not cand:
            raise ValueError(
                f"no wheel unloads as F_{driver} grows with wheel {wheel} pressed "
                f"(normal forces at F_{driver} = 0: "
                + ", ".join(f"{w} {n:.4g} N" for w, n in zip(WHEELS, n_at0))
                + ")"
            )
        return min(cand)
    if unloads not in WHEELS:
        raise ValueError(f"unloads must be 'A', 'B', 'C' or None, got {unloads!r}")
    i = WHEELS.index(unloads)
    if abs(rate[i]) <= 1e-12 * scale:
        raise ValueError(
            f"the normal force of wheel {unloads} does not depend on F_{driver} with wheel "
            f"{wheel} pressed (d N_{unloads} / d F_{driver} = {rate[i]:.3g}): no unloading drive"
        )
    return float(-n_at0[i] / rate[i]), unloads


@dataclass(frozen=True)
class DriveRange:
    """The closed interval of one drive force for which every grip condition holds and
    every wheel stays loaded (the complement of the paper's "out-of-range" band).

    Attributes
    ----------
    driver : str
    low, high : float
        Ends of the feasible interval of ``F_<driver>`` (N); ``high`` may be ``inf``.
    low_binding, high_binding : str
        The condition that sets each end (a margin name such as ``"A grip"`` or
        ``"B loaded"``, or ``"lower bound"`` / ``"upper bound"`` for the bounds given).
    """

    driver: str
    low: float
    high: float
    low_binding: str
    high_binding: str


def _conditions(resp: StepResponse, k: int, F, tr: Traction):
    """Every grip condition (:func:`rbtools.step.phase.grip_rows`) as ``(name, a, b)``
    meaning ``a + b x >= 0`` in the driver's force ``x``, the other drives ``F``."""
    F = list(F)
    F[k] = 0.0
    j = WHEELS.index(resp.wheel)
    N = np.empty((1, 3, 2))
    T = np.zeros((1, 3, 2))
    N[0, :, 0] = resp.normal(F)
    N[0, :, 1] = np.asarray(resp.normal_per_drive)[:, k]
    T[0, :, 0] = F
    T[0, k, 1] = 1.0
    T[0, j, 0] = float(resp.pressed(F))
    T[0, j, 1] = np.asarray(resp.pressed_per_drive)[k]
    rows = grip_rows(N, T, j, tr.friction, tr.friction, tr.cohesion * tr.contact_area)[0]
    out = []
    for i, w in enumerate(WHEELS):  # loaded first: it names an end where both bind
        for k, name in ((2, f"{w} loaded"), (0, f"{w} grip"), (1, f"{w} grip")):
            out.append((name, float(rows[3 * i + k, 0]), float(rows[3 * i + k, 1])))
    return out


def feasible_range(
    rover: Rover,
    wheel: str,
    driver: str,
    friction: float | Traction,
    drive: tuple[float, float, float] = (0.0, 0.0, 0.0),
    mass_model: MassModel = asm.MASS_MODEL,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    bounds: tuple[float, float] = (0.0, math.inf),
) -> DriveRange | None:
    """The interval of the driver's force (N) over which :func:`against_step` is
    feasible, the other drives fixed: solved exactly from the linear grip conditions
    (Eqs. 10, 11, 17 and those after Eq. 21), no search.

    Parameters
    ----------
    rover, wheel, friction, mass_model, step_height, direction : as :func:`against_step`
    driver : the wheel whose drive varies (not the pressed wheel)
    drive : the other drive forces (N); the driver's entry is ignored
    bounds : (low, high)
        Range of the driver's force considered (N); default ``F >= 0`` (driving, not
        braking).

    Returns
    -------
    DriveRange or None
        None when no value of the drive makes the pressed wheel able to start (also
        where the pose lies beyond the rover's limits: the bogie's stops, a link inside
        the step; docs/model.md, "Joint limits").  With
        cohesion the ground limit is ``c A + f N`` for ``N > 0`` and 0 at ``N = 0``:
        the interval returned is the closure.
    """
    k = _driver_index(wheel, driver)
    F = _drive(drive)
    lo_b, hi_b = (float(bounds[0]), float(bounds[1]))
    if math.isnan(lo_b) or math.isnan(hi_b) or lo_b > hi_b:
        raise ValueError(f"bounds must be (low, high) in N with low <= high, got {bounds!r}")
    tr = as_traction(friction)
    resp = step_response(rover, wheel, mass_model, step_height, direction)
    if not step_phase(rover, wheel, step_height, direction, mass_model).within_limits[0]:
        return None
    lo, hi, lo_name, hi_name = lo_b, hi_b, "lower bound", "upper bound"
    conds = _conditions(resp, k, F, tr)
    scale = max(1.0, max(abs(b) for _, _, b in conds))
    for name, a, b in conds:
        if abs(b) <= 1e-12 * scale:
            if a < 0:
                return None
            continue
        x = -a / b
        if b > 0 and x > lo:
            lo, lo_name = x, name
        elif b < 0 and x < hi:
            hi, hi_name = x, name
    if lo > hi:
        return None
    return DriveRange(driver, float(lo), float(hi), lo_name, hi_name)


@dataclass(frozen=True)
class PhaseSweep:
    """Contact forces and grip margins vs one drive force (the paper's Figs. 13-16,
    19, 21, 22, 25, 26), from the exact affine map.

    Attributes
    ----------
    wheel, driver : the pressed wheel and the wheel whose drive varies
    values : (n,) N, the driver's force
    drive : the other drive forces (N)
    vertical : (n, 3) N, as :attr:`StepContact.vertical`
    normal, tangential : (n, 3) N, as :class:`StepContact`
    push : (n,) N, the face's horizontal reaction
    limits : (n, 3) N
        Grip limits of the tangential forces: ``c A + f N`` on the ground (0 when not
        pressed), ``f N`` on the face.
    margins : dict of (n,) arrays, names as :attr:`StepContact.margins`
    feasible : (n,) bool
        Every margin >= 0 and the pose within the rover's limits (as
        :attr:`StepContact.feasible`).
    binding : tuple of str, the smallest margin at each value
    unloading, unloading_wheel : float or None, str or None
        The drive at which the first wheel unloads as the drive grows, and that wheel
        (:func:`unloading_drive`; F_C* and B with A pressed), None if none does.
    feasible_range : DriveRange or None, exact (:func:`feasible_range`, ``F >= 0``)
    spring_moment : float, N*m
    friction : Traction
    assumptions : Assumptions
    """

    wheel: str
    driver: str
    values: np.ndarray
    drive: tuple[float, float, float]
    vertical: np.ndarray
    normal: np.ndarray
    tangential: np.ndarray
    push: np.ndarray
    limits: np.ndarray
    margins: dict
    feasible: np.ndarray
    binding: tuple[str, ...]
    unloading: float | None
    unloading_wheel: str | None
    feasible_range: DriveRange | None
    spring_moment: float
    friction: Traction
    assumptions: Assumptions

    def bands(self) -> list[tuple[float, float, tuple[str, ...]]]:
        """The out-of-range bands over the swept values: ``(start, end, violated)`` for
        each run of infeasible values, ``violated`` naming every condition broken in it
        (the paper's "lower colored band": a wheel unloaded or a grip limit exceeded)."""
        out = []
        v = self.values
        i = 0
        while i < len(v):
            if self.feasible[i]:
                i += 1
                continue
            j = i
            while j + 1 < len(v) and not self.feasible[j + 1]:
                j += 1
            names = tuple(n for n, m in self.margins.items() if np.any(m[i : j + 1] < 0))
            out.append((float(v[i]), float(v[j]), names))
            i = j + 1
        return out


def phase_sweep(
    rover: Rover,
    wheel: str,
    driver: str,
    values,
    friction: float | Traction,
    drive: tuple[float, float, float] = (0.0, 0.0, 0.0),
    mass_model: MassModel = asm.MASS_MODEL,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
) -> PhaseSweep:
    """Reactions and margins of :func:`against_step` for each value of the driver's
    force in ``values`` (N), the other drives fixed at ``drive``.

    Equal, value by value, to calling :func:`against_step` (tested), but computed from
    the exact affine map at once.
    """
    k = _driver_index(wheel, driver)
    x = np.asarray(values, dtype=float).ravel()
    if x.size == 0 or not np.all(np.isfinite(x)):
        raise ValueError("values must be a non-empty sequence of finite drive forces in N")
    F0 = list(_drive(drive))
    F0[k] = 0.0
    tr = as_traction(friction)
    ph = step_phase(rover, wheel, step_height, direction, mass_model)
    ph.raise_invalid()
    resp = step_response(rover, wheel, mass_model, step_height, direction)
    Fs = np.tile(np.asarray(F0), (x.size, 1))
    Fs[:, k] = x
    b = against_step_batch(rover, wheel, Fs, tr, mass_model, step_height, direction)
    N, T, vertical, push, margins = b.normal, b.tangential, b.vertical, b.push, b.margins
    limits, _ = grip_margins(N, T, ph.j, tr.friction, tr.friction, tr.cohesion * tr.contact_area)
    names = list(margins)
    stack = np.vstack([margins[n] for n in names])
    binding = tuple(names[i] for i in np.argmin(stack, axis=0))
    feasible = np.all(stack >= 0, axis=0) & b.within_limits  # and the rover's limits
    try:
        F_star, unloads = _unloading(resp, k, F0, None)
    except ValueError:
        F_star, unloads = None, None
    rng = feasible_range(rover, wheel, driver, tr, tuple(F0), mass_model, step_height, direction)
    return PhaseSweep(
        wheel=wheel,
        driver=driver,
        values=x,
        drive=tuple(F0),
        vertical=vertical,
        normal=N,
        tangential=T,
        push=push,
        limits=limits,
        margins=margins,
        feasible=feasible,
        binding=binding,
        unloading=F_star,
        unloading_wheel=unloads,
        feasible_range=rng,
        spring_moment=resp.spring_moment,
        friction=tr,
        assumptions=_assumptions(ph, 0, tr),
    )
