# The servo identification run of `smp identify` (docs/identify.md): what the robot does with a
# commanded velocity, axis by axis, in free air. First the tool holds still for still_time (the
# force/torque sensor's noise, bias and sample rate are read from these rows); then along x, y
# and z (10 mm/s) and about x, y and z (0.1 rad/s), tool frame: a step from rest, a step to the
# opposite velocity, a step back to rest, and a chirp of two sine dithers of the same peak
# velocity, 5 Hz (two periods) and 20 Hz (four), each starting and ending at rest; last, a rest.
# Every axis ends where it began, and no motion goes further than 1.5 mm or 15 mrad (0.9 deg)
# from there. Start it in free air with 5 mm clear all around the part (worlds/identify_servo.yaml:
# the DE-9 plug 10 mm above its receptacle). 7.45 s.
skill: identify_servo
description: >
  Hold still for still_time, then excite each axis of the tool frame in turn with velocity steps
  and a chirp of sine dithers, touching nothing: the trace's commanded and measured twists are
  what `smp identify` fits the cell's servo to, and the still rows what it reads the sensor from.

settings:
  insertion: false   # it moves the tool and inserts nothing: no goal for ground truth to judge

parameters:
  still_time: 1 s    # at rest: the sensor's noise and bias
  step_time: 0.15 s  # each step's velocity held this long (the servo settles in 5 time constants)

primitives:
  still:
    type: velocity
  x_up:
    type: velocity
    linear: [10 mm/s, 0, 0]
  x_down:
    type: velocity
    linear: [-10 mm/s, 0, 0]
  x_5hz:
    type: dither
    linear_amplitude: [10 mm/s, 0, 0]
    frequency: 5 Hz
  x_20hz:
    type: dither
    linear_amplitude: [10 mm/s, 0, 0]
    frequency: 20 Hz
  y_up:
    type: velocity
    linear: [0, 10 mm/s, 0]
  y_down:
    type: velocity
    linear: [0, -10 mm/s, 0]
  y_5hz:
    type: dither
    linear_amplitude: [0, 10 mm/s, 0]
    frequency: 5 Hz
  y_20hz:
    type: dither
    linear_amplitude: [0, 10 mm/s, 0]
    frequency: 20 Hz
  z_up:
    type: velocity
    linear: [0, 0, 10 mm/s]
  z_down:
    type: velocity
    linear: [0, 0, -10 mm/s]
  z_5hz:
    type: dither
    linear_amplitude: [0, 0, 10 mm/s]
    frequency: 5 Hz
  z_20hz:
    type: dither
    linear_amplitude: [0, 0, 10 mm/s]
    frequency: 20 Hz
  rx_up:
    type: velocity
    angular: [0.1 rad/s, 0, 0]
  rx_down:
    type: velocity
    angular: [-0.1 rad/s, 0, 0]
  rx_5hz:
    type: dither
    angular_amplitude: [0.1 rad/s, 0, 0]
    frequency: 5 Hz
  rx_20hz:
    type: dither
    angular_amplitude: [0.1 rad/s, 0, 0]
    frequency: 20 Hz
  ry_up:
    type: velocity
    angular: [0, 0.1 rad/s, 0]
  ry_down:
    type: velocity
    angular: [0, -0.1 rad/s, 0]
  ry_5hz:
    type: dither
    angular_amplitude: [0, 0.1 rad/s, 0]
    frequency: 5 Hz
  ry_20hz:
    type: dither
    angular_amplitude: [0, 0.1 rad/s, 0]
    frequency: 20 Hz
  rz_up:
    type: velocity
    angular: [0, 0, 0.1 rad/s]
  rz_down:
    type: velocity
    angular: [0, 0, -0.1 rad/s]
  rz_5hz:
    type: dither
    angular_amplitude: [0, 0, 0.1 rad/s]
    frequency: 5 Hz
  rz_20hz:
    type: dither
    angular_amplitude: [0, 0, 0.1 rad/s]
    frequency: 20 Hz

states:
  still:
    run: [still]
    timeout: {after: $still_time, to: x_up}
  x_up:
    run: [x_up]
    timeout: {after: $step_time, to: x_down}
  x_down:
    run: [x_down]
    timeout: {after: $step_time, to: x_hold}
  x_hold:
    run: [still]
    timeout: {after: $step_time, to: x_5hz}
  x_5hz:
    run: [x_5hz]
    timeout: {after: 0.4 s, to: x_20hz}
  x_20hz:
    run: [x_20hz]
    timeout: {after: 0.2 s, to: y_up}
  y_up:
    run: [y_up]
    timeout: {after: $step_time, to: y_down}
  y_down:
    run: [y_down]
    timeout: {after: $step_time, to: y_hold}
  y_hold:
    run: [still]
    timeout: {after: $step_time, to: y_5hz}
  y_5hz:
    run: [y_5hz]
    timeout: {after: 0.4 s, to: y_20hz}
  y_20hz:
    run: [y_20hz]
    timeout: {after: 0.2 s, to: z_up}
  z_up:
    run: [z_up]
    timeout: {after: $step_time, to: z_down}
  z_down:
    run: [z_down]
    timeout: {after: $step_time, to: z_hold}
  z_hold:
    run: [still]
    timeout: {after: $step_time, to: z_5hz}
  z_5hz:
    run: [z_5hz]
    timeout: {after: 0.4 s, to: z_20hz}
  z_20hz:
    run: [z_20hz]
    timeout: {after: 0.2 s, to: rx_up}
  rx_up:
    run: [rx_up]
    timeout: {after: $step_time, to: rx_down}
  rx_down:
    run: [rx_down]
    timeout: {after: $step_time, to: rx_hold}
  rx_hold:
    run: [still]
    timeout: {after: $step_time, to: rx_5hz}
  rx_5hz:
    run: [rx_5hz]
    timeout: {after: 0.4 s, to: rx_20hz}
  rx_20hz:
    run: [rx_20hz]
    timeout: {after: 0.2 s, to: ry_up}
  ry_up:
    run: [ry_up]
    timeout: {after: $step_time, to: ry_down}
  ry_down:
    run: [ry_down]
    timeout: {after: $step_time, to: ry_hold}
  ry_hold:
    run: [still]
    timeout: {after: $step_time, to: ry_5hz}
  ry_5hz:
    run: [ry_5hz]
    timeout: {after: 0.4 s, to: ry_20hz}
  ry_20hz:
    run: [ry_20hz]
    timeout: {after: 0.2 s, to: rz_up}
  rz_up:
    run: [rz_up]
    timeout: {after: $step_time, to: rz_down}
  rz_down:
    run: [rz_down]
    timeout: {after: $step_time, to: rz_hold}
  rz_hold:
    run: [still]
    timeout: {after: $step_time, to: rz_5hz}
  rz_5hz:
    run: [rz_5hz]
    timeout: {after: 0.4 s, to: rz_20hz}
  rz_20hz:
    run: [rz_20hz]
    timeout: {after: 0.2 s, to: rest}
  rest:
    run: [still]
    timeout: {after: $step_time, to: done}
  done:
    final: success
    reason: every axis excited

initial: still
