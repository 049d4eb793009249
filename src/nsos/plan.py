"""What the workflow simulates: the curves (parameter point sets) each figure needs, from a config.

A *curve* is one rho sweep at fixed (L, vmax, p, q, steps, discard, rmax, g_every).  Its id keys
the simulation outputs by physics, not by figure, so a curve shared by several figures (e.g.
p = q = 0.25, vmax = 5 in Figs. 3, 4 and 7) is simulated once.  Used by ``workflow/rules`` and by
``nsos estimate``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .params import n_vehicles

FIGURES = {
    1: "mechanism", 2: "spacetime", 3: "fundamental_q", 4: "fundamental_vmax", 5: "success_q",
    6: "success_p", 7: "order_q", 8: "order_success", 9: "relaxation_det", 10: "relaxation_nsos",
    11: "correlation", 12: "corr_length_q", 13: "corr_length_rho", 14: "corr_length_max",
}


def fig_name(n: int) -> str:
    return f"fig{n:02d}_{FIGURES[n]}"


def _num(x) -> str:
    """Compact, exact-enough label of a parameter value for file names ('0.25', '0', '0.008')."""
    return format(float(x), ".12g")


def expand_grid(items) -> list[float]:
    """A grid is a list of numbers and 'start:stop:step' strings (stop included when on the grid)."""
    out: list[float] = []
    for it in items:
        if isinstance(it, str):
            a, b, c = (float(t) for t in it.split(":"))
            n = int((b - a) / c + 1e-9)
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

    @property
    def id(self) -> str:
        s = f"L{self.L}_v{self.vmax}_p{_num(self.p)}_q{_num(self.q)}_t{self.steps}_d{self.discard}"
        if self.rmax:
            s += f"_r{self.rmax}g{self.g_every}"
        return s + f"_{self.grid}"

    def updates_per_seed(self) -> int:
        """Vehicle-updates of one seed over the whole rho sweep."""
        return sum(n_vehicles(self.L, r) for r in self.rhos) * self.steps


@dataclass
class Plan:
    config: dict
    curves: dict = field(default_factory=dict)  # id -> Curve
    figure_curves: dict = field(default_factory=dict)  # fig number -> [curve ids]

    def add(self, fig: int, c: Curve):
        self.curves.setdefault(c.id, c)
        self.figure_curves.setdefault(fig, [])
        if c.id not in self.figure_curves[fig]:
            self.figure_curves[fig].append(c.id)

    @property
    def seeds(self) -> int:
        return int(self.config["seeds"])

    def seed_blocks(self) -> list[tuple[int, int]]:
        """Inclusive (first, last) seed of each job; the blocks tile 0 .. seeds-1 (seeds_per_job
        larger than seeds means one job per curve)."""
        k = min(int(self.config["seeds_per_job"]), self.seeds)
        return [(a, min(a + k, self.seeds) - 1) for a in range(0, self.seeds, k)]

    def block_names(self) -> list[str]:
        return [f"{a:04d}-{b:04d}" for a, b in self.seed_blocks()]


def build(config: dict) -> Plan:
    """All curves of Figs. 3-14 for a validated config (see workflow/schemas/config.schema.yaml)."""
    P = Plan(config)
    L, vmax, steps, discard = config["L"], config["vmax"], config["steps"], config["discard"]
    grids = {k: tuple(expand_grid(v)) for k, v in config["grids"].items()}
    F = config["figures"]

    def curve(fig, grid, p, q, vm=vmax, LL=L, st=steps, dc=discard, rmax=0, g_every=1):
        P.add(fig, Curve(int(LL), int(vm), float(p), float(q), int(st), int(dc), grid, grids[grid],
                         int(rmax), int(g_every) if rmax else 1))

    for p in F["fig03"]["p"]:
        for q in F["fig03"]["q"]:
            curve(3, F["fig03"]["grid"], p, q)
    for p, q in F["fig04"]["pq"]:
        for vm in F["fig04"]["vmax"]:
            curve(4, F["fig04"]["grid"], p, q, vm=vm)
    for q in F["fig05"]["q"]:
        curve(5, F["fig05"]["grid"], F["fig05"]["p"], q)
    for p in F["fig06"]["p"]:
        curve(6, F["fig06"]["grid"], p, F["fig06"]["q"])
    for q in F["fig07"]["q"]:
        curve(7, F["fig07"]["grid"], F["fig07"]["p"], q)
    curve(8, F["fig08"]["grid"], F["fig08"]["p"], F["fig08"]["q"])
    for n in (9, 10):
        f = F[f"fig{n:02d}"]
        for LL in f["L"]:
            for q in f["q"]:
                t_relax = int(f["relax_factor"]) * int(LL)
                curve(n, f["grid"], f["p"], q, LL=LL, st=t_relax + int(f["T"]), dc=t_relax)
    corr = config["correlation"]
    f11 = F["fig11"]
    curve(11, f11["det_grid"], 0.0, 0.0, LL=f11["det_L"], rmax=corr["rmax"], g_every=corr["g_every"])
    for q in f11["q"]:
        curve(11, f11["grid"], f11["p"], q, rmax=corr["rmax"], g_every=corr["g_every"])
    for n in (12, 13, 14):
        f = F[f"fig{n:02d}"]
        for q in f["q"]:
            curve(n, f["grid"], f["p"], q, rmax=corr["rmax"], g_every=corr["g_every"])
    return P


def summary(plan: Plan) -> list[dict]:
    """Per figure: curves, simulation jobs and vehicle-updates (shared curves counted where first used)."""
    seen: set = set()
    rows = []
    nblocks = len(plan.seed_blocks())
    for fig in sorted(plan.figure_curves):
        ids = plan.figure_curves[fig]
        new = [i for i in ids if i not in seen]
        seen.update(ids)
        rows.append({"figure": fig_name(fig), "curves": len(ids), "new_curves": len(new),
                     "jobs": len(new) * nblocks,
                     "updates": sum(plan.curves[i].updates_per_seed() for i in new) * plan.seeds,
                     "nsos_updates": sum(plan.curves[i].updates_per_seed() for i in new if plan.curves[i].q > 0)
                     * plan.seeds})
    return rows
