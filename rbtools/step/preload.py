"""Spring preload design (paper Section 6): the minimum preload that lets the first
wheel start to climb a step, under each drive rule (:data:`DRIVE_RULES`).

The first wheel against the step sits in the flat pose (all wheels on the lower level,
``Delta psi = 0``), so the spring moment is the preload ``M_k0``, and the forces of that
phase are affine in ``M_k0`` and the drives (the step-phase engine,
:mod:`rbtools.step.phase`).  The minimum preload is therefore the root of a small linear
system, solved exactly, for N rows at once; a scalar call is one row.  The drive rules
are written once, as generated kernels (derive/functions/preload.py): the half rover's
over its step heights, and the map kernels over a given phase's affine map (the whole
rover's, :func:`min_preload_of_phase`); this module calls them and words the errors.

The preload that maximises the grip margins of a whole climb (``optimise_preload``, a
linear programme over the three phases) is :mod:`rbtools.step.preload_lp`.
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass, field, replace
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
    single,
    step_phase,
)
from rbtools.step.preload_rows import codes, flat_loads_map, message, rtol, weight_scale
from rbtools.traction import FRICTION_MAX, Traction, as_traction, friction_coefficient

DriveRule = Literal["grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best"]
DRIVE_RULES = ("grip_limit", "equal", "static_limit", "rear_only", "middle_only", "best")
#: the inputs the scalar answers take one value of (min_preload_batch takes N rows)
SINGLE = ("friction", "face_friction", "step_height")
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
    _one_row(friction, face_friction, step_height)
    b = min_preload_batch(
        rover, friction, face_friction=face_friction, drive_rule=drive_rule,
        mass_model=mass_model, weight=weight, step_height=step_height, direction=direction,
        signed=signed,
    )  # fmt: skip
    return float(b.preload[0])


def _one_row(friction, face_friction, step_height) -> None:
    """The scalar answers' inputs, one value each (:func:`min_preload_batch` takes N
    rows): ValueError naming the first that is not."""
    for name, v in zip(SINGLE, (friction, face_friction, step_height)):
        single(name, v, "min_preload_batch")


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
    _one_row(friction, face_friction, step_height)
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
    ``min_preload_<rule>_<wheel>_<direction>`` (derive/functions/preload.py
    ``build_min_preload``: the step phase, the grip rows, the rule's solution and the
    checks, an error code per row); "best" is the step phase's affine maps through
    ``min_preload_map_best_<wheel>_<direction>``.  Rows whose rule fails although
    admissible drives start the climb without preload answer 0 (rule "best", as
    :func:`min_preload`: ``min_preload_zero_<wheel>_<direction>`` on those rows only);
    with ``signed`` the rows that need none go on along the rule, or by the "best"
    rule's programme without ``M_k0 >= 0`` (the map kernels, on those rows only).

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
    p = _problem(
        rover,
        friction,
        face_friction=face_friction,
        drive_rule=drive_rule,
        mass_model=mass_model,
        weight=weight,
        step_height=step_height,
        direction=direction,
        signed=signed,
        on_invalid=on_invalid,
        threads=threads,
    )
    if drive_rule == "best":
        return _batch(_phase_source(p))
    return _batch(_HalfRover(p))


@dataclass(frozen=True)
class _Problem:
    """A minimum-preload batch: its rows and options, checked.

    ``H``, ``fg``, ``ff`` (n,) the step heights (m; one value for every row allowed),
    ground and face frictions; ``loads`` ``(W_b, W_w, e)`` (N, N, m); ``r`` (m, the
    scale of a moment); ``fc + fs M_k0`` (N) the flat-ground loads; ``tr0`` the Traction
    given (None for plain coefficients) and ``cA`` its cohesion force (N)."""

    wheel: str
    direction: Direction
    mass_model: str
    loads: tuple
    r: float
    fc: np.ndarray
    fs: np.ndarray
    H: np.ndarray
    fg: np.ndarray
    ff: np.ndarray
    tr0: Traction | None
    cA: float
    drive_rule: str
    signed: bool
    on_invalid: str
    rover: Rover | None = None
    weight: float | None = None
    threads: int | None = None

    @property
    def n(self) -> int:
        return self.fg.size

    @property
    def drivers(self) -> tuple[int, int]:
        j = WHEELS.index(self.wheel)
        return tuple(i for i in range(3) if i != j)

    @property
    def tol(self) -> float:
        """The checks' force tolerance (N): :func:`rtol` of the weight."""
        return rtol() * weight_scale(self.loads)

    def kernel(self, kind: str) -> str:
        """The name of the generated kernel ``kind`` for this wheel and direction."""
        return f"min_preload_{kind}_{self.wheel}_{self.direction.value}"

    def map_shared(self, **extra) -> dict:
        """The map kernels' shared inputs."""
        return {
            "loads": np.array(self.loads, dtype=float),
            "r": np.array([self.r]),
            "cohesion": np.array([self.cA]),
            "flat": np.concatenate([self.fc, self.fs]),
            **extra,
        }


