"""Spring preload design (paper Section 6): the minimum preload that lets the first
wheel start to climb a step, under each drive rule (:data:`DRIVE_RULES`).

The first wheel against the step sits in the flat pose (all wheels on the lower level,
``Delta psi = 0``), so the spring moment is the preload ``M_k0``, and the forces of that
phase are affine in ``M_k0`` and the drives (the step-phase engine,
:mod:`rbtools.step.phase`).  The minimum preload is therefore the root of a small linear
system, solved exactly, for N rows at once; a scalar call is one row.

The preload that maximises the grip margins of a whole climb (``optimise_preload``, a
linear programme over the three phases) is :mod:`rbtools.step.preload_lp`.
"""

from __future__ import annotations

import functools
import importlib
import itertools
import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel
from rbtools.kernels.artifacts import manifest
from rbtools.kernels.runtime import evaluate_rows
from rbtools.pose import WHEELS
from rbtools.rover import Rover
from rbtools.statics import loads
from rbtools.step.phase import (
    Direction,
    Phase,
    column,
    grip_margins,
    grip_rows,
    heights_preloads,
    shared_inputs,
    step_phase,
)
from rbtools.traction import FRICTION_MAX, Traction, as_traction

DriveRule = Literal["grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best"]
DRIVE_RULES = ("grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best")
#: the free drives of :attr:`PreloadSolution.phases`: only propelling, as every drive rule's
PHASE_DRIVES = "propel"


@functools.cache
def _rtol() -> float:
    """The sign checks' tolerance relative to the rover's weight (derive/functions/preload.py
    ``_PRELOAD_RTOL``, from the generated kernels' manifest): a force passes to
    ``_rtol() W``, W the half-rover weight, so no answer depends on units or size."""
    return float(manifest()["functions"]["min_preload_zero_A_bogie_forward"]["rtol"])


def _weight(wl) -> float:
    """``|W_b| + 3 |W_w|`` (N) of the loads ``wl = (W_b, W_w, e)``: the force scale."""
    return abs(float(wl[0])) + 3 * abs(float(wl[1]))


@dataclass(frozen=True)
class PreloadSolution:
    """The minimum preload of :func:`min_preload` with the forces at that instant.

    Attributes
    ----------
    preload : float
        Minimum spring preload ``M_k0`` (N*m); 0 (or, with ``signed``, negative) when the
        step can be started without a spring.
    wheel : str
        The first wheel against the step (A with the bogie forward, C with the rocker
        forward).
    drives : (F_A, F_B, F_C)
        Driving forces of the wheels on the ground (N; the pressed wheel's entry is 0).
    normal : (N_A, N_B, N_C)
        Normal forces (N): ground reactions, and the face push for the pressed wheel.
    face_friction_needed : float
        Tangential (vertical, for a face at least r tall) force the face gives the pressed
        wheel (N): ``R_AZ`` of Eq. 10.
    margins : dict
        Grip margins (N), as in :class:`rbtools.step.contact.StepContact`: the pressed wheel's is 0
        (Eq. 10 as an equality).
    flat_loads : (R_A, R_B, R_C)
        Vertical reactions on flat ground with this preload (N), before the engagement.
    drive_rule, mass_model, ground_friction, face_friction, weight, step_height, direction
        The assumptions used (``drive_rule`` the rule that gave the answer: "best" where
        the requested rule's own end point fails but no preload is needed).
    assumptions : Assumptions
    phases : dict
        Phase (``"A pressed"``, ``"B pressed"``, ``"C pressed"``, the keys of
        :func:`rbtools.min_friction`) -> whether it can still start at ``step_height``
        with the rover's spring at this preload (its stiffness kept): free drives that
        only propel (:data:`PHASE_DRIVES`, as the drive rules' drives), every wheel
        loaded and within ``|T| <= f N`` (ground friction ``ground_friction.friction``,
        its cohesion left out, the face's ``face_friction``), to a relative 1e-9 on the
        frictions needed (the first phase lies on its boundary at the minimum).
        Computed when first asked for.
    phase_grip_scales : dict
        Phase -> the factor on the frictions that phase needs (``<= 1``: it can start;
        ``inf``: its pose does not exist), :func:`rbtools.step.designs.phase_grip_scales`.
    climbable_height_with_preload, climbable_height_without : float
        :func:`rbtools.climbable_height` (m) of the rover with its spring at this
        preload, and at no preload (the stiffness kept), with the same frictions, mass
        model, direction and :data:`PHASE_DRIVES`; computed when first asked for.
    keeps_climbable_height : bool
        ``climbable_height_with_preload`` is at least ``climbable_height_without``
        (within twice the height's tolerance, 1e-5 m): the preload costs no height.
    """

    preload: float
    wheel: str
    drives: tuple[float, float, float]
    normal: tuple[float, float, float]
    face_friction_needed: float
    margins: dict
    flat_loads: tuple[float, float, float]
    drive_rule: str
    mass_model: str
    ground_friction: Traction
    face_friction: float
    weight: float
    step_height: float
    direction: str
    assumptions: Assumptions
    #: the rover asked about (the phases' and heights' spring is set on it)
    rover: Rover | None = field(default=None, repr=False, compare=False)

    @property
    def preload_nmm(self) -> float:
        """The preload in N*mm."""
        return 1000.0 * self.preload

    def spring_rover(self, preload: float | None = None) -> Rover:
        """The rover with its spring at ``preload`` (N*m; default this answer's), in the
        loads of the answer: with a ``weight`` other than the rover's, preload and
        stiffness are scaled by rover weight / ``weight`` (the statics are homogeneous in
        the forces and moments), so that its phases are those at ``weight``."""
        if self.rover is None:
            raise ValueError("this PreloadSolution has no rover (built by hand)")
        M = self.preload if preload is None else float(preload)
        wl = loads(self.rover, self.mass_model)
        s = (wl[0] + 3 * wl[1]) / self.weight
        return self.rover.with_(spring_preload=M * s, spring_k=self.rover.spring_k * s)

    @functools.cached_property
    def phase_grip_scales(self) -> dict:
        from rbtools.step.designs import design_rows, phase_grip_scales

        d = Direction.of(self.direction)
        rows = design_rows([self.spring_rover()], self.mass_model)
        sc = phase_grip_scales(rows, self.step_height, d.value, self.ground_friction.friction,
                               self.face_friction, drives=PHASE_DRIVES)[0]  # fmt: skip
        return {f"{w} pressed": float(v) for w, v in zip(d.order, sc)}

    @functools.cached_property
    def phases(self) -> dict:
        return {k: bool(v <= 1.0 + 1e-9) for k, v in self.phase_grip_scales.items()}

    def _height(self, preload: float) -> float:
        from rbtools.step.limits import climbable_height

        return climbable_height(
            self.spring_rover(preload), self.ground_friction.friction,
            face_friction=self.face_friction, direction=self.direction,
            mass_model=self.mass_model, drives=PHASE_DRIVES,
        ).height  # fmt: skip

    @functools.cached_property
    def climbable_height_with_preload(self) -> float:
        return self._height(self.preload)

    @functools.cached_property
    def climbable_height_without(self) -> float:
        return self._height(0.0)

    @property
    def keeps_climbable_height(self) -> bool:
        return self.climbable_height_with_preload >= self.climbable_height_without - 2e-5


