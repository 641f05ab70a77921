"""The MuJoCo climb of a step of a given height, and its agreement with the statics: the
dynamic check of a design (:func:`check_climb`, :func:`dynamic_agreement`).

The statics' climbable height is the highest step every phase can start at: phase A
with wheel A against the face, B with A on top and B against it, C with A and B on top.
:func:`check_climb` runs those three starts in MuJoCo (:func:`rbtools.dynamics.simulate`
with ``start`` "front", "middle", "rear") at the step's height and calls the climb a
success when each start gets its leading wheels over the step.  A start whose pose the
rover cannot take at that height (the bogie cannot span it) fails without a run.  The
model's joint stops are the rover's own (``Rover.bogie_range``, ``rocker_range``;
:func:`rbtools.dynamics.mjcf.bogie_stops`).

:func:`dynamic_agreement` runs it just below and just above the statics' height (0.95x
and 1.05x): simulation and statics agree when the rover climbs below and fails above.

Units: SI (m, N*m, s).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from rbtools.assumptions import DIRECTION
from rbtools.dynamics.mjcf import bogie_stops
from rbtools.dynamics.params import DynamicsParams
from rbtools.dynamics.simulate import STARTS, simulate, start_pose
from rbtools.rover import Rover
from rbtools.step.phase import Direction
from rbtools.traction import FRICTION_MAX

#: the fractions of the statics' height :func:`dynamic_agreement` simulates
AGREEMENT_FACTORS = (0.95, 1.05)
#: the outcome of a start whose pose the rover cannot take at the step's height
CANNOT_START = "cannot start"
#: a start run ends once the rover has not advanced for this long (s), stuck
STUCK_AFTER = 3.0


@dataclass(frozen=True)
class ClimbCheck:
    """The MuJoCo climb of one step height (:func:`check_climb`).

    Attributes
    ----------
    height : float
        Step height (m).
    climbed : bool
        Every start run got its leading wheels over the step.
    outcomes : tuple of (start, outcome)
        Per start run, in order: a :data:`rbtools.dynamics.OUTCOMES` entry, or
        "cannot start: ..." (the rover cannot take the start's pose at this height).
        With ``stop_at_failure`` the starts after the first failure are not run.
    t_climbed : tuple of float
        Per start run, the time (s) its leading wheels were up; nan if not.
    failed : str or None
        The first start that did not climb.
    friction : (static, dynamic)
    preload : float
        Spring preload of the run (N*m).
    bogie_stops : (low, high) or None
        The model's bogie stops (rad, ``psi - psi0``).
    direction : str
    wall_time : float
        Wall-clock time of the runs (s).
    """

    height: float
    climbed: bool
    outcomes: tuple[tuple[str, str], ...]
    t_climbed: tuple[float, ...]
    failed: str | None
    friction: tuple[float, float]
    preload: float
    bogie_stops: tuple[float, float] | None
    direction: str
    wall_time: float

    def summary(self) -> dict:
        """JSON-ready (mm, N*mm, deg)."""
        return {
            "height_mm": self.height * 1e3,
            "climbed": self.climbed,
            "outcomes": dict(self.outcomes),
            "t_climbed_s": [None if math.isnan(t) else t for t in self.t_climbed],
            "failed": self.failed,
            "friction": list(self.friction),
            "preload_Nmm": self.preload * 1e3,
            "bogie_stops_deg": None
            if self.bogie_stops is None
            else [math.degrees(v) for v in self.bogie_stops],
            "direction": self.direction,
            "wall_time_s": self.wall_time,
        }


def _friction_pair(friction) -> tuple[float, float]:
    """A coefficient f as (f, f) (the statics' one coefficient, static and dynamic
    alike), or a (static, dynamic) pair; checked."""
    try:
        pair = (
            (float(friction), float(friction))
            if isinstance(friction, (int, float))
            else tuple(float(v) for v in friction)
        )
    except (TypeError, ValueError) as exc:
        raise ValueError(f"friction must be f or (static, dynamic), got {friction!r}") from exc
    if isinstance(friction, bool) or len(pair) != 2:
        raise ValueError(f"friction must be f or (static, dynamic), got {friction!r}")
    mu_s, mu_d = pair
    if not (0 < mu_d <= mu_s <= FRICTION_MAX):
        raise ValueError(
            f"friction must satisfy 0 < dynamic <= static <= {FRICTION_MAX:g}, got {friction!r}"
        )
    return pair


def _check_height(name: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be a finite height > 0 (m), got {v!r}")
    return float(v)


def climb_duration(rover: Rover, height: float, p: DynamicsParams) -> float:
    """The simulated time of a start run (s): the drive delay, the speed ramp and the
    time to travel 5 r plus 3 step heights at full speed (a tall step needs the travel
    of its face)."""
    return p.drive_delay + p.speed / p.acceleration + (5.0 * rover.r + 3.0 * height) / p.speed


def check_climb(
    rover: Rover,
    height: float,
    preload: float | None = None,
    friction=0.55,
    *,
    starts: tuple[str, ...] = STARTS,
    direction: Direction | str = DIRECTION,
    params: DynamicsParams | None = None,
    stop_at_failure: bool = True,
    duration: float | None = None,
    stuck_after: float | None = STUCK_AFTER,
    loop: str | None = None,
) -> ClimbCheck:
    """Whether the rover climbs a step of ``height`` in MuJoCo, every phase.

    Parameters
    ----------
    rover : Rover
        Its geometry, masses, spring and joint stops: the model's bogie stop is the
        rover's ``bogie_range``, and a rover without one has none (the statics' model
        of it) unless ``params`` gives ``bogie_stops``.
    height : float
        Step height (m), > 0.
    preload : float, optional
        Spring preload (N*m) instead of the rover's ``spring_preload``.
    friction : float or (static, dynamic)
        One coefficient f (the statics': static and dynamic alike) or a pair.
    starts : the starts to run, in order (default "front", "middle", "rear": phases A,
        B, C with the bogie forward)
    direction : "bogie_forward" (default) or "rocker_forward"
    params : DynamicsParams, optional (its ``step_height`` is replaced by ``height``)
    stop_at_failure : skip the starts after the first that fails (default True)
    duration : simulated time per start (s); default :func:`climb_duration`
    stuck_after : end a start run once the rover has not advanced for this long (s;
        ``simulate(stop_when_stuck=)``); None runs the whole duration
    loop : the simulation loop (:func:`rbtools.dynamics.simulate`)

    Returns
    -------
    ClimbCheck
        ``.climbed`` is the answer.

    Raises
    ------
    ValueError
        On a bad argument, or when a run's MuJoCo state goes bad (naming the parameter,
        :func:`rbtools.dynamics.simulate`).
    """
    if not isinstance(rover, Rover):
        raise ValueError(f"rover must be a Rover, got {rover!r}")
    h = _check_height("height", height)
    pair = _friction_pair(friction)
    if preload is not None:
        if isinstance(preload, bool) or not isinstance(preload, (int, float)):
            raise ValueError(f"preload must be a moment in N*m or None, got {preload!r}")
        rover = rover.with_(spring_preload=float(preload))
    if not starts or any(s not in STARTS for s in starts):
        raise ValueError(f"starts must be a non-empty selection of {STARTS}, got {starts!r}")
    direction = Direction.of(direction)
    # the statics' limits: no stop where the rover has none (DynamicsParams' +-35 deg
    # fallback is for simulations of their own, not for a comparison with the statics)
    p = (params or DynamicsParams(bogie_stops=None)).with_(step_height=h)
    T = climb_duration(rover, h, p) if duration is None else duration
    outcomes: list[tuple[str, str]] = []
    t_up: list[float] = []
    failed = None
    wall0 = time.perf_counter()
    for start in starts:
        try:
            start_pose(rover, start, direction, p)
        except ValueError as exc:  # the rover cannot take the start's pose at h
            outcome, up, ok = f"{CANNOT_START}: {exc}", math.nan, False
        else:
            res = simulate(
                rover,
                start,
                pair,
                duration=T,
                params=p,
                direction=direction,
                stop_when_stuck=stuck_after,
                loop=loop,
            )
            outcome, up, ok = res.outcome, res.t_climbed, res.climbed
        outcomes.append((start, outcome))
        t_up.append(float(up))
        if not ok and failed is None:
            failed = start
            if stop_at_failure:
                break
    return ClimbCheck(
        height=h,
        climbed=failed is None,
        outcomes=tuple(outcomes),
        t_climbed=tuple(t_up),
        failed=failed,
        friction=pair,
        preload=rover.spring_preload,
        bogie_stops=bogie_stops(rover, p),
        direction=direction.value,
        wall_time=time.perf_counter() - wall0,
    )


@dataclass(frozen=True)
class DynamicAgreement:
    """The MuJoCo climb just below and just above the statics' height
    (:func:`dynamic_agreement`).

    Attributes
    ----------
    height : float
        The statics' (guaranteed) climbable height (m).
    factors : (float, float)
        The fractions of it simulated (default 0.95, 1.05).
    below, above : ClimbCheck
        The climbs at ``factors[0] * height`` and ``factors[1] * height``.
    agrees : bool
        The rover climbs below and fails above, as the statics say.
    holds : bool
        The rover climbs below: the statics' promise holds in simulation (whatever
        happens above; a climb above is the statics being conservative, e.g. at a
        friction below the simulated one).
    verdict : str
        "agree", "simulation fails below the statics' height" (the statics promise more
        than the model does) or "simulation climbs above the statics' height" (the
        statics are conservative), or both.
    friction, preload : as in :class:`ClimbCheck`
    """

    height: float
    factors: tuple[float, float]
    below: ClimbCheck
    above: ClimbCheck
    agrees: bool
    holds: bool
    verdict: str
    friction: tuple[float, float]
    preload: float

    def summary(self) -> dict:
        """JSON-ready (mm, N*mm)."""
        return {
            "height_mm": self.height * 1e3,
            "factors": list(self.factors),
            "agrees": self.agrees,
            "holds": self.holds,
            "verdict": self.verdict,
            "friction": list(self.friction),
            "preload_Nmm": self.preload * 1e3,
            "below": self.below.summary(),
            "above": self.above.summary(),
        }


def dynamic_agreement(
    rover: Rover,
    guaranteed_height: float,
    friction,
    preload: float | None = None,
    *,
    factors: tuple[float, float] = AGREEMENT_FACTORS,
    direction: Direction | str = DIRECTION,
    params: DynamicsParams | None = None,
    loop: str | None = None,
) -> DynamicAgreement:
    """The MuJoCo climb at ``factors`` (0.95x, 1.05x) of the statics' climbable height,
    and whether simulation and statics agree (a climb below, a failure above).

    Parameters
    ----------
    rover : Rover (its joint stops are the model's, :func:`check_climb`)
    guaranteed_height : float
        The statics' climbable height (m), > 0, e.g. ``optimise_design(...).value``.
    friction : float or (static, dynamic)
        The statics' coefficient f (simulated as static = dynamic = f) or a pair.
    preload : float, optional
        Spring preload (N*m), e.g. the recommended one; default the rover's.
    factors : (below, above), 0 < below < 1 < above
    direction, params, loop : as :func:`check_climb`

    Returns
    -------
    DynamicAgreement
        ``.agrees``, ``.verdict``, ``.below`` and ``.above`` (:class:`ClimbCheck`).
    """
    H = _check_height("guaranteed_height", guaranteed_height)
    try:
        lo, hi = (float(f) for f in factors)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"factors must be (below, above), got {factors!r}") from exc
    if not (0 < lo < 1 < hi and math.isfinite(hi)):
        raise ValueError(f"factors must satisfy 0 < below < 1 < above, got {factors!r}")
    kw = dict(preload=preload, friction=friction, direction=direction, params=params, loop=loop)
    below = check_climb(rover, lo * H, **kw)
    above = check_climb(rover, hi * H, **kw)
    words = []
    if not below.climbed:
        words.append("simulation fails below the statics' height")
    if above.climbed:
        words.append("simulation climbs above the statics' height")
    return DynamicAgreement(
        height=H,
        factors=(lo, hi),
        below=below,
        above=above,
        agrees=not words,
        holds=below.climbed,
        verdict="; ".join(words) or "agree",
        friction=below.friction,
        preload=below.preload,
    )
