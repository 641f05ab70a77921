"""Is ``generated/`` what ``make derive`` would write from ``derive/`` now? (No SymPy.)

``derive/export.py`` records in ``generated/manifest.json`` a SHA-256 over the
derivation sources and one per artifact: each CasADi function (``functions.<name>``,
``<name>.casadi``) and the generated C (``c_code``, ``kernels.c``).  This module
recomputes them without importing SymPy (``derive/export.py`` imports it at module
level), so the runtime and ``rbtools derive-check`` can tell whether ``generated/`` is
stale.  Every entry of the manifest with a ``file`` and a ``sha256`` is checked
(:func:`manifest_artifacts`), wherever in the manifest it is.

:func:`source_hash` duplicates ``derive.export.source_hash`` on purpose;
``tests/test_cli.py`` checks that the two agree.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

from rbtools._resources import data_dir

ROOT = Path(__file__).resolve().parent.parent
DERIVE_DIR = ROOT / "derive"
GENERATED_DIR = data_dir("generated")  # the checkout's, or the installed package's copy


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
    checked_artifacts : tuple of str
        Every artifact the manifest lists (file names), all of them checked.
    unlisted_files : tuple of str
        Files in ``generated/`` that the manifest does not list (other than
        ``manifest.json`` and ``README.md``): left over from an earlier export, not
        written by ``make derive``.  Reported, but they do not make ``generated/`` stale.
    """

    fresh: bool
    source_hash: str
    recorded_hash: str
    changed_sources: tuple[str, ...]
    bad_artifacts: tuple[str, ...]
    checked_artifacts: tuple[str, ...] = ()
    unlisted_files: tuple[str, ...] = ()

    def message(self) -> str:
        """One line for people."""
        extra = (
            "; not in the manifest (left over?): " + ", ".join(self.unlisted_files)
            if self.unlisted_files
            else ""
        )
        if self.fresh:
            return (
                f"generated/ is fresh (source hash {self.source_hash[:12]}, "
                f"{len(self.checked_artifacts)} artifacts){extra}"
            )
        parts = []
        if self.changed_sources:
            parts.append("derive/ changed since `make derive`: " + ", ".join(self.changed_sources))
        if self.bad_artifacts:
            parts.append("artifacts missing or edited: " + ", ".join(self.bad_artifacts))
        return "generated/ is stale (" + "; ".join(parts) + "): run `make derive`" + extra


#: files of ``generated/`` that are not artifacts with a hash
_NOT_ARTIFACTS = ("manifest.json", "README.md")


def manifest_artifacts(manifest: dict) -> list[tuple[str, str, str]]:
    """Every artifact a manifest lists: ``(where, file, sha256)`` for each object of the
    manifest with a ``file`` or a ``sha256`` (``functions.<name>``, ``c_code``, and any
    added later), sorted by ``where`` (its key path, e.g. ``"functions.pose"``).

    An entry with a file but no hash gets the hash ``""`` and one with a hash but no file
    the file name ``"(<where>: no file)"``: neither can match, so a malformed entry makes
    ``generated/`` stale instead of being skipped.
    """
    out = []

    def walk(node, where: str) -> None:
        if isinstance(node, dict):
            if "file" in node or "sha256" in node:
                name = str(node.get("file", f"({where or 'top'}: no file)"))
                out.append((where, name, str(node.get("sha256", ""))))
            for k, v in node.items():
                walk(v, f"{where}.{k}" if where else str(k))
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, f"{where}[{i}]")

    walk(manifest, "")
    return sorted(out)


def check_generated(
    derive_dir: Path = DERIVE_DIR, generated_dir: Path = GENERATED_DIR
) -> Freshness:
    """Compare ``generated/manifest.json`` with the derivation sources and with every
    artifact it lists (the ``.casadi`` functions and ``kernels.c``).

    Parameters
    ----------
    derive_dir, generated_dir : Path
        The derivation sources and the generated folder (defaults: the repository's).

    Returns
    -------
    Freshness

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
    arts = manifest_artifacts(m)
    bad = []
    for _, name, digest in arts:
        p = generated_dir / name
        if not p.is_file() or hashlib.sha256(p.read_bytes()).hexdigest() != digest:
            bad.append(name)
    listed = {name for _, name, _ in arts}
    unlisted = sorted(
        p.name
        for p in generated_dir.iterdir()
        if p.is_file() and p.name not in listed and p.name not in _NOT_ARTIFACTS
    )
    recorded_hash = m.get("source_hash", "")
    if now != recorded_hash and not changed:
        changed = ["(manifest source_hash)"]
    return Freshness(
        fresh=(now == recorded_hash and not bad),
        source_hash=now,
        recorded_hash=recorded_hash,
        changed_sources=tuple(changed),
        bad_artifacts=tuple(bad),
        checked_artifacts=tuple(name for _, name, _ in arts),
        unlisted_files=tuple(unlisted),
    )
