"""Robust design (issue 19, item 4): ``optimise_design(..., friction_margin=,
tolerance=)`` maximises the climbable height that holds for the friction lowered by the
margin and for every rover of the tolerance box.  The README's robust optimum is checked
at every corner of its box, at the reduced friction, by the rover's own free-drive
check (``rb.min_friction``) at 60 heights up to the guaranteed value; margin and
tolerance 0 give the nominal optimum unchanged."""

import itertools
import math

import numpy as np
import pytest

import rbtools as rb
from rbtools.design import robust
from rbtools.design.optimise import optimise_design
from rbtools.design.verify import envelope
from rbtools.step.designs import design_rows, phase_margins

PAPER = rb.Rover.paper()
LENGTHS = ("L1", "L2", "L3", "L4")
#: the README's problem ("Designing the rover")
README = dict(friction=0.55, constraints={"max_wheelbase": 0.24, "min_clearance": 0.085})
MARGIN, TOL = 0.02, 0.5e-3


def _corner_rovers(rover):
    for signs in itertools.product((-1.0, 1.0), repeat=len(LENGTHS)):
        yield rover.with_(**{v: getattr(rover, v) + s * TOL for v, s in zip(LENGTHS, signs)})


def _heights(value, r, n=60):
    hs = np.linspace(value / n, value, n)
    return np.sort(np.r_[hs, r * (1 - 1e-9), r, r * (1 + 1e-9)]) if r < value else hs


@pytest.mark.slow
def test_readme_robust_optimum_holds_at_every_corner(readme_robust):
    """Every phase can start at every height up to the guaranteed value, at every corner
    of the tolerance box, with the friction lowered by the margin: the rover's own
    least friction (rb.min_friction, the free drives of against_step) at 60 heights
    (and h = r, r (1 -+ 1e-9), where the face contact turns) is at most f - margin."""
    opt = readme_robust
    f = README["friction"] - MARGIN
    worst = -math.inf
    for corner in _corner_rovers(opt.rover):
        for h in _heights(opt.value, corner.r):
            need = rb.min_friction(corner, step_height=float(h)).friction
            worst = max(worst, need)
            assert need <= f + 1e-9, (corner, h, need)
    assert worst == pytest.approx(f, abs=1e-6)  # the guarantee is tight somewhere


@pytest.mark.slow
def test_readme_robust_optimum_is_verified_and_beats_the_nominal_one(readme_robust):
    opt = readme_robust
    ver = opt.verification
    assert ver["samples"] >= 1000 + 2**4 + 1  # the samples, every corner and the centre
    assert ver["worst"] >= opt.value - 1e-8
    assert ver["agrees"] and ver["corners"] == 16
    assert ver["friction_margin"] == MARGIN and ver["tolerance"] == dict.fromkeys(LENGTHS, TOL)
    # the phases at the worst corner and height keep at least the margin at f
    assert set(ver["phase_margins"]) == {"A", "B", "C"}
    assert all(m >= MARGIN - 1e-8 for m in ver["phase_margins"].values())
    # the nominal value: the optimal rover's own at f, at least the guaranteed one
    nominal = rb.climbable_height(opt.rover, README["friction"], tol=1e-9).height
    assert opt.nominal_value == pytest.approx(nominal, abs=1e-8)
    assert opt.nominal_value >= opt.value
    assert 0.09 < opt.value <= opt.nominal_value < 0.11
    assert opt.assumptions.friction == pytest.approx(README["friction"] - MARGIN)
    assert len(opt.gradient) == 4 and all(math.isfinite(g) for g in opt.gradient)
    # the envelope at the nominal design
    env = envelope(opt.rover)
    assert env["wheelbase"] <= 0.24 + 1e-9 and env["clearance"] >= 0.085 - 1e-9
    # the nominal optimum is a knife edge: its box's corners fall to about r
    nom = optimise_design(PAPER, "climbable_height", LENGTHS, **README)
    g, *_ = robust.guaranteed(
        nom.rover, LENGTHS, np.full(4, TOL), 0.53, 0.53, "bogie_forward", "wheels", None
    )
    assert g < 0.04 < 0.09 < opt.value


