"""The two-lane road as cell rows with the replicas across SIMD lanes: the layout tried for the
two-lane issue's kernel budget (two-lane <= 2x NSOS ns per vehicle-update), measured and kept here.

    CPU=1 python benchmarks/twolane_cells.py [STEPS]      (R_CELLS=32/128: another group width)

The same rules, draws and counters as ``kernels/twolane.py`` (the specification, one replica at a
time): this script first checks that every replica's counters equal ``twolane.run_replica``'s bit
for bit, then times it paired with the vehicle-list kernel and with NSOS's SoA kernel, and each
part of its step alone.  The layout: a replica's lane lists change length and order with every lane
change, which cannot be vectorised across replicas, while a *cell* of both lanes has the same place
in every replica.  The price is the bridge between the two orders the rules need: the draws are
taken in vehicle-id order (each replica's stream, as twolane.py and the NS model take them), and a
completed pass compares the positions of two identified vehicles.

Legend.  Element (cell x of lane ln, replica r) at ``(ln*L + x)*R + r``; a *row* is one cell of all
replicas.  Per cell (uint8 unless said):

  W, Wn  v + 1 of the vehicle there, 0 when empty (occupancy and speed in one byte), at t / t+1
  FC     the step's flags of the vehicle there: brake + 2 * lane change (stale where empty)
  IDC    its id (int32; stale where empty)
  E      empty cells from x on, capped at ``cap`` (at t, before the lane change)
  LC     per position x: 1 when the vehicle at (0, x) moved to the passing lane, 2 when (1, x) returned
  RES    what the vehicle of t at that cell did: vn + 16 * lane change + 64 * (zero gap at t)

and per vehicle (``r*N + i``): LOC its cell ``ln*L + x``, XA/XB the unwrapped position at t / t+1,
TGT the vehicle that hindered its last move to the passing lane; FL (``i*R + r``) the step's flags.

One step: (1) the draws, id after id, vectorised across replicas; (2) each vehicle's flags and id
into its cell (a store per vehicle); (3) backwards over the cells: E of both lanes; (4) forwards:
the gaps behind (carried) and the lane-change decisions; (5) backwards: the lane changes and the NS
rules of both lanes (W = vn + 1 in place) and RES; (6) forwards: the movement (at most one vehicle
of a lane is between its cell and its new one, carried); (7) per vehicle from RES: its new cell and
position, its target, a completed pass and the step's sums.  Steps 2 and 7 are the bridge.

Gaps are capped at ``cap = min(vmax + 1, L - 1)``: every rule compares a gap with a threshold of at
most vmax + 1 (twolane.py's decisions and ``min(v + 1, vmax, gap)``), and no gap exceeds L - 1 (an
empty lane's, as twolane.py counts it), so the capped comparisons are those of the exact gaps.
"""

import os

import numpy as np
from numba import njit, uint64

from nsos import vector_width  # noqa: F401  (before numba: the production vector width)
from nsos import bench
from nsos.kernels.lanes import _ROW, _flags
from nsos.kernels.rules import C_DRAWS, C_PAIRS, C_SUCCESS, C_VSUM, C_VSUM_TRANSIENT
from nsos.kernels.stream import next_draw
from nsos.kernels import twolane
from nsos.kernels.twolane import (C_ON_PASSING, C_PAIRS_PASSING, C_RETURNS, C_VSUM_PASSING, N_COUNTERS_TWOLANE,
                                  initial_state)
from nsos.params import n_vehicles, stream_state, threshold

U8 = np.uint8
#: the parts of a step (``_step``'s ``parts``): the draws, the id <-> cell bridge (steps 2 and 7), the cell passes
DRAWS, BRIDGE, CELLS = 1, 2, 4
ALL = DRAWS | BRIDGE | CELLS


@njit(cache=False, **_ROW)
def _draws(pthr, qthr, S0, S1, FL, N, R):
    """FL[i*R + r] = brake + 2 * lane-change flag of vehicle i in replica r (twolane.step's draw)."""
    for i in range(N):
        row = uint64(i) * R
        for r in range(R):
            rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
            FL[row + r] = _flags(rnd, pthr, qthr, True)


