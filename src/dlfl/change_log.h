#pragma once
// Where a mesh's arrays changed (MeshChangeLog), and the tags that name the arrays.
//
// Every Mesh holds one log; its writes mark it, and a holder of a copy of the mesh's
// arrays (an undo history's shadow, the renderer's arrays) asks it which parts to compare
// (Mesh::take_sync_point, Mesh::changed_ranges in mesh.h).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace topmod {

// The arrays a mesh consists of, in the order of Mesh's table of arrays (mesh.h), which
// pairs each tag with its member and checks that order at compile time.
enum class MeshArray : int {
  kCorners,
  kFaces,
  kVertexCorners,
  kPositions,
  kTexcoords,
  kNormals,
  kFaceMaterials,
  kFaceBoundary,
  kFaceGroups,
  kFaceSmoothing,
  kFreeVertices,
  kFreeFaces,
  kFreeCorners,
};
inline constexpr int kMeshArrays = int(MeshArray::kFreeCorners) + 1;

// Bytes [begin, end) of one array.
struct ByteRange {
  size_t begin = 0, end = 0;
  bool operator==(const ByteRange&) const = default;
};

// Each array's bytes are cut into 4 KiB blocks; every write to an element stores the
// present stamp in the block or blocks the element covers and in the block's group of
// 64 blocks (256 KiB), so finding the changed blocks reads one stamp per group plus
// the groups that changed. Replacing an array whole stores one stamp for the array
// instead. A holder takes a sync point (Mesh::take_sync_point) when its copy is equal to
// the mesh; taking one raises the stamp, so every later write is stamped above it, and
// the holder later asks which blocks carry a stamp above its own.
//
//     blocks:  | 3 | 0 | 0 | 9 | 0 |...     since 5: block 3 changed
//     groups:  |   9   |   0   |...         (all = 1: not replaced since)
//
// A copy of a mesh starts a history of its own (a sync point of another mesh names
// another history and means "compare everything"); assigning to a mesh keeps its
// history and marks everything changed. A write costs a few stores and no allocation,
// except the stamps' own growth when an array grows past its blocks.
class MeshChangeLog {
 public:
  static constexpr size_t kBlockShift = 12;  // 4 KiB blocks (MeshDelta::kBlockBytes)
  static constexpr size_t kBlockBytes = size_t(1) << kBlockShift;
  static constexpr size_t kGroupShift = 6;  // 64 blocks a group

  MeshChangeLog();
  MeshChangeLog(const MeshChangeLog&) : MeshChangeLog() {}
  MeshChangeLog(MeshChangeLog&& o) noexcept : MeshChangeLog() { o.mark_everything(); }
  MeshChangeLog& operator=(const MeshChangeLog&) noexcept {
    mark_everything();
    return *this;
  }
  MeshChangeLog& operator=(MeshChangeLog&& o) noexcept {
    mark_everything();
    if (&o != this) o.mark_everything();
    return *this;
  }

  uint64_t history() const { return history_; }
  uint64_t stamp() const { return stamp_.load(std::memory_order_relaxed); }
  // The present stamp, and later writes stamped above it.
  uint64_t take_stamp() { return stamp_.fetch_add(1, std::memory_order_relaxed); }
  // The same, for a holder that may only read the mesh (Mesh::take_sync_point_as_reader).
  uint64_t take_stamp_as_reader() const { return stamp_.fetch_add(1, std::memory_order_relaxed); }

  // Bytes [begin, end) of array a were (or may have been) written; end > begin.
  void mark(MeshArray a, size_t begin, size_t end) {
    const uint64_t s = stamp();
    Track& t = tracks_[int(a)];
    const size_t lo = begin >> kBlockShift, hi = (end - 1) >> kBlockShift;
    if (hi >= t.blocks.size()) grow(t, hi);
    for (size_t b = lo; b <= hi; ++b) t.blocks[b] = s;
    for (size_t g = lo >> kGroupShift; g <= hi >> kGroupShift; ++g) t.groups[g] = s;
  }
  // Element i of an array of T was written: at most two blocks and two groups.
  template <class T>
  void mark_element(MeshArray a, size_t i) {
    static_assert(sizeof(T) <= kBlockBytes);
    const uint64_t s = stamp();
    Track& t = tracks_[int(a)];
    const size_t lo = (i * sizeof(T)) >> kBlockShift;
    if constexpr (kBlockBytes % sizeof(T) == 0) {  // never across a block boundary
      if (lo >= t.blocks.size()) [[unlikely]]
        grow(t, lo);
      t.blocks.data()[lo] = s;
      t.groups.data()[lo >> kGroupShift] = s;
    } else {
      const size_t hi = ((i + 1) * sizeof(T) - 1) >> kBlockShift;
      if (hi >= t.blocks.size()) [[unlikely]]
        grow(t, hi);
      uint64_t* b = t.blocks.data();
      uint64_t* g = t.groups.data();
      b[lo] = s;
      b[hi] = s;
      g[lo >> kGroupShift] = s;
      g[hi >> kGroupShift] = s;
    }
  }
  // Makes room for the stamps of an array of `bytes` bytes, so that marking within it
  // cannot fail (allocate) after the write it marks.
  void reserve(MeshArray a, size_t bytes) {
    Track& t = tracks_[int(a)];
    if (bytes > 0 && ((bytes - 1) >> kBlockShift) >= t.blocks.size()) grow(t, (bytes - 1) >> kBlockShift);
  }
  // Array a was replaced whole (or resized in a way not marked element by element).
  void mark_all(MeshArray a) { tracks_[int(a)].all = stamp(); }
  void mark_everything();

  // The blocks of array a (of `bytes` bytes now) written since stamp `since`, as
  // block-aligned ranges clipped to `bytes`, ascending, adjacent ones merged, into
  // `out`. False when the answer is "compare everything": the array was replaced since,
  // or the changed blocks are more than half of it.
  bool changed_since(MeshArray a, uint64_t since, size_t bytes, std::vector<ByteRange>& out) const;

  size_t memory_bytes() const;

 private:
  struct Track {
    std::vector<uint64_t> blocks, groups;  // stamp of the last write, per block / group
    uint64_t all = 0;                      // stamp of the last whole replacement
  };
  static void grow(Track& t, size_t block);

  uint64_t history_;
  // Mutable for take_stamp_as_reader() alone: the stamp is bookkeeping, not part of the
  // mesh's value (nothing compares or copies it). Atomic so that two readers of one
  // const mesh may both take one.
  mutable std::atomic<uint64_t> stamp_{1};
  Track tracks_[kMeshArrays];
};

}  // namespace topmod
