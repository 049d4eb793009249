"""Provenance of a simulation run, recorded once beside its tables and stamped into every output.

The record (``results/tables/provenance.json``) holds the git commit of the nsos source tree (with
a dirty flag), the versions of nsos, numba, numpy and snakemake, the effective config and its
SHA-256 — those of the run that *simulated* the tables.  The report's first lines, the HTML
report and the metadata of every PDF/PNG carry it, so rendering the same tables again, at any
later commit, gives byte-identical files.  :func:`strip` removes exactly these fields, so outputs
can be compared across commits (tests, the registry refactor's check).
"""

from __future__ import annotations

import hashlib
import json
import re
import struct
import subprocess
from importlib import metadata
from pathlib import Path

from . import paths
from .._version import __version__
from .io import atomic_path

#: the PNG text key that carries the stamp (PDFs carry it as /Keywords)
PNG_KEY = "nsos-provenance"
#: the report line that carries it
REPORT_PREFIX = "Provenance: "


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "n/a"


def source_root() -> Path:
    """The checkout the package runs from (this file is src/nsos/point/provenance.py in it)."""
    return Path(__file__).resolve().parents[3]


def git_state(root: Path) -> tuple[str, bool]:
    """(commit, dirty) of the checkout at ``root``; ("unknown", False) outside a git checkout."""
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                                check=True).stdout.strip()
        status = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown", False
    return commit, bool(status.strip())


