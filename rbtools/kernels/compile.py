"""The C backend's library: ``generated/kernels.c`` compiled by a C compiler into a
cache, its hash recorded, checked against the serialized functions and loaded.

* :func:`compile_c`: ``kernels.c`` (hash-checked) compiled into the cache
  (:func:`cache_dir`: ``$RBTOOLS_CACHE_DIR``, default ``$XDG_CACHE_HOME/rbtools`` or
  ``~/.cache/rbtools``), named by the SHA-256 of the C file, the compiler flags and the
  platform (:func:`library_path`).  ``make derive`` calls it; otherwise the C backend's
  first use compiles (:func:`load_library`).
* :func:`load_library`: the library the C backend uses (:mod:`rbtools.kernels.backends`).
  It is loaded only when it hashes as recorded beside it when it was built
  (:func:`hash_record`; a truncated library would kill the process with SIGBUS), and on
  its first load every function it exports, maps included, is compared with the
  serialized ones (:func:`_self_check`; the pass is recorded, :func:`check_record`).  A
  library that fails is recompiled into a new file, checked before it replaces the old
  one; when that is impossible or fails too, :class:`NoLibrary` says why (and the
  serialized functions are used).
"""

from __future__ import annotations

import functools
import hashlib
import json
import logging
import os
import platform
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from rbtools.kernels.artifacts import c_source, checked_file, function, manifest
from rbtools.kernels.freshness import GeneratedArtifactError

C_FILE = "kernels.c"
#: compiler flags; no -ffast-math (NaN flags and agreement with the serialized
#: functions), no -march=native (the same numbers on every machine)
CFLAGS = ("-O2", "-fPIC", "-shared")

log = logging.getLogger("rbtools")


# -- compile once into a cache -------------------------------------------------------------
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


# -- the library the C backend uses ----------------------------------------------------------
class NoLibrary(Exception):
    """No compiled library can be used; the message says why (the caller uses the
    serialized functions)."""


class _LibraryMismatch(Exception):
    """A compiled library that cannot be loaded or disagrees with the serialized functions."""


def load_library(strict: bool = False) -> tuple[ca.Importer, Path, str]:
    """The compiled library of the current ``kernels.c``, loaded and checked:
    ``(importer, path, how it was had)``.

    The cached library is used when it hashes as recorded beside it when it was built
    (:func:`hash_record`) and passes the self-check (:func:`_checked_library`).  A
    library that fails either is never used: it is recompiled into a new file (checked
    the same way before it replaces the old one).  When that is impossible or fails too,
    ``strict`` (``RBTOOLS_BACKEND=c``) raises (:class:`RuntimeError`, or
    :class:`GeneratedArtifactError` for a library that disagrees), else one WARNING and
    :class:`NoLibrary` naming why.
    """
    c_source()  # kernels.c must match the manifest, even when its library is cached
    lib = library_path()
    digest, problem = _library_digest(lib)
    if problem is None:
        try:
            importer = _checked_library(lib, digest, lib)
            return importer, lib, "compiled library found in the cache"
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
        if strict:
            raise RuntimeError(f"RBTOOLS_BACKEND=c but {why}")
        if problem != "missing":
            log.warning("%s: using the serialized functions", why)
        raise NoLibrary(why)
    try:
        tmp, digest = _compile_fresh(lib, cc)
    except (RuntimeError, OSError) as exc:
        if strict:
            raise
        log.warning("compiling %s failed, using the serialized functions: %s", C_FILE, exc)
        raise NoLibrary(f"compiling {C_FILE} failed: {exc}") from None
    try:
        try:
            importer = _checked_library(tmp, digest, None)  # before it replaces anything
        except _LibraryMismatch as exc:
            why = f"{C_FILE} compiled with {Path(cc).name} {exc}"
            if strict:
                raise GeneratedArtifactError(f"RBTOOLS_BACKEND=c but {why}") from None
            log.warning("%s: using the serialized functions", why)
            raise NoLibrary(why) from None
        try:
            _publish(tmp, digest, lib)
            _write_atomic(check_record(lib), json.dumps(_check_verdict(digest)) + "\n")
        except OSError as exc:  # still usable: the library is loaded
            log.warning("could not store the compiled library in %s: %s", lib.parent, exc)
    finally:
        if tmp.exists():
            tmp.unlink()
    return importer, lib, f"compiled {C_FILE} with {Path(cc).name}"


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
                checked_file(meta)  # the files the check relied on are still those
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
#: a design vector ``theta`` of the design kernels: the geometry, e (m), the spring's
#: preload (N*m) and stiffness (N*m/rad)
PROBE_DESIGN = np.r_[_PROBE_GEOM, 0.002, 0.01, 0.02]


