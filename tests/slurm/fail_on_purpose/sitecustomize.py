"""Test-only failure injection for tests/slurm/run.sh, kept out of the workflow: with this folder on
PYTHONPATH and NSOS_FAIL_CURVE set, every simulation job of that curve fails (exit 3) instead of
writing its output, so the test can check how a failed job is reported and redone.  Python imports
this module at start-up in every process that inherits the environment (the SLURM jobs too); it
acts only in a Snakemake job running workflow/scripts/simulate.py."""

import os
import sys

_CURVE = os.environ.get("NSOS_FAIL_CURVE")

if _CURVE and sys.argv and sys.argv[0].endswith("simulate.py"):
    import nsos.point.io

    _write_csv = nsos.point.io.write_csv

    def _failing_write_csv(df, path, *args, **kwargs):
        if f"sim/{_CURVE}/" in str(path):
            print(f"NSOS_FAIL_CURVE={_CURVE!r}: failing on purpose (tests/slurm/fail_on_purpose)", file=sys.stderr)
            sys.exit(3)
        return _write_csv(df, path, *args, **kwargs)

    nsos.point.io.write_csv = _failing_write_csv
