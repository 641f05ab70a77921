"""Report section: the whole rover (beyond the paper; informative, nothing compared).

The paper's rover as a whole rover (``rovers/paper_full.toml``, which is
``FullRover.paper()``) and the three real rovers shipped as whole-rover files (the JPL
Open Source Rover, Curiosity as modelled in Project Chrono, Sawppy), with
:mod:`rbtools.full.model`:

* a top view of the six wheel loads and the support polygon, on flat ground and with
  wheel A_L on a step of r/2 (``whole_top_view.png``);
* the tip-over angle over the direction in which the ground falls, a polar plot
  (``whole_tip_over.png``);
* the skid-steer turning moments over the spring preload, with the preloads of
  :func:`rbtools.full.model.preload_schedule` (``whole_turning.png``);
* a table of every shipped whole rover: weight, flat loads, tip-over angles with the
  first wheel to lift, turning margin; and one of the preload schedule;
* one-sided obstacles: the minimum preload with wheel A_L against a step of r and the
  right side on flat ground (:func:`rbtools.full_min_preload`), beside the half rover's
  (:func:`rbtools.min_preload` of :func:`rbtools.full.model.half_rover`), and the preload
  optimum of the three phases (:func:`rbtools.full_optimise_preload`) beside the half
  rover's.

The tables are Markdown in the section's text (anchored by the report), not
:class:`~rbtools.report.core.Comparison` rows: the paper has no values to compare them
with, so they do not enter the summary counts.  The data behind every figure and table
is written to ``reports/data/whole_*.csv``.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rbtools._resources import data_dir
from rbtools.files.full_rover import read_full_rover_file
from rbtools.full import model as F
from rbtools.full import step as FS
from rbtools.report.core import Context, Section, save_figure

#: (file in rovers/, label in the figures and tables)
ROVERS = (
    ("paper_full.toml", "paper (Cosenza et al.)"),
    ("osr.toml", "JPL Open Source Rover"),
    ("curiosity_chrono.toml", "Curiosity (Project Chrono)"),
    ("sawppy.toml", "Sawppy"),
)
#: which end of the real rover wheel A (the bogie's end, the model's +x) is
A_END = {
    "paper_full.toml": "front",
    "osr.toml": "front",
    "curiosity_chrono.toml": "rear",
    "sawppy.toml": "rear",
}
#: lateral friction of a wheel sliding sideways, and the drives' friction (turning)
MU_LAT = 0.5
FRICTION = 0.6
#: the step under wheel A_L in the top view, in wheel radii
STEP_R = 0.5
#: directions of the polar plot
N_AZIMUTH = 72
#: the end of tip_over's search (rad): no wheel lifting by then reads "-"
SEARCH_LIMIT = math.radians(85.0)
#: points of the turning curves
N_PRELOAD = 201
#: the smallest wheel load preload_schedule keeps while turning (fraction of W/6)
MIN_LOAD_FRACTION = 0.1

TOP_PNG = "whole_top_view.png"
TIP_PNG = "whole_tip_over.png"
TURN_PNG = "whole_turning.png"
LOADS_CSV = "whole_loads.csv"
TIP_CSV = "whole_tip_over.csv"
TURN_CSV = "whole_turning.csv"
TABLE_CSV = "whole_rovers.csv"
ONE_SIDED_CSV = "whole_one_sided.csv"
#: frictions of the one-sided minimum preloads (low enough that most rovers need one)
ONE_SIDED_FRICTIONS = (0.4, 0.5)
#: the paper's rover with its body's centre of mass moved this far toward the pressed
#: (left) side (m): the lever rule moves body load onto the pressed pivot
CG_SHIFT = 0.01

#: the four main directions in which the ground falls (tip_over's names, azimuth rad)
DIRECTIONS = {"left": math.pi / 2, "right": -math.pi / 2, "forward": 0.0, "backward": math.pi}

_SIDE_COLOR = {"L": "tab:blue", "R": "tab:orange"}


@dataclass(frozen=True)
class WholeRover:
    """One shipped whole rover and what the section computes for it."""

    file: str
    label: str
    rover: F.FullRover
    flat: F.FullPose
    flat_loads: np.ndarray
    step: F.FullPose
    step_loads: np.ndarray
    tips: dict  # direction -> (tip_over, first wheels "B_L, B_R", its angle)
    polar: list  # (azimuth, tip_over, first wheels, its angle), N_AZIMUTH of them
    turn: F.Turning
    lift_preload: float  # N*m: the flat-ground preload at which a wheel's load reaches 0
    schedule: F.PreloadSchedule
    one_sided: dict  # friction -> FullStepPreload or the error (str)
    one_sided_opt: object  # FullStepOptimum at FRICTION, or the error (str)


def _first_wheels(rover: F.FullRover, pose: F.FullPose, t: F.TipOver) -> str:
    """The wheel(s) that lose their load first at the tip-over angle (ties, e.g. both B
    wheels on a longitudinal slope, all named); "-" if none by the search limit."""
    if t.wheel == "-":
        return "-"
    Z = F.full_static_reactions(rover, pose, F.slope_gravity(t.angle, t.azimuth)).normal
    tie = Z <= Z.min() + 1e-6 * rover.weight
    return ", ".join(w for w, b in zip(F.FULL_WHEELS, tie) if b)


def _lift_preload(rover: F.FullRover, pose: F.FullPose) -> float:
    """The preload (N*m) at which the first wheel's flat-ground load reaches zero (the
    loads are affine in the preload on flat ground, where the spring moment is it)."""
    N0 = F.full_static_reactions(rover, pose).normal
    rv1 = rover.with_(side=rover.side.with_(spring_preload=1.0))
    slope = F.full_static_reactions(rv1, pose).normal - N0
    down = slope < 0
    if not down.any():
        raise ValueError(f"no wheel of {rover} unloads as the preload grows")
    return float(np.min(N0[down] / -slope[down]))


def _one_sided(rover: F.FullRover) -> tuple[dict, object]:
    """Wheel A_L against a step of r, the right side flat: the minimum preload at each
    of :data:`ONE_SIDED_FRICTIONS` and the three-phase optimum at :data:`FRICTION`
    (errors kept as their messages)."""
    out = {}
    for f in ONE_SIDED_FRICTIONS:
        try:
            out[f] = FS.full_min_preload(rover, side="left", friction=f)
        except ValueError as exc:
            out[f] = " ".join(str(exc).split())
    try:
        opt = FS.full_optimise_preload(rover, FRICTION, side="left", allow_infeasible=True)
    except ValueError as exc:
        opt = " ".join(str(exc).split())
    return out, opt


def compute(path: Path, label: str) -> WholeRover:
    rover, _ = read_full_rover_file(path)
    flat = F.full_pose(rover, np.zeros(6))
    h = np.zeros(6)
    h[0] = STEP_R * rover.side.r
    step = F.full_pose(rover, h)
    tips = {}
    for d, az in DIRECTIONS.items():
        t = F.tip_over(rover, az)
        tips[d] = (t, _first_wheels(rover, flat, t), t.angle)
    polar = []
    for az in np.linspace(0.0, 2 * math.pi, N_AZIMUTH, endpoint=False):
        t = F.tip_over(rover, float(az))
        polar.append((float(az), t, _first_wheels(rover, flat, t), t.angle))
    lift = _lift_preload(rover, flat)
    sched = F.preload_schedule(
        rover, MU_LAT, FRICTION, MIN_LOAD_FRACTION, preload_bounds=(0.0, lift), n=401
    )
    one, opt = _one_sided(rover)
    return WholeRover(
        file=Path(path).name,
        label=label,
        rover=rover,
        flat=flat,
        flat_loads=F.full_static_reactions(rover, flat).normal,
        step=step,
        step_loads=F.full_static_reactions(rover, step).normal,
        tips=tips,
        polar=polar,
        turn=F.turning(rover, MU_LAT, FRICTION),
        lift_preload=lift,
        schedule=sched,
        one_sided=one,
        one_sided_opt=opt,
    )


def _moment(v: float) -> str:
    """A moment for a label: N*mm below 1 N*m, else N*m."""
    return f"{1000 * v:.3g} N*mm" if abs(v) < 1 else f"{v:.4g} N*m"


def _with_preload(w: WholeRover, M: float) -> F.FullRover:
    return w.rover.with_(side=w.rover.side.with_(spring_preload=float(M)))


def _turn_curve(w: WholeRover) -> dict:
    """Resisting and available moments (N*m) and the smallest load (N) over the preload
    (N*m), from 0 to the preload at which a wheel lifts."""
    M = np.linspace(0.0, w.lift_preload, N_PRELOAD)
    res, av, low = [], [], []
    for m in M:
        try:
            t = F.turning(_with_preload(w, m), MU_LAT, FRICTION, w.flat)
        except ValueError:  # the last point: a wheel at zero load, round-off below it
            res.append(math.nan), av.append(math.nan), low.append(0.0)
            continue
        res.append(t.resisting), av.append(t.available), low.append(float(t.normal.min()))
    return {
        "preload": M,
        "resisting": np.array(res),
        "available": np.array(av),
        "min_load": np.array(low),
    }


# -- figures --------------------------------------------------------------------------------
def _top_panel(ax, w: WholeRover, pose: F.FullPose, loads: np.ndarray, title: str) -> None:
    """Top view (x toward A to the right, y left up): the support polygon, each side's
    wheels, a bar per wheel pointing outward from its contact point, its length
    proportional to the load (the black tick: the equal share W/6), the load, its share
    of W and its change from flat ground, the centre of mass."""
    from matplotlib.patches import Rectangle
    from matplotlib.ticker import MaxNLocator

    rv = w.rover
    P = pose.contacts[:, :2]
    share = rv.weight / 6
    ymax = float(np.abs(P[:, 1]).max())
    xspan = float(np.ptp(P[:, 0]))
    b0 = 0.55 * ymax  # bar length of the equal share
    bw = 0.07 * xspan  # bar width
    st = F.stability(rv, pose)
    hull = [F.FULL_WHEELS.index(s) for s in st.support]
    poly = P[hull + hull[:1]]
    ax.fill(poly[:, 0], poly[:, 1], color="0.93", zorder=0)
    ax.plot(poly[:, 0], poly[:, 1], color="0.5", lw=1, zorder=1, label="support polygon")
    for k, s in enumerate("LR"):
        idx = [3 * k, 3 * k + 1, 3 * k + 2]
        ax.plot(P[idx, 0], P[idx, 1], "o", color=_SIDE_COLOR[s], ms=4, zorder=3)
    for i, wname in enumerate(F.FULL_WHEELS):
        x, y = P[i]
        out = 1.0 if y > 0 else -1.0
        length = b0 * max(loads[i], 0.0) / share
        y0 = y if out > 0 else y - length
        ax.add_patch(
            Rectangle(
                (x - bw / 2, y0),
                bw,
                length,
                color=_SIDE_COLOR[wname[-1]],
                alpha=0.75,
                lw=0,
                zorder=2,
            )
        )
        ax.plot([x - 0.75 * bw, x + 0.75 * bw], [y + out * b0] * 2, color="k", lw=1.2, zorder=3)
        d = 100 * (loads[i] - w.flat_loads[i]) / w.flat_loads[i]
        txt = f"{wname}\n{loads[i]:.4g} N\n{100 * loads[i] / rv.weight:.1f} % W"
        if abs(d) >= 0.05:
            txt += f"\n{d:+.1f} %"
        ax.text(
            x,
            y + out * (max(length, b0) + 0.08 * ymax),
            txt,
            ha="center",
            va="bottom" if out > 0 else "top",
            fontsize=7,
        )
    c = st.centre_of_mass
    ax.plot([c[0]], [c[1]], marker="+", color="k", ms=10, mew=1.5, ls="", label="centre of mass")
    ax.set_aspect("equal")
    ax.set_xlim(P[:, 0].min() - 0.22 * xspan, P[:, 0].max() + 0.22 * xspan)
    ax.set_ylim(-ymax * 2.75, ymax * 2.75)
    ax.set_title(title, fontsize=8.5)
    ax.set_xlabel(f"x toward wheel A, the {A_END.get(w.file, '?')} (m)", fontsize=7.5)
    ax.set_ylabel("y left (m)", fontsize=7.5)
    ax.tick_params(labelsize=7)
    ax.xaxis.set_major_locator(MaxNLocator(5))
    ax.grid(True, alpha=0.25)


def _plot_top(path: Path, rovers: list[WholeRover]) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(rovers), 2, figsize=(9.5, 4.6 * len(rovers)))
    for row, w in zip(axes, rovers):
        _top_panel(
            row[0], w, w.flat, w.flat_loads, f"{w.label}\nflat ground (W = {w.rover.weight:.4g} N)"
        )
        h_mm = 1000 * STEP_R * w.rover.side.r
        _top_panel(
            row[1],
            w,
            w.step,
            w.step_loads,
            f"{w.label}\nA_L on a step of r/2 = {h_mm:.4g} mm, body roll "
            f"{math.degrees(w.step.body_roll):+.2f} deg",
        )
    fig.legend(*axes[0][0].get_legend_handles_labels(), loc="lower center", ncol=2, fontsize=8)
    fig.suptitle(
        "The six wheel loads seen from above: bars outward from the contact points, length "
        "proportional to the load\n(black tick: the equal share W/6; step panels: % change "
        "from flat ground), the support polygon grey, the centre of mass +",
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0.015, 1, 0.975))
    save_figure(fig, path, dpi=90)
    plt.close(fig)


_WHEEL_COLOR = {"A": "tab:red", "B": "tab:green", "C": "tab:purple", "-": "0.4"}


def _plot_tip(path: Path, rovers: list[WholeRover]) -> None:
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    fig, axes = plt.subplots(2, 2, figsize=(11, 11), subplot_kw={"projection": "polar"})
    lim = math.degrees(SEARCH_LIMIT)
    for ax, w in zip(axes.ravel(), rovers):
        az = np.array([p[0] for p in w.polar])
        ang = np.array([p[1].degrees for p in w.polar])
        ax.set_theta_zero_location("N")  # toward A up, left on the left: a top view
        ax.set_theta_direction(1)
        ax.plot(np.append(az, az[0]), np.append(ang, ang[0]), color="k", lw=1.2)
        for a, t, first, _ in w.polar:
            ax.plot([a], [t.degrees], "o", ms=3.5, color=_WHEEL_COLOR[first[0]])
        ax.set_ylim(0, 90)
        ax.set_rlabel_position(22.5)
        ax.set_yticks([15, 30, 45, 60, 75, 85])
        ax.set_yticklabels(["15", "30", "45", "60", "75", "85 (limit)"], fontsize=6.5)
        ax.plot(np.linspace(0, 2 * math.pi, 200), [lim] * 200, color="0.6", ls=":", lw=0.8)
        ax.set_xticks(np.radians([0, 45, 90, 135, 180, 225, 270, 315]))
        end = A_END.get(w.file, "?")
        other = {"front": "rear", "rear": "front"}.get(end, "?")
        ax.set_xticklabels(
            [f"toward A ({end})", "", "left", "", f"toward C ({other})", "", "right", ""],
            fontsize=7.5,
        )
        for d in ("forward", "left", "backward", "right"):
            t, first, _ = w.tips[d]
            r_lab = min(t.degrees, lim) * 0.55
            ax.annotate(
                f"{t.degrees:.1f} deg\n{first}" if first != "-" else f"> {lim:.0f} deg\nnone lifts",
                (t.azimuth, t.degrees),
                xytext=(t.azimuth, r_lab),
                fontsize=7,
                ha="center",
                va="center",
                bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "0.7", "lw": 0.5},
                arrowprops={"arrowstyle": "-", "color": "0.6", "lw": 0.6},
            )
        k = int(np.argmin(ang))
        ax.set_title(
            f"{w.label}\nleast {ang[k]:.1f} deg, ground falling toward azimuth "
            f"{math.degrees(az[k]):.0f} deg (first to lift: {w.polar[k][2]})",
            fontsize=9,
        )
    handles = [
        Line2D([], [], marker="o", ls="", color=c, label=f"wheel {k} lifts first")
        for k, c in _WHEEL_COLOR.items()
        if k != "-"
    ]
    handles.append(
        Line2D([], [], marker="o", ls="", color=_WHEEL_COLOR["-"], label="no wheel lifts by 85 deg")
    )
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8)
    fig.suptitle(
        "Tip-over angle: the uniform slope (deg, radius) at which the first wheel loses its "
        "load,\nover the direction in which the ground falls (azimuth from the A end toward "
        "the left)",
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0.04, 1, 0.96))
    save_figure(fig, path, dpi=90)
    plt.close(fig)


def _plot_turn(path: Path, rovers: list[WholeRover], curves: list[dict]) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    for ax, w, c in zip(axes.ravel(), rovers, curves):
        big = w.lift_preload >= 1.0
        sx = 1.0 if big else 1000.0
        ux = "N*m" if big else "N*mm"
        x = c["preload"] * sx
        ax.plot(
            x,
            c["resisting"],
            color="tab:red",
            label=f"resisting: lateral friction mu_lat = {MU_LAT:g}",
        )
        ax.plot(
            x,
            c["available"],
            color="tab:blue",
            label=f"available: drives at their grip, f = {FRICTION:g}",
        )
        ax.fill_between(
            x,
            c["resisting"],
            c["available"],
            where=c["available"] >= c["resisting"],
            color="tab:blue",
            alpha=0.08,
            lw=0,
        )
        s = w.schedule
        ax.axvline(s.turn * sx, color="tab:green", ls="--", lw=1.2)
        ax.plot(
            [s.turn * sx],
            [s.resisting_turn],
            "o",
            color="tab:green",
            ms=6,
            label=f"turn preload {_moment(s.turn)}: resisting {s.resisting_turn:.4g} N*m "
            f"(every wheel >= {100 * MIN_LOAD_FRACTION:g} % of W/6)",
        )
        if s.climb is not None:
            ax.axvline(s.climb * sx, color="tab:purple", ls=":", lw=1.5)
            ax.plot(
                [s.climb * sx],
                [s.resisting_climb],
                "s",
                color="tab:purple",
                ms=6,
                clip_on=False,
                label=f"climb preload {_moment(s.climb) if s.climb else '0'}: "
                f"resisting {s.resisting_climb:.4g} N*m (a step of r, f = "
                f"{FRICTION:g})",
            )
        ax.set_xlim(0, x[-1])
        ax.set_ylim(0, 1.5 * np.nanmax(c["available"]))
        ax.set_xlabel(
            f"spring preload M_k0 of both hinges ({ux}); the axis ends where a wheel lifts",
            fontsize=7.5,
        )
        ax.set_ylabel("yaw moment (N*m)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3)
        t0 = w.turn
        ax.set_title(
            f"{w.label}: at no preload resisting {t0.resisting:.4g}, available "
            f"{t0.available:.4g} N*m",
            fontsize=8.5,
        )
        ax.legend(fontsize=6.5, loc="upper right")
    fig.suptitle(
        "Turning in place by skid steering on flat ground: the yaw moment the wheels' "
        "lateral friction resists with,\nand the one the drives can give, over the spring "
        "preload (the preload shifts load onto the middle wheels)",
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    save_figure(fig, path, dpi=90)
    plt.close(fig)


# -- data and tables ------------------------------------------------------------------------
def _write_loads_csv(path: Path, rovers: list[WholeRover]) -> None:
    """Write :data:`LOADS_CSV`: each rover's six wheel contacts (m), loads (N), share of the
    weight (-) and membership of the support polygon, on flat ground and with A_L on a step
    of :data:`STEP_R` wheel radii.

    Parameters
    ----------
    path : Path
        The CSV file to write.
    rovers : list of WholeRover
        The rovers of the section, in table order.
    """
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "rover_file",
                "ground",
                "wheel",
                "x_m",
                "y_m",
                "z_m",
                "load_N",
                "share_of_W",
                "on_support_polygon",
            ]
        )
        for w in rovers:
            step = f"A_L on a step of {STEP_R:g} r"
            for ground, pose, loads in (
                ("flat", w.flat, w.flat_loads),
                (step, w.step, w.step_loads),
            ):
                sup = set(F.stability(w.rover, pose).support)
                for i, wn in enumerate(F.FULL_WHEELS):
                    x, y, z = pose.contacts[i]
                    wr.writerow(
                        [
                            w.file,
                            ground,
                            wn,
                            f"{x:.6f}",
                            f"{y:.6f}",
                            f"{z:.6f}",
                            f"{loads[i]:.9g}",
                            f"{loads[i] / w.rover.weight:.6f}",
                            "yes" if wn in sup else "no",
                        ]
                    )


def _write_tip_csv(path: Path, rovers: list[WholeRover]) -> None:
    """Write :data:`TIP_CSV`: each rover's tip-over polar, per azimuth of the downhill
    direction (deg) the angle of the first loss of a wheel load (deg), that wheel, and
    :func:`rbtools.full.model.tip_over`'s angle (deg).

    Parameters
    ----------
    path : Path
        The CSV file to write.
    rovers : list of WholeRover
        The rovers of the section, in table order.
    """
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "rover_file",
                "azimuth_deg",
                "first_loss_deg",
                "first_wheel",
                "rbtools_full_tip_over_deg",
            ]
        )
        for w in rovers:
            for az, t, first, tip in w.polar:
                wr.writerow(
                    [
                        w.file,
                        f"{math.degrees(az):.1f}",
                        f"{t.degrees:.5f}",
                        first,
                        f"{math.degrees(tip):.5f}",
                    ]
                )


def _write_turn_csv(path: Path, rovers: list[WholeRover], curves: list[dict]) -> None:
    """Write :data:`TURN_CSV`: each rover's skid-steer turning curve over the spring
    preload (N*m): the resisting and available yaw moments (N*m) and the least wheel load
    (N).

    Parameters
    ----------
    path : Path
        The CSV file to write.
    rovers : list of WholeRover
        The rovers of the section, in table order.
    curves : list of dict
        :func:`_turn_curve` of each rover, in the same order.
    """
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(["rover_file", "preload_Nm", "resisting_Nm", "available_Nm", "min_load_N"])
        for w, c in zip(rovers, curves):
            for i, m in enumerate(c["preload"]):
                wr.writerow(
                    [
                        w.file,
                        f"{m:.9g}",
                        f"{c['resisting'][i]:.9g}",
                        f"{c['available'][i]:.9g}",
                        f"{c['min_load'][i]:.9g}",
                    ]
                )


def _write_table_csv(path: Path, rovers: list[WholeRover]) -> None:
    """Write :data:`TABLE_CSV`: one row per rover with its weight and flat loads (N), the
    tip-over angles (deg) and first wheels in the four directions, the turning moments
    (N*m) and the preloads of the schedule (N*m).

    Parameters
    ----------
    path : Path
        The CSV file to write.
    rovers : list of WholeRover
        The rovers of the section, in table order.
    """
    with open(path, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "rover_file",
                "weight_N",
                *(f"flat_{n}_N" for n in F.FULL_WHEELS),
                *(f"tip_{d}_deg" for d in ("left", "right", "forward", "backward")),
                *(f"tip_{d}_first" for d in ("left", "right", "forward", "backward")),
                "turn_resisting_Nm",
                "turn_available_Nm",
                "turn_margin_Nm",
                "lift_preload_Nm",
                "turn_preload_Nm",
                "turn_preload_resisting_Nm",
                "climb_preload_Nm",
                "climb_preload_resisting_Nm",
            ]
        )
        for w in rovers:
            s = w.schedule
            wr.writerow(
                [
                    w.file,
                    f"{w.rover.weight:.9g}",
                    *(f"{v:.9g}" for v in w.flat_loads),
                    *(
                        f"{w.tips[d][0].degrees:.5f}"
                        for d in ("left", "right", "forward", "backward")
                    ),
                    *(w.tips[d][1] for d in ("left", "right", "forward", "backward")),
                    f"{w.turn.resisting:.9g}",
                    f"{w.turn.available:.9g}",
                    f"{w.turn.margin:.9g}",
                    f"{w.lift_preload:.9g}",
                    f"{s.turn:.9g}",
                    f"{s.resisting_turn:.9g}",
                    "" if s.climb is None else f"{s.climb:.9g}",
                    "" if s.resisting_climb is None else f"{s.resisting_climb:.9g}",
                ]
            )


def _write_csvs(ctx: Context, rovers: list[WholeRover], curves: list[dict]) -> None:
    """Write the data behind the section's figures and tables to ``ctx.data``
    (:data:`LOADS_CSV`, :data:`TIP_CSV`, :data:`TURN_CSV`, :data:`TABLE_CSV`).

    Parameters
    ----------
    ctx : Context
        The report's output folders.
    rovers : list of WholeRover
        The rovers of the section, in table order.
    curves : list of dict
        :func:`_turn_curve` of each rover, in the same order.
    """
    _write_loads_csv(ctx.data / LOADS_CSV, rovers)
    _write_tip_csv(ctx.data / TIP_CSV, rovers)
    _write_turn_csv(ctx.data / TURN_CSV, rovers, curves)
    _write_table_csv(ctx.data / TABLE_CSV, rovers)


def _shifted(paper: WholeRover) -> tuple[str, dict]:
    """The paper's rover with the body's centre of mass :data:`CG_SHIFT` toward the
    pressed side: its one-sided minimum preloads."""
    rv = paper.rover.with_(cg=(paper.rover.cg[0], CG_SHIFT, paper.rover.cg[2]))
    return f"{paper.label}, cg {1000 * CG_SHIFT:g} mm toward A_L", _one_sided(rv)[0]


def _write_one_sided(ctx: Context, rows: list[tuple]) -> None:
    with open(ctx.data / ONE_SIDED_CSV, "w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(
            [
                "rover_file",
                "case",
                "friction",
                "full_min_preload_Nm",
                "half_rover_min_preload_Nm",
                "pivot_load_pressed_N",
                "pivot_load_other_N",
                "half_body_weight_N",
                "decoupled",
                "max_residual",
                "error",
            ]
        )
        for file, case, one, _, _ in rows:
            for f, r in one.items():
                if isinstance(r, str):
                    wr.writerow([file, case, f, "", "", "", "", "", "", "", r])
                    continue
                wr.writerow(
                    [
                        file,
                        case,
                        f,
                        f"{r.preload:.9g}",
                        "" if r.half_rover is None else f"{r.half_rover:.9g}",
                        f"{r.pivot_loads[0]:.9g}",
                        f"{r.pivot_loads[1]:.9g}",
                        f"{sum(r.pivot_loads) / 2:.9g}",
                        "yes" if r.decoupled else "no",
                        f"{max(abs(v) for v in r.residuals.values()):.3g}",
                        "",
                    ]
                )


def _preload_cell(r) -> str:
    if isinstance(r, str):
        return "none"
    return f"{r.preload:.4g}"


def _one_sided_table(rows: list[tuple]) -> str:
    """The one-sided table; ``rows`` of (file, case, minimum preloads by friction, the
    optimum or None, the rover)."""
    fs = ONE_SIDED_FRICTIONS
    lines = [
        "**One-sided obstacle: wheel A_L against a step of r, the right side on flat "
        "ground** (rbtools.full_min_preload and full_optimise_preload, docs/model.md "
        f"'One-sided obstacles'; data/{ONE_SIDED_CSV}). The minimum preload of both springs "
        "(N*m) that lets A_L start to climb (Eq. 10 as an equality, the drives of B_L and "
        "C_L at their grip limits, Eqs. 9-11 through the step-phase engine) beside the half "
        "rover's (one side with half the body), and the preload optimising the smallest "
        f"grip margin of the three phases at f = {FRICTION:g} (full / half). The body's "
        "load on the pressed pivot is given against half the body's weight.",
        "",
        "| rover | "
        + " | ".join(f"f = {f:g}: full / half (N*m)" for f in fs)
        + f" | pressed pivot load at f = {fs[0]:g} (N) / W_b/2 | optimum at f = {FRICTION:g}: "
        "preload full / half (N*m) | its smallest margin full / half (N) |",
        "|---|" + "---|" * (len(fs) + 3),
    ]
    for _, case, one, opt, _ in rows:
        cells = [
            f"{_preload_cell(one[f])} / "
            + (
                "none"
                if isinstance(one[f], str) or one[f].half_rover is None
                else f"{one[f].half_rover:.4g}"
            )
            for f in fs
        ]
        r0 = one[fs[0]]
        piv = (
            "-"
            if isinstance(r0, str)
            else (f"{r0.pivot_loads[0]:.5g} / {sum(r0.pivot_loads) / 2:.5g}")
        )
        if opt is None:
            o1 = o2 = "-"
        elif isinstance(opt, str):
            o1 = o2 = "none"
        else:
            h = opt.half_rover
            o1 = f"{opt.preload:.4g} / " + ("none" if h is None else f"{h.preload:.4g}")
            o2 = f"{opt.optimum.min_margin:+.4g} / " + (
                "none" if h is None else f"{h.min_margin:+.4g}"
            )
        lines.append(f"| {case} | " + " | ".join(cells) + f" | {piv} | {o1} | {o2} |")
    lines += [
        "",
        "Where they agree and why they differ: with every wheel in its rocker pivot's plane "
        "(the paper's rover: one track, the pivots at it) and the centre of mass over the "
        "pivots' midpoint the pressed side carries half the body and no moment differs, so "
        "the whole rover's answer is the half rover's (tests/full/test_full_step.py checks it to "
        "1e-9 N*m). A centre of mass off the middle moves body load to one pivot by the "
        "lever rule (the shifted row: more load on the pressed side, more preload). The "
        "OSR, Curiosity and Sawppy run their wheels off the pivots' planes (wider middle "
        "wheels, pivots inboard): the pressed side's wheel forces then have a roll moment "
        "about its pivot line, which the body's roll balance answers by moving load between "
        "the pivots, so the pressed side carries a little more or less than half the body "
        "(the pivot column) and the minimum preloads differ by "
        f"{_spread(rows)}. In the later phases of the climb the pressed rocker pitches "
        "the body by half its angle and rolls it; a centre of mass above or below the "
        "pivots moves with the body"
        + _attitude_note(rows)
        + ". The right side stays at rest (each side balances its own longitudinal forces: "
        "no drive of the right side helps the left).",
    ]
    return "\n".join(lines)


def _spread(rows) -> str:
    """The largest relative difference of the full and half minimum preloads of the
    rovers whose sides do not decouple (wheels off the pivots' planes)."""
    res = [r for _, _, one, _, _ in rows for r in one.values() if not isinstance(r, str)]
    d = [
        abs(r.preload - r.half_rover) / r.half_rover
        for r in res
        if not r.decoupled and r.half_rover and r.preload > 0
    ]
    return f"up to {100 * max(d):.2g} %" if d else "nothing"


def _attitude_note(rows) -> str:
    """Curiosity's differential torque and pivot loads over the optimum's phases (its
    centre of mass lies far below the pivots)."""
    cur = next((r for r in rows if r[0] == "curiosity_chrono.toml"), None)
    if cur is None or isinstance(cur[3], str) or cur[3] is None:
        return ""
    o, rv = cur[3], cur[4]
    first, last = next(iter(o.differential_torque)), list(o.differential_torque)[-1]
    pitch, roll = o.body_attitude[last]
    P = o.pivot_loads[last]
    return (
        f": for Curiosity (its body's centre of mass {-1000 * rv.cg[2]:.0f} mm below the "
        f"pivots) the differential torque grows from {o.differential_torque[first]:.4g} N*m "
        f"({first}) to {o.differential_torque[last]:.4g} N*m ({last}: body pitch "
        f"{math.degrees(pitch):.2f} deg, roll {math.degrees(roll):.2f} deg) and the pivots "
        f"carry {P[0]:.4g} N (pressed) against {P[1]:.4g} N, which the half rover (its body "
        "load fixed at D) cannot see: hence the larger difference in the optimum's margin"
    )


def _tip_cell(w: WholeRover, d: str) -> str:
    t, first, _ = w.tips[d]
    if first == "-":
        return f"> {t.degrees:.0f} (none lifts)"
    return f"{t.degrees:.1f} ({first})"


def _loads_cell(w: WholeRover) -> str:
    N = w.flat_loads
    if np.allclose(N[:3], N[3:], rtol=0, atol=1e-9 * w.rover.weight):
        return " / ".join(f"{v:.4g}" for v in N[:3]) + " (each side)"
    return (
        "L "
        + " / ".join(f"{v:.4g}" for v in N[:3])
        + "; R "
        + " / ".join(f"{v:.4g}" for v in N[3:])
    )


def _lateral_force_angle(w: WholeRover) -> float:
    """The least force-angle margin (deg) over the support polygon's edges between two
    left wheels, on flat ground: the rigid-body tip-over angle toward the left."""
    st = F.stability(w.rover, w.flat)
    left = [a for k, a in st.angles.items() if all(n.endswith("_L") for n in k.split("-"))]
    return math.degrees(min(left))


def _tables(rovers: list[WholeRover]) -> str:
    cur = next((w for w in rovers if w.file == "curiosity_chrono.toml"), None)
    lines = [
        f"**The shipped whole rovers: weight, flat loads, tip-over angles, turning in place "
        f"(mu_lat = {MU_LAT:g}, f = {FRICTION:g})** (data/{TABLE_CSV}). Loads of wheels "
        "A / B / C; tip-over: the slope (deg) whose ground falls toward that side at which "
        "the first wheel loses its load, the wheel(s) in brackets; turning with each file's "
        "own spring (none in these files).",
        "",
        "| rover (file) | weight W (N) | flat loads A / B / C (N) | tip-over left (deg) "
        "| right | toward A | toward C | turn: resisting (N*m) | available (N*m) "
        "| margin (N*m) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for w in rovers:
        t = w.turn
        lines.append(
            f"| {w.label} ({w.file}) | {w.rover.weight:.4g} | {_loads_cell(w)} | "
            f"{_tip_cell(w, 'left')} | {_tip_cell(w, 'right')} | {_tip_cell(w, 'forward')} | "
            f"{_tip_cell(w, 'backward')} | {t.resisting:.4g} | {t.available:.4g} | "
            f"{t.margin:+.4g} ({'turns' if t.can_turn else 'cannot turn'}) |"
        )
    note = (
        'Wheel A is the end of the bogie, the x axis of the model ("toward A" = the '
        "ground falls toward the A end): the front of the paper's rover and of the OSR, "
        "the rear of Curiosity and of Sawppy, whose bogies trail."
    )
    if cur is not None:
        com = F.centre_of_mass(cur.rover, cur.flat)
        note += (
            f" Curiosity's chassis centre of mass in the Chrono model is its chassis "
            f"frame's origin, about at the wheels' contact height: the whole rover's "
            f"centre of mass lies {1000 * com[2]:.0f} mm above the ground, so on a cross "
            f"slope no wheel lifts before the {math.degrees(SEARCH_LIMIT):.0f} deg limit "
            "of the search ('> 85 (none lifts)'); tipped as a rigid body about its left "
            f"wheels it would need {_lateral_force_angle(cur):.1f} deg (the force-angle "
            "margin of those edges of the support polygon). The "
            "real rover's centre of mass is higher; the file keeps Chrono's."
        )
    lines += ["", note, ""]
    lines += [
        f"**Preload schedule of an actuated spring (preload_schedule, mu_lat = {MU_LAT:g}, "
        f"f = {FRICTION:g})**: the preload that minimises the yaw moment resisting a turn in "
        f"place while every wheel keeps {100 * MIN_LOAD_FRACTION:g} % of W/6 (searched from "
        "0 to the preload at which a wheel lifts on flat ground), and the least preload "
        "with which wheel A starts to climb a step of r (one side, half the body on it).",
        "",
        "| rover | a wheel lifts at (N*m) | turn preload (N*m) | resisting there (N*m) "
        "| climb preload (N*m) | resisting there (N*m) | turning eased by |",
        "|---|---|---|---|---|---|---|",
    ]
    for w in rovers:
        s = w.schedule
        climb = "none climbs" if s.climb is None else f"{s.climb:.4g}"
        rc = "-" if s.resisting_climb is None else f"{s.resisting_climb:.4g}"
        eased = 100 * (1 - s.resisting_turn / w.turn.resisting)
        lines.append(
            f"| {w.label} | {w.lift_preload:.4g} | {s.turn:.4g} | {s.resisting_turn:.4g} | "
            f"{climb} | {rc} | {eased:.1f} % |"
        )
    lines += [
        "",
        "'Turning eased by': the resisting moment at the turn preload below the one "
        "without a spring. A climb preload of 0 means the rover starts to climb a step "
        f"of r at f = {FRICTION:g} without a spring.",
    ]
    return "\n".join(lines)


def build(ctx: Context) -> Section:
    import matplotlib

    matplotlib.use("Agg")
    rovers_dir = data_dir("rovers")
    rovers = []
    with ctx.progress(len(ROVERS), "whole rovers") as p:
        for fname, label in ROVERS:
            rovers.append(compute(rovers_dir / fname, label))
            p.update()
    curves = [_turn_curve(w) for w in rovers]
    _plot_top(ctx.figures / TOP_PNG, rovers)
    _plot_tip(ctx.figures / TIP_PNG, rovers)
    _plot_turn(ctx.figures / TURN_PNG, rovers, curves)
    _write_csvs(ctx, rovers, curves)
    paper = rovers[0]
    case, one = _shifted(paper)
    sided = [(w.file, w.label, w.one_sided, w.one_sided_opt, w.rover) for w in rovers]
    sided.insert(1, (paper.file, case, one, None, paper.rover))
    _write_one_sided(ctx, sided)
    tip_note = (
        "\n\nThe tip-over angles are rbtools.full.model.tip_over's: the first slope at which a "
        "wheel's load reaches zero, found by a scan in 0.5 deg steps then bisection (the "
        "loads are not monotone in the slope angle: in some oblique directions a wheel "
        "unloads, then loads again)."
    )
    intro = (
        "Beyond the paper, which studies one side in its plane: the whole rover "
        "(rbtools.full.model: two sides and a bar differential, contact forces along gravity, "
        "docs/model.md 'The whole rover'), for the paper's rover (rovers/paper_full.toml, "
        f"= FullRover.paper(): two halves of the paper's rover, the track an assumed "
        f"{1000 * paper.rover.half_tracks[1] * 2:.0f} mm) and the three real rovers shipped "
        "as whole-rover files (their sources and assumptions in the files' comments). "
        "Informative: nothing here is compared with the paper or counted in the summary.\n\n"
        + _tables(rovers)
        + tip_note
        + "\n\n"
        + _one_sided_table(sided)
    )
    sec = Section("The whole rover: loads, tip-over and turning", intro=intro)
    sec.figures += [
        (
            TOP_PNG,
            "The six wheel loads seen from above (bars of length proportional to the load, "
            "the black tick the equal share W/6) and the support polygon: on flat ground (left) "
            f"and with wheel A_L on a step of r/2 (right: change from flat in %); data/"
            f"{LOADS_CSV}.",
        ),
        (
            TIP_PNG,
            f"Tip-over angle over the slope direction ({N_AZIMUTH} directions; the dot's "
            "colour says which wheel lifts first, the boxes give the angle and the wheel "
            f"toward A, left, toward C and right); data/{TIP_CSV} (with tip_over's "
            "angle beside each).",
        ),
        (
            TURN_PNG,
            f"Skid-steer turning in place: the resisting (mu_lat = {MU_LAT:g}) and available "
            f"(f = {FRICTION:g}) yaw moments over the spring preload, with preload_schedule's "
            f"turn and climb preloads; data/{TURN_CSV}.",
        ),
    ]
    return sec
