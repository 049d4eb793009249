"""The simulations of the slow-to-start study (config ``vdr``; docs/model.md "Slow-to-start and start
configurations", docs/vdr.md), one part at a time, each a tidy table:

  branches_L<L>_p0_<p0>  on the ring of L cells at one p0: the stationary flow from the homogeneous and from the jammed
                 start over a density grid, per p0, for NS (q = 0) and the control p = 0 (whose
                 window is exact) at every ring of ``L``, and for NSOS at each q under each reading
                 of rule 2(II) on the rings of ``nsos_L`` (the readings of a point simulated together)
  outflow        the outflow of a compact jam by a detector downstream (nsos.runs.outflow), per case
                 (the control, NS at each p0, NSOS at each p0, q and reading)
  lifetimes      on the first ring, per seed, the first time the homogeneous start breaks down (the
                 mean speed v̄(t) falls more than 1 below its start's, i.e. a jam has formed), or -1
                 if it survives the run
"""

from __future__ import annotations

import sys
import time

import numpy as np
import pandas as pd

from ...point.grids import expand_grid
from ...runs.outflow import check as check_outflow
from ...runs.outflow import default_steps, jam_outflow
from ...point.params import ParameterError, Params
from ...point.readings import DEFAULT
from ...runs.simulation import run_points, simulate

#: the two start configurations of the hysteresis loop (nsos.point.extensions.STARTS)
BRANCH_STARTS = ("homogeneous", "jam")
#: the prefix of a branches table (branches_L<L>_p0_<p0>); the report reads them together
BRANCHES = "branches"


def branch_parts(vc: dict) -> dict[str, tuple[int, float]]:
    """{part: (L, p0)}: a branches part per ring of ``L`` and p0 (the control goes with the first
    p0), so that the rings' costs spread over the jobs."""
    return {f"{BRANCHES}_L{L}_p0_{p0:g}".replace(".", "_"): (int(L), float(p0)) for L in vc["L"] for p0 in vc["p0"]}


def parts(vc: dict) -> dict[str, tuple[str, ...]]:
    """{part: the tables it writes} (results/vdr/<name>.csv): the branches parts (:func:`branch_parts`),
    the outflow and the lifetimes."""
    return {**{name: (name,) for name in branch_parts(vc)}, "outflow": ("outflow",), "lifetimes": ("lifetimes",)}


def part_priority(vc: dict, part: str) -> int:
    """The order in which Snakemake should start the parts (the higher first), so that no long part
    starts last while the other core idles: the branches parts that run NSOS, by their
    vehicle-updates times readings, then the lifetimes (a scalar run with its series per seed and
    density, seconds of interpreter work each), then the NS-only rings the same way, the outflow
    last (seconds)."""
    def updates(name: str) -> float:
        L, p0 = branch_parts(vc)[name]
        per = sum(len(c["readings"]) * (2 if c["q"] > 0 else 1) for c in cases(vc, L, p0))
        return per * L * seeds_at(vc, L)

    names = sorted(branch_parts(vc), key=updates)
    ns_only = [n for n in names if branch_parts(vc)[n][0] not in vc["nsos_L"]]
    order = ["outflow", *ns_only, "lifetimes", *(n for n in names if n not in ns_only)]
    return 1 + order.index(part)


def gather(tables: dict[str, pd.DataFrame]) -> dict[str, pd.DataFrame]:
    """The study's tables by name with the rings' branches tables joined as ``branches``."""
    rings = [t for name, t in sorted(tables.items()) if name.startswith(f"{BRANCHES}_L")]
    out = {name: t for name, t in tables.items() if not name.startswith(f"{BRANCHES}_L")}
    if rings:
        out[BRANCHES] = pd.concat(rings, ignore_index=True)
    return out


def _log(msg: str) -> None:
    print(f"nsos vdr: {msg}", file=sys.stderr, flush=True)


def seeds_at(vc: dict, L: int) -> int:
    """The seeds of the branches on the ring of L cells (``seeds`` is one per ring of ``L``)."""
    return int(vc["seeds"][list(vc["L"]).index(L)])


