"""Design sweeps: every metric over a design of experiments, locally in chunks or on a
Dask cluster.

:func:`sweep` evaluates a full grid, a Latin hypercube or a Sobol sequence over rover
parameters x friction x step height x preload and returns a ``pandas.DataFrame`` with
one row per point: a column per parameter, then the metrics (SI units):

``min_preload``
    :func:`rbtools.min_preload_batch` (N*m; NaN where no preload starts the climb),
    the default drive rule; grouped by distinct rover.
``min_friction``
    :func:`rbtools.min_friction` (-) at the point's step height.
``climbable_height``, ``climbable_limited_by``
    :func:`rbtools.climbable_height` (m) with the point's friction and preload.
``flat_load_A``, ``flat_load_B``, ``flat_load_C``, ``load_disparity``
    flat-ground vertical reactions (N) and ``max_i |R_i - W/3| / (W/3)``.

The last three families run on the batch evaluation of many designs at once
(:mod:`rbtools.step.designs`, the same answers as the scalar functions).  The points
are cut into chunks of ``chunk_size``; each chunk is one task
(:func:`evaluate_chunk`, a plain function of plain data), evaluated here with a
progress bar on stderr, or with ``scheduler=`` on an existing Dask cluster
(``dask.distributed``, the ``sweep`` extra) with identical results.  With
``directory=`` every finished chunk is kept on disk (Parquet) and a rerun of the same
sweep skips it: an interrupted sweep resumes.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
from dataclasses import fields
from pathlib import Path

import numpy as np

from rbtools import assumptions as asm
from rbtools.progress import Progress
from rbtools.rover import RANGE_FIELDS, Rover
from rbtools.statics import loads
from rbtools.step.designs import (
    DESIGN_FIELDS,
    DesignRows,
    check_drives,
    climbable_height_designs,
    flat_loads_designs,
    min_friction_designs,
)
from rbtools.step.phase import Direction
from rbtools.step.preload import min_preload_batch

__all__ = [
    "METRICS",
    "PARAMETERS",
    "evaluate_chunk",
    "plot_sensitivity",
    "points",
    "saltelli_points",
    "sensitivity",
    "sensitivity_sweep",
    "sweep",
]

#: the metric families and the columns each adds
METRICS = {
    "min_preload": ("min_preload",),
    "min_friction": ("min_friction",),
    "climbable_height": ("climbable_height", "climbable_limited_by"),
    "flat_loads": ("flat_load_A", "flat_load_B", "flat_load_C"),
    "load_disparity": ("load_disparity",),
}
#: the rover's numbers (not its flag nor its joint ranges, which a sweep keeps)
_ROVER_FIELDS = tuple(
    f.name for f in fields(Rover) if f.name not in ("spring_one_sided", *RANGE_FIELDS)
)
#: what a sweep can vary: the rover's numbers, the friction, the step height, the preload
PARAMETERS = (*_ROVER_FIELDS, "friction", "face_friction", "step_height", "preload")
DESIGNS = ("grid", "lhs", "sobol")


def _check(parameters: dict, metrics, design: str) -> tuple[dict, tuple]:
    if not isinstance(parameters, dict) or not parameters:
        raise ValueError("parameters must be a non-empty dict {name: sequence of values}")
    bad = [p for p in parameters if p not in PARAMETERS]
    if bad:
        raise ValueError(f"unknown sweep parameter(s) {bad}: choose among {', '.join(PARAMETERS)}")
    if "preload" in parameters and "spring_preload" in parameters:
        raise ValueError("give the preload once: 'preload' or 'spring_preload'")
    metrics = tuple(metrics)
    bad = [m for m in metrics if m not in METRICS]
    if bad or not metrics:
        raise ValueError(f"metrics must be among {', '.join(METRICS)}, got {list(metrics)}")
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {', '.join(DESIGNS)}, got {design!r}")
    out = {}
    for name, seq in parameters.items():
        try:
            a = np.asarray(seq, dtype=float).ravel()
        except (TypeError, ValueError):
            raise ValueError(f"parameters[{name!r}] must be a sequence of numbers") from None
        if not a.size or not np.isfinite(a).all():
            raise ValueError(f"parameters[{name!r}] must be finite numbers, got {seq!r}")
        if design != "grid" and a.size != 2:
            raise ValueError(f"with design={design!r}, parameters[{name!r}] must be (low, high)")
        out[name] = a
    return out, metrics


def points(parameters: dict, design: str = "grid", n: int | None = None, seed: int = 0) -> dict:
    """The points of a design of experiments: ``{parameter: (N,) array}``.

    ``"grid"``: the full factorial of the given values (the last parameter varying
    fastest); ``"lhs"`` / ``"sobol"``: ``n`` points of a Latin hypercube or a scrambled
    Sobol sequence (``scipy.stats.qmc``, seeded) in the box ``(low, high)`` of each
    parameter."""
    params, _ = _check(parameters, ("load_disparity",), design)
    names = list(params)
    if design == "grid":
        grid = np.array(list(itertools.product(*params.values())), dtype=float)
        return {k: np.ascontiguousarray(grid[:, i]) for i, k in enumerate(names)}
    if not (isinstance(n, int) and n >= 1):
        raise ValueError(f"design={design!r} needs the number of points n >= 1, got {n!r}")
    from scipy.stats import qmc

    d = len(names)
    if design == "lhs":
        u = qmc.LatinHypercube(d, seed=seed).random(n)
    else:
        s = qmc.Sobol(d, scramble=True, seed=seed)
        m = max(0, math.ceil(math.log2(n)))
        u = s.random_base2(m)[:n]
    lo = np.array([params[k].min() for k in names])
    hi = np.array([params[k].max() for k in names])
    x = lo + u * (hi - lo)
    return {k: np.ascontiguousarray(x[:, i]) for i, k in enumerate(names)}


# -- one chunk: plain data in, plain arrays out (a Dask task) ---------------------------------
def evaluate_chunk(spec: dict, chunk: dict) -> dict:
    """Every metric of ``spec["metrics"]`` at the points ``chunk`` (``{parameter:
    array}``), for the rover ``spec["rover"]`` (a :meth:`Rover.to_dict`) with the
    settings of ``spec`` (friction, face_friction, step_height, mass_model,
    direction).  Returns ``{column: array}``; the same numbers wherever it runs."""
    base = Rover(**spec["rover"])
    n = len(next(iter(chunk.values())))
    cols = {k: np.broadcast_to(np.asarray(v, dtype=float), n) for k, v in chunk.items()}
    if "preload" in cols:
        cols["spring_preload"] = cols.pop("preload")
    field = {f: cols.get(f, np.full(n, getattr(base, f))) for f in _ROVER_FIELDS}
    mm, d = spec["mass_model"], Direction.of(spec["direction"]).value
    fr = cols.get("friction", np.full(n, float(spec["friction"])))
    ffs = spec.get("face_friction")
    ff = cols.get("face_friction", fr if ffs is None else np.full(n, float(ffs)))
    sh = spec.get("step_height")
    H = cols.get("step_height", field["r"] if sh is None else np.full(n, float(sh)))
    theta = np.stack([field[f] for f in DESIGN_FIELDS], axis=1)
    if mm == "wheels":
        wl = np.stack([field["m_body"] * field["g"], field["m_wheel"] * field["g"]], axis=1)
    else:
        asm.check_mass_model(mm)
        wl = np.stack([(field["m_body"] + 3 * field["m_wheel"]) * field["g"], 0 * field["g"]], 1)
    rows = DesignRows(
        np.ascontiguousarray(theta),
        np.ascontiguousarray(wl),
        np.full(n, 1.0 if base.spring_one_sided else 0.0),
        _bogie_columns(base, n),
    )
    out: dict = {}
    metrics = spec["metrics"]
    drives = spec.get("drives", asm.DRIVES)
    if "min_preload" in metrics:
        out["min_preload"] = _min_preload(base, field, fr, ff, H, mm, d)
    if "min_friction" in metrics:
        out["min_friction"] = min_friction_designs(rows, H, direction=d, drives=drives)[0]
    if "climbable_height" in metrics:
        h, lim, _ = climbable_height_designs(rows, fr, face_friction=ff, direction=d, drives=drives)
        out["climbable_height"] = h
        out["climbable_limited_by"] = lim.astype(str)
    if "flat_loads" in metrics or "load_disparity" in metrics:
        Z, disp, valid = flat_loads_designs(rows)
        Z = np.where(valid[:, None], Z, np.nan)
        if "flat_loads" in metrics:
            for i, w in enumerate("ABC"):
                out[f"flat_load_{w}"] = Z[:, i]
        if "load_disparity" in metrics:
            out["load_disparity"] = np.where(valid, disp, np.nan)
    return out


def _bogie_columns(base: Rover, n: int) -> np.ndarray:
    """(n, 2) the rover's ``bogie_range`` (rad; -inf/inf without stops), which a sweep
    keeps: the climbing metrics respect its joint limits (docs/model.md)."""
    lo, hi = base.bogie_range or (-np.inf, np.inf)
    return np.tile([lo, hi], (n, 1))


def _min_preload(base, field, fr, ff, H, mm, d) -> np.ndarray:
    """min_preload_batch per distinct rover (the rows sharing a rover in one call)."""
    n = fr.size
    out = np.full(n, np.nan)
    geo = np.stack([field[f] for f in _ROVER_FIELDS if f != "spring_preload"], axis=1)
    keys, inverse = np.unique(geo, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    names = [f for f in _ROVER_FIELDS if f != "spring_preload"]
    for k, key in enumerate(keys):
        idx = np.flatnonzero(inverse == k)
        try:
            rv = base.with_(**dict(zip(names, (float(x) for x in key))))
            b = min_preload_batch(
                rv,
                fr[idx],
                face_friction=ff[idx],
                step_height=H[idx],
                mass_model=mm,
                direction=d,
                on_invalid="mask",
            )
        except ValueError:
            continue
        out[idx] = np.where(b.valid, b.preload, np.nan)
    return out


# -- the sweep ---------------------------------------------------------------------------------
def _progress(total: int, enabled: bool) -> Progress:
    """The sweep's progress display: chunks done, points in them, rate and time left."""
    return Progress(total, "sweep", enabled=enabled, unit="chunk")


