// The compressed EKF gives the EKF's answer: the same random sequence of
// predictions, augmentations and wall updates through both, with a small
// visible map so that points are brought up through chains of local maps.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cekf_backend.hpp"
#include "ekf_backend.hpp"
#include "wallslam/geometry/angles.hpp"
#include "measurement_models.hpp"
#include "wallslam/random.hpp"

using namespace wallslam;
using namespace wallslam::filters;

namespace {

struct Wall {
  int a, b;  // indices into the true points / the filters' point ids (the same order)
};

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

struct DriveResult {
  double max_pose_diff = 0;
  int max_depth = 0, moved_up = 0, refused = 0;
};

// Drives a robot around a ring of rooms, observing the walls near it.
DriveResult run(filters::EkfBackend& ekf, filters::CekfBackend& cekf, InitMethod init, int steps, uint64_t seed) {
  core::Rng rng(seed);
  // True walls: 60 short walls on a 40 m x 40 m square ring, corners shared.
  std::vector<Vec2> truth;
  std::vector<Wall> walls;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k <= 15; ++k) {
      const double u = -20 + 40.0 * k / 15;
      const Vec2 p = side == 0 ? Vec2(u, -24) : side == 1 ? Vec2(24, u) : side == 2 ? Vec2(-u, 24) : Vec2(-24, -u);
      truth.push_back(p);
      if (k > 0) walls.push_back({static_cast<int>(truth.size()) - 2, static_cast<int>(truth.size()) - 1});
    }
  const Eigen::Matrix3d p0 = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  ekf.reset({0, -18, 0}, p0);
  cekf.reset({0, -18, 0}, p0);
  std::vector<int> ids(truth.size(), -1);  // filter id of each true point
  SensorGeometry g;
  g.mount_x = 0.35;
  g.mount_z = 0.55;
  Eigen::Vector3d robot(0, -18, 0);
  DriveResult r;
  for (int step = 0; step < steps; ++step) {
    // Drive around the ring counter-clockwise, on a circle of radius 18 m.
    const Eigen::Vector3d delta(0.4, 0.0, 0.4 / 18.0);
    const Eigen::Matrix3d q = Eigen::Vector3d(1e-4, 4e-5, 2e-5).asDiagonal();
    robot = compose_pose(robot, delta, q).pose;
    const Eigen::Vector3d noisy = delta + Eigen::Vector3d(rng.normal(0, 0.01), rng.normal(0, 0.006), rng.normal(0, 0.004));
    ekf.predict(noisy, q);
    cekf.predict(noisy, q);
    g.pitch = 0.05 * std::sin(step * 0.1);
    g.roll = 0.03 * std::cos(step * 0.13);
    // Walls within 12 m.
    bool extended = false;
    for (const auto& w : walls) {
      const Vec2 mid = 0.5 * (truth[w.a] + truth[w.b]);
      if ((mid - robot.head<2>()).norm() > 12) continue;
      const WallPrediction z_true = predict_wall(robot, truth[w.a], truth[w.b], g);
      const Eigen::Matrix2d rcov = Eigen::Vector2d(1e-4, 1e-5).asDiagonal();
      const Eigen::Vector2d z = z_true.z + Eigen::Vector2d(rng.normal(0, 0.01), rng.normal(0, 0.003));
      if (ids[w.a] < 0 || ids[w.b] < 0) {
        // New endpoints, placed from the estimated pose.
        std::vector<Vec2> means;
        std::vector<int> which;
        Eigen::MatrixXd gp(0, 3);
        for (int p : {w.a, w.b}) {
          if (ids[p] >= 0) continue;
          const PointImage im = point_image(robot, truth[p], g);
          const PointPlacement placed = place_point(ekf.pose(), im.q, g);
          means.push_back(placed.point + Vec2(rng.normal(0, 0.05), rng.normal(0, 0.05)));
          gp.conservativeResize(gp.rows() + 2, 3);
          gp.bottomRows(2) = placed.dpoint_dpose;
          which.push_back(p);
        }
        const Eigen::MatrixXd c = 0.01 * Eigen::MatrixXd::Identity(gp.rows(), gp.rows());
        const auto a = ekf.add_points(means, gp, c, init, 4.0);
        const auto b = cekf.add_points(means, gp, c, init, 4.0);
        EXPECT_EQ(a, b);
        for (std::size_t k = 0; k < which.size(); ++k) ids[which[k]] = a[k];
      }
      bool accepted[2] = {false, false};
      for (FilterBackend* f : {static_cast<FilterBackend*>(&ekf), static_cast<FilterBackend*>(&cekf)}) {
        f->activate({ids[w.a], ids[w.b]});
        const WallPrediction pred = predict_wall(f->pose(), f->point(ids[w.a]), f->point(ids[w.b]), g);
        Eigen::Vector2d nu = z - pred.z;
        nu.y() = geometry::angle_diff(z.y(), pred.z.y());
        accepted[f == &ekf ? 0 : 1] = f->update({ids[w.a], ids[w.b]}, nu, pred.jacobian, rcov);
      }
      // Now and then a wall is seen to reach further: its end slides out.
      if (step % 23 == 0 && !extended) {
        extended = true;
        for (FilterBackend* f : {static_cast<FilterBackend*>(&ekf), static_cast<FilterBackend*>(&cekf)})
          f->extend_point(ids[w.b], ids[w.a], 1.03);
      }
      // Both take or both refuse each update (the paper's initialisation can
      // leave the covariance indefinite, and then some are refused).
      EXPECT_EQ(accepted[0], accepted[1]);
      r.refused += accepted[0] ? 0 : 1;
      r.max_pose_diff = std::max(r.max_pose_diff, (ekf.pose() - cekf.pose()).cwiseAbs().maxCoeff());
    }
    r.max_depth = std::max(r.max_depth, cekf.chain_depth());
  }
  r.moved_up = cekf.moved_up();
  return r;
}

