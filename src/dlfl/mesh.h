#pragma once
// The Doubly Linked Face List (Akleman & Chen 1999; Akleman, Chen & Srinivasan 2003).
//
// Every face is a cyclic list of corners (one occurrence of a vertex in a face).
// Every corner starts one *side* of an edge: corner c owns the side running
// vertex(c) -> vertex(next(c)). An edge is the pair of its two sides, so an edge
// is identified by the corner that starts its first side (its *primary* corner):
// EdgeId and CornerId share one index space, and an edge needs no storage of its
// own beyond the corners' mate links.
//
//        vertex(next(c))
//             ^   |
//     side c  |   |  side mate(c)
//             |   v
//         vertex(c)
//
// The rotation at a vertex is implicit: the corner after c around its vertex is
// mate(prev(c)). Because every edge has exactly two sides and every face cycle is
// closed, anything this structure can hold is an orientable 2-manifold; validate()
// checks the one remaining condition (the corners at a vertex form one cycle).
//
// A point-sphere is a face of one corner whose corner starts no side: an isolated
// vertex. Self-loops, multi-edges and faces of one or two corners are legal.
//
// Connectivity changes only through the four operators below (and the builders in
// builder.h). Geometry and per-corner attributes have free setters.
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "dlfl/change_log.h"
#include "dlfl/handles.h"
#include "dlfl/record_array.h"
#include "dlfl/vec.h"

namespace topmod {

struct CreateVertexResult {
  VertexId vertex;
  FaceId face;      // the point-sphere's one-corner face
  CornerId corner;  // its corner
};

struct DeleteVertexResult {
  FaceId removed_face;
  CornerId removed_corner;
};

struct InsertEdgeResult {
  EdgeId edge;         // invalid when the call was a no-op (c1 == c2)
  CornerId c1_copy;    // starts the side vertex(c1) -> vertex(c2); the edge's primary corner
  CornerId c2_copy;    // starts the side back; equals c2 when c2 was a point-sphere
  bool split = false;  // true: one face was split; false: two faces were merged
  FaceId face;         // the face that kept its id (f1 when merging, f when splitting)
  FaceId other_face;   // split: the new face; merge: the freed face of c2
};

struct DeleteEdgeResult {
  bool split = false;  // true: the edge's face was split in two; false: two faces merged
  FaceId face;         // the face that kept its id
  FaceId other_face;   // split: the new face; merge: the freed face
  // What insert_edge(restore_c1, restore_c2) needs to put the edge back (these corners
  // survive the deletion unless cleanup removed their point-sphere).
  CornerId restore_c1, restore_c2;
  // Point-spheres left behind (cleanup == false) or removed (cleanup == true), in
  // the order they were removed. At most two.
  VertexId point_sphere_vertices[2];
  Vec3 point_sphere_positions[2];
  int point_spheres = 0;
};

class Mesh {
 public:
  Mesh() = default;

  // ---- counts of live elements -------------------------------------------------
  size_t num_vertices() const { return num_vertices_; }
  size_t num_edges() const { return num_edges_; }
  size_t num_faces() const { return num_faces_; }
  size_t num_corners() const { return num_corners_; }
  bool empty() const { return num_faces_ == 0; }

  // Array sizes (live + dead slots): the bound for arrays indexed by handles.
  // Edges are indexed by their primary corner, so edge_capacity() == corner_capacity().
  size_t vertex_capacity() const { return vertex_corner_.size(); }
  size_t face_capacity() const { return faces_.size(); }
  size_t corner_capacity() const { return corners_.size(); }
  size_t edge_capacity() const { return corners_.size(); }

  bool is_alive(VertexId v) const { return v.idx < vertex_corner_.size() && vertex_corner_[v.idx] != kNone; }
  bool is_alive(FaceId f) const { return f.idx < faces_.size() && faces_[f.idx].first != kNone; }
  bool is_alive(CornerId c) const { return c.idx < corners_.size() && corners_[c.idx].face != kNone; }
  bool is_alive(EdgeId e) const {
    return e.idx < corners_.size() && corners_[e.idx].face != kNone && corners_[e.idx].mate != kNone &&
           (corners_[e.idx].mate & kPrimaryBit);
  }

