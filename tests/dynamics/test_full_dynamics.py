"""The whole rover in MuJoCo (issue 13 item 6): the MJCF generated from a FullRover, the
Rover path as the FullRover of two equal halves, the settled normal forces against
rbtools.full_static_reactions within 0.5 % of the weight, the tip-over angle, the
stored results the report shows."""

import json
import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

import rbtools as rb  # noqa: E402
from rbtools.dynamics import DynamicsParams, Terrain, full_rover_of, mjcf, settle_full  # noqa: E402
from rbtools.dynamics.mjcf import to_model_frame  # noqa: E402
from rbtools.dynamics.whole import (  # noqa: E402
    CROSSCHECK_PARAMS,
    compare,
    full_terrains,
    mujoco_tip_over,
    roll_sensitivity,
)
from rbtools.full.model import FULL_WHEELS, FullRover, centre_of_mass, slope_gravity, tip_over  # noqa: E402

#: coarse but converged for tests (the stored results use dt = 0.5 ms, 1.5 s)
FAST = CROSSCHECK_PARAMS.with_(timestep=1e-3)
SETTLE = {"params": FAST, "duration": 0.8, "window": 0.2}
BOUND = 0.005  # of the weight: the done-when line

ODD = FullRover(
    side=rb.Rover.paper(L2=0.08, m_wheel=0.1, spring_k=0.02, spring_preload=0.01),
    track=(0.22, 0.26, 0.24),
    m_body=1.7,
    cg=(-0.003, 0.004, 0.05),
    pivot_track=0.18,
)  # every field of the FullRover used: tracks per pair, pivots, cg in x, y, z, spring


def _model(rover, params=FAST, **kw):
    return mujoco.MjModel.from_xml_string(mjcf(rover, params, **kw))


def _id(m, kind, name):
    return mujoco.mj_name2id(m, getattr(mujoco.mjtObj, f"mjOBJ_{kind}"), name)


# -- the MJCF from the FullRover --------------------------------------------------------
@pytest.mark.parametrize("params", [DynamicsParams(), FAST])
def test_mjcf_from_a_full_rover_has_its_tracks_masses_and_spring(params):
    m = _model(ODD, params)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    pose = rb.full_pose(ODD, np.zeros(6))
    centres = np.array([d.xpos[_id(m, "BODY", f"wheel_{w}")] for w in FULL_WHEELS])
    np.testing.assert_allclose(centres, to_model_frame(ODD, pose.centres), atol=1e-8)
    D = np.array([d.xpos[_id(m, "BODY", f"rocker_{s}")] for s in "LR"])
    np.testing.assert_allclose(D, to_model_frame(ODD, pose.D), atol=1e-8)
    chassis = _id(m, "BODY", "chassis")
    assert m.body_mass[chassis] == pytest.approx(ODD.m_body)
    np.testing.assert_allclose(
        d.xipos[chassis], to_model_frame(ODD, pose.D.mean(0) + np.array(ODD.cg)), atol=1e-8
    )
    links = 0.0 if params.link_mass_on_axles else 4 * params.link_mass  # taken off the wheels
    assert m.body_mass.sum() == pytest.approx(ODD.m_body + 6 * ODD.side.m_wheel + links)
    j = _id(m, "JOINT", "bogie_R")
    assert m.jnt_stiffness[j] == pytest.approx(0.02)
    assert m.qpos_spring[m.jnt_qposadr[j]] == pytest.approx(-0.01 / 0.02)
    g = _id(m, "GEOM", "g_A_L")
    want = mujoco.mjtGeom.mjGEOM_SPHERE if params.wheel_shape == "sphere" else None
    if want is not None:
        assert m.geom_type[g] == want and m.geom_size[g][0] == pytest.approx(ODD.side.r)


