"""Structure-of-arrays kernels: R replicas of one point (L, N, vmax, p, q) advance together.

The innermost loop runs across replicas so that it vectorises (the scalar kernels of ``rules.py``
are bound by the latency of one random stream).  Per replica the arithmetic and the order of the
random draws are exactly those of ``rules.step_ns`` / ``rules.step_nsos``, so every replica ends
bit-identical to its scalar run (tests/test_determinism.py and tests/test_rules.py check this).

Legend.  Arrays are flat, element (slot j, replica r) at ``j*R + r``; a *row* is one slot of all
replicas, addressed by its offset ``j*R`` (unsigned, so numba emits no negative-index wrap-around):

  X, X_new     positions at t / after the step (double buffer; the caller swaps them)
  V            velocities (in: time t; out: t+1, in the new slot order)
  VN           velocities of the step in the old slot order (final once the row is done)
  SU           1 where the vehicle of that slot overtook successfully in this step
  FLAGS        the draws of the step, per slot and replica: the flag byte of decisions.py
  S0, S1       the xoroshiro128+ state of each replica (see stream.py)
  row          offset of the row being updated; lead: its leader's row (slot j+1);
  ahead, ahead2  the rows of slots j+2 and j+3 (the cell in front of the leader's new cell)
  *_w / *_r    the same array passed twice, for the row written and the rows only read: they never
               coincide, so the ``noalias`` promise below holds and LLVM vectorises the loop
  vs, zeros, draws, nsucc   per-replica sums of the step: velocities, zero gaps, overtaker draws,
               successful overtakes

Random groups are padded to whole vectors (``_group_width``; copies of lane 0, results dropped);
p = q = 0 groups stop early once every replica is stationary (``_settled``, exact; docs/model.md).
``run_readings`` runs the same replicas under K readings of rule 2(II) in one group of K blocks of
D lanes: the D lanes of block 0 draw, the other blocks copy their flags (the readings share the
random numbers), and the rows run over all K*D lanes (wider rows: a row's fixed cost is shared).

What keeps LLVM's loop vectoriser working: one small function per row loop, unsigned offsets,
``noalias`` on the row functions' pointer arguments, narrow lanes (int16 where the run fits, else
int32), the 64-bit random stream in a loop of its own, loads instead of gathers, and the NSOS
movement fused into the backward overtaking pass.  docs/performance.md has the numbers.
"""

from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np
from numba import njit, types, uint64
from numba.extending import overload

from nsos.vector_width import vector_bytes
from .counters import C_DRAWS, C_PAIRS, C_VSUM, C_VSUM_TRANSIENT, D_OCC, D_PASS, D_STOPPED, N_COUNTERS, step_sums
from .decisions import (FLAG_BRAKE, FLAG_OVERTAKER, RULE_GAP, RULE_NS_FAILURE, accelerate, brake_bit, brake_by_velocity,
                        brake_threshold, brakes, brakes_nothing, draws_nothing, failure_speed, flag_byte, is_overtaker,
                        pass_speed, passes, slow_down, velocity_dependent)
from .stream import init_state, next_draw


def _enable_noalias_option():
    """Expose numba's internal ``noalias`` flag as a jit option; {} if this numba lacks it."""
    try:
        from numba.core import cpu, options

        if not hasattr(cpu.CPUTargetOptions, "noalias"):
            cpu.CPUTargetOptions.noalias = options.TargetOptions.Mapping("noalias")
        return {"noalias": True}
    except Exception:  # pragma: no cover - only slower, never different
        return {}


_ROW = _enable_noalias_option()

# The rows compute in the lanes' integer type I (int16 or int32, an argument of every row function):
# numba widens every scalar integer operation to int64, and casting each result back with I lets
# LLVM narrow it again, so that a 512-bit vector holds 32 (int16) or 16 (int32) lanes.  Positions
# are unwrapped (at most 3L + 2*vmax + 1) and a step's velocity sum is at most L * vmax;
# params.check_params keeps both inside int32, and fits_int16 says when they fit int16.
INT16_MAX = 32767
#: bytes per vector of the loop vectoriser in this process (64 with nsos.vector_width's 512 bits); a
#: compile-time constant of the kernels, as the CPU features that fix it are part of numba's cache key
VECTOR_BYTES = vector_bytes()


# The readings of rule 2(II) a group runs: one (an integer, nsos.readings.READINGS' index) or several (an
# array, run_readings).  The helpers below are typed at compile time, so that a group of one reading
# compiles to the code of a scalar reading and the several-readings code is compiled only when used.
def _n_readings(rules):
    """How many readings: len(rules), or 1 for a single reading."""


@overload(_n_readings, inline="always")
def _n_readings_impl(rules):
    if isinstance(rules, types.Array):
        return lambda rules: rules.shape[0]
    return lambda rules: 1


def _reading(rules, k):
    """Reading k: rules[k], or the single reading."""


@overload(_reading, inline="always")
def _reading_impl(rules, k):
    if isinstance(rules, types.Array):
        return lambda rules, k: rules[k]
    return lambda rules, k: rules


def _row_readings(I, rules, buf, U):
    """What the overtaking row takes as BK and NF (``_row_overtake``): the buffers holding each
    lane's reading, or for a single reading the scalars themselves."""


@overload(_row_readings, inline="always")
def _row_readings_impl(I, rules, buf, U):
    if isinstance(rules, types.Array):
        return lambda I, rules, buf, U: (buf, U)
    return lambda I, rules, buf, U: (I(rules == RULE_GAP), np.uint8(rules == RULE_NS_FAILURE))


