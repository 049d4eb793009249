"""Loop detectors on the ring (docs/model.md, "Detectors"): replicas of :func:`nsos.simulate.simulate`
with virtual detectors reading their state, on the structure-of-arrays lanes
(``nsos.kernels.lanes.run_batch_detected``; bit for bit the counts of the scalar specification
``nsos.kernels.detectors.run_ring``).  The open road takes its detectors in
``nsos.openroad.simulate_open``."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .detection import MINUTE, DetectorSeries, check_detectors
from .kernels import lanes
from .params import ParameterError, Params
from .readings import DEFAULT
from .simulate import LANES_MAX, Result, _result, group_width


def detect(L: int, rho: float, vmax: int, p: float, q: float, steps: int, discard: int, seed: int,
           sites: Sequence[int], interval: int = MINUTE, rule: str = DEFAULT,
           **extensions) -> tuple[Result, DetectorSeries]:
    """One ring replica with loop detectors at ``sites`` aggregating every ``interval`` sampled steps
    (``nsos.detection``).  The run is :func:`nsos.simulate.simulate`'s, bit for bit (same stream, same
    steps; the detectors only read the state): its Result equals ``simulate(L, rho, vmax, p, q, steps,
    discard, seed, rule=rule, **extensions)``.  NS (q = 0) and NSOS under every reading of rule 2(II), every
    extension parameter (nsos.extensions.EXTENSIONS: ``start``, ``p0``, ``cruise``)."""
    return detect_seeds(L, rho, vmax, p, q, steps, discard, [seed], sites, interval, rule, **extensions)[0]


def detect_seeds(L: int, rho: float, vmax: int, p: float, q: float, steps: int, discard: int,
                 seeds: Sequence[int], sites: Sequence[int], interval: int = MINUTE, rule: str = DEFAULT, *,
                 threads: int | None = None, lanes_max: int = LANES_MAX,
                 **extensions) -> list[tuple[Result, DetectorSeries]]:
    """:func:`detect` for each of ``seeds`` (in their order): the seeds advance together in
    structure-of-arrays groups of at most ``lanes_max`` replicas, the groups spread over ``threads``
    threads (default: numba's thread count); each replica's result is the same in any grouping."""
    P = Params(L, rho, vmax, p, q, steps, discard, 0, rule, **extensions)
    sites = check_detectors(sites, interval, L, steps - discard)
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ParameterError("seeds=[] is invalid: need at least one seed")
    width = group_width(len(seeds), 1, lanes_max, threads, "lanes_max")
    starts = np.array([*range(0, len(seeds), width), len(seeds)], np.int64)
    states = [P.stream(s) for s in seeds]
    s0s = np.array([a for a, _ in states], np.uint64)
    s1s = np.array([b for _, b in states], np.uint64)
    nint = (steps - discard) // int(interval)
    counters, acc = lanes.run_batch_detected(L, P.N, starts, P.kernel_point(), np.int64(P.rule_code),
                                             steps, discard, s0s, s1s, np.array(sites, np.int64), int(interval), nint)
    return [(_result(P, s, counters[0, i], np.zeros(1, np.int64)), DetectorSeries(sites, int(interval), acc[0, i], s))
            for i, s in enumerate(seeds)]
