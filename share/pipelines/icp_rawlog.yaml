# MRPT's ICP-SLAM (the engine of its icp-slam app) on any MRPT rawlog with a
# 2-D laser and odometry: the baseline the wall SLAM is compared with on the
# same input (the real-log harness runs both).
#   wallslam run share/pipelines/icp_rawlog.yaml --var RAWLOG=my.rawlog
#   wallslam run share/pipelines/icp_rawlog.yaml --var RAWLOG=my.rawlog --var ICP_INI=my_icp.ini
transport: memq://
output_dir: ${OUT|out/icp_rawlog}
nodes:
  - name: source
    plugin: rawlog_player
    params: { file: "${RAWLOG}" }
    publishes: { scan: SCAN, odometry: ODOM }
  - name: icp_slam
    plugin: mrpt_icp_slam
    params: { config_file: "${ICP_INI|}" }
    subscribes: { odometry: ODOM, scan: SCAN }
    publishes: { pose: POSE }
  - name: trajectory
    plugin: trajectory_writer
    params: { pose_file: icp_slam.tum }
    subscribes: { pose: POSE, odometry: ODOM }
