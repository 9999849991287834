#!/usr/bin/env bash
# A sweep on a Slurm cluster (docs/scale-out.md): each task of a job array runs its shard of the
# trials, a job that depends on the array merges the shards into the unsharded sweep's output.
# scripts/slurm/submit_sweep.sh submits both; by hand:
#   sbatch --array=0-7 scripts/slurm/sweep.sbatch shard SWEEP OUT [smp sweep options...]
#   sbatch --dependency=afterany:<array job id> scripts/slurm/sweep.sbatch merge OUT
# A task runs `smp sweep SWEEP --shard slurm` (its shard from SLURM_ARRAY_TASK_ID, _MIN, _STEP and
# _COUNT) with -j its CPUs into OUT/shards/<task>/; the merge runs `smp sweep merge OUT
# OUT/shards/*`, which refuses a missing, incomplete or foreign shard by name, and writes
# results.csv, summary.json, states.dot and the figures into OUT. SMP names the smp executable
# (default build/bin/smp, relative to the folder sbatch ran in, which is where the jobs start).
#SBATCH --job-name=smp-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail

smp=${SMP:-build/bin/smp}
mode=${1:-}
case $mode in
  shard)
    [[ $# -ge 3 ]] || { echo "sweep.sbatch shard SWEEP OUT [options...]" >&2; exit 2; }
    sweep=$2 out=$3
    shift 3
    if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
      echo "sweep.sbatch shard: not a job array's task: sbatch --array=0-<N-1> $0 shard ..." >&2
      exit 2
    fi
    exec "$smp" sweep "$sweep" --shard slurm -j "${SLURM_CPUS_PER_TASK:-1}" --quiet --no-figures \
      --out "$out/shards/$SLURM_ARRAY_TASK_ID" "$@"
    ;;
  merge)
    [[ $# -eq 2 ]] || { echo "sweep.sbatch merge OUT" >&2; exit 2; }
    out=$2
    shopt -s nullglob
    shards=("$out"/shards/*/)
    if [[ ${#shards[@]} -eq 0 ]]; then
      echo "sweep.sbatch merge: no shard in $out/shards/: did the array run?" >&2
      exit 2
    fi
    exec "$smp" sweep merge "$out" "${shards[@]%/}"
    ;;
  *)
    sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
