# DE-9 (9-pin, shell size E) D-connector insertion, fast: the paper's strategy of
# skills/dconnector_9pin.yaml (Morrow & Khosla 1995, section 3.2, Fig. 2), rewritten by hand for
# speed and for a cell whose physics is not the simulation's defaults (issue 15): the same edge
# search, lift, dithered push and correlation goal, with a seat push past the datasheet's mating
# force and the correlation started only once that push stands on the floor; then polished by
# `smp tune tunes/dconnector_9pin_fast.yaml`. Its cell: worlds/dconnector_9pin_fast.yaml (a
# firmer grip). docs/results.md, "Fast skills".
# Task frame: z up, the receptacle's long axis along x; the plug starts beside the receptacle
# (biased toward -y) with its tip below the top of the receptacle's shell.
skill: dconnector_9pin_fast
description: >
  Find the long edge of the mating shell with a guarded move along y and keep contact; move up the
  insertion axis until the guarded move reports contact lost (connector_width of travel along y
  after contact, leaving the plug above the receptacle's centre); then twist about z and dither
  along x (the search wiggle) with a downward offset (a guarded move) under linear accommodation.
  Once the push has gone entry_depth below where it landed on the mouth (or direct_depth down
  without landing), the plug is in the shell: the twist stops, the tilt and yaw comply, and a
  stiff push (seat_speed through seat_admittance, stalling past the pins' friction) drives it home
  under a faster x dither (the wiggle). Once the push's force passes floor_force, which the pins'
  and walls' friction cannot give, the plug is on the floor (if it has gone floor_travel down in
  the shell; sooner, it is on the shell's face or caught at its mouth, and the skill ends
  blocked): the correlation of the wiggle with the reference velocity, computed from then on,
  falls below 0.95 as the shell holds the plug in x, and after goal_hold the skill declares the
  connector mated, unless a torque about x above jam_torque, or a turn of the tool by jam_tilt off
  the insertion axis since the plug went in, says the plug is jammed tilted in the shell. What the
  slow skill spends its 17 s on, and this one not: the lift at 1 mm/s over 4 mm (here 6.9 mm/s, and
  41 mm/s along y); 4 s of light pushing through the shell's first 1.5 mm against the x dither
  (here entry_depth 0.87 mm, then the seat push at 18 mm/s); a dither of 0.7 Hz whose correlation
  needs a period to fall (here 3.5 Hz) and a 1.5 s goal hold (here 0.11 s).

settings:
  control_period: 1 ms
  bumpless_time: 10 ms        # (50 ms before issue 34: on an arm the compliant y's term, blended
                              # out after the edge search over 50 ms, carried the e-Series
                              # sensor's noise 0.1-0.3 mm past the receptacle's centre)

parameters:
  goal_detection: true        # false: the paper's Figure 6 run (the motion goes on after mating)
  approach_speed: 15 mm/s     # guarded move along y toward the shell (set by hand after the
                              # tune, which did not search it: 10 mm/s took a median 0.29 s)
  contact_force: 2 N          # opposing force that counts as contact
  edge_debounce: 10 ms        # ... held this long: 5 ms fired on the UR e-Series sensor's noise
                              # (1.75 N a sample, 0.7 N after the 50 Hz low-pass) before the plug
                              # reached the wall in a run in ten; a higher force counts the edge
                              # search's width from further into a soft grasp
  connector_width: 8.65 mm    # travel along y from where the plug's face lies flat on the wall to
                              # where the tool comes to rest (lost_at_rest, align_arm): over the
                              # receptacle's centre whatever the servo's lag and the plug's yaw
                              # (issue 35; set on seed 1 with the fixture turned 0 and +-1.5 deg:
                              # the tip 0.00, +0.05 and -0.05 mm off the centre; 8.72 mm counted
                              # from where the end met the wall, 8.342 mm before that to where
                              # the tool was, and a 13 ms servo's lag carried it 0.7 mm past)
  edge_arm: 8 mm              # from the tool's axis to the end of the plug's face on the wall (the
                              # DE-9's D is 16.3 mm wide): a plug turned t on the wall met it by
                              # that end edge_arm sin t short of where its face lies flat
  edge_yaw_admittance: 1 rad/s/Nm  # about z, on the wall: the wall's torque on a plug that meets
                              # it by one end turns the tool until the plug lies along it (issue
                              # 35: a fixture turned 1 deg and a start yaw error the other way,
                              # 1.6-1.8 deg in all, were past the twist's 1.1 and 1.7 deg reach)
  lift_speed: 6.865 mm/s      # up the insertion axis while keeping contact
  edge_stick_speed: 40.57 mm/s  # along y in contact and once over the wall, until contact_lost
  insert_speed: 6.553 mm/s    # downward offset while dithering over the mouth
  seat_speed: 17.8 mm/s       # downward offset in the shell
  twist_rate: 9 deg/s         # peak; 1.1 deg either side of the start yaw at 1.3 Hz
  twist_frequency: 1.3 Hz
  search_wiggle_rate: 21 mm/s # peak; 2.23 mm either side of the start x at 1.5 Hz over the mouth:
                              # the x start error's 3 sigma (1.24 mm missed 7 of 1000 starts)
  search_wiggle_frequency: 1.5 Hz  # (at 3 Hz it crosses a 0.1 mm clearance too fast to drop in)
  wiggle_rate: 41.37 mm/s     # peak; 1.87 mm either side at 3.5 Hz, in the shell: the goal's
  wiggle_frequency: 3.521 Hz  # dither
  search_admittance: 1 mm/s/N # z, over the mouth: the 6.6 mm/s push stalls at 6.6 N
  search_x: 0.5 mm/s/N        # x, over the mouth
  search_y: 0 mm/s/N          # y, over the mouth: none, the edge search has set y (a flank the
                              # x dither catches pushes y at tan 10 deg of its 15 N: 2.6 N)
  seat_x_admittance: 4 mm/s/N # x, in the shell: the goal's correlation is the phase of v_ref
                              # against the x dither, cos^-1(0.95 / (pi^2/8)) = 40 deg at the
                              # threshold; held in x through the grasp, v_ref leads by about
                              # atan(a k / w): a soft grasp (10-15 kN/m) behind a slow servo gave
                              # 40 deg at 2 mm/s/N and never crossed (issue 35), twice a gives
                              # about 60
  seat_admittance: 0.27 mm/s/N  # z, in the shell: the 17.8 mm/s push stalls at 66 N, past the
                              # datasheet's 30 N mating force of a 9-way (Harting: 3.3 N a contact)
  seat_max_force: 110 N       # the seat push's guarded limit (the world's grip holds 120 N)
  seat_tilt_admittance: 1 rad/s/Nm  # about x and y, in the shell: the walls' torque turns the
                              # tool until the plug's axis is the cavity's (a 3 deg start tilt
                              # otherwise ends 5.9 mm deep and 3 deg off the axis)
  seat_yaw_admittance: 1 rad/s/Nm  # about z, in the shell: the grasp's torsion unloads
  landing_force: 3 N          # the push's force on the mouth that counts as landing (1 N before
                              # issue 35: held 20 ms, it fired on the UR e-Series sensor's noise
                              # 2 mm above the mouth, and entry_depth then counted from there)
  entry_depth: 0.8726 mm      # travel down after landing on the mouth that means "went in"
                              # (0.5 mm is taken by a dip into the mouth's chamfer and the grasp's
                              # give under the 6.6 N push: the hard push then tilts the plug there)
  direct_depth: 4 mm          # ... or travel down from above the shell (1.7 mm above the mouth)
  search_time: 3 s            # in the light search before it widens (3.9 twist, 4.5 wiggle periods)
  wide_twist_rate: 14 deg/s   # peak; 1.7 deg either side, once the light search has not gone in
  wide_wiggle_rate: 30 mm/s   # peak; 3.2 mm either side at 1.5 Hz
  floor_force: 46 N           # the push's force past which the plug is on the floor: above the
                              # pins' friction and the walls' (moving: at most 37 N), below the
                              # push's stall; the correlation starts only then
  floor_travel: 4.5 mm        # the tool's travel down in the shell before the floor may count: on
                              # the UR5e a push that landed on the shell's face read as entering
                              # and passed floor_force there after 3.0 mm (the grasp's give at
                              # 46 N, 2.3 mm at its 20 kN/m), where a plug in the shell goes
                              # 7.2-7.4 mm (5 mm of its own and the give)
  goal_threshold: 0.95        # correlation below this: constraint acquired
  goal_hold: 0.1087 s         # ... for this long (while the seat push goes on)
  jam_torque: 0.3 N m         # about x, in seating: a plug jammed tilted in the shell (a seated
                              # one, pushed at 49 N with the tilt admittance: at most 0.16 N m)
  jam_tilt: 4 deg             # the tool's turn off the insertion axis since the plug went in (as
                              # skills/dconnector_25pin_fast.yaml): a plug that enters by one end
                              # turns the tool with it under the seat push (issue 35: 6.7 deg at
                              # the floor, the plug 8 deg, a soft grasp's give taking floor_travel;
                              # no seated plug of 400 pilot and 1500 held-out trials fired it)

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
      angular: [0, 0, $edge_yaw_admittance]
  search:
    type: accommodation
    frame: task
    matrix:
      linear: [$search_x, $search_y, $search_admittance]
      angular: [0, 0, 0]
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
    run: [twist, search_wiggle, push, search, watch]
    on:
      push.contact_lost: enter
      push.over_force: over_force
    distance: {beyond: $direct_depth, direction: [0, 0, -1], frame: task, to: enter}
    timeout: {after: $search_time, to: insert_wide}
  insert_wide:                # watch stops here: it reads search_wiggle
    run: [wide_twist, wide_wiggle, push, search]
    on:
      push.contact_lost: enter
      push.over_force: over_force
    distance: {beyond: $direct_depth, direction: [0, 0, -1], frame: task, to: enter}
    timeout: {after: 15 s, to: timed_out}
  enter:                      # in the shell: the floor counts only floor_travel down
    run: [wiggle, seat, seat_compliant, floor, tilted]
    on:
      seat.over_force: over_force
      floor.limit: blocked
      tilted.limit: jammed
    distance: {beyond: $floor_travel, direction: [0, 0, -1], frame: task, to: in_shell}
    timeout: {after: 15 s, to: timed_out}
  in_shell:                   # the same push, its instances running on
    run: [wiggle, seat, seat_compliant, floor, tilted]
    on:
      seat.over_force: over_force
      floor.limit: seating
      tilted.limit: jammed
    timeout: {after: 15 s, to: timed_out}
  seating:
    run: [wiggle, seat, mated, seat_compliant, jam_plus, jam_minus, tilted]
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
