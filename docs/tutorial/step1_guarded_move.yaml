# Tutorial step 1 (docs/tutorial.md): the smallest skill that does something in the DE-9 cell.
# Task frame: z up, the receptacle's long axis along x; the plug starts beside the receptacle
# toward -y (worlds/dconnector_9pin.yaml), so the first contact to seek is along +y.
skill: tutorial_step1
description: >
  A guarded move along +y until the plug touches the receptacle's long wall (2 N), then stop.

settings:
  control_period: 1 ms

sensing:
  tare:
    window: 0.2 s             # the force bias at rest, taken before the skill starts

primitives:
  edge:
    type: guarded_move
    direction: [0, 1, 0]      # toward the receptacle, task frame
    frame: task
    speed: 5 mm/s
    force_threshold: 2 N      # opposing force that counts as contact
    max_force: 30 N
    max_distance: 30 mm       # no contact within this: no_contact

states:
  find_edge:
    run: [edge]
    on:
      edge.contact: touched
      edge.no_contact: no_edge
      edge.over_force: over_force
    timeout: {after: 10 s, to: timed_out}
  touched:
    final: success
    reason: the plug touches the receptacle's wall
  no_edge:
    final: failure
    reason: no contact within 30 mm along y
  over_force:
    final: failure
    reason: contact force above the guarded move's maximum
  timed_out:
    final: failure
    reason: the state's time limit ran out

initial: find_edge
