"""A whole NS step with bit-sliced brake flags read as words by the rows, against today's NS step
(the performance issue's projection made a measurement for the NS model).

    CPU=1 python benchmarks/ns_wordflags.py [STEPS]

Today (``lanes._step_ns``): per slot one 64-bit draw per replica into a byte, then the slot's row.
Words: per block of 64 slots, flags_transposed.py's bit-sliced rounds (each replica's own stream,
a scalar finish for the rare replica with slots still open) and a 64 x 64 transpose per 64
replicas, so that a word holds one slot's brake flag for 64 replicas; the row reads each 16-lane
chunk of it once and tests lane k's bit with a constant mask (``_row_ns_words``, the rest of the
row as today's ``lanes._row_ns``).  The same int16 lanes (R = 128), the same rules; the flags are
other draws of the same streams, so the two runs agree in distribution, not bit for bit: their
mean speeds are compared within 4σ over replicas.  Timed paired in one process, with a third run
of the word step at p = 0 (no draws, the rows and the transposes): the floor of any generator
whose flags the rows read as words.
"""

import os
import statistics
import sys

import numpy as np

from nsos import vector_width  # noqa: F401  (before numba: the production vector width)
from nsos import bench
from nsos.kernels import lanes
from nsos.kernels.stream import init_positions
from nsos.params import n_vehicles, stream_state, threshold

from flags_transposed import _block_flags, transpose64  # noqa: E402  (benchmarks/ is on sys.path)

from numba import njit, uint64  # noqa: E402

R = 128  # lanes: whole 64-replica words, 8 int16 vectors of AVX2
I16 = np.int16


@njit(cache=False, **lanes._ROW)
def _row_ns_words(I, lead_off, vmax, X, row, X_lead, lead, V, W16, wbase, vs, zeros, R):
    """lanes._row_ns with the brake of lane 16 c + k from bit k of the 16-bit chunk W16[...c...]."""
    for c in range(R >> uint64(4)):
        w = W16[(wbase + uint64(64) * (c >> uint64(2))) * uint64(4) + (c & uint64(3))]
        off = c * uint64(16)
        for k in range(16):
            r = off + uint64(k)
            xr = X[row + r]
            g = I(I(X_lead[lead + r] + lead_off) - xr - 1)
            zeros[r] += g == 0
            vn = min(I(V[row + r] + 1), vmax)
            vn = min(vn, g)
            b = I((w & np.uint16(1 << k)) != 0)
            vn = I(vn - (b & (vn > 0)))
            V[row + r] = vn
            X[row + r] = I(xr + vn)
            vs[r] += vn


