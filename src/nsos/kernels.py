"""Numba kernels of the NS and NSOS ring automata (the only module that owns numba code).

State of one replica: ``x[j]`` (cell, 0 <= x < L) and ``v[j]`` of the vehicle in ring slot ``j``;
the leader of slot ``j`` is slot ``j+1`` and the leader of ``N-1`` is ``0``.  The rules are those of
``docs/model.md`` (the paper's section 2 with rule II read with the headway ``h = gap + 1``).

Random numbers: every replica owns an inline xoroshiro128+ stream (two uint64 words).  One 64-bit
draw per vehicle and step: bits 32..63 decide the random braking, bits 0..31 the overtaker draw.
Probabilities are compared as 32-bit thresholds ``round(p * 2**32)``.  With p = q = 0 no number is
drawn at all.  Nothing here touches numba's global ``np.random``, so results depend only on the
(parameter point, seed) and never on batching or thread count.
"""

import numpy as np
from numba import njit, prange, uint64

# Counter slots of the per-replica accumulator (see ``observables.py`` for what is built from them).
C_VSUM = 0  # sum of v_j(t) over the sampled steps                         -> flow, eq. (f)
C_VSUM_TRANSIENT = 1  # sum of v_j(t) over 1 <= t < discard                 -> relaxation, eq. (2)
C_PAIRS = 2  # sum over sampled t of #(adjacent occupied pairs)             -> m, eq. (1)
C_DRAWS = 3  # overtaker draws in the sampled steps                        -> S, eq. (4)
C_SUCCESS = 4  # successful overtakes in the sampled steps                 -> S, eq. (4)
N_COUNTERS = 5

_M64 = uint64(0xFFFFFFFFFFFFFFFF)
_LOW32 = uint64(0xFFFFFFFF)


@njit(inline="always")
def _rotl(x, k):
    return (x << uint64(k)) | (x >> uint64(64 - k))


@njit(inline="always")
def _next(s0, s1):
    """xoroshiro128+ (Blackman & Vigna): returns (result, s0', s1')."""
    r = s0 + s1
    s1 ^= s0
    s0 = _rotl(s0, 24) ^ s1 ^ (s1 << uint64(16))
    s1 = _rotl(s1, 37)
    return r, s0, s1


@njit(cache=True)
def init_positions(L, N, s0, s1, x):
    """Selection sampling (Knuth's algorithm S): N distinct cells, uniform, already in ring order."""
    need = N
    k = 0
    for i in range(L):
        r, s0, s1 = _next(s0, s1)
        u = (r >> uint64(11)) * (1.0 / 9007199254740992.0)
        if (L - i) * u < need:
            x[k] = i
            k += 1
            need -= 1
            if need == 0:
                break
    return s0, s1


@njit(inline="always")
def _gap(x, j, N, L):
    jl = j + 1
    if jl == N:
        jl = 0
    g = x[jl] - x[j] - 1
    if g < 0:
        g += L
    return g


@njit(cache=True)
def step_ns(L, N, vmax, pthr, x, v, s0, s1):
    """One parallel NS step (q = 0) in place.

    Returns (s0, s1, sum of new v, number of zero gaps *before* the step = sum_i n_i n_{i+1} at t).
    """
    x0_old = x[0]
    vs = 0
    zeros = 0
    use_rng = pthr != 0
    for j in range(N):
        # the leader's position must be the one of time t; only slot 0 was moved already
        xl = x[j + 1] if j + 1 < N else x0_old
        g = xl - x[j] - 1
        if g < 0:
            g += L
        zeros += g == 0
        vn = min(v[j] + 1, vmax)
        vn = min(vn, g)
        if use_rng:
            r, s0, s1 = _next(s0, s1)
            vn -= ((r >> uint64(32)) < pthr) & (vn > 0)
        v[j] = vn
        xn = x[j] + vn
        if xn >= L:
            xn -= L
        x[j] = xn
        vs += vn
    return s0, s1, vs, zeros


