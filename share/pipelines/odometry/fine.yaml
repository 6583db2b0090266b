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
distance_per_m: ${DISTANCE_VAR_PER_M|1.0e-4}  # m^2 per metre (halved with the per-reading terms below)
lateral_per_m: ${LATERAL_VAR_PER_M|5.0e-5}
# A log's odometry is a pose sequence of unknown origin (a scan matcher's,
# re-anchored, in corrected CARMEN logs): keep what it says, sideways steps
# included.
off_arc_motion: true
# The import's noise is drawn per odometry reading, a share of each
# reading's step: a log with one reading per scan (Orebro) gets it whole at
# every scan, one with 15 readings between scans about a fifteenth. The
# per-metre variances above cannot say both; these are the standard noise's
# own shares (sigma 5 % of the distance, 2 % sideways, 3 % of the turn and
# 0.01 rad per metre of each reading). With them the per-metre distance and
# sideways variances were halved, which keeps a log with 5-15 readings per
# scan near the variance it had. Real-log harness (five CARMEN logs), seeds
# 1-5: runs at half their dead reckoning 24 -> 25 of 25, worst 0.65 ->
# 0.62 m; seeds 6-20 (75 runs, not chosen on): over 1 m 6 -> 2, mean 0.40
# -> 0.35 m, median 0.28 -> 0.29 m; Orebro's median over seeds 1-20 0.54 ->
# 0.36 m (odometry_inertial README).
distance_per_reading: ${DISTANCE_VAR_PER_READING|2.5e-3}
lateral_per_reading: ${LATERAL_VAR_PER_READING|4.0e-4}
turn_per_reading: ${TURN_VAR_PER_READING|9.0e-4}
heading_per_reading: ${HEADING_VAR_PER_READING|1.0e-4}
