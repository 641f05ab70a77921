"""The generated-code chain trusts nothing it reads from disk (issue 11): a corrupted,
truncated or altered compiled library never crashes and never yields a wrong number,
and an edited ``generated/`` (even one whose manifest stays consistent) is refused.

Each case works on a temporary copy of ``generated/`` and a temporary
``RBTOOLS_CACHE_DIR``; the ones that could kill the interpreter (a truncated library
gives SIGBUS when loaded) run in a subprocess.  ``docs/reliability.md`` lists what is
checked and when."""

import functools
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import rbtools as rb
import rbtools.kernels.compile as kcompile
from rbtools import cli
from rbtools.kernels import artifacts, backends, freshness, runtime
from rbtools.kernels.freshness import GeneratedArtifactError
from tests.support.shared import once_per_run

needs_cc = pytest.mark.skipif(kcompile.find_compiler() is None, reason="no C compiler")


# -- fixtures ------------------------------------------------------------------------------
def _reset_runtime():
    """Forget everything the runtime read from generated/ (in this process)."""
    artifacts.manifest.cache_clear()
    artifacts._function.cache_clear()
    runtime._consts_cache.clear()


@pytest.fixture
def gen(tmp_path, monkeypatch, request):
    """A copy of generated/ that the runtime and derive-check read (in this process),
    and a cache holding a good library of its kernels.c (when there is a compiler; so
    that nothing compiles); all restored afterwards."""
    d = tmp_path / "generated"
    shutil.copytree(artifacts.GENERATED_DIR, d)
    cache = tmp_path / "cache"
    if kcompile.find_compiler() is not None:
        lib, record = request.getfixturevalue("good_library")
        _install(cache, lib.read_bytes(), record.read_text())
    monkeypatch.setattr(artifacts, "GENERATED_DIR", d)
    monkeypatch.setattr(freshness, "GENERATED_DIR", d)
    monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(cache))
    _reset_runtime()
    backends.set_backend("serialized")  # nothing resolved against the copy yet
    yield d
    monkeypatch.undo()
    _reset_runtime()
    backends.set_backend(None)


def _manifest(d: Path) -> dict:
    return json.loads((d / "manifest.json").read_text())


def _write_manifest(d: Path, m: dict, *, rehash: bool) -> None:
    """Write ``m``; with ``rehash`` its tables_sha256 recomputed too (an edit that keeps
    the manifest consistent with itself)."""
    if rehash:
        m["tables_sha256"] = freshness.tables_hash(m)
    (d / "manifest.json").write_text(json.dumps(m, indent=2, sort_keys=True))
    _reset_runtime()


def _swap_pressed_a_c(d: Path, *, rehash: bool) -> None:
    m = _manifest(d)
    a, c = m["functions"]["pressed_A"], m["functions"]["pressed_C"]
    for k in ("file", "sha256"):
        a[k], c[k] = c[k], a[k]
    _write_manifest(d, m, rehash=rehash)


@pytest.fixture(scope="session")
def good_library(tmp_path_factory):
    """A library compiled from generated/kernels.c and checked (once per session), with
    its hash record: ``(library, record)``."""
    if kcompile.find_compiler() is None:
        pytest.skip("no C compiler")
    cache = tmp_path_factory.mktemp("good-cache")
    lib = kcompile.compile_c(cache=cache)
    assert kcompile.library_problem(lib) is None
    return lib, kcompile.hash_record(lib)


def _install(cache: Path, lib: bytes, record: str | None) -> Path:
    """Put ``lib`` into ``cache`` under the name the runtime expects, with a hash
    record holding ``record`` (None: no record; "auto": the hash of ``lib``)."""
    cache.mkdir(parents=True, exist_ok=True)
    path = kcompile.library_path(cache)
    path.write_bytes(lib)
    if record == "auto":
        record = f"{hashlib.sha256(lib).hexdigest()}  {path.name}\n"
    if record is not None:
        kcompile.hash_record(path).write_text(record)
    return path


