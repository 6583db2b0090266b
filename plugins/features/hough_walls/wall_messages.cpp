#include "wall_messages.hpp"

#include <cmath>

namespace wallslam::features {

core::msgs::wall_observation_t to_message(const WallFeature& f) {
  core::msgs::wall_observation_t m{};
  const WallSegment& s = f.segment;
  m.map_id = f.map_id;
  m.track_id = f.track_id;
  m.origin = static_cast<int8_t>(f.origin);
  m.is_new_wall = f.new_wall ? 1 : 0;
  m.rho = s.raw_fit.line.rho;
  m.alpha = s.raw_fit.line.alpha;
  m.cov[0] = s.raw_fit.cov(0, 0);
  m.cov[1] = s.raw_fit.cov(0, 1);
  m.cov[2] = s.raw_fit.cov(1, 0);
  m.cov[3] = s.raw_fit.cov(1, 1);
  m.x0 = s.raw_first.x();
  m.y0 = s.raw_first.y();
  m.x1 = s.raw_last.x();
  m.y1 = s.raw_last.y();
  m.npoints = static_cast<int32_t>(s.beams.size());
  m.residual_std = static_cast<float>(s.h_fit.residual_std);
  m.length = static_cast<float>(s.length);
  for (int e = 0; e < 2; ++e) {
    const Vec2& end = e == 0 ? s.raw_first : s.raw_last;
    m.end_real[e] = 0;
    m.end_kind[e] = core::msgs::wall_observation_t::END_OPEN;
    m.end_bearing[e] = std::atan2(end.y(), end.x());
    m.end_var[e] = 0;
    m.corner_with[e] = -1;
  }
  return m;
}

ObservedWall from_message(const core::msgs::wall_observation_t& m) {
  return {Line{m.rho, m.alpha}, Vec2(m.x0, m.y0), Vec2(m.x1, m.y1)};
}

}  // namespace wallslam::features