  // ---- corners ------------------------------------------------------------------
  VertexId vertex(CornerId c) const { return VertexId(corners_[c.idx].vertex); }
  FaceId face(CornerId c) const { return FaceId(corners_[c.idx].face); }
  CornerId next(CornerId c) const { return CornerId(corners_[c.idx].next); }
  CornerId prev(CornerId c) const { return CornerId(corners_[c.idx].prev); }
  // The corner that starts the other side of c's edge (invalid for a point-sphere).
  CornerId mate(CornerId c) const {
    uint32_t m = corners_[c.idx].mate;
    return m == kNone ? CornerId() : CornerId(m & kIndexMask);
  }
  // The edge whose side c starts (invalid for a point-sphere corner).
  EdgeId edge(CornerId c) const {
    uint32_t m = corners_[c.idx].mate;
    if (m == kNone) return EdgeId();
    return (m & kPrimaryBit) ? EdgeId(c.idx) : EdgeId(m & kIndexMask);
  }
  bool is_primary(CornerId c) const {
    uint32_t m = corners_[c.idx].mate;
    return m != kNone && (m & kPrimaryBit);
  }
  // The next corner around vertex(c), turning the same way for every vertex.
  CornerId next_around_vertex(CornerId c) const { return mate(prev(c)); }
  // The previous corner around vertex(c): the inverse of next_around_vertex.
  CornerId prev_around_vertex(CornerId c) const { return next(mate(c)); }

  // ---- edges --------------------------------------------------------------------
  // side(e, 0) is the primary corner, side(e, 1) its mate.
  CornerId side(EdgeId e, int i) const { return i == 0 ? CornerId(e.idx) : mate(CornerId(e.idx)); }
  VertexId edge_vertex(EdgeId e, int i) const { return vertex(side(e, i)); }
  bool is_self_loop(EdgeId e) const { return edge_vertex(e, 0) == edge_vertex(e, 1); }

  // ---- faces --------------------------------------------------------------------
  CornerId first_corner(FaceId f) const { return CornerId(faces_[f.idx].first); }
  uint32_t degree(FaceId f) const { return faces_[f.idx].size; }
  bool is_point_sphere(FaceId f) const {
    return faces_[f.idx].size == 1 && corners_[faces_[f.idx].first].mate == kNone;
  }
  // Makes c the first corner of its face (no connectivity change: the cycle is the
  // same, only where a walk starts; "reorder-face").
  void set_first_corner(CornerId c) { wface(corners_[c.idx].face).first = c.idx; }
  // The c-th corner walking the face from its first corner (O(c)).
  CornerId corner_at(FaceId f, uint32_t c) const;

  // ---- vertices -----------------------------------------------------------------
  CornerId corner(VertexId v) const { return CornerId(vertex_corner_[v.idx]); }
  const Vec3& position(VertexId v) const { return positions_[v.idx]; }
  void set_position(VertexId v, const Vec3& p) { wposition(v.idx) = p; }
  // Number of edge ends at v (a self-loop counts twice); 0 for a point-sphere.
  uint32_t valence(VertexId v) const;
  bool is_point_sphere(VertexId v) const { return corners_[vertex_corner_[v.idx]].mate == kNone; }

