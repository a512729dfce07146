#include "dlfl/builder.h"

#include <algorithm>
#include <charconv>
#include <numeric>
#include <string>

#include "dlfl/memory.h"
#include "dlfl/validate.h"

namespace topmod {

// The builders fill the mesh's arrays directly; this is the only code outside Mesh
// that may.
class MeshBuilderAccess {
 public:
  static void assign(Mesh& m, RecordArray<Mesh::CornerRecord> corners, RecordArray<Mesh::FaceRecord> faces,
                     std::vector<uint32_t> vertex_corner, std::vector<Vec3> positions, size_t num_edges) {
    m.num_corners_ = corners.size();
    m.num_faces_ = faces.size();
    m.num_vertices_ = positions.size();
    m.num_edges_ = num_edges;
    m.corners_ = std::move(corners);
    m.faces_ = std::move(faces);
    m.vertex_corner_ = std::move(vertex_corner);
    m.positions_ = std::move(positions);
    for (MeshArray a : {MeshArray::kCorners, MeshArray::kFaces, MeshArray::kVertexCorners, MeshArray::kPositions})
      m.log_.mark_all(a);
  }
  // adopt_mesh_arrays(): the tallies of the writes (each index was checked as it was written).
  static void adopt(Mesh& m, MeshArrays&& a) {
    const size_t NC = a.nc_, NF = a.nf_, NV = a.nv_;
    if (a.corners_.size() != NC || a.faces_.size() != NF || a.vertex_corner_.size() != NV)
      throw BuildError("the corner, face or vertex records were not all begun");
    if (a.positions.size() != NV) throw BuildError("positions do not match the vertices");
    if (!a.texcoords.empty() && a.texcoords.size() != NC)
      throw BuildError("texture coordinates do not match the corners");
    if (!a.face_materials.empty() && a.face_materials.size() != NF)
      throw BuildError("materials do not match the faces");
    if (a.face_sizes_ != NC)
      throw BuildError("the faces have " + std::to_string(a.face_sizes_) + " corners in all, not " +
                       std::to_string(NC));
    if ((NC - a.point_spheres_) % 2 != 0)
      throw BuildError(std::to_string(NC - a.point_spheres_) + " corners with an edge cannot pair up");
    assign(m, std::move(a.corners_), std::move(a.faces_), std::move(a.vertex_corner_), std::move(a.positions),
           (NC - a.point_spheres_) / 2);
    if (!a.texcoords.empty()) set_texcoords(m, std::move(a.texcoords));
    if (!a.face_materials.empty() || !a.material_names.empty()) {
      a.face_materials.resize(NF, 0);
      set_materials(m, std::move(a.face_materials), std::move(a.material_names));
    }
    if (a.parent_mesh) inherit(m, *a.parent_mesh, a.face_parent);
  }
  static void set_texcoords(Mesh& m, std::vector<Vec2> t) {
    m.has_texcoords_ = true;
    m.texcoords_ = std::move(t);
    m.log_.mark_all(MeshArray::kTexcoords);
  }
  static void set_normals(Mesh& m, std::vector<Vec3> n) {
    m.has_normals_ = true;
    m.normals_ = std::move(n);
    m.log_.mark_all(MeshArray::kNormals);
  }
  static void set_materials(Mesh& m, std::vector<uint32_t> mats, std::vector<std::string> names) {
    if (!names.empty()) m.material_names_ = std::move(names);
    bool any = std::any_of(mats.begin(), mats.end(), [](uint32_t x) { return x != 0; });
    if (any) m.face_material_ = std::move(mats);
    m.log_.mark_all(MeshArray::kFaceMaterials);
  }
  static void set_boundary(Mesh& m, std::vector<uint8_t> b) {
    bool any = std::any_of(b.begin(), b.end(), [](uint8_t x) { return x != 0; });
    if (any) m.face_boundary_ = std::move(b);
    m.log_.mark_all(MeshArray::kFaceBoundary);
  }
  // Every per-face attribute, each one line: a face takes its parent's value.
  // The tables the indices point into (material names and looks, object/group names)
  // come along whole.
  static void inherit(Mesh& m, const Mesh& from, const std::vector<uint32_t>& parent) {
    const size_t n = m.faces_.size();
    if (from.has_materials() || !from.material_looks_.empty()) {
      set_materials(m, from.has_materials() ? gathered(from.face_material_, parent, n) : std::vector<uint32_t>{},
                    from.material_names_);
      m.material_looks_ = from.material_looks_;
    }
    if (from.has_boundary_marks()) set_boundary(m, gathered(from.face_boundary_, parent, n));
    if (from.has_smoothing_groups()) {
      m.face_smoothing_ = gathered(from.face_smoothing_, parent, n);
      m.log_.mark_all(MeshArray::kFaceSmoothing);
    }
    if (from.has_face_groups()) {
      m.face_group_names_ = from.face_group_names_;
      m.face_group_ = gathered(from.face_group_, parent, n);
      m.log_.mark_all(MeshArray::kFaceGroups);
    }
  }

