"""The step-phase engine (rbtools/step/phase.py) and the invariants every answer built on it
must keep, over many random rovers (issue 9).

* Eq. 10-11 and the unilateral contacts through one set of rows (``grip_rows``);
* the exported affine map ``q = q0 + J z`` against finite differences of the generated
  ``pressed_<wheel>`` and against the general equilibrium of the same pose;
* the same assumptions give consistent answers: the least preload over any admissible
  drives is never above the preload that ``optimise_preload`` finds feasible, and a
  batch row is the scalar answer (every drive rule, friction 0 included).
"""

import math

import numpy as np
import pytest

import rbtools as rb
from rbtools.kernels.artifacts import function
from rbtools.step.phase import Direction, grip_margins, grip_rows, step_phase
from rbtools.step.preload import DRIVE_RULES, min_preload_batch
from rbtools.traction import Traction


def random_rovers(n: int, seed: int):
    """Valid rovers around the paper's: links, angles and radius within +-30 %
    (angles +-15 %), masses, payload eccentricity and spring stiffness varied."""
    rng = np.random.default_rng(seed)
    base = rb.Rover.paper()
    out = []
    while len(out) < n:
        u = rng.uniform(0.7, 1.3, 5)
        try:
            rv = base.with_(
                L1=base.L1 * u[0], L2=base.L2 * u[1], L3=base.L3 * u[2], L4=base.L4 * u[3],
                r=base.r * u[4], gamma=base.gamma * rng.uniform(0.85, 1.15),
                beta=base.beta * rng.uniform(0.85, 1.15), m_body=rng.uniform(0.2, 2.0),
                m_wheel=rng.uniform(0.0, 0.2), e=rng.uniform(-0.01, 0.01),
                spring_k=rng.choice([0.0, rng.uniform(0.0, 0.1)]),
            )  # fmt: skip
            rb.flat_pose(rv)
        except ValueError:
            continue
        out.append(rv)
    return out


ROVERS = random_rovers(1000, seed=9)