def _per_lane(a, off, r):
    """a[off + r] when the lanes' readings differ (a is a buffer), else a itself (a scalar)."""


@overload(_per_lane, inline="always")
def _per_lane_impl(a, off, r):
    if isinstance(a, types.Array):
        return lambda a, off, r: a[off + r]
    return lambda a, off, r: a


def fits_int16(L, vmax):
    """True when every position, intermediate and per-step sum of a run fits int16."""
    return 3 * L + 2 * vmax + 1 <= INT16_MAX and L * vmax <= INT16_MAX


@njit(cache=True, **_ROW)
def _draws(pthr, qthr, S0, S1, FLAGS, N, R):
    """The draws of a whole NSOS step, row after row (each replica's stream in slot order):
    FLAGS[j*R + r] = decisions.flag_byte for the D = len(S0) lanes that draw; slots 0 and N-1
    are never overtakers.  With R = K*D lanes (K readings of rule 2(II) of the same seeds,
    ``run_readings``) the flags of lane r are copied to lanes r + k*D: the readings share every
    random number (common random numbers), so the stream is drawn once.  One call for all rows,
    so that rules 1-2(I) can run inside the backward overtaking rows; a loop of its own (64-bit
    lanes), kept short: ``_step_sums`` counts the overtakers from FLAGS."""
    D = uint64(S0.shape[0])
    for j in range(N):
        can = (j >= 1) & (j <= N - 2)
        row = uint64(j) * R
        for r in range(D):
            rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
            FLAGS[row + r] = flag_byte(rnd, pthr, qthr, can)
        for o in range(row + D, row + R, D):
            for r in range(D):
                FLAGS[o + r] = FLAGS[row + r]


@njit(cache=True, **_ROW)
def _draws_by_velocity(kp, S0, S1, FLAGS, V, N, R):
    """``_draws`` where the braking depends on the velocity (``decisions.velocity_dependent``): a
    lane's brake bit depends on its own velocity at t (``V``), which the K readings of a replica do
    not share.  The D drawing lanes store both decisions of their high half (FLAG_BRAKE at p, bit 2
    at p0), every lane copies them, and each lane then keeps the one its velocity selects
    (``decisions.brake_by_velocity``), so the readings still share every random number."""
    D = uint64(S0.shape[0])
    for j in range(N):
        can = (j >= 1) & (j <= N - 2)
        row = uint64(j) * R
        for r in range(D):
            rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
            FLAGS[row + r] = np.uint8(flag_byte(rnd, kp.p, kp.q, can)) | np.uint8(brakes(rnd, kp.p0) * 4)
        for o in range(row + D, row + R, D):
            for r in range(D):
                FLAGS[o + r] = FLAGS[row + r]
        for r in range(R):
            fl = np.int64(FLAGS[row + r])
            FLAGS[row + r] = np.uint8((fl & FLAG_OVERTAKER) | brake_by_velocity(V[row + r], kp, fl & FLAG_BRAKE, fl >> 2))


@njit(cache=True, **_ROW)
def _row_brakes(pthr, S0, S1, FLAGS, R):
    """The draws of one NS row (FLAGS[r] = brake): NS takes them row by row, beside the row that
    uses them (paired runs: 1.16-1.19x the time when one call draws the whole step first)."""
    for r in range(R):
        rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
        FLAGS[r] = brakes(rnd, pthr)


@njit(cache=True, **_ROW)
def _row_brakes_by_velocity(kp, S0, S1, FLAGS, V, row, R):
    """``_row_brakes`` where the braking depends on the velocity: each lane's threshold by its
    velocity at t (V's row; ``decisions.brake_threshold``)."""
    for r in range(R):
        rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
        FLAGS[r] = brakes(rnd, brake_threshold(V[row + r], kp))


@njit(cache=True, **_ROW)
def _row_ns(I, lead_off, vmax, X, row, X_lead, lead, V, FLAGS, vs, zeros, R):
    """Rules 1-3 and the move of one row (NS, q = 0) given its brake flags; the leader's position
    is ``X_lead[lead + r] + lead_off`` (lead_off = L for slot N-1, whose leader is slot 0)."""
    for r in range(R):
        xr = X[row + r]
        g = I(I(X_lead[lead + r] + lead_off) - xr - 1)
        zeros[r] += g == 0
        vn = min(accelerate(I, V[row + r], vmax), g)
        vn = slow_down(I, vn, brake_bit(FLAGS[r]))  # the flag loaded after the gap: the order LLVM schedules best
        V[row + r] = vn
        X[row + r] = I(xr + vn)
        vs[r] += vn


@njit(cache=True, **_ROW)
def _row_deterministic(I, lead_off, vmax, X, row, X_lead, lead, V, vs, zeros, R):
    """p = q = 0: the same row without any random number (kept apart: no flag load, faster)."""
    for r in range(R):
        xr = X[row + r]
        g = I(I(X_lead[lead + r] + lead_off) - xr - 1)
        zeros[r] += g == 0
        vn = min(accelerate(I, V[row + r], vmax), g)  # rules 1 and 2(I); no random braking
        V[row + r] = vn
        X[row + r] = I(xr + vn)
        vs[r] += vn


