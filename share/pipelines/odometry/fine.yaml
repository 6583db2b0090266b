# Dead-reckoning noise of odometry good to a few per cent of the distance
# and the turn: calibrated encoders, and CARMEN logs imported with
# `wallslam import-carmen --odometry-noise standard`. The default of
# slam_rawlog.yaml and slam_carmen.yaml (ODOMETRY=fine).
#
# Chosen on the real-log harness (scripts/real_logs.sh, five logs x seeds
# 1-5, with relocalise_sigma 3 m): median wall-SLAM ATE 0.99 m and 8 of 25
# runs at half their dead reckoning or better, against 1.10 m and none with
# coarse.yaml, where the pose is soon too uncertain to start a wall.
# Variances 2-4 times what the standard import noise adds; tighter ones
# (its own level) gave the same median and a worse worst run (4.8 m).
odometry_per_m: ${HEADING_VAR_PER_M|2.0e-5}   # rad^2 per metre driven
turn_straight: ${TURN_VAR|2.0e-4}             # rad^2 per radian turned
turn_sharp: ${TURN_VAR_SHARP|2.0e-4}
distance_per_m: ${DISTANCE_VAR_PER_M|2.0e-4}  # m^2 per metre
lateral_per_m: ${LATERAL_VAR_PER_M|1.0e-4}
# A log's odometry is a pose sequence of unknown origin (a scan matcher's,
# re-anchored, in corrected CARMEN logs): keep what it says, sideways steps
# included.
off_arc_motion: true
# Odometry whose every reading is off by a share of its own step (as the
# import's noise is drawn: a log with one reading per scan gets it whole at
# every scan, one with 15 readings between scans about a fifteenth) can be
# given as such: the standard noise's own shares are
#   --var DISTANCE_VAR_PER_READING=2.5e-3 --var LATERAL_VAR_PER_READING=4e-4
#   --var TURN_VAR_PER_READING=9e-4 --var HEADING_VAR_PER_READING=1e-4
# Off by default: on the real-log harness (seeds 1-20, with the per-metre
# distance and sideways variances halved) they took Orebro's median from
# 0.61 to 0.36 m and the runs over 1 m from 6 to 2, but MRPT's SENA loop
# (raw odometry, one reading per scan) lost track with them: the learned
# forward scale rose to 3.3 where the odometry's distance is good.
distance_per_reading: ${DISTANCE_VAR_PER_READING|0}
lateral_per_reading: ${LATERAL_VAR_PER_READING|0}
turn_per_reading: ${TURN_VAR_PER_READING|0}
heading_per_reading: ${HEADING_VAR_PER_READING|0}
