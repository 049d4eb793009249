"""Every number the paper states, written once, each with where it stands in the paper.

Su, Deng, Zhao, Han, Li & Cai, "The effects of overtaking strategy in the Nagel-Schreckenberg
model", Eur. Phys. J. B 89 (2016), arXiv:1506.04990 (shared/paper/su2016-nsos.tex).  The report's
claims and the figures that show a paper value read them from here.  (The density rho = 0.1666 at
which the paper evaluates g(r) is a simulation parameter: it is in config.yaml, figures.fig12.rho.)
"""

from __future__ import annotations

from dataclasses import dataclass

CITATION = "Su et al., EPJ B 89 (2016), arXiv:1506.04990"
DOI = "10.1140/epjb/e2016-60958-0"


@dataclass(frozen=True)
class Value:
    """A number of the paper and where it is stated."""

    value: float
    where: str

    def __float__(self) -> float:
        return float(self.value)

    def __str__(self) -> str:
        return format(self.value, "g")


#: dynamical exponent of the relaxation-time peak, tau_m ~ L^z (deterministic case p = q = 0)
Z = Value(0.53, "Sec. 3.5 (relaxation time), last sentence; Fig. 9")
#: width exponent, sigma ~ L^(-1/mu), same case
MU = Value(6.7, "Sec. 3.5 (relaxation time), last sentence; Fig. 9")

#: correlation lengths xi at p = 0.008, rho_c = 0.1666, per q
XI = {
    0.0: Value(25.5, "Sec. 3.6 (spatial correlation) and the caption of Fig. 12 (q = 0, NS)"),
    0.1: Value(10.8, "Sec. 3.6 and the caption of Fig. 12 (q = 0.1)"),
    0.3: Value(4.5, "caption of Fig. 12 (q = 0.3)"),
    0.5: Value(3.5, "caption of Fig. 12 (q = 0.5)"),
}
#: p of the correlation-length study
XI_P = Value(0.008, "Sec. 3.6, captions of Figs. 11-14")

#: the critical overtaking probability where xi_max(q) is smallest, and that minimum
Q_C = Value(0.5, "Sec. 3.6, last paragraph; Fig. 14 (\"about q_c = 0.5\")")
XI_MAX_MIN = Value(3.5, "Sec. 3.6, last paragraph; Fig. 14")


def rho_c(vmax: int) -> float:
    """Critical density of the deterministic NS model, 1/(vmax + 1) (Sec. 3.2, Fig. 4a)."""
    return 1.0 / (vmax + 1)
