"""Joint limits (rbtools/step/joints.py, Rover.bogie_range): a climbing pose beyond the
bogie's stops is not climbable, every climbing answer says so, and the MuJoCo model
stops the bogie where the rover does."""

import math
import re

import numpy as np
import pytest

import rbtools as rb
from rbtools.rover import h_max
from rbtools.step import designs as db
from rbtools.step import joints
from rbtools.step.contact import feasible_range, phase_sweep
from rbtools.step.phase import step_phase

PAPER = rb.Rover.paper()
STOPS = (math.radians(-35.0), math.radians(35.0))
#: the README's design optimum (tests/step/test_climbable_height.py's fixture)
OPTIMUM = PAPER.with_(
    L1=0.08708681995371559,
    L2=0.0719810993327648,
    L3=0.1424174187964128,
    L4=0.06202723042206357,
)


# -- the rover ---------------------------------------------------------------------------------
def test_the_range_is_validated_and_named():
    r = PAPER.with_(bogie_range=[-0.5, 0.25])
    assert r.bogie_range == (-0.5, 0.25) and hash(r) == hash(PAPER.with_(bogie_range=(-0.5, 0.25)))
    assert PAPER.bogie_range is None and PAPER.rocker_range is None  # the paper's model
    for bad in ((0.1, 0.5), (-0.5, -0.1), (-0.1, math.nan), (-math.inf, 1.0), (1.0,), "x", 3):
        for name in ("bogie_range", "rocker_range"):
            with pytest.raises(ValueError, match=name):
                PAPER.with_(**{name: bad})
    with pytest.raises(ValueError, match=r"bogie_range must satisfy -pi <= low < 0 < high"):
        PAPER.with_(bogie_range=(-4.0, 1.0))


def test_the_turn_is_the_generated_psi_against_the_flat_pose():
    ph = step_phase(OPTIMUM, "B", np.linspace(0.01, 0.09, 5))
    want = ph.psi - rb.flat_pose(OPTIMUM).psi
    assert np.allclose(ph.bogie_turn, want, atol=1e-15)
    assert np.all(ph.within_limits)  # no stops: every valid pose
    assert joints.within(0.3, -0.3, 0.3) and not joints.within(0.3 + 1e-12, -0.3, 0.3)
    assert joints.limit_margin(0.1, -math.inf, math.inf) == math.inf
    assert joints.turn(2 * math.pi + 0.1, 0.0) == pytest.approx(0.1)


# -- the limit: just inside passes, just outside is "joint limit" ------------------------------
def _height_at_turn(rover, wheel, target):
    """The step height (m) at which ``wheel``'s phase turns the bogie by ``target``
    (rad), by bisection on the generated pose."""
    lo, hi = 1e-4, h_max(rover) * 0.999
    t = lambda h: float(step_phase(rover, wheel, h).bogie_turn[0])  # noqa: E731
    assert (t(lo) - target) * (t(hi) - target) < 0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (t(lo) - target) * (t(mid) - target) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def test_a_pose_just_inside_passes_and_just_outside_is_the_joint_limit():
    """Phase B of the optimum turns the bogie by -35 deg at some height h35: a bogie
    range ending just below that turn stops it there, one just beyond it does not."""
    h = 0.07
    turn = float(step_phase(OPTIMUM, "B", h).bogie_turn[0])
    assert turn < 0
    inside = OPTIMUM.with_(bogie_range=(turn * (1 + 1e-9), 1.0))  # the pose just inside
    outside = OPTIMUM.with_(bogie_range=(turn * (1 - 1e-9), 1.0))  # just outside
    drive = (1.0, 0.0, 1.0)
    a_in = rb.against_step(inside, "B", drive, 0.55, step_height=h)
    a_free = rb.against_step(OPTIMUM, "B", drive, 0.55, step_height=h)
    a_out = rb.against_step(outside, "B", drive, 0.55, step_height=h)
    assert a_in.within_limits and a_in.limited_by is None and a_in.feasible == a_free.feasible
    assert a_in.bogie_turn == pytest.approx(turn, abs=1e-15)
    assert not a_out.within_limits and not a_out.feasible
    assert a_out.limited_by == "joint limit: bogie"
    # min_friction: the same number inside, a clear error outside
    m_in = rb.min_friction(inside, h, drives="brake").phases["B pressed"]
    assert m_in == rb.min_friction(OPTIMUM, h, drives="brake").phases["B pressed"]
    with pytest.raises(ValueError, match=r"wheel B .* -3\d\.\d+ deg .*bogie_range = .*joint limit"):
        rb.min_friction(outside, h, drives="brake")
    # the batch form: within and the code of the phase
    for r, want in ((inside, 0), (outside, 1)):
        rows = db.design_rows(r)
        code = db.phase_failures(rows, h, "bogie_forward", 10.0, 10.0, drives="brake")
        assert (code[0] != 0) == bool(want)
        if want:
            assert db._reason(int(code[0]), "bogie_forward") == "B pressed (joint limit: bogie)"


