"""The readings of rule 2(II)'s failure branch (docs/model.md, "Readings of rule II"), listed once.

The NSOS kernels index the readings in this order, the config key ``rule`` and the CLI's ``--rule``
take their names; each is also a variant of the workflow (``nsos.point.variants``).  The first reading is
the paper's and the default.
"""

from __future__ import annotations

#: "headway": follow to the cell behind the leader's new cell; "gap": the printed formula with
#: d = empty cells, one cell further back; "ns-failure": decelerate as in NS (min(v1, gap))
READINGS = ("headway", "gap", "ns-failure")
DEFAULT = READINGS[0]
