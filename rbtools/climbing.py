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

import casadi as ca
import numpy as np

from rbtools._generated import function, scalar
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
    tr = as_traction(friction)
    F = _drive(drive)
    st = _setup(rover, wheel, mass_model, step_height, direction)
    j, sign, H, pose = st.j, st.sign, st.H, st.pose
    T_in = [sign * F[0], sign * F[1], sign * F[2]]
    T_in[j] = 0.0
    Mk = st.Mk
    # the generated pressed_<wheel> on this thread's bound buffers (no DM conversion)
    *N, Tj_raw = scalar(f"pressed_{wheel}")(st.flat + T_in)
    if not (_isfinite(N[0]) and _isfinite(N[1]) and _isfinite(N[2]) and _isfinite(Tj_raw)):
        raise ValueError(
            f"wheel {wheel} against a step of {H:.6g} m: the equilibrium is singular in this "
            "pose (no unique contact forces)"
        )
    T = [sign * t for t in T_in]
    T[j] = sign * Tj_raw  # friction the face must give, positive = lifting the wheel
    # world components of the pressed wheel's force f = N n + T t
    fx = -N[j] * st.sin_face - Tj_raw * st.cos_face
    fz = N[j] * st.cos_face - Tj_raw * st.sin_face
    vertical = [N[i] if i != j else fz for i in range(3)]
    margins = _step_margins(N, T, j, tr.friction, tr)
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


_isfinite = math.isfinite
_GRIP = tuple(f"{w} grip" for w in WHEELS)
_LOADED = tuple(f"{w} loaded" for w in WHEELS)


def _step_margins(N, T, j: int, face_friction: float, tr: Traction) -> dict:
    """The margins of :attr:`StepContact.margins` from the normal and tangential forces
    ``N``, ``T`` (N; A, B, C) with wheel ``j`` pressed against the face, on scalars:
    ``"<W> grip"`` = limit - |T| (``face_friction * N`` on the face, ``tr.limit(N)`` on
    the ground) and ``"<W> loaded"`` = N (as a float).  :func:`_grip_margins` is the
    array form."""
    margins = {}
    for i in range(3):
        if i == j:
            margins[_GRIP[i]] = face_friction * N[i] - abs(T[i])
        else:
            margins[_GRIP[i]] = tr.limit(N[i]) - abs(T[i])
        margins[_LOADED[i]] = float(N[i])
    return margins


def _grip_margins(N: np.ndarray, T: np.ndarray, j: int, friction, cA: float):
    """Grip limits (n, 3) and the margins of :attr:`StepContact.margins` (dict of (n,)
    arrays, same names and order) of n rows of normal and tangential forces ``N``, ``T``
    (n, 3) with wheel ``j`` pressed against the face: ``c A + f N`` on the ground (0 where
    ``N <= 0``, as :meth:`Traction.limit`), ``f N`` on the face.  ``friction`` is a number
    or an (n, 1) column, ``cA`` the cohesion times the contact area (N).

    The array form shared by :func:`phase_sweep` and ``against_step_batch``;
    :func:`against_step` keeps its scalar loop (numpy on three values would slow it from
    ~7 to ~11 us)."""
    fN = friction * N
    limits = np.where(N <= 0, 0.0, cA + fN)  # NaN stays NaN (masked rows of a batch)
    limits[:, j] = fN[:, j]
    margins = {}
    for i in range(3):
        margins[_GRIP[i]] = limits[:, i] - np.abs(T[:, i])
        margins[_LOADED[i]] = N[:, i]
    return limits, margins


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


# -- the pressed-wheel system as an affine map of the drives ----------------------------
@dataclass(frozen=True)
class _Setup:
    wheel: str
    j: int
    sign: float
    a_face: float
    H: float
    pose: Pose
    Mk: float
    args: tuple  # (geom, theta, angles, loads, M_k) for the generated pressed_* function
    flat: list  # the same, flattened: the inputs of scalar("pressed_<wheel>") but T
    sin_face: float
    cos_face: float


