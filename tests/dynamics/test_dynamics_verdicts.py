"""Simulation verdicts that hold: a rover that flips is "tipped over", a state MuJoCo
calls bad is an error naming the parameter, nothing is written into the working
directory, and the MuJoCo climb checks the statics' climbable height
(rbtools.dynamics.climb)."""

import dataclasses
import math
import os

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

import rbtools as rb  # noqa: E402
from rbtools.dynamics import (  # noqa: E402
    DynamicsParams,
    check_climb,
    classify,
    dynamic_agreement,
    mjcf,
    settle,
)

#: the README's design optimum (optimise_design(Rover.paper(), "climbable_height",
#: ("L1", "L2", "L3", "L4"), friction=0.55, max_wheelbase 0.24 m, min_clearance 0.085 m))
OPTIMUM = rb.Rover.paper(
    L1=0.08708681995371557,
    L2=0.0719810993327648,
    L3=0.1424174187964128,
    L4=0.062027230422063595,
)
#: its climbable height with drives that may brake (m): the statics' 108.06 mm
OPTIMUM_HEIGHT = 0.10805735906198818
#: the paper's rover's climbable height at f = 0.55 (m)
PAPER_HEIGHT_055 = 0.029802600609621095
#: the README's robust optimum optimised with +-35 deg bogie stops
#: (Rover.paper(bogie_range=...), friction_margin 0.02, tolerance 0.5 mm)
ROBUST_STOPS = rb.Rover.paper(
    L1=0.09424999999950674,
    L2=0.07049714213116057,
    L3=0.12655021667746758,
    L4=0.05477937205470641,
    bogie_range=(-math.radians(35.0), math.radians(35.0)),
)
#: its guaranteed climbable height at f = 0.53 (m): 75.66 mm, "B pressed (joint limit)"
ROBUST_STOPS_HEIGHT = 0.07566


def _c_loop():
    from rbtools.dynamics.cloop import loop_info

    info = loop_info()
    if info.name != "c":
        pytest.skip(f"no compiled loop: {info.reason}")


# -- tipped over ---------------------------------------------------------------------
@pytest.mark.parametrize("start", ["middle", "rear"])
def test_the_flipped_optimum_is_tipped_over(start):
    """At 0.95x its statics' height the optimum's middle and rear starts turn the rover
    over (before: "climbing", the chassis upside down); the run stops at the step the
    chassis passes 90 deg."""
    p = DynamicsParams(step_height=0.95 * OPTIMUM_HEIGHT)
    res = rb.simulate(OPTIMUM, start, (0.55, 0.5), params=p)
    assert res.outcome == "tipped over" and not res.climbed
    assert math.isnan(res.t_climbed) and res.t_tipped == res.t[-1] < 1.0
    assert math.degrees(res.tilt[-1]) > 90.0 >= math.degrees(np.max(res.tilt[:-1]))
    assert res.summary()["t_tipped"] == res.t_tipped
    assert res.meta["tip_over_deg"] == 90.0


def test_tip_over_angle_is_a_parameter():
    """A lower tip-over angle stops the run earlier; 180 deg never stops it; the angle
    lies in (0, 180]."""
    base = DynamicsParams(step_height=0.95 * OPTIMUM_HEIGHT)
    at90 = rb.simulate(OPTIMUM, "middle", (0.55, 0.5), params=base)
    at45 = rb.simulate(OPTIMUM, "middle", (0.55, 0.5), params=base.with_(tip_over_deg=45.0))
    assert at45.outcome == "tipped over" and at45.t_tipped < at90.t_tipped
    assert 45.0 < math.degrees(at45.tilt[-1]) < 90.0
    never = rb.simulate(
        OPTIMUM, "middle", (0.55, 0.5), duration=0.5, params=base.with_(tip_over_deg=180.0)
    )
    assert never.outcome != "tipped over" and math.isnan(never.t_tipped)
    assert math.degrees(np.max(never.tilt)) > 90.0  # upside down, not stopped
    for bad in (0.0, -10.0, 180.5, math.nan, True):
        with pytest.raises(ValueError, match="tip_over_deg"):
            DynamicsParams(tip_over_deg=bad)


