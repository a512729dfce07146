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

Mesh genus3_mesh() {
  // A 3 x 7 grid of unit cells on two layers; cells (1,1), (1,3), (1,5) are holes.
  const int nx = 3, ny = 7;
  auto hole = [](int i, int j) { return i == 1 && (j == 1 || j == 3 || j == 5); };
  auto id = [&](int i, int j, int layer) { return uint32_t(layer * (nx + 1) * (ny + 1) + i * (ny + 1) + j); };
  std::vector<Vec3> pos;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i <= nx; ++i)
      for (int j = 0; j <= ny; ++j) pos.push_back({double(i), double(j), double(layer)});
  PolygonMeshInput in;
  in.positions = pos;
  auto solid = [&](int i, int j) { return i >= 0 && i < nx && j >= 0 && j < ny && !hole(i, j); };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      if (!solid(i, j)) continue;
      in.add_face({id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)});  // top, CCW from +z
      in.add_face({id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)});  // bottom
      // A wall on every side of a solid cell that borders a hole or the outside, wound
      // so that its edge along the top runs opposite to the top face's.
      const int di[4] = {0, 1, 0, -1}, dj[4] = {-1, 0, 1, 0};
      const uint32_t a[4][2] = {{id(i, j, 1), id(i + 1, j, 1)},
                                {id(i + 1, j, 1), id(i + 1, j + 1, 1)},
                                {id(i + 1, j + 1, 1), id(i, j + 1, 1)},
                                {id(i, j + 1, 1), id(i, j, 1)}};
      for (int s = 0; s < 4; ++s) {
        if (solid(i + di[s], j + dj[s])) continue;
        const uint32_t u = a[s][0], w = a[s][1];
        const uint32_t off = uint32_t((nx + 1) * (ny + 1));
        in.add_face({w, u, u - off, w - off});
      }
    }
  return build_polygon_mesh(in);
}

Mesh prism_mesh(int n, double r, double h) {
  std::vector<Vec3> p;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i < n; ++i)
      p.push_back({r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), layer ? h : 0.0});
  std::vector<std::vector<uint32_t>> f(2);
  for (int i = n - 1; i >= 0; --i) f[0].push_back(uint32_t(i));
  for (int i = 0; i < n; ++i) f[1].push_back(uint32_t(n + i));
  for (int i = 0; i < n; ++i) {
    const uint32_t a = uint32_t(i), b = uint32_t((i + 1) % n);
    f.push_back({a, b, b + uint32_t(n), a + uint32_t(n)});
  }
  return make_mesh(p, f);
}

Mesh digon_cube_mesh() {
  Mesh m = cube_mesh();
  const FaceId f = face_by_rank(m, 0);
  const CornerId c = m.first_corner(f);
  m.insert_edge(c, m.next(c));
  return m;
}

Mesh copies(const Mesh& piece, int n, const Vec3& offset) {
  PolygonMeshInput in;
  for (int k = 0; k < n; ++k)
    for (VertexId v : piece.vertices()) in.positions.push_back(piece.position(v) + offset * double(k));
  for (int k = 0; k < n; ++k)
    for (FaceId f : piece.faces()) {
      std::vector<uint32_t> vs;
      for (CornerId c : piece.face_corners(f)) vs.push_back(piece.vertex(c).idx + uint32_t(piece.num_vertices() * k));
      in.add_face(vs.begin(), vs.end());
    }
  return build_polygon_mesh(in);
}

Mesh one_vertex_torus() {
  CornerMeshInput in;
  in.positions = {{0, 0, 0}};
  in.face_offsets = {0, 4};
  in.corner_vertex = {0, 0, 0, 0};
  in.corner_mate = {2, 3, 0, 1};
  return build_corner_mesh(in);
}

MeshArrays mesh_arrays_of(const Mesh& m) {
  MeshArrays a(m.num_vertices(), m.num_faces(), m.num_corners());
  a.begin_corners();
  const auto& cr = m.corner_records();
  for (uint32_t c = 0; c < cr.size(); ++c) {
    const Mesh::CornerRecord& r = cr[c];
    if (record_has_mate(r))
      a.set_corner(c, r.vertex, r.face, r.next, r.prev, record_mate(r), record_is_primary(r));
    else
      a.set_point_sphere_corner(c, r.vertex, r.face);
  }
  a.begin_faces();
  for (uint32_t f = 0; f < m.num_faces(); ++f) a.set_face(f, m.face_records()[f].first, m.face_records()[f].size);
  a.begin_vertex_corners();
  for (uint32_t v = 0; v < m.num_vertices(); ++v) a.set_vertex_corner(v, m.vertex_corner_records()[v]);
  a.positions = m.positions();
  if (m.has_texcoords()) a.texcoords = m.texcoord_records();
  if (m.has_materials()) {
    a.face_materials = m.face_material_records();
    a.material_names = m.material_names();
  }
  return a;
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