def _setup(rover, wheel, mass_model, step_height, direction) -> _Setup:
    """The pose, face angle, spring moment and generated-function arguments of a pressed
    wheel (cached per rover, wheel, mass model, step height and direction: the pose
    does not depend on the drives or the friction)."""
    _check_wheel(wheel)
    _check_direction(direction)
    if mass_model not in ("wheels", "body"):
        loads(rover, mass_model)  # raises, naming mass_model
    H = rover.r if step_height is None else float(step_height)
    return _setup_cached(rover, wheel, mass_model, H, direction)


@functools.lru_cache(maxsize=4096)
def _setup_cached(rover, wheel, mass_model, H, direction) -> _Setup:
    pose = step_pose(rover, wheel, H, direction)
    j = WHEELS.index(wheel)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    a_face = face_angle(rover, H, direction)
    angles = [0.0, 0.0, 0.0]
    angles[j] = a_face
    Mk = spring_moment(rover, pose.psi)
    wl = loads(rover, mass_model)
    args = (rover.geometry, (pose.theta1, pose.theta4), angles, wl, Mk)
    flat = [*rover.geometry, pose.theta1, pose.theta4, *angles, *wl, Mk]
    return _Setup(
        wheel, j, sign, a_face, H, pose, Mk, args, flat, math.sin(a_face), math.cos(a_face)
    )


@functools.cache
def _pressed_jacobian(wheel: str) -> ca.Function:
    """``pressed_<wheel>`` with its exact (symbolic, CasADi) derivatives with respect to
    the drives T and the spring moment M_k: outputs y = (N_A, N_B, N_C, T_pressed),
    dy/dT (4x3) and dy/dM_k (4x1).  The system is linear in both, so these are the
    exact coefficients of an affine map, not a linearisation."""
    f = function(f"pressed_{wheel}")
    syms = [ca.SX.sym(f.name_in(i), f.size1_in(i), f.size2_in(i)) for i in range(f.n_in())]
    N, Tp = f(*syms)
    y = ca.vertcat(N, Tp)
    T = syms[f.index_in("T")]
    Mk = syms[f.index_in("M_k")]
    return ca.Function(f"pressed_{wheel}_affine", syms, [y, ca.jacobian(y, T), ca.jacobian(y, Mk)])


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

    def normal(self, drive) -> np.ndarray:
        """Normal forces (N) for drives ``drive`` (3,) or (n, 3): shape (3,) or (n, 3)."""
        F = np.asarray(drive, dtype=float)
        return np.asarray(self.normal0) + F @ np.asarray(self.normal_per_drive).T

    def pressed(self, drive) -> np.ndarray | float:
        """The pressed wheel's tangential friction (N) for ``drive`` (3,) or (n, 3)."""
        F = np.asarray(drive, dtype=float)
        return self.pressed0 + F @ np.asarray(self.pressed_per_drive)


