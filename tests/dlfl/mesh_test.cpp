// The four core operators, branch by branch, with exact counts.
#include <gtest/gtest.h>

#include "dlfl/errors.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

TEST(Builder, CubeHasExactCounts) {
  Mesh m = cube_mesh();
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(m.num_corners(), 24u);
  for (VertexId v : m.vertices()) EXPECT_EQ(m.valence(v), 3u);
  for (FaceId f : m.faces()) EXPECT_EQ(m.degree(f), 4u);
}

TEST(Builder, TorusHasGenusOne) {
  Mesh m = torus_mesh(5, 3);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{15, 30, 15, 1, 1}));
}

TEST(Builder, EdgesAreNumberedInOrderOfFirstAppearance) {
  Mesh m = cube_mesh();
  // Face 0 is (0 1 2 3): its four sides are the first four edges.
  std::vector<std::pair<uint32_t, uint32_t>> first;
  for (EdgeId e : m.edges()) {
    first.push_back({m.edge_vertex(e, 0).idx, m.edge_vertex(e, 1).idx});
    if (first.size() == 4) break;
  }
  EXPECT_EQ(first, (std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
}

TEST(CreateVertex, MakesAPointSphere) {
  Mesh m;
  auto r = m.create_vertex({1, 2, 3});
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{1, 0, 1, 1, 0}));
  EXPECT_TRUE(m.is_point_sphere(r.vertex));
  EXPECT_TRUE(m.is_point_sphere(r.face));
  EXPECT_EQ(m.position(r.vertex), Vec3(1, 2, 3));
  EXPECT_EQ(m.valence(r.vertex), 0u);
}

TEST(DeleteVertex, RefusesAVertexWithEdges) {
  Mesh m = cube_mesh();
  Mesh before = m;
  try {
    m.delete_vertex(VertexId(3));
    FAIL() << "expected a PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(m == before);
}

TEST(DeleteVertex, RemovesAPointSphereAndReusesItsSlots) {
  Mesh m = cube_mesh();
  Mesh before = m;
  auto r = m.create_vertex({5, 5, 5});
  m.delete_vertex(r.vertex);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  auto r2 = m.create_vertex({5, 5, 5});
  EXPECT_EQ(r2.vertex, r.vertex);
  EXPECT_EQ(r2.face, r.face);
  EXPECT_EQ(r2.corner, r.corner);
  (void)before;
}

TEST(InsertEdge, SplitsAFace) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  CornerId c1 = m.corner_at(f, 0), c2 = m.corner_at(f, 2);
  auto r = m.insert_edge(c1, c2);
  EXPECT_VALID(m);
  EXPECT_TRUE(r.split);
  EXPECT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
  EXPECT_EQ(m.degree(r.face), 3u);
  EXPECT_EQ(m.degree(r.other_face), 3u);
  // f keeps (c2 y.. c1*), the new face is (c1 x.. c2*).
  EXPECT_EQ(m.first_corner(r.other_face), c1);
  EXPECT_EQ(m.next(r.c1_copy), c2);
  EXPECT_EQ(m.next(r.c2_copy), c1);
  EXPECT_EQ(m.vertex(r.c1_copy), m.vertex(c1));
  EXPECT_EQ(m.edge(r.c1_copy), r.edge);
  EXPECT_EQ(m.edge(r.c2_copy), r.edge);
}

TEST(InsertEdge, SameCornerIsANoOp) {
  Mesh m = cube_mesh();
  Mesh before = m;
  auto r = m.insert_edge(m.corner_at(face_by_rank(m, 0), 1), m.corner_at(face_by_rank(m, 0), 1));
  EXPECT_FALSE(r.edge.valid());
  EXPECT_TRUE(m == before);
}

TEST(InsertEdge, AdjacentCornersMakeATwoGon) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  auto r = m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 1));
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
  EXPECT_EQ(m.degree(r.other_face), 2u);  // a 2-gon: a multi-edge with the cube's edge 0-1
  EXPECT_EQ(m.degree(r.face), 4u);
}

TEST(InsertEdge, MergeOnOneComponentAddsAHandle) {
  Mesh m = cube_mesh();
  // Faces 0 (top, y=1) and 5 (bottom, y=-1) are opposite.
  FaceId top = face_by_rank(m, 0), bottom = face_by_rank(m, 5);
  auto r = m.insert_edge(m.corner_at(top, 0), m.corner_at(bottom, 0));
  EXPECT_VALID(m);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(counts(m), (Counts{8, 13, 5, 1, 1}));
  EXPECT_EQ(m.degree(top), 10u);
  EXPECT_FALSE(m.is_alive(bottom));
}

TEST(InsertEdge, MergeAcrossComponentsJoinsThem) {
  Mesh m = copies(cube_mesh(), 2, {5, 0, 0});  // two cubes, two components
  EXPECT_EQ(counts(m), (Counts{16, 24, 12, 2, 0}));
  auto r = m.insert_edge(m.corner_at(face_by_rank(m, 1), 0), m.corner_at(face_by_rank(m, 9), 0));
  EXPECT_VALID(m);
  EXPECT_FALSE(r.split);
  EXPECT_EQ(counts(m), (Counts{16, 25, 11, 1, 0}));
}

TEST(InsertEdge, PointSphereJoinsTheFaceAsADanglingEdge) {
  Mesh m = cube_mesh();
  auto p = m.create_vertex({0, 2, 0});
  FaceId top = face_by_rank(m, 0);
  auto r = m.insert_edge(m.corner_at(top, 0), p.corner);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{9, 13, 6, 1, 0}));
  EXPECT_EQ(m.degree(top), 6u);  // 4 corners + the copy + the point-sphere's corner
  EXPECT_EQ(r.c2_copy, p.corner);
  EXPECT_EQ(m.valence(p.vertex), 1u);
  EXPECT_FALSE(m.is_alive(p.face));
}

