"""Batch evaluation: poses and reactions over arrays of contacts (N rows at once).

The same generated functions as the scalar API (``generated/pose_rows``,
``reactions_rows_<line>``: compositions of ``pose`` and ``vertical``), evaluated in chunks on
numpy memory without copies, on the active backend (:func:`rbtools.backend`).  A row
agrees with the scalar :func:`rbtools.solve_pose` / :func:`rbtools.static_reactions` to
rounding (tested to 1e-12).

Bad rows are never silently NaN:

* invalid *input* (NaN or infinite heights or angles, ``|alpha| > pi/2``) always raises
  ``ValueError`` naming the first bad row and wheel;
* an *unreachable* row (the loop closure has no solution) raises the scalar API's
  ``ValueError`` prefixed by ``row <i>:``, unless ``on_unreachable="mask"``: then
  ``valid`` is False there and its angles are NaN;
* a *lift-off* row (a negative vertical reaction) raises the scalar API's
  :class:`~rbtools.LiftOffError` prefixed by ``row <i>:`` in
  :func:`static_reactions_batch`; :func:`reactions_batch` reports it in ``lifted_off``
  and ``valid`` instead, with the raw (negative) solution.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from rbtools._generated import evaluate_rows
from rbtools.geometry import Rover
from rbtools.pose import WHEELS, solve_pose
from rbtools.spring import psi0
from rbtools.statics import LiftOffError, Line, MassModel, line_factor, loads, static_reactions

# status bits of the row kernels (derive/export.py STATUS_BITS)
_AB_UNREACHABLE, _C_UNREACHABLE, _ALPHA_RANGE = 1, 2, 4
_LIFT = (8, 16, 32)


@dataclass(frozen=True)
class PoseBatch:
    """Poses of N rows (rad).

    Attributes
    ----------
    theta1, theta2, theta3, theta4, psi : (N,) arrays
        As :class:`rbtools.Pose` (views into one (N, 4) array for the thetas).
    valid : (N,) bool array
        False where the contacts are unreachable (only with ``on_unreachable="mask"``;
        the angles are NaN there).
    """

    theta1: np.ndarray
    theta2: np.ndarray
    theta3: np.ndarray
    theta4: np.ndarray
    psi: np.ndarray
    valid: np.ndarray

    def __len__(self) -> int:
        return len(self.psi)


@dataclass(frozen=True)
class ReactionsBatch:
    """Vertical wheel reactions of N rows (N), as :func:`rbtools.static_reactions`.

    Attributes
    ----------
    vertical : (N, 3) array
        R_AZ, R_BZ, R_CZ (N); the raw solution where a wheel lifts off, NaN where the
        row is unreachable.
    spring_moment : (N,) array
        Spring moment in hinge E (N*m, Eq. 14).
    psi : (N,) array
        Rocker-bogie angle (rad).
    reachable : (N,) bool array
    lifted_off : (N, 3) bool array
        Wheels (A, B, C) with a negative reaction.
    valid : (N,) bool array
        Reachable and no wheel lifts off.
    mass_model, line : str
    """

    vertical: np.ndarray
    spring_moment: np.ndarray
    psi: np.ndarray
    reachable: np.ndarray
    lifted_off: np.ndarray
    valid: np.ndarray
    mass_model: str
    line: str

    def __len__(self) -> int:
        return len(self.psi)


def _rows(name: str, v, n: int | None) -> np.ndarray:
    a = np.ascontiguousarray(v, dtype=float)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name} must have shape (N, 3) (columns A, B, C), got {a.shape}")
    if n is not None and a.shape[0] != n:
        raise ValueError(f"{name} must have {n} rows like h, got {a.shape[0]}")
    return a


def _contacts(h, alpha) -> tuple[np.ndarray, np.ndarray]:
    H = _rows("h", h, None)
    A = np.zeros_like(H) if alpha is None else _rows("alpha", alpha, H.shape[0])
    return H, A


def _bad_input(H: np.ndarray, A: np.ndarray, rows: np.ndarray) -> None:
    """Raise for the first row among ``rows`` with invalid input, if any."""
    for i in rows:
        for name, v in (("h", H[i]), ("alpha", A[i])):
            for w, x in zip(WHEELS, v):
                if not math.isfinite(x):
                    raise ValueError(
                        f"row {i}: {name} for wheel {w} must be finite, got {float(x)!r}"
                    )
        for w, a in zip(WHEELS, A[i]):
            if abs(a) > math.pi / 2:
                raise ValueError(
                    f"row {i}: alpha for wheel {w} must satisfy |alpha| <= pi/2 rad, "
                    f"got {float(a)!r}"
                )


def _unreachable(rover: Rover, H, A, i: int) -> ValueError:
    """The scalar API's error for row ``i``, prefixed by the row."""
    try:
        solve_pose(rover, H[i], A[i])
    except ValueError as exc:
        return ValueError(f"row {i}: {exc}")
    return ValueError(f"row {i}: unreachable in the batch kernel but not in solve_pose")


