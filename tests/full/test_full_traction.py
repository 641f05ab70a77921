"""The least-friction contact forces of the whole rover (rbtools/full/traction.py,
derive/full.py traction_equilibrium): level ground, uniform slopes in every direction
(tan of the slope, the forces parallel to gravity), the balance by an independent sum,
mirror symmetry, the 2-D half rover on symmetric ground, uneven ground."""

import math
from pathlib import Path

import numpy as np
import pytest

import rbtools as rb
from rbtools.full.model import FullRover, full_pose, half_rover, slope_gravity
from rbtools.full.traction import full_traction_distribution
from rbtools.step.limits import traction_distribution

ROVERS = Path(__file__).resolve().parents[2] / "rovers"
FILES = ["paper_full", "osr", "curiosity_chrono", "sawppy"]
SPRUNG = FullRover.paper(track=0.25).with_(
    side=rb.Rover.paper(spring_preload=0.01, spring_k=0.02), cg=(0.004, 0.01, 0.03)
)


def _file(name: str) -> FullRover:
    return FullRover.from_toml(ROVERS / f"{name}.toml")


def _balance(rover: FullRover, pose, d) -> np.ndarray:
    """Force and moment of the whole rover and the joint moments of each side, summed
    here from the pose's points and the distribution's force vectors (independent of
    the generated equations), in units of the weight (and the weight times 1 m)."""
    sd = rover.side
    u = d.gravity
    Ww, Wb = sd.m_wheel * sd.g, rover.m_body * sd.g
    cr, sr = math.cos(pose.body_roll), math.sin(pose.body_roll)
    cp, spn = math.cos(pose.body_pitch), math.sin(pose.body_pitch)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, -spn], [0, 1, 0], [spn, 0, cp]])
    cg = np.array([0.0, 0.0, pose.D[:, 2].mean()]) + Rx @ Ry @ np.array(rover.cg)
    F = d.forces
    out = [*(F.sum(axis=0) + (Wb + 6 * Ww) * u)]
    out += [
        *(
            np.cross(pose.contacts, F).sum(0)
            + np.cross(pose.centres, Ww * u).sum(0)
            + np.cross(cg, Wb * u)
        )
    ]
    for k in range(2):
        i = slice(3 * k, 3 * k + 3)
        P, Q, f = pose.contacts[i], pose.centres[i], F[i]
        mb = np.cross(P[:2] - pose.E[k], f[:2]).sum(0) + np.cross(Q[:2] - pose.E[k], Ww * u).sum(0)
        out.append(mb[1] - d.spring_moment[k])
        mr = np.cross(P - pose.D[k], f).sum(0) + np.cross(Q - pose.D[k], Ww * u).sum(0)
        out.append(mr[1] + d.differential_torque)
    return np.array(out) / rover.weight


def _check(rover, pose, d):
    """Every distribution: balanced (generated rows and the independent sum), every
    wheel pressed, every ratio within mu_min, the force vectors the components."""
    assert np.abs(d.residual).max() < 1e-9
    assert np.abs(_balance(rover, pose, d)).max() < 1e-12
    assert (d.normal >= 0).all()
    assert d.ratio.max() == pytest.approx(d.mu_min, abs=1e-15)
    tang = np.hypot(d.longitudinal, d.lateral)
    np.testing.assert_allclose(tang, d.ratio * d.normal, atol=1e-12 * rover.weight)
    np.testing.assert_allclose(
        np.linalg.norm(d.forces, axis=1), np.hypot(d.normal, tang), rtol=1e-12
    )
    assert 0 <= d.gap <= 1e-9 * max(d.mu_min, 1.0)


@pytest.mark.parametrize("name", FILES)
def test_level_ground_needs_no_friction(name):
    """Flat ground, gravity straight down: no tangential force, mu_min = 0, the normal
    loads those of full_static_reactions (statically determinate)."""
    rover = _file(name)
    pose = full_pose(rover, np.zeros(6))
    d = full_traction_distribution(rover)
    _check(rover, pose, d)
    assert d.mu_min == 0 and d.binding == ()
    assert np.abs(d.longitudinal).max() < 1e-12 * rover.weight
    assert np.abs(d.lateral).max() < 1e-12 * rover.weight
    np.testing.assert_allclose(
        d.normal, rb.full_static_reactions(rover, pose).normal, atol=1e-9 * rover.weight
    )
    assert d.admissible(0.0)
    assert d.assumptions.weight == rover.weight


