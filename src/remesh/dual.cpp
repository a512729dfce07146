#include "remesh/dual.h"

#include "remesh/remesh_common.h"

namespace topmod {

namespace {

// Direct construction. Input corner k (at vertex v, in face f) becomes the dual corner
// at vertex C(f) in the dual face of v. Walking the corners around v with the rotation
// (next_around) orders the dual face counter-clockwise seen from outside. The side from
// dual corner k runs C(f) -> C(h), h the face across the edge entering k in f (pv k,
// from u to v); the side back lies in the dual face of u, at the corner of u in h,
// nx(mate(pv k)) = nx(next_around(k)).
Mesh dual_direct(const Mesh& mesh) {
  const Topology t = make_topology(mesh, "dual");
  const VertexBlocks b = vertex_blocks(t, /*forward=*/true);
  CornerMeshInput out = begin_output(t, t.F, t.V, t.N);
  out.positions = face_centroids(t);
  for (uint32_t v = 0; v <= t.V; ++v) out.face_offsets[v] = b.offset[v];
  auto dual_corner = [&](uint32_t k) { return b.offset[t.corner_vertex[k]] + b.position[k]; };
  for (uint32_t k = 0; k < t.N; ++k) {
    const uint32_t d = dual_corner(k);
    out.corner_vertex[d] = t.corner_face[k];
    out.corner_mate[d] = dual_corner(t.next(t.next_around(k)));
  }
  if (t.has_texcoords()) {
    const std::vector<Vec2> tc = face_texcoord_centroids(t);
    for (uint32_t k = 0; k < t.N; ++k) out.texcoords[dual_corner(k)] = tc[t.corner_face[k]];
  }
  if (!t.face_material.empty())
    for (uint32_t v = 0; v < t.V; ++v) out.face_materials[v] = t.face_material[t.corner_face[t.vertex_corner[v]]];
  return build_corner_mesh(std::move(out), false);
}

}  // namespace

Mesh dual(const Mesh& mesh, const DualParams& params) {
  if (params.fast) return dual_direct(mesh);
  return dual_direct(mesh);
}

}  // namespace topmod