@njit(cache=True)
def step_nsos(L, N, vmax, pthr, qthr, x, v, ov, succ, vnew, brk, idx, s0, s1):
    """One parallel NSOS step in place (rules 1-4 of docs/model.md).

    ``ov``/``succ`` (uint8, length N) come back with the overtaker and success flags of this step,
    indexed by the ring slots *before* the swaps; ``vnew``, ``brk``, ``idx`` are scratch arrays.
    Returns (s0, s1, sum of new v, zero gaps before the step, draws, successes).
    """
    use_rng = pthr != 0 or qthr != 0
    nov = 0
    zeros = 0
    # rule 1, and rule 2(I) for every vehicle (overwritten below for the overtakers); branch-free
    # so that the random flags cost no mispredictions
    for j in range(N):
        g = _gap(x, j, N, L)
        zeros += g == 0
        brake = False
        o = False
        if use_rng:
            r, s0, s1 = _next(s0, s1)
            brake = (r >> uint64(32)) < pthr
            # slots 0 and N-1 are ordinary all the time (paper, end of section 2)
            o = ((r & _LOW32) < qthr) & (j >= 1) & (j <= N - 2)
        vn = min(v[j] + 1, vmax)
        vn = min(vn, g)
        vn -= brake & (vn > 0)
        vnew[j] = vn
        brk[j] = brake
        ov[j] = o
        succ[j] = 0
        idx[nov] = j
        nov += o
    # rule 2(II): overtakers from the front of each chain backwards.  Slots N-1 and 0 are
    # ordinary, so descending order always finds the leader (and the leader's leader) done.
    nsucc = 0
    for i in range(nov - 1, -1, -1):
        j = idx[i]
        jl = j + 1
        vl = vnew[jl]
        h = x[jl] - x[j]
        if h <= 0:
            h += L
        v1 = min(v[j] + 1, vmax)
        reach = h + vl  # distance to the leader's new cell
        lead_ok = succ[jl] == 0
        if v1 > reach and lead_ok:
            # the cell in front of the leader's new cell must be empty at t+1: its nearest
            # vehicle ahead at t+1 is slot j+2, or j+3 when j+2 itself jumped over j+3
            k = jl + 1
            if k == N:
                k = 0
            if succ[k] != 0:
                k += 1
                if k == N:
                    k = 0
            xa = x[k] + vnew[k]
            if xa >= L:
                xa -= L
            target = x[jl] + vl + 1
            if target >= L:
                target -= L
            if xa != target:
                vnew[j] = reach + 1
                succ[j] = 1
                nsucc += 1
                continue
        v2 = min(reach - (1 if lead_ok else 2), v1)
        if brk[j] and v2 > 0:
            v2 -= 1
        vnew[j] = v2
    # rule 4: movement, then successful overtakers swap slots with the vehicle they passed
    vs = 0
    for j in range(N):
        vn = vnew[j]
        v[j] = vn
        xn = x[j] + vn
        if xn >= L:
            xn -= L
        x[j] = xn
        vs += vn
    if nsucc > 0:
        for i in range(nov):
            j = idx[i]
            if succ[j] != 0:
                tx = x[j]
                x[j] = x[j + 1]
                x[j + 1] = tx
                tv = v[j]
                v[j] = v[j + 1]
                v[j + 1] = tv
    return s0, s1, vs, zeros, nov, nsucc


@njit(inline="always")
def _count_pairs(x, N, L):
    """Number of vehicles whose front neighbour cell is occupied (sum_i n_i n_{i+1})."""
    c = 0
    for j in range(N):
        c += _gap(x, j, N, L) == 0
    return c