@njit(cache=False)
def _scatter(FL, LOC, FC, IDC, N, R):
    """Each vehicle's flags and id into its cell (a store per vehicle: no vector scatter on AVX2)."""
    for r in range(R):
        for i in range(N):
            c = LOC[r * N + i] * R + r
            FC[c] = FL[i * R + r]
            IDC[c] = i


# The row functions compute in uint8 (casts after each operation, so that LLVM keeps 32 lanes per
# AVX2 vector) and take R as uint64 (offsets row + r stay unsigned: no wrap-around checks).
@njit(cache=False, **_ROW)
def _row_empties(W_r, row, E_w, carry, cap, R):
    """E at one row from the row ahead's (``carry``, updated): 0 where occupied, else carry + 1."""
    for r in range(R):
        n = min(U8(carry[r] + U8(1)), cap)
        e = U8(0) if W_r[row + r] != 0 else n
        carry[r] = e
        E_w[row + r] = e


@njit(cache=False, **_ROW)
def _row_carry(W_r, row, carry, cap, R):
    """The carry of ``_row_empties`` (or of the gaps behind, walking forwards) without storing E."""
    for r in range(R):
        n = min(U8(carry[r] + U8(1)), cap)
        carry[r] = U8(0) if W_r[row + r] != 0 else n


@njit(inline="always")
def _prescan(W, ln, L, R, cap, carry):
    """carry = E at cell 0 of lane ln (from cells cap..0; more cells than cap never change it)."""
    carry[:] = cap
    for x in range(int(cap), -1, -1):
        _row_carry(W, uint64(ln * L + x) * R, carry, cap, R)


@njit(cache=False, **_ROW)
def _row_decide(W_r, FC_r, E_r, LC_w, b0, b1, row0, row1, ahead0, ahead1, lcrow, vmax, cap, R):
    """Rule 2 at position x (rows row0/row1 of the two lanes, ahead*: the rows at x + 1), from the
    configuration at t: LC = 1 (up), 2 (down) or 0; b0/b1 carry the gaps behind, walking forwards."""
    for r in range(R):
        w0 = W_r[row0 + r]
        w1 = W_r[row1 + r]
        g0 = E_r[ahead0 + r]
        g1 = E_r[ahead1 + r]
        c0 = b0[r]
        c1 = b1[r]
        up = (w0 != 0) & ((FC_r[row0 + r] & U8(2)) != 0) & (g0 < min(w0, vmax)) & (w1 == 0) & (g1 > g0) & (c1 >= vmax)
        down = (w1 != 0) & (w0 == 0) & (g0 >= w1) & (c0 >= vmax)
        n0 = min(U8(c0 + U8(1)), cap)
        n1 = min(U8(c1 + U8(1)), cap)
        b0[r] = U8(0) if w0 != 0 else n0
        b1[r] = U8(0) if w1 != 0 else n1
        LC_w[lcrow + r] = U8(up) | U8(U8(down) << U8(1))


@njit(inline="always")
def _changed(w0, w1, lc):
    """(lane 0, lane 1) of one position after the lane change ``lc``: the mover's byte beside."""
    up = lc == 1
    down = lc == 2
    return (w1 if down else (U8(0) if up else w0)), (w0 if up else (U8(0) if down else w1))


@njit(cache=False, **_ROW)
def _row_carry_changed(W_r, LC_r, row0, row1, lcrow, e0, e1, cap, R):
    """The carries of ``_row_drive`` through one position without driving (the wrap's prescan)."""
    for r in range(R):
        p0, p1 = _changed(W_r[row0 + r], W_r[row1 + r], LC_r[lcrow + r])
        n0 = min(U8(e0[r] + U8(1)), cap)
        n1 = min(U8(e1[r] + U8(1)), cap)
        e0[r] = U8(0) if p0 != 0 else n0
        e1[r] = U8(0) if p1 != 0 else n1


