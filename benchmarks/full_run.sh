#!/usr/bin/env bash
# The full paper-fidelity run, measured: wall time, peak memory, per-job costs.
#   benchmarks/full_run.sh            (from the repository root; `make venv` first)
# Writes benchmarks/full_run.log (snakemake + /usr/bin/time -v) and prints the summary tables.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/.venv/bin:$PATH"
{
  date -u +"run started %Y-%m-%dT%H:%M:%SZ"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
} | tee benchmarks/full_run.log
t0=$(date +%s)
/usr/bin/time -v snakemake -j2 all >>benchmarks/full_run.log 2>&1
t1=$(date +%s)
echo "wall: $((t1 - t0)) s" | tee -a benchmarks/full_run.log
grep -E "Maximum resident|Elapsed" benchmarks/full_run.log | tail -2
python benchmarks/summarize_run.py config.yaml $((t1 - t0))
