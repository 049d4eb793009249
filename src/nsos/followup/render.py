"""The follow-up study's outputs from its tables: followup.json (every verdict with its numbers),
followup.md (the same as tables) and the figures of nsos.followup.plots."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from ..io import atomic_path
from ..plotting import save, setup
from . import plots, report

#: the density of the series figure: inside NSOS's decoupled window at p = 0.25, q = 0.5, where NS jams
SERIES_RHO = 0.2


def figures(tables: dict[str, pd.DataFrame], fc: dict, doc: dict) -> dict:
    """{name: matplotlib figure} for plots.NAMES."""
    setup()
    points = pd.DataFrame(doc["ring_points"])
    bounds = pd.DataFrame(doc["boundaries"])
    return {"calibration": plots.calibration(doc["calibration"]),
            "series": plots.series(tables["ring_series"][tables["ring_series"]["case"] == "sweep"],
                                   SERIES_RHO),
            "scatter": plots.scatter(tables["ring_series"], tables["ring"]),
            "cc": plots.cc(points, fc["criterion"]["cc_max"]),
            "autocorr": plots.autocorr(tables["ring_ac"]),
            "phase": plots.phase(tables["phase"], bounds)}


def write(tables: dict[str, pd.DataFrame], fc: dict, provenance: dict | None, md_path, json_path,
          figure_paths) -> list[str]:
    """Write the report, its JSON and every figure (``figure_paths``: <name>.pdf/.png of plots.NAMES)."""
    from ..provenance import stamp

    doc = report.document(tables, fc, {"stamp": stamp(provenance)} if provenance else None)
    figs = figures(tables, fc, doc)
    by_name = {}
    for p in map(str, figure_paths):
        by_name.setdefault(Path(p).stem, {})[Path(p).suffix[1:]] = p
    for name, fig in figs.items():
        save(fig, by_name[name]["pdf"], by_name[name]["png"], provenance)
    with atomic_path(json_path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    with atomic_path(md_path) as tmp:
        tmp.write_text(report.markdown(doc, [f"{n}.png" for n in plots.NAMES]))
    return [str(md_path), str(json_path), *map(str, figure_paths)]
