"""Structure-of-arrays kernels: R replicas of one point (L, N, vmax, p, q) advance together.

One module per concern: ``layout`` (the noalias rows, the lanes' integer type, the readings of a
group), ``draws``, ``ns`` (the NS step), ``nsos`` (the NSOS step), ``counting`` (counters, g(r),
the early stop), ``detectors`` and ``run`` (the entry points, exported here).

The innermost loop runs across replicas so that it vectorises (the scalar kernels of ``rules.py``
are bound by the latency of one random stream).  Per replica the arithmetic and the order of the
random draws are exactly those of ``rules.step_ns`` / ``rules.step_nsos``, so every replica ends
bit-identical to its scalar run (tests/test_determinism.py and tests/test_rules.py check this).

Legend.  Arrays are flat, element (slot j, replica r) at ``j*R + r``; a *row* is one slot of all
replicas, addressed by its offset ``j*R`` (unsigned, so numba emits no negative-index wrap-around):

  X, X_new     positions at t / after the step (double buffer; the caller swaps them)
  V            velocities (in: time t; out: t+1, in the new slot order)
  VN           velocities of the step in the old slot order (final once the row is done)
  SU           1 where the vehicle of that slot overtook successfully in this step
  FLAGS        the draws of the step, per slot and replica: the flag byte of decisions.py
  S0, S1       the xoroshiro128+ state of each replica (see stream.py)
  row          offset of the row being updated; lead: its leader's row (slot j+1);
  ahead, ahead2  the rows of slots j+2 and j+3 (the cell in front of the leader's new cell)
  *_w / *_r    the same array passed twice, for the row written and the rows only read: they never
               coincide, so the ``noalias`` promise below holds and LLVM vectorises the loop
  vs, zeros, draws, nsucc   per-replica sums of the step: velocities, zero gaps, overtaker draws,
               successful overtakes

Random groups are padded to whole vectors (``_group_width``; copies of lane 0, results dropped);
p = q = 0 groups stop early once every replica is stationary (``_settled``, exact; docs/model.md).
``run_readings`` runs the same replicas under K readings of rule 2(II) in one group of K blocks of
D lanes: the D lanes of block 0 draw, the other blocks copy their flags (the readings share the
random numbers), and the rows run over all K*D lanes (wider rows: a row's fixed cost is shared).

What keeps LLVM's loop vectoriser working: one small function per row loop, unsigned offsets,
``noalias`` on the row functions' pointer arguments, narrow lanes (int16 where the run fits, else
int32), the 64-bit random stream in a loop of its own, loads instead of gathers, and the NSOS
movement fused into the backward overtaking pass.  docs/performance.md has the numbers.
"""

from .layout import lane_type
from .run import run_batch, run_batch_detected, run_detected, run_group, run_readings

__all__ = ["lane_type", "run_batch", "run_batch_detected", "run_detected", "run_group", "run_readings"]