#: an altered library only has to load and give other numbers: -O0 compiles it in a
#: quarter of the time of the runtime's -O2
ALTERED_CFLAGS = ("-O0", "-fPIC", "-shared")


def _switch(edit) -> str:
    """The environment variable that turns ``edit`` on in the altered library."""
    return f"RBTOOLS_TEST_ALTER_{edit.__name__}"


def _edit_vertical(src: str) -> str:
    """Z_C of the ``vertical`` kernel 1% too large (Z_A and Z_B untouched)."""
    i, j = src.index("/* vertical:"), src.index("CASADI_SYMBOL_EXPORT int vertical(")
    body = src[i:j]
    assert body.count("if (res[0]!=0) res[0][2]=") == 1
    k = body.index("res[0][2]=") + len("res[0][2]=")
    var = body[k:].split(";", 1)[0]
    on = f'getenv("{_switch(_edit_vertical)}")'
    body = body.replace(f"res[0][2]={var};", f"res[0][2]=({on}?1.01:1.0)*{var};")
    return src[:i] + body + src[j:]


@functools.cache
def _edit_map(name: str, n: int):
    """``map<n>_<name>`` stops one row early (the last row of each chunk left unset)."""

    def edit(src: str) -> str:
        k = src.index(f"CASADI_SYMBOL_EXPORT int map{n}_{name}(")
        impl = src[k:].split("return ", 1)[1].split("(", 1)[0]  # casadi_f<i>
        i = src.index(f"static int {impl}(")
        j = src.index("\n}\n", i)
        body = src[i:j]
        assert body.count(f"i<{n};") == 1
        on = f'getenv("{_switch(edit)}")'
        return src[:i] + body.replace(f"i<{n};", f"i<({on}?{n - 1}:{n});") + src[j:]

    edit.__name__ = f"map{n}_{name}"
    return edit


#: every edit the tests make, compiled into one library; each acts only where its
#: environment variable (:func:`_switch`) is set, so the library is the good one else
EDITS = (
    _edit_vertical,
    _edit_map("reactions_rows_contact", 4096),
    _edit_map("reactions_rows_centre", 128),
    _edit_map("pose_rows", 4096),
    _edit_map("step_phase_C_rocker_forward", 4096),
    _edit_map("step_phase_B_bogie_forward", 128),
)


@pytest.fixture(scope="session")
def altered_library(tmp_path_factory) -> bytes:
    """kernels.c with every edit of :data:`EDITS` compiled (once per test run, shared by
    the workers)."""

    def build(folder: Path) -> bytes:
        src = (artifacts.GENERATED_DIR / kcompile.C_FILE).read_text()
        changed = "#include <stdlib.h>\n" + src
        for edit in EDITS:
            before, changed = changed, edit(changed)
            assert changed != before, edit.__name__
        folder.mkdir(parents=True, exist_ok=True)
        c, so = folder / "altered.c", folder / "altered.so"
        c.write_text(changed)
        cmd = [kcompile.find_compiler(), *ALTERED_CFLAGS, str(c), "-o", str(so), "-lm"]
        subprocess.run(cmd, check=True)
        return so.read_bytes()

    return once_per_run(tmp_path_factory, "altered-library", build)


@pytest.fixture
def altered(altered_library, monkeypatch):
    """``install(cache, edit)``: the altered library with ``edit`` turned on (in this
    process and the ones it starts), put into ``cache`` under the expected name with its
    hash recorded as the runtime records it: a library that passes the hash check but not
    the self-check."""

    def install(cache: Path, edit) -> Path:
        assert edit in EDITS, edit.__name__
        monkeypatch.setenv(_switch(edit), "1")
        return _install(cache, altered_library, "auto")

    return install


