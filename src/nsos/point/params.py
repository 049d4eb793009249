"""Parameter points of the NS/NSOS models and their validation: one :class:`Params` value holds
everything a simulation of the ring depends on (docs/extending.md)."""

from __future__ import annotations

import hashlib
import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from .extensions import EXTENSIONS, STARTS, Extension, check_probability  # noqa: F401 (STARTS, Extension: part of this API)
from .fields import INT_RANGES, L_MAX, VMAX_MAX  # noqa: F401 (L_MAX, VMAX_MAX: part of this API)
from .readings import DEFAULT, READINGS
from .variants import DEFAULT_MODEL, MODELS

#: Bumped whenever the dynamics or the random stream change: part of every stream key and of the
#: workflow's rerun trigger, so old tables are never mixed with new ones.
MODEL_VERSION = "nsos-1"

#: The point's columns of every simulation table, in order (``Params.columns``; then the seed and
#: the observables, nsos.runs.simulation.CSV_COLUMNS)
POINT_COLUMNS = ("L", "N", "rho", "vmax", "p", "q", "steps", "discard")

#: The boundaries of a point (``boundary``): the paper's ring, or the open road between an entrance
#: at cell 0 and an exit past cell L - 1, empty at t = 0 (docs/model.md, "The open road")
BOUNDARIES = ("ring", "open")
#: the fields only the open road takes (its entry and exit probabilities; None on the ring), and
#: the point's columns of an open-road table (``Params.columns``; nsos.runs.openroad.OPEN_COLUMNS)
OPEN_FIELDS = ("alpha", "beta")
OPEN_POINT_COLUMNS = ("L", "vmax", "p", "q", "alpha", "beta", "steps", "discard")


#: The point as every kernel receives it (:meth:`Params.kernel_point`): ``vmax``, the 32-bit
#: thresholds (:func:`threshold`) of the random braking ``p`` and of the overtaking (lane-change)
#: probability ``q``, the open road's entry ``alpha`` and exit ``beta`` (0 on the ring), then every
#: extension parameter (EXTENSIONS: a threshold or a code).  What a vehicle and a draw
#: decide from them is nsos.kernels.decisions'.
KernelPoint = namedtuple("KernelPoint", ("vmax", "p", "q", "alpha", "beta", *EXTENSIONS))

#: What each field of :class:`Params` means, as ``nsos simulate --help`` says it (its flags are these
#: fields; tests/test_cli.py checks that every field has a flag or is listed in NOT_FLAGS)
FIELD_HELP = {
    "L": "ring length (cells)",
    "rho": "density in (0,1] (two-lane road: vehicles per road length in (0,2)): a number, a comma list, or "
           "start:stop:step (default 0.3; not with --boundary open)",
    "vmax": "maximum velocity (>= 1)",
    "p": "random braking probability in [0,1]",
    "q": "overtaking probability in [0,1] (two-lane road: the lane-change probability; 0: NS model)",
    "steps": "time steps per run",
    "discard": "unsampled first steps (default steps/2)",
    "rmax": "g(r) for r = 0..rmax (eq. 3; the workflow's correlation figures)",
    "rule": "reading of rule 2(II)'s failure branch (docs/model.md; default headway)",
    "model": "nsos (default; q = 0: NS) or twolane, the road with a passing lane (docs/model.md, \"The two-lane "
             "road\"; its columns flow_driving ... order_passing are added)",
    **{e.name: e.help for e in EXTENSIONS.values()},
    "boundary": "ring (default) or open: an entrance at cell 0 (rate --alpha) and an exit past cell L-1 (rate "
                "--beta), the road empty at t = 0 (docs/model.md, \"The open road\"); one row per seed with flow "
                "(bond current) and density (bulk occupation)",
    "alpha": "open road: entry probability per step, in [0,1]",
    "beta": "open road: exit probability per step, in [0,1]",
}
#: fields that ``nsos simulate`` does not take as flags (the workflow sets them)
NOT_FLAGS = ("rmax",)

#: How ``nsos simulate`` takes each other field of :class:`Params`: its flag ``--<name>`` parses
#: ``type`` (rho: the text of one density, a list or a grid), defaults to ``default`` (None: unset,
#: the field's own default or, for discard, steps/2) and takes only ``choices`` where given; the
#: CLI builds its point flags from this list (``cli._add_point_args``), the extension parameters
#: from their declarations (EXTENSIONS).  tests/test_cli.py checks it covers every field.
FIELD_FLAGS = {
    "L": (int, 1000, ()),
    "rho": (str, None, ()),
    "vmax": (int, 5, ()),
    "p": (float, 0.25, ()),
    "q": (float, 0.0, ()),
    "steps": (int, 20000, ()),
    "discard": (int, None, ()),
    "rule": (str, None, READINGS),
    "model": (str, DEFAULT_MODEL, tuple(MODELS)),
    "boundary": (str, "ring", BOUNDARIES),
    "alpha": (float, None, ()),
    "beta": (float, None, ()),
    **{e.name: (e.parser, None, e.choices) for e in EXTENSIONS.values()},
}


