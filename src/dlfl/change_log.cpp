#include "dlfl/change_log.h"

#include <algorithm>

namespace topmod {

namespace {
// Histories are numbered across the process, so a sync point never matches another mesh.
std::atomic<uint64_t> next_history{1};
}  // namespace

MeshChangeLog::MeshChangeLog() : history_(next_history.fetch_add(1, std::memory_order_relaxed)) {}

void MeshChangeLog::mark_everything() {
  const uint64_t s = stamp();
  for (Track& t : tracks_) t.all = s;
}

void MeshChangeLog::grow(Track& t, size_t block) {
  // resize grows the capacity geometrically: an array growing one element at a time
  // reallocates its stamps now and then, not per element.
  t.blocks.resize(block + 1, 0);
  t.groups.resize((block >> kGroupShift) + 1, 0);
}

bool MeshChangeLog::changed_since(MeshArray a, uint64_t since, size_t bytes, std::vector<ByteRange>& out) const {
  out.clear();
  const Track& t = tracks_[int(a)];
  if (t.all > since) return false;
  const size_t nblocks = std::min(t.blocks.size(), (bytes + kBlockBytes - 1) >> kBlockShift);
  size_t total = 0;
  for (size_t g = 0; (g << kGroupShift) < nblocks; ++g) {
    if (t.groups[g] <= since) continue;
    const size_t end_block = std::min(nblocks, (g + 1) << kGroupShift);
    for (size_t b = g << kGroupShift; b < end_block; ++b) {
      if (t.blocks[b] <= since) continue;
      const size_t lo = b << kBlockShift, hi = std::min(bytes, (b + 1) << kBlockShift);
      if (!out.empty() && out.back().end == lo)
        out.back().end = hi;
      else
        out.push_back({lo, hi});
      total += hi - lo;
    }
  }
  // Past half the array a whole comparison costs about the same and reads in order.
  if (total > bytes / 2) {
    out.clear();
    return false;
  }
  return true;
}

size_t MeshChangeLog::memory_bytes() const {
  size_t n = 0;
  for (const Track& t : tracks_) n += (t.blocks.capacity() + t.groups.capacity()) * sizeof(uint64_t);
  return n;
}

}  // namespace topmod
