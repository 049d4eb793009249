"""The two-lane road: a ring of L cells with a driving lane (0) and a passing lane (1), the NS rules
in each lane and an asymmetric lane change before them (docs/model.md, "The two-lane road").

State of one replica: per lane the positions ``pos[lane, :cnt[lane]]`` in ascending order with the
ids ``vid`` of the vehicles there; per vehicle id its speed ``v``, unwrapped position ``X`` (cells
driven plus the start cell), the id ``target`` of the vehicle that hindered its last move to the
passing lane with the lap offset ``lap`` that makes ``X[target] - X[i] + lap[i]`` the distance that
vehicle is ahead of it along the ring (a multiple of L: both positions count whole laps), and its
random flags of the step.

One step, every decision taken from the configuration at t:

1. one 64-bit draw per vehicle, in id order: bits 32..63 against p decide the braking, bits 0..31
   against q the lane-change flag (the NSOS stream's layout, ``stream.py``; no draw at p = q = 0);
2. lane change, in parallel: a driving-lane vehicle with the flag moves to the passing lane when it
   is hindered (gap < rule 1's velocity, ``decisions.accelerate``), the passing lane offers a
   larger gap ahead, the cell beside it is empty and the passing lane's gap behind it is at least vmax; a passing-lane vehicle returns
   when the cell beside it is empty, the driving lane's gap ahead is at least v + 1 and its gap
   behind at least vmax.  A move only ever fills the empty cell beside a vehicle, so no two moves
   can collide;
3. the NS rules in each lane (the gaps after the lane change, the brake flag of step 1).

Vehicles start in the driving lane, every vehicle as the NS model's (``stream.init_positions``);
with q = 0 nobody changes lane and the run is the NS model's, bit for bit.  Ids keep their initial
ring order, which is the NS kernels' slot order, so vehicle j draws the NS model's j-th number.
"""

import numpy as np
from numba import njit, prange

from .counters import C_PAIRS, N_COUNTERS, count_step
from .decisions import I64, accelerate, brake_threshold, brakes, draws_nothing, drive, overtakes
from .stream import init_positions, next_draw

# Counter slots beyond counters.py's (which keep their meaning: C_DRAWS counts the moves to the passing
# lane, C_SUCCESS the completed passes, C_PAIRS the adjacent pairs of both lanes).
C_VSUM_PASSING = N_COUNTERS  # sum of v over the passing lane in the sampled steps
C_ON_PASSING = N_COUNTERS + 1  # vehicles on the passing lane, summed over the sampled steps
C_PAIRS_PASSING = N_COUNTERS + 2  # the passing lane's share of C_PAIRS
C_RETURNS = N_COUNTERS + 3  # moves back to the driving lane in the sampled steps
N_COUNTERS_TWOLANE = N_COUNTERS + 4


@njit(inline="always")
def _ahead(pos, lane, k, n, L):
    """Position of the vehicle ahead of index k in its lane (unwrapped past the ring's end)."""
    return pos[lane, k + 1] if k + 1 < n else pos[lane, 0] + L


@njit(cache=True)
def initial_state(L, N, s0, s1, pos, vid, cnt, v, X, target, lap):
    """Every vehicle in the driving lane where it fits (N <= L: the NS model's random cells), the
    rest (N > L) in the passing lane on random cells; v = 0.  Returns the advanced stream."""
    n0 = min(N, L)
    x = np.empty(n0, np.int64)
    if N <= L:
        s0, s1 = init_positions(L, N, s0, s1, x)
    else:
        for i in range(L):
            x[i] = i
    for k in range(n0):
        pos[0, k] = x[k]
        vid[0, k] = k
    cnt[0] = n0
    cnt[1] = N - n0
    if N > L:
        y = np.empty(N - L, np.int64)
        s0, s1 = init_positions(L, N - L, s0, s1, y)
        for k in range(N - L):
            pos[1, k] = y[k]
            vid[1, k] = L + k
    for i in range(N):
        v[i] = 0
        X[i] = 0
        target[i] = i  # no open pass: X[i] - X[i] + 0 is never < 0
        lap[i] = 0
    for ln in range(2):
        for k in range(cnt[ln]):
            X[vid[ln, k]] = pos[ln, k]
    return s0, s1


@njit(inline="always")
def _beside(pos, o, m, x, a, L):
    """(cell beside x empty, gap ahead, gap behind) in lane ``o`` (m vehicles), a = the index of its
    first vehicle at or ahead of x."""
    if m == 0:
        return True, L - 1, L - 1
    xa = pos[o, a] if a < m else pos[o, 0] + L
    xb = pos[o, a - 1] if a > 0 else pos[o, m - 1] - L
    return xa != x, xa - x - 1, x - xb - 1


