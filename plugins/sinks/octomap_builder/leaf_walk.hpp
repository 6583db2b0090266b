#pragma once
// Every leaf of an OcTree, depth first, with the centre and size OctoMap's
// leaf_iterator gives it (the same keys, OcTree::keyToCoord and
// getNodeSize at the same depths, so the same doubles), without the
// iterator's stack of heap-allocated frames. On the mock town drive's tree
// (a million leaves) a walk costs a third of an iterator pass; the height
// picture took three such passes (getMetricMin, getMetricMax, the picture).

#include <limits>

#include <octomap/OcTree.h>

namespace wallslam::sinks {

struct OcTreeLeaf {
  const octomap::OcTreeNode* node;
  double x, y, z, size;
};

// The bounding box of every leaf, as OcTree's const getMetricMin/Max
// compute it when the tree has changed since its last calcMinMax: centre
// minus and plus half the size. Empty until a leaf is added.
struct LeafBounds {
  static constexpr double kBig = std::numeric_limits<double>::max();
  double min[3] = {kBig, kBig, kBig}, max[3] = {-kBig, -kBig, -kBig};
};

namespace detail {

template <class Visit>
void walk_leaves(const octomap::OcTree& tree, const octomap::OcTreeNode* node, const octomap::OcTreeKey& key,
                 unsigned depth, unsigned max_val, Visit& visit) {
  if (!tree.nodeHasChildren(node)) {
    visit(OcTreeLeaf{node, tree.keyToCoord(key[0], depth), tree.keyToCoord(key[1], depth),
                     tree.keyToCoord(key[2], depth), tree.getNodeSize(depth)});
    return;
  }
  const octomap::key_type offset = static_cast<octomap::key_type>(max_val >> (depth + 1));
  for (unsigned i = 0; i < 8; ++i) {
    if (!tree.nodeChildExists(node, i)) continue;
    octomap::OcTreeKey child;
    octomap::computeChildKey(i, offset, key, child);
    walk_leaves(tree, tree.getNodeChild(node, i), child, depth + 1, max_val, visit);
  }
}

}  // namespace detail

// visit(const OcTreeLeaf&) for each leaf, in the iterator's order.
template <class Visit>
void for_each_leaf(const octomap::OcTree& tree, Visit visit) {
  const octomap::OcTreeNode* root = tree.getRoot();
  if (!root) return;
  const unsigned max_val = 1u << (tree.getTreeDepth() - 1);
  const auto k = static_cast<octomap::key_type>(max_val);
  detail::walk_leaves(tree, root, octomap::OcTreeKey(k, k, k), 0, max_val, visit);
}

inline void add_leaf(LeafBounds& b, const OcTreeLeaf& leaf) {
  const double half = leaf.size / 2.0;
  const double c[3] = {leaf.x, leaf.y, leaf.z};
  for (int i = 0; i < 3; ++i) {
    if (c[i] - half < b.min[i]) b.min[i] = c[i] - half;
    if (c[i] + half > b.max[i]) b.max[i] = c[i] + half;
  }
}

}  // namespace wallslam::sinks
