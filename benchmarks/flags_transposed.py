"""The draw flags of an NSOS step: today's loop against bit-sliced flags delivered transposed, as
bits over replicas per slot (the performance issue's measurement, its last untried design).

    CPU=1 python benchmarks/flags_transposed.py [STEPS]

Today (``lanes._draws``): one 64-bit xoroshiro128+ draw per slot and replica, its halves compared
with the brake and the overtaker thresholds, one flag byte per (slot, replica).  Transposed: per
replica and block of 64 slots, K_FIXED rounds of bit-slicing vectorised across replicas (bit b of
u for all 64 slots from one word of the replica's own stream: the slots whose bit differs from the
threshold's are decided), a scalar finish for the rare replica with slots still open (so every
replica draws what its own slots need, whatever its group does), then a 64 x 64 bit transpose per
64 replicas: word (slot j, replica block) holds the flags of 64 replicas in slot j, the layout the
row kernels would test with a broadcast and a mask instead of loading bytes.  Timed paired with
today's loop: the transposed words copied to a slot-major array, the same expanded to today's bytes
(what the row kernels read now), the words of a whole step transposed as one batch, and each
block's words transposed where they were drawn (no copy).  Then the flag rates against t / 2^32
(4σ), the thresholds' edges and the layouts' agreement.
"""

import os
import statistics
import sys

import numpy as np

from nsos import vector_width  # noqa: F401  (before numba: the production vector width)
from nsos.bench import pin_to_cpu
from nsos.kernels import lanes
from nsos.kernels.stream import next_draw
from nsos.params import threshold

from flags_bitsliced import _group, _slice_replica, _timed  # noqa: E402  (benchmarks/ is on sys.path)

from numba import njit, uint64  # noqa: E402

ALL = uint64(0xFFFFFFFFFFFFFFFF)
#: rounds every replica draws per 64 slots and flag (a block needs more with probability 64 * 2^-K)
K_FIXED = 10


@njit(cache=False, **lanes._ROW)
def _rounds(thr, S0, S1, U, M, valid, D):
    """K_FIXED bits of u for every replica, vectorised across replicas."""
    for r in range(D):
        M[r] = uint64(0)
        U[r] = valid
    for b in range(31, 31 - K_FIXED, -1):
        bit = (thr >> uint64(b)) & uint64(1)
        for r in range(D):
            w, S0[r], S1[r] = next_draw(S0[r], S1[r])
            keep = U[r] & w
            M[r] |= (U[r] & ~w) & (uint64(0) - bit)
            U[r] = (keep & (uint64(0) - bit)) | ((U[r] & ~w) & (bit - uint64(1)))


@njit(cache=False)
def _block_flags(thr, f, j0, N, S0, S1, U, M):
    """M[r] = the flags f (0 brake, 1 overtaker) of replica r in slots j0 .. j0 + n - 1 (bit i: slot
    j0 + i), from the fixed rounds and, for a replica with slots still open, its own finish
    (flags_bitsliced._slice_replica); the first and the last vehicle never overtake.  Returns n."""
    D = S0.shape[0]
    n = min(64, N - j0)
    valid = ALL if n == 64 else (uint64(1) << uint64(n)) - uint64(1)
    if thr >= uint64(1) << uint64(32) or thr == uint64(0):
        for r in range(D):
            M[r] = valid if thr > uint64(0) else uint64(0)
    else:
        _rounds(thr, S0, S1, U, M, valid, D)
        for r in range(D):
            if U[r] != uint64(0):
                M[r], S0[r], S1[r] = _slice_replica(thr, S0[r], S1[r], M[r], U[r], 31 - K_FIXED)
    if f == 1:
        for r in range(D):
            if j0 == 0:
                M[r] &= ~uint64(1)
            if j0 + n == N:
                M[r] &= ~(uint64(1) << uint64(n - 1))
    return n


@njit(cache=False, **lanes._ROW)
def _swap_stage(T, a0, j, m):
    """One stage of the block-swap transpose: for every pair of rows (k, k + j) of the 64 words at
    ``a0`` (k's bit j-block set clear), exchange the high j bits of row k with the low j of k + j."""
    for base in range(0, 64, 2 * j):
        for k in range(a0 + base, a0 + base + j):  # contiguous: vectorised across k
            t = ((T[k] >> uint64(j)) ^ T[k + j]) & m
            T[k] ^= t << uint64(j)
            T[k + j] ^= t


@njit(cache=False)
def transpose64(T, a0):
    """In place: afterwards T[a0 + j] bit r = (before) T[a0 + r] bit j, r, j < 64 (the recursive
    block-swap transpose of Hacker's Delight 7-3, six stages)."""
    j = 32
    m = uint64(0x00000000FFFFFFFF)
    while j != 0:
        _swap_stage(T, a0, j, m)
        j >>= 1
        m ^= m << uint64(j)


