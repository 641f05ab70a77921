"""Evaluating the generated functions on the active backend
(:mod:`rbtools.kernels.backends`): one call at a time with minimal overhead
(:func:`scalar`), or many rows at once without copies (:func:`evaluate_rows`: the
chunked maps of ``kernels.c`` over worker threads, or the vectorised row kernels of
``generated/kernels_simd.c``, :func:`simd_library`).

Both are called through ``Function.buffer()`` on caller-owned numpy memory (no ``DM``
conversion).  The runtime never imports SymPy.  The checks of ``generated/`` and of the
compiled libraries happen once, when the backend is resolved
(:mod:`rbtools.kernels.artifacts`, :mod:`rbtools.kernels.compile`) or the vectorised
kernels are first loaded (:func:`simd_library`); the calls themselves check nothing.
"""

from __future__ import annotations

import concurrent.futures
import functools
import hashlib
import logging
import os
import threading

import casadi as ca
import numpy as np

from rbtools.kernels import simd as vector_kernels
from rbtools.kernels.artifacts import checked_file, function, manifest
from rbtools.kernels.backends import backend, generation, kernel
from rbtools.kernels.compile import PROBE_DESIGN, cache_dir, find_compiler
from rbtools.kernels.freshness import GeneratedArtifactError

log = logging.getLogger("rbtools")

_lock = threading.RLock()  # the worker pools and the vectorised kernels' state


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
        if ev.generation == generation():
            return ev
    except AttributeError:
        _tls.scalars = {}
    except KeyError:
        pass
    gen = generation()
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
        if _tls.buffers_generation != generation():
            raise AttributeError
    except AttributeError:
        cache = _tls.buffers = {}
        _tls.buffers_generation = generation()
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
    ins, _ = _layout(name, generation())
    flat = np.concatenate([np.asarray(shared[nm], dtype=float).ravel() for nm, _ in ins])
    key = (name, generation(), flat.tobytes())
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
    consts = manifest()["functions"][name].get("consts")
    if consts is not None:  # the shared-input-only parts, once per rover
        shared = {**shared, "c": _consts(consts, shared)}
    if n_rows == 1:
        return _evaluate_row(name, f, shared, rows)
    if n_rows >= SIMD_MIN_ROWS:
        lib = simd_library()
        if lib is not None and name in lib_kernels():
            return _evaluate_soa(lib, name, f, shared, rows, n_rows, n_threads)
    args = _chunk_args(f, shared, rows, n_rows)
    outs = _row_outputs(f, n_rows)
    _run_chunks(name, args, list(outs.values()), n_rows, n_threads)
    return outs


def _chunk_args(f: ca.Function, shared: dict, rows: dict, n_rows: int) -> list[tuple]:
    """The inputs of the chunked maps in input order: ``(True, rows array (n_rows,
    size))`` for a row input (one of shape ``(1, size)`` repeated in every row), ``(False,
    flat array (size,))`` for a shared one; each checked for its shape."""
    args = []
    for i, nm in enumerate(f.name_in()):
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
    return args


def _row_outputs(f: ca.Function, n_rows: int) -> dict[str, np.ndarray]:
    """``{output name: empty array (n_rows, size), or (n_rows,) for size 1}``."""
    outs = {}
    for i, nm in enumerate(f.name_out()):
        m = f.nnz_out(i)
        outs[nm] = np.empty((n_rows, m) if m > 1 else n_rows)
    return outs


def _run_chunks(name: str, args: list[tuple], res: list, n_rows: int, n_threads) -> None:
    """Fill the output arrays ``res`` from the inputs ``args`` (:func:`_chunk_args`) with
    the chunked maps of ``name``: the largest chunks shared among the workers, the rest
    of the rows in smaller chunks on this thread."""
    chunks = [*manifest()["c_code"]["chunks"], 1]
    run = _chunk_runner(name, args, res, chunks, n_rows)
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


