"""Spring preload design: min_preload (Section 6) and optimise_preload."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.spring import psi0
from rbtools.step.contact import feasible_range
from rbtools.step.preload import DRIVE_RULES, min_preload, min_preload_solution


def _closed_form(rover, f_ground, f_face):
    """Eqs. 12-13 with the spring terms of Eq. 15 (whole weight at D), lever arms from the
    flat pose, Eq. 10 and both Eq. 11 as equalities: three linear equations in
    (M_k0, F_B, F_C), solved here by hand, independent of the generated model."""
    pose = rb.flat_pose(rover)
    (xA, zA), (xB, _), (xC, _), (xD, _), (xE, zE) = pose.A, pose.B, pose.C, pose.D, pose.E
    r, W = rover.r, rover.weight
    a, p, L, d, H = xE - xA, xB - xA, xC - xE, xD - xE, zE - zA

    def reactions(M, FB, FC):
        RC = W * d / L + FC * (H + r) / L - M / L
        RE = W - RC
        RB = (RE * (a + r) + FB * r - FC * H + M) / (p + r)
        return RE - RB, RB, RC

    # affine in x = (M, F_B, F_C): assemble the 3x3 system from unit evaluations
    c = np.array(reactions(0, 0, 0))
    J = np.array([np.array(reactions(*e)) - c for e in np.eye(3)]).T
    push = np.array([0.0, 1.0, 1.0])  # R_AX = F_B + F_C
    A = np.array([J[0] - f_face * push, [0, 1, 0] - f_ground * J[1], [0, 0, 1] - f_ground * J[2]])
    b = np.array([-c[0], f_ground * c[1], f_ground * c[2]])
    return np.linalg.solve(A, b)


@pytest.mark.parametrize("f_ground,f_face", [(0.55, 0.55), (0.5, 0.5), (0.5, 0.55), (0.55, 0.5)])
def test_grip_limit_reading_matches_eqs_12_to_16_by_hand(rover, f_ground, f_face):
    M, FB, FC = _closed_form(rover, f_ground, f_face)
    sol = min_preload_solution(rover, f_ground, face_friction=f_face, mass_model="body")
    assert sol.preload == pytest.approx(M, rel=1e-9)
    assert sol.drives[1:] == pytest.approx((FB, FC), rel=1e-9)


@pytest.mark.parametrize("rule", [r for r in DRIVE_RULES if r != "rear_only"])
@pytest.mark.parametrize("mass_model", ["body", "wheels"])
def test_eq10_is_an_equality_at_the_min_preload(rover, rule, mass_model):
    """Cross-check with against_step (its own call of the generated model): with the
    spring preloaded to the answer and the solution's drives, wheel A's margin (Eq. 10)
    is zero and every other condition holds; a little less preload fails Eq. 10."""
    f = 0.55
    sol = min_preload_solution(rover, f, drive_rule=rule, mass_model=mass_model)
    assert sol.preload > 0
    res = rb.against_step(
        rover.with_(spring_preload=sol.preload), "A", sol.drives, f, mass_model=mass_model
    )
    assert res.margins["A grip"] == pytest.approx(0.0, abs=1e-9)
    assert all(m >= -1e-9 for m in res.margins.values())
    assert res.vertical[0] == pytest.approx(sol.face_friction_needed)
    less = rb.against_step(
        rover.with_(spring_preload=sol.preload - 1e-4), "A", sol.drives, f, mass_model=mass_model
    )
    assert less.margins["A grip"] < 0


def test_grip_limit_puts_both_drives_at_their_limit(rover):
    sol = min_preload_solution(rover, 0.55)
    assert sol.margins["B grip"] == pytest.approx(0.0, abs=1e-12)
    assert sol.margins["C grip"] == pytest.approx(0.0, abs=1e-12)
    assert sol.preload_nmm == pytest.approx(1000 * sol.preload)


def test_equal_rule_drives_are_equal_and_one_is_at_its_limit(rover):
    sol = min_preload_solution(rover, 0.55, drive_rule="equal")
    assert sol.drives[1] == pytest.approx(sol.drives[2])
    assert min(sol.margins["B grip"], sol.margins["C grip"]) == pytest.approx(0.0, abs=1e-12)
    assert max(sol.margins["B grip"], sol.margins["C grip"]) > 0


@settings(max_examples=40, deadline=None)
@given(f=st.floats(0.3, 0.62), ff=st.floats(0.3, 0.62))
def test_best_is_the_least_preload_of_every_rule(rover, f, ff):
    best = min_preload(rover, f, face_friction=ff, drive_rule="best")
    for rule in ("grip_limit", "equal", "static_limit", "middle_only"):  # admissible drives
        try:
            m = min_preload(rover, f, face_friction=ff, drive_rule=rule)
        except ValueError:
            continue
        assert best <= m + 1e-12


def test_preload_scales_with_the_weight(rover):
    """The problem is homogeneous in the weight, the preload and the drives."""
    m1 = min_preload(rover, 0.55, signed=True)
    m2 = min_preload(rover, 0.55, weight=2 * rover.weight, signed=True)
    assert m2 == pytest.approx(2 * m1, rel=1e-12)


def test_less_friction_needs_more_preload(rover):
    fs = np.linspace(0.45, 0.6, 7)
    m = [min_preload(rover, f) for f in fs]
    assert all(a > b for a, b in zip(m, m[1:]))


def test_no_preload_needed_with_high_friction(rover):
    assert min_preload(rover, 0.75) == 0.0
    assert min_preload(rover, 0.75, signed=True) < 0
    assert min_preload(rover, 0.75, drive_rule="best") == 0.0


def test_lower_step_needs_less_preload(rover):
    assert min_preload(rover, 0.55, step_height=0.9 * rover.r) < min_preload(rover, 0.55)
    # a face at least r tall is touched at the centre height: the height above r is moot
    assert min_preload(rover, 0.55, step_height=1.5 * rover.r) == pytest.approx(
        min_preload(rover, 0.55)
    )


def test_rocker_forward_presses_wheel_c_first(rover):
    sol = min_preload_solution(rover, 0.55, direction="rocker_forward", mass_model="body")
    assert sol.wheel == "C" and sol.drives[2] == 0.0
    res = rb.against_step(
        rover.with_(spring_preload=sol.preload),
        "C",
        sol.drives,
        0.55,
        mass_model="body",
        direction="rocker_forward",
    )
    assert res.margins["C grip"] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"drive_rule": "fastest"}, "drive_rule must be one of"),
        ({"face_friction": -0.1}, "face_friction must be"),
        ({"face_friction": float("nan")}, "face_friction must be"),
        ({"weight": 0.0}, "weight must be"),
        ({"mass_model": "rods"}, "mass_model"),
        ({"direction": "sideways"}, "direction"),
        ({"step_height": -0.01}, "step_height"),
    ],
)
def test_bad_input(rover, kwargs, match):
    with pytest.raises(ValueError, match=match):
        min_preload(rover, 0.55, **kwargs)


def test_no_preload_can_help_raises_naming_the_condition(rover):
    # a payload shifted toward A lightens C: the preload needed lifts C off flat ground
    with pytest.raises(ValueError, match="lifts wheel C off flat ground"):
        min_preload(rover.with_(e=0.005), 0.1, mass_model="body")
    with pytest.raises(ValueError, match="drive_rule='best': no preload"):
        min_preload(rover.with_(e=0.005), 0.1, drive_rule="best", mass_model="body")
    # drives at their grip limit with f = 1 push the bogie over (B unloads, F_C > F_C*):
    # the rule's own end point has no solution, while admissible drives on the way need
    # no preload at all, so the answer is 0 (signed: the least signed one, issue 19)
    signed = min_preload_solution(rover, 1.0, signed=True, mass_model="body")
    assert signed.preload <= 0.0 and signed.drive_rule == "best"
    assert min_preload(rover, 1.0, drive_rule="best", mass_model="body") == 0.0
    assert min_preload(rover, 1.0, mass_model="body") == 0.0
    sol = min_preload_solution(rover, 1.0, mass_model="body")
    assert sol.preload == 0.0 and sol.drive_rule == "best" and min(sol.margins.values()) >= -1e-9


def test_paper_value_is_not_reached_by_the_readings_the_text_supports(rover):
    """Section 6: 13.5 N*mm with f_s = 0.55, f_d = 0.5 (docs/errata.md#e20). Every
    combination of friction (static or dynamic, on the ground and on the face), mass
    model and weight reading under the text's drive rules is at least 7 N*mm away."""
    fs, fd = P.FRICTION_SECTION_6
    weights = (None, (P.MASSES["m_body"] + 3 * 0.0595) * P.MASSES["g"])
    out = []
    for fg in (fs, fd):
        for ff in (fs, fd):
            for mm in ("body", "wheels"):
                for W in weights:
                    for rule in ("grip_limit", "equal", "best"):
                        m = min_preload(
                            rover, fg, face_friction=ff, drive_rule=rule, mass_model=mm, weight=W
                        )
                        out.append(1000 * m)
    assert min(abs(m - P.MIN_PRELOAD_NMM) for m in out) > 7.0
    assert math.isclose(min(out), 23.62, abs_tol=0.01)  # the closest: f = 0.55 everywhere


# -- optimise_preload ---------------------------------------------------------------------
from rbtools.kernels.artifacts import function  # noqa: E402
from rbtools.statics import loads  # noqa: E402
from rbtools.step.contact import face_angle, step_pose  # noqa: E402
from rbtools.step.preload_lp import optimise_preload  # noqa: E402


def _grid_phase(rover, wheel, f, M0, F1, F2, mass_model="wheels"):
    """Smallest grip margin of one phase (bogie forward, step of height r) on a grid of
    preloads M0 and drives (F1, F2) of the two wheels on the ground, and whether every
    wheel is loaded; evaluated by the generated pressed functions, mapped over the grid."""
    pose = step_pose(rover, wheel, rover.r)
    j = "ABC".index(wheel)
    drivers = [i for i in range(3) if i != j]
    angles = [0.0, 0.0, 0.0]
    angles[j] = face_angle(rover, rover.r)
    psi_flat = psi0(rover)
    Mk = M0 + rover.spring_k * (pose.psi - psi_flat)
    T = np.zeros((3, Mk.size))
    T[drivers[0]], T[drivers[1]] = F1, F2
    fn = function(f"pressed_{wheel}").map(Mk.size)
    N, Tp = fn(
        rover.geometry, (pose.theta1, pose.theta4), angles, loads(rover, mass_model), Mk[None], T
    )
    N, Tp = np.asarray(N), np.asarray(Tp).ravel()
    m = f * N[j] - np.abs(Tp)
    for i in drivers:
        m = np.minimum(m, f * N[i] - np.abs(T[i]))
    return m, np.all(N >= 0, axis=0)


def _flat_disparity(rover, M0):
    out = []
    for m in M0:
        rv = rover.with_(spring_preload=float(m))
        R = np.array(rb.static_reactions(rv, rb.flat_pose(rv), on_liftoff="report").vertical)
        out.append(np.abs(R - rv.weight / 3).max() / (rv.weight / 3))
    return np.array(out)


def _grid_search(rover, f, M0, F, free, max_disparity):
    """max over the grid of min over phases of max over drives of the phase's margin."""
    if free:
        F1, F2 = (a.ravel() for a in np.meshgrid(F, F))
    else:
        F1 = F2 = F
    nd = F1.size
    best_per_M = np.full(M0.size, np.inf)
    for wheel in "ABC":
        MM = np.repeat(M0, nd)
        m, ok = _grid_phase(rover, wheel, f, MM, np.tile(F1, M0.size), np.tile(F2, M0.size))
        m = np.where(ok, m, -np.inf).reshape(M0.size, nd).max(axis=1)
        best_per_M = np.minimum(best_per_M, m)
    best_per_M[_flat_disparity(rover, M0) > max_disparity] = -np.inf
    i = int(np.argmax(best_per_M))
    return best_per_M[i], M0[i]


@pytest.mark.parametrize(
    "f,k,max_disparity,free",
    [
        (0.55, 0.02, 1.0, False),
        (0.6, 0.02, 0.1, False),
        (0.55, 0.0, 1.0, False),
        (0.5, 0.02, 1.0, False),
        (0.55, 0.02, 1.0, True),
        (0.6, 0.0, 0.1, True),
    ],
)
def test_optimise_preload_against_a_dense_grid_search(f, k, max_disparity, free):
    rover = rb.Rover.paper(spring_k=k)
    opt = optimise_preload(
        rover,
        f,
        max_disparity=max_disparity,
        drive_split="free" if free else "equal",
        allow_infeasible=True,
    )
    M0 = np.linspace(0.0, 0.06, 121)  # 0.5 N*mm steps
    F = np.linspace(0.0, 3.0, 41 if free else 601)
    grid_best, grid_M = _grid_search(rover, f, M0, F, free, max_disparity)
    # the LP optimum is at least as good as any grid point, and the grid comes close to it
    assert opt.min_margin >= grid_best - 1e-9
    assert opt.min_margin - grid_best < 0.03
    # the LP's preload is where the grid's best margins are
    assert abs(opt.preload - grid_M) < 0.006
    assert opt.disparity <= max_disparity + 1e-9


def test_optimum_margins_agree_with_against_step(rover):
    rv = rover.with_(spring_k=0.02)
    opt = optimise_preload(rv, 0.55)
    assert opt.feasible and opt.min_margin > 0
    spring = rv.with_(spring_preload=opt.preload)
    for label, drives in opt.drives.items():
        res = rb.against_step(spring, label[0], drives, 0.55)
        for name, value in opt.margins[label].items():
            assert res.margins[name] == pytest.approx(value, abs=1e-9)
        assert res.spring_moment == pytest.approx(opt.spring_moments[label])
    assert min(min(m[n] for n in m if "grip" in n) for m in opt.margins.values()) == (
        pytest.approx(opt.min_margin, abs=1e-9)
    )
    assert opt.binding.split(": ")[1] in opt.margins[opt.binding.split(": ")[0]]
    assert opt.status and opt.solver == "highs"


def test_qpoases_finds_the_same_optimum(rover):
    rv = rover.with_(spring_k=0.02)
    a = optimise_preload(rv, 0.55, solver="highs")
    b = optimise_preload(rv, 0.55, solver="qpoases")
    assert b.min_margin == pytest.approx(a.min_margin, abs=1e-7)


def test_disparity_bound_limits_the_preload(rover):
    rv = rover.with_(spring_k=0.02)
    loose = optimise_preload(rv, 0.6, max_disparity=1.0)
    tight = optimise_preload(rv, 0.6, max_disparity=0.05)
    assert tight.disparity == pytest.approx(0.05, abs=1e-9)
    assert tight.preload < loose.preload
    assert tight.min_margin <= loose.min_margin
    assert any("disparity" in a for a in tight.active)


def test_infeasible_climb_raises_naming_the_binding_condition(rover):
    with pytest.raises(ValueError, match="no preload .* makes every phase climbable: .* grip"):
        optimise_preload(rover.with_(spring_k=0.02), 0.5)
    res = optimise_preload(rover.with_(spring_k=0.02), 0.5, allow_infeasible=True)
    assert not res.feasible and res.min_margin < 0


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"drive_split": "halves"}, "drive_split"),
        ({"solver": "nope"}, "solver"),
        ({"max_disparity": -1.0}, "max_disparity"),
        ({"preload_bounds": (0.02, 0.01)}, "preload_bounds"),
        ({"max_drive": 0.0}, "max_drive"),
        ({"face_friction": -1.0}, "face_friction"),
    ],
)
def test_optimise_bad_input(rover, kwargs, match):
    with pytest.raises(ValueError, match=match):
        optimise_preload(rover, 0.55, **kwargs)


