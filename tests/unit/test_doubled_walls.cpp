// The map check that needs no ground truth: one wall held twice.

#include <gtest/gtest.h>

#include "doubled_walls.hpp"

using wallslam::filters::count_doubled_walls;
using wallslam::filters::WallSegment2;
using V = Eigen::Vector2d;

TEST(DoubledWalls, OneWallTwiceIsCountedOnce) {
  // A 10 m wall and a 4 m copy 5 cm off it, 1 degree turned.
  const std::vector<WallSegment2> walls = {{V(0, 0), V(10, 0)}, {V(3, 0.05), V(7, 0.05 + 4 * 0.0175)}};
  EXPECT_EQ(count_doubled_walls(walls), 1);
}

TEST(DoubledWalls, WallsInLineParallelOrAtACornerAreNotDoubled) {
  const std::vector<WallSegment2> walls = {
      {V(0, 0), V(10, 0)},
      {V(11, 0), V(20, 0)},       // in line, past its end: another wall
      {V(0, 2), V(10, 2)},        // the corridor's other side, 2 m away
      {V(10, 0), V(10, 8)},       // at a right angle, sharing the corner
      {V(2, 0.3), V(8, 0.3)},     // 30 cm before it: a cupboard, not the wall
  };
  EXPECT_EQ(count_doubled_walls(walls), 0);
}

TEST(DoubledWalls, ATouchOfOverlapIsNotAWallTwice) {
  // Two walls in line whose ends overlap by half a metre (a corner cut short).
  const std::vector<WallSegment2> walls = {{V(0, 0), V(10, 0)}, {V(9.5, 0.02), V(15, 0.02)}};
  EXPECT_EQ(count_doubled_walls(walls), 0);
  EXPECT_EQ(count_doubled_walls(walls, {2.0, 0.15, 0.4}), 1);
}
