#include "remesh/dual.h"

#include "remesh/holes.h"
#include "remesh/remesh_common.h"
#include "remesh/step_progress.h"
#include "remesh/subdivision.h"

namespace topmod {

namespace {

// Direct construction. Input corner k (at vertex v, in face f) becomes the dual corner
// at vertex C(f) in the dual face of v. Walking the corners around v with the rotation
// (next_around) orders the dual face counter-clockwise seen from outside. The side from
// dual corner k runs C(f) -> C(h), h the face across the edge entering k in f (pv k,
// from u to v); the side back lies in the dual face of u, at the corner of u in h,
// nx(mate(pv k)) = nx(next_around(k)).
Mesh dual_direct(const Mesh& mesh) {
  const DenseMesh t = dense_view(mesh);
  const VertexBlocks b = vertex_blocks(t, /*forward=*/true);
  CornerMeshInput out = begin_output(t, t.nf, t.nv, t.nc);
  out.positions = face_centroids(t);
  for (uint32_t v = 0; v <= t.nv; ++v) out.face_offsets[v] = b.offset[v];
  auto dual_corner = [&](uint32_t k) { return b.offset[t.vt[k]] + b.position[k]; };
  for (uint32_t k = 0; k < t.nc; ++k) {
    const uint32_t d = dual_corner(k);
    out.corner_vertex[d] = t.fc[k];
    out.corner_mate[d] = dual_corner(t.nx[t.next_around(k)]);
  }
  if (t.has_tex) {
    const std::vector<Vec2> tc = face_texcoord_centroids(t);
    for (uint32_t k = 0; k < t.nc; ++k) out.texcoords[dual_corner(k)] = tc[t.fc[k]];
  }
  if (t.has_face_attrs)
    for (uint32_t v = 0; v < t.nv; ++v) out.face_parent[v] = t.fc[t.vertex_corner[v]];
  return finish_output(std::move(out), t);
}

// True when some component is one lone edge between two valence-1 vertices: its dual is
// a lone self-loop between two 1-gons, which the core operators cannot make from the
// intermediate mesh of the accurate method (its 2-gon of two edge halves has no two
// distinct corners at one end to join).
bool has_lone_edge(const Mesh& m) {
  for (EdgeId e : m.edges()) {
    const CornerId c = m.side(e, 0), d = m.side(e, 1);
    if (m.next(c) == d && m.next(d) == c) return true;
  }
  return false;
}

// Removes the valence-2 vertex v by joining its two neighbours across one of its faces,
// then deleting its two edges (the chord takes their place):
//
//     p --- v --- q          p --- v --- q            p ---------- q
//                    ->       \_________/      ->
//                            (chord p-q in the face of v's corner)
//
// p and q may be the same vertex (then the chord is a self-loop) but must be different
// corners of the face; when they are not, the face on v's other side is used.
// `owner` (per face slot) follows the faces: the face that held the chord's corners
// keeps its slot; the face across may move to another slot.
void dissolve_valence2(Mesh& m, VertexId v, std::vector<uint32_t>& owner) {
  CornerId c = m.corner(v);
  if (m.prev(c) == m.next(c)) c = m.next_around_vertex(c);
  const CornerId p = m.prev(c), q = m.next(c);
  const EdgeId e1 = m.edge(c), e2 = m.edge(p);
  const uint32_t owner_across = owner[m.face(m.next_around_vertex(c)).idx];
  m.insert_edge(p, q);
  m.delete_edge(e1, false);
  const DeleteEdgeResult r = m.delete_edge(e2, true);
  const FaceId across = m.is_alive(r.face) ? r.face : r.other_face;
  if (owner.size() < m.face_capacity()) owner.resize(m.face_capacity(), Mesh::kNone);
  owner[across.idx] = owner_across;
}

// The faces of a mesh renumbered so that face i is the one with owner i (a renumbering
// through the corner builder: the connectivity is unchanged). Vertices keep their numbers.
Mesh faces_in_owner_order(const Mesh& m, const std::vector<uint32_t>& owner) {
  std::vector<FaceId> order(m.num_faces());
  for (FaceId f : m.faces()) order[owner[f.idx]] = f;
  CornerMeshInput out;
  out.positions = m.positions();
  out.corner_vertex.reserve(m.num_corners());
  std::vector<uint32_t> index(m.corner_capacity(), Mesh::kNone);
  for (FaceId f : order) {
    for (CornerId c : m.face_corners(f)) {
      index[c.idx] = uint32_t(out.corner_vertex.size());
      out.corner_vertex.push_back(m.vertex(c).idx);
      if (m.has_texcoords()) out.texcoords.push_back(m.texcoord(c));
    }
    out.face_offsets.push_back(uint32_t(out.corner_vertex.size()));
    if (m.has_face_attributes()) out.face_parent.push_back(f.idx);
  }
  if (m.has_face_attributes()) out.parent_mesh = &m;
  out.corner_mate.reserve(m.num_corners());
  for (FaceId f : order)
    for (CornerId c : m.face_corners(f)) out.corner_mate.push_back(index[m.mate(c).idx]);
  return build_corner_mesh(std::move(out), false);
}

// The accurate method of operators.md 0.5, with the core operators only:
//
//     +-------+-------+          +---m---+---m---+          . - - - . - - - .
//     |       |       |          |   |   |   |   |          |   |   |   |   |
//     |   f   |   g   |    ->    m---c---m---c---m    ->    . --c-------c-- .
//     |       |       |          |   |   |   |   |          |   |   |   |   |
//     +-------v-------+          +---m---v---m---+          . - | - . - | - .
//   (input)                     (linear vertex insertion)  (edges at old vertices
//                                                            deleted, edge points m
//                                                            dissolved)
// The dual face of old vertex v is then given number v, as the direct method numbers it.
Mesh dual_accurate(const Mesh& mesh) {
  Mesh compacted;
  const RecordView in = record_view(mesh, compacted, "dual");  // no point-spheres here (see dual())
  if (in.N == 0) return Mesh();
  if (has_lone_edge(mesh)) return dual_direct(mesh);
  const uint32_t V = in.V, E = in.E;
  // Old vertices [0,V), edge points [V,V+E), face points after; the quad of input corner
  // k has its corner 4k+2 at the face point (linear_vertex_insertion's numbering).
  Mesh m = [&] {
    StepProgressPart part(0, 0.1);
    return linear_vertex_insertion(mesh);
  }();
  std::vector<EdgeId> doomed;
  for (EdgeId e : m.edges())
    if (m.edge_vertex(e, 0).idx < V || m.edge_vertex(e, 1).idx < V) doomed.push_back(e);
  for (size_t i = 0; i < doomed.size(); ++i) {
    step_progress(i, doomed.size(), 0.1, 0.8);
    m.delete_edge(doomed[i], true);
  }
  // Corners at face points survive the deletions: 4k+2 now lies in the face of vertex(k).
  std::vector<uint32_t> owner(m.face_capacity(), Mesh::kNone);
  for (uint32_t v = 0; v < V; ++v) owner[m.face(CornerId(4 * in.vc[v] + 2)).idx] = v;
  for (uint32_t x = V; x < V + E; ++x) {
    step_progress(x - V, E, 0.8, 1);
    dissolve_valence2(m, VertexId(x), owner);
  }
  const Mesh::CompactMap map = m.compact();
  std::vector<uint32_t> compact_owner(m.num_faces());
  std::vector<uint8_t> seen(V, 0);
  for (uint32_t f = 0; f < map.faces.size(); ++f) {
    if (map.faces[f] == Mesh::kNone) continue;
    if (owner[f] >= V || seen[owner[f]]++) return m;  // not expected: keep the operators' order
    compact_owner[map.faces[f]] = owner[f];
  }
  return faces_in_owner_order(m, compact_owner);
}

}  // namespace

Mesh dual(const Mesh& mesh, const DualParams& params) {
  // A hole's dual would be a vertex: the dual of an open mesh is closed.
  refuse_open_mesh(mesh, "dual", "the dual of a hole would be a vertex, closing it; fill or close the holes first");
  if (params.fast) return dual_direct(mesh);
  // A point-sphere is its own dual (V = F = 1, E = 0): set aside and put back unchanged.
  return around_point_spheres(mesh, dual_accurate);
}

}  // namespace topmod
