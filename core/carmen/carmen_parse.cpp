#include "carmen_parse.hpp"

#include <cmath>
#include <limits>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::carmen {

namespace {

constexpr float kNoReturn = std::numeric_limits<float>::infinity();
constexpr float kBadRange = std::numeric_limits<float>::quiet_NaN();

// Fields that may end a line after the ipc timestamp: hostname, logger timestamp.
constexpr std::size_t kOptionalTail = 2;

struct RawTime {
  double seconds = kNoTime;
  double resolution = kNoTime;
};

// The ipc timestamp at field i, or the logger timestamp (i + 2) when the
// ipc one is not a number.
RawTime read_time(const LineFields& f, std::size_t i) {
  for (const std::size_t at : {i, i + 2}) {
    if (at >= f.size()) continue;
    if (const auto t = parse_number(f[at])) return {*t, printed_resolution(f[at])};
  }
  const std::string logger = i + 2 < f.size() ? " nor is the logger timestamp '" + std::string(f[i + 2]) + "'" : "";
  f.fail("timestamp '" + std::string(f[i]) + "' is not a number" + logger);
}

// A line holds `fixed` fields up to and including the ipc timestamp, maybe
// followed by hostname and logger timestamp; `shape` names them for errors.
void require_shape(const LineFields& f, std::size_t fixed, const std::string& shape) {
  if (f.size() < fixed || f.size() > fixed + kOptionalTail)
    f.fail("expected " + std::to_string(fixed) + " to " + std::to_string(fixed + kOptionalTail) +
           " fields (" + shape + "), the line has " + std::to_string(f.size()));
}

// As require_shape, for lines whose length follows from counts in them.
void require_counted_shape(const LineFields& f, std::size_t fixed, const std::string& counts) {
  if (f.size() < fixed || f.size() > fixed + kOptionalTail)
    f.fail(counts + " does not fit the line: that needs " + std::to_string(fixed) + " to " +
           std::to_string(fixed + kOptionalTail) + " fields, the line has " + std::to_string(f.size()));
}

PlanarPose read_pose(const LineFields& f, std::size_t i, const std::string& name) {
  return {f.number(i, name + " x"), f.number(i + 1, name + " y"), f.number(i + 2, name + " theta")};
}

// Ranges at or beyond the max range are "no return" (+inf); negative, zero
// and NaN readings are bad (NaN).
std::vector<float> read_ranges(const LineFields& f, std::size_t first, int n, double max_range) {
  std::vector<float> ranges(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double r = f.number(first + static_cast<std::size_t>(k), "range " + std::to_string(k + 1));
    float& out = ranges[static_cast<std::size_t>(k)];
    if (std::isnan(r) || r <= 0) out = kBadRange;
    else if (r >= max_range) out = kNoReturn;
    else out = static_cast<float>(r);
  }
  return ranges;
}

double positive_or(double value, double fallback) { return std::isfinite(value) && value > 0 ? value : fallback; }

LaserSide side_of(std::string_view type) {
  return type == "RLASER" || type == "RAWLASER2" || type == "ROBOTLASER2" ? LaserSide::rear : LaserSide::front;
}

void apply_overrides(SensorOffset& mount, LaserSide side, const CarmenReadOptions& options) {
  mount.z = options.laser_height;
  if (side != LaserSide::front) return;
  if (options.laser_x) mount.x = *options.laser_x;
  if (options.laser_y) mount.y = *options.laser_y;
  if (options.laser_yaw) mount.yaw = *options.laser_yaw;
  if (options.laser_x || options.laser_y || options.laser_yaw) mount.stated = true;
}

double flaser_max_range(LaserSide side, const LaserParams& params, const CarmenReadOptions& options) {
  if (options.max_range) return *options.max_range;
  return params.max_range(side).value_or(options.max_range_default);
}

// The fan and mount a FLASER-style scan (ranges only) takes from PARAMs.
LaserScan scan_from_params(std::string type, int beams, const LaserParams& params,
                           const CarmenReadOptions& options) {
  const LaserSide side = side_of(type);
  LaserScan s;
  s.type = std::move(type);
  const BeamFan fan = params.fan(side, beams);
  s.angle_min = fan.angle_min;
  s.angle_increment = fan.angle_increment;
  s.max_range = flaser_max_range(side, params, options);
  s.sensor_offset = params.mount(side);
  apply_overrides(s.sensor_offset, side, options);
  return s;
}

// The part RAWLASER and ROBOTLASER share, up to the remissions; returns the
// index of the field after them.
std::size_t read_raw_laser_part(const LineFields& f, LaserScan& s, double max_range_default,
                                const CarmenReadOptions& options, std::size_t tail_fields) {
  if (f.size() < 10) f.fail("too few fields: expected laser_type start_angle fov angular_resolution "
                            "max_range accuracy remission_mode n ranges.. nrem remissions.. ...");
  s.angle_min = f.number(2, "start_angle");
  f.number(3, "fov");
  s.angle_increment = f.number(4, "angular_resolution");
  s.max_range = options.max_range.value_or(positive_or(f.number(5, "max_range"), max_range_default));
  f.number(6, "accuracy");
  const int n = f.count(8, "range count");
  const std::size_t remission_count_at = 9 + static_cast<std::size_t>(n);
  if (remission_count_at >= f.size())
    require_counted_shape(f, remission_count_at + 1 + tail_fields, "range count " + std::to_string(n));
  const int nrem = f.count(remission_count_at, "remission count");
  const std::size_t after = remission_count_at + 1 + static_cast<std::size_t>(nrem);
  require_counted_shape(f, after + tail_fields,
                        "range count " + std::to_string(n) + " with remission count " + std::to_string(nrem));
  s.ranges = read_ranges(f, 9, n, s.max_range);
  return after;
}

}  // namespace

