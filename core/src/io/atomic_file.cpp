#include "wallslam/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace wallslam::core::io {

namespace fs = std::filesystem;

namespace {

const std::string kTempMark = ".tmp";

[[noreturn]] void fail(const fs::path& target, const std::string& why) {
  throw std::runtime_error("cannot write " + target.string() + ": " + why);
}

std::string errno_text(int error) { return error ? std::strerror(error) : "write failed"; }

// "<stem>.tmp<pid><ext>" beside the target, as made below.
std::string temp_name(const fs::path& target, pid_t pid) {
  return "." + target.stem().string() + kTempMark + std::to_string(pid) + target.extension().string();
}

// Temporaries of this target whose writer is no longer running.
void remove_stale_temps(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = "." + target.stem().string() + kTempMark, ext = target.extension().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() + ext.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == getpid() || (kill(pid, 0) != 0 && errno == ESRCH)) {
      std::error_code rm;
      if (entry.is_regular_file(rm)) fs::remove(entry.path(), rm);
    }
  }
}

void sync_to_disk(const fs::path& file, const fs::path& target) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(target, std::string("its temporary file is gone: ") + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0 && error != EINVAL) fail(target, std::strerror(error));
}

}  // namespace

// Only a missing file or a regular file may be replaced.
void check_replaceable_output(const fs::path& target) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (ec || st.type() == fs::file_type::not_found || st.type() == fs::file_type::regular) return;
  fail(target, "it exists and is not a regular file (a device, folder, pipe or link is never replaced)");
}

void throw_write_failed(const fs::path& target) { fail(target, errno_text(errno)); }

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  check_replaceable_output(target_);
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
  remove_stale_temps(target_);
  // Keep the extension last: some writers choose the format by it.
  temp_ = target_;
  temp_.replace_filename(temp_name(target_, getpid()));
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  if (!fs::is_regular_file(temp_, ec)) fail(target_, "nothing was written");
  sync_to_disk(temp_, target_);
  check_replaceable_output(target_);
  fs::rename(temp_, target_, ec);
  if (ec) fail(target_, ec.message());
  committed_ = true;
}

void AtomicOutput::commit(std::ofstream& stream) {
  errno = 0;
  if (stream.is_open()) {
    stream.flush();
    stream.close();
  }
  if (!stream) fail(target_, errno_text(errno));
  commit();
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  AtomicOutput out(path);
  std::ofstream f(out.temp_path(), std::ios::binary);
  if (!f) fail(path, errno_text(errno));
  f.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit(f);
}

}  // namespace wallslam::core::io
