"""Highest step the paper's rover can start to climb, mapped over spring preload and
friction (all three phases feasible for some drives; ``rbtools.climbable_height``),
beside the geometric bound of Eq. 20.

    .venv/bin/python studies/plot_climbable_height.py [out.png]

Importable: :func:`compute` and :func:`plot` are what the report
(``rbtools.report.design``) uses.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools.report import paper_values as P
from rbtools.report.core import save_figure
from rbtools.rover import h_max

OUT = Path(__file__).resolve().parent.parent / "reports" / "figures" / "climbable_height.png"


def compute(
    rover: rb.Rover | None = None,
    preloads_nmm=None,
    frictions=None,
    spring_k: float | None = None,
    mass_model: str = "wheels",
) -> dict:
    """``{"preload_nmm", "friction", "height_mm" (n_f x n_M), "limited_by", "h_max_mm",
    "r_mm", "spring_k"}``; the spring stiffness defaults to Fig. 19's 20 N*mm/rad."""
    rover = rb.Rover.paper() if rover is None else rover
    k = P.FIG19_SPRING["k_Nmm_per_rad"] / 1000 if spring_k is None else spring_k
    Ms = np.linspace(0.0, 40.0, 11) if preloads_nmm is None else np.asarray(preloads_nmm)
    fs = np.linspace(0.4, 0.8, 11) if frictions is None else np.asarray(frictions)
    H = np.zeros((fs.size, Ms.size))
    why = [[""] * Ms.size for _ in fs]
    for j, M in enumerate(Ms):
        rv = rover.with_(spring_preload=float(M) / 1000, spring_k=k)
        for i, f in enumerate(fs):
            c = rb.climbable_height(rv, float(f), mass_model=mass_model, tol=2e-5)
            H[i, j] = c.height_mm
            why[i][j] = c.limited_by
    return {
        "preload_nmm": Ms,
        "friction": fs,
        "height_mm": H,
        "limited_by": why,
        "h_max_mm": 1000 * h_max(rover),
        "r_mm": 1000 * rover.r,
        "spring_k": k,
    }


def plot(path: Path = OUT, data: dict | None = None) -> dict:
    """Draw the map into ``path`` (PNG); returns the data."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = compute() if data is None else data
    fig, ax = plt.subplots(figsize=(7.5, 5))
    pc = ax.pcolormesh(
        d["preload_nmm"], d["friction"], d["height_mm"], shading="nearest", cmap="viridis"
    )
    cs = ax.contour(d["preload_nmm"], d["friction"], d["height_mm"], levels=[d["r_mm"]], colors="w")
    ax.clabel(cs, fmt=lambda v: f"h = r = {v:.0f} mm")
    cb = fig.colorbar(pc, ax=ax)
    cb.set_label(f"climbable step height (mm); Eq. 20 bound {d['h_max_mm']:.1f} mm")
    ax.plot([P.MIN_PRELOAD_NMM], [P.FRICTION_SECTION_6[0]], "r*", ms=12, label="paper Sec. 6")
    ax.set_xlabel("spring preload M_k0 (N*mm)")
    ax.set_ylabel("friction coefficient f (ground = face)")
    ax.set_title(
        f"Highest step the rover can start to climb (k = {1000 * d['spring_k']:g} N*mm/rad)"
    )
    ax.legend(loc="lower right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=100)  # PNG and SVG beside it
    plt.close(fig)
    return d


def main(argv: list[str]) -> int:
    path = Path(argv[0]) if argv else OUT
    d = plot(
        path, compute(preloads_nmm=np.arange(0, 41, 2.5), frictions=np.arange(0.4, 0.81, 0.025))
    )
    print(f"Eq. 20 geometric bound: {d['h_max_mm']:.2f} mm; r = {d['r_mm']:.1f} mm")
    print("f \\ M_k0 (N*mm): " + " ".join(f"{m:6.1f}" for m in d["preload_nmm"]))
    for f, row in zip(d["friction"], d["height_mm"]):
        print(f"{f:16.3f}: " + " ".join(f"{h:6.1f}" for h in row))
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
