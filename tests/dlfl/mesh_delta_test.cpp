// MeshDelta: the recorded difference between two states of a mesh. Applying it goes
// back exactly (Mesh::operator==: every slot, link, free list and counter), applying it
// again goes forward; long random sequences of core operations, attribute changes,
// growth and compaction are undone and redone step by step; local edits cost bytes in
// proportion to what they touched, not to the mesh.
#include "dlfl/mesh_delta.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>
#include <set>

#include "dlfl/errors.h"
#include "support/mesh_fixtures.h"

namespace topmod::testing {
namespace {

template <class Id>
Id random_live(const Mesh& m, std::mt19937& rng, size_t capacity) {
  for (;;) {
    Id id(uint32_t(rng() % capacity));
    if (m.is_alive(id)) return id;
  }
}

// One random change of any kind the mesh allows. Returns a short name for messages.
std::string random_change(Mesh& m, std::mt19937& rng) {
  const int kind = int(rng() % 20);
  if (kind < 6) {  // insert an edge: a split (same face) or a merge / handle
    const CornerId a = random_live<CornerId>(m, rng, m.corner_capacity());
    CornerId b = random_live<CornerId>(m, rng, m.corner_capacity());
    if (kind < 3) b = m.next(m.next(a));
    if (a == b) return "none";
    m.insert_edge(a, b);
    return "insert-edge";
  }
  if (kind < 10) {
    if (m.num_edges() < 12) return "none";
    m.delete_edge(random_live<EdgeId>(m, rng, m.edge_capacity()), rng() % 2 == 0);
    return "delete-edge";
  }
  switch (kind) {
    case 10:
      m.create_vertex({double(rng() % 7), 0.5, -1});
      return "create-vertex";
    case 11:
      for (VertexId v : m.vertices())
        if (m.is_point_sphere(v)) {
          m.delete_vertex(v);
          return "delete-vertex";
        }
      return "none";
    case 12:
      m.set_position(random_live<VertexId>(m, rng, m.vertex_capacity()), {0.25, double(rng() % 9), 3});
      return "move";
    case 13:
      if (m.has_texcoords()) {
        if (rng() % 3 == 0) {
          m.disable_texcoords();
          return "disable-texcoords";
        }
      } else {
        m.enable_texcoords();
      }
      m.set_texcoord(random_live<CornerId>(m, rng, m.corner_capacity()), {0.5, double(rng() % 4)});
      return "texcoord";
    case 14:
      m.enable_normals();
      m.set_normal(random_live<CornerId>(m, rng, m.corner_capacity()), {0, 0, double(rng() % 3)});
      return "normal";
    case 15: {
      const uint32_t mat = m.add_material("mat" + std::to_string(rng() % 4));
      m.set_material(random_live<FaceId>(m, rng, m.face_capacity()), mat);
      return "material";
    }
    case 16:
      m.set_boundary(random_live<FaceId>(m, rng, m.face_capacity()), rng() % 2 == 0);
      return "boundary";
    case 17:
      m.set_first_corner(random_live<CornerId>(m, rng, m.corner_capacity()));
      return "reorder";
    case 18:
      if (rng() % 3 != 0) return "none";
      m.compact();  // shrinks every array and empties the free lists
      return "compact";
    default:
      m.reserve(m.vertex_capacity() + 100, m.face_capacity() + 100, m.corner_capacity() + 400);  // capacity only
      return "reserve";
  }
}

TEST(MeshDelta, EqualMeshesGiveAnEmptyDelta) {
  const Mesh a = torus_mesh(6, 5);
  Mesh b = a;
  MeshDelta d = MeshDelta::between(a, b);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(d.changed_bytes(), 0u);
  d.apply(b);
  EXPECT_TRUE(b == a);
  EXPECT_TRUE(MeshDelta().empty());
}

TEST(MeshDelta, ApplyGoesBackAndApplyingAgainGoesForward) {
  const Mesh before = cube_mesh();
  Mesh m = before;
  // Face 0 is (0 1 2 3): corners 0 and 2 of it are opposite, so this splits it.
  m.insert_edge(m.corner_at(FaceId(0), 0), m.corner_at(FaceId(0), 2));
  const Mesh after = m;
  MeshDelta d = MeshDelta::between(before, after);
  EXPECT_FALSE(d.empty());
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 12, 6, 1, 0}));
  d.apply(m);
  EXPECT_TRUE(m == after);
  EXPECT_VALID(m);
  EXPECT_EQ(counts(m), (Counts{8, 13, 7, 1, 0}));
}

