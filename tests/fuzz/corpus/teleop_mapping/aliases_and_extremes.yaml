calibration:
  x: &axis {centre: -1e300, range: 1e-300, dead_zone: 4e-301}
  y: *axis
  throttle: {min: -1.7976931348623157e308, max: 1.7976931348623157e308}
mounting: {angle_deg: 1.7976931348623157e308, flip_y: true}
axes: {x: 3, y: 0, throttle: -1}
hat_modes: {up_left: position, down_right: independent}
steps: {pull_gain: 0.5}
