"""Design optimisation over the generated model (issue 14): the batch evaluation of many
designs against the scalar functions, exact gradients against finite differences, the
optimiser against random search, and thread safety."""

import math
import threading

import numpy as np
import pytest

import rbtools as rb
from rbtools.design.gradient import design_gradient
from rbtools.design.optimise import optimise_design
from rbtools.design.verify import finite_differences
from rbtools.step import designs as db

PAPER = rb.Rover.paper()
LENGTHS = ("L1", "L2", "L3", "L4")


def _random_rovers(n, seed=3):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        x = np.array([PAPER.L1, PAPER.L2, PAPER.L3, PAPER.L4]) * rng.uniform(0.7, 1.3, 4)
        out.append(
            PAPER.with_(
                **dict(zip(LENGTHS, x)),
                e=float(rng.uniform(-0.005, 0.005)),
                spring_preload=float(rng.uniform(0, 0.02)),
                spring_k=float(rng.choice([0.0, 0.05])),
            )
        )
    return out


def test_batch_of_designs_equals_the_scalar_functions():
    rovers = _random_rovers(8)
    rows = db.design_rows(rovers)
    h, lim, hg = db.climbable_height_designs(rows, 0.55)
    mf, _ = db.min_friction_designs(rows, PAPER.r)
    Z, disp, valid = db.flat_loads_designs(rows)
    for i, rv in enumerate(rovers):
        ch = rb.climbable_height(rv, 0.55)
        assert h[i] == pytest.approx(ch.height, abs=1e-12) and lim[i] == ch.limited_by
        assert hg[i] == pytest.approx(ch.geometric_limit, rel=1e-12)
        try:
            want = rb.min_friction(rv).friction
        except ValueError:
            want = math.nan
        assert mf[i] == pytest.approx(want, rel=1e-9, nan_ok=True)
        ref = rb.static_reactions(rv, rb.flat_pose(rv)).vertical
        assert valid[i] and Z[i] == pytest.approx(ref, rel=1e-12)
        W3 = rv.weight / 3
        assert disp[i] == pytest.approx(max(abs(z - W3) for z in ref) / W3, rel=1e-12)


@pytest.mark.parametrize(
    "objective, variables, step",
    [
        ("climbable_height", (*LENGTHS, "gamma", "beta", "r", "e"), None),
        ("load_disparity", (*LENGTHS, "gamma", "e"), None),
        # below r: at H >= r the vertical face makes the least friction a kink in L1, L2
        ("min_friction", (*LENGTHS, "r"), 0.03),
    ],
)
def test_exact_gradients_match_central_differences_where_smooth(objective, variables, step):
    """At the paper's rover the objectives are smooth here (one-sided differences
    agree); the multipliers' derivatives agree with central differences of the numeric
    functions to 1e-6 relative."""
    value, grad = design_gradient(PAPER, objective, variables, 0.55, step_height=step)
    fd = finite_differences(PAPER, objective, variables, 0.55, step_height=step)
    if objective == "climbable_height":
        assert value == pytest.approx(rb.climbable_height(PAPER, 0.55).height, abs=1e-5)
    for name in variables:
        central, fwd, bwd = fd[name]
        scale = max(abs(central), 1e-3 * abs(value))
        assert abs(fwd - bwd) <= 1e-3 * scale, (name, fwd, bwd)  # smooth here
        assert abs(grad[name] - central) <= 1e-6 * scale, (name, grad[name], central)


def test_climbable_height_over_the_links_paper_rover():
    """The done-when problem, the optimiser's side: +-30 % on L1-L4 at f = 0.55; the
    answer is checked by rbtools.climbable_height, the non-interval feasible set is
    found and reported, and fewer than 1000 model evaluations are used."""
    res = optimise_design(PAPER, "climbable_height", LENGTHS, friction=0.55)
    ver = res.verification
    assert ver["agrees"], ver
    assert res.value == pytest.approx(ver["climbable_height"], abs=1e-8)
    # vs 0.0298 m at the start; drives "propel" (the default): 0.1155 ("brake": above 0.116)
    assert res.value > 0.115
    assert res.evaluations < 1000
    assert res.rover.L1 == pytest.approx(1.3 * PAPER.L1, rel=1e-9)
    assert any(a.startswith("L1 <=") for a in res.active_constraints)
    assert "h <= h_max (Eq. 20)" in res.active_constraints
    assert any("not an interval" in n for n in res.notes)
    for name in LENGTHS:
        lo, hi = res.bounds[name]
        assert lo == pytest.approx(0.7 * getattr(PAPER, name))
        assert lo - 1e-12 <= getattr(res.rover, name) <= hi + 1e-12
    assert len(res.gradient) == 4 and all(math.isfinite(g) for g in res.gradient)
    assert res.history and res.evaluations_detail["nlp_jac_g"] > 0


