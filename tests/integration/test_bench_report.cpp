// scripts/bench_report.py on measurements made up for the test: what it
// takes from Google Benchmark's JSON and the pipelines' metrics, and how it
// judges the performance targets.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

// One benchmark's aggregates: the mean is a decoy, the median is what counts.
std::string aggregates(const std::string& name, double mean, double median, const std::string& unit,
                       const std::string& counters = "") {
  std::string out;
  for (const auto& [kind, t] : {std::pair{"mean", mean}, std::pair{"median", median}})
    out += std::string(out.empty() ? "" : ",") + R"({"name": ")" + name + "_" + kind + R"(", "run_name": ")" + name +
           R"(", "run_type": "aggregate", "aggregate_name": ")" + kind + R"(", "real_time": )" + std::to_string(t) +
           R"(, "cpu_time": )" + std::to_string(t) + R"(, "time_unit": ")" + unit + "\"" + counters + "}";
  return out;
}

void write_fixture(const TempDir& dir) {
  write_file(dir / "bench/raw/bench_filters.json",
             R"({"context": {"host_name": "not-to-be-copied", "executable": "/not/to/be/copied"}, "benchmarks": [)" +
                 aggregates("BM_ScanUpdate_Ekf/50", 99, 100, "us", R"(, "walls": 50)") + "," +
                 aggregates("BM_ScanUpdate_Ekf/2000", 1, 400, "ms", R"(, "walls": 2000)") + "," +
                 aggregates("BM_ScanUpdate_Cekf/50", 1, 60, "us") + "," +
                 aggregates("BM_ScanUpdate_Cekf/2000", 1, 30000, "ns") + "]}");
  write_file(dir / "bench/raw/bench_wall_extraction.json",
             R"({"benchmarks": [)" + aggregates("BM_RangeWeightedHough/prior:1", 1, 18, "us") + "]}");
  // The rawlog pipeline: 1,000 s of input in 2 s, the chain 1,500x; its process took 4 s of CPU.
  write_file(dir / "bench/runs/slam_rawlog_mock_town/metrics.json", R"({"pipeline": "slam_rawlog.yaml",
    "sim_duration_s": 1000, "real_time_factor": 500, "processing_real_time_factor": 1500,
    "timing": {"wall_s": 2, "source_s": 1.33, "stages": {
      "slam": {"calls": 10, "total_s": 0.5, "median_us": 10, "p99_us": 90, "max_us": 100},
      "walls": {"calls": 10, "total_s": 0.2, "median_us": 5, "p99_us": 9, "max_us": 12}}}})");
  write_file(dir / "bench/runs/slam_rawlog_mock_town.time", "2.00 3.50 0.50 102400\n");
  write_file(dir / "bench/runs/icp_rawlog_mock_town/metrics.json",
             R"({"pipeline": "icp_rawlog.yaml", "sim_duration_s": 1000, "processing_real_time_factor": 40})");
  write_file(dir / "bench/runs/icp_rawlog_mock_town.time", "20.0 30.0 2.0 204800\n");
}

CommandResult report(const TempDir& dir) {
  return run_shell("/usr/bin/python3 '" + (source_dir() / "scripts/bench_report.py").string() + "' --bench '" +
                   (dir / "bench").string() + "' --build '" + WALLSLAM_BINARY_DIR + "' --docs '" +
                   (dir / "docs").string() + "'");
}

}  // namespace

