"""Access to the CasADi functions that ``make derive`` writes into ``generated/``, and
the evaluation backends.

The runtime never imports SymPy.  A missing artifact, or one whose hash does not match
the manifest, raises :class:`GeneratedArtifactError` naming ``make derive``: there is no
silent rebuild.

Backends
--------
Every generated function exists twice in ``generated/``: serialized
(``<name>.casadi``, evaluated by CasADi's virtual machine) and as C (``kernels.c``,
CasADi ``CodeGenerator``, with chunked ``Function.map`` versions ``map<n>_<name>`` of
the row kernels).

* ``"c"``: ``kernels.c`` compiled by a C compiler into a cache directory
  (``$RBTOOLS_CACHE_DIR``, default ``$XDG_CACHE_HOME/rbtools`` or ``~/.cache/rbtools``),
  keyed by the SHA-256 of the C file and the compiler flags, loaded with
  ``casadi.external``.  ``make derive`` compiles it; otherwise the first use does.
* ``"serialized"``: the ``.casadi`` files.

Both are called through ``Function.buffer()`` on caller-owned numpy memory (no ``DM``
conversion).  ``RBTOOLS_BACKEND`` selects one: ``auto`` (default: ``c`` when a compiled
library is cached or a compiler is found, else ``serialized``), ``c`` (an error if it
cannot be built) or ``serialized``.  The C backend is the default because it measured
about 3x faster per core on the batch kernels (``benchmarks/README.md``); the scalar
calls are dominated by Python either way.  :func:`backend_info` says which one is
active and why; the choice is logged on the ``rbtools`` logger (INFO; a failed compile
is a WARNING with the compiler's message).

Trust
-----
Nothing read from disk is used unchecked (``docs/reliability.md``, "The generated-code
chain"): the manifest's tables hash to its ``tables_sha256`` and its file entries are
plain names inside ``generated/``; each ``.casadi`` file hashes as recorded and holds
the function its entry names, with the recorded inputs and outputs; the C backend
hash-checks ``kernels.c`` and every ``.casadi`` file, loads a compiled library only
when it hashes as recorded beside it when it was built (:func:`hash_record`), and on
its first load compares every function it exports, maps included, with the serialized
ones (:func:`_self_check`; the pass is recorded, :func:`check_record`).  A library that
fails is recompiled into a new file, or the serialized functions are used with one
WARNING.  All of it happens when the backend is resolved, once per process; the calls
themselves (:func:`scalar`, :func:`evaluate_rows`) check nothing.
"""

from __future__ import annotations

import concurrent.futures
import functools
import hashlib
import json
import logging
import os
import platform
import shutil
import subprocess
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from rbtools._resources import data_dir
from rbtools.kernels import simd as vector_kernels
from rbtools.kernels.freshness import (
    MANIFEST,
    GeneratedArtifactError,
    artifact_file,
    load_manifest,
    signature_problem,
    tables_problem,
)

#: ``generated/`` of the checkout, or its copy in the installed package (rbtools._resources)
GENERATED_DIR = data_dir("generated")
C_FILE = "kernels.c"
#: compiler flags; no -ffast-math (NaN flags and agreement with the serialized
#: functions), no -march=native (the same numbers on every machine)
CFLAGS = ("-O2", "-fPIC", "-shared")
BACKENDS = ("c", "serialized")

log = logging.getLogger("rbtools")


__all__ = ["GeneratedArtifactError"]  # defined in rbtools.kernels.freshness (no CasADi there)


@functools.lru_cache(maxsize=1)
def manifest() -> dict:
    """``generated/manifest.json``, read once; its tables must match its
    ``tables_sha256`` (:func:`rbtools.kernels.freshness.tables_problem`)."""
    path = GENERATED_DIR / MANIFEST
    m = load_manifest(path)
    why = tables_problem(m)
    if why:
        raise GeneratedArtifactError(f"{path}: {why}: run `make derive`")
    return m


def _checked_file(meta: dict) -> Path:
    """The file of a manifest entry (``{"file": ..., "sha256": ...}``): a plain file name
    inside ``generated/``, present and with the recorded hash."""
    if not isinstance(meta, dict):
        raise GeneratedArtifactError(
            f"{GENERATED_DIR / MANIFEST}: malformed entry: run `make derive`"
        )
    path = artifact_file(GENERATED_DIR, meta.get("file"))
    if not path.is_file():
        raise GeneratedArtifactError(f"{path} is missing: run `make derive`")
    if hashlib.sha256(path.read_bytes()).hexdigest() != meta.get("sha256"):
        raise GeneratedArtifactError(
            f"{path} does not match its hash in the manifest (edited by hand?): run `make derive`"
        )
    return path


_load_lock = threading.RLock()  # loading and mapping CasADi functions, one thread at a time


@functools.cache
def _function(name: str) -> ca.Function:
    meta = manifest()["functions"].get(name)
    if meta is None:
        raise GeneratedArtifactError(
            f"generated function {name!r} is not in the manifest: run `make derive`"
        )
    path = _checked_file(meta)
    try:
        f = ca.Function.load(str(path))
    except RuntimeError as exc:
        msg = " ".join(str(exc).split())[:300]
        raise GeneratedArtifactError(
            f"{path} cannot be loaded ({msg}): run `make derive`"
        ) from None
    why = signature_problem(f, name, meta)
    if why:
        raise GeneratedArtifactError(
            f"{path} does not hold the manifest's {name!r} ({why}; entries swapped or "
            "edited by hand?): run `make derive`"
        )
    return f


def function(name: str) -> ca.Function:
    """The generated CasADi function ``name`` (serialized, loaded once; its file
    hash-checked, its name, inputs and outputs checked against the manifest)."""
    with _load_lock:
        return _function(name)


# -- C code: compile once into a cache ---------------------------------------------------
def c_source() -> Path:
    """``generated/kernels.c``, hash-checked against the manifest."""
    meta = manifest().get("c_code")
    if meta is None:
        raise GeneratedArtifactError("the manifest lists no C code: run `make derive`")
    return _checked_file(meta)


