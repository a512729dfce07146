// The memory policy of dlfl/memory.h. Its own test program, since the policy is
// process-wide.
#include "dlfl/memory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace topmod {
namespace {

#if defined(__GLIBC__)
TEST(RetainFreedMemory, BigBlocksComeFromTheHeapAndStayForReuse) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer has its own allocator: glibc's heap policy is not in use";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer has its own allocator: glibc's heap policy is not in use";
#endif
#endif
  ASSERT_TRUE(retain_freed_memory(size_t(512) << 20));
  constexpr size_t kBytes = size_t(96) << 20;  // over glibc's largest mmap threshold (32 MB)
  const struct mallinfo2 before = mallinfo2();
  {
    std::vector<uint8_t> big(kBytes, 1);
    const struct mallinfo2 during = mallinfo2();
    // Not its own mapping: the number and bytes of mmapped blocks did not grow.
    EXPECT_EQ(during.hblks, before.hblks);
    EXPECT_EQ(during.hblkhd, before.hblkhd);
    EXPECT_GE(during.uordblks, before.uordblks + kBytes);
  }
  // Freed, but kept by the process (under the 512 MB cap) for the next request.
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.fordblks, kBytes);
  EXPECT_GE(size_t(after.arena), kBytes);
  // The next block of that size reuses those pages: the heap does not grow.
  std::vector<uint8_t> again(kBytes, 2);
  EXPECT_EQ(mallinfo2().arena, after.arena);
}
#endif

TEST(AdviseHugePages, AdvisesOnlyWholeHugePagesInsideTheArray) {
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  const auto at = [](uintptr_t a) { return reinterpret_cast<const void*>(a); };
  // Aligned: all of it.
  AddressRange r = whole_huge_pages(at(8 * kHuge), 3 * kHuge);
  EXPECT_EQ(r.begin, 8 * kHuge);
  EXPECT_EQ(r.end, 11 * kHuge);
  // Unaligned at both ends: the pages strictly inside, never the partial ones.
  r = whole_huge_pages(at(8 * kHuge + 1), 3 * kHuge);
  EXPECT_EQ(r.begin, 9 * kHuge);
  EXPECT_EQ(r.end, 11 * kHuge);
  r = whole_huge_pages(at(8 * kHuge + 4096), 4 * kHuge - 8192);
  EXPECT_EQ(r.begin, 9 * kHuge);
  EXPECT_EQ(r.end, 11 * kHuge);
  // Under 4 MB, or no whole page inside: nothing.
  r = whole_huge_pages(at(8 * kHuge), 2 * kHuge - 1);
  EXPECT_EQ(r.begin, r.end);
  // Calling it on real memory leaves the data alone.
  std::vector<uint8_t> data((size_t(9) << 20) + 123, 7);
  advise_huge_pages(data.data() + 1, data.size() - 1);
  for (size_t i = 0; i < data.size(); i += 4096) ASSERT_EQ(data[i], 7);
}

}  // namespace
}  // namespace topmod