def _frictions(friction, face_friction):
    """``(fg, ff, tr0)``: the ground and face frictions as columns, checked, and the
    Traction given (None for plain coefficients)."""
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
        bad = (a < 0) | (a > FRICTION_MAX)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            where = f"row {i}: " if a.size > 1 else ""
            raise ValueError(
                f"{where}{name} must be a finite coefficient >= 0 (at most "
                f"{FRICTION_MAX:g}), got {float(a[i])!r}"
            )
    return fg, ff, tr0


def _problem(
    rover: Rover,
    friction,
    *,
    face_friction,
    drive_rule,
    mass_model,
    weight,
    step_height,
    direction,
    signed,
    on_invalid,
    threads,
) -> _Problem:
    """:func:`min_preload_batch`'s input, checked, as a :class:`_Problem`."""
    if drive_rule not in DRIVE_RULES:
        check_choice("drive_rule", drive_rule, DRIVE_RULES)
    d = Direction.of(direction)
    if on_invalid not in ("raise", "mask"):
        raise ValueError(f"on_invalid must be 'raise' or 'mask', got {on_invalid!r}")
    signed = asm.check_flag("signed", signed)
    fg, ff, tr0 = _frictions(friction, face_friction)
    asm.check_mass_model(mass_model)
    H, _ = heights_preloads(rover, step_height, 0.0)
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
    return _Problem(
        wheel=d.order[0],
        direction=d,
        mass_model=mass_model,
        loads=wl,
        r=float(rover.r),
        fc=fc,
        fs=fs,
        H=H,
        fg=fg,
        ff=ff,
        tr0=tr0,
        cA=_cohesion(tr0),
        drive_rule=drive_rule,
        signed=signed,
        on_invalid=on_invalid,
        rover=rover,
        weight=weight,
        threads=threads,
    )


def _cohesion(tr0: Traction | None) -> float:
    """The cohesion force ``c A`` (N) of the Traction given (0 for plain coefficients)."""
    return 0.0 if tr0 is None else tr0.cohesion * tr0.contact_area


def _map_rows(ph: Phase, idx, fg, ff) -> dict:
    """The map kernels' row inputs for rows ``idx`` of ``ph`` (its affine map, zeros
    where the phase is not valid) with frictions ``fg``, ``ff`` (those rows')."""
    valid = ph.valid[idx]
    q0 = np.where(valid[:, None], ph.q0[idx], 0.0)
    J = np.where(valid[:, None, None], ph.J[idx], 0.0).transpose(0, 2, 1)  # column-major
    return {
        "q0": np.ascontiguousarray(q0),
        "J": np.ascontiguousarray(J.reshape(-1, 16)),
        "friction": np.ascontiguousarray(fg.reshape(-1, 1)),
        "face_friction": np.ascontiguousarray(ff.reshape(-1, 1)),
    }


