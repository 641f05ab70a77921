"""Static reactions: Eq. 1, Tables II-V, Fig. 10, and equilibrium invariants."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.kernels.artifacts import function
from rbtools.report import paper_values as P
from rbtools.spring import spring_moment
from rbtools.statics import eq1_flat_reactions, line_factor, loads, slope_limits


def _table_cases():
    for name, (h, a, _, R) in P.TABLE_II.items():
        yield name, [x / 1000 for x in h], [math.radians(x) for x in a], R
    yield "IV", [x / 1000 for x in P.TABLE_IV[0]], [0, 0, 0], P.TABLE_IV[3]
    yield "V", [x / 1000 for x in P.TABLE_V[0]], [0, 0, 0], P.TABLE_V[3]


def _pose(rover, name):
    for n, h, a, R in _table_cases():
        if n == name:
            return rb.solve_pose(rover, h, a), R
    kind, a, _, R = P.TABLE_III[name]
    if kind == "slope":
        return rb.pose_on_profile(rover, rb.Profile.slope(math.radians(a)), 0.0), R
    return rb.solve_pose(rover, (0, 0, 0), [math.radians(a)] * 3), R


ALL = [c[0] for c in _table_cases()] + list(P.TABLE_III)


@pytest.mark.parametrize("name", ALL)
def test_tables_II_to_V_reactions_with_the_papers_effective_mass(rover_tables, name):
    """Tables II-V: the printed reactions (summing to ~6.66 N) follow from the wheel-mass
    model with 0.0595 kg per wheel-motor unit and the reactions through the centres."""
    pose, R = _pose(rover_tables, name)
    got = rb.static_reactions(rover_tables, pose, mass_model="wheels", line="centre").vertical
    assert got == pytest.approx(R, abs=0.011)


@pytest.mark.parametrize("name", ALL)
def test_tables_with_the_stated_masses_share_the_load_alike(rover, name):
    """With the stated 0.052 kg (W = 6.435 N) the shares of the weight agree within 1 %."""
    pose, R = _pose(rover, name)
    got = np.array(rb.static_reactions(rover, pose, line="centre").vertical)
    assert got.sum() == pytest.approx(rover.weight, rel=1e-12)
    assert got / got.sum() == pytest.approx(np.array(R) / sum(R), abs=0.01)


def test_table_III_c_needs_reactions_through_the_centres(rover_tables):
    """On wavy ground (equal heights, alpha = 20 deg) only line='centre' gives the
    printed equal loads; through the contact points they differ by ~0.9 N."""
    pose, R = _pose(rover_tables, "III c")
    c = rb.static_reactions(rover_tables, pose, line="centre").vertical
    k = rb.static_reactions(rover_tables, pose, line="contact").vertical
    assert c == pytest.approx(R, abs=0.01)
    assert max(abs(a - b) for a, b in zip(k, R)) > 0.3


@pytest.mark.parametrize("e_mm", [-20, -5, 0, 10, 30])
def test_eq1_eccentric_payload(rover, e_mm):
    """Eq. (1) on flat ground with the whole mass at D: the general model agrees to the
    0.09 mm by which D misses the vertical of B in Table I's geometry."""
    rv = rover.with_(e=e_mm / 1000)
    pose = rb.solve_pose(rv, (0, 0, 0))
    got = rb.static_reactions(rv, pose, mass_model="body").vertical
    assert got == pytest.approx(eq1_flat_reactions(rv), abs=0.01)


def test_eccentricity_toward_A_loads_the_bogie(rover):
    pose = rb.solve_pose(rover, (0, 0, 0))
    r0 = rb.static_reactions(rover, pose).vertical
    r1 = rb.static_reactions(rover.with_(e=0.01), pose).vertical
    assert r1[0] > r0[0] and r1[1] > r0[1] and r1[2] < r0[2]


def _equilibrium_residual(rover, pose, Z, mass_model, line):
    """Residuals of the general 4x6 equilibrium for vertical forces (0, Z_i)."""
    Mk = spring_moment(rover, pose.psi)
    M, b = function("equilibrium")(
        rover.geometry, (pose.theta1, pose.theta4), pose.alpha, line_factor(line),
        loads(rover, mass_model), Mk,
    )  # fmt: skip
    M = np.asarray(M).reshape(6, 4).T
    a = np.array(pose.alpha)
    x = np.concatenate([np.array(Z) * np.cos(a), -np.array(Z) * np.sin(a)])  # N, T
    return M @ x - np.asarray(b).ravel()


@settings(max_examples=150, deadline=None)
@given(
    h=st.tuples(*[st.floats(-0.03, 0.03)] * 3),
    a=st.tuples(*[st.floats(-0.4, 0.4)] * 3),
    e=st.floats(-0.02, 0.02),
    preload=st.floats(-0.02, 0.02),
    k=st.floats(0, 0.05),
    mass_model=st.sampled_from(["wheels", "body"]),
    line=st.sampled_from(["centre", "contact"]),
)
def test_invariants(rover, h, a, e, preload, k, mass_model, line):
    """Vertical forces sum to the weight; the general equilibrium (force and both moment
    balances) holds to round-off for the solved reactions."""
    rv = rover.with_(e=e, spring_preload=preload, spring_k=k)
    try:
        pose = rb.solve_pose(rv, h, a)
    except ValueError:
        return
    res = rb.static_reactions(rv, pose, mass_model, line, on_liftoff="report")
    assert sum(res.vertical) == pytest.approx(rv.weight, rel=1e-12)
    resid = _equilibrium_residual(rv, pose, res.vertical, mass_model, line)
    assert np.abs(resid).max() < 1e-12
    assert res.valid == all(z >= 0 for z in res.vertical)