def _digest(obj) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True).encode()).hexdigest()


def _chunk_path(directory: Path, k: int) -> Path:
    return directory / f"chunk-{k:06d}.parquet"


def _write_chunk(directory: Path, k: int, frame) -> None:
    path = _chunk_path(directory, k)
    tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
    frame.to_parquet(tmp, index=False)
    os.replace(tmp, path)


def _spec(rover, metrics, friction, face_friction, step_height, mass_model, d, drives) -> dict:
    """The plain data every chunk is evaluated with (:func:`evaluate_chunk`): the rover
    as a dict, the metrics and the settings where they are not swept (frictions, step
    height in m, mass model, direction ``d``, drives)."""
    return {
        "rover": rover.to_dict(),
        "metrics": list(metrics),
        "friction": float(friction),
        "face_friction": None if face_friction is None else float(face_friction),
        "step_height": None if step_height is None else float(step_height),
        "mass_model": mass_model,
        "direction": d,
        "drives": drives,
    }


def _resumed_chunks(folder: Path, desc: dict, n_chunks: int) -> dict:
    """``{chunk index: frame}`` of the chunks already in ``folder``, after checking
    that it holds this sweep (its ``sweep.json``, written if absent, carries the digest
    of the description ``desc``)."""
    import pandas as pd

    folder.mkdir(parents=True, exist_ok=True)
    desc = {**desc, "digest": _digest(desc)}
    meta = folder / "sweep.json"
    if meta.exists():
        old = json.loads(meta.read_text())
        if old.get("digest") != desc["digest"]:
            raise ValueError(
                f"{folder} holds another sweep (its sweep.json differs): use another "
                "directory or remove it"
            )
    else:
        tmp = meta.with_name(f"sweep.json.{os.getpid()}.tmp")
        tmp.write_text(json.dumps(desc, indent=1, sort_keys=True))
        os.replace(tmp, meta)
    done = {}
    for k in range(n_chunks):
        path = _chunk_path(folder, k)
        if path.exists():
            done[k] = pd.read_parquet(path)
    return done


