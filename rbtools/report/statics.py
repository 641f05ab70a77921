"""Report section: poses and static wheel loads (paper Section 2, Tables II-III,
Eq. 1, Fig. 10; Fig. 18 and Tables IV-V poses of Section 5)."""

from __future__ import annotations

import csv
import math

import numpy as np

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.report.core import Comparison, Context, Section, Table, save_figure
from rbtools.statics import eq1_flat_reactions, reactions_on_slope, slope_limits

ANGLES = ("theta1", "theta2", "theta3", "theta4", "psi")
#: wheel-motor mass that reproduces the printed reactions (found by a least-squares
#: scan over body and wheel masses, see docs/errata.md#e3); a reading of the paper, kept
#: here and in the tests, never in the computation.
M_WHEEL_TABLES = 0.0595


def _cases():
    """(name, pose builder, printed angles, printed reactions, decimals)."""
    out = []
    for name, (h, a, ang, R) in P.TABLE_II.items():
        hh, aa = [x / 1000 for x in h], [math.radians(x) for x in a]
        out.append(
            (f"Table {name}", lambda rv, hh=hh, aa=aa: rb.solve_pose(rv, hh, aa), ang, R, (1,) * 5)
        )
    for name, (kind, a, ang, R) in P.TABLE_III.items():
        if kind == "slope":
            fn = lambda rv, a=a: rb.pose_on_profile(rv, rb.Profile.slope(math.radians(a)), 0.0)  # noqa: E731
        else:
            fn = lambda rv, a=a: rb.solve_pose(rv, (0, 0, 0), [math.radians(a)] * 3)  # noqa: E731
        out.append((f"Table {name}", fn, ang, R, (2,) * 5))
    for name, tab, dec in (
        ("IV", P.TABLE_IV, P.TABLE_IV_DECIMALS),
        ("V", P.TABLE_V, P.TABLE_V_DECIMALS),
    ):
        hh = [x / 1000 for x in tab[0]]
        out.append((f"Table {name}", lambda rv, hh=hh: rb.solve_pose(rv, hh), tab[2], tab[3], dec))
    return out


def _intro(rover: rb.Rover, rover_t: rb.Rover) -> str:
    """The section's introduction: the model behind the tables and why the tables use an
    effective wheel mass (errata E3).

    Parameters
    ----------
    rover : Rover
        The paper's rover with its stated masses (its weight in N is quoted).
    rover_t : Rover
        The same with the wheel-motor mass :data:`M_WHEEL_TABLES` (kg) that reproduces the
        printed reactions.

    Returns
    -------
    str
        Markdown.
    """
    return (
        "Poses from the loop closure (Eqs. 2-7, upper branch) and vertical ground "
        "reactions from the general equilibrium model (mass model 'wheels': body-payload "
        "at D, wheel-motor units at the wheel centres; reactions through the wheel "
        "centres, line='centre', which is the only choice that reproduces Table III c).\n\n"
        f"The printed reactions add up to about 6.66 N, while the stated masses "
        f"(0.50 kg + 3 x 0.052 kg) weigh {rover.weight:.4f} N. A scan over body and "
        f"wheel masses shows that every printed reaction of Tables II-V is reproduced "
        "within 0.006 N (printing precision 0.005 N; two rows of Table III a/b also carry the "
        "paper's 0.03 deg pose offset) with 0.50 kg at D and "
        f"{M_WHEEL_TABLES} kg per wheel-motor unit (W = {rover_t.weight:.4f} N). The "
        "tables below give ours with that effective wheel mass beside the paper, and "
        "the load shares with the stated masses (see errata E3)."
    )


