#!/bin/sh
# A skill run on the emulated UR5e over UR's protocols, as on a real arm: `smp ursim WORLD` on a
# loopback address of its own, `smp run SKILL --robot ROBOT` (the robot file with that address)
# against it, then SIGTERM to the emulator. Checks the run's exit status and result, the trace
# (whole rows, seq without a gap, the controller's ur.* columns; replayed offline bit for bit)
# and the cell's ground truth the emulator writes at its end (seated or not), or the fault the
# run must end with.
# Usage: check_ursim_run.sh SMP CMAKE WORLD SKILL ROBOT HOST OUT EXPECT [URSIM ARG...] [-- RUN ARG...]
#   EXPECT: "seated" (exit 0, success, truth seated) or a fault's name (exit 1, the summary's
#   fault.channel or fault.kind that name, the part not driven on after it; with a fault injected by
#   `smp ursim --fault`, the arm halted soon after it, as the emulator saw it).
set -eu
smp=$1 cmake=$2 world=$3 skill=$4 robot=$5 host=$6 out=$7 expect=$8
shift 8
ursim_args="" run_args=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do ursim_args="$ursim_args $1"; shift; done
[ $# -gt 0 ] && shift
run_args="$*"
. "$(dirname "$0")/ursim_support.sh"
json_field() {  # FILE FIELD...: the value, or exit 1
  "$cmake" -DFILE="$1" -DFIELD="$(shift; echo "$*" | tr ' ' ';')" -P "$(dirname "$0")/json_field.cmake"
}
rm -rf "$out"
mkdir -p "$out"
sed "s/^  host: .*/  host: $host/" "$robot" > "$out/robot.yaml"

# shellcheck disable=SC2086
"$smp" ursim "$world" --host "$host" --running --log "$out/ursim.log" --truth "$out/truth.json" \
  $ursim_args > "$out/ursim.out" 2>&1 &
ursim=$!
trap 'kill -TERM $ursim 2>/dev/null || true' EXIT
wait_until_serving $ursim "$out/ursim.out"
rc=0
# shellcheck disable=SC2086
"$smp" run "$skill" --robot "$out/robot.yaml" --out "$out/run" --max-time 30 --no-figures \
  $run_args > "$out/run.out" 2>&1 || rc=$?
kill -TERM $ursim
wait $ursim || { cat "$out/ursim.out"; echo "smp ursim did not exit cleanly"; exit 1; }
trap - EXIT
grep -v '^\[' "$out/run.out" || true
tail -n 1 "$out/ursim.out"

awk -F, '
  /^#/ { next }
  !header { header = NF; for (i = 1; i <= NF; i++) if ($i == "ur.q1") q1 = i; next }
  NF != header { print "line " NR " has " NF " cells"; bad = 1; exit }
  $1 != rows { print "line " NR ": seq " $1 " where " rows " was expected"; bad = 1; exit }
  { rows++ }
  END { if (bad) exit 1; if (!q1) { print "no ur.q1 column"; exit 1 }
        if (rows < 50) { print "only " rows " rows"; exit 1 } }' "$out/run/trace.csv"

# Offline, the run replays bit for bit from its trace (its robot's faults included).
"$smp" replay "$out/run/trace.csv" --out "$out/replay.csv" > "$out/replay.out" 2>&1 ||
  { cat "$out/replay.out"; echo "the run does not replay"; exit 1; }
grep -q '^identical:' "$out/replay.out" || { cat "$out/replay.out"; echo "the replay differs"; exit 1; }

result=$(json_field "$out/run/summary.json" result)
seated=$(json_field "$out/truth.json" seated)
if [ "$expect" = seated ]; then
  [ $rc -eq 0 ] || { echo "smp run exited $rc"; exit 1; }
  [ "$result" = success ] || { echo "result $result"; exit 1; }
  [ "$seated" = ON ] || { echo "the emulator's cell says the part is not seated"; exit 1; }
  # A fault ridden through: it was injected while the skill ran.
  if json_field "$out/truth.json" faults 0 kind > /dev/null 2>&1; then
    [ "$(json_field "$out/truth.json" faults 0 injected)" = ON ] ||
      { echo "the run ended before $(json_field "$out/truth.json" faults 0 kind) was injected"; exit 1; }
  fi
else
  [ $rc -eq 1 ] || { echo "smp run exited $rc, expected 1 for the fault"; exit 1; }
  channel=$(json_field "$out/run/summary.json" fault channel)
  kind=$(json_field "$out/run/summary.json" fault kind)
  [ "$channel" = "$expect" ] || [ "$kind" = "$expect" ] ||
    { echo "fault $kind on $channel, expected $expect"; exit 1; }
  [ "$seated" = OFF ] || { echo "seated, though the run should have stopped"; exit 1; }
  # A fault the emulator injected: from its side, 50 ms after it every command slowed (the
  # stale limit of 10 cycles is 20 ms; then the halt's ramp at limits.halt_deceleration or the
  # script's stop), and the TCP was at rest 150 ms after it.
  if json_field "$out/truth.json" faults 0 kind > /dev/null 2>&1; then
    kind=$(json_field "$out/truth.json" faults 0 kind)
    commanded=$(json_field "$out/truth.json" faults 0 commanded_after_s)
    unbraked=$(json_field "$out/truth.json" faults 0 unbraked_after_s)
    moving=$(json_field "$out/truth.json" faults 0 moving_after_s)
    [ "$(json_field "$out/truth.json" faults 0 injected)" = ON ] ||
      { echo "the run ended before $kind was injected"; exit 1; }
    echo "after $kind: motion commanded for $commanded s (not slowing for $unbraked s), the TCP moving for $moving s"
    # HALT_BOUNDS="UNBRAKED MOVING" (s) for a fault whose clock starts later than its injection.
    set -- ${HALT_BOUNDS:-0.05 0.15}
    awk -v c="$unbraked" -v m="$moving" -v bc="$1" -v bm="$2" 'BEGIN { exit !(c <= bc && m <= bm) }' ||
      { echo "not halted in time (bounds $1 s, $2 s)"; exit 1; }
  fi
fi
echo "ok: $expect"
