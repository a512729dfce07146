// The elementary actions of operators.md 0.4, with exact counts and validate() after each.
#include "ops/elementary.h"

#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

TEST(Sheet, HasTwoFacesOverTheSamePoints) {
  for (int n : {2, 3, 4, 7}) {
    Mesh m;
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) pts.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0});
    auto s = make_sheet(m, pts);
    ASSERT_VALID(m);
    EXPECT_EQ(counts(m), (Counts{n, n, 2, 1, 0}));
    // front (p0 p1 .. p(n-1)), back (p0 p(n-1) .. p1), both starting at p0.
    std::vector<VertexId> front = face_vertices(m, s.front), back = face_vertices(m, s.back);
    ASSERT_EQ(front[0], s.vertices[0]);
    ASSERT_EQ(back[0], s.vertices[0]);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(front[i], s.vertices[i]);
      EXPECT_EQ(back[i], s.vertices[(n - i) % n]);
      EXPECT_EQ(m.vertex(s.front_corners[i]), s.vertices[i]);
      EXPECT_EQ(m.vertex(s.back_corners[i]), s.vertices[i]);
      EXPECT_EQ(m.face(s.front_corners[i]), s.front);
      EXPECT_EQ(m.face(s.back_corners[i]), s.back);
    }
    if (n >= 3) {
      EXPECT_NEAR(face_normal(m, s.front).z, 1.0, 1e-12);
    }
  }
}

TEST(SplitEdge, AddsAValenceTwoVertexAndKeepsFaceIds) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 0);
  VertexId u = m.edge_vertex(e, 0), v = m.edge_vertex(e, 1);
  FaceId f1 = m.face(m.side(e, 0)), f2 = m.face(m.side(e, 1));
  auto r = split_edge(m, e, {0, 0, 0});
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 13, 6, 1, 0}));
  EXPECT_EQ(m.valence(r.vertex), 2u);
  EXPECT_EQ(m.degree(f1), 5u);
  EXPECT_EQ(m.degree(f2), 5u);
  EXPECT_TRUE(m.is_alive(f1) && m.is_alive(f2));
  EXPECT_EQ(m.edge_vertex(r.first, 0) == u || m.edge_vertex(r.first, 1) == u, true);
  EXPECT_EQ(m.edge_vertex(r.second, 0) == v || m.edge_vertex(r.second, 1) == v, true);
  // F1 runs u -> w -> v.
  for (CornerId c : m.face_corners(f1)) {
    if (m.vertex(c) == u && m.vertex(m.next(c)) == r.vertex) {
      EXPECT_EQ(m.vertex(m.next(m.next(c))), v);
    }
  }
}

TEST(SplitEdge, InterpolatesTextureCoordinates) {
  Mesh m = cube_mesh();
  m.enable_texcoords();
  int i = 0;
  for (CornerId c : m.corners()) m.set_texcoord(c, {double(i), double(2 * i)}), ++i;
  EdgeId e = edge_by_rank(m, 3);
  CornerId a = m.side(e, 0);
  Vec2 ta = m.texcoord(a), tna = m.texcoord(m.next(a));
  FaceId f1 = m.face(a);
  auto r = split_edge(m, e, {0, 0, 0});
  ASSERT_VALID(m);
  for (CornerId c : m.face_corners(f1)) {
    if (m.vertex(c) == r.vertex) {
      EXPECT_EQ(m.texcoord(c), (ta + tna) * 0.5);
    }
  }
}

TEST(Bridge, OppositeCubeFacesMakeAHandle) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0), bottom = face_by_rank(m, 5);
  auto r = bridge(m, m.first_corner(top), m.first_corner(bottom));
  ASSERT_VALID(m);
  // E += 4, F += 2: a hole through the cube.
  EXPECT_EQ(counts(m), (Counts{8, 16, 8, 1, 1}));
  EXPECT_EQ(r.faces.size(), 4u);
  for (FaceId f : r.faces) EXPECT_EQ(m.degree(f), 4u);
}

TEST(Bridge, TriangulatedAddsDiagonals) {
  Mesh m = cube_mesh();
  auto r = bridge(m, m.first_corner(face_by_rank(m, 0)), m.first_corner(face_by_rank(m, 5)), true);
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 20, 12, 1, 1}));
  EXPECT_EQ(r.faces.size(), 8u);
  for (FaceId f : r.faces) EXPECT_EQ(m.degree(f), 3u);
}

TEST(Bridge, EqualisesDifferentDegrees) {
  Mesh m = cube_mesh();
  // A triangle on the top: split face 0 by a diagonal, then bridge a triangle to the bottom quad.
  FaceId top = face_by_rank(m, 0);
  auto d = m.insert_edge(m.corner_at(top, 0), m.corner_at(top, 2));
  FaceId tri = d.face;
  ASSERT_EQ(m.degree(tri), 3u);
  auto r = bridge(m, m.first_corner(tri), m.first_corner(face_by_rank(m, 5)));
  ASSERT_VALID(m);
  // One edge split (V+1, E+1), then a 4-quad bridge (E+4, F+2).
  EXPECT_EQ(counts(m), (Counts{9, 18, 9, 1, 1}));
  EXPECT_EQ(r.faces.size(), 4u);
}

TEST(Bridge, PickedCornerOnTheSplitEdgeIsFollowed) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  auto d = m.insert_edge(m.corner_at(top, 0), m.corner_at(top, 2));
  // d.c1_copy starts the triangle's diagonal, its longest edge: equalising splits it.
  CornerId a0 = d.c1_copy;
  const VertexId picked = m.vertex(a0);
  CornerId b0 = m.first_corner(face_by_rank(m, 5));
  ASSERT_TRUE(equalize_degrees(m, a0, b0));
  ASSERT_VALID(m);
  ASSERT_TRUE(m.is_alive(a0));
  EXPECT_EQ(m.vertex(a0), picked);
  EXPECT_EQ(m.degree(m.face(a0)), 4u);
  bridge(m, a0, b0);
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 18, 9, 1, 1}));
}

TEST(Bridge, TwoComponentsFuse) {
  Mesh m = copies(cube_mesh(), 2, {0, 5, 0});  // two cubes, two components
  bridge(m, m.first_corner(face_by_rank(m, 0)), m.first_corner(face_by_rank(m, 11)));
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{16, 28, 14, 1, 0}));
}

TEST(ConnectSides, BridgesTwoEdgesWithAQuad) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0), bottom = face_by_rank(m, 5);
  connect_sides(m, m.first_corner(top), m.first_corner(bottom));
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 14, 6, 1, 1}));
}

TEST(CornerCut, CutsAroundAVertex) {
  Mesh m = cube_mesh();
  auto es = corner_cut(m, VertexId(0));
  ASSERT_VALID(m);
  EXPECT_EQ(es.size(), 3u);
  EXPECT_EQ(counts(m), (Counts{8, 15, 9, 1, 0}));
}

TEST(Fan, CutsAFaceIntoTriangles) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  auto r = fan(m, top, centroid(m, top));
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 16, 9, 1, 0}));
  EXPECT_EQ(r.faces.size(), 4u);
  for (FaceId f : r.faces) EXPECT_EQ(m.degree(f), 3u);
  EXPECT_EQ(m.valence(r.apex), 4u);
}

}  // namespace
}  // namespace topmod::testing
