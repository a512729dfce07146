// Benchmarks of the high-genus tools (docs/performance.md, "High genus"). Each benchmark copies
// its input (untimed), applies the tool and reports
//   out_faces  faces of the result
//   ms, cpu_ms wall and thread CPU time of the tool alone (the copy excluded)
// with min and max over the repetitions.
//
//   wireframe of cube:129   99,846 quads (V 99,848, E 199,692) -> 798,768 vertices
//   menger-sponge, 3 levels from the cube (fractional thickness 1/3)
//   sierpinski, levels 3, 4, 5 from the tetrahedron
//   add-handle-hermite with 100 segments between two adjacent faces of the cube
//   multi-face-handle (convex hull) joining six cubes
//   multi-face-handle (closest edge) joining every face of a 60 x 43 torus (2,580 quads) and of
//   the spherical cube of 41 x 41 quads a side (10,086 quads)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/geometry.h"
#include "highgenus/handles.h"
#include "highgenus/menger.h"
#include "highgenus/multi_face_handle.h"
#include "highgenus/sierpinski.h"
#include "highgenus/torus.h"
#include "highgenus/wireframe.h"
#include "mesh_generator.h"
#include "ops/primitives.h"

namespace {

using namespace topmod;

constexpr int kRepetitions = 5;

double now_ns() {
  using namespace std::chrono;
  return double(duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count());
}
double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

// Runs `op` on a fresh copy of `input` each iteration; only the operation is timed.
void run(benchmark::State& state, const Mesh& input, const std::function<void(Mesh&)>& op) {
  double ns = 0, cpu = 0, faces = 0;
  for (auto _ : state) {
    Mesh m = input;
    const double t0 = now_ns(), c0 = cpu_ns();
    op(m);
    const double t1 = now_ns(), c1 = cpu_ns();
    benchmark::DoNotOptimize(m.num_faces());
    state.SetIterationTime((t1 - t0) * 1e-9);
    ns += t1 - t0;
    cpu += c1 - c0;
    faces += double(m.num_faces());
  }
  const double it = double(state.iterations());
  state.counters["out_faces"] = faces / it;
  state.counters["cpu_ms"] = cpu / it * 1e-6;
}

double vector_min(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double vector_max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)
      ->UseManualTime()
      ->Repetitions(kRepetitions)
      ->ComputeStatistics("min", vector_min)
      ->ComputeStatistics("max", vector_max)
      ->ReportAggregatesOnly(true);
}

const Mesh& grid129() {
  static const Mesh m = build_polygon_mesh(bench::generate_mesh("cube:129"));
  return m;
}

void BM_Wireframe_cube129(benchmark::State& state) {
  run(state, grid129(), [](Mesh& m) { wireframe(m); });
}
BENCHMARK(BM_Wireframe_cube129)->Apply(configure);

void BM_Menger3_cube(benchmark::State& state) {
  static const Mesh cube = make_cube();
  run(state, cube, [](Mesh& m) {
    for (int i = 0; i < 3; ++i) menger_sponge(m, {1.0 / 3, 0.0, true});
  });
}
BENCHMARK(BM_Menger3_cube)->Apply(configure);

void BM_Sierpinski_tetrahedron(benchmark::State& state) {
  static const Mesh tet = make_tetrahedron();
  const int levels = int(state.range(0));
  run(state, tet, [levels](Mesh& m) {
    for (int i = 0; i < levels; ++i) sierpinski(m);
  });
}
BENCHMARK(BM_Sierpinski_tetrahedron)->Arg(3)->Arg(4)->Arg(5)->Apply(configure);

void BM_HermiteHandle100(benchmark::State& state) {
  static const Mesh cube = make_cube();
  run(state, cube, [](Mesh& m) {
    HermiteHandleParams p;
    p.segments = 100;
    add_handle_hermite(m, m.first_corner(FaceId(0)), m.first_corner(FaceId(1)), p);
  });
}
BENCHMARK(BM_HermiteHandle100)->Apply(configure);

// Six cubes at +-3 on the axes, joined at the faces that look at the origin.
void BM_MultiFaceHandle_six_cubes(benchmark::State& state) {
  static const Mesh six = [] {
    PolygonMeshInput in;
    const Vec3 at[6] = {{3, 0, 0}, {-3, 0, 0}, {0, 3, 0}, {0, -3, 0}, {0, 0, 3}, {0, 0, -3}};
    for (const Vec3& c : at) {
      const uint32_t b = uint32_t(in.positions.size());
      for (int i = 0; i < 8; ++i)
        in.positions.push_back(c + Vec3{(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0});
      for (auto f :
           {std::vector<uint32_t>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
        for (auto& v : f) v += b;
        in.add_face(f.begin(), f.end());
      }
    }
    return build_polygon_mesh(in);
  }();
  std::vector<FaceId> inner;
  for (FaceId f : six.faces())
    if (dot(face_normal(six, f), centroid(six, f)) < 0) inner.push_back(f);
  run(state, six, [&](Mesh& m) { multi_face_handle(m, inner); });
}
BENCHMARK(BM_MultiFaceHandle_six_cubes)->Apply(configure);

// closest-edge with every face selected: each face pairs with its neighbours, and the joins
// leave long faces behind.
void closest_edge_all_faces(benchmark::State& state, const Mesh& input) {
  std::vector<FaceId> all;
  for (FaceId f : input.faces()) all.push_back(f);
  run(state, input, [&](Mesh& m) { multi_face_handle(m, all, {.method = MultiFaceHandleMethod::ClosestEdge}); });
}
void BM_MultiFaceHandleClosestEdge_torus2580(benchmark::State& state) {
  static const Mesh torus = create_torus({.segments = 60, .section_vertices = 43}).mesh;
  closest_edge_all_faces(state, torus);
}
BENCHMARK(BM_MultiFaceHandleClosestEdge_torus2580)->Apply(configure);
void BM_MultiFaceHandleClosestEdge_sphere10086(benchmark::State& state) {
  static const Mesh sphere = make_spherical_cube({.n = 41});
  closest_edge_all_faces(state, sphere);
}
BENCHMARK(BM_MultiFaceHandleClosestEdge_sphere10086)->Apply(configure);

}  // namespace

BENCHMARK_MAIN();
