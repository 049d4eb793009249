"""The random stream of one replica and its start configurations (shared by every ring kernel).

Every replica owns an inline xoroshiro128+ stream (two uint64 words), seeded by
``params.stream_state`` from a hash of the physics parameters and the seed.  One 64-bit draw per
vehicle and step; what its halves decide is ``decisions.py``'s.
Nothing here touches numba's global ``np.random``, so results depend only on the (parameter
point, seed) and never on batching or thread count.
"""

from numba import njit, uint64

from nsos.point.params import STARTS  # absolute: benchmarks/ab_kernels.py loads this folder as a package of its own

#: the kernels take a start configuration (params.STARTS) as its index
START_RANDOM, START_HOMOGENEOUS, START_JAM = (STARTS.index(s) for s in ("random", "homogeneous", "jam"))


@njit(inline="always")
def rotl(x, k):
    return (x << uint64(k)) | (x >> uint64(64 - k))


@njit(inline="always")
def next_draw(s0, s1):
    """xoroshiro128+ (Blackman & Vigna): returns (result, s0', s1')."""
    r = s0 + s1
    s1 ^= s0
    s0 = rotl(s0, 24) ^ s1 ^ (s1 << uint64(16))
    s1 = rotl(s1, 37)
    return r, s0, s1


@njit(cache=True)
def init_positions(L, N, s0, s1, x):
    """Selection sampling (Knuth's algorithm S): N distinct cells, uniform, already in ring order."""
    need = N
    k = 0
    for i in range(L):
        r, s0, s1 = next_draw(s0, s1)
        u = (r >> uint64(11)) * (1.0 / 9007199254740992.0)
        if (L - i) * u < need:
            x[k] = i
            k += 1
            need -= 1
            if need == 0:
                break
    return s0, s1


@njit(cache=True)
def init_state(L, N, vmax, start, s0, s1, x, v):
    """The start configuration ``start`` (a code of params.STARTS) of N vehicles on L cells, in ring
    order, into ``x`` and ``v``; returns the stream after it (docs/model.md, "Start configurations"):

      random       N distinct cells drawn uniformly (``init_positions``), every v = 0
      homogeneous  x_j = floor(j L / N), v_j = min(vmax, gap_j): equally spaced and moving
      jam          x_j = j, every v = 0: one compact block at rest

    Only the random start draws from the stream."""
    if start == START_RANDOM:
        s0, s1 = init_positions(L, N, s0, s1, x)
        for j in range(N):
            v[j] = 0
    elif start == START_HOMOGENEOUS:
        for j in range(N):
            x[j] = (j * L) // N
        for j in range(N):
            g = (x[j + 1] if j + 1 < N else x[0] + L) - x[j] - 1
            v[j] = min(vmax, g)
    else:
        for j in range(N):
            x[j] = j
            v[j] = 0
    return s0, s1