def cases(vc: dict, L: int | None = None, p0: float | None = None) -> list[dict]:
    """Every (case, p, p0, q, readings) the branches part of the ring of ``L`` cells at ``p0``
    simulates (None: every ring, every p0): the control p = 0 at the first p0, the NS model under
    slow-to-start at each p0, and NSOS at each q (every configured reading) where ``L`` is one of
    ``nsos_L``."""
    first = float(vc["p0"][0])
    out = ([{"case": "control p = 0", "p": 0.0, "p0": first, "q": 0.0, "readings": [DEFAULT]}]
           if p0 is None or p0 == first else [])
    for p0 in vc["p0"] if p0 is None else [p0]:
        out.append({"case": "NS", "p": float(vc["p"]), "p0": float(p0), "q": 0.0, "readings": [DEFAULT]})
        if L is None or L in vc["nsos_L"]:
            for q in vc["q"]:
                out.append({"case": "NSOS", "p": float(vc["p"]), "p0": float(p0), "q": float(q),
                            "readings": list(vc["readings"])})
    return out


def grid_step(vc: dict) -> float:
    """The spacing of the loops' densities (the resolution of the window's edges)."""
    rhos = expand_grid(vc["grid"])
    return float(rhos[1] - rhos[0]) if len(rhos) > 1 else float("nan")


def _points(vc: dict, c: dict, start: str, rhos, L: int) -> list[Params]:
    return [Params(L, rho, vc["vmax"], c["p"], c["q"], vc["steps"], vc["discard"], rule=c["readings"][0],
                   p0=c["p0"], start=start) for rho in rhos]


def run_branches(vc: dict, L: int, p0: float, name: str) -> dict[str, pd.DataFrame]:
    rhos = expand_grid(vc["grid"])
    seeds = list(range(seeds_at(vc, L)))
    rows = []
    for c in cases(vc, L, p0):
        t0 = time.perf_counter()
        for start in BRANCH_STARTS:
            out = run_points(_points(vc, c, start, rhos, L), seeds, rules=c["readings"], threads=1)
            for rule, results in out.items():
                rows += [{"case": c["case"], "L": L, "vmax": vc["vmax"], "p": c["p"], "p0": c["p0"], "q": c["q"],
                          "rule": rule, "start": start, "rho": r.params.rho, "seed": r.seed, "flow": r.flow,
                          "mean_velocity": r.mean_velocity} for r in results]
        _log(f"branches L={L} {c['case']} p={c['p']:g} p0={c['p0']:g} q={c['q']:g}: {len(rhos)} densities x "
             f"{len(seeds)} seeds x {len(c['readings'])} readings, {time.perf_counter() - t0:.0f} s")
    return {name: pd.DataFrame(rows)}


def run_outflow(vc: dict) -> dict[str, pd.DataFrame]:
    """Per case of the study (:func:`cases`): the outflow of a jam of ``outflow.N`` vehicles
    (nsos.runs.outflow.jam_outflow, every reading at q > 0)."""
    oc = vc["outflow"]
    rows = []
    for c in cases(vc):
        t0 = time.perf_counter()
        out = jam_outflow(oc["N"], vc["vmax"], c["p"], c["q"], range(oc["seeds"]), p0=c["p0"], rules=c["readings"],
                          detector=oc["detector"], skip=oc["skip"])
        rows += [{"case": c["case"], **r} for r in out]
        _log(f"outflow {c['case']} p={c['p']:g} p0={c['p0']:g} q={c['q']:g}: "
             + ", ".join(f"{r['rule']} {r['j_out']:.4f} ± {r['j_out_se']:.4f}" for r in out)
             + f", {time.perf_counter() - t0:.0f} s")
    return {"outflow": pd.DataFrame(rows)}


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
                P = Params(vc["L"][0], rho, vc["vmax"], vc["p"], q, lt["steps"], 0, p0=float(p0), start="homogeneous")
                for seed in range(lt["seeds"]):
                    r = simulate(P, seed, series_every=lt["every"])
                    rows.append({"L": vc["L"][0], "vmax": vc["vmax"], "p": float(vc["p"]), "p0": float(p0), "q": float(q),
                                 "rule": DEFAULT, "rho": P.rho, "seed": seed, "steps": lt["steps"],
                                 "breakdown": breakdown_time(r.vbar, lt["every"])})
        _log(f"lifetimes q={q:g}: {len(rhos)} densities x {lt['seeds']} seeds, {time.perf_counter() - t0:.0f} s")
    return {"lifetimes": pd.DataFrame(rows)}


