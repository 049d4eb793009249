"""Let LLVM use 512-bit vectors on CPUs with AVX-512 (must run before numba is imported).

LLVM prefers 256-bit vectors on Intel server cores by default; the structure-of-arrays row loops
of ``kernels.py`` are plain int32 lane arithmetic and run ~20% faster with 512-bit vectors on this
project's machine (docs/performance.md).  Only the speed changes: the kernels are integer code,
so every result is bit-identical at any vector width (tests/test_determinism.py runs both).

Nothing is changed when numba is already imported, when ``NUMBA_CPU_FEATURES`` is set, on CPUs
without AVX-512, or when ``NSOS_VECTOR_BITS=256``.
"""

from __future__ import annotations

import os
import sys

_WIDE = ",-prefer-256-bit"


def _host_features() -> str | None:
    """LLVM's feature string of this CPU ("+avx512f,..."), or None where llvmlite cannot tell."""
    try:
        import llvmlite.binding as ll

        return ll.get_host_cpu_features().flatten()
    except Exception:  # pragma: no cover - an exotic platform
        return None


def prefer_512_bit_vectors() -> bool:
    """Set ``NUMBA_CPU_FEATURES`` to the host's features minus ``prefer-256-bit``; True if it did."""
    if "numba" in sys.modules or os.environ.get("NUMBA_CPU_FEATURES") or os.environ.get("NSOS_VECTOR_BITS") == "256":
        return False
    features = _host_features()
    if features is None or "+avx512f" not in features.split(","):  # keep numba's defaults
        return False
    os.environ["NUMBA_CPU_FEATURES"] = features + _WIDE
    return True


def _compile_features() -> set[str] | None:
    """The CPU features numba compiles for in this process: ``NUMBA_CPU_FEATURES`` where set, else
    the host's; None where llvmlite cannot tell."""
    feats = os.environ.get("NUMBA_CPU_FEATURES", "") or _host_features()
    return None if feats is None else set(feats.split(","))


def vector_bytes() -> int:
    """Bytes per vector register the loop vectoriser uses in this process: 64 where 512-bit vectors
    are preferred (AVX-512 and ``-prefer-256-bit``), 32 with AVX/AVX2 (or AVX-512 at LLVM's default
    width), else 16.  The kernels pad their groups to whole vectors of it (``kernels.lanes``); only
    the speed depends on it."""
    flags = _compile_features()
    if flags is None:
        return 16
    if "+avx512f" in flags and _WIDE[1:] in flags:
        return 64
    return 32 if flags & {"+avx", "+avx2"} else 16


def has_avx512() -> bool:
    """True where numba compiles for AVX-512 (``NUMBA_CPU_FEATURES`` or the host): the kernels pick
    the form of the draw flags by it (``kernels.decisions.flag_byte``); only the speed depends on it."""
    return "+avx512f" in (_compile_features() or set())


def describe() -> str:
    """The vector-width setting numba runs with in this process, in words (for ``nsos bench``)."""
    feats = os.environ.get("NUMBA_CPU_FEATURES", "")
    if _WIDE[1:] in feats.split(","):
        return "512-bit vectors preferred (AVX-512, nsos.point.vector_width)"
    return "LLVM's default vector width" + (" (NUMBA_CPU_FEATURES set by the user)" if feats else "")
