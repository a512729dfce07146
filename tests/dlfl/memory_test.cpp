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

TEST(AdviseHugePages, IsOnlyAHint) {
  // Any range, aligned or not, big or small, must be accepted and leave the data alone.
  std::vector<uint8_t> data((size_t(9) << 20) + 123, 7);
  advise_huge_pages(data.data() + 1, data.size() - 1);
  advise_huge_pages(data.data(), 100);
  advise_huge_pages(nullptr, 0);
  for (size_t i = 0; i < data.size(); i += 4096) ASSERT_EQ(data[i], 7);
}

}  // namespace
}  // namespace topmod