def _rule_solution(out: dict) -> tuple:
    """``(x, q, fl, code, slope)`` of a rule kernel's output: no solution (NaN) where no
    candidate answers (codes slope and no_eq), the slope where it is the error."""
    code, K = out["code"].astype(np.int64), codes()
    slope = np.where(code == K["slope"], out["slope"], np.nan)
    none = ((code == K["slope"]) | (code == K["no_eq"]))[:, None]
    x, q, fl = (np.where(none, np.nan, out[k]) for k in ("x", "q", "flat_loads"))
    return x, q, fl, code, slope


class _Source:
    """The first phase of a :class:`_Problem`'s rows, as the kernels see it: its
    solution (:meth:`solve`), the zero-preload case of the "best" rule on some rows
    (:meth:`fallback`), the affine maps of some rows (:meth:`maps`) and the errors of
    the rows without a phase (:meth:`phase_error`)."""

    def __init__(self, p: _Problem):
        self.p = p

    def evaluate(self, name: str, shared: dict, rows: dict, n: int) -> dict:
        return evaluate_rows(name, shared, rows, n, self.p.threads)

    def maps(self, idx: np.ndarray) -> tuple[Phase, np.ndarray]:
        """A phase holding rows ``idx`` and the indices of those rows in it."""
        raise NotImplementedError

    def map_kernel(self, kind: str, idx: np.ndarray, **extra) -> dict:
        """The map kernel ``kind`` on rows ``idx`` (their phase's maps)."""
        p = self.p
        ph, k = self.maps(idx)
        rows = _map_rows(ph, k, p.fg[idx], p.ff[idx])
        return self.evaluate(p.kernel(kind), p.map_shared(**extra), rows, idx.size)


class _GivenPhase(_Source):
    """A given first phase (its affine maps): the map kernels on its rows."""

    def __init__(self, p: _Problem, ph: Phase):
        super().__init__(p)
        self.ph = ph

    def maps(self, idx):
        return self.ph, idx

    def solve(self) -> tuple:
        p, all_ = self.p, np.arange(self.p.n)
        if p.drive_rule == "best":
            out = self.map_kernel("map_best", all_, signed=np.zeros(1))
            code = out["code"].astype(np.int64)
            sol = out["x"], out["q"], out["flat_loads"], code, np.full(p.n, np.nan)
        else:
            sol = _rule_solution(self.map_kernel(f"map_{p.drive_rule}", all_))
        x, q, fl, code, slope = sol
        return x, q, fl, np.where(self.ph.valid, code, -1), slope

    def fallback(self, idx):
        z = self.map_kernel("map_zero", idx)
        return z["x"], z["q"], z["flat_loads"], z["ok"] == 1.0

    def phase_error(self, idx):
        return lambda k: self.ph.error(int(idx[k]))


class _HalfRover(_Source):
    """The half rover's step phase at the problem's step heights: the rule's kernel
    composed with the step phase (a rule other than "best")."""

    def __init__(self, p: _Problem):
        super().__init__(p)
        cA = np.array([p.cA])
        self.shared = shared_inputs(p.rover, p.loads)
        self.shared.update(cohesion=cA, flat=np.concatenate([p.fc, p.fs]))
        rows = {
            "H": p.H.reshape(-1, 1),
            "friction": p.fg.reshape(-1, 1),
            "face_friction": p.ff.reshape(-1, 1),
        }
        if p.n == 1:
            rows = {k: np.ascontiguousarray(v) for k, v in rows.items()}
        self.rows = rows
        self.Hn = p.H if p.H.size == p.n else np.full(p.n, p.H[0])

    def phase(self, idx: np.ndarray) -> Phase:
        """The step phase of rows ``idx``."""
        p, Hs = self.p, self.Hn[idx]
        return step_phase(
            p.rover,
            p.wheel,
            float(Hs[0]) if Hs.size == 1 else Hs,
            p.direction,
            p.mass_model,
            0.0,
            p.weight,
            p.threads,
        )

    def maps(self, idx):
        return self.phase(idx), np.arange(idx.size)

    def solve(self) -> tuple:
        p = self.p
        out = self.evaluate(p.kernel(p.drive_rule), self.shared, self.rows, p.n)
        sol = _rule_solution(out)
        code = sol[3]
        if p.on_invalid == "raise" and (code == -1).any():
            i = int(np.flatnonzero(code == -1)[0])
            exc = self.phase(np.array([i])).error(0)
            raise ValueError(f"row {i}: {exc}") if p.n > 1 else exc
        return sol

    def fallback(self, idx):
        p = self.p
        sub = {
            k: np.ascontiguousarray(v[idx if v.shape[0] == p.n else slice(None)])
            for k, v in self.rows.items()
        }
        z = self.evaluate(p.kernel("zero"), self.shared, sub, idx.size)
        return z["x"], z["q"], z["flat_loads"], z["ok"] == 1.0

    def phase_error(self, idx):
        sub = self.phase(idx)
        return lambda k: sub.error(k)


