# wallslam's wall SLAM and MRPT's ICP-SLAM side by side on one simulated
# drive: the same scans and odometry go to both. The compressed EKF gets
# the dead-reckoned motion and the walls; MRPT's ICP metric-map builder
# (the engine of its icp-slam app) gets the scans and the wheel odometry,
# as the app would from a rawlog. Both trajectories against the truth:
#   wallslam batch share/pipelines/compare_sim.yaml -o out/cmp --seeds 1-10 -j 2 \
#       --eval-est slam.tum icp_slam.tum
transport: memq://
output_dir: ${OUT|out/compare_sim}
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
    params: { glitch_speed_factor: 2 }  # encoder glitches: the robot profile gives the top speed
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
  - name: icp_slam
    plugin: mrpt_icp_slam
    params: { anchor: ground_truth, config_file: "${ICP_INI|}" }
    subscribes: { odometry: ODOM, scan: SCAN, ground_truth: GROUND_TRUTH }
    publishes: { pose: ICP_POSE }
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: slam.tum }
    subscribes: { pose: POSE, corrections: POSE_FIX, ground_truth: GROUND_TRUTH }
  - name: icp_trajectory
    plugin: trajectory_writer
    params: { pose_file: icp_slam.tum }
    subscribes: { pose: ICP_POSE }
  - name: map
    plugin: map_writer
    params: { world: ${WORLD|../worlds/mock_town.yaml} }
    subscribes: { map: MAP, pose: POSE, corrections: POSE_FIX, ground_truth: GROUND_TRUTH }
  - name: plot
    plugin: trajectory_plot
    params:
      file: trajectory.png
      title: MRPT ICP-SLAM and the wall SLAM against the ground truth
      labels: [MRPT ICP-SLAM, wallslam cekf]
      world: ${WORLD|../worlds/mock_town.yaml}
    subscribes: { ground_truth: GROUND_TRUTH, pose_a: ICP_POSE, pose_b: POSE }
