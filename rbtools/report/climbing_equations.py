"""The climbing section's equation tables: Section 4's lengths, Eq. 15's spring terms,
Eq. 16 as printed and as derived, Eqs. 12-16, 18 and 21 against the general model, and
Tables IV-V (every number from the general model, the printed ones from
:mod:`rbtools.report.paper_values`)."""

from __future__ import annotations

import numpy as np

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.report.core import Comparison, Table

#: the figures' friction where the paper prints none (Figs. 21-26): Section 4's f = 0.5,
#: and the Section 6 static value 0.55 as the alternative reading
F_DEFAULT = 0.5
F_SECTION6 = P.FRICTION_SECTION_6[0]
#: wheel-motor mass that reproduces the printed Tables II-V (errata E3), as in the
#: statics section; used only for the Table IV/V comparison rows
M_WHEEL_TABLES = 0.0595
NMM = 1000.0  # N*m -> N*mm


def _section4_lengths(resp) -> tuple[float, float]:
    """Section 4's L = (EC)_x and h (bogie height E - A) on flat ground (mm)."""
    p = resp.pose
    return (p.C[0] - p.E[0]) * 1000, (p.E[1] - p.A[1]) * 1000


def _eq15_rows(resp) -> list[Comparison]:
    """Eq. 15: the reactions per N*m of preload, printed form against our lever arms
    (1/m)."""
    Lp, rp = P.SECTION_4["L"], P.TABLE_I["r"]
    eq15 = {
        "C": -1 / Lp,
        "B": (4 * Lp + 3 * rp) / (Lp * (2 * Lp + 3 * rp)),
        "A": -2 / (2 * Lp + 3 * rp),
    }
    ours = {
        "A": resp.pressed_per_moment,
        "B": resp.normal_per_moment[1],
        "C": resp.normal_per_moment[2],
    }
    return [
        Comparison(
            f"Eq. 15: d R_{w}Z / d M_k0",
            round(eq15[w] * 1000, 5),
            round(ours[w], 5),
            "N per N*m (1/m)",
            0.004 * abs(eq15[w]) * 1000,
            note="printed form with L, r of Section 4; ours exact lever arms",
        )
        for w in "ABC"
    ]


def _eq16_row(rover: rb.Rover, L: float, h: float) -> Comparison:
    """Eq. 16's first line at one point (N), as printed against the derived R'_AZ;
    ``L``, ``h`` Section 4's lengths (mm)."""
    W, FB, FC, Mk = rover.weight, 0.1, 1.0, 0.003
    s = rb.against_step(rover.with_(spring_preload=Mk), "A", (0, FB, FC), 0.5, "body")
    Lm, hm, rm = L / 1000, h / 1000, rover.r
    line1 = (
        2 * W / 3
        - FC * (hm + rm) / Lm
        - 2 * W / 3
        - FC * (hm + rm) / Lm
        - 2 * Mk / (2 * Lm + 3 * rm)
    )
    return Comparison(
        "Eq. 16 line 1: R'_AZ (W = 6.435 N, F_B = 0.1 N, F_C = 1 N, M_k0 = 3 N*mm)",
        round(line1, 4),
        round(s.vertical[0], 4),
        "N",
        0.01,
        erratum="e2",
        note="printed line garbled; ours R'_AZ = R'_EZ - R'_BZ with the spring term",
    )


def _eqs_12_16_table(rover: rb.Rover) -> Table:
    """Eqs. 12-16: Section 4's lengths, Eq. 15's coefficients, Eq. 16's first line."""
    resp = rb.step_response(rover, "A", "body")
    L, h = _section4_lengths(resp)
    rows = [
        Comparison(
            "Section 4: L = (EC)_x on flat ground", P.SECTION_4["L"], round(L, 3), "mm", 0.01
        ),
        Comparison("Section 4: h (bogie height E - A)", P.SECTION_4["h"], round(h, 3), "mm", 0.01),
    ]
    rows += _eq15_rows(resp)
    rows.append(_eq16_row(rover, L, h))
    return Table(
        "Eqs. 12-16: wheel A against the step (whole weight at D)",
        rows,
        "Eq. 15 coefficients per N*m of preload; Eq. 16's first line evaluated as printed.",
    )


def _eq18_rows(rover: rb.Rover) -> list[Comparison]:
    """Eq. 18 in the Table IV pose, the whole weight at D (N): the printed split
    against B resting on the ground and B pressed against the face (erratum E10)."""
    W = rover.weight
    pose = rb.solve_pose(rover, (rover.r, 0, 0))
    A, B, C, D, E = (np.array(q) for q in (pose.A, pose.B, pose.C, pose.D, pose.E))
    R_CZ = W * (D[0] - E[0]) / (C[0] - E[0])
    R_EZ = W * (C[0] - D[0]) / (C[0] - E[0])
    eq18 = (R_EZ * (B[0] - E[0]) / (B[0] - A[0]), R_EZ * (E[0] - A[0]) / (B[0] - A[0]), R_CZ)
    st = rb.static_reactions(rover, pose, mass_model="body").vertical
    pr = rb.against_step(rover, "B", (0, 0, 0), F_DEFAULT, "body").vertical
    rows = [
        Comparison(
            f"Eq. 18 R_{w}Z, B resting on the ground",
            round(eq18[i], 4),
            round(st[i], 4),
            "N",
            1e-4,
            note="printed form, pose's own projections (Eq. 19)",
        )
        for i, w in enumerate("ABC")
    ]
    rows += [
        Comparison(
            f"Eq. 18 R_{w}Z, B pressed against the face (no drive)",
            round(eq18[i], 4),
            round(pr[i], 4),
            "N",
            1e-4,
            erratum="e10" if i < 2 else "",
            note="B's friction acts at the face, x_B - r, 1 mm ahead of E"
            if i < 2
            else "rocker unchanged",
        )
        for i, w in enumerate("ABC")
    ]
    return rows


