#include "remesh/face_copy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "remesh/remesh_common.h"
#include "remesh/step_progress.h"

namespace topmod {

namespace {

// The face-copy connectivity. Output vertex k is the point q_k of input corner k.
//   face faces [0,F): corner k at q_k, side q_k -> q_(nx k)
//   edge quads F+e, corners N+4e+{0..3} = (q_(nx k), q_k, q_(nx j), q_j) for the edge's
//     primary side k and its mate j
//   vertex faces F+E+v: corner 3N + block(x) at q_x for every corner x at v, in rotation
//     order, side q_x -> q_(next_around x)
// The quad side q_k -> q_(nx j) pairs with the vertex-face side q_(nx j) -> q_k (since
// next_around(nx j) = mate(j) = k), and q_j -> q_(nx k) with the one from q_(nx k).
// (Doo-Sabin writes the same connectivity as records: face_copy_records below.)
Mesh build_face_copy(const DenseMesh& t, std::vector<Vec3> q, const std::vector<Vec2>& tq) {
  const size_t N = t.nc;
  const VertexBlocks b = vertex_blocks(t, /*forward=*/true);
  CornerMeshInput out = begin_output(t, N, size_t(t.nf) + t.ne + t.nv, 4 * N);
  out.positions = std::move(q);
  uint32_t* cv = out.corner_vertex.data();
  uint32_t* cm = out.corner_mate.data();
  auto vf = [&](uint32_t x) { return uint32_t(3 * N + b.offset[t.vt[x]] + b.position[x]); };
  for (uint32_t k = 0; k < t.nc; ++k) cv[k] = k;
  for (uint32_t e = 0; e < t.ne; ++e) {
    const uint32_t k = t.edge_corner[e], j = t.mt[k];
    const uint32_t nk = t.nx[k], nj = t.nx[j];
    const uint32_t o = uint32_t(N + 4 * size_t(e));
    cv[o + 0] = nk;
    cv[o + 1] = k;
    cv[o + 2] = nj;
    cv[o + 3] = j;
    cm[o + 0] = k;
    cm[k] = o + 0;
    cm[o + 2] = j;
    cm[j] = o + 2;
    const uint32_t a = vf(nj), c = vf(nk);
    cm[o + 1] = a;
    cm[a] = o + 1;
    cm[o + 3] = c;
    cm[c] = o + 3;
  }
  for (uint32_t i = 0; i < t.nc; ++i) cv[3 * N + i] = b.order[i];
  uint32_t* fo = out.face_offsets.data();
  for (uint32_t f = 0; f <= t.nf; ++f) fo[f] = t.face_begin[f];
  for (uint32_t e = 1; e <= t.ne; ++e) fo[t.nf + e] = uint32_t(N + 4 * size_t(e));
  for (uint32_t v = 1; v <= t.nv; ++v) fo[t.nf + t.ne + v] = uint32_t(3 * N + b.offset[v]);
  if (!tq.empty()) {
    for (uint32_t k = 0; k < t.nc; ++k) out.texcoords[k] = tq[k];
    for (size_t c = N; c < 4 * N; ++c) out.texcoords[c] = tq[cv[c]];
  }
  if (t.has_face_attrs) {
    for (uint32_t f = 0; f < t.nf; ++f) out.face_parent[f] = f;
    for (uint32_t e = 0; e < t.ne; ++e) out.face_parent[t.nf + e] = t.edge_parent(e);
    for (uint32_t v = 0; v < t.nv; ++v) out.face_parent[t.nf + t.ne + v] = t.vertex_parent(v);
  }
  return finish_output(std::move(out), t);
}

// Applies the mask `w` to every face's corner positions (and texture coordinates, when the
// input has them), after `prepare(points, n)` has turned a face's n points into the n
// points the mask reads (e.g. edge midpoints): one new point per corner.
template <class Prepare>
void masked_face_points(const DenseMesh& t, MaskWeights& w, Prepare&& prepare, std::vector<Vec3>& q,
                        std::vector<Vec2>& tq) {
  q.resize(t.nc);
  if (t.has_tex) tq.resize(t.nc);
  std::vector<Vec3> p;
  std::vector<Vec2> tp;
  for (uint32_t f = 0; f < t.nf; ++f) {
    const uint32_t b = t.face_begin[f], n = t.degree(f);
    p.assign(n, Vec3{});
    for (uint32_t i = 0; i < n; ++i) p[i] = t.p(b + i);
    prepare(p, n);
    apply_mask(p.data(), n, w.row(n), q.data() + b);
    if (t.has_tex) {
      tp.assign(t.tex.begin() + b, t.tex.begin() + b + n);
      prepare(tp, n);
      apply_mask(tp.data(), n, w.row(n), tq.data() + b);
    }
  }
}

// Weights of corner cutting (4.15) and honeycomb (4.8): w_0 = a,
// w_k = (1-a)(3 + 2cos(2 pi k/n))/(3n-5).
double corner_cutting_weight(uint32_t n, uint32_t k, double a) {
  if (k == 0) return a;
  return (1 - a) * (3 + 2 * std::cos(2 * std::numbers::pi * k / n)) / (3.0 * n - 5);
}

// The face-copy connectivity written straight as mesh records, for inputs read through a
// RecordView (no 2-gons to collapse). Output vertex k is q_k; the layout is that of
// build_face_copy except the vertex faces: the vertex-face corner of input corner x is
// 3N + x (not consecutive per vertex: a face's corners need not be), with
//   next 3N + next_around(x) = 3N + mate(pv x),   prev 3N + prev_around(x) = 3N + nx(mate x),
//   mate the edge quad side that ends at q_x: N + 4 eid(pv x) + (pv x primary ? 3 : 1).
// Face-face corner k pairs with the quad side N + 4 eid(k) + (k primary ? 0 : 2).
MeshArrays face_copy_records(const RecordView& in, const std::vector<uint32_t>& eid, const std::vector<uint32_t>& deg,
                             std::vector<Vec3>&& q, std::vector<Vec2>&& tq) {
  const uint32_t N = in.N, F = in.F, E = in.E, V = in.V;
  const Mesh::CornerRecord* cr = in.cr;
  MeshArrays out(N, size_t(F) + E + V, 4 * size_t(N));  // each record written once below
  out.positions = std::move(q);
  out.begin_corners();
  // Face faces: every face-face corner is below its quad mate, so primary (the primary sides
  // are named below rather than compared: the compare is measurable in these loops).
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N, 0, 0.5);
    const Mesh::CornerRecord& c = cr[k];
    out.set_corner(k, k, c.face, c.next, c.prev, N + 4 * eid[k] + (in.primary(k) ? 0 : 2), /*primary=*/true);
  }
  // Edge quads (q_(nx k), q_k, q_(nx j), q_j), k the primary side, j its mate; each side
  // is above its face-face mate and below its vertex-face mate.
  for (uint32_t k = 0; k < N; ++k) {
    step_progress(k, N, 0.5, 1);
    prefetch_mate(in, k);
    if (!in.primary(k)) continue;
    const uint32_t j = in.mate(k), nk = cr[k].next, nj = cr[j].next;
    const uint32_t o = N + 4 * eid[k], face = F + eid[k];  // edges in order of their primary corner
    out.set_corner(o, nk, face, o + 1, o + 3, k, false);
    out.set_corner(o + 1, k, face, o + 2, o, 3 * N + nj, true);
    out.set_corner(o + 2, nj, face, o + 3, o + 1, j, false);
    out.set_corner(o + 3, j, face, o, o + 2, 3 * N + nk, true);
  }
  // Vertex faces.
  for (uint32_t x = 0; x < N; ++x) {
    prefetch_mate(in, x);
    const Mesh::CornerRecord& c = cr[x];
    const uint32_t pv = c.prev;
    const uint32_t m = N + 4 * eid[pv] + (in.primary(pv) ? 3 : 1);
    out.set_corner(3 * N + x, x, F + E + c.vertex, 3 * N + in.mate(pv), 3 * N + cr[in.mate(x)].next, m, false);
  }
  out.begin_faces();
  for (uint32_t f = 0; f < F; ++f) out.set_face(f, in.fr[f].first, in.fr[f].size);
  for (uint32_t e = 0; e < E; ++e) out.set_face(F + e, N + 4 * e, 4);
  for (uint32_t v = 0; v < V; ++v) out.set_face(F + E + v, 3 * N + in.vc[v], deg[v]);
  out.begin_vertex_corners();
  for (uint32_t k = 0; k < N; ++k) out.set_vertex_corner(k, k);
  if (!tq.empty()) {
    reserve_output(out.texcoords, 4 * size_t(N));
    for (uint32_t c = 0; c < 4 * N; ++c) out.texcoords.push_back(tq[out.corner_vertex(c)]);
  }
  if (in.face_attrs) {
    std::vector<uint32_t> parent;
    parent.reserve(size_t(F) + E + V);
    for (uint32_t f = 0; f < F; ++f) parent.push_back(f);
    // Faces made between a hole and the surface are surface: the hole stays its own copy.
    const Mesh& m = *in.mesh;
    auto surface_face = [&](uint32_t k) {
      return m.is_boundary(FaceId(cr[k].face)) ? cr[in.mate(k)].face : cr[k].face;
    };
    for (uint32_t k = 0; k < N; ++k)
      if (in.primary(k)) parent.push_back(surface_face(k));
    for (uint32_t v = 0; v < V; ++v) {
      // The first corner at v that is not in a hole (a vertex on one hole has one corner there).
      uint32_t k = in.vc[v];
      if (m.is_boundary(FaceId(cr[k].face))) k = in.mate(cr[k].prev);
      parent.push_back(cr[k].face);
    }
    inherit_from_parents(in, out, std::move(parent));
  }
  return out;
}

