"""``rbtools loads --full`` and ``rbtools min-preload --full`` (issue 13 item 7): the
whole rover's answers on the command line agree with the library, --json is strict JSON
with units in the keys, one-side options are refused with --full."""

import json
import math

import numpy as np
import pytest

import rbtools as rb
from rbtools import cli
from rbtools.full.model import FULL_WHEELS, FullRover, full_pose, full_static_reactions

ROVERS = ["paper_full", "osr", "curiosity_chrono", "sawppy"]


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys, *argv):
    code, out, err = run(capsys, *argv, "--json", "--quiet")
    assert code == 0, err
    return json.loads(out, parse_constant=lambda c: pytest.fail(f"not strict JSON: {c}"))


@pytest.mark.parametrize("name", ROVERS)
def test_loads_full_matches_the_library(capsys, name):
    """Six normal loads (N) of full_static_reactions on the given heights; they carry
    the weight (force balance along gravity)."""
    path = f"rovers/{name}.toml"
    h_mm = ["5", "0", "0", "0", "2", "0"]
    d = run_json(capsys, "loads", "--full", "--rover", path, "--h-mm", *h_mm)
    fr = FullRover.from_toml(path)
    R = full_static_reactions(fr, full_pose(fr, [float(v) / 1000 for v in h_mm]))
    assert d["wheels"] == list(FULL_WHEELS)
    assert d["normal_N"] == pytest.approx(list(R.normal), abs=1e-9)
    assert d["lifted_off"] == [False] * 6 and d["lifted_off_wheels"] == []
    assert abs(sum(d["normal_N"]) - d["weight_N"]) < 1e-9 * d["weight_N"]
    assert d["h_mm"] == pytest.approx([float(v) for v in h_mm])
    assert d["assumptions"]["mass_model"] == "wheels" and d["assumptions"]["line"] == "contact"
    assert "parallel to gravity" in d["statics"]
    code, out, _ = run(capsys, "loads", "--full", "--rover", path)
    assert code == 0 and "assumptions:" in out and "A_R" in out and "lifted off" in out


def test_loads_full_lift_off(capsys):
    """A preload that lifts a wheel: refused, or with --allow-liftoff the raw loads with
    the flags (a negative load never reported as valid)."""
    args = ("loads", "--full", "--preload-nmm", "2000")
    code, _, err = run(capsys, *args)
    assert code == 2 and "pulling reaction" in err and "--allow-liftoff" in err
    d = run_json(capsys, *args, "--allow-liftoff")
    flags = np.array(d["lifted_off"])
    assert flags.any() and (np.array(d["normal_N"])[flags] < 0).all()
    assert d["lifted_off_wheels"] == [w for w, b in zip(FULL_WHEELS, flags) if b]


@pytest.mark.parametrize(
    "argv, needle",
    [
        (("loads", "--full", "--h-mm", "1", "2", "3"), "six heights"),
        (("loads", "--h-mm", "1", "2", "3", "4", "5", "6"), "six with --full"),
        (("loads", "--full", "--slope-deg", "5"), "--slope-deg does not apply"),
        (("loads", "--full", "--mass-model", "body"), "--mass-model does not apply"),
        (("loads", "--full", "--line", "centre"), "--line does not apply"),
        (("loads", "--track-mm", "200"), "needs --full"),
        (("min-preload", "--full", "--signed"), "--signed does not apply"),
        (("min-preload", "--full", "--weight-n", "5"), "--weight-n does not apply"),
        (("min-preload", "--side", "right"), "--side needs --full"),
        (("min-preload", "--other-h-mm", "0", "1", "0"), "needs --full"),
        (("min-preload", "--full", "--rover", "rovers/paper.toml"), "--track-mm"),
        (("min-preload", "--full", "--other-h-mm", "0", "300", "0"), "unreachable"),
    ],
)
def test_full_refuses_what_does_not_apply(capsys, argv, needle):
    code, out, err = run(capsys, *argv)
    assert code == 2 and needle in err and "Traceback" not in err and out == ""
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("name", ROVERS)
@pytest.mark.parametrize("side", ["left", "right"])
def test_min_preload_full_matches_the_library(capsys, name, side):
    """The CLI's answer is full_min_preload's, with the half rover's beside it."""
    path = f"rovers/{name}.toml"
    d = run_json(
        capsys, "min-preload", "--full", "--rover", path, "--side", side, "--friction", "0.4"
    )
    sol = rb.full_min_preload(FullRover.from_toml(path), side=side, friction=0.4)
    assert d["preload_Nmm"] == pytest.approx(sol.preload * 1000, abs=1e-9)
    assert d["half_rover_preload_Nmm"] == pytest.approx(sol.half_rover * 1000, abs=1e-9)
    assert d["normal_N"] == pytest.approx(list(sol.normal), abs=1e-9)
    assert d["pivot_loads_N"] == pytest.approx(list(sol.pivot_loads), abs=1e-9)
    assert d["pressed"] == f"A_{side[0].upper()}"
    assert d["decoupled"] == (name == "paper_full")
    assert all(abs(v) < 1e-9 * sol.assumptions.weight for v in d["residuals"].values())
    assert d["assumptions"]["drive_rule"] == "grip_limit" and d["statics"]


