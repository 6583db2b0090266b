#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "test_support.hpp"
#include "wallslam/io/atomic_file.hpp"

namespace fs = std::filesystem;
using wallslam::core::io::AtomicOutput;
using wallslam::core::io::write_file_atomic;
using wallslam::test::TempDir;

namespace {

// Runs `body` in a child process whose files may not grow past `limit_bytes`
// (how a full disk looks to a writer: writes fail part way); the child's
// exit status is body's return value.
int with_file_size_limit(rlim_t limit_bytes, const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    rlimit r{limit_bytes, limit_bytes};
    setrlimit(RLIMIT_FSIZE, &r);
    int rc = 99;
    try {
      rc = body();
    } catch (...) {
      rc = 98;
    }
    _exit(rc);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST(AtomicFile, WritesWholeFilesAndLeavesNoTemporary) {
  TempDir dir("atomic_whole");
  write_file_atomic(dir / "a.txt", "first\n");
  write_file_atomic(dir / "a.txt", "second\n");
  EXPECT_EQ(wallslam::test::read_file(dir / "a.txt"), "second\n");
  EXPECT_EQ(wallslam::test::list_files(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTruncatedOne) {
  TempDir dir("atomic_full");
  write_file_atomic(dir / "old.txt", "the old content\n");
  const std::string big(20000, 'x');
  // 0: threw as it should; 1: wrote a file it could not have written whole.
  const int rc = with_file_size_limit(4096, [&] {
    try {
      write_file_atomic(dir / "old.txt", big);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).find("old.txt") != std::string::npos ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(wallslam::test::read_file(dir / "old.txt"), "the old content\n");
  EXPECT_EQ(wallslam::test::list_files(dir.path()), std::vector<std::string>{"old.txt"});
}

TEST(AtomicFile, AStreamThatFailsPartWayIsNotCommitted) {
  TempDir dir("atomic_stream");
  const int rc = with_file_size_limit(4096, [&] {
    AtomicOutput out(dir / "stream.tum");
    std::ofstream f(out.temp_path());
    for (int i = 0; i < 2000; ++i) f << i << " 0.000000 0.000000 0 0 0 0 1\n";
    try {
      out.commit(f);
    } catch (const std::runtime_error&) {
      return 0;
    }
    return 1;
  });
  EXPECT_EQ(rc, 0);
  EXPECT_FALSE(fs::exists(dir / "stream.tum"));
  EXPECT_TRUE(wallslam::test::list_files(dir.path()).empty());
}

TEST(AtomicFile, NeverReplacesAnythingButARegularFile) {
  TempDir dir("atomic_special");
  ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0600), 0);
  fs::create_directories(dir / "folder");
  fs::create_symlink(dir / "elsewhere", dir / "link");
  for (const char* name : {"pipe", "folder", "link"}) {
    try {
      write_file_atomic(dir / name, "x");
      ADD_FAILURE() << name << " was replaced";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
}

TEST(AtomicFile, TemporariesOfAKilledWriterAreRemovedOnTheNextWrite) {
  TempDir dir("atomic_stale");
  // A process id that is certainly not running: a child that has ended.
  const pid_t gone = fork();
  if (gone == 0) _exit(0);
  waitpid(gone, nullptr, 0);
  const std::string stale = ".metrics.tmp" + std::to_string(gone) + ".json";
  wallslam::test::write_file(dir / stale, "{ half a file");
  wallslam::test::write_file(dir / ".other.tmp1.json", "not ours: another output's name");
  write_file_atomic(dir / "metrics.json", "{}\n");
  EXPECT_FALSE(fs::exists(dir / stale));
  EXPECT_TRUE(fs::exists(dir / ".other.tmp1.json"));
  EXPECT_EQ(wallslam::test::read_file(dir / "metrics.json"), "{}\n");
}

TEST(AtomicFile, AWriterThatReportsFailureLeavesNothing) {
  TempDir dir("atomic_false");
  EXPECT_THROW(wallslam::core::io::write_atomic(dir / "p.png", [](const std::string&) { return false; }),
               std::runtime_error);
  EXPECT_TRUE(wallslam::test::list_files(dir.path()).empty());
}