class ParameterError(ValueError):
    """A parameter outside its allowed range; the message names the parameter and the range."""


def n_vehicles(L: int, rho: float) -> int:
    """N = round(rho * L), rounding halves up (not Python's round-half-even)."""
    return int(math.floor(rho * L + 0.5))


@dataclass(frozen=True)
class Params:
    """One parameter point: length ``L``, density ``rho``, ``vmax``, braking ``p``, overtaking ``q``,
    ``steps`` time steps of which the last ``steps - discard`` are sampled, ``rmax`` for g(r), the
    reading ``rule`` of rule 2(II) (``nsos.point.readings.READINGS``, docs/model.md) and the ``model``
    (``nsos.point.variants.MODELS``: "nsos", or "twolane", the two-lane road, where rho = N/L < 2 vehicles
    per road length, no reading applies and there is no g(r)), the extension parameters
    (EXTENSIONS): the ``start`` configuration (STARTS) and ``p0``, the braking probability of a
    vehicle standing at the start of the step (None: p), and the ``boundary`` (BOUNDARIES): the
    ring, or the open road with entry ``alpha`` and exit ``beta``, which starts empty (``rho`` and
    ``start`` None) and runs the one-lane model.  Validated on construction (ParameterError naming
    the first bad value)."""

    L: int
    rho: float | None
    vmax: int
    p: float
    q: float
    steps: int
    discard: int
    rmax: int = 0
    rule: str = DEFAULT
    model: str = DEFAULT_MODEL
    boundary: str = "ring"
    alpha: float | None = None
    beta: float | None = None
    # a field for each extension parameter, in the order of EXTENSIONS (None: its default), declared
    # there and nowhere else
    for _name, _e in EXTENSIONS.items():
        __annotations__[_name] = f"{_e.type.__name__} | None"
        vars()[_name] = None
    del _name, _e

    def __post_init__(self):
        if self.boundary not in BOUNDARIES:
            raise ParameterError(f"boundary={self.boundary!r} is invalid: boundary must be one of {', '.join(BOUNDARIES)}")
        if self.boundary == "open":
            check_open_point(self)
            values = resolve_extensions(self.__dict__, None)
            values["start"] = None  # the open road starts empty
        else:
            for name in OPEN_FIELDS:
                if getattr(self, name) is not None:
                    raise ParameterError(f"{name}={getattr(self, name)!r} applies only to boundary='open'")
            check_params(self.L, self.rho, self.vmax, self.p, self.q, self.steps, self.discard, self.rmax, self.model)
            check_rule(self.rule, self.model)
            values = resolve_extensions(self.__dict__, self.model)
        for name, value in values.items():
            object.__setattr__(self, name, value)

    @property
    def is_open(self) -> bool:
        return self.boundary == "open"

    def kernel_point(self) -> KernelPoint:
        """The point as the kernels receive it (KernelPoint; the open-road rates 0 on the ring)."""
        return kernel_point(self.vmax, self.p, self.q, self.alpha or 0.0, self.beta or 0.0, **self.extensions())

    def extensions(self) -> dict:
        """The extension parameters that differ from the paper's model (EXTENSIONS), by name."""
        return set_extensions(self.__dict__)

    @property
    def rule_code(self) -> int:
        """The NSOS kernels' index of the reading."""
        return READINGS.index(self.rule)

    @property
    def N(self) -> int:
        """The number of vehicles on the ring (the open road has none fixed)."""
        if self.is_open:
            raise ParameterError("N is not a parameter of the open road: its vehicles enter and leave")
        return n_vehicles(self.L, self.rho)

    @property
    def T(self) -> int:
        return self.steps - self.discard

    def columns(self) -> dict:
        """The point's part of a table row: POINT_COLUMNS (the open road: OPEN_POINT_COLUMNS), then
        the extension parameters where they differ from the paper's model (:meth:`extensions`)."""
        names = OPEN_POINT_COLUMNS if self.is_open else POINT_COLUMNS
        return {**{c: getattr(self, c) for c in names}, **self.extensions()}

    def stream(self, seed: int) -> tuple[np.uint64, np.uint64]:
        """The xoroshiro128+ state of replica (point, seed) (:func:`stream_key`, :func:`open_stream_key`)."""
        if self.is_open:
            return state_of(open_stream_key(self.L, self.vmax, self.p, self.q, self.alpha, self.beta, seed))
        return stream_state(self.L, self.N, self.vmax, self.p, self.q, seed)


