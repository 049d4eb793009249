"""Virtual loop detectors on the ring (docs/model.md, "Detectors"): per-interval aggregates at chosen sites.

A detector at site s counts the vehicles that cross the bond (s - 1, s) in a step — old position
< s <= new position, i.e. 0 <= new - s < v with v the step's displacement — by speed; it also
counts the steps after which its cell is occupied, and those with a standing vehicle in it
(``counters.record_ring``).  ``acc[k, d, field]`` holds interval k of detector d: D_OCC,
D_STOPPED, then ``D_PASS + v - 1`` the vehicles that crossed with speed v = 1 .. vmax (their
count, speed sum and the harmonic sum of a loop's time occupancy all follow from it exactly).

``run_ring`` is the scalar kernel's replica (``rules.run_observed``, without g(r) and the velocity
series) with the detectors read after every sampled step.  It is the specification: the API runs
the ring's detectors on the structure-of-arrays lanes (``lanes.run_detected``,
``lanes.record_lanes``), which fill the same ``acc`` bit for bit (tests/test_detectors.py).  The
open road reads its detectors inside ``openroad.step``.
"""

import numpy as np
from numba import njit

from .rules import run_observed


@njit(cache=True)
def run_ring(L, N, kp, rule, steps, discard, s0, s1, lut, interval, counters, acc):
    """One ring replica of the point ``kp`` (``params.KernelPoint``) from its start configuration with detectors.

    ``counters`` as ``rules.run_replica`` fills them; ``acc`` (intervals, detectors, n_fields(vmax)) the
    aggregates of the sampled steps t = discard + 1 .. discard + intervals * interval.
    """
    empty = np.empty(0, np.int64)
    return run_observed(L, N, kp, rule, (steps, discard), s0, s1, counters, (0, 1, empty), (empty, 0),
                        (lut, interval, acc))