@njit(cache=True)
def _accumulate_g(x, N, L, rmax, gcount):
    """gcount[r] += #{(i, i+r) both occupied} for r = 1..rmax, walking the vehicle list."""
    for j in range(N):
        xj = x[j]
        for k in range(1, N):
            jk = j + k
            if jk >= N:
                jk -= N
            d = x[jk] - xj
            if d < 0:
                d += L
            if d > rmax:
                break
            gcount[d] += 1
    gcount[0] += N


@njit(cache=True)
def run_replica(L, N, vmax, pthr, qthr, steps, discard, s0, s1, rmax, g_every, counters, gcount, series, series_every):
    """Run one replica from the random initial state (v = 0) for ``steps`` steps.

    Fills ``counters`` (N_COUNTERS int64), ``gcount`` (rmax+1 int64, only when rmax > 0, every
    ``g_every``-th sampled step) and, when ``series_every > 0``, ``series[k] = sum_j v_j(t)`` at t = k * series_every (t = 0 included).
    """
    x = np.empty(N, np.int64)
    v = np.zeros(N, np.int64)
    ov = np.zeros(N, np.uint8)
    succ = np.zeros(N, np.uint8)
    brk = np.zeros(N, np.uint8)
    vnew = np.zeros(N, np.int64)
    idx = np.zeros(N, np.int64)
    s0, s1 = init_positions(L, N, s0, s1, x)
    for c in range(N_COUNTERS):
        counters[c] = 0
    if series_every > 0 and series.shape[0] > 0:
        series[0] = 0
    for t in range(1, steps + 1):
        # the step reports the adjacent pairs of the configuration it starts from (time t-1)
        if qthr == 0:
            s0, s1, vs, zeros = step_ns(L, N, vmax, pthr, x, v, s0, s1)
        else:
            s0, s1, vs, zeros, dr, ns = step_nsos(L, N, vmax, pthr, qthr, x, v, ov, succ, vnew, brk, idx, s0, s1)
            if t > discard:
                counters[C_DRAWS] += dr
                counters[C_SUCCESS] += ns
        if t - 1 > discard:
            counters[C_PAIRS] += zeros
        if t > discard:
            counters[C_VSUM] += vs
            if rmax > 0 and (t - discard - 1) % g_every == 0:
                _accumulate_g(x, N, L, rmax, gcount)
        elif t < discard:
            counters[C_VSUM_TRANSIENT] += vs
        if series_every > 0 and t % series_every == 0:
            k = t // series_every
            if k < series.shape[0]:
                series[k] = vs
    counters[C_PAIRS] += _count_pairs(x, N, L)  # the final configuration, t = steps
    return s0, s1


@njit(cache=True)
def run_record(L, N, vmax, pthr, qthr, steps, s0, s1, xs, vs, ovs, succs):
    """Like ``run_replica`` but stores the state of every step (space-time diagrams, tests).

    Row t of ``xs``/``vs`` is the configuration at time t in ring-slot order (t = 0 is the initial
    one); row t of ``ovs``/``succs`` holds the flags drawn in step t, indexed by the slot order of
    row t-1 (row 0 is unused).
    """
    x = np.empty(N, np.int64)
    v = np.zeros(N, np.int64)
    ov = np.zeros(N, np.uint8)
    succ = np.zeros(N, np.uint8)
    brk = np.zeros(N, np.uint8)
    vnew = np.zeros(N, np.int64)
    idx = np.zeros(N, np.int64)
    s0, s1 = init_positions(L, N, s0, s1, x)
    xs[0, :] = x
    vs[0, :] = v
    for t in range(1, steps + 1):
        if qthr == 0:
            s0, s1, _, _ = step_ns(L, N, vmax, pthr, x, v, s0, s1)
            ov[:] = 0
            succ[:] = 0
        else:
            s0, s1, _, _, _, _ = step_nsos(L, N, vmax, pthr, qthr, x, v, ov, succ, vnew, brk, idx, s0, s1)
        xs[t, :] = x
        vs[t, :] = v
        ovs[t, :] = ov
        succs[t, :] = succ
    return s0, s1


