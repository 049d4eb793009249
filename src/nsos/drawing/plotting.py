"""Shared plotting style and helpers of the plot functions (nsos.drawing.plots) and their saving."""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..point.io import atomic_path


class _OnFirstUse:
    """A module imported when one of its attributes is first read.  The study modules declare their
    figure registries beside their drawing code, and the Snakefile and the CLI read the registries
    without drawing: pyplot and seaborn (with scipy.stats) take over a second to import, which every
    workflow invocation would pay."""

    def __init__(self, name: str):
        self._name = name

    def __getattr__(self, attr):
        if self._name == "matplotlib.pyplot":
            import matplotlib

            matplotlib.use("Agg")  # no display: files only
        module = importlib.import_module(self._name)
        return getattr(module, attr)


plt = _OnFirstUse("matplotlib.pyplot")
sns = _OnFirstUse("seaborn")

SYMBOL = {"rho": r"$\rho$", "f": r"$f$", "S": r"$S$", "m": r"$m$", "tau": r"$\tau$", "r": r"$r$",
          "g": r"$g(r)$", "xi": r"$\xi$", "q": r"$q$", "L": r"$L$"}


def setup():
    sns.set_theme(style="ticks", palette="colorblind", font_scale=0.9)
    plt.rcParams.update({"figure.dpi": 150, "savefig.bbox": "tight", "axes.grid": True, "grid.alpha": 0.3,
                         "legend.frameon": False, "pdf.fonttype": 42})


def palette(n):
    return sns.color_palette("viridis" if n > 6 else "colorblind", n)


def band(ax, x, y, se, label=None, color=None, marker="o", ms=2.5, lw=1.0, ls="-"):
    """A curve with its seed-to-seed standard error as error bars (the paper's figures have none)."""
    x, y, se = (np.asarray(a, float) for a in (x, y, se))
    ax.errorbar(x, y, yerr=se, label=label, color=color, marker=marker, ms=ms, lw=lw, ls=ls, capsize=1.5,
                elinewidth=0.8)


def fmt(v) -> str:
    return format(float(v), "g")


def save(fig, pdf: str, png: str, provenance: dict | None = None):
    """Write both files atomically (temp file, then rename), without time stamps, so that the same
    data give byte-identical files (the SLURM test compares them with a local run); ``provenance``
    (nsos.point.provenance) is stamped into their metadata."""
    from ..point.provenance import figure_metadata

    meta = figure_metadata(provenance)
    for path, kw in ((pdf, {"metadata": meta["pdf"]}), (png, {"dpi": 200, "metadata": meta["png"]})):
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=str(path).rsplit(".", 1)[1], **kw)
    plt.close(fig)


def subtitle(ax, letter, text):
    ax.set_title(f"({letter}) {text}", loc="left", fontsize="medium")


@dataclass(frozen=True)
class StudyFigure:
    """One figure of a study beyond the paper (nsos.studies.followup, nsos.studies.vdr): its file stem, what it shows,
    the study tables it reads besides the report's JSON, and ``draw(tables, doc, study_config)``."""

    name: str
    caption: str
    tables: tuple
    draw: Callable


def find_figure(figures: tuple, name: str) -> StudyFigure:
    """The entry ``name`` of a study's figure registry; ValueError naming the valid ones."""
    for f in figures:
        if f.name == name:
            return f
    raise ValueError(f"figure={name!r} is invalid: one of {', '.join(f.name for f in figures)}")
