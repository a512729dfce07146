// Benchmarks of the undo history (docs/performance.md, "Modeler", "Undo history"), on
// cube:408 (998,784 quads):
//
//   BM_MeshCopy             one copy of the mesh: what an undo step held before deltas
//                           (and Document::apply made two of per operator)
//   BM_LocalEditDelta       MeshDelta::between(before, after) of one face split (an edge
//                           from corner 0 to corner 2 of a quad): the compare and the store
//   BM_LocalEditRecord      MeshDelta::record(shadow, after), what Document does per step:
//                           the same plus bringing the shadow copy up to date
//   BM_LocalEditApply       applying that delta (an undo), then again (a redo)
//   BM_LocalEditTrackedRecord the same record after the edit made on the mesh itself,
//                           through its change log (MeshDelta::record with the sync
//                           point, as Document does now): compared_bytes is what it read
//   BM_Document64LocalEdits 64 insert-edge steps through Document::apply, as the GUI runs
//                           them (picks in the selection, selection -> parameters, registry
//                           operator in place, record); time per step and the history's
//                           bytes after the 64
//   BM_SelectionToParams    the part of such a step before the operator runs: the picks
//                           turned into insert-edge's parameters (selection_arguments, by
//                           rank) and parsed back (parse_params), both O(slots)
//   BM_RemeshDelta          the delta of a whole-mesh step (dual, 1M faces to 1M faces):
//                           between(), its bytes, and applying it back and forth
//   BM_ToolSessionLocal     a local tool through the tool session (extrude one face):
//                           open and preview, change a value, Esc, Apply; what a pending
//                           preview adds to the bytes held at rest
//   BM_VertexDragStep       one motion step of a vertex drag, and its end
//   BM_RemeshPreviewProgress when a remeshing preview on ~100k faces would show the
//                           progress bar
//
// Counters: mesh_MB (Mesh::memory_bytes of the starting mesh), changed_bytes and
// delta_bytes (MeshDelta::changed_bytes / memory_bytes, both sides where they differ),
// history_bytes (Document::history_bytes). Every benchmark runs Iterations(1) per
// repetition except the short ones; wall and CPU time are both reported.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "app/operator_table.h"
#include "dlfl/builder.h"
#include "dlfl/mesh_delta.h"
#include "doc/document.h"
#include "doc/tool_session.h"
#include "mesh_generator.h"

