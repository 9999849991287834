# Tutorial step 3, trap 1 (docs/tutorial.md): step 2 with a goal test, the correlation of the x
# dither with the reference velocity, run from the start of the dither. It falls on the mouth.
# Task frame: z up, the receptacle's long axis along x (worlds/dconnector_9pin.yaml).
skill: tutorial_step3_on_mouth
description: >
  Find the receptacle's long wall with a guarded move along +y and keep touching it while moving
  up until contact is lost (the plug is then over the mouth). Over the mouth, twist about z and
  dither along x while a guarded move pushes down, all under a light accommodation. Once the
  push has gone entry_depth below where it landed (or direct_depth down without landing), the
  plug is in the shell: push harder. The correlation of the x dither with the reference velocity
  runs from the start of the dither; below goal_threshold for goal_hold, the skill declares the
  connector mated.

settings:
  control_period: 1 ms
  bumpless_time: 50 ms        # accommodation switch blend between states

parameters:
  insert_speed: 2 mm/s        # downward offset while dithering
  search_admittance: 1 mm/s/N # z, over the mouth: the 2 mm/s push stalls at 2 N
  seat_admittance: 0.25 mm/s/N # z, in the shell: the push stalls at 8 N
  entry_depth: 1.5 mm         # travel down after landing on the mouth that means "went in"
  direct_depth: 4 mm          # ... or travel down from above the shell
  goal_threshold: 0.95        # correlation below this: constraint acquired
  goal_hold: 1.5 s            # ... for this long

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
    speed: 5 mm/s
    force_threshold: 2 N
    debounce: 20 ms
    stick_speed: 4 mm/s       # keeps pressing on the wall once in contact
    lost_distance: 8.9 mm     # travel after contact that means contact lost (~ the width)
    max_force: 30 N
    max_distance: 30 mm
  lift:
    type: velocity
    linear: [0, 0, 1 mm/s]    # up the insertion axis while the edge move keeps contact
    frame: task
  compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [2 mm/s/N, 2 mm/s/N, 0.25 mm/s/N]
      angular: [0, 0, 0]
  twist:
    type: dither
    angular_amplitude: [0, 0, 9 deg/s]  # peak; 1.1 deg either side at 1.3 Hz
    frequency: 1.3 Hz
    phase: 90 deg
    frame: task
  wiggle:
    type: dither
    linear_amplitude: [9 mm/s, 0, 0]    # peak; 2.0 mm either side at 0.7 Hz
    frequency: 0.7 Hz
    phase: 90 deg
    frame: task
  push:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $insert_speed
    force_threshold: 1 N
    stick_speed: $insert_speed
    lost_distance: $entry_depth
    max_force: 40 N
    max_distance: 20 mm
  search:
    type: accommodation
    frame: task
    matrix:
      linear: [0.5 mm/s/N, 0, $search_admittance]
      angular: [0, 0, 0]
  seat:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $insert_speed
    force_threshold: 1.5 N
    stick_speed: $insert_speed
    lost_distance: 10 mm
    max_force: 40 N
    max_distance: 5 mm
  mated:
    type: correlation
    command: wiggle           # C of the x dither's command with v_ref along x
    threshold: $goal_threshold
    hold: $goal_hold
  seat_compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [2 mm/s/N, 2 mm/s/N, $seat_admittance]
      angular: [0, 0, 1 rad/s/Nm]       # about z: the shell sets the yaw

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
    run: [twist, wiggle, push, search, mated]
    on:
      mated.goal: mated
      push.contact_lost: enter
      push.over_force: over_force
    distance: {beyond: $direct_depth, direction: [0, 0, -1], frame: task, to: enter}
    timeout: {after: 25 s, to: timed_out}
  enter:
    run: [wiggle, seat, seat_compliant, mated]
    on:
      mated.goal: mated
      seat.over_force: over_force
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