@njit(inline="always")
def _decide_up(L, vmax, pos, vid, cnt, v, X, flag, move, target, lap):
    """Step 2 for the driving lane: (its zero gaps at t, moves to the passing lane).  Only a flagged,
    hindered vehicle looks at the passing lane (a binary search), the others stay.  A mover opens a
    pass on the vehicle ahead of it, g + 1 cells ahead along the ring (itself when alone)."""
    n = cnt[0]
    m = cnt[1]
    zeros = 0
    moves = 0
    for k in range(n):
        x = pos[0, k]
        g = _ahead(pos, 0, k, n, L) - x - 1
        zeros += g == 0
        i = vid[0, k]
        cand = (flag[i] != 0) & (g < accelerate(I64, v[i], vmax))
        mv = False
        if cand:
            a = np.searchsorted(pos[1, :m], x)
            free, go, gb = _beside(pos, 1, m, x, a, L)
            mv = free and go > g and gb >= vmax
            if mv:
                j = vid[0, k + 1] if k + 1 < n else vid[0, 0]
                target[i] = j
                lap[i] = g + 1 - (X[j] - X[i])
        move[i] = mv
        moves += mv
    return zeros, moves


@njit(inline="always")
def _decide_down(L, vmax, pos, vid, cnt, v, move):
    """Step 2 for the passing lane: (its zero gaps at t, moves back); walks the driving lane once."""
    n = cnt[1]
    m = cnt[0]
    a = 0
    zeros = 0
    moves = 0
    for k in range(n):
        x = pos[1, k]
        g = _ahead(pos, 1, k, n, L) - x - 1
        zeros += g == 0
        i = vid[1, k]
        while a < m and pos[0, a] < x:
            a += 1
        free, go, gb = _beside(pos, 0, m, x, a, L)
        mv = free and go >= v[i] + 1 and gb >= vmax
        move[i] = mv
        moves += mv
    return zeros, moves


@njit(inline="always")
def _merge(pos, vid, cnt, move, npos, nvid, ncnt, ln):
    """Lane ``ln`` after the lane change: its stayers and the other lane's movers, in position order."""
    o = 1 - ln
    n = cnt[ln]
    m = cnt[o]
    a = 0
    b = 0
    c = 0
    while True:
        while a < n and move[vid[ln, a]] != 0:
            a += 1
        while b < m and move[vid[o, b]] == 0:
            b += 1
        if a >= n and b >= m:
            break
        if b >= m or (a < n and pos[ln, a] < pos[o, b]):
            npos[ln, c] = pos[ln, a]
            nvid[ln, c] = vid[ln, a]
            a += 1
        else:
            npos[ln, c] = pos[o, b]
            nvid[ln, c] = vid[o, b]
            b += 1
        c += 1
    ncnt[ln] = c


@njit(inline="always")
def _drive(L, vmax, npos, nvid, n, v, X, brake, pos, vid, ln):
    """Step 3 in lane ``ln`` (from npos/nvid, n vehicles) into pos/vid, rotated so that the
    positions stay ascending in [0, L); returns the lane's sum of new speeds."""
    vs = 0
    if n == 0:
        return vs
    x0_old = npos[ln, 0]
    for k in range(n):
        x = npos[ln, k]
        xl = npos[ln, k + 1] if k + 1 < n else x0_old + L
        g = xl - x - 1
        i = nvid[ln, k]
        vn = drive(I64, accelerate(I64, v[i], vmax), g, brake[i] != 0)
        v[i] = vn
        X[i] += vn
        npos[ln, k] = x + vn
        vs += vn
    # order is kept within a lane, so the vehicles that crossed the ring's end are a suffix
    w = n
    while w > 0 and npos[ln, w - 1] >= L:
        w -= 1
    c = 0
    for k in range(w, n):
        pos[ln, c] = npos[ln, k] - L
        vid[ln, c] = nvid[ln, k]
        c += 1
    for k in range(w):
        pos[ln, c] = npos[ln, k]
        vid[ln, c] = nvid[ln, k]
        c += 1
    return vs


@njit(inline="always")
def step(L, N, kp, state, s0, s1):
    """One step of the two-lane road in place; ``state`` is :func:`_state`'s tuple (inlined into the
    replica loops: a call would build the tuple at every step).  Its ``out``
    (int64[8]) receives: sum of new v, its passing-lane part, zero gaps at t (both lanes), their
    passing-lane part, moves to the passing lane, completed passes, moves back, vehicles on the
    passing lane at t+1.  Returns the stream."""
    pos, vid, cnt, npos, nvid, ncnt, v, X, target, lap, brake, flag, move, out = state
    vmax = kp.vmax
    use_rng = not draws_nothing(kp)
    for i in range(N):
        if use_rng:
            r, s0, s1 = next_draw(s0, s1)
            brake[i] = brakes(r, brake_threshold(v[i], kp))  # v[i]: the velocity at t
            flag[i] = overtakes(r, kp.q)
        else:
            brake[i] = 0
            flag[i] = 0
    z0, up = _decide_up(L, vmax, pos, vid, cnt, v, X, flag, move, target, lap)
    z1, down = _decide_down(L, vmax, pos, vid, cnt, v, move)
    passes = 0
    if down > 0:
        # a pass is complete when the vehicle returns ahead of the one that hindered it, judged on
        # their lap-corrected distance along the ring (whichever lane that vehicle is in now)
        for k in range(cnt[1]):
            i = vid[1, k]
            if move[i] != 0 and X[target[i]] - X[i] + lap[i] < 0:
                passes += 1
    if up + down > 0:
        _merge(pos, vid, cnt, move, npos, nvid, ncnt, 0)
        _merge(pos, vid, cnt, move, npos, nvid, ncnt, 1)
    else:
        for ln in range(2):
            ncnt[ln] = cnt[ln]
            for k in range(cnt[ln]):
                npos[ln, k] = pos[ln, k]
                nvid[ln, k] = vid[ln, k]
    vs0 = _drive(L, vmax, npos, nvid, ncnt[0], v, X, brake, pos, vid, 0)
    vs1 = _drive(L, vmax, npos, nvid, ncnt[1], v, X, brake, pos, vid, 1)
    cnt[0] = ncnt[0]
    cnt[1] = ncnt[1]
    out[0] = vs0 + vs1
    out[1] = vs1
    out[2] = z0 + z1
    out[3] = z1
    out[4] = up
    out[5] = passes
    out[6] = down
    out[7] = cnt[1]
    return s0, s1


