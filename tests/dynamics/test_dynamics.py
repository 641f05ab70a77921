"""MuJoCo model (issue 4): generated from Rover, spring, differential, statics, motors,
classification.  Short runs only (the full scenarios live in the report)."""

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

import rbtools as rb  # noqa: E402
from rbtools.dynamics import (  # noqa: E402
    POLOLU_LP6V_298,
    DynamicsParams,
    GearMotor,
    Terrain,
    classify,
    mjcf,
    motor_step,
    settle,
    steady_speed,
)
from rbtools.dynamics.model import build_model, set_pose  # noqa: E402

#: coarse but converged step for tests (docs/dynamics.md, convergence table)
FAST = DynamicsParams(timestep=1e-3)
LIGHT = FAST.with_(link_mass=1e-4)  # links negligible, as in the statics


def _model(rover, variant="full", **kw):
    return mujoco.MjModel.from_xml_string(mjcf(rover, FAST, variant=variant, **kw))


def _body_pos(m, name):
    return m.body_pos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)]


# -- the model is generated from the Rover -------------------------------------------
@pytest.mark.parametrize("variant", ["full", "planar"])
def test_mjcf_lengths_and_masses_follow_rover(variant):
    rv = rb.Rover.paper(L3=0.13, r=0.03, m_body=0.6, m_wheel=0.06)
    m = _model(rv, variant)
    sfx = "_L" if variant == "full" else ""
    E = _body_pos(m, f"bogie{sfx}")  # relative to the rocker frame at D
    A = _body_pos(m, f"wheel_A{sfx}")  # relative to E
    B = _body_pos(m, f"wheel_B{sfx}")
    C = _body_pos(m, f"wheel_C{sfx}")  # relative to D
    assert np.linalg.norm(A) == pytest.approx(rv.L1, rel=1e-7)
    assert np.linalg.norm(B) == pytest.approx(rv.L2, rel=1e-7)
    assert np.linalg.norm(E) == pytest.approx(rv.L4, rel=1e-7)
    assert np.linalg.norm(C) == pytest.approx(rv.L3, rel=1e-7)
    assert math.acos(np.dot(A, B) / (rv.L1 * rv.L2)) == pytest.approx(rv.gamma, rel=1e-7)
    assert math.acos(np.dot(E, C) / (rv.L4 * rv.L3)) == pytest.approx(rv.beta, rel=1e-7)
    g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"g_A{sfx}")
    assert m.geom_size[g][0] == pytest.approx(rv.r)
    halves = 2 if variant == "full" else 1
    links = 2 * halves * FAST.link_mass
    assert sum(m.body_mass) == pytest.approx(halves * (rv.m_body + 3 * rv.m_wheel) + links)
    for w in "ABC":
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"wheel_{w}{sfx}")
        assert m.body_mass[b] == pytest.approx(rv.m_wheel)
    assert m.opt.timestep == FAST.timestep


def test_radian_compiler_and_spring_reference():
    """springref = -M_k0/k in radians: the joint torque at psi0 (q = 0) is -M_k0."""
    rv = rb.Rover.paper(spring_preload=0.0135, spring_k=0.02)
    m = _model(rv, "planar")
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "bogie")
    assert m.jnt_stiffness[j] == pytest.approx(0.02)
    assert m.qpos_spring[m.jnt_qposadr[j]] == pytest.approx(-0.0135 / 0.02)  # -0.675 rad
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert d.qfrc_spring[m.jnt_dofadr[j]] == pytest.approx(-0.0135, rel=1e-9)
    d.qpos[m.jnt_qposadr[j]] = 0.1
    mujoco.mj_forward(m, d)
    assert d.qfrc_spring[m.jnt_dofadr[j]] == pytest.approx(-(0.0135 + 0.02 * 0.1), rel=1e-9)


@pytest.mark.parametrize("k", [0.0, 0.02])
def test_spring_sign_unloads_A_and_C(k):
    """Settled on flat ground: the preload moves load from A and C to B, as the statics."""
    rv = rb.Rover.paper(spring_k=k)
    rvs = rv.with_(spring_preload=0.0135)
    n0 = settle(rv, params=LIGHT, duration=0.8).normal
    n1 = settle(rvs, params=LIGHT, duration=0.8).normal
    assert n1[0] < n0[0] - 0.05 and n1[2] < n0[2] - 0.05 and n1[1] > n0[1] + 0.1
    st = rb.static_reactions(rvs, rb.flat_pose(rvs)).vertical
    np.testing.assert_allclose(n1, st, atol=0.01)


