// Lengths ("297mm") and page sizes ("8.5in x 11in", "A4-landscape") as the
// command line and the layouts write them.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dyncomic/page/length.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = dyncomic::fuzz::as_text(data, size);
  if (const auto length = dyncomic::parse_length(text)) {
    // The contract of length.h: no negative, infinite or NaN length.
    if (!std::isfinite(*length) || *length < 0) std::abort();
    (void)dyncomic::points_text(*length);
  } else {
    (void)dyncomic::length_problem(text);
  }
  dyncomic::fuzz::expect_only_library_errors([&] {
    const dyncomic::PageSize page = dyncomic::parse_page_size(text);
    if (!(page.width > 0) || !(page.height > 0) || !std::isfinite(page.width) ||
        !std::isfinite(page.height))
      std::abort();
  });
  return 0;
}
