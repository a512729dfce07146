// Benchmarks of the DLFL core (issue targets in docs/performance.md, "Core and files"):
//
//   BM_HeldBytesPerFace   cube:408 (998,784 quads): bytes the built mesh holds per face,
//                         as Mesh::memory_bytes() / F and as the process's RSS growth / F
//   BM_BuildPolygonMesh   cube:408 from index arrays through the validating builder
//   BM_InsertOnly         cube:256 (393,216 quads): split 100,000 distinct random faces
//                         (mt19937_64 seed 42, random order), each quad by an edge from
//                         its corner 0 to its corner 2
//   BM_InsertThenDelete   the same 100,000 splits, then the 100,000 new edges deleted again
//                         (last inserted first), which gives back the starting surface
//   BM_InsertDeletePairs  the same faces, each split and merged back at once
//   BM_Stats              compute_stats() of cube:408 (what topmod-cli --stats counts)
//   BM_Validate           validate() of cube:408 (its "valid" field)
//
// Every benchmark runs one batch per repetition (Iterations(1)) and reports min/max over
// the repetitions. Per-operation counters are measured with their own clock around the
// operations only (the untimed copy of the starting mesh is left out):
//   ns_per_insert   BM_InsertOnly: time / 100,000 insert_edge calls
//   ns_per_face     the two delete benchmarks: time / 100,000 faces, each face being one
//                   insert_edge plus one delete_edge
//   ns_per_call     the same time / 200,000 core operator calls
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>

#include "dlfl/builder.h"
#include "dlfl/mesh.h"
#include "dlfl/stats.h"
#include "dlfl/validate.h"
#include "mesh_generator.h"

namespace {

using namespace topmod;

constexpr int kRepetitions = 5;
constexpr size_t kOps = 100000;

double now_ns() {
  using namespace std::chrono;
  return double(duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count());
}

// Resident set size of the process, from /proc/self/statm.
size_t rss_bytes() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return size_t(resident) * size_t(sysconf(_SC_PAGESIZE));
}

