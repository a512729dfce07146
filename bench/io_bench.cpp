// Benchmarks of OBJ reading and writing on cube:408 (998,784 quads, 998,786 vertices):
//
//   BM_ReadObj/own      read_mesh() of the file our own writer makes of cube:408
//                       (written once into a temporary folder, untimed)
//   BM_ReadObj/env      read_mesh() of the file named by TOPMOD_BENCH_OBJ, when set: pass
//                       the comparison benchmarks' cube408.obj (6 significant digits, 50 MB)
//                       to time both libraries and this one on the very same bytes
//   BM_WriteObj         write_mesh() of cube:408 to an .obj in the temporary folder
//   BM_WriteObjText     write_obj_text() of cube:408: the same text, into a string
//
// read_mesh() returns a mesh built by the validating builder (a checked 2-manifold).
// One read or write per repetition; min/max over the repetitions. The file is read
// from the page cache (it was just written), as in the comparison benchmarks.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "dlfl/builder.h"
#include "io/mesh_io.h"
#include "mesh_generator.h"

namespace {

using namespace topmod;
namespace fs = std::filesystem;

constexpr int kRepetitions = 5;

double vector_min(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double vector_max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// A temporary folder for this process, removed at exit.
const fs::path& temp_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("topmod-io-bench-" + std::to_string(getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(temp_dir(), ec);
    });
    return d;
  }();
  return dir;
}

const Mesh& cube408() {
  static const Mesh m = build_polygon_mesh(bench::generate_mesh("cube:408"));
  return m;
}

const std::string& own_obj() {
  static const std::string path = [] {
    std::string p = (temp_dir() / "cube408.obj").string();
    write_mesh(p, cube408());
    return p;
  }();
  return path;
}

void read_benchmark(benchmark::State& state, const std::string& path) {
  size_t faces = 0;
  for (auto _ : state) {
    ReadResult r = read_mesh(path);
    faces = r.mesh.num_faces();
    benchmark::DoNotOptimize(r);
    state.PauseTiming();
    r = ReadResult();  // freeing the mesh is not part of reading it
    state.ResumeTiming();
  }
  state.counters["faces"] = double(faces);
  state.counters["file_MB"] = double(fs::file_size(path)) / 1e6;
}

void BM_ReadObjOwn(benchmark::State& state) { read_benchmark(state, own_obj()); }

void BM_ReadObjEnv(benchmark::State& state) {
  const char* path = std::getenv("TOPMOD_BENCH_OBJ");
  if (!path || !*path) {
    state.SkipWithError("TOPMOD_BENCH_OBJ is not set");
    for (auto _ : state) {
    }
    return;
  }
  read_benchmark(state, path);
}

void BM_WriteObj(benchmark::State& state) {
  const Mesh& m = cube408();
  const std::string path = (temp_dir() / "written.obj").string();
  for (auto _ : state) benchmark::DoNotOptimize(write_mesh(path, m));
  state.counters["faces"] = double(m.num_faces());
  state.counters["file_MB"] = double(fs::file_size(path)) / 1e6;
}

void BM_WriteObjText(benchmark::State& state) {
  const Mesh& m = cube408();
  size_t bytes = 0;
  for (auto _ : state) {
    std::string text = write_obj_text(m);
    bytes = text.size();
    benchmark::DoNotOptimize(text);
    state.PauseTiming();
    text = std::string();  // freeing the text is not part of making it
    state.ResumeTiming();
  }
  state.counters["faces"] = double(m.num_faces());
  state.counters["text_MB"] = double(bytes) / 1e6;
}

void configure(benchmark::internal::Benchmark* b) {
  b->Iterations(1)
      ->Repetitions(kRepetitions)
      ->Unit(benchmark::kMillisecond)
      ->ComputeStatistics("min", vector_min)
      ->ComputeStatistics("max", vector_max);
}

BENCHMARK(BM_ReadObjOwn)->Name("BM_ReadObj/own/cube:408")->Apply(configure);
BENCHMARK(BM_ReadObjEnv)->Name("BM_ReadObj/env")->Apply(configure);
BENCHMARK(BM_WriteObj)->Name("BM_WriteObj/cube:408")->Apply(configure);
BENCHMARK(BM_WriteObjText)->Name("BM_WriteObjText/cube:408")->Apply(configure);

}  // namespace

BENCHMARK_MAIN();
