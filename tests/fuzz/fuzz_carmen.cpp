// The CARMEN / DP-SLAM log parser on any bytes: damage ends the reading with
// a report, never a crash.
#include "carmen_log.hpp"
#include "fuzz_input_file.hpp"
#include "wallslam/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto file = wallslam::fuzz::input_file(data, size, "input.log");
  try {
    wallslam::carmen::CarmenLogReader reader(file);
    wallslam::carmen::Record r;
    while (reader.next(r)) {
    }
  } catch (const wallslam::core::InputError&) {
  }
  return 0;
}
