#include "remesh/subdivision.h"

#include <cmath>
#include <numbers>

#include "remesh/remesh_common.h"

namespace topmod {

namespace {

// ---- quad split (linear vertex insertion, Catmull-Clark) -------------------------------
// Output vertices: [0,V) old, V+e edge points, V+E+f face points. Output face k (one per
// input corner k, at v = vertex(k) in face f) is the quad with corners
//   4k+0: v        side v -> m(e(k))           mate: 4*nx(mate(k)) + 3
//   4k+1: m(e(k))  side m(e(k)) -> c_f          mate: 4*nx(k) + 2
//   4k+2: c_f      side c_f -> m(e(pv k))       mate: 4*pv(k) + 1
//   4k+3: m(e(pv k)) side -> v                  mate: 4*pv(mate(pv k))... = the 4x+0 with x = mate(pv(k))'s next... (symmetric)
// The side 4k+3 (m -> v along the edge entering k) pairs with 4x+0 where x is the
// corner at v in the face across that edge: x = nx(mate(pv k)).
CornerMeshInput quad_split_connectivity(const Topology& t) {
  CornerMeshInput out = begin_output(t, size_t(t.V) + t.E + t.F, t.N, size_t(4) * t.N);
  uint32_t* cv = out.corner_vertex.data();
  uint32_t* cm = out.corner_mate.data();
  const uint32_t eb = t.V, fb = t.V + t.E;
  for (uint32_t f = 0; f < t.F; ++f) {
    const uint32_t b = t.face_offset[f], e = t.face_offset[f + 1];
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t nx = k + 1 == e ? b : k + 1;
      const uint32_t pv = k == b ? e - 1 : k - 1;
      const size_t o = size_t(4) * k;
      cv[o + 0] = t.corner_vertex[k];
      cv[o + 1] = eb + t.corner_edge[k];
      cv[o + 2] = fb + f;
      cv[o + 3] = eb + t.corner_edge[pv];
      cm[o + 0] = 4 * t.next(t.corner_mate[k]) + 3;
      cm[o + 1] = 4 * nx + 2;
      cm[o + 2] = 4 * pv + 1;
      cm[o + 3] = 4 * t.corner_mate[pv];
    }
  }
  for (uint32_t k = 0; k <= t.N; ++k) out.face_offsets[k] = 4 * k;
  if (t.has_texcoords()) {
    const std::vector<Vec2> fc = face_texcoord_centroids(t);
    for (uint32_t k = 0; k < t.N; ++k) {
      const Vec2 a = t.texcoords[k];
      out.texcoords[4 * size_t(k) + 0] = a;
      out.texcoords[4 * size_t(k) + 1] = (a + t.texcoords[t.next(k)]) * 0.5;
      out.texcoords[4 * size_t(k) + 2] = fc[t.corner_face[k]];
      out.texcoords[4 * size_t(k) + 3] = (a + t.texcoords[t.prev(k)]) * 0.5;
    }
  }
  if (!t.face_material.empty())
    for (uint32_t k = 0; k < t.N; ++k) out.face_materials[k] = t.face_material[t.corner_face[k]];
  return out;
}

// ---- Loop split ------------------------------------------------------------------------------
// Output vertices [0,V) old, V+e edge points. Faces [0,F): the central polygons, their
// corners numbered like the input's (corner k at m(e(k)), side m(e(k)) -> m(e(nx k))).
// Faces F+k: the corner triangle at input corner k, corners N+3k+{0,1,2}:
//   0: v(k)        side v -> m(e(k))          mate: N + 3*nx(mate(k)) + 2
//   1: m(e(k))     side -> m(e(pv k))         mate: central corner pv(k)
//   2: m(e(pv k))  side -> v(k)               mate: N + 3*mate(pv k) + 0
CornerMeshInput loop_connectivity(const Topology& t) {
  const size_t N = t.N;
  CornerMeshInput out = begin_output(t, size_t(t.V) + t.E, size_t(t.F) + t.N, N + 3 * N);
  uint32_t* cv = out.corner_vertex.data();
  uint32_t* cm = out.corner_mate.data();
  const uint32_t eb = t.V;
  for (uint32_t f = 0; f < t.F; ++f) {
    const uint32_t b = t.face_offset[f], e = t.face_offset[f + 1];
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t nx = k + 1 == e ? b : k + 1;
      const uint32_t pv = k == b ? e - 1 : k - 1;
      cv[k] = eb + t.corner_edge[k];
      cm[k] = uint32_t(N + 3 * size_t(nx) + 1);
      const size_t o = N + 3 * size_t(k);
      cv[o + 0] = t.corner_vertex[k];
      cv[o + 1] = eb + t.corner_edge[k];
      cv[o + 2] = eb + t.corner_edge[pv];
      cm[o + 0] = uint32_t(N + 3 * size_t(t.next(t.corner_mate[k])) + 2);
      cm[o + 1] = pv;
      cm[o + 2] = uint32_t(N + 3 * size_t(t.corner_mate[pv]));
    }
  }
  for (uint32_t f = 0; f <= t.F; ++f) out.face_offsets[f] = t.face_offset[f];
  for (uint32_t k = 1; k <= t.N; ++k) out.face_offsets[t.F + k] = uint32_t(N + 3 * size_t(k));
  if (t.has_texcoords()) {
    for (uint32_t k = 0; k < t.N; ++k) {
      const Vec2 a = t.texcoords[k];
      const Vec2 mid_next = (a + t.texcoords[t.next(k)]) * 0.5, mid_prev = (a + t.texcoords[t.prev(k)]) * 0.5;
      out.texcoords[k] = mid_next;
      out.texcoords[N + 3 * k + 0] = a;
      out.texcoords[N + 3 * k + 1] = mid_next;
      out.texcoords[N + 3 * k + 2] = mid_prev;
    }
  }
  if (!t.face_material.empty())
    for (uint32_t k = 0; k < t.N; ++k) {
      if (k < t.F) out.face_materials[k] = t.face_material[k];
      out.face_materials[t.F + k] = t.face_material[t.corner_face[k]];
    }
  return out;
}