TEST(MeshDelta, RandomSequencesUndoToTheStartAndRedoToTheEnd) {
  for (uint32_t seed : {1u, 2u, 3u, 4u}) {
    Mesh m = torus_mesh(6, 5);
    std::mt19937 rng(seed);
    std::vector<Mesh> states{m};
    Mesh shadow = m;                // follows m through record() and copy_changes()
    std::vector<MeshDelta> deltas;  // deltas[i] takes states[i + 1] to states[i]
    std::vector<std::string> names;
    int compacts = 0, texcoord_toggles = 0;
    while (deltas.size() < 250) {
      const std::string name = random_change(m, rng);
      if (name == "none") continue;
      ASSERT_VALID(m);
      compacts += name == "compact";
      texcoord_toggles += name == "disable-texcoords";
      deltas.push_back(seed % 2 ? MeshDelta::between(states.back(), m) : MeshDelta::record(shadow, m));
      if (seed % 2 == 0) {
        ASSERT_TRUE(shadow == m) << "record() brings the shadow to the present";
      }
      states.push_back(m);
      names.push_back(name);
    }
    // The sequence exercised what it is meant to.
    EXPECT_GT(compacts, 0) << "seed " << seed;
    EXPECT_GT(texcoord_toggles, 0) << "seed " << seed;
    for (size_t i = deltas.size(); i-- > 0;) {
      deltas[i].apply(m);
      ASSERT_TRUE(m == states[i]) << "seed " << seed << " undoing step " << i << " (" << names[i] << ")";
      ASSERT_VALID(m);
      if (seed % 2 == 0) {
        deltas[i].copy_changes(m, shadow);
        ASSERT_TRUE(shadow == m) << "seed " << seed << " shadow after undoing step " << i;
      }
    }
    for (size_t i = 0; i < deltas.size(); ++i) {
      deltas[i].apply(m);
      ASSERT_TRUE(m == states[i + 1]) << "seed " << seed << " redoing step " << i << " (" << names[i] << ")";
      if (seed % 2 == 0) {
        deltas[i].copy_changes(m, shadow);
        ASSERT_TRUE(shadow == m) << "seed " << seed << " shadow after redoing step " << i;
      }
    }
    ASSERT_VALID(m);
  }
}

TEST(MeshDelta, ALocalEditCostsWhatItTouchedNotTheMesh) {
  Mesh m = torus_mesh(100, 100);  // 10,000 quads: 40,000 corner records of 20 bytes
  const Mesh before = m;
  const FaceId f(5000);
  m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 2));
  MeshDelta d = MeshDelta::between(before, m);
  // The mesh's storage is about 1.6 MB. The split changes the two corners it links
  // (next/prev of them and their neighbours, the face field of the corners moving to
  // the new face, 4 corners at most near each other), face 5000's record and appends
  // 2 corners and 1 face (tails of `after` only: the delta holds `before`'s side, which
  // has no tail). Each changed element is one run of at most two 64-byte lines.
  EXPECT_LE(d.changed_bytes(), 10 * 2 * MeshDelta::kLineBytes);
  EXPECT_LE(d.memory_bytes(), 4096u);
  d.apply(m);
  EXPECT_TRUE(m == before);
  // Turned around, the delta holds the appended slots of `after`: 2 corner records,
  // 1 face record, at least.
  EXPECT_GE(d.changed_bytes(), 2 * sizeof(Mesh::CornerRecord) + sizeof(Mesh::FaceRecord));
  EXPECT_LE(d.changed_bytes(),
            10 * 2 * MeshDelta::kLineBytes + 2 * sizeof(Mesh::CornerRecord) + sizeof(Mesh::FaceRecord));
}

