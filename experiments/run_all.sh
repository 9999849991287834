#!/bin/sh
# Every measurement of docs/results.md, into OUT (default runs/experiments/): the paper's Figures
# 5 and 6 (section 5.2), its "approximately twenty" insertions, the robustness claims of section
# 6.1 and the 500-trial goal sweeps (about 30 minutes on 2 cores); then issue 14's parts: every
# D-sub shell by one skill file, the round and square pegs, the user's own part from MJCF and the
# physics-varied sweeps (about 1.5 hours more; PARTS=0 skips them); then issue 15's fast DE-9 and
# DB-25. `J=N` sets the trials run at once (default: every core), `SMP=path` the smp binary. Run
# from anywhere.
set -eu
cd "$(dirname "$0")/.."
SMP=${SMP:-build/bin/smp}
OUT=${OUT:-runs/experiments}
J=${J:-$(nproc)}

# Figure 5: one DE-9 insertion with its trace and figures. Figure 6: the same with the goal
# transition off, to see what the motion does once the plug is seated.
"$SMP" run skills/dconnector_9pin.yaml --seed 1 --out "$OUT/fig5" || true
"$SMP" run skills/dconnector_9pin.yaml --seed 1 --set goal_detection=false --out "$OUT/fig6" || true

for sweep in experiments/twenty_insertions_9pin experiments/twenty_insertions_25pin \
             experiments/robustness_perpendicular experiments/robustness_axis \
             experiments/robustness_bias sweeps/dconnector_9pin sweeps/dconnector_25pin; do
  "$SMP" sweep "$sweep.yaml" -j "$J" --out "$OUT/$(basename "$sweep")"
done

if [ "${PARTS:-1}" != 0 ]; then
  for sweep in sweeps/dsub_E sweeps/dsub_A sweeps/dsub_B sweeps/dsub_C sweeps/dsub_D \
               sweeps/peg_in_hole sweeps/rect_peg \
               sweeps/hex_peg experiments/physics_dsub_E experiments/physics_dsub_A \
               experiments/physics_dsub_B experiments/physics_dsub_C \
               experiments/physics_dsub_D experiments/physics_peg_in_hole \
               experiments/physics_rect_peg sweeps/rect_peg_fast \
               experiments/physics_rect_peg_fast sweeps/peg_in_hole_fast \
               experiments/physics_peg_in_hole_fast sweeps/hex_peg_fast \
               experiments/physics_hex_peg_fast; do
    "$SMP" sweep "$sweep.yaml" -j "$J" --out "$OUT/$(basename "$sweep")"
  done
fi

# Issue 15's fast DE-9 and DB-25 skills: their 1000 held-out trials each, the same with the
# cell's physics drawn per trial (and the DB-25's on the DA-15, the fast D-sub skill's on the
# DC-37 and DD-50), the section 6.1 grids (a few minutes each), the two where a real arm's cell
# differs (issue 35: a slow servo with a latency, a fixture out of true, another grasp and sensor;
# for every fast skill), and the trials per minute
# of the old and the new skills side by side.
for sweep in sweeps/dconnector_9pin_fast sweeps/dconnector_9pin_fast_physics \
             sweeps/dconnector_25pin_fast sweeps/dconnector_25pin_fast_physics \
             sweeps/dsub_A_fast sweeps/dsub_A_fast_physics \
             sweeps/dsub_C_fast sweeps/dsub_C_fast_physics \
             sweeps/dsub_D_fast sweeps/dsub_D_fast_physics \
             sweeps/dsub_D_fast_tuned sweeps/dsub_D_fast_tuned_physics \
             experiments/robustness_perpendicular_fast experiments/robustness_axis_fast \
             experiments/robustness_bias_fast \
             experiments/real_arm_dconnector_9pin_fast experiments/real_arm_dconnector_25pin_fast \
             experiments/real_arm_dsub_C_fast experiments/real_arm_dsub_D_fast \
             experiments/real_arm_peg_in_hole_fast experiments/real_arm_rect_peg_fast \
             experiments/real_arm_hex_peg_fast; do
  "$SMP" sweep "$sweep.yaml" -j "$J" --out "$OUT/$(basename "$sweep")"
done
for skill in 9pin 25pin; do
  for speed in "" _fast; do
    "$SMP" sweep "sweeps/dconnector_$skill$speed.yaml" -j "$J" --trials 100 --no-figures \
      --out "$OUT/throughput_$skill$speed"
  done
done