@njit(inline="always")
def _zero_gaps(L, pos, cnt, ln):
    z = 0
    n = cnt[ln]
    for k in range(n):
        z += _ahead(pos, ln, k, n, L) - pos[ln, k] - 1 == 0
    return z


@njit(inline="always")
def _state(L, N):
    """Zeroed state and scratch arrays of one replica: (pos, vid, cnt, npos, nvid, ncnt, v, X, target,
    lap, brake, flag, move, out)."""
    cap = max(N, 1)
    return (np.zeros((2, cap), np.int64), np.zeros((2, cap), np.int64), np.zeros(2, np.int64),
            np.zeros((2, cap), np.int64), np.zeros((2, cap), np.int64), np.zeros(2, np.int64),
            np.zeros(N, np.int64), np.zeros(N, np.int64), np.zeros(N, np.int64), np.zeros(N, np.int64),
            np.zeros(N, np.uint8), np.zeros(N, np.uint8), np.zeros(N, np.uint8), np.zeros(8, np.int64))


@njit(cache=True)
def run_replica(L, N, kp, steps, discard, s0, s1, counters, series, series_every):
    """One replica for ``steps`` steps from the initial state: ``counters`` (N_COUNTERS_TWOLANE)
    accumulated over the sampled steps as rules.run_replica does, and the decimated series of the
    summed speeds when ``series_every > 0``."""
    state = _state(L, N)
    pos, vid, cnt, npos, nvid, ncnt, v, X, target, lap, brake, flag, move, out = state
    s0, s1 = initial_state(L, N, s0, s1, pos, vid, cnt, v, X, target, lap)
    for c in range(N_COUNTERS_TWOLANE):
        counters[c] = 0
    if series_every > 0 and series.shape[0] > 0:
        series[0] = v.sum()  # the start's speeds
    for t in range(1, steps + 1):
        s0, s1 = step(L, N, kp, state, s0, s1)
        count_step(counters, t, discard, out[0], out[2], out[4], out[5])
        if t - 1 > discard:
            counters[C_PAIRS_PASSING] += out[3]
        if t > discard:
            counters[C_VSUM_PASSING] += out[1]
            counters[C_RETURNS] += out[6]
            counters[C_ON_PASSING] += out[7]
        if series_every > 0 and t % series_every == 0:
            k = t // series_every
            if k < series.shape[0]:
                series[k] = out[0]
    z0 = _zero_gaps(L, pos, cnt, 0)
    z1 = _zero_gaps(L, pos, cnt, 1)
    counters[C_PAIRS] += z0 + z1  # the final configuration, t = steps
    counters[C_PAIRS_PASSING] += z1
    return s0, s1


@njit(cache=True, parallel=True)
def run_batch(L, Ns, kp, steps, discard, S0, S1, counters):
    """Replica r (N = Ns[r], stream (S0[r], S1[r])) into counters[r]; each replica owns its stream,
    so the result does not depend on how replicas are batched or on the thread count."""
    empty = np.zeros(0, np.int64)
    for r in prange(Ns.shape[0]):
        run_replica(L, Ns[r], kp, steps, discard, S0[r], S1[r], counters[r], empty, 0)


@njit(cache=True)
def run_record(L, N, kp, steps, s0, s1, xs, vs, lanes, passes):
    """Every step of one replica, by vehicle id: position, speed and lane (row 0: the initial
    state), and the completed passes of each step (``passes[t]``)."""
    state = _state(L, N)
    pos, vid, cnt, npos, nvid, ncnt, v, X, target, lap, brake, flag, move, out = state
    s0, s1 = initial_state(L, N, s0, s1, pos, vid, cnt, v, X, target, lap)
    for t in range(steps + 1):
        if t > 0:
            s0, s1 = step(L, N, kp, state, s0, s1)
            passes[t] = out[5]
        for ln in range(2):
            for k in range(cnt[ln]):
                i = vid[ln, k]
                xs[t, i] = pos[ln, k]
                vs[t, i] = v[i]
                lanes[t, i] = ln
    return s0, s1