@dataclass(frozen=True)
class PreloadBatch:
    """:func:`min_preload` for N rows.

    Attributes
    ----------
    preload : (N,) N*m
        Minimum spring preload M_k0 (NaN where ``valid`` is False).
    valid : (N,) bool
        False where :func:`min_preload` raises (no preload makes the step climbable
        under the rule); only with ``on_invalid="mask"``.
    drives : (N, 3) N
        The drives at that instant (the pressed wheel's entry 0).
    normal : (N, 4) N
        ``(N_A, N_B, N_C, t)``: the normal forces (the pressed wheel's the face push)
        and the friction the face gives the pressed wheel.
    flat_loads : (N, 3) N
        Vertical reactions on flat ground with the preload.
    rule_used : (N,) str
        The drive rule that gave each row's answer ("best" for the zero-preload
        fallback).
    friction, face_friction, step_height : (N,) arrays, the rows' inputs
    assumptions : Assumptions
        Those of the first row.
    """

    preload: np.ndarray
    valid: np.ndarray
    drives: np.ndarray
    normal: np.ndarray
    flat_loads: np.ndarray
    rule_used: np.ndarray
    friction: np.ndarray
    face_friction: np.ndarray
    step_height: np.ndarray
    assumptions: Assumptions
    _errors: _Messages | tuple = ()

    def __len__(self) -> int:
        return len(self.preload)

    def error(self, i: int) -> str | None:
        """Why row ``i`` has no minimum preload (the message :func:`min_preload`
        raises), or None for a valid row."""
        return None if self.valid[i] else self._errors[i]


class _Messages:
    """The error messages of a batch's rows (None for a valid row), each built when it
    is first asked for: ``build(k)`` is the message of the k-th failed row ``rows[k]``."""

    def __init__(self, n: int, rows=None, build=None):
        self._n = n
        self._rows = np.zeros(0, dtype=np.intp) if rows is None else rows
        self._build = build
        self._done: dict[int, str] = {}

    def __len__(self) -> int:
        return self._n

    def __getitem__(self, i: int) -> str | None:
        i = range(self._n)[i]
        k = int(np.searchsorted(self._rows, i))
        if k == self._rows.size or self._rows[k] != i:
            return None
        msg = self._done.get(k)
        if msg is None:
            msg = self._done[k] = self._build(k)
        return msg

    def __iter__(self):
        return (self[i] for i in range(self._n))


def check_choice(name: str, value, choices) -> None:
    """ValueError naming ``name`` and the allowed ``choices`` unless ``value`` is one."""
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r}")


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


def min_preload(
    rover: Rover,
    friction: float | Traction,
    *,
    face_friction: float | None = None,
    drive_rule: DriveRule = asm.DRIVE_RULE,
    mass_model: MassModel = asm.MASS_MODEL,
    weight: float | None = None,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    signed: bool = False,
) -> float:
    """Minimum spring preload ``M_k0`` (N*m) that lets the first wheel start to climb a
    step (paper Section 6): Eq. (10) as an equality at the instant the wheel is pressed
    against the face, the drives of the other wheels at their adhesion limits.

    All wheels are on the lower level (``Delta psi = 0``, so ``M_k = M_k0`` and the
    spring stiffness does not enter).  The paper states neither the drives at engagement
    nor which friction applies where; each is a parameter.  See
    :func:`min_preload_solution` for the forces at that instant; one row of
    :func:`min_preload_batch`.

    Parameters
    ----------
    rover : Rover
        Geometry and masses (the rover's own spring is ignored: the preload is the answer).
    friction : float or Traction
        Wheel-ground traction of the driving wheels (Eq. 9; a bare number is ``f``).
    face_friction : float, optional
        Friction coefficient between the pressed wheel and the face of the step (Eq. 10);
        default the ground's ``f``.
    drive_rule : str
        How the drives of the two wheels on the ground "increase together in observance of
        the adhesion limits":

        * ``"grip_limit"`` (default): both at their grip limit, ``F_i = T_max(R_iZ)``
          (Eq. 11 as equalities; drives proportional to the loads reach the limits
          together; the largest push);
        * ``"equal"``: equal drives rising until the first reaches its limit;
        * ``"static_limit"``: each at the limit of its flat-ground load (with the preload)
          before the engagement;
        * ``"rear_only"`` / ``"middle_only"``: only the rear (C, bogie forward) or the
          middle wheel drives, at its limit, the other idle (Section 4's F_B = 0);
        * ``"best"``: the smallest preload for which any admissible drives (0 <= F_i <=
          T_max) satisfy Eq. 10 (a linear programme, solved by vertex enumeration).
    mass_model : "wheels" (default) or "body" (the whole weight at D, as the paper's
        Eqs. 10-16 assume; the report's reading)
    weight : float, optional
        Half-rover weight W (N) to use instead of ``rover.weight`` (mass distribution
        kept); e.g. the 6.656 N of the printed tables (docs/errata.md#e3).
    step_height : float, optional
        Step height (m), default ``rover.r``; a lower step is touched on its edge and
        Eq. 10 becomes ``|t| <= f_face N`` along the edge normal.
    direction : "bogie_forward" (default, wheel A first) or "rocker_forward" (C first)
    signed : bool
        If False (default) a step that needs no preload gives 0.0 (also when the rule's
        own end point unloads a wheel but admissible drives start the climb without
        preload); if True the same answer where it is positive, and where it is 0 the
        least preload, <= 0, with which the step still starts: along the rule's drives
        down to where a check binds (Eq. 10's root, a wheel unloading on flat ground or
        in the pressed pose, a drive reaching 0, ...), or the "best" rule's least where
        that answered; negative when the step could be started even with a preload of
        that size in the other sense (clockwise on the rocker, loading A and C; the
        moment itself, which a one-sided spring cannot give).

    The checks hold to a tolerance relative to the rover (1e-10 of its weight, the
    generated kernels' ``rtol``), so an answer does not depend on units or size:
    lengths x s and masses x s^3 give preloads x s^4.  "best" never needs more preload
    when the friction rises (its admissible drives only grow); a rule's own drives change
    with the friction, so a rule may refuse at a higher friction.

    Returns
    -------
    float
        ``M_k0`` in N*m (``>= 0`` unless ``signed``).

    Raises
    ------
    ValueError
        for bad input, or when no preload makes the step climbable under the rule: the
        preload needed lifts a wheel off flat ground, unloads a wheel or needs a negative
        drive in the pressed pose, or more preload does not relieve the first wheel.
    """
    b = min_preload_batch(
        rover, friction, face_friction=face_friction, drive_rule=drive_rule,
        mass_model=mass_model, weight=weight, step_height=step_height, direction=direction,
        signed=signed,
    )  # fmt: skip
    return float(b.preload[0])


