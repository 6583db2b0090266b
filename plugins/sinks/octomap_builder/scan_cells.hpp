#pragma once
// The cells one scan clears and hits, as OctoMap's own insertPointCloud
// finds them (OccupancyOcTreeBase::computeUpdate without a bounding box:
// the same rays, cut at the same maximum range, the same end cells, and a
// cell both cleared and hit counted as hit), each once.
//
// OctoMap keeps them in hash sets of keys, a good part of the cost of
// inserting a laser scan (on the mock town rawlog drive the sink's stage
// took 1.8 s with them, 1.5 s without). Here each cell of the box the scan's rays lie in
// has a bit: a cell is taken the first time its bit is set, and the bits
// set are cleared afterwards, so no pass over the box is made. The tree
// then takes every cell once, as from OctoMap's sets but in another order;
// a scan updates each cell once, so the order changes nothing in the tree.

#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

namespace wallslam::sinks {

class ScanCells {
 public:
  // The scan's cells, from `origin`, rays longer than `max_range` cut
  // there (negative: none cut).
  void compute(const octomap::OcTree& tree, const octomap::Pointcloud& cloud, const octomap::point3d& origin,
               double max_range);
  // Cleared and not hit; and hit. Each cell once.
  const std::vector<octomap::OcTreeKey>& free_cells() const { return free_; }
  const std::vector<octomap::OcTreeKey>& occupied_cells() const { return occupied_; }

 private:
  // The box of keys holding every ray and end, and one bit per cell of it.
  void size_box(const octomap::OcTree& tree, const std::vector<octomap::point3d>& ends,
                const octomap::point3d& origin);
  bool in_box(const octomap::OcTreeKey& k) const;
  std::size_t bit(const octomap::OcTreeKey& k) const;
  // Sets the cell's bit of `bits`; true the first time.
  bool take(std::vector<uint64_t>& bits, const octomap::OcTreeKey& k);
  void clear_bits();
  // Keys outside the box (none when the box is right): deduplicated apart.
  static void deduplicate(std::vector<octomap::OcTreeKey>& keys);

  unsigned lo_[3] = {0, 0, 0};
  unsigned n_[3] = {0, 0, 0};
  std::vector<uint64_t> free_bits_, hit_bits_;
  std::vector<octomap::OcTreeKey> free_, occupied_, touched_, outside_free_, outside_hit_;
  std::vector<octomap::point3d> ends_;
  std::vector<char> hits_end_;
  octomap::KeyRay ray_;
};

}  // namespace wallslam::sinks