def test_the_climbable_height_stops_at_the_stop():
    """With a friction high enough for any grip the climbable height of the optimum
    with stops ends where a phase turns the bogie to a stop (to tol), and says so."""
    r = OPTIMUM.with_(bogie_range=STOPS)
    c = rb.climbable_height(r, 5.0, drives="brake")
    assert c.limited_by == "B pressed (joint limit: bogie)"
    h35 = _height_at_turn(OPTIMUM, "B", STOPS[0])
    assert c.height == pytest.approx(h35, abs=2e-5) and c.height <= h35
    free = rb.climbable_height(OPTIMUM, 5.0, drives="brake")
    assert free.height > c.height + 0.01 and "joint limit" not in free.limited_by
    # the batch is the same code: rows with the range as columns
    rows = db.design_rows([OPTIMUM, OPTIMUM], bogie_min=[STOPS[0], -math.inf],
                          bogie_max=[STOPS[1], math.inf])  # fmt: skip
    h, lim, _ = db.climbable_height_designs(rows, 5.0, drives="brake")
    assert h[0] == c.height and lim[0] == c.limited_by
    assert h[1] == free.height and lim[1] == free.limited_by
    # min_friction_designs: NaN (documented) beyond the stop, the number inside
    _, ph = db.min_friction_designs(db.design_rows(r), 0.09, drives="brake")
    assert np.isnan(ph[0, 1]) and np.isfinite(ph[0, 0])


@pytest.mark.parametrize("drives", ["brake", "propel"])
def test_no_climbing_answer_uses_a_pose_beyond_the_stops(drives):
    """Every height the climbable height calls feasible has every phase within the
    stops (checked on 200 heights in each interval)."""
    r = OPTIMUM.with_(bogie_range=(math.radians(-30.0), math.radians(25.0)))
    c = rb.climbable_height(r, 0.6, drives=drives)
    for lo, hi in c.intervals:
        hs = np.linspace(max(lo, 1e-4), hi, 200)
        for wheel in "ABC":
            ph = step_phase(r, wheel, hs)
            assert ph.within_limits.all(), (wheel, drives)


def test_the_readme_optimum_with_35_deg_stops():
    """The number of docs/model.md "Joint limits": 73.5 mm, phase B at -35 deg, with
    drives that may brake (108.06 mm without stops)."""
    c = rb.climbable_height(OPTIMUM.with_(bogie_range=STOPS), 0.55, drives="brake")
    assert c.height == pytest.approx(0.07347, abs=2e-5)
    assert c.limited_by == "B pressed (joint limit: bogie)"


# -- one source: the MuJoCo model's stops are the rover's ----------------------------------------
def _joint_range(xml: str, name: str):
    m = re.search(rf'<joint name="{name}"[^>]*?range="([^"]+)"', xml)
    return None if m is None else tuple(float(v) for v in m.group(1).split())


