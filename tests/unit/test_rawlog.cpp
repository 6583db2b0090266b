#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_support.hpp"
#include "wallslam/error.hpp"
#include "wallslam/mrpt/rawlog.hpp"
#include "mutator.hpp"

#include <sys/wait.h>

using namespace wallslam::core;
namespace mrpt_io = wallslam::mrpt_io;
using wallslam::test::TempDir;

namespace {

std::map<std::string, int> count_kinds(const std::filesystem::path& file) {
  mrpt_io::RawlogReader reader(file);
  mrpt_io::RawlogObservation o;
  std::map<std::string, int> counts;
  while (reader.next(o)) {
    std::visit([&](const auto& m) { counts[std::decay_t<decltype(m)>::getTypeName()]++; }, o.data);
  }
  return counts;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    count_kinds(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Rawlog, ReadsTheRealSenaLogInActionsSensoryFramesFormat) {
  const auto file = wallslam::test::sena_rawlog();
  if (file.empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  mrpt_io::RawlogReader reader(file);
  mrpt_io::RawlogObservation o;
  int scans = 0, odometry = 0;
  int64_t last = 0;
  while (reader.next(o)) {
    EXPECT_GE(o.utime, last);
    last = o.utime;
    if (auto* s = std::get_if<msgs::laser_scan_t>(&o.data)) {
      ++scans;
      EXPECT_EQ(s->nranges, static_cast<int>(s->ranges.size()));
      EXPECT_NEAR(s->angle_min, -M_PI / 2, 0.02);
    }
    if (std::holds_alternative<msgs::odometry_t>(o.data)) ++odometry;
  }
  EXPECT_EQ(reader.format(), mrpt_io::RawlogFormat::ActionsSensoryFrames);
  // 225 sensory frames, the first without an action before it.
  EXPECT_EQ(scans, 225);
  EXPECT_EQ(odometry, 224);
}

TEST(Rawlog, WriteThenReadRoundTrip) {
  TempDir dir("rawlog_roundtrip");
  {
    mrpt_io::RawlogWriter w(dir / "x.rawlog");
    msgs::laser_scan_t s{};
    s.utime = 1577836800000000 + 123456;
    s.angle_increment = static_cast<float>(M_PI / 180);
    s.angle_min = static_cast<float>(-M_PI / 2);
    s.range_max = 40;
    s.ranges.assign(181, 5.0f);
    s.ranges[3] = NAN;
    s.nranges = 181;
    s.sensor_pose[0] = 0.35;
    w.write(s);
    msgs::imu_t imu{};
    imu.utime = s.utime + 35000;
    imu.pitch = 0.1;
    imu.roll = -0.05;
    imu.gyro[2] = 0.3;
    w.write(imu);
    msgs::odometry_t odo{};
    odo.utime = s.utime + 50000;
    odo.x = 1.5;
    odo.theta = 0.2;
    w.write(odo);
  }
  mrpt_io::RawlogReader r(dir / "x.rawlog");
  mrpt_io::RawlogObservation o;
  ASSERT_TRUE(r.next(o));
  const auto& s = std::get<msgs::laser_scan_t>(o.data);
  EXPECT_EQ(o.label, "LASER");
  EXPECT_EQ(s.utime, 1577836800000000 + 123456);
  EXPECT_EQ(s.nranges, 181);
  EXPECT_TRUE(std::isnan(s.ranges[3]));
  EXPECT_FLOAT_EQ(s.ranges[4], 5.0f);
  EXPECT_NEAR(s.angle_increment, M_PI / 180, 1e-6);
  EXPECT_NEAR(s.sensor_pose[0], 0.35, 1e-9);
  ASSERT_TRUE(r.next(o));
  EXPECT_NEAR(std::get<msgs::imu_t>(o.data).pitch, 0.1, 1e-12);
  EXPECT_NEAR(std::get<msgs::imu_t>(o.data).gyro[2], 0.3, 1e-12);
  ASSERT_TRUE(r.next(o));
  EXPECT_NEAR(std::get<msgs::odometry_t>(o.data).x, 1.5, 1e-12);
  EXPECT_FALSE(r.next(o));
  EXPECT_EQ(r.format(), mrpt_io::RawlogFormat::ObservationsOnly);
}

TEST(Rawlog, TruncatedFileNamesRecordAndByte) {
  const auto file = wallslam::test::sena_rawlog();
  if (file.empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  TempDir dir("rawlog_truncated");
  const std::string bytes = wallslam::test::read_file(file);
  wallslam::test::write_file(dir / "cut.rawlog", bytes.substr(0, 100000));
  const std::string msg = error_of(dir / "cut.rawlog");
  EXPECT_NE(msg.find("cut.rawlog: record "), std::string::npos) << msg;
  EXPECT_NE(msg.find("(byte "), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST(Rawlog, GarbageEmptyAndMissingFiles) {
  TempDir dir("rawlog_garbage");
  wallslam::test::write_file(dir / "junk.rawlog", "this is not a rawlog, just text\n");
  EXPECT_NE(error_of(dir / "junk.rawlog").find("junk.rawlog: record 0 (byte 0): corrupt rawlog record"),
            std::string::npos)
      << error_of(dir / "junk.rawlog");
  wallslam::test::write_file(dir / "empty.rawlog", "");
  EXPECT_NE(error_of(dir / "empty.rawlog").find("empty rawlog"), std::string::npos);
  EXPECT_NE(error_of(dir / "missing.rawlog").find("no such rawlog file"), std::string::npos);
}

namespace {

// Mutant `seed` of MRPT's SENA rawlog (as shipped, or unpacked).
std::filesystem::path sena_mutant(const TempDir& dir, uint64_t seed, bool unpacked) {
  std::string bytes;
  if (unpacked) {
    const auto r = wallslam::test::run_shell("gzip -dc '" + wallslam::test::sena_rawlog().string() + "'");
    bytes = r.out;
  } else {
    bytes = wallslam::test::read_file(wallslam::test::sena_rawlog());
  }
  const auto file = dir / ("mutant_" + std::to_string(seed) + ".rawlog");
  wallslam::test::write_file(file, wallslam::fuzz::mutate_bytes(bytes, seed).bytes);
  return file;
}

struct ReadUntilError {
  int observations = 0;
  std::string error;
};

ReadUntilError read_until_error(const std::filesystem::path& file) {
  ReadUntilError r;
  try {
    mrpt_io::RawlogReader reader(file);
    mrpt_io::RawlogObservation o;
    while (reader.next(o)) ++r.observations;
  } catch (const InputError& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace

// Both mutants were found by scripts/mutants.sh: before the decoder ran in a
// child process, the first killed the whole run (MRPT follows a null pointer)
// and the second asked for gigabytes.
TEST(Rawlog, ARecordThatKillsMrptsDeserialiserIsAnErrorAndTheRecordsBeforeItAreKept) {
  if (wallslam::test::sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  TempDir dir("rawlog_killer");
  const auto r = read_until_error(sena_mutant(dir, 1000026, false));
  // The decoder says where it is before each record, and sends it at once,
  // so the record named is the one that killed it (not the last one whose
  // news happened to fill a pipe buffer).
  EXPECT_NE(r.error.find("record 83 (byte 92987): corrupt rawlog record: MRPT's deserialiser died reading it (SIG"),
            std::string::npos)
      << r.error;
  EXPECT_GE(r.observations, 80);
}

TEST(Rawlog, ALengthFieldAskingForGigabytesIsAnErrorNotAnExhaustedMachine) {
  if (wallslam::test::sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  TempDir dir("rawlog_huge");
  const auto r = read_until_error(sena_mutant(dir, 1000025, true));
  // Refused as too big (record 234 in a plain build); under AddressSanitizer
  // its allocator ends the decoder at an earlier over-budget length (record
  // 226, SIGABRT). Either way: an error naming the record, after the records
  // before it.
  EXPECT_NE(r.error.find(": record 2"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("corrupt rawlog record: "), std::string::npos) << r.error;
  EXPECT_GE(r.observations, 200);
}

// Found by the rawlog fuzzer: a sensory frame whose count of observations
// is corrupted to hundreds of millions. MRPT makes room for that many before
// reading one (within the memory budget; 35 s under AddressSanitizer). It
// is refused before MRPT reads the record.
TEST(Rawlog, ASensoryFrameClaimingMillionsOfObservationsIsRefusedAtOnce) {
  if (wallslam::test::sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  TempDir dir("rawlog_count");
  std::string bytes = wallslam::test::run_shell("gzip -dc '" + wallslam::test::sena_rawlog().string() + "'").out;
  const std::string frame = std::string(1, static_cast<char>(0x80 | 13)) + "CSensoryFrame";
  std::size_t at = bytes.find(frame);
  for (int k = 0; k < 10 && at != std::string::npos; ++k) at = bytes.find(frame, at + 1);  // the 11th frame
  ASSERT_NE(at, std::string::npos);
  const std::size_t count = at + frame.size() + 1;  // after the version byte
  for (int i = 0; i < 4; ++i) bytes[count + static_cast<std::size_t>(i)] = static_cast<char>(i == 3 ? 0x2f : 0x01);
  wallslam::test::write_file(dir / "count.rawlog", bytes);
  const auto r = read_until_error(dir / "count.rawlog");
  EXPECT_NE(r.error.find("(byte " + std::to_string(at) + "): corrupt rawlog record: a CSensoryFrame of 788594945 "
                         "objects (at most 65536)"),
            std::string::npos)
      << r.error;
  EXPECT_GE(r.observations, 10);
}

TEST(Rawlog, AReaderLeftUnfinishedEndsItsDecoder) {
  if (wallslam::test::sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  for (int i = 0; i < 50; ++i) {
    mrpt_io::RawlogReader reader(wallslam::test::sena_rawlog());
    mrpt_io::RawlogObservation o;
    ASSERT_TRUE(reader.next(o));
  }
  // Each destructor reaped its child: none is left to wait for.
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
}