  // ---- per-corner attributes (arrays exist only once enabled) -------------------
  // Normals are carried, not maintained: the operators copy them to new corners and
  // set_position leaves them, so after an edit they may be stale (or zero). Rather than
  // have every operator and setter drop or recompute them (more core writes, more for the
  // change log and undo to follow, and a cost on every edit for a value only output
  // needs), the writers never use them and compute normals from the geometry they write
  // (shading_normals, dlfl/geometry.h). What is stored is kept for .dlfl files.
  bool has_texcoords() const { return has_texcoords_; }
  bool has_normals() const { return has_normals_; }
  void enable_texcoords();
  void enable_normals();
  void disable_texcoords();
  void disable_normals();
  Vec2 texcoord(CornerId c) const { return has_texcoords_ ? texcoords_[c.idx] : Vec2{}; }
  Vec3 normal(CornerId c) const { return has_normals_ ? normals_[c.idx] : Vec3{}; }
  void set_texcoord(CornerId c, const Vec2& t) { wtexcoord(c.idx) = t; }  // needs enable_texcoords()
  void set_normal(CornerId c, const Vec3& n) { wnormal(c.idx) = n; }      // needs enable_normals()

  // ---- per-face attributes ----------------------------------------------------------
  // Materials are small indices into a table of names; 0 is the default material
  // (named "default" unless set otherwise).
  uint32_t material(FaceId f) const { return face_material_.empty() ? 0 : face_material_[f.idx]; }
  void set_material(FaceId f, uint32_t m);
  uint32_t add_material(const std::string& name);  // returns the existing index for a known name
  const std::vector<std::string>& material_names() const { return material_names_; }
  bool has_materials() const { return !face_material_.empty(); }
  // How a material looks, as an MTL file says it: its diffuse colour (Kd) and, optionally,
  // the image that colours it (map_Kd; a path as the reader resolved it, relative to the
  // working folder or absolute). A material with no look set has the default one.
  struct MaterialLook {
    Vec3 kd{0.8, 0.8, 0.8};
    std::string map_kd;
    bool operator==(const MaterialLook&) const = default;
  };
  const MaterialLook& material_look(uint32_t m) const;
  void set_material_look(uint32_t m, const MaterialLook& look);                        // m < material_names().size()
  const std::vector<MaterialLook>& material_looks() const { return material_looks_; }  // may be shorter than the table

  // Object and group names (OBJ `o` and `g`): each face has a small index into a table of
  // (object, group) pairs; entry 0 is the unnamed pair, which every face has until set.
  // insert_edge and delete_edge give a face they make its parent's entry, as they do the
  // material, and the remeshers' builders give each face its parent face's entry
  // (inherit_face_attributes, dlfl/builder.h), as they do the material and its look.
  struct FaceGroupName {
    std::string object, group;
    bool operator==(const FaceGroupName&) const = default;
  };
  uint32_t face_group(FaceId f) const { return face_group_.empty() ? 0 : face_group_[f.idx]; }
  void set_face_group(FaceId f, uint32_t g);           // g < face_group_names().size()
  uint32_t add_face_group(const FaceGroupName& name);  // returns the existing index for a known pair
  const std::vector<FaceGroupName>& face_group_names() const { return face_group_names_; }
  bool has_face_groups() const { return !face_group_.empty(); }

  // Smoothing groups (OBJ `s`): per face a number, 0 meaning "off" (shaded flat). A mesh
  // read from a file with `s` statements has them (every face then has one, 0 for those
  // before the first `s`); faces made from a face take its group. The writers' normals
  // (shading_normals, dlfl/geometry.h) are split where two faces' groups differ and
  // around a face that is off, as well as at the crease angle.
  uint32_t smoothing_group(FaceId f) const { return face_smoothing_.empty() ? 0 : face_smoothing_[f.idx]; }
  void set_smoothing_group(FaceId f, uint32_t group);  // makes the mesh have smoothing groups
  bool has_smoothing_groups() const { return !face_smoothing_.empty(); }

  // A boundary face closes a hole of an open mesh; writers of OBJ/OFF leave it out.
  bool is_boundary(FaceId f) const { return !face_boundary_.empty() && face_boundary_[f.idx] != 0; }
  void set_boundary(FaceId f, bool b);
  bool has_boundary_marks() const { return !face_boundary_.empty(); }
  // Whether any face carries a per-face attribute that a mesh made from this one inherits
  // (remeshing schemes, inherit_face_attributes in dlfl/builder.h).
  bool has_face_attributes() const {
    return has_materials() || has_boundary_marks() || has_face_groups() || has_smoothing_groups() ||
           !material_looks_.empty();
  }

