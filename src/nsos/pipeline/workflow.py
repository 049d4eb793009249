"""The workflow's logic, testable without Snakemake: for a validated config and a figure registry,
every simulation job with its params, files, runtime and priority, the plans of every reading of
rule 2(II) merged into one set of curves, the source hashes that trigger reruns, the simulations'
signature, and the targets.  ``workflow/rules/common.smk`` only delegates to a :class:`Workflow`; the
variants' targets are its ``variants`` (nsos.pipeline.variant_workflow), the studies' its ``studies``
(nsos.pipeline.study_workflow).

The variants (``nsos.point.variants``): the config's ``rule`` writes under the output prefix "" (``nsos.point.paths``)
and each of ``variants.names`` under ``variants/<name>/``.  A q = 0 curve is the NS model under every
variant, so it is simulated once; the q > 0 curves of the other readings are simulated together,
one job per (curve, block) for all of them (shared random numbers, ``simulate_readings``), which
needs their job layouts to agree: :meth:`Workflow.check_layouts`.  A variant's section
``variants.<name>`` may restrict the figures it simulates (``figures``), set the seeds of its q > 0
curves (``seeds``) and name the figure it is compared on with the main run (``compare``).
"""

from __future__ import annotations

import hashlib

from ..planning import costmodel
from ..point import paths, sources
from ..drawing.figures import FIGURES, Figure, plot_config, table_config
from ..point.config import ConfigError
from ..point.grids import expand_grid
from ..planning.plan import Plan, build, parse_block
from ..report import report_config
from .study_workflow import StudyWorkflow
from .variant_workflow import VariantWorkflow
from ..point.variants import DEFAULT_MODEL, MODELS, VARIANTS

#: the API every model's runners share (its modules, followed up to the kernels)
API_MODULES = ("nsos.runs.simulation",)


def model_sources(model: str) -> tuple[str, ...]:
    """The package files whose content defines the results of ``model``'s simulations: what its
    kernel modules (nsos.point.variants.Model.kernels) and the API import, transitively (nsos.point.sources),
    the other models' kernels excluded, so that an edit of one model's kernel reruns only its own."""
    return tuple(sorted({*sources.files(MODELS[model].kernels), *sources.files(API_MODULES, stop=("nsos.kernels",))}))


CORE_SOURCES = model_sources(DEFAULT_MODEL)


def check_config(config: dict, figures) -> None:
    """Cross-key checks the JSON schema cannot express, for the registry ``figures``; ConfigError
    names the offending key."""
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
    for fig in figures:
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


