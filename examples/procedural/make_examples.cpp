// Writes the motions the project ships in examples/ (run from the build:
// `make_examples EXAMPLES_DIR`). The test suite checks the shipped files
// equal what this writes.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "procedural/procedural_motion.h"
#include "procedural/shipped_examples.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_examples EXAMPLES_DIR\n";
    return 2;
  }
  for (const auto& example : dyncomic::examples::shipped_examples()) {
    const std::string path = std::string(argv[1]) + "/" + example.file_name;
    std::ofstream out(path, std::ios::binary);
    out << dyncomic::examples::procedural_bvh(example.spec);
    if (!out) {
      std::cerr << path << ": cannot write\n";
      return 1;
    }
    std::cout << path << "\n";
  }
  return 0;
}
