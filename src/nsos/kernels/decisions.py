"""The random decisions of a step, each stated once for every kernel (docs/model.md, "The random
stream"): which half of a vehicle's 64-bit draw decides what, how a probability is compared, the
flag byte the structure-of-arrays rows read, and when a point draws no random number at all.

A probability ``prob`` is the 32-bit threshold ``round(prob * 2**32)`` (``params.threshold``); an
event happens when its 32-bit half of the draw lies below it.  Bits 32..63 decide the random braking
(and an open road's entry), bits 0..31 the overtaker draw (the two-lane road's lane-change flag, an
open road's exit).

A point reaches every kernel as one ``params.KernelPoint`` (``params.Params.kernel_point``): the
thresholds of its probabilities and the code of its start configuration, so that a new parameter of
the decisions is one more entry of ``nsos.extensions`` and a change here, and the kernels that never
read it need no edit.  The random braking is velocity-dependent (slow-to-start, Barlovic et al.
1998): every kernel asks :func:`brake_threshold` with the vehicle's velocity at the start of the
step, p0 for a standing vehicle (v = 0), p for a moving one; p0 = p is the NS and NSOS braking bit
for bit.
"""

import numpy as np
from numba import int64, njit, uint64

from nsos.vector_width import has_avx512  # absolute: benchmarks/ab_kernels.py loads this folder as a package of its own

LOW32 = uint64(0xFFFFFFFF)
#: AVX-512 compares unsigned 64-bit lanes into mask registers, which store bytes directly; AVX2 has
#: no unsigned compare and narrows its 64-bit masks to bytes with shuffles (:func:`flag_byte`)
MASK_COMPARES = has_avx512()

#: the flag byte of one vehicle's draw in ``lanes.py``'s FLAGS rows: bit 0 the brake, bit 1 the overtaker
FLAG_BRAKE = 1
FLAG_OVERTAKER = 2


@njit(inline="always")
def draws_nothing(kp):
    """p = p0 = q = 0 (``kp`` a KernelPoint): the point's dynamics are deterministic and no kernel of
    the ring draws a random number (the stream stays where the initial state left it, and the early
    stop of ``lanes.py`` applies).  The cost model asks the same (``draws_nothing.py_func``)."""
    return kp.p == 0 and kp.q == 0 and kp.p0 == 0


@njit(inline="always")
def brakes_nothing(kp):
    """p = p0 = 0: no vehicle ever brakes at random (the NS rules' draws are skipped)."""
    return kp.p == 0 and kp.p0 == 0


@njit(inline="always")
def slow_to_start(kp):
    """p0 != p: the braking depends on the velocity (the structure-of-arrays rows take their own path)."""
    return kp.p0 != kp.p


@njit(inline="always")
def brake_threshold(v, kp):
    """The braking threshold of a vehicle whose velocity at the start of the step is ``v``: p0 if it
    stands (v = 0), else p (Barlovic et al. 1998; docs/model.md, "Slow-to-start")."""
    return kp.p0 if v == 0 else kp.p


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
    loop of lanes.py, docs/performance.md "Why the kernels are built as they are")."""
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
