// sierpinski (operators.md 5.10).
#include "highgenus/sierpinski.h"

#include <gtest/gtest.h>

#include "hg_support.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

TEST(Sierpinski, FirstLevelCounts) {
  struct Case {
    const char* name;
    Mesh m;
  };
  for (auto& [name, base] : std::vector<Case>{{"tetrahedron", make_tetrahedron()},
                                              {"cube", make_cube()},
                                              {"octahedron", make_octahedron()},
                                              {"dodecahedron", make_dodecahedron()}}) {
    const long V = long(base.num_vertices()), E = long(base.num_edges());
    Mesh m = base;
    sierpinski(m);
    EXPECT_TRUE(valid_and_subdivides(m)) << name;
    EXPECT_EQ(counts(m), (Counts{V + E, 5 * E, V + 2 * E, 1, E - V + 1})) << name;
    // Old vertices keep their valence; edge points have valence 8 (the self-loop counts twice).
    const MeshStats st = compute_stats(m);
    EXPECT_EQ(st.valences.at(8), size_t(E)) << name;
  }
  Mesh tet = make_tetrahedron();
  sierpinski(tet);
  EXPECT_EQ(counts(tet), (Counts{10, 30, 16, 1, 3}));
  const FileCounts orig = dlfl_counts(std::string(TOPMOD_ORIGINAL_ASSETS) + "/dlfl/tetrahedron-sierpinski.dlfl");
  EXPECT_EQ(long(tet.num_vertices()), orig.V);
  EXPECT_EQ(long(tet.num_edges()), orig.E);
  EXPECT_EQ(long(tet.num_faces()), orig.F);
  Mesh cube = make_cube();
  sierpinski(cube);
  EXPECT_EQ(counts(cube), (Counts{20, 60, 32, 1, 5}));
}

// Each level makes every vertex a piece and every edge that is not a self-loop a contact
// between two pieces, so it gives genus E_s - V + 1 of the mesh it is applied to.
TEST(Sierpinski, LevelsOneToThree) {
  for (Mesh base : {make_tetrahedron(), make_cube(), make_octahedron()}) {
    Mesh m = base;
    for (int level = 1; level <= 3; ++level) {
      const long want = non_loop_edges(m) - long(m.num_vertices()) + 1;
      const long V = long(m.num_vertices()), Es = non_loop_edges(m);
      sierpinski(m);
      EXPECT_TRUE(valid_and_subdivides(m)) << "level " << level;
      EXPECT_EQ(counts(m).components, 1);
      EXPECT_EQ(counts(m).genus, want) << "level " << level;
      EXPECT_EQ(long(m.num_vertices()), V + Es);
    }
  }
  // The tetrahedron's: 4^n pieces touching at c_n = 4 c_(n-1) + 6 points, genus c_n - 4^n + 1.
  Mesh t = make_tetrahedron();
  sierpinski(t, {3});
  EXPECT_EQ(counts(t).genus, 126 - 64 + 1);
  Mesh t2 = make_tetrahedron();
  sierpinski(t2, {2});
  EXPECT_EQ(counts(t2).genus, 30 - 16 + 1);
}

TEST(Sierpinski, RefusesBadInput) {
  Mesh m = make_cube();
  const Mesh before = m;
  EXPECT_THROW(sierpinski(m, {0}), InvalidInput);
  EXPECT_THROW(sierpinski(m, {7}), InvalidInput);
  EXPECT_EQ(m, before);
  Mesh p = make_point_sphere();
  EXPECT_THROW(sierpinski(p), InvalidInput);
}

}  // namespace
}  // namespace topmod::testing
