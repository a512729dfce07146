// The remeshing steps' threads (remesh/step_threads.h): the ranges cover every element
// once, an exception of either range reaches the caller after both are done, and a step
// gives the same mesh, byte for byte, on one thread and on two. Also run under
// ThreadSanitizer (scripts/run_tests.sh).
#include "remesh/step_threads.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "dlfl/validate.h"
#include "remesh/subdivision.h"
#include "support/mesh_fixtures.h"

namespace topmod {
namespace {

// Restores the default thread count when a test ends, whatever it set.
struct ThreadCount {
  explicit ThreadCount(unsigned n) { set_step_threads(n); }
  ~ThreadCount() { set_step_threads(0); }
};

TEST(StepThreads, SetCountWinsAndZeroRestoresTheDefault) {
  const unsigned by_default = step_threads();
  EXPECT_GE(by_default, 1u);
  {
    ThreadCount two(2);
    EXPECT_EQ(step_threads(), 2u);
    set_step_threads(1);
    EXPECT_EQ(step_threads(), 1u);
  }
  EXPECT_EQ(step_threads(), by_default);
}

TEST(StepThreads, RangesCoverEveryElementOnceInOrder) {
  for (unsigned threads : {1u, 2u, 3u}) {
    ThreadCount count(threads);
    // Below two ranges' worth one range runs; at 3 * kMinRangePerThread + 7, `threads` do.
    for (uint32_t n : {0u, 1u, kMinRangePerThread, 2 * kMinRangePerThread - 1, 3 * kMinRangePerThread + 7}) {
      std::vector<std::atomic<uint32_t>> seen(n);
      std::atomic<uint32_t> ranges{0};
      std::vector<std::thread::id> ran_on(n);
      split_range(n, [&](uint32_t b, uint32_t e) {
        ++ranges;
        EXPECT_LE(b, e);
        for (uint32_t k = b; k < e; ++k) ++seen[k];
      });
      for (uint32_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], 1u) << "element " << k << " of " << n;
      const uint32_t expected = std::max<uint32_t>(1, std::min<uint32_t>(threads, n / kMinRangePerThread));
      EXPECT_EQ(ranges, expected) << n << " elements, " << threads << " threads";
    }
  }
}

TEST(StepThreads, TheFirstRangeRunsOnTheCallingThread) {
  ThreadCount two(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id first, second;
  split_range(2 * kMinRangePerThread,
              [&](uint32_t b, uint32_t) { (b == 0 ? first : second) = std::this_thread::get_id(); });
  EXPECT_EQ(first, caller);
  EXPECT_NE(second, caller);
}

TEST(StepThreads, AnExceptionOfEitherRangeReachesTheCallerAfterBothEnd) {
  ThreadCount two(2);
  const uint32_t n = 2 * kMinRangePerThread;
  for (uint32_t throwing_range : {0u, 1u}) {
    std::atomic<uint32_t> finished{0};
    EXPECT_THROW(split_range(n,
                             [&](uint32_t b, uint32_t) {
                               const bool mine = (b == 0) == (throwing_range == 0);
                               ++finished;
                               if (mine) throw std::runtime_error("stop");
                             }),
                 std::runtime_error);
    EXPECT_EQ(finished, 2u);  // both ranges ran to their end before the throw left
  }
}

// The 393,216-corner cube (7 Catmull-Clark steps of the cube): large enough for two ranges.
const Mesh& big_cube() {
  static const Mesh m = [] {
    ThreadCount one(1);
    Mesh c = testing::cube_mesh();
    for (int i = 0; i < 7; ++i) c = catmull_clark(c);
    return c;
  }();
  return m;
}

// The inputs: closed; open (three holes, so the rim rules and the rejoining run); with
// materials; with texture coordinates.
std::vector<std::pair<std::string, Mesh>> inputs() {
  std::vector<std::pair<std::string, Mesh>> in;
  in.emplace_back("closed", big_cube());
  Mesh open = big_cube();
  for (uint32_t f : {0u, 40000u, 77777u}) open.set_boundary(FaceId(f), true);
  in.emplace_back("open", std::move(open));
  Mesh painted = big_cube();
  const uint32_t red = painted.add_material("red"), blue = painted.add_material("blue");
  for (uint32_t f = 0; f < painted.face_capacity(); f += 3) painted.set_material(FaceId(f), f % 2 ? red : blue);
  in.emplace_back("materials", std::move(painted));
  Mesh textured = big_cube();
  textured.enable_texcoords();
  for (CornerId c : textured.corners()) {
    const Vec3& p = textured.position(textured.vertex(c));
    textured.set_texcoord(c, {p.x + 0.5 * p.z, p.y - 0.25 * p.z});
  }
  in.emplace_back("textured", std::move(textured));
  return in;
}

TEST(StepThreads, OneAndTwoThreadsMakeTheSameMesh) {
  for (const auto& [name, input] : inputs()) {
    for (auto [scheme, step] :
         {std::pair{"catmull-clark", &catmull_clark}, std::pair{"linear-vertex-insertion", &linear_vertex_insertion}}) {
      Mesh one, two;
      {
        ThreadCount count(1);
        one = step(input);
      }
      {
        ThreadCount count(2);
        two = step(input);
      }
      // The exact result: every input corner makes a quad, but the four quads of a hole
      // (the three holes are quads apart from each other) are one hole again.
      const size_t holes = name == "open" ? 3 : 0;
      EXPECT_EQ(two.num_faces(), input.num_corners() - 3 * holes) << name << ", " << scheme;
      EXPECT_TRUE(validate(two).ok()) << name << ", " << scheme;
      EXPECT_TRUE(one == two) << name << ", " << scheme << ": one and two threads differ";
    }
  }
}

}  // namespace
}  // namespace topmod