@njit(inline="always")
def _step_ns(I, L, N, vmax, kp, X, V, FLAGS, S0, S1, x0, vs, zeros):
    """One NS step of all replicas in place; slot N-1 reads slot 0's position of time t from x0.
    Each row draws before it moves, so V's row is still the velocity at t when slow-to-start reads it."""
    R = uint64(S0.shape[0])
    L_ = I(L)
    vmax_ = I(vmax)
    for r in range(R):
        x0[r] = X[r]  # slot 0 moves first; slot N-1 needs where it was
    pthr = kp.p
    if velocity_dependent(kp):
        for j in range(N - 1):
            _row_brakes_by_velocity(kp, S0, S1, FLAGS, V, uint64(j) * R, R)
            _row_ns(I, I(0), vmax_, X, uint64(j) * R, X, uint64(j + 1) * R, V, FLAGS, vs, zeros, R)
        _row_brakes_by_velocity(kp, S0, S1, FLAGS, V, uint64(N - 1) * R, R)
        _row_ns(I, L_, vmax_, X, uint64(N - 1) * R, x0, uint64(0), V, FLAGS, vs, zeros, R)
    elif not brakes_nothing(kp):
        for j in range(N - 1):
            _row_brakes(pthr, S0, S1, FLAGS, R)
            _row_ns(I, I(0), vmax_, X, uint64(j) * R, X, uint64(j + 1) * R, V, FLAGS, vs, zeros, R)
        _row_brakes(pthr, S0, S1, FLAGS, R)
        _row_ns(I, L_, vmax_, X, uint64(N - 1) * R, x0, uint64(0), V, FLAGS, vs, zeros, R)
    else:
        for j in range(N - 1):
            _row_deterministic(I, I(0), vmax_, X, uint64(j) * R, X, uint64(j + 1) * R, V, vs, zeros, R)
        _row_deterministic(I, L_, vmax_, X, uint64(N - 1) * R, x0, uint64(0), V, vs, zeros, R)


@njit(cache=True, **_ROW)
def _row_ordinary(I, lead_off, vmax, X, row, lead, V, VN, FLAGS, zeros, R):
    """Rules 1 and 2(I) of a row of ordinary vehicles (slots 0 and N-1): VN gets the velocity."""
    for r in range(R):
        g = I(I(X[lead + r] + lead_off) - X[row + r] - 1)
        zeros[r] += g == 0
        vn = min(accelerate(I, V[row + r], vmax), g)
        VN[row + r] = slow_down(I, vn, brake_bit(FLAGS[row + r]))


@njit(cache=True, **_ROW)
def _row_overtake(I, vmax, BK, bk, NF, nf, B, U, VN_w, X_new, V_w, SU_w, zeros, x, v, vn_, f, row, lead, ahead,
                  ahead2, ao, ao2, R):
    """Rules 1, 2(I) and 2(II) of one row of slots 1 … N-2, branch-free, fused with rule 4 for
    the new slot ``lead``, whose inputs are all final once this row is: the values are in
    registers already.  The failure branch's reading (nsos.readings): ``NF`` (ns-failure:
    min(v1, gap)) or else ``BK`` cells behind the leader's new cell beyond the headway reading's (1
    for "gap", 0 for "headway"); scalars for a group of one reading, else the buffers B and U,
    which hold each lane's at offsets ``bk`` and ``nf`` (``_per_lane``).  Rows ``ahead``/``ahead2``
    past slot N-1 are slots 0, 1 one ring further on: ``ao``/``ao2`` = L adds it to their positions
    (rows j, j+1 never wrap).

    Every cell read comes from one of two buffers (``B`` of type I: X at ``x``, V at ``v``, VN at
    ``vn_``; uint8 ``U``: SU at 0, FLAGS at ``f``); each array written is passed on its own (a
    store through the read buffer, or two stores through one pointer at unrelated offsets, would
    stop the vectoriser).  Seven arrays instead of ten: numba passes an array as seven words, so
    the call costs less."""
    for r in range(R):
        xo = B[x + row + r]
        vl = B[vn_ + lead + r]
        xl = B[x + lead + r]
        h = I(xl - xo)
        v1 = accelerate(I, B[v + row + r], vmax)
        fl = U[f + row + r]
        brake = I(brake_bit(fl))
        ov = is_overtaker(fl)
        # rules 1 and 2(I): the gap is h - 1
        zeros[r] += h == 1
        vn = slow_down(I, min(v1, I(h - 1)), brake)
        # rule 2(II)
        reach = I(h + vl)  # distance to the leader's new cell
        lead_ok = U[lead + r] == 0
        lead_passed = U[lead + r] != 0  # the leader overtook slot j+2 in this step
        ahead_passed = U[ahead + r] != 0  # slot j+2 jumped over j+3: j+3 is the next vehicle
        v_ahead = B[vn_ + ahead + r]
        xa_ahead = I(I(B[x + ahead + r] + ao) + v_ahead)
        # loaded unconditionally: a select, not a gather
        xa_ahead2 = I(I(B[x + ahead2 + r] + ao2) + B[vn_ + ahead2 + r])
        xa = xa_ahead2 if ahead_passed else xa_ahead
        target = I(xl + vl + 1)  # the cell in front of the leader's new cell
        good = passes(ov, v1, reach, lead_ok, xa, target)
        v2 = failure_speed(I, h, reach, v1, lead_passed, _per_lane(BK, bk, r), _per_lane(NF, nf, r) != 0, brake)
        vo = pass_speed(I, reach) if good else v2
        vo = vo if ov else vn
        VN_w[row + r] = vo
        SU_w[row + r] = good
        # rule 4 for slot `lead`: its vehicle, or the one of `row` if that overtook it, or the one
        # of `ahead` if slot lead's own vehicle overtook that one
        # (lead_passed implies that row ahead is slot j+2 <= N-1: ao = 0)
        xn_lead = I(xl + vl)
        xn_row = I(xo + vo)
        X_new[lead + r] = xa_ahead if lead_passed else (xn_row if good else xn_lead)
        V_w[lead + r] = v_ahead if lead_passed else (vo if good else vl)