def test_differential_opposite_rocker_rotations():
    """Rover in the air, torque on the left rocker only: the rockers turn by opposite
    angles (the chassis takes the reaction)."""
    rv = rb.Rover.paper()
    h = build_model(rv, LIGHT, Terrain(), "full", 1.0)
    set_pose(h, rv, rb.flat_pose(rv).shifted(0.0), "full")
    m, d = h.model, h.data
    m.opt.gravity[:] = 0.0
    d.qpos[2] += 0.5  # well above the ground
    j = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"rocker_{s}") for s in "LR"]
    d.qfrc_applied[m.jnt_dofadr[j[0]]] = 0.01  # N*m, counter-clockwise on the left rocker
    for _ in range(200):
        mujoco.mj_step(m, d)
    qL, qR = d.qpos[[m.jnt_qposadr[i] for i in j]]
    assert qL > 0.05  # the torque really turned the rockers
    assert qR == pytest.approx(-qL, rel=1e-3)


# -- statics cross-check -------------------------------------------------------------
@pytest.mark.parametrize(
    "h", [(0, 0, 0), (0, 0, 0.033), (0, 0.033, 0.033), (0.033, 0, 0), (0.033, 0.033, 0)]
)
def test_settled_normal_forces_match_statics(h):
    rv = rb.Rover.paper()
    s = settle(rv, h, params=LIGHT, duration=0.8)
    assert s.normal.sum() == pytest.approx(s.weight, rel=1e-3)
    st = rb.static_reactions(rv, rb.solve_pose(rv, h)).vertical
    np.testing.assert_allclose(s.normal, st, atol=0.01)  # 0.5 % of a wheel load
    assert s.max_sinkage < 0.01 * rv.r  # stiff contacts


def test_full_rover_settled_each_side_half_weight():
    rv = rb.Rover.paper()
    s = settle(rv, (0.033, 0, 0), variant="full", params=LIGHT, duration=0.8)
    np.testing.assert_allclose(s.normal[:3], s.normal[3:], atol=1e-3)
    st = rb.static_reactions(rv, rb.solve_pose(rv, (0.033, 0, 0))).vertical
    np.testing.assert_allclose(s.normal[:3], st, atol=0.01)


# -- motor model ---------------------------------------------------------------------
def test_motor_constants_reproduce_datasheet():
    V, rpm, i0, tau_s, i_s, N = POLOLU_LP6V_298
    mot = GearMotor()
    assert mot == GearMotor.from_datasheet(*POLOLU_LP6V_298)
    assert mot.no_load_speed == pytest.approx(rpm * 2 * math.pi / 60)
    assert mot.stall_torque == pytest.approx(tau_s)
    assert steady_speed(mot, V, 0.0) == pytest.approx(mot.no_load_speed)
    assert steady_speed(mot, V, mot.stall_torque) == pytest.approx(0.0, abs=1e-12)
    assert 0 < mot.efficiency <= 1


def test_motor_step_stall_no_load_and_limits():
    mot = GearMotor()
    big = 1e6  # gain so large that the voltage saturates at +-V
    st = motor_step(mot, 1.0, np.array([0.0]), big)
    assert st.voltage[0] == pytest.approx(mot.voltage)
    assert st.torque[0] == pytest.approx(min(mot.stall_torque, mot.torque_limit), rel=1e-6)
    w0 = mot.no_load_speed
    st = motor_step(mot, w0, np.array([w0]), 0.0)  # feed-forward only, at no-load speed
    assert st.torque[0] == pytest.approx(0.0, abs=1e-9)
    weak = GearMotor(current_limit=0.1)
    st = motor_step(weak, 1.0, np.array([0.0]), big)
    assert st.current[0] == pytest.approx(0.1)
    capped = GearMotor(torque_limit=0.05)
    assert motor_step(capped, 1.0, np.array([0.0]), big).torque[0] == pytest.approx(0.05)


