# expect: missing_type.yaml:6:3: error: primitive 'edge': missing required key 'type' (one of 'velocity', 'dither', 'guarded_move', 'sweep', 'correlation', 'accommodation', 'orientation_hold', 'hole_centering', 'spiral_search', 'force_limit', 'torque_limit', 'distance_limit', 'rotation_limit' or 'timeout')
skill: minimal
parameters:
  speed: 5 mm/s
primitives:
  edge:
    direction: [0, 1, 0]
    speed: $speed
  wiggle:
    type: dither
    linear_amplitude: [4 mm/s, 0, 0]
    frequency: 0.7 Hz
  mated:
    type: correlation
    command: wiggle
states:
  seek:
    run: [edge]
    on:
      edge.contact: insert
    timeout: {after: 5 s, to: failed}
  insert:
    run: [wiggle, mated]
    on:
      mated.goal: done
    timeout: {after: 5 s, to: failed}
  done: {final: success, reason: mated}
  failed: {final: failure, reason: timed out}
initial: seek
