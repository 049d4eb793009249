"""Every path the workflow and ``nsos render`` read or write under results/, paper_figures/ and
the published tree docs/, for each reading of rule 2(II).

A reading's outputs live under its *variant* prefix: "" for the paper's reading (today's paths,
``results/tables/...``, ``paper_figures/...``) and ``variants/<reading>/`` for the others.  The
workflow's table, fit, report and figure rules take that prefix as the wildcard ``{variant}``;
every function below accepts either a real prefix or the pattern "{variant}".
"""

from __future__ import annotations

from pathlib import PurePosixPath

from .readings import DEFAULT
from .variants import VARIANTS

RESULTS = "results"
FIGURES = "paper_figures"
LOGS = "logs"
PROVENANCE = f"{RESULTS}/tables/provenance.json"
VARIANTS_TABLE = f"{RESULTS}/variants.md"
NUMBA_CACHE = f"{RESULTS}/numba_cache"
#: the follow-up study (snakemake -j2 followup): its tables, report and figures
FOLLOWUP = f"{RESULTS}/followup"
FOLLOWUP_REPORT = f"{FOLLOWUP}/followup.md"
FOLLOWUP_JSON = f"{FOLLOWUP}/followup.json"
FOLLOWUP_PROVENANCE = f"{FOLLOWUP}/provenance.json"
#: the slow-to-start study (snakemake -j2 vdr): its tables, report and figures
VDR = f"{RESULTS}/vdr"
VDR_REPORT = f"{VDR}/vdr.md"
VDR_JSON = f"{VDR}/vdr.json"
VDR_PROVENANCE = f"{VDR}/provenance.json"
#: the theory beside the simulations (snakemake -j2 theory): its curves, comparison and figures
THEORY = f"{RESULTS}/theory"
THEORY_REPORT = f"{THEORY}/theory.md"
THEORY_TABLE = f"{THEORY}/theory.csv"

#: the published copy of a run (make docs-figures, make docs-variants; nsos render reads it)
DOCS = "docs"
DOCS_RESULTS = f"{DOCS}/results"
DOCS_FIGURES = f"{DOCS}/figures"
DOCS_VARIANTS = f"{DOCS}/variants"
DOCS_REPORT = f"{DOCS}/reproduction.md"
DOCS_CLAIMS = f"{DOCS}/claims.json"
DOCS_FOLLOWUP = f"{DOCS}/followup"
DOCS_VDR = f"{DOCS}/vdr"
DOCS_THEORY = f"{DOCS}/theory"


def followup_table(name: str) -> str:
    return f"{FOLLOWUP}/{name}.csv"


def followup_ring_case(case: str, name: str) -> str:
    """Table ``name`` of one case of the follow-up study's ring part (one job each)."""
    return f"{FOLLOWUP}/ring/{case}/{name}.csv"


def followup_figure(name: str, ext: str) -> str:
    return f"{FIGURES}/followup/{name}.{ext}"


def vdr_table(name: str) -> str:
    return f"{VDR}/{name}.csv"


def vdr_figure(name: str, ext: str) -> str:
    return f"{FIGURES}/vdr/{name}.{ext}"


def theory_curve(vmax: int, p: float, q: float) -> str:
    """The n-cluster flows at the densities of the simulated curve (vmax, p, q)."""
    return f"{THEORY}/curves/v{vmax}_p{float(p):g}_q{float(q):g}.csv"


def theory_figure(name: str, ext: str) -> str:
    return f"{FIGURES}/theory/{name}.{ext}"


def variant(reading: str) -> str:
    """The path prefix of a variant's outputs (a reading of rule 2(II) or the two-lane road)."""
    return "" if reading == DEFAULT else f"variants/{reading}/"


def reading(variant: str) -> str:
    """The variant whose outputs live under the prefix ``variant`` (inverse of :func:`variant`)."""
    if not variant:
        return DEFAULT
    name = variant.removeprefix("variants/").rstrip("/")
    if name not in VARIANTS or variant != f"variants/{name}/":
        raise ValueError(f"{variant!r} is not the output prefix of a variant ({', '.join(VARIANTS)})")
    return name


def table(name: str, variant: str = "") -> str:
    """A figure's table (``name``: its file stem, nsos.figures.Figure.name)."""
    return f"{tables_dir(variant)}/{name}.csv"


