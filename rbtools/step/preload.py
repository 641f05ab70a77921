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
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from rbtools import assumptions as asm
from rbtools.assumptions import Assumptions, MassModel, check_choice
from rbtools.kernels.runtime import evaluate_rows
from rbtools.pose import WHEELS
from rbtools.rover import Rover
from rbtools.statics import loads
from rbtools.step.phase import (
    Direction,
    Phase,
    column,
    grip_margins,
    heights_preloads,
    shared_inputs,
    step_phase,
)
from rbtools.step.preload_rows import (
    NO_EQ,
    OK,
    SLOPE,
    Rows,
    flat_loads_map,
    message,
    preload_bounds,
    rtol,
    signed_rule,
    solve,
    solve_best,
    validate,
    weight_scale,
)
from rbtools.traction import FRICTION_MAX, Traction, as_traction, friction_coefficient

DriveRule = Literal["grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best"]
DRIVE_RULES = ("grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best")
#: the free drives of :attr:`PreloadSolution.phases`: only propelling, as every drive rule's
PHASE_DRIVES = "propel"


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
        """``min_preload_zero_<wheel>_<dir>`` on the rows ``idx`` (``solve_best``'s
        zero-preload case: it applies where the flat loads bound M_k0 below at 0)."""
        bounds = preload_bounds(fc, fs, False, rtol() * weight_scale(wl))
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

    def rows_of(idx: np.ndarray) -> Rows:
        """The rows ``idx`` as affine forms (their step phase, numpy)."""
        return Rows(sub_phase(idx), fg[idx], ff[idx], cA, fc, fs)

    # as solve_rule's: the slope where it is the error, no solution where none answers
    slope = np.where(code == SLOPE, out["slope"], np.nan)
    none = ((code == SLOPE) | (code == NO_EQ))[:, None]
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
    R = Rows(ph, fg, ff, cA, fc, fs)
    x, q, fl, code, slope = solve(R, drive_rule, ph.direction, fg, cA)
    code = np.where(ph.valid, code, -1)

    def fallback(rows: np.ndarray):
        Rb = R.take(rows)
        xb, codeb = solve_best(Rb, False, zero_only=True)
        qb, flb, codeb = validate(Rb, xb, codeb, fg[rows], cA)
        return xb, qb, flb, (codeb == OK) & (xb[:, 0] == 0.0)

    return _finish(
        x, q, fl, code, slope, ph.wheel, ph.drivers, ph.direction, ph.loads, ph.mass_model,
        ph.step_height, fg, ff, tr0, cA, drive_rule, signed, on_invalid, fallback,
        lambda idx: (lambda k: ph.error(int(idx[k]))), R.take,
    )  # fmt: skip


def _signed(x, q, fl, code, rule_used, drive_rule, d: Direction, fg, cA, rows_of):
    """``(x, q, fl)`` with the least signed preload (<= 0) on the rows that need none
    (``code`` ok, ``M_k0 = 0``): along the rule (:func:`signed_rule`) where its own
    drives answered, else the "best" rule's programme without ``M_k0 >= 0``; a row whose
    signed answer fails the checks keeps 0."""
    z = np.flatnonzero((code == OK) & (x[:, 0] == 0.0))
    if z.size == 0:
        return x, q, fl
    S = rows_of(z)
    xs = np.full((z.size, 3), np.nan)
    own = (rule_used[z] == drive_rule) if drive_rule != "best" else np.zeros(z.size, bool)
    for sel, best in ((np.flatnonzero(own), False), (np.flatnonzero(~own), True)):
        if sel.size == 0:
            continue
        if best:
            xb, cb = solve_best(S.take(sel), True)
            xs[sel] = np.where((cb == OK)[:, None], xb, np.nan)
        else:
            xs[sel] = signed_rule(S.take(sel), drive_rule, d)
    with np.errstate(invalid="ignore"):
        qs, fls, cs = validate(S, xs, np.full(z.size, OK), fg[z], cA)
        keep = (cs == OK) & (xs[:, 0] <= 0.0)
    x, q, fl = x.copy(), q.copy(), fl.copy()
    x[z[keep]], q[z[keep]], fl[z[keep]] = xs[keep], qs[keep], fls[keep]
    x[:, 0] += 0.0  # no -0.0 preload
    return x, q, fl


def _finish(
    x, q, fl, code, slope, wheel, drivers, d: Direction, wl, mass_model, H, fg, ff, tr0,
    cA, drive_rule, signed, on_invalid, fallback, phase_error, rows_of,
) -> PreloadBatch:  # fmt: skip
    """The batch from a rule's solution (``x = (M_k0, F_1, F_2)``, ``M_k0 >= 0``, forces
    ``q``, flat loads ``fl``, error ``code`` per row: ``OK``, a failure, or -1 where the
    phase is not valid): the zero-preload fallback on the failed rows (``fallback(rows)``:
    the "best" rule's ``x, q, fl`` there and where it holds with no preload); with
    ``signed`` the least signed preload of the rows that need none (``rows_of(rows)``,
    their :class:`Rows`: :func:`signed_rule` along the rule, the "best" rule's signed
    programme where that answered); the messages (``phase_error(rows)(k)``: the error of
    the k-th of ``rows``, the rows without a phase) and the result."""
    n = code.size
    tol = rtol() * weight_scale(wl)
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
        code[zero] = OK
        rule_used[zero] = "best"
    if signed:
        x, q, fl = _signed(x, q, fl, code, rule_used, drive_rule, d, fg, cA, rows_of)
    bad = code != OK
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
            return message(c, k, drivers, *kept[1:5], drive_rule, wheel, kept[5], cA, tol)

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
#: rbtools 0.1's ``rbtools.optimise`` (an alias of this module, :mod:`rbtools.compat`),
#: one release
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
