"""An independent, slow, pure-Python implementation of the NS/NSOS rules (docs/model.md).

It shares nothing with ``nsos.kernels`` except the specification: its own xoroshiro128+, its own
initial-state sampler, and an occupancy-set collision check in place of the kernel's
nearest-vehicle logic.  Used to check the numba kernels step by step.
"""

M64 = (1 << 64) - 1


class Xoroshiro128Plus:
    def __init__(self, s0: int, s1: int):
        self.s0, self.s1 = int(s0), int(s1)

    def next(self) -> int:
        s0, s1 = self.s0, self.s1
        r = (s0 + s1) & M64
        s1 ^= s0
        self.s0 = (((s0 << 24) | (s0 >> 40)) & M64) ^ s1 ^ ((s1 << 16) & M64)
        self.s1 = ((s1 << 37) | (s1 >> 27)) & M64
        return r


def initial_positions(L, N, rng):
    """Knuth's selection sampling, as specified: cell i is taken with probability need/(L-i)."""
    xs, need = [], N
    for i in range(L):
        u = (rng.next() >> 11) / float(1 << 53)
        if (L - i) * u < need:
            xs.append(i)
            need -= 1
            if need == 0:
                break
    return xs


def initial_state(L, N, vmax, start, rng):
    """The start configurations as docs/model.md states them: random (selection sampling, v = 0),
    homogeneous (cell floor(j L / N), moving at min(vmax, gap)), jam (cells 0 .. N-1 at rest)."""
    if start == "random":
        return initial_positions(L, N, rng), [0] * N
    if start == "homogeneous":
        x = [j * L // N for j in range(N)]
        return x, [min(vmax, (x[(j + 1) % N] - x[j] - 1) % L) for j in range(N)]
    if start == "jam":
        return list(range(N)), [0] * N
    raise ValueError(start)


def step(L, vmax, pthr, qthr, x, v, rng, rule="headway", p0thr=None, cruise=False):
    """One step of the rules; returns (x', v', overtaker flags, success flags) (flags by old slot).
    ``rule`` is the reading of the failure branch of rule 2(II) (docs/model.md); ``p0thr`` the
    braking threshold of a vehicle standing at t (slow-to-start; None: pthr); ``cruise``: a vehicle
    moving at vmax at t never brakes at random (cruise control; its draw is still made)."""
    N = len(x)
    p0thr = pthr if p0thr is None else p0thr
    use_rng = pthr != 0 or qthr != 0 or p0thr != 0
    brake, ov = [False] * N, [False] * N
    for j in range(N):
        if use_rng:
            r = rng.next()
            brake[j] = (r >> 32) < (p0thr if v[j] == 0 else pthr) and not (cruise and v[j] == vmax)
            ov[j] = qthr != 0 and (r & 0xFFFFFFFF) < qthr and 1 <= j <= N - 2
    new_v = [None] * N
    succ = [False] * N
    for j in range(N):  # ordinary vehicles: NS rules (1)-(3)
        if not ov[j]:
            gap = (x[(j + 1) % N] - x[j] - 1) % L
            w = min(v[j] + 1, vmax, gap)
            if brake[j]:
                w = max(w - 1, 0)
            new_v[j] = w
    for j in range(N - 2, 0, -1):  # overtakers, front of each chain first
        if not ov[j]:
            continue
        lead = j + 1
        h = (x[lead] - x[j]) % L or L
        vl = new_v[lead]
        v1 = min(v[j] + 1, vmax)
        occupied = {(x[i] + new_v[i]) % L for i in range(N) if new_v[i] is not None}
        target = (x[j] + h + vl + 1) % L
        if v1 > h + vl and not succ[lead] and target not in occupied:
            new_v[j] = h + vl + 1
            succ[j] = True
        else:
            a = 2 if succ[lead] else 1
            if rule == "headway":  # to the cell behind the leader's new cell (behind the passed one)
                w = min(h + vl - a, v1)
            elif rule == "gap":  # the printed formula with d = h - 1 empty cells
                w = max(0, min(h - 1 + vl - a, v1))
            elif rule == "ns-failure":  # as an ordinary vehicle
                w = min(h - 1, v1)
            else:
                raise ValueError(rule)
            if brake[j]:
                w = max(w - 1, 0)
            new_v[j] = w
    nx = [(x[j] + new_v[j]) % L for j in range(N)]
    nv = list(new_v)
    for j in range(1, N - 1):
        if succ[j]:
            nx[j], nx[j + 1] = nx[j + 1], nx[j]
            nv[j], nv[j + 1] = nv[j + 1], nv[j]
    return nx, nv, ov, succ


def run(L, N, vmax, pthr, qthr, steps, s0, s1, rule="headway", p0thr=None, start="random", cruise=False):
    """Trajectory [(x, v, ov, succ)] for t = 1..steps, after the initial (x, v) at t = 0."""
    rng = Xoroshiro128Plus(s0, s1)
    x, v = initial_state(L, N, vmax, start, rng)
    out = [(list(x), list(v), [False] * N, [False] * N)]
    for _ in range(steps):
        x, v, ov, su = step(L, vmax, pthr, qthr, x, v, rng, rule, p0thr, cruise)
        out.append((list(x), list(v), ov, su))
    return out
