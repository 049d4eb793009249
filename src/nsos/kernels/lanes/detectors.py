"""The lanes' loop detectors (``record_lanes``): ``counters.record_ring`` for every replica and
reading, reading only the vehicles a step brings to each site, from a calendar queue of looks."""

import numpy as np
from numba import njit, uint64

from ..counters import D_OCC, D_PASS, D_STOPPED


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
