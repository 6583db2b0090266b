#include "wallslam/mrpt/convert.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace wallslam::mrpt_io {


using namespace mrpt::obs;

// Seconds from 1601-01-01 to 1970-01-01.
constexpr int64_t kFiletimeToUnixSeconds = 11644473600LL;

int64_t to_utime(const mrpt::Clock::time_point& t) {
  const int64_t ticks = t.time_since_epoch().count();
  return (ticks - kFiletimeToUnixSeconds * 10000000LL) / 10;
}

mrpt::Clock::time_point to_mrpt_time(int64_t utime) {
  return mrpt::Clock::time_point(
      mrpt::Clock::duration(utime * 10 + kFiletimeToUnixSeconds * 10000000LL));
}

bool valid_time(const mrpt::Clock::time_point& t) { return t.time_since_epoch().count() != 0; }

msgs::laser_scan_t to_msg(const CObservation2DRangeScan& s) {
  msgs::laser_scan_t m{};
  m.utime = to_utime(s.timestamp);
  m.receive_utime = m.utime;
  const int n = static_cast<int>(s.getScanSize());
  m.nranges = n;
  m.ranges.resize(static_cast<std::size_t>(n));
  // MRPT spreads the beams evenly over the aperture, centred on the x axis.
  m.angle_increment = n > 1 ? s.aperture / static_cast<float>(n - 1) : 0.0f;
  m.angle_min = -s.aperture / 2.0f;
  m.range_min = 0.0f;
  m.range_max = s.maxRange;
  // Read as a byte: a corrupted rawlog can leave any value in the bool, and
  // loading one that is neither 0 nor 1 is undefined.
  unsigned char right_to_left_byte = 0;
  std::memcpy(&right_to_left_byte, &s.rightToLeft, 1);
  const bool right_to_left = right_to_left_byte != 0;
  for (int i = 0; i < n; ++i) {
    const int src = right_to_left ? i : n - 1 - i;
    const bool valid = s.getScanRangeValidity(static_cast<std::size_t>(src));
    m.ranges[static_cast<std::size_t>(i)] =
        valid ? s.getScanRange(static_cast<std::size_t>(src)) : std::numeric_limits<float>::quiet_NaN();
  }
  const auto& p = s.sensorPose;
  m.sensor_pose[0] = p.x();
  m.sensor_pose[1] = p.y();
  m.sensor_pose[2] = p.z();
  m.sensor_pose[3] = p.yaw();
  m.sensor_pose[4] = p.pitch();
  m.sensor_pose[5] = p.roll();
  return m;
}

msgs::odometry_t to_msg(const CObservationOdometry& o) {
  msgs::odometry_t m{};
  m.utime = to_utime(o.timestamp);
  m.x = o.odometry.x();
  m.y = o.odometry.y();
  m.theta = o.odometry.phi();
  if (o.hasVelocities) {
    m.v = o.velocityLocal.vx;
    m.w = o.velocityLocal.omega;
  }
  return m;
}

msgs::imu_t to_msg(const CObservationIMU& o) {
  msgs::imu_t m{};
  m.utime = to_utime(o.timestamp);
  auto get = [&](TIMUDataIndex i) { return o.has(i) ? o.get(i) : 0.0; };
  m.roll = get(IMU_ROLL);
  m.pitch = get(IMU_PITCH);
  m.gyro[0] = get(IMU_WX);
  m.gyro[1] = get(IMU_WY);
  m.gyro[2] = get(IMU_WZ);
  m.accel[0] = get(IMU_X_ACC);
  m.accel[1] = get(IMU_Y_ACC);
  m.accel[2] = get(IMU_Z_ACC);
  return m;
}

msgs::sonar_ring_t to_msg(const CObservationRange& o) {
  msgs::sonar_ring_t m{};
  m.utime = to_utime(o.timestamp);
  m.cone_angle = o.sensorConeApperture;
  m.range_max = o.maxSensorDistance;
  for (const auto& r : o.sensedData) {
    m.sensor_x.push_back(static_cast<float>(r.sensorPose.x));
    m.sensor_y.push_back(static_cast<float>(r.sensorPose.y));
    m.sensor_yaw.push_back(static_cast<float>(r.sensorPose.yaw));
    m.ranges.push_back(r.sensedDistance);
  }
  m.n = static_cast<int32_t>(m.ranges.size());
  return m;
}

