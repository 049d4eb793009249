"""Draw a registry figure from its table files and save it (PDF + PNG), outside or inside Snakemake."""

from __future__ import annotations

import pandas as pd

from .figures import Figure, plot_config


def draw(fig: Figure, inputs: dict, spec: dict, pdf: str, png: str, provenance: dict | None = None) -> None:
    """Read the figure's tables ``inputs`` ({"table": path, "fit": path}), draw it with the
    plot-config ``spec`` and write ``pdf`` and ``png`` atomically, byte-identical for the same tables
    and ``provenance`` record (stamped into the files' metadata)."""
    from .plotting import save, setup

    setup()
    data = {k: pd.read_csv(path) for k, path in inputs.items()}
    save(fig.plot(data, spec), pdf, png, provenance)


def from_tables(source="docs/results", figures_dir="paper_figures", report_path="results/reproduction.md",
                numbers=None, log=None) -> list[str]:
    """Every figure (or those ``numbers``) and the report from published tables, without simulating:
    ``source`` holds ``tables/`` (with ``provenance.json``, whose config is the run's) and
    ``analysis/``, as ``make docs-figures`` writes them.  Returns the files written."""
    from pathlib import Path

    from . import provenance, report
    from .figures import FIGURES
    from .io import atomic_path

    src = Path(source)
    record = provenance.load(src / "tables" / "provenance.json")
    config = record["config"]
    written = []
    for fig in FIGURES:
        if numbers is not None and fig.number not in numbers:
            continue
        inputs = {k: src / Path(v).relative_to("results") for k, v in fig.inputs().items()}
        out = {ext: Path(figures_dir) / Path(p).name for ext, p in fig.outputs().items()}
        draw(fig, inputs, plot_config(fig, config), out["pdf"], out["png"], record)
        written += [str(out["pdf"]), str(out["png"])]
        if log:
            log(f"{fig.name}: {out['png']}")
    if numbers is None:
        _, text = report.document(src / "tables", src / "analysis", report.report_config(config), record)
        with atomic_path(report_path) as tmp:
            tmp.write_text(text)
        written.append(str(report_path))
    return written
