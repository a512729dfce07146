// The document: every operation one undo step; undo and redo restore the exact mesh
// (Mesh::operator== compares every slot and free list) and the selection; the history
// keeps its step and memory limits; dirty flag, atomic save, recovery files.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "app/operator_table.h"
#include "doc/document.h"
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
    doc.set_history_limits({256, size_t(1) << 40});
    std::mt19937 rng(seed);
    std::vector<Mesh> meshes{doc.mesh()};
    std::vector<Selection> selections{doc.selection()};  // after each step
    std::vector<Selection> picks;                         // before each step (what it used)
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

TEST(Document, HistoryKeepsWithinItsMemoryCap) {
  Document doc(torus_mesh(20, 20));
  const size_t one = Mesh(doc.mesh()).memory_bytes();  // a copy's size: what a step holds
  doc.set_history_limits({128, one * 3 + one / 2});
  for (int i = 0; i < 10; ++i) doc.apply(op("create-vertex"), {{"x", std::to_string(i)}});
  // Each step holds about one mesh copy: three fit.
  EXPECT_LE(doc.history_bytes(), one * 3 + one / 2);
  EXPECT_GE(doc.undo_steps(), 2u);
  EXPECT_LE(doc.undo_steps(), 3u);
  // Undo moves copies to the redo side without exceeding the cap.
  while (doc.undo()) EXPECT_LE(doc.history_bytes(), one * 3 + one / 2 + one);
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

TEST(Document, ToolPicksFollowTheParameters) {
  ToolPicks t = tool_picks(op("insert-edge"));
  EXPECT_EQ(t.mode, SelectionMode::Corners);
  EXPECT_EQ(t.count, 2);
  t = tool_picks(op("delete-edge"));
  EXPECT_EQ(t.mode, SelectionMode::Edges);
  EXPECT_EQ(t.count, 1);
  EXPECT_EQ(tool_picks(op("create-vertex")).count, 0);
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
