// The document: every operation one undo step; undo and redo restore the exact mesh
// (Mesh::operator== compares every slot and free list) and the selection; the history
// keeps its step and memory limits; dirty flag, atomic save, recovery files.
#include "doc/document.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "app/operator_table.h"
#include "io/mesh_io.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

const OperatorSpec& op(const std::string& name) {
  const OperatorSpec* s = operator_registry().find(name);
  EXPECT_NE(s, nullptr) << name;
  return *s;
}

// One random core operation through the registry, as the GUI runs it: picks go into
// the selection, the selection becomes the operator's element parameters.
// Returns the selection the step ran with.
Selection random_step(Document& doc, std::mt19937& rng) {
  const Mesh& m = doc.mesh();
  std::vector<CornerId> cs;
  for (CornerId c : m.corners()) cs.push_back(c);
  std::vector<EdgeId> es;
  for (EdgeId e : m.edges()) es.push_back(e);
  const int kind = int(rng() % 5);
  Selection s;
  if (kind == 0 && m.num_edges() > 16) {
    s.mode = SelectionMode::Edges;
    s.edges = {es[rng() % es.size()]};
    doc.set_selection(s);
    doc.apply(op("delete-edge"), std::map<std::string, std::string>{});
  } else if (kind == 1) {
    s = doc.selection();
    doc.apply(op("create-vertex"), {{"x", std::to_string(int(rng() % 5))}, {"y", "0.5"}});
  } else {
    s.mode = SelectionMode::Corners;
    const CornerId a = cs[rng() % cs.size()];
    const CornerId b = kind == 2 ? m.next(m.next(a)) : cs[rng() % cs.size()];
    if (a == b) return doc.selection();
    s.corners = {a, b};
    doc.set_selection(s);
    doc.apply(op("insert-edge"), std::map<std::string, std::string>{});
  }
  return s;
}

TEST(Document, RandomSequencesUndoToTheExactStartAndRedoToTheEnd) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    Document doc(torus_mesh(5, 4));
    doc.set_check_deltas(true);
    doc.set_history_limits({256, size_t(1) << 40});
    std::mt19937 rng(seed);
    std::vector<Mesh> meshes{doc.mesh()};
    std::vector<Selection> selections{doc.selection()};  // after each step
    std::vector<Selection> picks;                        // before each step (what it used)
    while (doc.undo_steps() < 150) {
      const size_t before = doc.undo_steps();
      Selection used = random_step(doc, rng);
      ASSERT_VALID(doc.mesh());
      if (doc.undo_steps() == before) continue;
      meshes.push_back(doc.mesh());
      selections.push_back(doc.selection());
      picks.push_back(used);
    }
    ASSERT_EQ(meshes.size(), 151u);
    for (size_t i = meshes.size() - 1; i > 0; --i) {
      ASSERT_TRUE(doc.undo());
      ASSERT_TRUE(doc.mesh() == meshes[i - 1]) << "seed " << seed << " undo to step " << i - 1;
      ASSERT_VALID(doc.mesh());
      ASSERT_TRUE(doc.selection() == picks[i - 1]) << "undo restores the picks step " << i << " ran with";
    }
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.undo());
    EXPECT_FALSE(doc.dirty());
    for (size_t i = 1; i < meshes.size(); ++i) {
      ASSERT_TRUE(doc.redo());
      ASSERT_TRUE(doc.mesh() == meshes[i]) << "seed " << seed << " redo to step " << i;
      ASSERT_TRUE(doc.selection() == selections[i]);
    }
    EXPECT_FALSE(doc.can_redo());
    EXPECT_EQ(doc.delta_mismatches(), 0u) << "seed " << seed;
  }
}

