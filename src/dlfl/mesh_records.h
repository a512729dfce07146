#pragma once
// Whole-mesh records for dense builders: code that knows its result's connectivity by
// construction (a remeshing step) writes the mesh's own corner and face records in final
// order into MeshArrays and hands them to adopt_mesh_arrays() (dlfl/builder.h), with no
// conversion on the way.
//
// How a corner record stores its edge (the mate's index, plus a flag on the edge's primary
// side; docs/core.md) is the core's business: a dense builder writes corners through
// MeshArrays and reads an input's corners through the record_* functions below, so that
// the packing is known in src/dlfl alone.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "dlfl/record_array.h"
#include "dlfl/vec.h"

namespace topmod {

// The most corners a mesh can index (a result with more must be refused before it is made).
inline constexpr size_t kMaxCorners = Mesh::kIndexMask;

// ---- reading an input's corner records ----------------------------------------------------
// A corner without a mate is a point-sphere's single corner.
inline bool record_has_mate(const Mesh::CornerRecord& r) { return r.mate != Mesh::kNone; }
// The corner across r's edge; only for a corner with a mate.
inline uint32_t record_mate(const Mesh::CornerRecord& r) { return r.mate & Mesh::kIndexMask; }
// Whether r starts its edge's primary side (the side whose corner is the EdgeId); only for a
// corner with a mate.
inline bool record_is_primary(const Mesh::CornerRecord& r) { return (r.mate & Mesh::kPrimaryBit) != 0; }

// ---- writing a result -------------------------------------------------------------------
// A result's records, written in final order: every slot is live, vertices
// [0, num_vertices()), faces [0, num_faces()), corners [0, num_corners()), all counted up
// front. The corner, face and vertex-corner records are allocated by the begin_* calls,
// unset (each is meant to be written once, in place: a step's output is 100 MB that would
// otherwise be written twice), and written through the setters; the plain per-element
// arrays are filled directly. A step allocates each array where it starts writing it, so
// that repeated steps reuse the memory the last one freed instead of faulting in fresh pages.
//
// The setters check their indices in debug builds only: in the remeshing steps' loops even
// a compare per record is measurable, and a step's layout is checked by its tests
// (adopt_mesh_arrays(..., true) and validate() on every result). What adopt_mesh_arrays()
// checks in every build is listed in dlfl/builder.h.
class MeshArrays {
 public:
  MeshArrays(size_t vertices, size_t faces, size_t corners);

  size_t num_vertices() const { return nv_; }
  size_t num_faces() const { return nf_; }
  size_t num_corners() const { return nc_; }

  void begin_corners();
  void begin_faces();
  void begin_vertex_corners();

