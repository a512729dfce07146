// The high-genus parameters, declared once: the C++ functions and the command line refuse
// the same values in the same words, the registry lists them where it always did, the
// sc-* keys fill the Scherk-Collins options, refusals name faces by rank, and each
// operator's face estimate matches what it makes.
#include <gtest/gtest.h>

#include <functional>

#include "dlfl/geometry.h"
#include "hg_support.h"
#include "highgenus/handles.h"
#include "highgenus/menger.h"
#include "highgenus/multi_face_handle.h"
#include "highgenus/register.h"
#include "highgenus/rind.h"
#include "highgenus/sierpinski.h"
#include "highgenus/torus.h"
#include "highgenus/wireframe.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

const Registry& registry() {
  static const Registry reg = [] {
    Registry r;
    register_highgenus_operators(r);
    return r;
  }();
  return reg;
}

ParamValues parsed(const std::string& arg, const Mesh& m) {
  auto [name, raw] = split_op_argument(arg);
  const OperatorSpec* spec = registry().find(name);
  if (!spec) throw std::logic_error("no operator " + name);
  return parse_params(*spec, m, raw);
}

// The refusal `run` throws (an empty one when it throws none).
InvalidInput refusal(const std::function<void()>& run) {
  try {
    run();
  } catch (const InvalidInput& e) {
    return e;
  }
  return InvalidInput("nothing was refused");
}

std::vector<std::string> names(const OperatorSpec& s) {
  std::vector<std::string> n;
  for (const ParamSpec& p : s.params) n.push_back(p.name);
  return n;
}

// The rank of the cube face whose normal is closest to n.
uint32_t face_toward(const Mesh& m, const Vec3& n) {
  FaceId best;
  double bd = -2;
  for (FaceId f : m.faces())
    if (dot(face_normal(m, f), n) > bd) bd = dot(face_normal(m, f), n), best = f;
  return rank_of(m, best);
}