// A wider random step: core and registry operators (local ones and whole-mesh ones),
// vertex moves, and commits of meshes computed elsewhere that compact the arrays or drop
// the texture coordinates. Sets the picks, records them in `used` and runs the step;
// refusals are allowed (and must change nothing).
void wide_random_step(Document& doc, std::mt19937& rng, Selection& used) {
  const Mesh& m = doc.mesh();
  auto live_face = [&] {
    for (;;) {
      FaceId f(uint32_t(rng() % m.face_capacity()));
      if (m.is_alive(f)) return f;
    }
  };
  auto live_edge = [&] {
    for (;;) {
      EdgeId e(uint32_t(rng() % m.edge_capacity()));
      if (m.is_alive(e)) return e;
    }
  };
  Selection s;
  const int kind = int(rng() % 14);
  std::string name;
  std::map<std::string, std::string> args;
  switch (kind) {
    case 0:
    case 1:
      if (m.num_faces() > 400) return;  // keep the mesh small
      s.mode = SelectionMode::Faces;
      s.faces = {live_face()};
      name = kind == 0 ? "extrude-cubical" : "stellate-face";
      break;
    case 2:
      s.mode = SelectionMode::Edges;
      s.edges = {live_edge()};
      name = "subdivide-edge";
      break;
    case 3:
      s.mode = SelectionMode::Faces;
      s.faces = {live_face()};
      name = "triangulate-face";
      break;
    case 4:
      s.mode = SelectionMode::Edges;
      s.edges = {live_edge()};
      name = "collapse-edge";
      break;
    case 5:
      if (m.num_faces() > 150) return;
      name = rng() % 2 ? "dual" : "catmull-clark";
      break;
    case 6: {
      if (rng() % 2) {  // the registry's (quad meshes only: refused once other faces appear)
        name = "random-texture-coordinates";
        args["seed"] = std::to_string(rng() % 100);
        break;
      }
      Mesh c = m;  // texture coordinates computed elsewhere: the array appears
      c.enable_texcoords();
      for (CornerId k : c.corners()) c.set_texcoord(k, {double(rng() % 8) / 8, 0.5});
      used = doc.selection();
      doc.commit("set texture coordinates", std::move(c), doc.selection());
      return;
    }
    case 7: {
      Mesh c = m;
      c.compact();
      used = doc.selection();
      doc.commit("compact", std::move(c), {});
      return;
    }
    case 8: {
      if (!m.has_texcoords()) return;
      Mesh c = m;
      c.disable_texcoords();
      used = doc.selection();
      doc.commit("drop texture coordinates", std::move(c), doc.selection());
      return;
    }
    case 9: {
      std::vector<VertexId> vs;
      std::vector<Vec3> ps;
      for (VertexId v : m.vertices())
        if (rng() % 5 == 0) vs.push_back(v), ps.push_back({double(rng() % 10), 1, 2});
      used = doc.selection();
      doc.move_vertices("move vertices", vs, ps);
      return;
    }
    default: {  // the core operators as the GUI runs them
      const CornerId a = CornerId(uint32_t(rng() % m.corner_capacity()));
      if (!m.is_alive(a)) return;
      if (kind == 10 && m.num_edges() > 16) {
        s.mode = SelectionMode::Edges;
        s.edges = {live_edge()};
        name = "delete-edge";
      } else if (kind == 11) {
        name = "create-vertex";
        args["x"] = std::to_string(int(rng() % 5));
        s = doc.selection();
      } else {
        const CornerId b = kind == 12 ? m.next(m.next(a)) : CornerId(uint32_t(rng() % m.corner_capacity()));
        if (a == b || !m.is_alive(b)) return;
        s.mode = SelectionMode::Corners;
        s.corners = {a, b};
        name = "insert-edge";
      }
    }
  }
  doc.set_selection(s);
  used = doc.selection();
  const Mesh before = doc.mesh();
  const size_t steps = doc.undo_steps();
  try {
    doc.apply(op(name), args);
  } catch (const Error&) {
    EXPECT_TRUE(doc.mesh() == before) << name << " refused but changed the mesh";
    EXPECT_EQ(doc.undo_steps(), steps);
  }
}

TEST(Document, WideRandomSequencesUndoToTheExactStartAndRedoToTheEnd) {
  for (uint32_t seed : {11u, 12u, 13u}) {
    Document doc(torus_mesh(5, 4));
    doc.set_check_deltas(true);
    doc.set_history_limits({512, size_t(1) << 40});
    std::mt19937 rng(seed);
    std::vector<Mesh> meshes{doc.mesh()};
    std::vector<Selection> selections{doc.selection()};  // after each step
    std::vector<Selection> picks;                        // before each step
    std::map<std::string, int> seen;
    while (doc.undo_steps() < 220) {
      const size_t before = doc.undo_steps();
      Selection used;
      wide_random_step(doc, rng, used);
      if (doc.undo_steps() == before) continue;
      ASSERT_VALID(doc.mesh());
      ++seen[doc.undo_label()];
      meshes.push_back(doc.mesh());
      selections.push_back(doc.selection());
      picks.push_back(used);
    }
    // Growing, shrinking (compaction), whole-mesh and attribute steps were all among them.
    for (const char* k : {"extrude-cubical", "compact", "set texture coordinates", "drop texture coordinates",
                          "insert-edge", "delete-edge", "move vertices", "subdivide-edge", "collapse-edge"})
      EXPECT_GT(seen[k], 0) << "seed " << seed << ": no " << k;
    EXPECT_GT(seen["dual"] + seen["catmull-clark"], 0) << "seed " << seed;
    for (size_t i = meshes.size() - 1; i > 0; --i) {
      ASSERT_TRUE(doc.undo());
      ASSERT_TRUE(doc.mesh() == meshes[i - 1]) << "seed " << seed << " undo to step " << i - 1;
      ASSERT_VALID(doc.mesh());
      ASSERT_TRUE(doc.selection() == picks[i - 1]) << "seed " << seed << " undo restores the picks of step " << i;
    }
    EXPECT_FALSE(doc.can_undo());
    EXPECT_FALSE(doc.dirty());
    for (size_t i = 1; i < meshes.size(); ++i) {
      ASSERT_TRUE(doc.redo());
      ASSERT_TRUE(doc.mesh() == meshes[i]) << "seed " << seed << " redo to step " << i;
      ASSERT_TRUE(doc.selection() == selections[i]);
    }
    ASSERT_VALID(doc.mesh());
    EXPECT_FALSE(doc.can_redo());
    EXPECT_EQ(doc.delta_mismatches(), 0u) << "seed " << seed;
  }
}

