#pragma once
// Time on the bus is LCM's: int64 microseconds ("utime"). Simulated sources
// start their clock at a fixed epoch so their outputs are reproducible.

#include <cmath>
#include <cstdint>

namespace wallslam::core {

// 2020-01-01T00:00:00Z in microseconds since the Unix epoch.
constexpr int64_t kSimulationEpochUtime = 1577836800LL * 1000000LL;

constexpr double utime_to_seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }
inline int64_t seconds_to_utime(double seconds) {
  return static_cast<int64_t>(std::llround(seconds * 1e6));
}

}  // namespace wallslam::core
