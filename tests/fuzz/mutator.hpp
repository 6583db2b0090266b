#pragma once
// Seeded mutations of input files, for the robustness checks: the same seed
// gives the same mutant. Bytes for binary inputs (rawlogs), lines and values
// for text inputs (pipelines, worlds, logs).

#include <cstdint>
#include <random>
#include <string>

namespace wallslam::fuzz {

struct Mutant {
  std::string bytes;
  std::string description;  // what was done, for a report line
};

// One to three byte-level changes: bits flipped, bytes set, a length-sized
// field set to a boundary value, a run deleted or repeated, the end cut.
Mutant mutate_bytes(const std::string& input, uint64_t seed);

// One to three text changes: a line deleted, repeated or moved, a value
// replaced by a hostile one (huge, negative, NaN, empty, an alias bomb, an
// unset variable), indentation changed, a character dropped or inserted.
Mutant mutate_text(const std::string& input, uint64_t seed);

}  // namespace wallslam::fuzz