# ---------------------------------------------------------------------------------------------
# Structure-of-arrays kernels: R replicas of the same (L, N, vmax, p, q) advance together, the
# innermost loop running across replicas so that it vectorises (the scalar kernels above are
# bound by the latency of one random stream).  Per replica the arithmetic and the order of the
# random draws are exactly those of step_ns/step_nsos, so every replica ends bit-identical to its
# scalar run (tests/test_determinism.py checks this).  Layout: flat arrays, element (slot j,
# replica r) at j*R + r.  What keeps LLVM's loop vectoriser working: one small function per row
# loop, unsigned offsets (numba then emits no negative-index wraparound), ``noalias`` on the row
# functions' pointer arguments (an array that is written in a row loop is passed twice, once for
# the written row and once for the rows only read, which never coincide, so ``noalias`` holds),
# int32 arithmetic, the 64-bit random stream in a loop of its own, loads instead of gathers, and
# the NSOS movement fused into the backward overtaking pass.  docs/performance.md has the numbers.
# ---------------------------------------------------------------------------------------------


def _enable_noalias_option():
    """Expose numba's internal ``noalias`` flag as a jit option; {} if this numba lacks it."""
    try:
        from numba.core import cpu, options

        if not hasattr(cpu.CPUTargetOptions, "noalias"):
            cpu.CPUTargetOptions.noalias = options.TargetOptions.Mapping("noalias")
        return {"noalias": True}
    except Exception:  # pragma: no cover - only slower, never different
        return {}


_ROW = _enable_noalias_option()

# The rows compute in int32: numba widens every scalar integer operation to int64, and casting
# each result back with _I lets LLVM narrow it again, which doubles the lanes per vector.  The
# bounds in params.check_params keep every intermediate (at most L + 2*vmax + 1) inside int32.
_I = np.int32


@njit(inline="always")
def _wrap_down(x, L):
    return _I(x - L) if x >= L else x


@njit(cache=True, **_ROW)
def _soa_row_rng(pthr, qthr, can, S0, S1, F, R):
    """The draws of one row: F[r] = brake + 2 * overtaker (own loop: 64-bit lanes)."""
    for r in range(R):
        a = S0[r]
        b = S1[r]
        rnd = a + b
        b ^= a
        S0[r] = _rotl(a, 24) ^ b ^ (b << uint64(16))
        S1[r] = _rotl(b, 37)
        brake = (rnd >> uint64(32)) < pthr
        ov = ((rnd & _LOW32) < qthr) & can
        F[r] = _I(brake + 2 * ov)


@njit(cache=True, **_ROW)
def _soa_row_ns(L, vmax, X, o, XL, ol, V, F, vs, zeros, R):
    """Rules 1-3 and the move of row o (NS, q = 0) given its draws F (brake flags)."""
    for r in range(R):
        xr = X[o + r]
        g = _I(XL[ol + r] - xr - 1)
        g = _I(g + L) if g < 0 else g
        zeros[r] += g == 0
        vn = min(_I(V[o + r] + 1), vmax)
        vn = min(vn, g)
        vn = _I(vn - (F[r] & (vn > 0)))
        V[o + r] = vn
        X[o + r] = _wrap_down(_I(xr + vn), L)
        vs[r] += vn


@njit(cache=True, **_ROW)
def _soa_row_det(L, vmax, X, o, XL, ol, V, vs, zeros, R):
    """p = q = 0: the same row without any random number."""
    for r in range(R):
        xr = X[o + r]
        g = _I(XL[ol + r] - xr - 1)
        g = _I(g + L) if g < 0 else g
        zeros[r] += g == 0
        vn = min(_I(V[o + r] + 1), vmax)
        vn = min(vn, g)
        V[o + r] = vn
        X[o + r] = _wrap_down(_I(xr + vn), L)
        vs[r] += vn