# -- the engine ------------------------------------------------------------------------------
@pytest.mark.parametrize("direction", list(Direction))
@pytest.mark.parametrize("wheel", "ABC")
def test_phase_map_is_the_derivative_of_pressed(wheel, direction):
    """J = d q / d (M_k, F) of the exported kernel agrees with central differences of the
    generated pressed_<wheel> (Eqs. 10-21), and q0 with its value."""
    rng = np.random.default_rng(1)
    f = function(f"pressed_{wheel}")
    for rover in ROVERS[:40]:
        H = float(rng.uniform(0.3, 1.4) * rover.r)
        ph = step_phase(rover, wheel, H, direction)
        if not ph.valid[0]:
            continue
        j, sign = ph.j, direction.sign
        angles = [0.0, 0.0, 0.0]
        angles[j] = float(ph.face_angle[0])
        theta = (float(ph.theta[0, 0]), float(ph.theta[0, 3]))

        def q(z, j=j, sign=sign, rover=rover, theta=theta, angles=angles, ph=ph):
            T = [sign * z[1 + i] if i != j else 0.0 for i in range(3)]
            N, Tp = f(rover.geometry, theta, angles, ph.loads, z[0], T)
            return np.array([*np.asarray(N).ravel(), sign * float(Tp)])

        z0 = rng.normal(size=4)
        eps = 1e-6
        J_fd = np.column_stack([(q(z0 + eps * e) - q(z0 - eps * e)) / (2 * eps) for e in np.eye(4)])
        np.testing.assert_allclose(ph.J[0], J_fd, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(ph.q0[0], q(np.zeros(4)), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("direction", list(Direction))
def test_phase_forces_satisfy_the_general_equilibrium(direction):
    """Forces from the affine map solve the general equilibrium M x = b that the kernel
    exports for the same pose (two generated outputs, one model): residual < 1e-9 N."""
    rng = np.random.default_rng(2)
    n = 0
    for rover in ROVERS[:200]:
        for wheel in "ABC":
            ph = step_phase(rover, wheel, float(rng.uniform(0.3, 1.4) * rover.r), direction)
            if not ph.valid[0]:
                continue
            F = rng.uniform(0.0, 2.0, 3)
            N, T = ph.forces(F)
            x = np.concatenate([N[0], T[0]])
            res = ph.M_eq[0] @ x - ph.b_eq[0]
            assert np.abs(res).max() < 1e-9, (rover, wheel)
            n += 1
    assert n > 300


def test_grip_rows_are_the_traction_limit():
    """Eq. 9 (Traction.limit) on the ground, f_face N on the face, N >= 0: the margins
    from grip_rows at given forces are limit - |T| and N."""
    rng = np.random.default_rng(3)
    tr = Traction(0.6, cohesion=200.0, contact_area=1e-3)
    N = rng.uniform(-1, 3, (50, 3))
    T = rng.uniform(-2, 2, (50, 3))
    for j in range(3):
        limits, m = grip_margins(N, T, j, tr.friction, 0.4, tr.cohesion * tr.contact_area)
        for k in range(50):
            for i, w in enumerate("ABC"):
                lim = 0.4 * N[k, i] if i == j else tr.limit(N[k, i])
                assert limits[k, i] == pytest.approx(lim, abs=1e-15)
                assert m[f"{w} grip"][k] == pytest.approx(lim - abs(T[k, i]), abs=1e-15)
                assert m[f"{w} loaded"][k] == N[k, i]
        rows = grip_rows(N[:, :, None], T[:, :, None], j, 0.6, 0.4, 0.2)[:, :, 0]
        assert rows.shape == (50, 9)


@pytest.mark.parametrize("direction", list(Direction))
def test_against_step_batch_is_the_phase_map_at_the_drives(direction):
    """One pass of the generated step_contact kernel gives the forces of the phase's
    affine map ``q0 + J z`` (Phase.forces), the grip margins of ``grip_margins`` at
    those forces, and forces that solve the general equilibrium ``M x = b`` of the pose
    (residual < 1e-9 N); the vertical force and push of the pressed wheel are the face's
    normal and friction resolved at the face angle."""
    rng = np.random.default_rng(7)
    checked = 0
    for rover in ROVERS[:60]:
        n = 64
        H = rng.uniform(0.3, 1.4, n) * rover.r
        F = rng.uniform(-1.0, 3.0, (n, 3))
        f = rng.uniform(0.0, 1.2, n)
        for wheel in "ABC":
            b = rb.against_step_batch(
                rover, wheel, F, f, step_height=H, direction=direction, on_invalid="mask"
            )
            ph = b.phase
            N, T = ph.forces(F)
            v = ph.valid
            assert np.array_equal(b.valid, v)
            assert np.isnan(b.normal[~v]).all() and not b.feasible[~v].any()
            scale = max(1.0, float(np.abs(N[v]).max(initial=0.0)))
            np.testing.assert_allclose(b.normal[v], N[v], rtol=1e-12, atol=1e-12 * scale)
            np.testing.assert_allclose(b.tangential[v], T[v], rtol=1e-12, atol=1e-12 * scale)
            push, fz = ph.face_force(N, T)
            np.testing.assert_allclose(b.push[v], push[v], rtol=1e-12, atol=1e-12 * scale)
            np.testing.assert_allclose(b.vertical[v, ph.j], fz[v], rtol=1e-12, atol=1e-12 * scale)
            _, m = grip_margins(N, T, ph.j, f, f, 0.0)
            for name, col in b.margins.items():
                np.testing.assert_allclose(col[v], m[name][v], rtol=1e-12, atol=1e-12 * scale)
            for k in np.flatnonzero(v):
                x = np.concatenate([b.normal[k], b.tangential[k]])
                assert np.abs(ph.M_eq[k] @ x - ph.b_eq[k]).max() < 1e-9
                a, s = ph.face_angle[k], ph.sign
                Nj, t = b.normal[k, ph.j], s * b.tangential[k, ph.j]
                assert b.vertical[k, ph.j] == pytest.approx(
                    Nj * math.cos(a) - t * math.sin(a), abs=1e-12 * scale
                )
                assert b.push[k] == pytest.approx(
                    s * (-Nj * math.sin(a) - t * math.cos(a)), abs=1e-12 * scale
                )
                checked += 1
    assert checked > 5000


@pytest.mark.parametrize("per_row", [False, True])
def test_grip_rows_of_affine_forces_are_the_rows_at_their_values(per_row):
    """The grip rows are linear in the forces and the cohesion: rows over affine forms,
    evaluated at x, equal the rows at the forces the forms take at x (one friction for
    every row: the linear map read off grip_<wheel>; per row: row by row)."""
    rng = np.random.default_rng(4)
    n, m = 40, 4
    N = rng.uniform(-1, 3, (n, 3, m))
    T = rng.uniform(-2, 2, (n, 3, m))
    x = rng.uniform(-1, 1, (n, m - 1))
    f = rng.uniform(0.0, 1.0, n) if per_row else 0.7
    ff = rng.uniform(0.0, 1.0, n) if per_row else 0.3
    for j in range(3):
        rows = grip_rows(N, T, j, f, ff, 0.25)
        at = rows[:, :, 0] + np.einsum("nrk,nk->nr", rows[:, :, 1:], x)
        Nx = N[:, :, 0] + np.einsum("nik,nk->ni", N[:, :, 1:], x)
        Tx = T[:, :, 0] + np.einsum("nik,nk->ni", T[:, :, 1:], x)
        direct = grip_rows(Nx[:, :, None], Tx[:, :, None], j, f, ff, 0.25)[:, :, 0]
        np.testing.assert_allclose(at, direct, rtol=1e-12, atol=1e-12)
        fv = np.broadcast_to(f, n)
        ffv = np.broadcast_to(ff, n)
        for i in range(3):
            lim = ffv * Nx[:, i] if i == j else 0.25 + fv * Nx[:, i]
            np.testing.assert_allclose(direct[:, 3 * i], lim - Tx[:, i], atol=1e-12)
            np.testing.assert_allclose(direct[:, 3 * i + 1], lim + Tx[:, i], atol=1e-12)
            np.testing.assert_array_equal(direct[:, 3 * i + 2], Nx[:, i])


# -- one set of assumptions: min_preload and optimise_preload agree -----------------------
def test_least_preload_is_never_above_the_optimised_feasible_preload():
    """Under the same assumptions (mass model, step, direction, friction), the least
    preload with any admissible drives (min_preload, rule "best") is <= the preload
    optimise_preload returns whenever that is feasible (its first-phase drives are
    admissible), to 1e-9 N*m; over 1000 random rovers and frictions."""
    rng = np.random.default_rng(4)
    n_feasible = 0
    for rover in ROVERS:
        f = float(rng.uniform(0.3, 1.2))
        H = float(rng.uniform(0.5, 1.2) * rover.r)
        mass_model = str(rng.choice(["wheels", "body"]))
        direction = str(rng.choice(["bogie_forward", "rocker_forward"]))
        kw = {"step_height": H, "mass_model": mass_model, "direction": direction}
        try:
            opt = rb.optimise_preload(rover, f, allow_infeasible=True, **kw)
        except ValueError:
            continue  # a phase of the climb does not exist for this step
        if not opt.feasible:
            continue
        n_feasible += 1
        least = rb.min_preload(rover, f, drive_rule="best", **kw)
        assert least <= opt.preload + 1e-9, (rover, f, kw, least, opt.preload)
    assert n_feasible > 100


# -- a batch row is the scalar answer --------------------------------------------------------
@pytest.mark.parametrize("rule", DRIVE_RULES)
def test_min_preload_batch_is_min_preload_row_by_row(rule):
    """For every drive rule and 1000 random rovers, each row of min_preload_batch (step
    heights and frictions varying, friction 0 included) is min_preload's answer or its
    error, and the answer carries the same assumptions."""
    rng = np.random.default_rng(5)
    n_valid = n_error = 0
    for rover in ROVERS:
        f = np.concatenate([[0.0], rng.uniform(0.2, 1.3, 3)])
        H = rng.uniform(0.3, 1.5, 4) * rover.r
        mass_model = str(rng.choice(["wheels", "body"]))
        direction = str(rng.choice(["bogie_forward", "rocker_forward"]))
        kw = {"drive_rule": rule, "mass_model": mass_model, "direction": direction}
        b = min_preload_batch(rover, f, step_height=H, on_invalid="mask", **kw)
        for i in range(4):
            try:
                m = rb.min_preload(rover, float(f[i]), step_height=float(H[i]), **kw)
            except ValueError as exc:
                assert not b.valid[i] and b.error(i) == str(exc), (rover, i)
                assert math.isnan(b.preload[i])
                n_error += 1
                continue
            assert b.valid[i], (rover, i, b.error(i))
            assert abs(b.preload[i] - m) <= 1e-12 * max(1.0, abs(m))
            n_valid += 1
    assert n_valid > 100 and n_error > 100


def test_friction_zero_is_refused_by_batch_and_scalar_alike():
    """The issue's case: with f = 0 no drive can push, so no preload makes Eq. 10 hold;
    the batch row is not valid wherever the scalar raises."""
    rover = rb.Rover.paper()
    b = min_preload_batch(rover, [0.0, 0.55], on_invalid="mask")
    with pytest.raises(ValueError):
        rb.min_preload(rover, 0.0)
    assert not b.valid[0] and b.valid[1]
    assert b.preload[1] == rb.min_preload(rover, 0.55)


def test_results_carry_their_assumptions():
    rover = rb.Rover.paper()
    sol = rb.min_preload_solution(rover, 0.55, mass_model="body", step_height=0.03)
    a = sol.assumptions
    assert (a.mass_model, a.step_height, a.friction, a.face_friction) == ("body", 0.03, 0.55, 0.55)
    assert a.direction == "bogie_forward" and a.drive_rule == "grip_limit"
    c = rb.against_step(rover, "B", (0, 0.2, 0.4), 0.6)
    assert (c.assumptions.mass_model, c.assumptions.line) == ("wheels", "contact")
    assert c.assumptions.describe().startswith("assumptions: mass model wheels, line contact")
    R = rb.static_reactions(rover, rb.solve_pose(rover, (0, 0, 0)))
    assert (R.assumptions.mass_model, R.assumptions.line) == ("wheels", "contact")
