"""Benchmark of the batch and scalar paths against what a user would otherwise write.

Run by ``make bench`` (``python benchmarks/run.py [--rows N] [--repeat R] [--quick]``).
On the same inputs, in one run:

* pose + vertical reactions of N rows: ``rbtools.reactions_batch`` (both backends, all
  threads and one), a hand-vectorised numpy implementation of the same closed forms,
  ``sympy.lambdify(..., "numpy", cse=True)`` of the derivation, and
  ``scipy.optimize.fsolve`` per row on the loop-closure equations (then a 3x3 solve);
* scalar latency of ``solve_pose``, ``static_reactions``, ``min_preload``,
  ``optimise_preload``;
* a 1e5-point feasibility grid (step height x friction x preload);
* ``rbtools.simulate`` per step against a bare ``mj_step`` loop on the same model and
  controls (``benchmarks/simulate.py``);
* ``make derive`` (export, and the C compile) and ``import rbtools`` times.

Every timing is the best (and the median) of several repeats: the machine is shared and
noisy.  Every baseline is checked against ours before it is timed.  Writes
``benchmarks/results.json`` and ``benchmarks/README.md`` from the numbers of the run.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

import rbtools as rb  # noqa: E402
from rbtools.kernels.backends import backend_info, set_backend  # noqa: E402
from rbtools.kernels.compile import CFLAGS, compile_c  # noqa: E402
from rbtools.kernels.runtime import simd_library  # noqa: E402


def timed(fn, repeat: int, number: int = 1) -> dict:
    """Best and median wall time of ``fn`` (s per call) over ``repeat`` runs."""
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            fn()
        ts.append((time.perf_counter() - t) / number)
    return {"best": min(ts), "median": statistics.median(ts), "repeat": repeat}


def machine() -> dict:
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import casadi
    import scipy
    import sympy

    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "casadi": casadi.__version__,
        "sympy": sympy.__version__,
        "scipy": scipy.__version__,
        "load_average_at_start": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
    }


# -- inputs ----------------------------------------------------------------------------------
ROVER = rb.Rover.paper(spring_k=0.3, spring_preload=0.02)


def contacts(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    H = np.zeros((n, 3))
    H[:, 1] = rng.uniform(-0.03, 0.03, n)
    H[:, 2] = rng.uniform(-0.03, 0.03, n)
    A = rng.uniform(-0.3, 0.3, (n, 3))
    return H, A


def shared(rover):
    from rbtools.spring import psi0
    from rbtools.statics import loads

    W_b, W_w, e = loads(rover, "wheels")
    return rover.geometry, (W_b, W_w, e), psi0(rover)


# -- baselines -------------------------------------------------------------------------------
def numpy_closed_forms(rover, H, A):
    """Eqs. 6-7 (upper branch) and the vertical-force statics, written by hand."""
    (L1, L2, L3, L4, r, gam, bet), (W_b, W_w, e), psi0 = shared(rover)
    ca0, ca1, ca2 = np.cos(A[:, 0]), np.cos(A[:, 1]), np.cos(A[:, 2])
    A6, B6 = L1 - L2 * math.cos(gam), -L2 * math.sin(gam)
    C6 = (H[:, 0] - H[:, 1]) + r * (ca0 - ca1)
    t1 = np.arcsin(-C6 / math.hypot(A6, B6)) - math.atan2(B6, A6)
    t2 = t1 + gam
    A7, B7 = L3 - L4 * math.cos(bet), L4 * math.sin(bet)
    C7 = (H[:, 2] - H[:, 1]) + r * (ca2 - ca1) - L2 * np.sin(t2)
    t3 = math.pi - np.arcsin(-C7 / math.hypot(A7, B7)) - math.atan2(B7, A7)
    t4 = t3 - bet
    psi = t1 - t4
    Mk = rover.spring_preload + rover.spring_k * (psi - psi0)
    # x of the centres (A at 0) relative to E; line "centre": forces through the centres
    xE = L1 * np.cos(t1)
    a = -xE
    b = -L2 * np.cos(t2)
    xD = L4 * np.cos(t4)
    c = xD - L3 * np.cos(t3)
    ZC = (c * W_w + xD * W_b - W_b * e - Mk) / c
    S = 3 * W_w + W_b - ZC
    q = (a + b) * W_w + Mk
    ZA = (q - b * S) / (a - b)
    return np.column_stack([t1, t2, t3, t4, psi]), np.column_stack([ZA, S - ZA, ZC])


def numpy_chunked(rover, H, A, chunk: int = 16_384):
    """:func:`numpy_closed_forms` over cache-sized chunks of rows, into outputs allocated
    once (the careful numpy baseline of issue 12)."""
    n = len(H)
    P, Z = np.empty((n, 5)), np.empty((n, 3))
    for s in range(0, n, chunk):
        P[s : s + chunk], Z[s : s + chunk] = numpy_closed_forms(
            rover, H[s : s + chunk], A[s : s + chunk]
        )
    return P, Z


def lambdified(rover):
    """``sympy.lambdify(..., "numpy", cse=True)`` of the derivation; returns the batch
    function and the construction time (s)."""
    import sympy as sp

    from derive import kinematics as K
    from derive import statics as S

    t = time.perf_counter()
    fpose = sp.lambdify(
        [*K.GEOMETRY, *K.HEIGHTS, *K.ALPHAS],
        [K.theta1_upper, K.theta1_upper + K.gamma, K.theta3_upper, K.theta4_upper],
        "numpy",
        cse=True,
    )
    fvert = sp.lambdify(
        [*K.GEOMETRY, S.theta1, S.theta4, *S.ANGLES, S.lam, *S.LOADS, S.M_k],
        S.vertical_reactions(),
        "numpy",
        cse=True,
    )
    build = time.perf_counter() - t
    geom, ld, psi0 = shared(rover)

    def run(H, A):
        h, a = H.T, A.T
        t1, t2, t3, t4 = fpose(*geom, *h, *a)
        psi = t1 - t4
        Mk = rover.spring_preload + rover.spring_k * (psi - psi0)
        Z = fvert(*geom, t1, t4, *a, 0.0, *ld, Mk)
        return np.column_stack([t1, t2, t3, t4, psi]), np.column_stack(np.broadcast_arrays(*Z))

    return run, build


def fsolve_rows(rover, H, A):
    """Per row: ``scipy.optimize.fsolve`` on the loop closure (Eqs. 4-5) from the flat
    pose, then the three vertical-force equilibrium equations by ``numpy.linalg.solve``."""
    from scipy.optimize import fsolve

    (L1, L2, L3, L4, r, gam, bet), (W_b, W_w, e), psi0 = shared(rover)
    fp = rb.flat_pose(rover)
    x0 = np.array([fp.theta1, fp.theta4])
    P, Z = [], []
    for h, al in zip(H, A):
        zA, zB, zC = h + r * np.cos(al)

        def res(x, zA=zA, zB=zB, zC=zC):
            t1, t4 = x
            return [
                zA + L1 * math.sin(t1) - zB - L2 * math.sin(t1 + gam),
                zB + L2 * math.sin(t1 + gam) + L4 * math.sin(t4) - zC - L3 * math.sin(t4 + bet),
            ]

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # slow progress near the root
            t1, t4 = fsolve(res, x0, xtol=1e-13)
        t2, t3 = t1 + gam, t4 + bet
        psi = t1 - t4
        Mk = rover.spring_preload + rover.spring_k * (psi - psi0)
        xE = L1 * math.cos(t1)
        a, b = -xE, -L2 * math.cos(t2)
        xD = L4 * math.cos(t4)
        c = xD - L3 * math.cos(t3)
        M = np.array([[1.0, 1.0, 1.0], [a, b, 0.0], [0.0, 0.0, c]])
        rhs = np.array([3 * W_w + W_b, (a + b) * W_w + Mk, c * W_w + xD * W_b - W_b * e - Mk])
        P.append((t1, t2, t3, t4, psi))
        Z.append(np.linalg.solve(M, rhs))
    return np.array(P), np.array(Z)


#: the baselines write the vertical reactions through the wheel centres (the paper's
#: tables): ours are timed on the same line
LINE = "centre"


def ours(rover, H, A):
    pb = rb.solve_pose_batch(rover, H, A)
    P = np.column_stack([pb.theta1, pb.theta2, pb.theta3, pb.theta4, pb.psi])
    return P, rb.static_reactions_batch(rover, H, A, line=LINE)


# -- parts ----------------------------------------------------------------------------------
def bench_batch(n: int, repeat: int, n_fsolve: int) -> dict:
    H, A = contacts(n)
    P_ref, Z_ref = ours(ROVER, H, A)
    out = {"rows": n, "methods": {}}

    def record(name, fn, rows, check=None, note=""):
        dP = dZ = None  # not checked
        if check is not None:
            P, Z = check
            m = slice(0, len(Z))
            dP = None if P is None else float(np.max(np.abs(P - P_ref[m])))
            dZ = float(np.max(np.abs(Z - Z_ref[m])))
        t = timed(fn, repeat if rows >= 1000 else 1)
        out["methods"][name] = {
            "rows": rows,
            "best_s": t["best"],
            "median_s": t["median"],
            "rows_per_s": rows / t["best"],
            "rows_per_s_median": rows / t["median"],
            "max_dev_angles_rad": dP,
            "max_dev_reactions_N": dZ,
            "note": note,
        }
        best, med = rows / t["best"] / 1e6, rows / t["median"] / 1e6
        print(f"  {name:<44} {best:9.3f} M rows/s (median {med:.3f})")

    saved = os.environ.get("RBTOOLS_NUM_THREADS")
    saved_simd = os.environ.get("RBTOOLS_SIMD")
    for be, simd in (("c", "auto"), ("c", "off"), ("serialized", "auto")):
        os.environ["RBTOOLS_SIMD"] = simd
        try:
            set_backend(be)
        except RuntimeError as exc:
            print(f"  backend {be} unavailable: {exc}")
            continue
        label = be if be != "c" else ("c, vectorised" if simd == "auto" else "c, CasADi C")
        if be == "c" and simd == "auto" and simd_library() is None:
            continue
        for th in (str(os.cpu_count() or 1), "1"):
            os.environ["RBTOOLS_NUM_THREADS"] = th
            record(
                f"rbtools.reactions_batch [{label}, {th} thr]",
                lambda: rb.reactions_batch(ROVER, H, A, line=LINE),
                n,
                check=(None, rb.reactions_batch(ROVER, H, A, line=LINE).vertical),
                note="pose + spring + reactions + masks, one kernel",
            )
        if simd == "off":
            continue
        os.environ["RBTOOLS_NUM_THREADS"] = str(os.cpu_count() or 1)
        record(
            f"solve_pose_batch+static_reac. [{be}]",
            lambda: ours(ROVER, H, A),
            n,
            check=ours(ROVER, H, A),
            note="two calls (pose twice), errors checked",
        )
    for var, value in (("RBTOOLS_NUM_THREADS", saved), ("RBTOOLS_SIMD", saved_simd)):
        if value is None:
            os.environ.pop(var, None)
        else:
            os.environ[var] = value
    set_backend(None)
    record("numpy hand-vectorised", lambda: numpy_closed_forms(ROVER, H, A), n,
           check=numpy_closed_forms(ROVER, H, A), note="1 thread (numpy ufuncs)")  # fmt: skip
    record("numpy hand-vectorised, chunked", lambda: numpy_chunked(ROVER, H, A), n,
           check=numpy_chunked(ROVER, H, A),
           note="1 thread, chunks of 16,384 rows into outputs allocated once")  # fmt: skip
    run, build = lambdified(ROVER)
    out["lambdify_build_s"] = build
    record("sympy.lambdify numpy cse", lambda: run(H, A), n, check=run(H, A),
           note=f"1 thread; construction {build:.2f} s not included")  # fmt: skip
    Hs, As = H[:n_fsolve], A[:n_fsolve]
    record("scipy fsolve per row", lambda: fsolve_rows(ROVER, Hs, As), n_fsolve,
           check=fsolve_rows(ROVER, Hs, As), note=f"{n_fsolve} rows timed")  # fmt: skip
    return out


def bench_scalar(repeat: int) -> dict:
    out = {}
    r = ROVER
    pose = rb.solve_pose(r, (0.0, 0.01, 0.0), (0.0, 0.1, 0.0))

    def lat(name, fn, number):
        fn()
        t = timed(fn, repeat, number)
        out[name] = {"best_us": t["best"] * 1e6, "median_us": t["median"] * 1e6}
        print(f"  {name:<44} {t['best'] * 1e6:9.2f} us (median {t['median'] * 1e6:.2f})")

    for be in ("c", "serialized"):
        try:
            set_backend(be)
        except RuntimeError:
            continue
        h, a = (0.0, 0.01, 0.0), (0.0, 0.1, 0.0)
        lat(f"solve_pose [{be}]", lambda h=h, a=a: rb.solve_pose(r, h, a), 20000)
        lat(f"static_reactions [{be}]", lambda: rb.static_reactions(r, pose), 20000)
    set_backend(None)
    lat("against_step", lambda: rb.against_step(r, "A", (0.0, 1.0, 1.0), 0.6), 2000)
    lat("min_preload", lambda: rb.min_preload(r, 0.6), 2000)
    lat(
        "optimise_preload (warm)",
        lambda: rb.optimise_preload(r, 0.6, allow_infeasible=True),
        50,
    )
    return out


def bench_grid(repeat: int) -> dict:
    """Feasibility of starting the climb (first wheel against the step) over step height
    x friction x preload: feasible where the preload is at least ``min_preload``."""
    heights = np.linspace(0.005, 0.06, 50)
    frictions = np.linspace(0.3, 1.0, 50)
    preloads = np.linspace(0.0, 0.1, 40)
    r = rb.Rover.paper()
    impl = "rbtools.min_preload_batch over (height, friction)"

    def run():
        Hh, Ff = np.meshgrid(heights, frictions, indexing="ij")
        pb = rb.min_preload_batch(r, Ff.ravel(), step_height=Hh.ravel(), on_invalid="mask")
        need = np.where(pb.valid, pb.preload, math.inf).reshape(Hh.shape)
        return preloads[None, None, :] >= need[:, :, None]

    feas = run()
    t = timed(run, repeat)
    pts = feas.size
    print(f"  grid {pts} points ({impl}): {t['best']:.3f} s (median {t['median']:.3f})")
    out = {
        "points": int(pts),
        "shape": list(feas.shape),
        "feasible_fraction": float(feas.mean()),
        "best_s": t["best"],
        "median_s": t["median"],
        "implementation": impl,
    }
    # every grid point through the generated step kernel: wheel A against the face, B
    # and C driving 1 N each (all margins, every row)
    Hh, Ff, Pp = (a.ravel() for a in np.meshgrid(heights, frictions, preloads, indexing="ij"))

    def run_step():
        sb = rb.against_step_batch(r, "A", (0.0, 1.0, 1.0), Ff, "body", Hh, preload=Pp)
        return sb.feasible

    fs = run_step()
    ts = timed(run_step, repeat)
    print(f"  grid {fs.size} points (against_step_batch): {ts['best']:.3f} s")
    out["against_step_batch"] = {
        "points": int(fs.size),
        "feasible_fraction": float(fs.mean()),
        "best_s": ts["best"],
        "median_s": ts["median"],
        "drive": [0.0, 1.0, 1.0],
    }
    return out


def bench_engine(repeat: int, n: int = 100_000) -> dict:
    """Issue 9: the step-phase engine over ``n`` distinct rows (step height and friction
    drawn at random, no broadcast), ``min_preload_batch`` against ``against_step_batch``
    on the same rows, and scalar ``min_preload`` at a step height it has not seen
    against the cached call."""
    from rbtools.step.preload import min_preload_batch

    rng = np.random.default_rng(9)
    r = rb.Rover.paper()
    H = rng.uniform(0.005, 0.09, n)
    f = rng.uniform(0.3, 1.0, n)
    out = {"rows": n}

    def rec(name, fn):
        fn()
        t = timed(fn, repeat)
        out[name] = {"best_s": t["best"], "median_s": t["median"]}
        print(f"  {name:<44} {t['best']:9.3f} s (median {t['median']:.3f})")

    rec("against_step_batch", lambda: rb.against_step_batch(
        r, "A", (0.0, 1.0, 1.0), f, "body", H, on_invalid="mask"))  # fmt: skip
    for rule in ("grip_limit", "best"):
        kw = {"step_height": H, "mass_model": "body", "drive_rule": rule, "on_invalid": "mask"}
        rec(f"min_preload_batch [{rule}]", lambda kw=kw: min_preload_batch(r, f, **kw))
    base = out["against_step_batch"]["best_s"]
    for rule in ("grip_limit", "best"):
        out[f"min_preload_batch [{rule}]"]["vs_against_step"] = (
            out[f"min_preload_batch [{rule}]"]["best_s"] / base
        )
    # scalar: the same height every call (cached step phase) against a new height each call
    number = 3000
    fresh = iter(rng.uniform(0.034, 0.09, number * (repeat + 1)))
    cached = timed(lambda: rb.min_preload(r, 0.6, mass_model="body"), repeat, number)
    unseen = timed(
        lambda: rb.min_preload(r, 0.6, mass_model="body", step_height=float(next(fresh))),
        repeat, number,
    )  # fmt: skip
    out["scalar_cached_us"] = cached["best"] * 1e6
    out["scalar_unseen_us"] = unseen["best"] * 1e6
    out["scalar_ratio"] = unseen["best"] / cached["best"]
    print(f"  scalar min_preload cached {cached['best'] * 1e6:.1f} us, unseen height "
          f"{unseen['best'] * 1e6:.1f} us ({out['scalar_ratio']:.2f}x)")  # fmt: skip
    return out


def bench_step_contact(repeat: int, n: int = 1_000_000) -> dict:
    """Issue 12: ``against_step_batch`` over ``n`` distinct rows (step height and friction
    drawn at random, as :func:`bench_engine`) on 1 thread and on all, against the
    machine's limits for the same call measured here: the kernel alone (its outputs
    already in memory, and on cache-resident rows) and the memory floor (writing the
    call's output columns into fresh memory, nothing computed); and ``min_preload_batch``
    over the same rows."""
    from rbtools.kernels.artifacts import function, manifest
    from rbtools.statics import loads
    from rbtools.step.preload import min_preload_batch

    rng = np.random.default_rng(12)
    r = rb.Rover.paper()
    H = rng.uniform(0.005, 0.09, n)
    f = rng.uniform(0.3, 1.0, n)
    F = (0.0, 1.0, 1.0)
    out = {"rows": n, "threads_all": os.cpu_count() or 1}

    def rec(key, fn, rows=n, rep=repeat):
        fn()
        t = timed(fn, rep)
        out[key] = {"best_s": t["best"], "median_s": t["median"], "rows_per_s": rows / t["best"]}
        print(f"  {key:<44} {rows / t['best'] / 1e6:9.2f} M rows/s (best {t['best'] * 1e3:.1f} "
              f"ms, median {t['median'] * 1e3:.1f})")  # fmt: skip

    for th in (1, out["threads_all"]):
        rec(f"against_step_batch [{th} thr]", lambda th=th: rb.against_step_batch(
            r, "A", F, f, "body", H, on_invalid="mask", threads=th))  # fmt: skip
    b = rb.against_step_batch(r, "A", F, f, "body", H, on_invalid="mask")
    out["valid_fraction"] = float(b.valid.mean())
    out["feasible_fraction"] = float(b.feasible.mean())
    # the limits: the generated kernel on columns, outputs allocated beforehand
    name = "step_contact_A_bogie_forward"
    lib = simd_library()
    if lib is not None:
        fk = function(name)
        meta = manifest()["functions"][name]
        sh_in = {"geom": np.array(r.geometry), "loads": np.array(loads(r, "body", None)),
                 "spring": np.array([r.spring_k, float(r.spring_one_sided)]),
                 "cohesion": np.zeros(1)}  # fmt: skip
        fc = function(meta["consts"])
        sh_in["c"] = np.ravel(np.array(fc(**{k: sh_in[k] for k in fc.name_in()})["c"]))
        shared = np.concatenate([sh_in[k] for k in fk.name_in() if k not in meta["row_inputs"]])
        cols = [H.copy(), np.zeros(n), *(np.full(n, v) for v in F), f.copy()]
        n_out = sum(fk.nnz_out(i) for i in range(fk.n_out()))
        outs = list(np.ones((n_out, n)))
        run = lib.bind(name, shared, cols, outs)
        rec("kernel alone, outputs in memory [1 thr]", lambda: run(0, n))
        m = 8192
        small = lib.bind(name, shared, [c[:m].copy() for c in cols], list(np.ones((n_out, m))))
        reps = 200
        rec("kernel alone, cache-resident rows [1 thr]",
            lambda: [small(0, m) for _ in range(reps)], rows=m * reps)  # fmt: skip
        out["output_columns"] = n_out
        rec(f"memory floor: {n_out} fresh output columns [1 thr]",
            lambda: np.empty((n_out, n)).fill(1.0))  # fmt: skip
    th = out["threads_all"]
    rec(f"min_preload_batch [grip_limit, {th} thr]", lambda: min_preload_batch(
        r, f, step_height=H, mass_model="body", drive_rule="grip_limit", on_invalid="mask",
        threads=th), rep=max(2, repeat // 3))  # fmt: skip
    out["min_preload_vs_against_step"] = (
        out[f"min_preload_batch [grip_limit, {th} thr]"]["best_s"]
        / out[f"against_step_batch [{th} thr]"]["best_s"]
    )
    print(f"  min_preload_batch / against_step_batch: {out['min_preload_vs_against_step']:.1f}x")
    return out


#: the vector-math peak probe: one loop per function over columns, after the vectorised
#: kernels' own prelude (their vector declarations of the math functions) and compiled
#: like them (rbtools/kernels/simd.py CFLAGS, glibc's libmvec)
_PEAK_C = """
#define LOOP(NAME, F) void NAME(long n, const double *x, double *y) { \
    _Pragma("omp simd") for (long i = 0; i < n; ++i) y[i] = F(x[i]); }
