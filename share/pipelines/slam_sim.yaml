# Wall SLAM on a simulated drive: the simulator follows a route, dead
# reckoning fuses odometry and the inertial heading, walls are found by the
# range-weighted Hough transform with the filter's prior, their real ends are
# detected, and the compressed EKF builds the map. Ground truth is recorded.
#   wallslam run share/pipelines/slam_sim.yaml --var SEED=3
#   wallslam run share/pipelines/slam_sim.yaml --set slam.plugin=ekf
transport: memq://
output_dir: ${OUT|out/slam_sim}
seed: ${SEED|1}
robot: $include{../robots/artv2.yaml}
nodes:
  - name: sim
    plugin: simulator
    params:
      world: ${WORLD|../worlds/mock_town.yaml}
      route: ${ROUTE|../worlds/mock_town_route.yaml}
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU, ground_truth: GROUND_TRUTH }
  - name: dead_reckoning
    plugin: odometry_inertial
    # The robot profile gives the top speed (encoder glitches) and the turn slip (IMU outages).
    params: { glitch_speed_factor: 2, turn_slip_prior_from_robot: true }
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION, pose: DR_POSE }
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
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: slam.tum, covariance_file: slam_cov.csv }
    subscribes: { pose: POSE, corrections: POSE_FIX, ground_truth: GROUND_TRUTH }
  - name: dead_reckoning_path
    plugin: trajectory_writer
    params: { pose_file: dead_reckoning.tum, covariance_file: dead_reckoning_cov.csv }
    subscribes: { pose: DR_POSE }
  - name: map
    plugin: map_writer
    params: { world: ${WORLD|../worlds/mock_town.yaml} }
    subscribes: { map: MAP, pose: POSE, corrections: POSE_FIX, ground_truth: GROUND_TRUTH }
  - name: plot
    plugin: trajectory_plot
    params:
      file: trajectory.png
      title: Dead reckoning and SLAM against the ground truth
      labels: [dead reckoning, SLAM]
      world: ${WORLD|../worlds/mock_town.yaml}
    subscribes: { ground_truth: GROUND_TRUTH, pose_a: DR_POSE, pose_b: POSE }
  - name: scene
    plugin: scene_writer
    subscribes: { map: MAP, pose: POSE, ground_truth: GROUND_TRUTH, scan: SCAN }
  - name: octomap
    plugin: octomap_builder
    thread: true                 # ray casting is the dearest sink: beside the rest, on a thread of its own
    params: { scan_every: 10 }   # every 10th scan (2 s of a 5 Hz laser)
    subscribes: { scan: SCAN, pose: POSE, ground_truth: GROUND_TRUTH }
