"""rbtools.full.step: one wheel of one side of the whole rover against a step (issue 13
item 3; docs/model.md "One-sided obstacles").  The whole rover against the half rover
where the model says they must agree, and an independent reason where they differ."""

import math

import numpy as np
import pytest

from rbtools.full.model import FullRover, full_pose, half_rover
from rbtools.full.step import (
    STATICS,
    full_min_preload,
    full_optimise_preload,
    full_step_phase,
)
from rbtools.rover import Rover
from rbtools.step.preload import min_preload
from rbtools.step.preload_lp import optimise_preload

ROVERS = ["paper_full", "osr", "curiosity_chrono", "sawppy"]


def _file(name):
    return FullRover.from_toml(f"rovers/{name}.toml")


def _rot(pitch, roll):
    """Body to rover frame (roll about x after pitch about y), written out here."""
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, -sp], [0, 1, 0], [sp, 0, cp]])
    return Rx @ Ry


@pytest.mark.parametrize("side", ["left", "right"])
@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
@pytest.mark.parametrize("step_height", [None, 0.02])
@pytest.mark.parametrize("friction", [0.45, 0.55, 0.7])
def test_symmetric_rover_on_flat_other_side_is_the_half_rover(
    side, direction, step_height, friction
):
    """cg centred over the pivots, every wheel in its pivot's plane, the other side flat:
    P = W_b / 2 and tau = W_b x_cg / 2 = 0 in every phase, so each side is the half rover
    with half the body (Eq. 10 with the same affine forces): equal to 1e-9 N*m."""
    fr = FullRover.paper()
    r = full_min_preload(
        fr, side=side, step_height=step_height, friction=friction, direction=direction
    )
    half = min_preload(half_rover(fr), friction, step_height=step_height, direction=direction)
    assert r.half_rover == half
    assert abs(r.preload - half) <= 1e-9
    assert r.decoupled
    assert r.pivot_loads == pytest.approx((fr.m_body * fr.side.g / 2,) * 2, abs=1e-12)
    assert all(abs(v) < 1e-9 for v in r.residuals.values())
    assert r.statics == STATICS
    assert any("each side balances its own longitudinal forces" in s for s in STATICS)


@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
@pytest.mark.parametrize("step_height", [None, 0.02])
def test_symmetric_optimum_is_the_half_rovers(direction, step_height):
    """The three-phase LP of the whole rover's pressed side (the pressed side pitches the
    body by half its rocker's angle, which moves nothing with cg at the pivots) is the
    half rover's LP: the same optimum (1e-9 N) and preload."""
    fr = FullRover.paper()
    o = full_optimise_preload(
        fr, 0.55, step_height=step_height, direction=direction, allow_infeasible=True
    )
    h = optimise_preload(
        half_rover(fr), 0.55, step_height=step_height, direction=direction, allow_infeasible=True
    )
    assert o.decoupled
    assert abs(o.optimum.min_margin - h.min_margin) <= 1e-9
    assert abs(o.preload - h.preload) <= 1e-9
    assert abs(o.half_rover.min_margin - h.min_margin) <= 1e-12
    for label, (PL, PR) in o.pivot_loads.items():
        assert PL == pytest.approx(PR, abs=1e-12), label
        assert min(o.other_loads[label]) > 0


@pytest.mark.parametrize("cg_y", [-0.02, 0.02, 0.05])
def test_lateral_cg_shifts_the_pressed_sides_load(cg_y):
    """A lateral cg offset moves body load to that side by the lever rule
    P_L = W_b (y_D + y_cg) / (2 y_D) (the roll balance with every wheel in its pivot's
    plane); the pressed side is then the half rover carrying P_L at D: the same
    minimum preload to 1e-9, more than the symmetric one where it carries more."""
    fr = FullRover.paper().with_(cg=(0.0, cg_y, 0.0))
    Wb, yD = fr.m_body * fr.side.g, fr.half_tracks[3]
    sym = min_preload(half_rover(FullRover.paper()), 0.55)
    for side, sgn in (("left", 1), ("right", -1)):
        r = full_min_preload(fr, side=side, friction=0.55)
        P = Wb * (yD + sgn * cg_y) / (2 * yD)
        assert r.pivot_loads[0 if side == "left" else 1] == pytest.approx(P, abs=1e-12)
        assert abs(sum(r.pivot_loads) - Wb) < 1e-12
        ref = min_preload(fr.side.with_(m_body=P / fr.side.g, e=0.0), 0.55)
        assert abs(r.preload - ref) <= 1e-9
        assert (r.preload - sym) * (P - Wb / 2) > 0  # heavier pressed side: more preload
        assert r.half_rover == pytest.approx(sym, abs=0)  # the half rover cannot see it