@njit(inline="always")
def _drive(w, brake, g, vmax):
    """Rules 1-3 of the vehicle with byte w = v + 1 (or none, w = 0) and gap g: its byte vn + 1."""
    vn = min(min(w, vmax), g)
    vn = U8(vn - min(brake, vn))  # the brake, where vn > 0
    wn = U8(vn + U8(1))
    return wn if w != 0 else U8(0)


@njit(cache=False, **_ROW)
def _row_drive(W_w, FC_r, LC_r, E_r, RES_w, row0, row1, ahead0, ahead1, lcrow, e0, e1, vmax, cap, R):
    """Position x after the lane change, both lanes: rules 1-3 with the gaps carried from x + 1
    (e0/e1, updated); W becomes vn + 1 in place (occupancy kept).  RES at the cells of t: what the
    vehicle there did, vn + 16 * lane change + 64 * (zero gap at t), for the per-vehicle pass."""
    for r in range(R):
        lc = LC_r[lcrow + r]
        p0, p1 = _changed(W_w[row0 + r], W_w[row1 + r], lc)
        k0, k1 = _changed(FC_r[row0 + r], FC_r[row1 + r], lc)
        g0 = e0[r]
        g1 = e1[r]
        d0 = _drive(p0, U8(k0 & U8(1)), g0, vmax)
        d1 = _drive(p1, U8(k1 & U8(1)), g1, vmax)
        W_w[row0 + r] = d0
        W_w[row1 + r] = d1
        n0 = min(U8(g0 + U8(1)), cap)
        n1 = min(U8(g1 + U8(1)), cap)
        e0[r] = U8(0) if p0 != 0 else n0
        e1[r] = U8(0) if p1 != 0 else n1
        # the vehicles of t at x: lane 0's drove in lane 1 if it moved up, lane 1's in lane 0 if down
        o0 = d1 if lc == 1 else d0
        o1 = d0 if lc == 2 else d1
        z0 = U8(E_r[ahead0 + r] == 0) << U8(6)
        z1 = U8(E_r[ahead1 + r] == 0) << U8(6)
        RES_w[row0 + r] = U8(U8(o0 - U8(1)) | U8(U8(lc & U8(1)) << U8(4)) | z0)
        RES_w[row1 + r] = U8(U8(o1 - U8(1)) | U8(U8(lc & U8(2)) << U8(4)) | z1)


@njit(inline="always")
def _flight(w, rem, spd):
    """Rule 4 walking forwards: at most one vehicle of a lane is between its cell and its new one
    (vn <= gap), carried as (cells left, its byte); returns (byte landing here, rem', spd')."""
    occ = w != 0
    rm = U8(w - U8(1)) if occ else U8(rem - U8(1))
    sp = w if occ else spd
    land = (rm == 0) & (sp != 0)
    return (sp if land else U8(0)), rm, (U8(0) if land else sp)


@njit(cache=False, **_ROW)
def _row_flight(W_r, row, rem, spd, R):
    """The carry of ``_row_move`` through one cell without landing (the wrap's prescan)."""
    for r in range(R):
        _, rem[r], spd[r] = _flight(W_r[row + r], rem[r], spd[r])


@njit(cache=False, **_ROW)
def _row_move(W_r, Wn_w, row, rem, spd, R):
    """Cell ``row`` at t+1 (W = the speed + 1 of the vehicle that lands there, else 0)."""
    for r in range(R):
        Wn_w[row + r], rem[r], spd[r] = _flight(W_r[row + r], rem[r], spd[r])


