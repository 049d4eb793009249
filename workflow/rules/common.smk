# The workflow's logic is nsos.pipeline.workflow.Workflow's (tested without Snakemake): this file validates
# the config, builds the Workflow and hands its answers to the rules as input functions.
import os
import sys
from pathlib import Path

from nsos.point import config as nsconfig
from nsos.point import paths
from nsos.pipeline.workflow import Workflow

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "lib"))
from locks import clear_stale_locks  # workflow infrastructure, not physics

# one numba cache for all jobs, outside the source tree; warmed once before the fan-out
os.environ.setdefault("NUMBA_CACHE_DIR", str(Path(workflow.basedir, paths.NUMBA_CACHE)))
# a kill -9 leaves .snakemake/locks behind; remove them when no other snakemake runs here
clear_stale_locks(os.getcwd())

try:
    WF = Workflow(nsconfig.validate(config))
except ValueError as e:  # nsos.point.config.ConfigError names the key
    # the nsos command's convention for bad input: the message, exit status 2, before any job
    print(f"nsos: error: {e}", file=sys.stderr)
    sys.exit(2)

FIGURES = WF.figures
SIM_TABLES = [f for f in FIGURES if f.source == "sim"]


wildcard_constraints:
    curve="L[0-9]+_[A-Za-z0-9_.]+",
    block="[0-9]{4}-[0-9]{4}(_r[0-9]{3}-[0-9]{3})?",
    variant=WF.variants.regex(),


def names(figs):
    """A wildcard constraint matching exactly these figures' file stems."""
    return "|".join(f.name for f in figs)


def curve_params(w):
    return WF.point(w.curve, w.block)


def fused_params(w):
    return WF.fused_point(w.curve, w.block)


def sim_code(w):
    return WF.code_hash(w.curve)


def sim_warm(w):
    return WF.warm_flag(w.curve)


def block_seeds(w):
    return WF.seeds(w.block)


def sim_runtime(w):
    return WF.runtime_min(w.curve, w.block)


def sim_priority(w):
    return WF.priority(w.curve, w.block)


def fused_runtime(w):
    return WF.runtime_min(w.curve, w.block, fused=True)


def fused_priority(w):
    return WF.priority(w.curve, w.block, fused=True)


def sim_files(w):
    return WF.sim_files(w.fig, w.variant)


def table_params(w):
    return WF.table_params(w.fig)


def reading(w):
    return WF.reading(w.variant)


def report_inputs(w):
    return WF.report_inputs(w.variant)


def report_claims(w):
    return WF.variants.report_claims(w.variant)
