"""The random draws of a step in the lanes: each replica's stream in slot order, the flag byte of
``decisions.flag_byte`` per slot and lane (NSOS: the whole step at once; NS: row by row), and the
per-lane path where the braking depends on the velocity (``decisions.velocity_dependent``)."""

import numpy as np
from numba import njit, uint64

from ..decisions import FLAG_BRAKE, FLAG_OVERTAKER, brake_by_velocity, brake_threshold, brakes, flag_byte
from ..stream import next_draw
from .layout import _ROW


@njit(cache=True, **_ROW)
def _draws(pthr, qthr, S0, S1, FLAGS, N, R):
    """The draws of a whole NSOS step, row after row (each replica's stream in slot order):
    FLAGS[j*R + r] = decisions.flag_byte for the D = len(S0) lanes that draw; slots 0 and N-1
    are never overtakers.  With R = K*D lanes (K readings of rule 2(II) of the same seeds,
    ``run_readings``) the flags of lane r are copied to lanes r + k*D: the readings share every
    random number (common random numbers), so the stream is drawn once.  One call for all rows,
    so that rules 1-2(I) can run inside the backward overtaking rows; a loop of its own (64-bit
    lanes), kept short: ``_step_sums`` counts the overtakers from FLAGS."""
    D = uint64(S0.shape[0])
    for j in range(N):
        can = (j >= 1) & (j <= N - 2)
        row = uint64(j) * R
        for r in range(D):
            rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
            FLAGS[row + r] = flag_byte(rnd, pthr, qthr, can)
        for o in range(row + D, row + R, D):
            for r in range(D):
                FLAGS[o + r] = FLAGS[row + r]


@njit(cache=True, **_ROW)
def _draws_by_velocity(kp, S0, S1, FLAGS, V, N, R):
    """``_draws`` where the braking depends on the velocity (``decisions.velocity_dependent``): a
    lane's brake bit depends on its own velocity at t (``V``), which the K readings of a replica do
    not share.  The D drawing lanes store both decisions of their high half (FLAG_BRAKE at p, bit 2
    at p0), every lane copies them, and each lane then keeps the one its velocity selects
    (``decisions.brake_by_velocity``), so the readings still share every random number."""
    D = uint64(S0.shape[0])
    for j in range(N):
        can = (j >= 1) & (j <= N - 2)
        row = uint64(j) * R
        for r in range(D):
            rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
            FLAGS[row + r] = np.uint8(flag_byte(rnd, kp.p, kp.q, can)) | np.uint8(brakes(rnd, kp.p0) * 4)
        for o in range(row + D, row + R, D):
            for r in range(D):
                FLAGS[o + r] = FLAGS[row + r]
        for r in range(R):
            fl = np.int64(FLAGS[row + r])
            FLAGS[row + r] = np.uint8((fl & FLAG_OVERTAKER) | brake_by_velocity(V[row + r], kp, fl & FLAG_BRAKE, fl >> 2))


@njit(cache=True, **_ROW)
def _row_brakes(pthr, S0, S1, FLAGS, R):
    """The draws of one NS row (FLAGS[r] = brake): NS takes them row by row, beside the row that
    uses them (paired runs: 1.16-1.19x the time when one call draws the whole step first)."""
    for r in range(R):
        rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
        FLAGS[r] = brakes(rnd, pthr)


@njit(cache=True, **_ROW)
def _row_brakes_by_velocity(kp, S0, S1, FLAGS, V, row, R):
    """``_row_brakes`` where the braking depends on the velocity: each lane's threshold by its
    velocity at t (V's row; ``decisions.brake_threshold``)."""
    for r in range(R):
        rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
        FLAGS[r] = brakes(rnd, brake_threshold(V[row + r], kp))