def test_body_pitch_and_roll_carry_the_cg():
    """The other side's middle wheel on a 20 mm block pitches the body by half that
    rocker's angle and rolls it (Eqs. 4-7 per side, the differential): with cg (10, 0,
    30) mm the differential torque is W_b x_cg / 2 with x_cg, y_cg the rotated cg
    (written out here), and the pressed side is the half rover with P_L = W_b (y_D +
    y_cg) / (2 y_D) and e = tau / P_L: the same preload to 1e-9."""
    fr = FullRover.paper().with_(cg=(0.01, 0.0, 0.03))
    ho = (0.0, 0.02, 0.0)
    r = full_min_preload(fr, friction=0.55, other_heights=ho)
    pose = full_pose(fr, [0, 0, 0, *ho])
    assert pose.body_pitch == pytest.approx(pose.rocker.mean(), abs=1e-12)
    assert r.body_pitch == pose.body_pitch and r.body_roll == pose.body_roll
    assert abs(r.body_pitch) > 1e-3 and abs(r.body_roll) > 1e-3
    x_cg, y_cg, _ = _rot(pose.body_pitch, pose.body_roll) @ np.array(fr.cg)
    Wb, yD = fr.m_body * fr.side.g, fr.half_tracks[3]
    assert r.differential_torque == pytest.approx(Wb * x_cg / 2, abs=1e-12)
    P = Wb * (yD + y_cg) / (2 * yD)
    assert r.pivot_loads[0] == pytest.approx(P, abs=1e-12)
    ref = min_preload(fr.side.with_(m_body=P / fr.side.g, e=Wb * x_cg / 2 / P), 0.55)
    assert abs(r.preload - ref) <= 1e-9
    assert all(abs(v) < 1e-9 for v in r.residuals.values())


@pytest.mark.parametrize("name", ROVERS)
@pytest.mark.parametrize("side", ["left", "right"])
def test_whole_rover_balances_at_the_answer(name, side):
    """At the minimum preload (face of height r: vertical, its friction the pressed
    wheel's vertical force) the six vertical forces carry the weight and their roll
    moment balances the body's (flat other side: no pitch or roll, y_cg = cg_y), summed
    here from the result's own loads; residuals < 1e-9 of the weight."""
    fr = _file(name)
    r = full_min_preload(fr, side=side, friction=0.4)  # low: most files need a preload
    k = 0 if side == "left" else 1
    Fz = r.normal.copy()
    Fz[3 * k] = r.face_friction_needed  # wheel A of the pressed side, on the face
    W = fr.weight
    assert abs(Fz.sum() - W) < 1e-9 * W
    y = fr.half_tracks
    roll = sum(y[i] * (Fz[i] - Fz[3 + i]) for i in range(3))
    assert abs(roll - fr.m_body * fr.side.g * fr.cg[1]) < 1e-9 * W
    assert all(abs(v) < 1e-9 * W for v in r.residuals.values())
    assert (r.normal > 0).all()


def test_unequal_tracks_explain_the_difference():
    """Sawppy's wheels do not run in its pivots' planes: the pressed side's wheel forces
    have a roll moment rho about its pivot line, which moves body load between the
    pivots (y_D (P_L - P_R) = W_b y_cg - rho_L + rho_R, rho from the result's loads
    here), so full and half rover differ; with every track set to the pivot track they
    agree to 1e-9 again.  At the answer the effective half rover reproduces it."""
    fr = _file("sawppy")
    r = full_min_preload(fr, friction=0.55)
    assert not r.decoupled
    assert abs(r.preload - r.half_rover) > 1e-5
    y = fr.half_tracks
    Fz = r.normal.copy()
    Fz[0] = r.face_friction_needed
    rho = [sum((y[i] - y[3]) * Fz[3 * s + i] for i in range(3)) for s in (0, 1)]
    Wb = fr.m_body * fr.side.g
    lhs = y[3] * (r.pivot_loads[0] - r.pivot_loads[1])
    assert lhs == pytest.approx(Wb * fr.cg[1] - rho[0] + rho[1], abs=1e-9)
    assert abs(lhs) > 1e-3
    assert abs(min_preload(r.effective_side, 0.55) - r.preload) <= 1e-9
    same = fr.with_(track=2 * y[3], pivot_track=2 * y[3])
    r2 = full_min_preload(same, friction=0.55)
    assert r2.decoupled
    assert abs(r2.preload - r2.half_rover) <= 1e-9


def test_step_phase_map_is_exact():
    """The substituted map q0 + J z of the pressed side agrees with the effective half
    rover's phase at the pivot load it gives (linearity in the pivot load, Sawppy)."""
    from rbtools.step.phase import step_phase

    fr = _file("sawppy")
    fp = full_step_phase(fr, "B")
    z = np.array([0.05, 0.0, 0.0, 2.0])
    P = fp.pivot_loads(z)[0]
    eff = fr.side.with_(m_body=P / fr.side.g, e=fp.tau / P)
    ph = step_phase(eff, "B", None, "bogie_forward", "wheels", 0.0)
    q_full = fp.phase.q0[0] + fp.phase.J[0] @ z
    q_eff = ph.q0[0] + ph.J[0] @ z
    assert np.allclose(q_full, q_eff, atol=1e-12)