def test_symmetric_case_is_symmetric(rover):
    """A uniform slope of +a and -a, body model through the contacts: A and B swap
    roles about E's vertical only when mirrored; on flat ground A and B carry the same."""
    pose = rb.solve_pose(rover, (0, 0, 0))
    Z = rb.static_reactions(rover, pose, "body", "contact").vertical
    assert Z[0] == pytest.approx(Z[1], abs=1e-12)
    # the bogie is symmetric (L1 = L2): raising the whole bogie keeps A and B equal
    pose2 = rb.solve_pose(rover, (0.01, 0.01, 0.0))
    Z2 = rb.static_reactions(rover, pose2, "wheels", "centre").vertical
    assert Z2[0] == pytest.approx(Z2[1], abs=1e-12)


def test_spring_preload_unloads_A_and_C_loads_B(rover):
    pose = rb.solve_pose(rover, (0, 0, 0))
    r0 = rb.static_reactions(rover, pose).vertical
    r1 = rb.static_reactions(rover.with_(spring_preload=0.01), pose).vertical
    assert r1[0] < r0[0] and r1[2] < r0[2] and r1[1] > r0[1]


def test_lift_off_is_an_error_not_a_negative_force(rover):
    pose = rb.solve_pose(rover, (0, 0, 0))
    heavy_spring = rover.with_(spring_preload=0.5)
    with pytest.raises(rb.LiftOffError, match="wheel"):
        rb.static_reactions(heavy_spring, pose)
    rep = rb.static_reactions(heavy_spring, pose, on_liftoff="report")
    assert not rep.valid and rep.lifted_off


def test_bad_options(rover):
    pose = rb.solve_pose(rover, (0, 0, 0))
    with pytest.raises(ValueError, match="mass_model"):
        rb.static_reactions(rover, pose, mass_model="all")
    with pytest.raises(ValueError, match="line"):
        rb.static_reactions(rover, pose, line="middle")


def test_fig10_slope_limits_are_where_E_is_above_a_contact_point(rover):
    """Fig. 10(a): whole mass at D, reactions through the contact points; the range ends
    where the vertical through E passes through the contact point of A or B."""
    lo, hi = slope_limits(rover, mass_model="body", line="contact")
    for a in (lo, hi):
        pose = rb.pose_on_profile(rover, rb.Profile.slope(a), 0.0)
        P_A = pose.A[0] + rover.r * math.sin(a)
        P_B = pose.B[0] + rover.r * math.sin(a)
        assert min(abs(pose.E[0] - P_A), abs(pose.E[0] - P_B)) < 1e-7


def test_fig10b_wheel_masses_widen_the_range(rover):
    """Fig. 10(b): with the wheel-motor masses at the wheels the range is larger."""
    lo_a, hi_a = slope_limits(rover, "body", "contact")
    lo_b, hi_b = slope_limits(rover, "wheels", "contact")
    assert lo_b < lo_a and hi_b > hi_a


def test_fig18_spring_shifts_the_range(rover):
    """Fig. 18: a 10 N*mm preload shrinks the range for negative slopes and widens it
    for positive ones (whole mass at D)."""
    lo_a, hi_a = slope_limits(rover, "body", "contact")
    lo_s, hi_s = slope_limits(rover.with_(spring_preload=0.010), "body", "contact")
    assert lo_s > lo_a and hi_s > hi_a


def test_flat_pose_only_needed_for_a_stiff_spring():
    """A rover whose flat pose does not exist (L3 = L4 = 20 mm: C cannot reach h_C = 0)
    stands where its loop closes; with k = 0 the spring needs no reference (issue 11),
    with k != 0 the error says why, and the batch masks the row instead of a NaN."""
    from rbtools.batch import reactions_batch

    rv = rb.Rover.paper(L3=0.02, L4=0.02)
    pose = rb.solve_pose(rv, (0, 0, 0.03))
    R = rb.static_reactions(rv, pose)
    assert sum(R.vertical) == pytest.approx(rv.weight, rel=1e-12)
    b = reactions_batch(rv, [(0, 0, 0.03)])
    assert b.valid[0] and b.vertical[0] == pytest.approx(R.vertical, abs=1e-12)
    stiff = rv.with_(spring_k=0.01)
    with pytest.raises(ValueError, match="needs its reference angle psi0"):
        rb.static_reactions(stiff, pose)
    b = reactions_batch(stiff, [(0, 0, 0.03)])
    assert b.reachable[0] and not b.valid[0]
    with pytest.raises(ValueError, match="row 0: the spring"):
        rb.static_reactions_batch(stiff, [(0, 0, 0.03), (0, 0, 0.03)])


def test_a_pose_that_is_not_a_pose_is_named(rover):
    """static_reactions(r, None) raised AttributeError 'NoneType' has no attribute 'psi'."""
    from rbtools.step.limits import traction_distribution

    with pytest.raises(TypeError, match="pose must be a Pose"):
        rb.static_reactions(rover, None)
    with pytest.raises(TypeError, match="pose must be a Pose"):
        traction_distribution(rover, (0.0, 0.0, 0.0))
