"""Which backend evaluates the generated functions, and why.

Every generated function exists twice in ``generated/``: serialized
(``<name>.casadi``, evaluated by CasADi's virtual machine) and as C (``kernels.c``,
CasADi ``CodeGenerator``, with chunked ``Function.map`` versions ``map<n>_<name>`` of
the row kernels).

* ``"c"``: ``kernels.c`` compiled by a C compiler into a cache directory, loaded with
  ``casadi.external`` once it is hash-checked and compared with the serialized
  functions (:mod:`rbtools.kernels.compile`).
* ``"serialized"``: the ``.casadi`` files (:mod:`rbtools.kernels.artifacts`).

``RBTOOLS_BACKEND`` selects one: ``auto`` (default: ``c`` when a compiled library is
cached or a compiler is found, else ``serialized``), ``c`` (an error if it cannot be
built) or ``serialized``.  The C backend is the default because it measured about 3x
faster per core on the batch kernels (``benchmarks/README.md``); the scalar calls are
dominated by Python either way.  :func:`backend_info` says which one is active and why;
the choice is logged on the ``rbtools`` logger (INFO; a failed compile is a WARNING with
the compiler's message).

All the checks happen when the backend is resolved, once per process (or per
:func:`set_backend`); the functions :func:`kernel` returns, and the calls of
:mod:`rbtools.kernels.runtime` on them, check nothing.
"""

from __future__ import annotations

import functools
import logging
import os
import threading
from dataclasses import dataclass

import casadi as ca

from rbtools.kernels.artifacts import function, load_all, load_lock, manifest
from rbtools.kernels.compile import NoLibrary, load_library
from rbtools.kernels.freshness import GeneratedArtifactError

BACKENDS = ("c", "serialized")

log = logging.getLogger("rbtools")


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
#: info: the resolved BackendInfo; importer: the loaded (checked) library of the C backend;
#: generation: bumped by every set_backend
_state: dict = {"info": None, "importer": None, "requested": None, "generation": 0}


def _requested() -> str:
    req = _state["requested"] or os.environ.get("RBTOOLS_BACKEND", "auto") or "auto"
    if req not in ("auto", *BACKENDS):
        raise ValueError(f"RBTOOLS_BACKEND must be 'auto', 'c' or 'serialized', got {req!r}")
    return req


def _resolve() -> tuple[BackendInfo, ca.Importer | None]:
    """The backend to use and, for C, the loaded and checked library
    (:func:`rbtools.kernels.compile.load_library`); when there is none, ``auto`` falls
    back to the serialized functions (every one loaded now) and ``c`` raises."""
    req = _requested()
    if req == "serialized":
        load_all()
        return BackendInfo("serialized", "requested", None, req), None
    try:
        importer, lib, how = load_library(strict=req == "c")
    except NoLibrary as exc:
        why = str(exc)
    else:
        return BackendInfo("c", how, str(lib), req), importer
    load_all()
    return BackendInfo("serialized", why, None, req), None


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


def generation() -> int:
    """A number that every :func:`set_backend` changes: what is kept of the active
    backend's functions (evaluators, buffers, constants) is valid for one generation."""
    return _state["generation"]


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
    with load_lock:
        return _kernel(name, n, b)
