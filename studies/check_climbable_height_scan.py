"""No missed window: ``climbable_height`` against a dense scan of the same margin function.

200 random rovers (L1-L4 each within +-30 % of the paper's), f uniform in [0.4, 0.8],
both drive modes: the exact answer (``rbtools.climbable_height``: bracketing on the
breakpoints, bisection to ``tol``) against 10^4 heights evenly up to Eq. 20's limit,
each decided by ``rbtools.step.designs.phase_failures`` (every phase's free-drive
linear programme, the function ``climbable_height`` roots).  A disagreement is a
feasible height of the scan outside every interval, an infeasible one inside an
interval, or a first failure of the scan below ``.height`` (each beyond ``tol``).

Run: ``python studies/check_climbable_height_scan.py [n_rovers] [n_heights]``; about
4 minutes on one core for the defaults.  Prints the disagreements (none expected) and
how many rovers have more than one interval.
"""

from __future__ import annotations

import sys
import time

import numpy as np

import rbtools as rb
from rbtools.step import designs as db

TOL = 1e-5  # m, climbable_height's default


def scan(rover: rb.Rover, f: float, drives: str, n: int):
    """``n`` heights up to Eq. 20's limit and whether every phase starts there."""
    rows = db.design_rows(rover)
    hg = float(rows.h_max()[0])
    hs = np.linspace(hg / n, hg * (1 - 1e-9), n)
    code = db.phase_failures(
        rows.take(np.zeros(n, dtype=int)), hs, "bogie_forward", f, f, drives=drives
    )
    return hs, code == 0


def disagreements(c, hs, ok) -> list[str]:
    out = []
    if (~ok).any():
        k = int(np.argmax(~ok))
        if hs[k] < c.height - TOL:
            out.append(f"scan fails at {hs[k]:.7f} below the height {c.height:.7f}")
    cover = np.zeros(hs.size, bool)
    inside = np.zeros(hs.size, bool)
    for lo, hi in c.intervals:
        cover |= (hs >= lo - TOL) & (hs <= hi + TOL)
        inside |= (hs > lo + TOL) & (hs < hi - TOL)
    if (ok & ~cover).any():
        out.append(f"feasible heights outside the intervals {hs[ok & ~cover][:3]}")
    if (~ok & inside).any():
        out.append(f"infeasible heights inside the intervals {hs[~ok & inside][:3]}")
    return out


def main(n_rovers: int = 200, n_heights: int = 10_000, seed: int = 11) -> int:
    paper = rb.Rover.paper()
    rng = np.random.default_rng(seed)
    base = np.array([paper.L1, paper.L2, paper.L3, paper.L4])
    lengths = base * rng.uniform(0.7, 1.3, (n_rovers, 4))
    fs = rng.uniform(0.4, 0.8, n_rovers)
    bad = 0
    for drives in ("propel", "brake"):
        t0, multi = time.perf_counter(), 0
        for x, f in zip(lengths, fs):
            rv = paper.with_(**dict(zip(("L1", "L2", "L3", "L4"), x)))
            c = rb.climbable_height(rv, f, drives=drives)
            multi += len(c.intervals) > 1
            for msg in disagreements(c, *scan(rv, f, drives, n_heights)):
                bad += 1
                print(f"{drives}: L = {x.round(5).tolist()} f = {f:.4f}: {msg}")
        print(
            f"drives={drives}: {n_rovers} rovers x {n_heights} heights, "
            f"{multi} with more than one interval, {time.perf_counter() - t0:.0f} s"
        )
    print(f"disagreements: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*(int(a) for a in sys.argv[1:3])))
