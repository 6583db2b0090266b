// The simulated robot's sensors: rates, latency, determinism, faults,
// skid-steer odometry, and the route follower.

#include <gtest/gtest.h>

#include <cmath>

#include "route.hpp"
#include "simulation.hpp"
#include "test_support.hpp"
#include "wallslam/clock.hpp"

using namespace wallslam;

namespace {

struct Recorded {
  std::vector<core::msgs::laser_scan_t> scans;
  std::vector<core::msgs::odometry_t> odometry;
  std::vector<core::msgs::imu_t> imu;
  std::vector<core::msgs::sonar_ring_t> sonar;
  std::vector<core::msgs::ground_truth_t> truth;
  std::vector<int64_t> order;  // utime of every message, as emitted
  sim::SensorSink sink() {
    sim::SensorSink s;
    s.scan = [this](const auto& m) { scans.push_back(m); };
    s.odometry = [this](const auto& m) { odometry.push_back(m); order.push_back(m.utime); };
    s.imu = [this](const auto& m) { imu.push_back(m); order.push_back(m.utime); };
    s.sonar = [this](const auto& m) { sonar.push_back(m); };
    s.ground_truth = [this](const auto& m) { truth.push_back(m); };
    return s;
  }
};

world::World yard() { return world::load_world(test::share_dir() / "worlds/test_yard.yaml"); }

void run_for(sim::Simulation& s, double seconds, Recorded& r, double v = 0.5, double w = 0.0) {
  auto sink = r.sink();
  s.set_command(v, w);
  while (s.next_event_us() <= static_cast<int64_t>(seconds * 1e6)) s.step(sink);
}

}  // namespace

TEST(SimSensors, RatesAndLatency) {
  const world::World w = yard();
  sim::Simulation s(w, core::RobotModel(), {}, 1);
  Recorded r;
  run_for(s, 10.0, r);
  // 10 s at 5 Hz, 20 Hz, 35 ms and 10 Hz, starting at t = 0; the last
  // 200 ms of scans are still in transit.
  EXPECT_EQ(r.scans.size(), 50u);
  EXPECT_EQ(r.odometry.size(), 201u);
  EXPECT_EQ(r.imu.size(), 286u);
  EXPECT_EQ(r.sonar.size(), 101u);
  EXPECT_EQ(r.truth.size(), r.odometry.size());
  for (const auto& scan : r.scans) {
    EXPECT_EQ(scan.receive_utime - scan.utime, 200000);
    EXPECT_EQ(scan.nranges, 181);
    EXPECT_NEAR(scan.angle_min, -M_PI / 2, 1e-6);
    EXPECT_NEAR(scan.angle_increment, M_PI / 180, 1e-6);
  }
  EXPECT_EQ(r.scans[1].utime - r.scans[0].utime, 200000);
  EXPECT_EQ(r.scans[0].utime, core::kSimulationEpochUtime);
  EXPECT_TRUE(std::is_sorted(r.order.begin(), r.order.end()));
}

TEST(SimSensors, SameSeedSameStreamOtherSeedOther) {
  const world::World w = yard();
  Recorded a, b, c;
  sim::Simulation sa(w, core::RobotModel(), {}, 5), sb(w, core::RobotModel(), {}, 5), sc(w, core::RobotModel(), {}, 6);
  run_for(sa, 5, a, 0.6, 0.2);
  run_for(sb, 5, b, 0.6, 0.2);
  run_for(sc, 5, c, 0.6, 0.2);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  for (std::size_t i = 0; i < a.scans.size(); ++i) EXPECT_EQ(a.scans[i].ranges, b.scans[i].ranges);
  EXPECT_EQ(a.odometry.back().x, b.odometry.back().x);
  EXPECT_NE(a.odometry.back().x, c.odometry.back().x);
}

