"""The climbable height from the structure of the problem (issue 19, item 1) and the
drive modes (item 3): no failing window is missed, every feasible interval is found,
the scalar and batch forms are one code, and ``drives`` is an explicit assumption."""

import dataclasses
import math

import numpy as np
import pytest

import rbtools as rb
from rbtools import assumptions as asm
from rbtools.step import designs as db
from rbtools.step.limits import climbable_height, min_friction, traction_distribution

PAPER = rb.Rover.paper()
LENGTHS = ("L1", "L2", "L3", "L4")
TOL = 1e-5


@pytest.fixture(scope="module")
def optimum():
    """The README's first design example's optimum (drives "brake"), written once from

    ``rb.optimise_design(rb.Rover.paper(), "climbable_height", ("L1", "L2", "L3", "L4"),
    friction=0.55, drives="brake", constraints={"max_wheelbase": 0.24, "min_clearance":
    0.085}).rover``

    (0.10806 m; every other field the paper's; checked by the slow test below)."""
    return PAPER.with_(
        L1=0.08708681995371559,
        L2=0.0719810993327648,
        L3=0.1424174187964128,
        L4=0.06202723042206357,
    )


def _scan(rover, f, drives, n, direction=asm.DIRECTION):
    """``n`` heights evenly up to Eq. 20's limit and whether every phase can start
    there: the sign of the margin function (rbtools.step.designs.phase_failures)."""
    rows = db.design_rows(rover)
    hg = float(rows.h_max()[0])
    hs = np.linspace(hg / n, hg * (1 - 1e-9), n)
    code = db.phase_failures(rows.take(np.zeros(n, dtype=int)), hs, direction, f, f,
                             drives=drives)  # fmt: skip
    return hs, code == 0


def _agrees_with_scan(c, hs, ok, tol=TOL):
    """The scan's first infeasible height is not below ``c.height - tol``, the height
    is not below the scan's last feasible height before it, every feasible height of
    the scan is in an interval and no infeasible one is inside one (each to ``tol``)."""
    msgs = []
    if (~ok).any():
        k = int(np.argmax(~ok))
        if hs[k] < c.height - tol:
            msgs.append(f"the scan fails at {hs[k]:.7f} below the height {c.height:.7f}")
        if k > 0 and hs[k - 1] > c.height + tol:
            msgs.append(f"the height {c.height:.7f} is below the scan's {hs[k - 1]:.7f}")
    elif c.height < hs[-1] - tol:
        msgs.append(f"the scan never fails, the height is {c.height:.7f}")
    cover = np.zeros(hs.size, dtype=bool)
    inside = np.zeros(hs.size, dtype=bool)
    for lo, hi in c.intervals:
        cover |= (hs >= lo - tol) & (hs <= hi + tol)
        inside |= (hs > lo + tol) & (hs < hi - tol)
    if (ok & ~cover).any():
        msgs.append(f"feasible heights outside the intervals: {hs[ok & ~cover][:4]}")
    if (~ok & inside).any():
        msgs.append(f"infeasible heights inside the intervals: {hs[~ok & inside][:4]}")
    return msgs


# -- the defect: a narrow window at h = r ---------------------------------------------------
def test_the_perturbed_optimum_fails_in_a_window_about_r(optimum):
    """Phase B (wheel B against the step) needs f = 0.5501 > 0.55 in a window about
    h = r: the answer is 32.99 mm, not Eq. 20's 108 mm (the 48-height scan said 108.04
    mm here, 116.09 mm in the reviewer's run)."""
    rover = optimum.with_(L1=optimum.L1 * 1.001)
    c = climbable_height(rover, 0.55, drives="brake")
    assert c.height == pytest.approx(0.03299, abs=1e-5)
    assert c.limited_by == "B pressed (grip)"
    assert c.assumptions.drives == "brake"
    # wheels that only propel (the default) need more: phase A fails first, lower
    p = climbable_height(rover, 0.55)
    assert p.assumptions.drives == "propel" and p.height < c.height
    assert p.limited_by == "A pressed (grip)"
    (lo0, hi0), (lo1, hi1) = c.intervals
    assert lo0 == 0.0 and hi0 == c.height
    assert rover.r < lo1 < 0.0331 and hi1 == pytest.approx(c.geometric_limit, abs=1e-4)
    # the same margin function as min_friction's: phase B needs more than 0.55 just
    # above the height and at h = r, less just below it and above the window
    B = "B pressed"
    assert min_friction(rover, c.height - 1e-6, drives="brake").phases[B] <= 0.55
    assert min_friction(rover, c.height + TOL, drives="brake").phases[B] > 0.55
    assert min_friction(rover, rover.r, drives="brake").phases[B] == pytest.approx(0.5501, abs=1e-4)
    assert min_friction(rover, lo1 + 1e-6, drives="brake").friction <= 0.55
    # the optimum itself climbs to Eq. 20's limit
    top = climbable_height(optimum, 0.55, drives="brake")
    assert top.limited_by == "geometry (Eq. 20)"
    assert top.height == pytest.approx(top.geometric_limit, rel=1e-8)


