"""The figure registry: every figure of the paper declared once.

An entry says what the figure needs from a config (its curves), how its table (and fit table) is
built from the simulations, which config keys its table and its plot read, its plot function, its
caption and the paper values it is compared with.  ``plan`` (the curves), ``tables`` (via
``Figure.table``), the Snakemake rules (one generated rule per figure, ``localrule``, the
params that trigger reruns), the report and the tests all derive from :data:`FIGURES`.

Adding a figure (docs/figures.md, "Adding a figure"): one :class:`Figure` entry here, one plot
function (``nsos.drawing.plots``), one block ``figures.figNN`` in the configs and its schema entry.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from functools import partial
from typing import Callable

from ..point import paper, paths
from ..analysis import tables
from ..point.grids import critical_grid, expand_grid


def _plot(module: str, *args) -> Callable:
    """The plot function of ``nsos.drawing.plots.<module>``, imported when first drawn (matplotlib is not
    needed to plan or to build tables)."""

    def draw(data, spec):
        return importlib.import_module(f"nsos.drawing.plots.{module}").plot(*args, data, spec)

    draw.__qualname__ = f"nsos.drawing.plots.{module}.plot" + (f"{args}" if args else "")
    draw.module = f"nsos.drawing.plots.{module}"  # the workflow hashes what it imports: editing a plot reruns that figure
    return draw


@dataclass(frozen=True)
class Figure:
    """One figure of the paper.

    ``curves(spec, make)`` yields the simulated curves from the figure's config block ``spec``
    (``make`` is a :class:`nsos.planning.plan.CurveMaker`); ``table(runs, cfg)`` turns the concatenated
    simulation rows into ``{"table": df}`` (plus ``"fit"`` when ``fit``), reading only the config
    keys ``table_keys`` (dotted paths, passed to it as the sub-config ``cfg``); ``plot(data, spec)``
    draws ``data = {"table": df, "fit": df}`` with ``spec`` = the keys ``plot_keys`` of the block.
    ``source`` is "sim" (tables from simulations), "spacetime" (Fig. 2's record) or "none".
    """

    number: int
    slug: str
    caption: str
    plot: Callable
    source: str = "sim"
    curves: Callable | None = None
    table: Callable | None = None
    fit: bool = False
    table_keys: tuple = ()
    plot_keys: tuple = ()
    paper: tuple = ()
    check: Callable | None = None  # check(spec, config) -> error message or None

    @property
    def key(self) -> str:
        """The rule name and the config block: 'fig03'."""
        return f"fig{self.number:02d}"

    @property
    def name(self) -> str:
        """The file stem of the figure and its tables: 'fig03_fundamental_q'."""
        return f"{self.key}_{self.slug}"

    @property
    def per_reading(self) -> bool:
        """Whether the figure depends on the reading of rule 2(II) (its tables come from simulations)."""
        return self.source == "sim"

    def table_file(self, variant: str = "") -> str | None:
        """The figure's table under the reading with output prefix ``variant`` (nsos.point.paths)."""
        return None if self.source == "none" else paths.table(self.name, variant)

    def fit_file(self, variant: str = "") -> str | None:
        return paths.fit(self.name, variant) if self.fit else None

    @property
    def table_path(self) -> str | None:
        return self.table_file()

    @property
    def fit_path(self) -> str | None:
        return self.fit_file()

    def outputs(self, variant: str = "") -> dict:
        return {ext: paths.figure(self.name, ext, variant) for ext in ("pdf", "png")}

    def inputs(self, variant: str = "") -> dict:
        d = {}
        if self.table_file(variant):
            d["table"] = self.table_file(variant)
        if self.fit_file(variant):
            d["fit"] = self.fit_file(variant)
        return d


# --- what each figure simulates ----------------------------------------------------------------

def _each_q_per_p(spec, make):
    for p in spec["p"]:
        for q in spec["q"]:
            yield make.stationary(spec["grid"], p, q)


def _each_vmax_per_pq(spec, make):
    for p, q in spec["pq"]:
        for vmax in spec["vmax"]:
            yield make.stationary(spec["grid"], p, q, vmax=vmax)


def _each(name, spec, make, **kw):
    """One stationary curve per value of the listed parameter ``name`` ('p' or 'q')."""
    other = "q" if name == "p" else "p"
    for x in spec[name]:
        yield make.stationary(spec["grid"], **{name: x, other: spec[other]}, **kw)


def _one(spec, make):
    yield make.stationary(spec["grid"], spec["p"], spec["q"])


def _relaxation(spec, make):
    for L in spec["L"]:
        for q in spec["q"]:
            yield make.relaxation(spec["grid"], spec["p"], q, L, spec["relax_factor"], spec["T"])


def _relaxation_critical(spec, make):
    """Fig. 9: on grids around rho_c scaled with L (``scaled_grid``), and the paper's apparent protocol
    (``paper_grid``: its ring lengths on a fixed grid, fewer seeds) for comparison."""
    g = spec["scaled_grid"]
    vmax = make.config["vmax"]
    for L in spec["L"]:
        for q in spec["q"]:
            yield make.relaxation(f"rc{g['c']:g}x{g['k']}", spec["p"], q, L, spec["relax_factor"], spec["T"],
                                  rhos=critical_grid(L, vmax, g["c"], g["k"]), seeds=spec.get("seeds", 0))
    old = spec["paper_grid"]
    for L in old["L"]:
        for q in spec["q"]:
            yield make.relaxation(old["grid"], spec["p"], q, L, spec["relax_factor"], spec["T"], seeds=old["seeds"])


def _critical_rings(spec, config):
    n = config["vmax"] + 1
    bad = [L for L in spec["L"] if L % n]
    if bad:
        return f"L' ({bad}) must be multiples of vmax + 1 = {n}, so that rho_c L is a whole number of vehicles"
    both = set(spec["L"]) & set(spec["paper_grid"]["L"])
    if both:
        return f"paper_grid.L' shares ring lengths {sorted(both)} with 'L'; the table tells the protocols apart by L"
    if spec["paper_grid"]["grid"] not in config["grids"]:
        return f"paper_grid.grid' names an unknown grid '{spec['paper_grid']['grid']}'"
    return None


def _correlation_det_and_q(spec, make):
    yield make.stationary(spec["det_grid"], 0.0, 0.0, L=spec["det_L"], g=True)
    yield from _each("q", spec, make, g=True)


def _rho_on_grid(spec, config):
    if not any(abs(r - spec["rho"]) < 1e-12 for r in expand_grid(config["grids"][spec["grid"]])):
        return f"'rho' ({spec['rho']}) is not on grid '{spec['grid']}'"
    return None


_XI_KEYS = ("bootstrap", "correlation.noise_sigmas", "correlation.min_points")
_XI_QS = ", ".join(format(q, "g") for q in paper.XI)

FIGURES: tuple[Figure, ...] = (
    Figure(1, "mechanism", source="none", plot=_plot("fig01"),
           caption="Fig. 1 — the mechanism: (a) in the NS model the red vehicle moves at most within the empty "
                   "cells d1 in front of it; in the NSOS model an overtaker (b) that fails follows up to the cell "
                   "behind its leader's new cell (d2), (c) one that succeeds moves past d3 and lands directly in "
                   "front of its leader. Drawn from the rules in docs/model.md."),
    Figure(2, "spacetime", source="spacetime", plot=_plot("fig02"), table=tables.spacetime,
           caption="Fig. 2 — space-time diagram, L = 30, p = 0.3, q = 0.25, vmax = 5, rho = 0.5: digits are "
                   "velocities after moving, '*' empty sites, time downward; overtakers boxed green (succeeded) "
                   "or red (failed). Jams still form."),
    Figure(3, "fundamental_q", curves=_each_q_per_p, table=tables.stationary_tables, plot=_plot("fig03"),
           caption="Fig. 3 — fundamental diagram f(rho) for several q at vmax = 5: (a) p = 0, (b) p = 0.25. "
                   "Error bars: standard error over seeds."),
    Figure(4, "fundamental_vmax", curves=_each_vmax_per_pq, table=tables.stationary_tables, plot=_plot("fig04"),
           plot_keys=("pq",),
           caption="Fig. 4 — f(rho) for vmax = 1 … 5: (a) deterministic NS (p = q = 0), (b) NS (p = 0.25), "
                   "(c) deterministic NSOS (q = 0.25), (d) NSOS (p = q = 0.25)."),
    Figure(5, "success_q", curves=partial(_each, "q"), table=tables.stationary_tables,
           plot=_plot("curves", "S"),
           caption="Fig. 5 — overtaking success rate S(rho) at vmax = 5, p = 0.5 for three values of q."),
    Figure(6, "success_p", curves=partial(_each, "p"), table=tables.stationary_tables,
           plot=_plot("curves", "S"),
           caption="Fig. 6 — overtaking success rate S(rho) at vmax = 5, q = 0.5 for several p."),
    Figure(7, "order_q", curves=partial(_each, "q"), table=tables.stationary_tables,
           plot=_plot("curves", "m"),
           caption="Fig. 7 — order parameter m(rho) at L = 1000, p = 0.25 for several q."),
    Figure(8, "order_success", curves=_one, table=tables.stationary_tables, plot=_plot("fig08"),
           caption="Fig. 8 — order parameter m and success rate S near the critical density, p = q = 0.25."),
    Figure(9, "relaxation_det", curves=_relaxation_critical, table=tables.relaxation_critical_tables, fit=True,
           table_keys=("bootstrap", "vmax", "figures.fig09.L", "figures.fig09.paper_grid.L"), plot=_plot("fig09"),
           paper=("Z", "MU"), check=_critical_rings,
           caption="Fig. 9 — relaxation time tau(rho) of the deterministic case p = q = 0 around rho_c = 1/6, on "
                   "rings with L divisible by 6 and density grids scaled with L (runs of 10 L steps for v(t), then "
                   "T = 5000 for v_inf). (b) tau_m = tau(rho_c) and the FWHM sigma against L with the power-law fits, "
                   "filled: these grids, open: the paper's apparent protocol (fixed grid, parabola vertex). "
                   f"(c) data collapse tau/L^z against (rho - rho_c) L^(1/mu) (paper: z = {paper.Z}, mu = {paper.MU})."),
    Figure(10, "relaxation_nsos", curves=_relaxation, table=tables.relaxation_table_only,
           table_keys=("bootstrap",), plot=_plot("fig10"),
           caption="Fig. 10 — relaxation time tau(rho) for NSOS (q = 0.1) and NS (q = 0) at p = 0.05."),
    Figure(11, "correlation", curves=_correlation_det_and_q, table=tables.correlation_tables,
           plot=_plot("fig11"), plot_keys=("p", "q", "rho"),
           caption="Fig. 11 — correlation function g(r): (a) p = q = 0 near rho_c (at rho_c exactly: "
                   "rho_c - rho_c^2 at multiples of vmax+1, else -rho_c^2), (b) q = 0 and (c) q = 0.1, both "
                   f"p = {paper.XI_P} at rho = 0.1666. Bands: standard error over seeds."),
    Figure(12, "corr_length_q", curves=partial(_each, "q", g=True), table=tables.window_maxima_tables, fit=True,
           table_keys=_XI_KEYS + ("figures.fig12.rho",), plot=_plot("fig12"), paper=("XI",), check=_rho_on_grid,
           caption="Fig. 12 — maximum amplitude of g(r) in each window of vmax+1 consecutive r, "
                   f"p = {paper.XI_P} at rho_c = 0.1666, for q = {_XI_QS}, with exponential fits; the fitted correlation "
                   f"lengths (paper: {', '.join(str(v) for v in paper.XI.values())}) are in the legend."),
    Figure(13, "corr_length_rho", curves=partial(_each, "q", g=True), table=tables.xi_tables, fit=True,
           table_keys=_XI_KEYS, plot=_plot("fig13"),
           caption=f"Fig. 13 — correlation length xi(rho) near the transition, p = {paper.XI_P}, q = 0 (bootstrap "
                   "errors over seeds)."),
    Figure(14, "corr_length_max", curves=partial(_each, "q", g=True), table=tables.xi_tables, fit=True,
           table_keys=_XI_KEYS, plot=_plot("fig14"), paper=("Q_C", "XI_MAX_MIN"),
           caption=f"Fig. 14 — maximum correlation length xi_max over rho as a function of q, p = {paper.XI_P} (paper: "
                   f"minimum {paper.XI_MAX_MIN} near q_c = {paper.Q_C})."),
)

BY_NUMBER = {f.number: f for f in FIGURES}
BY_NAME = {f.name: f for f in FIGURES}


def figure(key) -> Figure:
    """The entry for a number (3), a rule/config key ('fig03') or a file stem ('fig03_fundamental_q')."""
    if isinstance(key, int):
        return BY_NUMBER[key]
    if key in BY_NAME:
        return BY_NAME[key]
    return BY_NUMBER[int(key[3:5])]


def fig_name(n: int) -> str:
    return BY_NUMBER[n].name


def get(config: dict, dotted: str):
    """config['a']['b'] for 'a.b'."""
    v = config
    for k in dotted.split("."):
        v = v[k]
    return v


def select(config: dict, keys) -> dict:
    """The sub-config holding only the dotted ``keys`` (nested as in ``config``)."""
    out: dict = {}
    for dotted in keys:
        *head, last = dotted.split(".")
        d = out
        for k in head:
            d = d.setdefault(k, {})
        d[last] = get(config, dotted)
    return out


def table_config(fig: Figure, config: dict) -> dict:
    """What the figure's table (and fit) rule reads from the config: its ``params``."""
    return select(config, fig.table_keys)


def plot_config(fig: Figure, config: dict) -> dict:
    """What the figure's plot reads: the keys ``plot_keys`` of its block ``figures.figNN``."""
    spec = config["figures"].get(fig.key, {})
    return {k: spec[k] for k in fig.plot_keys}