TEST(SimSensors, TurningOdometryOverReportsTheTurn) {
  // Turning in place at 0.8 rad/s: the encoders claim more than the base did.
  const world::World w = yard();
  sim::Simulation s(w, core::RobotModel(), {}, 2);
  Recorded r;
  run_for(s, 3.0, r, 0.0, 0.8);  // 2.4 rad: no wrap-around
  const double true_turn = r.truth.back().yaw - r.truth.front().yaw;
  const double odo_turn = r.odometry.back().theta - r.odometry.front().theta;
  EXPECT_GT(std::abs(odo_turn), std::abs(true_turn) * 1.05);
  // The gyro sees the true rate (plus noise and bias).
  double gyro = 0;
  for (const auto& m : r.imu) gyro += m.gyro[2] * 0.035;
  EXPECT_NEAR(gyro, true_turn, 0.05);
}

TEST(SimSensors, ImuOutageNanBeamsAndDroppedScans) {
  const world::World w = yard();
  sim::SimulationOptions o;
  o.faults.imu_outages = {{2.0, 4.0}};
  o.faults.laser_nan = 0.05;
  o.faults.laser_dropout = 0.2;
  sim::Simulation s(w, core::RobotModel(), o, 3);
  Recorded r;
  run_for(s, 10.0, r);
  for (const auto& m : r.imu) {
    const double t = core::utime_to_seconds(m.utime - core::kSimulationEpochUtime);
    EXPECT_FALSE(t >= 2.0 && t < 4.0) << t;
  }
  EXPECT_LT(r.imu.size(), 286u - 50u);
  int nan = 0, beams = 0;
  for (const auto& scan : r.scans)
    for (float x : scan.ranges) {
      ++beams;
      nan += std::isnan(x);
    }
  EXPECT_NEAR(double(nan) / beams, 0.05, 0.015);
  EXPECT_LT(r.scans.size(), 48u);
  EXPECT_EQ(s.stats().scans_dropped + static_cast<int>(r.scans.size()) + 1, 51);
}

TEST(SimSensors, BackwardTimestampsWhenAsked) {
  const world::World w = yard();
  sim::SimulationOptions o;
  o.faults.stamp_backwards = 0.05;
  sim::Simulation s(w, core::RobotModel(), o, 4);
  Recorded r;
  run_for(s, 10.0, r);
  EXPECT_FALSE(std::is_sorted(r.order.begin(), r.order.end()));
}

TEST(SimSensors, DrivingIntoAWallIsACollision) {
  world::World w;
  w.bounds = {-20, -20, 20, 20};
  w.buildings.push_back({"wall", {{4, -10}, {5, -10}, {5, 10}, {4, 10}}, 3.0});
  sim::Simulation s(w, core::RobotModel(), {}, 1);
  Recorded r;
  run_for(s, 12.0, r, 0.8, 0.0);
  EXPECT_EQ(s.stats().collisions, 1);
  EXPECT_LT(s.pose().x, 4.0 - 0.5);
  EXPECT_GT(s.stats().stuck_time, 3.0);
  // The laser sees the wall in front at the right range.
  EXPECT_NEAR(r.scans.back().ranges[90], 4.0 - s.pose().x - 0.35, 0.05);
}

TEST(SimRoute, FollowerDrivesTheYardLoop) {
  const world::World w = yard();
  sim::Route route = sim::load_route(test::share_dir() / "worlds/test_yard_route.yaml", w);
  sim::RouteFollower follower(route, core::RobotModel().base);
  sim::Simulation s(w, core::RobotModel(), {}, 1);
  sim::SensorSink none;
  while (!follower.done() && s.now_us() < 600e6) {
    const sim::Command c = follower.command(s.pose(), s.now_us() * 1e-6);
    s.set_command(c.v, c.w);
    s.step(none);
  }
  EXPECT_TRUE(follower.done());
  EXPECT_EQ(s.stats().collisions, 0);
  EXPECT_NEAR(s.pose().x, route.waypoints.back().x(), 1.0);
  EXPECT_NEAR(s.pose().y, route.waypoints.back().y(), 1.0);
  EXPECT_GT(s.stats().distance, 0.95 * route.length() - 10);
}

TEST(SimRoute, BadRoutes) {
  const world::World w = yard();
  test::TempDir dir("sim_route");
  test::write_file(dir / "r.yaml", "waypoints: [[0, 0], [100, 0]]\n");
  try {
    sim::load_route(dir / "r.yaml", w);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.yaml:1:21: waypoints[1]: outside the bounds of world 'test_yard'"),
              std::string::npos)
        << e.what();
  }
}
