"""What a simulation job costs: the model behind the job layout (``nsos.planning.plan``), the workflow's
priorities and runtimes (``nsos.pipeline.workflow``) and ``nsos estimate``.

A job's kernel time is its vehicle-updates times the ns per update of its kernel kind
(deterministic, NS or NSOS; times ``g_cost_factor`` where it accumulates g(r)), plus a start-up
overhead per job.  The constants live in ``costmodel.json`` beside this file and are not typed in:
``nsos calibrate`` fits them to the ``benchmark:`` records of a workflow run (:func:`calibrate`,
docs/performance.md, "The cost model").  Curves and blocks are duck-typed (``nsos.planning.plan``).
"""

from __future__ import annotations

import csv
import heapq
import json
from pathlib import Path

import numpy as np

from ..kernels.decisions import draws_nothing
from ..point.params import kernel_point, n_vehicles
from ..point.variants import DEFAULT_MODEL, MODELS

CONSTANTS_FILE = Path(__file__).with_name("costmodel.json")
#: the kernel kinds: deterministic and NS (q = 0, every model), and each model's q > 0 kind
KINDS = ("det", "ns", *dict.fromkeys(m.cost_kind for m in MODELS.values()))
#: kinds whose runtime limit is three times their predicted speed rather than a flat 10 ns per update
SLOW_KINDS = ("twolane",)


def load(path=CONSTANTS_FILE) -> dict:
    return json.loads(Path(path).read_text())


_C = load()
#: ns per vehicle-update inside the jobs of a full run under the two-job load, per kernel kind
LOADED_NS_PER_UPDATE = dict(_C["ns_per_update"])
#: curves that accumulate g(r) cost about this many times more per update
G_COST_FACTOR = float(_C["g_cost_factor"])
#: the work after the simulations (tables, fits with their bootstraps, figures, report: the sum of
#: those jobs) and its longest chain (a table, the longest fit, a figure, the report), seconds
POST_WORK_S = float(_C["post_work_s"])
POST_CHAIN_S = float(_C["post_chain_s"])
#: the one-off compilation of the kernels into an empty numba cache before any simulation
COMPILE_S = float(_C["compile_s"])
#: seconds of interpreter start, imports and numba cache load per simulation job
JOB_OVERHEAD_S = float(_C["job_overhead_s"])


def kind(c) -> str:
    """Which kernel path a curve runs: deterministic (p = q = 0), NS (q = 0), NSOS or the two-lane
    road (q > 0; at q = 0 it is the NS model and runs as one)."""
    if c.q > 0:
        return MODELS[getattr(c, "model", DEFAULT_MODEL)].cost_kind
    return "det" if draws_nothing.py_func(kernel_point(c.vmax, c.p, c.q, **dict(getattr(c, "extensions", ())))) else "ns"


def block_updates(c, b) -> int:
    """Vehicle-updates of one simulation job (``Curve.simulated_steps`` per run)."""
    return sum(n_vehicles(c.L, r) for r in b.densities(c)) * c.simulated_steps() * b.n_seeds()


def ns_per_update(c, speed: dict | None = None) -> float:
    """Predicted ns per vehicle-update of a curve's jobs: the kernel kind's speed (``speed``, else
    the loaded speeds of a full run), times G_COST_FACTOR when it accumulates g(r)."""
    return (speed or LOADED_NS_PER_UPDATE)[kind(c)] * (G_COST_FACTOR if c.rmax else 1)


def job_cost_s(c, b, speed: dict | None = None) -> float:
    """Predicted kernel seconds of one job."""
    return block_updates(c, b) * ns_per_update(c, speed) * 1e-9


def curve_cost_s(c, speed: dict | None = None) -> float:
    return c.updates_per_seed() * c.seeds * ns_per_update(c, speed) * 1e-9


def job_runtime_min(c, b) -> int:
    """Minutes a simulation job may take (for cluster executors): its vehicle-updates at a
    pessimistic 10 ns per update (three times the predicted speed for the slower two-lane kernel),
    at least 5 minutes."""
    per = 3 * ns_per_update(c) * 1e-9 if kind(c) in SLOW_KINDS else 10e-9
    return max(5, int(block_updates(c, b) * per / 60) + 1)


