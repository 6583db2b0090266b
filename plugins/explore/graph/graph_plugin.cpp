// graph: the paper's proposed explorer, decision points as a graph (see
// README.md).

#include "edge_travel.hpp"
#include "explore_graph.hpp"
#include "explore_node.hpp"
#include "choice_view.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::explore {

class GraphExplorer : public Strategy {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("graph", core::PluginKind::Explore,
                       "The paper's proposed explorer: decision points as nodes, driven edges as edges, open choices "
                       "per node; plans through the graph to the nearest open choice, then drives home");
    ExploreNode::add_common_interface(s);
    EdgeTravel::add_params(s);
    s.param("merge_radius", 4.0, "m", "A decision this close to a known node is that node").range(0.5, 100);
    s.param("known_radius", 6.0, "m", "A choice ending this close to a known node leads somewhere known").range(0, 100);
    s.param("seen_range", 25.0, "m",
            "How far along each beam the occupancy grid notes what the laser looked at (a return, the ground, or "
            "nothing at all): what the choices could still show (0: not noted, and choices never close for it)")
        .range(0, 200);
    s.param("seen_radius", 20.0, "m",
            "A choice whose corridor, and the ground within this of its end, the laser has already looked at "
            "(all but `unseen_share` of it), with little there seen only from beyond `free_range` (`far_share`), "
            "leads nowhere new (0: off)")
        .range(0, 100);
    s.param("unseen_share", 0.1, "", "Share of those cells that may not be looked at yet (open ground beyond)").range(0, 1);
    s.param("far_share", 0.02, "", "Share of them that may hold obstacles seen only from afar").range(0, 1);
    return s;
  }

  explicit GraphExplorer(ExplorerParts& parts)
      : parts_(parts),
        travel_(parts, EdgeTravel::gap_options(parts.context.params())),
        graph_(graph_options(parts.context.params())),
        seen_range_(parts.context.params().get_double("seen_range")),
        seen_radius_(parts.context.params().get_double("seen_radius")),
        unseen_share_(parts.context.params().get_double("unseen_share")),
        far_share_(parts.context.params().get_double("far_share")) {}

 private:
  static GraphOptions graph_options(const core::Params& p) {
    GraphOptions g;
    g.merge_radius = p.get_double("merge_radius");
    g.known_radius = p.get_double("known_radius");
    return g;
  }

  Action explore(const Pose2& pose) override {
    if (target_ >= 0) return follow_route(pose);
    EdgeTravel::Step s = travel_.step(pose);
    if (!s.deciding) return s.action;
    node_ = graph_.visit(pose.position(), s.choices, node_);
    close_seen_choices();
    return choose(pose);
  }

  // Choices that would show nothing new: the laser has looked along their
  // corridor and around where they end, and from near enough at whatever
  // stands there.
  void close_seen_choices() {
    // Without the grid's note of what was looked at, nothing is known seen.
    if (seen_radius_ <= 0 || seen_range_ <= 0) return;
    const OccupancyGrid& grid = parts_.surroundings.grid();
    const std::vector<uint8_t> open = open_unknown(grid);
    const int closed = graph_.close_seen([&](const Vec2& from, const Choice& c) {
      const ChoiceView v = choice_view(grid, open, parts_.region, from, c, seen_radius_);
      return v.unknown <= unseen_share_ * v.cells && v.far_obstacles <= far_share_ * v.cells;
    });
    if (closed > 0) parts_.context.metrics().count("choices_seen", closed);
  }

  // Here if this node has an open choice, else the nearest node that has.
  Action choose(const Pose2& pose) {
    if (take_open_choice(pose, node_)) return Action::drive(travel_.edge()->end());
    const auto target = graph_.nearest_open(node_);
    if (!target) return Action::finished();
    route_ = graph_.route(node_, *target);
    target_ = *target;
    parts_.set_mode("to_open_choice");
    parts_.motion.forget_progress();
    parts_.context.metrics().count("replans");
    return follow_route(pose);
  }

  // Takes the node's first open choice in the order forward, left, right,
  // back relative to the way the robot came.
  bool take_open_choice(const Pose2& pose, int node) {
    const auto& choices = graph_.node(node).choices;
    for (Turn t : {Turn::Forward, Turn::Left, Turn::Right, Turn::Back})
      for (std::size_t i = 0; i < choices.size(); ++i)
        if (choices[i].open && choices[i].choice.turn == t) {
          graph_.take(node, i);
          travel_.take(pose, choices[i].choice);
          parts_.context.metrics().count(std::string("turns.") + to_string(t));
          return true;
        }
    return false;
  }

  Action follow_route(const Pose2& pose) {
    while (!route_.empty() && (graph_.node(route_.front()).at - pose.position()).norm() < parts_.goal_radius) {
      node_ = route_.front();
      route_.erase(route_.begin());
    }
    if (route_.empty()) {
      target_ = -1;
      return choose(pose);
    }
    if (parts_.motion.stalled(20, 1.0) && !detouring_) {
      if (auto d = parts_.motion.detour(pose, graph_.node(route_.front()).at)) {
        detour_ = *d;
        detouring_ = true;
        parts_.motion.forget_progress();
        parts_.context.metrics().count("detours");
      }
    }
    if (detouring_) {
      if ((detour_ - pose.position()).norm() > parts_.goal_radius && !parts_.motion.stalled(20, 1.0)) return Action::drive(detour_);
      detouring_ = false;
      parts_.motion.forget_progress();
    }
    if (parts_.motion.stalled(40, 1.0)) {
      // The way there is blocked now: give the target's choices up.
      parts_.context.metrics().count("unreachable_targets");
      const auto& choices = graph_.node(target_).choices;
      for (std::size_t i = 0; i < choices.size(); ++i) graph_.take(target_, i);
      route_.clear();
      target_ = -1;
      parts_.motion.forget_progress();
      return choose(pose);
    }
    return Action::drive(graph_.node(route_.front()).at);
  }

  std::optional<std::vector<Vec2>> way_home(const Pose2& /*pose*/) const override {
    if (node_ < 0 || graph_.nodes().empty()) return std::nullopt;
    std::vector<Vec2> out;
    for (int n : graph_.route(node_, 0)) out.push_back(graph_.node(n).at);
    if (out.empty()) return std::nullopt;
    return out;
  }

  std::vector<DecisionPoint> decision_points() const override {
    std::vector<DecisionPoint> out;
    for (const auto& n : graph_.nodes())
      out.push_back({n.at, static_cast<int>(n.choices.size()), n.open_choices()});
    return out;
  }

  ExplorerParts& parts_;
  EdgeTravel travel_;
  ExploreGraph graph_;
  double seen_range_, seen_radius_, unseen_share_, far_share_;
  int node_ = -1;      // the node the robot was last at
  int target_ = -1;    // the node it is driving to through the graph
  std::vector<int> route_;
  Vec2 detour_ = Vec2::Zero();
  bool detouring_ = false;
};

}  // namespace wallslam::explore

WALLSLAM_PLUGIN(wallslam::explore::StrategyPlugin<wallslam::explore::GraphExplorer>)