msgs::landmark_observations_t to_msg(const CObservationBearingRange& o) {
  msgs::landmark_observations_t m{};
  m.utime = to_utime(o.timestamp);
  m.sensor_pose[0] = o.sensorLocationOnRobot.x();
  m.sensor_pose[1] = o.sensorLocationOnRobot.y();
  m.sensor_pose[2] = o.sensorLocationOnRobot.yaw();
  m.range_std = o.sensor_std_range;
  m.bearing_std = o.sensor_std_yaw;
  for (const auto& s : o.sensedData) {
    m.id.push_back(s.landmarkID);
    m.range.push_back(s.range);
    m.bearing.push_back(s.yaw);
  }
  m.n = static_cast<int32_t>(m.id.size());
  return m;
}

CObservation2DRangeScan::Ptr to_mrpt(const msgs::laser_scan_t& m) {
  auto s = CObservation2DRangeScan::Create();
  s->timestamp = to_mrpt_time(m.utime);
  s->aperture = m.angle_increment * static_cast<float>(std::max(0, m.nranges - 1));
  s->rightToLeft = true;
  s->maxRange = m.range_max;
  s->stdError = 0.01f;
  s->resizeScan(static_cast<std::size_t>(m.nranges));
  for (int i = 0; i < m.nranges; ++i) {
    const float r = m.ranges[static_cast<std::size_t>(i)];
    const bool valid = std::isfinite(r) && r > m.range_min && r < m.range_max;
    s->setScanRange(static_cast<std::size_t>(i), valid ? r : 0.0f);
    s->setScanRangeValidity(static_cast<std::size_t>(i), valid);
  }
  s->sensorPose = mrpt::poses::CPose3D(m.sensor_pose[0], m.sensor_pose[1], m.sensor_pose[2],
                                       m.sensor_pose[3], m.sensor_pose[4], m.sensor_pose[5]);
  return s;
}

CObservationOdometry::Ptr to_mrpt(const msgs::odometry_t& m) {
  auto o = CObservationOdometry::Create();
  o->timestamp = to_mrpt_time(m.utime);
  o->odometry = mrpt::poses::CPose2D(m.x, m.y, m.theta);
  o->hasVelocities = true;
  o->velocityLocal = mrpt::math::TTwist2D(m.v, 0.0, m.w);
  return o;
}

CObservationIMU::Ptr to_mrpt(const msgs::imu_t& m) {
  auto o = CObservationIMU::Create();
  o->timestamp = to_mrpt_time(m.utime);
  o->set(IMU_ROLL, m.roll);
  o->set(IMU_PITCH, m.pitch);
  o->set(IMU_WX, m.gyro[0]);
  o->set(IMU_WY, m.gyro[1]);
  o->set(IMU_WZ, m.gyro[2]);
  o->set(IMU_X_ACC, m.accel[0]);
  o->set(IMU_Y_ACC, m.accel[1]);
  o->set(IMU_Z_ACC, m.accel[2]);
  return o;
}

CObservationRange::Ptr to_mrpt(const msgs::sonar_ring_t& m) {
  auto o = CObservationRange::Create();
  o->timestamp = to_mrpt_time(m.utime);
  o->minSensorDistance = 0.0f;
  o->maxSensorDistance = m.range_max;
  o->sensorConeApperture = m.cone_angle;
  for (int i = 0; i < m.n; ++i) {
    CObservationRange::TMeasurement r;
    r.sensorID = static_cast<uint16_t>(i);
    r.sensorPose = mrpt::math::TPose3D(m.sensor_x[i], m.sensor_y[i], 0.0, m.sensor_yaw[i], 0.0, 0.0);
    r.sensedDistance = m.ranges[static_cast<std::size_t>(i)];
    o->sensedData.push_back(r);
  }
  return o;
}

CObservationBearingRange::Ptr to_mrpt(const msgs::landmark_observations_t& m) {
  auto o = CObservationBearingRange::Create();
  o->timestamp = to_mrpt_time(m.utime);
  o->sensorLocationOnRobot = mrpt::poses::CPose3D(m.sensor_pose[0], m.sensor_pose[1], 0.0,
                                                  m.sensor_pose[2], 0.0, 0.0);
  o->sensor_std_range = static_cast<float>(m.range_std);
  o->sensor_std_yaw = static_cast<float>(m.bearing_std);
  for (int i = 0; i < m.n; ++i) {
    CObservationBearingRange::TMeasurement s;
    s.range = static_cast<float>(m.range[static_cast<std::size_t>(i)]);
    s.yaw = static_cast<float>(m.bearing[static_cast<std::size_t>(i)]);
    s.pitch = 0.0f;
    s.landmarkID = m.id[static_cast<std::size_t>(i)];
    o->sensedData.push_back(s);
  }
  return o;
}

}  // namespace wallslam::mrpt_io