def test_classify_tipped_over_wins_over_climbed():
    t = np.linspace(0, 3, 301)
    x = 0.02 * t
    lead = np.where(t > 1.5, 0.08, 0.02)
    past = np.where(t > 1.5, 0.01, -0.01)
    assert classify(t, x, lead, past, 0.02 + 0 * t, 0.033, 0.033).outcome == "climbed"
    c = classify(t, x, lead, past, 0.02 + 0 * t, 0.033, 0.033, t_tipped=2.0)
    assert c.outcome == "tipped over" and not c.climbed and math.isnan(c.t_climbed)


def test_c_loop_equals_the_numpy_loop_when_tipping_over():
    """Both loops check every step and stop at the same one: identical records."""
    _c_loop()
    p = DynamicsParams(step_height=0.95 * OPTIMUM_HEIGHT, timestep=1e-3)
    kw = dict(params=p, record_dt=p.timestep, duration=1.0)
    a = rb.simulate(OPTIMUM, "middle", (0.55, 0.5), loop="numpy", **kw)
    b = rb.simulate(OPTIMUM, "middle", (0.55, 0.5), loop="c", **kw)
    assert a.outcome == b.outcome == "tipped over" and a.t_tipped == b.t_tipped
    for f in ("t", "x", "z", "pitch", "tilt", "normal_forces", "torque", "psi"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)


# -- a bad state is an error ---------------------------------------------------------
@pytest.mark.parametrize("loop", ["numpy", "c"])
def test_a_stiff_spring_is_an_error_naming_spring_k(loop):
    """spring_k = 1e9 N*m/rad (before: "climbing" with the time frozen after MuJoCo's
    NaN warning): refused, naming spring_k, the time step and both limits."""
    if loop == "c":
        _c_loop()
    with pytest.raises(ValueError, match=r"spring_k = 1e\+09 N\*m/rad is too stiff") as e:
        rb.simulate(rb.Rover.paper(spring_k=1e9), loop=loop)
    msg = str(e.value)
    assert "timestep = 0.0005 s" in msg and "use spring_k <" in msg and "timestep <" in msg
    # the limit it names holds: just under it the run goes
    k_max = float(msg.split("use spring_k < ")[1].split()[0])
    rb.simulate(rb.Rover.paper(spring_k=0.9 * k_max), duration=0.05, loop=loop)


def _poison(m, d):
    if d.time > 0.02:
        d.qvel[0] = math.nan


@pytest.mark.parametrize("loop", ["numpy", "c"])
def test_a_nan_in_the_state_stops_the_run_with_the_time(loop, tmp_path, monkeypatch):
    """A NaN MuJoCo meets (it warns and resets the model) ends the run with an error
    giving the time and the time step, never a verdict; MuJoCo's warning is in the
    message and not in MUJOCO_LOG.TXT (the working directory stays empty)."""
    if loop == "c":
        _c_loop()
    monkeypatch.chdir(tmp_path)
    before = mujoco.get_mju_user_warning()
    with pytest.raises(ValueError, match=r"went bad in the step from t = 0\.0\d+ s") as e:
        rb.simulate(rb.Rover.paper(), duration=0.2, callback=_poison, loop=loop)
    assert "Nan, Inf or huge value in QVEL" in str(e.value)
    assert "DynamicsParams.timestep" in str(e.value)
    assert os.listdir(tmp_path) == []
    assert mujoco.get_mju_user_warning() is before  # the handler is restored


def test_nothing_written_into_the_working_directory(tmp_path, monkeypatch):
    """MuJoCo's own warning path (a default handler writes MUJOCO_LOG.TXT into the
    working directory) is taken by rbtools for a run (here one with a poisoned state)
    and for a rest."""
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError):
        rb.simulate(rb.Rover.paper(), duration=0.1, callback=_poison)
    settle(rb.Rover.paper(), params=DynamicsParams(timestep=1e-3), duration=0.1)
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists() and os.listdir(tmp_path) == []


def test_a_rest_whose_state_goes_bad_is_an_error(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match=r"settle: the MuJoCo state went bad \(Nan, Inf"):
        settle(rb.Rover.paper(spring_k=1e9), params=DynamicsParams(timestep=1e-3), duration=0.1)
    assert os.listdir(tmp_path) == []