def _phase_source(p: _Problem) -> _GivenPhase:
    """The half rover's step phase at every row of ``p`` as a given phase (its maps)."""
    ph = step_phase(
        p.rover,
        p.wheel,
        p.H if p.H.size > 1 else float(p.H[0]),
        p.direction,
        p.mass_model,
        0.0,
        p.weight,
        p.threads,
    )
    if p.on_invalid == "raise":
        ph.raise_invalid()
    if len(ph) != p.n:
        ph = step_phase(
            p.rover,
            p.wheel,
            np.full(p.n, ph.step_height[0]),
            p.direction,
            p.mass_model,
            0.0,
            p.weight,
            p.threads,
        )
    return _GivenPhase(replace(p, H=ph.step_height), ph)


def min_preload_of_phase(
    ph: Phase, fc, fs, fg, ff, tr0: Traction | None, drive_rule, signed, on_invalid
) -> PreloadBatch:
    """:func:`min_preload_batch` on a given first phase (``ph``, n rows, its affine
    forces in the spring moment and the drives) with the flat-ground loads
    ``fc + fs M_k0`` (N) of its three wheels before the engagement; ``fg``, ``ff`` (n,)
    the frictions, ``tr0`` the Traction given (None for plain coefficients).  The whole
    rover (:mod:`rbtools.full.step`) calls it with the pressed side's phase: the generated
    ``min_preload_map_<rule>_<wheel>_<direction>`` kernels over the phase's maps."""
    check_choice("drive_rule", drive_rule, DRIVE_RULES)
    p = _Problem(
        wheel=ph.wheel,
        direction=ph.direction,
        mass_model=ph.mass_model,
        loads=ph.loads,
        r=float(ph.rover.r),
        fc=fc,
        fs=fs,
        H=ph.step_height,
        fg=fg,
        ff=ff,
        tr0=tr0,
        cA=_cohesion(tr0),
        drive_rule=drive_rule,
        signed=signed,
        on_invalid=on_invalid,
    )
    return _batch(_GivenPhase(p, ph))


def _batch(src) -> PreloadBatch:
    """The batch of a source's rows: its rule's solution (``x = (M_k0, F_1, F_2)``,
    ``M_k0 >= 0``, forces ``q``, flat loads ``fl``, error code per row: ok, a failure,
    or -1 where the phase is not valid), the zero-preload fallback on the failed rows
    (the "best" rule where it holds with no preload), with ``signed`` the least signed
    preload of the rows that need none (:func:`_signed`), the messages and the result."""
    p = src.p
    x, q, fl, code, slope = src.solve()
    none = code == -1
    if none.any():
        x, q, fl = (np.where(none[:, None], np.nan, a) for a in (x, q, fl))
    rule_used = np.repeat(np.array([p.drive_rule], dtype=object), p.n)
    if p.drive_rule != "best" and (code > 0).any():
        # a rule whose own end point fails answers "no preload" when admissible drives on
        # the way already satisfy Eq. 10 without preload (the "best" rule)
        rows = np.flatnonzero(code > 0)
        xb, qb, flb, ok = src.fallback(rows)
        zero = rows[ok]
        x[zero], q[zero], fl[zero] = xb[ok], qb[ok], flb[ok]
        code[zero] = codes()["ok"]
        rule_used[zero] = "best"
    if p.signed:
        x, q, fl = _signed(src, x, q, fl, code, rule_used)
    x[:, 0] += 0.0  # no -0.0 preload
    errors = _errors(src, code, x, q, fl, slope)
    return _result(p, x, q, fl, code, rule_used, errors)


