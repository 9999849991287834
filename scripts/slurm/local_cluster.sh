#!/usr/bin/env bash
# A real one-node Slurm cluster in one folder, for the tests and for trying the sweep scripts on
# a workstation (docs/scale-out.md): munged, slurmctld and slurmd of Debian's slurm-wlm and munge
# (scripts/setup.sh), run as root without systemd, their configuration, key, state, logs and
# sockets all under DIR. The node is this host with its cores; no cgroups (proctrack/linuxproc).
#   scripts/slurm/local_cluster.sh start DIR   configure and start; returns when the node is idle
#   scripts/slurm/local_cluster.sh stop DIR    cancel what is left, stop the daemons
#   scripts/slurm/local_cluster.sh env DIR     print the export a client needs (SLURM_CONF)
# Exit 0 on success; 1 when a daemon did not start or the node did not come up in time (the
# daemons' logs are printed); 77 when this machine cannot run it (not root, no packages).
set -euo pipefail

usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; }
[[ $# -eq 2 ]] || { usage >&2; exit 2; }
action=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)
export SLURM_CONF=$dir/slurm.conf
wait_s=${SMP_SLURM_WAIT:-30}  # s, each wait's bound

# wait_for SECONDS COMMAND...: polls COMMAND every 0.1 s until it succeeds; 1 on the timeout.
wait_for() {
  local until=$((SECONDS + $1))
  shift
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < until)) || return 1
    sleep 0.1
  done
}

pid_of() { [[ -s $dir/$1.pid ]] && cat "$dir/$1.pid"; }
alive() { local p; p=$(pid_of "$1") && kill -0 "$p" 2>/dev/null; }

logs() {
  for f in "$dir"/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log; do
    [[ -f $f ]] && { echo "---- $f (last lines)"; tail -n 15 "$f"; }
  done
}

configure() {
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  mkdir -p "$dir/m" "$dir/state" "$dir/spool"
  chmod 755 "$dir/m"  # munged: "execute permissions for all required" on the socket's folder
  # The addresses given, so that no client call waits on name resolution (about 11 s each).
  cat >"$SLURM_CONF" <<CONF
ClusterName=smp
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/m/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
SchedulerType=sched/backfill
SlurmctldPort=${SMP_SLURMCTLD_PORT:-6817}
SlurmdPort=${SMP_SLURMD_PORT:-6818}
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus Sockets=1 CoresPerSocket=$cpus ThreadsPerCore=1 RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  if [[ $(id -u) -ne 0 ]]; then
    echo "local_cluster.sh: the daemons run as root here (SlurmUser=root): not root" >&2
    exit 77
  fi
  local p
  for p in munged mungekey slurmctld slurmd sinfo sbatch; do
    if ! command -v "$p" >/dev/null && [[ ! -x /usr/sbin/$p ]]; then
      echo "local_cluster.sh: no $p: install slurm-wlm and munge (scripts/setup.sh)" >&2
      exit 77
    fi
  done
  export PATH=$PATH:/usr/sbin
  if alive slurmctld || alive slurmd || alive munged; then
    echo "local_cluster.sh: a cluster already runs in $dir: stop it first" >&2
    exit 1
  fi
  configure
  rm -f "$dir/m/munge.key"
  mungekey --create --keyfile="$dir/m/munge.key"
  chmod 0400 "$dir/m/munge.key"
  # Not --force: it would ignore the lock on the socket of a munged already running.
  munged --key-file="$dir/m/munge.key" --socket="$dir/m/munge.sock" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/m/munge.seed"
  if ! wait_for "$wait_s" test -S "$dir/m/munge.sock"; then
    echo "local_cluster.sh: munged did not start" >&2
    logs >&2
    exit 1
  fi
  slurmctld
  slurmd
  if ! wait_for "$wait_s" sh -c "sinfo -h -N -o %t | grep -qx idle"; then
    echo "local_cluster.sh: the node is not idle after ${wait_s} s: $(sinfo -h -N -o %t 2>&1 || true)" >&2
    logs >&2
    exit 1
  fi
  echo "local_cluster.sh: slurm is up in $dir ($(hostname -s), $(nproc) CPUs): export SLURM_CONF=$SLURM_CONF"
}

stop() {
  export PATH=$PATH:/usr/sbin
  if [[ -f $SLURM_CONF ]] && alive slurmctld; then
    scancel --full --quiet --user=root 2>/dev/null || true
    timeout 20 scontrol shutdown >/dev/null 2>&1 || true
  fi
  local d p
  for d in slurmctld slurmd; do
    p=$(pid_of "$d") || continue
    wait_for 10 sh -c "! kill -0 $p" || kill -9 "$p" 2>/dev/null || true
  done
  if p=$(pid_of munged); then
    kill "$p" 2>/dev/null || true
    wait_for 5 sh -c "! kill -0 $p" || kill -9 "$p" 2>/dev/null || true
  fi
  rm -f "$dir"/{slurmctld,slurmd,munged}.pid
}

case $action in
  start) start ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=$SLURM_CONF" ;;
  *) usage >&2; exit 2 ;;
esac
