// The registry entries: the command-line forms of the issue, and refusals that leave the mesh as it was.
#include "highgenus/register.h"

#include <gtest/gtest.h>

#include "hg_support.h"
#include "ops/primitives.h"

namespace topmod::testing {
namespace {

Mesh run(const Registry& reg, Mesh m, const std::string& arg) {
  auto [name, raw] = split_op_argument(arg);
  const OperatorSpec* spec = reg.find(name);
  EXPECT_NE(spec, nullptr) << name;
  run_operator(*spec, m, parse_params(*spec, m, raw));
  return m;
}

TEST(HighGenusRegistry, EveryToolIsRegistered) {
  Registry reg;
  register_highgenus_operators(reg);
  for (const char* n :
       {"create-torus", "add-handle", "add-handle-closest", "add-handle-hermite", "add-handle-bezier", "rind-scaling",
        "rind-thickness", "wireframe", "wireframe2", "columns", "sierpinski", "menger-sponge"}) {
    const OperatorSpec* s = reg.find(n);
    ASSERT_NE(s, nullptr) << n;
    EXPECT_EQ(s->category, "High genus");
  }
  EXPECT_TRUE(reg.find("create-torus")->creates_mesh);
}

TEST(HighGenusRegistry, CommandLineForms) {
  Registry reg;
  register_highgenus_operators(reg);
  Mesh w = run(reg, make_cube(), "wireframe");
  EXPECT_EQ(counts(w), (Counts{48, 120, 64, 1, 5}));
  Mesh h = run(reg, make_cube(), "add-handle:f1=0,c1=0,f2=1,c2=0");
  EXPECT_TRUE(valid_and_subdivides(h));
  EXPECT_EQ(counts(h).genus, 1);
  Mesh r = run(reg, make_octahedron(), "rind-thickness:thickness=0.2,faces=0;2");
  EXPECT_VALID(r);
  // The faces a rind reports are alive although cleanup deleted some of those it made.
  const OperatorSpec* rind = reg.find("rind-scaling");
  Mesh c = make_cube();
  const OperatorResult res = run_operator(*rind, c, parse_params(*rind, c, {{"faces", "0;1"}}));
  EXPECT_EQ(res.faces.size(), 6u);
  for (FaceId f : res.faces) EXPECT_TRUE(c.is_alive(f));
  Mesh t = run(reg, Mesh(), "create-torus:segments=5,section-vertices=4");
  EXPECT_EQ(counts(t), (Counts{20, 40, 20, 1, 1}));
  Mesh s = run(reg, make_tetrahedron(), "sierpinski:levels=2");
  EXPECT_EQ(counts(s).genus, 15);
}

TEST(HighGenusRegistry, RefusalsLeaveTheMeshUnchanged) {
  Registry reg;
  register_highgenus_operators(reg);
  const Mesh cube = make_cube();
  for (const char* arg : {"add-handle:f1=0,c1=0,f2=0,c2=2", "add-handle:f1=0,c1=0,f2=1,c2=0,segments=0",
                          "add-handle-hermite:f1=0,c1=0,f2=0,c2=1", "wireframe:thickness=2", "columns:segments=2",
                          "rind-thickness:thickness=1.5", "menger-sponge:thickness=0", "add-handle-closest:f1=3,f2=3",
                          "rind-scaling:faces=0;1;2;3;4;5", "rind-thickness:faces=all"}) {
    Mesh m = cube;
    EXPECT_THROW(run(reg, m, arg), InvalidInput) << arg;
    auto [name, raw] = split_op_argument(arg);
    try {
      run_operator(*reg.find(name), m, parse_params(*reg.find(name), m, raw));
    } catch (const InvalidInput&) {
    }
    EXPECT_EQ(m, cube) << arg;
  }
}

}  // namespace
}  // namespace topmod::testing