def test_min_preload_full_other_side_and_sweep(capsys):
    """--other-h-mm raises the other side (pitch = half its rocker's, roll), --k sets
    both springs' stiffness; --sweep-friction gives a row per friction, full beside
    half."""
    d = run_json(
        capsys, "min-preload", "--full", "--other-h-mm", "0", "20", "0", "--k-nmm-per-rad", "100"
    )
    fr = FullRover.paper()
    fr = fr.with_(side=fr.side.with_(spring_k=0.1))
    sol = rb.full_min_preload(fr, friction=0.55, other_heights=(0.0, 0.02, 0.0))
    assert d["preload_Nmm"] == pytest.approx(sol.preload * 1000, abs=1e-9)
    assert d["body_pitch_deg"] == pytest.approx(math.degrees(sol.body_pitch), abs=1e-12)
    assert abs(d["body_roll_deg"]) > 0.1
    s = run_json(capsys, "min-preload", "--full", "--sweep-friction", "0.4", "0.7", "4")
    assert [p["friction"] for p in s["sweep"]] == pytest.approx([0.4, 0.5, 0.6, 0.7])
    for p in s["sweep"]:
        assert p["preload_Nmm"] == pytest.approx(p["half_rover_preload_Nmm"], abs=1e-9)
    assert "friction" not in s["assumptions"]


def test_turn_on_a_radius(capsys):
    """``turn --radius-mm``: rbtools.full.model.turning on that radius; the resisting moment is
    the in-place one (Coulomb), the inner side brakes beyond the half track."""
    from rbtools.full.model import turning

    d = run_json(capsys, "turn", "--mu-lat", "0.5", "--friction", "0.6", "--radius-mm", "500")
    t = turning(FullRover.paper(), 0.5, 0.6, radius=0.5)
    assert d["radius_mm"] == pytest.approx(500.0)
    assert d["resisting_Nm"] == pytest.approx(t.resisting, abs=1e-12)
    assert d["available_Nm"] == pytest.approx(t.available, abs=1e-12)
    assert d["drives_N"] == pytest.approx(list(t.drives), abs=1e-12)
    assert d["braking"] == [True] * 3 + [False] * 3
    assert d["power_W_per_rad_per_s"] == pytest.approx(t.resisting, rel=1e-12)
    d0 = run_json(capsys, "turn", "--mu-lat", "0.5", "--friction", "0.6")
    assert d0["radius_mm"] == 0 and d0["resisting_Nm"] == pytest.approx(t.resisting)


def test_refusal_names_all_six_heights(capsys):
    """A pose the library refuses is reported with the options as written: all six
    --h-mm values of loads --full (the message showed only the first)."""
    code, _, err = run(
        capsys, "loads", "--full", "--h-mm", "0", "500", "0", "0", "0", "0", "--quiet"
    )
    assert code == 2
    assert "(given --h-mm 0 500 0 0 0 0)" in err, err
