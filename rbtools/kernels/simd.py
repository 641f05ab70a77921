"""The vectorised row kernels: ``generated/kernels_simd.c`` (``derive/simd.py``) compiled
for this machine and called on columns of numpy memory.

The library is built into the cache (:func:`rbtools.kernels.compile.cache_dir`) with
``-O3 -march=native -fopenmp-simd -fno-math-errno`` and linked with glibc's vector math
(libmvec); no ``-ffast-math``.  Its name carries the hash of the C file, the flags and
the CPU's features; its SHA-256 is recorded beside it when the compiler writes it and
checked before every load.  Its numbers are checked against the serialized functions on
probe rows by :mod:`rbtools.kernels.runtime` before it is used; a library that fails is never
used (the row kernels then run as before).  Nothing here is imported by the user.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import platform
import subprocess
import tempfile
from pathlib import Path

import numpy as np

#: compiler flags of the vectorised kernels (the numbers are checked, not assumed)
CFLAGS = (
    "-O3", "-march=native", "-fopenmp-simd", "-fno-math-errno", "-fPIC", "-shared",
    # the widest vectors the CPU has (GCC prefers 256 bits on AVX-512 machines): the
    # step-contact kernel measured 1.3x faster with 512 (libmvec has both widths)
    "-mprefer-vector-width=512",
    # every row through the same vector code: no scalar peeling for alignment, no
    # narrower vector epilogue (the caller pads the rows to a multiple of PAD)
    "--param", "vect-max-peeling-for-alignment=0", "--param", "vect-epilogues-nomask=0",
)  # fmt: skip
#: rows are padded to a multiple of this (at least every vector width)
PAD = 16
LIBS = ("-lmvec", "-lm")


def _cpu_features() -> str:
    """The CPU's feature flags (``-march=native`` compiles for them)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def library_path(src: Path, src_sha256: str, cache: Path) -> Path:
    key = hashlib.sha256(
        "\n".join(
            [src_sha256, " ".join(CFLAGS + LIBS), platform.machine(), platform.system(),
             _cpu_features()]
        ).encode()
    ).hexdigest()[:20]  # fmt: skip
    return cache / f"kernels_simd-{key}.so"


def digest(path: Path) -> str:
    """SHA-256 of a file."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def build(src: Path, out: Path, cc: str) -> Path:
    """Compile ``src`` into ``out`` (atomically) and record its SHA-256 beside it.

    Raises ``RuntimeError`` with the compiler's message when the compile fails."""
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.stem + "-", suffix=".so.tmp", dir=out.parent)
    os.close(fd)
    try:
        cmd = [cc, *CFLAGS, str(src), "-o", tmp, *LIBS]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr.strip()[-2000:]}")
        written = digest(Path(tmp))
        side = out.with_suffix(".so.sha256")
        fd2, tmp2 = tempfile.mkstemp(prefix=out.stem + "-", suffix=".sha.tmp", dir=out.parent)
        with os.fdopen(fd2, "w") as fh:
            fh.write(written + "\n")
        os.replace(tmp, out)
        os.replace(tmp2, side)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


def intact(path: Path) -> bool:
    """The library exists and hashes as recorded when it was written."""
    side = path.with_suffix(".so.sha256")
    try:
        return path.is_file() and side.read_text().strip() == digest(path)
    except OSError:
        return False


class Library:
    """A loaded vectorised library: ``call(name, shared, rows, outs, start, stop)``."""

    def __init__(self, path: Path):
        self.path = path
        self._dll = ctypes.CDLL(str(path))
        self._fns: dict = {}

    def function(self, name: str):
        fn = self._fns.get(name)
        if fn is None:
            fn = getattr(self._dll, f"{name}_soa")
            fn.argtypes = [ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
            fn.restype = None
            self._fns[name] = fn
        return fn

    def bind(self, name: str, shared: np.ndarray, cols: list, outs: list, fixed=None):
        """``run(start, stop)`` evaluating rows ``start:stop`` of kernel ``name``:
        ``shared`` the shared nonzeros, ``cols`` the row inputs' columns and ``outs`` the
        outputs' columns (contiguous float64 arrays of all rows); a column flagged in
        ``fixed`` (one bool per column) holds at least ``stop - start`` rows and is read
        from its start on every call (one value for every row).  The addresses are
        taken once; ``run`` keeps the arrays alive.  ctypes releases the GIL during
        the call."""
        fn = self.function(name)
        rows0 = np.array([c.ctypes.data for c in cols] or [0], dtype=np.uintp)
        step = np.full(rows0.size, 8, dtype=np.uintp)
        if fixed is not None and len(cols):
            step[np.asarray(fixed, dtype=bool)] = 0
        outs0 = np.array([o.ctypes.data for o in outs], dtype=np.uintp)
        keep = (shared, cols, outs)
        sh = shared.ctypes.data

        def run(start: int, stop: int) -> None:
            if stop > start:
                rows = rows0 + step * np.uintp(start)
                outp = outs0 + np.uintp(8 * start)
                fn(stop - start, sh, rows.ctypes.data, outp.ctypes.data)

        run.arrays = keep  # the memory behind the addresses lives as long as run
        return run

    def call(
        self, name: str, shared: np.ndarray, cols: list, outs: list, start: int, stop: int,
        fixed=None,
    ) -> None:  # fmt: skip
        """Evaluate rows ``start:stop`` (as :meth:`bind`)."""
        self.bind(name, shared, cols, outs, fixed)(start, stop)
