#!/bin/sh
# `smp run` stopped from outside: after SIGTERM and SIGINT it stops at a cycle boundary, flushes
# the trace and writes summary.json "interrupted (SIG...)"; killed outright (SIGKILL) it leaves a
# trace that reads back whole up to its last flush, but for a last row the kill may have cut
# mid-write (no newline): `smp plot` leaves it out and says so. Every trace: `#` lines, then the
# header starting with `seq`, then rows with as many cells as the header, seq 0, 1, 2, ... with
# no gap, the file ending in a newline (after a kill, once a cut last row is taken off).
# summary.json is read as JSON (json_field.cmake, with CMAKE).
# Usage: check_interrupt.sh SMP SKILL OUT CMAKE
set -eu
smp=$1 skill=$2 out=$3 cmake=$4
json_field() {  # FILE FIELD...: the value, or exit 1
  "$cmake" -DFILE="$1" -DFIELD="$(shift; echo "$*" | tr ' ' ';')" -P "$(dirname "$0")/json_field.cmake"
}
rm -rf "$out"

check_trace() {
  awk -F, '
    /^#/ { if (header) { bad = "a comment line after the header"; exit } comments++; next }
    !header { header = NF; if ($1 != "seq") { bad = "the header does not start with seq"; exit } next }
    NF != header { bad = "line " NR " has " NF " cells, the header " header; exit }
    $1 != rows { bad = "line " NR ": seq " $1 " where " rows " was expected"; exit }
    { rows++ }
    END {
      if (bad) { print FILENAME ": " bad; exit 1 }
      if (comments < 5) { print FILENAME ": no rerun header"; exit 1 }
      if (rows < 10) { print FILENAME ": only " rows " rows"; exit 1 }
      print FILENAME ": " rows " rows, seq 0.." rows - 1 " without a gap"
    }' "$1"
  if [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" != '\n' ]; then
    echo "$1: the last row is cut"
    exit 1
  fi
}

for sig in TERM INT KILL; do
  dir=$out/$sig
  rc=0
  # Without goal detection the skill dithers until the time limit (34 s of the cell's time), in
  # real time, so it is still running when the signal comes (in lockstep the cell ran it in
  # 1.9 s, 18x real time, and finished first). The signal comes once the trace holds 200 rows
  # of the skill's (0.2 s of its cycles, flushed at least every 0.1 s; the tare's rows before
  # them have no time t, and `smp plot` has nothing to draw of them), not after a fixed time: a
  # sanitizer build on a loaded machine took over 2 s to load the cell, and was killed first.
  "$smp" run "$skill" --out "$dir" --no-figures --quiet --max-time 600 --realtime \
    --set goal_detection=false &
  pid=$!
  waited=0
  while :; do
    rows=$(awk -F, '!/^#/ && $1 != "seq" && $2 != "" { n++ } END { print n + 0 }' \
      "$dir/trace.csv" 2>/dev/null) || rows=0
    [ "$rows" -lt 200 ] || break
    kill -0 "$pid" 2>/dev/null || { echo "smp run ended before the signal ($rows skill rows)"; exit 1; }
    waited=$((waited + 1))
    [ "$waited" -le 1200 ] || { kill -KILL "$pid"; echo "no 200 skill rows after 120 s"; exit 1; }
    sleep 0.1
  done
  kill -s "$sig" "$pid"
  wait "$pid" || rc=$?
  echo "SIG$sig after $rows rows of the skill: smp run exited $rc"
  if [ "$sig" = KILL ]; then
    [ ! -e "$dir/summary.json" ] || { echo "killed outright, yet a summary was written"; exit 1; }
    plotted=$("$smp" plot "$dir/trace.csv" --out "$dir/plot" 2>&1) ||
      { echo "smp plot refused the killed run's trace:"; echo "$plotted"; exit 1; }
    if [ "$(tail -c 1 "$dir/trace.csv" | od -An -c | tr -d ' ')" != '\n' ]; then
      echo "$plotted" | grep -q "the last row is cut" ||
        { echo "smp plot did not say the last row is cut:"; echo "$plotted"; exit 1; }
      sed '$d' "$dir/trace.csv" > "$dir/whole.csv"  # the rows before the cut one
      check_trace "$dir/whole.csv"
    else
      check_trace "$dir/trace.csv"
    fi
    continue
  fi
  check_trace "$dir/trace.csv"
  summary=$dir/summary.json
  reason=$(json_field "$summary" reason)
  [ "$reason" = "interrupted (SIG$sig)" ] ||
    { echo "summary.json does not say interrupted (SIG$sig) but '$reason':"; cat "$summary"; exit 1; }
  [ "$(json_field "$summary" result)" = failure ] || { echo "not a failure"; exit 1; }
  rows=$(grep -cv '^#' "$dir/trace.csv")
  records=$(json_field "$summary" trace records)
  dropped=$(json_field "$summary" trace dropped)
  [ "$records" = $((rows - 1)) ] && [ "$dropped" = 0 ] ||
    { echo "summary.json's trace counts ($records, $dropped dropped) do not match the trace's $((rows - 1)) rows"; exit 1; }
done