@njit(cache=True, **_ROW)
def _row_move(I, X, behind, row, ahead, VN, SU, X_new, V, R):
    """Rule 4 for new slot ``row`` (1 or 0): movement fused with the swap of a successful
    overtaker and the slot it passed (it takes the slot ahead); writes X_new.  The wrapped rows
    (slot N-1 behind slot 0, slot 0 ahead of slot 1 = N-1) are never selected: those slots never
    overtake."""
    for r in range(R):
        from_ahead = SU[row + r] != 0
        from_behind = SU[behind + r] != 0
        vo = VN[row + r]
        va = VN[ahead + r]
        vb = VN[behind + r]
        xo = I(X[row + r] + vo)
        xa = I(X[ahead + r] + va)
        xb = I(X[behind + r] + vb)
        X_new[row + r] = xa if from_ahead else (xb if from_behind else xo)
        V[row + r] = va if from_ahead else (vb if from_behind else vo)


@njit(cache=True, **_ROW)
def _step_sums(VN, SU, FLAGS, vs, draws, nsucc, N, R):
    """Per lane, the sums of the step's velocities, overtaker draws and successful overtakes: one
    pass after the rows (summing inside them would cost each row more arrays, and counting the
    draws here keeps the 64-bit draw loop short)."""
    for j in range(N):
        row = uint64(j) * R
        for r in range(R):
            vs[r] += VN[row + r]
            draws[r] += is_overtaker(FLAGS[row + r])
            nsucc[r] += SU[row + r]


@njit(inline="always")
def _step_nsos(I, L, N, vmax, kp, R, buf, U, x, xn, v, vn_, f, BK, bk, NF, nf, S0, S1, vs, zeros, draws,
               nsucc):
    """One NSOS step of all R lanes; the new positions go to X_new (the caller swaps buffers).
    ``buf``/``U``, the region offsets and the readings: see ``_row_overtake``; the other arrays are
    views."""
    n = N * R
    X = buf[x:x + n]
    X_new = buf[xn:xn + n]
    V = buf[v:v + n]
    VN = buf[vn_:vn_ + n]
    SU = U[:n]
    FLAGS = U[f:f + n]
    L_ = I(L)
    vmax_ = I(vmax)
    # the draws of the step; rules 1 and 2(I) for slots N-1 and 0, which never overtake and are the
    # first ones the backward pass reads
    if velocity_dependent(kp):
        _draws_by_velocity(kp, S0, S1, FLAGS, V, N, R)
    else:
        _draws(kp.p, kp.q, S0, S1, FLAGS, N, R)
    _row_ordinary(I, L_, vmax_, X, uint64(N - 1) * R, uint64(0), V, VN, FLAGS, zeros, R)
    if N > 1:
        _row_ordinary(I, I(0), vmax_, X, uint64(0), uint64(1) * R, V, VN, FLAGS, zeros, R)
    # rules 1-3 of slots N-2 … 1, from the front backwards so that the leader's row is final, and
    # rule 4 for the leader's slot once nothing reads its time-t state any more
    for j in range(N - 2, 0, -1):
        k = j + 2 if j + 2 < N else j + 2 - N
        k2 = k + 1 if k + 1 < N else 0
        if k2 == j:  # only for N = 3, where slot k = 0 never jumped, so row k2 is never used
            k2 = k
        _row_overtake(I, vmax_, BK, bk, NF, nf, buf, U, VN, X_new, V, SU, zeros, x, v, vn_, f, uint64(j) * R,
                      uint64(j + 1) * R, uint64(k) * R, uint64(k2) * R, I(L * (j + 2 >= N)), I(L * (j + 3 >= N)), R)
    # rule 4 for slots 1 and 0 (SU of slots 0 and N-1 is always 0, so the wrapped rows are inert)
    for j in range(min(N - 1, 1), -1, -1):
        jp = j - 1 if j > 0 else N - 1
        jn = j + 1 if j + 1 < N else 0
        _row_move(I, X, uint64(jp) * R, uint64(j) * R, uint64(jn) * R, VN, SU, X_new, V, R)
    _step_sums(VN, SU, FLAGS, vs, draws, nsucc, N, R)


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


@njit(inline="always")
def _ahead_of(x, s, L):
    """How far the unwrapped position x (0 <= x < 2L) lies ahead of cell s: 0 .. L-1."""
    d = x - s
    d += L * (d < 0)
    d -= L * (d >= L)
    return d


@njit(inline="always")
def _behind(o, R, NR):
    """The row offset of the slot behind the one at row offset o (slot 0's is slot N-1's; NR = N*R)."""
    return o - R if o >= R else o + NR - R


@njit(inline="always")
def _ahead(o, R, NR):
    """The row offset of the slot ahead of the one at row offset o (slot N-1's is slot 0's)."""
    return o + R if o + R < NR else o + R - NR


@njit(cache=True)
def _detector_queue(n_sites, R, K, D, R_real, n_fields, L, vmax, t0):
    """The state of ``record_lanes``: (head, rec), every replica of every reading due at step t0.

    rec[d, lane] is the record of site d in that lane: its n_fields counts of the current interval
    (counters.D_OCC …), then the row offset j*R + lane of the slot j nearest at or ahead of the
    site (slot 0 to begin with; any slot will do), then the link to the next record due at the
    same step.  head[d, t % n_buckets] is the flat offset into rec of the first record due at step
    t, -1 if none: a calendar queue, with more buckets than the longest wait of ceil(L / vmax)
    steps, so that a record is never filed in the bucket being emptied."""
    n_buckets = 1
    while n_buckets <= (L + vmax - 1) // vmax:
        n_buckets *= 2
    head = np.full((n_sites, n_buckets), -1, np.int64)
    rec = np.zeros((n_sites, R, n_fields + 2), np.int64)
    b = t0 & (n_buckets - 1)
    for d in range(n_sites):
        for kk in range(K):
            for r in range(R_real):
                lane = kk * D + r
                rec[d, lane, n_fields] = lane
                rec[d, lane, n_fields + 1] = head[d, b]
                head[d, b] = (d * R + lane) * (n_fields + 2)
    return head, rec


