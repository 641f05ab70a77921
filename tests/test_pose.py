"""Loop closure (Eqs. 2-7) and the poses of Tables II-V."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.report import paper_values as P

ANGLES = ("theta1", "theta2", "theta3", "theta4", "psi")


def _check_angles(pose, printed, decimals=(1, 1, 1, 1, 1)):
    """Within 0.1 deg, or half a unit of the last printed digit where coarser."""
    got = pose.degrees()
    for k, want, d in zip(ANGLES, printed, decimals):
        assert got[k] == pytest.approx(want, abs=max(0.1, 0.5 * 10.0**-d)), k


@pytest.mark.parametrize("name", list(P.TABLE_II))
def test_table_II_poses(rover, name):
    h, a, angles, _ = P.TABLE_II[name]
    pose = rb.solve_pose(rover, [x / 1000 for x in h], [math.radians(x) for x in a])
    _check_angles(pose, angles)


@pytest.mark.parametrize("name", list(P.TABLE_III))
def test_table_III_poses(rover, name):
    kind, a, angles, _ = P.TABLE_III[name]
    if kind == "slope":
        pose = rb.pose_on_profile(rover, rb.Profile.slope(math.radians(a)), 0.0)
    else:
        pose = rb.solve_pose(rover, (0, 0, 0), [math.radians(a)] * 3)
    _check_angles(pose, angles)


def test_table_IV_and_V_poses(rover):
    for (h, a, angles, _), dec in (
        (P.TABLE_IV, P.TABLE_IV_DECIMALS),
        (P.TABLE_V, P.TABLE_V_DECIMALS),
    ):
        _check_angles(rb.solve_pose(rover, [x / 1000 for x in h], a), angles, dec)


def test_flat_pose_is_the_api_contract(rover):
    pose = rb.solve_pose(rover, (0, 0, 0))
    for k, v in zip(ANGLES, (45, 135, 144.07, 24.07, 20.93)):
        assert math.degrees(getattr(pose, k)) == pytest.approx(v, abs=0.005)


def _closure_residuals(rover, pose):
    """Eqs. 4 and 5 evaluated on the returned angles, and the link lengths."""
    h, a, r = pose.h, pose.alpha, rover.r
    zA, zB, zC = (hi + r * math.cos(ai) for hi, ai in zip(h, a))
    e4 = zA + rover.L1 * math.sin(pose.theta1) - zB - rover.L2 * math.sin(pose.theta2)
    e5 = zB + rover.L2 * math.sin(pose.theta2) + rover.L4 * math.sin(pose.theta4)
    e5 -= zC + rover.L3 * math.sin(pose.theta3)
    d = lambda p, q: math.dist(p, q)  # noqa: E731
    lengths = (
        d(pose.A, pose.E) - rover.L1,
        d(pose.B, pose.E) - rover.L2,
        d(pose.C, pose.D) - rover.L3,
        d(pose.E, pose.D) - rover.L4,
    )
    centres = (pose.A[1] - zA, pose.B[1] - zB, pose.C[1] - zC)
    return (e4, e5, *lengths, *centres)


@settings(max_examples=200, deadline=None)
@given(
    h=st.tuples(*[st.floats(-0.04, 0.04)] * 3),
    a=st.tuples(*[st.floats(-0.6, 0.6)] * 3),
)
def test_loop_closure_residual_is_zero(rover, h, a):
    try:
        pose = rb.solve_pose(rover, h, a)
    except ValueError as exc:
        assert "unreachable" in str(exc)
        return
    assert max(abs(x) for x in _closure_residuals(rover, pose)) < 1e-12
    assert pose.psi == pytest.approx(pose.theta1 - pose.theta4)  # Eq. 2
    assert pose.theta2 == pytest.approx(pose.theta1 + rover.gamma)
    assert pose.theta3 == pytest.approx(pose.theta4 + rover.beta)


def test_upper_branch_is_kept(rover):
    """Eqs. 6-7 have two roots each; the paper keeps E and D on the upper side."""
    pose = rb.solve_pose(rover, (0.01, 0.0, 0.02), (0.1, 0, -0.1))
    zE_low = pose.A[1] + rover.L1 * math.sin(pose.theta1_lower)
    assert pose.E[1] > zE_low
    zD_low = pose.E[1] + rover.L4 * math.sin(pose.theta4_lower)
    assert pose.D[1] > zD_low


@pytest.mark.parametrize(
    "h,alpha,match",
    [
        ((0.2, 0, 0), (0, 0, 0), "wheels A and B unreachable"),
        ((0, 0, 0.3), (0, 0, 0), "wheel C unreachable"),
        ((float("nan"), 0, 0), (0, 0, 0), "h for wheel A must be finite"),
        ((0, 0, 0), (0, float("inf"), 0), "alpha for wheel B must be finite"),
        ((0, 0, 0), (0, 0, 2.0), r"alpha for wheel C must satisfy"),
        ((0, 0), (0, 0, 0), "3 entries"),
    ],
)
def test_bad_input_names_wheel_and_condition(rover, h, alpha, match):
    with pytest.raises(ValueError, match=match):
        rb.solve_pose(rover, h, alpha)


def test_symmetric_bogie(rover):
    """Raising A and B by the same amount only translates the bogie vertically."""
    p0 = rb.solve_pose(rover, (0, 0, 0))
    p1 = rb.solve_pose(rover, (0.01, 0.01, 0.01))
    for k in ANGLES:
        assert getattr(p0, k) == pytest.approx(getattr(p1, k), abs=1e-12)


@pytest.mark.parametrize("angle_deg", [-25, -10, 0, 10, 25])
def test_pose_on_slope_is_the_flat_pose_rotated(rover, angle_deg):
    a = math.radians(angle_deg)
    pose = rb.pose_on_profile(rover, rb.Profile.slope(a), 0.0)
    flat = rb.solve_pose(rover, (0, 0, 0))
    assert pose.theta1 == pytest.approx(flat.theta1 + a, abs=1e-9)
    assert pose.theta4 == pytest.approx(flat.theta4 + a, abs=1e-9)


def test_pose_on_profile_wheels_rest_on_the_ground(rover):
    """Each wheel circle touches the profile and does not penetrate it."""
    prof = rb.Profile((-1, -0.05, 0.0, 0.08, 0.12, 1), (0.02, 0.02, 0.0, 0.0, 0.015, 0.015))
    for x in np.linspace(-0.12, 0.05, 9):
        pose = rb.pose_on_profile(rover, prof, float(x))
        for c in (pose.A, pose.B, pose.C):
            zc, _, _ = rb.pose.wheel_centre_height(prof, c[0], rover.r)
            assert c[1] == pytest.approx(zc, abs=1e-8)
        assert math.dist(pose.A, pose.B) == pytest.approx(rover.bogie_span, abs=1e-9)


def test_pose_on_profile_step_edge(rover):
    """A step lower than r ahead of wheel A: A rests on the edge with a contact angle."""
    h = 0.02
    x_face = -0.01
    pose = rb.pose_on_profile(rover, rb.Profile.step_ahead(x_face, h), x_face + 0.03)
    assert pose.h[0] == pytest.approx(h)
    assert -math.pi / 2 < pose.alpha[0] < 0
    assert math.dist(pose.A, (x_face, h)) == pytest.approx(rover.r, abs=1e-9)


@pytest.mark.parametrize("x", [0.9, 0.91, 0.9100000000000001, 1.0, 1.5, 2.2])
def test_pose_on_profile_beyond_the_last_step_is_flat(x):
    """On the flat top past a step (issue 10: x = 1.0 failed with "no bracketed root")
    the rover stands in its flat pose."""
    from rbtools.pose import Profile, pose_on_profile

    rover = rb.Rover.paper()
    pose = pose_on_profile(rover, Profile((-1, 0.3, 0.3, 2), (0, 0, 0.05, 0.05)), x)
    assert pose.psi == pytest.approx(rb.flat_pose(rover).psi, abs=1e-9)


@pytest.mark.parametrize("deg", [-89, -80, -75, -72, -71, -45, 45, 72, 80, 89])
def test_pose_on_steep_slopes(deg):
    """Steep uniform slopes (issue 11: -75 deg failed with "no bracketed root"): the rover
    stands rigid (the suspension does not articulate on a uniform slope), or, where the
    ground falls so steeply toward C that its wheels rest only on the loop closure's
    lower branch (beyond about -71.6 deg for the paper's rover), a clear refusal; never an
    articulated pose whose wheels are off the ground."""
    import math

    from rbtools.pose import Profile, pose_on_profile

    rover = rb.Rover.paper()
    a = math.radians(deg)
    if deg < -71.7:
        with pytest.raises(ValueError, match="lower branch"):
            pose_on_profile(rover, Profile.slope(a), 0.0)
        return
    pose = pose_on_profile(rover, Profile.slope(a), 0.0)
    assert pose.psi == pytest.approx(rb.flat_pose(rover).psi, abs=1e-7)
    assert pose.alpha == pytest.approx((a, a, a), abs=1e-9)
