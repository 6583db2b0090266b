#include <gtest/gtest.h>

#include <cmath>

#include "range_saturation.hpp"

using namespace wallslam;
namespace msgs = core::msgs;

namespace {

carmen::Event scan_event(std::vector<float> ranges) {
  msgs::laser_scan_t s{};
  s.range_max = 81.9f;
  s.nranges = static_cast<int32_t>(ranges.size());
  s.ranges = std::move(ranges);
  carmen::Event e;
  e.message = s;
  return e;
}

// 100 scans of 181 beams spread smoothly over 1-30 m.
std::vector<carmen::Event> smooth_log() {
  std::vector<carmen::Event> events;
  for (int k = 0; k < 100; ++k) {
    std::vector<float> r;
    for (int i = 0; i < 181; ++i) r.push_back(1.0f + 29.0f * static_cast<float>((i * 37 + k * 11) % 181) / 180.0f);
    events.push_back(scan_event(r));
  }
  return events;
}

const msgs::laser_scan_t& scan(const carmen::Event& e) { return std::get<msgs::laser_scan_t>(e.message); }

}  // namespace

TEST(RangeSaturation, APileUpAtTheTopIsNoReturn) {
  auto events = smooth_log();
  // A laser that writes 50.00 m for every beam that saw nothing.
  for (int k = 0; k < 100; k += 2) {
    auto& s = std::get<msgs::laser_scan_t>(events[static_cast<std::size_t>(k)].message);
    for (int i = 0; i < 5; ++i) s.ranges[static_cast<std::size_t>(i)] = 50.0f;
  }
  const auto found = carmen::remove_range_saturation(events);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->readings, 250);
  EXPECT_NEAR(found->limit, 49.75, 1e-9);
  EXPECT_TRUE(std::isinf(scan(events[0]).ranges[0]));
  EXPECT_LE(scan(events[1]).range_max, 49.75f);
  EXPECT_FALSE(std::isinf(scan(events[1]).ranges[0]));
}

TEST(RangeSaturation, ASmoothDistributionIsLeftAlone) {
  auto events = smooth_log();
  const auto before = scan(events[3]).ranges;
  EXPECT_FALSE(carmen::remove_range_saturation(events));
  EXPECT_EQ(scan(events[3]).ranges, before);
}

TEST(RangeSaturation, AFewFarReturnsAreNotASaturation) {
  auto events = smooth_log();
  // Nine readings at 60 m: a far wall seen now and then, not a code.
  for (int k = 0; k < 9; ++k) std::get<msgs::laser_scan_t>(events[static_cast<std::size_t>(k)].message).ranges[0] = 60.0f;
  EXPECT_FALSE(carmen::remove_range_saturation(events));
}
