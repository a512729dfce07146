// rind-scaling and rind-thickness (operators.md 5.6).
#include "highgenus/rind.h"

#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

// Faces of the octahedron no two of which share an edge: the four with an even number of
// positive coordinates in their centroid (alternate faces).
std::vector<FaceId> alternate_octahedron_faces(const Mesh& m) {
  std::vector<FaceId> out;
  for (FaceId f : m.faces()) {
    const Vec3 c = centroid(m, f);
    if ((c.x > 0) + (c.y > 0) + (c.z > 0) == 3 || (c.x > 0) + (c.y > 0) + (c.z > 0) == 1) out.push_back(f);
  }
  return out;
}

bool share_edge(const Mesh& m, FaceId a, FaceId b) {
  for (CornerId c : m.face_corners(a))
    if (m.face(m.mate(c)) == b) return true;
  return false;
}

TEST(Rind, ShellWithoutHolesIsTwoSpheres) {
  Mesh m = make_cube();
  rind_scaling(m, {});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m), (Counts{16, 24, 12, 2, 0}));
  Mesh t = make_cube();
  rind_thickness(t, {});
  EXPECT_EQ(counts(t), (Counts{16, 24, 12, 2, 0}));
}

TEST(Rind, KPunchedFacesGiveGenusKMinusOne) {
  const Mesh base = make_octahedron();
  const std::vector<FaceId> alt = alternate_octahedron_faces(base);
  ASSERT_EQ(alt.size(), 4u);
  for (size_t i = 0; i < alt.size(); ++i)
    for (size_t j = i + 1; j < alt.size(); ++j) ASSERT_FALSE(share_edge(base, alt[i], alt[j]));
  for (size_t k = 1; k <= 4; ++k) {
    for (bool scaling : {true, false}) {
      Mesh m = base;
      const std::vector<FaceId> punch(alt.begin(), alt.begin() + long(k));
      if (scaling)
        rind_scaling(m, punch);
      else
        rind_thickness(m, punch, {0.2, true});
      EXPECT_TRUE(valid_and_subdivides(m));
      // Each tunnel E + 3, F + 1 on the 12/24/16 shell.
      EXPECT_EQ(counts(m), (Counts{12, 24 + 3 * long(k), 16 + long(k), 1, long(k) - 1})) << k;
    }
  }
  // On a torus (g = 1): genus 2g + k - 1.
  Mesh t = torus_mesh(6, 4);
  rind_thickness(t, {face_by_rank(t, 0), face_by_rank(t, 9)}, {0.1, true});
  EXPECT_TRUE(valid_and_subdivides(t));
  EXPECT_EQ(counts(t).genus, 2 + 2 - 1);
}

TEST(Rind, CleanupRemovesTheWallBetweenAdjacentTunnels) {
  const Mesh base = make_cube();
  const FaceId a = face_by_rank(base, 0), b = face_by_rank(base, 1);
  ASSERT_TRUE(share_edge(base, a, b));
  Mesh with = base, without = base;
  auto r = rind_thickness(with, {a, b}, {0.3, true});
  rind_thickness(without, {a, b}, {0.3, false});
  EXPECT_TRUE(valid_and_subdivides(with));
  EXPECT_TRUE(valid_and_subdivides(without));
  // Without cleanup: two tunnels of 4: 16/32/16, genus 1.
  EXPECT_EQ(counts(without), (Counts{16, 32, 16, 1, 1}));
  // Cleanup: the quad wall goes, E - 4, F - 2, genus - 1.
  EXPECT_EQ(r.walls_removed, 1);
  EXPECT_EQ(counts(with), (Counts{16, 28, 14, 1, 0}));
}

TEST(Rind, ThicknessIsTheOffsetAlongTheVertexNormals) {
  const Mesh base = make_cube();
  Mesh m = base;
  rind_thickness(m, {}, {0.5, true});
  ASSERT_VALID(m);
  // The copy's vertices (8..15) moved by t' = t sqrt(3) against the normals (1,1,1)/sqrt 3:
  // every copy face lies at distance exactly t inside its original face's plane.
  for (uint32_t i = 0; i < 8; ++i) {
    const Vec3 p = base.position(VertexId(i)), q = m.position(VertexId(8 + i));
    EXPECT_NEAR(normal_offset(base, VertexId(i), 0.5), 0.5 * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(distance(q, p - vertex_normal(base, VertexId(i)) * (0.5 * std::sqrt(3.0))), 0, 1e-12);
    EXPECT_NEAR(std::fabs(q.x), 0.5, 1e-12);
    EXPECT_NEAR(std::fabs(q.y), 0.5, 1e-12);
    EXPECT_NEAR(std::fabs(q.z), 0.5, 1e-12);
  }
  // Negative thickness grows the original instead.
  Mesh o = base;
  rind_thickness(o, {}, {-0.5, true});
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(std::fabs(o.position(VertexId(i)).x), 1.5, 1e-12);
    EXPECT_EQ(o.position(VertexId(8 + i)), base.position(VertexId(i)));
  }
}

TEST(Rind, ScalingMovesTheCopyOrTheOriginal) {
  const Mesh base = make_cube();
  Mesh m = base;
  rind_scaling(m, {}, {0.5, true});
  for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(m.position(VertexId(8 + i)), base.position(VertexId(i)) * 0.5);
  Mesh o = base;
  rind_scaling(o, {}, {-0.5, true});
  for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(o.position(VertexId(i)), base.position(VertexId(i)) * 2.0);
  // The copy's faces are the originals reversed.
  for (uint32_t f = 0; f < 6; ++f) {
    auto a = face_vertices(m, FaceId(f)), b = face_vertices(m, FaceId(6 + f));
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(b[k].idx, a[(a.size() - k) % a.size()].idx + 8);
  }
}

TEST(Rind, RepeatedOnItsOwnResult) {
  Mesh m = make_octahedron();
  const std::vector<FaceId> alt = alternate_octahedron_faces(m);
  rind_thickness(m, {alt[0], alt[1]}, {0.2, true});
  ASSERT_EQ(counts(m).genus, 1);
  // The result has genus 1; a second rind with two punched faces (not sharing an edge)
  // gives 2g + k - 1 = 3.
  const FaceId f0 = face_by_rank(m, 0);
  FaceId f1;
  for (FaceId f : m.faces())
    if (f != f0 && !share_edge(m, f0, f) && !f1.valid()) f1 = f;
  ASSERT_TRUE(f1.valid());
  rind_scaling(m, {f0, f1}, {0.8, true});
  EXPECT_TRUE(valid_and_subdivides(m));
  EXPECT_EQ(counts(m).components, 1);
  EXPECT_EQ(counts(m).genus, 3);
}

TEST(Rind, RefusesBadInputAndLeavesTheMeshUnchanged) {
  Mesh m = make_cube();
  const Mesh before = m;
  EXPECT_THROW(rind_thickness(m, {}, {1.5, true}), InvalidInput);
  EXPECT_THROW(rind_scaling(m, {}, {-1.01, true}), InvalidInput);
  EXPECT_THROW(rind_thickness(m, {face_by_rank(m, 0), face_by_rank(m, 0)}), InvalidInput);
  EXPECT_THROW(rind_thickness(m, {FaceId(99)}), InvalidInput);
  EXPECT_EQ(m, before);
  // 0 is documented as doing nothing.
  EXPECT_FALSE(rind_thickness(m, {face_by_rank(m, 0)}, {0.0, true}).applied);
  EXPECT_EQ(m, before);
}

}  // namespace
}  // namespace topmod::testing
