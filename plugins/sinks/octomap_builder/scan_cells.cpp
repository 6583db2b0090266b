#include "scan_cells.hpp"

#include <algorithm>

namespace wallslam::sinks {

using octomap::OcTreeKey;
using octomap::point3d;

void ScanCells::compute(const octomap::OcTree& tree, const octomap::Pointcloud& cloud, const point3d& origin,
                        double max_range) {
  free_.clear();
  occupied_.clear();
  touched_.clear();
  outside_free_.clear();
  outside_hit_.clear();
  ends_.clear();
  hits_end_.clear();
  // Each ray's end, and whether it is a hit (as computeUpdate: a ray longer
  // than the maximum range clears space that far and hits nothing).
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const point3d& p = cloud[i];
    if ((max_range < 0.0) || ((p - origin).norm() <= max_range)) {
      ends_.push_back(p);
      hits_end_.push_back(1);
    } else {
      const point3d direction = (p - origin).normalized();
      ends_.push_back(origin + direction * static_cast<float>(max_range));
      hits_end_.push_back(0);
    }
  }
  size_box(tree, ends_, origin);
  // The hits first: a cell both cleared and hit is hit.
  for (std::size_t i = 0; i < ends_.size(); ++i) {
    OcTreeKey key;
    if (!hits_end_[i] || !tree.coordToKeyChecked(ends_[i], key)) continue;
    if (!in_box(key)) outside_hit_.push_back(key);
    else if (take(hit_bits_, key)) occupied_.push_back(key);
  }
  for (const point3d& end : ends_) {
    if (!tree.computeRayKeys(origin, end, ray_)) continue;
    for (const OcTreeKey& key : ray_) {
      if (!in_box(key)) outside_free_.push_back(key);
      else if (!(hit_bits_[bit(key) / 64] >> (bit(key) % 64) & 1) && take(free_bits_, key)) free_.push_back(key);
    }
  }
  // Outside the box (not expected): the same rules, by sorting.
  deduplicate(outside_hit_);
  deduplicate(outside_free_);
  for (const OcTreeKey& key : outside_free_)
    if (!std::binary_search(outside_hit_.begin(), outside_hit_.end(), key,
                            [](const OcTreeKey& a, const OcTreeKey& b) {
                              return std::lexicographical_compare(&a[0], &a[0] + 3, &b[0], &b[0] + 3);
                            }))
      free_.push_back(key);
  occupied_.insert(occupied_.end(), outside_hit_.begin(), outside_hit_.end());
  clear_bits();
}

void ScanCells::size_box(const octomap::OcTree& tree, const std::vector<point3d>& ends, const point3d& origin) {
  unsigned lo[3] = {0xffff, 0xffff, 0xffff}, hi[3] = {0, 0, 0};
  auto extend = [&](const point3d& p) {
    OcTreeKey k;
    if (!tree.coordToKeyChecked(p, k)) return;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min<unsigned>(lo[a], k[a]);
      hi[a] = std::max<unsigned>(hi[a], k[a]);
    }
  };
  extend(origin);
  for (const point3d& p : ends) extend(p);
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    if (lo[a] > hi[a]) lo[a] = hi[a] = 0;
    // A cell of margin: a ray's cells lie between its ends' cells.
    lo_[a] = lo[a] > 0 ? lo[a] - 1 : 0;
    n_[a] = std::min<unsigned>(hi[a] + 1, 0xffff) - lo_[a] + 1;
    cells *= n_[a];
  }
  const std::size_t words = (cells + 63) / 64;
  if (free_bits_.size() < words) {
    free_bits_.resize(words, 0);
    hit_bits_.resize(words, 0);
  }
}

bool ScanCells::in_box(const OcTreeKey& k) const {
  for (int a = 0; a < 3; ++a)
    if (k[a] < lo_[a] || k[a] - lo_[a] >= n_[a]) return false;
  return true;
}

std::size_t ScanCells::bit(const OcTreeKey& k) const {
  return (static_cast<std::size_t>(k[2] - lo_[2]) * n_[1] + (k[1] - lo_[1])) * n_[0] + (k[0] - lo_[0]);
}

bool ScanCells::take(std::vector<uint64_t>& bits, const OcTreeKey& k) {
  const std::size_t b = bit(k);
  uint64_t& word = bits[b / 64];
  const uint64_t mask = uint64_t{1} << (b % 64);
  if (word & mask) return false;
  word |= mask;
  touched_.push_back(k);
  return true;
}

void ScanCells::clear_bits() {
  // Every bit set belongs to a touched cell: zeroing their words clears all.
  for (const OcTreeKey& k : touched_) {
    const std::size_t w = bit(k) / 64;
    free_bits_[w] = 0;
    hit_bits_[w] = 0;
  }
}

void ScanCells::deduplicate(std::vector<OcTreeKey>& keys) {
  const auto less = [](const OcTreeKey& a, const OcTreeKey& b) {
    return std::lexicographical_compare(&a[0], &a[0] + 3, &b[0], &b[0] + 3);
  };
  std::sort(keys.begin(), keys.end(), less);
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

}  // namespace wallslam::sinks
