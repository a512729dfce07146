// Progress and cancellation inside one step of a scheme (remesh/step_progress.h): a single
// large step moves the progress bar and can be stopped half way, leaving the mesh as it was.
#include "remesh/step_progress.h"

#include <gtest/gtest.h>

#include <vector>

#include "ops/registry.h"
#include "remesh/conversion.h"
#include "remesh/remesh_operators.h"
#include "remesh/subdivision.h"
#include "remesh/triangulation.h"
#include "remesh_registry.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

// A cube after 6 Catmull-Clark steps: 24,576 quads, 98,304 corners, so a loop over the
// corners reports at 0 and at 65,536.
const Mesh& big_quads() {
  static const Mesh m = [] {
    Mesh c = cube_mesh();
    for (int i = 0; i < 6; ++i) c = catmull_clark(c);
    return c;
  }();
  return m;
}
const Mesh& big_triangles() {
  static const Mesh m = loop(triangulate(big_quads()));
  return m;
}

struct Case {
  const char* scheme;
  const Mesh& (*input)();
};
const Case kCases[] = {{"catmull-clark", big_quads}, {"linear-vertex-insertion", big_quads},
                       {"doo-sabin", big_quads},     {"dual", big_quads},
                       {"loop", big_triangles},      {"sqrt3", big_triangles}};

TEST(StepProgress, OneStepReportsFractionsInsideItInOrder) {
  const Registry reg = remesh_registry();
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.scheme);
    const OperatorSpec& s = *reg.find(c.scheme);
    Mesh m = c.input();
    std::vector<double> seen;
    OperatorContext ctx;
    ctx.progress = [&](double f) {
      seen.push_back(f);
      return true;
    };
    run_operator(s, m, parse_params(s, m, {{"levels", "1"}}), ctx);
    ASSERT_VALID(m);
    size_t inside = 0;
    for (size_t i = 0; i < seen.size(); ++i) {
      EXPECT_GE(seen[i], 0.0);
      EXPECT_LE(seen[i], 1.0);
      if (i > 0) {
        EXPECT_GE(seen[i], seen[i - 1]) << "at report " << i;
      }
      inside += seen[i] > 0 && seen[i] < 1;
    }
    EXPECT_GE(inside, 1u) << "no report inside the step";
    EXPECT_EQ(seen.back(), 1.0);
  }
}

TEST(StepProgress, CancellingInsideAStepLeavesTheMeshAsItWas) {
  const Registry reg = remesh_registry();
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.scheme);
    const OperatorSpec& s = *reg.find(c.scheme);
    Mesh m = c.input();
    const Mesh before = m;
    bool stopped_inside = false;
    OperatorContext ctx;
    ctx.progress = [&](double f) {
      if (f > 0 && f < 1) stopped_inside = true;
      return !(f > 0 && f < 1);  // go on at the level boundary, stop at the first report inside
    };
    EXPECT_THROW(run_operator(s, m, parse_params(s, m, {{"levels", "1"}}), ctx), Cancelled);
    EXPECT_TRUE(stopped_inside);
    EXPECT_TRUE(m == before);
    ASSERT_VALID(m);
  }
}

TEST(StepProgress, APartMapsIntoItsRangeOfTheStep) {
  std::vector<double> seen;
  const std::function<void(double)> outer = [&](double f) { seen.push_back(f); };
  StepProgressScope scope(outer);
  {
    StepProgressPart part(0.25, 0.5);
    for (uint64_t k = 0; k < 2 * 65536; ++k) step_progress(k, 2 * 65536);
  }
  step_progress(0, 10, 0.75, 1);
  EXPECT_EQ(seen, (std::vector<double>{0.25, 0.375, 0.75}));
}

}  // namespace
}  // namespace topmod::testing
