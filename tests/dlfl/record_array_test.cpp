// RecordArray (dlfl/record_array.h): what sizing does to the records, and the huge-page
// advice of its allocator. A program of its own, so that no earlier test has advised or
// retained the memory it looks at.
#include "dlfl/record_array.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dlfl/memory.h"
#include "dlfl/vec.h"

namespace topmod {
namespace {

#if defined(__linux__)
// The VmFlags line of the mapping of /proc/self/smaps that holds `address`, or "".
std::string vm_flags_at(uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= address && address < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

TEST(RecordArray, LargeArraysAreAdvisedHugePagesWhenAllocated) {
  if (!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled")) GTEST_SKIP() << "no transparent huge pages";
  RecordArray<uint64_t> big;
  big.reserve(size_t(16) << 20 >> 3);  // 16 MB, its own fresh mapping: several whole 2 MB pages inside
  const AddressRange r = whole_huge_pages(big.data(), big.capacity() * sizeof(uint64_t));
  ASSERT_LT(r.begin, r.end);
  // "hg": the kernel's flag for MADV_HUGEPAGE, set before anything touched the pages.
  EXPECT_NE(vm_flags_at(r.begin).find(" hg"), std::string::npos) << vm_flags_at(r.begin);
}
#endif

TEST(RecordArray, SizingRunsConstructorsButLeavesPlainRecordsToTheCaller) {
  // A type with its own default constructor still gets it (Vec3 starts at the origin) ...
  RecordArray<Vec3> points;
  points.push_back({1, 2, 3});
  points.resize(4);
  EXPECT_EQ(points[0], Vec3(1, 2, 3));
  for (size_t i = 1; i < points.size(); ++i) EXPECT_EQ(points[i], Vec3());
  // ... and the fill value of resize(n, value) is copied, as for std::vector.
  RecordArray<uint32_t> ids;
  ids.resize(1000, 7);
  for (uint32_t x : ids) ASSERT_EQ(x, 7u);
  ids.resize(2000);  // the new 1000 are unset: written before they are read
  for (size_t i = 1000; i < ids.size(); ++i) ids[i] = uint32_t(i);
  for (size_t i = 0; i < 1000; ++i) ASSERT_EQ(ids[i], 7u);
  for (size_t i = 1000; i < ids.size(); ++i) ASSERT_EQ(ids[i], i);
}

}  // namespace
}  // namespace topmod
