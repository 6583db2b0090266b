#pragma once
// A 2-D occupancy grid in log-odds over the region to explore, built from
// laser beams: cells a beam passes are more likely free, the cell it ends in
// more likely occupied. Beams that return nothing (or hit the ground) clear
// up to `free_range`. Cells hit often stay occupied: a wall seen at a grazing
// angle is crossed by many beams that end beyond it. Used by the frontier explorer to find the border
// between known-free and unknown space and to plan paths through free space.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "choices.hpp"

namespace wallslam::explore {

struct GridOptions {
  double resolution = 0.5;   // m per cell
  double hit = 0.85;         // log-odds added where a beam ends on something
  double miss = -0.4;        // log-odds added where a beam passes
  double clamp = 3.5;        // |log-odds| limit, so that cells can change again
  double free_range = 10.0;  // m: beams clear at most this far
  double occupied_above = 0.6;  // log-odds: occupied
  double free_below = -0.6;     // log-odds: free
  int sticky_hits = 3;          // a cell hit this often stays occupied (beams grazing a wall do not erase it)
  double seen_range = 0;        // m along each beam noted as seen (0: none noted)
};

struct Beam {
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();  // map frame
  bool hit = false;  // ends on an obstacle (else: nothing seen up to `to`)
};

class OccupancyGrid {
 public:
  enum State : int8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };
  OccupancyGrid(const Region& area, GridOptions o = {});

  void insert(const std::vector<Beam>& beams);
  State state(int cx, int cy) const;
  State state_at(const Vec2& p) const;
  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double resolution() const { return o_.resolution; }
  Eigen::Vector2i cell(const Vec2& p) const;
  Vec2 centre(int cx, int cy) const;
  int index(int cx, int cy) const { return cy * nx_ + cx; }
  // Whether the straight line from a to b keeps `clearance` (m) from every
  // occupied cell.
  bool line_clear(const Vec2& a, const Vec2& b, double clearance) const;
  // The robot stood here: the planner may pass the cell on the way home
  // whatever the beams later say. A slope ahead that the tilted laser plane meets looks
  // like a wall from the flat below it, which would otherwise cut the way
  // back up to where the robot came from.
  void mark_driven(const Vec2& p);
  bool driven(int cx, int cy) const { return inside(cx, cy) && driven_[static_cast<std::size_t>(index(cx, cy))]; }
  // Whether a beam has passed or ended in the cell within seen_range of the
  // laser: whatever the log-odds say, the laser has looked there.
  bool seen(int cx, int cy) const {
    return !seen_.empty() && inside(cx, cy) && seen_[static_cast<std::size_t>(index(cx, cy))];
  }
  // Seen, and no beam ever ended on something there: open ground looked at.
  bool seen_open(int cx, int cy) const {
    return seen(cx, cy) && hits_[static_cast<std::size_t>(index(cx, cy))] == 0 &&
           !far_hits_[static_cast<std::size_t>(index(cx, cy))];
  }
  // Whether a beam ended on something in the cell from beyond free_range
  // (within seen_range) and no beam from nearer has: an obstacle only seen
  // from afar, whose walls would not be mapped from there.
  bool seen_only_from_afar(int cx, int cy) const {
    return !far_hits_.empty() && inside(cx, cy) && far_hits_[static_cast<std::size_t>(index(cx, cy))] &&
           hits_[static_cast<std::size_t>(index(cx, cy))] == 0;
  }
  bool seen_at(const Vec2& p) const {
    const Eigen::Vector2i c = cell(p);
    return seen(c.x(), c.y());
  }
  // Cells known free / occupied (for reports).
  int count(State s) const;

 private:
  void add(int cx, int cy, double delta, bool hit);
  void note_seen(const Beam& b);
  GridOptions o_;
  double x0_, y0_;
  int nx_, ny_;
  std::vector<float> logodds_;
  std::vector<uint8_t> hits_;
  std::vector<bool> driven_;
  std::vector<bool> seen_, far_hits_;
};

}  // namespace wallslam::explore
