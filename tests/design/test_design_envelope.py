"""Envelope and clearance constraints of the design optimiser (issue 14, item 1): the
wheelbase, the height of the pivot D and the clearance of the hinges E and D, on the
points of the flat-ground pose (the generated ``pose``).  Each is active when tight, the
optimum satisfies it (checked by rbtools.flat_pose, outside the NLP), and its
multiplier is the derivative of the optimal value with respect to the limit (central
differences of re-solved optima: the envelope theorem)."""

import math

import pytest

import rbtools as rb
from rbtools.design.optimise import optimise_design
from rbtools.design.problem import ENVELOPE
from rbtools.design.verify import envelope

PAPER = rb.Rover.paper()
#: constraint -> the envelope quantity it limits, and +1 for an upper limit, -1 a lower
LIMITED = {
    "max_wheelbase": ("wheelbase", 1),
    "min_pivot_height": ("pivot_height", -1),
    "max_pivot_height": ("pivot_height", 1),
    "min_clearance": ("clearance", -1),
}


@pytest.fixture(scope="module")
def free():
    """The climbable-height optimum over L1-L4 (+-30 %) without envelope limits."""
    return optimise_design(PAPER)


def test_envelope_is_the_flat_poses_points():
    p = rb.flat_pose(PAPER)
    e = envelope(PAPER)
    assert e["wheelbase"] == p.C[0] - p.A[0] and e["pivot_height"] == p.D[1]
    assert e["clearance"] == min(p.D[1], p.E[1]) == p.E[1]  # E hangs below D
    # flat ground: the wheel centres stand r above it, the wheelbase spans both links
    assert p.A[1] == pytest.approx(PAPER.r, abs=1e-15) and p.C[1] == pytest.approx(PAPER.r)
    assert PAPER.bogie_span < e["wheelbase"] < PAPER.bogie_span + PAPER.rocker_span


@pytest.mark.parametrize("name", ENVELOPE)
def test_a_tight_limit_is_active_satisfied_and_priced(free, name):
    quantity, side = LIMITED[name]
    level = envelope(free.rover)[quantity] * (1 - 0.05 * side)  # 5 % tighter than free
    opt = optimise_design(PAPER, constraints={name: level})
    rows = [a for a in opt.active_constraints if a.startswith("flat:") and a.endswith(name)]
    assert rows, opt.active_constraints
    got = envelope(opt.rover)[quantity]
    assert side * (got - level) <= 1e-9  # satisfied (to IPOPT's tolerance) ...
    assert got == pytest.approx(level, abs=1e-9)  # ... and binding
    assert opt.value <= free.value + 1e-9  # a limit never helps
    assert opt.verification["agrees"], opt.notes
    assert all(opt.multipliers[r] > 0 for r in rows)  # relaxing it helps
    # d height / d limit: > 0 for an upper limit, < 0 for a lower one
    sens = opt.sensitivities[name]
    assert side * sens > 0
    # ... and it is the derivative of the optimal value (re-solved at level +- dl)
    dl = 1e-5
    up = optimise_design(PAPER, constraints={name: level + dl}).value
    down = optimise_design(PAPER, constraints={name: level - dl}).value
    assert sens == pytest.approx((up - down) / (2 * dl), rel=1e-4)


def test_a_slack_limit_changes_nothing(free):
    opt = optimise_design(PAPER, constraints={"max_wheelbase": 1.0, "min_clearance": 1e-3})
    assert not [a for a in opt.active_constraints if "wheelbase" in a or "clearance" in a]
    assert opt.value == pytest.approx(free.value, rel=1e-9)
    assert abs(opt.sensitivities["max_wheelbase"]) < 1e-9  # IPOPT's interior-point residue
    assert abs(opt.sensitivities["min_clearance"]) < 1e-9


def test_envelope_limits_with_the_disparity_objective():
    """The load disparity minimised inside a small wheelbase and a clearance floor."""
    e0 = envelope(PAPER)
    cons = {"max_wheelbase": 0.95 * e0["wheelbase"], "min_clearance": 1.05 * e0["clearance"]}
    opt = optimise_design(PAPER, "load_disparity", constraints=cons)
    e = envelope(opt.rover)
    assert e["wheelbase"] <= cons["max_wheelbase"] + 1e-9
    assert e["clearance"] >= cons["min_clearance"] - 1e-9
    assert opt.value == pytest.approx(opt.verification["disparity"], abs=1e-8)


@pytest.mark.parametrize(
    "constraints, match",
    [
        ({"max_wheelbase": -0.1}, "max_wheelbase"),
        ({"min_clearance": 0.0}, "min_clearance"),
        ({"max_pivot_height": math.nan}, "max_pivot_height"),
        ({"min_pivot_height": 0.12, "max_pivot_height": 0.1}, "min_pivot_height"),
        ({"max_track": 0.1}, "constraints must be among"),
    ],
)
def test_bad_limits_are_refused(constraints, match):
    with pytest.raises(ValueError, match=match):
        optimise_design(PAPER, constraints=constraints)


@pytest.mark.parametrize(
    "objective, constraints",
    [
        ("climbable_height", {"max_disparity": 0.05}),
        ("load_disparity", {"min_height": 0.1}),
    ],
)
def test_with_active_constraints_the_gradient_is_the_objectives(objective, constraints):
    """The gradient is d objective / d variable (central differences of the numeric
    objective, where it is smooth), not the Lagrangian's (which vanishes at an optimum
    inside the bounds); the constraint's entry in ``sensitivities`` is d optimum / d
    level (central differences of re-solved optima)."""
    from rbtools.design.verify import finite_differences

    variables = ("L1", "L3")
    opt = optimise_design(PAPER, objective, variables, starts=1, constraints=constraints)
    ((name, level),) = constraints.items()
    assert any(a.endswith(name) or name in a for a in opt.active_constraints)
    fd = finite_differences(opt.rover, objective, variables, 0.55, rel_step=1e-6)
    for v, g in zip(variables, opt.gradient):
        central, fwd, bwd = fd[v]
        assert abs(fwd - bwd) <= 1e-3 * abs(central)  # smooth along v here
        assert g == pytest.approx(central, rel=1e-5), v
    dl = 1e-5 * level
    up = optimise_design(
        PAPER, objective, variables, starts=1, constraints={name: level + dl}
    ).value
    down = optimise_design(
        PAPER, objective, variables, starts=1, constraints={name: level - dl}
    ).value
    assert opt.sensitivities[name] == pytest.approx((up - down) / (2 * dl), rel=1e-4)
