# A loop around the shed and past the workshop and the car.
world: test_yard.yaml
speed: 0.8
lookahead: 2.0
waypoints:
  - [-15, -15]
  - [4, -18]
  - [21, -18]
  - [21, 4]
  - [5, 6]
  - [-14, 6]
  - [-14, -13]
