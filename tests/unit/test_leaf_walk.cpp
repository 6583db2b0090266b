// The leaf walk gives the leaves OctoMap's leaf_iterator gives, in its
// order, with the same centres and sizes, and the box its const
// getMetricMin/Max compute: the height picture stays the same bytes.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "leaf_walk.hpp"

using wallslam::sinks::add_leaf;
using wallslam::sinks::for_each_leaf;
using wallslam::sinks::LeafBounds;
using wallslam::sinks::OcTreeLeaf;

namespace {

// Leaves at every depth: cells hit and cleared at random, some of them
// pruned into larger ones by the max-likelihood write.
octomap::OcTree random_tree() {
  octomap::OcTree tree(0.2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> at(-20.f, 20.f);
  std::bernoulli_distribution hit(0.7);
  for (int i = 0; i < 4000; ++i)
    tree.updateNode(octomap::point3d(at(rng), at(rng), at(rng) / 10.f), hit(rng), /*lazy_eval=*/true);
  // A solid block, so that pruning makes leaves above the finest depth.
  for (float x = 0; x < 3.2f; x += 0.2f)
    for (float y = 0; y < 3.2f; y += 0.2f)
      for (float z = 0; z < 3.2f; z += 0.2f) tree.updateNode(octomap::point3d(x + 0.1f, y + 0.1f, z + 0.1f), true, true);
  tree.updateInnerOccupancy();
  tree.toMaxLikelihood();
  tree.prune();
  return tree;
}

}  // namespace

TEST(LeafWalk, GivesTheLeafIteratorsLeavesInItsOrder) {
  const octomap::OcTree tree = random_tree();
  std::vector<OcTreeLeaf> walked;
  for_each_leaf(tree, [&](const OcTreeLeaf& leaf) { walked.push_back(leaf); });
  std::size_t k = 0;
  bool coarser = false;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it, ++k) {
    ASSERT_LT(k, walked.size());
    EXPECT_EQ(walked[k].node, &*it);
    EXPECT_EQ(walked[k].x, it.getX());
    EXPECT_EQ(walked[k].y, it.getY());
    EXPECT_EQ(walked[k].z, it.getZ());
    EXPECT_EQ(walked[k].size, it.getSize());
    coarser = coarser || it.getDepth() < tree.getTreeDepth();
  }
  EXPECT_EQ(k, walked.size());
  EXPECT_EQ(k, tree.getNumLeafNodes());
  EXPECT_TRUE(coarser) << "the tree should have pruned leaves";
}

TEST(LeafWalk, BoundsAreTheTreesMetricMinAndMax) {
  const octomap::OcTree tree = random_tree();
  LeafBounds box;
  for_each_leaf(tree, [&](const OcTreeLeaf& leaf) { add_leaf(box, leaf); });
  double min[3], max[3];
  tree.getMetricMin(min[0], min[1], min[2]);
  tree.getMetricMax(max[0], max[1], max[2]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(box.min[i], min[i]);
    EXPECT_EQ(box.max[i], max[i]);
  }
}

TEST(LeafWalk, AnEmptyTreeHasNoLeaves) {
  const octomap::OcTree tree(0.1);
  int n = 0;
  for_each_leaf(tree, [&](const OcTreeLeaf&) { ++n; });
  EXPECT_EQ(n, 0);
}
