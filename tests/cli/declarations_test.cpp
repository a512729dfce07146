// Every parameter of the full operator table is declared completely: a label, a Python
// keyword that is an identifier and unique within its operator, a soft range inside the
// hard range that holds the default, a positive step; a default that the parser accepts.
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include "app/operator_table.h"
#include "ops/primitives.h"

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

}  // namespace
}  // namespace topmod
