"""Is ``generated/`` what ``make derive`` would write from ``derive/`` now? (No SymPy.)

``derive/export.py`` records in ``generated/manifest.json`` a SHA-256 over the
derivation sources and one per artifact: each CasADi function (``functions.<name>``,
``<name>.casadi``) and the generated C (``c_code``, ``kernels.c``).  This module
recomputes them without importing SymPy (``derive/export.py`` imports it at module
level), so the runtime and ``rbtools derive-check`` can tell whether ``generated/`` is
stale.  Every entry of the manifest with a ``file`` and a ``sha256`` is checked
(:func:`manifest_artifacts`), wherever in the manifest it is.

The manifest also records ``tables_sha256``, a SHA-256 over its ``functions``,
``c_code`` and ``step`` tables (:func:`tables_hash`), so an edit that keeps every entry
consistent with its file (two entries swapped, file and hash together) still shows.
Each ``file`` must be a plain file name inside ``generated/`` (:func:`artifact_file`: no
directory, no ``..``, no absolute path), and every serialized function must carry the
name of its manifest key and the inputs and outputs (names and sizes) the manifest
records (:func:`signature_problem`).  The runtime (``rbtools.kernels.artifacts``) checks the
same at load time; :func:`check_generated` reports them all.

:func:`source_hash` is the one hash of the derivation sources: ``derive/export.py``
records it with this function (derive may import rbtools, never the other way round).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

from rbtools._resources import data_dir

ROOT = Path(__file__).resolve().parents[2]
DERIVE_DIR = ROOT / "derive"
GENERATED_DIR = data_dir("generated")  # the checkout's, or the installed package's copy
MANIFEST = "manifest.json"
#: the manifest's tables covered by its ``tables_sha256``
TABLES = ("functions", "c_code", "step")


class GeneratedArtifactError(RuntimeError):
    """``generated/`` is missing, incomplete or inconsistent: run ``make derive``."""


def load_manifest(path: Path) -> dict:
    """``generated/manifest.json`` parsed; :class:`GeneratedArtifactError` naming the
    file when it is missing, unreadable, not JSON (truncated?) or not a JSON object."""
    path = Path(path)
    if not path.is_file():
        raise GeneratedArtifactError(f"{path} is missing: run `make derive`")
    try:
        m = json.loads(path.read_bytes().decode("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        msg = " ".join(str(exc).split())
        raise GeneratedArtifactError(
            f"{path} is not a valid manifest (truncated or edited?): {msg}: run `make derive`"
        ) from None
    if not isinstance(m, dict) or not isinstance(m.get("functions"), dict):
        raise GeneratedArtifactError(
            f"{path} is not a valid manifest (no `functions` table): run `make derive`"
        )
    return m


def tables_hash(manifest: dict) -> str:
    """SHA-256 of the manifest's :data:`TABLES` as canonical JSON (sorted keys, no
    spaces): what ``derive/export.py`` records as ``tables_sha256``."""
    tables = {k: manifest.get(k) for k in TABLES}
    text = json.dumps(tables, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


def tables_problem(manifest: dict) -> str | None:
    """None when the manifest's ``tables_sha256`` matches its tables, else why not."""
    recorded = manifest.get("tables_sha256")
    if not recorded:
        return "manifest.json records no tables_sha256 (written by an older `make derive`?)"
    if recorded != tables_hash(manifest):
        return (
            "manifest.json's functions/c_code/step tables do not match its tables_sha256 "
            "(edited by hand?)"
        )
    return None


def artifact_file(generated_dir: Path, name) -> Path:
    """The path of the artifact ``name`` of a manifest entry: ``name`` must be a plain
    file name (no directory part, no ``..``, not absolute) and stay inside
    ``generated_dir`` (no symbolic link out of it).  Raises :class:`GeneratedArtifactError`
    otherwise."""
    generated_dir = Path(generated_dir)
    ok = (
        isinstance(name, str)
        and name not in ("", ".", "..")
        and "/" not in name
        and "\\" not in name
        and "\0" not in name
        and ":" not in name
    )
    if ok:
        path = generated_dir / name
        try:
            inside = path.resolve().parent == generated_dir.resolve()
        except (OSError, RuntimeError):
            inside = False
        if inside:
            return path
    raise GeneratedArtifactError(
        f"{generated_dir / MANIFEST} names the artifact file {name!r}, which is not a plain "
        f"file name inside {generated_dir} (edited by hand?): run `make derive`"
    )


