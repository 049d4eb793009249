"""The counters of a ring replica, summed over a run (``runs/observables.py`` builds the observables from
them), and how one step adds to them: shared by every kernel of the ring and the two-lane road; and
the fields of a loop detector's per-interval aggregate (docs/model.md, "Detectors"), shared by the
ring's kernels (``rules.py``, ``lanes/``) and the open road's, with what a detector on the ring
reads after a step (``record_ring``)."""

from numba import int64, njit

C_VSUM = 0  # sum of v_j(t) over the sampled steps                         -> flow, eq. (f)
C_VSUM_TRANSIENT = 1  # sum of v_j(t) over 1 <= t < discard                 -> relaxation, eq. (2)
C_PAIRS = 2  # sum over sampled t of #(adjacent occupied pairs)             -> m, eq. (1)
C_DRAWS = 3  # overtaker draws in the sampled steps                        -> S, eq. (4)
C_SUCCESS = 4  # successful overtakes in the sampled steps                 -> S, eq. (4)
N_COUNTERS = 5

# acc[k, d, field] of interval k at detector d (nsos.runs.detection builds the observables from them)
D_OCC = 0  # steps after which the cell is occupied
D_STOPPED = 1  # steps after which a standing vehicle (v = 0) occupies it
D_PASS = 2  # D_PASS + v - 1: vehicles that crossed the detector's bond with speed v (>= 1)


def n_fields(vmax):
    """The last axis of a detector accumulator."""
    return D_PASS + vmax


@njit(inline="always")
def step_sums(t, discard, vs, zeros, draws, successes):
    """What step t adds to each counter, in the order of the C_* indices: its speed sum ``vs``,
    draws and successes where t is sampled (t > discard; the speeds of 1 <= t < discard into the
    transient sum), and ``zeros``, the adjacent pairs of the configuration it started from (time
    t - 1), where t - 1 is sampled.  The final configuration's pairs (t = steps) are the caller's
    to add.  A tuple rather than a counters array, so that a kernel holding many replicas' counters
    adds them by index (an array view per replica and step costs the lanes' sparse rows a few %)."""
    sampled = t > discard
    return (int64(vs) if sampled else int64(0), int64(vs) if t < discard else int64(0),
            int64(zeros) if t - 1 > discard else int64(0), int64(draws) if sampled else int64(0),
            int64(successes) if sampled else int64(0))


@njit(inline="always")
def count_step(counters, t, discard, vs, zeros, draws, successes):
    """Step t's sums (:func:`step_sums`) into one replica's ``counters``."""
    add = step_sums(t, discard, vs, zeros, draws, successes)
    for c in range(N_COUNTERS):
        counters[c] += add[c]


@njit(inline="always")
def count_crossing(acc, k, d, v):
    """A vehicle crossed the bond of detector ``d`` (-1: no detector there) with speed ``v`` in a
    step of interval k (the lanes' detectors, ``lanes.detectors``, add the same to their records)."""
    if d >= 0:
        acc[k, d, D_PASS + v - 1] += 1


@njit(inline="always")
def count_occupant(acc, k, d, v):
    """After a step of interval k a vehicle with speed ``v`` occupies the cell of detector ``d``
    (-1: none): the cell is occupied, and by a standing vehicle where v = 0."""
    if d >= 0:
        acc[k, d, D_OCC] += 1
        acc[k, d, D_STOPPED] += v == 0


@njit(inline="always")
def record_ring(x, v, N, L, lut, acc, k):
    """Add the ring's configuration after a step (positions x, speeds = displacements v) to interval
    k of the detectors: a detector at site s counts the vehicles that crossed the bond (s - 1, s) in
    the step (old position < s <= new position) by speed, the steps after which its cell is
    occupied and those with a standing vehicle in it; ``lut[c]`` is the detector index of cell c
    (-1: none), so a step costs O(N * vmax) whatever the number of detectors."""
    for j in range(N):
        xj = x[j]
        vj = v[j]
        count_occupant(acc, k, lut[xj], vj)
        for c in range(vj):  # the cells xj - vj + 1 .. xj were entered in this step
            cell = xj - c
            if cell < 0:
                cell += L
            count_crossing(acc, k, lut[cell], vj)
