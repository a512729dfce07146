// The modeler's numbers (docs/performance.md, "Modeler"): hover-pick latency on a 1M-face
// mesh, what a local edit re-uploads, and frames per second while orbiting 100k faces
// in software rendering (OSMesa llvmpipe, the same renderer as the window).
#include <benchmark/benchmark.h>

#include <random>

#include "dlfl/builder.h"
#include "mesh_generator.h"
#include "render/gl.h"
#include "render/offscreen.h"
#include "render/picking.h"

namespace topmod {
namespace {

const Mesh& grid(int n) {
  static std::map<int, Mesh> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, build_polygon_mesh(bench::cube_grid(n))).first;
  return it->second;
}

Camera view_of(const Mesh& m, int w, int h) {
  Camera c;
  c.width = w;
  c.height = h;
  c.set_preset(ViewPreset::Iso);
  c.orthographic = false;
  c.frame(mesh_bounds(m));
  return c;
}

// cube:408 = 998,784 quads.
void BM_PickBuild(benchmark::State& st) {
  const Mesh& m = grid(int(st.range(0)));
  for (auto _ : st) {
    PickBvh b(m);
    benchmark::DoNotOptimize(b.face_count());
  }
  st.counters["faces"] = double(m.num_faces());
}
BENCHMARK(BM_PickBuild)->Arg(408)->Unit(benchmark::kMillisecond)->Iterations(3);

// One hover pick: the ray through a random pixel of an 1280x800 view, cast.
void BM_PickHover(benchmark::State& st) {
  const Mesh& m = grid(int(st.range(0)));
  static PickBvh bvh;
  if (bvh.face_count() != m.num_faces()) bvh.build(m);
  const Camera cam = view_of(m, 1280, 800);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0, 1280), y(0, 800);
  size_t hits = 0;
  for (auto _ : st) {
    PickHit h = bvh.cast(m, cam.ray(x(rng), y(rng)));
    hits += h.hit;
    benchmark::DoNotOptimize(h);
  }
  st.counters["faces"] = double(m.num_faces());
  st.counters["hit_rate"] = double(hits) / double(st.iterations());
}
BENCHMARK(BM_PickHover)->Arg(408)->Unit(benchmark::kMicrosecond);

// A local edit (split one quad, then join it back) on the 1M-face mesh, and the renderer's
// buffers brought up to date on the GPU (OSMesa): bytes uploaded per update.
void BM_LocalEditUpload(benchmark::State& st) {
  Mesh m = grid(int(st.range(0)));
  OffscreenContext ctx(640, 480, 1);
  ctx.bind();
  Renderer r;
  std::string err;
  if (!r.init(&err)) {
    st.SkipWithError(err.c_str());
    return;
  }
  r.sync(m);
  const size_t full_bytes = r.last_upload().bytes;
  size_t bytes = 0, calls = 0, updates = 0;
  const FaceId f(m.num_faces() / 2);
  for (auto _ : st) {
    const CornerId c0 = m.first_corner(f);
    const InsertEdgeResult e = m.insert_edge(c0, m.next(m.next(c0)));
    UploadStats a = r.sync(m);
    m.delete_edge(e.edge);
    UploadStats b = r.sync(m);
    glFinish();
    bytes += a.bytes + b.bytes;
    calls += a.calls + b.calls;
    updates += 2;
  }
  st.counters["bytes_per_update"] = double(bytes) / double(updates);
  st.counters["calls_per_update"] = double(calls) / double(updates);
  st.counters["full_upload_bytes"] = double(full_bytes);
  st.counters["faces"] = double(m.num_faces());
  r.release();
}
BENCHMARK(BM_LocalEditUpload)->Arg(408)->Unit(benchmark::kMillisecond);

// One orbit frame: the camera turns a little, the mesh is drawn (flat faces, with edges
// when the second argument is 1, back faces culled when the third is) and finished, at
// 1024x768.
void BM_OrbitFrame(benchmark::State& st) {
  const Mesh& m = grid(int(st.range(0)));
  OffscreenContext ctx(1024, 768, 1);
  ctx.bind();
  Renderer r;
  std::string err;
  if (!r.init(&err)) {
    st.SkipWithError(err.c_str());
    return;
  }
  RenderStyle style;
  style.show_edges = st.range(1) != 0;
  style.cull_back_faces = st.range(2) != 0;
  r.set_style(style);
  r.sync(m);
  Camera cam = view_of(m, 1024, 768);
  // llvmpipe compiles shaders on their first draw: keep that out of the frame times.
  r.draw(cam);
  glFinish();
  for (auto _ : st) {
    cam.orbit(4, 1);
    r.draw(cam);
    glFinish();
  }
  st.counters["faces"] = double(m.num_faces());
  st.counters["fps"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
  r.release();
}
BENCHMARK(BM_OrbitFrame)->ArgsProduct({{129}, {1, 0}, {0, 1}})->ArgNames({"grid", "edges", "cull"})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace topmod

BENCHMARK_MAIN();
