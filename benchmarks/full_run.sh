#!/usr/bin/env bash
# The full paper-fidelity run, measured: wall time, peak memory, per-job costs.
#   benchmarks/full_run.sh            (from the repository root; `make venv` first)
#   benchmarks/full_run.sh followup   (another target: its wall time and memory, no job tables)
# Writes benchmarks/full_run.log (the target's: benchmarks/<target>_run.log; snakemake +
# /usr/bin/time -v) and prints the summary tables.
# The log is written to logs/ during the run and moved into place at the end, so that the
# checkout stays clean while the provenance record of the run is taken (nsos.point.provenance).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/.venv/bin:$PATH"
if [ -n "$(git status --porcelain --untracked-files=no 2>/dev/null)" ]; then
  echo "WARNING: the checkout has uncommitted changes: the run's provenance record will say 'dirty'" >&2
  echo "         (commit first, or retake it afterwards: snakemake -j2 all --forcerun provenance)" >&2
fi
TARGET=${1:-all}
NAME=$([ "$TARGET" = all ] && echo full || echo "$TARGET")
mkdir -p logs
LOG=logs/${NAME}_run.log
{
  date -u +"run started %Y-%m-%dT%H:%M:%SZ"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
} | tee "$LOG"
t0=$(date +%s)
/usr/bin/time -v snakemake -j2 "$TARGET" >>"$LOG" 2>&1
t1=$(date +%s)
echo "wall: $((t1 - t0)) s" | tee -a "$LOG"
grep -E "Maximum resident|Elapsed" "$LOG" | tail -2
mv "$LOG" "benchmarks/${NAME}_run.log"
if [ "$TARGET" = all ]; then
  python benchmarks/summarize_run.py config.yaml $((t1 - t0)) | tee -a benchmarks/full_run.log
fi
