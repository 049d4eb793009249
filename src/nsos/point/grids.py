"""Density grids and the labels of parameter values in file names (imports nothing of nsos).

A grid is a list of numbers and 'start:stop:step' strings (config key ``grids``, the CLI's
``--rho``); :func:`critical_grid` is Fig. 9's grid around rho_c scaled with the ring length.
"""

from __future__ import annotations

import math


def label(x) -> str:
    """Compact, exact-enough label of a parameter value for file names ('0.25', '0', '0.008')."""
    return format(float(x), ".12g")


def expand_grid(items) -> list[float]:
    """A grid is a list of numbers and 'start:stop:step' strings (stop included when on the grid);
    the densities come back sorted, each once.  ValueError names a malformed segment."""
    out: list[float] = []
    for it in items:
        if isinstance(it, str):
            try:
                a, b, c = (float(t) for t in it.split(":"))
            except ValueError:
                raise ValueError(f"malformed 'start:stop:step' segment {it!r}") from None
            if not c > 0 or b < a:
                raise ValueError(f"segment {it!r} needs step > 0 and stop >= start")
            n = int((b - a) / c + 1e-9)  # the tolerance keeps a stop that lies on the grid
            out += [round(a + k * c, 12) for k in range(n + 1)]
        else:
            out.append(float(it))
    return sorted(set(out))


def critical_grid(L: int, vmax: int, c: float, k: int) -> tuple:
    """Densities N/L around rho_c = 1/(vmax+1) scaled with the ring (Fig. 9): N = L/(vmax+1) + j s
    for j = -k .. k, in uniform steps of s = max(1, round(c sqrt(L))) vehicles, i.e. rho_c + j c/sqrt(L)
    to whole vehicles, so the grid contains rho_c itself and resolves a peak whose width shrinks like
    1/sqrt(L) equally well at every L.  L must be a multiple of vmax + 1."""
    n_c = L // (vmax + 1)
    s = max(1, int(math.floor(c * math.sqrt(L) + 0.5)))
    return tuple((n_c + j * s) / L for j in range(-k, k + 1) if 0 < n_c + j * s <= L)
