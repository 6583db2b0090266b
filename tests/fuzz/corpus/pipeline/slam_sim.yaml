# Wall SLAM on a simulated drive: the simulator follows a route, dead
# reckoning fuses odometry and the inertial heading, walls are found by the
# range-weighted Hough transform with the filter's prior, their real ends are
# detected, and the compressed EKF builds the map. Ground truth is recorded.
#   wallslam run share/pipelines/slam_sim.yaml --var SEED=3
#   wallslam run share/pipelines/slam_sim.yaml --set slam.plugin=ekf
transport: memq://
output_dir: ${OUT|out/slam_sim}
seed: ${SEED|1}
robot:
  name: artv2
  base:
    length: 1.05
    width: 0.80
    track_width: 0.62
    wheel_base: 0.55
    max_speed: 1.0              # m/s
    max_turn_rate_deg: 57       # deg/s
    max_accel: 0.8              # m/s^2
    max_turn_accel_deg: 115     # deg/s^2
  odometry:
    rate_hz: 20
    distance_noise: 0.02        # 1-sigma, m per sqrt(m) driven
    turn_slip: 0.30             # turns over-reported by this fraction per rad/s of turn rate
    turn_slip_noise: 0.30       # 1-sigma random part of that fraction, drawn per turn
    incline_slip: 0.5           # extra over-report per rad of incline
    slide_slope_deg: 15         # side slopes steeper than this make the base slide downhill
    slide_rate: 0.3             # m/s of slide per rad of slope beyond that
    straight_heading_noise: 0.002  # rad per sqrt(m): heading random walk of the encoders
  laser:
    x: 0.35
    y: 0.0
    z: 0.55
    yaw_deg: 0
    beams: 181
    fov_deg: 180
    rate_hz: 5
    range_min: 0.1
    range_max: 40
    range_noise: 0.01           # m, 1-sigma
    latency: 0.2                # s from acquisition to delivery
  imu:
    period: 0.035               # s
    gyro_noise: 0.003           # rad/s, 1-sigma per sample (vibration included; about 2 deg/sqrt(h))
    gyro_bias: 0.00005          # rad/s, 1-sigma of the constant bias per axis (about 10 deg/h, a FOG)
    tilt_noise: 0.002           # rad, 1-sigma of reported pitch and roll
    erection_rate_deg_per_min: 10
    tilt_drift: 0.0
  sonar:
    count: 12
    cone_deg: 30
    range_max: 6
    rate_hz: 10
    mount_height: 0.30          # m: obstacles lower than this are not seen
    range_noise: 0.03
nodes:
  - name: sim
    plugin: simulator
    params:
      world: ${WORLD|}
      route: ${ROUTE|}
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU, ground_truth: GROUND_TRUTH }
  - name: dead_reckoning
    plugin: odometry_inertial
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
    publishes: { prior: PRIOR, pose: POSE, map: MAP }
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: slam.tum, covariance_file: slam_cov.csv }
    subscribes: { pose: POSE, ground_truth: GROUND_TRUTH }
  - name: dead_reckoning_path
    plugin: trajectory_writer
    params: { pose_file: dead_reckoning.tum, covariance_file: dead_reckoning_cov.csv }
    subscribes: { pose: DR_POSE }
  - name: map
    plugin: map_writer
    params: { world: ${WORLD|} }
    subscribes: { map: MAP, pose: POSE, ground_truth: GROUND_TRUTH }
  - name: plot
    plugin: trajectory_plot
    params:
      file: trajectory.png
      labels: [dead reckoning, SLAM]
      world: ${WORLD|}
    subscribes: { ground_truth: GROUND_TRUTH, pose_a: DR_POSE, pose_b: POSE }
  - name: scene
    plugin: scene_writer
    subscribes: { map: MAP, pose: POSE, ground_truth: GROUND_TRUTH, scan: SCAN }
  - name: octomap
    plugin: octomap_builder
    params: { scan_every: 10 }   # every 10th scan (2 s of a 5 Hz laser): ray casting is the dearest sink
    subscribes: { scan: SCAN, pose: POSE, ground_truth: GROUND_TRUTH }
