"""``python -m rbtools.dynamics [options]``: one MuJoCo scenario with a progress bar.

(``rbtools simulate`` in :mod:`rbtools.cli` is the full command with rover files; this is
the dependency-free equivalent for the built-in rover.)
"""

from __future__ import annotations

import argparse
import json
import sys


def simulate_cli_main(argv: list[str] | None = None) -> int:
    """Parse ``argv``, run :func:`rbtools.dynamics.simulate` with a progress bar on
    stderr, print the summary (JSON with ``--json``)."""
    from rbtools.dynamics.params import DynamicsParams
    from rbtools.dynamics.simulate import DIRECTIONS, STARTS, simulate
    from rbtools.rover import Rover

    ap = argparse.ArgumentParser(prog="python -m rbtools.dynamics", description=__doc__)
    ap.add_argument("--start", choices=STARTS, default="front")
    ap.add_argument("--direction", choices=DIRECTIONS, default=DIRECTIONS[0])
    ap.add_argument(
        "--friction", type=float, nargs=2, default=(0.55, 0.5), metavar=("STATIC", "DYNAMIC")
    )
    ap.add_argument("--preload-Nmm", type=float, default=0.0, help="spring M_k0 (N*mm)")
    ap.add_argument("--k-Nmm-per-rad", type=float, default=0.0, help="spring k (N*mm/rad)")
    ap.add_argument("--duration-s", type=float, default=None)
    ap.add_argument("--timestep-s", type=float, default=5e-4)
    ap.add_argument(
        "--friction-model", choices=("stribeck", "static", "dynamic"), default="stribeck"
    )
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    a = ap.parse_args(argv)
    try:
        rover = Rover.paper(spring_preload=a.preload_Nmm * 1e-3, spring_k=a.k_Nmm_per_rad * 1e-3)
        p = DynamicsParams(timestep=a.timestep_s, friction_model=a.friction_model)
        res = simulate(
            rover,
            a.start,
            tuple(a.friction),
            a.duration_s,
            params=p,
            direction=a.direction,
            progress=True,
        )
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    s = res.summary()
    if a.json:
        print(json.dumps(s, indent=1))
    else:
        for k, v in s.items():
            print(f"{k:>24}: {v}")
    return 0


if __name__ == "__main__":
    sys.exit(simulate_cli_main())
