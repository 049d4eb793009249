"""Loop-detector observables (docs/model.md, "Detectors"): what a virtual detector measures per
interval, and the checks of the detector settings shared by the ring and the open road.

The kernels (``nsos.kernels.detectors``) return, per interval k and detector d, the number n_v of
vehicles that crossed the detector's bond with speed v (v = 1 .. vmax), and the steps after which
the cell was occupied (by any vehicle, and by a standing one).  With one step = 1 s and one cell =
7.5 m (the usual NaSch calibration) an interval of T = 60 steps is the one-minute aggregate of the
empirical studies (Neubert et al., PRE 60, 6480 (1999); Knospe et al., J. Phys. A 33, L477 (2000)).
From them, in cells and steps (n = sum_v n_v):

  flow       J_k = n / T                          vehicles per step through the bond
  speed      v_k = sum_v v n_v / n                the mean speed of the vehicles that passed (NaN: none)
  occupancy  o_k = (sum_v n_v / v + s_k) / T      a loop's time occupancy: a vehicle at speed v covers
                                                  the cell for 1/v steps, a standing one (s_k steps)
                                                  for the whole step
  density    rho_k = J_k / v_k                    the hydrodynamic estimate of the empirical studies
                                                  (NaN where no vehicle passed)
  cell       c_k = (occupied steps) / T           the share of the steps after which the cell is occupied

The occupancy is the local density of the interval: the flow over the harmonic mean speed (the
space-mean speed) plus the standing vehicles, defined in every interval, jams included.  The
hydrodynamic estimate uses the arithmetic mean and misses standing vehicles; the cell share sees
a vehicle at speed v in only one of v cells (docs/model.md, "Detectors", compares the three).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kernels.counters import D_OCC, D_PASS, D_STOPPED, n_fields
from ..point.params import ParameterError

#: the columns of ``DetectorSeries.frame`` and of ``nsos simulate --detectors``' series file
SERIES_COLUMNS = ["seed", "site", "interval", "count", "flow", "speed", "occupancy", "density", "cell", "stopped"]
#: the local-density estimates a study can correlate with the flow (DetectorSeries methods)
DENSITIES = ("occupancy", "density", "cell")
#: one minute in steps (1 step = 1 s): the default detector interval
MINUTE = 60


def check_detectors(sites, interval: int, L: int, sampled: int, boundary: str = "ring") -> tuple[int, ...]:
    """The detector sites as a sorted tuple, or a ParameterError naming the bad value: sites must be
    distinct cells of the road (the open road: 1 .. L-1, the bond into the site lies inside it), the
    interval an integer in [1, sampled steps]."""
    if isinstance(interval, bool) or not isinstance(interval, (int, np.integer)) or interval < 1:
        raise ParameterError(f"interval={interval!r} is invalid: the detector interval must be an integer >= 1 (steps)")
    if interval > sampled:
        raise ParameterError(f"interval={interval} is invalid: it is longer than the {sampled} sampled steps "
                             "(steps - discard), so no interval would be complete")
    lo = 1 if boundary == "open" else 0
    out = []
    for s in sites:
        if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or not lo <= s <= L - 1:
            where = "1 .. L-1 on the open road" if boundary == "open" else "0 .. L-1"
            raise ParameterError(f"detector site {s!r} is invalid: sites must be integer cells {where} (L={L})")
        out.append(int(s))
    if len(set(out)) != len(out):
        raise ParameterError(f"detector sites {sorted(out)} are invalid: a site is given twice")
    if not out:
        raise ParameterError("no detector site given")
    return tuple(sorted(out))


def lookup(sites, L: int) -> np.ndarray:
    """lut[c] = the index of the detector at cell c, -1 where there is none."""
    lut = np.full(L, -1, np.int64)
    for d, s in enumerate(sites):
        lut[s] = d
    return lut


def accumulator(sites, interval: int, sampled: int, vmax: int) -> np.ndarray:
    """The kernels' (intervals, detectors, fields) array: complete intervals only."""
    return np.zeros((sampled // interval, len(sites), n_fields(vmax)), np.int64)


@dataclass(frozen=True)
class DetectorSeries:
    """The per-interval aggregates of one run's detectors (``counts[k, d, field]``)."""

    sites: tuple
    interval: int
    counts: np.ndarray
    seed: int = 0

    @property
    def intervals(self) -> int:
        return self.counts.shape[0]

    def passed(self) -> np.ndarray:
        """n_{k,d,v}: vehicles through the bond per interval, detector and speed v = 1 .. vmax."""
        return self.counts[:, :, D_PASS:]

    def count(self) -> np.ndarray:
        return self.passed().sum(axis=2)

    def flow(self) -> np.ndarray:
        """J_k: vehicles per step through each detector's bond, (intervals, detectors)."""
        return self.count() / self.interval

    def _speeds(self) -> np.ndarray:
        """v = 1 .. vmax, the speeds of passed()'s last axis."""
        return np.arange(1, self.passed().shape[2] + 1)

    def speed(self) -> np.ndarray:
        """Mean speed of the vehicles that passed in the interval (NaN where none did)."""
        n = self.count()
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(n > 0, (self.passed() * self._speeds()).sum(axis=2) / np.maximum(n, 1), np.nan)

    def occupancy(self) -> np.ndarray:
        """A loop's time occupancy: (sum over passing vehicles of 1/v + standing steps) / T."""
        return ((self.passed() / self._speeds()).sum(axis=2) + self.counts[:, :, D_STOPPED]) / self.interval

    def cell(self) -> np.ndarray:
        """The share of the interval's steps after which the detector cell is occupied."""
        return self.counts[:, :, D_OCC] / self.interval

    def stopped(self) -> np.ndarray:
        """Share of the interval's steps with a standing vehicle in the detector cell."""
        return self.counts[:, :, D_STOPPED] / self.interval

    def density(self) -> np.ndarray:
        """The hydrodynamic local density J_k / v_k (NaN where no vehicle passed)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.flow() / self.speed()

    def frame(self):
        """One row per (site, interval): SERIES_COLUMNS."""
        import pandas as pd

        k, d = np.meshgrid(np.arange(self.intervals), np.arange(len(self.sites)), indexing="ij")
        return pd.DataFrame({"seed": self.seed, "site": np.asarray(self.sites, np.int64)[d.ravel()],
                             "interval": k.ravel(), "count": self.count().ravel(), "flow": self.flow().ravel(),
                             "speed": self.speed().ravel(), "occupancy": self.occupancy().ravel(),
                             "density": self.density().ravel(), "cell": self.cell().ravel(),
                             "stopped": self.stopped().ravel()})[SERIES_COLUMNS]
