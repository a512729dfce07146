#pragma once
// The difference between two states of one mesh, for undo histories that keep what
// changed instead of whole copies.
//
// A mesh is a handful of arrays (corners, faces, vertex corners, positions, per-corner
// attributes, per-face marks, free lists) and a few counters. MeshDelta::between(from, to)
// compares the two states array by array in blocks of 4 KiB (memcmp), refines each block
// that differs to 64-byte lines, trims each run of differing lines to its first and last
// differing byte, and keeps `from`'s bytes of those runs, `from`'s tail where its array is
// longer, the array sizes, the counters and the material names.
//
//     from:  [....AAAA..........BB......]          delta: runs (4, "AAAA"), (18, "BB"),
//     to:    [....aaaa..........bb......cc]                sizes 26 <-> 28, no tail
//
// apply(mesh) takes a mesh equal to `to` back to `from` by swapping the kept bytes with
// the mesh's own, so afterwards the delta holds `to`'s side and a second apply() goes
// forward again: one object serves undo and redo, and holds one side of what changed.
//
// A holder that keeps a copy of the present state beside the mesh (an undo history)
// records a step with record(copy, mesh), which also brings the copy up to date, and
// follows an apply() with copy_changes(mesh, copy): the copy costs memory once, and no
// step ever copies a whole mesh. Given the mesh's sync point at which the copy was last
// equal to it, record() compares only the blocks the mesh's change log (MeshChangeLog in
// change_log.h) names as written since, and finds the same delta; apply() and
// copy_changes() mark what they write in their mesh's log like every other write.
//
// This restores a state that was valid, byte for byte (the same slots, links, free lists
// and counters: Mesh::operator== holds); it does not go through the four operators, which
// is why it is the one class besides the builders with access to the arrays. A local edit
// on a 1M-face mesh costs a few KiB; a whole-mesh operation about one copy of the
// mesh's arrays. Computing a delta reads both meshes once (tens of milliseconds per
// 100 MB); applying it touches only the runs and tails.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

class MeshDelta {
 public:
  // The delta that changes nothing.
  MeshDelta() = default;

  // What takes `to` back to `from`. Both are states of one mesh (any two meshes work;
  // the delta is small when they share most of their bytes).
  static MeshDelta between(const Mesh& from, const Mesh& to);

  // between(shadow, now), and `shadow` brought to `now` by writing only what differs:
  // for a holder that keeps a copy of the present state to compare the next state with
  // (an undo history), which then never copies a whole mesh. `now` is the state the
  // delta starts from, `shadow`'s former state the one it leads to.
  static MeshDelta record(Mesh& shadow, const Mesh& now);

  // The same delta (run for run, byte for byte), comparing only the blocks `now`'s change
  // log names as written since `since`: the sync point of `now` when `shadow` was last
  // equal to it (taken right after the previous record() or copy_changes(), or after
  // copying one to the other). Arrays the log cannot answer for (a sync point of another
  // mesh, an array replaced whole, many changes) are compared whole. A local edit on a
  // 1M-face mesh then reads a few KiB instead of 100 MB.
  struct RecordStats {
    int tracked_arrays = 0;     // arrays compared only where the log said
    size_t compared_bytes = 0;  // bytes compared (of both states each)
  };
  static MeshDelta record(Mesh& shadow, const Mesh& now, const Mesh::SyncPoint& since, RecordStats* stats = nullptr);

  // Takes `mesh` from the state the delta leads away from to the state it leads to, and
  // turns the delta around (apply twice: back where it started). `mesh` must be in that
  // state: when its array sizes say otherwise this is a PreconditionError and `mesh` is
  // unchanged. (Only the sizes are checked; a mesh of the right sizes but other contents
  // gets the runs written over it and is then not a valid restore.)
  void apply(Mesh& mesh);

  // Makes `to` equal to `from` by writing `from`'s bytes where this delta says the two
  // states differ: `from` must be in the state the delta starts from, `to` in the one it
  // leads to (a copy kept beside a mesh the delta was just applied to, say). O(size of
  // the delta). PreconditionError, `to` unchanged, when the array sizes say otherwise.
  void copy_changes(const Mesh& from, Mesh& to) const;

  // True when applying changes nothing.
  bool empty() const;
  // The same runs, bytes, tails, sizes and scalars.
  bool operator==(const MeshDelta& o) const;
  // Bytes this delta holds (its buffers and bookkeeping): what a history budget counts.
  size_t memory_bytes() const;
  // Bytes of mesh arrays it would write (runs and tails), without bookkeeping.
  size_t changed_bytes() const;

  // The granularity of the comparison (public for tests and benchmarks).
  static constexpr size_t kBlockBytes = 4096;
  static constexpr size_t kLineBytes = 64;

 private:
  // One array of the mesh: the runs where the two states differ inside the common length
  // (offset, length in bytes, and the other state's bytes of them, back to back), and
  // the other state's bytes past the common length.
  // Bytes without the zero fill of a std::vector (a whole-mesh delta holds ~100 MB).
  struct Buffer {
    std::unique_ptr<unsigned char[]> data;
    size_t size = 0;
    Buffer() = default;
    explicit Buffer(size_t n) : data(n ? new unsigned char[n] : nullptr), size(n) {}
    Buffer(const unsigned char* from, size_t n) : Buffer(n) {
      if (n) std::memcpy(data.get(), from, n);
    }
    Buffer(const Buffer& o) : Buffer(o.data.get(), o.size) {}
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer o) noexcept {
      data = std::move(o.data);
      size = o.size;
      return *this;
    }
  };
  struct ArrayDelta {
    size_t size_now = 0;         // byte size in the state apply() starts from
    size_t size_other = 0;       // byte size in the state apply() leads to
    std::vector<uint64_t> runs;  // offset, length, offset, length, ... (ascending, disjoint)
    Buffer bytes;                // the other state's bytes of the runs, back to back
    Buffer tail;                 // the other state's bytes in [min of the sizes, size_other)
    bool empty() const { return size_now == size_other && runs.empty(); }
  };
  // The counters and small members, swapped whole.
  struct Scalars {
    bool has_texcoords = false, has_normals = false;
    size_t num_vertices = 0, num_edges = 0, num_faces = 0, num_corners = 0;
    std::vector<std::string> material_names;
    std::vector<Mesh::MaterialLook> material_looks;
    std::vector<Mesh::FaceGroupName> face_group_names;
    bool operator==(const Scalars&) const = default;
  };

  // The mesh's arrays as bytes, one per MeshArray (the mesh's table of arrays).
  using View = Mesh::ArrayBytes;
  static void views(const Mesh& m, View (&out)[kMeshArrays]);
  static Scalars scalars_of(const Mesh& m);
  // PreconditionError unless m's array sizes are those of the state the delta starts
  // from (start) or leads to (!start).
  void check_sizes(const Mesh& m, bool start) const;
  static void swap_scalars(Mesh& m, Scalars& s);
  // Compares everything, or only `ranges` (block-aligned, ascending; the bytes outside
  // them are known to be equal); adds the bytes compared to *compared.
  static ArrayDelta diff(View from, View to, const std::vector<ByteRange>* ranges = nullptr,
                         size_t* compared = nullptr);

  ArrayDelta arrays_[kMeshArrays];
  Scalars other_;
  bool scalars_differ_ = false;
};

}  // namespace topmod