// ---- sqrt3 split ----------------------------------------------------------------------------
// Output vertices [0,V) old, V+f face centroids. Face k (input corner k in f, at v, its
// side running v -> w, g the face across) is the triangle
//   3k+0: v     side v -> c_g     mate: 3*nx(next_around... ) see below
//   3k+1: c_g   side c_g -> c_f   mate: 3*mate(k) + 1
//   3k+2: c_f   side c_f -> v     mate: 3*next_around(k) + 0
// (the side v -> c_g of face k pairs with c_g -> v of the triangle at v in g whose side
// 3x+2 runs c_g -> v: x = mate(k)'s ... = prev_around(k) = nx(mate(k)).)
CornerMeshInput sqrt3_connectivity(const Topology& t) {
  const size_t N = t.N;
  CornerMeshInput out = begin_output(t, size_t(t.V) + t.F, N, 3 * N);
  uint32_t* cv = out.corner_vertex.data();
  uint32_t* cm = out.corner_mate.data();
  const uint32_t fb = t.V;
  for (uint32_t f = 0; f < t.F; ++f) {
    const uint32_t b = t.face_offset[f], e = t.face_offset[f + 1];
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t pv = k == b ? e - 1 : k - 1;
      const uint32_t m = t.corner_mate[k];
      const size_t o = 3 * size_t(k);
      cv[o + 0] = t.corner_vertex[k];
      cv[o + 1] = fb + t.corner_face[m];
      cv[o + 2] = fb + f;
      cm[o + 0] = uint32_t(3 * size_t(t.next(m)) + 2);
      cm[o + 1] = uint32_t(3 * size_t(m) + 1);
      cm[o + 2] = uint32_t(3 * size_t(t.corner_mate[pv]) + 0);
    }
  }
  for (uint32_t k = 0; k <= t.N; ++k) out.face_offsets[k] = 3 * k;
  if (t.has_texcoords()) {
    const std::vector<Vec2> fc = face_texcoord_centroids(t);
    for (uint32_t k = 0; k < t.N; ++k) {
      out.texcoords[3 * size_t(k) + 0] = t.texcoords[k];
      out.texcoords[3 * size_t(k) + 1] = fc[t.corner_face[t.corner_mate[k]]];
      out.texcoords[3 * size_t(k) + 2] = fc[t.corner_face[k]];
    }
  }
  if (!t.face_material.empty())
    for (uint32_t k = 0; k < t.N; ++k) out.face_materials[k] = t.face_material[t.corner_face[k]];
  return out;
}

}  // namespace

Mesh linear_vertex_insertion(const Mesh& mesh) {
  const Topology t = make_topology(mesh, "linear-vertex-insertion");
  CornerMeshInput out = quad_split_connectivity(t);
  Vec3* p = out.positions.data();
  for (uint32_t v = 0; v < t.V; ++v) p[v] = t.positions[v];
  for (uint32_t e = 0; e < t.E; ++e) {
    const uint32_t k = t.edge_corner[e];
    p[t.V + e] = (t.pos_of_corner(k) + t.pos_of_corner(t.corner_mate[k])) * 0.5;
  }
  const std::vector<Vec3> c = face_centroids(t);
  for (uint32_t f = 0; f < t.F; ++f) p[t.V + t.E + f] = c[f];
  return build_corner_mesh(std::move(out), false);
}

