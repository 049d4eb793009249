"""Workflow infrastructure (imported by workflow/rules/common.smk): stale Snakemake locks after a
``kill -9`` (Linux /proc based)."""

import os
from pathlib import Path


def clear_stale_locks(workdir):
    """Remove .snakemake/locks when no other snakemake (or job of one) runs in this directory.

    A ``kill -9`` leaves the locks behind and the next run would refuse to start; the jobs of a
    live run are recognised by their cwd and a command line that mentions snakemake."""
    locks = Path(workdir) / ".snakemake" / "locks"
    if not locks.is_dir() or not any(locks.iterdir()) or not Path("/proc").is_dir():
        return
    mine = set()
    pid = os.getpid()
    while pid > 1:  # this process and its ancestors
        mine.add(pid)
        try:
            pid = int(
                Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1]
            )
        except (OSError, ValueError, IndexError):
            break
    here = os.path.realpath(workdir)
    for d in Path("/proc").iterdir():
        if not d.name.isdigit() or int(d.name) in mine:
            continue
        try:
            if (
                os.path.realpath(d / "cwd") == here
                and b"snakemake" in (d / "cmdline").read_bytes()
            ):
                return  # a live run: keep its locks
        except OSError:
            continue
    for f in locks.iterdir():
        f.unlink()
