"""A wheel against a step (Eqs. 10-13, 17-19, 21): equilibrium and grip margins."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.kernels import backends
from rbtools.kernels.artifacts import function
from rbtools.rover import h_max
from rbtools.spring import psi0, spring_moment
from rbtools.statics import loads
from rbtools.step.contact import (
    against_step,
    face_angle,
    feasible_range,
    phase_sweep,
    unloading_drive,
)

PHASES = [("A", "bogie_forward"), ("B", "bogie_forward"), ("C", "bogie_forward"),
          ("C", "rocker_forward"), ("B", "rocker_forward"), ("A", "rocker_forward")]  # fmt: skip


def _residual(rover, res, mass_model):
    """General 4x6 equilibrium (horizontal, vertical, both moments) with the solved
    forces; the pressed wheel's force at its face angle."""
    j = "ABC".index(res.wheel)
    angles = [0.0, 0.0, 0.0]
    angles[j] = face_angle(rover, res.step_height, res.direction)
    M, b = function("equilibrium")(
        rover.geometry, (res.pose.theta1, res.pose.theta4), angles, 1.0,
        loads(rover, mass_model), res.spring_moment,
    )  # fmt: skip
    sign = 1.0 if res.direction == "bogie_forward" else -1.0
    x = np.array([*res.normal, *(sign * t for t in res.tangential)])
    return np.asarray(M).reshape(6, 4).T @ x - np.asarray(b).ravel()


@settings(max_examples=120, deadline=None)
@given(
    phase=st.sampled_from(PHASES),
    drive=st.tuples(*[st.floats(0, 2.0)] * 3),
    preload=st.floats(0, 0.02),
    k=st.floats(0, 0.05),
    mass_model=st.sampled_from(["wheels", "body"]),
    height=st.floats(0.01, 0.06),
)
def test_every_phase_is_in_equilibrium(rover, phase, drive, preload, k, mass_model, height):
    wheel, direction = phase
    rv = rover.with_(spring_preload=preload, spring_k=k)
    try:
        res = against_step(rv, wheel, drive, 0.5, mass_model, height, direction)
    except ValueError as exc:
        assert "step_height" in str(exc)
        return
    assert np.abs(_residual(rv, res, mass_model)).max() < 1e-10
    assert sum(res.vertical) == pytest.approx(rv.weight, rel=1e-9)  # vertical balance
    assert res.feasible == all(m >= 0 for m in res.margins.values())
    assert res.min_margin == min(res.margins.values())


def test_eq10_and_eq11_margins_in_phase_A(rover):
    """Eq. 10: R_AZ <= f (F_B + F_C); Eq. 11: F_B <= f R_BZ, F_C <= f R_CZ."""
    f, FB, FC = 0.7, 0.1, 0.5
    res = against_step(rover, "A", (0.0, FB, FC), f, "body")
    assert res.push == pytest.approx(FB + FC)  # R_AX = F_B + F_C
    assert res.margins["A grip"] == pytest.approx(f * (FB + FC) - res.vertical[0])
    assert res.margins["B grip"] == pytest.approx(f * res.vertical[1] - FB)
    assert res.margins["C grip"] == pytest.approx(f * res.vertical[2] - FC)


def test_pressed_wheels_own_drive_is_ignored(rover):
    a = against_step(rover, "A", (0.0, 0.1, 0.4), 0.5)
    b = against_step(rover, "A", (9.0, 0.1, 0.4), 0.5)
    assert a.vertical == b.vertical


def test_rocker_forward_mirrors_bogie_forward_for_a_mirror_rover():
    """A rover whose rocker and bogie are mirror images is symmetric: with the rocker
    forward, wheel C against the step behaves as A with the bogie forward."""
    # L1 = L2, gamma = 90 deg; a 'rocker' equal to the bogie mirrored is not a rocker-bogie,
    # so check the weaker invariant: forces balance and the face push equals the drives.
    rv = rb.Rover.paper()
    res = against_step(rv, "C", (0.2, 0.3, 0.0), 0.6, direction="rocker_forward")
    assert res.push == pytest.approx(0.5)
    assert res.pose.degrees()["psi"] == pytest.approx(math.degrees(rb.flat_pose(rv).psi))


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"wheel": "D"}, "wheel must be"),
        ({"drive": (0, 1)}, "3 entries"),
        ({"drive": (0, float("nan"), 0)}, "F_B must be finite"),
        ({"friction": -0.1}, "friction must be >= 0"),
        ({"step_height": -0.01}, "step_height"),
        ({"wheel": "B", "step_height": 0.2}, "step_height"),
        ({"direction": "sideways"}, "direction"),
    ],
)
def test_bad_input(rover, kwargs, match):
    args = {"wheel": "A", "drive": (0, 0.1, 0.2), "friction": 0.5, **kwargs}
    with pytest.raises(ValueError, match=match):
        against_step(rover, **args)


def test_phase_B_step_beyond_eq20_is_refused(rover):
    """Eq. 20: A cannot be on top while B touches the face above h_max."""
    hm = h_max(rover)
    against_step(rover, "B", (0, 0, 0.5), 0.5, step_height=0.99 * hm)
    with pytest.raises(ValueError, match="too high"):
        against_step(rover, "B", (0, 0, 0.5), 0.5, step_height=1.01 * hm)


# -- the printed closed forms as special cases of the general model ----------------------
def _xz(pose):
    """Centres and hinges (x, z) in m, as numpy arrays."""
    return (np.array(p) for p in (pose.A, pose.B, pose.C, pose.D, pose.E))


