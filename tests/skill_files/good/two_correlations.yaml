# dconnector_scripted.yaml with a second dither, along y, and a second correlation watching it
# with a threshold of its own (watched only: no transition uses it), for the figure tests
# (tests/report/figures_test.cc): each correlation instance gets its own goal figures.
skill: two_correlations
description: >
  Find the long edge of the mating shell with a guarded move along y and keep contact; move up
  the insertion axis until the guarded move reports contact lost (about one connector width of
  travel, leaving the plug above the receptacle); then twist about z and dither along x with a
  downward offset under linear accommodation, until the correlation of the x dither with the
  reference velocity falls below 0.95: the connector has mated.

settings:
  control_period: 1 ms
  bumpless_time: 50 ms

parameters:
  goal_detection: true        # false: the paper's Figure 6 run (the motion goes on after mating)
  approach_speed: 5 mm/s      # guarded move along y toward the shell
  contact_force: 2 N          # opposing force that counts as contact
  connector_width: 8.9 mm     # travel after contact that means contact lost (paper: ~ the width)
  lift_speed: 1 mm/s          # up the insertion axis while keeping contact
  insert_speed: 2 mm/s        # downward offset while dithering
  goal_threshold: 0.95        # correlation below this: constraint acquired
  goal_hold: 2 s              # ... for this long, while the push goes on seating the plug
  sway_threshold: 0.8         # the y dither's correlation: drawn, not acted on

sensing:
  tare:
    window: 0.2 s
  low_pass:
    cutoff: 50 Hz

primitives:
  edge:
    type: guarded_move
    direction: [0, 1, 0]
    frame: task
    speed: $approach_speed
    force_threshold: $contact_force
    debounce: 20 ms
    stick_speed: 4 mm/s
    lost_distance: $connector_width
    max_force: 30 N
    max_distance: 30 mm
  lift:
    type: velocity
    linear: [0, 0, $lift_speed]
    frame: task
  compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [2 mm/s/N, 2 mm/s/N, 0.25 mm/s/N]
      angular: [0, 0, 0]
  twist:
    type: dither
    angular_amplitude: [0, 0, 3 deg/s]
    frequency: 1.3 Hz
    frame: task
  wiggle:
    type: dither
    linear_amplitude: [4 mm/s, 0, 0]
    frequency: 0.7 Hz
    phase: 90 deg
    frame: task
  sway:
    type: dither
    linear_amplitude: [0, 3 mm/s, 0]
    frequency: 0.5 Hz
    phase: 90 deg
    frame: task
  push:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $insert_speed
    force_threshold: 1.5 N
    stick_speed: $insert_speed
    lost_distance: 10 mm
    max_force: 40 N
    max_distance: 20 mm
  mated:
    type: correlation
    command: wiggle
    threshold: $goal_threshold
    hold: $goal_hold
  swayed:
    type: correlation
    command: sway
    threshold: $sway_threshold

states:
  find_edge:
    run: [edge, compliant]
    on:
      edge.contact: lift_clear
      edge.no_contact: no_edge
      edge.over_force: over_force
    timeout: {after: 10 s, to: timed_out}
  lift_clear:
    run: [edge, lift, compliant]
    on:
      edge.contact_lost: insert
      edge.over_force: over_force
    timeout: {after: 10 s, to: timed_out}
  insert:
    run: [twist, wiggle, sway, push, mated, swayed, compliant]
    on:
      mated.goal: {to: mated, when: $goal_detection}
      push.over_force: over_force
    timeout: {after: 20 s, to: timed_out}
  mated:
    final: success
    reason: connector mated (correlation of the x dither below the threshold)
  no_edge:
    final: failure
    reason: no contact with the mating shell within 30 mm along y
  over_force:
    final: failure
    reason: contact force above the guarded move's maximum
  timed_out:
    final: failure
    reason: the state's time limit ran out

initial: find_edge