def _shared_geom(rover: Rover) -> np.ndarray:
    return np.array(rover.geometry)


def solve_pose_batch(
    rover: Rover,
    h,
    alpha=None,
    on_unreachable: Literal["raise", "mask"] = "raise",
) -> PoseBatch:
    """Loop closure (Eqs. 4-7, upper branch) for N rows of contacts.

    Parameters
    ----------
    rover : Rover
    h : (N, 3) array
        Contact heights of wheels A, B, C (m), one row per pose.
    alpha : (N, 3) array, optional
        Contact tangent angles (rad), ``|alpha| <= pi/2``; default 0 (flat contacts).
    on_unreachable : "raise" (default) or "mask"
        "raise": ``ValueError`` for the first unreachable row, naming it and the wheels
        (the message of :func:`rbtools.solve_pose`); "mask": ``valid`` False there.

    Returns
    -------
    PoseBatch

    Raises
    ------
    ValueError
        for a wrong shape, a NaN/infinite entry or ``|alpha| > pi/2`` (naming the first
        bad row and wheel), or an unreachable row with ``on_unreachable="raise"``.
    """
    if on_unreachable not in ("raise", "mask"):
        raise ValueError(f"on_unreachable must be 'raise' or 'mask', got {on_unreachable!r}")
    H, A = _contacts(h, alpha)
    n = H.shape[0]
    out = evaluate_rows("pose_rows", {"geom": _shared_geom(rover)}, {"h": H, "alpha": A}, n)
    status = out["status"]
    valid = status == 0
    if not valid.all():
        bad = np.flatnonzero(~valid)
        _bad_input(H, A, bad)
        if on_unreachable == "raise":
            raise _unreachable(rover, H, A, int(bad[0]))
    t = out["theta"]
    return PoseBatch(t[:, 0], t[:, 1], t[:, 2], t[:, 3], out["psi"], valid)