@njit(cache=False, **lanes._ROW)
def _swap_stage_batched(TT, B, j, m):
    """The same stage on B matrices at once, stored row-interleaved (TT[k * B + b] = row k of
    matrix b): the inner loop runs over the matrices, contiguous, so it is vectorised for every j."""
    for base in range(0, 64, 2 * j):
        for k in range(base, base + j):
            lo = k * B
            hi = (k + j) * B
            for b in range(B):
                t = ((TT[lo + b] >> uint64(j)) ^ TT[hi + b]) & m
                TT[lo + b] ^= t << uint64(j)
                TT[hi + b] ^= t


@njit(cache=False)
def transpose64_batched(TT, B):
    """transpose64 of each of the B row-interleaved matrices of TT, in place."""
    j = 32
    m = uint64(0x00000000FFFFFFFF)
    while j != 0:
        _swap_stage_batched(TT, B, j, m)
        j >>= 1
        m ^= m << uint64(j)


@njit(cache=False)
def batched_draws(pthr, qthr, S0, S1, TT, N, U, M):
    """As transposed_draws, but the flag words of the whole step are transposed together:
    TT[i * B + (blk * 2 + f) * RB + rb] (B = blocks * 2 * RB), bit k = flag f of replica 64 rb + k
    in slot 64 blk + i: the 2 RB words of one slot lie side by side."""
    D = S0.shape[0]
    RB = D // 64
    nblk = (N + 63) // 64
    B = nblk * 2 * RB
    for blk in range(nblk):
        for f in range(2):
            _block_flags(pthr if f == 0 else qthr, f, 64 * blk, N, S0, S1, U, M)
            c = (blk * 2 + f) * RB
            for r in range(D):
                TT[(r & 63) * B + c + (r >> 6)] = M[r]
    transpose64_batched(TT, B)