def test_bad_parameters_raise():
    with pytest.raises(ValueError, match="timestep"):
        DynamicsParams(timestep=0.0)
    with pytest.raises(ValueError, match="solref"):
        DynamicsParams(timestep=5e-3)  # solref 4 ms < 2 dt
    with pytest.raises(ValueError, match="friction_model"):
        DynamicsParams(friction_model="coulomb")
    with pytest.raises(ValueError, match="efficiency"):
        GearMotor(efficiency=1.5)
    with pytest.raises(ValueError, match="start"):
        rb.simulate(rb.Rover.paper(), start="top")
    with pytest.raises(ValueError, match="friction"):
        rb.simulate(rb.Rover.paper(), friction=(0.4, 0.5))
    with pytest.raises(ValueError, match="duration"):
        rb.simulate(rb.Rover.paper(), duration=-1.0)
    with pytest.raises(ValueError, match="loop"):
        rb.simulate(rb.Rover.paper(), loop="fortran")


# -- classification ------------------------------------------------------------------
def _traj(n=200, T=4.0):
    return np.linspace(0, T, n)


def test_classify_climbed_stuck_slipping_and_climbing():
    r, hs = 0.033, 0.033
    t = _traj()
    rim = np.full_like(t, 0.02)
    # climbed: lead wheels go up over the face at t = 3 s
    z = np.where(t > 3, 2 * r, r)[:, None].repeat(2, 1)
    past = np.where(t > 3, 0.01, -r)[:, None].repeat(2, 1)
    c = classify(t, 0.02 * t, z, past, rim, hs, r)
    assert c.climbed and c.outcome == "climbed" and c.t_climbed == pytest.approx(t[t > 3][0])
    # one wheel up only: not climbed
    z1 = z.copy()
    z1[:, 1] = r
    assert not classify(t, 0.02 * t, z1, past, rim, hs, r).climbed
    # stuck with wheels spinning at full speed
    flat = np.full((len(t), 2), r)
    c = classify(t, np.zeros_like(t), flat, -r + 0 * flat, rim, hs, r)
    assert c.outcome == "stuck, wheels slipping" and c.slip == pytest.approx(1.0)
    # stuck, wheels stalled
    c = classify(t, np.zeros_like(t), flat, -r + 0 * flat, 0 * rim, hs, r)
    assert c.outcome == "stuck"
    # still advancing (e.g. a wheel half way up the face)
    c = classify(t, 0.02 * t, flat, -r + 0 * flat, rim, hs, r)
    assert c.outcome == "climbing" and not c.climbed
    # a leading wheel rising up a tall face while the chassis rolls back (its bogie
    # pivots about the contact): progress is the rise, not stuck
    rising = (r + 0.015 * t)[:, None].repeat(2, 1)
    c = classify(t, -0.005 * t, rising, -r + 0 * rising, rim, 3 * r, r)
    assert c.outcome == "climbing" and c.progress == pytest.approx(0.015 * (t[-1] - t[t >= 3][0]))
    c = classify(t, -0.005 * t, flat, -r + 0 * flat, rim, 3 * r, r)
    assert c.outcome == "stuck, wheels slipping"


def test_peak_torque_and_datasheet_checks():
    """peak_torque is the stall torque within the current and gearbox limits; a stall
    torque above what the electrical figures give at eta = 1 is refused (no clamp)."""
    mot = GearMotor()
    assert mot.peak_torque == pytest.approx(POLOLU_LP6V_298[3], rel=1e-12)
    assert GearMotor(torque_limit=0.05).peak_torque == 0.05
    lim = GearMotor(current_limit=0.2)  # eta N K_t (0.2 A - i0)
    assert lim.peak_torque == pytest.approx(mot.stall_torque * (0.2 - 0.02) / (0.36 - 0.02))
    V, rpm, i0, _, i_s, N = POLOLU_LP6V_298
    with pytest.raises(ValueError, match="100 % gearbox efficiency"):
        GearMotor.from_datasheet(V, rpm, i0, 1.0, i_s, N)
    with pytest.raises(ValueError, match="no_load_speed"):
        GearMotor.from_figures(V, -1.0, i0, 0.1, i_s, N)
    fig = GearMotor.from_figures(V, rpm * 2 * math.pi / 60, i0, POLOLU_LP6V_298[3], i_s, N)
    assert fig == mot


