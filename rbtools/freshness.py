"""Is ``generated/`` what ``make derive`` would write from ``derive/`` now? (No SymPy.)

``derive/export.py`` records in ``generated/manifest.json`` a SHA-256 over the
derivation sources and one per artifact.  This module recomputes both without
importing SymPy (``derive/export.py`` imports it at module level), so the runtime and
``rbtools derive-check`` can tell whether ``generated/`` is stale.

:func:`source_hash` duplicates ``derive.export.source_hash`` on purpose;
``tests/test_cli.py`` checks that the two agree.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DERIVE_DIR = ROOT / "derive"
GENERATED_DIR = ROOT / "generated"


def source_hash(derive_dir: Path = DERIVE_DIR) -> tuple[str, dict[str, str]]:
    """SHA-256 over the derivation sources (``derive/*.py``, sorted by name), and the
    hash of each file; identical to ``derive.export.source_hash``."""
    files = {}
    total = hashlib.sha256()
    for p in sorted(Path(derive_dir).glob("*.py")):
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        files[p.name] = digest
        total.update(p.name.encode() + b"\0" + digest.encode() + b"\n")
    return total.hexdigest(), files


@dataclass(frozen=True)
class Freshness:
    """Result of :func:`check_generated`.

    Attributes
    ----------
    fresh : bool
        True when the sources hash as recorded and every artifact matches its hash.
    source_hash, recorded_hash : str
        Hash of ``derive/*.py`` now, and the one in ``generated/manifest.json``.
    changed_sources : tuple of str
        Derivation files added, removed or edited since ``make derive``.
    bad_artifacts : tuple of str
        Artifacts missing or not matching their recorded hash.
    """

    fresh: bool
    source_hash: str
    recorded_hash: str
    changed_sources: tuple[str, ...]
    bad_artifacts: tuple[str, ...]

    def message(self) -> str:
        """One line for people."""
        if self.fresh:
            return f"generated/ is fresh (source hash {self.source_hash[:12]})"
        parts = []
        if self.changed_sources:
            parts.append("derive/ changed since `make derive`: " + ", ".join(self.changed_sources))
        if self.bad_artifacts:
            parts.append("artifacts missing or edited: " + ", ".join(self.bad_artifacts))
        return "generated/ is stale (" + "; ".join(parts) + "): run `make derive`"


def check_generated(
    derive_dir: Path = DERIVE_DIR, generated_dir: Path = GENERATED_DIR
) -> Freshness:
    """Compare ``generated/manifest.json`` with the derivation sources and artifacts.

    Raises
    ------
    FileNotFoundError
        when ``derive/`` or ``generated/manifest.json`` is not there (an install without
        the sources), naming the path.
    """
    derive_dir, generated_dir = Path(derive_dir), Path(generated_dir)
    if not derive_dir.is_dir():
        raise FileNotFoundError(f"no derivation sources at {derive_dir} (installed without them?)")
    mpath = generated_dir / "manifest.json"
    if not mpath.is_file():
        raise FileNotFoundError(f"{mpath} is missing: run `make derive`")
    m = json.loads(mpath.read_text())
    now, files = source_hash(derive_dir)
    recorded = m.get("sources", {})
    changed = sorted(n for n in set(files) | set(recorded) if files.get(n) != recorded.get(n))
    bad = []
    for _, meta in sorted(m.get("functions", {}).items()):
        p = generated_dir / meta["file"]
        if not p.is_file() or hashlib.sha256(p.read_bytes()).hexdigest() != meta["sha256"]:
            bad.append(meta["file"])
    recorded_hash = m.get("source_hash", "")
    if now != recorded_hash and not changed:
        changed = ["(manifest source_hash)"]
    return Freshness(
        fresh=(now == recorded_hash and not bad),
        source_hash=now,
        recorded_hash=recorded_hash,
        changed_sources=tuple(changed),
        bad_artifacts=tuple(bad),
    )
