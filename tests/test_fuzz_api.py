"""Property-based fuzzing of the library (issue 11): random rovers and terrains.

* Every public result is finite, or the call raises ``ValueError`` (never NaN passed
  off as valid, never another exception, never a numpy RuntimeWarning), also for
  rovers anywhere in :data:`rbtools.rover.LIMITS` and values just outside them.
* Invariants on sane rovers (any size from a millimetre to a hundred metres, any mass
  and gravity in the limits): the vertical reactions sum to the weight, their moment
  balances the weights', a batch row equals the scalar call.

The examples are derandomized (the same every run, so CI cannot flake); the ``slow``
variant draws ten times as many, at random.  docs/reliability.md states the counts.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.rover import LIMITS, MIN_TOTAL_MASS, h_max
from rbtools.traction import DRIVE_MAX, FRICTION_MAX

#: examples per property (the slow variant: ten times as many, not derandomized)
EXAMPLES = 200
FAST = settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
SLOW = settings(
    max_examples=10 * EXAMPLES,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)

PAPER = rb.Rover.paper()


def log_uniform(lo: float, hi: float):
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda x: 10.0**x)


@st.composite
def sane_rovers(draw):
    """A rover shaped like the paper's (each link within x0.6..1.6, angles within
    +-30 deg), of any size, mass, gravity, eccentricity and spring."""
    s = draw(log_uniform(1e-3, 1e2)) / PAPER.L1
    u = [draw(st.floats(0.6, 1.6)) for _ in range(5)]
    L1, L2, L3, L4, r = (
        getattr(PAPER, k) * s * f for k, f in zip(("L1", "L2", "L3", "L4", "r"), u)
    )
    m = draw(log_uniform(1e-3, 1e5))
    share = draw(st.floats(0.05, 0.95))
    g = draw(log_uniform(1e-2, 1e2))
    W = m * g
    span = L1 + L2
    k = min(draw(st.sampled_from([0.0, 1.0])) * draw(st.floats(0.0, 2.0)) * W * span, 1e9)
    return rb.Rover(
        L1=L1,
        L2=L2,
        L3=L3,
        L4=L4,
        r=min(r, 0.45 * span),
        gamma=math.radians(draw(st.floats(60, 120))),
        beta=math.radians(draw(st.floats(90, 150))),
        m_body=m * share,
        m_wheel=m * (1 - share) / 3,
        g=g,
        e=draw(st.floats(-0.05, 0.05)) * span,
        spring_k=k,
        spring_preload=float(np.clip(draw(st.floats(-0.1, 0.1)) * W * span, -1e9, 1e9)),
        spring_one_sided=draw(st.booleans()),
    )


@st.composite
def any_rovers(draw):
    """A rover anywhere in LIMITS (every value drawn on its own, log-uniform)."""
    kw = {}
    for name, (lo, hi, _) in LIMITS.items():
        if lo > 0:
            kw[name] = draw(log_uniform(lo, hi))
        elif lo == 0:
            kw[name] = draw(st.sampled_from([0.0, 1.0])) * draw(log_uniform(1e-9, hi))
        else:
            kw[name] = draw(st.sampled_from([-1.0, 1.0])) * draw(log_uniform(1e-9, hi))
    if kw["m_body"] + 3 * kw["m_wheel"] < MIN_TOTAL_MASS:
        kw["m_body"] = 1.0
    kw["gamma"] = draw(st.floats(1e-6, math.pi - 1e-6))
    kw["beta"] = draw(st.floats(1e-6, math.pi - 1e-6))
    return rb.Rover(**kw)


def terrain(rover: rb.Rover):
    s = rover.L1 + rover.L2
    return st.tuples(
        st.tuples(*(st.floats(-0.5 * s, 0.5 * s) for _ in range(3))),
        st.tuples(*(st.floats(-1.0, 1.0) for _ in range(3))),  # rad, within +-57 deg
    )


def finite(*values) -> bool:
    return bool(np.isfinite(np.asarray(values, dtype=float)).all())


def no_warning(fn, *args, **kwargs):
    """``fn(*args, **kwargs)`` with numpy's RuntimeWarnings turned into failures; a
    ValueError is returned (not raised) so properties can branch on it."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            return fn(*args, **kwargs)
        except ValueError as exc:
            return exc


# -- the rover itself ------------------------------------------------------------------------
@FAST
@given(
    name=st.sampled_from(sorted(LIMITS)),
    value=st.one_of(
        st.floats(allow_nan=True, allow_infinity=True),
        st.sampled_from([1e308, -1e308, 1e-320, -0.0, 0.0, 10**400]),
    ),
)
def test_any_value_gives_a_sane_rover_or_a_value_error(name, value):
    lo, hi, _ = LIMITS[name]
    try:
        rover = rb.Rover.paper(**{name: value})
    except ValueError:
        # out of range (NaN compares False), or no weight left (both masses 0)
        assert not lo <= value <= hi or (name == "m_body" and value == 0 and PAPER.m_wheel == 0)
        return
    assert lo <= value <= hi
    assert finite(rover.weight, rover.bogie_span, rover.rocker_span, *rover.geometry)


