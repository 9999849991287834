#!/usr/bin/env bash
# The UR driver's cycle over the socket, for minutes: `smp ursim` (the UR5e cell) and
# `smp run experiments/skills/hover_dither.yaml --robot` against it on loopback. Prints what the
# run measured: cycles, overruns and missed periods of the real-time runner, RTDE packages,
# cycles on a repeated controller state, and state-received-to-command-sent p50 / p99 / p99.9.
# Run it on a quiet machine; the figures are this computer's loopback, not a real network.
#   experiments/ur_cycle_latency.sh [SECONDS]   (default 180)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-180}
out=$(mktemp -d)
trap 'kill -TERM $pid 2>/dev/null || true; rm -rf "$out"' EXIT
host=127.0.0.41
sed "s/^  host: .*/  host: $host/" robots/ur5e_ursim.yaml > "$out/robot.yaml"
build/bin/smp ursim worlds/dconnector_9pin_ur5e.yaml --host $host --running --log "$out/ursim.log" \
  > "$out/ursim.out" 2>&1 &
pid=$!
for _ in $(seq 1 100); do grep -q "a UR5e controller" "$out/ursim.out" && break; sleep 0.1; done
build/bin/smp run experiments/skills/hover_dither.yaml --robot "$out/robot.yaml" \
  --set hover_time="${seconds}s" --max-time $((seconds + 10)) --out "$out/run" --no-figures |
  grep -E "real time|paced by|hover_dither:"