def test_eq12_eq13_phase_A_with_the_poses_own_lever_arms(rover):
    """Eqs. (12)-(13), Fig. 12: A against the face, whole weight at D, no spring: the
    rocker (R'_CZ, R'_EZ, R'_EX) and bogie (R'_BZ, R'_AZ, R'_AX) equilibria as printed,
    with the flat pose's own projections in place of L/3, 2L/3."""
    W, FB, FC = rover.weight, 0.3, 1.1
    s = against_step(rover, "A", (0.0, FB, FC), 0.5, "body")
    A, B, C, D, E = _xz(s.pose)
    r, L, h = rover.r, C[0] - E[0], E[1] - A[1]
    R_CZ = W * (D[0] - E[0]) / L + FC * (h + r) / L  # Eq. 12 (W/3 when D is above B)
    R_EZ = W - R_CZ  # Eq. 12
    R_BZ = (R_EZ * (E[0] - A[0] + r) + FB * r - FC * h) / (B[0] - A[0] + r)  # Eq. 13
    assert s.vertical == pytest.approx((R_EZ - R_BZ, R_BZ, R_CZ), abs=1e-12)
    assert s.push == pytest.approx(FB + FC, abs=1e-12)  # R'_AX = F_B + F_C
    # the paper's rounding L/3 (D above B) is within 0.3 % of the pose's own lever arm
    assert (D[0] - E[0]) == pytest.approx(L / 3, rel=3e-3)


def test_eq15_spring_terms_are_the_exact_preload_coefficients(rover):
    """Eq. (15): d R_CZ/d M_k0 = -1/L, d R_BZ/d M_k0 = (4L + 3r)/(L (2L + 3r)),
    d R_AZ/d M_k0 = -2/(2L + 3r), from the exact affine map, and by finite differences of
    against_step; exact with the pose's lever arms, within 0.3 % with the printed L/3."""
    resp = rb.step_response(rover, "A", "body")
    A, B, C, D, E = _xz(resp.pose)
    r, L = rover.r, C[0] - E[0]
    dNB, dNC = resp.normal_per_moment[1], resp.normal_per_moment[2]
    dA = resp.pressed_per_moment
    a, b = E[0] - A[0] + r, B[0] - A[0] + r  # the exact arms about the face contact A'
    assert dNC == pytest.approx(-1 / L, rel=1e-12)
    assert dNB == pytest.approx((a / L + 1) / b, rel=1e-12)
    assert dA == pytest.approx(1 / L - (a / L + 1) / b, rel=1e-12)
    assert dNB == pytest.approx((4 * L + 3 * r) / (L * (2 * L + 3 * r)), rel=3e-3)
    assert dA == pytest.approx(-2 / (2 * L + 3 * r), rel=3e-3)
    M = 0.004  # finite difference in the preload, against_step itself
    s0 = against_step(rover, "A", (0, 0.1, 0.5), 0.5, "body")
    s1 = against_step(rover.with_(spring_preload=M), "A", (0, 0.1, 0.5), 0.5, "body")
    d = (np.array(s1.vertical) - np.array(s0.vertical)) / M
    assert d == pytest.approx([dA, dNB, dNC], rel=1e-9)


def test_eq16_derived_form_and_the_garbled_first_line(rover):
    """Eq. (16) with a preload: R'_CZ and R'_BZ as printed (pose's own arms); R'_AZ is
    R'_EZ - R'_BZ with the spring terms (erratum E2).  The printed first line,
    2W/3 - F_C (h+r)/L - 2W/3 - F_C (h+r)/L - 2 M_k0/(2L+3r), is not that (it is even
    negative): the test shows the difference."""
    W, FB, FC, Mk = rover.weight, 0.1, 0.8, 0.003
    rv = rover.with_(spring_preload=Mk, spring_k=0.02)
    s = against_step(rv, "A", (0.0, FB, FC), 0.5, "body")
    A, B, C, D, E = _xz(s.pose)
    r, L, h = rover.r, C[0] - E[0], E[1] - A[1]
    a, b = E[0] - A[0] + r, B[0] - A[0] + r
    R_CZ = W * (D[0] - E[0]) / L + FC * (h + r) / L - Mk / L
    R_EZ0 = W - (W * (D[0] - E[0]) / L + FC * (h + r) / L)  # Eq. 12, no spring
    R_BZ = (R_EZ0 * a + FB * r - FC * h) / b + Mk * (a / L + 1) / b
    R_AZ = (W - R_CZ) - R_BZ  # R'_AZ = R'_EZ - R'_BZ, spring included
    assert s.vertical == pytest.approx((R_AZ, R_BZ, R_CZ), abs=1e-12)
    printed_line1 = (
        2 * W / 3 - FC * (h + r) / L - 2 * W / 3 - FC * (h + r) / L - 2 * Mk / (2 * L + 3 * r)
    )
    assert printed_line1 < 0 < s.vertical[0]
    assert abs(printed_line1 - s.vertical[0]) > 1.0  # N: not a rounding matter


def test_eq19_projections_are_the_poses_coordinates(rover):
    """Eq. (19) in the Table IV pose: (DC)_x = DC cos(pi - theta3), (DE)_x = DE cos(theta4),
    (EC)_x = (DC)_x + (DE)_x."""
    pose = rb.step_pose(rover, "B", rover.r)
    A, B, C, D, E = _xz(pose)
    assert C[0] - D[0] == pytest.approx(rover.L3 * math.cos(math.pi - pose.theta3), abs=1e-12)
    assert D[0] - E[0] == pytest.approx(rover.L4 * math.cos(pose.theta4), abs=1e-12)
    assert C[0] - E[0] == pytest.approx((C[0] - D[0]) + (D[0] - E[0]), abs=1e-15)


