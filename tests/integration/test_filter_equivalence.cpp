// The compressed EKF equals the EKF on a recorded sequence of thousands of
// scans of simulated wall observations: the same associations (recorded from
// the EKF, replayed into the compressed filter), the same pose at every
// scan, and the same state and covariance after a global update, with
// points brought up through chains of several local maps.

#include <gtest/gtest.h>
#include <lcm/eventlog.h>

#include <iostream>
#include <map>
#include <memory>

#include "cekf_backend.hpp"
#include "ekf_backend.hpp"
#include "test_support.hpp"
#include "wall_slam.hpp"
#include "wallslam/messages.hpp"

using namespace wallslam;
using namespace wallslam::test;
namespace msgs = wallslam::core::msgs;

namespace {

struct Recording {
  std::vector<msgs::motion_t> motions;
  std::map<int64_t, msgs::wall_observations_t> walls;  // by scan time
};

template <class Msg>
Msg decode(const lcm_eventlog_event_t* ev) {
  Msg m;
  EXPECT_GE(m.decode(ev->data, 0, ev->datalen), 0);
  return m;
}

Recording read_recording(const std::filesystem::path& file) {
  Recording r;
  lcm_eventlog_t* log = lcm_eventlog_create(file.c_str(), "r");
  EXPECT_NE(log, nullptr);
  if (!log) return r;
  while (lcm_eventlog_event_t* ev = lcm_eventlog_read_next_event(log)) {
    const std::string channel(ev->channel, static_cast<std::size_t>(ev->channellen));
    if (channel == "MOTION") r.motions.push_back(decode<msgs::motion_t>(ev));
    if (channel == "WALL_OBS") {
      const auto w = decode<msgs::wall_observations_t>(ev);
      r.walls[w.utime] = w;
    }
    lcm_eventlog_free_event(ev);
  }
  lcm_eventlog_destroy(log);
  return r;
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(FilterEquivalence, CompressedEqualsEkfOnTwoThousandRecordedScans) {
  TempDir dir("filter_equivalence");
  // 440 s of the mock town route at 5 Hz, the EKF in the loop.
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "--set", "slam.plugin=ekf",
                          "--set", "sim.params.duration=440", "--var", "SEED=5", "--out", (dir / "run").string(),
                          "--record", (dir / "run.lcmlog").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Recording rec = read_recording(dir / "run.lcmlog");
  ASSERT_GE(rec.walls.size(), 2000u);

  filters::WallSlamOptions options;
  filters::CekfOptions small;
  small.visible_map_max_points = 24;  // a deep chain
  small.max_chain_depth = 1000;
  filters::WallSlam ekf(std::make_unique<filters::EkfBackend>(), options);
  filters::WallSlam cekf(std::make_unique<filters::CekfBackend>(small), options);
  const auto& cekf_backend = static_cast<const filters::CekfBackend&>(cekf.backend());
  filters::DecisionLog decisions;
  ekf.record_decisions(&decisions);
  cekf.replay_decisions(&decisions);

  const Eigen::Vector3d start(-95, 54, 0);
  ekf.start(start, Eigen::Matrix3d::Zero());
  cekf.start(start, Eigen::Matrix3d::Zero());
  double worst_pose = 0;
  int deepest = 0, scans = 0;
  for (const auto& m : rec.motions) {
    for (filters::WallSlam* s : {&ekf, &cekf}) {
      s->predict(m);
      s->prior_message(m.utime);
    }
    auto it = rec.walls.find(m.utime);
    if (it == rec.walls.end()) continue;
    ekf.observe_walls(it->second);
    cekf.observe_walls(it->second);
    ++scans;
    worst_pose = std::max(worst_pose, (ekf.backend().pose() - cekf.backend().pose()).cwiseAbs().maxCoeff());
    deepest = std::max(deepest, cekf_backend.chain_depth());
  }
  EXPECT_GE(scans, 2000);
  EXPECT_GT(ekf.stats().wall_updates, 2000);
  EXPECT_GE(deepest, 3);
  EXPECT_GT(cekf_backend.moved_up(), 50);
  // The right-angle measurements reach down the chain to the axis wall.
  EXPECT_GT(cekf.stats().right_angle_updates, 10);
  EXPECT_GT(cekf.stats().right_angle_headings, 10);
  EXPECT_EQ(cekf.stats().right_angle_updates, ekf.stats().right_angle_updates);
  EXPECT_EQ(cekf.stats().right_angle_headings, ekf.stats().right_angle_headings);
  EXPECT_LT(worst_pose, 1e-9);

  cekf.global_update();
  Eigen::VectorXd xe, xc;
  Eigen::MatrixXd pe, pc;
  std::vector<int> ie, ic;
  ekf.backend().full_state(xe, pe, ie);
  cekf.backend().full_state(xc, pc, ic);
  ASSERT_EQ(xe.size(), xc.size());
  std::map<int, Eigen::Index> where;
  for (std::size_t k = 0; k < ic.size(); ++k) where[ic[k]] = 3 + 2 * static_cast<Eigen::Index>(k);
  std::vector<Eigen::Index> perm = {0, 1, 2};
  for (int id : ie) {
    perm.push_back(where.at(id));
    perm.push_back(where.at(id) + 1);
  }
  const double dx = relative_difference(xc(perm), xe), dp = relative_difference(pc(perm, perm), pe);
  EXPECT_LT(dx, 1e-9);
  EXPECT_LT(dp, 1e-9);
  std::cout << "scans " << scans << ", wall updates " << ekf.stats().wall_updates << ", endpoint updates "
            << ekf.stats().endpoint_updates << ", states " << xe.size() << ", deepest chain " << deepest
            << ", move-ups " << cekf_backend.moved_up() << ", worst pose difference " << worst_pose
            << ", state " << dx << ", covariance " << dp << " (relative)\n";
}