@pytest.mark.slow
def test_readme_robust_margins_by_the_batch_form(readme_robust):
    """The same check by the batch margin function: 16 corners x 203 heights, one call."""
    opt = readme_robust
    hs = _heights(opt.value, opt.rover.r)
    corners = list(_corner_rovers(opt.rover))
    rows = design_rows([c for c in corners for _ in hs])
    m = phase_margins(rows, np.tile(hs, len(corners)), "bogie_forward", 0.53)
    assert m.min() >= -1e-9


def test_zero_margin_and_tolerance_equal_the_nominal_optimum():
    a = optimise_design(PAPER, "climbable_height", LENGTHS, **README)
    b = optimise_design(
        PAPER, "climbable_height", LENGTHS, friction_margin=0.0, tolerance=0.0, **README
    )
    for name in ("value", "gradient", "rover", "active_constraints", "multipliers", "notes"):
        assert getattr(a, name) == getattr(b, name), name
    assert a.sensitivities == b.sensitivities and a.evaluations_detail == b.evaluations_detail
    assert a.nominal_value == a.value and "worst" not in a.verification


def test_margin_alone_optimises_at_the_lowered_friction():
    """A margin without a tolerance: the box is the design alone (one row), the value its
    climbable height at f - margin."""
    opt = optimise_design(
        PAPER, "climbable_height", ("L1", "L3"), friction=0.55, friction_margin=0.05, starts=1
    )
    ver = opt.verification
    assert ver["samples"] == 1 and ver["corners"] == 1
    h = rb.climbable_height(opt.rover, 0.5, tol=1e-9).height
    assert opt.value == pytest.approx(h, abs=1e-7)
    assert opt.nominal_value == pytest.approx(
        rb.climbable_height(opt.rover, 0.55, tol=1e-9).height, abs=1e-8
    )


def test_the_tolerance_box():
    half = robust.check_tolerance(1e-3, ("L1", "gamma", "spring_k", "e"))
    assert half.tolist() == [1e-3, 1e-3, 0.0, 1e-3]  # m on lengths, rad on angles
    half = robust.check_tolerance({"L2": 2e-4}, ("L1", "L2"))
    assert half.tolist() == [0.0, 2e-4]
    C = robust.corners(np.array([1.0, 0.0, 2.0]))
    assert C.shape == (4, 3) and set(map(tuple, C)) == {
        (-1, 0, -2),
        (-1, 0, 2),
        (1, 0, -2),
        (1, 0, 2),
    }
    S = robust.box_samples(np.array([1.0, 2.0]), 1000, 0)
    assert S.shape == (1000, 2) and (np.abs(S) <= [1.0, 2.0]).all()


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"friction_margin": -0.01}, "friction_margin must be finite and >= 0"),
        ({"friction_margin": 0.55}, "friction_margin must be smaller than friction"),
        ({"friction_margin": math.nan}, "friction_margin"),
        ({"friction_margin": "0.02"}, "friction_margin must be a number"),
        ({"friction_margin": 0.3, "face_friction": 0.2}, "smaller than face_friction"),
        ({"tolerance": -1e-3}, "tolerance must be a finite number >= 0"),
        ({"tolerance": math.inf}, "tolerance"),
        ({"tolerance": {"L9": 1e-3}}, "not among the variables"),
        ({"tolerance": {"L1": -1.0}}, r"tolerance\['L1'\]"),
        ({"tolerance": 1e-3, "samples": 10}, "samples must be an integer >= 1000"),
        (
            {"objective": "min_friction", "friction_margin": 0.02},
            "apply to the objective 'climbable_height'",
        ),
    ],
)
def test_bad_robust_input_is_refused(kw, match):
    kw = {"objective": "climbable_height", **kw}
    with pytest.raises(ValueError, match=match):
        optimise_design(PAPER, variables=("L1",), friction=0.55, **kw)


