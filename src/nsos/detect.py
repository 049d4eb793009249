"""Loop detectors on the ring (docs/model.md, "Detectors"): one replica of :func:`nsos.simulate.simulate`
with virtual detectors reading its state (``nsos.kernels.detectors.run_ring``).  The open road takes
its detectors in ``nsos.openroad.simulate_open``."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from . import kernels
from .detection import MINUTE, DetectorSeries, accumulator, check_detectors, lookup
from .kernels import detectors
from .params import Params
from .readings import DEFAULT
from .simulate import Result, _result


def detect(L: int, rho: float, vmax: int, p: float, q: float, steps: int, discard: int, seed: int,
           sites: Sequence[int], interval: int = MINUTE, rule: str = DEFAULT,
           **extensions) -> tuple[Result, DetectorSeries]:
    """One ring replica with loop detectors at ``sites`` aggregating every ``interval`` sampled steps
    (``nsos.detection``).  The run is :func:`nsos.simulate.simulate`'s, bit for bit (same stream, same
    steps; the detectors only read the state): its Result equals ``simulate(L, rho, vmax, p, q, steps,
    discard, seed, rule=rule, **extensions)``.  NS (q = 0) and NSOS under every reading of rule 2(II), every
    extension parameter (nsos.params.EXTENSIONS: ``p0``, ``start``)."""
    P = Params(L, rho, vmax, p, q, steps, discard, 0, rule, **extensions)
    sites = check_detectors(sites, interval, L, steps - discard)
    s0, s1 = P.stream(seed)
    counters = np.zeros(kernels.N_COUNTERS, np.int64)
    acc = accumulator(sites, interval, steps - discard, vmax)
    detectors.run_ring(L, P.N, vmax, P.kernel_point(), P.rule_code, steps, discard, s0, s1,
                       lookup(sites, L), int(interval), counters, acc)
    return _result(P, seed, counters, np.zeros(1, np.int64)), DetectorSeries(sites, int(interval), acc, int(seed))
