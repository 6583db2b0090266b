#include "wallslam/robot.hpp"

#include <cmath>
#include <vector>

namespace wallslam::core {

namespace {

constexpr double kDeg = M_PI / 180.0;

// One numeric key of a section: where it goes and the factor from file units.
struct Field {
  const char* key;
  double* target;
  double scale = 1.0;
  double min = 0.0;       // values below are rejected
  double max = 1e300;     // and above
};

void read_section(const ConfigNode& root, const char* section, const std::vector<Field>& fields) {
  const ConfigNode* node = root.find(section);
  if (!node || node->is_null()) return;
  std::vector<std::string> allowed;
  for (const auto& f : fields) allowed.push_back(f.key);
  node->require_only(allowed, std::string("robot.") + section);
  for (const auto& f : fields) {
    if (!f.target) continue;  // read by read_int
    const ConfigNode* v = node->find(f.key);
    if (!v) continue;
    const std::string path = std::string("robot.") + section + "." + f.key;
    const double value = v->as_double(path);
    if (value < f.min)
      throw InputError(v->location(), path + ": must be >= " + std::to_string(f.min));
    if (value > f.max)
      throw InputError(v->location(), path + ": must be <= " + std::to_string(f.max));
    *f.target = value * f.scale;
  }
}

void read_int(const ConfigNode& root, const char* section, const char* key, int* target, int min, int max) {
  const ConfigNode* node = root.find(section);
  if (!node) return;
  if (const ConfigNode* v = node->find(key)) {
    const std::string path = std::string("robot.") + section + "." + key;
    const long long value = v->as_int(path);
    if (value < min) throw InputError(v->location(), path + ": must be >= " + std::to_string(min));
    if (value > max) throw InputError(v->location(), path + ": must be <= " + std::to_string(max));
    *target = static_cast<int>(value);
  }
}

}  // namespace

RobotModel RobotModel::from_config(const ConfigNode& root) {
  RobotModel r;
  if (root.is_null()) return r;
  root.require_only({"name", "base", "odometry", "laser", "imu", "sonar"}, "robot");
  if (const ConfigNode* n = root.find("name")) r.name = n->as_string("robot.name");
  constexpr double kNeg = -1e300;

  read_section(root, "base",
               {{"length", &r.base.length},
                {"width", &r.base.width},
                {"track_width", &r.base.track_width},
                {"wheel_base", &r.base.wheel_base},
                {"max_speed", &r.base.max_speed},
                {"max_turn_rate_deg", &r.base.max_turn_rate, kDeg},
                {"max_accel", &r.base.max_accel},
                {"max_turn_accel_deg", &r.base.max_turn_accel, kDeg}});
  read_section(root, "odometry",
               {{"rate_hz", &r.odometry.rate_hz, 1.0, 0.0, 10000.0},
                {"distance_noise", &r.odometry.distance_noise},
                {"turn_slip", &r.odometry.turn_slip},
                {"turn_slip_noise", &r.odometry.turn_slip_noise},
                {"incline_slip", &r.odometry.incline_slip},
                {"slide_slope_deg", &r.odometry.slide_slope, kDeg},
                {"slide_rate", &r.odometry.slide_rate},
                {"straight_heading_noise", &r.odometry.straight_heading_noise}});
  double laser_yaw_deg = r.laser.mount.yaw / kDeg, fov_deg = r.laser.fov / kDeg;
  read_section(root, "laser",
               {{"x", &r.laser.mount.x, 1.0, kNeg},
                {"y", &r.laser.mount.y, 1.0, kNeg},
                {"z", &r.laser.mount.z},
                {"yaw_deg", &laser_yaw_deg, 1.0, kNeg},
                {"beams", nullptr},
                {"fov_deg", &fov_deg, 1.0, 0.0, 360.0},
                {"rate_hz", &r.laser.rate_hz, 1.0, 0.0, 1000.0},
                {"range_min", &r.laser.range_min},
                {"range_max", &r.laser.range_max},
                {"range_noise", &r.laser.range_noise},
                {"latency", &r.laser.latency}});
  r.laser.mount.yaw = laser_yaw_deg * kDeg;
  r.laser.fov = fov_deg * kDeg;
  // A planar laser has a few thousand beams at most; ten million would
  // never finish a scan.
  read_int(root, "laser", "beams", &r.laser.beams, 2, 100000);
  double erection_deg_per_min = r.imu.erection_rate / kDeg * 60.0;
  read_section(root, "imu",
               {{"period", &r.imu.period, 1.0, 1e-4},
                {"gyro_noise", &r.imu.gyro_noise},
                {"gyro_bias", &r.imu.gyro_bias},
                {"tilt_noise", &r.imu.tilt_noise},
                {"erection_rate_deg_per_min", &erection_deg_per_min},
                {"tilt_drift", &r.imu.tilt_drift}});
  r.imu.erection_rate = erection_deg_per_min * kDeg / 60.0;
  read_section(root, "sonar",
               {{"count", nullptr},
                {"cone_deg", &r.sonar.cone, kDeg},
                {"range_max", &r.sonar.range_max},
                {"rate_hz", &r.sonar.rate_hz},
                {"mount_height", &r.sonar.mount_height},
                {"range_noise", &r.sonar.range_noise}});
  read_int(root, "sonar", "count", &r.sonar.count, 0, 64);

  auto positive = [&](double v, const char* what) {
    if (!(v > 0)) throw InputError(root.location(), std::string("robot.") + what + ": must be > 0");
  };
  positive(r.laser.rate_hz, "laser.rate_hz");
  positive(r.laser.range_max, "laser.range_max");
  positive(r.laser.fov, "laser.fov_deg");
  if (!(r.laser.range_min < r.laser.range_max))
    throw InputError(root.location(), "robot.laser: range_min must be below range_max");
  positive(r.imu.period, "imu.period");
  positive(r.odometry.rate_hz, "odometry.rate_hz");
  positive(r.base.max_speed, "base.max_speed");
  if (r.sonar.count > 0) positive(r.sonar.rate_hz, "sonar.rate_hz");
  return r;
}

MountPose RobotModel::sonar_mount(int i) const {
  // Evenly spaced directions; each sonar sits where its direction leaves the
  // footprint rectangle.
  const double yaw = 2.0 * M_PI * i / std::max(1, sonar.count);
  const double hx = base.length / 2, hy = base.width / 2;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double tx = std::abs(c) > 1e-9 ? hx / std::abs(c) : 1e300;
  const double ty = std::abs(s) > 1e-9 ? hy / std::abs(s) : 1e300;
  const double t = std::min(tx, ty);
  return MountPose{t * c, t * s, sonar.mount_height, std::atan2(s, c)};
}

}  // namespace wallslam::core