def _signed(src, x, q, fl, code, rule_used):
    """``(x, q, fl)`` with the least signed preload (<= 0) on the rows that need none
    (``code`` ok, ``M_k0 = 0``): along the rule where its own drives answered (the
    rule's map kernel's ``x_signed``), else the "best" rule's programme without
    ``M_k0 >= 0``; a row whose signed answer fails the checks keeps 0."""
    p = src.p
    ok = codes()["ok"]
    z = np.flatnonzero((code == ok) & (x[:, 0] == 0.0))
    if z.size == 0:
        return x, q, fl
    own = (rule_used[z] == p.drive_rule) if p.drive_rule != "best" else np.zeros(z.size, bool)
    x, q, fl = x.copy(), q.copy(), fl.copy()
    for sel, best in ((own, False), (~own, True)):
        rows = z[sel]
        if rows.size == 0:
            continue
        if best:
            out = src.map_kernel("map_best", rows, signed=np.ones(1))
            xs, qs, fls = out["x"], out["q"], out["flat_loads"]
            keep = (out["code"] == ok) & (xs[:, 0] <= 0.0)
        else:
            out = src.map_kernel(f"map_{p.drive_rule}", rows)
            xs, qs, fls = out["x_signed"], out["q_signed"], out["flat_loads_signed"]
            keep = out["ok_signed"] == 1.0
        x[rows[keep]], q[rows[keep]], fl[rows[keep]] = xs[keep], qs[keep], fls[keep]
    return x, q, fl


def _errors(src, code, x, q, fl, slope) -> _Messages:
    """The messages of the failed rows (built when first asked for); with
    ``on_invalid="raise"`` the first one raised."""
    p = src.p
    bad = code != codes()["ok"]
    if not bad.any():
        return _Messages(p.n)
    rows = np.flatnonzero(bad)  # what the messages need, for the failed rows only
    kept = [a[rows] for a in (code, x, q, fl, slope, p.fg)]
    idx = np.flatnonzero(code == -1)
    err_of = functools.cache(lambda: src.phase_error(idx))

    def build(k: int) -> str:
        c = kept[0]
        if c[k] == -1:
            return str(err_of()(int(np.searchsorted(idx, rows[k]))))
        return message(c, k, p.drivers, *kept[1:5], p.drive_rule, p.wheel, kept[5], p.cA, p.tol)

    errors = _Messages(p.n, rows, build)
    if p.on_invalid == "raise":
        i = int(rows[0])
        raise ValueError(f"row {i}: {errors[i]}" if p.n > 1 else errors[i])
    return errors


def _result(p: _Problem, x, q, fl, code, rule_used, errors) -> PreloadBatch:
    """The :class:`PreloadBatch` of a solved problem."""
    bad = code != codes()["ok"]
    preload = np.where(bad, np.nan, x[:, 0])
    drives = np.zeros((p.n, 3))
    (d1, d2) = p.drivers
    drives[:, d1], drives[:, d2] = x[:, 1], x[:, 2]
    tr_a = p.tr0 if p.tr0 is not None else Traction(float(p.fg[0]))
    wl = p.loads
    a = Assumptions(
        mass_model=p.mass_model,
        line="contact",
        direction=p.direction.value,
        step_height=float(p.H[0]),
        friction=tr_a.friction,
        cohesion_force=p.cA,
        face_friction=float(p.ff[0]),
        weight=wl[0] + 3 * wl[1],
        drive_rule=p.drive_rule,
    )
    step_height = p.H if p.H.size == p.n else np.broadcast_to(p.H, p.n)
    return PreloadBatch(
        preload,
        ~bad,
        drives,
        q,
        fl,
        rule_used,
        p.fg,
        p.ff,
        step_height,
        a,
        errors,
    )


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