def test_link_masses_on_the_axles_load_the_rover_as_the_statics():
    """With the links' masses on the wheel axles the model's centre of mass is the
    quasi-static model's (the statics see masses only through it and the wheel
    centres)."""
    m = _model(ODD)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    pose = rb.full_pose(ODD, np.zeros(6))
    com = d.subtree_com[_id(m, "BODY", "chassis")]
    np.testing.assert_allclose(com, to_model_frame(ODD, centre_of_mass(ODD, pose)), atol=1e-8)
    for w in "ABC":  # each side's wheels give up what their links carry
        b = _id(m, "BODY", f"wheel_{w}_L")
        take = FAST.link_mass * (1.0 if w == "C" else 0.5)
        assert m.body_mass[b] == pytest.approx(ODD.side.m_wheel - take)


@pytest.mark.parametrize(
    "rover",
    [
        rb.Rover.paper(),
        rb.Rover.paper(e=0.004, spring_k=0.02, spring_preload=0.0135),
        rb.Rover.paper(spring_preload=0.01, spring_one_sided=True),
    ],
)
def test_the_rover_path_is_the_full_rover_of_two_equal_halves(rover):
    """A Rover gives the same MJCF, to the byte, as its FullRover (track params.track,
    the body 2 m_body at (e, 0, 0)): the scenarios' model is unchanged."""
    p = DynamicsParams(track=0.23)
    full = full_rover_of(rover, p)
    assert full.m_body == 2 * rover.m_body and full.cg == (rover.e, 0.0, 0.0)
    assert full.track == 0.23
    for lock in (False, True):
        assert mjcf(full, p, lock_wheels=lock) == mjcf(rover, p, lock_wheels=lock)
    assert mjcf(rb.FullRover.paper(), DynamicsParams()) == mjcf(rb.Rover.paper())


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="'full' variant only"):
        mjcf(FullRover.paper(), variant="planar")
    with pytest.raises(ValueError, match="m_body > 0"):
        mjcf(FullRover.paper().with_(m_body=0.0))
    with pytest.raises(ValueError, match="wheel_shape"):
        DynamicsParams(wheel_shape="torus")
    with pytest.raises(ValueError, match="link_mass_on_axles needs"):
        mjcf(FullRover.paper(), FAST.with_(link_mass=0.06))
    with pytest.raises(ValueError, match="gravity"):
        Terrain(gravity=(0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="wheels must be"):
        settle_full(FullRover.paper(), wheels="braked")
    with pytest.raises(ValueError, match="h must be"):
        settle_full(FullRover.paper(), h=[0, 0, 0])
    assert Terrain(gravity=(0.0, 3.0, -4.0)).gravity == pytest.approx((0.0, 0.6, -0.8))


# -- settled against the quasi-static model ---------------------------------------------
@pytest.mark.parametrize("k", range(6))
def test_paper_rover_matches_the_quasi_static_model_on_every_terrain(k):
    """Flat, cross slopes of 10 and 25 deg, a longitudinal slope, A_L on a step, A_L and
    C_R raised: every normal force within 0.5 % of the weight (flat and slopes within
    0.01 %), the forces balance the weight's normal component, the rover at rest."""
    rv = FullRover.paper()
    name, h, g = full_terrains(rv)[k]
    r = compare(rv, name, h, g, **SETTLE)
    assert r["max_abs_diff_over_W"] < BOUND
    if not h.any():
        assert r["max_abs_diff_over_W"] < 1e-4
    assert r["sum_mujoco_N"] == pytest.approx(r["sum_quasi_static_N"], rel=1e-4)
    assert r["weight_model_N"] == pytest.approx(rv.weight, rel=1e-12)
    assert r["residual_speed"] < 2e-3 and r["max_sinkage_mm"] < 0.05
    # the differential: the body pitches with the mean of the rockers, as the model says
    assert r["body_pitch_deg"][0] == pytest.approx(r["body_pitch_deg"][1], abs=0.01)


def test_one_wheel_raised_with_every_full_rover_field():
    """Tracks per wheel pair, pivots on their own track, the centre of mass off the
    pivots in x, y and z, a spring: flat and one wheel raised within 0.5 % W."""
    for h in (np.zeros(6), np.array([0.0, 0.0, 0.0, 0.0, 0.015, 0.0])):
        r = compare(ODD, "odd", h, None, **SETTLE)
        assert r["max_abs_diff_over_W"] < BOUND, r


def test_free_wheels_on_a_longitudinal_slope_roll_away_the_brake_holds():
    """Why the brake rule: free wheels cannot hold a longitudinal slope; the
    "parallel" rule is free on level ground and cross slopes and holds it."""
    rv = FullRover.paper()
    g = slope_gravity(math.radians(15), 0.0)
    free = settle_full(rv, gravity=g, wheels="free", **SETTLE)
    held = settle_full(rv, gravity=g, **SETTLE)
    assert free.residual_speed > 0.5 and held.residual_speed < 2e-3
    cross = slope_gravity(math.radians(25), math.pi / 2)
    a = settle_full(rv, gravity=cross, **SETTLE)
    b = settle_full(rv, gravity=cross, wheels="free", **SETTLE)
    np.testing.assert_array_equal(a.normal, b.normal)  # no torque: the same run
    # the whole contact forces are (nearly) parallel to gravity on the braked slope
    F = held.force
    along = -(F @ held.gravity)
    assert np.abs(F + along[:, None] * held.gravity).max() < 2e-3 * rv.weight


def test_the_difference_on_a_high_step_is_the_first_order_roll_shift():
    """A_L on a step of one wheel radius: beyond 0.5 % W, because the quasi-static model
    does not move the wheels sideways with the body's roll; the load MuJoCo moves
    across is that shift's first-order effect (to 2e-3 N)."""
    r = roll_sensitivity(FullRover.paper(), fractions=(1.0,), **SETTLE)[0]
    assert r["max_abs_diff_over_W"] > BOUND
    assert r["left_N"] == pytest.approx(r["first_order_left_N"], abs=2e-3)
    assert r["body_roll_deg"][0] == pytest.approx(r["body_roll_deg"][1], abs=0.01)


@pytest.mark.parametrize("name", ["osr", "sawppy", "curiosity_chrono"])
def test_real_rovers_match_the_quasi_static_model(name):
    rv = FullRover.from_toml(f"rovers/{name}.toml")
    for t, h, g in full_terrains(rv):
        r = compare(rv, t, h, g, **SETTLE)
        assert r["max_abs_diff_over_W"] < BOUND, (name, t, r["max_abs_diff_over_W"])


def test_tip_over_to_the_left_as_the_quasi_static_model():
    rv = FullRover.paper()
    r = mujoco_tip_over(rv, "left", params=FAST, tol_deg=0.05, duration=0.8, window=0.2)
    qs = tip_over(rv, "left")
    assert r["quasi_static_deg"] == pytest.approx(qs.degrees)
    assert abs(r["mujoco_deg"] - qs.degrees) < 0.25
    assert r["mujoco_wheel"].endswith("_R")  # an uphill wheel


# -- the stored results the report shows ------------------------------------------------
def test_stored_crosscheck_is_within_the_bound_and_in_the_report(tmp_path):
    from rbtools.report import dynamics as D

    stored = json.loads((D.STORED / "dynamics_full_crosscheck.json").read_text())
    rows = stored["rows"]
    assert len({r["terrain"] for r in rows}) >= 6
    assert {"paper", "osr"} <= {r["rover"] for r in rows}
    assert max(r["max_abs_diff_over_W"] for r in rows) < BOUND
    for t in stored["tip_over"]:
        if t["quasi_static_wheel"] != "-":
            assert abs(t["mujoco_deg"] - t["quasi_static_deg"]) < 0.25, t
    text = "\n\n".join(D._whole_rover_parts(stored))
    assert "**Whole rover: MuJoCo against the quasi-static model**" in text
    assert "**Whole rover: tip-over angle**" in text
    for r in rows:
        assert r["terrain"] in text
