#pragma once
// The arrays the renderer uploads, kept on the CPU and indexed by the mesh's own slots,
// so that a local edit rewrites a few slots instead of the whole mesh:
//
//   vertices   one DrawVertex per corner slot (position, smooth normal, face, uv)
//   triangles  three indices per corner slot: a face c0 c1 .. c(n-1) is drawn as n-2
//              triangles, the i-th stored at slot ci for i = 1..n-2; the slots of c0,
//              c(n-1) and dead corners hold a degenerate (0, 0, 0). A convex face's
//              i-th triangle is the fan (c0, ci, ci+1); a concave one is ear-clipped in
//              its plane (dlfl/geometry.h), so its i-th triangle need not contain
//              ci. Moving a vertex rewrites the triangles of its faces.
//   lines      two indices per edge slot (== corner slot): (e, next(e)) for a live edge
//   points     one index per vertex slot: a corner of the vertex
//   states     one byte per face / edge / vertex slot: selected, hover, hidden
//
// What is drawn comes from two compact lists built on top of the slot arrays: the live
// fan triangles (no degenerate slots) and the live edges, in no particular order. A slot
// that becomes live is appended, one that dies is replaced by the list's last entry
// (swap-remove), so an edit still rewrites only a few list positions.
//
// update() compares the mesh with the copy of its connectivity and positions seen last
// time and lists the slot ranges it rewrote; the renderer uploads exactly those. When the
// mesh is the one seen last, only the parts its change log (Mesh::changed_ranges) names
// as written since are compared, so a local edit on a 1M-face mesh reads a few KiB.
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "dlfl/mesh.h"

namespace topmod {

struct DrawVertex {
  float position[3];
  uint32_t normal;  // GL_INT_2_10_10_10_REV, normalised
  uint32_t face;
  float uv[2];
};
static_assert(sizeof(DrawVertex) == 28);

// Half-open slot ranges [first, second), sorted and disjoint.
struct SlotRanges {
  std::vector<std::pair<uint32_t, uint32_t>> ranges;
  bool full = false;  // everything was rewritten (and may have changed size)
  size_t slots() const;
  void clear() {
    ranges.clear();
    full = false;
  }
  // Builds from a list of slots (any order, repeats allowed), merging runs whose gap is
  // at most `gap` slots: fewer, slightly larger uploads.
  void assign(std::vector<uint32_t>& slots, uint32_t gap = 16);
};

// What to highlight: selected elements and the one element under the cursor.
struct Highlight {
  std::vector<FaceId> faces;
  std::vector<EdgeId> edges;
  std::vector<VertexId> vertices;
  std::vector<CornerId> corners;
  FaceId hover_face;
  EdgeId hover_edge;
  VertexId hover_vertex;
  CornerId hover_corner;
};

enum StateBits : uint8_t { kStateSelected = 1, kStateHover = 2, kStateHidden = 128 };

struct DrawUpdateStats {
  bool full = false;
  size_t corner_slots = 0;  // corner slots rewritten (vertices, triangles and lines)
  size_t vertex_slots = 0;  // vertex slots rewritten (points)
};

class MeshDrawData {
 public:
  // Brings the arrays in line with `mesh`: the first call (and any call after reset() or
  // on a mesh whose arrays shrank) fills everything; later calls rewrite the slots that
  // changed since the mesh seen last.
  DrawUpdateStats update(const Mesh& mesh);
  // Replaces the highlight; only the slots whose state changes are marked.
  void set_highlight(const Mesh& mesh, const Highlight& h);
  void reset();
  // For tests and benchmarks: off compares the whole mesh every time (the result is the
  // same; only the work differs).
  void set_change_tracking(bool on) { tracking_ = on; }
  // Bytes of mesh arrays the last update() compared with its copy.
  size_t compared_bytes() const { return compared_bytes_; }

