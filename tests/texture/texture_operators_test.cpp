// The registry entries of the texturing tools.
#include "texture/texture_operators.h"

#include <gtest/gtest.h>

#include "app/operator_table.h"
#include "support/mesh_fixtures.h"
#include "texture/tile_texture.h"

namespace topmod {
namespace {

using namespace testing;

Registry texture_registry() {
  Registry reg;
  register_texture_operators(reg);
  return reg;
}

TEST(TextureOperators, AreInTheApplicationsTableUnderTexture) {
  const Registry& reg = operator_registry();
  for (const char* name : {"tile-texture", "random-texture-coordinates"}) {
    const OperatorSpec* s = reg.find(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->category, "Texture");
  }
}

TEST(TextureOperators, TileTextureThroughTheRegistryMatchesTheFunction) {
  const Registry reg = texture_registry();
  const OperatorSpec* s = reg.find("tile-texture");
  ASSERT_NE(s, nullptr);
  Mesh m = torus_mesh(6, 4);
  run_operator(*s, m, parse_params(*s, m, {{"n", "4"}, {"seed", "9"}}));
  ASSERT_VALID(m);
  Mesh direct = torus_mesh(6, 4);
  tile_texture(direct, {.n = 4, .seed = 9});
  EXPECT_EQ(m.texcoord_records(), direct.texcoord_records());

  // Defaults: n = 2, seed = 1 (operators.md 6.1 gives n's default).
  Mesh d = torus_mesh(6, 4);
  run_operator(*s, d, parse_params(*s, d, {}));
  Mesh d2 = torus_mesh(6, 4);
  tile_texture(d2, {.n = 2, .seed = 1});
  EXPECT_EQ(d.texcoord_records(), d2.texcoord_records());
}

TEST(TextureOperators, TheCommandLineAndTheFunctionRefuseInTheSameWords) {
  const Registry reg = texture_registry();
  const OperatorSpec* s = reg.find("tile-texture");
  Mesh m = cube_mesh();
  std::string cli, cpp;
  try {
    parse_params(*s, m, {{"n", "10"}});
  } catch (const InvalidInput& e) {
    cli = e.what();
  }
  try {
    tile_texture(m, {.n = 10});
  } catch (const InvalidInput& e) {
    cpp = e.what();
  }
  EXPECT_EQ(cli, "tile-texture: n=10 is invalid: expected an integer in 2..8");
  EXPECT_EQ(cpp, cli);
}

TEST(TextureOperators, EstimatesKeepTheFaceCount) {
  const Registry reg = texture_registry();
  for (const char* name : {"tile-texture", "random-texture-coordinates"}) {
    const OperatorSpec* s = reg.find(name);
    ASSERT_TRUE(s->estimate_faces) << name;
    Mesh m = torus_mesh(6, 4);
    const ParamValues v = parse_params(*s, m, {});
    EXPECT_EQ(s->estimate_faces(m, v), 24.0) << name;
    run_operator(*s, m, v);
    EXPECT_EQ(m.num_faces(), 24u) << name;
  }
}

TEST(TextureOperators, RefusalsNameTheProblemAndRestoreTheMesh) {
  const Registry reg = texture_registry();
  const OperatorSpec* s = reg.find("tile-texture");
  Mesh m = cube_mesh();
  EXPECT_THROW(parse_params(*s, m, {{"n", "10"}}), InvalidInput);  // outside 2..8
  EXPECT_THROW(parse_params(*s, m, {{"n", "x"}}), InvalidInput);
  // Odd n is inside the range, so the operator itself refuses it.
  const Mesh before = m;
  EXPECT_THROW(run_operator(*s, m, parse_params(*s, m, {{"n", "3"}})), InvalidInput);
  EXPECT_TRUE(m == before);
  Mesh tri = tetrahedron_mesh();
  const Mesh tri_before = tri;
  try {
    run_operator(*s, tri, parse_params(*s, tri, {}));
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("catmull-clark"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(tri == tri_before);
  const OperatorSpec* r = reg.find("random-texture-coordinates");
  ASSERT_NE(r, nullptr);
  EXPECT_THROW(run_operator(*r, tri, parse_params(*r, tri, {})), InvalidInput);
  EXPECT_TRUE(tri == tri_before);
}

}  // namespace
}  // namespace topmod
