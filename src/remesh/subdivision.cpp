#include "remesh/subdivision.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "remesh/dense_mesh.h"
#include "remesh/holes.h"
#include "remesh/remesh_common.h"
#include "remesh/step_progress.h"
#include "remesh/step_threads.h"

namespace topmod {

namespace {

// A vertex rule p' = self(d) p + neighbours(d) (sum of the d neighbours), its two weights
// tabled for the common valences (the same expression either way, so the same bits).
struct VertexWeights {
  double self, neighbours;
};
// Loop 1987: beta = (5/8 - (3/8 + cos(2 pi/d)/4)^2)/d; self 1 - d beta, neighbours beta.
VertexWeights loop_weights(uint32_t d) {
  const double dv = d;
  const double c = 3.0 / 8.0 + std::cos(2 * std::numbers::pi / dv) / 4.0;
  const double beta = (5.0 / 8.0 - c * c) / dv;
  return {1 - dv * beta, beta};
}
// Kobbelt 2000: a = (4 - 2 cos(2 pi/d))/9; self 1 - a, neighbours a/d.
VertexWeights sqrt3_weights(uint32_t d) {
  const double a = (4 - 2 * std::cos(2 * std::numbers::pi / d)) / 9;
  return {1 - a, a / d};
}
template <VertexWeights (*Rule)(uint32_t)>
struct ValenceTable {
  VertexWeights t[33];
  ValenceTable() {
    for (uint32_t d = 1; d < 33; ++d) t[d] = Rule(d);
    t[0] = {1, 0};  // no neighbours (never seen on a closed surface)
  }
  VertexWeights operator()(uint32_t d) const { return d < 33 ? t[d] : Rule(d); }
};
template <VertexWeights (*Rule)(uint32_t)>
const ValenceTable<Rule>& valence_table() {
  static const ValenceTable<Rule> table;
  return table;
}

// Per-face texture centroids of the input (only when textured).
std::vector<Vec2> texcoord_centroids(const RecordView& in) {
  std::vector<Vec2> c;
  if (!in.tex) return c;
  c.reserve(in.F);
  for (uint32_t f = 0; f < in.F; ++f) {
    Vec2 s;
    uint32_t k = in.fr[f].first;
    for (uint32_t i = 0; i < in.fr[f].size; ++i, k = in.cr[k].next) s += in.tex[k];
    c.push_back(s / double(in.fr[f].size));
  }
  return c;
}

// The cubic B-spline boundary rules of Catmull-Clark and Loop on an open mesh (as OpenMesh,
// CGAL and Blender's Subdivision Surface with boundary smooth "All"): along a hole, whose
// rim is the boundary face's corners, an edge point is the edge's midpoint and a vertex
// moves to (a + 6 v + b)/8 with a, b its neighbours on the rim:
//
//        a ----- m1 ----- v ----- m2 ----- b        (the rim; the hole above it)
//     m1 = (a + v)/2,  m2 = (v + b)/2,  v' = (a + 6 v + b)/8
//
// A vertex on the rims of two holes (or twice on one) has no one pair of neighbours: it
// stays where it is. Interior points keep their rules (they touch no boundary face).
// p: output positions, the old vertices first, edge point of edge e at edge_base + e.
template <class EdgeNumbers>
void apply_boundary_rules(const RecordView& in, const EdgeNumbers& eid, Vec3* p, uint32_t edge_base) {
  const Mesh& m = *in.mesh;
  if (!m.has_boundary_marks()) return;
  const Mesh::CornerRecord* cr = in.cr;
  std::vector<uint8_t> rim_corners(in.V, 0);
  for (uint32_t k = 0; k < in.N; ++k)
    if (m.is_boundary(FaceId(cr[k].face)) && rim_corners[cr[k].vertex] < 2) ++rim_corners[cr[k].vertex];
  for (uint32_t k = 0; k < in.N; ++k) {
    if (!m.is_boundary(FaceId(cr[k].face))) continue;
    const Vec3& v = in.pos[cr[k].vertex];
    p[edge_base + eid[k]] = (v + in.pos[cr[cr[k].next].vertex]) * 0.5;
    p[cr[k].vertex] = rim_corners[cr[k].vertex] == 1
                          ? (in.pos[cr[cr[k].prev].vertex] + v * 6.0 + in.pos[cr[cr[k].next].vertex]) * 0.125
                          : v;
  }
}

// One output face per input corner: each comes from the corner's face.
std::vector<uint32_t> corner_face_parents(const RecordView& in) {
  std::vector<uint32_t> parent(in.N);
  for (uint32_t k = 0; k < in.N; ++k) parent[k] = in.cr[k].face;
  return parent;
}

// ---- quad split (linear vertex insertion, Catmull-Clark) -------------------------------
// Output vertices: [0,V) old, V+e edge points, V+E+f face points. Output face k (one per
// input corner k, at v = vertex(k) in face f) is the quad with corners
//   4k+0: v            side v -> m(e(k))            mate: 4*nx(mate(k)) + 3
//   4k+1: m(e(k))      side m(e(k)) -> c_f          mate: 4*nx(k) + 2
//   4k+2: c_f          side c_f -> m(e(pv k))       mate: 4*pv(k) + 1
//   4k+3: m(e(pv k))   side m(e(pv k)) -> v         mate: 4*mate(pv k) + 0
// (the side 4k+3 runs along the edge entering k; across it lies the quad of the corner
// mate(pv k), at v in the other face, whose side 4x+0 runs v -> m(e(pv k))).
// Face points C(f) (vertex averages) written to p[base + f].
void face_points(const RecordView& in, Vec3* p, uint32_t base) {
  split_range(in.F, [&](uint32_t f0, uint32_t f1) {
    for (uint32_t f = f0; f < f1; ++f) {
      Vec3 s;
      uint32_t k = in.fr[f].first;
      for (uint32_t i = 0; i < in.fr[f].size; ++i, k = in.cr[k].next) s += in.pos[in.cr[k].vertex];
      p[base + f] = s / double(in.fr[f].size);
    }
  });
}

Mesh quad_split(const Mesh& mesh, bool smooth, const char* name) {
  Mesh storage;
  const RecordView in = record_view(mesh, storage, name);
  require_output_size(name, 4 * size_t(in.N));
  const uint32_t V = in.V, E = in.E, N = in.N, F = in.F, eb = V, fb = V + E;
  const Mesh::CornerRecord* cr = in.cr;
  MeshArrays out(size_t(V) + E + F, N, 4 * size_t(N));
  // With a second thread, the corner and face records (140 MB for 393k quads) are mapped
  // there while this one makes the points. On one thread they are allocated where they are
  // first written, so that a step repeated in one process gets the memory the last one freed.
  const bool ahead = step_threads() > 1;
  if (ahead) {
    out.begin_corners();
    out.begin_faces();
  }
  PrefaultAhead prefault({{out.corner_bytes(), out.corner_bytes_size()}, {out.face_bytes(), out.face_bytes_size()}});
  // Positions: face points first (the other points use them).
  std::vector<Vec3>& pos = out.positions;
  reserve_output(pos, size_t(V) + E + F);
  pos.resize(size_t(V) + E + F);
  Vec3* p = pos.data();
  face_points(in, p, fb);
  out.begin_vertex_corners();
  for (uint32_t v = 0; v < V; ++v) out.set_vertex_corner(v, 4 * in.vc[v]);
  for (uint32_t f = 0; f < F; ++f) out.set_vertex_corner(fb + f, 4 * in.fr[f].first + 2);
  // One pass over the corners: edge numbers, edge points (the midpoint, or
  // (P1 + P2 + C(f1) + C(f2)) / 4), and for the vertex points, with Qs = sum of the face
  // points and Ns = sum of the neighbours over the d corners at v: Q = Qs/d,
  // R = (d P + Ns)/(2d), so (Q + 2R + (d-3)P)/d = (Qs + Ns)/d^2 + (d-2)P/d; p[v]
  // accumulates Qs + Ns.
  std::vector<uint32_t> eid;
  eid.reserve(N);
  std::vector<uint32_t> d(smooth ? V : 0, 0);
  uint32_t e = 0;
  bool late = false;
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N, 0, 0.5);
    prefetch_mate(in, k);
    const Mesh::CornerRecord& c = cr[k];
    if (smooth) {
      p[c.vertex] += p[fb + c.face] + in.pos[cr[c.next].vertex];
      ++d[c.vertex];
    }
    const uint32_t mate = in.mate(k);
    if (!in.primary(k)) {
      late |= mate > k;
      eid.push_back(mate < k ? eid[mate] : 0);
      continue;
    }
    const Mesh::CornerRecord& m = cr[mate];
    const Vec3 ends = in.pos[c.vertex] + in.pos[m.vertex];
    p[eb + e] = smooth ? (ends + p[fb + c.face] + p[fb + m.face]) * 0.25 : ends * 0.5;
    out.set_vertex_corner(eb + e, 4 * k + 1);
    eid.push_back(e++);
  }
  if (late) fix_late_edge_numbers(in, eid);
  split_range(V, [&](uint32_t v0, uint32_t v1) {
    for (uint32_t v = v0; v < v1; ++v) {
      if (!smooth) {
        p[v] = in.pos[v];
        continue;
      }
      const double dv = d[v];
      p[v] = p[v] / (dv * dv) + in.pos[v] * ((dv - 2) / dv);
    }
  });
  if (smooth) apply_boundary_rules(in, eid, p, eb);
  // The corner records, 80 bytes per old corner, on this thread: cut into two ranges they
  // were no faster on a fresh process (the pages are mapped already) and slower in a warm
  // one, where the second range waits for a core (docs/performance.md).
  prefault.wait();
  if (!ahead) out.begin_corners();
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N, 0.5, 1);
    prefetch_mate(in, k);
    const Mesh::CornerRecord& c = cr[k];
    const uint32_t o = 4 * k;
    const uint32_t m = in.mate(k), pv = c.prev;
    out.set_corner(o, c.vertex, k, o + 1, o + 3, 4 * cr[m].next + 3);
    out.set_corner(o + 1, eb + eid[k], k, o + 2, o, 4 * c.next + 2);
    out.set_corner(o + 2, fb + c.face, k, o + 3, o + 1, 4 * pv + 1);
    out.set_corner(o + 3, eb + eid[pv], k, o, o + 2, 4 * in.mate(pv));
  }
  if (!ahead) out.begin_faces();
  for (uint32_t k = 0; k < N; ++k) out.set_face(k, 4 * k, 4);
  if (in.tex) {
    const std::vector<Vec2> fc = texcoord_centroids(in);
    reserve_output(out.texcoords, 4 * size_t(N));
    for (uint32_t k = 0; k < N; ++k) {
      const Vec2 a = in.tex[k];
      out.texcoords.push_back(a);
      out.texcoords.push_back((a + in.tex[cr[k].next]) * 0.5);
      out.texcoords.push_back(fc[cr[k].face]);
      out.texcoords.push_back((a + in.tex[cr[k].prev]) * 0.5);
    }
  }
  if (in.face_attrs) inherit_from_parents(in, out, corner_face_parents(in));
  return adopt_mesh_arrays(std::move(out), false);
}