@njit(inline="always")
def _soa_step_ns(L, N, vmax, pthr, X, V, F, S0, S1, x0, vs, zeros):
    R = uint64(S0.shape[0])
    L = _I(L)
    vmax = _I(vmax)
    for r in range(R):
        x0[r] = X[r]  # slot 0 moves first; slot N-1 needs where it was
    if pthr != 0:
        for j in range(N - 1):
            _soa_row_rng(pthr, uint64(0), False, S0, S1, F, R)
            _soa_row_ns(L, vmax, X, uint64(j) * R, X, uint64(j + 1) * R, V, F, vs, zeros, R)
        _soa_row_rng(pthr, uint64(0), False, S0, S1, F, R)
        _soa_row_ns(L, vmax, X, uint64(N - 1) * R, x0, uint64(0), V, F, vs, zeros, R)
    else:
        for j in range(N - 1):
            _soa_row_det(L, vmax, X, uint64(j) * R, X, uint64(j + 1) * R, V, vs, zeros, R)
        _soa_row_det(L, vmax, X, uint64(N - 1) * R, x0, uint64(0), V, vs, zeros, R)


@njit(cache=True, **_ROW)
def _soa_row_draw(L, vmax, X, o, ol, V, VN, F, zeros, draws, R):
    """Rule 1 and 2(I) of row o given its draws F.  VN gets the rule-2(I) velocity, or for an
    overtaker the code -1 (no brake) / -2 (brake), resolved by _soa_row_overtake."""
    for r in range(R):
        g = _I(X[ol + r] - X[o + r] - 1)
        g = _I(g + L) if g < 0 else g
        zeros[r] += g == 0
        f = F[r]
        brake = f & 1
        ov = f >= 2
        vn = min(_I(V[o + r] + 1), vmax)
        vn = min(vn, g)
        vn = _I(vn - (brake & (vn > 0)))
        VN[o + r] = _I(-1 - brake) if ov else vn
        draws[r] += ov


@njit(cache=True, **_ROW)
def _soa_row_overtake(L, vmax, X, o, ol, ok, ok2, Vr, VNw, VNr, SUw, SUr, Xn, Vw, vs, nsucc, R):
    """Rule 2(II) of row o (leader row ol, rows ok/ok2 for the cell ahead of the leader),
    branch-free, fused with rule 4 for new slot ol (see _soa_row_move), whose inputs are all
    final once row o is: the values are in registers already."""
    for r in range(R):
        c = VNw[o + r]
        xo = X[o + r]
        vl = VNr[ol + r]
        xl = X[ol + r]
        h = _I(xl - xo)
        h = _I(h + L) if h <= 0 else h
        v1 = min(_I(Vr[o + r] + 1), vmax)
        reach = _I(h + vl)
        lead_ok = SUr[ol + r] == 0
        sl = SUr[ol + r] != 0
        sk = SUr[ok + r] != 0
        xk = X[ok + r]
        vk = VNr[ok + r]
        xa_k = _I(xk + vk)
        xa_k2 = _I(X[ok2 + r] + VNr[ok2 + r])  # loaded unconditionally: a select, not a gather
        xa = _wrap_down(xa_k2 if sk else xa_k, L)
        target = _wrap_down(_I(xl + vl + 1), L)
        ov = c < 0
        good = ov & (v1 > reach) & lead_ok & (xa != target)
        v2 = min(_I(_I(reach - 1) - sl), v1)
        v2 = _I(v2 - ((c < -1) & (v2 > 0)))
        vo = _I(reach + 1) if good else v2
        vo = vo if ov else c
        VNw[o + r] = vo
        SUw[o + r] = good
        # rule 4 for slot ol: its vehicle, or the one of slot o if that overtook it, or the one
        # of slot ok if slot ol's own vehicle overtook that one
        xn_l = _wrap_down(_I(xl + vl), L)
        xn_o = _wrap_down(_I(xo + vo), L)
        xn_k = _wrap_down(xa_k, L)
        Xn[ol + r] = xn_k if sl else (xn_o if good else xn_l)
        Vw[ol + r] = vk if sl else (vo if good else vl)
        vs[r] += vl
        nsucc[r] += sl