def _sizes(table) -> dict:
    """``{name: size}`` of a manifest ``inputs``/``outputs`` table (a size or a list of
    symbol names)."""
    if not isinstance(table, dict):
        return {}
    return {k: len(v) if isinstance(v, list) else v for k, v in table.items()}


def signature_problem(f, name: str, meta: dict) -> str | None:
    """None when the CasADi function ``f`` is the manifest's ``name``: the same
    ``name()``, and inputs and outputs with the names and sizes of ``meta["inputs"]`` and
    ``meta["outputs"]``; else what differs."""
    if f.name() != name:
        return f"holds the function {f.name()!r}, not {name!r}"
    got_in = {f.name_in(i): f.numel_in(i) for i in range(f.n_in())}
    got_out = {f.name_out(i): f.numel_out(i) for i in range(f.n_out())}
    if got_in != _sizes(meta.get("inputs")):
        return f"{name!r} has the inputs {got_in}, the manifest says {_sizes(meta.get('inputs'))}"
    if got_out != _sizes(meta.get("outputs")):
        return (
            f"{name!r} has the outputs {got_out}, the manifest says {_sizes(meta.get('outputs'))}"
        )
    return None


def source_hash(derive_dir: Path = DERIVE_DIR) -> tuple[str, dict[str, str]]:
    """SHA-256 over the derivation sources: every ``.py`` file under ``derive/``, its
    subpackages included (``derive/functions/``), named by its path relative to
    ``derive/`` (``export.py``, ``functions/pose.py``) and sorted by that name; and the
    hash of each file by that name."""
    root = Path(derive_dir)
    files = {}
    total = hashlib.sha256()
    for name, p in sorted((p.relative_to(root).as_posix(), p) for p in root.rglob("*.py")):
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        files[name] = digest
        total.update(name.encode() + b"\0" + digest.encode() + b"\n")
    return total.hexdigest(), files


@dataclass(frozen=True)
class Freshness:
    """Result of :func:`check_generated`.

    Attributes
    ----------
    fresh : bool
        True when the sources hash as recorded, every artifact matches its hash and
        holds the function its entry names, and the manifest's tables match their
        ``tables_sha256``.
    source_hash, recorded_hash : str
        Hash of the derivation sources now (:func:`source_hash`), and the one in
        ``generated/manifest.json``.
    changed_sources : tuple of str
        Derivation files added, removed or edited since ``make derive`` (paths relative
        to ``derive/``).
    bad_artifacts : tuple of str
        Artifacts missing, not matching their recorded hash, named by a path outside
        ``generated/``, or not holding the function their entry names.
    checked_artifacts : tuple of str
        Every artifact the manifest lists (file names), all of them checked.
    unlisted_files : tuple of str
        Files in ``generated/`` that the manifest does not list (other than
        ``manifest.json`` and ``README.md``): left over from an earlier export, not
        written by ``make derive``.  Reported, but they do not make ``generated/`` stale.
    problems : tuple of str
        Why, for what is not a plain hash mismatch: an entry's path outside
        ``generated/``, a function file holding another function (entries swapped), the
        manifest's tables not matching its ``tables_sha256``.
    """

    fresh: bool
    source_hash: str
    recorded_hash: str
    changed_sources: tuple[str, ...]
    bad_artifacts: tuple[str, ...]
    checked_artifacts: tuple[str, ...] = ()
    unlisted_files: tuple[str, ...] = ()
    problems: tuple[str, ...] = ()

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
        parts.extend(self.problems)
        return "generated/ is stale (" + "; ".join(parts) + "): run `make derive`" + extra


