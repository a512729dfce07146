// Registry entries of the conversion, preservation and miscellaneous stellation
// schemes: names, groups, parameters with the ranges of docs/operators.md, levels.
#include <gtest/gtest.h>

#include "dlfl/errors.h"
#include "ops/registry.h"
#include "remesh/conversion.h"
#include "remesh/scheme_fixtures.h"

namespace topmod::testing {
namespace {

Registry conversion_registry() {
  Registry reg;
  register_remesh_conversion_operators(reg);
  return reg;
}

struct Expected {
  const char* name;
  const char* group;
  std::vector<std::tuple<const char*, double, double, double>> params;  // name, default, min, max
};

TEST(ConversionRegistry, EveryEntryHasItsGroupParametersAndLevels) {
  const Registry reg = conversion_registry();
  const std::vector<Expected> want = {
      {"double-stellate", "Triangles", {{"offset", 0.0, 0.0, 1.0}}},
      {"1264", "Triangles", {{"scale", 0.7, 0.0, 1.0}}},
      {"dual-1264", "Hexagons", {{"scale", 0.7, 0.0, 1.0}}},
      {"stellate-edge-removal", "Quads", {}},
      {"pentagonalization", "Pentagons", {{"offset", 0.0, 0.0, 1.0}}},
      {"cubic-pentagonalization", "Pentagons", {{"offset", 0.0, 0.0, 1.0}}},
      {"dual-pentagonalization", "Duals", {{"offset", 0.0, 0.0, 1.0}}},
      {"loop-style", "Triangles", {{"length", 1.0, 0.0, 1.0}}},
      {"dual-loop-style", "Hexagons", {{"twist", 0.0, 0.0, 1.0}, {"weight", 0.0, 0.0, 1.0}}},
      {"dual-loop", "Subdivision", {}},
      {"dual-hexagon-preserving", "Triangles", {{"twist", 0.0, 0.0, 1.0}, {"weight", 0.0, 0.0, 1.0}}},
      {"checkerboard", "Quads", {{"thickness", 0.33, 0.0, 0.5}}},
      {"dual-checkerboard", "Duals", {{"thickness", 0.33, 0.0, 0.5}}},
      {"pentagon-preserving", "Pentagons", {{"scale", 0.75, 0.0, 1.0}}},
      {"dual-pentagon-preserving", "Duals", {{"scale", 0.75, 0.0, 1.0}}},
      {"double-stellate-misc", "Quads", {{"height", 0.0, -1.0, 1.0}, {"curve", 0.0, -1.0, 1.0}}},
      {"fractal", "Triangles", {{"multiplier", 1.0, 0.0, 2.0}}},
  };
  EXPECT_EQ(reg.all().size(), want.size());
  for (const Expected& w : want) {
    SCOPED_TRACE(w.name);
    const OperatorSpec* s = reg.find(w.name);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->category, "Remeshing");
    EXPECT_EQ(s->group, w.group);
    // levels comes first (as for every remeshing scheme), then the scheme's own.
    ASSERT_EQ(s->params.size(), w.params.size() + 1);
    for (size_t i = 0; i < w.params.size(); ++i) {
      const auto& [name, def, lo, hi] = w.params[i];
      const ParamSpec& p = s->params[i + 1];
      EXPECT_EQ(p.name, name);
      EXPECT_EQ(p.type, ParamType::Double);
      EXPECT_DOUBLE_EQ(std::stod(p.default_value), def);
      EXPECT_EQ(p.min, lo);
      EXPECT_EQ(p.max, hi);
    }
    const ParamSpec& levels = s->params.front();
    EXPECT_EQ(levels.name, "levels");
    EXPECT_EQ(levels.type, ParamType::Int);
    EXPECT_EQ(levels.default_value, "1");
    EXPECT_EQ(levels.min, 1);
    EXPECT_EQ(levels.max, 10);
  }
}

TEST(ConversionRegistry, RootFourAndHexagonPreservingAreAliases) {
  const Registry reg = conversion_registry();
  ASSERT_NE(reg.find("root4"), nullptr);
  EXPECT_EQ(reg.find("root4"), reg.find("dual-loop-style"));
  EXPECT_EQ(reg.find("hexagon-preserving"), reg.find("dual-loop-style"));
}

TEST(ConversionRegistry, LevelsRepeatTheScheme) {
  const Registry reg = conversion_registry();
  const OperatorSpec* s = reg.find("pentagonalization");
  Mesh m = cube_mesh();
  run_operator(*s, m, parse_params(*s, m, {{"levels", "2"}}));
  ASSERT_VALID(m);
  // Once: 38/60/24 (all pentagons); twice: V+2E+F = 38+120+24, E' = 300, F' = 120.
  EXPECT_EQ(counts(m), (Counts{182, 300, 120, 1, 0}));
  Mesh t = cube_mesh();
  const OperatorSpec* r4 = reg.find("root4");
  run_operator(*r4, t, parse_params(*r4, t, {{"levels", "3"}, {"twist", "0.2"}}));
  ASSERT_VALID(t);
  // V' = V+2E, E' = 4E, F' = F+E: 8/12/6 -> 32/48/18 -> 128/192/66 -> 512/768/258.
  EXPECT_EQ(counts(t), (Counts{512, 768, 258, 1, 0}));
}

TEST(ConversionRegistry, OutOfRangeValuesAreRefusedAndTheMeshKept) {
  const Registry reg = conversion_registry();
  const Mesh cube = cube_mesh();
  const OperatorSpec* cb = reg.find("checkerboard");
  EXPECT_THROW(parse_params(*cb, cube, {{"thickness", "0.6"}}), InvalidInput);
  EXPECT_THROW(parse_params(*cb, cube, {{"levels", "0"}}), InvalidInput);
  EXPECT_THROW(parse_params(*cb, cube, {{"levels", "11"}}), InvalidInput);
  // A refusal inside the scheme (here a range check reached by calling the run
  // function with values parse_params never produces) leaves the mesh unchanged.
  Mesh m = cube;
  ParamValues v = parse_params(*cb, m, {});
  v.set("thickness", 0.9);
  EXPECT_THROW(run_operator(*cb, m, v), InvalidInput);
  EXPECT_TRUE(m == cube);
}

}  // namespace
}  // namespace topmod::testing
