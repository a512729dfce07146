// menger-sponge (operators.md 5.12).
#include "highgenus/menger.h"

#include <gtest/gtest.h>

#include "hg_support.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

TEST(Menger, CubeWithTheDefaultsMatchesTheOriginalsFile) {
  Mesh m = make_cube();
  auto r = menger_sponge(m);
  EXPECT_TRUE(valid_and_subdivides(m));
  // Every inner vertex face shrinks to a point: V = 2V + 4E, E = 13E, F = 7E.
  EXPECT_EQ(counts(m), (Counts{64, 156, 84, 1, 5}));
  EXPECT_EQ(r.tunnels, 6u);
  const MeshStats st = compute_stats(m);
  EXPECT_EQ(st.face_degrees.at(4), 72u);
  EXPECT_EQ(st.face_degrees.at(2), 12u);
  const FileCounts orig = dlfl_counts(std::string(TOPMOD_ORIGINAL_ASSETS) + "/dlfl/cube-menger.dlfl");
  EXPECT_EQ(long(m.num_vertices()), orig.V);
  EXPECT_EQ(long(m.num_edges()), orig.E);
  EXPECT_EQ(long(m.num_faces()), orig.F);
}

// (On a cube the three inner faces at a corner always meet in one point, since inset and
// depth are equal and the faces are perpendicular, so the cube is not among these.)
TEST(Menger, WithoutCollapse) {
  for (Mesh base : {make_tetrahedron(), make_octahedron(), make_dodecahedron(), make_icosahedron()}) {
    const long V = long(base.num_vertices()), E = long(base.num_edges());
    Mesh m = base;
    auto r = menger_sponge(m, {0.2, 0, false});
    EXPECT_EQ(r.collapsed_edges, 0u);
    EXPECT_TRUE(valid_and_subdivides(m));
    EXPECT_EQ(counts(m), (Counts{V + 6 * E, 15 * E, V + 7 * E, 1, E - V + 1}));
  }
}

// Iterated with fractional thickness; each level has genus E - V + 1 of the mesh it is
// applied to (contractions do not change the genus).
TEST(Menger, LevelsOneToThreeWithFractionalThickness) {
  struct Case {
    Mesh mesh;
    double t;
  };
  for (auto& [base, t] :
       std::vector<Case>{{make_tetrahedron(), 0.25}, {make_cube(), 1.0 / 3.0}, {make_octahedron(), 0.25}}) {
    Mesh m = base;
    for (int level = 1; level <= 3; ++level) {
      const long want = long(m.num_edges()) - long(m.num_vertices()) + 1;
      menger_sponge(m, {t, 0, true});
      EXPECT_TRUE(valid_and_subdivides(m)) << "level " << level;
      EXPECT_EQ(counts(m).components, 1);
      EXPECT_EQ(counts(m).genus, want) << "level " << level;
    }
  }
}

TEST(Menger, RefusesBadInput) {
  Mesh m = make_cube();
  const Mesh before = m;
  EXPECT_THROW(menger_sponge(m, {0.0, 0, false}), InvalidInput);
  EXPECT_THROW(menger_sponge(m, {1.5, 0, false}), InvalidInput);
  EXPECT_THROW(menger_sponge(m, {0.5, 11, false}), InvalidInput);
  EXPECT_THROW(menger_sponge(m, {0.6, 0, true}), InvalidInput);
  EXPECT_EQ(m, before);
}

}  // namespace
}  // namespace topmod::testing
