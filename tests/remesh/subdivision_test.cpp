// Vertex positions of Catmull-Clark, Doo-Sabin, Loop and sqrt3 against values worked out
// by hand from the published rules, on the +-1 cube and the tetrahedron
// v0=(1,1,1), v1=(1,-1,-1), v2=(-1,1,-1), v3=(-1,-1,1) (sum of vertices 0, so the
// centroid of a face is -1/3 of the opposite vertex).
#include "remesh/subdivision.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "remesh/face_copy.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// Sorted positions of a mesh, and of an expected list, compared to 1e-12.
std::vector<Vec3> sorted(std::vector<Vec3> p) {
  std::sort(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) {
    if (std::abs(a.x - b.x) > 1e-9) return a.x < b.x;
    if (std::abs(a.y - b.y) > 1e-9) return a.y < b.y;
    return a.z < b.z;
  });
  return p;
}
void expect_positions(const Mesh& m, std::vector<Vec3> expected) {
  std::vector<Vec3> got;
  for (VertexId v : m.vertices()) got.push_back(m.position(v));
  ASSERT_EQ(got.size(), expected.size());
  got = sorted(got);
  expected = sorted(expected);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, expected[i].x, 1e-12) << i;
    EXPECT_NEAR(got[i].y, expected[i].y, 1e-12) << i;
    EXPECT_NEAR(got[i].z, expected[i].z, 1e-12) << i;
  }
}
// All sign/axis variants: points with coordinates (a,b,c) permuted and signed.
std::vector<Vec3> variants(double a, double b, double c, bool permute) {
  std::vector<Vec3> out;
  double v[3] = {a, b, c};
  std::sort(v, v + 3);
  do {
    for (int s = 0; s < 8; ++s) {
      Vec3 p{v[0] * (s & 1 ? -1 : 1), v[1] * (s & 2 ? -1 : 1), v[2] * (s & 4 ? -1 : 1)};
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
  } while (permute && std::next_permutation(v, v + 3));
  return out;
}
const Vec3 kTet[4] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};

TEST(CatmullClark, CubeByHand) {
  // Face points: the axis points (+-1,0,0)...
  // Edge (1,1,1)-(1,1,-1): midpoint (1,1,0), face points (0,1,0), (1,0,0):
  //   ((1,1,0) + (0.5,0.5,0)) / 2 = (0.75, 0.75, 0).
  // Vertex (1,1,1), d = 3: Q = mean of (1,0,0),(0,1,0),(0,0,1) = (1/3,1/3,1/3),
  //   R = mean of (1,1,0),(1,0,1),(0,1,1) = (2/3,2/3,2/3),
  //   (Q + 2R + 0 P)/3 = (5/9, 5/9, 5/9).
  std::vector<Vec3> e = variants(0, 0, 1, true);
  for (const Vec3& p : variants(0, 0.75, 0.75, true)) e.push_back(p);
  for (const Vec3& p : variants(5.0 / 9, 5.0 / 9, 5.0 / 9, false)) e.push_back(p);
  expect_positions(catmull_clark(cube_mesh()), e);
}

TEST(CatmullClark, TetrahedronByHand) {
  // Face points -v_opp/3. Vertex v0: Q = -(v1+v2+v3)/9 = v0/9, R = mean (v0+vi)/2 =
  // (3v0 - v0)/6 = v0/3, (Q + 2R + 0 P)/3 = (v0/9 + 2v0/3)/3 = 7v0/27.
  // Edge (v0,v1): faces' centroids -v3/3, -v2/3, midpoint (v0+v1)/2:
  //   ((v0+v1)/2 - (v2+v3)/6)/2 = (v0+v1)(1/2 + 1/6)/2 = (v0+v1)/3.
  std::vector<Vec3> e;
  for (int i = 0; i < 4; ++i) {
    e.push_back(kTet[i] * (7.0 / 27));
    e.push_back(kTet[i] * (-1.0 / 3));
    for (int j = i + 1; j < 4; ++j) e.push_back((kTet[i] + kTet[j]) / 3.0);
  }
  expect_positions(catmull_clark(tetrahedron_mesh()), e);
}

TEST(DooSabin, CubeByHand) {
  // n = 4: w0 = 1/4 + 5/16 = 9/16, w1 = w3 = (3 + 2cos(pi/2))/16 = 3/16,
  // w2 = (3 + 2cos(pi))/16 = 1/16. Corner (1,1,1) of the face y = 1 with neighbours
  // (1,1,-1), (-1,1,1) and opposite (-1,1,-1):
  //   x = (9 + 3 - 3 - 1)/16 = 1/2, y = 1, z = (9 - 3 + 3 - 1)/16 = 1/2.
  // So the 24 points are (+-1/2, +-1/2, +-1) in every axis order.
  expect_positions(doo_sabin(cube_mesh()), variants(0.5, 0.5, 1, true));
}