@njit(cache=True, **_ROW)
def _soa_row_move(L, X, op, o, on, VN, SU, Xn, V, vs, nsucc, R):
    """Rule 4 for new slot o: movement fused with the swap of a successful overtaker and the slot
    it passed (it takes the slot ahead, op/on are the rows behind/ahead); writes Xn (new buffer)."""
    for r in range(R):
        from_ahead = SU[o + r] != 0
        from_behind = SU[op + r] != 0
        vo = VN[o + r]
        va = VN[on + r]
        vb = VN[op + r]
        xo = _wrap_down(_I(X[o + r] + vo), L)
        xa = _wrap_down(_I(X[on + r] + va), L)
        xb = _wrap_down(_I(X[op + r] + vb), L)
        Xn[o + r] = xa if from_ahead else (xb if from_behind else xo)
        V[o + r] = va if from_ahead else (vb if from_behind else vo)
        vs[r] += vo
        nsucc[r] += from_ahead


@njit(inline="always")
def _soa_step_nsos(L, N, vmax, pthr, qthr, X, Xn, V, VN, SU, F, S0, S1, vs, zeros, draws, nsucc):
    """One NSOS step of all replicas; the new positions go to Xn (the caller swaps X and Xn)."""
    R = uint64(S0.shape[0])
    L32 = _I(L)
    vmax32 = _I(vmax)
    # pass 1: draws, flags and rule 2(I) for everybody (slots 0 and N-1 never overtake)
    for j in range(N):
        jl = j + 1 if j + 1 < N else 0
        can = j >= 1 and j <= N - 2
        _soa_row_rng(pthr, qthr, can, S0, S1, F, R)
        _soa_row_draw(L32, vmax32, X, uint64(j) * R, uint64(jl) * R, V, VN, F, zeros, draws, R)
    # pass 2: rule 2(II), rows from the front backwards so that the leader's row is final, and
    # rule 4 for the leader's slot once nothing reads its time-t state any more
    for j in range(N - 2, 0, -1):
        k = j + 2 if j + 2 < N else j + 2 - N
        k2 = k + 1 if k + 1 < N else 0
        if k2 == j:  # only for N = 3, where slot k = 0 never jumped, so row k2 is never used
            k2 = k
        _soa_row_overtake(L32, vmax32, X, uint64(j) * R, uint64(j + 1) * R, uint64(k) * R, uint64(k2) * R,
                          V, VN, VN, SU, SU, Xn, V, vs, nsucc, R)
    # rule 4 for slots 1 and 0 (SU of slots 0 and N-1 is always 0, so the wrapped rows are inert)
    for j in range(min(N - 1, 1), -1, -1):
        jp = j - 1 if j > 0 else N - 1
        jn = j + 1 if j + 1 < N else 0
        _soa_row_move(L32, X, uint64(jp) * R, uint64(j) * R, uint64(jn) * R, VN, SU, Xn, V, vs, nsucc, R)


@njit(cache=True)
def _soa_count_pairs(L, N, X, out, R):
    for j in range(N):
        ol = (j + 1) * R if j + 1 < N else 0
        for r in range(R):
            g = X[ol + r] - X[j * R + r] - 1
            g += L * (g < 0)
            out[r] += g == 0


