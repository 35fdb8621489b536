// Template XML → ComicTemplate (colours, fonts, styles); font and background
// paths resolve against the source tree's data folders.
#include <cstddef>
#include <cstdint>

#include "dyncomic/layout/comic_template.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dyncomic::DataDirs dirs{DYNCOMIC_FUZZ_DATA};
  dyncomic::fuzz::expect_only_library_errors([&] {
    (void)dyncomic::parse_template(dyncomic::fuzz::as_text(data, size),
                                   DYNCOMIC_FUZZ_DATA "/templates/fuzz.xml", dirs);
  });
  return 0;
}