def test_one_sided_spring_is_refused(rover):
    with pytest.raises(ValueError, match="spring_one_sided"):
        optimise_preload(rover.with_(spring_one_sided=True), 0.55)


@pytest.mark.parametrize("f", [0.8, 0.9, 1.0, 1.5])
def test_high_friction_needs_no_preload_even_when_the_rule_end_point_unloads_a_wheel(f):
    """With enough friction the front wheel starts without spring (Fig. 15's f = 1 has a
    feasible range): min_preload is 0, and against_step confirms a feasible drive."""
    rover = rb.Rover.paper()
    assert rb.min_preload(rover, f) == 0.0
    rng = feasible_range(rover, "A", driver="C", friction=f, mass_model="body")
    assert rng is not None
    mid = 0.5 * (rng.low + rng.high)
    assert rb.against_step(rover, "A", (0, 0, mid), f, mass_model="body").feasible


# -- independent references: the phase maps taken afresh from pressed_<wheel> -------------
def _ref_maps(rover, wl, wheel, height, direction):
    """(c, J, psi) of the phase and (fc, fs, psi0) of flat ground, by CasADi Jacobians of
    the generated ``pressed_<wheel>`` and ``vertical`` built here (the engine takes them
    from the exported ``step_phase_*`` kernels)."""
    import casadi as ca

    pose = step_pose(rover, wheel, height, direction)
    j = "ABC".index(wheel)
    sign = 1.0 if direction == "bogie_forward" else -1.0
    angles = [0.0, 0.0, 0.0]
    angles[j] = face_angle(rover, height, direction)
    z = ca.SX.sym("z", 4)
    T = ca.vertcat(*(sign * z[1 + i] if i != j else 0 for i in range(3)))
    N, Tp = function(f"pressed_{wheel}")(rover.geometry, (pose.theta1, pose.theta4), angles,
                                         wl, z[0], T)  # fmt: skip
    q = ca.vertcat(N, sign * Tp)
    c, J = ca.Function("q", [z], [q, ca.jacobian(q, z)])(np.zeros(4))
    flat = rb.flat_pose(rover)
    v = function("vertical")
    args = (rover.geometry, (flat.theta1, flat.theta4), (0.0, 0.0, 0.0), 1.0, wl)
    fc = np.asarray(v(*args, 0.0)).ravel()
    fs = np.asarray(v(*args, 1.0)).ravel() - fc
    return np.asarray(c).ravel(), np.asarray(J), pose.psi, fc, fs, flat.psi