# -- subprocess runs: the numbers of both backends, or the way the process ended ----------
_PROBE = textwrap.dedent(
    """
    import json, logging, sys
    import numpy as np
    import rbtools as rb
    import rbtools.kernels.backends as backends

    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(message)s")
    rover = rb.Rover.paper(spring_preload=0.01, spring_k=0.05)
    rng = np.random.default_rng(0)
    H = np.column_stack([np.zeros(5000), rng.uniform(0, 0.02, 5000), rng.uniform(0, 0.03, 5000)])

    def numbers():
        pose = rb.solve_pose(rover, (0, 0.01, 0.02))
        out = {
            "vertical": list(rb.static_reactions(rover, pose).vertical),
            "batch": rb.reactions_batch(rover, H).vertical.tolist(),
            "step_A": list(rb.against_step(rover, "A", (0, 0.5, 0.5), 0.8).normal),
            "preload": rb.min_preload_batch(
                rover, np.linspace(0.4, 1.0, 4500), on_invalid="mask"
            ).preload.tolist(),
        }
        return out

    first = numbers()
    info = backends.backend_info()
    backends.set_backend("serialized")
    ref = numbers()
    print(json.dumps({"backend": info.name, "reason": info.reason, "got": first, "ref": ref}))
    """
)


def _run(cache: Path, *, compiler: bool = True, backend: str = "auto"):
    env = dict(os.environ, RBTOOLS_CACHE_DIR=str(cache), RBTOOLS_BACKEND=backend)
    if not compiler:
        env["CC"] = ""
        env["PATH"] = str(cache / "no-bin")  # neither gcc nor cc
    return subprocess.run(
        [sys.executable, "-c", _PROBE], capture_output=True, text=True, env=env, timeout=300
    )


def _warnings(res) -> list[str]:
    return [ln for ln in res.stderr.splitlines() if ln.startswith("WARNING")]


def _assert_right_numbers(res, backend: str) -> dict:
    """The run ended normally, on ``backend``, with the serialized backend's numbers."""
    assert res.returncode == 0, f"exit {res.returncode}:\n{res.stderr[-3000:]}"
    assert "Traceback" not in res.stderr, res.stderr
    out = json.loads(res.stdout)
    assert out["backend"] == backend, out["reason"]
    for key, want in out["ref"].items():
        np.testing.assert_allclose(
            np.array(out["got"][key], dtype=float), np.array(want, dtype=float),
            rtol=1e-12, atol=1e-12, err_msg=key,
        )  # fmt: skip
    return out