def test_the_mjcf_joint_range_is_the_rovers():
    pytest.importorskip("mujoco")
    from rbtools.dynamics import DynamicsParams, mjcf

    r = PAPER.with_(bogie_range=(-0.4, 0.5), rocker_range=(-0.2, 0.3))
    for variant, names in (("full", ("bogie_L", "bogie_R")), ("planar", ("bogie",))):
        xml = mjcf(r, variant=variant)
        for n in names:
            assert _joint_range(xml, n) == pytest.approx((-0.4, 0.5), abs=1e-9)
    full = mjcf(r)
    assert _joint_range(full, "rocker_L") == pytest.approx((-0.2, 0.3), abs=1e-9)
    assert _joint_range(full, "rocker_R") == pytest.approx((-0.3, 0.2), abs=1e-9)  # mirrored
    # without stops of its own the model keeps its +-35 deg (the bogie would flip over)
    xml = mjcf(PAPER)
    assert _joint_range(xml, "bogie_L") == pytest.approx(STOPS, abs=1e-9)
    assert _joint_range(xml, "rocker_L") is None
    assert DynamicsParams().bogie_stops == pytest.approx(STOPS)


# -- the design optimiser respects the stops -----------------------------------------------------
def test_the_design_optimum_keeps_every_pose_within_the_stops():
    """The README example with +-35 deg stops: the NLP's joint-limit rows
    (rbtools.design.nlp.joint_limit_rows) hold the optimum where the climbable height of
    the rover with stops agrees with it; no height up to it turns the bogie beyond
    them."""
    base = PAPER.with_(bogie_range=STOPS)
    o = rb.optimise_design(base, "climbable_height", ("L1", "L2", "L3", "L4"), friction=0.55,
                           constraints={"max_wheelbase": 0.24, "min_clearance": 0.085})  # fmt: skip
    assert o.rover.bogie_range == STOPS
    assert o.verification["agrees"]
    c = rb.climbable_height(o.rover, 0.55)
    assert o.value == pytest.approx(c.height, abs=2e-5)
    hs = np.linspace(1e-4, o.value, 200)
    for wheel in "ABC":
        assert step_phase(o.rover, wheel, hs).within_limits.all(), wheel
    # the stops cost height: the optimum without them is beyond them
    assert o.value < 0.1080 and "joint limit: bogie" in c.limited_by


def test_a_sweep_keeps_the_rovers_stops():
    from rbtools.design.sweep import sweep

    r = PAPER.with_(bogie_range=STOPS)
    df = sweep(r, {"friction": [1.0]}, metrics=("climbable_height",), progress=False)
    c = rb.climbable_height(r, 1.0)
    assert df["climbable_height"][0] == c.height
    assert df["climbable_limited_by"][0] == c.limited_by == "B pressed (joint limit: bogie)"


# -- interference: a link inside the step ---------------------------------------------------------
#: a rover (paper's masses, lengths within +-30 %) whose rocker link D-C cuts the step's
#: edge in phase C above 75.7 mm, before the pose becomes unreachable (87.1 mm)
CUTS = PAPER.with_(L1=0.0736, L2=0.0572, L3=0.1617, L4=0.0529)


