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
  wedged peg rights it. The goal is the floor: once the tool has gone floor_depth down since the
  landing (a tip that went in untouched: clear_travel with no face, then straight_depth), the
  push holding floor_force for 50 ms stands on it (the push stalls at 9.4 N). The depth counts
  from the landing, not the start: a real cell's start height is not known to the 0.3 mm a
  seated peg is (a slow servo sags 0.45 mm under the tool's weight; issue 35).

settings:
  control_period: 1 ms
  bumpless_time: 50 ms

parameters:
  goal_detection: true          # false: the push goes on standing on the floor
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
  drop_depth: 0.3 mm            # travel down after landing that means the tip is in the chamfer:
                                # past the give of a 10 N/mm grasp from 2 N to the 4.1 N stall (0.21
                                # mm; the tune found 0.2027 mm on 20 N/mm, issue 35)
  insert_speed: 7.056 mm/s      # the push into the hole: stalls at 9.4 N (seat_admittance)
  lateral_admittance: 2 mm/s/N  # x, y, in the hole: the chamfer and the wall centre the peg
  seat_admittance: 0.75 mm/s/N  # z, in the hole
  tilt_admittance: 5 rad/s/Nm   # about x and y, in the hole: a wedged peg is righted
  upright_slack: 1.5 deg        # in the hole: the tilt the admittance may take out, from entry
  floor_depth: 9.4 mm           # the tool's travel down since landing on the face before the floor
                                # may count: on the floor 9.5 mm at least (a landing 0.5 mm down the
                                # chamfer, the push's give on a 40 N/mm grasp); 8.7 mm of the tip
                                # at most with a 10 N/mm grasp's give (issue 35)
  clear_travel: 4 mm            # down from the start (2 mm above the face) without contact: in the hole
  straight_depth: 6 mm          # then this much further before the floor may count (to 9.5-10 mm)
  floor_force: 6 N              # the push's force up the hole's axis, held 50 ms, that stands on the
                                # floor: above the wall's friction in the hole (under 1 N), below the
                                # stall's 9.4 N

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
  below_landing:                # from the landing on the face, through the search and insertion
    type: distance_limit
    limit: $floor_depth
    direction: [0, 0, -1]
    frame: task
  floor:                        # the seat push from floor_depth on: its contact (floor_force held
    type: guarded_move          # 50 ms, which the sensor's noise cannot) stands on the floor
    direction: [0, 0, -1]
    frame: task
    speed: $insert_speed
    force_threshold: $floor_force
    debounce: 50 ms
    stick_speed: $insert_speed
    lost_distance: 20 mm
    max_force: 25 N
    max_distance: 15 mm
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
    run: [down, approach_compliant]
    on:
      down.contact: settle
      down.no_contact: no_face
      down.over_force: over_force
    distance: {beyond: $clear_travel, direction: [0, 0, -1], frame: task, to: straight_in}
    timeout: {after: 5 s, to: timed_out}
  settle:
    run: [down, below_landing, settle_compliant]
    on:
      below_landing.limit: deep
      down.contact_lost: enter
      down.over_force: over_force
    timeout: {after: $settle_time, to: search}
  search:
    run: [down, below_landing, spiral, search_compliant]
    on:
      below_landing.limit: deep
      down.contact_lost: enter
      down.over_force: over_force
      spiral.limit: not_found
    timeout: {after: 30 s, to: timed_out}
  enter:
    run: [below_landing, seat, seat_compliant, upright]
    on:
      below_landing.limit: deep
      seat.over_force: over_force
      seat.no_contact: no_floor
    timeout: {after: 10 s, to: timed_out}
  straight_in:                  # no face within clear_travel: the tip went into the hole untouched
    run: [seat, seat_compliant, upright]
    on:
      seat.over_force: over_force
      seat.no_contact: no_floor
    distance: {beyond: $straight_depth, direction: [0, 0, -1], frame: task, to: deep}
    timeout: {after: 10 s, to: timed_out}
  deep:                         # floor_depth below the face: a stall now stands on the floor
    run: [floor, seat_compliant, upright]
    on:
      floor.contact: {to: seated, when: $goal_detection}
      floor.over_force: over_force
      floor.no_contact: no_floor
    timeout: {after: 10 s, to: timed_out}
  seated:
    final: success
    reason: peg seated (the push stands on the floor floor_depth below the landing)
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
