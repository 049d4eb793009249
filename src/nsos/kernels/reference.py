"""A plain reference implementation of the NS/NSOS step, for speed comparisons only.

Straightforward numba: numba's global ``np.random`` for every vehicle, the rules of
``decisions`` (rule 1, 2(I) and 3) and rule 2(II) written as in docs/model.md, without any layout
tricks.  It is *not* reproducible across thread counts and is
never used for results; ``nsos bench`` times it next to the production kernels.
"""

import numpy as np
from numba import njit

from .decisions import I64, accelerate, drive


@njit(cache=True)
def run(L, N, vmax, p, q, steps, discard, seed):
    np.random.seed(seed)
    cells = np.random.permutation(L)[:N]
    x = np.sort(cells).astype(np.int64)
    v = np.zeros(N, np.int64)
    vn = np.zeros(N, np.int64)
    ov = np.zeros(N, np.bool_)
    su = np.zeros(N, np.bool_)
    vsum = 0
    pairs = 0
    draws = 0
    succ = 0
    for t in range(1, steps + 1):
        for j in range(N):
            ov[j] = 1 <= j <= N - 2 and np.random.random() < q
            su[j] = False
            if not ov[j]:
                gap = (x[(j + 1) % N] - x[j] - 1) % L
                vn[j] = drive(I64, accelerate(I64, v[j], vmax), gap, np.random.random() < p)
        for j in range(N - 2, 0, -1):
            if ov[j]:
                lead = j + 1
                h = (x[lead] - x[j]) % L
                if h == 0:
                    h = L
                vl = vn[lead]
                v1 = accelerate(I64, v[j], vmax)
                k = (j + 2) % N
                if su[k]:
                    k = (k + 1) % N
                target = (x[lead] + vl + 1) % L
                if v1 > h + vl and not su[lead] and (x[k] + vn[k]) % L != target:
                    vn[j] = h + vl + 1
                    su[j] = True
                else:
                    w = min(h + vl - (2 if su[lead] else 1), v1)
                    if np.random.random() < p:
                        w = max(w - 1, 0)
                    vn[j] = w
        for j in range(N):
            v[j] = vn[j]
            x[j] = (x[j] + vn[j]) % L
        for j in range(1, N - 1):
            if su[j]:
                x[j], x[j + 1] = x[j + 1], x[j]
                v[j], v[j + 1] = v[j + 1], v[j]
        if t > discard:
            for j in range(N):
                vsum += v[j]
                pairs += (x[(j + 1) % N] - x[j] - 1) % L == 0
                draws += ov[j]
                succ += su[j]
    return vsum, pairs, draws, succ
