// The explorers' parts: fat scans, the edge frame and gap watching, the
// repulsion field and its shell, choices, the decision machine's
// statistics, the graph's bookkeeping, the obstacle memory, the occupancy
// grid and frontier search.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "avoidance.hpp"
#include "choices.hpp"
#include "decision_machine.hpp"
#include "edge_frame.hpp"
#include "explore_graph.hpp"
#include "choice_view.hpp"
#include "fat_scan.hpp"
#include "frontiers.hpp"
#include "obstacle_memory.hpp"
#include "occupancy_grid.hpp"

namespace wallslam::explore {
namespace {

// A straight wall along y = d (robot frame: to the left), points where
// beams 1 degree apart from the origin land, out to `reach` each way.
std::vector<Vec2> wall_at(double d, double reach = 40.0) {
  std::vector<Vec2> out;
  for (double a = 1; a < 180; a += 1.0) {
    const double t = a * M_PI / 180;
    const double r = d / std::sin(t);
    if (r > reach) continue;
    out.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return out;
}

TEST(FatScan, CorridorIsBlockedOnlyByPointsWithinHalfItsWidth) {
  const std::vector<Vec2> pts{{5.0, 1.4}, {8.0, -1.6}, {12.0, 0.0}};
  EXPECT_DOUBLE_EQ(fat_scan(pts, 0.0, 3.0, 40.0), 5.0);   // (5, 1.4) is inside the 1.5 m half width
  EXPECT_DOUBLE_EQ(fat_scan(pts, 0.0, 2.0, 40.0), 12.0);  // narrower: only the point ahead
  EXPECT_DOUBLE_EQ(fat_scan({}, 1.0, 3.0, 40.0), 40.0);   // nothing: the laser's reach
  // Behind the robot does not count.
  EXPECT_DOUBLE_EQ(fat_scan({{-3.0, 0.0}}, 0.0, 3.0, 40.0), 40.0);
}

TEST(FatScan, AllRoundScansFindTheOpenDirection) {
  // A box 20 m square around the robot with an opening to the east.
  std::vector<Vec2> pts;
  for (double s = -10; s <= 10; s += 0.2) {
    pts.push_back({s, 10});
    pts.push_back({s, -10});
    pts.push_back({-10, s});
    if (std::abs(s) > 3) pts.push_back({10, s});
  }
  const double step = M_PI / 180;
  const auto fat = fat_scans(pts, 3.0, 40.0, step);
  ASSERT_EQ(fat.size(), 360u);
  // Free to the laser's reach only through the opening.
  for (std::size_t k = 0; k < fat.size(); ++k) {
    const double bearing = -M_PI + static_cast<double>(k) * step;
    if (fat[k] >= 40.0) {
      EXPECT_LT(std::abs(bearing), 0.2) << bearing;
    }
  }
  EXPECT_DOUBLE_EQ(fat[180], 40.0);  // east
  EXPECT_NEAR(fat[90], 10.0, 0.3);  // west (-90 deg): the wall
}

TEST(EdgeFrame, YRunsAlongTheEdgeAndXToItsRight) {
  const EdgeFrame e({1, 1}, {1, 11});  // northwards
  EXPECT_DOUBLE_EQ(e.length(), 10.0);
  EXPECT_NEAR(e.heading(), M_PI / 2, 1e-12);
  const Vec2 p = e.to_edge({3, 4});  // 2 m east (right), 3 m along
  EXPECT_NEAR(p.x(), 2.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  EXPECT_TRUE(e.to_world(p).isApprox(Vec2(3, 4)));
}

TEST(GapWatcher, ReportsTheEndOfAWallAlongOneSide) {
  // A wall 3 m to the right from y = 0 to 20, nothing on the left; the
  // robot drives along y.
  std::vector<Vec2> wall;
  for (double y = 0; y <= 20; y += 0.2) wall.push_back({3.0, y});
  GapWatcher g(GapOptions{});
  GapWatcher::Side side = GapWatcher::kLeft;
  double gap_at = -1;
  for (double y = 2; y <= 30 && gap_at < 0; y += 0.5) {
    std::vector<Vec2> seen;
    for (const auto& p : wall)
      if (std::abs(p.y() - y) < 6) seen.push_back(p);
    if (g.update(seen, y, &side)) gap_at = y;
  }
  EXPECT_TRUE(g.blocked(GapWatcher::kRight) || gap_at > 0);
  ASSERT_GT(gap_at, 0) << "no gap reported";
  EXPECT_EQ(side, GapWatcher::kRight);
  // The opening has to reach gap_length beside the robot: past the end.
  EXPECT_GT(gap_at, 20.0);
  EXPECT_LT(gap_at, 26.0);
}

TEST(GapWatcher, AnOpenSideIsNoGap) {
  GapWatcher g(GapOptions{});
  GapWatcher::Side side;
  for (double y = 0; y < 30; y += 0.5) EXPECT_FALSE(g.update({}, y, &side));
}

TEST(Avoidance, AWallPushesBackAsHardAsTheGoalPullsAtTheShellRadius) {
  // Goal straight into a wall at distance d: closer than the shell the push
  // wins, further away the pull.
  const Avoidance a(AvoidanceOptions{});
  auto net_towards_wall = [&](double d) { return (a.push(wall_at(d, 8.0), {}) + a.goal_pull() * Vec2::UnitY()).y(); };
  EXPECT_LT(net_towards_wall(0.7), 0);
  EXPECT_GT(net_towards_wall(1.2), 0);
  // The balance point, by bisection.
  double lo = 0.3, hi = 3.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (net_towards_wall(mid) < 0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(lo, 0.9, 0.1);
}

TEST(Avoidance, SonarWeighsAFifthOfTheLaser) {
  const Avoidance a(AvoidanceOptions{});
  const std::vector<Vec2> p{{2.0, 0.0}};
  EXPECT_NEAR(a.push(p, {}).norm(), 5 * a.push({}, p).norm(), 1e-12);
}

TEST(Avoidance, CommandsStayWithinTheLimits) {
  AvoidanceOptions o;
  o.max_speed = 0.8;
  o.max_turn_rate = 0.9;
  const Avoidance a(o);
  const Command ahead = a.steer({10, 0}, {}, {});
  EXPECT_NEAR(ahead.v, 0.8, 1e-9);
  EXPECT_NEAR(ahead.w, 0.0, 1e-9);
  const Command behind = a.steer({-10, 0.1}, {}, {});
  EXPECT_DOUBLE_EQ(behind.v, 0.0);  // turn first
  EXPECT_NEAR(std::abs(behind.w), 0.9, 1e-9);
  // A wall right ahead: no forward speed.
  EXPECT_LE(a.steer({10, 0}, {{0.5, 0.0}, {0.5, 0.2}}, {}).v, 0.0);
}

TEST(Avoidance, TurnsOnTheSpotOnlyWhereTheCornersSweepClear) {
  AvoidanceOptions o;  // a body 1.05 m by 0.80 m about its turning axis
  o.max_turn_rate = 0.9;
  const Avoidance a(o);
  // Nothing near: the turn, within the limits.
  const Command free = a.turn(2.0, {{3.0, 0.0}}, {});
  EXPECT_DOUBLE_EQ(free.v, 0.0);
  EXPECT_NEAR(free.w, 0.9, 1e-12);
  // A bench the sonar sees beside the front left corner, which a turn to
  // the left swings into: back off first, no turn.
  const Command back = a.turn(0.6, {}, {{0.45, 0.45}});
  EXPECT_LT(back.v, 0.0);
  EXPECT_DOUBLE_EQ(back.w, 0.0);
  // Beside the rear right corner, which a turn to the left swings into: forward.
  EXPECT_GT(a.turn(0.6, {{-0.45, -0.45}}, {}).v, 0.0);
  // The same two, turning to the right: those corners swing away.
  EXPECT_NEAR(a.turn(-0.6, {{0.45, 0.45}, {-0.45, -0.45}}, {}).w, -0.6, 1e-12);
  // Beside the body's middle but beyond what its corners reach: the turn.
  EXPECT_NEAR(a.turn(0.6, {{0.0, 0.75}}, {}).w, 0.6, 1e-12);
}

TEST(Avoidance, BoxedInItTurnsTheWayThatIsClearOrWaits) {
  const Avoidance a(AvoidanceOptions{});
  // Something just ahead and just behind (no room to edge along), and by
  // the front left corner: a turn to the left would sweep into it; to the
  // right is clear.
  const std::vector<Vec2> boxed = {{0.45, 0.45}, {0.56, 0.0}, {-0.56, 0.0}};
  const Command right = a.turn(0.6, boxed, {});
  EXPECT_DOUBLE_EQ(right.v, 0.0);
  EXPECT_NEAR(right.w, -0.6, 1e-12);
  // By the front right corner too: it stays put rather than sweep into anything.
  std::vector<Vec2> shut = boxed;
  shut.push_back({0.45, -0.45});
  const Command none = a.turn(0.6, shut, {});
  EXPECT_DOUBLE_EQ(none.v, 0.0);
  EXPECT_DOUBLE_EQ(none.w, 0.0);
}

TEST(Avoidance, ASonarEchoIsAheadIfItsConeReachesAhead) {
  // An echo 0.8 m off at 50 degrees lies just outside the lane ahead on its
  // bearing; 15 degrees nearer the axis (the cone's edge) it is in it.
  const Vec2 echo(0.8 * std::cos(50 * M_PI / 180), 0.8 * std::sin(50 * M_PI / 180));
  AvoidanceOptions wide;
  wide.sonar_half_cone = 15 * M_PI / 180;
  const double plain = Avoidance(AvoidanceOptions{}).steer({10, 0}, {}, {echo}).v;
  const double coned = Avoidance(wide).steer({10, 0}, {}, {echo}).v;
  EXPECT_GT(plain, 0.0);
  EXPECT_LT(coned, 0.5 * plain);
}

TEST(ObstacleMemory, CarriesPointsByTheMotionAndReplacesWhatTheScanCovers) {
  ObstacleMemory m(40);
  m.replace(-M_PI / 2, M_PI / 2, {{5, 0}, {0.5, 3}});
  ASSERT_EQ(m.points().size(), 2u);
  // Drive 2 m forward: the point ahead is 3 m ahead now.
  m.move(geometry::Pose2{2, 0, 0});
  bool found = false;
  for (const auto& p : m.points()) found = found || p.isApprox(Vec2(3, 0), 1e-9);
  EXPECT_TRUE(found);
  // A new scan of the front with nothing in it clears the front only.
  m.replace(-M_PI / 2, M_PI / 2, {});
  const auto left = m.points();
  ASSERT_EQ(left.size(), 1u);  // (0.5, 3) moved to (-1.5, 3): behind, kept
  EXPECT_TRUE(left[0].isApprox(Vec2(-1.5, 3), 1e-9));
}

TEST(ObstacleMemory, ASonarClearsItsOwnConeAsItSeesItNotBearingsFromTheCentre) {
  ObstacleMemory m(6);
  // A bench seen 0.12 m ahead of the front right corner's sonar (at (0.5,
  // -0.4), looking 45 degrees right), and a post straight out in its cone.
  const Vec2 bench(0.62, -0.40), post(1.5, -1.4);
  m.replace(-M_PI, M_PI, {bench, post});
  // That sonar now hears nothing within 6 m: the post, in its cone, is
  // gone; the bench, within the body's reach (0.75 m) beside the sonar and
  // out of its cone, though on a bearing from the centre the cone spans,
  // stays.
  m.replace_cone({0.5, -0.4}, -M_PI / 4, M_PI / 12, 6.0, std::nullopt, 0.75);
  const auto left = m.points();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_TRUE(left[0].isApprox(bench, 1e-12));
  // An echo at 1 m: it is put; beyond the body's reach the cone's bearings
  // from the centre are cleared as a scan clears its own (the post's bin).
  m.replace(-M_PI, M_PI, {bench, post});
  m.replace_cone({0.5, -0.4}, -M_PI / 4, M_PI / 12, 1.0, Vec2(1.2, -1.1), 0.75);
  const auto now = m.points();
  ASSERT_EQ(now.size(), 2u);
  EXPECT_TRUE(now[0].isApprox(bench, 1e-12) || now[1].isApprox(bench, 1e-12));
  EXPECT_TRUE(now[0].isApprox(Vec2(1.2, -1.1), 1e-12) || now[1].isApprox(Vec2(1.2, -1.1), 1e-12));
}

TEST(Choices, SixSectorsBecomeAtMostFourTurnsByTheirBearing) {
  // A corridor running east-west: long fat scans east and west, short
  // ones elsewhere; a long diagonal to the north-east counts as forward.
  const double step = M_PI / 180;
  std::vector<double> fat(360, 2.0);
  auto set = [&](double deg, double len) { fat[static_cast<std::size_t>(std::lround(deg + 180))] = len; };
  set(0, 38);     // east
  set(35, 20);    // north-east diagonal
  set(180 - 1, 30);  // west
  const Region r;
  const auto c = make_choices(fat, step, {0, 0}, 0.0, 0.0, r, ChoiceOptions{});
  std::map<Turn, Choice> by;
  for (const auto& x : c) by[x.turn] = x;
  ASSERT_EQ(c.size(), 2u);
  ASSERT_TRUE(by.count(Turn::Forward));
  ASSERT_TRUE(by.count(Turn::Back));
  EXPECT_NEAR(by[Turn::Forward].length, 36.0, 1e-9);  // keeps 2 m short of the obstacle
  EXPECT_NEAR(by[Turn::Back].bearing, 179 * M_PI / 180, 1e-9);
}

TEST(Choices, TheRegionClipsThem) {
  std::vector<double> fat(360, 40.0);
  Region r{-10, -100, 10, 100};
  const auto c = make_choices(fat, M_PI / 180, {0, 0}, 0.0, M_PI / 2, r, ChoiceOptions{});
  for (const auto& x : c) {
    EXPECT_TRUE(r.contains(x.end, 2.0 - 1e-9)) << to_string(x.turn);
    if (x.turn == Turn::Forward) {
      EXPECT_NEAR(x.length, 38.0, 1e-9);  // north: only the obstacle
    }
  }
}

TEST(DecisionMachine, TransitionsFollowTheTable) {
  DecisionMachine m(11);
  const std::vector<Turn> all{Turn::Forward, Turn::Right, Turn::Back, Turn::Left};
  std::map<std::pair<int, int>, int> n;
  std::map<int, int> from;
  for (int i = 0; i < 40000; ++i) {
    const int s = m.state();
    m.decide(all);
    ++n[{s, m.state()}];
    ++from[s];
  }
  const auto table = DecisionMachine::default_table();
  for (int s = 0; s < DecisionMachine::kStates; ++s) {
    ASSERT_GT(from[s], 500) << DecisionMachine::state_name(s);
    for (int t = 0; t < DecisionMachine::kStates; ++t) {
      const double p = table[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)];
      EXPECT_NEAR(double(n[{s, t}]) / from[s], p, 4 * std::sqrt(p * (1 - p) / from[s]) + 1e-9)
          << DecisionMachine::state_name(s) << " -> " << DecisionMachine::state_name(t);
    }
  }
}

TEST(DecisionMachine, FavoursFullCircuitsOverAlternation) {
  // With every turn available, runs of four lefts (or rights) in a row are
  // far likelier than left-right-left-right.
  DecisionMachine m(5);
  const std::vector<Turn> all{Turn::Forward, Turn::Right, Turn::Back, Turn::Left};
  std::vector<Turn> taken;
  for (int i = 0; i < 20000; ++i) taken.push_back(static_cast<Turn>(m.decide(all)));
  int circuits = 0, alternations = 0;
  for (std::size_t i = 3; i < taken.size(); ++i) {
    const Turn a = taken[i - 3], b = taken[i - 2], c = taken[i - 1], d = taken[i];
    if (a == b && b == c && c == d && (a == Turn::Left || a == Turn::Right)) ++circuits;
    if (a == Turn::Left && b == Turn::Right && c == Turn::Left && d == Turn::Right) ++alternations;
  }
  EXPECT_GT(circuits, 10 * std::max(1, alternations));
}

TEST(DecisionMachine, SameSeedSameChoicesAndNothingAvailableIsNoChoice) {
  DecisionMachine a(3), b(3);
  const std::vector<Turn> two{Turn::Left, Turn::Back};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.decide(two), b.decide(two));
  EXPECT_EQ(a.decide({}), -1);
}

Choice choice_towards(const Vec2& from, double bearing_deg, double length, Turn t = Turn::Forward) {
  Choice c;
  c.turn = t;
  c.bearing = bearing_deg * M_PI / 180;
  c.length = length;
  c.end = from + length * Vec2(std::cos(c.bearing), std::sin(c.bearing));
  return c;
}

TEST(ExploreGraph, NodesMergeEdgesLinkAndKnownChoicesClose) {
  ExploreGraph g;
  // A at the origin with choices east and north.
  const int a = g.visit({0, 0}, {choice_towards({0, 0}, 0, 20), choice_towards({0, 0}, 90, 20, Turn::Left)}, -1);
  EXPECT_EQ(g.open_choices(), 2);
  g.take(a, 0);  // drive east
  // B 20 m east, reached from A: its choice back west runs along the edge.
  const int b = g.visit({20, 0}, {choice_towards({20, 0}, 180, 20, Turn::Back), choice_towards({20, 0}, 90, 20, Turn::Left)}, a);
  EXPECT_NE(a, b);
  EXPECT_EQ(g.node(b).neighbours, std::vector<int>{a});
  EXPECT_FALSE(g.node(b).choices[0].open);  // back along the edge just driven
  EXPECT_TRUE(g.node(b).choices[1].open);
  EXPECT_EQ(g.open_choices(), 2);  // A north, B north
  // A decision 2 m from B is B.
  EXPECT_EQ(g.visit({21.5, 1}, {}, b), b);
  // C north of B, and then D north of A, right next to where A's north
  // choice ends: that choice leads somewhere known now.
  g.take(b, 1);
  const int c = g.visit({20, 20}, {choice_towards({20, 20}, 180, 18, Turn::Left)}, b);
  const int d = g.visit({2, 20}, {}, c);
  EXPECT_FALSE(g.node(a).choices[1].open);
  EXPECT_FALSE(g.node(c).choices[0].open);  // leads to D
  EXPECT_EQ(g.open_choices(), 0);
  EXPECT_FALSE(g.nearest_open(d).has_value());
  EXPECT_EQ(g.route(d, a), (std::vector<int>{d, c, b, a}));
}

TEST(ExploreGraph, PlansToTheNearestOpenChoiceThroughTheGraph) {
  ExploreGraph g;
  const int a = g.visit({0, 0}, {choice_towards({0, 0}, -90, 30)}, -1);  // open, south
  const int b = g.visit({30, 0}, {}, a);
  const int c = g.visit({60, 0}, {choice_towards({60, 0}, 90, 30)}, b);  // open, north
  const int d = g.visit({80, 0}, {}, c);
  ASSERT_TRUE(g.nearest_open(d).has_value());
  EXPECT_EQ(*g.nearest_open(d), c);
  EXPECT_EQ(*g.nearest_open(b), a);  // 30 m either way: the lower index
  EXPECT_EQ(g.route(d, a), (std::vector<int>{d, c, b, a}));
  EXPECT_TRUE(g.route(d, 99).empty());
}

// Beams from `from` all round, ending on the walls of a 20 m box with a
// 6 m opening on its east side (the beams through it see nothing).
std::vector<Beam> box_scan(const Vec2& from) {
  std::vector<Beam> beams;
  for (int k = 0; k < 360; ++k) {
    const double a = k * M_PI / 180;
    const Vec2 u(std::cos(a), std::sin(a));
    double t = 1e9;
    if (std::abs(u.x()) > 1e-9) t = std::min(t, ((u.x() > 0 ? 10 : -10) - from.x()) / u.x());
    if (std::abs(u.y()) > 1e-9) t = std::min(t, ((u.y() > 0 ? 10 : -10) - from.y()) / u.y());
    const Vec2 hit = from + t * u;
    const bool opening = std::abs(hit.x() - 10) < 1e-6 && std::abs(hit.y()) < 3;
    beams.push_back({from, opening ? Vec2(from + 30 * u) : hit, !opening});
  }
  return beams;
}

GridOptions long_beams() {
  GridOptions o;
  o.free_range = 30;
  return o;
}

TEST(OccupancyGrid, BeamsClearFreeSpaceAndMarkWhatTheyHit) {
  OccupancyGrid g({-20, -20, 20, 20}, long_beams());
  for (int i = 0; i < 3; ++i) g.insert(box_scan({0, 0}));
  EXPECT_EQ(g.state_at({0, 0}), OccupancyGrid::kFree);
  EXPECT_EQ(g.state_at({5, 5}), OccupancyGrid::kFree);
  EXPECT_EQ(g.state_at({-9.9, 0}), OccupancyGrid::kOccupied);  // the cell the wall's hits end in
  EXPECT_EQ(g.state_at({0, -15}), OccupancyGrid::kUnknown);  // behind a wall
  EXPECT_EQ(g.state_at({15, 0}), OccupancyGrid::kFree);      // through the opening
  EXPECT_TRUE(g.line_clear({0, 0}, {15, 0}, 0.6));
  EXPECT_FALSE(g.line_clear({0, 0}, {-15, 0}, 0.6));
}

TEST(OccupancyGrid, NotesWhatTheBeamsLookedAtUpToTheSeenRange) {
  GridOptions o;
  o.free_range = 5;
  o.seen_range = 8;
  OccupancyGrid g({-20, -20, 20, 20}, o);
  g.insert(box_scan({0, 0}));
  EXPECT_TRUE(g.seen_at({7, 0}));                             // not cleared (beyond 5 m), but looked at
  EXPECT_EQ(g.state_at({7, 0}), OccupancyGrid::kUnknown);
  EXPECT_FALSE(g.seen_at({9, 0}));                            // beyond 8 m
  EXPECT_FALSE(g.seen_at({0, -15}));                          // behind a wall
  EXPECT_FALSE(OccupancyGrid({-20, -20, 20, 20}).seen_at({0, 0}));  // seen_range 0: nothing noted
}

TEST(OccupancyGrid, BeamsClearNoFurtherThanTheFreeRange) {
  GridOptions o;
  o.free_range = 5;
  OccupancyGrid g({-20, -20, 20, 20}, o);
  for (int i = 0; i < 3; ++i) g.insert(box_scan({0, 0}));
  EXPECT_EQ(g.state_at({4, 0}), OccupancyGrid::kFree);
  EXPECT_EQ(g.state_at({7, 0}), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.state_at({-9.9, 0}), OccupancyGrid::kUnknown);  // the wall is beyond it: not marked either
}

TEST(ChoiceView, AChoiceInsideWhatTheBeamsSawShowsNothingNewOneThroughTheOpeningDoes) {
  GridOptions o;
  o.seen_range = 12;
  OccupancyGrid g({-20, -20, 20, 20}, o);
  g.insert(box_scan({0, 0}));
  const Region region{-20, -20, 20, 20};
  // West across the box to 2 m short of its wall: all of it seen.
  const auto open = open_unknown(g);
  EXPECT_EQ(choice_view(g, open, region, {0, 0}, choice_towards({0, 0}, 180, 7), 2).unknown, 0);
  // East out through the opening, beyond the 12 m the beams looked.
  const ChoiceView east = choice_view(g, open, region, {0, 0}, choice_towards({0, 0}, 0, 18), 6);
  EXPECT_GT(east.unknown, east.cells / 3);
  // Cells outside the region do not count: a choice wholly outside it has nothing to show.
  EXPECT_EQ(choice_view(g, open, Region{-1, -1, 1, 1}, {5, 5}, choice_towards({5, 5}, 0, 4), 1).cells, 0);
}

TEST(ChoiceView, TheInsideOfABuildingSeenAllRoundIsNotGroundLeftToSee) {
  GridOptions o;
  o.seen_range = 20;
  OccupancyGrid g({-20, -20, 20, 20}, o);
  // A 4 m box, seen from all four sides by beams that end on its walls.
  std::vector<Beam> beams;
  for (double t = -1.9; t < 2; t += 0.25) {
    beams.push_back({{-10, t}, {-2, t}, true});
    beams.push_back({{10, t}, {2, t}, true});
    beams.push_back({{t, -10}, {t, -2}, true});
    beams.push_back({{t, 10}, {t, 2}, true});
  }
  g.insert(beams);
  const auto open = open_unknown(g);
  const auto at = [&](const Vec2& p) {
    const Eigen::Vector2i c = g.cell(p);
    return open[static_cast<std::size_t>(g.index(c.x(), c.y()))];
  };
  EXPECT_FALSE(g.seen_at({0, 0}));
  EXPECT_EQ(at({0, 0}), 0);   // inside: not looked at, and nowhere to go
  EXPECT_EQ(at({0, 15}), 1);  // beyond the beams' starts: open ground not looked at yet
  EXPECT_EQ(at({0, 6}), 0);   // looked at
}

TEST(ChoiceView, AWallSeenOnlyFromAfarIsStillToBeSeenFromNear) {
  GridOptions o;
  o.free_range = 5;
  o.seen_range = 12;
  OccupancyGrid g({-20, -20, 20, 20}, o);
  g.insert(box_scan({0, 0}));  // every wall 10 m off: beyond the free range
  const Region region{-20, -20, 20, 20};
  const Choice west = choice_towards({0, 0}, 180, 8);
  EXPECT_GT(choice_view(g, open_unknown(g), region, {0, 0}, west, 2).far_obstacles, 0);
  g.insert(box_scan({-6, 0}));  // 4 m from the west wall
  EXPECT_EQ(choice_view(g, open_unknown(g), region, {0, 0}, west, 2).far_obstacles, 0);
}

TEST(ExploreGraph, ChoicesTheTestCallsSeenClose) {
  ExploreGraph g;
  const int a = g.visit({0, 0}, {choice_towards({0, 0}, 0, 20), choice_towards({0, 0}, 90, 20, Turn::Left)}, -1);
  EXPECT_EQ(g.close_seen([](const Vec2&, const Choice& c) { return std::abs(c.bearing) < 0.1; }), 1);
  EXPECT_FALSE(g.node(a).choices[0].open);
  EXPECT_TRUE(g.node(a).choices[1].open);
  EXPECT_EQ(g.close_seen([](const Vec2&, const Choice&) { return false; }), 0);
  EXPECT_EQ(g.open_choices(), 1);
}

TEST(FrontierSearch, FindsTheWayOutOfTheBoxAndAPathToIt) {
  OccupancyGrid g({-20, -20, 20, 20}, long_beams());
  for (int i = 0; i < 3; ++i) g.insert(box_scan({0, 0}));
  FrontierSearch f;
  const auto frontiers = f.search(g, {0, 0}, Region{-20, -20, 20, 20});
  ASSERT_FALSE(frontiers.empty());
  // Every frontier lies beyond the opening (the box is known all round).
  for (const auto& fr : frontiers) EXPECT_GT(fr.goal_xy.x(), 10.0);
  const auto path = f.path_to(g, frontiers.front().goal);
  ASSERT_GE(path.size(), 2u);
  EXPECT_LT((path.front() - Vec2(0, 0)).norm(), 0.5);
  EXPECT_NEAR(frontiers.front().distance, (frontiers.front().goal_xy - Vec2(0, 0)).norm(), 2.0);
  // Nothing outside a region that ends inside the box.
  EXPECT_TRUE(f.search(g, {0, 0}, Region{-9, -9, 9, 9}).empty());
}

// The box seen from inside, then its opening (x = 10.5) hit all across by
// beams from x = `from` (grazed returns, the ground of a slope).
OccupancyGrid box_closed_by_hits_from(double from) {
  OccupancyGrid g({-20, -20, 20, 20}, long_beams());
  for (int i = 0; i < 3; ++i) g.insert(box_scan({0, 0}));
  std::vector<Beam> across;
  for (double y = -4; y <= 4; y += 0.25) across.push_back({{from, y}, {10.5, y}, true});
  for (int i = 0; i < 3; ++i) g.insert(across);
  return g;
}

TEST(FrontierSearch, FrontiersBeyondAWayOutClosedBehindTheRobotAreReachedOverItsTracks) {
  // The robot came into the box through its opening; hits across the
  // opening (returns grazed in a cluttered corner) then close it.
  OccupancyGrid g = box_closed_by_hits_from(0);
  FrontierSearch f;
  const Region everywhere{-20, -20, 20, 20};
  EXPECT_TRUE(f.search(g, {0, 0}, everywhere).empty()) << "no way out through free cells";
  for (double x = 0; x <= 18; x += 0.2) g.mark_driven({x, 0});
  const auto frontiers = f.search(g, {0, 0}, everywhere, /*through_driven=*/true);
  ASSERT_FALSE(frontiers.empty());
  for (const auto& fr : frontiers) EXPECT_GT(fr.goal_xy.x(), 10.0);
  EXPECT_GE(f.path_to(g, frontiers.front().goal).size(), 2u);
}

TEST(FrontierSearch, CellsDrivenOverStayPassableWhateverTheBeamsSayLater) {
  // Out through the box's opening and on east; then something (the ground
  // of a slope, say) is hit right across that way out.
  OccupancyGrid g = box_closed_by_hits_from(16);
  FrontierSearch f;
  const Eigen::Vector2i home = g.cell({0, 0});
  f.plan(g, {18, 0});
  EXPECT_TRUE(f.path_to(g, home).empty()) << "the hits close the opening";
  for (double x = 0; x <= 18; x += 0.2) g.mark_driven({x, 0});
  EXPECT_TRUE(g.driven(g.cell({12, 0}).x(), g.cell({12, 0}).y()));
  f.plan(g, {18, 0});
  EXPECT_TRUE(f.path_to(g, home).empty()) << "only when asked for";
  f.plan(g, {18, 0}, /*through_driven=*/true);
  const auto path = f.path_to(g, home);
  ASSERT_GE(path.size(), 2u);
  EXPECT_LT((path.back() - Vec2(0, 0)).norm(), 0.5);
}

}  // namespace
}  // namespace wallslam::explore
