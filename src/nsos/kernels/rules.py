"""The rules of the NS and NSOS ring automata, one replica at a time: the specification.

These scalar kernels are the code a reader maps onto ``docs/model.md`` (the paper's section 2 with
rule II read with the headway ``h = gap + 1``); ``tests/reference.py`` is an independent
pure-Python implementation of the same text and ``tests/test_rules.py`` compares them step by
step.  The fast structure-of-arrays kernels in ``lanes/`` must (and are tested to) give the
same bits as these.

State of one replica: ``x[j]`` (cell, 0 <= x < L) and ``v[j]`` of the vehicle in ring slot ``j``;
the leader of slot ``j`` is slot ``j+1`` and the leader of ``N-1`` is ``0``.  With p = q = 0 no
random number is drawn at all (``stream.py`` describes the stream).  A point arrives as one
``params.KernelPoint`` ``kp``: the thresholds of p, q, p0 and the start configuration's code.
"""

import numpy as np
from numba import njit, uint64

from .counters import C_PAIRS, N_COUNTERS, count_step, record_ring
from .decisions import (I64, accelerate, brake_threshold, brakes, brakes_nothing, draws_nothing, drive, failure_speed,
                        overtakes, pass_speed, passes, reading_back, reading_ns_failure, swap_successes)
from .stream import init_state, next_draw


@njit(inline="always")
def _gap(x, j, N, L):
    jl = j + 1
    if jl == N:
        jl = 0
    g = x[jl] - x[j] - 1
    if g < 0:
        g += L
    return g


@njit(cache=True)
def step_ns(L, N, kp, x, v, s0, s1):
    """One parallel NS step (q = 0) in place; a vehicle's random braking by its state at t
    (``decisions.brake_threshold``).

    Returns (s0, s1, sum of new v, number of zero gaps *before* the step = sum_i n_i n_{i+1} at t).
    """
    x0_old = x[0]
    vmax = kp.vmax
    vs = 0
    zeros = 0
    use_rng = not brakes_nothing(kp)
    for j in range(N):
        # the leader's position must be the one of time t; only slot 0 was moved already
        xl = x[j + 1] if j + 1 < N else x0_old
        g = xl - x[j] - 1
        if g < 0:
            g += L
        zeros += g == 0
        brake = False
        if use_rng:
            r, s0, s1 = next_draw(s0, s1)
            brake = brakes(r, brake_threshold(v[j], kp))
        vn = drive(I64, accelerate(I64, v[j], vmax), g, brake)
        v[j] = vn
        xn = x[j] + vn
        if xn >= L:
            xn -= L
        x[j] = xn
        vs += vn
    return s0, s1, vs, zeros


@njit(inline="always")
def _target(x, vnew, succ, jl, N, L):
    """(new cell of the nearest vehicle ahead of leader slot ``jl`` at t+1, the cell in front of the
    leader's new cell): that vehicle is slot jl+1, or jl+2 when jl+1 itself jumped over jl+2."""
    k = jl + 1
    if k == N:
        k = 0
    if succ[k] != 0:
        k += 1
        if k == N:
            k = 0
    xa = x[k] + vnew[k]
    if xa >= L:
        xa -= L
    target = x[jl] + vnew[jl] + 1
    if target >= L:
        target -= L
    return xa, target