def _probe_spring(size: int, k: int, u) -> np.ndarray:
    """A spring input: (M_k0 N*m, k N*m/rad, one_sided) or (k, one_sided); k = 0 in
    probe 0."""
    stiff = 0.0 if k == 0 else u(0.01, 0.2)
    vals = [u(0.0, 0.02), stiff, float(k % 2)] if size == 3 else [stiff, float(k % 2)]
    return np.array(vals[-size:])


def _probe_angles(size: int, k: int, wide: bool, u) -> np.ndarray:
    """Angles (rad): within +-0.25, or +-2 (past pi/2) in the wide probe."""
    return u(-2.0, 2.0, size) if wide else u(-0.25, 0.25, size)


def _probe_theta(size: int, k: int, wide: bool, u) -> np.ndarray:
    """A ``theta`` input: a design (:data:`PROBE_DESIGN`, the design kernels') or the
    link angles (theta1, theta4) (rad); uniform in [0, 1) for another size."""
    if size == PROBE_DESIGN.size:
        return PROBE_DESIGN * (1 + u(-0.03, 0.03, size))
    if size == 2:
        return np.array([0.785, 0.42]) + u(-0.05, 0.05, 2)
    return u(0.0, 1.0, size)


#: the probes of the inputs by name: (the size they apply to, None for any; ``probe(size,
#: k, wide, u)``, ``u`` the generator's ``uniform`` and ``wide`` whether probe ``k`` is the
#: last one); SI units (m, rad, N, N*m, N*m/rad)
_PROBES = {
    "geom": (7, lambda size, k, wide, u: _PROBE_GEOM * (1 + u(-0.03, 0.03, 7))),
    "h": (None, lambda size, k, wide, u: u(0.0, 0.2 if wide else 0.02, size)),
    "alpha": (None, _probe_angles),
    "angles": (None, _probe_angles),
    "theta": (None, _probe_theta),
    "wl": (2, lambda size, k, wide, u: np.array([4.9, 0.5]) * (1 + u(-0.1, 0.1, 2))),
    "one_sided": (None, lambda size, k, wide, u: np.array([float(k % 2)])),
    "loads": (3, lambda size, k, wide, u: np.array([5.4, 0.52, 0.01]) * (1 + u(-0.1, 0.1, 3))),
    "spring": (None, lambda size, k, wide, u: _probe_spring(size, k, u)),
    "M_k": (None, lambda size, k, wide, u: u(-0.02, 0.02, size)),
    "M_k0": (None, lambda size, k, wide, u: u(0.0, 0.02, size)),
    "T": (None, lambda size, k, wide, u: u(-0.5, 0.5, size)),
    "dpsi": (None, lambda size, k, wide, u: u(-0.1, 0.1, size)),
    "H": (None, lambda size, k, wide, u: u(0.0, 0.2 if wide else 0.04, size)),
    # flat-ground loads fc + fs M_k0: (fc, fs)
    "flat": (
        6,
        lambda size, k, wide, u: (
            np.array([1.8, 1.7, 1.9, -20.0, 40.0, -20.0]) * (1 + u(-0.1, 0.1, 6))
        ),
    ),
    "signed": (None, lambda size, k, wide, u: np.array([float(k % 2)])),
    # coefficients (-) and a cohesion force (N) at which the phases have answers
    "friction": (1, lambda size, k, wide, u: np.array([u(0.7, 1.0)])),
    "face_friction": (1, lambda size, k, wide, u: np.array([u(0.7, 1.0)])),
    "cohesion": (1, lambda size, k, wide, u: np.array([u(0.0, 0.2)])),
    "r": (1, lambda size, k, wide, u: _PROBE_GEOM[4:5] * (1 + u(-0.03, 0.03))),
}


