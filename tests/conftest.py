import math

import pytest

import rbtools as rb


@pytest.fixture(scope="session")
def rover() -> rb.Rover:
    return rb.Rover.paper()


@pytest.fixture(scope="session")
def rover_tables() -> rb.Rover:
    """The paper's rover with the wheel-motor mass that reproduces the printed reactions
    of Tables II-V (0.0595 kg instead of the stated 0.052 kg; see docs/errata.md)."""
    return rb.Rover.paper(m_wheel=0.0595)


def deg(x):
    return math.degrees(x)