TEST(HighGenusParams, CppAndCommandLineRefuseTheSameValueInTheSameWords) {
  const Mesh cube = make_cube();
  const CornerId a = cube.first_corner(face_by_rank(cube, 0)), b = cube.first_corner(face_by_rank(cube, 1));
  const std::vector<FaceId> three = {face_by_rank(cube, 0), face_by_rank(cube, 1), face_by_rank(cube, 2)};
  struct Case {
    std::string arg, what;
    std::function<void(Mesh&)> cpp;
  };
  const std::vector<Case> cases = {
      {"create-torus:segments=2", "create-torus: segments=2 is invalid: expected an integer in 3..100",
       [](Mesh&) { create_torus({.segments = 2}); }},
      {"create-torus:sc-pinch=11", "create-torus: sc-pinch=11 is invalid: expected a number in [-1, 10]",
       [](Mesh&) {
         CreateTorusParams p;
         p.scherk.pinch = 11;
         create_torus(p);
       }},
      {"add-handle:f1=0,c1=0,f2=1,c2=0,pinch-center=0.05",
       "add-handle: pinch-center=0.05 is invalid: expected a number in [0.1, 1]",
       [&](Mesh& m) { add_handle(m, a, b, {.pinch_center = 0.05}); }},
      {"add-handle-closest:f1=0,f2=1,segments=101",
       "add-handle-closest: segments=101 is invalid: expected an integer in 1..100",
       [](Mesh& m) { add_handle_closest(m, face_by_rank(m, 0), face_by_rank(m, 1), {.segments = 101}); }},
      {"add-handle-hermite:f1=0,c1=0,f2=1,c2=0,bend-angle=90",
       "add-handle-hermite: bend-angle=90 is invalid: expected a number in [0.001, 89.999]",
       [&](Mesh& m) { add_handle_hermite(m, a, b, {.bend_angle = 90}); }},
      {"add-handle-hermite:f1=0,c1=0,f2=1,c2=0,sc-segment-skip=101",
       "add-handle-hermite: sc-segment-skip=101 is invalid: expected an integer in 0..100",
       [&](Mesh& m) {
         HermiteHandleParams p;
         p.scherk.segment_skip = 101;
         add_handle_hermite(m, a, b, p);
       }},
      {"add-handle-bezier:f1=0,c1=0,f2=1,c2=0,weight2=101",
       "add-handle-bezier: weight2=101 is invalid: expected a number in [-100, 100]",
       [&](Mesh& m) { add_handle_bezier(m, a, b, {.weight2 = 101}); }},
      {"rind-scaling:scale=-1.5", "rind-scaling: scale=-1.5 is invalid: expected a number in [-1, 1]",
       [](Mesh& m) { rind_scaling(m, {}, {.scale = -1.5}); }},
      {"rind-thickness:thickness=2", "rind-thickness: thickness=2 is invalid: expected a number in [-1, 1]",
       [](Mesh& m) { rind_thickness(m, {}, {.thickness = 2}); }},
      {"wireframe2:width=1.5", "wireframe2: width=1.5 is invalid: expected a number in [0, 1]",
       [](Mesh& m) { wireframe2(m, {.width = 1.5}); }},
      {"columns:segments=2", "columns: segments=2 is invalid: expected an integer in 3..100",
       [](Mesh& m) { columns(m, {.segments = 2}); }},
      {"sierpinski:levels=7", "sierpinski: levels=7 is invalid: expected an integer in 1..6",
       [](Mesh& m) { sierpinski(m, {.levels = 7}); }},
      {"menger-sponge:collapse-threshold=11",
       "menger-sponge: collapse-threshold=11 is invalid: expected a number in [0, 10]",
       [](Mesh& m) { menger_sponge(m, {.collapse_threshold = 11}); }},
      {"multi-face-handle:faces=0;1;2,extrude-distance=3",
       "multi-face-handle: extrude-distance=3 is invalid: expected a number in [-2, 2]",
       [&](Mesh& m) { multi_face_handle(m, three, {.extrude_distance = 3}); }},
  };
  for (const Case& c : cases) {
    const InvalidInput cli = refusal([&] { parsed(c.arg, cube); });
    Mesh m = cube;
    const InvalidInput cpp = refusal([&] { c.cpp(m); });
    EXPECT_EQ(std::string(cli.what()), c.what) << c.arg;
    EXPECT_EQ(std::string(cpp.what()), c.what) << c.arg;
    EXPECT_EQ(cpp.kind, InvalidInput::Problem::Value) << c.arg;
    EXPECT_EQ(cpp.param, cli.param) << c.arg;
    EXPECT_EQ(cpp.value, cli.value) << c.arg;
    EXPECT_EQ(m, cube) << c.arg;
  }
}

TEST(HighGenusParams, RefusalsOfOneParameterBeyondItsRangeCarryIt) {
  // A torus of m sections takes partial twists 0..m-1 (the declared range is 0..63).
  InvalidInput e = refusal([] { create_torus({.section_vertices = 4, .partial_twists = 4}); });
  EXPECT_EQ(std::string(e.what()), "create-torus: partial-twists=4 is invalid: expected an integer in 0..3");
  EXPECT_NO_THROW(create_torus({.section_vertices = 4, .partial_twists = 3}));

  Mesh cube = make_cube();
  e = refusal([&] { columns(cube, {.thickness = 0}); });
  EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
  EXPECT_EQ(e.param, "thickness");
  EXPECT_EQ(e.value, "0");

  e = refusal([&] { menger_sponge(cube, {.thickness = 0.6, .fractional = true}); });
  EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
  EXPECT_EQ(e.param, "thickness");
  EXPECT_EQ(e.value, "0.6");
  // An absolute thickness of at least half an edge (the cube's edges are 2 long).
  e = refusal([&] { menger_sponge(cube, {.thickness = 1}); });
  EXPECT_EQ(e.param, "thickness");
  EXPECT_NE(e.problem.find("half of edge"), std::string::npos) << e.what();

  HermiteHandleParams p;
  p.bend_direction = Vec3{0, 0, 0};
  e = refusal([&] {
    add_handle_hermite(cube, cube.first_corner(face_by_rank(cube, 0)), cube.first_corner(face_by_rank(cube, 1)), p);
  });
  EXPECT_EQ(e.kind, InvalidInput::Problem::Value);
  EXPECT_EQ(e.param, "bend-direction");
  EXPECT_EQ(cube, make_cube());
}

