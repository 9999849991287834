# The cycle over the socket for minutes (experiments/ur_cycle_latency.sh): the tool dithers in
# free air above the receptacle, 2 mm/s peak along x, 1 Hz, touching nothing, until its time is up
# (a success: the run's point is its timing, not a task).
skill: hover_dither
settings:
  insertion: false  # a motion, not a task: no goal to judge
parameters:
  hover_time: 180 s
primitives:
  wiggle:
    type: dither
    linear_amplitude: [2 mm/s, 0, 0]
    frequency: 1 Hz
states:
  hover:
    run: [wiggle]
    timeout: {after: $hover_time, to: done}
  done: {final: success, reason: the hover's time is up}
initial: hover
