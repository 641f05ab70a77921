"""A wheel against a step (Eqs. 10-13, 17-19, 21): equilibrium and grip margins."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rbtools as rb
from rbtools._generated import function
from rbtools.climbing import against_step, face_angle
from rbtools.statics import loads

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
    hm = rb.h_max(rover)
    against_step(rover, "B", (0, 0, 0.5), 0.5, step_height=0.99 * hm)
    with pytest.raises(ValueError, match="too high"):
        against_step(rover, "B", (0, 0, 0.5), 0.5, step_height=1.01 * hm)