TEST(HighGenusParams, TheRegistryListsEveryParameterWhereItDid) {
  EXPECT_EQ(names(*registry().find("rind-scaling")),
            (std::vector<std::string>{"scale", "faces", "same-degree-as", "cleanup"}));
  EXPECT_EQ(names(*registry().find("rind-thickness")),
            (std::vector<std::string>{"thickness", "faces", "same-degree-as", "cleanup"}));
  const std::vector<std::string> sc = {"scherk-collins", "sc-pinch", "sc-pinch-center", "sc-pinch-width", "sc-segments",
                                       "sc-init-skip",   "sc-skip",  "sc-hole-twist",   "sc-segment-skip"};
  std::vector<std::string> hermite = {"c1",          "c2",           "segments",   "weight1",       "weight2",
                                      "symmetric",   "extra-twists", "pinch",      "pinch-center",  "bubble",
                                      "triangulate", "normal-twist", "bend-angle", "bend-direction"};
  hermite.insert(hermite.end(), sc.begin(), sc.end());
  EXPECT_EQ(names(*registry().find("add-handle-hermite")), hermite);
  std::vector<std::string> torus = {"segments", "radius", "section-vertices", "section-radius",
                                    "rotation", "twists", "partial-twists",   "triangulate"};
  torus.insert(torus.end(), sc.begin(), sc.end());
  EXPECT_EQ(names(*registry().find("create-torus")), torus);
  // The picked elements are required; the faces a rind punches are not.
  EXPECT_TRUE(registry().find("add-handle")->find_param("c1")->required);
  EXPECT_FALSE(registry().find("rind-scaling")->find_param("faces")->required);
  EXPECT_TRUE(registry().find("multi-face-handle")->find_param("faces")->required);
}

TEST(HighGenusParams, TheScherkCollinsKeysFillTheHolesOptions) {
  CreateTorusParams p;
  p.section_vertices = 4;
  p.scherk_collins = true;
  p.scherk.hole_segments = 3;
  p.scherk.init_skip = 0;
  p.scherk.segment_skip = 1;
  Mesh m;
  run_operator(*registry().find("create-torus"), m,
               parsed("create-torus:section-vertices=4,scherk-collins=true,sc-segments=3,sc-init-skip=0,"
                      "sc-segment-skip=1",
                      m));
  const CreateTorusResult t = create_torus(p);
  EXPECT_EQ(m, t.mesh);
  // 8 bands, every second one holed, holes at i = 0, 1.
  EXPECT_EQ(t.scherk_collins_holes, 8);
}

TEST(HighGenusParams, TheBezierHandleTakesItsBendAngle) {
  const Mesh cube = make_cube();
  const uint32_t top = face_toward(cube, {0, 1, 0}), bottom = face_toward(cube, {0, -1, 0});
  const std::string faces = "f1=" + std::to_string(top) + ",c1=0,f2=" + std::to_string(bottom) + ",c2=0";
  Mesh bent = cube, plain = cube;
  run_operator(*registry().find("add-handle-bezier"), bent,
               parsed("add-handle-bezier:" + faces + ",bend-angle=30", bent));
  run_operator(*registry().find("add-handle-bezier"), plain, parsed("add-handle-bezier:" + faces, plain));
  Mesh direct = cube;
  add_handle_bezier(direct, direct.first_corner(face_by_rank(direct, top)),
                    direct.first_corner(face_by_rank(direct, bottom)), {.bend_angle = 30});
  EXPECT_EQ(bent, direct);
  EXPECT_NE(bent, plain);  // the faces point away from each other: the angle shapes the curve
}

