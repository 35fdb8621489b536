// Catalog manifests (CSV through libcsv) → CatalogEntry rows.
#include <cstddef>
#include <cstdint>

#include "dyncomic/catalog/library.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      dyncomic::fuzz::scratch_file(dyncomic::fuzz::as_text(data, size), ".csv");
  dyncomic::fuzz::expect_only_library_errors([&] { (void)dyncomic::read_manifest(path); });
  return 0;
}
