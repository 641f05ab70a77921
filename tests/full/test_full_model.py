"""The whole rover in 3-D (derive/full.py, rbtools/full/model.py; issue 13's first part):
flat ground against the half rover, force and moment balance by an independent sum,
uniform cross slopes against the rigid-body law, and the differential."""

import math

import numpy as np
import pytest

import rbtools as rb
from rbtools.full.model import FULL_WHEELS, FullRover, full_pose, slope_gravity, tip_over

ROVERS = [
    FullRover.paper(track=0.2),
    FullRover.paper(track=0.3).with_(cg=(0.004, 0.0, 0.02)),
    FullRover(
        side=rb.Rover.paper(L2=0.08, m_wheel=0.1, spring_k=0.02, spring_preload=0.01),
        track=(0.22, 0.26, 0.24),
        m_body=1.7,
        cg=(-0.003, 0.0, 0.05),
    ),
]


@pytest.mark.parametrize("e", [0.0, 0.004, -0.006])
@pytest.mark.parametrize("preload", [0.0, 0.0135])
def test_flat_ground_is_two_half_rovers(e, preload):
    """On flat ground each side carries the half rover's loads with half the body
    (its eccentricity e = cg_x), to 1e-9 N, left equal to right."""
    side = rb.Rover.paper(e=e, spring_preload=preload, spring_k=0.02)
    full = FullRover(side=side, track=0.25, m_body=2 * side.m_body, cg=(e, 0.0, 0.03))
    R = rb.full_static_reactions(full, rb.full_pose(full, np.zeros(6)))
    half = rb.static_reactions(side, rb.solve_pose(side, (0, 0, 0)))
    np.testing.assert_allclose(R.normal[:3], half.vertical, atol=1e-9)
    np.testing.assert_allclose(R.normal[3:], half.vertical, atol=1e-9)
    assert R.normal.sum() == pytest.approx(full.weight, rel=1e-12)


def _residuals(rover: FullRover, pose, R):
    """Force and moment balance of the whole rover and of each bogie and side, summed
    here from the pose's points (independent of the generated equations)."""
    sd = rover.side
    u = R.gravity
    n = -u
    Ww, Wb = sd.m_wheel * sd.g, rover.m_body * sd.g
    # body centre of mass in the rover frame: roll about x, then pitch about the rolled y
    cr, sr = math.cos(pose.body_roll), math.sin(pose.body_roll)
    cp, spn = math.cos(pose.body_pitch), math.sin(pose.body_pitch)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, -spn], [0, 1, 0], [spn, 0, cp]])
    cg = np.array([0.0, 0.0, pose.D[:, 2].mean()]) + Rx @ Ry @ np.array(rover.cg)
    F = R.normal[:, None] * n
    force = F.sum(axis=0) + (Wb + 6 * Ww) * u
    moment = (
        np.cross(pose.contacts, F).sum(axis=0)
        + np.cross(pose.centres, Ww * u).sum(axis=0)
        + np.cross(cg, Wb * u)
    )
    out = [*force, *moment]
    for k in range(2):
        idx = slice(3 * k, 3 * k + 3)
        P, Q, f = pose.contacts[idx], pose.centres[idx], F[idx]
        mb = np.cross(P[:2] - pose.E[k], f[:2]).sum(0) + np.cross(Q[:2] - pose.E[k], Ww * u).sum(0)
        out.append(mb[1] - R.spring_moment[k])
        mr = np.cross(P - pose.D[k], f).sum(0) + np.cross(Q - pose.D[k], Ww * u).sum(0)
        out.append(mr[1] + R.differential_torque)
    return np.array(out)


@pytest.mark.parametrize("rover", ROVERS)
def test_every_balance_holds_on_random_terrain(rover):
    rng = np.random.default_rng(13)
    n = 0
    for _ in range(200):
        h = rng.uniform(0.0, 0.03, 6)
        g = slope_gravity(rng.uniform(0, 0.4), rng.uniform(-math.pi, math.pi))
        try:
            pose = rb.full_pose(rover, h)
        except ValueError:
            continue
        R = rb.full_static_reactions(rover, pose, g)
        assert np.abs(_residuals(rover, pose, R)).max() < 1e-9
        n += 1
    assert n > 100


