"""The step-phase engine: one wheel pressed against a step, for N rows at once.

Every answer about climbing a step (:mod:`rbtools.step.contact`, :mod:`rbtools.step.preload`,
:mod:`rbtools.step.limits`, their batch forms and the command line) comes from here:

* :func:`step_phase` evaluates the generated ``step_phase_<wheel>_<direction>`` kernel
  (``derive/step.py`` on ``derive/statics.py``): the step pose, the face angle, the
  spring moment (Eq. 14) and the exact affine map ``q = q0 + J z`` from
  ``z = (M_k, F_A, F_B, F_C)`` (spring moment N*m, drives N in the travel frame) to
  ``q = (N_A, N_B, N_C, t)`` (normal forces, the pressed wheel's entry the face push; t
  the friction the face gives the pressed wheel, positive lifting it), plus the general
  equilibrium ``M x = b`` in that pose.  A scalar question is one row.
* :func:`step_contact` evaluates ``step_contact_<wheel>_<direction>``: the same phase
  at given drives, the face's forces and the grip margins, in one vectorised pass
  (what :func:`rbtools.against_step_batch` returns).
* The grip conditions (Eqs. 9-11 and the unilateral contacts) are written once, in
  ``derive/step.py`` (generated ``grip_<wheel>``): :func:`grip_rows` gives them as rows
  linear in the forces, the rows of the linear programmes of :mod:`rbtools.step.preload`
  over affine forces; :func:`grip_margins` the margins at given forces.

Units: SI (m, N, N*m, rad).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from rbtools import assumptions as asm
from rbtools.kernels.runtime import evaluate_rows, status_bits, step_geometry
from rbtools.pose import WHEELS, Pose, flat_pose, solve_pose
from rbtools.rover import LIMITS, Rover, h_max
from rbtools.spring import spring_moment
from rbtools.statics import loads
from rbtools.step import joints

__all__ = [
    "Direction",
    "GRIP_NAMES",
    "Contact",
    "Phase",
    "grip_margins",
    "grip_rows",
    "step_contact",
    "step_phase",
]


class Direction(StrEnum):
    """Direction of travel: ``"bogie_forward"`` (wheel A meets the step first, the
    paper's case, travel toward -x) or ``"rocker_forward"`` (wheel C first)."""

    BOGIE_FORWARD = "bogie_forward"
    ROCKER_FORWARD = "rocker_forward"

    @classmethod
    def of(cls, value) -> Direction:
        """``value`` as a Direction; ``ValueError`` naming the choices otherwise."""
        try:
            return cls(value)
        except ValueError:
            raise ValueError(
                f"direction must be 'bogie_forward' or 'rocker_forward', got {value!r}"
            ) from None

    @property
    def sign(self) -> float:
        """+1 with the bogie forward, -1 with the rocker forward: a drive in the travel
        frame is ``sign`` times the tangential force along ``-x``."""
        return float(step_geometry()["sign"][self.value])

    @property
    def order(self) -> tuple[str, str, str]:
        """The pressed wheels in the order they meet the step."""
        return tuple(step_geometry()["order"][self.value])

    def on_top(self, wheel: str) -> tuple[str, ...]:
        """The wheels on top of the step while ``wheel`` is pressed against it."""
        return tuple(step_geometry()["on_top"][self.value][wheel])


def check_wheel(wheel) -> int:
    """Index (0=A, 1=B, 2=C) of ``wheel``; ``ValueError`` otherwise."""
    if wheel not in WHEELS:
        raise ValueError(f"wheel must be 'A', 'B' or 'C', got {wheel!r}")
    return WHEELS.index(wheel)


def column(name: str, v, unit: str, positive: bool = False) -> np.ndarray:
    """``v`` (a number or a 1-D sequence) as a float array, every entry finite (and
    > 0 with ``positive``); the error names ``name``, the row and the unit."""
    try:
        raw = np.asarray(v)
        if not np.iscomplexobj(raw):
            a = np.atleast_1d(raw.astype(float, copy=False))
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number or an (N,) array in {unit}, got {v!r}") from None
    if np.iscomplexobj(raw):
        raise ValueError(f"{name} must be real numbers in {unit}, got complex values {v!r}")
    if a.ndim != 1:
        raise ValueError(f"{name} must be a number or an (N,) array, got shape {a.shape}")
    if a.size == 1:
        lo = hi = float(a[0])
    else:
        lo, hi = (a.min(), a.max()) if a.size else (1.0, 1.0)  # NaN propagates
    if not ((lo > 0 if positive else lo > -math.inf) and hi < math.inf):
        ok = np.isfinite(a) & (a > 0) if positive else np.isfinite(a)
        i = int(np.flatnonzero(~ok)[0])
        need = "finite and > 0" if positive else "finite"
        where = f"row {i}: " if a.size > 1 else ""
        raise ValueError(f"{where}{name} must be {need} ({unit}), got {float(a[i])!r}")
    return a


def single(name: str, v, batch: str) -> None:
    """ValueError naming ``name`` unless ``v`` is None, a Traction or one value: a scalar
    function answers one row (``batch``, the function that takes N rows)."""
    if v is None or not isinstance(v, (list, tuple, np.ndarray)):
        return
    if np.ndim(v) != 0:
        raise ValueError(
            f"{name} must be one value here, got {np.shape(v)} values: {batch} takes N rows"
        )


# -- the grip conditions, written once (derive/step.py, generated grip_<wheel>) ------------
#: names of the margins (N, >= 0 where the condition holds), in order
GRIP_NAMES = tuple(n for w in WHEELS for n in (f"{w} grip", f"{w} loaded"))


def _per_row(name: str, v, n: int) -> np.ndarray:
    """``v`` (one value or one per row) as a (1, 1) or (n, 1) row input."""
    a = np.asarray(v, dtype=float).reshape(-1, 1)
    if a.shape[0] not in (1, n):
        raise ValueError(f"{name} must have one value or {n} rows, got {a.shape[0]}")
    return a


def grip_rows(N: np.ndarray, T: np.ndarray, j: int, friction, face_friction, cA: float):
    """The grip conditions with wheel ``j`` pressed against the face, as rows ``>= 0``
    linear in the forces (Eqs. 9-11, 17, 21; the generated ``grip_<wheel>``,
    derive/step.py ``grip_rows``).

    Parameters
    ----------
    N, T : (n, 3, m) arrays
        Normal and tangential (travel frame) forces of wheels A, B, C (N), each an
        affine form over ``m - 1`` unknowns: entry ``[..., 0]`` the constant, the others
        the coefficients (``m = 1`` for plain values).
    j : int
        The pressed wheel.
    friction, face_friction : float or (n,) arrays
        Ground friction coefficient f (Eq. 9) and the face's (Eq. 10).
    cA : float
        Cohesion times contact area (N), added to the ground limits (Eq. 9).

    Returns
    -------
    (n, 9, m) array
        For each wheel: ``limit - T``, ``limit + T`` (the two sides of ``|T| <= limit``;
        the limit is ``cA + f N`` on the ground, ``f_face N`` on the face) and ``N``
        (a unilateral contact).  The rows are linear in the forces and the cohesion, so
        an affine form is evaluated column by column, the cohesion in the constant only;
        with one friction and face friction for all rows, as the linear map read off the
        generated function (:func:`_grip_map`).
    """
    n, _, m = N.shape
    fg = _per_row("friction", friction, n)
    ff = _per_row("face_friction", face_friction, n)
    if fg.shape[0] == 1 and ff.shape[0] == 1:  # one linear map for every row
        A, e = _grip_map(j, float(fg[0, 0]), float(ff[0, 0]))
        rows = np.einsum("rk,nkm->nrm", A, np.concatenate([N, T], axis=1))
        rows[:, :, 0] += cA * e
        return rows
    cohesion = np.zeros((1 if m == 1 else n * m, 1))
    cohesion[0 if m == 1 else slice(None, None, m)] = cA
    rows = {
        "N": np.ascontiguousarray(N.transpose(0, 2, 1), dtype=float).reshape(n * m, 3),
        "T": np.ascontiguousarray(T.transpose(0, 2, 1), dtype=float).reshape(n * m, 3),
        "friction": fg if fg.shape[0] == 1 else np.repeat(fg, m, axis=0),
        "face_friction": ff if ff.shape[0] == 1 else np.repeat(ff, m, axis=0),
        "cohesion": cohesion,
    }
    out = evaluate_rows(f"grip_{WHEELS[j]}", {}, rows, n * m, 1)["rows"]
    return out.reshape(n, m, 9).transpose(0, 2, 1)


@functools.lru_cache(maxsize=1024)
def _grip_map(j: int, friction: float, face_friction: float) -> tuple[np.ndarray, np.ndarray]:
    """The grip rows of ``grip_<wheel>`` as the linear map they are: ``rows = A (N, T) +
    cohesion e``, ``A`` (9, 6) and ``e`` (9,), read off the generated function at unit
    forces and unit cohesion."""
    units = np.eye(7)
    rows = {
        "N": np.ascontiguousarray(units[:, :3]),
        "T": np.ascontiguousarray(units[:, 3:6]),
        "friction": np.array([[friction]]),
        "face_friction": np.array([[face_friction]]),
        "cohesion": np.ascontiguousarray(units[:, 6:]),
    }
    out = evaluate_rows(f"grip_{WHEELS[j]}", {}, rows, 7, 1)["rows"]  # (7, 9)
    A, e = np.ascontiguousarray(out[:6].T), np.ascontiguousarray(out[6])
    A.setflags(write=False)
    e.setflags(write=False)
    return A, e


def grip_margins(N, T, j: int, friction, face_friction, cA: float) -> tuple[np.ndarray, dict]:
    """Grip limits (n, 3) and margins ``{name: (n,) array}`` (names :data:`GRIP_NAMES`)
    at the forces ``N``, ``T`` (n, 3): ``"<W> grip" = limit - |T|`` and
    ``"<W> loaded" = N``.  A ground contact that is not pressed (``N <= 0``) carries
    nothing (Eq. 9, :meth:`Traction.limit`); NaN forces give NaN margins.  The
    generated ``grip_<wheel>`` (derive/step.py ``grip_limits``, ``grip_margins``)."""
    N = np.ascontiguousarray(N, dtype=float)
    T = np.ascontiguousarray(T, dtype=float)
    n = N.shape[0]
    rows = {
        "N": N,
        "T": T,
        "friction": _per_row("friction", friction, n),
        "face_friction": _per_row("face_friction", face_friction, n),
        "cohesion": np.array([[float(cA)]]),
    }
    out = evaluate_rows(f"grip_{WHEELS[j]}", {}, rows, n, 1)
    m = out["margins"].reshape(n, 6)
    return out["limits"].reshape(n, 3), {name: m[:, k] for k, name in enumerate(GRIP_NAMES)}


# -- the phase -----------------------------------------------------------------------------
@dataclass(frozen=True)
class Phase:
    """``wheel`` pressed against a step, for n rows (step heights and preloads).

    Attributes
    ----------
    wheel : str, j : int (0=A, 1=B, 2=C)
    direction : Direction
    mass_model : str
    loads : (W_b, W_w, e) in N, N, m
    step_height, preload : (n,) m, N*m
    q0 : (n, 4) N
        ``(N_A, N_B, N_C, t)`` at zero spring moment and zero drives.
    J : (n, 4, 4)
        ``d q / d (M_k, F_A, F_B, F_C)`` (N per N*m, N/N); the pressed wheel's drive
        column is zero.
    spring_moment : (n,) N*m, the rover's spring in this pose with ``preload``
    face_angle : (n,) rad, the pressed wheel's contact normal angle
    theta : (n, 4), psi : (n,), points : (n, 10), theta_lower : (n, 2)
        The pose, as :func:`rbtools.solve_pose`.
    M_eq : (n, 4, 6), b_eq : (n, 4)
        The general equilibrium ``M x = b``, ``x = (N_A, N_B, N_C, T_A, T_B, T_C)``
        (tangential forces in the travel frame), with the spring moment.
    status : (n,) int, valid : (n,) bool
        The kernel's status bits; valid where the pose exists, the wheels ahead stand on
        top and the equilibrium is regular.  Whether the pose respects the rover's limits
        (its joints' stops, its links clear of the step) is :attr:`within_limits` (a valid
        pose may lie beyond a stop).
    """

    rover: Rover
    wheel: str
    j: int
    direction: Direction
    mass_model: str
    loads: tuple[float, float, float]
    step_height: np.ndarray
    preload: np.ndarray
    q0: np.ndarray
    J: np.ndarray
    spring_moment: np.ndarray
    face_angle: np.ndarray
    theta: np.ndarray
    psi: np.ndarray
    points: np.ndarray
    theta_lower: np.ndarray
    M_eq: np.ndarray
    b_eq: np.ndarray
    status: np.ndarray
    valid: np.ndarray

    def __len__(self) -> int:
        return len(self.step_height)

    @property
    def drivers(self) -> tuple[int, int]:
        """Indices of the two wheels on the ground."""
        return tuple(i for i in range(3) if i != self.j)

    @property
    def sign(self) -> float:
        return self.direction.sign

    def heights(self, i: int) -> tuple[float, float, float]:
        """The contact heights of row ``i`` (m)."""
        top = self.direction.on_top(self.wheel)
        H = float(self.step_height[i])
        return tuple(H if w in top else 0.0 for w in WHEELS)

    def pose(self, i: int = 0) -> Pose:
        """The pose of row ``i`` (raises the row's error when it is not valid)."""
        if not self.valid[i]:
            raise self.error(i)
        t, p, lo = self.theta[i], self.points[i], self.theta_lower[i]
        return Pose(
            float(t[0]),
            float(t[1]),
            float(t[2]),
            float(t[3]),
            float(self.psi[i]),
            (float(p[0]), float(p[1])),
            (float(p[2]), float(p[3])),
            (float(p[4]), float(p[5])),
            (float(p[6]), float(p[7])),
            (float(p[8]), float(p[9])),
            self.heights(i),
            (0.0, 0.0, 0.0),
            float(lo[0]),
            float(lo[1]),
        )

    def error(self, i: int) -> ValueError:
        """Why row ``i`` is not valid, as the ``ValueError`` the scalar API raises."""
        bits = status_bits()
        st = int(self.status[i])
        H = float(self.step_height[i])
        if st & (bits["ab_unreachable"] | bits["c_unreachable"]):
            try:
                solve_pose(self.rover, self.heights(i))
            except ValueError as exc:
                return ValueError(f"step_height = {H:.6g} m: {exc}")
        if st & (bits["ab_unreachable"] | bits["c_unreachable"] | bits["not_on_top"]):
            top = ", ".join(self.direction.on_top(self.wheel))
            hm = h_max(self.rover)
            limit = (
                f"the geometric limit h_max = {hm:.6g} m, Eq. 20"
                if H >= hm
                else f"below Eq. 20's h_max = {hm:.6g} m: the wheels on top would not be "
                "past the edge"
            )
            return ValueError(
                f"step_height = {H:.6g} m is too high: wheel(s) {top} cannot stand on top "
                f"while wheel {self.wheel} touches the face ({limit})"
            )
        if st & bits["no_flat_pose"]:
            try:
                spring_moment(self.rover, float(self.psi[i]))
            except ValueError as exc:
                return ValueError(f"step_height = {H:.6g} m: {exc}")
        if st:
            return ValueError(
                f"wheel {self.wheel} against a step of {H:.6g} m: the equilibrium is "
                "singular in this pose (no unique contact forces)"
            )
        return ValueError(f"row {i} is valid")

    @property
    def bogie_turn(self) -> np.ndarray:
        """(n,) the bogie's turn from the flat pose, ``psi - psi0`` (rad; ``psi0`` of
        :func:`rbtools.flat_pose`): what the rover's ``bogie_range`` bounds."""
        return joints.turn(self.psi, flat_pose(self.rover).psi)

    @property
    def limit_margin(self) -> np.ndarray:
        """(n,) how far the pose lies inside the rover's ``bogie_range`` (rad, >= 0
        inside, ``inf`` without stops; :func:`rbtools.step.joints.limit_margin`)."""
        return joints.limit_margin(self.bogie_turn, *joints.bogie_bounds(self.rover.bogie_range))

    @property
    def within_joint_limits(self) -> np.ndarray:
        """(n,) bool: the bogie within the rover's ``bogie_range`` (always where the
        rover has no stops)."""
        return joints.within(self.bogie_turn, *joints.bogie_bounds(self.rover.bogie_range))

    @property
    def link_depths(self) -> np.ndarray:
        """(n, 4) how deep each link (A-E, E-B, E-D, D-C) reaches into the step (m, > 0
        inside; :func:`rbtools.step.joints.link_depths`)."""
        j = self.j
        return joints.link_depths(
            self.points, j, self.face_angle, self.step_height, self.rover.r, self.sign
        )

    @property
    def clear_of_step(self) -> np.ndarray:
        """(n,) bool: no link inside the step (False on an invalid row)."""
        return joints.clear_of_step(self.link_depths, self.rover.r)

    @property
    def within_limits(self) -> np.ndarray:
        """(n,) bool: the pose respects the rover's limits: the bogie within
        ``bogie_range`` and every link clear of the step.  A phase beyond them cannot
        start: its answers say "joint limit: bogie" or "interference: link ... inside
        the step" (:meth:`limited_by`)."""
        return self.within_joint_limits & self.clear_of_step

    def limited_by(self, i: int) -> str | None:
        """The limit row ``i`` breaks (:data:`rbtools.step.joints.BOGIE_LIMIT` or the
        interference naming the link), None within them."""
        if not self.within_joint_limits[i]:
            return joints.BOGIE_LIMIT
        if not self.clear_of_step[i]:
            return joints.interference_text(self.link_depths[i]) or joints.INTERFERENCE
        return None

    def limit_error(self, i: int) -> ValueError:
        """The ``ValueError`` of row ``i`` beyond the rover's limits, naming the limit."""
        H = float(self.step_height[i])
        where = f"wheel {self.wheel} against a step of {H:.6g} m"
        if not self.within_joint_limits[i]:
            lo, hi = self.rover.bogie_range
            t = float(self.bogie_turn[i])
            return ValueError(
                f"{where}: the pose turns the bogie by {math.degrees(t):.4g} deg from its "
                f"flat pose, outside the rover's bogie_range = ({math.degrees(lo):.4g}, "
                f"{math.degrees(hi):.4g}) deg ({joints.BOGIE_LIMIT}): the phase cannot start"
            )
        d = self.link_depths[i]
        return ValueError(
            f"{where}: {self.limited_by(i)} (by {1000 * float(d.max()):.4g} mm, beyond the "
            "face and below its top): the phase cannot start"
        )

    def raise_invalid(self) -> None:
        """Raise the first invalid row's error (prefixed by its row in a batch)."""
        if not self.valid.all():
            i = int(np.flatnonzero(~self.valid)[0])
            exc = self.error(i)
            raise (ValueError(f"row {i}: {exc}") if len(self) > 1 else exc)

    def forces(self, drive, spring_moment=None) -> tuple[np.ndarray, np.ndarray]:
        """Normal and tangential forces (n, 3) for drives ``drive`` (3,) or (n, 3) (N,
        travel frame; the pressed wheel's entry unused; a one-row phase takes any number
        of drive rows), with the phase's spring moment or ``spring_moment`` (N*m).  The
        pressed wheel's tangential force is the friction the face gives it."""
        F = np.array(np.atleast_2d(np.asarray(drive, dtype=float)))
        F[:, self.j] = 0.0
        Mk = self.spring_moment if spring_moment is None else np.asarray(spring_moment, float)
        q = self.q0 + self.J[:, :, 0] * Mk[..., None]  # (n, 4)
        q = q + (self.J[:, :, 1:] @ F[:, :, None])[:, :, 0]  # broadcast over rows
        T = F if F.shape[0] == q.shape[0] else np.repeat(F, q.shape[0], axis=0)
        T[:, self.j] = q[:, 3]
        return q[:, :3], T

    def face_force(self, N: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The face's horizontal push (travel frame, >= 0 when pressed) and vertical force
        on the pressed wheel (n,) from its normal and tangential forces (n, 3) (the
        generated ``face_force``, derive/step.py)."""
        return _face_force(self, np.atleast_2d(N), np.atleast_2d(T))


def _face_force(ph: Phase, N: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = max(N.shape[0], len(ph))
    a = np.asarray(ph.face_angle, dtype=float).reshape(-1, 1)
    rows = {
        "n": np.ascontiguousarray(N[:, ph.j : ph.j + 1], dtype=float),
        "t": np.ascontiguousarray(T[:, ph.j : ph.j + 1], dtype=float),
        "cos_face": np.cos(a),
        "sin_face": np.sin(a),
        "sign": np.array([[ph.sign]]),
    }
    out = evaluate_rows("face_force", {}, rows, n, 1)
    return out["push"], out["fz"]


def shared_inputs(rover: Rover, wl) -> dict[str, np.ndarray]:
    """The step kernels' shared inputs: geometry, loads, spring (k, one-sided)."""
    return {
        "geom": np.array(rover.geometry),
        "loads": np.array(wl),
        "spring": np.array([rover.spring_k, 1.0 if rover.spring_one_sided else 0.0]),
    }


def heights_preloads(rover: Rover, step_height, preload) -> tuple[np.ndarray, np.ndarray]:
    """The step heights (m, > 0) and preloads (N*m) of a step-phase call, checked: each
    one value or N rows."""
    H = column("step_height", rover.r if step_height is None else step_height, "m", True)
    M0 = column("preload", rover.spring_preload if preload is None else preload, "N*m")
    lo, hi, unit = LIMITS["spring_preload"]
    out = (M0 < lo) | (M0 > hi)
    if out.any():  # the rover's own limit on its preload (far beyond it the forces overflow)
        i = int(np.flatnonzero(out)[0])
        where = f"row {i}: " if M0.size > 1 else ""
        raise ValueError(
            f"{where}preload must be within [{lo:g}, {hi:g}] {unit}, got {float(M0[i])!r}"
        )
    if H.size != M0.size and 1 not in (H.size, M0.size):
        raise ValueError(
            f"step_height and preload must have one value or N rows each, got {H.size} "
            f"and {M0.size}"
        )
    return H, M0


def _phase(rover, wheel, H, M0, direction: Direction, mass_model, weight, threads=None) -> Phase:
    j = check_wheel(wheel)
    wl = loads(rover, mass_model, weight)
    n = max(H.size, M0.size)
    H = H if H.size == n else np.full(n, H[0])
    M0 = M0 if M0.size == n else np.full(n, M0[0])
    shared = shared_inputs(rover, wl)
    rows = {"H": H.reshape(n, 1), "M_k0": M0.reshape(n, 1)}
    out = evaluate_rows(f"step_phase_{wheel}_{direction.value}", shared, rows, n, threads)
    status = out["status"].astype(np.int64)
    J = out["J"].reshape(n, 4, 4).transpose(0, 2, 1)  # stored column-major
    M_eq = out["M_eq"].reshape(n, 6, 4).transpose(0, 2, 1)
    ph = Phase(
        rover,
        wheel,
        j,
        direction,
        mass_model,
        wl,
        H,
        M0,
        out["q0"],
        J,
        out["M_k"],
        out["face_angle"],
        out["theta"],
        out["psi"],
        out["points"],
        out["theta_lower"],
        M_eq,
        out["b_eq"],
        status,
        status == 0,
    )
    for a in (
        H,
        M0,
        *(
            getattr(ph, f)
            for f in (
                "q0",
                "J",
                "spring_moment",
                "face_angle",
                "theta",
                "psi",
                "points",
                "theta_lower",
                "M_eq",
                "b_eq",
                "status",
                "valid",
            )
        ),
    ):
        a.setflags(write=False)
    return ph


@functools.lru_cache(maxsize=4096)
def _phase_row(rover, wheel, H: float, M0: float, direction, mass_model, weight) -> Phase:
    return _phase(rover, wheel, np.array([H]), np.array([M0]), direction, mass_model, weight)


def step_phase(
    rover: Rover,
    wheel: str,
    step_height=None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: asm.MassModel = asm.MASS_MODEL,
    preload=None,
    weight: float | None = None,
    threads: int | None = None,
) -> Phase:
    """``wheel`` pressed against a step, for one or N rows.

    Parameters
    ----------
    rover : Rover
    wheel : "A", "B" or "C"
    step_height : float or (N,) array, optional
        Step height (m); default ``rover.r``.
    direction : "bogie_forward" (default) or "rocker_forward"
    mass_model : "wheels" (default) or "body"
    preload : float or (N,) array, optional
        Spring preload ``M_k0`` (N*m) instead of ``rover.spring_preload`` (Eq. 14).
    weight : float, optional
        Half-rover weight (N) instead of ``rover.weight``, the mass distribution kept.
    threads : int, optional
        Worker threads for N rows; default ``$RBTOOLS_NUM_THREADS`` or the CPU count.

    Returns
    -------
    Phase
        Rows that are not valid are flagged (``valid``), never raised here; see
        :meth:`Phase.raise_invalid`.  A one-row call is cached.
    """
    check_wheel(wheel)
    d = Direction.of(direction)
    asm.check_mass_model(mass_model)
    Hv = rover.r if step_height is None else step_height
    Mv = rover.spring_preload if preload is None else preload
    if type(Hv) is float and type(Mv) is float and Hv > 0 and math.isfinite(Hv + Mv):
        return _phase_row(rover, wheel, Hv, Mv, d, mass_model, weight)  # one row, checked
    H, M0 = heights_preloads(rover, step_height, preload)
    if H.size == 1 and M0.size == 1:
        return _phase_row(rover, wheel, float(H[0]), float(M0[0]), d, mass_model, weight)
    return _phase(rover, wheel, H, M0, d, mass_model, weight, threads)


@dataclass(frozen=True)
class Contact:
    """:func:`step_contact`: ``wheel`` pressed against a step at given drives, n rows.

    Attributes
    ----------
    step_height, preload : (n,) m, N*m (read-only, one value repeated when given once)
    normal, tangential, vertical : (n, 3) N
        Forces of wheels A, B, C (travel frame; the pressed wheel's tangential force the
        friction the face gives it, its vertical force the face's vertical force).
    push : (n,) N, the face's horizontal reaction on the pressed wheel
    spring_moment : (n,) N*m
    margins : (n, 6) N, :data:`GRIP_NAMES` in order
    min_margin : (n,) N
    valid : (n,) bool
        Where the step phase exists (its status bits are 0).

    Forces and margins are NaN where the row is not valid.
    """

    step_height: np.ndarray
    preload: np.ndarray
    normal: np.ndarray
    tangential: np.ndarray
    vertical: np.ndarray
    push: np.ndarray
    spring_moment: np.ndarray
    margins: np.ndarray
    min_margin: np.ndarray
    valid: np.ndarray
    phase_rows: int


def step_contact(
    rover: Rover,
    wheel: str,
    drive,
    friction,
    cohesion: float = 0.0,
    step_height=None,
    direction: Direction | str = asm.DIRECTION,
    mass_model: asm.MassModel = asm.MASS_MODEL,
    preload=None,
    threads: int | None = None,
) -> Contact:
    """``wheel`` pressed against a step at the drives ``drive``, for one or N rows, in
    one pass of the generated ``step_contact_<wheel>_<direction>``: the step phase
    (:func:`step_phase`'s kernel) at ``z = (M_k, drives)``, the face's forces and the
    grip margins (``grip_<wheel>``, the face's friction the ground's).

    Parameters
    ----------
    rover, wheel, step_height, direction, mass_model, preload, threads
        As :func:`step_phase`.
    drive : (3,) or (N, 3) array
        Drives F_A, F_B, F_C (N, travel frame); the pressed wheel's entry is not used.
        Checked by the caller.
    friction : float or (N,) array
        Friction coefficient of ground and face (-), checked by the caller.
    cohesion : float
        Cohesion times contact area (N), added to the ground limits (Eq. 9).

    Returns
    -------
    Contact
        Rows that are not valid are flagged, never raised here (``Contact.phase_rows``:
        how many rows the step heights and preloads have, 1 when both were one value).
    """
    check_wheel(wheel)
    d = Direction.of(direction)
    asm.check_mass_model(mass_model)
    H, M0 = heights_preloads(rover, step_height, preload)
    F = np.asarray(drive, dtype=float).reshape(-1, 3)
    f = np.asarray(friction, dtype=float).reshape(-1, 1)
    sizes = {H.size, M0.size, F.shape[0], f.shape[0]}
    n = max(sizes)
    if sizes - {1, n}:
        raise ValueError(
            "drive, friction, step_height and preload must have one value or N rows each, "
            f"got sizes {sorted(sizes)}"
        )
    shared = shared_inputs(rover, loads(rover, mass_model, None))
    shared["cohesion"] = np.array([float(cohesion)])
    rows = {"H": H.reshape(-1, 1), "M_k0": M0.reshape(-1, 1), "drive": F, "friction": f}
    if n == 1:
        rows = {k: np.ascontiguousarray(v) for k, v in rows.items()}
    out = evaluate_rows(f"step_contact_{wheel}_{d.value}", shared, rows, n, threads)
    return Contact(
        step_height=H if H.size == n else np.broadcast_to(H, n),
        preload=M0 if M0.size == n else np.broadcast_to(M0, n),
        normal=out["margins"][:, 1::2],  # the "<W> loaded" margins
        tangential=out["tangential"],
        vertical=out["vertical"],
        push=out["push"],
        spring_moment=out["M_k"],
        margins=out["margins"],
        min_margin=out["min_margin"],
        valid=out["status"] == 0,
        phase_rows=max(H.size, M0.size),
    )
