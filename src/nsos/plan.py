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


def rule_suffix(rule: str) -> str:
    """What a reading of rule 2(II) appends to a curve's id: nothing for the default "headway"."""
    return "" if rule == "headway" else "_" + rule.replace("-", "")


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
        return s + rule_suffix(self.rule)

    def simulated_steps(self) -> int:
        """Steps one run is predicted to simulate: all, except that a p = q = 0 run without g(r)
        stops once its replicas are in an invariant set of the deterministic rules
        (kernels.run_group); the groups of config.yaml stop within 0.17 L + 64 steps at vmax = 5
        and 0.45 L at vmax = 1, L = 1000 (docs/model.md), so L/5 + 512 is charged."""
        if kind(self) == "det" and not self.rmax:
            return min(self.steps, self.L // 5 + 512)
        return self.steps

    def updates_per_seed(self) -> int:
        """Vehicle-updates of one seed over the whole rho sweep (``simulated_steps`` each)."""
        return sum(n_vehicles(self.L, r) for r in self.rhos) * self.simulated_steps()


@dataclass
class Plan:
    config: dict
    curves: dict = field(default_factory=dict)  # id -> Curve
    figure_curves: dict = field(default_factory=dict)  # fig number -> [curve ids]
    figure_names: dict = field(default_factory=dict)  # fig number -> file stem (Figure.name)
    cap_s: float | None = None  # longest job of the layout (None: total work / plan_cores)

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
        """Inclusive (first, last) seed of each block of ``seeds_per_job`` seeds of a curve (larger
        than seeds: one block); :meth:`blocks` may split them further."""
        n = self.curves[curve_id].seeds
        k = min(int(self.config["seeds_per_job"]), n)
        return [(a, min(a + k, n) - 1) for a in range(0, n, k)]

    def blocks(self, curve_id: str) -> list["Block"]:
        """The simulation jobs of a curve: its seed blocks, each split when it would run longer
        than :meth:`job_cap_s` (the total work over ``plan_cores``) -- first into runs of
        consecutive densities, which keeps every seed of the block in one SoA group (the kernels
        are 2-4 times slower per update below 16 lanes), then, where one density is still too
        long, into smaller seed blocks.  The layout never changes a result (tables are sorted)."""
        if curve_id not in self._blocks:
            c = self.curves[curve_id]
            cap = self.job_cap_s()
            out = []
            for seeds in self.seed_blocks(curve_id):
                out += _split(c, seeds, cap)
            self._blocks[curve_id] = out
        return self._blocks[curve_id]

    def job_cap_s(self) -> float:
        """Longest predicted job the layout allows: total predicted work / plan_cores (a job longer
        than that is the critical path on plan_cores cores); infinite for one core."""
        if self.cap_s is None:
            cores = int(self.config.get("plan_cores", 2))
            work = sum(curve_cost_s(c) for c in self.curves.values())
            self.cap_s = work / cores if cores > 1 else math.inf
        return self.cap_s

    def block_names(self, curve_id: str) -> list[str]:
        return [b.name for b in self.blocks(curve_id)]

    def jobs(self) -> int:
        return sum(len(self.blocks(i)) for i in self.curves)

    def job_list(self) -> list[tuple[str, "Block"]]:
        """Every simulation job (curve id, block)."""
        return [(i, b) for i in self.curves for b in self.blocks(i)]

    def __post_init__(self):
        self._blocks: dict = {}


@dataclass(frozen=True)
class Block:
    """One simulation job's share of a curve: seeds a..b and the densities rhos[i..j] (inclusive;
    None: all of them)."""

    seeds: tuple[int, int]
    rhos: tuple[int, int] | None = None

    @property
    def name(self) -> str:
        """'0000-0099' (all densities) or '0000-0099_r003-005'; :func:`parse_block` inverts it."""
        s = f"{self.seeds[0]:04d}-{self.seeds[1]:04d}"
        return s if self.rhos is None else s + f"_r{self.rhos[0]:03d}-{self.rhos[1]:03d}"

    def n_seeds(self) -> int:
        return self.seeds[1] - self.seeds[0] + 1

    def densities(self, c: Curve) -> tuple:
        return c.rhos if self.rhos is None else c.rhos[self.rhos[0]:self.rhos[1] + 1]


def parse_block(name: str) -> Block:
    seeds, _, rhos = name.partition("_r")
    a, b = seeds.split("-")
    r = tuple(int(t) for t in rhos.split("-")) if rhos else None
    return Block((int(a), int(b)), r)


def _density_runs(weights: list, n: int) -> list[tuple[int, int]]:
    """``n`` runs of consecutive indices of about equal total weight (inclusive (first, last))."""
    target = sum(weights) / n
    runs, start, acc = [], 0, 0.0
    for i, w in enumerate(weights):
        acc += w
        if acc >= target * (len(runs) + 1) - 1e-9 and len(runs) < n - 1 and i < len(weights) - 1:
            runs.append((start, i))
            start = i + 1
    runs.append((start, len(weights) - 1))
    return runs


def _split(c: Curve, seeds: tuple[int, int], cap: float) -> list[Block]:
    """A seed block as jobs of at most ``cap`` predicted seconds where the curve allows it: the
    fewest runs of consecutive densities that fit (a density's cost is proportional to its N), and
    only where a single density is longer than cap, smaller seed blocks (multiples of 16 lanes)."""
    whole = Block(seeds)
    if job_cost_s(c, whole) <= cap:
        return [whole]
    weights = [n_vehicles(c.L, r) for r in c.rhos]
    per_weight = job_cost_s(c, whole) / sum(weights)
    n = min(len(weights), math.ceil(job_cost_s(c, whole) / cap))
    while True:
        runs = _density_runs(weights, n)
        if n == len(weights) or max(sum(weights[a:b + 1]) for a, b in runs) * per_weight <= cap:
            break
        n += 1
    out = []
    for a, b in runs:
        blk = Block(seeds, None if (a, b) == (0, len(weights) - 1) else (a, b))
        n_seeds = blk.n_seeds()
        k = min(n_seeds, math.ceil(job_cost_s(c, blk) / cap))
        size = math.ceil(n_seeds / k)
        if 16 < size < n_seeds:
            size = math.ceil(size / 16) * 16  # whole 256-bit int16 vectors, half a 512-bit one (docs/performance.md, item 14)
        for s0 in range(seeds[0], seeds[1] + 1, size):
            out.append(Block((s0, min(s0 + size - 1, seeds[1])), blk.rhos))
    return out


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
    """Densities N/L around rho_c = 1/(vmax+1) scaled with the ring (Fig. 9): N = L/(vmax+1) + j s
    for j = -k .. k, in uniform steps of s = max(1, round(c sqrt(L))) vehicles, i.e. rho_c + j c/sqrt(L)
    to whole vehicles, so the grid contains rho_c itself and resolves a peak whose width shrinks like
    1/sqrt(L) equally well at every L.  L must be a multiple of vmax + 1."""
    n_c = L // (vmax + 1)
    s = max(1, int(math.floor(c * math.sqrt(L) + 0.5)))
    return tuple((n_c + j * s) / L for j in range(-k, k + 1) if 0 < n_c + j * s <= L)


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


def build(config: dict, figures=None, cap_s: float | None = None) -> Plan:
    """All simulated curves of the registry's figures (``nsos.figures.FIGURES`` unless given) for a
    validated config (workflow/schemas/config.schema.yaml), under its reading ``rule`` of rule 2(II).
    ``cap_s`` fixes the layout's longest job (another plan's, so that shared curves split alike)."""
    from .figures import FIGURES

    plan = Plan(config, cap_s=cap_s)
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
#: printed by benchmarks/summarize_run.py; the run of 2026-12-15 07:26 UTC, docs/performance.md);
#: the workflow orders its simulation jobs by the time these predict
LOADED_NS_PER_UPDATE = {"det": 0.47, "ns": 0.77, "nsos": 1.56}
#: curves that accumulate g(r) cost about this many times more per update (docs/performance.md)
G_COST_FACTOR = 1.3
#: the work after the simulations (tables, fits with their bootstraps, figures, report: the sum of
#: those jobs, 162 s) and its longest chain (a table, the 46 s fit of Figs. 12-14, a figure, the
#: report: 54 s), seconds measured in the full run on the 2-core reference machine, and the one-off
#: compilation of the kernels into an empty numba cache before any simulation (both lane types,
#: int16 and int32: 29.5 s in the run of 2026-12-15 08:33 UTC; docs/performance.md)
POST_WORK_S = 165.0
POST_CHAIN_S = 55.0
COMPILE_S = 30.0
#: seconds of interpreter start, imports and numba cache load per simulation job (1.0-1.4 s measured
#: on the 2-core reference machine, docs/performance.md)
JOB_OVERHEAD_S = 1.2


def kind(c: Curve) -> str:
    """Which kernel path a curve runs: deterministic (p = q = 0), NS (q = 0) or NSOS."""
    return "nsos" if c.q > 0 else ("det" if c.p == 0 else "ns")


def block_updates(c: Curve, b: Block) -> int:
    """Vehicle-updates of one simulation job (``Curve.simulated_steps`` per run)."""
    return sum(n_vehicles(c.L, r) for r in b.densities(c)) * c.simulated_steps() * b.n_seeds()


def ns_per_update(c: Curve, speed: dict | None = None) -> float:
    """Predicted ns per vehicle-update of a curve's jobs: the kernel kind's speed (``speed``, else
    the loaded speeds of a full run), times G_COST_FACTOR when it accumulates g(r)."""
    return (speed or LOADED_NS_PER_UPDATE)[kind(c)] * (G_COST_FACTOR if c.rmax else 1)


def job_cost_s(c: Curve, b: Block, speed: dict | None = None) -> float:
    """Predicted kernel seconds of one job."""
    return block_updates(c, b) * ns_per_update(c, speed) * 1e-9


def curve_cost_s(c: Curve, speed: dict | None = None) -> float:
    return c.updates_per_seed() * c.seeds * ns_per_update(c, speed) * 1e-9


def job_runtime_min(plan: Plan, curve_id: str, block: Block) -> int:
    """Minutes a simulation job may take (for cluster executors): its vehicle-updates at a
    pessimistic 10 ns per update, at least 5 minutes."""
    return max(5, int(block_updates(plan.curves[curve_id], block) * 10e-9 / 60) + 1)


def job_priority(plan: Plan, curve_id: str, block: Block) -> int:
    """Longest simulation jobs first, so that a run does not end with one long job on one core
    while the other idles: priority = 1 + expected kernel seconds."""
    return 1 + int(job_cost_s(plan.curves[curve_id], block))


def schedule(costs, cores: int) -> float:
    """Makespan of the jobs ``costs`` (seconds) on ``cores`` cores, longest first onto the core
    free first: what Snakemake's longest-first priorities do with independent jobs."""
    import heapq

    free = [0.0] * max(1, int(cores))
    for t in sorted(costs, reverse=True):
        heapq.heapreplace(free, free[0] + t)
    return max(free)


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
               "jobs": sum(len(plan.blocks(i)) for i in new),
               "updates": sum(upd.values()),
               "nsos_updates": sum(u for i, u in upd.items() if plan.curves[i].q > 0)}
        if ns_per_update is not None:
            row["core_s"] = sum(u * ns_per_update[kind(plan.curves[i])] * 1e-9 for i, u in upd.items())
        rows.append(row)
    return rows