// Removes the 2-gons of a face-copy result (Doo-Sabin's `check`) by gluing the mates of
// each one's two sides together: the two edges of the 2-gon become one. Chains of 2-gons
// collapse to one edge; a 2-gon whose two sides are each other's mate is kept. Faces and
// corners keep their order without the removed ones; vertices are unchanged, each starting
// at its lowest corner left.
MeshArrays glue_digons(MeshArrays&& in) {
  const uint32_t NC = uint32_t(in.num_corners()), NF = uint32_t(in.num_faces()), NV = uint32_t(in.num_vertices());
  auto face_of = [&](uint32_t c) { return in.corner_record(c).face; };
  std::vector<uint8_t> removed(NF, 0);
  bool any = false;
  for (uint32_t f = 0; f < NF; ++f) {
    const Mesh::FaceRecord& r = in.face_record(f);
    removed[f] = r.size == 2 && record_mate(in.corner_record(r.first)) != in.corner_record(r.first).next;
    any |= removed[f] != 0;
  }
  if (!any) return std::move(in);
  std::vector<uint32_t> new_corner(NC, Mesh::kNone), new_face(NF, Mesh::kNone);
  uint32_t nc = 0, nf = 0;
  for (uint32_t c = 0; c < NC; ++c)
    if (!removed[face_of(c)]) new_corner[c] = nc++;
  for (uint32_t f = 0; f < NF; ++f)
    if (!removed[f]) new_face[f] = nf++;
  MeshArrays out(NV, nf, nc);
  out.positions = std::move(in.positions);
  out.parent_mesh = in.parent_mesh;
  out.begin_corners();
  std::vector<uint32_t> lowest(NV, Mesh::kNone);
  for (uint32_t c = NC; c-- > 0;) {
    if (new_corner[c] == Mesh::kNone) continue;
    const Mesh::CornerRecord& r = in.corner_record(c);
    // Enter each 2-gon by one side and leave by the other until a face that stays.
    uint32_t m = record_mate(r);
    while (removed[face_of(m)]) m = record_mate(in.corner_record(in.corner_record(m).next));
    out.set_corner(new_corner[c], r.vertex, new_face[r.face], new_corner[r.next], new_corner[r.prev], new_corner[m]);
    lowest[r.vertex] = new_corner[c];
  }
  out.begin_faces();
  for (uint32_t f = 0; f < NF; ++f)
    if (!removed[f]) out.set_face(new_face[f], new_corner[in.face_record(f).first], in.face_record(f).size);
  out.begin_vertex_corners();
  for (uint32_t v = 0; v < NV; ++v) out.set_vertex_corner(v, lowest[v]);
  if (!in.texcoords.empty()) {
    out.texcoords.reserve(nc);
    for (uint32_t c = 0; c < NC; ++c)
      if (new_corner[c] != Mesh::kNone) out.texcoords.push_back(in.texcoords[c]);
  }
  if (!in.face_parent.empty()) {
    out.face_parent.reserve(nf);
    for (uint32_t f = 0; f < NF; ++f)
      if (!removed[f]) out.face_parent.push_back(in.face_parent[f]);
  }
  return out;
}

