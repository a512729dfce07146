// Every parameter of the full operator table is declared completely: a label, a Python
// keyword that is an identifier and unique within its operator, a soft range inside the
// hard range that holds the default, a positive step; a default that the parser accepts.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <set>

#include "app/operator_table.h"
#include "ops/primitives.h"
#include "ops/size_guard.h"

namespace topmod {
namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

TEST(Declarations, EveryParameterIsDeclaredCompletely) {
  for (const OperatorSpec& op : operator_registry().all()) {
    SCOPED_TRACE(op.name);
    EXPECT_FALSE(op.label.empty());
    std::set<std::string> python_names;
    for (const ParamSpec& p : op.params) {
      SCOPED_TRACE(p.name);
      EXPECT_FALSE(p.label.empty());
      EXPECT_TRUE(is_identifier(p.python_name)) << p.python_name;
      EXPECT_TRUE(python_names.insert(p.python_name).second) << "python name used twice: " << p.python_name;
      if (p.has_range()) {
        EXPECT_LE(p.min, p.soft_min);
        EXPECT_LT(p.soft_min, p.soft_max);
        EXPECT_LE(p.soft_max, p.max);
        EXPECT_GT(p.step, 0);
        if (!p.default_value.empty() && p.type != ParamType::Vec3) {
          const double d = std::stod(p.default_value);
          EXPECT_LE(p.soft_min, d);
          EXPECT_GE(p.soft_max, d);
        }
      }
    }
  }
}

TEST(Declarations, EveryDefaultParses) {
  // With elements left out, a default that the parser refuses shows up as a Value refusal.
  const Mesh cube = make_cube();
  for (const OperatorSpec& op : operator_registry().all()) {
    SCOPED_TRACE(op.name);
    try {
      parse_params(op, cube, {});
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.kind, InvalidInput::Problem::Missing) << e.what();
    }
  }
}

// The size guard: a result estimated past the limit is refused before anything runs,
// with the estimate in the message and the mesh unchanged; under the limit it runs.
TEST(SizeGuard, ARunawayResultIsRefusedBeforeItRuns) {
  const Registry& reg = operator_registry();
  const OperatorSpec& cc = *reg.find("catmull-clark");
  Mesh m = make_cube();
  const Mesh before = m;
  // 6 quads, four times as many per level: levels=10 gives 6,291,456 faces.
  const ParamValues ten = parse_params(cc, m, {{"levels", "10"}});
  EXPECT_EQ(cc.estimate_faces(m, ten), 6.0 * std::pow(4.0, 10));
  set_max_result_faces(1e6);
  try {
    run_operator(cc, m, ten);
    FAIL() << "levels=10 ran";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "catmull-clark: the result would have about 6,291,456 faces, more than the limit of 1,000,000 "
              "(set by topmod-cli --max-faces and in the modeler's Preferences); the mesh is unchanged");
  }
  EXPECT_TRUE(m == before);
  const OperatorSpec& dome = *reg.find("dome");
  EXPECT_THROW(run_operator(dome, m, parse_params(dome, m, {{"levels", "4"}})), InvalidInput);
  EXPECT_TRUE(m == before);
  run_operator(cc, m, parse_params(cc, m, {{"levels", "2"}}));
  EXPECT_EQ(m.num_faces(), 96u);
  set_max_result_faces(kDefaultMaxResultFaces);
}

}  // namespace
}  // namespace topmod
