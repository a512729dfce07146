#include "highgenus/multi_face_handle.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "dlfl/builder.h"
#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "highgenus/closest_edge.h"
#include "highgenus/detail.h"
#include "highgenus/handles.h"
#include "ops/conical.h"
#include "ops/elementary.h"

namespace topmod {

namespace {

constexpr const char* kTool = "multi-face-handle";
constexpr double kNormalTolerance = 1e-5;  // "normals within 1e-5" (5.11)

[[noreturn]] void refuse(const std::string& why) { throw InvalidInput(std::string(kTool) + ": " + why); }

// Checks the selection and returns every face's normal.
std::vector<Vec3> check_selection(const Mesh& m, const std::vector<FaceId>& faces) {
  if (faces.size() < 3) refuse("select at least 3 faces (got " + std::to_string(faces.size()) + ")");
  std::set<uint32_t> seen;
  std::vector<Vec3> normals;
  for (FaceId f : faces) {
    highgenus_detail::check_face(kTool, m, f);
    if (!seen.insert(f.idx).second) refuse("face " + std::to_string(rank_of(m, f)) + " is listed twice");
    const Vec3 n = face_normal(m, f);
    if (length(n) < 0.5) refuse("face " + std::to_string(rank_of(m, f)) + " is degenerate (it has no normal)");
    normals.push_back(n);
  }
  return normals;
}

// Drops points within squared distance 1e-4 of a point kept before (grid of cells 0.01 wide,
// so only the neighbouring cells need a look).
std::vector<Vec3> drop_duplicates(const std::vector<Vec3>& pts) {
  constexpr double cell = 0.01, tol2 = 1e-4;
  auto key = [](long x, long y, long z) {
    return (uint64_t(x) * 73856093u) ^ (uint64_t(y) * 19349663u) ^ (uint64_t(z) * 83492791u);
  };
  std::unordered_multimap<uint64_t, uint32_t> grid;
  std::vector<Vec3> out;
  for (const Vec3& p : pts) {
    const long cx = long(std::floor(p.x / cell)), cy = long(std::floor(p.y / cell)), cz = long(std::floor(p.z / cell));
    bool dup = false;
    for (long dx = -1; dx <= 1 && !dup; ++dx)
      for (long dy = -1; dy <= 1 && !dup; ++dy)
        for (long dz = -1; dz <= 1 && !dup; ++dz) {
          auto [b, e] = grid.equal_range(key(cx + dx, cy + dy, cz + dz));
          for (auto it = b; it != e; ++it) {
            const Vec3 d = out[it->second] - p;
            if (dot(d, d) < tol2) {
              dup = true;
              break;
            }
          }
        }
    if (dup) continue;
    grid.emplace(key(cx, cy, cz), uint32_t(out.size()));
    out.push_back(p);
  }
  return out;
}

struct HullPoints {
  std::vector<Vec3> points;        // after duplicates were dropped and the scaling
  std::vector<Vec3> face_centres;  // per selected face: the mean of its moved, scaled points
};

HullPoints hull_points(const Mesh& m, const std::vector<FaceId>& faces, const std::vector<Vec3>& normals,
                       const MultiFaceHandleParams& p) {
  std::vector<Vec3> raw;
  std::vector<Vec3> centres;
  for (size_t i = 0; i < faces.size(); ++i) {
    const double d = p.use_max_offsets ? max_offset(m, faces, i, p.extrude_distance) : p.extrude_distance;
    Vec3 c;
    for (VertexId v : face_vertices(m, faces[i])) {
      raw.push_back(m.position(v) + normals[i] * d);
      c += raw.back();
    }
    centres.push_back(c / double(m.degree(faces[i])));
  }
  HullPoints h;
  h.points = drop_duplicates(raw);
  Vec3 mean;
  for (const Vec3& q : h.points) mean += q;
  mean /= double(h.points.size());
  const double s = std::fabs(p.scale);
  for (Vec3& q : h.points) q = mean + (q - mean) * s;
  for (Vec3& c : centres) c = mean + (c - mean) * s;
  h.face_centres = std::move(centres);
  return h;
}

// The hull as polygons: triangles with the coplanar ones merged (edges between faces whose
// normals differ by less than 1e-5 deleted), turned inside out when `reverse`.
Mesh hull_polygons(const std::vector<Vec3>& pts, bool& reverse_out, const Vec3& first_centroid,
                   const Vec3& first_normal) {
  std::vector<std::array<uint32_t, 3>> tris;
  try {
    tris = convex_hull_triangles(pts);
  } catch (const InvalidInput& e) {
    refuse(std::string("the moved points of the faces span no solid hull (") + e.what() + ")");
  }
  PolygonMeshInput in;
  in.positions = pts;
  for (const auto& t : tris) in.add_face({t[0], t[1], t[2]});
  Mesh hull = build_polygon_mesh(in);
  std::vector<Vec3> tri_normal(hull.face_capacity());
  for (FaceId f : hull.faces()) tri_normal[f.idx] = face_normal(hull, f);
  std::vector<EdgeId> flat;
  for (EdgeId e : hull.edges()) {
    const FaceId a = hull.face(hull.side(e, 0)), b = hull.face(hull.side(e, 1));
    if (length(tri_normal[a.idx] - tri_normal[b.idx]) < kNormalTolerance) flat.push_back(e);
  }
  for (EdgeId e : flat)
    if (hull.face(hull.side(e, 0)) != hull.face(hull.side(e, 1))) hull.delete_edge(e, true);
  // A vertex inside a merged region (possible only for nearly coplanar points) leaves a
  // dangling edge: remove those.
  for (bool again = true; again;) {
    again = false;
    for (EdgeId e : hull.edges()) {
      if (hull.face(hull.side(e, 0)) != hull.face(hull.side(e, 1))) continue;
      if (hull.valence(hull.edge_vertex(e, 0)) == 1 || hull.valence(hull.edge_vertex(e, 1)) == 1) {
        hull.delete_edge(e, true);
        again = true;
      }
    }
  }
  // Faces point toward the selected faces: outward when the first face looks at the hull's
  // centre, inward otherwise.
  Vec3 centre;
  for (VertexId v : hull.vertices()) centre += hull.position(v);
  centre /= double(hull.num_vertices());
  const bool reverse = dot(first_normal, centre - first_centroid) < 0;
  reverse_out = reverse;
  PolygonMeshInput poly;
  std::vector<uint32_t> index(hull.vertex_capacity(), Mesh::kNone);
  for (VertexId v : hull.vertices()) {
    index[v.idx] = uint32_t(poly.positions.size());
    poly.positions.push_back(hull.position(v));
  }
  for (FaceId f : hull.faces()) {
    std::vector<uint32_t> vs;
    for (VertexId v : face_vertices(hull, f)) vs.push_back(index[v.idx]);
    if (reverse) std::reverse(vs.begin(), vs.end());
    poly.add_face(vs.begin(), vs.end());
  }
  return build_polygon_mesh(poly);
}

// Adds a copy of `piece` (connected, no multi-edges) to m using only create_vertex and
// insert_edge: a point-sphere per vertex, a spanning tree of edges (each merging a
// point-sphere into the growing face), then the remaining edges (each splitting a face).
// Every edge goes into the corner that reproduces piece's rotation at both of its ends, so the
// faces that come out are piece's faces. Returns, per face slot of piece, its face in m.
//
//    .  .  .        .--.--.        .--.--.
//    .  .  .   ->   |  |  |   ->   |__|__|     point-spheres, tree, closing edges
//    .  .  .        |  |  |        |__|__|
std::vector<FaceId> add_by_core_operators(Mesh& m, const Mesh& piece) {
  std::vector<VertexId> vmap(piece.vertex_capacity());
  std::unordered_map<uint32_t, uint32_t> back;  // vertex of m -> vertex of piece
  // Rotation at each piece vertex: its neighbours in next_around_vertex order.
  std::vector<std::vector<uint32_t>> rot(piece.vertex_capacity());
  for (VertexId v : piece.vertices()) {
    vmap[v.idx] = m.create_vertex(piece.position(v)).vertex;
    back[vmap[v.idx].idx] = v.idx;
    for (CornerId c : piece.vertex_corners(v)) rot[v.idx].push_back(piece.vertex(piece.next(c)).idx);
  }
  auto position_in = [&](uint32_t u, uint32_t w) {
    const auto& r = rot[u];
    return size_t(std::find(r.begin(), r.end(), w) - r.begin());
  };
  // The corner at u's image whose angle holds the direction to w: the one whose outgoing
  // edge is the nearest present neighbour before w in u's rotation.
  auto sector = [&](uint32_t u, uint32_t w) {
    const VertexId mu = vmap[u];
    if (m.is_point_sphere(mu)) return m.corner(mu);
    const size_t d = rot[u].size(), iw = position_in(u, w);
    CornerId best;
    size_t best_off = d + 1;
    for (CornerId c : m.vertex_corners(mu)) {
      const size_t ix = position_in(u, back.at(m.vertex(m.next(c)).idx));
      const size_t off = (iw + d - ix) % d;
      if (off != 0 && off < best_off) best_off = off, best = c;
    }
    return best;
  };
  std::vector<uint8_t> done(piece.edge_capacity(), 0), seen(piece.vertex_capacity(), 0);
  std::vector<uint32_t> queue;
  const VertexId root = *piece.vertices().begin();
  seen[root.idx] = 1;
  queue.push_back(root.idx);
  for (size_t qi = 0; qi < queue.size(); ++qi) {
    const uint32_t u = queue[qi];
    for (CornerId c : piece.vertex_corners(VertexId(u))) {
      const uint32_t w = piece.vertex(piece.next(c)).idx;
      if (seen[w]) continue;
      seen[w] = 1;
      queue.push_back(w);
      m.insert_edge(sector(u, w), m.corner(vmap[w]));
      done[piece.edge(c).idx] = 1;
    }
  }
  for (EdgeId e : piece.edges()) {
    if (done[e.idx]) continue;
    const uint32_t u = piece.edge_vertex(e, 0).idx, w = piece.edge_vertex(e, 1).idx;
    const CornerId cu = sector(u, w), cw = sector(w, u);
    if (m.face(cu) != m.face(cw)) throw std::logic_error("multi-face-handle: hull rotation system is inconsistent");
    m.insert_edge(cu, cw);
  }
  std::vector<FaceId> fmap(piece.face_capacity());
  for (FaceId f : piece.faces()) {
    const CornerId c = piece.first_corner(f);
    const VertexId a = vmap[piece.vertex(c).idx], b = vmap[piece.vertex(piece.next(c)).idx];
    for (CornerId x : m.vertex_corners(a))
      if (m.vertex(m.next(x)) == b) fmap[f.idx] = m.face(x);
  }
  return fmap;
}

// Restores the mesh when anything below throws.
template <class F>
auto transaction(Mesh& m, F&& body) {
  Mesh backup = m;
  try {
    return body();
  } catch (...) {
    m = std::move(backup);
    throw;
  }
}

MultiFaceHandleResult convex_hull_method(Mesh& m, const std::vector<FaceId>& faces, const std::vector<Vec3>& normals,
                                         const MultiFaceHandleParams& p) {
  const HullPoints hp = hull_points(m, faces, normals, p);
  bool reversed = false;
  const Mesh hull = hull_polygons(hp.points, reversed, centroid(m, faces[0]), normals[0]);
  // Pair every selected face with the unused hull face exactly opposite it, the nearest one
  // when there are several.
  std::vector<FaceId> hull_faces;
  std::vector<Vec3> hull_normal, hull_centre;
  for (FaceId h : hull.faces()) {
    hull_faces.push_back(h);
    hull_normal.push_back(face_normal(hull, h));
    hull_centre.push_back(centroid(hull, h));
  }
  std::vector<int> partner(faces.size(), -1);
  std::vector<uint8_t> used(hull_faces.size(), 0);
  MultiFaceHandleResult r;
  for (size_t i = 0; i < faces.size(); ++i) {
    double best = 1e300;
    for (size_t j = 0; j < hull_faces.size(); ++j) {
      if (used[j] || length(hull_normal[j] + normals[i]) >= kNormalTolerance) continue;
      const double d = distance(hull_centre[j], hp.face_centres[i]);
      if (d < best) best = d, partner[i] = int(j);
    }
    if (partner[i] >= 0)
      used[size_t(partner[i])] = 1;
    else
      r.unpaired.push_back(faces[i]);
  }
  if (r.unpaired.size() == faces.size())
    refuse(
        "no hull face lies opposite any selected face (the faces' planes do not bound the hull of their moved points)");
  return transaction(m, [&] {
    const std::vector<FaceId> fmap = add_by_core_operators(m, hull);
    for (size_t j = 0; j < hull_faces.size(); ++j)
      if (!used[j]) r.hull_faces.push_back(fmap[hull_faces[j].idx]);
    for (size_t i = 0; i < faces.size(); ++i) {
      if (partner[i] < 0) continue;
      auto [a, b] = closest_corners(m, faces[i], fmap[hull_faces[size_t(partner[i])].idx]);
      BridgeResult br = bridge(m, a, b);
      r.faces.insert(r.faces.end(), br.faces.begin(), br.faces.end());
      ++r.connections;
    }
    return r;
  });
}

MultiFaceHandleResult closest_edge_method(Mesh& m, const std::vector<FaceId>& faces, const OperatorContext& ctx) {
  const std::vector<EdgePair> pairs = closest_edge_pairs(m, faces, ctx);
  if (pairs.empty()) refuse("no two edges of different selected faces span a near-planar quad that could join them");
  return transaction(m, [&] { return join_edge_pairs(m, pairs, ctx); });
}

}  // namespace

double max_offset(const Mesh& m, const std::vector<FaceId>& faces, size_t i, double fallback) {
  const FaceId f = faces[i];
  const Vec3 n = face_normal(m, f);
  double best = 1e300;
  for (size_t j = 0; j < faces.size(); ++j) {
    if (j == i) continue;
    const Vec3 nj = face_normal(m, faces[j]);
    for (CornerId c : m.face_corners(faces[j])) {
      const Vec3 q0 = m.position(m.vertex(c)), q1 = m.position(m.vertex(m.next(c)));
      const Vec3 wall = unit(cross(q1 - q0, nj));  // the plane through the edge containing nj
      const double speed = dot(wall, n);
      if (length(wall) == 0 || std::fabs(speed) < 1e-12) continue;
      for (VertexId v : face_vertices(m, f)) {
        const double t = dot(wall, q0 - m.position(v)) / speed;
        if (t > 1e-9 && t < best) best = t;
      }
    }
  }
  return best < 1e300 ? best : fallback;
}

std::vector<Vec3> multi_face_hull_points(const Mesh& m, const std::vector<FaceId>& faces,
                                         const MultiFaceHandleParams& p) {
  multi_face_handle_params().check(kTool, p);
  const std::vector<Vec3> normals = check_selection(m, faces);
  return hull_points(m, faces, normals, p).points;
}

MultiFaceHandleResult multi_face_handle(Mesh& m, const std::vector<FaceId>& faces, const MultiFaceHandleParams& p,
                                        const OperatorContext& ctx) {
  multi_face_handle_params().check(kTool, p);
  const std::vector<Vec3> normals = check_selection(m, faces);
  if (p.method == MultiFaceHandleMethod::ClosestEdge) return closest_edge_method(m, faces, ctx);
  return convex_hull_method(m, faces, normals, p);
}

const ParamSet<MultiFaceHandleParams>& multi_face_handle_params() {
  using P = MultiFaceHandleParams;
  static const auto set =
      ParamSet<P>()
          .add(&P::method,
               choice("method", {},
                      "convex-hull: bridge every face to a hull of their points; closest-edge: join nearest "
                      "facing edges"),
               {{"convex-hull", MultiFaceHandleMethod::ConvexHull},
                {"closest-edge", MultiFaceHandleMethod::ClosestEdge}})
          .add(&P::scale, number("scale", 0, 5, "convex-hull: scale of the hull points about their mean"))
          .add(&P::extrude_distance,
               number("extrude-distance", -2, 2, "convex-hull: how far each face's points move along its normal"))
          .add(&P::use_max_offsets,
               flag("use-max-offsets", "convex-hull: move each face as far as it can go without crossing the others"));
  return set;
}

}  // namespace topmod