def test_eq18_is_the_static_split_in_the_table_IV_pose(rover):
    """Eq. (18): whole weight at D, B resting on the lower ground (Table IV pose), no
    drive: R_CZ = W (DE)_x/(EC)_x, R_EZ = W (DC)_x/(EC)_x, R_AZ = R_EZ (EB)_x/(AB)_x,
    R_BZ = R_EZ (AE)_x/(AB)_x, exactly the general model's vertical reactions."""
    pose = rb.solve_pose(rover, (rover.r, 0, 0))
    A, B, C, D, E = _xz(pose)
    W = rover.weight
    R_CZ = W * (D[0] - E[0]) / (C[0] - E[0])
    R_EZ = W * (C[0] - D[0]) / (C[0] - E[0])
    eq18 = (R_EZ * (B[0] - E[0]) / (B[0] - A[0]), R_EZ * (E[0] - A[0]) / (B[0] - A[0]), R_CZ)
    for line in ("centre", "contact"):
        Z = rb.static_reactions(rover, pose, mass_model="body", line=line).vertical
        assert Z == pytest.approx(eq18, abs=1e-12)


def test_eq18_with_B_pressed_its_friction_acts_at_the_face(rover):
    """Phase B, no drive (Fig. 20, Eq. 18 'B pressed'): the rocker is unchanged (R_CZ of
    Eq. 18 exactly), but B's vertical force acts at the face contact x_B - r, so the bogie
    splits R_EZ with (AE)_x / ((AB)_x - r) instead of the printed (AE)_x / (AB)_x
    (erratum E10).  In the paper's pose B's face contact is 1 mm ahead of E: A unloads."""
    s = against_step(rover, "B", (0.0, 0.0, 0.0), 0.5, "body")
    A, B, C, D, E = _xz(s.pose)
    W, r = rover.weight, rover.r
    R_CZ = W * (D[0] - E[0]) / (C[0] - E[0])
    R_EZ = W - R_CZ
    R_BZ = R_EZ * (E[0] - A[0]) / (B[0] - A[0] - r)
    assert s.vertical == pytest.approx((R_EZ - R_BZ, R_BZ, R_CZ), abs=1e-12)
    printed = R_EZ * (E[0] - A[0]) / (B[0] - A[0])
    assert R_BZ - printed > 1.0  # N
    assert s.vertical[0] < 0 and not s.feasible and s.margins["A loaded"] < 0


def _eq21(rover, pose, FA, FB, Mk, sign_fix):
    """Eq. (21) with the pose's projections; sign_fix=False is the printed R_BZ
    (-F_A[r + (EA)_z] - M_k), True the derived one (+F_A[...] + M_k)."""
    A, B, C, D, E = _xz(pose)
    W, r = rover.weight, rover.r
    R_CX = FA + FB
    R_CZ = (W * (D[0] - E[0]) - R_CX * (E[1] - C[1]) - Mk) / ((C[0] - E[0]) - r)
    R_EZ = W - R_CZ
    s = 1.0 if sign_fix else -1.0
    R_BZ = (FB * (r + E[1] - B[1]) + R_EZ * (E[0] - A[0]) + s * FA * (r + E[1] - A[1]) + s * Mk) / (
        B[0] - A[0]
    )
    return (R_EZ - R_BZ, R_BZ, R_CZ), R_CX


def test_eq21_phase_C_with_spring_derived_signs(rover):
    """Eq. (21), Fig. 24 / Table V pose, whole weight at D, spring M_k0 = 3 N*mm,
    k = 20 N*mm/rad (M_k = 7.5 N*mm there), F_A and F_B driving: R_CX, R_CZ as printed;
    R_BZ with +F_A [r + (EA)_z] + M_k (a forward drive at A below E and a clockwise
    spring moment on the bogie both load B), where the paper prints minus signs
    (erratum E11).  With F_A = 0 and M_k = 0 the two agree."""
    rv = rover.with_(spring_preload=0.003, spring_k=0.020)
    FA, FB = 0.4, 1.3
    s = against_step(rv, "C", (FA, FB, 0.0), 0.5, "body")
    assert s.spring_moment == pytest.approx(0.003 + 0.020 * (s.pose.psi - psi0(rv)))
    assert s.spring_moment * 1000 == pytest.approx(7.50, abs=0.01)
    derived, R_CX = _eq21(rv, s.pose, FA, FB, s.spring_moment, True)
    printed, _ = _eq21(rv, s.pose, FA, FB, s.spring_moment, False)
    assert s.push == pytest.approx(R_CX, abs=1e-12)
    assert s.vertical == pytest.approx(derived, abs=1e-12)
    assert abs(s.vertical[1] - printed[1]) > 0.1  # N
    s0 = against_step(rover, "C", (0.0, FB, 0.0), 0.5, "body")
    assert s0.vertical == pytest.approx(_eq21(rover, s0.pose, 0.0, FB, 0.0, False)[0], abs=1e-12)


