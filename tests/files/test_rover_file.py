"""Rover files (TOML, units in the keys): round trip, unit policy, errors naming the key."""

import math
import tomllib
from pathlib import Path

import pytest

import rbtools as rb
from rbtools.files.rover import (
    PAPER_ROVER_FILE,
    Friction,
    RoverFileError,
    dump_rover,
    load_rover_file,
    parse_rover,
)
from rbtools.report import paper_values as P

ROVERS = Path(__file__).resolve().parents[2] / "rovers"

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


# -- [motor]: the wheel gearmotor's datasheet row ------------------------------------------
MOTOR = """
[motor]
voltage_V = 6.0
no_load_speed_rpm = 45.0
no_load_current_A = 0.02
stall_torque_Nmm = 196.2
stall_current_A = 0.36
gear_ratio = 297.92
"""


def _paper_motor_example() -> str:
    """The commented-out [motor] example of rovers/paper.toml, uncommented."""
    lines = (ROVERS / "paper.toml").read_text().splitlines()
    start = lines.index("# [motor]")
    return "\n".join(ln[2:] for ln in lines[start:] if ln.startswith("# "))


def test_motor_table_is_the_default_pololu_motor():
    """The [motor] example of rovers/paper.toml (the Pololu datasheet row) gives the
    default GearMotor to rounding (stall torque 196.2 N*mm against 20 * 9.81e-3 N*m);
    without [motor] there is no motor (the simulation's default applies)."""
    from rbtools.files.rover import load_motor_file, parse_motor
    from rbtools.motor import GearMotor

    default = GearMotor()
    for text in (GOOD + MOTOR, GOOD + _paper_motor_example()):
        m = parse_motor(tomllib.loads(text))
        for f in (
            "resistance",
            "k_t",
            "gear_ratio",
            "efficiency",
            "no_load_current",
            "voltage",
            "current_limit",
            "torque_limit",
            "rotor_inertia",
        ):
            assert getattr(m, f) == pytest.approx(getattr(default, f), rel=1e-12), f
        assert m.peak_torque == pytest.approx(0.1962, rel=1e-12)
    assert load_motor_file(PAPER_ROVER_FILE) is None
    assert parse_motor(tomllib.loads(GOOD)) is None


def test_motor_units_and_optional_limits(tmp_path):
    """Each unit of a key gives the same SI value; the optional limits reach the motor;
    the rover and friction of a file with [motor] are read as without it."""
    from rbtools.files.rover import load_motor_file

    other = MOTOR.replace(
        "no_load_speed_rpm = 45.0", f"no_load_speed_rad_per_s = {45 * math.pi / 30!r}"
    )
    other = other.replace("no_load_current_A = 0.02", "no_load_current_mA = 20")
    other = other.replace("stall_torque_Nmm = 196.2", "stall_torque_Nm = 0.1962")
    a = load_motor_file(write(tmp_path, GOOD + MOTOR, "a.toml"))
    b = load_motor_file(write(tmp_path, GOOD + other, "b.toml"))
    assert a.k_t == pytest.approx(b.k_t, rel=1e-14) and a.efficiency == pytest.approx(b.efficiency)
    extra = "torque_limit_Nm = 0.1\ncurrent_limit_mA = 300\nrotor_inertia_g_cm2 = 0.2\n"
    c = load_motor_file(write(tmp_path, GOOD + MOTOR + extra, "c.toml"))
    assert (c.torque_limit, c.current_limit, c.rotor_inertia) == pytest.approx((0.1, 0.3, 2e-8))
    assert c.peak_torque == pytest.approx(0.1)  # the gearbox rating binds
    assert load_rover_file(write(tmp_path, GOOD + MOTOR, "d.toml")) == load_rover_file(
        write(tmp_path, GOOD, "e.toml")
    )