@njit(cache=True)
def record_lanes(X, V, N, L, steps_to, R, sites, head, rec, t):
    """``counters.record_ring`` for every replica and reading after step t (X: positions, V:
    velocities, i.e. the step's displacements, both in slot order, lane = column): adds the step's
    counts to the current interval's in rec (``_detector_queue``; ``_flush`` moves them to dacc at
    the interval's end), reading only the vehicles the step brought to each site.

    The slots are in the cyclic order of the positions, so the vehicles that crossed the site's
    bond in this step (old cell < s <= new cell: distance ahead of s below the displacement) were
    the last ones behind it and are now the first ones at or ahead of it; in between, only the
    last of them can have overtaken the first vehicle that was already ahead (an overtaker passes
    only its leader).  A record holds the slot nearest at or ahead of its site after the previous
    look: this step's is found by walking back from it while the slot behind is nearer (one slot
    per crosser; the nearest is the only slot of the cycle whose predecessor is farther).  From it
    the crossers are counted up to the first vehicle that did not cross, then the one after that;
    the nearest is the only one that can stand on the site (``_look``).  With at most one crosser,
    the common case, the walk is one slot at most and the crosser, if any, is in the previous
    nearest's slot or the one behind it: both are tested, without a loop or a branch.

    A vehicle moves at most vmax cells a step, so when the site is empty and the nearest vehicle
    behind it is b cells away, nothing reaches the site before step t + ceil(b / vmax), and the
    steps until then add nothing (the nearest slot does not move while nothing crosses): each look
    files its record in the queue's bucket of that step (``steps_to[b]`` = ceil(b / vmax), a table
    in place of a division), and a step looks only at the records of its own bucket.  A step
    costs O(looks), not O(N) nor O(replicas), per site.  Offsets into flat views, unsigned, and
    each lane's state in one record keep the look's code short (numba's wrap-around code for
    signed indices and the base pointers of separate arrays would not fit the registers)."""
    n_fields = np.int64(rec.shape[2]) - 2
    at, link = n_fields, n_fields + 1  # the record's nearest slot and its link in the queue
    mask = np.int64(head.shape[1]) - 1
    hf = head.reshape(-1)
    cf = rec.reshape(-1)
    NR = N * R
    few = N < 3
    for d in range(sites.shape[0]):
        s = sites[d]
        hd = d * (mask + 1)
        h = uint64(hd + (t & mask))
        c = hf[h]
        hf[h] = -1
        while c >= 0:
            after = cf[uint64(c + link)]
            o = cf[uint64(c + at)]  # j*R + lane: the nearest slot j after the previous look
            ob = _behind(o, R, NR)  # slot j - 1
            obb = _behind(ob, R, NR)  # slot j - 2
            dj = _ahead_of(X[uint64(o)], s, L)
            db = _ahead_of(X[uint64(ob)], s, L)
            dbb = _ahead_of(X[uint64(obb)], s, L)
            back = np.int64(db < dj)  # one crosser at least: the nearest slot is one further back
            if few | ((back != 0) & (dbb < db)):  # two crossers or more (rare), or too few slots
                wake = _look(X, V, N, NR, L, steps_to, R, s, cf, c, at, t)
            else:
                # at most one crosser: it is slot j - 1 (the nearest now) or, if it overtook the
                # vehicle that was nearest, slot j; the other of the two did not cross
                vj = np.int64(V[uint64(o)])
                vb = np.int64(V[uint64(ob)])
                # (a standing vehicle, v = 0, adds db < 0 = 0 to the field before D_PASS: nothing)
                cf[uint64(c + D_PASS - 1 + vb)] += db < vb
                cf[uint64(c + D_PASS - 1 + vj)] += dj < vj
                # the selects as arithmetic: whether a vehicle crossed is random data, a branch
                # on it would be mispredicted about as often as it is taken
                occ = np.int64(min(db, dj) == 0)
                behind = (L - (db + (dbb - db) * back)) * (1 - occ) + occ  # 1: look again next step
                cf[uint64(c + at)] = o + (ob - o) * back
                wake = t + steps_to[uint64(behind)]
                cf[uint64(c + D_OCC)] += occ
                cf[uint64(c + D_STOPPED)] += occ & np.int64((vj + (vb - vj) * back) == 0)
            b = uint64(hd + (wake & mask))
            cf[uint64(c + link)] = hf[b]
            hf[b] = c
            c = after