def _moment_balance(rover, s, mass_model):
    """Independent of derive/: horizontal and vertical balance of the suspension and
    moments of bogie and rocker about E, from the pose's points, the reported forces
    and the weights (N, N*m)."""
    A, B, C, D, E = _xz(s.pose)
    Wb, Ww, e = loads(rover, mass_model)
    sign = 1.0 if s.direction == "bogie_forward" else -1.0
    a = face_angle(rover, s.step_height, s.direction)
    j = "ABC".index(s.wheel)
    centres = (A, B, C)
    forces, points = [], []
    for i in range(3):
        if i == j:
            n, t = np.array([-math.sin(a), math.cos(a)]), np.array([-math.cos(a), -math.sin(a)])
            f = s.normal[i] * n + sign * s.tangential[i] * t
            P = centres[i] - rover.r * n
        else:  # on level ground: vertical normal, tangential toward the travel direction
            f = np.array([-sign * s.tangential[i], s.normal[i]])
            P = centres[i] - np.array([0.0, rover.r])
        forces.append(f)
        points.append(P)

    def mom(P, f):
        return (P[0] - E[0]) * f[1] - (P[1] - E[1]) * f[0]

    g = np.array([0.0, -Ww])
    fx = sum(f[0] for f in forces)
    fz = sum(f[1] for f in forces) - Wb - 3 * Ww
    bogie = mom(points[0], forces[0]) + mom(points[1], forces[1])
    bogie += mom(A, g) + mom(B, g) - s.spring_moment
    rocker = mom(points[2], forces[2]) + mom(C, g) + mom(D, np.array([0.0, -Wb]))
    rocker += Wb * e + s.spring_moment
    # the pressed wheel's vertical force is s.vertical, its horizontal one s.push
    assert forces[j][1] == pytest.approx(s.vertical[j], abs=1e-12)
    assert -sign * forces[j][0] == pytest.approx(-s.push, abs=1e-12)
    return np.array([fx, fz, bogie, rocker])


@settings(max_examples=60, deadline=None)
@given(
    phase=st.sampled_from(PHASES),
    drive=st.tuples(*[st.floats(0, 2.0)] * 3),
    preload=st.floats(-0.01, 0.02),
    k=st.floats(0, 0.05),
    e=st.floats(-0.01, 0.01),
    mass_model=st.sampled_from(["wheels", "body"]),
    height=st.floats(0.01, 0.06),
)
def test_force_and_moment_balance_by_hand(rover, phase, drive, preload, k, e, mass_model, height):
    wheel, direction = phase
    rv = rover.with_(spring_preload=preload, spring_k=k, e=e)
    try:
        s = against_step(rv, wheel, drive, 0.5, mass_model, height, direction)
    except ValueError as exc:
        assert "step_height" in str(exc)
        return
    assert np.abs(_moment_balance(rv, s, mass_model)).max() < 1e-12


