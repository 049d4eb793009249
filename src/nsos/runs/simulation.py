"""Python API: run replicas of one parameter point, alone or batched."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Iterable, Sequence

import numpy as np

from .. import kernels
from . import observables
from ..kernels import twolane
from ..point.params import POINT_COLUMNS, ParameterError, Params, check_rule
from ..point.readings import DEFAULT, READINGS
from ..point.variants import DEFAULT_MODEL, MODELS

#: The columns of one CSV row per (rho, seed); ``nsos simulate`` writes exactly these.
CSV_COLUMNS = [*POINT_COLUMNS, "seed", "flow", "mean_velocity", "success_rate", "order_parameter"]
#: Most replicas advanced together by one structure-of-arrays group (kernels.run_group).
LANES_MAX = 128
#: Extra per-seed scalars the workflow keeps (relaxation, eq. 2; raw counts behind S).
EXTRA_COLUMNS = ["transient_velocity_sum", "draws", "successes"]


def table_columns(model: str = DEFAULT_MODEL, extra: bool = True) -> list[str]:
    """The columns of a simulation table of ``model``: CSV_COLUMNS, EXTRA_COLUMNS (``extra``) and the
    model's own (nsos.point.variants.Model.columns, e.g. the two-lane road's per-lane flows)."""
    return CSV_COLUMNS + (EXTRA_COLUMNS if extra else []) + list(MODELS[model].columns)


@dataclass
class Result:
    """Observables of one run (one parameter point, one seed).  See ``runs/observables.py``."""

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
    #: the model's further observables (nsos.point.variants.Model.columns); empty for NSOS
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


def simulate(P: Params, seed: int, *, series_every: int = 0, g_every: int = 1) -> Result:
    """One replica of the point ``P`` (its model, reading of rule 2(II) and extension parameters;
    q = 0: the NS model) from its start configuration.  The random stream of a (point, seed) is the
    same for every reading (``Params.stream``).

    ``P.rmax > 0`` accumulates g(r) for r = 0..rmax (eq. 3) every ``g_every``-th sampled step;
    ``series_every > 0`` also records the decimated mean-velocity series v̄(t) (``Result.vbar``)."""
    _check_point(P)
    _check_every("series_every", series_every)
    _check_every("g_every", g_every)
    s0, s1 = P.stream(seed)
    nser = P.steps // series_every + 1 if series_every > 0 else 0
    series = np.zeros(nser, np.int64)
    counters, gcount = _REPLICA[P.model](P, max(1, int(g_every)), s0, s1, series, series_every)
    return _result(P, seed, counters, gcount, series, series_every)


def _check_point(P) -> None:
    """ParameterError unless ``P`` is a ring point (the open road runs in nsos.runs.openroad)."""
    if not isinstance(P, Params):
        raise ParameterError(f"P={P!r} is invalid: the point must be an nsos.Params")
    if P.is_open:
        raise ParameterError("boundary='open': the open road runs in nsos.simulate_open (nsos.runs.openroad)")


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


def sweep(P: Params, rhos: Iterable[float] | None = None) -> list[Params]:
    """The points of a density sweep: ``P`` at each of ``rhos`` (None: ``P`` alone), each validated."""
    _check_point(P)
    if rhos is None:
        return [P]
    rhos = list(rhos)
    if not rhos:
        raise ParameterError("rhos=[] is invalid: need at least one density")
    return [replace(P, rho=r) for r in rhos]


def simulate_batch(P: Params, seeds: Iterable[int], *, rhos: Iterable[float] | None = None, g_every: int = 1,
                   threads: int | None = None, lanes: int = LANES_MAX) -> list[Result]:
    """:func:`simulate` of every (rho, seed) pair of the sweep ``P`` at ``rhos`` (None: P's density),
    rho-major, in one numba call (:func:`run_points`).

    The seeds of one density advance together in structure-of-arrays groups of at most ``lanes``
    replicas (``kernels.run_group``), the groups spread over ``threads`` threads.  Each
    replica owns its random stream, so the results are bit-identical to calling :func:`simulate`
    for each pair, for any ``threads`` and ``lanes``.  ``P.model == "twolane"``: the two-lane road, one
    replica per numba task (``kernels.twolane.run_batch``), equally bit-identical to :func:`simulate`.
    """
    return run_points(sweep(P, rhos), list(seeds), g_every=g_every, threads=threads, lanes=lanes)[P.rule]


def simulate_readings(P: Params, seeds: Iterable[int], *, rules: Sequence[str], rhos: Iterable[float] | None = None,
                      g_every: int = 1, threads: int | None = None, lanes: int = LANES_MAX) -> dict[str, list[Result]]:
    """:func:`simulate_batch` under each reading of ``rules`` (``nsos.point.readings.READINGS``) at once, in
    place of ``P.rule``: {rule: results} (:func:`run_points`)."""
    return run_points(sweep(P, rhos), list(seeds), g_every=g_every, threads=threads, lanes=lanes, rules=rules)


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
    for P in points:
        _check_point(P)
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


#: each model's runners (one replica; a density sweep in one numba call), by nsos.point.variants.MODELS' name
_REPLICA = {"nsos": _ring_replica, "twolane": _twolane_replica}
_BATCH = {"nsos": _ring_batch, "twolane": _twolane_batch}
assert set(_REPLICA) == set(_BATCH) == set(MODELS), "every model of nsos.point.variants needs its runners here"


def curve_frame(P: Params, seeds: Sequence[int], *, rhos: Sequence[float] | None = None, g_every: int = 1,
                threads: int | None = None, progress=None):
    """One tidy table of the density sweep ``P`` at ``rhos`` (None: P's density): a row per (rho,
    seed) with :func:`table_columns` of the model (CSV_COLUMNS + EXTRA_COLUMNS and the model's own),
    then the extension parameters that differ from the paper's model, plus g0..g<rmax> when
    ``P.rmax > 0`` (the workflow's simulation output).  The densities run one after the other;
    ``progress(i, rho, seconds)`` is called after each."""
    return curve_frames(P, seeds, rules=(P.rule,), rhos=rhos, g_every=g_every, threads=threads,
                        progress=progress)[P.rule]


def curve_frames(P: Params, seeds: Sequence[int], *, rules: Sequence[str], rhos: Sequence[float] | None = None,
                 g_every: int = 1, threads: int | None = None, progress=None):
    """:func:`curve_frame` under each reading of ``rules``, simulated together
    (:func:`simulate_readings`): {rule: table}."""
    import time

    import pandas as pd

    points = sweep(P, rhos)
    frames = {r: [] for r in rules}
    for i, Pi in enumerate(points):
        t = time.perf_counter()
        out = run_points([Pi], seeds, g_every=g_every, threads=threads, rules=rules)
        for rule, res in out.items():
            columns = table_columns(P.model) + list(Pi.extensions())
            df = pd.DataFrame([r.row() for r in res])[columns]
            if P.rmax:
                g = pd.DataFrame([r.g for r in res], columns=[f"g{k}" for k in range(P.rmax + 1)])
                df = pd.concat([df, g], axis=1)
            frames[rule].append(df)
        if progress is not None:
            progress(i, Pi.rho, time.perf_counter() - t)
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


def record(P: Params, seed: int) -> "Record | TwoLaneRecord":
    """Space-time record of one replica of ``P`` over its ``steps`` steps (Fig. 2; ``discard`` and
    ``rmax`` play no part): a :class:`Record`, or for ``P.model == "twolane"`` a
    :class:`TwoLaneRecord`.  Same dynamics and stream as :func:`simulate`."""
    _check_point(P)
    s0, s1 = P.stream(seed)
    xs = np.zeros((P.steps + 1, P.N), np.int64)  # every model records positions and velocities
    vs = np.zeros_like(xs)
    return _RECORD[P.model](P, int(seed), (s0, s1), xs, vs)


def _ring_record(P: Params, seed: int, state, xs, vs) -> Record:
    N, steps = P.N, P.steps
    s0, s1 = state
    ovs = np.zeros((steps + 1, N), np.uint8)
    sus = np.zeros((steps + 1, N), np.uint8)
    kernels.run_record(P.L, N, P.kernel_point(), P.rule_code, steps, s0, s1, xs, vs, ovs, sus)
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
    return Record(P, seed, xs, vs, ov_after, su_after)


def _twolane_record(P: Params, seed: int, state, xs, vs) -> TwoLaneRecord:
    lanes = np.zeros_like(xs)
    passes = np.zeros(P.steps + 1, np.int64)
    twolane.run_record(P.L, P.N, P.kernel_point(), P.steps, *state, xs, vs, lanes, passes)
    return TwoLaneRecord(P, seed, xs, vs, lanes, passes)


_RECORD = {"nsos": _ring_record, "twolane": _twolane_record}
assert set(_RECORD) == set(MODELS), "every model of nsos.point.variants needs its record here"
