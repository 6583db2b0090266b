#pragma once
// The graph explorer's bookkeeping (the paper's proposed improvement, §VI):
// decision points are nodes, driven edges are edges, and every node keeps
// the choices it had that nobody has followed yet. A choice is closed when
// it is taken, when it leads to a place already known (towards a node
// within its length, or where the laser has already seen everything: the
// caller's test), or when it runs along an edge already driven. Plans
// go through the graph to the nearest node that still has an open choice.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "choices.hpp"

namespace wallslam::explore {

struct GraphOptions {
  double merge_radius = 4.0;        // m: a decision this close to a node is that node
  double known_radius = 6.0;        // m: a choice ending this close to a node leads somewhere known
  double same_direction = 0.5236;   // rad (30 deg): a choice this close to an edge's direction is that edge
};

struct GraphChoice {
  Choice choice;
  bool open = true;
};

struct GraphNode {
  Vec2 at = Vec2::Zero();
  std::vector<GraphChoice> choices;
  std::vector<int> neighbours;
  int open_choices() const;
};

class ExploreGraph {
 public:
  explicit ExploreGraph(GraphOptions o = {}) : o_(o) {}

  // A decision at `at` with these choices, arrived at from node `from` (-1:
  // none). Returns the node (new or merged). Links the edge and closes the
  // choices the new knowledge explains.
  int visit(const Vec2& at, const std::vector<Choice>& choices, int from);
  // Marks a node's choice taken.
  void take(int node, std::size_t choice);
  // Closes every open choice that `seen(node position, choice)` says leads
  // only where the robot has already seen all there is; returns how many.
  int close_seen(const std::function<bool(const Vec2&, const Choice&)>& seen);
  // The node with an open choice nearest to `from` through the graph, or
  // none; ties go to the lower index.
  std::optional<int> nearest_open(int from) const;
  // Nodes from `from` to `to` through the graph (both included); empty when
  // they are not connected.
  std::vector<int> route(int from, int to) const;
  int open_choices() const;
  const std::vector<GraphNode>& nodes() const { return nodes_; }
  const GraphNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<double> distances(int from, std::vector<int>* previous) const;
  void link(int a, int b);
  bool along_edge(int node, const Choice& c) const;
  bool leads_to_known(int node, const Choice& c) const;
  void close_explained();
  GraphOptions o_;
  std::vector<GraphNode> nodes_;
};

}  // namespace wallslam::explore
