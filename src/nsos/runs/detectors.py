"""Loop detectors on the ring (docs/model.md, "Detectors"): replicas of :func:`nsos.simulate`
with virtual detectors reading their state, on the structure-of-arrays lanes
(``nsos.kernels.lanes.run_batch_detected``; bit for bit the counts of the scalar specification
``nsos.kernels.detectors.run_ring``).  The open road takes its detectors in
``nsos.runs.openroad.simulate_open``."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .detection import MINUTE, DetectorSeries, check_detectors
from ..kernels import lanes
from ..point.params import ParameterError, Params
from ..point.variants import DEFAULT_MODEL
from .simulation import LANES_MAX, Result, _result, group_width


def detect(P: Params, seed: int, sites: Sequence[int], interval: int = MINUTE) -> tuple[Result, DetectorSeries]:
    """One replica of the ring point ``P`` with loop detectors at ``sites`` aggregating every
    ``interval`` sampled steps (``nsos.runs.detection``).  The run is :func:`nsos.simulate`'s, bit for bit
    (same stream, same steps; the detectors only read the state): its Result equals
    ``simulate(P, seed)``.  NS (q = 0) and NSOS under every reading of rule 2(II) and every extension
    parameter (nsos.point.extensions.EXTENSIONS); the one-lane ring without g(r) (``P.rmax`` 0)."""
    return detect_seeds(P, [seed], sites, interval)[0]


def detect_seeds(P: Params, seeds: Sequence[int], sites: Sequence[int], interval: int = MINUTE, *,
                 threads: int | None = None, lanes_max: int = LANES_MAX) -> list[tuple[Result, DetectorSeries]]:
    """:func:`detect` for each of ``seeds`` (in their order): the seeds advance together in
    structure-of-arrays groups of at most ``lanes_max`` replicas, the groups spread over ``threads``
    threads (default: numba's thread count); each replica's result is the same in any grouping."""
    _check_ring_point(P)
    sites = check_detectors(sites, interval, P.L, P.T)
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ParameterError("seeds=[] is invalid: need at least one seed")
    width = group_width(len(seeds), 1, lanes_max, threads, "lanes_max")
    starts = np.array([*range(0, len(seeds), width), len(seeds)], np.int64)
    states = [P.stream(s) for s in seeds]
    s0s = np.array([a for a, _ in states], np.uint64)
    s1s = np.array([b for _, b in states], np.uint64)
    nint = P.T // int(interval)
    counters, acc = lanes.run_batch_detected(P.L, P.N, starts, P.kernel_point(), np.int64(P.rule_code), P.steps,
                                             P.discard, s0s, s1s, np.array(sites, np.int64), int(interval), nint)
    return [(_result(P, s, counters[0, i], np.zeros(1, np.int64)), DetectorSeries(sites, int(interval), acc[0, i], s))
            for i, s in enumerate(seeds)]


def _check_ring_point(P) -> None:
    """ParameterError unless ``P`` is a point the ring's detectors run: one lane, no g(r)."""
    if not isinstance(P, Params):
        raise ParameterError(f"P={P!r} is invalid: the point must be an nsos.Params")
    if P.is_open:
        raise ParameterError("boundary='open': the open road takes its detectors in nsos.simulate_open")
    if P.model != DEFAULT_MODEL:
        raise ParameterError(f"model={P.model!r} is invalid for detectors: they run the one-lane ring "
                             f"(model={DEFAULT_MODEL!r})")
    if P.rmax:
        raise ParameterError(f"rmax={P.rmax!r} is invalid for detectors: a detector run takes no g(r); use rmax = 0")
