// Layout XML → Layout (page geometry, bands, captions).
#include <cstddef>
#include <cstdint>

#include "dyncomic/layout/layout.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dyncomic::fuzz::expect_only_library_errors(
      [&] { (void)dyncomic::parse_layout(dyncomic::fuzz::as_text(data, size), "fuzz.xml"); });
  return 0;
}
