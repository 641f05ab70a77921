"""Access to the CasADi functions that ``make derive`` writes into ``generated/``.

The runtime never imports SymPy.  A missing artifact, or one whose hash does not match
the manifest, raises :class:`GeneratedArtifactError` naming ``make derive``: there is no
silent rebuild.
"""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path

import casadi as ca

GENERATED_DIR = Path(__file__).resolve().parent.parent / "generated"


class GeneratedArtifactError(RuntimeError):
    """``generated/`` is missing, incomplete or inconsistent: run ``make derive``."""


@functools.lru_cache(maxsize=1)
def manifest() -> dict:
    path = GENERATED_DIR / "manifest.json"
    if not path.is_file():
        raise GeneratedArtifactError(f"{path} is missing: run `make derive`")
    return json.loads(path.read_text())


@functools.cache
def function(name: str) -> ca.Function:
    """The generated CasADi function ``name`` (loaded once, hash-checked)."""
    meta = manifest()["functions"].get(name)
    if meta is None:
        raise GeneratedArtifactError(
            f"generated function {name!r} is not in the manifest: run `make derive`"
        )
    path = GENERATED_DIR / meta["file"]
    if not path.is_file():
        raise GeneratedArtifactError(f"{path} is missing: run `make derive`")
    if hashlib.sha256(path.read_bytes()).hexdigest() != meta["sha256"]:
        raise GeneratedArtifactError(
            f"{path} does not match its hash in the manifest (edited by hand?): run `make derive`"
        )
    return ca.Function.load(str(path))
