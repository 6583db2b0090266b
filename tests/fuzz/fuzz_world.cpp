// The world loader on any bytes: an InputError naming the place, never a crash.
#include "fuzz_input_file.hpp"
#include "wallslam/error.hpp"
#include "world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto file = wallslam::fuzz::input_file(data, size, "world.yaml");
  try {
    wallslam::world::load_world(file);
  } catch (const wallslam::core::InputError&) {
  }
  return 0;
}
