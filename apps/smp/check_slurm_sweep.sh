#!/bin/sh
# A sweep on a real one-node Slurm cluster (docs/scale-out.md): scripts/slurm/local_cluster.sh
# starts munged, slurmctld and slurmd in DIR, scripts/slurm/submit_sweep.sh submits SWEEP as a
# 4-task job array and its merge, and the merged output must be the unsharded sweep's
# (compare_sweep_outputs.cmake: results.csv and states.dot byte for byte, summary.json but its
# wall-clock fields). Every wait is bounded. Exit 77 (ctest SKIP) only where the daemons cannot
# start: not root, no slurm-wlm or munge, or a cluster that does not come up.
#   check_slurm_sweep.sh SMP SWEEP DIR CMAKE
set -eu
smp=$1 sweep=$2 dir=$3 cmake=$4
here=$(cd "$(dirname "$0")" && pwd)
scripts=$(cd "$here/../../scripts/slurm" && pwd)
rm -rf "$dir"
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

t0=$(date +%s.%N)
set +e
"$scripts/local_cluster.sh" start "$dir/cluster" >"$dir/start.log" 2>&1
rc=$?
set -e
cat "$dir/start.log"
if [ $rc -ne 0 ]; then
  "$scripts/local_cluster.sh" stop "$dir/cluster" >/dev/null 2>&1 || true
  echo "SKIP: the Slurm daemons cannot start on this machine (local_cluster.sh exit $rc, above)"
  exit 77
fi
trap '"$scripts/local_cluster.sh" stop "$dir/cluster"' EXIT
export SLURM_CONF="$dir/cluster/slurm.conf"
t1=$(date +%s.%N)

# The unsharded sweep, with as many jobs as the cluster's node has CPUs.
"$smp" sweep "$sweep" -j 2 --out "$dir/whole" --no-figures --quiet

t2=$(date +%s.%N)
SMP=$smp "$scripts/submit_sweep.sh" "$sweep" "$dir/sharded" 4 | tee "$dir/submit.log"
array=$(sed -n 's/^array \([0-9]*\) .*/\1/p' "$dir/submit.log")
merge=$(sed -n 's/.*, merge \([0-9]*\) into .*/\1/p' "$dir/submit.log")
[ -n "$array" ] && [ -n "$merge" ] || { echo "no job ids from submit_sweep.sh"; exit 1; }
limit=$(($(date +%s) + ${SMP_SLURM_TEST_TIMEOUT:-180}))
while [ -n "$(squeue -h -j "$array,$merge" -o %i 2>/dev/null)" ]; do
  if [ "$(date +%s)" -gt "$limit" ]; then
    echo "the jobs did not end in time:"
    squeue -a
    sinfo -N -l
    exit 1
  fi
  sleep 0.2
done
t3=$(date +%s.%N)

# Every task and the merge ended COMPLETED with exit 0 (no accounting: scontrol keeps ended jobs
# for MinJobAge, 300 s).
states=$({ scontrol -o show job "$array"; scontrol -o show job "$merge"; } |
  sed -n 's/.*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\) .*/\1 \2/p')
echo "$states"
count=$(echo "$states" | grep -c '^COMPLETED 0:0$' || true)
if [ "$count" -ne 5 ]; then
  echo "expected 4 array tasks and the merge COMPLETED with exit 0, got the states above"
  cat "$dir"/sharded/logs/*.out
  exit 1
fi
cat "$dir/sharded/logs/merge.out"
for k in 0 1 2 3; do
  [ -f "$dir/sharded/shards/$k/shard.json" ] || { echo "task $k wrote no shard.json"; exit 1; }
done
"$cmake" -DA="$dir/whole" -DB="$dir/sharded" -P "$here/compare_sweep_outputs.cmake"
t4=$(date +%s.%N)
"$scripts/local_cluster.sh" stop "$dir/cluster"
trap - EXIT
t5=$(date +%s.%N)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" -v e="$t4" -v f="$t5" 'BEGIN {
  printf "timing: cluster up %.1f s, unsharded sweep %.1f s, 4-task array + merge %.1f s (submit to empty queue), compare %.1f s, stop %.1f s, total %.1f s\n", b - a, c - b, d - c, e - d, f - e, f - a }'
