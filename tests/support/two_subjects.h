// Two-subject motions for the tests: two real clips joined as two ROOTs by
// bench/join_subjects.py, made in a temporary folder at test time (never
// kept in the repository).
#pragma once

#include <filesystem>
#include <string>

namespace dyncomic::testing {

// The path of a BVH file holding clip `a` and clip `b` (paths) as two
// subjects, the second shifted `shift` file units along x; made once per
// (a, b, shift) in the temporary folder. Empty when python3 or the data is
// not there (the caller skips).
std::filesystem::path joined_subjects(const std::filesystem::path& a,
                                      const std::filesystem::path& b, double shift);

}  // namespace dyncomic::testing
