// One step of Catmull-Clark, Doo-Sabin, Loop and sqrt3 on the inputs of the library
// anchors (docs/performance.md, "Remeshing"). Inputs are made by our own schemes,
// untimed, so that they are the meshes the anchors time:
//   CC and Doo-Sabin: the cube after 8 Catmull-Clark steps, 393,216 quads
//   Loop:  the icosahedron after 7 Loop steps, 327,680 triangles
//   sqrt3: the icosahedron after 9 sqrt3 steps, 393,660 triangles
// Each iteration copies the input (untimed) and times the one step alone (manual time,
// single thread), three repetitions. The first iteration's output is checked with
// validate() (untimed). The process runs under the programs' memory policy
// (retain_freed_memory, dlfl/memory.h); `--system-malloc` measures the C library's defaults.
//
// `remesh_bench --write-inputs DIR` writes the three inputs as OBJ files (cube8.obj,
// ico_loop7.obj, ico_sqrt3_9.obj) for the library anchors to time on the same meshes.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include "dlfl/builder.h"
#include "dlfl/memory.h"
#include "dlfl/validate.h"
#include "mesh_generator.h"
#include "remesh/face_copy.h"
#include "remesh/subdivision.h"

namespace {

using namespace topmod;

Mesh repeat(Mesh m, const std::function<Mesh(const Mesh&)>& step, int levels) {
  for (int i = 0; i < levels; ++i) m = step(m);
  return m;
}

const Mesh& cube8() {
  static const Mesh m = repeat(build_polygon_mesh(bench::generate_mesh("cube")), catmull_clark, 8);
  return m;
}
const Mesh& ico_loop7() {
  static const Mesh m = repeat(build_polygon_mesh(bench::generate_mesh("ico")), loop, 7);
  return m;
}
const Mesh& ico_sqrt3_9() {
  static const Mesh m = repeat(build_polygon_mesh(bench::generate_mesh("ico")), sqrt3, 9);
  return m;
}

void run_step(benchmark::State& state, const Mesh& input, const std::function<Mesh(const Mesh&)>& step) {
  bool checked = false;
  size_t out_faces = 0;
  for (auto _ : state) {
    Mesh copy = input;
    const auto t0 = std::chrono::steady_clock::now();
    Mesh out = step(copy);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
    out_faces = out.num_faces();
    if (!checked) {
      const ValidationReport r = validate(out);
      if (!r.ok()) {
        state.SkipWithError(("invalid output: " + r.text()).c_str());
        return;
      }
      checked = true;
    }
  }
  state.counters["in_faces"] = double(input.num_faces());
  state.counters["out_faces"] = double(out_faces);
}

void BM_CatmullClark(benchmark::State& s) { run_step(s, cube8(), catmull_clark); }
void BM_DooSabin(benchmark::State& s) {
  run_step(s, cube8(), [](const Mesh& m) { return doo_sabin(m); });
}
void BM_Loop(benchmark::State& s) { run_step(s, ico_loop7(), loop); }
void BM_Sqrt3(benchmark::State& s) { run_step(s, ico_sqrt3_9(), sqrt3); }

#define TOPMOD_STEP(fn) BENCHMARK(fn)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)->Repetitions(3)
TOPMOD_STEP(BM_CatmullClark);
TOPMOD_STEP(BM_DooSabin);
TOPMOD_STEP(BM_Loop);
TOPMOD_STEP(BM_Sqrt3);

// Plain OBJ (positions with 17 significant digits, one polygon per face).
bool write_obj(const Mesh& m, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::vector<uint32_t> number(m.vertex_capacity(), 0);
  uint32_t n = 0;
  for (VertexId v : m.vertices()) {
    number[v.idx] = ++n;
    const Vec3& p = m.position(v);
    std::fprintf(f, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
  }
  for (FaceId fc : m.faces()) {
    std::fputc('f', f);
    for (CornerId c : m.face_corners(fc)) std::fprintf(f, " %u", number[m.vertex(c).idx]);
    std::fputc('\n', f);
  }
  return std::fclose(f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The programs' memory policy (dlfl/memory.h), unless --system-malloc asks for the C
  // library's defaults (each big array freshly mapped and zeroed by the kernel).
  bool system_malloc = false;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--system-malloc") == 0) {
      system_malloc = true;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  if (!system_malloc) retain_freed_memory();
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--write-inputs") == 0) {
      const std::string dir = argv[i + 1];
      const bool ok = write_obj(cube8(), dir + "/cube8.obj") && write_obj(ico_loop7(), dir + "/ico_loop7.obj") &&
                      write_obj(ico_sqrt3_9(), dir + "/ico_sqrt3_9.obj");
      if (!ok) std::fprintf(stderr, "remesh_bench: cannot write the inputs into %s\n", dir.c_str());
      return ok ? 0 : 1;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
