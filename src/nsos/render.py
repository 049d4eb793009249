"""Draw a registry figure from its table files and save it (PDF + PNG), outside or inside Snakemake."""

from __future__ import annotations

import pandas as pd

from .figures import Figure


def draw(fig: Figure, inputs: dict, spec: dict, pdf: str, png: str) -> None:
    """Read the figure's tables ``inputs`` ({"table": path, "fit": path}), draw it with the
    plot-config ``spec`` and write ``pdf`` and ``png`` atomically, byte-identical for the same tables."""
    from .plotting import save, setup

    setup()
    data = {k: pd.read_csv(path) for k, path in inputs.items()}
    save(fig.plot(data, spec), pdf, png)
