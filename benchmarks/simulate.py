"""``rbtools.simulate`` per step against a bare ``mj_step`` loop on the same model and
controls, measured in one run (issue 12, item 4).

For each scenario (``rbtools.dynamics.scenarios``: 1, stuck for the whole 8.55 s, and
4, climbs), a recording run (``record_dt`` = one step) keeps the wheel torques
(``ctrl``) and friction coefficients of every step.  Then, ``repeat`` times in
alternation:

* **bare**: the same model from the same start (``scenario_model``), a Python loop of
  ``mj_step`` that writes the recorded ``ctrl`` and wheel friction before each step: the
  same trajectory, step for step (its final state is checked against the recording's),
  with nothing but MuJoCo; and the same loop without ``mj_step`` (the writes alone),
  whose time subtracted gives ``mj_step`` alone;
* **simulate**: ``rbtools.simulate`` on the same scenario, per step of its stepping
  loop (``SimResult.wall_time``) and per step of the whole call (model build, start
  pose and classification included).

Best of ``repeat`` (and medians) of each, the ratios of the bests, and the median of the
paired ratios, in wall time and (bare loop against the whole call) in the thread's CPU
time, which a busy machine disturbs less; the numpy reference loop once.
``python benchmarks/simulate.py [repeat]`` prints them; ``benchmarks/run.py`` records
them in ``results.json`` and ``README.md``.
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import rbtools as rb  # noqa: E402

SCENARIOS = ("1", "4")
TARGET = 1.3  # simulate per step <= 1.3x the bare loop (issue 12)


def _scenario(key):
    from rbtools.dynamics.scenarios import scenarios

    return next(sc for sc in scenarios() if sc.key == key)


def _record(sc, duration, dt):
    """The controls and wheel friction of every step of a simulate run (row k: the
    values of step k, row 0 the start) and its final qpos."""
    import mujoco

    from rbtools.dynamics.mjcf import wheel_names

    ctrl, mu, gids = [], [], []

    def grab(m, d):
        if not gids:
            gids.extend(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"g_{w}")
                        for w in wheel_names("full"))  # fmt: skip
        ctrl.append(d.ctrl.copy())
        mu.append(m.geom_friction[gids, 0].copy())
        qpos[:] = d.qpos

    qpos = []
    res = rb.simulate(sc.rover, sc.start, sc.friction, duration=duration, direction=sc.direction,
                      record_dt=dt, stop_when_climbed=False, callback=grab)  # fmt: skip
    return np.array(ctrl), np.array(mu), gids, np.array(qpos), len(res.t) - 1


def _bare(sc, ctrl, mu, gids, step=True):
    """Seconds for the loop over the recorded steps (and its final qpos): write ``ctrl``
    and the wheel friction, ``mj_step``."""
    import mujoco

    from rbtools.dynamics.simulate import scenario_model

    m, d = scenario_model(sc.rover, sc.start, sc.friction, direction=sc.direction)
    mj_step = mujoco.mj_step
    c, gf = d.ctrl, m.geom_friction
    t, c0 = time.perf_counter(), time.thread_time()
    if step:
        for j in range(1, len(ctrl)):
            c[:] = ctrl[j]
            gf[gids, 0] = mu[j]
            mj_step(m, d)
    else:
        for j in range(1, len(ctrl)):
            c[:] = ctrl[j]
            gf[gids, 0] = mu[j]
    return time.perf_counter() - t, time.thread_time() - c0, d.qpos.copy()


def bench_simulate(repeat: int = 7, scenarios=SCENARIOS) -> dict:
    """Per-step times (us) of the bare loop and of ``rbtools.simulate``; see the module
    docstring."""
    from rbtools.dynamics.cloop import loop_info
    from rbtools.dynamics.params import DynamicsParams

    p = DynamicsParams()
    info = loop_info()
    out = {"timestep": p.timestep, "repeat": repeat, "loop": info.name,
           "loop_reason": info.reason, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "load_average_at_start": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
           "scenarios": {}}  # fmt: skip
    for key in scenarios:
        sc = _scenario(key)
        ref = rb.simulate(sc.rover, sc.start, sc.friction, direction=sc.direction)
        nsteps = int(round(ref.t[-1] / p.timestep))
        ctrl, mu, gids, qpos, nrec = _record(sc, float(ref.t[-1]), p.timestep)
        if nrec != nsteps:
            raise AssertionError(f"scenario {key}: {nrec} recorded steps, {nsteps} run")
        bare, writes, loop, call, ratio, bare_cpu, call_cpu = [], [], [], [], [], [], []
        for _ in range(repeat):
            tb, cb, q = _bare(sc, ctrl, mu, gids)
            if not np.array_equal(q, qpos):
                raise AssertionError(f"scenario {key}: the bare loop left the trajectory")
            bare.append(tb / nsteps)
            bare_cpu.append(cb / nsteps)
            writes.append(_bare(sc, ctrl, mu, gids, step=False)[0] / nsteps)
            t, c0 = time.perf_counter(), time.thread_time()
            r = rb.simulate(sc.rover, sc.start, sc.friction, direction=sc.direction)
            call.append((time.perf_counter() - t) / nsteps)
            call_cpu.append((time.thread_time() - c0) / nsteps)
            if r.outcome != ref.outcome or len(r.t) != len(ref.t):
                raise AssertionError(f"scenario {key}: runs differ ({r.outcome}, {ref.outcome})")
            loop.append(r.wall_time / nsteps)
            ratio.append(loop[-1] / bare[-1])
        t = time.perf_counter()
        rn = rb.simulate(sc.rover, sc.start, sc.friction, direction=sc.direction, loop="numpy")
        numpy_call = (time.perf_counter() - t) / nsteps
        step_only = min(bare) - min(writes)

        def us(x):
            return {"best": min(x) * 1e6, "median": statistics.median(x) * 1e6}

        out["scenarios"][key] = {
            "title": sc.title,
            "outcome": ref.outcome,
            "t_climbed": None if np.isnan(ref.t_climbed) else ref.t_climbed,
            "numpy_outcome": rn.outcome,
            "steps": nsteps,
            "bare_us": us(bare),
            "writes_us": us(writes),
            "mj_step_us": step_only * 1e6,
            "simulate_loop_us": us(loop),
            "simulate_call_us": us(call),
            "bare_cpu_us": us(bare_cpu),
            "simulate_call_cpu_us": us(call_cpu),
            "ratio_cpu_call_best": min(call_cpu) / min(bare_cpu),
            "numpy_loop_us": rn.wall_time / nsteps * 1e6,
            "numpy_call_us": numpy_call * 1e6,
            "ratio_best": min(loop) / min(bare),
            "ratio_call_best": min(call) / min(bare),
            "ratio_vs_mj_step": min(loop) / step_only,
            "ratio_paired_median": statistics.median(ratio),
            "numpy_ratio": rn.wall_time / nsteps / min(bare),
            "real_time_factor_best": p.timestep / min(loop),
            "bare_real_time_factor_best": p.timestep / min(bare),
        }
    v = out["scenarios"].values()
    out["ratio_worst"] = max(x["ratio_best"] for x in v)
    out["ratio_call_worst"] = max(x["ratio_call_best"] for x in v)
    out["ratio_vs_mj_step_worst"] = max(x["ratio_vs_mj_step"] for x in v)
    out["ratio_cpu_call_worst"] = max(x["ratio_cpu_call_best"] for x in v)
    out["target"] = TARGET
    return out


def readme_lines(s: dict) -> list[str]:
    """The README section of :func:`bench_simulate`'s numbers."""
    lines = [
        "",
        "## Simulation loop (issue 12)",
        "",
        f"`rbtools.simulate` per step against a bare `mj_step` loop on the same model and "
        f"controls (dt = {s['timestep'] * 1e3:g} ms): the bare loop writes the `ctrl` and "
        "wheel friction that simulate used at each step (recorded beforehand) and steps, "
        'so it follows the same trajectory (checked); "mj_step alone" subtracts the '
        f"writes.  Best of {s['repeat']}, medians in brackets, us per step.  Loop: "
        f"`{s['loop']}` ({s['loop_reason']}).  Run {s.get('date')}, load average at start "
        f"{s.get('load_average_at_start')} (a shared machine: compare the ratios, measured "
        "side by side, rather than the absolute times).",
        "",
        "| scenario | steps | bare loop | mj_step alone | simulate (loop) | simulate (call) "
        "| ratio (loop / bare) | (call / bare) | (loop / mj_step) | paired median "
        "| CPU: bare / call (ratio) | numpy reference loop |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for k, v in s["scenarios"].items():
        lines.append(
            f"| {k}: {v['title']} ({v['outcome']}) | {v['steps']:,} | "
            f"{v['bare_us']['best']:.1f} ({v['bare_us']['median']:.1f}) | "
            f"{v['mj_step_us']:.1f} | "
            f"{v['simulate_loop_us']['best']:.1f} ({v['simulate_loop_us']['median']:.1f}) | "
            f"{v['simulate_call_us']['best']:.1f} ({v['simulate_call_us']['median']:.1f}) | "
            f"{v['ratio_best']:.2f}x | {v['ratio_call_best']:.2f}x | "
            f"{v['ratio_vs_mj_step']:.2f}x | {v['ratio_paired_median']:.2f}x | "
            f"{v['bare_cpu_us']['best']:.1f} / {v['simulate_call_cpu_us']['best']:.1f} "
            f"({v['ratio_cpu_call_best']:.2f}x) | "
            f"{v['numpy_loop_us']:.1f} ({v['numpy_ratio']:.1f}x) |"
        )
    return lines


def target_line(s: dict) -> tuple[str, bool]:
    """The issue-12 target and whether this run meets it (loop time over the bare loop,
    the worst scenario)."""
    ok = s["ratio_worst"] <= s["target"]
    return (f"simulate per step <= {s['target']}x a bare mj_step loop on the same model "
            f"and controls ({s['ratio_worst']:.2f}x; whole call {s['ratio_call_worst']:.2f}x, "
            f"against mj_step alone {s['ratio_vs_mj_step_worst']:.2f}x, "
            f"in CPU time {s['ratio_cpu_call_worst']:.2f}x)", ok)  # fmt: skip


if __name__ == "__main__":
    import json

    res = bench_simulate(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
    print(json.dumps(res, indent=1))
    print("\n".join(readme_lines(res)))
    print(target_line(res))