@njit(cache=False)
def _vehicles(L, N, R, RES, E, IDC, LOC, XA, XB, TGT, out):
    """Step 7, vehicle after vehicle: from RES at its cell of t (one load) the new cell and position,
    the target of a move to the passing lane, a completed pass, and the step's sums (twolane.step's
    ``out``) of each replica."""
    for r in range(R):
        vs = 0
        vs1 = 0
        z = 0
        z1 = 0
        up = 0
        passes = 0
        down = 0
        on1 = 0
        for i in range(N):
            k = r * N + i
            c = LOC[k]
            res = np.int64(RES[c * R + r])
            ln = 1 if c >= L else 0
            x = c - ln * L
            vn = res & 15
            moved_up = (res >> 4) & 1
            moved_down = (res >> 5) & 1
            zi = res >> 6
            ln2 = ln ^ (moved_up | moved_down)
            xk = XA[k]
            XB[k] = xk + vn
            # branch-free: lane changes are too frequent and too random for a branch predictor
            tg = TGT[k]
            passes += moved_down & (xk > XA[r * N + tg])
            xa = x + 1 if x + 1 < L else 0
            tx = x + np.int64(E[xa * R + r]) + 1
            tx = tx - L if tx >= L else tx
            TGT[k] = IDC[tx * R + r] if moved_up else tg
            x2 = x + vn
            x2 = x2 - L if x2 >= L else x2
            LOC[k] = ln2 * L + x2
            vs += vn
            vs1 += vn * ln2
            z += zi
            z1 += zi * ln
            up += moved_up
            down += moved_down
            on1 += ln2
        out[r, 0] = vs
        out[r, 1] = vs1
        out[r, 2] = z
        out[r, 3] = z1
        out[r, 4] = up
        out[r, 5] = passes
        out[r, 6] = down
        out[r, 7] = on1


@njit(inline="always")
def _step(L, N, vmax, pthr, qthr, R, cap, W, Wn, FC, E, LC, RES, IDC, FL, LOC, XA, XB, TGT, S0, S1, c0, c1, out, parts):
    """One step of R replicas: W (t) -> Wn (t+1); out[r, :] as twolane.step's ``out``.  ``parts``
    (PARTS' bits) selects what runs: all of it for a step, one group of parts to time it alone."""
    if parts & DRAWS:
        if pthr != 0 or qthr != 0:
            _draws(pthr, qthr, S0, S1, FL, N, uint64(R))
        else:
            FL[:] = 0
    if parts & BRIDGE:
        _scatter(FL, LOC, FC, IDC, N, R)
    if parts & CELLS:
        _cells(L, vmax, R, cap, W, Wn, FC, E, LC, RES, c0, c1)
    if parts & BRIDGE:
        _vehicles(L, N, R, RES, E, IDC, LOC, XA, XB, TGT, out)


@njit(inline="always")
def _cells(L, vmax, R, cap, W, Wn, FC, E, LC, RES, c0, c1):
    """Steps 3-6, the vectorised passes over the cells."""
    cap8 = U8(cap)
    vmax8 = U8(vmax)
    R_ = uint64(R)
    # 3. E of both lanes at t
    for ln in range(2):
        _prescan(W, ln, L, R_, cap8, c0)
        for x in range(L - 1, -1, -1):
            _row_empties(W, uint64(ln * L + x) * R_, E, c0, cap8, R_)
    # 4. the lane-change decisions, from x = 0 on, the gaps behind carried from the ring's end
    c0[:] = cap8
    c1[:] = cap8
    for x in range(L - 1 - cap, L):
        _row_carry(W, uint64(x) * R_, c0, cap8, R_)
        _row_carry(W, uint64(L + x) * R_, c1, cap8, R_)
    for x in range(L):
        xa = x + 1 if x + 1 < L else 0
        _row_decide(W, FC, E, LC, c0, c1, uint64(x) * R_, uint64(L + x) * R_, uint64(xa) * R_, uint64(L + xa) * R_,
                    uint64(x) * R_, vmax8, cap8, R_)
    # 5. the lane changes and the NS rules in each lane, from the ring's end backwards (W = vn + 1)
    c0[:] = cap8
    c1[:] = cap8
    for x in range(cap, -1, -1):
        _row_carry_changed(W, LC, uint64(x) * R_, uint64(L + x) * R_, uint64(x) * R_, c0, c1, cap8, R_)
    for x in range(L - 1, -1, -1):
        xa = x + 1 if x + 1 < L else 0
        _row_drive(W, FC, LC, E, RES, uint64(x) * R_, uint64(L + x) * R_, uint64(xa) * R_, uint64(L + xa) * R_,
                   uint64(x) * R_, c0, c1, vmax8, cap8, R_)
    # 6. the movement, forwards, the vehicles in flight carried from the ring's end
    for ln in range(2):
        c0[:] = 0
        c1[:] = 0
        for x in range(max(L - vmax, 0), L):
            _row_flight(W, uint64(ln * L + x) * R_, c0, c1, R_)
        for x in range(L):
            _row_move(W, Wn, uint64(ln * L + x) * R_, c0, c1, R_)


