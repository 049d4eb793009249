"""The ranges of a parameter point's integer fields, declared once: :class:`nsos.point.params.Params`
validates them and the workflow's config schema takes its keys' types and bounds from them
(``nsos.point.config.schema``; a workflow setting may ask for more, never for less).  A module of its own
below both, so that neither imports the other."""

#: Upper bounds that keep the kernels' int32 state and per-step sums (at most L * vmax) exact.
L_MAX = 2_000_000
VMAX_MAX = 1000

#: (lowest, highest; None: unbounded) per field.  discard's upper bound, steps - 1, is a relation
#: between fields (nsos.point.params.check_params).
INT_RANGES = {"L": (2, L_MAX), "vmax": (1, VMAX_MAX), "steps": (1, None), "discard": (0, None)}
