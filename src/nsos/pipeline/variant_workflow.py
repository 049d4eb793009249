"""The workflow's logic for the variants beside the main run (nsos.point.variants), testable without
Snakemake: their output prefixes and the wildcard that takes them, the claims each variant's report
evaluates, the targets of ``snakemake variants`` (each variant's figures, results/variants.md and
the two-lane road's comparison figure).  workflow/rules/variants.smk and common.smk only delegate
to it (as ``WF.variants``: nsos.pipeline.workflow.Workflow holds one and lends it its plans' lookups)."""

from __future__ import annotations

from ..point import paths, sources
from ..point.config import ConfigError
from ..drawing.plots import twolane as twolane_plot
from ..report import claims_within
from ..point.variants import VARIANTS


class VariantWorkflow:
    """The variants of ``wf`` (an nsos.pipeline.workflow.Workflow: its config, figures and readings)."""

    def __init__(self, wf):
        self.wf = wf

    @property
    def prefixes(self) -> list[str]:
        """The output prefixes of the other readings, in the config's order."""
        return [paths.variant(r) for r in self.wf.other_readings]

    def regex(self) -> str:
        """The wildcard constraint of ``{variant}``: exactly the configured readings' prefixes."""
        return "(" + "|".join(["", *self.prefixes]) + ")"

    def report_claims(self, variant: str) -> list[int] | None:
        """The claims a variant's report evaluates: those whose figures it simulates (None: all)."""
        keep = VARIANTS[self.wf.reading(variant)].settings(self.wf.config).get("figures")
        return None if keep is None else claims_within(set(keep))

    @property
    def plot_hash(self) -> str:
        """The comparison figure's source hash."""
        return sources.source_hash(sources.files(["nsos.drawing.plotting", twolane_plot.__name__]))

    def figures(self) -> list[str]:
        """Each variant's figures of ``variants.figures`` that it simulates."""
        numbers = self.wf.config["variants"]["figures"]
        return [f.outputs(v)[ext] for v in self.prefixes for f in self.wf.simulated_figures(self.wf.reading(v))
                if f.number in numbers for ext in ("pdf", "png")]

    def compared(self) -> dict:
        """The comparison of the main run with the variant whose section names a figure to compare on
        (``variants.<name>.compare``; variants.smk, the two-lane road's comparison figure): the tables of
        that figure for both, and the figure's outputs; {} when no configured variant has one."""
        cfg = self.wf.config
        named = [r for r in self.wf.other_readings if "compare" in VARIANTS[r].settings(cfg)]
        if not named:
            return {}
        r = named[0]
        spec = VARIANTS[r].settings(cfg)
        n = spec["compare"]
        if n not in spec.get("figures", [n]):
            raise ConfigError(f"config key 'variants.{r}.compare' ({n}) is not one of variants.{r}.figures")
        fig = next(f for f in self.wf.figures if f.number == n)
        v = paths.variant(r)
        return {"one": fig.table_file(""), "two": fig.table_file(v), "figure": f"Fig. {n}",
                "pdf": paths.figure(f"{r}_compare", "pdf", v), "png": paths.figure(f"{r}_compare", "png", v)}

    def compared_tables(self) -> list[str]:
        """The NSOS and two-lane tables the comparison reads ([] without the two-lane road)."""
        cmp = self.compared()
        return [cmp["one"], cmp["two"]] if cmp else []

    def claims(self) -> dict:
        """{reading: its claims.json} for the variants table, the config's reading first."""
        return {self.wf.reading(v): paths.claims(v) for v in ["", *self.prefixes]}

    def targets(self) -> list[str]:
        cmp = self.compared()
        return [paths.VARIANTS_TABLE, *self.figures(), *([cmp["pdf"], cmp["png"]] if cmp else [])]
