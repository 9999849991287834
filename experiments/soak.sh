#!/bin/sh
# The soak (docs/results.md, "Soak"): resident memory of long runs, sampled from
# /proc/PID/status (VmRSS) every EVERY seconds into OUT/<run>_rss.csv (elapsed_s,rss_kib) and
# drawn by gnuplot into OUT/<run>_rss.png, then each run's first and last quarter compared:
#   sweep     a sweep of TRIALS trials (default 10,000) of sweeps/dconnector_9pin_fast.yaml on J
#             threads (default 1);
#   tune      a tune of EVALUATIONS evaluations (default 200) of the tests' tiny tune
#             (tests/tune_files/fast_peg_tune.yaml, 2 training trials each);
#   realtime  `smp run --realtime` of skills/peg_in_hole_fast.yaml for RT_SECONDS of wall-clock time
#             (default 610), started 2.5 mm off the hole's axis with the settle held for an hour:
#             it lands on the face at 0.4 s and presses there until the time limit ends it; then
#             `smp replay` of its trace, which must be identical.
# `ONLY=sweep|tune|realtime` runs one; `NICE=19` runs them niced; `SMP=path` the smp binary;
# OUT defaults to experiments/results/soak. The defaults take about an hour on a free core (the
# sweep 37 min of it; 73 min at nice 19 beside other work). The traces and results.csv are not
# kept in git (OUT/.gitignore); the figures docs/results.md shows are copied to docs/figures/.
# Run from anywhere.
set -eu
cd "$(dirname "$0")/.."
SMP=${SMP:-build/bin/smp}
OUT=${OUT:-experiments/results/soak}
EVERY=${EVERY:-5}
TRIALS=${TRIALS:-10000}
EVALUATIONS=${EVALUATIONS:-200}
RT_SECONDS=${RT_SECONDS:-610}
J=${J:-1}
NICE=${NICE:-0}
mkdir -p "$OUT"

# sample NAME CMD...: runs CMD, writing its RSS every EVERY s to OUT/NAME_rss.csv; its exit code
# is kept in OUT/NAME.rc (a sweep or tune with a failed trial exits 1 and is still a soak).
sample() {
  name=$1
  shift
  csv="$OUT/${name}_rss.csv"
  echo "elapsed_s,rss_kib" >"$csv"
  start=$(date +%s)
  nice -n "$NICE" "$@" >"$OUT/$name.log" 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
    [ -n "$rss" ] && echo "$(($(date +%s) - start)),$rss" >>"$csv"
    sleep "$EVERY"
  done
  rc=0
  wait "$pid" || rc=$?
  echo "$rc" >"$OUT/$name.rc"
  report "$name"
}

# report NAME: the median RSS of the first and last quarter of the samples, and the plot.
report() {
  csv="$OUT/${1}_rss.csv"
  tail -n +2 "$csv" | awk -F, -v name="$1" '
    { t[NR] = $1; r[NR] = $2 }
    function median(a, b,   n, i, j, s, v) {
      n = 0
      for (i = a; i <= b; ++i) s[++n] = r[i]
      for (i = 2; i <= n; ++i) { v = s[i]; for (j = i - 1; j >= 1 && s[j] > v; --j) s[j + 1] = s[j]; s[j + 1] = v }
      return s[int((n + 1) / 2)]
    }
    END {
      if (NR < 8) { printf "%s: %d samples, too few to compare quarters\n", name, NR; exit }
      q = int(NR / 4); first = median(1, q); last = median(NR - q + 1, NR)
      printf "%s: %d samples over %d s; RSS median %d KiB in the first quarter, %d KiB in the last (%+d KiB)\n",
             name, NR, t[NR], first, last, last - first
    }' | tee "$OUT/${1}_rss.txt"
  if command -v gnuplot >/dev/null; then
    gnuplot -e "set terminal pngcairo size 800,400; set output '$OUT/${1}_rss.png';
      set datafile separator ','; set key off; set xlabel 'elapsed (s)';
      set ylabel 'resident memory (MiB)'; set yrange [0:*]; set title '$1: smp RSS';
      plot '$csv' every ::1 using 1:(\$2/1024) with lines lw 2" || true
  fi
}

if [ -z "${ONLY:-}" ] || [ "$ONLY" = sweep ]; then
  sample sweep "$SMP" sweep sweeps/dconnector_9pin_fast.yaml --trials "$TRIALS" -j "$J" \
    --no-figures --quiet --out "$OUT/sweep"
fi
if [ -z "${ONLY:-}" ] || [ "$ONLY" = tune ]; then
  rm -rf "$OUT/tune"
  sample tune "$SMP" tune tests/tune_files/fast_peg_tune.yaml --evaluations "$EVALUATIONS" \
    -j "$J" --no-figures --quiet --out "$OUT/tune"
fi
if [ -z "${ONLY:-}" ] || [ "$ONLY" = realtime ]; then
  sample realtime "$SMP" run skills/peg_in_hole_fast.yaml --world worlds/peg_in_hole.yaml --realtime --max-time "$RT_SECONDS" \
    --seed 1 --set settle_time=3600s --set approach_speed=5mm/s \
    --set start.position_error.x=2.5mm --no-figures --quiet --out "$OUT/realtime"
  # The trace replayed through the skill: identical, or exit 1.
  "$SMP" replay "$OUT/realtime/trace.csv" | tee "$OUT/realtime_replay.txt"
fi