TEST(Document, InterleavedUndoRedoAndNewStepsFollowTheTimeline) {
  // New steps after undos branch off: the redo side is dropped, and every later delta
  // is recorded against the state undo went back to.
  for (uint32_t seed : {21u, 22u}) {
    Document doc(torus_mesh(5, 4));
    doc.set_check_deltas(true);
    doc.set_history_limits({512, size_t(1) << 40});
    std::mt19937 rng(seed);
    std::vector<Mesh> timeline{doc.mesh()};  // timeline[k]: the mesh after k undoable steps
    size_t at = 0;
    int undos = 0, redos = 0, steps = 0;
    for (int i = 0; i < 300; ++i) {
      const int what = int(rng() % 4);
      if (what == 0 && doc.can_undo()) {
        ASSERT_TRUE(doc.undo());
        --at, ++undos;
      } else if (what == 1 && doc.can_redo()) {
        ASSERT_TRUE(doc.redo());
        ++at, ++redos;
      } else {
        const size_t before = doc.undo_steps();
        Selection used;
        wide_random_step(doc, rng, used);
        if (doc.undo_steps() == before) continue;
        timeline.resize(++at);
        timeline.push_back(doc.mesh());
        ++steps;
        ASSERT_FALSE(doc.can_redo());
      }
      ASSERT_EQ(doc.undo_steps(), at);
      ASSERT_EQ(doc.redo_steps(), timeline.size() - 1 - at);
      ASSERT_TRUE(doc.mesh() == timeline[at]) << "seed " << seed << " action " << i;
    }
    EXPECT_GT(undos, 30);
    EXPECT_GT(redos, 10);
    EXPECT_GT(steps, 30);
    while (doc.undo()) {
    }
    EXPECT_TRUE(doc.mesh() == timeline[0]);
    EXPECT_EQ(doc.delta_mismatches(), 0u) << "seed " << seed;
  }
}

TEST(Document, TrackedRecordingAgreesWithTheWholeComparisonOnALargerMesh) {
  // The random sequences above on a mesh whose arrays span many blocks (2304 quads: 184 KB
  // of corner records, 45 blocks), so that a step's comparison skips most of them; every
  // step is also compared whole (set_check_deltas), and undo, redo and new steps
  // interleave so the log sees MeshDelta's writes too.
  for (uint32_t seed : {31u, 32u}) {
    Document doc(torus_mesh(48, 48));
    doc.set_check_deltas(true);
    doc.set_history_limits({512, size_t(1) << 40});
    std::mt19937 rng(seed);
    std::vector<Mesh> timeline{doc.mesh()};
    size_t at = 0;
    int local = 0, steps = 0;
    std::map<std::string, int> seen;
    for (int i = 0; i < 260; ++i) {
      const int what = int(rng() % 5);
      if (what == 0 && doc.can_undo()) {
        ASSERT_TRUE(doc.undo());
        --at;
      } else if (what == 1 && doc.can_redo()) {
        ASSERT_TRUE(doc.redo());
        ++at;
      } else {
        const size_t before = doc.undo_steps();
        Selection used;
        if (what == 2)
          random_step(doc, rng);
        else
          wide_random_step(doc, rng, used);
        if (doc.undo_steps() == before) continue;
        ASSERT_VALID(doc.mesh());
        ++seen[doc.undo_label()];
        ++steps;
        // A step read less than a quarter of the mesh's arrays: the log kept it local.
        local +=
            doc.last_record().tracked_arrays > 0 && doc.last_record().compared_bytes < doc.mesh().memory_bytes() / 4;
        timeline.resize(++at);
        timeline.push_back(doc.mesh());
      }
      ASSERT_TRUE(doc.mesh() == timeline[at]) << "seed " << seed << " action " << i;
      ASSERT_EQ(doc.delta_mismatches(), 0u) << "seed " << seed << " action " << i;
    }
    for (const char* k : {"insert-edge", "delete-edge", "create-vertex", "move vertices", "compact", "subdivide-edge",
                          "collapse-edge", "triangulate-face"})
      EXPECT_GT(seen[k], 0) << "seed " << seed << ": no " << k;
    EXPECT_GT(local, steps / 2) << "seed " << seed;
    while (doc.undo()) ASSERT_VALID(doc.mesh());
    EXPECT_TRUE(doc.mesh() == timeline[0]);
    while (doc.redo()) {
    }
    EXPECT_TRUE(doc.mesh() == timeline.back());
    EXPECT_EQ(doc.delta_mismatches(), 0u) << "seed " << seed;
  }
}

