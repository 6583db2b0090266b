// The TUM trajectory and relations readers on any bytes (the first byte picks
// which): an InputError naming the line, never a crash.
#include "fuzz_input_file.hpp"
#include "wallslam/error.hpp"
#include "wallslam/eval/trajectory.hpp"
#include "wallslam/io/tum.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool relations = data[0] & 1;
  const auto file = wallslam::fuzz::input_file(data + 1, size - 1, relations ? "input.relations" : "input.tum");
  try {
    if (relations) wallslam::eval::read_relations(file);
    else wallslam::core::io::read_tum(file);
  } catch (const wallslam::core::InputError&) {
  }
  return 0;
}