namespace {

using namespace topmod;

const Mesh& base_mesh() {
  static const Mesh m = build_polygon_mesh(bench::generate_mesh("cube:408"));
  return m;
}

// The base mesh with one quad split (face 1000, corner 0 to corner 2).
const Mesh& split_mesh() {
  static const Mesh m = [] {
    Mesh r = base_mesh();
    const FaceId f(1000);
    r.insert_edge(r.corner_at(f, 0), r.corner_at(f, 2));
    return r;
  }();
  return m;
}

const OperatorSpec& op(const char* name) {
  const OperatorSpec* s = operator_registry().find(name);
  if (!s) throw std::runtime_error(std::string("no operator ") + name);
  return *s;
}

const Mesh& dual_mesh() {
  static const Mesh m = [] {
    Mesh r = base_mesh();
    const OperatorSpec& d = op("dual");
    run_operator(d, r, parse_params(d, r, {}));
    return r;
  }();
  return m;
}

void BM_MeshCopy(benchmark::State& state) {
  const Mesh& m = base_mesh();
  for (auto _ : state) {
    Mesh copy = m;
    benchmark::DoNotOptimize(copy);
  }
  state.counters["mesh_MB"] = double(m.memory_bytes()) / 1e6;
}

void BM_LocalEditDelta(benchmark::State& state) {
  const Mesh& before = base_mesh();
  const Mesh& after = split_mesh();
  size_t changed = 0, held = 0;
  for (auto _ : state) {
    MeshDelta d = MeshDelta::between(before, after);
    changed = d.changed_bytes();
    held = d.memory_bytes();
    benchmark::DoNotOptimize(d);
  }
  state.counters["changed_bytes"] = double(changed);
  state.counters["delta_bytes"] = double(held);
}

void BM_LocalEditRecord(benchmark::State& state) {
  const Mesh& before = base_mesh();
  const Mesh& after = split_mesh();
  Mesh shadow = before;
  size_t changed = 0;
  for (auto _ : state) {
    MeshDelta d = MeshDelta::record(shadow, after);
    changed = d.changed_bytes();
    state.PauseTiming();
    d.apply(shadow);  // back to `before` for the next round (a few bytes)
    state.ResumeTiming();
  }
  if (!(shadow == before)) state.SkipWithError("the shadow did not follow");
  state.counters["changed_bytes"] = double(changed);
}

void BM_LocalEditTrackedRecord(benchmark::State& state) {
  Mesh m = base_mesh();
  const FaceId f(1000);
  // Once untimed: the arrays grow (reallocate) on the first insertion only.
  m.delete_edge(m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 2)).edge);
  Mesh shadow = m;
  Mesh::SyncPoint since = m.take_sync_point();
  size_t changed = 0, compared = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const EdgeId e = m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 2)).edge;
    state.ResumeTiming();
    MeshDelta::RecordStats st;
    MeshDelta d = MeshDelta::record(shadow, m, since, &st);
    since = m.take_sync_point();
    changed = d.changed_bytes();
    compared = st.compared_bytes;
    state.PauseTiming();
    m.delete_edge(e);  // back for the next round, recorded untimed
    MeshDelta::record(shadow, m, since);
    since = m.take_sync_point();
    state.ResumeTiming();
  }
  if (!(shadow == m)) state.SkipWithError("the shadow did not follow");
  state.counters["changed_bytes"] = double(changed);
  state.counters["compared_bytes"] = double(compared);
}

void BM_LocalEditApply(benchmark::State& state) {
  Mesh m = split_mesh();
  MeshDelta d = MeshDelta::between(base_mesh(), m);
  for (auto _ : state) {
    d.apply(m);  // undo
    d.apply(m);  // redo
  }
  if (!(m == split_mesh())) state.SkipWithError("apply did not come back to the split mesh");
  state.counters["delta_bytes"] = double(d.memory_bytes());
}

void BM_Document64LocalEdits(benchmark::State& state) {
  size_t history = 0;
  double max_step_ms = 0, total_ms = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Document doc(base_mesh());
    state.ResumeTiming();
    for (uint32_t i = 0; i < 64; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      Selection s;
      s.mode = SelectionMode::Corners;
      const FaceId f(i * 15000);
      s.corners = {doc.mesh().corner_at(f, 0), doc.mesh().corner_at(f, 2)};
      doc.set_selection(s);
      doc.apply(op("insert-edge"), std::map<std::string, std::string>{});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      max_step_ms = std::max(max_step_ms, ms);
      total_ms += ms;
    }
    history = doc.history_bytes();
    if (doc.undo_steps() != 64) state.SkipWithError("not 64 undo steps");
    state.PauseTiming();
    // Undo all 64 back to the start (checked, untimed).
    while (doc.undo()) {
    }
    if (!(doc.mesh() == base_mesh())) state.SkipWithError("undo did not restore the start");
    state.ResumeTiming();
  }
  state.counters["history_bytes"] = double(history);
  state.counters["ms_per_step_wall"] = total_ms / (64.0 * double(state.iterations()));
  state.counters["max_step_ms_wall"] = max_step_ms;
}

void BM_SelectionToParams(benchmark::State& state) {
  const Mesh& m = base_mesh();
  Selection s;
  s.mode = SelectionMode::Corners;
  const FaceId f(600000);
  s.corners = {m.corner_at(f, 0), m.corner_at(f, 2)};
  const OperatorSpec& spec = op("insert-edge");
  for (auto _ : state) {
    ParamValues v = parse_params(spec, m, selection_arguments(spec, m, s));
    benchmark::DoNotOptimize(v);
  }
}