@pytest.mark.parametrize("name", FILES)
@pytest.mark.parametrize("azimuth", [0.0, math.pi / 2, 0.7, math.pi, -2.2])
@pytest.mark.parametrize("deg", [10.0, 20.0])
def test_uniform_slope_needs_tan_of_its_angle(name, azimuth, deg):
    """On a uniform slope of angle a in any direction (longitudinal, cross, diagonal) the
    least friction is tan(a): the sum of the wheels' tangential forces is W sin a, their
    normal forces W cos a, so no distribution does better, and the forces parallel to
    gravity reach it at every wheel (the unique optimum): checked both ways."""
    rover = _file(name)
    pose = full_pose(rover, np.zeros(6))
    g = slope_gravity(math.radians(deg), azimuth)
    d = full_traction_distribution(rover, pose, g)
    _check(rover, pose, d)
    ta = math.tan(math.radians(deg))
    assert d.mu_min == pytest.approx(ta, rel=1e-12)
    assert d.lower_bound == pytest.approx(ta, rel=1e-9)
    assert set(d.binding) == set(rb.full.FULL_WHEELS)
    R = rb.full_static_reactions(rover, pose, g)
    np.testing.assert_allclose(
        d.forces, R.normal[:, None] * -R.gravity[None], atol=1e-9 * rover.weight
    )
    assert d.admissible(ta) and not d.admissible(ta * (1 - 1e-6))
    # the pyramid |T|, |L| <= mu N needs only tan(a) max(|cos|, |sin|) of the direction
    p = full_traction_distribution(rover, pose, g, friction="pyramid")
    _check_pyramid(rover, pose, p)
    want = ta * max(abs(math.cos(azimuth)), abs(math.sin(azimuth)))
    assert p.mu_min == pytest.approx(want, rel=1e-8)


def _check_pyramid(rover, pose, p):
    assert np.abs(p.residual).max() < 1e-9
    assert np.abs(_balance(rover, pose, p)).max() < 1e-12
    assert (p.normal >= 0).all()
    lim = p.mu_min * p.normal + 1e-12 * rover.weight
    assert (np.abs(p.longitudinal) <= lim).all() and (np.abs(p.lateral) <= lim).all()


def _uneven(rover):
    h = np.array([0.2, 0.0, 0.1, 0.0, 0.15, 0.05]) * rover.side.r
    alpha = np.array([0.3, 0.0, 0.1, -0.1, 0.2, 0.0])
    return full_pose(rover, h, alpha), alpha


@pytest.mark.parametrize("name", FILES)
def test_uneven_ground_balances_and_beats_the_pyramid_bounds(name):
    """Uneven ground (local ground angles under the wheels): balanced, every wheel
    within mu_min; the pyramid needs no more than the cone and the cone no more than
    sqrt(2) times the pyramid; the gap to the lower bound within the tolerance."""
    rover = _file(name)
    pose, _ = _uneven(rover)
    d = full_traction_distribution(rover, pose)
    _check(rover, pose, d)
    p = full_traction_distribution(rover, pose, friction="pyramid")
    _check_pyramid(rover, pose, p)
    assert p.mu_min <= d.mu_min * (1 + 1e-9) <= math.sqrt(2) * p.mu_min * (1 + 1e-8)


def test_twisted_ground_needs_more_than_tan_of_its_mean_slope():
    """Left wheels on ground rising toward the rear, right on ground falling: the mean
    local slope is 0, but the normals disagree, so friction is needed (> 0)."""
    rover = _file("paper_full")
    alpha = np.array([0.15, 0.15, 0.15, -0.15, -0.15, -0.15])
    pose = full_pose(rover, np.zeros(6), alpha)
    d = full_traction_distribution(rover, pose)
    _check(rover, pose, d)
    assert d.mu_min > math.tan(abs(alpha.mean())) + 1e-3


def _mirror(v):
    v = np.asarray(v)
    return np.concatenate([v[3:], v[:3]])