TEST(BenchReport, TakesMediansAndJudgesEveryTarget) {
  TempDir dir("bench_report");
  write_fixture(dir);
  const auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(read_file(dir / "bench/results.json"));

  // Medians, in microseconds whatever the unit; nothing of the host copied.
  std::map<std::string, double> cpu_us;
  for (const auto& b : results["benchmarks"]) cpu_us[b["name"]] = b["cpu_us"];
  EXPECT_DOUBLE_EQ(cpu_us["BM_ScanUpdate_Ekf/50"], 100);
  EXPECT_DOUBLE_EQ(cpu_us["BM_ScanUpdate_Ekf/2000"], 400e3);
  EXPECT_DOUBLE_EQ(cpu_us["BM_ScanUpdate_Cekf/2000"], 30);
  EXPECT_EQ(read_file(dir / "bench/results.json").find("not-to-be-copied"), std::string::npos);
  EXPECT_EQ(read_file(dir / "bench/results.json").find("/not/to/be/copied"), std::string::npos);
  EXPECT_FALSE(results["machine"]["compiler"].get<std::string>().empty());

  // The process's own clock: 1,000 s of input over 2 s elapsed; 4 s of CPU.
  const auto slam = results["pipelines"]["slam_rawlog_mock_town"];
  EXPECT_DOUBLE_EQ(slam["process_real_time_factor"].get<double>(), 500);
  EXPECT_DOUBLE_EQ(slam["process_cpu_s"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(slam["peak_rss_mb"].get<double>(), 100);

  // chain 1,500x >= 1,000x: met; process 500x >= 500x: met; ICP 32 s / 4 s = 8x < 10x: not; walls 18 us <= 20: met.
  std::vector<bool> met;
  for (const auto& t : results["targets"]) met.push_back(t["met"].get<bool>());
  EXPECT_EQ(met, (std::vector<bool>{true, true, false, true}));

  const std::string md = read_file(dir / "docs/performance.md");
  EXPECT_NE(md.find("| slam | 10 | 0.500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| no |"), std::string::npos);
  EXPECT_NE(md.find("8.0×"), std::string::npos);
  // With matplotlib the plots are drawn and linked; without, the page says so.
  const bool plotted = std::filesystem::exists(dir / "docs/performance/scan_update.png");
  EXPECT_EQ(md.find("performance/scan_update.png") != std::string::npos, plotted);
  EXPECT_EQ(md.find("python3-matplotlib missing") != std::string::npos, !plotted);
}

TEST(BenchReport, NoMeasurementsIsAnErrorNotAnEmptyPage) {
  TempDir dir("bench_report_empty");
  std::filesystem::create_directories(dir / "bench/raw");
  const auto r = run_shell("/usr/bin/python3 '" + (source_dir() / "scripts/bench_report.py").string() + "' --bench '" +
                           (dir / "bench").string() + "' --docs '" + (dir / "docs").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("no benchmark results"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "docs/performance.md"));
}

TEST(BenchReport, JudgesTheCityDrive) {
  TempDir dir("bench_report_city");
  write_fixture(dir);
  write_file(dir / "bench/raw/bench_filters.json",
             R"({"benchmarks": [)" + aggregates("BM_ScanUpdate_Ekf/5000", 1, 2, "s") + "," +
                 aggregates("BM_ScanUpdate_Cekf/5000", 1, 40, "us") + "]}");
  // 25,000 s of input in 250 s (100x), 2,400 walls, the SLAM stage's p99 from 80 us to 9 ms, at worst 60 ms.
  write_file(dir / "bench/runs/city_1km/metrics.json", R"({"pipeline": "slam_sim.yaml", "sim_duration_s": 25000,
    "interrupted": false, "nodes": {"slam": {"counters": {"walls": 2400}}},
    "timing": {"wall_s": 250, "stages": {"slam": {"calls": 100, "total_s": 50, "median_us": 1, "p99_us": 9000,
      "max_us": 60000, "p99_first_minute_us": 80, "p99_last_minute_us": 9000}}}})");
  write_file(dir / "bench/runs/city_1km/ate.json", R"({"ate_rmse_m": 0.9})");
  write_file(dir / "bench/runs/city_1km.time", "250.0 240.0 5.0 3145728\n");
  // MRPT's icp-slam app on the mock town rawlog: 40 s of CPU against the pipeline's 4 s.
  write_file(dir / "bench/runs/icp_slam_app_mock_town.app.time", "41.0 39.0 1.0 51200\n");
  // On the real log it was cut: 300 s elapsed, 300 s of CPU so far, against 2 s.
  write_file(dir / "bench/runs/slam_rawlog_aces/metrics.json", R"({"pipeline": "slam_rawlog.yaml", "sim_duration_s": 800})");
  write_file(dir / "bench/runs/slam_rawlog_aces.time", "1.50 1.80 0.20 102400\n");
  write_file(dir / "bench/runs/icp_slam_app_aces.app.time", "300.0 299.0 1.0 51200\n");
  write_file(dir / "bench/runs/icp_slam_app_aces.app.cut", "cut\n");
  const auto r = report(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(read_file(dir / "bench/results.json"));
  std::map<std::string, bool> met;
  for (const auto& t : results["targets"]) met[t["target"]] = t["met"].get<bool>();
  EXPECT_TRUE(met.at("city_1km: the drive completes"));
  EXPECT_TRUE(met.at("city_1km: ≥ 2,000 walls in the final map"));
  EXPECT_FALSE(met.at("city_1km: SLAM p99 of the last minute ≤ 2× the first's"));
  EXPECT_TRUE(met.at("city_1km: no scan's SLAM over 100 ms"));
  EXPECT_FALSE(met.at("city_1km: whole process ≥ 200× real time"));
  EXPECT_TRUE(met.at("≥ 10× less CPU than MRPT's icp-slam app (mock_town rawlog, whole process)"));
  const std::string md = read_file(dir / "docs/performance.md");
  EXPECT_NE(md.find("| 25,000 | 250.0 | 100× | 3,072 | 2400 | 0.90 m | 80.0 / 9,000.0 µs | 60.0 ms |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("the EKF 2,000.0 ms and the compressed EKF 40.0 µs: 50,000× more"), std::string::npos) << md;
  EXPECT_NE(md.find("| mock_town | 2.00 / 4.00 / 100 | 41.00 / 40.00 / 50 | 10.0× |"), std::string::npos) << md;
  EXPECT_NE(md.find("| aces | 1.50 / 2.00 / 100 | ≥ 300.00 / ≥ 300.00 / 50 | ≥ 150.0× |"), std::string::npos) << md;
  EXPECT_TRUE(met.at("≥ 10× less CPU than MRPT's icp-slam app (aces rawlog, whole process)"));
}