def test_bad_input():
    fr = FullRover.paper()
    with pytest.raises(ValueError, match="side must be"):
        full_min_preload(fr, side="up", friction=0.55)
    with pytest.raises(ValueError, match="not the first"):
        full_min_preload(fr, "B", friction=0.55)
    with pytest.raises(ValueError, match="friction is required"):
        full_min_preload(fr)
    with pytest.raises(ValueError, match="other_heights"):
        full_min_preload(fr, friction=0.55, other_heights=(0.0, math.nan, 0.0))
    with pytest.raises(ValueError, match="other side on heights"):
        full_min_preload(fr, friction=0.55, other_heights=(0.0, 0.3, 0.0))
    with pytest.raises(ValueError, match="pivot"):
        full_min_preload(fr.with_(cg=(0.0, 0.3, 0.0)), friction=0.55)
    with pytest.raises(ValueError, match="face_friction"):
        full_min_preload(fr, friction=0.55, face_friction=-1.0)


def _one_sided(k, one_sided=True):
    side = Rover.paper().with_(spring_k=k, spring_one_sided=one_sided)
    return FullRover(
        side=side, track=(0.26, 0.2, 0.22), pivot_track=0.16, m_body=1.0, cg=(0.01, 0.0, 0.03)
    )


def test_one_sided_spring_of_the_other_side_on_its_branch():
    """A one-sided spring (Eq. 14 clipped at zero) is piecewise linear in the preload:
    the other side's A on a 20 mm block puts its psi below psi0, so its spring is slack
    below other_slack_below = -k (psi - psi0).  The map must be built on the branch of
    the answer: the whole rover balances there (roll residual from the other side's own
    clipped loads, < 1e-9; a secant across the kink left 1e-2 N*m); where the answer lies
    above the kink (k = 0.3) it is the linear spring's; where the other spring is slack
    at it (k = 2, 4) it cannot depend on k (that spring gives no moment)."""
    ho = (0.02, 0.0, 0.0)
    r = full_min_preload(_one_sided(0.3), friction=0.45, other_heights=ho)
    lin = full_min_preload(_one_sided(0.3, False), friction=0.45, other_heights=ho)
    fp = full_step_phase(_one_sided(0.3), "A", other_heights=ho)
    assert 0 < fp.other_slack_below < r.preload
    assert abs(r.preload - lin.preload) <= 1e-12
    slack = [full_min_preload(_one_sided(k), friction=0.45, other_heights=ho) for k in (2.0, 4.0)]
    for k, s in zip((2.0, 4.0), slack):
        assert s.preload < full_step_phase(_one_sided(k), "A", other_heights=ho).other_slack_below
    assert abs(slack[0].preload - slack[1].preload) <= 1e-12
    for res in (r, *slack):
        assert all(abs(v) < 1e-9 for v in res.residuals.values()), res.residuals
    with pytest.raises(ValueError, match="never slack"):
        full_step_phase(_one_sided(0.3, False), "A", other_heights=ho, other_spring_slack=True)


def test_choices_and_assumptions_of_the_whole_rover():
    """A drive rule that is not one of DRIVE_RULES and an unknown LP solver are refused
    naming the parameter (the rule answered with another rule's preload, the solver
    raised CasADi's RuntimeError), and the optimum carries the whole rover's weight in
    its assumptions (it carried the pressed side's flat-ground load)."""
    fr = FullRover.paper()
    with pytest.raises(ValueError, match="drive_rule must be one of"):
        full_min_preload(fr, friction=0.5, drive_rule="bogus")
    with pytest.raises(ValueError, match="solver must be one of"):
        full_optimise_preload(fr, 0.5, solver="bogus")
    o = full_optimise_preload(fr.with_(cg=(0.0, 0.02, 0.0)), 0.5, allow_infeasible=True)
    assert o.assumptions.weight == pytest.approx(fr.weight, abs=1e-12)
    assert o.optimum.assumptions is o.assumptions


def test_one_sided_spring_without_an_answer_on_its_slack_branch():
    """When the other side's one-sided spring is slack below a preload where the slack
    branch has no answer, the other branch's answer (0, below the kink, where that
    branch's line does not hold) is not returned: the refusal names the slack range and
    the slack branch's reason."""
    side = Rover.paper().with_(spring_k=2.0, spring_one_sided=True)
    fr = FullRover(
        side=side,
        track=(0.1726, 0.143, 0.2791),
        pivot_track=0.1681,
        m_body=2.279,
        cg=(0.0469, -0.0261, -0.0493),
    )
    with pytest.raises(ValueError, match=r"spring slack \(preload below .*lifts wheel C"):
        full_min_preload(
            fr,
            friction=0.332,
            other_heights=(0.011, -0.0006, 0.025),
            step_height=0.5 * side.r,
            direction="rocker_forward",
        )