def _end_states(progress, speeds, torques, peak=0.2, drive=0.6, r=0.033):
    from rbtools.dynamics.outcome import wheel_states

    return wheel_states(progress, 1.0, r, np.array(speeds), np.array(torques), peak, drive)


def test_wheel_states_stalled_slipping_rolling():
    """A motor at its peak torque (>= STALL_TORQUE_FRACTION) with its wheel standing
    (<= STALL_SPEED_FRACTION of the drive law's speed) is stalled; a turning wheel
    whose slip ratio 1 - dx / (omega r T) exceeds SLIP_RATIO is slipping; else rolling.
    Each threshold is crossed from both sides."""
    from rbtools.dynamics.outcome import (
        SLIP_RATIO,
        STALL_SPEED_FRACTION,
        STALL_TORQUE_FRACTION,
    )

    peak, drive, r = 0.2, 0.6, 0.033
    eps = 1e-9
    at = STALL_TORQUE_FRACTION * peak
    slow = STALL_SPEED_FRACTION * drive
    assert _end_states(0.0, [0.0, slow - eps], [peak, at + eps]) == ("stalled", "stalled")
    # just below the torque threshold, or just too fast: not stalled
    assert _end_states(0.0, [0.0], [at - 1e-6]) == ("rolling",)
    assert _end_states(0.0, [slow + 1e-6], [peak]) == ("slipping",)  # turns, rover does not
    # slip ratio: the wheel's rim travels omega r T = 0.6 * 0.033 m in 1 s
    rim = drive * r
    assert _end_states(rim * (1 - SLIP_RATIO) - 1e-6, [drive], [0.05]) == ("slipping",)
    assert _end_states(rim * (1 - SLIP_RATIO) + 1e-6, [drive], [0.05]) == ("rolling",)
    with pytest.raises(ValueError, match="peak_torque"):
        _end_states(0.0, [0.0], [0.1], peak=0.0)


def test_classify_tells_stalled_motors_from_slipping_wheels():
    """Synthetic end states: no progress with every motor at its peak torque and the
    wheels standing is "stuck, motors stalled" (the mean slip ratio is ~1 there too,
    which the old rule called slipping); wheels spinning at the drive speed with the
    motors below their peak is "stuck, wheels slipping"; some of each is both; the end
    means are the final window's."""
    from rbtools.dynamics.outcome import FINAL_WINDOW, OUTCOMES

    r, hs, peak, drive = 0.033, 0.033, 0.1962, 0.6
    t = _traj()
    flat = np.full((len(t), 2), r)
    past = -r + 0 * flat
    x = np.zeros_like(t)
    creep = np.full((len(t), 6), 5e-5)  # rad/s: a stalled wheel still creeps
    stall_tau = np.full((len(t), 6), peak)
    kw = {"peak_torque": peak, "drive_speed": drive}

    def run(ws, tau, cur=None):
        rim = ws.mean(axis=1) * r
        return classify(t, x, flat, past, rim, hs, r, wheel_speed=ws, torque=tau, current=cur, **kw)

    c = run(creep, stall_tau, np.full((len(t), 6), 0.36))
    assert c.outcome == "stuck, motors stalled" and c.slip == pytest.approx(1.0)
    assert c.wheel_states == ("stalled",) * 6
    assert c.end_torque == pytest.approx((peak,) * 6) and c.end_current == pytest.approx(
        (0.36,) * 6
    )
    spin = np.full((len(t), 6), drive)
    c = run(spin, np.full((len(t), 6), 0.05))
    assert c.outcome == "stuck, wheels slipping" and c.wheel_states == ("slipping",) * 6
    assert c.end_current == ()  # not given
    mixed_ws, mixed_tau = spin.copy(), np.full((len(t), 6), 0.05)
    mixed_ws[:, [0, 3]], mixed_tau[:, [0, 3]] = 5e-5, peak  # the front wheels stall
    c = run(mixed_ws, mixed_tau)
    assert c.outcome == "stuck, motors stalled and wheels slipping"
    assert c.wheel_states == ("stalled", "slipping", "slipping") * 2
    # the end means are over the final window only
    late = stall_tau.copy()
    late[t < t[-1] - FINAL_WINDOW] = 0.0
    assert run(creep, late).outcome == "stuck, motors stalled"
    assert {c.outcome for c in (run(creep, stall_tau), run(spin, 0.05 + 0 * spin))} <= set(OUTCOMES)
    with pytest.raises(ValueError, match="peak_torque"):
        classify(t, x, flat, past, x, hs, r, wheel_speed=spin, torque=spin)


