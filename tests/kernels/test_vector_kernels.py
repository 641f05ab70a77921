"""The vectorised row kernels (derive/simd.py -> generated/kernels_simd.c,
rbtools.kernels.simd; issue 12 item 1): the same numbers as the serialized functions,
used only after that check, and never a damaged or wrong library."""

import os
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import rbtools as rb
import rbtools.kernels.compile as kcompile
from rbtools.kernels import artifacts, backends, runtime
from rbtools.kernels import simd as vector_kernels

pytestmark = pytest.mark.skipif(kcompile.find_compiler() is None, reason="no C compiler")


def _rows(n, seed):
    rng = np.random.default_rng(seed)
    H = rng.uniform(0.0, 0.06, (n, 3))
    H[::97] = (0.5, 0.0, 0.0)  # unreachable rows: NaN and status paths
    return H, rng.uniform(-0.3, 0.3, (n, 3))


@pytest.mark.parametrize(
    "rover",
    [
        rb.Rover.paper(),
        rb.Rover.paper(L2=0.08, spring_k=0.02, spring_preload=0.01, e=0.003),
        rb.Rover.paper(spring_k=0.5, spring_preload=-0.01, spring_one_sided=True),
    ],
)
def test_vectorised_batches_equal_the_serialized_functions(rover):
    """Pose, reactions (both lines) and the step phases through the vectorised kernels
    agree with CasADi's virtual machine on the serialized functions to 1e-12 relative,
    NaN where it is NaN, status for status."""
    from rbtools.step.phase import step_phase

    assert runtime.simd_library() is not None, runtime._simd_state.get("why")
    H, A = _rows(5000, 1)
    Hs = np.random.default_rng(2).uniform(0.005, 0.1, 5000)
    fast = [rb.reactions_batch(rover, H, A, line=ln) for ln in ("centre", "contact")]
    fast_p = rb.solve_pose_batch(rover, H, A, on_unreachable="mask")
    fast_s = [step_phase(rover, w, Hs) for w in "ABC"]
    try:
        backends.set_backend("serialized")
        ref = [rb.reactions_batch(rover, H, A, line=ln) for ln in ("centre", "contact")]
        ref_p = rb.solve_pose_batch(rover, H, A, on_unreachable="mask")
        ref_s = [step_phase(rover, w, Hs) for w in "ABC"]
    finally:
        backends.set_backend(None)

    def same(a, b):
        a, b = np.asarray(a, float), np.asarray(b, float)
        assert np.array_equal(np.isnan(a), np.isnan(b))
        ok = ~np.isnan(b)
        assert np.all(np.abs(a[ok] - b[ok]) <= 1e-12 * np.maximum(1.0, np.abs(b[ok])))

    for f, r in zip(fast, ref):
        same(f.vertical, r.vertical)
        same(f.theta, r.theta)
        assert np.array_equal(f.valid, r.valid) and np.array_equal(f.lifted_off, r.lifted_off)
    same(fast_p.psi, ref_p.psi)
    for f, r in zip(fast_s, ref_s):
        same(f.q0, r.q0)
        same(f.J, r.J)
        same(f.M_eq, r.M_eq)
        assert np.array_equal(f.status, r.status)