TEST(DooSabin, TetrahedronByHand) {
  // n = 3: w0 = 1/4 + 5/12 = 2/3, w1 = w2 = (3 + 2cos(2pi/3))/12 = 1/6. Corner v0 in the
  // face (v0,v1,v2): 2/3 v0 + 1/6 (v1 + v2) = 2/3 v0 - 1/6 (v0 + v3) = v0/2 - v3/6.
  std::vector<Vec3> e;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i != j) e.push_back(kTet[i] / 2.0 - kTet[j] / 6.0);
  expect_positions(doo_sabin(tetrahedron_mesh()), e);
}

TEST(Loop, TetrahedronByHand) {
  // d = 3: beta = (5/8 - (3/8 + cos(2pi/3)/4)^2)/3 = (5/8 - 1/16)/3 = 3/16;
  // v0' = (1 - 9/16) v0 + 3/16 (v1+v2+v3) = 7/16 v0 - 3/16 v0 = v0/4.
  // Edge (v0,v1): 3/8 (v0+v1) + 1/8 (v2+v3) = 3/8 s - 1/8 s = s/4, s = v0+v1.
  std::vector<Vec3> e;
  for (int i = 0; i < 4; ++i) {
    e.push_back(kTet[i] / 4.0);
    for (int j = i + 1; j < 4; ++j) e.push_back((kTet[i] + kTet[j]) / 4.0);
  }
  expect_positions(loop(tetrahedron_mesh()), e);
}

TEST(Loop, CubeByHand) {
  // Quads keep a central polygon; the rules apply unchanged. Vertex (1,1,1), d = 3,
  // beta = 3/16, neighbours sum to (1,1,1): 7/16 + 3/16 = 5/8 -> (5/8,5/8,5/8).
  // Edge (1,1,1)-(1,1,-1): 3/8 (2,2,0) + 1/16 ((-1,1,1) + (-1,1,-1) + (1,-1,-1) + (1,-1,1))
  //   = (3/4, 3/4, 0).
  std::vector<Vec3> e = variants(0, 0.75, 0.75, true);
  for (const Vec3& p : variants(5.0 / 8, 5.0 / 8, 5.0 / 8, false)) e.push_back(p);
  expect_positions(loop(cube_mesh()), e);
}

TEST(Sqrt3, TetrahedronByHand) {
  // d = 3: alpha = (4 - 2cos(2pi/3))/9 = 5/9; v0' = 4/9 v0 + 5/9 mean(v1,v2,v3)
  //   = 4/9 v0 - 5/27 v0 = 7/27 v0. Face points -v_opp/3.
  std::vector<Vec3> e;
  for (int i = 0; i < 4; ++i) {
    e.push_back(kTet[i] * (7.0 / 27));
    e.push_back(kTet[i] * (-1.0 / 3));
  }
  expect_positions(sqrt3(tetrahedron_mesh()), e);
}

TEST(Sqrt3, CubeByHand) {
  // alpha = 5/9, neighbours of (1,1,1) average (1/3,1/3,1/3): 4/9 + 5/27 = 17/27.
  std::vector<Vec3> e = variants(0, 0, 1, true);
  for (const Vec3& p : variants(17.0 / 27, 17.0 / 27, 17.0 / 27, false)) e.push_back(p);
  expect_positions(sqrt3(cube_mesh()), e);
  // dual-vertex-truncation keeps the old vertices in place.
  std::vector<Vec3> d = variants(0, 0, 1, true);
  for (const Vec3& p : variants(1, 1, 1, false)) d.push_back(p);
  expect_positions(dual_vertex_truncation(cube_mesh()), d);
}

TEST(Texcoords, CarriedThroughQuadSplit) {
  Mesh m = cube_mesh();
  m.enable_texcoords();
  for (FaceId f : m.faces()) {
    int i = 0;
    const Vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (CornerId c : m.face_corners(f)) m.set_texcoord(c, uv[i++]);
  }
  const Mesh out = catmull_clark(m);
  ASSERT_TRUE(out.has_texcoords());
  // Every quad (v, edge point, face point, edge point) of a unit square gets the
  // corner's uv, two edge midpoints' uvs and the centre (1/2,1/2).
  for (FaceId f : out.faces()) {
    const CornerId c2 = out.next(out.next(out.first_corner(f)));
    EXPECT_EQ(out.texcoord(c2), Vec2(0.5, 0.5));
  }
}

}  // namespace
}  // namespace topmod::testing