def test_the_boundary_is_found_to_tol(optimum):
    rover = optimum.with_(L1=optimum.L1 * 1.001)
    fine = climbable_height(rover, 0.55, tol=1e-10, drives="brake")
    coarse = climbable_height(rover, 0.55, drives="brake")
    assert coarse.height <= fine.height + 1e-10 <= coarse.height + TOL  # the feasible side
    assert fine.height == pytest.approx(0.0329891, abs=1e-7)
    for (a, b), (c, d) in zip(fine.intervals, coarse.intervals):
        assert abs(a - c) <= TOL and abs(b - d) <= TOL
    assert min_friction(rover, fine.height, drives="brake").phases["B pressed"] <= 0.55
    assert min_friction(rover, fine.height + 2e-10, drives="brake").phases["B pressed"] > 0.55


def test_n_scan_is_ignored_with_a_deprecation_warning(optimum):
    rover = optimum.with_(L1=optimum.L1 * 1.001)
    with pytest.warns(DeprecationWarning, match="n_scan"):
        c = climbable_height(rover, 0.55, n_scan=48)
    assert c == climbable_height(rover, 0.55)
    rows = db.design_rows(rover)
    with pytest.warns(DeprecationWarning, match="n_scan"):
        h, _, _ = db.climbable_height_designs(rows, 0.55, n_scan=2000)
    assert h[0] == c.height


@pytest.mark.parametrize("tol", [0.0, -1e-5, math.nan, math.inf, "fine", None])
def test_tol_is_checked(tol):
    with pytest.raises(ValueError, match="tol"):
        climbable_height(PAPER, 0.55, tol=tol)
    with pytest.raises(ValueError, match="tol"):
        db.climbable_height_designs(db.design_rows(PAPER), 0.55, tol=tol)


@pytest.mark.parametrize("drives", ["coast", "", None, "Brake"])
def test_drives_are_checked(drives):
    rows = db.design_rows(PAPER)
    for call in (
        lambda: climbable_height(PAPER, 0.55, drives=drives),
        lambda: min_friction(PAPER, drives=drives),
        lambda: traction_distribution(PAPER, rb.flat_pose(PAPER), drives=drives),
        lambda: db.climbable_height_designs(rows, 0.55, drives=drives),
        lambda: db.min_friction_designs(rows, PAPER.r, drives=drives),
    ):
        with pytest.raises(ValueError, match="drives"):
            call()


# -- no missed window: random rovers against a dense scan --------------------------------------
def _random(n, seed):
    rng = np.random.default_rng(seed)
    x = np.array([PAPER.L1, PAPER.L2, PAPER.L3, PAPER.L4]) * rng.uniform(0.7, 1.3, (n, 4))
    return [PAPER.with_(**dict(zip(LENGTHS, v))) for v in x], rng.uniform(0.4, 0.8, n)


@pytest.mark.parametrize("drives", ["brake", "propel"])
def test_random_rovers_agree_with_a_dense_scan(drives):
    """No missed window: on random rovers (L1-L4 within +-30 % of the paper's, f in
    [0.4, 0.8]) the height and the intervals agree with a scan of the same margin
    function.  Here 24 rovers and 2500 heights per drive mode; run outside the suite
    (the same check, 10^4 heights): 200 rovers, seed 11, both modes, no disagreement
    (49 rovers with more than one interval)."""
    rovers, fs = _random(24, 2024)
    bad = []
    for rv, f in zip(rovers, fs):
        c = climbable_height(rv, f, drives=drives)
        hs, ok = _scan(rv, f, drives, 2500)
        bad += [(rv, f, m) for m in _agrees_with_scan(c, hs, ok)]
    assert not bad, bad


def test_a_dense_scan_of_the_perturbed_optimum(optimum):
    """10^4 heights, both drive modes, and the margin's sign is phase_margins' too."""
    rover = optimum.with_(L1=optimum.L1 * 1.001)
    for drives in ("brake", "propel"):
        c = climbable_height(rover, 0.55, drives=drives)
        hs, ok = _scan(rover, 0.55, drives, 10_000)
        assert not _agrees_with_scan(c, hs, ok), drives
    rows = db.design_rows(rover).take(np.zeros(400, dtype=int))
    H = np.linspace(0.030, 0.036, 400)
    margin = db.phase_margins(rows, H, "bogie_forward", 0.55)
    code = db.phase_failures(rows, H, "bogie_forward", 0.55, 0.55)
    assert np.array_equal((margin >= 0).all(axis=1), code == 0)
    need = db.min_friction_designs(rows, H)[1]
    assert np.allclose(margin, 0.55 - need, atol=1e-9)


