// wallslam_mutate: writes one seeded mutant of a file, for scripts/mutants.sh.
//   wallslam_mutate --bytes|--text SEED IN OUT
// Prints what was changed.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "mutator.hpp"

int main(int argc, char** argv) {
  if (argc != 5 || (std::string(argv[1]) != "--bytes" && std::string(argv[1]) != "--text")) {
    std::cerr << "usage: wallslam_mutate --bytes|--text SEED IN OUT\n";
    return 2;
  }
  uint64_t seed = 0;
  try {
    seed = std::stoull(argv[2]);
  } catch (const std::exception&) {
    std::cerr << "wallslam_mutate: SEED '" << argv[2] << "' is not a number\n";
    return 2;
  }
  std::ifstream in(argv[3], std::ios::binary);
  if (!in) {
    std::cerr << "wallslam_mutate: cannot read " << argv[3] << "\n";
    return 2;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const auto m = std::string(argv[1]) == "--bytes" ? wallslam::fuzz::mutate_bytes(ss.str(), seed)
                                                   : wallslam::fuzz::mutate_text(ss.str(), seed);
  std::ofstream out(argv[4], std::ios::binary);
  out << m.bytes;
  out.close();
  if (!out) {
    std::cerr << "wallslam_mutate: cannot write " << argv[4] << "\n";
    return 2;
  }
  std::cout << m.description << "\n";
  return 0;
}
