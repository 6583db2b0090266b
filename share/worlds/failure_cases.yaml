# The paper's three data-association failures on one small site, each where
# the route meets it twice (it drives the block twice):
# - a bus parked in front of the east building, seen on the first lap, that
#   drives off while the robot is round the block: on the second lap the
#   building's wall is seen right through where the bus was;
# - a see-through fence along the south street, a building behind it;
# - a hump across the west street, whose rising face the level laser meets
#   as a line across the street.
# The same site without the bus (for "as if it had never been seen") is
# this file without its `movers`.
name: failure_cases
bounds: [-45, -36, 45, 30]
start: { x: -30, y: -22, yaw_deg: 0 }
seed: 3
terrain:
  resolution: 0.25
  features:
    - { type: ramp, from: [-30, -6], to: [-30, -10], rise: 0.8, half_width: 5, edge: 1 }
    - { type: ramp, from: [-30, -12], to: [-30, -16], rise: -0.8, half_width: 5, edge: 1 }
    - { type: rough, region: [-45, -36, 45, 30], amplitude: 0.02, wavelength: 4, seed: 5 }
buildings:
  - { name: west, rect: [-22, -14, -4, -5], height: 5 }
  - { name: east, rect: [4, -14, 24, -5], height: 6 }
  - { name: north, rect: [-22, 8, 24, 16], height: 7 }
  - { name: yard, rect: [-15, -34, 15, -30], height: 4 }
fences:
  - { points: [[-20, -27], [20, -27]], height: 1.8, see_through: 0.35 }
movers:
  # parked until 200 s, then off along the street at about 7 m/s
  - { name: bus, size: [12, 2.5, 3.2], path: [[0, 14, -2.6, 0], [200, 14, -2.6, 0], [500, 2014, -2.6, 0]] }