def config_hash(config: dict) -> str:
    return hashlib.sha256(json.dumps(config, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def collect(config: dict, root: Path | None = None) -> dict:
    """The provenance record of a run with ``config`` from the source tree ``root``."""
    commit, dirty = git_state(source_root() if root is None else root)
    return {"commit": commit, "dirty": dirty,
            "versions": {"nsos": __version__, "numba": _version("numba"), "numpy": _version("numpy"),
                         "snakemake": _version("snakemake")},
            "config_sha256": config_hash(config), "config": config}


def write(record: dict, path) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")


def load(path) -> dict:
    return json.loads(Path(path).read_text())


def stamp(record: dict) -> str:
    """One line: commit (dirty flag), versions, config hash."""
    v = record["versions"]
    commit = record["commit"] + (" (dirty)" if record["dirty"] else "")
    return (f"commit {commit}; nsos {v['nsos']}, numba {v['numba']}, numpy {v['numpy']}, snakemake {v['snakemake']}; "
            f"config sha256 {record['config_sha256'][:16]}")


def figure_metadata(record: dict | None) -> dict:
    """savefig metadata per format (no time stamps, so the same data give the same bytes)."""
    pdf = {"CreationDate": None, "ModDate": None}
    png = {}
    if record is not None:
        pdf["Keywords"] = stamp(record)
        png[PNG_KEY] = stamp(record)
    return {"pdf": pdf, "png": png}


# --- comparing outputs across commits ---------------------------------------------------------

def _strip_png(data: bytes) -> bytes:
    out, i = [data[:8]], 8
    while i < len(data):
        n = struct.unpack(">I", data[i:i + 4])[0]
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        chunk = data[i:i + 12 + n]
        if not (kind in (b"tEXt", b"iTXt", b"zTXt") and body.split(b"\0", 1)[0] == PNG_KEY.encode()):
            out.append(chunk)
        i += 12 + n
    return b"".join(out)


def _strip_pdf(data: bytes) -> bytes:
    """Everything before the document information dictionary (matplotlib writes it, the xref
    table and the trailer last; the page content before it does not depend on the stamp)."""
    m = re.search(rb"/Info (\d+) 0 R", data)
    if not m:
        return data
    start = data.rfind(b"\n" + m.group(1) + b" 0 obj")
    return data[:start] if start > 0 else data


def _strip_text(data: bytes) -> bytes:
    """Without the provenance lines (REPORT_PREFIX: every report states its provenance on such a
    line) and the blank line that follows each."""
    lines = data.split(b"\n")
    out, skip_blank = [], False
    for line in lines:
        if line.startswith(REPORT_PREFIX.encode()):
            skip_blank = True
            continue
        if not (skip_blank and not line):
            out.append(line)
        skip_blank = False
    return b"\n".join(out)


def _strip_json(data: bytes) -> bytes:
    """Without the top-level key "provenance" (claims.json)."""
    doc = json.loads(data)
    if isinstance(doc, dict):
        doc.pop("provenance", None)
    return json.dumps(doc, sort_keys=True).encode()


def strip(data: bytes, suffix: str) -> bytes:
    """``data`` of a file of type ``suffix`` ('.png', '.pdf', '.md', '.json', ...) without its
    provenance fields."""
    strippers = {".png": _strip_png, ".pdf": _strip_pdf, ".md": _strip_text, ".json": _strip_json}
    return strippers.get(suffix, lambda b: b)(data)


def same_output(a, b) -> bool:
    """Whether two output files are identical apart from their provenance fields."""
    a, b = Path(a), Path(b)
    return strip(a.read_bytes(), a.suffix) == strip(b.read_bytes(), b.suffix)


#: the relative difference below which two tables count as numerically equal (``close_tables``): the
#: fits through LAPACK differ in their last digits between machines (docs/model.md, "Across machines")
CLOSE_RTOL = 1e-9


def close_tables(a, b, rtol: float = CLOSE_RTOL) -> float | None:
    """The largest relative difference between two CSV tables that have the same columns, rows and
    non-numeric cells and whose numbers differ by at most ``rtol`` relative (NaN where the other
    has NaN); None where they differ otherwise."""
    import numpy as np
    import pandas as pd

    try:
        x, y = (pd.read_csv(f) for f in (a, b))
    except (ValueError, pd.errors.ParserError):
        return None
    if list(x.columns) != list(y.columns) or x.shape != y.shape:
        return None
    worst = 0.0
    for c in x.columns:
        u, v = x[c], y[c]
        if u.dtype.kind in "fiu" and v.dtype.kind in "fiu":
            u, v = u.to_numpy(float), v.to_numpy(float)
            if not (np.isnan(u) == np.isnan(v)).all():
                return None
            ok = ~np.isnan(u)
            d = np.abs(u[ok] - v[ok]) / np.maximum(np.maximum(np.abs(u[ok]), np.abs(v[ok])), np.finfo(float).tiny)
            worst = max(worst, float(d.max(initial=0.0)))
        elif not (u.astype(str) == v.astype(str)).all():
            return None
    return worst if worst <= rtol else None


def _classify(pairs) -> dict:
    """{"same", "close", "differ"} of (relative path, file a, file b): "close" holds (path, the
    largest relative difference) of the CSV tables that differ only within CLOSE_RTOL."""
    out = {"same": [], "close": [], "differ": []}
    for rel, fa, fb in pairs:
        if same_output(fa, fb):
            out["same"].append(rel)
            continue
        d = close_tables(fa, fb) if Path(fa).suffix == ".csv" else None
        (out["differ"].append(rel) if d is None else out["close"].append((rel, d)))
    return out


def png_text(data: bytes) -> dict:
    """The tEXt entries of a PNG (for tests and readers)."""
    out, i = {}, 8
    while i < len(data):
        n = struct.unpack(">I", data[i:i + 4])[0]
        if data[i + 4:i + 8] == b"tEXt":
            k, v = data[i + 8:i + 8 + n].split(b"\0", 1)
            out[k.decode("latin-1")] = v.decode("latin-1")
        i += 12 + n
    return out



def compare_published(run, root=".", studies=()) -> dict:
    """Compare the published tree ``root``/docs with the outputs of the run in ``run`` (as
    :func:`compare_trees`; "only_a": published files the run did not write); ``studies``: the names
    of the studies whose published folders docs/<study>/ are compared (nsos.studies.STUDIES)."""
    pairs, missing = [], []
    for f in sorted(Path(root, paths.DOCS).rglob("*")):
        rel = f.relative_to(root).as_posix()
        target = paths.run_path(rel, studies) if f.is_file() and f.name != "provenance.json" else None
        if target is None:
            continue
        if not (Path(run) / target).is_file():
            missing.append(rel)
        else:
            pairs.append((rel, f, Path(run) / target))
    return {**_classify(pairs), "only_a": missing, "only_b": []}


def compare_trees(a, b, patterns=(f"{paths.RESULTS}/**/*", f"{paths.FIGURES}/**/*"), skip=("numba_cache", "benchmarks")) -> dict:
    """Compare the outputs of two runs (checkouts or copies ``a`` and ``b``) file by file with
    :func:`same_output`: {"same": [...], "close": [(path, relative difference)], "differ": [...],
    "only_a": [...], "only_b": [...]} of paths relative to the roots (``close``: tables equal to
    CLOSE_RTOL, :func:`close_tables`).  The provenance record itself and the folders ``skip`` are
    left out."""
    def files(root):
        root = Path(root)
        out = set()
        for pat in patterns:
            for p in root.glob(pat):
                rel = p.relative_to(root)
                if p.is_file() and p.name != "provenance.json" and not set(rel.parts) & set(skip):
                    out.add(rel.as_posix())
        return out

    fa, fb = files(a), files(b)
    r = _classify((f, Path(a) / f, Path(b) / f) for f in sorted(fa & fb))
    return {**r, "only_a": sorted(fa - fb), "only_b": sorted(fb - fa)}
