# A large, nearly closed loop (about 1 km): over the rough plateau, down the
# 30-degree ramp, the length of the main street, around the south, up the
# side streets and back up the ramp to the start.
world: mock_town.yaml
speed: 0.8
lookahead: 2.0
waypoints:
  - [-30, 86]
  - [20, 86]
  - [20, 72]
  - [60, 72]
  - [60, 86]
  - [96, 86]
  - [96, 0]
  - [-92, 0]
  - [-92, -90]
  - [-38, -90]
  - [-38, -62]
  - [2, -62]
  - [2, -90]
  - [80, -90]
  - [80, -30]
  - [40, -30]
  - [40, 48]
  - [-38, 48]
  - [-38, 84]
  - [-32, 86]