def check(vc: dict) -> None:
    """ParameterError naming the first bad setting of a vdr config (every point of every part is
    built once before anything runs)."""
    if vc["discard"] >= vc["steps"]:
        raise ParameterError(f"vdr.discard={vc['discard']} is invalid: it must be below vdr.steps={vc['steps']}")
    Ls, seeds = list(vc["L"]), list(vc["seeds"])
    if len(Ls) != len(seeds):
        raise ParameterError(f"vdr.seeds={seeds!r} is invalid: one number of seeds per ring of vdr.L={Ls!r}")
    if len(set(Ls)) != len(Ls) or Ls != sorted(Ls):
        raise ParameterError(f"vdr.L={Ls!r} is invalid: distinct ring lengths in increasing order")
    missing = [L for L in vc["nsos_L"] if L not in Ls]
    if missing:
        raise ParameterError(f"vdr.nsos_L={list(vc['nsos_L'])!r} is invalid: {missing[0]} is not a ring of vdr.L={Ls!r}")
    rhos = expand_grid(vc["grid"])
    if len(rhos) < 2 or not np.allclose(np.diff(rhos), grid_step(vc)):
        raise ParameterError(f"vdr.grid={vc['grid']!r} is invalid: the window's width needs two or more equally "
                             "spaced densities")
    for L in Ls:
        for c in cases(vc, L):
            for start in BRANCH_STARTS:
                _points(vc, c, start, rhos, L)
            for rule in c["readings"]:
                Params(L, 0.1, vc["vmax"], c["p"], c["q"], vc["steps"], vc["discard"], rule=rule, p0=c["p0"])
    oc = vc["outflow"]
    for c in cases(vc):
        try:
            p0, _ = check_outflow(oc["N"], vc["vmax"], c["p"], c["q"], c["p0"], oc["detector"], oc["skip"], None)
            default_steps(oc["N"], vc["vmax"], c["p"], p0, oc["detector"])
        except ParameterError as e:
            raise ParameterError(f"vdr.outflow: {e}") from None
    for rho in expand_grid(vc["lifetime"]["grid"]):
        Params(Ls[0], rho, vc["vmax"], vc["p"], 0.0, vc["lifetime"]["steps"], 0, start="homogeneous")


def run_part(vc: dict, part: str) -> dict[str, pd.DataFrame]:
    """The tables of one part (:func:`parts`) of the study configured by ``vc`` (config ``vdr``)."""
    if part not in parts(vc):
        raise ValueError(f"part={part!r} is invalid: one of {', '.join(parts(vc))}")
    if part in branch_parts(vc):
        return run_branches(vc, *branch_parts(vc)[part], part)
    return {"outflow": run_outflow, "lifetimes": run_lifetimes}[part](vc)


def warm() -> None:
    """Compile what the parts run: a sweep under one and under several readings, a scalar replica
    with its series, the lanes with a detector (numba's cache then serves the parts that run side by
    side)."""
    vc = {"L": 60, "vmax": 5, "p": 0.25, "steps": 20, "discard": 10}
    for c in ({"p": 0.25, "p0": 0.5, "q": 0.0, "readings": [DEFAULT]},
              {"p": 0.25, "p0": 0.5, "q": 0.25, "readings": ["headway", "gap", "ns-failure"]}):
        run_points(_points(vc, c, "homogeneous", [0.2, 0.3], 60), range(3), rules=c["readings"])
    simulate(Params(60, 0.2, 5, 0.25, 0.25, 20, 0, p0=0.5, start="homogeneous"), 0, series_every=2)
    jam_outflow(10, 5, 0.25, 0.25, range(2), p0=0.5, rules=["headway", "gap"])  # the detectors' lanes