void expect_equal_states(filters::EkfBackend& ekf, filters::CekfBackend& cekf, double tolerance = 1e-9) {
  cekf.global_update();
  Eigen::VectorXd xe, xc;
  Eigen::MatrixXd pe, pc;
  std::vector<int> ie, ic;
  ekf.full_state(xe, pe, ie);
  cekf.full_state(xc, pc, ic);
  ASSERT_EQ(xe.size(), xc.size());
  // Same order: permute the compressed filter's state into the EKF's.
  std::vector<Eigen::Index> perm = {0, 1, 2};
  std::map<int, Eigen::Index> where;
  for (std::size_t k = 0; k < ic.size(); ++k) where[ic[k]] = 3 + 2 * static_cast<Eigen::Index>(k);
  for (int id : ie) {
    perm.push_back(where.at(id));
    perm.push_back(where.at(id) + 1);
  }
  const Eigen::VectorXd xcp = xc(perm);
  const Eigen::MatrixXd pcp = pc(perm, perm);
  EXPECT_LT(relative_difference(xcp, xe), tolerance);
  EXPECT_LT(relative_difference(pcp, pe), tolerance);
}

}  // namespace

TEST(CekfEquivalence, SameAnswerAsTheEkfThroughAChainOfLocalMaps) {
  filters::EkfBackend ekf;
  filters::CekfOptions o;
  o.visible_map_max_points = 12;
  o.max_chain_depth = 100;  // no automatic global update: a deep chain
  filters::CekfBackend cekf(o);
  const DriveResult r = run(ekf, cekf, InitMethod::Full, 800, 1);
  EXPECT_GE(r.max_depth, 3);
  EXPECT_GT(r.moved_up, 20);  // points brought up from down the chain (the ring is driven twice)
  EXPECT_LT(r.max_pose_diff, 1e-9);
  expect_equal_states(ekf, cekf);
}

