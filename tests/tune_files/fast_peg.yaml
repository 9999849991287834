# A fast skill for the tuner's tests (tests/montecarlo/tune_run_test.cc): a guarded move
# straight down a round hole from on its axis. The tip goes goal_travel (12 mm: 2 mm to the
# face, 10 mm down the hole, untouched) in goal_travel / approach_speed, so the fastest skill in
# a range of speeds up to 100 mm/s is its top (measured: 1.21 s at 10 mm/s, 0.61 s at 20 mm/s,
# 0.41 s at 30 mm/s, 0.135 s at 100 mm/s, each seated, the goal on reaching the floor).
skill: fast_peg
description: >
  Guarded move down the hole's axis at approach_speed; the goal is the tip goal_travel below its
  start, on the floor.

settings:
  control_period: 1 ms
  bumpless_time: 50 ms

parameters:
  approach_speed: 20 mm/s  # down the hole's axis
  press_speed: 1 mm/s      # the push once the tip is on the floor
  goal_travel: 12 mm       # down from the start, 2 mm above the face: the tip on the floor

sensing:
  tare:
    window: 0.1 s
  low_pass:
    cutoff: 50 Hz

primitives:
  down:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $approach_speed
    force_threshold: 3 N
    debounce: 5 ms
    stick_speed: $press_speed
    lost_distance: 20 mm
    max_force: 12 N
    max_distance: 15 mm
  compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [2 mm/s/N, 2 mm/s/N, 0.5 mm/s/N]
      angular: [5 rad/s/Nm, 5 rad/s/Nm, 0]
  depth:
    type: distance_limit
    limit: $goal_travel
    direction: [0, 0, -1]
    frame: task

states:
  down:
    run: [down, depth, compliant]
    on:
      depth.limit: seated
      down.over_force: over_force
      down.no_contact: no_floor
    timeout: {after: 3 s, to: timed_out}
  seated:
    final: success
    reason: the tip goal_travel below its start, on the hole's floor
  over_force:
    final: failure
    reason: the landing on the floor passed max_force
  no_floor:
    final: failure
    reason: 15 mm down without meeting the floor
  timed_out:
    final: failure
    reason: the state's time limit ran out

initial: down
