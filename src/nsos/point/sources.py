"""What a piece of nsos is made of: the package modules a module imports, transitively, read from
their source (no import is executed), and the hash of their files.

The workflow's rerun triggers come from here (nsos.pipeline.workflow): a study's simulations, report and
figures each hash the modules their entry module imports, and a model's simulations those of its
kernels and of the API, so that an edit of a module reruns exactly the jobs whose code imports it.
Every import counts, also one inside a function (it runs when the function does).  A parent
package's ``__init__`` is not counted for its submodules (nsos's only re-export); a package that is
imported itself counts with its ``__init__`` and what that imports.
"""

from __future__ import annotations

import ast
import hashlib
from functools import lru_cache
from pathlib import Path

PACKAGE = Path(__file__).parent.parent
ROOT = PACKAGE.name  # "nsos"


def module_file(name: str) -> Path | None:
    """The file of package module ``name`` ("nsos.kernels.lanes" -> kernels/lanes/__init__.py), or None."""
    if name != ROOT and not name.startswith(ROOT + "."):
        return None
    parts = name.split(".")[1:]
    base = PACKAGE.joinpath(*parts)
    for f in (base.with_suffix(".py") if parts else None, base / "__init__.py"):
        if f is not None and f.is_file():
            return f
    return None


def _is_package(name: str) -> bool:
    f = module_file(name)
    return f is not None and f.name == "__init__.py"


@lru_cache(maxsize=None)
def imports(name: str) -> frozenset[str]:
    """The package modules that module ``name`` imports itself (anywhere in its body)."""
    f = module_file(name)
    if f is None:
        raise ValueError(f"module={name!r} is invalid: no such module in {ROOT}")
    here = name if _is_package(name) else name.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(f.read_text(), str(f))):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names if module_file(a.name))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here.rsplit(".", node.level - 1)[0] if node.level > 1 else here
                target = f"{base}.{node.module}" if node.module else base
            else:
                target = node.module or ""
            if not module_file(target):
                continue
            subs = [f"{target}.{a.name}" for a in node.names]
            named = [s for s in subs if module_file(s)]
            out.update(named)
            if len(named) < len(subs):  # names defined in the module itself
                out.add(target)
    out.discard(name)
    return frozenset(out)


def closure(roots, stop: tuple[str, ...] = ()) -> tuple[str, ...]:
    """``roots`` and every package module they import, transitively (sorted); a module under one of
    the prefixes ``stop`` is neither followed nor included."""
    def stopped(m):
        return any(m == s or m.startswith(s + ".") for s in stop)

    seen, todo = set(), [r for r in roots if not stopped(r)]
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        todo.extend(i for i in imports(m) if i not in seen and not stopped(i))
    return tuple(sorted(seen))


def files(roots, stop: tuple[str, ...] = ()) -> tuple[str, ...]:
    """The files of :func:`closure`, relative to the package (sorted)."""
    return tuple(sorted(module_file(m).relative_to(PACKAGE).as_posix() for m in closure(roots, stop)))


def source_hash(names) -> str:
    """Hash of the package files ``names`` (relative paths), in their order: a param of the jobs whose
    results they define, so that editing one reruns those jobs."""
    h = hashlib.sha256()
    for n in names:
        h.update((PACKAGE / n).read_bytes())
    return h.hexdigest()[:16]