def min_preload_solution(
    rover: Rover,
    friction: float | Traction,
    *,
    face_friction: float | None = None,
    drive_rule: DriveRule = asm.DRIVE_RULE,
    mass_model: MassModel = asm.MASS_MODEL,
    weight: float | None = None,
    step_height: float | None = None,
    direction: Direction | str = asm.DIRECTION,
    signed: bool = False,
) -> PreloadSolution:
    """:func:`min_preload` with the drives, forces and margins at that instant.

    Where the rule's own end point fails but no preload is needed, the solution is that of
    the "best" rule and its ``drive_rule`` says so."""
    b = min_preload_batch(
        rover, friction, face_friction=face_friction, drive_rule=drive_rule,
        mass_model=mass_model, weight=weight, step_height=step_height, direction=direction,
        signed=signed,
    )  # fmt: skip
    d = Direction.of(direction)
    wheel = d.order[0]
    j = WHEELS.index(wheel)
    tr = as_traction(friction)
    ff = float(b.face_friction[0])
    q = b.normal[0]
    T = b.drives[:1].copy()
    T[0, j] = q[3]
    _, margins = grip_margins(q[None, :3], T, j, tr.friction, ff, tr.cohesion * tr.contact_area)
    a = b.assumptions
    return PreloadSolution(
        preload=float(b.preload[0]),
        wheel=wheel,
        drives=tuple(float(v) for v in b.drives[0]),
        normal=tuple(float(v) for v in q[:3]),
        face_friction_needed=float(q[3]),
        margins={n: float(m[0]) for n, m in margins.items()},
        flat_loads=tuple(float(v) for v in b.flat_loads[0]),
        drive_rule=str(b.rule_used[0]),
        mass_model=mass_model,
        ground_friction=tr,
        face_friction=ff,
        weight=a.weight,
        step_height=a.step_height,
        direction=d.value,
        assumptions=a,
        rover=rover,
    )


# -- the rows: Eq. 10 as an equality with the drives of a rule ---------------------------
@functools.lru_cache(maxsize=256)
def flat_loads_map(rover: Rover, wl: tuple) -> tuple[np.ndarray, np.ndarray]:
    """Flat-ground vertical reactions ``R = fc + fs M_k0`` (N, N per N*m): on flat ground
    ``psi = psi0`` and the spring moment is the preload (generated
    ``reactions_rows_contact`` at M_k0 = 0 and at a moment of the rover's size, W r, so
    that the difference keeps its digits whatever the units)."""
    Ms = (_weight(wl) or 1.0) * float(rover.r)
    out = []
    for M in (0.0, Ms):
        shared = {"geom": np.array(rover.geometry), "loads": np.array(wl),
                  "spring": np.array([M, 0.0, 0.0])}  # fmt: skip
        rows = {"h": np.zeros((1, 3)), "alpha": np.zeros((1, 3))}
        out.append(evaluate_rows("reactions_rows_contact", shared, rows, 1)["Z"][0])
    fc, fs = out[0], (out[1] - out[0]) / Ms
    fc.setflags(write=False)
    fs.setflags(write=False)
    return fc, fs


def _solve2(B, r):
    """``(ok, x)`` of finite 2x2 systems ``B x = r`` (n, 2, 2) with right-hand sides
    ``r`` (n, 2, k), by Cramer's rule; ok where ``|det| > 1e-14``, x 0 elsewhere."""
    det = B[:, 0, 0] * B[:, 1, 1] - B[:, 0, 1] * B[:, 1, 0]
    ok = np.abs(det) > 1e-14
    inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)[:, None]
    x0 = (r[:, 0] * B[:, 1, 1, None] - B[:, 0, 1, None] * r[:, 1]) * inv
    x1 = (B[:, 0, 0, None] * r[:, 1] - r[:, 0] * B[:, 1, 0, None]) * inv
    return ok, np.stack([x0, x1], axis=1)


@functools.cache
def _triples(n: int) -> np.ndarray:
    """All ``combinations(range(n), 3)`` as an (m, 3) index array."""
    return np.array(list(itertools.combinations(range(n), 3)), dtype=np.intp).reshape(-1, 3)


class _Rows:
    """The first phase of N rows as affine forms in ``x = (M_k0, F_1, F_2)`` (the two
    drivers in wheel order): the grip rows of :func:`rbtools.step.phase.grip_rows` in the
    pressed pose and on flat ground, each ``r[..., 0] + r[..., 1:] . x >= 0``."""

    def __init__(self, ph: Phase, fg, ff, cA, fc, fs):
        n = len(ph)
        j, (i1, i2) = ph.j, ph.drivers
        self.j, self.i1, self.i2, self.n = j, i1, i2, n
        q0, G = ph.q0, ph.J[:, :, [0, 1 + i1, 1 + i2]]  # (n, 4), (n, 4, 3)
        if not ph.valid.all():  # rows without a phase: zeros, flagged by the caller
            q0 = np.where(ph.valid[:, None], q0, 0.0)
            G = np.where(ph.valid[:, None, None], G, 0.0)
        self.c, self.G = q0, G
        # the scales: forces to tol (N), moments over ell (m) in the vertex solves
        self.W, self.ell = _weight(ph.loads), float(ph.rover.r)
        self.tol = _rtol() * self.W
        N = np.empty((n, 3, 4))
        N[:, :, 0] = q0[:, :3]
        N[:, :, 1:] = G[:, :3]
        T = np.zeros((n, 3, 4))
        T[:, i1, 2] = 1.0
        T[:, i2, 3] = 1.0
        T[:, j, 0] = q0[:, 3]
        T[:, j, 1:] = G[:, 3]
        self.pressed = grip_rows(N, T, j, fg, ff, cA)
        self._T, self._args = T, (fg, ff, cA)
        self._flat = None
        self.fc, self.fs = fc, fs

    def face(self):
        """Eq. 10's margin: ``f_face N_j - t``."""
        return self.pressed[:, 3 * self.j]

    def limit(self, i):
        """Eq. 11's margin of driver ``i`` in the pressed pose: ``cA + f N_i - F_i``."""
        return self.pressed[:, 3 * i]

    def static_limit(self, i):
        """The same with the flat-ground load before the engagement."""
        if self._flat is None:
            Nf = np.zeros((self.n, 3, 4))
            Nf[:, :, 0] = self.fc
            Nf[:, :, 1] = self.fs
            self._flat = grip_rows(Nf, self._T, self.j, *self._args)
        return self._flat[:, 3 * i]

    def loaded(self, i):
        return self.pressed[:, 3 * i + 2]

    def pushed(self):
        """The pressed wheel's push at least ``2 tol`` (the checks want it above ``tol``:
        a wheel that carries nothing is not pressed)."""
        return self.loaded(self.j) - np.array([2 * self.tol, 0.0, 0.0, 0.0])

    def lifted(self):
        """``t >= 0``: the face's friction lifts the pressed wheel (the checks' "pulls")."""
        return np.concatenate([self.c[:, 3:], self.G[:, 3]], axis=1)

    def flat(self, i):
        """Wheel ``i``'s flat-ground load before the engagement, ``fc + fs M_k0 >= 0``."""
        r = np.zeros((self.n, 4))
        r[:, 0], r[:, 1] = self.fc[i], self.fs[i]
        return r

    def take(self, idx: np.ndarray) -> _Rows:
        """The same rows restricted to the row indices ``idx``."""
        sub = object.__new__(_Rows)
        sub.j, sub.i1, sub.i2, sub.n = self.j, self.i1, self.i2, len(idx)
        sub.W, sub.ell, sub.tol = self.W, self.ell, self.tol
        sub.c, sub.G = self.c[idx], self.G[idx]
        sub.pressed, sub._T = self.pressed[idx], self._T[idx]
        fg, ff, cA = self._args
        sub._args = (fg[idx], ff[idx], cA)
        sub._flat = None if self._flat is None else self._flat[idx]
        sub.fc, sub.fs = self.fc, self.fs
        return sub

    def drive(self, k: int):
        """``F_k >= 0`` (k = 1, 2: the drivers in order)."""
        r = np.zeros((self.n, 4))
        r[:, 2 + k] = 1.0
        return r