// ---- Loop split ------------------------------------------------------------------------------
// Output vertices [0,V) old, V+e edge points. Faces [0,F): the central polygons, their
// corners numbered like the input's (corner k at m(e(k)), side m(e(k)) -> m(e(nx k))).
// Faces F+k: the corner triangle at input corner k, corners N+3k+{0,1,2}:
//   0: v(k)        side v -> m(e(k))          mate: N + 3*nx(mate(k)) + 2
//   1: m(e(k))     side -> m(e(pv k))         mate: central corner pv(k)
//   2: m(e(pv k))  side -> v(k)               mate: N + 3*mate(pv k) + 0
// The central side of k pairs with side 1 of the triangle at nx(k).
Mesh loop_impl(const RecordView& in) {
  const uint32_t V = in.V, N = in.N, F = in.F, E = in.E;
  const Mesh::CornerRecord* cr = in.cr;
  // Every record below is written exactly once, in place (the records are not zeroed first).
  MeshArrays out(size_t(V) + E, size_t(F) + N, 4 * size_t(N));
  out.begin_corners();
  // The corner triangles' records, [N, 4N), are mapped on another thread during pass 1.
  const size_t central_bytes = size_t(N) * sizeof(Mesh::CornerRecord);
  PrefaultAhead prefault(
      {{static_cast<const char*>(out.corner_bytes()) + central_bytes, out.corner_bytes_size() - central_bytes}});
  out.begin_vertex_corners();
  for (uint32_t v = 0; v < V; ++v) out.set_vertex_corner(v, N + 3 * in.vc[v]);
  // Pass 1: edge numbers and the central polygons (a sequential read and write).
  RecordArray<uint32_t> eid(N);
  uint32_t e = 0;
  bool late = false;
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N, 0, 0.3);
    const Mesh::CornerRecord& c = cr[k];
    const uint32_t mate = in.mate(k);
    uint32_t id = 0;
    if (in.primary(k)) {
      out.set_vertex_corner(V + e, k);
      id = e++;
    } else if (mate < k) {
      id = eid[mate];
    } else {
      late = true;  // numbered once its primary side is
    }
    eid[k] = id;
    // Its mate, a corner triangle's side, is numbered above N > k: this side is primary.
    out.set_corner(k, V + id, c.face, c.next, c.prev, N + 3 * c.next + 1, /*primary=*/true);
  }
  if (late) {
    fix_late_edge_numbers(in, eid);
    for (uint32_t k = 0; k < N; ++k) out.set_corner_vertex(k, V + eid[k]);
  }
  // On an all-triangle mesh (the usual input) the two far corners of a side are the same
  // corner, so an edge point needs neither the second far corner nor its face walk.
  const bool triangles = in.all_triangles;
  // Pass 2: the corner triangles, the edge points
  // 3/8 (P1 + P2) + 1/16 (far corners pv(c), nx(nx(c)) of both sides), and per edge the
  // neighbour sums and valences of the vertex rule (from the two end positions the edge
  // point loads anyway; a self-loop adds its vertex twice, as its two corners would).
  // Vertex points go first in the output, so their slots are reserved here and filled after;
  // until then they hold the neighbour sums (the edge points are appended within the
  // reserved capacity, so the slots do not move).
  prefault.wait();
  std::vector<Vec3>& pos = out.positions;
  reserve_output(pos, size_t(V) + E);
  pos.resize(V);
  Vec3* const sum = pos.data();
  std::vector<uint32_t> d(V, 0);
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N, 0.3, 1);
    prefetch_mate(in, k);
    const Mesh::CornerRecord& c = cr[k];
    const Mesh::CornerRecord& m = cr[in.mate(k)];
    const uint32_t o = N + 3 * k, pv = c.prev, face = F + k;
    out.set_corner(o, c.vertex, face, o + 1, o + 2, N + 3 * m.next + 2);
    out.set_corner(o + 1, V + eid[k], face, o + 2, o, pv, /*primary=*/false);  // its mate: central corner pv < N <= o
    out.set_corner(o + 2, V + eid[pv], face, o, o + 1, N + 3 * in.mate(pv));
    if (in.primary(k)) {
      const Vec3& a = in.pos[c.vertex];
      const Vec3& b = in.pos[m.vertex];
      const Vec3 far = triangles ? (in.pos[cr[pv].vertex] + in.pos[cr[m.prev].vertex]) * 2.0
                                 : in.pos[cr[pv].vertex] + in.pos[cr[cr[c.next].next].vertex] +
                                       in.pos[cr[m.prev].vertex] + in.pos[cr[cr[m.next].next].vertex];
      pos.push_back((a + b) * (3.0 / 8.0) + far * (1.0 / 16.0));
      sum[c.vertex] += b;
      sum[m.vertex] += a;
      ++d[c.vertex];
      ++d[m.vertex];
    }
  }
  // Vertex points: (1 - d beta) p + beta * sum of neighbours (loop_weights).
  const auto& weights = valence_table<loop_weights>();
  for (uint32_t v = 0; v < V; ++v) {
    const VertexWeights w = weights(d[v]);
    pos[v] = in.pos[v] * w.self + sum[v] * w.neighbours;  // sum[v] is pos[v]
  }
  apply_boundary_rules(in, eid, pos.data(), V);
  out.begin_faces();
  for (uint32_t f = 0; f < F; ++f) out.set_face(f, in.fr[f].first, in.fr[f].size);
  for (uint32_t k = 0; k < N; ++k) out.set_face(F + k, N + 3 * k, 3);
  if (in.tex) {
    reserve_output(out.texcoords, 4 * size_t(N));
    for (uint32_t k = 0; k < N; ++k) out.texcoords.push_back((in.tex[k] + in.tex[cr[k].next]) * 0.5);
    for (uint32_t k = 0; k < N; ++k) {
      const Vec2 a = in.tex[k];
      out.texcoords.push_back(a);
      out.texcoords.push_back((a + in.tex[cr[k].next]) * 0.5);
      out.texcoords.push_back((a + in.tex[cr[k].prev]) * 0.5);
    }
  }
  if (in.face_attrs) {
    std::vector<uint32_t> parent(F);
    for (uint32_t f = 0; f < F; ++f) parent[f] = f;
    const std::vector<uint32_t> corner_parents = corner_face_parents(in);
    parent.insert(parent.end(), corner_parents.begin(), corner_parents.end());
    inherit_from_parents(in, out, std::move(parent));
  }
  return adopt_mesh_arrays(std::move(out), false);
}

