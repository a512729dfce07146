#include "io/polygon_source.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "io/export.h"
#include "io/text_scan.h"

namespace topmod::io_detail {
namespace {

constexpr uint32_t kNone = Mesh::kNone;

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull ^ uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full ^
                 uint64_t(k.z) * 0x165667B19E3779F9ull;
    return size_t(h ^ (h >> 31));
  }
};

int64_t cell_of(double v, double epsilon) {
  // Far-away points share the clamped cells; the distance test keeps that correct.
  const double q = std::floor(v / epsilon);
  if (!(q > -4e18)) return int64_t(-4e18);
  if (!(q < 4e18)) return int64_t(4e18);
  return int64_t(q);
}

// When a polygon list fails to build, whether the cause may be a pairing the list
// cannot express: an edge used an even number (four or more) of times, which a mesh
// with a multi-edge gives, or a face running along one edge twice in the same
// direction. Only looked at on the error path.
bool pairing_is_ambiguous(const PolygonMeshInput& in) {
  struct Use {
    uint64_t key;
    uint32_t face;
    bool forward;
  };
  std::vector<Use> uses;
  uses.reserve(in.face_vertices.size());
  for (uint32_t f = 0; f + 1 < in.face_offsets.size(); ++f) {
    const uint32_t b = in.face_offsets[f], e = in.face_offsets[f + 1];
    for (uint32_t c = b; c < e; ++c) {
      uint64_t u = in.face_vertices[c], v = in.face_vertices[c + 1 == e ? b : c + 1];
      const bool forward = u < v;
      if (!forward) std::swap(u, v);
      uses.push_back({(u << 32) | v, f, forward});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const Use& a, const Use& b) {
    return a.key != b.key ? a.key < b.key : (a.face != b.face ? a.face < b.face : a.forward < b.forward);
  });
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i >= 4 && (j - i) % 2 == 0) return true;
    for (size_t k = i + 1; k < j; ++k)
      if (uses[k].face == uses[k - 1].face && uses[k].forward == uses[k - 1].forward) return true;
    i = j;
  }
  return false;
}

// Merges every position into the first earlier one closer than epsilon (see weld_vertices).
void weld_near(const std::vector<Vec3>& positions, double epsilon, std::vector<uint32_t>& map,
               std::vector<Vec3>& kept) {
  const size_t n = positions.size();
  std::vector<uint32_t> next_in_cell;  // per kept vertex: the next kept vertex in its cell
  next_in_cell.reserve(n);
  std::unordered_map<CellKey, uint32_t, CellHash> head;
  head.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& p = positions[i];
    const CellKey c{cell_of(p.x, epsilon), cell_of(p.y, epsilon), cell_of(p.z, epsilon)};
    // A point closer than epsilon lies in this cell or one of its 26 neighbours.
    uint32_t found = kNone;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = head.find(CellKey{c.x + dx, c.y + dy, c.z + dz});
          if (it == head.end()) continue;
          for (uint32_t r = it->second; r != kNone; r = next_in_cell[r])
            if (r < found && distance(p, kept[r]) < epsilon) found = r;
        }
    if (found != kNone) {
      map[i] = found;
      continue;
    }
    const uint32_t r = uint32_t(kept.size());
    kept.push_back(p);
    auto [it, inserted] = head.try_emplace(c, r);
    next_in_cell.push_back(inserted ? kNone : it->second);
    it->second = r;
    map[i] = r;
  }
}