@pytest.mark.parametrize("rover", ROVERS[:2])  # one track: the closed form below
@pytest.mark.parametrize("deg", [5, 12, 25, 40])
def test_cross_slope_follows_the_rigid_body_law(rover, deg):
    """On a uniform cross slope the suspension does not articulate and the load moves
    across as for a rigid body: with every contact at z = 0 the centre of pressure lies
    below the combined centre of mass along gravity, so with equal tracks the downhill
    side carries W (1/2 + (y_c + z_c tan s) / t) (an independent calculation)."""
    s = math.radians(deg)
    pose = rb.full_pose(rover, np.zeros(6))
    assert pose.body_pitch == pytest.approx(0, abs=1e-12)
    assert pose.body_roll == pytest.approx(0, abs=1e-12)
    R = rb.full_static_reactions(rover, pose, slope_gravity(s, math.pi / 2))  # falls left
    sd, W, t = rover.side, rover.weight, rover.track
    m = rover.m_body + 6 * sd.m_wheel
    zc = (rover.m_body * (pose.D[0, 2] + rover.cg[2]) + 6 * sd.m_wheel * sd.r) / m
    yc = rover.m_body * rover.cg[1] / m
    left = W * (0.5 + (yc + zc * math.tan(s)) / t)
    assert R.normal[:3].sum() == pytest.approx(left, rel=1e-9)
    assert R.normal[3:].sum() == pytest.approx(W - left, rel=1e-9)


@pytest.mark.parametrize("rover", ROVERS[:2])
def test_lateral_tip_over_near_the_rigid_body_angle(rover):
    """The first wheel to lift on a cross slope is on the uphill side, at or before the
    slope where the whole uphill side unloads (tan s = t / (2 z_c)): the side's load
    is shared unevenly among its wheels (a few degrees earlier with the centre of mass
    off the pivot)."""
    pose = rb.full_pose(rover, np.zeros(6))
    sd = rover.side
    m = rover.m_body + 6 * sd.m_wheel
    zc = (rover.m_body * (pose.D[0, 2] + rover.cg[2]) + 6 * sd.m_wheel * sd.r) / m
    rigid = math.atan(rover.track / 2 / zc)
    for direction, uphill in (("left", "_R"), ("right", "_L")):
        t = tip_over(rover, direction)
        assert t.wheel.endswith(uphill)
        assert t.angle <= rigid + 1e-9 and t.angle > rigid - math.radians(5.0)
        assert rb.tip_over_angle(rover, direction) == t.angle


def test_longitudinal_limits_are_the_half_rovers_slope_limits():
    """Forward and backward the first wheel to unload is a bogie wheel, at the half
    rover's slope limits (Fig. 10 with wheel masses, forces at the contacts)."""
    from rbtools.statics import slope_limits

    full = FullRover.paper()
    lo, hi = slope_limits(full.side, "wheels", "contact")
    fwd, back = tip_over(full, "forward"), tip_over(full, "backward")
    assert fwd.angle == pytest.approx(hi, abs=1e-7) and fwd.wheel[0] == "B"
    assert back.angle == pytest.approx(-lo, abs=1e-7) and back.wheel[0] == "B"


@pytest.mark.parametrize("i", range(6))
def test_body_pitch_is_the_mean_of_the_rockers(i):
    """One wheel raised: the bar differential sets the body pitch to the mean of the two
    rockers' pitch; the weight is still carried in full."""
    full = ROVERS[2]
    h = np.zeros(6)
    h[i] = 0.02
    pose = rb.full_pose(full, h)
    assert pose.body_pitch == pytest.approx(pose.rocker.mean(), abs=1e-12)
    R = rb.full_static_reactions(full, pose)
    assert R.normal.sum() == pytest.approx(full.weight, rel=1e-12)
    other = slice(3, 6) if i < 3 else slice(0, 3)
    assert pose.rocker[0 if i >= 3 else 1] == pytest.approx(0.0, abs=1e-12)  # untouched side
    assert R.valid and not np.any(R.lifted_off[other])


def test_bad_input_is_refused():
    full = FullRover.paper()
    with pytest.raises(ValueError, match="h must have 6 entries"):
        rb.full_pose(full, [0, 0, 0])
    with pytest.raises(ValueError, match="wheel C_R must be finite"):
        rb.full_pose(full, [0, 0, 0, 0, 0, math.nan])
    with pytest.raises(ValueError, match="right side: wheel C unreachable"):
        rb.full_pose(full, [0, 0, 0, 0, 0, 0.3])
    with pytest.raises(ValueError, match="gravity"):
        rb.full_static_reactions(full, rb.full_pose(full, np.zeros(6)), (0, 0, 1))
    with pytest.raises(ValueError, match="direction"):
        rb.tip_over_angle(full, "sideways")
    with pytest.raises(ValueError, match="track"):
        FullRover(track=-0.1)
    assert FULL_WHEELS == ("A_L", "B_L", "C_L", "A_R", "B_R", "C_R")


