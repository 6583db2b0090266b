#include "explore_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::explore {

int GraphNode::open_choices() const {
  return static_cast<int>(std::count_if(choices.begin(), choices.end(), [](const GraphChoice& c) { return c.open; }));
}

int ExploreGraph::visit(const Vec2& at, const std::vector<Choice>& choices, int from) {
  int node = -1;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if ((nodes_[i].at - at).norm() < o_.merge_radius &&
        (node < 0 || (nodes_[i].at - at).norm() < (nodes_[static_cast<std::size_t>(node)].at - at).norm()))
      node = static_cast<int>(i);
  if (node < 0) {
    nodes_.push_back({at, {}, {}});
    node = static_cast<int>(nodes_.size()) - 1;
  }
  if (from >= 0 && from != node) link(from, node);
  // New choices: those not already listed here (same direction).
  GraphNode& n = nodes_[static_cast<std::size_t>(node)];
  for (const Choice& c : choices) {
    const bool listed = std::any_of(n.choices.begin(), n.choices.end(), [&](const GraphChoice& g) {
      return std::abs(geometry::angle_diff(g.choice.bearing, c.bearing)) < o_.same_direction;
    });
    if (!listed) n.choices.push_back({c, true});
  }
  close_explained();
  return node;
}

void ExploreGraph::take(int node, std::size_t choice) {
  nodes_[static_cast<std::size_t>(node)].choices.at(choice).open = false;
}

int ExploreGraph::close_seen(const std::function<bool(const Vec2&, const Choice&)>& seen) {
  int closed = 0;
  for (GraphNode& n : nodes_)
    for (GraphChoice& g : n.choices)
      if (g.open && seen(n.at, g.choice)) {
        g.open = false;
        ++closed;
      }
  return closed;
}

void ExploreGraph::link(int a, int b) {
  auto& na = nodes_[static_cast<std::size_t>(a)].neighbours;
  if (std::find(na.begin(), na.end(), b) != na.end()) return;
  na.push_back(b);
  nodes_[static_cast<std::size_t>(b)].neighbours.push_back(a);
}

bool ExploreGraph::along_edge(int node, const Choice& c) const {
  const GraphNode& n = nodes_[static_cast<std::size_t>(node)];
  for (int m : n.neighbours) {
    const Vec2 d = nodes_[static_cast<std::size_t>(m)].at - n.at;
    if (std::abs(geometry::angle_diff(std::atan2(d.y(), d.x()), c.bearing)) < o_.same_direction) return true;
  }
  return false;
}

bool ExploreGraph::leads_to_known(int node, const Choice& c) const {
  // Another node lies down this choice: near its end, or on the way there
  // within the choice's direction.
  const GraphNode& n = nodes_[static_cast<std::size_t>(node)];
  const Vec2 u(std::cos(c.bearing), std::sin(c.bearing));
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (static_cast<int>(i) == node) continue;
    const Vec2 d = nodes_[i].at - n.at;
    if ((nodes_[i].at - c.end).norm() < o_.known_radius) return true;
    const double along = u.dot(d), across = std::abs(u.x() * d.y() - u.y() * d.x());
    if (along > o_.merge_radius && along < c.length + o_.known_radius && across < o_.merge_radius) return true;
  }
  return false;
}

void ExploreGraph::close_explained() {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    for (GraphChoice& g : nodes_[i].choices)
      if (g.open && (along_edge(static_cast<int>(i), g.choice) || leads_to_known(static_cast<int>(i), g.choice)))
        g.open = false;
}

std::vector<double> ExploreGraph::distances(int from, std::vector<int>* previous) const {
  // Dijkstra over a graph of a few hundred nodes: the simple O(n^2) form.
  const std::size_t n = nodes_.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  if (previous) previous->assign(n, -1);
  if (from < 0 || static_cast<std::size_t>(from) >= n) return dist;
  dist[static_cast<std::size_t>(from)] = 0;
  for (std::size_t round = 0; round < n; ++round) {
    int u = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && std::isfinite(dist[i]) && (u < 0 || dist[i] < dist[static_cast<std::size_t>(u)])) u = static_cast<int>(i);
    if (u < 0) break;
    done[static_cast<std::size_t>(u)] = true;
    for (int v : nodes_[static_cast<std::size_t>(u)].neighbours) {
      const double d = dist[static_cast<std::size_t>(u)] +
                       (nodes_[static_cast<std::size_t>(u)].at - nodes_[static_cast<std::size_t>(v)].at).norm();
      if (d < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = d;
        if (previous) (*previous)[static_cast<std::size_t>(v)] = u;
      }
    }
  }
  return dist;
}

std::optional<int> ExploreGraph::nearest_open(int from) const {
  const auto dist = distances(from, nullptr);
  std::optional<int> best;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].open_choices() > 0 && std::isfinite(dist[i]) &&
        (!best || dist[i] < dist[static_cast<std::size_t>(*best)]))
      best = static_cast<int>(i);
  return best;
}

std::vector<int> ExploreGraph::route(int from, int to) const {
  std::vector<int> previous;
  const auto dist = distances(from, &previous);
  if (to < 0 || static_cast<std::size_t>(to) >= nodes_.size() || !std::isfinite(dist[static_cast<std::size_t>(to)]))
    return {};
  std::vector<int> out;
  for (int v = to; v >= 0; v = previous[static_cast<std::size_t>(v)]) out.push_back(v);
  std::reverse(out.begin(), out.end());
  return out;
}

int ExploreGraph::open_choices() const {
  int n = 0;
  for (const auto& node : nodes_) n += node.open_choices();
  return n;
}

}  // namespace wallslam::explore
