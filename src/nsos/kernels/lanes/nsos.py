"""One NSOS step of all lanes: the draws, rules 1 and 2(I) of the ordinary slots, the backward
overtaking rows (rules 1, 2(I), 2(II)) fused with rule 4's move, and the step's per-lane sums."""

import numpy as np
from numba import njit, uint64

from ..decisions import (accelerate, brake_bit, failure_speed, is_overtaker, pass_speed, passes, slow_down,
                         velocity_dependent)
from .draws import _draws, _draws_by_velocity
from .layout import _ROW, _per_lane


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
    registers already.  The failure branch's reading (nsos.point.readings): ``NF`` (ns-failure:
    min(v1, gap)) or else ``BK`` cells behind the leader's new cell beyond the headway reading's (1
    for "gap", 0 for "headway"); scalars for a group of one reading, else the buffers B and U,
    which hold each lane's at offsets ``bk`` and ``nf`` (``_per_lane``).  Rows ``ahead``/``ahead2``
    past slot N-1 are slots 0, 1 one ring further on: ``ao``/``ao2`` = L adds it to their positions
    (rows j, j+1 never wrap).

    Every cell read comes from one of two buffers (``B`` of type I: X at ``x``, V at ``v``, VN at
    ``vn_``; uint8 ``U``: SU at 0, FLAGS at ``f``); each array written is passed on its own (a
    store through the read buffer, or two stores through one pointer at unrelated offsets, would
    stop the vectoriser).  Seven arrays instead of ten: numba passes an array as seven words, so
    the call costs less.  Its 24 arguments stay separate: as five tuples the row compiles to the
    same code, but each of the N calls a step builds them, and NSOS took 1.15-1.22x the time
    (paired, benchmarks/ab_kernels.py, AMD EPYC Zen 3)."""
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
def _step_nsos(I, L, N, kp, R, buf, U, offsets, reading, S0, S1, sums):
    """One NSOS step of all R lanes; the new positions go to X_new (the caller swaps buffers).
    ``buf``/``U``, the region ``offsets`` (x, xn, v, vn_, f) and the ``reading`` (BK, bk, NF, nf):
    see ``_row_overtake``; ``sums`` = (vs, zeros, draws, nsucc), the step's per-lane sums."""
    x, xn, v, vn_, f = offsets
    BK, bk, NF, nf = reading
    vs, zeros, draws, nsucc = sums
    n = N * R
    X = buf[x:x + n]
    X_new = buf[xn:xn + n]
    V = buf[v:v + n]
    VN = buf[vn_:vn_ + n]
    SU = U[:n]
    FLAGS = U[f:f + n]
    L_ = I(L)
    vmax_ = I(kp.vmax)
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