  // ---- the four operators ---------------------------------------------------------
  // A new point-sphere at p. V+1, F+1.
  CreateVertexResult create_vertex(const Vec3& p);

  // Removes a point-sphere. Anything else is a PreconditionError naming the vertex.
  DeleteVertexResult delete_vertex(VertexId v);

  // Inserts an edge from vertex(c1) to vertex(c2).
  //
  // Same face: the face splits along the chord. Walking f from c1 as
  // (c1 x1..xk c2 y1..ym), f becomes (c2 y1..ym c1*) and a new face (c1 x1..xk c2*):
  //
  //      y..  c2              y..  c2
  //     /       \            /    / |
  //    |    f    |    ->    | f  /  |  f'
  //     \       /            \  /   |
  //      c1 -- x..            c1*  c1 x..
  //
  // Different faces f1, f2: they merge into f1 (f2 is freed) as
  // (c1* c2 nx(c2)..pv(c2) c2* c1 nx(c1)..pv(c1)); a point-sphere contributes its
  // one corner in place of both the original and the copy. Within one component
  // this adds a handle (genus + 1); across two it joins them.
  //
  // c1* and c2* are new corners copying c1's and c2's attributes. A split's new face
  // copies f's per-face attributes (material, boundary mark): both parts of a split
  // boundary face stay boundary faces. A merge keeps f1's attributes for the merged face
  // (a boundary f1 merged with a real f2 gives a boundary face, and the other way round a
  // real one), as for its material. c1 == c2 is a no-op. O(size of the faces touched).
  InsertEdgeResult insert_edge(CornerId c1, CornerId c2);

  // Deletes an edge: the exact inverse of insert_edge (same corners in the same
  // cyclic order; freed slots are reused last-freed-first, so inserting the edge
  // back through restore_c1/restore_c2 gives back the same element numbers).
  // With cleanup, point-spheres the deletion leaves behind are removed.
  DeleteEdgeResult delete_edge(EdgeId e, bool cleanup = true);

  // ---- maintenance ------------------------------------------------------------------
  // Renumbers live elements in storage order and drops dead slots. Returns, for each
  // kind, the new index of every old slot (kNone for a dead one).
  struct CompactMap {
    std::vector<uint32_t> vertices, faces, corners;
  };
  CompactMap compact();
  bool is_compact() const { return free_vertices_.empty() && free_faces_.empty() && free_corners_.empty(); }

  void reserve(size_t vertices, size_t faces, size_t corners);
  // Bytes held by the mesh's arrays (their capacity, not only their size).
  size_t memory_bytes() const;

  // Exact equality of storage: the same slots, links, positions, attributes and free lists.
  // (The change log below is bookkeeping, not state: it is not compared.)
  bool operator==(const Mesh& o) const;

  // ---- change tracking (MeshChangeLog, dlfl/change_log.h) -------------------------------
  // A holder of a copy of the mesh's arrays takes a sync point when its copy is equal to
  // them; changed_ranges() then names the block-aligned byte ranges of one array (as
  // array_bytes() below) that may differ from the copy, or returns false: compare the
  // whole array (another mesh's or a default sync point, the array replaced since, or
  // much of it changed).
  struct SyncPoint {
    uint64_t history = 0, stamp = 0;
  };
  // Raises the log's stamp, so that later writes are stamped above the point taken.
  SyncPoint take_sync_point() { return {log_.history(), log_.take_stamp()}; }
  // The same for a holder that may only read the mesh (the renderer is handed a const
  // Mesh&): a point must still raise the stamp, or the next write would carry the
  // point's own stamp and go unseen. The stamp is bookkeeping, not part of the mesh's
  // value (operator== and copies ignore it), so this one write is allowed on a const
  // mesh, and it is atomic: two readers of one mesh may take points at once.
  SyncPoint take_sync_point_as_reader() const { return {log_.history(), log_.take_stamp_as_reader()}; }
  bool changed_ranges(MeshArray a, const SyncPoint& since, std::vector<ByteRange>& out) const;

