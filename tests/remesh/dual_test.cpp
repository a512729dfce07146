// dual: exact counts, swapped histograms, orientation, and dual(dual(M)) == M.
#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "remesh/dual.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// Each face as its cycle of vertex numbers, rotated to start at the smallest.
std::vector<std::vector<uint32_t>> vertex_cycles(const Mesh& m) {
  std::vector<std::vector<uint32_t>> out;
  for (FaceId f : m.faces()) {
    std::vector<uint32_t> cyc;
    for (CornerId c : m.face_corners(f)) cyc.push_back(m.vertex(c).idx);
    std::rotate(cyc.begin(), std::min_element(cyc.begin(), cyc.end()), cyc.end());
    out.push_back(cyc);
  }
  return out;
}

TEST(Dual, CubeBecomesOctahedron) {
  for (bool fast : {false, true}) {
    Mesh d = dual(cube_mesh(), {.fast = fast});
    ASSERT_VALID(d);
    EXPECT_EQ(counts(d), (Counts{6, 12, 8, 1, 0}));
    MeshStats s = compute_stats(d);
    EXPECT_EQ(s.face_degrees, (std::map<uint32_t, size_t>{{3, 8}}));
    EXPECT_EQ(s.valences, (std::map<uint32_t, size_t>{{4, 6}}));
    // Face centroids of the +-1 cube are the axis points; outward orientation.
    EXPECT_GT(signed_volume(d), 0.0);
    // The octahedron with vertices at distance 1 has volume 4/3.
    EXPECT_NEAR(signed_volume(d), 4.0 / 3.0, 1e-12);
  }
}

TEST(Dual, TwiceGivesTheInputConnectivity) {
  for (const Mesh& m : {cube_mesh(), tetrahedron_mesh(), torus_mesh(4, 3)}) {
    for (bool fast : {false, true}) {
      Mesh dd = dual(dual(m, {.fast = fast}), {.fast = fast});
      ASSERT_VALID(dd);
      EXPECT_EQ(counts(dd), counts(m));
      EXPECT_EQ(vertex_cycles(dd), vertex_cycles(m));
    }
  }
}

}  // namespace
}  // namespace topmod::testing
