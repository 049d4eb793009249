"""Every path the workflow and ``nsos render`` read or write under results/, paper_figures/ and
the published tree docs/, for each reading of rule 2(II).

A reading's outputs live under its *variant* prefix: "" for the paper's reading (today's paths,
``results/tables/...``, ``paper_figures/...``) and ``variants/<reading>/`` for the others.  The
workflow's table, fit, report and figure rules take that prefix as the wildcard ``{variant}``;
every function below accepts either a real prefix or the pattern "{variant}".
"""

from __future__ import annotations

from pathlib import PurePosixPath

from .._version import __version__
from .readings import DEFAULT
from .variants import VARIANTS

RESULTS = "results"
FIGURES = "paper_figures"
LOGS = "logs"
PROVENANCE = f"{RESULTS}/tables/provenance.json"
VARIANTS_TABLE = f"{RESULTS}/variants.md"
#: numba's cache, one per version of the package: a cache of another version may name modules
#: that have moved since, which numba's own check (the kernel file's time stamp) does not notice
NUMBA_CACHE = f"{RESULTS}/numba_cache/{__version__}"
#: the published copy of a run (make docs-figures, make docs-variants; nsos render reads it)
DOCS = "docs"
DOCS_RESULTS = f"{DOCS}/results"
DOCS_FIGURES = f"{DOCS}/figures"
DOCS_VARIANTS = f"{DOCS}/variants"
DOCS_REPORT = f"{DOCS}/reproduction.md"
DOCS_CLAIMS = f"{DOCS}/claims.json"


def study_dir(study: str) -> str:
    """Where a study beyond the paper (nsos.studies) writes its tables and its report's files."""
    return f"{RESULTS}/{study}"


def study_table(study: str, stem: str) -> str:
    """A study's table ``stem`` (a job's output; stems may hold folders, e.g. ring/<case>/ring)."""
    return f"{RESULTS}/{study}/{stem}.csv"


def study_file(study: str, name: str) -> str:
    """A file of a study's report (e.g. results/vdr/vdr.md)."""
    return f"{RESULTS}/{study}/{name}"


def study_provenance(study: str) -> str:
    """A study's own provenance record (nsos.studies.base.Study.own_provenance)."""
    return f"{RESULTS}/{study}/provenance.json"


def study_figure(study: str, name: str, ext: str) -> str:
    return f"{FIGURES}/{study}/{name}.{ext}"


def study_docs(study: str) -> str:
    """A study's published copy (its report's files and figures' PNGs; nsos publish)."""
    return f"{DOCS}/{study}"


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
    """A figure's table (``name``: its file stem, nsos.drawing.figures.Figure.name)."""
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


def run_path(published_path: str, studies=()) -> str | None:
    """The file of a run that a file of the published tree docs/ is a copy of (``make
    docs-figures``, ``make docs-variants``, ``make docs-<study>`` for each of ``studies``, the
    names of nsos.studies.STUDIES), or None for a published file that no run writes."""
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
    if p.parent.parent.as_posix() == DOCS and p.parent.name in studies:
        name = p.parent.name
        return study_figure(name, p.stem, "png") if p.suffix == ".png" else study_file(name, p.name)
    return None