void BM_RemeshDelta(benchmark::State& state) {
  const Mesh& before = base_mesh();
  const Mesh& after = dual_mesh();
  size_t changed = 0, held = 0;
  double apply_ms = 0;
  for (auto _ : state) {
    MeshDelta d = MeshDelta::between(before, after);
    changed = d.changed_bytes();
    held = d.memory_bytes();
    state.PauseTiming();
    Mesh m = after;
    const auto t0 = std::chrono::steady_clock::now();
    d.apply(m);  // undo
    d.apply(m);  // redo
    apply_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 2;
    if (!(m == after)) state.SkipWithError("apply did not come back to the dual");
    state.ResumeTiming();
  }
  state.counters["changed_bytes"] = double(changed);
  state.counters["delta_bytes"] = double(held);
  state.counters["faces_after"] = double(after.num_faces());
  state.counters["apply_ms_wall"] = apply_ms;
}

// ---- the tool session (docs/performance.md, "Tool session") ----------------------------------

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// What the modeler holds at rest: the mesh, the shadow copy and the history.
size_t held_bytes(const Document& doc) {
  return doc.mesh().memory_bytes() + doc.base_mesh().memory_bytes() + doc.history_bytes();
}

// A local tool on the 1M-face mesh as the modeler runs it: open extrude-cubical with one
// face selected and preview it (open_preview_ms), change its length and preview again
// (change_ms), Esc on that preview (esc_ms), preview and Apply (apply_ms; undone untimed
// before the next iteration). Wall milliseconds per operation, averaged, and the worst
// (max_*). first_preview_ms: the very first preview after the document was made (the
// arrays may grow then). preview_extra: what a pending preview adds to the bytes held at
// rest, as a fraction of Mesh::memory_bytes().
void BM_ToolSessionLocal(benchmark::State& state) {
  Document doc(base_mesh());
  const OperatorSpec& ext = op("extrude-cubical");
  Selection pick;
  pick.faces = {FaceId(500000)};
  double first = -1, open_ms = 0, change_ms = 0, esc_ms = 0, apply_ms = 0, extra = 0;
  double max_open = 0, max_change = 0, max_esc = 0, max_apply = 0;
  const size_t rest = held_bytes(doc);
  for (auto _ : state) {
    doc.set_selection(pick);
    auto t0 = std::chrono::steady_clock::now();
    ToolSession s(doc, ext);
    if (!s.update()) state.SkipWithError(s.message().c_str());
    const double a = ms_since(t0);
    if (first < 0) first = a;
    extra = std::max(extra, double(held_bytes(doc)) - double(rest));
    t0 = std::chrono::steady_clock::now();
    s.set_value("length", "1.25");
    if (!s.update()) state.SkipWithError(s.message().c_str());
    const double b = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    s.cancel();
    const double c = ms_since(t0);
    s.update();
    t0 = std::chrono::steady_clock::now();
    if (!s.apply()) state.SkipWithError(s.message().c_str());
    const double d = ms_since(t0);
    state.PauseTiming();
    doc.undo();
    state.ResumeTiming();
    open_ms += a, change_ms += b, esc_ms += c, apply_ms += d;
    max_open = std::max(max_open, a), max_change = std::max(max_change, b);
    max_esc = std::max(max_esc, c), max_apply = std::max(max_apply, d);
  }
  if (!(doc.mesh() == base_mesh())) state.SkipWithError("undo did not restore the start");
  const double n = double(state.iterations());
  state.counters["first_preview_ms"] = first;
  state.counters["open_preview_ms"] = open_ms / n;
  state.counters["change_ms"] = change_ms / n;
  state.counters["esc_ms"] = esc_ms / n;
  state.counters["apply_ms"] = apply_ms / n;
  state.counters["max_open_preview_ms"] = max_open;
  state.counters["max_change_ms"] = max_change;
  state.counters["max_esc_ms"] = max_esc;
  state.counters["max_apply_ms"] = max_apply;
  state.counters["preview_extra"] = extra / double(base_mesh().memory_bytes());
}

