"""The lanes' entry points: a group of replicas of one point under one or several readings
(``run_group``, ``run_readings``), with loop detectors (``run_detected``), and many groups on
threads (``run_batch``, ``run_batch_detected``); ``_run_lanes`` is the one numba function they run."""

from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np
from numba import njit, uint64

from ..counters import C_DRAWS, C_PAIRS, C_VSUM, C_VSUM_TRANSIENT, D_PASS, N_COUNTERS
from ..decisions import RULE_GAP, RULE_NS_FAILURE, draws_nothing
from ..stream import init_state
from .counting import SETTLE_EVERY, _accumulate_g, _count_in, _count_pairs, _count_step, _settled
from .detectors import _detector_queue, _flush, record_lanes
from .layout import VECTOR_BYTES, _n_readings, _reading, _row_readings, lane_type, lanes_per_vector
from .ns import _step_ns
from .nsos import _step_nsos


def run_group(L, N, kp, rule, steps, discard, S0in, S1in, rmax, g_every, counters, gcount):
    """Run R = len(S0in) replicas of the point ``kp`` (``params.KernelPoint``) together from its start
    configuration under the reading ``rule`` of rule 2(II);
    fills counters[R, :], gcount[R, :] and returns the steps it simulated: ``steps``, or fewer when
    p = p0 = q = 0 (and no g(r)) and every replica has entered an invariant set of the deterministic
    rules (``_settled``), whose step sums it then repeats; the counters are those of all ``steps``
    either way.

    g(r) is accumulated every ``g_every``-th sampled step (1: every step, as in eq. 3).
    The lanes hold int16 where every value fits (``lane_type``), twice the lanes per vector.
    """
    c = np.zeros((1,) + counters.shape, np.int64)
    g = np.zeros((1,) + gcount.shape, np.int64)
    last = run_readings(L, N, kp, rule, steps, discard, S0in, S1in, rmax, g_every, c, g)
    counters[:, :] = c[0]
    gcount[:, :] = g[0]
    return last


def run_readings(L, N, kp, rules, steps, discard, S0in, S1in, rmax, g_every, counters, gcount):
    """``run_group`` for the same R = len(S0in) replicas under each reading rules[k] at once:
    counters[k, r, :], gcount[k, r, :] are replica r's under rules[k], bit-identical to
    run_group(..., rules[k], ...); ``rules`` may also be one reading (an integer, K = 1).  The K*R
    lanes advance in one group: the random numbers are drawn once for all readings (they share
    them), and the rows are K times wider (per update, a row's fixed cost shrinks;
    docs/performance.md).  At q = 0 every reading is the NS model: it
    runs once and the counters are copied."""
    I = lane_type(L, kp.vmax)
    sites = np.zeros(0, np.int64)  # no detectors
    dacc = np.zeros((counters.shape[0], counters.shape[1], 0, 0, 0), np.int64)
    return _run_lanes(I, lanes_per_vector(I), L, N, kp, rules, (steps, discard), S0in, S1in, counters,
                      (rmax, g_every, gcount), (sites, 1, dacc))


def run_detected(L, N, kp, rules, steps, discard, S0in, S1in, sites, interval, counters, dacc):
    """``run_readings`` without g(r), with loop detectors at ``sites`` (distinct cells) aggregating
    every ``interval`` sampled steps: dacc[k, r] (intervals, detectors, counters.n_fields(vmax)) is
    replica r's under rules[k], bit-identical to the ``acc`` of ``detectors.run_ring`` (the
    specification; ``record_lanes``), counters[k, r] to run_readings'.  Every step is simulated
    (no early stop: the detectors read each one)."""
    I = lane_type(L, kp.vmax)
    gcount = np.zeros((counters.shape[0], counters.shape[1], 1), np.int64)
    return _run_lanes(I, lanes_per_vector(I), L, N, kp, rules, (steps, discard), S0in, S1in, counters,
                      (0, 1, gcount), (sites, interval, dacc))


