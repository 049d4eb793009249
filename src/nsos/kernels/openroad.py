"""The NS and NSOS rules on an open road of L cells (docs/model.md, "The open road"), one replica.

Vehicles enter at cell 0 and leave past cell L - 1.  State: the positions ``x`` and speeds ``v`` in
a buffer, rear first: the vehicles are ``x[lo:hi]`` in ascending order, the front one is hi - 1.
One step, every decision from the configuration at t:

1. one 64-bit draw per vehicle, rear to front (bits 32..63 against p: braking; bits 0..31 against
   q: overtaker, never the rear or the front vehicle, the paper's "first and last"), then one draw
   for the boundaries (bits 32..63 against alpha: entry; bits 0..31 against beta: exit);
2. the front vehicle: if rule 1's velocity (decisions.accelerate) takes it past cell L - 1 it
   leaves with probability beta (no braking), else it stops in cell L - 1; a front vehicle that cannot reach the end drives as
   on an empty road (the NS rules with gap vmax);
3. every other vehicle: the NS rules (q = 0) or NSOS's rules 2(I)/2(II) under the reading ``rule``
   exactly as ``rules.step_nsos`` (a success needs its target cell inside the road);
4. a vehicle enters cell 0 with speed vmax when cell 0 is empty at t, with probability alpha.

At vmax = 1 and q = 0 this is the parallel-update TASEP with hop probability 1 - p, entry alpha and
exit beta (de Gier & Nienhuis 1999; Evans, Rajewsky & Speer 1999), whose current is exact.
"""

import numpy as np
from numba import njit

from .decisions import (I64, accelerate, brake_threshold, brakes, draws_nothing, drive, failure_speed, overtakes,
                        pass_speed, passes, reading_back, reading_ns_failure, swap_successes)
from .counters import count_crossing, count_occupant
from .stream import next_draw

# counters of a run, summed over the sampled steps
C_CROSSINGS = 0  # vehicles crossing the bonds between cells 0..L-1 (each bond: the current J)
C_BULK = 1  # vehicles in the bulk cells [L/4, 3L/4) (the bulk density)
C_ENTRIES = 2
C_EXITS = 3
C_VSUM = 4  # sum of the speeds of the vehicles on the road after the step
C_ON_ROAD = 5  # vehicles on the road after the step
C_DRAWS = 6  # overtaker draws
C_SUCCESS = 7  # successful overtakes
N_COUNTERS = 8


@njit(inline="always")
def _recentre(x, v, lo, hi):
    """Move the vehicles to the middle of the buffer (room to enter at the rear)."""
    n = hi - lo
    new_lo = (x.shape[0] - n) // 2
    if new_lo > lo:
        for k in range(n - 1, -1, -1):
            x[new_lo + k] = x[lo + k]
            v[new_lo + k] = v[lo + k]
    else:
        for k in range(n):
            x[new_lo + k] = x[lo + k]
            v[new_lo + k] = v[lo + k]
    return new_lo, new_lo + n


@njit(inline="always")
def _ordinary(L, kp, x, v, lo, hi, scratch, s0, s1):
    """Step 1 and the ordinary rules: each vehicle's draw (rear to front), its overtaker flag (never
    the rear or the front vehicle) and its velocity by rules 1-3 (the front vehicle as on an empty
    road); returns (overtakers, s0, s1), their slots in idx."""
    vnew, brk, ov, succ, idx = scratch
    use_rng = not draws_nothing(kp)
    nov = 0
    front = hi - 1
    for j in range(lo, hi):
        brake = False
        o = False
        if use_rng:
            r, s0, s1 = next_draw(s0, s1)
            brake = brakes(r, brake_threshold(v[j], kp))  # v[j]: the velocity at t
            o = overtakes(r, kp.q) & (j > lo) & (j < front)
        brk[j] = brake
        ov[j] = o
        succ[j] = 0
        g = (x[j + 1] - x[j] - 1) if j < front else kp.vmax
        vnew[j] = drive(I64, accelerate(I64, v[j], kp.vmax), g, brake)
        if o:
            idx[nov] = j
            nov += 1
    return nov, s0, s1


@njit(inline="always")
def _exit(L, kp, x, v, lo, hi, vnew, leave_ok):
    """Step 2: the front vehicle, if rule 1's velocity (``accelerate``) takes it past cell L - 1, leaves (``leave_ok``,
    no braking) or stops in cell L - 1; returns whether it leaves."""
    front = hi - 1
    if hi > lo:
        v1 = accelerate(I64, v[front], kp.vmax)
        if x[front] + v1 >= L:
            if leave_ok:
                vnew[front] = v1
                return True
            vnew[front] = L - 1 - x[front]
    return False


@njit(inline="always")
def _overtake(L, kp, rule, x, v, hi, scratch, nov, leaves):
    """Rule 2(II), from the front backwards (rules.step_nsos; the target must lie inside the road,
    and a leaving leader leaves no target behind it); returns the successes."""
    vnew, brk, ov, succ, idx = scratch
    front = hi - 1
    nsucc = 0
    back = reading_back(rule)
    ns_failure = reading_ns_failure(rule)
    for i in range(nov - 1, -1, -1):
        j = idx[i]
        jl = j + 1
        vl = vnew[jl]
        h = x[jl] - x[j]
        v1 = accelerate(I64, v[j], kp.vmax)
        reach = h + vl
        lead_ok = succ[jl] == 0 and not (leaves and jl == front)
        target = x[jl] + vl + 1
        k = jl + 1
        if k < hi and succ[k] != 0:
            k += 1
        xa = x[k] + vnew[k] if k < hi else -1  # no vehicle ahead of the leader: nothing in the target
        if passes(True, v1, reach, lead_ok and target < L, xa, target):
            vnew[j] = pass_speed(I64, reach)
            succ[j] = 1
            nsucc += 1
            continue
        v2 = failure_speed(I64, h, reach, v1, succ[jl] != 0, back, ns_failure, brk[j])
        if leaves and jl == front:
            v2 = min(v2, L - 1 - x[j])  # behind a leaving vehicle: at most to the last cell
        vnew[j] = v2
    return nsucc