def _eq(row):
    """A row ``r0 + r . x = 0`` as ``(A, b)`` of ``A x = b``."""
    return row[:, 1:], -row[:, 0]


def _value(row, x):
    return row[:, 0] + np.einsum("ni,ni->n", row[:, 1:], x)


def _rule_candidates(R: _Rows, rule: str, direction: Direction):
    """The rule's drive equations: a list of ``(row1, row2, within)`` (rows = 0;
    ``within`` a row that must stay >= 0, or None), tried in order."""
    k1, k2 = (R.i1, R.i2)
    if rule == "grip_limit":
        return [(R.limit(k1), R.limit(k2), None)]
    if rule == "static_limit":
        return [(R.static_limit(k1), R.static_limit(k2), None)]
    if rule == "equal":
        eq = R.drive(0) - R.drive(1)
        return [(eq, R.limit(k1), R.limit(k2)), (eq, R.limit(k2), R.limit(k1))]
    rear, middle = (k1, k2) if direction is Direction.ROCKER_FORWARD else (k2, k1)
    drv = rear if rule == "rear_only" else middle
    idle = R.drive(1 if drv == k1 else 0)
    return [(R.limit(drv), idle, None)]


# error codes of a row, in the order the checks run
_OK, _SLOPE, _NO_EQ, _LIFT, _NEG_DRIVE, _UNLOADS, _SLIPS, _NOT_PRESSED, _PULLS, _NO_LP = range(10)


def _solve_rule(R: _Rows, rule, direction):
    """``(x, code, slope, which, lines)`` per row for a drive rule other than "best".

    Along a rule the two drive equations give the drives as ``F(M) = F0 + dF M`` and
    Eq. 10's margin as ``m0 + slope M``: the minimum preload is 0 where the rule's drives
    at ``M_k0 = 0`` suffice, else its root ``-m0 / slope`` (more preload must relieve the
    pressed wheel: ``slope > 0``); a rule whose drive equations do not fix the drives is
    singular.  ``which`` (n,) is the candidate that answered (-1: none), ``lines`` each
    candidate's ``(F0, dF, within)`` (:func:`_signed_rule` goes on along them)."""
    n = R.n
    x = np.full((n, 3), np.nan)
    code = np.full(n, _NO_EQ)
    slope_out = np.full(n, np.nan)
    which = np.full(n, -1)
    open_ = np.ones(n, dtype=bool)
    face = R.face()
    lines = []
    for c, (r1, r2, within) in enumerate(_rule_candidates(R, rule, direction)):
        B = np.stack([r1[:, 2:], r2[:, 2:]], axis=1)  # (n, 2, 2) in (F1, F2)
        rhs = np.stack([-np.stack([r1[:, 0], r2[:, 0]], 1), -np.stack([r1[:, 1], r2[:, 1]], 1)],
                       axis=2)  # fmt: skip
        okB, sol = _solve2(B, rhs)  # columns: F0 (at M = 0) and dF (per unit M)
        F0, dF = sol[:, :, 0], sol[:, :, 1]
        lines.append((F0, dF, within))
        m0 = face[:, 0] + np.einsum("ni,ni->n", face[:, 2:], F0)
        terms = np.abs(face[:, 2:] * dF)
        slope = face[:, 1] + np.einsum("ni,ni->n", face[:, 2:], dF)

        def okw(xc, w=within):  # equal drives: the other wheel within its limit
            return np.ones(n, bool) if w is None else _value(w, xc) >= -R.tol

        # no preload needed if the rule's drives at M_k0 = 0 suffice
        x0 = np.column_stack([np.zeros(n), F0])
        zero = open_ & okB & (m0 >= 0) & okw(x0)
        x[zero] = x0[zero]
        code[zero], which[zero] = _OK, c
        open_ &= ~zero
        # the slope against its own terms (N per N*m each): no unit or size enters
        scale = np.abs(face[:, 1]) + terms.sum(axis=1)
        solvable = okB & (np.abs(slope) > 1e-12 * scale)
        M = np.divide(-m0, slope, out=np.zeros(n), where=solvable)
        xc = np.column_stack([M, F0 + dF * M[:, None]])
        cand = open_ & solvable & okw(xc)
        bad_slope = cand & ~(slope > 0)
        code[bad_slope] = _SLOPE
        slope_out[bad_slope] = slope[bad_slope]
        good = cand & ~bad_slope
        x[good] = xc[good]
        code[good], which[good] = _OK, c
        open_ &= ~cand
    return x, code, slope_out, which, lines


def _signed_rule(R: _Rows, rule, direction):
    """``x`` (n, 3): the rule's least signed preload (and its drives) on rows that need
    none under the rule (its drives at ``M_k0 = 0`` pass every check).

    Along the answering candidate's line every check is ``a + b M >= 0`` and holds at
    M = 0, so the checks hold down to the largest root ``-a / b`` of those with
    ``b > 0`` (Eq. 10's own is its signed root), clamped to <= 0.  Where the other
    wheel's limit of "equal" (its ``within`` row) binds there, the other candidate (that
    wheel at its limit) carries on from that preload."""
    _, code, _, which, lines = _solve_rule(R, rule, direction)
    rows = [R.face(), R.drive(0), R.drive(1), R.loaded(R.i1), R.loaded(R.i2),
            R.limit(R.i1), R.limit(R.i2), R.pushed(), R.lifted(),
            R.flat(0), R.flat(1), R.flat(2)]  # fmt: skip
    n = R.n

    def lower(c: int, M_from: np.ndarray):
        """From ``M_from`` down along candidate ``c``: (least M, its within row binds)."""
        F0, dF, within = lines[c]
        rs = np.stack(rows + ([] if within is None else [within]), axis=1)
        a = rs[:, :, 0] + np.einsum("nri,ni->nr", rs[:, :, 2:], F0)
        b = rs[:, :, 1] + np.einsum("nri,ni->nr", rs[:, :, 2:], dF)
        size = np.abs(rs[:, :, 1]) + np.einsum("nri,ni->nr", np.abs(rs[:, :, 2:]), np.abs(dF))
        falls = b > 1e-12 * size  # the row falls with M (constant rows do not bind)
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.where(falls, -a / np.where(falls, b, 1.0), -np.inf)
        root = np.minimum(root, M_from[:, None])
        k = np.argmax(root, axis=1)
        M = root[np.arange(n), k]
        return M, (k == len(rows)) & (within is not None) & (M > -np.inf)

    x = np.zeros((n, 3))
    for c in range(len(lines)):
        sel = which == c
        if not sel.any():
            continue
        M, switch = lower(c, np.zeros(n))
        cc = np.full(n, c)
        if len(lines) == 2:  # "equal": on with the other wheel at its limit
            M2, _ = lower(1 - c, M)
            M, cc = np.where(switch, M2, M), np.where(switch, 1 - c, c)
        for d in range(len(lines)):
            on = sel & (cc == d)
            F0, dF, _ = lines[d]
            x[on, 0] = M[on]
            x[on, 1:] = F0[on] + dF[on] * M[on, None]
    ok = (code == _OK) & (which >= 0) & np.isfinite(x[:, 0])
    return np.where(ok[:, None], x, np.nan)