#: files of ``generated/`` that are not artifacts with a hash
_NOT_ARTIFACTS = (MANIFEST, "README.md")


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

    Each serialized function (``functions.<name>``) is loaded with CasADi and must carry
    the name ``<name>`` and the inputs and outputs the manifest records, so entries
    swapped with their hashes are caught; the manifest's tables must match its
    ``tables_sha256`` (:func:`tables_hash`).

    Raises
    ------
    FileNotFoundError
        when ``derive/`` or ``generated/manifest.json`` is not there (an install without
        the sources), naming the path.
    GeneratedArtifactError
        when ``generated/manifest.json`` is not a valid manifest (truncated?), naming it.
    """
    derive_dir, generated_dir = Path(derive_dir), Path(generated_dir)
    if not derive_dir.is_dir():
        raise FileNotFoundError(f"no derivation sources at {derive_dir} (installed without them?)")
    mpath = generated_dir / MANIFEST
    if not mpath.is_file():
        raise FileNotFoundError(f"{mpath} is missing: run `make derive`")
    m = load_manifest(mpath)
    now, files = source_hash(derive_dir)
    changed = _changed_sources(files, m.get("sources", {}))
    arts = manifest_artifacts(m)
    bad, problems = _artifact_problems(generated_dir, m, arts)
    why = tables_problem(m)
    if why:
        problems.append(why)
    unlisted = _unlisted_files(generated_dir, {name for _, name, _ in arts})
    recorded_hash = m.get("source_hash", "")
    if now != recorded_hash and not changed:
        changed = ["(manifest source_hash)"]
    return Freshness(
        fresh=(now == recorded_hash and not bad and not problems),
        source_hash=now,
        recorded_hash=recorded_hash,
        changed_sources=tuple(changed),
        bad_artifacts=tuple(bad),
        checked_artifacts=tuple(name for _, name, _ in arts),
        unlisted_files=tuple(unlisted),
        problems=tuple(problems),
    )


def _changed_sources(files: dict[str, str], recorded) -> list[str]:
    """The derivation files (relative to ``derive/``) whose hash in ``files`` (now)
    differs from the manifest's ``sources`` table ``recorded``, or that only one of them
    has, sorted."""
    if not isinstance(recorded, dict):
        recorded = {}
    return sorted(n for n in set(files) | set(recorded) if files.get(n) != recorded.get(n))


def _artifact_problems(
    generated_dir: Path, m: dict, arts: list[tuple[str, str, str]]
) -> tuple[list[str], list[str]]:
    """``(bad, problems)`` of the manifest ``m``'s artifacts ``arts``
    (:func:`manifest_artifacts`): the files missing, not matching their hash, named by a
    path outside ``generated/`` or not holding the function their entry names, and why
    for those that are not a plain hash mismatch."""
    bad, problems = [], []
    for where, name, digest in arts:
        try:
            p = artifact_file(generated_dir, name)
        except GeneratedArtifactError:
            bad.append(name)
            problems.append(f"{where}: {name!r} is not a plain file name inside generated/")
            continue
        if not p.is_file() or hashlib.sha256(p.read_bytes()).hexdigest() != digest:
            bad.append(name)
            continue
        fname = where.removeprefix("functions.")
        if where == f"functions.{fname}" and "." not in fname:
            why = _function_problem(p, fname, m["functions"].get(fname))
            if why:
                bad.append(name)
                problems.append(f"{name}: {why}")
    return bad, problems


def _unlisted_files(generated_dir: Path, listed: set[str]) -> list[str]:
    """The files of ``generated_dir`` neither in ``listed`` nor in
    :data:`_NOT_ARTIFACTS`, sorted."""
    return sorted(
        p.name
        for p in generated_dir.iterdir()
        if p.is_file() and p.name not in listed and p.name not in _NOT_ARTIFACTS
    )


def _function_problem(path: Path, name: str, meta) -> str | None:
    """Why the serialized function at ``path`` is not the manifest's ``name``, or None."""
    import casadi as ca  # only here: the rest of this module needs no CasADi

    try:
        f = ca.Function.load(str(path))
    except RuntimeError as exc:
        return "not a loadable CasADi function: " + " ".join(str(exc).split())[:200]
    return signature_problem(f, name, meta if isinstance(meta, dict) else {})
