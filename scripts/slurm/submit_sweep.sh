#!/usr/bin/env bash
# Submits a sweep to Slurm as a job array of TASKS shards and a merge that runs after them
# (scripts/slurm/sweep.sbatch, docs/scale-out.md), and prints the two job ids.
#   scripts/slurm/submit_sweep.sh SWEEP OUT TASKS [smp sweep options...]
# e.g. scripts/slurm/submit_sweep.sh sweeps/dconnector_9pin.yaml runs/de9 16 --trials 50
# Each task gets SMP_SLURM_CPUS CPUs (default 1: -j 1) and writes its log to OUT/logs/; SMP names
# the smp executable (default build/bin/smp); SMP_SBATCH_ARGS adds sbatch options to both jobs
# (a partition, a time limit). The merge's output: OUT/results.csv, OUT/summary.json, ...
set -euo pipefail

if [[ $# -lt 3 || ! $3 =~ ^[1-9][0-9]*$ ]]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
sweep=$1 out=$2 tasks=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mkdir -p "$out/logs"
read -r -a extra <<<"${SMP_SBATCH_ARGS:-}"
array=$(sbatch --parsable "${extra[@]}" --array="0-$((tasks - 1))" \
  --cpus-per-task="${SMP_SLURM_CPUS:-1}" --output="$out/logs/shard-%a.out" \
  "$here/sweep.sbatch" shard "$sweep" "$out" "$@")
array=${array%%;*}  # "id;cluster" on a federation
# afterany: the merge runs whatever the tasks' exit, and names a shard that is missing or
# incomplete itself.
merge=$(sbatch --parsable "${extra[@]}" --dependency="afterany:$array" \
  --output="$out/logs/merge.out" "$here/sweep.sbatch" merge "$out")
merge=${merge%%;*}
echo "array $array ($tasks shards of $sweep), merge $merge into $out"
