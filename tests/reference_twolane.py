"""An independent, slow, pure-Python implementation of the two-lane road (docs/model.md, "The two-lane
road"), for step-by-step comparison with ``nsos.kernels.twolane``.

It shares only the specification with the kernel: the random stream and initial sampler of
``reference.py``, and an occupancy grid of both lanes (cell scans) in place of the kernel's sorted
per-lane lists and merges.
"""

from reference import Xoroshiro128Plus, initial_positions


def _scan(occ, lane, x, L, direction):
    """Empty cells from x (exclusive) in ``direction`` (+1 ahead, -1 behind) up to the next vehicle
    of ``lane`` (L - 1 when the lane holds no other vehicle)."""
    for d in range(1, L):
        if occ[lane][(x + direction * d) % L] is not None:
            return d - 1
    return L - 1


def initial_state(L, N, rng):
    """Driving lane first (the NS model's cells when N <= L, every cell otherwise), the rest on
    random cells of the passing lane; ids in ring order, driving lane first."""
    if N <= L:
        cars = [(x, 0) for x in initial_positions(L, N, rng)]
    else:
        cars = [(x, 0) for x in range(L)] + [(x, 1) for x in initial_positions(L, N - L, rng)]
    return {"x": [c[0] for c in cars], "lane": [c[1] for c in cars], "v": [0] * N,
            "target": list(range(N)), "ahead": [0] * N}


def step(L, vmax, pthr, qthr, s, rng, p0thr=None, cruise=False):
    """One step in place; returns the number of passes completed.  ``p0thr``: the braking threshold
    of a vehicle standing at the start of the step (slow-to-start; None: ``pthr``, the NS braking)."""
    N = len(s["x"])
    x, lane, v, target, ahead = s["x"], s["lane"], s["v"], s["target"], s["ahead"]
    p0thr = pthr if p0thr is None else p0thr
    brake, flag = [False] * N, [False] * N
    if pthr != 0 or qthr != 0 or p0thr != 0:
        for i in range(N):
            r = rng.next()
            brake[i] = (r >> 32) < (p0thr if v[i] == 0 else pthr) and not (cruise and v[i] == vmax)
            flag[i] = (r & 0xFFFFFFFF) < qthr
    occ = [[None] * L, [None] * L]
    for i in range(N):
        assert occ[lane[i]][x[i]] is None, "two vehicles in one cell"
        occ[lane[i]][x[i]] = i
    move = [False] * N
    for i in range(N):
        ln, o = lane[i], 1 - lane[i]
        g = _scan(occ, ln, x[i], L, +1)
        free = occ[o][x[i]] is None
        go, gb = _scan(occ, o, x[i], L, +1), _scan(occ, o, x[i], L, -1)
        if ln == 0:
            move[i] = flag[i] and g < min(v[i] + 1, vmax) and free and go > g and gb >= vmax
            if move[i]:
                # the pass opens on the vehicle g + 1 cells ahead (itself when alone in the lane);
                # ahead[i] follows how far it is ahead, step by step, whatever lane it drives in
                target[i] = occ[0][(x[i] + g + 1) % L]
                ahead[i] = g + 1
        else:
            move[i] = free and go >= v[i] + 1 and gb >= vmax
    passes = sum(1 for i in range(N) if move[i] and lane[i] == 1 and ahead[i] < 0)
    for i in range(N):
        if move[i]:
            lane[i] = 1 - lane[i]
    occ = [[None] * L, [None] * L]
    for i in range(N):
        occ[lane[i]][x[i]] = i
    new_v = []
    for i in range(N):
        w = min(v[i] + 1, vmax, _scan(occ, lane[i], x[i], L, +1))
        if brake[i]:
            w = max(w - 1, 0)
        new_v.append(w)
    for i in range(N):
        ahead[i] += new_v[target[i]] - new_v[i]
    for i in range(N):
        v[i] = new_v[i]
        x[i] = (x[i] + new_v[i]) % L
    return passes


def run(L, N, vmax, pthr, qthr, steps, s0, s1, p0thr=None, cruise=False):
    """[(x, v, lane, passes)] by vehicle id for t = 0..steps (passes of t = 0: 0)."""
    rng = Xoroshiro128Plus(s0, s1)
    s = initial_state(L, N, rng)
    out = [(list(s["x"]), list(s["v"]), list(s["lane"]), 0)]
    for _ in range(steps):
        k = step(L, vmax, pthr, qthr, s, rng, p0thr, cruise)
        out.append((list(s["x"]), list(s["v"]), list(s["lane"]), k))
    return out
