"""Observables of the paper, as pure functions of the sums accumulated by the kernels.

Notation: T sampled steps (t = discard+1 ... steps), N vehicles on L cells, rho = N/L.
"""

from __future__ import annotations

import numpy as np

from ..point.extensions import STARTS
from ..kernels import C_DRAWS, C_PAIRS, C_SUCCESS, C_VSUM, C_VSUM_TRANSIENT
from ..kernels.stream import init_state
from ..kernels.twolane import C_ON_PASSING, C_PAIRS_PASSING, C_RETURNS, C_VSUM_PASSING


def flow(counters, L: int, T: int):
    """Flow f = (1/T) sum_t (1/L) sum_j v_j(t) (the fundamental diagrams, Figs. 3-4)."""
    return counters[..., C_VSUM] / (T * L)


def mean_velocity(counters, N: int, T: int):
    """Mean velocity f / rho = (1/T) sum_t (1/N) sum_j v_j(t); also v̄_∞ of eq. (2)."""
    return counters[..., C_VSUM] / (T * N)


def success_rate(counters):
    """Overtaking success rate S, eq. (4): successful overtakes / overtaker draws, both summed over
    the sampled steps (a ratio of sums, see docs/model.md); NaN when no overtaker was drawn."""
    draws = np.asarray(counters[..., C_DRAWS], dtype=float)
    succ = np.asarray(counters[..., C_SUCCESS], dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(draws > 0, succ / np.where(draws > 0, draws, 1), np.nan)


def order_parameter(counters, L: int, T: int):
    """Order parameter m, eq. (1): m = (1/T)(1/L) sum_t sum_i n_i n_{i+1}."""
    return counters[..., C_PAIRS] / (T * L)


def correlation(gcount, N: int, L: int):
    """Correlation function g(r), eq. (3): g(r) = (1/T')(1/L) sum_t sum_i n_i n_{i+r} - rho^2, with
    rho = N/L the exact density of the ring; r = 0 ... rmax.  T' is the number of configurations
    accumulated (every g_every-th sampled step), recovered from gcount[0] = T' * N."""
    gcount = np.asarray(gcount, dtype=float)
    n_conf = gcount[..., :1] / N
    rho = N / L
    return gcount / (n_conf * L) - rho**2


def start_speed_sum(L: int, N: int, vmax: int, start: str) -> int:
    """sum_j v_j(0) of a start configuration, as the kernels set it up (nsos.kernels.stream.init_state;
    docs/model.md, "Start configurations"): 0 for the random start and the jam (every vehicle at
    rest), sum_j min(vmax, gap_j) for the homogeneous one."""
    if start == "random":  # every v = 0; the only start that draws from the stream
        return 0
    x, v = np.zeros(N, np.int64), np.zeros(N, np.int64)
    init_state(L, N, vmax, STARTS.index(start), np.uint64(0), np.uint64(0), x, v)
    return int(v.sum())


def transient_velocity_sum(counters, N: int, discard: int, start_sum: int = 0):
    """sum_{t=0}^{discard-1} v̄(t) of one run: the run-dependent part of eq. (2).  The kernels sum
    the speeds of 1 <= t < discard (C_VSUM_TRANSIENT); v̄(0) is the start configuration's,
    ``start_sum / N`` (:func:`start_speed_sum`: 0 for the random start and the jam)."""
    return (counters[..., C_VSUM_TRANSIENT] + (start_sum if discard >= 1 else 0)) / N



def twolane(counters, L: int, N: int, T: int) -> dict:
    """The two-lane road's observables beyond the shared ones (docs/model.md, "The two-lane road").

    There ``flow`` is per road length (both lanes, f = (1/T)(1/L) sum_t sum_j v_j), ``success_rate``
    the completed passes per move to the passing lane (the analogue of S, eq. 4), ``order_parameter``
    the sum of both lanes' m (eq. 1 per lane); here each lane's flow and m, the share of vehicles on
    the passing lane, and the moves to (``change_rate``) and from (``return_rate``) it per
    vehicle-step (the analogue of NSOS's overtaker rate q)."""
    c = np.asarray(counters, dtype=float)
    vs, vp = c[..., C_VSUM], c[..., C_VSUM_PASSING]
    pairs, pp = c[..., C_PAIRS], c[..., C_PAIRS_PASSING]
    return {"flow_driving": (vs - vp) / (T * L), "flow_passing": vp / (T * L),
            "passing_share": c[..., C_ON_PASSING] / (T * N), "change_rate": c[..., C_DRAWS] / (T * N),
            "return_rate": c[..., C_RETURNS] / (T * N), "order_driving": (pairs - pp) / (T * L),
            "order_passing": pp / (T * L)}