def cache_dir() -> Path:
    """Where compiled kernels are kept: ``$RBTOOLS_CACHE_DIR``, else
    ``$XDG_CACHE_HOME/rbtools``, else ``~/.cache/rbtools``."""
    env = os.environ.get("RBTOOLS_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "rbtools"


def find_compiler() -> str | None:
    """``$CC`` if set and found, else ``gcc``, else ``cc``; None when there is none."""
    for cand in (os.environ.get("CC"), "gcc", "cc"):
        if cand and shutil.which(cand):
            return shutil.which(cand)
    return None


def library_path(cache: Path | None = None) -> Path:
    """Path of the compiled library for the current ``kernels.c`` (may not exist yet):
    named by the SHA-256 of the C file, the flags and the platform."""
    meta = manifest().get("c_code")
    if meta is None:
        raise GeneratedArtifactError("the manifest lists no C code: run `make derive`")
    key = hashlib.sha256(
        "\n".join(
            [meta["sha256"], " ".join(CFLAGS), platform.machine(), platform.system()]
        ).encode()
    ).hexdigest()[:20]
    return (cache or cache_dir()) / f"kernels-{key}.so"


def hash_record(lib: Path) -> Path:
    """The file beside a compiled library that records its SHA-256 (``sha256sum``
    format), written when the compiler has written the library."""
    return lib.with_name(lib.name + ".sha256")


def _sha256_file(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def check_record(lib: Path) -> Path:
    """The file beside a compiled library that records that it passed the self-check
    (:func:`_self_check`): its SHA-256, the manifest's ``tables_sha256``, the CasADi
    version and the hash of this module's source, the inputs that determine the
    check's outcome."""
    return lib.with_name(lib.name + ".checked")


_NO_RECORD = "has no hash recorded beside it (built by an older rbtools?)"


def _library_digest(lib: Path) -> tuple[str | None, str | None]:
    """``(sha256, None)`` when ``lib`` hashes as recorded beside it, else
    ``(None, why not)``."""
    lib = Path(lib)
    if not lib.is_file():
        return None, "missing"
    try:
        words = hash_record(lib).read_text(encoding="ascii").split()
    except FileNotFoundError:
        return None, _NO_RECORD
    except (OSError, UnicodeDecodeError) as exc:
        return None, f"has an unreadable hash record ({exc})"
    try:
        actual = _sha256_file(lib)
    except OSError as exc:
        return None, f"is unreadable ({exc})"
    if not words or words[0] != actual:
        why = (
            "does not match the hash recorded when it was built (truncated, corrupted or replaced?)"
        )
        return None, why
    return actual, None


def library_problem(lib: Path) -> str | None:
    """None when the compiled library ``lib`` is there and hashes as recorded beside it
    (:func:`hash_record`) when it was built; else why not.  A library with a problem is
    never loaded (a truncated one would kill the process with SIGBUS)."""
    return _library_digest(lib)[1]


def _write_atomic(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix=path.name + "-", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="ascii") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)  # as the library: readable by whoever may load it
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _compile_fresh(out: Path, cc: str) -> tuple[Path, str]:
    """Compile ``generated/kernels.c`` (hash-checked) into a new file beside ``out``;
    returns its path and the SHA-256 of what the compiler wrote.  The caller moves it
    into place (:func:`_publish`) or deletes it."""
    src = c_source()
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.stem + "-", suffix=".so.tmp", dir=out.parent)
    os.close(fd)
    try:
        cmd = [cc, *CFLAGS, str(src), "-o", tmp, "-lm"]
        log.info("compiling %s -> %s (%s)", src, out, " ".join(cmd))
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr.strip()}")
        return Path(tmp), _sha256_file(tmp)
    except BaseException:
        os.unlink(tmp)
        raise


def _publish(tmp: Path, digest: str, out: Path) -> None:
    """Move a freshly compiled library to ``out`` and record its hash beside it, both by
    atomic renames: readers see whole files, and a library and a record that do not go
    together (a concurrent compile in between) only make the next reader recompile."""
    os.replace(tmp, out)
    _write_atomic(hash_record(out), f"{digest}  {out.name}\n")


def compile_c(cache: Path | None = None, cc: str | None = None) -> Path:
    """Compile ``generated/kernels.c`` into the cache (unless a library that hashes as
    recorded is already there), record its SHA-256 beside it (:func:`hash_record`) and
    return the library's path.  The library is checked against the serialized
    functions when the C backend loads it (:func:`backend_info`), not here.

    Raises
    ------
    GeneratedArtifactError
        for a missing or edited ``kernels.c``.
    RuntimeError
        when no compiler is found or the compile fails (with the compiler's output).
    """
    c_source()
    out = library_path(cache)
    if library_problem(out) is None:
        return out
    cc = cc or find_compiler()
    if cc is None:
        raise RuntimeError("no C compiler found (tried $CC, gcc, cc)")
    tmp, digest = _compile_fresh(out, cc)
    try:
        _publish(tmp, digest, out)
    finally:
        if tmp.exists():
            tmp.unlink()
    return out


# -- backend selection ---------------------------------------------------------------------
@dataclass(frozen=True)
class BackendInfo:
    """Which backend evaluates the generated functions, and why.

    Attributes
    ----------
    name : "c" or "serialized"
    reason : str
    library : str or None
        The compiled library (C backend).
    requested : str
        ``RBTOOLS_BACKEND`` (or :func:`set_backend`): "auto", "c" or "serialized".
    """

    name: str
    reason: str
    library: str | None
    requested: str


_lock = threading.RLock()
#: info: the resolved BackendInfo; importer: the loaded (checked) library of the C backend
_state: dict = {"info": None, "importer": None, "requested": None, "generation": 0}


def _requested() -> str:
    req = _state["requested"] or os.environ.get("RBTOOLS_BACKEND", "auto") or "auto"
    if req not in ("auto", *BACKENDS):
        raise ValueError(f"RBTOOLS_BACKEND must be 'auto', 'c' or 'serialized', got {req!r}")
    return req


