// The CARMEN / DP-SLAM log reader, its timeline (time repair) and the
// odometry noise model, on small hand-made logs written to a temp folder.

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "carmen_log.hpp"
#include "carmen_timeline.hpp"
#include "laser_mount.hpp"
#include "odometry_noise.hpp"
#include "wallslam/clock.hpp"
#include "wallslam/error.hpp"

using namespace wallslam::carmen;
namespace fs = std::filesystem;
namespace msgs = wallslam::core::msgs;
using wallslam::core::InputError;
using wallslam::core::kSimulationEpochUtime;

namespace {

constexpr double kPi = std::numbers::pi;

// The message of the InputError that `parse` throws, empty when it throws none.
std::string input_error(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// Each spec's error message holds its fragment.
void expect_errors(const std::function<std::string(const std::string&)>& error,
                   const std::vector<std::pair<std::string, std::string>>& spec_and_fragment) {
  for (const auto& [spec, fragment] : spec_and_fragment)
    EXPECT_NE(error(spec).find(fragment), std::string::npos) << spec << ": " << error(spec);
}

// A fresh folder per test, removed afterwards.
class CarmenLog : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("wallslam_carmen_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path write_gzip(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    gzFile f = gzopen(p.c_str(), "wb");
    EXPECT_NE(f, nullptr);
    EXPECT_EQ(gzwrite(f, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    gzclose(f);
    return p;
  }
  // The gzip file cut to `keep` of its bytes.
  static void cut(const fs::path& p, double keep) {
    std::ifstream in(p, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    bytes.resize(static_cast<std::size_t>(static_cast<double>(bytes.size()) * keep));
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  }

  // What zlib still decompresses from a damaged file.
  static std::string recoverable_text(const fs::path& p) {
    std::string text;
    gzFile f = gzopen(p.c_str(), "rb");
    char buffer[4096];
    int n = 0;
    while ((n = gzread(f, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
    gzclose(f);
    return text;
  }

  fs::path dir_;
};

std::string repeat(const std::string& value, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + value;
  return s;
}

std::string flaser(int n, const std::string& ranges, const std::string& pose, const std::string& odometry,
                   const std::string& time, const std::string& type = "FLASER") {
  return type + " " + std::to_string(n) + " " + ranges + " " + pose + " " + odometry + " " + time + " host " + time +
         "\n";
}

std::string flaser_at(double x, double time, int n = 3) {
  const std::string pose = std::to_string(x) + " 0 0";
  return flaser(n, repeat("1.5", n), pose, pose, std::to_string(time));
}

std::string odom(double x, const std::string& time) {
  return "ODOM " + std::to_string(x) + " 0 0 0 0 0 " + time + " host " + time + "\n";
}
std::string odom(double x, double time) { return odom(x, std::to_string(time)); }

struct ReadResult {
  std::vector<Record> records;
  ReadStats stats;
  LogFormat format = LogFormat::unknown;
  bool truncated = false;
  std::string truncation;
};

ReadResult read_all(const fs::path& p, CarmenReadOptions options = {}) {
  CarmenLogReader reader(p, options);
  ReadResult r;
  Record record;
  while (reader.next(record)) r.records.push_back(record);
  r.stats = reader.stats();
  r.format = reader.format();
  r.truncated = reader.truncated();
  r.truncation = reader.truncation();
  return r;
}

std::vector<LaserScan> scans_of(const ReadResult& r) {
  std::vector<LaserScan> scans;
  for (const Record& rec : r.records)
    if (const auto* s = std::get_if<LaserScan>(&rec)) scans.push_back(*s);
  return scans;
}

LaserScan only_scan(const fs::path& p, CarmenReadOptions options = {}) {
  const auto scans = scans_of(read_all(p, options));
  EXPECT_EQ(scans.size(), 1u);
  return scans.empty() ? LaserScan{} : scans.front();
}

std::string error_of(const fs::path& p) {
  try {
    read_all(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Timeline timeline_of(const fs::path& p, TimelineOptions options = {}, CarmenReadOptions read = {}) {
  CarmenLogReader reader(p, read);
  return build_timeline(reader, options);
}

// Seconds since the epoch of the events of one kind, in order.
template <class Msg>
std::vector<double> seconds_of(const Timeline& t) {
  std::vector<double> s;
  for (const Event& e : t.events)
    if (std::holds_alternative<Msg>(e.message)) s.push_back(static_cast<double>(e.utime - kSimulationEpochUtime) / 1e6);
  return s;
}

}  // namespace

// ---------------------------------------------------------------- records

TEST_F(CarmenLog, OdomReadsPoseVelocitiesTimeAndLine) {
  const auto r = read_all(write("a.log", "# comment\n\nODOM 1.5 -2 0.25 0.3 -0.1 0 12.5 host 12.75\n"));
  ASSERT_EQ(r.records.size(), 1u);
  const auto& o = std::get<Odometry>(r.records[0]);
  EXPECT_DOUBLE_EQ(o.x, 1.5);
  EXPECT_DOUBLE_EQ(o.y, -2);
  EXPECT_DOUBLE_EQ(o.theta, 0.25);
  EXPECT_DOUBLE_EQ(o.tv, 0.3);
  EXPECT_DOUBLE_EQ(o.rv, -0.1);
  EXPECT_DOUBLE_EQ(o.raw_time, 12.5);
  EXPECT_DOUBLE_EQ(o.raw_time_resolution, 0.1);
  EXPECT_EQ(o.line, 3);
  EXPECT_EQ(r.format, LogFormat::carmen);
}

TEST_F(CarmenLog, RawTimeFallsBackToTheLoggerTimestamp) {
  const auto r = read_all(write("a.log", "ODOM 1 2 3 0 0 0 garbage host 7.5\n"));
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<Odometry>(r.records[0]).raw_time, 7.5);
}

TEST_F(CarmenLog, PrintedResolutionTellsRoundedTimes) {
  const auto r = read_all(write("a.log", "ODOM 0 0 0 0 0 0 1.13486e+09 h 1.13486e+09\nODOM 0 0 0 0 0 0 21.0199 h 0\n"));
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<Odometry>(r.records[0]).raw_time_resolution, 1e4);
  EXPECT_DOUBLE_EQ(std::get<Odometry>(r.records[1]).raw_time_resolution, 1e-4);
}

TEST_F(CarmenLog, FlaserWithoutParamsSpansPiWhateverTheBeamCount) {
  for (const int n : {180, 181, 361}) {
    const auto s = only_scan(write("a" + std::to_string(n) + ".log", flaser(n, repeat("2", n), "1 2 0.5", "3 4 0.6", "9.5")));
    ASSERT_EQ(s.ranges.size(), static_cast<std::size_t>(n));
    EXPECT_NEAR(s.angle_min, -kPi / 2, 1e-12) << n;
    EXPECT_NEAR(s.angle_increment, kPi / (n - 1), 1e-12) << n;
    EXPECT_NEAR(s.angle_min + (n - 1) * s.angle_increment, kPi / 2, 1e-12) << n;
    EXPECT_EQ(s.type, "FLASER");
    ASSERT_TRUE(s.reference_pose && s.odometry_pose);
    EXPECT_DOUBLE_EQ(s.reference_pose->x, 1);
    EXPECT_DOUBLE_EQ(s.reference_pose->theta, 0.5);
    EXPECT_DOUBLE_EQ(s.odometry_pose->y, 4);
    EXPECT_DOUBLE_EQ(s.odometry_pose->theta, 0.6);
    EXPECT_DOUBLE_EQ(s.raw_time, 9.5);
    EXPECT_FLOAT_EQ(s.ranges[7], 2.0f);
  }
}

TEST_F(CarmenLog, FlaserFovComesFromTheFovParamInRadiansOrDegrees) {
  const auto rad = only_scan(write("r.log", "PARAM laser_front_laser_fov 3.14159 h 0\n" + flaser(361, repeat("2", 361), "0 0 0", "0 0 0", "1")));
  EXPECT_NEAR(rad.angle_increment, 3.14159 / 360, 1e-12);
  EXPECT_NEAR(rad.angle_min, -3.14159 / 2, 1e-12);
  const auto deg = only_scan(write("d.log", "PARAM laser_front_laser_fov 100 h 0\n" + flaser(101, repeat("2", 101), "0 0 0", "0 0 0", "1")));
  EXPECT_NEAR(deg.angle_increment, kPi / 180, 1e-12);
  EXPECT_NEAR(deg.angle_min, -50 * kPi / 180, 1e-12);
}

TEST_F(CarmenLog, FlaserFovFollowsTheResolutionParamWhenNoFovIsGiven) {
  // freiburg: 360 beams at 0.5 deg are 179.5 deg, not 180.
  const auto s = only_scan(write("a.log", "PARAM laser_front_laser_resolution 0.5 h 0\n" + flaser(360, repeat("2", 360), "0 0 0", "0 0 0", "1")));
  EXPECT_NEAR(s.angle_increment, 0.5 * kPi / 180, 1e-12);
  EXPECT_NEAR(s.angle_min, -179.5 / 2 * kPi / 180, 1e-12);
}

TEST_F(CarmenLog, FrontMountComesFromParamsAndOptions) {
  const std::string params =
      "PARAM robot_frontlaser_offset 0.2 h 0\nPARAM robot_frontlaser_side_offset -0.1 h 0\n"
      "PARAM robot_frontlaser_angular_offset 0.05 h 0\n";
  const auto p = write("a.log", params + flaser(3, "1 1 1", "0 0 0", "0 0 0", "1"));
  CarmenReadOptions options;
  options.laser_height = 0.35;
  const auto s = only_scan(p, options);
  EXPECT_DOUBLE_EQ(s.sensor_offset.x, 0.2);
  EXPECT_DOUBLE_EQ(s.sensor_offset.y, -0.1);
  EXPECT_DOUBLE_EQ(s.sensor_offset.z, 0.35);
  EXPECT_DOUBLE_EQ(s.sensor_offset.yaw, 0.05);
  options.laser_x = 0.5;
  options.laser_yaw = 0.0;
  const auto o = only_scan(p, options);
  EXPECT_DOUBLE_EQ(o.sensor_offset.x, 0.5);
  EXPECT_DOUBLE_EQ(o.sensor_offset.y, -0.1);
  EXPECT_DOUBLE_EQ(o.sensor_offset.yaw, 0.0);
}

TEST_F(CarmenLog, ALaserMountGivenByTheUserPlacesADpSlamLaser) {
  // DP-SLAM logs say nothing of the mount: the laser is at the centre
  // unless the user says where it is.
  const auto p = write("loop.log", "Odometry 0 0 0\nLaser 3 1 1 1\n");
  EXPECT_DOUBLE_EQ(only_scan(p).sensor_offset.x, 0.0);
  CarmenReadOptions options;
  options.laser_height = 0.3;
  apply_laser_mount(" 0.4, -0.1 ,90", options, "--laser-mount");
  const auto s = only_scan(p, options);
  EXPECT_DOUBLE_EQ(s.sensor_offset.x, 0.4);
  EXPECT_DOUBLE_EQ(s.sensor_offset.y, -0.1);
  EXPECT_DOUBLE_EQ(s.sensor_offset.z, 0.3);
  EXPECT_NEAR(s.sensor_offset.yaw, kPi / 2, 1e-12);
  // Empty: the log's mount (PARAMs) stays.
  CarmenReadOptions untouched;
  apply_laser_mount("", untouched, "--laser-mount");
  EXPECT_FALSE(untouched.laser_x || untouched.laser_y || untouched.laser_yaw);
}

TEST(LaserMount, BadSpecsNameTheFlagAndWhatWasExpected) {
  const auto error = [](const std::string& spec) {
    CarmenReadOptions options;
    return input_error([&] { apply_laser_mount(spec, options, "--laser-mount"); });
  };
  expect_errors(error, {{"0.4,0", "--laser-mount: '0.4,0' has 2 fields, not 3; expected X,Y,YAW_DEG"},
                        {"0.4,0,0,1", "has 4 fields"},
                        {"a,0,0", "'a' is not a number"},
                        {"0,nan,0", "'nan' is not a number"},
                        {"0,,0", "'' is not a number"},
                        {"11,0,0", "'11' is out of range"},
                        {"0,0,181", "'181' is out of range"}});
  EXPECT_EQ(error("-10,10,-180"), "");
}

TEST_F(CarmenLog, RearLaserLooksBackwards) {
  // Classic CARMEN: the rear offset is a distance behind the centre.
  const auto classic = only_scan(write("c.log", "PARAM robot_rearlaser_offset 0.3 h 0\nPARAM robot_rearlaser_angular_offset 0.1 h 0\n" +
                                                    flaser(3, "1 1 1", "0 0 0", "0 0 0", "1", "RLASER")));
  EXPECT_EQ(classic.type, "RLASER");
  EXPECT_DOUBLE_EQ(classic.sensor_offset.x, -0.3);
  EXPECT_NEAR(classic.sensor_offset.yaw, -kPi + 0.1, 1e-12);  // pi + 0.1, wrapped
  // CARMEN 0.7: the angular offset is the whole yaw already.
  const auto full = only_scan(write("f.log", "PARAM robot_rearlaser_offset -0.3 h 0\nPARAM robot_rearlaser_angular_offset 3.14159 h 0\n" +
                                                 flaser(3, "1 1 1", "0 0 0", "0 0 0", "1", "RLASER")));
  EXPECT_DOUBLE_EQ(full.sensor_offset.x, -0.3);
  EXPECT_NEAR(full.sensor_offset.yaw, 3.14159, 1e-12);
  const auto plain = only_scan(write("p.log", flaser(3, "1 1 1", "0 0 0", "0 0 0", "1", "RLASER")));
  EXPECT_NEAR(std::abs(plain.sensor_offset.yaw), kPi, 1e-12);
}

TEST_F(CarmenLog, RangesAtOrBeyondMaxAreNoReturnAndNegativeOrNanAreBad) {
  const auto r = read_all(write("a.log", flaser(6, "1.0 81.9 81.91 -1 nan 0", "0 0 0", "0 0 0", "1")));
  const auto s = scans_of(r).at(0);
  EXPECT_DOUBLE_EQ(s.max_range, 81.9);
  EXPECT_FLOAT_EQ(s.ranges[0], 1.0f);
  EXPECT_TRUE(std::isinf(s.ranges[1]) && s.ranges[1] > 0);
  EXPECT_TRUE(std::isinf(s.ranges[2]));
  EXPECT_TRUE(std::isnan(s.ranges[3]));
  EXPECT_TRUE(std::isnan(s.ranges[4]));
  EXPECT_TRUE(std::isnan(s.ranges[5]));
  EXPECT_EQ(r.stats.no_return_ranges, 2);
  EXPECT_EQ(r.stats.bad_ranges, 3);
}

TEST_F(CarmenLog, MaxRangeFromParamsOrOptions) {
  const std::string scan = flaser(3, "9 49.9 50", "0 0 0", "0 0 0", "1");
  const auto robot = only_scan(write("r.log", "PARAM robot_front_laser_max 50 h 0\n" + scan));
  EXPECT_DOUBLE_EQ(robot.max_range, 50);
  EXPECT_FLOAT_EQ(robot.ranges[1], 49.9f);
  EXPECT_TRUE(std::isinf(robot.ranges[2]));
  const auto laser = only_scan(write("l.log", "PARAM robot_front_laser_max 50 h 0\nPARAM laser_front_laser_max_range 8 h 0\n" + scan));
  EXPECT_DOUBLE_EQ(laser.max_range, 8);
  EXPECT_TRUE(std::isinf(laser.ranges[0]));
  CarmenReadOptions options;
  options.max_range_default = 20;
  EXPECT_DOUBLE_EQ(only_scan(write("d.log", scan), options).max_range, 20);
  options.max_range = 5;
  EXPECT_DOUBLE_EQ(only_scan(write("o.log", "PARAM robot_front_laser_max 50 h 0\n" + scan), options).max_range, 5);
}

TEST_F(CarmenLog, RawLaserTakesItsGeometryFromTheRecord) {
  const auto s = only_scan(write("a.log", "PARAM robot_frontlaser_offset 0.1 h 0\n"
                                          "RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 5 1 2 31 4 -5 2 77 78 42.25 host 42.5\n"));
  EXPECT_EQ(s.type, "RAWLASER1");
  EXPECT_DOUBLE_EQ(s.angle_min, -1.5);
  EXPECT_DOUBLE_EQ(s.angle_increment, 0.75);
  EXPECT_DOUBLE_EQ(s.max_range, 30);
  ASSERT_EQ(s.ranges.size(), 5u);
  EXPECT_FLOAT_EQ(s.ranges[3], 4.0f);
  EXPECT_TRUE(std::isinf(s.ranges[2]));
  EXPECT_TRUE(std::isnan(s.ranges[4]));
  EXPECT_DOUBLE_EQ(s.sensor_offset.x, 0.1);
  EXPECT_FALSE(s.reference_pose || s.odometry_pose);
  EXPECT_DOUBLE_EQ(s.raw_time, 42.25);
}

TEST_F(CarmenLog, RobotLaserGivesLaserAndRobotPoses) {
  // Robot at (1, 2) facing +y; laser 0.2 m ahead of it: (1, 2.2).
  const auto s = only_scan(write("a.log", "ROBOTLASER1 0 -1.5708 3.1416 1.5708 50 0.01 0 3 1 2 3 0 "
                                          "1 2.2 1.5708 1 2 1.5708 0.4 0.1 0 0 1e6 5.5 host 5.6\n"));
  EXPECT_EQ(s.type, "ROBOTLASER1");
  EXPECT_NEAR(s.sensor_offset.x, 0.2, 1e-9);
  EXPECT_NEAR(s.sensor_offset.y, 0.0, 1e-5);
  EXPECT_NEAR(s.sensor_offset.yaw, 0.0, 1e-12);
  ASSERT_TRUE(s.reference_pose && s.odometry_pose);
  EXPECT_DOUBLE_EQ(s.reference_pose->y, 2.2);
  EXPECT_DOUBLE_EQ(s.odometry_pose->y, 2);
  EXPECT_DOUBLE_EQ(s.tv, 0.4);
  EXPECT_DOUBLE_EQ(s.rv, 0.1);
  EXPECT_DOUBLE_EQ(s.raw_time, 5.5);
}

TEST_F(CarmenLog, UnknownRecordTypesAreSkippedAndCounted) {
  const auto r = read_all(write("a.log", "NEFF 30\nSYNC x\nODOM 0 0 0 0 0 0 1 h 1\nNEFF 29\nTRUEPOS 1 2 3 4 5 6 7 h 7\n"
                                         "#PARAM robot_frontlaser_offset junk\n"));
  EXPECT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.stats.unknown.at("NEFF"), 2);
  EXPECT_EQ(r.stats.unknown.at("SYNC"), 1);
  EXPECT_EQ(r.stats.unknown.at("TRUEPOS"), 1);
}

TEST_F(CarmenLog, TheScanPoseEchoAndZeroResetsAreNotOdometryReadings) {
  const std::string log = odom(0, 0.5) +           // standstill at the origin: a reading
                          odom(1, 1.0) + flaser_at(1.25, 1.0) +
                          "ODOM 1.250000 0 0 0 0 0 0 pippo 0\n"  // the SLAM's echo of the scan pose
                          "NEFF 30\n" + odom(1.5, 1.5) +
                          "ODOM 0 0 0 0 0 0 0 h 0\n" +             // zero reset
                          odom(1.75, 2.0);
  const auto r = read_all(write("a.log", log));
  EXPECT_EQ(r.stats.reset_odometry_dropped, 2);
  std::vector<double> xs;
  for (const Record& rec : r.records)
    if (const auto* o = std::get_if<Odometry>(&rec)) xs.push_back(o->x);
  EXPECT_EQ(xs, (std::vector<double>{0, 1, 1.5, 1.75}));
}

TEST_F(CarmenLog, MalformedLinesNameFileLineAndField) {
  std::string ranges = repeat("1", 11) + " abc " + repeat("1", 168);
  const std::string bad_range = error_of(write("aces.log", "PARAM robot_use_laser on h 0\n\n" + flaser(180, ranges, "0 0 0", "0 0 0", "1")));
  EXPECT_NE(bad_range.find("aces.log:3: FLASER: range 12 'abc' is not a number"), std::string::npos) << bad_range;

  const std::string bad_count = error_of(write("b.log", "FLASER 180 1 2 3 0 0 0 0 0 0 1 h 1\n"));
  EXPECT_NE(bad_count.find("b.log:1: FLASER: range count 180 does not fit the line"), std::string::npos) << bad_count;

  const std::string short_odom = error_of(write("c.log", "ODOM 1 2 3\n"));
  EXPECT_NE(short_odom.find("c.log:1: ODOM: expected 8 to 10 fields"), std::string::npos) << short_odom;

  const std::string bad_pose = error_of(write("d.log", "ODOM 1 y 3 0 0 0 1 h 1\n"));
  EXPECT_NE(bad_pose.find("d.log:1: ODOM: y 'y' is not a number"), std::string::npos) << bad_pose;

  const std::string bad_param = error_of(write("e.log", "PARAM robot_frontlaser_offset far h 0\n"));
  EXPECT_NE(bad_param.find("e.log:1: PARAM: robot_frontlaser_offset value 'far' is not a number"), std::string::npos)
      << bad_param;

  const std::string bad_time = error_of(write("f.log", "ODOM 1 2 3 0 0 0 t h u\n"));
  EXPECT_NE(bad_time.find("f.log:1: ODOM: timestamp 't' is not a number"), std::string::npos) << bad_time;

  const std::string bad_rawlaser = error_of(write("g.log", "RAWLASER1 0 -1.5 3.0 0.75 30 0.01 0 5 1 2 3 4 5 9 1 1 h 1\n"));
  EXPECT_NE(bad_rawlaser.find("g.log:1: RAWLASER1: range count 5 with remission count 9 does not fit"), std::string::npos)
      << bad_rawlaser;
}

TEST_F(CarmenLog, GzipLogsReadLikePlainOnes) {
  std::string log;
  for (int i = 0; i < 50; ++i) log += odom(i, 1.0 + i);
  const auto r = read_all(write_gzip("a.log.gz", log));
  EXPECT_EQ(r.records.size(), 50u);
  EXPECT_FALSE(r.truncated);
}

TEST_F(CarmenLog, TruncatedGzipKeepsTheRecordsBeforeTheCut) {
  std::string log;
  for (int i = 0; i < 3000; ++i) log += odom(i, 1.0 + i);
  const fs::path p = write_gzip("cut.log.gz", log);
  cut(p, 0.6);
  ReadResult r;
  ASSERT_NO_THROW(r = read_all(p));
  EXPECT_TRUE(r.truncated);
  EXPECT_NE(r.truncation.find("line"), std::string::npos) << r.truncation;
  ASSERT_GT(r.records.size(), 100u);
  ASSERT_LT(r.records.size(), 3000u);
  // Exactly the whole lines zlib can still recover; the cut one is dropped.
  const std::string prefix = recoverable_text(p);
  ASSERT_NE(prefix.back(), '\n') << "the cut should fall inside a line";
  EXPECT_EQ(r.records.size(), static_cast<std::size_t>(std::count(prefix.begin(), prefix.end(), '\n')));
  for (std::size_t i = 0; i < r.records.size(); ++i)
    ASSERT_DOUBLE_EQ(std::get<Odometry>(r.records[i]).x, static_cast<double>(i));  // no half line
  const Timeline t = timeline_of(p);
  EXPECT_TRUE(t.report.truncated);
  EXPECT_NE(t.report.summary().find("TRUNCATED"), std::string::npos);
}

TEST_F(CarmenLog, CorruptGzipStopsReadingWithoutAnError) {
  std::string log;
  for (int i = 0; i < 400; ++i) log += odom(i, 1.0 + i) + flaser_at(i + 0.5, 1.5 + i, 180);
  const fs::path p = write_gzip("bad.log.gz", log);
  std::string bytes;
  {
    std::ifstream in(p, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  for (std::size_t k = 0; k < 16; ++k) bytes[bytes.size() / 2 + k] = static_cast<char>(bytes[bytes.size() / 2 + k] ^ 0x5A);
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  ReadResult r;
  ASSERT_NO_THROW(r = read_all(p));
  EXPECT_TRUE(r.truncated);
  EXPECT_GT(r.records.size(), 10u);
  EXPECT_LT(r.records.size(), 800u);
}

TEST_F(CarmenLog, ReadsTheDpSlamFormat) {
  const auto p = write("loop.log", "Odometry -2.4 4.8 2.59\nLaser 3 0.64 0.65 0.66\nOdometry -2.5 4.9 2.6\nLaser 3 1 2 90\n");
  const auto r = read_all(p);
  EXPECT_EQ(r.format, LogFormat::dpslam);
  const auto scans = scans_of(r);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(r.records.size(), 2u);  // each Odometry became its Laser's odometry pose
  ASSERT_TRUE(scans[1].odometry_pose);
  EXPECT_DOUBLE_EQ(scans[1].odometry_pose->x, -2.5);
  EXPECT_NEAR(scans[0].angle_min, -kPi / 2, 1e-12);
  EXPECT_TRUE(std::isinf(scans[1].ranges[2]));
  EXPECT_TRUE(std::isnan(scans[0].raw_time));

  const Timeline t = timeline_of(p);
  EXPECT_TRUE(t.report.record_order);
  EXPECT_EQ(t.report.missing_times, 2);
  EXPECT_EQ(seconds_of<msgs::laser_scan_t>(t), (std::vector<double>{0.0, 0.2}));
  EXPECT_EQ(seconds_of<msgs::odometry_t>(t), (std::vector<double>{0.0, 0.2}));
}

// ---------------------------------------------------------------- timeline

TEST_F(CarmenLog, CleanTimesStartAtTheEpochAndScansGetOdometryFirst) {
  const auto t = timeline_of(write("a.log", odom(0, 100.0) + odom(0.1, 100.1) + flaser_at(0.2, 100.2) + odom(0.3, 100.3)));
  ASSERT_EQ(t.events.size(), 5u);
  EXPECT_EQ(t.events[0].utime, kSimulationEpochUtime);
  EXPECT_EQ(t.events[1].utime, kSimulationEpochUtime + 100000);
  const auto& scan_odometry = std::get<msgs::odometry_t>(t.events[2].message);
  EXPECT_EQ(t.events[2].source, "FLASER odometry");
  EXPECT_DOUBLE_EQ(scan_odometry.x, 0.2);
  EXPECT_EQ(t.events[2].utime, kSimulationEpochUtime + 200000);
  const auto& scan = std::get<msgs::laser_scan_t>(t.events[3].message);
  EXPECT_EQ(scan.utime, t.events[2].utime);
  EXPECT_EQ(scan.nranges, 3);
  EXPECT_EQ(t.events[4].utime, kSimulationEpochUtime + 300000);
  EXPECT_FALSE(t.report.record_order);
  EXPECT_EQ(t.report.mode(), "log times");
  EXPECT_NEAR(t.report.nominal_period, 0.1, 1e-9);
  for (std::size_t i = 1; i < t.events.size(); ++i) {
    if (std::holds_alternative<msgs::odometry_t>(t.events[i].message)) {
      EXPECT_GT(t.events[i].utime, t.events[i - 1].utime);
    }
  }
}

TEST_F(CarmenLog, TheScanPoseSupersedesOdometryOfTheSameInstant) {
  // The corrected logs' pattern: ODOM at the scan's time, the scan (corrected
  // pose), the echo with time 0, then odometry continuing from the scan pose.
  const auto t = timeline_of(write("a.log", odom(0.0, 10.0) + odom(0.9, 11.0) + flaser_at(1.0, 11.0) +
                                                "ODOM 1.000000 0 0 0 0 0 0 pippo 0\nNEFF 30\n" + odom(1.1, 12.0)));
  EXPECT_EQ(t.report.superseded_odometry, 1);
  EXPECT_EQ(t.report.reset_odometry_dropped, 1);
  EXPECT_EQ(t.report.zero_times, 0);
  std::vector<double> xs;
  for (const Event& e : t.events)
    if (const auto* o = std::get_if<msgs::odometry_t>(&e.message)) xs.push_back(o->x);
  EXPECT_EQ(xs, (std::vector<double>{0.0, 1.0, 1.1}));
  EXPECT_EQ(seconds_of<msgs::laser_scan_t>(t), (std::vector<double>{1.0}));
  EXPECT_EQ(t.report.reference_equals_odometry, 1);
}

TEST_F(CarmenLog, ZeroAndGarbageTimesAreSpreadBetweenAnchors) {
  const auto t = timeline_of(write("a.log", odom(0, 10.0) + odom(1, "0") + odom(2, "3.44361e-86") + odom(3, 13.0) +
                                                flaser_at(4, 14.0)));
  EXPECT_EQ(t.report.zero_times, 2);
  EXPECT_EQ(t.report.spread_times, 2);
  EXPECT_EQ(seconds_of<msgs::odometry_t>(t), (std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0}));
}

TEST_F(CarmenLog, DuplicatedTimesAreSpreadEvenly) {
  const auto t = timeline_of(write("a.log", odom(0, 10.0) + odom(1, 10.0) + odom(2, 10.0) + flaser_at(3, 10.75)));
  EXPECT_EQ(t.report.duplicated_times, 2);
  const auto s = seconds_of<msgs::odometry_t>(t);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(s[1], 0.25, 1e-9);
  EXPECT_NEAR(s[2], 0.5, 1e-9);
  EXPECT_NEAR(s[3], 0.75, 1e-9);
}

TEST_F(CarmenLog, BackwardsTimesAreSpreadBetweenTheirNeighbours) {
  const auto t = timeline_of(write("a.log", odom(0, 10.0) + odom(1, 11.0) + odom(2, 10.5) + flaser_at(3, 12.0)));
  EXPECT_EQ(t.report.backwards_times, 1);
  EXPECT_EQ(seconds_of<msgs::odometry_t>(t), (std::vector<double>{0.0, 1.0, 1.5, 2.0}));
}

TEST_F(CarmenLog, RecordsOutsideTheAnchorsAreSteppedAtTheNominalPeriod) {
  const auto t = timeline_of(write("a.log", odom(0, "0") + odom(1, 20.0) + odom(2, 20.5) + flaser_at(3, 21.0) + odom(4, "0")));
  EXPECT_EQ(t.report.stepped_times, 2);
  EXPECT_NEAR(t.report.nominal_period, 0.5, 1e-12);
  EXPECT_EQ(seconds_of<msgs::odometry_t>(t), (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0}));
}

TEST_F(CarmenLog, AnOutlierTimeDoesNotHijackTheTimeline) {
  std::string log;
  for (int i = 0; i < 20; ++i) log += (i == 10 ? odom(i, 5000.0) : odom(i, 10.0 + 0.1 * i)) + flaser_at(i, 10.05 + 0.1 * i);
  const auto t = timeline_of(write("a.log", log));
  EXPECT_EQ(t.report.outlier_times, 1);
  EXPECT_EQ(t.report.backwards_times, 0);
  EXPECT_FALSE(t.report.record_order);
  EXPECT_NEAR(t.report.duration, 1.95, 1e-9);
  const auto s = seconds_of<msgs::odometry_t>(t);
  EXPECT_NEAR(s.at(20), 1.0, 1e-9);  // odometry event 20 is ODOM 10, spread between scans 9 and 10
}

TEST_F(CarmenLog, AStrayFirstTimeIsAnOutlierToo) {
  std::string log = odom(0, 1.2e9);
  for (int i = 1; i < 10; ++i) log += flaser_at(i, 10.0 + 0.2 * i);
  const auto t = timeline_of(write("a.log", log));
  EXPECT_EQ(t.report.outlier_times, 1);
  EXPECT_NEAR(t.report.duration, 1.8, 1e-9);
}

TEST_F(CarmenLog, RoundedTimesAreNotUsableAndFallBackToRecordOrder) {
  std::string log;
  // csail-like odometry printed to 10^4 s, scans at time 0.
  for (int i = 0; i < 4; ++i) log += odom(i, "1.13486e+09") + flaser_at(i, 0);
  for (int i = 0; i < 4; ++i) log += odom(i, "1.13487e+09");
  const auto t = timeline_of(write("a.log", log));
  EXPECT_EQ(t.report.rounded_times, 8);
  EXPECT_EQ(t.report.rounded_runs, 5);  // 4 runs split by scans, then one of 4
  EXPECT_TRUE(t.report.record_order);
}

TEST_F(CarmenLog, BrokenScanTimesMeanRecordOrderAtTheDefaultRate) {
  // orebro: scans at time 0, odometry with garbage.
  std::string log = "ODOM 0 0 0 0 0 0 4.2 pippo 4.2\n";
  for (int i = 0; i < 5; ++i) log += flaser_at(i, 0) + odom(i + 0.5, 6.979 - i) + "NEFF 60\n";
  const auto t = timeline_of(write("a.log", log));
  EXPECT_TRUE(t.report.record_order);
  EXPECT_DOUBLE_EQ(t.report.rate_hz, 5.0);
  EXPECT_EQ(t.report.mode(), "record order at 5 Hz");
  const auto scans = seconds_of<msgs::laser_scan_t>(t);
  ASSERT_EQ(scans.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(scans[static_cast<std::size_t>(k)], 0.2 * (k + 1), 1e-9);  // one record leads
  const auto odometry = seconds_of<msgs::odometry_t>(t);
  EXPECT_NEAR(odometry.at(0), 0.0, 1e-12);   // the leading ODOM
  EXPECT_NEAR(odometry.at(2), 0.3, 1e-9);    // the ODOM between scans 0 and 1
}

TEST_F(CarmenLog, AForcedRateTimesByOrder) {
  const auto p = write("a.log", odom(0, 10.0) + flaser_at(1, 10.1) + odom(2, 10.2) + flaser_at(3, 10.3));
  TimelineOptions options;
  options.rate_hz = 10;
  const auto t = timeline_of(p, options);
  EXPECT_EQ(t.report.mode(), "record order at 10 Hz");
  const auto scans = seconds_of<msgs::laser_scan_t>(t);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_NEAR(scans[0], 0.1, 1e-9);
  EXPECT_NEAR(scans[1], 0.2, 1e-9);
  options.rate_hz = 0;
  EXPECT_THROW(timeline_of(p, options), InputError);
}

TEST_F(CarmenLog, ReferencePosesCarryTheRepairedScanTimes) {
  const auto t = timeline_of(write("a.log", flaser(3, "1 1 1", "5 6 0.5", "1 2 0.1", "10") + odom(1, 11.0) +
                                                flaser(3, "1 1 1", "7 8 0.6", "3 4 0.2", "0") + odom(2, 13.0) +
                                                flaser(3, "1 1 1", "9 9 0.7", "5 6 0.3", "14")));
  const auto trajectory = reference_trajectory(t.events);
  const auto scans = seconds_of<msgs::laser_scan_t>(t);
  ASSERT_EQ(trajectory.size(), 3u);
  ASSERT_EQ(scans.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(static_cast<double>(trajectory[k].utime - kSimulationEpochUtime) / 1e6, scans[k], 1e-12);
  EXPECT_NEAR(scans[1], 2.0, 1e-9);  // the zero-timed scan, spread between 11 and 13
  EXPECT_DOUBLE_EQ(trajectory[1].pose.x, 7);
  EXPECT_EQ(t.report.scans_with_reference, 3);
  EXPECT_EQ(t.report.reference_equals_odometry, 0);
}

TEST_F(CarmenLog, ReportSerialisesToJsonAndSummary) {
  const auto t = timeline_of(write("a.log", "NEFF 1\n" + odom(0, 1.0) + flaser(3, "1 90 -1", "0 0 0", "0 0 0", "1.5")));
  const nlohmann::json j = t.report.to_json();
  EXPECT_EQ(j["counts"]["records"], 2);
  EXPECT_EQ(j["counts"]["scans"], 1);
  EXPECT_EQ(j["counts"]["unknown_records"]["NEFF"], 1);
  EXPECT_EQ(j["ranges"]["no_return"], 1);
  EXPECT_EQ(j["ranges"]["bad"], 1);
  EXPECT_EQ(j["times"]["mode"], "log times");
  EXPECT_EQ(j["truncated"], false);
  EXPECT_EQ(j["format"], "CARMEN");
  const std::string summary = t.report.summary();
  EXPECT_NE(summary.find("log times"), std::string::npos) << summary;
  EXPECT_NE(summary.find("NEFF x1"), std::string::npos) << summary;
}

// ---------------------------------------------------------------- noise

namespace {

msgs::odometry_t pose_at(int64_t utime, double x, double y, double theta) {
  msgs::odometry_t m{};
  m.utime = utime;
  m.x = x;
  m.y = y;
  m.theta = theta;
  return m;
}

// A path of n equal increments (forward, lateral, turn), 0.1 s apart.
std::vector<msgs::odometry_t> arc(int n, double forward, double lateral, double turn) {
  std::vector<msgs::odometry_t> path{pose_at(0, 0, 0, 0)};
  for (int i = 0; i < n; ++i) {
    const auto& p = path.back();
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    path.push_back(pose_at(p.utime + 100000, p.x + c * forward - s * lateral, p.y + s * forward + c * lateral,
                           std::remainder(p.theta + turn, 2 * kPi)));
  }
  return path;
}

struct Steps {
  std::vector<double> forward, lateral, turn;
};
Steps steps_of(const std::vector<msgs::odometry_t>& path) {
  Steps s;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto &a = path[i - 1], &b = path[i];
    const double c = std::cos(a.theta), sn = std::sin(a.theta);
    s.forward.push_back(c * (b.x - a.x) + sn * (b.y - a.y));
    s.lateral.push_back(-sn * (b.x - a.x) + c * (b.y - a.y));
    s.turn.push_back(std::remainder(b.theta - a.theta, 2 * kPi));
  }
  return s;
}

void expect_normal(const std::vector<double>& values, double mean, double sigma, const char* what) {
  const double n = static_cast<double>(values.size());
  double sum = 0, sq = 0;
  for (const double v : values) sum += v;
  const double m = sum / n;
  for (const double v : values) sq += (v - m) * (v - m);
  const double sd = std::sqrt(sq / (n - 1));
  EXPECT_NEAR(m, mean, 4 * sigma / std::sqrt(n)) << what;
  EXPECT_NEAR(sd, sigma, 4 * sigma / std::sqrt(2 * n)) << what;
}

}  // namespace

TEST(OdometryNoise, ParsesTheFlag) {
  const OdometryNoise standard = parse_odometry_noise("standard");
  EXPECT_TRUE(standard.enabled);
  EXPECT_DOUBLE_EQ(standard.d, 0.05);
  EXPECT_DOUBLE_EQ(standard.l, 0.02);
  EXPECT_DOUBLE_EQ(standard.theta, 0.03);
  EXPECT_DOUBLE_EQ(standard.theta_per_m, 0.01);
  EXPECT_FALSE(parse_odometry_noise("none").enabled);
  const OdometryNoise some = parse_odometry_noise("d=0.1, theta_per_m=0.2");
  EXPECT_DOUBLE_EQ(some.d, 0.1);
  EXPECT_DOUBLE_EQ(some.theta_per_m, 0.2);
  EXPECT_DOUBLE_EQ(some.l, 0.02);
  EXPECT_DOUBLE_EQ(some.theta, 0.03);
  const OdometryNoise back = parse_odometry_noise(to_string(some));
  EXPECT_DOUBLE_EQ(back.d, some.d);
  EXPECT_DOUBLE_EQ(back.theta_per_m, some.theta_per_m);
  EXPECT_EQ(to_string(parse_odometry_noise("none")), "none");
}

TEST(OdometryNoise, BadSpecsNameTheFlagAndWhatWasExpected) {
  const auto error = [](const std::string& spec) {
    return input_error([&] { parse_odometry_noise(spec); });
  };
  expect_errors(error, {{"x=1", "--odometry-noise: unknown key 'x'"},
                        {"x=1", "theta_per_m"},
                        {"d=abc", "--odometry-noise: d='abc' is not a number >= 0"},
                        {"d=-1", "is not a number >= 0"},
                        {"d", "is not key=value"},
                        {"", "--odometry-noise: empty"},
                        {"d=1,", "trailing comma"},
                        {"d=1,d=2", "given twice"},
                        {"loud", "is not key=value"}});
}

TEST(OdometryNoise, FirstPoseAndStandstillAreUntouchedAndDrawNothing) {
  const auto moving = arc(3, 0.5, 0, 0.1);
  auto with_stop = moving;
  auto stop = moving[1];
  stop.utime += 50000;
  with_stop.insert(with_stop.begin() + 2, stop);
  for (std::size_t i = 3; i < with_stop.size(); ++i) with_stop[i].utime += 50000;
  const auto a = perturb_odometry(moving, OdometryNoise{}, 7);
  const auto b = perturb_odometry(with_stop, OdometryNoise{}, 7);
  EXPECT_DOUBLE_EQ(a[0].x, moving[0].x);
  EXPECT_DOUBLE_EQ(a[0].theta, moving[0].theta);
  EXPECT_DOUBLE_EQ(b[2].x, b[1].x);  // the stop repeats the noisy pose
  EXPECT_DOUBLE_EQ(b[2].theta, b[1].theta);
  EXPECT_DOUBLE_EQ(b[2].v, 0.0);
  // No draw at the stop: the rest of the stream is the same.
  EXPECT_DOUBLE_EQ(b[3].x, a[2].x);
  EXPECT_DOUBLE_EQ(b[4].y, a[3].y);
  EXPECT_NE(a[1].x, moving[1].x);  // moving increments do get noise
}

TEST(OdometryNoise, SameSeedSameOutputOtherSeedOther) {
  const auto path = arc(50, 0.3, 0.01, 0.05);
  const auto a = perturb_odometry(path, OdometryNoise{}, 42);
  const auto b = perturb_odometry(path, OdometryNoise{}, 42);
  const auto c = perturb_odometry(path, OdometryNoise{}, 43);
  ASSERT_EQ(a.size(), path.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
    differs = differs || a[i].x != c[i].x;
  }
  EXPECT_TRUE(differs);
}

TEST(OdometryNoise, IncrementNoiseHasTheModelsSigmas) {
  const double forward = 0.5, turn = 0.2;
  const auto path = arc(100000, forward, 0, turn);
  const OdometryNoise noise;
  const Steps noisy = steps_of(perturb_odometry(path, noise, 1234));
  expect_normal(noisy.forward, forward, noise.d * forward, "forward");
  expect_normal(noisy.lateral, 0.0, noise.l * forward, "lateral");
  expect_normal(noisy.turn, turn, noise.theta * turn + noise.theta_per_m * forward, "turn");
}

TEST(OdometryNoise, SigmasScaleWithTheDistanceOfTheIncrement) {
  // 0.3 m forward and 0.4 m sideways: 0.5 m moved.
  const OdometryNoise noise = parse_odometry_noise("d=0.1,l=0.04,theta=0,theta_per_m=0.02");
  const Steps noisy = steps_of(perturb_odometry(arc(100000, 0.3, 0.4, 0.0), noise, 99));
  expect_normal(noisy.forward, 0.3, 0.1 * 0.5, "forward");
  expect_normal(noisy.lateral, 0.4, 0.04 * 0.5, "lateral");
  expect_normal(noisy.turn, 0.0, 0.02 * 0.5, "turn");
}

TEST(OdometryNoise, VelocitiesFollowTheNoisyIncrements) {
  const auto path = arc(5, 0.5, 0, 0.2);
  const auto out = perturb_odometry(path, OdometryNoise{}, 3);
  const Steps noisy = steps_of(out);
  for (std::size_t i = 1; i < out.size(); ++i) {
    EXPECT_NEAR(out[i].v, noisy.forward[i - 1] / 0.1, 1e-9);
    EXPECT_NEAR(out[i].w, noisy.turn[i - 1] / 0.1, 1e-9);
  }
}

TEST(OdometryNoise, DisabledNoiseIsTheIdentity) {
  const auto path = arc(10, 0.5, 0, 0.2);
  const auto out = perturb_odometry(path, parse_odometry_noise("none"), 3);
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(out[i].x, path[i].x);
    EXPECT_EQ(out[i].theta, path[i].theta);
  }
}