def test_weak_motor_stalls_where_the_default_climbs():
    """Scenario 4 (classic rover, f 0.75/0.7, front wheels): the default Pololu motor
    climbs with at most 0.10 N*m at a wheel; a motor of 0.04 N*m stall torque (the
    same electrical figures otherwise) stalls at the step: all six at its peak torque,
    wheels standing.  The motor reaches the run through simulate(motor=)."""
    V, rpm, i0, _, i_s, N = POLOLU_LP6V_298
    weak = GearMotor.from_datasheet(V, rpm, i0, 0.04, i_s, N)
    rv = rb.Rover.paper()
    ok = rb.simulate(rv, "front", (0.75, 0.7), params=FAST)
    assert ok.climbed and ok.motor_peak_torque == pytest.approx(0.1962)
    res = rb.simulate(rv, "front", (0.75, 0.7), params=FAST, motor=weak)
    assert not res.climbed and res.outcome == "stuck, motors stalled"
    assert res.motor_peak_torque == pytest.approx(0.04)
    assert res.end_torque == pytest.approx([0.04] * 6, rel=1e-6)
    assert np.all(np.abs(res.end_wheel_speed) < 0.05 * FAST.speed / rv.r)
    s = res.summary()
    assert s["wheel_states"] == ["stalled"] * 6
    assert s["end_motor_torque_Nm"] == pytest.approx([0.04] * 6, rel=1e-6)
    assert len(s["end_motor_current_A"]) == 6 and s["motor_peak_torque_Nm"] == pytest.approx(0.04)
    with pytest.raises(ValueError, match="motor must be a GearMotor"):
        rb.simulate(rv, duration=0.05, params=FAST, motor=0.04)


def test_the_heavy_rover_of_issue_10_is_stalled_not_slipping():
    """Issue 10's case: the paper rover three times as large (lengths x 3, masses x 9),
    M_k0 = 804 N*mm, k = 20 N*mm/rad, f 0.55/0.5: the motors sit at 0.1962 N*m and
    0.36 A with the wheels standing.  The old rule (mean slip ratio > 0.5) called it
    "stuck, wheels slipping"."""
    p = rb.Rover.paper()
    big = p.with_(
        L1=3 * p.L1,
        L2=3 * p.L2,
        L3=3 * p.L3,
        L4=3 * p.L4,
        r=3 * p.r,
        m_body=9 * p.m_body,
        m_wheel=9 * p.m_wheel,
        spring_preload=0.804,
        spring_k=0.02,
    )
    res = rb.simulate(big, "front", (0.55, 0.5), params=FAST)
    assert res.outcome == "stuck, motors stalled" and res.slip > 0.5
    assert res.end_torque == pytest.approx([0.1962] * 6, rel=1e-4)
    assert res.end_current == pytest.approx([0.36] * 6, rel=1e-4)


def test_simulate_short_run_api():
    """A short run: the API fields, shapes, the drive law and the spring moment."""
    rv = rb.Rover.paper(spring_preload=0.0135, spring_k=0.02)
    res = rb.simulate(rv, "front", (0.55, 0.5), duration=0.4, params=FAST)
    n = len(res.t)
    assert res.x.shape == (n,) and res.normal_forces.shape == (n, 6)
    assert res.real_time_factor > 0 and isinstance(res.climbed, bool)
    assert not res.climbed  # 0.4 s is far too short to climb a step of r
    # the drive law: wheel speeds ramp toward speed / r without overshooting it much
    w_max = FAST.speed / rv.r
    assert np.max(res.wheel_speed) < 1.2 * w_max
    assert np.all(np.abs(res.torque) <= FAST.motor.torque_limit + 1e-12)
    # spring moment at the start equals the preload (psi = psi0 on flat ground)
    assert res.spring_moment[0] == pytest.approx([0.0135, 0.0135], abs=1e-6)
    # all six wheels carry the weight before the front wheels are pushed (t = 0.05 s)
    i = np.searchsorted(res.t, 0.05)
    assert res.vertical_forces[i].sum() == pytest.approx(
        (2 * rv.m_body + 6 * rv.m_wheel + 4 * FAST.link_mass) * rv.g, rel=0.05
    )


