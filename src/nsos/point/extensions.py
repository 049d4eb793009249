"""The parameters of a point beyond the paper's model, each declared once (docs/extending.md, "A
parameter of the point"): its type, its default, its tag in curve ids and its meaning.  ``Params``
(nsos.point.params) gets a field of each name from this list; the kernels receive each in
``params.KernelPoint``; the CLI's flags, the config schema's keys and the tables' columns are built
from it too.  What a type means -- its check, its config schema, its value in the kernels' record,
how the command line and a curve id write it -- is :class:`Extension`'s, one branch per type."""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

import numpy as np

#: The start configurations of a ring replica (``start``; the kernels' codes are the index here;
#: stream.init_state builds them, docs/model.md "Slow-to-start and start configurations")
STARTS = ("random", "homogeneous", "jam")


@dataclass(frozen=True)
class Extension:
    """A parameter of the point beyond the paper's model (a field of ``params.Params`` of the same name).

    Its ``default`` is the paper's model, or where ``default_from`` names another field, that
    field's value (p0 = p).  A table, a curve id and ``nsos simulate`` name it only where it differs
    from its default, so the paper's tables and ids stay what they are (``Params.columns``).
    A ``float`` extension is a probability in [0, 1] and reaches the kernels as a threshold
    (KernelPoint), a ``str`` one is one of its ``choices`` and reaches them as its index, a ``bool``
    one is a switch and reaches them as 0 or 1."""

    name: str
    type: type
    default: object = None
    default_from: str | None = None
    choices: tuple = ()
    #: its tag in a curve id (``plan.Curve.id``)
    tag: str = ""
    #: what it means (``nsos simulate --help``, the config schema)
    help: str = ""

    def default_of(self, values: dict):
        return values[self.default_from] if self.default_from else self.default

    def check(self, value, error=ValueError) -> None:
        """``error`` (params.ParameterError) naming a bad value."""
        if self.type is float:
            check_probability(self.name, value, error)
        elif self.type is bool:
            if not isinstance(value, (bool, np.bool_)):
                raise error(f"{self.name}={value!r} is invalid: {self.name} must be true or false")
        elif value not in self.choices:
            raise error(f"{self.name}={value!r} is invalid: {self.name} must be one of {', '.join(self.choices)}")

    def schema(self) -> dict:
        """Its JSON schema for a config key (nsos.point.config)."""
        if self.type is float:
            return {"type": "number", "minimum": 0, "maximum": 1, "description": self.help}
        if self.type is bool:
            return {"type": "boolean", "description": self.help}
        return {"type": "string", "enum": list(self.choices), "description": self.help}

    def kernel_value(self, value, threshold):
        """What the kernels receive of it (params.KernelPoint): a probability's 32-bit ``threshold``,
        a switch's 0 or 1, a choice's index."""
        if self.type is float:
            return threshold(value)
        if self.type is bool:
            return np.int64(bool(value))
        return np.int64(self.choices.index(value))

    @property
    def parser(self):
        """What ``nsos simulate --<name>`` calls on the flag's text (argparse names the flag and the
        text of a bad one, exit 2): the type itself, or for a switch :func:`switch`."""
        return switch if self.type is bool else self.type

    def label(self, value, number_label) -> str:
        """How a curve id writes its value after the tag: a probability by ``number_label``
        (plan.label), a switch as 1, a choice as itself."""
        if self.type is float:
            return number_label(value)
        if self.type is bool:
            return "1" if value else "0"
        return str(value)


def switch(text: str) -> bool:
    """A switch's value from the command line: on/off, true/false, yes/no or 1/0."""
    words = {"on": True, "true": True, "yes": True, "1": True, "off": False, "false": False, "no": False, "0": False}
    if text.lower() not in words:
        raise argparse.ArgumentTypeError(f"a switch takes on or off, not {text!r}")
    return words[text.lower()]


def check_probability(name, value, error=ValueError) -> None:
    """``error`` naming ``value`` unless it is a number in [0, 1] (every probability of a point:
    p, q, alpha, beta and the probability extensions)."""
    if (not isinstance(value, (int, float, np.integer, np.floating)) or isinstance(value, (bool, np.bool_))
            or math.isnan(value) or not 0 <= value <= 1):
        raise error(f"{name}={value!r} is invalid: {name} must lie in [0, 1]")


#: The extension parameters, by name (each also a field of Params, and of KernelPoint)
EXTENSIONS = {e.name: e for e in (
    Extension("start", str, "random", choices=STARTS, tag="s",
              help="start configuration: random (default; v = 0), homogeneous (equally spaced, v = min(vmax, gap)) or "
                   "jam (one compact block at rest); the ring only (docs/model.md, \"Slow-to-start and start "
                   "configurations\")"),
    Extension("p0", float, default_from="p", tag="p0",
              help="braking probability in [0,1] of a vehicle standing at the start of the step (slow-to-start, "
                   "Barlovic et al. 1998; default: p, the paper's model; docs/model.md, \"Slow-to-start and start "
                   "configurations\")"),    Extension("cruise", bool, False, tag="cc",
              help="cruise control (Nagel & Paczuski 1995): on, a vehicle moving at vmax at the start of the step does "
                   "not brake at random (it still brakes to its gap); default off, the paper's model (docs/model.md, "
                   "\"Cruise control\")"),
)}

