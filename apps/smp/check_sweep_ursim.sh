#!/bin/sh
# `smp sweep --ursim`: the first 4 trials of sweeps/dconnector_9pin_fast_ur5e.yaml in the cell
# (lockstep) and over UR's protocols in real time (two emulated controllers and drivers at once).
# Over the protocols: 4 trials of the same seeds and drawn values (`smp sweep compare` reads the
# two as runs of the same trials), no false goal, every goal declared with the emulated cell's
# part seated, at least 3 of 4 ending as in the cell (they are not the same run: the controller's
# latency and the two 2 ms clocks' phase), and summary.json naming the robot file. Refused before
# anything runs: a world without a UR arm, and --traces (a lockstep rerun of a real-time trial).
# Usage: check_sweep_ursim.sh SMP CMAKE SOURCE OUT
set -eu
smp=$1 cmake=$2 src=$3 out=$4
json_field() {  # FILE FIELD...: the value, or exit 1
  "$cmake" -DFILE="$1" -DFIELD="$(shift; echo "$*" | tr ' ' ';')" -P "$(dirname "$0")/json_field.cmake"
}
fail() { echo "$*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
sweep=$src/sweeps/dconnector_9pin_fast_ur5e.yaml
robot=$src/robots/ur5e_ursim.yaml

"$smp" sweep "$sweep" --trials 4 -j 2 --no-figures --quiet --out "$out/lockstep"
"$smp" sweep "$sweep" --trials 4 -j 2 --no-figures --ursim "$robot" --out "$out/ursim" |
  tee "$out/ursim.txt"
grep -q "each trial in real time over UR's protocols: an emulated controller on 127.0.0.60-61" \
  "$out/ursim.txt" || fail "the sweep did not say it ran over the protocols on 127.0.0.60-61"
s=$out/ursim/summary.json
[ "$(json_field "$s" ursim_robot)" = "$robot" ] || fail "summary.json does not name the robot file"
[ "$(json_field "$s" trials)" = 4 ] || fail "not 4 trials"
[ "$(json_field "$s" errors)" = 0 ] || fail "a trial could not run: see $out/ursim/results.csv"
[ "$(json_field "$s" goal_detection false_positives)" = 0 ] || fail "a false goal over the protocols"
[ "$(json_field "$out/lockstep/summary.json" ursim_robot)" = "" ] ||
  fail "the lockstep sweep's summary names a robot file"
# Every trial has the cell's ground truth: seated 0 or 1, and a goal only where it is 1.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["seated"] != "0" && $c["seated"] != "1" { print "trial " $1 ": no ground truth"; bad = 1 }
  $c["result"] == "success" && $c["seated"] != "1" { print "trial " $1 ": goal, not seated"; bad = 1 }
  END { exit bad }' "$out/ursim/results.csv"
"$smp" sweep compare "$out/lockstep" "$out/ursim" > "$out/compare.txt" || true
cat "$out/compare.txt"
same=$(grep "^| $out/ursim " "$out/compare.txt" | awk -F'|' '{ gsub(/[ %]/, "", $7); print $7 }')
[ -n "$same" ] || fail "smp sweep compare did not read the two as runs of the same trials"
awk -v s="$same" 'BEGIN { exit !(s >= 75) }' || fail "only $same % of the trials ended as in the cell"

# Refused: a world without a UR arm, and --traces.
rc=0
"$smp" sweep "$src/sweeps/dconnector_9pin_fast.yaml" --trials 1 --ursim "$robot" --out "$out/no_arm" \
  2> "$out/no_arm.txt" || rc=$?
[ "$rc" = 2 ] && grep -q "has no UR arm (robot: ur5e)" "$out/no_arm.txt" ||
  { cat "$out/no_arm.txt"; fail "a world without a UR arm was not refused (exit $rc)"; }
rc=0
"$smp" sweep "$sweep" --trials 1 --ursim "$robot" --traces failed --out "$out/traces" \
  2> "$out/traces.txt" || rc=$?
[ "$rc" = 2 ] && grep -q "traces runs trials again in lockstep" "$out/traces.txt" ||
  { cat "$out/traces.txt"; fail "--traces with --ursim was not refused (exit $rc)"; }
echo "over the protocols: 4 trials, 0 false goals, $same % as in the cell; the bad inputs refused"
