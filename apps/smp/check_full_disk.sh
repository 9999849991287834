#!/bin/sh
# `smp run` on a full disk: on a 1 MB tmpfs the trace fills it part way. The run must exit 3
# (an output could not be written), name the file and "No space left on device", and say how
# many whole rows the trace holds; the trace must read back with whole rows only (smp plot
# reads it), and no empty or cut summary.json may be left. On a 20 MB tmpfs the trace fits and
# the run ends as usual, every file whole. Needs root to mount a tmpfs (CI runs as root):
# elsewhere it is skipped with a message (exit 77, ctest's SKIP_RETURN_CODE).
# Usage: check_full_disk.sh SMP SKILL OUT
set -u
smp=$1 skill=$2 out=$3
mkdir -p "$out"
mnt=$out/tmpfs
mkdir -p "$mnt"
umount "$mnt" 2>/dev/null
if ! mount -t tmpfs -o size=1m tmpfs "$mnt" 2>/dev/null; then
  echo "skipped: cannot mount a tmpfs here (not root?): the full-disk test needs it"
  exit 77
fi
trap 'umount "$mnt" 2>/dev/null' EXIT
fail() { echo "FAILED: $*"; exit 1; }

rc=0
"$smp" run "$skill" --out "$mnt/run" --no-figures --quiet >"$out/stdout" 2>"$out/stderr" || rc=$?
cat "$out/stderr"
[ "$rc" -eq 3 ] || fail "exit $rc on a full disk, expected 3"
grep -q "$mnt/run/trace.csv: cannot write it (No space left on device); the trace holds the first [0-9]* of [0-9]* rows, all whole" "$out/stderr" ||
  fail "the message does not name the trace, the reason and the rows"
[ ! -e "$mnt/run/summary.json" ] || fail "a summary.json was left on the full disk"
ls "$mnt/run" | grep -q '\.tmp\.' && fail "a temporary file was left"
[ "$(tail -c 1 "$mnt/run/trace.csv" | od -An -c | tr -d ' ')" = '\n' ] || fail "the trace's last row is cut"
"$smp" replay "$mnt/run/trace.csv" --out "$out/replay.csv" --quiet >"$out/replay.out" 2>&1
grep -q "cells, the header has" "$out/replay.out" && fail "the trace has a cut row"
echo "full disk: exit 3, $(grep -o 'the first [0-9]* of [0-9]* rows' "$out/stderr")"

umount "$mnt"
mount -t tmpfs -o size=40m tmpfs "$mnt" || fail "cannot mount the 40 MB tmpfs"
rc=0
"$smp" run "$skill" --out "$mnt/run" --no-figures --quiet >"$out/stdout" 2>"$out/stderr" || rc=$?
[ "$rc" -eq 0 ] || { cat "$out/stderr"; fail "exit $rc with room enough, expected 0"; }
[ -s "$mnt/run/summary.json" ] || fail "summary.json is empty"
echo "room enough: exit 0, summary.json $(wc -c <"$mnt/run/summary.json") bytes"