# -- linearity, F_C*, feasible ranges ----------------------------------------------------
@pytest.mark.parametrize("wheel,direction", PHASES)
@pytest.mark.parametrize("mass_model", ["wheels", "body"])
def test_step_response_is_the_exact_affine_map(rover, wheel, direction, mass_model):
    """Linearity in the drives and in the spring moment: finite differences of
    against_step equal the CasADi derivative coefficients, and the affine map
    reproduces against_step at arbitrary drives."""
    rv = rover.with_(spring_preload=0.005, spring_k=0.02)
    resp = rb.step_response(rv, wheel, mass_model, direction=direction)
    j = "ABC".index(wheel)
    base = (0.2, 0.3, 0.4)
    s0 = against_step(rv, wheel, base, 0.5, mass_model, direction=direction)
    for k in range(3):
        d = list(base)
        d[k] += 0.5
        s1 = against_step(rv, wheel, d, 0.5, mass_model, direction=direction)
        dn = (np.array(s1.normal) - np.array(s0.normal)) / 0.5
        assert dn == pytest.approx(np.array(resp.normal_per_drive)[:, k], abs=1e-12)
        dt = (s1.tangential[j] - s0.tangential[j]) / 0.5
        assert dt == pytest.approx(resp.pressed_per_drive[k], abs=1e-12)
    assert resp.normal(base) == pytest.approx(s0.normal, abs=1e-12)
    assert float(resp.pressed(base)) == pytest.approx(s0.tangential[j], abs=1e-12)
    sM = against_step(rv.with_(spring_preload=0.015), wheel, base, 0.5, mass_model,
                      direction=direction)  # fmt: skip
    dn = (np.array(sM.normal) - np.array(s0.normal)) / 0.010
    assert dn == pytest.approx(resp.normal_per_moment, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("FB,Mk", [(0.0, 0.0), (0.05, 0.0), (0.1, 0.003)])
def test_fc_star_is_the_exact_zero_of_R_BZ(rover, FB, Mk):
    """F_C* (Figs. 13-16, Fig. 14: B unloads beyond it) from the exact affine map equals
    the zero of Eq. 13/16's R'_BZ solved by hand, and against_step's B normal vanishes
    there (no search, no tolerance beyond rounding)."""
    rv = rover.with_(spring_preload=Mk)
    Fs = unloading_drive(rv, "A", "C", (0.0, FB, 0.0), mass_model="body")
    s = against_step(rv, "A", (0.0, FB, Fs), 0.5, "body")
    A, B, C, D, E = _xz(s.pose)
    W, r, L, h = rv.weight, rv.r, C[0] - E[0], E[1] - A[1]
    a = E[0] - A[0] + r
    by_hand = ((W * (1 - (D[0] - E[0]) / L) + Mk / L) * a + FB * r + Mk) / ((h + r) * a / L + h)
    assert Fs == pytest.approx(by_hand, rel=1e-12)
    assert abs(s.normal[1]) < 1e-12
    assert against_step(rv, "A", (0.0, FB, Fs - 1e-6), 0.5, "body").margins["B loaded"] > 0
    assert against_step(rv, "A", (0.0, FB, Fs + 1e-6), 0.5, "body").margins["B loaded"] < 0
    assert unloading_drive(rv, "A", "C", (0.0, FB, 0.0), "body", unloads="B") == Fs


@settings(max_examples=40, deadline=None)
@given(
    phase=st.sampled_from(PHASES),
    f=st.floats(0.2, 1.5),
    other=st.floats(0.0, 1.0),
    preload=st.floats(0, 0.02),
    mass_model=st.sampled_from(["wheels", "body"]),
)
def test_feasible_range_matches_a_dense_grid(rover, phase, f, other, preload, mass_model):
    """The exact interval agrees with against_step evaluated on a grid: every grid value
    inside is feasible, every one outside is not (the out-of-range bands of
    Figs. 13-16)."""
    wheel, direction = phase
    driver = [w for w in "ABC" if w != wheel][0]
    third = [w for w in "ABC" if w not in (wheel, driver)][0]
    drive = [0.0, 0.0, 0.0]
    drive["ABC".index(third)] = other
    rv = rover.with_(spring_preload=preload)
    rng = feasible_range(rv, wheel, driver, f, tuple(drive), mass_model, direction=direction)
    xs = np.linspace(0, 8, 801)
    sw = phase_sweep(rv, wheel, driver, xs, f, tuple(drive), mass_model, direction=direction)
    if rng is None:
        assert not sw.feasible.any()
        assert sw.bands() == [(0.0, 8.0, sw.bands()[0][2])]
        return
    inside = (xs > rng.low + 1e-9) & (xs < rng.high - 1e-9)
    outside = (xs < rng.low - 1e-9) | (xs > rng.high + 1e-9)
    assert sw.feasible[inside].all() and not sw.feasible[outside].any()
    mid = min(0.5 * (rng.low + rng.high), rng.low + 1.0)
    drive["ABC".index(driver)] = mid
    assert against_step(rv, wheel, drive, f, mass_model, direction=direction).feasible


def test_phase_sweep_equals_against_step_value_by_value(rover):
    rv = rover.with_(spring_preload=0.003, spring_k=0.02)
    xs = np.linspace(0, 4, 9)
    for wheel, driver, drive in (("A", "C", (0, 0.1, 0)), ("B", "C", (1, 0, 0)),
                                 ("C", "B", (0.2, 0, 0))):  # fmt: skip
        sw = phase_sweep(rv, wheel, driver, xs, 0.6, drive, "wheels")
        for i, x in enumerate(xs):
            d = list(drive)
            d["ABC".index(driver)] = x
            s = against_step(rv, wheel, d, 0.6, "wheels")
            assert sw.vertical[i] == pytest.approx(s.vertical, abs=1e-12)
            assert sw.tangential[i] == pytest.approx(s.tangential, abs=1e-12)
            assert sw.push[i] == pytest.approx(s.push, abs=1e-12)
            assert sw.binding[i] == s.binding and sw.feasible[i] == s.feasible
            for name, m in s.margins.items():
                assert sw.margins[name][i] == pytest.approx(m, abs=1e-12)


def test_array_margins_equal_against_step_with_cohesion_and_unloaded_wheels(rover):
    """phase_sweep and against_step_batch (one grip-margin helper) against the scalar loop
    of against_step: Mohr-Coulomb ground (c A > 0) and drives past the unloading of a wheel, so
    both branches of the ground limit (c A + f N, and 0 at N <= 0) are compared."""
    tr = rb.Traction(0.6, cohesion=2000.0, contact_area=1e-4)  # c A = 0.2 N
    xs = np.linspace(0, 8, 17)
    unloaded = 0
    for wheel, driver, drive in (("A", "C", (0, 0.1, 0)), ("B", "C", (1, 0, 0)),
                                 ("C", "A", (0, 0.2, 0))):  # fmt: skip
        sw = phase_sweep(rover, wheel, driver, xs, tr, drive, "wheels")
        Fs = np.tile(np.asarray(drive, dtype=float), (xs.size, 1))
        Fs[:, "ABC".index(driver)] = xs
        sb = rb.against_step_batch(rover, wheel, Fs, tr, "wheels")
        assert list(sw.margins) == list(sb.margins)
        for i in range(xs.size):
            s = against_step(rover, wheel, Fs[i], tr, "wheels")
            assert list(s.margins) == list(sw.margins)
            unloaded += min(s.normal) <= 0
            for name, m in s.margins.items():
                assert sw.margins[name][i] == pytest.approx(m, abs=1e-12), name
                assert sb.margins[name][i] == pytest.approx(m, abs=1e-12), name
            assert sw.binding[i] == s.binding and sw.feasible[i] == s.feasible
            assert sb.feasible[i] == s.feasible
    assert 0 < unloaded < 3 * xs.size


@pytest.mark.parametrize(
    "call,match",
    [
        (lambda rv: unloading_drive(rv, "A", "A"), "driver must be a wheel on the ground"),
        (lambda rv: unloading_drive(rv, "A", "D"), "driver must be"),
        (lambda rv: unloading_drive(rv, "A", "C", unloads="X"), "unloads must be"),
        (lambda rv: unloading_drive(rv, "B", "A", unloads="A"), "does not depend on F_A"),
        (lambda rv: feasible_range(rv, "A", "C", 0.5, bounds=(1, 0)), "bounds"),
        (lambda rv: phase_sweep(rv, "A", "C", [0, float("nan")], 0.5), "values"),
        (lambda rv: phase_sweep(rv, "A", "B", [], 0.5), "values"),
    ],
)
def test_bad_input_of_the_phase_tools(rover, call, match):
    with pytest.raises(ValueError, match=match):
        call(rover)


# -- Tables IV-V: the pressed phases against the resting loads ---------------------------
def test_table_IV_rocker_and_bogie_total_unchanged_when_B_is_pressed(rover_tables):
    """Table IV pose (A on top), m_wheel = 0.0595 kg (E3): with zero drive the rocker's
    reaction R_C and the bogie's total R_A + R_B equal static_reactions (the printed
    2.34 N and 1.62 + 2.69 N); only the bogie's split moves, because B's vertical force
    acts at the face contact x_B - r (erratum E10)."""
    import rbtools.report.paper_values as P

    pose = rb.solve_pose(rover_tables, (rover_tables.r, 0, 0))
    st_ = rb.static_reactions(rover_tables, pose, "wheels").vertical
    pr = against_step(rover_tables, "B", (0, 0, 0), 0.5, "wheels")
    assert pr.pose.psi == pytest.approx(pose.psi, abs=1e-12)
    assert pr.vertical[2] == pytest.approx(st_[2], abs=1e-12)
    assert pr.vertical[2] == pytest.approx(P.TABLE_IV[3][2], abs=0.005)
    assert pr.vertical[0] + pr.vertical[1] == pytest.approx(st_[0] + st_[1], abs=1e-12)
    assert pr.vertical[0] + pr.vertical[1] == pytest.approx(sum(P.TABLE_IV[3][:2]), abs=0.01)
    assert pr.vertical[1] > st_[1] + 1.0  # B's friction carries more than its resting load


def test_table_V_bogie_ratio_unchanged_when_C_is_pressed(rover_tables):
    """Table V pose (A, B on top), zero drive, no spring: the bogie's split of its load
    (R_B - W_w)/(R_A - W_w) = (AE)_x/(EB)_x is the same resting and pressed, while C's
    vertical force moves to x_C - r (erratum E10): R_CZ = W_b (DE)_x/((EC)_x - r) +
    W_w (EC)_x/((EC)_x - r) instead of the resting W_b (DE)_x/(EC)_x + W_w."""
    pose = rb.solve_pose(rover_tables, (rover_tables.r, rover_tables.r, 0))
    st_ = rb.static_reactions(rover_tables, pose, "wheels").vertical
    pr = against_step(rover_tables, "C", (0, 0, 0), 0.5, "wheels").vertical
    Wb, Ww, _ = loads(rover_tables, "wheels")
    ratio = lambda Z: (Z[1] - Ww) / (Z[0] - Ww)  # noqa: E731
    assert ratio(pr) == pytest.approx(ratio(st_), rel=1e-12)
    A, B, C, D, E = _xz(pose)
    r = rover_tables.r
    assert st_[2] == pytest.approx(Wb * (D[0] - E[0]) / (C[0] - E[0]) + Ww, abs=1e-12)
    want = (Wb * (D[0] - E[0]) + Ww * (C[0] - E[0])) / (C[0] - E[0] - r)
    assert pr[2] == pytest.approx(want, abs=1e-12)


def test_phase_A_rocker_and_bogie_total_match_table_II_a(rover_tables):
    """Flat pose (Table II a), A pressed, zero drive: R_C and R_A + R_B as resting."""
    st_ = rb.static_reactions(rover_tables, rb.flat_pose(rover_tables), "wheels").vertical
    pr = against_step(rover_tables, "A", (0, 0, 0), 0.5, "wheels").vertical
    assert pr[2] == pytest.approx(st_[2], abs=1e-12)
    assert pr[0] + pr[1] == pytest.approx(st_[0] + st_[1], abs=1e-12)


def test_spring_in_the_table_IV_pose_linear_and_one_sided(rover):
    """Section 5.3: 'Delta psi is negative and M_k can be considered equal to zero'.
    Eq. 14 with M_k0 = 3 N*mm, k = 20 N*mm/rad gives -1.73 N*mm; one-sided 0 (E14).
    Table V pose: M_k = 7.50 N*mm > M_k0."""
    rv = rover.with_(spring_preload=0.003, spring_k=0.020)
    s = against_step(rv, "B", (0, 0, 1.0), 0.5, "body")
    assert s.pose.psi < psi0(rv)
    assert s.spring_moment * 1000 == pytest.approx(-1.73, abs=0.01)
    s1 = against_step(rv.with_(spring_one_sided=True), "B", (0, 0, 1.0), 0.5, "body")
    assert s1.spring_moment == 0.0
    assert against_step(rv, "C", (0, 1, 0), 0.5, "body").spring_moment * 1000 == pytest.approx(
        7.50, abs=0.01
    )


# -- the paper's conclusions (Figs. 13-26), W = 6.435 N whole at D -----------------------
def test_fig13_f05_A_cannot_start_and_its_grip_holds_only_beyond_fc_star(rover):
    """Fig. 13 (f = 0.5, F_B = 0): R_AZ <= f R_AX only for F_C > F_C*; no feasible F_C.
    Fig. 14: B is the wheel that unloads at F_C*."""
    assert feasible_range(rover, "A", "C", 0.5, mass_model="body") is None
    Fs = unloading_drive(rover, "A", "C", mass_model="body")
    sw = phase_sweep(rover, "A", "C", np.linspace(0, 1.5 * Fs, 301), 0.5, mass_model="body")
    assert sw.unloading_wheel == "B" and sw.unloading == Fs
    a_ok = sw.values[sw.margins["A grip"] >= 0]
    assert a_ok.size and a_ok.min() > Fs
    assert not sw.feasible.any()


def test_fig15_f1_feasible_range_below_fc_star(rover):
    """Fig. 15 (f = 1): a range of F_C below F_C* where A's friction suffices and C does
    not slip; it ends where B unloads."""
    rng = feasible_range(rover, "A", "C", 1.0, mass_model="body")
    Fs = unloading_drive(rover, "A", "C", mass_model="body")
    assert rng is not None and rng.low_binding == "A grip" and rng.high_binding == "B loaded"
    assert rng.high == pytest.approx(Fs, rel=1e-12) and 0 < rng.low < rng.high


def test_fig16_FB_005_not_enough_fc_star_slightly_up(rover):
    """Fig. 16 (f = 0.5, F_B = 0.05 N): F_C* slightly larger than in Fig. 13, still no
    feasible F_C; C's own grip fails far below F_C* (erratum E12)."""
    d = (0.0, 0.05, 0.0)
    assert feasible_range(rover, "A", "C", 0.5, d, "body") is None
    Fs13 = unloading_drive(rover, "A", "C", mass_model="body")
    Fs16 = unloading_drive(rover, "A", "C", d, "body")
    assert 0 < Fs16 - Fs13 < 0.01 * Fs13
    sw = phase_sweep(rover, "A", "C", np.linspace(0, Fs16, 401), 0.5, d, "body")
    c_ok = sw.values[sw.margins["C grip"] >= 0]
    assert c_ok.max() < 0.5 * Fs16


@pytest.mark.parametrize(
    "rv_kw,mass_model",
    [({}, "body"), ({}, "wheels"), ({"m_wheel": 0.0595}, "body"), ({"g": 1.0}, "body")],
)
def test_fig19_is_not_feasible_under_any_weight_reading(rover, rv_kw, mass_model):
    """Fig. 19 (M_k0 = 3 N*mm, k = 20 N*mm/rad, F_B = 0.1 N, f = 0.5): the paper says A
    can begin; our derivation finds no F_C, whatever the weight (6.435, 6.656, 0.656 N)
    or mass model (erratum E12)."""
    rv = rover.with_(spring_preload=0.003, spring_k=0.020, **rv_kw)
    assert feasible_range(rv, "A", "C", 0.5, (0, 0.1, 0), mass_model) is None


def test_fig19_W0656_reading_needs_about_12_Nmm(rover):
    """With the printed 'W = 0.656 N' taken as a weight, Fig. 19's conditions become
    feasible from about 12.0 N*mm of preload (E12)."""
    rv = rover.with_(g=1.0)
    assert feasible_range(rv.with_(spring_preload=0.0119), "A", "C", 0.5, (0, 0.1, 0),
                             "body") is None  # fmt: skip
    assert feasible_range(rv.with_(spring_preload=0.0121), "A", "C", 0.5, (0, 0.1, 0),
                             "body") is not None  # fmt: skip


@pytest.mark.parametrize("wheel,driver,drive,f_min", [
    ("B", "C", (0, 0, 0), 0.532), ("B", "C", (1, 0, 0), 0.533), ("C", "B", (0, 0, 0), 0.545),
])  # fmt: skip
def test_figs_21_22_25_phases_B_C_need_f_just_above_05(rover, wheel, driver, drive, f_min):
    """Figs. 21, 22, 25 (no friction printed): infeasible at f = 0.5, feasible at the
    Section 6 static f = 0.55; threshold within 0.001 of f_min (erratum E13)."""
    assert feasible_range(rover, wheel, driver, 0.5, drive, "body") is None
    assert feasible_range(rover, wheel, driver, 0.55, drive, "body") is not None
    assert feasible_range(rover, wheel, driver, f_min - 0.001, drive, "body") is None
    assert feasible_range(rover, wheel, driver, f_min + 0.001, drive, "body") is not None


def test_fig21_22_trends(rover):
    """Fig. 21: R_AZ grows and B's friction need falls with F_C; Fig. 22: R_CZ and B's
    friction need do not depend on F_A (A's drive acts at B's face-contact height), the
    push and so B's limit grow with it (E13)."""
    resp = rb.step_response(rover, "B", "body")
    G = np.array(resp.normal_per_drive)
    assert G[0, 2] > 0 and resp.pressed_per_drive[2] < 0
    assert abs(G[2, 0]) < 1e-12 and abs(resp.pressed_per_drive[0]) < 1e-12
    assert G[1, 0] == pytest.approx(1.0) and G[1, 2] == pytest.approx(1.0)  # push


def test_fig25_26_trends(rover):
    """Fig. 25: R_BZ grows and C's friction need falls with F_B.  Fig. 26: the spring
    (7.5 N*mm in the Table V pose) raises R_BZ, lowers R_AZ and R_CZ."""
    resp = rb.step_response(rover, "C", "body")
    assert resp.normal_per_drive[1][1] > 0 and resp.pressed_per_drive[1] < 0
    assert resp.normal_per_moment[1] > 0 > resp.normal_per_moment[0]
    assert resp.pressed_per_moment < 0


# -- the fast scalar path --------------------------------------------------------------------
def _against_step_reference(rover, wheel, drive, f, mass_model, height, direction):
    """Normal and tangential forces with ``wheel`` pressed, by a direct (DM) call of the
    serialized ``pressed_<wheel>`` on a freshly solved step pose: no cache, no buffers."""
    from rbtools.step.contact import step_pose

    pose = step_pose(rover, wheel, height, direction)
    j = "ABC".index(wheel)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    angles = [0.0, 0.0, 0.0]
    angles[j] = face_angle(rover, height, direction)
    T_in = [sign * x for x in drive]
    T_in[j] = 0.0
    Mk = spring_moment(rover, pose.psi)
    N, Tp = function(f"pressed_{wheel}")(
        rover.geometry, (pose.theta1, pose.theta4), angles, loads(rover, mass_model), Mk, T_in
    )
    N = np.asarray(N, dtype=float).ravel()
    T = np.array([sign * t for t in T_in])
    T[j] = sign * float(Tp)
    return N, T, Mk


@settings(max_examples=80, deadline=None)
@given(
    phase=st.sampled_from(PHASES),
    drive=st.tuples(*[st.floats(0, 2.0)] * 3),
    preload=st.floats(-0.01, 0.03),
    k=st.floats(0, 0.05),
    mass_model=st.sampled_from(["wheels", "body"]),
    height=st.floats(0.01, 0.06),
)
def test_cached_against_step_agrees_with_a_direct_call(
    rover, phase, drive, preload, k, mass_model, height
):
    """The cached pose and the buffered generated call agree with a fresh solve and a DM
    call to 1e-12, on the default and the serialized backend, and the cache keys on the
    whole rover (a second rover differing only in its preload gets its own spring
    moment)."""
    wheel, direction = phase
    rv = rover.with_(spring_preload=preload, spring_k=k)
    try:
        N, T, Mk = _against_step_reference(rv, wheel, drive, 0.6, mass_model, height, direction)
    except ValueError:
        with pytest.raises(ValueError):
            against_step(rv, wheel, drive, 0.6, mass_model, height, direction)
        return
    for be in (None, "serialized"):  # the default backend, then the serialized one
        backends.set_backend(be)
        try:
            for _ in range(2):  # cold, then cached
                s = against_step(rv, wheel, drive, 0.6, mass_model, height, direction)
                assert np.abs(np.array(s.normal) - N).max() <= 1e-12
                assert np.abs(np.array(s.tangential) - T).max() <= 1e-12
                assert s.spring_moment == Mk
        finally:
            backends.set_backend(None)
    other = against_step(rv.with_(spring_preload=preload + 0.01), wheel, drive, 0.6, mass_model,
                         height, direction)  # fmt: skip
    assert other.spring_moment == pytest.approx(Mk + 0.01, abs=1e-15)


@pytest.mark.parametrize("wheel", ["A", "B", "C"])
def test_wheel_torque_is_the_drive_times_the_radius(wheel):
    """The drive torque a phase needs (issue 10, item 5) is each wheel's tangential force
    times r: on the ground the given drive, for the pressed wheel its face friction;
    step_response's wheel_torque(drive) gives the same (its affine map), for one drive
    or many, and its derivative along each drive is r times the map's column."""
    from rbtools.step.contact import wheel_torque

    rv = rb.Rover.paper(spring_preload=0.0135, spring_k=0.02)
    drive = (0.4, 0.9, 1.3)
    c = against_step(rv, wheel, drive, 0.6)
    i = "ABC".index(wheel)
    want = [d * rv.r for d in drive]
    want[i] = c.tangential[i] * rv.r
    assert c.wheel_torque == pytest.approx(want, rel=1e-14)
    assert c.wheel_torque == pytest.approx(tuple(wheel_torque(c.tangential, rv.r)), rel=0)
    resp = rb.step_response(rv, wheel)
    assert resp.wheel_torque(drive) == pytest.approx(want, rel=1e-12)
    many = np.array([drive, (0.0, 0.0, 0.0), (2.0, 1.0, 0.5)])
    T = resp.wheel_torque(many)
    assert T.shape == (3, 3) and T[0] == pytest.approx(want, rel=1e-12)
    for k in range(3):
        if k == i:
            continue
        e = np.zeros(3)
        e[k] = 1.0
        dT = resp.wheel_torque(np.array(drive) + e)[i] - resp.wheel_torque(drive)[i]
        assert dT == pytest.approx(rv.r * resp.pressed_per_drive[k], rel=1e-9, abs=1e-15)


# -- bad input names its parameter (issue 20's reproducers) ---------------------------------
def test_a_scalar_answer_refuses_many_step_heights(rover):
    with pytest.raises(ValueError, match="step_height must be one value.*against_step_batch"):
        rb.against_step(rover, "A", (0, 0.5, 0.5), 0.6, step_height=[0.01, 0.02])


def test_a_preload_beyond_the_rovers_limit_is_refused_not_infinite_forces(rover):
    """A preload of 1e308 N*m gave valid rows with forces of -inf, inf, -inf."""
    with pytest.raises(ValueError, match=r"preload must be within \[-1e\+09, 1e\+09\] N\*m"):
        rb.against_step_batch(rover, "A", [1, 1, 1], 0.6, step_height=0.02, preload=1e308)
    with pytest.raises(ValueError, match="row 1: preload"):
        rb.against_step_batch(rover, "A", [1, 1, 1], 0.6, preload=[0.01, -2e9])


def test_a_friction_beyond_floats_is_refused_by_name():
    with pytest.raises(ValueError, match="friction must be a finite number"):
        rb.Traction(10**400)
    with pytest.raises(ValueError, match="cohesion must be a finite number"):
        rb.Traction(0.5, cohesion=-(10**400))
