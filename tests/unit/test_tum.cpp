#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "wallslam/error.hpp"
#include "wallslam/io/tum.hpp"

using namespace wallslam::core;

TEST(Tum, EulerRoundTrip) {
  const auto p = io::StampedPose::from_euler(1.5, 1, 2, 3, 0.7, -0.2, 0.1);
  EXPECT_NEAR(p.yaw(), 0.7, 1e-12);
  EXPECT_NEAR(p.pitch(), -0.2, 1e-12);
  EXPECT_NEAR(p.roll(), 0.1, 1e-12);
  EXPECT_NEAR(p.qx * p.qx + p.qy * p.qy + p.qz * p.qz + p.qw * p.qw, 1.0, 1e-12);
}

TEST(Tum, WriteReadAndErrors) {
  wallslam::test::TempDir dir("tum");
  const auto p = io::StampedPose::from_euler(10.25, 1, -2, 0.5, 1.0, 0, 0);
  wallslam::test::write_file(dir / "a.tum", "# header\n" + io::format_tum_line(p) + "\n");
  const auto poses = io::read_tum(dir / "a.tum");
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_NEAR(poses[0].yaw(), 1.0, 1e-8);
  EXPECT_DOUBLE_EQ(poses[0].t, 10.25);
  wallslam::test::write_file(dir / "b.tum", "1 2 3\n");
  try {
    io::read_tum(dir / "b.tum");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.tum:1: expected 8 numbers"), std::string::npos);
  }
}