TEST(Document, UndoRestoresTheSelectionOfItsTime) {
  Document doc(cube_mesh());
  Selection s;
  s.mode = SelectionMode::Corners;
  // Face 0 is (0 1 2 3): corners 0 and 2 of it are opposite.
  s.corners = {doc.mesh().corner_at(FaceId(0), 0), doc.mesh().corner_at(FaceId(0), 2)};
  doc.set_selection(s);
  doc.apply(op("insert-edge"), std::map<std::string, std::string>{});
  EXPECT_EQ(counts(doc.mesh()), (Counts{8, 13, 7, 1, 0}));
  EXPECT_EQ(doc.undo_label(), "insert-edge");
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  EXPECT_TRUE(doc.selection() == s);
  EXPECT_EQ(doc.redo_label(), "insert-edge");
}

// Switching the selection mode converts what is selected (the modeler's Ctrl+1..4); a tool
// that picks afresh asks for it dropped.
TEST(Document, SwitchingTheSelectionModeConvertsTheSelection) {
  Document doc(cube_mesh());
  Selection top;
  top.faces = {FaceId(0)};
  doc.set_selection(top);
  doc.set_selection_mode(SelectionMode::Vertices);
  EXPECT_EQ(doc.selection().mode, SelectionMode::Vertices);
  EXPECT_EQ(doc.selection().vertices, (std::vector<VertexId>{VertexId(0), VertexId(1), VertexId(2), VertexId(3)}));
  // The top's four vertices touch every side face and the top: all but the bottom.
  doc.set_selection_mode(SelectionMode::Faces);
  EXPECT_EQ(doc.selection().faces.size(), 5u);
  doc.set_selection_mode(SelectionMode::Edges, /*convert=*/false);
  EXPECT_EQ(doc.selection().mode, SelectionMode::Edges);
  EXPECT_TRUE(doc.selection().empty());
}

TEST(Document, HistoryKeepsAtMostMaxStepsOldestFirst) {
  Document doc(cube_mesh());
  doc.set_history_limits({64, size_t(1) << 40});
  std::vector<Mesh> meshes{doc.mesh()};
  for (int i = 0; i < 100; ++i) {
    doc.apply(op("create-vertex"), {{"x", std::to_string(i)}});
    meshes.push_back(doc.mesh());
  }
  EXPECT_EQ(doc.undo_steps(), 64u);
  for (int i = 0; i < 64; ++i) ASSERT_TRUE(doc.undo());
  EXPECT_FALSE(doc.can_undo());
  EXPECT_TRUE(doc.mesh() == meshes[100 - 64]);
  EXPECT_EQ(doc.redo_steps(), 64u);
}

// One step that moves every vertex: its delta holds the whole position array.
Mesh moved_copy(const Mesh& m, double dz) {
  Mesh r = m;
  for (VertexId v : r.vertices()) r.set_position(v, r.position(v) + Vec3{0, 0, dz});
  return r;
}

TEST(Document, HistoryKeepsWithinItsMemoryCapOldestFirst) {
  Document doc(torus_mesh(20, 20));
  std::vector<Mesh> meshes{doc.mesh()};
  // Steps of about one size each: every one moves all 400 vertices up by 1, so its
  // delta holds the old z's and what lies between them in one run (the ends of the run
  // are trimmed to differing bytes, a few bytes more or less from step to step).
  doc.commit("move", moved_copy(doc.mesh(), 1), {});
  meshes.push_back(doc.mesh());
  const size_t one = doc.history_bytes();
  EXPECT_GE(one, 400 * sizeof(Vec3) / 3);  // at least the changed bytes of the z's
  doc.commit("move", moved_copy(doc.mesh(), 1), {});
  meshes.push_back(doc.mesh());
  ASSERT_NEAR(double(doc.history_bytes()), 2.0 * double(one), 64.0);
  doc.set_history_limits({128, one * 3 + one / 2});
  for (int i = 0; i < 8; ++i) {
    doc.commit("move", moved_copy(doc.mesh(), 1), {});
    meshes.push_back(doc.mesh());
    EXPECT_LE(doc.history_bytes(), one * 3 + one / 2);
  }
  // Three steps fit; the oldest went first, so the last three can be undone.
  EXPECT_EQ(doc.undo_steps(), 3u);
  for (size_t k = 1; k <= 3; ++k) {
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.mesh() == meshes[meshes.size() - 1 - k]);
    EXPECT_LE(doc.history_bytes(), one * 3 + one / 2);
  }
  EXPECT_FALSE(doc.can_undo());
  EXPECT_EQ(doc.redo_steps(), 3u);
  while (doc.redo()) {
  }
  EXPECT_TRUE(doc.mesh() == meshes.back());
}