class Workflow:
    """The jobs and targets of the workflow for ``config`` (validated, defaults set: nsos.point.config)."""

    def __init__(self, config: dict, figures: tuple[Figure, ...] = FIGURES):
        check_config(config, figures)
        # here, not in check_config, which also serves partial registries (a toy entry in the tests)
        drawn = {f.number for f in figures if f.per_reading}
        bad = [n for n in config["variants"]["figures"] if n not in drawn]
        if bad:
            raise ConfigError(f"config key 'variants.figures' names {bad}, not figures drawn from simulations")
        self.config = config
        self.figures = figures
        self.main_reading = config["rule"]
        #: the variants beside the main run's (nsos.point.variants), in the config's order
        self.other_readings = [r for r in config["variants"]["names"] if r != self.main_reading]
        main = build(config, figures)
        #: the plan of each variant, by output prefix ("" for the config's rule)
        self.plans: dict[str, Plan] = {"": main}
        for r in self.other_readings:
            self.plans[paths.variant(r)] = build(config, self.simulated_figures(r), rule=r, cap_s=main.job_cap_s(),
                                                 seeds_q=VARIANTS[r].settings(config).get("seeds"))
        #: every curve a simulation job may be asked for, in the main plan's job layout (a curve in
        #: several plans with different seeds: the most, as Plan.add keeps them)
        self.curves = Plan(config, cap_s=main.job_cap_s())
        for pl in self.plans.values():
            for c in pl.curves.values():
                old = self.curves.curves.get(c.id)
                if old is None or old.seeds < c.seeds:
                    self.curves.curves[c.id] = c
        #: readings simulated together in one job per (curve, block) (their curve ids carry a suffix;
        #: another model shares no kernel with them, and a variant that sets further parameters has
        #: curves of its own points: each runs alone)
        self.fused = [r for r in self.other_readings if VARIANTS[r].suffix and VARIANTS[r].reading_only]
        self.check_layouts()
        #: each model's source hash (``model_sources``); the ring's is the core hash
        self.model_hashes = {m: sources.source_hash(model_sources(m)) for m in MODELS}
        self.core_hash = self.model_hashes[DEFAULT_MODEL]
        self.table_hash = sources.source_hash(sources.files(["nsos.analysis.tables"]))
        self.report_hash = sources.source_hash(sources.files(["nsos.report"]))
        #: the variants' outputs and targets (workflow/rules/variants.smk)
        self.variants = VariantWorkflow(self)
        #: the studies beyond the paper: their jobs, files and hashes (workflow/rules/studies.smk)
        self.studies = StudyWorkflow(config)

    # --- readings and their output prefixes ---------------------------------------------------

    def reading(self, variant: str) -> str:
        return self.main_reading if variant == "" else paths.reading(variant)

    def simulated_figures(self, reading: str) -> tuple[Figure, ...]:
        """The registry entries a variant simulates: all of them, or those of its section's
        ``figures`` (``variants.twolane.figures``: its kernel is the slowest and has no g(r))."""
        keep = VARIANTS[reading].settings(self.config).get("figures")
        if keep is None:
            return self.figures
        return tuple(f for f in self.figures if f.number in set(keep))

    def check_layouts(self) -> None:
        """A job of several readings writes every reading's file of one block: their layouts must
        agree (they do when a job's predicted cost does not depend on the reading)."""
        for cid in self.plans[""].curves:
            layouts = {tuple(pl.block_names(cid + VARIANTS[self.reading(v)].suffix))
                       for v, pl in self.plans.items()
                       if self.reading(v) in self.fused and cid + VARIANTS[self.reading(v)].suffix in pl.curves}
            if len(layouts) > 1:
                raise ConfigError(f"the readings of curve {cid} have different job layouts: {layouts}")

    # --- source hashes and signatures ---------------------------------------------------------

    def plot_hash(self, fig: Figure) -> str:
        """The shared plot style and the figure's own plot module (a toy entry may have none)."""
        own = getattr(fig.plot, "module", None)
        return sources.source_hash(sources.files(["nsos.drawing.plotting", "nsos.pipeline.render", *([own] if own else [])]))

    def simulations_signature(self) -> str:
        """What the simulations depend on: the kernel sources, every curve of the main plan with its
        densities and seeds and the space-time record's spec (not how seeds are split into jobs)."""
        main = self.plans[""]
        h = hashlib.sha256(self.core_hash.encode())
        for cid in sorted(main.curves):
            h.update(f"{cid}|{main.curves[cid].rhos}|seeds={main.curves[cid].seeds}".encode())
        for f in self.figures:
            if f.source == "spacetime":
                h.update(repr(sorted(self.config["figures"][f.key].items())).encode())
        return h.hexdigest()[:16]

    # --- simulation jobs ----------------------------------------------------------------------

    def point(self, curve_id: str, block: str) -> dict:
        """A job's params.point: its curve's point (plan.Curve.job_point: the Params fields but rho) and the
        densities of its block."""
        c = self.curves.curves[curve_id]
        return {**c.job_point(), "rhos": list(parse_block(block).densities(c))}

    def other_models(self) -> list[str]:
        """The models beside the ring's that the configured variants run (each has its warm-up job)."""
        return sorted({VARIANTS[r].model for r in self.other_readings} - {DEFAULT_MODEL})

    def code_hash(self, curve_id: str) -> str:
        """The source hash a simulation job of the curve depends on (its model's kernels)."""
        return self.model_hashes[self.curves.curves[curve_id].model]

    def warm_flag(self, curve_id: str) -> str:
        """The flag of the warm-up job that compiled the curve's kernels."""
        return self.model_warm_flag(self.curves.curves[curve_id].model)

    def model_warm_flag(self, model: str) -> str:
        """The warm-up flag of ``model``'s kernels (the ring's: the plain one)."""
        return paths.warm_flag(self.model_hashes[model], "" if model == DEFAULT_MODEL else model)

    def fused_curves(self, curve_id: str) -> list:
        """The curves of a several-readings job: the base curve under each fused reading."""
        return [self.plans[paths.variant(r)].curves[curve_id + VARIANTS[r].suffix] for r in self.fused]

    def fused_point(self, curve_id: str, block: str) -> dict:
        """A several-readings job's point (as :meth:`point`) and the readings it simulates."""
        return {**self.point(self.fused_curves(curve_id)[0].id, block), "rules": list(self.fused)}

    def fused_outputs(self) -> list[str]:
        """The output patterns of a several-readings job, one per fused reading, in their order."""
        return [paths.sim("{curve}" + VARIANTS[r].suffix, "{block}") for r in self.fused]

    @staticmethod
    def seeds(block: str) -> list[int]:
        a, b = parse_block(block).seeds
        return list(range(a, b + 1))

    def runtime_min(self, curve_id: str, block: str, fused: bool = False) -> int:
        b = parse_block(block)
        curves = self.fused_curves(curve_id) if fused else [self.curves.curves[curve_id]]
        return sum(costmodel.job_runtime_min(c, b) for c in curves)

    def priority(self, curve_id: str, block: str, fused: bool = False) -> int:
        c = self.fused_curves(curve_id)[0] if fused else self.curves.curves[curve_id]
        return costmodel.job_priority(c, parse_block(block))

    # --- tables, report, figures --------------------------------------------------------------

    def sim_files(self, fig_name: str, variant: str) -> list[str]:
        """Every simulation output a figure's table needs under the reading of ``variant``."""
        pl = self.plans[variant]
        ids = pl.figure_curves[self._figure(fig_name).number]
        return [paths.sim(i, b) for i in ids for b in pl.block_names(i)]

    def table_params(self, fig_name: str) -> dict:
        """The part of the config a figure's table and fit read (its registry entry's table_keys)."""
        return table_config(self._figure(fig_name), self.config)

    def plot_params(self, fig: Figure) -> dict:
        return plot_config(fig, self.config)

    def report_params(self) -> dict:
        return report_config(self.config)

    def report_inputs(self, variant: str) -> dict:
        sim = [f for f in self.simulated_figures(self.reading(variant)) if f.source == "sim"]
        return {"tables": [f.table_file(variant) for f in sim], "fits": [f.fit_file(variant) for f in sim if f.fit],
                "provenance": paths.PROVENANCE}

    def _figure(self, name: str) -> Figure:
        return next(f for f in self.figures if f.name == name)

    # --- targets ------------------------------------------------------------------------------

    def all_targets(self) -> list[str]:
        """`all`: every figure of the paper, the report and its claims."""
        return [p for f in self.figures for p in f.outputs().values()] + [paths.report(), paths.claims()]
