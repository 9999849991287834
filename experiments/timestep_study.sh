#!/bin/sh
# The physics timestep's convergence study (docs/results.md, "Which timestep"): each part kind's
# goal sweep and physics-drawn sweep at 0.125, 0.25, 0.5 and 1 ms, on the same seeds, into
# OUT/<sweep>/<timestep>/ (default OUT experiments/results/timestep), then each coarser timestep
# compared with the finest by `smp sweep compare`, its table into OUT/<sweep>/compare.md.
# Each sweep file is the shipped one with `physics.timestep` added as a fixed parameter at its
# end (a parameter appended changes no other parameter's draws), written to OUT/sweeps/.
# About an hour and a half on 2 cores. `J=N` sets the trials run at once, `SMP=path` the smp binary,
# `ONLY=name` runs one sweep of the list. Run from anywhere.
set -eu
cd "$(dirname "$0")/.."
SMP=${SMP:-build/bin/smp}
OUT=${OUT:-experiments/results/timestep}
J=${J:-$(nproc)}
mkdir -p "$OUT/sweeps"

# sweep file (from the repository's root), trials: the affordable share of each
study="sweeps/dconnector_9pin_fast 1000
sweeps/dconnector_9pin_fast_physics 500
sweeps/dconnector_25pin_fast 500
sweeps/dconnector_25pin_fast_physics 500
sweeps/peg_in_hole_fast 200
experiments/physics_peg_in_hole_fast 200
sweeps/rect_peg_fast 200
experiments/physics_rect_peg_fast 200
sweeps/hex_peg_fast 200
experiments/physics_hex_peg_fast 200"

# OUT/sweeps/ is as deep below the root as OUT is: its files reach the skills and worlds by as
# many "../" as OUT has parts, and one more.
up=$(printf '%s/sweeps' "$OUT" | sed 's#[^/][^/]*#..#g')

echo "$study" | while read -r base trials; do
  name=$(basename "$base")
  [ -n "${ONLY:-}" ] && [ "$ONLY" != "$name" ] && continue
  for dt in 0.125 0.25 0.5 1; do
    file="$OUT/sweeps/${name}_dt${dt}.yaml"
    # The base's relative skill and world paths (../x from its folder) from OUT/sweeps/.
    sed -e "s#^\(skill\|world\): \.\./#\1: $up/#" "$base.yaml" >"$file"
    printf '  physics.timestep: %s ms\n' "$dt" >>"$file"
    "$SMP" sweep "$file" -j "$J" --trials "$trials" --no-figures --quiet --out "$OUT/$name/$dt" ||
      true  # (a trial that could not run is in its results.csv)
  done
  "$SMP" sweep compare "$OUT/$name/0.125" "$OUT/$name/0.25" "$OUT/$name/0.5" "$OUT/$name/1" \
    --markdown "$OUT/$name/compare.md" || true
done
