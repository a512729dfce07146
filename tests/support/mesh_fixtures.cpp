#include "support/mesh_fixtures.h"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace topmod::testing {

Mesh make_mesh(const std::vector<Vec3>& positions, const std::vector<std::vector<uint32_t>>& faces) {
  PolygonMeshInput in;
  in.positions = positions;
  for (const auto& f : faces) in.add_face(f.begin(), f.end());
  return build_polygon_mesh(in);
}

Mesh cube_mesh() {
  return make_mesh({{1, 1, 1}, {1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}},
                   {{0, 1, 2, 3}, {4, 5, 1, 0}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}, {7, 6, 5, 4}});
}

Mesh tetrahedron_mesh() {
  return make_mesh({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
}

Mesh torus_mesh(int n, int m, double R, double r) {
  std::vector<Vec3> pos;
  std::vector<std::vector<uint32_t>> faces;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      pos.push_back({(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)});
    }
  auto id = [&](int i, int j) { return uint32_t(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return make_mesh(pos, faces);
}

Counts counts(const Mesh& m) {
  MeshStats s = compute_stats(m);
  return {long(s.vertices), long(s.edges), long(s.faces), long(s.components), s.genus};
}

std::ostream& operator<<(std::ostream& o, const Counts& c) {
  return o << "V=" << c.V << " E=" << c.E << " F=" << c.F << " components=" << c.components << " genus=" << c.genus;
}

std::vector<std::vector<uint32_t>> corner_cycles(const Mesh& m) {
  std::vector<std::vector<uint32_t>> out;
  for (FaceId f : m.faces()) {
    std::vector<uint32_t> cyc;
    for (CornerId c : m.face_corners(f)) cyc.push_back(c.idx);
    std::rotate(cyc.begin(), std::min_element(cyc.begin(), cyc.end()), cyc.end());
    out.push_back(cyc);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string asset(const std::string& name) { return std::string(TOPMOD_ASSETS_DIR) + "/" + name; }

}  // namespace topmod::testing