def _load_all() -> None:
    """The serialized backend: every function of the manifest loaded now (hash, name
    and signature checked), so an inconsistent ``generated/`` is refused whichever
    function is used first."""
    for name in manifest()["functions"]:
        function(name)


class _LibraryMismatch(Exception):
    """A compiled library that cannot be loaded or disagrees with the serialized functions."""


def _resolve() -> tuple[BackendInfo, ca.Importer | None]:
    """The backend to use and, for C, the loaded library: hash-checked against the
    record written when it was built, then every function checked against the
    serialized one (:func:`_self_check`).  A library that fails either is never used:
    it is recompiled into a new file (checked the same way before it replaces the old
    one); when that is impossible or fails too, ``auto`` falls back to the serialized
    functions with one WARNING and ``c`` raises."""
    req = _requested()
    if req == "serialized":
        _load_all()
        return BackendInfo("serialized", "requested", None, req), None
    c_source()  # kernels.c must match the manifest, even when its library is cached
    lib = library_path()
    digest, problem = _library_digest(lib)
    if problem is None:
        try:
            importer = _checked_library(lib, digest, lib)
            return BackendInfo("c", "compiled library found in the cache", str(lib), req), importer
        except _LibraryMismatch as exc:
            problem = str(exc)
    cc = find_compiler()
    if problem != "missing":
        # an older rbtools wrote no record: expected once after an upgrade, so INFO
        level = logging.INFO if problem == _NO_RECORD else logging.WARNING
        problem = f"{lib} {problem}"
        if cc is not None:
            log.log(level, "%s: recompiling it", problem)
    if cc is None:
        why = "no C compiler found (tried $CC, gcc, cc)"
        if problem != "missing":
            why = f"{problem}, and {why}"
        if req == "c":
            raise RuntimeError(f"RBTOOLS_BACKEND=c but {why}")
        if problem != "missing":
            log.warning("%s: using the serialized functions", why)
        _load_all()
        return BackendInfo("serialized", why, None, req), None
    try:
        tmp, digest = _compile_fresh(lib, cc)
    except (RuntimeError, OSError) as exc:
        if req == "c":
            raise
        log.warning("compiling %s failed, using the serialized functions: %s", C_FILE, exc)
        _load_all()
        return BackendInfo("serialized", f"compiling {C_FILE} failed: {exc}", None, req), None
    try:
        try:
            importer = _checked_library(tmp, digest, None)  # before it replaces anything
        except _LibraryMismatch as exc:
            why = f"{C_FILE} compiled with {Path(cc).name} {exc}"
            if req == "c":
                raise GeneratedArtifactError(f"RBTOOLS_BACKEND=c but {why}") from None
            log.warning("%s: using the serialized functions", why)
            _load_all()
            return BackendInfo("serialized", why, None, req), None
        try:
            _publish(tmp, digest, lib)
            _write_atomic(check_record(lib), json.dumps(_check_verdict(digest)) + "\n")
        except OSError as exc:  # still usable: the library is loaded
            log.warning("could not store the compiled library in %s: %s", lib.parent, exc)
    finally:
        if tmp.exists():
            tmp.unlink()
    return BackendInfo("c", f"compiled {C_FILE} with {Path(cc).name}", str(lib), req), importer


@functools.cache
def _checker_hash() -> str:
    """SHA-256 of this module's source: the self-check's code and probes."""
    return _sha256_file(__file__)


def _check_verdict(digest: str) -> dict:
    """What :func:`check_record` holds for a library with hash ``digest`` that passed
    :func:`_self_check` against the current ``generated/``."""
    return {
        "sha256": digest,
        "tables_sha256": manifest()["tables_sha256"],
        "casadi": ca.__version__,
        "checker": _checker_hash(),
    }


def _checked_library(path: Path, digest: str, lib: Path | None) -> ca.Importer:
    """Load the compiled library at ``path`` (hash-checked: ``digest``) and check it
    (:func:`_self_check`); raises :class:`_LibraryMismatch` if it fails.

    The check is deterministic: it depends only on the library's bytes, the serialized
    functions (hash-checked against the manifest, whose tables hash as recorded), CasADi
    and this module.  So when ``lib``'s :func:`check_record` says the same library
    passed it with the same of those, it is not repeated: the serialized files are only
    hash-checked (a few ms instead of about 0.1 s).  Otherwise it runs and, when it
    passes, the record is written."""
    try:
        importer = ca.Importer(str(path), "dll")
    except RuntimeError as exc:
        raise _LibraryMismatch(f"cannot be loaded: {' '.join(str(exc).split())[:300]}") from None
    verdict = _check_verdict(digest)
    if lib is not None:
        try:
            recorded = json.loads(check_record(lib).read_text(encoding="ascii"))
        except (OSError, UnicodeDecodeError, ValueError):
            recorded = None
        if recorded == verdict:
            for meta in manifest()["functions"].values():
                _checked_file(meta)  # the files the check relied on are still those
            return importer
    _self_check(importer)
    if lib is not None:
        try:
            _write_atomic(check_record(lib), json.dumps(verdict) + "\n")
        except OSError as exc:
            log.info("could not record the self-check of %s: %s", lib, exc)
    return importer


# -- the self-check: every function of the library against the serialized one ------------
#: probe input sets per function (deterministic; the last one wide, out of the valid
#: ranges, so that the status flags and the NaN paths are compared too), and the
#: agreement asked for
SELF_CHECK_PROBES = 4
SELF_CHECK_RTOL = 1e-12
#: the paper's geometry (L1, L2, L3, L4, r, gamma, beta; m, rad), around which the probes lie
_PROBE_GEOM = np.array([0.0725, 0.0725, 0.12646, 0.05623, 0.033, 1.5708, 2.0944])


