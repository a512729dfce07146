#include "remesh/truncation.h"

#include "remesh/remesh_common.h"

namespace topmod {

// Face faces [0,F): for input corner k, corners 2k at a_k (the point on edge k near
// vertex(k), side a_k -> a_(mate k) along the old edge; mate 2 mate(k)) and 2k+1 at
// a_(mate k) (side -> a_(nx k), the cut of corner nx k; mate VF(nx k)).
// Vertex faces F+v: VF(c) at a_c for every corner c at v in rotation order, side
// a_c -> a_(next_around c).
Mesh vertex_truncation(const Mesh& mesh, const VertexTruncationParams& params) {
  vertex_truncation_params().check("vertex-truncation", params);
  const DenseMesh t = dense_view(mesh);
  if (params.offset == 0.0) return mesh;
  if (params.offset == 0.5) return simplest(mesh);
  const double o = params.offset;
  const size_t N = t.nc;
  const VertexBlocks b = vertex_blocks(t, true);
  CornerMeshInput out = begin_output(t, N, size_t(t.nf) + t.nv, 3 * N);
  auto vf = [&](uint32_t c) { return uint32_t(2 * N + b.offset[t.vt[c]] + b.position[c]); };
  for (uint32_t k = 0; k < t.nc; ++k) {
    const uint32_t m = t.mt[k], nx = t.nx[k];
    out.positions[k] = lerp(t.p(k), t.p(nx), o);
    out.corner_vertex[2 * k] = k;
    out.corner_mate[2 * k] = 2 * m;
    out.corner_vertex[2 * k + 1] = m;
    out.corner_mate[2 * k + 1] = vf(nx);
    out.corner_vertex[vf(nx)] = nx;
    out.corner_mate[vf(nx)] = 2 * k + 1;
    if (t.has_tex) {
      const Vec2 a = t.tex[k], c = t.tex[nx];
      out.texcoords[2 * k] = a + (c - a) * o;
      out.texcoords[2 * k + 1] = c + (a - c) * o;
      out.texcoords[vf(nx)] = c + (t.tex[t.nx[nx]] - c) * o;
    }
  }
  for (uint32_t f = 0; f <= t.nf; ++f) out.face_offsets[f] = 2 * t.face_begin[f];
  for (uint32_t v = 1; v <= t.nv; ++v) out.face_offsets[t.nf + v] = uint32_t(2 * N + b.offset[v]);
  if (t.has_face_attrs) {
    for (uint32_t f = 0; f < t.nf; ++f) out.face_parent[f] = f;
    for (uint32_t v = 0; v < t.nv; ++v) out.face_parent[t.nf + v] = t.vertex_parent(v);
  }
  return finish_output(std::move(out), t);
}

// Face faces [0,F): corner k at m(e(k)), side -> m(e(nx k)) (mate VF(nx k)).
// Vertex faces F+v: VF(c) at m(e(c)) for every corner c at v in rotation order, side
// m(e(c)) -> m(e(next_around c)).
Mesh simplest(const Mesh& mesh) {
  const DenseMesh t = dense_view(mesh);
  const size_t N = t.nc;
  const VertexBlocks b = vertex_blocks(t, true);
  CornerMeshInput out = begin_output(t, t.ne, size_t(t.nf) + t.nv, 2 * N);
  for (uint32_t e = 0; e < t.ne; ++e) {
    const uint32_t k = t.edge_corner[e];
    out.positions[e] = (t.p(k) + t.p(t.mt[k])) * 0.5;
  }
  auto vf = [&](uint32_t c) { return uint32_t(N + b.offset[t.vt[c]] + b.position[c]); };
  for (uint32_t k = 0; k < t.nc; ++k) {
    const uint32_t nx = t.nx[k];
    out.corner_vertex[k] = t.ed[k];
    out.corner_mate[k] = vf(nx);
    out.corner_vertex[vf(nx)] = t.ed[nx];
    out.corner_mate[vf(nx)] = k;
    if (t.has_tex) {
      out.texcoords[k] = (t.tex[k] + t.tex[nx]) * 0.5;
      out.texcoords[vf(nx)] = (t.tex[nx] + t.tex[t.nx[nx]]) * 0.5;
    }
  }
  for (uint32_t f = 0; f <= t.nf; ++f) out.face_offsets[f] = t.face_begin[f];
  for (uint32_t v = 1; v <= t.nv; ++v) out.face_offsets[t.nf + v] = uint32_t(N + b.offset[v]);
  if (t.has_face_attrs) {
    for (uint32_t f = 0; f < t.nf; ++f) out.face_parent[f] = f;
    for (uint32_t v = 0; v < t.nv; ++v) out.face_parent[t.nf + v] = t.vertex_parent(v);
  }
  return finish_output(std::move(out), t);
}

}  // namespace topmod
