// The triangles glTF and STL export write for a face are those the renderer draws
// (dlfl/geometry.h): concave faces (an L, a star) come back as d-2 triangles inside the
// polygon that add up to its area, where the fan from the first corner would reach
// outside it; convex faces are still the fan, byte for byte as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>

#include "dlfl/geometry.h"
#include "export_test_tools.h"
#include "io/export.h"

namespace topmod {
namespace {

using namespace testing;

using Outline = std::vector<std::pair<double, double>>;

// A prism of height 1 over a counter-clockwise outline in the xy plane: the outline at
// z = 1 (face 0, its first corner the outline's first point), reversed at z = 0 (face 1),
// quads around.
Mesh prism_over(const Outline& outline) {
  const uint32_t d = uint32_t(outline.size());
  std::vector<Vec3> pos;
  for (auto [x, y] : outline) pos.push_back({x, y, 1});
  for (auto [x, y] : outline) pos.push_back({x, y, 0});
  std::vector<std::vector<uint32_t>> faces(2);
  for (uint32_t i = 0; i < d; ++i) faces[0].push_back(i);
  for (uint32_t i = d; i-- > 0;) faces[1].push_back(d + i);
  for (uint32_t i = 0; i < d; ++i) faces.push_back({i, d + i, d + (i + 1) % d, (i + 1) % d});
  return make_mesh(pos, faces);
}

// From its far corner (2, 0), the L's fan triangle ((2,0), (1,2), (0,2)) covers the notch.
Outline l_outline() { return {{2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}}; }

// Five points, from the tip (1, 0): most fan triangles leave the star.
Outline star_outline() {
  Outline o;
  for (int i = 0; i < 10; ++i) {
    const double a = std::numbers::pi * i / 5, r = i % 2 ? 0.4 : 1.0;
    o.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return o;
}

Outline heptagon_outline() {
  Outline o;
  for (int i = 0; i < 7; ++i)
    o.push_back({std::cos(2 * std::numbers::pi * i / 7), std::sin(2 * std::numbers::pi * i / 7)});
  return o;
}

bool inside(const Outline& p, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].second > y) != (p[j].second > y) &&
        x < (p[j].first - p[i].first) * (y - p[i].second) / (p[j].second - p[i].second) + p[i].first)
      in = !in;
  return in;
}

double outline_area(const Outline& p) {
  double a = 0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].first * p[i].second - p[i].first * p[j].second;
  return a / 2;
}

using Tri = std::array<Vec3, 3>;

// Checks triangles in the plane z = `z` as a triangulation of `outline` (seen from +z
// when `up`, else from -z): d-2 of them, each wound like the face, inside the polygon
// (its centroid and the midpoints of its sides), their areas adding up to its area.
void expect_triangulates(const Outline& outline, const std::vector<Tri>& tris, double z, bool up, double tol) {
  ASSERT_EQ(tris.size(), outline.size() - 2);
  double sum = 0;
  for (const Tri& t : tris) {
    for (const Vec3& p : t) EXPECT_NEAR(p.z, z, tol);
    const double a = 0.5 * cross(t[1] - t[0], t[2] - t[0]).z * (up ? 1 : -1);
    EXPECT_GT(a, 0) << "a triangle wound against its face";
    sum += a;
    const Vec3 c = (t[0] + t[1] + t[2]) / 3.0;
    EXPECT_TRUE(inside(outline, c.x, c.y)) << "triangle centroid outside the polygon: " << c.x << ", " << c.y;
    for (int k = 0; k < 3; ++k) {
      // Just inside the triangle: a side that is a polygon edge has its midpoint on the
      // boundary.
      const Vec3 m = (t[size_t(k)] + t[size_t((k + 1) % 3)]) / 2.0 * (1 - 1e-3) + c * 1e-3;
      EXPECT_TRUE(inside(outline, m.x, m.y)) << "a triangle side runs outside the polygon";
    }
  }
  EXPECT_NEAR(sum, outline_area(outline), 1e-5 * outline_area(outline));
}

// The triangles of one face: the STL facets or the read-back glTF faces in the plane z.
std::vector<Tri> in_plane(const std::vector<Tri>& all, double z) {
  std::vector<Tri> out;
  for (const Tri& t : all)
    if (std::abs(t[0].z - z) < 1e-6 && std::abs(t[1].z - z) < 1e-6 && std::abs(t[2].z - z) < 1e-6) out.push_back(t);
  return out;
}

// A triangle as a key independent of where it starts (positions rounded to floats, as
// both formats store them), for comparing sets.
using TriKey = std::array<std::array<float, 3>, 3>;
TriKey key(const Tri& t) {
  TriKey k;
  for (size_t i = 0; i < 3; ++i) k[i] = {float(t[i].x), float(t[i].y), float(t[i].z)};
  std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end());  // keeps the winding
  return k;
}

// What every face of `m` should export as: triangulate_polygon of its positions.
std::multiset<TriKey> expected_triangles(const Mesh& m) {
  std::multiset<TriKey> out;
  std::vector<LocalTriangle> local;
  for (FaceId f : m.faces()) {
    const auto p = face_positions(m, f);
    triangulate_polygon(p, local);
    for (const LocalTriangle& t : local) out.insert(key({p[t[0]], p[t[1]], p[t[2]]}));
  }
  return out;
}

