# Twice round the block: south street (the fence), east, the main street
# (the bus on the first lap, gone on the second), west street (the hump).
world: failure_cases.yaml
speed: 1.0
lookahead: 2.0
waypoints:
  - [-30, -22]
  - [32, -22]
  - [32, 1]
  - [-30, 1]
  - [-30, -22]
  - [32, -22]
  - [32, 1]
  - [-30, 1]
  - [-30, -20]
