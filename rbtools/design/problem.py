"""The numbers of one design problem (:func:`rbtools.design.optimise.optimise_design`,
:func:`rbtools.design.gradient.design_gradient`): what may be optimised and constrained,
the checks of the inputs, the variables' bounds and scales, the starts.

Units: SI (m, rad, N, N*m).
"""

from __future__ import annotations

import math

import numpy as np

from rbtools.rover import LIMITS, Rover
from rbtools.statics import loads
from rbtools.step.designs import DESIGN_FIELDS
from rbtools.traction import FRICTION_MAX

#: the design variables (Rover fields that are inputs of the generated functions)
DESIGN_VARIABLES = DESIGN_FIELDS
OBJECTIVES = ("climbable_height", "min_friction", "load_disparity", "min_preload", "slope_range")
#: the objectives that are maximised (the others are minimised)
MAXIMISED = ("climbable_height", "slope_range")
#: the envelope and clearance constraints (m), on the flat-ground pose's points
ENVELOPE = ("max_wheelbase", "min_pivot_height", "max_pivot_height", "min_clearance")
CONSTRAINTS = ("max_disparity", "min_flat_load", "min_height", *ENVELOPE)

#: the relative half-width of the default bounds (+-30 % of the start)
DEFAULT_SPAN = 0.3


def default_scale(rover: Rover, name: str) -> float:
    """The scale of design field ``name`` (its size at ``rover``, or a stand-in for 0)."""
    v = abs(getattr(rover, name))
    if name in ("spring_preload", "spring_k"):
        return v or rover.weight * rover.r
    if name == "e":
        return v or rover.r
    return v


def check_bounds(rover: Rover, variables, bounds) -> dict:
    """``{variable: (lower, upper)}``: the given bounds checked, the others by default
    (:data:`DEFAULT_SPAN` of the start, within :data:`rbtools.rover.LIMITS`)."""
    out = {}
    bounds = dict(bounds or {})
    unknown = set(bounds) - set(variables)
    if unknown:
        raise ValueError(f"bounds given for {sorted(unknown)}, not among the variables")
    for name in variables:
        x0 = getattr(rover, name)
        if name in bounds:
            try:
                lo, hi = (float(b) for b in bounds[name])
            except (TypeError, ValueError):
                raise ValueError(
                    f"bounds[{name!r}] must be (lower, upper), got {bounds[name]!r}"
                ) from None
        else:
            s = DEFAULT_SPAN * (abs(x0) or default_scale(rover, name))
            lo, hi = x0 - s, x0 + s
            if name in ("gamma", "beta"):
                lo, hi = max(lo, 1e-3), min(hi, math.pi - 1e-3)
            if name in LIMITS:
                lo, hi = max(lo, LIMITS[name][0]), min(hi, LIMITS[name][1])
            if name in ("L1", "L2", "L3", "L4", "r", "spring_k"):
                lo = max(lo, 0.0 if name == "spring_k" else 1e-6)
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise ValueError(
                f"bounds[{name!r}] must be finite with lower <= upper, got ({lo!r}, {hi!r})"
            )
        out[name] = (lo, hi)
    return out


def rover_at(rover: Rover, variables, values) -> Rover:
    """``rover`` with the ``variables`` set to ``values`` (SI)."""
    return rover.with_(**{n: float(x) for n, x in zip(variables, values)})


def start_points(n: int, lo: np.ndarray, hi: np.ndarray, x0: np.ndarray, seed: int) -> np.ndarray:
    """The start and ``n - 1`` Latin-hypercube points in the box."""
    rng = np.random.default_rng(seed)
    d = lo.size
    pts = [np.clip(x0, lo, hi)]
    if n > 1:
        m = n - 1
        cut = (np.argsort(rng.random((d, m)), axis=1).T + rng.random((m, d))) / m
        pts += list(lo + cut * (hi - lo))
    return np.array(pts)


#: what a constraint's level must be: a length (m) for the envelope and ``min_height``
_LENGTH_LEVELS = (*ENVELOPE, "min_height")


def _raise_first(checks) -> None:
    """Raise ValueError with the message of the first ``(failed, message)`` of
    ``checks`` whose ``failed`` is true.  ``checks`` is consumed in order and no
    further, so a generator's later checks may rely on the earlier ones."""
    for failed, message in checks:
        if failed:
            raise ValueError(message)


