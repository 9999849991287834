#!/bin/sh
# `smp sweep --ursim`: the first 4 trials of sweeps/dconnector_9pin_fast_ur5e.yaml in the cell
# (lockstep) and over UR's protocols in real time (two emulated controllers and drivers at once).
# Over the protocols: 4 trials of the same seeds and drawn values (`smp sweep compare` reads the
# two as runs of the same trials), no false goal, every goal declared with the emulated cell's
# part seated, at least 3 of 4 ending as in the cell (they are not the same run: the controller's
# latency and the two 2 ms clocks' phase), and summary.json naming the robot file. With --traces
# all, each trial's driver trace recorded as it ran (a real-time trial cannot be run again as it
# ran): OUT/trials/<trial>/trace.csv, a row per 2 ms cycle, and its summary.json with the cell's
# ground truth as results.csv has it. Refused before anything runs: a world without a UR arm.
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
"$smp" sweep "$sweep" --trials 4 -j 2 --no-figures --ursim "$robot" --traces all --out "$out/ursim" |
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
# Each trial's trace over the protocols: its header says which trial, a row per cycle of at least
# a second, the driver's columns, and a summary whose ground truth is results.csv's.
for t in 0 1 2 3; do
  d=$out/ursim/trials/00$t
  [ -f "$d/trace.csv" ] && [ -f "$d/summary.json" ] || fail "trial $t: no trace or summary in $d"
  grep -q "^# sweep-trial: $t (seed " "$d/trace.csv" || fail "trial $t: the trace's header does not name it"
  rows=$(grep -vc "^#" "$d/trace.csv")
  [ "$rows" -gt 500 ] || fail "trial $t: $rows rows in its trace"
  head -c 20000 "$d/trace.csv" | grep -v "^#" | head -1 | grep -q ",ur.q1," ||
    fail "trial $t: the trace has no ur.q1 column (the driver's)"
  seated=$(awk -F, -v t=$t 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $1 == t { print $c["seated"] }' "$out/ursim/results.csv")
  [ "$(json_field "$d/summary.json" seated)" = "$([ "$seated" = 1 ] && echo ON || echo OFF)" ] ||
    fail "trial $t: its summary's seated is not results.csv's ($seated)"
done
"$smp" sweep compare "$out/lockstep" "$out/ursim" > "$out/compare.txt" || true
cat "$out/compare.txt"
same=$(grep "^| $out/ursim " "$out/compare.txt" | awk -F'|' '{ gsub(/[ %]/, "", $7); print $7 }')
[ -n "$same" ] || fail "smp sweep compare did not read the two as runs of the same trials"
awk -v s="$same" 'BEGIN { exit !(s >= 75) }' || fail "only $same % of the trials ended as in the cell"

# Refused: a world without a UR arm.
rc=0
"$smp" sweep "$src/sweeps/dconnector_9pin_fast.yaml" --trials 1 --ursim "$robot" --out "$out/no_arm" \
  2> "$out/no_arm.txt" || rc=$?
[ "$rc" = 2 ] && grep -q "has no UR arm (robot: ur5e)" "$out/no_arm.txt" ||
  { cat "$out/no_arm.txt"; fail "a world without a UR arm was not refused (exit $rc)"; }
echo "over the protocols: 4 trials, 0 false goals, $same % as in the cell, their traces; the bad input refused"
