"""A prototype, not used by the project: what a 32-bit random stream would save in the NSOS draws.

    CPU=1 NUMBA_CACHE_DIR=$(mktemp -d) python benchmarks/draws32_prototype.py

The production draw loop (``kernels.lanes._draws``) takes one 64-bit xoroshiro128+ draw per
vehicle-update, four lanes per 256-bit vector, and splits it into the brake and overtaker draws.
This prototype takes the same two 32-bit draws from two steps of a 32-bit xoshiro128+ stream
(Blackman & Vigna; 4 x 32-bit state per lane), eight lanes per vector, in the same loop structure
(N rows of R lanes, FLAGS = brake + 2 * overtaker).  It times both alternately in one process and
prints ns per vehicle-update and the vector loops' instruction counts (docs/performance.md,
session 12).  Such a stream would change every result of the project, and its thresholds would
need p = 1 handled apart (2**32 does not fit 32 bits); neither is done here.
"""
import os
import statistics

import numpy as np

# draws_alone imports nsos, which sets the production vector width, so it must come before numba
from draws_alone import CALLS, N, R, fastest_ns, loops_of, pthr, qthr
from nsos import bench
from nsos.kernels import lanes
from numba import njit, uint64  # noqa: E402 (after nsos: see above)

U32 = np.uint32


@njit(inline="always")
def next32(a, b, c, d):
    """xoshiro128+: (result, a', b', c', d'); every operation cast back to 32 bits (numba widens)."""
    res = U32(a + d)
    t = U32(b << U32(9))
    c = U32(c ^ a)
    d = U32(d ^ b)
    b = U32(b ^ c)
    a = U32(a ^ d)
    c = U32(c ^ t)
    d = U32(U32(d << U32(11)) | (d >> U32(21)))
    return res, a, b, c, d


@njit(**lanes._ROW)
def draws32(pthr, qthr, A, B, C, D, FLAGS, N, R):
    for j in range(N):
        can = (j >= 1) & (j <= N - 2)
        row = uint64(j) * R
        for r in range(R):
            u1, a, b, c, d = next32(A[r], B[r], C[r], D[r])
            u2, a, b, c, d = next32(a, b, c, d)
            A[r], B[r], C[r], D[r] = a, b, c, d
            FLAGS[row + r] = np.uint8((u1 < pthr) + 2 * ((u2 < qthr) & can))


if __name__ == "__main__":
    bench.pin_to_cpu(int(os.environ.get("CPU", "1")))
    S0 = np.arange(1, R + 1, dtype=np.uint64) * np.uint64(0x9E3779B97F4A7C15)
    S1 = S0 ^ np.uint64(12345)
    st = [((S0 >> np.uint64(k)) & np.uint64(0xFFFFFFFF)).astype(U32) | U32(1) for k in (0, 32, 7, 19)]
    F64 = np.zeros(N * R, np.uint8)
    F32 = np.zeros(N * R, np.uint8)
    p32, q32 = U32(pthr), U32(qthr)  # 0.25: both fit 32 bits
    a64 = (pthr, qthr, S0, S1, F64, N, np.uint64(R))
    a32 = (p32, q32, *st, F32, N, np.uint64(R))
    t64, t32 = [], []
    for _ in range(5):
        t64.append(fastest_ns(lanes._draws, a64, N * R, runs=1))
        t32.append(fastest_ns(draws32, a32, N * R, runs=1))
    ratio = statistics.median(b / a for a, b in zip(t64, t32))
    print(f"N={N} R={R}, {CALLS} calls per run, 5 alternating runs (ns per vehicle-update, fastest):")
    print(f"  production, one 64-bit xoroshiro128+ draw: {min(t64):.3f}  vector loops {loops_of(lanes._draws)}")
    print(f"  prototype, two 32-bit xoshiro128+ draws:   {min(t32):.3f}  vector loops {loops_of(draws32)}")
    print(f"  median ratio prototype / production: {ratio:.2f}; flag rates: brake {np.mean(F32 & 1):.3f}, "
          f"overtaker {np.mean(F32 >= 2):.3f} (expected 0.25 and 0.25 x (N-2)/N = {0.25 * (N - 2) / N:.3f})")
