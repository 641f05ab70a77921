"""Expensive test fixtures built once per test run and shared by the xdist workers."""

import fcntl
import os
import pickle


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