// Doo-Sabin points q_k of every corner, in corner order (positions or texcoords), with the
// weights w of doo_sabin_weight(). Quads, the common case, take the mask's four weights
// 9/16, 3/16, 1/16, 3/16 written out, without the per-face buffers.
template <class T, class Get>
void doo_sabin_points(const RecordView& in, MaskWeights& w, Get&& get, std::vector<T>& q) {
  reserve_output(q, in.N);
  q.resize(in.N);
  constexpr double a = 9.0 / 16, b = 3.0 / 16, c = 1.0 / 16;
  std::vector<uint32_t> ids;
  std::vector<T> p, r;
  for (uint32_t f = 0; f < in.F; ++f) {
    const uint32_t n = in.fr[f].size;
    uint32_t k = in.fr[f].first;
    if (n == 4) {
      const uint32_t k1 = in.cr[k].next, k2 = in.cr[k1].next, k3 = in.cr[k2].next;
      const T p0 = get(k), p1 = get(k1), p2 = get(k2), p3 = get(k3);
      q[k] = p0 * a + (p1 + p3) * b + p2 * c;
      q[k1] = p1 * a + (p2 + p0) * b + p3 * c;
      q[k2] = p2 * a + (p3 + p1) * b + p0 * c;
      q[k3] = p3 * a + (p0 + p2) * b + p1 * c;
      continue;
    }
    ids.resize(n);
    p.resize(n);
    r.resize(n);
    for (uint32_t i = 0; i < n; ++i, k = in.cr[k].next) {
      ids[i] = k;
      p[i] = get(k);
    }
    apply_mask(p.data(), n, w.row(n), r.data());
    for (uint32_t i = 0; i < n; ++i) q[ids[i]] = r[i];
  }
}