@njit(inline="always")
def step_nsos(L, N, kp, rule, x, v, scratch, s0, s1):
    """One parallel NSOS step in place (rules 1-4 of docs/model.md; ``rule`` indexes READINGS, the
    reading of the failure branch).

    ``scratch`` = (ov, succ, vnew, brk, idx): ``ov``/``succ`` (uint8, length N) come back with the
    overtaker and success flags of this step, indexed by the ring slots *before* the swaps;
    ``vnew``, ``brk``, ``idx`` are scratch arrays.  Inlined into the replica loops: a call would
    build the scratch tuple at every step.
    Returns (s0, s1, sum of new v, zero gaps before the step, draws, successes).
    """
    ov, succ, vnew, brk, idx = scratch
    vmax = kp.vmax
    use_rng = not draws_nothing(kp)
    nov = 0
    zeros = 0
    # rule 1, and rule 2(I) for every vehicle (overwritten below for the overtakers); branch-free
    # so that the random flags cost no mispredictions
    for j in range(N):
        g = _gap(x, j, N, L)
        zeros += g == 0
        brake = False
        o = False
        if use_rng:
            r, s0, s1 = next_draw(s0, s1)
            # the velocity at t decides the braking probability (slow-to-start); an overtaker
            # that fails brakes with the same decision (failure_speed)
            brake = brakes(r, brake_threshold(v[j], kp))
            # slots 0 and N-1 are ordinary all the time (paper, end of section 2)
            o = overtakes(r, kp.q) & (j >= 1) & (j <= N - 2)
        vnew[j] = drive(I64, accelerate(I64, v[j], vmax), g, brake)
        brk[j] = brake
        ov[j] = o
        succ[j] = 0
        idx[nov] = j
        nov += o
    # rule 2(II): overtakers from the front of each chain backwards.  Slots N-1 and 0 are
    # ordinary, so descending order always finds the leader (and the leader's leader) done.
    nsucc = 0
    back = reading_back(rule)
    ns_failure = reading_ns_failure(rule)
    for i in range(nov - 1, -1, -1):
        j = idx[i]
        jl = j + 1
        vl = vnew[jl]
        h = x[jl] - x[j]
        if h <= 0:
            h += L
        v1 = accelerate(I64, v[j], vmax)
        reach = h + vl  # distance to the leader's new cell
        lead_ok = succ[jl] == 0
        xa, target = _target(x, vnew, succ, jl, N, L)
        if passes(True, v1, reach, lead_ok, xa, target):
            vnew[j] = pass_speed(I64, reach)
            succ[j] = 1
            nsucc += 1
        else:
            vnew[j] = failure_speed(I64, h, reach, v1, not lead_ok, back, ns_failure, brk[j])
    # rule 4: movement, then successful overtakers swap slots with the vehicle they passed
    vs = 0
    for j in range(N):
        vn = vnew[j]
        v[j] = vn
        xn = x[j] + vn
        if xn >= L:
            xn -= L
        x[j] = xn
        vs += vn
    if nsucc > 0:
        swap_successes(x, v, succ, idx, nov)
    return s0, s1, vs, zeros, nov, nsucc


@njit(inline="always")
def _count_pairs(x, N, L):
    """Number of vehicles whose front neighbour cell is occupied (sum_i n_i n_{i+1})."""
    c = 0
    for j in range(N):
        c += _gap(x, j, N, L) == 0
    return c


@njit(cache=True)
def accumulate_g(x, N, L, rmax, gcount):
    """gcount[r] += #{(i, i+r) both occupied} for r = 1..rmax, walking the vehicle list."""
    for j in range(N):
        xj = x[j]
        for k in range(1, N):
            jk = j + k
            if jk >= N:
                jk -= N
            d = x[jk] - xj
            if d < 0:
                d += L
            if d > rmax:
                break
            gcount[d] += 1
    gcount[0] += N


@njit(inline="always")
def _initial_state(L, N, kp, s0, s1):
    """The start configuration of ``kp`` (``stream.init_state``), the scratch arrays of ``step_nsos``
    (ov, succ, vnew, brk, idx) and the stream after it."""
    x = np.empty(N, np.int64)
    v = np.empty(N, np.int64)
    s0, s1 = init_state(L, N, kp.vmax, kp.start, s0, s1, x, v)
    scratch = (np.zeros(N, np.uint8), np.zeros(N, np.uint8), np.zeros(N, np.int64), np.zeros(N, np.uint8),
               np.zeros(N, np.int64))
    return x, v, scratch, s0, s1


