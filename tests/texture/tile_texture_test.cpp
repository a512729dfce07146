// tile-texture and random-texture-coordinates (operators.md 6.1, 6.2).
#include "texture/tile_texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "support/mesh_fixtures.h"
#include "texture_test_util.h"

namespace topmod {
namespace {

using namespace testing;

// The colours f0..f3 of a textured quad, decoded straight from 6.1's formulas:
// c0 at (U, W)/n^2 with U = n f0 + f1, W = n f2 + f3.
std::array<int, 4> decode_colours(const Mesh& m, FaceId f, int n) {
  const double nn = n * n;
  const Vec2 t = m.texcoord(m.first_corner(f));
  const int U = int(std::lround(t.u * nn)), W = int(std::lround(t.v * nn));
  return {U / n, U % n, W / n, W % n};
}

TEST(TileTexture, CornersSitOnTheirTilesCornersInFaceOrder) {
  for (int n : {2, 4, 6, 8}) {
    for (auto& [name, mesh0] : quad_meshes()) {
      SCOPED_TRACE(name + " n=" + std::to_string(n));
      Mesh m = mesh0;
      const Counts before = counts(m);
      const TileTextureResult r = tile_texture(m, {.n = n, .seed = 7});
      ASSERT_VALID(m);
      EXPECT_EQ(counts(m), before);  // texture coordinates only
      EXPECT_EQ(r.faces, m.num_faces());
      EXPECT_EQ(r.edges, m.num_edges());
      ASSERT_TRUE(m.has_texcoords());
      const double nn = n * n;
      const double offsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (FaceId f : m.faces()) {
        const Vec2 t0 = m.texcoord(m.first_corner(f));
        const double U = std::round(t0.u * nn), W = std::round(t0.v * nn);
        ASSERT_GE(U, 0);
        ASSERT_LT(U, nn);
        ASSERT_GE(W, 0);
        ASSERT_LT(W, nn);
        int j = 0;
        for (CornerId c : m.face_corners(f)) {
          EXPECT_DOUBLE_EQ(m.texcoord(c).u, (U + offsets[j][0]) / nn);
          EXPECT_DOUBLE_EQ(m.texcoord(c).v, (W + offsets[j][1]) / nn);
          ++j;
        }
      }
    }
  }
}

TEST(TileTexture, TheTwoSidesOfEveryEdgeCarryComplementaryColours) {
  for (int n : {2, 4, 8}) {
    for (auto& [name, mesh0] : quad_meshes()) {
      SCOPED_TRACE(name + " n=" + std::to_string(n));
      Mesh m = mesh0;
      tile_texture(m, {.n = n, .seed = 3});
      // Each side's colour, from its face's decoded colours.
      std::map<uint32_t, int> colour;
      for (FaceId f : m.faces()) {
        const auto fc = decode_colours(m, f, n);
        int j = 0;
        for (CornerId c : m.face_corners(f)) {
          colour[c.idx] = fc[j];
          EXPECT_EQ(tile_side_colour(m, c, n), fc[j]);
          ++j;
        }
      }
      for (EdgeId e : m.edges()) {
        const int a = colour.at(m.side(e, 0).idx), b = colour.at(m.side(e, 1).idx);
        EXPECT_GE(a, 0);
        EXPECT_LT(a, n);
        EXPECT_EQ(a ^ 1, b) << "edge " << e.idx << ": colours " << a << " and " << b << " are not a pair {2k, 2k+1}";
      }
    }
  }
}

TEST(TileTexture, EveryColourIsUsedAndBothOrdersOfAPairOccur) {
  // A 12 x 10 torus: 240 edges. Each of the 4 pairs is drawn with probability 1/4 per
  // edge and gives both its members, so each of the 8 colours is expected on E/4 = 60
  // sides (standard deviation about 6.7): 30 is far below any plausible fluctuation.
  Mesh m = torus_mesh(12, 10);
  tile_texture(m, {.n = 8, .seed = 11});
  std::map<int, int> uses;
  int first_even = 0;  // edges whose primary side got the even member
  for (EdgeId e : m.edges()) {
    const int a = tile_side_colour(m, m.side(e, 0), 8);
    ++uses[a];
    ++uses[tile_side_colour(m, m.side(e, 1), 8)];
    first_even += a % 2 == 0;
  }
  ASSERT_EQ(uses.size(), 8u);
  for (auto [c, k] : uses) EXPECT_GT(k, 30) << "colour " << c;
  EXPECT_GT(first_even, int(m.num_edges()) / 4);
  EXPECT_LT(first_even, 3 * int(m.num_edges()) / 4);
}

TEST(TileTexture, SameSeedSameCoordinatesOtherSeedOthers) {
  const Mesh base = torus_mesh(8, 6);
  Mesh a = base, b = base, c = base;
  tile_texture(a, {.n = 4, .seed = 5});
  tile_texture(b, {.n = 4, .seed = 5});
  tile_texture(c, {.n = 4, .seed = 6});
  EXPECT_EQ(a.texcoord_records(), b.texcoord_records());
  EXPECT_NE(a.texcoord_records(), c.texcoord_records());
}

TEST(TileTexture, RefusesABadTilingNumberAndLeavesTheMeshAlone) {
  for (int n : {-2, 0, 1, 3, 5, 7, 10}) {
    Mesh m = cube_mesh();
    const Mesh before = m;
    try {
      tile_texture(m, {.n = n});
      ADD_FAILURE() << "n = " << n << " accepted";
    } catch (const InvalidInput& e) {
      // Outside the declared range, the range; inside it, an odd number.
      const bool in_range = n >= 2 && n <= 8;
      EXPECT_EQ(std::string(e.what()), "tile-texture: n=" + std::to_string(n) + " is invalid: expected " +
                                           (in_range ? "an even integer in 2..8" : "an integer in 2..8"));
      EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
      EXPECT_EQ(e.param, "n");
      EXPECT_EQ(e.value, std::to_string(n));
    }
    EXPECT_TRUE(m == before);
  }
}

TEST(TileTexture, TheSeedsRangeIsTheCommandLines) {
  Mesh m = cube_mesh();
  const Mesh before = m;
  EXPECT_NO_THROW(tile_texture(m, {.seed = 4294967295u}));
  m = before;
  try {
    random_texture_coordinates(m, {.seed = 4294967296u});
    ADD_FAILURE() << "a seed above 2^32 - 1 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "random-texture-coordinates: seed=4294967296 is invalid: expected an integer in 0..4294967295");
  }
  EXPECT_TRUE(m == before);
}

TEST(TileTexture, RefusesAMeshWithAFaceThatIsNotAQuad) {
  for (Mesh m : {tetrahedron_mesh(), prism_mesh(6), digon_cube_mesh()}) {
    const Mesh before = m;
    try {
      tile_texture(m, {});
      ADD_FAILURE() << "a non-quad mesh was accepted";
    } catch (const InvalidInput& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("quads only"), std::string::npos) << msg;
      EXPECT_NE(msg.find("catmull-clark"), std::string::npos) << msg;
      EXPECT_NE(msg.find("linear-vertex-insertion"), std::string::npos) << msg;
    }
    EXPECT_TRUE(m == before);
    EXPECT_FALSE(can_tile_texture(m));
  }
  EXPECT_TRUE(can_tile_texture(cube_mesh()));
  Mesh empty;
  EXPECT_THROW(tile_texture(empty, {}), InvalidInput);
}

TEST(RandomTextureCoordinates, EachQuadIsTheUnitSquareTurned) {
  Mesh m = torus_mesh(10, 8);
  const size_t faces = random_texture_coordinates(m, {.seed = 2});
  ASSERT_VALID(m);
  EXPECT_EQ(faces, m.num_faces());
  const Vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::set<int> turns;
  for (FaceId f : m.faces()) {
    // s is where c0 landed; the rest must follow counter-clockwise.
    int s = -1;
    for (int k = 0; k < 4; ++k)
      if (m.texcoord(m.first_corner(f)) == square[k]) s = k;
    ASSERT_GE(s, 0);
    turns.insert(s);
    int j = 0;
    for (CornerId c : m.face_corners(f)) EXPECT_EQ(m.texcoord(c), square[(s + j++) % 4]);
  }
  EXPECT_EQ(turns.size(), 4u);  // 80 faces: all four turns occur

  Mesh again = torus_mesh(10, 8);
  random_texture_coordinates(again, {.seed = 2});
  EXPECT_EQ(again.texcoord_records(), m.texcoord_records());
}

TEST(RandomTextureCoordinates, RefusesNonQuads) {
  Mesh m = tetrahedron_mesh();
  const Mesh before = m;
  EXPECT_THROW(random_texture_coordinates(m, {}), InvalidInput);
  EXPECT_TRUE(m == before);
}

}  // namespace
}  // namespace topmod
