import math
import os
import shutil
import stat
import sys
from pathlib import Path

import pytest

import rbtools as rb
from tests.support.problems import README_ROBUST
from tests.support.shared import once_per_run


@pytest.fixture(scope="session")
def rover() -> rb.Rover:
    return rb.Rover.paper()


@pytest.fixture(scope="session")
def rover_tables() -> rb.Rover:
    """The paper's rover with the wheel-motor mass that reproduces the printed reactions
    of Tables II-V (0.0595 kg instead of the stated 0.052 kg; see docs/errata.md)."""
    return rb.Rover.paper(m_wheel=0.0595)


def pytest_configure(config):
    """``$CC`` is the suite's compiler cache (tests/support/cached_cc.py) in front of the
    real compiler, so that the libraries the trust-chain tests make the runtime rebuild
    are compiled once, not once a test; set ``RBTOOLS_TEST_NO_CC_CACHE=1`` to compile
    every time.  The cache lives in .pytest_cache/compiled (shared by the workers)."""
    if os.environ.get("RBTOOLS_TEST_NO_CC_CACHE") or "RBTOOLS_TEST_REAL_CC" in os.environ:
        return
    real = next(
        (shutil.which(c) for c in (os.environ.get("CC"), "gcc", "cc") if c and shutil.which(c)),
        None,
    )
    if real is None:
        return
    root = Path(__file__).resolve().parent.parent
    cache = root / ".pytest_cache" / "compiled"
    cache.mkdir(parents=True, exist_ok=True)
    wrapper = cache / "cc"
    text = f'#!/bin/sh\nexec {sys.executable} {root / "tests" / "support" / "cached_cc.py"} "$@"\n'
    if not wrapper.is_file() or wrapper.read_text() != text:
        tmp = cache / f"cc.{os.getpid()}.tmp"
        tmp.write_text(text)
        tmp.chmod(tmp.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
        os.replace(tmp, wrapper)
    os.environ.update(RBTOOLS_TEST_REAL_CC=real, RBTOOLS_TEST_CC_CACHE=str(cache), CC=str(wrapper))


def deg(x):
    return math.degrees(x)


# -- expensive fixtures built once per test run, shared by the xdist workers ---------------
@pytest.fixture(scope="session")
def paper_report(tmp_path_factory):
    """The reproduction report (without the dynamic scenarios), written once per test
    run (:func:`rbtools.report.__main__.write_report`); read it, never change it."""

    def build(folder):
        from rbtools.report.__main__ import write_report

        return write_report(folder)

    return once_per_run(tmp_path_factory, "paper-report", build)


@pytest.fixture(scope="session")
def readme_robust(tmp_path_factory):
    """The README's robust optimum of the paper's rover (:data:`README_ROBUST`),
    optimised once per test run; read it, never change it."""

    def build(folder):
        from rbtools.design.optimise import optimise_design

        kw = dict(README_ROBUST)
        return optimise_design(rb.Rover.paper(), kw.pop("objective"), kw.pop("variables"), **kw)

    return once_per_run(tmp_path_factory, "readme-robust", build)


@pytest.fixture(scope="session")
def regenerated(tmp_path_factory):
    """``(folder, manifest)``: what `make derive` writes now (derive.export.export),
    exported once per test run into a folder of its own; read it, never change it."""

    def build(folder):
        from derive.export import export

        return folder, export(folder)

    return once_per_run(tmp_path_factory, "regenerated", build)