@njit(cache=False)
def _final_zeros(L, W, R, r, ln):
    z = 0
    for x in range(L):
        xa = x + 1 if x + 1 < L else 0
        z += (W[(ln * L + x) * R + r] != 0) & (W[(ln * L + xa) * R + r] != 0)
    return z


@njit(cache=False)
def new_state(L, N, vmax, S0in, S1in):
    """The arrays of R = len(S0in) replicas at t = 0 (twolane.initial_state per replica) and their
    streams; the first two are W and Wn, the buffers a step swaps."""
    R = S0in.shape[0]
    S0 = S0in.copy()
    S1 = S1in.copy()
    n = max(N, 1) * R
    W = np.zeros(2 * L * R, np.uint8)
    Wn = np.zeros(2 * L * R, np.uint8)
    FC = np.zeros(2 * L * R, np.uint8)
    E = np.zeros(2 * L * R, np.uint8)
    LC = np.zeros(L * R, np.uint8)
    RES = np.zeros(2 * L * R, np.uint8)
    IDC = np.zeros(2 * L * R, np.int32)
    FL = np.zeros(n, np.uint8)
    LOC = np.zeros(n, np.int64)
    XA = np.zeros(n, np.int64)
    XB = np.zeros(n, np.int64)
    TGT = np.zeros(n, np.int64)
    pos = np.zeros((2, max(N, 1)), np.int64)
    vid = np.zeros((2, max(N, 1)), np.int64)
    cnt = np.zeros(2, np.int64)
    v = np.zeros(N, np.int64)
    X = np.zeros(N, np.int64)
    target = np.zeros(N, np.int64)
    for r in range(R):
        S0[r], S1[r] = initial_state(L, N, S0[r], S1[r], pos, vid, cnt, v, X, target)
        for ln in range(2):
            for k in range(cnt[ln]):
                i = vid[ln, k]
                W[(ln * L + pos[ln, k]) * R + r] = 1
                LOC[r * N + i] = ln * L + pos[ln, k]
                XA[r * N + i] = X[i]
                TGT[r * N + i] = i
    return W, Wn, FC, E, LC, RES, IDC, FL, LOC, XA, XB, TGT, S0, S1


