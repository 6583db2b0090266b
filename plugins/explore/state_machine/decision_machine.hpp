#pragma once
// The paper's 9-state stochastic decision machine (§VI). A state is a
// preference order over the choices; after each decision the state changes
// at random by a transition table that favours complete circuits of
// buildings: a robot that has turned left keeps turning left (four lefts in
// a row are far likelier than left-right alternation), finishes its circuit
// and then sets off straight for a while.
//
// States: S (straight: forward, then a side at random, then back),
// L1..L4 (left circuit after k lefts: left, forward, right, back),
// R1..R4 (the same to the right).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "choices.hpp"
#include "wallslam/random.hpp"

namespace wallslam::explore {

class DecisionMachine {
 public:
  static constexpr int kStates = 9;
  using Table = std::array<std::array<double, kStates>, kStates>;  // [from][to], rows sum to 1

  explicit DecisionMachine(uint64_t seed, Table table = default_table());
  static Table default_table();
  static std::string state_name(int s);

  // Picks among the available turns by the current state's preference,
  // then moves to the next state by the table. -1 if `available` is empty.
  int decide(const std::vector<Turn>& available);
  int state() const { return state_; }
  // The preference order of a state (most preferred first).
  std::array<Turn, 4> preference(int s) const;

 private:
  int next_state();
  Table table_;
  core::Rng rng_;
  int state_ = 0;
};

}  // namespace wallslam::explore
