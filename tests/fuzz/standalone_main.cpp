// A driver for the fuzz targets where libFuzzer is not linked (GCC builds):
// every file of the seed corpus, then a fixed number of seeded mutants of
// them, each through LLVMFuzzerTestOneInput. A fixed count, not a time, so
// that the verdict does not depend on the machine's speed.
//   fuzz_<target> CORPUS_DIR [--mutants N] [--seed S] [--text]
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "mutator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size);

static int run(const std::string& bytes) {
  return LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " CORPUS_DIR [--mutants N] [--seed S] [--text]\n";
    return 2;
  }
  long mutants = 200;
  uint64_t seed = 1;
  bool text = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mutants" && i + 1 < argc) mutants = std::stol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::stoull(argv[++i]);
    else if (a == "--text") text = true;
    else {
      std::cerr << argv[0] << ": unknown argument '" << a << "'\n";
      return 2;
    }
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(argv[1]))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << argv[0] << ": no seed inputs in " << argv[1] << "\n";
    return 2;
  }
  std::vector<std::string> corpus;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    corpus.push_back(ss.str());
    run(corpus.back());
  }
  for (long i = 0; i < mutants; ++i) {
    const std::string& base = corpus[static_cast<std::size_t>(i) % corpus.size()];
    const uint64_t s = seed * 1000003u + static_cast<uint64_t>(i);
    const auto m = text ? wallslam::fuzz::mutate_text(base, s) : wallslam::fuzz::mutate_bytes(base, s);
    run(m.bytes);
  }
  std::cout << argv[0] << ": " << corpus.size() << " seeds and " << mutants << " mutants, no crash\n";
  return 0;
}