@njit(inline="always")
def _step(L, N, kp, rule, x, v, scratch, s0, s1):
    """One step of the NS (q = 0) or NSOS model: (s0, s1, sum of new v, zero gaps before the step,
    overtaker draws, successes); the flags of the step are in scratch[0], scratch[1]."""
    if kp.q == 0:
        s0, s1, vs, zeros = step_ns(L, N, kp, x, v, s0, s1)
        return s0, s1, vs, zeros, 0, 0
    return step_nsos(L, N, kp, rule, x, v, scratch, s0, s1)


@njit(cache=True)
def run_replica(L, N, kp, rule, span, s0, s1, counters, g, series):
    """Run one replica of the point ``kp`` from its start configuration for ``steps`` steps, the
    last ``steps - discard`` sampled (``span`` = (steps, discard)).

    Fills ``counters`` (N_COUNTERS int64); with ``g`` = (rmax, g_every, gcount), ``gcount`` (rmax+1
    int64, only when rmax > 0, every ``g_every``-th sampled step); with ``series`` = (its array,
    series_every), when ``series_every > 0``, ``series[k] = sum_j v_j(t)`` at t = k * series_every
    (t = 0, the start configuration, included).
    """
    return run_observed(L, N, kp, rule, span, s0, s1, counters, g, series,
                        (np.empty(0, np.int64), 1, np.zeros((0, 0, 1), np.int64)))


@njit(cache=True)
def run_observed(L, N, kp, rule, span, s0, s1, counters, g, series, det):
    """``run_replica`` with loop detectors, ``det`` = (lut, interval, acc): ``lut`` the detector
    index of each cell (-1: none), and ``acc`` (intervals, detectors, counters.n_fields(vmax)) the
    aggregates of the sampled steps t = discard + 1 .. discard + intervals * interval
    (``counters.record_ring``; no intervals: no detectors).  The detectors only read the state:
    the stream, the steps and the other counters are ``run_replica``'s."""
    steps, discard = span
    rmax, g_every, gcount = g
    series, series_every = series
    lut, interval, acc = det
    x, v, scratch, s0, s1 = _initial_state(L, N, kp, s0, s1)
    for c in range(N_COUNTERS):
        counters[c] = 0
    if series_every > 0 and series.shape[0] > 0:
        series[0] = v.sum()  # the start's speeds (0 but for the homogeneous start)
    nint = acc.shape[0]
    for t in range(1, steps + 1):
        # the step reports the adjacent pairs of the configuration it starts from (time t-1)
        s0, s1, vs, zeros, dr, ns = _step(L, N, kp, rule, x, v, scratch, s0, s1)
        count_step(counters, t, discard, vs, zeros, dr, ns)
        if rmax > 0 and t > discard and (t - discard - 1) % g_every == 0:
            accumulate_g(x, N, L, rmax, gcount)
        if series_every > 0 and t % series_every == 0:
            k = t // series_every
            if k < series.shape[0]:
                series[k] = vs
        if nint > 0 and t > discard:
            k = (t - discard - 1) // interval
            if k < nint:
                record_ring(x, v, N, L, lut, acc, k)
    counters[C_PAIRS] += _count_pairs(x, N, L)  # the final configuration, t = steps
    return s0, s1


@njit(cache=True)
def run_record(L, N, kp, rule, steps, s0, s1, xs, vs, ovs, succs):
    """Like ``run_replica`` but stores the state of every step (space-time diagrams, tests).

    Row t of ``xs``/``vs`` is the configuration at time t in ring-slot order (t = 0 is the initial
    one); row t of ``ovs``/``succs`` holds the flags drawn in step t, indexed by the slot order of
    row t-1 (row 0 is unused; all zero for q = 0).
    """
    x, v, scratch, s0, s1 = _initial_state(L, N, kp, s0, s1)
    xs[0, :] = x
    vs[0, :] = v
    for t in range(1, steps + 1):
        s0, s1, _, _, _, _ = _step(L, N, kp, rule, x, v, scratch, s0, s1)
        xs[t, :] = x
        vs[t, :] = v
        ovs[t, :] = scratch[0]
        succs[t, :] = scratch[1]
    return s0, s1
