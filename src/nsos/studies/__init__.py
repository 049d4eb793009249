"""The studies beyond the paper, one subpackage each, each declared once in its ``declaration.py``
(a ``STUDY``: nsos.studies.base.Study).  A new subpackage is found here by itself: a study adds its
files inside its own folder, its config block and its schema entry (docs/extending.md, "A study")."""

from __future__ import annotations

import importlib
import pkgutil

from .base import Job, Study


def _declared() -> dict[str, Study]:
    out = {}
    for m in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if m.ispkg:
            S = importlib.import_module(f"{__name__}.{m.name}.declaration").STUDY
            if S.name != m.name:
                raise ValueError(f"study={S.name!r} is invalid: a study is named after its folder ({m.name})")
            out[S.name] = S
    return out


#: every study, by name (its config section and its target)
STUDIES: dict[str, Study] = _declared()

__all__ = ["STUDIES", "Job", "Study"]