bool is_carmen_odometry(std::string_view type) { return type == "ODOM"; }

bool is_carmen_laser(std::string_view type) {
  return type == "FLASER" || type == "RLASER" || type == "RAWLASER1" || type == "RAWLASER2" ||
         type == "RAWLASER3" || type == "RAWLASER4" || type == "ROBOTLASER1" || type == "ROBOTLASER2";
}

Odometry parse_odom(const LineFields& f) {
  require_shape(f, 8, "ODOM x y theta tv rv accel timestamp [hostname logger_timestamp]");
  Odometry o;
  o.x = f.number(1, "x");
  o.y = f.number(2, "y");
  o.theta = f.number(3, "theta");
  o.tv = f.number(4, "tv");
  o.rv = f.number(5, "rv");
  f.number(6, "accel");
  const RawTime t = read_time(f, 7);
  o.raw_time = t.seconds;
  o.raw_time_resolution = t.resolution;
  o.line = f.where().line;
  return o;
}

LaserScan parse_flaser(const LineFields& f, const LaserParams& params, const CarmenReadOptions& options) {
  const int n = f.count(1, "range count");
  const std::size_t pose_at = 2 + static_cast<std::size_t>(n);
  require_counted_shape(f, pose_at + 7, "range count " + std::to_string(n));
  LaserScan s = scan_from_params(std::string(f.type()), n, params, options);
  s.ranges = read_ranges(f, 2, n, s.max_range);
  s.reference_pose = read_pose(f, pose_at, "pose");
  s.odometry_pose = read_pose(f, pose_at + 3, "odometry");
  const RawTime t = read_time(f, pose_at + 6);
  s.raw_time = t.seconds;
  s.raw_time_resolution = t.resolution;
  s.line = f.where().line;
  return s;
}

LaserScan parse_rawlaser(const LineFields& f, const LaserParams& params, const CarmenReadOptions& options) {
  const LaserSide side = side_of(f.type());
  LaserScan s;
  s.type = std::string(f.type());
  const std::size_t after = read_raw_laser_part(f, s, flaser_max_range(side, params, options), options, 1);
  // RAWLASER1 is CARMEN's front laser and RAWLASER2 its rear one; 3 and 4
  // have no mount parameters.
  if (s.type == "RAWLASER1" || s.type == "RAWLASER2") s.sensor_offset = params.mount(side);
  // The front-laser overrides are for RAWLASER1 only; the others get the height.
  apply_overrides(s.sensor_offset, s.type == "RAWLASER1" ? LaserSide::front : LaserSide::rear, options);
  const RawTime t = read_time(f, after);
  s.raw_time = t.seconds;
  s.raw_time_resolution = t.resolution;
  s.line = f.where().line;
  return s;
}

LaserScan parse_robotlaser(const LineFields& f, const CarmenReadOptions& options) {
  const LaserSide side = side_of(f.type());
  LaserScan s;
  s.type = std::string(f.type());
  const std::size_t after = read_raw_laser_part(f, s, options.max_range_default, options, 12);
  const PlanarPose laser = read_pose(f, after, "laser pose");
  const PlanarPose robot = read_pose(f, after + 3, "robot pose");
  s.tv = f.number(after + 6, "tv");
  s.rv = f.number(after + 7, "rv");
  f.number(after + 8, "forward_safety");
  f.number(after + 9, "side_safety");
  f.number(after + 10, "turn_axis");
  // The mount is where the laser pose sits in the robot pose's frame.
  const double c = std::cos(robot.theta), sn = std::sin(robot.theta);
  const double dx = laser.x - robot.x, dy = laser.y - robot.y;
  s.sensor_offset = {c * dx + sn * dy, -sn * dx + c * dy, 0.0, geometry::wrap_angle(laser.theta - robot.theta), true};
  apply_overrides(s.sensor_offset, side, options);
  s.reference_pose = laser;
  s.odometry_pose = robot;
  const RawTime t = read_time(f, after + 11);
  s.raw_time = t.seconds;
  s.raw_time_resolution = t.resolution;
  s.line = f.where().line;
  return s;
}

void parse_param(const LineFields& f, LaserParams& params) {
  if (f.size() < 2) f.fail("expected PARAM name value timestamp [hostname logger_timestamp]");
  const std::string_view name = f[1];
  if (!LaserParams::is_used(name)) return;
  params.set(name, f.number(2, std::string(name) + " value"));
}

Odometry parse_dpslam_odometry(const LineFields& f) {
  if (f.size() != 4) f.fail("expected 'Odometry x y theta', the line has " + std::to_string(f.size()) + " fields");
  Odometry o;
  o.x = f.number(1, "x");
  o.y = f.number(2, "y");
  o.theta = f.number(3, "theta");
  o.line = f.where().line;
  return o;
}

LaserScan parse_dpslam_laser(const LineFields& f, const LaserParams& params, const CarmenReadOptions& options) {
  const int n = f.count(1, "range count");
  if (f.size() != 2 + static_cast<std::size_t>(n))
    f.fail("range count " + std::to_string(n) + " does not fit the line: that needs " + std::to_string(2 + n) +
           " fields, the line has " + std::to_string(f.size()));
  LaserScan s = scan_from_params("Laser", n, params, options);
  s.ranges = read_ranges(f, 2, n, s.max_range);
  s.line = f.where().line;
  return s;
}

}  // namespace wallslam::carmen