 private:
  template <class T>
  static std::vector<T> gathered(const std::vector<T>& of_parent, const std::vector<uint32_t>& parent, size_t n) {
    std::vector<T> out(n, T{});
    const size_t given = std::min(n, parent.size());
    for (size_t f = 0; f < given; ++f)
      if (parent[f] != Mesh::kNone) out[f] = of_parent[parent[f]];
    return out;
  }
};

namespace {

constexpr uint32_t kNone = Mesh::kNone;

// Names vertices in messages by their number in the input (and in the base a file
// format counts from), even after unused vertices were dropped.
// "(x, y, z)", each the shortest text that reads back as the coordinate: a vertex
// number alone does not find the vertex once a reader has welded or renumbered.
std::string point_text(const Vec3& p) {
  std::string out = "(";
  for (int k = 0; k < 3; ++k) {
    char buf[32];
    const double v = p[k] == 0 ? 0.0 : p[k];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    out += k < 2 ? ", " : ")";
  }
  return out;
}

struct VertexNames {
  std::vector<uint32_t> input_of;  // internal vertex -> input index
  uint32_t base = 0;
  const std::vector<Vec3>* positions = nullptr;  // by input index
  const std::function<Vec3(const Vec3&)>* shown = nullptr;
  uint32_t input(uint32_t v) const { return v < input_of.size() ? input_of[v] : v; }
  std::string number(uint32_t v) const { return std::to_string(input(v) + base); }
  std::string at(uint32_t v) const {
    if (!positions || input(v) >= positions->size()) return "?";
    const Vec3& p = (*positions)[input(v)];
    return point_text(shown && *shown ? (*shown)(p) : p);
  }
  std::string operator()(uint32_t v) const { return number(v) + " at " + at(v); }
  std::string edge(uint32_t u, uint32_t v) const {
    return number(u) + "-" + number(v) + " (from " + at(u) + " to " + at(v) + ")";
  }
};

// Outgoing half-edges grouped by source vertex (compressed rows).
struct OutgoingTable {
  std::vector<uint32_t> start;   // per vertex + 1
  std::vector<uint32_t> corner;  // half-edge (= corner) ids, grouped by source vertex
};

OutgoingTable outgoing_table(size_t num_vertices, const std::vector<uint32_t>& corner_vertex) {
  OutgoingTable t;
  t.start.assign(num_vertices + 1, 0);
  for (uint32_t v : corner_vertex) ++t.start[v + 1];
  for (size_t i = 0; i < num_vertices; ++i) t.start[i + 1] += t.start[i];
  t.corner.resize(corner_vertex.size());
  std::vector<uint32_t> fill(t.start.begin(), t.start.end() - 1);
  for (uint32_t c = 0; c < corner_vertex.size(); ++c) t.corner[fill[corner_vertex[c]]++] = c;
  return t;
}

// The working form of a polygon list: per corner its vertex, face and successor.
struct Corners {
  std::vector<uint32_t> vertex, face, next;
  std::vector<uint32_t> face_offsets;
  uint32_t size() const { return uint32_t(vertex.size()); }
  uint32_t target(uint32_t c) const { return vertex[next[c]]; }
};

Corners make_corners(const std::vector<uint32_t>& offsets, const std::vector<uint32_t>& verts,
                     const std::vector<uint32_t>& vmap) {
  Corners k;
  k.face_offsets = offsets;
  const size_t n = verts.size();
  k.vertex.resize(n);
  k.face.resize(n);
  k.next.resize(n);
  for (uint32_t f = 0; f + 1 < offsets.size(); ++f) {
    const uint32_t b = offsets[f], e = offsets[f + 1];
    for (uint32_t c = b; c < e; ++c) {
      k.vertex[c] = vmap[verts[c]];
      k.face[c] = f;
      k.next[c] = c + 1 == e ? b : c + 1;
    }
  }
  return k;
}

// Pairs each half-edge u->v with a v->u. mate[c] = kNone where none exists. Sets
// *duplicate to a corner whose directed edge occurs twice (kNone if none).
std::vector<uint32_t> pair_half_edges(const Corners& k, size_t num_vertices, uint32_t* duplicate) {
  OutgoingTable out = outgoing_table(num_vertices, k.vertex);
  std::vector<uint32_t> mate(k.size(), kNone);
  *duplicate = kNone;
  for (uint32_t c = 0; c < k.size(); ++c) {
    const uint32_t u = k.vertex[c], v = k.target(c);
    // A second u->v among u's outgoing half-edges makes the pairing ambiguous.
    uint32_t found = kNone;
    for (uint32_t i = out.start[v]; i < out.start[v + 1]; ++i) {
      const uint32_t d = out.corner[i];
      if (k.target(d) == u && d != c) {
        if (found != kNone) {
          *duplicate = c;
          break;
        }
        found = d;
      }
    }
    if (*duplicate == kNone) {
      for (uint32_t i = out.start[u]; i < out.start[u + 1]; ++i) {
        const uint32_t d = out.corner[i];
        if (d != c && k.target(d) == v) {
          *duplicate = c;
          break;
        }
      }
    }
    if (*duplicate != kNone) return mate;
    mate[c] = found;
  }
  return mate;
}

// Faces around each undirected edge, used to find orientation conflicts and
// non-manifold edges before the strict pairing.
void reorient_faces(Corners& k, std::vector<uint8_t>& flipped, size_t* count, const VertexNames& name) {
  const uint32_t n = k.size();
  struct Key {
    uint64_t key;
    uint32_t corner;
  };
  std::vector<Key> keys(n);
  for (uint32_t c = 0; c < n; ++c) {
    uint64_t a = k.vertex[c], b = k.target(c);
    if (a > b) std::swap(a, b);
    keys[c] = {(a << 32) | b, c};
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& x, const Key& y) { return x.key != y.key ? x.key < y.key : x.corner < y.corner; });
  // For every corner, the other corner on the same undirected edge (or kNone).
  std::vector<uint32_t> other(n, kNone);
  for (uint32_t i = 0; i < n;) {
    uint32_t j = i;
    while (j < n && keys[j].key == keys[i].key) ++j;
    if (j - i > 2) {
      const uint32_t u = uint32_t(keys[i].key >> 32), v = uint32_t(keys[i].key & 0xffffffffu);
      std::string faces;
      for (uint32_t x = i; x < j && x < i + 4; ++x)
        faces += (x > i ? ", " : "") + std::to_string(k.face[keys[x].corner]);
      throw BuildError("non-manifold edge " + name.edge(u, v) + ": used by " + std::to_string(j - i) +
                           " faces (faces " + faces + (j - i > 4 ? ", ..." : "") + ")",
                       k.face[keys[i].corner]);
    }
    if (j - i == 2) {
      other[keys[i].corner] = keys[i + 1].corner;
      other[keys[i + 1].corner] = keys[i].corner;
    }
    i = j;
  }
  const uint32_t F = uint32_t(k.face_offsets.size() - 1);
  flipped.assign(F, 0);
  std::vector<uint8_t> seen(F, 0);
  std::vector<uint32_t> queue;
  for (uint32_t seed = 0; seed < F; ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const uint32_t f = queue.back();
      queue.pop_back();
      for (uint32_t c = k.face_offsets[f]; c < k.face_offsets[f + 1]; ++c) {
        const uint32_t d = other[c];
        if (d == kNone) continue;
        const uint32_t g = k.face[d];
        // Same direction on both sides means the two faces disagree.
        const bool same_dir = k.vertex[c] == k.vertex[d];
        const uint8_t want = uint8_t(flipped[f] ^ (same_dir ? 1 : 0));
        if (g == f) {
          if (want != flipped[f])
            throw BuildError("non-orientable surface: face " + std::to_string(f) + " uses edge " +
                                 name.edge(k.vertex[c], k.target(c)) + " twice in the same direction",
                             f);
          continue;
        }
        if (!seen[g]) {
          seen[g] = 1;
          flipped[g] = want;
          queue.push_back(g);
        } else if (flipped[g] != want) {
          throw BuildError("non-orientable surface: the faces around edge " + name.edge(k.vertex[c], k.target(c)) +
                               " cannot be wound consistently (faces " + std::to_string(f) + " and " +
                               std::to_string(g) + ")",
                           g);
        }
      }
    }
  }
  *count = size_t(std::count(flipped.begin(), flipped.end(), 1));
}

