#include "io/write_common.h"

namespace topmod::io_detail {

VertexNumbers::VertexNumbers(const Mesh& m) {
  if (m.num_vertices() == m.vertex_capacity()) return;
  table_.assign(m.vertex_capacity(), Mesh::kNone);
  uint32_t n = 0;
  for (VertexId v : m.vertices()) table_[v.idx] = n++;
}

ExactnessReport exactness_report(const Mesh& m) {
  ExactnessReport r;
  for (FaceId f : m.faces()) {
    if (m.is_point_sphere(f)) ++r.point_spheres;
    else if (m.degree(f) == 2 && !m.is_boundary(f)) ++r.two_gons;
  }
  // Around each vertex every edge shows up once (a self-loop twice): a neighbour met
  // twice is a multi-edge. Counted from the lower-numbered end only.
  std::vector<uint32_t> mark(m.vertex_capacity(), Mesh::kNone);
  for (VertexId v : m.vertices()) {
    if (m.is_point_sphere(v)) continue;
    for (CornerId c : m.vertex_corners(v)) {
      const VertexId w = m.vertex(m.next(c));
      if (w == v) {
        ++r.self_loops;  // both of its sides start here: counted twice, halved below
        continue;
      }
      if (mark[w.idx] == v.idx) {
        if (v.idx < w.idx) ++r.multi_edges;
      } else {
        mark[w.idx] = v.idx;
      }
    }
  }
  r.self_loops /= 2;
  return r;
}

void add_exactness_warnings(const Mesh& m, const char* format, std::vector<std::string>& warnings) {
  const ExactnessReport r = exactness_report(m);
  std::string what;
  auto add = [&](size_t n, const char* one, const char* many) {
    if (!n) return;
    if (!what.empty()) what += ", ";
    what += std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(r.point_spheres, "point-sphere", "point-spheres");
  add(r.two_gons, "2-gon", "2-gons");
  add(r.self_loops, "self-loop", "self-loops");
  add(r.multi_edges, "multi-edge", "multi-edges");
  if (what.empty()) return;
  warnings.push_back(std::string(format) + " cannot hold this mesh exactly (" + what +
                     "): reading the file back drops or refuses them; save as .dlfl to keep them");
}

}  // namespace topmod::io_detail