TEST(Document, TheNewestStepStaysEvenOverTheCap) {
  Document doc(torus_mesh(10, 10));
  const Mesh start = doc.mesh();
  doc.set_history_limits({128, 1});  // no step fits in one byte
  doc.apply(op("catmull-clark"), std::map<std::string, std::string>{});
  doc.apply(op("catmull-clark"), std::map<std::string, std::string>{});
  const Mesh after = doc.mesh();
  EXPECT_EQ(counts(after), (Counts{1600, 3200, 1600, 1, 1}));
  EXPECT_EQ(doc.undo_steps(), 1u);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(counts(doc.mesh()), (Counts{400, 800, 400, 1, 1}));
  EXPECT_VALID(doc.mesh());
  // The step just undone stays redoable, though the budget is still exceeded.
  EXPECT_EQ(doc.redo_steps(), 1u);
  ASSERT_TRUE(doc.redo());
  EXPECT_TRUE(doc.mesh() == after);
}

TEST(Document, LocalEditsOnALargeMeshCostLittleHistory) {
  Document doc(torus_mesh(100, 100));  // 10,000 quads
  const Mesh start = doc.mesh();
  const size_t mesh_bytes = Mesh(start).memory_bytes();
  std::vector<Mesh> meshes{start};
  // 64 face splits, each across a different quad (corners 0 and 2).
  for (uint32_t i = 0; i < 64; ++i) {
    Selection s;
    s.mode = SelectionMode::Corners;
    const FaceId f(i * 150);
    s.corners = {doc.mesh().corner_at(f, 0), doc.mesh().corner_at(f, 2)};
    doc.set_selection(s);
    doc.apply(op("insert-edge"), std::map<std::string, std::string>{});
    meshes.push_back(doc.mesh());
  }
  EXPECT_EQ(counts(doc.mesh()), (Counts{10000, 20064, 10064, 1, 1}));
  EXPECT_EQ(doc.undo_steps(), 64u);
  // A copy per step would be 64 copies of the mesh; a step holds a few KiB.
  EXPECT_LT(doc.history_bytes(), 64u * 4096);
  EXPECT_LT(doc.history_bytes(), mesh_bytes / 4);
  for (size_t i = 64; i > 0; --i) {
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.mesh() == meshes[i - 1]) << "undo to step " << i - 1;
  }
  EXPECT_TRUE(doc.mesh() == start);
}

TEST(Document, MovingVerticesIsOneStepOfPositionsOnly) {
  Document doc(torus_mesh(30, 30));
  const Mesh start = doc.mesh();
  Selection s;
  s.mode = SelectionMode::Vertices;
  s.vertices = {VertexId(3), VertexId(400)};
  doc.set_selection(s);
  doc.move_vertices("move vertices", {VertexId(3), VertexId(400)}, {{1, 2, 3}, {4, 5, 6}});
  const Mesh moved = doc.mesh();
  EXPECT_EQ(doc.mesh().position(VertexId(400)), (Vec3{4, 5, 6}));
  EXPECT_LT(doc.history_bytes(), 4096u);
  EXPECT_THROW(doc.move_vertices("move vertices", {VertexId(100000)}, {{0, 0, 0}}), InvalidInput);
  EXPECT_EQ(doc.undo_steps(), 1u);
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_TRUE(doc.selection() == s);
  ASSERT_TRUE(doc.redo());
  EXPECT_TRUE(doc.mesh() == moved);
}

TEST(Document, RefusedOperationChangesNothing) {
  Document doc(cube_mesh());
  doc.apply(op("create-vertex"), std::map<std::string, std::string>{});
  const Mesh before = doc.mesh();
  const size_t steps = doc.undo_steps();
  // delete-vertex of vertex 0, which has edges: the core refuses.
  EXPECT_THROW(doc.apply(op("delete-vertex"), {{"v", "0"}}), Error);
  // insert-edge with nothing selected: the parameters are missing.
  EXPECT_THROW(doc.apply(op("insert-edge"), std::map<std::string, std::string>{}), InvalidInput);
  EXPECT_TRUE(doc.mesh() == before);
  EXPECT_EQ(doc.undo_steps(), steps);
}

TEST(Document, CancelledOperationLeavesTheMeshAsItWas) {
  Document doc(torus_mesh(6, 6));
  const Mesh start = doc.mesh();
  // Cancelled after the first of two Catmull-Clark levels: the mesh was already changed
  // when the operator threw, and must come back.
  OperatorContext ctx;
  ctx.progress = [](double f) { return f == 0; };
  EXPECT_THROW(doc.apply(op("catmull-clark"), {{"levels", "2"}}, ctx), Cancelled);
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_EQ(doc.undo_steps(), 0u);
  // The next step is recorded against the right state: undo gives back the start.
  Selection s;
  s.mode = SelectionMode::Corners;
  s.corners = {doc.mesh().corner_at(FaceId(0), 0), doc.mesh().corner_at(FaceId(0), 2)};
  doc.set_selection(s);
  doc.apply(op("insert-edge"), std::map<std::string, std::string>{});
  EXPECT_EQ(counts(doc.mesh()), (Counts{36, 73, 37, 1, 1}));
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == start);
}