@njit(cache=True)
def run_group(L, N, vmax, pthr, qthr, steps, discard, S0in, S1in, rmax, g_every, counters, gcount):
    """Run R = len(S0in) replicas of one point together (SoA); fills counters[R, :], gcount[R, :].

    g(r) is accumulated every ``g_every``-th sampled step (1: every step, as in eq. 3).
    """
    R = S0in.shape[0]
    # one buffer, the four arrays starting 1 KiB apart modulo 4 KiB, so that malloc can never give
    # two of them the same offset modulo 4 KiB (a store to one and a later load from the other
    # would then falsely depend on each other, "4K aliasing")
    n = N * R
    stride = (n + 1023) // 1024 * 1024 + 256
    buf = np.zeros(4 * stride, np.int32)
    X = buf[0:n]
    Xn = buf[stride:stride + n]
    V = buf[2 * stride:2 * stride + n]
    VN = buf[3 * stride:3 * stride + n]
    SU = np.zeros(N * R, np.uint8)  # rows 0 and N-1 stay 0: those slots never overtake
    F = np.zeros(R, np.int32)
    S0 = np.empty(R, np.uint64)
    S1 = np.empty(R, np.uint64)
    xr = np.empty(N, np.int64)
    for r in range(R):
        a, b = init_positions(L, N, S0in[r], S1in[r], xr)
        S0[r] = a
        S1[r] = b
        for j in range(N):
            X[j * R + r] = xr[j]
    x0 = np.zeros(R, np.int32)
    # per-step sums (int32 keeps the row loops in int32 lanes; at most L * vmax < 2**31)
    vs = np.zeros(R, np.int32)
    zeros = np.zeros(R, np.int32)
    draws = np.zeros(R, np.int32)
    nsucc = np.zeros(R, np.int32)
    counters[:, :] = 0
    gcount[:, :] = 0
    for t in range(1, steps + 1):
        vs[:] = 0
        zeros[:] = 0
        draws[:] = 0
        nsucc[:] = 0
        if qthr == 0:
            _soa_step_ns(L, N, vmax, pthr, X, V, F, S0, S1, x0, vs, zeros)
        else:
            _soa_step_nsos(L, N, vmax, pthr, qthr, X, Xn, V, VN, SU, F, S0, S1, vs, zeros, draws, nsucc)
            X, Xn = Xn, X
        # the step counted the adjacent pairs of the configuration it started from (time t-1)
        for r in range(R):
            if t - 1 > discard:
                counters[r, C_PAIRS] += zeros[r]
            if t > discard:
                counters[r, C_VSUM] += vs[r]
                counters[r, C_DRAWS] += draws[r]
                counters[r, C_SUCCESS] += nsucc[r]
            elif t < discard:
                counters[r, C_VSUM_TRANSIENT] += vs[r]
        if rmax > 0 and t > discard and (t - discard - 1) % g_every == 0:
            for r in range(R):
                for j in range(N):
                    xr[j] = X[j * R + r]
                _accumulate_g(xr, N, L, rmax, gcount[r])
    zeros[:] = 0
    _soa_count_pairs(L, N, X, zeros, R)
    for r in range(R):
        counters[r, C_PAIRS] += zeros[r]


@njit(cache=True, parallel=True)
def run_batch(L, Ns, starts, vmax, pthr, qthr, steps, discard, s0s, s1s, rmax, g_every):
    """Many groups of replicas in one call: group i is replicas starts[i]:starts[i+1], all with
    Ns[i] vehicles, advanced together by ``run_group``; one prange task per group.

    Each replica has its own stream, so its result is the same in any batch, group and thread
    count.  Returns (counters[R, N_COUNTERS], gcount[R, rmax+1]) for all R = starts[-1] replicas.
    """
    G = Ns.shape[0]
    R = starts[G]
    counters = np.zeros((R, N_COUNTERS), np.int64)
    gcount = np.zeros((R, rmax + 1), np.int64)
    for i in prange(G):
        a = starts[i]
        b = starts[i + 1]
        run_group(L, Ns[i], vmax, pthr, qthr, steps, discard, s0s[a:b], s1s[a:b], rmax, g_every,
                  counters[a:b], gcount[a:b])
    return counters, gcount
