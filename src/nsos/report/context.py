"""What a check sees and returns: the tables of one reading (:class:`Context`), a check's
:class:`Outcome`, a claim as data (:class:`Claim`) and an evaluated claim (:class:`Row`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import pandas as pd

from ..drawing.figures import fig_name, select

#: the config keys the report reads (its rule's params: nothing else reruns it)
REPORT_KEYS = ("L", "vmax", "steps", "discard", "seeds", "figures.fig09.L", "figures.fig12.rho", "onset_sigmas",
               "onset_fraction", "bootstrap")

#: "S = 0 below the onset" as a reader of the figure sees it: more than ZERO_STEPS grid steps below
#: the onset (below the rise itself) S stays under ZERO_SHARE of its maximum (invisible on the
#: figure's linear scale)
ZERO_SHARE, ZERO_STEPS = 0.01, 2


def report_config(config: dict) -> dict:
    return select(config, REPORT_KEYS)


@dataclass
class Context:
    """What a check sees: the figure tables, the report's config keys, the onset σ multiplier and
    the bootstrap size."""

    tables: Path
    analysis: Path
    config: dict
    _read: dict = field(default_factory=dict, repr=False)  # each file read once; checks get copies

    @property
    def sigmas(self) -> float:
        return float(self.config["onset_sigmas"])

    @property
    def B(self) -> int:
        return int(self.config["bootstrap"])

    @property
    def fraction(self) -> float:
        return float(self.config["onset_fraction"])

    @property
    def rho_corr(self) -> float:
        """The density of the correlation study (the paper's rho_c = 0.1666), from the config."""
        return float(self.config["figures"]["fig12"]["rho"])

    def _csv(self, path: Path) -> pd.DataFrame:
        if path not in self._read:
            self._read[path] = pd.read_csv(path)
        return self._read[path].copy()

    def table(self, n: int) -> pd.DataFrame:
        return self._csv(self.tables / f"{fig_name(n)}.csv")

    def fit(self, n: int) -> pd.DataFrame:
        return self._csv(self.analysis / f"{fig_name(n)}_fit.csv")

    def words(self) -> dict:
        """Values the claim and criterion texts may name as {placeholders}."""
        return {"sig": self.sigmas, "rho_corr": format(self.rho_corr, "g"), "frac": f"{self.fraction:.0%}",
                "zero": f"{ZERO_SHARE:.0%}"}


@dataclass
class Outcome:
    """A check's result: the reproduced value (text), the parts of the claim (True = met), the
    numbers its criterion text names, and a note that replaces the criterion where given."""

    value: str
    parts: list
    detail: dict = field(default_factory=dict)
    note: str | None = None
    reason: str = ""  # why, where the claim is not reproduced (computed by the check)
    seeds: int = 0  # seeds behind the undecided parts (for "unresolved at n seeds")
    data: dict = field(default_factory=dict)  # numbers other documents quote (claims.json "data")


@dataclass(frozen=True)
class Claim:
    number: int
    text: str
    figure: str
    paper: str
    criterion: str
    check: Callable[[Context], Outcome]


@dataclass
class Row:
    """One evaluated claim, as printed."""

    number: int
    claim: str
    figure: str
    paper: str
    value: str
    verdict: str
    note: str
    reason: str = ""
    data: dict = field(default_factory=dict)