// ---- previews ----------------------------------------------------------------------------

ParamValues args(const std::string& name, const Mesh& m, const std::map<std::string, std::string>& raw) {
  return parse_params(op(name), m, raw);
}

TEST(Document, APreviewIsHeldApartFromTheHistoryUntilKept) {
  Document doc(torus_mesh(48, 48));
  doc.set_check_deltas(true);
  const Mesh start = doc.mesh();
  const uint64_t rev = doc.revision();
  const ParamValues v = args("extrude-cubical", start, {{"faces", "7"}});
  const size_t held = doc.mesh().memory_bytes() + doc.base_mesh().memory_bytes();
  doc.preview(op("extrude-cubical"), v);
  EXPECT_TRUE(doc.has_preview());
  // The arrays had room: no reallocation (which doubles them) for a local preview.
  EXPECT_LT(doc.mesh().memory_bytes() + doc.base_mesh().memory_bytes(), held + start.memory_bytes() / 10);
  EXPECT_EQ(doc.mesh().num_faces(), start.num_faces() + 4);  // four sides around the cap
  EXPECT_TRUE(doc.base_mesh() == start) << "the shadow keeps the state before the preview";
  EXPECT_NE(doc.revision(), rev) << "views see the preview";
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.undo_steps(), 0u);
  doc.drop_preview();
  EXPECT_FALSE(doc.has_preview());
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_EQ(doc.revision(), rev);
  EXPECT_LT(doc.mesh().memory_bytes() + doc.base_mesh().memory_bytes(), held + start.memory_bytes() / 10);
  // A preview made again and kept: one step, compared locally.
  doc.preview(op("extrude-cubical"), v);
  const Mesh shown = doc.mesh();
  Selection after;
  after.faces = {FaceId(7)};
  ASSERT_TRUE(doc.keep_preview("extrude-cubical", after));
  EXPECT_FALSE(doc.keep_preview("again", after)) << "nothing pending any more";
  EXPECT_TRUE(doc.mesh() == shown);
  EXPECT_EQ(doc.selection().faces, std::vector<FaceId>{FaceId(7)});
  EXPECT_LT(doc.last_record().compared_bytes, doc.mesh().memory_bytes() / 4);
  EXPECT_TRUE(doc.dirty());
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == start);
  ASSERT_TRUE(doc.redo());
  EXPECT_TRUE(doc.mesh() == shown);
  EXPECT_EQ(doc.delta_mismatches(), 0u);
}

TEST(Document, OtherChangesDropAPendingPreviewFirst) {
  Document doc(cube_mesh());
  doc.apply(op("create-vertex"), std::map<std::string, std::string>{});
  const Mesh one = doc.mesh();
  doc.preview(op("catmull-clark"), args("catmull-clark", one, {}));
  ASSERT_TRUE(doc.undo());  // drops the preview, then undoes create-vertex
  EXPECT_FALSE(doc.has_preview());
  EXPECT_TRUE(doc.mesh() == cube_mesh());
  ASSERT_TRUE(doc.redo());
  doc.preview(op("catmull-clark"), args("catmull-clark", one, {}));
  doc.apply(op("create-vertex"), std::map<std::string, std::string>{{"x", "2"}});
  EXPECT_EQ(doc.mesh().num_faces(), 8u) << "applied on the mesh without the preview";
  EXPECT_EQ(doc.undo_steps(), 2u);
}

TEST(Document, ARefusedOrCancelledPreviewChangesNothing) {
  Document doc(torus_mesh(6, 6));
  doc.set_check_deltas(true);
  const Mesh start = doc.mesh();
  OperatorContext ctx;
  ctx.progress = [](double f) { return f == 0; };  // cancelled after the first level
  EXPECT_THROW(doc.preview(op("catmull-clark"), args("catmull-clark", start, {{"levels", "2"}}), ctx), Cancelled);
  EXPECT_FALSE(doc.has_preview());
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_TRUE(doc.base_mesh() == start);
  // A good preview, then a refused one: the refused one leaves the state before both.
  doc.preview(op("catmull-clark"), args("catmull-clark", start, {}));
  EXPECT_THROW(doc.preview(op("delete-vertex"), args("delete-vertex", start, {{"v", "0"}})), InvalidInput);
  EXPECT_FALSE(doc.has_preview());
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_EQ(doc.undo_steps(), 0u);
  // The next step is recorded against the right state.
  doc.apply(op("create-vertex"), std::map<std::string, std::string>{});
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_EQ(doc.delta_mismatches(), 0u);
}

TEST(Document, PositionsPreviewedThenKeptAreOneStep) {
  Document doc(cube_mesh());
  const std::vector<VertexId> vs{VertexId(2)};
  for (int i = 1; i <= 3; ++i) doc.preview_positions(vs, {Vec3{0, double(i), 0}});
  EXPECT_EQ(doc.mesh().position(VertexId(2)), (Vec3{0, 3, 0}));
  EXPECT_EQ(doc.base_mesh().position(VertexId(2)), (Vec3{-1, 1, -1}));
  ASSERT_TRUE(doc.keep_preview("move vertices", doc.selection()));
  EXPECT_EQ(doc.undo_steps(), 1u);
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == cube_mesh());
}

