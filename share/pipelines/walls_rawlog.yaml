# Walls in the scans of an MRPT rawlog (no filter): a picture of some scans
# with the walls found in them, over the raw points.
#   wallslam run share/pipelines/walls_rawlog.yaml --var RAWLOG=my.rawlog
transport: memq://
output_dir: ${OUT|out/walls}
nodes:
  - name: source
    plugin: rawlog_player
    params: { file: "${RAWLOG}" }
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU }
  - name: dead_reckoning
    plugin: odometry_inertial
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION }
  - name: walls
    plugin: hough_walls
    subscribes: { scan: SCAN, motion: MOTION }
    publishes: { walls: WALL_LINES }
  - name: endpoints
    plugin: wall_endpoints
    subscribes: { scan: SCAN, walls_in: WALL_LINES }
    publishes: { walls: WALL_OBS }
  - name: snapshots
    plugin: wall_snapshots
    params: { every: ${EVERY|35}, panels: 6 }
    subscribes: { scan: SCAN, walls: WALL_OBS }
