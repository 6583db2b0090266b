#include "decision_machine.hpp"

#include <algorithm>

namespace wallslam::explore {

namespace {
constexpr int S = 0, L1 = 1, R1 = 5;
bool is_left(int s) { return s >= 1 && s <= 4; }
bool is_right(int s) { return s >= 5 && s <= 8; }
}  // namespace

DecisionMachine::DecisionMachine(uint64_t seed, Table table) : table_(table), rng_(seed) {}

DecisionMachine::Table DecisionMachine::default_table() {
  Table t{};
  // S: mostly start a circuit one way or the other, sometimes go on straight.
  t[S][S] = 0.3;
  t[S][L1] = 0.35;
  t[S][R1] = 0.35;
  // Lk (k = 1..3): carry on round the building, rarely give up or swap.
  for (int k = 0; k < 3; ++k) {
    t[L1 + k][L1 + k + 1] = 0.8;
    t[L1 + k][S] = 0.15;
    t[L1 + k][R1] = 0.05;
    t[R1 + k][R1 + k + 1] = 0.8;
    t[R1 + k][S] = 0.15;
    t[R1 + k][L1] = 0.05;
  }
  // L4 / R4: the circuit is closed; set off straight, or round again.
  t[L1 + 3][S] = 0.6;
  t[L1 + 3][L1] = 0.25;
  t[L1 + 3][R1] = 0.15;
  t[R1 + 3][S] = 0.6;
  t[R1 + 3][R1] = 0.25;
  t[R1 + 3][L1] = 0.15;
  return t;
}

std::string DecisionMachine::state_name(int s) {
  if (s == S) return "straight";
  return std::string(is_left(s) ? "left" : "right") + std::to_string(is_left(s) ? s - L1 + 1 : s - R1 + 1);
}

std::array<Turn, 4> DecisionMachine::preference(int s) const {
  if (is_left(s)) return {Turn::Left, Turn::Forward, Turn::Right, Turn::Back};
  if (is_right(s)) return {Turn::Right, Turn::Forward, Turn::Left, Turn::Back};
  return {Turn::Forward, Turn::Left, Turn::Right, Turn::Back};
}

int DecisionMachine::decide(const std::vector<Turn>& available) {
  if (available.empty()) return -1;
  std::array<Turn, 4> order = preference(state_);
  // Straight ahead blocked in S: a side at random.
  if (state_ == S && rng_.bernoulli(0.5)) std::swap(order[1], order[2]);
  for (Turn t : order)
    if (std::find(available.begin(), available.end(), t) != available.end()) {
      state_ = next_state();
      return static_cast<int>(t);
    }
  return -1;
}

int DecisionMachine::next_state() {
  const double u = rng_.uniform(0, 1);
  double acc = 0;
  for (int s = 0; s < kStates; ++s) {
    acc += table_[static_cast<std::size_t>(state_)][static_cast<std::size_t>(s)];
    if (u < acc) return s;
  }
  return S;
}

}  // namespace wallslam::explore