def test_the_issue_case_m_body_1e308():
    """issue 11: static_reactions gave (nan, nan, nan) with valid=True."""
    with pytest.raises(ValueError, match=r"m_body must lie in \[0, 1e\+06\] kg"):
        rb.Rover.paper(m_body=1e308)


# -- pose and static reactions ----------------------------------------------------------------
def _reaction_checks(rover, h, alpha, invariants: bool):
    pose = no_warning(rb.solve_pose, rover, h, alpha)
    event("pose refused" if isinstance(pose, ValueError) else "pose solved")
    if isinstance(pose, ValueError):
        b = no_warning(rb.reactions_batch, rover, [h], [alpha])
        assert isinstance(b, ValueError) or not b.reachable[0]
        return
    assert finite(
        pose.theta1,
        pose.theta2,
        pose.theta3,
        pose.theta4,
        pose.psi,
        *pose.A,
        *pose.B,
        *pose.C,
        *pose.D,
        *pose.E,
    )
    for line in ("contact", "centre"):
        for mm in ("wheels", "body"):
            R = no_warning(rb.static_reactions, rover, pose, mm, line, on_liftoff="report")
            if isinstance(R, ValueError):  # only the spring's missing flat pose
                assert "psi0" in str(R), R
                continue
            assert finite(*R.vertical, *R.normal, *R.tangential, R.spring_moment, R.weight)
            if not invariants:
                continue
            W = rover.weight
            assert sum(R.vertical) == pytest.approx(W, rel=1e-9)
            # moment about x = 0: the reactions' at the contacts (or centres), the
            # body-payload's at x_D - e and the wheel-motor units' at the centres
            xs = [
                getattr(pose, w)[0] + (rover.r * math.sin(a) if line == "contact" else 0.0)
                for w, a in zip("ABC", pose.alpha)
            ]
            cx = [getattr(pose, w)[0] for w in "ABC"]
            if mm == "wheels":
                Wb, Ww = rover.m_body * rover.g, rover.m_wheel * rover.g
            else:
                Wb, Ww = W, 0.0
            moment = sum(r * x for r, x in zip(R.vertical, xs))
            want = Wb * (pose.D[0] - rover.e) + Ww * sum(cx)
            scale = W * (max(map(abs, [*xs, pose.D[0]])) + rover.L1 + rover.L2)
            assert moment == pytest.approx(want, abs=1e-9 * scale)
            b = no_warning(rb.reactions_batch, rover, [h], [alpha], mm, line)
            assert not isinstance(b, ValueError), b
            assert b.reachable[0]
            np.testing.assert_allclose(b.vertical[0], R.vertical, rtol=1e-9, atol=1e-9 * W)


@FAST
@given(data=st.data())
def test_reactions_on_random_ground(data):
    rover = data.draw(sane_rovers())
    h, alpha = data.draw(terrain(rover))
    _reaction_checks(rover, h, alpha, invariants=True)


@FAST
@given(data=st.data())
def test_reactions_of_any_rover_are_finite_or_refused(data):
    rover = data.draw(any_rovers())
    h, alpha = data.draw(terrain(rover))
    _reaction_checks(rover, h, alpha, invariants=False)


@FAST
@given(data=st.data())
def test_poses_on_random_profiles(data):
    rover = data.draw(sane_rovers())
    s = rover.L1 + rover.L2
    n = data.draw(st.integers(2, 6))
    xs = sorted(data.draw(st.lists(st.floats(-3 * s, 3 * s), min_size=n, max_size=n)))
    zs = data.draw(st.lists(st.floats(-s, s), min_size=n, max_size=n))
    x = data.draw(st.floats(-2 * s, 2 * s))
    pose = no_warning(rb.pose_on_profile, rover, rb.Profile(tuple(xs), tuple(zs)), x)
    event("pose refused" if isinstance(pose, ValueError) else "pose solved")
    if isinstance(pose, ValueError):
        return
    assert finite(pose.psi, *pose.A, *pose.B, *pose.C, *pose.D, *pose.E, *pose.h, *pose.alpha)
    R = no_warning(rb.static_reactions, rover, pose, on_liftoff="report")
    assert isinstance(R, ValueError) or finite(*R.vertical)