// The common case in one pass: a closed, consistently wound 2-manifold that uses every
// vertex. Returns false as soon as the input is anything else (a side without its
// opposite, a side used twice, a vertex whose faces form more than one fan); the
// general path then builds or refuses it, so every repair and every message comes
// from one place. Where it succeeds it gives exactly what the general path gives.
struct ClosedBuild {
  RecordArray<Mesh::CornerRecord> corners;
  RecordArray<Mesh::FaceRecord> faces;
  std::vector<uint32_t> vertex_corner;
};

bool build_closed_manifold(const PolygonMeshInput& in, size_t num_vertices, ClosedBuild& out) {
  const std::vector<uint32_t>& offsets = in.face_offsets;
  const std::vector<uint32_t>& fv = in.face_vertices;
  const uint32_t F = uint32_t(in.num_faces());
  const uint32_t n = uint32_t(fv.size());

  // The sides leaving each vertex (compressed rows, in corner order): slots
  // start[u]..start[u+1] hold the sides that start at u, each with the vertex it runs
  // to, so the pairing below reads one short row per side instead of chasing corners.
  struct Side {
    uint32_t target, corner;
  };
  std::vector<uint32_t> start(num_vertices + 1, 0);
  for (uint32_t v : fv) ++start[v + 1];
  for (size_t v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  std::vector<Side> sides(n);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);

  // Corner records (mates still unset; corner c is entry c of the input) and the rows.
  RecordArray<Mesh::CornerRecord>& corners = out.corners;
  corners.reserve(n);
  out.faces.reserve(F);
  for (uint32_t f = 0; f < F; ++f) {
    const uint32_t b = offsets[f], e = offsets[f + 1];
    out.faces.push_back({b, e - b});
    for (uint32_t c = b; c < e; ++c) {
      const uint32_t next = c + 1 == e ? b : c + 1;
      corners.push_back({fv[c], f, next, c == b ? e - 1 : c - 1, kNone});
      sides[fill[fv[c]]++] = {fv[next], c};
    }
  }

  // Pair each side u->v with the one side v->u; the lower corner is the edge's primary.
  for (uint32_t u = 0; u < num_vertices; ++u) {
    const uint32_t b = start[u], e = start[u + 1];
    for (uint32_t i = b; i < e; ++i) {
      const uint32_t v = sides[i].target;
      for (uint32_t j = i + 1; j < e; ++j)
        if (sides[j].target == v) return false;  // u->v used twice
      uint32_t d = kNone;
      for (uint32_t j = start[v]; j < start[v + 1]; ++j)
        if (sides[j].target == u) {
          d = sides[j].corner;
          break;  // a second v->u is found when row v is checked
        }
      if (d == kNone) return false;  // no face on the other side
      const uint32_t c = sides[i].corner;
      corners[c].mate = d < c ? d : (d | Mesh::kPrimaryBit);
    }
  }

  // Each vertex's corner is its lowest, the first of its row. The disk condition: the
  // rotation from it visits all of the vertex's corners (one fan, not several).
  out.vertex_corner.resize(num_vertices);
  for (uint32_t u = 0; u < num_vertices; ++u) {
    const uint32_t c0 = sides[start[u]].corner;
    const uint32_t valence = start[u + 1] - start[u];
    out.vertex_corner[u] = c0;
    uint32_t steps = 0, c = c0;
    do {
      ++steps;
      c = corners[corners[c].prev].mate & Mesh::kIndexMask;
    } while (c != c0 && steps <= valence);
    if (steps != valence) return false;
  }
  return true;
}