@njit(cache=True)
def _group_width(R_real, K, per_vector, random):
    """D, the lanes of each of the K readings: the R_real replicas padded so that the rows' K*D lanes
    fill whole vectors of ``per_vector`` lanes and the draws' D lanes whole vectors of 64-bit words.
    The vectoriser's remainder loop costs about as much as a vector for all its lanes: 100 replicas
    padded to 128 int16 lanes (512-bit vectors) take about 0.9x the time at 112 lanes, NS and NSOS
    (paired; docs/performance.md).  p = q = 0 groups (no draws; they stop
    early) are not padded."""
    if not random:
        return R_real
    unit = max(per_vector // K if per_vector % K == 0 else per_vector, VECTOR_BYTES // 8)
    return (R_real + unit - 1) // unit * unit


@njit(inline="always")
def _lanes_state(I, L, N, kp, rules, R_real, K, D, S0in, S1in):
    """The group's state: (buf, U, S0, S1, stride).  ``buf`` (type I) holds X, X_new, V, VN at
    0, stride, 2*stride, 3*stride, then the step's per-lane sums (vs, zeros, draws, nsucc) and each
    lane's "back" of rule 2(II) (``_row_overtake``'s BK); ``U`` (bytes) SU at 0 (rows 0 and N-1 stay
    0: those slots never overtake), FLAGS at stride, each lane's ns-failure flag at 2*stride.  The
    regions start 1 KiB apart modulo 4 KiB, so that malloc can never give two of them the same
    offset modulo 4 KiB (a store to one and a later load from the other would then falsely depend
    on each other, "4K aliasing").  Lanes r < R_real start from replica r's start configuration,
    the padding lanes replay lane 0, and reading k's lanes k*D .. k*D + D-1 start as block 0."""
    R = K * D
    n = N * R
    stride = uint64((n + 1023) // 1024 * 1024 + 256)
    buf = np.zeros(4 * stride + 5 * R, I)
    U = np.zeros(2 * stride + R, np.uint8)
    X = buf[:n]
    v = uint64(2) * stride
    V = buf[v:v + n]
    S0 = np.empty(D, np.uint64)
    S1 = np.empty(D, np.uint64)
    xr = np.empty(N, np.int64)
    vr = np.empty(N, np.int64)
    for r in range(D):
        if r < R_real:
            S0[r], S1[r] = init_state(L, N, kp.vmax, kp.start, S0in[r], S1in[r], xr, vr)
        else:  # padding: a copy of lane 0
            S0[r], S1[r] = S0[0], S1[0]
        for j in range(N):
            X[j * R + r] = xr[j] if r < R_real else X[j * R]
            V[j * R + r] = vr[j] if r < R_real else V[j * R]
        for k in range(1, K):  # the other readings start where the first does
            for j in range(N):
                X[j * R + k * D + r] = X[j * R + r]
                V[j * R + k * D + r] = V[j * R + r]
    s4 = 4 * stride
    bk = uint64(s4 + 4 * R)
    nf = uint64(2) * stride
    for k in range(K):
        for r in range(D):
            buf[bk + k * D + r] = I(_reading(rules, k) == RULE_GAP)
            U[nf + k * D + r] = np.uint8(_reading(rules, k) == RULE_NS_FAILURE)
    return buf, U, S0, S1, stride


@njit(inline="always")
def _add_collected(counters, gcount, dacc, tot, pairs, settled, last, span, K, D, n_readings):
    """The group's counters from its per-lane sums ``tot`` and the final configuration's adjacent
    pairs (``pairs``, per lane); the steps after an early stop at ``last`` in closed form from the
    per-step sums each replica repeats (``settled`` = (vs_inf, zeros_inf); K = 1 there); at q = 0
    the NS model's counters under every reading."""
    steps, discard = span
    R = K * D
    vs_inf, zeros_inf = settled
    for k in range(K):
        for r in range(counters.shape[1]):
            # every reading of a replica makes the same overtaker draws (those of its lane in block 0)
            for c in range(N_COUNTERS):
                counters[k, r, c] += tot[c * R + (r if c == C_DRAWS else k * D + r)]
            counters[k, r, C_PAIRS] += pairs[k * D + r]
            if last < steps:  # steps last+1 .. steps, counted as the loop would
                counters[k, r, C_PAIRS] += zeros_inf[r] * _count_in(max(last + 1, discard + 2), steps)
                counters[k, r, C_VSUM] += vs_inf[r] * _count_in(max(last + 1, discard + 1), steps)
                counters[k, r, C_VSUM_TRANSIENT] += vs_inf[r] * _count_in(last + 1, discard - 1)
    for k in range(K, n_readings):  # q = 0: the NS model under every reading
        counters[k] = counters[0]
        gcount[k] = gcount[0]
        dacc[k] = dacc[0]


@njit(cache=True, nogil=True)
def _run_lanes(I, per_vector, L, N, kp, rules, span, S0in, S1in, counters, g, det):
    """run_readings (and run_detected) with the state and the per-step sums in integers of type I,
    ``per_vector`` of them per vector: ``span`` = (steps, discard), ``g`` = (rmax, g_every,
    gcount), ``det`` = (sites, interval, dacc), dacc[k, r] with dacc.shape[2] > 0 intervals.
    D lanes draw (R_real replicas, then padding lanes that replay lane 0, results dropped);
    reading k of rules takes lanes k*D .. k*D + D-1 (R = K*D lanes)."""
    steps, discard = span
    rmax, g_every, gcount = g
    sites, interval, dacc = det
    vmax, R_real = kp.vmax, S0in.shape[0]
    K = _n_readings(rules) if kp.q != 0 else 1
    D = _group_width(R_real, K, per_vector, not draws_nothing(kp))
    R, n = K * D, N * K * D
    buf, U, S0, S1, stride = _lanes_state(I, L, N, kp, rules, R_real, K, D, S0in, S1in)
    # X and X_new swap regions every NSOS step; offsets unsigned: no wrap-around code
    x, xn, v, vn_ = uint64(0), stride, uint64(2) * stride, uint64(3) * stride
    f, nf, s4 = stride, uint64(2) * stride, 4 * stride
    X, V, FLAGS = buf[x:x + n], buf[v:v + n], U[f:f + n]
    vs, zeros, draws, nsucc = buf[s4:s4 + R], buf[s4 + R:s4 + 2 * R], buf[s4 + 2 * R:s4 + 3 * R], buf[s4 + 3 * R:s4 + 4 * R]
    bk = uint64(s4 + 4 * R)
    BK, NF = _row_readings(I, rules, buf, U)
    x0 = np.zeros(R, I)
    # g(r): one replica's ring extended by W cells, and its window sums (in the lanes' type: a
    # window sum is at most N <= L, and int16 halves the vector work)
    W = (rmax + 32) // 32 * 32 if rmax > 0 else 0
    occ, acc, xr = np.zeros(L + W, I), np.zeros(W, I), np.empty(N, np.int64)
    counters[:, :, :] = 0
    gcount[:, :, :] = 0
    # p = p0 = q = 0 without g(r): a replica that enters an invariant set repeats its step sums
    # forever, so once all have, the remaining steps are added in closed form (exact: integer sums)
    nint = dacc.shape[2]
    settle = draws_nothing(kp) and rmax == 0 and nint == 0
    # the detectors' records and queue (record_lanes), due at the first sampled step
    head, rec = _detector_queue(sites.shape[0] if nint > 0 else 0, R, K, D, R_real, dacc.shape[4], L, vmax,
                                discard + 1)
    steps_to = (np.arange(L + 1 if nint > 0 else 0) + vmax - 1) // vmax  # ceil(b / vmax), b = 0 .. L
    tot = np.zeros(N_COUNTERS * R, np.int64)  # lane r's counter c at c*R + r (_count_step)
    vs_inf, zeros_inf = np.full(R, -1, np.int64), np.zeros(R, np.int64)
    n_settled, last = 0, steps
    for t in range(1, steps + 1):
        vs[:] = 0
        zeros[:] = 0
        draws[:] = 0
        nsucc[:] = 0
        if kp.q == 0:
            _step_ns(I, L, N, kp, X, V, FLAGS, S0, S1, x0, vs, zeros)
        else:
            _step_nsos(I, L, N, kp, uint64(R), buf, U, (x, xn, v, vn_, f), (BK, bk, NF, nf), S0, S1,
                       (vs, zeros, draws, nsucc))
            x, xn = xn, x
            X = buf[x:x + n]
        # positions are unwrapped, x_0 <= x_1 <= … < x_0 + L in slot order, so that no row needs a
        # modulo; a replica whose slot 0 has passed L moves back by one ring
        for r in range(R):
            if X[r] >= L:
                for j in range(N):
                    X[j * R + r] -= L
        # the step counted the adjacent pairs of the configuration it started from (time t-1)
        _count_step(t, discard, vs, zeros, draws, nsucc, tot, uint64(R))
        if nint > 0 and t > discard and (t - discard - 1) // interval < nint:
            record_lanes(X, V, N, L, steps_to, R, sites, head, rec, t)
            if (t - discard) % interval == 0:
                _flush(rec, K, D, R_real, dacc, (t - discard - 1) // interval)
        if rmax > 0 and t > discard and (t - discard - 1) % g_every == 0:
            for k in range(K):
                _accumulate_g(L, N, X, R, k * D, R_real, rmax, occ, acc, xr, gcount[k])
        if settle and t % SETTLE_EVERY == 0 and t < steps:
            for r in range(R):
                if vs_inf[r] < 0:
                    vs_inf[r], zeros_inf[r] = _settled(L, N, vmax, X, V, R, r)
                    n_settled += vs_inf[r] >= 0
            if n_settled == R:
                last = t
                break
    zeros[:] = 0
    _count_pairs(L, N, X, zeros, R)
    _add_collected(counters, gcount, dacc, tot, zeros, (vs_inf, zeros_inf), last, span, K, D, _n_readings(rules))
    return last


def _over_groups(starts, run):
    """run(i, a, b) for each group i of replicas starts[i]:starts[i+1], side by side on numba's
    thread count (``numba.get_num_threads``; ``simulate.group_width`` sets it).  Python threads
    around the nogil ``_run_lanes``: a prange loop would compile the whole kernel twice more
    (its task and its caller), for every integer type and reading argument."""
    G = len(starts) - 1
    workers = min(G, numba.get_num_threads())
    if workers <= 1:
        for i in range(G):
            run(i, int(starts[i]), int(starts[i + 1]))
        return
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for f in [pool.submit(run, i, int(starts[i]), int(starts[i + 1])) for i in range(G)]:
            f.result()


def run_batch(L, Ns, starts, kp, rules, steps, discard, s0s, s1s, rmax, g_every):
    """Many groups of replicas in one call: group i is replicas starts[i]:starts[i+1], all with
    Ns[i] vehicles, advanced together under every reading of ``rules`` (an array, or one reading
    as an integer) by ``run_readings``; the groups run side by side (``_over_groups``).

    Each replica has its own stream, so its result is the same in any batch, group and thread
    count.  Returns (counters[K, R, N_COUNTERS], gcount[K, R, rmax+1]) for all R = starts[-1]
    replicas under each of the K = len(rules) readings.
    """
    K = np.size(rules)
    R = int(starts[-1])
    counters = np.zeros((K, R, N_COUNTERS), np.int64)
    gcount = np.zeros((K, R, rmax + 1), np.int64)

    def group(i, a, b):
        # each group's own contiguous arrays: a slice [:, a:b] has another numba type, which would
        # compile the kernel once more
        c = np.zeros((K, b - a, N_COUNTERS), np.int64)
        g = np.zeros((K, b - a, rmax + 1), np.int64)
        run_readings(L, int(Ns[i]), kp, rules, steps, discard, s0s[a:b], s1s[a:b], rmax, g_every, c, g)
        counters[:, a:b] = c
        gcount[:, a:b] = g

    _over_groups(starts, group)
    return counters, gcount


def run_batch_detected(L, N, starts, kp, rules, steps, discard, s0s, s1s, sites, interval, nint):
    """``run_batch`` of one density (every group has N vehicles) with loop detectors
    (``run_detected``): returns (counters[K, R, N_COUNTERS], dacc[K, R, nint, len(sites),
    counters.n_fields(vmax)]), each replica's the same in any batch, group and thread count."""
    K = np.size(rules)
    R = int(starts[-1])
    counters = np.zeros((K, R, N_COUNTERS), np.int64)
    dacc = np.zeros((K, R, nint, len(sites), D_PASS + kp.vmax), np.int64)

    def group(i, a, b):
        c = np.zeros((K, b - a, N_COUNTERS), np.int64)
        d = np.zeros((K, b - a, nint, len(sites), D_PASS + kp.vmax), np.int64)
        run_detected(L, N, kp, rules, steps, discard, s0s[a:b], s1s[a:b], sites, interval, c, d)
        counters[:, a:b] = c
        dacc[:, a:b] = d

    _over_groups(starts, group)
    return counters, dacc