def reactions_batch(
    rover: Rover,
    h,
    alpha=None,
    mass_model: MassModel = "wheels",
    line: Line = "centre",
) -> ReactionsBatch:
    """Vertical wheel reactions for N rows of contacts, with per-row masks.

    Each row is :func:`rbtools.solve_pose` then :func:`rbtools.static_reactions`
    (vertical wheel forces, the rover's spring at the row's ``psi``, Eq. 14).  Never
    raises for an unreachable or lift-off row: see ``reachable``, ``lifted_off`` and
    ``valid``.

    Parameters
    ----------
    rover : Rover
    h, alpha : (N, 3) arrays
        Contact heights (m) and tangent angles (rad, default 0) of wheels A, B, C.
    mass_model : "wheels" (default) or "body"
    line : "centre" (default) or "contact"

    Raises
    ------
    ValueError
        for a wrong shape, mass model or line, or a NaN/infinite entry or
        ``|alpha| > pi/2`` (naming the first bad row and wheel).
    """
    H, A = _contacts(h, alpha)
    n = H.shape[0]
    line_factor(line)  # validates line
    shared = {
        "geom": _shared_geom(rover),
        "loads": np.array(loads(rover, mass_model)),
        "spring": np.array(
            [
                rover.spring_preload,
                rover.spring_k,
                psi0(rover),
                1.0 if rover.spring_one_sided else 0.0,
            ]
        ),
    }
    out = evaluate_rows(f"reactions_rows_{line}", shared, {"h": H, "alpha": A}, n)
    status = out["status"]
    if status.any():
        bits = status.astype(np.int64)
        reachable = (bits & (_AB_UNREACHABLE | _C_UNREACHABLE | _ALPHA_RANGE)) == 0
        if not reachable.all():
            _bad_input(H, A, np.flatnonzero(~reachable))
        lifted = np.stack([(bits & b) != 0 for b in _LIFT], axis=1)
        valid = bits == 0
    else:
        reachable = np.ones(n, dtype=bool)
        lifted = np.zeros((n, 3), dtype=bool)
        valid = reachable
    return ReactionsBatch(
        vertical=out["Z"],
        spring_moment=out["M_k"],
        psi=out["psi"],
        reachable=reachable,
        lifted_off=lifted,
        valid=valid,
        mass_model=mass_model,
        line=line,
    )


def static_reactions_batch(
    rover: Rover,
    h,
    alpha=None,
    mass_model: MassModel = "wheels",
    line: Line = "centre",
) -> np.ndarray:
    """Vertical wheel reactions (N) of N rows of contacts, shape (N, 3): columns
    R_AZ, R_BZ, R_CZ, each row equal to ``static_reactions(rover, solve_pose(rover,
    h[i], alpha[i]), mass_model, line).vertical``.

    Raises
    ------
    ValueError
        for invalid input (naming the row and wheel) or the first unreachable row.
    LiftOffError
        for the first row where a wheel lifts off (the scalar API's message, prefixed by
        the row).  :func:`reactions_batch` returns masks instead.
    """
    res = reactions_batch(rover, h, alpha, mass_model, line)
    if not res.valid.all():
        H, A = _contacts(h, alpha)
        i = int(np.flatnonzero(~res.valid)[0])
        if not res.reachable[i]:
            raise _unreachable(rover, H, A, i)
        try:
            static_reactions(rover, solve_pose(rover, H[i], A[i]), mass_model, line)
        except LiftOffError as exc:
            raise LiftOffError(f"row {i}: {exc}") from None
        wheels = ", ".join(w for w, b in zip(WHEELS, res.lifted_off[i]) if b)
        raise LiftOffError(f"row {i}: wheel(s) {wheels} lift off in this pose")
    return res.vertical