@functools.cache
def _pairs(n: int) -> np.ndarray:
    """All ``combinations(range(n), 2)`` as an (m, 2) index array."""
    return np.array(list(itertools.combinations(range(n), 2)), dtype=np.intp).reshape(-1, 2)


def _first_feasible(P, ok, rows, tol=1e-9):
    """Among candidate points ``P`` (c, t, d) (``ok`` where they exist) the first that
    satisfies every row ``rows[..., 0] + rows[..., 1:] . x >= -tol`` (c, m, 1 + d):
    ``(found (c,), index (c,))``."""
    with np.errstate(invalid="ignore"):
        # (c, t, m), written out: faster than einsum on these small axes
        slack = rows[:, None, :, 0] + P[:, :, None, 0] * rows[:, None, :, 1]
        for k in range(1, P.shape[2]):
            slack += P[:, :, None, k] * rows[:, None, :, 1 + k]
        feas = ok & (slack >= -tol).all(axis=2)
    return feas.any(axis=1), np.argmax(feas, axis=1), feas


def _vertices2(g):
    """Intersections of every pair of lines ``g[..., 0] + g[..., 1:] . y = 0`` in the
    plane (c, m, 3): ``(ok (c, t), y (c, t, 2))`` by Cramer's rule."""
    pr = _pairs(g.shape[1])
    a0, a1, a2 = g[:, pr[:, 0], 0], g[:, pr[:, 0], 1], g[:, pr[:, 0], 2]
    b0, b1, b2 = g[:, pr[:, 1], 0], g[:, pr[:, 1], 1], g[:, pr[:, 1], 2]
    det = a1 * b2 - a2 * b1
    amax = np.abs(g[:, :, 1:]).max(axis=(1, 2))[:, None]
    with np.errstate(all="ignore"):
        ok = np.isfinite(det) & (np.abs(det) > 1e-14 * np.maximum(1.0, amax**2))
        inv = 1.0 / np.where(ok, det, 1.0)
        y = np.stack([(a2 * b0 - a0 * b2) * inv, (a0 * b1 - a1 * b0) * inv], axis=-1)
    return ok, y


def _vertices3(g):
    """Intersections of every triple of planes ``g[..., 0] + g[..., 1:] . x = 0`` (c, m,
    4): ``(ok (c, t), x (c, t, 3))`` by Cramer's rule (cross products written out)."""
    tri = _triples(g.shape[1])
    A = [[g[:, tri[:, i], 1 + k] for k in range(3)] for i in range(3)]  # A[row][col]
    b = [-g[:, tri[:, i], 0] for i in range(3)]

    def cross(u, v):
        return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])

    c12, c20, c01 = cross(A[1], A[2]), cross(A[2], A[0]), cross(A[0], A[1])
    det = A[0][0] * c12[0] + A[0][1] * c12[1] + A[0][2] * c12[2]
    amax = np.abs(g[:, :, 1:]).max(axis=(1, 2))[:, None]
    with np.errstate(all="ignore"):
        ok = np.isfinite(det) & (np.abs(det) >= 1e-12 * np.maximum(1.0, amax**3))
        inv = 1.0 / np.where(ok, det, 1.0)
        x = np.stack(
            [(b[0] * c12[k] + b[1] * c20[k] + b[2] * c01[k]) * inv for k in range(3)], axis=-1
        )
    return ok, x


def _preload_bounds(fc, fs, signed, tol=0.0) -> tuple[float, float] | None:
    """The bounds ``[M_lo, M_hi]`` on the preload from the rows in it alone: the flat
    loads ``fc + fs M >= 0`` and, unless ``signed``, ``M >= 0``; None when they
    contradict each other (a constant flat load below ``-tol``, N)."""
    c0 = np.concatenate([fc, [] if signed else [0.0]])
    c1 = np.concatenate([fs, [] if signed else [1.0]])
    with np.errstate(divide="ignore", invalid="ignore"):
        bnd = -c0 / c1
    lo = max([bnd[i] for i in range(len(c0)) if c1[i] > 0], default=-math.inf)
    hi = min([bnd[i] for i in range(len(c0)) if c1[i] < 0], default=math.inf)
    if any(c1[i] == 0 and c0[i] < -tol for i in range(len(c0))) or lo > hi:
        return None
    return float(lo) + 0.0, float(hi) + 0.0  # + 0.0: no -0.0 preload


def _solve_best(R: _Rows, signed, zero_only: bool = False, chunk: int = 4096):
    """min M s.t. Eq. 10's margin >= 0, 0 <= F_i <= cA + f N_i, N >= 0, t >= 0, flat
    loads >= 0 (and M >= 0 unless signed): a 3-variable LP per row, solved exactly.

    The rows in M alone (flat loads, M >= 0) bound M to [M_lo, M_hi].  If the other rows
    admit drives at M = M_lo, that is the minimum (drives: the first feasible vertex of
    the plane problem); otherwise it is the least M among the feasible vertices of three
    of the other rows.  ``zero_only`` stops after the first step (is M_lo = 0 enough?).
    The rows are solved in ``(M / r, F_1, F_2)`` (each a force, r the wheel radius) and
    checked to ``R.tol``, so no threshold depends on the rover's units or size.
    """
    rows = [R.face()]
    for k, i in enumerate((R.i1, R.i2)):
        rows += [R.limit(i), R.drive(k), R.loaded(i)]
    rows += [R.pushed(), R.lifted()]
    # (n, 9, 4): general rows in y = (M / r, F1, F2), N each
    G = np.stack(rows, axis=1) * np.array([1.0, R.ell, 1.0, 1.0])
    n, tol = R.n, R.tol
    bounds = _preload_bounds(R.fc, R.fs, signed, tol)
    if bounds is None:
        return np.full((n, 3), np.nan), np.full(n, _NO_LP)
    lo_M = bounds[0]
    lo, hi = (b / R.ell for b in bounds)
    x = np.full((n, 3), np.nan)
    found = np.zeros(n, dtype=bool)
    for s in range(0, n, chunk):
        Gc = G[s : s + chunk]
        c = len(Gc)
        if math.isfinite(lo):  # step 1: drives at M = M_lo
            g2 = Gc[:, :, [0, 2, 3]].copy()
            g2[:, :, 0] += Gc[:, :, 1] * lo
            ok, Y = _vertices2(g2)
            has, k, _ = _first_feasible(Y, ok, g2, tol)
            sel = np.flatnonzero(has)
            x[s + sel, 0] = lo_M
            x[s + sel, 1:] = Y[sel, k[sel]]
            found[s + sel] = True
        if zero_only:
            continue
        rest = np.flatnonzero(~found[s : s + c])
        if rest.size == 0:
            continue
        Gr = Gc[rest]
        ok, X = _vertices3(Gr)  # step 2: vertices of three general rows
        slack = 1e-12 * max(
            R.W, abs(lo) if math.isfinite(lo) else 0.0, abs(hi) if math.isfinite(hi) else 0.0
        )
        ok &= (X[:, :, 0] >= lo - slack) & (X[:, :, 0] <= hi + slack)
        _, _, feas = _first_feasible(X, ok, Gr, tol)
        M = np.where(feas, X[:, :, 0], np.inf)
        k = np.argmin(M, axis=1)
        good = np.isfinite(M[np.arange(len(rest)), k])
        x[s + rest[good]] = X[np.flatnonzero(good), k[good]] * np.array([R.ell, 1.0, 1.0])
        found[s + rest[good]] = True
    return x, np.where(found, _OK, _NO_LP)