def test_vectorised_contact_forces_match_mj_contactForce():
    """The per-wheel forces read from efc_force equal MuJoCo's mj_contactForce."""
    from rbtools.dynamics.model import wheel_contacts
    from rbtools.dynamics.simulate import start_pose

    rv = rb.Rover.paper()
    pose, terrain, _ = start_pose(rv, "front", params=FAST)
    h = build_model(rv, FAST, terrain, "full", 0.55)
    set_pose(h, rv, pose, "full")
    m, d = h.model, h.data
    d.ctrl[:] = 0.04  # push the front wheels into the step face
    for _ in range(300):
        mujoco.mj_step(m, d)
    fn, fz = wheel_contacts(h)
    ref_n, ref_z = np.zeros(6), np.zeros(6)
    f6 = np.zeros(6)
    names = list(h.wheels)
    for i in range(d.ncon):
        c = d.contact[i]
        g = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, x) for x in (c.geom1, c.geom2)]
        k = 1 if g[1].startswith("g_") else 0
        w = names.index(g[k][2:])
        mujoco.mj_contactForce(m, d, i, f6)
        fw = c.frame.reshape(3, 3).T @ f6[:3]
        ref_n[w] += f6[0]
        ref_z[w] += fw[2] if k == 1 else -fw[2]
    assert d.ncon > 6  # the front wheels touch the face and the ground
    np.testing.assert_allclose(fn, ref_n, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(fz, ref_z, rtol=1e-12, atol=1e-12)


def _recorded_scenarios() -> dict:
    import json
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "reports" / "data" / "dynamics_scenarios.json"
    return {r["key"]: r for r in json.loads(path.read_text())["rows"]}


@pytest.mark.slow
@pytest.mark.parametrize("key", ["1", "2", "3", "4", "5", "5b", "R1", "R4"])
def test_scenarios_reproduce_the_recorded_outcomes(key):
    """Every scenario at the default step (0.5 ms) ends as the report's record
    (reports/data/dynamics_scenarios.json) says: the same outcome, the climb at the same
    time within five record intervals (50 ms: the record was made on a Xeon with AVX-512;
    MuJoCo's contact solver takes other vector paths on an AMD EPYC with AVX2, which moved
    the climb by up to 40 ms of 3-6 s), stuck runs in place.  With f 0.75/0.7 the front wheels
    get up (4), with 0.55/0.5 the run ends stuck and slipping (1)."""
    from rbtools.dynamics.scenarios import scenarios

    want = _recorded_scenarios()[key]
    sc = next(s for s in scenarios() if s.key == key)
    res = rb.simulate(sc.rover, sc.start, sc.friction, direction=sc.direction)
    assert res.outcome == want["outcome"] and res.climbed == want["climbed"]
    if want["climbed"]:
        assert res.t_climbed == pytest.approx(want["t_climbed"], abs=0.05)
    else:
        assert math.isnan(res.t_climbed)
        assert abs(res.x[-1]) < 0.05 * sc.rover.r
        assert res.t[-1] == pytest.approx(want["duration"], abs=1e-9)


@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
@pytest.mark.parametrize("start", ["front", "middle", "rear"])
def test_start_pose_puts_the_leading_wheel_at_the_face(start, direction):
    from rbtools.dynamics.simulate import _START_POSES, start_pose

    rv = rb.Rover.paper()
    pose, terrain, x_face = start_pose(rv, start, direction, FAST)
    units, lead = _START_POSES[(direction, start)]
    centre = (pose.A, pose.B, pose.C)[lead]
    s = 1.0 if direction == "bogie_forward" else -1.0
    assert s * (centre[0] - x_face) == pytest.approx(rv.r + FAST.gap, abs=1e-12)
    assert centre[1] == pytest.approx(rv.r, abs=1e-12)  # on the lower ground
    (box,) = terrain.boxes
    assert box.height == pytest.approx(rv.r)
    for c, u in zip((pose.A, pose.B, pose.C), units):  # wheels on top sit over the box
        on_box = box.x0 < c[0] < box.x1
        assert on_box == bool(u)
        assert c[1] == pytest.approx(rv.r * (1 + u), abs=1e-9)


def test_constant_and_one_sided_spring_applied_by_the_simulation():
    """k = 0 (constant moment) and a one-sided spring: applied through qfrc_applied, the
    settled loads match the statics with the same spring."""
    for rv in (
        rb.Rover.paper(spring_preload=0.01),
        rb.Rover.paper(spring_preload=0.002, spring_k=0.02, spring_one_sided=True),  # clipped
    ):
        s = settle(rv, (0.033, 0, 0), params=LIGHT, duration=0.8)
        st = rb.static_reactions(rv, rb.solve_pose(rv, (0.033, 0, 0))).vertical
        np.testing.assert_allclose(s.normal, st, atol=0.01)


def test_sweeps_search_a_grid_then_bisect(monkeypatch):
    """preload_sweep and friction_sweep: the first success on the grid, then ``refine``
    halvings keeping a failure below and a success above (simulate replaced by a
    threshold, so no MuJoCo run)."""
    from rbtools.dynamics import scenarios

    class Run:
        def __init__(self, climbed):
            self.climbed, self.outcome = climbed, "climbed" if climbed else "stuck"

        def summary(self):
            return {"climbed": self.climbed}

    def fake(rover, start, friction, params=None):
        return Run(rover.spring_preload >= 0.012 and friction[0] >= 0.5)

    monkeypatch.setattr(scenarios, "simulate", fake)
    out = scenarios.preload_sweep(friction=(0.55, 0.5))
    assert out["bracket_Nmm"] == [11.96875, 12.1875] and out["min_preload_Nmm"] == 12.1875
    assert out["grid_monotone"] and len(out["runs"]) == 13 + 4
    low = scenarios.preload_sweep(friction=(0.55, 0.5), grid_Nmm=(20.0, 30.0))
    assert low["bracket_Nmm"] == [20.0, 20.0] and len(low["runs"]) == 2
    none = scenarios.preload_sweep(friction=(0.4, 0.4))
    assert none["min_preload_Nmm"] is None and none["bracket_Nmm"] is None

    def fake_f(rover, start, friction, params=None):
        return Run(friction[0] >= 0.62)

    monkeypatch.setattr(scenarios, "simulate", fake_f)
    out = scenarios.friction_sweep(refine=4)
    assert out["bracket"] == pytest.approx([0.61875, 0.621875], abs=1e-12)
    assert out["min_friction"] == out["bracket"][1] and out["grid_monotone"]
    assert len(out["runs"]) == 10 + 4


# -- the simulation loop (issue 12) -----------------------------------------------------
def _c_loop():
    from rbtools.dynamics.cloop import loop_info

    info = loop_info()
    if info.name != "c":
        pytest.skip(f"no compiled loop: {info.reason}")


@pytest.mark.parametrize(
    "rover, friction, model, duration",
    [
        (rb.Rover.paper(spring_preload=0.0, spring_k=0.0), (0.75, 0.7), "stribeck", 4.2),
        (rb.Rover.paper(spring_preload=0.0135, spring_k=0.02), (0.55, 0.5), "stribeck", 0.6),
        (rb.Rover.paper(spring_preload=0.01), (0.6, 0.5), "static", 0.6),
    ],
    ids=["classic-climbs", "spring", "constant-moment-static"],
)
def test_c_loop_equals_the_numpy_loop_bit_for_bit(rover, friction, model, duration):
    """The compiled loop (rbtools.dynamics.cloop) does the numpy loop's operations in
    the same order with the same libm functions: every recorded array is identical.
    Classic: a whole climb at 1 ms with a sample every step (4.2 s, the record buffer
    grows past its first 4096 rows)."""
    _c_loop()
    p = FAST.with_(friction_model=model)
    kw = dict(params=p, record_dt=p.timestep, duration=duration, stop_when_climbed=False)
    a = rb.simulate(rover, "front", friction, loop="numpy", **kw)
    b = rb.simulate(rover, "front", friction, loop="c", **kw)
    assert (a.meta["loop"], b.meta["loop"]) == ("numpy", "c")
    assert a.outcome == b.outcome and a.t_climbed == b.t_climbed or a.t_climbed != a.t_climbed
    for f in (
        "t",
        "x",
        "y",
        "z",
        "pitch",
        "tilt",
        "wheel_speed",
        "normal_forces",
        "vertical_forces",
        "torque",
        "current",
        "wheel_z",
        "psi",
        "spring_moment",
    ):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    if duration > 4:
        assert b.climbed and len(b.t) > 4096


def test_simulate_is_mj_step_with_its_controls_and_friction():
    """Replaying the ctrl and wheel friction simulate used at each step through a bare
    mj_step loop from scenario_model reproduces its trajectory exactly: the loop adds
    nothing to the physics but the motor torques, the friction coefficients and the
    spring moment (zero here)."""
    from rbtools.dynamics import wheel_names
    from rbtools.dynamics.simulate import scenario_model

    rv = rb.Rover.paper(spring_preload=0.0, spring_k=0.0)
    m, d = scenario_model(rv, "front", (0.55, 0.5), FAST)
    ctrl, mu = [], []
    gids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"g_{w}") for w in wheel_names("full")]
    state = {}

    def grab(m, d):
        ctrl.append(d.ctrl.copy())
        mu.append(m.geom_friction[gids, 0].copy())
        state["qpos"], state["qvel"] = d.qpos.copy(), d.qvel.copy()

    res = rb.simulate(
        rv, "front", (0.55, 0.5), duration=0.4, params=FAST, record_dt=FAST.timestep, callback=grab
    )
    assert np.ptp(np.asarray(mu)) > 0.01  # the coefficients did move
    for j in range(1, len(res.t)):
        d.ctrl[:] = ctrl[j]
        m.geom_friction[gids, 0] = mu[j]
        mujoco.mj_step(m, d)
    np.testing.assert_array_equal(d.qpos, state["qpos"])
    np.testing.assert_array_equal(d.qvel, state["qvel"])