# -- a wheel against a step ------------------------------------------------------------------
@dataclass(frozen=True)
class StepBatch:
    """:func:`rbtools.against_step` for N rows (forces in N), as arrays.

    Attributes
    ----------
    wheel, direction, mass_model : str
    step_height : (N,) m
    vertical, normal, tangential : (N, 3)
        As :class:`rbtools.StepContact` (columns A, B, C).
    push : (N,) N, the face's horizontal reaction on the pressed wheel
    margins : dict of (N,) arrays
        ``"<W> grip"`` and ``"<W> loaded"`` (N, >= 0 where the condition holds), in the
        order of :attr:`rbtools.StepContact.margins`.
    min_margin : (N,) N
    feasible : (N,) bool
        Every margin >= 0 (False on invalid rows).
    spring_moment : (N,) N*m
    valid : (N,) bool
        False where the pose is unreachable, the step too high for the wheels on top, or
        the equilibrium singular (only with ``on_invalid="mask"``; the forces are NaN
        there).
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

    def __len__(self) -> int:
        return len(self.push)


def _column(name: str, v, n: int | None) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    if a.ndim > 1 or (a.ndim == 1 and n is not None and a.size not in (1, n)):
        raise ValueError(f"{name} must be a number or an (N,) array, got shape {a.shape}")
    return a.ravel()


def against_step_batch(
    rover: Rover,
    wheel: str,
    drive,
    friction,
    mass_model: MassModel = "wheels",
    step_height=None,
    direction: str = "bogie_forward",
    preload=None,
    on_invalid: Literal["raise", "mask"] = "raise",
) -> StepBatch:
    """:func:`rbtools.against_step` over N rows of drives, frictions, step heights and
    spring preloads (each a single value or one per row), from the generated
    ``step_rows_<wheel>`` (the step pose, Eq. 14 and ``pressed_<wheel>``).

    Parameters
    ----------
    rover, wheel, mass_model, direction : as :func:`rbtools.against_step`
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
        For a row the scalar function rejects (unreachable, step too high, singular):
        raise its ``ValueError`` prefixed by ``row <i>:``, or set ``valid`` False.

    Raises
    ------
    ValueError
        for bad arguments (naming the row for a non-positive or non-finite step height,
        friction or drive), or an invalid row with ``on_invalid="raise"``.
    """
    from rbtools.climbing import _ON_TOP, _check_direction, _check_wheel, _grip_margins
    from rbtools.traction import Traction

    _check_wheel(wheel)
    _check_direction(direction)
    if on_invalid not in ("raise", "mask"):
        raise ValueError(f"on_invalid must be 'raise' or 'mask', got {on_invalid!r}")
    F = np.asarray(drive, dtype=float)
    if F.shape[-1:] != (3,) or F.ndim > 2:
        raise ValueError(f"drive must have shape (3,) or (N, 3) (F_A, F_B, F_C), got {F.shape}")
    if isinstance(friction, Traction):
        fr, cA = np.array([friction.friction]), friction.cohesion * friction.contact_area
    else:
        fr, cA = _column("friction", friction, None), 0.0
    Hs = _column("step_height", rover.r if step_height is None else step_height, None)
    M0 = _column("preload", rover.spring_preload if preload is None else preload, None)
    sizes = {a.size for a in (fr, Hs, M0)} | ({F.shape[0]} if F.ndim == 2 else set())
    n = max(sizes)
    if sizes - {1, n}:
        raise ValueError(
            "drive, friction, step_height and preload must have one value or N rows each, "
            f"got sizes {sorted(sizes)}"
        )
    F = np.ascontiguousarray(np.broadcast_to(F, (n, 3)))
    fr, Hs, M0 = (np.ascontiguousarray(np.broadcast_to(a, (n,))) for a in (fr, Hs, M0))
    for name, a, ok, need in (
        ("step_height", Hs, np.isfinite(Hs) & (Hs > 0), "finite and > 0 (m)"),
        ("friction", fr, np.isfinite(fr) & (fr >= 0), "finite and >= 0"),
        ("preload", M0, np.isfinite(M0), "finite (N*m)"),
    ):
        if not ok.all():
            i = int(np.flatnonzero(~ok)[0])
            raise ValueError(f"row {i}: {name} must be {need}, got {float(a[i])!r}")
    bad_f = ~np.isfinite(F)
    if bad_f.any():
        i, k = (int(x) for x in np.argwhere(bad_f)[0])
        raise ValueError(
            f"row {i}: drive force F_{WHEELS[k]} must be finite, got {float(F[i, k])!r}"
        )
    j = WHEELS.index(wheel)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    r = rover.r
    top = _ON_TOP[direction][wheel]
    h = np.zeros((n, 3))
    for w in top:
        h[:, WHEELS.index(w)] = Hs
    # face_angle(): -pi/2 for a face at least r tall, else the edge normal
    a_face = np.where(Hs >= r, -math.pi / 2, -np.arccos(np.clip((r - Hs) / r, -1.0, 1.0)))
    a_face = a_face if direction == "bogie_forward" else -a_face
    angles = np.zeros((n, 3))
    angles[:, j] = a_face
    T_in = sign * F
    T_in[:, j] = 0.0
    shared = {
        "geom": _shared_geom(rover),
        "spring": np.array([rover.spring_k, psi0(rover), 1.0 if rover.spring_one_sided else 0.0]),
        "loads": np.array(loads(rover, mass_model)),
    }
    rows = {"h": h, "angles": angles, "M_k0": M0.reshape(n, 1), "T": T_in}
    out = evaluate_rows(f"step_rows_{wheel}", shared, rows, n)
    N, Tp = out["N"], out["T_pressed"]
    s, pts = out["s"], out["points"]
    valid = (np.abs(s[:, 0]) <= 1.0) & (np.abs(s[:, 1]) <= 1.0)
    # step_pose(): the wheels on top must stand beyond the edge of the face
    x_face = pts[:, 2 * j] - sign * r * np.abs(np.sin(a_face))
    for w in top:
        valid &= ~(sign * (x_face - pts[:, 2 * WHEELS.index(w)]) < 0)
    valid &= np.isfinite(N).all(axis=1) & np.isfinite(Tp)
    if not valid.all():
        if on_invalid == "raise":
            from rbtools.climbing import against_step

            i = int(np.flatnonzero(~valid)[0])
            tr_i = friction if isinstance(friction, Traction) else float(fr[i])
            try:
                against_step(
                    rover.with_(spring_preload=float(M0[i])), wheel, tuple(F[i]), tr_i,
                    mass_model, float(Hs[i]), direction,
                )  # fmt: skip
            except ValueError as exc:
                raise ValueError(f"row {i}: {exc}") from None
            raise ValueError(f"row {i}: invalid in the batch kernel but not in against_step")
        N = np.where(valid[:, None], N, np.nan)
        Tp = np.where(valid, Tp, np.nan)
    T = sign * T_in
    T[:, j] = sign * Tp
    fx = -N[:, j] * np.sin(a_face) - Tp * np.cos(a_face)
    fz = N[:, j] * np.cos(a_face) - Tp * np.sin(a_face)
    vertical = N.copy()
    vertical[:, j] = fz
    _, margins = _grip_margins(N, T, j, fr[:, None], cA)
    stack = np.vstack(list(margins.values()))
    return StepBatch(
        wheel=wheel,
        direction=direction,
        mass_model=mass_model,
        step_height=Hs,
        vertical=vertical,
        push=sign * fx,
        normal=N,
        tangential=T,
        margins=margins,
        min_margin=stack.min(axis=0),
        feasible=(stack >= 0).all(axis=0),
        spring_moment=out["M_k"],
        valid=valid,
    )


# -- minimum preload -------------------------------------------------------------------------
@dataclass(frozen=True)
class PreloadBatch:
    """:func:`rbtools.min_preload` for N rows.

    Attributes
    ----------
    preload : (N,) N*m
        Minimum spring preload M_k0 (NaN where ``valid`` is False).
    valid : (N,) bool
        False where :func:`rbtools.min_preload` raises (no preload makes the step
        climbable under the rule); only with ``on_invalid="mask"``.
    """

    preload: np.ndarray
    valid: np.ndarray

    def __len__(self) -> int:
        return len(self.preload)


_TOL = 1e-9  # N, as rbtools.optimise


def min_preload_batch(
    rover: Rover,
    friction,
    *,
    face_friction=None,
    drive_rule: str = "grip_limit",
    mass_model: MassModel = "body",
    weight: float | None = None,
    step_height=None,
    direction: str = "bogie_forward",
    signed: bool = False,
    on_invalid: Literal["raise", "mask"] = "raise",
) -> PreloadBatch:
    """:func:`rbtools.min_preload` over N rows of friction coefficients, face frictions
    and step heights (each one value or one per row), ``drive_rule="grip_limit"``.

    The pressed-wheel forces of each row come from the generated ``step_rows_<wheel>``
    (the first wheel against the face sits in the flat pose, so ``M_k = M_k0``), as the
    exact affine map in the preload and the two drives (four evaluations: at zero and
    per unit of each); then Eq. 10 and the two grip limits (Eq. 11) are solved as 3x3
    linear systems for all rows at once, with the checks of :func:`rbtools.min_preload`.
    A row those checks reject goes through :func:`rbtools.min_preload` itself (its
    fallback, or its error prefixed by ``row <i>:``).

    Parameters
    ----------
    rover, drive_rule, mass_model, weight, direction, signed : as :func:`rbtools.min_preload`
    friction : float or (N,) array
        Wheel-ground friction coefficient f (Eq. 9; no cohesion).
    face_friction : float or (N,) array, optional
        Face friction (Eq. 10), default the ground's.
    step_height : float or (N,) array, optional
        Step height (m), default ``rover.r``.
    on_invalid : "raise" (default) or "mask"

    Raises
    ------
    ValueError
        for bad input (naming the row), a drive rule other than ``"grip_limit"`` (not
        vectorised: use :func:`rbtools.min_preload`), or with ``on_invalid="raise"`` a row
        where :func:`rbtools.min_preload` raises.
    """
    from rbtools._phase_maps import ORDER, flat_map, scaled_loads
    from rbtools.optimise import min_preload

    if drive_rule != "grip_limit":
        raise ValueError(
            f"min_preload_batch vectorises drive_rule='grip_limit' only, got {drive_rule!r} "
            "(use rbtools.min_preload per row)"
        )
    if direction not in ORDER:
        raise ValueError(
            f"direction must be 'bogie_forward' or 'rocker_forward', got {direction!r}"
        )
    if on_invalid not in ("raise", "mask"):
        raise ValueError(f"on_invalid must be 'raise' or 'mask', got {on_invalid!r}")
    fg = _column("friction", friction, None)
    ff = fg if face_friction is None else _column("face_friction", face_friction, None)
    Hs = _column("step_height", rover.r if step_height is None else step_height, None)
    sizes = {fg.size, ff.size, Hs.size}
    n = max(sizes)
    if sizes - {1, n}:
        raise ValueError(
            "friction, face_friction and step_height must have one value or N rows each, "
            f"got sizes {sorted(sizes)}"
        )
    fg, ff, Hs = (np.ascontiguousarray(np.broadcast_to(a, (n,))) for a in (fg, ff, Hs))
    for name, a, ok, need in (
        ("friction", fg, np.isfinite(fg) & (fg >= 0), "a finite coefficient >= 0"),
        ("face_friction", ff, np.isfinite(ff) & (ff >= 0), "a finite coefficient >= 0"),
        ("step_height", Hs, np.isfinite(Hs) & (Hs > 0), "finite and > 0 (m)"),
    ):
        if not ok.all():
            i = int(np.flatnonzero(~ok)[0])
            raise ValueError(f"row {i}: {name} must be {need}, got {float(a[i])!r}")
    wl = scaled_loads(loads(rover, mass_model), weight)
    wheel = ORDER[direction][0]
    j = WHEELS.index(wheel)
    i1, i2 = (i for i in range(3) if i != j)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    r = rover.r
    a_face = np.where(Hs >= r, -math.pi / 2, -np.arccos(np.clip((r - Hs) / r, -1.0, 1.0)))
    a_face = a_face if direction == "bogie_forward" else -a_face
    # q = (N_A, N_B, N_C, sign T_p) at z = 0 and per unit M_k, F_i1, F_i2 (affine)
    angles = np.zeros((4 * n, 3))
    angles[:, j] = np.tile(a_face, 4)
    M0 = np.zeros((4 * n, 1))
    M0[n : 2 * n] = 1.0
    T = np.zeros((4 * n, 3))
    T[2 * n : 3 * n, i1] = sign
    T[3 * n :, i2] = sign
    shared = {
        "geom": _shared_geom(rover),
        "spring": np.array([0.0, psi0(rover), 0.0]),  # flat pose: M_k = M_k0
        "loads": np.array(wl),
    }
    rows = {"h": np.zeros((4 * n, 3)), "angles": angles, "M_k0": M0, "T": T}
    out = evaluate_rows(f"step_rows_{wheel}", shared, rows, 4 * n)
    q = np.column_stack([out["N"], sign * out["T_pressed"]]).reshape(4, n, 4)
    c = q[0]  # (n, 4)
    G = np.stack([q[1] - c, q[2] - c, q[3] - c], axis=2)  # (n, 4, 3): d q / d (M, F1, F2)
    fm = flat_map(rover.geometry, wl)
    cA = 0.0
    e1, e2 = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    face_row = ff[:, None] * G[:, j] - G[:, 3]
    face_rhs = -(ff * c[:, j] - c[:, 3])
    A = np.stack([face_row, e1 - fg[:, None] * G[:, i1], e2 - fg[:, None] * G[:, i2]], axis=1)
    b = np.column_stack([face_rhs, cA + fg * c[:, i1], cA + fg * c[:, i2]])
    ok = np.isfinite(A).all(axis=(1, 2)) & np.isfinite(b).all(axis=1)
    A = np.where(ok[:, None, None], A, np.eye(3))
    b = np.where(ok[:, None], b, 0.0)
    x = np.full((n, 3), np.nan)
    B = A[:, 1:, 1:]
    detB = np.linalg.det(B)
    good_B = ok & (np.abs(detB) > 1e-14)
    if not signed:  # no preload needed if the grip-limit drives at M_k0 = 0 suffice
        Bs = np.where(good_B[:, None, None], B, np.eye(2))
        F0 = np.linalg.solve(Bs, b[:, 1:, None])[:, :, 0]
        x0 = np.column_stack([np.zeros(n), F0])
        zero = good_B & (np.einsum("ij,ij->i", face_row, x0) - face_rhs >= 0)
        x[zero] = x0[zero]
    else:
        zero = np.zeros(n, dtype=bool)
    detA = np.linalg.det(A)
    scale = np.maximum(1.0, np.abs(A).max(axis=(1, 2)) ** 3)
    solvable = ok & ~zero & np.isfinite(detA) & (np.abs(detA) >= 1e-12 * scale)
    As = np.where(solvable[:, None, None], A, np.eye(3))
    xc = np.linalg.solve(As, b[:, :, None])[:, :, 0]
    # margin slope along the two drive equations must be positive (more preload helps)
    Bs = np.where(good_B[:, None, None], B, np.eye(2))
    dF = np.linalg.solve(Bs, -A[:, 1:, 0][:, :, None])[:, :, 0]
    slope = A[:, 0, 0] + np.einsum("ij,ij->i", A[:, 0, 1:], dF)
    solved = solvable & good_B & (slope > 0)
    x[solved] = xc[solved]
    bad = ~(zero | solved)
    if not signed:
        x[:, 0] = np.where(x[:, 0] < 0, 0.0, x[:, 0])
    # the checks of rbtools.optimise._validate
    qx = c + np.einsum("nij,nj->ni", G, x)
    Mv = x[:, 0]
    fl = fm.c[None, :] + fm.s[None, :] * Mv[:, None]
    bad |= ~(fl > 0).all(axis=1)
    for k, i in enumerate((i1, i2)):
        bad |= ~(x[:, 1 + k] >= -_TOL) | ~(qx[:, i] >= -_TOL)
        bad |= ~(x[:, 1 + k] <= cA + fg * qx[:, i] + _TOL)
    bad |= ~(qx[:, j] > 0) | ~(qx[:, 3] >= -_TOL)
    preload = Mv.copy()
    valid = ~bad
    for i in np.flatnonzero(bad):  # the scalar function decides (fallback or error)
        try:
            preload[i] = min_preload(
                rover, float(fg[i]), face_friction=float(ff[i]), drive_rule=drive_rule,
                mass_model=mass_model, weight=weight, step_height=float(Hs[i]),
                direction=direction, signed=signed,
            )  # fmt: skip
            valid[i] = True
        except ValueError as exc:
            if on_invalid == "raise":
                raise ValueError(f"row {i}: {exc}") from None
            preload[i] = np.nan
    return PreloadBatch(preload, valid)