TEST(MeshDelta, EnablingTexcoordsHoldsTheNewArrayOnlyOnTheWayForward) {
  Mesh m = torus_mesh(10, 10);
  const Mesh before = m;
  m.enable_texcoords();
  const Mesh after = m;
  MeshDelta d = MeshDelta::between(before, after);
  // Going back needs no bytes: `before` has no texcoord array at all.
  EXPECT_EQ(d.changed_bytes(), 0u);
  EXPECT_FALSE(d.empty());
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_FALSE(m.has_texcoords());
  // Going forward needs the whole array: one Vec2 per corner slot.
  EXPECT_EQ(d.changed_bytes(), m.corner_capacity() * sizeof(Vec2));
  d.apply(m);
  EXPECT_TRUE(m == after);
  EXPECT_TRUE(m.has_texcoords());
}

TEST(MeshDelta, CompactionIsUndoneToTheSameSlotsAndFreeLists) {
  Mesh m = torus_mesh(8, 8);
  std::vector<EdgeId> es;
  for (EdgeId e : m.edges()) es.push_back(e);
  for (size_t i = 0; i < es.size(); i += 13)
    if (m.is_alive(es[i])) m.delete_edge(es[i]);  // frees faces and corners
  ASSERT_FALSE(m.is_compact());
  const Mesh before = m;
  m.compact();
  ASSERT_TRUE(m.is_compact());
  MeshDelta d = MeshDelta::between(before, m);
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_EQ(m.free_faces(), before.free_faces());
  EXPECT_EQ(m.free_corners(), before.free_corners());
  EXPECT_VALID(m);
}

TEST(MeshDelta, MaterialNamesAndBoundaryMarksComeBack) {
  Mesh m = cube_mesh();
  const Mesh before = m;
  m.set_material(FaceId(2), m.add_material("red"));
  m.set_boundary(FaceId(4), true);
  MeshDelta d = MeshDelta::between(before, m);
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_EQ(m.material_names().size(), 1u);
  EXPECT_FALSE(m.has_materials());
  EXPECT_FALSE(m.has_boundary_marks());
  d.apply(m);
  EXPECT_EQ(m.material(FaceId(2)), 1u);
  EXPECT_EQ(m.material_names().back(), "red");
  EXPECT_TRUE(m.is_boundary(FaceId(4)));
}

TEST(MeshDelta, RecordKeepsAShadowCopyInStepWithoutCopying) {
  Mesh m = torus_mesh(20, 20);
  Mesh shadow = m;
  const Mesh before = m;
  m.set_position(VertexId(7), {9, 9, 9});
  m.set_position(VertexId(300), {-1, 2, -3});
  MeshDelta d = MeshDelta::record(shadow, m);
  EXPECT_TRUE(shadow == m);
  // Two positions of 24 bytes, one run each.
  EXPECT_GE(d.changed_bytes(), 2u);
  EXPECT_LE(d.changed_bytes(), 2 * sizeof(Vec3));
  d.apply(m);
  EXPECT_TRUE(m == before);
  EXPECT_FALSE(shadow == m);
  d.copy_changes(m, shadow);  // after an apply: the shadow follows the mesh
  EXPECT_TRUE(shadow == m);
  d.apply(m);
  d.copy_changes(m, shadow);
  EXPECT_EQ(m.position(VertexId(300)), (Vec3{-1, 2, -3}));
  EXPECT_TRUE(shadow == m);
  // The shadow must be in the state the delta leads to: here both are at its start.
  Mesh grown = m;
  grown.create_vertex({0, 0, 0});
  EXPECT_THROW(d.copy_changes(m, grown), PreconditionError);
}

