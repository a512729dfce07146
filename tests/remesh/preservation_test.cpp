// Preservation schemes (remesh/preservation.h): exact counts and histograms from
// docs/operators.md 4.21, 4.23-4.28 on every fixture mesh, levels until 100k faces,
// what each scheme preserves, geometry and parameters.
#include "remesh/preservation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dlfl/errors.h"
#include "remesh/scheme_fixtures.h"

namespace topmod::testing {
namespace {

// 4.21 (and 4.22 loop): F central n-gons and 2E corner triangles; old vertices keep
// their valence, the E midpoints have valence 6.
Shape loop_style_shape(const Shape& s) {
  return with_counts(s, s.V + s.E, 4 * s.E, s.F + 2 * s.E, s.degrees + single(3, 2 * s.E), s.valences + single(6, s.E));
}

// 4.23: face copies (n) and one hexagon per old edge; old vertices keep d, the 2E
// new vertices have valence 3.
Shape root4_shape(const Shape& s) {
  return with_counts(s, s.V + 2 * s.E, 4 * s.E, s.F + s.E, s.degrees + single(6, s.E), s.valences + single(3, 2 * s.E));
}

// 4.25: F inset faces, 4E quads; old vertices keep d, the 4E new vertices valence 4.
Shape checkerboard_shape(const Shape& s) {
  return with_counts(s, s.V + 4 * s.E, 9 * s.E, s.F + 4 * s.E, s.degrees + single(4, 4 * s.E),
                     s.valences + single(4, 4 * s.E));
}

// 4.27: inner n-gons and 2E pentagons; midpoints valence 4, inner points valence 3.
Shape pentagon_preserving_shape(const Shape& s) {
  return with_counts(s, s.V + 3 * s.E, 6 * s.E, s.F + 2 * s.E, s.degrees + single(5, 2 * s.E),
                     s.valences + single(4, s.E) + single(3, 2 * s.E));
}

std::vector<SchemeCase> preservation_cases() {
  return {
      {"loop-style", [](const Mesh& m) { return loop_style(m); }, loop_style_shape},
      {"loop-style length 0.5", [](const Mesh& m) { return loop_style(m, {0.5}); }, loop_style_shape},
      {"dual-loop-style", [](const Mesh& m) { return dual_loop_style(m); }, root4_shape},
      {"dual-loop-style twist 0.3 weight 0.5",
       [](const Mesh& m) {
         return dual_loop_style(m, {0.3, 0.5});
       },
       root4_shape},
      // 4.24: dual of loop of the dual, the combinatorics of root4.
      {"dual-loop", [](const Mesh& m) { return dual_loop(m); },
       [](const Shape& s) {
         Shape r = dual_shape(loop_style_shape(dual_shape(s)));
         EXPECT_EQ(r, root4_shape(s));
         return r;
       }},
      // 4.23: dual of root4 of the dual, the combinatorics of loop-style.
      {"dual-hexagon-preserving", [](const Mesh& m) { return dual_hexagon_preserving(m); },
       [](const Shape& s) {
         Shape r = dual_shape(root4_shape(dual_shape(s)));
         EXPECT_EQ(r, loop_style_shape(s));
         return r;
       }},
      {"checkerboard", [](const Mesh& m) { return checkerboard(m); }, checkerboard_shape},
      {"checkerboard thickness 0.1", [](const Mesh& m) { return checkerboard(m, {0.1}); }, checkerboard_shape},
      // 4.26: the same counts and histograms as checkerboard.
      {"dual-checkerboard", [](const Mesh& m) { return dual_checkerboard(m); },
       [](const Shape& s) {
         Shape r = dual_shape(checkerboard_shape(dual_shape(s)));
         EXPECT_EQ(r, checkerboard_shape(s));
         return r;
       }},
      {"pentagon-preserving", [](const Mesh& m) { return pentagon_preserving(m); }, pentagon_preserving_shape},
      // 4.28: an n_f-gon per old face, a quad per edge, 2E triangles; new vertices valence 5.
      {"dual-pentagon-preserving", [](const Mesh& m) { return dual_pentagon_preserving(m); },
       [](const Shape& s) {
         Shape r = dual_shape(pentagon_preserving_shape(dual_shape(s)));
         EXPECT_EQ(r.V, s.V + 2 * s.E);
         EXPECT_EQ(r.E, 6 * s.E);
         EXPECT_EQ(r.F, s.F + 3 * s.E);
         EXPECT_EQ(r.degrees, s.degrees + single(4, s.E) + single(3, 2 * s.E));
         EXPECT_EQ(r.valences, s.valences + single(5, 2 * s.E));
         return r;
       }},
  };
}

TOPMOD_SCHEME_FAMILY_TESTS(Preservation, preservation_cases);

TEST(Preservation, CubeExamples) {
  const Mesh cube = cube_mesh();
  EXPECT_EQ(counts(loop_style(cube)), (Counts{20, 48, 30, 1, 0}));
  EXPECT_EQ(counts(dual_loop_style(cube)), (Counts{32, 48, 18, 1, 0}));
  EXPECT_EQ(counts(dual_loop(cube)), (Counts{32, 48, 18, 1, 0}));
  EXPECT_EQ(counts(dual_hexagon_preserving(cube)), (Counts{20, 48, 30, 1, 0}));
  EXPECT_EQ(counts(checkerboard(cube)), (Counts{56, 108, 54, 1, 0}));
  EXPECT_EQ(counts(dual_checkerboard(cube)), (Counts{56, 108, 54, 1, 0}));
  EXPECT_EQ(counts(pentagon_preserving(cube)), (Counts{44, 72, 30, 1, 0}));
  EXPECT_EQ(counts(dual_pentagon_preserving(cube)), (Counts{32, 72, 42, 1, 0}));
}

// What the schemes preserve, level after level.
TEST(Preservation, PreservedDegreesAndValences) {
  // loop-style keeps a triangle mesh all triangles.
  Mesh m = tetrahedron_mesh();
  for (int i = 0; i < 3; ++i) {
    m = loop_style(m);
    EXPECT_EQ(compute_stats(m).face_degrees, single(3, long(m.num_faces())));
  }
  // dual-loop-style keeps every old face's degree and adds only hexagons.
  m = dual_loop_style(cube_mesh());
  EXPECT_EQ(compute_stats(m).face_degrees, single(4, 6) + single(6, 12));
  m = dual_loop_style(m);
  EXPECT_EQ(compute_stats(m).face_degrees, single(4, 6) + single(6, long(m.num_faces()) - 6));
  // pentagon-preserving: the cube's 6 quads survive as inner faces, every other face
  // is a pentagon, level after level.
  m = cube_mesh();
  for (int i = 0; i < 3; ++i) {
    m = pentagon_preserving(m);
    EXPECT_EQ(compute_stats(m).face_degrees, single(4, 6) + single(5, long(m.num_faces()) - 6));
  }
  // dual-pentagon-preserving keeps an all-valence-3 mesh's old vertices at 3 and
  // gives every new vertex valence 5.
  m = dual_pentagon_preserving(cube_mesh());
  EXPECT_EQ(compute_stats(m).valences, single(3, 8) + single(5, long(m.num_vertices()) - 8));
  // checkerboard keeps a valence-4 mesh (the torus) all valence 4.
  m = checkerboard(torus_mesh(4, 4));
  EXPECT_EQ(compute_stats(m).valences, single(4, long(m.num_vertices())));
  m = checkerboard(m);
  EXPECT_EQ(compute_stats(m).valences, single(4, long(m.num_vertices())));
}

// ---- geometry ----------------------------------------------------------------------

TEST(LoopStyle, OldVerticesBlendTowardTheirMidpoints) {
  const Mesh out = loop_style(cube_mesh(), {0.5});
  // (1,1,1): midpoints (1,1,0), (1,0,1), (0,1,1), mean (2/3,2/3,2/3); half way: 5/6.
  EXPECT_EQ(valence_at(out, {5.0 / 6, 5.0 / 6, 5.0 / 6}), 3u);
  EXPECT_EQ(valence_at(out, {1, 1, 0}), 6u);
  const Mesh kept = loop_style(cube_mesh());
  EXPECT_EQ(valence_at(kept, {1, 1, 1}), 3u);
}

TEST(DualLoopStyle, InnerPointsAreTheHoneycombMaskOfTheTwistedPoints) {
  const double tw = 0.3, a = 0.4;
  const Mesh cube = cube_mesh();
  const Mesh out = dual_loop_style(cube, {tw, a});
  // Face 0 of the cube: (1,1,1) (1,1,-1) (-1,1,-1) (-1,1,1).
  const std::vector<Vec3> p = {{1, 1, 1}, {1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}};
  std::vector<Vec3> m(4);
  for (int i = 0; i < 4; ++i) m[size_t(i)] = p[size_t(i)] * (1 - tw) + p[size_t((i + 1) % 4)] * tw;
  const std::vector<Vec3> q = honeycomb_direct(m);
  for (const Vec3& x : q) EXPECT_EQ(valence_at(out, x), 3u) << x.x << " " << x.y << " " << x.z;
  // Old vertex (1,1,1) (vertex 0) moves to a * mean(its three q points) + (1-a) p; it
  // is corner 0 of face (0 1 2 3), corner 3 of (4 5 1 0) and corner 2 of (7 4 0 3).
  const std::vector<Vec3> v = {{1, 1, 1},  {1, 1, -1},  {-1, 1, -1},  {-1, 1, 1},
                               {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}};
  const std::vector<std::pair<std::vector<int>, int>> faces = {{{0, 1, 2, 3}, 0}, {{4, 5, 1, 0}, 3}, {{7, 4, 0, 3}, 2}};
  Vec3 mean;
  for (const auto& [f, at] : faces) {
    std::vector<Vec3> mf(4);
    for (size_t i = 0; i < 4; ++i) mf[i] = v[size_t(f[i])] * (1 - tw) + v[size_t(f[(i + 1) % 4])] * tw;
    mean += honeycomb_direct(mf)[size_t(at)] / 3.0;
  }
  EXPECT_EQ(valence_at(out, mean * a + Vec3{1, 1, 1} * (1 - a), 1e-12), 3u);
  EXPECT_FALSE(has_vertex_at(out, {1, 1, 1}));
}

TEST(Checkerboard, InsetAndSplitPoints) {
  const double t = 0.33;
  const Mesh out = checkerboard(cube_mesh(), {t});
  // Corner (1,1,1) of face y = 1, neighbours (1,1,-1) and (-1,1,1):
  // (1,1,1) + t((1,1,-1)-(1,1,1)) + t((-1,1,1)-(1,1,1)) = (1-2t, 1, 1-2t).
  EXPECT_EQ(valence_at(out, {1 - 2 * t, 1, 1 - 2 * t}), 4u);
  // Split points at t|e| from each end of the edge (1,1,1)-(1,1,-1).
  EXPECT_EQ(valence_at(out, {1, 1, 1 - 2 * t}), 4u);
  EXPECT_EQ(valence_at(out, {1, 1, -1 + 2 * t}), 4u);
  EXPECT_EQ(valence_at(out, {1, 1, 1}), 3u);
}

TEST(Checkerboard, ConcaveCornerInsetsInward) {
  // An L-shaped prism: the reflex corner (1,1) of the L must be inset toward the
  // inside of the L, i.e. by -t((b-p) + (a-p)).
  const std::vector<Vec3> l = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  std::vector<Vec3> pos = l;
  for (const Vec3& p : l) pos.push_back(p + Vec3{0, 0, 1});
  std::vector<std::vector<uint32_t>> faces = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (uint32_t i = 0; i < 6; ++i) faces.push_back({i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6});
  const Mesh prism = make_mesh(pos, faces);
  const double t = 0.25;
  const Mesh out = checkerboard(prism, {t});
  ASSERT_VALID(out);
  // Top face (z = 1) corner (1,1,1): neighbours (2,1,1) before and (1,2,1) after.
  // Plain rule: (1,1) + t(1,0) + t(0,1) = (1.25, 1.25), outside the L; flipped:
  // (0.75, 0.75), inside.
  EXPECT_TRUE(has_vertex_at(out, {0.75, 0.75, 1}));
  EXPECT_FALSE(has_vertex_at(out, {1.25, 1.25, 1}));
  // A convex corner of the same face, (0,0,1), neighbours (0,2,1) and (2,0,1): (0.5, 0.5, 1).
  EXPECT_TRUE(has_vertex_at(out, {0.5, 0.5, 1}));
}

TEST(PentagonPreserving, InnerFacesAreScaledMidpoints) {
  const Mesh out = pentagon_preserving(cube_mesh(), {0.75});
  // Face y = 1, midpoint (1,1,0) scaled by 0.75 about (0,1,0).
  EXPECT_EQ(valence_at(out, {0.75, 1, 0}), 3u);
  EXPECT_EQ(valence_at(out, {1, 1, 0}), 4u);
  EXPECT_EQ(valence_at(out, {1, 1, 1}), 3u);
}

// ---- parameters, attributes ----------------------------------------------------------

TEST(Preservation, ParametersOutOfRangeAreRefused) {
  const Mesh cube = cube_mesh();
  expect_invalid_input([&] { loop_style(cube, {1.5}); }, "loop-style: length=1.5");
  expect_invalid_input([&] { dual_loop_style(cube, {-0.5, 0}); }, "dual-loop-style: twist=-0.5");
  expect_invalid_input([&] { dual_loop_style(cube, {0, 2}); }, "dual-loop-style: weight=2");
  expect_invalid_input([&] { dual_hexagon_preserving(cube, {0, 2}); }, "dual-hexagon-preserving: weight=2");
  expect_invalid_input([&] { checkerboard(cube, {0.6}); }, "[0, 0.5]");
  expect_invalid_input([&] { dual_checkerboard(cube, {-0.1}); }, "dual-checkerboard: thickness=-0.1");
  expect_invalid_input([&] { pentagon_preserving(cube, {1.1}); }, "pentagon-preserving: scale=1.1");
  expect_invalid_input([&] { dual_pentagon_preserving(cube, {-1}); }, "dual-pentagon-preserving: scale=-1");
}

// The one range check refuses with the parameter as data, the same as a parsed value.
TEST(Preservation, RangeRefusalsCarryTheParameterAsData) {
  try {
    checkerboard(cube_mesh(), {0.75});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "checkerboard: thickness=0.75 is invalid: expected a number in [0, 0.5]");
    EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
    EXPECT_EQ(e.op, "checkerboard");
    EXPECT_EQ(e.param, "thickness");
    EXPECT_EQ(e.value, "0.75");
  }
  EXPECT_NO_THROW(checkerboard(cube_mesh(), {0.5}));
  EXPECT_THROW(checkerboard(cube_mesh(), {std::nan("")}), InvalidInput);
}

TEST(Preservation, TextureCoordinatesAreInterpolated) {
  const Mesh m = cube_textured_by_xz();
  for (const Mesh& out : {loop_style(m), dual_loop_style(m), checkerboard(m), pentagon_preserving(m)})
    expect_texcoords_follow_positions_on_top(out);
}

TEST(Preservation, CompositesKeepPointSpheres) {
  Mesh m = cube_mesh();
  m.create_vertex({5, 6, 7});
  for (const Mesh& out : {dual_loop(m), dual_checkerboard(m), loop_style(m)}) {
    ASSERT_VALID(out);
    EXPECT_EQ(compute_stats(out).point_spheres, 1u);
    EXPECT_TRUE(has_vertex_at(out, {5, 6, 7}));
  }
}

}  // namespace
}  // namespace topmod::testing
