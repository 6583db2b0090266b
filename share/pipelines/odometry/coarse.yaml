# Dead-reckoning noise of the raw wheel odometry of an uncalibrated base
# without an inertial unit, such as MRPT's SENA log
# (2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog): select it with
# `--var ODOMETRY=coarse`. With fine.yaml that log's loop does not close
# (mean wall NIS 4.8: the filter trusts its odometry more than it should);
# with these it does. On odometry as good as fine.yaml's, these keep the
# pose too uncertain to start walls and the run fails, saying so.
odometry_per_m: ${HEADING_VAR_PER_M|4.0e-4}   # rad^2 per metre driven
turn_straight: ${TURN_VAR|1.0e-3}             # rad^2 per radian turned
turn_sharp: ${TURN_VAR_SHARP|1.0e-2}
distance_per_m: ${DISTANCE_VAR_PER_M|2.0e-3}  # m^2 per metre
lateral_per_m: ${LATERAL_VAR_PER_M|2.0e-3}
# A log's odometry is a pose sequence of unknown origin: keep what it says,
# sideways steps included.
off_arc_motion: true
