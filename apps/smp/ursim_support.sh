# Sourced by the checks that run a skill against `smp ursim` (check_ursim_run.sh,
# check_identify.sh). wait_until_serving PID OUTPUT: returns once the emulator (process PID,
# printing into OUTPUT) says it serves, within 10 s; exits 1 with its output if it ended first.
wait_until_serving() {
  for _ in $(seq 1 100); do
    grep -q "smp ursim: a UR5e controller" "$2" 2>/dev/null && return 0
    kill -0 "$1" 2>/dev/null || { cat "$2"; echo "smp ursim did not start"; exit 1; }
    sleep 0.1
  done
}
