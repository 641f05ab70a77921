"""Batch evaluation: poses and reactions over arrays of contacts (N rows at once).  The
batch forms of the step phases are :func:`rbtools.step.contact.against_step_batch` and
:func:`rbtools.step.preload.min_preload_batch`.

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

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, Line, MassModel
from rbtools.kernels.runtime import evaluate_rows, status_bits
from rbtools.pose import WHEELS, solve_pose
from rbtools.rover import Rover
from rbtools.statics import LiftOffError, line_factor, loads, static_reactions

__all__ = [
    "PoseBatch",
    "ReactionsBatch",
    "reactions_batch",
    "solve_pose_batch",
    "static_reactions_batch",
]


@dataclass(frozen=True)
class PoseBatch:
    """Poses of N rows (rad).

    Attributes
    ----------
    theta1, theta2, theta3, theta4, psi : (N,) arrays
        As :class:`rbtools.pose.Pose` (views into one (N, 4) array for the thetas).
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
    theta : (N, 4) array
        theta1 .. theta4 of each row's pose (rad), from the same kernel evaluation as the
        reactions (one pass for pose and loads; NaN where unreachable).
    psi : (N,) array
        Rocker-bogie angle (rad).
    reachable : (N,) bool array
    lifted_off : (N, 3) bool array
        Wheels (A, B, C) with a negative reaction.
    valid : (N,) bool array
        Reachable, no wheel lifts off, and (with a spring of k != 0) the flat pose that
        defines the spring's reference exists (the reactions are NaN where it does not).
    mass_model, line : str
    assumptions : Assumptions
    """

    vertical: np.ndarray
    spring_moment: np.ndarray
    theta: np.ndarray
    psi: np.ndarray
    reachable: np.ndarray
    lifted_off: np.ndarray
    valid: np.ndarray
    mass_model: str
    line: str
    assumptions: Assumptions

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
    threads: int | None = None,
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
    threads : int, optional
        Worker threads; default ``$RBTOOLS_NUM_THREADS`` or the CPU count.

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
    shared = {"geom": _shared_geom(rover)}
    out = evaluate_rows("pose_rows", shared, {"h": H, "alpha": A}, n, threads)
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
    mass_model: MassModel = asm.MASS_MODEL,
    line: Line = asm.LINE,
    threads: int | None = None,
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
    line : "contact" (default) or "centre"
    threads : int, optional
        Worker threads; default ``$RBTOOLS_NUM_THREADS`` or the CPU count.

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
            [rover.spring_preload, rover.spring_k, 1.0 if rover.spring_one_sided else 0.0]
        ),
    }
    out = evaluate_rows(f"reactions_rows_{line}", shared, {"h": H, "alpha": A}, n, threads)
    status = out["status"]
    if status.any():
        bits = status.astype(np.int64)
        sb = status_bits()
        pose_bits = sb["ab_unreachable"] | sb["c_unreachable"] | sb["alpha_range"]
        reachable = (bits & pose_bits) == 0
        if not reachable.all():
            _bad_input(H, A, np.flatnonzero(~reachable))
        lifted = np.stack([(bits & sb[f"lift_{w}"]) != 0 for w in WHEELS], axis=1)
        valid = bits == 0
    else:
        reachable = np.ones(n, dtype=bool)
        lifted = np.zeros((n, 3), dtype=bool)
        valid = reachable
    return ReactionsBatch(
        vertical=out["Z"],
        spring_moment=out["M_k"],
        theta=out["theta"],
        psi=out["psi"],
        reachable=reachable,
        lifted_off=lifted,
        valid=valid,
        mass_model=mass_model,
        line=line,
        assumptions=Assumptions(
            mass_model=mass_model,
            line=line,
            weight=rover.weight,
            spring_preload=rover.spring_preload,
            spring_k=rover.spring_k,
            spring_one_sided=rover.spring_one_sided,
        ),
    )


def static_reactions_batch(
    rover: Rover,
    h,
    alpha=None,
    mass_model: MassModel = asm.MASS_MODEL,
    line: Line = asm.LINE,
    threads: int | None = None,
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
    res = reactions_batch(rover, h, alpha, mass_model, line, threads)
    if not res.valid.all():
        H, A = _contacts(h, alpha)
        i = int(np.flatnonzero(~res.valid)[0])
        if not res.reachable[i]:
            raise _unreachable(rover, H, A, i)
        try:
            static_reactions(rover, solve_pose(rover, H[i], A[i]), mass_model, line)
        except LiftOffError as exc:
            raise LiftOffError(f"row {i}: {exc}") from None
        except ValueError as exc:  # the spring's reference (flat pose) is missing
            raise ValueError(f"row {i}: {exc}") from None
        wheels = ", ".join(w for w, b in zip(WHEELS, res.lifted_off[i]) if b)
        raise LiftOffError(f"row {i}: wheel(s) {wheels} lift off in this pose")
    return res.vertical


#: the step phases' batch forms, found here in rbtools 0.1: name -> their module now
_MOVED = {
    "StepBatch": "rbtools.step.contact",
    "against_step_batch": "rbtools.step.contact",
    "PreloadBatch": "rbtools.step.preload",
    "min_preload_batch": "rbtools.step.preload",
}


def __getattr__(name: str):
    """The names of :data:`_MOVED`, for one release, with a DeprecationWarning."""
    if name not in _MOVED:
        raise AttributeError(f"module 'rbtools.batch' has no attribute {name!r}")
    import importlib
    import warnings

    warnings.warn(
        f"rbtools.batch.{name} moved to {_MOVED[name]}; the old name goes in the next release",
        DeprecationWarning,
        stacklevel=2,
    )
    return getattr(importlib.import_module(_MOVED[name]), name)