# -- the fast scalar path of min_preload ----------------------------------------------------
def _reference_x(rover, f, ff, rule, mass_model, height, direction, signed):
    """(M_k0, F_i1, F_i2) by numpy from the phase maps, as min_preload computed it before
    its scalar fast path: ``grip_limit`` by ``numpy.linalg.solve`` (the no-preload check
    first; signed where none is needed, the least preload along the rule at which every
    check holds), ``best`` by one ``numpy.linalg.solve`` per vertex of the LP."""
    import itertools

    wl = loads(rover, mass_model)
    wheel = "A" if direction == "bogie_forward" else "C"
    c, J, _, fc, fs, _ = _ref_maps(rover, wl, wheel, height, direction)
    j = "ABC".index(wheel)
    i1, i2 = (i for i in range(3) if i != j)
    G = J[:, [0, 1 + i1, 1 + i2]]
    face_row, face_rhs = ff * G[j] - G[3], -(ff * c[j] - c[3])
    e = np.eye(3)
    # every check as a row R x >= h: Eq. 10, the drives >= 0, every wheel loaded, the
    # face's friction lifting the pressed wheel (t >= 0), the flat-ground loads
    checks = [face_row, e[1], e[2], G[i1], G[i2], G[j], G[3], *(fs[i] * e[0] for i in range(3))]
    check_rhs = [face_rhs, 0.0, 0.0, -c[i1], -c[i2], -c[j], -c[3], *(-fc[i] for i in range(3))]
    if rule == "grip_limit":
        A = np.array([face_row, e[1] - f * G[i1], e[2] - f * G[i2]])
        b = np.array([face_rhs, f * c[i1], f * c[i2]])
        F0 = np.linalg.solve(A[1:, 1:], b[1:])
        x0 = np.array([0.0, *F0])
        if face_row @ x0 - face_rhs < 0:
            return np.linalg.solve(A, b)
        if not signed:
            return x0
        # signed, no preload needed: the least M <= 0 along the rule's drives
        # F(M) = F0 + dF M at which every check still holds (issue 19)
        dF = np.linalg.solve(A[1:, 1:], -A[1:, 0])
        roots = []
        for row, h in zip(checks, check_rhs):
            a0, a1 = row @ x0 - h, row[0] + row[1:] @ dF
            if a1 > 1e-12 * (abs(row[0]) + np.abs(row[1:]) @ np.abs(dF)):  # falls with M
                roots.append(min(-a0 / a1, 0.0))
        M = max(roots)
        return np.array([M, *(F0 + dF * M)])
    else:
        rows, rhs = [face_row], [face_rhs]
        for k, i in enumerate((i1, i2)):
            rows += [f * G[i] - e[1 + k], e[1 + k], G[i]]
            rhs += [-f * c[i], 0.0, -c[i]]
        rows += [G[j], G[3], *(np.array([fs[i], 0.0, 0.0]) for i in range(3))]
        rhs += [-c[j], -c[3], *(-fc[i] for i in range(3))]
        if not signed:
            rows.append(e[0])
            rhs.append(0.0)
        R, h = np.array(rows), np.array(rhs)
        x = None
        for tri in itertools.combinations(range(len(R)), 3):
            A = R[list(tri)]
            d = np.linalg.det(A)
            if not math.isfinite(d) or abs(d) < 1e-12 * max(1.0, np.abs(A).max() ** 3):
                continue
            xt = np.linalg.solve(A, h[list(tri)])
            if np.all(R @ xt - h >= -1e-9) and (x is None or xt[0] < x[0]):
                x = xt
    if not signed and x[0] < 0:
        x = np.array([0.0, x[1], x[2]])
    return x