# -- one code for the scalar and the batch forms -------------------------------------------------
@pytest.mark.parametrize("drives", ["brake", "propel"])
@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
def test_the_batch_is_the_scalar_function(drives, direction, optimum):
    rovers, fs = _random(6, 5)
    rovers += [optimum, optimum.with_(L1=optimum.L1 * 1.001)]
    fs = np.r_[fs, 0.55, 0.55]
    rows = db.design_rows(rovers)
    h, lim, hg = db.climbable_height_designs(rows, fs, direction=direction, drives=drives)
    h2, lim2, _, iv = db.climbable_height_designs(
        rows, fs, direction=direction, drives=drives, with_intervals=True
    )
    assert np.array_equal(h, h2) and list(lim) == list(lim2)
    for i, (rv, f) in enumerate(zip(rovers, fs)):
        c = climbable_height(rv, f, direction=direction, drives=drives)
        assert c.height == h[i] and c.limited_by == lim[i]
        assert c.intervals == tuple(iv[i]) and c.geometric_limit == pytest.approx(hg[i])
        assert c.assumptions.drives == drives and c.assumptions.direction == direction


# -- drive modes ---------------------------------------------------------------------------------
def test_propel_needs_at_least_the_friction_brake_needs():
    rovers, fs = _random(8, 9)
    rows = db.design_rows(rovers)
    for H in (0.01, PAPER.r, 0.05):
        brake, pb = db.min_friction_designs(rows, H, drives="brake")
        propel, pp = db.min_friction_designs(rows, H, drives="propel")
        both = np.isfinite(pb) & np.isfinite(pp)
        assert (pp[both] >= pb[both] * (1 - 1e-9)).all()
        assert not (np.isnan(pb) & np.isfinite(pp)).any()  # propel is a restriction
    for rv, f in zip(rovers, fs):
        b = climbable_height(rv, f, drives="brake")
        p = climbable_height(rv, f)
        assert p.height <= b.height + TOL
        for lo, hi in p.intervals:  # every propel interval inside a brake one
            assert any(a - TOL <= lo and hi <= c + TOL for a, c in b.intervals)


def test_propel_forces_push_in_the_direction_of_travel():
    for direction in ("bogie_forward", "rocker_forward"):
        mf = min_friction(PAPER, direction=direction, drives="propel")
        assert mf.assumptions.drives == "propel"
        for d in mf.distributions.values():
            assert min(d.tangential) >= -1e-9 * max(d.normal)
        brake = min_friction(PAPER, direction=direction, drives="brake")
        for k, v in mf.phases.items():
            assert v >= brake.phases[k] * (1 - 1e-9)


def test_propel_on_a_slope_holds_uphill_only():
    """The statics' travel direction is -x: on ground rising toward -x the propelling
    drives hold the rover with tan(alpha) (as either sign does); on ground falling
    toward -x only braking holds it."""
    angle = 0.2
    uphill = rb.pose_on_profile(PAPER, rb.Profile.slope(-angle), 0.0)
    downhill = rb.pose_on_profile(PAPER, rb.Profile.slope(angle), 0.0)
    assert uphill.A[1] > uphill.C[1]  # wheel A (toward -x) is higher
    d = traction_distribution(PAPER, uphill, drives="propel")
    assert d.ratio == pytest.approx(math.tan(angle), rel=1e-8)
    assert min(d.tangential) >= 0 and d.assumptions.drives == "propel"
    assert traction_distribution(PAPER, downhill, drives="brake").ratio == pytest.approx(
        math.tan(angle)
    )
    with pytest.raises(ValueError, match="drives='brake'"):
        traction_distribution(PAPER, downhill)
    flat = traction_distribution(PAPER, rb.flat_pose(PAPER), drives="propel")
    assert flat.ratio == 0.0


def test_drives_is_an_assumption():
    assert asm.DRIVES == "propel" and asm.DRIVE_MODES == ("brake", "propel")
    c = climbable_height(PAPER, 0.55)
    assert c.assumptions.drives == asm.DRIVES
    assert c.assumptions.to_dict()["drives"] == "propel"
    assert "drives propel" in c.assumptions.describe()
    assert min_friction(PAPER).assumptions.drives == "propel"
    assert traction_distribution(PAPER, rb.flat_pose(PAPER)).assumptions.drives == "propel"
    assert dataclasses.fields(asm.Assumptions)[-1].name == "drives"
    # the paper's rover needs no braking wheel: the same height in either mode
    assert c.height == pytest.approx(0.0298026, abs=1e-6)
    assert c.limited_by == "A pressed (grip)" and c.intervals == ((0.0, c.height),)


@pytest.mark.slow
def test_the_cached_optimum_is_the_optimisers(optimum):
    opt = rb.optimise_design(
        PAPER, "climbable_height", LENGTHS, friction=0.55, drives="brake",
        constraints={"max_wheelbase": 0.24, "min_clearance": 0.085},
    )  # fmt: skip
    for name in LENGTHS:
        assert getattr(opt.rover, name) == pytest.approx(getattr(optimum, name), rel=1e-6)


def test_the_design_batches_run_on_the_generated_design_kernels():
    """The design batches evaluate generated row kernels whose every input is a row
    input (one design per row), taking the design fields in the order of ``theta``."""
    from rbtools.kernels.artifacts import manifest

    for name in ("design_phases_bogie_forward", "design_phases_rocker_forward", "design_flat"):
        meta = manifest()["functions"][name]
        assert tuple(meta["inputs"]["theta"]) == db.DESIGN_FIELDS
        assert set(meta["row_inputs"]) == set(meta["inputs"])
    assert not hasattr(db, "_call_rows") and not hasattr(db, "_rows_function")