def _is_real(v) -> bool:
    """``v`` is a plain int or float (a bool is not a number here)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _variable_checks(objective, variables: tuple):
    """The checks ``(failed, message)`` of the objective and the design variables."""
    bad = [v for v in variables if v not in DESIGN_VARIABLES]
    yield (
        bad or len(set(variables)) != len(variables),
        f"variables must be distinct names among {', '.join(DESIGN_VARIABLES)}, got {variables!r}",
    )
    yield not variables, "variables must name at least one design variable"
    yield (
        objective == "min_preload" and "spring_preload" in variables,
        "variables must not include spring_preload with objective 'min_preload' (the "
        "preload is the objective)",
    )


def _level_ok(c: str, v) -> bool:
    """The level ``v`` of constraint ``c`` is a finite number >= 0, and > 0 for a
    length (m)."""
    return _is_real(v) and math.isfinite(v) and v >= 0 and not (c in _LENGTH_LEVELS and v <= 0)


def _constraint_checks(cons: dict):
    """The checks ``(failed, message)`` of the constraints: known names, valid levels,
    the band of the pivot's height (m) not upside down."""
    bad = [c for c in cons if c not in CONSTRAINTS]
    yield bad, f"constraints must be among {', '.join(CONSTRAINTS)}, got {bad}"
    for c, v in cons.items():
        limit = "a positive length in m" if c in _LENGTH_LEVELS else "a number >= 0"
        yield not _level_ok(c, v), f"constraints[{c!r}] must be {limit}, got {v!r}"
    lo, hi = cons.get("min_pivot_height"), cons.get("max_pivot_height")
    yield (
        lo is not None and hi is not None and lo > hi,
        f"constraints['min_pivot_height'] = {lo!r} m is above "
        f"constraints['max_pivot_height'] = {hi!r} m",
    )


def _condition_checks(friction, face_friction, step_height):
    """The checks ``(failed, message)`` of the frictions (coefficients in ``[0,
    FRICTION_MAX]``, the face's may be None) and the step height (None or > 0 m)."""
    for name, v in (("friction", friction), ("face_friction", face_friction)):
        yield (
            not (v is None and name == "face_friction")
            and not (_is_real(v) and 0 <= v <= FRICTION_MAX),
            f"{name} must be a coefficient in [0, {FRICTION_MAX:g}], got {v!r}",
        )
    yield (
        step_height is not None
        and not (
            isinstance(step_height, (int, float)) and step_height > 0 and math.isfinite(step_height)
        ),
        f"step_height must be a positive height in m, got {step_height!r}",
    )


def check_objective(objective, variables, constraints, friction, face_friction, step_height):
    """The objective's inputs checked: ``(variables as a tuple, constraints as a dict)``,
    or ValueError naming the input."""
    if objective not in OBJECTIVES:
        raise ValueError(
            f"objective must be one of {', '.join(map(repr, OBJECTIVES))}, got {objective!r}"
        )
    variables = tuple(variables)
    _raise_first(_variable_checks(objective, variables))
    cons = dict(constraints or {})
    _raise_first(_constraint_checks(cons))
    _raise_first(_condition_checks(friction, face_friction, step_height))
    return variables, cons


def settings(rover, objective, cons, friction, face_friction, step_height, mass_model) -> dict:
    """The numbers of a problem: frictions, step height, loads, scales, constraint levels."""
    f = float(friction)
    wl = loads(rover, mass_model)[:2]
    return {
        "f": f,
        "ff": f if face_friction is None else float(face_friction),
        "H": float(rover.r if step_height is None else step_height),
        "wl": wl,
        "W": wl[0] + 3 * wl[1],
        "scales": {n: default_scale(rover, n) or 1.0 for n in DESIGN_FIELDS},
        "Ls": float(np.mean([rover.L1, rover.L2, rover.L3, rover.L4])),
        "Vs": {
            "climbable_height": rover.r,
            "min_preload": default_scale(rover, "spring_preload"),
        }.get(objective, 1.0),
        "levels": {c: float(cons.get(c, 0.0)) for c in CONSTRAINTS},
        "ckeys": tuple(sorted(cons)),
    }
