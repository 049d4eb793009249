"""The emergent jam of Nagel & Paczuski (1995): a jam's outflow perturbed by one vehicle, and the
lifetime of the jam the perturbation creates (docs/jams.md, "The perturbation experiment").

A compact jam of N vehicles at rest (the jam start, ``nsos.point.extensions.STARTS``) is released into an
empty ring of L = N + vmax * steps cells, so that no released vehicle reaches the jam's tail: the
road ahead is as empty as an infinite one's and the jam keeps emitting its outflow.  Once the
vehicle of slot ``N - 1 - m`` (the m-th behind the front) is ``D`` cells beyond the jam's front
cell and *settled* (moving at vmax with a gap of at least vmax: under cruise control it will move
so for ever unless something ahead slows), it is stopped (v = 0) — the perturbation, far
downstream of the big jam.  The emergent jam is the run of *active* vehicles (v < vmax, or a gap
below vmax: a vehicle that is slow or is about to brake to its gap) that grows from it: each step
it gains the active followers behind it and loses the settled vehicles at its front.  Its lifetime
is the number of steps until no vehicle of the run is active: the jam has dissolved and every
vehicle it touched cruises again.

The steps are the kernels' own (``nsos.kernels.rules.step_ns``, ``step_nsos``: the rules of
``kernels.decisions``); only the stop of one vehicle is the experiment's.  A homogeneous start
(``start = "homogeneous"``, the controls) is perturbed at the first step its vehicle is settled.

Outcomes (``STATUS``): the jam died (its lifetime), it was alive after ``tmax`` steps (censored),
its run reached the big jam's body (merged: the vehicles at rest since the start), the big jam ran
out of vehicles first (exhausted), or the vehicle never settled (never perturbed).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ...kernels.rules import step_ns, step_nsos
from ...kernels.stream import START_JAM, init_state

DIED, CENSORED, MERGED, EXHAUSTED, UNPERTURBED = 0, 1, 2, 3, 4
STATUS = ("died", "censored", "merged", "exhausted", "never perturbed")


@njit(inline="always")
def _step(L, N, kp, rule, x, v, scratch, s0, s1):
    if kp.q == 0:
        s0, s1, _, _ = step_ns(L, N, kp, x, v, s0, s1)
        return s0, s1
    out = step_nsos(L, N, kp, rule, x, v, scratch, s0, s1)
    return out[0], out[1]


@njit(inline="always")
def _active(x, v, j, N, L, vmax):
    """Slot j is slow, or will brake to its gap: v < vmax or gap < vmax."""
    jl = j + 1 if j + 1 < N else 0
    g = x[jl] - x[j] - 1
    if g < 0:
        g += L
    return v[j] < vmax or g < vmax


@njit(cache=True)
def _experiment(L, N, kp, rule, s0, s1, m, D, wait, tmax, xs, vs, keep):
    """One perturbation (module docstring): (status, lifetime or steps survived, step of the
    perturbation t0, largest run).  With ``keep`` > 0, ``xs[k]``/``vs[k]`` hold the state at time
    t0 - 10 + k for k < keep, row 10 the state just after the stop (the figure's space-time diagram)."""
    x = np.empty(N, np.int64)
    v = np.empty(N, np.int64)
    s0, s1 = init_state(L, N, kp.vmax, kp.start, s0, s1, x, v)
    scratch = (np.zeros(N, np.uint8), np.zeros(N, np.uint8), np.zeros(N, np.int64), np.zeros(N, np.uint8),
               np.zeros(N, np.int64))
    vmax = kp.vmax
    jam = kp.start == START_JAM
    j = N - 1 - m
    t = 0
    hist_x = np.empty((10, N), np.int64)
    hist_v = np.empty((10, N), np.int64)
    while True:
        if keep > 0:
            hist_x[t % 10] = x
            hist_v[t % 10] = v
        s0, s1 = _step(L, N, kp, rule, x, v, scratch, s0, s1)
        t += 1
        if (not jam or x[j] >= N - 1 + D) and not _active(x, v, j, N, L, vmax):
            break
        if t >= wait:
            return UNPERTURBED, 0, t, 0
    t0 = t
    if keep > 0:
        for k in range(min(10, t0)):
            xs[10 - min(10, t0) + k] = hist_x[(t0 - min(10, t0) + k) % 10]
            vs[10 - min(10, t0) + k] = hist_v[(t0 - min(10, t0) + k) % 10]
    v[j] = 0
    lo, hi, size = j, j, 1
    while t - t0 < tmax:
        if keep > 0 and 10 + t - t0 < keep:
            xs[10 + t - t0] = x
            vs[10 + t - t0] = v
        s0, s1 = _step(L, N, kp, rule, x, v, scratch, s0, s1)
        t += 1
        # lo and hi count slots without wrapping (slot k % N): a run may cross the ring's seam
        while hi - lo + 1 < N and _active(x, v, (lo - 1) % N, N, L, vmax):
            lo -= 1
        while hi >= lo and not _active(x, v, hi % N, N, L, vmax):
            hi -= 1
        if hi < lo:
            return DIED, t - t0, t0, size
        if hi - lo + 1 > size:
            size = hi - lo + 1
        if jam:
            # the run reached the big jam's body (slots still at their start cell), or the big
            # jam emitted its last vehicle (slot 0 moved)
            if lo <= 0 or x[lo] == lo:
                return MERGED, t - t0, t0, size
            if x[0] != 0:
                return EXHAUSTED, t - t0, t0, size
    return CENSORED, tmax, t0, size


def layout(vmax: int, m: int, D: int, tmax: int, start: str, L: int | None = None, rho: float | None = None):
    """(L, N, wait) of the experiment: the jam start holds enough vehicles to emit for the wait and
    tmax at any flow (at most vmax / (vmax + 1) a step), on a road long enough that none of them
    reaches its tail;
    a homogeneous start is the ring (L, rho) the control names."""
    wait = int(np.ceil(m / 0.2 + 2 * D / vmax)) + 100
    if start == "jam":
        N = int(np.ceil(vmax / (vmax + 1) * (wait + tmax))) + m + 50
        return N + vmax * (wait + tmax) + 10, N, wait
    return int(L), int(round(rho * L)), wait


def perturb(P, seed: int, *, m: int, D: int, tmax: int, wait: int, keep: int = 0):
    """:func:`_experiment` for the ring point ``P`` (its start, cruise control, reading and q) and
    ``seed``'s stream: (status, t, t0, size[, xs, vs])."""
    xs = np.zeros((max(keep, 1), P.N), np.int64)
    vs = np.zeros((max(keep, 1), P.N), np.int64)
    s0, s1 = P.stream(seed)
    st, t, t0, size = _experiment(P.L, P.N, P.kernel_point(), np.int64(P.rule_code), s0, s1, int(m), int(D),
                                  int(wait), int(tmax), xs, vs, int(keep))
    if keep:
        return int(st), int(t), int(t0), int(size), xs, vs
    return int(st), int(t), int(t0), int(size)