def _prob(name, val):
    check_probability(name, val, ParameterError)


def _int_at_least(name, val, lo):
    if not _is_int(val) or val < lo:
        raise ParameterError(f"{name}={val!r} is invalid: {name} must be an integer >= {lo}")


def check_open_point(P: Params) -> None:
    """ParameterError naming the first field of an open-road point outside its range, or set where
    the open road takes none (``rho``, ``start``: it starts empty; ``rmax``; another model)."""
    if P.model != DEFAULT_MODEL:
        raise ParameterError(f"model={P.model!r} does not apply to the open road: it runs the {DEFAULT_MODEL} model "
                             "(NS and NSOS on one lane)")
    _int_at_least("vmax", P.vmax, 1)
    _int_at_least("L", P.L, P.vmax + 2)
    if P.rho is not None:
        raise ParameterError(f"rho={P.rho!r} does not apply to the open road: it starts empty and its density "
                             "follows from alpha and beta")
    for name in ("p", "q", *OPEN_FIELDS):
        _prob(name, getattr(P, name))
    _int_at_least("steps", P.steps, 1)
    _int_at_least("discard", P.discard, 0)
    if P.discard >= P.steps:
        raise ParameterError(f"discard={P.discard!r} is invalid: discard must be an integer in [0, steps-1]")
    if P.rmax:
        raise ParameterError(f"rmax={P.rmax!r} does not apply to the open road: g(r) (eq. 3) is the ring's")
    if P.rule not in READINGS:  # the readings of rule 2(II); the two-lane road has no open version
        raise ParameterError(f"rule={P.rule!r} is invalid on the open road: rule must be one of {', '.join(READINGS)}")
    if P.start is not None:
        raise ParameterError(f"start={P.start!r} does not apply to the open road: it starts empty")


def _is_int(x) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, bool)


def _check_int(name, val):
    """ParameterError unless ``val`` is an integer in the field's INT_RANGES."""
    lo, hi = INT_RANGES[name]
    if not _is_int(val) or val < lo or (hi is not None and val > hi):
        raise ParameterError(f"{name}={val!r} is invalid: {name} must be an integer "
                             + (f">= {lo}" if hi is None else f"in [{lo}, {hi}]"))


def check_params(L, rho, vmax, p, q, steps, discard, rmax=0, model=DEFAULT_MODEL):
    """Raise ParameterError for the first parameter outside its range (``model``: nsos.point.variants.MODELS)."""
    if model not in MODELS:
        raise ParameterError(f"model={model!r} is invalid: model must be one of {', '.join(MODELS)}")
    M = MODELS[model]
    _check_int("L", L)
    top = M.rho_max
    if (not isinstance(rho, (int, float, np.floating)) or math.isnan(rho)
            or not (0 < rho < top if M.rho_open else 0 < rho <= top)):
        raise ParameterError(f"rho={rho!r} is invalid: rho must lie in "
                             + (f"(0, {top:g}) for the {M.name} model ({M.doc})" if M.rho_open else f"(0, {top:g}]"))
    if n_vehicles(L, rho) < 1:
        raise ParameterError(f"rho={rho!r} is invalid: rho*L rounds to 0 vehicles for L={L}; need rho >= {0.5 / L:g}")
    _check_int("vmax", vmax)
    for name, val in (("p", p), ("q", q)):
        _prob(name, val)
    _check_int("steps", steps)
    if not _is_int(discard) or discard < 0 or discard >= steps:
        raise ParameterError(f"discard={discard!r} is invalid: discard must be an integer in [0, steps-1] = [0, {steps - 1}]")
    if not _is_int(rmax) or rmax < 0 or rmax >= L:
        raise ParameterError(f"rmax={rmax!r} is invalid: rmax must be an integer in [0, L-1] = [0, {L - 1}]")
    if rmax and not M.correlation:
        raise ParameterError(f"rmax={rmax!r} is invalid for the {M.name} model: g(r) (eq. 3) is defined for one "
                             "lane; use rmax = 0")