TEST(HighGenusParams, RefusalsNameFacesByRankNotBySlot) {
  // A point-sphere made after the cube's faces, then a face before it freed: its slot is
  // 6 but the CLI calls it face 5.
  Mesh m = make_cube();
  const FaceId lone = m.create_vertex({5, 5, 5}).face;
  m.delete_edge(m.edge(m.first_corner(face_by_rank(m, 0))));
  ASSERT_EQ(lone.idx, 6u);
  ASSERT_EQ(rank_of(m, lone), 5u);
  const Mesh before = m;
  InvalidInput e = refusal([&] { rind_thickness(m, {lone}); });
  EXPECT_NE(std::string(e.what()).find("face 5 "), std::string::npos) << e.what();
  e = refusal([&] { add_handle_closest(m, lone, face_by_rank(m, 0)); });
  EXPECT_EQ(std::string(e.what()), "add-handle-closest: face 5 (the first face) is an isolated vertex, not a polygon");
  e = refusal([&] { add_handle(m, m.first_corner(lone), m.first_corner(face_by_rank(m, 0))); });
  EXPECT_EQ(std::string(e.what()), "add-handle: the first corner lies in face 5, an isolated vertex, not a polygon");
  // A face that is gone has no number to give.
  e = refusal([&] { rind_thickness(m, {FaceId(99)}); });
  EXPECT_EQ(std::string(e.what()), "rind-thickness: a selected face does not exist");
  EXPECT_EQ(m, before);
}

// Each operator's estimate before it runs against the faces it made.
void expect_estimate(const Mesh& input, const std::string& arg, bool exact = true) {
  auto [name, raw] = split_op_argument(arg);
  const OperatorSpec& spec = *registry().find(name);
  ASSERT_TRUE(spec.estimate_faces) << name;
  Mesh m = input;
  const ParamValues v = parse_params(spec, m, raw);
  const double estimate = spec.estimate_faces(m, v);
  run_operator(spec, m, v);
  if (exact)
    EXPECT_EQ(estimate, double(m.num_faces())) << arg;
  else
    EXPECT_GE(estimate, double(m.num_faces())) << arg;
}

TEST(HighGenusParams, EstimatesMatchTheFacesMade) {
  const Mesh cube = make_cube(), tet = make_tetrahedron();
  const uint32_t top = face_toward(cube, {0, 1, 0}), bottom = face_toward(cube, {0, -1, 0});
  const std::string opposite = "f1=" + std::to_string(top) + ",c1=0,f2=" + std::to_string(bottom) + ",c2=0";
  expect_estimate(Mesh(), "create-torus");
  expect_estimate(Mesh(), "create-torus:segments=5,section-vertices=6,triangulate=true");
  expect_estimate(Mesh(), "create-torus:scherk-collins=true");
  expect_estimate(Mesh(), "create-torus:scherk-collins=true,sc-skip=1,sc-segment-skip=2,sc-segments=3");
  expect_estimate(cube, "add-handle:" + opposite);
  expect_estimate(cube, "add-handle:f1=0,c1=0,f2=1,c2=0,segments=3");
  expect_estimate(cube, "add-handle-closest:f1=0,f2=1");
  expect_estimate(cube, "add-handle-hermite:" + opposite + ",segments=4,triangulate=true");
  expect_estimate(cube, "add-handle-hermite:" + opposite + ",segments=6,scherk-collins=true,sc-segment-skip=1");
  expect_estimate(cube, "add-handle-bezier:" + opposite);
  expect_estimate(cube, "rind-scaling:faces=0,same-degree-as=1,cleanup=false");
  expect_estimate(cube, "rind-thickness:thickness=0");
  expect_estimate(make_octahedron(), "rind-thickness:thickness=0.2,faces=0;2,cleanup=false");
  expect_estimate(cube, "wireframe");
  expect_estimate(cube, "wireframe2:width=0.1");
  expect_estimate(cube, "columns");
  expect_estimate(cube, "columns:segments=5");
  expect_estimate(make_dodecahedron(), "columns:segments=6");
  expect_estimate(tet, "sierpinski");
  expect_estimate(cube, "sierpinski");
  expect_estimate(tet, "sierpinski:levels=2");
  expect_estimate(cube, "sierpinski:levels=3");
  expect_estimate(tet, "menger-sponge:thickness=0.3");
  // Collapses only lower the count (the cube's inner vertex faces shrink to points: 84, not 92).
  expect_estimate(cube, "menger-sponge", false);
}

}  // namespace
}  // namespace topmod::testing
