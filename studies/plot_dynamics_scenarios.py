"""Run the Section 6 MuJoCo studies and store them in reports/data/dynamics_*.json;
then draw the figures into reports/figures (via rbtools.report.dynamics).

    .venv/bin/python studies/plot_dynamics_scenarios.py [scenarios crosscheck convergence
        friction sweep sweep_static friction_sweep full_crosscheck render plots]
        (default: all)
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "reports"


def _save(name: str, obj) -> None:
    d = OUT / "data"
    d.mkdir(parents=True, exist_ok=True)
    (d / f"dynamics_{name}.json").write_text(
        json.dumps(obj, indent=None if name == "scenarios" else 1)
    )
    print(f"wrote {d / f'dynamics_{name}.json'}", flush=True)


def main(argv: list[str]) -> int:
    from rbtools.dynamics import scenarios as S

    what = argv or [
        "scenarios",
        "crosscheck",
        "convergence",
        "friction",
        "sweep",
        "sweep_static",
        "friction_sweep",
        "full_crosscheck",
        "render",
        "plots",
    ]
    log = lambda msg: print(f"[{time.strftime('%H:%M:%S')}] {msg}", flush=True)  # noqa: E731
    if "scenarios" in what:
        rows, res = S.run_scenarios(progress=log)
        _save(
            "scenarios", {"rows": rows, "series": {k: r.to_dict(every=3) for k, r in res.items()}}
        )
    if "crosscheck" in what:
        _save("crosscheck", {"rows": S.crosscheck()})
    if "convergence" in what:
        _save("convergence", {"rows": S.convergence()})
    if "friction" in what:
        _save("friction", {"rows": S.friction_sensitivity()})
    if "sweep" in what:
        _save("sweep", S.preload_sweep(progress=log))
    if "sweep_static" in what:
        from rbtools.dynamics import DynamicsParams

        p = DynamicsParams(friction_model="static")
        _save("sweep_static", S.preload_sweep(params=p, progress=log))
    if "friction_sweep" in what:
        rows = [S.friction_sweep(st, progress=log) for st in ("front", "middle", "rear")]
        _save("friction_sweep", {"rows": rows})
    if "full_crosscheck" in what:  # the whole rover against rbtools.full.model (issue 13)
        from rbtools.dynamics import whole

        _save("full_crosscheck", whole.crosscheck_study(progress=log))
    if "render" in what or "plots" in what:
        from rbtools.report import dynamics as R

        (OUT / "figures").mkdir(parents=True, exist_ok=True)
        if "plots" in what:
            for f in R.plot_all(OUT):
                print(f"wrote {f}")
        if "render" in what:
            print(R.render_frames(OUT))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