LOOP(peak_cos, cos)
LOOP(peak_sin, sin)
LOOP(peak_asin, asin)
"""


def _kernels_simd() -> str:
    from rbtools._resources import data_dir

    return (data_dir("generated") / "kernels_simd.c").read_text()


def _kernel_calls(name: str) -> dict:
    """Transcendental calls per row of the generated vectorised kernel ``name``, counted
    in ``generated/kernels_simd.c``."""
    import re

    src = _kernels_simd()
    start = src.index(f"void {name}_soa(")
    end = src.find("\nvoid ", start + 1)
    body = src[start : end if end > 0 else len(src)]
    calls = re.findall(r"\b(cos|sin|tan|asin|acos|atan|atan2|exp|log|pow|sqrt)\(", body)
    return {f: calls.count(f) for f in sorted(set(calls))}


def bench_pose_limit(repeat: int, n: int = 1_000_000) -> dict:
    """Issue 12: the machine's limit for pose + reactions (the user's one call,
    ``reactions_batch``, line ``LINE``) on one core, measured in this run: the peak
    rate of the vector cos, sin and asin it calls (compiled like the kernels, on
    cache-resident columns) times the calls per row of its kernel, the memory floor of
    its output columns (written into fresh memory, nothing computed), the kernel alone on
    its columns (outputs in memory), and the call itself on 1 thread."""
    import ctypes
    import subprocess
    import tempfile

    from rbtools.kernels import simd as vk
    from rbtools.kernels.artifacts import function, manifest

    name = f"reactions_rows_{LINE}"
    out = {"rows": n, "kernel": name, "calls_per_row": _kernel_calls(name)}

    def rec(key, fn, rows, rep=repeat):
        fn()
        t = timed(fn, rep)
        out[key] = {"best_s": t["best"], "median_s": t["median"], "rows_per_s": rows / t["best"]}
        print(f"  {key:<48} {rows / t['best'] / 1e6:9.2f} M/s (median "
              f"{rows / t['median'] / 1e6:.2f})")  # fmt: skip

    # the peak of each function: cache-resident columns, many passes
    with tempfile.TemporaryDirectory() as tmp:
        src, lib = Path(tmp) / "peak.c", Path(tmp) / "peak.so"
        kernels = _kernels_simd()
        src.write_text(kernels[: kernels.index("\nvoid ")] + _PEAK_C)
        cc = os.environ.get("CC", "gcc")
        res = subprocess.run([cc, *vk.CFLAGS, str(src), "-o", str(lib), *vk.LIBS],
                             capture_output=True, text=True)  # fmt: skip
        if res.returncode != 0:
            print(f"  vector-math probe not compiled: {res.stderr.strip()[-300:]}")
            return out
        dll = ctypes.CDLL(str(lib))
        m, reps = 4096, 2000
        x = np.random.default_rng(3).uniform(-0.9, 0.9, m)
        y = np.empty(m)
        px, py = x.ctypes.data_as(ctypes.c_void_p), y.ctypes.data_as(ctypes.c_void_p)
        peak = {}
        for f in ("cos", "sin", "asin"):
            fn = getattr(dll, f"peak_{f}")
            fn.argtypes = (ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p)
            rec(f"vector {f}, cache-resident [1 thr]",
                lambda fn=fn: [fn(m, px, py) for _ in range(reps)], m * reps)  # fmt: skip
            peak[f] = out[f"vector {f}, cache-resident [1 thr]"]["rows_per_s"]
    per_row = sum(k / peak[f] for f, k in out["calls_per_row"].items() if f in peak)
    others = sorted(set(out["calls_per_row"]) - set(peak))
    out["transcendental_limit_rows_per_s"] = 1.0 / per_row if per_row else math.inf
    out["calls_not_probed"] = others
    H, A = contacts(n)
    fk = function(name)
    n_out = sum(fk.nnz_out(i) for i in range(fk.n_out()))
    out["output_columns"] = n_out
    rec(f"memory floor: {n_out} fresh output columns [1 thr]",
        lambda: np.empty((n_out, n)).fill(1.0), n)  # fmt: skip
    lib = simd_library()
    if lib is not None:
        meta = manifest()["functions"][name]
        consts = function(meta["consts"])
        g, wl, p0 = shared(ROVER)
        sh = {"geom": np.array(g), "loads": np.array(wl),
              "spring": np.array([ROVER.spring_preload, ROVER.spring_k, 0.0])}  # fmt: skip
        sh = {k: v for k, v in sh.items() if k in consts.name_in()}
        c = np.ravel(np.array(consts(**sh)["c"]))
        shared_in = np.concatenate(
            [c] + [np.ravel(sh[k]) for k in fk.name_in() if k in sh and k != "c"]
        )
        cols = [np.ascontiguousarray(H[:, i]) for i in range(3)]
        cols += [np.ascontiguousarray(A[:, i]) for i in range(3)]
        outs = list(np.ones((n_out, n)))
        try:
            run = lib.bind(name, shared_in, cols, outs)
        except Exception as exc:  # the probe is a measurement: report, do not stop the run
            print(f"  kernel alone not bound: {exc}")
        else:
            rec("kernel alone, outputs in memory [1 thr]", lambda: run(0, n), n)
    saved = os.environ.get("RBTOOLS_NUM_THREADS")
    os.environ["RBTOOLS_NUM_THREADS"] = "1"
    try:
        rec("reactions_batch [1 thr]", lambda: rb.reactions_batch(ROVER, H, A, line=LINE), n)
    finally:
        if saved is None:
            os.environ.pop("RBTOOLS_NUM_THREADS", None)
        else:
            os.environ["RBTOOLS_NUM_THREADS"] = saved
    floor = out[f"memory floor: {n_out} fresh output columns [1 thr]"]["rows_per_s"]
    # the limit: the transcendentals and the output stores, each at its measured peak
    out["limit_rows_per_s"] = 1.0 / (1.0 / out["transcendental_limit_rows_per_s"] + 1.0 / floor)
    out["distance_to_limit"] = out["limit_rows_per_s"] / out["reactions_batch [1 thr]"][
        "rows_per_s"]  # fmt: skip
    print(f"  limit {out['limit_rows_per_s'] / 1e6:.1f} M rows/s per core; reactions_batch "
          f"{out['distance_to_limit']:.2f}x below it")  # fmt: skip
    return out


def bench_import_paired(repeat: int) -> dict:
    """``import rbtools`` against ``import casadi`` as whole processes, in turn (A B A B
    ...), wall time of each process; the ratio pair by pair.  Also ``import rbtools``
    and a first call (``solve_pose`` of the paper's rover: NumPy, CasADi and the backend
    checks loaded on first use) against ``import casadi``."""
    py = sys.executable
    cmds = {
        "import rbtools": "import rbtools",
        "import casadi": "import casadi",
        "import rbtools + first solve_pose": (
            "import rbtools as rb; rb.solve_pose(rb.Rover.paper(), (0.0, 0.0, 0.0))"
        ),
    }

    def wall(code):
        t = time.perf_counter()
        subprocess.run([py, "-c", code], cwd=ROOT, check=True, capture_output=True)
        return time.perf_counter() - t

    for code in cmds.values():  # warm-up: caches, compiled bytecode
        wall(code)
    times = {k: [] for k in cmds}
    for _ in range(max(9, repeat)):
        for k, code in cmds.items():
            times[k].append(wall(code))
    base = times["import casadi"]
    out = {}
    for k, ts in times.items():
        out[k] = {
            "median_s": statistics.median(ts),
            "best_s": min(ts),
            "ratio_vs_casadi_median": statistics.median([a / b for a, b in zip(ts, base)]),
        }
        print(f"  {k:<36} {statistics.median(ts) * 1e3:6.0f} ms median "
              f"({out[k]['ratio_vs_casadi_median']:.2f}x import casadi, paired)")  # fmt: skip
    out["runs"] = len(base)
    return out


def bench_derive_and_import(repeat: int) -> dict:
    py = sys.executable
    ts = []
    with tempfile.TemporaryDirectory() as d:
        for _ in range(max(1, repeat // 2)):
            t = time.perf_counter()
            subprocess.run(
                [py, "-m", "derive.export", "--out", d, "--no-compile"],
                cwd=ROOT,
                check=True,
                capture_output=True,
            )
            ts.append(time.perf_counter() - t)
        cts = []
        for i in range(max(1, repeat // 2)):
            cache = Path(d) / f"cache{i}"
            t = time.perf_counter()
            compile_c(cache=cache)
            cts.append(time.perf_counter() - t)
    code = "import time; t = time.perf_counter(); import rbtools; print(time.perf_counter() - t)"
    its = []
    for _ in range(max(5, repeat)):
        res = subprocess.run([py, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True)
        its.append(float(res.stdout.strip()))
    chk = "import sys, rbtools; rbtools.solve_pose_batch; print('sympy' in sys.modules)"
    sym = subprocess.run([py, "-c", chk], cwd=ROOT, check=True, capture_output=True, text=True)
    out = {
        "derive_export_s": {"best": min(ts), "median": statistics.median(ts)},
        "c_compile_s": {"best": min(cts), "median": statistics.median(cts)},
        "import_s": {"best": min(its), "median": statistics.median(its)},
        "import_pulls_sympy": sym.stdout.strip() == "True",
    }
    print(
        f"  derive export {min(ts):.2f} s, C compile {min(cts):.2f} s, "
        f"import rbtools {min(its) * 1e3:.0f} ms (median {statistics.median(its) * 1e3:.0f})"
    )
    return out


# -- report ---------------------------------------------------------------------------------------
def _dev(x) -> str:
    return "-" if x is None else f"{x:.1e}"


def readme(res: dict) -> str:
    m = res["machine"]
    b = res["batch"]["methods"]
    best_ours = max(
        (v for k, v in b.items() if k.startswith("rbtools.")), key=lambda v: v["rows_per_s"]
    )
    name_ours = next(k for k, v in b.items() if v is best_ours)
    np_rate = b["numpy hand-vectorised"]["rows_per_s"]
    fs_rate = b["scipy fsolve per row"]["rows_per_s"]
    lines = [
        "# Benchmarks",
        "",
        "Written by `benchmarks/run.py` (`make bench`) from the run recorded in",
        "`results.json`; do not edit by hand.  Times are best-of-n (medians in brackets)",
        "on a shared, noisy machine.",
        "",
        f"Machine: {m['cpu']}, {m['cores']} cores, {m['platform']}; Python {m['python']},",
        f"numpy {m['numpy']}, casadi {m['casadi']}, sympy {m['sympy']}, scipy {m['scipy']};",
        f"load average at start {m['load_average_at_start']}.  Run {res['date']}.",
        f"Default backend: `{res['backend']['name']}` ({res['backend']['reason']}).",
        "",
        f"## Pose + vertical reactions, {res['batch']['rows']:,} rows",
        "",
        "Deviations are from `solve_pose_batch` / `static_reactions_batch` on the default "
        "backend (- : not compared).",
        "",
        "| method | M rows/s best | (median) | vs fsolve | vs best ours | max dev angles (rad) | max dev Z (N) | note |",  # noqa: E501
        "|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    for k, v in b.items():
        lines.append(
            f"| {k} | {v['rows_per_s'] / 1e6:.3f} | ({v['rows_per_s_median'] / 1e6:.3f}) | "
            f"{v['rows_per_s'] / fs_rate:,.0f}x | "
            f"{v['rows_per_s'] / best_ours['rows_per_s']:.3f} | "
            f"{_dev(v['max_dev_angles_rad'])} | {_dev(v['max_dev_reactions_N'])} | {v['note']} |"
        )
    lines += [
        "",
        f"Best of ours: {name_ours}, {best_ours['rows_per_s'] / 1e6:.2f} M rows/s = "
        f"{best_ours['rows_per_s'] / fs_rate:,.0f}x fsolve, "
        f"{best_ours['rows_per_s'] / np_rate:.2f}x hand-vectorised numpy.",
        "",
        *(
            [
                f"One batch of {res['batch_big']['rows']:,} rows (`reactions_batch`, default "
                f"backend and threads): {res['batch_big']['rows_per_s'] / 1e6:.2f} M rows/s "
                f"({res['batch_big']['best_s']:.2f} s best of 3).",
                "",
            ]
            if "batch_big" in res
            else []
        ),
        "Backend choice (`rbtools.backend()`): per thread, the C backend's vectorised "
        "kernels ran "
        + (
            f"{b['rbtools.reactions_batch [c, vectorised, 1 thr]']['rows_per_s'] / b['rbtools.reactions_batch [c, CasADi C, 1 thr]']['rows_per_s']:.1f}x"  # noqa: E501
            if "rbtools.reactions_batch [c, vectorised, 1 thr]" in b
            and "rbtools.reactions_batch [c, CasADi C, 1 thr]" in b
            else "(not measured)"
        )
        + " CasADi's own C (one row per call, `RBTOOLS_SIMD=off`) and "
        + (
            f"{b['rbtools.reactions_batch [c, CasADi C, 1 thr]']['rows_per_s'] / b['rbtools.reactions_batch [serialized, 1 thr]']['rows_per_s']:.1f}x"  # noqa: E501
            if "rbtools.reactions_batch [c, CasADi C, 1 thr]" in b
            and "rbtools.reactions_batch [serialized, 1 thr]" in b
            else "(not measured)"
        )
        + " is CasADi's C against the serialized functions, so `auto` uses the vectorised "
        "kernels whenever they build and pass their check; the scalar calls cost about the "
        "same on every backend (Python-bound).",
        "",
        "## Scalar latency",
        "",
        "| call | best (us) | median (us) |",
        "|---|---:|---:|",
    ]
    for k, v in res["scalar"].items():
        lines.append(f"| {k} | {v['best_us']:.2f} | {v['median_us']:.2f} |")
    gr = res.get("grid")
    lines += ["", "## Feasibility grid", ""]
    if gr:
        lines.append(
            f"{gr['points']:,} points (step height x friction x preload, shape {gr['shape']}; "
            f"{gr['implementation']}): {gr['best_s']:.3f} s best ({gr['median_s']:.3f} s "
            f"median); feasible fraction {gr['feasible_fraction']:.3f}."
        )
    else:
        lines.append("(rbtools.min_preload not available)")
    if gr and "against_step_batch" in gr:
        a = gr["against_step_batch"]
        lines += [
            "",
            f"The same {a['points']:,} points through `rbtools.against_step_batch` (wheel A "
            f"against the face, drives {a['drive']} N, every margin of every point): "
            f"{a['best_s']:.3f} s best ({a['median_s']:.3f} s median); feasible fraction "
            f"{a['feasible_fraction']:.3f}.",
        ]
    e = res.get("engine")
    if e:
        lines += [
            "",
            f"## Step-phase engine, {e['rows']:,} distinct rows (issue 9)",
            "",
            "Step heights uniform in [5, 90] mm and frictions in [0.3, 1.0], one per row (no "
            "broadcast); paper rover, whole weight at D.",
            "",
            "| call | best (s) | (median) | vs against_step_batch |",
            "|---|---:|---:|---:|",
        ]
        for k in ("against_step_batch", "min_preload_batch [grip_limit]",
                  "min_preload_batch [best]"):  # fmt: skip
            v = e[k]
            ratio = f"{v['vs_against_step']:.1f}x" if "vs_against_step" in v else "1"
            lines.append(f"| {k} | {v['best_s']:.3f} | ({v['median_s']:.3f}) | {ratio} |")
        lines += [
            "",
            f"Scalar `min_preload`: {e['scalar_cached_us']:.1f} us at the cached step height, "
            f"{e['scalar_unseen_us']:.1f} us at a height it has not seen "
            f"({e['scalar_ratio']:.2f}x).",
        ]
    sc12 = res.get("step_contact")
    if sc12:
        th = sc12["threads_all"]
        one, allt = sc12["against_step_batch [1 thr]"], sc12[f"against_step_batch [{th} thr]"]
        lines += [
            "",
            f"## against_step_batch in one pass, {sc12['rows']:,} distinct rows (issue 12)",
            "",
            "Wheel A against the face, drives (0, 1, 1) N, step heights uniform in [5, 90] mm "
            "and frictions in [0.3, 1.0], one per row; paper rover, whole weight at D "
            f"(valid {sc12['valid_fraction']:.3f}, feasible {sc12['feasible_fraction']:.3f}). "
            "One pass of the generated `step_contact_A_bogie_forward` (pose, spring, "
            "forces, face forces, grip margins); around it only the input checks and "
            "views of the kernel's output columns.",
            "",
            "| what | M rows/s best | best (ms) | (median) |",
            "|---|---:|---:|---:|",
        ]
        keys = [k for k in sc12 if isinstance(sc12[k], dict)]
        for k in keys:
            v = sc12[k]
            lines.append(f"| {k} | {v['rows_per_s'] / 1e6:.2f} | {v['best_s'] * 1e3:.1f} | "
                         f"({v['median_s'] * 1e3:.1f}) |")  # fmt: skip
        lim = [sc12[k]["rows_per_s"] for k in keys if k.startswith(("kernel alone, outputs",
                                                                      "memory floor"))]  # fmt: skip
        if lim:
            lines += [
                "",
                f"Per core, against_step_batch runs at {one['rows_per_s'] / 1e6:.1f} M rows/s; "
                f"the machine's limit for the same work measured here is about "
                f"{min(lim) / 1e6:.1f} M rows/s (the slower of the kernel alone on its "
                f"columns and the memory floor of its {sc12.get('output_columns', '?')} "
                f"output columns): {min(lim) / one['rows_per_s']:.2f}x away.  On all "
                f"{th} threads: {allt['rows_per_s'] / 1e6:.1f} M rows/s.  "
                f"`min_preload_batch` (grip_limit, {th} threads) over the same rows takes "
                f"{sc12['min_preload_vs_against_step']:.1f}x as long as against_step_batch "
                f"({th} threads): one pass of the generated min_preload_grip_limit_A_"
                "bogie_forward, min_preload_zero_A_bogie_forward on the rows it fails, and "
                "the result's columns (a failed row's message is built when asked for).",
            ]
    pl = res.get("pose_limit")
    if pl and "limit_rows_per_s" in pl:
        call = pl["reactions_batch [1 thr]"]["rows_per_s"]
        tl = pl["transcendental_limit_rows_per_s"]
        floor = pl[f"memory floor: {pl['output_columns']} fresh output columns [1 thr]"]
        floor = floor["rows_per_s"]
        calls = ", ".join(f"{k} {f}" for f, k in pl["calls_per_row"].items())
        lines += [
            "",
            f"## Pose + reactions against the machine's limit, {pl['rows']:,} rows, 1 core "
            "(issue 12)",
            "",
            f"`reactions_batch` (line {LINE!r}) runs the generated `{pl['kernel']}`: "
            f"{calls} per row (counted in `generated/kernels_simd.c`).  The vector math "
            "functions' peak is measured here on cache-resident columns, compiled like the "
            "kernels; the memory floor writes the call's "
            f"{pl['output_columns']} output columns into fresh memory.",
            "",
            "| what | M per s best | (median) |",
            "|---|---:|---:|",
        ]
        for k, v in pl.items():
            if isinstance(v, dict) and "rows_per_s" in v:
                med = v["rows_per_s"] * v["best_s"] / v["median_s"]
                lines.append(f"| {k} | {v['rows_per_s'] / 1e6:.2f} | ({med / 1e6:.2f}) |")
        lines += [
            "",
            f"Limits per core: the transcendentals alone {tl / 1e6:.1f} M rows/s, the output "
            f"stores alone {floor / 1e6:.1f} M rows/s; both in sequence (no overlap) "
            f"{pl['limit_rows_per_s'] / 1e6:.1f} M rows/s, perfectly overlapped "
            f"{min(tl, floor) / 1e6:.1f} M rows/s.  `reactions_batch` on 1 thread: "
            f"{call / 1e6:.1f} M rows/s, {pl['limit_rows_per_s'] / call:.2f}x below the first "
            f"and {min(tl, floor) / call:.2f}x below the second.",
        ]
    ip = res.get("import_paired")
    if ip:
        lines += [
            "",
            f"## Import, whole processes (issue 12), {ip['runs']} paired runs",
            "",
            "| process | median (ms) | best (ms) | vs `import casadi` (median of pairs) |",
            "|---|---:|---:|---:|",
        ]
        for k in ("import rbtools", "import casadi", "import rbtools + first solve_pose"):
            v = ip[k]
            lines.append(f"| `{k}` | {v['median_s'] * 1e3:.0f} | {v['best_s'] * 1e3:.0f} | "
                         f"{v['ratio_vs_casadi_median']:.2f}x |")  # fmt: skip
        lines += [
            "",
            "`import rbtools` binds its names on first use (PEP 562); the first call then "
            "loads NumPy, CasADi and the generated functions (last row).",
        ]
    if res.get("simulate"):
        from simulate import readme_lines  # benchmarks/simulate.py

        lines += readme_lines(res["simulate"])
    d = res["derive_import"]
    lines += [
        "",
        "## Build and import",
        "",
        f"- `make derive` export (SymPy -> CasADi -> files): {d['derive_export_s']['best']:.2f} s "
        f"best ({d['derive_export_s']['median']:.2f} s median)",
        f"- compiling `generated/kernels.c` (gcc {' '.join(CFLAGS)}): "
        f"{d['c_compile_s']['best']:.2f} s best",
        f"- `import rbtools`: {d['import_s']['best'] * 1e3:.0f} ms best "
        f"({d['import_s']['median'] * 1e3:.0f} ms median); imports sympy: "
        f"{d['import_pulls_sympy']}",
        "",
        "## Targets (issue 5)",
        "",
    ]
    sc = res["scalar"]
    checks = [
        ("pose + reactions >= 5 M rows/s", best_ours["rows_per_s"] >= 5e6),
        (">= 500x fsolve", best_ours["rows_per_s"] / fs_rate >= 500),
        ("no slower than the best numpy baseline",
         best_ours["rows_per_s"] >= max(np_rate, b["sympy.lambdify numpy cse"]["rows_per_s"])),
        ("scalar min_preload < 20 us", "min_preload" in sc and sc["min_preload"]["best_us"] < 20),
        ("optimise_preload < 1 ms warm", "optimise_preload (warm)" in sc
         and sc["optimise_preload (warm)"]["best_us"] < 1000),
        ("1e5 grid < 1 s", bool(gr) and gr["best_s"] < 1.0),
        ("1e5 grid through against_step_batch < 1 s",
         bool(gr) and "against_step_batch" in gr and gr["against_step_batch"]["best_s"] < 1.0),
        ("import < 0.3 s", d["import_s"]["best"] < 0.3),
    ]  # fmt: skip
    for name, ok in checks:
        lines.append(f"- {'met' if ok else 'NOT met'}: {name}")
    if e:
        lines += ["", "## Targets (issue 9)", ""]
        r9 = e["min_preload_batch [grip_limit]"]["vs_against_step"]
        for name, ok in (
            (f"min_preload_batch <= 20x against_step_batch on the same rows ({r9:.1f}x)",
             r9 <= 20),
            (f"scalar min_preload at an unseen height <= 3x the cached call "
             f"({e['scalar_ratio']:.2f}x)", e["scalar_ratio"] <= 3),
        ):  # fmt: skip
            lines.append(f"- {'met' if ok else 'NOT met'}: {name}")
    t12 = []
    if res.get("simulate"):
        from simulate import target_line

        t12.append(target_line(res["simulate"]))
    if sc12:
        v = sc12["against_step_batch [1 thr]"]["rows_per_s"]
        t12.append((f"against_step_batch >= 20 M rows/s per core ({v / 1e6:.1f})", v >= 20e6))
        q = sc12["min_preload_vs_against_step"]
        t12.append((f"min_preload_batch over {sc12['rows']:,} distinct rows within 10x of "
                    f"against_step_batch ({q:.1f}x)", q <= 10))  # fmt: skip
    if b.get("numpy hand-vectorised, chunked"):
        ours1 = b.get("rbtools.reactions_batch [c, vectorised, 1 thr]", best_ours)["rows_per_s"]
        q = ours1 / b["numpy hand-vectorised, chunked"]["rows_per_s"]
        t12.append((f"pose + reactions (reactions_batch, 1 thread) >= 3x a careful chunked "
                    f"numpy of the same math on 1 thread ({q:.2f}x)", q >= 3))  # fmt: skip
    if pl and "limit_rows_per_s" in pl:
        q = pl["limit_rows_per_s"] / pl["reactions_batch [1 thr]"]["rows_per_s"]
        t12.append((f"pose + reactions within 3x of the measured limit per core ({q:.2f}x "
                    "below the no-overlap limit)", q <= 3))  # fmt: skip
    if ip:
        q = ip["import rbtools"]["ratio_vs_casadi_median"]
        t12.append((f"import rbtools <= 1.3x import casadi, whole processes, paired ({q:.2f}x)",
                    q <= 1.3))  # fmt: skip
    if t12:
        lines += ["", "## Targets (issue 12)", ""]
        lines += [f"- {'met' if ok else 'NOT met'}: {name}" for name, ok in t12]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--fsolve-rows", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--big-rows", type=int, default=10_000_000, help="one large batch (0: skip)")
    ap.add_argument("--quick", action="store_true", help="1e5 rows, 3 repeats, no files")
    ap.add_argument(
        "--readme-only", action="store_true", help="rewrite README.md from results.json"
    )
    ap.add_argument("--simulate-only", action="store_true",
                    help="run bench_simulate only, into the recorded results.json")  # fmt: skip
    args = ap.parse_args(argv)
    if args.simulate_only:
        from simulate import bench_simulate

        res = json.loads((HERE / "results.json").read_text())
        res["simulate"] = bench_simulate(args.repeat)
        (HERE / "results.json").write_text(json.dumps(res, indent=2) + "\n")
        (HERE / "README.md").write_text(readme(res))
        return 0
    if args.readme_only:
        (HERE / "README.md").write_text(readme(json.loads((HERE / "results.json").read_text())))
        return 0
    if args.quick:
        args.rows, args.repeat, args.fsolve_rows, args.big_rows = 100_000, 3, 300, 0
    info = backend_info()
    res = {
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": machine(),
        "backend": {"name": info.name, "reason": info.reason},
    }
    print(f"backend: {info.name} ({info.reason}); {res['machine']['cpu']}")
    print("batch:")
    res["batch"] = bench_batch(args.rows, args.repeat, args.fsolve_rows)
    if args.big_rows:
        H, A = contacts(args.big_rows, seed=1)
        rb.reactions_batch(ROVER, H[:10000], A[:10000])
        t = timed(lambda: rb.reactions_batch(ROVER, H, A, line=LINE), 3)
        res["batch_big"] = {
            "rows": args.big_rows,
            "best_s": t["best"],
            "median_s": t["median"],
            "rows_per_s": args.big_rows / t["best"],
        }
        print(f"  reactions_batch, {args.big_rows:,} rows: {args.big_rows / t['best'] / 1e6:.2f} "
              f"M rows/s ({t['best']:.2f} s)")  # fmt: skip
        del H, A
    print("scalar:")
    res["scalar"] = bench_scalar(args.repeat)
    print("grid:")
    res["grid"] = bench_grid(args.repeat)
    print("engine:")
    res["engine"] = bench_engine(args.repeat, 10_000 if args.quick else 100_000)
    print("step contact (issue 12):")
    res["step_contact"] = bench_step_contact(args.repeat, 100_000 if args.quick else 1_000_000)
    print("pose + reactions against the machine's limit (issue 12):")
    res["pose_limit"] = bench_pose_limit(args.repeat, 100_000 if args.quick else 1_000_000)
    print("import, whole processes:")
    res["import_paired"] = bench_import_paired(args.repeat)
    print("simulate:")
    from simulate import bench_simulate  # benchmarks/simulate.py

    res["simulate"] = bench_simulate(args.repeat)
    print("derive / import:")
    res["derive_import"] = bench_derive_and_import(args.repeat)
    text = readme(res)
    print(text)
    if not args.quick:
        (HERE / "results.json").write_text(json.dumps(res, indent=2) + "\n")
        (HERE / "README.md").write_text(text)
        print(f"wrote {HERE / 'results.json'} and {HERE / 'README.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