def _probe_value(name: str, size: int, k: int, rng: np.random.Generator) -> np.ndarray:
    """Probe ``k`` of an input named ``name``: plausible values (finite outputs), or
    for the last probe wide ones (unreachable heights, angles past pi/2)."""
    u = rng.uniform
    wide = k == SELF_CHECK_PROBES - 1
    if name == "geom" and size == 7:
        return _PROBE_GEOM * (1 + u(-0.03, 0.03, 7))
    if name == "h":
        return u(0.0, 0.2 if wide else 0.02, size)
    if name in ("alpha", "angles"):
        return u(-2.0, 2.0, size) if wide else u(-0.25, 0.25, size)
    if name == "theta" and size == 2:
        return np.array([0.785, 0.42]) + u(-0.05, 0.05, 2)
    if name == "loads" and size == 3:
        return np.array([5.4, 0.52, 0.01]) * (1 + u(-0.1, 0.1, 3))
    if name == "spring":  # (M_k0, k, one_sided) or (k, one_sided); k = 0 in probe 0
        stiff = 0.0 if k == 0 else u(0.01, 0.2)
        vals = [u(0.0, 0.02), stiff, float(k % 2)] if size == 3 else [stiff, float(k % 2)]
        return np.array(vals[-size:])
    if name in ("M_k", "M_k0"):
        return u(-0.02, 0.02, size) if name == "M_k" else u(0.0, 0.02, size)
    if name == "T":
        return u(-0.5, 0.5, size)
    if name == "dpsi":
        return u(-0.1, 0.1, size)
    if name == "H":
        return u(0.0, 0.2 if wide else 0.04, size)
    if name == "flat" and size == 6:  # flat-ground loads fc + fs M_k0: (fc, fs)
        return np.array([1.8, 1.7, 1.9, -20.0, 40.0, -20.0]) * (1 + u(-0.1, 0.1, 6))
    if name == "signed":
        return np.array([float(k % 2)])
    return u(0.0, 1.0, size)


def probe_inputs(name: str) -> list[dict[str, np.ndarray]]:
    """The self-check's :data:`SELF_CHECK_PROBES` deterministic input sets of the
    generated function ``name`` (a hoisted row kernel's ``c`` evaluated by its
    ``<name>_consts`` from the same shared inputs)."""
    f = function(name)
    consts = manifest()["functions"][name].get("consts")
    probes = []
    for k in range(SELF_CHECK_PROBES):
        rng = np.random.default_rng([k, int(hashlib.sha256(name.encode()).hexdigest()[:8], 16)])
        p = {
            f.name_in(i): _probe_value(f.name_in(i), f.numel_in(i), k, rng)
            for i in range(f.n_in())
            if f.name_in(i) != "c" or not consts
        }
        if consts:
            fc = function(consts)
            p["c"] = np.asarray(fc(**{n: p[n] for n in fc.name_in()})["c"], dtype=float).ravel()
        probes.append(p)
    return probes