def _chunk_runner(name: str, args: list[tuple], res: list, chunks: list[int], n_rows: int):
    """``run(size, starts)``: evaluate the ``size``-row map of ``name`` on the chunks of
    rows starting at ``starts``, on this thread's buffers."""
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

    return run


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
    ins, outs = _layout(name, generation())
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
    ranges = {
        "h": (0.0, 0.05),
        "alpha": (-0.3, 0.3),
        "H": (0.01, 0.09),
        "M_k0": (-0.02, 0.05),
        "theta": (0.97 * PROBE_DESIGN, 1.03 * PROBE_DESIGN),
        "wl": ([4.4, 0.45], [5.4, 0.55]),
    }
    rows = {}
    for nm in row_names:
        lo, hi = ranges.get(nm, (0.0, 1.0))
        a = rng.uniform(lo, hi, (n, f.nnz_in(f.index_in(nm))))
        a = np.round(a) if nm == "one_sided" else a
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
    gen = generation()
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
    src = checked_file(meta)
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
    sh, cols = _soa_inputs(f, shared, rows, n_rows, chunk)
    res, out_cols = _soa_outputs(f, n_rows)
    starts = list(range(0, n_main, chunk))
    n_workers = min(threads(n_threads), len(starts))
    if n_workers > 1:
        todo = iter(starts)

        def work():
            one = _soa_runner(lib, name, sh, cols, out_cols, chunk, n_main)
            for k in todo:
                one(k)

        for fu in [_executor(n_workers).submit(work) for _ in range(n_workers)]:
            fu.result()
    elif starts:
        one = _soa_runner(lib, name, sh, cols, out_cols, chunk, n_main)
        for k in starts:
            one(k)
    if n_main < n_rows:  # the last rows, padded
        outs_tail = [np.empty(pad) for _ in out_cols]
        lib.call(name, sh, cols.tail, outs_tail, 0, pad)
        for o, t in zip(out_cols, outs_tail):
            o[n_main:] = t[: n_rows - n_main]
    return res


class _Columns:
    """The input columns of a vectorised kernel call (:func:`_soa_inputs`).

    ``cols`` (one per input nonzero, in input order): a contiguous column of the rows
    read in place, a column of ``chunk`` equal values, or None for a strided column
    (``strided`` holds ``(index in cols, the column)``, copied chunk by chunk into a
    worker's buffer); ``fixed``: whether the kernel reads the column from its start
    (not at the row offset); ``tail``: the last rows' values padded to the vector width
    with copies of the last row."""

    __slots__ = ("cols", "fixed", "tail", "strided")

    def __init__(self, cols: list, fixed: list, tail: list, strided: list):
        self.cols, self.fixed, self.tail, self.strided = cols, fixed, tail, strided


def _soa_inputs(f: ca.Function, shared: dict, rows: dict, n_rows: int, chunk: int):
    """``(sh, columns)``: the shared inputs concatenated (float64 (n,), a zero when there
    are none) and the :class:`_Columns` of the row inputs, each input checked for its
    shape."""
    pad = vector_kernels.PAD
    n_main = n_rows - n_rows % pad
    sh, cols, fixed, tail, strided = [], [], [], [], []
    for i, nm in enumerate(f.name_in()):
        m = f.nnz_in(i)
        if nm not in rows:
            a = np.ascontiguousarray(shared[nm], dtype=float).ravel()
            if a.size != f.nnz_in(i):
                raise ValueError(f"{nm} must have {f.nnz_in(i)} entries, got {a.size}")
            sh.append(a)
            continue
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
    sh = np.concatenate(sh) if sh else np.zeros(1)
    return sh, _Columns(cols, fixed, tail, strided)


def _soa_outputs(f: ca.Function, n_rows: int) -> tuple[dict[str, np.ndarray], list]:
    """``(res, out_cols)``: each output a view (n_rows, size), or (n_rows,) for size 1,
    of a (size, n_rows) array whose rows are the output columns ``out_cols``."""
    res, out_cols = {}, []
    for i, nm in enumerate(f.name_out()):
        m = f.nnz_out(i)
        arr = np.empty((m, n_rows))
        out_cols.extend(arr)
        res[nm] = arr[0] if m == 1 else arr.T
    return res, out_cols


def _soa_runner(lib, name: str, sh, cols: _Columns, out_cols: list, chunk: int, n_main: int):
    """``one(k)``: rows ``k : k + chunk`` of the vectorised kernel ``name`` (this
    worker's buffers for the strided columns)."""
    mine = list(cols.cols)
    for j, _ in cols.strided:
        mine[j] = np.empty(chunk)
    run = lib.bind(name, sh, mine, out_cols, cols.fixed)

    def one(k):
        stop = min(n_main, k + chunk)
        for j, c in cols.strided:
            mine[j][: stop - k] = c[k:stop]
        run(k, stop)

    return one