struct ExactKey {
  uint64_t x, y, z;
  bool operator==(const ExactKey&) const = default;
};
struct ExactHash {
  size_t operator()(const ExactKey& k) const {
    const uint64_t h = k.x * 0x9E3779B97F4A7C15ull ^ (k.y + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^
                       (k.z + 0x85157AF5ull) * 0x165667B19E3779F9ull;
    return size_t(h ^ (h >> 29));
  }
};

// After a weld: every welded vertex (one that took two or more input vertices) whose
// corners form several fans becomes one vertex per fan, so that a weld never pinches
// two sheets of surface into one non-manifold vertex. Corners are joined across each
// edge that exactly two sides use; an edge that more sides use and that touches a
// welded vertex joins nothing, since the weld may have laid two edges onto one.
// Returns the number of vertices added.
size_t split_pinched(PolygonMeshInput& in, const std::vector<uint32_t>& members) {
  const uint32_t nc = uint32_t(in.face_vertices.size());
  const std::vector<uint32_t>& fv = in.face_vertices;
  std::vector<uint32_t> next(nc);
  for (size_t f = 0; f < in.num_faces(); ++f)
    for (uint32_t c = in.face_offsets[f], e = in.face_offsets[f + 1]; c < e; ++c)
      next[c] = c + 1 == e ? in.face_offsets[f] : c + 1;
  std::vector<uint32_t> parent(nc);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  auto unite = [&](uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  struct Side {
    uint64_t key;
    uint32_t corner;
  };
  std::vector<Side> sides(nc);
  for (uint32_t c = 0; c < nc; ++c) {
    uint64_t a = fv[c], b = fv[next[c]];
    if (a > b) std::swap(a, b);
    sides[c] = {(a << 32) | b, c};
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.corner < y.corner; });
  for (uint32_t i = 0; i < nc;) {
    uint32_t j = i;
    while (j < nc && sides[j].key == sides[i].key) ++j;
    if (j - i == 2) {
      // Each side's corner at either end of the edge.
      const uint32_t s = sides[i].corner, t = sides[i + 1].corner;
      const uint32_t p = uint32_t(sides[i].key >> 32);
      const uint32_t sp = fv[s] == p ? s : next[s], sq = fv[s] == p ? next[s] : s;
      const uint32_t tp = fv[t] == p ? t : next[t], tq = fv[t] == p ? next[t] : t;
      unite(sp, tp);
      unite(sq, tq);
    }
    i = j;
  }
  // A welded vertex keeps the fan of its first corner; every other fan gets a new vertex.
  const size_t nv = in.positions.size();
  std::vector<uint32_t> first_fan(nv, kNone);
  std::vector<uint32_t> vertex_of_fan(nc, kNone);  // by the fan's root corner
  size_t added = 0;
  for (uint32_t c = 0; c < nc; ++c) {
    const uint32_t v = fv[c];
    if (members[v] < 2) continue;
    const uint32_t r = find(c);
    if (first_fan[v] == kNone) first_fan[v] = r;
    if (r == first_fan[v]) continue;
    if (vertex_of_fan[r] == kNone) {
      vertex_of_fan[r] = uint32_t(in.positions.size());
      in.positions.push_back(in.positions[v]);
      ++added;
    }
    in.face_vertices[c] = vertex_of_fan[r];
  }
  return added;
}
}  // namespace

size_t weld_vertices(PolygonSource& src, double epsilon, size_t* dropped_faces) {
  PolygonMeshInput& in = src.input;
  const size_t n = in.positions.size();
  std::vector<uint32_t> map(n);
  std::vector<Vec3> kept;
  kept.reserve(n);
  std::vector<uint32_t> members;  // per kept vertex: how many input vertices it took
  members.reserve(n);
  if (epsilon == 0) {
    // Equal positions, bit for bit (-0 equal to 0).
    std::unordered_map<ExactKey, uint32_t, ExactHash> ids;
    ids.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec3& p = in.positions[i];
      auto bits = [](double v) { return std::bit_cast<uint64_t>(v == 0 ? 0.0 : v); };
      auto [it, fresh] = ids.emplace(ExactKey{bits(p.x), bits(p.y), bits(p.z)}, uint32_t(kept.size()));
      if (fresh) {
        kept.push_back(p);
        members.push_back(0);
      }
      map[i] = it->second;
      ++members[it->second];
    }
  } else {
    weld_near(in.positions, epsilon, map, kept);
    members.assign(kept.size(), 0);
    for (uint32_t r : map) ++members[r];
  }
  in.positions = std::move(kept);

  // Rewrite the faces; welding can make neighbouring corners equal.
  const bool tex = !in.texcoords.empty(), nrm = !in.normals.empty(), mat = !in.face_materials.empty();
  std::vector<uint32_t> offsets{0}, verts;
  std::vector<Vec2> texcoords;
  std::vector<Vec3> normals;
  std::vector<uint32_t> materials, groups, smoothing;
  std::vector<uint64_t> lines;
  verts.reserve(in.face_vertices.size());
  size_t dropped = 0;
  for (size_t f = 0; f < in.num_faces(); ++f) {
    const size_t start = verts.size();
    for (uint32_t c = in.face_offsets[f]; c < in.face_offsets[f + 1]; ++c) {
      const uint32_t v = map[in.face_vertices[c]];
      if (verts.size() > start && verts.back() == v) continue;
      verts.push_back(v);
      if (tex) texcoords.push_back(in.texcoords[c]);
      if (nrm) normals.push_back(in.normals[c]);
    }
    while (verts.size() > start + 1 && verts.back() == verts[start]) {
      verts.pop_back();
      if (tex) texcoords.pop_back();
      if (nrm) normals.pop_back();
    }
    if (verts.size() - start < 3) {
      verts.resize(start);
      if (tex) texcoords.resize(start);
      if (nrm) normals.resize(start);
      ++dropped;
      continue;
    }
    offsets.push_back(uint32_t(verts.size()));
    if (mat) materials.push_back(in.face_materials[f]);
    if (!src.face_groups.empty()) groups.push_back(src.face_groups[f]);
    if (!src.face_smoothing.empty()) smoothing.push_back(src.face_smoothing[f]);
    lines.push_back(src.face_line[f]);
  }
  in.face_offsets = std::move(offsets);
  in.face_vertices = std::move(verts);
  in.texcoords = std::move(texcoords);
  in.normals = std::move(normals);
  in.face_materials = std::move(materials);
  src.face_line = std::move(lines);
  if (!src.face_groups.empty()) src.face_groups = std::move(groups);
  if (!src.face_smoothing.empty()) src.face_smoothing = std::move(smoothing);
  if (dropped_faces) *dropped_faces = dropped;
  split_pinched(in, members);
  return n - in.positions.size();
}

