"""A fair comparison of design optimisers on one problem.

The problem: the paper's rover at f = 0.55 (ground and face), maximise the climbable
step height (``rbtools.climbable_height``: the largest h such that every step up to h
can be started, all three phases) over the link lengths L1-L4, each within +-30 % of
the paper's value; the other fields stay the paper's.

The methods, on the same bounds and the same budget of model evaluations:

* random search: uniform designs in the box;
* CMA-ES (PyPI ``cma``), started at the paper's design with sigma = 1/4 of the box,
  restarted with a doubled population (IPOP) when it stops before the budget;
* a genetic algorithm (``pymoo``'s GA, single objective);
* the gradient method: ``rbtools.optimise_design`` (IPOPT over the generated functions,
  exact derivatives) with multi-start (the paper's design, then Latin-hypercube starts).

What a "model evaluation" is.  For the three black-box methods one evaluation is one
design's climbable height (``rbtools.step.designs.climbable_height_designs``: every
phase's margin bracketed on its breakpoints and bisected; the stored run in
reports/data/design_comparison.json used the earlier 48-height scan); they evaluate
their populations in one batch call.  For the gradient method it is what
``optimise_design`` reports as ``evaluations``: the points at which IPOPT evaluated the
NLP's constraints (each one evaluates every phase at every checked height, 8 or more,
with no scan); the derivative callbacks at those points (gradient, Jacobian, Hessian)
are counted separately and reported as "IPOPT callbacks" (all of ``nlp_f``, ``nlp_g``,
``nlp_grad_f``, ``nlp_jac_g``, ``nlp_hess_l``).  The gradient method's curve shows each
solve's design at the cumulative count of evaluations, valued by the exact climbable
height (not the NLP's own value), so that every curve measures the same thing.

Multimodality.  The problem is multimodal in h, not (as found here) in L1-L4: the set
of heights a design can start is not an interval (a band of infeasible heights below a
feasible one: the pressed wheel's face contact changes with the height), so the
NLP's first optimum can be a design that fails at a lower step.  ``optimise_design``
checks each optimum on a dense scan, adds the failing heights to the NLP and re-solves
from the best designs (its ``notes`` say where).  Multi-start (``starts``) covers
several basins of the geometry; the study reports each start's value.

    .venv/bin/python studies/plot_design_comparison.py [out.png] [--quick] [--json PATH]

Importable: :func:`compute` and :func:`plot` (used by the report,
``rbtools.report.design``, which reads the stored ``reports/data/design_comparison.json``
that ``main`` writes).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

import rbtools as rb
from rbtools.report.core import save_figure
from rbtools.step.designs import climbable_height_designs, design_rows

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "reports" / "figures" / "design_comparison.png"
DATA = ROOT / "reports" / "data" / "design_comparison.json"
VARIABLES = ("L1", "L2", "L3", "L4")
FRICTION = 0.55
SPAN = 0.3
METHODS = ("random search", "CMA-ES", "GA (pymoo)", "gradient (IPOPT)")


class _Problem:
    """The black-box objective on the unit box: every call is a batch of designs."""

    def __init__(self, rover: rb.Rover, friction: float = FRICTION, span: float = SPAN):
        self.rover, self.friction = rover, friction
        x0 = np.array([getattr(rover, n) for n in VARIABLES])
        self.lo, self.hi = (1 - span) * x0, (1 + span) * x0
        self.values: list[float] = []

    @property
    def bounds(self) -> dict:
        return {n: (float(a), float(b)) for n, a, b in zip(VARIABLES, self.lo, self.hi)}

    def design(self, u) -> np.ndarray:
        return self.lo + np.clip(np.asarray(u, float), 0.0, 1.0) * (self.hi - self.lo)

    def heights(self, L: np.ndarray) -> np.ndarray:
        L = np.atleast_2d(L)
        rows = design_rows(self.rover, **{n: L[:, i] for i, n in enumerate(VARIABLES)})
        h, _, _ = climbable_height_designs(rows, self.friction)
        return np.nan_to_num(h, nan=0.0)  # no Eq. 20 limit: r not below the bogie span

    def __call__(self, U) -> np.ndarray:
        h = self.heights(self.design(np.atleast_2d(U)))
        self.values.extend(h.tolist())
        return h


def _curve(values) -> tuple[list, list]:
    """(evaluations, best so far) at powers-of-two-ish steps (a compact curve)."""
    v = np.maximum.accumulate(np.asarray(values, float))
    n = v.size
    idx = np.unique(np.r_[np.geomspace(1, n, 60).astype(int), n]) - 1
    return (idx + 1).tolist(), v[idx].tolist()


def random_search(prob: _Problem, budget: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    for k in range(0, budget, 1000):
        prob(rng.uniform(size=(min(1000, budget - k), len(VARIABLES))))


def cma_es(prob: _Problem, budget: int, seed: int) -> None:
    import cma

    rng = np.random.default_rng(seed)
    x0, pop = np.full(len(VARIABLES), 0.5), None
    while len(prob.values) < budget:
        opts = {"bounds": [0, 1], "seed": seed + 1, "verbose": -9}
        if pop is not None:
            opts["popsize"] = pop
        es = cma.CMAEvolutionStrategy(x0, 0.25, opts)
        while not es.stop():
            X = es.ask()
            if len(prob.values) + len(X) > budget:
                break
            es.tell(X, (-prob(np.array(X))).tolist())
        if len(prob.values) + es.popsize > budget:
            break
        pop = 2 * es.popsize  # IPOP restart from a random point
        x0 = rng.uniform(size=len(VARIABLES))
    if len(prob.values) < budget:  # spend the remainder as random designs (never more)
        prob(rng.uniform(size=(budget - len(prob.values), len(VARIABLES))))


def genetic(prob: _Problem, budget: int, seed: int, pop_size: int = 40) -> None:
    from pymoo.algorithms.soo.nonconvex.ga import GA
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize

    class P(Problem):
        def __init__(self):
            super().__init__(n_var=len(VARIABLES), n_obj=1, xl=0.0, xu=1.0)

        def _evaluate(self, x, out, *args, **kwargs):
            out["F"] = -prob(x)

    minimize(
        P(),
        GA(pop_size=pop_size, eliminate_duplicates=True),
        ("n_eval", budget),
        seed=seed,
        verbose=False,
    )
    del prob.values[budget:]  # the last generation may pass the budget: not counted


def gradient(prob: _Problem, starts: int, seed: int) -> dict:
    res = rb.optimise_design(
        prob.rover, "climbable_height", VARIABLES, prob.bounds, FRICTION, starts=starts, seed=seed
    )
    L = np.array([[h["design"][n] for n in VARIABLES] for h in res.history])
    exact = prob.heights(L)  # each solve's design, valued as the black boxes are
    evals = np.cumsum([h["evaluations"] for h in res.history])
    best = np.maximum.accumulate(exact)
    xs, ys = evals.tolist(), best.tolist()
    if res.evaluations > xs[-1]:  # the sensitivity solve at the optimum
        xs.append(int(res.evaluations))
        ys.append(max(ys[-1], float(res.value)))
    detail = res.evaluations_detail
    callbacks = sum(
        int(detail[k]) for k in ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")
    )
    return {
        "best_mm": 1000 * max(float(res.value), float(best[-1])),
        "evaluations": int(res.evaluations),
        "ipopt_callbacks": callbacks,
        "iterations": int(detail["iterations"]),
        "verification_evaluations": int(detail.get("verification", 0)),
        "curve": (xs, (1000 * np.asarray(ys)).tolist()),
        "per_start_mm": [
            {
                "round": h["round"],
                "start": h["start"],
                "nlp_mm": 1000 * h["value"],
                "exact_mm": 1000 * float(e),
                "status": h["status"],
            }
            for h, e in zip(res.history, exact)
        ],
        "design": {n: float(getattr(res.rover, n)) for n in VARIABLES},
        "notes": list(res.notes),
    }


def compute(
    budget: int = 4000,
    seeds: int = 2,
    starts: int = 8,
    rover: rb.Rover | None = None,
    reference: int = 0,
) -> dict:
    """Run every method ``seeds`` times (black boxes: ``budget`` evaluations each, raised
    to the gradient method's largest count if that is more; the gradient method:
    ``starts`` IPOPT starts); with ``reference`` also the best of that many random
    designs (one run, seed 12345).  Returns ``{"methods": {name: {"runs":
    [...]}}, "budget", "paper_mm", "bounds", ...}`` (heights in mm)."""
    rover = rb.Rover.paper() if rover is None else rover
    out: dict = {
        "budget": budget,
        "seeds": seeds,
        "starts": starts,
        "friction": FRICTION,
        "variables": list(VARIABLES),
        "span": SPAN,
        "methods": {},
    }
    base = _Problem(rover)
    out["bounds"] = base.bounds
    out["paper_mm"] = 1000 * float(base.heights(base.design(np.full((1, 4), 0.5)))[0])
    runners = {"random search": random_search, "CMA-ES": cma_es, "GA (pymoo)": genetic}
    # the gradient method first: the black boxes get at least as many evaluations
    for name in (METHODS[-1], *METHODS[:-1]):
        runs = []
        for s in range(seeds):
            prob = _Problem(rover)
            t0 = time.perf_counter()
            if name in runners:
                runners[name](prob, budget, s)
                wall = time.perf_counter() - t0
                v = np.asarray(prob.values)
                runs.append(
                    {
                        "seed": s,
                        "best_mm": 1000 * float(v.max()),
                        "evaluations": int(v.size),
                        "wall_s": wall,
                        "curve": (lambda c: (c[0], (1000 * np.asarray(c[1])).tolist()))(_curve(v)),
                    }
                )
            else:
                r = gradient(prob, starts, s)
                r.update(seed=s, wall_s=time.perf_counter() - t0)
                runs.append(r)
        out["methods"][name] = {"runs": runs}
        if name == METHODS[-1]:
            budget = max(budget, *(r["evaluations"] for r in runs))
            out["budget"] = budget
    out["methods"] = {k: out["methods"][k] for k in METHODS}
    if reference:  # the yardstick: the best of `reference` random designs
        prob = _Problem(rover)
        t0 = time.perf_counter()
        random_search(prob, reference, 12345)
        out["random_reference"] = {
            "evaluations": reference,
            "best_mm": 1000 * float(max(prob.values)),
            "wall_s": time.perf_counter() - t0,
        }
    out["best_known_mm"] = max(r["best_mm"] for m in out["methods"].values() for r in m["runs"])
    return out


def table(d: dict) -> list[dict]:
    """One row per method: best (over seeds, and the worst seed), evaluations, wall time."""
    rows = []
    for name, m in d["methods"].items():
        runs = m["runs"]
        row = {
            "method": name,
            "best_mm": max(r["best_mm"] for r in runs),
            "worst_seed_best_mm": min(r["best_mm"] for r in runs),
            "evaluations": max(r["evaluations"] for r in runs),
            "wall_s": float(np.mean([r["wall_s"] for r in runs])),
        }
        if "ipopt_callbacks" in runs[0]:
            row["ipopt_callbacks"] = max(r["ipopt_callbacks"] for r in runs)
        # evaluations to come within 0.1 mm of the best known value (None: never)
        target = d["best_known_mm"] - 0.1
        hits = []
        for r in runs:
            xs, ys = r["curve"]
            k = next((x for x, y in zip(xs, ys) if y >= target), None)
            hits.append(k)
        row["evals_to_best"] = None if any(h is None for h in hits) else max(hits)
        rows.append(row)
    return rows


def markdown(d: dict) -> str:
    """The comparison table (Markdown)."""
    lines = [
        "| method | best (mm) | worst seed (mm) | evaluations | to within 0.1 mm | wall time (s) |",
        "|---|---|---|---|---|---|",
    ]
    for r in table(d):
        ev = f"{r['evaluations']}"
        if "ipopt_callbacks" in r:
            ev += f" ({r['ipopt_callbacks']} IPOPT callbacks)"
        hit = "not reached" if r["evals_to_best"] is None else f"{r['evals_to_best']}"
        lines.append(
            f"| {r['method']} | {r['best_mm']:.3f} | {r['worst_seed_best_mm']:.3f} | "
            f"{ev} | {hit} | {r['wall_s']:.2f} |"
        )
    return "\n".join(lines)


def plot(path: Path = OUT, data: dict | None = None) -> dict:
    """Best climbable height reached against model evaluations (log x), every method
    and seed; into ``path`` (PNG and SVG).  Returns the data."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = compute() if data is None else data
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    colours = dict(zip(METHODS, ("tab:gray", "tab:blue", "tab:green", "tab:red")))
    for name, m in d["methods"].items():
        for k, r in enumerate(m["runs"]):
            xs, ys = r["curve"]
            ax.step(
                xs,
                ys,
                where="post",
                color=colours.get(name),
                alpha=0.85,
                marker="o" if name.startswith("gradient") else None,
                ms=3,
                label=f"{name} ({r['wall_s']:.1f} s)" if k == 0 else None,
            )
    ax.axhline(
        d["best_known_mm"], color="k", ls=":", lw=1, label=f"best known {d['best_known_mm']:.2f} mm"
    )
    ax.axhline(
        d["paper_mm"], color="k", ls="--", lw=0.8, label=f"paper's design {d['paper_mm']:.2f} mm"
    )
    ax.set_xscale("log")
    ax.set_xlabel(
        "model evaluations (black boxes: climbable-height evaluations; "
        "gradient: IPOPT constraint evaluations)",
        fontsize=8,
    )
    ax.set_ylabel("best climbable step height (mm)")
    ax.set_title(
        f"Paper's rover, f = {d['friction']}, L1-L4 within +-{100 * d['span']:.0f} %: "
        f"{d['seeds']} seed(s) each",
        fontsize=10,
    )
    lo = min(
        d["paper_mm"], min(min(r["curve"][1]) for m in d["methods"].values() for r in m["runs"])
    )
    ax.set_ylim(lo - 2, d["best_known_mm"] + 0.1 * (d["best_known_mm"] - lo) + 1)
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=100)
    plt.close(fig)
    return d


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", type=Path, default=OUT)
    ap.add_argument("--quick", action="store_true", help="a small run (tests)")
    ap.add_argument("--budget", type=int, default=None)
    ap.add_argument("--seeds", type=int, default=None)
    ap.add_argument("--starts", type=int, default=None)
    ap.add_argument(
        "--json",
        type=Path,
        default=None,
        help=f"store the results (default {DATA.relative_to(ROOT)} unless --quick)",
    )
    a = ap.parse_args(argv)
    budget = a.budget or (400 if a.quick else 4000)
    seeds = a.seeds or (1 if a.quick else 2)
    starts = a.starts or (2 if a.quick else 8)
    d = plot(a.out, compute(budget, seeds, starts, reference=0 if a.quick else 10_000))
    store = a.json if a.json is not None else (None if a.quick else DATA)
    if store is not None:
        store.parent.mkdir(parents=True, exist_ok=True)
        store.write_text(json.dumps(d, indent=1) + "\n")
        print(f"wrote {store}")
    print(markdown(d))
    if "random_reference" in d:
        ref = d["random_reference"]
        print(
            f"best of {ref['evaluations']} random designs: {ref['best_mm']:.3f} mm "
            f"({ref['wall_s']:.1f} s)"
        )
    g = d["methods"]["gradient (IPOPT)"]["runs"]
    for r in g:
        print(
            f"gradient seed {r['seed']}: per start (mm, exact): "
            + ", ".join(
                f"r{p['round']}s{p['start']} {p['exact_mm']:.3f}" for p in r["per_start_mm"]
            )
        )
        for note in r["notes"]:
            print(f"  note: {note}")
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