def test_a_link_inside_the_step_is_not_climbable():
    hs = np.linspace(0.06, 0.087, 28)
    ph = step_phase(CUTS, "C", hs)
    assert ph.valid.all() and not ph.clear_of_step.all() and ph.clear_of_step[0]
    k = int(np.argmin(ph.clear_of_step))
    assert ph.limited_by(k) == "interference: link D-C inside the step"
    # the depth is the geometry's: link D-C passes below the top beyond the face
    P, r = ph.points[k], CUTS.r
    x_face = P[4] - r  # C's centre less r: the face (h > r)
    D, C = P[6:8], P[4:6]
    z_at_face = D[1] + (x_face - D[0]) / (C[0] - D[0]) * (C[1] - D[1])
    assert z_at_face < hs[k]
    assert ph.link_depths[k, 3] > 0 and (ph.link_depths[k, :3] < 0).all()
    # every answer says so: climbable height, min_friction, against_step
    c = rb.climbable_height(CUTS, 5.0, drives="brake")
    assert c.limited_by == "C pressed (interference: a link inside the step)"
    assert 0.0755 < c.height < 0.0760
    h_in = float(hs[k])
    with pytest.raises(ValueError, match=r"interference: link D-C inside the step \(by "):
        rb.min_friction(CUTS, h_in, drives="brake")
    a = rb.against_step(CUTS, "C", (1.0, 1.0, 0.0), 5.0, step_height=h_in)
    assert not a.within_limits and not a.feasible
    assert a.limited_by == "interference: link D-C inside the step"
    b = rb.against_step_batch(CUTS, "C", (1.0, 1.0, 0.0), 5.0, step_height=hs)
    assert np.array_equal(b.within_limits, ph.clear_of_step)
    # the paper's rover never cuts the step (its reproduction is unchanged)
    for d in ("bogie_forward", "rocker_forward"):
        for w in "ABC":
            hp = np.linspace(1e-3, h_max(PAPER) * 0.999, 200)
            p = step_phase(PAPER, w, hp, d)
            assert p.clear_of_step[p.valid].all(), (d, w)


# -- the whole rover's one-sided steps: the bogie's and the rockers' stops -----------------------
def test_the_whole_rovers_one_sided_step_respects_the_stops():
    import dataclasses

    from rbtools.full.model import FullRover
    from rbtools.full.step import full_optimise_preload, full_step_phase

    fr = FullRover.paper()
    fp = full_step_phase(fr, "C", "left", 0.06)  # C pressed: the left rocker -12.46 deg
    turn = float(fp.phase.bogie_turn[0])
    assert math.degrees(turn) == pytest.approx(24.92, abs=0.01)

    def with_side(**kw):
        return dataclasses.replace(fr, side=fr.side.with_(**kw))

    # just inside both stops: the same phase
    ok = with_side(bogie_range=(-1.0, turn * (1 + 1e-9)), rocker_range=(math.radians(-12.5), 1.0))
    assert full_step_phase(ok, "C", "left", 0.06).phase.q0 == pytest.approx(fp.phase.q0)
    with pytest.raises(ValueError, match=r"bogie by 24.92 deg .*joint limit: bogie"):
        full_step_phase(with_side(bogie_range=(-1.0, turn * (1 - 1e-9))), "C", "left", 0.06)
    tight = with_side(rocker_range=(math.radians(-12.4), math.radians(12.4)))
    with pytest.raises(ValueError, match=r"rockers turn by -12.46 deg .*joint limit: rocker"):
        full_step_phase(tight, "C", "left", 0.06)
    with pytest.raises(ValueError, match=r"joint limit: rocker"):
        full_optimise_preload(tight, 0.55, "left", 0.06)
    # the right side pressed: the rockers mirrored (the left at +12.46 deg)
    with pytest.raises(ValueError, match=r"\+12.46 deg \(left\) and -12.46 deg \(right\)"):
        full_step_phase(tight, "C", "right", 0.06)


def test_the_drive_answers_know_the_limits():
    """phase_sweep and feasible_range: nothing is feasible beyond the stops."""
    h = 0.08  # phase B of the optimum turns the bogie by -39.6 deg
    free, stop = OPTIMUM, OPTIMUM.with_(bogie_range=STOPS)
    values = np.linspace(0.0, 3.0, 31)
    s_free = phase_sweep(free, "B", "C", values, 5.0, (2.0, 0.0, 0.0), step_height=h)
    s_stop = phase_sweep(stop, "B", "C", values, 5.0, (2.0, 0.0, 0.0), step_height=h)
    assert s_free.feasible.any() and not s_stop.feasible.any()
    assert feasible_range(free, "B", "C", 5.0, (2.0, 0.0, 0.0), step_height=h) is not None
    assert feasible_range(stop, "B", "C", 5.0, (2.0, 0.0, 0.0), step_height=h) is None