ReadResult build_from_polygons(PolygonSource&& src, const std::string& name, const ReadOptions& options) {
  ReadResult r;
  r.warnings = std::move(src.warnings);
  r.mtllib = std::move(src.mtllib);
  if (!(options.weld_epsilon >= 0) || !std::isfinite(options.weld_epsilon))
    throw InvalidInput("weld epsilon must be a finite number >= 0 (got " + std::to_string(options.weld_epsilon) + ")");
  if (src.input.num_faces() == 0) {
    const size_t nv = src.input.positions.size();
    fail(name, 0,
         nv == 0
             ? std::string("the file holds no faces and no vertices: there is no mesh to read")
             : "the file holds no faces (only " + std::to_string(nv) + " vertices): a mesh needs at least one face");
  }
  if (options.weld_epsilon > 0) {
    r.welded_vertices = weld_vertices(src, options.weld_epsilon, &r.dropped_faces);
    if (r.welded_vertices) {
      char eps[32];
      *format_double(eps, options.weld_epsilon) = 0;
      r.warnings.push_back(located(
          name, 0, "welded " + std::to_string(r.welded_vertices) + " vertices into earlier ones closer than " + eps));
    }
    if (r.dropped_faces)
      r.warnings.push_back(located(
          name, 0,
          "dropped " + std::to_string(r.dropped_faces) + " faces that welding left with fewer than three corners"));
    if (src.input.num_faces() == 0) fail(name, 0, "welding left no face with three or more corners");
  }
  BuildOptions bo;
  bo.reorient = options.reorient;
  bo.close_boundaries = options.close_boundaries;
  bo.drop_unused_vertices = true;
  bo.vertex_number_base = src.vertex_number_base;
  if (src.file_up == UpAxis::z) bo.shown_position = [](const Vec3& p) { return to_file_axes(p, UpAxis::z); };
  BuildReport rep;
  try {
    r.mesh = build_polygon_mesh(src.input, bo, &rep);
  } catch (const BuildError& e) {
    const uint64_t line = e.face >= 0 && size_t(e.face) < src.face_line.size() ? src.face_line[size_t(e.face)] : 0;
    std::string what = e.what();
    if (what.find(".dlfl") == std::string::npos && pairing_is_ambiguous(src.input))
      what +=
          "; if the file means a multi-edge (two edges between the same vertices) or a face running along one "
          "edge twice, a polygon list cannot say which sides pair: only the .dlfl format keeps such meshes";
    fail(name, line, what);
  }
  // The builder keeps the faces in input order (boundary faces come after them).
  if (!src.face_groups.empty()) {
    for (size_t g = 1; g < src.group_names.size(); ++g) r.mesh.add_face_group(src.group_names[g]);
    for (uint32_t f = 0; f < src.face_groups.size(); ++f) r.mesh.set_face_group(FaceId(f), src.face_groups[f]);
  }
  for (uint32_t f = 0; f < src.face_smoothing.size(); ++f) r.mesh.set_smoothing_group(FaceId(f), src.face_smoothing[f]);
  r.dropped_vertices = rep.dropped_vertices;
  r.reoriented_faces = rep.reoriented_faces;
  r.boundary_faces = rep.boundary_faces;
  if (rep.dropped_vertices)
    r.warnings.push_back(
        located(name, 0, "dropped " + std::to_string(rep.dropped_vertices) + " vertices that no face uses"));
  if (rep.reoriented_faces)
    r.warnings.push_back(located(name, 0,
                                 "turned " + std::to_string(rep.reoriented_faces) +
                                     " faces round to agree with the first face (they were wound inconsistently)"));
  if (rep.boundary_faces)
    r.warnings.push_back(
        located(name, 0,
                "the mesh is open: closed " + std::to_string(rep.boundary_faces) +
                    " boundary loops with boundary faces (holes: kept by every operator, left out by every writer)"));
  return r;
}

}  // namespace topmod::io_detail