def step_response(
    rover: Rover,
    wheel: str,
    mass_model: MassModel = "wheels",
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
) -> StepResponse:
    """The exact affine map from drives (and spring moment) to the contact forces with
    ``wheel`` pressed against a step (same conventions and arguments as
    :func:`against_step`)."""
    st = _setup(rover, wheel, mass_model, step_height, direction)
    y, dT, dM = _pressed_jacobian(wheel)(*st.args, [0.0, 0.0, 0.0])
    y = np.asarray(y, dtype=float).ravel()
    dT = np.asarray(dT, dtype=float).reshape(4, 3)
    dM = np.asarray(dM, dtype=float).ravel()
    if not np.all(np.isfinite(y)) or not np.all(np.isfinite(dT)) or not np.all(np.isfinite(dM)):
        raise ValueError(
            f"wheel {wheel} against a step of {st.H:.6g} m: the equilibrium is singular in "
            "this pose (no unique contact forces)"
        )
    # drives F enter as T_in = sign * F; the pressed wheel's own entry is unused
    G = dT * st.sign
    G[:, st.j] = 0.0
    # reported pressed tangential is sign * T_p (positive lifting the wheel)
    return StepResponse(
        wheel=wheel,
        direction=direction,
        step_height=st.H,
        mass_model=mass_model,
        pose=st.pose,
        spring_moment=st.Mk,
        normal0=tuple(float(v) for v in y[:3]),
        pressed0=float(st.sign * y[3]),
        normal_per_drive=tuple(tuple(float(v) for v in row) for row in G[:3]),
        pressed_per_drive=tuple(float(st.sign * v) for v in G[3]),
        normal_per_moment=tuple(float(v) for v in dM[:3]),
        pressed_per_moment=float(st.sign * dM[3]),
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
    mass_model: MassModel = "wheels",
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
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
    """Every grip condition as ``(name, a, b)`` meaning ``a + b x >= 0`` in the driver's
    force ``x``; a ground contact's limit is ``c A + f N`` (Eq. 9)."""
    F = list(F)
    F[k] = 0.0
    n0 = resp.normal(F)
    rate = np.asarray(resp.normal_per_drive)[:, k]
    t0 = float(resp.pressed(F))
    trate = float(np.asarray(resp.pressed_per_drive)[k])
    j = WHEELS.index(resp.wheel)
    cA = tr.cohesion * tr.contact_area
    out = []
    for i, w in enumerate(WHEELS):
        out.append((f"{w} loaded", n0[i], rate[i]))
        if i == j:
            a, b, c = tr.friction * n0[i], tr.friction * rate[i], 0.0
            ta, tb = t0, trate
        else:
            a, b, c = tr.friction * n0[i], tr.friction * rate[i], cA
            ta, tb = (0.0, 1.0) if i == k else (F[i], 0.0)
        out.append((f"{w} grip", c + a - ta, b - tb))  # limit - T >= 0
        out.append((f"{w} grip", c + a + ta, b + tb))  # limit + T >= 0
    return out


def feasible_range(
    rover: Rover,
    wheel: str,
    driver: str,
    friction: float | Traction,
    drive: tuple[float, float, float] = (0.0, 0.0, 0.0),
    mass_model: MassModel = "wheels",
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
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
        None when no value of the drive makes the pressed wheel able to start.  With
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
    binding : tuple of str, the smallest margin at each value
    unloading, unloading_wheel : float or None, str or None
        The drive at which the first wheel unloads as the drive grows, and that wheel
        (:func:`unloading_drive`; F_C* and B with A pressed), None if none does.
    feasible_range : DriveRange or None, exact (:func:`feasible_range`, ``F >= 0``)
    spring_moment : float, N*m
    friction : Traction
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
    mass_model: MassModel = "wheels",
    step_height: float | None = None,
    direction: Direction = "bogie_forward",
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
    resp = step_response(rover, wheel, mass_model, step_height, direction)
    Fs = np.tile(np.asarray(F0), (x.size, 1))
    Fs[:, k] = x
    N = resp.normal(Fs)
    Tp = np.asarray(resp.pressed(Fs), dtype=float)
    j = WHEELS.index(wheel)
    T = Fs.copy()
    T[:, j] = Tp
    a = face_angle(rover, resp.step_height, direction)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    Tp_raw = sign * Tp
    fx = -N[:, j] * math.sin(a) - Tp_raw * math.cos(a)
    fz = N[:, j] * math.cos(a) - Tp_raw * math.sin(a)
    vertical = N.copy()
    vertical[:, j] = fz
    limits, margins = _grip_margins(N, T, j, tr.friction, tr.cohesion * tr.contact_area)
    names = list(margins)
    stack = np.vstack([margins[n] for n in names])
    binding = tuple(names[i] for i in np.argmin(stack, axis=0))
    feasible = np.all(stack >= 0, axis=0)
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
        push=sign * fx,
        limits=limits,
        margins=margins,
        feasible=feasible,
        binding=binding,
        unloading=F_star,
        unloading_wheel=unloads,
        feasible_range=rng,
        spring_moment=resp.spring_moment,
        friction=tr,
    )
