#include "dlfl/memory.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace topmod {

AddressRange whole_huge_pages(const void* data, size_t bytes) {
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  if (bytes < 2 * kHuge) return {};
  const uintptr_t b = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t e = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  return e > b ? AddressRange{b, e} : AddressRange{};
}

void advise_huge_pages(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const AddressRange r = whole_huge_pages(data, bytes);
  if (r.end > r.begin)
    ::madvise(reinterpret_cast<void*>(r.begin), r.end - r.begin, MADV_HUGEPAGE);  // failure is harmless
#else
  (void)data;
  (void)bytes;
#endif
}

void populate_for_writing(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr uintptr_t kPage = 4096;
  const uintptr_t b = (reinterpret_cast<uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const uintptr_t e = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kPage - 1);
  if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);  // failure is harmless
#else
  (void)data;
  (void)bytes;
#endif
}

bool retain_freed_memory(size_t keep_bytes) {
#if defined(__GLIBC__)
  // Without this, every block over the (adaptive, at most 32 MB) mmap threshold is its
  // own mapping, unmapped on free. From the heap, a freed 126 MB block is reused by the
  // next request of that size with its pages still mapped. If the heap cannot grow,
  // glibc still falls back to a mapping, so no allocation fails because of this.
  const int cap = keep_bytes > size_t(INT32_MAX) ? INT32_MAX : int(keep_bytes);
  return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, cap) == 1;
#else
  (void)keep_bytes;
  return false;
#endif
}

}  // namespace topmod