def test_vectorised_slip_speeds_match_mj_objectVelocity():
    """One pass over the contacts gives each wheel's largest slip speed as a per-wheel
    mj_objectVelocity does."""
    from rbtools.dynamics.model import active_contacts, slip_speeds
    from rbtools.dynamics.simulate import start_pose

    rv = rb.Rover.paper()
    pose, terrain, _ = start_pose(rv, "front", params=FAST)
    h = build_model(rv, FAST, terrain, "full", 0.55)
    set_pose(h, rv, pose, "full")
    m, d = h.model, h.data
    d.ctrl[:] = 0.03  # push into the face, creep on the ground
    for _ in range(200):
        mujoco.mj_step(m, d)
    v = slip_speeds(h)
    want = np.zeros(6)
    vel = np.zeros(6)
    for w, i in zip(*active_contacts(h)[:2]):
        mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, int(h.wheel_bodies[w]), vel, 0)
        c = d.contact[i]
        u = vel[3:] + np.cross(vel[:3], c.pos - d.xpos[h.wheel_bodies[w]])
        n = c.frame[:3]
        want[w] = max(want[w], np.linalg.norm(u - np.dot(u, n) * n))
    assert d.ncon > 6 and np.all(want > 1e-6)  # every wheel touches and creeps
    np.testing.assert_allclose(v, want, rtol=1e-12, atol=1e-15)


def test_loop_choice_and_fallback(monkeypatch, tmp_path):
    """loop="numpy"/"c"/"auto" (or $RBTOOLS_SIM_LOOP); without a compiler "auto" falls
    back to numpy with the reason and "c" raises; a one-sided spring runs in numpy."""
    from rbtools.dynamics import cloop

    with pytest.raises(ValueError, match="loop"):
        rb.simulate(rb.Rover.paper(), duration=0.01, loop="fast")
    monkeypatch.setenv("RBTOOLS_SIM_LOOP", "numpy")
    assert rb.simulate(rb.Rover.paper(), duration=0.01, params=FAST).meta["loop"] == "numpy"
    monkeypatch.delenv("RBTOOLS_SIM_LOOP")
    monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cloop, "find_compiler", lambda: None)
    info, fn = cloop.resolve("auto")
    assert info.name == "numpy" and "no C compiler" in info.reason and fn is None
    with pytest.raises(RuntimeError, match="no C compiler"):
        cloop.resolve("c")
    one_sided = rb.Rover.paper(spring_preload=0.002, spring_k=0.02, spring_one_sided=True)
    assert rb.simulate(one_sided, duration=0.01, params=FAST).meta["loop"] == "numpy"
