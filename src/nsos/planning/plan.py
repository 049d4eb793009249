"""What the workflow simulates: the curves (parameter point sets) each figure needs, from a config
and a figure registry (passed in: ``build(config, figures)``), and how they are cut into jobs.

A *curve* is one rho sweep of a point (nsos.point.params.Params: L, vmax, p, q, steps, discard, rmax) and
the g(r) stride ``g_every`` under one variant (``nsos.point.variants``: a reading of rule 2(II), another
model or extension parameters).  Its id keys the simulation outputs by physics, not by figure, so a curve
shared by several figures (e.g. p = q = 0.25, vmax = 5 in Figs. 3, 4 and 7) is simulated once.
What a job costs is ``nsos.planning.costmodel``'s; ``nsos.pipeline.workflow`` and ``nsos estimate`` use both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

from .costmodel import curve_cost_s, job_cost_s, kind
from ..point.grids import expand_grid, label
from ..point.params import EXTENSIONS, OPEN_FIELDS, Params, n_vehicles
from ..point.readings import DEFAULT
from ..point.variants import DEFAULT_MODEL, VARIANTS


@dataclass(frozen=True)
class Curve:
    """A density sweep of one point under one variant: ``point`` (nsos.point.params.Params at the sweep's
    first density; its reading, model and extension parameters are the variant's), its densities
    ``rhos`` on the named ``grid``, the g(r) stride ``g_every`` and the seeds per density."""

    point: Params
    grid: str
    rhos: tuple
    g_every: int = 1
    seeds: int = 0  # seeds simulated per density (0: the figure's ``seeds``); not part of the id
    #: the variant (nsos.point.variants.VARIANTS); the default at q = 0 where the variant is the NS model there
    variant: str = DEFAULT
    #: the extension parameters the variant sets, as it declares them (sorted (name, value) pairs): they
    #: name the curve in its id, also where a value is the default (p0 = p)
    declared: tuple = ()

    def __post_init__(self):
        # q = 0 is the NS model under a variant that changes only overtaking: one curve for all of them
        if self.q == 0 and self.variant != DEFAULT and VARIANTS[self.variant].ns_at_q0:
            object.__setattr__(self, "variant", DEFAULT)
            object.__setattr__(self, "declared", ())
            object.__setattr__(self, "point", replace(self.point, rule=DEFAULT, model=DEFAULT_MODEL,
                                                      **{name: None for name in EXTENSIONS}))

    def under(self, variant: str, config: dict) -> "Curve":
        """The curve under ``variant`` (its reading, model and the extension parameters it sets from
        ``config``, nsos.point.variants.Variant.extensions)."""
        V = VARIANTS[variant]
        declared = V.extensions(config)
        point = replace(self.point, rule=V.rule, model=V.model, **dict(declared))
        return replace(self, point=point, variant=variant, declared=declared)

    L = property(lambda self: self.point.L)
    vmax = property(lambda self: self.point.vmax)
    p = property(lambda self: self.point.p)
    q = property(lambda self: self.point.q)
    steps = property(lambda self: self.point.steps)
    discard = property(lambda self: self.point.discard)
    rmax = property(lambda self: self.point.rmax)
    model = property(lambda self: self.point.model)
    rule = property(lambda self: self.point.rule, doc="The reading of rule 2(II) it runs.")

    def job_point(self) -> dict:
        """What a simulation job receives (nsos.pipeline.workflow.Workflow.point) to rebuild the point: every
        field of nsos.point.params.Params but rho (a curve sweeps it), the boundary's (a curve is on the
        ring) and the extension parameters at their defaults, and ``g_every``."""
        P = self.point
        skip = {"rho", "boundary", *OPEN_FIELDS, *EXTENSIONS}
        own = {f.name: getattr(P, f.name) for f in fields(Params) if f.name not in skip}
        return {**own, **P.extensions(), "g_every": self.g_every}

    @property
    def id(self) -> str:
        s = f"L{self.L}_v{self.vmax}_p{label(self.p)}_q{label(self.q)}_t{self.steps}_d{self.discard}"
        if self.rmax:
            s += f"_r{self.rmax}g{self.g_every}"
        s += f"_{self.grid}"
        s += "".join(f"_{EXTENSIONS[k].tag}{EXTENSIONS[k].label(v, label)}" for k, v in self.declared)
        return s + VARIANTS[self.variant].suffix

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
                out += _split(c, seeds, cap, self.min_job_s)
            self._blocks[curve_id] = out
        return self._blocks[curve_id]

    def job_cap_s(self) -> float:
        """Longest predicted job the layout allows: total predicted work / plan_cores (a job longer
        than that is the critical path on plan_cores cores), never below the config's ``min_job_s``
        (shorter jobs would cost more in start-up than they save); infinite for one core."""
        if self.cap_s is None:
            cores = int(self.config["plan_cores"])
            work = sum(curve_cost_s(c) for c in self.curves.values())
            self.cap_s = max(work / cores, self.min_job_s) if cores > 1 else math.inf
        return self.cap_s

    @property
    def min_job_s(self) -> float:
        return float(self.config["min_job_s"])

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


def _split(c: Curve, seeds: tuple[int, int], cap: float, floor: float) -> list[Block]:
    """A seed block as jobs of at most ``cap`` predicted seconds where the curve allows it: the
    fewest runs of consecutive densities that fit (a density's cost is proportional to its N), and
    only where a single density is longer than cap, smaller seed blocks (multiples of 16 lanes).
    Never into more pieces than leave each ``floor`` predicted seconds on average (config key
    ``min_job_s``): a shorter job spends about as long starting as it saves."""
    whole = Block(seeds)
    cost = job_cost_s(c, whole)
    if cost <= cap or cost < 2 * floor:
        return [whole]
    weights = [n_vehicles(c.L, r) for r in c.rhos]
    per_weight = cost / sum(weights)
    most = min(len(weights), int(cost // floor) if floor > 0 else len(weights))
    n = min(most, math.ceil(cost / cap))
    while True:
        runs = _density_runs(weights, n)
        if n >= most or max(sum(weights[a:b + 1]) for a, b in runs) * per_weight <= cap:
            break
        n += 1
    out = []
    for a, b in runs:
        blk = Block(seeds, None if (a, b) == (0, len(weights) - 1) else (a, b))
        n_seeds = blk.n_seeds()
        blk_cost = job_cost_s(c, blk)
        k = max(1, min(n_seeds, math.ceil(blk_cost / cap), int(blk_cost // floor) if floor > 0 else n_seeds))
        size = math.ceil(n_seeds / k)
        if 16 < size < n_seeds:
            size = math.ceil(size / 16) * 16  # whole 256-bit int16 vectors, half a 512-bit one (docs/performance.md)
        for s0 in range(seeds[0], seeds[1] + 1, size):
            out.append(Block((s0, min(s0 + size - 1, seeds[1])), blk.rhos))
    return out


class CurveMaker:
    """Builds the curves of a figure from the config-wide defaults (L, vmax, steps, discard, the
    named grids and the g(r) settings); handed to each registry entry's ``curves``."""

    def __init__(self, config: dict):
        self.config = config
        self.grids = {k: tuple(expand_grid(v)) for k, v in config["grids"].items()}

    def stationary(self, grid, p, q, vmax=None, L=None, steps=None, discard=None, g=False) -> Curve:
        c = self.config
        corr = c["correlation"]
        rhos = self.grids[grid]
        point = Params(int(c["L"] if L is None else L), rhos[0], int(c["vmax"] if vmax is None else vmax), float(p),
                       float(q), int(c["steps"] if steps is None else steps),
                       int(c["discard"] if discard is None else discard), int(corr["rmax"]) if g else 0)
        return Curve(point, grid, rhos, int(corr["g_every"]) if g else 1)

    def relaxation(self, grid, p, q, L, relax_factor, T, rhos=None, seeds=0) -> Curve:
        """A run of relax_factor * L transient steps (sampled for eq. 2), then T stationary steps; on
        the named grid, or on ``rhos`` (then ``grid`` only names them in the curve id)."""
        t_relax = int(relax_factor) * int(L)
        rhos = self.grids[grid] if rhos is None else tuple(rhos)
        point = Params(int(L), rhos[0], int(self.config["vmax"]), float(p), float(q), t_relax + int(T), t_relax)
        return Curve(point, grid, rhos, seeds=int(seeds))


def build(config: dict, figures, rule: str | None = None, cap_s: float | None = None,
          seeds_q: int | None = None) -> Plan:
    """All simulated curves of the registry entries ``figures`` for a validated config
    (``nsos.point.config``), under the variant ``rule`` (nsos.point.variants: a reading of rule 2(II) or the
    two-lane road; None: the config's ``rule``).  ``cap_s`` fixes the layout's longest job (another plan's, so that
    shared curves split alike); ``seeds_q`` sets the seeds of the curves with q > 0 (a q = 0 curve is
    the NS model under every variant and keeps its figure's seeds, so that it stays shared)."""
    rule = config["rule"] if rule is None else rule
    plan = Plan(config, cap_s=cap_s)
    make = CurveMaker(config)
    for fig in figures:
        if fig.curves is not None:
            plan.figure_names[fig.number] = fig.name
            spec = config["figures"][fig.key]
            seeds = int(spec.get("seeds", config["seeds"]))
            for curve in fig.curves(spec, make):
                own = curve.q > 0 or not VARIANTS[rule].ns_at_q0  # not the NS model's shared curve
                n = seeds_q if seeds_q is not None and own else (curve.seeds or seeds)
                plan.add(fig.number, replace(curve.under(rule, config), seeds=n))
    return plan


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
