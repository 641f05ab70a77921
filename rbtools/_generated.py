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

#: ``generated/`` of the checkout, or its copy in the installed package (rbtools._resources)
GENERATED_DIR = data_dir("generated")
C_FILE = "kernels.c"
#: compiler flags; no -ffast-math (NaN flags and agreement with the serialized
#: functions), no -march=native (the same numbers on every machine)
CFLAGS = ("-O2", "-fPIC", "-shared")
BACKENDS = ("c", "serialized")

log = logging.getLogger("rbtools")


class GeneratedArtifactError(RuntimeError):
    """``generated/`` is missing, incomplete or inconsistent: run ``make derive``."""


@functools.lru_cache(maxsize=1)
def manifest() -> dict:
    path = GENERATED_DIR / "manifest.json"
    if not path.is_file():
        raise GeneratedArtifactError(f"{path} is missing: run `make derive`")
    return json.loads(path.read_text())


def _checked_file(meta: dict) -> Path:
    """The file of a manifest entry (``{"file": ..., "sha256": ...}``), present and with
    the recorded hash."""
    path = GENERATED_DIR / meta["file"]
    if not path.is_file():
        raise GeneratedArtifactError(f"{path} is missing: run `make derive`")
    if hashlib.sha256(path.read_bytes()).hexdigest() != meta["sha256"]:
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
    return ca.Function.load(str(_checked_file(meta)))


def function(name: str) -> ca.Function:
    """The generated CasADi function ``name`` (serialized, loaded once, hash-checked)."""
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


def compile_c(cache: Path | None = None, cc: str | None = None) -> Path:
    """Compile ``generated/kernels.c`` into the cache (if not already there) and return
    the library's path.

    Raises
    ------
    GeneratedArtifactError
        for a missing or edited ``kernels.c``.
    RuntimeError
        when no compiler is found or the compile fails (with the compiler's output).
    """
    src = c_source()
    out = library_path(cache)
    if out.is_file():
        return out
    cc = cc or find_compiler()
    if cc is None:
        raise RuntimeError("no C compiler found (tried $CC, gcc, cc)")
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.stem + "-", suffix=".so.tmp", dir=out.parent)
    os.close(fd)
    try:
        cmd = [cc, *CFLAGS, str(src), "-o", tmp, "-lm"]
        log.info("compiling %s -> %s (%s)", src, out, " ".join(cmd))
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr.strip()}")
        os.replace(tmp, out)  # atomic: concurrent compiles both end with a whole file
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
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
_state: dict = {"info": None, "requested": None, "generation": 0}


def _requested() -> str:
    req = _state["requested"] or os.environ.get("RBTOOLS_BACKEND", "auto") or "auto"
    if req not in ("auto", *BACKENDS):
        raise ValueError(f"RBTOOLS_BACKEND must be 'auto', 'c' or 'serialized', got {req!r}")
    return req


def _resolve() -> BackendInfo:
    req = _requested()
    if req == "serialized":
        return BackendInfo("serialized", "requested", None, req)
    lib = library_path()
    if lib.is_file():
        why = "compiled library found in the cache"
    else:
        cc = find_compiler()
        if cc is None:
            if req == "c":
                raise RuntimeError("RBTOOLS_BACKEND=c but no C compiler found (tried $CC, gcc, cc)")
            return BackendInfo("serialized", "no C compiler found (tried $CC, gcc, cc)", None, req)
        try:
            lib = compile_c(cc=cc)
        except (RuntimeError, OSError) as exc:
            if req == "c":
                raise
            log.warning("compiling %s failed, using the serialized functions: %s", C_FILE, exc)
            return BackendInfo("serialized", f"compiling {C_FILE} failed: {exc}", None, req)
        why = f"compiled {C_FILE} with {Path(cc).name}"
    _self_check(lib)
    return BackendInfo("c", why, str(lib), req)


def _self_check(lib: Path) -> None:
    """The compiled ``pose`` must reproduce the serialized one (a stale or foreign
    library would not)."""
    args = {
        "geom": [0.0725, 0.0725, 0.12646, 0.05623, 0.033, 1.5708, 2.0944],
        "h": [0, 0.01, 0.02],
        "alpha": [0, 0, 0.1],
    }
    a = function("pose")(**args)
    b = ca.external("pose", _importer(str(lib)))(**args)
    for u, v in zip(a.values(), (b[k] for k in a)):
        if not np.allclose(np.asarray(u), np.asarray(v), rtol=1e-13, atol=1e-15):
            raise GeneratedArtifactError(
                f"{lib} disagrees with generated/pose.casadi: delete it and run `make derive`"
            )


@functools.cache
def _importer(path: str) -> ca.Importer:
    return ca.Importer(path, "dll")


def backend_info() -> BackendInfo:
    """The active backend (resolved, and if need be compiled, on first use)."""
    info = _state["info"]
    if info is None:
        with _lock:
            info = _state["info"]
            if info is None:
                info = _resolve()
                log.info("rbtools backend: %s (%s)", info.name, info.reason)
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
        _state["generation"] += 1
        _kernel.cache_clear()
    return backend_info()


@functools.cache
def _kernel(name: str, n: int, backend_name: str) -> ca.Function:
    if n == 1:
        if backend_name == "c":
            return ca.external(name, _importer(backend_info().library))
        return function(name)
    if backend_name == "c":
        return ca.external(f"map{n}_{name}", _importer(backend_info().library))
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
def threads() -> int:
    """Worker threads for batch evaluation: ``$RBTOOLS_THREADS``, else the CPU count."""
    env = os.environ.get("RBTOOLS_THREADS")
    if env:
        n = int(env)
        if n < 1:
            raise ValueError(f"RBTOOLS_THREADS must be >= 1, got {env!r}")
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
    fc = kernel(name)
    flat = tuple(x for nm in fc.name_in() for x in np.asarray(shared[nm], dtype=float).ravel())
    key = (name, _state["generation"], flat)
    c = _consts_cache.get(key)
    if c is None:
        c = np.array(scalar(name)(flat))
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
    name: str, shared: dict[str, np.ndarray], rows: dict[str, np.ndarray], n_rows: int
) -> dict[str, np.ndarray]:
    """Evaluate the row kernel ``name`` on ``n_rows`` rows, without copies.

    Parameters
    ----------
    name : a function of the manifest with ``row_inputs``
    shared : {input name: 1-D float64 array}, the inputs common to all rows (without
        ``c``: a hoisted kernel's ``<name>_consts`` is evaluated here)
    rows : {input name: C-contiguous float64 array of shape (n_rows, size)}
    n_rows : int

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
    args = []
    for i, nm in enumerate(names_in):
        if nm in rows:
            a = rows[nm]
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
    n_workers = min(threads(), n_big)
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


def _evaluate_row(name: str, f: ca.Function, shared: dict, rows: dict) -> dict[str, np.ndarray]:
    """:func:`evaluate_rows` for one row, on this thread's scalar evaluator."""
    vals = []
    for i, nm in enumerate(f.name_in()):
        a = np.asarray(rows[nm] if nm in rows else shared[nm], dtype=float).ravel()
        if a.size != f.nnz_in(i):
            raise ValueError(f"{nm} must have {f.nnz_in(i)} entries, got {a.size}")
        vals.append(a)
    out = np.array(scalar(name)(np.concatenate(vals)))
    res, k = {}, 0
    for i, nm in enumerate(f.name_out()):
        m = f.nnz_out(i)
        res[nm] = out[k : k + m].reshape(1, m) if m > 1 else out[k : k + 1]
        k += m
    return res