  // ---- iteration over live elements -------------------------------------------------
  template <class Id>
  class Range {
   public:
    class iterator {
     public:
      iterator(const Mesh* m, uint32_t i, uint32_t end) : m_(m), i_(i), end_(end) { skip(); }
      Id operator*() const { return Id(i_); }
      iterator& operator++() {
        ++i_;
        skip();
        return *this;
      }
      bool operator!=(const iterator& o) const { return i_ != o.i_; }
      bool operator==(const iterator& o) const { return i_ == o.i_; }

     private:
      void skip() {
        while (i_ < end_ && !m_->is_alive(Id(i_))) ++i_;
      }
      const Mesh* m_;
      uint32_t i_, end_;
    };
    Range(const Mesh* m, uint32_t end) : m_(m), end_(end) {}
    iterator begin() const { return iterator(m_, 0, end_); }
    iterator end() const { return iterator(m_, end_, end_); }

   private:
    const Mesh* m_;
    uint32_t end_;
  };
  Range<VertexId> vertices() const { return {this, uint32_t(vertex_capacity())}; }
  Range<FaceId> faces() const { return {this, uint32_t(face_capacity())}; }
  Range<CornerId> corners() const { return {this, uint32_t(corner_capacity())}; }
  Range<EdgeId> edges() const { return {this, uint32_t(edge_capacity())}; }

  // Walks a cycle of corners: a face (next) or a vertex's rotation (next_around_vertex).
  class CornerCycle {
   public:
    class iterator {
     public:
      iterator(const Mesh* m, CornerId c, bool around, bool at_end)
          : m_(m), start_(c), c_(c), around_(around), at_end_(at_end) {}
      CornerId operator*() const { return c_; }
      iterator& operator++() {
        c_ = around_ ? m_->next_around_vertex(c_) : m_->next(c_);
        if (c_ == start_ || !c_.valid()) at_end_ = true;
        return *this;
      }
      bool operator!=(const iterator& o) const { return at_end_ != o.at_end_; }

     private:
      const Mesh* m_;
      CornerId start_, c_;
      bool around_, at_end_;
    };
    CornerCycle(const Mesh* m, CornerId start, bool around) : m_(m), start_(start), around_(around) {}
    iterator begin() const { return iterator(m_, start_, around_, !start_.valid()); }
    iterator end() const { return iterator(m_, start_, around_, true); }

   private:
    const Mesh* m_;
    CornerId start_;
    bool around_;
  };
  // The corners of f in order, from its first corner.
  CornerCycle face_corners(FaceId f) const { return {this, first_corner(f), false}; }
  // The corners at v in rotation order. A point-sphere yields its one corner.
  CornerCycle vertex_corners(VertexId v) const {
    CornerId c = corner(v);
    return {this, c, !is_point_sphere(v)};
  }

