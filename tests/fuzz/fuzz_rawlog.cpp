// The rawlog reader on any bytes: it may refuse them (InputError), never crash.
#include "fuzz_input_file.hpp"
#include "wallslam/error.hpp"
#include "wallslam/mrpt/rawlog.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto file = wallslam::fuzz::input_file(data, size, "input.rawlog");
  try {
    wallslam::mrpt_io::RawlogReader reader(file);
    wallslam::mrpt_io::RawlogObservation o;
    while (reader.next(o)) {
    }
  } catch (const wallslam::core::InputError&) {
  }
  return 0;
}
