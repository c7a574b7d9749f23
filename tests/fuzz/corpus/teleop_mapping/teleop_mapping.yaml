# Joystick mapping for crplan teleop (docs/teleoperation.md §10): a stick with a throttle, as
# recorded in examples/teleop_session.csv. Raw values are SDL's, -32768 … 32767.
axes: {x: 0, y: 1, throttle: 2}
calibration:
  x: {centre: 0, range: 65535, dead_zone: 2000}
  y: {centre: 0, range: 65535, dead_zone: 2000}
  throttle: {min: -32768, max: 32767}
mounting: {angle_deg: 0, flip_y: false}
buttons: {base_up: 0, base_down: 1, grow: 2, shrink: 3, mode: 4}
hat_modes: {up: coupled, right: independent, down: position}
mode: coupled
steps: {delta: 0.0005, delta_kappa: 0.0001, delta_phi: 0.001, length: 0.02, pull_gain: 0.02}
