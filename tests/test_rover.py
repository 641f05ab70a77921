"""Rover parameters (Table I, Section 2.2) and Eq. 20."""

import math

import pytest

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.rover import h_max


def test_paper_rover_is_table_I(rover):
    for k, v in P.TABLE_I.items():
        got = getattr(rover, k)
        want = math.radians(v) if k in ("gamma", "beta") else v / 1000
        assert got == pytest.approx(want)
    assert rover.m_body == P.MASSES["m_body"] and rover.m_wheel == P.MASSES["m_wheel"]


@pytest.mark.parametrize(
    "field,value,match",
    [
        ("L1", -0.01, "L1 must be > 0"),
        ("r", 0.0, "r must be > 0"),
        ("L3", float("nan"), "L3 must be finite"),
        ("gamma", 4.0, r"gamma must lie in \(0, pi\)"),
        ("beta", 0.0, "beta"),
        ("m_wheel", -1.0, "m_wheel must be >= 0"),
        ("spring_k", -0.1, "spring_k must be >= 0"),
        ("e", float("inf"), "e must be finite"),
        ("g", "9.81", "g must be a real number"),
    ],
)
def test_invalid_values_raise_naming_the_field(field, value, match):
    with pytest.raises(ValueError, match=match):
        rb.Rover.paper(**{field: value})


def test_bogie_span_is_equal_wheel_spacing(rover):
    """Section 2: with wheels at one level the distance p between wheels is the same."""
    pose = rb.solve_pose(rover, (0, 0, 0))
    assert rover.bogie_span == pytest.approx(pose.B[0] - pose.A[0], abs=1e-12)
    assert pose.C[0] - pose.B[0] == pytest.approx(rover.bogie_span, abs=2e-4)


def test_h_max_eq20(rover):
    p = rover.bogie_span
    assert h_max(rover) == pytest.approx(math.sqrt(p**2 - rover.r**2))
    with pytest.raises(ValueError, match="bogie span"):
        h_max(rover.with_(r=0.2))
