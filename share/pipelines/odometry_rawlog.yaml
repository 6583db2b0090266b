# Plays an MRPT rawlog and writes its odometry as a TUM trajectory.
#   wallslam run share/pipelines/odometry_rawlog.yaml --var RAWLOG=my.rawlog
transport: memq://
output_dir: ${OUT|out/odometry}
nodes:
  - name: source
    plugin: rawlog_player
    params: { file: "${RAWLOG}" }
    publishes: { scan: SCAN, odometry: ODOM }
  - name: trajectory
    plugin: trajectory_writer
    subscribes: { odometry: ODOM }