@settings(max_examples=150, deadline=None)
@given(
    f=st.floats(0.2, 1.5),
    ff=st.floats(0.2, 1.5),
    rule=st.sampled_from(["grip_limit", "best"]),
    mass_model=st.sampled_from(["body", "wheels"]),
    height=st.floats(0.005, 0.06),
    direction=st.sampled_from(["bogie_forward", "rocker_forward"]),
    signed=st.booleans(),
    e=st.sampled_from([0.0, 0.003, -0.004]),
)
def test_fast_min_preload_agrees_with_the_numpy_reference(
    rover, f, ff, rule, mass_model, height, direction, signed, e
):
    """min_preload (the engine's phase maps, Cramer's rule for all rows, all LP vertices at
    once) gives the reference preload (numpy.linalg.solve on maps taken afresh) to 1e-12
    N*m, and for ``grip_limit`` (a unique solution; LP vertices may tie) the same
    drives."""
    rv = rover.with_(e=e)
    try:
        sol = min_preload_solution(rv, f, face_friction=ff, drive_rule=rule,
                                   mass_model=mass_model, step_height=height,
                                   direction=direction, signed=signed)  # fmt: skip
    except ValueError:
        return  # rejected: the messages are checked by the tests above
    if sol.drive_rule != rule:
        return  # the zero-preload fallback: checked by the tests above
    M = sol.preload
    wheel = "A" if direction == "bogie_forward" else "C"
    x = [M, *(d for w, d in zip("ABC", sol.drives) if w != wheel)]
    ref = _reference_x(rv, f, ff, rule, mass_model, height, direction, signed)
    assert abs(M - ref[0]) <= 1e-12
    if rule == "grip_limit":  # a unique solution: the drives agree too
        assert np.abs(np.array(x) - ref).max() <= 1e-12
    assert min_preload(rv, f, face_friction=ff, drive_rule=rule, mass_model=mass_model,
                       step_height=height, direction=direction, signed=signed) == M  # fmt: skip