def _case_rows(
    rover: rb.Rover, rover_t: rb.Rover
) -> tuple[list[Comparison], list[Comparison], list[Comparison]]:
    """The pose angles, vertical reactions and load shares of every printed case of
    Tables II-V (:func:`_cases`) beside the paper's.

    Parameters
    ----------
    rover : Rover
        The paper's rover with its stated masses: the poses and the load shares.
    rover_t : Rover
        The same with the wheel-motor mass :data:`M_WHEEL_TABLES` (kg): the reactions
        (N, through the wheel centres).

    Returns
    -------
    angles, reactions, shares : list of Comparison
        Angles in deg (tolerance 0.1 deg, or half a unit of the last printed digit),
        reactions in N (tolerance 0.0051 N), shares of the weight (-, tolerance 0.01).
    """
    ang_rows, react_rows, share_rows = [], [], []
    for name, make, ang, R, dec in _cases():
        pose = make(rover)
        deg = pose.degrees()
        for k, want, d in zip(ANGLES, ang, dec):
            ang_rows.append(
                Comparison(f"{name} {k}", want, round(deg[k], 3), "deg", max(0.1, 0.5 * 10.0**-d))
            )
        Zt = rb.static_reactions(rover_t, make(rover_t), line="centre").vertical
        Zs = np.array(rb.static_reactions(rover, pose, line="centre").vertical)
        for w, want, got in zip("ABC", R, Zt):
            react_rows.append(
                Comparison(
                    f"{name} R_{w}",
                    want,
                    round(got, 4),
                    "N",
                    0.0051,
                    erratum="e5" if name in ("Table III a", "Table III b") else "",
                    note=f"m_wheel = {M_WHEEL_TABLES} kg",
                )
            )
        shares = Zs / Zs.sum()
        for w, want, got in zip("ABC", np.array(R) / sum(R), shares):
            share_rows.append(
                Comparison(
                    f"{name} share {w}",
                    round(want, 4),
                    round(float(got), 4),
                    "-",
                    0.01,
                    note="stated masses",
                )
            )
    return ang_rows, react_rows, share_rows


def _contact_line_table(rover_t: rb.Rover) -> Table:
    """Table III c (a 20 deg slope) with the reactions through the contact points
    (``line='contact'``) instead of the wheel centres, beside the printed ones.

    Parameters
    ----------
    rover_t : Rover
        The paper's rover with the wheel-motor mass :data:`M_WHEEL_TABLES` (kg).

    Returns
    -------
    Table
        The three vertical reactions (N, tolerance 0.0051 N).
    """
    pose_c = rb.solve_pose(rover_t, (0, 0, 0), [math.radians(20)] * 3)
    Zk = rb.static_reactions(rover_t, pose_c, line="contact").vertical
    return Table(
        "Table III c with reactions through the contact points (line='contact')",
        [
            Comparison(
                f"III c R_{w} (contact)",
                want,
                round(got, 4),
                "N",
                0.0051,
                erratum="e4",
                note="tables use line='centre'",
            )
            for w, want, got in zip("ABC", P.TABLE_III["III c"][3], Zk)
        ],
    )


def _eq1_table(rover: rb.Rover) -> Table:
    """Eq. (1), the flat-ground reactions of an eccentric payload (whole mass at D),
    beside the general equilibrium model for ``e = +-10 mm``.

    Parameters
    ----------
    rover : Rover
        The paper's rover; its eccentricity ``e`` (m) is replaced.

    Returns
    -------
    Table
        The vertical reactions (N, tolerance 0.01 N).
    """
    eq1 = []
    for e_mm in (10.0, -10.0):
        rv = rover.with_(e=e_mm / 1000)
        Z = rb.static_reactions(rv, rb.solve_pose(rv, (0, 0, 0)), mass_model="body").vertical
        for w, want, got in zip("ABC", eq1_flat_reactions(rv), Z):
            eq1.append(
                Comparison(
                    f"e = {e_mm:+.0f} mm, R_{w}",
                    round(want, 4),
                    round(got, 4),
                    "N",
                    0.01,
                    note="Eq. 1 assumes D exactly above B",
                )
            )
    return Table("Eq. 1: eccentric payload on flat ground (whole mass at D)", eq1)


def build(ctx: Context) -> Section:
    """The section: poses and reactions of Tables II-V, Table III c through the contact
    points, Eq. (1), and the slope ranges of Figs. 10 and 18 (figures and their data
    written to ``ctx``).

    Parameters
    ----------
    ctx : Context
        The report's output folders.

    Returns
    -------
    Section
    """
    rover = rb.Rover.paper()
    rover_t = rover.with_(m_wheel=M_WHEEL_TABLES)
    sec = Section("Section 2: poses and static wheel loads", intro=_intro(rover, rover_t))
    ang_rows, react_rows, share_rows = _case_rows(rover, rover_t)
    sec.tables.append(
        Table(
            "Poses (Tables II-V)",
            ang_rows,
            "Tolerance 0.1 deg, or half a unit of the last printed digit.",
        )
    )
    sec.tables.append(Table("Vertical reactions (Tables II-V)", react_rows))
    sec.tables.append(
        Table(
            "Load shares with the stated masses (W = 6.435 N)",
            share_rows,
            "Each reaction divided by the sum, paper and ours; tolerance 0.01.",
        )
    )
    sec.tables.append(_contact_line_table(rover_t))
    sec.tables.append(_eq1_table(rover))
    sec.tables.append(_fig10(ctx, rover))
    sec.figures += [
        (
            "fig10_normal_reactions.png",
            "Fig. 10: normal reactions vs ground angle; (a) whole "
            "mass at D, (b) wheel-motor masses at A, B, C (reactions through the contact points).",
        ),
        ("fig18_spring_slope.png", "Fig. 18: as Fig. 10(a) with a 10 N*mm spring preload."),
    ]
    return sec