// One vertex-drag motion step on the 1M-face mesh (VertexDrag::move: the positions in
// place, as a preview), and the end of the drag (one undo step).
void BM_VertexDragStep(benchmark::State& state) {
  Document doc(base_mesh());
  const std::vector<VertexId> vs{VertexId(300000)};
  double finish_ms = 0;
  int drags = 0;
  for (auto _ : state) {
    VertexDrag d(doc, vs);
    for (int i = 1; i <= 100; ++i) d.move({0.001 * i, 0, 0});
    state.PauseTiming();
    const auto t0 = std::chrono::steady_clock::now();
    d.finish();
    finish_ms += ms_since(t0);
    ++drags;
    doc.undo();
    state.ResumeTiming();
  }
  state.counters["us_per_step"] =
      benchmark::Counter(100.0 * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["finish_ms"] = finish_ms / drags;
}

// How soon a remeshing preview on ~100k faces (cube:130) would show the modeler's
// progress bar: the bar shows at the first progress report at least 0.15 s after the
// start (MainWindow::progress_context), so bar_s is the time of that report (0 when the
// preview ended first: no bar is needed), total_s the whole preview, max_report_gap_s the
// longest wait between two reports. Catmull-Clark (0) or Doo-Sabin (1), `levels` levels.
void BM_RemeshPreviewProgress(benchmark::State& state) {
  const Mesh start = build_polygon_mesh(bench::generate_mesh("cube:130"));
  double bar = 0, total = 0, gap = 0;
  size_t faces = 0;
  for (auto _ : state) {
    Document doc(start);
    ToolSession s(doc, op(state.range(0) ? "doo-sabin" : "catmull-clark"));
    s.set_value("levels", std::to_string(state.range(1)));
    const auto t0 = std::chrono::steady_clock::now();
    double shown = 0, last = 0;
    OperatorContext ctx;
    ctx.progress = [&](double) {
      const double t = ms_since(t0) / 1e3;
      gap = std::max(gap, t - last);
      last = t;
      if (shown == 0 && t >= 0.15) shown = t;
      return true;
    };
    if (!s.update(ctx)) state.SkipWithError(s.message().c_str());
    total = ms_since(t0) / 1e3;
    bar = shown;
    faces = doc.mesh().num_faces();
  }
  state.counters["faces"] = double(start.num_faces());
  state.counters["faces_after"] = double(faces);
  state.counters["bar_s"] = bar;
  state.counters["total_s"] = total;
  state.counters["max_report_gap_s"] = gap;
}

BENCHMARK(BM_ToolSessionLocal)->Unit(benchmark::kMillisecond)->Iterations(20)->Repetitions(3);
BENCHMARK(BM_VertexDragStep)->Unit(benchmark::kMillisecond)->Iterations(10)->Repetitions(3);
BENCHMARK(BM_RemeshPreviewProgress)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->ArgNames({"doo_sabin", "levels"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3);

BENCHMARK(BM_MeshCopy)->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)->ReportAggregatesOnly(false);
BENCHMARK(BM_LocalEditDelta)->Unit(benchmark::kMillisecond)->Iterations(10)->Repetitions(3);
BENCHMARK(BM_LocalEditRecord)->Unit(benchmark::kMillisecond)->Iterations(10)->Repetitions(3);
BENCHMARK(BM_LocalEditTrackedRecord)->Unit(benchmark::kMicrosecond)->Iterations(100)->Repetitions(3);
BENCHMARK(BM_LocalEditApply)->Unit(benchmark::kMicrosecond)->Iterations(100)->Repetitions(3);
BENCHMARK(BM_Document64LocalEdits)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_SelectionToParams)->Unit(benchmark::kMillisecond)->Iterations(10)->Repetitions(3);
BENCHMARK(BM_RemeshDelta)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

}  // namespace

BENCHMARK_MAIN();
