#include "dyncomic/motion/motion.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace dyncomic {

void advise_huge_pages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Below this a block is a few huge pages at most: not worth a system call.
  constexpr std::size_t kMinBytes = std::size_t{4} << 20;
  if (!data || bytes < kMinBytes) return;
  // madvise wants a page-aligned start; the advice is only advice, so a
  // failure (no transparent huge pages here) changes nothing.
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const auto end = reinterpret_cast<std::uintptr_t>(data) + bytes;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace dyncomic