def _validate(R: _Rows, x, code, fg, cA):
    """The checks of a solution (in order; the first failure names the row's error),
    each to ``R.tol`` (:func:`_rtol` of the weight), the push above it; those of the
    generated kernels
    (derive/functions/preload.py ``_preload_checks``)."""
    q = R.c + np.einsum("nij,nj->ni", R.G, x)
    fl = R.fc + R.fs * x[:, :1]
    F1, F2, q1, q2, tol = x[:, 1], x[:, 2], q[:, R.i1], q[:, R.i2], R.tol
    failed = np.stack(
        [
            ~(fl >= -tol).all(axis=1),
            ~(F1 >= -tol), ~(q1 >= -tol), ~(F1 <= cA + fg * q1 + tol),
            ~(F2 >= -tol), ~(q2 >= -tol), ~(F2 <= cA + fg * q2 + tol),
            ~(q[:, R.j] > tol),
            ~(q[:, 3] >= -tol),
        ], axis=1,
    )  # fmt: skip
    codes = np.array(
        [_LIFT, _NEG_DRIVE, _UNLOADS, _SLIPS, _NEG_DRIVE, _UNLOADS, _SLIPS, _NOT_PRESSED, _PULLS]
    )
    first = codes[np.argmax(failed, axis=1)]
    fail = np.where((code == _OK) & failed.any(axis=1), first, code)
    return q, fl, fail


def _message(code, i, drivers, x, q, fl, slope, rule, wheel, fg, cA, tol) -> str:
    W = WHEELS
    M = float(x[i, 0])
    where = f"the preload needed (M_k0 = {1000 * M:.4g} N*mm, drive_rule={rule!r})"
    never = "under this drive rule no preload makes the step climbable"
    c = int(code[i])
    if c == _SLOPE:
        return (
            f"drive_rule={rule!r}: more preload does not relieve wheel {wheel} "
            f"(Eq. 10 margin slope {float(slope[i]):.4g} N per N*m <= 0), so no minimum "
            "preload exists"
        )
    if c == _NO_EQ:
        return (
            f"drive_rule={rule!r}: Eq. 10 cannot be made an equality by the preload "
            f"for wheel {wheel} (singular system, or the other wheel's grip fails first)"
        )
    if c == _NO_LP:
        return (
            f"drive_rule='best': no preload and drives 0 <= F_i <= T_max satisfy Eq. 10 for "
            f"wheel {wheel} with every wheel loaded"
        )
    if c == _LIFT:
        k = int(np.argmin(fl[i]))  # the least loaded wheel: the one lifted
        return (
            f"{where} lifts wheel {W[k]} off flat ground before the step "
            f"(R_{W[k]}Z = {fl[i, k]:.4g} N < 0): {never}"
        )
    # the driver that fails the check the code names most (each check's value, >= 0 ok)
    value = {
        _NEG_DRIVE: lambda k, d: float(x[i, 1 + k]),
        _UNLOADS: lambda k, d: float(q[i, d]),
        _SLIPS: lambda k, d: cA + float(fg[i]) * q[i, d] - float(x[i, 1 + k]),
    }.get(c)
    if value is not None:
        fails = [k for k in range(len(drivers)) if not value(k, drivers[k]) >= -tol]
        k = fails[0] if fails else min(range(len(drivers)), key=lambda k: value(k, drivers[k]))
        d, F = drivers[k], float(x[i, 1 + k])
        if c == _NEG_DRIVE:
            return f"{where} needs a negative drive F_{W[d]} = {F:.4g} N on the ground: {never}"
        if c == _UNLOADS:
            return (
                f"{where} unloads wheel {W[d]} in the pressed pose (N_{W[d]} = {q[i, d]:.4g} N "
                f"< 0): {never}"
            )
        lim = cA + float(fg[i]) * q[i, d]
        return (
            f"{where}: wheel {W[d]} slips first, its drive F_{W[d]} = {F:.4g} N "
            f"exceeds its grip limit {lim:.4g} N in the pressed pose (Eq. 11): {never}"
        )
    if c == _NOT_PRESSED:
        return (
            f"{where}: wheel {wheel} is not pressed against the face (push "
            f"{q[i, WHEELS.index(wheel)]:.4g} N <= 0)"
        )
    return f"{where}: the face would have to pull wheel {wheel} down ({q[i, 3]:.4g} N)"


def _solve(R: _Rows, rule, direction, fg, cA):
    """``(x, q, fl, code, slope)``: the rule's minimum preload (>= 0) on every row,
    checked; the signed answer is :func:`_finish`'s."""
    if rule == "best":
        x, code = _solve_best(R, False)
        slope = np.full(R.n, np.nan)
    else:
        x, code, slope, _, _ = _solve_rule(R, rule, direction)
    # round-off of a vertex at the bound M_k0 >= 0
    x[:, 0] = np.where(x[:, 0] < 0, 0.0, x[:, 0]) + 0.0
    q, fl, code = _validate(R, x, code, fg, cA)
    return x, q, fl, code, slope


def min_preload_batch(
    rover: Rover,
    friction,
    *,
    face_friction=None,
    drive_rule: DriveRule = asm.DRIVE_RULE,
    mass_model: MassModel = asm.MASS_MODEL,
    weight: float | None = None,
    step_height=None,
    direction: Direction | str = asm.DIRECTION,
    signed: bool = False,
    on_invalid: Literal["raise", "mask"] = "raise",
    threads: int | None = None,
) -> PreloadBatch:
    """:func:`min_preload` over N rows of friction coefficients, face frictions and step
    heights (each one value or one per row), for every drive rule.

    The first wheel against the face sits in the flat pose, so ``M_k = M_k0``; the
    step-phase engine gives its forces as an exact affine map of the preload and the
    two drives, and each row's Eq. 10 with the rule's drive equations is a 3x3 linear
    system ("best": a 3-variable linear programme), solved with the checks of
    :func:`min_preload`.  Every rule but "best" is one pass of the generated kernel
    ``min_preload_<rule>_<wheel>_<direction>`` (derive/export.py ``build_min_preload``:
    the step phase, the grip rows, the rule's solution and the checks, an error code per
    row); "best" is numpy over the step phase's affine maps.  Rows whose rule fails
    although admissible drives start the climb without preload answer 0 (rule "best",
    as :func:`min_preload`; numpy, on those rows only).

    Parameters
    ----------
    rover, drive_rule, mass_model, weight, direction, signed : as :func:`min_preload`
    friction : float, Traction or (N,) array
        Wheel-ground friction coefficient f (Eq. 9); a Traction adds its cohesion.
    face_friction : float or (N,) array, optional
        Face friction (Eq. 10), default the ground's.
    step_height : float or (N,) array, optional
        Step height (m), default ``rover.r``.
    on_invalid : "raise" (default) or "mask"
        For a row with no minimum preload: raise its ``ValueError`` (prefixed by
        ``row <i>:`` in a batch), or set ``valid`` False (see :meth:`PreloadBatch.error`).
    threads : int, optional
        Worker threads; default ``$RBTOOLS_NUM_THREADS`` or the CPU count.

    Raises
    ------
    ValueError
        for bad input (naming the row), or with ``on_invalid="raise"`` a row with no
        minimum preload.
    """
    return _min_preload_batch(
        rover, friction, face_friction, drive_rule, mass_model, weight, step_height,
        direction, signed, on_invalid, threads, kernel=drive_rule != "best",
    )  # fmt: skip


