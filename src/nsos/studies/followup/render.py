"""The follow-up study's outputs from its tables: followup.json (every verdict with its numbers),
followup.md (the same as tables) and, one at a time, the figures of nsos.studies.followup.plots.FIGURES."""

from __future__ import annotations

import json

import pandas as pd

from ...point.io import atomic_path
from . import plots, report


def write_report(tables: dict[str, pd.DataFrame], fc: dict, provenance: dict | None, md_path, json_path) -> dict:
    """Write followup.md and followup.json; return the document."""
    from ...point.provenance import stamp

    doc = report.document(tables, fc, {"stamp": stamp(provenance)} if provenance else None)
    with atomic_path(json_path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    with atomic_path(md_path) as tmp:
        tmp.write_text(report.markdown(doc, [f"{n}.png" for n in plots.NAMES]))
    return doc


def write_figure(name: str, tables: dict[str, pd.DataFrame], doc: dict, fc: dict, provenance: dict | None, pdf,
                 png) -> None:
    """Draw one figure of plots.FIGURES from its tables and the report's document."""
    from ...drawing.plotting import save, setup

    setup()
    save(plots.figure(name).draw(tables, doc, fc), pdf, png, provenance)