TEST(CekfEquivalence, ThePlainMapIsFrozenOnlyBeyondItsSizeAndTheChainThenGrowsAsBefore) {
  // The ring has 60 walls, 60 points; the plain map takes the first 40.
  filters::EkfBackend ekf;
  filters::CekfOptions o;
  o.visible_map_max_points = 12;
  o.plain_map_max_points = 40;
  o.max_chain_depth = 100;
  filters::CekfBackend cekf(o);
  const DriveResult early = run(ekf, cekf, InitMethod::Full, 60, 1);
  ASSERT_GT(cekf.point_ids().size(), 12u);  // more than a visible map holds...
  ASSERT_LT(cekf.point_ids().size(), 40u);
  EXPECT_EQ(early.max_depth, 0);             // ... and fewer than the plain map: one map
  EXPECT_EQ(cekf.visible_maps_started(), 1);
  EXPECT_EQ(early.moved_up, 0);
  EXPECT_LT(early.max_pose_diff, 1e-12);
  filters::EkfBackend ekf2;
  filters::CekfBackend cekf2(o);
  const DriveResult r = run(ekf2, cekf2, InitMethod::Full, 800, 1);
  EXPECT_GE(r.max_depth, 3);   // past 40 points, visible maps of 12 again
  EXPECT_GT(r.moved_up, 20);
  EXPECT_LT(r.max_pose_diff, 1e-9);
  expect_equal_states(ekf2, cekf2);
}

TEST(CekfEquivalence, PointsFromManyLevelsActivatedTogetherGiveTheSameAnswer) {
  filters::EkfBackend ekf;
  filters::CekfOptions o;
  o.visible_map_max_points = 12;
  o.max_chain_depth = 100;
  filters::CekfBackend cekf(o);
  run(ekf, cekf, InitMethod::Full, 400, 1);
  // Every point in one activation: some lie a level down, some many, and
  // each passes through levels the others have just come into.
  const std::vector<int> all = cekf.point_ids();
  std::set<int> levels;
  for (int id : all) levels.insert(cekf.point_level(id));
  ASSERT_GE(levels.size(), 3u);
  const int moved_before = cekf.moved_up();
  cekf.activate(all);
  for (int id : all) EXPECT_TRUE(cekf.is_current(id));
  EXPECT_GT(cekf.moved_up() - moved_before, static_cast<int>(all.size()) / 2);
  expect_equal_states(ekf, cekf);
}

TEST(CekfEquivalence, EquivalentForEachInitialisationAndWithMergesOfTheOldestMaps) {
  for (InitMethod init : {InitMethod::Paper, InitMethod::LargeVariance, InitMethod::Full}) {
    filters::EkfBackend ekf;
    filters::CekfOptions o;
    o.visible_map_max_points = 10;
    o.max_chain_depth = 3;  // the oldest maps merged along the way
    o.merge_work_per_step = 0;  // each merge at once
    o.composed_map_max_points = 0;  // each local map into the oldest on its own
    filters::CekfBackend cekf(o);
    const DriveResult r = run(ekf, cekf, init, 500, 7);
    EXPECT_GT(cekf.merges(), 1);
    EXPECT_LE(cekf.chain_depth(), 4);
    if (init == InitMethod::Paper) {
      // Dropping the new points' correlation with the rest of the map makes
      // the covariance indefinite (plugins/filters/ekf/README.md): updates get refused and
      // rounding is amplified, so the match is looser, but it is the same
      // filter.
      EXPECT_GT(r.refused, 0);
      EXPECT_LT(r.max_pose_diff, 1e-6);
      expect_equal_states(ekf, cekf, 1e-6);
    } else {
      EXPECT_EQ(r.refused, 0);
      EXPECT_LT(r.max_pose_diff, 1e-9);
      expect_equal_states(ekf, cekf);
    }
  }
}

TEST(CekfEquivalence, MergesSpreadOverManyStepsGiveTheSameAnswer) {
  filters::EkfBackend ekf;
  filters::CekfOptions o;
  o.visible_map_max_points = 10;
  o.max_chain_depth = 3;
  o.merge_work_per_step = 1;  // one column of the map per prediction
  o.composed_map_max_points = 0;
  filters::CekfBackend cekf(o);
  const DriveResult r = run(ekf, cekf, InitMethod::Full, 600, 7);
  EXPECT_GT(cekf.merges(), 1);
  EXPECT_GT(cekf.merging_steps(), 10 * cekf.merges());
  EXPECT_GT(cekf.chain_depth(), 3) << "the chain goes on growing while a merge is under way";
  EXPECT_LT(r.max_pose_diff, 1e-9);
  // The global update of the check comes in the middle of a merge.
  EXPECT_TRUE(cekf.merging());
  expect_equal_states(ekf, cekf);
  EXPECT_FALSE(cekf.merging());
}

