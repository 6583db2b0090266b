# Wall SLAM on any MRPT rawlog with a 2-D laser and odometry (an IMU if it
# has one): dead reckoning, walls by the range-weighted Hough transform with
# the filter's prior, real ends, the compressed EKF, and the map, trajectory
# and 3-D outputs.
#   wallslam run share/pipelines/slam_rawlog.yaml --var RAWLOG=my.rawlog
#   wallslam run share/pipelines/slam_rawlog.yaml --var RAWLOG=my.rawlog --set slam.plugin=ekf
transport: memq://
output_dir: ${OUT|out/slam_rawlog}
nodes:
  - name: source
    plugin: rawlog_player
    params: { file: "${RAWLOG}" }
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU }
  - name: dead_reckoning
    plugin: odometry_inertial
    # The odometry's noise: a profile in odometry/ (fine: good to a few per
    # cent, the default; coarse: raw wheel odometry such as MRPT's SENA log).
    params: $include{odometry/${ODOMETRY|fine}.yaml}
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: DR_MOTION, pose: DR_POSE }
  - name: matcher
    plugin: scan_matcher
    # Each scan matched on the three before it, the dead-reckoned motion its
    # prior (real-log harness, five CARMEN logs x seeds 6-10: runs over 1 m
    # 9 -> 4 with the scan before alone, seeds 1-20: 11 -> 7 with three;
    # off: --set matcher.enabled=false).
    subscribes: { scan: SCAN, motion: DR_MOTION }
    publishes: { motion: MOTION }
  - name: walls
    plugin: hough_walls
    # Logs of unknown sites: a wall tracked over two consistent scans may
    # enter the map (the default four leaves short corridors and the walls
    # seen past a corner unmapped on real logs; the filter's repair undoes
    # the few that turn out wrong).
    params: { confirm_scans: 2 }
    subscribes: { scan: SCAN, motion: MOTION, prior: PRIOR }
    publishes: { walls: WALL_LINES }
  - name: endpoints
    plugin: wall_endpoints
    subscribes: { scan: SCAN, walls_in: WALL_LINES }
    publishes: { walls: WALL_OBS }
  - name: slam
    plugin: ${FILTER|cekf}
    # Logs of unknown sites: walls shorter than 2 m are too often clutter
    # (cupboards, doors, parked things) to anchor the map with.
    # relocalise_sigma: over 3 m of position sigma a scan's matches need two
    # walls at an angle and new walls wait (real-log harness: 1 m held back
    # most walls, 2 and 5 m did no better than 3).
    params: { min_new_wall_length: 2.0, relocalise_sigma: 3.0 }
    subscribes: { motion: MOTION, walls: WALL_OBS }
    publishes: { prior: PRIOR, pose: POSE, map: MAP, corrections: POSE_FIX }
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: slam.tum, covariance_file: slam_cov.csv }
    subscribes: { pose: POSE, corrections: POSE_FIX, odometry: ODOM }
  - name: map
    plugin: map_writer
    params: { px_per_m: 10 }
    subscribes: { map: MAP, pose: POSE, corrections: POSE_FIX, scan: SCAN }
  - name: scene
    plugin: scene_writer
    subscribes: { map: MAP, pose: POSE, scan: SCAN }
  - name: octomap
    plugin: octomap_builder
    thread: true                 # ray casting is the dearest sink: beside the rest, on a thread of its own
    params: { scan_every: 10 }   # every 10th scan (2 s of a 5 Hz laser)
    subscribes: { scan: SCAN, pose: POSE }
