# Point-landmark SLAM on an MRPT range-bearing rawlog (e.g. MRPT's
# kf-slam_demo.rawlog), the same job as MRPT's kf-slam app: the rawlog's
# odometry increments predict, the landmark readings update.
#   wallslam run share/pipelines/kf_slam_rawlog.yaml --var RAWLOG=/usr/share/mrpt/datasets/kf-slam_demo.rawlog
transport: memq://
output_dir: ${OUT|out/kf_slam}
nodes:
  - name: source
    plugin: rawlog_player
    # The demo's own clock has steps of a few microseconds and goes back:
    # stamp each action + sensory frame pair a period apart instead.
    params: { file: "${RAWLOG}", retime_period: ${PERIOD|0.1} }
    publishes: { odometry: ODOM, landmarks: LANDMARKS }
  - name: dead_reckoning
    plugin: odometry_inertial
    params:
      mode: odometry_only
      slope_correction: false
      # The odometry noise the demo was simulated with (MRPT's
      # simul-landmarks: 0.04 m per step in x and y, moving or not).
      step_sigma_xy: ${STEP_SIGMA_XY|0.04}
      step_sigma_theta_deg: ${STEP_SIGMA_THETA_DEG|0.1}
      distance_per_m: 0
      lateral_per_m: 0
      odometry_per_m: 0
      turn_sharp: 0
      turn_straight: 0
    subscribes: { odometry: ODOM, landmarks: LANDMARKS }
    publishes: { motion: MOTION }
  - name: slam
    plugin: ${FILTER|ekf}
    params: { landmark_range_floor: 0.0, landmark_bearing_floor_deg: 0.0 }
    subscribes: { motion: MOTION, landmarks: LANDMARKS }
    publishes: { pose: POSE, map: MAP }
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: slam.tum }
    subscribes: { pose: POSE }
  - name: map
    plugin: map_writer
    params: { title: Landmark map }
    subscribes: { map: MAP, pose: POSE }
