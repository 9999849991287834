#!/bin/sh
# `smp render` and where its video goes: an --out that looks like an ffmpeg option or URL
# ("-y", "file:e.mp4") is a file of that name; a render stopped by SIGTERM or SIGINT leaves no
# video, no .mp4.part and no .ffmpeg.log, and exits 1 saying it was interrupted.
# Usage: check_render_interrupt.sh SMP SKILL OUT
set -eu
smp=$1 skill=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
"$smp" run "$skill" --max-time 3 --out "$out/run" --no-figures --quiet >/dev/null || true
[ -f "$out/run/trace.csv" ] || { echo "no trace to render"; exit 1; }

# Names ffmpeg would take as an option or a URL are files here.
(cd "$out" && "$smp" render run/trace.csv --out=-y --fps 5 --size 160x120 --quiet)
(cd "$out" && "$smp" render run/trace.csv --out file:e.mp4 --fps 5 --size 160x120 --quiet)
for f in "$out/-y" "$out/file:e.mp4"; do
  [ -s "$f" ] || { echo "no video written as $f"; ls -la "$out"; exit 1; }
done
echo "--out=-y and --out file:e.mp4 are files of those names"

for sig in TERM INT; do
  rm -f "$out/v.mp4" "$out/v.mp4.part" "$out/v.mp4.ffmpeg.log"
  "$smp" render "$out/run/trace.csv" --out "$out/v.mp4" --fps 60 --quiet >"$out/$sig.log" 2>&1 &
  pid=$!
  i=0
  while [ ! -e "$out/v.mp4.part" ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
  sleep 0.3
  kill -"$sig" $pid
  rc=0
  wait $pid || rc=$?
  if [ $rc -ne 1 ] || ! grep -q "interrupted at frame" "$out/$sig.log"; then
    echo "SIG$sig: exit $rc, expected 1 saying it was interrupted:"; cat "$out/$sig.log"; exit 1
  fi
  for f in v.mp4 v.mp4.part v.mp4.ffmpeg.log; do
    [ ! -e "$out/$f" ] || { echo "SIG$sig left $f"; exit 1; }
  done
  echo "SIG$sig: $(cat "$out/$sig.log")"
done
