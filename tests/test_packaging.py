"""Packaging (issue 10): what the wheel maps in, where rbtools finds its files, one
version.  The wheel itself is built, installed outside the checkout and smoke-tested by
``tests/wheel_smoke.sh`` (``.ci/run``, ``make wheel-smoke``)."""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path

import pytest

import rbtools as rb
from rbtools import _resources, cli
from rbtools.files.rover import PAPER_ROVER_FILE
from rbtools.kernels import artifacts, freshness
from rbtools.report import core, design
from rbtools.report import dynamics as D
from rbtools.report.core import Context

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
SETUPTOOLS = PYPROJECT["tool"]["setuptools"]


def test_the_checkout_uses_its_own_folders():
    assert _resources.IN_CHECKOUT and _resources.ROOT == ROOT
    for name in _resources.FOLDERS:
        assert _resources.data_dir(name) == ROOT / name
    assert artifacts.GENERATED_DIR == freshness.GENERATED_DIR == ROOT / "generated"
    assert PAPER_ROVER_FILE == ROOT / "rovers" / "paper.toml"
    assert core.ERRATA_MD == ROOT / "docs" / "errata.md"
    assert design.STUDIES == ROOT / "studies" and D.STORED == ROOT / "reports" / "data"
    with pytest.raises(ValueError, match="unknown data folder"):
        _resources.data_dir("tests")


def test_every_subpackage_is_in_the_wheel():
    found = {
        ".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "rbtools").rglob("__init__.py")
    }
    listed = set(SETUPTOOLS["packages"])
    assert found <= listed, f"add to [tool.setuptools] packages: {sorted(found - listed)}"


def test_every_data_folder_is_mapped_into_the_package():
    mapping = SETUPTOOLS["package-dir"]
    data = SETUPTOOLS["package-data"]
    for name in _resources.FOLDERS:
        pkg = "rbtools._data." + name.replace("/", ".")
        assert mapping.get(pkg) == name, pkg
        assert pkg in SETUPTOOLS["packages"] and data.get(pkg), pkg
        globs = data[pkg]
        files = [p for g in globs for p in (ROOT / name).glob(g)]
        assert files, f"{name}: nothing matches {globs}"
    # every runtime file of generated/ matches a glob (artifacts, kernels.c, manifest)
    gen = data["rbtools._data.generated"]
    for p in (ROOT / "generated").iterdir():
        assert any(p.match(g) for g in gen), f"generated/{p.name} would not be in the wheel"
    m = json.loads((ROOT / "generated" / "manifest.json").read_text())
    for _, name, _ in freshness.manifest_artifacts(m):
        assert any(Path(name).match(g) for g in gen), name
    assert data["rbtools"] == ["py.typed"] and (ROOT / "rbtools" / "py.typed").is_file()


def test_one_version_number():
    assert "version" not in PYPROJECT["project"]
    assert PYPROJECT["project"]["dynamic"] == ["version"]
    assert SETUPTOOLS["dynamic"]["version"] == {"attr": "rbtools.__version__"}
    assert re.fullmatch(r"\d+\.\d+\.\d+", rb.__version__)
    assert f"## {rb.__version__}" in (ROOT / "CHANGELOG.md").read_text()


def test_license_file():
    assert PYPROJECT["project"]["license"] == "MIT"
    assert PYPROJECT["project"]["license-files"] == ["LICENSE"]
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")


@pytest.mark.parametrize("command", ["reproduce", "derive-check"])
def test_commands_without_a_rover_refuse_rover(capsys, tmp_path, command):
    out = tmp_path / "report"
    extra = ["--out", str(out)] if command == "reproduce" else []
    code = cli.main([command, "--rover", str(PAPER_ROVER_FILE), *extra, "--quiet"])
    err = capsys.readouterr().err
    assert code == cli.EXIT_USER_ERROR and "--rover" in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_report_reads_the_stored_dynamics_results_into_a_new_folder(tmp_path):
    """``reproduce --out DIR`` (no --dynamics): the shipped MuJoCo results and their
    figures, as in reports/ (the summary counts do not depend on the folder)."""
    assert (D.STORED / "dynamics_scenarios.json").is_file()
    sec = D.build(Context(out=tmp_path))
    assert sec.tables and "No stored MuJoCo results" not in (sec.text_after or "")
    assert sec.figures and all((tmp_path / "figures" / f).is_file() for f, _ in sec.figures)
    assert not (tmp_path / "data").exists()  # read from the package, not copied


def test_results_in_the_output_folder_come_first(tmp_path):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "dynamics_sweep.json").write_text('{"mine": 1}')
    assert D._load(tmp_path, "sweep") == {"mine": 1}
    assert D._load(tmp_path, "crosscheck") == json.loads(
        (D.STORED / "dynamics_crosscheck.json").read_text()
    )
    assert D._load(tmp_path, "no_such_study") is None