void attach_materials(Mesh& mesh, const PolygonMeshInput& in, size_t num_faces) {
  if (in.face_materials.empty() && in.material_names.empty()) return;
  std::vector<uint32_t> mats(num_faces, 0);
  for (size_t f = 0; f < in.num_faces() && f < in.face_materials.size(); ++f) mats[f] = in.face_materials[f];
  MeshBuilderAccess::set_materials(mesh, std::move(mats), in.material_names);
}

}  // namespace

Mesh build_polygon_mesh(const PolygonMeshInput& in, const BuildOptions& options, BuildReport* report) {
  BuildReport local;
  BuildReport& rep = report ? *report : local;
  rep = BuildReport{};
  const size_t F = in.num_faces();
  const size_t NV = in.positions.size();
  if (F == 0) throw BuildError("the mesh has no faces");
  if (in.face_offsets.back() != in.face_vertices.size()) throw BuildError("face offsets do not match the vertex list");
  if (!in.texcoords.empty() && in.texcoords.size() != in.face_vertices.size())
    throw BuildError("texture coordinates do not match the face corners");
  if (!in.normals.empty() && in.normals.size() != in.face_vertices.size())
    throw BuildError("normals do not match the face corners");
  if (in.face_vertices.size() >= Mesh::kIndexMask) throw BuildError("too many face corners");

  auto shown = [&](const Vec3& p) { return point_text(options.shown_position ? options.shown_position(p) : p); };
  // Per face: at least two corners, indices in range, no vertex twice in a row.
  std::vector<uint8_t> used(NV, 0);
  for (uint32_t f = 0; f < F; ++f) {
    const uint32_t b = in.face_offsets[f], e = in.face_offsets[f + 1];
    if (e < b + 2)
      throw BuildError(
          "face " + std::to_string(f) + " has " + std::to_string(e - b) + " corner(s); a face needs at least 2", f);
    for (uint32_t c = b; c < e; ++c) {
      const uint32_t v = in.face_vertices[c];
      if (v >= NV)
        throw BuildError("face " + std::to_string(f) + " uses vertex " +
                             std::to_string(v + options.vertex_number_base) + ", but there are only " +
                             std::to_string(NV) + " vertices",
                         f);
      const uint32_t w = in.face_vertices[c + 1 == e ? b : c + 1];
      if (v == w)
        throw BuildError("face " + std::to_string(f) + " repeats vertex " +
                             std::to_string(v + options.vertex_number_base) + " at " + shown(in.positions[v]) +
                             " consecutively (a self-loop): this is ambiguous in a polygon list; use the .dlfl format",
                         f);
      used[v] = 1;
    }
  }

  // Drop unused vertices.
  rep.vertex_map.resize(NV);
  uint32_t nv = 0;
  for (uint32_t v = 0; v < NV; ++v) {
    if (used[v])
      rep.vertex_map[v] = nv++;
    else
      rep.vertex_map[v] = kNone;
  }
  rep.dropped_vertices = NV - nv;
  if (rep.dropped_vertices && !options.drop_unused_vertices) {
    for (uint32_t v = 0; v < NV; ++v)
      if (!used[v])
        throw BuildError("vertex " + std::to_string(v + options.vertex_number_base) + " at " + shown(in.positions[v]) +
                         " is used by no face");
  }

  if (rep.dropped_vertices == 0) {
    ClosedBuild closed;
    if (build_closed_manifold(in, nv, closed)) {
      const size_t num_edges = closed.corners.size() / 2;
      Mesh mesh;
      MeshBuilderAccess::assign(mesh, std::move(closed.corners), std::move(closed.faces),
                                std::move(closed.vertex_corner), in.positions, num_edges);
      if (!in.texcoords.empty()) MeshBuilderAccess::set_texcoords(mesh, in.texcoords);
      if (!in.normals.empty()) MeshBuilderAccess::set_normals(mesh, in.normals);
      attach_materials(mesh, in, F);
      return mesh;
    }
  }

  // The general path: unused vertices, open meshes, faces to turn round, refusals.
  Corners k = make_corners(in.face_offsets, in.face_vertices, rep.vertex_map);
  VertexNames names;
  names.base = options.vertex_number_base;
  names.positions = &in.positions;
  names.shown = &options.shown_position;
  names.input_of.resize(nv);
  for (uint32_t v = 0; v < NV; ++v)
    if (rep.vertex_map[v] != kNone) names.input_of[rep.vertex_map[v]] = v;
  std::vector<uint32_t> corner_src(k.size());  // input entry of each corner (changes when faces are turned round)
  std::iota(corner_src.begin(), corner_src.end(), 0u);

  uint32_t duplicate = kNone;
  std::vector<uint32_t> mate = pair_half_edges(k, nv, &duplicate);
  bool needs_repair = duplicate != kNone || std::find(mate.begin(), mate.end(), kNone) != mate.end();

  if (needs_repair && options.reorient) {
    std::vector<uint8_t> flipped;
    reorient_faces(k, flipped, &rep.reoriented_faces, names);
    if (rep.reoriented_faces) {
      // Turn a face round by reversing its corner entries.
      for (uint32_t f = 0; f < F; ++f) {
        if (!flipped[f]) continue;
        std::reverse(k.vertex.begin() + k.face_offsets[f], k.vertex.begin() + k.face_offsets[f + 1]);
        std::reverse(corner_src.begin() + k.face_offsets[f], corner_src.begin() + k.face_offsets[f + 1]);
      }
      mate = pair_half_edges(k, nv, &duplicate);
    }
  }
  if (duplicate != kNone) {
    const uint32_t f = k.face[duplicate];
    const uint32_t u = k.vertex[duplicate], v = k.target(duplicate);
    // Tell apart a face wound backwards from a true multi-edge.
    throw BuildError(
        "edge " + names.edge(u, v) + " is used twice in the same direction (face " + std::to_string(f) +
            "): either a face is wound inconsistently or an edge is used by three or more faces or doubled; "
            "multi-edges can only be stored in the .dlfl format",
        f);
  }

  // Boundary loops.
  std::vector<uint32_t> boundary_start;  // first corner index of each boundary face
  const uint32_t n_real = k.size();
  std::vector<uint32_t> unmatched;
  for (uint32_t c = 0; c < n_real; ++c)
    if (mate[c] == kNone) unmatched.push_back(c);
  if (!unmatched.empty()) {
    if (!options.close_boundaries) {
      const uint32_t c = unmatched.front();
      throw BuildError("open mesh: edge " + names.edge(k.vertex[c], k.target(c)) + " of face " +
                           std::to_string(k.face[c]) + " has no face on its other side",
                       k.face[c]);
    }
    // prev within real faces
    std::vector<uint32_t> prev(n_real);
    for (uint32_t c = 0; c < n_real; ++c) prev[k.next[c]] = c;
    // For an unmatched half-edge h = u->v, the boundary face has the side v->u; its
    // next side starts at u and goes to x where x->u is the unmatched half-edge found
    // by turning around u through the faces from h.
    std::vector<uint32_t> bcorner(n_real, kNone);  // boundary corner created for unmatched h (starts v->u)
    uint32_t next_corner = n_real;
    for (uint32_t h : unmatched) bcorner[h] = next_corner++;
    const uint32_t total = next_corner;
    k.vertex.resize(total);
    k.face.resize(total);
    k.next.resize(total, kNone);
    mate.resize(total, kNone);
    corner_src.resize(total, kNone);
    std::vector<uint32_t> bprev(total, kNone);
    for (uint32_t h : unmatched) {
      const uint32_t bc = bcorner[h];
      k.vertex[bc] = k.target(h);
      mate[bc] = h;
      mate[h] = bc;
      // Turn around u = vertex[h] from h to find the incoming unmatched half-edge.
      uint32_t x = prev[h];  // side (y -> u)
      size_t guard = 0;
      while (mate[x] != kNone && mate[x] < n_real) {
        x = prev[mate[x]];
        if (++guard > n_real) throw BuildError("could not trace the boundary at vertex " + names(k.vertex[h]));
      }
      // x = (y -> u) is unmatched: its boundary corner starts at u and follows bc.
      const uint32_t nb = bcorner[x];
      if (nb == kNone || bprev[nb] != kNone)
        throw BuildError("non-manifold vertex " + names(k.vertex[h]) + " on the boundary");
      k.next[bc] = nb;
      bprev[nb] = bc;
    }
    // Collect boundary cycles into faces.
    std::vector<uint8_t> done(total, 0);
    for (uint32_t h : unmatched) {
      const uint32_t s = bcorner[h];
      if (done[s]) continue;
      boundary_start.push_back(s);
      for (uint32_t c = s; !done[c]; c = k.next[c]) done[c] = 1;
    }
    rep.boundary_faces = boundary_start.size();
  }

  // Final storage: real corners keep their order; boundary faces' corners are
  // renumbered so each boundary face's corners are consecutive, after all real ones.
  const uint32_t n_total = k.size();
  std::vector<uint32_t> order(n_total - n_real);  // new index - n_real -> old boundary corner
  std::vector<uint32_t> renum(n_total);
  std::iota(renum.begin(), renum.begin() + n_real, 0u);
  std::vector<uint32_t> offsets = k.face_offsets;
  {
    uint32_t pos = n_real;
    for (uint32_t s : boundary_start) {
      uint32_t c = s;
      do {
        renum[c] = pos;
        order[pos - n_real] = c;
        ++pos;
        c = k.next[c];
      } while (c != s);
      offsets.push_back(pos);
    }
  }
  const uint32_t FT = uint32_t(offsets.size() - 1);
  RecordArray<Mesh::CornerRecord> corners(n_total);
  RecordArray<Mesh::FaceRecord> faces(FT);
  for (uint32_t f = 0; f < FT; ++f) {
    const uint32_t b = offsets[f], e = offsets[f + 1];
    faces[f] = {b, e - b};
    for (uint32_t c = b; c < e; ++c) {
      const uint32_t old = c < n_real ? c : order[c - n_real];
      const uint32_t m = renum[mate[old]];
      corners[c] = {k.vertex[old], f, c + 1 == e ? b : c + 1, c == b ? e - 1 : c - 1,
                    m < c ? m : (m | Mesh::kPrimaryBit)};
    }
  }
  std::vector<uint32_t> vertex_corner(nv, kNone);
  for (uint32_t c = n_total; c-- > 0;) vertex_corner[corners[c].vertex] = c;
  std::vector<Vec3> positions(nv);
  for (uint32_t v = 0; v < NV; ++v)
    if (rep.vertex_map[v] != kNone) positions[rep.vertex_map[v]] = in.positions[v];

  // The manifold disk condition: the corners at a vertex form one cycle.
  {
    std::vector<uint8_t> visited(n_total, 0);
    std::vector<uint8_t> vertex_done(nv, 0);
    for (uint32_t c0 = 0; c0 < n_total; ++c0) {
      if (visited[c0]) continue;
      const uint32_t v = corners[c0].vertex;
      if (vertex_done[v]) {
        throw BuildError(
            "non-manifold vertex " + names(v) + ": its faces form more than one fan (the surface touches itself there)",
            c0 < n_real ? int64_t(k.face[c0]) : -1);
      }
      vertex_done[v] = 1;
      uint32_t c = c0;
      do {
        visited[c] = 1;
        c = corners[corners[c].prev].mate & Mesh::kIndexMask;  // next around the vertex
      } while (c != c0);
    }
  }

  const size_t num_edges = n_total / 2;
  Mesh mesh;
  MeshBuilderAccess::assign(mesh, std::move(corners), std::move(faces), std::move(vertex_corner), std::move(positions),
                            num_edges);
  if (!in.texcoords.empty()) {
    std::vector<Vec2> t(n_total);
    for (uint32_t c = 0; c < n_real; ++c) t[c] = in.texcoords[corner_src[c]];
    MeshBuilderAccess::set_texcoords(mesh, std::move(t));
  }
  if (!in.normals.empty()) {
    std::vector<Vec3> t(n_total);
    for (uint32_t c = 0; c < n_real; ++c) t[c] = in.normals[corner_src[c]];
    MeshBuilderAccess::set_normals(mesh, std::move(t));
  }
  attach_materials(mesh, in, FT);
  if (!boundary_start.empty()) {
    std::vector<uint8_t> b(FT, 0);
    for (uint32_t f = uint32_t(F); f < FT; ++f) b[f] = 1;
    MeshBuilderAccess::set_boundary(mesh, std::move(b));
  }
  return mesh;
}

