#include "remesh/holes.h"

#include <vector>

namespace topmod {

size_t count_holes(const Mesh& m) {
  if (!m.has_boundary_marks()) return 0;
  size_t n = 0;
  for (FaceId f : m.faces())
    if (m.is_boundary(f)) ++n;
  return n;
}

namespace {

bool both_sides_boundary(const Mesh& m, EdgeId e) {
  return m.is_boundary(m.face(m.side(e, 0))) && m.is_boundary(m.face(m.side(e, 1)));
}

// Whether every corner at v lies in a boundary face.
bool only_in_holes(const Mesh& m, VertexId v) {
  for (CornerId c : m.vertex_corners(v))
    if (!m.is_boundary(m.face(c))) return false;
  return true;
}

}  // namespace

void rejoin_holes(Mesh& m) {
  if (count_holes(m) == 0) return;
  bool changed = false;
  // Merge neighbouring boundary faces. Deleting an edge frees at most its own slot and a
  // point-sphere's, so the walk over edge slots stays valid.
  for (EdgeId e : m.edges())
    if (both_sides_boundary(m, e) && m.face(m.side(e, 0)) != m.face(m.side(e, 1))) {
      m.delete_edge(e);
      changed = true;
    }
  // What is left inside a hole are trees of edges hanging from its rim (a face point and
  // its last spoke, the edge points of an edge between two holes): remove them from their
  // tips, a vertex at a time, until none is left.
  for (bool again = true; again;) {
    again = false;
    for (VertexId v : m.vertices()) {
      if (m.is_point_sphere(v) || m.valence(v) != 1 || !only_in_holes(m, v)) continue;
      m.delete_edge(m.edge(m.corner(v)));  // cleanup removes v, a point-sphere now
      changed = again = true;
    }
  }
  if (changed) m.compact();
}

std::string holes_text(size_t holes) { return std::to_string(holes) + (holes == 1 ? " hole" : " holes"); }

OpenMeshRefusal::OpenMeshRefusal(const std::string& scheme, size_t holes, std::string reason)
    : InvalidInput(scheme + ": the mesh is open (" + holes_text(holes) + "); " + reason), why(std::move(reason)) {}

void refuse_open_mesh(const Mesh& m, const std::string& scheme, const std::string& why) {
  const size_t holes = count_holes(m);
  if (holes != 0) throw OpenMeshRefusal(scheme, holes, why);
}

}  // namespace topmod
