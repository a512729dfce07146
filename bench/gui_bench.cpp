// The modeler's numbers (docs/performance.md, "Modeler"): hover-pick latency on a 1M-face
// mesh, what a local edit re-uploads, and frames per second while orbiting 100k faces
// in software rendering (OSMesa llvmpipe, the same renderer as the window), and what
// a local edit costs the undo history and the draw arrays, and one vertex-drag step.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <random>

#include "dlfl/builder.h"
#include "dlfl/mesh_delta.h"
#include "doc/tool_session.h"
#include "mesh_generator.h"
#include "render/draw_data.h"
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

// After a local edit (split one quad, then join it back, one update each) the hierarchy is
// refitted to the faces the draw arrays found touched and the next hover pick is cast:
// refit_pick_us is the refit and the pick per edit (what a rebuild used to cost there:
// BM_PickBuild); the time column covers the two edits of an iteration.
// find_ms is the draw arrays' comparison that finds the touched faces, done for the
// renderer anyway.
void BM_PickRefitAfterEdit(benchmark::State& st) {
  Mesh m = grid(int(st.range(0)));
  MeshDrawData data;
  data.update(m);
  PickBvh bvh(m);
  const Camera cam = view_of(m, 1280, 800);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> x(0, 1280), y(0, 800);
  std::uniform_int_distribution<uint32_t> face(0, uint32_t(m.face_capacity() - 1));
  double find_s = 0, refit_s = 0;
  size_t rebuilds = 0, edits = 0, hits = 0;
  for (auto _ : st) {
    st.PauseTiming();
    FaceId f(face(rng));
    while (!m.is_alive(f) || m.degree(f) != 4) f = FaceId(face(rng));
    const CornerId c0 = m.first_corner(f);
    // After an edit (timing paused): the draw data finds the touched faces (timed apart),
    // then the timed part, the refit and the next pick (timing left running).
    const auto after_edit = [&] {
      auto t0 = std::chrono::steady_clock::now();
      data.update(m);
      find_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      st.ResumeTiming();
      t0 = std::chrono::steady_clock::now();
      rebuilds += bvh.refit(m, data.touched_faces());
      hits += bvh.cast(m, cam.ray(x(rng), y(rng))).hit;
      refit_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++edits;
    };
    const InsertEdgeResult e = m.insert_edge(c0, m.next(m.next(c0)));
    after_edit();
    st.PauseTiming();
    m.delete_edge(e.edge);
    after_edit();
  }
  st.counters["refit_pick_us"] = 1e6 * refit_s / double(edits);
  st.counters["find_ms"] = 1e3 * find_s / double(edits);
  st.counters["rebuilds"] = double(rebuilds);
  st.counters["edits"] = double(edits);
  st.counters["faces"] = double(m.num_faces());
}
BENCHMARK(BM_PickRefitAfterEdit)->Arg(408)->Unit(benchmark::kMicrosecond)->Iterations(200);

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

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// What a local edit on the 1M-face mesh costs the modeler besides the GPU upload: the
// edit (insert an edge across a quad; the next iteration deletes it again), the undo
// step recorded against the document's shadow copy (MeshDelta::record, as Document
// does), and the draw arrays brought up to date (MeshDrawData::update). `tracked` 1 uses
// the mesh's change log for both comparisons, 0 compares the whole mesh (the way before
// the log). edit_us, record_us and draw_us are CPU microseconds per edit; compared_KB
// what the two comparisons read per edit.
void BM_LocalEditRecordAndDraw(benchmark::State& st) {
  Mesh m = grid(int(st.range(0)));
  const bool tracked = st.range(1) != 0;
  const FaceId f(uint32_t(m.num_faces() / 2));
  {
    // Once untimed, so that the arrays' growth (a reallocation of each) is not counted.
    const CornerId c0 = m.first_corner(f);
    m.delete_edge(m.insert_edge(c0, m.next(m.next(c0))).edge);
  }
  Mesh shadow = m;
  Mesh::SyncPoint since = m.take_sync_point();
  MeshDrawData data;
  data.set_change_tracking(tracked);
  data.update(m);
  data.take_changes();
  EdgeId added;
  double edit_s = 0, record_s = 0, draw_s = 0;
  size_t compared = 0, edits = 0, history = 0;
  for (auto _ : st) {
    double t0 = thread_cpu_seconds();
    if (added.valid()) {
      m.delete_edge(added);
      added = EdgeId();
    } else {
      const CornerId c0 = m.first_corner(f);
      added = m.insert_edge(c0, m.next(m.next(c0))).edge;
    }
    double t1 = thread_cpu_seconds();
    edit_s += t1 - t0;
    MeshDelta::RecordStats rs;
    MeshDelta d = tracked ? MeshDelta::record(shadow, m, since, &rs) : MeshDelta::record(shadow, m);
    since = m.take_sync_point();
    double t2 = thread_cpu_seconds();
    record_s += t2 - t1;
    data.update(m);
    draw_s += thread_cpu_seconds() - t2;
    compared += (tracked ? rs.compared_bytes : m.memory_bytes()) + data.compared_bytes();
    history += d.memory_bytes();
    data.take_changes();
    ++edits;
    benchmark::DoNotOptimize(d);
  }
  if (!(shadow == m)) st.SkipWithError("the shadow did not follow the mesh");
  st.counters["edit_us"] = 1e6 * edit_s / double(edits);
  st.counters["record_us"] = 1e6 * record_s / double(edits);
  st.counters["draw_us"] = 1e6 * draw_s / double(edits);
  st.counters["compared_KB"] = double(compared) / 1e3 / double(edits);
  st.counters["step_bytes"] = double(history) / double(edits);
  st.counters["faces"] = double(m.num_faces());
}
BENCHMARK(BM_LocalEditRecordAndDraw)
    ->Args({408, 0})
    ->Args({408, 1})
    ->ArgNames({"grid", "tracked"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(40)
    ->Repetitions(3);

// One vertex-drag motion step in the modeler on the 1M-face mesh: the document's preview
// of the positions moved in place (VertexDrag::move) and the draw arrays brought up to
// date through the change log (MeshDrawData::update). step_us: CPU microseconds per step
// (move_us + draw_us).
void BM_VertexDragStepAndDraw(benchmark::State& st) {
  Document doc(grid(int(st.range(0))));
  MeshDrawData data;
  data.update(doc.mesh());
  data.take_changes();
  const std::vector<VertexId> vs{VertexId(uint32_t(doc.mesh().num_vertices() / 2))};
  VertexDrag drag(doc, vs);
  double move_s = 0, draw_s = 0;
  size_t steps = 0;
  for (auto _ : st) {
    const double t0 = thread_cpu_seconds();
    drag.move({0.001 * double(steps % 100), 0, 0});
    const double t1 = thread_cpu_seconds();
    data.update(doc.mesh());
    data.take_changes();
    draw_s += thread_cpu_seconds() - t1;
    move_s += t1 - t0;
    ++steps;
  }
  st.counters["move_us"] = 1e6 * move_s / double(steps);
  st.counters["draw_us"] = 1e6 * draw_s / double(steps);
  st.counters["step_us"] = 1e6 * (move_s + draw_s) / double(steps);
}
BENCHMARK(BM_VertexDragStepAndDraw)->Arg(408)->Unit(benchmark::kMillisecond)->Iterations(200)->Repetitions(3);

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One orbit frame: the camera turns a little, the mesh is drawn in flat mode with the
// default style and finished, at 1024x768. `frame` 0 is a full frame (faces and edges),
// 1 an interactive one (what the window draws while the view moves: faces only, back
// faces culled, at half resolution on llvmpipe). `cull_flip` 1 overrides the style: full
// frames culled, interactive ones not; `full_res` 1 draws interactive frames at full
// resolution.
// cpu_all_ms is the CPU time of every thread per frame (llvmpipe rasterises on worker
// threads); the benchmark's own CPU column is the calling thread only.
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
  const FrameKind kind = st.range(1) ? FrameKind::Interactive : FrameKind::Full;
  RenderStyle style;
  if (st.range(2)) style.cull = kind == FrameKind::Full ? CullMode::Always : CullMode::Never;
  if (st.range(3)) style.moving_resolution = 1.0f;
  r.set_style(style);
  r.sync(m);
  Camera cam = view_of(m, 1024, 768);
  // llvmpipe compiles shaders on their first draw: keep that out of the frame times.
  r.draw(cam, kind);
  glFinish();
  const double cpu0 = process_cpu_seconds();
  for (auto _ : st) {
    cam.orbit(4, 1);
    r.draw(cam, kind);
    glFinish();
  }
  st.counters["cpu_all_ms"] = 1e3 * (process_cpu_seconds() - cpu0) / double(st.iterations());
  st.counters["faces"] = double(m.num_faces());
  st.counters["fps"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
  r.release();
}
BENCHMARK(BM_OrbitFrame)
    ->Args({129, 0, 0, 0})
    ->Args({129, 1, 0, 0})
    ->Args({129, 1, 0, 1})
    ->Args({129, 0, 1, 0})
    ->Args({129, 1, 1, 1})
    ->ArgNames({"grid", "interactive", "cull_flip", "full_res"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace
}  // namespace topmod

BENCHMARK_MAIN();