Mesh catmull_clark(const Mesh& mesh) {
  const Topology t = make_topology(mesh, "catmull-clark");
  CornerMeshInput out = quad_split_connectivity(t);
  Vec3* p = out.positions.data();
  const uint32_t eb = t.V, fb = t.V + t.E;
  // Face points.
  for (uint32_t f = 0; f < t.F; ++f) {
    Vec3 s;
    const uint32_t b = t.face_offset[f], e = t.face_offset[f + 1];
    for (uint32_t k = b; k < e; ++k) s += t.positions[t.corner_vertex[k]];
    p[fb + f] = s / double(e - b);
  }
  // Edge points: (P1 + P2 + C(f1) + C(f2)) / 4.
  for (uint32_t e = 0; e < t.E; ++e) {
    const uint32_t k = t.edge_corner[e], m = t.corner_mate[k];
    p[eb + e] = (t.pos_of_corner(k) + t.pos_of_corner(m) + p[fb + t.corner_face[k]] + p[fb + t.corner_face[m]]) * 0.25;
  }
  // Vertex points. With Qs = sum of the face points and Ns = sum of the neighbours over
  // the d corners at v: Q = Qs/d, R = (d P + Ns)/(2d), so
  // (Q + 2R + (d-3)P)/d = (Qs + Ns)/d^2 + (d-2)P/d.
  std::vector<Vec3> acc(t.V);
  std::vector<uint32_t> d(t.V, 0);
  for (uint32_t f = 0; f < t.F; ++f) {
    const uint32_t b = t.face_offset[f], e = t.face_offset[f + 1];
    const Vec3 cf = p[fb + f];
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t nx = k + 1 == e ? b : k + 1;
      const uint32_t v = t.corner_vertex[k];
      acc[v] += cf + t.positions[t.corner_vertex[nx]];
      ++d[v];
    }
  }
  for (uint32_t v = 0; v < t.V; ++v) {
    const double dv = d[v];
    p[v] = acc[v] / (dv * dv) + t.positions[v] * ((dv - 2) / dv);
  }
  return build_corner_mesh(std::move(out), false);
}

Mesh loop(const Mesh& mesh) {
  const Topology t = make_topology(mesh, "loop");
  CornerMeshInput out = loop_connectivity(t);
  Vec3* p = out.positions.data();
  // Edge points: 3/8 (P1 + P2) + 1/16 (far corners of both sides).
  for (uint32_t e = 0; e < t.E; ++e) {
    const uint32_t k = t.edge_corner[e], m = t.corner_mate[k];
    const Vec3 near = t.pos_of_corner(k) + t.pos_of_corner(m);
    const Vec3 far = t.pos_of_corner(t.prev(k)) + t.pos_of_corner(t.next(t.next(k))) + t.pos_of_corner(t.prev(m)) +
                     t.pos_of_corner(t.next(t.next(m)));
    p[t.V + e] = near * (3.0 / 8.0) + far * (1.0 / 16.0);
  }
  std::vector<Vec3> sum(t.V);
  std::vector<uint32_t> d(t.V, 0);
  for (uint32_t k = 0; k < t.N; ++k) {
    const uint32_t v = t.corner_vertex[k];
    sum[v] += t.pos_of_corner(t.next(k));
    ++d[v];
  }
  for (uint32_t v = 0; v < t.V; ++v) {
    const double dv = d[v];
    const double c = 3.0 / 8.0 + std::cos(2 * std::numbers::pi / dv) / 4.0;
    const double beta = (5.0 / 8.0 - c * c) / dv;
    p[v] = t.positions[v] * (1 - dv * beta) + sum[v] * beta;
  }
  return build_corner_mesh(std::move(out), false);
}

namespace {
Mesh sqrt3_impl(const Mesh& mesh, bool smooth, const char* name) {
  const Topology t = make_topology(mesh, name);
  CornerMeshInput out = sqrt3_connectivity(t);
  Vec3* p = out.positions.data();
  const std::vector<Vec3> c = face_centroids(t);
  for (uint32_t f = 0; f < t.F; ++f) p[t.V + f] = c[f];
  if (!smooth) {
    for (uint32_t v = 0; v < t.V; ++v) p[v] = t.positions[v];
  } else {
    std::vector<Vec3> sum(t.V);
    std::vector<uint32_t> d(t.V, 0);
    for (uint32_t k = 0; k < t.N; ++k) {
      const uint32_t v = t.corner_vertex[k];
      sum[v] += t.pos_of_corner(t.next(k));
      ++d[v];
    }
    for (uint32_t v = 0; v < t.V; ++v) {
      const double dv = d[v];
      const double a = (4 - 2 * std::cos(2 * std::numbers::pi / dv)) / 9;
      p[v] = t.positions[v] * (1 - a) + sum[v] * (a / dv);
    }
  }
  return build_corner_mesh(std::move(out), false);
}
}  // namespace

Mesh dual_vertex_truncation(const Mesh& mesh) { return sqrt3_impl(mesh, false, "dual-vertex-truncation"); }
Mesh sqrt3(const Mesh& mesh) { return sqrt3_impl(mesh, true, "sqrt3"); }

}  // namespace topmod
