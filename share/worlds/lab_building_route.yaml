# A circuit of the lab building between the building and the fence,
# starting and ending in the parking lot.
world: lab_building.yaml
speed: 0.7
lookahead: 2.0
waypoints:
  - [-25, -38.5]
  - [41, -38.5]
  - [41.5, 42.5]
  - [-39, 42.5]
  - [-39, -38.5]
  - [-27, -38.5]
