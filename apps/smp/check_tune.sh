#!/bin/sh
# `smp tune` from the command line on the tiny tune of tests/tune_files/fast_peg_tune.yaml: a
# whole run (exit 0, a progress line per generation, the held-out check, every output, a
# best.yaml that validates); the same tune stopped by SIGINT after its first generation (exit
# 130, the resume command printed) and resumed (exit 0, the same tune.csv and best.yaml as the
# whole run); an infeasible constraint (exit 1, said so); a best that meets the constraint on its
# training trials and fails the held-out check (exit 1, said so, held_out.csv written); a bad
# tune file (exit 2 at its key).
# Usage: check_tune.sh SMP TUNE OUT
set -eu
smp=$1 tune=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
fail() { echo "check_tune: $*"; exit 1; }

rc=0
"$smp" tune "$tune" -j 2 --out "$out/whole" >"$out/whole.txt" 2>&1 || rc=$?
cat "$out/whole.txt"
[ "$rc" = 0 ] || fail "the whole run exited $rc"
grep -q '^generation 2: 11/11 evaluations, best median' "$out/whole.txt" || fail "no progress line"
grep -q '^  held-out: 4/4 succeeded' "$out/whole.txt" || fail "no held-out line"
for f in tune.csv checkpoint.json best.yaml held_out.csv summary.json convergence.png; do
  [ -s "$out/whole/$f" ] || fail "no $f"
done
[ "$(wc -l <"$out/whole/tune.csv")" = 12 ] || fail "tune.csv has not a header and 11 rows"
"$smp" validate "$out/whole/best.yaml" || fail "best.yaml does not validate"

# Stopped with SIGINT once the checkpoint says generation 1, then resumed.
"$smp" tune "$tune" -j 2 --out "$out/stopped" >"$out/stopped.txt" 2>&1 &
pid=$!
i=0
until grep -q '"generation": 1' "$out/stopped/checkpoint.json" 2>/dev/null; do
  i=$((i + 1))
  [ "$i" -lt 1200 ] || { kill "$pid"; fail "no checkpoint of generation 1 after 120 s"; }
  sleep 0.1
done
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
cat "$out/stopped.txt"
[ "$rc" = 130 ] || fail "stopped by SIGINT, it exited $rc, not 130"
grep -q "to go on: smp tune $tune --resume $out/stopped" "$out/stopped.txt" ||
  fail "it does not say how to resume"
[ ! -e "$out/stopped/best.yaml" ] || fail "a stopped tune wrote best.yaml"
rc=0
"$smp" tune "$tune" -j 1 --resume "$out/stopped" >"$out/resumed.txt" 2>&1 || rc=$?
cat "$out/resumed.txt"
[ "$rc" = 0 ] || fail "the resumed run exited $rc"
grep -q 'from --resume' "$out/resumed.txt" || fail "the resumed run used none of the checkpoint"
cmp "$out/whole/tune.csv" "$out/stopped/tune.csv" || fail "resumed tune.csv differs from the whole run's"
cmp "$out/whole/best.yaml" "$out/stopped/best.yaml" || fail "resumed best.yaml differs"

# Infeasible: nothing seats within 0.1 s (12 mm at 100 mm/s takes 0.135 s).
dir=$(cd "$(dirname "$tune")" && pwd)
# variant SED-ARGS...: the tune with its skill and world by absolute path and SED-ARGS applied.
variant() {
  sed -e "s|^skill: .*|skill: $dir/fast_peg.yaml|" -e "s|^world: .*|world: $dir/fast_peg_world.yaml|" \
    "$@" "$tune"
}
variant -e 's|max_time: 3 s|max_time: 0.1 s|' >"$out/infeasible.yaml"
rc=0
"$smp" tune "$out/infeasible.yaml" -j 2 --out "$out/infeasible" --no-figures >"$out/infeasible.txt" 2>&1 || rc=$?
cat "$out/infeasible.txt"
[ "$rc" = 1 ] || fail "an infeasible tune exited $rc, not 1"
grep -q 'INFEASIBLE' "$out/infeasible.txt" || fail "the best is not said to be infeasible"
grep -q 'error: infeasible: no candidate met the constraint' "$out/infeasible.txt" || fail "no infeasible error"

# Feasible on its training trials by luck, not on the held-out ones: a start error of up to 1 mm,
# which the skill (no search) seats only within about 0.14 mm of the axis; the training seeds
# 102-103 are two that do (0.14, 0.04 mm at the skill's own 20 mm/s), the held-out ones need not.
variant -e 's|^  seed: 100|  seed: 102|' -e 's|uniform: \[-0.02 mm, 0.02 mm\]|uniform: [-1 mm, 1 mm]|' \
  -e 's|held_out: {trials: 4, seed: 5000}|held_out: {trials: 8, seed: 5000}|' \
  -e 's|budget: {evaluations: 11}|budget: {evaluations: 6}|' >"$out/lucky.yaml"
grep -q 'uniform: \[-1 mm, 1 mm\]' "$out/lucky.yaml" || fail "lucky.yaml: the start error was not widened"
rc=0
"$smp" tune "$out/lucky.yaml" -j 2 --out "$out/lucky" --no-figures >"$out/lucky.txt" 2>&1 || rc=$?
cat "$out/lucky.txt"
[ "$rc" = 1 ] || fail "a tune whose held-out check failed exited $rc, not 1"
grep -q 'best (generation [0-9], .*): feasible$' "$out/lucky.txt" || fail "the training score is not feasible"
grep -q 'error: the held-out check failed: [0-7]/8 succeeded' "$out/lucky.txt" || fail "no held-out failure"
grep -q 'warning: .*held_out: the 8 trials cannot show success >= 1' "$out/lucky.txt" || fail "no too-few-trials warning"
[ "$(wc -l <"$out/lucky/held_out.csv")" = 9 ] || fail "held_out.csv has not a header and 8 rows"
head -1 "$out/lucky/held_out.csv" | grep -q '^trial,seed,start.position_error.x,approach_speed,result,' ||
  fail "held_out.csv's header is not a sweep's"

# A bad tune file: refused at its key before anything runs.
sed -e 's|^  approach_speed:|  approach_sped:|' "$out/infeasible.yaml" >"$out/bad.yaml"
rc=0
"$smp" tune "$out/bad.yaml" --out "$out/bad" >"$out/bad.txt" 2>&1 || rc=$?
cat "$out/bad.txt"
[ "$rc" = 2 ] || fail "a bad tune file exited $rc, not 2"
grep -q "bad.yaml:9:3: error: search 'approach_sped': .* has no parameter 'approach_sped'; did you mean 'approach_speed'?" \
  "$out/bad.txt" || fail "the bad name is not reported at its key"
[ ! -e "$out/bad" ] || fail "a refused tune made its output folder"
echo "check_tune: all good"
