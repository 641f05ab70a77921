"""Whole-rover files (rbtools/files/full_rover.py; issue 13 item 5): every shipped file with a
[full] table loads and stands on flat ground, the geometry derived from points
round-trips, the writer round-trips, and bad [full] tables are errors naming the key."""

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

import rbtools as rb
from rbtools.files.full_rover import (
    FullRoverFileError,
    dump_full_rover,
    has_full_table,
    load_full_rover_file,
    parse_full_rover,
    read_full_rover_file,
    side_from_points,
    side_points,
)
from rbtools.files.rover import Friction, RoverFileError
from rbtools.full.model import FULL_WHEELS, FullRover, half_rover, tip_over

ROVERS = Path(__file__).resolve().parents[2] / "rovers"
FULL_FILES = sorted(p for p in ROVERS.glob("*.toml") if "full" in tomllib.loads(p.read_text()))
NAMES = [p.stem for p in FULL_FILES]


def test_the_real_rovers_are_shipped():
    assert {"paper_full", "osr", "curiosity_chrono", "sawppy"} <= set(NAMES)
    assert all(has_full_table(p) for p in FULL_FILES)
    assert not has_full_table(ROVERS / "paper.toml")


@pytest.mark.parametrize("path", FULL_FILES, ids=NAMES)
def test_every_full_rover_file_stands_on_flat_ground(path):
    """Loads (also through FullRover.from_toml), has a flat pose, all six wheels loaded
    with loads summing to the weight, and a lateral tip-over angle."""
    rover, friction = read_full_rover_file(path)
    assert isinstance(rover, FullRover) and friction is not None
    assert FullRover.from_toml(path) == rover == load_full_rover_file(path)
    pose = rb.full_pose(rover, np.zeros(6))
    assert np.allclose(pose.centres[:, 2], rover.side.r, atol=1e-12)  # flat: on the ground
    assert np.allclose(pose.rocker, 0, atol=1e-12) and np.allclose(pose.bogie, 0, atol=1e-12)
    assert pose.body_pitch == pytest.approx(0, abs=1e-12)
    R = rb.full_static_reactions(rover, pose)
    assert R.valid and (R.normal > 0).all()
    assert R.normal.sum() == pytest.approx(rover.weight, rel=1e-12)
    np.testing.assert_allclose(R.normal[:3], R.normal[3:], rtol=1e-9)  # cg on the middle
    t = tip_over(rover, "left")
    assert 0 < t.angle <= math.radians(85)
    # the ground falls toward the left: an uphill (right) wheel unloads first, or none
    # does by 85 deg (the end of the search: Chrono's Curiosity, centre of mass on the
    # ground)
    assert t.wheel.endswith("_R") or (t.wheel == "-" and t.angle == pytest.approx(math.radians(85)))
    assert rb.tip_over_angle(rover, "left") == t.angle


@pytest.mark.parametrize("path", FULL_FILES, ids=NAMES)
def test_the_side_tables_are_the_half_rover(path):
    """Half the body on each side, its eccentricity the centre of mass's x: the planar
    half rover of the file is the 3-D rover's half (and so agrees on flat ground)."""
    rover = FullRover.from_toml(path)
    assert rover.side == half_rover(rover)
    R = rb.full_static_reactions(rover, rb.full_pose(rover, np.zeros(6)))
    half = rb.static_reactions(rover.side, rb.solve_pose(rover.side, (0, 0, 0)))
    if rover.cg[2] == 0:  # the planar model puts the body at D's height
        np.testing.assert_allclose(R.normal[:3], half.vertical, rtol=1e-9)


@pytest.mark.parametrize(
    "path",
    [p for p in FULL_FILES if "points" in tomllib.loads(p.read_text())["full"]],
    ids=lambda p: p.stem,
)
def test_files_with_points_reproduce_them(path):
    """[full.points] (the source's joint and wheel positions) is the file's flat pose:
    the 3-D pose's left side, shifted to the file's origin, lies on the points."""
    pts = tomllib.loads(path.read_text())["full"]["points"]
    P = {k[0]: np.array(v) / 1000 for k, v in pts.items()}
    rover = FullRover.from_toml(path)
    pose = rb.full_pose(rover, np.zeros(6))
    got = dict(zip("ABC", pose.centres[:3][:, [0, 2]]))
    got |= {"D": pose.D[0, [0, 2]], "E": pose.E[0, [0, 2]]}
    shift = P["D"] - got["D"]
    for n in "ABCDE":
        np.testing.assert_allclose(got[n] + shift, P[n], atol=1e-6)