  // ---- raw storage, for the builders, validate() and whole-mesh passes ---------------
  static constexpr uint32_t kNone = 0xffffffffu;
  static constexpr uint32_t kPrimaryBit = 0x80000000u;
  static constexpr uint32_t kIndexMask = 0x7fffffffu;
  struct CornerRecord {
    uint32_t vertex, face, next, prev;
    uint32_t mate;  // index of the mate corner | kPrimaryBit on the edge's primary corner; kNone: point-sphere
    bool operator==(const CornerRecord&) const = default;
  };
  struct FaceRecord {
    uint32_t first, size;
    bool operator==(const FaceRecord&) const = default;
  };
  const RecordArray<CornerRecord>& corner_records() const { return corners_; }
  const RecordArray<FaceRecord>& face_records() const { return faces_; }
  const std::vector<uint32_t>& vertex_corner_records() const { return vertex_corner_; }
  const std::vector<Vec3>& positions() const { return positions_; }
  const std::vector<Vec2>& texcoord_records() const { return texcoords_; }
  const std::vector<Vec3>& normal_records() const { return normals_; }
  const std::vector<uint32_t>& face_material_records() const { return face_material_; }
  const std::vector<uint8_t>& face_boundary_records() const { return face_boundary_; }
  const std::vector<uint32_t>& face_group_records() const { return face_group_; }
  const std::vector<uint32_t>& face_smoothing_records() const { return face_smoothing_; }
  const std::vector<uint32_t>& free_vertices() const { return free_vertices_; }
  const std::vector<uint32_t>& free_faces() const { return free_faces_; }
  const std::vector<uint32_t>& free_corners() const { return free_corners_; }

 private:
  // ---- the table of arrays ----------------------------------------------------------------
  // Every array of the mesh, once, in MeshArray order: its tag, its name, what one of its
  // slots stands for, its member. The write accessors, changed_ranges(), array_bytes(),
  // operator==, memory_bytes(), compact() and MeshDelta go over this table, so an array
  // added here is marked, compared, counted, compacted and recorded everywhere.
  enum class Slots { kCorner, kFace, kVertex, kFreeList };  // compact() renumbers by these
  template <class V>
  struct ArrayEntry {
    using Type = V;
    MeshArray tag;
    const char* name;
    Slots slots;
    V Mesh::*member;
  };
  template <class V>
  static constexpr ArrayEntry<V> entry(MeshArray tag, const char* name, Slots slots, V Mesh::*member) {
    return {tag, name, slots, member};
  }
  // The table itself, and ArrayAt below, are defined after the class: they name its
  // members, and a compiler may not look into a member function's body (array_table's
  // deduced type) before the class is complete.
  static constexpr auto array_table();
  // One entry as a type, so that its tag, slots and element type are constants. (That
  // there are no more entries than tags is checked in mesh.cpp, where the table's type
  // is known.)
  template <MeshArray A>
  struct ArrayAt;
  // f(ArrayAt<A>{}) for every array, in MeshArray order.
  template <class F>
  static void for_each_array(F&& f) {
    [&]<size_t... K>(std::index_sequence<K...>) { (f(ArrayAt<MeshArray(K)>{}), ...); }
    (std::make_index_sequence<kMeshArrays>{});
  }

 public:
  // ---- the arrays by tag (MeshArray), as the table above lists them ----------------------
  // The array tag A names, read-only, and its type.
  template <MeshArray A>
  const auto& array() const {
    return ArrayAt<A>::of(*this);
  }
  template <MeshArray A>
  using Array = typename ArrayAt<A>::Type;
  // An array's raw bytes (its size, not its capacity), for byte-wise comparisons.
  struct ArrayBytes {
    const unsigned char* data = nullptr;
    size_t bytes = 0;
  };
  ArrayBytes array_bytes(MeshArray a) const;
  // "corner", "face", "vertex-corner", ...: for messages.
  static const char* array_name(MeshArray a);

 private:
  friend class MeshBuilderAccess;
  friend class MeshDelta;  // restores recorded states byte for byte (dlfl/mesh_delta.h)

  template <class V>
  static ArrayBytes bytes_of(const V& v) {
    return {reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(typename V::value_type)};
  }

