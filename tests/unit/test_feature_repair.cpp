// The state copies that feature repair goes back to: they thin out with age
// (a long window costs a few copies), and a copy is independent of the
// filter it was taken from.

#include <gtest/gtest.h>

#include "ekf_backend.hpp"
#include "feature_repair.hpp"

using namespace wallslam;
using namespace wallslam::filters;

namespace {

core::msgs::motion_t step(int64_t utime) {
  core::msgs::motion_t m{};
  m.utime = utime;
  m.prev_utime = utime - 200000;
  m.dx = 0.2;
  m.cov[0] = m.cov[4] = 1e-4;
  m.cov[8] = 1e-6;
  m.odometry_weight = 1;
  return m;
}

std::unique_ptr<WallSlam> new_slam() {
  auto slam = std::make_unique<WallSlam>(std::make_unique<EkfBackend>(), WallSlamOptions{});
  slam->start(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
  return slam;
}

}  // namespace

TEST(FeatureRepair, CheckpointsThinOutWithAge) {
  RepairOptions options;  // a copy every 10 s, back 300 s at most
  FeatureRepair repair(options);
  auto slam = new_slam();
  std::size_t most = 0;
  for (int k = 1; k <= 5 * 600; ++k) {  // 600 s at 5 Hz
    repair.predict(slam, step(int64_t{200000} * k));
    most = std::max(most, repair.checkpoints());
  }
  // 31 copies unthinned; the gap around each is kept under half its age.
  EXPECT_GE(repair.checkpoints(), 5u);
  EXPECT_LE(most, 14u);
  EXPECT_EQ(slam->stats().predictions, 5 * 600);
}

TEST(FeatureRepair, OffKeepsNoCopies) {
  RepairOptions options;
  options.enabled = false;
  FeatureRepair repair(options);
  auto slam = new_slam();
  for (int k = 1; k <= 500; ++k) repair.predict(slam, step(int64_t{200000} * k));
  EXPECT_EQ(repair.checkpoints(), 0u);
}

TEST(FeatureRepair, ACopyOfTheFilterIsIndependentOfIt) {
  auto slam = new_slam();
  slam->predict(step(200000));
  const std::unique_ptr<WallSlam> copy = slam->clone();
  copy->predict(step(400000));
  EXPECT_NEAR(slam->backend().pose().x(), 0.2, 1e-12);
  EXPECT_NEAR(copy->backend().pose().x(), 0.4, 1e-12);
  EXPECT_NE(&slam->backend(), &copy->backend());
}

TEST(FeatureRepair, AStateTooLargeToCopyKeepsNoCopies) {
  RepairOptions options;
  options.max_states = 2;  // the pose alone is 3
  FeatureRepair repair(options);
  auto slam = new_slam();
  for (int k = 1; k <= 500; ++k) repair.predict(slam, step(int64_t{200000} * k));
  EXPECT_TRUE(repair.outgrown());
  EXPECT_EQ(repair.checkpoints(), 0u);
  EXPECT_EQ(slam->stats().predictions, 500);
}
