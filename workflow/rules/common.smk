# Helpers shared by the rules: the plan and the figure registry (both from the nsos package),
# source hashes, and the per-figure config each rule receives through params.
import hashlib
import os
import sys
from pathlib import Path

import nsos
from nsos import figures as nsfigures
from nsos import kernels as nskernels
from nsos import plan as nsplan
from nsos import report as nsreport

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "lib"))
from locks import clear_stale_locks  # workflow infrastructure, not physics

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


CORE_HASH = source_hash(
    *(f"kernels/{n}" for n in nskernels.SOURCES),
    "params.py",
    "simulate.py",
    "observables.py",
)
TABLE_HASH = source_hash("tables.py", "analysis.py")


def plot_hash(fig):
    """The shared plot style and the figure's own plot module (a toy entry may have none)."""
    own = getattr(fig.plot, "source", None)
    return source_hash("plotting.py", "render.py", *([own] if own else []))


REPORT_HASH = source_hash("report.py", "analysis.py", "paper.py")

# a kill -9 leaves .snakemake/locks behind; remove them when no other snakemake runs here
clear_stale_locks(os.getcwd())

try:
    nsplan.check_config(config)
except nsplan.ConfigError as e:
    raise WorkflowError(str(e))

PLAN = nsplan.build(config)
# the other readings of rule 2(II) for the `variants` target (docs/model.md); their q = 0 curves are
# the main plan's, so they are simulated once
VARIANT_RULES = list(config["variants"]["rules"])
VPLANS = {
    r: nsplan.build({**config, "rule": r}, cap_s=PLAN.job_cap_s())
    for r in VARIANT_RULES
}
# the variants' q > 0 curves carry a suffix per reading; one job simulates a (curve, block) under
# all of these readings at once (the job simulate_readings; shared random numbers, wider rows)
FUSED_RULES = [r for r in VARIANT_RULES if nsplan.rule_suffix(r)]
# every curve a simulation job may be asked for, in the main plan's job layout
SIMPLAN = nsplan.Plan(config, cap_s=PLAN.job_cap_s())
for _pl in [PLAN, *VPLANS.values()]:
    SIMPLAN.curves.update(_pl.curves)
FIGURES = nsfigures.FIGURES
SIM_TABLES = [f for f in FIGURES if f.source == "sim"]
PROVENANCE = "results/tables/provenance.json"


def simulations_signature():
    """What the simulations depend on: the kernel sources, every curve with its densities, the
    seeds and the space-time record's spec (not how seeds are split into jobs)."""
    h = hashlib.sha256(CORE_HASH.encode())
    for cid in sorted(PLAN.curves):
        h.update(
            f"{cid}|{PLAN.curves[cid].rhos}|seeds={PLAN.curves[cid].seeds}".encode()
        )
    for f in FIGURES:
        if f.source == "spacetime":
            h.update(repr(sorted(config["figures"][f.key].items())).encode())
    return h.hexdigest()[:16]


SIM_SIGNATURE = simulations_signature()


def names(figs):
    """A wildcard constraint matching exactly these figures' file stems."""
    return "|".join(f.name for f in figs)


wildcard_constraints:
    curve="L[0-9]+_[A-Za-z0-9_.]+",
    block="[0-9]{4}-[0-9]{4}(_r[0-9]{3}-[0-9]{3})?",


def curve_params(wildcards):
    """The job's point: its curve's parameters and the densities of its block."""
    return point(SIMPLAN.curves[wildcards.curve], wildcards.block)


def point(c, block):
    """A curve's parameters and the densities of one of its blocks (a job's params.point)."""
    return {
        "L": c.L,
        "vmax": c.vmax,
        "p": c.p,
        "q": c.q,
        "steps": c.steps,
        "discard": c.discard,
        "rhos": list(nsplan.parse_block(block).densities(c)),
        "rmax": c.rmax,
        "g_every": c.g_every,
        "rule": c.rule,
    }


# a simulate_readings job writes every reading's file of one block: the readings' layouts must agree
# (they do: a job's predicted cost does not depend on the reading)
for _cid in PLAN.curves:
    _layouts = {
        tuple(VPLANS[r].block_names(_cid + nsplan.rule_suffix(r)))
        for r in FUSED_RULES
        if _cid + nsplan.rule_suffix(r) in VPLANS[r].curves
    }
    if len(_layouts) > 1:
        raise WorkflowError(
            f"the readings of curve {_cid} have different job layouts: {_layouts}"
        )


def fused_curves(wildcards):
    """The curves of a simulate_readings job: its base curve under each of FUSED_RULES."""
    return [
        VPLANS[r].curves[wildcards.curve + nsplan.rule_suffix(r)] for r in FUSED_RULES
    ]


def readings_params(wildcards):
    """The job's point (as curve_params) and the readings it simulates together."""
    return {**point(fused_curves(wildcards)[0], wildcards.block), "rules": FUSED_RULES}


def readings_runtime(wildcards):
    b = nsplan.parse_block(wildcards.block)
    return sum(
        nsplan.job_runtime_min(SIMPLAN, c.id, b) for c in fused_curves(wildcards)
    )


def readings_priority(wildcards):
    c = fused_curves(wildcards)[0]
    return nsplan.job_priority(SIMPLAN, c.id, nsplan.parse_block(wildcards.block))


def block_seeds(wildcards):
    a, b = nsplan.parse_block(wildcards.block).seeds
    return list(range(a, b + 1))


def sim_files(wildcards):
    """Every simulation output a figure's table needs (under the reading wildcards.rule, if any)."""
    pl = VPLANS[wildcards.rule] if "rule" in wildcards.keys() else PLAN
    ids = pl.figure_curves[nsfigures.figure(wildcards.fig).number]
    return [f"results/sim/{i}/seeds{b}.csv" for i in ids for b in pl.block_names(i)]


def table_params(wildcards):
    """The part of the config a figure's table and fit read (its registry entry's table_keys)."""
    return nsfigures.table_config(nsfigures.figure(wildcards.fig), config)


def all_figures():
    return [path for f in FIGURES for path in f.outputs().values()]


def sim_runtime(wildcards):
    return nsplan.job_runtime_min(
        SIMPLAN, wildcards.curve, nsplan.parse_block(wildcards.block)
    )


def sim_priority(wildcards):
    return nsplan.job_priority(
        SIMPLAN, wildcards.curve, nsplan.parse_block(wildcards.block)
    )
