# A large, nearly closed loop (about 1.05 km), driven once around the site
# the way the paper's robot was driven by hand: east along the rough north
# track behind the buildings (a 9-10 degree cross slope and a berm with
# 30-degree faces), down past the eastern blocks, west along the southern
# edge, up the west side, through the streets between the blocks and the
# main street, and back along the north track to near the start.
world: mock_town.yaml
speed: 0.8
lookahead: 2.0
waypoints:
  - [-95, 54]
  - [40, 53]
  - [40, 30]
  - [78, 30]
  - [78, -30]
  - [40, -30]
  - [40, -55]
  - [-92, -55]
  - [-92, 53]
  - [-70, 53]
  - [-70, 30]
  - [-38, 30]
  - [-38, -30]
  - [-7, -30]
  - [-7, 0]
  - [40, 0]
  - [40, 53]
  - [-4, 53]
  - [-4, 29]
  - [-28, 29]
  - [-28, 53]
  - [-78, 53]