def _eq21_rows(rover: rb.Rover) -> list[Comparison]:
    """Eq. 21 in the Table V pose, the whole weight at D, spring 3 N*mm / 20 N*mm/rad,
    F_A = 0.4 N, F_B = 1.3 N: the printed forms against the general model (N; erratum
    E11)."""
    W = rover.weight
    rvs = rover.with_(spring_preload=0.003, spring_k=0.020)
    FA, FB = 0.4, 1.3
    s = rb.against_step(rvs, "C", (FA, FB, 0.0), F_DEFAULT, "body")
    A, B, C, D, E = (np.array(q) for q in (s.pose.A, s.pose.B, s.pose.C, s.pose.D, s.pose.E))
    Mk, rr = s.spring_moment, rover.r
    R_CZ = (W * (D[0] - E[0]) - (FA + FB) * (E[1] - C[1]) - Mk) / ((C[0] - E[0]) - rr)
    R_EZ = W - R_CZ
    R_BZ = (FB * (rr + E[1] - B[1]) + R_EZ * (E[0] - A[0]) - FA * (rr + E[1] - A[1]) - Mk) / (
        B[0] - A[0]
    )
    printed = (R_EZ - R_BZ, R_BZ, R_CZ)
    rows = [
        Comparison(
            f"Eq. 21 R_{w}Z (F_A = 0.4 N, F_B = 1.3 N, M_k = 7.5 N*mm)",
            round(printed[i], 4),
            round(s.vertical[i], 4),
            "N",
            1e-4,
            erratum="e11" if i < 2 else "",
            note="printed -F_A[r+(EA)_z] - M_k; derived +, +" if i < 2 else "as printed",
        )
        for i, w in enumerate("ABC")
    ]
    rows.append(Comparison("Eq. 21 R_CX = F_A + F_B", FA + FB, round(s.push, 6), "N", 1e-9))
    return rows


def eq_tables(rover: rb.Rover) -> list[Table]:
    """Eqs. 12-13 lengths, Eq. 15 coefficients, Eq. 16 first line, Eqs. 18 and 21."""
    t1 = _eqs_12_16_table(rover)
    t2 = Table(
        "Eqs. 18-21: wheels B and C against the step (whole weight at D)",
        _eq18_rows(rover) + _eq21_rows(rover),
        "Printed closed forms evaluated with the pose's own projections (Eq. 19) "
        "beside the general model.",
    )
    return [t1, t2]


def tables_IV_V(rover: rb.Rover) -> Table:
    rows = []
    rv = rover.with_(m_wheel=M_WHEEL_TABLES)
    for name, tab, wheel in (("IV", P.TABLE_IV, "B"), ("V", P.TABLE_V, "C")):
        pose = rb.solve_pose(rv, [x / 1000 for x in tab[0]])
        st = rb.static_reactions(rv, pose, line="centre").vertical
        pr = rb.against_step(rv, wheel, (0, 0, 0), F_DEFAULT, "wheels").vertical
        for i, w in enumerate("ABC"):
            rows.append(
                Comparison(
                    f"Table {name} R_{w}, resting (static_reactions)",
                    tab[3][i],
                    round(st[i], 4),
                    "N",
                    0.0051,
                    note=f"m_wheel = {M_WHEEL_TABLES} kg (E3)",
                )
            )
        j = "ABC".index(wheel)
        for i, w in enumerate("ABC"):
            same = name == "IV" and w == "C"
            rows.append(
                Comparison(
                    f"Table {name} R_{w}, {wheel} pressed, zero drive (against_step)",
                    tab[3][i],
                    round(pr[i], 4),
                    "N",
                    0.0051,
                    erratum="" if same else "e10",
                    note=(
                        "rocker side unchanged"
                        if same
                        else f"{wheel}'s vertical force at the face contact, not below its centre"
                    ),
                )
            )
        tot_bogie = (pr[0] + pr[1]) if name == "IV" else None
        if tot_bogie is not None:
            rows.append(
                Comparison(
                    "Table IV R_A + R_B, B pressed, zero drive",
                    round(tab[3][0] + tab[3][1], 3),
                    round(tot_bogie, 4),
                    "N",
                    0.01,
                    note="the bogie's total is unchanged",
                )
            )
        del j
    return Table(
        "Tables IV-V: reactions, resting and pressed against the step",
        rows,
        "The tables give the wheels resting on the ground (all reactions vertical, "
        "through the centres). Pressed against the face with zero drive the pressed "
        "wheel's vertical force moves to the face contact point, which moves load "
        "within the bogie (phase B) or between rocker and bogie (phase C).",
    )
