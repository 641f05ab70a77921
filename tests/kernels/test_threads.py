"""Thread safety: after ``import rbtools`` the runtime only evaluates generated functions
(no CasADi symbolic graph is built), so answers from many threads are those of a serial
run, bit for bit.

Each workload runs in a subprocess, so that a crash of the interpreter (a CasADi abort
from threads) fails the test instead of killing the test session.
"""

import json
import subprocess
import sys
import textwrap

import pytest

# issue 9's reproducer: min_preload at step heights never seen before, from 8 threads
REPRODUCER = """
import threading, numpy as np, rbtools as rb
r = rb.Rover.paper()
out = {}
def f(t):
    out[t] = [rb.min_preload(r, 0.55, step_height=float(h), mass_model="body")
              for h in np.random.default_rng(t).uniform(0.034, 0.09, 300)]
ts = [threading.Thread(target=f, args=(t,)) for t in range(8)]
[x.start() for x in ts]
[x.join() for x in ts]
serial = {t: [rb.min_preload(r, 0.55, step_height=float(h), mass_model="body")
              for h in np.random.default_rng(t).uniform(0.034, 0.09, 300)] for t in range(8)}
print(json.dumps({"same": out == serial, "n": sum(len(v) for v in out.values())}))
"""

# a mixed workload: every entry point that evaluates generated functions
MIXED = """
import threading, numpy as np, rbtools as rb
from rbtools.step.preload import DRIVE_RULES

def work(seed):
    rng = np.random.default_rng(seed)
    rover = rb.Rover.paper(L2=float(rng.uniform(0.065, 0.08)), spring_k=0.02)
    res = []
    for _ in range(12):
        h = rng.uniform(0.0, 0.03, 3)
        try:
            p = rb.solve_pose(rover, h)
            res.append(("pose", p.theta1, p.psi))
            res.append(("loads", rb.static_reactions(rover, p, on_liftoff="report").vertical))
        except ValueError as exc:
            res.append(("pose error", str(exc)))
        H = float(rng.uniform(0.01, 0.08))
        f = float(rng.uniform(0.3, 1.0))
        for rule in DRIVE_RULES:
            try:
                res.append((rule, rb.min_preload(rover, f, step_height=H, drive_rule=rule)))
            except ValueError as exc:
                res.append((rule, str(exc)))
        try:
            c = rb.against_step(rover, "B", (0.5, 0.0, 1.0), f, step_height=H)
            res.append(("step", c.normal, c.tangential, c.min_margin))
        except ValueError as exc:
            res.append(("step error", str(exc)))
        try:
            o = rb.optimise_preload(rover, f, step_height=H, allow_infeasible=True)
            res.append(("optimise", o.preload, o.min_margin))
        except ValueError as exc:
            res.append(("optimise error", str(exc)))
        b = rb.min_preload_batch(rover, np.linspace(0.4, 1.0, 7), step_height=H,
                                 on_invalid="mask")
        res.append(("batch", [None if not v else float(x) for x, v in zip(b.preload, b.valid)]))
    return repr(res)

serial = [work(s) for s in range(8)]
out = [None] * 8
def run(s):
    out[s] = work(s)
ts = [threading.Thread(target=run, args=(s,)) for s in range(8)]
[t.start() for t in ts]
[t.join() for t in ts]
print(json.dumps({"same": out == serial, "n": len(serial)}))
"""


def _run(code: str, backend: str) -> dict:
    env_code = f"import os; os.environ['RBTOOLS_BACKEND'] = {backend!r}\nimport json\n"
    res = subprocess.run(
        [sys.executable, "-c", env_code + textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, f"exit {res.returncode}: {res.stderr[-2000:]}"
    return json.loads(res.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("backend", ["c", "serialized"])
def test_issue_reproducer_from_8_threads_equals_serial(backend):
    got = _run(REPRODUCER, backend)
    assert got == {"same": True, "n": 2400}


@pytest.mark.parametrize("backend", ["c", "serialized"])
def test_mixed_workload_from_8_threads_equals_serial(backend):
    got = _run(MIXED, backend)
    assert got == {"same": True, "n": 8}


#: modules that compose the generated functions into a CasADi problem of their own (the
#: design NLP, the robust design's scenario NLP, the whole rover's traction polish):
#: built once per structure, under a module lock, never on the evaluation paths above
COMPOSERS = {"design/nlp.py", "design/robust.py", "full/traction.py"}


def test_no_symbolic_graph_after_import():
    """The evaluation modules build no CasADi SX/MX graph: no ``SX.sym``, ``MX.sym``,
    ``jacobian`` or ``substitute`` in rbtools/ (the derivatives are generated); the
    design optimisation's composers build theirs under a lock."""
    from pathlib import Path

    import rbtools

    root = Path(rbtools.__file__).parent
    bad = []
    for p in root.rglob("*.py"):
        text = p.read_text()
        if p.relative_to(root).as_posix() in COMPOSERS:
            assert "threading.RLock()" in text and "with _" in text, p.name
            continue
        for word in ("SX.sym", "MX.sym", "ca.jacobian", "ca.substitute", "ca.hessian"):
            if word in text:
                bad.append(f"{p.relative_to(root)}: {word}")
    assert bad == []