@pytest.mark.parametrize("name", ["paper_full", "osr"])
def test_mirrored_ground_mirrors_the_answer(name):
    """The rover files are left-right symmetric: mirrored ground (left and right wheels
    swapped, gravity's y negated) needs the same friction; on a cross slope (unique
    optimum) the forces mirror too, lateral forces with their sign turned."""
    rover = _file(name)
    pose, alpha = _uneven(rover)
    hm, am = _mirror(pose.h), _mirror(alpha)
    a = full_traction_distribution(rover, pose)
    b = full_traction_distribution(rover, full_pose(rover, hm, am))
    assert b.mu_min == pytest.approx(a.mu_min, rel=1e-9)
    flat = full_pose(rover, np.zeros(6))
    g = slope_gravity(math.radians(12), 0.4)
    a = full_traction_distribution(rover, flat, g)
    b = full_traction_distribution(rover, flat, g * np.array([1.0, -1.0, 1.0]))
    np.testing.assert_allclose(b.normal, _mirror(a.normal), atol=1e-9 * rover.weight)
    np.testing.assert_allclose(b.longitudinal, _mirror(a.longitudinal), atol=1e-9 * rover.weight)
    np.testing.assert_allclose(b.lateral, -_mirror(a.lateral), atol=1e-9 * rover.weight)


def test_symmetric_ground_is_the_half_rovers_traction_distribution():
    """The same profile under both sides: the whole rover needs the friction of the 2-D
    half rover with half the body (design.traction_distribution; its centre of mass at
    the pivots' height, which the half rover assumes) and no lateral force."""
    rover = SPRUNG.with_(cg=(0.004, 0.0, 0.0))
    h, al = (0.01, 0.0, 0.005), (0.2, 0.0, 0.1)
    pose = full_pose(rover, h + h, al + al)
    d = full_traction_distribution(rover, pose)
    _check(rover, pose, d)
    half = half_rover(rover)
    # the whole rover's tangential forces take either sign: the half rover's "brake"
    t = traction_distribution(half, rb.solve_pose(half, h, al), drives="brake")
    assert d.mu_min == pytest.approx(t.ratio, rel=1e-8)  # both to their bisection tolerance
    assert np.abs(d.lateral).max() < 1e-9 * rover.weight


def test_offset_centre_of_mass_and_spring_balance():
    """A centre of mass off the middle and a preloaded spring on a diagonal slope:
    still tan(a), and the springs' moments are those of full_static_reactions."""
    pose = full_pose(SPRUNG, np.zeros(6))
    g = slope_gravity(math.radians(8), 1.0)
    d = full_traction_distribution(SPRUNG, pose, g)
    _check(SPRUNG, pose, d)
    assert d.mu_min == pytest.approx(math.tan(math.radians(8)), rel=1e-12)
    np.testing.assert_allclose(
        d.spring_moment, rb.full_static_reactions(SPRUNG, pose, g).spring_moment
    )


def test_bad_input_is_refused():
    rover = _file("paper_full")
    with pytest.raises(ValueError, match="rover must be a FullRover"):
        full_traction_distribution(rb.Rover.paper())
    with pytest.raises(ValueError, match="pose must be a FullPose"):
        full_traction_distribution(rover, pose=np.zeros(6))
    with pytest.raises(ValueError, match="gravity"):
        full_traction_distribution(rover, gravity=(0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="gravity"):
        full_traction_distribution(rover, gravity=(0.0, math.nan, -1.0))
    with pytest.raises(ValueError, match="friction must be one of"):
        full_traction_distribution(rover, friction="disc")
    with pytest.raises(ValueError, match="rtol"):
        full_traction_distribution(rover, rtol=0.0)
    with pytest.raises(ValueError, match="max_cuts"):
        full_traction_distribution(rover, max_cuts=-1)
    with pytest.raises(ValueError, match="mu must be"):
        full_traction_distribution(rover).admissible(math.inf)
    # beyond the tip-over slope no distribution keeps every wheel pressed
    with pytest.raises(ValueError, match="keeps every wheel pressed"):
        full_traction_distribution(rover, gravity=slope_gravity(math.radians(70), math.pi / 2))
