// create-torus (operators.md 5.1).
#include "highgenus/torus.h"

#include <gtest/gtest.h>

#include "dlfl/geometry.h"
#include "hg_support.h"

namespace topmod::testing {
namespace {

TEST(CreateTorus, CountsGenusAndOutwardFaces) {
  for (int S : {3, 8, 20})
    for (int mm : {3, 4, 8})
      for (bool tri : {false, true}) {
        CreateTorusParams p;
        p.segments = S;
        p.section_vertices = mm;
        p.triangulate = tri;
        auto t = create_torus(p);
        EXPECT_TRUE(valid_and_subdivides(t.mesh));
        const long V = S * mm;
        EXPECT_EQ(counts(t.mesh), (Counts{V, tri ? 3 * V : 2 * V, tri ? 2 * V : V, 1, 1}));
        EXPECT_GT(signed_volume(t.mesh), 0) << "faces point inward";
        // Every vertex at distance r from the core circle.
        for (VertexId v : t.mesh.vertices()) {
          const Vec3 q = t.mesh.position(v);
          const double rho = std::hypot(q.x, q.z);
          EXPECT_NEAR(std::hypot(rho - p.radius, q.y), p.section_radius, 1e-9);
        }
      }
}

TEST(CreateTorus, PartialTwistsCloseUp) {
  // Consecutive sections differ by the same turn, the closing pair included: an edge
  // between sections i and i+1 joins the section angles a and a - dpsi, so it is no
  // longer than 2 (R + r) sin(pi / S) + 2 r sin(dpsi / 2). A closure matching the wrong
  // points would cross an extra 2 pi j / m of the section.
  for (int k = 0; k < 6; ++k) {
    CreateTorusParams p;
    p.section_vertices = 6;
    p.partial_twists = k;
    p.twists = 1;
    auto t = create_torus(p);
    EXPECT_TRUE(valid_and_subdivides(t.mesh));
    EXPECT_EQ(counts(t.mesh), (Counts{48, 96, 48, 1, 1}));
    auto segment = [&](VertexId v) {
      const Vec3 q = t.mesh.position(v);
      return int(std::lround(std::atan2(-q.x, q.z) * 8 / (2 * M_PI)) + 8) % 8;
    };
    double hi = 0;
    int between = 0;
    const double dpsi = (1 + k / 6.0) * 2 * M_PI / 8;
    const double bound = 2 * (4 + 2) * std::sin(M_PI / 8) + 2 * 2 * std::sin(dpsi / 2);
    for (EdgeId e : t.mesh.edges()) {
      const VertexId a = t.mesh.edge_vertex(e, 0), b = t.mesh.edge_vertex(e, 1);
      if (segment(a) == segment(b)) continue;
      const double l = distance(t.mesh.position(a), t.mesh.position(b));
      hi = std::max(hi, l);
      ++between;
    }
    EXPECT_EQ(between, 48);
    EXPECT_LE(hi, bound + 1e-9) << "k = " << k;
  }
}

TEST(CreateTorus, ScherkCollinsAddsOneGenusPerHole) {
  CreateTorusParams p;
  p.scherk_collins = true;
  auto t = create_torus(p);
  EXPECT_TRUE(valid_and_subdivides(t.mesh));
  // m = 8, init-skip 1, skip 0: i = 1, 2, 3 on each of the 8 bands.
  EXPECT_EQ(t.scherk_collins_holes, 24);
  EXPECT_EQ(counts(t.mesh).genus, 1 + 24);
  EXPECT_EQ(counts(t.mesh).components, 1);
}

TEST(CreateTorus, RefusesOutOfRange) {
  CreateTorusParams p;
  p.segments = 2;
  EXPECT_THROW(create_torus(p), InvalidInput);
  p = {};
  p.partial_twists = 8;
  EXPECT_THROW(create_torus(p), InvalidInput);
  p = {};
  p.section_vertices = 7;
  p.scherk_collins = true;
  EXPECT_THROW(create_torus(p), InvalidInput);
  p = {};
  p.scherk_collins = p.triangulate = true;
  EXPECT_THROW(create_torus(p), InvalidInput);
  p = {};
  p.section_radius = 0.05;
  EXPECT_THROW(create_torus(p), InvalidInput);
}

}  // namespace
}  // namespace topmod::testing
