// Miscellaneous stellation schemes (remesh/misc_schemes.h): exact counts and
// histograms from docs/operators.md 4.6 (variant) and 4.29 on every fixture mesh,
// levels until 100k faces, geometry and parameters.
#include "remesh/misc_schemes.h"

#include <gtest/gtest.h>

#include "dlfl/errors.h"
#include "remesh/scheme_fixtures.h"

namespace topmod::testing {
namespace {

// 4.6 variant: 3E quads; old vertices 2d (one second-level apex per fan triangle at
// the vertex), first-level apexes n, second-level apexes 3.
Shape double_stellate_misc_shape(const Shape& s) {
  return with_counts(s, s.V + s.F + 2 * s.E, 6 * s.E, 3 * s.E, single(4, 3 * s.E),
                     remap(s.valences, [](uint32_t d) { return 2 * d; }) + s.degrees + single(3, 2 * s.E));
}

// 4.29: 4E triangles; old vertices d, apexes n; a midpoint is joined to the two
// ends of its edge and, in each of its two faces, to the two neighbouring midpoints
// and the apex: valence 8 (the valence sum 2E' = 12E = 2E + 2E + 8E).
Shape fractal_shape(const Shape& s) {
  return with_counts(s, s.V + s.E + s.F, 6 * s.E, 4 * s.E, single(3, 4 * s.E), s.valences + single(8, s.E) + s.degrees);
}

std::vector<SchemeCase> misc_cases() {
  return {
      {"double-stellate-misc", [](const Mesh& m) { return double_stellate_misc(m); }, double_stellate_misc_shape},
      {"double-stellate-misc height 0.5 curve -0.2",
       [](const Mesh& m) {
         return double_stellate_misc(m, {0.5, -0.2});
       },
       double_stellate_misc_shape},
      {"fractal", [](const Mesh& m) { return fractal(m); }, fractal_shape},
      {"fractal multiplier 2", [](const Mesh& m) { return fractal(m, {2.0}); }, fractal_shape},
  };
}

TOPMOD_SCHEME_FAMILY_TESTS(MiscSchemes, misc_cases);

TEST(MiscSchemes, CubeExamples) {
  EXPECT_EQ(counts(double_stellate_misc(cube_mesh())), (Counts{38, 72, 36, 1, 0}));
  EXPECT_EQ(counts(fractal(cube_mesh())), (Counts{26, 72, 48, 1, 0}));
}

TEST(DoubleStellateMisc, ApexOffsets) {
  const Mesh out = double_stellate_misc(cube_mesh(), {0.5, 0.25});
  // Face y = 1: apex (0,1,0) + 0.5 (0,1,0), joined to its 4 second-level apexes.
  EXPECT_EQ(valence_at(out, {0, 1.5, 0}), 4u);
  // The fan triangle (apex, (1,1,1), (1,1,-1)): centroid (2/3, 7/6, 0); its normal is
  // unit((1,-0.5,0)) turned... computed: (p_x - c) x (p_nx - c) with c = (0,1.5,0).
  const Vec3 c{0, 1.5, 0}, a{1, 1, 1}, b{1, 1, -1};
  const Vec3 d = (c + a + b) / 3.0 + unit(cross(a - c, b - c)) * 0.25;
  EXPECT_EQ(valence_at(out, d), 3u);
  // The normal points away from the cube (positive x and y).
  EXPECT_GT(d.x, 2.0 / 3.0);
  EXPECT_GT(d.y, 7.0 / 6.0);
  // Old vertices stay, valence 2d = 6; every face is a quad.
  EXPECT_EQ(valence_at(out, {1, 1, 1}), 6u);
  for (FaceId f : out.faces()) EXPECT_EQ(out.degree(f), 4u);
}

TEST(Fractal, ApexHeightMakesEquilateralTrianglesOnTheCube) {
  // Cube face of side 2: l1 = |m0 - m2|/2 = 1, l2 = |m0 - m1| = sqrt 2, h = 1.
  const Mesh out = fractal(cube_mesh(), {1.0});
  EXPECT_EQ(valence_at(out, {0, 2, 0}), 4u);
  EXPECT_EQ(valence_at(out, {0, -2, 0}), 4u);
  EXPECT_EQ(valence_at(out, {1, 1, 0}), 8u);
  const Mesh half = fractal(cube_mesh(), {0.5});
  EXPECT_EQ(valence_at(half, {0, 1.5, 0}), 4u);
  const Mesh flat = fractal(cube_mesh(), {0.0});
  EXPECT_EQ(valence_at(flat, {0, 1, 0}), 4u);
}

TEST(Fractal, TriangleFacesUseTheVertexOppositeM0) {
  // Tetrahedron faces (n = 3): x is the vertex 3 steps after m_0 in the hexagon
  // (v0 m0 v1 m1 v2 m2), i.e. v2; l1 = |m0 - v2|/2, l2 = |m0 - m1|; for an equilateral
  // triangle of side s: l1 = (s sqrt3/2)/2, l2 = s/2, l2^2 - l1^2 = s^2/4 - 3s^2/16 > 0.
  const Mesh tet = tetrahedron_mesh();
  const Mesh out = fractal(tet, {1.0});
  const double s = std::sqrt(8.0);
  const double h = std::sqrt(s * s / 4 - 3 * s * s / 16);
  // Face (0,1,2) of the tetrahedron: centroid (1/3,1/3,-1/3), outward normal
  // unit(1,1,-1) (away from the opposite vertex (-1,-1,1)).
  const Vec3 c{1.0 / 3, 1.0 / 3, -1.0 / 3};
  EXPECT_EQ(valence_at(out, c + unit(Vec3{1, 1, -1}) * h, 1e-9), 3u);
}

TEST(MiscSchemes, ParametersOutOfRangeAreRefused) {
  const Mesh cube = cube_mesh();
  Mesh copy = cube;
  EXPECT_THROW(double_stellate_misc(copy, {1.5, 0}), InvalidInput);
  EXPECT_THROW(double_stellate_misc(copy, {0, -1.5}), InvalidInput);
  EXPECT_THROW(fractal(copy, {2.5}), InvalidInput);
  EXPECT_THROW(fractal(copy, {-0.5}), InvalidInput);
  EXPECT_TRUE(copy == cube);
  try {
    fractal(copy, {3});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "fractal: multiplier=3 is invalid: expected a number in [0, 2]");
  }
}

TEST(MiscSchemes, TextureCoordinatesAreInterpolated) {
  const Mesh m = cube_textured_by_xz();
  for (const Mesh& out : {double_stellate_misc(m), fractal(m, {0.0})}) expect_texcoords_follow_positions_on_top(out);
}

}  // namespace
}  // namespace topmod::testing