def test_paper_full_is_two_paper_halves():
    rover = FullRover.from_toml(ROVERS / "paper_full.toml")
    assert rover == FullRover.paper()
    assert rover.side == rb.Rover.from_toml(ROVERS / "paper.toml")
    assert rover.m_body == 2 * rb.Rover.paper().m_body


# -- side_from_points ---------------------------------------------------------------------
@pytest.mark.parametrize(
    "side",
    [
        rb.Rover.paper(),
        rb.Rover.paper(L1=0.09, L2=0.06, gamma=math.radians(100), beta=math.radians(140)),
        rb.Rover.paper(L3=0.2, L4=0.04, r=0.02, gamma=math.radians(70), beta=math.radians(95)),
    ],
)
def test_side_from_points_round_trips(side):
    """points of a flat pose -> Rover -> the same geometry, whose flat pose reproduces
    the points (also after moving them: any origin)."""
    pts = side_points(side)
    assert pts["D"][0] == 0 and pts["A"][1] == pytest.approx(side.r, abs=1e-15)
    moved = {n: (x + 0.3, z - 0.1) for n, (x, z) in pts.items()}
    back = side_from_points(*(moved[n] for n in "ABCDE"), r=side.r)
    for f in ("L1", "L2", "L3", "L4", "gamma", "beta"):
        assert getattr(back, f) == pytest.approx(getattr(side, f), rel=1e-12)
    again = side_points(back)
    for n in "ABCDE":
        assert again[n] == pytest.approx(pts[n], abs=1e-12)


def test_side_from_points_of_a_source():
    """Chrono's Curiosity joints (x_model = -x_chrono): the lengths are the distances,
    the angles those at E and D, and the flat pose puts every point back."""
    A, B, C = (1.163, 0.249), (0.089, 0.249), (-1.095, 0.249)
    D, E = (-0.214, 0.8754), (0.540, 0.6433)
    rover = side_from_points(A, B, C, D, E, r=0.25, m_body=375.0, m_wheel=5.781)
    assert rover.L1 == pytest.approx(math.dist(A, E)) and rover.L4 == pytest.approx(math.dist(E, D))
    assert rover.bogie_span == pytest.approx(1.074, rel=1e-12)
    got = side_points(rover)
    dx, dz = D[0] - got["D"][0], D[1] - got["D"][1]
    for n, p in zip("ABCDE", (A, B, C, D, E)):
        assert (got[n][0] + dx, got[n][1] + dz) == pytest.approx(p, abs=1e-12)
    assert got["A"][1] == pytest.approx(0.25)  # the wheel centres at r above the ground


@pytest.mark.parametrize(
    "change, match",
    [
        ({"B": (0.0, 0.01)}, "one height"),
        ({"A": (-0.2, 0.033)}, "A must lie ahead of wheel B"),
        ({"E": (0.05, -0.1)}, "not the flat pose"),  # E below A-B: the lower branch
        ({"D": (float("nan"), 0.1)}, "finite"),
        ({"C": (1.0,)}, "two numbers"),
    ],
)
def test_side_from_points_refuses(change, match):
    pts = {**side_points(rb.Rover.paper()), **change}
    with pytest.raises(ValueError, match=match):
        side_from_points(*(pts[n] for n in "ABCDE"), r=0.033)


# -- the writer ----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "rover",
    [
        FullRover.paper(),
        FullRover.paper(track=0.25).with_(
            side=rb.Rover.paper(spring_preload=0.0135, spring_k=0.02, e=0.004, m_body=0.85),
            track=(0.22, 0.26, 0.24),
            m_body=1.7,
            cg=(0.004, 0.001, 0.03),
            pivot_track=0.18,
        ),
    ],
)
def test_dump_then_read_round_trips(tmp_path, rover):
    p = tmp_path / "r.toml"
    p.write_text(dump_full_rover(rover, Friction(0.7, 0.6), name="x", points=True))
    got, friction = read_full_rover_file(p)
    assert got == rover.with_(side=half_rover(rover)) and friction == Friction(0.7, 0.6)


# -- errors --------------------------------------------------------------------------------
GOOD = (ROVERS / "paper_full.toml").read_text()


def _with(text: str, old: str, new: str) -> str:
    """``text`` with ``old`` replaced once, in the [full] table when ``old`` is there."""
    head, sep, full = text.partition("\n[full]\n")
    if sep and old in full:
        return head + sep + full.replace(old, new, 1)
    assert old in text, old
    return text.replace(old, new, 1)


def _full_line(key: str) -> str:
    full = GOOD.partition("\n[full]\n")[2]
    return next(ln for ln in full.splitlines() if ln.startswith(key + " ="))


