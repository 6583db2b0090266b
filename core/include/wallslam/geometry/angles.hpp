#pragma once
// Angle helpers. Angles are radians; wrapped angles lie in (-pi, pi].

#include <cmath>

namespace wallslam::geometry {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double d) { return d * kPi / 180.0; }
constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0) a += 2.0 * kPi;
  return a - kPi;
}

// Smallest signed difference a - b.
inline double angle_diff(double a, double b) { return wrap_angle(a - b); }

}  // namespace wallslam::geometry