@njit(cache=False)
def _step_words(I, L, N, vmax, pthr, X, V, MM, W16, S0, S1, U, x0, vs, zeros):
    """One NS step of all replicas: the brake words of every slot, then the rows."""
    D = S0.shape[0]
    R_ = uint64(D)
    for blk in range((N + 63) // 64):
        M = MM[blk * D:(blk + 1) * D]
        _block_flags(uint64(pthr), 0, 64 * blk, N, S0, S1, U, M)
        for rb in range(D // 64):
            transpose64(M, 64 * rb)
    L_ = I(L)
    vmax_ = I(vmax)
    for r in range(D):
        x0[r] = X[r]
    for j in range(N):
        base = uint64((j >> 6) * D + (j & 63))
        last = j == N - 1
        _row_ns_words(I, L_ if last else I(0), vmax_, X, uint64(j) * R_, x0 if last else X,
                      uint64(0) if last else uint64(j + 1) * R_, V, W16, base, vs, zeros, R_)


@njit(cache=False)
def _step_today(I, L, N, vmax, pthr, X, V, FLAGS, S0, S1, x0, vs, zeros):
    lanes._step_ns(I, L, N, vmax, pthr, X, V, FLAGS, S0, S1, x0, vs, zeros)


@njit(cache=False)
def run(words, L, N, vmax, pthr, steps, S0in, S1in, vsum):
    """``steps`` NS steps of R replicas (int16 lanes), today's or with word flags; vsum[r] = the
    sum of v over the last half of the steps."""
    I = np.int16
    D = S0in.shape[0]
    X = np.zeros(N * D, I)
    V = np.zeros(N * D, I)
    FLAGS = np.zeros(D, np.uint8)
    nblk = (N + 63) // 64
    MM = np.zeros(nblk * D, np.uint64)
    W16 = MM.view(np.uint16)
    U = np.zeros(D, np.uint64)
    S0 = np.empty(D, np.uint64)
    S1 = np.empty(D, np.uint64)
    xr = np.empty(N, np.int64)
    for r in range(D):
        S0[r], S1[r] = init_positions(L, N, S0in[r], S1in[r], xr)
        for j in range(N):
            X[j * D + r] = xr[j]
    x0 = np.zeros(D, I)
    vs = np.zeros(D, I)
    zeros = np.zeros(D, I)
    for r in range(D):
        vsum[r] = 0
    for t in range(steps):
        vs[:] = 0
        zeros[:] = 0
        if words:
            _step_words(I, L, N, vmax, pthr, X, V, MM, W16, S0, S1, U, x0, vs, zeros)
        else:
            _step_today(I, L, N, vmax, pthr, X, V, FLAGS, S0, S1, x0, vs, zeros)
        if 2 * t >= steps:
            for r in range(D):
                vsum[r] += vs[r]
        # unwrapped int16 positions: a replica whose slot 0 has passed L moves back by one ring, as
        # lanes.py's run loop does
        for r in range(D):
            if X[r] >= L:
                for j in range(N):
                    X[j * D + r] -= L


def main(steps=2000, repeats=5):
    if os.environ.get("CPU"):
        bench.pin_to_cpu(int(os.environ["CPU"]))
    L, vmax, p = bench.L, bench.VMAX, bench.P_BRAKE
    print(f"NS, L = {L}, vmax = {vmax}, p = {p}, {R} int16 lanes, {steps} steps, one thread; paired runs, ns per "
          "vehicle-update; mean speed over the last half, today's against words (4σ over replicas):")
    print(f"{'rho':>5} {'today':>7} {'words':>7} {'ratio':>6} {'no draws':>9} {'v today':>9} {'v words':>9} "
          f"{'|dv|/σ':>7}")
    ratios = []
    for rho in bench.RHOS:
        N = n_vehicles(L, rho)
        st = [stream_state(L, N, vmax, p, 0.0, s) for s in range(R)]
        S0 = np.array([a for a, _ in st], np.uint64)
        S1 = np.array([b for _, b in st], np.uint64)
        va = np.zeros(R, np.int64)
        vb = np.zeros(R, np.int64)
        vc = np.zeros(R, np.int64)
        fns = [lambda: run(False, L, N, vmax, threshold(p), steps, S0, S1, va),
               lambda: run(True, L, N, vmax, threshold(p), steps, S0, S1, vb),
               lambda: run(True, L, N, vmax, 0, steps, S0, S1, vc)]
        ts = bench.paired_times(fns, repeats)
        ns = [statistics.median(t) * 1e9 / (N * R * steps) for t in ts]
        ratio = statistics.median(b / a for a, b in zip(ts[0], ts[1]))
        ratios.append(ratio)
        half = steps - steps // 2
        a, b = va / (N * half), vb / (N * half)
        z = abs(a.mean() - b.mean()) / np.hypot(a.std(ddof=1), b.std(ddof=1)) * np.sqrt(R)
        print(f"{rho:>5.2f} {ns[0]:>7.2f} {ns[1]:>7.2f} {ratio:>6.2f} {ns[2]:>9.2f} {a.mean():>9.4f} {b.mean():>9.4f} "
              f"{z:>7.2f}", flush=True)
    print(f"median words / today: {statistics.median(ratios):.2f}; 'no draws': the word rows and transposes at p = 0 "
          "(the floor of any flag generator read this way)")
    return 0


if __name__ == "__main__":
    sys.exit(main(*(int(a) for a in sys.argv[1:2])))