# -- the model's stops are the rover's -------------------------------------------------
def test_the_model_stops_are_the_rovers():
    if "bogie_range" not in {f.name for f in dataclasses.fields(rb.Rover)}:
        pytest.skip("Rover has no bogie_range yet")
    rv = rb.Rover.paper(bogie_range=(-0.3, 0.4), rocker_range=(-0.2, 0.25))
    m = mujoco.MjModel.from_xml_string(mjcf(rv))

    def rng(name):
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        return bool(m.jnt_limited[j]), tuple(m.jnt_range[j])

    assert rng("bogie_L") == rng("bogie_R") == (True, pytest.approx((-0.3, 0.4)))
    assert rng("rocker_L") == (True, pytest.approx((-0.2, 0.25)))
    assert rng("rocker_R") == (True, pytest.approx((-0.25, 0.2)))  # the differential
    # without stops of its own the rover gets params.bogie_stops (+-35 deg), no rocker stop
    m0 = mujoco.MjModel.from_xml_string(mjcf(rb.Rover.paper()))
    j = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_JOINT, "bogie_L")
    assert tuple(m0.jnt_range[j]) == pytest.approx((-math.radians(35), math.radians(35)))
    j = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_JOINT, "rocker_L")
    assert not m0.jnt_limited[j]


# -- the climb of a design -------------------------------------------------------------
def test_agreement_on_the_paper_rover():
    """The paper's rover at f = 0.55 (statics: 29.80 mm, phase A's grip): MuJoCo
    climbs every phase at 0.95x and wheel A stays at the face at 1.05x."""
    a = dynamic_agreement(rb.Rover.paper(), PAPER_HEIGHT_055, 0.55)
    assert a.agrees and a.holds and a.verdict == "agree"
    assert a.below.climbed and [s for s, _ in a.below.outcomes] == ["front", "middle", "rear"]
    assert all(o == "climbed" for _, o in a.below.outcomes)
    assert not a.above.climbed and a.above.failed == "front"
    assert a.above.outcomes[0][1].startswith("stuck")
    assert a.below.height == pytest.approx(0.95 * PAPER_HEIGHT_055)
    assert a.friction == (0.55, 0.55) and a.preload == 0.0
    assert a.below.bogie_stops is None  # the statics' model of a rover without stops
    s = a.summary()
    assert s["agrees"] and s["below"]["outcomes"]["rear"] == "climbed"


def test_a_wheel_climbing_a_tall_face_is_not_stuck_while_the_chassis_rolls_back():
    """Above r, wheel A climbing the face pivots the bogie about its contact and rolls
    the chassis back (the robust optimum with stops at 0.95x its 75.66 mm: 16.6 mm back
    over the first 3.3 s while A rises 46 mm).  The stuck stop and the classification
    count the leading wheels' rise as progress: the front start climbs (it was "stuck,
    wheels slipping" at the 3 s stuck stop, and climbed when run to the end)."""
    h = 0.95 * ROBUST_STOPS_HEIGHT
    p = DynamicsParams(step_height=h)
    res = rb.simulate(
        ROBUST_STOPS, "front", (0.55, 0.55), duration=12.0, params=p, stop_when_stuck=3.0
    )
    assert res.outcome == "climbed" and res.climbed
    ramp = p.drive_delay + p.speed / p.acceleration
    at = np.searchsorted(res.t, ramp + 3.0)
    back = res.x[at] - res.x[np.searchsorted(res.t, ramp)]
    assert back < -0.01  # the chassis went back, wheel A up
    assert res.wheel_z[at, 0] - res.wheel_z[0, 0] > 0.03
    c = check_climb(ROBUST_STOPS, h, friction=0.55)
    assert c.climbed and all(o == "climbed" for _, o in c.outcomes)
    assert c.bogie_stops == pytest.approx(ROBUST_STOPS.bogie_range)