// ---- sqrt3 split ----------------------------------------------------------------------------
// Output vertices [0,V) old, V+f face centroids. Face k (input corner k in f, at v, its
// side running v -> w, g the face across) is the triangle
//   3k+0: v     side v -> c_g     mate: 3*nx(mate(k)) + 2
//   3k+1: c_g   side c_g -> c_f   mate: 3*mate(k) + 1
//   3k+2: c_f   side c_f -> v     mate: 3*mate(pv k) + 0
// (nx(mate(k)) is the corner at v in g, whose triangle's side 2 runs c_g -> v; mate(pv k)
// is the corner at v across the edge entering k, whose side 0 runs v -> c_f.)
Mesh sqrt3_impl(const Mesh& mesh, bool smooth, const char* name) {
  // Each old edge becomes the diagonal c_f -> c_g of two triangles: along a hole those
  // reach its centre from the faces beside it, so the hole would touch itself there.
  refuse_open_mesh(mesh, name, "each edge of a hole would become a triangle reaching into it");
  Mesh storage;
  const RecordView in = record_view(mesh, storage, name);
  require_output_size(name, 3 * size_t(in.N));
  const uint32_t V = in.V, N = in.N, F = in.F;
  const Mesh::CornerRecord* cr = in.cr;
  MeshArrays out(size_t(V) + F, N, 3 * size_t(N));
  out.begin_corners();
  std::vector<Vec3> sum(smooth ? V : 0);
  std::vector<uint32_t> d(smooth ? V : 0, 0);
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N);
    prefetch_mate(in, k);
    const Mesh::CornerRecord& c = cr[k];
    const uint32_t m = in.mate(k), o = 3 * k;
    const Mesh::CornerRecord& cm = cr[m];
    out.set_corner(o, c.vertex, k, o + 1, o + 2, 3 * cm.next + 2);
    out.set_corner(o + 1, V + cm.face, k, o + 2, o, 3 * m + 1);
    out.set_corner(o + 2, V + c.face, k, o, o + 1, 3 * in.mate(c.prev));
    if (smooth) {
      sum[c.vertex] += in.pos[cm.vertex];  // the neighbour across k's side: vertex(nx k)
      ++d[c.vertex];
    }
  }
  // Old vertices: (1-a_d)p + a_d mean(neighbours), a_d = (4 - 2cos(2pi/d))/9; then the
  // face centroids.
  std::vector<Vec3>& pos = out.positions;
  reserve_output(pos, size_t(V) + F);
  if (!smooth) {
    pos.insert(pos.end(), in.pos, in.pos + V);
  } else {
    const auto& weights = valence_table<sqrt3_weights>();
    for (uint32_t v = 0; v < V; ++v) {
      const VertexWeights w = weights(d[v]);
      pos.push_back(in.pos[v] * w.self + sum[v] * w.neighbours);
    }
  }
  for (uint32_t f = 0; f < F; ++f) {
    Vec3 c;
    uint32_t k = in.fr[f].first;
    for (uint32_t i = 0; i < in.fr[f].size; ++i, k = cr[k].next) c += in.pos[cr[k].vertex];
    pos.push_back(c / double(in.fr[f].size));
  }
  out.begin_faces();
  for (uint32_t k = 0; k < N; ++k) out.set_face(k, 3 * k, 3);
  out.begin_vertex_corners();
  for (uint32_t v = 0; v < V; ++v) out.set_vertex_corner(v, 3 * in.vc[v]);
  for (uint32_t f = 0; f < F; ++f) out.set_vertex_corner(V + f, 3 * in.fr[f].first + 2);
  if (in.tex) {
    const std::vector<Vec2> fc = texcoord_centroids(in);
    reserve_output(out.texcoords, 3 * size_t(N));
    for (uint32_t k = 0; k < N; ++k) {
      out.texcoords.push_back(in.tex[k]);
      out.texcoords.push_back(fc[cr[in.mate(k)].face]);
      out.texcoords.push_back(fc[cr[k].face]);
    }
  }
  if (in.face_attrs) inherit_from_parents(in, out, corner_face_parents(in));
  return adopt_mesh_arrays(std::move(out), false);
}

