"""The nominal and the robust optimum of the README's design problem, side by side: the
climbable height against L1 around each, nominal (the rover itself at f) and guaranteed
(the least over the corners of the +-0.5 mm box on L1-L4 at f - 0.02).

The problem: the paper's rover, L1-L4 free, f = 0.55, ``max_wheelbase`` 0.24 m and
``min_clearance`` 0.085 m, drives "propel" (the default).  The nominal optimum climbs
to Eq. 20's limit at its own L1 and loses most of it 0.1 % away (a knife edge: phases A
and B need exactly f at h = r); the robust one gives up a few mm for a value that holds
over its box.  Writes docs/figures/robust_design_L1.png (and .csv) and prints the
numbers docs/model.md quotes.

Run: ``python studies/plot_robust_design.py`` (about a minute).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rbtools as rb  # noqa: E402
from rbtools.design.robust import climb_rows, corners  # noqa: E402

LENGTHS = ("L1", "L2", "L3", "L4")
F, MARGIN, TOL = 0.55, 0.02, 0.5e-3
CONSTRAINTS = {"max_wheelbase": 0.24, "min_clearance": 0.085}
SPAN, POINTS = 0.01, 201  # +-1 % of L1
OUT = Path(__file__).resolve().parent.parent / "docs" / "figures"


def curves(rover: rb.Rover):
    """L1 values, the nominal heights at F and the guaranteed ones (every corner at
    F - MARGIN), each with L1 moved and the other lengths at the rover's."""
    x0 = rover.L1
    x = x0 * (1 + np.linspace(-SPAN, SPAN, POINTS))
    off = np.zeros((POINTS, 4))
    off[:, 0] = x - x0
    nominal, _ = climb_rows(rover, LENGTHS, off, F, F, "bogie_forward", "wheels", None, 1e-9)
    C = corners(np.full(4, TOL))
    moved = np.repeat(off, C.shape[0], axis=0) + np.tile(C, (POINTS, 1))
    g, _ = climb_rows(
        rover, LENGTHS, moved, F - MARGIN, F - MARGIN, "bogie_forward", "wheels", None, 1e-9
    )
    return x, nominal, g.reshape(POINTS, C.shape[0]).min(axis=1)


def main() -> None:
    paper = rb.Rover.paper()
    nom = rb.optimise_design(
        paper, "climbable_height", LENGTHS, friction=F, constraints=CONSTRAINTS
    )
    rob = rb.optimise_design(
        paper, "climbable_height", LENGTHS, friction=F, friction_margin=MARGIN,
        tolerance=TOL, constraints=CONSTRAINTS,
    )  # fmt: skip
    OUT.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    rows = []
    for ax, (name, opt) in zip(axes, (("nominal optimum", nom), ("robust optimum", rob))):
        x, h, g = curves(opt.rover)
        ax.plot(x * 1000, h * 1000, "C0-", label=f"nominal: the rover itself at f = {F}")
        ax.plot(
            x * 1000,
            g * 1000,
            "C3-",
            label=f"guaranteed: every rover of +-{TOL * 1000:g} mm, f = {F - MARGIN:g}",
        )
        ax.axvline(opt.rover.L1 * 1000, color="k", lw=0.8, ls=":")
        ax.set_title(
            f"{name}: {opt.value * 1000:.2f} mm (nominal {opt.nominal_value * 1000:.2f} mm)",
            fontsize=9,
        )
        ax.set_xlabel("L1 (mm), L2-L4 at the optimum")
        ax.grid(True, alpha=0.3)
        i = POINTS // 2
        print(
            f"{name}: value {opt.value * 1000:.3f} mm, nominal {opt.nominal_value * 1000:.3f} mm; "
            f"at its L1 nominal {h[i] * 1000:.2f} / guaranteed {g[i] * 1000:.2f} mm; "
            f"over +-1 % of L1: nominal {h.min() * 1000:.2f}-{h.max() * 1000:.2f}, "
            f"guaranteed {g.min() * 1000:.2f}-{g.max() * 1000:.2f} mm"
        )
        rows += [(name, a, b, c) for a, b, c in zip(x, h, g)]
    axes[0].set_ylabel("climbable step height (mm)")
    axes[0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(OUT / "robust_design_L1.png", dpi=110)
    with open(OUT / "robust_design_L1.csv", "w") as fh:
        fh.write("design,L1_m,nominal_m,guaranteed_m\n")
        fh.writelines(f"{n},{a:.9g},{b:.9g},{c:.9g}\n" for n, a, b, c in rows)


if __name__ == "__main__":
    main()
