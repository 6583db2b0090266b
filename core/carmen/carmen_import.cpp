#include "carmen_import.hpp"

#include "range_saturation.hpp"
#include "wallslam/error.hpp"

namespace wallslam::carmen {

namespace {

// The odometry events perturbed as one chain, in event order.
void perturb(std::vector<Event>& events, const OdometryNoise& noise, uint64_t seed) {
  OdometryPerturber perturber(noise, seed);
  for (auto& e : events)
    if (auto* odo = std::get_if<core::msgs::odometry_t>(&e.message)) *odo = perturber.next(*odo);
}

}  // namespace

Timeline import_log(const std::filesystem::path& log, const ImportSettings& settings) {
  CarmenLogReader reader(log, settings.read);
  Timeline timeline = build_timeline(reader, settings.timing);
  if (timeline.events.empty())
    throw core::InputError(core::SourceLocation(log.string()), "no odometry or laser record in the log");
  if (!settings.read.max_range)
    if (const auto s = remove_range_saturation(timeline.events)) {
      timeline.report.saturation_limit = s->limit;
      timeline.report.saturated_ranges = s->readings;
    }
  if (settings.noise.enabled) perturb(timeline.events, settings.noise, settings.seed);
  return timeline;
}

}  // namespace wallslam::carmen
