"""The rules of a step, each stated once for every kernel (docs/model.md): the decisions of one
vehicle from its local state (its velocity at t, its gap or headway, its leader's new velocity) and
the point's record, and the random decisions (docs/model.md, "The random stream"): which half of a
vehicle's 64-bit draw decides what, how a probability is compared, the flag byte the
structure-of-arrays rows read, and when a point draws no random number at all.

Every kernel -- the scalar ring (``rules.py``, the specification), the structure-of-arrays lanes
(``lanes/``), the two-lane road (``twolane.py``) and the open road (``runs/openroad.py``) -- calls these
functions and writes no rule line of its own; a kernel owns its layout, its boundary and its
counting.  They are inlined (``inline="always"``: numba copies them into the caller before it
types it, so the lanes' row loops still vectorise), and the arithmetic ones take the caller's
integer type ``I`` (the lanes' int16 or int32, ``I64`` elsewhere): numba widens ``v + 1`` to int64,
and the cast back keeps a lane's vector narrow.

A probability ``prob`` is the 32-bit threshold ``round(prob * 2**32)`` (``params.threshold``); an
event happens when its 32-bit half of the draw lies below it.  Bits 32..63 decide the random braking
(and an open road's entry), bits 0..31 the overtaker draw (the two-lane road's lane-change flag, an
open road's exit).

A point reaches every kernel as one ``params.KernelPoint`` (``params.Params.kernel_point``): the
thresholds of its probabilities and the code of its start configuration, so that a new parameter of
the decisions is one more entry of ``nsos.point.extensions`` and a change here, and the kernels that never
read it need no edit.  The random braking is velocity-dependent (slow-to-start, Barlovic et al.
1998): every kernel asks :func:`brake_threshold` with the vehicle's velocity at the start of the
step, p0 for a standing vehicle (v = 0), p for a moving one; p0 = p is the NS and NSOS braking bit
for bit.
"""

import numpy as np
from numba import int64, njit, uint64

from nsos.point.readings import READINGS  # absolute: benchmarks/ab_kernels.py loads this folder as a package of its own
from nsos.point.vector_width import has_avx512

#: the kernels take a reading of rule 2(II) (nsos.point.readings) as its index in READINGS
RULE_HEADWAY, RULE_GAP, RULE_NS_FAILURE = (READINGS.index(r) for r in ("headway", "gap", "ns-failure"))
#: the integer type of the kernels that keep their state in int64 (the lanes pass int16 or int32)
I64 = int64

LOW32 = uint64(0xFFFFFFFF)
#: AVX-512 compares unsigned 64-bit lanes into mask registers, which store bytes directly; AVX2 has
#: no unsigned compare and narrows its 64-bit masks to bytes with shuffles (:func:`flag_byte`)
MASK_COMPARES = has_avx512()

#: the flag byte of one vehicle's draw in the FLAGS rows of ``lanes/``: bit 0 the brake, bit 1 the overtaker
FLAG_BRAKE = 1
FLAG_OVERTAKER = 2


@njit(inline="always")
def draws_nothing(kp):
    """p = p0 = q = 0 (``kp`` a KernelPoint): the point's dynamics are deterministic and no kernel of
    the ring draws a random number (the stream stays where the initial state left it, and the early
    stop of ``lanes.counting`` applies).  The cost model asks the same (``draws_nothing.py_func``)."""
    return kp.p == 0 and kp.q == 0 and kp.p0 == 0


@njit(inline="always")
def brakes_nothing(kp):
    """p = p0 = 0: no vehicle ever brakes at random (the NS rules' draws are skipped)."""
    return kp.p == 0 and kp.p0 == 0


@njit(inline="always")
def velocity_dependent(kp):
    """Whether the braking of the point depends on the vehicle's velocity (:func:`brake_threshold`
    is not p for every vehicle): the structure-of-arrays rows then take their per-lane path."""
    return (kp.p0 != kp.p) | (kp.cruise != 0)


@njit(inline="always")
def cruising(v, kp):
    """Cruise control (Nagel & Paczuski 1995; docs/model.md, "Cruise control"): with ``kp.cruise``
    on, a vehicle that moves at vmax at the start of the step (``v``) does not brake at random."""
    return (kp.cruise != 0) & (v == kp.vmax)


@njit(inline="always")
def brake_threshold(v, kp):
    """The braking threshold of a vehicle whose velocity at the start of the step is ``v``: p0 if it
    stands (v = 0; Barlovic et al. 1998; docs/model.md, "Slow-to-start"), 0 if it cruises
    (:func:`cruising`), else p."""
    if v == 0:
        return kp.p0
    return uint64(0) if cruising(v, kp) else kp.p


@njit(inline="always")
def brake_by_velocity(v, kp, at_p, at_p0):
    """The random braking :func:`brake_threshold` gives a vehicle at velocity ``v`` from the
    decisions of one draw at p (``at_p``) and at p0 (``at_p0``): for the rows that draw once for
    lanes of different velocities (``lanes.draws._draws_by_velocity``)."""
    if v == 0:
        return at_p0
    return 0 if cruising(v, kp) else at_p


@njit(inline="always")
def brakes(r, thr):
    """The random braking of the draw ``r``: its high half below the threshold ``thr``
    (:func:`brake_threshold`; the open road's entry takes the same half)."""
    return (r >> uint64(32)) < thr


@njit(inline="always")
def overtakes(r, qthr):
    """The overtaker (lane-change) draw of ``r``: its low half below the threshold of q."""
    return (r & LOW32) < qthr