def _evaluate_chunks(spec: dict, chunks: list, todo: list, scheduler, finish) -> None:
    """:func:`evaluate_chunk` on the chunks ``todo``, here (``scheduler`` None) or as
    tasks on a Dask cluster; ``finish(k, result)`` on each as it is done."""
    if not todo:
        return
    if scheduler is None:
        for k in todo:
            finish(k, evaluate_chunk(spec, chunks[k]))
        return
    from dask.distributed import Client, as_completed

    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        futures = {client.submit(evaluate_chunk, spec, chunks[k], pure=False): k for k in todo}
        for fut in as_completed(futures):
            finish(futures[fut], fut.result())
    finally:
        if client is not scheduler:
            client.close()


def sweep(
    rover: Rover,
    parameters: dict,
    metrics=tuple(METRICS),
    *,
    design: str = "grid",
    n: int | None = None,
    seed: int = 0,
    friction: float = 0.55,
    face_friction: float | None = None,
    step_height: float | None = None,
    mass_model: asm.MassModel = asm.MASS_MODEL,
    direction: Direction | str = asm.DIRECTION,
    drives: str = asm.DRIVES,
    scheduler=None,
    chunk_size: int = 20_000,
    directory: str | os.PathLike | None = None,
    progress: bool = True,
):
    """Evaluate ``metrics`` over a design of experiments; one row per point.

    Parameters
    ----------
    rover : Rover
        The base design; the swept parameters replace its fields.
    parameters : {name: sequence}
        Names among :data:`PARAMETERS`: Rover fields (``L1`` ... ``spring_k``, SI),
        ``friction``, ``face_friction``, ``step_height`` (m), ``preload`` (N*m, the
        spring preload).  With ``design="grid"`` the values of each; otherwise
        ``(low, high)``.
    metrics : names among :data:`METRICS` (default all)
    design : "grid" (default), "lhs" or "sobol"; ``n`` points and ``seed`` for the last
        two (:func:`points`)
    friction, face_friction, step_height : the values where they are not swept
        (step height default the point's ``r``; face friction the point's friction)
    mass_model, direction : as everywhere (:mod:`rbtools.assumptions`)
    drives : "propel" (default) or "brake"
        The signs the free drives of ``min_friction`` and ``climbable_height`` may take
        (docs/model.md, "Drive modes").
    scheduler : None, a Dask scheduler address (``"tcp://host:8786"``) or a
        ``dask.distributed.Client``
        None evaluates here; otherwise each chunk is a task on that cluster (which needs
        rbtools installed on its workers).
    chunk_size : int
        Points per chunk (task).
    directory : path, optional
        Keep each finished chunk as ``chunk-NNNNNN.parquet`` with the sweep's
        description (``sweep.json``); rerunning the same sweep skips the chunks already
        there.  A directory holding another sweep is refused.
    progress : bool
        A progress bar on stderr.

    Returns
    -------
    pandas.DataFrame
        Columns: the parameters, then the metrics' columns (:data:`METRICS`).
        ``attrs["sweep"]``: ``points``, ``chunks``, ``chunks_resumed`` (read back from
        ``directory``, not evaluated again) and ``chunk_size``.
    """
    import pandas as pd

    params, metrics = _check(parameters, metrics, design)
    if not isinstance(rover, Rover):
        raise ValueError(f"rover must be a Rover, got {type(rover).__name__}")
    if not (isinstance(chunk_size, int) and chunk_size >= 1):
        raise ValueError(f"chunk_size must be an integer >= 1, got {chunk_size!r}")
    asm.check_mass_model(mass_model)
    check_drives(drives)
    d = Direction.of(direction).value
    loads(rover, mass_model)
    pts = points({k: v.tolist() for k, v in params.items()}, design, n, seed)
    total = len(next(iter(pts.values())))
    spec = _spec(rover, metrics, friction, face_friction, step_height, mass_model, d, drives)
    chunks = [
        {k: v[s : s + chunk_size] for k, v in pts.items()} for s in range(0, total, chunk_size)
    ]
    folder = None if directory is None else Path(directory)
    done: dict[int, object] = {}
    if folder is not None:
        desc = {
            "spec": spec,
            "parameters": {k: v.tolist() for k, v in params.items()},
            "design": design,
            "n": n,
            "seed": seed,
            "chunk_size": chunk_size,
            "points": total,
        }
        done = _resumed_chunks(folder, desc, len(chunks))

    def finish(k, res):
        fr = pd.DataFrame({**{name: chunks[k][name] for name in params}, **res})
        if folder is not None:
            _write_chunk(folder, k, fr)
        done[k] = fr
        bar.set(len(done), f"{sum(len(x) for x in done.values())} points")

    todo = [k for k in range(len(chunks)) if k not in done]
    resumed = len(done)
    bar = _progress(len(chunks), progress and bool(todo))
    bar.set(len(done))
    _evaluate_chunks(spec, chunks, todo, scheduler, finish)
    bar.close()
    out = pd.concat([done[k] for k in range(len(chunks))], ignore_index=True)
    out.attrs["sweep"] = {
        "points": total,
        "chunks": len(chunks),
        "chunks_resumed": resumed,
        "chunk_size": chunk_size,
    }
    return out


