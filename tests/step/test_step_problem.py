"""The step problem (rbtools/step/problem.py): one check of the settings every step
answer repeats, and the assumptions an answer carries."""

import dataclasses
import math

import pytest

import rbtools as rb
from rbtools.step.problem import StepProblem
from rbtools.traction import FRICTION_MAX

PAPER = rb.Rover.paper()


def test_defaults_are_the_librarys():
    pb = StepProblem(PAPER, 0.55)
    assert pb.direction is rb.Direction.of("bogie_forward")
    assert (pb.mass_model, pb.drives) == ("wheels", "propel")
    assert pb.face == 0.55 and pb.face_friction is None
    assert StepProblem(PAPER, 0.55, 0.3).face == 0.3


@pytest.mark.parametrize(
    "kw,names",
    [
        (dict(friction=math.nan), "friction coefficients"),
        (dict(friction=-0.1), "friction coefficients"),
        (dict(friction=0.5, face_friction=FRICTION_MAX * 2), "friction coefficients"),
        (dict(friction=0.5, direction="sideways"), "direction"),
        (dict(friction=0.5, drives="reverse"), "drives"),
        (dict(friction=0.5, mass_model="chassis"), "mass_model"),
    ],
)
def test_bad_settings_name_the_parameter(kw, names):
    with pytest.raises(ValueError, match=names):
        StepProblem(PAPER, **kw)


def test_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        StepProblem(PAPER, 0.55).friction = 0.6


def test_answers_carry_the_problems_assumptions():
    """climbable_height and min_friction take their assumptions from the problem."""
    ch = rb.climbable_height(PAPER, 0.55, face_friction=0.4, drives="brake")
    want = StepProblem(PAPER, 0.55, 0.4, drives="brake").assumptions("free (any admissible)")
    assert ch.assumptions == want
    mf = rb.min_friction(PAPER, direction="rocker_forward")
    assert mf.assumptions.direction == "rocker_forward" and mf.assumptions.friction is None
    assert mf.assumptions.step_height == pytest.approx(PAPER.r)