@njit(inline="always")
def below(u32, thr, bits):
    """2**bits - 1 where the 32-bit draw ``u32`` is below the threshold ``thr`` (<= 2**32), else 0.

    The top ``bits`` bits of the 64-bit difference, i.e. ``u32 < thr`` times 2**bits - 1: a
    compare would need an unsigned 64-bit one, which AVX2 lacks, and narrowing its mask to a
    byte costs shuffles (with ``bits`` = 2 and a mask the overtaker flag needs none; the draw
    loop of lanes/draws.py, docs/performance.md "Why the kernels are built as they are")."""
    return uint64(int64(u32) - int64(thr)) >> uint64(64 - bits)


@njit(inline="always")
def flag_byte(r, pthr, qthr, can):
    """The flag byte of the draw ``r``: FLAG_BRAKE if it brakes, plus FLAG_OVERTAKER if it overtakes
    and ``can`` (the slot may overtake).  The same byte either way, in the form each instruction set
    draws faster: compares on AVX-512 (MASK_COMPARES), else the sign bits of :func:`below`, whose
    overtaker bit needs no mask narrowed (paired on AVX2: NSOS 0.945-0.955x; docs/performance.md
    "Why the kernels are built as they are")."""
    if MASK_COMPARES:
        return brakes(r, pthr) * FLAG_BRAKE + FLAG_OVERTAKER * (overtakes(r, qthr) & can)
    return np.uint8(below(r >> uint64(32), pthr, 1) | (below(r & LOW32, qthr, 2) & uint64(FLAG_OVERTAKER * can)))


@njit(inline="always")
def brake_bit(flag):
    """1 where the flag byte says brake (its FLAG_BRAKE bit), else 0."""
    return flag & FLAG_BRAKE


@njit(inline="always")
def is_overtaker(flag):
    """Whether the flag byte says overtaker (FLAG_OVERTAKER, the byte's higher bit)."""
    return flag >= FLAG_OVERTAKER


# ---------------------------------------------------------------------------------------------------
# The rules of one vehicle (docs/model.md, "One time step t → t+1"): rules 1, 2(I), 2(II), 3 and 4


@njit(inline="always")
def accelerate(I, v, vmax):
    """Rule 1: the wished velocity min(v + 1, vmax) of a vehicle at velocity ``v``."""
    return min(I(v + 1), vmax)


@njit(inline="always")
def slow_down(I, vn, brake):
    """Rule 3: one cell less where the random braking ``brake`` (0/1 or a bool) decided so and the
    vehicle moves."""
    return I(vn - (brake & (vn > 0)))


@njit(inline="always")
def drive(I, v1, g, brake):
    """Rules 2(I) and 3 of an ordinary vehicle: its wished velocity ``v1`` (:func:`accelerate`)
    braked to its gap ``g`` (the empty cells ahead), then the random braking."""
    return slow_down(I, min(v1, g), brake)


@njit(inline="always")
def passes(overtaker, v1, reach, lead_ok, ahead_new, target):
    """Rule 2(II)'s success test: the vehicle is an ``overtaker`` (its draw), with its wished
    velocity ``v1`` it would reach beyond its leader's new cell (v1 > reach, reach = headway h + the
    leader's new velocity), its leader did not overtake in this step (``lead_ok``) and the cell
    ``target`` in front of the leader's new cell is empty at t + 1: the nearest vehicle ahead of the
    leader at t + 1 is not in it (its new cell ``ahead_new``)."""
    return overtaker & (v1 > reach) & lead_ok & (ahead_new != target)


@njit(inline="always")
def pass_speed(I, reach):
    """The velocity of a successful overtaker: into the cell in front of its leader's new cell."""
    return I(reach + 1)


@njit(inline="always")
def reading_back(rule):
    """How many cells further back than the headway reading the failure branch of reading ``rule``
    stays (1 for "gap": the printed formula with d = empty cells; docs/model.md)."""
    return rule == RULE_GAP


@njit(inline="always")
def reading_ns_failure(rule):
    """Whether the failure branch of reading ``rule`` is the ordinary rule 2(I) (ns-failure)."""
    return rule == RULE_NS_FAILURE


@njit(inline="always")
def failure_speed(I, h, reach, v1, lead_passed, back, ns_failure, brake):
    """Rule 2(II)'s failure branch: the velocity of an overtaker that does not pass (headway ``h`` to
    its leader, reach = h + the leader's new velocity, wished velocity ``v1``), braked by the same
    random decision ``brake`` as an ordinary vehicle.  As an ordinary vehicle where ``ns_failure``
    (:func:`reading_ns_failure`: min(v1, h - 1), the gap at t), else behind the leader's new cell,
    or behind the vehicle it passed where the leader overtook in this step (``lead_passed``), and
    ``back`` cells further (:func:`reading_back`)."""
    follow = I(I(I(reach - 1) - lead_passed) - back)
    v2 = max(min(I(h - 1) if ns_failure else follow, v1), I(0))
    return slow_down(I, v2, brake)


@njit(inline="always")
def swap_successes(x, v, succ, idx, nov):
    """Rule 4's swaps in a vehicle list: each successful overtaker among the ``nov`` slots of ``idx``
    takes the slot ahead of the vehicle it passed (successes are never adjacent, so the swaps are
    disjoint).  The lanes fuse the same swap into their rows (``lanes.nsos._row_overtake``)."""
    for i in range(nov):
        j = idx[i]
        if succ[j] != 0:
            tx = x[j]
            x[j] = x[j + 1]
            x[j + 1] = tx
            tv = v[j]
            v[j] = v[j + 1]
            v[j + 1] = tv
