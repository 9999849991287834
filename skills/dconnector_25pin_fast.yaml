# DB-25 (25-pin, shell size B) D-connector insertion, fast (issue 15): the fast DE-9 skill's
# strategy (skills/dconnector_9pin_fast.yaml; the paper's, section 3.2, Fig. 2, rewritten for speed
# and for a cell whose physics is not the simulation's defaults) with what the slow DB-25 skill
# (skills/dconnector_25pin.yaml) adds for the longer shell: the tilt about the tip complies while
# searching, so that the plug's face settles flat on the mouth; and a bound on that tilt (upright).
# The slow skill's widened search also pushes firmer; this one's does not (its 18 N push on a plug
# 3 mm off in x at the wide dither's end took the entry depth in the grasp's give, and the seat push
# then jammed the plug 10 deg tilted: 4 false goals in the tune's 500 held-out trials; a plug
# caught so is now told by the tool's turn, jam_tilt, added after the tune). The seat
# push stalls past the datasheet's 83 N mating force of a 25-way (Harting's D-sub catalogue,
# 3.3 N a contact), in the firmer grip of worlds/dconnector_25pin_fast.yaml; polished by `smp tune
# tunes/dconnector_25pin_fast.yaml`. docs/results.md, "Fast skills".
# Task frame: z up, the receptacle's long axis along x; the plug starts beside the receptacle
# (biased toward -y) with its tip below the top of the receptacle's shell.
skill: dconnector_25pin_fast
description: >
  Find the long edge of the mating shell with a guarded move along y and keep contact; move up the
  insertion axis until the guarded move reports contact lost (connector_width of travel along y
  after contact, leaving the plug above the receptacle's centre); then twist about z and dither
  along x (the search wiggle) with a downward offset (a guarded move) under linear accommodation,
  the tilt about the tip complying (tilt_x_admittance, tilt_y_admittance) within upright_slack of
  where the search began. If the light search has not gone in after search_time, it widens. Once
  the push has gone entry_depth below where it landed on the mouth (or direct_depth down without
  landing), the plug is in the shell: the twist stops and a stiff push (seat_speed through
  seat_admittance, stalling past the pins' friction) drives it home under a faster x dither (the
  wiggle). Once the push's force passes floor_force, which the pins' and walls' friction cannot
  give, the plug is on the floor (if it has gone floor_travel down in the shell; sooner, it is on
  the shell's face or caught at its mouth, and the skill ends blocked): the correlation of the
  wiggle with the reference velocity falls below 0.95 as the shell holds the plug in x, and after
  goal_hold the skill declares the connector mated, unless a torque about x above jam_torque, or a
  turn of the tool by jam_tilt off the insertion axis since the plug went in, says the plug is
  jammed tilted in the shell.

settings:
  control_period: 1 ms
  bumpless_time: 50 ms

parameters:
  goal_detection: true        # false: the paper's Figure 6 run (the motion goes on after mating)
  approach_speed: 10 mm/s     # guarded move along y toward the shell
  contact_force: 4 N          # opposing force that counts as contact (2 N before issue 34: it
                              # fired on the UR e-Series sensor's noise, 1.75 N a sample, before
                              # the plug reached the wall in a run in ten; the compliant y push on
                              # the wall stalls at 5 N)
  edge_debounce: 5 ms         # ... held this long (20 ms at 10 mm/s is 0.2 mm into the wall)
  connector_width: 8.60 mm    # travel along y from where the plug's face lies flat on the wall to
                              # where the tool comes to rest (lost_at_rest, align_arm): over the
                              # receptacle's centre whatever the servo's lag and the plug's yaw
                              # (issue 35; set on seed 1 with the fixture turned 0 and +-1.5 deg:
                              # the tip -0.05, +0.07 and -0.04 mm off the centre; 8.414 mm before,
                              # counted to where the tool was)
  edge_arm: 19 mm             # from the tool's axis to the end of the plug's face on the wall (the
                              # DB-25's D is 38.3 mm wide): a plug turned t on the wall met it by
                              # that end edge_arm sin t short of where its face lies flat
  edge_yaw_admittance: 1 rad/s/Nm  # about z, on the wall: the plug turns to lie along it (as the
                              # DE-9 skill's, issue 35: a fixture turned 1 deg)
  lift_speed: 8.576 mm/s      # up the insertion axis while keeping contact
  edge_stick_speed: 47.87 mm/s  # along y in contact and once over the wall, until contact_lost
  insert_speed: 8.916 mm/s    # downward offset while dithering over the mouth
  seat_speed: 15.33 mm/s      # downward offset in the shell
  twist_rate: 9 deg/s         # peak; 1.1 deg either side of the start yaw at 1.3 Hz
  twist_frequency: 1.3 Hz
  search_wiggle_rate: 21 mm/s # peak; 2.23 mm either side of the start x at 1.5 Hz over the mouth:
                              # the x start error's 3 sigma (the DE-9's 1.24 mm missed 7 in 1000)
  search_wiggle_frequency: 1.5 Hz  # (at 3 Hz it crosses a 0.1 mm clearance too fast to drop in)
  wiggle_rate: 23.54 mm/s     # peak; 1.11 mm either side at 3.4 Hz, in the shell: the goal's
  wiggle_frequency: 3.361 Hz  # dither
  search_admittance: 1 mm/s/N # z, over the mouth: the 8.9 mm/s push stalls at 8.9 N
  search_x: 0.5 mm/s/N        # x, over the mouth
  search_y: 0 mm/s/N          # y, over the mouth: none, the edge search has set y (a flank the
                              # x dither catches pushes y at tan 10 deg of its 15 N: 2.6 N)
  seat_x_admittance: 4 mm/s/N # x, in the shell: twice the phase margin of the goal's correlation
                              # on a soft grasp behind a slow servo (as the DE-9 skill's, issue 35)
  seat_admittance: 0.125 mm/s/N  # z, in the shell: the 15.3 mm/s push stalls at 123 N, past the
                              # datasheet's 83 N mating force of a 25-way (3.3 N a contact)
  seat_max_force: 170 N       # the seat push's guarded limit (the world's grip holds 200 N)
  tilt_x_admittance: 1 rad/s/Nm  # about x and y over the mouth: the plug's face settles flat
  tilt_y_admittance: 0.3 rad/s/Nm  # (as skills/dconnector_25pin.yaml)
  seat_tilt_admittance: 1 rad/s/Nm  # about x and y, in the shell: the walls' torque turns the
                              # tool until the plug's axis is the cavity's (a 3 deg start tilt
                              # otherwise ends 5.9 mm deep and 3 deg off the axis)
  seat_yaw_admittance: 1 rad/s/Nm  # about z, in the shell: the grasp's torsion unloads
  landing_force: 3 N          # the push's force on the mouth that counts as landing (1 N before
                              # issue 35: it fired on the UR e-Series sensor's noise above the
                              # mouth; the push stalls there at 8.9 N)
  entry_depth: 2 mm           # travel down after landing on the mouth that means "went in" (at
                              # 1 mm a plug caught 2.5 mm off in x by one end on the mouth went on
                              # to the seat push, which jammed it; the tune's 1.477 mm until issue
                              # 34: over UR's protocols, at the controller's 2 ms, a plug 0.3-1.2 mm
                              # off the centre in x dipped that far: 3 jams in 200, seeds 186000)
  direct_depth: 4 mm          # ... or travel down from above the shell (1.7 mm above the mouth)
  search_time: 3 s            # in the light search before it widens (3.9 twist, 4.5 wiggle periods)
  wide_twist_rate: 14 deg/s   # peak; 1.7 deg either side, once the light search has not gone in
  wide_wiggle_rate: 30 mm/s   # peak; 3.2 mm either side at 1.5 Hz
  floor_force: 105 N          # the push's force past which the plug is on the floor: above the
                              # pins' friction and the walls' (moving: at most 89 N), below the
                              # push's stall; the correlation starts only then
  floor_travel: 6 mm          # the tool's travel down in the shell before the floor may count
                              # (6.5 mm with the 1.477 mm entry_depth: the same depth); a
                              # plug on the shell's face passes floor_force after about 5 mm (the
                              # grasp's give at 105 N, 5.25 mm at its 20 kN/m), one in the shell
                              # after 9.5-9.7 mm (4.5 mm of its own and the give; these from the
                              # 1.477 mm entry, the 2 mm one 0.5 mm deeper)
  upright_slack: 1.5 deg      # the tilt the search and the seat push may take out
  goal_threshold: 0.95        # correlation below this: constraint acquired
  goal_hold: 0.1874 s         # ... for this long (while the seat push goes on)
  jam_torque: 0.3 N m         # about x, in seating: a plug jammed tilted in the shell (a seated
                              # one, pushed at 130 N: at most 0.012 N m in 60 pilot trials)
  jam_tilt: 4 deg             # the tool's turn off the insertion axis since the plug went in:
                              # a plug caught by one end turns the tool with it under the seat push
                              # (pilot seeds 96000-96999: 5.9 and 6.6 deg in two jams the goal
                              # had called mated; at most 3.0 deg in 998 that seated)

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
    debounce: $edge_debounce
    stick_speed: $edge_stick_speed
    lost_distance: $connector_width
    lost_at_rest: true          # to where the tool will stop, not where it is (the servo's lag)
    align_arm: $edge_arm        # ... from where the plug's face lies flat on the wall, not from
    align_axis: [0, 0, 1]       # where its end met it (the yaw complies on the wall)
    max_force: 40 N             # the stick push stalls at 24 N on the wall (30 N before issue 35:
                                # behind a servo's 3-8 ms latency the push overshot to 30.4-31.8 N)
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
      angular: [0, 0, $edge_yaw_admittance]
  search:
    type: accommodation
    frame: task
    matrix:
      linear: [$search_x, $search_y, $search_admittance]
      angular: [$tilt_x_admittance, $tilt_y_admittance, 0]
  seat_compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [$seat_x_admittance, 2 mm/s/N, $seat_admittance]
      angular: [$seat_tilt_admittance, $seat_tilt_admittance, $seat_yaw_admittance]
  twist:
    type: dither
    angular_amplitude: [0, 0, $twist_rate]
    frequency: $twist_frequency
    phase: 90 deg             # the yaw swings either side of where it starts, not to one side
    frame: task
  wide_twist:                 # swings about where the twist was when it stopped
    type: dither
    angular_amplitude: [0, 0, $wide_twist_rate]
    frequency: $twist_frequency
    phase: 90 deg
    frame: task
  wide_wiggle:                # ... and about where the search wiggle was
    type: dither
    linear_amplitude: [$wide_wiggle_rate, 0, 0]
    frequency: $search_wiggle_frequency
    phase: 90 deg
    frame: task
  search_wiggle:              # over the mouth: finds x
    type: dither
    linear_amplitude: [$search_wiggle_rate, 0, 0]
    frequency: $search_wiggle_frequency
    phase: 90 deg
    frame: task
  wiggle:                     # in the shell: the goal test's dither
    type: dither
    linear_amplitude: [$wiggle_rate, 0, 0]
    frequency: $wiggle_frequency
    phase: 90 deg
    frame: task
  push:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $insert_speed
    force_threshold: $landing_force
    stick_speed: $insert_speed
    lost_distance: $entry_depth
    max_force: 40 N
    max_distance: 20 mm
  seat:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $seat_speed
    force_threshold: 1.5 N
    stick_speed: $seat_speed
    lost_distance: 20 mm       # after contact, then it stops: past the plug's travel and the grasp's give
    max_force: $seat_max_force
    max_distance: 15 mm
  upright:                    # bounds the tilt the admittances allow: within upright_slack of
    type: orientation_hold    # the tool's orientation where the search began, free
    axes: [1, 1, 0]
    free_angle: $upright_slack
    time_constant: 0.3 s
    frame: task
  floor:                      # the push's force up the insertion axis (the environment's, on
    type: force_limit         # the tool): the plug is on the floor
    limit: $floor_force
    direction: [0, 0, 1]
    frame: task
  mated:
    type: correlation
    command: wiggle
    threshold: $goal_threshold
    hold: $goal_hold
  # A plug jammed tilted about x in the shell holds x as a seated one does, so the correlation
  # cannot tell them apart; the push on it leaves a torque about x that a seated plug's does not
  # (measured with the 49 N push and no tilt admittance: 0.17-0.35 N m 3 deg off the axis, up
  # to 0.2 N m seated; with the tilt admittance no start of the section 6.1 grid jammed).
  jam_plus:
    type: torque_limit
    limit: $jam_torque
    direction: [1, 0, 0]
    frame: task
  jam_minus:
    type: torque_limit
    limit: $jam_torque
    direction: [-1, 0, 0]
    frame: task
  # A plug caught by one end of the mouth and pushed tilts about y, the tool with it through the
  # tilt admittance (past upright's bound, which a steady torque outpulls): trial 616 of
  # sweeps/dconnector_25pin_fast.yaml's seeds 76000 on ended 3 mm deep, the tool turned 5.5 deg and
  # the plug 9.6 deg, and the correlation called it mated.
  tilted:
    type: rotation_limit
    limit: $jam_tilt
    axes: [1, 1, 0]
    frame: task
  # The correlation of the search wiggle over the mouth, watched only (no transition uses it):
  # the paper's Fig. 5b, pi^2/8 while the x dither moves freely above the receptacle.
  watch:
    type: correlation
    command: search_wiggle
    threshold: $goal_threshold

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
    run: [twist, search_wiggle, push, search, watch, upright]
    on:
      push.contact_lost: enter
      push.over_force: over_force
    distance: {beyond: $direct_depth, direction: [0, 0, -1], frame: task, to: enter}
    timeout: {after: $search_time, to: insert_wide}
  insert_wide:                # watch stops here: it reads search_wiggle
    run: [wide_twist, wide_wiggle, push, search, upright]
    on:
      push.contact_lost: enter
      push.over_force: over_force
    distance: {beyond: $direct_depth, direction: [0, 0, -1], frame: task, to: enter}
    timeout: {after: 15 s, to: timed_out}
  enter:                      # in the shell: the floor counts only floor_travel down
    run: [wiggle, seat, seat_compliant, floor, upright, tilted]
    on:
      seat.over_force: over_force
      floor.limit: blocked
      tilted.limit: jammed
    distance: {beyond: $floor_travel, direction: [0, 0, -1], frame: task, to: in_shell}
    timeout: {after: 15 s, to: timed_out}
  in_shell:                   # the same push, its instances running on
    run: [wiggle, seat, seat_compliant, floor, upright, tilted]
    on:
      seat.over_force: over_force
      floor.limit: seating
      tilted.limit: jammed
    timeout: {after: 15 s, to: timed_out}
  seating:
    run: [wiggle, seat, mated, seat_compliant, jam_plus, jam_minus, upright, tilted]
    on:
      mated.goal: {to: mated, when: $goal_detection}
      jam_plus.limit: jammed
      jam_minus.limit: jammed
      tilted.limit: jammed
      seat.over_force: over_force
    timeout: {after: 20 s, to: timed_out}
  mated:
    final: success
    reason: connector mated (correlation of the x dither below the threshold)
  jammed:
    final: failure
    reason: the plug is jammed tilted in the shell (torque about x above jam_torque while seating, or the tool turned jam_tilt off the axis since the plug went in)
  blocked:
    final: failure
    reason: the seat push passed floor_force before the plug went floor_travel down in the shell (on the shell's face or caught at its mouth)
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
