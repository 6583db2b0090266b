// The pipeline loader and validator on any bytes: a bad pipeline is a list
// of errors with places, never a crash or a runaway expansion.
#include "fuzz_input_file.hpp"
#include "wallslam/error.hpp"
#include "wallslam/pipeline.hpp"
#include "wallslam/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static wallslam::core::Registry registry = [] {
    wallslam::core::Registry r;
    r.load_default_locations();
    return r;
  }();
  const auto file = wallslam::fuzz::input_file(data, size, "pipeline.yaml");
  try {
    const auto config = wallslam::core::load_pipeline(file, wallslam::core::Variables());
    wallslam::core::validate_pipeline(config, registry);
  } catch (const wallslam::core::InputError&) {
  } catch (const wallslam::core::PipelineErrors&) {
  }
  return 0;
}
