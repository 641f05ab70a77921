"""The artifacts ``make derive`` writes into ``generated/``: the manifest and the
serialized CasADi functions, each read once and checked before it is used.

No SymPy here, and no silent rebuild: a missing artifact, or one whose hash does not
match the manifest, raises :class:`rbtools.kernels.freshness.GeneratedArtifactError`
naming ``make derive``.

Nothing read from disk is used unchecked (``docs/reliability.md``, "The generated-code
chain"): the manifest's tables hash to its ``tables_sha256`` and its file entries are
plain names inside ``generated/`` (:func:`manifest`); each ``.casadi`` file hashes as
recorded and holds the function its entry names, with the recorded inputs and outputs
(:func:`function`).  The compiled library of ``kernels.c`` is checked against these
functions (:mod:`rbtools.kernels.compile`).
"""

from __future__ import annotations

import functools
import hashlib
import threading
from pathlib import Path

import casadi as ca

from rbtools._resources import data_dir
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

#: loading and mapping CasADi functions, one thread at a time
load_lock = threading.RLock()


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


def checked_file(meta: dict) -> Path:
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


@functools.cache
def _function(name: str) -> ca.Function:
    meta = manifest()["functions"].get(name)
    if meta is None:
        raise GeneratedArtifactError(
            f"generated function {name!r} is not in the manifest: run `make derive`"
        )
    path = checked_file(meta)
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
    with load_lock:
        return _function(name)


def load_all() -> None:
    """Every function of the manifest loaded now (hash, name and signature checked), so
    that an inconsistent ``generated/`` is refused whichever function is used first."""
    for name in manifest()["functions"]:
        function(name)


def c_source() -> Path:
    """``generated/kernels.c``, hash-checked against the manifest."""
    meta = manifest().get("c_code")
    if meta is None:
        raise GeneratedArtifactError("the manifest lists no C code: run `make derive`")
    return checked_file(meta)
