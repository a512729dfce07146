// Parameters declared once (ops/params.h): the defaults are the options structs' own, the
// parsed text fills the fields, the declared ranges refuse values given as text and values
// set in C++ alike, refusals carry the parameter as data, and plural element parameters
// answer to their singular key.
#include "ops/params.h"

#include <gtest/gtest.h>

#include "ops/extrude.h"
#include "ops/local_meshes.h"

namespace topmod::testing {
namespace {

const ParamSpec& spec_named(const std::vector<ParamSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return s;
  ADD_FAILURE() << "no parameter " << name;
  static ParamSpec none;
  return none;
}

TEST(ParamSet, DefaultsAreTheStructsOwn) {
  const auto& specs = cubical_extrude_params().specs();
  const CubicalExtrudeParams p{};
  EXPECT_EQ(spec_named(specs, "length").default_value, number_text(p.length));
  EXPECT_EQ(spec_named(specs, "segments").default_value, std::to_string(p.segments));
  EXPECT_EQ(spec_named(specs, "scherk-collins").default_value, p.scherk_collins ? "true" : "false");
  EXPECT_EQ(spec_named(specs, "pinch-center").default_value, number_text(p.sc.pinch_center));
  EXPECT_EQ(spec_named(specs, "hole-twist").default_value, std::to_string(p.sc.hole_twist));
}

TEST(ParamSet, ParsedTextFillsEveryField) {
  Mesh m = cube_mesh();
  const OperatorSpec& s = local_op("extrude-cubical");
  const ParamValues v =
      parse_params(s, m, kv("faces=0,length=3.5,segments=4,rotation=30,pinch=2,hole-twist=3,triangulate-new-faces=1"));
  const CubicalExtrudeParams p = cubical_extrude_params().read(v);
  EXPECT_EQ(p.length, 3.5);
  EXPECT_EQ(p.segments, 4);
  EXPECT_EQ(p.rotation_degrees, 30);
  EXPECT_EQ(p.sc.pinch, 2);
  EXPECT_EQ(p.sc.hole_twist, 3);
  EXPECT_TRUE(p.triangulate);
  // What was not given keeps the struct's default.
  EXPECT_EQ(p.scale, CubicalExtrudeParams{}.scale);
  EXPECT_EQ(p.sc.skip, ScherkCollinsParams{}.skip);
}

TEST(ParamSet, TheDeclaredRangeRefusesTextAndStructsAlike) {
  Mesh m = cube_mesh();
  const OperatorSpec& s = local_op("extrude-cubical");
  try {
    parse_params(s, m, kv("faces=0,length=200"));
    FAIL() << "length=200 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
    EXPECT_EQ(e.op, "extrude-cubical");
    EXPECT_EQ(e.param, "length");
    EXPECT_EQ(e.value, "200");
    EXPECT_EQ(std::string(e.what()), "extrude-cubical: length=200 is invalid: expected a number in [-100, 100]");
  }
  CubicalExtrudeParams p;
  p.sc.hole_segments = 0;
  const Mesh before = m;
  try {
    extrude_cubical(m, {face_by_rank(m, 0)}, p);
    FAIL() << "hole-segments=0 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.param, "hole-segments");
    EXPECT_EQ(std::string(e.what()), "extrude-cubical: hole-segments=0 is invalid: expected an integer in 1..100");
  }
  EXPECT_TRUE(m == before);
}

TEST(ParamSet, RefusalsAreWordedForEachFrontEnd) {
  Mesh m = cube_mesh();
  const OperatorSpec& s = local_op("extrude-cubical");
  try {
    parse_params(s, m, kv("faces=0,rotation=400"));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(word_refusal(e, &s, Wording::Cli), e.what());
    EXPECT_EQ(word_refusal(e, &s, Wording::Panel),
              "Rotation (degrees): 400 is not valid: expected a number in [0, 360]");
  }
  try {
    parse_params(s, m, {});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.kind, InvalidInput::Problem::Missing);
    EXPECT_EQ(std::string(e.what()), "extrude-cubical: needs faces= (the faces to extrude (or all))");
    EXPECT_EQ(word_refusal(e, &s, Wording::Panel), "Faces is needed: pick the faces to extrude (or all)");
  }
}

TEST(ParamSet, PluralElementsAnswerToTheSingularKey) {
  const Mesh m0 = cube_mesh();
  for (const char* name : {"extrude-cubical", "extrude-dome", "stellate-face"}) {
    SCOPED_TRACE(name);
    const OperatorSpec& s = local_op(name);
    Mesh a = m0, b = m0;
    run_text(s, a, "faces=2");
    run_text(s, b, "face=2");
    EXPECT_TRUE(a == b);
    Mesh c = m0;
    try {
      run_text(s, c, "faces=1,face=2");
      FAIL() << "both keys accepted";
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.kind, InvalidInput::Problem::Both);
      EXPECT_EQ(std::string(e.what()), std::string(name) + ": give faces= or face=, not both");
    }
    EXPECT_TRUE(c == m0);
  }
}

TEST(ParamSpec, DerivedPartsFollowTheDeclaration) {
  ParamSpec p = number("pinch-center", 0.1, 1, "where the pinch is").with_default("0.5");
  complete_param(p);
  EXPECT_EQ(p.label, "Pinch center");
  EXPECT_EQ(p.python_name, "pinch_center");
  EXPECT_EQ(p.soft_min, 0.1);
  EXPECT_EQ(p.soft_max, 1);
  EXPECT_GT(p.step, 0);
  EXPECT_LE(p.step, 0.01);
  // A range standing in for "unbounded" gets a slider span around zero and the default,
  // inside the hard range; an angle keeps its whole range.
  ParamSpec a = number("rotation", 0, 360, "r").with_default("0");
  complete_param(a);
  EXPECT_EQ(a.soft_min, 0);
  EXPECT_EQ(a.soft_max, 360);
  ParamSpec w = number("weight", -1e6, 1e6, "w").with_default("25");
  complete_param(w);
  EXPECT_LE(w.soft_min, 0);
  EXPECT_GE(w.soft_max, 25);
  EXPECT_EQ(w.soft_min, -250);
  EXPECT_EQ(w.soft_max, 275);
  // A Python keyword gets a trailing underscore.
  ParamSpec k = flag("global", "g");
  complete_param(k);
  EXPECT_EQ(k.python_name, "global_");
  EXPECT_EQ(pick_kind(ParamType::Faces), PickKind::Face);
  EXPECT_EQ(pick_count(ParamType::Corner), 1);
  EXPECT_EQ(pick_count(ParamType::Edges), 0);
  EXPECT_EQ(pick_count(ParamType::Double), -1);
  EXPECT_EQ(faces("faces", "f").aliases, std::vector<std::string>{"face"});
}

TEST(Registry, AKeyDeclaredTwiceIsRefusedAtRegistration) {
  Registry r;
  OperatorSpec s = operator_spec("Test", "twice", "d", {faces("faces", "f"), face("face", "g")}, {});
  EXPECT_THROW(r.add(s), std::logic_error);
}

}  // namespace
}  // namespace topmod::testing