def _probe_value(name: str, size: int, k: int, rng: np.random.Generator) -> np.ndarray:
    """Probe ``k`` of an input named ``name`` (:data:`_PROBES`): plausible values
    (finite outputs), or for the last probe wide ones (unreachable heights, angles past
    pi/2); uniform in [0, 1) for an input it does not name."""
    size_of, probe = _PROBES.get(name, (None, None))
    if probe is None or (size_of is not None and size != size_of):
        return rng.uniform(0.0, 1.0, size)
    return probe(size, k, k == SELF_CHECK_PROBES - 1, rng.uniform)


#: the kernels over a given step phase's affine map (inputs ``q0``, ``J``): their wheel
#: and direction
_MAP_KERNEL = re.compile(r"min_preload_map_\w+_([ABC])_(bogie_forward|rocker_forward)")


def _with_consts(name: str, p: dict) -> dict:
    """The inputs ``p`` of the generated function ``name`` with its hoisted ``c``
    (``<name>_consts`` evaluated from the same shared inputs) where it has one."""
    consts = manifest()["functions"][name].get("consts")
    if not consts:
        return p
    fc = function(consts)
    return {**p, "c": np.asarray(fc(**{n: p[n] for n in fc.name_in()})["c"], float).ravel()}


def _phase_map_probe(phase: str, k: int, rng: np.random.Generator) -> dict:
    """``q0``, ``J`` and ``r`` for a kernel over a step phase's map: the map of the
    generated ``phase`` (``step_phase_<wheel>_<direction>``, the kernel's own) at probe
    ``k`` of that phase's inputs, so that the probe is a phase that exists."""
    f = function(phase)
    p = {
        f.name_in(i): _probe_value(f.name_in(i), f.numel_in(i), k, rng)
        for i in range(f.n_in())
        if f.name_in(i) != "c"
    }
    p = _with_consts(phase, p)
    out = f(**{f.name_in(i): p[f.name_in(i)] for i in range(f.n_in())})
    q0, J = (np.asarray(out[n], dtype=float).ravel(order="F") for n in ("q0", "J"))
    return {"q0": q0, "J": J, "r": p["geom"][4:5]}


def probe_inputs(name: str) -> list[dict[str, np.ndarray]]:
    """The self-check's :data:`SELF_CHECK_PROBES` deterministic input sets of the
    generated function ``name`` (a hoisted row kernel's ``c`` evaluated by its
    ``<name>_consts`` from the same shared inputs; a kernel over a phase's map takes the
    map of its step phase, :func:`_phase_map_probe`)."""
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
        if m := _MAP_KERNEL.fullmatch(name):
            p.update(_phase_map_probe(f"step_phase_{m[1]}_{m[2]}", k, rng))
        probes.append(_with_consts(name, p))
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
        ref = _Reference(function(name), probe_inputs(name))
        for n in [1, *(chunks if meta.get("row_inputs") else ())]:
            cname = name if n == 1 else f"map{n}_{name}"
            where = f"disagrees with generated/{meta['file']} on {cname}"
            fc = _library_function(importer, cname, meta, ref, n, where)
            if n == 1:  # each probe on its own
                rows = np.arange(ref.probes)
                got = scalar_c = _each_probe(fc, ref.args, rows)
            else:  # all n rows of the map, row j taking probe j % P
                rows = np.arange(n) % ref.probes
                got = np.hstack(_evaluate(fc, [np.ascontiguousarray(a[rows]) for a in ref.args], n))
                if (got.view(np.int64) == scalar_c[rows].view(np.int64)).all():
                    continue  # the checked scalar kernel's numbers, bit for bit: fast path
            ref.compare(got, rows, where)


