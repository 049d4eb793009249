"""What the lanes count: a step's sums into each lane's counters, the adjacent pairs of the final
configuration, g(r) (eq. 3) replica by replica, and the early stop of the deterministic rules
(``_settled``: the invariant sets a p = p0 = q = 0 replica enters, docs/model.md)."""

import numpy as np
from numba import njit, uint64

from ..counters import N_COUNTERS, step_sums
from .layout import _ROW


@njit(cache=True, **_ROW)
def _count_step(t, discard, vs, zeros, draws, nsucc, tot, R):
    """tot[c*R + r] += what step t adds to lane r's counter c (``counters.step_sums``, whose i-th sum
    is counter i): one vector loop across the lanes per step, where a scalar add per replica and
    counter into counters[k, r, c] cost NS about 3 % at rho = 0.1 (paired; docs/performance.md)."""
    for r in range(R):
        add = step_sums(t, discard, vs[r], zeros[r], draws[r], nsucc[r])
        tot[r] += add[0]
        tot[R + r] += add[1]
        tot[uint64(2) * R + r] += add[2]
        tot[uint64(3) * R + r] += add[3]
        tot[uint64(4) * R + r] += add[4]


assert N_COUNTERS == 5  # _count_step adds five sums


@njit(cache=True)
def _count_pairs(L, N, X, out, R):
    for j in range(N):
        lead = (j + 1) * R if j + 1 < N else 0
        for r in range(R):
            g = X[lead + r] - X[j * R + r] - 1
            g += L * (g < 0)
            out[r] += g == 0


@njit(cache=True, **_ROW)
def _add_window(occ, base, acc, W):
    """acc[s] += n_(base+s) for s < W: the occupied cells at distance s ahead of one vehicle."""
    for s in range(W):
        acc[s] += occ[base + s]


@njit(cache=True)
def _accumulate_g(L, N, X, R, lane0, R_real, rmax, occ, acc, xr, gcount):
    """gcount[r, s] += sum_i n_i n_(i+s) (eq. 3's numerator) for s = 0..rmax, replica by replica
    (replica r in lane lane0 + r): mark the occupied cells, then add the W cells ahead of every
    vehicle, a dense vector loop with no data-dependent branch (the walk of rules.accumulate_g
    stops at a different neighbour for each vehicle, a mispredicted branch per vehicle).
    W = len(acc) >= rmax + 1 is a multiple of the vector width; occ has L + W cells, the last W
    repeating the first (the ring)."""
    W = acc.shape[0]
    for r in range(R_real):
        for j in range(N):
            xj = X[j * R + lane0 + r]  # unwrapped (run_group): 0 <= x_0 <= x_j < x_0 + L
            xj -= L * (xj >= L)
            xr[j] = xj
            occ[xj] = 1
        if W <= L:
            occ[L:] = occ[:W]
        else:  # tiny rings (tests): the window wraps more than once
            for i in range(W):
                occ[L + i] = occ[i % L]
        for j in range(N):
            _add_window(occ, uint64(xr[j]), acc, uint64(W))
        for s in range(rmax + 1):
            gcount[r, s] += acc[s]
        acc[:] = 0
        for j in range(N):
            occ[xr[j]] = 0
        occ[L:] = 0


#: steps between two looks for the invariant sets of the deterministic rules (``_settled``)
SETTLE_EVERY = 64


@njit(cache=True)
def _settled(L, N, vmax, X, V, R, r):
    """Per-step (sum of v, zero gaps) that replica r of a p = q = 0 group will repeat forever, or
    (-1, -1) while it is outside both invariant sets of the deterministic rules (docs/model.md):

      free flow  every gap g_j >= vmax and v_j >= vmax - 1: every step moves all N by vmax;
      jammed     every g_j <= vmax, v_j >= g_j - 1 and g_(j+1) <= g_j + 1 (slot N-1's leader is
                 slot 0): every vehicle moves by its gap, the gaps pass one slot back, and the
                 step moves sum_j g_j = L - N cells with the same number of zero gaps.
    """
    free = True
    jam = True
    zeros = 0
    for j in range(N):
        lead = (j + 1) % N * R
        g = X[lead + r] - X[j * R + r] - 1
        g += L * (g < 0)
        v = V[j * R + r]
        free = free and g >= vmax and v >= vmax - 1
        if jam:
            lead2 = (j + 2) % N * R
            g2 = X[lead2 + r] - X[lead + r] - 1
            g2 += L * (g2 < 0)
            jam = g <= vmax and v >= g - 1 and g2 <= g + 1
        if not (free or jam):
            return -1, -1
        zeros += g == 0
    if free:
        return N * vmax, 0
    return L - N, zeros


@njit(inline="always")
def _count_in(a, b):
    """How many whole t with a <= t <= b."""
    return b - a + 1 if b >= a else 0
