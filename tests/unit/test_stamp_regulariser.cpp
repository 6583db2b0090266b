#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "stamp_regulariser.hpp"
#include "wallslam/metrics.hpp"

using wallslam::sources::StampRegulariser;
using wallslam::sources::StampRegulariserOptions;
using wallslam::sources::StreamClock;

namespace {

constexpr int64_t kStart = 1'000'000'000'000;  // us

struct Stream {
  std::vector<int64_t> truth, stamped;
};

// Readings every `period` s, stamped with Gaussian noise of `jitter` s;
// readings in [gap_from, gap_to) s are missing.
Stream jittered(int n, double period, double jitter, unsigned seed, double gap_from = -1, double gap_to = -1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 1);
  Stream s;
  for (int i = 0; i < n; ++i) {
    const double t = i * period;
    if (t >= gap_from && t < gap_to) continue;
    s.truth.push_back(kStart + std::llround(t * 1e6));
    s.stamped.push_back(s.truth.back() + (jitter > 0 ? std::llround(jitter * noise(rng) * 1e6) : 0));
  }
  return s;
}

// RMS error (s) of the regularised stamps against the truth, from reading `from` on.
double rms_error(const Stream& s, const std::vector<int64_t>& out, std::size_t from) {
  double sum = 0;
  for (std::size_t i = from; i < out.size(); ++i) sum += std::pow((out[i] - s.truth[i]) * 1e-6, 2);
  return std::sqrt(sum / double(out.size() - from));
}

std::vector<int64_t> regularise(StreamClock& clock, const Stream& s) {
  std::vector<int64_t> out;
  for (const int64_t t : s.stamped) out.push_back(clock.regularise(t));
  return out;
}

}  // namespace

TEST(StampRegulariser, StampsInOrderGoOutAsTheyCame) {
  // A regular clean stream, and an irregular one (a logging host's), in order.
  StreamClock regular({}), irregular({});
  const Stream clean = jittered(5000, 0.01, 0, 1);
  EXPECT_EQ(regularise(regular, clean), clean.stamped);
  std::mt19937 rng(2);
  std::exponential_distribution<double> interval(10.0);
  std::vector<int64_t> stamps{kStart};
  for (int i = 0; i < 5000; ++i) stamps.push_back(stamps.back() + 1 + std::llround(interval(rng) * 1e6));
  std::vector<int64_t> out;
  for (const int64_t t : stamps) out.push_back(irregular.regularise(t));
  EXPECT_EQ(out, stamps);
  EXPECT_FALSE(regular.engaged());
  EXPECT_FALSE(irregular.engaged());
}

TEST(StampRegulariser, JitterOfTenIntervalsIsTakenOutOfAnImuStream) {
  // 100 Hz, stamps off by 0.1 s (1 sigma): half of them out of order.
  StreamClock clock({});
  const Stream s = jittered(30000, 0.01, 0.1, 3);
  const std::vector<int64_t> out = regularise(clock, s);
  EXPECT_TRUE(clock.engaged());
  EXPECT_NEAR(clock.jitter_s(), 0.1, 0.02);
  EXPECT_NEAR(clock.interval_s(), 0.01, 1e-3);
  for (std::size_t i = 200; i < out.size(); ++i) ASSERT_GT(out[i], out[i - 1]) << i;
  EXPECT_LT(rms_error(s, out, 10000), 0.01);  // from 100 s on: a tenth of the jitter
  EXPECT_LT(rms_error(s, out, 3000), 0.015);  // from 30 s on
  EXPECT_LT(rms_error(s, out, 200), 0.03);    // and while the clock settles
}

TEST(StampRegulariser, ALaserAtFiveHertzWithHalfAnIntervalOfJitter) {
  StreamClock clock({});
  const Stream s = jittered(5000, 0.2, 0.1, 4);
  const std::vector<int64_t> out = regularise(clock, s);
  EXPECT_TRUE(clock.engaged());
  EXPECT_LT(rms_error(s, out, 1000), 0.02);
}

TEST(StampRegulariser, AnOutageRestartsTheClockAtTheFirstReadingAfterIt) {
  StreamClock clock({});
  const Stream s = jittered(40000, 0.01, 0.1, 5, 100, 200);  // nothing from 100 s to 200 s
  const std::vector<int64_t> out = regularise(clock, s);
  EXPECT_EQ(clock.gaps(), 1);
  // Ten seconds after the outage the clock is as good as before it.
  std::size_t after = 0;
  while (s.truth[after] < kStart + 210'000'000) ++after;
  EXPECT_LT(rms_error(s, out, after), 0.015);
  for (std::size_t i = 200; i < out.size(); ++i) ASSERT_GT(out[i], out[i - 1]) << i;
}

TEST(StampRegulariser, OffKeepsJitteredStampsAsTheyCame) {
  StampRegulariserOptions off;
  off.enabled = false;
  StreamClock clock(off);
  const Stream s = jittered(5000, 0.01, 0.1, 6);
  EXPECT_EQ(regularise(clock, s), s.stamped);
  EXPECT_FALSE(clock.engaged());
}

TEST(StampRegulariser, StampsGoingBackwardsAreCountedPerStreamAndTheJitterReportedOnce) {
  StampRegulariser stamps;
  wallslam::core::NodeMetrics metrics;
  const Stream imu = jittered(3000, 0.01, 0.1, 7);
  const Stream scan = jittered(150, 0.2, 0, 8);  // clean, interleaved with the IMU's stamps
  int backwards = 0;
  for (std::size_t i = 0; i < imu.stamped.size(); ++i) {
    if (i > 0 && imu.stamped[i] < *std::max_element(imu.stamped.begin(), imu.stamped.begin() + i)) ++backwards;
    stamps.regularise("imu", imu.stamped[i], metrics);
    if (i % 20 == 0) {
      EXPECT_EQ(stamps.regularise("scan", scan.stamped[i / 20], metrics), scan.stamped[i / 20]);
    }
  }
  EXPECT_EQ(metrics.faults("time_backwards"), backwards);
  EXPECT_GT(backwards, 1000);
  EXPECT_EQ(metrics.faults("stamp_jitter"), 1);
  stamps.report(metrics);
  EXPECT_GT(metrics.counter("restamped"), 2000);
}
