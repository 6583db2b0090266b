# The lab: a building about 70 m square with fences around most of it, a
# parking lot with cars between the fence and the building (where the robot
# starts), a stretch of fence partly hidden by vegetation, a downslope on the
# east side where the tilted laser sees the ground, a low bench on the north
# side, and grass the robot must not drive on.
name: lab_building
bounds: [-70, -70, 70, 70]
start: { x: -25, y: -38.5, yaw_deg: 0 }
seed: 5
terrain:
  resolution: 0.25
  features:
    - { type: ramp, from: [0, 8], to: [0, 16], rise: -1.2, edge: 2 }   # ~9 deg down going north, across the site
    - { type: rough, region: [-70, -70, 70, 70], amplitude: 0.012, wavelength: 4, seed: 3 }    # a worn parking lot
    - { type: hill, center: [-55, 55], radius: 6, height: 1.5 }
buildings:
  - name: lab
    footprint: [[-35, -35], [35, -35], [35, 35], [6, 35], [6, 30], [-6, 30], [-6, 35], [-35, 35]]
    height: 9
fences:
  # around most of the building, with a gate to the south-west
  - { points: [[-10, -48], [48, -48], [48, 48], [-48, 48], [-48, -22]], height: 2.0, see_through: 0.45 }
  - { points: [[-48, -22], [-48, -48], [-22, -48]], height: 2.0, see_through: 0.45 }
vegetation:
  # bushes in front of and behind the west fence
  - { rect: [-51, -20, -45.5, 22], density: 0.35, radius: [0.4, 1.0], height: [1.0, 2.5], see_through: 0.35 }
  - { rect: [50, -60, 66, -50], density: 0.1, radius: [0.3, 0.8], height: [0.5, 2.0], see_through: 0.4 }
boxes:
  # the parking lot: cars nose to the fence
  - { kind: car, center: [-30, -44.2], yaw_deg: 90, size: [4.4, 1.8, 1.5] }
  - { kind: car, center: [-16, -44.2], yaw_deg: 90, size: [4.4, 1.8, 1.5] }
  - { kind: car, center: [-12.8, -44.2], yaw_deg: 92, size: [4.4, 1.8, 1.5] }
  - { kind: car, center: [2, -44.2], yaw_deg: 88, size: [4.6, 1.9, 1.6] }
  - { kind: car, center: [14, -44.2], yaw_deg: 90, size: [4.4, 1.8, 1.5] }
  - { kind: car, center: [17.2, -44.2], yaw_deg: 90, size: [4.4, 1.8, 1.5] }
  - { kind: car, center: [30, -44.2], yaw_deg: 90, size: [4.8, 2.0, 1.8] }
  - { kind: bench, center: [-15, 40], yaw_deg: 0, size: [2.0, 0.5, 0.45] }   # below the laser, seen by sonar
  - { kind: rock, center: [58, 20], yaw_deg: 0, size: [0.8, 0.6, 0.2] }      # below the sonar too
no_go:
  - { name: grass, rect: [-46.5, 24, -41.5, 34] }