  uint32_t alloc_vertex(const Vec3& p);
  uint32_t alloc_face();
  uint32_t alloc_corner();
  void free_vertex(uint32_t v);
  void free_face(uint32_t f);
  void free_corner(uint32_t c);
  // Writable elements, the whole-array writes (defined after the class, with the table).
  template <MeshArray A>
  typename ArrayAt<A>::Element& written(uint32_t i);
  CornerRecord& wcorner(uint32_t c);
  FaceRecord& wface(uint32_t f);
  uint32_t& wvertex_corner(uint32_t v);
  Vec3& wposition(uint32_t v);
  Vec2& wtexcoord(uint32_t c);
  Vec3& wnormal(uint32_t c);
  uint32_t& wmaterial(uint32_t f);
  uint8_t& wboundary(uint32_t f);
  uint32_t& wgroup(uint32_t f);
  uint32_t& wsmoothing(uint32_t f);
  template <MeshArray A>
  void push(const typename ArrayAt<A>::Element& x);
  template <MeshArray A>
  typename ArrayAt<A>::Type& replaced();
  void link(uint32_t a, uint32_t b) {
    wcorner(a).next = b;
    wcorner(b).prev = a;
  }
  void set_mates(uint32_t primary, uint32_t other) {
    wcorner(primary).mate = other | kPrimaryBit;
    wcorner(other).mate = primary;
  }
  void copy_corner_attributes(uint32_t from, uint32_t to);
  template <class F>
  void for_each_face_attribute(F&& f);
  void copy_face_attributes(uint32_t from, uint32_t to);
  void clear_face_attributes(uint32_t f);  // every per-face attribute
  // Sets face f on every corner from `from` up to and including `to` (walking next);
  // returns how many corners were visited and whether `watch` was among them.
  uint32_t assign_face(uint32_t from, uint32_t to, uint32_t f, uint32_t watch, bool* saw_watch);

  // First, so that a copy assignment marks everything before it touches an array.
  MeshChangeLog log_;
  RecordArray<CornerRecord> corners_;
  RecordArray<FaceRecord> faces_;
  std::vector<uint32_t> vertex_corner_;  // any corner of the vertex
  std::vector<Vec3> positions_;

  bool has_texcoords_ = false, has_normals_ = false;
  std::vector<Vec2> texcoords_;          // per corner slot, when enabled
  std::vector<Vec3> normals_;            // per corner slot, when enabled
  std::vector<uint32_t> face_material_;  // per face slot, when any face has a material other than 0
  std::vector<uint8_t> face_boundary_;   // per face slot, when any face was marked
  std::vector<std::string> material_names_{"default"};
  std::vector<MaterialLook> material_looks_;  // by material index; missing entries: the default look
  std::vector<uint32_t> face_group_;          // per face slot, when any face has a group other than 0
  std::vector<FaceGroupName> face_group_names_{FaceGroupName{}};
  std::vector<uint32_t> face_smoothing_;  // per face slot, when the mesh has smoothing groups