def test_check_climb_arguments_and_a_start_the_rover_cannot_take():
    """A start whose pose the bogie cannot span at the height fails without a run; the
    arguments are checked."""
    c = check_climb(OPTIMUM, 1.05 * OPTIMUM_HEIGHT, friction=0.55, starts=("middle",))
    assert not c.climbed and c.failed == "middle"
    assert c.outcomes[0][1].startswith("cannot start: wheels A and B unreachable")
    rv = rb.Rover.paper()
    for kw, word in (
        (dict(height=0.0), "height"),
        (dict(height=math.inf), "height"),
        (dict(height=0.02, friction=0.0), "friction"),
        (dict(height=0.02, friction=(0.5, 0.6)), "friction"),
        (dict(height=0.02, friction="high"), "friction"),
        (dict(height=0.02, preload="x"), "preload"),
        (dict(height=0.02, starts=("top",)), "starts"),
    ):
        with pytest.raises(ValueError, match=word):
            check_climb(rv, **kw)
    for kw, word in (
        (dict(guaranteed_height=-0.01), "guaranteed_height"),
        (dict(guaranteed_height=0.03, factors=(1.0, 1.05)), "factors"),
    ):
        with pytest.raises(ValueError, match=word):
            dynamic_agreement(rv, friction=0.55, **kw)


def test_the_braking_optimum_disagrees_and_the_propelling_one_agrees():
    """The README optimum's 108.06 mm (drives that may brake) fails in MuJoCo already at
    0.95x (wheel A slips at the face; the middle and rear starts tip over), while its
    climbable height with drives that only propel (32.57 mm) agrees.  The model is the
    statics' (no bogie stop: the rover has none)."""
    a = dynamic_agreement(OPTIMUM, OPTIMUM_HEIGHT, 0.55)
    assert not a.agrees and not a.holds
    assert a.verdict == "simulation fails below the statics' height"
    full = check_climb(OPTIMUM, 0.95 * OPTIMUM_HEIGHT, friction=0.55, stop_at_failure=False)
    assert full.bogie_stops is None  # the rover has none, as in the statics
    assert dict(full.outcomes) == {
        "front": "stuck, wheels slipping",
        "middle": "stuck, wheels slipping",
        "rear": "climbed",
    }
    # with DynamicsParams' +-35 deg stops (a stop the statics does not know) the middle
    # and rear starts, posed beyond them, are snapped back and tip over
    stopped = check_climb(
        OPTIMUM, 0.95 * OPTIMUM_HEIGHT, friction=0.55, stop_at_failure=False,
        params=DynamicsParams(),
    )  # fmt: skip
    assert dict(stopped.outcomes) == {
        "front": "stuck, wheels slipping",
        "middle": "tipped over",
        "rear": "tipped over",
    }
    propel = rb.climbable_height(OPTIMUM, 0.55, drives="propel").height
    assert dynamic_agreement(OPTIMUM, propel, 0.55).agrees


def test_a_handler_installed_before_still_gets_the_warnings(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    got = []
    mine = got.append
    mujoco.set_mju_user_warning(mine)
    try:
        with pytest.raises(ValueError, match="QVEL"):
            rb.simulate(rb.Rover.paper(), duration=0.1, callback=_poison)
        assert mujoco.get_mju_user_warning() is mine
    finally:
        mujoco.set_mju_user_warning(None)
    assert len(got) == 1 and "QVEL" in got[0] and os.listdir(tmp_path) == []


def test_stop_when_stuck_ends_a_stuck_run_with_the_same_verdict():
    p = DynamicsParams(step_height=1.05 * PAPER_HEIGHT_055)
    full = rb.simulate(rb.Rover.paper(), "front", (0.55, 0.55), params=p)
    short = rb.simulate(rb.Rover.paper(), "front", (0.55, 0.55), params=p, stop_when_stuck=2.0)
    assert short.outcome == full.outcome == "stuck, wheels slipping"
    ramp = p.drive_delay + p.speed / p.acceleration
    assert short.t[-1] == pytest.approx(ramp + 2.0, abs=0.02) and short.t[-1] < full.t[-1]
    for bad in (0.5, -1.0, math.inf, math.nan, True, "2"):
        with pytest.raises(ValueError, match="stop_when_stuck"):
            rb.simulate(rb.Rover.paper(), duration=0.1, stop_when_stuck=bad)
