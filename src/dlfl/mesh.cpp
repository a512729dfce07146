#include "dlfl/mesh.h"

#include <algorithm>
#include <string>

#include "dlfl/errors.h"

namespace topmod {

namespace {
std::string corner_name(CornerId c) { return "corner " + std::to_string(c.idx); }
}  // namespace

// ---- the arrays by tag ----------------------------------------------------------------

Mesh::ArrayBytes Mesh::array_bytes(MeshArray a) const {
  ArrayBytes r;
  for_each_array([&](auto at) {
    if (at.tag == a) r = bytes_of(at.of(*this));
  });
  return r;
}

const char* Mesh::array_name(MeshArray a) {
  static_assert(std::tuple_size_v<decltype(array_table())> == kMeshArrays, "one entry per MeshArray");
  const char* name = "";
  for_each_array([&](auto at) {
    if (at.tag == a) name = at.entry.name;
  });
  return name;
}

bool Mesh::changed_ranges(MeshArray a, const SyncPoint& since, std::vector<ByteRange>& out) const {
  if (since.history != log_.history() || since.stamp >= log_.stamp()) {
    out.clear();
    return false;
  }
  return log_.changed_since(a, since.stamp, array_bytes(a).bytes, out);
}

CornerId Mesh::corner_at(FaceId f, uint32_t c) const {
  CornerId x = first_corner(f);
  for (uint32_t i = 0; i < c; ++i) x = next(x);
  return x;
}

uint32_t Mesh::valence(VertexId v) const {
  if (is_point_sphere(v)) return 0;
  uint32_t n = 0;
  for (CornerId c : vertex_corners(v)) {
    (void)c;
    ++n;
  }
  return n;
}

// ---- attributes ------------------------------------------------------------------------

void Mesh::enable_texcoords() {
  if (has_texcoords_) return;
  has_texcoords_ = true;
  replaced<MeshArray::kTexcoords>().assign(corners_.size(), Vec2{});
}
void Mesh::enable_normals() {
  if (has_normals_) return;
  has_normals_ = true;
  replaced<MeshArray::kNormals>().assign(corners_.size(), Vec3{});
}
void Mesh::disable_texcoords() {
  has_texcoords_ = false;
  std::vector<Vec2>().swap(replaced<MeshArray::kTexcoords>());
}
void Mesh::disable_normals() {
  has_normals_ = false;
  std::vector<Vec3>().swap(replaced<MeshArray::kNormals>());
}

void Mesh::set_material(FaceId f, uint32_t m) {
  if (face_material_.empty()) {
    if (m == 0) return;
    replaced<MeshArray::kFaceMaterials>().assign(faces_.size(), 0);
  }
  wmaterial(f.idx) = m;
}

uint32_t Mesh::add_material(const std::string& name) {
  for (uint32_t i = 0; i < material_names_.size(); ++i)
    if (material_names_[i] == name) return i;
  material_names_.push_back(name);
  return uint32_t(material_names_.size() - 1);
}

const Mesh::MaterialLook& Mesh::material_look(uint32_t m) const {
  static const MaterialLook kDefaultLook;
  return m < material_looks_.size() ? material_looks_[m] : kDefaultLook;
}

void Mesh::set_material_look(uint32_t m, const MaterialLook& look) {
  if (m >= material_names_.size())
    throw PreconditionError("material " + std::to_string(m) + " is not in the table of " +
                            std::to_string(material_names_.size()) + " materials");
  if (material_looks_.size() <= m) material_looks_.resize(m + 1);
  material_looks_[m] = look;
}

void Mesh::set_face_group(FaceId f, uint32_t g) {
  if (g >= face_group_names_.size())
    throw PreconditionError("face group " + std::to_string(g) + " is not in the table of " +
                            std::to_string(face_group_names_.size()) + " names");
  if (face_group_.empty()) {
    if (g == 0) return;
    replaced<MeshArray::kFaceGroups>().assign(faces_.size(), 0);
  }
  wgroup(f.idx) = g;
}

void Mesh::set_smoothing_group(FaceId f, uint32_t group) {
  if (face_smoothing_.empty()) replaced<MeshArray::kFaceSmoothing>().assign(faces_.size(), 0);
  wsmoothing(f.idx) = group;
}

uint32_t Mesh::add_face_group(const FaceGroupName& name) {
  for (uint32_t i = 0; i < face_group_names_.size(); ++i)
    if (face_group_names_[i] == name) return i;
  face_group_names_.push_back(name);
  return uint32_t(face_group_names_.size() - 1);
}

void Mesh::set_boundary(FaceId f, bool b) {
  if (face_boundary_.empty()) {
    if (!b) return;
    replaced<MeshArray::kFaceBoundary>().assign(faces_.size(), 0);
  }
  wboundary(f.idx) = b ? 1 : 0;
}

void Mesh::copy_corner_attributes(uint32_t from, uint32_t to) {
  if (has_texcoords_) wtexcoord(to) = texcoords_[from];
  if (has_normals_) wnormal(to) = normals_[from];
}

// Every per-face attribute array of the table (a kFace array other than the face records
// themselves) that this mesh has: f(ArrayAt<A>{}). An attribute added to the table is
// copied, grown and cleared by the functions below with no change to them.
template <class F>
void Mesh::for_each_face_attribute(F&& f) {
  for_each_array([&](auto at) {
    if constexpr (at.slots == Slots::kFace && at.tag != MeshArray::kFaces)
      if (!at.of(*this).empty()) f(at);
  });
}

void Mesh::copy_face_attributes(uint32_t from, uint32_t to) {
  for_each_face_attribute([&](auto at) { written<at.tag>(to) = at.of(*this)[from]; });
}

void Mesh::clear_face_attributes(uint32_t f) {
  for_each_face_attribute([&](auto at) { written<at.tag>(f) = typename decltype(at)::Element{}; });
}

// ---- slots -----------------------------------------------------------------------------

uint32_t Mesh::alloc_vertex(const Vec3& p) {
  ++num_vertices_;
  if (!free_vertices_.empty()) {
    uint32_t v = free_vertices_.back();
    free_vertices_.pop_back();  // a shorter array: nothing to mark
    wposition(v) = p;
    return v;
  }
  push<MeshArray::kPositions>(p);
  push<MeshArray::kVertexCorners>(kNone);
  return uint32_t(positions_.size() - 1);
}

uint32_t Mesh::alloc_face() {
  ++num_faces_;
  uint32_t f;
  if (!free_faces_.empty()) {
    f = free_faces_.back();
    free_faces_.pop_back();
  } else {
    f = uint32_t(faces_.size());
    push<MeshArray::kFaces>({kNone, 0});
    for_each_face_attribute([&](auto at) { push<at.tag>(typename decltype(at)::Element{}); });
  }
  clear_face_attributes(f);
  return f;
}

uint32_t Mesh::alloc_corner() {
  ++num_corners_;
  if (!free_corners_.empty()) {
    uint32_t c = free_corners_.back();
    free_corners_.pop_back();
    return c;
  }
  push<MeshArray::kCorners>({kNone, kNone, kNone, kNone, kNone});
  if (has_texcoords_) push<MeshArray::kTexcoords>(Vec2{});
  if (has_normals_) push<MeshArray::kNormals>(Vec3{});
  return uint32_t(corners_.size() - 1);
}

void Mesh::free_vertex(uint32_t v) {
  --num_vertices_;
  wvertex_corner(v) = kNone;
  wposition(v) = Vec3{};
  push<MeshArray::kFreeVertices>(v);
}

void Mesh::free_face(uint32_t f) {
  --num_faces_;
  wface(f) = {kNone, 0};
  clear_face_attributes(f);
  push<MeshArray::kFreeFaces>(f);
}

void Mesh::free_corner(uint32_t c) {
  --num_corners_;
  wcorner(c) = {kNone, kNone, kNone, kNone, kNone};
  if (has_texcoords_) wtexcoord(c) = Vec2{};
  if (has_normals_) wnormal(c) = Vec3{};
  push<MeshArray::kFreeCorners>(c);
}

uint32_t Mesh::assign_face(uint32_t from, uint32_t to, uint32_t f, uint32_t watch, bool* saw_watch) {
  uint32_t n = 0;
  uint32_t c = from;
  for (;;) {
    wcorner(c).face = f;
    if (c == watch) *saw_watch = true;
    ++n;
    if (c == to) break;
    c = corners_[c].next;
  }
  return n;
}

// ---- the four operators -------------------------------------------------------------------

CreateVertexResult Mesh::create_vertex(const Vec3& p) {
  uint32_t f = alloc_face();
  uint32_t v = alloc_vertex(p);
  uint32_t c = alloc_corner();
  wcorner(c) = {v, f, c, c, kNone};
  if (has_texcoords_) wtexcoord(c) = Vec2{};
  if (has_normals_) wnormal(c) = Vec3{};
  wface(f) = {c, 1};
  wvertex_corner(v) = c;
  return {VertexId(v), FaceId(f), CornerId(c)};
}

DeleteVertexResult Mesh::delete_vertex(VertexId v) {
  if (!is_alive(v)) throw PreconditionError("delete_vertex: vertex " + std::to_string(v.idx) + " does not exist");
  if (!is_point_sphere(v))
    throw PreconditionError("delete_vertex: vertex " + std::to_string(v.idx) + " still has " +
                            std::to_string(valence(v)) + " edge(s); only an isolated vertex can be deleted");
  uint32_t c = vertex_corner_[v.idx];
  uint32_t f = corners_[c].face;
  // Freed in the reverse of create_vertex's allocation order, so that creating a
  // vertex again reuses exactly these slots.
  free_face(f);
  free_vertex(v.idx);
  free_corner(c);
  return {FaceId(f), CornerId(c)};
}

InsertEdgeResult Mesh::insert_edge(CornerId c1h, CornerId c2h) {
  if (!is_alive(c1h)) throw PreconditionError("insert_edge: " + corner_name(c1h) + " does not exist");
  if (!is_alive(c2h)) throw PreconditionError("insert_edge: " + corner_name(c2h) + " does not exist");
  InsertEdgeResult r;
  if (c1h == c2h) return r;
  const uint32_t c1 = c1h.idx, c2 = c2h.idx;
  const uint32_t f1 = corners_[c1].face, f2 = corners_[c2].face;
  const uint32_t p1 = corners_[c1].prev, p2 = corners_[c2].prev;

  if (f1 == f2) {
    // Split: f = (c2 y.. c1*), f' = (c1 x.. c2*).
    const uint32_t c1s = alloc_corner();
    const uint32_t c2s = alloc_corner();
    const uint32_t nf = alloc_face();
    // The two new corners are written whole, once each (every write is a change-log
    // mark), already linked and paired: (p1 c1s c2 ..) and (p2 c2s c1 ..).
    wcorner(c1s) = {corners_[c1].vertex, f1, c2, p1, c2s | kPrimaryBit};
    wcorner(c2s) = {corners_[c2].vertex, nf, c1, p2, c1s};
    copy_corner_attributes(c1, c1s);
    copy_corner_attributes(c2, c2s);
    wcorner(p1).next = c1s;  // p1 != p2 and c1 != c2: four different fields
    wcorner(c2).prev = c1s;
    wcorner(p2).next = c2s;
    wcorner(c1).prev = c2s;
    bool first_moved = false;
    const uint32_t n_new = assign_face(c1, c2s, nf, faces_[f1].first, &first_moved);
    const uint32_t old_size = faces_[f1].size;
    wface(nf) = {c1, n_new};
    wface(f1).size = old_size + 2 - n_new;
    if (first_moved) wface(f1).first = c2;
    copy_face_attributes(f1, nf);
    ++num_edges_;
    r.edge = EdgeId(c1s);
    r.c1_copy = CornerId(c1s);
    r.c2_copy = CornerId(c2s);
    r.split = true;
    r.face = FaceId(f1);
    r.other_face = FaceId(nf);
    return r;
  }

  // Merge f2 into f1: (c1* c2 .. pv(c2) c2* c1 .. pv(c1)). A point-sphere's corner
  // stands for both itself and its copy.
  const bool ps1 = corners_[c1].mate == kNone;
  const bool ps2 = corners_[c2].mate == kNone;
  const uint32_t c1s = ps1 ? c1 : alloc_corner();
  const uint32_t c2s = ps2 ? c2 : alloc_corner();
  const uint32_t s1 = faces_[f1].size, s2 = faces_[f2].size;
  if (!ps1) {
    wcorner(c1s) = {corners_[c1].vertex, f1, kNone, kNone, kNone};
    copy_corner_attributes(c1, c1s);
  }
  if (!ps2) {
    wcorner(c2s) = {corners_[c2].vertex, f1, kNone, kNone, kNone};
    copy_corner_attributes(c2, c2s);
  }
  if (!ps1) link(p1, c1s);
  link(c1s, c2);
  if (!ps2) link(p2, c2s);
  link(c2s, c1);
  set_mates(c1s, c2s);
  bool unused = false;
  assign_face(c2, c2s, f1, kNone, &unused);
  wface(f1).size = s1 + s2 + (ps1 ? 0 : 1) + (ps2 ? 0 : 1);
  free_face(f2);
  ++num_edges_;
  r.edge = EdgeId(c1s);
  r.c1_copy = CornerId(c1s);
  r.c2_copy = CornerId(c2s);
  r.split = false;
  r.face = FaceId(f1);
  r.other_face = FaceId(f2);
  return r;
}

DeleteEdgeResult Mesh::delete_edge(EdgeId e, bool cleanup) {
  if (!is_alive(e)) throw PreconditionError("delete_edge: edge " + std::to_string(e.idx) + " does not exist");
  DeleteEdgeResult r;
  const uint32_t a = e.idx;
  const uint32_t b = corners_[a].mate & kIndexMask;
  const uint32_t u = corners_[a].vertex, w = corners_[b].vertex;
  const uint32_t fa = corners_[a].face, fb = corners_[b].face;
  const uint32_t na = corners_[a].next, nb = corners_[b].next;
  const uint32_t pa = corners_[a].prev, pb = corners_[b].prev;
  r.restore_c1 = CornerId(nb);
  r.restore_c2 = CornerId(na);

  // Survivors: a corner whose vertex would be left with no corner stays as that
  // vertex's point-sphere.
  bool keep_a = false, keep_b = false;
  // Re-points a vertex's corner away from the corners being removed.
  auto repoint = [&](uint32_t vtx, uint32_t candidate1, uint32_t candidate2) {
    const uint32_t vc = vertex_corner_[vtx];
    if (vc != a && vc != b) return;
    wvertex_corner(vtx) = candidate1 != a && candidate1 != b ? candidate1 : candidate2;
  };

  if (fa != fb) {
    // Merge fb into fa: (na .. pa)(nb .. pb).
    const bool mono_a = na == a, mono_b = nb == b;  // one-corner faces (self-loops)
    r.split = false;
    r.face = FaceId(fa);
    r.other_face = FaceId(fb);
    const uint32_t sa = faces_[fa].size, sb = faces_[fb].size;
    if (mono_a && mono_b) {
      // The lone loop of a one-vertex sphere: only the vertex remains.
      keep_a = true;
      CornerRecord& ca = wcorner(a);
      ca.next = ca.prev = a;
      ca.mate = kNone;
      wface(fa) = {a, 1};
    } else {
      uint32_t start;
      if (mono_a) {
        link(pb, nb);
        start = nb;
      } else if (mono_b) {
        link(pa, na);
        start = na;
      } else {
        link(pa, nb);
        link(pb, na);
        start = na;
      }
      if (!mono_b) {
        bool unused = false;
        assign_face(nb, pb, fa, kNone, &unused);
      }
      uint32_t first = faces_[fa].first;
      if (first == a) first = start;
      wface(fa) = {first, sa + sb - 2};
      repoint(u, nb, na);
      repoint(w, na, nb);
    }
    free_face(fb);
  } else {
    // Split: the face (a X b Y) becomes (Y) in fa and (X) in a new face.
    r.split = true;
    const bool x_empty = na == b, y_empty = nb == a;
    keep_b = x_empty;
    keep_a = y_empty;
    const uint32_t old_first = faces_[fa].first;
    const uint32_t nf = alloc_face();
    copy_face_attributes(fa, nf);
    bool first_in_x = false;
    if (x_empty) {
      CornerRecord& cb = wcorner(b);
      cb.next = cb.prev = b;
      cb.mate = kNone;
      cb.face = nf;
      wface(nf) = {b, 1};
    } else {
      link(pb, na);
      uint32_t n = assign_face(na, pb, nf, old_first, &first_in_x);
      wface(nf) = {na, n};
    }
    if (y_empty) {
      CornerRecord& ca = wcorner(a);
      ca.next = ca.prev = a;
      ca.mate = kNone;
      wface(fa) = {a, 1};
    } else {
      link(pa, nb);
      uint32_t first = old_first;
      if (first_in_x || first == a || first == b) first = nb;
      wface(fa) = {first, faces_[fa].size - 2 - faces_[nf].size + (x_empty ? 1 : 0)};
    }
    if (!keep_a) repoint(u, nb, na);
    if (!keep_b) repoint(w, na, nb);
    r.face = FaceId(fa);
    r.other_face = FaceId(nf);
  }
  --num_edges_;

  // Free in the reverse of insert_edge's allocation order (c1* then c2*).
  if (!keep_b) free_corner(b);
  if (!keep_a) free_corner(a);

  // Point-spheres left behind, w's before u's so that re-creating u then w reuses
  // the slots in order.
  if (keep_b) {
    r.point_sphere_vertices[r.point_spheres] = VertexId(w);
    r.point_sphere_positions[r.point_spheres++] = positions_[w];
  }
  if (keep_a) {
    r.point_sphere_vertices[r.point_spheres] = VertexId(u);
    r.point_sphere_positions[r.point_spheres++] = positions_[u];
  }
  if (cleanup) {
    for (int i = 0; i < r.point_spheres; ++i) delete_vertex(r.point_sphere_vertices[i]);
  }
  return r;
}

// ---- maintenance ---------------------------------------------------------------------------

void Mesh::reserve(size_t vertices, size_t faces, size_t corners) {
  positions_.reserve(vertices);
  vertex_corner_.reserve(vertices);
  faces_.reserve(faces);
  corners_.reserve(corners);
  if (has_texcoords_) texcoords_.reserve(corners);
  if (has_normals_) normals_.reserve(corners);
}

size_t Mesh::memory_bytes() const {
  size_t b = sizeof(Mesh) + log_.memory_bytes();
  for_each_array([&](auto at) {
    const auto& v = at.of(*this);
    b += v.capacity() * sizeof(v[0]);
  });
  return b;
}

bool Mesh::operator==(const Mesh& o) const {
  bool same = has_texcoords_ == o.has_texcoords_ && has_normals_ == o.has_normals_ &&
              material_names_ == o.material_names_ && material_looks_ == o.material_looks_ &&
              face_group_names_ == o.face_group_names_ && num_vertices_ == o.num_vertices_ &&
              num_edges_ == o.num_edges_ && num_faces_ == o.num_faces_ && num_corners_ == o.num_corners_;
  for_each_array([&](auto at) { same = same && at.of(*this) == at.of(o); });
  return same;
}

Mesh::CompactMap Mesh::compact() {
  CompactMap map;
  auto build_map = [](size_t n, auto alive) {
    std::vector<uint32_t> m(n, kNone);
    uint32_t next = 0;
    for (uint32_t i = 0; i < n; ++i)
      if (alive(i)) m[i] = next++;
    return m;
  };
  map.vertices = build_map(vertex_corner_.size(), [&](uint32_t i) { return vertex_corner_[i] != kNone; });
  map.faces = build_map(faces_.size(), [&](uint32_t i) { return faces_[i].first != kNone; });
  map.corners = build_map(corners_.size(), [&](uint32_t i) { return corners_[i].face != kNone; });
  if (is_compact()) return map;

  // Every array's live slots go to their new numbers, by the map of what its slots stand
  // for; the links among them are renumbered on the way. All the new arrays first, so
  // that running out of memory leaves the mesh as it was.
  auto map_of = [&](Slots s) -> const std::vector<uint32_t>& {
    return s == Slots::kCorner ? map.corners : s == Slots::kFace ? map.faces : map.vertices;
  };
  auto live_count = [&](Slots s) {
    return s == Slots::kCorner ? num_corners_ : s == Slots::kFace ? num_faces_ : num_vertices_;
  };
  auto renumbered = [&](auto at, const auto& x) {
    constexpr MeshArray a = decltype(at)::tag;
    if constexpr (a == MeshArray::kCorners) {
      CornerRecord d;
      d.vertex = map.vertices[x.vertex];
      d.face = map.faces[x.face];
      d.next = map.corners[x.next];
      d.prev = map.corners[x.prev];
      d.mate = x.mate == kNone ? kNone : (map.corners[x.mate & kIndexMask] | (x.mate & kPrimaryBit));
      return d;
    } else if constexpr (a == MeshArray::kFaces) {
      return FaceRecord{map.corners[x.first], x.size};
    } else if constexpr (a == MeshArray::kVertexCorners) {
      return map.corners[x];
    } else {
      return x;  // positions and attributes move unchanged
    }
  };
  auto fresh = std::apply([](auto... e) { return std::tuple<typename decltype(e)::Type...>{}; }, array_table());
  for_each_array([&](auto at) {
    if constexpr (at.slots != Slots::kFreeList) {
      const auto& v = at.of(*this);
      if (v.empty()) return;  // an attribute the mesh does not have
      const std::vector<uint32_t>& m = map_of(at.slots);
      auto& out = std::get<size_t(at.tag)>(fresh);
      out.resize(live_count(at.slots));
      for (uint32_t i = 0; i < v.size(); ++i)
        if (m[i] != kNone) out[m[i]] = renumbered(at, v[i]);
    }
  });
  for_each_array([&](auto at) {
    if constexpr (at.slots == Slots::kFreeList)
      at.of(*this).clear();
    else
      at.of(*this) = std::move(std::get<size_t(at.tag)>(fresh));
  });
  log_.mark_everything();
  return map;
}

// ---- ranks -----------------------------------------------------------------------------------

namespace {
template <class Id>
uint32_t rank_in(const Mesh& m, Mesh::Range<Id> range, Id x) {
  uint32_t r = 0;
  for (Id y : range) {
    if (y == x) return r;
    ++r;
  }
  (void)m;
  return Mesh::kNone;
}
template <class Id>
Id by_rank(Mesh::Range<Id> range, uint32_t rank) {
  uint32_t r = 0;
  for (Id y : range) {
    if (r == rank) return y;
    ++r;
  }
  return Id();
}
}  // namespace

uint32_t rank_of(const Mesh& m, VertexId v) { return rank_in(m, m.vertices(), v); }
uint32_t rank_of(const Mesh& m, EdgeId e) { return rank_in(m, m.edges(), e); }
uint32_t rank_of(const Mesh& m, FaceId f) { return rank_in(m, m.faces(), f); }
VertexId vertex_by_rank(const Mesh& m, uint32_t rank) { return by_rank(m.vertices(), rank); }
EdgeId edge_by_rank(const Mesh& m, uint32_t rank) { return by_rank(m.edges(), rank); }
FaceId face_by_rank(const Mesh& m, uint32_t rank) { return by_rank(m.faces(), rank); }

}  // namespace topmod
