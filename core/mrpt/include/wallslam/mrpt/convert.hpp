#pragma once
// Conversions between MRPT observation classes and the bus messages, and
// between MRPT time points and LCM utimes.

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationBearingRange.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>

#include "wallslam/messages.hpp"

namespace wallslam::mrpt_io {

namespace msgs = core::msgs;

// MRPT counts 100 ns ticks since 1601-01-01; LCM counts us since 1970.
int64_t to_utime(const mrpt::Clock::time_point& t);
mrpt::Clock::time_point to_mrpt_time(int64_t utime);
bool valid_time(const mrpt::Clock::time_point& t);

msgs::laser_scan_t to_msg(const mrpt::obs::CObservation2DRangeScan& scan);
msgs::odometry_t to_msg(const mrpt::obs::CObservationOdometry& odometry);
msgs::imu_t to_msg(const mrpt::obs::CObservationIMU& imu);
msgs::sonar_ring_t to_msg(const mrpt::obs::CObservationRange& sonar);
msgs::landmark_observations_t to_msg(const mrpt::obs::CObservationBearingRange& obs);

mrpt::obs::CObservation2DRangeScan::Ptr to_mrpt(const msgs::laser_scan_t& scan);
mrpt::obs::CObservationOdometry::Ptr to_mrpt(const msgs::odometry_t& odometry);
mrpt::obs::CObservationIMU::Ptr to_mrpt(const msgs::imu_t& imu);
mrpt::obs::CObservationRange::Ptr to_mrpt(const msgs::sonar_ring_t& sonar);
mrpt::obs::CObservationBearingRange::Ptr to_mrpt(const msgs::landmark_observations_t& obs);

}  // namespace wallslam::mrpt_io
