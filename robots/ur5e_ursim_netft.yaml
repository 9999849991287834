# robots/ur5e_ursim.yaml with the cell's own F/T sensor: an ATI Net F/T at the flange, read over
# ATI's RDT protocol (UDP) instead of the controller's ft_raw_wrench. `smp ursim WORLD --netft`
# emulates it on the controller's address (docs/hardware-ur.md). For a real sensor set
# netft.host to its address, counts_per_force and counts_per_torque to its calibration (its
# web page's cfgcpf and cfgcpt), and position and rotation to where it sits on the flange.
name: ur5e_ursim_netft
model: ur5e
connection:
  host: 127.0.0.1
tool:
  tcp_position: [0, 0, 134.5 mm]
  tcp_rotation: [180 deg, 0, 0]
  payload_mass: 0.33 kg
  payload_cog: [0, 0, 134.5 mm]
task:
  position: [-600 mm, -140 mm, 0]
  rotation: [0, 0, 180 deg]
limits:
  max_speed: 0.1 m/s
  max_acceleration: 10 m/s^2
link:
  wrench_source: netft
  stale_cycles: 10
netft:
  host: 127.0.0.1
  port: 49152
  counts_per_force: 1000000
  counts_per_torque: 1000000
  # The emulated sensor is mounted with its frame the flange's.
  position: [0, 0, 0]
  rotation: [0, 0, 0]
supervisor:
  max_force: 150 N
  max_torque: 4 N m
  frozen_samples: 8
