"""Properties of the minimum preload (issue 19, item 5): it never rises when friction
rises; lengths x s and masses x s^3 give preloads x s^4; the answer passes the rover's own
check (``against_step`` with the answer's drives) and 0.99 x a positive answer fails it;
``signed=True`` agrees with the unsigned answer where that is positive and gives the least
(<= 0) preload where it is 0; ``min_preload_solution(...).phases`` names every phase."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.rover import h_max
from rbtools.step.preload import DRIVE_RULES, min_preload_batch

PAPER = rb.Rover.paper()
FAST = settings(max_examples=60, deadline=None)
FRICTIONS = np.linspace(0.15, 1.5, 28)
DIRECTIONS = ("bogie_forward", "rocker_forward")
MASS_MODELS = ("wheels", "body")


@st.composite
def rovers(draw):
    """A rover shaped like the paper's (each link within x0.6..1.6, its angles within
    +-30 deg) of any size (x0.01..100), mass, gravity, eccentricity and spring (the
    first phase is the flat pose: the spring's moment there is the preload alone)."""
    s = math.exp(draw(st.floats(math.log(0.01), math.log(100.0))))
    u = [draw(st.floats(0.6, 1.6)) for _ in range(5)]
    L1, L2, L3, L4, r = (
        getattr(PAPER, k) * s * f for k, f in zip(("L1", "L2", "L3", "L4", "r"), u)
    )
    m = math.exp(draw(st.floats(math.log(1e-3), math.log(1e2))))
    share = draw(st.floats(0.05, 0.95))
    return PAPER.with_(
        L1=L1, L2=L2, L3=L3, L4=L4, r=min(r, 0.45 * (L1 + L2)),
        gamma=PAPER.gamma + math.radians(draw(st.floats(-30, 30))),
        beta=PAPER.beta + math.radians(draw(st.floats(-30, 30))),
        m_body=m * share, m_wheel=m * (1 - share) / 3,
        g=math.exp(draw(st.floats(math.log(0.1), math.log(100.0)))),
        e=draw(st.floats(-0.05, 0.05)) * (L1 + L2),
        spring_k=draw(st.sampled_from([0.0, 1.0])) * m * 9.81 * (L1 + L2),
        spring_one_sided=draw(st.booleans()),
    )  # fmt: skip


def scaled(rover: rb.Rover, s: float, mass: float | None = None) -> rb.Rover:
    """Lengths x s, masses x ``mass`` (default s^3), the spring's moments with them."""
    m = s**3 if mass is None else mass
    return rover.with_(
        L1=rover.L1 * s, L2=rover.L2 * s, L3=rover.L3 * s, L4=rover.L4 * s, r=rover.r * s,
        e=rover.e * s, m_body=rover.m_body * m, m_wheel=rover.m_wheel * m,
        spring_k=rover.spring_k * s * m, spring_preload=rover.spring_preload * s * m,
    )  # fmt: skip


def heights(draw, rover) -> float:
    return draw(st.floats(0.03, 0.95)) * h_max(rover)


def min_margin(rover, sol, preload: float, f: float) -> float:
    """The smallest margin (N) of ``against_step`` with the answer's drives at ``preload``
    (a linear spring: the preload is the moment, of either sign)."""
    c = rb.against_step(
        rover.with_(spring_preload=preload, spring_one_sided=False), sol.wheel, sol.drives, f,
        mass_model=sol.mass_model, step_height=sol.step_height, direction=sol.direction,
    )  # fmt: skip
    return min(c.margins.values())


def _rises(P: np.ndarray, tol: float) -> np.ndarray:
    """Where a preload (inf: no answer) exceeds the least at a lower friction (last axis)."""
    low = np.minimum.accumulate(P, axis=-1)
    return np.isfinite(P[..., 1:]) & (P[..., 1:] > low[..., :-1] + tol)


@FAST
@given(data=st.data())
def test_the_best_preload_never_rises_when_friction_rises(data):
    """Over a friction grid, "best" (any admissible drives: a feasible set that only grows
    with f) answers at every friction above one it answers, and never more; every rule's
    own answer is at least the "best" one."""
    rover = data.draw(rovers())
    H = heights(data.draw, rover)
    kw = dict(step_height=H, direction=data.draw(st.sampled_from(DIRECTIONS)),
              mass_model=data.draw(st.sampled_from(MASS_MODELS)), on_invalid="mask")  # fmt: skip
    tol = 1e-9 * rover.weight * rover.r
    best = min_preload_batch(rover, FRICTIONS, drive_rule="best", **kw)
    P = np.where(best.valid, best.preload, np.inf)
    assert not _rises(P, tol).any(), P
    if best.valid.any():
        assert best.valid[np.argmax(best.valid) :].all(), P
    for rule in DRIVE_RULES[:-1]:
        b = min_preload_batch(rover, FRICTIONS, drive_rule=rule, **kw)
        assert best.valid[b.valid].all()
        assert (best.preload[b.valid] <= b.preload[b.valid] + tol).all(), rule


def test_every_rule_never_rises_when_friction_rises_for_the_paper_rover():
    """Every drive rule, both directions, over step heights up to 0.97 h_max and f in
    [0.15, 1.5]: where the rule answers itself at two frictions, the higher needs no more
    (a rule's own drives change with f, so this is measured, not guaranteed: a rule may
    refuse at the higher friction, or answer the "best" rule's 0, ``rule_used``)."""
    H = np.linspace(0.002, 0.97 * h_max(PAPER), 20)
    Hh, Ff = np.meshgrid(H, FRICTIONS, indexing="ij")
    tol = 1e-9 * PAPER.weight * PAPER.r
    for d in DIRECTIONS:
        for rule in DRIVE_RULES:
            b = min_preload_batch(PAPER, Ff.ravel(), step_height=Hh.ravel(), drive_rule=rule,
                                  direction=d, on_invalid="mask")  # fmt: skip
            own = b.valid & (b.rule_used == rule)
            P = np.where(own, b.preload, np.inf).reshape(Hh.shape)
            assert not _rises(P, tol).any(), (d, rule)


def test_the_reproducer_of_issue_19_is_monotone():
    """min_preload(paper, f, step_height=5 mm) = 0 for f = 0.6, 0.65, 0.7 (it raised "the
    face would have to pull wheel A down" above 0.6), with every rule."""
    for rule in DRIVE_RULES:
        for f in (0.6, 0.65, 0.7, 1.0):
            assert rb.min_preload(PAPER, f, step_height=0.005, drive_rule=rule) == 0.0


@FAST
@given(data=st.data())
def test_lengths_x_s_and_masses_x_s3_give_preloads_x_s4(data):
    rover = data.draw(rovers())
    s = math.exp(data.draw(st.floats(math.log(0.05), math.log(20.0))))
    H = heights(data.draw, rover)
    d = data.draw(st.sampled_from(DIRECTIONS))
    rule = data.draw(st.sampled_from(DRIVE_RULES))
    m = (rover.m_body + 3 * rover.m_wheel) * s**3
    assume(1e-6 <= m and max(rover.m_body, rover.m_wheel) * s**3 <= 1e6 and s * rover.L1 >= 1e-6)
    big = scaled(rover, s)
    kw = dict(drive_rule=rule, direction=d, on_invalid="mask")
    b0 = min_preload_batch(rover, FRICTIONS, step_height=H, **kw)
    b1 = min_preload_batch(big, FRICTIONS, step_height=H * s, **kw)
    assert (b0.valid == b1.valid).all()
    ok = b0.valid
    np.testing.assert_allclose(b1.preload[ok] / s**4, b0.preload[ok], rtol=1e-9, atol=0)
    assert (b1.rule_used == b0.rule_used).all()


@pytest.mark.parametrize("weight", [1.2e8, 4e-8])
def test_the_tolerances_are_relative_to_the_rover(weight):
    """A 1.2e8 N rover's "best" answer is no larger than any rule's (the 1e-9 N tolerance
    made it larger than rear_only's), and a 4e-8 N rover's answers pass against_step
    (1e-9 N let them through infeasible): masses and gravity scaled, the preload with
    them."""
    g = 1e3 if weight > 1 else 1e-4
    rover = scaled(PAPER, 1.0, weight / (PAPER.weight / PAPER.g * g)).with_(g=g)
    assert rover.weight == pytest.approx(weight)
    H = np.repeat(np.linspace(0.05, 0.95, 7) * h_max(rover), 6)
    F = np.tile(np.linspace(0.3, 1.2, 6), 7)
    best = min_preload_batch(rover, F, step_height=H, drive_rule="best", on_invalid="mask")
    ref = min_preload_batch(PAPER, F, step_height=H, drive_rule="best", on_invalid="mask")
    assert (best.valid == ref.valid).all()
    s = weight / PAPER.weight
    np.testing.assert_allclose(best.preload[best.valid] / s, ref.preload[ref.valid], rtol=1e-9)
    for rule in DRIVE_RULES[:-1]:
        b = min_preload_batch(rover, F, step_height=H, drive_rule=rule, on_invalid="mask")
        assert best.valid[b.valid].all()
        assert (best.preload[b.valid] <= b.preload[b.valid] * (1 + 1e-12)).all(), rule
    for i in range(0, H.size, 5):
        sol = rb.min_preload_solution(rover, float(F[i]), step_height=float(H[i]))
        assert min_margin(rover, sol, sol.preload, float(F[i])) >= -1e-9 * rover.weight


@settings(max_examples=150, deadline=None)
@given(data=st.data())
def test_the_answer_passes_against_step_and_099_of_it_fails(data):
    rover = data.draw(rovers())
    H = heights(data.draw, rover)
    f = data.draw(st.floats(0.2, 1.2))
    kw = dict(
        drive_rule=data.draw(st.sampled_from(DRIVE_RULES)),
        direction=data.draw(st.sampled_from(DIRECTIONS)),
        mass_model=data.draw(st.sampled_from(MASS_MODELS)),
        step_height=H,
    )
    try:
        sol = rb.min_preload_solution(rover, f, **kw)
    except ValueError:
        return
    W = rover.weight
    assert min_margin(rover, sol, sol.preload, f) >= -1e-9 * W
    if sol.preload > 1e-6 * W * rover.r:
        assert min_margin(rover, sol, 0.99 * sol.preload, f) < 0
    signed = rb.min_preload_solution(rover, f, signed=True, **kw)
    assert min_margin(rover, signed, signed.preload, f) >= -1e-9 * W
    if sol.preload > 0:
        assert signed.preload == sol.preload and signed.drives == sol.drives
    else:
        assert signed.preload <= 0.0


@FAST
@given(data=st.data())
def test_signed_agrees_with_unsigned_where_positive_and_answers_where_zero(data):
    rover = data.draw(rovers())
    H = heights(data.draw, rover)
    kw = dict(
        step_height=H, drive_rule=data.draw(st.sampled_from(DRIVE_RULES)),
        direction=data.draw(st.sampled_from(DIRECTIONS)),
        mass_model=data.draw(st.sampled_from(MASS_MODELS)), on_invalid="mask",
    )  # fmt: skip
    u = min_preload_batch(rover, FRICTIONS, **kw)
    s = min_preload_batch(rover, FRICTIONS, signed=True, **kw)
    assert (s.valid == u.valid).all()
    pos = u.valid & (u.preload > 0)
    assert (s.preload[pos] == u.preload[pos]).all()
    zero = u.valid & (u.preload == 0)
    assert (s.preload[zero] <= 0).all()


def test_phases_name_every_phase():
    """The API contract: .phases maps "A pressed", "B pressed", "C pressed" (the keys of
    min_friction) to whether that phase starts with the preload, and the climbable
    heights with and without it; at 33 mm the grip-limit preload spoils phase B."""
    sol = rb.min_preload_solution(PAPER, 0.5, step_height=0.033)
    keys = set(rb.min_friction(PAPER, 0.033).phases)
    assert set(sol.phases) == keys == {"A pressed", "B pressed", "C pressed"}
    assert sol.phases["A pressed"] and not sol.phases["B pressed"] and sol.phases["C pressed"]
    spring = PAPER.with_(spring_preload=sol.preload)
    need = rb.min_friction(spring, 0.033, drives="propel").phases
    assert {k: v <= 0.5 * (1 + 1e-9) for k, v in need.items()} == sol.phases
    h = rb.climbable_height(spring, 0.5, drives="propel").height
    assert sol.climbable_height_with_preload == h
    assert sol.climbable_height_without == rb.climbable_height(PAPER, 0.5, drives="propel").height
    assert sol.keeps_climbable_height == (h >= sol.climbable_height_without - 2e-5)
    assert not sol.keeps_climbable_height
    # rocker forward: the phases in the order C, B, A
    sol = rb.min_preload_solution(PAPER, 0.6, direction="rocker_forward")
    assert list(sol.phases) == ["C pressed", "B pressed", "A pressed"]