def _evaluate(f: ca.Function, args: list[np.ndarray], n: int) -> list[np.ndarray]:
    """``f`` on C-contiguous float64 ``args`` (one array per input, ``(n, size)``: a
    map's column ``j`` is row ``j``), through ``Function.buffer`` (no ``DM``); the
    outputs as ``(n, size)`` arrays."""
    fb, ev = f.buffer()
    for i, a in enumerate(args):
        fb.set_arg(i, memoryview(a))
    outs = [np.full((n, f.numel_out(i) // n), np.nan) for i in range(f.n_out())]
    for i, r in enumerate(outs):
        fb.set_res(i, memoryview(r))
    ev()
    if fb.ret() != 0:
        raise _LibraryMismatch(f"{f.name()} returned the error code {fb.ret()}")
    return outs


def _first_disagreement(want: np.ndarray, got: np.ndarray, scale: np.ndarray):
    """None when ``got`` equals ``want`` to :data:`SELF_CHECK_RTOL` (relative to each
    entry, or to ``scale``, the largest entry of its output, for entries near zero;
    NaN and infinities where ``want`` has them), else the (row, column) of the first
    entry that differs."""
    fin = np.isfinite(want)
    with np.errstate(invalid="ignore"):
        tol = SELF_CHECK_RTOL * np.maximum(np.maximum(np.abs(want), np.abs(got)), scale)
        same = (got == want) | (np.isnan(got) & np.isnan(want))
        ok = np.where(fin, np.abs(got - want) <= tol, same)
    if ok.all():
        return None
    return np.unravel_index(np.argmin(ok), ok.shape)


def _self_check(importer: ca.Importer) -> None:
    """Every function the runtime uses from the library, the scalar ones and the
    chunked maps ``map<n>_<row kernel>``, must reproduce the serialized function
    (``generated/<name>.casadi``, hash-checked) on :func:`probe_inputs` to
    :data:`SELF_CHECK_RTOL`, with the same input and output names and sizes; the maps on
    all ``n`` rows, row ``j`` taking probe ``j % SELF_CHECK_PROBES``.  Raises
    :class:`_LibraryMismatch` naming the function."""
    chunks = manifest()["c_code"]["chunks"]
    for name, meta in manifest()["functions"].items():
        ref = function(name)
        probes = probe_inputs(name)
        names_in = [ref.name_in(i) for i in range(ref.n_in())]
        names_out = [ref.name_out(i) for i in range(ref.n_out())]
        sizes_out = [ref.numel_out(i) for i in range(ref.n_out())]
        # one row per probe: the inputs (one (P, size) array per input) and all outputs'
        # entries side by side, and the largest finite entry of each output, per column
        args = [np.stack([np.ravel(p[a]) for p in probes]) for a in names_in]
        want = np.vstack(
            [np.hstack(_evaluate(ref, [a[k : k + 1] for a in args], 1)) for k in range(len(probes))]
        )
        output_of = np.repeat(np.arange(len(sizes_out)), sizes_out)  # column -> output
        finite = np.where(np.isfinite(want), np.abs(want), 0.0)
        scale = np.repeat(
            [finite[:, output_of == i].max(initial=0.0) for i in range(len(sizes_out))],
            sizes_out,
        )
        for n in [1, *(chunks if meta.get("row_inputs") else ())]:
            cname = name if n == 1 else f"map{n}_{name}"
            where = f"disagrees with generated/{meta['file']} on {cname}"
            try:
                fc = ca.external(cname, importer)
            except RuntimeError:
                raise _LibraryMismatch(
                    f"lacks the function {cname} of generated/{meta['file']}"
                ) from None
            sig_c = [(fc.name_in(i), fc.numel_in(i)) for i in range(fc.n_in())]
            sig_c += [(fc.name_out(i), fc.numel_out(i)) for i in range(fc.n_out())]
            sig = [(a, n * ref.numel_in(i)) for i, a in enumerate(names_in)]
            sig += [(a, n * m) for a, m in zip(names_out, sizes_out)]
            if sig_c != sig:
                raise _LibraryMismatch(f"{where}: inputs and outputs {sig_c} instead of {sig}")
            if n == 1:  # each probe on its own
                rows = np.arange(len(probes))
                got = scalar_c = np.vstack(
                    [np.hstack(_evaluate(fc, [a[k : k + 1] for a in args], 1)) for k in rows]
                )
            else:  # all n rows of the map, row j taking probe j % P
                rows = np.arange(n) % len(probes)
                got = np.hstack(_evaluate(fc, [np.ascontiguousarray(a[rows]) for a in args], n))
                if (got.view(np.int64) == scalar_c[rows].view(np.int64)).all():
                    continue  # the checked scalar kernel's numbers, bit for bit: fast path
            bad = _first_disagreement(want[rows], got, scale)
            if bad is not None:
                i, j = (int(x) for x in bad)
                out = names_out[output_of[j]]
                k = j - sum(sizes_out[: output_of[j]])
                raise _LibraryMismatch(
                    f"{where}: row {i} (probe {rows[i]}), {out}[{k}] = {float(got[i, j])!r} "
                    f"instead of {float(want[rows[i], j])!r}"
                )


def backend_info() -> BackendInfo:
    """The active backend (resolved, and if need be compiled and checked, on first use;
    then once per process, or per :func:`set_backend`)."""
    info = _state["info"]
    if info is None:
        with _lock:
            info = _state["info"]
            if info is None:
                info, importer = _resolve()
                log.info("rbtools backend: %s (%s)", info.name, info.reason)
                _state["importer"] = importer
                _state["info"] = info
    return info


def backend() -> str:
    """Name of the active backend: ``"c"`` (compiled ``generated/kernels.c``) or
    ``"serialized"`` (CasADi's virtual machine on ``generated/*.casadi``)."""
    return backend_info().name


def set_backend(name: str | None) -> BackendInfo:
    """Switch backend: ``"auto"``, ``"c"``, ``"serialized"``, or None for
    ``$RBTOOLS_BACKEND``.  Returns the new :func:`backend_info`."""
    if name is not None and name not in ("auto", *BACKENDS):
        raise ValueError(f"backend must be 'auto', 'c' or 'serialized', got {name!r}")
    with _lock:
        _state["requested"] = name
        _state["info"] = None
        _state["importer"] = None
        _state["generation"] += 1
        _kernel.cache_clear()
    return backend_info()


@functools.cache
def _kernel(name: str, n: int, backend_name: str) -> ca.Function:
    if name not in manifest()["functions"]:  # as function() says for the serialized ones
        raise GeneratedArtifactError(
            f"generated function {name!r} is not in the manifest: run `make derive`"
        )
    if backend_name == "c":  # the library _resolve loaded and checked
        backend_info()
        return ca.external(name if n == 1 else f"map{n}_{name}", _state["importer"])
    if n == 1:
        return function(name)
    # every input widened, as derive/export.py mapped(): shared inputs come tiled
    return function(name).map(n, "serial")


def kernel(name: str, n: int = 1) -> ca.Function:
    """The active backend's function ``name`` (``n == 1``) or its map over ``n`` rows
    (``n`` in ``manifest()['c_code']['chunks']``, row kernels only; every input
    widened to ``n`` columns, shared ones passed tiled)."""
    b = backend()
    with _load_lock:
        return _kernel(name, n, b)


# -- scalar evaluation with minimal overhead --------------------------------------------
class Scalar:
    """One generated function evaluated on a flat list of floats, in place.

    ``ev(values)`` writes ``values`` (all inputs' nonzeros, in input order) into a bound
    buffer, evaluates and returns all outputs' nonzeros as a list of floats.  One
    instance per thread (:func:`scalar`); not thread-safe by itself.
    """

    __slots__ = ("name", "names", "n_in", "n_out", "_in", "_out", "_fb", "_ev", "generation")

    def __init__(self, f: ca.Function, generation: int):
        self.name = f.name()
        self.names = tuple(f.name_in())
        sizes_in = [f.nnz_in(i) for i in range(f.n_in())]
        sizes_out = [f.nnz_out(i) for i in range(f.n_out())]
        self.n_in, self.n_out = sum(sizes_in), sum(sizes_out)
        self._in = np.zeros(self.n_in)
        self._out = np.zeros(self.n_out)
        self._fb, self._ev = f.buffer()
        k = 0
        for i, m in enumerate(sizes_in):
            self._fb.set_arg(i, memoryview(self._in[k : k + m]))
            k += m
        k = 0
        for i, m in enumerate(sizes_out):
            self._fb.set_res(i, memoryview(self._out[k : k + m]))
            k += m
        self.generation = generation

    def __call__(self, values) -> list[float]:
        self._in[:] = values
        self._ev()
        return self._out.tolist()

    def array(self, values) -> np.ndarray:
        """As calling it, the outputs as a new float array."""
        self._in[:] = values
        self._ev()
        return self._out.copy()

    def call(self, **inputs) -> list[float]:
        """Evaluate with named inputs (each a number or a sequence), checked against the
        function's input names; returns all outputs' nonzeros."""
        if len(inputs) != len(self.names) or any(n not in inputs for n in self.names):
            raise ValueError(
                f"generated function {self.name!r} takes inputs {list(self.names)}, "
                f"got {sorted(inputs)}"
            )
        flat = []
        for n in self.names:
            v = inputs[n]
            if isinstance(v, (int, float)):
                flat.append(v)
            else:
                flat.extend(v)
        return self(flat)


_tls = threading.local()


def scalar(name: str) -> Scalar:
    """This thread's :class:`Scalar` evaluator of ``name`` on the active backend."""
    try:
        ev = _tls.scalars[name]
        if ev.generation == _state["generation"]:
            return ev
    except AttributeError:
        _tls.scalars = {}
    except KeyError:
        pass
    gen = _state["generation"]
    ev = Scalar(kernel(name), gen)
    _tls.scalars[name] = ev
    return ev


# -- batch evaluation -------------------------------------------------------------------------
def threads(requested: int | None = None) -> int:
    """Worker threads for batch evaluation: ``requested`` (a batch function's
    ``threads=``), else ``$RBTOOLS_NUM_THREADS``, else the CPU count."""
    if requested is not None:
        if isinstance(requested, bool) or not isinstance(requested, int) or requested < 1:
            raise ValueError(f"threads must be a whole number >= 1, got {requested!r}")
        return requested
    env = os.environ.get("RBTOOLS_NUM_THREADS")
    if env:
        try:
            n = int(env)
        except ValueError:
            n = 0
        if n < 1:
            raise ValueError(f"RBTOOLS_NUM_THREADS must be a whole number >= 1, got {env!r}")
        return n
    return os.cpu_count() or 1


_pool: dict = {}


def _executor(n: int) -> concurrent.futures.ThreadPoolExecutor:
    ex = _pool.get(n)
    if ex is None:
        with _lock:
            ex = _pool.get(n)
            if ex is None:
                ex = concurrent.futures.ThreadPoolExecutor(n, thread_name_prefix="rbtools")
                _pool[n] = ex
    return ex


def _buffers(name: str, n: int):
    """This thread's (FunctionBuffer, evaluate) of the n-row kernel."""
    key = (name, n)
    try:
        cache = _tls.buffers
        if _tls.buffers_generation != _state["generation"]:
            raise AttributeError
    except AttributeError:
        cache = _tls.buffers = {}
        _tls.buffers_generation = _state["generation"]
    fb = cache.get(key)
    if fb is None:
        fb = cache[key] = kernel(name, n).buffer()
    return fb


def status_bits() -> dict[str, int]:
    """The status bits of the row kernels by name (``derive/export.py`` STATUS_BITS)."""
    return manifest()["c_code"]["status_bits"]


def step_geometry() -> dict:
    """``{"order", "on_top", "sign"}`` of the step phases (``derive/step.py``)."""
    return manifest()["step"]


def input_names(name: str) -> tuple[str, ...]:
    """The named inputs of generated function ``name``, as the manifest records them."""
    return tuple(manifest()["functions"][name]["inputs"])


_consts_cache: dict = {}


def _consts(name: str, shared: dict[str, np.ndarray]) -> np.ndarray:
    """``<name>_consts`` of the shared inputs (cached per input values: a rover's)."""
    ins, _ = _layout(name, _state["generation"])
    flat = np.concatenate([np.asarray(shared[nm], dtype=float).ravel() for nm, _ in ins])
    key = (name, _state["generation"], flat.tobytes())
    c = _consts_cache.get(key)
    if c is None:
        c = scalar(name).array(flat)
        c.setflags(write=False)
        if len(_consts_cache) > 4096:
            _consts_cache.clear()
        _consts_cache[key] = c
    return c


def _check_names(name: str, given) -> None:
    expected = set(input_names(name)) - {"c"}
    if set(given) != expected:
        missing = sorted(expected - set(given))
        unknown = sorted(set(given) - expected)
        raise ValueError(
            f"generated function {name!r} takes inputs {sorted(expected)}: "
            f"missing {missing}, unknown {unknown}"
        )


def evaluate_rows(
    name: str,
    shared: dict[str, np.ndarray],
    rows: dict[str, np.ndarray],
    n_rows: int,
    n_threads: int | None = None,
) -> dict[str, np.ndarray]:
    """Evaluate the row kernel ``name`` on ``n_rows`` rows, without copies.

    Parameters
    ----------
    name : a function of the manifest with ``row_inputs``
    shared : {input name: 1-D float64 array}, the inputs common to all rows (without
        ``c``: a hoisted kernel's ``<name>_consts`` is evaluated here)
    rows : {input name: C-contiguous float64 array of shape (n_rows, size), or (1, size)
        for one value in every row}
    n_rows : int
    n_threads : int, optional
        Worker threads (:func:`threads`): default ``$RBTOOLS_NUM_THREADS`` or the CPU count.

    Returns
    -------
    {output name: array of shape (n_rows, size), or (n_rows,) for size 1}

    The rows are cut into chunks of ``manifest()['c_code']['chunks']`` rows (then single
    rows); the largest chunks are shared among :func:`threads` workers (CasADi releases
    the GIL while it evaluates).
    """
    _check_names(name, [*shared, *rows])
    f = kernel(name)
    names_in = f.name_in()
    consts = manifest()["functions"][name].get("consts")
    if consts is not None:  # the shared-input-only parts, once per rover
        shared = {**shared, "c": _consts(consts, shared)}
    if n_rows == 1:
        return _evaluate_row(name, f, shared, rows)
    if n_rows >= SIMD_MIN_ROWS:
        lib = simd_library()
        if lib is not None and name in lib_kernels():
            return _evaluate_soa(lib, name, f, shared, rows, n_rows, n_threads)
    args = []
    for i, nm in enumerate(names_in):
        if nm in rows:
            a = rows[nm]
            if a.shape == (1, f.nnz_in(i)) and n_rows > 1:  # one value for every row
                a = np.ascontiguousarray(np.broadcast_to(a, (n_rows, f.nnz_in(i))), dtype=float)
            if a.shape != (n_rows, f.nnz_in(i)) or not a.flags.c_contiguous or a.dtype != float:
                raise ValueError(f"{nm} must be a C-contiguous float64 ({n_rows}, {f.nnz_in(i)})")
            args.append((True, a))
        else:
            a = np.ascontiguousarray(shared[nm], dtype=float).ravel()
            if a.size != f.nnz_in(i):
                raise ValueError(f"{nm} must have {f.nnz_in(i)} entries, got {a.size}")
            args.append((False, a))
    outs = {}
    for i, nm in enumerate(f.name_out()):
        m = f.nnz_out(i)
        outs[nm] = np.empty((n_rows, m) if m > 1 else n_rows)
    res = list(outs.values())
    chunks = [*manifest()["c_code"]["chunks"], 1]

    tiled: dict[int, list] = {}  # shared inputs repeated `size` times, once per batch
    for size in chunks:
        if size <= n_rows:
            tiled[size] = [None if is_row else np.tile(a, size) for is_row, a in args]

    def run(size: int, starts) -> None:
        """Evaluate the ``size``-row kernel on the chunks starting at ``starts``."""
        fb, ev = _buffers(name, size)
        for i, (is_row, _a) in enumerate(args):
            if not is_row:
                fb.set_arg(i, memoryview(tiled[size][i]))
        for k in starts:
            for i, (is_row, a) in enumerate(args):
                if is_row:
                    fb.set_arg(i, memoryview(a[k : k + size]))
            for i, r in enumerate(res):
                fb.set_res(i, memoryview(r[k : k + size]))
            ev()
            if fb.ret() != 0:
                raise RuntimeError(f"{name} failed on rows {k}..{k + size - 1}")

    big = chunks[0]
    n_big = n_rows // big
    n_workers = min(threads(n_threads), n_big)
    if n_workers > 1:
        # dynamic schedule: each worker takes the next big chunk (next() on a shared
        # iterator is atomic under the GIL), so a core busy with another process does
        # not hold the others back
        todo = iter(range(0, n_big * big, big))
        futs = [_executor(n_workers).submit(run, big, todo) for _ in range(n_workers)]
        for fu in futs:
            fu.result()
        k = n_big * big
        rest = chunks[1:]
    else:
        k, rest = 0, chunks
    for size in rest:
        m = (n_rows - k) // size
        if m:
            run(size, range(k, k + m * size, size))
            k += m * size
    return outs


@functools.cache
def _layout(name: str, generation: int) -> tuple[tuple, tuple]:
    """``((input name, size), ...), ((output name, size), ...)`` of the active kernel."""
    f = kernel(name)
    return (
        tuple((f.name_in(i), f.nnz_in(i)) for i in range(f.n_in())),
        tuple((f.name_out(i), f.nnz_out(i)) for i in range(f.n_out())),
    )


def _evaluate_row(name: str, f: ca.Function, shared: dict, rows: dict) -> dict[str, np.ndarray]:
    """:func:`evaluate_rows` for one row, on this thread's scalar evaluator."""
    ins, outs = _layout(name, _state["generation"])
    vals = []
    for nm, m in ins:
        a = np.asarray(rows[nm] if nm in rows else shared[nm], dtype=float).ravel()
        if a.size != m:
            raise ValueError(f"{nm} must have {m} entries, got {a.size}")
        vals.append(a)
    out = scalar(name).array(np.concatenate(vals))
    res, k = {}, 0
    for nm, m in outs:
        res[nm] = out[k : k + m].reshape(1, m) if m > 1 else out[k : k + 1]
        k += m
    return res


# -- the vectorised row kernels (generated/kernels_simd.c) ------------------------------------
#: batches of at least this many rows use the vectorised kernels when they are available
SIMD_MIN_ROWS = 64
_SIMD_CHUNK = 8192
_simd_state: dict = {}


def lib_kernels() -> frozenset:
    """The row kernels ``generated/kernels_simd.c`` provides."""
    return frozenset(manifest()["c_code"].get("simd", {}).get("kernels", ()))


def _probe_rows(f: ca.Function, row_names, n: int = 33) -> dict[str, np.ndarray]:
    """Deterministic probe rows for the check of a vectorised kernel: plausible values,
    and a last row out of reach (NaN and status paths)."""
    rng = np.random.default_rng(12345)
    ranges = {"h": (0.0, 0.05), "alpha": (-0.3, 0.3), "H": (0.01, 0.09), "M_k0": (-0.02, 0.05)}
    rows = {}
    for nm in row_names:
        lo, hi = ranges.get(nm, (0.0, 1.0))
        a = rng.uniform(lo, hi, (n, f.nnz_in(f.index_in(nm))))
        a[-1] = 0.5 if nm in ("h", "H") else a[-1]
        rows[nm] = np.ascontiguousarray(a)
    return rows


def _probe_shared(f: ca.Function) -> dict[str, np.ndarray]:
    values = {
        "geom": [0.0725, 0.0725, 0.12646, 0.05623, 0.033, 1.5708, 2.0944],
        "loads": [4.905, 0.51, 0.002],
        "spring": [0.01, 0.02, 0.0],
        "cohesion": [0.05],
        "flat": [1.8, 1.7, 1.9, -20.0, 40.0, -20.0],
        "signed": [0.0],
    }
    out = {}
    for i in range(f.n_in()):
        nm = f.name_in(i)
        if nm in values:
            v = np.array(values[nm], dtype=float)[: f.nnz_in(i)]
            if nm == "spring" and f.nnz_in(i) == 2:  # (k, one_sided) of the step kernels
                v = np.array([0.02, 0.0])
            out[nm] = v
    return out


def _check_simd(lib) -> str | None:
    """None when every vectorised kernel matches the serialized function on probe rows
    (1e-12 relative, NaN where it is NaN), else which one does not."""
    for name in sorted(lib_kernels()):
        f = function(name)
        row_names = manifest()["functions"][name]["row_inputs"]
        shared = _probe_shared(f)
        consts = manifest()["functions"][name].get("consts")
        if consts is not None:
            shared["c"] = _consts(consts, shared)
        rows = _probe_rows(f, row_names)
        n = next(iter(rows.values())).shape[0]
        got = _evaluate_soa(lib, name, f, shared, rows, n, 1)
        for k in range(n):
            args = {nm: (rows[nm][k] if nm in rows else shared[nm]) for nm in f.name_in()}
            ref = f(**args)
            for nm, v in ref.items():
                want = np.asarray(v, dtype=float).ravel()
                have = np.atleast_1d(got[nm][k]).ravel()
                both_nan = np.isnan(want) & np.isnan(have)
                close = np.abs(have - want) <= 1e-12 * np.maximum(1.0, np.abs(want))
                if not np.all(both_nan | close):
                    return f"{name} output {nm} differs from generated/{name}.casadi at row {k}"
    return None


def simd_library():
    """The vectorised kernels for this machine, or None (disabled by
    ``RBTOOLS_SIMD=off``, the serialized backend, no compiler, a failed compile or a
    failed check: then a WARNING says why, once)."""
    gen = _state["generation"]
    if _simd_state.get("generation") == gen:
        return _simd_state.get("lib")
    with _lock:
        if _simd_state.get("generation") == gen:
            return _simd_state.get("lib")
        lib, why = None, None
        meta = manifest()["c_code"].get("simd")
        if os.environ.get("RBTOOLS_SIMD", "auto") == "off":
            why = "RBTOOLS_SIMD=off"
        elif meta is None:
            why = "the manifest lists no vectorised kernels"
        elif backend() != "c":
            why = f"the {backend()} backend"
        else:
            try:
                lib, why = _load_simd(meta)
            except (OSError, RuntimeError, GeneratedArtifactError) as exc:
                lib, why = None, str(exc)
        if lib is None and why and not why.startswith(("RBTOOLS_SIMD", "the serialized")):
            log.warning("vectorised kernels not used: %s", why)
        _simd_state.update(generation=gen, lib=lib, why=why)
        return lib


def _load_simd(meta):
    src = _checked_file(meta)
    cc = find_compiler()
    if cc is None:
        return None, "no C compiler found"
    path = vector_kernels.library_path(src, meta["sha256"], cache_dir())
    if not vector_kernels.intact(path):
        vector_kernels.build(src, path, cc)
    lib = vector_kernels.Library(path)
    # the check depends only on the library's bytes, the generated functions and CasADi:
    # a pass is recorded beside the library, so later processes only hash
    stamp = hashlib.sha256(
        "\n".join([vector_kernels.digest(path), manifest().get("tables_sha256", ""),
                   ca.__version__]).encode()
    ).hexdigest()  # fmt: skip
    record = path.with_suffix(".so.checked")
    if not (record.is_file() and record.read_text().strip() == stamp):
        why = _check_simd(lib)
        if why is not None:
            return None, why
        tmp = record.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(stamp + "\n")
        os.replace(tmp, record)
    return lib, None


def _evaluate_soa(lib, name, f, shared, rows, n_rows, n_threads) -> dict[str, np.ndarray]:
    """:func:`evaluate_rows` on the vectorised kernel ``<name>_soa``: columns in, columns
    out (the outputs are views (n, m) of (m, n) arrays).

    A row input of shape ``(n_rows, 1)`` (or a contiguous column of a wider one) is read
    in place; the strided columns of a wider one are copied chunk by chunk into buffers
    that stay in cache (one set per worker); one of shape ``(1, size)`` is one value for
    every row.  The rows past the last multiple of the vector width run padded with
    copies of the last row, so that every row runs through the same vector code
    wherever it stands in the batch."""
    pad = vector_kernels.PAD
    n_main = n_rows - n_rows % pad
    chunk = min(_SIMD_CHUNK, max(n_main, pad))
    sh, cols, fixed, tail = [], [], [], []
    strided = []  # (index in cols, the strided column)
    for i, nm in enumerate(f.name_in()):
        m = f.nnz_in(i)
        if nm in rows:
            a = np.asarray(rows[nm], dtype=float)
            if a.shape == (1, m) and n_rows > 1:  # one value for every row
                for v in a[0]:
                    cols.append(np.full(chunk, v))
                    tail.append(np.full(pad, v))
                    fixed.append(True)
                continue
            if a.shape != (n_rows, m):
                raise ValueError(f"{nm} must have shape ({n_rows}, {m}) or (1, {m})")
            t = a.T if m > 1 or not a.flags.c_contiguous else a.reshape(1, n_rows)
            for c in t:
                if c.flags.c_contiguous:
                    cols.append(c)
                    fixed.append(False)
                else:  # filled from c for each chunk (a buffer read from its start)
                    strided.append((len(cols), c))
                    cols.append(None)
                    fixed.append(True)
                last = np.full(pad, c[-1])
                last[: n_rows - n_main] = c[n_main:]
                tail.append(last)
        else:
            a = np.ascontiguousarray(shared[nm], dtype=float).ravel()
            if a.size != f.nnz_in(i):
                raise ValueError(f"{nm} must have {f.nnz_in(i)} entries, got {a.size}")
            sh.append(a)
    sh = np.concatenate(sh) if sh else np.zeros(1)
    res, out_cols = {}, []
    for i, nm in enumerate(f.name_out()):
        m = f.nnz_out(i)
        arr = np.empty((m, n_rows))
        out_cols.extend(arr)
        res[nm] = arr[0] if m == 1 else arr.T
    starts = list(range(0, n_main, chunk))
    n_workers = min(threads(n_threads), len(starts))

    def runner():
        """``run(k)``: rows ``k : k + chunk`` (this worker's buffers for the strided
        columns)."""
        mine = list(cols)
        for j, _ in strided:
            mine[j] = np.empty(chunk)
        run = lib.bind(name, sh, mine, out_cols, fixed)

        def one(k):
            stop = min(n_main, k + chunk)
            for j, c in strided:
                mine[j][: stop - k] = c[k:stop]
            run(k, stop)

        return one

    if n_workers > 1:
        todo = iter(starts)

        def work():
            one = runner()
            for k in todo:
                one(k)

        for fu in [_executor(n_workers).submit(work) for _ in range(n_workers)]:
            fu.result()
    elif starts:
        one = runner()
        for k in starts:
            one(k)
    if n_main < n_rows:  # the last rows, padded
        outs_tail = [np.empty(pad) for _ in out_cols]
        lib.call(name, sh, tail, outs_tail, 0, pad)
        for o, t in zip(out_cols, outs_tail):
            o[n_main:] = t[: n_rows - n_main]
    return res
