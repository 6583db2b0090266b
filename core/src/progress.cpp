#include "wallslam/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wallslam::core {

std::string format_duration(double s) {
  s = std::max(0.0, s);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
  else std::snprintf(buf, sizeof buf, "%.0fs", std::floor(s));
  return buf;
}

std::string describe_progress(const ProgressSample& s) {
  std::string out;
  const auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  char buf[64];
  if (s.fraction) {
    std::snprintf(buf, sizeof buf, "%.0f%%", std::floor(100 * std::clamp(*s.fraction, 0.0, 1.0)));
    add(buf);
  }
  if (s.input_s) {
    std::snprintf(buf, sizeof buf, "%.1f s of input", *s.input_s);
    add(buf);
    if (s.elapsed_s > 0) {
      std::snprintf(buf, sizeof buf, "%.0fx real time", *s.input_s / s.elapsed_s);
      add(buf);
    }
  }
  add(std::to_string(s.count) + " " + s.unit);
  if (!s.extra.empty()) add(s.extra);
  add(format_duration(s.elapsed_s) + " elapsed");
  // An ETA from the first percent is noise; wait for a little of the work.
  if (s.fraction && *s.fraction >= 0.01 && *s.fraction < 1)
    add("ETA " + format_duration(s.elapsed_s * (1 - *s.fraction) / *s.fraction));
  return out;
}

ProgressMeter::ProgressMeter(Console& console, std::string prefix, ProgressOptions options)
    : console_(console), prefix_(std::move(prefix)), options_(options) {}

bool ProgressMeter::due(double elapsed_s) const {
  if (console_.quiet()) return false;
  if (!shown_any_ || !console_.terminal()) return true;  // off a terminal, update() decides
  return elapsed_s - last_shown_s_ >= options_.redraw_s;
}

void ProgressMeter::show(const ProgressSample& s) {
  console_.status(prefix_ + ": " + describe_progress(s));
  shown_any_ = true;
  last_shown_s_ = s.elapsed_s;
}

void ProgressMeter::update(const ProgressSample& s) {
  if (!due(s.elapsed_s)) return;
  if (console_.terminal()) return show(s);
  if (!s.fraction) {
    // Off a terminal with no known length: a line every period, the first
    // once a period has passed.
    if (!shown_any_) shown_any_ = true, last_shown_s_ = s.elapsed_s;
    else if (s.elapsed_s - last_shown_s_ >= options_.plain_period_s) show(s);
    return;
  }
  const auto milestone = static_cast<int64_t>(std::floor(std::clamp(*s.fraction, 0.0, 1.0) / options_.milestone + 1e-9));
  if (milestone > last_milestone_) {
    last_milestone_ = milestone;
    show(s);
  } else {
    shown_any_ = true;
  }
}

void ProgressMeter::finish(const ProgressSample& s) {
  if (console_.quiet()) return;
  if (console_.terminal()) show(s);
  console_.end_status();
}

}  // namespace wallslam::core
