"""Numba kernels of the NS and NSOS ring automata and of the two-lane road (the only package that owns numba code).

  rules.py      the rules, one replica at a time: the specification (docs/model.md), checked
                step by step against the independent tests/reference.py
  lanes/        the fast structure-of-arrays implementation of the same rules (many replicas per
                call), bit-identical to rules.py per replica: one module per concern (layout,
                draws, the NS step, the NSOS step, counting, detectors, the entry points in run)
  stream.py     the per-replica random stream and the random initial state, shared by all
  decisions.py  the rules of one vehicle (acceleration, braking to the gap, random braking by
                state, rule 2(II)'s success test and failure branch, rule 4's swap), what a draw
                decides (braking, overtaker, the flag byte) and when a point draws nothing: called
                by every kernel, which owns only its layout, boundary and counting
  counters.py   the counters of a ring replica and how a step adds to them, shared by all
  twolane.py    the two-lane road (a driving and a passing lane), one replica per numba task
  runs/openroad.py   NS and NSOS between an entrance and an exit (the open road), one replica, with
                its loop detectors
  runs/detectors.py  virtual loop detectors on the ring (rules.py's replica, its state read after each
                step): the specification of the lanes' detectors (lanes.run_detected)
  reference.py  a plain baseline implementation, only for ``nsos bench``'s speed comparison

The entry points the API and the tools of benchmarks/ call are the ones exported here (and each
model's ``run_replica``/``run_batch``); the lanes' are Python functions that choose the integer
type and run the one numba function ``lanes.run._run_lanes``, the groups of a batch on threads.  The
files each model's results depend on are what the modules of its ``nsos.point.variants.Model.kernels``
import (nsos.point.sources).
"""
from .counters import C_DRAWS, C_PAIRS, C_SUCCESS, C_VSUM, C_VSUM_TRANSIENT, N_COUNTERS
from .lanes import run_batch, run_group, run_readings
from .rules import run_record, run_replica

__all__ = ["C_DRAWS", "C_PAIRS", "C_SUCCESS", "C_VSUM", "C_VSUM_TRANSIENT", "N_COUNTERS",
           "run_batch", "run_group", "run_readings", "run_record", "run_replica"]
