# The fast round peg skill (issue 15): skills/peg_in_hole.yaml with the square peg's two hand
# changes (skills/rect_peg.yaml, session 12: the push on the face at 2 mm/s against 1 mm/s/N, and
# an orientation hold in the hole), checked on pilot seeds 99700-99999, then its speeds, spiral
# pitch, settle time and drop depth found by `smp tune tunes/peg_in_hole_fast.yaml` (training
# with the cell's physics drawn per trial, seeds 65000-65049; docs/tuning.md), nothing else
# changed. Same peg, hole, start distribution and task frame as skills/peg_in_hole.yaml (10 mm,
# 0.05 mm clearance, a 0.5 mm x 45 deg chamfer; up to 2.8 mm off the axis and 1 deg tilted; z up
# along the hole's axis).
skill: peg_in_hole_fast
description: >
  Move down to the mating face with a guarded move and keep pressing on it (about 4 N). Settle
  for settle_time with lateral compliance: a tip that landed on the chamfer slides down it into
  the hole. Then spiral about the landing point (search_pitch: passing within 0.3 mm of the
  axis wherever the hole is, well inside the chamfer's 0.5 mm reach) with the lateral motion
  stiff (a compliant spiral is pushed off its centre each time the tilted tip's low edge
  catches the hole's rim) and the tilt held (yielding to the torque of the rim tips the peg
  into the hole). When the tip drops drop_depth below the landing (the guarded move reports
  contact lost: the tip is in the chamfer), the spiral stops and a push down with lateral and
  tilt compliance drives the peg in: the chamfer and the hole's wall centre it, the torque of a
  wedged peg rights it. The goal is sensed by a distance limit: the tip goal_travel below its
  start (2 mm above the face, 10 mm deep) is only reached on the hole's floor, pushed with at
  least the grasp's give (the push stalls at 9.4 N).

settings:
  control_period: 1 ms
  bumpless_time: 50 ms

parameters:
  goal_detection: true          # false: the push goes on after the goal depth
  approach_speed: 2 mm/s        # guarded move down toward the mating face
  contact_force: 2 N            # opposing force that counts as contact
  press_speed: 2.031 mm/s       # the guarded move's push once in contact: drops fast in the chamfer
  search_admittance: 0.5 mm/s/N # z, on the face: the push stalls at 4.1 N
  settle_time: 0.3567 s         # pressed with lateral compliance before the spiral starts
  search_lateral: 0 mm/s/N      # x, y, on the face: none, the spiral alone sets the path
  search_tilt: 0 rad/s/Nm       # about x and y, on the face
  search_pitch: 0.5812 mm       # radial growth per turn of the spiral (the chamfer is 0.5 mm)
  search_speed: 3.916 mm/s      # path speed of the spiral
  search_radius: 3.5 mm         # the spiral gives up here
  drop_depth: 0.2027 mm         # travel down after landing that means the tip is in the chamfer
  insert_speed: 7.056 mm/s      # the push into the hole: stalls at 9.4 N (seat_admittance)
  lateral_admittance: 2 mm/s/N  # x, y, in the hole: the chamfer and the wall centre the peg
  seat_admittance: 0.75 mm/s/N  # z, in the hole
  tilt_admittance: 5 rad/s/Nm   # about x and y, in the hole: a wedged peg is righted
  upright_slack: 1.5 deg        # in the hole: the tilt the admittance may take out, from entry
  goal_travel: 12 mm            # down from the start, 2 mm above the face: the tip on the floor

sensing:
  tare:
    window: 0.2 s
  low_pass:
    cutoff: 50 Hz

primitives:
  down:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $approach_speed
    force_threshold: $contact_force
    debounce: 10 ms             # short: the push overshoots the 2 N by little at landing
    stick_speed: $press_speed
    lost_distance: $drop_depth
    max_force: 30 N
    max_distance: 15 mm         # past the floor: a tip on the axis goes straight in untouched
  approach_compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [0, 0, $search_admittance]
      angular: [0, 0, 0]
  settle_compliant:             # a landing on the chamfer slides down it into the hole
    type: accommodation
    frame: task
    matrix:
      linear: [$lateral_admittance, $lateral_admittance, $search_admittance]
      angular: [0, 0, 0]
  depth:                        # from the start, through the approach, search and insertion
    type: distance_limit
    limit: $goal_travel
    direction: [0, 0, -1]
    frame: task
  spiral:
    type: spiral_search
    pitch: $search_pitch
    speed: $search_speed
    max_radius: $search_radius
    axis_u: [1, 0, 0]
    axis_v: [0, 1, 0]
    frame: task
  search_compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [$search_lateral, $search_lateral, $search_admittance]
      angular: [$search_tilt, $search_tilt, 0]
  seat:
    type: guarded_move
    direction: [0, 0, -1]
    frame: task
    speed: $insert_speed
    force_threshold: 3 N
    debounce: 20 ms
    stick_speed: $insert_speed
    lost_distance: 20 mm
    max_force: 25 N
    max_distance: 15 mm
  seat_compliant:
    type: accommodation
    frame: task
    matrix:
      linear: [$lateral_admittance, $lateral_admittance, $seat_admittance]
      angular: [$tilt_admittance, $tilt_admittance, 0]
  upright:                      # a peg dipped over the rim is not tipped in past upright_slack
    type: orientation_hold
    axes: [1, 1, 0]
    frame: task
    free_angle: $upright_slack
    time_constant: 0.1 s

states:
  approach:
    run: [down, depth, approach_compliant]
    on:
      depth.limit: {to: seated, when: $goal_detection}
      down.contact: settle
      down.no_contact: no_face
      down.over_force: over_force
    timeout: {after: 5 s, to: timed_out}
  settle:
    run: [down, depth, settle_compliant]
    on:
      depth.limit: {to: seated, when: $goal_detection}
      down.contact_lost: enter
      down.over_force: over_force
    timeout: {after: $settle_time, to: search}
  search:
    run: [down, depth, spiral, search_compliant]
    on:
      depth.limit: {to: seated, when: $goal_detection}
      down.contact_lost: enter
      down.over_force: over_force
      spiral.limit: not_found
    timeout: {after: 30 s, to: timed_out}
  enter:
    run: [depth, seat, seat_compliant, upright]
    on:
      depth.limit: {to: seated, when: $goal_detection}
      seat.over_force: over_force
      seat.no_contact: no_floor
    timeout: {after: 10 s, to: timed_out}
  seated:
    final: success
    reason: peg seated (the tip goal_travel below its start, on the hole's floor)
  no_face:
    final: failure
    reason: no contact within 15 mm down
  not_found:
    final: failure
    reason: the spiral reached search_radius without the tip dropping into the hole
  no_floor:
    final: failure
    reason: the push went 15 mm down without meeting the hole's floor
  over_force:
    final: failure
    reason: contact force above the guarded move's maximum
  timed_out:
    final: failure
    reason: the state's time limit ran out

initial: approach