@njit(inline="always")
def _look(X, V, N, NR, L, steps_to, R, s, cf, c, at, t):
    """record_lanes' look at record c (flat offset into rec, its nearest slot's offset at c + at),
    for any number of crossers and slots; returns the next step to look."""
    o = cf[c + at]
    dj = _ahead_of(X[o], s, L)
    db = dj
    for _ in range(N - 1):
        ob = _behind(o, R, NR)
        db = _ahead_of(X[ob], s, L)
        if db >= dj:
            break
        o = ob
        dj = db
    cf[c + at] = o
    # empty site: the nearest vehicle behind is L - db cells away (db: its distance
    # ahead, when the walk stopped at it; N = 1: the vehicle itself)
    behind = L - db if dj > 0 and db > dj else 1
    vj = V[o]
    if dj == 0:
        cf[c + D_OCC] += 1
        cf[c + D_STOPPED] += vj == 0
    k = 0  # the crossers counted, the slots from the nearest on
    while k < N and dj < vj:
        cf[c + D_PASS + vj - 1] += 1
        k += 1
        o = _ahead(o, R, NR)
        dj = _ahead_of(X[o], s, L)
        vj = V[o]
    if k + 1 < N:  # slot o did not cross; the one after it, if a crosser overtook it
        o = _ahead(o, R, NR)
        vj = V[o]
        if _ahead_of(X[o], s, L) < vj:
            cf[c + D_PASS + vj - 1] += 1
    return t + steps_to[behind]


@njit(cache=True)
def _flush(rec, K, D, R_real, dacc, k):
    """Interval k's counts of every replica and reading, from record_lanes' records to
    dacc[kk, r, k, d]; the counts start the next interval at 0.  Gathering an interval apart keeps
    the counts a step touches together (one record per site and lane): in dacc, one replica's are
    all its intervals away from the next replica's, a cache line or more each."""
    for kk in range(K):
        for r in range(R_real):
            for d in range(rec.shape[0]):
                for f in range(dacc.shape[4]):
                    dacc[kk, r, k, d, f] = rec[d, kk * D + r, f]
                    rec[d, kk * D + r, f] = 0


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


def lane_type(L, vmax):
    """The lanes' integer type of a run: int16 where every value fits (``fits_int16``), else int32.
    Chosen here, before numba, so that a process compiles only the width it runs (each entry point's
    compilation holds all the code it calls: both widths in one function would double it)."""
    return np.int16 if fits_int16(L, vmax) else np.int32


def lanes_per_vector(I):
    """How many lanes of the integer type I a vector of VECTOR_BYTES holds."""
    return VECTOR_BYTES // np.dtype(I).itemsize


def run_group(L, N, vmax, kp, rule, steps, discard, S0in, S1in, rmax, g_every, counters, gcount):
    """Run R = len(S0in) replicas of the point ``kp`` (``params.KernelPoint``) together from its start
    configuration under the reading ``rule`` of rule 2(II);
    fills counters[R, :], gcount[R, :] and returns the steps it simulated: ``steps``, or fewer when
    p = p0 = q = 0 (and no g(r)) and every replica has entered an invariant set of the deterministic
    rules (``_settled``), whose step sums it then repeats; the counters are those of all ``steps``
    either way.

    g(r) is accumulated every ``g_every``-th sampled step (1: every step, as in eq. 3).
    The lanes hold int16 where every value fits (``lane_type``), twice the lanes per vector.
    """
    c = np.zeros((1,) + counters.shape, np.int64)
    g = np.zeros((1,) + gcount.shape, np.int64)
    last = run_readings(L, N, vmax, kp, rule, steps, discard, S0in, S1in, rmax, g_every, c, g)
    counters[:, :] = c[0]
    gcount[:, :] = g[0]
    return last


def run_readings(L, N, vmax, kp, rules, steps, discard, S0in, S1in, rmax, g_every, counters, gcount):
    """``run_group`` for the same R = len(S0in) replicas under each reading rules[k] at once:
    counters[k, r, :], gcount[k, r, :] are replica r's under rules[k], bit-identical to
    run_group(..., rules[k], ...); ``rules`` may also be one reading (an integer, K = 1).  The K*R
    lanes advance in one group: the random numbers are drawn once for all readings (they share
    them), and the rows are K times wider (per update, a row's fixed cost shrinks;
    docs/performance.md).  At q = 0 every reading is the NS model: it
    runs once and the counters are copied."""
    I = lane_type(L, vmax)
    sites = np.zeros(0, np.int64)  # no detectors
    dacc = np.zeros((counters.shape[0], counters.shape[1], 0, 0, 0), np.int64)
    return _run_lanes(I, lanes_per_vector(I), L, N, vmax, kp, rules, steps, discard, S0in, S1in,
                      rmax, g_every, counters, gcount, sites, 1, dacc)


def run_detected(L, N, vmax, kp, rules, steps, discard, S0in, S1in, sites, interval, counters, dacc):
    """``run_readings`` without g(r), with loop detectors at ``sites`` (distinct cells) aggregating
    every ``interval`` sampled steps: dacc[k, r] (intervals, detectors, counters.n_fields(vmax)) is
    replica r's under rules[k], bit-identical to the ``acc`` of ``detectors.run_ring`` (the
    specification; ``record_lanes``), counters[k, r] to run_readings'.  Every step is simulated
    (no early stop: the detectors read each one)."""
    I = lane_type(L, vmax)
    gcount = np.zeros((counters.shape[0], counters.shape[1], 1), np.int64)
    return _run_lanes(I, lanes_per_vector(I), L, N, vmax, kp, rules, steps, discard, S0in, S1in,
                      0, 1, counters, gcount, sites, interval, dacc)


