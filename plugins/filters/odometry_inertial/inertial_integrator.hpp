#pragma once
// The paper's inertial heading (§IV, ALGORITHMS §4): angular rates low-pass
// filtered (w_k = a w_{k-1} + (1-a) r_k), the filtered rate stamped two
// samples earlier and paired with the pitch and roll of two samples back
// (compensating the filter's delay), rotated into the true vertical
// (heading rate = (wy sin(roll) + wz cos(roll)) / cos(pitch), the Z-Y-X Euler
// rate, not the body z rate), and integrated into a heading.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>

namespace wallslam::filters {

struct InertialOptions {
  double lowpass_a = 0.6;  // weight of the previous filtered value
  int delay_samples = 2;   // filtered rate is stamped this many samples earlier
};

// One processed sample: time (us), integrated heading (rad), and the
// attitude it was rotated with.
struct HeadingSample {
  int64_t utime = 0;
  double heading = 0;
  double rate = 0;  // heading rate (rad/s) at utime
};

class InertialIntegrator {
 public:
  explicit InertialIntegrator(InertialOptions options = {});

  // Feeds one IMU sample (in time order; the caller drops others).
  void add(int64_t utime, const Eigen::Vector3d& gyro, double pitch, double roll);

  // Integrated heading at `utime`, interpolated between processed samples;
  // nullopt outside [oldest, newest] processed time.
  std::optional<double> heading_at(int64_t utime) const;
  int64_t newest_utime() const { return processed_.empty() ? 0 : processed_.back().utime; }
  int64_t oldest_utime() const { return processed_.empty() ? 0 : processed_.front().utime; }
  bool empty() const { return processed_.empty(); }
  const Eigen::Vector3d& filtered_rate() const { return filtered_; }
  // Forgets processed samples older than `utime` (keeping one before it).
  void prune_before(int64_t utime);
  // Starts over (after an outage: the filter state is stale).
  void reset();

  // Heading rate about the true vertical from body rates and attitude.
  static double vertical_rate(const Eigen::Vector3d& gyro, double pitch, double roll);

 private:
  struct Raw {
    int64_t utime;
    double pitch, roll;
  };
  InertialOptions options_;
  Eigen::Vector3d filtered_ = Eigen::Vector3d::Zero();
  bool started_ = false;
  std::deque<Raw> history_;  // the last delay_samples + 1 raw samples
  std::deque<HeadingSample> processed_;
};

}  // namespace wallslam::filters