@njit(cache=False)
def advance(L, N, vmax, pthr, qthr, steps, discard, state, counters, parts):
    """``steps`` steps of ``state`` (new_state's), counters[r, :] accumulated as
    twolane.run_replica does when parts = ALL (without the final configuration's pairs)."""
    W, Wn, FC, E, LC, RES, IDC, FL, LOC, XA, XB, TGT, S0, S1 = state
    R = S0.shape[0]
    cap = min(vmax + 1, L - 1)
    c0 = np.zeros(R, np.uint8)
    c1 = np.zeros(R, np.uint8)
    out = np.zeros((R, 8), np.int64)
    swaps = 0
    for t in range(1, steps + 1):
        _step(L, N, vmax, pthr, qthr, R, cap, W, Wn, FC, E, LC, RES, IDC, FL, LOC, XA, XB, TGT, S0, S1, c0, c1, out,
              parts)
        if parts & CELLS:
            W, Wn = Wn, W
            swaps += 1
        if parts & BRIDGE:
            XA, XB = XB, XA
        for r in range(R):
            if t - 1 > discard:
                counters[r, C_PAIRS] += out[r, 2]
                counters[r, C_PAIRS_PASSING] += out[r, 3]
            if t > discard:
                counters[r, C_VSUM] += out[r, 0]
                counters[r, C_VSUM_PASSING] += out[r, 1]
                counters[r, C_DRAWS] += out[r, 4]
                counters[r, C_SUCCESS] += out[r, 5]
                counters[r, C_RETURNS] += out[r, 6]
                counters[r, C_ON_PASSING] += out[r, 7]
            elif t < discard:
                counters[r, C_VSUM_TRANSIENT] += out[r, 0]
    if swaps % 2:  # the state's buffers keep their roles: W holds the configuration
        Wn[:] = W
    if parts & BRIDGE and steps % 2:
        XB[:] = XA
    return W if swaps % 2 == 0 else Wn


@njit(cache=False)
def run_group(L, N, vmax, pthr, qthr, steps, discard, S0in, S1in, counters):
    """R = len(S0in) replicas of one point (N vehicles each) for ``steps`` steps: counters[r, :]
    (N_COUNTERS_TWOLANE) bit-identical to twolane.run_replica with the stream (S0in[r], S1in[r])."""
    R = S0in.shape[0]
    state = new_state(L, N, vmax, S0in, S1in)
    counters[:, :] = 0
    W = advance(L, N, vmax, pthr, qthr, steps, discard, state, counters, ALL)
    for r in range(R):
        z0 = _final_zeros(L, W, R, r, 0)
        z1 = _final_zeros(L, W, R, r, 1)
        counters[r, C_PAIRS] += z0 + z1
        counters[r, C_PAIRS_PASSING] += z1


#: points of the bit-identity check: (L, N, vmax, p, q, steps, discard, replicas); small rings, lone
#: vehicles, N > L (both lanes full at the start), p = q = 0
CHECKS = ((50, 10, 5, 0.25, 0.25, 200, 100, 3), (100, 60, 5, 0.25, 0.5, 300, 100, 5), (100, 150, 3, 0.1, 1.0, 300, 100, 4),
          (30, 29, 5, 0.0, 0.3, 200, 50, 3), (8, 5, 5, 0.3, 0.7, 200, 50, 4), (100, 30, 5, 0.0, 0.0, 100, 20, 2),
          (bench.L, 170, bench.VMAX, bench.P_BRAKE, 0.25, 400, 200, 7))
R_CELLS = int(os.environ.get("R_CELLS", 128))  # replicas of a cell-row group: four AVX2 vectors of bytes per row (32, 64: slower cell passes)


def streams(L, N, vmax, p, q, R):
    st = [stream_state(L, N, vmax, p, q, s) for s in range(R)]
    return np.array([a for a, _ in st], np.uint64), np.array([b for _, b in st], np.uint64)


def identical(L, N, vmax, p, q, steps, discard, R):
    """Whether every replica's counters equal twolane.run_replica's."""
    S0, S1 = streams(L, N, vmax, p, q, R)
    c = np.zeros((R, N_COUNTERS_TWOLANE), np.int64)
    run_group(L, N, vmax, threshold(p), threshold(q), steps, discard, S0, S1, c)
    ref = np.zeros_like(c)
    for r in range(R):
        twolane.run_replica(L, N, vmax, threshold(p), threshold(q), steps, discard, S0[r], S1[r], ref[r],
                            np.zeros(0, np.int64), 0)
    return bool((c == ref).all())


