# A large, nearly closed loop (about 1 km), driven clockwise once around the
# site: over the rough plateau behind the buildings (9-degree cross slope),
# down the 30-degree ramp, along the main and side streets with detours
# between the blocks, around the south, and back up the ramp to the start.
world: mock_town.yaml
speed: 0.8
lookahead: 2.0
waypoints:
  - [-30, 90]
  - [20, 90]
  - [20, 70]
  - [60, 70]
  - [60, 90]
  - [96, 90]
  - [96, 48]
  - [70, 48]
  - [70, 28]
  - [96, 28]
  - [96, 0]
  - [40, 0]
  - [40, -30]
  - [80, -30]
  - [80, -94]
  - [2, -94]
  - [2, -58]
  - [-38, -58]
  - [-38, -94]
  - [-96, -94]
  - [-96, -60]
  - [-76, -60]
  - [-76, -30]
  - [-96, -30]
  - [-96, 0]
  - [-38, 0]
  - [-38, 84]
  - [-33, 90]
