// dual: exact counts, swapped histograms, orientation, and dual(dual(M)) == M.
#include "remesh/dual.h"

#include <gtest/gtest.h>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"
#include "remesh/scheme_fixtures.h"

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

// Each face i as the cyclic sequence of (vertex, face across the side) pairs, rotated to
// its smallest rotation: equal for two meshes with the same numbered connectivity, even
// with multi-edges and self-loops.
std::vector<std::vector<std::pair<uint32_t, uint32_t>>> numbered_connectivity(const Mesh& m) {
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> out;
  for (FaceId f : m.faces()) {
    std::vector<std::pair<uint32_t, uint32_t>> cyc;
    for (CornerId c : m.face_corners(f)) cyc.push_back({m.vertex(c).idx, m.face(m.mate(c)).idx});
    auto best = cyc;
    for (size_t r = 1; r < cyc.size(); ++r) {
      std::rotate(cyc.begin(), cyc.begin() + 1, cyc.end());
      best = std::min(best, cyc);
    }
    out.push_back(best);
  }
  return out;
}

// One vertex, one self-loop between two 1-gons (a sphere); its dual is a lone edge.
Mesh loop_sphere() {
  CornerMeshInput in;
  in.positions = {{0, 0, 0}};
  in.face_offsets = {0, 1, 2};
  in.corner_vertex = {0, 0};
  in.corner_mate = {1, 0};
  return build_corner_mesh(std::move(in));
}
// Two vertices joined by one edge, one face of two corners (a sphere).
Mesh lone_edge() {
  CornerMeshInput in;
  in.positions = {{0, 0, -1}, {0, 0, 1}};
  in.face_offsets = {0, 2};
  in.corner_vertex = {0, 1};
  in.corner_mate = {1, 0};
  return build_corner_mesh(std::move(in));
}

TEST(Dual, AccurateAndFastAgreeOnEveryFixture) {
  const std::vector<Mesh> meshes = {cube_mesh(),        tetrahedron_mesh(), torus_mesh(4, 3),
                                    genus3_mesh(),      prism_mesh(6),      digon_cube_mesh(),
                                    one_vertex_torus(), loop_sphere(),      lone_edge()};
  for (size_t i = 0; i < meshes.size(); ++i) {
    SCOPED_TRACE("mesh " + std::to_string(i));
    const Mesh& m = meshes[i];
    const Mesh accurate = dual(m, {.fast = false});
    const Mesh fast = dual(m, {.fast = true});
    ASSERT_VALID(accurate);
    ASSERT_VALID(fast);
    const Counts c = counts(m);
    EXPECT_EQ(counts(accurate), (Counts{c.F, c.E, c.V, c.components, c.genus}));
    EXPECT_EQ(numbered_connectivity(accurate), numbered_connectivity(fast));
    for (VertexId v : accurate.vertices()) EXPECT_EQ(accurate.position(v), fast.position(v)) << "vertex " << v.idx;
    // Valences and degrees swap.
    const MeshStats s = compute_stats(m), d = compute_stats(accurate);
    EXPECT_EQ(d.valences, s.face_degrees);
    EXPECT_EQ(d.face_degrees, s.valences);
  }
}

TEST(Dual, AccurateHandlesTwoGonsMultiEdgesAndSelfLoops) {
  // The 2-gon of digon_cube becomes a valence-2 vertex joined to its two neighbours by
  // the dual multi-edge's two edges.
  {
    const Mesh m = digon_cube_mesh();
    const Mesh d = dual(m);
    ASSERT_VALID(d);
    EXPECT_EQ(counts(d), (Counts{7, 13, 8, 1, 0}));
    EXPECT_EQ(compute_stats(d).valences, (std::map<uint32_t, size_t>{{2, 1}, {4, 6}}));
  }
  // The one-vertex torus is self-dual: its two self-loops have the same face on both sides.
  {
    const Mesh d = dual(one_vertex_torus());
    ASSERT_VALID(d);
    EXPECT_EQ(counts(d), (Counts{1, 2, 1, 1, 1}));
    for (EdgeId e : d.edges()) EXPECT_TRUE(d.is_self_loop(e));
  }
  // A self-loop between two 1-gons and a lone edge are each other's duals.
  {
    const Mesh d = dual(loop_sphere());
    ASSERT_VALID(d);
    EXPECT_EQ(counts(d), (Counts{2, 1, 1, 1, 0}));
    const Mesh dd = dual(d);
    ASSERT_VALID(dd);
    EXPECT_EQ(counts(dd), (Counts{1, 1, 2, 1, 0}));
  }
}

}  // namespace
}  // namespace topmod::testing