def _min_preload_batch(
    rover: Rover, friction, face_friction, drive_rule, mass_model, weight, step_height,
    direction, signed, on_invalid, threads, kernel: bool,
) -> PreloadBatch:  # fmt: skip
    """:func:`min_preload_batch`; ``kernel`` False solves a rule other than "best" in
    numpy over the step phase (:func:`min_preload_of_phase`) instead of its generated
    kernel (the two agree to round-off; tested)."""
    if drive_rule not in DRIVE_RULES:
        check_choice("drive_rule", drive_rule, DRIVE_RULES)
    d = Direction.of(direction)
    if on_invalid not in ("raise", "mask"):
        raise ValueError(f"on_invalid must be 'raise' or 'mask', got {on_invalid!r}")
    if isinstance(friction, Traction):
        tr0, fg = friction, np.array([friction.friction])
    else:
        if isinstance(friction, (int, float)) and not isinstance(friction, bool):
            as_traction(float(friction))  # the scalar API's message
        fg = column("friction", friction, "(-)")
        tr0 = None
    if face_friction is None:
        ff = fg
    elif isinstance(face_friction, (int, float)) and not isinstance(face_friction, bool):
        ff = np.array([friction_coefficient("face_friction", face_friction)])
    else:
        ff = column("face_friction", face_friction, "(-)")
    for name, a in (("friction", fg), ("face_friction", ff)):
        if ((a < 0) | (a > FRICTION_MAX)).any():
            i = int(np.flatnonzero((a < 0) | (a > FRICTION_MAX))[0])
            where = f"row {i}: " if a.size > 1 else ""
            raise ValueError(
                f"{where}{name} must be a finite coefficient >= 0 (at most "
                f"{FRICTION_MAX:g}), got {float(a[i])!r}"
            )
    wheel = d.order[0]
    if kernel and drive_rule != "best":
        asm.check_mass_model(mass_model)
        H, _ = heights_preloads(rover, step_height, 0.0)
    else:
        ph = step_phase(rover, wheel, step_height, d, mass_model, 0.0, weight, threads)
        H = ph.step_height
    wl = loads(rover, mass_model, weight)
    sizes = {fg.size, ff.size, H.size}
    n = max(sizes)
    if sizes - {1, n}:
        raise ValueError(
            "friction, face_friction and step_height must have one value or N rows each, "
            f"got sizes {sorted(sizes)}"
        )
    fg, ff = (a if a.size == n else np.full(n, a[0]) for a in (fg, ff))
    fc, fs = flat_loads_map(rover, wl)
    if kernel and drive_rule != "best":
        return _min_preload_kernel(
            rover, wheel, d, mass_model, weight, wl, fc, fs, H, fg, ff, tr0, drive_rule,
            signed, on_invalid, threads,
        )  # fmt: skip
    if on_invalid == "raise":
        ph.raise_invalid()
    if len(ph) != n:
        ph = step_phase(rover, wheel, np.full(n, ph.step_height[0]), d, mass_model,
                        0.0, weight, threads)  # fmt: skip
    return min_preload_of_phase(ph, fc, fs, fg, ff, tr0, drive_rule, signed, on_invalid)


def _min_preload_kernel(
    rover, wheel, d: Direction, mass_model, weight, wl, fc, fs, H, fg, ff, tr0, drive_rule,
    signed, on_invalid, threads,
) -> PreloadBatch:  # fmt: skip
    """A rule other than "best" in one pass of ``min_preload_<rule>_<wheel>_<dir>``."""
    n = fg.size
    cA = 0.0 if tr0 is None else tr0.cohesion * tr0.contact_area
    shared = shared_inputs(rover, wl)
    # the least signed preload of the rows that need none is _finish's (numpy)
    shared.update(cohesion=np.array([cA]), flat=np.concatenate([fc, fs]))
    rows = {"H": H.reshape(-1, 1), "friction": fg.reshape(-1, 1),
            "face_friction": ff.reshape(-1, 1)}  # fmt: skip
    if n == 1:
        rows = {k: np.ascontiguousarray(v) for k, v in rows.items()}
    out = evaluate_rows(f"min_preload_{drive_rule}_{wheel}_{d.value}", shared, rows, n, threads)
    code = out["code"].astype(np.int64)
    Hn = H if H.size == n else np.full(n, H[0])

    def sub_phase(idx: np.ndarray) -> Phase:
        """The step phase of rows ``idx`` (rows without a phase: their messages)."""
        Hs = Hn[idx]
        return step_phase(rover, wheel, float(Hs[0]) if Hs.size == 1 else Hs, d, mass_model,
                          0.0, weight, threads)  # fmt: skip

    if on_invalid == "raise" and (code == -1).any():
        i = int(np.flatnonzero(code == -1)[0])
        exc = sub_phase(np.array([i])).error(0)
        raise ValueError(f"row {i}: {exc}") if n > 1 else exc
    j = WHEELS.index(wheel)
    drivers = tuple(i for i in range(3) if i != j)

    def fallback(idx: np.ndarray):
        """``min_preload_zero_<wheel>_<dir>`` on the rows ``idx`` (``_solve_best``'s
        zero-preload case: it applies where the flat loads bound M_k0 below at 0)."""
        bounds = _preload_bounds(fc, fs, False, _rtol() * _weight(wl))
        if bounds is None or bounds[0] != 0.0:
            nan = np.full((idx.size, 4), np.nan)
            return nan[:, :3], nan, nan[:, :3], np.zeros(idx.size, dtype=bool)
        sub = {k: np.ascontiguousarray(v[idx if v.shape[0] == n else slice(None)])
               for k, v in rows.items()}  # fmt: skip
        z = evaluate_rows(f"min_preload_zero_{wheel}_{d.value}", shared, sub, idx.size, threads)
        return z["x"], z["q"], z["flat_loads"], z["ok"] == 1.0

    def phase_error(idx: np.ndarray):
        sub = sub_phase(idx)
        return lambda k: sub.error(k)

    def rows_of(idx: np.ndarray) -> _Rows:
        """The rows ``idx`` as affine forms (their step phase, numpy)."""
        return _Rows(sub_phase(idx), fg[idx], ff[idx], cA, fc, fs)

    # as _solve_rule's: the slope where it is the error, no solution where none answers
    slope = np.where(code == _SLOPE, out["slope"], np.nan)
    none = ((code == _SLOPE) | (code == _NO_EQ))[:, None]
    x, q, fl = (np.where(none, np.nan, out[k]) for k in ("x", "q", "flat_loads"))
    return _finish(
        x, q, fl, code, slope, wheel, drivers, d, wl,
        mass_model, Hn, fg, ff, tr0, cA, drive_rule, signed, on_invalid, fallback, phase_error,
        rows_of,
    )  # fmt: skip