TEST(Document, RecoveryDuringAPreviewWritesTheDocumentWithoutIt) {
  const std::string path = ::testing::TempDir() + "/topmod_doc_preview_recovery.dlfl";
  Document doc(cube_mesh());
  doc.preview(op("catmull-clark"), args("catmull-clark", doc.mesh(), {}));
  doc.write_recovery(path);
  EXPECT_TRUE(Document::read_recovery(path).first.num_faces() == 6u);
  Document::remove_recovery(path);
}

TEST(Document, RecoveryAndSaveWhileAnOperatorRunsWriteTheWorkBeforeIt) {
  // The modeler's progress calls run the event loop, so an autosave (or a save) can come
  // while an operator is half way through the mesh: what is written is the work before it.
  // Catmull-Clark, three levels: at its progress calls the mesh holds a finished level.
  const std::string path = ::testing::TempDir() + "/topmod_doc_running_recovery.dlfl";
  const std::string saved = ::testing::TempDir() + "/topmod_doc_running_save.dlfl";
  const std::string expected = write_dlfl_text(torus_mesh(6, 6));
  for (bool as_preview : {false, true}) {
    SCOPED_TRACE(as_preview ? "preview" : "apply");
    Document doc(torus_mesh(6, 6));
    int calls = 0, changed = 0, wrong = 0;
    OperatorContext ctx;
    ctx.progress = [&](double) {
      ++calls;
      if (doc.mesh().num_faces() != 36) ++changed;  // the operator is half way
      doc.write_recovery(path);
      doc.save(saved);
      if (write_dlfl_text(Document::read_recovery(path).first) != expected) ++wrong;
      if (write_dlfl_text(read_mesh(saved).mesh) != expected) ++wrong;
      return true;
    };
    const ParamValues v = args("catmull-clark", doc.mesh(), {{"levels", "3"}});
    if (as_preview)
      doc.preview(op("catmull-clark"), v, ctx);
    else
      doc.apply(op("catmull-clark"), v, ctx);
    EXPECT_GT(changed, 0) << calls << " progress calls, none half way";
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(doc.mesh().num_faces(), 36u * 64u);  // the operator itself went on
    Document::remove_recovery(path);
    std::remove(saved.c_str());
  }
}

TEST(Document, DirtyFollowsTheSavedRevisionThroughUndo) {
  Document doc(cube_mesh());
  EXPECT_FALSE(doc.dirty());
  doc.apply(op("create-vertex"), std::map<std::string, std::string>{});
  EXPECT_TRUE(doc.dirty());
  doc.undo();
  EXPECT_FALSE(doc.dirty());
  doc.redo();
  EXPECT_TRUE(doc.dirty());
  const std::string path = ::testing::TempDir() + "/topmod_doc_dirty.dlfl";
  doc.save(path);
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.file_name(), path);
  doc.undo();
  EXPECT_TRUE(doc.dirty());
  doc.redo();
  EXPECT_FALSE(doc.dirty());
  std::remove(path.c_str());
}

TEST(Document, SaveAndOpenRoundTrip) {
  Document doc(cube_mesh());
  Selection s;
  s.mode = SelectionMode::Corners;
  s.corners = {doc.mesh().corner_at(FaceId(0), 0), doc.mesh().corner_at(FaceId(0), 2)};
  doc.set_selection(s);
  doc.apply(op("insert-edge"), std::map<std::string, std::string>{});
  for (const char* ext : {".obj", ".off", ".dlfl"}) {
    const std::string path = ::testing::TempDir() + "/topmod_doc_roundtrip" + ext;
    doc.save(path);
    // Atomic: no temporary file is left beside the target.
    std::ifstream tmp(path + ".tmp");
    EXPECT_FALSE(tmp.good());
    Document other;
    other.open(path);
    EXPECT_EQ(counts(other.mesh()), (Counts{8, 13, 7, 1, 0})) << ext;
    EXPECT_FALSE(other.dirty());
    EXPECT_FALSE(other.can_undo());
    EXPECT_EQ(other.file_name(), path);
    std::remove(path.c_str());
  }
}

TEST(Document, OpeningABadFileLeavesTheDocumentAlone) {
  Document doc(cube_mesh(), "cube.obj");
  doc.apply(op("create-vertex"), std::map<std::string, std::string>{});
  const std::string path = ::testing::TempDir() + "/topmod_doc_bad.obj";
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";
  }
  EXPECT_THROW(doc.open(path), IoError);
  EXPECT_EQ(doc.file_name(), "cube.obj");
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.undo_steps(), 1u);
  EXPECT_THROW(doc.open(::testing::TempDir() + "/does-not-exist.obj"), IoError);
  std::remove(path.c_str());
  Document unnamed(cube_mesh());
  EXPECT_THROW(unnamed.save(), IoError);
}