Mesh build_corner_mesh(CornerMeshInput in, bool check) {
#ifndef NDEBUG
  check = true;
#endif
  const size_t NV = in.positions.size();
  const size_t NC = in.corner_vertex.size();
  if (in.face_offsets.empty() || in.face_offsets.front() != 0 || in.face_offsets.back() != NC)
    throw BuildError("face offsets do not cover the corners");
  if (in.corner_mate.size() != NC) throw BuildError("corner mates do not match the corners");
  if (NC >= Mesh::kIndexMask) throw BuildError("too many corners");
  const uint32_t F = uint32_t(in.face_offsets.size() - 1);
  RecordArray<Mesh::CornerRecord> corners(NC);
  RecordArray<Mesh::FaceRecord> faces(F);
  size_t num_edges = 0;
  for (uint32_t f = 0; f < F; ++f) {
    const uint32_t b = in.face_offsets[f], e = in.face_offsets[f + 1];
    if (e <= b) throw BuildError("face " + std::to_string(f) + " has no corners", f);
    faces[f] = {b, e - b};
    for (uint32_t c = b; c < e; ++c) {
      const uint32_t v = in.corner_vertex[c];
      uint32_t m = in.corner_mate[c];
      if (!check) {
        if (m != kNone && m > c) {
          m |= Mesh::kPrimaryBit;
          ++num_edges;
        }
        corners[c] = {v, f, c + 1 == e ? b : c + 1, c == b ? e - 1 : c - 1, m};
        continue;
      }
      if (v >= NV)
        throw BuildError("corner " + std::to_string(c) + " uses vertex " + std::to_string(v) + ", out of range", f);
      if (m == kNone) {
        if (e - b != 1)
          throw BuildError("corner " + std::to_string(c) + " has no edge but its face is not a point-sphere", f);
      } else {
        if (m >= NC)
          throw BuildError(
              "corner " + std::to_string(c) + " is paired with corner " + std::to_string(m) + ", out of range", f);
        if (in.corner_mate[m] != c)
          throw BuildError("corners " + std::to_string(c) + " and " + std::to_string(m) + " are not paired both ways",
                           f);
        if (m == c) throw BuildError("corner " + std::to_string(c) + " is paired with itself", f);
        if (m > c) {
          m |= Mesh::kPrimaryBit;
          ++num_edges;
        }
      }
      corners[c] = {v, f, c + 1 == e ? b : c + 1, c == b ? e - 1 : c - 1, m};
    }
  }
  // Sides must face each other: c runs u->v, its mate v->u.
  for (uint32_t c = 0; check && c < NC; ++c) {
    if (corners[c].mate == kNone) continue;
    const uint32_t m = corners[c].mate & Mesh::kIndexMask;
    if (corners[m].vertex != corners[corners[c].next].vertex)
      throw BuildError("edge sides " + std::to_string(c) + " and " + std::to_string(m) +
                           " do not face each other (the surface would not be oriented)",
                       corners[c].face);
  }
  std::vector<uint32_t> vertex_corner(NV, kNone);
  for (uint32_t c = uint32_t(NC); c-- > 0;) vertex_corner[corners[c].vertex] = c;
  for (uint32_t v = 0; v < NV; ++v)
    if (vertex_corner[v] == kNone)
      throw BuildError("vertex " + std::to_string(v) + " at " + point_text(in.positions[v]) + " is used by no corner");
  // One corner cycle per vertex.
  if (check) {
    std::vector<uint8_t> visited(NC, 0), vertex_done(NV, 0);
    for (uint32_t c0 = 0; c0 < NC; ++c0) {
      if (visited[c0]) continue;
      const uint32_t v = corners[c0].vertex;
      if (vertex_done[v])
        throw BuildError("non-manifold vertex " + std::to_string(v) + " at " + point_text(in.positions[v]) +
                             ": its corners form more than one cycle",
                         corners[c0].face);
      vertex_done[v] = 1;
      if (corners[c0].mate == kNone) {
        visited[c0] = 1;
        continue;
      }
      uint32_t c = c0;
      do {
        visited[c] = 1;
        c = corners[corners[c].prev].mate & Mesh::kIndexMask;
      } while (c != c0);
    }
  }
  Mesh mesh;
  MeshBuilderAccess::assign(mesh, std::move(corners), std::move(faces), std::move(vertex_corner),
                            std::move(in.positions), num_edges);
  if (!in.texcoords.empty()) {
    if (in.texcoords.size() != NC) throw BuildError("texture coordinates do not match the corners");
    MeshBuilderAccess::set_texcoords(mesh, std::move(in.texcoords));
  }
  if (!in.normals.empty()) {
    if (in.normals.size() != NC) throw BuildError("normals do not match the corners");
    MeshBuilderAccess::set_normals(mesh, std::move(in.normals));
  }
  if (!in.face_materials.empty() || !in.material_names.empty()) {
    in.face_materials.resize(F, 0);
    MeshBuilderAccess::set_materials(mesh, std::move(in.face_materials), std::move(in.material_names));
  }
  if (!in.face_boundary.empty()) {
    in.face_boundary.resize(F, 0);
    MeshBuilderAccess::set_boundary(mesh, std::move(in.face_boundary));
  }
  if (in.parent_mesh) MeshBuilderAccess::inherit(mesh, *in.parent_mesh, in.face_parent);
  return mesh;
}

