"""Rover files (TOML, units in the keys): round trip, unit policy, errors naming the key."""

import math
from pathlib import Path

import pytest

import rbtools as rb
from rbtools import paper_values as P
from rbtools.rover_file import (
    PAPER_ROVER_FILE,
    Friction,
    RoverFileError,
    dump_rover,
    load_rover_file,
    parse_rover,
)

ROVERS = Path(__file__).resolve().parent.parent / "rovers"

GOOD = """
[geometry]
L1_mm = 72.5
L2_mm = 72.5
L3_mm = 126.46
L4_mm = 56.23
r_mm = 33.0
gamma_deg = 90
beta_deg = 120
[mass]
m_body_kg = 0.5
m_wheel_kg = 0.052
"""


def write(tmp_path, text, name="rover.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_paper_file_round_trips_to_rover_paper_exactly():
    rover, friction = load_rover_file(PAPER_ROVER_FILE)
    assert rover == rb.Rover.paper()  # exact: decimal unit shifts, no 1-ulp drift
    assert friction == Friction(*P.FRICTION_SECTION_6)
    assert rb.Rover.from_toml(PAPER_ROVER_FILE) == rb.Rover.paper()


def test_paper_file_is_table_I():
    rover, _ = load_rover_file(PAPER_ROVER_FILE)
    for k, v in P.TABLE_I.items():
        want = math.radians(v) if k in ("gamma", "beta") else v / 1000
        assert getattr(rover, k) == pytest.approx(want, rel=1e-15)


def test_every_shipped_rover_file_loads():
    files = sorted(ROVERS.glob("*.toml"))
    assert PAPER_ROVER_FILE in files
    for f in files:
        rover, friction = load_rover_file(f)
        assert rover.weight > 0 and friction is not None


def test_spring_file_has_the_section_6_preload():
    rover, _ = load_rover_file(ROVERS / "paper_spring.toml")
    assert rover.spring_preload == pytest.approx(P.MIN_PRELOAD_NMM / 1000, rel=1e-15)
    assert rover.with_(spring_preload=0.0) == rb.Rover.paper()


def test_dump_then_parse_round_trips(tmp_path):
    rover = rb.Rover.paper(spring_preload=0.0135, spring_k=0.02, e=0.004, spring_one_sided=True)
    p = write(tmp_path, dump_rover(rover, Friction(0.75, 0.7), name="x"))
    assert load_rover_file(p) == (rover, Friction(0.75, 0.7))


def test_defaults_and_no_friction(tmp_path):
    rover, friction = load_rover_file(write(tmp_path, GOOD))
    assert rover == rb.Rover.paper()
    assert friction is None


def test_si_and_alternative_units_are_accepted(tmp_path):
    text = GOOD.replace("L1_mm = 72.5", "L1_m = 0.0725").replace(
        "gamma_deg = 90", "gamma_rad = 1.5"
    )
    text = text.replace("m_wheel_kg = 0.052", "m_wheel_g = 52")
    text += "[spring]\nspring_preload_Nm = 0.01\nspring_k_Nmm_per_rad = 20\n"
    rover, _ = load_rover_file(write(tmp_path, text))
    assert rover.L1 == 0.0725 and rover.gamma == 1.5 and rover.m_wheel == 0.052
    assert rover.spring_preload == 0.01 and rover.spring_k == 0.02


@pytest.mark.parametrize(
    "old,new,match",
    [
        ("L1_mm = 72.5", "L1 = 72.5", r"\[geometry\] L1: the unit is missing; write L1_mm or L1_m"),
        ("L1_mm = 72.5", "L1_cm = 7.25", r"L1_cm: unit 'cm' is not accepted for L1"),
        ("gamma_deg = 90", "gamma_mm = 90", r"gamma_mm: unit 'mm' is not accepted for gamma"),
        ("r_mm = 33.0", "", r"\[geometry\] r_mm or r_m \(wheel radius\) is missing"),
        ("m_body_kg = 0.5", "", r"\[mass\] m_body_kg or m_body_g .* is missing"),
        ("L2_mm = 72.5", "L2_mm = 72.5\nL2_m = 0.0725", r"L2 is given twice \(L2_mm and L2_m\)"),
        ("L3_mm = 126.46", 'L3_mm = "126.46"', r"\[geometry\] L3_mm must be a number"),
        ("L3_mm = 126.46", "L3_mm = nan", r"\[geometry\] L3_mm must be finite"),
        ("L3_mm = 126.46", "L3_mm = true", r"\[geometry\] L3_mm must be a number"),
        ("r_mm = 33.0", "r_mm = 33.0\nwheelbase_mm = 3", r"\[geometry\] wheelbase_mm: unknown key"),
        (
            "r_mm = 33.0",
            "r_mm = 33.0\nm_body_kg = 1",
            r"m_body_kg: unknown key \(it belongs in \[mass\]",
        ),
        ("r_mm = 33.0", "r_mm = -33.0", r"\[geometry\] r_mm = -33.0 is out of range: r must"),
        ("beta_deg = 120", "beta_deg = 190", r"\[geometry\] beta_deg = 190 is out of range: beta"),
        ("[mass]", "[masses]", r"unknown key 'masses'"),
    ],
)
def test_bad_files_name_the_key(tmp_path, old, new, match):
    assert old in GOOD
    p = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(RoverFileError, match=match) as ei:
        load_rover_file(p)
    assert str(p) in str(ei.value)
    assert isinstance(ei.value, ValueError)


@pytest.mark.parametrize(
    "table,match",
    [
        ("[friction]\nstatic = 0.5\n", r"\[friction\] dynamic is missing"),
        ("[friction]\nstatic = 0.5\ndynamic = 0.6\n", r"dynamic = 0.6 must not exceed static"),
        ("[friction]\nstatic = 0.5\ndynamic = 0.4\nrolling = 0.1\n", r"\[friction\] rolling"),
        ("[friction]\nstatic = 0\ndynamic = 0\n", r"\[friction\] static must be > 0"),
        ("[spring]\nspring_one_sided = 1\n", r"spring_one_sided must be true or false"),
        ("[spring]\nspring_k = 1\n", r"spring_k: the unit is missing; write spring_k_Nmm_per_rad"),
        ("[spring]\nspring_preload_Nmm = 5\nspring_preload_Nm = 0.005\n", "given twice"),
    ],
)
def test_bad_spring_and_friction_tables(tmp_path, table, match):
    with pytest.raises(RoverFileError, match=match):
        load_rover_file(write(tmp_path, GOOD + table))


def test_missing_file_and_bad_toml(tmp_path):
    with pytest.raises(RoverFileError, match="does not exist"):
        load_rover_file(tmp_path / "nope.toml")
    with pytest.raises(RoverFileError, match="not valid TOML"):
        load_rover_file(write(tmp_path, "[geometry\nL1_mm = 1"))


def test_parse_rover_names_its_source():
    with pytest.raises(RoverFileError, match=r"^mine: \[geometry\] L1_mm or L1_m"):
        parse_rover({}, "mine")
