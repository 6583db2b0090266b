#pragma once
// Recent pitch and roll readings of the inertial unit, interpolated to a
// scan's time (held at the ends; zero before the first reading).

#include <cstdint>
#include <deque>

namespace wallslam::filters {

class TiltBuffer {
 public:
  struct Tilt {
    double pitch = 0, roll = 0;
  };
  void add(int64_t utime, double pitch, double roll);
  Tilt at(int64_t utime) const;
  void prune_before(int64_t utime);

 private:
  struct Sample {
    int64_t utime;
    Tilt tilt;
  };
  std::deque<Sample> samples_;
};

}  // namespace wallslam::filters