def fit(name: str, variant: str = "") -> str:
    """A figure's fit table (correlation lengths, exponents)."""
    return f"{analysis_dir(variant)}/{name}_fit.csv"


def tables_dir(variant: str = "") -> str:
    return f"{RESULTS}/{variant}tables"


def analysis_dir(variant: str = "") -> str:
    return f"{RESULTS}/{variant}analysis"


def report(variant: str = "") -> str:
    """The reproduction report of a reading."""
    return f"{RESULTS}/{variant}reproduction.md"


def claims(variant: str = "") -> str:
    """The claims of a reading's report as data (nsos.report)."""
    return f"{RESULTS}/{variant}claims.json"


def figure(name: str, ext: str, variant: str = "") -> str:
    """A figure file, ``ext`` 'pdf' or 'png'."""
    return f"{FIGURES}/{variant}{name}.{ext}"


def sim(curve: str, block: str) -> str:
    """One simulation job's output: a curve's densities for a block of seeds."""
    return f"{RESULTS}/sim/{curve}/seeds{block}.csv"


def sim_benchmark(curve: str, block: str) -> str:
    """Snakemake's benchmark record of that job (nsos calibrate reads these)."""
    return f"{RESULTS}/benchmarks/simulate/{curve}/seeds{block}.tsv"


def benchmark(kind: str, name: str) -> str:
    """The benchmark record of a non-simulation job (kind: 'table', 'figure', ...)."""
    return f"{RESULTS}/benchmarks/{kind}/{name}.tsv"


def warm_flag(code_hash: str, kind: str = "") -> str:
    """The flag that says the numba cache holds the kernels of ``code_hash``; ``kind``: "" (the ring's
    one-reading kernels), "readings" (several readings in one group), "twolane" or "followup"."""
    return f"{NUMBA_CACHE}/warm-{kind + '-' if kind else ''}{code_hash}.flag"


def log(*parts: str) -> str:
    return f"{LOGS}/" + "/".join(parts) + ".log"


def published(path: str, root: str = DOCS_RESULTS) -> str:
    """Where a file of results/ lies in a published tree (``root`` replaces ``results``)."""
    return str(PurePosixPath(root) / PurePosixPath(path).relative_to(RESULTS))


def run_path(published_path: str) -> str | None:
    """The file of a run that a file of the published tree docs/ is a copy of (``make
    docs-figures``, ``make docs-variants``, ``make docs-followup``, ``make docs-vdr``, ``make
    docs-theory``), or None for a published file that no run writes."""
    p = PurePosixPath(published_path)
    if p.parent.as_posix() == DOCS_FIGURES:
        return figure(p.stem, p.suffix[1:])
    if p.as_posix() == DOCS_REPORT:
        return report()
    if p.as_posix() == DOCS_CLAIMS:
        return claims()
    if p.parent.parent.as_posix() == DOCS_RESULTS:
        return f"{RESULTS}/{p.parent.name}/{p.name}"
    if p.parent.as_posix() == DOCS_VARIANTS:
        if p.name == PurePosixPath(VARIANTS_TABLE).name:
            return VARIANTS_TABLE
        for r in VARIANTS:
            if p.stem.endswith("_" + r):
                return figure(p.stem[: -len(r) - 1], p.suffix[1:], variant(r))
    if p.parent.as_posix() == DOCS_FOLLOWUP:
        if p.suffix == ".png":
            return followup_figure(p.stem, "png")
        if p.name in (PurePosixPath(FOLLOWUP_REPORT).name, PurePosixPath(FOLLOWUP_JSON).name):
            return f"{FOLLOWUP}/{p.name}"
    if p.parent.as_posix() == DOCS_VDR:
        if p.suffix == ".png":
            return vdr_figure(p.stem, "png")
        if p.name in (PurePosixPath(VDR_REPORT).name, PurePosixPath(VDR_JSON).name):
            return f"{VDR}/{p.name}"
    if p.parent.as_posix() == DOCS_THEORY:
        if p.suffix == ".png":
            return theory_figure(p.stem, "png")
        if p.name in (PurePosixPath(THEORY_REPORT).name, PurePosixPath(THEORY_TABLE).name):
            return f"{THEORY}/{p.name}"
    return None