# -- optimise_preload: the cached LP against a formulation on CasADi symbols ---------------
def _reference_optimum(rover, f, max_disparity, free, direction, solver):
    """The smallest grip margin at the optimum by the LP built afresh on CasADi symbols
    from the generated ``pressed_<wheel>`` (as optimise_preload did before it cached its
    solver): ``(t, M_k0)``."""
    import casadi as ca

    wl = loads(rover, "wheels")
    W = wl[0] + 3 * wl[1]
    _, _, _, fc, fs, psi0 = _ref_maps(rover, wl, "A", rover.r, "bogie_forward")
    sign = 1.0 if direction == "bogie_forward" else -1.0
    M0, t = ca.SX.sym("M0"), ca.SX.sym("t")
    xs, g = [M0, t], []
    for wheel in "ABC" if direction == "bogie_forward" else "CBA":
        pose = step_pose(rover, wheel, rover.r, direction)
        j = "ABC".index(wheel)
        drivers = [i for i in range(3) if i != j]
        Fs = [ca.SX.sym(f"F{wheel}{i}") for i in drivers] if free else [ca.SX.sym(f"F{wheel}")]
        xs += Fs
        F = dict(zip(drivers, Fs if free else Fs * 2))
        angles = [0.0, 0.0, 0.0]
        angles[j] = face_angle(rover, rover.r, direction)
        Mk = M0 + rover.spring_k * (pose.psi - psi0)
        T = ca.vertcat(*(sign * F[i] if i != j else 0 for i in range(3)))
        N, Tp = function(f"pressed_{wheel}")(
            rover.geometry, (pose.theta1, pose.theta4), angles, wl, Mk, T
        )
        g += [f * N[j] - Tp - t, f * N[j] + Tp - t]
        g += [f * N[i] - F[i] - t for i in drivers] + [N[i] for i in range(3)]
    ng = len(g)
    g += [fc[i] + fs[i] * M0 for i in range(3)]
    lbg = [0.0] * ng + [W / 3 * (1 - max_disparity)] * 3
    ubg = [ca.inf] * ng + [W / 3 * (1 + max_disparity)] * 3
    x = ca.vertcat(*xs)
    opts = {"highs": {"output_flag": False}} if solver == "highs" else {"printLevel": "none"}
    S = ca.qpsol("ref", solver, {"x": x, "f": -t, "g": ca.vertcat(*g)}, opts)
    n = x.numel()
    sol = S(lbx=[0.0, -ca.inf] + [0.0] * (n - 2), ubx=ca.inf, lbg=lbg, ubg=ubg)
    xv = np.asarray(sol["x"]).ravel()
    return float(xv[1]), float(xv[0])