def _curves(rover, mass_model, alphas):
    out = []
    for a in alphas:
        out.append(reactions_on_slope(rover, a, mass_model, "contact").normal)
    return np.array(out)


def _fig10(ctx: Context, rover: rb.Rover) -> Table:
    import matplotlib.pyplot as plt

    lim_a = slope_limits(rover, "body", "contact")
    lim_b = slope_limits(rover, "wheels", "contact")
    spr = rover.with_(spring_preload=P.FIG18_PRELOAD_NMM / 1000)
    lim_s = slope_limits(spr, "body", "contact")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    rows = []
    for ax, (mm, lim, lab) in zip(axes, (("body", lim_a, "(a)"), ("wheels", lim_b, "(b)"))):
        al = np.linspace(lim[0], lim[1], 121)
        N = _curves(rover, mm, al)
        for i, w in enumerate("ABC"):
            ax.plot(np.degrees(al), N[:, i], label=f"R_{w}N")
        ax.set_title(f"{lab} mass model '{mm}'")
        ax.set_xlabel("ground angle alpha (deg)")
        ax.grid(True, alpha=0.3)
        ax.legend()
        with open(ctx.data / f"fig10{lab.strip('()')}.csv", "w", newline="") as fh:
            wr = csv.writer(fh)
            wr.writerow(["alpha_deg", "R_AN_N", "R_BN_N", "R_CN_N"])
            for a, n in zip(np.degrees(al), N):
                wr.writerow([f"{a:.4f}", *(f"{v:.6f}" for v in n)])
    axes[0].set_ylabel("normal reaction (N)")
    fig.tight_layout()
    save_figure(fig, ctx.figures / "fig10_normal_reactions.png", dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4))
    al = np.linspace(lim_s[0], lim_s[1], 121)
    N = _curves(spr, "body", al)
    for i, w in enumerate("ABC"):
        ax.plot(np.degrees(al), N[:, i], label=f"R_{w}N")
    ax.set_xlabel("ground angle alpha (deg)")
    ax.set_ylabel("normal reaction (N)")
    ax.set_title("Fig. 18: whole mass at D, preload 10 N*mm")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    save_figure(fig, ctx.figures / "fig18_spring_slope.png", dpi=110)
    plt.close(fig)
    d = math.degrees
    rows.append(
        Comparison(
            "Fig. 10(a) slope range (deg)",
            "no value printed",
            f"{d(lim_a[0]):.2f} .. {d(lim_a[1]):.2f}",
            agree=True,
            note="ends where E's vertical meets a bogie contact point",
        )
    )
    rows.append(
        Comparison(
            "Fig. 10(b) range wider than (a)",
            "yes",
            "yes" if lim_b[0] < lim_a[0] and lim_b[1] > lim_a[1] else "no",
            note=f"(b): {d(lim_b[0]):.2f} .. {d(lim_b[1]):.2f} deg",
        )
    )
    rows.append(
        Comparison(
            "Fig. 18: spring narrows alpha < 0 side",
            "yes",
            "yes" if lim_s[0] > lim_a[0] else "no",
            note=f"{d(lim_s[0]):.2f} vs {d(lim_a[0]):.2f} deg",
        )
    )
    rows.append(
        Comparison(
            "Fig. 18: spring widens alpha > 0 side",
            "yes",
            "yes" if lim_s[1] > lim_a[1] else "no",
            note=f"{d(lim_s[1]):.2f} vs {d(lim_a[1]):.2f} deg",
        )
    )
    return Table("Fig. 10 and Fig. 18: slope range with both bogie wheels loaded", rows)