def job_priority(c, b) -> int:
    """Longest simulation jobs first, so that a run does not end with one long job on one core
    while the other idles: priority = 1 + expected kernel seconds."""
    return 1 + int(job_cost_s(c, b))


def schedule(costs, cores: int) -> float:
    """Makespan of the jobs ``costs`` (seconds) on ``cores`` cores, longest first onto the core
    free first: what Snakemake's longest-first priorities do with independent jobs."""
    free = [0.0] * max(1, int(cores))
    for t in sorted(costs, reverse=True):
        heapq.heapreplace(free, free[0] + t)
    return max(free)


# --- calibration from a run's benchmark records ---------------------------------------------------

def benchmark_seconds(path) -> float:
    """The wall seconds ``s`` of one Snakemake ``benchmark:`` record (the mean of its repeats)."""
    with open(path) as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    return float(np.mean([float(r["s"]) for r in rows]))


def fit_speeds(jobs) -> dict:
    """Least-squares fit of ``s = overhead + updates * ns[kind] * 1e-9`` (with a factor ``g`` on the
    updates of curves that accumulate g(r)) to ``jobs``: (kind, has_g, updates, seconds) tuples.
    Returns {"ns_per_update": {kind: ns}, "g_cost_factor", "job_overhead_s", "jobs", "rms_s"}; a kind
    without jobs keeps no entry.  The g factor is the updates-weighted ratio of each kind's g and
    plain speeds, fitted as separate columns."""
    cols = sorted({(k, bool(g)) for k, g, _, _ in jobs})
    if not cols:
        raise ValueError("no simulation benchmark records to calibrate from")
    A = np.zeros((len(jobs), 1 + len(cols)))
    y = np.zeros(len(jobs))
    for i, (k, g, u, s) in enumerate(jobs):
        A[i, 0] = 1.0
        A[i, 1 + cols.index((k, bool(g)))] = u * 1e-9
        y[i] = s
    x, *_ = np.linalg.lstsq(A, y, rcond=None)
    speed = {k: float(x[1 + cols.index((k, False))]) for k in KINDS if (k, False) in cols}
    ratios, weights = [], []
    for k in KINDS:
        if (k, False) in cols and (k, True) in cols:
            ratios.append(x[1 + cols.index((k, True))] / x[1 + cols.index((k, False))])
            weights.append(sum(u for kk, g, u, _ in jobs if kk == k and g))
    g = float(np.average(ratios, weights=weights)) if ratios else G_COST_FACTOR
    return {"ns_per_update": speed, "g_cost_factor": g, "job_overhead_s": float(max(x[0], 0.0)),
            "jobs": len(jobs), "rms_s": float(np.sqrt(np.mean((A @ x - y) ** 2)))}


def calibrate(sim_jobs, post: dict, compile_s: float | None, source: str) -> dict:
    """New constants from a run: ``sim_jobs`` as in :func:`fit_speeds`; ``post`` = {"work_s",
    "chain_s"} of the jobs after the simulations; ``compile_s`` the warm-up job (None: unchanged)."""
    fit = fit_speeds(sim_jobs)
    speed = {**LOADED_NS_PER_UPDATE, **{k: round(v, 3) for k, v in fit["ns_per_update"].items()}}
    return {"ns_per_update": speed, "g_cost_factor": round(fit["g_cost_factor"], 3),
            "job_overhead_s": round(fit["job_overhead_s"], 2), "post_work_s": round(post["work_s"], 1),
            "post_chain_s": round(post["chain_s"], 1),
            "compile_s": round(COMPILE_S if compile_s is None else compile_s, 1),
            "source": f"{source}; {fit['jobs']} simulation jobs, rms residual {fit['rms_s']:.2f} s"}


def write(constants: dict, path=CONSTANTS_FILE) -> None:
    Path(path).write_text(json.dumps(constants, indent=1, sort_keys=True) + "\n")
