// Conversion schemes (remesh/conversion.h): exact counts and histograms from
// docs/operators.md 4.6, 4.7, 4.10, 4.13, 4.18-4.20 on every fixture mesh, levels
// until 100k faces, geometry, parameters and pass-through of attributes.
#include "remesh/conversion.h"

#include <gtest/gtest.h>

#include "dlfl/errors.h"
#include "dlfl/geometry.h"
#include "remesh/dual.h"
#include "remesh/scheme_fixtures.h"

namespace topmod::testing {
namespace {

// 4.6: V' = V+F+2E, E' = 9E, F' = 6E; old vertices 4d (2d after the first
// stellation, then one more edge per incident triangle), centroids 2n, second-level
// apexes 3.
Shape double_stellate_shape(const Shape& s) {
  return with_counts(s, s.V + s.F + 2 * s.E, 9 * s.E, 6 * s.E, single(3, 6 * s.E),
                     remap(s.valences, [](uint32_t d) { return 4 * d; }) +
                         remap(s.degrees, [](uint32_t n) { return 2 * n; }) + single(3, 2 * s.E));
}

// 4.10: 2n-gons, E quads, 2d-gons; V' = 4E, all valence 3.
Shape dual_1264_shape(const Shape& s) {
  return with_counts(s, 4 * s.E, 6 * s.E, s.F + s.E + s.V,
                     remap(s.degrees, [](uint32_t n) { return 2 * n; }) + single(4, s.E) +
                         remap(s.valences, [](uint32_t d) { return 2 * d; }),
                     single(3, 4 * s.E));
}

// 4.13: one quad per old edge; old vertices keep d, centroids get n.
Shape stellate_edge_removal_shape(const Shape& s) {
  return with_counts(s, s.V + s.F, 2 * s.E, s.E, single(4, s.E), s.valences + s.degrees);
}

// 4.18: 2E pentagons; old vertices d, trisection points 3, centroids n.
Shape pentagonalization_shape(const Shape& s) {
  return with_counts(s, s.V + 2 * s.E + s.F, 5 * s.E, 2 * s.E, single(5, 2 * s.E),
                     s.valences + single(3, 2 * s.E) + s.degrees);
}

std::vector<SchemeCase> conversion_cases() {
  return {
      {"double-stellate", [](const Mesh& m) { return double_stellate(m); }, double_stellate_shape},
      {"double-stellate offset 0.5", [](const Mesh& m) { return double_stellate(m, {0.5}); }, double_stellate_shape},
      {"dual-1264", [](const Mesh& m) { return dual_twelve_six_four(m); }, dual_1264_shape},
      // 4.7: dual of dual-1264 of the dual; the spec also states V+E+F / 6E / 4E.
      {"1264", [](const Mesh& m) { return twelve_six_four(m); },
       [](const Shape& s) {
         Shape r = dual_shape(dual_1264_shape(dual_shape(s)));
         EXPECT_EQ(r.V, s.V + s.E + s.F);
         EXPECT_EQ(r.E, 6 * s.E);
         EXPECT_EQ(r.F, 4 * s.E);
         EXPECT_EQ(r.degrees, single(3, 4 * s.E));
         return r;
       }},
      {"stellate-edge-removal", [](const Mesh& m) { return stellate_edge_removal(m); }, stellate_edge_removal_shape},
      {"pentagonalization", [](const Mesh& m) { return pentagonalization(m); }, pentagonalization_shape},
      {"pentagonalization offset 0.3", [](const Mesh& m) { return pentagonalization(m, {0.3}); },
       pentagonalization_shape},
      // 4.19: topology identical to pentagonalization.
      {"cubic-pentagonalization", [](const Mesh& m) { return cubic_pentagonalization(m); }, pentagonalization_shape},
      // 4.20: dual of pentagonalization of the dual; V' = 2E, E' = 5E, F' = V+F+2E, all valence 5.
      {"dual-pentagonalization", [](const Mesh& m) { return dual_pentagonalization(m); },
       [](const Shape& s) {
         Shape r = dual_shape(pentagonalization_shape(dual_shape(s)));
         EXPECT_EQ(r.V, 2 * s.E);
         EXPECT_EQ(r.F, s.V + s.F + 2 * s.E);
         EXPECT_EQ(r.valences, single(5, 2 * s.E));
         return r;
       }},
  };
}

TOPMOD_SCHEME_FAMILY_TESTS(Conversion, conversion_cases);

// The cube examples of docs/operators.md.
TEST(Conversion, CubeExamples) {
  const Mesh cube = cube_mesh();
  EXPECT_EQ(counts(double_stellate(cube)), (Counts{38, 108, 72, 1, 0}));
  EXPECT_EQ(counts(twelve_six_four(cube)), (Counts{26, 72, 48, 1, 0}));
  EXPECT_EQ(counts(dual_twelve_six_four(cube)), (Counts{48, 72, 26, 1, 0}));
  EXPECT_EQ(counts(stellate_edge_removal(cube)), (Counts{14, 24, 12, 1, 0}));
  EXPECT_EQ(counts(pentagonalization(cube)), (Counts{38, 60, 24, 1, 0}));
  EXPECT_EQ(counts(cubic_pentagonalization(cube)), (Counts{38, 60, 24, 1, 0}));
  EXPECT_EQ(counts(dual_pentagonalization(cube)), (Counts{24, 60, 38, 1, 0}));
}

TEST(Conversion, InputIsNotModified) {
  const Mesh cube = cube_mesh();
  Mesh copy = cube;
  (void)double_stellate(copy, {0.4});
  (void)pentagonalization(copy, {0.4});
  (void)dual_twelve_six_four(copy);
  EXPECT_TRUE(copy == cube);
}

// ---- geometry ----------------------------------------------------------------------

TEST(DoubleStellate, ApexesFollowTheSpec) {
  const Mesh out = double_stellate(cube_mesh(), {0.5});
  // The face y = 1: centroid (0,1,0), mean corner normal (0,1,0), lifted by 0.5;
  // it is joined to 4 old vertices and 4 second-level apexes: valence 2n = 8.
  EXPECT_EQ(valence_at(out, {0, 1.5, 0}), 8u);
  // The second-level apex of the fan triangle ((0,1,0), (1,1,1), (1,1,-1)) uses the
  // unmoved first-level apex: the mean (2/3, 1, 0); valence 3.
  EXPECT_EQ(valence_at(out, {2.0 / 3.0, 1, 0}), 3u);
  // Old vertices stay where they were, valence 4d = 12.
  EXPECT_EQ(valence_at(out, {1, 1, 1}), 12u);
}

TEST(DualTwelveSixFour, FaceCopiesAreScaledThirdPoints) {
  const Mesh out = dual_twelve_six_four(cube_mesh(), {0.7});
  // On the face y = 1 (centroid (0,1,0)), the third-point (1,1,1/3) of the edge from
  // (1,1,1) to (1,1,-1), scaled by 0.7 about the centroid.
  EXPECT_TRUE(has_vertex_at(out, {0.7, 1, 0.7 / 3.0}));
  EXPECT_TRUE(has_vertex_at(out, {0.7, 1, -0.7 / 3.0}));
  for (VertexId v : out.vertices()) {
    const Vec3 p = out.position(v);
    const double mx = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    EXPECT_NEAR(mx, 1.0, 1e-12) << "every new vertex lies on a cube face";
  }
}

TEST(StellateEdgeRemoval, CentroidsAndOldVertices) {
  const Mesh out = stellate_edge_removal(cube_mesh());
  EXPECT_EQ(valence_at(out, {0, 1, 0}), 4u);
  EXPECT_EQ(valence_at(out, {-1, 0, 0}), 4u);
  EXPECT_EQ(valence_at(out, {1, 1, 1}), 3u);
  // Every quad is (c_f, a, c_g, b): two old vertices and two centroids, alternating.
  for (FaceId f : out.faces()) {
    int k = 0;
    for (CornerId c : out.face_corners(f)) {
      const Vec3 p = out.position(out.vertex(c));
      const bool old_vertex = std::fabs(std::fabs(p.x) - 1) < 1e-12 && std::fabs(std::fabs(p.y) - 1) < 1e-12 &&
                              std::fabs(std::fabs(p.z) - 1) < 1e-12;
      EXPECT_EQ(old_vertex, k % 2 == 1);
      ++k;
    }
  }
}

TEST(Pentagonalization, SpokePointsMoveTowardTheCentroid) {
  const double o = 0.25;
  const Mesh out = pentagonalization(cube_mesh(), {o});
  // Every trisection point is the spoke point of exactly one face; on the face y = 1
  // the point (1,1,1/3) (a third along (1,1,1)->(1,1,-1)) or its partner moves by o
  // toward (0,1,0). Exactly one of the two trisection points of each side moves in
  // each face, so all 24 trisection points have moved off their edges.
  int on_edges = 0;
  for (VertexId v : out.vertices()) {
    const Vec3 p = out.position(v);
    int unit_coords = 0;
    for (int i = 0; i < 3; ++i) unit_coords += std::fabs(std::fabs(p[i]) - 1) < 1e-12;
    if (unit_coords == 2) ++on_edges;
  }
  EXPECT_EQ(on_edges, 0);
  // The face with first corner (1,1,1) then (1,1,-1): its spoke point on that edge is
  // the one nearer (1,1,1), (1,1,1/3), moved to (1,1,1/3) + o((0,1,0) - (1,1,1/3)).
  const Vec3 t{1, 1, 1.0 / 3.0};
  EXPECT_EQ(valence_at(out, t + (Vec3{0, 1, 0} - t) * o), 3u);
  EXPECT_EQ(valence_at(out, {0, 1, 0}), 4u);
  // Every face is a pentagon with its centroid vertex first.
  for (FaceId f : out.faces()) EXPECT_EQ(out.degree(f), 5u);
}

TEST(Pentagonalization, OffsetZeroKeepsTrisectionPointsOnTheEdges) {
  const Mesh out = pentagonalization(cube_mesh());
  EXPECT_TRUE(has_vertex_at(out, {1, 1, 1.0 / 3.0}));
  EXPECT_TRUE(has_vertex_at(out, {1, 1, -1.0 / 3.0}));
}

TEST(CubicPentagonalization, IsTwoDualsOfPentagonalization) {
  const Mesh cube = cube_mesh();
  const Mesh a = cubic_pentagonalization(cube, {0.2});
  const Mesh b = dual(dual(pentagonalization(cube, {0.2})));
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  for (VertexId v : a.vertices()) EXPECT_EQ(a.position(v), b.position(v));
}

// ---- parameters, attributes, special inputs ---------------------------------------

TEST(Conversion, ParametersOutOfRangeAreRefused) {
  const Mesh cube = cube_mesh();
  expect_invalid_input([&] { double_stellate(cube, {1.5}); }, "double-stellate: offset=1.5 is invalid");
  expect_invalid_input([&] { double_stellate(cube, {-0.1}); }, "[0, 1]");
  expect_invalid_input([&] { dual_twelve_six_four(cube, {2.0}); }, "dual-1264: scale=2 is invalid");
  expect_invalid_input([&] { twelve_six_four(cube, {-1.0}); }, "1264: scale=-1 is invalid");
  expect_invalid_input([&] { pentagonalization(cube, {1.01}); }, "pentagonalization: offset=1.01");
  expect_invalid_input([&] { dual_pentagonalization(cube, {-1}); }, "dual-pentagonalization: offset=-1");
}

TEST(Conversion, TextureCoordinatesAreInterpolated) {
  const Mesh m = cube_textured_by_xz();
  for (const Mesh& out : {pentagonalization(m), double_stellate(m), dual_twelve_six_four(m)})
    expect_texcoords_follow_positions_on_top(out);
}

TEST(Conversion, PointSpheresPassThrough) {
  Mesh m = cube_mesh();
  m.create_vertex({5, 6, 7});
  const Mesh out = pentagonalization(m);
  ASSERT_VALID(out);
  const MeshStats s = compute_stats(out);
  EXPECT_EQ(s.point_spheres, 1u);
  EXPECT_EQ(s.vertices, 38u + 1u);
  EXPECT_EQ(s.components, 2u);
  EXPECT_TRUE(has_vertex_at(out, {5, 6, 7}));
}

TEST(Conversion, MaterialsFollowTheirFaces) {
  Mesh m = cube_mesh();
  const uint32_t red = m.add_material("red");
  const FaceId f0 = face_by_rank(m, 0);  // the face y = 1
  m.set_material(f0, red);
  const Mesh out = pentagonalization(m);
  for (FaceId f : out.faces()) {
    bool on_top = true;
    for (CornerId c : out.face_corners(f)) on_top &= std::fabs(out.position(out.vertex(c)).y - 1) < 1e-12;
    EXPECT_EQ(out.material(f), on_top ? red : 0u);
  }
  EXPECT_EQ(out.material_names(), m.material_names());
}

TEST(Conversion, EmptyMeshStaysEmpty) {
  const Mesh empty;
  EXPECT_TRUE(pentagonalization(empty).empty());
  EXPECT_TRUE(double_stellate(empty).empty());
  EXPECT_TRUE(stellate_edge_removal(empty).empty());
  EXPECT_TRUE(dual_twelve_six_four(empty).empty());
  EXPECT_TRUE(twelve_six_four(empty).empty());
  EXPECT_TRUE(cubic_pentagonalization(empty).empty());
  EXPECT_TRUE(dual_pentagonalization(empty).empty());
}

}  // namespace
}  // namespace topmod::testing
