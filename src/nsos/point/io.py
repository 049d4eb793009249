"""Atomic file output: write to a temporary file in the target folder, then rename."""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: read once, at import: os.umask can only be read by setting it, which is not thread-safe later
UMASK = _umask()


@contextmanager
def atomic_path(path: str | os.PathLike):
    """Yield a temporary path next to ``path``; rename it onto ``path`` only if the block succeeds,
    so a killed or failed writer never leaves a complete-looking file behind.  An existing path
    that is no regular file (``/dev/null``, a FIFO, a terminal) is written in place: renaming over
    it would replace the device by a file."""
    path = Path(path)
    if path.exists() and not path.is_file():
        yield path
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~UMASK)  # mkstemp makes it 0600; an output is as readable as any new file
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_csv(df, path):
    """Write a DataFrame atomically, with full float precision (round-trips bit-identically)."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=None)