# -- Sobol sensitivity indices (SALib) --------------------------------------------------------
def saltelli_points(
    parameters: dict, n: int = 256, seed: int = 0, second_order: bool = False
) -> dict:
    """Saltelli's design for Sobol indices (``SALib.sample.sobol``, scrambled, seeded):
    ``{parameter: (n (D + 2),) array}`` (``n (2 D + 2)`` with ``second_order``), in
    SALib's row order (per base point: A, the D matrices AB_j, [the BA_j,] B).
    ``parameters``: ``{name: (low, high)}``; ``n`` a power of two."""
    params, _ = _check(parameters, ("load_disparity",), "sobol")
    if not (isinstance(n, int) and n >= 2 and n & (n - 1) == 0):
        raise ValueError(f"n must be a power of two >= 2 (Saltelli's base points), got {n!r}")
    from SALib.sample import sobol as sobol_sample

    names = list(params)
    problem = {
        "num_vars": len(names),
        "names": names,
        "bounds": [[float(params[k].min()), float(params[k].max())] for k in names],
    }
    x = sobol_sample.sample(problem, n, calc_second_order=second_order, scramble=True, seed=seed)
    return {k: np.ascontiguousarray(x[:, i]) for i, k in enumerate(names)}


def sensitivity_sweep(
    rover: Rover,
    parameters: dict,
    metrics=("climbable_height", "load_disparity"),
    *,
    n: int = 256,
    seed: int = 0,
    second_order: bool = False,
    friction: float = 0.55,
    face_friction: float | None = None,
    step_height: float | None = None,
    mass_model: asm.MassModel = asm.MASS_MODEL,
    direction: Direction | str = asm.DIRECTION,
    chunk_size: int = 20_000,
    progress: bool = False,
    drives: str = asm.DRIVES,
):
    """The sweep's metrics on Saltelli's design (:func:`saltelli_points`): a
    ``pandas.DataFrame`` as :func:`sweep` returns (the parameters, then the metrics),
    its rows in Saltelli's order, ready for :func:`sensitivity`.  Evaluated locally in
    chunks by :func:`evaluate_chunk` (the sweep's task), with the sweep's settings."""
    import pandas as pd

    params, metrics = _check(parameters, metrics, "sobol")
    if not isinstance(rover, Rover):
        raise ValueError(f"rover must be a Rover, got {type(rover).__name__}")
    asm.check_mass_model(mass_model)
    loads(rover, mass_model)
    pts = saltelli_points({k: v.tolist() for k, v in params.items()}, n, seed, second_order)
    d = Direction.of(direction).value
    spec = _spec(
        rover, metrics, friction, face_friction, step_height, mass_model, d, check_drives(drives)
    )
    total = len(next(iter(pts.values())))
    frames = []
    starts = range(0, total, chunk_size)
    with _progress(len(starts), progress) as bar:
        for k, s in enumerate(starts):
            chunk = {name: v[s : s + chunk_size] for name, v in pts.items()}
            cols = dict(chunk)
            cols.update(evaluate_chunk(spec, chunk))
            frames.append(pd.DataFrame(cols))
            bar.set(k + 1, f"{s + len(chunk[next(iter(chunk))])} points")
    out = pd.concat(frames, ignore_index=True)
    out.attrs["saltelli"] = {
        "n": n,
        "second_order": second_order,
        "seed": seed,
        "parameters": {k: [float(v.min()), float(v.max())] for k, v in params.items()},
    }
    return out


