import fcntl
import math
import os
import pickle

import pytest

import rbtools as rb


@pytest.fixture(scope="session")
def rover() -> rb.Rover:
    return rb.Rover.paper()


@pytest.fixture(scope="session")
def rover_tables() -> rb.Rover:
    """The paper's rover with the wheel-motor mass that reproduces the printed reactions
    of Tables II-V (0.0595 kg instead of the stated 0.052 kg; see docs/errata.md)."""
    return rb.Rover.paper(m_wheel=0.0595)


def deg(x):
    return math.degrees(x)


# -- expensive fixtures built once per test run, shared by the xdist workers ---------------
def once_per_run(tmp_path_factory, name: str, build):
    """``build(folder)`` run once per test run, its result shared by every worker.

    Under pytest-xdist each worker has its own session, so a session fixture would be
    built once per worker; this builds it in a folder all workers share (the parent of
    their temporary folders), under a file lock, and hands the pickled result to the
    others.  The result must not be changed by the tests that use it.
    """
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent
    folder, done = base / f"once-{name}", base / f"once-{name}.pickle"
    with open(base / f"once-{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if not done.exists():
                result = build(folder)
                done.write_bytes(pickle.dumps(result))
            return pickle.loads(done.read_bytes())
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


@pytest.fixture(scope="session")
def paper_report(tmp_path_factory):
    """The reproduction report (without the dynamic scenarios), written once per test
    run (:func:`rbtools.report.__main__.write_report`); read it, never change it."""

    def build(folder):
        from rbtools.report.__main__ import write_report

        return write_report(folder)

    return once_per_run(tmp_path_factory, "paper-report", build)