@pytest.mark.parametrize(
    "f,k,max_disparity,free,direction,solver",
    [
        (0.55, 0.02, 1.0, True, "bogie_forward", "highs"),
        (0.6, 0.0, 0.1, False, "bogie_forward", "highs"),
        (0.5, 0.3, 1.0, True, "rocker_forward", "highs"),
        (0.8, 0.02, 0.05, False, "rocker_forward", "highs"),
        (0.55, 0.02, 1.0, True, "bogie_forward", "qpoases"),
        (0.7, 0.0, 1.0, False, "rocker_forward", "qpoases"),
    ],
)
def test_cached_lp_agrees_with_the_lp_on_symbols(f, k, max_disparity, free, direction, solver):
    """The LP assembled from the phase maps and solved by the cached solver reaches the
    optimum of the LP built on symbols to 1e-12 N; its margins are those of against_step
    at its own drives to 1e-12."""
    rover = rb.Rover.paper(spring_k=k)
    opt = optimise_preload(
        rover, f, max_disparity=max_disparity, drive_split="free" if free else "equal",
        direction=direction, allow_infeasible=True, solver=solver,
    )  # fmt: skip
    t_ref, _ = _reference_optimum(rover, f, max_disparity, free, direction, solver)
    assert abs(opt.min_margin - t_ref) <= 1e-12
    spring = rover.with_(spring_preload=opt.preload)
    for label, drives in opt.drives.items():
        res = rb.against_step(spring, label[0], drives, f, direction=direction)
        for name, value in opt.margins[label].items():
            assert abs(res.margins[name] - value) <= 1e-12