def _saltelli_structure(X: np.ndarray, second_order: bool) -> bool:
    """Do the rows of ``X`` (points x D) follow Saltelli's scheme (A, AB_j, [BA_j,] B)?"""
    N, D = X.shape
    step = 2 * D + 2 if second_order else D + 2
    if N % step or N == 0:
        return False
    blocks = X.reshape(N // step, step, D)
    A, B = blocks[:, 0], blocks[:, -1]
    for j in range(D):
        want = A.copy()
        want[:, j] = B[:, j]
        if not np.array_equal(blocks[:, 1 + j], want):
            return False
        if second_order:
            want = B.copy()
            want[:, j] = A[:, j]
            if not np.array_equal(blocks[:, 1 + D + j], want):
                return False
    return True


def sensitivity(
    df,
    parameters=None,
    metrics=None,
    *,
    second_order: bool | None = None,
    seed: int = 0,
    conf_level: float = 0.95,
):
    """Sobol sensitivity indices of each metric with respect to each parameter
    (``SALib.analyze.sobol``) from a table on Saltelli's design
    (:func:`sensitivity_sweep`, or any frame whose rows follow :func:`saltelli_points`).

    Parameters
    ----------
    df : pandas.DataFrame
        Columns the parameters and the metrics, rows in Saltelli's order (checked).
    parameters : names (or a ``{name: (low, high)}`` dict), default those of
        ``df.attrs["saltelli"]``
    metrics : metric columns, default every numeric non-parameter column
    second_order : Saltelli's second-order scheme; default from ``df.attrs`` or the
        rows' structure

    Returns
    -------
    pandas.DataFrame
        Index ``(metric, parameter)``; columns ``S1``, ``S1_conf``, ``ST``, ``ST_conf``
        (the first-order and total indices and the half-widths of their bootstrap
        confidence intervals).  A metric with NaN values (e.g. no feasible preload) is
        analysed on its finite values only if none are missing; otherwise its indices
        are NaN.
    """
    import pandas as pd

    meta = df.attrs.get("saltelli", {})
    names = _sensitivity_parameters(df, parameters, meta)
    metrics = _sensitivity_metrics(df, names, metrics)
    X = df[names].to_numpy(dtype=float)
    second_order = _second_order_scheme(X, second_order, meta)
    from SALib.analyze import sobol as sobol_analyze

    problem = {
        "num_vars": len(names),
        "names": names,
        "bounds": [[float(df[p].min()), float(df[p].max())] for p in names],
    }
    rows = []
    for m in metrics:
        y = df[m].to_numpy(dtype=float)
        vals = _sobol_indices(sobol_analyze.analyze, problem, y, second_order, conf_level, seed)
        for i, p in enumerate(names):
            rows.append({"metric": m, "parameter": p, **{k: float(v[i]) for k, v in vals.items()}})
    return pd.DataFrame(rows).set_index(["metric", "parameter"])


def _sensitivity_parameters(df, parameters, meta: dict) -> list:
    """The parameter columns of :func:`sensitivity`: the given names (or a dict's keys),
    else those of the frame's Saltelli description ``meta``; each a column of ``df``."""
    if parameters is None:
        if "parameters" not in meta:
            raise ValueError("give the parameters (the frame carries no Saltelli description)")
        parameters = list(meta["parameters"])
    names = list(parameters)
    missing = [p for p in names if p not in df.columns]
    if missing:
        raise ValueError(f"parameter column(s) {missing} not in the table")
    return names


def _sensitivity_metrics(df, names: list, metrics) -> list:
    """The metric columns of :func:`sensitivity`: the given ones, else every numeric
    column that is not a parameter; at least one, each a numeric column of ``df``."""
    import pandas as pd

    numeric = pd.api.types.is_numeric_dtype
    if metrics is None:
        metrics = [c for c in df.columns if c not in names and numeric(df[c])]
    metrics = list(metrics)
    bad = [m for m in metrics if m not in df.columns or not numeric(df[m])]
    if bad or not metrics:
        raise ValueError(f"metrics must be numeric columns of the table, got {metrics}")
    return metrics


def _second_order_scheme(X: np.ndarray, second_order, meta: dict) -> bool:
    """Whether the rows ``X`` (points x parameters) are Saltelli's second-order scheme:
    as given, else as the frame's description ``meta`` says, else as the rows' structure
    shows; ValueError where the rows do not follow the scheme."""
    if second_order is None:
        second_order = meta.get("second_order")
        if second_order is None:
            second_order = not _saltelli_structure(X, False) and _saltelli_structure(X, True)
    if not _saltelli_structure(X, bool(second_order)):
        raise ValueError(
            "the rows do not follow Saltelli's design (A, AB_j, [BA_j,] B): "
            "use sensitivity_sweep or saltelli_points"
        )
    return bool(second_order)


#: the columns of a :func:`sensitivity` table: first-order and total indices, half-widths
_INDICES = ("S1", "S1_conf", "ST", "ST_conf")


def _sobol_indices(analyze, problem: dict, y: np.ndarray, second_order: bool, conf_level, seed):
    """``{index: (D,) array}`` of :data:`_INDICES` for the metric values ``y``: those
    of ``analyze`` (``SALib.analyze.sobol.analyze``) on the SALib ``problem``, zeros for
    a constant metric (no parameter explains anything), NaN where a value is missing."""
    n = problem["num_vars"]
    if np.isfinite(y).all() and np.ptp(y) > 0:
        s = analyze(problem, y, calc_second_order=second_order, conf_level=conf_level, seed=seed)
        return {k: np.asarray(s[k], float) for k in _INDICES}
    if np.isfinite(y).all():
        return {k: np.zeros(n) for k in _INDICES}
    return {k: np.full(n, np.nan) for k in _INDICES}


def plot_sensitivity(table, path=None, *, title: str | None = None):
    """Bar plot of a :func:`sensitivity` table: one panel per metric, first-order and
    total index per parameter with their confidence intervals.  Saved to ``path`` (PNG)
    if given; returns the matplotlib figure."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    metrics = list(dict.fromkeys(table.index.get_level_values(0)))
    fig, axes = plt.subplots(
        1, len(metrics), figsize=(3.2 * len(metrics) + 1, 3.6), squeeze=False, sharey=True
    )
    for ax, m in zip(axes[0], metrics):
        t = table.loc[m]
        x = np.arange(len(t))
        ax.bar(x - 0.2, t["S1"], 0.4, yerr=t["S1_conf"], label="first order S1", capsize=2)
        ax.bar(x + 0.2, t["ST"], 0.4, yerr=t["ST_conf"], label="total ST", capsize=2)
        ax.set_xticks(x, list(t.index), rotation=45, ha="right")
        ax.set_title(m, fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
    axes[0][0].set_ylabel("Sobol index")
    axes[0][0].legend(fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    if path is not None:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=100)
        plt.close(fig)
    return fig
