"""``rbtools derive-check`` checks every artifact ``generated/manifest.json`` lists: the
CasADi functions and the generated C (``kernels.c``)."""

import hashlib
import json
import shutil

import pytest

from rbtools import cli
from rbtools.kernels import freshness


@pytest.fixture
def copy(tmp_path, monkeypatch):
    """A copy of derive/ and generated/ whose manifest records the copy's sources (fresh
    whatever the state of the working tree)."""
    d, g = tmp_path / "derive", tmp_path / "generated"
    shutil.copytree(freshness.DERIVE_DIR, d, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(freshness.GENERATED_DIR, g)
    m = json.loads((g / "manifest.json").read_text())
    m["source_hash"], m["sources"] = freshness.source_hash(d)
    # the copy is fresh by construction: record what the copied artifacts hash to
    entries = [*m["functions"].values(), m["c_code"], m["c_code"]["simd"]]
    for entry in entries:
        entry["sha256"] = hashlib.sha256((g / entry["file"]).read_bytes()).hexdigest()
    for p in g.iterdir():  # files the manifest does not list, if any, are not artifacts
        if p.is_file() and p.name not in freshness._NOT_ARTIFACTS:
            if p.name not in {e["file"] for e in entries}:
                p.unlink()
    (g / "manifest.json").write_text(json.dumps(m))
    monkeypatch.setattr(freshness, "DERIVE_DIR", d)
    monkeypatch.setattr(freshness, "GENERATED_DIR", g)
    return d, g, m


def _manifest(g):
    return json.loads((g / "manifest.json").read_text())


def test_every_listed_artifact_is_checked(copy):
    d, g, m = copy
    f = freshness.check_generated(d, g)
    assert f.fresh and f.bad_artifacts == () and f.unlisted_files == ()
    want = {e["file"] for e in m["functions"].values()} | {m["c_code"]["file"]}
    want |= {m["c_code"]["simd"]["file"]}
    assert "kernels.c" in want and "kernels_simd.c" in want
    assert set(f.checked_artifacts) == want and len(f.checked_artifacts) == len(want)


def test_edited_kernels_c_is_stale(copy, capsys):
    d, g, _ = copy
    c = g / "kernels.c"
    c.write_text(c.read_text() + "\n/* edited by hand */\n")
    f = freshness.check_generated(d, g)
    assert not f.fresh and f.bad_artifacts == ("kernels.c",) and f.changed_sources == ()
    assert "kernels.c" in f.message() and "make derive" in f.message()
    assert cli.main(["derive-check", "--json"]) == cli.EXIT_STALE
    data = json.loads(capsys.readouterr().out)
    assert data["fresh"] is False and data["bad_artifacts"] == ["kernels.c"]


def test_missing_kernels_c_is_stale(copy):
    d, g, _ = copy
    (g / "kernels.c").unlink()
    f = freshness.check_generated(d, g)
    assert not f.fresh and f.bad_artifacts == ("kernels.c",)


def test_an_artifact_listed_under_a_new_key_is_checked(copy):
    """Not only ``functions`` and ``c_code``: any manifest entry with a file and a hash."""
    d, g, m = copy
    (g / "extra.bin").write_bytes(b"data")
    m["more"] = {"thing": {"file": "extra.bin", "sha256": hashlib.sha256(b"data").hexdigest()}}
    (g / "manifest.json").write_text(json.dumps(m))
    f = freshness.check_generated(d, g)
    assert f.fresh and "extra.bin" in f.checked_artifacts
    (g / "extra.bin").write_bytes(b"other")
    f = freshness.check_generated(d, g)
    assert not f.fresh and f.bad_artifacts == ("extra.bin",)


def test_an_entry_without_hash_is_stale_not_skipped(copy):
    d, g, m = copy
    del m["c_code"]["sha256"]
    (g / "manifest.json").write_text(json.dumps(m))
    f = freshness.check_generated(d, g)
    assert not f.fresh and f.bad_artifacts == ("kernels.c",)


def test_unlisted_file_is_reported_but_not_stale(copy):
    d, g, _ = copy
    (g / "old.casadi").write_text("left over")
    f = freshness.check_generated(d, g)
    assert f.fresh and f.unlisted_files == ("old.casadi",)
    assert "old.casadi" in f.message()


def test_manifest_artifacts_paths():
    m = {"functions": {"b": {"file": "b.casadi", "sha256": "1"}}, "c_code": {"file": "k.c"}}
    assert freshness.manifest_artifacts(m) == [
        ("c_code", "k.c", ""),
        ("functions.b", "b.casadi", "1"),
    ]
