# Dead reckoning on a simulated drive, the three heading modes side by side
# (the paper's Fig. 2): odometry only, odometry + inertial fused, and the
# inertial heading alone, each written as a trajectory and drawn over the
# ground truth in dead_reckoning.png.
#   wallslam run share/pipelines/dead_reckoning.yaml --var SEED=3
transport: memq://
output_dir: ${OUT|out/dead_reckoning}
seed: ${SEED|1}
robot: $include{../robots/artv2.yaml}
nodes:
  - name: sim
    plugin: simulator
    params:
      world: ${WORLD|../worlds/mock_town.yaml}
      route: ${ROUTE|../worlds/mock_town_route.yaml}
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU, ground_truth: GROUND_TRUTH }
  - name: fused
    plugin: odometry_inertial
    params: { glitch_speed_factor: 2, mode: fused, calibration_file: dr_fused.csv }
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN, ground_truth: GROUND_TRUTH }
    publishes: { motion: MOTION, pose: DR_FUSED }
  - name: odometry_only
    plugin: odometry_inertial
    params: { glitch_speed_factor: 2, mode: odometry_only }
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION_ODOMETRY, pose: DR_ODOMETRY }
  - name: inertial_heading
    plugin: odometry_inertial
    params: { glitch_speed_factor: 2, mode: inertial_heading }
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION_INERTIAL, pose: DR_INERTIAL }
  - name: truth
    plugin: trajectory_writer
    subscribes: { ground_truth: GROUND_TRUTH, pose: DR_FUSED }
    params: { pose_file: dr_fused.tum }
  - name: odometry_path
    plugin: trajectory_writer
    subscribes: { pose: DR_ODOMETRY }
    params: { pose_file: dr_odometry_only.tum }
  - name: inertial_path
    plugin: trajectory_writer
    subscribes: { pose: DR_INERTIAL }
    params: { pose_file: dr_inertial_heading.tum }
  - name: plot
    plugin: trajectory_plot
    params:
      file: dead_reckoning.png
      title: Dead reckoning against the ground truth
      labels: [odometry only, odometry + inertial, inertial heading]
      world: ${WORLD|../worlds/mock_town.yaml}
    subscribes: { ground_truth: GROUND_TRUTH, pose_a: DR_ODOMETRY, pose_b: DR_FUSED, pose_c: DR_INERTIAL }
