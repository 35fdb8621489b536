// The real motion capture in ../shared/data, for tests that run on it.
//
// The data never enters the repository. Where the folder is absent the test
// skips and says why.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace dyncomic::testing {

// ../shared/data (configured as DYNCOMIC_SHARED_DATA); empty when absent.
std::filesystem::path shared_data_dir();

// Every *.bvh file below shared_data_dir()/relative, sorted; empty when absent.
std::vector<std::filesystem::path> shared_bvh_files(const std::string& relative = "");

// The folder of this test suite's hand-written fixtures (tests/).
std::filesystem::path test_source_dir();

// The project's own data folder, the source tree (layouts/, templates/,
// fonts/, examples/), as the library's lookups take it (layout/data_dirs.h).
const std::vector<std::filesystem::path>& project_data_dirs();

// The motion the project ships: examples/walk_and_wave.bvh.
std::filesystem::path example_motion();

}  // namespace dyncomic::testing

// Skips the current test, with the reason, unless ../shared/data is present.
#define DYNCOMIC_REQUIRE_SHARED_DATA()                                  \
  do {                                                                  \
    if (::dyncomic::testing::shared_data_dir().empty())                 \
      GTEST_SKIP() << "real-data test skipped: " DYNCOMIC_SHARED_DATA   \
                      " is absent "                                     \
                      "(clone the project beside ../shared to run it)"; \
  } while (0)
