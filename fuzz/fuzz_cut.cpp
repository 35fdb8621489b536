// `--cut` specifications (a parameter, and a plan file read at its lines)
// → frame ranges, and their text back.
#include <cstddef>
#include <cstdint>

#include "dyncomic/compose/cut_ranges.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = dyncomic::fuzz::as_text(data, size);
  dyncomic::fuzz::expect_only_library_errors(
      [&] { (void)dyncomic::cut_ranges_text(dyncomic::parse_cut_ranges(text)); });
  dyncomic::fuzz::expect_only_library_errors(
      [&] { (void)dyncomic::parse_cut_ranges(text, "fuzz.cut"); });
  return 0;
}
