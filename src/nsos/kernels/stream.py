"""The random stream of one replica and its random initial state (shared by both implementations).

Every replica owns an inline xoroshiro128+ stream (two uint64 words), seeded by
``params.stream_state`` from a hash of the physics parameters and the seed.  One 64-bit draw per
vehicle and step; what its halves decide is ``decisions.py``'s.
Nothing here touches numba's global ``np.random``, so results depend only on the (parameter
point, seed) and never on batching or thread count.
"""

from numba import njit, uint64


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
