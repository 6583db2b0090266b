#include "test_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace wallslam::test {

namespace fs = std::filesystem;

fs::path source_dir() { return WALLSLAM_SOURCE_DIR; }
fs::path share_dir() { return source_dir() / "share"; }

fs::path datasets_dir() {
  const fs::path d = (source_dir() / ".." / "shared" / "datasets").lexically_normal();
  return fs::is_directory(d) ? d : fs::path();
}

fs::path mrpt_datasets_dir() { return "/usr/share/mrpt/datasets"; }

fs::path sena_rawlog() {
  const fs::path f = mrpt_datasets_dir() / "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
  return fs::exists(f) ? f : fs::path();
}

fs::path cli() { return WALLSLAM_CLI; }

TempDir::TempDir(const std::string& name) {
  path_ = fs::path(WALLSLAM_BINARY_DIR) / "test_tmp" / (name + "_" + std::to_string(getpid()));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!std::getenv("WALLSLAM_KEEP_TEST_FILES")) fs::remove_all(path_, ec);
}

static std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

CommandResult run_shell(const std::string& command) {
  static int counter = 0;
  const fs::path base = fs::path(WALLSLAM_BINARY_DIR) / "test_tmp";
  fs::create_directories(base);
  const std::string stem = (base / ("cmd_" + std::to_string(getpid()) + "_" + std::to_string(counter++))).string();
  const std::string full = "( " + command + " ) >" + stem + ".out 2>" + stem + ".err";
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(stem + ".out");
  r.err = read_file(stem + ".err");
  fs::remove(stem + ".out");
  fs::remove(stem + ".err");
  return r;
}

CommandResult run_cli(const std::vector<std::string>& args, const std::string& env) {
  std::string cmd = env.empty() ? "" : env + " ";
  cmd += quote(cli().string());
  for (const auto& a : args) cmd += " " + quote(a);
  return run_shell(cmd);
}

void add_sets(std::vector<std::string>& args, const std::vector<std::string>& sets) {
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& file, const std::string& content) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << content;
}

int count_of(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto i = text.find(part); i != std::string::npos; i = text.find(part, i + 1)) ++n;
  return n;
}

std::vector<std::string> list_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir).string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace wallslam::test