@pytest.mark.slow
def test_climbable_height_beats_2500_random_designs_with_a_tenth_of_the_evaluations():
    """Random search over the same box with ten times the optimiser's evaluations (194
    today) finds no higher climb."""
    res = optimise_design(PAPER, "climbable_height", LENGTHS, friction=0.55)
    n_random = 2500
    rng = np.random.default_rng(2024)
    x0 = np.array([getattr(PAPER, n) for n in LENGTHS])
    X = x0 * rng.uniform(0.7, 1.3, (n_random, 4))
    rows = db.design_rows(PAPER, **{n: X[:, i] for i, n in enumerate(LENGTHS)})
    h, _, _ = db.climbable_height_designs(rows, 0.55)
    assert res.value >= np.nanmax(h)
    assert res.evaluations < n_random / 10
    # the best random design, checked by the scalar function
    best = PAPER.with_(**dict(zip(LENGTHS, X[np.nanargmax(h)])))
    assert rb.climbable_height(best, 0.55).height == pytest.approx(np.nanmax(h), abs=1e-12)
    # the gradient at the optimum agrees with central differences along every variable
    # along which the objective is smooth there (at this optimum none is: it is a corner
    # where Eq. 20 and the vertical-face grip of A meet, and the value jumps)
    fd = finite_differences(res.rover, "climbable_height", LENGTHS, 0.55, rel_step=1e-5)
    for g, name in zip(res.gradient, LENGTHS):
        central, fwd, bwd = fd[name]
        if abs(fwd - bwd) <= 1e-4 * max(abs(central), 1e-3):
            assert abs(g - central) <= 1e-6 * max(abs(central), 1e-6), name


def test_min_friction_and_load_disparity_objectives_are_verified():
    mf = optimise_design(PAPER, "min_friction", LENGTHS, starts=2)
    assert mf.verification["agrees"], mf.verification
    assert mf.value <= rb.min_friction(PAPER).friction - 1e-3
    assert mf.value == pytest.approx(rb.min_friction(mf.rover).friction, abs=1e-7)
    ld = optimise_design(PAPER, "load_disparity", ("L3", "L4", "e"), starts=2)
    assert ld.verification["agrees"] and ld.value < 1e-6  # the loads can be equalised
    # epsilon constraint: the least disparity that still climbs 31 mm at f = 0.55
    eps = optimise_design(
        PAPER, "load_disparity", LENGTHS, starts=2, constraints={"min_height": 0.031}
    )
    assert eps.verification["agrees"]
    step = rb.climbable_height(eps.rover, 0.55).height
    assert step >= 0.031 - 1e-7


def test_concurrent_calls_equal_serial_ones():
    args = [("min_friction", ("L1", "L2")), ("load_disparity", ("L3", "L4"))]
    serial = [optimise_design(PAPER, o, v, starts=1).value for o, v in args]
    got = [None] * len(args)
    errors = []

    def run(i, o, v):
        try:
            got[i] = optimise_design(PAPER, o, v, starts=1).value
        except Exception as exc:  # pragma: no cover
            errors.append(exc)

    threads = [threading.Thread(target=run, args=(i, o, v)) for i, (o, v) in enumerate(args)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and got == pytest.approx(serial, rel=1e-9)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"objective": "speed"}, "objective"),
        ({"variables": ("L9",)}, "variables"),
        ({"variables": ()}, "at least one"),
        ({"bounds": {"L1": (0.1, 0.05)}}, "lower <= upper"),
        ({"bounds": {"L2": (0.05, 0.1)}, "variables": ("L1",)}, "not among"),
        ({"friction": -1.0}, "friction"),
        ({"constraints": {"wheelbase": 1}}, "constraints"),
    ],
)
def test_bad_input_is_refused(kw, match):
    with pytest.raises(ValueError, match=match):
        optimise_design(PAPER, **kw)


def test_solver_options_and_flags_are_checked_before_ipopt():
    """ipopt_options={"max_iter": "x"} was CasADi's RuntimeError; verify="abc" and
    max_rounds=nan were accepted."""
    with pytest.raises(ValueError, match="ipopt_options were refused by IPOPT"):
        optimise_design(PAPER, "min_friction", ("L1",), ipopt_options={"max_iter": "x"})
    with pytest.raises(ValueError, match="ipopt_options must be a dict"):
        optimise_design(PAPER, "min_friction", ("L1",), ipopt_options=[1])
    with pytest.raises(TypeError, match="verify must be True or False"):
        optimise_design(PAPER, "min_friction", ("L1",), verify="abc")
    with pytest.raises(ValueError, match="max_rounds must be an integer"):
        optimise_design(PAPER, "min_friction", ("L1",), max_rounds=math.nan)