@njit(cache=False)
def inplace_draws(pthr, qthr, S0, S1, MM, N, U):
    """As transposed_draws, each (block, flag)'s words transposed where they were drawn:
    MM[(blk * 2 + f) * D + 64 rb + i], bit k = flag f of replica 64 rb + k in slot 64 blk + i."""
    D = S0.shape[0]
    RB = D // 64
    for blk in range((N + 63) // 64):
        for f in range(2):
            M = MM[(blk * 2 + f) * D:(blk * 2 + f + 1) * D]
            _block_flags(pthr if f == 0 else qthr, f, 64 * blk, N, S0, S1, U, M)
            for rb in range(RB):
                transpose64(M, 64 * rb)


@njit(cache=False)
def transposed_draws(pthr, qthr, S0, S1, BITS, N, U, M):
    """BITS[(j * RB + rb) * 2 + f]: bit i = flag f (0 brake, 1 overtaker) of replica 64 rb + i in
    slot j; slots 0 and N-1 never overtake.  D = len(S0) must be a multiple of 64."""
    D = S0.shape[0]
    RB = D // 64
    for j0 in range(0, N, 64):
        for f in range(2):
            n = _block_flags(pthr if f == 0 else qthr, f, j0, N, S0, S1, U, M)
            for rb in range(RB):
                transpose64(M, 64 * rb)
                for i in range(n):
                    BITS[((j0 + i) * RB + rb) * 2 + f] = M[64 * rb + i]


@njit(cache=False, **lanes._ROW)
def _expand_row(BITS, base, FLAGS, row, D):
    """FLAGS[row + r] = brake + 2 overtaker of replica r from the transposed words of one slot."""
    for r in range(D):
        w0 = BITS[base + (r >> 6) * 2]
        w1 = BITS[base + (r >> 6) * 2 + 1]
        sh = uint64(r & 63)
        FLAGS[row + r] = np.uint8(((w0 >> sh) & uint64(1)) | (((w1 >> sh) & uint64(1)) << uint64(1)))


@njit(cache=False)
def transposed_to_bytes(pthr, qthr, S0, S1, BITS, FLAGS, N, U, M):
    """transposed_draws, then today's bytes FLAGS[j * D + r] (what the row kernels read now)."""
    transposed_draws(pthr, qthr, S0, S1, BITS, N, U, M)
    D = S0.shape[0]
    RB = D // 64
    for j in range(N):
        _expand_row(BITS, j * RB * 2, FLAGS, j * D, D)


@njit(cache=False)
def batched_to_bytes(pthr, qthr, S0, S1, TT, FLAGS, N, U, M):
    """batched_draws, then today's bytes FLAGS[j * D + r]."""
    batched_draws(pthr, qthr, S0, S1, TT, N, U, M)
    D = S0.shape[0]
    RB = D // 64
    B = ((N + 63) // 64) * 2 * RB
    for j in range(N):
        blk, i = j >> 6, j & 63
        for r in range(D):
            rb, k = r >> 6, uint64(r & 63)
            w0 = TT[i * B + (blk * 2) * RB + rb]
            w1 = TT[i * B + (blk * 2 + 1) * RB + rb]
            FLAGS[j * D + r] = np.uint8(((w0 >> k) & uint64(1)) | (((w1 >> k) & uint64(1)) << uint64(1)))


def _check_transpose():
    rng = np.random.default_rng(0)
    A = rng.integers(0, 2**63, 64, dtype=np.int64).astype(np.uint64) * np.uint64(2) + rng.integers(0, 2, 64).astype(np.uint64)
    out = A.copy()
    transpose64(out, 0)
    bits = np.array([[(int(a) >> j) & 1 for j in range(64)] for a in A])  # bits[r, j]
    got = np.array([[(int(w) >> r) & 1 for r in range(64)] for w in out])  # got[j, r]
    assert (got == bits.T).all(), "transpose64 is not the transpose"


def main(steps=2000):
    cpu = int(os.environ.get("CPU", "1"))
    pin_to_cpu(cpu)
    _check_transpose()
    N, R = 170, 128
    pthr, qthr = np.uint64(threshold(0.25)), np.uint64(threshold(0.25))
    FLAGS = np.zeros(N * R, np.uint8)
    BITS = np.zeros(N * (R // 64) * 2, np.uint64)
    U, M = np.zeros(R, np.uint64), np.zeros(R, np.uint64)
    TT = np.zeros(64 * ((N + 63) // 64) * 2 * (R // 64), np.uint64)
    S0, S1 = _group(N, R)

    def today():
        for _ in range(steps):
            lanes._draws(pthr, qthr, S0, S1, FLAGS, N, R)

    def words():
        for _ in range(steps):
            transposed_draws(pthr, qthr, S0, S1, BITS, N, U, M)

    def to_bytes():
        for _ in range(steps):
            transposed_to_bytes(pthr, qthr, S0, S1, BITS, FLAGS, N, U, M)

    def batched():
        for _ in range(steps):
            batched_draws(pthr, qthr, S0, S1, TT, N, U, M)

    MM = np.zeros(((N + 63) // 64) * 2 * R, np.uint64)

    def inplace():
        for _ in range(steps):
            inplace_draws(pthr, qthr, S0, S1, MM, N, U)

    today(), words(), to_bytes(), batched(), inplace()  # compile
    t = {"today": [], "words": [], "bytes": [], "batched": [], "inplace": []}
    for _ in range(9):  # paired: the five in turn, every round
        for name, fn in (("today", today), ("words", words), ("bytes", to_bytes), ("batched", batched),
                         ("inplace", inplace)):
            t[name].append(_timed(fn, 1))
    upd = N * R * steps
    print(vector_width.describe())
    print(f"CPU {cpu}, N = {N} slots, R = {R} replicas, {steps} steps, p = q = 0.25, 9 paired rounds, "
          f"K_FIXED = {K_FIXED}")
    for name, label in (("today", "today's draw loop (bytes)"), ("words", "transposed words"),
                        ("bytes", "transposed, expanded to bytes"), ("batched", "transposed words, one batch"),
                        ("inplace", "transposed where drawn")):
        med = statistics.median(t[name])
        print(f"{label:32s}: {med / upd * 1e9:.3f} ns per vehicle-update ({med / upd / 2 * 1e9:.3f} ns per flag)")
    for name in ("words", "bytes", "batched", "inplace"):
        r = [b / a for a, b in zip(t["today"], t[name])]
        print(f"paired ratio {name} / today: median {statistics.median(r):.3f} (min {min(r):.3f}, max {max(r):.3f})")

    S0, S1 = _group(N, R, 10_000)
    S0b, S1b = S0.copy(), S1.copy()
    FLAGS2 = FLAGS.copy()
    brakes = over = 0
    T = 400
    for _ in range(T):
        transposed_to_bytes(pthr, qthr, S0, S1, BITS, FLAGS, N, U, M)
        batched_to_bytes(pthr, qthr, S0b, S1b, TT, FLAGS2, N, U, M)
        assert (FLAGS == FLAGS2).all(), "the batched transpose gives other flags"
        brakes += int((FLAGS & 1).sum())
        over += int((FLAGS >> 1).sum())
    # the three transposed layouts hold the same flags, from the same streams
    S0, S1 = _group(N, R, 20_000)
    S0c, S1c = S0.copy(), S1.copy()
    for _ in range(50):
        transposed_draws(pthr, qthr, S0, S1, BITS, N, U, M)
        inplace_draws(pthr, qthr, S0c, S1c, MM, N, U)
        RB = R // 64
        for j in range(N):
            for rb in range(RB):
                for f in range(2):
                    assert BITS[(j * RB + rb) * 2 + f] == MM[((j >> 6) * 2 + f) * R + 64 * rb + (j & 63)]
    assert (S0 == S0c).all() and (S1 == S1c).all()
    print("transposed words and transposed where drawn: the same flags and streams over 50 steps")
    for name, count, n, thr in (("brake", brakes, N * R * T, pthr), ("overtaker", over, (N - 2) * R * T, qthr)):
        pr = float(thr) / 2**32
        z = (count / n - pr) / np.sqrt(pr * (1 - pr) / n)
        print(f"{name:9s} rate {count / n:.6f} against {pr:.6f}: z = {z:+.2f}")
    for p in (0.0, 1.0):
        transposed_to_bytes(np.uint64(threshold(p)), np.uint64(threshold(p)), S0, S1, BITS, FLAGS, N, U, M)
        print(f"p = q = {p:g}: brake flags {int((FLAGS & 1).sum())}, overtaker flags {int((FLAGS >> 1).sum())} "
              f"of {N * R} / {(N - 2) * R}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 2000)
