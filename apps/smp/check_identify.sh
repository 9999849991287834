#!/bin/sh
# `smp identify` end to end (docs/identify.md): the identification run (skills/identify_servo.yaml)
# on a robot whose servo is known, then the cell fitted to its trace; checks identify.json
# against what the robot is, within the bounds docs/identify.md states.
#   cell:  the run in the cell of worlds/identify_servo.yaml with a 10 ms servo and 6 ms of
#          latency (the "robot"), fitted with that world as shipped (4 ms, none): 10 ms within
#          2 %, 6 ms within 0.1 ms, the Lord sensor's noise within 10 %.
#   ursim: the run over UR's protocols against `smp ursim worlds/identify_servo_ur5e.yaml` on HOST
#          (its arm's joints at 25 Hz, its e-Series sensor), fitted with the same world: 25 Hz
#          within 5 %, no more than 1 ms of latency beyond the cycle's (the emulator adds none),
#          the cell accounting for 99 % of every axis's motion, the sensor's 1.75 N and
#          0.1 N m of noise within 10 %.
# Usage: check_identify.sh SMP CMAKE ROOT OUT cell|ursim [HOST]
set -eu
smp=$1 cmake=$2 root=$3 out=$4 where=$5 host=${6:-}
. "$(dirname "$0")/ursim_support.sh"
json_field() {  # FILE FIELD...: the value, or exit 1
  "$cmake" -DFILE="$1" -DFIELD="$(shift; echo "$*" | tr ' ' ';')" -P "$(dirname "$0")/json_field.cmake"
}
within() {  # NAME VALUE LOW HIGH: fails unless LOW <= VALUE <= HIGH
  awk -v n="$1" -v v="$2" -v lo="$3" -v hi="$4" 'BEGIN {
    if (v == "" || v + 0 < lo + 0 || v + 0 > hi + 0) { print n " = " v ", not in [" lo ", " hi "]"; exit 1 }
    print n " = " v " in [" lo ", " hi "]" }'
}
rm -rf "$out"
mkdir -p "$out"
skill=$root/skills/identify_servo.yaml
if [ "$where" = cell ]; then
  world=$root/worlds/identify_servo.yaml
  "$smp" run "$skill" --world "$world" --set 'servo.weld_timeconst=10 ms' \
    --set 'servo.dead_time=6 ms' --out "$out/run" --no-figures > "$out/run.out" 2>&1 ||
    { cat "$out/run.out"; echo "the identification run failed"; exit 1; }
else
  world=$root/worlds/identify_servo_ur5e.yaml
  sed "s/^  host: .*/  host: $host/" "$root/robots/ur5e_ursim.yaml" > "$out/robot.yaml"
  "$smp" ursim "$world" --host "$host" --running > "$out/ursim.out" 2>&1 &
  ursim=$!
  trap 'kill -TERM $ursim 2>/dev/null || true' EXIT
  wait_until_serving $ursim "$out/ursim.out"
  rc=0
  "$smp" run "$skill" --robot "$out/robot.yaml" --out "$out/run" --max-time 30 --no-figures \
    > "$out/run.out" 2>&1 || rc=$?
  kill -TERM $ursim
  wait $ursim || true
  trap - EXIT
  [ $rc -eq 0 ] || { cat "$out/run.out"; echo "the identification run over the protocols failed"; exit 1; }
fi
# One replay at a time (-j 1): ctest runs other tests beside this one, some in real time.
"$smp" identify "$out/run/trace.csv" --world "$world" --out "$out" -q -j 1 > "$out/identify.out" 2>&1 ||
  { cat "$out/identify.out"; echo "smp identify failed"; exit 1; }
cat "$out/identify.out"
[ -s "$out/identify.png" ] || { echo "no identify.png"; exit 1; }
j=$out/identify.json
value=$(json_field "$j" servo value)
dead=$(json_field "$j" servo dead_time_s)
fx_noise=$(json_field "$j" sensor noise_std 0)
tx_noise=$(json_field "$j" sensor noise_std 3)
if [ "$where" = cell ]; then
  within servo.weld_timeconst "$value" 0.0098 0.0102
  within servo.dead_time "$dead" 0.0059 0.0061
  within sensor.noise_std.fx "$fx_noise" 0.0225 0.0275   # the Lord preset's 0.025 N
  within sensor.noise_std.tx "$tx_noise" 0.00108 0.00132  # its 1.2e-3 N m
else
  within arm.joint_bandwidth "$value" 23.75 26.25
  within servo.dead_time "$dead" 0 0.001
  for axis in 0 1 2 3 4 5; do
    within "axis $axis vaf_pooled" "$(json_field "$j" servo axes $axis vaf_pooled)" 0.99 1
  done
  within sensor.noise_std.fx "$fx_noise" 1.575 1.925  # the e-Series preset's 1.75 N
  within sensor.noise_std.tx "$tx_noise" 0.09 0.11    # its 0.1 N m
fi
