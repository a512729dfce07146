#include "dlfl/stats.h"

#include <numeric>

namespace topmod {

namespace {
uint32_t find_root(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}  // namespace

size_t label_components(const Mesh& mesh, std::vector<uint32_t>& vertex_component) {
  const size_t nv = mesh.vertex_capacity();
  std::vector<uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto& cr = mesh.corner_records();
  for (uint32_t c = 0; c < cr.size(); ++c) {
    if (cr[c].face == Mesh::kNone) continue;
    uint32_t a = find_root(parent, cr[c].vertex), b = find_root(parent, cr[cr[c].next].vertex);
    if (a != b) parent[a < b ? b : a] = a < b ? a : b;
  }
  vertex_component.assign(nv, Mesh::kNone);
  std::vector<uint32_t> root_label(nv, Mesh::kNone);
  uint32_t n = 0;
  for (VertexId v : mesh.vertices()) {
    uint32_t r = find_root(parent, v.idx);
    if (root_label[r] == Mesh::kNone) root_label[r] = n++;
    vertex_component[v.idx] = root_label[r];
  }
  return n;
}

std::vector<ComponentStats> component_stats(const Mesh& mesh) {
  std::vector<uint32_t> comp;
  const size_t n = label_components(mesh, comp);
  std::vector<ComponentStats> cs(n);
  for (VertexId v : mesh.vertices()) ++cs[comp[v.idx]].vertices;
  for (EdgeId e : mesh.edges()) ++cs[comp[mesh.edge_vertex(e, 0).idx]].edges;
  for (FaceId f : mesh.faces()) ++cs[comp[mesh.vertex(mesh.first_corner(f)).idx]].faces;
  return cs;
}

long genus(const Mesh& mesh) {
  long g = 0;
  for (const ComponentStats& c : component_stats(mesh)) g += c.genus();
  return g;
}

MeshStats compute_stats(const Mesh& mesh) {
  MeshStats s;
  s.vertices = mesh.num_vertices();
  s.edges = mesh.num_edges();
  s.faces = mesh.num_faces();
  s.corners = mesh.num_corners();
  s.euler = long(s.vertices) - long(s.edges) + long(s.faces);
  for (const ComponentStats& c : component_stats(mesh)) {
    s.component_genus.push_back(c.genus());
    s.genus += c.genus();
  }
  s.components = s.component_genus.size();
  for (FaceId f : mesh.faces()) {
    if (mesh.is_point_sphere(f)) {
      ++s.point_spheres;
      continue;  // a point-sphere has no degree worth counting as a polygon
    }
    ++s.face_degrees[mesh.degree(f)];
    if (mesh.is_boundary(f)) ++s.boundary_faces;
  }
  // Valence = corners at the vertex, counted in one pass over the corners.
  std::vector<uint32_t> val(mesh.vertex_capacity(), 0);
  for (CornerId c : mesh.corners())
    if (mesh.mate(c).valid()) ++val[mesh.vertex(c).idx];
  for (VertexId v : mesh.vertices())
    if (!mesh.is_point_sphere(v)) ++s.valences[val[v.idx]];
  return s;
}

}  // namespace topmod
