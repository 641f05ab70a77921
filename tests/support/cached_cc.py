"""A compiler cache for the test suite (ccache's idea, for the few libraries it builds).

The suite builds the same ``kernels.c`` (and a few deliberately altered copies of it)
again and again: every test of the trust chain that damages or removes a library makes
the runtime compile it anew, about 16 s a time.  The suite points ``$CC`` at this
script, which the runtime calls like any compiler (``cc FLAGS SRC -o OUT LIBS``): the
first call with a given command line and source compiles with the real compiler
(``RBTOOLS_TEST_REAL_CC``) and keeps the library in ``RBTOOLS_TEST_CC_CACHE``; a later
identical call copies it.  The runtime's own path (find the compiler, compile into its
cache, hash, self-check, load) runs unchanged; only the compiler's work is reused.  The
key holds every argument but the output's name, the bytes of every source file, the real
compiler's path and the CPU's feature flags (``-march=native``).
"""

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def _cpu_flags() -> bytes:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return line.encode()
    except OSError:
        pass
    return b""


def main(argv: list[str]) -> int:
    real = os.environ["RBTOOLS_TEST_REAL_CC"]
    cache = Path(os.environ["RBTOOLS_TEST_CC_CACHE"])
    if "-o" not in argv:
        return subprocess.call([real, *argv])
    i = argv.index("-o")
    out = Path(argv[i + 1])
    key = hashlib.sha256(real.encode() + b"\0" + _cpu_flags())
    for k, a in enumerate(argv):
        if k in (i, i + 1):
            continue
        key.update(a.encode() + b"\0")
        if a.endswith(".c") and Path(a).is_file():
            key.update(Path(a).read_bytes())
    hit = cache / f"{key.hexdigest()}.so"
    if hit.is_file():
        shutil.copyfile(hit, out)
        return 0
    rc = subprocess.call([real, *argv])
    if rc == 0 and out.is_file():
        cache.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=cache, suffix=".tmp")
        os.close(fd)
        shutil.copyfile(out, tmp)
        os.replace(tmp, hit)
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
