"""The outflow of a jam, measured as traffic engineering measures it: a compact jam released into an
empty road, counted by a loop detector downstream of its front (docs/model.md, "The outflow of a
jam").

A ring of N vehicles at rest in cells 0 .. N-1 (the jam start, nsos.point.extensions.STARTS) and L - N
empty cells ahead of the front vehicle; L = N + vmax * steps, so that no released vehicle, moving at
most vmax cells a step, reaches the jam's tail within the run: the road ahead of the jam is as
empty as an infinite one's.  A detector ``detector`` cells ahead of the front (site N - 1 +
detector, nsos.runs.detection) records every step the vehicles that pass it; vehicle k's passage time
t_k (k = 1 .. N, in the order they pass) follows.  The outflow is the inverse mean time headway of
the vehicles k = skip + 1 .. N - skip,

    J_out = sum_seeds (N - 2 skip - 1) / sum_seeds (t_{N-skip} - t_{skip+1}),

a ratio of sums over seeds (unbiased as the seeds grow, unlike the mean of per-seed ratios), its σ
by the delta method from the seeds' spread of the summed headways.  Leaving out the first ``skip``
vehicles leaves out the front vehicle's start into the empty road; leaving out the last leaves out
the jam's end.  Each vehicle counted left a jam that still held others, so J_out is the outflow of
a jam, in vehicles per step.  At p = 0 it is exact: vmax (1 - p0) / (vmax + 1 - p0)
(:func:`exact_outflow`).  Its free-flow density is rho_out = J_out / (vmax - p), the speed of an
isolated NS vehicle.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .detectors import detect_seeds
from ..point.params import ParameterError, Params, check_probability, check_rule
from ..point.readings import DEFAULT

#: cells between the jam's front vehicle and the detector (chosen: several vmax, so that the
#: vehicles passing it have accelerated; docs/model.md)
DEFAULT_DETECTOR = 100
#: vehicles left out at each end of the jam (chosen; at most (N - 2) // 2)
DEFAULT_SKIP = 10
#: the columns of ``nsos outflow``'s table: the point, the measurement's settings, the outflow
OUTFLOW_COLUMNS = ["N", "L", "vmax", "p", "p0", "q", "rule", "steps", "detector", "skip", "seeds", "vehicles",
                   "j_out", "j_out_se", "rho_out", "rho_out_se"]


def exact_outflow(vmax: int, p0: float) -> float:
    """J_out at p = 0 (docs/model.md, "Exact results at p = 0"): vmax (1 - p0) / (vmax + 1 - p0)."""
    return vmax * (1 - p0) / (vmax + 1 - p0)


def exact_outflow_density(vmax: int, p0: float) -> float:
    """rho_out at p = 0, the density of the jam's outflow: (1 - p0) / (vmax + 1 - p0)."""
    return (1 - p0) / (vmax + 1 - p0)