# -- the least preload (issue 19, item 7) ---------------------------------------------------
def test_min_preload_objective_is_the_least_preload_that_climbs_the_step():
    """Within +-2 % of the paper's L1 and L4 the least preload with which every step up
    to r can be climbed: the numeric scan agrees, the rover climbs r with it and not with
    0.99 of it, and its gradient is the finite differences'."""
    from rbtools.design.gradient import design_gradient
    from rbtools.design.verify import finite_differences

    bounds = {v: (0.98 * getattr(PAPER, v), 1.02 * getattr(PAPER, v)) for v in ("L1", "L4")}
    opt = optimise_design(PAPER, "min_preload", ("L1", "L4"), bounds, 0.55)
    ver = opt.verification
    assert ver["agrees"] and opt.value == pytest.approx(ver["least_preload"], abs=1e-8)
    assert 0.01 < opt.value < 0.0236  # N*m; the paper's rover needs 23.6 N*mm
    assert opt.rover.spring_preload == opt.value
    assert rb.climbable_height(opt.rover, 0.55, tol=1e-9).height >= PAPER.r - 1e-9
    less = opt.rover.with_(spring_preload=0.99 * opt.value)
    assert rb.climbable_height(less, 0.55, tol=1e-9).height < PAPER.r
    assert opt.assumptions.step_height == PAPER.r
    value, grad = design_gradient(opt.rover, "min_preload", ("L1", "L4"), 0.55)
    fd = finite_differences(opt.rover, "min_preload", ("L1", "L4"), 0.55)
    assert value == pytest.approx(opt.value, rel=1e-6)
    for name, g in zip(("L1", "L4"), opt.gradient):
        central, fwd, bwd = fd[name]
        assert g == pytest.approx(central, rel=1e-3) and grad[name] == pytest.approx(g, rel=1e-6)


def test_min_preload_needs_no_preload_where_the_design_can_do_without():
    opt = optimise_design(PAPER, "min_preload", ("L1",), friction=0.55, starts=1)
    assert opt.value == 0.0 and opt.verification["agrees"]
    assert rb.climbable_height(opt.rover, 0.55, tol=1e-9).height >= PAPER.r - 1e-9


def test_min_preload_refuses_the_preload_as_a_variable():
    with pytest.raises(ValueError, match="spring_preload"):
        optimise_design(PAPER, "min_preload", ("L1", "spring_preload"))


# -- the slope range (issue 19, item 7) ----------------------------------------------------
def test_slope_range_objective_keeps_every_wheel_loaded_both_ways():
    """Over the links, wheelbase at most 0.24 m: every wheel keeps its load on every
    uniform slope within +-the optimum (the posed rover on the profile, 2000 slopes), a
    wheel lifts just beyond it, and it beats the paper's rover (34.67 deg uphill)."""
    from rbtools.design.verify import envelope, slope_limits_all
    from rbtools.statics import reactions_on_slope

    lo0, hi0 = slope_limits_all(PAPER, "wheels")
    assert math.degrees(hi0) == pytest.approx(34.667, abs=1e-3)
    opt = optimise_design(PAPER, "slope_range", LENGTHS, constraints={"max_wheelbase": 0.24})
    ver = opt.verification
    assert ver["agrees"] and opt.value == pytest.approx(ver["slope_range"], abs=1e-8)
    assert opt.value > min(-lo0, hi0) + math.radians(10)
    for a in np.linspace(-opt.value, opt.value, 2000):
        assert min(reactions_on_slope(opt.rover, float(a)).vertical) > -1e-9 * PAPER.weight
    beyond = [min(reactions_on_slope(opt.rover, s * opt.value * 1.001).vertical) for s in (-1, 1)]
    assert min(beyond) < 0
    assert envelope(opt.rover)["wheelbase"] <= 0.24 + 1e-9
    assert opt.assumptions.friction is None


def test_drives_reach_the_optimiser_and_its_checks():
    """drives="brake" (wheels may brake): the README's nominal optimum of the issue,
    108.06 mm, whose phases need braking (with drives that only propel it climbs about
    r); the answer, its checks and its assumptions under the same drives."""
    opt = optimise_design(PAPER, "climbable_height", LENGTHS, drives="brake", **README)
    assert opt.value == pytest.approx(0.10806, abs=1e-5) and opt.verification["agrees"]
    assert opt.assumptions.drives == "brake"
    h = rb.climbable_height(opt.rover, 0.55, drives="brake", tol=1e-9).height
    assert opt.value == pytest.approx(h, abs=1e-8)
    assert rb.climbable_height(opt.rover, 0.55, drives="propel").height < 0.034
    with pytest.raises(ValueError, match="drives"):
        optimise_design(PAPER, variables=("L1",), drives="coast")