// One Doo-Sabin step on a mesh without point-spheres: the face-copy records of
// face_copy_records(), and with `check` the 2-gons among them glued away.
Mesh doo_sabin_surface(const Mesh& mesh, bool check) {
  Mesh storage;
  const RecordView in = record_view(mesh, storage, "doo-sabin");
  bool digons = false;
  for (uint32_t f = 0; f < in.F; ++f) {
    if (in.fr[f].size < 2)
      throw InvalidInput("doo-sabin: face " + std::to_string(f) + " has " + std::to_string(in.fr[f].size) +
                         " corner(s); the Doo-Sabin weights need at least two corners");
    digons |= in.fr[f].size == 2;
  }
  std::vector<uint32_t> deg(in.V, 0);
  for (uint32_t k = 0; k < in.N; ++k) ++deg[in.cr[k].vertex];
  // A 2-gon face or a vertex of valence 2 gives a 2-gon in the result.
  for (uint32_t v = 0; v < in.V && !digons; ++v) digons = deg[v] == 2;
  require_output_size("doo-sabin", 4 * size_t(in.N));
  const std::vector<uint32_t> eid = edge_numbers(in);
  MaskWeights w(doo_sabin_weight);
  std::vector<Vec3> q;
  std::vector<Vec2> tq;
  doo_sabin_points(
      in, w, [&](uint32_t k) { return in.pos[in.cr[k].vertex]; }, q);
  if (in.tex)
    doo_sabin_points(
        in, w, [&](uint32_t k) { return in.tex[k]; }, tq);
  MeshArrays out = face_copy_records(in, eid, deg, std::move(q), std::move(tq));
  if (check && digons) out = glue_digons(std::move(out));
  return adopt_mesh_arrays(std::move(out), false);
}

}  // namespace

// Point-spheres pass through (scheme_registry.h): the record-writing step sees only the
// surface.
Mesh doo_sabin(const Mesh& mesh, const DooSabinParams& params) {
  return around_point_spheres(mesh, [&](const Mesh& m) { return doo_sabin_surface(m, params.check); });
}

Mesh corner_cutting(const Mesh& mesh, const CornerCuttingParams& params) {
  corner_cutting_params().check("corner-cutting", params);
  const DenseMesh t = dense_view(mesh);
  require_min_degree(mesh, t, 3, "corner-cutting", "its weights are undefined for faces of fewer than three corners");
  MaskWeights w([a = params.alpha](uint32_t n, uint32_t k) { return corner_cutting_weight(n, k, a); });
  std::vector<Vec3> q;
  std::vector<Vec2> tq;
  masked_face_points(
      t, w, [](auto&, uint32_t) {}, q, tq);
  return build_face_copy(t, std::move(q), tq);
}

