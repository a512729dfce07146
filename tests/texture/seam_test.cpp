// The seam measurement: a textured genus-3 quad mesh, sampled in software on both
// sides of every edge, shows the same texels on both sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dlfl/stats.h"
#include "support/mesh_fixtures.h"
#include "texture/synthesis.h"
#include "texture/tile_texture.h"
#include "texture_test_util.h"

namespace topmod {
namespace {

using namespace testing;

struct SeamReport {
  size_t edges = 0;      // edges measured
  size_t samples = 0;    // points per side compared, all edges
  double max_diff = 0;   // largest channel difference between the two sides (0..255)
  size_t bad_edges = 0;  // edges with a difference above the tolerance
  double spread = 0;     // standard deviation of the red samples (the texture is not flat)
};

// Walks every edge; for `per_edge` + 1 points at parameter t along it, interpolates each
// side's texture coordinates from its two corners (as a rasteriser does along a polygon
// edge), samples its face's tile, and compares.
SeamReport measure_seams(const Mesh& m, const RgbaImage& atlas, int n, int T, int per_edge, double tolerance) {
  SeamReport r;
  double sum = 0, sum2 = 0;
  for (EdgeId e : m.edges()) {
    const CornerId a = m.side(e, 0), b = m.side(e, 1);
    const auto ta = tile_of(m, m.face(a), n), tb = tile_of(m, m.face(b), n);
    double edge_max = 0;
    for (int s = 0; s <= per_edge; ++s) {
      const double t = double(s) / per_edge;
      // Side a runs vertex(a) -> vertex(next a); side b the other way, so the same point
      // is at 1 - t on b.
      const Vec2 ua = m.texcoord(a) * (1 - t) + m.texcoord(m.next(a)) * t;
      const Vec2 ub = m.texcoord(b) * t + m.texcoord(m.next(b)) * (1 - t);
      const auto ca = sample_tile(atlas, n, T, ta, ua), cb = sample_tile(atlas, n, T, tb, ub);
      for (int k = 0; k < 4; ++k) edge_max = std::max(edge_max, std::abs(ca[k] - cb[k]));
      sum += ca[0];
      sum2 += ca[0] * ca[0];
      ++r.samples;
    }
    r.max_diff = std::max(r.max_diff, edge_max);
    r.bad_edges += edge_max > tolerance;
    ++r.edges;
  }
  const double mean = sum / double(r.samples);
  r.spread = std::sqrt(std::max(0.0, sum2 / double(r.samples) - mean * mean));
  return r;
}

// The tolerance: one level of 8 bits (the atlas is built so that the two sides are
// bit-identical; a level covers rounding in a sampler).
constexpr double kTolerance = 1.0;

TEST(Seams, GenusThreeQuadMeshHasNoSeamOnAnyEdge) {
  NamedMesh g = genus3_quad_mesh();
  SCOPED_TRACE(g.name);
  ASSERT_EQ(compute_stats(g.mesh).genus, 3);
  const RgbaImage source = procedural_texture(192, 21);
  for (int n : {2, 4, 6, 8}) {
    SCOPED_TRACE("n=" + std::to_string(n));
    Mesh m = g.mesh;
    tile_texture(m, {.n = n, .seed = uint64_t(40 + n)});
    ASSERT_VALID(m);
    const int T = n <= 4 ? 48 : 24;
    const RgbaImage atlas = synthesize_tiles(source, {.n = n, .seed = 9, .tile_size = T});
    // Three samples per texel along each edge, texel-aligned and in between.
    const SeamReport r = measure_seams(m, atlas, n, T, 3 * (T - 1), kTolerance);
    EXPECT_EQ(r.edges, m.num_edges());  // every edge, not a sample of them
    EXPECT_EQ(r.bad_edges, 0u) << "largest difference " << r.max_diff;
    EXPECT_LE(r.max_diff, kTolerance);
    EXPECT_GT(r.spread, 3.0);  // the edges show texture, not one flat colour
    RecordProperty("max_diff_n" + std::to_string(n), std::to_string(r.max_diff));
  }
}

TEST(Seams, EveryQuadMeshOfTheFixtureIsSeamless) {
  const RgbaImage source = procedural_texture(128, 5);
  const int n = 4, T = 32;
  const RgbaImage atlas = synthesize_tiles(source, {.n = n, .seed = 2, .tile_size = T});
  for (auto& [name, mesh0] : quad_meshes()) {
    SCOPED_TRACE(name);
    Mesh m = mesh0;
    tile_texture(m, {.n = n, .seed = 17});
    const SeamReport r = measure_seams(m, atlas, n, T, 2 * (T - 1), kTolerance);
    EXPECT_EQ(r.edges, m.num_edges());
    EXPECT_EQ(r.bad_edges, 0u) << "largest difference " << r.max_diff;
  }
}

// The measurement can fail: the same atlas under coordinates that ignore the edge
// colouring shows seams on most edges.
TEST(Seams, TheMeasurementSeesSeamsWhenTheColouringIsIgnored) {
  NamedMesh g = genus3_quad_mesh();
  const RgbaImage source = procedural_texture(128, 5);
  const int n = 2, T = 32;
  const RgbaImage atlas = synthesize_tiles(source, {.n = n, .seed = 2, .tile_size = T});

  // (a) Each quad's tile coordinates turned by one corner: the right tiles, wrongly oriented.
  Mesh turned = g.mesh;
  tile_texture(turned, {.n = n, .seed = 1});
  for (FaceId f : turned.faces()) {
    std::vector<Vec2> t;
    for (CornerId c : turned.face_corners(f)) t.push_back(turned.texcoord(c));
    int j = 0;
    for (CornerId c : turned.face_corners(f)) turned.set_texcoord(c, t[(j++ + 1) % 4]);
  }
  const SeamReport a = measure_seams(turned, atlas, n, T, 2 * (T - 1), kTolerance);
  EXPECT_GT(a.bad_edges, a.edges / 2);
  EXPECT_GT(a.max_diff, 20.0);

  // (b) Every quad on tile (0, 0): a plain repeat of one tile.
  Mesh same = g.mesh;
  random_texture_coordinates(same, {.seed = 3});
  for (CornerId c : same.corners()) same.set_texcoord(c, same.texcoord(c) / double(n * n));
  const SeamReport b = measure_seams(same, atlas, n, T, 2 * (T - 1), kTolerance);
  EXPECT_GT(b.bad_edges, b.edges / 2);
}

}  // namespace
}  // namespace topmod