std::vector<Tri> stl_triangles(const Mesh& m, bool ascii) {
  std::vector<Tri> out;
  // Y-up: the triangles in the mesh's own axes.
  for (const StlTriangle& s : read_stl_triangles(write_stl_bytes(m, ascii, nullptr, UpAxis::y), "m.stl"))
    out.push_back({s.p[0], s.p[1], s.p[2]});
  return out;
}

std::vector<Tri> gltf_triangles(const Mesh& m, bool binary) {
  const ReadResult r = read_gltf_bytes(write_gltf_bytes(m, {}, binary, ""), binary ? "m.glb" : "m.gltf", "");
  EXPECT_VALID(r.mesh);
  std::vector<Tri> out;
  for (FaceId f : r.mesh.faces()) {
    const auto p = face_positions(r.mesh, f);
    EXPECT_EQ(p.size(), 3u);
    if (p.size() == 3) out.push_back({p[0], p[1], p[2]});
  }
  return out;
}

TEST(ExportTriangulation, TheFanOfTheseConcaveFacesWouldLeaveThem) {
  // Without this the tests below would not tell ear clipping from the fan.
  for (const Outline& o : {l_outline(), star_outline()}) {
    int outside = 0;
    for (size_t i = 1; i + 1 < o.size(); ++i) {
      const double cx = (o[0].first + o[i].first + o[i + 1].first) / 3;
      const double cy = (o[0].second + o[i].second + o[i + 1].second) / 3;
      outside += inside(o, cx, cy) ? 0 : 1;
    }
    EXPECT_GT(outside, 0);
  }
}

TEST(ExportTriangulation, StlWritesConcaveFacesAsTheirOwnTriangles) {
  for (const Outline& o : {l_outline(), star_outline()}) {
    const Mesh m = prism_over(o);
    ASSERT_VALID(m);
    for (bool ascii : {false, true}) {
      SCOPED_TRACE(std::to_string(o.size()) + (ascii ? " points, ascii" : " points, binary"));
      const std::vector<Tri> tris = stl_triangles(m, ascii);
      ASSERT_EQ(tris.size(), 2 * (o.size() - 2) + 2 * o.size());  // two caps, d quads
      expect_triangulates(o, in_plane(tris, 1), 1, true, 1e-6);
      expect_triangulates(o, in_plane(tris, 0), 0, false, 1e-6);
      std::multiset<TriKey> got;
      for (const Tri& t : tris) got.insert(key(t));
      EXPECT_EQ(got, expected_triangles(m));
    }
  }
}

TEST(ExportTriangulation, GltfReadsBackConcaveFacesAsTheirOwnTriangles) {
  for (const Outline& o : {l_outline(), star_outline()}) {
    const Mesh m = prism_over(o);
    for (bool binary : {false, true}) {
      SCOPED_TRACE(std::to_string(o.size()) + (binary ? " points, .glb" : " points, .gltf"));
      const std::vector<Tri> tris = gltf_triangles(m, binary);
      ASSERT_EQ(tris.size(), 2 * (o.size() - 2) + 2 * o.size());
      expect_triangulates(o, in_plane(tris, 1), 1, true, 1e-6);
      expect_triangulates(o, in_plane(tris, 0), 0, false, 1e-6);
      std::multiset<TriKey> got;
      for (const Tri& t : tris) got.insert(key(t));
      EXPECT_EQ(got, expected_triangles(m));
    }
  }
}

uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

TEST(ExportTriangulation, ConvexFacesKeepTheFanAndTheirBytes) {
  // Every face of the heptagonal prism is convex, so each is the fan from its first
  // corner, in face order.
  const Mesh m = prism_over(heptagon_outline());
  ASSERT_VALID(m);
  for (FaceId f : m.faces()) {
    const auto p = face_positions(m, f);
    ASSERT_TRUE(polygon_is_convex(p, newell_normal(p)));
  }
  for (bool ascii : {false, true}) {
    SCOPED_TRACE(ascii ? "ascii" : "binary");
    const std::vector<Tri> tris = stl_triangles(m, ascii);
    size_t i = 0;
    for (FaceId f : m.faces()) {
      const auto p = face_positions(m, f);
      for (size_t k = 1; k + 1 < p.size(); ++k, ++i) {
        ASSERT_LT(i, tris.size());
        for (size_t j = 0; j < 3; ++j) EXPECT_LT(distance(tris[i][j], p[j == 0 ? 0 : k + j - 1]), 1e-6);
      }
    }
    EXPECT_EQ(i, tris.size());
  }
  // And byte for byte the files the writers wrote when they fanned every face (STL
  // then kept the mesh's Y-up axes).
  EXPECT_EQ(fnv1a(write_stl_bytes(m, false, nullptr, UpAxis::y)), 0xd6f19bfb909314e1ull);
  EXPECT_EQ(fnv1a(write_stl_bytes(m, true, nullptr, UpAxis::y)), 0x6c5264ca3990b2b2ull);
  // (glTF's normals are those of the crease rule since, split at the cube's edges.)
  EXPECT_EQ(fnv1a(write_gltf_bytes(m, {}, false, "")), 0xecb817b6c890c7c3ull);
  EXPECT_EQ(fnv1a(write_gltf_bytes(m, {}, true, "")), 0xd591d407824edce5ull);
}

}  // namespace
}  // namespace topmod
