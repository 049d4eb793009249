"""Python API: run replicas of one parameter point, alone or batched."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Iterable, Sequence

import numpy as np

from . import kernels, observables
from .kernels import twolane
from .params import POINT_COLUMNS, ParameterError, Params, check_rule
from .readings import DEFAULT, READINGS
from .variants import DEFAULT_MODEL, MODELS

#: The columns of one CSV row per (rho, seed); ``nsos simulate`` writes exactly these.
CSV_COLUMNS = [*POINT_COLUMNS, "seed", "flow", "mean_velocity", "success_rate", "order_parameter"]
#: Most replicas advanced together by one structure-of-arrays group (kernels.run_group).
LANES_MAX = 128
#: Extra per-seed scalars the workflow keeps (relaxation, eq. 2; raw counts behind S).
EXTRA_COLUMNS = ["transient_velocity_sum", "draws", "successes"]


def table_columns(model: str = DEFAULT_MODEL, extra: bool = True) -> list[str]:
    """The columns of a simulation table of ``model``: CSV_COLUMNS, EXTRA_COLUMNS (``extra``) and the
    model's own (nsos.variants.Model.columns, e.g. the two-lane road's per-lane flows)."""
    return CSV_COLUMNS + (EXTRA_COLUMNS if extra else []) + list(MODELS[model].columns)


@dataclass
class Result:
    """Observables of one run (one parameter point, one seed).  See ``observables.py``."""

    params: Params
    seed: int
    flow: float
    mean_velocity: float
    success_rate: float
    order_parameter: float
    transient_velocity_sum: float
    draws: int
    successes: int
    g: np.ndarray = field(default_factory=lambda: np.zeros(0))
    series: np.ndarray = field(default_factory=lambda: np.zeros(0))
    series_every: int = 0
    #: the model's further observables (nsos.variants.Model.columns); empty for NSOS
    lanes: dict = field(default_factory=dict)

    @property
    def N(self) -> int:
        return self.params.N

    def row(self) -> dict:
        return {**self.params.columns(), "seed": self.seed, "flow": self.flow, "mean_velocity": self.mean_velocity,
                "success_rate": self.success_rate, "order_parameter": self.order_parameter,
                "transient_velocity_sum": self.transient_velocity_sum, "draws": self.draws,
                "successes": self.successes, **self.lanes}

    @property
    def vbar(self) -> np.ndarray:
        """Decimated v̄(t) = (1/N) sum_j v_j(t) at t = 0, series_every, 2*series_every, ..."""
        return self.series / self.N


def _result(P: Params, seed: int, counters, gcount, series=None, series_every=0) -> Result:
    N, T = P.N, P.T
    g = observables.correlation(gcount, N, P.L) if P.rmax > 0 else np.zeros(0)
    further = MODELS[P.model].observables
    lanes = ({k: float(x) for k, x in getattr(observables, further)(counters, P.L, N, T).items()} if further else {})
    return Result(params=P, seed=int(seed), flow=float(observables.flow(counters, P.L, T)),
                  mean_velocity=float(observables.mean_velocity(counters, N, T)),
                  success_rate=float(observables.success_rate(counters)),
                  order_parameter=float(observables.order_parameter(counters, P.L, T)),
                  transient_velocity_sum=float(observables.transient_velocity_sum(
                      counters, N, P.discard, observables.start_speed_sum(P.L, N, P.vmax, P.start))),
                  draws=int(counters[kernels.C_DRAWS]), successes=int(counters[kernels.C_SUCCESS]),
                  g=g, series=np.zeros(0) if series is None else series.astype(float), series_every=series_every,
                  lanes=lanes)


def _check_every(name, val):
    if not isinstance(val, (int, np.integer)) or isinstance(val, bool) or val < 0:
        raise ParameterError(f"{name}={val!r} is invalid: {name} must be an integer >= 0")


def run(P: Params, seed: int, *, series_every: int = 0, g_every: int = 1) -> Result:
    """One replica of the point ``P`` (its model, reading and all) from its start configuration.

    ``P.rmax > 0`` accumulates g(r) for r = 0..rmax (eq. 3) every ``g_every``-th sampled step;
    ``series_every > 0`` also records the decimated mean-velocity series v̄(t) (``Result.vbar``)."""
    _check_every("series_every", series_every)
    _check_every("g_every", g_every)
    s0, s1 = P.stream(seed)
    nser = P.steps // series_every + 1 if series_every > 0 else 0
    series = np.zeros(nser, np.int64)
    counters, gcount = _REPLICA[P.model](P, max(1, int(g_every)), s0, s1, series, series_every)
    return _result(P, seed, counters, gcount, series, series_every)


def _ring_replica(P, g_every, s0, s1, series, series_every):
    counters = np.zeros(kernels.N_COUNTERS, np.int64)
    gcount = np.zeros(P.rmax + 1, np.int64)
    kernels.run_replica(P.L, P.N, P.kernel_point(), P.rule_code, (P.steps, P.discard), s0, s1, counters,
                        (P.rmax, g_every, gcount), (series, series_every))
    return counters, gcount


def _twolane_replica(P, g_every, s0, s1, series, series_every):
    counters = np.zeros(twolane.N_COUNTERS_TWOLANE, np.int64)
    twolane.run_replica(P.L, P.N, P.kernel_point(), P.steps, P.discard, s0, s1, counters, series,
                        series_every)
    return counters, np.zeros(1, np.int64)


def simulate(L: int, rho: float, vmax: int, p: float, q: float, steps: int, discard: int, seed: int,
             rmax: int = 0, series_every: int = 0, g_every: int = 1, rule: str = DEFAULT,
             model: str = DEFAULT_MODEL, **extensions) -> Result:
    """Run one replica of the NSOS model (q = 0: the NS model) from its start configuration: :func:`run`
    of ``Params(L, rho, vmax, p, q, steps, discard, rmax, rule, model, **extensions)`` (the extension
    parameters by name: ``start``, ``p0``, ``cruise``; nsos.extensions.EXTENSIONS).

    ``rule`` is the reading of rule 2(II) (``nsos.readings.READINGS``: "headway", the default, "gap" or
    "ns-failure"; docs/model.md).  The random stream of a (point, seed) is the same for every rule.
    ``model="twolane"`` runs the two-lane road instead (``nsos.kernels.twolane``; q is its lane-change
    probability, rho = N/L < 2, no rule and no g(r)); at q = 0 it is the NS model bit for bit.
    """
    return run(Params(L, rho, vmax, p, q, steps, discard, rmax, rule, model, **extensions), seed,
               series_every=series_every, g_every=g_every)


def simulate_batch(L: int, rhos: Iterable[float], seeds: Iterable[int], vmax: int, p: float, q: float,
                   steps: int, discard: int, rmax: int = 0, g_every: int = 1, threads: int | None = None,
                   lanes: int = LANES_MAX, rule: str = DEFAULT, model: str = DEFAULT_MODEL,
                   **extensions) -> list[Result]:
    """Every (rho, seed) pair (rho-major order) in one numba call (:func:`run_points`).

    The seeds of one density advance together in structure-of-arrays groups of at most ``lanes``
    replicas (``kernels.run_group``), the groups spread over ``threads`` threads.  Each
    replica owns its random stream, so the results are bit-identical to calling :func:`simulate`
    for each pair, for any ``threads`` and ``lanes``.  ``model="twolane"``: the two-lane road, one
    replica per numba task (``kernels.twolane.run_batch``), equally bit-identical to :func:`simulate`.
    """
    return simulate_readings(L, rhos, seeds, vmax, p, q, steps, discard, rmax, g_every, threads, lanes, (rule,),
                             model, **extensions)[rule]


def simulate_readings(L: int, rhos: Iterable[float], seeds: Iterable[int], vmax: int, p: float, q: float,
                      steps: int, discard: int, rmax: int = 0, g_every: int = 1, threads: int | None = None,
                      lanes: int = LANES_MAX, rules: Sequence[str] = (DEFAULT,),
                      model: str = DEFAULT_MODEL, **extensions) -> dict[str, list[Result]]:
    """:func:`simulate_batch` under each reading of ``rules`` (``nsos.readings.READINGS``) at once:
    {rule: results} (:func:`run_points`)."""
    rules = _check_rules(rules)
    rhos, seeds = list(rhos), list(seeds)
    if not rhos or not seeds:
        raise ParameterError("rho/seeds are invalid: need at least one density and one seed")
    points = [Params(L, r, vmax, p, q, steps, discard, rmax, rules[0], model, **extensions) for r in rhos]
    return run_points(points, seeds, g_every=g_every, threads=threads, lanes=lanes, rules=rules)


def _check_rules(rules) -> list[str]:
    rules = list(rules)
    if not rules or len(set(rules)) != len(rules):
        raise ParameterError(f"rules={rules!r} is invalid: need one or more distinct readings")
    return rules


def _check_count(name, val):
    if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or val < 1:
        raise ParameterError(f"{name}={val!r} is invalid: {name} must be an integer >= 1")


def group_width(n_seeds: int, n_points: int, lanes: int, threads: int | None, lanes_name: str = "lanes") -> int:
    """Replicas per structure-of-arrays group when ``n_seeds`` seeds of each of ``n_points`` points
    run on ``threads`` threads (numba's thread count, set here; None: numba's setting), at most
    ``lanes`` per group: enough groups to keep every thread busy, each as wide as possible (wider = faster)."""
    _check_count(lanes_name, lanes)
    import numba

    if threads is not None:
        _check_count("threads", threads)
        numba.set_num_threads(min(int(threads), numba.config.NUMBA_NUM_THREADS))
    per_point = -(-numba.get_num_threads() // n_points)
    return max(1, min(int(lanes), -(-n_seeds // per_point)))


def run_points(points: Sequence[Params], seeds: Sequence[int], *, g_every: int = 1, threads: int | None = None,
               lanes: int = LANES_MAX, rules: Sequence[str] | None = None) -> dict[str, list[Result]]:
    """Every (point, seed) pair (point-major order) in one numba call, the points a density sweep (equal
    but for rho), under each reading of ``rules`` (default: the points' own): {rule: results}.

    The readings of a group's seeds advance together in one structure-of-arrays group
    (``kernels.run_readings``: the random numbers are drawn once, the rows are wider), and every
    result is bit-identical to :func:`run` of its point under that reading; the two-lane road runs
    one replica per numba task (``kernels.twolane.run_batch``)."""
    points, seeds = list(points), list(seeds)
    if not points or not seeds:
        raise ParameterError("rho/seeds are invalid: need at least one density and one seed")
    P0 = points[0]
    if any(replace(P, rho=P0.rho) != P0 for P in points):
        raise ParameterError("points are invalid: a batch is one density sweep (the points differ only in rho)")
    rules = _check_rules([P0.rule] if rules is None else rules)
    for r in rules:
        check_rule(r, P0.model)
    _check_every("g_every", g_every)
    width = group_width(len(seeds), len(points), lanes, threads)
    pairs, Ns, starts = [], [], [0]
    for P in points:
        for a in range(0, len(seeds), width):
            chunk = seeds[a:a + width]
            pairs += [(P, s) for s in chunk]
            Ns.append(P.N)
            starts.append(starts[-1] + len(chunk))
    states = [P.stream(s) for P, s in pairs]
    s0s = np.array([a for a, _ in states], np.uint64)
    s1s = np.array([b for _, b in states], np.uint64)
    return _BATCH[P0.model](P0, pairs, Ns, starts, s0s, s1s, rules, max(1, int(g_every)))


def _ring_batch(P0, pairs, Ns, starts, s0s, s1s, rules, g_every):
    # one reading as an integer: the kernels' code for it is compiled apart from that for several
    codes = np.int64(READINGS.index(rules[0])) if len(rules) == 1 else np.array([READINGS.index(r) for r in rules], np.int64)
    counters, gcount = kernels.run_batch(P0.L, np.array(Ns, np.int64), np.array(starts, np.int64),
                                         P0.kernel_point(), codes, P0.steps, P0.discard, s0s, s1s, P0.rmax, g_every)
    return {rule: [_result(replace(P, rule=rule), s, counters[k, i], gcount[k, i]) for i, (P, s) in enumerate(pairs)]
            for k, rule in enumerate(rules)}


def _twolane_batch(P0, pairs, Ns, starts, s0s, s1s, rules, g_every):
    counters = np.zeros((len(pairs), twolane.N_COUNTERS_TWOLANE), np.int64)
    twolane.run_batch(P0.L, np.array([P.N for P, _ in pairs], np.int64), P0.kernel_point(), P0.steps,
                      P0.discard, s0s, s1s, counters)
    return {rules[0]: [_result(P, s, counters[i], None) for i, (P, s) in enumerate(pairs)]}


#: each model's runners (one replica; a density sweep in one numba call), by nsos.variants.MODELS' name
_REPLICA = {"nsos": _ring_replica, "twolane": _twolane_replica}
_BATCH = {"nsos": _ring_batch, "twolane": _twolane_batch}
assert set(_REPLICA) == set(_BATCH) == set(MODELS), "every model of nsos.variants needs its runners here"


def curve_frame(L: int, rhos: Sequence[float], seeds: Sequence[int], vmax: int, p: float, q: float, steps: int,
                discard: int, rmax: int = 0, g_every: int = 1, threads: int | None = None, progress=None,
                rule: str = DEFAULT, model: str = DEFAULT_MODEL, **extensions):
    """One tidy table of a density sweep: a row per (rho, seed) with :func:`table_columns` of the
    model (CSV_COLUMNS + EXTRA_COLUMNS and the model's own), plus g0..g<rmax> when ``rmax > 0`` (the
    workflow's simulation output).  The densities run one after the other; ``progress(i, rho,
    seconds)`` is called after each."""
    return curve_frames(L, rhos, seeds, vmax, p, q, steps, discard, rmax, g_every, threads, progress, (rule,),
                        model, **extensions)[rule]


def curve_frames(L: int, rhos: Sequence[float], seeds: Sequence[int], vmax: int, p: float, q: float, steps: int,
                 discard: int, rmax: int = 0, g_every: int = 1, threads: int | None = None, progress=None,
                 rules: Sequence[str] = (DEFAULT,), model: str = DEFAULT_MODEL, **extensions):
    """:func:`curve_frame` under each reading of ``rules``, simulated together
    (:func:`simulate_readings`): {rule: table}."""
    import time

    import pandas as pd

    frames = {r: [] for r in rules}
    for i, rho in enumerate(rhos):
        t = time.perf_counter()
        out = simulate_readings(L, [rho], seeds, vmax, p, q, steps, discard, rmax=rmax, g_every=g_every,
                                threads=threads, rules=rules, model=model, **extensions)
        for rule, res in out.items():
            # the extension parameters that differ from the paper's model follow the point's columns
            columns = table_columns(model) + list(res[0].params.extensions())
            df = pd.DataFrame([r.row() for r in res])[columns]
            if rmax:
                g = pd.DataFrame([r.g for r in res], columns=[f"g{k}" for k in range(rmax + 1)])
                df = pd.concat([df, g], axis=1)
            frames[rule].append(df)
        if progress is not None:
            progress(i, rho, time.perf_counter() - t)
    return {rule: pd.concat(fs, ignore_index=True) for rule, fs in frames.items()}


@dataclass
class Record:
    """Every step of a small run: ``x[t, j]``, ``v[t, j]`` of ring slot j at time t, and the flags
    ``overtaker[t, j]``/``success[t, j]`` of the vehicle in slot j at time t, drawn in step t
    (row 0, the initial state, has none)."""

    params: Params
    seed: int
    x: np.ndarray
    v: np.ndarray
    overtaker: np.ndarray
    success: np.ndarray


def record(L: int, rho: float, vmax: int, p: float, q: float, steps: int, seed: int, rule: str = DEFAULT,
           **extensions) -> Record:
    """Space-time record of one replica (Fig. 2).  Same dynamics and stream as :func:`simulate`."""
    P = Params(L, rho, vmax, p, q, steps, 0, 0, rule, **extensions)
    N = P.N
    s0, s1 = P.stream(seed)
    xs = np.zeros((steps + 1, N), np.int64)
    vs = np.zeros((steps + 1, N), np.int64)
    ovs = np.zeros((steps + 1, N), np.uint8)
    sus = np.zeros((steps + 1, N), np.uint8)
    kernels.run_record(L, N, P.kernel_point(), P.rule_code, steps, s0, s1, xs, vs, ovs, sus)
    # the kernel reports flags by the slot a vehicle had *before* its step; a successful
    # overtaker and the vehicle it passed swap slots, so move their flags along
    ov_after = ovs.astype(bool)
    su_after = sus.astype(bool)
    for t in range(1, steps + 1):
        js = np.flatnonzero(sus[t])
        if js.size:
            for arr in (ov_after, su_after):
                a = arr[t, js].copy()
                arr[t, js] = arr[t, js + 1]
                arr[t, js + 1] = a
    return Record(P, int(seed), xs, vs, ov_after, su_after)


@dataclass
class TwoLaneRecord:
    """Every step of a small two-lane run, by vehicle id: ``x[t, i]``, ``v[t, i]``, ``lane[t, i]``
    (0 driving, 1 passing) at time t (row 0 the initial state) and the passes completed in step t."""

    params: Params
    seed: int
    x: np.ndarray
    v: np.ndarray
    lane: np.ndarray
    passes: np.ndarray


def record_twolane(L: int, rho: float, vmax: int, p: float, q: float, steps: int, seed: int,
                   **extensions) -> TwoLaneRecord:
    """Space-time record of one replica of the two-lane road; same dynamics and stream as
    :func:`simulate` with ``model="twolane"``."""
    P = Params(L, rho, vmax, p, q, steps, 0, 0, model="twolane", **extensions)
    N = P.N
    s0, s1 = P.stream(seed)
    xs = np.zeros((steps + 1, N), np.int64)
    vs = np.zeros((steps + 1, N), np.int64)
    lanes = np.zeros((steps + 1, N), np.int64)
    passes = np.zeros(steps + 1, np.int64)
    twolane.run_record(L, N, P.kernel_point(), steps, s0, s1, xs, vs, lanes, passes)
    return TwoLaneRecord(P, int(seed), xs, vs, lanes, passes)
