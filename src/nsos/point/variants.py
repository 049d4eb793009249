"""The models and the variants of the workflow, each declared once (docs/extending.md).

A *model* is a set of kernels with its own rules of the road: the one-lane ring of NS/NSOS
("nsos", every reading of rule 2(II)) and the explicit two-lane road ("twolane").  Everything the
package needs to know about a model lives in its :class:`Model` entry: the kernel modules its
simulations execute (their rerun trigger), the cost model's kernel kind, its densities, whether it
has readings of rule 2(II) and g(r), and its further CSV columns.

A *variant* is a name the workflow's variant axis takes: the model it runs and the parameters it
overrides in every point of the paper's figures (today: the reading of rule 2(II)).  Its outputs
live under ``variants/<name>/`` (``nsos.point.paths``), its curves carry :attr:`Variant.suffix`, and
its settings in the config are ``variants.<name>`` (the seeds and figures it simulates, the
figure it is compared on), read through :meth:`Variant.settings`.  ``rule`` means only the reading.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .readings import DEFAULT, READINGS


@dataclass(frozen=True)
class Model:
    name: str
    #: the kernel modules its runners call (nsos.runs.simulation): what they import, transitively, defines
    #: this model's results and is hashed as its source (nsos.point.sources, nsos.pipeline.workflow.model_sources)
    kernels: tuple[str, ...]
    #: nsos.planning.costmodel's kernel kind of its q > 0 points (q = 0 is the NS model on every model)
    cost_kind: str
    #: the densities it takes: 0 < rho <= rho_max, or < rho_max where ``rho_open``
    rho_max: float
    rho_open: bool
    #: the readings of rule 2(II) apply (the one-lane overtaking rule)
    readings: bool
    #: g(r) (eq. 3) is defined
    correlation: bool
    #: its further columns of ``nsos simulate`` and of the workflow's tables, and the function of
    #: nsos.runs.observables that computes them from the counters (None: no further columns)
    columns: tuple[str, ...] = ()
    observables: str | None = None
    doc: str = ""
    #: the start configurations it takes (nsos.point.params.STARTS)
    starts: tuple[str, ...] = ("random", "homogeneous", "jam")


#: the models, by name (the API's and the CLI's ``model``)
MODELS: dict[str, Model] = {
    "nsos": Model("nsos", ("nsos.kernels",), "nsos", 1.0, False, True, True,
                  doc="NS (q = 0) and NSOS on one lane, every reading of rule 2(II) (docs/model.md)"),
    "twolane": Model("twolane", ("nsos.kernels.twolane",), "twolane", 2.0, True, False, False,
                     ("flow_driving", "flow_passing", "passing_share", "change_rate", "return_rate",
                      "order_driving", "order_passing"), "twolane",
                     doc="a driving and a passing lane, rho = N/L < 2 (docs/model.md, \"The two-lane road\")",
                     starts=("random",)),
}
DEFAULT_MODEL = "nsos"


@dataclass(frozen=True)
class Variant:
    name: str
    model: str
    #: point parameters this variant sets in every point it runs (Params field -> value)
    overrides: dict = field(default_factory=dict)
    doc: str = ""
    #: extension parameters (nsos.point.extensions.EXTENSIONS) whose values its config section gives
    #: (``variants.<name>.<parameter>``), with their defaults there
    configured: dict = field(default_factory=dict)
    #: at q = 0 it is the NS model (it changes only overtaking), so its q = 0 curves are the main run's
    ns_at_q0: bool = True

    @property
    def rule(self) -> str:
        """The reading of rule 2(II) it runs (the default where its model has none)."""
        return self.overrides.get("rule", DEFAULT)

    @property
    def suffix(self) -> str:
        """What it appends to a curve's id: nothing for the paper's own variant."""
        return "" if self.name == DEFAULT else "_" + self.name.replace("-", "")

    @property
    def reading_only(self) -> bool:
        """It runs the ring's model and differs from the paper's only in the reading of rule 2(II)
        (its curves are the main run's points under another reading, simulated in the same jobs)."""
        return self.model == DEFAULT_MODEL and set(self.overrides) <= {"rule"} and not self.configured

    def settings(self, config: dict) -> dict:
        """Its section of the config (``variants.<name>``; {} where it has none)."""
        return dict(config.get("variants", {}).get(self.name) or {})

    def extensions(self, config: dict) -> tuple:
        """The extension parameters it sets in every point, as sorted (name, value) pairs: its
        overrides beyond the reading and the ``configured`` values of its config section."""
        own = {k: v for k, v in self.overrides.items() if k != "rule"}
        settings = self.settings(config)
        own.update({k: settings.get(k, default) for k, default in self.configured.items()})
        return tuple(sorted(own.items()))


def _readings() -> dict[str, Variant]:
    return {r: Variant(r, "nsos", {"rule": r}, f"NSOS with the reading {r!r} of rule 2(II) (docs/model.md)")
            for r in READINGS}


#: every variant, by name; the first is the paper's (``config['rule']`` picks the main run's reading)
VARIANTS: dict[str, Variant] = {
    **_readings(),
    "twolane": Variant("twolane", "twolane", {}, MODELS["twolane"].doc),
    "vdr": Variant("vdr", "nsos", {}, "slow-to-start: a standing vehicle brakes with p0 (variants.vdr.p0), a moving "
                   "one with p (Barlovic et al. 1998; docs/model.md, \"Slow-to-start and start configurations\")",
                   configured={"p0": 0.75}, ns_at_q0=False),
    "cruise": Variant("cruise", "nsos", {"cruise": True}, "cruise control: a vehicle moving at vmax at the start of "
                      "the step does not brake at random (Nagel & Paczuski 1995; docs/model.md, \"Cruise control\")",
                      ns_at_q0=False),
}