double vector_min(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double vector_max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

const PolygonMeshInput& cube408() {
  static const PolygonMeshInput in = bench::generate_mesh("cube:408");
  return in;
}

// The split workload: the starting mesh and the faces to split, in the order visited.
struct SplitWorkload {
  Mesh base;
  std::vector<FaceId> faces;
};

const SplitWorkload& split_workload() {
  static const SplitWorkload w = [] {
    SplitWorkload s;
    s.base = build_polygon_mesh(bench::generate_mesh("cube:256"));
    // kOps distinct faces in random order: the first kOps steps of a Fisher-Yates shuffle.
    const size_t n = s.base.num_faces();
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937_64 rng(42);
    for (size_t i = 0; i < kOps; ++i) std::swap(order[i], order[i + rng() % (n - i)]);
    for (size_t i = 0; i < kOps; ++i) s.faces.push_back(FaceId(order[i]));  // the built mesh is compact
    return s;
  }();
  return w;
}

// Splits quad f by an edge between its corners 0 and 2.
InsertEdgeResult split_quad(Mesh& m, FaceId f) {
  const CornerId c0 = m.first_corner(f);
  return m.insert_edge(c0, m.next(m.next(c0)));
}

// Untimed check that a batch did what it claims (a benchmark of wrong work is worthless).
void expect_counts(benchmark::State& state, const Mesh& m, size_t v, size_t e, size_t f) {
  if (m.num_vertices() != v || m.num_edges() != e || m.num_faces() != f)
    state.SkipWithError("wrong V/E/F after the batch");
  if (!validate(m).ok()) state.SkipWithError("the mesh is not valid after the batch");
}

void BM_HeldBytesPerFace(benchmark::State& state) {
  const PolygonMeshInput& in = cube408();
  for (auto _ : state) {
    const size_t rss0 = rss_bytes();
    Mesh m = build_polygon_mesh(in);
    const size_t rss1 = rss_bytes();
    const double F = double(m.num_faces());
    state.counters["faces"] = F;
    state.counters["B_per_face_memory_bytes"] = double(m.memory_bytes()) / F;
    state.counters["B_per_face_rss_growth"] = double(rss1 - rss0) / F;
    state.PauseTiming();
    m = Mesh();
    state.ResumeTiming();
  }
}

void BM_BuildPolygonMesh(benchmark::State& state) {
  const PolygonMeshInput& in = cube408();
  Mesh m;
  for (auto _ : state) {
    m = build_polygon_mesh(in);
    benchmark::DoNotOptimize(m);
    state.PauseTiming();
    if (m.num_faces() != in.num_faces()) state.SkipWithError("wrong face count");
    m = Mesh();  // freeing the mesh is not part of building it
    state.ResumeTiming();
  }
  state.counters["faces"] = double(in.num_faces());
}

void BM_InsertOnly(benchmark::State& state) {
  const SplitWorkload& w = split_workload();
  for (auto _ : state) {
    state.PauseTiming();
    Mesh m = w.base;
    state.ResumeTiming();
    const double t0 = now_ns();
    for (FaceId f : w.faces) benchmark::DoNotOptimize(split_quad(m, f));
    const double t1 = now_ns();
    state.PauseTiming();
    state.counters["ns_per_insert"] = (t1 - t0) / double(w.faces.size());
    expect_counts(state, m, w.base.num_vertices(), w.base.num_edges() + kOps, w.base.num_faces() + kOps);
    m = Mesh();
    state.ResumeTiming();
  }
}

void BM_InsertThenDelete(benchmark::State& state) {
  const SplitWorkload& w = split_workload();
  std::vector<EdgeId> edges(w.faces.size());
  for (auto _ : state) {
    state.PauseTiming();
    Mesh m = w.base;
    state.ResumeTiming();
    const double t0 = now_ns();
    for (size_t i = 0; i < w.faces.size(); ++i) edges[i] = split_quad(m, w.faces[i]).edge;
    for (size_t i = edges.size(); i-- > 0;) benchmark::DoNotOptimize(m.delete_edge(edges[i], false));
    const double t1 = now_ns();
    state.PauseTiming();
    state.counters["ns_per_face"] = (t1 - t0) / double(w.faces.size());
    state.counters["ns_per_call"] = (t1 - t0) / double(2 * w.faces.size());
    expect_counts(state, m, w.base.num_vertices(), w.base.num_edges(), w.base.num_faces());
    m = Mesh();
    state.ResumeTiming();
  }
}

void BM_InsertDeletePairs(benchmark::State& state) {
  const SplitWorkload& w = split_workload();
  for (auto _ : state) {
    state.PauseTiming();
    Mesh m = w.base;
    state.ResumeTiming();
    const double t0 = now_ns();
    for (FaceId f : w.faces) benchmark::DoNotOptimize(m.delete_edge(split_quad(m, f).edge, false));
    const double t1 = now_ns();
    state.PauseTiming();
    state.counters["ns_per_face"] = (t1 - t0) / double(w.faces.size());
    state.counters["ns_per_call"] = (t1 - t0) / double(2 * w.faces.size());
    expect_counts(state, m, w.base.num_vertices(), w.base.num_edges(), w.base.num_faces());
    m = Mesh();
    state.ResumeTiming();
  }
}

const Mesh& cube408_mesh() {
  static const Mesh m = build_polygon_mesh(cube408());
  return m;
}

void BM_Stats(benchmark::State& state) {
  const Mesh& m = cube408_mesh();
  for (auto _ : state) {
    const MeshStats s = compute_stats(m);
    benchmark::DoNotOptimize(s);
    state.PauseTiming();
    // cube:408 is one sphere of quads: 6 * 408^2 faces, genus 0, valences 3 and 4 only.
    if (s.faces != 998784 || s.genus != 0 || s.components != 1 || s.face_degrees.at(4) != s.faces ||
        s.valences.at(3) != 8 || s.valences.at(4) != s.vertices - 8)
      state.SkipWithError("wrong statistics of cube:408");
    state.ResumeTiming();
  }
}

void BM_Validate(benchmark::State& state) {
  const Mesh& m = cube408_mesh();
  for (auto _ : state) {
    const bool ok = validate(m).ok();
    benchmark::DoNotOptimize(ok);
    if (!ok) state.SkipWithError("cube:408 reported invalid");
  }
}

void configure(benchmark::internal::Benchmark* b) {
  b->Iterations(1)
      ->Repetitions(kRepetitions)
      ->Unit(benchmark::kMillisecond)
      ->ComputeStatistics("min", vector_min)
      ->ComputeStatistics("max", vector_max);
}

// Registered in this order on purpose: the held-bytes measurement is the process's
// first build, before the allocator holds on to any freed memory.
BENCHMARK(BM_HeldBytesPerFace)->Name("BM_HeldBytesPerFace/cube:408")->Iterations(1)->Repetitions(1);
BENCHMARK(BM_BuildPolygonMesh)->Name("BM_BuildPolygonMesh/cube:408")->Apply(configure);
BENCHMARK(BM_InsertOnly)->Name("BM_InsertOnly/cube:256/100000")->Apply(configure);
BENCHMARK(BM_InsertThenDelete)->Name("BM_InsertThenDelete/cube:256/100000")->Apply(configure);
BENCHMARK(BM_InsertDeletePairs)->Name("BM_InsertDeletePairs/cube:256/100000")->Apply(configure);
BENCHMARK(BM_Stats)->Name("BM_Stats/cube:408")->Apply(configure);
BENCHMARK(BM_Validate)->Name("BM_Validate/cube:408")->Apply(configure);

}  // namespace

BENCHMARK_MAIN();
