// The OctoMap sink's own cells of a scan are OctoMap's, and a tree that
// takes them is the tree insertPointCloud builds, byte for byte.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <sstream>

#include "scan_cells.hpp"

using wallslam::sinks::ScanCells;

namespace {

using KeyTuple = std::tuple<unsigned, unsigned, unsigned>;

std::set<KeyTuple> as_set(const std::vector<octomap::OcTreeKey>& keys) {
  std::set<KeyTuple> s;
  for (const auto& k : keys) s.insert({k[0], k[1], k[2]});
  return s;
}

std::set<KeyTuple> as_set(const octomap::KeySet& keys) {
  std::set<KeyTuple> s;
  for (const auto& k : keys) s.insert({k[0], k[1], k[2]});
  return s;
}

// A tilted fan of beams from `origin`: walls at random ranges, some beyond
// the maximum range, some that end inside the same cells.
octomap::Pointcloud scan_from(const octomap::point3d& origin, std::mt19937& rng, double tilt) {
  std::uniform_real_distribution<double> range(0.3, 45.0);
  octomap::Pointcloud cloud;
  for (int i = 0; i < 181; ++i) {
    const double a = -M_PI / 2 + i * M_PI / 180;
    const double r = i % 17 == 0 ? 2.0 : range(rng);
    cloud.push_back(static_cast<float>(origin.x() + r * std::cos(a)), static_cast<float>(origin.y() + r * std::sin(a)),
                    static_cast<float>(origin.z() + r * std::sin(tilt) * std::cos(a)));
  }
  return cloud;
}

std::string tree_bytes(octomap::OcTree& tree) {
  tree.updateInnerOccupancy();
  std::ostringstream out;
  tree.writeBinary(out);
  return out.str();
}

}  // namespace

TEST(ScanCells, AreTheCellsOctoMapsOwnUpdateFinds) {
  std::mt19937 rng(3);
  octomap::OcTree tree(0.2);
  ScanCells cells;
  for (int k = 0; k < 20; ++k) {
    const octomap::point3d origin(static_cast<float>(k * 1.3), static_cast<float>(-0.7 * k), 0.55f);
    const octomap::Pointcloud cloud = scan_from(origin, rng, 0.04 * (k % 5 - 2));
    for (double max_range : {30.0, -1.0}) {
      octomap::KeySet free_cells, occupied_cells;
      tree.computeUpdate(cloud, origin, free_cells, occupied_cells, max_range);
      cells.compute(tree, cloud, origin, max_range);
      EXPECT_EQ(as_set(cells.free_cells()), as_set(free_cells)) << "scan " << k << ", max range " << max_range;
      EXPECT_EQ(as_set(cells.occupied_cells()), as_set(occupied_cells)) << "scan " << k;
      // Each once.
      EXPECT_EQ(cells.free_cells().size(), free_cells.size());
      EXPECT_EQ(cells.occupied_cells().size(), occupied_cells.size());
    }
  }
}

TEST(ScanCells, TheTreeTheyBuildIsTheTreeInsertPointCloudBuilds) {
  std::mt19937 rng(5);
  octomap::OcTree theirs(0.2), ours(0.2);
  ScanCells cells;
  for (int k = 0; k < 30; ++k) {
    // Back and forth over the same ground: cells cleared, hit and clamped again.
    const octomap::point3d origin(static_cast<float>(3 * std::sin(0.3 * k)), static_cast<float>(0.5 * k), 0.5f);
    const octomap::Pointcloud cloud = scan_from(origin, rng, 0.03);
    theirs.insertPointCloud(cloud, origin, 30.0, /*lazy_eval=*/true);
    cells.compute(ours, cloud, origin, 30.0);
    for (const auto& key : cells.free_cells()) ours.updateNode(key, false, true);
    for (const auto& key : cells.occupied_cells()) ours.updateNode(key, true, true);
  }
  EXPECT_EQ(ours.getNumLeafNodes(), theirs.getNumLeafNodes());
  EXPECT_EQ(tree_bytes(ours), tree_bytes(theirs));
}