TEST(Document, RecoveryFileRestoresTheWorkAndItsFileName) {
  Document doc(cube_mesh(), "/somewhere/model.obj");
  doc.apply(op("create-vertex"), {{"x", "3"}});
  const std::string path = ::testing::TempDir() + "/topmod_recovery.dlfl";
  doc.write_recovery(path);
  Document restored;
  restored.restore_recovery(path);
  EXPECT_EQ(counts(restored.mesh()), counts(doc.mesh()));
  EXPECT_EQ(restored.file_name(), "/somewhere/model.obj");
  EXPECT_TRUE(restored.dirty());
  Document::remove_recovery(path);
  EXPECT_THROW(Document::read_recovery(path), IoError);
}

TEST(Document, PrimitiveReplacesTheMeshAsOneStep) {
  Document doc(cube_mesh());
  const OperatorSpec* prim = nullptr;
  for (const auto& s : operator_registry().all())
    if (s.creates_mesh && s.name.find("tetra") != std::string::npos) prim = &s;
  ASSERT_NE(prim, nullptr);
  doc.apply(*prim, std::map<std::string, std::string>{});
  EXPECT_EQ(counts(doc.mesh()), (Counts{4, 6, 4, 1, 0}));
  doc.undo();
  EXPECT_TRUE(doc.mesh() == cube_mesh());
}

TEST(Document, SelectionArgumentsUseRanksInPickOrder) {
  Mesh m = cube_mesh();
  m.delete_edge(EdgeId(0));  // faces 0 and 1 merge: face slot 1 dies, so ranks differ from slots
  Selection s;
  s.corners = {m.corner_at(FaceId(2), 1), m.corner_at(FaceId(0), 3)};
  s.faces = {FaceId(3), FaceId(0)};
  auto args = selection_arguments(op("insert-edge"), m, s);
  EXPECT_EQ(args["f1"], "1");  // face slot 2 is the second live face
  EXPECT_EQ(args["c1"], "1");
  EXPECT_EQ(args["f2"], "0");
  EXPECT_EQ(args["c2"], "3");
}

}  // namespace
}  // namespace topmod::testing

namespace topmod::testing {
namespace {

// A cube whose lid is "Box/lid" in material "wood" (Kd and an image): the names and looks
// that undo, the recovery file and a Save keep.
Mesh named_painted_cube() {
  Mesh m = cube_mesh();
  const uint32_t wood = m.add_material("wood");
  m.set_material(face_by_rank(m, 0), wood);
  m.set_material_look(wood, {{0.5, 0.25, 0.125}, "grain.png"});
  m.set_face_group(face_by_rank(m, 0), m.add_face_group({"Box", "lid"}));
  return m;
}

TEST(DocumentMaterials, UndoRestoresLooksAndNamesAfterARemesher) {
  const Mesh start = named_painted_cube();
  Document doc(start);
  doc.set_check_deltas(true);
  // Catmull-Clark builds a new mesh: the material names stay, their looks and the
  // object names do not (yet); undo brings back all of it exactly.
  doc.apply(*operator_registry().find("catmull-clark"), std::map<std::string, std::string>{});
  EXPECT_EQ(doc.mesh().num_faces(), 24u);
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == start);
  EXPECT_EQ(doc.mesh().material_look(1).map_kd, "grain.png");
  EXPECT_EQ(doc.mesh().face_group_names()[doc.mesh().face_group(face_by_rank(doc.mesh(), 0))].group, "lid");
  ASSERT_TRUE(doc.redo());
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.mesh() == start);
}

TEST(DocumentMaterials, RecoveryAndSaveKeepLooksAndNames) {
  const std::string dir = ::testing::TempDir() + "/doc_materials";
  std::filesystem::create_directories(dir);
  Document doc(named_painted_cube());
  doc.write_recovery(dir + "/recovery.dlfl");
  Document restored(cube_mesh());
  restored.restore_recovery(dir + "/recovery.dlfl");
  EXPECT_TRUE(restored.mesh() == named_painted_cube());
  // Save as OBJ: the library beside it, with the look (the image itself is not there: a warning).
  const std::vector<std::string> w = doc.save(dir + "/saved.obj");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("grain.png"), std::string::npos) << w[0];
  const ReadResult back = read_mesh(dir + "/saved.obj");
  EXPECT_EQ(back.mesh.material_look(1).kd, Vec3(0.5, 0.25, 0.125));
  EXPECT_EQ(back.mesh.material_look(1).map_kd, dir + "/grain.png");
  EXPECT_EQ(back.mesh.face_group_names()[back.mesh.face_group(face_by_rank(back.mesh, 0))],
            (Mesh::FaceGroupName{"Box", "lid"}));
}

}  // namespace
}  // namespace topmod::testing
