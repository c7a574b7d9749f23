robot:
  name: one
  sections: [{l_min: 28, l_max: 42, d: 3, dead_length: 6, radius: 4.5}]
motion: planar_yz
interpolation: actuator
safety_margin: 0.5
obstacles:
  - {name: ball, type: sphere, center: [0, -30, 20], radius: 3}
  - {name: cap, type: capsule, a: [0, 30, 0], b: [0, 30, 10], radius: 1}
start: {skp: [[35, 0, 0]]}
goal: {skp: [[35, 0.02, 1.5707963]], tolerance: 2}
