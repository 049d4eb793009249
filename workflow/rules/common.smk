# Helpers shared by the rules: the simulation plan, source hashes, and checks of the config that
# the JSON schema cannot express.  Everything physics-related comes from the nsos package.
import hashlib
import os
from pathlib import Path

import nsos
from nsos import estimate as nsestimate
from nsos import plan as nsplan
from nsos.locks import clear_stale_locks

ROOT = Path(workflow.basedir)
# one numba cache for all jobs, outside the source tree; warmed once before the fan-out
os.environ.setdefault("NUMBA_CACHE_DIR", str(ROOT / "results" / "numba_cache"))


def source_hash(*names):
    """Hash of nsos source files: passed as a param so that editing them reruns the right jobs."""
    h = hashlib.sha256()
    pkg = Path(nsos.__file__).parent
    for n in names:
        h.update((pkg / n).read_bytes())
    return h.hexdigest()[:16]


CORE_HASH = source_hash("kernels.py", "params.py", "simulate.py", "observables.py")
TABLE_HASH = source_hash("tables.py", "analysis.py")
PLOT_HASH = source_hash("plotting.py")
REPORT_HASH = source_hash("report.py", "analysis.py")


# a kill -9 leaves .snakemake/locks behind; remove them when no other snakemake runs here
clear_stale_locks(os.getcwd())


class ConfigError(Exception):
    pass


def check_config(c):
    """Cross-key checks; the message names the offending key."""
    if c["discard"] >= c["steps"]:
        raise ConfigError(
            f"config key 'discard' ({c['discard']}) must be smaller than 'steps' ({c['steps']})"
        )
    for name, items in c["grids"].items():
        try:
            vals = nsplan.expand_grid(items)
        except ValueError:
            raise ConfigError(
                f"config key 'grids.{name}' has a malformed 'start:stop:step' entry: {items}"
            )
        bad = [v for v in vals if not 0 < v <= 1]
        if bad or not vals:
            raise ConfigError(
                f"config key 'grids.{name}' has densities outside (0, 1]: {bad or items}"
            )
    for fig, spec in c["figures"].items():
        for key in ("grid", "det_grid"):
            if key in spec and spec[key] not in c["grids"]:
                raise ConfigError(
                    f"config key 'figures.{fig}.{key}' names an unknown grid '{spec[key]}'"
                )
    f12 = c["figures"]["fig12"]
    if not any(
        abs(r - f12["rho"]) < 1e-12 for r in nsplan.expand_grid(c["grids"][f12["grid"]])
    ):
        raise ConfigError(
            f"config key 'figures.fig12.rho' ({f12['rho']}) is not on grid '{f12['grid']}'"
        )
    if c["correlation"]["rmax"] >= min(c["L"], c["figures"]["fig11"]["det_L"]):
        raise ConfigError(
            f"config key 'correlation.rmax' ({c['correlation']['rmax']}) must be smaller than L"
        )
    if c["figures"]["fig02"]["vmax"] > 9:
        raise ConfigError("config key 'figures.fig02.vmax' must be a single digit")


try:
    check_config(config)
except ConfigError as e:
    raise WorkflowError(str(e))

PLAN = nsplan.build(config)
BLOCKS = dict(zip(PLAN.block_names(), PLAN.seed_blocks()))


wildcard_constraints:
    curve="L[0-9]+_[A-Za-z0-9_.]+",
    block="[0-9]{4}-[0-9]{4}",
    fig="fig[0-9]{2}_[a-z_]+",


def curve_params(wildcards):
    c = PLAN.curves[wildcards.curve]
    return {
        "L": c.L,
        "vmax": c.vmax,
        "p": c.p,
        "q": c.q,
        "steps": c.steps,
        "discard": c.discard,
        "rhos": list(c.rhos),
        "rmax": c.rmax,
        "g_every": c.g_every,
    }


def block_seeds(wildcards):
    a, b = BLOCKS[wildcards.block]
    return list(range(a, b + 1))


def fig_number(name):
    return int(name[3:5])


def sim_files(wildcards):
    """Every simulation output a figure's table needs."""
    ids = PLAN.figure_curves[fig_number(wildcards.fig)]
    return [f"results/sim/{i}/seeds{b}.csv" for i in ids for b in PLAN.block_names()]


def all_figures():
    return [
        f"paper_figures/{nsplan.fig_name(n)}.{ext}"
        for n in range(1, 15)
        for ext in ("pdf", "png")
    ]


def job_updates(wildcards):
    """Vehicle-updates of one simulation job (curve, seed block)."""
    a, b = BLOCKS[wildcards.block]
    return PLAN.curves[wildcards.curve].updates_per_seed() * (b - a + 1)


def sim_runtime(wildcards):
    """Minutes a simulation job may take (for cluster executors): from its vehicle-updates at a
    pessimistic 10 ns per update, at least 5 minutes."""
    return max(5, int(job_updates(wildcards) * 10e-9 / 60) + 1)


def sim_priority(wildcards):
    """Longest simulation jobs first, so that a run does not end with one long job on one core
    while the other idles: priority = expected kernel seconds (nsos.estimate's measured speeds,
    tripled where g(r) is accumulated)."""
    c = PLAN.curves[wildcards.curve]
    ns = nsestimate.LOADED_NS_PER_UPDATE[nsestimate.kind(c)] * (3 if c.rmax else 1)
    return 1 + int(job_updates(wildcards) * ns * 1e-9)
