"""One NS step (q = 0) of all lanes, row by row: rules 1-3 and the move, each row beside its draws."""

from numba import njit, uint64

from ..decisions import accelerate, brake_bit, brakes_nothing, slow_down, velocity_dependent
from .draws import _row_brakes, _row_brakes_by_velocity
from .layout import _ROW


@njit(cache=True, **_ROW)
def _row_ns(I, lead_off, vmax, X, row, X_lead, lead, V, FLAGS, vs, zeros, R):
    """Rules 1-3 and the move of one row (NS, q = 0) given its brake flags; the leader's position
    is ``X_lead[lead + r] + lead_off`` (lead_off = L for slot N-1, whose leader is slot 0)."""
    for r in range(R):
        xr = X[row + r]
        g = I(I(X_lead[lead + r] + lead_off) - xr - 1)
        zeros[r] += g == 0
        vn = min(accelerate(I, V[row + r], vmax), g)
        vn = slow_down(I, vn, brake_bit(FLAGS[r]))  # the flag loaded after the gap: the order LLVM schedules best
        V[row + r] = vn
        X[row + r] = I(xr + vn)
        vs[r] += vn


@njit(cache=True, **_ROW)
def _row_deterministic(I, lead_off, vmax, X, row, X_lead, lead, V, vs, zeros, R):
    """p = q = 0: the same row without any random number (kept apart: no flag load, faster)."""
    for r in range(R):
        xr = X[row + r]
        g = I(I(X_lead[lead + r] + lead_off) - xr - 1)
        zeros[r] += g == 0
        vn = min(accelerate(I, V[row + r], vmax), g)  # rules 1 and 2(I); no random braking
        V[row + r] = vn
        X[row + r] = I(xr + vn)
        vs[r] += vn


@njit(inline="always")
def _step_ns(I, L, N, kp, X, V, FLAGS, S0, S1, x0, vs, zeros):
    """One NS step of all replicas in place; slot N-1 reads slot 0's position of time t from x0.
    Each row draws before it moves, so V's row is still the velocity at t when slow-to-start reads it."""
    R = uint64(S0.shape[0])
    L_ = I(L)
    vmax_ = I(kp.vmax)
    for r in range(R):
        x0[r] = X[r]  # slot 0 moves first; slot N-1 needs where it was
    pthr = kp.p
    if velocity_dependent(kp):
        for j in range(N - 1):
            _row_brakes_by_velocity(kp, S0, S1, FLAGS, V, uint64(j) * R, R)
            _row_ns(I, I(0), vmax_, X, uint64(j) * R, X, uint64(j + 1) * R, V, FLAGS, vs, zeros, R)
        _row_brakes_by_velocity(kp, S0, S1, FLAGS, V, uint64(N - 1) * R, R)
        _row_ns(I, L_, vmax_, X, uint64(N - 1) * R, x0, uint64(0), V, FLAGS, vs, zeros, R)
    elif not brakes_nothing(kp):
        for j in range(N - 1):
            _row_brakes(pthr, S0, S1, FLAGS, R)
            _row_ns(I, I(0), vmax_, X, uint64(j) * R, X, uint64(j + 1) * R, V, FLAGS, vs, zeros, R)
        _row_brakes(pthr, S0, S1, FLAGS, R)
        _row_ns(I, L_, vmax_, X, uint64(N - 1) * R, x0, uint64(0), V, FLAGS, vs, zeros, R)
    else:
        for j in range(N - 1):
            _row_deterministic(I, I(0), vmax_, X, uint64(j) * R, X, uint64(j + 1) * R, V, vs, zeros, R)
        _row_deterministic(I, L_, vmax_, X, uint64(N - 1) * R, x0, uint64(0), V, vs, zeros, R)
