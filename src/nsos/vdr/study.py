"""The simulations of the slow-to-start study (config ``vdr``; docs/model.md "Slow-to-start and start
configurations", docs/vdr.md), one part at a time, each a tidy table:

  branches   the stationary flow from the homogeneous and from the jammed start over a density grid,
             per p0, for NS (q = 0), for the control p = 0 (whose window is exact) and for NSOS at each q
             under each reading of rule 2(II) (the readings of a point simulated together)
  lifetimes  per seed, the first time the homogeneous start breaks down (the mean speed v̄(t) falls
             more than 1 below its start's, i.e. a jam has formed), or -1 if it survives the run
"""

from __future__ import annotations

import sys
import time

import numpy as np
import pandas as pd

from ..grids import expand_grid
from ..params import ParameterError, Params
from ..readings import DEFAULT
from ..simulate import run, run_points

#: the tables each part writes (results/vdr/<name>.csv)
PARTS = {"branches": ("branches",), "lifetimes": ("lifetimes",)}
#: the two start configurations of the hysteresis loop (nsos.extensions.STARTS)
BRANCH_STARTS = ("homogeneous", "jam")


def _log(msg: str) -> None:
    print(f"nsos vdr: {msg}", file=sys.stderr, flush=True)


def cases(vc: dict) -> list[dict]:
    """Every (case, p, p0, q, readings) the branches part simulates: the NS model under slow-to-start
    at each p0, the control p = 0 at the first p0, and NSOS at each q (every configured reading)."""
    out = [{"case": "control p = 0", "p": 0.0, "p0": float(vc["p0"][0]), "q": 0.0, "readings": [DEFAULT]}]
    for p0 in vc["p0"]:
        out.append({"case": "NS", "p": float(vc["p"]), "p0": float(p0), "q": 0.0, "readings": [DEFAULT]})
        for q in vc["q"]:
            out.append({"case": "NSOS", "p": float(vc["p"]), "p0": float(p0), "q": float(q),
                        "readings": list(vc["readings"])})
    return out


def grid_step(vc: dict) -> float:
    """The spacing of the loops' densities (the resolution of the window's edges)."""
    rhos = expand_grid(vc["grid"])
    return float(rhos[1] - rhos[0]) if len(rhos) > 1 else float("nan")


def _points(vc: dict, c: dict, start: str, rhos) -> list[Params]:
    return [Params(vc["L"], rho, vc["vmax"], c["p"], c["q"], vc["steps"], vc["discard"], rule=c["readings"][0],
                   p0=c["p0"], start=start) for rho in rhos]


def run_branches(vc: dict) -> dict[str, pd.DataFrame]:
    rhos = expand_grid(vc["grid"])
    seeds = list(range(vc["seeds"]))
    rows = []
    for c in cases(vc):
        t0 = time.perf_counter()
        for start in BRANCH_STARTS:
            out = run_points(_points(vc, c, start, rhos), seeds, rules=c["readings"], threads=1)
            for rule, results in out.items():
                rows += [{"case": c["case"], "L": vc["L"], "vmax": vc["vmax"], "p": c["p"], "p0": c["p0"], "q": c["q"],
                          "rule": rule, "start": start, "rho": r.params.rho, "seed": r.seed, "flow": r.flow,
                          "mean_velocity": r.mean_velocity} for r in results]
        _log(f"branches {c['case']} p={c['p']:g} p0={c['p0']:g} q={c['q']:g}: {len(rhos)} densities x "
             f"{len(seeds)} seeds x {len(c['readings'])} readings, {time.perf_counter() - t0:.0f} s")
    return {"branches": pd.DataFrame(rows)}


def breakdown_time(vbar: np.ndarray, every: int) -> int:
    """The first time t = k * every at which the mean speed v̄(t) lies more than 1 below the start's
    v̄(0) (a jam has formed: the homogeneous state keeps v̄ within p of its start, a single random
    braking costs 1/N, a jam whole units), or -1 if it never does."""
    below = np.flatnonzero(vbar < vbar[0] - 1)
    return int(below[0] * every) if below.size else -1


def run_lifetimes(vc: dict) -> dict[str, pd.DataFrame]:
    lt = vc["lifetime"]
    rhos = expand_grid(lt["grid"])
    rows = []
    for q in [0.0, *vc["q"]]:
        t0 = time.perf_counter()
        for p0 in vc["p0"]:
            for rho in rhos:
                P = Params(vc["L"], rho, vc["vmax"], vc["p"], q, lt["steps"], 0, p0=float(p0), start="homogeneous")
                for seed in range(lt["seeds"]):
                    r = run(P, seed, series_every=lt["every"])
                    rows.append({"L": vc["L"], "vmax": vc["vmax"], "p": float(vc["p"]), "p0": float(p0), "q": float(q),
                                 "rule": DEFAULT, "rho": P.rho, "seed": seed, "steps": lt["steps"],
                                 "breakdown": breakdown_time(r.vbar, lt["every"])})
        _log(f"lifetimes q={q:g}: {len(rhos)} densities x {lt['seeds']} seeds, {time.perf_counter() - t0:.0f} s")
    return {"lifetimes": pd.DataFrame(rows)}


def check(vc: dict) -> None:
    """ParameterError naming the first bad setting of a vdr config (every point of both parts is
    built once before anything runs)."""
    if vc["discard"] >= vc["steps"]:
        raise ParameterError(f"vdr.discard={vc['discard']} is invalid: it must be below vdr.steps={vc['steps']}")
    rhos = expand_grid(vc["grid"])
    if len(rhos) < 2 or not np.allclose(np.diff(rhos), grid_step(vc)):
        raise ParameterError(f"vdr.grid={vc['grid']!r} is invalid: the window's width needs two or more equally "
                             "spaced densities")
    for c in cases(vc):
        for start in BRANCH_STARTS:
            _points(vc, c, start, expand_grid(vc["grid"]))
            for rule in c["readings"]:
                Params(vc["L"], 0.1, vc["vmax"], c["p"], c["q"], vc["steps"], vc["discard"], rule=rule, p0=c["p0"])
    for rho in expand_grid(vc["lifetime"]["grid"]):
        Params(vc["L"], rho, vc["vmax"], vc["p"], 0.0, vc["lifetime"]["steps"], 0, start="homogeneous")


RUNNERS = {"branches": run_branches, "lifetimes": run_lifetimes}


def run_part(vc: dict, part: str) -> dict[str, pd.DataFrame]:
    """The tables of one part (PARTS) of the study configured by ``vc`` (config ``vdr``)."""
    if part not in RUNNERS:
        raise ValueError(f"part={part!r} is invalid: one of {', '.join(RUNNERS)}")
    return RUNNERS[part](vc)


def warm() -> None:
    """Compile what the parts run: a sweep under one and under several readings, a scalar replica
    with its series (numba's cache then serves the parts that run side by side)."""
    vc = {"L": 60, "vmax": 5, "p": 0.25, "steps": 20, "discard": 10}
    for c in ({"p": 0.25, "p0": 0.5, "q": 0.0, "readings": [DEFAULT]},
              {"p": 0.25, "p0": 0.5, "q": 0.25, "readings": ["headway", "gap", "ns-failure"]}):
        run_points(_points(vc, c, "homogeneous", [0.2, 0.3]), range(3), rules=c["readings"])
    run(Params(60, 0.2, 5, 0.25, 0.25, 20, 0, p0=0.5, start="homogeneous"), 0, series_every=2)
