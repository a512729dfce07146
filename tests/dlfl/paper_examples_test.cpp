// The worked examples of the DLFL paper (Akleman & Chen 1999): handles, holes and
// joins made by nothing but edge insertion, with exact counts.
#include <gtest/gtest.h>

#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

TEST(PaperExamples, FourTetrahedraJoinedAcrossAllSixPairsOfFacingFaces) {
  Mesh m = copies(tetrahedron_mesh(), 4, {4, 0, 0});
  ASSERT_EQ(counts(m), (Counts{16, 24, 16, 4, 0}));
  // Tetrahedron i offers its face (j adjusted) to tetrahedron j: each face is used once.
  std::vector<FaceId> faces;
  for (FaceId f : m.faces()) faces.push_back(f);
  auto offered = [&](int i, int j) { return faces[4 * i + (j < i ? j : j - 1)]; };
  const std::pair<int, int> pairs[] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  int step = 0;
  for (auto [i, j] : pairs) {
    m.insert_edge(m.first_corner(offered(i, j)), m.first_corner(offered(j, i)));
    ASSERT_VALID(m);
    ++step;
    // The first three edges (0-1, 0-2, 0-3) join the four pieces; the others add handles.
    const long components = step <= 3 ? 4 - step : 1;
    const long genus = step <= 3 ? 0 : step - 3;
    EXPECT_EQ(counts(m), (Counts{16, 24 + step, 16 - step, components, genus})) << "after edge " << step;
  }
  EXPECT_EQ(counts(m), (Counts{16, 30, 10, 1, 3}));
}

TEST(PaperExamples, TwoToriJoinIntoAGenusTwoSurface) {
  Mesh m = copies(torus_mesh(4, 4), 2, {8, 0, 0});
  ASSERT_EQ(counts(m), (Counts{32, 64, 32, 2, 2}));
  m.insert_edge(m.first_corner(face_by_rank(m, 0)), m.first_corner(face_by_rank(m, 20)));
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{32, 65, 31, 1, 2}));
  EXPECT_EQ(compute_stats(m).component_genus, std::vector<long>{2});
}

TEST(PaperExamples, CubeHandleImprovedByASecondEdge) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0), bottom = face_by_rank(m, 5);
  CornerId t0 = m.corner_at(top, 0), t2 = m.corner_at(top, 2);
  CornerId b0 = m.corner_at(bottom, 0), b2 = m.corner_at(bottom, 2);
  m.insert_edge(t0, b0);
  ASSERT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 13, 5, 1, 1}));
  // A second edge between the same two (now merged) faces splits the merged face.
  auto r = m.insert_edge(t2, b2);
  ASSERT_VALID(m);
  EXPECT_TRUE(r.split);
  EXPECT_EQ(counts(m), (Counts{8, 14, 6, 1, 1}));
}

TEST(PaperExamples, HoleThroughACubeBetweenOppositeFaces) {
  Mesh m = cube_mesh();
  FaceId top = face_by_rank(m, 0), bottom = face_by_rank(m, 5);
  // Match the top's corners with the bottom's walked backwards (the faces face apart).
  std::vector<CornerId> a, b;
  for (CornerId c : m.face_corners(top)) a.push_back(c);
  // Pair each top vertex with the bottom vertex below it (same x, z).
  for (CornerId tc : a) {
    const Vec3 p = m.position(m.vertex(tc));
    for (CornerId bc : m.face_corners(bottom))
      if (m.position(m.vertex(bc)).x == p.x && m.position(m.vertex(bc)).z == p.z) b.push_back(bc);
  }
  ASSERT_EQ(b.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    m.insert_edge(a[k], b[k]);
    ASSERT_VALID(m);
  }
  EXPECT_EQ(counts(m), (Counts{8, 16, 8, 1, 1}));
  for (FaceId f : m.faces()) EXPECT_EQ(m.degree(f), 4u);
}

}  // namespace
}  // namespace topmod::testing
