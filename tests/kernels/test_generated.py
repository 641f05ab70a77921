"""generated/ is what `make derive` writes from derive/ (SymForce/acados style checks).

Set RBTOOLS_UPDATE_GENERATED=1 to rewrite generated/ instead of failing.
"""

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from derive.export import BUILDERS, DEFAULT_OUT, export
from rbtools.kernels import artifacts, freshness

MANIFEST = DEFAULT_OUT / "manifest.json"


def test_manifest_matches_derivation_sources():
    if os.environ.get("RBTOOLS_UPDATE_GENERATED"):
        export(DEFAULT_OUT)
    assert MANIFEST.is_file(), "generated/manifest.json is missing: run `make derive`"
    m = json.loads(MANIFEST.read_text())
    current, files = freshness.source_hash()
    assert m["source_hash"] == current, (
        f"generated/ is stale (changed: {sorted(set(files) ^ set(m['sources']) or files)}); "
        "run `make derive` and commit generated/"
    )


def test_every_listed_artifact_exists_and_matches_its_hash():
    m = json.loads(MANIFEST.read_text())
    assert set(m["functions"]) == set(BUILDERS), "function list changed: run `make derive`"
    for meta in m["functions"].values():
        p = DEFAULT_OUT / meta["file"]
        assert p.is_file(), f"{p} missing: run `make derive`"
        assert hashlib.sha256(p.read_bytes()).hexdigest() == meta["sha256"], (
            f"{p} was edited: run `make derive`"
        )


def test_regenerated_functions_agree_numerically(regenerated):
    """Regenerate into a temporary folder and compare the functions by their numbers
    (not as text, which changes with SymPy releases)."""
    tmp_path, _ = regenerated
    rng = np.random.default_rng(1)
    for name in BUILDERS:
        old = ca.Function.load(str(DEFAULT_OUT / f"{name}.casadi"))
        new = ca.Function.load(str(tmp_path / f"{name}.casadi"))
        assert old.name_in() == new.name_in() and old.name_out() == new.name_out()
        for _ in range(5):
            args = [_plausible(old.name_in(i), old.size1_in(i), rng) for i in range(old.n_in())]
            a, b = old(*args), new(*args)
            a = a if isinstance(a, (list, tuple)) else [a]
            b = b if isinstance(b, (list, tuple)) else [b]
            for u, v in zip(a, b):
                np.testing.assert_allclose(np.asarray(u), np.asarray(v), rtol=1e-10, atol=1e-12)


def _plausible(name, n, rng):
    if name == "geom":
        return [0.0725, 0.0725, 0.12646, 0.05623, 0.033, 1.5708, 2.0944] * rng.uniform(0.9, 1.1, 7)
    if name == "h":
        return rng.uniform(0, 0.02, n)
    if name in ("alpha", "angles"):
        return rng.uniform(-0.3, 0.3, n)
    if name == "theta" and n == 10:  # a design (L1, L2, L3, L4, r, gamma, beta, e, M_k0, k)
        return np.r_[_plausible("geom", 7, rng), 0.002, 0.01, 0.02] * rng.uniform(0.9, 1.1, n)
    if name == "wl":
        return [4.9, 0.5] * rng.uniform(0.9, 1.1, n)
    if name == "theta":  # (theta1, theta4), twice for the whole rover
        return np.tile([0.785, 0.42], n // 2) + rng.uniform(-0.1, 0.1, n)
    if name in ("y", "u"):  # half tracks; gravity pointing down
        return rng.uniform(0.08, 0.15, n) if name == "y" else [0.1, 0.05, -1.0]
    return rng.uniform(0, 1, n)


def test_runtime_does_not_import_sympy():
    code = (
        "import sys, rbtools; rbtools.solve_pose(rbtools.Rover.paper(), (0, 0, 0)); "
        "print('sympy' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_missing_artifact_fails_loudly(monkeypatch, tmp_path):
    monkeypatch.setattr(artifacts, "GENERATED_DIR", tmp_path)
    artifacts.manifest.cache_clear()
    artifacts._function.cache_clear()
    try:
        with pytest.raises(freshness.GeneratedArtifactError, match="make derive"):
            artifacts.function("pose")
    finally:
        artifacts.manifest.cache_clear()
        artifacts._function.cache_clear()


def test_generated_readme_says_do_not_edit():
    assert "do not edit" in (Path(DEFAULT_OUT) / "README.md").read_text()


# -- the C code ------------------------------------------------------------------------------
def test_c_code_is_listed_and_matches_its_hash():
    m = json.loads(MANIFEST.read_text())
    meta = m.get("c_code")
    assert meta, "generated/manifest.json lists no C code: run `make derive`"
    p = DEFAULT_OUT / meta["file"]
    assert p.is_file(), f"{p} missing: run `make derive`"
    assert hashlib.sha256(p.read_bytes()).hexdigest() == meta["sha256"], (
        f"{p} was edited: run `make derive`"
    )


def test_c_code_is_what_the_committed_functions_generate(tmp_path):
    """kernels.c is CasADi's C for exactly the committed .casadi functions (and their
    chunked maps): regenerate it from them and compare the text."""
    from derive.export import C_FILE, write_c

    m = json.loads(MANIFEST.read_text())
    if m["versions"]["casadi"] != ca.__version__:
        pytest.skip(f"generated with casadi {m['versions']['casadi']}, running {ca.__version__}")
    loaded = {n: ca.Function.load(str(DEFAULT_OUT / f"{n}.casadi")) for n in BUILDERS}
    new = write_c(tmp_path, loaded, m["functions"]).read_text()
    assert new == (DEFAULT_OUT / C_FILE).read_text(), "kernels.c is stale: run `make derive`"


def test_c_code_exports_every_function_and_map():
    from derive.export import C_FILE, CHUNKS, mapped_name

    m = json.loads(MANIFEST.read_text())
    code = (DEFAULT_OUT / C_FILE).read_text()
    for name, meta in m["functions"].items():
        assert f"CASADI_SYMBOL_EXPORT int {name}(" in code
        if meta.get("row_inputs"):
            for n in CHUNKS:
                assert f"CASADI_SYMBOL_EXPORT int {mapped_name(name, n)}(" in code


def test_generated_holds_only_what_the_manifest_lists():
    """generated/ is only what `make derive` writes: no left-over artifacts."""
    m = json.loads(MANIFEST.read_text())
    listed = {meta["file"] for meta in m["functions"].values()}
    listed |= {m["c_code"]["file"], m["c_code"]["simd"]["file"], "manifest.json", "README.md"}
    extra = sorted(p.name for p in DEFAULT_OUT.iterdir() if p.is_file())
    extra = [n for n in extra if n not in listed]
    assert not extra, f"files in generated/ not written by `make derive`: {extra}"