void inherit_face_attributes(Mesh& out, const Mesh& from, const std::vector<uint32_t>& face_parent) {
  MeshBuilderAccess::inherit(out, from, face_parent);
}

MeshArrays::MeshArrays(size_t vertices, size_t faces, size_t corners) : nv_(vertices), nf_(faces), nc_(corners) {
  if (corners >= kMaxCorners || faces >= kMaxCorners || vertices >= kMaxCorners)
    throw BuildError("too many corners, faces or vertices");
}

void MeshArrays::begin_corners() {
  corners_.resize(nc_);
  corner_slots_ = nc_;
}
void MeshArrays::begin_faces() {
  faces_.resize(nf_);
  face_slots_ = nf_;
}
void MeshArrays::begin_vertex_corners() {
  vertex_corner_.reserve(nv_);
  advise_huge_pages(vertex_corner_.data(), nv_ * sizeof(uint32_t));  // before resize() touches it
  vertex_corner_.resize(nv_);
  vertex_slots_ = nv_;
}

void MeshArrays::refuse_corner(uint32_t c, uint32_t vertex, uint32_t face, uint32_t next, uint32_t prev,
                               uint32_t mate) const {
  const std::string at = "corner " + std::to_string(c);
  if (c >= corner_slots_)
    throw BuildError(at + " is out of range (" + std::to_string(corner_slots_) + " corner records begun)");
  if (vertex >= nv_) throw BuildError(at + " is at vertex " + std::to_string(vertex) + ", out of range");
  if (face >= nf_) throw BuildError(at + " is in face " + std::to_string(face) + ", out of range");
  if (next >= nc_ || prev >= nc_) throw BuildError(at + " links to a corner out of range");
  if (mate == c) throw BuildError(at + " is paired with itself");
  throw BuildError(at + " is paired with corner " + std::to_string(mate) + ", out of range");
}

void MeshArrays::refuse_face(uint32_t f, uint32_t first, uint32_t size) const {
  const std::string at = "face " + std::to_string(f);
  if (f >= face_slots_)
    throw BuildError(at + " is out of range (" + std::to_string(face_slots_) + " face records begun)");
  if (first >= nc_) throw BuildError(at + " starts at corner " + std::to_string(first) + ", out of range", f);
  throw BuildError(at + " has " + std::to_string(size) + " corners", f);
}

void MeshArrays::refuse_vertex(uint32_t v, uint32_t c) const {
  if (v >= vertex_slots_)
    throw BuildError("vertex " + std::to_string(v) + " is out of range (" + std::to_string(vertex_slots_) +
                     " vertex records begun)");
  throw BuildError("vertex " + std::to_string(v) + " starts at corner " + std::to_string(c) + ", out of range");
}

Mesh adopt_mesh_arrays(MeshArrays&& a, bool check) {
#ifndef NDEBUG
  check = true;
#endif
  Mesh mesh;
  MeshBuilderAccess::adopt(mesh, std::move(a));
  if (check) {
    const ValidationReport r = validate(mesh);
    if (!r.ok()) throw BuildError(r.problems.front());
  }
  return mesh;
}

}  // namespace topmod
