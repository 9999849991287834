# expect: event_without_to.yaml:21:7: error: state 'seek': 'on': 'edge.contact': missing required key 'to'
skill: minimal
parameters:
  speed: 5 mm/s
primitives:
  edge:
    type: guarded_move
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
      edge.contact: {when: true}
    timeout: {after: 5 s, to: failed}
  insert:
    run: [wiggle, mated]
    on:
      mated.goal: done
    timeout: {after: 5 s, to: failed}
  done: {final: success, reason: mated}
  failed: {final: failure, reason: timed out}
initial: seek
