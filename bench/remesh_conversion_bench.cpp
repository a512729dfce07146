// Benchmarks of the conversion and preservation schemes (docs/performance.md,
// "Remeshing: conversion schemes"). Each benchmark applies one scheme once to a
// procedural mesh built beforehand (untimed) and reports
//   out_faces        faces of the result
//   ns_per_out_face      wall time of one application / out_faces
//   cpu_ns_per_out_face  the same with the thread's CPU time (what a loaded machine
//                        does not distort)
// as mean, median, stddev, min and max over the repetitions.
//
//   cube:130   101,400 quads  (V 101,402, E 202,800)
//   ico:7      327,680 triangles (V 163,842, E 491,520)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "mesh_generator.h"
#include "remesh/conversion.h"
#include "remesh/misc_schemes.h"
#include "remesh/preservation.h"

namespace {

using namespace topmod;

constexpr int kRepetitions = 5;

double now_ns() {
  using namespace std::chrono;
  return double(duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count());
}

// CPU time of this thread: on a shared, loaded machine the honest cost of the work.
double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

const Mesh& input(const std::string& spec) {
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(spec);
  if (it == cache.end()) it = cache.emplace(spec, build_polygon_mesh(bench::generate_mesh(spec))).first;
  return it->second;
}

void run_scheme(benchmark::State& state, const std::string& spec, const std::function<Mesh(const Mesh&)>& scheme) {
  const Mesh& in = input(spec);
  double ns = 0, cpu = 0, faces = 0;
  for (auto _ : state) {
    const double t0 = now_ns(), c0 = cpu_ns();
    Mesh out = scheme(in);
    const double t1 = now_ns(), c1 = cpu_ns();
    benchmark::DoNotOptimize(out.num_faces());
    ns += t1 - t0;
    cpu += c1 - c0;
    faces += double(out.num_faces());
  }
  state.counters["out_faces"] = faces / double(state.iterations());
  state.counters["ns_per_out_face"] = ns / faces;
  state.counters["cpu_ns_per_out_face"] = cpu / faces;
}

double vector_min(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double vector_max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

#define TOPMOD_SCHEME_BENCH(label, spec, call)                                                \
  BENCHMARK_CAPTURE(run_scheme, label, std::string(spec), [](const Mesh& m) { return call; }) \
      ->Name("BM_" #label "/" spec)                                                           \
      ->Unit(benchmark::kMillisecond)                                                         \
      ->Repetitions(kRepetitions)                                                             \
      ->ComputeStatistics("min", vector_min)                                                  \
      ->ComputeStatistics("max", vector_max)                                                  \
      ->ReportAggregatesOnly(true)

TOPMOD_SCHEME_BENCH(Pentagonalization, "cube:130", pentagonalization(m));
TOPMOD_SCHEME_BENCH(StellateEdgeRemoval, "cube:130", stellate_edge_removal(m));
TOPMOD_SCHEME_BENCH(DoubleStellate, "cube:130", double_stellate(m, {0.1}));
TOPMOD_SCHEME_BENCH(DualTwelveSixFour, "cube:130", dual_twelve_six_four(m));
TOPMOD_SCHEME_BENCH(LoopStyle, "ico:7", loop_style(m, {0.5}));
TOPMOD_SCHEME_BENCH(DualLoopStyle, "cube:130", dual_loop_style(m, {0.2, 0.3}));
TOPMOD_SCHEME_BENCH(Checkerboard, "cube:130", checkerboard(m));
TOPMOD_SCHEME_BENCH(PentagonPreserving, "cube:130", pentagon_preserving(m));
TOPMOD_SCHEME_BENCH(Fractal, "cube:130", fractal(m));
// Composites: dual, scheme, dual.
TOPMOD_SCHEME_BENCH(DualPentagonalization, "cube:130", dual_pentagonalization(m));
TOPMOD_SCHEME_BENCH(TwelveSixFour, "cube:130", twelve_six_four(m));
TOPMOD_SCHEME_BENCH(DualCheckerboard, "cube:130", dual_checkerboard(m));

}  // namespace

BENCHMARK_MAIN();
