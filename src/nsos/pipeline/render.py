"""Draw a registry figure from its table files and save it (PDF + PNG), outside or inside
Snakemake; and every figure with the report from a published tree (``nsos render``)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..point import paths, provenance
from .. import report
from ..drawing.figures import FIGURES, Figure, plot_config
from ..drawing.plotting import save, setup


def draw(fig: Figure, inputs: dict, spec: dict, pdf: str, png: str, record: dict | None = None) -> None:
    """Read the figure's tables ``inputs`` ({"table": path, "fit": path}), draw it with the
    plot-config ``spec`` and write ``pdf`` and ``png`` atomically, byte-identical for the same tables
    and provenance ``record`` (stamped into the files' metadata)."""
    setup()
    data = {k: pd.read_csv(path) for k, path in inputs.items()}
    save(fig.plot(data, spec), pdf, png, record)


def from_tables(source=paths.DOCS_RESULTS, figures_dir=paths.FIGURES, report_path=None, claims_path=None,
                numbers=None, log=None) -> list[str]:
    """Every figure (or those ``numbers``) and the report with its claims (``claims_path``, default
    claims.json beside ``report_path``) from published tables, without simulating: ``source`` holds ``tables/`` (with ``provenance.json``, whose config is the
    run's) and ``analysis/``, as ``make docs-figures`` writes them.  Returns the files written."""
    record = provenance.load(paths.published(paths.PROVENANCE, source))
    config = record["config"]
    written = []
    for fig in FIGURES:
        if numbers is not None and fig.number not in numbers:
            continue
        inputs = {k: paths.published(v, source) for k, v in fig.inputs().items()}
        out = {ext: str(Path(figures_dir) / Path(p).name) for ext, p in fig.outputs().items()}
        draw(fig, inputs, plot_config(fig, config), out["pdf"], out["png"], record)
        written += [out["pdf"], out["png"]]
        if log:
            log(f"{fig.name}: {out['png']}")
    if numbers is None:
        report_path = Path(report_path or paths.report())
        claims_path = Path(claims_path or report_path.with_name(Path(paths.claims()).name))
        rows = report.write(paths.published(paths.tables_dir(), source), paths.published(paths.analysis_dir(), source),
                            report.report_config(config), record, report_path, claims_path, config["rule"])
        written += [str(report_path), str(claims_path)]
        if log:
            log(report.summary_line(rows))
    return written
