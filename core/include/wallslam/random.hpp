#pragma once
// A small, fast, portable random generator (xoshiro256**) with its own normal
// and uniform draws, so a seed gives the same numbers with any standard
// library.

#include <cmath>
#include <cstdint>

namespace wallslam::core {

// Mixes a 64-bit value (SplitMix64); used to derive seeds.
uint64_t mix_seed(uint64_t x);
// Seed of a named stream under a parent seed.
uint64_t derive_seed(uint64_t parent, const char* name);

class Rng {
 public:
  explicit Rng(uint64_t seed = 0);
  uint64_t next();
  double uniform();                          // [0, 1)
  double uniform(double lo, double hi);      // [lo, hi)
  double normal();                           // N(0, 1)
  double normal(double mean, double stddev);
  bool bernoulli(double p) { return uniform() < p; }
  int index(int n);                          // [0, n)

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace wallslam::core
