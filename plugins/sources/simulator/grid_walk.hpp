#pragma once
// The cells of a uniform grid that a ray crosses, in order (Amanatides &
// Woo), walked by index: where the ray leaves the current cell and which
// cell comes next. Lengths are in the ray's own parameter (o + s d).

#include <algorithm>
#include <cmath>

namespace wallslam::sim {

class GridWalk {
 public:
  // Ray o + s d in the plane; grid of square cells `cell` wide from (x0, y0).
  GridWalk(double ox, double oy, double dx, double dy, double x0, double y0, double cell) {
    const double gx = (ox - x0) / cell, gy = (oy - y0) / cell;
    cx = static_cast<int>(std::floor(gx));
    cy = static_cast<int>(std::floor(gy));
    step_x_ = dx > 0 ? 1 : -1;
    step_y_ = dy > 0 ? 1 : -1;
    inv_x_ = std::abs(dx) > 1e-12 ? cell / std::abs(dx) : 1e300;
    inv_y_ = std::abs(dy) > 1e-12 ? cell / std::abs(dy) : 1e300;
    next_x_ = (dx > 0 ? (cx + 1 - gx) : (gx - cx)) * inv_x_;
    next_y_ = (dy > 0 ? (cy + 1 - gy) : (gy - cy)) * inv_y_;
  }

  int cx = 0, cy = 0;  // the current cell

  double leave() const { return std::min(next_x_, next_y_); }  // where the ray leaves it
  void step() {
    if (next_x_ < next_y_) {
      next_x_ += inv_x_;
      cx += step_x_;
    } else {
      next_y_ += inv_y_;
      cy += step_y_;
    }
  }

 private:
  int step_x_ = 1, step_y_ = 1;
  double inv_x_ = 1e300, inv_y_ = 1e300, next_x_ = 1e300, next_y_ = 1e300;
};

}  // namespace wallslam::sim
