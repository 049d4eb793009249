"""The lanes' layout: the ``noalias`` jit option of the row functions, the lanes' integer type and how
many fit a vector, and how a group's readings of rule 2(II) reach the rows (one reading as a scalar,
several as per-lane buffers, typed at compile time)."""

import numpy as np
from numba import types
from numba.extending import overload

from nsos.point.vector_width import vector_bytes
from ..decisions import RULE_GAP, RULE_NS_FAILURE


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

# The rows compute in the lanes' integer type I (int16 or int32, an argument of every row function):
# numba widens every scalar integer operation to int64, and casting each result back with I lets
# LLVM narrow it again, so that a 512-bit vector holds 32 (int16) or 16 (int32) lanes.  Positions
# are unwrapped (at most 3L + 2*vmax + 1) and a step's velocity sum is at most L * vmax;
# params.check_params keeps both inside int32, and fits_int16 says when they fit int16.
INT16_MAX = 32767
#: bytes per vector of the loop vectoriser in this process (64 with nsos.point.vector_width's 512 bits); a
#: compile-time constant of the kernels, as the CPU features that fix it are part of numba's cache key
VECTOR_BYTES = vector_bytes()


# The readings of rule 2(II) a group runs: one (an integer, nsos.point.readings.READINGS' index) or several (an
# array, run_readings).  The helpers below are typed at compile time, so that a group of one reading
# compiles to the code of a scalar reading and the several-readings code is compiled only when used.
def _n_readings(rules):
    """How many readings: len(rules), or 1 for a single reading."""


@overload(_n_readings, inline="always")
def _n_readings_impl(rules):
    if isinstance(rules, types.Array):
        return lambda rules: rules.shape[0]
    return lambda rules: 1


def _reading(rules, k):
    """Reading k: rules[k], or the single reading."""


@overload(_reading, inline="always")
def _reading_impl(rules, k):
    if isinstance(rules, types.Array):
        return lambda rules, k: rules[k]
    return lambda rules, k: rules


def _row_readings(I, rules, buf, U):
    """What the overtaking row takes as BK and NF (``_row_overtake``): the buffers holding each
    lane's reading, or for a single reading the scalars themselves."""


@overload(_row_readings, inline="always")
def _row_readings_impl(I, rules, buf, U):
    if isinstance(rules, types.Array):
        return lambda I, rules, buf, U: (buf, U)
    return lambda I, rules, buf, U: (I(rules == RULE_GAP), np.uint8(rules == RULE_NS_FAILURE))


def _per_lane(a, off, r):
    """a[off + r] when the lanes' readings differ (a is a buffer), else a itself (a scalar)."""


@overload(_per_lane, inline="always")
def _per_lane_impl(a, off, r):
    if isinstance(a, types.Array):
        return lambda a, off, r: a[off + r]
    return lambda a, off, r: a


def fits_int16(L, vmax):
    """True when every position, intermediate and per-step sum of a run fits int16."""
    return 3 * L + 2 * vmax + 1 <= INT16_MAX and L * vmax <= INT16_MAX


def lane_type(L, vmax):
    """The lanes' integer type of a run: int16 where every value fits (``fits_int16``), else int32.
    Chosen here, before numba, so that a process compiles only the width it runs (each entry point's
    compilation holds all the code it calls: both widths in one function would double it)."""
    return np.int16 if fits_int16(L, vmax) else np.int32


def lanes_per_vector(I):
    """How many lanes of the integer type I a vector of VECTOR_BYTES holds."""
    return VECTOR_BYTES // np.dtype(I).itemsize