  // Corner c lies at `vertex` in `face`, between `prev` and `next` of that face, and its
  // side pairs with the side of corner `mate`. The lower corner of each pair is the edge's
  // primary side, as the builders make it.
  void set_corner(uint32_t c, uint32_t vertex, uint32_t face, uint32_t next, uint32_t prev, uint32_t mate) {
    set_corner(c, vertex, face, next, prev, mate, mate > c);
  }
  // The same with the primary side named: for a step that knows it without a compare, or
  // records copied from a mesh (whose operators may have made either side primary).
  void set_corner(uint32_t c, uint32_t vertex, uint32_t face, uint32_t next, uint32_t prev, uint32_t mate,
                  bool primary) {
    if (kCheckWrites && (std::max(std::max(c, next), std::max(prev, mate)) >= corner_slots_ || vertex >= nv_ ||
                         face >= nf_ || mate == c))
      refuse_corner(c, vertex, face, next, prev, mate);
    corners_[c] = {vertex, face, next, prev, primary ? mate | Mesh::kPrimaryBit : mate};
  }
  // The single corner of a point-sphere: no edge, alone in its face (checked in every build:
  // it is rare).
  void set_point_sphere_corner(uint32_t c, uint32_t vertex, uint32_t face) {
    if (c >= corner_slots_ || vertex >= nv_ || face >= nf_) refuse_corner(c, vertex, face, c, c, Mesh::kNone);
    corners_[c] = {vertex, face, c, c, Mesh::kNone};
    ++point_spheres_;
  }
  // Moves a written corner to another vertex.
  void set_corner_vertex(uint32_t c, uint32_t vertex) {
    if (kCheckWrites && (c >= corner_slots_ || vertex >= nv_)) refuse_corner(c, vertex, 0, 0, 0, 0);
    corners_[c].vertex = vertex;
  }
  // What was written, for a step that reworks its own records (read a corner's mate with
  // the record_* functions above).
  const Mesh::CornerRecord& corner_record(uint32_t c) const { return corners_[c]; }
  const Mesh::FaceRecord& face_record(uint32_t f) const { return faces_[f]; }
  uint32_t corner_vertex(uint32_t c) const { return corners_[c].vertex; }
  // The corner and face records allocated by begin_corners() / begin_faces(), as bytes (for
  // populate_for_writing, dlfl/memory.h: a step may have them mapped while it works on).
  const void* corner_bytes() const { return corners_.data(); }
  size_t corner_bytes_size() const { return corners_.size() * sizeof(Mesh::CornerRecord); }
  const void* face_bytes() const { return faces_.data(); }
  size_t face_bytes_size() const { return faces_.size() * sizeof(Mesh::FaceRecord); }
  // Face f: `size` corners, walked from `first` by next.
  void set_face(uint32_t f, uint32_t first, uint32_t size) {
    if (kCheckWrites && (f >= face_slots_ || first >= nc_ || size == 0 || size > nc_)) refuse_face(f, first, size);
    faces_[f] = {first, size};
    face_sizes_ += size;
  }
  // The corner that vertex v starts its rotation from.
  void set_vertex_corner(uint32_t v, uint32_t c) {
    if (kCheckWrites && (v >= vertex_slots_ || c >= nc_)) refuse_vertex(v, c);
    vertex_corner_[v] = c;
  }

  std::vector<Vec3> positions;              // num_vertices() of them, filled by the caller
  std::vector<Vec2> texcoords;              // empty, or one per corner
  std::vector<uint32_t> face_materials;     // empty, or one per face
  std::vector<std::string> material_names;  // empty means {"default"}
  // Inheritance (dlfl/builder.h, inherit_face_attributes), in place of face_materials and
  // material_names: when parent_mesh is set, face f takes every per-face attribute of the
  // face in slot face_parent[f] of parent_mesh.
  const Mesh* parent_mesh = nullptr;
  std::vector<uint32_t> face_parent;

 private:
  friend class MeshBuilderAccess;
  friend struct MeshArraysTestAccess;  // validate()'s tests break written records on purpose
  [[noreturn]] void refuse_corner(uint32_t c, uint32_t vertex, uint32_t face, uint32_t next, uint32_t prev,
                                  uint32_t mate) const;
  [[noreturn]] void refuse_face(uint32_t f, uint32_t first, uint32_t size) const;
  [[noreturn]] void refuse_vertex(uint32_t v, uint32_t c) const;

#ifdef NDEBUG
  static constexpr bool kCheckWrites = false;
#else
  static constexpr bool kCheckWrites = true;
#endif
  // Sizes and tallies are size_t, so that the compiler may keep them in registers across a
  // loop of record stores (a store to a uint32_t field cannot change them).
  size_t nv_ = 0, nf_ = 0, nc_ = 0;
  size_t corner_slots_ = 0, face_slots_ = 0, vertex_slots_ = 0;  // allocated by begin_*
  size_t point_spheres_ = 0, face_sizes_ = 0;
  RecordArray<Mesh::CornerRecord> corners_;
  RecordArray<Mesh::FaceRecord> faces_;
  std::vector<uint32_t> vertex_corner_;
};

}  // namespace topmod