Mesh modified_corner_cutting(const Mesh& mesh, const ModifiedCornerCuttingParams& params) {
  modified_corner_cutting_params().check("modified-corner-cutting", params);
  const DenseMesh t = dense_view(mesh);
  require_min_degree(mesh, t, 3, "modified-corner-cutting", "a corner needs two distinct neighbours");
  const double h = params.thickness / 2;
  std::vector<Vec3> q(t.nc);
  std::vector<Vec2> tq;
  if (t.has_tex) tq.resize(t.nc);
  const std::vector<Vec3> centre = face_centroids(t);
  const std::vector<Vec2> tcentre = face_texcoord_centroids(t);
  for (uint32_t f = 0; f < t.nf; ++f) {
    const uint32_t b = t.face_begin[f], n = t.degree(f);
    for (uint32_t i = 0; i < n; ++i) {
      const Vec3& p = t.p(b + i);
      const Vec3& pp = t.p(b + (i + n - 1) % n);
      Vec3 pn = t.p(b + (i + 1) % n);
      if (distance(pp, pn) < 0.001) pn = t.p(b + (i + 2) % n);
      const Vec3 u1 = unit(pp - p), u2 = unit(pn - p);
      const double d = dot(u1, u2);
      Vec3 r;
      // Opposite edge directions (a straight corner), or a degenerate spike whose two
      // neighbours lie in one direction (possible once large thickness has inverted
      // small faces): step toward the centroid instead of dividing by ~0.
      if (d <= -1 + 1e-12 || 1 - d * d < 1e-12) {
        r = p + unit(centre[f] - p) * h;
      } else {
        r = p + (u1 + u2) * (h / std::sqrt(1 - d * d));
      }
      q[b + i] = r;
      if (t.has_tex) {
        // The same move in texture space, measured as a fraction of the distance to
        // the centroid.
        const double dc = distance(centre[f], p);
        const double frac = dc > 0 ? std::min(1.0, distance(r, p) / dc) : 0;
        tq[b + i] = t.tex[b + i] + (tcentre[f] - t.tex[b + i]) * frac;
      }
    }
  }
  return build_face_copy(t, std::move(q), tq);
}

// Honeycomb connectivity. Output vertex k is q_k (the point of edge k of its face).
//   face faces [0,F): corner k at q_k, side q_k -> q_(nx k)
//   vertex face of v: for every corner c at v, in rotation order, two corners
//     X(c) at q_c, side q_c -> q_(pv c)         (mate: face corner pv c)
//     Y(c) at q_(pv c), side -> q_(mate(pv c))  (the join across the old edge pv c;
//                                                mate: Y(nx(mate(pv c))))
Mesh honeycomb(const Mesh& mesh) {
  const DenseMesh t = dense_view(mesh);
  require_min_degree(mesh, t, 2, "honeycomb", "its weights need at least two corners");
  MaskWeights w(
      [](uint32_t n, uint32_t k) { return corner_cutting_weight(n, k, 1 / std::sqrt(2.0) - 0.25 + 5.0 / (4.0 * n)); });
  std::vector<Vec3> q;
  std::vector<Vec2> tq;
  // The mask reads the face's edge midpoints.
  masked_face_points(
      t, w,
      [](auto& p, uint32_t n) {
        const auto first = p[0];
        for (uint32_t i = 0; i + 1 < n; ++i) p[i] = (p[i] + p[i + 1]) * 0.5;
        p[n - 1] = (p[n - 1] + first) * 0.5;
      },
      q, tq);
  const size_t N = t.nc;
  const VertexBlocks b = vertex_blocks(t, /*forward=*/true);
  CornerMeshInput out = begin_output(t, N, size_t(t.nf) + t.nv, 3 * N);
  out.positions = std::move(q);
  auto X = [&](uint32_t c) { return uint32_t(N + 2 * (b.offset[t.vt[c]] + b.position[c])); };
  for (uint32_t k = 0; k < t.nc; ++k) {
    const uint32_t pv = t.pv[k];
    out.corner_vertex[k] = k;
    out.corner_mate[k] = X(t.nx[k]);
    const uint32_t x = X(k);
    out.corner_vertex[x] = k;
    out.corner_mate[x] = pv;
    out.corner_vertex[x + 1] = pv;
    out.corner_mate[x + 1] = X(t.nx[t.mt[pv]]) + 1;
  }
  for (uint32_t f = 0; f <= t.nf; ++f) out.face_offsets[f] = t.face_begin[f];
  for (uint32_t v = 1; v <= t.nv; ++v) out.face_offsets[t.nf + v] = uint32_t(N + 2 * b.offset[v]);
  if (!tq.empty())
    for (size_t c = 0; c < 3 * N; ++c) out.texcoords[c] = tq[out.corner_vertex[c]];
  if (t.has_face_attrs) {
    for (uint32_t f = 0; f < t.nf; ++f) out.face_parent[f] = f;
    for (uint32_t v = 0; v < t.nv; ++v) out.face_parent[t.nf + v] = t.vertex_parent(v);
  }
  return finish_output(std::move(out), t);
}