@pytest.mark.parametrize(
    "old, new, match",
    [
        (
            _full_line("track_mm"),
            "track = 200",
            r"\[full\] track: the unit is missing; "
            r"write track_mm or track_m",
        ),
        (_full_line("track_mm"), "track_deg = 200", r"\[full\] track_deg: unit 'deg' is not"),
        (_full_line("track_mm"), "track_mm = 200\ntrack_m = 0.2", r"track is given twice"),
        (
            _full_line("track_mm"),
            "track_mm = 200\ntrack_mm = 210",
            r"line \d+: track_mm is "
            r"given twice",
        ),
        (
            _full_line("track_mm"),
            "",
            r"\[full\] track_mm or track_m \(left-right distance.*"
            r"is missing",
        ),
        (_full_line("m_body_kg"), "", r"\[full\] m_body_kg or m_body_g .* is missing"),
        (_full_line("cg_mm"), "", r"\[full\] cg_mm or cg_m .* is missing"),
        (
            _full_line("track_mm"),
            "track_mm = 200\ncolour = 'red'",
            r"\[full\] colour: unknown "
            r"key; \[full\] takes",
        ),
        (_full_line("track_mm"), "track_mm = nan", r"\[full\] track_mm must be finite"),
        (_full_line("track_mm"), "track_mm = inf", r"\[full\] track_mm must be finite"),
        (_full_line("cg_mm"), "cg_mm = [0.0, 0.0, -inf]", r"\[full\] cg_mm\[2\] must be finite"),
        (_full_line("cg_mm"), "cg_mm = [0.0, 0.0]", r"\[full\] cg_mm must be an array of 3"),
        (_full_line("cg_mm"), "cg_mm = 0.0", r"\[full\] cg_mm must be an array of 3"),
        (
            _full_line("track_mm"),
            "track_mm = [200, 210]",
            r"track_mm must be an array of 3 "
            r"numbers \[A, B, C\]",
        ),
        (_full_line("track_mm"), "track_mm = '200'", r"\[full\] track_mm must be a number"),
        (_full_line("track_mm"), "track_mm = true", r"\[full\] track_mm must be a number"),
        (
            _full_line("track_mm"),
            "track_mm = [200, -1, 200]",
            r"\[full\] track_mm = .* must "
            r"be > 0",
        ),
        (
            _full_line("track_mm"),
            "track_mm = 200\npivot_track_mm = 0",
            r"pivot_track_mm = 0 "
            r"must be > 0",
        ),
        (_full_line("m_body_kg"), "m_body_kg = -1.0", r"\[full\] m_body_kg = -1.0 must be >= 0"),
        (
            _full_line("m_body_kg"),
            "m_body_kg = 3.0",
            r"\[mass\] m_body_kg = 0.5 must be half "
            r"of \[full\] m_body_kg",
        ),
        (
            _full_line("cg_mm"),
            "cg_mm = [4.0, 0.0, 0.0]",
            r"\[mass\] e_mm = 0.0 must be the x "
            r"of \[full\] cg_mm",
        ),
        ("\n[full]\n", "\n[full]\npoints = 3\n", r"points must be a table \[full.points\]"),
        ("\n[full]\n", "\n[nofull]\n[full]\n", r"unknown key 'nofull'"),  # parse_rover's
    ],
)
def test_bad_full_tables_name_the_key(tmp_path, old, new, match):
    p = tmp_path / "bad.toml"
    p.write_text(_with(GOOD, old, new))
    with pytest.raises(RoverFileError, match=match) as exc:
        FullRover.from_toml(p)
    assert str(p) in str(exc.value)


def test_missing_full_table_and_side_errors(tmp_path):
    p = tmp_path / "half.toml"
    p.write_text((ROVERS / "paper.toml").read_text())
    with pytest.raises(FullRoverFileError, match=r"the \[full\] table is missing"):
        load_full_rover_file(p)
    p.write_text(_with(GOOD, "L1_mm = 72.5", "L1 = 72.5"))
    with pytest.raises(RoverFileError, match=r"\[geometry\] L1: the unit is missing"):
        load_full_rover_file(p)
    with pytest.raises(FullRoverFileError, match="does not exist"):
        load_full_rover_file(tmp_path / "nope.toml")
    with pytest.raises(FullRoverFileError, match="a directory"):
        load_full_rover_file(tmp_path)
    p.write_text("full = 3\n" + GOOD.replace("\n[full]\n", "\n[fuller]\n"))
    with pytest.raises(FullRoverFileError, match=r"full must be a table \[full\], got 3"):
        load_full_rover_file(p)
    p.write_bytes(b"[full]\ntrack_mm = \xff\n")
    with pytest.raises(FullRoverFileError, match="not UTF-8"):
        load_full_rover_file(p)
    assert issubclass(FullRoverFileError, RoverFileError) and issubclass(
        FullRoverFileError, ValueError
    )


