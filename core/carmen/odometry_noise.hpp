#pragma once
// Synthetic wheel-odometry noise. The corrected logs' odometry is the SLAM's
// corrected trajectory (exact at every scan), so a benchmark on them needs
// odometry that drifts like a real robot's. Each increment between
// consecutive odometry poses, taken in the robot frame as forward d,
// lateral l and turn theta, gets seeded Gaussian noise
//
//   sigma_d     = d_coef * s
//   sigma_l     = l_coef * s
//   sigma_theta = theta_coef * |theta| + theta_per_m_coef * s
//
// with s = sqrt(d^2 + l^2) the distance of the increment (|d| for a robot
// that drives forward; sideways moves, such as a corrected log's
// re-anchoring at scans, are not noise-free). A standstill increment (d, l
// and theta all exactly 0) gets no noise and draws nothing. The noisy
// increments are composed into a new pose chain that starts at the first
// pose; v and w are the noisy forward step and turn over the time step
// (0 when the time step is not positive).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wallslam/messages.hpp"
#include "wallslam/random.hpp"

namespace wallslam::carmen {

struct OdometryNoise {
  double d = 0.05;            // forward sigma per metre driven
  double l = 0.02;            // lateral sigma per metre driven
  double theta = 0.03;        // turn sigma per radian turned
  double theta_per_m = 0.01;  // turn sigma per metre driven (rad/m)
  bool enabled = true;
};

// The --odometry-noise flag: "standard", "none", or a comma-separated subset
// of "d=0.05,l=0.02,theta=0.03,theta_per_m=0.01" (the rest standard).
// Throws core::InputError naming the flag and what was expected.
OdometryNoise parse_odometry_noise(std::string_view spec);
// A spec that parses back to `noise`.
std::string to_string(const OdometryNoise& noise);

class OdometryPerturber {
 public:
  OdometryPerturber(OdometryNoise noise, uint64_t seed);

  // The noisy counterpart of the next clean odometry reading, in order.
  core::msgs::odometry_t next(const core::msgs::odometry_t& clean);

 private:
  // A motion in the frame of the pose it starts from.
  struct Step {
    double forward = 0, lateral = 0, turn = 0;
  };
  static Step increment(const core::msgs::odometry_t& from, const core::msgs::odometry_t& to);
  Step noisy(const Step& clean);

  OdometryNoise noise_;
  core::Rng rng_;
  std::optional<core::msgs::odometry_t> last_clean_;
  core::msgs::odometry_t last_noisy_{};
};

// All readings of a stream through one perturber.
std::vector<core::msgs::odometry_t> perturb_odometry(const std::vector<core::msgs::odometry_t>& clean,
                                                     const OdometryNoise& noise, uint64_t seed);

}  // namespace wallslam::carmen