def _each_probe(f: ca.Function, args: list[np.ndarray], rows) -> np.ndarray:
    """``f`` on each row of ``args`` (one (P, size) array per input) in ``rows`` on its
    own: all outputs' entries side by side, one row per probe."""
    return np.vstack([np.hstack(_evaluate(f, [a[k : k + 1] for a in args], 1)) for k in rows])


class _Reference:
    """The serialized function ``f`` on its probes (:func:`probe_inputs`).

    ``probes``: how many (P); ``args``: one (P, size) array per input, a row per probe;
    ``want``: the outputs' entries side by side, a row per probe; ``scale``: the largest
    finite entry of each output, per column; ``output_of``: the output of each column."""

    def __init__(self, f: ca.Function, values: list[dict[str, np.ndarray]]):
        self.f, self.probes = f, len(values)
        self.names_in = [f.name_in(i) for i in range(f.n_in())]
        self.names_out = [f.name_out(i) for i in range(f.n_out())]
        self.sizes_out = [f.numel_out(i) for i in range(f.n_out())]
        self.args = [np.stack([np.ravel(p[a]) for p in values]) for a in self.names_in]
        self.want = _each_probe(f, self.args, range(len(values)))
        self.output_of = np.repeat(np.arange(len(self.sizes_out)), self.sizes_out)
        finite = np.where(np.isfinite(self.want), np.abs(self.want), 0.0)
        self.scale = np.repeat(
            [finite[:, self.output_of == i].max(initial=0.0) for i in range(len(self.sizes_out))],
            self.sizes_out,
        )

    def signature(self, n: int) -> list[tuple[str, int]]:
        """``(name, size)`` of the inputs then the outputs of the ``n``-row map."""
        sig = [(a, n * self.f.numel_in(i)) for i, a in enumerate(self.names_in)]
        return sig + [(a, n * m) for a, m in zip(self.names_out, self.sizes_out)]

    def compare(self, got: np.ndarray, rows: np.ndarray, where: str) -> None:
        """Raise :class:`_LibraryMismatch` at the first entry of ``got`` (a row per entry
        of ``rows``, the probe it evaluates) that differs from the reference."""
        bad = _first_disagreement(self.want[rows], got, self.scale)
        if bad is None:
            return
        i, j = (int(x) for x in bad)
        out = self.names_out[self.output_of[j]]
        k = j - sum(self.sizes_out[: self.output_of[j]])
        raise _LibraryMismatch(
            f"{where}: row {i} (probe {rows[i]}), {out}[{k}] = {float(got[i, j])!r} "
            f"instead of {float(self.want[rows[i], j])!r}"
        )


def _library_function(importer, cname: str, meta: dict, ref: _Reference, n: int, where: str):
    """The library's function ``cname`` (the ``n``-row map of ``ref``), checked for its
    input and output names and sizes; raises :class:`_LibraryMismatch`."""
    try:
        fc = ca.external(cname, importer)
    except RuntimeError:
        raise _LibraryMismatch(f"lacks the function {cname} of generated/{meta['file']}") from None
    sig_c = [(fc.name_in(i), fc.numel_in(i)) for i in range(fc.n_in())]
    sig_c += [(fc.name_out(i), fc.numel_out(i)) for i in range(fc.n_out())]
    sig = ref.signature(n)
    if sig_c != sig:
        raise _LibraryMismatch(f"{where}: inputs and outputs {sig_c} instead of {sig}")
    return fc