Mesh doo_sabin_bc(const Mesh& mesh) { return doo_sabin(split_all_edges(mesh, 2), {.check = true}); }

Mesh doo_sabin_bc_new(const Mesh& mesh, const DooSabinBcNewParams& params) {
  doo_sabin_bc_new_params().check("doo-sabin-bc-new", params);
  const DenseMesh t = dense_view(mesh);
  const size_t N = t.nc;
  const double s = std::fabs(params.scale), lambda = params.length;
  // Vertices: [0,V) old; V+2k = R0(k) (inner point of old corner k), V+2k+1 = R1(k)
  // (inner point of the midpoint of edge k in k's face).
  CornerMeshInput out = begin_output(t, t.nv + 2 * N, size_t(t.nf) + N, 7 * N);
  std::vector<Vec3> poly, r;
  std::vector<Vec2> tpoly, tr;
  for (uint32_t f = 0; f < t.nf; ++f) {
    const uint32_t b = t.face_begin[f], n = t.degree(f);
    poly.resize(2 * n);
    for (uint32_t i = 0; i < n; ++i) {
      poly[2 * i] = t.p(b + i);
      poly[2 * i + 1] = (t.p(b + i) + t.p(b + (i + 1) % n)) * 0.5;
    }
    doo_sabin_mask(poly, r);
    Vec3 c;
    for (const Vec3& x : r) c += x;
    c /= double(r.size());
    for (uint32_t i = 0; i < 2 * n; ++i) out.positions[t.nv + 2 * size_t(b) + i] = c + (r[i] - c) * s;
    if (t.has_tex) {
      tpoly.resize(2 * n);
      for (uint32_t i = 0; i < n; ++i) {
        tpoly[2 * i] = t.tex[b + i];
        tpoly[2 * i + 1] = (t.tex[b + i] + t.tex[b + (i + 1) % n]) * 0.5;
      }
      doo_sabin_mask(tpoly, tr);
      Vec2 tc;
      for (const Vec2& x : tr) tc += x;
      tc = tc / double(tr.size());
      // Texture coordinates of the inner points are stored per output corner below.
      for (uint32_t i = 0; i < 2 * n; ++i) tpoly[i] = tc + (tr[i] - tc) * s;
      for (uint32_t i = 0; i < 2 * n; ++i) out.texcoords[2 * size_t(b) + i] = tpoly[i];
    }
  }
  // Old vertices: lambda p + (1 - lambda) mean of R0 over their corners.
  {
    std::vector<Vec3> sum(t.nv);
    std::vector<uint32_t> d(t.nv, 0);
    for (uint32_t k = 0; k < t.nc; ++k) {
      sum[t.vt[k]] += out.positions[t.nv + 2 * size_t(k)];
      ++d[t.vt[k]];
    }
    for (uint32_t v = 0; v < t.nv; ++v) out.positions[v] = t.pos[v] * lambda + sum[v] * ((1 - lambda) / d[v]);
  }
  // Inner faces [0,F): corners 2k (R0(k), side -> R1(k)) and 2k+1 (R1(k), side -> R0(nx k)).
  // Pentagon of corner k (face F+k), corners 2N+5k+{0..4} with j = mate(k):
  //   (R1(k), R0(k), v(k), R0(nx j), R1(j))
  const uint32_t P = uint32_t(2 * N);
  for (uint32_t k = 0; k < t.nc; ++k) {
    const uint32_t j = t.mt[k], nj = t.nx[j];
    const uint32_t o = P + 5 * k;
    out.corner_vertex[2 * k] = t.nv + 2 * k;
    out.corner_vertex[2 * k + 1] = t.nv + 2 * k + 1;
    out.corner_mate[2 * k] = o + 0;
    out.corner_mate[2 * k + 1] = P + 5 * j + 3;
    out.corner_vertex[o + 0] = t.nv + 2 * k + 1;
    out.corner_vertex[o + 1] = t.nv + 2 * k;
    out.corner_vertex[o + 2] = t.vt[k];
    out.corner_vertex[o + 3] = t.nv + 2 * nj;
    out.corner_vertex[o + 4] = t.nv + 2 * j + 1;
    out.corner_mate[o + 0] = 2 * k;
    out.corner_mate[o + 1] = P + 5 * t.next_around(k) + 2;
    out.corner_mate[o + 2] = P + 5 * t.prev_around(k) + 1;
    out.corner_mate[o + 3] = 2 * j + 1;
    out.corner_mate[o + 4] = P + 5 * j + 4;
    if (t.has_tex) {
      out.texcoords[o + 0] = out.texcoords[2 * k + 1];
      out.texcoords[o + 1] = out.texcoords[2 * k];
      out.texcoords[o + 2] = t.tex[k];
      out.texcoords[o + 3] = out.texcoords[2 * nj];
      out.texcoords[o + 4] = out.texcoords[2 * j + 1];
    }
  }
  for (uint32_t f = 0; f <= t.nf; ++f) out.face_offsets[f] = 2 * t.face_begin[f];
  for (uint32_t k = 1; k <= t.nc; ++k) out.face_offsets[t.nf + k] = P + 5 * k;
  if (t.has_face_attrs) {
    for (uint32_t f = 0; f < t.nf; ++f) out.face_parent[f] = f;
    for (uint32_t k = 0; k < t.nc; ++k) out.face_parent[t.nf + k] = t.fc[k];
  }
  return finish_output(std::move(out), t);
}

