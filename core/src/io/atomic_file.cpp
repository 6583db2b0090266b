#include "wallslam/io/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace wallslam::core::io {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
  temp_ = target_;
  // Keep the extension last: some writers choose the format by it.
  temp_.replace_filename("." + target_.stem().string() + ".tmp" + std::to_string(getpid()) +
                         target_.extension().string());
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  fs::rename(temp_, target_);
  committed_ = true;
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path(), std::ios::binary);
    if (!f) throw std::runtime_error("cannot write " + path.string());
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (!f) throw std::runtime_error("cannot write " + path.string());
  }
  out.commit();
}

}  // namespace wallslam::core::io
