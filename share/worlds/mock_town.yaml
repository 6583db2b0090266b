# A mock town like the paper's urban training site: about 200 m x 200 m, 18
# buildings along several streets, unpaved ground with ruts and holes,
# vehicles and debris in the streets, a bus that parks and then leaves, and
# very rough ground behind the buildings (north), where the robot starts:
# a slope of 9-10 degrees across the driving direction, then a berm with
# 30-degree faces. The rough ground stays low enough that the laser plane
# still cuts the building walls (it sees over roofs from a 6 m plateau).
name: mock_town
bounds: [-100, -100, 100, 100]
start: { x: -95, y: 54, yaw_deg: 0 }
seed: 7
terrain:
  resolution: 0.25
  features:
    - { type: ramp, from: [0, 49], to: [0, 59], rise: 1.65, edge: 2 }        # 9-10 deg across the north track
    - { type: ramp, from: [-2.1, 54], to: [0, 54], rise: 1.2, half_width: 7, edge: 0.6 }   # berm: 30 deg up
    - { type: ramp, from: [1.0, 54], to: [3.1, 54], rise: -1.2, half_width: 7, edge: 0.6 } # and down
    - { type: rough, region: [-100, 48, 100, 100], amplitude: 0.05, wavelength: 5, seed: 11 }
    - { type: rough, region: [-100, -100, 100, 47], amplitude: 0.035, wavelength: 3, seed: 12 }
    - { type: ruts, from: [-98, -2.2], to: [98, -2.2], spacing: 1.6, width: 0.25, depth: 0.07 }
    - { type: ruts, from: [40, -95], to: [40, 52], spacing: 1.6, width: 0.25, depth: 0.06 }
    - { type: ruts, from: [-38, 46], to: [-38, -95], spacing: 1.6, width: 0.25, depth: 0.06 }
    - { type: hill, center: [12, -4], radius: 0.9, height: -0.22 }          # holes
    - { type: hill, center: [-56, 3], radius: 0.8, height: -0.18 }
    - { type: hill, center: [38, 30], radius: 1.1, height: -0.25 }
    - { type: hill, center: [-20, -62], radius: 1.0, height: -0.2 }
    - { type: hill, center: [70, -88], radius: 1.5, height: 0.3 }           # mounds
    - { type: hill, center: [40, 78], radius: 2.0, height: 0.4 }
buildings:
  # north of the main street
  - { name: B1, rect: [-86, 12, -70, 24], height: 6 }
  - { name: B2, rect: [-64, 12, -50, 22], height: 5 }
  - { name: B3, rect: [-26, 12, -12, 26], height: 7 }
  - { name: B4, footprint: [[-6, 12], [10, 12], [10, 20], [3, 20], [3, 26], [-6, 26]], height: 6 }
  - { name: B5, rect: [16, 12, 28, 22], height: 5 }
  - { name: B6, rect: [52, 12, 68, 24], height: 6 }
  # south of the main street
  - { name: B7, rect: [-86, -24, -72, -12], height: 5 }
  - { name: B8, rect: [-66, -22, -50, -12], height: 6 }
  - { name: B9, rect: [-26, -26, -10, -12], height: 6 }
  - { name: B10, footprint: [[-4, -24], [12, -24], [12, -12], [4, -12], [4, -17], [-4, -17]], height: 5 }
  - { name: B11, rect: [18, -22, 28, -12], height: 4 }
  - { name: B12, rect: [52, -24, 70, -12], height: 7 }
  # along the side streets
  - { name: B13, rect: [52, 34, 64, 46], height: 5 }
  - { name: B14, rect: [52, -48, 64, -36], height: 5 }
  - { name: B15, rect: [-64, 34, -52, 46], height: 6 }
  - { name: B16, rect: [-64, -48, -52, -36], height: 5 }
  - { name: B17, rect: [-24, 32, -8, 42], height: 6 }
  - { name: B18, rect: [10, -46, 26, -34], height: 5 }
fences:
  - { points: [[-98, 61], [-70, 61]], height: 1.5, see_through: 0.6 }
  - { points: [[84, -75], [98, -75]], height: 1.5, see_through: 0.6 }
vegetation:
  - { rect: [-96, -99.5, -60, -97.5], density: 0.15, radius: [0.3, 0.9], height: [0.6, 2.5], see_through: 0.4 }
  - { rect: [60, 58, 90, 64], density: 0.10, radius: [0.3, 0.8], height: [0.5, 2.0], see_through: 0.4 }
  - { rect: [-20, 91, 10, 98], density: 0.12, radius: [0.3, 0.8], height: [0.5, 2.0], see_through: 0.4 }
  - { rect: [-96, 60, -70, 80], density: 0.05, radius: [0.3, 1.0], height: [0.5, 3.0], see_through: 0.3 }
boxes:
  - { kind: car, center: [-20, 6.5], yaw_deg: 0, size: [4.2, 1.8, 1.5] }
  - { kind: car, center: [30, -7], yaw_deg: 8, size: [4.4, 1.8, 1.5] }
  - { kind: truck, center: [46, 39], yaw_deg: 90, size: [7.0, 2.4, 2.8] }
  - { kind: car, center: [-33, -50], yaw_deg: 85, size: [4.2, 1.8, 1.5] }
  - { kind: car, center: [-80, 6.5], yaw_deg: 180, size: [4.2, 1.8, 1.5] }
  - { kind: debris, center: [0, -7.5], yaw_deg: 20, size: [1.0, 1.0, 0.9] }
  - { kind: debris, center: [-60, 7], yaw_deg: 0, size: [1.5, 0.8, 0.6] }
  - { kind: debris, center: [64, 4], yaw_deg: 35, size: [2.0, 1.0, 1.0] }
  - { kind: debris, center: [45, -55], yaw_deg: 10, size: [1.2, 1.2, 0.8] }
  - { kind: debris, center: [35, 68], yaw_deg: 0, size: [1.5, 1.0, 0.7] }
  - { kind: rock, center: [-10, 80], yaw_deg: 30, size: [1.2, 0.9, 0.5] }
movers:
  # A bus parked on the main street that drives away after four minutes.
  - { name: bus, size: [12, 2.5, 3.2], path: [[0, 76, -6, 0], [240, 76, -6, 0], [300, 150, -6, 0]] }
