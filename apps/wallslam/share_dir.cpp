#include "share_dir.hpp"

#include "wallslam/registry.hpp"

namespace wallslam::app {

std::filesystem::path share_dir() {
  return (core::executable_dir() / ".." / "share" / "wallslam").lexically_normal();
}

}  // namespace wallslam::app