def resolve_extensions(values: dict, model: str | None = DEFAULT_MODEL) -> dict:
    """Every extension parameter of ``values`` (a point's fields by name; a missing or None one takes
    its default), each checked (ParameterError naming a bad value), and the start configuration
    against what ``model`` takes (nsos.point.variants.Model.starts; None: no model, e.g. the open road,
    whose caller checks it)."""
    out = {}
    for e in EXTENSIONS.values():
        v = values.get(e.name)
        out[e.name] = e.default_of(values) if v is None else v
        e.check(out[e.name], ParameterError)
    start = out["start"]
    if model in MODELS and start not in MODELS[model].starts:
        raise ParameterError(f"start={start!r} does not apply to the {model} model (model={model!r}): it starts "
                             f"{' or '.join(MODELS[model].starts)}")
    return out


def set_extensions(values: dict) -> dict:
    """The extension parameters of ``values`` that differ from their defaults, by name."""
    return {e.name: values[e.name] for e in EXTENSIONS.values()
            if values.get(e.name) is not None and values[e.name] != e.default_of(values)}


def kernel_point(vmax, p, q, alpha=0.0, beta=0.0, **extensions) -> KernelPoint:
    """The KernelPoint of ``vmax``, these probabilities and extension parameters (by name; missing:
    their defaults)."""
    ext = resolve_extensions({"p": p, "q": q, **extensions}, None)
    return KernelPoint(np.int64(vmax), threshold(p), threshold(q), threshold(alpha), threshold(beta),
                       *(e.kernel_value(ext[e.name], threshold) for e in EXTENSIONS.values()))


def check_rule(rule, model: str = DEFAULT_MODEL) -> None:
    """ParameterError unless ``rule`` is a reading of rule 2(II) (nsos.point.readings.READINGS) that applies to
    ``model`` (a model without readings takes only the default)."""
    if rule not in READINGS:
        raise ParameterError(f"rule={rule!r} is invalid: rule must be one of {', '.join(READINGS)}")
    if rule != DEFAULT and model in MODELS and not MODELS[model].readings:
        raise ParameterError(f"rule={rule!r} does not apply to the {model} model (model={model!r}): rule 2(II) "
                             "is the one-lane overtaking rule; leave rule at its default")


def threshold(prob: float) -> np.uint64:
    """32-bit comparison threshold: an event of probability ``prob`` happens iff u32 < threshold."""
    return np.uint64(int(round(prob * 2**32)))


def stream_key(L: int, N: int, vmax: int, p: float, q: float, seed: int) -> str:
    """What the random stream of replica (point, seed) is hashed from: the physics parameters and the
    seed, not steps/discard/rmax (a longer run extends a shorter one), nor the reading of rule 2(II)
    or the model (the readings and the two-lane road at q = 0 share the NS model's numbers)."""
    if not _is_int(seed) or seed < 0:
        raise ParameterError(f"seed={seed!r} is invalid: seeds must be integers >= 0")
    return f"{MODEL_VERSION}|L={L}|N={N}|vmax={vmax}|p={float(p).hex()}|q={float(q).hex()}|seed={int(seed)}"


def open_stream_key(L: int, vmax: int, p: float, q: float, alpha: float, beta: float, seed: int) -> str:
    """What the random stream of an open-road replica is hashed from: its parameters and the seed
    (as :func:`stream_key`, with the boundary rates in place of N)."""
    if not _is_int(seed) or seed < 0:
        raise ParameterError(f"seed={seed!r} is invalid: seeds must be integers >= 0")
    return (f"{MODEL_VERSION}|open|L={L}|vmax={vmax}|p={float(p).hex()}|q={float(q).hex()}|"
            f"alpha={float(alpha).hex()}|beta={float(beta).hex()}|seed={int(seed)}")


def stream_state(L: int, N: int, vmax: int, p: float, q: float, seed: int) -> tuple[np.uint64, np.uint64]:
    """The xoroshiro128+ state of replica (point, seed), from :func:`stream_key`: the same for every
    (point, seed) wherever and however it is run."""
    return state_of(stream_key(L, N, vmax, p, q, seed))


def state_of(key: str) -> tuple[np.uint64, np.uint64]:
    """A xoroshiro128+ state hashed from ``key`` (blake2b; never the forbidden all-zero state)."""
    d = hashlib.blake2b(key.encode(), digest_size=16).digest()
    s0 = int.from_bytes(d[:8], "little")
    s1 = int.from_bytes(d[8:], "little")
    if s0 == 0 and s1 == 0:  # the one forbidden xoroshiro state (probability 2**-128)
        s1 = 1
    return np.uint64(s0), np.uint64(s1)