  std::vector<uint32_t> free_vertices_, free_faces_, free_corners_;
  size_t num_vertices_ = 0, num_edges_ = 0, num_faces_ = 0, num_corners_ = 0;
};

// ---- the table of arrays, and the writes that go through it ------------------------------

constexpr auto Mesh::array_table() {
  return std::tuple{
      entry(MeshArray::kCorners, "corner", Slots::kCorner, &Mesh::corners_),
      entry(MeshArray::kFaces, "face", Slots::kFace, &Mesh::faces_),
      entry(MeshArray::kVertexCorners, "vertex-corner", Slots::kVertex, &Mesh::vertex_corner_),
      entry(MeshArray::kPositions, "position", Slots::kVertex, &Mesh::positions_),
      entry(MeshArray::kTexcoords, "texcoord", Slots::kCorner, &Mesh::texcoords_),
      entry(MeshArray::kNormals, "normal", Slots::kCorner, &Mesh::normals_),
      entry(MeshArray::kFaceMaterials, "face-material", Slots::kFace, &Mesh::face_material_),
      entry(MeshArray::kFaceBoundary, "face-boundary", Slots::kFace, &Mesh::face_boundary_),
      entry(MeshArray::kFaceGroups, "face-group", Slots::kFace, &Mesh::face_group_),
      entry(MeshArray::kFaceSmoothing, "face-smoothing", Slots::kFace, &Mesh::face_smoothing_),
      entry(MeshArray::kFreeVertices, "free-vertex", Slots::kFreeList, &Mesh::free_vertices_),
      entry(MeshArray::kFreeFaces, "free-face", Slots::kFreeList, &Mesh::free_faces_),
      entry(MeshArray::kFreeCorners, "free-corner", Slots::kFreeList, &Mesh::free_corners_),
  };
}

template <MeshArray A>
struct Mesh::ArrayAt {
  static constexpr auto entry = std::get<size_t(A)>(array_table());
  static_assert(entry.tag == A, "the table lists the arrays in MeshArray order");
  static constexpr MeshArray tag = A;
  static constexpr Slots slots = entry.slots;
  using Type = typename decltype(entry)::Type;
  using Element = typename Type::value_type;
  // Byte copies (MeshDelta) and byte comparisons (the change log's holders) are exact
  // only for these; padding would make memcmp see differences operator== does not.
  static_assert(std::is_trivially_copyable_v<Element> &&
                (std::has_unique_object_representations_v<Element> || std::is_same_v<Element, Vec3> ||
                 std::is_same_v<Element, Vec2>));
  template <class M>  // Mesh or const Mesh
  static auto& of(M& m) {
    return m.*entry.member;
  }
};

// Writable elements: every write to an array goes through one of these, which marks the
// element's block in the change log first.
template <MeshArray A>
typename Mesh::ArrayAt<A>::Element& Mesh::written(uint32_t i) {
  log_.mark_element<typename ArrayAt<A>::Element>(A, i);
  return ArrayAt<A>::of(*this)[i];
}
inline Mesh::CornerRecord& Mesh::wcorner(uint32_t c) { return written<MeshArray::kCorners>(c); }
inline Mesh::FaceRecord& Mesh::wface(uint32_t f) { return written<MeshArray::kFaces>(f); }
inline uint32_t& Mesh::wvertex_corner(uint32_t v) { return written<MeshArray::kVertexCorners>(v); }
inline Vec3& Mesh::wposition(uint32_t v) { return written<MeshArray::kPositions>(v); }
inline Vec2& Mesh::wtexcoord(uint32_t c) { return written<MeshArray::kTexcoords>(c); }
inline Vec3& Mesh::wnormal(uint32_t c) { return written<MeshArray::kNormals>(c); }
inline uint32_t& Mesh::wmaterial(uint32_t f) { return written<MeshArray::kFaceMaterials>(f); }
inline uint8_t& Mesh::wboundary(uint32_t f) { return written<MeshArray::kFaceBoundary>(f); }
inline uint32_t& Mesh::wgroup(uint32_t f) { return written<MeshArray::kFaceGroups>(f); }
inline uint32_t& Mesh::wsmoothing(uint32_t f) { return written<MeshArray::kFaceSmoothing>(f); }
// push_back, marking the new element (room for its stamp first: the mark cannot fail).
template <MeshArray A>
void Mesh::push(const typename ArrayAt<A>::Element& x) {
  using T = typename ArrayAt<A>::Element;
  auto& v = ArrayAt<A>::of(*this);
  log_.reserve(A, (v.size() + 1) * sizeof(T));
  v.push_back(x);
  log_.mark_element<T>(A, v.size() - 1);
}
// The whole array, to be replaced (assigned, emptied): marked so.
template <MeshArray A>
typename Mesh::ArrayAt<A>::Type& Mesh::replaced() {
  log_.mark_all(A);
  return ArrayAt<A>::of(*this);
}

// The rank of a live element among the live elements of its kind in storage order
// (the number a user sees), and back. O(capacity).
uint32_t rank_of(const Mesh& m, VertexId v);
uint32_t rank_of(const Mesh& m, EdgeId e);
uint32_t rank_of(const Mesh& m, FaceId f);
VertexId vertex_by_rank(const Mesh& m, uint32_t rank);
EdgeId edge_by_rank(const Mesh& m, uint32_t rank);
FaceId face_by_rank(const Mesh& m, uint32_t rank);

}  // namespace topmod