@njit(inline="always")
def _move(L, x, v, lo, hi, scratch, nov, nsucc, det):
    """Rule 4: every vehicle moves, the detectors count the bonds crossed inside the road, the
    successful overtakers swap slots; returns the bond crossings."""
    vnew, brk, ov, succ, idx = scratch
    lut, acc, slot = det
    cross = 0
    for j in range(lo, hi):
        xn = x[j] + vnew[j]
        cross += min(xn, L - 1) - x[j]
        if slot >= 0:
            for c in range(x[j] + 1, min(xn, L - 1) + 1):
                count_crossing(acc, slot, lut[c], vnew[j])
        x[j] = xn
        v[j] = vnew[j]
    if nsucc > 0:
        swap_successes(x, v, succ, idx, nov)
    return cross


@njit(inline="always")
def step(L, kp, rule, x, v, lo, hi, scratch, out, s0, s1, det):
    """One step in place; returns (s0, s1, lo, hi).  ``out`` (int64[6]): bond crossings, entries,
    exits, speed sum, overtaker draws, successes of the step.  ``scratch`` = (vnew, brk, ov, succ,
    idx), of the buffer's size.  With ``det`` = (lut, acc, slot), slot >= 0, the detectors (``lut``,
    kernels.detectors) add the step to interval ``slot`` of ``acc``: the vehicles crossing their
    bonds (the leaving one included) and, after the entry, their cells' occupation.  Inlined into
    :func:`run`: a call would build the tuples at every step (the open road took 1.17x the time,
    paired, benchmarks/ab_kernels.py MODEL=open)."""
    nov, s0, s1 = _ordinary(L, kp, x, v, lo, hi, scratch, s0, s1)
    rb, s0, s1 = next_draw(s0, s1)
    enter = brakes(rb, kp.alpha)  # the entry takes the draw's high half, the exit its low half
    leaves = _exit(L, kp, x, v, lo, hi, scratch[0], overtakes(rb, kp.beta))
    nsucc = _overtake(L, kp, rule, x, v, hi, scratch, nov, leaves)
    cross = _move(L, x, v, lo, hi, scratch, nov, nsucc, det)
    exits = 0
    if leaves:
        hi -= 1
        exits = 1
    entries = 0
    # entry: cell 0 was empty at t (the rear vehicle, never swapped, was not in it)
    if enter:
        rear_was_at_0 = hi > lo and x[lo] - v[lo] == 0
        if not rear_was_at_0:
            if lo == 0:
                lo, hi = _recentre(x, v, lo, hi)
            lo -= 1
            x[lo] = 0
            v[lo] = kp.vmax
            entries = 1
    lut, acc, slot = det
    vs = 0
    for j in range(lo, hi):
        vs += v[j]
        if slot >= 0:
            count_occupant(acc, slot, lut[x[j]], v[j])
    out[0] = cross
    out[1] = entries
    out[2] = exits
    out[3] = vs
    out[4] = nov
    out[5] = nsucc
    return s0, s1, lo, hi


@njit(cache=True)
def run(L, kp, rule, steps, discard, s0, s1, counters, lut, interval, acc):
    """One replica from the empty road; ``counters`` (N_COUNTERS) summed over t > discard; the
    detectors (``lut``) fill ``acc`` (intervals, detectors, counters.n_fields(vmax)) with the sampled steps
    t = discard + 1 .. discard + intervals * interval (an empty ``acc``: no detectors)."""
    cap = 2 * L + 4
    x = np.zeros(cap, np.int64)
    v = np.zeros(cap, np.int64)
    vnew = np.zeros(cap, np.int64)
    brk = np.zeros(cap, np.uint8)
    ov = np.zeros(cap, np.uint8)
    succ = np.zeros(cap, np.uint8)
    idx = np.zeros(cap, np.int64)
    out = np.zeros(6, np.int64)
    lo = cap // 2
    hi = lo
    a, b = L // 4, (3 * L) // 4
    for c in range(N_COUNTERS):
        counters[c] = 0
    nint = acc.shape[0]
    for t in range(1, steps + 1):
        slot = (t - discard - 1) // interval if t > discard else -1
        if slot >= nint:
            slot = -1
        s0, s1, lo, hi = step(L, kp, rule, x, v, lo, hi, (vnew, brk, ov, succ, idx), out, s0, s1, (lut, acc, slot))
        if t > discard:
            counters[C_CROSSINGS] += out[0]
            counters[C_ENTRIES] += out[1]
            counters[C_EXITS] += out[2]
            counters[C_VSUM] += out[3]
            counters[C_ON_ROAD] += hi - lo
            counters[C_DRAWS] += out[4]
            counters[C_SUCCESS] += out[5]
            for j in range(lo, hi):
                counters[C_BULK] += (x[j] >= a) & (x[j] < b)
    return s0, s1