# -- climbing a step ---------------------------------------------------------------------------
@FAST
@given(data=st.data())
def test_against_step(data):
    rover = data.draw(sane_rovers())
    wheel = data.draw(st.sampled_from("ABC"))
    direction = data.draw(st.sampled_from(["bogie_forward", "rocker_forward"]))
    H = data.draw(st.floats(0.05, 1.2)) * h_max(rover)
    W = rover.weight
    F = tuple(data.draw(st.floats(-2.0, 2.0)) * W for _ in range(3))
    f = data.draw(st.floats(0.0, 3.0))
    c = no_warning(rb.against_step, rover, wheel, F, f, step_height=H, direction=direction)
    b = no_warning(
        rb.against_step_batch,
        rover,
        wheel,
        [F],
        f,
        step_height=H,
        direction=direction,
        on_invalid="mask",
    )
    assert not isinstance(b, ValueError), b
    event("phase refused" if isinstance(c, ValueError) else "phase solved")
    if isinstance(c, ValueError):
        assert not b.valid[0]
        return
    assert finite(
        *c.vertical, *c.normal, *c.tangential, c.push, c.spring_moment, *c.margins.values()
    )
    assert b.valid[0]
    np.testing.assert_allclose(b.normal[0], c.normal, rtol=1e-9, atol=1e-9 * W)
    np.testing.assert_allclose(b.min_margin[0], c.min_margin, rtol=1e-9, atol=1e-9 * W)


@FAST
@given(data=st.data())
def test_min_preload(data):
    rover = data.draw(sane_rovers())
    f = data.draw(st.floats(0.0, 2.0))
    H = data.draw(st.floats(0.05, 1.0)) * h_max(rover)
    rule = data.draw(st.sampled_from(["grip_limit", "equal", "best"]))
    m = no_warning(rb.min_preload, rover, f, step_height=H, drive_rule=rule)
    b = no_warning(
        rb.min_preload_batch, rover, [f], step_height=H, drive_rule=rule, on_invalid="mask"
    )
    assert not isinstance(b, ValueError), b
    event("no minimum preload" if isinstance(m, ValueError) else "minimum preload")
    if isinstance(m, ValueError):
        assert not b.valid[0]
        return
    assert finite(m) and b.valid[0]
    scale = rover.weight * (rover.L1 + rover.L2)
    assert b.preload[0] == pytest.approx(m, rel=1e-7, abs=1e-9 * scale)


@FAST
@given(data=st.data())
def test_optimise_preload(data):
    rover = data.draw(sane_rovers()).with_(spring_one_sided=False)
    f = data.draw(st.floats(0.05, 2.0))
    opt = no_warning(rb.optimise_preload, rover, f, allow_infeasible=True)
    event("refused" if isinstance(opt, ValueError) else "optimum")
    if isinstance(opt, ValueError):
        return
    assert finite(opt.preload, opt.min_margin, opt.disparity, *opt.flat_loads)
    for m in opt.margins.values():
        assert finite(*m.values())


@FAST
@given(
    f=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.just(1e308)),
    F=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.just(-1e308)),
)
def test_out_of_range_friction_and_drives_are_refused(f, F):
    c = no_warning(rb.against_step, PAPER, "A", (F, 0.5, 0.5), f)
    if not (0 <= f <= FRICTION_MAX and abs(F) <= DRIVE_MAX):
        assert isinstance(c, ValueError)
    else:
        assert isinstance(c, ValueError) or finite(*c.margins.values())
    for fn in (rb.min_preload, rb.optimise_preload):
        r = no_warning(fn, PAPER, f)
        if not 0 <= f <= FRICTION_MAX:
            assert isinstance(r, ValueError)


# -- the slow variant: ten times the examples, at random ----------------------------------------
@pytest.mark.slow
@SLOW
@given(data=st.data())
def test_reactions_on_random_ground_slow(data):
    rover = data.draw(sane_rovers())
    h, alpha = data.draw(terrain(rover))
    _reaction_checks(rover, h, alpha, invariants=True)


@pytest.mark.slow
@SLOW
@given(data=st.data())
def test_any_rover_slow(data):
    rover = data.draw(any_rovers())
    h, alpha = data.draw(terrain(rover))
    _reaction_checks(rover, h, alpha, invariants=False)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"duration": 1e308}, "duration must lie in"),
        ({"duration": float("nan")}, "duration must lie in"),
        ({"friction": (1e308, 0.5)}, "friction must satisfy"),
        ({"duration": 0.05, "record_dt": 1.0}, "record_dt"),
    ],
)
def test_simulate_refuses_extreme_arguments_before_building(kw, match):
    """The library's simulate bounds its duration and friction like the CLI (issue 11:
    1e308 s ended in an OverflowError)."""
    pytest.importorskip("mujoco")
    with pytest.raises(ValueError, match=match):
        rb.simulate(rb.Rover.paper(), **kw)