@pytest.mark.parametrize(
    "change, names",
    [
        (
            ("stall_torque_Nmm = 196.2", "stall_torque_Nmm = -5"),
            ["stall_torque_Nmm", "(0, 1e+07] N*mm"],
        ),
        (("stall_torque_Nmm = 196.2", "stall_torque_Nmm = nan"), ["stall_torque_Nmm", "finite"]),
        (
            ("no_load_current_A = 0.02", "no_load_current_A = 0.5"),
            ["no_load_current_A = 0.5", "stall_current_A = 0.36", "below"],
        ),
        (
            ("no_load_current_A = 0.02", "no_load_current_A = -0.01"),
            ["no_load_current_A", "[0, 1000] A"],
        ),
        (
            ("gear_ratio = 297.92", "gear_ratio = 297.92\nstall_speed_rpm = 0"),
            ["stall_speed_rpm", "unknown key", "no_load_speed_rpm"],
        ),
        (
            ("gear_ratio = 297.92", "gear_efficiency = 0.5"),
            ["gear_efficiency", "follows from the stall torque"],
        ),
        (("gear_ratio = 297.92", "gear_ratio_mm = 297.92"), ["gear_ratio_mm", "takes no unit"]),
        (("voltage_V = 6.0", "voltage = 6.0"), ["voltage", "unit is missing", "voltage_V"]),
        (("voltage_V = 6.0", "voltage_kV = 6.0"), ["voltage_kV", "not accepted", "voltage_V"]),
        (("voltage_V = 6.0", "voltage_V = 6.0\nvoltage_V_x = 1"), ["voltage_V_x"]),
        (("voltage_V = 6.0", ""), ["voltage_V", "missing"]),
        (("voltage_V = 6.0", 'voltage_V = "6"'), ["voltage_V", "number"]),
        (
            ("stall_current_A = 0.36", "stall_current_A = 0.36\nstall_current_mA = 360"),
            ["stall_current", "given twice"],
        ),
        (
            ("stall_torque_Nmm = 196.2", "stall_torque_Nm = 5"),
            ["stall_torque_Nm = 5", "100 % gearbox efficiency", "voltage_V"],
        ),
        (
            ("gear_ratio = 297.92", "gear_ratio = 297.92\nrotor_inertia_kg_m2 = 2"),
            ["rotor_inertia_kg_m2", "[0, 1] kg*m^2"],
        ),
    ],
)
def test_bad_motor_values_name_the_key_and_the_limit(tmp_path, change, names):
    """A bad [motor] value is the rover file's error (also for load_rover_file), naming
    the key and the limit; never a motor built from it."""
    from rbtools.files.rover import load_motor_file

    text = GOOD + MOTOR.replace(*change)
    path = write(tmp_path, text)
    for read in (load_motor_file, load_rover_file):
        with pytest.raises(RoverFileError) as exc:
            read(path)
        msg = str(exc.value)
        assert str(path) in msg and "[motor]" in msg, msg
        for n in names:
            assert n in msg, (n, msg)


def test_motor_must_be_a_table():
    with pytest.raises(RoverFileError, match=r"motor must be a table \[motor\]"):
        parse_rover({**tomllib.loads(GOOD), "motor": 3.0})


# -- [limits]: the joint stops -------------------------------------------------------------------
LIMITS = """
[limits]
bogie_min_deg = -35
bogie_max_deg = 35
"""


def test_limits_table_gives_the_bogie_range_and_round_trips(tmp_path):
    rover, _ = load_rover_file(write(tmp_path, GOOD + LIMITS))
    assert rover.bogie_range == (math.radians(-35), math.radians(35))
    assert rover.rocker_range is None
    assert rover == rb.Rover.paper(bogie_range=(math.radians(-35), math.radians(35)))
    # dump_rover writes it back (in deg where that is exact, else in rad)
    for r in (
        rover,
        rover.with_(rocker_range=(-0.2, 0.3)),
        rb.Rover.paper(bogie_range=(-0.5, 0.7)),
    ):
        text = dump_rover(r, Friction(0.55, 0.5))
        assert "[limits]" in text
        assert load_rover_file(write(tmp_path, text, "back.toml")) == (r, Friction(0.55, 0.5))
    assert "bogie_min_deg = -35.0" in dump_rover(rover)
    # without stops no [limits] table, and the paper's file has none (the paper's model)
    assert "[limits]" not in dump_rover(rb.Rover.paper())
    assert load_rover_file(PAPER_ROVER_FILE)[0].bogie_range is None


def _paper_limits_example() -> str:
    """The commented-out [limits] example of rovers/paper.toml, uncommented."""
    lines = (ROVERS / "paper.toml").read_text().splitlines()
    start = lines.index("# [limits]")
    out = []
    for ln in lines[start:]:
        if not ln.startswith("# "):
            break
        out.append(ln[2:])
    return "\n".join(out) + "\n"


def test_the_paper_files_limits_example_reads():
    rover, _ = parse_rover(tomllib.loads(GOOD + _paper_limits_example()))
    assert rover.bogie_range == pytest.approx((math.radians(-35), math.radians(35)))
    assert rover.rocker_range == pytest.approx((math.radians(-20), math.radians(20)))


@pytest.mark.parametrize(
    "table, match",
    [
        ("bogie_min_deg = -35", r"\[limits\] bogie_min_deg is given without bogie_max_deg"),
        ("bogie_max_rad = 0.5", r"\[limits\] bogie_max_rad is given without bogie_min_deg"),
        ("bogie_min_deg = 5\nbogie_max_deg = 35", r"bogie_min_deg and bogie_max_deg: bogie_range"),
        ("bogie_min_deg = -35\nbogie_max_deg = 200", r"bogie_max_deg: bogie_range must"),
        ("bogie_min = -35\nbogie_max_deg = 35", r"\[limits\] bogie_min: the unit is missing"),
        ("bogie_min_mm = -35\nbogie_max_deg = 35", r"unit 'mm' is not accepted for bogie_min"),
        ("bogie_min_deg = nan\nbogie_max_deg = 35", r"bogie_min_deg must be finite"),
        ("knee_min_deg = -3", r"\[limits\] knee_min_deg: unknown key; \[limits\] takes bogie_min"),
        ("rocker_min_deg = 0\nrocker_max_deg = 10", r"rocker_min_deg and rocker_max_deg: rocker_"),
    ],
)
def test_bad_limits_name_the_keys(tmp_path, table, match):
    with pytest.raises(RoverFileError, match=match):
        load_rover_file(write(tmp_path, GOOD + "[limits]\n" + table + "\n"))