def cells_call(rho, q, steps, R=R_CELLS, parts=ALL):
    """(fn, N): fn advances R replicas ``steps`` steps; with parts != ALL from a state that the whole
    step has advanced ``steps`` steps first (a stationary-like configuration to time the parts on)."""
    L, vmax, p = bench.L, bench.VMAX, bench.P_BRAKE
    N = n_vehicles(L, rho)
    S0, S1 = streams(L, N, vmax, p, q, R)
    c = np.zeros((R, N_COUNTERS_TWOLANE), np.int64)
    if parts == ALL:
        return (lambda: run_group(L, N, vmax, threshold(p), threshold(q), steps, steps // 2, S0, S1, c)), N
    state = new_state(L, N, vmax, S0, S1)
    advance(L, N, vmax, threshold(p), threshold(q), steps, steps, state, c, ALL)
    return (lambda: advance(L, N, vmax, threshold(p), threshold(q), steps, steps, state, c, parts)), N


def main(steps=2000, repeats=5):
    import os
    import statistics

    if os.environ.get("CPU"):
        bench.pin_to_cpu(int(os.environ["CPU"]))
    ok = [identical(*a) for a in CHECKS]
    print(f"cell rows vs kernels.twolane.run_replica, counters bit for bit: {sum(ok)}/{len(ok)} points identical")
    budget = bench.TWOLANE_BUDGET
    print(f"ns per vehicle-update, paired runs (L = {bench.L}, vmax = {bench.VMAX}, p = {bench.P_BRAKE}, {steps} steps, "
          f"one thread): the two-lane road as vehicle lists (kernels.twolane, {bench.TWOLANE_REPLICAS} replicas), as "
          f"cell rows ({R_CELLS} replicas across SIMD lanes), NSOS SoA ({bench.LANES} lanes); budget two-lane / NSOS "
          f"<= {budget:g}")
    print(f"{'q':>5} {'rho':>5} {'lists':>7} {'cells':>7} {'NSOS':>6} {'lists/NSOS':>11} {'cells/NSOS':>11}")
    ratios = []
    for q in (0.0, 0.25):
        for rho in bench.RHOS:
            lists, N = bench.twolane_call(rho, q, steps)
            cells, _ = cells_call(rho, q, steps)
            one = bench.group_call(rho, q, steps, bench.LANES)[0]
            ts = bench.paired_times([lists, cells, one], repeats)
            ns = [statistics.median(t) * 1e9 / (N * k * steps) for t, k in zip(ts, (bench.TWOLANE_REPLICAS, R_CELLS,
                                                                                    bench.LANES))]
            ratios.append(ns[1] / ns[2])
            print(f"{q:>5.2f} {rho:>5.2f} {ns[0]:>7.2f} {ns[1]:>7.2f} {ns[2]:>6.2f} {ns[0] / ns[2]:>11.2f} "
                  f"{ns[1] / ns[2]:>11.2f}", flush=True)
    print(f"median cells / NSOS (q = 0.25): {statistics.median(ratios[len(bench.RHOS):]):.2f}")
    print("the cell rows' step in parts (q = 0.25, each part alone on a configuration the whole step has advanced), "
          "paired with NSOS SoA, ns per vehicle-update and as a multiple of NSOS:")
    print(f"{'rho':>5} {'draws':>7} {'cells':>7} {'bridge':>7} {'NSOS':>6} {'draws+cells':>12} {'bridge':>7}")
    for rho in bench.RHOS:
        fns = [cells_call(rho, 0.25, steps, parts=k)[0] for k in (DRAWS, CELLS, BRIDGE)]
        one, N = bench.group_call(rho, 0.25, steps, bench.LANES)[:2]
        ts = bench.paired_times(fns + [one], repeats)
        ns = [statistics.median(t) * 1e9 / (N * R_CELLS * steps) for t in ts[:3]]
        nsos = statistics.median(ts[3]) * 1e9 / (N * bench.LANES * steps)
        print(f"{rho:>5.2f} {ns[0]:>7.2f} {ns[1]:>7.2f} {ns[2]:>7.2f} {nsos:>6.2f} {(ns[0] + ns[1]) / nsos:>12.2f} "
              f"{ns[2] / nsos:>7.2f}", flush=True)
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main(*(int(a) for a in sys.argv[1:2])))