def check(N, vmax, p, q, p0, detector, skip, steps) -> tuple[float, int]:
    """ParameterError naming the first bad setting of a jam's outflow; returns (p0, skip) resolved
    (p0 None: p; skip None: DEFAULT_SKIP, at most (N - 2) // 2)."""
    if isinstance(N, bool) or not isinstance(N, (int, np.integer)) or N < 2:
        raise ParameterError(f"N={N!r} is invalid: a jam needs N >= 2 vehicles (an integer)")
    p0 = p if p0 is None else p0
    for name, val in (("p", p), ("q", q), ("p0", p0)):
        check_probability(name, val, ParameterError)
    if isinstance(detector, bool) or not isinstance(detector, (int, np.integer)) or detector < 1:
        raise ParameterError(f"detector={detector!r} is invalid: the jam fills cells 0 .. N-1, so the detector "
                             "must stand ahead of its front vehicle: an integer >= 1 (cells ahead of cell N-1)")
    skip = min(DEFAULT_SKIP, (N - 2) // 2) if skip is None else skip
    if isinstance(skip, bool) or not isinstance(skip, (int, np.integer)) or skip < 0 or N - 2 * skip < 2:
        raise ParameterError(f"skip={skip!r} is invalid: an integer in [0, (N - 2) // 2] = [0, {(N - 2) // 2}] "
                             f"(N={N}), so that at least one headway is counted")
    if steps is not None and (isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1):
        raise ParameterError(f"steps={steps!r} is invalid: an integer >= 1")
    return float(p0), int(skip)


def default_steps(N: int, vmax: int, p: float, p0: float, detector: int) -> int:
    """A run long enough for every vehicle to pass the detector: twice N over a lower estimate of
    the outflow, (1 - p) exact_outflow(vmax, p0), plus twice the travel to the detector."""
    low = (1 - p) * exact_outflow(vmax, p0)
    if low <= 0:
        raise ParameterError(f"p0={p0:g}, p={p:g}: a standing vehicle never starts (q = 0: the outflow is 0); "
                             "give steps to measure what overtaking lets out")
    return int(math.ceil(2 * N / low + 2 * detector / max(vmax * (1 - p), 1e-9) + 100))


def passage_times(N: int, vmax: int, p: float, q: float, seeds: Sequence[int], *, p0: float | None = None,
                  rule: str = DEFAULT, detector: int = DEFAULT_DETECTOR, steps: int | None = None,
                  threads: int | None = None) -> tuple[np.ndarray, dict]:
    """The steps t[s, k-1] at which the k-th vehicle (k = 1 .. N) passed the detector in seed s's run
    (t = 1 is the first step), and the run's settings {L, steps, detector}: :func:`jam_passage_times`
    of the jam start the settings give (L = N + vmax * steps, module docstring)."""
    p0, _ = check(N, vmax, p, q, p0, detector, 0, steps)
    steps = default_steps(N, vmax, p, p0, detector) if steps is None else int(steps)
    L = N + vmax * steps
    if detector > L - N:
        raise ParameterError(f"detector={detector} is invalid: the road ahead of the jam has {L - N} cells")
    P = Params(L, N / L, vmax, p, q, steps, 0, rule=rule, p0=p0, start="jam")
    times = jam_passage_times(P, seeds, detector, threads=threads)
    return times, {"L": L, "steps": steps, "detector": detector}


def jam_passage_times(P: Params, seeds: Sequence[int], detector: int, *, threads: int | None = None) -> np.ndarray:
    """The steps t[s, k-1] at which the k-th vehicle (k = 1 .. N) of the jam start ``P`` (its N = P.N
    vehicles at rest in cells 0 .. N-1) passed a detector ``detector`` cells ahead of the front
    vehicle in seed s's run (t = 1 is the first step): the point as given, with every rule and
    extension it carries (cruise control, slow-to-start).  ParameterError where a seed's run ended
    before every vehicle passed (raise ``steps``)."""
    if P.start != "jam":
        raise ParameterError(f"start={P.start!r} is invalid: a jam's passage times start from the jam start")
    N, seeds = P.N, [int(s) for s in seeds]
    runs = detect_seeds(P, seeds, [N - 1 + detector], 1, threads=threads)
    times = np.zeros((len(seeds), N), np.int64)
    for i, (_, series) in enumerate(runs):
        cum = np.cumsum(series.count()[:, 0])
        if cum[-1] < N:
            raise ParameterError(f"steps={P.steps} is too short: in seed {seeds[i]} {int(cum[-1])} of the N={N} "
                                 "vehicles passed the detector; raise steps")
        times[i] = np.searchsorted(cum, np.arange(1, N + 1)) + 1
    return times


def outflow_of(times: np.ndarray, first: int, last: int) -> tuple[float, float]:
    """(J, σ_J): the inverse mean time headway of vehicles ``first`` .. ``last`` (1-based, ``first``
    < ``last``) over the seeds of ``times`` (:func:`passage_times`), a ratio of sums; σ by the delta
    method, J σ_T / mean T with T the seeds' summed headways (NaN with one seed)."""
    T = (times[:, last - 1] - times[:, first - 1]).astype(float)
    n = last - first
    J = n / T.mean()
    se = J * T.std(ddof=1) / math.sqrt(len(T)) / T.mean() if len(T) > 1 else math.nan
    return float(J), float(se)


def jam_outflow(N: int, vmax: int, p: float, q: float, seeds: Sequence[int], *, p0: float | None = None,
                rules: Sequence[str] = (DEFAULT,), detector: int = DEFAULT_DETECTOR, skip: int | None = None,
                steps: int | None = None, threads: int | None = None) -> list[dict]:
    """The outflow of a compact jam of ``N`` vehicles (module docstring) under each reading of
    ``rules`` (NS at q = 0: one row whatever the readings), one row of OUTFLOW_COLUMNS each."""
    p0, skip = check(N, vmax, p, q, p0, detector, skip, steps)
    seeds = list(seeds)
    if len(seeds) < 2:
        raise ParameterError(f"seeds={seeds!r} is invalid: the outflow's σ needs two or more seeds")
    rules = list(rules)
    for r in rules:
        check_rule(r)
    rows = []
    for rule in rules if q > 0 else rules[:1]:
        times, run = passage_times(N, vmax, p, q, seeds, p0=p0, rule=rule, detector=detector, steps=steps,
                                   threads=threads)
        J, se = outflow_of(times, skip + 1, N - skip)
        v = vmax - p
        rows.append({"N": N, "L": run["L"], "vmax": vmax, "p": float(p), "p0": p0, "q": float(q), "rule": rule,
                     "steps": run["steps"], "detector": detector, "skip": skip, "seeds": len(seeds),
                     "vehicles": N - 2 * skip, "j_out": J, "j_out_se": se, "rho_out": J / v, "rho_out_se": se / v})
    return rows


def outflow_frame(points: Sequence[dict], seeds: Sequence[int], *, rules: Sequence[str] = (DEFAULT,),
                  detector: int = DEFAULT_DETECTOR, skip: int | None = None, steps: int | None = None,
                  threads: int | None = None, log=None):
    """One table (OUTFLOW_COLUMNS) of :func:`jam_outflow` at each point {N, vmax, p, q, p0}; every
    point is checked before anything runs; ``log(text)`` after each."""
    import pandas as pd

    for pt in points:
        p0, _ = check(pt["N"], pt["vmax"], pt["p"], pt["q"], pt.get("p0"), detector, skip, steps)
        if steps is None:
            default_steps(pt["N"], pt["vmax"], pt["p"], p0, detector)
    rows = []
    for pt in points:
        out = jam_outflow(pt["N"], pt["vmax"], pt["p"], pt["q"], seeds, p0=pt.get("p0"), rules=rules,
                          detector=detector, skip=skip, steps=steps, threads=threads)
        rows += out
        if log:
            for r in out:
                log(f"N={r['N']} vmax={r['vmax']} p={r['p']:g} p0={r['p0']:g} q={r['q']:g} {r['rule']}: "
                    f"J_out = {r['j_out']:.4f} ± {r['j_out_se']:.4f}")
    return pd.DataFrame(rows, columns=OUTFLOW_COLUMNS)