# -- stability (force-angle measure) and skid steering --------------------------------------
def test_force_angle_margin_vanishes_at_the_rigid_tip_over_slope():
    """Flat ground: the support polygon is the four corner wheels, and the lateral
    force-angle margin equals the rigid-body tip-over slope atan(t / (2 z_c)); on a
    cross slope the margin falls by the slope and changes sign there, about the
    downhill edge (Papadopoulos and Rey, 1996)."""
    from rbtools.full.model import centre_of_mass, stability

    full = FullRover.paper(track=0.2)
    pose = rb.full_pose(full, np.zeros(6))
    st = stability(full, pose)
    assert set(st.support) == {"A_L", "C_L", "A_R", "C_R"}
    zc = centre_of_mass(full, pose)[2]
    rigid = math.atan(0.1 / zc)
    assert st.angles["A_L-C_L"] == pytest.approx(rigid, abs=1e-12)
    for deg in (10, 30, 47):
        s = stability(full, pose, slope_gravity(math.radians(deg), math.pi / 2))
        assert s.axis == "A_L-C_L" and s.margin == pytest.approx(rigid - math.radians(deg))
    assert stability(full, pose, slope_gravity(rigid + 0.01, math.pi / 2)).margin < 0


def test_the_centre_of_mass_is_the_generated_full_pose_output():
    """The body's centre of mass is its cg turned by the body's roll about x, then its
    pitch about the rolled y, from the pivots' midpoint; the whole rover's adds the
    wheel-motor units at their centres (generated full_pose)."""
    from rbtools.full.model import centre_of_mass

    full = FullRover.paper().with_(cg=(0.012, -0.006, 0.035), m_body=1.7, pivot_track=0.16)
    pose = rb.full_pose(full, [0.02, 0.01, 0.0, 0.0, 0.015, 0.005])
    cr, sr = math.cos(pose.body_roll), math.sin(pose.body_roll)
    cp, sp = math.cos(pose.body_pitch), math.sin(pose.body_pitch)
    Rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    Ry = np.array([[cp, 0.0, -sp], [0.0, 1.0, 0.0], [sp, 0.0, cp]])
    body = np.array([0.0, 0.0, pose.D[:, 2].mean()]) + Rx @ Ry @ np.array(full.cg)
    mw = full.side.m_wheel
    whole = (full.m_body * body + mw * pose.centres.sum(axis=0)) / (full.m_body + 6 * mw)
    np.testing.assert_allclose(pose.body_cg, body, rtol=0, atol=1e-15)
    np.testing.assert_allclose(pose.centre_of_mass, whole, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(centre_of_mass(full, pose), pose.centre_of_mass)
    heavier = full.with_(m_body=3.0)
    assert centre_of_mass(heavier, pose)[2] == pytest.approx(
        (3.0 * body[2] + mw * pose.centres[:, 2].sum()) / (3.0 + 6 * mw), abs=1e-15
    )


def test_turning_resistance_falls_with_the_preload():
    """The paper's next step: the preload moves load from the front and rear wheels to
    the middle ones, so the lateral friction that resists a skid-steer turn falls."""
    from rbtools.full.model import preload_schedule, turning

    full = FullRover.paper(track=0.2)
    moments = [
        turning(full.with_(side=full.side.with_(spring_preload=M)), 0.5, 0.6).resisting
        for M in (0.0, 0.01, 0.02, 0.04)
    ]
    assert all(b < a for a, b in zip(moments, moments[1:]))
    t0 = turning(full, 0.5, 0.6)
    # by hand: every wheel at |x - x0| with mu N, the drives at f N times the half track
    x = rb.full_pose(full, np.zeros(6)).contacts[:, 0]
    assert t0.resisting == pytest.approx(0.5 * np.sum(t0.normal * np.abs(x - t0.centre_x)))
    assert t0.available == pytest.approx(0.6 * t0.normal.sum() * 0.1)
    sch = preload_schedule(full, 0.5, 0.6, preload_bounds=(0.0, 0.3))
    assert sch.resisting_turn <= moments[-1] and sch.turn > 0.04
    assert sch.climb is not None and sch.resisting_climb >= sch.resisting_turn
    with pytest.raises(ValueError, match="mu_lat"):
        turning(full, -1.0, 0.6)


def test_tip_over_finds_the_first_loss_in_oblique_directions():
    """Ground falling at 135 deg: wheel A_L's load vanishes near 47.4 deg and comes back
    near 50.3 deg; tip_over reports the first loss (a scan before the bisection), and
    the load just below it is positive everywhere."""
    full = FullRover.paper()
    t = tip_over(full, math.radians(135))
    assert t.degrees == pytest.approx(47.41, abs=0.05) and t.wheel == "A_L"
    pose = rb.full_pose(full, np.zeros(6))
    for a in np.linspace(0, t.angle * (1 - 1e-6), 60):
        Z = rb.full_static_reactions(full, pose, slope_gravity(a, math.radians(135))).normal
        assert Z.min() > 0


def test_preload_schedule_default_range_ends_where_a_wheel_reaches_its_least_load():
    from rbtools.full.model import preload_schedule

    full = FullRover.paper()
    sch = preload_schedule(full, 0.5, 0.6)
    assert 0.1 < sch.turn < 0.33  # inside the range, not at a fixed 0.1 N*m bound
    rv = full.with_(side=full.side.with_(spring_preload=sch.turn))
    Z = rb.full_static_reactions(rv, rb.full_pose(rv, np.zeros(6))).normal
    assert Z.min() >= sch.min_load - 1e-9


@pytest.mark.parametrize("radius", [0.0, 0.05, 0.5, -0.5, 5.0])
def test_turning_on_a_radius_symmetric_rover(radius):
    """Symmetric paper rover on flat ground, written out here: the lateral Coulomb forces
    balance at the middle wheels' x, so the resisting moment is mu_lat (N_A |x_A - x_B| +
    N_C |x_C - x_B|) summed over both sides at every radius (Coulomb friction does not
    see the sliding speed); the balanced drives give f y_B W; the drive power per unit
    yaw rate equals the resisting moment; on a radius beyond the half track the inner
    side brakes."""
    from rbtools.full.model import turning

    fr = FullRover.paper()
    t = turning(fr, 0.5, 0.6, radius=radius)
    pose = full_pose(fr, np.zeros(6))
    N, x = t.normal, pose.contacts[:, 0]
    xB = x[1]
    hand = 0.5 * sum(N[i] * abs(x[i] - xB) for i in range(6))
    assert t.centre_x == pytest.approx(xB, abs=1e-15)
    assert t.resisting == pytest.approx(hand, rel=1e-12)
    assert t.available == pytest.approx(0.6 * fr.half_tracks[1] * fr.weight, rel=1e-12)
    assert t.power == pytest.approx(t.resisting, rel=1e-12)
    assert abs(t.drives.sum()) < 1e-12 and (np.abs(t.drives) <= 0.6 * N + 1e-12).all()
    y = fr.half_tracks[1]
    inner = slice(0, 3) if radius >= 0 else slice(3, 6)
    outer = slice(3, 6) if radius >= 0 else slice(0, 3)
    assert t.braking[inner].all() == (abs(radius) > y)
    assert not t.braking[outer].any()
    s = 1.0 if radius >= 0 else -1.0
    assert t.speed == pytest.approx(s * (radius - pose.contacts[:, 1]), abs=1e-15)


@pytest.mark.parametrize(
    "name, cg_y", [("paper_full", 0.03), ("osr", 0.0), ("curiosity_chrono", 0.1)]
)
@pytest.mark.parametrize("radius", [0.0, 2.0, -0.3])
def test_turning_available_is_the_balanced_drives_lp(name, cg_y, radius):
    """The available yaw moment is the optimum of the linear programme max sum c_i F_i
    (c_i = -y_i turning left, +y_i right), |F_i| <= f N_i, sum F_i = 0, solved here by
    scipy's linprog (an independent method); the drives returned meet the resisting
    moment within grip and in balance."""
    from scipy.optimize import linprog

    from rbtools.full.model import turning

    fr = FullRover.from_toml(f"rovers/{name}.toml")
    fr = fr.with_(cg=(fr.cg[0], cg_y, fr.cg[2]))
    t = turning(fr, 0.3, 0.6, radius=radius)
    y = full_pose(fr, np.zeros(6)).contacts[:, 1]
    c = -y if radius >= 0 else y
    u = 0.6 * t.normal
    lp = linprog(-c, A_eq=np.ones((1, 6)), b_eq=[0.0], bounds=list(zip(-u, u)), method="highs")
    assert lp.status == 0
    assert t.available == pytest.approx(-lp.fun, rel=1e-9)
    assert abs(t.drives.sum()) < 1e-9 * fr.weight
    assert float(c @ t.drives) == pytest.approx(t.resisting, rel=1e-9)
    if t.can_turn:
        assert (np.abs(t.drives) <= u + 1e-12).all()


def test_turning_radius_must_be_finite():
    from rbtools.full.model import turning

    for bad in (math.inf, math.nan, "1"):
        with pytest.raises(ValueError, match="radius"):
            turning(FullRover.paper(), 0.5, 0.6, radius=bad)
