#pragma once
// The choices at a decision point (paper §VI): after a full turn, the
// longest fat scan in each of six 60-degree sectors around the edge
// direction, reduced to at most four — forward, right, back, left — and
// clipped to the region to explore; very short ones are dropped.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace wallslam::explore {

using Vec2 = Eigen::Vector2d;

enum class Turn { Forward = 0, Right = 1, Back = 2, Left = 3 };
const char* to_string(Turn t);

struct Choice {
  Turn turn = Turn::Forward;
  double bearing = 0;   // map-frame direction
  double length = 0;    // m of free corridor, after clipping to the region
  Vec2 end = Vec2::Zero();  // where the edge would end (map frame)
};

struct Region {
  double xmin = -1e9, ymin = -1e9, xmax = 1e9, ymax = 1e9;
  bool contains(const Vec2& p, double margin = 0) const {
    return p.x() >= xmin + margin && p.x() <= xmax - margin && p.y() >= ymin + margin && p.y() <= ymax - margin;
  }
  // Length along the ray from `from` (inside) before it leaves the region
  // shrunk by `margin`.
  double clip(const Vec2& from, double bearing, double length, double margin) const;
};

struct ChoiceOptions {
  double min_length = 5.0;      // m: shorter fat scans are no choice
  double region_margin = 2.0;   // m kept inside the region
  double keep_short_of = 2.0;   // m: an edge ends this short of the obstacle ending its fat scan
};

// `fat`: fat scans all the way round (robot frame, [k] at -pi + k*step),
// `robot_heading` the map-frame heading they are relative to, `reference`
// the map-frame heading that is "forward" (the edge just driven).
std::vector<Choice> make_choices(const std::vector<double>& fat, double step, const Vec2& position,
                                 double robot_heading, double reference, const Region& region,
                                 const ChoiceOptions& options);

}  // namespace wallslam::explore
