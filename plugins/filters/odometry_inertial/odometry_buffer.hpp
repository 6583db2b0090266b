#pragma once
// Recent wheel-odometry readings, interpolated to any time between them.
// Each reading also carries the path length driven so far (signed: reverse
// driving counts negative), which the dead reckoning uses as the distance.

#include <cstdint>
#include <deque>
#include <optional>

#include "wallslam/geometry/pose2.hpp"

namespace wallslam::filters {

struct OdometryReading {
  int64_t utime = 0;
  geometry::Pose2 pose;  // cumulative odometry pose
  double path = 0;       // signed distance driven since the first reading (m)
};

class OdometryBuffer {
 public:
  // Appends a reading in time order; returns false (and keeps nothing) for
  // one not newer than the last.
  bool add(int64_t utime, const geometry::Pose2& pose);
  std::optional<OdometryReading> at(int64_t utime) const;  // nullopt outside the readings
  int64_t newest_utime() const { return readings_.empty() ? 0 : readings_.back().utime; }
  int64_t oldest_utime() const { return readings_.empty() ? 0 : readings_.front().utime; }
  bool empty() const { return readings_.empty(); }
  const OdometryReading& newest() const { return readings_.back(); }
  // Longest time between consecutive readings within [t0, t1] (s).
  double largest_gap(int64_t t0, int64_t t1) const;
  // Where `utime` lies strictly between two readings more than `min_gap_s`
  // apart: the share of that gap before it and the motion over the gap.
  // The pose there is interpolated, a guess of how that motion was spread.
  struct GapPosition {
    double fraction = 0;  // 0..1
    double distance = 0;  // m, path driven over the gap
    double turn = 0;      // rad
  };
  std::optional<GapPosition> inside_gap(int64_t utime, double min_gap_s) const;
  // The readings' own steps within [t0, t1]: the sums of their squared
  // distances and squared turns, a step cut by t0 or t1 counted by the
  // part inside. Odometry whose error is a share of each reading's step
  // (one draw per reading) has that share squared times these as its
  // variance, whatever the time between the readings.
  struct SquaredSteps {
    double distance2 = 0;  // m^2
    double turn2 = 0;      // rad^2
  };
  SquaredSteps squared_steps(int64_t t0, int64_t t1) const;
  void prune_before(int64_t utime);

 private:
  // The first reading not older than `utime`, which lies within the
  // readings (the one before it, if any, is the other end of its interval).
  std::deque<OdometryReading>::const_iterator first_not_before(int64_t utime) const;

  std::deque<OdometryReading> readings_;
};

}  // namespace wallslam::filters
