"""Traction distribution (least friction), minimum friction and climbable step height."""

import math

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.kernels.artifacts import function
from rbtools.rover import h_max
from rbtools.spring import spring_moment
from rbtools.statics import loads
from rbtools.step.limits import climbable_height, min_friction, traction_distribution


def test_flat_ground_needs_no_friction(rover):
    d = traction_distribution(rover, rb.flat_pose(rover))
    assert d.ratio == 0.0
    assert sum(d.normal) == pytest.approx(rover.weight)


@settings(max_examples=25, deadline=None)
@given(angle=st.floats(-0.3, 0.3).filter(lambda a: abs(a) > 1e-3))
def test_uniform_slope_needs_tan_alpha_on_every_wheel(rover, angle):
    """Sum T / sum N = tan(alpha) for any equilibrium, so max ratio >= tan(alpha), reached
    by vertical wheel forces."""
    pose = rb.pose_on_profile(rover, rb.Profile.slope(angle), 0.0)
    d = traction_distribution(rover, pose, drives="brake")  # either slope sign
    # the secant stops at rtol 1e-11 of the ratios' scale (order 1): a few 1e-11 absolute,
    # 1e-8 relative at a slope of 2 mrad
    assert d.ratio == pytest.approx(abs(math.tan(angle)), rel=1e-8, abs=1e-10)
    assert set(d.binding) == {"A", "B", "C"}


def _system(rover, pose, angles, Mk, mass_model="wheels"):
    M, b = function("equilibrium")(
        rover.geometry, (pose.theta1, pose.theta4), angles, 1.0, loads(rover, mass_model), Mk
    )
    return np.asarray(M).reshape(6, 4).T, np.asarray(b).ravel()


def _lp_feasible(M, b, rho):
    """Independent check: is there x with M x = b, N >= 0, |T_i| <= rho N_i? (HiGHS LP)"""
    x = ca.SX.sym("x", 6)
    N, T = x[:3], x[3:]
    g = ca.vertcat(ca.mtimes(ca.DM(M), x) - ca.DM(b), rho * N - T, rho * N + T)
    S = ca.qpsol(
        "S",
        "highs",
        {"x": x, "f": 0, "g": g},
        {"highs": {"output_flag": False}, "error_on_fail": False},
    )
    S(lbx=[0, 0, 0, -ca.inf, -ca.inf, -ca.inf], lbg=[0] * 4 + [0] * 6, ubg=[0] * 4 + [ca.inf] * 6)
    return S.stats()["success"]


@pytest.mark.parametrize("wheel", ["A", "B", "C"])
@pytest.mark.parametrize("preload", [0.0, 0.02])
def test_step_phase_optimum_against_an_lp(rover, wheel, preload):
    rv = rover.with_(spring_preload=preload, spring_k=0.02)
    pose = rb.step_pose(rv, wheel, rv.r)
    angles = [0.0, 0.0, 0.0]
    angles["ABC".index(wheel)] = -math.pi / 2
    Mk = spring_moment(rv, pose.psi)
    d = traction_distribution(rv, pose, angles=angles)
    M, b = _system(rv, pose, angles, Mk)
    x = np.array([*d.normal, *d.tangential])
    assert np.abs(M @ x - b).max() < 1e-9
    assert min(d.normal) >= -1e-9
    assert max(d.ratios) == pytest.approx(d.ratio, rel=1e-6)
    assert _lp_feasible(M, b, d.ratio * (1 + 1e-6))
    assert not _lp_feasible(M, b, d.ratio * (1 - 1e-4))
    # min_friction's phase agrees (same pose and spring)
    assert min_friction(rv, phases=(wheel,)).friction == pytest.approx(d.ratio, rel=1e-9)


@pytest.mark.parametrize("f", [0.5, 0.55, 0.58])
def test_min_friction_at_the_min_preload_is_the_friction(rover, f):
    """Two formulations of one question: with the preload min_preload finds for friction f
    (drives free within their grip, 'best'), phase A needs exactly friction f."""
    M = rb.min_preload(rover, f, drive_rule="best", mass_model="body")
    need = min_friction(rover.with_(spring_preload=M), mass_model="body", phases=("A",))
    assert need.friction == pytest.approx(f, rel=1e-8)


def test_spring_lowers_the_friction_phase_a_needs(rover):
    without = min_friction(rover)
    with_spring = min_friction(rover.with_(spring_preload=0.0135, spring_k=0.02))
    assert with_spring.phases["A pressed"] < without.phases["A pressed"]
    assert without.binding == "A pressed"  # the first wheel is the critical phase (Sec. 6)
    assert without.friction == max(without.phases.values())


def test_against_step_is_feasible_with_the_optimal_drives(rover):
    need = min_friction(rover, mass_model="body")
    for label, d in need.distributions.items():
        wheel = label[0]
        drives = [0.0 if w == wheel else t for w, t in zip("ABC", d.tangential)]
        res = rb.against_step(rover, wheel, drives, need.friction * (1 + 1e-7), "body")
        assert res.feasible, (label, res.margins)


@pytest.mark.parametrize("f", [0.5, 0.55])
def test_climbable_height_is_the_edge_of_feasibility(rover, f):
    rv = rover.with_(spring_preload=0.0135, spring_k=0.02)
    c = climbable_height(rv, f, tol=1e-7)
    assert c.limited_by == "A pressed (grip)"
    assert 0 < c.height < rv.r
    below = min_friction(rv, step_height=c.height - 1e-6)
    above = min_friction(rv, step_height=c.height + 1e-6)
    assert below.friction <= f < above.friction


def test_high_friction_climb_is_limited_by_geometry(rover):
    c = climbable_height(rover, 1.0, tol=1e-7)
    assert "geometry" in c.limited_by
    assert c.height <= h_max(rover) == c.geometric_limit
    with pytest.raises(ValueError, match="too high"):
        rb.step_pose(rover, "C", c.height + 1e-6)


def test_more_friction_climbs_higher(rover):
    hs = [climbable_height(rover, f).height for f in (0.3, 0.45, 0.6)]
    assert hs[0] < hs[1] < hs[2]


def test_bad_friction(rover):
    with pytest.raises(ValueError, match="friction"):
        climbable_height(rover, -0.1)
    with pytest.raises(ValueError, match="phases"):
        min_friction(rover, phases=("D",))