@njit(cache=True)
def _group_width(R_real, K, per_vector, random):
    """D, the lanes of each of the K readings: the R_real replicas padded so that the rows' K*D lanes
    fill whole vectors of ``per_vector`` lanes and the draws' D lanes whole vectors of 64-bit words.
    The vectoriser's remainder loop costs about as much as a vector for all its lanes: 100 replicas
    padded to 128 int16 lanes (512-bit vectors) take about 0.9x the time at 112 lanes, NS and NSOS
    (paired; docs/performance.md).  p = q = 0 groups (no draws; they stop
    early) are not padded."""
    if not random:
        return R_real
    unit = max(per_vector // K if per_vector % K == 0 else per_vector, VECTOR_BYTES // 8)
    return (R_real + unit - 1) // unit * unit


@njit(cache=True, nogil=True)
def _run_lanes(I, per_vector, L, N, vmax, kp, rules, steps, discard, S0in, S1in, rmax, g_every, counters,
               gcount, sites, interval, dacc):
    """run_readings (and run_detected: detectors at ``sites``, dacc[k, r] with dacc.shape[2] > 0
    intervals) with the state and the per-step sums in integers of type I, ``per_vector`` of them
    per vector."""
    # D lanes draw (R_real replicas, then padding lanes that replay lane 0, results dropped);
    # reading k of rules takes lanes k*D .. k*D + D-1 (R = K*D lanes)
    R_real = S0in.shape[0]
    K = _n_readings(rules) if kp.q != 0 else 1
    D = _group_width(R_real, K, per_vector, not draws_nothing(kp))
    R = K * D
    # one buffer, the four arrays starting 1 KiB apart modulo 4 KiB, so that malloc can never give
    # two of them the same offset modulo 4 KiB (a store to one and a later load from the other
    # would then falsely depend on each other, "4K aliasing")
    # (X and X_new swap regions every NSOS step); after them the step's per-replica sums and each
    # lane's reading (rule 2(II)'s "back", see _row_overtake)
    n = N * R
    stride = uint64((n + 1023) // 1024 * 1024 + 256)
    x, xn, v, vn_ = uint64(0), stride, uint64(2) * stride, uint64(3) * stride  # unsigned: no wrap-around code
    buf = np.zeros(4 * stride + 5 * R, I)
    X = buf[x:x + n]
    V = buf[v:v + n]
    # the same for the bytes: SU (rows 0 and N-1 stay 0: those slots never overtake), FLAGS, and
    # each lane's ns-failure flag
    f = stride
    nf = uint64(2) * stride
    U = np.zeros(2 * stride + R, np.uint8)
    SU = U[:n]
    FLAGS = U[f:f + n]
    S0 = np.empty(D, np.uint64)
    S1 = np.empty(D, np.uint64)
    xr = np.empty(N, np.int64)
    vr = np.empty(N, np.int64)
    for r in range(R_real):
        a, b = init_state(L, N, vmax, kp.start, S0in[r], S1in[r], xr, vr)
        S0[r] = a
        S1[r] = b
        for j in range(N):
            X[j * R + r] = xr[j]
            V[j * R + r] = vr[j]
    for r in range(R_real, D):  # padding: a copy of lane 0
        S0[r] = S0[0]
        S1[r] = S1[0]
        for j in range(N):
            X[j * R + r] = X[j * R]
            V[j * R + r] = V[j * R]
    for k in range(1, K):  # the other readings start where the first does
        for j in range(N):
            for r in range(D):
                X[j * R + k * D + r] = X[j * R + r]
                V[j * R + k * D + r] = V[j * R + r]
    x0 = np.zeros(R, I)
    # g(r): the occupancy of one replica's ring, extended by W cells, and its window sums
    # (in the lanes' type: a window sum is at most N <= L, and int16 halves the vector work)
    W = (rmax + 32) // 32 * 32 if rmax > 0 else 0
    occ = np.zeros(L + W, I)
    acc = np.zeros(W, I)
    # per-step sums, in the lanes' type (at most L * vmax: fits_int16 / params.L_MAX)
    s4 = 4 * stride  # the sums follow the four state arrays
    vs = buf[s4:s4 + R]
    zeros = buf[s4 + R:s4 + 2 * R]
    draws = buf[s4 + 2 * R:s4 + 3 * R]
    nsucc = buf[s4 + 3 * R:s4 + 4 * R]
    bk = uint64(s4 + 4 * R)
    for k in range(K):
        for r in range(D):
            buf[bk + k * D + r] = I(_reading(rules, k) == RULE_GAP)
            U[nf + k * D + r] = np.uint8(_reading(rules, k) == RULE_NS_FAILURE)
    BK, NF = _row_readings(I, rules, buf, U)
    counters[:, :, :] = 0
    gcount[:, :, :] = 0
    # p = p0 = q = 0 without g(r): a replica that enters an invariant set repeats its step sums forever,
    # so once all have, the remaining steps are added in closed form (exact: integer sums)
    nint = dacc.shape[2]
    settle = draws_nothing(kp) and rmax == 0 and nint == 0
    # the detectors' records and queue (record_lanes), due at the first sampled step
    head, rec = _detector_queue(sites.shape[0] if nint > 0 else 0, R, K, D, R_real, dacc.shape[4], L, vmax,
                                discard + 1)
    steps_to = (np.arange(L + 1 if nint > 0 else 0) + vmax - 1) // vmax  # ceil(b / vmax), b = 0 .. L
    tot = np.zeros(N_COUNTERS * R, np.int64)  # lane r's counter c at c*R + r (_count_step)
    vs_inf = np.full(R, -1, np.int64)
    zeros_inf = np.zeros(R, np.int64)
    n_settled = 0
    last = steps
    for t in range(1, steps + 1):
        vs[:] = 0
        zeros[:] = 0
        draws[:] = 0
        nsucc[:] = 0
        if kp.q == 0:
            _step_ns(I, L, N, vmax, kp, X, V, FLAGS, S0, S1, x0, vs, zeros)
        else:
            _step_nsos(I, L, N, vmax, kp, uint64(R), buf, U, x, xn, v, vn_, f, BK, bk, NF, nf, S0, S1, vs,
                       zeros, draws, nsucc)
            x, xn = xn, x
            X = buf[x:x + n]
        # positions are unwrapped, x_0 <= x_1 <= … < x_0 + L in slot order, so that no row needs a
        # modulo; a replica whose slot 0 has passed L moves back by one ring
        for r in range(R):
            if X[r] >= L:
                for j in range(N):
                    X[j * R + r] -= L
        # the step counted the adjacent pairs of the configuration it started from (time t-1)
        _count_step(t, discard, vs, zeros, draws, nsucc, tot, uint64(R))
        if nint > 0 and t > discard and (t - discard - 1) // interval < nint:
            record_lanes(X, V, N, L, steps_to, R, sites, head, rec, t)
            if (t - discard) % interval == 0:
                _flush(rec, K, D, R_real, dacc, (t - discard - 1) // interval)
        if rmax > 0 and t > discard and (t - discard - 1) % g_every == 0:
            for k in range(K):
                _accumulate_g(L, N, X, R, k * D, R_real, rmax, occ, acc, xr, gcount[k])
        if settle and t % SETTLE_EVERY == 0 and t < steps:
            for r in range(R):
                if vs_inf[r] < 0:
                    vs_inf[r], zeros_inf[r] = _settled(L, N, vmax, X, V, R, r)
                    n_settled += vs_inf[r] >= 0
            if n_settled == R:
                last = t
                break
    # every reading of a replica makes the same overtaker draws (those of its lane in block 0)
    for k in range(K):
        for r in range(R_real):
            for c in range(N_COUNTERS):
                counters[k, r, c] += tot[c * R + (r if c == C_DRAWS else k * D + r)]
    for r in range(R_real):
        if last < steps:  # steps last+1 .. steps, counted as the loop above would (K = 1 here)
            counters[0, r, C_PAIRS] += zeros_inf[r] * _count_in(max(last + 1, discard + 2), steps)
            counters[0, r, C_VSUM] += vs_inf[r] * _count_in(max(last + 1, discard + 1), steps)
            counters[0, r, C_VSUM_TRANSIENT] += vs_inf[r] * _count_in(last + 1, discard - 1)
    zeros[:] = 0
    _count_pairs(L, N, X, zeros, R)
    for k in range(K):
        for r in range(R_real):
            counters[k, r, C_PAIRS] += zeros[k * D + r]
    for k in range(K, _n_readings(rules)):  # q = 0: the NS model under every reading
        counters[k] = counters[0]
        gcount[k] = gcount[0]
        dacc[k] = dacc[0]
    return last


def _over_groups(starts, run):
    """run(i, a, b) for each group i of replicas starts[i]:starts[i+1], side by side on numba's
    thread count (``numba.get_num_threads``; ``simulate.group_width`` sets it).  Python threads
    around the nogil ``_run_lanes``: a prange loop would compile the whole kernel twice more
    (its task and its caller), for every integer type and reading argument."""
    G = len(starts) - 1
    workers = min(G, numba.get_num_threads())
    if workers <= 1:
        for i in range(G):
            run(i, int(starts[i]), int(starts[i + 1]))
        return
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for f in [pool.submit(run, i, int(starts[i]), int(starts[i + 1])) for i in range(G)]:
            f.result()


def run_batch(L, Ns, starts, vmax, kp, rules, steps, discard, s0s, s1s, rmax, g_every):
    """Many groups of replicas in one call: group i is replicas starts[i]:starts[i+1], all with
    Ns[i] vehicles, advanced together under every reading of ``rules`` (an array, or one reading
    as an integer) by ``run_readings``; the groups run side by side (``_over_groups``).

    Each replica has its own stream, so its result is the same in any batch, group and thread
    count.  Returns (counters[K, R, N_COUNTERS], gcount[K, R, rmax+1]) for all R = starts[-1]
    replicas under each of the K = len(rules) readings.
    """
    K = np.size(rules)
    R = int(starts[-1])
    counters = np.zeros((K, R, N_COUNTERS), np.int64)
    gcount = np.zeros((K, R, rmax + 1), np.int64)

    def group(i, a, b):
        # each group's own contiguous arrays: a slice [:, a:b] has another numba type, which would
        # compile the kernel once more
        c = np.zeros((K, b - a, N_COUNTERS), np.int64)
        g = np.zeros((K, b - a, rmax + 1), np.int64)
        run_readings(L, int(Ns[i]), vmax, kp, rules, steps, discard, s0s[a:b], s1s[a:b], rmax, g_every, c, g)
        counters[:, a:b] = c
        gcount[:, a:b] = g

    _over_groups(starts, group)
    return counters, gcount


def run_batch_detected(L, N, starts, vmax, kp, rules, steps, discard, s0s, s1s, sites, interval, nint):
    """``run_batch`` of one density (every group has N vehicles) with loop detectors
    (``run_detected``): returns (counters[K, R, N_COUNTERS], dacc[K, R, nint, len(sites),
    counters.n_fields(vmax)]), each replica's the same in any batch, group and thread count."""
    K = np.size(rules)
    R = int(starts[-1])
    counters = np.zeros((K, R, N_COUNTERS), np.int64)
    dacc = np.zeros((K, R, nint, len(sites), D_PASS + vmax), np.int64)

    def group(i, a, b):
        c = np.zeros((K, b - a, N_COUNTERS), np.int64)
        d = np.zeros((K, b - a, nint, len(sites), D_PASS + vmax), np.int64)
        run_detected(L, N, vmax, kp, rules, steps, discard, s0s[a:b], s1s[a:b], sites, interval, c, d)
        counters[:, a:b] = c
        dacc[:, a:b] = d

    _over_groups(starts, group)
    return counters, dacc
