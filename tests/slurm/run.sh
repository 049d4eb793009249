#!/usr/bin/env bash
# The cluster path, tested against real daemons: a one-node SLURM (with slurmdbd accounting) on this
# machine, the reduced workflow run through snakemake-executor-plugin-slurm with
# --workflow-profile profiles/slurm, its tables and figures compared byte for byte with a local run
# of the same config, and a deliberately failing simulation job that must make snakemake exit
# non-zero in bounded time, after which a rerun redoes only the failed jobs.
#
# Needs root on Debian (apt-get, daemons started by hand: there is no systemd).  Idempotent; stops
# every daemon it started (by pid file) and removes its scratch space on exit.
#   tests/slurm/run.sh            (uses ./.venv; `make venv` first)
set -euo pipefail

REPO=$(cd "$(dirname "$0")/../.." && pwd)
VENV=${VENV:-$REPO/.venv}
WORK=${NSOS_SLURM_WORK:-/tmp/nsos-slurm}
RUN=${NSOS_SLURM_RUN:-/run/nsos-slurm}   # pid files, sockets, spool, logs (munged refuses world-writable dirs)
SNAKEMAKE_TIMEOUT=${SNAKEMAKE_TIMEOUT:-1200}
CLUSTER=nsos
DBPASS=nsos-test-only
HOST=$(hostname -s)
NCPU=$(nproc)

say() { printf '[slurm-test %(%H:%M:%S)T] %s\n' -1 "$*"; }
die() { say "FAIL: $*"; exit 1; }

[ "$(id -u)" = 0 ] || die "needs root (it installs packages and starts daemons)"
[ -f /etc/debian_version ] || die "needs Debian (apt-get)"
[ -x "$VENV/bin/snakemake" ] || die "no snakemake in $VENV (run 'make venv' first)"
export PATH="$VENV/bin:$PATH"      # jobs inherit the environment (--export=ALL)
export NUMBA_CACHE_DIR=${NUMBA_CACHE_DIR:-$REPO/.numba_cache}

# ---- packages -------------------------------------------------------------------------------
PKGS="slurmctld slurmd slurm-client munge slurmdbd mariadb-server"
missing=$(for p in $PKGS; do dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q "ok installed" || echo "$p"; done)
if [ -n "$missing" ]; then
  say "installing: $missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq $missing >/dev/null
fi