Mesh loop_step(const Mesh& mesh) {
  Mesh storage;
  const RecordView in = record_view(mesh, storage, "loop");
  require_output_size("loop", 4 * size_t(in.N));
  return loop_impl(in);
}

}  // namespace

// Point-spheres pass through (scheme_registry.h): the record-writing steps above see only
// the surface, and around_point_spheres puts the isolated vertices back after it.
// On an open mesh the quads and triangles cut from a boundary face are rejoined into one
// boundary face (remesh/holes.h) whose corners are the rim's new vertices and edge points:
// twice the boundary face's corners.
Mesh with_holes_rejoined(Mesh m) {
  rejoin_holes(m);
  return m;
}
Mesh linear_vertex_insertion(const Mesh& mesh) {
  return around_point_spheres(
      mesh, [](const Mesh& m) { return with_holes_rejoined(quad_split(m, false, "linear-vertex-insertion")); });
}
Mesh catmull_clark(const Mesh& mesh) {
  return around_point_spheres(mesh,
                              [](const Mesh& m) { return with_holes_rejoined(quad_split(m, true, "catmull-clark")); });
}
Mesh loop(const Mesh& mesh) {
  return around_point_spheres(mesh, [](const Mesh& m) { return with_holes_rejoined(loop_step(m)); });
}
Mesh dual_vertex_truncation(const Mesh& mesh) {
  return around_point_spheres(mesh, [](const Mesh& m) { return sqrt3_impl(m, false, "dual-vertex-truncation"); });
}
Mesh sqrt3(const Mesh& mesh) {
  return around_point_spheres(mesh, [](const Mesh& m) { return sqrt3_impl(m, true, "sqrt3"); });
}

}  // namespace topmod
