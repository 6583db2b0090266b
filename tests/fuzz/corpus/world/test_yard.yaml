# A small yard for fast tests: two buildings (one L-shaped), a fence with
# gaps in it, a car, a few bushes and a gentle slope.
name: test_yard
bounds: [-25, -25, 25, 25]
start: { x: -15, y: -15, yaw_deg: 0 }
seed: 1
terrain:
  resolution: 0.25
  features:
    - { type: ramp, from: [0, 8], to: [0, 20], rise: 1.5, half_width: 30, edge: 3 }
    - { type: rough, region: [-25, -25, 25, 25], amplitude: 0.03, wavelength: 4, seed: 2 }
buildings:
  - { name: shed, rect: [-8, -6, 2, 2], height: 4 }
  - { name: workshop, footprint: [[8, -14], [18, -14], [18, -2], [13, -2], [13, -8], [8, -8]], height: 5 }
fences:
  - { points: [[-20, 10], [-2, 10]], height: 1.8, see_through: 0.5 }
vegetation:
  - { rect: [-22, 14, -10, 20], density: 0.08, radius: [0.3, 0.8], height: [0.8, 2.0], see_through: 0.4 }
boxes:
  - { kind: car, center: [0, -14], yaw_deg: 90, size: [4.2, 1.8, 1.5] }
