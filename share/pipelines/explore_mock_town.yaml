# Autonomous exploration of the mock town with the whole site as the region:
# the simulator in closed loop, dead reckoning, walls, the compressed EKF,
# and an explorer (the graph explorer by default) that comes back home.
#   wallslam run share/pipelines/explore_mock_town.yaml --var SEED=2
#   wallslam run share/pipelines/explore_mock_town.yaml --var EXPLORER=frontier
transport: memq://
output_dir: ${OUT|out/explore_mock_town}
seed: ${SEED|1}
robot: $include{../robots/artv2.yaml}
nodes:
  - name: sim
    plugin: simulator
    params: { world: ${WORLD|../worlds/mock_town.yaml} }
    subscribes: { cmd_vel: CMD_VEL, explorer_state: EXPLORER }
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU, sonar: SONAR, ground_truth: GROUND_TRUTH, status: SIM_STATUS }
  - name: dead_reckoning
    plugin: odometry_inertial
    params: { glitch_speed_factor: 2 }  # encoder glitches: the robot profile gives the top speed
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION }
  - name: walls
    plugin: hough_walls
    subscribes: { scan: SCAN, motion: MOTION, prior: PRIOR }
    publishes: { walls: WALL_LINES }
  - name: endpoints
    plugin: wall_endpoints
    subscribes: { scan: SCAN, walls_in: WALL_LINES }
    publishes: { walls: WALL_OBS }
  - name: slam
    plugin: ${FILTER|cekf}
    params: { anchor: ground_truth }
    subscribes: { motion: MOTION, walls: WALL_OBS, ground_truth: GROUND_TRUTH }
    publishes: { prior: PRIOR, pose: POSE, map: MAP, corrections: POSE_FIX }
  - name: explore
    plugin: ${EXPLORER|graph}
    params:
      region: [${REGION|-98, -98, 98, 98}]
      # Edges keep 8 m inside the site's edge: the open fringe has no walls
      # to map, and wall SLAM only dead-reckons out there.
      region_margin: 8
      max_time: ${MAX_TIME|5400}
    subscribes: { pose: POSE, scan: SCAN, sonar: SONAR }
    publishes: { cmd_vel: CMD_VEL, state: EXPLORER }
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: slam.tum }
    subscribes: { pose: POSE, corrections: POSE_FIX, ground_truth: GROUND_TRUTH }
  - name: map
    plugin: map_writer
    params: { world: ${WORLD|../worlds/mock_town.yaml} }
    subscribes: { map: MAP, pose: POSE, corrections: POSE_FIX, ground_truth: GROUND_TRUTH }
  - name: report
    plugin: explore_report
    params: { world: ${WORLD|../worlds/mock_town.yaml} }
    subscribes: { state: EXPLORER, pose: POSE, map: MAP, sim_status: SIM_STATUS, ground_truth: GROUND_TRUTH }