POINTS = """
[full.points]
A_mm = [72.5, 0.0]
B_mm = [-30.0, 0.0]
C_mm = [-150.0, 0.0]
D_mm = [0.0, 60.0]
E_mm = [20.0, 40.0]
"""


@pytest.mark.parametrize(
    "points, match",
    [
        ("\n[full.points]\nA_mm = [0.0, 0.0]\n", r"\[full.points\] B_mm or B_m .* is missing"),
        ("\n[full.points]\nA = [0.0, 0.0]\n", r"\[full.points\] A: the unit is missing"),
        ("\n[full.points]\nA_deg = [0.0, 0.0]\n", r"unit 'deg' is not accepted for a point"),
        ("\n[full.points]\nF_mm = [0.0, 0.0]\n", r"\[full.points\] F_mm: unknown key"),
        ("\n[full.points]\nA_mm = [0.0, 0.0]\nA_m = [0.0, 0.0]\n", "A is given twice"),
        ("\n[full.points]\nA_mm = [0.0, 0.0, 1.0]\n", r"A_mm must be an array of 2"),
        (POINTS, r"\[geometry\] L1_mm = 72.5 is not the \|AE\| of \[full.points\]"),
        (POINTS.replace("B_mm = [-30.0, 0.0]", "B_mm = [-30.0, 5.0]"), "one height"),
    ],
)
def test_bad_points_name_the_key(tmp_path, points, match):
    p = tmp_path / "bad.toml"
    p.write_text(GOOD + points)
    with pytest.raises(FullRoverFileError, match=match):
        load_full_rover_file(p)


def test_points_of_the_paper_rover_are_accepted(tmp_path):
    p = tmp_path / "ok.toml"
    pts = side_points(rb.Rover.paper())
    lines = [f"{n}_m = [{x!r}, {z!r}]" for n, (x, z) in pts.items()]
    p.write_text(GOOD + "\n[full.points]\n" + "\n".join(lines) + "\n")
    assert load_full_rover_file(p) == FullRover.paper()


def test_parse_full_rover_names_its_source():
    data = tomllib.loads(GOOD)
    rover, friction = parse_full_rover(data, "mine")
    assert rover == FullRover.paper() and friction == Friction(0.55, 0.5)
    del data["full"]["cg_mm"]
    with pytest.raises(FullRoverFileError, match=r"^mine: \[full\] cg_mm"):
        parse_full_rover(data, "mine")


def test_wheel_order_of_the_tracks(tmp_path):
    """track_mm = [A, B, C]: the half tracks of the wheels in FULL_WHEELS order."""
    p = tmp_path / "t.toml"
    p.write_text(_with(GOOD, _full_line("track_mm"), "track_mm = [220, 260, 240]"))
    rover = load_full_rover_file(p)
    pose = rb.full_pose(rover, np.zeros(6))
    y = dict(zip(FULL_WHEELS, pose.centres[:, 1]))
    assert (y["A_L"], y["B_L"], y["C_L"]) == pytest.approx((0.11, 0.13, 0.12))
    assert (y["A_R"], y["B_R"], y["C_R"]) == pytest.approx((-0.11, -0.13, -0.12))


def test_whole_rover_files_read_as_their_half_rover():
    """A whole-rover file is also a rover file: its side tables (half the body) are the
    half rover of the planar commands, whose flat loads are the whole rover's per side
    when the body's centre of mass lies in the middle plane."""
    import numpy as np

    import rbtools as rb
    from rbtools.files.full_rover import load_full_rover_file

    n = 0
    for path in sorted(ROVERS.glob("*.toml")):
        if "[full]" not in path.read_text():
            continue
        half, _ = rb.load_rover_file(path)
        full = load_full_rover_file(path)
        if full.cg[1] != 0:
            continue  # a lateral offset shifts load between the sides
        n += 1
        R = rb.full_static_reactions(full, rb.full_pose(full, np.zeros(6)))
        Z = rb.static_reactions(half, rb.solve_pose(half, (0, 0, 0))).vertical
        np.testing.assert_allclose(R.normal[:3], Z, rtol=1e-9, err_msg=path.name)
    assert n >= 4


def test_whole_rover_file_keeps_the_joint_stops(tmp_path):
    """[limits] of a whole-rover file are its side's stops, written back by
    dump_full_rover."""
    import dataclasses

    fr = FullRover.paper()
    fr = dataclasses.replace(
        fr, side=fr.side.with_(bogie_range=(-0.6, 0.6), rocker_range=(-0.3, 0.3))
    )
    text = dump_full_rover(fr)
    assert "[limits]" in text
    back, _ = parse_full_rover(tomllib.loads(text))
    assert back == fr and back.side.rocker_range == (-0.3, 0.3)
