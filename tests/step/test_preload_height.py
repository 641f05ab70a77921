"""rbtools.step.preload_height: the climbable height against the spring preload (issue
19, item 5): the ranges that keep the rover's own climbable height, the preload that
climbs highest, each checked against rbtools.climbable_height on its own."""

import math

import numpy as np
import pytest

import rbtools as rb
from rbtools.step.preload_height import preload_heights

PAPER = rb.Rover.paper()
#: the README's first design optimum (drives "brake": 108.06 mm at f = 0.55)
OPTIMUM = PAPER.with_(
    L1=0.08708681995371559, L2=0.0719810993327648, L3=0.1424174187964128,
    L4=0.06202723042206357,
)  # fmt: skip


@pytest.fixture(scope="module", params=[("paper", "propel"), ("optimum", "brake")])
def case(request):
    name, drives = request.param
    rover = PAPER if name == "paper" else OPTIMUM
    return rover, drives, preload_heights(rover, 0.55, drives=drives)


def _h(rover, M, drives):
    return rb.climbable_height(rover.with_(spring_preload=M), 0.55, drives=drives).height


def test_the_reference_is_the_rovers_own_climbable_height(case):
    rover, drives, p = case
    assert p.reference_preload == rover.spring_preload
    assert p.reference_height == rb.climbable_height(rover, 0.55, drives=drives).height
    assert p.assumptions.drives == drives


def test_every_range_keeps_the_height_and_its_ends_are_tight(case):
    rover, drives, p = case
    tol, eps = 1e-5, 1e-6 * rover.weight * rover.r
    assert p.keeping and p.keeps(rover.spring_preload)
    for lo, hi in p.keeping:
        for M in np.linspace(lo, hi, 7):
            assert _h(rover, M, drives) >= p.reference_height - tol
        for end, out in ((lo, lo - 3 * eps), (hi, hi + 3 * eps)):
            if 0.0 <= out < p.lift_off_preload and end not in (0.0,):
                assert _h(rover, out, drives) < p.reference_height - tol


def test_the_best_preload_climbs_highest_on_the_grid(case):
    rover, drives, p = case
    assert p.best_height >= p.heights.max()
    assert _h(rover, p.best_preload, drives) == pytest.approx(p.best_height, abs=1e-12)
    assert 0.0 <= p.best_preload < p.lift_off_preload


def test_the_grid_stops_where_a_wheel_lifts_off_flat_ground():
    p = preload_heights(PAPER, 0.55, n=5)
    assert p.preloads[-1] < p.lift_off_preload
    inside = PAPER.with_(spring_preload=p.lift_off_preload * (1 - 1e-6))
    loads = rb.static_reactions(inside, rb.flat_pose(inside))
    assert 0 < min(loads.vertical) < 1e-5 * PAPER.weight
    beyond = PAPER.with_(spring_preload=p.lift_off_preload * (1 + 1e-6))
    with pytest.raises(rb.LiftOffError):
        rb.static_reactions(beyond, rb.flat_pose(beyond))


def test_eq10s_preload_spoils_the_optimum():
    """Issue 19: min_preload (Eq. 10, phase A only) = 6.19 N*mm lowers the optimum's
    climbable height from 108.06 mm (drives "brake"): it is outside every range that
    keeps the height, which stops below 2 N*mm."""
    p = preload_heights(OPTIMUM, 0.55, drives="brake")
    M = rb.min_preload(OPTIMUM, 0.55)
    assert 1000 * M == pytest.approx(6.19, abs=0.01)
    assert not p.keeps(M)
    assert _h(OPTIMUM, M, "brake") < 0.04 < p.reference_height


@pytest.mark.parametrize(
    "kw, match",
    [({"friction": math.nan}, "friction"), ({"friction": -0.1}, "friction"),
     ({"n": 2}, "n must"), ({"drives": "coast"}, "drives")],
)  # fmt: skip
def test_bad_input_names_the_parameter(kw, match):
    args = {"friction": 0.55, **kw}
    f = args.pop("friction")
    with pytest.raises(ValueError, match=match):
        preload_heights(PAPER, f, **args)


def test_the_advice_of_rbtools_design():
    """preload_advice (printed by `rbtools design`): the ranges at f - margin, Eq. 10's
    preload at f and whether it keeps the height, JSON-ready."""
    import json

    from rbtools.step.preload_height import preload_advice

    adv = preload_advice(OPTIMUM, 0.57, friction_margin=0.02, drives="brake")
    p = preload_heights(OPTIMUM, 0.55, drives="brake", n=61)
    assert adv["friction"] == pytest.approx(0.55)
    assert adv["keeping_Nm"] == [list(r) for r in p.keeping]
    assert adv["eq10_preload_Nm"] == rb.min_preload(OPTIMUM, 0.57)
    assert adv["eq10_keeps"] == p.keeps(adv["eq10_preload_Nm"])
    json.dumps(adv, allow_nan=False)
