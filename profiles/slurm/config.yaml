# Cluster profile: the same workflow on SLURM through snakemake-executor-plugin-slurm.
#   snakemake --workflow-profile profiles/slurm all
# Edit the partition (and add slurm_account) for your site; see docs/cluster.md.
executor: slurm                  # submit every non-local rule with sbatch
jobs: 100                        # at most this many SLURM jobs queued/running at once
local-cores: 2                   # cores for the rules run on the submit host (localrules below)
latency-wait: 30                 # shared file systems can show outputs late
rerun-incomplete: true           # after a crash, redo the jobs that did not finish
restart-times: 1                 # retry a failed job once (node failures); real failures still fail
printshellcmds: true
default-resources:
  slurm_partition: "debug"       # the partition to submit to (site-specific)
  runtime: 10                    # minutes; simulate overrides it per job from its vehicle-updates
  mem_mb: 1000                   # a job holds at most a few MB of state; 1 GB is ample
  cpus_per_task: 1               # plugin default from threads; set per rule below
set-resources:
  simulate:
    cpus_per_task: 1             # = threads of the rule (config key 'threads')
    mem_mb: 1000
# one sbatch per job: the plugin's array mode (slurm-array-jobs) packs the commands of all array
# tasks into one argument of the job script, which breaks beyond ~75 tasks (seen with the reduced
# config's 133 split jobs: "File name too long"), and a paper-fidelity DAG level has 94-150
# cluster jobs should run minutes, not seconds: all seeds of a curve (up to 128) in one job, and the job
# layout planned for 64 cores: curves longer than 1/64 of the work split into density runs
# (`nsos estimate --cores 64`); neither changes a result
config:
  - seeds_per_job=128
  - plan_cores=64