@pytest.mark.parametrize("direction", ["bogie_forward", "rocker_forward"])
@pytest.mark.parametrize(
    "rover",
    [
        rb.Rover.paper(),
        rb.Rover.paper(L2=0.08, spring_k=0.02, spring_preload=0.01, e=0.003),
        rb.Rover.paper(spring_k=0.5, spring_preload=-0.01, spring_one_sided=True),
    ],
)
def test_against_step_batch_in_one_pass_equals_the_serialized_functions(rover, direction):
    """``against_step_batch`` (one pass of the vectorised ``step_contact_<W>_<dir>``)
    agrees with the same call on the serialized functions to 1e-12 of each output's
    scale, NaN where it is NaN, row validity for row validity, on random rows that
    include the edge cases: steps out of reach or too high for the wheels on top
    (invalid rows), drives that lift wheels off (negative "loaded" margins), friction 0
    and preloads that flip a one-sided spring."""
    assert runtime.simd_library() is not None, runtime._simd_state.get("why")
    rng = np.random.default_rng(5)
    n = 3001
    H = rng.uniform(0.002, 0.2, n)
    F = rng.uniform(-3.0, 6.0, (n, 3))
    f = rng.uniform(0.0, 1.5, n)
    f[::50] = 0.0
    M0 = rng.uniform(-0.05, 0.05, n)
    kw = dict(step_height=H, direction=direction, preload=M0, on_invalid="mask")
    fast = {w: rb.against_step_batch(rover, w, F, f, **kw) for w in "ABC"}
    fast_tr = rb.against_step_batch(rover, "B", F, rb.Traction(0.5, 300.0, 1e-3), **kw)
    try:
        backends.set_backend("serialized")
        ref = {w: rb.against_step_batch(rover, w, F, f, **kw) for w in "ABC"}
        ref_tr = rb.against_step_batch(rover, "B", F, rb.Traction(0.5, 300.0, 1e-3), **kw)
    finally:
        backends.set_backend(None)

    def same(a, b):
        a, b = np.asarray(a, float), np.asarray(b, float)
        assert np.array_equal(np.isnan(a), np.isnan(b))
        ok = ~np.isnan(b)
        scale = max(1.0, float(np.abs(b[ok]).max(initial=0.0)))
        assert np.all(np.abs(a[ok] - b[ok]) <= 1e-12 * np.maximum(scale, np.abs(b[ok])))

    kinds = set()
    for a, b in [*((fast[w], ref[w]) for w in "ABC"), (fast_tr, ref_tr)]:
        assert np.array_equal(a.valid, b.valid) and np.array_equal(a.feasible, b.feasible)
        for name in ("normal", "tangential", "vertical", "push", "min_margin", "spring_moment"):
            same(getattr(a, name), getattr(b, name))
        for name in a.margins:
            same(a.margins[name], b.margins[name])
        loaded = np.stack([a.margins[f"{w} loaded"][a.valid] for w in "ABC"])
        kinds |= {"invalid"} if (~a.valid).any() else set()
        kinds |= {"lift-off"} if (loaded < 0).any() else set()
        kinds |= {"feasible"} if a.feasible.any() else set()
    assert kinds == {"invalid", "lift-off", "feasible"}  # every kind of row was exercised


def _in_fresh_process(code: str, cache, **env) -> subprocess.CompletedProcess:
    full = {**os.environ, "RBTOOLS_CACHE_DIR": str(cache), **env}
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
        env=full, timeout=300,
    )  # fmt: skip


PROBE = """
import numpy as np, rbtools as rb
from rbtools.kernels import backends, runtime
lib = runtime.simd_library()
H = np.random.default_rng(0).uniform(0, 0.06, (1000, 3))
z = rb.reactions_batch(rb.Rover.paper(), H).vertical
backends.set_backend("serialized")
ref = rb.reactions_batch(rb.Rover.paper(), H).vertical
print("used" if lib is not None else "not used", float(np.abs(z - ref).max()))
"""


def test_off_switch_and_a_damaged_or_wrong_library(tmp_path):
    """RBTOOLS_SIMD=off keeps the kernels out; a library whose bytes do not match their
    record is rebuilt, never loaded; a library that computes other numbers is refused by
    the check (with one WARNING) and the batch keeps its right answer."""
    cache = tmp_path / "cache"
    out = _in_fresh_process(PROBE, cache, RBTOOLS_SIMD="off")
    assert out.returncode == 0 and out.stdout.split()[0] == "not" and "WARNING" not in out.stderr
    out = _in_fresh_process(PROBE, cache)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] == "used" and float(out.stdout.split()[1]) < 1e-12
    (lib,) = cache.glob("kernels_simd-*.so")
    # damaged: truncated, its record kept
    lib.write_bytes(lib.read_bytes()[:1000])
    out = _in_fresh_process(PROBE, cache)
    assert out.returncode == 0 and out.stdout.split()[0] == "used", out.stderr
    assert vector_kernels.intact(lib)
    # wrong numbers: a library built from an altered source under the expected name
    src = tmp_path / "bad.c"
    text = artifacts.checked_file(artifacts.manifest()["c_code"]["simd"]).read_text()
    src.write_text(text.replace("(v1 - v2)", "(v1 - 1.01 * v2)"))
    lib.with_suffix(".so.checked").unlink()
    vector_kernels.build(src, lib, shutil.which("gcc") or kcompile.find_compiler())
    out = _in_fresh_process(PROBE, cache)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] == "not used" or out.stdout.startswith("not")
    assert "vectorised kernels not used" in out.stderr and "differs" in out.stderr
    assert float(out.stdout.split()[-1]) < 1e-12  # the batch still answers right


def test_a_row_gets_the_same_numbers_wherever_it_stands_in_a_batch():
    """The rows are padded to a multiple of the vector width and the kernels compiled
    without scalar peeling or narrower epilogues: a row's answer does not depend on its
    position or on the batch's length."""
    rover = rb.Rover.paper(e=0.01, spring_k=0.02)
    H, A = _rows(1000, 7)
    full = rb.reactions_batch(rover, H, A).vertical
    for off, n in ((1, 200), (3, 71), (17, 64), (100, 333)):
        part = rb.reactions_batch(rover, H[off : off + n], A[off : off + n]).vertical
        assert np.array_equal(part, full[off : off + n], equal_nan=True)
