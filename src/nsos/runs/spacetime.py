"""The space-time diagram of Fig. 2 as text: time downward, one 3-character cell per site."""

from __future__ import annotations

from .simulation import Record

EMPTY, ORDINARY, SUCCESS, FAILED = " * ", " {} ", "[{}]", "({})"
LEGEND = "'*' empty site, digit = velocity after moving; [v] overtaker that succeeded, (v) overtaker that failed"


def cell_grid(rec: Record, t: int) -> list[str]:
    """The L cells of row t (configuration after the moves of step t)."""
    L = rec.params.L
    cells = [EMPTY] * L
    for j in range(rec.x.shape[1]):
        v = int(rec.v[t, j])
        fmt = ORDINARY
        if rec.overtaker[t, j]:
            fmt = SUCCESS if rec.success[t, j] else FAILED
        cells[int(rec.x[t, j])] = fmt.format(v)
    return cells


def render(rec: Record, first: int = 0) -> str:
    """Rows t = first .. steps, each prefixed by t."""
    P = rec.params
    head = (f"NSOS space-time diagram: L={P.L} N={P.N} rho={P.rho:g} vmax={P.vmax} p={P.p:g} q={P.q:g} "
            f"seed={rec.seed}; space to the right, time downward")
    width = len(str(rec.x.shape[0] - 1))
    lines = [head]
    for t in range(first, rec.x.shape[0]):
        lines.append(f"{t:>{width}} " + "".join(cell_grid(rec, t)))
    lines.append(LEGEND)
    return "\n".join(lines)