TEST(CekfEquivalence, LocalMapsComposedBeforeTheyAreMergedGiveTheSameAnswer) {
  for (double work : {0.0, 1.0}) {
    filters::EkfBackend ekf;
    filters::CekfOptions o;
    o.visible_map_max_points = 10;
    o.max_chain_depth = 3;
    o.merge_work_per_step = work;
    o.composed_map_max_points = 30;  // about three local maps in one
    o.composition_cost_weight = 0;   // even where merges into the small oldest map cost less
    filters::CekfBackend cekf(o);
    const DriveResult r = run(ekf, cekf, InitMethod::Full, 600, 7);
    EXPECT_GT(cekf.compositions(), 5) << "work " << work;
    EXPECT_GT(cekf.merges(), 1) << "work " << work;
    // Each merge takes in the points of several local maps: fewer merges
    // than local maps beyond the chain's depth.
    EXPECT_LT(cekf.merges(), cekf.visible_maps_started() / 2) << "work " << work;
    EXPECT_GT(r.moved_up, 20);
    EXPECT_LT(r.max_pose_diff, 1e-9) << "work " << work;
    expect_equal_states(ekf, cekf);
  }
}

bool same_full_state(const filters::CekfBackend& a, const filters::CekfBackend& b) {
  Eigen::VectorXd xa, xb;
  Eigen::MatrixXd pa, pb;
  std::vector<int> ia, ib;
  a.full_state(xa, pa, ia);
  b.full_state(xb, pb, ib);
  return ia == ib && xa.size() == xb.size() && pa.size() == pb.size() && (xa.array() == xb.array()).all() &&
         (pa.array() == pb.array()).all();
}

TEST(CekfEquivalence, AMergeOnItsOwnThreadGivesTheSameBitsAtTheSameStep) {
  filters::CekfOptions o;
  o.visible_map_max_points = 10;
  o.max_chain_depth = 3;
  o.merge_work_per_step = 1;  // a column per step: the merge is under way at every check
  o.composed_map_max_points = 30;
  o.composition_cost_weight = 0;
  o.merge_in_background = false;
  filters::EkfBackend ekf_a, ekf_b;
  filters::CekfBackend sliced(o);
  o.merge_in_background = true;
  filters::CekfBackend threaded(o);
  run(ekf_a, sliced, InitMethod::Full, 600, 7);
  run(ekf_b, threaded, InitMethod::Full, 600, 7);
  EXPECT_GT(threaded.merges(), 1);
  EXPECT_EQ(threaded.merges(), sliced.merges());
  EXPECT_EQ(threaded.merging_steps(), sliced.merging_steps());
  ASSERT_TRUE(threaded.merging());
  EXPECT_TRUE((threaded.pose().array() == sliced.pose().array()).all());
  // A copy taken while the thread works waits for it and goes on alike.
  filters::CekfBackend copy = threaded;
  const Eigen::Matrix3d q = Eigen::Vector3d(1e-4, 4e-5, 2e-5).asDiagonal();
  while (sliced.merging()) {
    for (filters::CekfBackend* f : {&sliced, &threaded, &copy}) f->predict({0.1, 0, 0.01}, q);
    ASSERT_EQ(threaded.merging(), sliced.merging());
    ASSERT_EQ(copy.merging(), sliced.merging());
  }
  EXPECT_TRUE(same_full_state(threaded, sliced));
  EXPECT_TRUE(same_full_state(copy, sliced));
}

TEST(CekfEquivalence, UpdateCostDependsOnTheVisibleMapOnly) {
  filters::CekfOptions o;
  o.visible_map_max_points = 12;
  filters::CekfBackend cekf(o);
  filters::EkfBackend ekf;
  run(ekf, cekf, InitMethod::Full, 300, 3);
  EXPECT_LE(cekf.visible_points(), 12 + 2);
  EXPECT_GT(ekf.state_size(), 60u);
  EXPECT_EQ(ekf.state_size(), cekf.state_size());
}