TEST(MeshDelta, ApplyingToAMeshOfOtherSizesIsRefusedAndChangesNothing) {
  const Mesh a = cube_mesh();
  Mesh b = a;
  b.create_vertex({1, 2, 3});
  MeshDelta d = MeshDelta::between(a, b);
  Mesh wrong = a;  // the delta starts from b, not from a
  try {
    d.apply(wrong);
    FAIL() << "applied to a mesh of other sizes";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("corner array"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(wrong == a);
  // The delta is still usable on the right mesh.
  d.apply(b);
  EXPECT_TRUE(b == a);
}

// ---- the change log -----------------------------------------------------------------------

// One array's bytes, by MeshArray (the mesh's table: tests/dlfl/mesh_test.cpp checks it
// against the named accessors).
std::pair<const unsigned char*, size_t> array_bytes(const Mesh& m, MeshArray a) {
  const Mesh::ArrayBytes b = m.array_bytes(a);
  return {b.data, b.bytes};
}

// Every block (4 KiB of an array, within the length the two have in common) where `now`
// differs from `then` must be one the log reports changed since `since` (when it
// reports at all): a block left out would be skipped by every holder of a copy.
// Returns how many arrays the log answered for.
int expect_changes_reported(const Mesh& then, const Mesh& now, const Mesh::SyncPoint& since, const std::string& what) {
  int answered = 0;
  std::vector<ByteRange> ranges;
  for (int k = 0; k < kMeshArrays; ++k) {
    const MeshArray a = MeshArray(k);
    if (!now.changed_ranges(a, since, ranges)) continue;
    ++answered;
    const auto [p, np] = array_bytes(then, a);
    const auto [q, nq] = array_bytes(now, a);
    const size_t common = std::min(np, nq);
    size_t r = 0;
    for (size_t b = 0; b < common; b += MeshDelta::kBlockBytes) {
      const size_t len = std::min(MeshDelta::kBlockBytes, common - b);
      if (std::memcmp(p + b, q + b, len) == 0) continue;
      while (r < ranges.size() && ranges[r].end <= b) ++r;
      EXPECT_TRUE(r < ranges.size() && ranges[r].begin <= b)
          << what << ": array " << k << " changed in the block at byte " << b << " but the log does not say so";
    }
  }
  return answered;
}

// A mesh of n x n quads on a torus after a few random edits, so its arrays have free
// slots and several blocks (n = 64: 327 KB of corner records, 80 blocks, 2 groups).
Mesh edited_torus(int n, uint32_t seed) {
  Mesh m = torus_mesh(n, n);
  std::mt19937 rng(seed);
  for (int i = 0; i < 20; ++i) random_change(m, rng);
  return m;
}

// A holder of a copy that brings it up to date every `every` steps, as an undo history
// (every step) or a view (now and then) does.
struct Holder {
  int every;
  Mesh copy;
  Mesh::SyncPoint since;
};

// One random mutation of any kind, including those random_change does not make:
// assignments, builders, and MeshDelta's own writes (undo and redo through apply and
// copy_changes on the recorder's shadow).
struct Recorder {
  Mesh shadow;
  Mesh::SyncPoint since;
  std::vector<MeshDelta> undo, redo;
};

std::string random_mutation(Mesh& m, Recorder& rec, std::mt19937& rng, const Mesh& other) {
  const int kind = int(rng() % 40);
  if (kind == 0) {
    m = other;  // copy assignment
    return "copy-assign";
  }
  if (kind == 1) {
    Mesh t = other;
    t.create_vertex({1, 2, 3});
    m = std::move(t);  // move assignment
    return "move-assign";
  }
  if (kind == 2) {
    m = cube_mesh();  // a builder's result
    return "build";
  }
  // Undo or redo: apply the newest delta of `from`, bring the shadow along, keep it in `to`.
  auto travel = [&](std::vector<MeshDelta>& from, std::vector<MeshDelta>& to) {
    MeshDelta d = std::move(from.back());
    from.pop_back();
    d.apply(m);
    d.copy_changes(m, rec.shadow);
    rec.since = m.take_sync_point();
    to.push_back(std::move(d));
  };
  if (kind < 7 && !rec.undo.empty()) {
    travel(rec.undo, rec.redo);
    return "undo";
  }
  if (kind < 9 && !rec.redo.empty()) {
    travel(rec.redo, rec.undo);
    return "redo";
  }
  return random_change(m, rng);
}

TEST(MeshChangeLog, EveryWriteIsReportedAndTrackedRecordEqualsTheWholeComparison) {
  struct Start {
    std::string name;
    Mesh mesh;
  };
  std::vector<Start> starts;
  starts.push_back({"torus 64", edited_torus(64, 5)});
  starts.push_back({"torus 24", edited_torus(24, 6)});
  starts.push_back({"cube", cube_mesh()});
  Mesh textured = edited_torus(40, 7);
  textured.enable_texcoords();
  textured.enable_normals();
  textured.set_material(FaceId(3), textured.add_material("red"));
  textured.set_boundary(FaceId(9), true);
  starts.push_back({"torus 40 with attributes", textured});
  size_t tracked_steps = 0, local_steps = 0;
  std::map<std::string, int> seen;
  for (size_t si = 0; si < starts.size(); ++si) {
    std::mt19937 rng(100 + uint32_t(si));
    Mesh m = starts[si].mesh;
    const Mesh other = starts[(si + 1) % starts.size()].mesh;
    Recorder rec{m, m.take_sync_point(), {}, {}};
    std::vector<Holder> holders;
    for (int every : {1, 3, 11}) holders.push_back({every, m, m.take_sync_point()});
    // The recorder's shadow is written by record() and copy_changes(): its own log must
    // say where, for a holder of a copy of it in turn.
    Holder of_shadow{2, rec.shadow, rec.shadow.take_sync_point()};
    for (int step = 0; step < 400; ++step) {
      const std::string name = random_mutation(m, rec, rng, other);
      if (name == "none") continue;
      ++seen[name];
      const std::string what = starts[si].name + " step " + std::to_string(step) + " (" + name + ")";
      {
        SCOPED_TRACE(what);
        ASSERT_VALID(m);
      }
      for (Holder& h : holders) {
        expect_changes_reported(h.copy, m, h.since, what);
        if (step % h.every != 0) continue;
        // The holder catches up: the tracked delta is the whole comparison's.
        const MeshDelta whole = MeshDelta::between(h.copy, m);
        MeshDelta::RecordStats st;
        const MeshDelta tracked = MeshDelta::record(h.copy, m, h.since, &st);
        ASSERT_TRUE(tracked == whole) << what << ", holder every " << h.every;
        ASSERT_TRUE(h.copy == m) << what;
        h.since = m.take_sync_point();
        tracked_steps += st.tracked_arrays > 0;
      }
      auto check_shadow = [&] {
        expect_changes_reported(of_shadow.copy, rec.shadow, of_shadow.since, what + ", the recorder's shadow");
        if (step % of_shadow.every != 0) return;
        const MeshDelta whole = MeshDelta::between(of_shadow.copy, rec.shadow);
        ASSERT_TRUE(MeshDelta::record(of_shadow.copy, rec.shadow, of_shadow.since) == whole) << what;
        of_shadow.since = rec.shadow.take_sync_point();
      };
      if (name == "undo" || name == "redo") {  // the recorder moved with it
        check_shadow();
        continue;
      }
      // The recorder (an undo history) records every step.
      const MeshDelta whole = MeshDelta::between(rec.shadow, m);
      MeshDelta::RecordStats st;
      MeshDelta d = MeshDelta::record(rec.shadow, m, rec.since, &st);
      ASSERT_TRUE(d == whole) << what << ", recorder";
      ASSERT_TRUE(rec.shadow == m) << what;
      rec.since = m.take_sync_point();
      check_shadow();
      size_t total = 0;
      for (int k = 0; k < kMeshArrays; ++k) total += array_bytes(m, MeshArray(k)).second;
      local_steps += st.compared_bytes < total / 4;
      rec.undo.push_back(std::move(d));
      rec.redo.clear();
      if (::testing::Test::HasFailure()) FAIL() << what;
    }
  }
  // Every kind of mutation happened, and the log did let most comparisons stay local.
  for (const char* k : {"insert-edge", "delete-edge", "create-vertex", "delete-vertex", "move", "texcoord",
                        "disable-texcoords", "normal", "material", "boundary", "reorder", "compact", "reserve",
                        "copy-assign", "move-assign", "build", "undo", "redo"})
    EXPECT_GT(seen[k], 0) << k;
  EXPECT_GT(tracked_steps, 1000u);
  EXPECT_GT(local_steps, 500u);
}

TEST(MeshChangeLog, ALocalEditIsFoundInAFewBlocks) {
  Mesh m = torus_mesh(100, 100);  // 40,000 corner records: 800 KB, 196 blocks
  Mesh shadow = m;
  Mesh::SyncPoint since = m.take_sync_point();
  const Mesh before = m;
  const FaceId f(5000);
  // The split writes the corners of face 5000 (links and face fields) and the two new
  // corners, appended at the end: their blocks and no others.
  std::set<size_t> expected;
  for (CornerId c : m.face_corners(f)) expected.insert(c.idx * sizeof(Mesh::CornerRecord) / MeshDelta::kBlockBytes);
  const InsertEdgeResult r = m.insert_edge(m.corner_at(f, 0), m.corner_at(f, 2));
  for (CornerId c : {r.c1_copy, r.c2_copy}) {
    expected.insert(c.idx * sizeof(Mesh::CornerRecord) / MeshDelta::kBlockBytes);
    expected.insert(((c.idx + 1) * sizeof(Mesh::CornerRecord) - 1) / MeshDelta::kBlockBytes);
  }
  std::vector<ByteRange> ranges;
  ASSERT_TRUE(m.changed_ranges(MeshArray::kCorners, since, ranges));
  std::set<size_t> reported;
  for (const ByteRange& br : ranges) {
    EXPECT_EQ(br.begin % MeshDelta::kBlockBytes, 0u);
    for (size_t b = br.begin; b < br.end; b += MeshDelta::kBlockBytes) reported.insert(b / MeshDelta::kBlockBytes);
  }
  EXPECT_EQ(reported, expected);
  EXPECT_LE(expected.size(), 4u);
  EXPECT_EQ(ranges.back().end, m.corner_capacity() * sizeof(Mesh::CornerRecord));  // clipped to the array
  // Arrays nothing wrote to report nothing.
  ASSERT_TRUE(m.changed_ranges(MeshArray::kPositions, since, ranges));
  EXPECT_TRUE(ranges.empty());
  MeshDelta::RecordStats st;
  MeshDelta d = MeshDelta::record(shadow, m, since, &st);
  EXPECT_TRUE(d == MeshDelta::between(before, m));
  EXPECT_EQ(st.tracked_arrays, kMeshArrays);
  // Corner blocks as above, face 5000's block and the appended face's: a few blocks of
  // the 1.7 MB of arrays.
  EXPECT_LE(st.compared_bytes, 6 * MeshDelta::kBlockBytes);
  EXPECT_TRUE(shadow == m);
  d.apply(m);
  EXPECT_TRUE(m == before);
}

TEST(MeshChangeLog, AnotherMeshsSyncPointOrAReplacedArrayMeansCompareEverything) {
  Mesh a = torus_mesh(30, 30);
  const Mesh::SyncPoint at = a.take_sync_point();
  std::vector<ByteRange> ranges;
  EXPECT_TRUE(a.changed_ranges(MeshArray::kCorners, at, ranges));
  EXPECT_TRUE(ranges.empty());
  // A copy has a history of its own.
  Mesh b = a;
  EXPECT_NE(b.take_sync_point().history, at.history);
  EXPECT_FALSE(b.changed_ranges(MeshArray::kCorners, at, ranges));
  EXPECT_FALSE(a.changed_ranges(MeshArray::kCorners, Mesh::SyncPoint{}, ranges));
  // Assigning keeps the history and marks everything.
  a = b;
  EXPECT_EQ(a.take_sync_point().history, at.history);
  EXPECT_FALSE(a.changed_ranges(MeshArray::kCorners, at, ranges));
  EXPECT_FALSE(a.changed_ranges(MeshArray::kFreeCorners, at, ranges));
  // And so does being moved from.
  const Mesh::SyncPoint bt = b.take_sync_point();
  Mesh c = std::move(b);
  EXPECT_FALSE(b.changed_ranges(MeshArray::kPositions, bt, ranges));
  // Compaction replaces the arrays.
  const Mesh::SyncPoint ct = c.take_sync_point();
  c.delete_edge(*c.edges().begin());
  c.compact();
  EXPECT_FALSE(c.changed_ranges(MeshArray::kFaces, ct, ranges));
  // Many changes: past half of an array the answer is "everything".
  const Mesh::SyncPoint dt = c.take_sync_point();
  for (VertexId v : c.vertices()) c.set_position(v, c.position(v) * 2.0);
  EXPECT_FALSE(c.changed_ranges(MeshArray::kPositions, dt, ranges));
  EXPECT_TRUE(c.changed_ranges(MeshArray::kCorners, dt, ranges));
  EXPECT_TRUE(ranges.empty());
}

TEST(MeshChangeLog, AReaderOfAConstMeshTakesPointsThatLaterWritesPass) {
  Mesh m = torus_mesh(60, 60);  // 3600 vertices: 86 KB of positions, 22 blocks
  const Mesh& view = m;         // what the renderer is handed
  const Mesh::SyncPoint p = view.take_sync_point_as_reader();
  std::vector<ByteRange> ranges;
  ASSERT_TRUE(m.changed_ranges(MeshArray::kPositions, p, ranges));
  EXPECT_TRUE(ranges.empty());
  // A write right after the point is stamped above it.
  const VertexId v(3000);
  m.set_position(v, {1, 2, 3});
  ASSERT_TRUE(m.changed_ranges(MeshArray::kPositions, p, ranges));
  ASSERT_EQ(ranges.size(), 1u);
  const size_t at = v.idx * sizeof(Vec3);
  EXPECT_LE(ranges[0].begin, at);
  EXPECT_GE(ranges[0].end, at + sizeof(Vec3));
  EXPECT_LE(ranges[0].end - ranges[0].begin, 2 * MeshDelta::kBlockBytes);
  // Points of readers and of the owner interleave on one stamp: each later point is
  // above the last, and sees nothing written before it.
  const Mesh::SyncPoint q = view.take_sync_point_as_reader();
  const Mesh::SyncPoint r = m.take_sync_point();
  EXPECT_EQ(q.history, p.history);
  EXPECT_EQ(r.history, p.history);
  EXPECT_GT(q.stamp, p.stamp);
  EXPECT_GT(r.stamp, q.stamp);
  for (const Mesh::SyncPoint& s : {q, r}) {
    ASSERT_TRUE(m.changed_ranges(MeshArray::kPositions, s, ranges));
    EXPECT_TRUE(ranges.empty());
  }
  m.set_position(VertexId(10), {4, 5, 6});
  for (const Mesh::SyncPoint& s : {q, r}) {
    ASSERT_TRUE(m.changed_ranges(MeshArray::kPositions, s, ranges));
    ASSERT_EQ(ranges.size(), 1u);
    EXPECT_EQ(ranges[0].begin, 0u);
  }
}

}  // namespace
}  // namespace topmod::testing