  const std::vector<DrawVertex>& vertices() const { return vertices_; }
  const std::vector<uint32_t>& triangles() const { return triangles_; }
  const std::vector<uint32_t>& lines() const { return lines_; }
  const std::vector<uint32_t>& points() const { return points_; }
  // The live triangles (3 corner indices each) and edges (2 each), compacted.
  const std::vector<uint32_t>& draw_triangles() const { return tri_list_.items; }
  const std::vector<uint32_t>& draw_lines() const { return line_list_.items; }
  const std::vector<uint8_t>& face_states() const { return face_states_; }
  const std::vector<uint8_t>& edge_states() const { return edge_states_; }
  const std::vector<uint8_t>& vertex_states() const { return vertex_states_; }
  bool has_texcoords() const { return has_texcoords_; }
  // The face slots (sorted) whose corners or vertex positions the last update() found
  // changed: faces that are new, gone, reshaped or moved. Empty after a full rebuild
  // (DrawUpdateStats::full), which stands for every face. What the pick hierarchy refits.
  const std::vector<uint32_t>& touched_faces() const { return touched_faces_; }

  const Highlight& highlight() const { return highlight_; }

  // The slot ranges rewritten since the last call (all of them after a full rebuild).
  struct Changes {
    SlotRanges corners;   // vertices_, triangles_ and lines_ (same slot numbers)
    SlotRanges vertices;  // points_
    SlotRanges face_states, edge_states, vertex_states;
    SlotRanges draw_triangles, draw_lines;  // positions in the compact lists
    size_t bytes() const;                   // what uploading them costs
  };
  Changes take_changes();

 private:
  void full_rebuild(const Mesh& mesh);
  void write_face(const Mesh& mesh, FaceId f);
  void write_corner_line(const Mesh& mesh, uint32_t c);
  void write_vertex(const Mesh& mesh, uint32_t v);  // normal into its corners, point index
  void set_state(std::vector<uint8_t>& states, std::vector<uint32_t>& dirty, uint32_t slot, uint8_t value);

  // A compact list of K-index entries, each standing for one corner slot.
  template <int K>
  struct CompactList {
    std::vector<uint32_t> items;  // K indices per entry
    std::vector<uint32_t> slot;   // entry -> corner slot
    std::vector<uint32_t> at;     // corner slot -> entry, or kAbsent
    std::vector<uint32_t> dirty;  // entries rewritten since take_changes()
    static constexpr uint32_t kAbsent = 0xffffffffu;
    void clear() {
      items.clear();
      slot.clear();
      at.clear();
      dirty.clear();
    }
    // Brings slot c's entry in line with `src` (K indices; live unless all equal).
    void sync(uint32_t c, const uint32_t* src, bool record);
  };
  void sync_lists(const uint32_t* corners, size_t n, bool record);
  void rebuild_lists();

  std::vector<DrawVertex> vertices_;
  std::vector<uint32_t> triangles_, lines_, points_;
  std::vector<uint8_t> face_states_, edge_states_, vertex_states_;
  bool has_texcoords_ = false;
  bool built_ = false;
  CompactList<3> tri_list_;
  CompactList<2> line_list_;

  // Copies of some of a mesh's arrays, by tag (Mesh::array<A>).
  template <MeshArray... A>
  struct ArrayCopies {
    std::tuple<Mesh::Array<A>...> arrays;
    template <MeshArray X>
    auto& get() {
      constexpr size_t i = index_of(X);
      static_assert(i < sizeof...(A), "no copy of that array");
      return std::get<i>(arrays);
    }
    static constexpr size_t index_of(MeshArray x) {
      size_t i = 0;
      for (MeshArray a : {A...}) {
        if (a == x) break;
        ++i;
      }
      return i;
    }
    void assign(const Mesh& m) { ((get<A>() = m.array<A>()), ...); }
  };
  // The mesh as seen last: what update() compares against.
  ArrayCopies<MeshArray::kCorners, MeshArray::kFaces, MeshArray::kVertexCorners, MeshArray::kPositions,
              MeshArray::kTexcoords>
      shadow_;
  // The mesh's sync point when the copies above were last equal to its arrays.
  Mesh::SyncPoint synced_;
  bool tracking_ = true;
  size_t compared_bytes_ = 0;

  std::vector<uint32_t> touched_faces_;

  Highlight highlight_;
  // Slots rewritten since take_changes(); `full_` when everything was.
  bool full_ = false;
  std::vector<uint32_t> dirty_corners_, dirty_vertices_, dirty_face_states_, dirty_edge_states_, dirty_vertex_states_;
};

// Packs a unit vector for GL_INT_2_10_10_10_REV.
uint32_t pack_normal(const Vec3& n);

}  // namespace topmod