@pytest.mark.parametrize("solver", ["highs", "qpoases"])
def test_optimise_preload_does_not_depend_on_earlier_calls(solver):
    """The reused (HiGHS) or rebuilt (qpOASES) solver gives the same answer before and
    after solving other problems of the same structure."""
    rover = rb.Rover.paper(spring_k=0.02)
    kw = {"drive_split": "free", "allow_infeasible": True, "solver": solver}
    first = optimise_preload(rover, 0.55, **kw)
    for f, md in ((0.4, 1.0), (0.9, 0.05), (0.7, 0.1), (1.1, 1.0)):
        optimise_preload(rover, f, max_disparity=md, **kw)
    assert optimise_preload(rover, 0.55, **kw) == first


def test_the_scalar_minimum_preload_refuses_many_rows(rover):
    """min_preload(r, [1., 2.]) answered 0.0 (the first row) without a word."""
    many = (
        {"friction": [1.0, 2.0]},
        {"friction": 0.6, "step_height": (0.01, 0.02)},
        {"friction": 0.6, "face_friction": np.array([0.5, 0.6])},
    )
    for kw in many:
        for answer in (rb.min_preload, rb.min_preload_solution):
            with pytest.raises(ValueError, match="one value here.*min_preload_batch"):
                answer(rover, **kw)
    assert rb.min_preload(rover, np.float64(0.6)) == rb.min_preload(rover, 0.6)


def test_flags_and_complex_numbers_are_refused_by_name(rover):
    """signed={} was accepted, complex frictions lost their imaginary part."""
    with pytest.raises(TypeError, match="signed must be True or False"):
        rb.min_preload(rover, 0.55, signed={})
    assert rb.min_preload(rover, 0.55, signed=np.bool_(False)) == rb.min_preload(rover, 0.55)
    with pytest.raises(ValueError, match="friction must be real numbers"):
        rb.min_preload_batch(rover, np.array([0.55 + 1j, 0.6]))