Mesh dome(const Mesh& mesh, const DomeParams& params) {
  dome_params().check("dome", params);
  const DenseMesh t = dense_view(mesh);
  const double h = params.height, sc = params.scale;
  const double steps[7][2] = {{0, 1.6 * sc},        {0.3 * h, 1.7 * sc},   {0.18 * h, 1.6 * sc}, {0.1 * h, 1.4 * sc},
                              {0.05 * h, 1.2 * sc}, {0.025 * h, 1.1 * sc}, {0.01 * h, 0.01 * sc}};
  const size_t N = t.nc;
  constexpr uint32_t kSplit = 4, kSteps = 7;
  // Vertices: [0,V) old, V+3e+(i-1) the i/4 point of edge e (from its primary side's
  // start), then per face f a block of 7 rings of 4n points: base + 7*4*off(f) + 4n*s + i.
  const size_t ring_base = size_t(t.nv) + 3 * size_t(t.ne);
  // Corners per face: 7 rings of 4n quads plus the cap, i.e. 4n*(28+1);
  // face f's block starts at 29*4*off(f).
  const size_t per = 4 * kSteps + 1;
  CornerMeshInput out = begin_output(t, ring_base + kSteps * kSplit * N,
                                     size_t(t.nf) * (kSteps * 0 + 1) + kSteps * kSplit * N, per * kSplit * N);
  for (uint32_t v = 0; v < t.nv; ++v) out.positions[v] = t.pos[v];
  for (uint32_t e = 0; e < t.ne; ++e) {
    const uint32_t k = t.edge_corner[e];
    for (uint32_t i = 1; i < kSplit; ++i)
      out.positions[t.nv + 3 * size_t(e) + i - 1] = lerp(t.p(k), t.p(t.mt[k]), double(i) / kSplit);
  }
  auto ring0_vertex = [&](uint32_t k, uint32_t i) -> uint32_t {  // point i/4 along side k
    if (i == 0) return t.vt[k];
    const uint32_t e = t.ed[k];
    return t.nv + 3 * e + (t.edge_corner[e] == k ? i - 1 : kSplit - i - 1);
  };
  std::vector<Vec3> ring, q, r;
  std::vector<Vec2> tring, tq2;
  std::vector<uint32_t> ring_ids;
  size_t face_out = 0;
  for (uint32_t f = 0; f < t.nf; ++f) {
    const uint32_t b = t.face_begin[f], n = t.degree(f), M = kSplit * n;
    ring.resize(M);
    ring_ids.resize(M);
    for (uint32_t c = 0; c < n; ++c)
      for (uint32_t i = 0; i < kSplit; ++i) {
        ring_ids[kSplit * c + i] = ring0_vertex(b + c, i);
        ring[kSplit * c + i] = out.positions[ring_ids[kSplit * c + i]];
      }
    if (t.has_tex) {
      tring.resize(M);
      for (uint32_t c = 0; c < n; ++c)
        for (uint32_t i = 0; i < kSplit; ++i)
          tring[kSplit * c + i] = t.tex[b + c] + (t.tex[t.nx[b + c]] - t.tex[b + c]) * (double(i) / kSplit);
    }
    const size_t vbase = ring_base + size_t(kSteps) * kSplit * b;
    const size_t cbase = per * kSplit * size_t(b);
    for (uint32_t s = 0; s < kSteps; ++s) {
      // One Doo-Sabin extrusion step (2.2, twist 0): offset by length * N, mask, scale.
      const Vec3 nrm = polygon_normal(ring);
      q.resize(M);
      for (uint32_t i = 0; i < M; ++i) q[i] = ring[i] + nrm * steps[s][0];
      doo_sabin_mask(q, r);
      Vec3 cen;
      for (const Vec3& x : r) cen += x;
      cen /= double(M);
      const double a = std::fabs(steps[s][1]);
      for (uint32_t i = 0; i < M; ++i) r[i] = cen + (r[i] - cen) * a;
      std::vector<Vec2> tnew;
      if (t.has_tex) {
        doo_sabin_mask(tring, tq2);
        Vec2 tc;
        for (const Vec2& x : tq2) tc += x;
        tc = tc / double(M);
        tnew.resize(M);
        for (uint32_t i = 0; i < M; ++i) tnew[i] = tc + (tq2[i] - tc) * a;
      }
      // Quads between ring s and s+1: (p^s_i, p^s_(i+1), p^(s+1)_(i+1), p^(s+1)_i).
      const size_t qb = cbase + 4 * size_t(M) * s;
      for (uint32_t i = 0; i < M; ++i) {
        const uint32_t i1 = (i + 1) % M, im = (i + M - 1) % M;
        const uint32_t up_i = uint32_t(vbase + size_t(M) * s + i), up_i1 = uint32_t(vbase + size_t(M) * s + i1);
        const size_t o = qb + 4 * size_t(i);
        out.corner_vertex[o + 0] = ring_ids[i];
        out.corner_vertex[o + 1] = ring_ids[i1];
        out.corner_vertex[o + 2] = up_i1;
        out.corner_vertex[o + 3] = up_i;
        if (s == 0) {
          // Along the split old edge: the side (c, i) pairs with (mate c, 3 - i) of the other face.
          const uint32_t c = i / kSplit, piece = i % kSplit;
          const uint32_t m = t.mt[b + c];
          const uint32_t mf = t.fc[m];
          const uint32_t mi = kSplit * (m - t.face_begin[mf]) + (kSplit - 1 - piece);
          out.corner_mate[o + 0] = uint32_t(per * kSplit * size_t(t.face_begin[mf]) + 4 * size_t(mi));
        } else {
          out.corner_mate[o + 0] = uint32_t(qb - 4 * size_t(M) + 4 * size_t(i) + 2);
        }
        out.corner_mate[o + 1] = uint32_t(qb + 4 * size_t(i1) + 3);
        out.corner_mate[o + 2] = s + 1 < kSteps ? uint32_t(qb + 4 * size_t(M) + 4 * size_t(i))
                                                : uint32_t(cbase + 4 * size_t(M) * kSteps + i);
        out.corner_mate[o + 3] = uint32_t(qb + 4 * size_t(im) + 1);
        if (t.has_tex) {
          out.texcoords[o + 0] = tring[i];
          out.texcoords[o + 1] = tring[i1];
          out.texcoords[o + 2] = tnew[i1];
          out.texcoords[o + 3] = tnew[i];
        }
      }
      for (uint32_t i = 0; i < M; ++i) {
        ring_ids[i] = uint32_t(vbase + size_t(M) * s + i);
        out.positions[ring_ids[i]] = r[i];
      }
      ring = r;
      if (t.has_tex) tring = tnew;
    }
    // Cap: ring 7, side p_i -> p_(i+1) pairs with the last quad ring's corner 2.
    const size_t cap = cbase + 4 * size_t(M) * kSteps;
    for (uint32_t i = 0; i < M; ++i) {
      out.corner_vertex[cap + i] = ring_ids[i];
      out.corner_mate[cap + i] = uint32_t(cbase + 4 * size_t(M) * (kSteps - 1) + 4 * size_t(i) + 2);
      if (t.has_tex) out.texcoords[cap + i] = tring[i];
    }
    // Faces of this block: the quads, then the cap.
    for (uint32_t i = 0; i < kSteps * M; ++i) {
      out.face_offsets[face_out + 1] = uint32_t(cbase + 4 * size_t(i) + 4);
      if (t.has_face_attrs) out.face_parent[face_out] = f;
      ++face_out;
    }
    out.face_offsets[face_out + 1] = uint32_t(cap + M);
    if (t.has_face_attrs) out.face_parent[face_out] = f;
    ++face_out;
  }
  return finish_output(std::move(out), t);
}

}  // namespace topmod
