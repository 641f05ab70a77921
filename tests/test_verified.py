"""rbtools.optimise_design(verify_dynamics=True) (rbtools/verified.py): the optimum's
climb checked in MuJoCo at 0.95x and 1.05x of its climbable height (issue 19, item 6)."""

import pytest

import rbtools as rb
from rbtools.design.optimise import optimise_design as design_only

pytest.importorskip("mujoco")


def test_the_optimum_carries_the_simulated_climb():
    kw = dict(friction=0.55, bounds={"L1": (0.070, 0.075)}, starts=1)
    opt = rb.optimise_design(
        rb.Rover.paper(), "climbable_height", ("L1",), verify_dynamics=True, **kw
    )
    plain = design_only(rb.Rover.paper(), "climbable_height", ("L1",), **kw)
    assert opt.value == plain.value and opt.rover == plain.rover  # the same optimum
    dyn = opt.verification["dynamics"]
    assert dyn["verify_dynamics"] and dyn["friction"] == [0.55, 0.55]  # static, dynamic
    assert dyn["height_mm"] == pytest.approx(1000 * opt.value)
    assert dyn["below"]["height_mm"] == pytest.approx(950 * opt.value)
    assert dyn["above"]["height_mm"] == pytest.approx(1050 * opt.value)
    assert dyn["agrees"] == (dyn["below"]["climbed"] and not dyn["above"]["climbed"])
    assert "dynamics" not in plain.verification
    assert rb.optimise_design.__doc__.count("verify_dynamics") >= 1


def test_verify_dynamics_is_for_the_climbable_height():
    with pytest.raises(ValueError, match="verify_dynamics applies"):
        rb.optimise_design(rb.Rover.paper(), "load_disparity", ("L1",), verify_dynamics=True)
