"""The design report's figures: the linkage at the start and at the optimum, the trade-off
front and the feasibility map (matplotlib, Agg; lengths drawn in mm)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rbtools.rover import Rover


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def draw_rover(ax, rover: Rover, style: str, label: str) -> None:
    """The linkage on flat ground from the flat pose's points (mm)."""
    from matplotlib.patches import Circle

    from rbtools.pose import flat_pose

    p = flat_pose(rover)
    P = {k: np.array(getattr(p, k)) * 1000 for k in "ABCDE"}
    line = None
    for a, b in (("A", "E"), ("E", "B"), ("E", "D"), ("D", "C")):
        (line,) = ax.plot(*zip(P[a], P[b]), style, lw=2, label=label if line is None else None)
    for w in "ABC":
        ax.add_patch(
            Circle(P[w], rover.r * 1000, fill=False, ls=style[3:] or "-", color=line.get_color())
        )


def geometry_figure(path: Path, start: Rover, best: Rover) -> None:
    from rbtools.report.core import save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    draw_rover(ax, start, "C0--", "start")
    draw_rover(ax, best, "C3-", "optimum")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm), travel toward -x")
    ax.set_ylabel("z (mm)")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def front_figure(path: Path, front: list[dict], start: dict, best: dict) -> None:
    from rbtools.report.core import save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    for series, marker in (
        ("max height, disparity <= eps", "o"),
        ("least disparity, height >= eps", "s"),
    ):
        pts = [p for p in front if p["series"] == series]
        ax.plot(
            [p["load_disparity"] for p in pts],
            [1000 * p["climbable_height"] for p in pts],
            marker,
            mfc="none",
            label=series,
        )
    par = sorted((p for p in front if p["pareto"]), key=lambda p: p["load_disparity"])
    ax.plot(
        [p["load_disparity"] for p in par],
        [1000 * p["climbable_height"] for p in par],
        "k-",
        lw=1,
        label="front (not beaten on both)",
    )
    ax.plot(start["load_disparity"], 1000 * start["climbable_height"], "C2^", ms=9, label="start")
    ax.plot(best["load_disparity"], 1000 * best["climbable_height"], "C3*", ms=12, label="optimum")
    ax.set_xlabel("flat-ground load disparity max |R_i - W/3| / (W/3)")
    ax.set_ylabel("climbable step height (mm)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def map_figure(path, table, fields, n, start: Rover, best: Rover, step: float) -> None:
    from rbtools.report.core import save_figure

    plt = pyplot()
    a, b = fields
    X = table[a].to_numpy().reshape(n, n) * 1000
    Y = table[b].to_numpy().reshape(n, n) * 1000
    H = table["climbable_height"].to_numpy().reshape(n, n) * 1000
    ok = table["feasible"].to_numpy().reshape(n, n)
    fig, ax = plt.subplots(figsize=(5.6, 4.4))
    m = ax.pcolormesh(X, Y, np.where(ok, H, np.nan), shading="nearest", cmap="viridis")
    ax.pcolormesh(X, Y, np.where(ok, np.nan, 1.0), shading="nearest", cmap="Greys", vmin=0, vmax=2)
    fig.colorbar(m, ax=ax, label="climbable step height (mm); grey: infeasible")
    if np.isfinite(H).any() and np.nanmin(H) < 1000 * step < np.nanmax(H):
        cs = ax.contour(X, Y, H, levels=[1000 * step], colors="w", linewidths=1)
        ax.clabel(cs, fmt=lambda v: f"h = {v:.4g} mm", fontsize=7)
    ax.plot(getattr(start, a) * 1000, getattr(start, b) * 1000, "C2^", ms=9, label="start")
    ax.plot(getattr(best, a) * 1000, getattr(best, b) * 1000, "C3*", ms=12, label="optimum")
    ax.set_xlabel(f"{a} (mm)")
    ax.set_ylabel(f"{b} (mm)")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def robustness_figure(path: Path, field: str, curve: dict, opt_x: float, values: tuple) -> None:
    """The climbable height against one length around the optimum: the optimal rover's
    own at the nominal friction and, for a robust optimum, the guaranteed value (mm)."""
    from rbtools.report.core import save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    x = np.asarray(curve["x"]) * 1000
    ax.plot(x, np.asarray(curve["nominal"]) * 1000, "C0.-", ms=3, label="nominal (friction f)")
    if curve.get("guaranteed") is not None:
        ax.plot(
            x,
            np.asarray(curve["guaranteed"]) * 1000,
            "C3.-",
            ms=3,
            label="guaranteed (f - margin, every rover of the box)",
        )
    ax.axvline(opt_x * 1000, color="k", lw=0.8, ls=":")
    for v, m in zip(values, ("C0o", "C3*")):
        if v is not None:
            ax.plot(opt_x * 1000, v * 1000, m, ms=8)
    ax.set_xlabel(f"{field} (mm), the other fields at the optimum")
    ax.set_ylabel("climbable step height (mm)")
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
