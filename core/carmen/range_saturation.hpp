#pragma once
// Lasers whose "no return" code is a plain range: a SICK that saturates at
// 50 m writes 50.00 for every beam that saw nothing, and many logs do not
// say where that is (no PARAM, or one that is wrong). Such readings are
// phantom walls on a circle around the robot, so they must be found from
// the data, the same way for every log:
//
//   Take the largest valid range of the whole log, v. The readings within
//   0.5 % below v are a saturation pile-up when there are at least 10 of
//   them, at least 0.1 % of all valid readings, and at least 5 times as
//   many as in the 0.5 % band just below. Then every reading in the top
//   band is "no return" (+inf), and the scans' range_max is the band's
//   lower edge.
//
// A real scene does not put a spike of returns at exactly the farthest
// distance the laser ever reported; a saturating laser does nothing else.

#include <optional>
#include <vector>

#include "carmen_timeline.hpp"

namespace wallslam::carmen {

struct SaturationFinding {
  double limit = 0;    // m: readings at or above are no return
  long readings = 0;   // how many were turned into no return
};

// Finds the pile-up and, when there is one, marks it in every scan.
std::optional<SaturationFinding> remove_range_saturation(std::vector<Event>& events);

}  // namespace wallslam::carmen