TEST(InsertEdge, TwoPointSpheresMakeAnEdgeSphere) {
  Mesh m;
  auto a = m.create_vertex({0, 0, 0});
  auto b = m.create_vertex({1, 0, 0});
  m.insert_edge(a.corner, b.corner);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{2, 1, 1, 1, 0}));
  EXPECT_EQ(m.degree(a.face), 2u);
}

TEST(InsertEdge, SelfLoopInsideAFace) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0);
  auto p = m.create_vertex({0, 2, 0});
  m.insert_edge(m.corner_at(top, 0), p.corner);  // dangling edge: p appears once in top
  // top is now, from its first corner, (c0 c1 c2 c3 c0* p): a loop from c0 to c0*
  // (two corners of vertex 0 in one face) splits off a face.
  CornerId c0 = m.corner_at(top, 0);
  CornerId c0b = m.corner_at(top, 4);
  ASSERT_EQ(m.vertex(c0), m.vertex(c0b));
  auto r = m.insert_edge(c0, c0b);
  EXPECT_VALID(m);
  EXPECT_TRUE(m.is_self_loop(r.edge));
  EXPECT_EQ(counts(m), (Counts{9, 14, 7, 1, 0}));
}

TEST(DeleteEdge, IsTheExactInverseOfASplit) {
  Mesh m = cube_mesh();
  Mesh before = m;
  FaceId f = face_by_rank(m, 2);
  auto r = m.insert_edge(m.corner_at(f, 1), m.corner_at(f, 3));
  auto d = m.delete_edge(r.edge);
  EXPECT_VALID(m);
  EXPECT_FALSE(d.split);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(corner_cycles(m), corner_cycles(before));
  // The restore corners put the same edge back into the same slots.
  auto r2 = m.insert_edge(d.restore_c1, d.restore_c2);
  EXPECT_EQ(r2.edge, r.edge);
  EXPECT_EQ(r2.other_face, r.other_face);
}

TEST(DeleteEdge, IsTheExactInverseOfAHandle) {
  Mesh m = cube_mesh();
  Mesh before = m;
  auto r = m.insert_edge(m.corner_at(face_by_rank(m, 0), 0), m.corner_at(face_by_rank(m, 5), 2));
  auto d = m.delete_edge(r.edge);
  EXPECT_VALID(m);
  EXPECT_TRUE(d.split);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  EXPECT_EQ(corner_cycles(m), corner_cycles(before));
}

TEST(DeleteEdge, DanglingEdgeWithAndWithoutCleanup) {
  for (bool cleanup : {false, true}) {
    Mesh m = cube_mesh();
    auto p = m.create_vertex({0, 2, 0});
    auto r = m.insert_edge(m.corner_at(face_by_rank(m, 0), 0), p.corner);
    auto d = m.delete_edge(r.edge, cleanup);
    EXPECT_VALID(m);
    EXPECT_EQ(d.point_spheres, 1);
    if (cleanup)
      EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
    else
      EXPECT_EQ(counts(m), (Counts{9, 12, 7, 2, 0}));
  }
}

TEST(DeleteEdge, LoneEdgeLeavesTwoPointSpheres) {
  Mesh m;
  auto a = m.create_vertex({0, 0, 0});
  auto b = m.create_vertex({1, 0, 0});
  auto r = m.insert_edge(a.corner, b.corner);
  auto d = m.delete_edge(r.edge, false);
  EXPECT_VALID(m);
  EXPECT_EQ(d.point_spheres, 2);
  EXPECT_EQ(counts(m), (Counts{2, 0, 2, 2, 0}));
  EXPECT_TRUE(m.is_point_sphere(a.vertex));
  EXPECT_TRUE(m.is_point_sphere(b.vertex));
  Mesh m2 = m;
  m2.delete_edge(m2.insert_edge(a.corner, b.corner).edge, true);
  EXPECT_VALID(m2);
  EXPECT_EQ(counts(m2), (Counts{0, 0, 0, 0, 0}));
}

TEST(DeleteEdge, MultiEdgeRemovesTheTwoGon) {
  Mesh m = cube_mesh();
  FaceId f = face_by_rank(m, 0);
  auto r = m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 1));
  m.delete_edge(r.edge);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
}

TEST(DeleteEdge, OrdinaryEdgeMergesTwoFaces) {
  Mesh m = cube_mesh();
  auto d = m.delete_edge(edge_by_rank(m, 0));
  EXPECT_VALID(m);
  EXPECT_FALSE(d.split);
  EXPECT_EQ(counts(m), (Counts{8, 11, 5, 1, 0}));
  EXPECT_EQ(m.degree(d.face), 6u);
}

TEST(DeleteEdge, RefusesADeadEdge) {
  Mesh m = cube_mesh();
  EdgeId e = edge_by_rank(m, 0);
  m.delete_edge(e);
  Mesh before = m;
  EXPECT_THROW(m.delete_edge(e), PreconditionError);
  EXPECT_TRUE(m == before);
}

TEST(Compact, RenumbersInStorageOrder) {
  Mesh m = cube_mesh();
  auto p = m.create_vertex({3, 3, 3});
  m.delete_edge(edge_by_rank(m, 0));
  m.delete_vertex(p.vertex);
  Counts c = counts(m);
  m.compact();
  EXPECT_VALID(m);
  EXPECT_TRUE(m.is_compact());
  EXPECT_EQ(counts(m), c);
  EXPECT_EQ(m.corner_capacity(), m.num_corners());
}

}  // namespace
}  // namespace topmod::testing
