"""What the workflow simulates: the curves (parameter point sets) each figure needs, from a config.

A *curve* is one rho sweep at fixed (L, vmax, p, q, steps, discard, rmax, g_every).  Its id keys
the simulation outputs by physics, not by figure, so a curve shared by several figures (e.g.
p = q = 0.25, vmax = 5 in Figs. 3, 4 and 7) is simulated once.  Used by ``workflow/rules`` and by
``nsos estimate``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from .params import n_vehicles


def _num(x) -> str:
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


@dataclass(frozen=True)
class Curve:
    L: int
    vmax: int
    p: float
    q: float
    steps: int
    discard: int
    grid: str
    rhos: tuple
    rmax: int = 0
    g_every: int = 1
    seeds: int = 0  # seeds simulated per density (0: the figure's ``seeds``); not part of the id
    rule: str = "headway"  # the reading of rule 2(II) (params.RULES); irrelevant, so "headway", at q = 0

    def __post_init__(self):
        if self.q == 0 and self.rule != "headway":  # q = 0 is the NS model under every reading: one curve
            object.__setattr__(self, "rule", "headway")

    @property
    def id(self) -> str:
        s = f"L{self.L}_v{self.vmax}_p{_num(self.p)}_q{_num(self.q)}_t{self.steps}_d{self.discard}"
        if self.rmax:
            s += f"_r{self.rmax}g{self.g_every}"
        s += f"_{self.grid}"
        return s if self.rule == "headway" else s + "_" + self.rule.replace("-", "")

    def updates_per_seed(self) -> int:
        """Vehicle-updates of one seed over the whole rho sweep."""
        return sum(n_vehicles(self.L, r) for r in self.rhos) * self.steps


@dataclass
class Plan:
    config: dict
    curves: dict = field(default_factory=dict)  # id -> Curve
    figure_curves: dict = field(default_factory=dict)  # fig number -> [curve ids]
    figure_names: dict = field(default_factory=dict)  # fig number -> file stem (Figure.name)

    def add(self, fig: int, c: Curve):
        """Add a figure's curve; a curve shared by figures asking for different seed counts is
        simulated with the largest (seed s is the same run whichever figure asks for it)."""
        old = self.curves.get(c.id)
        if old is None or old.seeds < c.seeds:
            self.curves[c.id] = c
        self.figure_curves.setdefault(fig, [])
        if c.id not in self.figure_curves[fig]:
            self.figure_curves[fig].append(c.id)

    @property
    def seeds(self) -> int:
        """The config-wide default number of seeds (a figure's ``seeds`` overrides it)."""
        return int(self.config["seeds"])

    def seed_blocks(self, curve_id: str) -> list[tuple[int, int]]:
        """Inclusive (first, last) seed of each job of a curve; the blocks tile 0 .. seeds-1 in
        steps of seeds_per_job (larger than seeds: one job per curve)."""
        n = self.curves[curve_id].seeds
        k = min(int(self.config["seeds_per_job"]), n)
        return [(a, min(a + k, n) - 1) for a in range(0, n, k)]

    def block_names(self, curve_id: str) -> list[str]:
        return [block_name(b) for b in self.seed_blocks(curve_id)]

    def jobs(self) -> int:
        return sum(len(self.seed_blocks(i)) for i in self.curves)


def block_name(block: tuple[int, int]) -> str:
    """'0000-0099' for the inclusive seed block (0, 99); :func:`parse_block` inverts it."""
    return f"{block[0]:04d}-{block[1]:04d}"


def parse_block(name: str) -> tuple[int, int]:
    a, b = name.split("-")
    return int(a), int(b)


class ConfigError(ValueError):
    """A config value the schema cannot rule out; the message names the key."""


class CurveMaker:
    """Builds the curves of a figure from the config-wide defaults (L, vmax, steps, discard, the
    named grids and the g(r) settings); handed to each registry entry's ``curves``."""

    def __init__(self, config: dict):
        self.config = config
        self.grids = {k: tuple(expand_grid(v)) for k, v in config["grids"].items()}

    def stationary(self, grid, p, q, vmax=None, L=None, steps=None, discard=None, g=False) -> Curve:
        c = self.config
        corr = c["correlation"]
        return Curve(int(c["L"] if L is None else L), int(c["vmax"] if vmax is None else vmax), float(p), float(q),
                     int(c["steps"] if steps is None else steps), int(c["discard"] if discard is None else discard),
                     grid, self.grids[grid], int(corr["rmax"]) if g else 0, int(corr["g_every"]) if g else 1)

    def relaxation(self, grid, p, q, L, relax_factor, T, rhos=None, seeds=0) -> Curve:
        """A run of relax_factor * L transient steps (sampled for eq. 2), then T stationary steps; on
        the named grid, or on ``rhos`` (then ``grid`` only names them in the curve id)."""
        t_relax = int(relax_factor) * int(L)
        return Curve(int(L), int(self.config["vmax"]), float(p), float(q), t_relax + int(T), t_relax, grid,
                     self.grids[grid] if rhos is None else tuple(rhos), seeds=int(seeds))


def critical_grid(L: int, vmax: int, c: float, k: int) -> tuple:
    """Densities N/L around rho_c = 1/(vmax+1) scaled with the ring (Fig. 9): N = L/(vmax+1) +
    round(j c sqrt(L)) for j = -k .. k, i.e. rho_c + j c / sqrt(L) rounded to whole vehicles, so the
    grid contains rho_c itself and resolves a peak whose width shrinks like 1/sqrt(L) equally well
    at every L.  L must be a multiple of vmax + 1."""
    n_c = L // (vmax + 1)
    ns = sorted({n_c + int(math.floor(j * c * math.sqrt(L) + 0.5)) for j in range(-k, k + 1)})
    return tuple(n / L for n in ns if 0 < n <= L)


def check_config(config: dict, figures=None) -> None:
    """Cross-key checks the JSON schema cannot express; ConfigError names the offending key."""
    from .figures import FIGURES

    c = config
    if c["discard"] >= c["steps"]:
        raise ConfigError(f"config key 'discard' ({c['discard']}) must be smaller than 'steps' ({c['steps']})")
    for name, items in c["grids"].items():
        try:
            vals = expand_grid(items)
        except ValueError as e:
            raise ConfigError(f"config key 'grids.{name}' has a malformed 'start:stop:step' entry: {items} ({e})") from None
        bad = [v for v in vals if not 0 < v <= 1]
        if bad or not vals:
            raise ConfigError(f"config key 'grids.{name}' has densities outside (0, 1]: {bad or items}")
    for fig in FIGURES if figures is None else figures:
        spec = c["figures"].get(fig.key, {})
        for key in ("grid", "det_grid"):
            if key in spec and spec[key] not in c["grids"]:
                raise ConfigError(f"config key 'figures.{fig.key}.{key}' names an unknown grid '{spec[key]}'")
        msg = fig.check(spec, c) if fig.check else None
        if msg:
            raise ConfigError(f"config key 'figures.{fig.key}.{msg}")
    rings = [c["L"]] + [spec["det_L"] for spec in c["figures"].values() if "det_L" in spec]
    if c["correlation"]["rmax"] >= min(rings):
        raise ConfigError(f"config key 'correlation.rmax' ({c['correlation']['rmax']}) must be smaller than L")


def build(config: dict, figures=None) -> Plan:
    """All simulated curves of the registry's figures (``nsos.figures.FIGURES`` unless given) for a
    validated config (workflow/schemas/config.schema.yaml), under its reading ``rule`` of rule 2(II)."""
    from .figures import FIGURES

    plan = Plan(config)
    make = CurveMaker(config)
    for fig in FIGURES if figures is None else figures:
        if fig.curves is not None:
            plan.figure_names[fig.number] = fig.name
            spec = config["figures"][fig.key]
            seeds = int(spec.get("seeds", config["seeds"]))
            for curve in fig.curves(spec, make):
                plan.add(fig.number, replace(curve, seeds=curve.seeds or seeds, rule=config.get("rule", "headway")))
    return plan


# --- the cost model: what a job costs, for scheduling and for ``nsos estimate`` -----------------

#: ns per vehicle-update inside the jobs of the full run under the two-job load (median per kind,
#: docs/performance.md); the workflow orders its simulation jobs by the time these predict
LOADED_NS_PER_UPDATE = {"det": 0.38, "ns": 0.76, "nsos": 1.8}
#: curves that accumulate g(r) cost about this many times more per update (docs/performance.md)
G_COST_FACTOR = 3
#: seconds of interpreter start, imports and numba cache load per simulation job (1.0-1.4 s measured
#: on the 2-core reference machine, docs/performance.md)
JOB_OVERHEAD_S = 1.2


def kind(c: Curve) -> str:
    """Which kernel path a curve runs: deterministic (p = q = 0), NS (q = 0) or NSOS."""
    return "nsos" if c.q > 0 else ("det" if c.p == 0 else "ns")


def job_updates(plan: Plan, curve_id: str, block: tuple[int, int]) -> int:
    """Vehicle-updates of one simulation job (curve, inclusive seed block)."""
    a, b = block
    return plan.curves[curve_id].updates_per_seed() * (b - a + 1)


def job_runtime_min(plan: Plan, curve_id: str, block) -> int:
    """Minutes a simulation job may take (for cluster executors): its vehicle-updates at a
    pessimistic 10 ns per update, at least 5 minutes."""
    return max(5, int(job_updates(plan, curve_id, block) * 10e-9 / 60) + 1)


def job_priority(plan: Plan, curve_id: str, block) -> int:
    """Longest simulation jobs first, so that a run does not end with one long job on one core
    while the other idles: priority = 1 + expected kernel seconds."""
    c = plan.curves[curve_id]
    ns = LOADED_NS_PER_UPDATE[kind(c)] * (G_COST_FACTOR if c.rmax else 1)
    return 1 + int(job_updates(plan, curve_id, block) * ns * 1e-9)


def summary(plan: Plan, ns_per_update: dict | None = None) -> list[dict]:
    """Per figure: curves, new curves, simulation jobs, vehicle-updates, NSOS updates and, with
    ``ns_per_update`` per kernel kind, the core-seconds they cost (shared curves counted where
    first used)."""
    seen: set = set()
    rows = []
    for fig in sorted(plan.figure_curves):
        ids = plan.figure_curves[fig]
        new = [i for i in ids if i not in seen]
        seen.update(ids)
        upd = {i: plan.curves[i].updates_per_seed() * plan.curves[i].seeds for i in new}
        row = {"figure": plan.figure_names[fig], "curves": len(ids), "new_curves": len(new),
               "jobs": sum(len(plan.seed_blocks(i)) for i in new),
               "updates": sum(upd.values()),
               "nsos_updates": sum(u for i, u in upd.items() if plan.curves[i].q > 0)}
        if ns_per_update is not None:
            row["core_s"] = sum(u * ns_per_update[kind(plan.curves[i])] * 1e-9 for i, u in upd.items())
        rows.append(row)
    return rows