# ---- stop whatever a previous run left, then start clean -------------------------------------
stop_daemons() {
  for name in slurmd slurmctld slurmdbd mariadbd munged; do
    f=$RUN/$name.pid
    [ -f "$f" ] || continue
    pid=$(cat "$f" 2>/dev/null || true)
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$f"
  done
}
restore_conf() {
  [ -f /etc/slurm/slurm.conf.nsos-test ] || return 0
  rm -f /etc/slurm/slurm.conf /etc/slurm/slurmdbd.conf /etc/slurm/slurm.conf.nsos-test
  for f in slurm.conf slurmdbd.conf; do
    [ -f "$RUN/backup/$f" ] && cp -p "$RUN/backup/$f" "/etc/slurm/$f"
  done
  return 0
}
cleanup() {
  rc=$?
  stop_daemons
  if [ "$rc" != 0 ] && [ -d "$RUN" ]; then
    say "logs of the daemons (last lines):"
    for f in "$RUN"/*.log; do [ -f "$f" ] && { echo "== $f"; tail -n 15 "$f"; }; done
  fi
  restore_conf
  rm -rf "$WORK" "$RUN"
  exit "$rc"
}
stop_daemons
restore_conf
rm -rf "$WORK" "$RUN"
mkdir -p "$WORK" "$RUN"/{spool,state,munge,mysql}
chmod 755 "$RUN"
trap cleanup EXIT

# ---- munge ----------------------------------------------------------------------------------
[ -s /etc/munge/munge.key ] || { dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null; }
chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
# the default socket: not every slurm code path honours AuthInfo=socket=...
mkdir -p /run/munge && chown munge:munge /run/munge && chmod 755 /run/munge
chown munge:munge "$RUN/munge"
runuser -u munge -- /usr/sbin/munged --force --pid-file="$RUN/munge/munged.pid" \
  --log-file="$RUN/munge/munged.log" --seed-file="$RUN/munge/munged.seed"
for _ in $(seq 50); do [ -s "$RUN/munge/munged.pid" ] && break; sleep 0.1; done
cp "$RUN/munge/munged.pid" "$RUN/munged.pid"
echo test | munge | unmunge >/dev/null || die "munge does not work"

# ---- mariadb (loopback only) ------------------------------------------------------------------
chown mysql:mysql "$RUN/mysql"
[ -d /var/lib/mysql/mysql ] || mariadb-install-db --user=mysql --datadir=/var/lib/mysql >/dev/null
/usr/sbin/mariadbd --user=mysql --datadir=/var/lib/mysql --bind-address=127.0.0.1 --port=3306 \
  --socket="$RUN/mysql/mysqld.sock" --pid-file="$RUN/mysql/mariadbd.pid" --log-error="$RUN/mysql/mariadbd.log" \
  --skip-name-resolve >/dev/null 2>&1 &
for _ in $(seq 150); do [ -S "$RUN/mysql/mysqld.sock" ] && [ -s "$RUN/mysql/mariadbd.pid" ] && break; sleep 0.1; done
[ -S "$RUN/mysql/mysqld.sock" ] || { tail "$RUN/mysql/mariadbd.log"; die "mariadbd did not start"; }
cp "$RUN/mysql/mariadbd.pid" "$RUN/mariadbd.pid"
mariadb --socket="$RUN/mysql/mysqld.sock" -uroot <<SQL
CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY '$DBPASS';
CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY '$DBPASS';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';
FLUSH PRIVILEGES;
SQL

# ---- slurm configuration ----------------------------------------------------------------------
# the default location: the executor plugin strips SLURM_* (SLURM_CONF too) from the jobs' environment,
# so srun inside a job only finds the configuration there.  An existing one is backed up and restored.
CONF=/etc/slurm
mkdir -p "$CONF" "$RUN/backup"
for f in slurm.conf slurmdbd.conf; do
  [ -f "$CONF/$f" ] && [ ! -f "$CONF/$f.nsos-test" ] && cp -p "$CONF/$f" "$RUN/backup/$f"
done
touch "$CONF/slurm.conf.nsos-test"   # marks the files below as this test's
MEM=$(awk '/MemTotal/ {print int($2/1024*0.8)}' /proc/meminfo)
cat >"$CONF/slurm.conf" <<EOF
ClusterName=$CLUSTER
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=300
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$RUN/state
SlurmdSpoolDir=$RUN/spool
SlurmctldPidFile=$RUN/slurmctld.pid
SlurmdPidFile=$RUN/slurmd.pid
SlurmctldLogFile=$RUN/slurmctld.log
SlurmdLogFile=$RUN/slurmd.log
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=16819
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$NCPU RealMemory=$MEM State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
cat >"$CONF/slurmdbd.conf" <<EOF
AuthType=auth/munge
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=16819
SlurmUser=root
PidFile=$RUN/slurmdbd.pid
LogFile=$RUN/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=3306
StorageUser=slurm
StoragePass=$DBPASS
StorageLoc=slurm_acct_db
EOF
chmod 600 "$CONF/slurmdbd.conf"
export SLURM_CONF=$CONF/slurm.conf

# ---- slurm daemons ----------------------------------------------------------------------------
slurmdbd   # reads slurmdbd.conf next to $SLURM_CONF
for _ in $(seq 100); do timeout 5 sacctmgr -n show cluster >/dev/null 2>&1 && break; sleep 0.2; done
sacctmgr -i add cluster "$CLUSTER" >/dev/null 2>&1 || true
sacctmgr -i add account nsos Cluster="$CLUSTER" Description="nsos test" >/dev/null 2>&1 || true
sacctmgr -i add user root Account=nsos DefaultAccount=nsos >/dev/null 2>&1 || true
slurmctld -f "$CONF/slurm.conf"
slurmd -f "$CONF/slurm.conf" -N "$HOST"
state=""
for _ in $(seq 150); do
  state=$(timeout 5 sinfo -h -N -o %T 2>/dev/null | head -n1 || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || die "node not idle (sinfo says '$state')"
say "SLURM up: $(sinfo -h -o '%P %D %C %T' | head -n1)"

# ---- the workflow: local reference, then the cluster ------------------------------------------
copy_repo() {
  mkdir -p "$1"
  (cd "$REPO" && cp -r Snakefile config.yaml config workflow profiles "$1"/)
}
CI=(--configfile=config/ci.yaml)
# the cluster runs with profiles/slurm as it is (seeds_per_job=128, plan_cores=64; no curve is
# split into jobs shorter than min_job_s, 30 s), the local reference with config/ci.yaml's
# seeds_per_job=4: the two job layouts differ, and the tables must not notice
SLURM=(--workflow-profile profiles/slurm --slurm-init-seconds-before-status-checks 2)

copy_repo "$WORK/local"
say "local reference run"
(cd "$WORK/local" && snakemake -j2 -q "${CI[@]}" all >"$RUN/local.log" 2>&1) || { tail -n 40 "$RUN/local.log"; die "local run failed"; }

copy_repo "$WORK/cluster"
say "cluster run (profiles/slurm)"
t0=$(date +%s)
(cd "$WORK/cluster" && timeout -s INT "$SNAKEMAKE_TIMEOUT" snakemake "${SLURM[@]}" "${CI[@]}" -- all \
  >"$RUN/cluster.log" 2>&1) || { tail -n 60 "$RUN/cluster.log"; die "cluster run failed"; }
say "cluster run finished in $(( $(date +%s) - t0 )) s; $(sacct -n -X -o JobID | wc -l) SLURM jobs in slurmdbd so far (earlier runs included)"
grep -q "slurm" "$RUN/cluster.log" || die "the cluster log shows no SLURM submission"
# the cluster run simulates every curve's seeds in one job, the local run in blocks of 4 seeds
cluster_jobs=$(cd "$WORK/cluster" && find results/sim -name 'seeds*.csv' | wc -l)
local_jobs=$(cd "$WORK/local" && find results/sim -name 'seeds*.csv' | wc -l)
[ "$cluster_jobs" -gt 0 ] && [ "$local_jobs" -gt "$cluster_jobs" ] || die "expected fewer, larger jobs on the cluster ($cluster_jobs cluster, $local_jobs local)"
say "the cluster ran $cluster_jobs simulation jobs, the local run $local_jobs"

# the provenance record differs (the profile sets seeds_per_job, part of the effective config), so
# it is left out and the report and figures are compared without their provenance stamps
for d in results/tables results/analysis; do
  diff -r -x provenance.json "$WORK/local/$d" "$WORK/cluster/$d" >/dev/null || die "$d differ between local and cluster runs"
done
same() { python -c "import sys; from nsos.point.provenance import same_output; sys.exit(not same_output('$1', '$2'))"; }
same "$WORK/local/results/reproduction.md" "$WORK/cluster/results/reproduction.md" || die "reproduction.md differs"
for f in "$WORK"/local/paper_figures/*; do
  same "$f" "$WORK/cluster/paper_figures/$(basename "$f")" || die "$(basename "$f") differs"
done
say "tables, fits, report and all $(ls "$WORK"/local/paper_figures | wc -l) figure files are identical to the local run (provenance stamps aside)"

# ---- a failing simulation job: reported, bounded, and only it is redone ---------------------------
copy_repo "$WORK/fail"
read -r T1 T2 FAIL < <(cd "$WORK/fail" && python -c "
from nsos.point import config
from nsos.drawing import figures
from nsos.planning import plan
c = config.load('config/ci.yaml')
print(figures.figure(8).table_path, figures.figure(10).table_path, plan.build(c, figures.FIGURES).figure_curves[8][0])")
say "failing on purpose: every simulate job of curve $FAIL (NSOS_FAIL_CURVE and tests/slurm/fail_on_purpose on PYTHONPATH, inherited by the SLURM jobs)"
t0=$(date +%s)
set +e
(cd "$WORK/fail" && NSOS_FAIL_CURVE="$FAIL" PYTHONPATH="$REPO/tests/slurm/fail_on_purpose${PYTHONPATH:+:$PYTHONPATH}" \
  timeout -s INT "$SNAKEMAKE_TIMEOUT" snakemake "${SLURM[@]}" "${CI[@]}" --keep-going -- "$T1" "$T2" >"$RUN/fail.log" 2>&1)
rc=$?
set -e
dt=$(( $(date +%s) - t0 ))
[ "$rc" != 0 ] || die "snakemake exited 0 although a job failed"
[ "$rc" != 124 ] || die "snakemake did not stop by itself within ${SNAKEMAKE_TIMEOUT} s"
grep -qi "error in rule simulate" "$RUN/fail.log" || { tail -n 40 "$RUN/fail.log"; die "the failure was not reported"; }
say "the failing job was reported, snakemake exited $rc after $dt s"
ls "$WORK/fail/results/sim/$FAIL/"*.csv >/dev/null 2>&1 && die "the failed curve left outputs"
before=$(cd "$WORK/fail" && find results/sim -name '*.csv' -printf '%p %T@\n' | sort)
[ -n "$before" ] || die "the jobs that should succeed left no outputs"
(cd "$WORK/fail" && timeout -s INT "$SNAKEMAKE_TIMEOUT" snakemake "${SLURM[@]}" "${CI[@]}" -- "$T1" "$T2" \
  >"$RUN/fix.log" 2>&1) || { tail -n 40 "$RUN/fix.log"; die "rerun after the fix failed"; }
after=$(cd "$WORK/fail" && find results/sim -name '*.csv' -printf '%p %T@\n' | sort)
unchanged=$(comm -12 <(echo "$before") <(echo "$after") | wc -l)
[ "$unchanged" = "$(echo "$before" | wc -l)" ] || die "jobs that had succeeded were redone"
redone=$(comm -13 <(echo "$before") <(echo "$after") | awk '{print $1}')
echo "$redone" | grep -qv "/$FAIL/" && die "jobs other than the failed curve's were redone: $redone"
cmp -s "$WORK/local/$T1" "$WORK/fail/$T1" || die "the repaired table differs from the local run"
say "rerun redid only the $(echo "$redone" | wc -l) failed jobs; the table matches the local run"
say "PASS"
