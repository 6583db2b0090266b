#pragma once
// Where the installed data (robots, worlds, pipelines) is: share/wallslam
// next to the executable's prefix, in the build tree and in an install.

#include <filesystem>

namespace wallslam::app {

std::filesystem::path share_dir();

}  // namespace wallslam::app