# -- the compiled library --------------------------------------------------------------------
@needs_cc
@pytest.mark.slow  # the fast suite has the CLI run on a truncated library and the fall-back
@pytest.mark.parametrize("damage", ["truncated", "empty", "garbage"])
def test_a_damaged_library_is_never_loaded_but_recompiled(damage, good_library, tmp_path):
    """A truncated library used to kill every command with SIGBUS; empty or garbage ones
    gave a CasADi traceback.  Now the hash recorded at build time does not match: one
    WARNING, a new library, the right numbers."""
    lib, record = good_library
    data = {
        "truncated": lib.read_bytes()[: lib.stat().st_size // 2],
        "empty": b"",
        "garbage": os.urandom(5000),
    }[damage]
    cache = tmp_path / "cache"
    path = _install(cache, data, record.read_text())
    res = _run(cache)
    out = _assert_right_numbers(res, "c")
    assert out["reason"] == "compiled kernels.c with " + Path(kcompile.find_compiler()).name
    (w,) = _warnings(res)
    assert str(path) in w and "does not match the hash recorded" in w and "recompiling" in w
    assert kcompile.library_problem(path) is None  # the cache now holds a good library


@pytest.mark.parametrize("damage", ["truncated", "empty", "garbage"])
def test_a_damaged_library_without_compiler_falls_back_to_serialized(damage, tmp_path, request):
    """Without a compiler the damaged library is not loaded either: the serialized
    functions, with one WARNING."""
    cache = tmp_path / "cache"
    if kcompile.find_compiler() is not None:
        whole = request.getfixturevalue("good_library")[0].read_bytes()
    else:
        whole = b"\x7fELF" + bytes(200_000)
    data = {"truncated": whole[: len(whole) // 3], "empty": b"", "garbage": os.urandom(4096)}
    name = kcompile.library_path(cache).name
    _install(cache, data[damage], f"{hashlib.sha256(whole).hexdigest()}  {name}\n")
    res = _run(cache, compiler=False)
    out = _assert_right_numbers(res, "serialized")
    (w,) = _warnings(res)
    assert "does not match the hash recorded" in w and "serialized" in w
    assert "no C compiler" in out["reason"]


@needs_cc
@pytest.mark.slow
def test_a_library_without_hash_record_is_recompiled(good_library, tmp_path):
    """A library whose hash was never recorded (an older rbtools) is not trusted."""
    lib, _ = good_library
    cache = tmp_path / "cache"
    path = _install(cache, lib.read_bytes(), None)
    res = _run(cache)
    _assert_right_numbers(res, "c")
    assert _warnings(res) == []  # expected after an upgrade: INFO, not WARNING
    assert kcompile.library_problem(path) is None and kcompile.check_record(path).is_file()


@needs_cc
@pytest.mark.slow  # the fast suite has the same through the CLI
def test_a_library_with_an_altered_vertical_kernel_is_refused(tmp_path, altered):
    """It passed the old self-check (pose only) and `rbtools loads --h-mm 0 10 20` printed
    2.0470 instead of 2.0267.  Now every function is compared with the serialized one:
    one WARNING naming `vertical`, a new library, the right numbers."""
    cache = tmp_path / "cache"
    path = altered(cache, _edit_vertical)
    bad = hashlib.sha256(path.read_bytes()).hexdigest()
    res = _run(cache)
    _assert_right_numbers(res, "c")
    (w,) = _warnings(res)
    assert "disagrees with generated/vertical.casadi on vertical" in w and "Z[2]" in w
    assert hashlib.sha256(path.read_bytes()).hexdigest() != bad  # replaced
    assert kcompile.library_problem(path) is None


@needs_cc
def test_the_cli_with_an_altered_library_prints_the_right_loads(tmp_path, altered):
    """The issue's reproducer: `rbtools loads --h-mm 0 10 20` printed 2.0470 for wheel C
    with a library whose vertical kernel was changed; and a truncated library killed it
    with SIGBUS.  Now 2.0267, one WARNING line, exit 0."""
    cache = tmp_path / "cache"
    altered(cache, _edit_vertical)
    env = dict(os.environ, RBTOOLS_CACHE_DIR=str(cache))
    cmd = [sys.executable, "-m", "rbtools.cli", "loads", "--h-mm", "0", "10", "20", "--json"]
    for damage in ("altered", "truncated"):
        if damage == "truncated":
            path = kcompile.library_path(cache)
            path.write_bytes(path.read_bytes()[:100_000])
        res = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
        assert res.returncode == 0, res.stderr
        (w,) = res.stderr.strip().splitlines()
        assert "recompiling" in w and ("vertical" in w if damage == "altered" else "hash" in w)
        assert f"{json.loads(res.stdout)['vertical_N'][2]:.4f}" == "2.0267"


@needs_cc
def test_a_library_with_an_altered_map_kernel_falls_back_without_compiler(tmp_path, altered):
    """A changed map4096 kernel made reactions_batch return NaN silently.  Without a
    compiler to rebuild it: the serialized functions, one WARNING naming the map."""
    cache = tmp_path / "cache"
    altered(cache, _edit_map("reactions_rows_contact", 4096))
    res = _run(cache, compiler=False)
    out = _assert_right_numbers(res, "serialized")
    (w,) = _warnings(res)
    assert "on map4096_reactions_rows_contact" in w and "serialized" in w
    assert "map4096_reactions_rows_contact" in out["reason"]


@needs_cc
@pytest.mark.slow
def test_an_altered_library_with_backend_c_and_no_compiler_is_an_error(tmp_path, altered):
    cache = tmp_path / "cache"
    altered(cache, _edit_map("step_phase_B_bogie_forward", 128))
    res = _run(cache, compiler=False, backend="c")
    assert res.returncode == 1  # an exception, not a signal
    assert "RBTOOLS_BACKEND=c but" in res.stderr
    assert "map128_step_phase_B_bogie_forward" in res.stderr


@needs_cc
@pytest.mark.slow
@pytest.mark.parametrize(
    "edit",
    [
        _edit_vertical,
        _edit_map("reactions_rows_contact", 4096),
        _edit_map("reactions_rows_centre", 128),
        _edit_map("pose_rows", 4096),
        _edit_map("step_phase_C_rocker_forward", 4096),
    ],
    ids=["vertical", "map4096_contact", "map128_centre", "map4096_pose", "map4096_step_C"],
)
def test_the_self_check_names_the_altered_function(edit, tmp_path, altered):
    """In process (a library that hashes as recorded is safe to load): the check
    refuses it and names the function."""
    lib = altered(tmp_path / "cache", edit)
    with pytest.raises(
        kcompile._LibraryMismatch, match=r"disagrees with generated/\S+\.casadi on "
    ):
        kcompile._checked_library(lib, kcompile._sha256_file(lib), lib)
    assert not kcompile.check_record(lib).exists()


def test_the_self_check_covers_every_function_and_map(monkeypatch):
    """Every function of the manifest and every map the runtime may call is created
    from the library and compared; the plausible probes (all but the last, wide, one,
    which may give NaN or flags, compared too) give every output of every function
    finite numbers at least once: an output that is NaN by design where a phase has no
    answer (a signed preload where one is needed) is finite at another probe, and the
    infinite bounds a kernel's hoisted constants carry by design are never NaN."""
    info = rb.backend() == "c" and backends.backend_info()
    if not info:
        pytest.skip("C backend not active")
    m = artifacts.manifest()
    want = set(m["functions"])
    for name, meta in m["functions"].items():
        if meta.get("row_inputs"):
            want |= {f"map{n}_{name}" for n in m["c_code"]["chunks"]}
    seen = []
    real = kcompile.ca.external
    monkeypatch.setattr(kcompile.ca, "external", lambda n, imp: seen.append(n) or real(n, imp))
    kcompile._self_check(backends._state["importer"])
    assert set(seen) == want and len(seen) == len(want)
    for name in m["functions"]:
        f = artifacts.function(name)
        probes = kcompile.probe_inputs(name)
        assert len(probes) == kcompile.SELF_CHECK_PROBES
        outs = [{k: np.asarray(v) for k, v in f(**p).items()} for p in probes[:-1]]
        for k in outs[0]:
            finite = any(np.isfinite(o[k]).all() for o in outs)
            bounds = not any(np.isnan(o[k]).any() for o in outs)
            assert finite or bounds, (
                f"the self-check's probes never give finite {k} of {name}: teach "
                "rbtools.kernels.compile._probe_value its inputs"
            )


@needs_cc
def test_a_passed_check_is_recorded_and_not_repeated(tmp_path, monkeypatch, good_library):
    """The check depends only on the library's bytes, generated/, CasADi and the
    checker: its pass is recorded beside the library, and later loads only hash."""
    lib, record = good_library
    _install(tmp_path, lib.read_bytes(), record.read_text())
    monkeypatch.setenv("RBTOOLS_CACHE_DIR", str(tmp_path))
    calls = []
    real = kcompile._self_check
    monkeypatch.setattr(kcompile, "_self_check", lambda imp: calls.append(1) or real(imp))
    try:
        assert backends.set_backend("auto").name == "c" and calls == [1]
        lib = kcompile.library_path()
        rec = json.loads(kcompile.check_record(lib).read_text())
        assert rec["sha256"] == kcompile._sha256_file(lib)
        assert backends.set_backend("auto").name == "c" and calls == [1]  # recorded: not repeated
        rec = json.loads(kcompile.check_record(lib).read_text())
        rec["casadi"] = "0.0"  # another CasADi: checked again
        kcompile.check_record(lib).write_text(json.dumps(rec))
        assert backends.set_backend("auto").name == "c" and calls == [1, 1]
    finally:
        backends.set_backend(None)


@needs_cc
def test_kernels_c_and_the_serialized_files_are_checked_by_the_c_backend(gen):
    """Tampering with vertical.casadi or pressed_A.casadi went unnoticed by solve_pose
    and static_reactions on the C backend; so did an edited kernels.c once its library
    was cached."""
    assert backends.set_backend("auto").name == "c"  # checked, and the pass recorded
    rover = rb.Rover.paper()
    for name in ("vertical.casadi", "pressed_A.casadi", "kernels.c"):
        p = gen / name
        orig = p.read_bytes()
        data = bytearray(orig)
        data[len(data) // 2] ^= 1
        p.write_bytes(bytes(data))
        _reset_runtime()
        try:
            with pytest.raises(GeneratedArtifactError, match=f"{name} does not match its hash"):
                backends.set_backend("auto")
            with pytest.raises(GeneratedArtifactError, match=name):
                rb.static_reactions(rover, rb.solve_pose(rover, (0, 0, 0.03)))
        finally:
            p.write_bytes(orig)
            _reset_runtime()
    assert backends.set_backend("auto").name == "c"


# -- generated/: manifest-consistent edits, paths, a broken manifest ----------------------
@pytest.mark.parametrize("rehash", [False, True], ids=["as-is", "tables-rehashed"])
@pytest.mark.parametrize("backend", ["serialized", "c"])
def test_swapped_manifest_entries_are_refused(gen, rehash, backend):
    """Swapping the pressed_A and pressed_C entries (file and hash) made against_step for
    A give -13.33 instead of -1.035 and derive-check say fresh."""
    if backend == "c" and kcompile.find_compiler() is None:
        pytest.skip("no C compiler")
    _swap_pressed_a_c(gen, rehash=rehash)
    match = "pressed_A" if rehash else "tables_sha256"
    with pytest.raises(GeneratedArtifactError, match=match):
        backends.set_backend(backend)
        rb.against_step(rb.Rover.paper(), "A", (0, 0.5, 0.5), 0.8)
    f = freshness.check_generated(freshness.DERIVE_DIR, gen)
    assert not f.fresh
    if rehash:
        assert set(f.bad_artifacts) == {"pressed_A.casadi", "pressed_C.casadi"}
        assert any("holds the function 'pressed_C', not 'pressed_A'" in p for p in f.problems)
    else:
        assert any("tables_sha256" in p for p in f.problems)


def test_a_consistent_edit_of_a_signature_is_refused(gen):
    m = _manifest(gen)
    m["functions"]["vertical"]["outputs"] = {"Z": 4}
    _write_manifest(gen, m, rehash=True)
    with pytest.raises(GeneratedArtifactError, match="outputs"):
        artifacts.function("vertical")
    f = freshness.check_generated(freshness.DERIVE_DIR, gen)
    assert not f.fresh and f.bad_artifacts == ("vertical.casadi",)


@pytest.mark.parametrize("where", ["absolute", "dotdot", "subdir"])
@pytest.mark.parametrize("rehash", [False, True], ids=["as-is", "tables-rehashed"])
def test_a_file_entry_outside_generated_is_refused(gen, tmp_path, where, rehash):
    """An absolute "file" entry was loaded from outside generated/ (and the flat loads
    doubled)."""
    outside = tmp_path / "outside.casadi"
    shutil.copy(gen / "vertical.casadi", outside)
    (gen / "sub").mkdir()
    shutil.copy(gen / "vertical.casadi", gen / "sub" / "vertical.casadi")
    name = {
        "absolute": str(outside),
        "dotdot": "../outside.casadi",
        "subdir": "sub/vertical.casadi",
    }
    m = _manifest(gen)
    m["functions"]["vertical"]["file"] = name[where]
    _write_manifest(gen, m, rehash=rehash)
    with pytest.raises(GeneratedArtifactError, match="tables_sha256|not a plain file name"):
        artifacts.function("vertical")
    f = freshness.check_generated(freshness.DERIVE_DIR, gen)
    assert not f.fresh and name[where] in f.bad_artifacts
    assert any("not a plain file name" in p for p in f.problems)


def test_a_symbolic_link_out_of_generated_is_refused(gen, tmp_path):
    outside = tmp_path / "outside.casadi"
    shutil.move(gen / "vertical.casadi", outside)
    (gen / "vertical.casadi").symlink_to(outside)
    _reset_runtime()
    with pytest.raises(GeneratedArtifactError, match="not a plain file name inside"):
        artifacts.function("vertical")


@pytest.mark.parametrize("content", ["truncated", "empty", "list", "binary"])
def test_a_broken_manifest_is_an_error_naming_it(gen, content):
    """A truncated manifest.json gave "Unterminated string..." without the file name."""
    p = gen / "manifest.json"
    text = p.read_bytes()
    p.write_bytes(
        {"truncated": text[: len(text) // 2], "empty": b"", "list": b"[]", "binary": b"\xff\xfe"}[
            content
        ]
    )
    _reset_runtime()
    with pytest.raises(GeneratedArtifactError, match=r"manifest\.json is not a valid manifest"):
        artifacts.manifest()
    with pytest.raises(GeneratedArtifactError, match=re.escape(str(p))):
        freshness.check_generated(freshness.DERIVE_DIR, gen)


def test_a_function_missing_from_the_manifest_is_an_artifact_error():
    """Code that asks for a function `make derive` has not written yet gets the
    artifact error on either backend, not CasADi's "could not find any symbol"."""
    for backend in ("serialized", "c"):
        with pytest.raises(GeneratedArtifactError, match="'no_such' is not in the manifest"):
            backends._kernel("no_such", 1, backend)


def test_artifact_file_accepts_only_plain_names(tmp_path):
    (tmp_path / "a.casadi").write_text("x")
    assert freshness.artifact_file(tmp_path, "a.casadi") == tmp_path / "a.casadi"
    for bad in ["/etc/passwd", "../a.casadi", "sub/a.casadi", "..", ".", "", None, 3, "a\\b"]:
        with pytest.raises(GeneratedArtifactError, match="plain file name"):
            freshness.artifact_file(tmp_path, bad)


def test_the_committed_manifest_hashes_its_tables():
    m = json.loads((freshness.GENERATED_DIR / "manifest.json").read_text())
    assert m["tables_sha256"] == freshness.tables_hash(m)
    assert freshness.tables_problem(m) is None
    m2 = json.loads(json.dumps(m))
    m2["step"]["sign"]["bogie_forward"] = -1
    assert freshness.tables_problem(m2) and "tables_sha256" in freshness.tables_problem(m2)


@pytest.mark.slow
def test_regenerated_tables_match_the_committed_ones(regenerated):
    """What `make derive` writes now names the same files for the same functions, with
    the same inputs, outputs and metadata (hashes aside, which follow the library
    versions): a swap or a path edit is not what the generator writes."""
    new = json.loads(json.dumps(regenerated[1]))
    old = json.loads((freshness.GENERATED_DIR / "manifest.json").read_text())

    def strip(t):
        return {k: {kk: vv for kk, vv in v.items() if kk != "sha256"} for k, v in t.items()}

    assert strip(new["functions"]) == strip(old["functions"])
    assert {k: v for k, v in new["c_code"].items() if k != "sha256"} == {
        k: v for k, v in old["c_code"].items() if k != "sha256"
    }
    assert new["step"] == old["step"]
    assert new["tables_sha256"] == freshness.tables_hash(new)


# -- the command line: one line, no traceback --------------------------------------------
def _break(gen: Path, how: str, tmp_path: Path) -> None:
    if how == "truncated manifest":
        p = gen / "manifest.json"
        p.write_bytes(p.read_bytes()[:3000])
    elif how in ("swap", "swap rehashed"):
        _swap_pressed_a_c(gen, rehash=how == "swap rehashed")
    elif how == "absolute path":
        shutil.copy(gen / "vertical.casadi", tmp_path / "v.casadi")
        m = _manifest(gen)
        m["functions"]["vertical"]["file"] = str(tmp_path / "v.casadi")
        _write_manifest(gen, m, rehash=True)
    elif how in ("vertical.casadi", "pressed_A.casadi"):
        p = gen / how
        data = bytearray(p.read_bytes())
        data[len(data) // 2] ^= 1
        p.write_bytes(bytes(data))


_CLI = textwrap.dedent(
    """
    import contextlib, io, json, pathlib, sys
    import rbtools.kernels.artifacts as artifacts, rbtools.kernels.freshness as f
    import rbtools.kernels.backends as backends
    artifacts.GENERATED_DIR = f.GENERATED_DIR = pathlib.Path(sys.argv[1])
    from rbtools import cli

    def run(args):
        err, out = io.StringIO(), io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            code = cli.main(args)
        return {"args": args, "code": code, "out": out.getvalue(), "err": err.getvalue()}

    runs = []
    for backend in ("auto", "serialized"):
        for args in (["loads", "--h-mm", "0", "10", "20"], ["climb", "--friction", "0.8"]):
            try:  # the backend is set, then fails to resolve (or not: the run says)
                backends.set_backend(backend)
            except f.GeneratedArtifactError:
                pass
            runs.append(dict(run(args), backend=backend))
    runs.append(run(["derive-check"]))
    print(json.dumps(runs))
    """
)


@pytest.mark.parametrize(
    "how",
    ["truncated manifest", "swap", "swap rehashed", "absolute path", "vertical.casadi",
     "pressed_A.casadi"],
)  # fmt: skip
def test_the_cli_reports_a_broken_generated_folder_in_one_line(gen, tmp_path, how):
    """Tampered artifacts were refused as a traceback (exit 1); a swap passed
    derive-check.  Now: one line naming the file, exit 2, on either backend;
    derive-check says stale.  (In a fresh process: results cached in an earlier test
    would hide the broken folder.)"""
    _break(gen, how, tmp_path)
    env = dict(os.environ, RBTOOLS_CACHE_DIR=os.environ["RBTOOLS_CACHE_DIR"])
    res = subprocess.run(
        [sys.executable, "-c", _CLI, str(gen)], capture_output=True, text=True, env=env,
        timeout=300,
    )  # fmt: skip
    assert res.returncode == 0 and "Traceback" not in res.stderr, res.stderr
    *runs, check = json.loads(res.stdout)
    for r in runs:
        assert r["code"] == cli.EXIT_USER_ERROR, r
        (line,) = r["err"].strip().splitlines()
        assert line.startswith(f"rbtools {r['args'][0]}: error: ") and "make derive" in line
    if how == "truncated manifest":
        assert check["code"] == cli.EXIT_USER_ERROR and "manifest.json" in check["err"]
        assert len(check["err"].strip().splitlines()) == 1
    else:  # stale, not fresh
        assert check["code"] == cli.EXIT_STALE and "stale" in check["out"], check