def min_preload_of_phase(
    ph: Phase, fc, fs, fg, ff, tr0: Traction | None, drive_rule, signed, on_invalid
) -> PreloadBatch:
    """:func:`min_preload_batch` on a given first phase (``ph``, n rows, its affine
    forces in the spring moment and the drives) with the flat-ground loads
    ``fc + fs M_k0`` (N) of its three wheels before the engagement; ``fg``, ``ff`` (n,)
    the frictions, ``tr0`` the Traction given (None for plain coefficients).  The whole
    rover (:mod:`rbtools.full.step`) calls it with the pressed side's phase: numpy over
    the phase's affine maps (the generated ``min_preload_<rule>`` kernels take a half
    rover's step heights, not a given phase)."""
    check_choice("drive_rule", drive_rule, DRIVE_RULES)
    cA = 0.0 if tr0 is None else tr0.cohesion * tr0.contact_area
    R = _Rows(ph, fg, ff, cA, fc, fs)
    x, q, fl, code, slope = _solve(R, drive_rule, ph.direction, fg, cA)
    code = np.where(ph.valid, code, -1)

    def fallback(rows: np.ndarray):
        Rb = R.take(rows)
        xb, codeb = _solve_best(Rb, False, zero_only=True)
        qb, flb, codeb = _validate(Rb, xb, codeb, fg[rows], cA)
        return xb, qb, flb, (codeb == _OK) & (xb[:, 0] == 0.0)

    return _finish(
        x, q, fl, code, slope, ph.wheel, ph.drivers, ph.direction, ph.loads, ph.mass_model,
        ph.step_height, fg, ff, tr0, cA, drive_rule, signed, on_invalid, fallback,
        lambda idx: (lambda k: ph.error(int(idx[k]))), R.take,
    )  # fmt: skip


def _signed(x, q, fl, code, rule_used, drive_rule, d: Direction, fg, cA, rows_of):
    """``(x, q, fl)`` with the least signed preload (<= 0) on the rows that need none
    (``code`` ok, ``M_k0 = 0``): along the rule (:func:`_signed_rule`) where its own
    drives answered, else the "best" rule's programme without ``M_k0 >= 0``; a row whose
    signed answer fails the checks keeps 0."""
    z = np.flatnonzero((code == _OK) & (x[:, 0] == 0.0))
    if z.size == 0:
        return x, q, fl
    S = rows_of(z)
    xs = np.full((z.size, 3), np.nan)
    own = (rule_used[z] == drive_rule) if drive_rule != "best" else np.zeros(z.size, bool)
    for sel, best in ((np.flatnonzero(own), False), (np.flatnonzero(~own), True)):
        if sel.size == 0:
            continue
        if best:
            xb, cb = _solve_best(S.take(sel), True)
            xs[sel] = np.where((cb == _OK)[:, None], xb, np.nan)
        else:
            xs[sel] = _signed_rule(S.take(sel), drive_rule, d)
    with np.errstate(invalid="ignore"):
        qs, fls, cs = _validate(S, xs, np.full(z.size, _OK), fg[z], cA)
        keep = (cs == _OK) & (xs[:, 0] <= 0.0)
    x, q, fl = x.copy(), q.copy(), fl.copy()
    x[z[keep]], q[z[keep]], fl[z[keep]] = xs[keep], qs[keep], fls[keep]
    x[:, 0] += 0.0  # no -0.0 preload
    return x, q, fl


def _finish(
    x, q, fl, code, slope, wheel, drivers, d: Direction, wl, mass_model, H, fg, ff, tr0,
    cA, drive_rule, signed, on_invalid, fallback, phase_error, rows_of,
) -> PreloadBatch:  # fmt: skip
    """The batch from a rule's solution (``x = (M_k0, F_1, F_2)``, ``M_k0 >= 0``, forces
    ``q``, flat loads ``fl``, error ``code`` per row: ``_OK``, a failure, or -1 where the
    phase is not valid): the zero-preload fallback on the failed rows (``fallback(rows)``:
    the "best" rule's ``x, q, fl`` there and where it holds with no preload); with
    ``signed`` the least signed preload of the rows that need none (``rows_of(rows)``,
    their :class:`_Rows`: :func:`_signed_rule` along the rule, the "best" rule's signed
    programme where that answered); the messages (``phase_error(rows)(k)``: the error of
    the k-th of ``rows``, the rows without a phase) and the result."""
    n = code.size
    tol = _rtol() * _weight(wl)
    none = code == -1
    if none.any():
        x, q, fl = (np.where(none[:, None], np.nan, a) for a in (x, q, fl))
    rule_used = np.repeat(np.array([drive_rule], dtype=object), n)
    if drive_rule != "best" and (code > 0).any():
        # a rule whose own end point fails answers "no preload" when admissible drives on
        # the way already satisfy Eq. 10 without preload (the "best" rule)
        rows = np.flatnonzero(code > 0)
        xb, qb, flb, ok = fallback(rows)
        zero = rows[ok]
        x[zero], q[zero], fl[zero] = xb[ok], qb[ok], flb[ok]
        code[zero] = _OK
        rule_used[zero] = "best"
    if signed:
        x, q, fl = _signed(x, q, fl, code, rule_used, drive_rule, d, fg, cA, rows_of)
    bad = code != _OK
    errors = _Messages(n)
    if bad.any():
        rows = np.flatnonzero(bad)  # what the messages need, for the failed rows only
        kept = [a[rows] for a in (code, x, q, fl, slope, fg)]
        idx = np.flatnonzero(none)
        err_of = functools.cache(lambda: phase_error(idx))

        def build(k: int) -> str:
            c = kept[0]
            if c[k] == -1:
                return str(err_of()(int(np.searchsorted(idx, rows[k]))))
            return _message(c, k, drivers, *kept[1:5], drive_rule, wheel, kept[5], cA, tol)

        errors = _Messages(n, rows, build)
        if on_invalid == "raise":
            i = int(rows[0])
            raise ValueError(f"row {i}: {errors[i]}" if n > 1 else errors[i])
    preload = np.where(bad, np.nan, x[:, 0])
    drives = np.zeros((n, 3))
    drives[:, drivers[0]], drives[:, drivers[1]] = x[:, 1], x[:, 2]
    tr_a = tr0 if tr0 is not None else Traction(float(fg[0]))
    a = Assumptions(
        mass_model=mass_model, line="contact", direction=d.value,
        step_height=float(H[0]), friction=tr_a.friction,
        cohesion_force=cA, face_friction=float(ff[0]), weight=wl[0] + 3 * wl[1],
        drive_rule=drive_rule,
    )  # fmt: skip
    step_height = H if H.size == n else np.broadcast_to(H, n)
    return PreloadBatch(
        preload, ~bad, drives, q, fl, rule_used, fg, ff, step_height, a, errors,
    )  # fmt: skip


#: the preload LP's names, moved to :mod:`rbtools.step.preload_lp`, still found here for
#: ``rbtools.cli`` (until it imports them from their module) and for rbtools 0.1's
#: ``rbtools.optimise`` (an alias of this module, :mod:`rbtools.compat`), one release
_MOVED_TO_LP = frozenset(
    ("DriveSplit", "PreloadOptimum", "check_lp_options", "optimise_preload",
     "optimise_preload_of_phases")
)  # fmt: skip


def __getattr__(name: str):
    """The moved preload-LP name ``name`` from :mod:`rbtools.step.preload_lp` (PEP 562;
    that module imported on first use)."""
    if name in _MOVED_TO_LP:
        return getattr(importlib.import_module("rbtools.step.preload_lp"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
